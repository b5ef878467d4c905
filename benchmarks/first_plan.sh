#!/usr/bin/env bash
# Time from `ompl-hnt train` to the first successful plan, per suite scene and the house: the default training
# starts; as soon as its first checkpoint (the roadmap, the pairs and 100 steps) is on disk, `bench` plans
# QUERIES random queries with guided HNTFields on it while training goes on; then the training is stopped.
# Results: OUT.json and OUT.md.
# Usage: benchmarks/first_plan.sh OUT [QUERIES (20)]   (from the repository root; OMPL_HNT_BUILD: the folder
#        holding ompl-hnt, build/ by default)
set -euo pipefail
out=$1 queries=${2:-20}
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data}/movingai_hog2
source "$(dirname "$0")/suite_scenes.sh"
scenes=("${suite_scenes[@]}"
        "house ${OMPL_HNT_DATA:-../shared/data}/turtlebot3_house/turtlebot3_house/model.sdf")
work=$(mktemp -d)
rows=()
for entry in "${scenes[@]}"; do
  label=${entry%% *} scene=${entry#* }
  robot=()
  [ "$label" = house ] && robot=(--robot-radius 0.2)
  model=$work/$label.hnt
  start=$(date +%s.%N)
  "$bin/ompl-hnt" train "$scene" "${robot[@]}" --out "$model" 2> "$work/$label.train.log" &
  trainer=$!
  until [ -f "$model" ] || ! kill -0 "$trainer" 2>/dev/null; do sleep 0.2; done
  usable=$(echo "$(date +%s.%N) - $start" | bc)
  "$bin/ompl-hnt" bench "$scene" "${robot[@]}" --model "$model" --queries "$queries" --planners HNTFields \
    --batched none --json > "$work/$label.bench.json"
  planned=$(echo "$(date +%s.%N) - $start" | bc)
  kill "$trainer" 2>/dev/null || true
  wait "$trainer" 2>/dev/null || true
  steps=$(grep -o "a usable model after [0-9]* steps" "$work/$label.train.log" | head -1 | grep -o "[0-9]*" || echo "")
  rows+=("$(python3 -c "import json,sys; b=json.load(open(sys.argv[1])); p=b['planners']['HNTFields']
print(json.dumps({'scene': sys.argv[2], 'checkpoint_steps': int(sys.argv[3] or 0), 'model_s': float(sys.argv[4]),
 'first_plans_s': float(sys.argv[5]), 'queries': b['queries'], 'success_rate': p['success_rate'],
 'time_median_s': p['time_median_s']}))" "$work/$label.bench.json" "$label" "$steps" "$usable" "$planned")")
  echo "== $label: model after ${usable} s, $queries plans done after ${planned} s" >&2
done
printf '%s\n' "${rows[@]}" | python3 -c "
import json, sys
rows = [json.loads(l) for l in sys.stdin if l.strip()]
out = sys.argv[1]
json.dump(rows, open(out + '.json', 'w'), indent=1)
with open(out + '.md', 'w') as f:
    f.write('From \`ompl-hnt train\` (the default training) to the first plans: \`benchmarks/first_plan.sh\`. '
            'The model is the first checkpoint (roadmap, pairs, 100 steps); bench plans on it while training goes on.\n\n'
            '| scene | model on disk | first ' + str(rows[0]['queries']) + ' plans done | guided success | median |\n|---|---:|---:|---:|---:|\n')
    for r in rows:
        f.write(f\"| {r['scene']} | {r['model_s']:.1f} s | {r['first_plans_s']:.1f} s | {100 * r['success_rate']:.0f} % | {1e3 * r['time_median_s']:.1f} ms |\n\")
print(open(out + '.md').read())
" "$out"
rm -r "$work"
