#!/usr/bin/env bash
# Arm workcells: one field per workcell, many queries. For a spherized arm (VAMP's models) and each of
# MotionBenchMaker's scene families, problem 1's scene is the workcell: the script trains one field on it, then
# plans, in one `ompl-hnt bench` process, the family's requests whose start and goal are free in that scene,
# topped up with random free pairs to QUERIES, with guided and pure-field HNTFields (and guided on the untrained
# control), RRTConnect, LazyPRM and BIT* (to its first solution) under the same exact validator, guided also in one
# planBatch call; every successful path is checked again
# with FCL. A second process measures BIT* and AIT* with and without the learned heuristic on the first
# INFORMED_QUERIES queries, travel time as the objective, 1 s each (time to the first solution, cost at 1 s).
# A family without a valid request in its first scene is said so and skipped.
# Per workcell the bench JSON and the training JSON go to benchmarks/results/workcell/ROBOT/, OMPL's log to
# $OMPL_HNT_BUILD/workcell-runs/ROBOT/;
# the summary to benchmarks/results/workcell/ROBOT/workcell.{json,md}.
# Usage: benchmarks/workcell.sh [ROBOT: ur5 | panda (ur5)] [QUERIES (100)] [EPOCHS (20)] [FAMILIES...]
#        (from the repository root, after scripts/setup; OMPL_HNT_BUILD: the folder holding ompl-hnt)
set -euo pipefail
robot=${1:-ur5} queries=${2:-100} epochs=${3:-20}
shift $(($# < 3 ? $# : 3))
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(box bookshelf_small bookshelf_thin table_pick table_under_pick)
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/$robot
limit=${WORKCELL_TIME_LIMIT:-5}
informed=${INFORMED_QUERIES:-20}
source "$(dirname "$0")/arm_robots.sh"
results=${WORKCELL_OUT:-benchmarks/results/workcell/$robot}
logs=$bin/workcell-runs/$robot  # OMPL's logs (for ompl_benchmark_statistics) stay in the build folder
mkdir -p "$logs"
cache=$bin/arm-models
mkdir -p "$results" "$cache"
train_args="--nodes 1000 --pairs 10000 --epochs $epochs"
for family in "${families[@]}"; do
  problems=$(problems_of "$family")
  out=$results/workcell_$family
  [ -f "$out.json" ] && [ -f "$out.informed.json" ] && continue
  scene=$problems/scene0001.yaml
  model=$cache/${robot}_${family}-$(printf '%s' "$train_args" | sha1sum | cut -c1-8).hnt
  [ -f "$model" ] || echo "== $robot $family: train on scene 1" >&2
  # shellcheck disable=SC2086
  train_cached "$model" "$scene" $train_args
  cp "$model.train.json" "$out.train.json"
  requests=()
  for r in "$problems"/request*.yaml; do requests+=(--request "$r"); done
  echo "== $robot $family: bench, $((${#requests[@]} / 2)) requests topped up to $queries queries" >&2
  if ! "$bin/ompl-hnt" bench "$scene" "${robot_args[@]}" --model "$model" "${requests[@]}" --skip-invalid-requests \
      --queries "$queries" --planners HNTFields,HNTFields-mpc,HNTFields@untrained,RRTConnect,LazyPRM,BITstar --batched HNTFields \
      --time-limit "$limit" --log "$logs/workcell_$family.log" --json > "$out.json.tmp" 2> "$out.err"; then
    if grep -q "none of the" "$out.err"; then
      echo "workcell.sh: $family: no request has a free start and goal in scene 1; skipped" >&2
      rm -f "$out.json.tmp" "$out.err" "$out.train.json"
      continue
    fi
    cat "$out.err" >&2
    exit 1
  fi
  mv "$out.json.tmp" "$out.json"
  rm -f "$out.err"
  echo "== $robot $family: informed planners, $informed queries, travel time" >&2
  "$bin/ompl-hnt" bench "$scene" "${robot_args[@]}" --model "$model" "${requests[@]}" --skip-invalid-requests \
    --queries "$informed" --objective time --planners BITstar,BITstar-learned,AITstar,AITstar-learned \
    --time-limit 1 --batched none --json > "$out.informed.json.tmp"
  mv "$out.informed.json.tmp" "$out.informed.json"
done
python3 benchmarks/workcell_summary.py "$results" "$name" "benchmarks/workcell.sh $robot $queries $epochs" "$limit"
