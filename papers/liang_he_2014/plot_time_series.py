#!/usr/bin/python3
"""Front position and energies against time from runout's time_series.csv files.

Reproduces the kind of curves of Liang & He 2014 Figs. 1 (front, convergence), 2 (energies),
10 (fronts on slopes), 12-13 (energies on 20 and 40 degree slopes). Reads outputs only.

usage: /usr/bin/python3 papers/liang_he_2014/plot_time_series.py OUT.png RUN_DIR [RUN_DIR ...]
  RUN_DIR: a directory out/<case>/<model>-<rheology>/ holding time_series.csv
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_series(run_directory):
    with open(Path(run_directory) / "time_series.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    return {key: [float(row[key]) for row in rows] for key in rows[0]}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    figure, (front_axis, energy_axis) = plt.subplots(1, 2, figsize=(11, 4))
    for run in sys.argv[2:]:
        series = read_series(run)
        label = f"{Path(run).parent.name} {Path(run).name}"
        front_axis.plot(series["time_s"], series["front_position_m"], label=label)
        for key, style in (("kinetic_energy", ":"), ("potential_energy", "--"), ("mechanical_energy", "-")):
            energy_axis.plot(series["time_s"], series[key], style, label=f"{label} {key.split('_')[0]}")
    front_axis.set(xlabel="t [s]", ylabel="front position along the bed [m]")
    energy_axis.set(xlabel="t [s]", ylabel="energy [J/m] (planar) or [J] (axisymmetric)")
    front_axis.legend(fontsize=7)
    energy_axis.legend(fontsize=6)
    figure.tight_layout()
    figure.savefig(sys.argv[1], dpi=120)


if __name__ == "__main__":
    main()
