#!/usr/bin/env bash
# The 10-DOF mobile manipulator: Spot with its arm (VAMP's sphere model) on a planar base (x, y, theta; the
# SRDF data/robots/spotarm_mobile.srdf) in the TurtleBot3 house. One field trained on the whole-body space,
# then one `ompl-hnt bench` process: the pick-and-place request (data/robots/spotarm_house_pick_place.yaml:
# the gripper over a table in one room to over a table two rooms away) and QUERIES random free whole-body
# queries across the house, with guided HNTFields (also on the untrained control), RRTConnect and LazyPRM
# under the same exact validator, 10 s each, guided also in one planBatch call; every
# successful path checked again with FCL. Then the pick-and-place planned once more and drawn from above.
# Results: benchmarks/results/mobile/mobile.{json,train.json,md}, mobile_pick_place.png; OMPL's log in
# $OMPL_HNT_BUILD/mobile-runs/.
# Usage: benchmarks/mobile.sh [QUERIES (100)] [EPOCHS (50)]
#        (from the repository root, after scripts/setup; OMPL_HNT_BUILD: the folder holding ompl-hnt)
set -euo pipefail
queries=${1:-100} epochs=${2:-50}
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data}
house=$data/turtlebot3_house/turtlebot3_house/model.sdf
request=data/robots/spotarm_house_pick_place.yaml
results=${MOBILE_OUT:-benchmarks/results/mobile}
robot_args=(--robot "$data/vamp_mbm/spotarm/spotarm_spherized.urdf" --srdf data/robots/spotarm_mobile.srdf)
source "$(dirname "$0")/train_cached.sh"
mkdir -p "$results" "$bin/mobile-models" "$bin/mobile-runs"
train_args="--nodes 3000 --pairs 20000 --epochs $epochs"
model=$bin/mobile-models/spot_house-$(printf '%s' "$train_args" | sha1sum | cut -c1-8).hnt
[ -f "$model" ] || echo "== mobile: train ($train_args)" >&2
# shellcheck disable=SC2086
train_cached "$model" "$house" $train_args
cp "$model.train.json" "$results/mobile.train.json"
echo "== mobile: bench, the pick-and-place and $queries random queries" >&2
"$bin/ompl-hnt" bench "$house" "${robot_args[@]}" --model "$model" --request "$request" \
  --queries $((queries + 1)) --planners HNTFields,HNTFields@untrained,RRTConnect,LazyPRM \
  --batched HNTFields --time-limit 10 --log "$bin/mobile-runs/mobile.log" --json > "$results/mobile.json.tmp"
mv "$results/mobile.json.tmp" "$results/mobile.json"
"$bin/ompl-hnt" plan "$house" "${robot_args[@]}" --model "$model" --request "$request" \
  --arm-png "$results/mobile_pick_place.png" --json > "$results/mobile_pick_place.json"
python3 benchmarks/bench_table.py "$results/mobile.json" "$results/mobile.train.json" \
  "Spot with its arm in the TurtleBot3 house: 10-DOF whole-body queries" \
  "benchmarks/mobile.sh $queries $epochs" > "$results/mobile.md"
cat "$results/mobile.md"
