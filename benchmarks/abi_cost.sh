#!/usr/bin/env bash
# What the default Eigen ABI costs (issue 26): two builds side by side on one host, alternating, ROUNDS times:
# the training step (ompl_hnt_step_costs) and planning (ompl-hnt bench, guided and pure-field mpc, 100 queries
# on the 3x3 rooms with one model). BEFORE is a build whose whole library was compiled with -march=native
# (git 0a972bf), AFTER one with only the product kernel so compiled. The model is trained by BEFORE (format 2,
# which both read).
# Usage: benchmarks/abi_cost.sh BEFORE_BUILD AFTER_BUILD [OUT_PREFIX] [ROUNDS]
set -euo pipefail
before=$1 after=$2 out=${3:-benchmarks/results/abi_cost/abi_cost} rounds=${4:-2}
scene="gen:rooms2d?rows=3&cols=3&seed=1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$(dirname "$out")"
"$before/ompl-hnt" train "$scene" --pairs 20000 --epochs 20 --out "$work/model.hnt" > /dev/null 2>&1
for r in $(seq "$rounds"); do
  for side in before after; do
    build=${!side}
    echo "round $r: $side" >&2
    "$build/benchmarks/ompl_hnt_step_costs" --out "$work/step_${side}_$r" > /dev/null 2>&1
    "$build/ompl-hnt" bench "$scene" --model "$work/model.hnt" --queries 100 --time-limit 10 \
      --planners HNTFields,HNTFields-mpc --json > "$work/bench_${side}_$r.json" 2>/dev/null
  done
done
python3 - "$work" "$rounds" "$out" "$*" "$(grep -m1 -o 'avx512f' /proc/cpuinfo || echo 'no avx512f')" <<'PY'
import json, statistics, sys
work, rounds, out, args, cpu = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
rows = {}
for side in ("before", "after"):
    for r in range(1, rounds + 1):
        for s in json.load(open(f"{work}/step_{side}_{r}.json")):
            key = f"training step, {s['dimension']}D, {s['blocks']} block{'s' if s['blocks'] > 1 else ''} [ms]"
            rows.setdefault(key, {}).setdefault(side, []).append(s["step_ms"])
        for name, p in json.load(open(f"{work}/bench_{side}_{r}.json"))["planners"].items():
            rows.setdefault(f"{name} median query [ms]", {}).setdefault(side, []).append(1e3 * p["time_median_s"])
            if "batched_time_per_query_s" in p:
                rows.setdefault(f"{name} planBatch per query [ms]", {}).setdefault(side, []).append(
                    1e3 * p["batched_time_per_query_s"])
table = {k: {s: statistics.median(v) for s, v in sides.items()} for k, sides in rows.items()}
json.dump({"command": f"benchmarks/abi_cost.sh {args}", "host": cpu, "rounds": rounds, "raw": rows,
           "median": table}, open(out + ".json", "w"), indent=2)
with open(out + ".md", "w") as md:
    md.write(f"# What the default Eigen ABI costs\n\nCommand: `benchmarks/abi_cost.sh {args}` (host: {cpu}; "
             f"median of {rounds} alternating rounds per side, one process per measurement). Before: the whole "
             "library built with -march=native; after: only the product kernel (src/nn/NativeProducts.cpp).\n\n"
             "| measure | before | after | after / before |\n|---|---:|---:|---:|\n")
    for k, v in table.items():
        md.write(f"| {k} | {v['before']:.2f} | {v['after']:.2f} | {v['after'] / v['before']:.2f} |\n")
print(open(out + ".md").read())
PY
