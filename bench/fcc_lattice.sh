#!/usr/bin/env bash
# The end-to-end FCC lattice benchmark: cobeam's time loop on the bonded
# FCC cube of bench/peers/ (bench/fcc_lattice.cpp), and with --peers YADE and ESyS-Particle on
# the same lattices in the same invocation, one repeat of every code after another so that all see
# the same machine load. Prints a table of medians with the ratio to the best peer and writes
# bench/out/fcc_lattice.json: [{code, M, particles, bonds, threads, seconds_per_step,
# bond_steps_per_s, peak_rss_mb}, ...] (medians over the repeats; MB = 2^20 bytes).
#
# Usage: bench/fcc_lattice.sh [--peers] [--sizes 40,74] [--threads 1,2] [--reps 3] [--steps N]
#   --steps   timed steps of every cobeam run (default: 2e7 bond-steps per run, a few seconds:
#             110 at M = 40, 17 at M = 74); the peers run about 1e8 bond-steps at one thread
#             (400 YADE steps at M = 40), a fifth of that at two (see peer_steps below).
#   --peers   also runs YADE (bench/peers/yade_fcc.py) and ESyS-Particle (bench/peers/esys_fcc.py)
#             where they are installed, through bench/peers/run_peer.py; it installs nothing.
# Environment: BENCH_BUILD (default build-bench), BENCH_JOBS (build jobs, default 2), BENCH_WORK
# (the lattices and the peers' results.jsonl, default bench/out).
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
  echo "usage: bench/fcc_lattice.sh [--peers] [--sizes 40,74] [--threads 1,2] [--reps 3] [--steps N]" >&2
  exit 2
}
peers=0 sizes=40,74 threads=1,2 reps=3 steps=""
while [ $# -gt 0 ]; do
  case $1 in
    --peers) peers=1; shift ;;
    --sizes) [ $# -ge 2 ] || usage; sizes=$2; shift 2 ;;
    --threads) [ $# -ge 2 ] || usage; threads=$2; shift 2 ;;
    --reps) [ $# -ge 2 ] || usage; reps=$2; shift 2 ;;
    --steps) [ $# -ge 2 ] || usage; steps=$2; shift 2 ;;
    *) usage ;;
  esac
done
IFS=, read -r -a size_list <<<"$sizes"
IFS=, read -r -a thread_list <<<"$threads"
[[ $reps =~ ^[1-9][0-9]*$ ]] || usage
[ -z "$steps" ] || [[ $steps =~ ^[1-9][0-9]*$ ]] || usage

out=bench/out
work=$(mkdir -p "${BENCH_WORK:-$out}" && cd "${BENCH_WORK:-$out}" && pwd)
mkdir -p "$out"
build=${BENCH_BUILD:-build-bench}
cmake -S bench -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target fcc_lattice -j"${BENCH_JOBS:-2}" > /dev/null
bin="$build/fcc_lattice"

# The lattices every code reads (bench/peers/fcc_lattice.py), made once per size.
/usr/bin/python3 -c "import numpy" 2> /dev/null ||
  { echo "bench/peers/fcc_lattice.py needs numpy: apt-get install python3-numpy" >&2; exit 2; }
for M in "${size_list[@]}"; do
  [[ $M =~ ^[0-9]+$ ]] || usage
  if [ ! -f "$work/fcc$M.spheres" ] || [ ! -f "$work/fcc$M.info" ] || [ ! -f "$work/fcc$M.geo" ]; then
    /usr/bin/python3 bench/peers/fcc_lattice.py "$M" "$work/fcc$M"
  fi
done

# Which peers can run here.
run_peers=()
if [ $peers = 1 ]; then
  command -v yade > /dev/null && run_peers+=(yade)
  command -v esysparticle > /dev/null && command -v mpirun > /dev/null && run_peers+=(esys)
  if [ ${#run_peers[@]} = 0 ]; then
    echo "peers: neither yade nor esysparticle (with mpirun) is installed; to compare, install them" >&2
    echo "       first: apt-get install -y yade esys-particle. Going on with cobeam only." >&2
  else
    echo "peers: ${run_peers[*]} (results in $work/results.jsonl)" >&2
  fi
fi
# A peer's timed steps: about 1e8 bond-steps at one thread (YADE's 2.2e6 bond-steps/s makes that
# some 40 s), a fifth of it at two threads; ESyS-Particle, about twice as fast, 60 % of YADE's.
peer_steps() {  # code bonds threads
  local n=$(( 100000000 / $2 ))
  [ "$1" = esys ] && n=$(( n * 6 / 10 ))
  [ "$3" -gt 1 ] && n=$(( n / 5 ))
  echo $(( n > 10 ? n : 10 ))
}
peer_results="$work/results.jsonl"
peer_lines_before=$( [ -f "$peer_results" ] && wc -l < "$peer_results" || echo 0)

runs="$out/fcc_lattice_runs.jsonl"
: > "$runs"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
for ((rep = 1; rep <= reps; rep++)); do
  for M in "${size_list[@]}"; do
    bonds=$(awk '$1 == "bonds" {print $2}' "$work/fcc$M.info")
    n=${steps:-$(( (20000000 + bonds / 2) / bonds > 10 ? (20000000 + bonds / 2) / bonds : 10 ))}
    warmup=$(( n / 20 > 2 ? n / 20 : 2 ))
    for T in "${thread_list[@]}"; do
      "$bin" --spheres "$work/fcc$M.spheres" --M "$M" --steps "$n" --warmup "$warmup" --threads "$T" | tee -a "$runs"
    done
  done
  for M in "${size_list[@]}"; do
    bonds=$(awk '$1 == "bonds" {print $2}' "$work/fcc$M.info")
    for code in "${run_peers[@]}"; do
      for T in "${thread_list[@]}"; do
        /usr/bin/python3 bench/peers/run_peer.py "$code" "$work/fcc$M" "$M" "$T" "$(peer_steps "$code" "$bonds" "$T")" "$peer_results"
      done
    done
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
peer_runs="$out/fcc_lattice_peer_runs.jsonl"
if [ -f "$peer_results" ]; then tail -n +"$((peer_lines_before + 1))" "$peer_results" > "$peer_runs"; else : > "$peer_runs"; fi

/usr/bin/python3 - "$runs" "$peer_runs" "$out/fcc_lattice.json" "$load_before" "$load_after" <<'PY'
import json, statistics, sys
from collections import defaultdict
runs, peer_runs, out, load_before, load_after = sys.argv[1:]
groups = defaultdict(list)  # (code, M, threads) -> [(particles, bonds, s/step, peak MB)]
for line in open(runs):
    r = json.loads(line)
    groups[("cobeam", r["M"], r["threads"])].append((r["particles"], r["bonds"], r["seconds_per_step"], r["peak_rss_mb"]))
failed = 0
for line in open(peer_runs):
    r = json.loads(line)
    if r.get("rc") != 0 or r.get("s_per_step") is None:
        failed += 1
        continue
    # Peak RSS: the process tree's sum (ESyS runs one process per rank).
    groups[(r["code"], r["M"], r["threads"])].append((int(r["N"]), int(r["bonds"]), r["s_per_step"], r["peak_rss_kb"] / 1024))
records = []
for (code, M, T), rs in groups.items():
    sps = statistics.median(x[2] for x in rs)
    records.append({"code": code, "M": M, "particles": rs[0][0], "bonds": rs[0][1], "threads": T,
                    "seconds_per_step": sps, "bond_steps_per_s": rs[0][1] / sps,
                    "peak_rss_mb": round(statistics.median(x[3] for x in rs), 1), "_runs": len(rs)})
order = {"cobeam": 0, "esys": 1, "yade": 2}
records.sort(key=lambda r: (r["M"], r["threads"], order.get(r["code"], 9)))
best_peer = {}
for r in records:
    if r["code"] != "cobeam":
        key = (r["M"], r["threads"])
        best_peer[key] = max(best_peer.get(key, 0), r["bond_steps_per_s"])
print(f"\n{'code':>7} {'M':>3} {'particles':>9} {'bonds':>9} {'thr':>3} {'runs':>4} {'s/step':>10} "
      f"{'bond-steps/s':>12} {'peak MB':>8} {'/best peer':>10}")
for r in records:
    best = best_peer.get((r["M"], r["threads"]))
    ratio = f"{r['bond_steps_per_s'] / best:.2f}" if best else "-"
    print(f"{r['code']:>7} {r['M']:>3} {r['particles']:>9} {r['bonds']:>9} {r['threads']:>3} {r['_runs']:>4} "
          f"{r['seconds_per_step']:>10.4g} {r['bond_steps_per_s']:>12.4g} {r['peak_rss_mb']:>8.0f} {ratio:>10}")
print(f"medians; /best peer = bond-steps/s over the fastest peer's at the same M and threads; "
      f"load average {load_before} before, {load_after} after")
if failed:
    print(f"{failed} peer run(s) failed (rc != 0 or no RESULT line): see {peer_runs}")
for r in records:
    del r["_runs"]
with open(out, "w") as f:
    json.dump(records, f, indent=1)
    f.write("\n")
print(f"wrote {out}")
PY
