r"""Rotation about an arbitrary axis (lecture eqs. 11-15) and Euler's rotation theorem.

The lecture completes a unit axis :math:`\mathbf r` to an orthonormal basis
:math:`(\mathbf r, \mathbf s, \mathbf t)`, stacks it as the rows of
:math:`M` (so that :math:`M \mathbf r = \mathbf e_x`), and rotates about the
x axis in between:

.. math::

    R(\mathbf r, \alpha) = M^T R_x(\alpha) M \qquad \text{(eq. 12)}

which equals Rodrigues' formula
:math:`R = I + \sin\alpha\,K + (1 - \cos\alpha) K^2`, with :math:`K` the
cross-product matrix of :math:`\mathbf r`.
"""

from __future__ import annotations

import numpy as np

from . import _axis_angle_kernels as _k
from ._quaternion_kernels import canonical, matrix_to_quaternion, quaternion_axis_angle
from ._validation import check_angles, check_nonzero, check_rotation_matrices, check_vectors

__all__ = [
    "complete_basis",
    "axis_angle_to_matrix",
    "axis_angle_to_matrix_via_basis",
    "matrix_to_axis_angle",
    "cross_matrix",
]


def _unit_axis(axis, name: str = "axis") -> np.ndarray:
    axis = check_vectors(axis, name)
    n = check_nonzero(axis, name, "rotation axis" if name == "axis" else "vector")
    return axis / n[..., None]


def complete_basis(r) -> np.ndarray:
    r"""Complete a direction to a right-handed orthonormal basis, as the lecture does.

    Parameters
    ----------
    r : array_like, shape (..., 3)
        The direction (normalized here; must not be zero).

    Returns
    -------
    M : ndarray, shape (..., 3, 3)
        The matrix whose rows are r, s, t (eq. 11), where s comes from eq. 13
        (zero the smallest-magnitude component of r, swap the other two and
        negate the first of them), normalized by eq. 14, and t = r x s (eq. 15).
        M is a rotation: :math:`M M^T = I`, :math:`\det M = 1`, :math:`M r = e_x`.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> M = rotlab.complete_basis([0, 0, 2])
    >>> M                          # |r_x| is smallest: s = (0, -r_z, r_y)
    array([[ 0.,  0.,  1.],
           [ 0., -1.,  0.],
           [ 1.,  0.,  0.]])
    >>> bool(rotlab.is_rotation(M))
    True
    """
    return _k.complete_basis(_unit_axis(r, "r"))


def cross_matrix(v) -> np.ndarray:
    r"""The matrix :math:`[v]_\times` with :math:`[v]_\times w = v \times w`.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> rotlab.cross_matrix([1, 2, 3]) @ [4, 5, 6], np.cross([1, 2, 3], [4, 5, 6])
    (array([-3.,  6., -3.]), array([-3,  6, -3]))
    """
    return _k.cross_matrix(check_vectors(v, "v"))


def _broadcast_axis_angle(axis, angle, degrees):
    r = _unit_axis(axis)
    a = check_angles(angle, "angle", degrees)
    try:
        shape = np.broadcast_shapes(r.shape[:-1], a.shape)
    except ValueError:
        raise ValueError(f"axis of shape {r.shape} and angle of shape {a.shape} do not broadcast") from None
    return np.broadcast_to(r, shape + (3,)), np.broadcast_to(a, shape)


def axis_angle_to_matrix(axis, angle, degrees: bool = False) -> np.ndarray:
    r"""Rotation by ``angle`` about ``axis`` (right-hand rule), by Rodrigues' formula.

    .. math:: R = I + \sin\alpha\,K + (1 - \cos\alpha)\,K^2, \quad K = [\hat r]_\times

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Need not be unit, must not be zero.
    angle : float or array_like, shape (...)
        Radians unless ``degrees=True``.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> np.allclose(rotlab.axis_angle_to_matrix([0, 0, 5], 0.4), rotlab.rz(0.4))
    True
    >>> R = rotlab.axis_angle_to_matrix([1, 1, 1], 120, degrees=True)
    >>> np.round(R, 12) + 0.0      # permutes the axes x -> y -> z -> x
    array([[0., 0., 1.],
           [1., 0., 0.],
           [0., 1., 0.]])
    """
    return _k.rodrigues(*_broadcast_axis_angle(axis, angle, degrees))


def axis_angle_to_matrix_via_basis(axis, angle, degrees: bool = False) -> np.ndarray:
    r"""Rotation about ``axis`` the lecture's way: :math:`M^T R_x(\alpha) M` (eq. 12).

    M comes from :func:`complete_basis`; the result equals
    :func:`axis_angle_to_matrix` to rounding.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> axis = [1.0, 2.0, 2.0]
    >>> np.allclose(rotlab.axis_angle_to_matrix_via_basis(axis, 0.7),
    ...             rotlab.axis_angle_to_matrix(axis, 0.7))
    True
    """
    return _k.rotation_via_basis(*_broadcast_axis_angle(axis, angle, degrees))


def matrix_to_axis_angle(R, degrees: bool = False):
    r"""Axis and angle of a rotation matrix (Euler's rotation theorem).

    The axis is the eigenvector of R for eigenvalue 1; the angle is in
    [0, pi], and the axis is the one for which the rotation is right-handed.
    Computed through Shepperd's quaternion, accurate near 0 and near pi. For
    the identity the axis is x; at exactly pi, where (n, pi) and (-n, pi) are
    the same rotation, the axis with its first non-zero component positive.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (``ValueError`` otherwise; see :func:`rotlab.nearest_rotation`).

    Returns
    -------
    axis : ndarray, shape (..., 3)
    angle : float or ndarray, shape (...)

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> axis, angle = rotlab.matrix_to_axis_angle(rotlab.ry(-0.5))
    >>> np.round(axis, 12), round(angle, 12)
    (array([ 0., -1.,  0.]), 0.5)
    >>> R = rotlab.random_rotation(rng=1)
    >>> axis, angle = rotlab.matrix_to_axis_angle(R)
    >>> np.allclose(R @ axis, axis)     # the axis is fixed by R
    True
    """
    R = check_rotation_matrices(R, "R")
    axis, angle = quaternion_axis_angle(canonical(matrix_to_quaternion(R)))
    if degrees:
        angle = np.rad2deg(angle)
    return axis, (float(angle) if np.ndim(angle) == 0 else angle)
