#!/usr/bin/env bash
# The ISPH error budget of Group A a = 0.6 (papers/liang_he_2014/README.md, "Error budget"):
# `runout study reference` at the case resolution and with one numerical parameter changed at a
# time (spacing halved and coarsened, CFL number halved, the mixed source's relaxation rate halved
# and doubled, ten times the viscosity cap, the shear-rate floor of the regularisation ten times
# larger, the viscous solve's rtol, the shifting coefficient halved and doubled), and an ensemble:
# the base and the two shifting runs again with perturbation seeds 1 .. SEEDS (README: 5, and 11
# for the Coulomb row of the doubled coefficient), whose paired
# differences separate the shifting coefficient's effect on the thin front from the run-to-run
# spread. error_budget.py prints the table.
# Usage: [JOBS=2] [SEEDS=5] bash papers/liang_he_2014/error_budget.sh [OUT]
#   (default out/error_budget; JOBS runs at once, one thread each; about 1.5 h of one core of the
#   reference machine, of which the 0.5 mm run is about 25 min: JOBS=2 takes about 50 min)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/error_budget}
jobs=${JOBS:-1}
seeds=${SEEDS:-5}
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
case_file=cases/column_collapse/group_a/a0.6.toml
run() {  # NAME KEY=VALUE...
  local name=$1; shift
  local sets=()
  for kv in "$@"; do sets+=(--set "$kv"); done
  build/runout study reference "$case_file" --model sph --rheology both "${sets[@]}" \
    --out "$out/$name" --quiet > "$out/$name.txt"
  echo "error_budget: $name done" >&2
}
queue() {  # NAME KEY=VALUE...: run it, with at most $jobs runs at once
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
  run "$@" &
}
mkdir -p "$out"
queue spacing_half sph.spacing_m=0.0005  # the longest first
queue base
queue cfl_half sph.time_step.cfl=0.05
queue kappa_half sph.ppe.mixed_relaxation_rate=0.5
queue kappa_double sph.ppe.mixed_relaxation_rate=2
queue cap_x10 sph.viscous.viscosity_ratio_cap=1e7
queue floor_x10 material.shear_rate_floor_per_s=1e-2
queue rtol_1e-6 sph.viscous.rtol=1e-6
queue shifting_half sph.shifting.coefficient=1
queue shifting_double sph.shifting.coefficient=4
queue spacing_1.41 sph.spacing_m=0.001414
queue spacing_2 sph.spacing_m=0.002
for seed in $(seq 1 "$seeds"); do
  queue "base_s$seed" "sph.run.perturbation_seed=$seed"
  queue "shifting_half_s$seed" sph.shifting.coefficient=1 "sph.run.perturbation_seed=$seed"
  queue "shifting_double_s$seed" sph.shifting.coefficient=4 "sph.run.perturbation_seed=$seed"
done
wait
members=()
for seed in $(seq 1 "$seeds"); do members+=("base_s$seed"); done
/usr/bin/python3 papers/liang_he_2014/error_budget.py "$out" base --seeds "$seeds" \
  spacing_half spacing_1.41 spacing_2 cfl_half kappa_half kappa_double cap_x10 floor_x10 \
  rtol_1e-6 shifting_half shifting_double "${members[@]}"
