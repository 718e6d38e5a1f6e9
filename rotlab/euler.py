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

import numpy as np

from . import _euler_kernels as _k
from ._euler_kernels import (
    CLASSIC_SEQUENCES,
    GIMBAL_LOCK_TOLERANCE,  # noqa: F401  (rotlab.euler.GIMBAL_LOCK_TOLERANCE, as before)
    TAIT_BRYAN_SEQUENCES,
    GimbalLockWarning,
    parse_seq,
    quaternion_to_euler,
)
from ._quaternion_kernels import matrix_to_quaternion
from ._validation import check_angles, check_rotation_matrices, check_vectors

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


def _check_euler_angles(angles, degrees) -> np.ndarray:
    return check_angles(check_vectors(angles, "angles"), "angles", degrees)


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
    return _k.euler_to_matrix(_check_euler_angles(angles, degrees), seq)


def euler_to_quaternion(angles, seq: str, degrees: bool = False) -> np.ndarray:
    """Unit quaternions (..., 4), (w, x, y, z), of Euler angles (the product of the axis quaternions).

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.euler import euler_to_quaternion
    >>> np.round(euler_to_quaternion([0, 0, 90], "xyz", degrees=True), 4)
    array([0.7071, 0.    , 0.    , 0.7071])
    """
    return _k.euler_to_quaternion(_check_euler_angles(angles, degrees), seq)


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
    R = check_rotation_matrices(R, "R")
    parse_seq(seq)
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
    R = check_rotation_matrices(R, "R")
    return quaternion_to_euler(matrix_to_quaternion(R), "yxz", degrees=degrees)
