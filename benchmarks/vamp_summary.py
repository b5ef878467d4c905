#!/usr/bin/env python3
"""The summary of benchmarks/vamp_peer.sh: per problem and over the problems, VAMP's RRT-Connect + simplifier
beside HNTFields and RRTConnect (exact and discrete/32), and the collision check alone; writes
RESULTS/vamp.json and RESULTS/vamp.md.
Usage: vamp_summary.py RUNS PROBLEMS TRIALS ROBOT NAME RESULTS"""
import json
import os
import statistics
import sys

runs, count, trials, robot, name, results = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5], sys.argv[6]
ids = [f"{i:04d}" for i in range(1, count + 1) if os.path.exists(os.path.join(runs, f"problem{i:04d}.discrete.json"))]
vamp = {p["problem"]: p for p in json.load(open(os.path.join(runs, "vamp.json")))["problems"]}


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def ours(check_suffix, planner, i):
    p = json.load(open(os.path.join(runs, f"problem{i}{check_suffix}.json")))["planners"][planner]
    return {"success_rate": p["success_rate"], "omplbench_time_s": p["time_median_s"],
            "own_time_s": p.get("own_time_median_s"), "batched_time_s": p.get("batched_time_per_query_s"),
            "length": p["length_mean"], "collisions": p.get("collisions", 0)}


def peer(i):
    v = vamp[i]
    simplified_valid = [r.get("simplified_valid_32x", False) for r in v["runs"] if r["solved"]]
    return {"success_rate": v["solved"] / max(1, v["trials_run"]), "wall_time_s": 1e-6 * v["median_total_wall_us"],
            "own_timer_s": 1e-6 * v["median_total_us"], "plan_only_s": 1e-6 * v["median_plan_us"],
            "length": v["median_simplified_length"],
            "collisions": sum(not ok for ok in simplified_valid)}


problems = []
for i in ids:
    train = json.load(open(os.path.join(runs, f"problem{i}.train.json")))
    problems.append({"problem": i, "training_wall_s": train["wall_s"], "roadmap_s": train["roadmap_time_s"],
                     "pairs_s": train["pairs_time_s"], "network_s": train["train_time_s"], "vamp": peer(i),
                     "HNTFields exact": ours("", "HNTFields", i), "HNTFields discrete/32": ours(".discrete", "HNTFields", i),
                     "RRTConnect exact": ours("", "RRTConnect", i), "RRTConnect discrete/32": ours(".discrete", "RRTConnect", i)})

planners = ["HNTFields exact", "HNTFields discrete/32", "RRTConnect exact", "RRTConnect discrete/32"]
summary = {"robot": name, "problems": len(ids), "trials": trials,
           "training_wall_s_median": median(p["training_wall_s"] for p in problems),
           "training_wall_s_max": max(p["training_wall_s"] for p in problems),
           "roadmap_s_median": median(p["roadmap_s"] for p in problems),
           "pairs_s_median": median(p["pairs_s"] for p in problems),
           "network_s_median": median(p["network_s"] for p in problems),
           "vamp": {"success_rate": statistics.mean(p["vamp"]["success_rate"] for p in problems),
                    "wall_time_median_s": median(p["vamp"]["wall_time_s"] for p in problems),
                    "own_timer_median_s": median(p["vamp"]["own_timer_s"] for p in problems),
                    "length_median": median(p["vamp"]["length"] for p in problems),
                    "collisions": sum(p["vamp"]["collisions"] for p in problems)},
           "planners": {}}
for planner in planners:
    rows = [p[planner] for p in problems]
    s = {"success_rate": statistics.mean(r["success_rate"] for r in rows),
         "omplbench_time_median_s": median(r["omplbench_time_s"] for r in rows),
         "own_time_median_s": median(r["own_time_s"] for r in rows),
         "batched_time_median_s": median(r["batched_time_s"] for r in rows),
         "length_median": median(r["length"] for r in rows), "collisions": sum(r["collisions"] for r in rows)}
    mine = [r["own_time_s"] if r["own_time_s"] is not None else r["omplbench_time_s"] for r in rows]
    s["time_over_vamp_wall_median"] = median(t / p["vamp"]["wall_time_s"] for t, p in zip(mine, problems))
    s["problems_faster_than_vamp_wall"] = sum(t < p["vamp"]["wall_time_s"] for t, p in zip(mine, problems))
    summary["planners"][planner] = s

ours_collision = next(r for r in json.load(open(os.path.join(runs, "collision.json")))["robots"]
                      if r["robot"].lower().startswith(robot))
batch16 = next(b for b in ours_collision["simd"]["batches"] if b["batch"] == 16)
peer_collision = json.load(open(os.path.join(runs, "vamp_collision.json")))
summary["collision"] = {"ours_ns_per_free_configuration": batch16["free_ns_per_configuration"], "ours_batch": 16,
                        "ours_single_configuration_us": ours_collision["simd"]["valid_one_us"],
                        "vamp_ns_per_free_configuration": peer_collision["ns_per_configuration"],
                        "vamp_rake": peer_collision["rake"], "vamp_free_rows": peer_collision["timed_rows"],
                        "ours_free_rows": ours_collision["simd"]["free_configurations"]}


def workcell(family):
    """A family's workcell, where vamp_peer.sh ran it: ours per check, VAMP over the requests valid in scene 1."""
    files = {c: os.path.join(runs, f"workcell_{family}{c}.json") for c in ("", ".discrete")}
    peer_file = os.path.join(runs, f"vamp_workcell_{family}.json")
    if not all(os.path.exists(f) for f in list(files.values()) + [peer_file]):
        return None
    valid = [p for p in json.load(open(peer_file))["problems"] if p["start_valid"] and p["goal_valid"]]
    out = {"vamp": {"requests": len(valid),
                    "success_rate": statistics.mean(p["solved"] / max(1, p["trials_run"]) for p in valid) if valid else None,
                    "wall_time_median_s": median(1e-6 * p["median_total_wall_us"] for p in valid if p["solved"]),
                    "own_timer_median_s": median(1e-6 * p["median_total_us"] for p in valid if p["solved"])}}
    for check, f in (("exact", files[""]), ("discrete/32", files[".discrete"])):
        bench = json.load(open(f))
        for planner, p in bench["planners"].items():
            out[f"{planner} {check}"] = {"requests": bench["valid_requests"], "success_rate": p["success_rate"],
                                         "own_time_median_s": p.get("own_time_median_s"),
                                         "omplbench_time_median_s": p["time_median_s"],
                                         "collisions": p.get("collisions", 0)}
    return out


workcells = {f: w for f in ("box", "bookshelf_small", "bookshelf_thin", "table_pick", "table_under_pick")
             if (w := workcell(f)) is not None}
summary["workcells"] = workcells
summary["per_problem"] = problems
tmp = os.path.join(results, "vamp.json.tmp")
json.dump(summary, open(tmp, "w"), indent=2)
os.replace(tmp, os.path.join(results, "vamp.json"))


def ms(seconds):
    return "-" if seconds is None else f"{1e3 * seconds:.3f}"


c = summary["collision"]
lines = [f"# {name}: VAMP beside HNTFields, MotionBenchMaker box problems", "",
         f"Command: `benchmarks/vamp_peer.sh {robot} {count} {trials}` (one host, one run). Each problem's own scene; "
         "one field per problem (1000 roadmap nodes, 10000 pairs, 20 epochs); each problem's request "
         f"{trials} times. VAMP: RRT-Connect + its simplifier, its settings, its whole call (wall) and its own timer. "
         "HNTFields: its own solve() (wall) and OMPL's Benchmark time (which adds OMPL's per-run threads); "
         "RRTConnect: OMPL's Benchmark time with OMPL's simplification. Collide: successful paths in collision "
         "at 1024 states per radian (32 x VAMP's resolution; ours by FCL, VAMP's by its own validator). "
         "Medians over the problems of per-problem medians.", "",
         f"Problems: {len(ids)}. Training per problem (wall, 2 cores): median {summary['training_wall_s_median']:.1f} s, "
         f"max {summary['training_wall_s_max']:.1f} s (roadmap {summary['roadmap_s_median']:.1f} s, pairs "
         f"{summary['pairs_s_median']:.1f} s, network {summary['network_s_median']:.1f} s; medians).", "",
         "| planner | success | median [ms] | OMPL Benchmark [ms] | batched [ms] | / VAMP's call | faster than VAMP | collide | length [rad] |",
         "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
v = summary["vamp"]
lines.append(f"| VAMP RRTC + simplify (its call; its timer {ms(v['own_timer_median_s'])}) | {100 * v['success_rate']:.0f}% | "
             f"{ms(v['wall_time_median_s'])} | - | - | 1 | - | {v['collisions']} | {v['length_median']:.2f} |")
for planner, s in summary["planners"].items():
    lines.append(f"| {planner} | {100 * s['success_rate']:.0f}% | {ms(s['own_time_median_s'] or s['omplbench_time_median_s'])} | "
                 f"{ms(s['omplbench_time_median_s'])} | {ms(s['batched_time_median_s'])} | "
                 f"{s['time_over_vamp_wall_median']:.2f} | {s['problems_faster_than_vamp_wall']}/{len(ids)} | "
                 f"{s['collisions']} | {s['length_median']:.2f} |")
lines += ["", f"Collision check alone (box problem 1's scene, free configurations, so no early exit): ours "
          f"{c['ours_ns_per_free_configuration']:.0f} ns per configuration in batches of {c['ours_batch']} "
          f"({c['ours_free_rows']} configurations; one alone {1e3 * c['ours_single_configuration_us']:.0f} ns), VAMP's "
          f"fkcc {c['vamp_ns_per_free_configuration']:.0f} ns in rakes of {c['vamp_rake']} (the {c['vamp_free_rows']} "
          "of them VAMP calls free too)."]
if workcells:
    lines += ["", "Workcells (one field per family on its scene 1; the family's requests valid there, ours once each, "
              f"VAMP's {trials} times each): median per request, in ms.", "",
              "| workcell | requests | VAMP call (its timer) | HNTFields exact | HNTFields discrete/32 | RRTConnect discrete/32 "
              "| HNTFields success / collide (exact, discrete/32) | VAMP success |", "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for family, w in workcells.items():
        he, hd, rd = w["HNTFields exact"], w["HNTFields discrete/32"], w["RRTConnect discrete/32"]
        lines.append(f"| {family} | {he['requests']} | {ms(w['vamp']['wall_time_median_s'])} ({ms(w['vamp']['own_timer_median_s'])}) | "
                     f"{ms(he['own_time_median_s'])} | {ms(hd['own_time_median_s'])} | {ms(rd['omplbench_time_median_s'])} | "
                     f"{100 * he['success_rate']:.0f}% / {he['collisions']}, {100 * hd['success_rate']:.0f}% / {hd['collisions']} | "
                     + (f"{100 * w['vamp']['success_rate']:.0f}%" if w['vamp']['success_rate'] is not None else "-") + " |")
open(os.path.join(results, "vamp.md.tmp"), "w").write("\n".join(lines) + "\n")
os.replace(os.path.join(results, "vamp.md.tmp"), os.path.join(results, "vamp.md"))
print("\n".join(lines))
