#!/usr/bin/env python3
"""The Python module's overhead on a batched field query: model.time(starts, goals) timed from Python against
the same TimeField::times() call timed inside C++ (ompl_hnt._time_in_cpp), both in this one process, on the
same arrays, for 1, 100 and 10,000 pairs. Writes JSON and a Markdown table.

    PYTHONPATH=build/python python3 benchmarks/python_overhead.py --out benchmarks/results/python_overhead
"""

import argparse
import json
import os
import platform
import statistics
import time

import numpy as np

import ompl_hnt


def python_seconds(model, a, b, repeats):
    seconds = []
    for _ in range(repeats):
        begin = time.perf_counter()
        model.time(a, b)
        seconds.append(time.perf_counter() - begin)
    return statistics.median(seconds)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", default="gen:rooms2d?rows=3&cols=3&seed=1", help="the scene (any dimension)")
    parser.add_argument("--robot", default="", help="a URDF: the scene's obstacles around this arm")
    parser.add_argument("--out", required=True, help="folder for results.json and results.md")
    args = parser.parse_args()

    ompl_hnt.set_log_level("warn")
    scene = ompl_hnt.load_scene(args.scene, robot=args.robot)
    # The default network (its cost is what the overhead is measured against); one epoch: timing, not accuracy.
    model = ompl_hnt.train(scene, progress=False, epochs=1, pairs=20000)
    rows = []
    for n, repeats in ((1, 2000), (100, 1000), (10000, 40)):
        a, b = scene.sample_free(n, seed=1), scene.sample_free(n, seed=2)
        model.time(a, b)  # warm up
        cpp = ompl_hnt._time_in_cpp(model, a, b, repeats)
        py = python_seconds(model, a, b, repeats)
        rows.append(dict(pairs=n, repeats=repeats, python_us=py * 1e6, cpp_us=cpp * 1e6,
                         overhead_us=(py - cpp) * 1e6, ratio=py / cpp))
        print("%6d pairs: Python %.2f us, C++ %.2f us, overhead %.2f us (x%.3f)"
              % (n, py * 1e6, cpp * 1e6, (py - cpp) * 1e6, py / cpp))
    os.makedirs(args.out, exist_ok=True)
    result = dict(scene=scene.name, dimension=scene.dimension, host=platform.processor() or platform.machine(),
                  cpus=os.cpu_count(), command="PYTHONPATH=build/python python3 benchmarks/python_overhead.py "
                  "--scene '%s'%s --out %s" % (args.scene, " --robot " + args.robot if args.robot else "", args.out),
                  rows=rows)
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(result, f, indent=2)
    with open(os.path.join(args.out, "results.md"), "w") as f:
        f.write("model.time() from Python against TimeField::times() in C++, %s (%dD), median per call\n\n"
                % (scene.name, scene.dimension))
        f.write("| pairs | Python (µs) | C++ (µs) | overhead (µs) | Python / C++ |\n|---:|---:|---:|---:|---:|\n")
        for r in rows:
            f.write("| %d | %.1f | %.1f | %.1f | %.3f |\n"
                    % (r["pairs"], r["python_us"], r["cpp_us"], r["overhead_us"], r["ratio"]))
        f.write("\n`%s`\n" % result["command"])


if __name__ == "__main__":
    main()
