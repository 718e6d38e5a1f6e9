"""O(n), SO(n) (lecture eqs. 1-2): is_orthogonal, is_rotation, nearest_rotation,
random_rotation, and the group axioms of SO(3) as property tests."""

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given
from hypothesis import strategies as st

import rotlab
from _support import PROP, max_abs, random_matrices, rotations


def _random_orthogonal(rng, n):
    Q, Rr = np.linalg.qr(rng.standard_normal((n, n)))
    return Q * np.sign(np.diag(Rr))


# --- is_orthogonal / is_rotation -------------------------------------------------------

@pytest.mark.parametrize("n", [1, 2, 3, 4, 6])
def test_is_orthogonal_and_is_rotation_any_size(n):
    rng = np.random.default_rng(n)
    Q = _random_orthogonal(rng, n)
    if np.linalg.det(Q) < 0:
        Q[:, 0] *= -1
    assert rotlab.is_orthogonal(Q)
    assert rotlab.is_rotation(Q)
    F = Q.copy()
    F[:, 0] *= -1  # det -1: still orthogonal, no longer a rotation
    assert rotlab.is_orthogonal(F)
    assert not rotlab.is_rotation(F)
    assert not rotlab.is_orthogonal(2 * Q)
    assert not rotlab.is_rotation(2 * Q)


def test_eq1_eq2_examples():
    assert rotlab.is_rotation(np.eye(3))
    assert rotlab.is_orthogonal(np.diag([1.0, 1.0, -1.0]))
    assert not rotlab.is_rotation(np.diag([1.0, 1.0, -1.0]))
    assert not rotlab.is_rotation(-np.eye(3))  # det(-I_3) = -1
    assert rotlab.is_rotation(-np.eye(2))  # det(-I_2) = +1: rotation by pi
    shear = np.array([[1.0, 0.5, 0], [0, 1, 0], [0, 0, 1]])  # det 1 but not orthogonal
    assert not rotlab.is_orthogonal(shear)
    assert not rotlab.is_rotation(shear)
    # A A^T = I and A^T A = I are both required in eq. 1; det 1 with scaling is not enough
    assert not rotlab.is_rotation(np.diag([2.0, 0.5, 1.0]))


def test_results_are_bools_and_batch_shapes():
    assert isinstance(rotlab.is_rotation(np.eye(3)), (bool, np.bool_))
    assert isinstance(rotlab.is_orthogonal(np.eye(3)), (bool, np.bool_))
    stack = np.stack([np.eye(3), -np.eye(3), np.diag([1.0, 2, 1]), rotlab.rx(0.3)])
    np.testing.assert_array_equal(rotlab.is_rotation(stack), [True, False, False, True])
    np.testing.assert_array_equal(rotlab.is_orthogonal(stack), [True, True, False, True])
    big = random_matrices(np.random.default_rng(0), 12).reshape(3, 4, 3, 3)
    out = rotlab.is_rotation(big)
    assert np.shape(out) == (3, 4)
    assert np.all(out)


def test_atol_is_respected():
    R = rotlab.rz(0.4) + 1e-6
    assert not rotlab.is_orthogonal(R)
    assert not rotlab.is_rotation(R)
    assert rotlab.is_orthogonal(R, atol=1e-4)
    assert rotlab.is_rotation(R, atol=1e-4)


# --- nearest_rotation ---------------------------------------------------------------------

def test_nearest_rotation_of_rotation_is_itself():
    R = random_matrices(np.random.default_rng(1), 50)
    np.testing.assert_allclose(rotlab.nearest_rotation(R), R, atol=1e-14)


def test_nearest_rotation_polar_factor():
    """A = R S with S symmetric positive definite: the nearest rotation is R."""
    rng = np.random.default_rng(2)
    R = random_matrices(rng, 20)
    B = rng.standard_normal((20, 3, 3))
    S = B @ np.swapaxes(B, -1, -2) + 0.5 * np.eye(3)
    A = R @ S
    N = rotlab.nearest_rotation(A)
    np.testing.assert_allclose(N, R, atol=1e-12)
    for a, n in zip(A, N):  # cross-check with scipy's polar decomposition
        U, _ = scipy.linalg.polar(a)
        np.testing.assert_allclose(n, U, atol=1e-12)


def test_nearest_rotation_is_a_rotation_and_closest():
    rng = np.random.default_rng(3)
    A = rng.standard_normal((200, 3, 3))  # about half have det < 0
    assert np.any(np.linalg.det(A) < 0)
    N = rotlab.nearest_rotation(A)
    assert N.shape == (200, 3, 3)
    assert np.all(rotlab.is_rotation(N))
    d_best = np.linalg.norm(A - N, axis=(-2, -1))
    others = random_matrices(rng, 500)
    for a, d in zip(A[:20], d_best[:20]):
        d_other = np.linalg.norm(a - others, axis=(-2, -1))
        assert d <= d_other.min() + 1e-12
        # a small perturbation of the answer inside SO(3) is never closer
        for axis in np.eye(3):
            for eps in (1e-4, -1e-4):
                Np = rotlab.axis_angle_to_matrix(axis, eps) @ rotlab.nearest_rotation(a)
                assert np.linalg.norm(a - Np) >= d - 1e-12


def test_nearest_rotation_of_reflection_has_det_plus_one():
    N = rotlab.nearest_rotation(np.diag([1.0, 1.0, -1.0]))
    assert rotlab.is_rotation(N)
    assert np.linalg.det(N) == pytest.approx(1.0)


def test_nearest_rotation_single_and_batch_shape():
    assert rotlab.nearest_rotation(np.eye(3)).shape == (3, 3)
    assert rotlab.nearest_rotation(np.ones((2, 5, 3, 3)) + np.eye(3)).shape == (2, 5, 3, 3)


def test_nearest_rotation_matrix_lerp_midpoint():
    """The normalised eq. 39 midpoint of R and R' is a rotation again."""
    M = 0.5 * rotlab.rx(1.0) + 0.5 * rotlab.ry(1.0)
    assert not rotlab.is_rotation(M)
    assert rotlab.is_rotation(rotlab.nearest_rotation(M))


# --- random_rotation --------------------------------------------------------------------

def test_random_rotation_shapes_and_membership():
    R1 = rotlab.random_rotation(rng=np.random.default_rng(0))
    assert R1.shape == (3, 3)
    assert rotlab.is_rotation(R1)
    R = rotlab.random_rotation(7, rng=np.random.default_rng(0))
    assert R.shape == (7, 3, 3)
    assert np.all(rotlab.is_rotation(R, atol=1e-13))
    assert rotlab.random_rotation((2, 3), rng=np.random.default_rng(0)).shape == (2, 3, 3, 3)


def test_random_rotation_is_reproducible_with_seeded_generator():
    a = rotlab.random_rotation(5, rng=np.random.default_rng(42))
    b = rotlab.random_rotation(5, rng=np.random.default_rng(42))
    c = rotlab.random_rotation(5, rng=np.random.default_rng(43))
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)


def test_random_rotation_is_uniform():
    """Haar measure: E[R] = 0, R e_z uniform on the sphere (z uniform on [-1, 1]),
    and the rotation angle has CDF (theta - sin theta) / pi."""
    import scipy.stats  # here: about 1 s to import, for this test alone

    R = rotlab.random_rotation(20000, rng=np.random.default_rng(7))
    assert max_abs(R.mean(axis=0)) < 0.02
    z = R[:, 2, 2]
    assert scipy.stats.kstest(z, scipy.stats.uniform(-1, 2).cdf).pvalue > 1e-3
    theta = np.arccos(np.clip((np.trace(R, axis1=1, axis2=2) - 1) / 2, -1, 1))
    cdf = lambda t: (t - np.sin(t)) / np.pi  # noqa: E731
    assert scipy.stats.kstest(theta, cdf).pvalue > 1e-3
    # and it is not just uniform in Euler angles: angles near 0 are rare
    assert np.mean(theta < 0.5) < 0.02


# --- group axioms (property tests) -----------------------------------------------------
# SO(3) with matrix multiplication, checked through rotlab's own predicates and through
# the quaternion map q -> R, which must be a group homomorphism onto SO(3).

@PROP
@given(rotations, rotations)
def test_closure(A, B):
    assert rotlab.is_rotation(A @ B)
    assert rotlab.is_rotation(np.stack([A @ B, B @ A, A @ A])).all()
    qa, qb = rotlab.Quaternion.from_matrix(A), rotlab.Quaternion.from_matrix(B)
    assert rotlab.is_rotation((qa * qb).to_matrix(), atol=1e-13)


@PROP
@given(rotations, rotations, rotations)
def test_associativity_and_homomorphism(A, B, C):
    qa, qb, qc = (rotlab.Quaternion.from_matrix(M) for M in (A, B, C))
    np.testing.assert_allclose((qa * qb).to_matrix(), A @ B, atol=1e-14)
    np.testing.assert_allclose(((qa * qb) * qc).to_matrix(), (A @ B) @ C, atol=1e-14)
    np.testing.assert_allclose((qa * (qb * qc)).to_matrix(), A @ (B @ C), atol=1e-14)
    np.testing.assert_allclose((qa * qb * qc).array, (qa * (qb * qc)).array, atol=1e-15 * 8)


@PROP
@given(rotations)
def test_identity_and_inverse(A):
    e = rotlab.Quaternion.identity()
    np.testing.assert_array_equal(e.to_matrix(), np.eye(3))
    assert rotlab.is_rotation(np.eye(3))
    qa = rotlab.Quaternion.from_matrix(A)
    np.testing.assert_allclose((e * qa).to_matrix(), A, atol=1e-15 * 4)
    # the inverse is the transpose, and it is in the group
    assert rotlab.is_rotation(A.T)
    np.testing.assert_allclose(qa.inv().to_matrix(), A.T, atol=1e-15 * 4)
    np.testing.assert_allclose((qa * qa.inv()).to_matrix(), np.eye(3), atol=1e-15 * 4)
    axis, angle = rotlab.matrix_to_axis_angle(A)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix(axis, -angle), A.T, atol=1e-14)


@PROP
@given(rotations, rotations)
def test_products_stay_fixed_points_of_nearest_rotation(A, B):
    np.testing.assert_allclose(rotlab.nearest_rotation(A @ B), A @ B, atol=1e-14)


def test_so3_is_not_commutative():
    A, B = rotlab.rx(0.5), rotlab.ry(0.7)
    assert not np.allclose(A @ B, B @ A)


@PROP
@given(rotations, st.floats(1e-4, 1e-1))
def test_is_rotation_detects_perturbation(A, eps):
    P = A.copy()
    P[0, 0] += eps
    assert not rotlab.is_rotation(P)
    assert rotlab.is_rotation(rotlab.nearest_rotation(P))
