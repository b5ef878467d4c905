#!/usr/bin/env bash
# The paper's Table II on our scenes: `full` and `pde` trained on 10k, 20k, 50k and 100k pairs for the same
# number of optimiser steps (the epochs follow from the pair count, so only the data changes), then the
# pure-field planner (HNTFields-mpc) on every model, side by side in one `ompl-hnt bench` process per scene.
# Models are cached in build/sample-models/.
# Writes benchmarks/results/sample_efficiency/ (per scene .json) and benchmarks/results/sample_efficiency/sample_efficiency.{json,md}.
# Usage: benchmarks/sample_efficiency.sh [STEPS (10000: the default training's)] [QUERIES (50)]
#   (from the repository root)
set -euo pipefail
steps=${1:-10000} queries=${2:-50} batch=2000
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data/movingai_hog2}
out=benchmarks/results/sample_efficiency
cache=$bin/sample-models
mkdir -p "$out" "$cache"
scenes=("rooms3x3 gen:rooms2d?rows=3&cols=3&seed=1" "room-64-64-16 $data/mapf/room-64-64-16.map"
        "den312d $data/mapf/den312d.map")
sizes=(10000 20000 50000 100000)
for entry in "${scenes[@]}"; do
  read -r label scene <<< "$entry"
  [ -f "$out/$label.json" ] && continue
  extra=() planners=() main=""
  for mode in full pde; do
    for pairs in "${sizes[@]}"; do
      epochs=$(( (steps * batch + pairs - 1) / pairs ))
      model=$cache/$(printf '%s|%s|%s|%s' "$scene" "$mode" "$pairs" "$epochs" | sha1sum | cut -c1-16).hnt
      if [ ! -f "$model" ]; then
        echo "== $label: train $mode on $pairs pairs" >&2
        "$bin/ompl-hnt" train "$scene" --mode "$mode" --pairs "$pairs" --epochs "$epochs" --out "$model" --json \
          > "$model.train.json"
      fi
      cp "$model.train.json" "$out/$label-$mode-$pairs.train.json"
      extra+=(--extra-model "$mode-$pairs=$model")
      planners+=("HNTFields-mpc@$mode-$pairs")
      [ "$mode-$pairs" = full-100000 ] && main=$model
    done
  done
  echo "== $label: bench" >&2
  "$bin/ompl-hnt" bench "$scene" --model "$main" "${extra[@]}" --queries "$queries" \
    --planners "$(IFS=,; echo "${planners[*]}"),FMM" --json > "$out/$label.json.tmp"
  mv "$out/$label.json.tmp" "$out/$label.json"
done
python3 - "$out" "$steps" "$queries" "${scenes[@]}" <<'PY'
import json, os, sys
out, steps, queries, labels = sys.argv[1], sys.argv[2], sys.argv[3], [e.split(" ", 1)[0] for e in sys.argv[4:]]
rows = []
for label in labels:
    path = os.path.join(out, label + ".json")
    if not os.path.exists(path):
        continue
    bench = json.load(open(path))
    for name, p in bench["planners"].items():
        if "@" not in name:
            continue
        mode, pairs = name.split("@")[1].split("-")
        t = json.load(open(os.path.join(out, f"{label}-{mode}-{pairs}.train.json")))
        rows.append({"scene": label, "mode": mode, "pairs": int(pairs), "success_rate": p["success_rate"],
                     "hard_success_rate": p["hard"]["success_rate"] if p.get("hard") else None,
                     "hard_queries": bench["hard_queries"], "epochs": t["epochs"],
                     "roadmap_time_s": t.get("roadmap_time_s"), "pairs_time_s": t.get("pairs_time_s"),
                     "train_time_s": t["train_time_s"]})
rows.sort(key=lambda r: (labels.index(r["scene"]), r["mode"], r["pairs"]))
json.dump({"steps": int(steps), "queries": int(queries), "rows": rows}, open(os.path.join(out, "sample_efficiency.json.tmp"), "w"), indent=2)
os.replace(os.path.join(out, "sample_efficiency.json.tmp"), os.path.join(out, "sample_efficiency.json"))
lines = ["# Sample efficiency (the paper's Table II)", "",
         f"Command: `benchmarks/sample_efficiency.sh {steps} {queries}`. Pure-field planner (HNTFields-mpc) on "
         f"{queries} random queries per scene, every model in one bench process; {steps} steps of batch 2000 "
         "whatever the pair count (the epochs follow). Data generation = pairs and their roadmap bounds; the "
         "roadmap is built once per model "
         "(same seed, same roadmap). Times were measured while other benchmarks shared the 2 cores: compare "
         "within a row group only.", "",
         "| scene | mode | pairs | epochs | mpc success | mpc hard success | roadmap [s] | pairs [s] "
         "| training [s] |",
         "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
for r in rows:
    hard = (f"{100 * r['hard_success_rate']:.0f}% of {r['hard_queries']}"
            if r["hard_success_rate"] is not None else "-")
    lines.append(f"| {r['scene']} | {r['mode']} | {r['pairs']} | {r['epochs']} | "
                 f"{100 * r['success_rate']:.0f}% | {hard} | {r['roadmap_time_s']:.1f} | "
                 f"{r['pairs_time_s']:.1f} | {r['train_time_s']:.0f} |")
open(os.path.join(out, "sample_efficiency.md.tmp"), "w").write("\n".join(lines) + "\n")
os.replace(os.path.join(out, "sample_efficiency.md.tmp"), os.path.join(out, "sample_efficiency.md"))
print("\n".join(lines))
PY
