#!/usr/bin/env bash
# Two builds of ompl-hnt side by side on the same models and queries: BEFORE and AFTER (folders holding an
# installed ompl-hnt each), one bench process per build and scene, alternating, the model trained once by
# BEFORE (whose files both can read). For a change that must not alter behaviour: the same success and no
# slower medians. Scenes: the 3×3 rooms and room-64-64-8 (the suite's defaults), UR5 box problem 1 and the
# Panda's (arm.sh's training; the request topped up with random queries to QUERIES; exact and discrete:0.005
# checks), the UR5 bookshelf_small workcell (its valid requests topped up to QUERIES). Results: OUT.json (every bench JSON) and OUT.md (the table).
# Usage: benchmarks/before_after.sh BEFORE_BIN AFTER_BIN OUT [QUERIES (50)] [ROUNDS (2)]
#        (from the repository root; models cached in $OMPL_HNT_BUILD/before-after-models/)
set -euo pipefail
before=$1 after=$2 out=$3 queries=${4:-50} rounds=${5:-2}
bin=$before
data=${OMPL_HNT_DATA:-../shared/data}
cache=${OMPL_HNT_BUILD:-build}/before-after-models
runs=$(mktemp -d)
mkdir -p "$cache" "$(dirname "$out")"
source "$(dirname "$0")/train_cached.sh"

# bench_both LABEL SCENE MODEL BENCH_ARGS...: each build benches the model ROUNDS times, alternating.
bench_both() {
  local label=$1 scene=$2 model=$3 round which
  shift 3
  for round in $(seq "$rounds"); do
    for which in before after; do
      local exe=$before
      [ "$which" = after ] && exe=$after
      echo "== $label: $which, round $round" >&2
      "$exe/ompl-hnt" bench "$scene" "${robot_args[@]}" --model "$model" "$@" --json \
        > "$runs/$label.$which.$round.json"
    done
  done
}

robot_args=()
rooms="gen:rooms2d?rows=3&cols=3&seed=1" room8=$data/movingai_hog2/mapf/room-64-64-8.map
train_cached "$cache/rooms3x3.hnt" "$rooms"
train_cached "$cache/room8.hnt" "$room8"
point_planners=HNTFields,HNTFields-field,HNTFields-mpc,RRTConnect
bench_both rooms3x3 "$rooms" "$cache/rooms3x3.hnt" --queries "$queries" --planners "$point_planners"
bench_both room-64-64-8 "$room8" "$cache/room8.hnt" --queries "$queries" --planners "$point_planners"

for robot in ur5 panda; do
  data=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/$robot
  bin=$before
  source "$(dirname "$0")/arm_robots.sh"
  problems=$(problems_of box)
  train_cached "$cache/${robot}_box1.hnt" "$problems/scene0001.yaml" --nodes 1000 --pairs 10000 --epochs 20
  for check in exact discrete:0.005; do
    bench_both "${robot}_box1_${check%%:*}" "$problems/scene0001.yaml" "$cache/${robot}_box1.hnt" \
      --request "$problems/request0001.yaml" --queries "$queries" --planners HNTFields,RRTConnect \
      --motion-check "$check"
  done
done
robot=ur5 data=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/ur5
source "$(dirname "$0")/arm_robots.sh"
problems=$(problems_of bookshelf_small)
train_cached "$cache/ur5_bookshelf_small.hnt" "$problems/scene0001.yaml" --nodes 1000 --pairs 10000 --epochs 20
requests=()
for r in "$problems"/request*.yaml; do requests+=(--request "$r"); done
bench_both ur5_bookshelf_small "$problems/scene0001.yaml" "$cache/ur5_bookshelf_small.hnt" "${requests[@]}" \
  --skip-invalid-requests --queries "$queries" --time-limit 2 --planners HNTFields,HNTFields-mpc,RRTConnect

python3 - "$runs" "$out" "$rounds" <<'PY'
import glob, json, os, statistics, sys
runs, out, rounds = sys.argv[1], sys.argv[2], int(sys.argv[3])
labels = sorted({os.path.basename(p).split(".")[0] for p in glob.glob(os.path.join(runs, "*.json"))})
result, rows = {}, []
for label in labels:
    result[label] = {}
    for which in ("before", "after"):
        result[label][which] = [json.load(open(os.path.join(runs, f"{label}.{which}.{r}.json"))) for r in range(1, rounds + 1)]
    for planner in result[label]["before"][0]["planners"]:
        def stat(which, key):
            return [run["planners"][planner][key] for run in result[label][which]]
        sb, sa = stat("before", "success_rate"), stat("after", "success_rate")
        mb, ma = statistics.median(stat("before", "time_median_s")), statistics.median(stat("after", "time_median_s"))
        rows.append(f"| {label} | {planner} | {100 * min(sb):.0f} % | {100 * min(sa):.0f} % | "
                    f"{1e3 * mb:.2f} ms | {1e3 * ma:.2f} ms | {ma / mb:.2f} |")
json.dump(result, open(out + ".json", "w"), indent=1)
with open(out + ".md", "w") as f:
    f.write(f"Before and after, {rounds} alternating rounds per build (`benchmarks/before_after.sh`); success: the "
            "lower of the rounds; median: the median of the rounds' medians.\n\n"
            "| scene | planner | success before | after | median before | after | after / before |\n"
            "|---|---|---:|---:|---:|---:|---:|\n" + "\n".join(rows) + "\n")
print(open(out + ".md").read())
PY
rm -r "$runs"
