#!/usr/bin/env bash
# Lubachevsky-Stillinger benchmark: wall time, events/s and peak memory to a packing fraction, for
# radii uniform +-20 % in the 0.1 m walled cube of examples/01_silica_cte. One `cobeam pack` per
# (N, fraction); a table at the end. The packings are written as binary .cbp files.
# Usage: bench/ls_packing.sh [N ...]   (default 10000 100000; 700000 takes ~8 min, 2000000 longer)
#        FRACTIONS="0.60 0.63" bench/ls_packing.sh 10000
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/cobeam
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build" >&2; exit 2; }
out=${BENCH_OUT:-out/bench_ls}
mkdir -p "$out"
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10000 100000)
fractions=${FRACTIONS:-0.60}
printf "%10s %8s %10s %12s %12s %10s %s\n" N target seconds events events/s peak_MB stop
for n in "${sizes[@]}"; do
  for f in $fractions; do
    log="$out/ls_${n}_${f}.log"
    /usr/bin/time -v "$bin" pack examples/01_silica_cte/case.toml --out "$out/ls_${n}_${f}.cbp" \
      --set packing.source=lubachevsky_stillinger --set packing.ls.particles="$n" \
      --set packing.ls.target_fraction="$f" > "$log" 2>&1 || true
    line=$(grep "Lubachevsky-Stillinger stopped" "$log" | tail -1)
    secs=$(sed -n 's/.* events in \([0-9.]*\) s.*/\1/p' <<<"$line")
    events=$(sed -n 's/.*, \([0-9]*\) events in .*/\1/p' <<<"$line")
    rss=$(awk '/Maximum resident/ {printf "%.0f", $6/1024}' "$log")
    stop=$(sed -n 's/.*stopped (\(.*\)): fraction.*/\1/p' <<<"$line")
    rate=$(awk -v e="${events:-0}" -v s="${secs:-0}" 'BEGIN { if (s > 0) printf "%.3g", e / s; else print "-" }')
    printf "%10s %8s %10s %12s %12s %10s %s\n" "$n" "$f" "${secs:--}" "${events:--}" "$rate" "${rss:--}" "${stop:-failed, see $log}"
  done
done
