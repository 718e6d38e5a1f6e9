r"""The orthogonal group O(n) and the rotation group SO(n) (lecture eqs. 1-2).

.. math::

    O(n) = \{A \in \mathbb{R}^{n \times n} \mid A^T A = A A^T = I_n\}, \qquad
    SO(n) = \{A \in O(n) \mid \det A = 1\}
"""

from __future__ import annotations

import numpy as np

from ._quaternion_kernels import draw_unit_quaternions, quaternion_to_matrix
from ._validation import as_generator, check_matrices, check_size, orthogonality_error

__all__ = ["is_orthogonal", "is_rotation", "nearest_rotation", "random_rotation", "as_generator"]


def _check_atol(atol) -> float:
    if isinstance(atol, bool) or not np.isscalar(atol) or not np.isreal(atol):
        raise TypeError(f"atol must be a non-negative real number, got {atol!r}")
    atol = float(atol)
    if not np.isfinite(atol) or atol < 0:
        raise ValueError(f"atol must be a finite non-negative number, got {atol}")
    return atol


def is_orthogonal(A, atol: float = 1e-9):
    r"""Test whether A is orthogonal, :math:`A^T A = I` (eq. 1).

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        One square matrix or a stack of them.
    atol : float
        Largest allowed entry of :math:`|A^T A - I|`.

    Returns
    -------
    bool or ndarray of bool, shape (...)

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> bool(rotlab.is_orthogonal(np.diag([1.0, -1.0, 1.0])))  # a reflection is orthogonal
    True
    >>> bool(rotlab.is_orthogonal([[1.0, 1.0], [0.0, 1.0]]))    # a shear is not
    False
    """
    atol = _check_atol(atol)
    A = check_matrices(A, "A", n=None)
    result = orthogonality_error(A) <= atol
    return result if result.ndim else bool(result)


def is_rotation(A, atol: float = 1e-9):
    r"""Test whether A is a rotation, :math:`A \in SO(n)`: orthogonal with det = +1 (eq. 2).

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> bool(rotlab.is_rotation(rotlab.rz(0.3)))
    True
    >>> bool(rotlab.is_rotation(np.diag([1.0, 1.0, -1.0])))  # det = -1: a reflection
    False
    >>> rotlab.is_rotation(np.stack([np.eye(3), -np.eye(3)]))
    array([ True, False])
    """
    atol = _check_atol(atol)
    A = check_matrices(A, "A", n=None)
    result = (orthogonality_error(A) <= atol) & (np.abs(np.linalg.det(A) - 1.0) <= max(atol, 1e-12) * A.shape[-1])
    return result if result.ndim else bool(result)


def nearest_rotation(A) -> np.ndarray:
    r"""The rotation matrix closest to A in the Frobenius norm (SVD projection onto SO(3)).

    With :math:`A = U \Sigma V^T`, the answer is
    :math:`U \operatorname{diag}(1, 1, \det(U V^T)) V^T`.

    Parameters
    ----------
    A : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> R = rotlab.nearest_rotation(0.5 * rotlab.rx(1.0) + 0.5 * rotlab.ry(1.0))
    >>> bool(rotlab.is_rotation(R))
    True
    >>> np.allclose(rotlab.nearest_rotation(rotlab.rz(0.2)), rotlab.rz(0.2))
    True
    """
    A = check_matrices(A, "A", n=3)
    U, _, Vt = np.linalg.svd(A)
    d = np.sign(np.linalg.det(U @ Vt))
    d = np.where(d == 0, 1.0, d)
    U[..., :, 2] *= d[..., None]
    return U @ Vt


def random_unit_quaternions(size=None, rng=None) -> np.ndarray:
    """Uniformly distributed unit quaternions (w, x, y, z), shape size + (4,)."""
    return draw_unit_quaternions(as_generator(rng), check_size(size))


def random_rotation(size=None, rng=None) -> np.ndarray:
    """Rotation matrices drawn uniformly (Haar measure) from SO(3).

    Parameters
    ----------
    size : None, int or tuple of ints
        None gives one matrix of shape (3, 3); otherwise shape size + (3, 3).
    rng : None, int or numpy.random.Generator
        Seed or generator, for reproducible draws.

    Examples
    --------
    >>> import rotlab
    >>> R = rotlab.random_rotation(5, rng=0)
    >>> R.shape, bool(rotlab.is_rotation(R).all())
    ((5, 3, 3), True)
    """
    return quaternion_to_matrix(random_unit_quaternions(size, rng))
