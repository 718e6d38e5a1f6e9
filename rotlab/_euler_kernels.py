r"""Array kernels of Euler angles (no checks of the angle arrays; the sequence is parsed here).

A sequence is a 3-letter string over x, y, z (see :mod:`rotlab.euler` for
the conventions: lower case extrinsic, upper case intrinsic). The kernels
take float arrays in radians of shape (..., 3) and broadcast over leading
batch dimensions. This layer imports :mod:`rotlab.basic` (rotations about
the coordinate axes) and :mod:`rotlab._quaternion_kernels` (the Hamilton
product), and is used by :mod:`rotlab.euler` and :class:`rotlab.Quaternion`.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from ._quaternion_kernels import quaternion_multiply
from ._validation import _describe
from .basic import axis_rotation

__all__ = [
    "CLASSIC_SEQUENCES",
    "TAIT_BRYAN_SEQUENCES",
    "GIMBAL_LOCK_TOLERANCE",
    "GimbalLockWarning",
    "parse_seq",
    "extrinsic",
    "euler_to_matrix",
    "euler_to_quaternion",
    "quaternion_to_euler",
]

CLASSIC_SEQUENCES = ("zxz", "xyx", "yzy", "zyz", "xzx", "yxy")
TAIT_BRYAN_SEQUENCES = ("xyz", "yzx", "zxy", "xzy", "zyx", "yxz")

#: The middle angle counts as locked within this many radians (about ten ulps of pi/2)
#: of its lock value: a matrix built at lock lands within a few ulps. Just off lock
#: the general formulas still rebuild R to rounding, so nothing wider is snapped
#: (scipy's 1e-7 would move the rebuilt matrix by up to ~1e-7).
GIMBAL_LOCK_TOLERANCE = 2e-15

_AXIS = {"x": 0, "y": 1, "z": 2}


class GimbalLockWarning(UserWarning):
    """The middle Euler angle is at +-90 deg (Tait-Bryan) or 0/180 deg (classic):
    the first and third axes coincide and one angle was set to 0."""


GimbalLockWarning.__module__ = "rotlab.euler"  # where users import it from


def parse_seq(seq):
    """Return (extrinsic axis indices in order of application, intrinsic?)."""
    if not isinstance(seq, str):
        raise TypeError(f"seq must be a 3-letter string such as 'xyz' or 'ZXZ', got {_describe(seq)}")
    if len(seq) != 3 or any(c not in "xyzXYZ" for c in seq):
        raise ValueError(f"seq must be 3 letters from x, y, z (e.g. 'xyz', 'ZXZ'), got {seq!r}")
    if not (seq.islower() or seq.isupper()):
        raise ValueError(
            f"seq must be all lower case (extrinsic) or all upper case (intrinsic), got the mixed-case {seq!r}"
        )
    low = seq.lower()
    if low[0] == low[1] or low[1] == low[2]:
        raise ValueError(
            f"seq must not repeat an axis in consecutive positions, got {seq!r}; "
            f"valid sequences are {', '.join(CLASSIC_SEQUENCES + TAIT_BRYAN_SEQUENCES)}"
        )
    intrinsic = seq.isupper()
    axes = [_AXIS[c] for c in low]
    return axes, intrinsic


def extrinsic(angles: np.ndarray, seq: str):
    """Axes and angles in extrinsic order (the first applied first)."""
    axes, intrinsic = parse_seq(seq)
    if intrinsic:
        return axes[::-1], angles[..., ::-1]
    return axes, angles


def euler_to_matrix(angles: np.ndarray, seq: str) -> np.ndarray:
    r"""Rotation matrices of Euler angles (..., 3) in radians for ``seq``.

    Extrinsic "abc" with angles (a, b, c) is :math:`R_c(c) R_b(b) R_a(a)`,
    intrinsic "ABC" is :math:`R_A(a) R_B(b) R_C(c)`, the same product read
    the other way. Built from the first factor by left-multiplying with each
    basic rotation, which mixes only two rows (a Givens rotation).
    """
    axes, ang = extrinsic(angles, seq)
    if ang.ndim == 1:
        return _euler_to_matrix_single(axes, ang.tolist())
    R = axis_rotation(axes[0], ang[..., 0])
    for axis, a in ((axes[1], ang[..., 1]), (axes[2], ang[..., 2])):
        i, j = (axis + 1) % 3, (axis + 2) % 3
        c = np.cos(a)[..., None]
        s = np.sin(a)[..., None]
        ri, rj = R[..., i, :].copy(), R[..., j, :]
        R[..., i, :] = c * ri - s * rj
        R[..., j, :] = s * ri + c * rj
    return R


def _euler_to_matrix_single(axes, angles) -> np.ndarray:
    """The same Givens updates as the batched path, on Python floats (one rotation)."""
    R = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    for axis, a in zip(axes, angles):
        i, j = (axis + 1) % 3, (axis + 2) % 3
        c, s = math.cos(a), math.sin(a)
        ri, rj = R[i], R[j]
        R[i] = [c * p - s * q for p, q in zip(ri, rj)]
        R[j] = [s * p + c * q for p, q in zip(ri, rj)]
    return np.array(R)


def euler_to_quaternion(angles: np.ndarray, seq: str) -> np.ndarray:
    r"""Unit quaternions (..., 4), (w, x, y, z), of Euler angles (..., 3) in radians.

    The product of the three axis quaternions
    :math:`(\cos\frac a2, \sin\frac a2\,\mathbf e_k)` (eq. 34), later rotations on the left.
    """
    axes, ang = extrinsic(angles, seq)
    q = None
    for axis, a in zip(axes, np.moveaxis(ang, -1, 0)):
        e = np.zeros(a.shape + (4,))
        e[..., 0] = np.cos(0.5 * a)
        e[..., 1 + axis] = np.sin(0.5 * a)
        q = e if q is None else quaternion_multiply(e, q)
    return q


def _wrap_pi(a, where=np.where):
    """Angles (from a sum or difference of two atan2) into [-pi, pi]."""
    a = where(a < -math.pi, a + 2 * math.pi, a)
    return where(a > math.pi, a - 2 * math.pi, a)


def quaternion_to_euler(q, seq: str, degrees: bool = False, stacklevel: int = 2) -> np.ndarray:
    """Euler angles (..., 3) of quaternions (..., 4) (need not be unit).

    The direct method of Bernardes & Viollet (2022), as used by scipy: for
    each sequence the quaternion's components are permuted so that the middle
    angle is 2 atan2(.., ..) and the outer ones are sums and differences of
    two half angles, all by atan2, well conditioned everywhere.
    """
    axes, intrinsic = parse_seq(seq)
    q = np.asarray(q, dtype=float)
    extrinsic_axes = axes[::-1] if intrinsic else axes
    i, j, k = extrinsic_axes
    symmetric = i == k
    if symmetric:
        k = 3 - i - j
    sign = (i - j) * (j - k) * (k - i) // 2  # +1 for a cyclic permutation of xyz, -1 otherwise

    if q.ndim == 1:  # one rotation: the same formulas on Python floats
        comps = q.tolist()
        ops = (math.atan2, math.hypot, lambda c, a, b: a if c else b, bool)
    else:
        comps = [q[..., n] for n in range(4)]
        ops = (np.arctan2, np.hypot, np.where, np.any)
    atan2, hypot, where, anyof = ops
    w, qi, qj, qk = comps[0], comps[1 + i], comps[1 + j], comps[1 + k] * sign
    if symmetric:
        a, b, c, d = w, qi, qj, qk
    else:
        a, b, c, d = w - qj, qi + qk, qj + w, qk - qi

    middle = 2.0 * atan2(hypot(c, d), hypot(a, b))  # in [0, pi]
    half_sum = atan2(b, a)
    half_diff = atan2(d, c)
    first = half_sum - half_diff
    third = half_sum + half_diff

    lock0 = abs(middle) <= GIMBAL_LOCK_TOLERANCE
    lock_pi = abs(middle - math.pi) <= GIMBAL_LOCK_TOLERANCE
    locked = lock0 | lock_pi
    if anyof(locked):
        # Only first + third (lock0) or third - first (lock_pi) is determined.
        # Set the user's third angle to 0: for an intrinsic sequence that is
        # the extrinsic first angle.
        if intrinsic:
            first = where(locked, 0.0, first)
            third = where(lock0, 2.0 * half_sum, where(lock_pi, 2.0 * half_diff, third))
        else:
            third = where(locked, 0.0, third)
            first = where(lock0, 2.0 * half_sum, where(lock_pi, -2.0 * half_diff, first))
        n, total = (1, 1) if q.ndim == 1 else (int(np.count_nonzero(locked)), locked.size)
        warnings.warn(
            f"gimbal lock in {n} of {total} rotation(s) for seq {seq!r}: the first and third "
            "axes coincide, so only their combined angle is determined; the third angle was set to 0",
            GimbalLockWarning,
            stacklevel=stacklevel + 1,
        )
    if not symmetric:
        third = third * sign
        middle = middle - 0.5 * math.pi
    if intrinsic:
        first, third = third, first
    first, third = _wrap_pi(first, where), _wrap_pi(third, where)
    out = np.array([first, middle, third]) if q.ndim == 1 else np.stack([first, middle, third], axis=-1)
    if degrees:
        out = np.rad2deg(out)
    return out
