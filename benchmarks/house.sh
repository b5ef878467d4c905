#!/usr/bin/env bash
# The 3D multi-room benchmark (the stand-in for the paper's Gibson scenes): the TurtleBot3 house as an SDF
# world, a ball of radius 0.2 m flying through it (its centre 0.2 m above the floor and 0.2 m below the 2.5 m
# wall tops, over the furniture and through the doors), the default training, then one `ompl-hnt bench`
# process on QUERIES random queries across rooms (the roadmap's shortcut route at least 1.5 times the straight
# line): guided and pure-field HNTFields, both also on the untrained control, RRTConnect, LazyPRM and FMM on a
# 3D grid, 10 s each, guided also in one planBatch call.
# Results: benchmarks/results/house/house.{json,train.json,md}; OMPL's log in $OMPL_HNT_BUILD/house-runs/.
# Usage: benchmarks/house.sh [QUERIES (100)]
#        (from the repository root, after scripts/setup; OMPL_HNT_BUILD: the folder holding ompl-hnt)
set -euo pipefail
queries=${1:-100}
bin=${OMPL_HNT_BUILD:-build}
house=${OMPL_HNT_DATA:-../shared/data}/turtlebot3_house/turtlebot3_house/model.sdf
results=${HOUSE_OUT:-benchmarks/results/house}
robot_args=(--robot-radius 0.2)
source "$(dirname "$0")/train_cached.sh"
mkdir -p "$results" "$bin/house-models" "$bin/house-runs"
model=$bin/house-models/house.hnt
[ -f "$model" ] || echo "== house: train (default settings)" >&2
train_cached "$model" "$house"
cp "$model.train.json" "$results/house.train.json"
echo "== house: bench, $queries queries across rooms" >&2
"$bin/ompl-hnt" bench "$house" "${robot_args[@]}" --model "$model" --queries "$queries" --min-detour 1.5 \
  --planners HNTFields,HNTFields-mpc,HNTFields@untrained,HNTFields-mpc@untrained,RRTConnect,LazyPRM,FMM \
  --batched HNTFields --time-limit 10 --log "$bin/house-runs/house.log" --json > "$results/house.json.tmp"
mv "$results/house.json.tmp" "$results/house.json"
python3 benchmarks/bench_table.py "$results/house.json" "$results/house.train.json" \
  "TurtleBot3 house: a 0.2 m ball across rooms in 3D" "benchmarks/house.sh $queries" > "$results/house.md"
cat "$results/house.md"
