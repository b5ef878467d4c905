#!/usr/bin/env bash
# Where the field breaks as maps grow: for each scene (room counts 4 to 1,024) and each training, trains a field,
# measures its accuracy against FMM (`ompl-hnt eval`) and, in one bench process per scene, pure-field MPC
# (HNTFields-mpc), field-first inference (HNTFields-field: MPC on T, the roadmap only where it stalls) on the
# trained fields and field-first on the untrained control (100 steps, the same roadmap) over the same queries.
# Writes experiments/results/field_scaling/SCENE_LABEL.json per scene and field_scaling.{json,md}.
#   experiments/field_scaling.sh [QUERIES] [TIME_LIMIT]    (defaults 100 queries, 2 s: mpc's failures cost the limit)
# Scenes: SCALING_SCENES (one per line: LABEL ROOMS SCENE), trainings: SCALING_TRAININGS (LABEL TRAIN_ARGS...).
# OMPL_HNT names the binary (default build/ompl-hnt); SCALING_KEEP, a folder, keeps the models (LABEL_TRAINING.hnt).
set -euo pipefail
queries=${1:-100}
limit=${2:-2}
ompl_hnt=${OMPL_HNT:-build/ompl-hnt}
data=${OMPL_HNT_DATA:-../shared/data}
out=${SCALING_OUT:-experiments/results/field_scaling}
mkdir -p "$out"
scenes=${SCALING_SCENES:-"rooms2x2 4 gen:rooms2d?rows=2&cols=2&seed=1
rooms4x4 16 gen:rooms2d?rows=4&cols=4&seed=1
rooms8x8 64 gen:rooms2d?rows=8&cols=8&seed=1
64room 64 $data/movingai_hog2/rooms/64room_000.map
rooms16x16 256 gen:rooms2d?rows=16&cols=16&seed=1
32room 256 $data/movingai_hog2/rooms/32room_000.map
16room 1024 $data/movingai_hog2/rooms/16room_000.map"}
trainings=${SCALING_TRAININGS:-"default"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
while read -r scene_label rooms scene; do
  [ -n "$scene_label" ] || continue
  models=() planners=FMM
  first=""
  while read -r label args; do
    [ -n "$label" ] || continue
    model="$work/${scene_label}_$label.hnt"
    echo "== $scene_label ($rooms rooms): train $label $args" >&2
    # shellcheck disable=SC2086
    "$ompl_hnt" train "$scene" --out "$model" $args --json > "$work/$label.train.json"
    "$ompl_hnt" eval "$scene" --model "$model" --pairs 400 --goals 40 --json > "$work/$label.eval.json"
    [ -n "$first" ] || first=$model
    models+=(--extra-model "$label=$model")
    planners="$planners,HNTFields-mpc@$label,HNTFields-field@$label"
  done <<< "$trainings"
  [ -z "${SCALING_KEEP:-}" ] || { mkdir -p "$SCALING_KEEP"; cp "$work/${scene_label}"_*.hnt* "$SCALING_KEEP"/; }
  planners="$planners,HNTFields-field@untrained"
  echo "== $scene_label: bench $queries queries, $planners" >&2
  "$ompl_hnt" bench "$scene" --model "$first" "${models[@]}" --queries "$queries" --time-limit "$limit" \
    --planners "$planners" --batched none --json > "$work/bench.json"
  python3 - "$work" "$scene_label" "$rooms" "$scene" "$out/$scene_label.json" <<'PY'
import json, os, sys
work, label, rooms, scene, out = sys.argv[1:6]
bench = json.load(open(os.path.join(work, "bench.json")))
rows = []
for name in sorted(f[:-len(".train.json")] for f in os.listdir(work) if f.endswith(".train.json")):
    train = json.load(open(os.path.join(work, name + ".train.json")))
    rows.append({"training": name, "train": train, "eval": json.load(open(os.path.join(work, name + ".eval.json"))),
                 "mpc": bench["planners"]["HNTFields-mpc@" + name], "field": bench["planners"]["HNTFields-field@" + name]})
    os.remove(os.path.join(work, name + ".train.json"))
json.dump({"scene": scene, "label": label, "rooms": int(rooms), "queries": bench["queries"],
           "hard_queries": bench["hard_queries"], "time_limit_s": bench["time_limit_s"], "trainings": rows,
           "untrained_field": bench["planners"]["HNTFields-field@untrained"], "fmm": bench["planners"]["FMM"]},
          open(out + ".tmp", "w"), indent=1)
os.replace(out + ".tmp", out)
PY
done <<< "$scenes"
python3 experiments/field_scaling_table.py "$out" "experiments/field_scaling.sh $queries $limit" > "$out/field_scaling.md.tmp"
mv "$out/field_scaling.md.tmp" "$out/field_scaling.md"
cat "$out/field_scaling.md"
