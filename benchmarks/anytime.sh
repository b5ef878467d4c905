#!/usr/bin/env bash
# HNTFields with and without its anytime improvement (parameter `anytime`), in bench under the travel-time
# objective (`--objective time`; bench sets no objective for length, so the improvement is off there): one
# bench process per setting and scene, alternating, the same models and queries. Scenes: the 3x3 rooms (2D)
# and the UR5's MotionBenchMaker box problem 1 (exact check), the models cached as before_after.sh caches them.
# Results: OUT.json (every bench JSON) and OUT.md (the table).
# Usage: benchmarks/anytime.sh BIN OUT [QUERIES (50)] [ROUNDS (2)]   (BIN: an installed copy's bin/)
set -euo pipefail
bin=$1 out=$2 queries=${3:-50} rounds=${4:-2}
cache=${OMPL_HNT_BUILD:-build}/before-after-models
runs=$(mktemp -d)
mkdir -p "$cache" "$(dirname "$out")"
source "$(dirname "$0")/train_cached.sh"

# bench_settings LABEL SCENE MODEL BENCH_ARGS...: anytime=0 and anytime=1, ROUNDS times, alternating.
bench_settings() {
  local label=$1 scene=$2 model=$3 round anytime
  shift 3
  for round in $(seq "$rounds"); do
    for anytime in 0 1; do
      echo "== $label: anytime=$anytime, round $round" >&2
      "$bin/ompl-hnt" bench "$scene" "${robot_args[@]}" --model "$model" "$@" --set "anytime=$anytime" --json \
        > "$runs/$label.anytime$anytime.$round.json"
    done
  done
}

robot_args=()
rooms="gen:rooms2d?rows=3&cols=3&seed=1"
train_cached "$cache/rooms3x3.hnt" "$rooms"
bench_settings rooms3x3 "$rooms" "$cache/rooms3x3.hnt" --queries "$queries" --planners HNTFields,RRTConnect --objective time

robot=ur5 data=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/ur5
source "$(dirname "$0")/arm_robots.sh"
problems=$(problems_of box)
train_cached "$cache/ur5_box1.hnt" "$problems/scene0001.yaml" --nodes 1000 --pairs 10000 --epochs 20
bench_settings ur5_box1 "$problems/scene0001.yaml" "$cache/ur5_box1.hnt" --request "$problems/request0001.yaml" \
  --queries "$queries" --planners HNTFields,RRTConnect --objective time

python3 - "$runs" "$out" "$rounds" <<'PY'
import glob, json, os, statistics, sys
runs, out, rounds = sys.argv[1], sys.argv[2], int(sys.argv[3])
labels = sorted({os.path.basename(p).split(".")[0] for p in glob.glob(os.path.join(runs, "*.json"))})
result, rows = {}, []
for label in labels:
    result[label] = {}
    for setting in ("anytime0", "anytime1"):
        result[label][setting] = [json.load(open(os.path.join(runs, f"{label}.{setting}.{r}.json")))
                                  for r in range(1, rounds + 1)]
    for planner in ("HNTFields", "RRTConnect"):
        cells = []
        for setting in ("anytime0", "anytime1"):
            ps = [run["planners"][planner] for run in result[label][setting]]
            own = statistics.median(p.get("own_time_median_s", p["time_median_s"]) for p in ps)
            cells += [f"{100 * statistics.mean(p['success_rate'] for p in ps):.0f} %", f"{1e3 * own:.3f}",
                      f"{statistics.mean(p['cost_mean'] for p in ps):.3f}"]
        rows.append(f"| {label} | {planner} | " + " | ".join(cells) + " |")
json.dump(result, open(out + ".json", "w"), indent=1)
with open(out + ".md", "w") as f:
    f.write(f"bench --objective time (the travel-time objective), {rounds} rounds per setting, alternating; own time: "
            "HNTFields' own solve() median (OMPL's Benchmark time for RRTConnect), ms; cost: mean travel time\n\n"
            "| scene | planner | solved (anytime=0) | own time | cost | solved (anytime=1) | own time | cost |\n"
            "|---|---|---:|---:|---:|---:|---:|---:|\n")
    f.write("\n".join(rows) + "\n")
print(open(out + ".md").read())
PY
