"""Every rotlab conversion cross-checked against scipy.spatial.transform.Rotation on
random inputs (seeded), plus the hard inputs: near 0, near and at pi, gimbal lock.

Mind the two conventions: scipy's quaternions are (x, y, z, w) by default, rotlab's
are (w, x, y, z); both use upper case = intrinsic, lower case = extrinsic Euler axes.
"""

import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

import rotlab
from rotlab import Quaternion
from _support import (
    SEQS,
    angle_wrap,
    from_scipy_quat,
    is_proper_euler,
    quat_sign_error,
    random_unit_quats,
    to_scipy_quat,
)

N = 2000


def _special_quats():
    s = [
        [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, 1, 1, 1], [0, 1, -1, 0],
        [1e-9, 1, 2, 3], [1, 1e-9, -1e-9, 0], [1, 0, 0, 1e-15], [-1, 2, 0.5, -0.1],
        [0.5, 0.5, 0.5, 0.5], [1e-12, 0, 0, 1],
    ]
    s = np.asarray(s, float)
    return s / np.linalg.norm(s, axis=-1, keepdims=True)


@pytest.fixture(scope="module")
def quats():
    q = random_unit_quats(np.random.default_rng(20240601), N)
    return np.concatenate([q, _special_quats()])


@pytest.fixture(scope="module")
def mats(quats):
    return Rotation.from_quat(to_scipy_quat(quats)).as_matrix()


def sp(q):
    """A scipy Rotation from rotlab-order quaternions."""
    return Rotation.from_quat(to_scipy_quat(q))


# --- quaternion order is the first thing to get right ------------------------------------------

def test_quaternion_order_convention():
    q = Quaternion.from_axis_angle([1, 0, 0], 0.5)
    s = Rotation.from_rotvec([0.5, 0, 0]).as_quat()  # (x, y, z, w)
    np.testing.assert_allclose(q.array, [s[3], s[0], s[1], s[2]], atol=1e-16)
    np.testing.assert_allclose(q.array, Rotation.from_rotvec([0.5, 0, 0]).as_quat(scalar_first=True), atol=1e-16)


# --- basic rotations, axis-angle ------------------------------------------------------------------

@pytest.mark.parametrize("axis", "xyz")
def test_basic_rotations(axis):
    a = np.random.default_rng(1).uniform(-2 * np.pi, 2 * np.pi, N)
    f = {"x": rotlab.rx, "y": rotlab.ry, "z": rotlab.rz}[axis]
    np.testing.assert_allclose(f(a), Rotation.from_euler(axis, a[:, None]).as_matrix(), atol=1e-15)


def test_axis_angle_to_matrix():
    rng = np.random.default_rng(2)
    axis = rng.standard_normal((N, 3))
    angle = rng.uniform(-2 * np.pi, 2 * np.pi, N)
    unit = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    ref = Rotation.from_rotvec(unit * angle[:, None]).as_matrix()
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix(axis, angle), ref, atol=1e-14)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix_via_basis(axis, angle), ref, atol=1e-14)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix(axis, np.rad2deg(angle), degrees=True), ref, atol=1e-14)


def test_matrix_to_axis_angle(mats):
    axis, angle = rotlab.matrix_to_axis_angle(mats)
    rotvec = Rotation.from_matrix(mats).as_rotvec()
    ref_angle = np.linalg.norm(rotvec, axis=-1)
    np.testing.assert_allclose(angle, ref_angle, atol=1e-13)
    # the rotation vector agrees except at exactly pi, where +-axis are both right
    ok = ref_angle < np.pi - 1e-6
    np.testing.assert_allclose((axis * angle[:, None])[ok], rotvec[ok], atol=1e-13)
    np.testing.assert_allclose(Rotation.from_rotvec(axis * angle[:, None]).as_matrix(), mats, atol=1e-14)


# --- quaternions ------------------------------------------------------------------------------

def test_quaternion_to_matrix(quats):
    np.testing.assert_allclose(Quaternion(quats).to_matrix(), sp(quats).as_matrix(), atol=1e-15 * 4)


def test_quaternion_from_matrix(mats):
    q = Quaternion.from_matrix(mats)
    ref = from_scipy_quat(Rotation.from_matrix(mats).as_quat())
    assert np.max(quat_sign_error(q, ref)) < 1e-15 * 8
    np.testing.assert_allclose(q.canonical().array, Rotation.from_matrix(mats).as_quat(canonical=True,
                               scalar_first=True), atol=1e-15 * 8)


def test_quaternion_from_axis_angle():
    rng = np.random.default_rng(3)
    axis = rng.standard_normal((N, 3))
    angle = rng.uniform(-2 * np.pi, 2 * np.pi, N)
    unit = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    q = Quaternion.from_axis_angle(axis, angle)
    ref = from_scipy_quat(Rotation.from_rotvec(unit * angle[:, None]).as_quat())
    assert np.max(quat_sign_error(q, ref)) < 1e-15 * 4


def test_quaternion_to_axis_angle(quats):
    axis, angle = Quaternion(quats).canonical().to_axis_angle()
    rotvec = sp(quats).as_rotvec()
    np.testing.assert_allclose(angle, np.linalg.norm(rotvec, axis=-1), atol=1e-14)
    ok = angle < np.pi - 1e-6
    np.testing.assert_allclose((axis * angle[:, None])[ok], rotvec[ok], atol=1e-14)


def test_hamilton_product_is_composition(quats):
    rng = np.random.default_rng(4)
    p = quats[rng.permutation(len(quats))]
    prod = Quaternion(p) * Quaternion(quats)  # p applied after q
    ref = from_scipy_quat((sp(p) * sp(quats)).as_quat())
    assert np.max(quat_sign_error(prod, ref)) < 1e-15 * 8
    np.testing.assert_allclose(prod.to_matrix(), (sp(p) * sp(quats)).as_matrix(), atol=1e-14)


def test_inverse(quats):
    ref = from_scipy_quat(sp(quats).inv().as_quat())
    assert np.max(quat_sign_error(Quaternion(quats).inv(), ref)) < 1e-15 * 4


def test_rotate_vectors(quats):
    v = np.random.default_rng(5).standard_normal((len(quats), 3))
    np.testing.assert_allclose(Quaternion(quats).rotate(v), sp(quats).apply(v), atol=1e-14)
    one = quats[7]
    np.testing.assert_allclose(Quaternion(one).rotate(v), sp(one).apply(v), atol=1e-14)


def test_power_and_log(quats):
    q = Quaternion(quats).canonical()
    rotvec = sp(q.array).as_rotvec()
    np.testing.assert_allclose(2 * q.log().vector, rotvec, atol=1e-14)
    for t in (0.3, -1.7, 2.5):
        ref = from_scipy_quat(Rotation.from_rotvec(t * rotvec).as_quat())
        assert np.max(quat_sign_error(q**t, ref)) < 1e-13


# --- Euler angles, all 24 sequences ---------------------------------------------------------------

@pytest.mark.parametrize("seq", SEQS)
def test_euler_to_matrix(seq):
    ang = np.random.default_rng(6).uniform(-np.pi, np.pi, (N, 3))
    ref = Rotation.from_euler(seq, ang).as_matrix()
    np.testing.assert_allclose(rotlab.euler_to_matrix(ang, seq), ref, atol=1e-15 * 4)
    np.testing.assert_allclose(Quaternion.from_euler(ang, seq).to_matrix(), ref, atol=1e-15 * 4)
    assert np.max(quat_sign_error(Quaternion.from_euler(ang, seq),
                                  from_scipy_quat(Rotation.from_euler(seq, ang).as_quat()))) < 1e-15 * 4
    np.testing.assert_allclose(rotlab.euler_to_matrix(np.rad2deg(ang), seq, degrees=True), ref, atol=1e-14)


@pytest.mark.parametrize("seq", SEQS)
def test_matrix_to_euler(seq, mats):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # the special inputs include locked ones
        ref = Rotation.from_matrix(mats).as_euler(seq)
        got = rotlab.matrix_to_euler(mats, seq)
        got_q = Quaternion.from_matrix(mats).to_euler(seq)
    mid_ok = (np.abs(np.cos(ref[:, 1])) > 1e-6) if not is_proper_euler(seq) else \
        (np.abs(np.sin(ref[:, 1])) > 1e-6)
    assert mid_ok.sum() > N - 10
    # away from gimbal lock the angle triple is unique in these ranges: compare it
    np.testing.assert_allclose(angle_wrap(got - ref)[mid_ok], 0, atol=1e-10)
    np.testing.assert_allclose(angle_wrap(got_q - ref)[mid_ok], 0, atol=1e-10)
    np.testing.assert_allclose(rotlab.euler_to_matrix(got, seq), mats, atol=1e-14)


@pytest.mark.parametrize("seq", SEQS)
def test_gimbal_lock_against_scipy(seq):
    """At gimbal lock compare the rebuilt matrices, not the angle triples."""
    rng = np.random.default_rng(7)
    outer = rng.uniform(-np.pi, np.pi, (20, 2))
    locks = (0.0, np.pi) if is_proper_euler(seq) else (np.pi / 2, -np.pi / 2)
    ang = np.array([[a, m, c] for a, c in outer for m in locks])
    R = Rotation.from_euler(seq, ang).as_matrix()
    with pytest.warns(rotlab.GimbalLockWarning):
        got = rotlab.matrix_to_euler(R, seq)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        ref = Rotation.from_matrix(R).as_euler(seq)
    np.testing.assert_array_equal(got[:, 2], 0.0)
    np.testing.assert_allclose(Rotation.from_euler(seq, got).as_matrix(), R, atol=1e-14)
    np.testing.assert_allclose(rotlab.euler_to_matrix(got, seq), Rotation.from_euler(seq, ref).as_matrix(),
                               atol=1e-12)


def test_camera_matrix_and_angles():
    rng = np.random.default_rng(8)
    h, p, r = rng.uniform(-np.pi, np.pi, N), rng.uniform(-1.5, 1.5, N), rng.uniform(-np.pi, np.pi, N)
    ref = Rotation.from_euler("yxz", np.stack([h, p, r], -1)).as_matrix()
    E = rotlab.camera_matrix(h, p, r)
    np.testing.assert_allclose(E, ref, atol=1e-15 * 4)
    np.testing.assert_allclose(angle_wrap(rotlab.camera_angles(E) - Rotation.from_matrix(E).as_euler("yxz")), 0,
                               atol=1e-10)


# --- from_two_vectors, slerp, nearest_rotation ------------------------------------------------

def test_from_two_vectors_against_align_vectors():
    rng = np.random.default_rng(9)
    s, t = rng.standard_normal((100, 3)), rng.standard_normal((100, 3))
    q = Quaternion.from_two_vectors(s, t)
    for i in range(100):
        ref, _ = Rotation.align_vectors(t[i][None], s[i][None])  # b=s is turned onto a=t
        assert quat_sign_error(q[i], from_scipy_quat(ref.as_quat())) < 1e-12


def test_slerp_against_scipy_slerp(quats):
    rng = np.random.default_rng(10)
    t = np.linspace(0, 1, 7)
    for i in rng.choice(len(quats) - 1, 60, replace=False):
        pair = quats[i:i + 2]
        ref = from_scipy_quat(Slerp([0, 1], sp(pair))(t).as_quat())
        got = rotlab.slerp(Quaternion(pair[0]), Quaternion(pair[1]), t)
        assert np.max(quat_sign_error(got, ref)) < 1e-13


def test_slerp_batch_against_scipy_power(quats):
    """Batched pairs: scipy's q1 (q1^-1 q2)^t, the lecture's eq. 40, with the shortest path."""
    q1 = quats
    q2 = quats[np.random.default_rng(11).permutation(len(quats))]
    for t in (0.0, 0.25, 0.5, 0.9, 1.0):
        rel = sp(q1).inv() * sp(q2)
        ref = sp(q1) * Rotation.from_rotvec(t * rel.as_rotvec())
        got = rotlab.slerp(Quaternion(q1), Quaternion(q2), t)
        np.testing.assert_allclose(Quaternion(got.array).to_matrix(), ref.as_matrix(), atol=1e-13)


def test_random_rotation_is_a_scipy_rotation_too():
    R = rotlab.random_rotation(500, rng=np.random.default_rng(12))
    np.testing.assert_allclose(Rotation.from_matrix(R).as_matrix(), R, atol=1e-15 * 4)
