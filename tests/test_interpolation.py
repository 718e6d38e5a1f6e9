"""Interpolation (lecture eqs. 39-40): slerp (power form = Shoemake's sin form, endpoints,
unit norm, constant angular speed, the hard inputs), lerp, nlerp, QuaternionSpline,
matrix_lerp (leaves SO(3)) and euler_lerp."""

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

import rotlab
from rotlab import Quaternion, QuaternionSpline, euler_lerp, lerp, matrix_lerp, nlerp, slerp
from _support import PROP, qarr, quat_sign_error, unit_interval, unit_quats, unit_vectors

ts = st.floats(0.0, 1.0)


def rot_angle(p, q):
    """Rotation angle between unit quaternions p and q, in [0, pi].

    By 4 atan2(|p - q|, |p + q|) (q on p's hemisphere), accurate to rounding for every angle;
    2 arccos|p . q| would lose half the digits near 0 (an error of about sqrt(eps) = 1.5e-8).
    """
    p, q = np.broadcast_arrays(qarr(p), qarr(q))
    q = np.where((np.sum(p * q, axis=-1) < 0)[..., None], -q, q)
    return 4 * np.arctan2(np.linalg.norm(p - q, axis=-1), np.linalg.norm(p + q, axis=-1))


def on_q1_side(q1, q2, end):
    """q2 or -q2, whichever is the shortest-path partner of q1. Where q1 . q2 is 0 to rounding
    (|q1 . q2| < 1e-12) both are, and the sign is read off ``end``, the interpolation's value at
    t = 1: the test must not depend on which way rounding tips a dot product of about 1e-17."""
    q1, q2, end = np.asarray(q1, float), np.asarray(q2, float), np.asarray(end, float)
    d = q1 @ q2 if abs(q1 @ q2) >= 1e-12 else end @ q2
    return q2 if d >= 0 else -q2


def shoemake(q1, q2, t):
    """sin((1-t) W)/sin W q1 + sin(t W)/sin W q2, shortest path."""
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    if q1 @ q2 < -1e-12:  # at q1 . q2 = 0 to rounding, both are shortest: keep the q2 given
        q2 = -q2
    W = np.arccos(np.clip(q1 @ q2, -1, 1))
    return (np.sin((1 - t) * W) * q1 + np.sin(t * W) * q2) / np.sin(W)


# --- slerp -------------------------------------------------------------------------------------

@PROP
@given(unit_quats, unit_quats)
def test_slerp_endpoints(q1, q2):
    Q1, Q2 = Quaternion(q1), Quaternion(q2)
    a = slerp(Q1, Q2, 0.0)
    b = slerp(Q1, Q2, 1.0)
    assert isinstance(a, Quaternion)
    np.testing.assert_allclose(a.array, q1, atol=1e-15)
    assert b.same_rotation(Q2, atol=1e-14)
    if q1 @ q2 > 1e-12:  # clearly on q1's side (at q1 . q2 = 0 to rounding either end is right)
        np.testing.assert_allclose(b.array, q2, atol=1e-14)


@PROP
@given(unit_quats, unit_quats, st.floats(-1.0, 2.0))
def test_slerp_unit_norm(q1, q2, t):
    q = slerp(Quaternion(q1), Quaternion(q2), t)
    assert q.norm() == pytest.approx(1.0, abs=1e-15 * 4)


@PROP
@given(unit_quats, unit_quats)
# found by a thorough run against the old test: a half turn (total = pi), where canonical()'s
# sign at t = 1 is rounding
@example(np.array([-1.0, 0.0, 0.0, -1.0]) / np.sqrt(2.0), np.array([-0.5, 0.5, 0.5, 0.5]))
def test_slerp_constant_angular_speed_about_a_fixed_axis(q1, q2):
    t = np.linspace(0, 1, 11)
    path = slerp(Quaternion(q1), Quaternion(q2), t)
    total = rot_angle(q1, q2)
    steps = rot_angle(path[:-1].array, path[1:].array)
    np.testing.assert_allclose(steps, total / 10, rtol=0, atol=1e-13)
    np.testing.assert_allclose(rot_angle(q1, path.array), t * total, rtol=0, atol=1e-13)
    # the relative rotation q1^-1 q(t) = (cos(t theta/2), sin(t theta/2) u) keeps one axis u: its
    # vector part points along +u for every t in (0, 1] (not canonical(): at total = pi the
    # sign of w at t = 1 is rounding). The axis of a rotation by a small angle a carries an
    # error of about eps / sin(a / 2).
    if total > 1e-3:
        rel = Quaternion(q1).inv() * path[1:]
        axes, _ = rel.to_axis_angle()
        np.testing.assert_allclose(axes, np.broadcast_to(axes[-1], axes.shape), rtol=0,
                                   atol=1e-15 / np.sin(total / 40))


@PROP
@given(unit_quats, unit_quats, unit_interval)
def test_eq40_power_form_equals_shoemake_sin_form(q1, q2, t):
    Q1 = Quaternion(q1)
    got = slerp(Q1, Quaternion(q2), t)
    q2 = on_q1_side(q1, q2, slerp(Q1, Quaternion(q2), 1.0).array)
    power = Q1 * (Q1.inv() * Quaternion(q2)) ** t  # eq. 40 written out
    np.testing.assert_allclose(got.array, power.array, atol=1e-13)
    if abs(q1 @ q2) < 1 - 1e-6:  # Shoemake's form divides by sin W
        np.testing.assert_allclose(got.array, shoemake(q1, q2, t), atol=1e-9)


@pytest.mark.parametrize("eps", [0.0, 1e-16, 1e-12, 1e-9, 1e-6])
def test_slerp_nearly_equal_inputs(eps):
    q1 = Quaternion.from_axis_angle([1, 2, 3], 0.7)
    q2 = q1 * Quaternion.from_axis_angle([0, 1, 0], eps)
    t = np.linspace(0, 1, 9)
    got = slerp(q1, q2, t)
    assert np.all(np.isfinite(got.array))
    np.testing.assert_allclose(got.norm(), 1.0, atol=1e-15 * 4)
    expected = q1 * Quaternion.from_axis_angle([0, 1, 0], eps * t)
    assert np.max(quat_sign_error(got, expected)) < 1e-15 * 4


def test_slerp_of_q_and_minus_q():
    q = Quaternion.from_axis_angle([1, -1, 0.5], 1.3)
    t = np.linspace(0, 1, 9)
    short = slerp(q, -q, t)  # the same rotation: the shortest path stands still
    assert np.all(np.isfinite(short.array))
    assert np.all(short.same_rotation(q, atol=1e-15 * 4))
    long = slerp(q, -q, t, shortest=False)  # a full turn, about some axis
    assert np.all(np.isfinite(long.array))
    np.testing.assert_allclose(long.norm(), 1.0, atol=1e-15 * 4)
    np.testing.assert_allclose(long[0].array, q.array, atol=1e-15)
    np.testing.assert_allclose(long[-1].array, -q.array, atol=1e-15 * 4)
    np.testing.assert_allclose(rot_angle(q.array, long.array), 2 * np.pi * np.minimum(t, 1 - t), atol=1e-7)


def test_slerp_rotations_exactly_pi_apart():
    q1 = Quaternion.identity()
    q2 = Quaternion(0, 1, 0, 0)  # a half turn about x: q1 . q2 = 0
    mid = slerp(q1, q2, 0.5)
    assert mid.norm() == pytest.approx(1.0, abs=1e-15)
    assert abs(mid.w) == pytest.approx(np.cos(np.pi / 4), abs=1e-15)
    assert abs(abs(mid.x) - np.sin(np.pi / 4)) < 1e-15
    assert mid.y == 0 and mid.z == 0
    assert slerp(q1, q2, 1.0).same_rotation(q2, atol=1e-15)
    for t in (0.25, 0.75):
        assert rot_angle(q1.array, slerp(q1, q2, t).array) == pytest.approx(np.pi * t, abs=1e-7)


def test_slerp_shortest_false_takes_the_long_way():
    q1 = Quaternion.identity()
    q2 = -Quaternion.from_axis_angle([0, 0, 1], 0.5)  # same rotation, other hemisphere
    assert slerp(q1, q2, 0.5).same_rotation(Quaternion.from_axis_angle([0, 0, 1], 0.25))
    long = slerp(q1, q2, 0.5, shortest=False)
    assert long.same_rotation(Quaternion.from_axis_angle([0, 0, 1], np.pi + 0.25))
    np.testing.assert_allclose(slerp(q1, q2, 1.0, shortest=False).array, q2.array, atol=1e-15)


def test_slerp_vectorized_over_t_and_batches():
    rng = np.random.default_rng(0)
    a = Quaternion.random(5, rng=rng)
    b = Quaternion.random(5, rng=rng)
    t = np.linspace(0, 1, 7)
    single = slerp(a[0], b[0], t)
    assert single.shape == (7,)
    pairs = slerp(a, b, 0.3)
    assert pairs.shape == (5,)
    each = slerp(a, b, t[:5])  # one t per pair
    assert each.shape == (5,)
    grid = slerp(a, b, t[:, None])  # every pair at every t
    assert grid.shape == (7, 5)
    for i in range(5):
        np.testing.assert_allclose(pairs[i].array, slerp(a[i], b[i], 0.3).array, atol=1e-15)
        np.testing.assert_allclose(each[i].array, slerp(a[i], b[i], t[i]).array, atol=1e-15)
        for k in range(7):
            np.testing.assert_allclose(grid[k, i].array, slerp(a[i], b[i], t[k]).array, atol=1e-15)
            np.testing.assert_allclose(single[k].array, slerp(a[0], b[0], t[k]).array, atol=1e-15)


def test_slerp_accepts_arrays_and_normalizes():
    q1 = np.array([1.0, 0, 0, 0])
    q2 = np.array([np.cos(0.5), 0, np.sin(0.5), 0])
    out = slerp(q1, q2, 0.5)
    assert isinstance(out, np.ndarray)
    np.testing.assert_allclose(out, [np.cos(0.25), 0, np.sin(0.25), 0], atol=1e-15)
    np.testing.assert_allclose(slerp(3 * q1, 0.5 * q2, 0.5), out, atol=1e-15)


# --- lerp and nlerp ------------------------------------------------------------------------

@PROP
@given(unit_quats, unit_quats, unit_interval)
def test_lerp_and_nlerp(q1, q2, t):
    Q1, Q2 = Quaternion(q1), Quaternion(q2)
    q2s = on_q1_side(q1, q2, lerp(Q1, Q2, 1.0).array)
    expected = (1 - t) * q1 + t * q2s
    np.testing.assert_allclose(lerp(Q1, Q2, t).array, expected, atol=1e-15 * 4)
    n = nlerp(Q1, Q2, t)
    assert n.norm() == pytest.approx(1.0, abs=1e-15 * 4)
    np.testing.assert_allclose(n.array, expected / np.linalg.norm(expected), atol=1e-14)
    np.testing.assert_allclose(lerp(Q1, Q2, 0.0).array, q1, atol=1e-15)
    np.testing.assert_allclose(nlerp(Q1, Q2, 1.0).array, q2s, atol=1e-15)


def test_lerp_is_not_unit_and_nlerp_is_not_constant_speed():
    q1 = Quaternion.identity()
    q2 = Quaternion.from_axis_angle([0, 0, 1], 170, degrees=True)
    assert lerp(q1, q2, 0.5).norm() == pytest.approx(np.cos(np.deg2rad(85) / 2))  # well below 1
    t = np.linspace(0, 1, 11)
    path = nlerp(q1, q2, t)
    steps = rot_angle(path[:-1].array, path[1:].array)
    assert steps.max() - steps.min() > 0.05  # fast in the middle, slow at the ends
    # but it runs along the same great circle as slerp: same axis, monotone angle
    s = slerp(q1, q2, t)
    assert np.all(np.diff(rot_angle(q1.array, path.array)) > 0)
    np.testing.assert_allclose(path[5].array, s[5].array, atol=1e-15)  # symmetric midpoint


# --- the spline ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def spline():
    keys = Quaternion.from_euler(
        [[0, 0, 0], [90, 0, 0], [90, 90, 0], [0, 90, 90], [-40, 10, 170]], "XYZ", degrees=True
    )
    times = np.array([0.0, 1.0, 2.0, 4.0, 4.5])
    return QuaternionSpline(times, keys), times, keys


def _num_body_velocity(sp, t, h):
    """Body angular velocity from finite differences: rotvec(q(t)^-1 q(t+h)) / h."""
    q0, q1 = sp(t), sp(t + h)
    rel = (q0.inv() * q1).canonical()
    axis, angle = rel.to_axis_angle()
    return axis * np.asarray(angle)[..., None] / h


def test_spline_passes_through_every_key(spline):
    sp, times, keys = spline
    at = sp(times)
    assert at.shape == (5,)
    assert np.all(at.same_rotation(keys, atol=1e-12))
    for t, k in zip(times, keys):
        assert sp(t).same_rotation(k, atol=1e-12)


def test_spline_unit_norm_and_shape(spline):
    sp, times, _ = spline
    t = np.linspace(times[0], times[-1], 101)
    out = sp(t)
    assert out.shape == (101,)
    np.testing.assert_allclose(out.norm(), 1.0, atol=1e-14)


def test_spline_angular_velocity_is_continuous_at_keys(spline):
    sp, times, _ = spline
    h = 1e-6
    for tk in times[1:-1]:
        left = _num_body_velocity(sp, tk - 2 * h, h)
        right = _num_body_velocity(sp, tk + h, h)
        np.testing.assert_allclose(left, right, atol=1e-4)
        np.testing.assert_allclose(sp.angular_velocity(tk - 1e-12), sp.angular_velocity(tk + 1e-12), atol=1e-8)


def test_spline_angular_velocity_method_matches_finite_differences(spline):
    sp, times, _ = spline
    for t in np.linspace(0.1, 4.4, 13):
        num = (_num_body_velocity(sp, t, 1e-6) + _num_body_velocity(sp, t - 1e-6, 1e-6)) / 2
        np.testing.assert_allclose(sp.angular_velocity(t), num, atol=1e-5)


def test_piecewise_slerp_is_not_c1_but_spline_is(spline):
    """The reason for the spline: slerp segment by segment has a kink at each key."""
    sp, times, keys = spline
    k = keys.array
    h = 1e-6
    seg1 = lambda t: slerp(Quaternion(k[0]), Quaternion(k[1]), t / times[1])  # noqa: E731
    seg2 = lambda t: slerp(Quaternion(k[1]), Quaternion(k[2]), (t - times[1]) / (times[2] - times[1]))  # noqa: E731
    left = _num_body_velocity(seg1, times[1] - h, h)
    right = _num_body_velocity(seg2, times[1], h)
    assert np.linalg.norm(left - right) > 0.1  # piecewise slerp: a jump in angular velocity
    jump = _num_body_velocity(sp, times[1] - 2 * h, h) - _num_body_velocity(sp, times[1] + h, h)
    assert np.linalg.norm(jump) < 1e-4  # the spline: none


def test_two_key_spline_is_slerp():
    q1 = Quaternion.from_axis_angle([1, 0, 0], 0.3)
    q2 = Quaternion.from_axis_angle([0, 1, 1], 2.0)
    sp = QuaternionSpline([0.0, 2.0], Quaternion(np.stack([q1.array, q2.array])))
    t = np.linspace(0, 2, 9)
    assert np.max(quat_sign_error(sp(t), slerp(q1, q2, t / 2))) < 1e-12


def test_spline_bad_input():
    keys = Quaternion.random(3, rng=np.random.default_rng(0))
    with pytest.raises(ValueError, match="times"):
        QuaternionSpline([0.0, 2.0, 1.0], keys)
    with pytest.raises(ValueError, match="keys"):
        QuaternionSpline([0.0, 1.0], keys)
    sp = QuaternionSpline([0.0, 1.0, 2.0], keys)
    with pytest.raises(ValueError, match="t"):
        sp(2.5)


# --- the naive ways: matrix_lerp (eq. 39) and euler_lerp ----------------------------------------

def test_matrix_lerp_leaves_so3_eq39():
    R1, R2 = rotlab.rx(0.0), rotlab.rz(np.pi / 2)
    M = matrix_lerp(R1, R2, 0.5)
    np.testing.assert_allclose(M, 0.5 * R1 + 0.5 * R2, atol=0)
    assert not rotlab.is_rotation(M)
    assert np.linalg.det(M) < 0.99
    np.testing.assert_allclose(matrix_lerp(R1, R2, 0.0), R1, atol=0)
    np.testing.assert_allclose(matrix_lerp(R1, R2, 1.0), R2, atol=0)
    t = np.linspace(0, 1, 5)
    stack = matrix_lerp(R1, R2, t)
    assert stack.shape == (5, 3, 3)
    np.testing.assert_allclose(stack[1], 0.75 * R1 + 0.25 * R2, atol=1e-16)


@PROP
@given(unit_vectors, st.floats(0.1, 3.0), st.floats(0.05, 0.95))
def test_matrix_lerp_of_distinct_rotations_is_never_a_rotation(u, angle, t):
    R1 = np.eye(3)
    R2 = rotlab.axis_angle_to_matrix(u, angle)
    assert not rotlab.is_rotation(matrix_lerp(R1, R2, t), atol=1e-6)


def test_euler_lerp():
    a1, a2 = np.array([0.1, 0.2, 0.3]), np.array([1.5, -0.9, 2.5])
    for seq in ("xyz", "ZXZ"):
        np.testing.assert_allclose(euler_lerp(a1, a2, 0.0, seq), rotlab.euler_to_matrix(a1, seq), atol=1e-15)
        np.testing.assert_allclose(euler_lerp(a1, a2, 1.0, seq), rotlab.euler_to_matrix(a2, seq), atol=1e-15)
        np.testing.assert_allclose(euler_lerp(a1, a2, 0.3, seq), rotlab.euler_to_matrix(0.7 * a1 + 0.3 * a2, seq),
                                   atol=1e-15)
        M = euler_lerp(a1, a2, np.linspace(0, 1, 4), seq)
        assert M.shape == (4, 3, 3)
        assert np.all(rotlab.is_rotation(M))
        # the comparison the course makes: not the slerp path
        q1, q2 = Quaternion.from_euler(a1, seq), Quaternion.from_euler(a2, seq)
        s = slerp(q1, q2, 0.5)
        assert not Quaternion.from_matrix(euler_lerp(a1, a2, 0.5, seq)).same_rotation(s, atol=1e-3)
    np.testing.assert_allclose(euler_lerp([0, 0, 0], [90, 0, 0], 0.5, "xyz", degrees=True), rotlab.rx(np.pi / 4),
                               atol=1e-15)
