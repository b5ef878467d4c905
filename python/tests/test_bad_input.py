"""The bad-input cases of docs/BAD_INPUT.md, asked of the Python module: every ompl-hnt command there that
has a Python counterpart (info: load_scene; train; fmm; plan; eval: load_model) is translated and must raise
ompl_hnt.Error (a ValueError or an OSError) with the program's message, never crash. A message the program's
option parser gives ("--x: ...") has its own wording here; only the error's class is held to then."""

import re
import shlex

import numpy as np
import pytest

import ompl_hnt
from conftest import REPO, SMALL_SCENE, SMALL_TRAINING

ARM = ("data/robots/planar3_scene.yaml", "data/robots/planar3.urdf")


def table():
    rows = []
    for line in (REPO / "docs/BAD_INPUT.md").read_text().splitlines():
        m = re.match(r"\| `([^`]+)` \| `(.+)` \| (.*) \| (\d) \|$", line)
        if m:
            rows.append((m.group(1), shlex.split(m.group(2)), m.group(3).replace("\\|", "|").strip()))
    return rows


class Untranslatable(Exception):
    """A case whose command has no Python counterpart (a picture, a request file, a CLI-only option)."""


def options(words, flags=()):
    """(positionals, {option: value}) of a command's words; a bare flag in flags maps to True."""
    positional, named, i = [], {}, 0
    while i < len(words):
        w = words[i]
        if w.startswith("--"):
            if w in flags:
                named[w] = True
                i += 1
                continue
            if i + 1 >= len(words):
                raise Untranslatable(w)
            named.setdefault(w, []).append(words[i + 1])
            i += 2
        else:
            positional.append(w)
            i += 1
    return positional, named


def point(text):
    try:
        return np.array([float(x) for x in text.split(",")])
    except ValueError:
        raise Untranslatable(text)


def scene_of(positional, named):
    kw = {}
    for option, key in (("--robot", "robot"), ("--srdf", "srdf"), ("--motion-check", "motion_check")):
        if option in named:
            kw[key] = named.pop(option)[0]
    if "--robot-radius" in named:
        kw["radius"] = float(named.pop("--robot-radius")[0])
    return ompl_hnt.load_scene(positional[0], **kw)


def run(words):
    command, rest = words[1], words[2:]
    positional, named = options(rest, flags=("--json",))
    named.pop("--json", None)
    if command == "info":
        path = named.pop("--out", [None])[0]
        scene = scene_of(positional, named)
        if path:
            scene.save(path)
    elif command == "train":
        named.pop("--out", None)
        if "--from" in named:
            raise Untranslatable("--from")
        scene = scene_of(positional, named)
        ompl_hnt.train(scene, progress=False, **{k[2:].replace("-", "_"): v[0] for k, v in named.items()})
    elif command == "fmm":
        if "--png" in named or "--query" in named:
            raise Untranslatable("--png")
        goal = point(named.pop("--goal")[0])
        ompl_hnt.fmm(scene_of(positional, named), goal, goal)
    elif command in ("plan", "eval"):
        if {"--png", "--arm-png", "--request", "--pairs", "--goals", "--seed"} & set(named):
            raise Untranslatable(command)
        scene = scene_of(positional, named)
        model = ompl_hnt.load_model(named.pop("--model")[0], scene, roadmap=named.pop("--roadmap", [""])[0])
        if command == "plan":
            kw = dict(s.split("=", 1) for s in named.pop("--set", []))
            if "--inference" in named:
                kw["inference"] = named.pop("--inference")[0]
            if "--time-limit" in named:
                kw["time_limit"] = float(named.pop("--time-limit")[0])
            ompl_hnt.plan(model, point(named.pop("--start")[0]), point(named.pop("--goal")[0]), **kw)
    else:
        raise Untranslatable(command)


@pytest.fixture(scope="module")
def out(tmp_path_factory, small_model):
    """The CLI tests' OUT files: small.hnt, another scene's roadmap, a model beside another roadmap, an arm."""
    out = tmp_path_factory.mktemp("bad_input")
    small_model.save(str(out / "small.hnt"))
    other = ompl_hnt.load_scene("gen:rooms2d?rows=2&cols=2&seed=2")
    ompl_hnt.train(other, progress=False, **SMALL_TRAINING).save(str(out / "other_scene.hnt"))
    small_model.save(str(out / "swapped.hnt"))
    reseeded = ompl_hnt.train(small_model.scene, progress=False, **dict(SMALL_TRAINING, seed=9))
    reseeded.save(str(out / "reseeded.hnt"))
    (out / "swapped.hntr").write_bytes((out / "reseeded.hntr").read_bytes())
    arm = ompl_hnt.load_scene(str(REPO / ARM[0]), robot=str(REPO / ARM[1]))
    ompl_hnt.train(arm, progress=False, nodes=300, pairs=4000, epochs=2, width=32, blocks=2).save(str(out / "arm.hnt"))
    return out


CASES = table()


def test_the_table_is_read():
    assert len(CASES) >= 80


@pytest.mark.parametrize("name, words, message", CASES, ids=[c[0] for c in CASES])
def test_a_bad_input_raises_the_programs_error(name, words, message, out, monkeypatch):
    monkeypatch.chdir(REPO)
    words = [w.replace("OUT", str(out)) for w in words]
    message = message.replace("OUT", str(out))
    try:
        run(words)
    except Untranslatable as e:
        pytest.skip("no Python counterpart: %s" % e)
    except ompl_hnt.Error as e:
        assert isinstance(e, (ValueError, OSError))
        if not message.startswith("--"):
            assert message in str(e)
    else:
        pytest.fail("no error for %s" % " ".join(words))
