#!/usr/bin/env bash
# The static solver against damped explicit relaxation to the same residual
# (bench/static_vs_explicit.cpp): for each size and case, REPEATS runs of each solver, alternating
# in one go so that both see the same machine load; then a table of medians and the time ratio.
# Usage: bench/static_vs_explicit.sh [sites_per_edge ...]
#   default 40 74: 32k and 200k particles (jittered FCC in the 0.1 m cube); 112 = 700k, 160 = 2M.
#   CASES="cte composite tensile" REPEATS=3 TOLERANCE=1e-5 SOLVERS="explicit static" are the defaults;
#   OMP_NUM_THREADS sets the threads; PACKING=file.cbp replaces the lattice by a packing file.
# Explicit relaxation at 200k takes ~20 min on one core, at 700k hours: use REPEATS=1 there.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BENCH_BUILD:-build-bench}
cmake -S bench -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target static_vs_explicit -j2 > /dev/null
bin="$build/static_vs_explicit"
out=${BENCH_OUT:-out/bench_static}
mkdir -p "$out"
runs="$out/runs.jsonl"
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(40 74)
[ -z "${PACKING:-}" ] || sizes=(file)
for n in "${sizes[@]}"; do
  source_args=(--sites "$n")
  [ -z "${PACKING:-}" ] || source_args=(--packing "$PACKING")
  for c in ${CASES:-cte composite tensile}; do
    for ((r = 1; r <= ${REPEATS:-3}; r++)); do
      for s in ${SOLVERS:-explicit static}; do
        "$bin" --case "$c" --solver "$s" "${source_args[@]}" --tolerance "${TOLERANCE:-1e-5}" | tee -a "$runs" || true
      done
    done
  done
done
/usr/bin/python3 - "$runs" <<'PY'
import json, statistics, sys
from collections import defaultdict
rows = defaultdict(list)
for line in open(sys.argv[1]):
    j = json.loads(line)
    rows[(j["case"], j["particles"], j["threads"], j["tolerance"], j["solver"])].append(j)
print(f"{'case':>9} {'particles':>9} {'thr':>3} {'tol':>7} {'solver':>8} {'runs':>4} {'seconds':>9} "
      f"{'steps/CG':>9} {'peak MiB':>9} {'model MiB':>9} {'explicit/static':>15}")
for key in sorted(rows):
    case, n, threads, tol, solver = key
    runs = rows[key]
    sec = statistics.median(r["seconds"] for r in runs)
    work = statistics.median(r["steps"] if solver == "explicit" else r["cg"] for r in runs)
    peak = statistics.median(r["peak_mib"] for r in runs)
    model = statistics.median(r["model_peak_mib"] for r in runs)
    ratio = ""
    other = rows.get((case, n, threads, tol, "explicit"))
    if solver == "static" and other:
        ratio = f"{statistics.median(r['seconds'] for r in other) / sec:.1f}"
    print(f"{case:>9} {n:>9} {threads:>3} {tol:>7g} {solver:>8} {len(runs):>4} {sec:>9.2f} {work:>9.0f} "
          f"{peak:>9.0f} {model:>9.0f} {ratio:>15}")
PY
