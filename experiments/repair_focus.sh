#!/usr/bin/env bash
# How a repair (train --from) should spend its pairs: the share of their start nodes drawn where the edit is
# (--repair-focus), and its learning rate, against a fresh training's accuracy (ompl-hnt eval, 2,000 pairs, 20
# goals) on two edits of benchmarks/scene_edits.py at 30 epochs: room-64-64-8 with a wall opened, the 3x3 rooms
# with a door closed (and a second fresh training of it, another seed: the spread between two fresh fields).
# Prints one line per model: label, median error %, direction agreement %.
# Usage: experiments/repair_focus.sh PREFIX OUT   (PREFIX: an installed copy; OUT: a scratch folder)
set -euo pipefail
bin=$1/bin/ompl-hnt
out=$2
mkdir -p "$out"
export PYTHONPATH=$1/lib/python3.11/site-packages
python3 - "$out" <<'PY'
import sys
sys.path.insert(0, "benchmarks")
import scene_edits as se
out = sys.argv[1]
text = open(se.MAP).read()
open(out + "/room.map", "w").write(text)
open(out + "/room_open.map", "w").write(dict((e[0], e[3]) for e in se.EDITS)["open a wall"](text))
PY
"$bin" info "gen:rooms2d?rows=3&cols=3&seed=1" --out "$out/rooms.json" >/dev/null
python3 - "$out" <<'PY'
import sys
sys.path.insert(0, "benchmarks")
import scene_edits as se
out = sys.argv[1]
open(out + "/rooms_door.json", "w").write(se.json_edit(se.close_rooms_door)(open(out + "/rooms.json").read()))
PY
train() { "$bin" train "$@" --epochs 30 --no-checkpoints >/dev/null 2>&1; }
accuracy() {
  echo "$1 $("$bin" eval "$2" --model "$3" --pairs 2000 --json | python3 -c \
    'import json, sys; j = json.load(sys.stdin); print(round(100 * j["median_rel_error"], 2), round(100 * j["direction_agreement"], 2))')"
}
for case in "room.map room_open.map" "rooms.json rooms_door.json"; do
  set -- $case
  base=$out/$1 edited=$out/$2 name=${2%.*}
  train "$base" --out "$out/${1%.*}.hnt"
  train "$edited" --out "$out/${name}_fresh.hnt"
  accuracy "$name fresh" "$edited" "$out/${name}_fresh.hnt"
  for focus in 0.5 0.2 0.1 0; do
    train "$edited" --from "$out/${1%.*}.hnt" --repair-focus $focus --out "$out/${name}_focus$focus.hnt"
    accuracy "$name repaired, focus $focus" "$edited" "$out/${name}_focus$focus.hnt"
  done
done
train "$out/rooms_door.json" --seed 2 --out "$out/rooms_door_fresh2.hnt"
accuracy "rooms_door fresh, seed 2" "$out/rooms_door.json" "$out/rooms_door_fresh2.hnt"
for lr in 3e-4 1e-4; do
  train "$out/rooms_door.json" --from "$out/rooms.hnt" --repair-focus 0.5 --lr $lr --out "$out/rooms_door_lr$lr.hnt"
  accuracy "rooms_door repaired, focus 0.5, lr $lr" "$out/rooms_door.json" "$out/rooms_door_lr$lr.hnt"
done
