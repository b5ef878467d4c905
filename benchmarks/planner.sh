#!/usr/bin/env bash
# Trains the default model of each scene (cached in build/models/), runs `ompl-hnt bench` with 100 queries
# (every planner on the same queries in one process), the batched planner, and the informed-heuristic demo,
# and writes benchmarks/results/planner/planner.json and planner.md. OMPL's benchmark logs go to build/models/.
# Usage: benchmarks/planner.sh [QUERIES]   (run from the repository root after scripts/setup)
set -euo pipefail
queries=${1:-100}
out=benchmarks/results/planner/planner
bin=${OMPL_HNT_BUILD:-build}
models=$bin/models
mkdir -p "$models"
scenes=("rooms3x3 gen:rooms2d?rows=3&cols=3&seed=1"
        "room-64-64-16 ../shared/data/movingai_hog2/mapf/room-64-64-16.map")
planners=HNTFields,HNTFields-mpc,HNTFields-gradient,RRTConnect,LazyPRM,FMM
echo "{" > "$models/planner.json"
for entry in "${scenes[@]}"; do
  read -r label scene <<< "$entry"
  model=$models/$label.hnt
  if [ ! -f "$model" ]; then
    echo "== train $label" >&2
    "$bin/ompl-hnt" train "$scene" --out "$model" --json > "$models/$label.train.json"
  fi
  echo "== bench $label" >&2
  "$bin/ompl-hnt" bench "$scene" --model "$model" --queries "$queries" --planners "$planners" \
    --log "$models/$label.log" --json > "$models/$label.bench.json"
  printf '"%s": {"train": %s, "bench": %s},\n' "$label" "$(cat "$models/$label.train.json")" \
    "$(cat "$models/$label.bench.json")" >> "$models/planner.json"
done
echo "== informed heuristic" >&2
"$bin/demos/informed_heuristic" "gen:rooms2d?rows=3&cols=3&seed=1" "$models/rooms3x3.hnt" 1.0 > "$models/informed.txt"
python3 - "$models/informed.txt" >> "$models/planner.json" <<'PY'
import json, sys
rows = [l.split() for l in open(sys.argv[1]).read().splitlines()[1:]]
print('"informed_heuristic": ' + json.dumps([{"planner": r[0], "heuristic": " ".join(r[1:-2]),
      "first_solution_s": r[-2], "final_cost": float(r[-1])} for r in rows]) + "}")
PY
cp "$models/planner.json" "$out.json.tmp" && mv "$out.json.tmp" "$out.json"
python3 - "$out.json" "$queries" > "$out.md.tmp" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print(f"# Planners side by side\n\n{sys.argv[2]} random free queries per scene (seed 1), 10 s limit, every planner "
      "on the same queries in one `ompl-hnt bench` process (ompl::tools::Benchmark). Success: exact, valid under "
      "the exact motion validator, within the limit. RRTConnect and LazyPRM times include OMPL's default "
      "simplification; HNTFields paths are shortcut inside the planner; FMM is the near-geodesic reference "
      "(length ratio over queries both solved). Hard: FMM path >= 1.5 x straight line. Batched: all queries in "
      "one `planBatch` call. Models: default `ompl-hnt train`. Command: `benchmarks/planner.sh`\n")
for label, r in d.items():
    if label == "informed_heuristic":
        continue
    b, t = r["bench"], r["train"]
    print(f"## {label}\n\nModel: {t['train_time_s']:.0f} s of training ({t['steps']} steps, {t['step_ms']:.0f} ms/step), "
          f"{t['roadmap_nodes']} roadmap nodes. {b['queries']} queries, {b['hard_queries']} hard.\n")
    print("| planner | success | hard success | median [ms] | mean ± sd [ms] | length | vs FMM | batched [ms/query] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, p in b["planners"].items():
        hard = f"{100*p['hard']['success_rate']:.0f}%" if p.get("hard") else "-"
        ratio = f"{p['length_ratio_fmm_mean']:.3f}" if p["length_ratio_fmm_mean"] is not None else "-"
        batched = f"{1000*p['batched_time_per_query_s']:.2f}" if "batched_time_per_query_s" in p else "-"
        print(f"| {name} | {100*p['success_rate']:.0f}% | {hard} | {1000*p['time_median_s']:.2f} | "
              f"{1000*p['time_mean_s']:.2f} ± {1000*p['time_sd_s']:.2f} | {p['length_mean']:.2f} | {ratio} | {batched} |")
    print()
print("## Learned heuristic in OMPL's informed planners (3×3 rooms, one corner-to-corner query, 1 s)\n")
print("| planner | heuristic | first solution [s] | cost after 1 s |\n|---|---|---:|---:|")
for r in d["informed_heuristic"]:
    print(f"| {r['planner']} | {r['heuristic']} | {r['first_solution_s']} | {r['final_cost']:.3f} |")
PY
mv "$out.md.tmp" "$out.md"
cat "$out.md"
