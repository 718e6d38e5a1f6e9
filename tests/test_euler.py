"""Euler angles for all 24 sequences and the lecture's camera convention (eqs. 6-10):
euler_to_matrix, matrix_to_euler, gimbal lock, camera_matrix, camera_angles."""

import contextlib
import inspect
import warnings

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

import rotlab
from _support import (
    LOWER_SEQS,
    PROP,
    PROP_FEW,
    SEQS,
    angle_wrap,
    angles,
    assert_same_euler,
    is_proper_euler,
    max_abs,
    random_matrices,
    ref_basic,
    ref_euler,
    rotations,
    unit_quats,
)


def lock_values(seq):
    """Middle angles at which the sequence is in gimbal lock."""
    return (0.0, np.pi) if is_proper_euler(seq) else (np.pi / 2, -np.pi / 2)


def middle_range(seq):
    return (0.0, np.pi) if is_proper_euler(seq) else (-np.pi / 2, np.pi / 2)


@contextlib.contextmanager
def no_warnings():
    """A context in which any warning is an error."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


@st.composite
def regular_angles(draw, seq):
    """Angles in rotlab's output ranges, away from gimbal lock."""
    lo, hi = middle_range(seq)
    a = draw(st.floats(-np.pi + 1e-9, np.pi))
    b = draw(st.floats(lo + 1e-3, hi - 1e-3))
    c = draw(st.floats(-np.pi + 1e-9, np.pi))
    return np.array([a, b, c])


# --- euler_to_matrix --------------------------------------------------------------------------

def test_conventions_stated_in_issue():
    a, b, c = 0.3, -0.8, 1.7
    np.testing.assert_allclose(rotlab.euler_to_matrix([a, b, c], "XYZ"),
                               rotlab.rx(a) @ rotlab.ry(b) @ rotlab.rz(c), atol=1e-15)
    np.testing.assert_allclose(rotlab.euler_to_matrix([a, b, c], "xyz"),
                               rotlab.rz(c) @ rotlab.ry(b) @ rotlab.rx(a), atol=1e-15)
    # intrinsic XYZ (a, b, c) = extrinsic zyx (c, b, a)
    np.testing.assert_allclose(rotlab.euler_to_matrix([a, b, c], "XYZ"),
                               rotlab.euler_to_matrix([c, b, a], "zyx"), atol=1e-15)
    assert not np.allclose(rotlab.euler_to_matrix([a, b, c], "XYZ"), rotlab.euler_to_matrix([a, b, c], "xyz"))


@pytest.mark.parametrize("seq", SEQS)
@PROP_FEW
@given(a=angles, b=angles, c=angles)
def test_euler_to_matrix_all_24(seq, a, b, c):
    R = rotlab.euler_to_matrix([a, b, c], seq)
    assert R.shape == (3, 3)
    np.testing.assert_allclose(R, ref_euler((a, b, c), seq), atol=1e-15 * 4)
    # intrinsic = extrinsic with reversed axes and angles
    other = seq[::-1].swapcase()
    np.testing.assert_allclose(R, rotlab.euler_to_matrix([c, b, a], other), atol=1e-15 * 4)


def test_extrinsic_applies_first_angle_first():
    """Extrinsic 'xyz': rotate about fixed x first; a vector on x is untouched by Rx."""
    e = np.eye(3)
    R = rotlab.euler_to_matrix([np.pi / 2, 0, np.pi / 2], "xyz")  # Rz(90) Rx(90)
    np.testing.assert_allclose(R @ e[1], rotlab.rz(np.pi / 2) @ e[2], atol=1e-15)
    np.testing.assert_allclose(R @ e[1], e[2], atol=1e-15)
    np.testing.assert_allclose(R @ e[0], e[1], atol=1e-15)


def test_intrinsic_turns_about_moving_axes():
    """Intrinsic 'ZY': the second turn is about the body's (already turned) y axis."""
    a, b = 0.7, 0.4
    R = rotlab.euler_to_matrix([a, b, 0.0], "ZYX")
    moved_y = rotlab.rz(a) @ [0, 1, 0]
    np.testing.assert_allclose(R, rotlab.axis_angle_to_matrix(moved_y, b) @ rotlab.rz(a), atol=1e-15)


def test_euler_to_matrix_degrees_and_batch():
    ang = np.array([[10.0, 20.0, 30.0], [-170.0, 89.0, 45.0]])
    for seq in ("xyz", "ZXZ"):
        R = rotlab.euler_to_matrix(ang, seq, degrees=True)
        assert R.shape == (2, 3, 3)
        np.testing.assert_allclose(R, rotlab.euler_to_matrix(np.deg2rad(ang), seq), atol=1e-15)
        for i in range(2):
            np.testing.assert_allclose(R[i], ref_euler(np.deg2rad(ang[i]), seq), atol=1e-15 * 4)
    assert rotlab.euler_to_matrix(np.zeros((4, 5, 3)), "yzy").shape == (4, 5, 3, 3)


# --- matrix_to_euler ----------------------------------------------------------------------------

@pytest.mark.parametrize("seq", SEQS)
@PROP_FEW
@given(R=rotations)
def test_matrix_to_euler_rebuilds_R_all_24(seq, R):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rotlab.GimbalLockWarning)  # special inputs may lock
        ang = rotlab.matrix_to_euler(R, seq)
    assert ang.shape == (3,)
    np.testing.assert_allclose(rotlab.euler_to_matrix(ang, seq), R, atol=1e-14)
    lo, hi = middle_range(seq)
    assert lo - 1e-15 <= ang[1] <= hi + 1e-15
    assert np.all(np.abs(ang[[0, 2]]) <= np.pi)


@pytest.mark.parametrize("seq", SEQS)
@PROP_FEW
@given(data=st.data())
def test_matrix_to_euler_recovers_angles_all_24(seq, data):
    ang = data.draw(regular_angles(seq))
    with no_warnings():
        got = rotlab.matrix_to_euler(ref_euler(ang, seq), seq)
    np.testing.assert_allclose(angle_wrap(got - ang), 0, atol=1e-10)


def test_matrix_to_euler_degrees_and_batch():
    R = random_matrices(np.random.default_rng(0), 12).reshape(3, 4, 3, 3)
    for seq in ("zyx", "XZX"):
        ang = rotlab.matrix_to_euler(R, seq)
        assert ang.shape == (3, 4, 3)
        np.testing.assert_allclose(rotlab.euler_to_matrix(ang, seq), R, atol=1e-14)
        np.testing.assert_allclose(rotlab.matrix_to_euler(R, seq, degrees=True), np.rad2deg(ang), atol=1e-12)
        for idx in np.ndindex(3, 4):
            np.testing.assert_allclose(rotlab.matrix_to_euler(R[idx], seq), ang[idx], atol=1e-15)


def test_no_warning_away_from_gimbal_lock():
    R = random_matrices(np.random.default_rng(1), 200)
    for seq in SEQS:
        with no_warnings():
            rotlab.matrix_to_euler(R, seq)


# --- gimbal lock ------------------------------------------------------------------------------

def test_gimbal_lock_warning_is_a_user_warning():
    assert issubclass(rotlab.GimbalLockWarning, UserWarning)


@pytest.mark.parametrize("seq", SEQS)
@pytest.mark.parametrize("which", [0, 1])
@pytest.mark.parametrize("outer", [(0.3, 1.1), (-2.0, 0.4), (3.0, -3.0), (0.0, 0.0)])
def test_gimbal_lock_all_24(seq, which, outer):
    mid = lock_values(seq)[which]
    R = ref_euler((outer[0], mid, outer[1]), seq)
    with pytest.warns(rotlab.GimbalLockWarning):
        ang = rotlab.matrix_to_euler(R, seq)
    assert ang[2] == 0.0  # the third angle is set to 0
    assert np.all(np.isfinite(ang))
    # compare the rebuilt matrices, not the angle triples: they are not unique here
    assert max_abs(rotlab.euler_to_matrix(ang, seq) - R) < 1e-14
    assert abs(angle_wrap(ang[1] - mid)) < 1e-7


@pytest.mark.parametrize("seq", ["xyz", "ZYX", "zxz", "YXY"])
def test_gimbal_lock_degrees(seq):
    mid = np.rad2deg(lock_values(seq)[0])
    R = rotlab.euler_to_matrix([30.0, mid, 50.0], seq, degrees=True)
    with pytest.warns(rotlab.GimbalLockWarning):
        ang = rotlab.matrix_to_euler(R, seq, degrees=True)
    assert ang[2] == 0.0
    np.testing.assert_allclose(rotlab.euler_to_matrix(ang, seq, degrees=True), R, atol=1e-14)


def test_gimbal_lock_in_a_batch_warns_and_leaves_others_alone():
    seq = "XYZ"
    ang = np.array([[0.1, 0.2, 0.3], [0.5, np.pi / 2, 0.7], [-1.0, -0.4, 2.0], [1.0, -np.pi / 2, 2.0]])
    R = rotlab.euler_to_matrix(ang, seq)
    with pytest.warns(rotlab.GimbalLockWarning):
        got = rotlab.matrix_to_euler(R, seq)
    np.testing.assert_allclose(got[[0, 2]], ang[[0, 2]], atol=1e-13)
    assert got[1, 2] == 0.0 and got[3, 2] == 0.0
    np.testing.assert_allclose(rotlab.euler_to_matrix(got, seq), R, atol=1e-14)


@pytest.mark.parametrize("seq", ["xyz", "XYZ", "zxz", "ZXZ", "yxz", "YZY"])
@pytest.mark.parametrize("delta", [1e-5, 1e-8, 1e-10, 1e-12])
def test_near_gimbal_lock_still_rebuilds_R(seq, delta):
    """Close to the lock but not at it, whatever the angles are they must rebuild R."""
    for mid in lock_values(seq):
        for d in (delta, -delta):
            m = mid + d
            if is_proper_euler(seq) and not (0 <= m <= np.pi):
                continue
            R = ref_euler((0.8, m, -2.1), seq)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", rotlab.GimbalLockWarning)
                ang = rotlab.matrix_to_euler(R, seq)
            assert max_abs(rotlab.euler_to_matrix(ang, seq) - R) < 1e-13, (mid, d)


# --- camera convention (eqs. 6-10) ----------------------------------------------------------------

def eq7(h, p, r):
    """E(h, p, r) of eq. 7, typed in from the slide."""
    ch, sh, cp, sp, cr, sr = np.cos(h), np.sin(h), np.cos(p), np.sin(p), np.cos(r), np.sin(r)
    return np.array(
        [
            [cr * ch - sr * sp * sh, -sr * cp, cr * sh + sr * sp * ch],
            [sr * ch + cr * sp * sh, cr * cp, sr * sh - cr * sp * ch],
            [-cp * sh, sp, cp * ch],
        ]
    )


@PROP
@given(h=angles, p=angles, r=angles)
def test_camera_matrix_is_eq7(h, p, r):
    E = rotlab.camera_matrix(h, p, r)
    assert E.shape == (3, 3)
    np.testing.assert_allclose(E, eq7(h, p, r), atol=1e-15 * 4)
    np.testing.assert_allclose(E, ref_basic("z", r) @ ref_basic("x", p) @ ref_basic("y", h), atol=1e-15 * 4)
    np.testing.assert_allclose(E, rotlab.euler_to_matrix([h, p, r], "yxz"), atol=1e-15 * 4)


def test_camera_matrix_meaning():
    """h shakes the head about y, p nods about x, r rolls about the viewing direction -z."""
    view = np.array([0.0, 0.0, -1.0])
    np.testing.assert_allclose(rotlab.camera_matrix(0.4, 0, 0), rotlab.ry(0.4), atol=2e-16)
    np.testing.assert_allclose(rotlab.camera_matrix(0, 0.4, 0), rotlab.rx(0.4), atol=2e-16)
    np.testing.assert_allclose(rotlab.camera_matrix(0, 0, 0.4) @ view, view, atol=1e-15)
    np.testing.assert_allclose(rotlab.camera_matrix(90, 0, 0, degrees=True) @ view, [-1, 0, 0], atol=1e-15)


def test_camera_matrix_broadcast_and_degrees():
    h = np.linspace(-1, 1, 5)
    E = rotlab.camera_matrix(h, 0.2, -0.3)
    assert E.shape == (5, 3, 3)
    for i in range(5):
        np.testing.assert_allclose(E[i], eq7(h[i], 0.2, -0.3), atol=1e-15 * 4)
    np.testing.assert_allclose(rotlab.camera_matrix(30, 40, 50, degrees=True),
                               eq7(*np.deg2rad([30, 40, 50])), atol=1e-15 * 4)


@PROP
@given(h=st.floats(-np.pi + 1e-9, np.pi), p=st.floats(-np.pi / 2 + 1e-3, np.pi / 2 - 1e-3),
       r=st.floats(-np.pi + 1e-9, np.pi))
def test_camera_angles_eqs_8_to_10(h, p, r):
    R = eq7(h, p, r)
    with no_warnings():
        got = rotlab.camera_angles(R)
    assert got.shape == (3,)
    np.testing.assert_allclose(angle_wrap(got - [h, p, r]), 0, atol=1e-10)
    # eqs. 8-10 as written on the slide (1-based indices)
    lit = [np.arctan2(-R[2, 0], R[2, 2]), np.arcsin(R[2, 1]), np.arctan2(-R[0, 1], R[1, 1])]
    np.testing.assert_allclose(angle_wrap(got - lit), 0, atol=1e-7)
    np.testing.assert_allclose(got, rotlab.matrix_to_euler(R, "yxz"), atol=1e-15)


@PROP
@given(rotations)
def test_camera_angles_p_in_range_and_rebuilds(R):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rotlab.GimbalLockWarning)
        h, p, r = rotlab.camera_angles(R)
    assert -np.pi / 2 <= p <= np.pi / 2
    np.testing.assert_allclose(rotlab.camera_matrix(h, p, r), R, atol=1e-14)


@pytest.mark.parametrize("p", [np.pi / 2, -np.pi / 2])
def test_camera_angles_gimbal_lock(p):
    R = eq7(0.6, p, -0.9)
    with pytest.warns(rotlab.GimbalLockWarning):
        h, pp, r = rotlab.camera_angles(R)
    assert r == 0.0
    assert pp == pytest.approx(p, abs=1e-7)
    assert max_abs(rotlab.camera_matrix(h, pp, r) - R) < 1e-14


def test_camera_angles_degrees_and_batch():
    ang = np.array([[10.0, 20.0, 30.0], [-120.0, -60.0, 170.0]])
    R = rotlab.camera_matrix(ang[:, 0], ang[:, 1], ang[:, 2], degrees=True)
    got = rotlab.camera_angles(R, degrees=True)
    assert got.shape == (2, 3)
    np.testing.assert_allclose(got, ang, atol=1e-10)


def test_arcsin_ambiguity_of_the_slide():
    """p outside [-pi/2, pi/2] cannot be recovered, but the same R comes back."""
    R = eq7(0.3, 2.0, 0.5)
    h, p, r = rotlab.camera_angles(R)
    assert p == pytest.approx(np.pi - 2.0)
    np.testing.assert_allclose(rotlab.camera_matrix(h, p, r), R, atol=1e-14)


@pytest.mark.parametrize("seq", LOWER_SEQS)
def test_sequence_constants(seq):
    allseq = set(rotlab.CLASSIC_SEQUENCES) | set(rotlab.TAIT_BRYAN_SEQUENCES)
    assert seq in allseq
    assert len(allseq) == 12
    assert (seq in rotlab.CLASSIC_SEQUENCES) == is_proper_euler(seq)


# --- round trips through every representation, all 24 sequences ----------------------------------

@pytest.mark.parametrize("seq", SEQS)
@PROP_FEW
@given(q=unit_quats)
@example(q=np.array([0.75, 0.75, 1e-5, 0.0]) / np.linalg.norm([0.75, 0.75, 1e-5, 0.0]))  # issue 8's failure
@example(q=np.array([1e-6, 0.8969286222171227, 1e-6, 0.8969286222171227])
         / np.linalg.norm([1e-6, 0.8969286222171227, 1e-6, 0.8969286222171227]))  # found by a thorough run
def test_round_trip_quaternion_euler_matrix_axis_angle(seq, q):
    """q -> Euler -> matrix -> axis-angle -> q, and q -> Euler -> q, for every sequence."""
    Q = rotlab.Quaternion(q)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rotlab.GimbalLockWarning)  # special inputs may lock
        ang = Q.to_euler(seq)
        via_matrix = rotlab.matrix_to_euler(Q.to_matrix(), seq)
    # Near gimbal lock the outer angles are ill-conditioned (issue 8: q = (0.75, 0.75, 1e-5, 0)
    # normalized, YXZ, differed by 1.2e-11 at 1/cos(b) = 7.5e4): the rotations must agree, the
    # outer angles to a tolerance scaled by 1/cos(b) (1/sin(b) for classic sequences).
    assert_same_euler(ang, via_matrix, seq, atol=1e-14)
    assert rotlab.Quaternion.from_euler(ang, seq).same_rotation(Q, atol=1e-14)
    R = rotlab.euler_to_matrix(ang, seq)
    axis, angle = rotlab.matrix_to_axis_angle(R)
    assert rotlab.Quaternion.from_axis_angle(axis, angle).same_rotation(Q, atol=1e-14)
    assert rotlab.Quaternion.from_matrix(R).same_rotation(Q, atol=1e-14)


def test_euler_tolerance_follows_conditioning():
    """The check used above: outer angles may differ by eps / cos(b) near lock, not far from it."""
    q = np.array([0.75, 0.75, 1e-5, 0.0]) / np.linalg.norm([0.75, 0.75, 1e-5, 0.0])
    Q = rotlab.Quaternion(q)
    a, b = Q.to_euler("YXZ"), rotlab.matrix_to_euler(Q.to_matrix(), "YXZ")
    assert 1e-12 < np.max(np.abs(angle_wrap(a - b))) < 1e-10  # the old fixed 1e-12 failed here
    assert_same_euler(a, b, "YXZ")
    regular = np.array([0.3, 0.4, 0.5])
    for seq in ("xyz", "ZXZ"):
        assert_same_euler(regular, regular + [0, 0, 1e-15], seq)
        with pytest.raises(AssertionError):
            assert_same_euler(regular, regular + [0, 0, 1e-12], seq)  # far from lock: 1e-12 is an error
        with pytest.raises(AssertionError):
            assert_same_euler(regular, regular + [0, 1e-12, 0], seq)


def test_gimbal_lock_warning_points_at_the_callers_line():
    """The warning names the line that called rotlab (Quaternion.to_euler named a frame above it)."""
    R = rotlab.euler_to_matrix([30, 90, 50], "xyz", degrees=True)
    Q = rotlab.Quaternion.from_matrix(R)
    with pytest.warns(rotlab.GimbalLockWarning) as record:
        line = inspect.currentframe().f_lineno + 1
        rotlab.matrix_to_euler(R, "xyz")
        rotlab.camera_angles(rotlab.camera_matrix(0.1, np.pi / 2, 0))
        Q.to_euler("xyz")
    assert [(w.filename, w.lineno) for w in record] == [(__file__, line + k) for k in range(3)]
