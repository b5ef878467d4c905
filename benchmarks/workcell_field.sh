#!/usr/bin/env bash
# What the trained field adds in an arm workcell: guided, field-first and pure-field mpc HNTFields on
# workcell.sh's field (trained here unless cached; workcell.sh's training is 100 steps, as many as the
# control's) and on the untrained control (the same roadmap, the network trained for 100 steps), in one
# `ompl-hnt bench` process per workcell, over workcell.sh's queries (the family's requests free in problem 1's
# scene, topped up with random free pairs), the exact motion check.
# Per workcell the bench JSON and a table go to benchmarks/results/workcell/ROBOT/NAME_FAMILY.{json,md}.
# WORKCELL_TRAIN_ARGS (workcell.sh's "--nodes 1000 --pairs 10000 --epochs 20") trains another field, cached as
# workcell.sh caches its own; WORKCELL_FIELD_NAME (field) is NAME.
# Usage: benchmarks/workcell_field.sh [ROBOT: ur5 | panda (ur5)] [QUERIES (100)] [FAMILIES...]
#        (from the repository root, after scripts/setup; OMPL_HNT_BUILD: the folder holding ompl-hnt)
set -euo pipefail
robot=${1:-ur5} queries=${2:-100}
shift $(($# < 2 ? $# : 2))
families=("$@")
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/$robot
limit=${WORKCELL_TIME_LIMIT:-5}
source "$(dirname "$0")/arm_robots.sh"
[ ${#families[@]} -gt 0 ] || families=("${workcell_families[@]}")
results=${WORKCELL_OUT:-benchmarks/results/workcell/$robot}
train_args=${WORKCELL_TRAIN_ARGS:-"--nodes 1000 --pairs 10000 --epochs 20"}
mkdir -p "$results" "$bin/arm-models"
for family in "${families[@]}"; do
  problems=$(problems_of "$family")
  model=$(workcell_model "$family" "$train_args")
  [ -f "$model" ] || echo "== $robot $family: train on scene 1 ($train_args)" >&2
  # shellcheck disable=SC2086
  train_cached "$model" "$problems/scene0001.yaml" $train_args
  requests=()
  for r in "$problems"/request*.yaml; do requests+=(--request "$r"); done
  out=$results/${WORKCELL_FIELD_NAME:-field}_$family
  echo "== $robot $family: trained and untrained field, $queries queries" >&2
  "$bin/ompl-hnt" bench "$problems/scene0001.yaml" "${robot_args[@]}" --model "$model" "${requests[@]}" \
    --skip-invalid-requests --queries "$queries" --time-limit "$limit" --batched none --json \
    --planners HNTFields,HNTFields@untrained,HNTFields-field,HNTFields-field@untrained,HNTFields-mpc,HNTFields-mpc@untrained \
    > "$out.json.tmp"
  mv "$out.json.tmp" "$out.json"
  python3 benchmarks/bench_table.py "$out.json" "$model.train.json" "$name, $family workcell: the trained field and the untrained control" \
    "WORKCELL_TIME_LIMIT=$limit${WORKCELL_TRAIN_ARGS:+ WORKCELL_TRAIN_ARGS='$train_args' WORKCELL_FIELD_NAME=${WORKCELL_FIELD_NAME:-field}} benchmarks/workcell_field.sh $robot $queries $family" > "$out.md.tmp"
  mv "$out.md.tmp" "$out.md"
done
