#!/usr/bin/env bash
# Does the pure-field planner (HNTFields-mpc) fail for want of search, or because of the field? Runs it with
# its default knobs and with one knob changed at a time on the suite's `full` models (benchmarks/suite.sh with
# the same --epochs must have trained them), the suite's queries each, beside FMM for the hard subset.
# Usage: experiments/mpc_knobs.sh [QUERIES (50)] [EPOCHS (40; 'default': the default training)]
#          [--scenes L,... (den312d,room-64-64-16; 'all': the suite's)] [--configs 'NAME:K=V K=V;...'] [--out NAME]
#   (from the repository root). Without --configs: more samples, more patience, more steps, a longer horizon,
#   more noise. Writes experiments/results/NAME.json and NAME.md (NAME: mpc_knobs/suite_scenes).
set -euo pipefail
positional=() only="den312d,room-64-64-16" name=mpc_knobs/suite_scenes configs_arg=""
configs=("default:" "samples32:samples=32" "patience8:patience=8" "steps2000:max_steps=2000"
         "samples32+patience8:samples=32 patience=8" "horizon6:horizon=6" "noise1:noise=1.0")
while [ $# -gt 0 ]; do
  case $1 in
    --scenes) only=${2:?}; shift ;;
    --configs) configs_arg=${2:?}; IFS=';' read -r -a configs <<< "$configs_arg"; shift ;;
    --out) name=${2:?}; shift ;;
    *) positional+=("$1") ;;
  esac
  shift
done
queries=${positional[0]:-50} epochs=${positional[1]:-40}
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data/movingai_hog2}
out=experiments/results/$name
mkdir -p "$(dirname "$out")"
train_args="--epochs $epochs"
[ "$epochs" = default ] && train_args=""
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source benchmarks/suite_scenes.sh
labels=() chosen=()
for entry in "${suite_scenes[@]}"; do
  read -r label scene <<< "$entry"
  [ "$only" = all ] || [[ ",$only," == *",$label,"* ]] || continue
  labels+=("$label") chosen+=("$entry")
done
IFS=, read -r -a wanted <<< "$only"
if [ ${#labels[@]} -eq 0 ] || { [ "$only" != all ] && [ ${#labels[@]} -ne ${#wanted[@]} ]; }; then
  echo "--scenes: '$only' names a scene the suite does not have (suite_scenes.sh)" >&2
  exit 2
fi
for entry in "${chosen[@]}"; do
  read -r label scene <<< "$entry"
  model=$bin/suite-models/$(suite_model_key "$scene" full "$train_args").hnt
  [ -f "$model" ] || { echo "no suite model $model: run benchmarks/suite.sh with these epochs first" >&2; exit 1; }
  for config in "${configs[@]}"; do
    args=()
    for kv in ${config#*:}; do args+=(--set "$kv"); done
    echo "== $label: ${config%%:*}" >&2
    "$bin/ompl-hnt" bench "$scene" --model "$model" --queries "$queries" --planners HNTFields-mpc,FMM \
      "${args[@]}" --json > "$work/$label.${config%%:*}.json"
  done
done
command="experiments/mpc_knobs.sh $queries $epochs"
[ "$only" = "den312d,room-64-64-16" ] || command+=" --scenes $only"
[ -z "$configs_arg" ] || command+=" --configs '$configs_arg'"
[ "$name" = mpc_knobs ] || command+=" --out $name"
python3 - "$work" "$out" "$command" "$epochs" "${labels[*]}" "${configs[@]}" <<'PY'
import json, os, sys
work, out, command, epochs, labels, configs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5].split(), sys.argv[6:]
rows = []
for scene in labels:
    for c in configs:
        name, sets = c.split(":", 1)
        p = json.load(open(os.path.join(work, f"{scene}.{name}.json")))["planners"]["HNTFields-mpc"]
        rows.append({"scene": scene, "config": name, "set": sets, "success_rate": p["success_rate"],
                     "hard_success_rate": p["hard"]["success_rate"], "time_median_s": p["time_median_s"],
                     "time_mean_s": p["time_mean_s"]})
json.dump(rows, open(out + ".json.tmp", "w"), indent=2)
os.replace(out + ".json.tmp", out + ".json")
training = "the default training" if epochs == "default" else f"{epochs} epochs"
lines = ["# Pure-field MPC: search knobs against the field", "",
         f"Command: `{command}` (configs: "
         + "; ".join(f"{c.split(':', 1)[0]}: {c.split(':', 1)[1] or 'the defaults'}" for c in configs)
         + f"). HNTFields-mpc on the suite's `full` model ({training}), the suite's queries, one knob changed "
         "at a time (`--set`); hard: FMM path >= 1.5 x straight line.", "",
         "| scene | config | success | hard success | median [ms] | mean [ms] |", "|---|---|---:|---:|---:|---:|"]
for r in rows:
    lines.append(f"| {r['scene']} | {r['config']} | {100*r['success_rate']:.0f}% | "
                 f"{100*r['hard_success_rate']:.0f}% | {1000*r['time_median_s']:.1f} | {1000*r['time_mean_s']:.1f} |")
pooled = {}
for r in rows:
    pooled.setdefault(r["config"], []).append(r["success_rate"])
if len(labels) > 1:
    lines += ["", "| config | success over the scenes (mean) |", "|---|---:|"]
    lines += [f"| {c} | {100*sum(v)/len(v):.1f}% |" for c, v in pooled.items()]
open(out + ".md.tmp", "w").write("\n".join(lines) + "\n")
os.replace(out + ".md.tmp", out + ".md")
print("\n".join(lines))
PY
