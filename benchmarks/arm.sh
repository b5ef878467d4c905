#!/usr/bin/env bash
# The UR5 box problems of MotionBenchMaker (each has its own scene: the box moves around the robot). Per
# problem it trains a field on that scene (sphere roadmap, pairs, network; cached in build/arm-models/),
# then runs HNTFields, RRTConnect and LazyPRM on the problem's request in one `ompl-hnt bench` process
# (OMPL Benchmark log kept). Writes benchmarks/results/arm/ (per problem .json, .log, .train.json) and
# benchmarks/results/arm/arm.{json,md}. A problem whose result exists is skipped, so a run resumes.
# Usage: benchmarks/arm.sh [PROBLEMS (30)] [EPOCHS (20)]   (from the repository root, after scripts/setup)
set -euo pipefail
count=${1:-30} epochs=${2:-20}
bin=${OMPL_HNT_BUILD:-build}
ur5=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/ur5
problems=$ur5/problems_extracted/problems/box_ur5
out=benchmarks/results/arm
cache=$bin/arm-models
mkdir -p "$out" "$cache"
robot=(--robot "$ur5/ur5_spherized.urdf" --srdf data/robots/ur5_spherized.srdf)
train_args="--nodes 1000 --pairs 10000 --epochs $epochs"
for i in $(seq -f %04g 1 "$count"); do
  result=$out/problem$i.json
  [ -f "$result" ] && continue
  model=$cache/box$i-$(printf '%s' "$train_args" | sha1sum | cut -c1-8).hnt
  if [ ! -f "$model" ]; then
    echo "== problem $i: train" >&2
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    "$bin/ompl-hnt" train "$problems/scene$i.yaml" "${robot[@]}" $train_args --out "$model" --json > "$model.json.tmp"
    python3 -c "import json,sys; d=json.load(open(sys.argv[1])); d['wall_s']=float(sys.argv[2]); json.dump(d,open(sys.argv[3],'w'),indent=2)" \
      "$model.json.tmp" "$(echo "$(date +%s.%N) - $start" | bc)" "$model.train.json"
    rm "$model.json.tmp"
  fi
  cp "$model.train.json" "$out/problem$i.train.json"
  echo "== problem $i: bench" >&2
  "$bin/ompl-hnt" bench "$problems/scene$i.yaml" "${robot[@]}" --model "$model" --request "$problems/request$i.yaml" \
    --planners HNTFields,RRTConnect,LazyPRM --time-limit 10 --log "$out/problem$i.log" --json > "$result.tmp"
  mv "$result.tmp" "$result"
done
python3 - "$out" "$count" "$epochs" <<'PY'
import glob, json, os, statistics, sys
out, count, epochs = sys.argv[1], int(sys.argv[2]), sys.argv[3]
ids = [f"{i:04d}" for i in range(1, count + 1) if os.path.exists(os.path.join(out, f"problem{i:04d}.json"))]
planners = {}
for i in ids:
    r = json.load(open(os.path.join(out, f"problem{i}.json")))
    for name, p in r["planners"].items():
        planners.setdefault(name, []).append({"problem": i, "success": p["success_rate"] == 1.0,
                                              "time_s": p["time_median_s"], "length": p["length_mean"]})
train = [json.load(open(os.path.join(out, f"problem{i}.train.json"))) for i in ids]
summary = {"problems": len(ids), "epochs": int(epochs), "time_limit_s": 10,
           "training_wall_s_median": statistics.median(t["wall_s"] for t in train),
           "training_wall_s_max": max(t["wall_s"] for t in train),
           "network_train_s_median": statistics.median(t["train_time_s"] for t in train), "planners": {}}
for name, runs in planners.items():
    ok = [r for r in runs if r["success"]]
    summary["planners"][name] = {
        "success_rate": len(ok) / len(runs),
        "time_median_s": statistics.median(r["time_s"] for r in runs),
        "time_mean_s": statistics.mean(r["time_s"] for r in runs),
        "length_mean": statistics.mean(r["length"] for r in ok) if ok else None, "runs": runs}
both = [i for i in ids if all(any(r["problem"] == i and r["success"] for r in runs) for runs in planners.values())]
for name, runs in planners.items():
    lengths = [r["length"] for r in runs if r["problem"] in both]
    summary["planners"][name]["length_mean_all_solved"] = statistics.mean(lengths) if lengths else None
summary["problems_solved_by_all"] = len(both)
json.dump(summary, open(os.path.join(out, "arm.json.tmp"), "w"), indent=2)
os.replace(os.path.join(out, "arm.json.tmp"), os.path.join(out, "arm.json"))
lines = ["# UR5 box problems (MotionBenchMaker)", "",
         f"Command: `benchmarks/arm.sh {count} {epochs}`. UR5 + Robotiq gripper, sphere collision model "
         "(`ur5_spherized.urdf`), 6 joints in [-pi, pi]; each problem's own scene; one field per problem "
         f"(1000 roadmap nodes, 10000 pairs, {epochs} epochs); one run per planner and problem, 10 s limit; "
         "sampling planners' times include OMPL's simplification. Length: joint-space path length (rad) over "
         "the problems every planner solved.", "",
         f"Problems: {len(ids)}; solved by all: {len(both)}. Training per problem (roadmap + pairs + network, "
         f"wall): median {summary['training_wall_s_median']:.0f} s, max {summary['training_wall_s_max']:.0f} s "
         f"(network alone: median {summary['network_train_s_median']:.0f} s).", "",
         "| planner | success | median time [s] | mean time [s] | mean length [rad] |", "|---|---:|---:|---:|---:|"]
for name, p in summary["planners"].items():
    length = p["length_mean_all_solved"]
    lines.append(f"| {name} | {100 * p['success_rate']:.0f}% | {p['time_median_s']:.3f} | {p['time_mean_s']:.3f} | "
                 + (f"{length:.2f}" if length is not None else "-") + " |")
open(os.path.join(out, "arm.md.tmp"), "w").write("\n".join(lines) + "\n")
os.replace(os.path.join(out, "arm.md.tmp"), os.path.join(out, "arm.md"))
print("\n".join(lines))
PY
