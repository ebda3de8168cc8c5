"""Scene.moments takes arrays of any shape and gives each key that shape
(per-contact keys with a leading contact axis); every element is the value
a one-dimensional call gives for that angle."""

import numpy as np
import pytest
import softgrasp

KEYS = {"M", "M_r", "M_phi", "M_h", "valid", "delta_r", "delta_phi", "phi", "F_r", "F_phi"}
PER_CONTACT = {"delta_r", "delta_phi", "phi", "F_r", "F_phi"}


@pytest.fixture(scope="module")
def scene():
    return softgrasp.Scene.preset("ex1")


def flat_reference(scene, theta):
    return scene.moments(np.ravel(theta))


@pytest.mark.parametrize("shape", [(), (1,), (7,), (3, 4), (2, 3, 5), (0,), (0, 3), (4, 0, 2)])
def test_every_key_has_the_shape_of_the_angles(scene, shape):
    rng = np.random.default_rng(7)
    theta = rng.uniform(-0.06, 0.06, size=shape)
    got = scene.moments(theta)
    assert set(got) == KEYS
    ref = flat_reference(scene, theta)
    for key, value in got.items():
        want = (scene.n_contacts, *shape) if key in PER_CONTACT else shape
        assert value.shape == want, key
        assert value.dtype == (np.bool_ if key == "valid" else np.float64)
        flat = value.reshape((scene.n_contacts, -1)) if key in PER_CONTACT else value.reshape(-1)
        np.testing.assert_array_equal(flat, ref[key])


def test_a_scalar_gives_zero_dimensional_arrays(scene):
    got = scene.moments(0.01)
    assert got["M"].shape == () and got["delta_r"].shape == (2,)
    assert float(got["M"]) == scene.moments([0.01])["M"][0]


def test_lists_ints_and_strided_views_are_read_in_order(scene):
    theta = np.linspace(-0.05, 0.05, 40)
    ref = scene.moments(theta)
    np.testing.assert_array_equal(scene.moments(list(theta))["M"], ref["M"])
    np.testing.assert_array_equal(scene.moments(theta[::3])["M"], ref["M"][::3])
    grid = theta.reshape(8, 5)
    np.testing.assert_array_equal(scene.moments(grid.T)["M"], ref["M"].reshape(8, 5).T)
    np.testing.assert_array_equal(scene.moments([0, 0])["M"], scene.moments([0.0, 0.0])["M"])
    np.testing.assert_array_equal(scene.moments(theta.astype(np.float32))["M"], scene.moments(theta.astype(np.float32).astype(np.float64))["M"])


def test_a_large_array_split_across_threads_equals_small_calls(scene):
    # 50 000 angles are cut into chunks for the thread pool; calls of 1000
    # stay on one thread. The values must not depend on which ran them.
    theta = np.linspace(-0.2, 0.2, 50_000)
    big = scene.moments(theta)
    parts = [scene.moments(theta[i : i + 1000]) for i in range(0, theta.size, 1000)]
    for key in KEYS:
        axis = 1 if key in PER_CONTACT else 0
        np.testing.assert_array_equal(big[key], np.concatenate([p[key] for p in parts], axis=axis))


def test_inside_the_valid_range_every_value_is_finite(scene):
    r = scene.valid_range()
    theta = np.linspace(r["lo"]["theta_rad"], r["hi"]["theta_rad"], 1001)[1:-1]
    got = scene.moments(theta)
    assert got["valid"].all()
    for key in KEYS - {"valid"}:
        assert np.isfinite(got[key]).all(), key


def test_moment_is_the_sum_of_its_parts_and_restores(scene):
    theta = np.linspace(-0.03, 0.03, 61)
    got = scene.moments(theta)
    # M = M_r + M_phi, (25): one addition, so equal to the last bit.
    np.testing.assert_array_equal(got["M"], got["M_r"] + got["M_phi"])
    # Example 1 is moment stable: M theta < 0 away from 0 inside the range.
    inside = got["valid"] & (theta != 0)
    assert (got["M"][inside] * theta[inside] < 0).all()


@pytest.mark.parametrize("preset", softgrasp.PRESETS)
def test_the_chunked_evaluation_equals_the_state_of_each_angle_bit_for_bit(preset):
    # Scene.moments runs contact by contact over chunks of angles, in
    # parallel; the reference calls Grasp::state at each angle. Both must
    # give the same bits (the same NaN where undefined, the same sign of
    # zero), inside the valid range and far past both its ends.
    scene = softgrasp.Scene.preset(preset)
    r = scene.valid_range()
    lo, hi = r["lo"]["theta_rad"], r["hi"]["theta_rad"]
    theta = np.concatenate([np.linspace(-1.5, 1.5, 40_001), np.linspace(lo, hi, 10_001)])
    got = scene.moments(theta)
    want = softgrasp._native._moments_by_state(scene, theta)
    assert set(got) == set(want)
    for key, value in want.items():
        assert got[key].shape == value.shape, key
        if key == "valid":
            np.testing.assert_array_equal(got[key], value)
        else:
            np.testing.assert_array_equal(got[key].view(np.uint64), value.view(np.uint64), err_msg=key)
    # The angles reach where M is undefined and where it is defined.
    assert np.isnan(want["M"]).any() and np.isfinite(want["M"]).any()
