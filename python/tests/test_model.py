"""The field: batched times and gradients, the speed field, the roadmap's arrays, files."""

import numpy as np
import pytest

import ompl_hnt


def test_times_are_batched_and_pair_one_point_with_many(small_model, small_scene):
    a, b = small_scene.sample_free(50, seed=1), small_scene.sample_free(50, seed=2)
    T = small_model.time(a, b)
    assert T.shape == (50,) and np.isfinite(T).all() and (T > 0).all()
    assert small_model.time(a[0], b[0]) == pytest.approx(T[0])
    # float32 sums in another order in a batch than one by one
    np.testing.assert_allclose(small_model.time(a[0], b), [small_model.time(a[0], g) for g in b], rtol=1e-5)
    np.testing.assert_allclose(small_model.time(a, b[0]), [small_model.time(s, b[0]) for s in a], rtol=1e-5)
    with pytest.raises(ompl_hnt.ArgumentError, match="50 starts and 3 goals"):
        small_model.time(a, b[:3])


def test_the_gradient_agrees_with_finite_differences(small_model, small_scene):
    a, b = small_scene.sample_free(20, seed=4), small_scene.sample_free(20, seed=5)
    T, dA, dB = small_model.time_and_gradient(a, b)
    np.testing.assert_allclose(T, small_model.time(a, b))
    assert dA.shape == dB.shape == (20, 2)
    h = 1e-2
    for i in range(2):
        e = np.zeros(2)
        e[i] = h
        fdA = (small_model.time(a + e, b) - small_model.time(a - e, b)) / (2 * h)
        fdB = (small_model.time(a, b + e) - small_model.time(a, b - e)) / (2 * h)
        np.testing.assert_allclose(dA[:, i], fdA, rtol=2e-2, atol=2e-2)
        np.testing.assert_allclose(dB[:, i], fdB, rtol=2e-2, atol=2e-2)


def test_speed_is_one_far_from_walls_and_low_near_them(small_model):
    s = small_model.speed(np.array([[5.0, 5.0], [5.0, 0.8]]))  # a room's middle, near its outer wall
    assert s[0] == pytest.approx(1.0) and 0.1 < s[1] < 0.5
    S, dS = small_model.speed(np.array([5.0, 0.8]), gradient=True)
    assert S == pytest.approx(s[1]) and dS.shape == (2,) and dS[1] > 0  # faster away from the wall


def test_the_roadmap_is_arrays_for_plots(small_model):
    r = small_model.roadmap
    n = len(r)
    assert r.nodes.shape == (n, 2) and r.radii.shape == (n,) and (r.radii > 0).all()
    assert r.edges.shape[1] == 2 and r.edges.max() < n and len(r.edge_times) == len(r.edges)
    assert r.components.shape == (n,) and r.component_count == 1
    assert small_model.scene.is_valid(r.nodes).all()


def test_save_and_load_give_the_same_field(small_model, small_scene, tmp_path):
    path = str(tmp_path / "m.hnt")
    small_model.save(path)
    assert (tmp_path / "m.hntr").exists()
    loaded = ompl_hnt.load_model(path, small_scene)
    assert loaded.report is None and small_model.report["epochs"] == 2
    a, b = small_scene.sample_free(10, seed=6), small_scene.sample_free(10, seed=7)
    np.testing.assert_allclose(loaded.time(a, b), small_model.time(a, b), rtol=1e-6)
    assert len(loaded.roadmap) == len(small_model.roadmap)


def test_a_model_of_another_scene_is_refused_unless_allowed(small_model, tmp_path):
    path = str(tmp_path / "m.hnt")
    small_model.save(path)
    other = ompl_hnt.load_scene("gen:rooms2d?rows=2&cols=2&seed=2")
    with pytest.raises(ompl_hnt.FileError, match="which is not") as refused:
        ompl_hnt.load_model(path, other)
    assert refused.value.path == path and isinstance(refused.value, OSError)
    allowed = ompl_hnt.Model.load(path, other, allow_other_scene=True)
    assert allowed.scene_matches is False


def test_a_file_that_is_not_a_model_names_itself(small_scene, tmp_path):
    bogus = tmp_path / "bogus.hnt"
    bogus.write_text("not a model")
    with pytest.raises(ompl_hnt.FileError, match="bogus.hnt: not an ompl_hnt model file"):
        ompl_hnt.load_model(str(bogus), small_scene)
    with pytest.raises(OSError):
        ompl_hnt.load_model(str(tmp_path / "missing.hnt"), small_scene)
