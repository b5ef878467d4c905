"""Scenes: loading, bounds, and the vectorised validity and clearance queries."""

import numpy as np
import pytest

import ompl_hnt
from conftest import REPO


def test_a_generated_scene_has_its_bounds_and_dimension(small_scene):
    assert small_scene.dimension == 2
    np.testing.assert_array_equal(small_scene.bounds, [[0, 20], [0, 20]])
    assert small_scene.joint_names == []
    assert small_scene.motion_check == "exact"
    assert "rooms2d" in repr(small_scene)


def test_validity_and_clearance_are_vectorised_and_agree(small_scene):
    q = small_scene.sample_free(200, seed=3)
    assert q.shape == (200, 2) and q.dtype == np.float64
    assert small_scene.is_valid(q).all()
    clearance = small_scene.clearance(q)
    assert clearance.shape == (200,) and (clearance > 0).all()
    walls = np.array([[0.05, 0.05], [10.0, 0.01], [-1.0, 5.0]])  # a corner, a wall, outside the bounds
    np.testing.assert_array_equal(small_scene.is_valid(walls), [False, False, False])
    assert small_scene.clearance(walls[0]) <= 0
    assert small_scene.is_valid(q[0]) is True  # one point in, one value out
    np.testing.assert_array_equal(small_scene.sample_free(5, seed=3), q[:5])  # seeded


def test_integer_and_float32_points_are_read_as_floats(small_scene):
    assert small_scene.is_valid(np.array([[2, 2]])).tolist() == [True]
    assert small_scene.is_valid(np.array([[2, 2]], dtype=np.float32)).tolist() == [True]
    assert small_scene.is_valid([[2.0, 2.0], [0.05, 0.05]]).tolist() == [True, False]


@pytest.mark.parametrize(
    "points, message",
    [
        (np.zeros((4, 3)), r"expected shape \(N, 2\) or \(2,\).*got \(4, 3\)"),
        (np.zeros((2, 2, 2)), r"got \(2, 2, 2\)"),
        (np.zeros((2, 2), dtype=complex), "expected real numbers.*complex128"),
        (np.array(["a", "b"]), "expected real numbers"),
        (None, "expected an array of points"),
    ],
)
def test_points_of_the_wrong_shape_or_type_are_refused(small_scene, points, message):
    with pytest.raises(ompl_hnt.ArgumentError, match=message):
        small_scene.is_valid(points)
    with pytest.raises(ValueError):
        small_scene.clearance(points)


def test_an_arm_scene_is_its_joint_space():
    scene = ompl_hnt.load_scene(
        str(REPO / "data/robots/planar3_scene.yaml"), robot=str(REPO / "data/robots/planar3.urdf")
    )
    assert scene.dimension == 3
    assert len(scene.joint_names) == 3
    assert scene.is_valid(scene.sample_free(10)).all()


def test_a_discrete_motion_check_is_named():
    scene = ompl_hnt.load_scene("gen:rooms2d?rows=2&cols=2&seed=1", motion_check="discrete:0.01")
    assert scene.motion_check.startswith("discrete")
    with pytest.raises(ompl_hnt.ArgumentError, match="motion_check"):
        ompl_hnt.load_scene("gen:rooms2d?rows=2&cols=2&seed=1", motion_check="fast")


def test_a_scene_saved_as_json_loads_with_its_fingerprint_and_never_over_its_input(small_scene, tmp_path):
    path = str(tmp_path / "scene.json")
    small_scene.save(path)
    again = ompl_hnt.load_scene(path)
    assert again.fingerprint == small_scene.fingerprint
    assert again.save.__doc__
    with pytest.raises(ompl_hnt.ArgumentError, match="would overwrite the input scene"):
        again.save(path)
    arm = ompl_hnt.load_scene(str(REPO / "data/robots/planar3_scene.yaml"), robot=str(REPO / "data/robots/planar3.urdf"))
    with pytest.raises(ompl_hnt.ArgumentError, match="only a point robot"):
        arm.save(str(tmp_path / "arm.json"))
