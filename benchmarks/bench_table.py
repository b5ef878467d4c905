"""One `ompl-hnt bench --json` result as a Markdown table, with its training and the command that made it.

    python3 benchmarks/bench_table.py BENCH_JSON TRAIN_JSON TITLE COMMAND > TABLE.md
"""
import json
import sys


def ms(x):
    return "–" if x is None else f"{1e3 * x:.1f}"


def percent(x):
    return "–" if x is None else f"{100 * x:.0f} %"


def table(bench, train, title, command):
    planners = bench["planners"]
    rrt = planners.get("RRTConnect", {}).get("time_median_s")
    random = bench["queries"] - bench["requests"]
    queries = f"{bench['requests']} request{'s' * (bench['requests'] != 1)} and {random} random queries" \
        if bench["requests"] else f"{random} random queries"
    hard = f"{bench['hard_queries']} hard: FMM's path at least 1.5 times the straight line" \
        if "FMM" in planners else "no FMM, so no hard ones named"
    detour = f"; random queries with a detour below {bench['min_detour']:g} drawn again" \
        if bench["min_detour"] > 1 else ""
    lines = [f"# {title}", "",
             f"Command: `{command}` (from an installed copy). Training: {train['wall_s']:.0f} s wall "
             f"({train['roadmap_nodes']} roadmap nodes, {train['pairs']} pairs, {train['steps']} steps). One "
             f"`ompl-hnt bench` process: {queries} ({hard}{detour}), every planner on the same queries, "
             f"{bench['time_limit_s']:g} s limit (a failure counts as the limit in the median), the "
             f"{bench['motion_check']} motion check. Collide: successful paths that "
             f"{bench['recheck']['collision']}, checking motions {bench['recheck']['motion_check']} (a fraction "
             "of the extent, or states per unit), finds in collision. Rescued: queries where the roadmap finished the field's path. Batched: "
             "`planBatch` over the same queries, per query. @untrained: the same roadmap with a field trained for "
             "100 steps.", "",
             "| planner | success | hard | median [ms] | RRTConnect / this | length / FMM | rescued | batched [ms] "
             "| collide |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for name, p in sorted(planners.items(), key=lambda item: (not item[0].startswith("HNTFields"), item[0])):
        median = p.get("time_median_s")
        speedup = f"{rrt / median:.1f}" if rrt and median else "–"
        hard = p.get("hard") or {}
        ratio = p.get("length_ratio_fmm_mean")
        lines.append(f"| {name} | {percent(p['success_rate'])} | {percent(hard.get('success_rate'))} | "
                     f"{ms(median)} | {speedup} | {'–' if ratio is None else f'{ratio:.2f}'} | "
                     f"{percent(p.get('rescue_rate'))} | {ms(p.get('batched_time_per_query_s'))} | "
                     f"{p.get('collisions', 0)} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    bench_path, train_path, title, command = sys.argv[1:5]
    sys.stdout.write(table(json.load(open(bench_path)), json.load(open(train_path)), title, command))
