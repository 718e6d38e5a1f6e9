"""Shapes and scene geometry, below both renderers: numpy only, no drawing.

Everything an explorer's 3D view shows is computed here once, as plain arrays, and drawn by
either renderer: the three.js scene (:mod:`rotlab.scene.three`, which sends the arrays to
the browser) and matplotlib (:mod:`rotlab.plot`, which turns them into artists, used by
:mod:`rotlab.scene.mpl`). This module imports numpy, :mod:`rotlab` and :mod:`rotlab.style`
and nothing else (``tests/test_structure.py`` checks it): no matplotlib, no widget.

What is here
------------
Poses and views
    ``as_matrix(R)`` (None -> identity; a checked 3x3), ``unit(v)``, ``DEFAULT_VIEW`` (the
    course's (elevation, azimuth) in degrees), ``eye_vector(elev, azim)``,
    ``away_alignment(d, elev, azim)`` (label placement: the text alignment that makes a
    label at ``d`` run away from the origin on the screen); ``pose_words(name, R)`` and
    ``vector_words(v)`` (a pose and a point in words, for screen readers).
Meshes (faces of shape (n, 4, 3) in the body frame, triangles repeat their last vertex)
    ``airplane_model(nose="x", up="z")``, ``camera_model()`` -> ``(faces, colors)``,
    ``MODEL_COLORS``; ``camera_frustum()`` (the camera's view frustum as line segments);
    ``arrow_geometry(start, end, head)`` (an arrow's shaft and cone).
Arcs, paths and rings
    ``great_circle(a, b, n=65)``, ``sphere_lines(meridians=12, parallels=7)``;
    ``axis_angle_geometry(axis, angle, ...)`` and ``axis_angle_label(label, angle)``;
    ``gimbal_frames(angles, seq)``, ``gimbal_lock_value(seq)``, ``gimbal_rings(angles, seq)``,
    ``gimbal_ring_lines(rings)``.

Conventions as in :mod:`rotlab`: column vectors, active rotations (a model turned by ``R``
has vertices ``R v``: ``faces @ R.T``), radians unless ``degrees=True``.

Adding a shape
--------------
1. Its geometry goes here, as a function of the pose returning arrays (and a doctest).
2. Each renderer gets a panel method of the same name and signature, declared once in
   :class:`rotlab.scene.panel.Panel`: :class:`rotlab.scene.three.ThreePanel` sends the
   arrays to the browser (a new object kind needs ``js/src/scene.js`` too),
   :class:`rotlab.scene.mpl.MatplotlibPanel` draws them with a :mod:`rotlab.plot` handle.
3. An explorer (``rotlab/widgets/nbNN_*.py``) calls ``panel.<shape>(...)`` and
   ``handle.update(...)``; it never knows which renderer draws.

Examples
--------
>>> import numpy as np
>>> from rotlab import shapes
>>> faces, colors = shapes.airplane_model()
>>> R = np.array([[0., -1, 0], [1, 0, 0], [0, 0, 1]])    # 90 degrees about z
>>> turned = faces @ shapes.as_matrix(R).T              # every vertex v becomes R v
>>> float(faces[..., 0].max()), float(turned[..., 1].max())   # the nose: from +x to +y
(1.0, 1.0)
"""

from __future__ import annotations

import numpy as np

import rotlab
from rotlab import style

__all__ = [
    "DEFAULT_VIEW",
    "MODEL_COLORS",
    "as_matrix",
    "unit",
    "eye_vector",
    "away_alignment",
    "pose_words",
    "vector_words",
    "airplane_model",
    "camera_model",
    "camera_frustum",
    "arrow_geometry",
    "sphere_lines",
    "great_circle",
    "axis_angle_geometry",
    "axis_angle_label",
    "gimbal_frames",
    "gimbal_lock_value",
    "gimbal_rings",
    "gimbal_ring_lines",
]

#: Default camera (elevation, azimuth) in degrees for every 3D view of the course.
DEFAULT_VIEW = (22.0, -58.0)

#: Face colours of the models: :data:`rotlab.style.MODEL_COLORS` (the course's one palette).
MODEL_COLORS = style.MODEL_COLORS

_LETTERS = "xyz"


# --------------------------------------------------------------------------- poses and views
def unit(v):
    """``v / |v|`` for a non-zero finite 3-vector (raises ``ValueError`` otherwise).

    >>> unit([0, 3, 4]).tolist()
    [0.0, 0.6, 0.8]
    """
    v = np.asarray(v, dtype=float)
    n = np.linalg.norm(v)
    if not np.isfinite(n) or n == 0.0:
        raise ValueError(f"expected a non-zero finite 3-vector, got {v!r}")
    return v / n


def _perpendicular(d):
    """A unit vector perpendicular to the unit vector ``d`` (continuous away from y)."""
    ref = np.array([0.0, 1.0, 0.0]) if abs(d[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    p = np.cross(d, ref)
    return p / np.linalg.norm(p)


def _basic(axis_letter, angle):
    """Rotation about one of x/y/z (eqs. 3-5): ``rotlab.rx``, ``ry`` or ``rz``."""
    return {"x": rotlab.rx, "y": rotlab.ry, "z": rotlab.rz}[axis_letter.lower()](angle)


def as_matrix(R):
    """The pose ``R`` as a float 3x3 array: None is the identity; any finite 3x3 matrix passes
    (a matrix that is not a rotation is drawn distorted, on purpose).

    >>> as_matrix(None).tolist() == np.eye(3).tolist()
    True
    """
    if R is None:
        return np.eye(3)
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3):
        raise ValueError(f"R: expected a 3x3 matrix, got shape {R.shape}")
    if not np.all(np.isfinite(R)):
        raise ValueError("R: expected finite numbers, got NaN or inf")
    return R


def eye_vector(elev, azim):
    """Unit vector from the origin towards the viewer, for a view (elevation, azimuth) in
    degrees as matplotlib's ``view_init`` reads them.

    >>> np.allclose(eye_vector(90, 0), [0, 0, 1])
    True
    """
    e, a = np.radians(elev), np.radians(azim)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def away_alignment(d, elev, azim, threshold=0.35):
    """Text alignment (ha, va) that makes a label at ``d`` extend away from the origin.

    ``d`` is projected on the screen's right and up directions of the view (elevation,
    azimuth in degrees): a label to the right of the origin is left-aligned, one above it
    bottom-aligned, and so on (``"center"`` when that component is small).

    >>> away_alignment([0, 0, 1], 22, -58)     # straight up on the screen
    ('center', 'bottom')
    """
    d = np.asarray(d, dtype=float)
    e, a = np.radians(elev), np.radians(azim)
    right = np.array([-np.sin(a), np.cos(a), 0.0])
    up = np.array([-np.sin(e) * np.cos(a), -np.sin(e) * np.sin(a), np.cos(e)])
    sx, sy = float(d @ right), float(d @ up)
    norm = np.hypot(sx, sy)
    if norm < 1e-9:
        return "center", "center"
    ha = "left" if sx > threshold * norm else ("right" if sx < -threshold * norm else "center")
    va = "bottom" if sy > threshold * norm else ("top" if sy < -threshold * norm else "center")
    return ha, va


# --------------------------------------------------------------------------- meshes
def _quads(polys):
    """Pad triangles to quads (repeat the last vertex) so faces stack as (n, 4, 3)."""
    out = []
    for p in polys:
        p = np.asarray(p, dtype=float)
        if len(p) == 3:
            p = np.vstack([p, p[-1:]])
        out.append(p)
    return np.array(out)


def airplane_model(nose="x", up="z"):
    """A low-poly airplane: fuselage, wings, tailplane and a tail fin.

    The airplane is 2 units long (from -1 to 1 along the nose axis), its wings span 1.8
    units. The nose cone is dark slate and the fin yellow, so front and top are never
    ambiguous, whatever the rotation.

    Parameters
    ----------
    nose : {"x", "y", "z", "-x", "-y", "-z"}, optional
        Body axis the nose points along.
    up : {"x", "y", "z", "-x", "-y", "-z"}, optional
        Body axis the tail fin points along (must be perpendicular to ``nose``).

    Returns
    -------
    faces : ndarray, shape (n, 4, 3)
        Polygons in the body frame (triangles repeat their last vertex).
    colors : list of str
        One face colour per polygon.

    Examples
    --------
    >>> from rotlab import shapes
    >>> faces, colors = shapes.airplane_model()
    >>> faces.shape[1:], float(faces[..., 0].max()), len(colors) == len(faces)
    ((4, 3), 1.0, True)
    """
    polys, colors = [], []

    def add(poly, color):
        polys.append(poly)
        colors.append(color)

    n = np.array([1.0, 0.0, 0.0])
    xa, xb = 0.55, -0.55
    a = [(xa, 0.11, 0.10), (xa, -0.11, 0.10), (xa, -0.11, -0.09), (xa, 0.11, -0.09)]
    b = [(xb, 0.07, 0.09), (xb, -0.07, 0.09), (xb, -0.07, -0.05), (xb, 0.07, -0.05)]
    tail = (-1.0, 0.0, 0.05)
    for i in range(4):
        j = (i + 1) % 4
        add([n, a[i], a[j]], MODEL_COLORS["nose"])
        add([a[i], a[j], b[j], b[i]], MODEL_COLORS["fuselage"])
        add([b[i], b[j], tail], MODEL_COLORS["fuselage"])
    for s in (1.0, -1.0):
        add([(0.32, s * 0.10, -0.02), (-0.02, s * 0.90, 0.04), (-0.22, s * 0.90, 0.04),
             (-0.22, s * 0.10, -0.02)], MODEL_COLORS["wing"])
        add([(-0.62, s * 0.06, 0.03), (-0.85, s * 0.40, 0.05), (-0.96, s * 0.40, 0.05),
             (-0.93, s * 0.06, 0.03)], MODEL_COLORS["tail"])
    add([(-0.55, 0.0, 0.09), (-0.90, 0.0, 0.50), (-1.00, 0.0, 0.50), (-0.98, 0.0, 0.05)],
        MODEL_COLORS["fin"])
    faces = _quads(polys)
    return faces @ _body_axes(nose, up).T, colors


def _axis_vector(spec):
    spec = spec.strip().lower()
    sign = -1.0 if spec.startswith("-") else 1.0
    letter = spec.lstrip("+-")
    if letter not in ("x", "y", "z"):
        raise ValueError(f"expected one of x, y, z, -x, -y, -z, got {spec!r}")
    v = np.zeros(3)
    v[_LETTERS.index(letter)] = sign
    return v


def _body_axes(nose, up):
    """Matrix taking the model's (nose=x, up=z) frame to the requested one."""
    f, u = _axis_vector(nose), _axis_vector(up)
    if abs(f @ u) > 0:
        raise ValueError(f"nose and up must be perpendicular, got nose={nose!r}, up={up!r}")
    return np.column_stack([f, np.cross(u, f), u])


def camera_model():
    """A low-poly camera in the lecture's camera frame: it looks along -z, up is +y.

    The body is a grey box, the lens a near-black truncated pyramid whose front glass is
    deep pink (the view direction's colour) and points along -z, and a yellow viewfinder sits on top (+y).

    Returns
    -------
    faces : ndarray, shape (n, 4, 3)
    colors : list of str

    Examples
    --------
    >>> from rotlab import shapes
    >>> faces, colors = shapes.camera_model()
    >>> float(faces[..., 2].min())   # the lens front is the most negative z
    -1.0
    """
    polys, colors = [], []

    def box(lo, hi, color, front_color=None):
        (x0, y0, z0), (x1, y1, z1) = lo, hi
        c = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
             (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
        for idx, col in (((0, 1, 2, 3), front_color or color), ((4, 5, 6, 7), color),
                         ((0, 1, 5, 4), color), ((2, 3, 7, 6), color),
                         ((1, 2, 6, 5), color), ((0, 3, 7, 4), color)):
            polys.append([c[i] for i in idx])
            colors.append(col)

    box((-0.55, -0.4, -0.3), (0.55, 0.4, 0.45), MODEL_COLORS["camera"])
    box((-0.18, 0.4, -0.15), (0.18, 0.62, 0.2), MODEL_COLORS["fin"])
    # lens: from a square at z=-0.3 (half 0.28) to a square at z=-1.0 (half 0.36)
    back = [(-0.28, -0.28), (0.28, -0.28), (0.28, 0.28), (-0.28, 0.28)]
    front = [(-0.36, -0.36), (0.36, -0.36), (0.36, 0.36), (-0.36, 0.36)]
    for i in range(4):
        j = (i + 1) % 4
        polys.append([(*back[i], -0.3), (*back[j], -0.3), (*front[j], -1.0), (*front[i], -1.0)])
        colors.append(MODEL_COLORS["lens"])
    polys.append([(*p, -1.0) for p in front])
    colors.append(MODEL_COLORS["glass"])
    return _quads(polys), colors


_FRUSTUM_NEAR, _FRUSTUM_FAR = 1.0, 2.6   # z distances of its near and far rectangles


def camera_frustum():
    """Edges of the lecture camera's view frustum along -z, as pairs of points (body frame).

    It starts at the lens front (z = -1, the :func:`camera_model` scale) and has an "up"
    tick on its far rectangle (+y); turn it with the camera (``segments @ R.T``).

    Returns
    -------
    ndarray, shape (2k, 3)
        Rows ``2i`` and ``2i + 1`` are the ends of edge ``i``.

    Examples
    --------
    >>> from rotlab import shapes
    >>> seg = shapes.camera_frustum()
    >>> seg.shape, float(seg[:, 2].max())
    ((20, 3), -1.0)
    """
    hx, hy = 0.36, 0.36
    near = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
    k = 2.0
    far = [(k * x, k * y) for x, y in near]
    segs = []
    for i in range(4):
        j = (i + 1) % 4
        segs += [(*near[i], -_FRUSTUM_NEAR), (*far[i], -_FRUSTUM_FAR)]
        segs += [(*far[i], -_FRUSTUM_FAR), (*far[j], -_FRUSTUM_FAR)]
    # an "up" tick on the far rectangle (+y)
    segs += [(-0.25 * k * hx, k * hy, -_FRUSTUM_FAR), (0.0, 1.45 * k * hy, -_FRUSTUM_FAR),
             (0.0, 1.45 * k * hy, -_FRUSTUM_FAR), (0.25 * k * hx, k * hy, -_FRUSTUM_FAR)]
    return np.array(segs, dtype=float)



def arrow_geometry(start, end, head=0.12, sides=10):
    """An arrow from ``start`` to ``end``: its shaft and the faces of its cone head.

    The head is ``head`` long (at most half the arrow), its base radius 0.38 of that; the
    shaft ends inside the cone.

    Returns
    -------
    dict
        ``shaft`` (2, 3): the shaft's ends; ``faces`` (sides, 4, 3): the cone's triangles
        (tip first, the last vertex repeated), or None for an arrow of zero length.

    Examples
    --------
    >>> from rotlab import shapes
    >>> g = shapes.arrow_geometry([0, 0, 0], [0, 0, 1], head=0.2)
    >>> g["faces"].shape, g["faces"][0, 0].tolist()
    ((10, 4, 3), [0.0, 0.0, 1.0])
    """
    start = np.asarray(start, dtype=float)
    end = np.asarray(end, dtype=float)
    vec = end - start
    length = np.linalg.norm(vec)
    if length < 1e-12:
        return {"shaft": np.stack([start, start]), "faces": None}
    d = vec / length
    h = min(head, 0.5 * length)
    base = end - h * d
    u = _perpendicular(d)
    w = np.cross(d, u)
    phi = np.linspace(0.0, 2 * np.pi, sides + 1)
    ring = base + 0.38 * h * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * w)
    faces = np.empty((sides, 4, 3))
    faces[:, 0] = end
    faces[:, 1] = ring[:-1]
    faces[:, 2] = ring[1:]
    faces[:, 3] = ring[1:]
    return {"shaft": np.stack([start, base + 0.3 * h * d]), "faces": faces}


# --------------------------------------------------------------------------- arcs and paths
def sphere_lines(meridians=12, parallels=7, n=73):
    """A wireframe unit sphere: ``meridians`` great circles through the poles and
    ``parallels`` circles of latitude, each a closed polyline of ``n`` points.

    Examples
    --------
    >>> from rotlab import shapes
    >>> lines = shapes.sphere_lines(meridians=8, parallels=5)
    >>> len(lines), lines[0].shape
    (13, (73, 3))
    """
    u = np.linspace(0, 2 * np.pi, n)
    segs = []
    for lon in np.linspace(0, np.pi, meridians, endpoint=False):
        segs.append(np.column_stack([np.cos(lon) * np.cos(u), np.sin(lon) * np.cos(u),
                                     np.sin(u)]))
    for lat in np.linspace(-np.pi / 2, np.pi / 2, parallels + 2)[1:-1]:
        segs.append(np.column_stack([np.cos(lat) * np.cos(u), np.cos(lat) * np.sin(u),
                                     np.full_like(u, np.sin(lat))]))
    return segs


def great_circle(a, b, n=65):
    """Points on the shorter great-circle arc from direction ``a`` to direction ``b``.

    Parameters
    ----------
    a, b : array_like, shape (3,)
        Non-zero vectors (normalised here); for antiparallel inputs any half circle is
        returned.
    n : int, optional
        Number of points, ends included.

    Returns
    -------
    ndarray, shape (n, 3)
        Unit vectors; the spherical interpolation of ``a`` and ``b``.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import shapes
    >>> p = shapes.great_circle([1, 0, 0], [0, 1, 0], n=3)
    >>> np.allclose(p[1], [np.sqrt(.5), np.sqrt(.5), 0])
    True
    """
    a, b = unit(a), unit(b)
    omega = np.arccos(np.clip(a @ b, -1.0, 1.0))
    t = np.linspace(0.0, 1.0, n)[:, None]
    if omega < 1e-9:
        return np.repeat(a[None], n, axis=0)
    if np.pi - omega < 1e-9:
        c = _perpendicular(a)
        return np.cos(np.pi * t) * a + np.sin(np.pi * t) * c
    return (np.sin((1 - t) * omega) * a + np.sin(t * omega) * b) / np.sin(omega)




# --------------------------------------------------------------------------- axis-angle
def axis_angle_label(label, angle):
    """The text beside a rotation axis: ``"n, 60°"`` (``angle`` in radians).

    >>> axis_angle_label("n", np.pi / 3)
    'n, 60°'
    """
    prefix = f"{label}, " if label else ""
    return f"{prefix}{np.degrees(angle):.0f}°"


def axis_angle_geometry(axis, angle, *, degrees=False, length=1.35, radius=0.45, height=0.6):
    """Points that draw a rotation axis with the arc of its angle (both renderers use them).

    Returns
    -------
    dict
        ``axis`` (unit n), ``angle`` (radians), ``tip`` (= length n), ``back`` (2, 3) the
        dashed continuation through the origin, ``arc`` (k, 3) from the reference
        direction s (eq. 13) turning by the right-hand rule, ``spokes`` (3, 3),
        ``head`` (start, end) of the arc's arrow head or None for a zero angle,
        ``text_at`` (3,).

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import shapes
    >>> g = shapes.axis_angle_geometry([0, 0, 2], 90, degrees=True, radius=0.5, height=0.6)
    >>> np.allclose(g["arc"][[0, -1]], [[0, -0.5, 0.6], [0.5, 0, 0.6]])
    True
    """
    n = unit(axis)
    angle = float(np.radians(angle) if degrees else angle)
    L = float(length)
    s, t = _reference_basis(n)
    c = height * n
    phi = np.linspace(0.0, angle, max(2, int(abs(angle) / np.pi * 48) + 2))
    pts = c + radius * (np.cos(phi)[:, None] * s + np.sin(phi)[:, None] * t)
    head = None
    if abs(angle) > 1e-6:
        sign = 1.0 if angle > 0 else -1.0
        tangent = sign * (-np.sin(angle) * s + np.cos(angle) * t)
        head = (pts[-1] - 0.11 * tangent, pts[-1] + 0.02 * tangent)
    return {"axis": n, "angle": angle, "tip": L * n, "back": np.stack([-L * n, np.zeros(3)]),
            "arc": pts, "spokes": np.stack([pts[0], c, pts[-1]]), "head": head,
            "text_at": (L + 0.1) * n}


def _reference_basis(n):
    """(s, t) completing the unit vector ``n``: eqs. 13-15, ``rotlab.complete_basis``."""
    M = rotlab.complete_basis(n)
    return M[1], M[2]



# --------------------------------------------------------------------------- gimbal
def _check_seq(seq):
    if not isinstance(seq, str):
        raise TypeError(f"seq: expected a 3-letter string such as 'XYZ', got {type(seq).__name__}")
    if (len(seq) != 3 or not (seq.isupper() or seq.islower())
            or any(c not in "xyz" for c in seq.lower())
            or seq[0].lower() == seq[1].lower() or seq[1].lower() == seq[2].lower()):
        raise ValueError(f"seq: expected one of the 12 Euler sequences over x/y/z, all upper "
                         f"case (intrinsic) or all lower case (extrinsic), got {seq!r}")
    return seq


def gimbal_lock_value(seq):
    """The middle angle (radians) at which the Euler sequence ``seq`` is in gimbal lock.

    Tait-Bryan sequences (three different axes, e.g. ``"XYZ"``) lock at ``+-pi/2``, proper
    Euler sequences (first axis = last, e.g. ``"ZXZ"``) at ``0`` and ``pi``. The positive
    (or zero) value is returned.

    Examples
    --------
    >>> from rotlab import shapes
    >>> float(shapes.gimbal_lock_value("XYZ")), float(shapes.gimbal_lock_value("zxz"))
    (1.5707963267948966, 0.0)
    """
    seq = _check_seq(seq)
    return 0.0 if seq[0].lower() == seq[2].lower() else np.pi / 2


def _intrinsic_order(angles, seq):
    """Axes letters and angles in the order outer -> inner ring (intrinsic order)."""
    if seq.isupper():
        return seq.lower(), tuple(angles)
    return seq[::-1], tuple(angles)[::-1]


def gimbal_frames(angles, seq, degrees=False):
    """The partial rotations that turn the three rings of a gimbal for ``seq``.

    For an intrinsic sequence ``"ABC"`` the rings turn by ``F1 = R_A(a)``,
    ``F2 = F1 R_B(b)`` and ``F3 = F2 R_C(c) = R``. An extrinsic sequence ``"abc"`` equals
    the intrinsic ``"CBA"`` with the angles reversed, so its outer ring turns with the
    *third* angle.

    Parameters
    ----------
    angles : array_like, shape (3,)
    seq : str
        One of the 12 sequences, upper case intrinsic, lower case extrinsic.
    degrees : bool, optional

    Returns
    -------
    ndarray, shape (3, 3, 3)
        ``F1, F2, F3``; ``F3`` is the full rotation.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import shapes
    >>> F = shapes.gimbal_frames([0.1, 0.2, 0.3], "XYZ")
    >>> import rotlab
    >>> np.allclose(F[2], rotlab.euler_to_matrix([0.1, 0.2, 0.3], "XYZ"))
    True
    """
    seq = _check_seq(seq)
    ang = np.asarray(angles, dtype=float).reshape(3)
    if degrees:
        ang = np.radians(ang)
    letters, ordered = _intrinsic_order(ang, seq)
    F1 = _basic(letters[0], ordered[0])
    F2 = F1 @ _basic(letters[1], ordered[1])
    F3 = F2 @ _basic(letters[2], ordered[2])
    return np.stack([F1, F2, F3])


#: Ring colours: the colour of the ring's axis, and a darker shade for an axis used twice.
_RING_SHADES = {"x": (style.AXIS_COLORS["x"], "#8c1a1a"), "y": (style.AXIS_COLORS["y"], "#1a661a"),
                "z": (style.AXIS_COLORS["z"], "#124870")}


def gimbal_rings(angles, seq, *, degrees=False, radii=(1.0, 0.86, 0.72)):
    """Where the three rings of a gimbal are (both renderers draw from this).

    Returns
    -------
    dict
        ``letters``: rotation axes outer -> inner; ``frames``: :func:`gimbal_frames`;
        ``planes`` (3, 3, 3): for each ring an orthonormal matrix whose first column is
        the ring's rotation axis (its pivots), second column the other in-plane direction
        and third the ring's normal, so the ring is the circle in the plane of the first
        two columns; ``colors``: ring colours (the colour of the ring's axis, darker when
        a proper Euler sequence uses the axis again); ``radii``; ``axle``: how far each
        ring's pivots reach.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import shapes
    >>> g = shapes.gimbal_rings([0, 90, 0], "XYZ", degrees=True)      # gimbal lock
    >>> bool(np.isclose(abs(g["planes"][0][:, 0] @ g["planes"][2][:, 0]), 1.0))
    True
    """
    seq = _check_seq(seq)
    letters, _ = _intrinsic_order((0, 0, 0), seq)
    frames = gimbal_frames(angles, seq, degrees=degrees)
    e = np.eye(3)
    idx = ["xyz".index(c) for c in letters]
    third = ({0, 1, 2} - {idx[1], idx[2]}).pop()
    plane_axes = [(idx[0], idx[1]), (idx[1], idx[2]), (idx[2], third)]
    planes = np.empty((3, 3, 3))
    for i in range(3):
        u, v = frames[i] @ e[plane_axes[i][0]], frames[i] @ e[plane_axes[i][1]]
        planes[i] = np.column_stack([u, v, np.cross(u, v)])
    colors = [_RING_SHADES[c][1 if c in letters[:i] else 0] for i, c in enumerate(letters)]
    return {"letters": letters, "frames": frames, "planes": planes, "colors": colors,
            "radii": tuple(radii), "axle": [radii[0] + 0.14, radii[0], radii[1]]}


def gimbal_ring_lines(rings, n=97):
    """The polylines of the three rings of :func:`gimbal_rings`: each ring's circle, a
    break (a row of NaN), then its two pivots (axle stubs, NaN between them).

    Returns
    -------
    list of 3 ndarray, shape (n + 6, 3)
        Outer, middle, inner; a renderer splits them where it needs to (matplotlib draws
        the half behind the centre and the half in front as two lines).

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import shapes
    >>> lines = shapes.gimbal_ring_lines(shapes.gimbal_rings([0, 0, 0], "XYZ"))
    >>> [p.shape for p in lines][0], bool(np.allclose(np.linalg.norm(lines[0][:97], axis=1), 1))
    ((103, 3), True)
    """
    phi = np.linspace(0.0, 2 * np.pi, n)
    out = []
    for i in range(3):
        u, v = rings["planes"][i, :, 0], rings["planes"][i, :, 1]
        r = rings["radii"][i]
        circle = r * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v)
        p = u                      # the ring turns about its first in-plane axis
        reach = rings["axle"][i]
        axle = np.array([r * p, reach * p, [np.nan] * 3, -r * p, -reach * p])
        out.append(np.vstack([circle, [[np.nan] * 3], axle]))
    return out


# --------------------------------------------------------------------------- in words
def vector_words(v, nd=2):
    """A point or direction as a screen reader reads it: ``"(0.58, 0.58, 0.58)"``.

    >>> vector_words([1, -0.0001, 0.5])
    '(1.00, 0.00, 0.50)'
    """
    v = np.asarray(v, dtype=float).reshape(-1)
    txt = (f"{x:.{nd}f}" for x in v)
    return "(" + ", ".join(t.replace("-0." + "0" * nd, "0." + "0" * nd) for t in txt) + ")"


def pose_words(name, R):
    """A pose in words: ``"airplane turned 80° about (0.58, 0.58, 0.58)"``.

    ``R`` is a 3x3 matrix (or its 9 numbers row by row); one that is not a rotation (a
    matrix lerp) is said to be distorted, an identity to be at rest. The scene's live
    description and the figures' text alternatives (:mod:`rotlab.plot`) both say poses so.

    >>> import rotlab
    >>> pose_words("airplane", rotlab.rz(90, degrees=True))
    'airplane turned 90° about (0.00, 0.00, 1.00)'
    >>> pose_words("frame x', y', z'", None)
    "frame x', y', z' at rest (not turned)"
    >>> pose_words("airplane", [[1, 0, 0], [0, 1, 0], [0, 0, 0]])
    'airplane distorted: not a rotation (det 0.00)'
    """
    M = np.eye(3) if R is None else np.asarray(R, dtype=float).reshape(3, 3)
    if np.max(np.abs(M.T @ M - np.eye(3))) > 1e-3:       # a matrix lerp: not a rotation
        return f"{name} distorted: not a rotation (det {np.linalg.det(M):.2f})"
    R = rotlab.nearest_rotation(M)                       # sent rounded to 6 decimals
    axis, angle = rotlab.matrix_to_axis_angle(R, degrees=True)
    if abs(angle) < 0.5:
        return f"{name} at rest (not turned)"
    return f"{name} turned {angle:.0f}° about {vector_words(axis)}"
