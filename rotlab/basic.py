r"""Basic rotations about the coordinate axes (lecture eqs. 3-5).

A positive angle turns counter-clockwise when the axis points at the viewer
(right-hand rule).

.. math::

    R_x(\varphi) = \begin{pmatrix} 1 & 0 & 0 \\ 0 & \cos\varphi & -\sin\varphi \\
    0 & \sin\varphi & \cos\varphi \end{pmatrix}
"""

from __future__ import annotations

import numpy as np

from ._validation import check_angles

__all__ = ["rx", "ry", "rz", "axis_rotation"]

_AXES = {"x": 0, "y": 1, "z": 2}


def axis_rotation(axis: int, angle: np.ndarray) -> np.ndarray:
    """Rotation matrices about coordinate axis 0, 1 or 2 for radian angles (no checks)."""
    c = np.cos(angle)
    s = np.sin(angle)
    out = np.zeros(np.shape(angle) + (3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    out[..., axis, axis] = 1.0
    out[..., i, i] = c
    out[..., j, j] = c
    out[..., i, j] = -s
    out[..., j, i] = s
    return out


def rx(angle, degrees: bool = False) -> np.ndarray:
    r"""Rotation about the x axis, :math:`R_x(\varphi)` (eq. 3).

    Parameters
    ----------
    angle : float or array_like
        Rotation angle(s), radians unless ``degrees=True``.
    degrees : bool

    Returns
    -------
    ndarray, shape (3, 3) or angle.shape + (3, 3)

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> np.round(rotlab.rx(90, degrees=True) @ [0, 1, 0], 12)  # y turns to z
    array([0., 0., 1.])
    >>> rotlab.rx([0.1, 0.2, 0.3]).shape
    (3, 3, 3)
    """
    return axis_rotation(0, check_angles(angle, "angle", degrees))


def ry(angle, degrees: bool = False) -> np.ndarray:
    r"""Rotation about the y axis, :math:`R_y(\varphi)` (eq. 4).

    Note the sign pattern: :math:`+\sin\varphi` sits in row 1, column 3.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> np.round(rotlab.ry(90, degrees=True) @ [0, 0, 1], 12)  # z turns to x
    array([1., 0., 0.])
    """
    return axis_rotation(1, check_angles(angle, "angle", degrees))


def rz(angle, degrees: bool = False) -> np.ndarray:
    r"""Rotation about the z axis, :math:`R_z(\varphi)` (eq. 5).

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> np.round(rotlab.rz(90, degrees=True) @ [1, 0, 0], 12)  # x turns to y
    array([0., 1., 0.])
    """
    return axis_rotation(2, check_angles(angle, "angle", degrees))
