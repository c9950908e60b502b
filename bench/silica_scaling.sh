#!/usr/bin/env bash
# Scaling of the explicit time loop: the silica cube of examples/01_silica_cte
# at N = 30k, 200k, 700k and 2M spheres, packed by the force-biased generator (LS takes about 45 min
# at 2M), bonded to Z = 6.2, a fixed number of steps after set-up. Prints steps/s, bond-steps/s and
# memory: the model's arrays (summary.json memory.model_bytes) and GNU time's maximum RSS of the whole
# run (packing, bonding and the time-step estimate included), per particle and per bond. The rate is
# that of the steps alone (summary.json loop_timing.step_seconds).
# Usage: bench/silica_scaling.sh [--sizes 30000,200000,700000,2000000] [--steps 200] [--threads 2]
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=30000,200000,700000,2000000 steps=200 threads=2
while [ $# -gt 0 ]; do
  case $1 in
    --sizes) sizes=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    *) echo "usage: bench/silica_scaling.sh [--sizes N,...] [--steps S] [--threads T]" >&2; exit 2 ;;
  esac
done
[ -x build/cobeam ] || { echo "build cobeam first: cmake -S . -B build && cmake --build build" >&2; exit 2; }
command -v /usr/bin/time > /dev/null || { echo "needs GNU time: apt-get install time" >&2; exit 2; }
out=bench/out/silica_scaling
mkdir -p "$out"
printf "%9s %9s %7s %8s %12s %9s %9s %9s %9s %9s\n" particles bonds threads steps/s bond-steps/s model_MB B/bond peak_MB B/particle B/bond
IFS=, read -r -a list <<<"$sizes"
for n in "${list[@]}"; do
  run="$out/n$n"
  /usr/bin/time -v build/cobeam run examples/01_silica_cte/case.toml --out "$run" --threads "$threads" --quiet \
    --max-steps "$steps" --set 'packing.source="force_biased"' --set packing.fb.particles="$n" \
    --set output.vtu_every=0 --set output.series_every=1000000 > "$run.log" 2>&1
  rss_kb=$(grep "Maximum resident" "$run.log" | awk '{print $NF}')
  python3 - "$run/summary.json" "$rss_kb" "$threads" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); rss = float(sys.argv[2]) * 1024
n, b = s["counts"]["particles"], s["counts"]["bonds"]
# The rate of the steps alone (loop_timing.step_seconds): the loop's seconds also hold the time-step
# estimate, which is a large share of a 200-step run.
rate = s["steps"] / s["loop_timing"]["step_seconds"]
model = s["memory"]["model_bytes"]
print(f"{n:9d} {b:9d} {sys.argv[3]:>7} {rate:8.3g} {rate * b:12.3g} {model / 2**20:9.0f} {model / b:9.0f} "
      f"{rss / 2**20:9.0f} {rss / n:9.0f} {rss / b:9.0f}")
PY
done
