r"""Euler and Tait-Bryan angles, and the lecture's camera convention (eqs. 6-10).

A sequence is a 3-letter string over x, y, z with no axis twice in a row:
the 6 classic (proper) Euler sequences zxz, xyx, yzy, zyz, xzx, yxy and the
6 Tait-Bryan sequences xyz, yzx, zxy, xzy, zyx, yxz.

* lower case is **extrinsic** (the axes stay fixed in space): for "xyz" with
  angles (a, b, c), :math:`R = R_z(c) R_y(b) R_x(a)`; the first angle is
  applied first.
* upper case is **intrinsic** (each rotation turns about the already rotated
  axes): for "XYZ", :math:`R = R_x(a) R_y(b) R_z(c)`.
* mixed case ("xYz") is an error. This is scipy's rule.

So intrinsic "XYZ" with (a, b, c) equals extrinsic "zyx" with (c, b, a).

The camera of the lecture turns by head h about y, pitch p about x and roll r
about z, in that order about the fixed axes (extrinsic "yxz"):
:math:`E(h, p, r) = R_z(r) R_x(p) R_y(h)` (eq. 7).

Angle ranges returned: first and third angle in [-pi, pi]; the middle angle
in [0, pi] for classic sequences and in [-pi/2, pi/2] for Tait-Bryan ones.
Where the middle angle is at its lock value (gimbal lock) only the sum or
difference of the other two is determined: the third angle is set to 0, a
:class:`GimbalLockWarning` is issued, and the angles still rebuild R.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from ._validation import _describe, check_angles, check_rotation_matrices, check_vectors
from .basic import axis_rotation

__all__ = [
    "GimbalLockWarning",
    "euler_to_matrix",
    "matrix_to_euler",
    "euler_to_quaternion",
    "quaternion_to_euler",
    "camera_matrix",
    "camera_angles",
    "CLASSIC_SEQUENCES",
    "TAIT_BRYAN_SEQUENCES",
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


def _parse_seq(seq):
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


def _check_euler_angles(angles, degrees) -> np.ndarray:
    return check_angles(check_vectors(angles, "angles"), "angles", degrees)


def _extrinsic(angles: np.ndarray, seq: str):
    """Axes and angles in extrinsic order (the first applied first)."""
    axes, intrinsic = _parse_seq(seq)
    if intrinsic:
        return axes[::-1], angles[..., ::-1]
    return axes, angles


def euler_to_matrix(angles, seq: str, degrees: bool = False) -> np.ndarray:
    r"""Rotation matrix of Euler angles.

    Parameters
    ----------
    angles : array_like, shape (3,) or (..., 3)
        The three angles in the order of ``seq``.
    seq : str
        One of the 12 sequences, lower case extrinsic, upper case intrinsic
        (see the module docstring).
    degrees : bool

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> a, b, c = 0.1, 0.2, 0.3
    >>> np.allclose(rotlab.euler_to_matrix([a, b, c], "XYZ"), rotlab.rx(a) @ rotlab.ry(b) @ rotlab.rz(c))
    True
    >>> np.allclose(rotlab.euler_to_matrix([a, b, c], "xyz"), rotlab.rz(c) @ rotlab.ry(b) @ rotlab.rx(a))
    True
    >>> np.allclose(rotlab.euler_to_matrix([a, b, c], "XYZ"), rotlab.euler_to_matrix([c, b, a], "zyx"))
    True
    >>> rotlab.euler_to_matrix(np.zeros((5, 3)), "ZXZ").shape
    (5, 3, 3)
    """
    ang = _check_euler_angles(angles, degrees)
    axes, ang = _extrinsic(ang, seq)
    if ang.ndim == 1:
        return _euler_to_matrix_single(axes, ang.tolist())
    R = axis_rotation(axes[0], ang[..., 0])
    for axis, a in ((axes[1], ang[..., 1]), (axes[2], ang[..., 2])):
        # Left-multiplying by a basic rotation mixes only two rows (a Givens rotation).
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


def euler_to_quaternion(angles, seq: str, degrees: bool = False) -> np.ndarray:
    """Unit quaternions (..., 4), (w, x, y, z), of Euler angles (product of axis quaternions)."""
    from .quaternion import quaternion_multiply

    ang = _check_euler_angles(angles, degrees)
    axes, ang = _extrinsic(ang, seq)
    q = None
    for axis, a in zip(axes, np.moveaxis(ang, -1, 0)):
        e = np.zeros(a.shape + (4,))
        e[..., 0] = np.cos(0.5 * a)
        e[..., 1 + axis] = np.sin(0.5 * a)
        q = e if q is None else quaternion_multiply(e, q)  # later rotations on the left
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
    axes, intrinsic = _parse_seq(seq)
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


def matrix_to_euler(R, seq: str, degrees: bool = False) -> np.ndarray:
    r"""Euler angles of rotation matrices, for any of the 24 sequences.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (``ValueError`` otherwise; see :func:`rotlab.nearest_rotation`).
    seq : str
        Lower case extrinsic, upper case intrinsic.
    degrees : bool

    Returns
    -------
    ndarray, shape (..., 3)
        First and third angle in [-pi, pi]; middle in [0, pi] (classic) or
        [-pi/2, pi/2] (Tait-Bryan).

    Warns
    -----
    GimbalLockWarning
        Where the middle angle is at its lock value; the third angle is then 0.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> R = rotlab.euler_to_matrix([30, 40, 50], "ZXZ", degrees=True)
    >>> np.round(rotlab.matrix_to_euler(R, "ZXZ", degrees=True), 10)
    array([30., 40., 50.])

    At gimbal lock one angle is lost, but the angles found still rebuild R:

    >>> import warnings
    >>> R = rotlab.euler_to_matrix([30, 90, 50], "xyz", degrees=True)
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     angles = rotlab.matrix_to_euler(R, "xyz", degrees=True)
    >>> np.round(angles, 10), caught[0].category.__name__
    (array([-20.,  90.,   0.]), 'GimbalLockWarning')
    >>> np.allclose(rotlab.euler_to_matrix(angles, "xyz", degrees=True), R)
    True
    """
    from .quaternion import matrix_to_quaternion

    R = check_rotation_matrices(R, "R")
    _parse_seq(seq)
    return quaternion_to_euler(matrix_to_quaternion(R), seq, degrees=degrees)


def camera_matrix(h, p, r, degrees: bool = False) -> np.ndarray:
    r"""The camera rotation :math:`E(h, p, r) = R_z(r) R_x(p) R_y(h)` (eq. 7).

    Head h turns about y (shaking the head), pitch p about x (nodding), roll r
    about z (the viewing direction is -z). The same as
    ``euler_to_matrix([h, p, r], "yxz")``.

    Parameters
    ----------
    h, p, r : float or array_like
        Broadcast against each other; radians unless ``degrees=True``.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> h, p, r = 0.3, -0.2, 0.5
    >>> ch, sh, cp, sp, cr, sr = np.cos(h), np.sin(h), np.cos(p), np.sin(p), np.cos(r), np.sin(r)
    >>> E = [[cr*ch - sr*sp*sh, -sr*cp, cr*sh + sr*sp*ch],     # eq. 7, written out
    ...      [sr*ch + cr*sp*sh,  cr*cp, sr*sh - cr*sp*ch],
    ...      [-cp*sh,            sp,    cp*ch]]
    >>> np.allclose(rotlab.camera_matrix(h, p, r), E)
    True
    """
    hh = check_angles(h, "h", degrees)
    pp = check_angles(p, "p", degrees)
    rr = check_angles(r, "r", degrees)
    try:
        angles = np.stack(np.broadcast_arrays(hh, pp, rr), axis=-1)
    except ValueError:
        raise ValueError(f"h, p, r must broadcast, got shapes {hh.shape}, {pp.shape}, {rr.shape}") from None
    return euler_to_matrix(angles, "yxz")


def camera_angles(R, degrees: bool = False) -> np.ndarray:
    r"""Head, pitch and roll (h, p, r) of a camera rotation, with p in [-pi/2, pi/2] (eqs. 8-10).

    Mathematically :math:`h = \operatorname{atan2}(-R_{31}, R_{33})`,
    :math:`p = \arcsin R_{32}`, :math:`r = \operatorname{atan2}(-R_{12}, R_{22})`.
    They are evaluated in a form that keeps full precision near p = +-90
    degrees (where arcsin loses half the digits); at gimbal lock
    (:math:`\cos p = 0`) r is set to 0 and a :class:`GimbalLockWarning` is issued.

    Returns
    -------
    ndarray, shape (..., 3)
        ``h, p, r = camera_angles(R)``.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> R = rotlab.camera_matrix(0.3, -0.2, 0.5)
    >>> np.round(rotlab.camera_angles(R), 12)
    array([ 0.3, -0.2,  0.5])
    >>> h = np.arctan2(-R[2, 0], R[2, 2]); p = np.arcsin(R[2, 1]); r = np.arctan2(-R[0, 1], R[1, 1])
    >>> np.allclose([h, p, r], rotlab.camera_angles(R))          # eqs. 8-10 as written
    True
    """
    from .quaternion import matrix_to_quaternion

    R = check_rotation_matrices(R, "R")
    return quaternion_to_euler(matrix_to_quaternion(R), "yxz", degrees=degrees)
