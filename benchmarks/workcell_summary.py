"""The summary of benchmarks/workcell.sh: one row per workcell and planner, and the informed planners' table.

    python3 benchmarks/workcell_summary.py RESULTS_DIR ROBOT_NAME COMMAND TIME_LIMIT
"""
import glob
import json
import os
import sys


def ms(x):
    return "–" if x is None else f"{1e3 * x:.1f}"


def main(folder, name, command, limit):
    families = sorted(os.path.basename(p)[len("workcell_"):-len(".json")]
                      for p in glob.glob(os.path.join(folder, "workcell_*.json"))
                      if not p.endswith((".informed.json", ".train.json")))
    summary = {"robot": name, "workcells": {}}
    lines = [f"# {name}: MotionBenchMaker workcells", "",
             f"Command: `{command}` (from an installed copy). Per family, problem 1's scene is the workcell: one "
             "field trained on it, then one `ompl-hnt bench` process plans the family's requests whose start and "
             f"goal are free there, topped up with random free pairs, every planner on the same queries, {limit} s "
             "limit, the exact motion check; sampling planners' times include OMPL's simplification. Collide: "
             "successful paths that FCL, checking states 0.0005 of the extent apart, finds in collision. "
             "Batched: `planBatch` over the same queries, per query.", "",
             "| workcell | queries (requests; valid of all) | training [s] | planner | success | median [ms] | × RRTConnect "
             "| first [ms] | batched [ms] | collide |", "|---|---:|---:|---|---:|---:|---:|---:|---:|---:|"]
    informed = ["", "BIT* and AIT* with and without the learned heuristic (travel time as the objective, 1 s per "
                "query, the first queries of the same set): median time to the first solution, and the mean travel "
                "time of the paths at 1 s (over each planner's successes).", "",
                "| workcell | queries | planner | success | first solution [ms] | learned / Euclidean first | cost at 1 s |",
                "|---|---:|---|---:|---:|---:|---:|"]
    for family in families:
        bench = json.load(open(os.path.join(folder, f"workcell_{family}.json")))
        train = json.load(open(os.path.join(folder, f"workcell_{family}.train.json")))
        planners = bench["planners"]
        rrt = planners.get("RRTConnect", {}).get("time_median_s")
        entry = {"queries": bench["queries"], "requests": bench["requests"],
                 "valid_requests": bench["valid_requests"], "invalid_requests": bench["invalid_requests"], "training_wall_s": train["wall_s"], "planners": planners}
        for planner, p in planners.items():
            ratio = f"{rrt / p['time_median_s']:.1f}" if rrt and p["time_median_s"] > 0 and planner != "RRTConnect" else "–"
            lines.append(f"| {family} | {bench['queries']} ({bench['requests']}; "
                         f"{bench['valid_requests']} of {bench['valid_requests'] + bench['invalid_requests']} valid) | {train['wall_s']:.0f} | {planner} | "
                         f"{100 * p['success_rate']:.0f} % | {ms(p['time_median_s'])} | {ratio} | "
                         f"{ms(p.get('first_solution_median_s'))} | {ms(p.get('batched_time_per_query_s'))} | {p.get('collisions', '–')} |")
        path = os.path.join(folder, f"workcell_{family}.informed.json")
        if os.path.exists(path):
            inf = json.load(open(path))
            entry["informed"] = inf["planners"]
            for planner, p in inf["planners"].items():
                base = planner.replace("-learned", "")
                ratio = "–"
                if planner.endswith("-learned") and p.get("first_solution_median_s") and \
                        inf["planners"][base].get("first_solution_median_s"):
                    ratio = f"{p['first_solution_median_s'] / inf['planners'][base]['first_solution_median_s']:.2f}"
                cost = p.get("cost_mean")
                informed.append(f"| {family} | {inf['queries']} | {planner} | {100 * p['success_rate']:.0f} % | "
                                f"{ms(p.get('first_solution_median_s'))} | {ratio} | "
                                + ("–" if cost is None else f"{cost:.2f}") + " |")
            for planner in inf.get("aborted", "").split(",") if inf.get("aborted") else []:
                informed.append(f"| {family} | {inf['queries']} | {planner} | aborted three times (an assertion of "
                                "OMPL 1.5.2's AIT*) | – | – | – |")
        summary["workcells"][family] = entry
    json.dump(summary, open(os.path.join(folder, "workcell.json.tmp"), "w"), indent=1)
    os.replace(os.path.join(folder, "workcell.json.tmp"), os.path.join(folder, "workcell.json"))
    text = "\n".join(lines + informed) + "\n"
    open(os.path.join(folder, "workcell.md.tmp"), "w").write(text)
    os.replace(os.path.join(folder, "workcell.md.tmp"), os.path.join(folder, "workcell.md"))
    print(text)


if __name__ == "__main__":
    main(*sys.argv[1:5])
