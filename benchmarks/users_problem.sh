#!/usr/bin/env bash
# trainTimeField(si) on a user's own OMPL problem: OMPL's 2D planner-test grids (env1 15 x 15, env2 100 x 1200)
# with the harness's kind of grid checker (no clearance: the plugin estimates it), a field of EPOCHS epochs,
# then QUERIES random queries planned by HNTFields and RRTConnect (1 s limit), every path re-checked by the
# user's motion validator. Results: OUT/envK.json and OUT/users_problem.md.
# Usage: benchmarks/users_problem.sh BIN OUT [QUERIES (100)] [EPOCHS (1)]
#        (BIN: the build or install folder holding benchmarks/ompl_hnt_users_problem or bin/)
set -euo pipefail
bin=$1 out=$2 queries=${3:-100} epochs=${4:-1}
program=$bin/benchmarks/ompl_hnt_users_problem
[ -x "$program" ] || program=$bin/bin/ompl_hnt_users_problem
envs=${OMPL_HNT_DATA:-../shared/data}/ompl_core/tests_resources
mkdir -p "$out"
for env in env1 env2; do
  echo "== $env" >&2
  "$program" "$envs/$env.txt" --queries "$queries" --epochs "$epochs" > "$out/$env.json"
done
python3 - "$out" "$queries" "$epochs" <<'PY' > "$out/users_problem.md"
import json, sys
out, queries, epochs = sys.argv[1:]
print(f"# trainTimeField(si) on OMPL's 2D test grids\n\nCommand: `benchmarks/users_problem.sh BIN OUT {queries} {epochs}`."
      " The harness's kind of grid checker (no clearance: estimated by sampling), OMPL's discrete motion validator;"
      " paths re-checked by it. Times in ms (medians), training in s.\n")
print("| grid | train s (pairs) | roadmap nodes (components) | checker calls in training | outside bounds | HNTFields success / ms / length | RRTConnect success / ms / length |")
print("|---|---:|---:|---:|---:|---:|---:|")
for env in ("env1", "env2"):
    d = json.load(open(f"{out}/{env}.json"))
    cell = lambda p: f"{100 * p['success_rate']:.0f} % / {1000 * p['time_median_s']:.3f} / {p['length_median']:.1f}"
    print(f"| {env} {d['cells'][0]} x {d['cells'][1]} | {d['train_s']:.1f} ({d['pairs_s']:.1f}) | {d['roadmap_nodes']} ({d['roadmap_components']}) |"
          f" {d['checker_calls_in_training'] / 1e6:.1f} M | {d['states_outside_the_bounds']} |"
          f" {cell(d['planners']['HNTFields'])} | {cell(d['planners']['RRTConnect'])} |")
PY
cat "$out/users_problem.md"
