"""Accuracy: on 10^5 random rotations (seeded), every round trip stays below 1e-13,
including rotations near the identity and near a half turn, where naive formulas
lose half their digits."""

import warnings

import numpy as np
import pytest

import rotlab
from rotlab import Quaternion
from _support import SEQS, max_abs, quat_sign_error, random_unit_quats

N = 100_000
TOL = 1e-13


def _hard_quats(rng, n):
    """Rotations by angles within 1e-12..1e-4 of 0 and of pi."""
    axis = rng.standard_normal((n, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    small = 10.0 ** rng.uniform(-12, -4, n)
    angle = np.concatenate([small[: n // 2], np.pi - small[n // 2:]])
    return np.concatenate([np.cos(angle / 2)[:, None], np.sin(angle / 2)[:, None] * axis], axis=-1)


@pytest.fixture(scope="module")
def quats():
    rng = np.random.default_rng(12345)
    return np.concatenate([random_unit_quats(rng, N), _hard_quats(rng, 10_000)])


@pytest.fixture(scope="module")
def mats(quats):
    return Quaternion(quats).to_matrix()


def test_inputs_are_rotations(mats):
    assert mats.shape == (N + 10_000, 3, 3)
    assert np.all(rotlab.is_rotation(mats, atol=1e-14))


def test_matrix_quaternion_matrix(mats):
    assert max_abs(Quaternion.from_matrix(mats).to_matrix() - mats) < TOL


def test_quaternion_matrix_quaternion(quats, mats):
    assert np.max(quat_sign_error(Quaternion.from_matrix(mats), quats)) < TOL


def test_matrix_axis_angle_matrix(mats):
    axis, angle = rotlab.matrix_to_axis_angle(mats)
    assert max_abs(rotlab.axis_angle_to_matrix(axis, angle) - mats) < TOL
    assert max_abs(rotlab.axis_angle_to_matrix_via_basis(axis, angle) - mats) < TOL


def test_axis_angle_matrix_axis_angle(quats):
    axis, angle = Quaternion(quats).canonical().to_axis_angle()
    a2, ang2 = rotlab.matrix_to_axis_angle(rotlab.axis_angle_to_matrix(axis, angle))
    assert max_abs(ang2 - angle) < TOL
    # compare as quaternions so that axis +-n at exactly pi does not matter
    assert np.max(quat_sign_error(Quaternion.from_axis_angle(a2, ang2), Quaternion.from_axis_angle(axis, angle))) < TOL


def test_quaternion_axis_angle_quaternion(quats):
    axis, angle = Quaternion(quats).to_axis_angle()
    assert max_abs(Quaternion.from_axis_angle(axis, angle).array - quats) < TOL


def test_quaternion_log_exp(quats):
    q = Quaternion(quats)
    assert max_abs(q.log().exp().array - quats) < TOL


def test_rotate_matches_matrix(quats, mats):
    v = np.random.default_rng(1).standard_normal((len(quats), 3))
    assert max_abs(Quaternion(quats).rotate(v) - np.einsum("nij,nj->ni", mats, v)) < 10 * TOL


@pytest.mark.parametrize("seq", SEQS)
def test_matrix_euler_matrix_all_24(seq, mats):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # random rotations are never at gimbal lock
        ang = rotlab.matrix_to_euler(mats, seq)
    assert max_abs(rotlab.euler_to_matrix(ang, seq) - mats) < TOL


@pytest.mark.parametrize("seq", ["xyz", "ZYX", "yxz", "zxz", "XYX"])
def test_quaternion_euler_quaternion(seq, quats):
    ang = Quaternion(quats).to_euler(seq)
    assert np.max(quat_sign_error(Quaternion.from_euler(ang, seq), quats)) < TOL


def test_camera_round_trip(mats):
    h, p, r = np.moveaxis(rotlab.camera_angles(mats), -1, 0)
    assert max_abs(rotlab.camera_matrix(h, p, r) - mats) < TOL


def test_slerp_endpoints_exact(quats):
    q1 = Quaternion(quats)
    q2 = Quaternion(quats[::-1].copy())
    assert max_abs(rotlab.slerp(q1, q2, 0.0).array - quats) < TOL
    assert np.max(quat_sign_error(rotlab.slerp(q1, q2, 1.0), q2)) < TOL
    np.testing.assert_allclose(rotlab.slerp(q1, q2, 0.37).norm(), 1.0, atol=TOL)
