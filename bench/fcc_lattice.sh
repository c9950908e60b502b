#!/usr/bin/env bash
# The end-to-end FCC lattice benchmark: cobeam's time loop on the bonded
# FCC cube of the peer benchmark kit (bench/fcc_lattice.cpp), and with --peers YADE and ESyS-Particle on
# the same lattices in the same invocation, one repeat of every code after another so that all see
# the same machine load. Prints a table of medians with the ratio to the best peer and writes
# bench/out/fcc_lattice.json: [{code, M, particles, bonds, threads, seconds_per_step,
# bond_steps_per_s, peak_rss_mb}, ...] (medians over the repeats; MB = 2^20 bytes).
#
# Usage: bench/fcc_lattice.sh [--peers] [--sizes 40,74] [--threads 1,2] [--reps 3] [--steps N]
#   --steps   timed steps of every cobeam run (default: 2e7 bond-steps per run, a few seconds:
#             110 at M = 40, 17 at M = 74); the peers use run_peers.sh's own step counts.
#   --peers   also runs $PEER_BENCH/run_peers.sh (M = 40 and 74 only: it has step counts for
#             those) for the peers that are installed; it installs nothing.
# Environment: PEER_BENCH (required: the folder of the peer benchmark kit, with gen_lattice.py,
# which makes the lattices, and run_peers.sh; it is not part of this repository), BENCH_BUILD
# (default build-bench), BENCH_JOBS (build jobs, default 2), BENCH_WORK (lattices and the peers'
# results.jsonl, default bench/out).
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

[ -n "${PEER_BENCH:-}" ] && [ -f "$PEER_BENCH/gen_lattice.py" ] || {
  echo "set PEER_BENCH to the folder of the peer benchmark kit (it holds gen_lattice.py and run_peers.sh)" >&2
  exit 2
}
peer_bench=$(cd "$PEER_BENCH" && pwd)
out=bench/out
work=$(mkdir -p "${BENCH_WORK:-$out}" && cd "${BENCH_WORK:-$out}" && pwd)
mkdir -p "$out"
build=${BENCH_BUILD:-build-bench}
cmake -S bench -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target fcc_lattice -j"${BENCH_JOBS:-2}" > /dev/null
bin="$build/fcc_lattice"

# The lattices, from the peers' generator, named as run_peers.sh names them (so it reuses them).
/usr/bin/python3 -c "import numpy" 2> /dev/null ||
  { echo "gen_lattice.py needs numpy: apt-get install python3-numpy" >&2; exit 2; }
for M in "${size_list[@]}"; do
  [[ $M =~ ^[0-9]+$ ]] || usage
  if [ ! -f "$work/fcc$M.spheres" ] || [ ! -f "$work/fcc$M.info" ]; then
    /usr/bin/python3 "$peer_bench/gen_lattice.py" "$M" "$work/fcc$M"
  fi
done

# Which peers can run here (run_peers.sh calls them through measure.py, which needs /usr/bin/time).
run_peers=()
peer_sizes=()
if [ $peers = 1 ]; then
  command -v yade > /dev/null && run_peers+=(yade)
  command -v esysparticle > /dev/null && command -v mpirun > /dev/null && run_peers+=(esys)
  [ -x /usr/bin/time ] || run_peers=()
  for M in "${size_list[@]}"; do
    if [ "$M" = 40 ] || [ "$M" = 74 ]; then peer_sizes+=("$M"); else echo "peers: run_peers.sh has no step count for M = $M, skipped" >&2; fi
  done
  if [ ${#run_peers[@]} = 0 ]; then
    echo "peers: neither yade nor esysparticle (with mpirun and /usr/bin/time) is installed; to compare, install" >&2
    echo "       them first: apt-get install -y yade esys-particle time python3-numpy. Going on with cobeam only." >&2
  elif [ ${#peer_sizes[@]} = 0 ]; then
    run_peers=()
  else
    echo "peers: ${run_peers[*]} at M = ${peer_sizes[*]} (run_peers.sh, results in $work/results.jsonl)" >&2
  fi
fi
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
  if [ ${#run_peers[@]} -gt 0 ]; then
    BENCH_WORK="$work" "$peer_bench/run_peers.sh" "$rep" "${run_peers[*]}" "${peer_sizes[*]}" "${thread_list[*]}" || true
  fi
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
    code, M, T, _ = r["label"].split()  # "yade M=40 T=1 rep=1"
    if r.get("rc") != 0 or r.get("s_per_step") is None:
        failed += 1
        continue
    # Peak RSS: the process tree's sum (ESyS runs one process per rank), else time -v's maximum.
    rss_kb = r.get("tree_peak_rss_kB") or r.get("maxrss_kB") or 0
    groups[(code, int(M[2:]), int(T[2:]))].append((int(r["N"]), int(r["bonds"]), r["s_per_step"], rss_kb / 1024))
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
