#!/usr/bin/env bash
# PRM* beside RRTConnect and FMM on the suite's scenes, on the first N of the suite's queries (same seed), in
# one bench process per scene: PRM* optimises for the whole 10 s limit on every query, so the suite itself
# leaves it out unless run at full size. Needs the suite's cached `full` models (benchmarks/suite.sh with the
# same --epochs). Usage: benchmarks/prmstar.sh [QUERIES] [EPOCHS]  (defaults 10, 40)
# Writes benchmarks/results/prmstar/SCENE.json and benchmarks/results/prmstar/prmstar.md.
set -euo pipefail
queries=${1:-10}
epochs=${2:-40}
bin=${OMPL_HNT_BUILD:-build}
data=${OMPL_HNT_DATA:-../shared/data/movingai_hog2}
out=benchmarks/results/prmstar
mkdir -p "$out"
source "$(dirname "$0")/suite_scenes.sh"
for entry in "${suite_scenes[@]}"; do
  read -r label scene <<< "$entry"
  [ -f "$out/$label.json" ] && continue
  key=$(suite_model_key "$scene" full "--epochs $epochs")
  echo "== $label" >&2
  "$bin/ompl-hnt" bench "$scene" --model "$bin/suite-models/$key.hnt" --queries "$queries" \
    --planners HNTFields,PRMstar,RRTConnect,FMM --json > "$out/$label.json.tmp"
  mv "$out/$label.json.tmp" "$out/$label.json"
done
python3 - "$out" "$queries" > benchmarks/results/prmstar/prmstar.md.tmp <<'PY'
import glob, json, os, sys
print(f"# PRM* on the suite's scenes\n\nCommand: `benchmarks/prmstar.sh {sys.argv[2]}` (the first {sys.argv[2]} of the "
      "suite's queries, one bench process per scene, 10 s limit; PRM* optimises for the whole limit, so its time "
      "is the limit; length relative to FMM over queries both solved).\n")
print("| scene | planner | success | hard success | median [ms] | length / FMM |")
print("|---|---|---:|---:|---:|---:|")
for f in sorted(glob.glob(sys.argv[1] + "/*.json")):
    d = json.load(open(f))
    for name in ("HNTFields", "PRMstar", "RRTConnect"):
        p = d["planners"][name]
        hard = p.get("hard") or {}
        hs = f"{100 * hard['success_rate']:.0f}% of {hard['queries']}" if hard.get("queries") else "–"
        ratio = p.get("length_ratio_fmm_mean")
        median = p.get("time_median_s")
        print(f"| {os.path.basename(f)[:-5]} | {name} | {100 * p['success_rate']:.0f}% | {hs} | "
              f"{'–' if median is None else f'{1000 * median:.1f}'} | {'–' if ratio is None else f'{ratio:.3f}'} |")
PY
mv benchmarks/results/prmstar/prmstar.md.tmp benchmarks/results/prmstar/prmstar.md
cat benchmarks/results/prmstar/prmstar.md
