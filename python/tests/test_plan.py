"""Planning: one query, a batch, and agreement with ompl-hnt plan --json."""

import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import ompl_hnt
from conftest import CLI, REPO, SMALL_SCENE


@pytest.fixture(scope="module")
def saved(trained_model, tmp_path_factory):
    path = str(tmp_path_factory.mktemp("plan") / "rooms.hnt")
    trained_model.save(path)
    return path


def test_a_plan_is_a_valid_path_from_start_to_goal(saved, small_scene):
    model = ompl_hnt.load_model(saved, small_scene)
    path = ompl_hnt.plan(model, np.array([2.0, 2.0]), np.array([18.0, 18.0]), time_limit=10)
    assert path.exact and path.solved and path.status == "Exact solution"
    s = path.states
    assert s.shape[1] == 2 and len(path) == len(s)
    np.testing.assert_allclose(s[0], [2, 2]) and np.testing.assert_allclose(s[-1], [18, 18])
    assert small_scene.is_valid(s).all()
    assert path.length == pytest.approx(np.linalg.norm(np.diff(s, axis=0), axis=1).sum())
    assert path.travel_time >= path.length  # speed is at most 1


def test_the_round_trip_agrees_with_the_cli(saved, small_scene):
    cli = json.loads(
        subprocess.run(
            [CLI, "plan", SMALL_SCENE, "--model", saved, "--start", "2,2", "--goal", "18,18", "--json"],
            check=True, capture_output=True, text=True,
        ).stdout
    )
    path = ompl_hnt.plan(ompl_hnt.load_model(saved, small_scene), [2, 2], [18, 18])
    assert path.exact == cli["exact"] and path.mpc_steps == cli["mpc_steps"]
    np.testing.assert_allclose(path.states, np.array(cli["path"]), atol=1e-9)
    assert path.length == pytest.approx(cli["length"], rel=1e-9)


def test_parameters_and_objectives(small_model):
    for inference in ("guided", "field", "mpc"):
        assert ompl_hnt.plan(small_model, [2, 2], [18, 18], inference=inference, samples=32, seed=3).solved
    timed = ompl_hnt.plan(small_model, [2, 2], [18, 18], objective="time")
    assert timed.exact
    with pytest.raises(ompl_hnt.ArgumentError, match=r"unknown HNTFields parameter 'sampels' \(did you mean"):
        ompl_hnt.plan(small_model, [2, 2], [18, 18], sampels=4)
    with pytest.raises(ompl_hnt.ArgumentError, match="samples must be in"):
        ompl_hnt.plan(small_model, [2, 2], [18, 18], samples=0)
    with pytest.raises(ompl_hnt.ArgumentError, match="objective 'cost'"):
        ompl_hnt.plan(small_model, [2, 2], [18, 18], objective="cost")
    with pytest.raises(ompl_hnt.ArgumentError, match="start .* is in collision"):
        ompl_hnt.plan(small_model, [0.05, 0.05], [18, 18])
    with pytest.raises(ompl_hnt.ArgumentError, match="time_limit"):
        ompl_hnt.plan(small_model, [2, 2], [18, 18], time_limit=0)
    with pytest.raises(ompl_hnt.ArgumentError, match="one point"):
        ompl_hnt.plan(small_model, [[2, 2], [3, 3]], [18, 18])


def test_a_batch_plans_every_query(small_model, small_scene):
    starts, goals = small_scene.sample_free(12, seed=8), small_scene.sample_free(12, seed=9)
    paths = ompl_hnt.plan_batch(small_model, starts, goals)
    assert len(paths) == 12 and all(p.exact for p in paths)
    for p, a, b in zip(paths, starts, goals):
        np.testing.assert_allclose(p.states[0], a)
        np.testing.assert_allclose(p.states[-1], b)
        assert small_scene.is_valid(p.states).all()
    assert len(ompl_hnt.plan_batch(small_model, starts[0], goals)) == 12


def test_a_query_across_separate_pieces_of_a_map_is_infeasible(tmp_path):
    scene = ompl_hnt.load_scene(str(REPO / "tests/data/split.map"))  # a wall from top to bottom
    model = ompl_hnt.train(scene, progress=False, pairs=2000, epochs=1)
    path = ompl_hnt.plan(model, [2, 8], [14, 8], time_limit=10)
    assert path.status == "Infeasible" and not path.solved and len(path) == 0 and path.time < 1
    assert ompl_hnt.plan(model, [2, 2], [6, 14]).exact


def test_ctrl_c_stops_a_plan_that_searches_until_its_limit(tmp_path):
    # A wall across a JSON scene (its pieces not known exactly): the fallback would search for 60 s.
    walled = tmp_path / "walled.json"
    walled.write_text('{"dimension": 2, "bounds": [[0, 10], [0, 10]], '
                      '"obstacles": [{"type": "box", "center": [5, 5], "size": [0.5, 10]}]}')
    scene = ompl_hnt.load_scene(str(walled))
    model = ompl_hnt.train(scene, progress=False, pairs=2000, epochs=1)
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        ompl_hnt.plan(model, [2, 5], [8, 5], time_limit=60)
    assert time.monotonic() - start < 10
