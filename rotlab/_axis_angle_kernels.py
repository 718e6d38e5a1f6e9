r"""Array kernels of the axis-angle representation (no input checks).

The layer below :mod:`rotlab.axis_angle`, :mod:`rotlab._quaternion_kernels` and
:mod:`rotlab.interpolation`: every function takes float arrays that are already
checked (unit axes of shape (..., 3), angles in radians) and broadcasts over
leading batch dimensions. It imports only :mod:`rotlab.basic` (the rotation
about a coordinate axis) and :mod:`rotlab._validation` (the exact norm).
"""

from __future__ import annotations

import numpy as np

from ._validation import norm
from .basic import axis_rotation

__all__ = ["cross_matrix", "basis_second_vector", "complete_basis", "rodrigues", "rotation_via_basis"]


def cross_matrix(v: np.ndarray) -> np.ndarray:
    r"""The matrices :math:`[v]_\times` of vectors v (..., 3), with :math:`[v]_\times w = v \times w`."""
    K = np.zeros(v.shape[:-1] + (3, 3))
    K[..., 0, 1] = -v[..., 2]
    K[..., 0, 2] = v[..., 1]
    K[..., 1, 0] = v[..., 2]
    K[..., 1, 2] = -v[..., 0]
    K[..., 2, 0] = -v[..., 1]
    K[..., 2, 1] = v[..., 0]
    return K


def basis_second_vector(r: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to each unit r (..., 3), by the lecture's eqs. 13 and 14.

    Eq. 13 zeroes the smallest-magnitude component of r, swaps the other two
    and negates the first of them (ties go to the earlier case: x, then y);
    eq. 14 normalizes the result.
    """
    a = np.abs(r)
    case = np.where((a[..., 0] <= a[..., 1]) & (a[..., 0] <= a[..., 2]), 0,
                    np.where(a[..., 1] <= a[..., 2], 1, 2))
    rx_, ry_, rz_ = r[..., 0], r[..., 1], r[..., 2]
    zero = np.zeros_like(rx_)
    s = np.where(
        (case == 0)[..., None], np.stack([zero, -rz_, ry_], axis=-1),
        np.where((case == 1)[..., None], np.stack([-rz_, zero, rx_], axis=-1),
                 np.stack([-ry_, rx_, zero], axis=-1)))
    return s / norm(s)[..., None]   # eq. 14


def complete_basis(r: np.ndarray) -> np.ndarray:
    """The rotation M (..., 3, 3) with rows r, s, t (eq. 11) for unit r: s from eqs. 13-14, t = r x s (eq. 15)."""
    s = basis_second_vector(r)
    return np.stack([r, s, np.cross(r, s)], axis=-2)


def rodrigues(r: np.ndarray, angle: np.ndarray) -> np.ndarray:
    r"""Rodrigues' formula :math:`R = I + \sin\alpha\,K + (1 - \cos\alpha)\,K^2`, :math:`K = [r]_\times`.

    For unit axes r (..., 3) and angles (...) of the same batch shape;
    :math:`1 - \cos\alpha` is computed as :math:`2\sin^2(\alpha/2)`, without cancellation.
    """
    K = cross_matrix(r)
    s = np.sin(angle)[..., None, None]
    one_minus_cos = (2.0 * np.sin(0.5 * angle) ** 2)[..., None, None]
    return np.eye(3) + s * K + one_minus_cos * (K @ K)


def rotation_via_basis(r: np.ndarray, angle: np.ndarray) -> np.ndarray:
    r"""The lecture's :math:`R(\mathbf r, \alpha) = M^T R_x(\alpha) M` (eq. 12), M from :func:`complete_basis`."""
    M = complete_basis(r)
    return np.swapaxes(M, -1, -2) @ axis_rotation(0, angle) @ M
