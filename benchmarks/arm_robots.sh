# Sourced by arm.sh and workcell.sh: the spherized arms they know, their problems, and a cached training
# (train_cached.sh).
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

# The MotionBenchMaker families of the workcell scripts, and workcell_model FAMILY TRAIN_ARGS: the cached field
# of one family for those training arguments.
workcell_families=(box bookshelf_small bookshelf_thin table_pick table_under_pick)
workcell_model() {
  printf '%s/arm-models/%s_%s-%s.hnt' "$bin" "$robot" "$1" "$(printf '%s' "$2" | sha1sum | cut -c1-8)"
}

source "$(dirname "${BASH_SOURCE[0]}")/train_cached.sh"

# trained_box_problem I TRAIN_ARGS OUT: box problem I's field (trained unless cached in $bin/arm-models), its
# training JSON copied to OUT/problemI.train.json; prints the model's path.
trained_box_problem() {
  local i=$1 args=$2 out=$3 model
  model=$bin/arm-models/$robot$i-$(printf '%s' "$args" | sha1sum | cut -c1-8).hnt
  [ -f "$model" ] || echo "== $robot problem $i: train" >&2
  # shellcheck disable=SC2086
  train_cached "$model" "$(problems_of box)/scene$i.yaml" $args
  cp "$model.train.json" "$out/problem$i.train.json"
  printf '%s' "$model"
}

# trained_workcell FAMILY TRAIN_ARGS OUT: the family's field on its scene 1 (trained unless cached), its training
# JSON copied to OUT; prints the model's path.
trained_workcell() {
  local family=$1 args=$2 out=$3 model
  model=$(workcell_model "$family" "$args")
  [ -f "$model" ] || echo "== $robot $family: train on scene 1" >&2
  # shellcheck disable=SC2086
  train_cached "$model" "$(problems_of "$family")/scene0001.yaml" $args
  cp "$model.train.json" "$out"
  printf '%s' "$model"
}
