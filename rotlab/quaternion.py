r"""Quaternions in the lecture's order (w, x, y, z), scalar first (eqs. 16-38).

A quaternion :math:`\hat q = (q_s, \mathbf q_v) = q_s + i q_x + j q_y + k q_z`
is stored as the array ``[w, x, y, z] = [q_s, q_x, q_y, q_z]``. Note that
scipy's default order is (x, y, z, w); rotlab's is always (w, x, y, z).

The units satisfy :math:`i^2 = j^2 = k^2 = ijk = -1` (eq. 17). A unit
quaternion :math:`(\cos\frac\varphi2, \sin\frac\varphi2\,\mathbf r)` rotates
vectors by :math:`\varphi` about the unit axis :math:`\mathbf r` (eq. 34) via
:math:`\mathbf x \mapsto \hat q\,(0, \mathbf x)\,\hat q^*` (eq. 37); ``q`` and
``-q`` give the same rotation (the double cover).

The module-level array functions (``quaternion_multiply``, ...) do no input
checks and are what :class:`Quaternion` is built on.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from ._validation import (
    _describe,
    check_angles,
    check_nonzero,
    check_quaternion_array,
    check_real_scalar,
    check_rotation_matrices,
    check_vectors,
    norm as _norm,
)

__all__ = [
    "Quaternion",
    "quaternion_multiply",
    "quaternion_to_matrix",
    "matrix_to_quaternion",
    "rotate_vectors",
    "axis_angle_to_quaternion",
    "quaternion_exp",
    "quaternion_log",
]


# --------------------------------------------------------------------------
# Array kernels (no checks; float arrays of shape (..., 4) in (w, x, y, z)).
# --------------------------------------------------------------------------

#: Rows per block in the element-wise kernels (8192 measured best of 2048-32768): the temporaries of a block stay in
#: cache (and below malloc's mmap threshold), about 3x faster for 10^5 rotations.
_CHUNK = 8192

def quaternion_multiply(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product p q of arrays (..., 4), eqs. 23-26 (broadcasting)."""
    if p.ndim == 1 and q.ndim == 1:
        pw, px, py, pz = p.tolist()
        qw, qx, qy, qz = q.tolist()
        return np.array([
            pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
        ])
    pw, px, py, pz = p[..., 0], p[..., 1], p[..., 2], p[..., 3]
    qw, qx, qy, qz = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    out = np.empty(np.broadcast_shapes(p.shape, q.shape))
    out[..., 0] = pw * qw - px * qx - py * qy - pz * qz
    out[..., 1] = pw * qx + px * qw + py * qz - pz * qy
    out[..., 2] = pw * qy - px * qz + py * qw + pz * qx
    out[..., 3] = pw * qz + px * qy - py * qx + pz * qw
    return out


class _NormOutOfRange(Exception):
    """A squared norm that is zero, subnormal or overflows: normalize robustly first."""


def _two_over_n2(w, x, y, z, checked):
    """2 / n(q)^2 for floats or arrays; with ``checked``, raise _NormOutOfRange where
    the squared norm is not a normal float (so the kernels need no separate pass)."""
    n2 = w * w + x * x + y * y + z * z
    if checked:
        ok = (1e-300 < n2 < 1e300) if isinstance(n2, float) else bool(((n2 > 1e-300) & (n2 < 1e300)).all())
        if not ok:
            raise _NormOutOfRange
    return 2.0 / n2


def _matrix_entries(w, x, y, z, checked=False):
    """The nine entries of the rotation matrix of (w, x, y, z), row by row (floats or arrays)."""
    s = _two_over_n2(w, x, y, z, checked)
    xs, ys, zs = x * s, y * s, z * s
    wx, wy, wz = w * xs, w * ys, w * zs
    xx, xy, xz = x * xs, x * ys, x * zs
    yy, yz, zz = y * ys, y * zs, z * zs
    return (1.0 - (yy + zz), xy - wz, xz + wy,
            xy + wz, 1.0 - (xx + zz), yz - wx,
            xz - wy, yz + wx, 1.0 - (xx + yy))


def quaternion_to_matrix(q: np.ndarray, checked: bool = False) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of quaternions (..., 4); q need not be unit.

    With ``checked``, raises _NormOutOfRange instead of dividing by a squared
    norm that is zero or not a normal float.
    """
    if q.ndim == 1:
        return np.array(_matrix_entries(*q.tolist(), checked=checked)).reshape(3, 3)
    flat = q.reshape(-1, 4)
    R = np.empty((flat.shape[0], 9))
    for lo in range(0, flat.shape[0], _CHUNK):
        c = flat[lo:lo + _CHUNK]
        out = R[lo:lo + _CHUNK]
        for k, e in enumerate(_matrix_entries(c[:, 0], c[:, 1], c[:, 2], c[:, 3], checked)):
            out[:, k] = e
    return R.reshape(q.shape[:-1] + (3, 3))


def matrix_to_quaternion(R: np.ndarray) -> np.ndarray:
    """Unit quaternions (..., 4) of rotation matrices (..., 3, 3), Shepperd's method.

    Of the four algebraically equal formulas, each row uses the one whose
    pivot (1 + trace, or 1 + 2 R_ii - trace) is largest, so it never divides
    by a small number. The sign is the one that formula gives (use
    ``canonical`` for w >= 0).
    """
    if R.ndim == 2:
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = R.tolist()
        tr = r00 + r11 + r22
        pivots = (r00, r11, r22, tr)
        c = pivots.index(max(pivots))
        if c == 3:
            q = (1.0 + tr, r21 - r12, r02 - r20, r10 - r01)
        elif c == 0:
            q = (r21 - r12, 1.0 - tr + 2.0 * r00, r10 + r01, r02 + r20)
        elif c == 1:
            q = (r02 - r20, r10 + r01, 1.0 - tr + 2.0 * r11, r21 + r12)
        else:
            q = (r10 - r01, r02 + r20, r21 + r12, 1.0 - tr + 2.0 * r22)
        n = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
        return np.array(q) / n
    r00, r01, r02 = R[..., 0, 0], R[..., 0, 1], R[..., 0, 2]
    r10, r11, r12 = R[..., 1, 0], R[..., 1, 1], R[..., 1, 2]
    r20, r21, r22 = R[..., 2, 0], R[..., 2, 1], R[..., 2, 2]
    tr = r00 + r11 + r22
    choice = np.argmax(np.stack([r00, r11, r22, tr]), axis=0)
    d_x, d_y, d_z = r21 - r12, r02 - r20, r10 - r01  # 4 w x, 4 w y, 4 w z
    s_xy, s_xz, s_yz = r10 + r01, r02 + r20, r21 + r12  # 4 x y, 4 x z, 4 y z
    p_w, p_x, p_y, p_z = 1.0 + tr, 1.0 - tr + 2.0 * r00, 1.0 - tr + 2.0 * r11, 1.0 - tr + 2.0 * r22
    # Each component, for pivots (x, y, z, w) in the order of `choice`.
    q = np.empty(R.shape[:-2] + (4,))
    q[..., 0] = np.choose(choice, (d_x, d_y, d_z, p_w))
    q[..., 1] = np.choose(choice, (p_x, s_xy, s_xz, d_x))
    q[..., 2] = np.choose(choice, (s_xy, p_y, s_yz, d_y))
    q[..., 3] = np.choose(choice, (s_xz, s_yz, p_z, d_z))
    q /= np.sqrt(np.einsum("...i,...i->...", q, q))[..., None]
    return q


def rotate_vectors(q: np.ndarray, v: np.ndarray, checked: bool = False) -> np.ndarray:
    r"""Vector part of :math:`\hat q (0, v) \hat q^{-1}` (eq. 37 for unit q), broadcasting.

    Uses the expanded form :math:`v + w\,t + u \times t` with
    :math:`t = k\,u \times v`, :math:`k = 2 / n(\hat q)^2`, which is eq. 37 for a
    unit quaternion and the rotation of :math:`\hat q / n(\hat q)` for any other:
    the normalization is folded into k. q must not be zero, and its squared
    norm must neither underflow nor overflow: with ``checked`` that raises
    _NormOutOfRange.
    """
    if q.ndim == 1 and v.ndim == 1:
        w, x, y, z = q.tolist()
        a, b, c = v.tolist()
        k = _two_over_n2(w, x, y, z, checked)
        tx, ty, tz = k * (y * c - z * b), k * (z * a - x * c), k * (x * b - y * a)
        return np.array([a + w * tx + (y * tz - z * ty),
                         b + w * ty + (z * tx - x * tz),
                         c + w * tz + (x * ty - y * tx)])
    shape = np.broadcast_shapes(q.shape[:-1], v.shape[:-1])
    if q.shape[:-1] == v.shape[:-1] and q.ndim > 1:
        qf, vf = q.reshape(-1, 4), v.reshape(-1, 3)
        out = np.empty(vf.shape)
        for lo in range(0, qf.shape[0], _CHUNK):
            _rotate_kernel(qf[lo:lo + _CHUNK], vf[lo:lo + _CHUNK], out[lo:lo + _CHUNK], checked)
        return out.reshape(shape + (3,))
    out = np.empty(shape + (3,))
    _rotate_kernel(q, v, out, checked)
    return out


def _rotate_kernel(q, v, out, checked):
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    a, b, c = v[..., 0], v[..., 1], v[..., 2]
    k = _two_over_n2(w, x, y, z, checked)
    tx, ty, tz = k * (y * c - z * b), k * (z * a - x * c), k * (x * b - y * a)
    out[..., 0] = a + w * tx + (y * tz - z * ty)
    out[..., 1] = b + w * ty + (z * tx - x * tz)
    out[..., 2] = c + w * tz + (x * ty - y * tx)


def axis_angle_to_quaternion(unit_axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """(cos(angle/2), sin(angle/2) axis), eq. 34; axis (..., 3) unit, angle (...)."""
    half = 0.5 * angle
    shape = np.broadcast_shapes(unit_axis.shape[:-1], np.shape(angle))
    out = np.empty(shape + (4,))
    out[..., 0] = np.cos(half)
    out[..., 1:] = np.sin(half)[..., None] * unit_axis
    return out


def _sinc(x: np.ndarray) -> np.ndarray:
    """sin(x)/x, exact at 0."""
    return np.sinc(x / np.pi)


def quaternion_exp(q: np.ndarray) -> np.ndarray:
    r""":math:`e^{(w, v)} = e^w (\cos|v|, \sin|v| \, v/|v|)`."""
    v = q[..., 1:]
    theta = _norm(v)
    ew = np.exp(q[..., 0])
    out = np.empty(q.shape)
    out[..., 0] = ew * np.cos(theta)
    out[..., 1:] = (ew * _sinc(theta))[..., None] * v
    return out


def quaternion_log(q: np.ndarray) -> np.ndarray:
    r""":math:`\ln q = (\ln|q|, \operatorname{atan2}(|v|, w)\, v/|v|)` for q != 0."""
    v = q[..., 1:]
    vn = _norm(v)
    w = q[..., 0]
    n = np.hypot(w, vn)
    theta = np.arctan2(vn, w)  # angle in [0, pi]
    out = np.empty(q.shape)
    out[..., 0] = np.log(n)
    # theta / |v|, which is 1/(|q| sinc theta) and finite as |v| -> 0 for w > 0.
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(vn > 0, theta / np.where(vn > 0, vn, 1.0), 1.0 / n)
    out[..., 1:] = scale[..., None] * v
    if np.any((vn == 0) & (w < 0)):
        bad = (vn == 0) & (w < 0)
        # log of a negative real quaternion: the axis is not determined; pick x.
        out[bad, 1:] = 0.0
        out[bad, 1] = np.pi
    return out


def _canonical(q: np.ndarray) -> np.ndarray:
    """Flip signs so that w > 0, or, where w == 0, the first non-zero entry is positive."""
    q = np.array(q, dtype=float, copy=True)
    flat = q.reshape(-1, 4)
    nz = flat != 0
    first = np.argmax(nz, axis=-1)
    lead = flat[np.arange(flat.shape[0]), first]
    flat[lead < 0] *= -1.0
    return q


def _perpendicular(u: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to each unit vector u (..., 3): the lecture's eq. 13."""
    from .axis_angle import _basis_second_vector

    return _basis_second_vector(u)


# --------------------------------------------------------------------------
# The Quaternion value type.
# --------------------------------------------------------------------------

def _fmt(v: float) -> str:
    text = f"{v:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


class Quaternion:
    r"""An immutable quaternion, or a batch of them, in (w, x, y, z) order.

    Parameters
    ----------
    *args
        ``Quaternion(w, x, y, z)`` with four numbers (or four broadcastable
        arrays), or ``Quaternion(array)`` with an array of shape (4,) or
        (..., 4) in (w, x, y, z) order, or ``Quaternion(other_quaternion)``.

    Notes
    -----
    ``*`` is the Hamilton product (eqs. 23-27) between quaternions, and
    scaling by a number (eq. 22). The product is not commutative. Methods that
    use a quaternion as a rotation (``rotate``, ``to_matrix``, ``to_euler``,
    ...) use :math:`\hat q / n(\hat q)`, so a quaternion typed in with rounded
    digits still gives a rotation; the zero quaternion raises ``ValueError``.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import Quaternion
    >>> i, j, k = Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0), Quaternion(0, 0, 0, 1)
    >>> i * i, i * j * k                       # eq. 17
    (Quaternion(w=-1, x=0, y=0, z=0), Quaternion(w=-1, x=0, y=0, z=0))
    >>> i * j, j * i                           # eq. 20: not commutative
    (Quaternion(w=0, x=0, y=0, z=1), Quaternion(w=0, x=0, y=0, z=-1))
    >>> q = Quaternion.from_axis_angle([0, 0, 1], 90, degrees=True)
    >>> q
    Quaternion(w=0.7071, x=0, y=0, z=0.7071)
    >>> np.round(q.rotate([1, 0, 0]), 12)      # x turns to y
    array([0., 1., 0.])
    >>> q.same_rotation(-q)                    # the double cover
    True

    A batch behaves like a sequence:

    >>> qs = Quaternion.random(3, rng=0)
    >>> len(qs), qs.array.shape, qs[0].array.shape
    (3, (3, 4), (4,))
    """

    __slots__ = ("_q",)
    __array_ufunc__ = None  # make numpy defer to our operators (2.0 * q, q * np.float64(2))

    def __init__(self, *args):
        if len(args) == 1:
            (a,) = args
            if isinstance(a, Quaternion):
                arr = a._q
            else:
                arr = check_quaternion_array(a, "q")
        elif len(args) == 4:
            parts = [check_angles(c, name) for c, name in zip(args, "wxyz")]
            try:
                parts = np.broadcast_arrays(*parts)
            except ValueError:
                raise ValueError(
                    "w, x, y, z must have broadcastable shapes, got "
                    + ", ".join(str(np.shape(p)) for p in parts)
                ) from None
            arr = np.stack(parts, axis=-1)
        else:
            raise TypeError(
                f"Quaternion takes (w, x, y, z) or one array of shape (..., 4), got {len(args)} arguments"
            )
        arr = np.array(arr, dtype=float, copy=True)
        arr.flags.writeable = False
        self._q = arr

    @classmethod
    def _wrap(cls, arr: np.ndarray) -> "Quaternion":
        """Wrap a fresh float array without checks (internal)."""
        self = object.__new__(cls)
        arr.flags.writeable = False
        self._q = arr
        return self

    # ---- components ---------------------------------------------------
    def _part(self, i):
        v = self._q[..., i]
        return float(v) if v.ndim == 0 else v

    @property
    def w(self):
        """The scalar part q_s (a float, or an array for a batch)."""
        return self._part(0)

    @property
    def x(self):
        """The i component."""
        return self._part(1)

    @property
    def y(self):
        """The j component."""
        return self._part(2)

    @property
    def z(self):
        """The k component."""
        return self._part(3)

    @property
    def scalar(self):
        """The scalar (real) part q_s; same as ``w``."""
        return self._part(0)

    @property
    def vector(self) -> np.ndarray:
        """The vector (imaginary) part q_v = (x, y, z), shape (..., 3)."""
        return self._q[..., 1:]

    @property
    def array(self) -> np.ndarray:
        """The read-only array (..., 4) in (w, x, y, z) order."""
        return self._q

    @property
    def shape(self) -> tuple:
        """The batch shape: () for a single quaternion."""
        return self._q.shape[:-1]

    def __array__(self, dtype=None, copy=None):
        if copy is False:
            raise ValueError("Quaternion.__array__ cannot avoid a copy")
        return np.array(self._q, dtype=dtype, copy=True)

    # ---- sequence protocol for batches ---------------------------------
    def __len__(self):
        if self._q.ndim == 1:
            raise TypeError("a single Quaternion has no len(); only a batch does")
        return self._q.shape[0]

    def __getitem__(self, index):
        if self._q.ndim == 1:
            raise TypeError("a single Quaternion cannot be indexed; use .w .x .y .z or .array")
        if isinstance(index, tuple) and len(index) >= self._q.ndim:
            raise IndexError(f"too many indices for a Quaternion batch of shape {self.shape}")
        return Quaternion._wrap(np.array(self._q[index], copy=True))

    def __iter__(self):
        if self._q.ndim == 1:
            raise TypeError("a single Quaternion is not iterable; use .array")
        for i in range(self._q.shape[0]):
            yield Quaternion._wrap(np.array(self._q[i], copy=True))

    # ---- printing and comparison -------------------------------------------
    def __repr__(self) -> str:
        if self._q.ndim == 1:
            w, x, y, z = (_fmt(v) for v in self._q)
            return f"Quaternion(w={w}, x={x}, y={y}, z={z})"
        body = np.array2string(self._q, precision=4, suppress_small=True, separator=", ", prefix="Quaternion(")
        return f"Quaternion({body}, order='wxyz')"

    def __eq__(self, other):
        if not isinstance(other, Quaternion):
            return NotImplemented
        return self._q.shape == other._q.shape and bool(np.all(self._q == other._q))

    def __hash__(self):
        return hash((self._q.shape, self._q.tobytes()))

    def __bool__(self):
        raise TypeError("the truth value of a Quaternion is ambiguous; compare .norm() or use same_rotation()")

    # ---- arithmetic ------------------------------------------------------
    @staticmethod
    def _scalar_array(other):
        """Return other as a float array if it is a real number or numeric array, else None."""
        if isinstance(other, numbers.Real) and not isinstance(other, bool):
            if not np.isfinite(other):
                raise ValueError(f"cannot scale a Quaternion by a non-finite number {other}")
            return np.float64(other)
        if isinstance(other, np.ndarray) and np.issubdtype(other.dtype, np.number) and not np.iscomplexobj(other):
            arr = np.asarray(other, dtype=float)
            if not np.all(np.isfinite(arr)):
                raise ValueError("cannot scale a Quaternion by non-finite numbers")
            return arr
        return None

    def __mul__(self, other):
        if isinstance(other, Quaternion):
            return Quaternion._wrap(quaternion_multiply(self._q, other._q))
        s = self._scalar_array(other)
        if s is None:
            return NotImplemented
        return Quaternion._wrap(self._q * np.asarray(s)[..., None])

    def __rmul__(self, other):
        s = self._scalar_array(other)
        if s is None:
            return NotImplemented
        return Quaternion._wrap(np.asarray(s)[..., None] * self._q)

    def __truediv__(self, other):
        if isinstance(other, Quaternion):
            raise TypeError("dividing by a Quaternion is ambiguous (p q^-1 or q^-1 p); write p * q.inv() or q.inv() * p")
        s = self._scalar_array(other)
        if s is None:
            return NotImplemented
        if np.any(np.asarray(s) == 0):
            raise ValueError("cannot divide a Quaternion by zero")
        return Quaternion._wrap(self._q / np.asarray(s)[..., None])

    def __add__(self, other):
        if not isinstance(other, Quaternion):
            return NotImplemented
        return Quaternion._wrap(self._q + other._q)

    def __sub__(self, other):
        if not isinstance(other, Quaternion):
            return NotImplemented
        return Quaternion._wrap(self._q - other._q)

    def __neg__(self):
        return Quaternion._wrap(-self._q)

    def __pos__(self):
        return self

    def __pow__(self, t):
        r"""``q ** t`` = :math:`e^{t \ln q}`; for unit q, :math:`(\cos t\varphi, \sin t\varphi\, u)` (eq. 40).

        ``t`` may be an array; it broadcasts against the batch shape.
        """
        if isinstance(t, Quaternion):
            raise TypeError("the exponent of q ** t must be a real number or array, not a Quaternion")
        t = check_angles(t, "t")
        self._require_nonzero("q ** t")
        return Quaternion._wrap(quaternion_exp(t[..., None] * quaternion_log(self._q)))

    # ---- eqs. 29-31 --------------------------------------------------------
    def conj(self) -> "Quaternion":
        r"""The conjugate :math:`\hat q^* = (q_s, -\mathbf q_v)` (eq. 29).

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> Quaternion(1, 2, 3, 4).conj()
        Quaternion(w=1, x=-2, y=-3, z=-4)
        """
        out = self._q.copy()
        out[..., 1:] *= -1.0
        return Quaternion._wrap(out)

    def norm(self):
        r"""The norm :math:`n(\hat q) = \sqrt{\hat q \hat q^*}` (eq. 30), Euclidean, not squared.

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> Quaternion(1, 2, 3, 4).norm() ** 2
        30.0
        """
        n = _norm(self._q)
        return float(n) if n.ndim == 0 else n

    def _require_nonzero(self, what: str) -> np.ndarray:
        n = _norm(self._q)
        if np.any(n == 0):
            raise ValueError(f"{what} is undefined for the zero quaternion (w=x=y=z=0)")
        return n

    def inv(self) -> "Quaternion":
        r"""The inverse :math:`\hat q^{-1} = \hat q^* / n(\hat q)^2` (eq. 31).

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> q = Quaternion(1, 2, 3, 4)
        >>> q * q.inv()
        Quaternion(w=1, x=0, y=0, z=0)
        """
        n = self._require_nonzero("the inverse")[..., None]
        out = (self._q / n) / n  # not / n**2, which underflows for tiny q
        out[..., 1:] *= -1.0
        return Quaternion._wrap(out)

    def normalized(self) -> "Quaternion":
        """The unit quaternion q / n(q).

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> Quaternion(0, 3, 0, 4).normalized()
        Quaternion(w=0, x=0.6, y=0, z=0.8)
        """
        n = self._require_nonzero("normalization")
        return Quaternion._wrap(self._q / n[..., None])

    def dot(self, other) -> float:
        """The 4D dot product with another quaternion (cosine of half the angle between unit rotations)."""
        other = _as_quaternion(other, "other")
        d = np.einsum("...i,...i->...", *np.broadcast_arrays(self._q, other._q))
        return float(d) if d.ndim == 0 else d

    def exp(self) -> "Quaternion":
        r"""The exponential :math:`e^{\hat q}`.

        Examples
        --------
        >>> import numpy as np
        >>> from rotlab import Quaternion
        >>> Quaternion(0, np.pi / 2, 0, 0).exp()   # e^{i pi/2} = i
        Quaternion(w=0, x=1, y=0, z=0)
        """
        return Quaternion._wrap(quaternion_exp(self._q))

    def log(self) -> "Quaternion":
        r"""The principal logarithm :math:`\ln \hat q = (\ln n(\hat q), \theta\,u)`, :math:`\theta \in [0, \pi]`.

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> q = Quaternion.from_axis_angle([0, 1, 0], 1.0)
        >>> q.log()                 # (0, (angle/2) * axis)
        Quaternion(w=0, x=0, y=0.5, z=0)
        """
        self._require_nonzero("the logarithm")
        return Quaternion._wrap(quaternion_log(self._q))

    # ---- as a rotation ------------------------------------------------------
    def _unit(self, what: str = "a rotation") -> np.ndarray:
        n = self._require_nonzero(what)
        return self._q / n[..., None]

    def rotate(self, v) -> np.ndarray:
        r"""Rotate vector(s) v: the vector part of :math:`\hat q (0, v) \hat q^*` (eq. 37).

        ``q`` is normalized first (for a unit quaternion that changes nothing).

        Parameters
        ----------
        v : array_like, shape (3,) or (..., 3)
            Broadcasts against the batch shape of q.

        Examples
        --------
        >>> import numpy as np
        >>> from rotlab import Quaternion
        >>> q = Quaternion.from_axis_angle([1, 1, 1], 120, degrees=True)
        >>> np.round(q.rotate([1, 0, 0]), 12) + 0.0   # cycles x -> y -> z (+ 0.0 turns -0. into 0.)
        array([0., 1., 0.])
        """
        v = check_vectors(v, "v")
        try:
            return rotate_vectors(self._q, v, checked=True)
        except _NormOutOfRange:  # zero (raises here), tiny or huge: normalize robustly first
            return rotate_vectors(self._unit(), v)

    def to_matrix(self) -> np.ndarray:
        """The rotation matrix R with R v = q.rotate(v), shape (..., 3, 3).

        Examples
        --------
        >>> import numpy as np, rotlab
        >>> q = rotlab.Quaternion.from_axis_angle([0, 0, 1], 0.3)
        >>> np.allclose(q.to_matrix(), rotlab.rz(0.3))
        True
        """
        try:
            return quaternion_to_matrix(self._q, checked=True)
        except _NormOutOfRange:  # zero (raises here), tiny or huge: normalize robustly first
            return quaternion_to_matrix(self._unit("a rotation matrix"))

    def to_axis_angle(self, degrees: bool = False):
        r"""Axis and angle with ``Quaternion.from_axis_angle(axis, angle) == q / n(q)``.

        The angle is :math:`2\operatorname{atan2}(|q_v|, q_s) \in [0, 2\pi]`, so that q and
        -q (the same rotation) give angles :math:`\varphi` and :math:`2\pi - \varphi`
        about opposite axes; ``q.canonical().to_axis_angle()`` gives the angle in [0, pi].
        For a rotation by 0 the axis is x.

        Returns
        -------
        axis : ndarray, shape (..., 3), unit length
        angle : float or ndarray, shape (...)

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> axis, angle = Quaternion.from_axis_angle([0, 2, 0], 30, degrees=True).to_axis_angle(degrees=True)
        >>> axis, round(angle, 10)
        (array([0., 1., 0.]), 30.0)
        """
        q = self._unit()
        axis, angle = _quaternion_axis_angle(q)
        if degrees:
            angle = np.rad2deg(angle)
        return axis, (float(angle) if np.ndim(angle) == 0 else angle)

    def to_euler(self, seq: str, degrees: bool = False) -> np.ndarray:
        """Euler angles for ``seq`` (see :func:`rotlab.matrix_to_euler`), shape (..., 3).

        Examples
        --------
        >>> import numpy as np
        >>> from rotlab import Quaternion
        >>> q = Quaternion.from_euler([10, 20, 30], "ZXZ", degrees=True)
        >>> np.round(q.to_euler("ZXZ", degrees=True), 10)
        array([10., 20., 30.])
        """
        from .euler import quaternion_to_euler

        return quaternion_to_euler(self._unit(), seq, degrees=degrees, stacklevel=3)

    def same_rotation(self, other, atol: float = 1e-9):
        """True where q and other describe the same rotation (so q and -q do).

        Compares unit quaternions: min(|q - p|, |q + p|) <= atol.

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> q = Quaternion.from_axis_angle([1, 0, 0], 0.5)
        >>> q.same_rotation(-q), q.same_rotation(q.conj())
        (True, False)
        """
        other = _as_quaternion(other, "other")
        atol = check_real_scalar(atol, "atol")
        a, b = np.broadcast_arrays(self._unit(), other._unit())
        d = np.minimum(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))
        res = d <= atol
        return bool(res) if res.ndim == 0 else res

    def canonical(self) -> "Quaternion":
        """The same rotation with w >= 0 (for w == 0, the first non-zero component positive).

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> Quaternion(-0.6, 0, 0.8, 0).canonical()
        Quaternion(w=0.6, x=0, y=-0.8, z=0)
        """
        return Quaternion._wrap(_canonical(self._q))

    # ---- constructors ---------------------------------------------------------
    @classmethod
    def identity(cls, size=None) -> "Quaternion":
        """The identity (1, 0, 0, 0) (eq. 28), or a batch of them.

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> Quaternion.identity()
        Quaternion(w=1, x=0, y=0, z=0)
        """
        from .groups import _check_size

        q = np.zeros(_check_size(size) + (4,))
        q[..., 0] = 1.0
        return cls._wrap(q)

    @classmethod
    def from_matrix(cls, R) -> "Quaternion":
        """The unit quaternion of a rotation matrix (Shepperd's branch-safe method).

        Raises ``ValueError`` when R is not a rotation to within 1e-6
        (see :func:`rotlab.nearest_rotation`). The sign is not normalized;
        call ``.canonical()`` for w >= 0.

        Examples
        --------
        >>> import rotlab
        >>> rotlab.Quaternion.from_matrix(rotlab.rx(180, degrees=True)).canonical()
        Quaternion(w=0, x=1, y=0, z=0)
        """
        R = check_rotation_matrices(R, "R")
        return cls._wrap(matrix_to_quaternion(R))

    @classmethod
    def from_axis_angle(cls, axis, angle, degrees: bool = False) -> "Quaternion":
        r"""The unit quaternion :math:`(\cos\frac\varphi2, \sin\frac\varphi2\,\mathbf r)` (eq. 34).

        Parameters
        ----------
        axis : array_like, shape (..., 3)
            Rotation axis; normalized here, must not be zero.
        angle : float or array_like, shape (...)
            Right-hand rule, radians unless ``degrees=True``.

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> Quaternion.from_axis_angle([1, 0, 0], 180, degrees=True)
        Quaternion(w=0, x=1, y=0, z=0)
        """
        axis = check_vectors(axis, "axis")
        n = check_nonzero(axis, "axis", "rotation axis")
        angle = check_angles(angle, "angle", degrees)
        try:
            q = axis_angle_to_quaternion(axis / n[..., None], angle)
        except ValueError:
            raise ValueError(
                f"axis of shape {axis.shape} and angle of shape {angle.shape} do not broadcast"
            ) from None
        return cls._wrap(q)

    @classmethod
    def from_euler(cls, angles, seq: str, degrees: bool = False) -> "Quaternion":
        """The unit quaternion of Euler angles (see :func:`rotlab.euler_to_matrix`).

        Examples
        --------
        >>> import numpy as np, rotlab
        >>> q = rotlab.Quaternion.from_euler([0.1, 0.2, 0.3], "XYZ")
        >>> np.allclose(q.to_matrix(), rotlab.rx(0.1) @ rotlab.ry(0.2) @ rotlab.rz(0.3))
        True
        """
        from .euler import euler_to_quaternion

        return cls._wrap(euler_to_quaternion(angles, seq, degrees=degrees))

    @classmethod
    def from_two_vectors(cls, s, t) -> "Quaternion":
        r"""The shortest rotation that turns direction s into direction t.

        The axis is :math:`s \times t`, the angle the one between them. With unit
        s, t this is :math:`(1 + s \cdot t, s \times t)` normalized, computed as
        :math:`(\tfrac12|s + t|^2, s \times t)` to keep digits near 180 degrees.
        For exactly opposite directions every axis perpendicular to s is
        shortest; rotlab takes the one of the lecture's eq. 13.

        Parameters
        ----------
        s, t : array_like, shape (..., 3)
            Non-zero vectors (normalized here).

        Examples
        --------
        >>> import numpy as np
        >>> from rotlab import Quaternion
        >>> q = Quaternion.from_two_vectors([1, 0, 0], [0, 1, 0])
        >>> q
        Quaternion(w=0.7071, x=0, y=0, z=0.7071)
        >>> q = Quaternion.from_two_vectors([0, 0, 1], [0, 0, -1])   # antiparallel
        >>> np.round(q.rotate([0, 0, 1]), 12)
        array([ 0.,  0., -1.])
        """
        s = check_vectors(s, "s")
        t = check_vectors(t, "t")
        s = s / check_nonzero(s, "s")[..., None]
        t = t / check_nonzero(t, "t")[..., None]
        try:
            s, t = np.broadcast_arrays(s, t)
        except ValueError:
            raise ValueError(f"s of shape {s.shape} and t of shape {t.shape} do not broadcast") from None
        h = s + t  # exact where s and t are nearly opposite (Sterbenz)
        hn = _norm(h)
        q = np.empty(s.shape[:-1] + (4,))
        # (1 + s.t, s x t) = (|h|^2 / 2, s x h), scaled by 1/|h| so nothing underflows.
        q[..., 0] = 0.5 * hn
        safe = np.where(hn > 0, hn, 1.0)[..., None]
        q[..., 1:] = np.cross(s, h / safe)
        n = _norm(q)
        opposite = n == 0
        if np.any(opposite):
            q[opposite, 0] = 0.0
            q[opposite, 1:] = _perpendicular(s[opposite])
            n = np.where(opposite, 1.0, n)
        return cls._wrap(q / n[..., None])

    @classmethod
    def random(cls, size=None, rng=None) -> "Quaternion":
        """Unit quaternions uniformly distributed over rotations (seeded by ``rng``).

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> q = Quaternion.random(rng=42)
        >>> round(q.norm(), 12)
        1.0
        """
        from .groups import random_unit_quaternions

        return cls._wrap(random_unit_quaternions(size, rng))


def _quaternion_axis_angle(q: np.ndarray):
    """Axis (x where undefined) and angle 2 atan2(|v|, w) of unit quaternions."""
    v = q[..., 1:]
    vn = _norm(v)
    angle = 2.0 * np.arctan2(vn, q[..., 0])
    safe = vn > 0
    axis = np.where(safe[..., None], v / np.where(safe, vn, 1.0)[..., None], [1.0, 0.0, 0.0])
    return axis, angle


def _as_quaternion(value, name: str) -> Quaternion:
    """A Quaternion from a Quaternion or an array of shape (..., 4)."""
    if isinstance(value, Quaternion):
        return value
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError(f"{name} must be a Quaternion or an array of shape (..., 4), got {_describe(value)}")
    return Quaternion._wrap(check_quaternion_array(value, name))
