#!/usr/bin/env bash
# MotionBenchMaker's box problems for a spherized arm (VAMP's models; each problem has its own scene: the box
# moves around the robot). Per problem it trains a field on that scene (sphere roadmap, pairs, network;
# cached in $OMPL_HNT_BUILD/arm-models/), then runs HNTFields, RRTConnect and LazyPRM on the problem's request
# in one `ompl-hnt bench` process per motion check: exact (the default; with HNTFields@untrained, the same
# roadmap with a field trained 100 steps) and discrete at MoveIt's default resolution (0.005). Every
# successful path is checked again with FCL (bench's "collisions").
# Per problem and check the bench JSON, OMPL's log and the training JSON go to $OMPL_HNT_BUILD/arm-runs/ROBOT/
# (a problem whose results exist there is skipped, so a run resumes); the summary, with every run, to
# benchmarks/results/arm/ROBOT/arm.{json,md}.
# Usage: benchmarks/arm.sh [ROBOT: ur5 | panda (ur5)] [PROBLEMS (30)] [EPOCHS (20)]
#        (from the repository root, after scripts/setup; OMPL_HNT_BUILD: the folder holding ompl-hnt)
set -euo pipefail
robot=${1:-ur5} count=${2:-30} epochs=${3:-20}
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data}/vamp_mbm/$robot
source "$(dirname "$0")/arm_robots.sh"
problems=$(problems_of box)
out=$bin/arm-runs/$robot
results=benchmarks/results/arm/$robot
cache=$bin/arm-models
mkdir -p "$out" "$results" "$cache"
train_args="--nodes 1000 --pairs 10000 --epochs $epochs"
for i in $(seq -f %04g 1 "$count"); do
  [ -f "$out/problem$i.discrete.json" ] && continue
  model=$(trained_box_problem "$i" "$train_args" "$out")
  for check in exact discrete:0.005; do
    suffix=$([ "$check" = exact ] && echo "" || echo .discrete)
    # What the field adds: under the exact check also the same planner and roadmap on a field trained for
    # 100 steps only (bench makes it).
    planners=HNTFields,RRTConnect,LazyPRM
    [ "$check" = exact ] && planners=HNTFields,HNTFields@untrained,RRTConnect,LazyPRM
    echo "== $robot problem $i: bench, $check motion check" >&2
    "$bin/ompl-hnt" bench "$problems/scene$i.yaml" "${robot_args[@]}" --model "$model" --request "$problems/request$i.yaml" \
      --planners "$planners" --time-limit 10 --motion-check "$check" --log "$out/problem$i$suffix.log" \
      --json > "$out/problem$i$suffix.json.tmp"
    mv "$out/problem$i$suffix.json.tmp" "$out/problem$i$suffix.json"
  done
done
python3 - "$out" "$count" "$epochs" "$name" "$robot" "$results" <<'PY'
import json, os, statistics, sys
out, count, epochs, name, robot, results = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5], sys.argv[6]
ids = [f"{i:04d}" for i in range(1, count + 1) if os.path.exists(os.path.join(out, f"problem{i:04d}.discrete.json"))]
train = [json.load(open(os.path.join(out, f"problem{i}.train.json"))) for i in ids]
summary = {"robot": name, "problems": len(ids), "epochs": epochs, "time_limit_s": 10,
           "training_wall_s_median": statistics.median(t["wall_s"] for t in train),
           "training_wall_s_max": max(t["wall_s"] for t in train),
           "roadmap_s_median": statistics.median(t["roadmap_time_s"] for t in train),
           "pairs_s_median": statistics.median(t["pairs_time_s"] for t in train),
           "network_train_s_median": statistics.median(t["train_time_s"] for t in train), "motion_checks": {}}
for check, suffix in (("exact", ""), ("discrete:0.005", ".discrete")):
    planners = {}
    for i in ids:
        r = json.load(open(os.path.join(out, f"problem{i}{suffix}.json")))
        for planner, p in r["planners"].items():
            planners.setdefault(planner, []).append({"problem": i, "success": p["success_rate"] == 1.0,
                                                     "time_s": p["time_median_s"], "length": p["length_mean"],
                                                     "collisions": p["collisions"]})
    both = [i for i in ids if all(any(r["problem"] == i and r["success"] for r in runs) for runs in planners.values())]
    result = {"problems_solved_by_all": len(both), "planners": {}}
    for planner, runs in planners.items():
        lengths = [r["length"] for r in runs if r["problem"] in both]
        result["planners"][planner] = {
            "success_rate": sum(r["success"] for r in runs) / len(runs),
            "time_median_s": statistics.median(r["time_s"] for r in runs),
            "time_mean_s": statistics.mean(r["time_s"] for r in runs),
            "collisions": sum(r["collisions"] for r in runs),
            "length_mean_all_solved": statistics.mean(lengths) if lengths else None, "runs": runs}
    summary["motion_checks"][check] = result
# The exact check's figures at the top level, in the bench's format.
summary["planners"] = summary["motion_checks"]["exact"]["planners"]
json.dump(summary, open(os.path.join(results, "arm.json.tmp"), "w"), indent=2)
os.replace(os.path.join(results, "arm.json.tmp"), os.path.join(results, "arm.json"))
lines = [f"# {name}: MotionBenchMaker box problems", "",
         f"Command: `benchmarks/arm.sh {robot} {count} {epochs}` (from an installed copy). VAMP's spherized model, "
         "each problem's own scene; one field per problem (1000 roadmap nodes, 10000 pairs, "
         f"{epochs} epochs); per motion check one `ompl-hnt bench` process running every planner once per problem, "
         "10 s limit; sampling planners' times include OMPL's simplification. Collide: successful paths that FCL, "
         "checking states 0.0005 of the space's extent apart, finds in collision. Length: joint-space path length "
         "(rad) over the problems every planner solved.", "",
         f"Problems: {len(ids)}. Training per problem (wall, 2 cores): median {summary['training_wall_s_median']:.1f} s, "
         f"max {summary['training_wall_s_max']:.1f} s (roadmap {summary['roadmap_s_median']:.1f} s, pairs "
         f"{summary['pairs_s_median']:.1f} s, network {summary['network_train_s_median']:.1f} s; medians).", "",
         "| motion check | planner | success | median time [s] | mean time [s] | collide | mean length [rad] |",
         "|---|---|---:|---:|---:|---:|---:|"]
for check, result in summary["motion_checks"].items():
    for planner, p in result["planners"].items():
        length = p["length_mean_all_solved"]
        lines.append(f"| {check} | {planner} | {100 * p['success_rate']:.0f}% | {p['time_median_s']:.4f} | "
                     f"{p['time_mean_s']:.4f} | {p['collisions']} | " + (f"{length:.2f}" if length is not None else "-") + " |")
open(os.path.join(results, "arm.md.tmp"), "w").write("\n".join(lines) + "\n")
os.replace(os.path.join(results, "arm.md.tmp"), os.path.join(results, "arm.md"))
print("\n".join(lines))
PY
