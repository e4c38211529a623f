#!/usr/bin/python3
"""Error against wall time for the Group A a = 0.6 collapse (issue #14, "accuracy per cost").

Runs `runout study reference` on the mu(I) case at a ladder of ISPH spacings, reads the deposit
L1 (over the column area) against the 256^2 Basilisk mu(I) solution and the run's wall time from
the study's CSV, and plots them together with the continuum solver's own point: its 128^2 grid
within 1.1 % of its 256^2 grid in 16.1 s of CPU time (cases/column_collapse/reference/continuum,
README.md and summary.csv). Writes DIR/accuracy_per_cost.csv and .png.

    /usr/bin/python3 benchmarks/accuracy_per_cost.py [--runout build/runout] [--threads 2]
        [--spacings 0.003,0.0025,0.002,0.0014142,0.001] [--out DIR]
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASE = os.path.join(ROOT, "cases/column_collapse/group_a/a0.6.toml")
REFERENCE_SUMMARY = os.path.join(ROOT, "cases/column_collapse/reference/continuum/summary.csv")
FINEST = "Basilisk mu(I) Navier-Stokes + VOF 256x256"
# The continuum solver's 128^2 deposit against its 256^2 deposit: 1.1 % of the column area
# (cases/column_collapse/reference/continuum/README.md, "What is converged").
CONTINUUM_L1_128 = 0.011


def continuum_cpu_seconds(run="a0.6_L7"):
    with open(REFERENCE_SUMMARY) as f:
        for row in csv.DictReader(f):
            if row["case"] == run:
                return float(row["CPU_s"])
    sys.exit(f"accuracy_per_cost: {REFERENCE_SUMMARY}: no row with case = {run}")


def run_spacing(runout, threads, spacing, work):
    out = os.path.join(work, f"dx{spacing}")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    start = time.monotonic()
    done = subprocess.run([runout, "study", "reference", CASE, "--model", "sph", "--rheology",
                           "mu_i", "--set", f"sph.spacing_m={spacing}", "--out", out],
                          env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    process_wall = time.monotonic() - start
    if done.returncode != 0:
        sys.exit(f"accuracy_per_cost: dx = {spacing}: runout exited {done.returncode}: "
                 f"{done.stderr.strip()}")
    with open(os.path.join(out, "reference_sph_mu_i.csv")) as f:
        for row in csv.DictReader(f):
            if row["source"] != "reference" and row["label"] == FINEST:
                return float(row["deposit_l1_over_area"]), float(row["wall_time_s"]), process_wall
    sys.exit(f"accuracy_per_cost: dx = {spacing}: no row against {FINEST}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runout", default=os.path.join(ROOT, "build/runout"))
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--spacings", default="0.003,0.0025,0.002,0.0014142,0.001")
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    out = args.out or tempfile.mkdtemp(prefix="accuracy_per_cost.")
    os.makedirs(out, exist_ok=True)
    rows = []
    for spacing in [float(s) for s in args.spacings.split(",")]:
        l1, wall, process = run_spacing(args.runout, args.threads, spacing, out)
        rows.append((spacing, l1, wall, process))
        print(f"dx {spacing * 1e3:7.4f} mm  deposit L1 {100 * l1:5.2f} %  run wall {wall:7.2f} s"
              f"  process wall {process:7.2f} s  ({args.threads} threads)", flush=True)
    cpu = continuum_cpu_seconds()
    print(f"continuum 128^2: deposit L1 {100 * CONTINUUM_L1_128:.1f} % of its 256^2 grid, "
          f"{cpu:.1f} s CPU (reference README)")
    with open(os.path.join(out, "accuracy_per_cost.csv"), "w") as f:
        f.write("model,spacing_m,deposit_l1_over_area,run_wall_s,process_wall_s,threads\n")
        for spacing, l1, wall, process in rows:
            f.write(f"isph,{spacing},{l1},{wall},{process},{args.threads}\n")
        f.write(f"continuum_128,,{CONTINUUM_L1_128},{cpu},,1\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.loglog([r[3] for r in rows], [100 * r[1] for r in rows], "o-",
              label=f"runout ISPH, mu(I), {args.threads} threads (process wall)")
    for spacing, l1, _, process in rows:
        ax.annotate(f"{spacing * 1e3:.2g} mm", (process, 100 * l1), textcoords="offset points",
                    xytext=(4, 4), fontsize=8)
    ax.loglog([cpu], [100 * CONTINUUM_L1_128], "s",
              label="Basilisk mu(I) 128² against its own 256² (1 core, CPU)")
    ax.axhline(3.0, color="grey", lw=0.8, ls="--")
    ax.axvline(2.0, color="grey", lw=0.8, ls=":")
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
        axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_yticks([1, 1.5, 2, 3, 4, 5])
    ax.set_xlabel("time [s]")
    ax.set_ylabel("deposit L1 against Basilisk 256² [% of column area]")
    ax.set_title("Group A a = 0.6: error against cost")
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(out, "accuracy_per_cost.png")
    fig.savefig(png, dpi=120)
    print(f"csv and plot: {out}/accuracy_per_cost.csv, {png}")


if __name__ == "__main__":
    main()
