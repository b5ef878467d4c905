#!/usr/bin/env python3
"""Scene edits a user makes, repaired (ompl-hnt train --from) against training afresh: per edit the wall time
of each training, the field's accuracy against FMM (2D and 3D: ompl-hnt eval), both models' planners side by
side in one ompl-hnt bench process on the edited scene (guided and pure-field mpc HNTFields, the same queries),
and the old model as the control (ompl-hnt refuses it; through the Python module with allow_other_scene=True it
plans on the edited scene, its paths still validated there). Writes OUT/results.json and OUT/results.md.

    PYTHONPATH=BIN/../lib/python3.11/site-packages python3 benchmarks/scene_edits.py BIN OUT [--epochs E]

BIN: the folder holding ompl-hnt (an installed copy); the models go to BIN/scene-edit-models. Edits:
room-64-64-8 (close a door, close a room's doors, open a wall, add a box in a room, move that box), the UR5's
and the Panda's MotionBenchMaker box scene 1 (add a box, move the can). Edits measured earlier into OUT are
kept (--edits runs some).
"""

import argparse
import copy
import json
import os
import subprocess
import sys
import tarfile
import time

import numpy as np
import yaml

import ompl_hnt

DATA = os.environ.get("OMPL_HNT_DATA", "../shared/data")
MAP = DATA + "/movingai_hog2/mapf/room-64-64-8.map"
# The arms' bases: their MotionBenchMaker data, robot arguments and box scene 1.
ARMS = {
    "ur5": (DATA + "/vamp_mbm/ur5", ["--robot", DATA + "/vamp_mbm/ur5/ur5_spherized.urdf", "--srdf",
                                     "data/robots/ur5_spherized.srdf"], "problems/box_ur5/scene0001.yaml"),
    "panda": (DATA + "/vamp_mbm/panda", ["--robot", DATA + "/vamp_mbm/panda/panda_spherized.urdf", "--srdf",
                                         DATA + "/vamp_mbm/panda/panda.srdf"], "problems/box_panda/scene0001.yaml"),
}
ARM_TRAINING = ["--nodes", "1000", "--pairs", "10000"]
CONTROL_QUERIES = 50  # random ones, some across what the edit closed: the old model's planners on them


# ---- the edits: functions of the original's text ---------------------------------------------------------
def map_rows(text):
    lines = text.splitlines()
    start = lines.index("map") + 1
    return lines[:start], [list(r) for r in lines[start:]]


def map_edit(cells, value):
    def edit(text):
        header, rows = map_rows(text)
        for col, row in cells:
            rows[row][col] = value
        return "\n".join(header + ["".join(r) for r in rows]) + "\n"

    return edit


BOX = [(c, r) for c in range(35, 38) for r in range(35, 38)]  # a 3 x 3 box in the room of rows and cols 33-39
MOVED_BOX = [(c + 2, r + 1) for c, r in BOX]


def move_box(text):
    return map_edit(MOVED_BOX, "@")(map_edit(BOX, ".")(text))


def yaml_edit(change):
    def edit(text):
        scene = yaml.safe_load(text)
        change(scene["world"]["collision_objects"])
        return yaml.safe_dump(scene, sort_keys=False)

    return edit


def add_arm_box(objects):
    objects.append({"id": "added_box", "primitives": [{"type": "box", "dimensions": [0.15, 0.15, 0.15]}],
                    "primitive_poses": [{"position": [0.25, -0.45, 0.45], "orientation": [0, 0, 0, 1]}]})


def move_can(objects):
    can = next(o for o in objects if o["id"] == "Can1")
    pose = can["primitive_poses"][0]
    pose["position"] = [pose["position"][0] - 0.08, pose["position"][1] - 0.05, pose["position"][2]]


# (name, family, base scene, edit of the base's text[, a query across what the edit closed]); a base named by an
# earlier edit is that edit's scene
EDITS = [
    ("close a door", "room-64-64-8", "room", map_edit([(8, 5)], "@")),
    ("close a room's doors", "room-64-64-8", "room", map_edit([(8, 5), (1, 8)], "@"), ((4.5, 4.5), (12.5, 4.5))),
    ("open a wall", "room-64-64-8", "room", map_edit([(16, r) for r in range(25, 32)], ".")),
    ("add a box in a room", "room-64-64-8", "room", map_edit(BOX, "@")),
    ("move an obstacle (the box)", "room-64-64-8", "add a box in a room", move_box),
    ("add a box (UR5)", "UR5 box", "ur5", yaml_edit(add_arm_box)),
    ("move an object (UR5 can)", "UR5 box", "ur5", yaml_edit(move_can)),
    ("add a box (Panda)", "Panda box", "panda", yaml_edit(add_arm_box)),
    ("move an object (Panda can)", "Panda box", "panda", yaml_edit(move_can)),
]
BASES = ("room",) + tuple(ARMS)


# ---- running ompl-hnt --------------------------------------------------------------------------------------
def run(bin_dir, args, expect=0):
    done = subprocess.run([bin_dir + "/ompl-hnt"] + args, capture_output=True, text=True)
    if done.returncode != expect:
        sys.exit("ompl-hnt %s: exit %d, expected %d\n%s" % (" ".join(args), done.returncode, expect, done.stderr))
    return done


class Experiment:
    def __init__(self, bin_dir, out, epochs, queries, limit):
        self.bin, self.out, self.epochs, self.queries, self.limit = bin_dir, out, epochs, queries, limit
        self.scenes = {}  # name -> (path, robot args)
        self.models = os.path.join(bin_dir, "scene-edit-models")  # beside the installed copy, not in OUT
        for folder in (out + "/scenes", out + "/trainings", self.models):
            os.makedirs(folder, exist_ok=True)

    def base(self, name):
        if name in self.scenes:
            return self.scenes[name]
        if name == "room":
            path = self.out + "/scenes/room.map"
            with open(MAP) as f, open(path, "w") as g:
                g.write(f.read())
            self.scenes[name] = (path, [])
        elif name in ARMS:
            data, robot, member = ARMS[name]
            path = "%s/scenes/%s_box1.yaml" % (self.out, name)
            with tarfile.open(data + "/problems.tar.bz2") as tar:
                text = tar.extractfile(member).read().decode()
            with open(path, "w") as g:
                g.write(text)
            self.scenes[name] = (path, robot)
        return self.scenes[name]

    def edited(self, name, base, edit):
        path, robot = self.base(base)
        with open(path) as f:
            text = edit(f.read())
        out = "%s/scenes/%s%s" % (self.out, slug(name), os.path.splitext(path)[1])
        with open(out, "w") as g:
            g.write(text)
        self.scenes[name] = (out, robot)
        return out, robot

    def train(self, scene, robot, model, start_from=None):
        """(wall seconds, train JSON) of a training, cached by the model's path."""
        if os.path.exists(model + ".train.json"):
            with open(model + ".train.json") as f:
                result = json.load(f)
            return result["wall_s"], result
        args = ["train", scene] + robot + ["--out", model, "--no-checkpoints", "--json"]
        args += ["--epochs", str(self.epochs)] + (ARM_TRAINING if robot else [])
        if start_from:
            args += ["--from", start_from]
        began = time.monotonic()
        done = run(self.bin, args)
        wall = time.monotonic() - began
        result = json.loads(done.stdout)
        result["wall_s"] = wall
        result["summary"] = [l for l in done.stderr.splitlines() if "repaired" in l or "nothing changed" in l]
        for path in (model + ".train.json", "%s/trainings/%s.train.json" % (self.out, os.path.basename(model)[:-4])):
            with open(path, "w") as f:
                json.dump(result, f, indent=1)
        return wall, result

    def accuracy(self, scene, robot, model):
        if robot:
            return None  # an arm's C-space has no FMM grid
        done = run(self.bin, ["eval", scene, "--model", model, "--json"])
        j = json.loads(done.stdout)
        return {"median_error": j["median_rel_error"], "direction_agreement": j["direction_agreement"]}

    def bench(self, scene, robot, repaired, fresh):
        done = run(self.bin, ["bench", scene] + robot + [
            "--model", repaired, "--extra-model", "fresh=" + fresh, "--planners",
            "HNTFields,HNTFields@fresh,HNTFields-mpc,HNTFields-mpc@fresh", "--queries", str(self.queries),
            "--time-limit", str(self.limit), "--batched", "none", "--json"])
        planners = json.loads(done.stdout)["planners"]
        return {k: {"success": v["success_rate"], "time_median_ms": 1000 * v["time_median_s"],
                    "collisions": v["collisions"]} for k, v in planners.items()}

    def control(self, scene, robot, old):
        """The old model on the edited scene: refused by ompl-hnt; planned by the Python module when allowed."""
        s = ompl_hnt.load_scene(scene, robot=robot[1] if robot else "", srdf=robot[3] if robot else "")
        starts, goals = s.sample_free(CONTROL_QUERIES, seed=21), s.sample_free(CONTROL_QUERIES, seed=22)
        point = lambda q: ",".join(repr(float(x)) for x in q)  # noqa: E731
        refusal = run(self.bin, ["plan", scene] + robot + ["--model", old, "--start", point(starts[0]),
                                                           "--goal", point(goals[0])], 2)
        model = ompl_hnt.load_model(old, s, allow_other_scene=True)
        outcome = {}
        for inference in ("guided", "mpc"):
            paths = [ompl_hnt.plan(model, a, b, time_limit=self.limit, inference=inference, allow_other_scene=True)
                     for a, b in zip(starts, goals)]
            outcome[inference] = {"exact": sum(p.exact for p in paths) / len(paths),
                                  "invalid": sum(not s.is_valid(p.states).all() for p in paths if len(p))}
        return {"refused": refusal.stderr.strip().splitlines()[-1], "allowed": outcome}

    def across(self, scene, model, query):
        """The repaired model's planner on a query across what the edit closed: refused at once, or not."""
        s = ompl_hnt.load_scene(scene)
        path = ompl_hnt.plan(ompl_hnt.load_model(model, s), query[0], query[1], time_limit=self.limit)
        return {"start": query[0], "goal": query[1], "status": path.status, "seconds": path.time}


def slug(name):
    return "".join(c if c.isalnum() else "_" for c in name).strip("_")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bin", help="the folder holding ompl-hnt")
    parser.add_argument("out", help="the results folder")
    parser.add_argument("--epochs", type=int, default=100, help="every training's epochs (the repair's: a tenth)")
    parser.add_argument("--queries", type=int, default=100, help="bench queries per edit")
    parser.add_argument("--time-limit", type=float, default=2.0, help="seconds per query")
    parser.add_argument("--edits", default="", help="comma-separated edit numbers (1-based), default all")
    args = parser.parse_args()
    ompl_hnt.set_log_level("error")
    x = Experiment(args.bin, args.out, args.epochs, args.queries, args.time_limit)
    chosen = [int(i) - 1 for i in args.edits.split(",")] if args.edits else range(len(EDITS))
    results = []
    for i in chosen:
        name, family, base, edit = EDITS[i][:4]
        across = EDITS[i][4] if len(EDITS[i]) > 4 else None
        print("== %s (%s)" % (name, family), file=sys.stderr, flush=True)
        base_scene, robot = x.base(base) if base in BASES else x.scenes[base]
        # the old model: the base's own training (an edit's base that is an earlier edit: its fresh model)
        old = "%s/%s%s.hnt" % (x.models, slug(base), "" if base in BASES else "_fresh")
        x.train(base_scene, robot, old)
        scene, robot = x.edited(name, base, edit)
        fresh, repaired = ["%s/%s_%s.hnt" % (x.models, slug(name), k) for k in ("fresh", "repaired")]
        fresh_wall, fresh_json = x.train(scene, robot, fresh)
        repair_wall, repair_json = x.train(scene, robot, repaired, start_from=old)
        results.append({
            "edit": name, "family": family, "scene": scene, "epochs": args.epochs,
            "fresh_wall_s": fresh_wall, "repair_wall_s": repair_wall, "repair_share": repair_wall / fresh_wall,
            "repair_summary": repair_json["summary"],
            "components": {"fresh": fresh_json.get("roadmap_components"),
                           "repaired": repair_json.get("roadmap_components")},
            "accuracy": {"before": x.accuracy(base_scene, robot, old), "fresh": x.accuracy(scene, robot, fresh),
                         "repaired": x.accuracy(scene, robot, repaired)},
            "bench": x.bench(scene, robot, repaired, fresh),
            "control": x.control(scene, robot, old),
            "across": x.across(scene, repaired, across) if across else None,
        })
        print(json.dumps(results[-1], indent=1), file=sys.stderr)
    command = "PYTHONPATH=... python3 benchmarks/scene_edits.py %s %s --epochs %d --queries %d --time-limit %g" % (
        args.bin, args.out, args.epochs, args.queries, args.time_limit)
    results = merged(args.out + "/results.json", results)
    with open(args.out + "/results.json", "w") as f:
        json.dump({"command": command, "edits": results}, f, indent=1)
    write_table(args.out + "/results.md", results, command)


def merged(path, results):
    """\e results with the earlier runs' edits in OUT that this run did not measure, in the order of EDITS."""
    done = {r["edit"]: r for r in results}
    if os.path.exists(path):
        with open(path) as f:
            for r in json.load(f)["edits"]:
                done.setdefault(r["edit"], r)
    return [done[e[0]] for e in EDITS if e[0] in done]


def percent(x):
    return "–" if x is None else "%.1f %%" % (100 * x)


def write_table(path, results, command):
    rows = ["| edit | repair / fresh wall | median error before, fresh, repaired | direction agreement before, "
            "fresh, repaired | guided fresh, repaired | mpc fresh, repaired | old model, allowed: guided, mpc | "
            "a query across what it closed |", "|---|---:|---|---|---|---|---|---|"]
    for r in results:
        a, b, c = r["accuracy"], r["bench"], r["control"]["allowed"]
        err = ", ".join(percent(a[k]["median_error"] if a[k] else None) for k in ("before", "fresh", "repaired"))
        agree = ", ".join(percent(a[k]["direction_agreement"] if a[k] else None)
                          for k in ("before", "fresh", "repaired"))
        guided = "%s (%.2f ms), %s (%.2f ms)" % (percent(b["HNTFields@fresh"]["success"]),
                                                 b["HNTFields@fresh"]["time_median_ms"],
                                                 percent(b["HNTFields"]["success"]), b["HNTFields"]["time_median_ms"])
        mpc = "%s (%.1f ms), %s (%.1f ms)" % (percent(b["HNTFields-mpc@fresh"]["success"]),
                                              b["HNTFields-mpc@fresh"]["time_median_ms"],
                                              percent(b["HNTFields-mpc"]["success"]),
                                              b["HNTFields-mpc"]["time_median_ms"])
        across = "%s in %.1f ms" % (r["across"]["status"], 1000 * r["across"]["seconds"]) if r["across"] else ""
        rows.append("| %s (%s) | %.1f / %.1f s = %s | %s | %s | %s | %s | %s, %s | %s |" % (
            r["edit"], r["family"], r["repair_wall_s"], r["fresh_wall_s"], percent(r["repair_share"]), err, agree,
            guided, mpc, percent(c["guided"]["exact"]), percent(c["mpc"]["exact"]), across))
    with open(path, "w") as f:
        f.write("\n".join(rows) + "\n\n`%s`\n" % command)


if __name__ == "__main__":
    main()
