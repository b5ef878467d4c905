"""Training: the CLI's options by keyword, the callback, Ctrl-C, threads, repairs."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import ompl_hnt
from conftest import SMALL_TRAINING


def test_the_callback_sees_every_epoch(small_scene):
    seen = []
    model = ompl_hnt.train(small_scene, progress=False, callback=seen.append, **dict(SMALL_TRAINING, epochs=3))
    assert [s["epoch"] for s in seen] == [1, 2, 3]
    assert all(s["epochs"] == 3 and np.isfinite(s["loss"]) for s in seen)
    assert model.report["stop_reason"] == "epochs" and model.report["steps"] == seen[-1]["steps"]


def test_options_take_the_cli_names_and_checks(small_scene):
    with pytest.raises(ompl_hnt.ArgumentError, match=r"unknown option 'pair' \(did you mean 'pairs'\?\)"):
        ompl_hnt.train(small_scene, pair=100)
    with pytest.raises(ompl_hnt.ArgumentError, match="pairs: Value 0 not in range"):
        ompl_hnt.train(small_scene, pairs=0)
    with pytest.raises(ompl_hnt.ArgumentError, match="lr: 'inf' is not a finite number"):
        ompl_hnt.train(small_scene, lr=float("inf"))
    with pytest.raises(ompl_hnt.ArgumentError, match="unknown training mode 'physics'"):
        ompl_hnt.train(small_scene, mode="physics", **SMALL_TRAINING)


def test_an_exception_in_the_callback_stops_training_and_is_raised(small_scene):
    def fail(report):
        raise RuntimeError("enough at epoch %d" % report["epoch"])

    with pytest.raises(RuntimeError, match="enough at epoch 1"):
        ompl_hnt.train(small_scene, progress=False, callback=fail, **dict(SMALL_TRAINING, epochs=50))


def test_ctrl_c_stops_training_at_its_next_step(small_scene):
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        ompl_hnt.train(small_scene, progress=False, epochs=100000, pairs=20000)
    assert time.monotonic() - start < 30


def test_training_releases_the_gil(small_scene):
    done = threading.Event()
    worker = threading.Thread(
        target=lambda: (ompl_hnt.train(small_scene, progress=False, **dict(SMALL_TRAINING, epochs=20)), done.set())
    )
    worker.start()
    ticks = 0
    while not done.is_set() and worker.is_alive():
        time.sleep(0.005)
        ticks += 1
    worker.join()
    assert done.is_set() and ticks >= 5  # this thread ran while the other trained


def test_a_model_repaired_for_an_edit_and_one_of_the_same_scene_returned(small_scene, small_model):
    edited = ompl_hnt.load_scene("gen:rooms2d?rows=2&cols=2&seed=2")  # other rooms, the same bounds
    repaired = ompl_hnt.train(edited, progress=False, from_model=small_model, **dict(SMALL_TRAINING, epochs=10))
    assert repaired.report["epochs"] == 1  # a tenth of the epochs
    assert repaired.scene.fingerprint == edited.fingerprint
    same = ompl_hnt.train(small_scene, progress=False, from_model=small_model)
    q = small_scene.sample_free(5)
    np.testing.assert_array_equal(same.time(q, q[::-1]), small_model.time(q, q[::-1]))
