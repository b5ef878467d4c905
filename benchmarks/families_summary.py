"""The summary of benchmarks/families.sh: one row per robot and family in a results folder.

    python3 benchmarks/families_summary.py RESULTS_DIR COMMAND TIME_LIMIT
"""
import glob
import json
import os
import sys


def ms(x):
    return "–" if x is None else f"{1e3 * x:.2f}"


def main(folder, command, limit):
    names = sorted(os.path.basename(p)[:-len(".json")] for p in glob.glob(os.path.join(folder, "*.json"))
                   if not p.endswith(".train.json") and os.path.basename(p) != "families.json")
    rows, summary = [], {}
    for name in names:
        bench = json.load(open(os.path.join(folder, name + ".json")))
        train = json.load(open(os.path.join(folder, name + ".train.json")))
        h, r = bench["planners"]["HNTFields"], bench["planners"]["RRTConnect"]
        summary[name] = {"queries": bench["queries"], "valid_requests": bench["valid_requests"],
                         "roadmap_nodes": train["roadmap_nodes"], "roadmap_components": train["roadmap_components"],
                         "roadmap_joins": train.get("roadmap_joins"), "roadmap_time_s": train["roadmap_time_s"],
                         "training_wall_s": train["wall_s"], "roadmap_split_queries": bench.get("roadmap_split_queries"),
                         "planners": {"HNTFields": h, "RRTConnect": r}}
        robot, family = name.split("_", 1)
        rows.append(f"| {robot} | {family} | {bench['queries']} ({bench['valid_requests']}) | "
                    f"{train['roadmap_nodes']:,} | {train['roadmap_components']} ({train.get('roadmap_joins', '–')}) | "
                    f"{train['roadmap_time_s']:.1f} | {train['wall_s']:.0f} | "
                    f"{100 * h['success_rate']:.0f} %, {ms(h['time_median_s'])} | {h.get('sampled_by_fallback', 0)} | "
                    f"{100 * r['success_rate']:.0f} %, {ms(r['time_median_s'])} | "
                    f"{h['collisions']} / {r['collisions']} |")
    lines = ["# MotionBenchMaker families: guided HNTFields beside RRTConnect", "",
             f"Command: `{command}` (from an installed copy). Per family one field trained on its scene 1, then one "
             "`ompl-hnt bench` process plans the family's requests whose start and goal are free there (valid), "
             "topped up with random pairs the free space joins, both planners on the same queries under the same "
             f"exact validator, {limit} s limit; medians are OMPL's Benchmark time (RRTConnect's with its "
             "simplification). Components: the roadmap's after training (joins: components its searches joined); "
             "fallback: HNTFields' paths by its sampling fallback; collide: paths FCL finds in collision.", "",
             "| robot | family | queries (valid requests) | roadmap nodes | components (joins) | roadmap [s] | "
             "training [s] | HNTFields | fallback | RRTConnect | collide (H / R) |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"] + rows
    with open(os.path.join(folder, "families.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(folder, "families.json"), "w") as f:
        json.dump({"command": command, "time_limit_s": float(limit), "families": summary}, f, indent=2)
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3])
