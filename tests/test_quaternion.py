"""The Quaternion value type (lecture eqs. 16-38): the units, the Hamilton product,
conjugate / norm / inverse, every rule of the "Quaternions - Rules" slide, rotation of
vectors, the double cover, and the constructors and conversions."""

import warnings

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

import rotlab
from rotlab import Quaternion
from rotlab import _quaternion_kernels as _k
from _support import (
    PROP,
    any_quats,
    max_abs,
    nonzero_quats,
    nonzero_vectors,
    qarr,
    quat_sign_error,
    random_matrices,
    ref_hamilton,
    ref_quat_to_matrix,
    ref_rodrigues,
    rotations,
    unit_quats,
    unit_vectors,
    vectors,
)

ONE = Quaternion(1, 0, 0, 0)
I = Quaternion(0, 1, 0, 0)
J = Quaternion(0, 0, 1, 0)
K = Quaternion(0, 0, 0, 1)
scalars = st.one_of(st.just(0.0), st.floats(1e-3, 5), st.floats(-5, -1e-3))


def close(a, b, atol=1e-12):
    np.testing.assert_allclose(qarr(a), qarr(b), atol=atol, rtol=0)


# --- construction and components -------------------------------------------------------

def test_construction_and_components():
    q = Quaternion(1.0, 2.0, 3.0, 4.0)
    np.testing.assert_array_equal(q.array, [1, 2, 3, 4])
    assert (q.w, q.x, q.y, q.z) == (1.0, 2.0, 3.0, 4.0)
    assert q.scalar == 1.0
    np.testing.assert_array_equal(q.vector, [2, 3, 4])
    q2 = Quaternion(np.array([1.0, 2.0, 3.0, 4.0]))
    np.testing.assert_array_equal(q2.array, q.array)
    q3 = Quaternion([1, 2, 3, 4])  # ints and lists are fine
    assert q3.array.dtype == np.float64
    np.testing.assert_array_equal(q3.array, q.array)


def test_batch_construction_components_len_index_iter():
    arr = np.arange(24, dtype=float).reshape(6, 4)
    q = Quaternion(arr)
    assert q.array.shape == (6, 4)
    np.testing.assert_array_equal(q.w, arr[:, 0])
    np.testing.assert_array_equal(q.vector, arr[:, 1:])
    assert len(q) == 6
    np.testing.assert_array_equal(q[2].array, arr[2])
    assert isinstance(q[2], Quaternion)
    np.testing.assert_array_equal(q[1:3].array, arr[1:3])
    items = list(q)
    assert len(items) == 6
    assert all(isinstance(p, Quaternion) for p in items)
    np.testing.assert_array_equal(np.stack([p.array for p in items]), arr)
    # four broadcastable arrays
    q4 = Quaternion(arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 3])
    np.testing.assert_array_equal(q4.array, arr)


def test_repr_names_the_order():
    q = Quaternion.from_axis_angle([1, 0, 0], np.pi / 2)
    assert repr(q) == "Quaternion(w=0.7071, x=0.7071, y=0, z=0)"
    r = repr(Quaternion(1, 2, 3, 4))
    assert r.index("w=") < r.index("x=") < r.index("y=") < r.index("z=")
    batch = repr(Quaternion.random(3, rng=np.random.default_rng(0)))
    assert "w" in batch and "Quaternion" in batch


def test_immutable():
    q = Quaternion(1.0, 2.0, 3.0, 4.0)
    with pytest.raises((AttributeError, TypeError)):
        q.w = 5.0
    with pytest.raises(ValueError):
        q.array[0] = 5.0
    assert q.w == 1.0
    src = np.array([1.0, 0.0, 0.0, 0.0])
    p = Quaternion(src)
    src[0] = 7.0  # changing the source afterwards must not change the value
    assert p.w == 1.0
    # operators return new objects and leave operands alone
    a = Quaternion(1.0, 2.0, 3.0, 4.0)
    _ = a * a, a + a, -a, a.conj(), a.normalized(), a.inv(), 2 * a
    np.testing.assert_array_equal(a.array, [1, 2, 3, 4])


def _copies(q):
    import copy
    import pickle

    return {"copy.copy": copy.copy(q), "copy.deepcopy": copy.deepcopy(q),
            **{f"pickle protocol {p}": pickle.loads(pickle.dumps(q, protocol=p)) for p in range(pickle.HIGHEST_PROTOCOL + 1)}}


@pytest.mark.parametrize("q", [Quaternion(1.0, 2.0, 3.0, 4.0), Quaternion.random(3, rng=0), Quaternion(-0.0, 0, 0, 1e-300)],
                         ids=["single", "batch", "tiny"])
def test_copies_and_pickles_stay_immutable(q):
    # issue 16: deepcopy and pickle rebuilt the slot from a writeable array, so d.array[0] = 5 changed
    # an "immutable" quaternion and its hash
    for how, d in _copies(q).items():
        assert type(d) is Quaternion and d == q and hash(d) == hash(q), how
        assert np.array_equal(d.array, q.array) and np.signbit(d.array).tolist() == np.signbit(q.array).tolist(), how
        assert not d.array.flags.writeable, how
        with pytest.raises(ValueError):
            d.array[..., 0] = 5.0
        assert d == q and hash(d) == hash(q), how
        assert not np.shares_memory(d.array, q.array) or d is q, how


def test_identity():
    np.testing.assert_array_equal(Quaternion.identity().array, [1, 0, 0, 0])
    q = Quaternion(0.3, -1, 2, 0.5)
    close(Quaternion.identity() * q, q, 0)
    close(q * Quaternion.identity(), q, 0)


# --- eqs. 17-20: the units ----------------------------------------------------------------

def test_hamilton_units_eq17():
    minus_one = Quaternion(-1, 0, 0, 0)
    for u in (I, J, K):
        close(u * u, minus_one, 0)
    close(I * J * K, minus_one, 0)
    close((I * J) * K, I * (J * K), 0)


def test_hamilton_units_eqs18_to_20():
    close(J * K, I, 0)
    close(K * J, -I, 0)
    close(K * I, J, 0)
    close(I * K, -J, 0)
    close(I * J, K, 0)
    close(J * I, -K, 0)
    assert not np.allclose((I * J).array, (J * I).array)  # not commutative


def test_real_quaternions_commute_and_pure_imaginary():
    r = Quaternion(2.5, 0, 0, 0)  # real: vector part zero
    q = Quaternion(0.3, 1, -2, 0.5)
    close(r * q, q * r, 1e-15)
    close(r * q, 2.5 * q, 1e-15)
    # two pure imaginary quaternions: p q = (-p.q, p x q)
    p, s = Quaternion(0, 1, 2, 3), Quaternion(0, -1, 0.5, 2)
    prod = p * s
    assert prod.w == pytest.approx(-np.dot(p.vector, s.vector))
    np.testing.assert_allclose(prod.vector, np.cross(p.vector, s.vector))


# --- eqs. 21-28 --------------------------------------------------------------------------

@PROP
@given(any_quats, any_quats, scalars)
def test_vector_space_eqs_21_22(q, p, lam):
    Q, P = Quaternion(q), Quaternion(p)
    close(Q + P, q + p, 0)
    close(Q - P, q - p, 0)
    close(lam * Q, lam * q, 0)
    close(Q * lam, lam * q, 0)
    close(-Q, -q, 0)
    if lam != 0:
        close(Q / lam, q / lam, 1e-15)


@PROP
@given(any_quats, any_quats)
def test_hamilton_product_eqs_23_to_26(q, p):
    close(Quaternion(q) * Quaternion(p), ref_hamilton(q, p), 1e-12)


@PROP
@given(any_quats, any_quats)
def test_hamilton_product_eq_27_vector_form(q, p):
    qs, qv, ps, pv = q[0], q[1:], p[0], p[1:]
    expected = np.concatenate([[qs * ps - qv @ pv], np.cross(qv, pv) + ps * qv + qs * pv])
    close(Quaternion(q) * Quaternion(p), expected, 1e-12)


@PROP
@given(any_quats, any_quats, any_quats)
def test_associative(q, p, r):
    Q, P, R = Quaternion(q), Quaternion(p), Quaternion(r)
    close((Q * P) * R, Q * (P * R), 1e-10)


def test_not_commutative():
    q, p = Quaternion(1, 2, 3, 4), Quaternion(-2, 1, 0.5, 3)
    assert not np.allclose((q * p).array, (p * q).array)


def test_product_broadcasts_over_batches():
    rng = np.random.default_rng(0)
    a, b = rng.standard_normal((5, 4)), rng.standard_normal((5, 4))
    prod = Quaternion(a) * Quaternion(b)
    assert prod.array.shape == (5, 4)
    close(prod, ref_hamilton(a, b), 1e-13)
    one = Quaternion(b[0])
    close(Quaternion(a) * one, ref_hamilton(a, b[0]), 1e-13)
    close(one * Quaternion(a), ref_hamilton(b[0], a), 1e-13)
    c = rng.standard_normal((2, 1, 4))
    d = rng.standard_normal((3, 4))
    assert (Quaternion(c) * Quaternion(d)).array.shape == (2, 3, 4)


# --- eqs. 29-31 --------------------------------------------------------------------------

@PROP
@given(any_quats)
def test_conjugate_norm_eqs_29_30(q):
    Q = Quaternion(q)
    close(Q.conj(), [q[0], -q[1], -q[2], -q[3]], 0)
    n = Q.norm()
    assert n == pytest.approx(np.linalg.norm(q), rel=1e-14, abs=1e-300)
    # n(q) = sqrt(q q*): q q* is the real quaternion (n^2, 0)
    qq = Q * Q.conj()
    assert qq.w == pytest.approx(n**2, rel=1e-12, abs=1e-12)
    np.testing.assert_allclose(qq.vector, 0, atol=1e-12)


def test_norm_is_euclidean_not_squared():
    assert Quaternion(1, 2, 3, 4).norm() == pytest.approx(np.sqrt(30), rel=1e-15)
    assert Quaternion(0, 3, 0, 4).norm() == pytest.approx(5.0)
    np.testing.assert_allclose(Quaternion(np.array([[0, 3, 0, 4], [1, 0, 0, 0]])).norm(), [5, 1])


@PROP
@given(nonzero_quats)
def test_inverse_eq_31(q):
    Q = Quaternion(q)
    close(Q.inv(), Q.conj().array / Q.norm() ** 2, 1e-12)
    close(Q * Q.inv(), ONE, 1e-12)
    close(Q.inv() * Q, ONE, 1e-12)


@PROP
@given(unit_quats)
def test_unit_inverse_is_conjugate(q):
    Q = Quaternion(q)
    close(Q.inv(), Q.conj(), 1e-15 * 4)  # q / n / n with n = 1 +- eps: up to ~4 eps


@PROP
@given(nonzero_quats)
def test_normalized_and_dot(q):
    Q = Quaternion(q)
    U = Q.normalized()
    assert U.norm() == pytest.approx(1.0, abs=1e-15)
    close(U, q / np.linalg.norm(q), 1e-15)
    assert Q.dot(Q) == pytest.approx(Q.norm() ** 2, rel=1e-13)
    p = np.array([0.5, -1.0, 2.0, 0.25])
    assert Q.dot(Quaternion(p)) == pytest.approx(q @ p, rel=1e-13, abs=1e-13)


# --- the "Quaternions - Rules" slide, every rule --------------------------------------------

@PROP
@given(any_quats, any_quats, any_quats, scalars, scalars)
def test_rules_slide(q, p, r, alpha, beta):
    Q, P, R = Quaternion(q), Quaternion(p), Quaternion(r)
    # (q*)* = q
    close(Q.conj().conj(), Q, 0)
    # (q + p)* = q* + p*
    close((Q + P).conj(), Q.conj() + P.conj(), 0)
    # (q p)* = p* q*
    close((Q * P).conj(), P.conj() * Q.conj(), 1e-11)
    # n(q*) = n(q)
    assert Q.conj().norm() == Q.norm()
    # n(q p) = n(q) n(p)
    assert (Q * P).norm() == pytest.approx(Q.norm() * P.norm(), rel=1e-12, abs=1e-12)
    # p (alpha q + beta r) = alpha p q + beta p r
    close(P * (alpha * Q + beta * R), alpha * (P * Q) + beta * (P * R), 1e-10)
    # (alpha q + beta r) p = alpha q p + beta r p
    close((alpha * Q + beta * R) * P, alpha * (Q * P) + beta * (R * P), 1e-10)


# --- unit quaternions and rotations (eqs. 32-38) ---------------------------------------------

@PROP
@given(unit_vectors, st.floats(-10, 10))
def test_eqs_32_33_unit_form(u, phi):
    q = Quaternion(np.cos(phi), *(np.sin(phi) * u))
    assert q.norm() == pytest.approx(1.0, abs=1e-15)


@PROP
@given(unit_quats)
def test_every_unit_quaternion_has_the_eq32_form(q):
    axis, angle = Quaternion(q).to_axis_angle()
    assert np.linalg.norm(axis) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis]), q, atol=1e-14)


@PROP
@given(nonzero_vectors, st.floats(-7, 7))
def test_from_axis_angle_eq_34(axis, phi):
    q = Quaternion.from_axis_angle(axis, phi)
    r = axis / np.linalg.norm(axis)
    close(q, np.concatenate([[np.cos(phi / 2)], np.sin(phi / 2) * r]), 1e-15)
    np.testing.assert_allclose(q.to_matrix(), ref_rodrigues(axis, phi), atol=1e-14)


def test_from_axis_angle_degrees_and_batch():
    close(Quaternion.from_axis_angle([0, 0, 1], 90, degrees=True),
          [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], 1e-15)
    q = Quaternion.from_axis_angle([[1, 0, 0], [0, 2, 0]], [0.5, 1.0])
    assert q.array.shape == (2, 4)
    close(q[1], Quaternion.from_axis_angle([0, 1, 0], 1.0), 1e-15)
    assert Quaternion.from_axis_angle([0, 0, 1], np.zeros(7)).array.shape == (7, 4)


@PROP
@given(unit_quats, vectors)
def test_rotate_eq_37(q, v):
    Q = Quaternion(q)
    sandwich = Q * Quaternion(0.0, *v) * Q.conj()
    assert abs(sandwich.w) < 1e-12  # stays pure imaginary
    got = Q.rotate(v)
    assert got.shape == (3,)
    np.testing.assert_allclose(got, sandwich.vector, atol=1e-12)
    np.testing.assert_allclose(got, Q.to_matrix() @ v, atol=1e-12)
    assert np.linalg.norm(got) == pytest.approx(np.linalg.norm(v), abs=1e-12)


@PROP
@given(unit_quats)
def test_to_matrix_matches_reference(q):
    R = Quaternion(q).to_matrix()
    assert R.shape == (3, 3)
    # entries of both are within a few eps of exact: 1e-15 (4.5 eps) was reached at 5 eps
    np.testing.assert_allclose(R, ref_quat_to_matrix(q), atol=1e-15 * 4)
    assert rotlab.is_rotation(R, atol=1e-14)


def test_to_matrix_of_non_unit_quaternion_is_the_rotation():
    np.testing.assert_allclose(Quaternion(2, 0, 0, 0).to_matrix(), np.eye(3), atol=1e-15)
    q = np.array([1.0, 2.0, -1.0, 0.5])
    np.testing.assert_allclose(Quaternion(3 * q).to_matrix(), ref_quat_to_matrix(q / np.linalg.norm(q)), atol=1e-15)


def test_to_matrix_batch_equals_the_single_quaternion_to_the_last_bit():
    # The batch kernel (blocks of _CHUNK rows in reused buffers, the sums by one matrix product per
    # block) performs the same floating-point operations as the one-quaternion path; checked for
    # every row across a block boundary, for quaternions that are not unit, for short batches (the
    # BLAS may take other code paths for few rows) and for a batch of shape (2, 3).
    rng = np.random.default_rng(11)
    n = _k._CHUNK + 3
    q = rng.standard_normal((n, 4)) * rng.uniform(0.2, 5.0, (n, 1))
    q[:4] = [[1, 0, 0, 0], [0, 1, 0, 0], [0.5, -0.5, 0.5, -0.5], [0, 0, 0, -3]]   # entries that are exactly 0
    R = Quaternion(q).to_matrix()
    assert R.shape == (n, 3, 3) and R.flags.c_contiguous
    singles = np.array([Quaternion(row).to_matrix() for row in q])
    assert np.array_equal(R, singles), np.flatnonzero((R != singles).any(axis=(1, 2)))
    for k in range(1, 6):
        assert np.array_equal(Quaternion(q[-k:]).to_matrix(), singles[-k:]), k
    qb = q[:6].reshape(2, 3, 4)
    assert np.array_equal(Quaternion(qb).to_matrix(), R[:6].reshape(2, 3, 3, 3))


def test_the_matrix_product_of_the_batch_kernel_adds_at_most_two_terms_exactly():
    # Why the matrix product cannot change a bit (whatever order or blocking the BLAS uses): each entry
    # is a column of _ENTRIES with one or two nonzero coefficients, each exactly +1 or -1.
    C = _k._ENTRIES
    assert C.shape == (10, 9) and not C.flags.writeable
    assert set(np.unique(C)) <= {-1.0, 0.0, 1.0}
    assert ((C != 0).sum(axis=0) <= 2).all() and ((C != 0).sum(axis=0) >= 1).all()
    # and the columns are the formula: R of a unit quaternion through the rows F the kernel builds
    w, x, y, z = np.array([0.5, 0.1, -0.7, 0.5]) / np.linalg.norm([0.5, 0.1, -0.7, 0.5])
    s = 2.0
    F = np.array([s * (x * x + z * z), s * (y * y + z * z), s * (x * x + y * y), s * w * x, s * w * y, s * w * z,
                  s * x * y, s * x * z, s * y * z, 1.0])
    np.testing.assert_allclose((F @ C).reshape(3, 3), ref_quat_to_matrix(np.array([w, x, y, z])), atol=1e-15)


@pytest.mark.parametrize("scale", [1e-200, 1e200])
def test_to_matrix_batch_with_a_tiny_or_huge_quaternion_in_a_later_block(scale):
    # The range check of the squared norm (fused into the kernel) sends the batch through
    # the exact normalization: still the rotation, and no overflow warning on the way.
    rng = np.random.default_rng(12)
    q = rng.standard_normal((_k._CHUNK + 5, 4))
    q[-1] = scale * np.array([1.0, 0.0, 0.0, 1.0])           # rz(pi / 2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        R = Quaternion(q).to_matrix()
    np.testing.assert_allclose(R[-1], rotlab.rz(np.pi / 2), atol=1e-15)
    np.testing.assert_allclose(R[:-1], Quaternion(q[:-1]).to_matrix(), atol=1e-15)


@pytest.mark.parametrize("bad, error", [
    (0.0, r"a rotation matrix is undefined for the zero quaternion"),
    (np.nan, r"q must be finite, but it contains NaN values"),
    (np.inf, r"q must be finite, but it contains infinite values"),
])
def test_to_matrix_batch_rejects_zero_and_non_finite_in_a_later_block(bad, error):
    q = np.random.default_rng(13).standard_normal((_k._CHUNK + 5, 4))
    q[-1] = bad
    with pytest.raises(ValueError, match=error):
        Quaternion(q).to_matrix()


@PROP
@given(unit_quats, unit_quats, vectors)
def test_composition_eq_38(q1, q2, v):
    Q1, Q2 = Quaternion(q1), Quaternion(q2)
    np.testing.assert_allclose((Q2 * Q1).rotate(v), Q2.rotate(Q1.rotate(v)), atol=1e-11)
    np.testing.assert_allclose((Q2 * Q1).to_matrix(), Q2.to_matrix() @ Q1.to_matrix(), atol=1e-14)
    np.testing.assert_allclose(Q1.inv().to_matrix(), Q1.to_matrix().T, atol=1e-15 * 4)  # 6 eps seen


@PROP
@given(unit_quats, vectors)
def test_q_and_minus_q_are_the_same_rotation(q, v):
    Q = Quaternion(q)
    np.testing.assert_allclose((-Q).to_matrix(), Q.to_matrix(), atol=1e-15)
    np.testing.assert_allclose((-Q).rotate(v), Q.rotate(v), atol=1e-12)
    assert Q.same_rotation(-Q)
    assert (-Q).same_rotation(Q)
    assert Q.same_rotation(Q)


def test_same_rotation_false_for_different_rotations_and_atol():
    q = Quaternion.from_axis_angle([1, 0, 0], 0.5)
    assert not q.same_rotation(q.conj())
    assert not q.same_rotation(Quaternion.from_axis_angle([1, 0, 0], 0.5 + 1e-6))
    assert q.same_rotation(Quaternion.from_axis_angle([1, 0, 0], 0.5 + 1e-6), atol=1e-5)
    batch = Quaternion(np.stack([q.array, -q.array, q.conj().array]))
    np.testing.assert_array_equal(batch.same_rotation(q), [True, True, False])


@PROP
@given(unit_quats)
def test_canonical(q):
    C = Quaternion(q).canonical()
    assert C.w >= 0
    assert C.same_rotation(Quaternion(q))
    assert quat_sign_error(C, q) == 0.0
    assert (-Quaternion(q)).canonical().same_rotation(C)
    np.testing.assert_array_equal(Quaternion(q).canonical().array, (-Quaternion(q)).canonical().array)


# --- exp, log, powers ------------------------------------------------------------------------

def test_exp_known_values():
    close(Quaternion(0, np.pi, 0, 0).exp(), [-1, 0, 0, 0], 1e-15)  # e^{i pi} = -1
    close(Quaternion(0, 0, 0, 0).exp(), ONE, 0)
    close(Quaternion(1, 0, 0, 0).exp(), [np.e, 0, 0, 0], 1e-15)
    v = np.array([0.3, -0.4, 1.2])
    th = np.linalg.norm(v)
    close(Quaternion(0.5, *v).exp(), np.exp(0.5) * np.concatenate([[np.cos(th)], np.sin(th) * v / th]), 1e-14)


@PROP
@given(nonzero_quats)
def test_exp_log_inverse(q):
    Q = Quaternion(q)
    close(Q.log().exp(), Q, 1e-11)


@PROP
@given(unit_quats)
def test_log_of_unit_quaternion_is_pure(q):
    L = Quaternion(q).log()
    assert abs(L.w) < 1e-15
    phi = np.arctan2(np.linalg.norm(q[1:]), q[0])
    assert np.linalg.norm(L.vector) == pytest.approx(phi, abs=1e-14)


def test_log_near_identity_is_accurate():
    eps = 1e-10
    q = Quaternion.from_axis_angle([0, 0, 1], 2 * eps)
    np.testing.assert_allclose(q.log().vector, [0, 0, eps], rtol=1e-12)


@PROP
@given(unit_quats, st.floats(-3, 3))
def test_power_eq_40_definition(q, t):
    """(cos phi, sin phi u)^t = (cos phi t, sin phi t u)."""
    Q = Quaternion(q)
    axis, angle = Q.to_axis_angle()
    phi = angle / 2
    close(Q**t, np.concatenate([[np.cos(phi * t)], np.sin(phi * t) * axis]), 1e-12)


@PROP
@given(unit_quats)
def test_power_special_cases(q):
    Q = Quaternion(q)
    close(Q**0, ONE, 1e-15)
    close(Q**1, Q, 1e-14)
    close(Q**2, Q * Q, 1e-13)
    close(Q**-1, Q.inv(), 1e-14)
    h = Q**0.5
    close(h * h, Q, 1e-13)
    assert (Q**0.37).norm() == pytest.approx(1.0, abs=1e-14)


def test_power_vectorized_over_t():
    q = Quaternion.from_axis_angle([0, 1, 0], 1.2)
    t = np.linspace(0, 1, 5)
    p = q**t
    assert p.array.shape == (5, 4)
    for ti, pi in zip(t, p):
        close(pi, Quaternion.from_axis_angle([0, 1, 0], 1.2 * ti), 1e-15)


# --- from_matrix (branch-safe) ----------------------------------------------------------------

@PROP
@given(unit_quats)
def test_from_matrix_round_trip(q):
    R = ref_quat_to_matrix(q)
    P = Quaternion.from_matrix(R)
    assert P.norm() == pytest.approx(1.0, abs=1e-15)
    assert quat_sign_error(P, q) < 1e-14
    np.testing.assert_allclose(P.to_matrix(), R, atol=1e-15 * 4)


@pytest.mark.parametrize("axis", [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -2, 3], [1, 1, 1]])
@pytest.mark.parametrize("delta", [0.0, 1e-14, 1e-10, 1e-7, 1e-4])
def test_from_matrix_near_pi_trace_minus_one(axis, delta):
    """The trace is about -1 here: 1 + trace is tiny, dividing by it loses every digit."""
    u = np.asarray(axis, float) / np.linalg.norm(axis)
    angle = np.pi - delta
    R = ref_rodrigues(u, angle)
    q = Quaternion.from_matrix(R)
    expected = np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * u])
    assert quat_sign_error(q, expected) < 1e-15 * 8
    assert max_abs(q.to_matrix() - R) < 1e-15 * 4


def test_from_matrix_batch_and_each_pivot():
    R = np.stack([np.eye(3), np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1]), np.diag([-1.0, -1, 1])])
    q = Quaternion.from_matrix(R)
    assert q.array.shape == (4, 4)
    expected = np.eye(4)
    for a, e in zip(q, expected):
        assert quat_sign_error(a, e) == 0
    Rb = random_matrices(np.random.default_rng(3), 30).reshape(5, 6, 3, 3)
    qb = Quaternion.from_matrix(Rb)
    assert qb.array.shape == (5, 6, 4)
    np.testing.assert_allclose(qb.to_matrix(), Rb, atol=1e-15 * 4)


# --- axis-angle and Euler conversions ---------------------------------------------------------

@PROP
@given(unit_quats)
def test_to_axis_angle_round_trip(q):
    axis, angle = Quaternion(q).to_axis_angle()
    close(Quaternion.from_axis_angle(axis, angle), q, 1e-14)
    axis_c, angle_c = Quaternion(q).canonical().to_axis_angle()
    assert 0 <= angle_c <= np.pi
    m_axis, m_angle = rotlab.matrix_to_axis_angle(ref_quat_to_matrix(q))
    assert angle_c == pytest.approx(m_angle, abs=1e-13)
    if 1e-6 < angle_c < np.pi - 1e-6:
        # The axis read off a matrix whose entries carry rounding errors of a few eps is
        # ill-conditioned for small angles: its error is about eps / sin(angle / 2).
        np.testing.assert_allclose(axis_c, m_axis, rtol=0, atol=2e-15 / np.sin(angle_c / 2))


def test_to_axis_angle_degrees_and_batch():
    q = Quaternion.from_axis_angle([[0, 0, 1], [1, 0, 0]], [30, 50], degrees=True)
    axis, angle = q.to_axis_angle(degrees=True)
    np.testing.assert_allclose(angle, [30, 50])
    np.testing.assert_allclose(axis, [[0, 0, 1], [1, 0, 0]], atol=1e-15)


@pytest.mark.parametrize("seq", ["xyz", "ZYX", "zxz", "YXY", "yxz"])
def test_from_euler_and_to_euler(seq):
    ang = np.array([0.4, -0.7, 1.9])
    q = Quaternion.from_euler(ang, seq)
    assert q.norm() == pytest.approx(1.0, abs=1e-15)
    np.testing.assert_allclose(q.to_matrix(), rotlab.euler_to_matrix(ang, seq), atol=1e-15 * 4)
    back = q.to_euler(seq)
    np.testing.assert_allclose(rotlab.euler_to_matrix(back, seq), q.to_matrix(), atol=1e-14)
    np.testing.assert_allclose(back, rotlab.matrix_to_euler(q.to_matrix(), seq), atol=1e-12)
    deg = Quaternion.from_euler(np.rad2deg(ang), seq, degrees=True)
    close(deg, q, 1e-15)
    np.testing.assert_allclose(q.to_euler(seq, degrees=True), np.rad2deg(back), atol=1e-10)


# --- from_two_vectors -------------------------------------------------------------------------

@PROP
@given(nonzero_vectors, nonzero_vectors)
@example(np.array([1.0, 1.0, 0.0]), np.array([-3.0, -3.0, 0.0]))  # found by the thorough profile: it gave the identity
def test_from_two_vectors_general(s, t):
    q = Quaternion.from_two_vectors(s, t)
    sh, th = s / np.linalg.norm(s), t / np.linalg.norm(t)
    assert q.norm() == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(q.rotate(sh), th, atol=1e-9)
    # shortest: the angle is the angle between s and t
    _, angle = q.canonical().to_axis_angle()
    between = np.arctan2(np.linalg.norm(np.cross(sh, th)), sh @ th)
    assert angle == pytest.approx(between, abs=1e-7)
    cross = np.cross(sh, th)
    if np.linalg.norm(cross) > 1e-6:  # the axis is s x t
        axis, _ = q.canonical().to_axis_angle()
        np.testing.assert_allclose(axis, cross / np.linalg.norm(cross), atol=1e-8)


@pytest.mark.parametrize("s", [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, -3], [1, 2, 3], [-0.3, 0.1, 5e-9]])
def test_from_two_vectors_parallel_and_antiparallel(s):
    s = np.asarray(s, float)
    same = Quaternion.from_two_vectors(s, 2.5 * s)
    assert same.same_rotation(ONE, atol=1e-15)
    opp = Quaternion.from_two_vectors(s, -s)
    assert np.all(np.isfinite(opp.array))
    assert opp.norm() == pytest.approx(1.0, abs=1e-15)
    sh = s / np.linalg.norm(s)
    np.testing.assert_allclose(opp.rotate(sh), -sh, atol=1e-15 * 4)
    assert abs(opp.w) < 1e-15  # a half turn
    assert abs(opp.vector @ sh) < 1e-15  # about an axis perpendicular to s


@pytest.mark.parametrize("eps", [1e-15, 1e-12, 1e-9, 1e-6])
def test_from_two_vectors_nearly_antiparallel(eps):
    s = np.array([0.48, 0.6, 0.64])
    t = -s + eps * np.array([0.6, -0.48, 0.0])
    q = Quaternion.from_two_vectors(s, t)
    assert np.all(np.isfinite(q.array))
    th = t / np.linalg.norm(t)
    np.testing.assert_allclose(q.rotate(s / np.linalg.norm(s)), th, atol=1e-14)


def _random_directions_and_scales(n, seed):
    """n random directions (some with equal or zero components) and log-uniform scales 1e-100..1e100."""
    rng = np.random.default_rng(seed)
    s = rng.standard_normal((n, 3))
    # directions whose components are equal up to sign or zero: there s + t can be rounding
    # noise exactly along s, and s x (s + t) vanishes (the identity came out, issue 8)
    special = np.array([[1, 1, 1], [1, -1, 1], [-1, -1, -1], [2, 2, 0], [0, -3, 3], [1, 0, 0], [1, 1, 1e-8]], float)
    s[: len(special)] = special
    s *= 10.0 ** rng.uniform(-100, 100, (n, 1))
    k = 10.0 ** rng.uniform(-100, 100, n)
    return s, k, rng


def _unit(v):
    """v / |v| without overflow or underflow for entries of size 1e-200 .. 1e200."""
    v = v / np.max(np.abs(v), axis=-1, keepdims=True)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _check_half_turn_to(q, s, t):
    sh, th = _unit(s), _unit(t)
    np.testing.assert_allclose(q.norm(), 1.0, atol=1e-15)
    np.testing.assert_allclose(q.rotate(sh), th, rtol=0, atol=1e-14)
    w = np.atleast_1d(q.w)
    assert np.all(np.abs(w) <= 1e-14), "not a half turn"
    assert np.all(np.abs(np.einsum("...i,...i->...", q.vector, sh)) <= 1e-14), "axis not perpendicular to s"


def test_from_two_vectors_exactly_antiparallel_in_many_directions_and_scales():
    """Issue 8: s = (1, 1, 1), t = -3 s gave the identity. Every t = -k s must give a half turn."""
    q = Quaternion.from_two_vectors([1, 1, 1], [-3, -3, -3])
    _check_half_turn_to(q, np.array([1.0, 1, 1]), np.array([-3.0, -3, -3]))
    s, k, _ = _random_directions_and_scales(2000, seed=8)
    t = -k[:, None] * s
    # batched path
    _check_half_turn_to(Quaternion.from_two_vectors(s, t), s, t)
    # one pair at a time (the single-rotation path), the same answers
    batch = Quaternion.from_two_vectors(s[:200], t[:200]).array
    for i in range(200):
        one = Quaternion.from_two_vectors(s[i], t[i])
        _check_half_turn_to(one, s[i], t[i])
        np.testing.assert_allclose(one.array, batch[i], rtol=0, atol=1e-15)


@pytest.mark.parametrize("delta_exp", [-17, -16, -15, -14.5, -14, -13.5, -13, -11, -8, -5, -2])
def test_from_two_vectors_nearly_antiparallel_in_many_directions(delta_exp):
    """t = -s + delta p (p perpendicular to s): on both sides of the tolerance, q turns s into t
    to rounding, by the angle between them."""
    s, k, rng = _random_directions_and_scales(500, seed=int(-10 * delta_exp))
    sh = _unit(s)
    p = _unit(np.cross(sh, rng.standard_normal((len(s), 3))))
    t = k[:, None] * (-sh + 10.0 ** delta_exp * p)
    th = _unit(t)
    for q in (Quaternion.from_two_vectors(s, t),
              Quaternion(np.array([Quaternion.from_two_vectors(a, b).array for a, b in zip(s[:50], t[:50])]))):
        m = len(q)
        np.testing.assert_allclose(q.norm(), 1.0, atol=1e-15)
        np.testing.assert_allclose(q.rotate(sh[:m]), th[:m], rtol=0, atol=2e-14)
        _, angle = q.canonical().to_axis_angle()
        between = np.arctan2(np.linalg.norm(np.cross(sh[:m], th[:m]), axis=-1), np.einsum("ij,ij->i", sh[:m], th[:m]))
        np.testing.assert_allclose(angle, between, rtol=0, atol=2e-14)


def test_tiny_components_do_not_underflow():
    """Squaring components of size 1e-160 underflows to subnormals; results must stay exact."""
    q = Quaternion.from_two_vectors([0, 0, 1], [0, 1e-160, -1])
    assert q.norm() == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(q.rotate([0, 0, 1]), [0, 1e-160, -1], atol=1e-15)
    L = Quaternion(-1.0, 0.0, 0.0, 1e-158).log()
    assert np.linalg.norm(L.vector) == pytest.approx(np.pi, abs=1e-14)
    assert Quaternion(0, 1e-160, 1e-160, 0).normalized().norm() == pytest.approx(1.0, abs=1e-14)
    # a tiny but non-zero axis or quaternion is not "zero"
    np.testing.assert_allclose(Quaternion(0, 1e-200, 0, 0).normalized().array, [0, 1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(rotlab.axis_angle_to_matrix([1e-200, 0, 0], 0.5), rotlab.rx(0.5), atol=1e-15)
    np.testing.assert_allclose(Quaternion.from_axis_angle([0, 0, 1e-200], 0.5).to_matrix(), rotlab.rz(0.5),
                               atol=1e-15)


def test_from_two_vectors_batch():
    rng = np.random.default_rng(4)
    s, t = rng.standard_normal((10, 3)), rng.standard_normal((10, 3))
    s[3] = [1, 0, 0]
    t[3] = [-2, 0, 0]  # an antiparallel pair in the middle of a batch
    t[5] = 3 * s[5]  # a parallel pair
    q = Quaternion.from_two_vectors(s, t)
    assert q.array.shape == (10, 4)
    th = t / np.linalg.norm(t, axis=-1, keepdims=True)
    np.testing.assert_allclose(q.rotate(s / np.linalg.norm(s, axis=-1, keepdims=True)), th, atol=1e-14)


# --- random ------------------------------------------------------------------------------------

def test_random_quaternions():
    one = Quaternion.random(rng=np.random.default_rng(0))
    assert one.array.shape == (4,)
    q = Quaternion.random(1000, rng=np.random.default_rng(0))
    assert q.array.shape == (1000, 4)
    np.testing.assert_allclose(q.norm(), 1.0, atol=1e-15)
    again = Quaternion.random(1000, rng=np.random.default_rng(0))
    np.testing.assert_array_equal(q.array, again.array)
    assert abs(np.mean(q.to_matrix(), axis=0)).max() < 0.08  # E[R] = 0 for uniform rotations (~4 sigma)
    assert Quaternion.random((2, 3), rng=np.random.default_rng(0)).array.shape == (2, 3, 4)


# --- rotate broadcasting ------------------------------------------------------------------------

def test_rotate_broadcasts():
    rng = np.random.default_rng(5)
    qs = Quaternion(rng.standard_normal((4, 4))).normalized()
    v = rng.standard_normal((4, 3))
    out = qs.rotate(v)
    assert out.shape == (4, 3)
    for i in range(4):
        np.testing.assert_allclose(out[i], qs[i].to_matrix() @ v[i], atol=1e-14)
    many_v = rng.standard_normal((7, 3))
    assert Quaternion.from_axis_angle([0, 0, 1], 0.5).rotate(many_v).shape == (7, 3)
    np.testing.assert_allclose(Quaternion.from_axis_angle([0, 0, 1], 0.5).rotate(many_v),
                               many_v @ rotlab.rz(0.5).T, atol=1e-15 * 8)


@PROP
@given(rotations)
def test_matrix_quaternion_homomorphism(R):
    q = Quaternion.from_matrix(R)
    np.testing.assert_allclose((q * q).to_matrix(), R @ R, atol=1e-14)
