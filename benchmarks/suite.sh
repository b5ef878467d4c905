#!/usr/bin/env bash
# The benchmark suite (DESIGN.md section 5) over generated and real scenes: per scene it trains the models it
# needs (full, pde, roadmap, eikonal; cached in build/suite-models/ by a hash of scene, settings and the
# training's defaults: delete it after a change to the trainer that keeps its defaults), runs every
# planner on the same queries in one `ompl-hnt bench` process, and keeps OMPL's log. A scene whose results
# exist is skipped, so an interrupted run resumes where it stopped. Writes benchmarks/results/suite/
# (SCENE.log, SCENE.json), results.json and suite.md.
# Usage: benchmarks/suite.sh [--quick] [--fresh] [--queries N] [--epochs E] [--no-prmstar] [--report]
#                             [--scenes LABEL,...] [--modes MODE,...] [--planners P,...] [--out DIR]   (from the repository root, after scripts/setup)
#   --quick: 2 scenes, 20 queries, 5 epochs (500 steps), no PRM*, into build/suite-quick/ (a check, not committed; about 5 minutes on 2 cores); default: all scenes,
#            100 queries, the default training, PRM* too (hours). --queries, --epochs and --no-prmstar shrink
#            the full run (the settings are written into suite.md). --report only rewrites results.json and
#            suite.md from the scenes done so far. --scenes runs only those scenes (labels of
#            suite_scenes.sh); --modes trains only these loss modes (full always; the ablations' mpc planners
#            need theirs: `--modes full` runs guided and mpc on full beside the baselines at a quarter of the
#            training); --planners runs only these (names as `ompl-hnt bench --planners` takes them, e.g.
#            HNTFields-mpc,HNTFields-mpc@roadmap,FMM: the ablations without the baselines' hours); --out
#            writes elsewhere than benchmarks/results/suite (a full-size run beside the committed smaller one).
set -euo pipefail
all_args="$*"
quick=0 fresh=0 queries_arg="" epochs_arg="" prmstar=1 report=0 only="" out="" modes="full,pde,roadmap,eikonal"
planners_arg=""
usage() {
  echo "usage: $0 [--quick] [--fresh] [--queries N] [--epochs E] [--no-prmstar] [--report] [--scenes L,...] [--modes M,...] [--planners P,...] [--out DIR]" >&2
  exit 2
}
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 ;;
    --fresh) fresh=1 ;;
    --queries) queries_arg=${2:?}; shift ;;
    --epochs) epochs_arg=${2:?}; shift ;;
    --no-prmstar) prmstar=0 ;;
    --report) report=1 ;;
    --scenes) only=${2:?}; shift ;;
    --modes) modes=${2:?}; shift ;;
    --planners) planners_arg=${2:?}; shift ;;
    --out) out=${2:?}; shift ;;
    *) usage ;;
  esac
  shift
done
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data/movingai_hog2}
[ -n "$out" ] || out=$([ $quick -eq 1 ] && echo build/suite-quick || echo benchmarks/results/suite)
cache=$bin/suite-models
mkdir -p "$out" "$cache"
source "$(dirname "$0")/suite_scenes.sh"
if [ $quick -eq 1 ]; then
  queries=20 train_args="--epochs 5"
  scenes=("rooms3x3 gen:rooms2d?rows=3&cols=3&seed=1" "room-64-64-16 $data/mapf/room-64-64-16.map")
else
  queries=100 train_args=""
  scenes=("${suite_scenes[@]}")
fi
if [ -n "$only" ]; then
  chosen=()
  for entry in "${scenes[@]}"; do
    [[ ",$only," == *",${entry%% *},"* ]] && chosen+=("$entry")
  done
  [ ${#chosen[@]} -gt 0 ] || { echo "--scenes $only: no such scene" >&2; exit 2; }
  scenes=("${chosen[@]}")
fi
[ -n "$queries_arg" ] && queries=$queries_arg
[ -n "$epochs_arg" ] && train_args="--epochs $epochs_arg"
ablations=()
IFS=, read -r -a chosen_modes <<< "$modes"
for mode in "${chosen_modes[@]}"; do
  case $mode in
    full) ;;
    pde|roadmap|eikonal) [[ " ${ablations[*]} " == *" $mode "* ]] || ablations+=("$mode") ;;
    *) echo "--modes: unknown loss mode '$mode' (full, pde, roadmap or eikonal)" >&2; exit 2 ;;
  esac
done
# What training adds: the same planners on the same roadmap with a field trained for 100 steps (bench makes it).
planners="HNTFields,HNTFields-mpc,HNTFields@untrained,HNTFields-mpc@untrained"
for mode in "${ablations[@]}"; do planners="$planners,HNTFields-mpc@$mode"; done
planners="$planners,RRTConnect,LazyPRM,FMM"
# PRM* optimises until the limit: 10 s for every query, so only the full run has it.
[ $quick -eq 1 ] || [ $prmstar -eq 0 ] || planners="$planners,PRMstar"
[ -z "$planners_arg" ] || planners=$planners_arg
for entry in "${scenes[@]}"; do
  [ $report -eq 1 ] && break
  read -r label scene <<< "$entry"
  result=$out/$label.json
  if [ -f "$result" ] && [ $fresh -eq 0 ]; then
    echo "== $label: done already ($result)" >&2
    continue
  fi
  extra=()
  for mode in full "${ablations[@]}"; do
    key=$(suite_model_key "$scene" "$mode" "$train_args")
    model=$cache/$key.hnt
    if [ ! -f "$model" ]; then
      echo "== $label: train $mode" >&2
      # shellcheck disable=SC2086
      "$bin/ompl-hnt" train "$scene" --mode "$mode" $train_args --out "$model" --json > "$cache/$key.train.json"
    fi
    [ "$mode" = full ] && full=$model || extra+=(--extra-model "$mode=$model")
  done
  echo "== $label: bench" >&2
  "$bin/ompl-hnt" bench "$scene" --model "$full" "${extra[@]}" --queries "$queries" --planners "$planners" \
    --log "$out/$label.log" --json > "$result.tmp"
  mv "$result.tmp" "$result"
done
python3 - "$out" "${all_args/ --report/}" "${scenes[@]}" <<'PY'
import json, os, sys
out, args, entries = sys.argv[1], sys.argv[2], [e.split(" ", 1)[0] for e in sys.argv[3:]]
missing = [l for l in entries if not os.path.exists(os.path.join(out, l + ".json"))]
results = {l: json.load(open(os.path.join(out, l + ".json"))) for l in entries if os.path.exists(os.path.join(out, l + ".json"))}
tmp = os.path.join(out, "results.json.tmp")
json.dump(results, open(tmp, "w"), indent=2)
os.replace(tmp, os.path.join(out, "results.json"))
lines = ["# Benchmark suite", "", f"Command: `benchmarks/suite.sh {args}`. "
         "Success: exact, valid, within the limit; hard: FMM path >= 1.5 x straight line; times include OMPL's "
         "simplification for sampling planners; length relative to FMM over queries both solved. "
         "HNTFields-mpc@MODE is the pure-field planner on the model trained with that loss mode.", ""]
if missing:
    lines += ["Not run yet (the script resumes with them): " + ", ".join(missing) + ".", ""]
for label, r in results.items():
    lines += [f"## {label} ({r['queries']} queries, {r['hard_queries']} hard)", "",
              "| planner | success | hard success | median [ms] | mean ± sd [ms] | length / FMM |", "|---|---:|---:|---:|---:|---:|"]
    for name, p in r["planners"].items():
        hard = f"{100*p['hard']['success_rate']:.0f}%" if p.get("hard") else "-"
        ratio = f"{p['length_ratio_fmm_mean']:.3f}" if p["length_ratio_fmm_mean"] is not None else "-"
        lines.append(f"| {name} | {100*p['success_rate']:.0f}% | {hard} | {1000*p['time_median_s']:.2f} | "
                     f"{1000*p['time_mean_s']:.1f} ± {1000*p['time_sd_s']:.1f} | {ratio} |")
    lines.append("")
open(os.path.join(out, "suite.md.tmp"), "w").write("\n".join(lines) + "\n")
os.replace(os.path.join(out, "suite.md.tmp"), os.path.join(out, "suite.md"))
print("\n".join(lines))
PY
