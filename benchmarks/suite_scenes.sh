# The suite's scenes (DESIGN.md section 5), "LABEL SCENE" each, and the name of a cached suite model; sourced by
# suite.sh, prmstar.sh and mpc_knobs.sh after they set $data (the Moving AI folder of ../shared/data).
# shellcheck disable=SC2034,SC2154
suite_scenes=("rooms3x3 gen:rooms2d?rows=3&cols=3&seed=1" "rooms5x5 gen:rooms2d?rows=5&cols=5&seed=1"
              "building3d gen:building3d?floors=2&rows=2&cols=2&seed=1"
              "room-64-64-16 $data/mapf/room-64-64-16.map" "room-64-64-8 $data/mapf/room-64-64-8.map"
              "den312d $data/mapf/den312d.map" "ht_chantry $data/da2/ht_chantry.map"
              "ht_mansion_n $data/da2/ht_mansion_n.map" "maze-128-128-10 $data/mapf/maze-128-128-10.map"
              "64room_000 $data/rooms/64room_000.map")

# suite_model_key SCENE MODE TRAIN_ARGS: the file name (without .hnt) under suite-models/ of that model. The
# training's defaults (as `$bin/ompl-hnt train --help` prints them, less its path) are part of the key, so a
# build whose defaults changed trains afresh instead of reusing models of the old ones.
suite_model_key() {
  printf '%s|%s|%s|%s' "$1" "$2" "$3" "$("${bin:?}/ompl-hnt" train --help | grep -v "^Usage:" | sha1sum)" | sha1sum | cut -c1-16
}
