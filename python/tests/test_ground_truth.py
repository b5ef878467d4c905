"""fmm: the ground truth against which the field is measured."""

import numpy as np
import pytest

import ompl_hnt
from conftest import REPO


def test_fmm_in_an_empty_room_is_the_distance_over_the_speed():
    scene = ompl_hnt.load_scene(str(REPO / "tests/data/empty10.json"))
    goal = np.array([5.0, 5.0])
    query = np.array([[5.0, 7.0], [3.0, 5.0]])
    T = ompl_hnt.fmm(scene, goal, query)
    assert T.shape == (2,)
    np.testing.assert_allclose(T, [2.0, 2.0], rtol=0.05)  # full speed away from the walls
    t, g = ompl_hnt.fmm(scene, goal, query[0], gradient=True)
    assert t == pytest.approx(T[0]) and g.shape == (2,) and g[1] > 0


def test_the_trained_field_is_near_fmm(trained_model, small_scene):
    goal = np.array([18.0, 18.0])
    query = small_scene.sample_free(50, seed=11)
    truth = ompl_hnt.fmm(small_scene, goal, query)
    learned = trained_model.time(query, goal)
    assert np.median(np.abs(learned - truth) / truth) < 0.15


def test_fmm_refuses_what_it_cannot_grid():
    arm = ompl_hnt.load_scene(
        str(REPO / "data/robots/planar3_scene.yaml"), robot=str(REPO / "data/robots/planar3.urdf")
    )
    with pytest.raises(ompl_hnt.ArgumentError):  # 3 joints: a grid would do, but the goal must be free
        ompl_hnt.fmm(arm, np.array([10.0, 10.0, 10.0]), np.zeros((1, 3)))
    scene = ompl_hnt.load_scene(str(REPO / "tests/data/empty10.json"))
    with pytest.raises(ompl_hnt.ArgumentError, match="goal .* is outside the bounds"):
        ompl_hnt.fmm(scene, np.array([11.0, 5.0]), np.zeros((1, 2)))
