#!/usr/bin/env bash
# The held-out check: the workcell protocol on any MotionBenchMaker families given on the command line (all
# seven exist: box bookshelf_small bookshelf_tall bookshelf_thin cage table_pick table_under_pick). Per family one
# field trained on its scene 1 (1,000 nodes, 10,000 pairs, 20 epochs), then one `ompl-hnt bench` process plans
# the family's requests whose start and goal are free there, topped up with random pairs the free space joins
# to QUERIES, guided HNTFields (its sampling fallback on) beside RRTConnect under the same exact validator, 2 s
# limit. Tune defaults only on workcell.sh's five families; the others check that the defaults generalise.
# Results: OUT/ROBOT_FAMILY.json (bench), OUT/ROBOT_FAMILY.train.json (training, its roadmap's components and
# time), OUT/families.{md,json} (every family in OUT); OMPL's log (per-run times, HNTFields' "sampled") in
# BIN/families-runs/ROBOT_FAMILY.log.
# Usage: benchmarks/families.sh BIN OUT ROBOT QUERIES FAMILY...   (BIN: the folder holding ompl-hnt)
set -euo pipefail
[ $# -ge 5 ] || { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
bin=$1 out=$2 robot=$3 queries=$4
shift 4
data=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/$robot
limit=${FAMILIES_TIME_LIMIT:-2}
source "$(dirname "$0")/arm_robots.sh"
mkdir -p "$out" "$bin/arm-models" "$bin/families-runs"
train_args="--nodes 1000 --pairs 10000 --epochs 20"
for family in "$@"; do
  problems=$(problems_of "$family")
  [ -d "$problems" ] || { echo "$(basename "$0"): no family '$family' for $robot" >&2; exit 2; }
  name=${robot}_$family
  [ -f "$out/$name.json" ] && continue
  echo "== $robot $family" >&2
  model=$(trained_workcell "$family" "$train_args" "$out/$name.train.json")
  requests=()
  for r in "$problems"/request*.yaml; do requests+=(--request "$r"); done
  "$bin/ompl-hnt" bench "$problems/scene0001.yaml" "${robot_args[@]}" --model "$model" "${requests[@]}" \
    --skip-invalid-requests --queries "$queries" --planners HNTFields,RRTConnect --time-limit "$limit" \
    --batched none --log "$bin/families-runs/$name.log" --json > "$out/$name.json.tmp"
  mv "$out/$name.json.tmp" "$out/$name.json"
done
python3 "$(dirname "$0")/families_summary.py" "$out" "benchmarks/families.sh $bin $out $robot $queries $*" "$limit"
