#!/usr/bin/env python3
"""Scene edits a user makes, repaired (ompl-hnt train --from) against training afresh: per edit the wall time
of each training, the field's accuracy against FMM (2D and 3D: ompl-hnt eval), both models' planners side by
side in one ompl-hnt bench process on the edited scene (guided and pure-field mpc HNTFields, the same queries),
and the old model as the control (ompl-hnt refuses it; through the Python module with allow_other_scene=True it
plans on the edited scene, its paths still validated there). Writes OUT/results.json and OUT/results.md.

    PYTHONPATH=BIN/../lib/python3.11/site-packages python3 benchmarks/scene_edits.py BIN OUT [--epochs E]

BIN: the folder holding ompl-hnt (an installed copy); the models go to BIN/scene-edit-models. Edits:
room-64-64-8 (close a door, close a room's doors, open a wall, add a box in a room, move that box), the 3x3
rooms (gen:rooms2d written as a JSON scene file: close a door, open a wall, add a box, move an obstacle), the
TurtleBot3 house (close a door), the UR5's and the Panda's MotionBenchMaker box and table-pick scenes 1 (add a
box, move the can). Edits measured earlier into OUT are kept (--edits runs some; each row names its command).
"""

import argparse
import json
import os
import subprocess
import sys
import tarfile
import time

import yaml

import ompl_hnt

DATA = os.environ.get("OMPL_HNT_DATA", "../shared/data")
MAP = DATA + "/movingai_hog2/mapf/room-64-64-8.map"
ROOMS = "gen:rooms2d?rows=3&cols=3&seed=1"
HOUSE = DATA + "/turtlebot3_house/turtlebot3_house/model.sdf"
# An edited copy of the house finds its meshes (model://turtlebot3_house/...) on SDF_PATH.
os.environ["SDF_PATH"] = os.path.dirname(os.path.dirname(HOUSE))
ARM_TRAINING = ["--nodes", "1000", "--pairs", "10000"]
EVAL_PAIRS = 2000  # the field's accuracy on this many pairs (20 goals): a point of agreement is ~1 standard error
CONTROL_QUERIES = 50  # random ones, some across what the edit closed: the old model's planners on them


class Base:
    """A scene edits start from: where it comes from, how ompl-hnt and load_scene() are told its robot, and
    the training options besides --epochs (an arm's roadmap and pairs are smaller)."""

    def __init__(self, source, args=(), kw=None, training=(), arm=False):
        self.source, self.args, self.kw, self.training, self.arm = source, list(args), kw or {}, list(training), arm


def arm_base(robot, srdf, member):
    urdf = DATA + "/vamp_mbm/%s/%s_spherized.urdf" % (robot, robot)
    return Base((DATA + "/vamp_mbm/%s/problems.tar.bz2" % robot, member), ["--robot", urdf, "--srdf", srdf],
                {"robot": urdf, "srdf": srdf}, ARM_TRAINING, arm=True)


UR5_SRDF, PANDA_SRDF = "data/robots/ur5_spherized.srdf", DATA + "/vamp_mbm/panda/panda.srdf"
BASES = {
    "room": Base(MAP),
    "rooms": Base(ROOMS),  # written as a JSON scene file (ompl-hnt info --out) to be edited
    "house": Base(HOUSE, ["--robot-radius", "0.2"], {"radius": 0.2}),
    "ur5": arm_base("ur5", UR5_SRDF, "problems/box_ur5/scene0001.yaml"),
    "panda": arm_base("panda", PANDA_SRDF, "problems/box_panda/scene0001.yaml"),
    "ur5 table": arm_base("ur5", UR5_SRDF, "problems/table_pick_ur5/scene0001.yaml"),
    "panda table": arm_base("panda", PANDA_SRDF, "problems/table_pick_panda/scene0001.yaml"),
}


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


def json_edit(change):
    def edit(text):
        scene = json.loads(text)
        change(scene["obstacles"])
        return json.dumps(scene, indent=1)

    return edit


def box2d(x0, x1, y0, y1):
    return {"type": "box", "center": [0.5 * (x0 + x1), 0.5 * (y0 + y1)], "size": [x1 - x0, y1 - y0]}


def wall_at(objects, axis, at, lo, hi):
    """The indices of the wall boxes on the line coordinate[axis] = at between lo and hi along the other axis."""
    other = 1 - axis
    return [i for i, o in enumerate(objects) if o["type"] == "box" and abs(o["center"][axis] - at) < 1e-6
            and o["size"][axis] < 1 and lo <= o["center"][other] <= hi]


def close_rooms_door(objects):
    """The door in the wall x = 10 between the bottom-left room and the bottom-middle one."""
    lower, upper = sorted(wall_at(objects, 0, 10.0, 0, 10), key=lambda i: objects[i]["center"][1])
    y0 = objects[lower]["center"][1] + objects[lower]["size"][1] / 2
    y1 = objects[upper]["center"][1] - objects[upper]["size"][1] / 2
    objects.append(box2d(9.8, 10.2, y0 - 0.05, y1 + 0.05))


def open_rooms_wall(objects):
    """The wall y = 10 between the bottom-middle room and the middle one, gone."""
    for i in sorted(wall_at(objects, 1, 10.0, 10.5, 19.5), reverse=True):
        del objects[i]


def add_rooms_box(objects):
    objects.append(box2d(24, 26, 4, 6))  # in the bottom-right room


def move_rooms_obstacle(objects):
    """The box in the bottom-middle room moved 2 right and 1.5 up."""
    box = next(o for o in objects if o["type"] == "box" and 10.5 < o["center"][0] < 19.5
               and 0.5 < o["center"][1] < 9.5 and o["size"][0] > 1)
    box["center"] = [box["center"][0] + 2, box["center"][1] + 1.5]


def close_house_door(text):
    """A board across the door near x = 6.2 in the wall y = -0.2 (the house's frame is the world's)."""
    board = ("    <link name='closed_door'><pose>6.25 -0.2 0 0 0 0</pose><collision name='closed_door_collision'>"
             "<pose>0 0 1.25 0 0 0</pose><geometry><box><size>0.9 0.6 2.5</size></box></geometry></collision>"
             "</link>\n")
    end = text.rindex("  </model>")
    return text[:end] + board + text[end:]


def add_arm_box(objects):
    objects.append({"id": "added_box", "primitives": [{"type": "box", "dimensions": [0.15, 0.15, 0.15]}],
                    "primitive_poses": [{"position": [0.25, -0.45, 0.45], "orientation": [0, 0, 0, 1]}]})


def add_box_on_the_cube(objects):
    cube = next(o for o in objects if o["id"] == "Cube")["primitive_poses"][0]["position"]
    objects.append({"id": "added_box", "primitives": [{"type": "box", "dimensions": [0.15, 0.15, 0.15]}],
                    "primitive_poses": [{"position": [cube[0], cube[1], cube[2] + 0.2],
                                         "orientation": [0, 0, 0, 1]}]})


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
    ("close a door (3x3 rooms)", "3x3 rooms", "rooms", json_edit(close_rooms_door)),
    ("open a wall (3x3 rooms)", "3x3 rooms", "rooms", json_edit(open_rooms_wall)),
    ("add a box in a room (3x3 rooms)", "3x3 rooms", "rooms", json_edit(add_rooms_box)),
    ("move an obstacle (3x3 rooms)", "3x3 rooms", "rooms", json_edit(move_rooms_obstacle)),
    ("close a door (house)", "house", "house", close_house_door),
    ("add a box (UR5)", "UR5 box", "ur5", yaml_edit(add_arm_box)),
    ("move an object (UR5 can)", "UR5 box", "ur5", yaml_edit(move_can)),
    ("add a box (Panda)", "Panda box", "panda", yaml_edit(add_arm_box)),
    ("move an object (Panda can)", "Panda box", "panda", yaml_edit(move_can)),
    ("add a box (UR5 table)", "UR5 table pick", "ur5 table", yaml_edit(add_box_on_the_cube)),
    ("move an object (UR5 table can)", "UR5 table pick", "ur5 table", yaml_edit(move_can)),
    ("add a box (Panda table)", "Panda table pick", "panda table", yaml_edit(add_box_on_the_cube)),
    ("move an object (Panda table can)", "Panda table pick", "panda table", yaml_edit(move_can)),
]


# ---- running ompl-hnt --------------------------------------------------------------------------------------
def run(bin_dir, args, expect=0):
    done = subprocess.run([bin_dir + "/ompl-hnt"] + args, capture_output=True, text=True)
    if done.returncode != expect:
        sys.exit("ompl-hnt %s: exit %d, expected %d\n%s" % (" ".join(args), done.returncode, expect, done.stderr))
    return done


class Experiment:
    def __init__(self, bin_dir, out, epochs, queries, limit):
        self.bin, self.out, self.epochs, self.queries, self.limit = bin_dir, out, epochs, queries, limit
        self.scenes = {}  # name -> (path, Base)
        self.models = os.path.join(bin_dir, "scene-edit-models")  # beside the installed copy, not in OUT
        for folder in (out + "/scenes", out + "/trainings", self.models):
            os.makedirs(folder, exist_ok=True)

    def base(self, name):
        """(path, Base) of a base scene or an earlier edit's scene; a base's text is copied into OUT/scenes."""
        if name in self.scenes:
            return self.scenes[name]
        base = BASES[name]
        if isinstance(base.source, tuple):  # an arm's problem in its MotionBenchMaker archive
            with tarfile.open(base.source[0]) as tar:
                text = tar.extractfile(base.source[1]).read().decode()
            path = "%s/scenes/%s.yaml" % (self.out, slug(name))
        elif base.source.startswith("gen:"):  # written as a JSON scene file to be edited
            path = "%s/scenes/%s.json" % (self.out, slug(name))
            run(self.bin, ["info", base.source, "--out", path])
            text = None
        else:
            with open(base.source) as f:
                text = f.read()
            path = "%s/scenes/%s%s" % (self.out, slug(name), os.path.splitext(base.source)[1])
        if text is not None:
            with open(path, "w") as g:
                g.write(text)
        self.scenes[name] = (path, base)
        return self.scenes[name]

    def edited(self, name, base_name, edit):
        path, base = self.base(base_name)
        with open(path) as f:
            text = edit(f.read())
        out = "%s/scenes/%s%s" % (self.out, slug(name), os.path.splitext(path)[1])
        with open(out, "w") as g:
            g.write(text)
        self.scenes[name] = (out, base)
        return out

    def model(self, name, kind=""):
        """The model file of a training at this run's length (cached across runs by its path)."""
        return "%s/%s%s_e%d.hnt" % (self.models, slug(name), kind and "_" + kind, self.epochs)

    def train(self, scene, base, model, start_from=None):
        """(wall seconds, train JSON) of a training, cached by the model's path."""
        if os.path.exists(model + ".train.json"):
            with open(model + ".train.json") as f:
                result = json.load(f)
            return result["wall_s"], result
        args = ["train", scene] + base.args + ["--out", model, "--no-checkpoints", "--json"]
        args += ["--epochs", str(self.epochs)] + base.training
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

    def accuracy(self, scene, base, model):
        if base.arm:
            return None  # an arm's C-space has no FMM grid
        done = run(self.bin, ["eval", scene] + base.args + ["--model", model, "--pairs", str(EVAL_PAIRS), "--json"])
        j = json.loads(done.stdout)
        return {"median_error": j["median_rel_error"], "direction_agreement": j["direction_agreement"]}

    def bench(self, scene, base, repaired, fresh):
        done = run(self.bin, ["bench", scene] + base.args + [
            "--model", repaired, "--extra-model", "fresh=" + fresh, "--planners",
            "HNTFields,HNTFields@fresh,HNTFields-mpc,HNTFields-mpc@fresh", "--queries", str(self.queries),
            "--time-limit", str(self.limit), "--batched", "none", "--json"])
        planners = json.loads(done.stdout)["planners"]
        return {k: {"success": v["success_rate"], "time_median_ms": 1000 * v["time_median_s"],
                    "collisions": v["collisions"]} for k, v in planners.items()}

    def control(self, scene, base, old):
        """The old model on the edited scene: refused by ompl-hnt; planned by the Python module when allowed."""
        s = ompl_hnt.load_scene(scene, **base.kw)
        starts, goals = s.sample_free(CONTROL_QUERIES, seed=21), s.sample_free(CONTROL_QUERIES, seed=22)
        point = lambda q: ",".join(repr(float(x)) for x in q)  # noqa: E731
        refusal = run(self.bin, ["plan", scene] + base.args + ["--model", old, "--start", point(starts[0]),
                                                               "--goal", point(goals[0])], 2)
        model = ompl_hnt.load_model(old, s, allow_other_scene=True)
        outcome = {}
        for inference in ("guided", "mpc"):
            paths = [ompl_hnt.plan(model, a, b, time_limit=self.limit, inference=inference, allow_other_scene=True)
                     for a, b in zip(starts, goals)]
            outcome[inference] = {"exact": sum(p.exact for p in paths) / len(paths),
                                  "invalid": sum(not s.is_valid(p.states).all() for p in paths if len(p))}
        return {"refused": refusal.stderr.strip().splitlines()[-1], "allowed": outcome}

    def across(self, scene, base, model, query):
        """The repaired model's planner on a query across what the edit closed: refused at once, or not."""
        s = ompl_hnt.load_scene(scene, **base.kw)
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
    command = "PYTHONPATH=... python3 benchmarks/scene_edits.py %s %s --epochs %d --queries %d --time-limit %g" % (
        args.bin, args.out, args.epochs, args.queries, args.time_limit) + (" --edits " + args.edits if args.edits else "")
    results = []
    for i in chosen:
        name, family, base_name, edit = EDITS[i][:4]
        across = EDITS[i][4] if len(EDITS[i]) > 4 else None
        print("== %s (%s)" % (name, family), file=sys.stderr, flush=True)
        base_scene, base = x.base(base_name)
        # the old model: the base's own training (an edit's base that is an earlier edit: its fresh model)
        old = x.model(base_name, "" if base_name in BASES else "fresh")
        x.train(base_scene, base, old)
        scene = x.edited(name, base_name, edit)
        fresh, repaired = x.model(name, "fresh"), x.model(name, "repaired")
        fresh_wall, fresh_json = x.train(scene, base, fresh)
        repair_wall, repair_json = x.train(scene, base, repaired, start_from=old)
        results.append({
            "edit": name, "family": family, "scene": scene, "epochs": args.epochs, "eval_pairs": EVAL_PAIRS,
            "command": command,
            "fresh_wall_s": fresh_wall, "repair_wall_s": repair_wall, "repair_share": repair_wall / fresh_wall,
            "repair_summary": repair_json["summary"],
            "components": {"fresh": fresh_json.get("roadmap_components"),
                           "repaired": repair_json.get("roadmap_components")},
            "accuracy": {"before": x.accuracy(base_scene, base, old), "fresh": x.accuracy(scene, base, fresh),
                         "repaired": x.accuracy(scene, base, repaired)},
            "bench": x.bench(scene, base, repaired, fresh),
            "control": x.control(scene, base, old),
            "across": x.across(scene, base, repaired, across) if across else None,
        })
        print(json.dumps(results[-1], indent=1), file=sys.stderr)
        save(args.out, results[-1])  # after each edit: an edit that fails later loses nothing measured


def save(out, result):
    """OUT/results.json and OUT/results.md with \e result in its place."""
    results = merged(out + "/results.json", [result])
    with open(out + "/results.json.tmp", "w") as f:
        json.dump({"edits": results}, f, indent=1)
    os.replace(out + "/results.json.tmp", out + "/results.json")
    write_table(out + "/results.md", results)


def merged(path, results):
    """\e results with the earlier runs' edits in OUT that this run did not measure, in the order of EDITS."""
    done = {r["edit"]: r for r in results}
    if os.path.exists(path):
        with open(path) as f:
            earlier = json.load(f)
        for r in earlier["edits"]:
            r.setdefault("command", earlier.get("command"))
            done.setdefault(r["edit"], r)
    return [done[e[0]] for e in EDITS if e[0] in done]


def percent(x):
    return "–" if x is None else "%.1f %%" % (100 * x)


def write_table(path, results):
    rows = ["| edit | epochs | repair / fresh wall | median error before, fresh, repaired | direction agreement before, "
            "fresh, repaired | guided fresh, repaired | mpc fresh, repaired | old model, allowed: guided, mpc | "
            "a query across what it closed |", "|---|---:|---:|---|---|---|---|---|---|"]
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
        rows.append("| %s (%s) | %d | %.1f / %.1f s = %s | %s | %s | %s | %s | %s, %s | %s |" % (
            r["edit"], r["family"], r["epochs"], r["repair_wall_s"], r["fresh_wall_s"], percent(r["repair_share"]), err, agree,
            guided, mpc, percent(c["guided"]["exact"]), percent(c["mpc"]["exact"]), across))
    with open(path, "w") as f:
        commands = sorted(set(r["command"] for r in results))
        f.write("\n".join(rows) + "\n\n" + "\n".join("`%s`  " % c for c in commands) + "\n")


if __name__ == "__main__":
    main()
