#!/usr/bin/env bash
# Field accuracy against FMM (`ompl-hnt eval`, 400 pairs, 40 goals) of the suite's cached `full` models, beside
# pure-field mpc's success on the same scenes: does mpc fail where the field's gradients do? Needs the models of
# a suite.sh run with the same training arguments. Writes OUT.json and OUT.md.
# Usage: experiments/suite_fields.sh SUITE_DIR OUT [TRAIN_ARGS]   (from the repository root; OMPL_HNT_BUILD as in suite.sh)
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 SUITE_DIR OUT [TRAIN_ARGS]" >&2; exit 2; }
suite_dir=$1 out=$2 train_args=${3:-}
bin=${OMPL_HNT_BUILD:-build}
# shellcheck disable=SC2034  # read by suite_scenes.sh
data=${OMPL_HNT_DATA:-../shared/data/movingai_hog2}
source benchmarks/suite_scenes.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC2154  # set by suite_scenes.sh
for entry in "${suite_scenes[@]}"; do
  read -r label scene <<< "$entry"
  model=$bin/suite-models/$(suite_model_key "$scene" full "$train_args").hnt
  [ -f "$suite_dir/$label.json" ] && [ -f "$model" ] || continue
  echo "== $label" >&2
  "$bin/ompl-hnt" eval "$scene" --model "$model" --pairs 400 --goals 40 --json > "$work/$label.eval.json"
  cp "$suite_dir/$label.json" "$work/$label.suite.json"
done
python3 - "$work" "$out" "$*" <<'PY'
import glob, json, os, sys
work, out, args = sys.argv[1:4]
rows = {}
for f in sorted(glob.glob(os.path.join(work, "*.eval.json"))):
    label = os.path.basename(f)[:-len(".eval.json")]
    mpc = json.load(open(os.path.join(work, label + ".suite.json")))["planners"]["HNTFields-mpc"]
    rows[label] = {"eval": json.load(open(f)), "mpc_success_rate": mpc["success_rate"],
                   "mpc_hard_success_rate": mpc["hard"]["success_rate"] if mpc.get("hard") else None}
pct = lambda x: "-" if x is None else f"{100 * x:.1f}%"
lines = ["# Suite fields against FMM", "", f"Command: `experiments/suite_fields.sh {args}`. The `full` model of "
         "each scene, `ompl-hnt eval` on 400 random free pairs (40 goals); mpc: pure-field MPC's success on the "
         "suite's queries.", "",
         "| scene | median err | near median | far median | far bias | direction | far direction | mpc success | mpc hard |",
         "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
for label, r in sorted(rows.items(), key=lambda kv: kv[1]["eval"]["direction_agreement"]):
    e = r["eval"]
    lines.append(f"| {label} | {pct(e['median_rel_error'])} | {pct(e['near']['median_rel_error'])} | "
                 f"{pct(e['far']['median_rel_error'])} | {pct(e['far']['median_signed_error'])} | "
                 f"{pct(e['direction_agreement'])} | {pct(e['far']['direction_agreement'])} | "
                 f"{pct(r['mpc_success_rate'])} | {pct(r['mpc_hard_success_rate'])} |")
for path, text in ((out + ".json", json.dumps(rows, indent=1) + "\n"), (out + ".md", "\n".join(lines) + "\n")):
    open(path + ".tmp", "w").write(text)
    os.replace(path + ".tmp", path)
print("\n".join(lines))
PY
