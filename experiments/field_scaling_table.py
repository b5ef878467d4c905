"""The scaling table of experiments/field_scaling.sh: one row per scene and training, by room count.

    python3 experiments/field_scaling_table.py RESULTS_DIR COMMAND > field_scaling.md
"""
import glob
import json
import os
import sys


def pct(x):
    return "–" if x is None else f"{100 * x:.0f} %"


def main(folder, command):
    runs = [json.load(open(p)) for p in glob.glob(os.path.join(folder, "*.json")) if not p.endswith("field_scaling.json")]
    runs.sort(key=lambda r: (r["rooms"], r["label"]))
    rows = ["| scene | rooms | training | train [s] | direction (straight line) | far direction | median error "
            "| mpc success | mpc hard (queries) | field rescued | untrained rescued | field median [ms] |",
            "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in runs:
        for t in r["trainings"]:
            e = t["eval"]
            rows.append(
                f"| {r['label']} | {r['rooms']} | {t['training']} | {t['train']['train_time_s']:.0f} | "
                f"{pct(e['direction_agreement'])} ({pct(e['straight_line_direction_agreement'])}) | "
                f"{pct(e['far']['direction_agreement'])} | {pct(e['median_rel_error'])} | "
                f"{pct(t['mpc']['success_rate'])} | "
                f"{pct(t['mpc']['hard']['success_rate'] if r['hard_queries'] else None)} ({r['hard_queries']}) | "
                f"{pct(t['field'].get('rescue_rate'))} | {pct(r['untrained_field'].get('rescue_rate'))} | "
                f"{1e3 * t['field']['time_median_s']:.1f} |")
    json.dump(runs, open(os.path.join(folder, "field_scaling.json.tmp"), "w"), indent=1)
    os.replace(os.path.join(folder, "field_scaling.json.tmp"), os.path.join(folder, "field_scaling.json"))
    print(f"# Where the field breaks as maps grow\n\nCommand: `{command}` (one bench process per scene, "
          f"{runs[0]['queries'] if runs else 0} queries, {runs[0]['time_limit_s'] if runs else 0} s limit). "
          "Direction: −∇T within cosine 0.9 of FMM's over 400 pairs (the straight line's in brackets); far: "
          "pairs whose geodesic is at least 1.5 x the straight line; rescued: queries where the roadmap finished field-first "
          "inference's plan (untrained: the same roadmap with a field trained for 100 steps).\n")
    print("\n".join(rows))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
