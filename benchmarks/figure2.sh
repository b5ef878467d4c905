#!/usr/bin/env bash
# The paper's Figure 2 from the suite's cached models: for rooms3x3 and room-64-64-16, the learned speed
# 1/|grad T| and T contours of `full`, `pde` and `roadmap` beside FMM's, for one goal per scene.
# Usage (after benchmarks/suite.sh trained them): benchmarks/figure2.sh [TRAIN_ARGS]
#   TRAIN_ARGS: the suite's training arguments ("--epochs 10" for `suite.sh --epochs 10`; "" for the defaults)
# Writes benchmarks/results/figures/figure2_SCENE_MODE.png. OMPL_HNT_BUILD as for suite.sh.
set -euo pipefail
train_args=${1-}
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data/movingai_hog2}
source "$(dirname "$0")/suite_scenes.sh"
declare -A goals=([rooms3x3]="5,5" [room-64-64-16]="10.5,10.5")
for entry in "${suite_scenes[@]}"; do
  read -r label scene <<< "$entry"
  [ -n "${goals[$label]-}" ] || continue
  for mode in full pde roadmap; do
    model=$bin/suite-models/$(suite_model_key "$scene" "$mode" "$train_args").hnt
    [ -f "$model" ] || { echo "$label $mode: no cached model $model (run benchmarks/suite.sh first)" >&2; exit 1; }
    "$bin/ompl-hnt" render "$scene" --model "$model" --goal "${goals[$label]}" \
      --png "benchmarks/results/figures/figure2_${label}_${mode}.png"
  done
done
