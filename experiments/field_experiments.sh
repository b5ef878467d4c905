#!/usr/bin/env bash
# Trains and evaluates time fields side by side, one configuration per line, and writes
# experiments/results/NAME.json and NAME.md (NAME may name a folder: field_blocks/den312d). Each line of a configuration file: a label, then `ompl-hnt train`
# arguments (EPOCHS unless they name --epochs). Usage (from the repository root after scripts/setup):
#   experiments/field_experiments.sh [SCENE] [EPOCHS] [CONFIGS] [NAME] [QUERIES]
# defaults: the 3x3 rooms, 100 epochs (the default training), experiments/configs/field_modes.configs, field_modes/rooms3x3
# (experiments/configs/field_sweep.configs with 60 epochs and NAME field_sweep/rooms3x3 is the architecture/schedule sweep).
# QUERIES > 0 also runs pure-field MPC (HNTFields-mpc) on every model over the same QUERIES random queries
# in one bench process (FMM beside it marks the hard ones), for the planner's success beside the field's
# accuracy. OMPL_HNT names the binary (default build/ompl-hnt).
set -euo pipefail
scene=${1:-"gen:rooms2d?rows=3&cols=3&seed=1"}
epochs=${2:-100}
config_file=${3:-experiments/configs/field_modes.configs}
out=experiments/results/${4:-field_modes/rooms3x3}
mkdir -p "$(dirname "$out")"
queries=${5:-0}
ompl_hnt=${OMPL_HNT:-build/ompl-hnt}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mapfile -t configs < <(grep -v '^#' "$config_file" | grep -v '^$')
echo "[" > "$work/rows.json"
first=1
for config in "${configs[@]}"; do
  read -r label args <<< "$config"
  # a configuration's own --epochs (for a different pair count at the same step count) wins
  [[ " $args " == *" --epochs "* ]] || args="--epochs $epochs $args"
  echo "== $label: $args" >&2
  # shellcheck disable=SC2086
  "$ompl_hnt" train "$scene" --out "$work/$label.hnt" $args --json > "$work/train.json"
  "$ompl_hnt" eval "$scene" --model "$work/$label.hnt" --pairs 400 --goals 40 --json > "$work/eval.json"
  [ $first -eq 1 ] || echo "," >> "$work/rows.json"
  first=0
  printf '{"label": "%s", "args": "%s", "train": %s, "eval": %s}\n' "$label" "$args" \
    "$(cat "$work/train.json")" "$(cat "$work/eval.json")" >> "$work/rows.json"
done
echo "]" >> "$work/rows.json"
if [ "$queries" -gt 0 ]; then
  models=() planners=FMM
  for config in "${configs[@]}"; do
    read -r label _ <<< "$config"
    models+=(--extra-model "$label=$work/$label.hnt")
    planners="$planners,HNTFields-mpc@$label"
  done
  read -r first_label _ <<< "${configs[0]}"
  echo "== bench: $queries queries, $planners" >&2
  "$ompl_hnt" bench "$scene" --model "$work/$first_label.hnt" "${models[@]}" --queries "$queries" \
    --planners "$planners" --json > "$work/bench.json"
  python3 - "$work/rows.json" "$work/bench.json" <<'PY'
import json, sys
rows, bench = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
for r in rows:
    r["mpc"] = dict(bench["planners"]["HNTFields-mpc@" + r["label"]], queries=bench["queries"],
                    hard_queries=bench["hard_queries"])
json.dump(rows, open(sys.argv[1], "w"), indent=1)
PY
fi
cp "$work/rows.json" "$out.json.tmp" && mv "$out.json.tmp" "$out.json"
python3 experiments/field_table.py "$out.json" "$scene" "$epochs" "'$scene'" "$epochs" "$config_file" "${4:-field_modes/rooms3x3}" \
  $([ "$queries" -gt 0 ] && echo "$queries" || true) > "$out.md.tmp"
mv "$out.md.tmp" "$out.md"
cat "$out.md"
