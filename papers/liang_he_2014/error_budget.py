#!/usr/bin/python3
"""The error budget table of `error_budget.sh`: how far each numerical change moves the ISPH run.

Usage: /usr/bin/python3 papers/liang_he_2014/error_budget.py OUT BASE VARIANT... [--seeds K]

OUT/<name>/ are `runout study reference` output directories. For every variant and rheology it
prints the L1 difference between the variant's deposit and the base run's (over the column area
d_i h_i of Group A a = 0.6), the relative change of delta_d/d_i at 2.5 mm, of E_g at rest and of
the E_k peak, and the variant's L1 against the finest continuum reference; the criteria of the
fidelity issue are <= 2 % (deposit) and <= 3 % (delta_d at 2.5 mm). Standard library only.

With --seeds K, every name N that has the ensemble members N_s1 .. N_sK (the same change with
sph.run.perturbation_seed = 1 .. K; N itself is seed 0) is also compared seed by seed with
BASE_s1 .. BASE_sK: the paired differences of the K + 1 members give the change's mean effect and
its standard error (standard deviation of the differences over sqrt(K + 1)), which separate the
change from the run-to-run spread of a single pair. For BASE itself it prints the ensemble's
spread: the mean of delta_d/d_i and the standard deviation of one member.
"""
import csv
import os
import sys

COLUMN_AREA = 0.083 * 0.05  # d_i h_i [m^2]


def read_rows(path):
    with open(path) as stream:
        return list(csv.DictReader(stream))


def deposit(path):
    rows = read_rows(path)
    return [float(r["s_m"]) for r in rows], [float(r["h_m"]) for r in rows]


def interpolate(s, h, x):
    if x <= s[0]:
        return h[0]
    if x >= s[-1]:
        return 0.0
    lo, hi = 0, len(s) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if s[mid] <= x:
            lo = mid
        else:
            hi = mid
    w = (x - s[lo]) / (s[hi] - s[lo])
    return (1 - w) * h[lo] + w * h[hi]


def l1(a, b):
    """Integral of |h_a - h_b| over s [m^2], on the merged samples with midpoints."""
    points = sorted(set(a[0]) | set(b[0]) | {0.0})
    total = 0.0
    for left, right in zip(points, points[1:]):
        mid = 0.5 * (left + right)
        f = [abs(interpolate(*a, x) - interpolate(*b, x)) for x in (left, mid, right)]
        total += (right - left) * (f[0] + 2 * f[1] + f[2]) / 4
    return total


def figures(directory, rheology):
    path = os.path.join(directory, f"reference_sph_{rheology}.csv")
    if not os.path.exists(path):
        sys.exit(f"error_budget.py: {path}: no such file")
    rows = read_rows(path)
    run = next(r for r in rows if r["source"] == "sph")  # against the finest reference
    key = next(k for k in run if k.startswith("runout_over_width_h0.0025"))
    return {
        "runout": float(run[key]),
        "energy": float(run["final_potential_energy"]),
        "peak": float(run["kinetic_peak"]),
        "l1_reference": float(run["deposit_l1_over_area"]),
        "wall": float(run["wall_time_s"]),
    }


def compare(out, base, name, rheology):
    """(deposit L1 between the runs / column area, relative changes of delta_d, E_g, E_k peak)."""
    b, v = figures(os.path.join(out, base), rheology), figures(os.path.join(out, name), rheology)
    b_deposit = deposit(os.path.join(out, base, f"reference_sph_{rheology}_deposit.csv"))
    v_deposit = deposit(os.path.join(out, name, f"reference_sph_{rheology}_deposit.csv"))
    moved = l1(v_deposit, b_deposit) / COLUMN_AREA
    return moved, *(v[k] / b[k] - 1 for k in ("runout", "energy", "peak"))


def mean_and_error(values):
    """Mean and its standard error (sample standard deviation / sqrt(count))."""
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, float("nan")
    spread = (sum((x - mean) ** 2 for x in values) / (len(values) - 1)) ** 0.5
    return mean, spread / len(values) ** 0.5


def members(out, name, seeds, rheology):
    """The ensemble of a name: itself (seed 0) and name_s1 .. name_sK, if all have the rheology."""
    names = [name] + [f"{name}_s{k}" for k in range(1, seeds + 1)]
    present = all(os.path.exists(os.path.join(out, n, f"reference_sph_{rheology}.csv")) for n in names)
    return names if present else None


def print_ensemble(out, base, variants, seeds, rheology):
    base_members = members(out, base, seeds, rheology)
    if base_members is None:
        return
    runouts = [figures(os.path.join(out, n), rheology)["runout"] for n in base_members]
    mean, error = mean_and_error(runouts)
    spread = error * len(runouts) ** 0.5
    print(f"\nEnsemble of {len(runouts)} seeds, {rheology}: base delta_d/d_i {mean:.4f} "
          f"(one member's standard deviation {spread:.4f}, {100 * spread / mean:.2f} %)")
    print(f"{'change':18s} {'pairs':>5s} {'deposit L1 [%]':>15s} {'d(dd) mean [%]':>15s} "
          f"{'+- SE [%]':>10s} {'d(dd) range [%]':>17s} {'d(E_k pk) [%]':>14s}")
    for name in variants:
        names = members(out, name, seeds, rheology)
        if names is None:
            continue
        pairs = [compare(out, b, v, rheology) for b, v in zip(base_members, names)]
        moved = sum(p[0] for p in pairs) / len(pairs)
        runout_mean, runout_error = mean_and_error([p[1] for p in pairs])
        peak_mean, _ = mean_and_error([p[3] for p in pairs])
        low, high = min(p[1] for p in pairs), max(p[1] for p in pairs)
        print(f"{name:18s} {len(pairs):5d} {100 * moved:15.2f} {100 * runout_mean:15.2f} "
              f"{100 * runout_error:10.2f} {100 * low:8.2f}..{100 * high:<7.2f} {100 * peak_mean:14.2f}")


def main():
    arguments = sys.argv[1:]
    seeds = 0
    if "--seeds" in arguments:
        at = arguments.index("--seeds")
        seeds = int(arguments[at + 1])
        del arguments[at:at + 2]
    if len(arguments) < 3:
        sys.exit(__doc__)
    out, base, variants = arguments[0], arguments[1], arguments[2:]
    for rheology in ("mu_i", "coulomb"):
        b = figures(os.path.join(out, base), rheology)
        print(f"\nError budget, Group A a = 0.6, ISPH, {rheology} (base: {base}, "
              f"delta_d/d_i {b['runout']:.3f}, L1 against the reference {100 * b['l1_reference']:.2f} %)")
        print(f"{'change':18s} {'deposit L1 [%]':>15s} {'d(dd) [%]':>10s} {'d(E_g) [%]':>11s} "
              f"{'d(E_k pk) [%]':>13s} {'L1 vs ref [%]':>14s} {'wall [s]':>9s}")
        for name in variants:
            moved, runout, energy, peak = compare(out, base, name, rheology)
            v = figures(os.path.join(out, name), rheology)
            print(f"{name:18s} {100 * moved:15.2f} {100 * runout:10.2f} {100 * energy:11.2f} "
                  f"{100 * peak:13.2f} {100 * v['l1_reference']:14.2f} {v['wall']:9.1f}")
        if seeds:
            print_ensemble(out, base, variants, seeds, rheology)


if __name__ == "__main__":
    main()
