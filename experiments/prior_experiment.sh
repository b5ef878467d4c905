#!/usr/bin/env bash
# The residual head: the roadmap-bounds field as a prior that a network corrects (T = T_prior e^y),
# beside the plain modes, on one scene. Trains each model, evaluates it against FMM (near/far error,
# direction) and runs the pure-field planner (HNTFields-mpc) on every model in one bench process.
# Usage: experiments/prior_experiment.sh LABEL SCENE [EPOCHS] [QUERIES]  (defaults 40 epochs, 50 queries)
# Writes experiments/results/prior/LABEL.json and regenerates experiments/results/prior/prior.md from every
# scene done. Models: $OMPL_HNT_BUILD/prior-models (OMPL_HNT_BUILD defaults to build).
set -euo pipefail
label=${1:?usage: prior_experiment.sh LABEL SCENE [EPOCHS] [QUERIES]}
scene=${2:?usage: prior_experiment.sh LABEL SCENE [EPOCHS] [QUERIES]}
epochs=${3:-40}
queries=${4:-50}
bin=${OMPL_HNT_BUILD:-build}
models=$bin/prior-models/$label
out=experiments/results/prior
mkdir -p "$models" "$out"
# name, then `ompl-hnt train` arguments; the prior gets as many epochs as the residual (smooth-prior: the
# prior with Fourier scale 1 instead of 2)
e=$epochs
configs=("full --mode full --epochs $e" "full2x --mode full --epochs $((2 * e))" "roadmap --mode roadmap --epochs $e"
         "prior+full --mode full --epochs $e --prior-epochs $e" "prior+pde --mode pde --epochs $e --prior-epochs $e"
         "smooth-prior+full --mode full --epochs $e --prior-epochs $e --prior-sigma 1")
rows="[]"
extra=()
for config in "${configs[@]}"; do
  read -r name args <<< "$config"
  model=$models/$name.hnt
  if [ ! -f "$model" ]; then
    echo "== $label: train $name ($args)" >&2
    # shellcheck disable=SC2086
    "$bin/ompl-hnt" train "$scene" $args --out "$model" --json > "$models/$name.train.json"
  fi
  [ -f "$models/$name.eval.json" ] ||
    "$bin/ompl-hnt" eval "$scene" --model "$model" --pairs 400 --goals 40 --json > "$models/$name.eval.json"
  rows=$(python3 -c 'import json,sys; r=json.loads(sys.argv[1]); r.append({"name":sys.argv[2],"args":sys.argv[3],
"train":json.load(open(sys.argv[4])),"eval":json.load(open(sys.argv[5]))}); print(json.dumps(r))' \
    "$rows" "$name" "$args" "$models/$name.train.json" "$models/$name.eval.json")
  [ "$name" = full ] || extra+=(--extra-model "$name=$model")
done
planners=FMM,HNTFields-mpc  # FMM marks the hard queries
for config in "${configs[@]:1}"; do planners="$planners,HNTFields-mpc@${config%% *}"; done
echo "== $label: bench" >&2
"$bin/ompl-hnt" bench "$scene" --model "$models/full.hnt" "${extra[@]}" --queries "$queries" \
  --planners "$planners" --json > "$models/bench.json"
python3 - "$out/$label.json.tmp" "$label" "$scene" "$epochs" "$rows" "$models/bench.json" <<'PY'
import json, sys
path, label, scene, epochs, rows, bench = sys.argv[1:]
json.dump({"label": label, "scene": scene, "epochs": int(epochs), "models": json.loads(rows),
           "bench": json.load(open(bench))}, open(path, "w"), indent=1)
PY
mv "$out/$label.json.tmp" "$out/$label.json"
python3 - "$out" > experiments/results/prior/prior.md.tmp <<'PY'
import glob, json, sys
pct = lambda x: f"{100 * x:.1f}%"
print("# Residual head on the roadmap prior (issue 4)\n")
print("bias: median signed error (< 0: too short). Train time includes the prior's; the benches shared the 2 cores "
      "with other runs, so compare times within a table only.\n")
print("`experiments/prior_experiment.sh LABEL SCENE [EPOCHS] [QUERIES]`; `prior+MODE` trains the roadmap-bounds "
      "field for EPOCHS epochs, then MODE's losses for EPOCHS more as a residual on it (T = T_prior e^y); "
      "`full2x` is `full` with both budgets. Field error against FMM on 400 pairs (40 goals; near: geodesic "
      "< 1.5 x straight line); mpc: the pure-field planner (HNTFields-mpc) on the same queries, one bench "
      "process per scene, 10 s limit.\n")
for f in sorted(glob.glob(sys.argv[1] + "/*.json")):
    d = json.load(open(f))
    p = d["bench"]["planners"]
    print(f"## {d['label']} ({d['epochs']} epochs, {d['bench']['queries']} queries, "
          f"{d['bench']['hard_queries']} hard)\n")
    print("| model | train [s] | median err | bias | near | far | direction | mpc success | mpc hard | mpc median [ms] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m in d["models"]:
        key = "HNTFields-mpc" if m["name"] == "full" else "HNTFields-mpc@" + m["name"]
        e, t, b = m["eval"], m["train"], p[key]
        seconds = t["train_time_s"] + t.get("prior_train_time_s", 0)
        print(f"| {m['name']} | {seconds:.0f} | {pct(e['median_rel_error'])} | {pct(e['median_signed_error'])} | "
              f"{pct(e['near']['median_rel_error'])} | "
              f"{pct(e['far']['median_rel_error'])} | {pct(e['direction_agreement'])} | {pct(b['success_rate'])} | "
              f"{pct(b['hard']['success_rate'])} | {1000 * b['time_median_s']:.1f} |")
    print()
PY
mv experiments/results/prior/prior.md.tmp experiments/results/prior/prior.md
cat experiments/results/prior/prior.md
