"""Basic rotations rx, ry, rz (lecture eqs. 3-5)."""

import os

import numpy as np
import pytest
from hypothesis import given, settings

import rotlab
from _support import PROP, ref_basic, wide_angles

FUNCS = {"x": rotlab.rx, "y": rotlab.ry, "z": rotlab.rz}


@pytest.mark.parametrize("axis", "xyz")
@PROP
@given(phi=wide_angles)
def test_matches_eqs_3_to_5(axis, phi):
    R = FUNCS[axis](phi)
    assert R.shape == (3, 3)
    np.testing.assert_allclose(R, ref_basic(axis, phi), atol=1e-15)
    assert rotlab.is_rotation(R)


def test_eqs_3_to_5_written_out():
    p = 0.3
    c, s = np.cos(p), np.sin(p)
    ulp = dict(rtol=0, atol=2e-16)  # rounding only: a sign or a misplaced entry is off by ~0.3
    np.testing.assert_allclose(rotlab.rx(p), [[1, 0, 0], [0, c, -s], [0, s, c]], **ulp)
    np.testing.assert_allclose(rotlab.ry(p), [[c, 0, s], [0, 1, 0], [-s, 0, c]], **ulp)
    np.testing.assert_allclose(rotlab.rz(p), [[c, -s, 0], [s, c, 0], [0, 0, 1]], **ulp)


def test_right_hand_rule():
    """A quarter turn about each axis takes the next axis to the one after (x->y->z->x)."""
    e = np.eye(3)
    np.testing.assert_allclose(rotlab.rx(np.pi / 2) @ e[1], e[2], atol=1e-15)
    np.testing.assert_allclose(rotlab.ry(np.pi / 2) @ e[2], e[0], atol=1e-15)
    np.testing.assert_allclose(rotlab.rz(np.pi / 2) @ e[0], e[1], atol=1e-15)
    # the rotation axis itself stays fixed
    for i, f in enumerate(FUNCS.values()):
        np.testing.assert_array_equal(f(1.234) @ e[i], e[i])


@pytest.mark.parametrize("f", FUNCS.values())
def test_degrees(f):
    np.testing.assert_allclose(f(30, degrees=True), f(np.pi / 6), atol=1e-15)
    np.testing.assert_allclose(f([90, -45], degrees=True), f([np.pi / 2, -np.pi / 4]), atol=1e-15)
    assert not np.allclose(f(30), f(30, degrees=True))


@pytest.mark.parametrize("f", FUNCS.values())
def test_vectorized_shapes(f):
    a = np.linspace(-3, 3, 10).reshape(2, 5)
    R = f(a)
    assert R.shape == (2, 5, 3, 3)
    for idx in np.ndindex(2, 5):
        np.testing.assert_allclose(R[idx], f(a[idx]), rtol=0, atol=2e-16)
    assert f([0.1]).shape == (1, 3, 3)
    assert f(np.float32(0.2)).dtype == np.float64


@pytest.mark.parametrize("f", FUNCS.values())
def test_composition_adds_angles_and_inverse(f):
    a, b = 0.7, -1.9
    np.testing.assert_allclose(f(a) @ f(b), f(a + b), atol=1e-15)
    np.testing.assert_allclose(f(a).T, f(-a), rtol=0, atol=2e-16)
    np.testing.assert_allclose(f(2 * np.pi), np.eye(3), atol=1e-15)


def test_int_and_list_inputs():
    np.testing.assert_array_equal(rotlab.rz(0), np.eye(3))
    np.testing.assert_array_equal(rotlab.rx([0, 0]), np.stack([np.eye(3)] * 2))


def test_hypothesis_ci_profile_cannot_flake(request):
    """make test / CI run hypothesis derandomized with no example database (root conftest.py),
    so every clone tries the same examples; the thorough profile searches more, afresh."""
    ci, thorough = settings.get_profile("ci"), settings.get_profile("thorough")
    assert ci.derandomize and ci.database is None
    assert thorough.max_examples >= 20 * ci.max_examples and not thorough.derandomize
    chosen = request.config.getoption("hypothesis_profile", None) or os.environ.get("ROTLAB_HYPOTHESIS_PROFILE")
    if chosen is None:  # nothing chosen: the default is the ci profile
        assert settings.default.derandomize and settings.default.database is None
        assert PROP.max_examples == ci.max_examples // 2
