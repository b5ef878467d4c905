"""Shared fixtures: the repository, the ompl-hnt program beside the module, a small trained model."""

import os
import pathlib

import pytest

import ompl_hnt

REPO = pathlib.Path(os.environ.get("OMPL_HNT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("OMPL_HNT_CLI", str(REPO / "build" / "ompl-hnt"))
SMALL_SCENE = "gen:rooms2d?rows=2&cols=2&seed=1"
# The CLI tests' small training (tests/cli/CMakeLists.txt, TRAIN_ARGS).
SMALL_TRAINING = dict(pairs=2000, nodes=2000, epochs=2, batch=500, width=8, blocks=1)

ompl_hnt.set_log_level("warn")


@pytest.fixture(scope="session")
def small_scene():
    return ompl_hnt.load_scene(SMALL_SCENE)


@pytest.fixture(scope="session")
def small_model(small_scene):
    return ompl_hnt.train(small_scene, progress=False, **SMALL_TRAINING)


@pytest.fixture(scope="session")
def trained_model(small_scene):
    """A field near FMM's (about 5 % median error, 2-3 s on 2 cores), for what accuracy matters to."""
    return ompl_hnt.train(small_scene, progress=False, pairs=8000, nodes=2000, epochs=30, batch=1000)
