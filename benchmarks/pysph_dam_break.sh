#!/bin/bash
# Side-by-side speed benchmark: the water dam break of PySPH's dam_break_2d example (Debian
# python3-pysph 1.0~b1) with PySPH's IISPH and SISPH schemes and with runout's ISPH, 4005 fluid
# particles (dx = 0.0225 m), 1 s of simulated time, on 1 and 2 OpenMP threads. See README.md.
#
#   benchmarks/pysph_dam_break.sh [--runout build/runout] [--threads "1 2"] [--tf 1.0]
#                                 [--work DIR] [--no-warmup] [--skip-pysph] [--spin]
#
# Every program runs with OMP_WAIT_POLICY=PASSIVE (doc/decisions/0018), safe on a shared machine;
# --spin leaves it unset for all of them instead (libgomp's default: a waiting thread spins for a
# while before it sleeps), what a user running either program directly gets on a quiet machine.
# Prints `uptime` and the wait policy before, `uptime` after, and one table row per run (stdout);
# logs go to DIR.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
runout="$root/build/runout"
threads_list="1 2"
tf=1.0
work=$(mktemp -d /tmp/pysph_dam_break.XXXXXX)
warmup=1
pysph=1
spin=0
while [ $# -gt 0 ]; do
  case "$1" in
    --runout) runout=$2; shift 2 ;;
    --threads) threads_list=$2; shift 2 ;;
    --tf) tf=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --no-warmup) warmup=0; shift ;;
    --skip-pysph) pysph=0; shift ;;
    --spin) spin=1; shift ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$work"
# The peers: Debian's PySPH (and SciPy, which its examples import), installed if missing.
if [ $pysph = 1 ]; then
  bash "$root/scripts/install_packages.sh" python3-pysph python3-scipy ||
    { echo "pysph_dam_break: could not install python3-pysph python3-scipy" >&2; exit 2; }
fi
case_file="$root/cases/tutorials/t06_water_dam_break/t06_water_dam_break.toml"
dx=0.0225
py=/usr/bin/python3
if [ $spin = 1 ]; then unset OMP_WAIT_POLICY; else export OMP_WAIT_POLICY=PASSIVE; fi
export HOME=${HOME:-$work}

now() { date +%s.%N; }
rows=()
add_row() { rows+=("$1"); }  # "name threads particles t_end steps wall"

pysph_run() {  # scheme threads tf tag
  local scheme=$1 threads=$2 t=$3 tag=$4 omp=""
  [ "$threads" -gt 1 ] && omp="--openmp"
  OMP_NUM_THREADS=$threads "$py" "$here/pysph_dam_break_2d.py" --scheme "$scheme" --dx $dx \
    --tf "$t" --disable-output $omp -d "$work/$tag" > "$work/$tag.log" 2>&1
}

if [ $pysph = 1 ] && [ $warmup = 1 ]; then
  # First runs compile PySPH's Cython extensions (cached in ~/.pysph); not timed.
  for threads in $threads_list; do
    for scheme in iisph sisph; do pysph_run $scheme "$threads" 0.005 "warmup_${scheme}_$threads"; done
  done
fi

echo "# load before: $(uptime)"
echo "# OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-unset (libgomp default)}"
for threads in $threads_list; do
  if [ $pysph = 1 ]; then
    for scheme in iisph sisph; do
      tag="pysph_${scheme}_$threads"
      pysph_run $scheme "$threads" "$tf" "$tag"
      line=$(grep '^PYSPH ' "$work/$tag.log")
      run=$(sed -n 's/^Run took: \([0-9.]*\) secs/\1/p' "$work/$tag.log")
      setup=$(sed -n 's/^Setup took: \([0-9.]*\) secs/\1/p' "$work/$tag.log")
      if [ -z "$line" ] || [ -z "$run" ]; then
        add_row "pysph_$scheme $threads - - - - failed(see $work/$tag.log)"; continue
      fi
      fluid=$(echo "$line" | sed 's/.*fluid=\([0-9]*\).*/\1/')
      steps=$(echo "$line" | sed 's/.*steps=\([0-9]*\).*/\1/')
      tend=$(echo "$line" | sed 's/.*t_end=\([0-9.e+-]*\).*/\1/')
      add_row "pysph_$scheme $threads $fluid $tend $steps $run setup=${setup}s"
    done
  fi
  tag="runout_$threads"
  start=$(now)
  OMP_NUM_THREADS=$threads "$runout" run "$case_file" --model sph --rheology newtonian --quiet \
    --force --out "$work/$tag" --set run.write_fields=false --set run.end_time_s="$tf" > "$work/$tag.log" 2>&1
  wall=$(echo "$(now) - $start" | bc -l)
  # summary.json when the run finished; else the failure message "at t = T s (step N)".
  # The solver's own wall time (setup and output excluded, like PySPH's "Run took") if it finished.
  read -r fluid tend steps loop <<< "$("$py" - "$work/$tag" "$work/$tag.log" <<'PY'
import json, re, sys
try:
    r = json.load(open(sys.argv[1] + "/summary.json"))[0]
    print(r["resolution"], r["end_time_s"], r["steps"], r["wall_time_s"])
except Exception:
    log = open(sys.argv[2]).read()
    m = re.search(r"at t = ([0-9.e+-]+) s \(step ([0-9]+)\)", log)
    print(4005, m.group(1), m.group(2), "-") if m else print("- - - -")
PY
)"
  if [ "$loop" = "-" ]; then note="FAILED(whole_process)"; else note="process=${wall}s"; wall=$loop; fi
  add_row "runout_isph $threads $fluid $tend $steps $wall $note"
done
echo "# load after:  $(uptime)"

printf "%-14s %7s %9s %8s %7s %9s %14s %14s %8s\n" run threads particles t_end steps wall_s \
  particle_steps/s wall_s/sim_s speedup
for row in "${rows[@]}"; do
  read -r name threads fluid tend steps wall note <<< "$row"
  if [ "$tend" = "-" ]; then echo "$row"; continue; fi
  pss=$(echo "$fluid * $steps / $wall" | bc -l)
  per=$(echo "$wall / $tend" | bc -l)
  # speed-up of runout over this run at the same thread count (wall time per simulated second)
  ref=""
  for other in "${rows[@]}"; do
    read -r oname othreads ofluid otend osteps owall onote <<< "$other"
    if [ "$oname" = runout_isph ] && [ "$othreads" = "$threads" ] && [ "$otend" != "-" ]; then
      ref=$(echo "$owall / $otend" | bc -l)
    fi
  done
  speed="-"
  [ -n "$ref" ] && [ "$name" != runout_isph ] && speed=$(printf "%.2f" "$(echo "$per / $ref" | bc -l)")
  printf "%-14s %7s %9s %8.4f %7s %9.2f %14.3g %14.2f %8s  %s\n" "$name" "$threads" "$fluid" "$tend" \
    "$steps" "$wall" "$pss" "$per" "$speed" "$note"
done
echo "# speedup: PySPH wall time per simulated second / runout's, same thread count (target >= 5)"
echo "# wall_s: PySPH's 'Run took' (its time loop) and runout's solver wall time (summary.json); both"
echo "# exclude setup (PySPH's setup, with the Cython compilation, is shown as setup=)."
echo "# logs: $work"
