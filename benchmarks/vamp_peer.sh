#!/usr/bin/env bash
# VAMP (the speed peer for spherized arms, ../shared/peers/vamp) beside HNTFields and OMPL's RRTConnect, on one
# host in one run, on MotionBenchMaker's box problems 1..N of one arm (each problem its own scene; one field per
# problem, as arm.sh trains it, cached in $OMPL_HNT_BUILD/arm-models/):
#  - VAMP's RRT-Connect plus its simplifier (its settings, its driver: trials per problem);
#  - HNTFields and RRTConnect in one `ompl-hnt bench` process per motion check, each problem's request TRIALS
#    times: exact, and discrete at VAMP's resolution (discrete/32: 32 states per radian). HNTFields' own solve()
#    time (own_time_median_s) and OMPL's Benchmark time (its per-run threads included) are both kept;
#    every successful path is checked again with FCL at 1024 states per radian (32 x VAMP's resolution);
#    VAMP's own validator checks its paths at that resolution (simplified_valid_32x);
#  - the five workcells (arm_robots.sh's families): one field per family on its scene 1, as workcell.sh trains
#    it, planning the family's requests valid there (VAMP: each against scene 1, --scene-index 1);
#  - the collision check alone (benchmarks/CollisionCosts.cpp's SIMD rows and benchmarks/vamp/VampCollision.cc,
#    both on the same configurations: free ones, so that every check is a whole one).
# Runs go to $OMPL_HNT_BUILD/vamp-runs/ROBOT/ (a problem whose results exist there is skipped); the summary to
# benchmarks/results/vamp/ROBOT/vamp.{json,md}.
# Usage: benchmarks/vamp_peer.sh [ROBOT: ur5 | panda (ur5)] [PROBLEMS (30)] [TRIALS (5)]
#        (from the repository root, after scripts/setup; OMPL_HNT_BUILD: the folder holding ompl-hnt and
#        benchmarks/ompl_hnt_collision_costs; OMPL_HNT_PEERS: the peers' folder, ../shared/peers)
set -euo pipefail
robot=${1:-ur5} count=${2:-30} trials=${3:-5}
bin=${OMPL_HNT_BUILD:-build}
shared=${OMPL_HNT_DATA:-../shared/data}
data=$shared/vamp_mbm/$robot
peer=${OMPL_HNT_PEERS:-../shared/peers}/vamp
source "$(dirname "$0")/arm_robots.sh"
problems=$(problems_of box)
out=$bin/vamp-runs/$robot
results=benchmarks/results/vamp/$robot
cache=$bin/arm-models
mkdir -p "$out" "$results" "$cache"

# The peer, built with its own flags; its collision timer beside its driver.
echo "== build VAMP" >&2
vampdir=$bin/vamp-peer
vamp=$(VAMP_BUILD=$vampdir "$peer/build.sh" | tail -1)
flags="-march=native -mavx2 -O3 -fno-math-errno -fno-signed-zeros -fno-trapping-math -fno-rounding-math -ffp-contract=fast -fassociative-math -Wno-ignored-attributes"
# shellcheck disable=SC2086
g++ -std=c++17 $flags -I"$peer" -I"$peer/vamp" -isystem "$peer/deps/nigh/src" -isystem "$peer/deps/pdqsort" \
  -isystem "$peer/deps/SIMDxorshift/include" -isystem /usr/include/eigen3 benchmarks/vamp/VampCollision.cc \
  "$vampdir/simdxorshift128plus.o" "$vampdir/xorshift128plus.o" -lyaml-cpp -o "$vampdir/vamp_collision"

# The collision check alone, on the configurations ompl_hnt_collision_costs draws (box problem 1's scene).
if [ ! -f "$out/collision.json" ]; then
  echo "== collision costs" >&2
  "$bin/benchmarks/ompl_hnt_collision_costs" "$shared" --out "$out/collision" --rows "$out" > /dev/null
fi
"$vampdir/vamp_collision" "$robot" "$shared/vamp_mbm/ur5/problems_extracted/problems/box_ur5/scene0001.yaml" box \
  "$out/$robot.free.rows" --only-free > "$out/vamp_collision.json"

train_args="--nodes 1000 --pairs 10000 --epochs 20"
for i in $(seq -f %04g 1 "$count"); do
  [ -f "$out/problem$i.discrete.json" ] && continue
  model=$(trained_box_problem "$i" "$train_args" "$out")
  requests=()
  for _ in $(seq "$trials"); do requests+=(--request "$problems/request$i.yaml"); done
  for check in exact discrete/32; do
    suffix=$([ "$check" = exact ] && echo "" || echo .discrete)
    echo "== $robot problem $i: bench, $check motion check" >&2
    "$bin/ompl-hnt" bench "$problems/scene$i.yaml" "${robot_args[@]}" --model "$model" "${requests[@]}" \
      --planners HNTFields,RRTConnect --time-limit 10 --motion-check "$check" --json > "$out/problem$i$suffix.json.tmp"
    mv "$out/problem$i$suffix.json.tmp" "$out/problem$i$suffix.json"
  done
done
echo "== VAMP: problems 1..$count, $trials trials each" >&2
"$vamp" "$robot" "$problems" box 1 "$count" --trials "$trials" > "$out/vamp.json"

# The workcells: one field per family on its scene 1 (workcell.sh's), the family's requests valid there, each
# once for us (every path is checked again with FCL) and TRIALS times for VAMP (--scene-index 1).
for family in "${workcell_families[@]}"; do
  [ -f "$out/workcell_$family.discrete.json" ] && continue
  wproblems=$(problems_of "$family")
  model=$(trained_workcell "$family" "$train_args" "$out/workcell_$family.train.json")
  requests=()
  for r in "$wproblems"/request*.yaml; do requests+=(--request "$r"); done
  "$vamp" "$robot" "$wproblems" "$family" 1 "$((${#requests[@]} / 2))" --scene-index 1 --trials "$trials" \
    > "$out/vamp_workcell_$family.json"
  for check in exact discrete/32; do
    suffix=$([ "$check" = exact ] && echo "" || echo .discrete)
    echo "== $robot $family: bench, $check motion check" >&2
    "$bin/ompl-hnt" bench "$wproblems/scene0001.yaml" "${robot_args[@]}" --model "$model" "${requests[@]}" \
      --skip-invalid-requests --planners HNTFields,RRTConnect --time-limit 10 --motion-check "$check" --json \
      > "$out/workcell_$family$suffix.json.tmp"
    mv "$out/workcell_$family$suffix.json.tmp" "$out/workcell_$family$suffix.json"
  done
done
python3 "$(dirname "$0")/vamp_summary.py" "$out" "$count" "$trials" "$robot" "$name" "$results"
