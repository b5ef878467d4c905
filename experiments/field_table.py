#!/usr/bin/env python3
"""The markdown table of experiments/field_experiments.sh from its JSON rows.

Usage: field_table.py ROWS.json SCENE EPOCHS COMMAND_ARGUMENT...   (prints the table)
A row with a "measured_as" key came from another run than the command shows (rows merged across runs); the
table names that run below it.
"""
import json
import sys

rows = json.load(open(sys.argv[1]))
scene, epochs, command = sys.argv[2], sys.argv[3], " ".join(sys.argv[4:])
mpc = any("mpc" in r for r in rows)
print(f"# Time-field accuracy against FMM\n\nScene `{scene}`, {epochs} epochs unless a config names its own, "
      "batch 2000, the default pairs, width, blocks and sigma unless the config says otherwise; 400 random free "
      "pairs (40 goals). near: FMM geodesic < 1.5 x straight line; far: >= 1.5 x. Command: "
      f"`experiments/field_experiments.sh {command}`\n")
print("| config | pairs | epochs | train [s] | step [ms] | median err | p90 err | bias | direction | near median "
      "| near bias | far median | far bias | far direction |" + (" mpc | mpc hard |" if mpc else ""))
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|" + ("---:|---:|" if mpc else ""))


def pct(x):
    return f"{100 * x:.1f}%"


def mpc_cells(r):
    """Pure-field MPC's success on all queries and solved / hard queries, where the run benched it."""
    m = r.get("mpc")
    if not m:
        return " - | - |" if mpc else ""
    hard = round(m["hard"]["success_rate"] * m["hard_queries"]) if m.get("hard") else 0
    return f" {pct(m['success_rate'])} | {hard} / {m['hard_queries']} |"


for r in rows:
    t, e = r["train"], r["eval"]
    print(f"| {r['label']} | {t['pairs']} | {t['epochs']} | {t['train_time_s']:.0f} | {t['step_ms']:.1f} | "
          f"{pct(e['median_rel_error'])} | {pct(e['p90_rel_error'])} | {pct(e['median_signed_error'])} | "
          f"{pct(e['direction_agreement'])} | {pct(e['near']['median_rel_error'])} | "
          f"{pct(e['near']['median_signed_error'])} | {pct(e['far']['median_rel_error'])} | "
          f"{pct(e['far']['median_signed_error'])} | {pct(e['far']['direction_agreement'])} |" + mpc_cells(r))


def origin(m):
    return f"{m['file']}, as `{m['label']}` (`{m['args'].strip()}`)" if isinstance(m, dict) else str(m)


merged = [r for r in rows if "measured_as" in r]
if merged:
    print("\nRows measured in other runs: " + "; ".join(f"{r['label']}: {origin(r['measured_as'])}" for r in merged)
          + ".")
