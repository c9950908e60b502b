#!/usr/bin/env bash
# Size effect of the macro E and nu for fixed micro parameters (silica: E_mu = 220 GPa, r_mu = 0.722,
# the paper's values) on the production packing statistics of examples/01_silica_cte: Lubachevsky-
# Stillinger spheres, phi = 0.60, uniform radii +-20 %, bonded to Z = 6.2. One `cobeam tensile` per size
# (static solver, x, y and z), a table at the end.
# Usage: bench/calibration_size_effect.sh [particles ...]   (default: 5000 20000 100000 700000)
# The 700k size spends about 11 min packing (LS) and a few minutes in the three static tensile tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/cobeam
[ -x "$bin" ] || { echo "build first: cmake -S . -B build && cmake --build build" >&2; exit 2; }
out=${BENCH_OUT:-out/bench_size_effect}
mkdir -p "$out"
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(5000 20000 100000 700000)
for n in "${sizes[@]}"; do
  /usr/bin/time -v -o "$out/time_$n.txt" \
    "$bin" tensile examples/01_silica_cte/case.toml --quiet --out "$out/n_$n" --set packing.ls.particles="$n"
done
/usr/bin/python3 - "$out" "${sizes[@]}" <<'PY'
import json, re, sys
out, sizes = sys.argv[1], sys.argv[2:]
print(f"{'particles':>10} {'Z':>6} {'E (GPa)':>9} {'E aniso %':>9} {'nu':>7} {'nu spread':>9} {'seconds':>8} {'peak MB':>8}")
for n in sizes:
    j = json.load(open(f"{out}/n_{n}/tensile.json"))
    e = j["youngs_modulus_xyz"]; nu = j["poisson_ratio_xyz"]
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(f"{out}/time_{n}.txt").read())
    p = j["packing"]
    print(f"{p['particles']:>10} {p.get('coordination', float('nan')):>6.2f} {j['youngs_modulus']/1e9:>9.2f} "
          f"{100*(max(e)-min(e))/j['youngs_modulus']:>9.2f} {j['poisson_ratio']:>7.4f} {max(nu)-min(nu):>9.4f} "
          f"{j['wall_seconds']:>8.1f} {int(rss.group(1))/1024 if rss else float('nan'):>8.0f}")
PY
