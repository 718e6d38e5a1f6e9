r"""Quaternions in the lecture's order (w, x, y, z), scalar first (eqs. 16-38).

A quaternion :math:`\hat q = (q_s, \mathbf q_v) = q_s + i q_x + j q_y + k q_z`
is stored as the array ``[w, x, y, z] = [q_s, q_x, q_y, q_z]``. Note that
scipy's default order is (x, y, z, w); rotlab's is always (w, x, y, z).

The units satisfy :math:`i^2 = j^2 = k^2 = ijk = -1` (eq. 17). A unit
quaternion :math:`(\cos\frac\varphi2, \sin\frac\varphi2\,\mathbf r)` rotates
vectors by :math:`\varphi` about the unit axis :math:`\mathbf r` (eq. 34) via
:math:`\mathbf x \mapsto \hat q\,(0, \mathbf x)\,\hat q^*` (eq. 37); ``q`` and
``-q`` give the same rotation (the double cover).

The array functions re-exported here (``quaternion_multiply``, ...) do no
input checks; they live in :mod:`rotlab._quaternion_kernels`, with the
equations, and :class:`Quaternion` is a thin checked layer over them.
"""

from __future__ import annotations

import numbers

import numpy as np

from . import _quaternion_kernels as _k
from ._quaternion_kernels import (
    NormOutOfRange,
    axis_angle_to_quaternion,
    matrix_to_quaternion,
    quaternion_exp,
    quaternion_log,
    quaternion_multiply,
    quaternion_to_matrix,
    rotate_vectors,
)
from ._validation import (
    _describe,
    check_angles,
    check_nonzero,
    check_quaternion_array,
    check_real_scalar,
    check_rotation_matrices,
    check_size,
    check_vectors,
    norm as _norm,
)
from .euler import euler_to_quaternion, quaternion_to_euler
from .groups import random_unit_quaternions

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

    def __reduce__(self):
        # Without this, copy.deepcopy and pickle rebuild the slot from a fresh, writeable array:
        # the copy's .array (and so its value and hash) could then be changed in place.
        return (_unpickle, (type(self), np.array(self._q, copy=True)))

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
            try:
                return Quaternion._wrap(quaternion_multiply(self._q, other._q))
            except ValueError:
                _batch_shape(self, other, "q * p")  # names both shapes when they do not broadcast
                raise
        s = self._scalar_array(other)
        if s is None:
            return NotImplemented
        return self._scaled(lambda q: q * np.asarray(s)[..., None], s, "q * s")

    def __rmul__(self, other):
        s = self._scalar_array(other)
        if s is None:
            return NotImplemented
        return self._scaled(lambda q: np.asarray(s)[..., None] * q, s, "s * q")

    def _scaled(self, op, s, name) -> "Quaternion":
        """``op(self._q)`` for a real number or array ``s``; a ValueError names both shapes if they do not broadcast."""
        try:
            return Quaternion._wrap(op(self._q))
        except ValueError:
            raise ValueError(f"{name}: q of batch shape {self.shape} (array {self._q.shape}) and the numbers s of "
                             f"shape {np.shape(s)} do not broadcast") from None

    def __truediv__(self, other):
        if isinstance(other, Quaternion):
            raise TypeError("dividing by a Quaternion is ambiguous (p q^-1 or q^-1 p); write p * q.inv() or q.inv() * p")
        s = self._scalar_array(other)
        if s is None:
            return NotImplemented
        if np.any(np.asarray(s) == 0):
            raise ValueError("cannot divide a Quaternion by zero")
        return self._scaled(lambda q: q / np.asarray(s)[..., None], s, "q / s")

    def __add__(self, other):
        if not isinstance(other, Quaternion):
            return NotImplemented
        try:
            return Quaternion._wrap(self._q + other._q)
        except ValueError:
            _batch_shape(self, other, "q + p")
            raise

    def __sub__(self, other):
        if not isinstance(other, Quaternion):
            return NotImplemented
        try:
            return Quaternion._wrap(self._q - other._q)
        except ValueError:
            _batch_shape(self, other, "q - p")
            raise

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
        return Quaternion._wrap(_k.quaternion_power(self._q, t))

    # ---- eqs. 29-31 --------------------------------------------------------
    def conj(self) -> "Quaternion":
        r"""The conjugate :math:`\hat q^* = (q_s, -\mathbf q_v)` (eq. 29).

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> Quaternion(1, 2, 3, 4).conj()
        Quaternion(w=1, x=-2, y=-3, z=-4)
        """
        return Quaternion._wrap(_k.quaternion_conjugate(self._q))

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
        return Quaternion._wrap(_k.quaternion_inverse(self._q, self._require_nonzero("the inverse")[..., None]))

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
        _batch_shape(self, other, "q.dot(other)", "other")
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
        if v.ndim > 1 or self._q.ndim > 1:
            try:
                np.broadcast_shapes(self.shape, v.shape[:-1])
            except ValueError:
                raise ValueError(f"q.rotate(v): q of batch shape {self.shape} (array {self._q.shape}) and v of shape "
                                 f"{v.shape} do not broadcast (v's shape without its last axis must broadcast "
                                 "against q's batch shape)") from None
        try:
            return rotate_vectors(self._q, v, checked=True)
        except NormOutOfRange:  # zero (raises here), tiny or huge: normalize robustly first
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
        except NormOutOfRange:  # zero (raises here), tiny or huge: normalize robustly first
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
        axis, angle = _k.quaternion_axis_angle(self._unit())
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
        return quaternion_to_euler(self._unit(), seq, degrees=degrees, stacklevel=2)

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
        _batch_shape(self, other, "q.same_rotation(other)", "other")
        res = _k.rotation_distance(*np.broadcast_arrays(self._unit(), other._unit())) <= atol
        return bool(res) if res.ndim == 0 else res

    def canonical(self) -> "Quaternion":
        """The same rotation with w >= 0 (for w == 0, the first non-zero component positive).

        Examples
        --------
        >>> from rotlab import Quaternion
        >>> Quaternion(-0.6, 0, 0.8, 0).canonical()
        Quaternion(w=0.6, x=0, y=-0.8, z=0)
        """
        return Quaternion._wrap(_k.canonical(self._q))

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
        q = np.zeros(check_size(size) + (4,))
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
        return cls._wrap(euler_to_quaternion(angles, seq, degrees=degrees))

    @classmethod
    def from_two_vectors(cls, s, t) -> "Quaternion":
        r"""The shortest rotation that turns direction s into direction t.

        The axis is :math:`s \times t`, the angle the one between them: for unit
        s, t the quaternion :math:`(1 + s \cdot t, s \times t)` normalized (see
        :func:`rotlab._quaternion_kernels.two_vectors_quaternion` for how it keeps
        its digits near 180 degrees). For opposite directions (to within
        rounding) every axis perpendicular to s is shortest; rotlab takes the
        one of the lecture's eq. 13.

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
        return cls._wrap(_k.two_vectors_quaternion(s, t))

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
        return cls._wrap(random_unit_quaternions(size, rng))


def _unpickle(cls, arr) -> Quaternion:
    """Rebuild a pickled or deep-copied Quaternion: its array read-only again, as every Quaternion's is."""
    return cls._wrap(np.array(arr, dtype=float, copy=True))


def _batch_shape(q: Quaternion, p: Quaternion, op: str, name: str = "p") -> tuple:
    """The broadcast batch shape of two Quaternions, or a ValueError that names both and their shapes."""
    try:
        return np.broadcast_shapes(q.shape, p.shape)
    except ValueError:
        raise ValueError(f"{op}: q of batch shape {q.shape} (array {q._q.shape}) and {name} of batch shape "
                         f"{p.shape} (array {p._q.shape}) do not broadcast") from None


def _as_quaternion(value, name: str) -> Quaternion:
    """A Quaternion from a Quaternion or an array of shape (..., 4)."""
    if isinstance(value, Quaternion):
        return value
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError(f"{name} must be a Quaternion or an array of shape (..., 4), got {_describe(value)}")
    return Quaternion._wrap(check_quaternion_array(value, name))
