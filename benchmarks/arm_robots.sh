# Sourced by arm.sh and workcell.sh: the spherized arms they know, their problems, and a cached training.
# Needs: robot, bin, data (the robot's vamp_mbm folder). Sets urdf, srdf, name, robot_args.
case $robot in
  ur5) urdf=$data/ur5_spherized.urdf srdf=data/robots/ur5_spherized.srdf name="UR5 + Robotiq gripper" ;;
  panda) urdf=$data/panda_spherized.urdf srdf=$data/panda.srdf name="Franka Panda" ;;
  *) echo "$(basename "$0"): unknown robot '$robot' (ur5 or panda)" >&2; exit 2 ;;
esac
robot_args=(--robot "$urdf" --srdf "$srdf")

# The folder of MotionBenchMaker's FAMILY problems for the robot, extracted from its tarball on first use.
problems_of() {
  local dir=$bin/arm-data/$robot/problems/$1_$robot
  if [ ! -d "$dir" ]; then
    mkdir -p "$bin/arm-data/$robot"
    tar xjf "$data/problems.tar.bz2" -C "$bin/arm-data/$robot" "problems/$1_$robot"
  fi
  printf '%s' "$dir"
}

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
