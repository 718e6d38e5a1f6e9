r"""Interpolating rotations: slerp (eq. 40), lerp, nlerp, a C1 spline, and the naive ways.

.. math::

    \operatorname{slerp}(\hat q_1, \hat q_2, t) = \hat q_1 (\hat q_1^{-1} \hat q_2)^t
    = \frac{\sin((1-t)\theta)}{\sin\theta} \hat q_1 + \frac{\sin(t\theta)}{\sin\theta} \hat q_2,
    \quad \cos\theta = \hat q_1 \cdot \hat q_2

Quaternion inputs may be :class:`~rotlab.Quaternion` objects or arrays
(..., 4) in (w, x, y, z) order; they are normalized first. A function returns
a Quaternion when any quaternion argument was one, and an array otherwise.
``t`` broadcasts against the batch shape: for one pair and many t, pass t of
shape (n,); for n pairs and one t each, pass t of shape (n,) too; for every
pair at every t, pass ``t[:, None]``.

``matrix_lerp`` and ``euler_lerp`` are there to show what goes wrong:
:math:`(1-t) R_1 + t R_2 \notin SO(3)` in general (eq. 39), and Euler-angle
interpolation follows neither the shortest path nor a constant speed.
"""

from __future__ import annotations

import math

import numpy as np

from ._axis_angle_kernels import cross_matrix
from ._quaternion_kernels import quaternion_exp, quaternion_multiply
from ._validation import check_angles, check_bool, check_matrices, check_nonzero, norm
from .euler import euler_to_matrix
from .quaternion import Quaternion, _as_quaternion

__all__ = ["slerp", "lerp", "nlerp", "QuaternionSpline", "matrix_lerp", "euler_lerp"]


def _unit_pair(q1, q2, t, shortest):
    is_quat = isinstance(q1, Quaternion) or isinstance(q2, Quaternion)
    a = _as_quaternion(q1, "q1").array
    b = _as_quaternion(q2, "q2").array
    a = a / check_nonzero(a, "q1", "quaternion")[..., None]
    b = b / check_nonzero(b, "q2", "quaternion")[..., None]
    t = check_angles(t, "t")
    shortest = check_bool(shortest, "shortest")
    try:
        shape = np.broadcast_shapes(a.shape[:-1], b.shape[:-1], t.shape)
    except ValueError:
        raise ValueError(
            f"q1 (batch shape {a.shape[:-1]}), q2 (batch shape {b.shape[:-1]}) and t (shape {t.shape}) "
            "do not broadcast; for every pair at every t pass t[:, None]"
        ) from None
    a = np.broadcast_to(a, shape + (4,))
    b = np.broadcast_to(b, shape + (4,))
    t = np.broadcast_to(t, shape)
    if shortest:
        # q and -q are the same rotation: take the one on q1's hemisphere.
        b = np.where((np.einsum("...i,...i->...", a, b) < 0)[..., None], -b, b)
    return a, b, t, is_quat


def _out(q, is_quat):
    return Quaternion._wrap(q) if is_quat else q


def slerp(q1, q2, t, shortest: bool = True):
    r"""Spherical linear interpolation :math:`\hat q_1 (\hat q_1^{-1} \hat q_2)^t` (eq. 40).

    The path is the great-circle arc (a geodesic of the unit sphere in 4D)
    from q1 at t = 0 to q2 at t = 1; the rotation turns about one fixed axis
    at constant angular speed.

    Parameters
    ----------
    q1, q2 : Quaternion or array_like, shape (..., 4)
        Start and end, (w, x, y, z); normalized here.
    t : float or array_like
        Interpolation parameter(s); values outside [0, 1] extrapolate.
    shortest : bool
        Replace q2 by -q2 (the same rotation) when that is closer to q1, so
        that the rotation takes the short way round (at most 180 degrees).
        With ``False`` the path runs to q2 itself, which may be the long way.
        For ``shortest=False`` and q2 = -q1 exactly (a full turn) the great
        circle is not unique; rotlab turns about the z axis.

    Returns
    -------
    Quaternion or ndarray, shape (..., 4)

    Notes
    -----
    Computed as the power form with :math:`\sin(t\theta)/\sin\theta` written
    with sinc, so it stays exact as q1 and q2 approach each other.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import Quaternion, slerp
    >>> q1 = Quaternion.identity()
    >>> q2 = Quaternion.from_axis_angle([0, 0, 1], 90, degrees=True)
    >>> slerp(q1, q2, 0.5)
    Quaternion(w=0.9239, x=0, y=0, z=0.3827)
    >>> slerp(q1, q2, 0.5).same_rotation(Quaternion.from_axis_angle([0, 0, 1], 45, degrees=True))
    True
    >>> slerp(q1, q2, np.linspace(0, 1, 5)).shape
    (5,)
    """
    if (type(q1) is Quaternion and type(q2) is Quaternion and q1.array.ndim == 1 and q2.array.ndim == 1
            and type(t) in (float, int) and shortest in (True, False)):
        return _slerp_single(q1.array, q2.array, t, shortest)
    a, b, t, is_quat = _unit_pair(q1, q2, t, shortest)
    # r = q1^-1 q2 = q1* q2 for unit q1: cos(theta) = r_w, sin(theta) u = r_v
    a_conj = a * np.array([1.0, -1.0, -1.0, -1.0])
    r = quaternion_multiply(a_conj, b)
    v = r[..., 1:]
    sin_theta = norm(v)
    theta = np.arctan2(sin_theta, r[..., 0])  # in [0, pi]
    # r^t = (cos(t theta), sin(t theta) u), and sin(t theta) u = v * t sinc(t theta) / sinc(theta)
    near_pi = (sin_theta < 1e-12) & (r[..., 0] < 0)
    sinc_theta = np.sinc(theta / np.pi)
    scale = t * np.sinc(t * theta / np.pi) / np.where(near_pi, 1.0, sinc_theta)
    rt = np.empty(r.shape)
    rt[..., 0] = np.cos(t * theta)
    rt[..., 1:] = scale[..., None] * v
    if np.any(near_pi):
        # q2 = -q1 with shortest=False: a full turn, about an axis of our choosing (z).
        rt[near_pi, 1:] = np.sin(t[near_pi] * np.pi)[..., None] * np.array([0.0, 0.0, 1.0])
        rt[near_pi, 0] = np.cos(t[near_pi] * np.pi)
    out = quaternion_multiply(a, rt)
    return _out(out, is_quat)


def _slerp_single(a, b, t, shortest) -> Quaternion:
    """slerp of two single Quaternions at a Python number t: the same formulas on floats."""
    if not math.isfinite(t):
        raise ValueError(f"t must be finite, got {t}")
    aw, ax, ay, az = a.tolist()
    bw, bx, by, bz = b.tolist()
    na = math.sqrt(aw * aw + ax * ax + ay * ay + az * az)
    nb = math.sqrt(bw * bw + bx * bx + by * by + bz * bz)
    if not (1e-150 < na < 1e150 and 1e-150 < nb < 1e150):
        # zero, tiny or huge: let the checked, robust batch path handle (or reject) it
        return slerp(Quaternion._wrap(a.copy()), Quaternion._wrap(b.copy()), np.float64(t), shortest)
    aw, ax, ay, az = aw / na, ax / na, ay / na, az / na
    bw, bx, by, bz = bw / nb, bx / nb, by / nb, bz / nb
    if shortest and aw * bw + ax * bx + ay * by + az * bz < 0:
        bw, bx, by, bz = -bw, -bx, -by, -bz
    # r = q1* q2
    rw = aw * bw + ax * bx + ay * by + az * bz
    rx = aw * bx - ax * bw - ay * bz + az * by
    ry = aw * by + ax * bz - ay * bw - az * bx
    rz = aw * bz - ax * by + ay * bx - az * bw
    sin_theta = math.hypot(rx, ry, rz)
    theta = math.atan2(sin_theta, rw)
    if sin_theta < 1e-12 and rw < 0:  # q2 = -q1, shortest=False: a full turn about z
        tw, tx, ty, tz = math.cos(t * math.pi), 0.0, 0.0, math.sin(t * math.pi)
    else:
        sinc = math.sin(theta) / theta if theta else 1.0
        tt = t * theta
        scale = t * (math.sin(tt) / tt if tt else 1.0) / sinc
        tw, tx, ty, tz = math.cos(tt), scale * rx, scale * ry, scale * rz
    return Quaternion._wrap(np.array([
        aw * tw - ax * tx - ay * ty - az * tz,
        aw * tx + ax * tw + ay * tz - az * ty,
        aw * ty - ax * tz + ay * tw + az * tx,
        aw * tz + ax * ty - ay * tx + az * tw,
    ]))


def lerp(q1, q2, t, shortest: bool = True):
    r"""Component-wise linear interpolation :math:`(1-t)\hat q_1 + t\hat q_2` (not unit in between).

    Examples
    --------
    >>> from rotlab import Quaternion, lerp
    >>> q = lerp(Quaternion(1, 0, 0, 0), Quaternion(0, 0, 0, 1), 0.5)
    >>> q, round(q.norm(), 4)                         # shorter than 1 in the middle
    (Quaternion(w=0.5, x=0, y=0, z=0.5), 0.7071)
    """
    a, b, t, is_quat = _unit_pair(q1, q2, t, shortest)
    return _out((1.0 - t)[..., None] * a + t[..., None] * b, is_quat)


def nlerp(q1, q2, t, shortest: bool = True):
    """Normalized lerp: the right path (the great circle) at the wrong, varying speed.

    Examples
    --------
    >>> from rotlab import Quaternion, nlerp
    >>> nlerp(Quaternion(1, 0, 0, 0), Quaternion(0, 0, 0, 1), 0.5)
    Quaternion(w=0.7071, x=0, y=0, z=0.7071)
    """
    a, b, t, is_quat = _unit_pair(q1, q2, t, shortest)
    q = (1.0 - t)[..., None] * a + t[..., None] * b
    n = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(n == 0):
        raise ValueError("nlerp passes through the zero quaternion (q2 = -q1 at t = 0.5 with shortest=False)")
    return _out(q / n, is_quat)


def matrix_lerp(R1, R2, t) -> np.ndarray:
    r"""Entry-wise :math:`(1-t) R_1 + t R_2`: in general not a rotation (eq. 39).

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> M = rotlab.matrix_lerp(np.eye(3), rotlab.rz(np.pi), 0.5)
    >>> np.round(M, 12) + 0.0                         # it collapses the xy plane
    array([[0., 0., 0.],
           [0., 0., 0.],
           [0., 0., 1.]])
    >>> bool(rotlab.is_rotation(M))
    False
    """
    A = check_matrices(R1, "R1")
    B = check_matrices(R2, "R2")
    t = check_angles(t, "t")[..., None, None]
    return (1.0 - t) * A + t * B


def euler_lerp(a1, a2, t, seq: str, degrees: bool = False) -> np.ndarray:
    """Rotation matrices of linearly interpolated Euler angles, (1-t) a1 + t a2, for ``seq``.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> R = rotlab.euler_lerp([0, 0, 0], [90, 0, 0], 0.5, "xyz", degrees=True)
    >>> np.allclose(R, rotlab.rx(45, degrees=True))
    True
    """
    A = check_angles(a1, "a1", degrees)
    B = check_angles(a2, "a2", degrees)
    for name, arr in (("a1", A), ("a2", B)):
        if arr.ndim == 0 or arr.shape[-1] != 3:
            raise ValueError(f"{name} must have shape (3,) or (..., 3), got shape {arr.shape}")
    t = check_angles(t, "t")[..., None]
    return euler_to_matrix((1.0 - t) * A + t * B, seq)


# --------------------------------------------------------------------------
# A C1 spline through many keys.
# --------------------------------------------------------------------------

def _right_jacobian(r: np.ndarray) -> np.ndarray:
    r"""J_r(r) = I - (1-cos θ)/θ² K + (θ - sin θ)/θ³ K², with series near θ = 0."""
    theta2 = np.einsum("...i,...i->...", r, r)
    theta = np.sqrt(theta2)
    small = theta < 1e-4
    ts = np.where(small, 1.0, theta)
    a = np.where(small, 0.5 - theta2 / 24.0, (1.0 - np.cos(ts)) / ts**2)
    b = np.where(small, 1.0 / 6.0 - theta2 / 120.0, (ts - np.sin(ts)) / ts**3)
    K = cross_matrix(r)
    return np.eye(3) - a[..., None, None] * K + b[..., None, None] * (K @ K)


def _rotvec_of_unit(q: np.ndarray) -> np.ndarray:
    """Rotation vector (angle * axis, angle in [0, pi]) of unit quaternions with w >= 0."""
    v = q[..., 1:]
    s = np.linalg.norm(v, axis=-1)
    theta = 2.0 * np.arctan2(s, q[..., 0])
    scale = np.where(s > 1e-300, theta / np.where(s > 0, s, 1.0), 2.0)
    return scale[..., None] * v


class QuaternionSpline:
    r"""A smooth rotation path through keys at given times, with continuous angular velocity.

    On each interval :math:`[t_i, t_{i+1}]` the rotation is
    :math:`R(t) = R_i \exp([\mathbf r(s)]_\times)`, :math:`s = (t - t_i)/\Delta t_i`,
    where :math:`\mathbf r(s)` is the cubic Hermite curve in rotation-vector
    space with :math:`\mathbf r(0) = 0`, :math:`\mathbf r(1) = \log(R_i^T R_{i+1})`,
    and end tangents chosen so that the body angular velocity at every key
    equals a three-point estimate from its neighbours (a Catmull-Rom rule for
    uneven spacing). The angular velocity is therefore continuous (C1). With
    two keys the spline is exactly slerp.

    Parameters
    ----------
    times : array_like, shape (n,)
        Strictly increasing, n >= 2.
    keys : Quaternion or array_like, shape (n, 4)
        Key orientations in (w, x, y, z) order (normalized; each is flipped to
        the hemisphere of its predecessor, so the spline passes through the
        rotations of the keys, possibly as -key).

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import Quaternion, QuaternionSpline
    >>> keys = Quaternion.from_euler([[0, 0, 0], [90, 0, 0], [90, 90, 0], [0, 90, 90]], "XYZ", degrees=True)
    >>> spline = QuaternionSpline([0, 1, 2, 4], keys)
    >>> bool(np.all(spline([0, 1, 2, 4]).same_rotation(keys)))
    True
    >>> spline(np.linspace(0, 4, 9)).shape
    (9,)
    """

    def __init__(self, times, keys):
        times = check_angles(times, "times")
        if times.ndim != 1 or times.size < 2:
            raise ValueError(f"times must be a 1-d array of at least 2 values, got shape {times.shape}")
        if np.any(np.diff(times) <= 0):
            raise ValueError("times must be strictly increasing")
        q = _as_quaternion(keys, "keys").array
        if q.shape != (times.size, 4):
            raise ValueError(f"keys must have shape ({times.size}, 4) to match times, got {q.shape}")
        q = q / check_nonzero(q, "keys", "quaternion")[..., None]
        q = q.copy()
        for i in range(1, len(q)):
            if np.dot(q[i - 1], q[i]) < 0:
                q[i] = -q[i]
        self.times = np.array(times, copy=True)
        self.times.flags.writeable = False
        self.keys = Quaternion._wrap(q)
        self._q = q
        dt = np.diff(times)
        conj = q[:-1] * np.array([1.0, -1.0, -1.0, -1.0])
        rel = quaternion_multiply(conj, q[1:])  # R_i^T R_{i+1}, w >= 0 by the flips
        self._rel = _rotvec_of_unit(rel)  # (n-1, 3)
        vel = self._rel / dt[:, None]  # constant body angular velocity of each segment's slerp
        omega = np.empty((len(q), 3))
        omega[0] = vel[0]
        omega[-1] = vel[-1]
        if len(q) > 2:
            w_in, w_out = dt[1:], dt[:-1]  # weights of the 3-point derivative on an uneven grid
            omega[1:-1] = (w_in[:, None] * vel[:-1] + w_out[:, None] * vel[1:]) / (w_in + w_out)[:, None]
        self._omega = omega
        self._dt = dt
        # Hermite tangents in each segment's rotation-vector space.
        self._m0 = omega[:-1] * dt[:, None]
        Jinv = np.linalg.inv(_right_jacobian(self._rel))
        self._m1 = np.einsum("nij,nj->ni", Jinv, omega[1:]) * dt[:, None]

    def _segment(self, t):
        t = check_angles(t, "t")
        lo, hi = self.times[0], self.times[-1]
        if np.any((t < lo) | (t > hi)):
            raise ValueError(f"t must lie within the spline's times [{lo:g}, {hi:g}]")
        idx = np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, len(self._dt) - 1)
        s = (t - self.times[idx]) / self._dt[idx]
        return t, idx, s

    def _r(self, idx, s):
        s = s[..., None]
        h01 = s * s * (3.0 - 2.0 * s)
        h10 = s * (1.0 - s) ** 2
        h11 = s * s * (s - 1.0)
        dh01 = 6.0 * s * (1.0 - s)
        dh10 = (1.0 - s) * (1.0 - 3.0 * s)
        dh11 = s * (3.0 * s - 2.0)
        r = h10 * self._m0[idx] + h01 * self._rel[idx] + h11 * self._m1[idx]
        dr = dh10 * self._m0[idx] + dh01 * self._rel[idx] + dh11 * self._m1[idx]
        return r, dr

    def __call__(self, t) -> Quaternion:
        """Orientation at time(s) t, as a Quaternion of shape t.shape."""
        t, idx, s = self._segment(t)
        r, _ = self._r(idx, s)
        half = np.zeros(r.shape[:-1] + (4,))
        half[..., 1:] = 0.5 * r
        return Quaternion._wrap(quaternion_multiply(self._q[idx], quaternion_exp(half)))

    def angular_velocity(self, t) -> np.ndarray:
        """Body-frame angular velocity (rad per unit time) at t, shape t.shape + (3,)."""
        t, idx, s = self._segment(t)
        r, dr = self._r(idx, s)
        return np.einsum("...ij,...j->...i", _right_jacobian(r), dr) / self._dt[idx][..., None]
