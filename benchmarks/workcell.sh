#!/usr/bin/env bash
# Arm workcells: one field per workcell, many queries. For a spherized arm (VAMP's models) and each of
# MotionBenchMaker's scene families, problem 1's scene is the workcell: the script trains one field on it, then
# plans, in one `ompl-hnt bench` process, the family's requests whose start and goal are free in that scene,
# topped up with random free pairs to QUERIES, with guided and pure-field HNTFields (and guided on the untrained
# control), RRTConnect, LazyPRM and BIT* (to its first solution) under the same exact validator, guided also in one
# planBatch call; every successful path is checked again
# with FCL. A second process measures BIT* and AIT* with and without the learned heuristic on the first
# INFORMED_QUERIES queries, travel time as the objective, 1 s each (time to the first solution, cost at 1 s).
# A family without a valid request in its first scene is said so and skipped.
# Per workcell the bench JSON and the training JSON go to benchmarks/results/workcell/ROBOT/, OMPL's log to
# $OMPL_HNT_BUILD/workcell-runs/ROBOT/;
# the summary to benchmarks/results/workcell/ROBOT/workcell.{json,md}.
# Usage: benchmarks/workcell.sh [ROBOT: ur5 | panda (ur5)] [QUERIES (100)] [EPOCHS (20)] [FAMILIES...]
#        (from the repository root, after scripts/setup; OMPL_HNT_BUILD: the folder holding ompl-hnt)
set -euo pipefail
robot=${1:-ur5} queries=${2:-100} epochs=${3:-20}
shift $(($# < 3 ? $# : 3))
families=("$@")
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/$robot
limit=${WORKCELL_TIME_LIMIT:-5}
informed=${INFORMED_QUERIES:-20}
source "$(dirname "$0")/arm_robots.sh"
[ ${#families[@]} -gt 0 ] || families=("${workcell_families[@]}")
results=${WORKCELL_OUT:-benchmarks/results/workcell/$robot}
logs=$bin/workcell-runs/$robot  # OMPL's logs (for ompl_benchmark_statistics) stay in the build folder
mkdir -p "$logs"
cache=$bin/arm-models
mkdir -p "$results" "$cache"
train_args="--nodes 1000 --pairs 10000 --epochs $epochs"
# The informed planners PLANNERS (comma-separated) on the first $informed queries into OUT.json, one process.
# OMPL 1.5.2's AIT* can fail an assertion of its own forward search and abort (table_pick, both arms, travel
# time), so BIT* and AIT* run apart and such a run is repeated; after three aborts the AIT* rows are left out
# ("aborted" in the informed JSON names them).
informed_run() {
  local out=$1 planners=$2 try
  for try in 1 2 3; do
    "$bin/ompl-hnt" bench "$scene" "${robot_args[@]}" --model "$model" "${requests[@]}" --skip-invalid-requests \
      --queries "$informed" --objective time --planners "$planners" --time-limit 1 --batched none --json \
      > "$out.json.tmp" 2> "$out.err" && break
    grep -q "AITstar.cpp.*Assertion" "$out.err" || { cat "$out.err" >&2; exit 1; }
    echo "workcell.sh: $robot $family: $(grep -o "AITstar.cpp.*Assertion.*failed" "$out.err") (try $try of 3)" >&2
    if [ "$try" = 3 ]; then
      echo "workcell.sh: $robot $family: $planners left out of the informed table" >&2
      printf '{"planners": {}, "aborted": "%s"}\n' "$planners" > "$out.json.tmp"
    fi
  done
  rm -f "$out.err"
  mv "$out.json.tmp" "$out.json"
}

for family in "${families[@]}"; do
  problems=$(problems_of "$family")
  out=$results/workcell_$family
  [ -f "$out.json" ] && [ -f "$out.informed.json" ] && continue
  scene=$problems/scene0001.yaml
  model=$(trained_workcell "$family" "$train_args" "$out.train.json")
  requests=()
  for r in "$problems"/request*.yaml; do requests+=(--request "$r"); done
  echo "== $robot $family: bench, $((${#requests[@]} / 2)) requests topped up to $queries queries" >&2
  if ! "$bin/ompl-hnt" bench "$scene" "${robot_args[@]}" --model "$model" "${requests[@]}" --skip-invalid-requests \
      --queries "$queries" --planners HNTFields,HNTFields-mpc,HNTFields@untrained,RRTConnect,LazyPRM,BITstar --batched HNTFields \
      --time-limit "$limit" --log "$logs/workcell_$family.log" --json > "$out.json.tmp" 2> "$out.err"; then
    if grep -q "none of the" "$out.err"; then
      echo "workcell.sh: $family: no request has a free start and goal in scene 1; skipped" >&2
      rm -f "$out.json.tmp" "$out.err" "$out.train.json"
      continue
    fi
    cat "$out.err" >&2
    exit 1
  fi
  mv "$out.json.tmp" "$out.json"
  rm -f "$out.err"
  echo "== $robot $family: informed planners, $informed queries, travel time" >&2
  informed_run "$out.informed-bit" BITstar,BITstar-learned
  informed_run "$out.informed-ait" AITstar,AITstar-learned
  python3 - "$out.informed-bit.json" "$out.informed-ait.json" "$out.informed.json" <<'PY'
import json, os, sys
bit, ait = (json.load(open(p)) for p in sys.argv[1:3])
bit["planners"].update(ait["planners"])
if "aborted" in ait:
    bit["aborted"] = ait["aborted"]
json.dump(bit, open(sys.argv[3] + ".tmp", "w"), indent=1)
os.replace(sys.argv[3] + ".tmp", sys.argv[3])
PY
  rm -f "$out.informed-bit.json" "$out.informed-ait.json"
done
python3 benchmarks/workcell_summary.py "$results" "$name" "benchmarks/workcell.sh $robot $queries $epochs" "$limit"
