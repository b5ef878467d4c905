#!/usr/bin/env python3
"""A notebook's first cells as a plain script: train a small scene with the ompl_hnt Python module, draw the
learned travel time T(start, .) as contours over the speed field, beside the ground truth (FMM), with a batch of
planned paths, into a PNG.

    PYTHONPATH=build/python python3 demos/notebook.py --out notebook.png
"""

import argparse
import time

import matplotlib

matplotlib.use("Agg")  # a file, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ompl_hnt  # noqa: E402


def grid_of(scene, n):
    (x0, x1), (y0, y1) = scene.bounds
    xs, ys = np.linspace(x0, x1, n), np.linspace(y0, y1, n)
    X, Y = np.meshgrid(xs, ys)
    return X, Y, np.stack([X.ravel(), Y.ravel()], axis=1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", default="gen:rooms2d?rows=2&cols=2&seed=1", help="a 2D scene spec")
    parser.add_argument("--epochs", type=int, default=30, help="training epochs (ompl-hnt train --epochs)")
    parser.add_argument("--paths", type=int, default=8, help="paths to plan in one batch")
    parser.add_argument("--out", default="notebook.png", help="the PNG to write")
    args = parser.parse_args()

    ompl_hnt.set_log_level("warn")
    scene = ompl_hnt.load_scene(args.scene)
    if scene.dimension != 2:
        parser.error("--scene: a 2D scene is drawn, this one has %d dimensions" % scene.dimension)
    began = time.monotonic()
    model = ompl_hnt.train(scene, pairs=8000, nodes=2000, epochs=args.epochs, batch=1000)
    print("trained in %.1f s: %s" % (time.monotonic() - began, model.report))

    start = scene.sample_free(1, seed=7)[0]
    X, Y, points = grid_of(scene, 160)
    free = scene.is_valid(points)
    learned = np.where(free, model.time(start, points), np.nan).reshape(X.shape)  # one batched call
    truth = np.where(free, ompl_hnt.fmm(scene, start, points), np.nan).reshape(X.shape)
    speed = np.where(free, model.speed(points), 0.0).reshape(X.shape)
    goals = scene.sample_free(args.paths, seed=8)
    paths = ompl_hnt.plan_batch(model, start, goals)
    error = np.nanmedian(np.abs(learned - truth) / np.maximum(truth, 1e-9))
    print("median error against FMM %.1f %%; %d of %d paths reach their goal"
          % (100 * error, sum(p.exact for p in paths), len(paths)))

    figure, axes = plt.subplots(1, 2, figsize=(12, 5.6), constrained_layout=True)
    levels = np.linspace(0, np.nanmax(truth), 16)
    for ax, field, name in ((axes[0], learned, "learned T (H-NTFields)"), (axes[1], truth, "ground truth T (FMM)")):
        shade = ax.pcolormesh(X, Y, speed, cmap="Greys_r", vmin=0, vmax=1, shading="auto")
        ax.contour(X, Y, field, levels=levels, cmap="viridis", linewidths=1.2)
        ax.plot(*start, marker="*", color="red", markersize=14, linestyle="none", label="start")
        ax.set_title(name)
        ax.set_aspect("equal")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
    for i, p in enumerate(paths):
        s = p.states
        axes[0].plot(s[:, 0], s[:, 1], color="tab:orange", linewidth=1.5, label="planned paths" if i == 0 else None)
    axes[0].plot(goals[:, 0], goals[:, 1], "o", color="tab:orange", markersize=5, label="goals")
    axes[0].legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3, fontsize=9)
    figure.colorbar(shade, ax=axes, label="speed S* (0 at walls, 1 in the open)", shrink=0.8)
    contours = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(0, levels[-1]))
    figure.colorbar(contours, ax=axes, label="travel time T from the start (contours)", shrink=0.8)
    figure.suptitle("%s: T from the start, median error %.1f %% against FMM" % (scene.name, 100 * error))
    figure.savefig(args.out, dpi=110)
    print("picture:", args.out)


if __name__ == "__main__":
    main()
