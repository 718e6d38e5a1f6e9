"""Input checks shared by every rotlab module.

Each ``check_*`` function takes a user value and an argument name, and either
returns a clean float array (a new array: inputs are never modified in place)
or raises ``TypeError`` / ``ValueError`` with a message that names the
argument, what was expected and what was given.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = [
    "as_float_array",
    "as_generator",
    "check_size",
    "check_angles",
    "check_vectors",
    "check_matrices",
    "check_rotation_matrices",
    "check_quaternion_array",
    "check_nonzero",
    "to_radians",
]

#: Default tolerance used when a rotation matrix is *required* as input.
ROTATION_ATOL = 1e-6


def _describe(value) -> str:
    """A short description of a value for error messages."""
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape} and dtype {value.dtype}"
    text = repr(value)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"{type(value).__name__} {text}"


def as_float_array(value, name: str) -> np.ndarray:
    """Convert ``value`` to a float64 array, refusing non-numeric input.

    A float64 array is returned as it is, not copied: rotlab never writes
    into the arrays these checks return (inputs are never modified).
    """
    if type(value) is np.ndarray and value.dtype == np.float64:
        return value
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError(f"{name} must be a number or an array of numbers, got {_describe(value)}")
    if np.iscomplexobj(value):
        raise TypeError(f"{name} must be real, got complex values ({_describe(value)})")
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(
            f"{name} must be a number or an array of numbers, got {_describe(value)}"
        ) from exc
    if arr.dtype == object:  # pragma: no cover - numpy raises above
        raise TypeError(f"{name} must be numeric, got {_describe(value)}")
    return arr


def _check_finite(arr: np.ndarray, name: str) -> None:
    # math.isfinite over a few numbers is cheaper than numpy's machinery.
    finite = all(map(math.isfinite, arr.flat)) if arr.size <= 16 else bool(np.isfinite(arr).all())
    if not finite:
        bad = "NaN" if np.any(np.isnan(arr)) else "infinite"
        raise ValueError(f"{name} must be finite, but it contains {bad} values")


def to_radians(arr: np.ndarray, degrees: bool) -> np.ndarray:
    """A new array in radians when ``degrees``, else ``arr`` itself."""
    if degrees is False:
        return arr
    if not isinstance(degrees, (bool, np.bool_)):
        raise TypeError(f"degrees must be True or False, got {_describe(degrees)}")
    return np.deg2rad(arr) if degrees else arr


def check_angles(angle, name: str = "angle", degrees: bool = False) -> np.ndarray:
    """A finite float array of angles (any shape), converted to radians."""
    arr = as_float_array(angle, name)
    _check_finite(arr, name)
    return to_radians(arr, degrees)


def check_vectors(v, name: str, size: int = 3) -> np.ndarray:
    """A finite float array of shape (..., size)."""
    arr = as_float_array(v, name)
    if arr.ndim == 0 or arr.shape[-1] != size:
        raise ValueError(
            f"{name} must have shape ({size},) or (..., {size}), got shape {arr.shape}"
        )
    _check_finite(arr, name)
    return arr


def norm(arr: np.ndarray) -> np.ndarray:
    """Euclidean norms along the last axis, exact also for tiny or huge entries.

    The fast sqrt(sum of squares) underflows for entries below ~1e-154 (and
    overflows above ~1e154); those rows are recomputed scaled by their largest
    entry.
    """
    n = np.sqrt(np.einsum("...i,...i->...", arr, arr))
    bad = ~((n > 1e-150) & (n < 1e150))
    if np.any(bad):
        sub = arr[bad] if n.ndim else arr
        m = np.max(np.abs(sub), axis=-1)
        safe = np.where(m > 0, m, 1.0)
        fixed = m * np.sqrt(np.einsum("...i,...i->...", sub / safe[..., None], sub / safe[..., None]))
        if n.ndim:
            n = n.copy()
            n[bad] = fixed
        else:
            n = fixed
    return n


def check_nonzero(arr: np.ndarray, name: str, what: str = "vector") -> np.ndarray:
    """Return the norms along the last axis, raising if any is zero."""
    norms = norm(arr)
    if np.any(norms == 0.0) or not np.all(np.isfinite(norms)):
        raise ValueError(f"{name} must be a non-zero {what}, got a zero {what}")
    return norms


def check_matrices(A, name: str, n: int | None = 3) -> np.ndarray:
    """A finite float array of shape (..., n, n); any square size if ``n`` is None."""
    arr = as_float_array(A, name)
    if arr.ndim < 2 or arr.shape[-1] != arr.shape[-2] or (n is not None and arr.shape[-1] != n):
        want = f"({n}, {n}) or (..., {n}, {n})" if n is not None else "(..., n, n)"
        raise ValueError(f"{name} must have shape {want}, got shape {arr.shape}")
    _check_finite(arr, name)
    return arr


def orthogonality_error(R: np.ndarray) -> np.ndarray:
    """max |R^T R - I| over each matrix of a stack (..., n, n)."""
    n = R.shape[-1]
    if n == 3 and R.ndim == 2:
        c = list(zip(*R.tolist()))  # the columns
        return np.float64(max(abs(sum(p * q for p, q in zip(c[a], c[b])) - (a == b)) for a in range(3) for b in range(a, 3)))
    if n == 3 and R.ndim > 2:
        # Written out: six column dot products, far faster than a stacked matmul.
        c = [[R[..., i, j] for i in range(3)] for j in range(3)]  # c[j][i] = column j, row i
        err = None
        for a in range(3):
            for b in range(a, 3):
                g = c[a][0] * c[b][0] + c[a][1] * c[b][1] + c[a][2] * c[b][2]
                if a == b:
                    g = g - 1.0
                g = np.abs(g)
                err = g if err is None else np.maximum(err, g)
        return err
    G = np.swapaxes(R, -1, -2) @ R
    G -= np.eye(n)
    return np.max(np.abs(G), axis=(-2, -1))


def det3(R: np.ndarray) -> np.ndarray:
    """Determinants of a stack of 3x3 matrices, written out (the triple product of the rows)."""
    if R.ndim == 2:
        (a0, a1, a2), (b0, b1, b2), (c0, c1, c2) = R.tolist()
        return a0 * (b1 * c2 - b2 * c1) - a1 * (b0 * c2 - b2 * c0) + a2 * (b0 * c1 - b1 * c0)
    a, b, c = R[..., 0, :], R[..., 1, :], R[..., 2, :]
    return (a[..., 0] * (b[..., 1] * c[..., 2] - b[..., 2] * c[..., 1])
            - a[..., 1] * (b[..., 0] * c[..., 2] - b[..., 2] * c[..., 0])
            + a[..., 2] * (b[..., 0] * c[..., 1] - b[..., 1] * c[..., 0]))


def check_rotation_matrices(R, name: str = "R", atol: float = ROTATION_ATOL) -> np.ndarray:
    """A stack of 3x3 matrices that are rotations to within ``atol``.

    Orthogonality is measured as max |R^T R - I| and the determinant must be
    positive. The message suggests :func:`rotlab.nearest_rotation`.
    """
    arr = check_matrices(R, name, 3)
    err = orthogonality_error(arr)
    if np.any(err > atol):
        worst = float(np.max(err))
        raise ValueError(
            f"{name} must be a rotation matrix (R^T R = I, det R = +1), but max|R^T R - I| = "
            f"{worst:.3g} exceeds {atol:g}; use rotlab.nearest_rotation({name}) to project it onto SO(3)"
        )
    det = det3(arr)
    if np.any(det <= 0):
        raise ValueError(
            f"{name} must be a rotation matrix with det R = +1, but det R = {float(np.min(det)):.6g} "
            f"(a reflection); use rotlab.nearest_rotation({name}) if you meant a rotation"
        )
    return arr


def check_quaternion_array(q, name: str = "q") -> np.ndarray:
    """A finite float array of shape (..., 4) in (w, x, y, z) order."""
    arr = as_float_array(q, name)
    if arr.ndim == 0 or arr.shape[-1] != 4:
        raise ValueError(
            f"{name} must have shape (4,) or (..., 4) in (w, x, y, z) order, got shape {arr.shape}"
        )
    _check_finite(arr, name)
    return arr


def check_bool(value, name: str) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {_describe(value)}")
    return bool(value)


def check_real_scalar(value, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        if isinstance(value, np.ndarray) and value.ndim == 0 and np.issubdtype(value.dtype, np.number):
            value = float(value)
        else:
            raise TypeError(f"{name} must be a real number, got {_describe(value)}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def as_generator(rng) -> np.random.Generator:
    """Turn None, an int seed or a Generator into a numpy Generator."""
    if rng is None or isinstance(rng, (int, np.integer)) and not isinstance(rng, bool):
        return np.random.default_rng(rng)
    if isinstance(rng, np.random.Generator):
        return rng
    raise TypeError(f"rng must be None, an int seed or a numpy.random.Generator, got {type(rng).__name__}")


def check_size(size) -> tuple:
    """A batch shape from None (a single value: ()), an int or a tuple of non-negative ints."""
    if size is None:
        return ()
    if isinstance(size, (str, bytes)):
        raise TypeError(f"size must be None, an int or a tuple of ints, got {size!r}")
    if isinstance(size, (int, np.integer)) and not isinstance(size, bool):
        size = (int(size),)
    try:
        size = tuple(int(s) for s in size)
    except TypeError:
        raise TypeError(f"size must be None, an int or a tuple of ints, got {size!r}") from None
    if any(s < 0 for s in size):
        raise ValueError(f"size must not be negative, got {size}")
    return size
