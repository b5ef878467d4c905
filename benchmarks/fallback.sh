#!/usr/bin/env bash
# HNTFields with and without its sampling fallback (parameter `fallback`) beside RRTConnect on one
# MotionBenchMaker family, workcell.sh's protocol: one field trained on the family's first scene (1,000 nodes,
# 10,000 pairs, 20 epochs), the family's valid requests topped up to QUERIES, a 2 s limit.
# Results: OUT/FAMILY_fallbackF.json (bench JSON, F = 1 and 0).
# Usage: benchmarks/fallback.sh BIN OUT [ROBOT (ur5)] [FAMILY (cage)] [QUERIES (100)]
#        (BIN: the folder holding ompl-hnt, from the repository root)
set -euo pipefail
bin=$1 out=$2 robot=${3:-ur5} family=${4:-cage} queries=${5:-100}
data=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/$robot
source "$(dirname "$0")/arm_robots.sh"
mkdir -p "$out" "$bin/arm-models"
problems=$(problems_of "$family")
model=$bin/arm-models/${robot}_${family}_fallback.hnt
train_cached "$model" "$problems/scene0001.yaml" --nodes 1000 --pairs 10000 --epochs 20
requests=()
for r in "$problems"/request*.yaml; do requests+=(--request "$r"); done
for fallback in 1 0; do
  echo "== $robot $family: fallback=$fallback" >&2
  "$bin/ompl-hnt" bench "$problems/scene0001.yaml" "${robot_args[@]}" --model "$model" "${requests[@]}" \
    --skip-invalid-requests --queries "$queries" --planners HNTFields,RRTConnect --time-limit 2 --batched none \
    --set "fallback=$fallback" --json > "$out/${family}_fallback$fallback.json"
done
