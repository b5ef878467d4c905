#!/usr/bin/env bash
# The paper's Figure 3 from the suite's cached models: for rooms3x3 and room-64-64-16, every planner's path
# (guided HNTFields, pure-field mpc on `full`, `pde`, `roadmap` and `eikonal`, RRTConnect, LazyPRM, FMM) for
# the first hard query of ten (seed 2), over FMM's speed field.
# Usage (after benchmarks/suite.sh trained them): benchmarks/figure3.sh [TRAIN_ARGS]   (as for figure2.sh)
# Writes benchmarks/results/figures/figure3_SCENE.png. OMPL_HNT_BUILD as for suite.sh.
set -euo pipefail
train_args=${1-}
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data/movingai_hog2}
source "$(dirname "$0")/suite_scenes.sh"
planners=HNTFields,HNTFields-mpc,HNTFields-mpc@pde,HNTFields-mpc@roadmap,HNTFields-mpc@eikonal
planners+=,RRTConnect,LazyPRM,FMM
for entry in "${suite_scenes[@]}"; do
  read -r label scene <<< "$entry"
  case $label in rooms3x3|room-64-64-16) ;; *) continue ;; esac
  extra=()
  for mode in full pde roadmap eikonal; do
    model=$bin/suite-models/$(suite_model_key "$scene" "$mode" "$train_args").hnt
    [ -f "$model" ] || { echo "$label $mode: no cached model $model (run benchmarks/suite.sh first)" >&2; exit 1; }
    if [ "$mode" = full ]; then extra+=(--model "$model"); else extra+=(--extra-model "$mode=$model"); fi
  done
  "$bin/ompl-hnt" bench "$scene" "${extra[@]}" --queries 10 --seed 2 \
    --planners "$planners" --paths-png "benchmarks/results/figures/figure3_$label.png" > /dev/null
done
