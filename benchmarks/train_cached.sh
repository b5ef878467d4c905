# Sourced by the benchmark scripts. Needs: bin (the folder holding ompl-hnt), robot_args (the scene's robot
# options, possibly none).
# train_cached MODEL SCENE TRAIN_ARGS...: trains MODEL on SCENE unless it exists; MODEL.train.json holds
# `train --json` with the wall time (wall_s).
train_cached() {
  local model=$1 scene=$2 start
  shift 2
  [ -f "$model" ] && return
  start=$(date +%s.%N)
  "$bin/ompl-hnt" train "$scene" "${robot_args[@]}" "$@" --out "$model" --json > "$model.json.tmp"
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); d['wall_s']=float(sys.argv[2]); json.dump(d,open(sys.argv[3],'w'),indent=2)" \
    "$model.json.tmp" "$(echo "$(date +%s.%N) - $start" | bc)" "$model.train.json"
  rm "$model.json.tmp"
}
