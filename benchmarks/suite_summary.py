#!/usr/bin/env python3
"""Success over several suite runs together: pools the scenes of each DIR/results.json (suite.sh's output; a
scene in two runs counts once, from the first) and prints, per planner, the queries solved overall and on the
hard subset, with the scenes each planner ran on. Writes OUT.json and OUT.md when --out OUT is given.

Usage: suite_summary.py [--out OUT] DIR...
"""
import argparse
import json
import os


def pooled_scenes(dirs):
    scenes = {}
    for d in dirs:
        for label, result in json.load(open(os.path.join(d, "results.json"))).items():
            scenes.setdefault(label, dict(result, run=d))
    return scenes


def tally(scenes):
    planners = {}
    for label, r in scenes.items():
        for name, p in r["planners"].items():
            t = planners.setdefault(name, {"scenes": [], "queries": 0, "solved": 0, "hard_queries": 0,
                                           "hard_solved": 0})
            t["scenes"].append(label)
            t["queries"] += p["queries"]
            t["solved"] += round(p["success_rate"] * p["queries"])
            if p.get("hard"):
                t["hard_queries"] += p["hard"]["queries"]
                t["hard_solved"] += round(p["hard"]["success_rate"] * p["hard"]["queries"])
    return planners


def table(planners, scenes, command):
    lines = ["# Suite runs pooled", "", f"Command: `benchmarks/suite_summary.py {command}`. Runs: "
             + ", ".join(sorted({r['run'] for r in scenes.values()})) + ".", "",
             "| planner | scenes | queries | success | hard queries | hard success |",
             "|---|---:|---:|---:|---:|---:|"]
    for name, t in sorted(planners.items()):
        hard = f"{100 * t['hard_solved'] / t['hard_queries']:.1f}%" if t["hard_queries"] else "-"
        lines.append(f"| {name} | {len(t['scenes'])} | {t['queries']} | {100 * t['solved'] / t['queries']:.1f}% | "
                     f"{t['hard_queries']} | {hard} |")
    return "\n".join(lines) + "\n"


def write_atomically(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", help="write OUT.json and OUT.md")
    parser.add_argument("dirs", nargs="+", help="suite.sh output folders (with results.json)")
    args = parser.parse_args()
    for d in args.dirs:
        if not os.path.isfile(os.path.join(d, "results.json")):
            parser.error(f"{d}: no results.json (not a suite.sh output folder)")
    scenes = pooled_scenes(args.dirs)
    planners = tally(scenes)
    command = (f"--out {args.out} " if args.out else "") + " ".join(args.dirs)
    text = table(planners, scenes, command)
    if args.out:
        write_atomically(args.out + ".json", json.dumps({"scenes": {l: r["run"] for l, r in scenes.items()},
                                                        "planners": planners}, indent=2) + "\n")
        write_atomically(args.out + ".md", text)
    print(text, end="")


if __name__ == "__main__":
    main()
