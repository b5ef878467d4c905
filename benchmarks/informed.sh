#!/usr/bin/env bash
# OMPL's informed optimisers minimising travel time under the speed field (the cost the time field learns),
# with the Euclidean heuristic (BITstar, AITstar) and with the learned one (BITstar-learned, AITstar-learned:
# max(|a - b|, F T(a, b))), beside FMM's near-optimal times, on the suite's cached `full` models: success, time
# to the first solution, and the cost after the limit relative to FMM's path. Writes OUT/LABEL.json (one
# `ompl-hnt bench --objective time` per scene) and OUT/informed.json and OUT/informed.md (all scenes).
# Usage: benchmarks/informed.sh [--queries N] [--time-limit S] [--scale F] [--scenes L,...] [--planners P,...]
#        [--out DIR]
# (from the repository root, after a suite.sh run trained the models; OMPL_HNT_BUILD: the build whose
# suite-models/ hold them, as for suite.sh; OMPL_HNT: the ompl-hnt that benches, default that build's)
set -euo pipefail
queries=20 limit=1 scale="" only="" out=benchmarks/results/informed
planners=BITstar,BITstar-learned,AITstar,AITstar-learned,FMM
command="benchmarks/informed.sh $*"
while [ $# -gt 0 ]; do
  case $1 in
    --queries) queries=${2:?}; shift ;;
    --time-limit) limit=${2:?}; shift ;;
    --scale) scale=${2:?}; shift ;;
    --scenes) only=${2:?}; shift ;;
    --planners) planners=${2:?}; shift ;;
    --out) out=${2:?}; shift ;;
    *) echo "usage: $0 [--queries N] [--time-limit S] [--scale F] [--scenes L,...] [--planners P,...] [--out DIR]" >&2
       exit 2 ;;
  esac
  shift
done
bin=${OMPL_HNT_BUILD:-build}
ompl_hnt=${OMPL_HNT:-$bin/ompl-hnt}
# shellcheck disable=SC2034  # read by suite_scenes.sh
data=${OMPL_HNT_DATA:-../shared/data/movingai_hog2}
source "$(dirname "$0")/suite_scenes.sh"
mkdir -p "$out"
# shellcheck disable=SC2154  # set by suite_scenes.sh
for entry in "${suite_scenes[@]}"; do
  read -r label scene <<< "$entry"
  [ -z "$only" ] || [[ ",$only," == *",$label,"* ]] || continue
  model=$bin/suite-models/$(suite_model_key "$scene" full "").hnt
  [ -f "$model" ] || { echo "== $label: no suite model ($model); run suite.sh first" >&2; continue; }
  echo "== $label" >&2
  # A planner that aborts (OMPL's assertions) loses this scene's row only.
  if "$ompl_hnt" bench "$scene" --model "$model" --objective time --planners "$planners" --queries "$queries" \
      --time-limit "$limit" ${scale:+--heuristic-scale "$scale"} --json > "$out/$label.json.tmp"; then
    mv "$out/$label.json.tmp" "$out/$label.json"
  else
    echo "== $label: ompl-hnt bench failed (rc $?)" >&2
    rm -f "$out/$label.json.tmp"
  fi
done
python3 - "$out" "$command" <<'PY'
import glob, json, os, statistics, sys
out, command = sys.argv[1], sys.argv[2]
planners = ["BITstar", "BITstar-learned", "AITstar", "AITstar-learned", "FMM"]
scenes = {os.path.basename(f)[:-5]: json.load(open(f))
          for f in sorted(glob.glob(os.path.join(out, "*.json"))) if not f.endswith("informed.json")}
def cell(p, key, fmt):
    return "-" if p.get(key) is None else fmt % p[key]
lines = [f"# Informed planners on travel time, with and without the learned heuristic\n",
         f"Command: `{command}`. Each scene: `ompl-hnt bench SCENE --model <suite full model> --objective time`; "
         "cost = travel time under the speed field of the path as the planner returned it (no simplification), "
         "relative to FMM's path on the same query; first = median time to the first solution over solved queries.\n",
         "| scene | queries (hard) | planner | success | hard | first [s] | cost / FMM | hard cost / FMM |",
         "|---|---:|---|---:|---:|---:|---:|---:|"]
pooled = {p: {"scenes": 0, "solved": 0, "queries": 0, "hard_solved": 0, "hard": 0, "firsts": [], "ratios": []} for p in planners}
for label, r in scenes.items():
    for name in planners:
        if name not in r["planners"]:  # a scene rerun with --planners after that planner aborted
            lines.append(f"| {label} | {r['queries']} ({r['hard_queries']}) | {name} | not run | | | | |")
            continue
        p = r["planners"][name]
        h = p["hard"] or {}
        lines.append(f"| {label} | {r['queries']} ({r['hard_queries']}) | {name} | {100 * p['success_rate']:.0f} % | "
                     f"{100 * h.get('success_rate', 0):.0f} % | {cell(p, 'first_solution_median_s', '%.4f')} | "
                     f"{cell(p, 'cost_ratio_fmm_mean', '%.3f')} | {cell(h, 'cost_ratio_fmm_mean', '%.3f')} |")
        q = pooled[name]
        q["scenes"] += 1
        q["queries"] += r["queries"]; q["solved"] += round(p["success_rate"] * r["queries"])
        q["hard"] += r["hard_queries"]; q["hard_solved"] += round(h.get("success_rate", 0) * r["hard_queries"])
        if p.get("first_solution_median_s") is not None: q["firsts"].append(p["first_solution_median_s"])
        if p.get("cost_ratio_fmm_mean") is not None: q["ratios"].append(p["cost_ratio_fmm_mean"])
lines += ["", "All scenes (first: median of the scenes' medians; cost: mean of the scenes' means):", "",
          "| planner | scenes | success | hard | first [s] | cost / FMM |", "|---|---:|---:|---:|---:|---:|"]
for name, q in pooled.items():
    share = lambda a, b: f"{100 * a / b:.1f} %" if b else "-"
    first = f"{statistics.median(q['firsts']):.4f}" if q["firsts"] else "-"
    ratio = f"{statistics.mean(q['ratios']):.3f}" if q["ratios"] else "-"
    lines.append(f"| {name} | {q['scenes']} | {share(q['solved'], q['queries'])} | {share(q['hard_solved'], q['hard'])} | {first} | {ratio} |")
with open(os.path.join(out, "informed.json.tmp"), "w") as f:
    json.dump({"command": command, "scenes": scenes, "pooled": pooled}, f, indent=1)
os.replace(os.path.join(out, "informed.json.tmp"), os.path.join(out, "informed.json"))
with open(os.path.join(out, "informed.md.tmp"), "w") as f:
    f.write("\n".join(lines) + "\n")
os.replace(os.path.join(out, "informed.md.tmp"), os.path.join(out, "informed.md"))
print("\n".join(lines))
PY
