#!/usr/bin/python3
"""Velocity profiles over the depth at the station, and the static/flowing interface there.

Reproduces the kind of curves of Liang & He 2014 Fig. 5 (profiles at x = d_i + (d_inf - d_i)/3,
horizontal bed, h_i = 0.166 m, d_i = 0.083 m, mu(I)) from an ISPH run's velocity_profile.csv
(time, station, n, u_s, u_n, |u| per particle in the strip) and flow_interface.csv (interface
and surface height per sampled time). Reads outputs only.

usage: /usr/bin/python3 papers/liang_he_2014/plot_velocity_profile.py OUT.png RUN_DIR [--times T1,T2,...]
  RUN_DIR: a directory out/<case>/sph-<rheology>/ holding velocity_profile.csv
  --times: sampled times to draw [s] (the nearest sample of each); default: up to 8 of the
           sampled times at which the station holds material and something moves
"""
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as handle:
        return [{key: float(value) for key, value in row.items()} for row in csv.DictReader(handle)]


def main():
    arguments = sys.argv[1:]
    wanted = None
    if "--times" in arguments:
        k = arguments.index("--times")
        wanted = [float(t) for t in arguments[k + 1].split(",")]
        del arguments[k:k + 2]
    if len(arguments) != 2:
        sys.exit(__doc__)
    output, run = arguments[0], Path(arguments[1])
    profile_rows = read_rows(run / "velocity_profile.csv")
    interfaces = read_rows(run / "flow_interface.csv") if (run / "flow_interface.csv").exists() else []
    by_time = {}
    for row in profile_rows:
        by_time.setdefault(row["time_s"], []).append(row)
    times = sorted(by_time)
    threshold = interfaces[0]["speed_threshold_m_s"] if interfaces else 0.0
    if wanted is not None:
        times = sorted({min(times, key=lambda t, w=w: abs(t - w)) for w in wanted})
    else:
        moving = [t for t in times if max(r["speed_m_s"] for r in by_time[t]) >= threshold]
        step = max(1, math.ceil(len(moving) / 8))
        times = moving[::step]
    interface_at = {row["time_s"]: row for row in interfaces}

    figure, (profile_axis, interface_axis) = plt.subplots(1, 2, figsize=(11, 4.5))
    for t in times:
        rows = by_time[t]
        line, = profile_axis.plot([r["u_along_m_s"] for r in rows], [r["n_m"] for r in rows],
                                  ".-", label=f"t = {t:.3f} s")
        if t in interface_at and not math.isnan(interface_at[t]["interface_height_m"]):
            profile_axis.axhline(interface_at[t]["interface_height_m"], color=line.get_color(),
                                 linestyle=":", linewidth=0.8)
    station = profile_rows[0]["station_m"] if profile_rows else float("nan")
    profile_axis.set(xlabel="u along the bed [m/s]", ylabel="n above the bed [m]",
                     title=f"station s = {station:.4f} m (dotted: static/flowing interface)")
    profile_axis.legend(fontsize=7)
    if interfaces:
        present = [row for row in interfaces if row["samples"] > 0]
        interface_axis.plot([r["time_s"] for r in present], [r["interface_height_m"] for r in present],
                            "o-", label=f"interface (|u| < {threshold:.4f} m/s below)")
        interface_axis.plot([r["time_s"] for r in present], [r["surface_height_m"] for r in present],
                            "s--", label="surface (highest particle)")
        interface_axis.set(xlabel="t [s]", ylabel="n above the bed [m]")
        interface_axis.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(output, dpi=120)


if __name__ == "__main__":
    main()
