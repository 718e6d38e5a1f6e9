"""Rotation about an arbitrary axis (lecture eqs. 11-15): complete_basis,
axis_angle_to_matrix (Rodrigues), axis_angle_to_matrix_via_basis (eq. 12) and
matrix_to_axis_angle."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import rotlab
from _support import (
    PROP,
    angles,
    max_abs,
    nonzero_vectors,
    random_matrices,
    ref_basic,
    ref_rodrigues,
    rotations,
    unit_vectors,
)


def lecture_s(r):
    """Eq. 13, cases tried in the lecture's order, then eq. 14."""
    ax, ay, az = np.abs(r)
    if ax <= ay and ax <= az:
        s = np.array([0.0, -r[2], r[1]])
    elif ay <= ax and ay <= az:
        s = np.array([-r[2], 0.0, r[0]])
    else:
        s = np.array([-r[1], r[0], 0.0])
    return s / np.linalg.norm(s)


# --- complete_basis (eqs. 11, 13-15) ----------------------------------------------------

@PROP
@given(unit_vectors)
def test_complete_basis_exactly_as_lecture(r):
    M = rotlab.complete_basis(r)
    assert M.shape == (3, 3)
    s = lecture_s(r)
    np.testing.assert_allclose(M[0], r, atol=1e-15)
    np.testing.assert_allclose(M[1], s, atol=1e-15)
    np.testing.assert_allclose(M[2], np.cross(r, s), atol=1e-15)
    # rows are an orthonormal right-handed basis: M is a rotation
    np.testing.assert_allclose(M @ M.T, np.eye(3), atol=1e-15 * 4)  # 4 eps seen over 2e5 directions
    assert np.linalg.det(M) == pytest.approx(1.0, abs=1e-14)


@pytest.mark.parametrize(
    "r, s",
    [
        # |r_x| smallest -> (0, -r_z, r_y)
        ([0.1, 0.6, -0.8], [0.0, 0.8, 0.6]),
        # |r_y| smallest -> (-r_z, 0, r_x)
        ([0.6, 0.1, 0.8], [-0.8, 0.0, 0.6]),
        # |r_z| smallest -> (-r_y, r_x, 0)
        ([0.6, -0.8, 0.1], [0.8, 0.6, 0.0]),
    ],
)
def test_complete_basis_each_case_of_eq13(r, s):
    r = np.array(r) / np.linalg.norm(r)
    s = np.array(s) / np.linalg.norm(s)
    M = rotlab.complete_basis(r)
    np.testing.assert_allclose(M[1], s, atol=1e-15)
    np.testing.assert_allclose(M[2], np.cross(r, s), atol=1e-15)


@pytest.mark.parametrize("r", np.vstack([np.eye(3), -np.eye(3), [[1, 1, 1]] / np.sqrt(3),
                                          [[0, 1, 1]] / np.sqrt(2), [[1, -1, 0]] / np.sqrt(2)]))
def test_complete_basis_ties(r):
    """On ties more than one case of eq. 13 applies; any of them is a valid s."""
    M = rotlab.complete_basis(r)
    ax, ay, az = np.abs(r)
    candidates = []
    if ax <= ay and ax <= az:
        candidates.append([0.0, -r[2], r[1]])
    if ay <= ax and ay <= az:
        candidates.append([-r[2], 0.0, r[0]])
    if az <= ax and az <= ay:
        candidates.append([-r[1], r[0], 0.0])
    candidates = [np.array(c) / np.linalg.norm(c) for c in candidates if np.linalg.norm(c) > 0]
    assert any(np.allclose(M[1], c, atol=1e-15) for c in candidates)
    np.testing.assert_allclose(M[0], r, atol=1e-15)
    np.testing.assert_allclose(M[2], np.cross(M[0], M[1]), atol=1e-15)
    assert np.all(np.isfinite(M))


def test_complete_basis_vectorized():
    rng = np.random.default_rng(0)
    r = rng.standard_normal((4, 5, 3))
    r /= np.linalg.norm(r, axis=-1, keepdims=True)
    M = rotlab.complete_basis(r)
    assert M.shape == (4, 5, 3, 3)
    for idx in np.ndindex(4, 5):
        np.testing.assert_allclose(M[idx], rotlab.complete_basis(r[idx]), rtol=0, atol=2e-16)


def test_complete_basis_rx_is_rotation_about_r():
    """Eq. 12's reading: M takes r to e_x, so M^T Rx(a) M fixes r."""
    r = np.array([2.0, -1.0, 0.5]) / np.linalg.norm([2.0, -1.0, 0.5])
    M = rotlab.complete_basis(r)
    np.testing.assert_allclose(M @ r, [1, 0, 0], atol=1e-15)
    R = M.T @ rotlab.rx(0.9) @ M
    np.testing.assert_allclose(R @ r, r, atol=1e-15)


# --- axis_angle_to_matrix (Rodrigues) --------------------------------------------------

@PROP
@given(nonzero_vectors, angles)
def test_rodrigues_matches_reference(axis, angle):
    R = rotlab.axis_angle_to_matrix(axis, angle)
    np.testing.assert_allclose(R, ref_rodrigues(axis, angle), atol=1e-14)
    assert rotlab.is_rotation(R, atol=1e-13)
    # the axis is fixed, a vector orthogonal to it turns by `angle`
    u = axis / np.linalg.norm(axis)
    np.testing.assert_allclose(R @ u, u, atol=1e-14)


@PROP
@given(nonzero_vectors, angles)
def test_eq12_via_basis_equals_rodrigues(axis, angle):
    R1 = rotlab.axis_angle_to_matrix(axis, angle)
    R2 = rotlab.axis_angle_to_matrix_via_basis(axis, angle)
    np.testing.assert_allclose(R2, R1, atol=1e-14)


@PROP
@given(unit_vectors, angles)
def test_eq12_literally(r, angle):
    M = rotlab.complete_basis(r)
    np.testing.assert_allclose(
        rotlab.axis_angle_to_matrix_via_basis(r, angle), M.T @ ref_basic("x", angle) @ M, atol=1e-15
    )


def test_known_values():
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix([0, 0, 1], 0.3), rotlab.rz(0.3), atol=1e-15)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix([0, 5, 0], 0.3), rotlab.ry(0.3), atol=1e-15)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix([-2, 0, 0], 0.3), rotlab.rx(-0.3), atol=1e-15)
    # 120 degrees about the diagonal cycles the axes x -> y -> z -> x
    P = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]], float)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix([1, 1, 1], 120, degrees=True), P, atol=1e-15)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix_via_basis([1, 1, 1], 2 * np.pi / 3), P, atol=1e-15)


def test_axis_need_not_be_unit():
    a = np.array([0.3, -1.2, 2.0])
    np.testing.assert_allclose(
        rotlab.axis_angle_to_matrix(17 * a, 1.1), rotlab.axis_angle_to_matrix(a, 1.1), atol=1e-15
    )
    np.testing.assert_allclose(
        rotlab.axis_angle_to_matrix_via_basis(1e-3 * a, 1.1), rotlab.axis_angle_to_matrix(a, 1.1), atol=1e-15
    )


def test_vectorized_and_broadcast():
    rng = np.random.default_rng(1)
    axes = rng.standard_normal((6, 3))
    ang = rng.uniform(-3, 3, 6)
    R = rotlab.axis_angle_to_matrix(axes, ang)
    assert R.shape == (6, 3, 3)
    for i in range(6):
        np.testing.assert_allclose(R[i], ref_rodrigues(axes[i], ang[i]), atol=1e-14)
    # one axis, many angles
    R = rotlab.axis_angle_to_matrix([0, 0, 1], ang)
    np.testing.assert_allclose(R, rotlab.rz(ang), atol=1e-15)
    Rb = rotlab.axis_angle_to_matrix_via_basis([0, 0, 1], ang)
    np.testing.assert_allclose(Rb, rotlab.rz(ang), atol=1e-15)
    # many axes, one angle
    assert rotlab.axis_angle_to_matrix(axes, 0.5).shape == (6, 3, 3)
    assert rotlab.axis_angle_to_matrix_via_basis(axes.reshape(2, 3, 3), 0.5).shape == (2, 3, 3, 3)


def test_degrees():
    np.testing.assert_allclose(
        rotlab.axis_angle_to_matrix([1, 2, 3], 80, degrees=True),
        rotlab.axis_angle_to_matrix([1, 2, 3], np.deg2rad(80)),
        atol=1e-15,
    )
    np.testing.assert_allclose(
        rotlab.axis_angle_to_matrix_via_basis([1, 2, 3], 80, degrees=True),
        rotlab.axis_angle_to_matrix([1, 2, 3], np.deg2rad(80)),
        atol=1e-15,
    )


# --- matrix_to_axis_angle ---------------------------------------------------------------

@PROP
@given(rotations)
def test_matrix_to_axis_angle_round_trip(R):
    axis, angle = rotlab.matrix_to_axis_angle(R)
    assert np.shape(axis) == (3,)
    assert np.shape(angle) == ()
    assert 0 <= angle <= np.pi
    assert np.linalg.norm(axis) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix(axis, angle), R, atol=1e-14)


@PROP
@given(unit_vectors, st.floats(1e-3, np.pi - 1e-3))
def test_matrix_to_axis_angle_recovers_axis_and_angle(u, angle):
    axis, a = rotlab.matrix_to_axis_angle(ref_rodrigues(u, angle))
    assert a == pytest.approx(angle, abs=1e-13)
    np.testing.assert_allclose(axis, u, atol=1e-11)
    # negative angle: the axis flips so that the angle stays in [0, pi]
    axis, a = rotlab.matrix_to_axis_angle(ref_rodrigues(u, -angle))
    assert a == pytest.approx(angle, abs=1e-13)
    np.testing.assert_allclose(axis, -u, atol=1e-11)


@pytest.mark.parametrize("angle", [1e-15, 1e-12, 1e-9, 1e-6, 1e-4])
def test_accurate_near_zero(angle):
    """arccos((tr R - 1)/2) loses half the digits here; the angle must stay exact."""
    u = np.array([0.36, 0.48, 0.8])
    axis, a = rotlab.matrix_to_axis_angle(ref_rodrigues(u, angle))
    assert a == pytest.approx(angle, rel=1e-9)
    np.testing.assert_allclose(axis, u, atol=1e-8)


def test_identity_gives_zero_angle_and_unit_axis():
    axis, a = rotlab.matrix_to_axis_angle(np.eye(3))
    assert a == 0.0
    assert np.all(np.isfinite(axis))
    assert np.linalg.norm(axis) == pytest.approx(1.0)


@pytest.mark.parametrize("delta", [0.0, 1e-15, 1e-12, 1e-9, 1e-6])
@pytest.mark.parametrize("u", [[0.36, 0.48, 0.8], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0.6, -0.8, 0], [-1, 1, 1]])
def test_accurate_near_pi(u, delta):
    """Near pi, sin(angle) is tiny: the axis has to come from the symmetric part."""
    u = np.asarray(u, float) / np.linalg.norm(u)
    R = ref_rodrigues(u, np.pi - delta)
    axis, a = rotlab.matrix_to_axis_angle(R)
    assert a <= np.pi
    assert a == pytest.approx(np.pi - delta, abs=1e-14)
    assert abs(abs(axis @ u) - 1) < 1e-14  # at exactly pi, u and -u are both right
    assert max_abs(rotlab.axis_angle_to_matrix(axis, a) - R) < 1e-14


def test_matrix_to_axis_angle_batch():
    R = random_matrices(np.random.default_rng(5), 24).reshape(2, 3, 4, 3, 3)
    axis, angle = rotlab.matrix_to_axis_angle(R)
    assert axis.shape == (2, 3, 4, 3)
    assert angle.shape == (2, 3, 4)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix(axis, angle), R, atol=1e-14)


def test_matrix_to_axis_angle_of_basic_rotation():
    axis, a = rotlab.matrix_to_axis_angle(rotlab.rz(np.deg2rad(80)))
    assert a == pytest.approx(np.deg2rad(80), abs=1e-15)
    np.testing.assert_allclose(axis, [0, 0, 1], atol=1e-15)
    axis, a = rotlab.matrix_to_axis_angle(rotlab.rx(-2.0))
    assert a == pytest.approx(2.0, abs=1e-15)
    np.testing.assert_allclose(axis, [-1, 0, 0], atol=1e-15)


def test_lecture_exercise_80_degrees_about_diagonal():
    """Exercise slide: phi = 80 degrees about n = (1, 1, 1)/sqrt(3)."""
    R = rotlab.axis_angle_to_matrix(np.ones(3) / np.sqrt(3), 80, degrees=True)
    axis, a = rotlab.matrix_to_axis_angle(R)
    assert np.rad2deg(a) == pytest.approx(80)
    np.testing.assert_allclose(axis, np.ones(3) / np.sqrt(3), atol=1e-15)
    # the Euler angles of the exercise rebuild R in every sequence
    for seq in ["xyz", "ZYX", "zxz", "yxz"]:
        ang = rotlab.matrix_to_euler(R, seq)
        np.testing.assert_allclose(rotlab.euler_to_matrix(ang, seq), R, atol=1e-14)
