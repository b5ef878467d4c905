#!/usr/bin/env bash
# Does the field carry the plan (issue 31)? One bench process per scene, travel time as the objective: guided
# HNTFields, field-first HNTFields (MPC on T, the roadmap only where it stalls) and pure-field mpc, each on the
# trained model and on the untrained control (@untrained: same roadmap, 100 steps), beside FMM and RRTConnect.
# Usage: benchmarks/field_first.sh SCENE MODEL OUT_PREFIX [QUERIES]   (writes OUT_PREFIX.json and .md)
set -euo pipefail
scene=$1 model=$2 out=$3 queries=${4:-100}
bin=${OMPL_HNT_BIN:-build/ompl-hnt}
planners=HNTFields,HNTFields-field,HNTFields-mpc,HNTFields@untrained,HNTFields-field@untrained,HNTFields-mpc@untrained,RRTConnect,FMM
mkdir -p "$(dirname "$out")"
command="$bin bench '$scene' --model $model --queries $queries --time-limit 10 --objective time --planners $planners --json"
"$bin" bench "$scene" --model "$model" --queries "$queries" --time-limit 10 --objective time \
  --planners "$planners" --json > "$out.json.tmp"
mv "$out.json.tmp" "$out.json"
python3 - "$out" "$command" <<'PY'
import json, sys
out, command = sys.argv[1], sys.argv[2]
d = json.load(open(out + ".json"))
def pct(x): return "–" if x is None else f"{100 * x:.0f} %"
def num(x, f="{:.2f}"): return "–" if x is None else f.format(x)
rows = ["| planner | success | hard ({}) | median [ms] | travel time / FMM | length / FMM | rescued |".format(d["hard_queries"]),
        "|---|---:|---:|---:|---:|---:|---:|"]
for name, p in d["planners"].items():
    hard = p["hard"]["success_rate"] if p.get("hard") else None
    rows.append(f"| {name} | {pct(p['success_rate'])} | {pct(hard)} | {1e3 * p['time_median_s']:.2f} | "
                f"{num(p.get('cost_ratio_fmm_mean'))} | {num(p.get('length_ratio_fmm_mean'))} | {pct(p.get('rescue_rate'))} |")
open(out + ".md", "w").write(f"# Field first: {d['scene']}\n\nCommand: `{command}` ({d['queries']} queries, travel time "
                             "under S* as the objective; ratios are means over the successes).\n\n" + "\n".join(rows) + "\n")
print(open(out + ".md").read())
PY
