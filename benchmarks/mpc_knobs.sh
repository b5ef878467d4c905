#!/usr/bin/env bash
# Does the pure-field planner (HNTFields-mpc) fail for want of search, or because of the field? Runs it with
# its default knobs and with one knob changed at a time (more samples, more patience, more steps, a longer
# horizon, more noise) on the suite's `full` models of two real maps (benchmarks/suite.sh --queries 50
# --epochs 40 must have trained them), the suite's 50 queries each, beside FMM for the hard subset.
# Writes benchmarks/results/mpc_knobs.json and mpc_knobs.md.
# Usage: benchmarks/mpc_knobs.sh [QUERIES (50)] [EPOCHS (40)]   (from the repository root)
set -euo pipefail
queries=${1:-50} epochs=${2:-40}
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data/movingai_hog2}
out=benchmarks/results/mpc_knobs
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/suite_scenes.sh"
configs=("default:" "samples32:samples=32" "patience8:patience=8" "steps2000:max_steps=2000"
         "samples32+patience8:samples=32 patience=8" "horizon6:horizon=6" "noise1:noise=1.0")
for entry in "den312d $data/mapf/den312d.map" "room-64-64-16 $data/mapf/room-64-64-16.map"; do
  read -r label scene <<< "$entry"
  model=$bin/suite-models/$(suite_model_key "$scene" full "--epochs $epochs").hnt
  [ -f "$model" ] || { echo "no suite model $model: run benchmarks/suite.sh --epochs $epochs first" >&2; exit 1; }
  for config in "${configs[@]}"; do
    name=${config%%:*} args=()
    for kv in ${config#*:}; do args+=(--set "$kv"); done
    echo "== $label: $name" >&2
    "$bin/ompl-hnt" bench "$scene" --model "$model" --queries "$queries" --planners HNTFields-mpc,FMM \
      "${args[@]}" --json > "$work/$label.$name.json"
  done
done
python3 - "$work" "$out" "$queries" "$epochs" "${configs[@]}" <<'PY'
import json, os, sys
work, out, queries, epochs, configs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
rows = []
for scene in ("den312d", "room-64-64-16"):
    for c in configs:
        name, sets = c.split(":", 1)
        p = json.load(open(os.path.join(work, f"{scene}.{name}.json")))["planners"]["HNTFields-mpc"]
        rows.append({"scene": scene, "config": name, "set": sets, "success_rate": p["success_rate"],
                     "hard_success_rate": p["hard"]["success_rate"], "time_median_s": p["time_median_s"]})
json.dump(rows, open(out + ".json.tmp", "w"), indent=2)
os.replace(out + ".json.tmp", out + ".json")
lines = ["# Pure-field MPC: search knobs against the field", "",
         f"Command: `benchmarks/mpc_knobs.sh {queries} {epochs}`. HNTFields-mpc on the suite's `full` model "
         f"({epochs} epochs), the suite's {queries} queries, one knob changed at a time (`--set`); hard: FMM path "
         ">= 1.5 x straight line. Defaults: samples 8, horizon 3, noise 0.6, patience 2, max_steps 600.", "",
         "| scene | config | success | hard success | median [ms] |", "|---|---|---:|---:|---:|"]
for r in rows:
    lines.append(f"| {r['scene']} | {r['config']} | {100*r['success_rate']:.0f}% | "
                 f"{100*r['hard_success_rate']:.0f}% | {1000*r['time_median_s']:.1f} |")
open(out + ".md.tmp", "w").write("\n".join(lines) + "\n")
os.replace(out + ".md.tmp", out + ".md")
print("\n".join(lines))
PY
