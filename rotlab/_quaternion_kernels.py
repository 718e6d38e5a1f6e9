r"""Array kernels of the quaternion representation (no input checks).

Quaternions are float arrays of shape (..., 4) in the lecture's order
(w, x, y, z), scalar first. A kernel assumes checked input (finite floats of
the right shapes; unit quaternions where it says so) and broadcasts over
leading batch dimensions; the equation it implements is in its docstring.
This is the layer under :mod:`rotlab.axis_angle`, :mod:`rotlab.euler`,
:mod:`rotlab.groups` and the :class:`rotlab.Quaternion` class; it imports
only :mod:`rotlab._validation` (the exact norm) and
:mod:`rotlab._axis_angle_kernels` (the perpendicular of eq. 13).
"""

from __future__ import annotations

import contextlib
import math

import numpy as np

from ._axis_angle_kernels import basis_second_vector
from ._validation import norm

__all__ = [
    "NormOutOfRange",
    "quaternion_multiply",
    "quaternion_conjugate",
    "quaternion_inverse",
    "quaternion_to_matrix",
    "matrix_to_quaternion",
    "rotate_vectors",
    "axis_angle_to_quaternion",
    "quaternion_axis_angle",
    "quaternion_exp",
    "quaternion_log",
    "quaternion_power",
    "canonical",
    "two_vectors_quaternion",
    "rotation_distance",
    "draw_unit_quaternions",
    "OPPOSITE_TOLERANCE",
]

#: Rows per block in the element-wise kernels (8192 measured best of 2048-32768): the temporaries of a
#: block stay in cache (and below malloc's mmap threshold), about 3x faster for 10^5 rotations.
_CHUNK = 8192


def quaternion_multiply(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    r"""The Hamilton product :math:`\hat p \hat q` (eqs. 23-26), broadcasting.

    .. math::

        \hat p \hat q = (p_s q_s - \mathbf p_v \cdot \mathbf q_v,\;
        p_s \mathbf q_v + q_s \mathbf p_v + \mathbf p_v \times \mathbf q_v)
    """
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


def quaternion_conjugate(q: np.ndarray) -> np.ndarray:
    r"""The conjugate :math:`\hat q^* = (q_s, -\mathbf q_v)` (eq. 29), a new array."""
    out = q.copy()
    out[..., 1:] *= -1.0
    return out


def quaternion_inverse(q: np.ndarray, n: np.ndarray) -> np.ndarray:
    r"""The inverse :math:`\hat q^{-1} = \hat q^* / n(\hat q)^2` (eq. 31), given the norms n (..., 1) > 0.

    Divided by n twice, not by n**2, which underflows for tiny q.
    """
    out = (q / n) / n
    out[..., 1:] *= -1.0
    return out


class NormOutOfRange(Exception):
    """A squared norm that is zero, subnormal or overflows: normalize robustly first."""


def _two_over_n2(w, x, y, z, checked):
    """2 / n(q)^2 for floats or arrays; with ``checked``, raise NormOutOfRange where
    the squared norm is not a normal float (so the kernels need no separate pass)."""
    n2 = w * w + x * x + y * y + z * z
    if checked:
        ok = (1e-300 < n2 < 1e300) if isinstance(n2, float) else bool(((n2 > 1e-300) & (n2 < 1e300)).all())
        if not ok:
            raise NormOutOfRange
    return 2.0 / n2


def _entry_coefficients() -> np.ndarray:
    """(10, 9): the entries R00 ... R22 (columns) from the rows F of :func:`quaternion_to_matrix`.

    F is s(x x + z z), s(y y + z z), s(x x + y y), w x_s, w y_s, w z_s,
    x y_s, x z_s, y z_s, 1. Every column has one or two nonzero
    coefficients, each +1 or -1, so a matrix product computes each entry
    exactly as the two-term formula does, in whatever order the BLAS sums
    (a + b = b + a, and adding the zero terms changes nothing).
    """
    C = np.zeros((10, 9))
    C[9, [0, 4, 8]] = 1.0
    C[1, 0] = C[0, 4] = C[2, 8] = -1.0         # 1 - s(y y + z z), 1 - s(x x + z z), 1 - s(x x + y y)
    for col, plus, other, sign in ((1, 6, 5, -1), (3, 6, 5, 1),    # R01 = xy - wz, R10 = xy + wz
                                   (2, 7, 4, 1), (6, 7, 4, -1),    # R02 = xz + wy, R20 = xz - wy
                                   (7, 8, 3, 1), (5, 8, 3, -1)):   # R21 = yz + wx, R12 = yz - wx
        C[plus, col], C[other, col] = 1.0, sign
    C.flags.writeable = False
    return C


_ENTRIES = _entry_coefficients()


def quaternion_to_matrix(q: np.ndarray, checked: bool = False) -> np.ndarray:
    r"""Rotation matrices (..., 3, 3) of quaternions (..., 4), which need not be unit.

    With :math:`s = 2 / n(\hat q)^2` (for a unit quaternion, s = 2):

    .. math::

        R = \begin{pmatrix}
        1 - s(y^2 + z^2) & s(xy - wz) & s(xz + wy) \\
        s(xy + wz) & 1 - s(x^2 + z^2) & s(yz - wx) \\
        s(xz - wy) & s(yz + wx) & 1 - s(x^2 + y^2)
        \end{pmatrix}

    the matrix of :math:`\mathbf x \mapsto \hat q (0, \mathbf x) \hat q^{-1}` (eq. 37).
    With ``checked``, raises NormOutOfRange instead of dividing by a squared
    norm that is zero or not a normal float (the squared norm that the formula
    needs anyway is the check: no separate pass over the data).

    Every entry is computed by the same floating-point operations for one
    quaternion (Python floats) and for a batch, so the two agree to the last
    bit: with :math:`x_s = s x`, ..., the off-diagonal entries are
    :math:`x y_s - w z_s`, ... and the diagonal is :math:`1 - s (y y + z z)`, ....

    A batch is computed in blocks of rows: each block is transposed once into
    contiguous component rows, the ten rows of ``_ENTRIES`` are computed into
    reused buffers by 10 ufunc calls, and one matrix product with ``_ENTRIES``
    adds them up and writes the block's entries, row-major, straight into the
    output (``benchmarks/bench_matrix_floor.py`` times the parts).
    """
    if q.ndim == 1:
        w, x, y, z = q.tolist()
        s = _two_over_n2(w, x, y, z, checked)
        xs, ys, zs = x * s, y * s, z * s
        wx, wy, wz = w * xs, w * ys, w * zs
        xy, xz, yz = x * ys, x * zs, y * zs
        return np.array(((1.0 - s * (y * y + z * z), xy - wz, xz + wy),
                         (xy + wz, 1.0 - s * (x * x + z * z), yz - wx),
                         (xz - wy, yz + wx, 1.0 - s * (x * x + y * y))))
    flat = q.reshape(-1, 4)
    rows = flat.shape[0]
    out = np.empty((rows, 9))
    m = min(_CHUNK, rows)
    # T: the block's rows w, x, y, z; sq: their squares; n2: the squared norms, then s;
    # S: x_s, y_s, z_s; F: the rows of _ENTRIES (the last, all ones, is set once).
    T, sq, n2, S, F = np.empty((4, m)), np.empty((4, m)), np.empty(m), np.empty((3, m)), np.empty((10, m))
    F[9] = 1.0
    mul, add = np.multiply, np.add
    # Checked, a squared norm that overflows is caught below (the caller normalizes first): no warning.
    with np.errstate(over="ignore") if checked else contextlib.nullcontext():
        for lo in range(0, rows, _CHUNK):
            block = flat[lo:lo + _CHUNK]
            if block.shape[0] != m:  # the last, shorter block
                m = block.shape[0]
                T, sq, n2, S, F = T[:, :m], sq[:, :m], n2[:m], S[:, :m], F[:, :m]
            T[...] = block.T
            mul(T, T, out=sq)
            add.reduce(sq, axis=0, out=n2)              # ((w w + x x) + y y) + z z, in this order
            if checked and not (n2.min() > 1e-300 and n2.max() < 1e300):
                raise NormOutOfRange
            np.divide(2.0, n2, out=n2)                  # s
            add(sq[1:3], sq[3], out=F[0:2])             # x x + z z, y y + z z
            add(sq[1], sq[2], out=F[2])                 # x x + y y
            mul(F[0:3], n2, out=F[0:3])
            mul(T[1:], n2, out=S)                       # x_s, y_s, z_s
            mul(T[0], S, out=F[3:6])                    # w x_s, w y_s, w z_s
            mul(T[1], S[1:], out=F[6:8])                # x y_s, x z_s
            mul(T[2], S[2], out=F[8])                   # y z_s
            np.matmul(F.T, _ENTRIES, out=out[lo:lo + m])
    return out.reshape(q.shape[:-1] + (3, 3))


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
    NormOutOfRange.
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
    r"""The unit quaternion :math:`(\cos\frac\varphi2, \sin\frac\varphi2\,\mathbf r)` (eq. 34), broadcasting.

    For unit axes r (..., 3) and angles :math:`\varphi` (...) in radians.
    """
    half = 0.5 * angle
    shape = np.broadcast_shapes(unit_axis.shape[:-1], np.shape(angle))
    out = np.empty(shape + (4,))
    out[..., 0] = np.cos(half)
    out[..., 1:] = np.sin(half)[..., None] * unit_axis
    return out


def quaternion_axis_angle(q: np.ndarray):
    r"""Axis and angle :math:`\varphi = 2\operatorname{atan2}(|\mathbf q_v|, q_s)` of unit quaternions (eq. 34 inverted).

    The angle is in [0, 2 pi]; where the vector part is zero (a rotation by 0)
    the axis is x.
    """
    v = q[..., 1:]
    vn = norm(v)
    angle = 2.0 * np.arctan2(vn, q[..., 0])
    safe = vn > 0
    axis = np.where(safe[..., None], v / np.where(safe, vn, 1.0)[..., None], [1.0, 0.0, 0.0])
    return axis, angle


def _sinc(x: np.ndarray) -> np.ndarray:
    """sin(x)/x, exact at 0."""
    return np.sinc(x / np.pi)


def quaternion_exp(q: np.ndarray) -> np.ndarray:
    r""":math:`e^{(w, \mathbf v)} = e^w (\cos|\mathbf v|, \sin|\mathbf v| \, \mathbf v/|\mathbf v|)`."""
    v = q[..., 1:]
    theta = norm(v)
    ew = np.exp(q[..., 0])
    out = np.empty(q.shape)
    out[..., 0] = ew * np.cos(theta)
    out[..., 1:] = (ew * _sinc(theta))[..., None] * v
    return out


def quaternion_log(q: np.ndarray) -> np.ndarray:
    r""":math:`\ln \hat q = (\ln n(\hat q), \operatorname{atan2}(|\mathbf v|, w)\, \mathbf v/|\mathbf v|)` for q != 0.

    The principal logarithm, angle in [0, pi]; for a negative real q the axis
    is not determined and x is taken.
    """
    v = q[..., 1:]
    vn = norm(v)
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
        out[bad, 1:] = 0.0
        out[bad, 1] = np.pi
    return out


def quaternion_power(q: np.ndarray, t: np.ndarray) -> np.ndarray:
    r""":math:`\hat q^t = e^{t \ln \hat q}`; for unit q, :math:`(\cos t\varphi, \sin t\varphi\, \mathbf u)` (eq. 40).

    q != 0; t (...) broadcasts against the batch shape of q.
    """
    return quaternion_exp(t[..., None] * quaternion_log(q))


def canonical(q: np.ndarray) -> np.ndarray:
    """The same rotations with w > 0, or, where w == 0, the first non-zero entry positive (a new array)."""
    q = np.array(q, dtype=float, copy=True)
    flat = q.reshape(-1, 4)
    nz = flat != 0
    first = np.argmax(nz, axis=-1)
    lead = flat[np.arange(flat.shape[0]), first]
    flat[lead < 0] *= -1.0
    return q


#: s and t count as opposite where |s + t| (unit s, t) is at most this. Rounding in the
#: normalized s and t leaves |s + t| with an error of about 1e-15, so below this bound
#: s + t may be noise, even noise along s (then s x (s + t) vanishes and the quaternion
#: would come out as the identity). The rotation by pi about a perpendicular axis that
#: replaces it turns s into -s, within |s + t| <= 1e-14 of t.
OPPOSITE_TOLERANCE = 1e-14


def two_vectors_quaternion(s: np.ndarray, t: np.ndarray) -> np.ndarray:
    r"""The shortest rotation turning unit s into unit t, as unit quaternions (s, t of one shape (..., 3)).

    With unit s, t this is :math:`(1 + s \cdot t, s \times t)` normalized. It
    is computed with the half-way vector :math:`h = s + t`, exact where s and
    t are nearly opposite (Sterbenz): :math:`1 + s \cdot t = \tfrac12 |h|^2`
    and :math:`s \times t = s \times h`, so the quaternion is
    :math:`(\tfrac12 |h|, s \times h / |h|)` up to normalization (scaled by
    :math:`1/|h|` so that nothing underflows). Where
    :math:`|h| \le` :data:`OPPOSITE_TOLERANCE` every axis perpendicular to s is
    (to rounding) shortest: the one of the lecture's eq. 13 is taken, angle pi.
    """
    h = s + t
    hn = norm(h)
    q = np.empty(s.shape[:-1] + (4,))
    q[..., 0] = 0.5 * hn
    safe = np.where(hn > 0, hn, 1.0)[..., None]
    q[..., 1:] = np.cross(s, h / safe)
    opposite = hn <= OPPOSITE_TOLERANCE
    if np.any(opposite):
        q[opposite, 0] = 0.0
        q[opposite, 1:] = basis_second_vector(s[opposite])
    return q / norm(q)[..., None]


def rotation_distance(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    r""":math:`\min(|\hat p - \hat q|, |\hat p + \hat q|)` of unit quaternions: 0 for the same rotation (q and -q)."""
    return np.minimum(np.linalg.norm(p - q, axis=-1), np.linalg.norm(p + q, axis=-1))


def draw_unit_quaternions(gen: np.random.Generator, shape: tuple) -> np.ndarray:
    """Unit quaternions uniformly distributed over rotations (normalized Gaussian 4-vectors), shape + (4,)."""
    q = gen.standard_normal(shape + (4,))
    n = np.linalg.norm(q, axis=-1, keepdims=True)
    # A draw of norm 0 has probability 0; redraw to be exact anyway.
    while np.any(n < 1e-12):  # pragma: no cover
        bad = (n < 1e-12)[..., 0]
        q[bad] = gen.standard_normal((int(bad.sum()), 4))
        n = np.linalg.norm(q, axis=-1, keepdims=True)
    return q / n
