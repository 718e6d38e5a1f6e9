"""The three.js renderer: a live 3D scene in the browser (an anywidget) and its panels.

:class:`Scene` is an `anywidget <https://anywidget.dev>`_ widget drawn with three.js (the
bundle ``rotlab/static/scene.js`` is built once from ``js/`` and ships in the package: no
node, no network). Python owns the maths: the kernel sends the *poses* (3x3 matrices, arrow
ends, points of paths, all computed by rotlab and :mod:`rotlab.shapes`); the browser only
draws them, lets the learner orbit (drag or arrow keys), zoom (wheel or + / -) and reset
the view, and reports an arcball drag (or a keyboard grab) on a *grabbable* object as the rotation ``grab = {"id", "q": (w, x, y, z),
"drag"}`` from the start of the drag. The objects (their kind, colours and meshes) are sent
once, together at the first :meth:`Scene.flush` after they were added; each update sends
only the poses.

:class:`ThreePanel` is one panel of a scene: the methods of the description
:class:`rotlab.scene.panel.Panel`, each adding scene objects (kinds ``body``, ``frame``,
``arrow``, ``line``, ``points``, ``sphere``, ``ring``, ``text``, drawn by
``js/src/scene.js``) and returning a handle that sets their poses.

This module imports :mod:`rotlab.shapes` and :mod:`rotlab.scene.panel`, never the other
renderer (:mod:`rotlab.scene.mpl`) nor :mod:`rotlab.plot`; matplotlib only for its colour
names (:func:`body_mesh` writes every colour as ``#rrggbb``).

Public API
----------
``Scene(**traits)``: the widget; ``Scene.add(kind, panel=0, *, grab=False, **params) -> id``,
``Scene.pose(id, **state)``, ``Scene.flush()``, ``Scene.on_grab(callback)``;
traits ``objects``, ``state``, ``panels``, ``width``, ``height``, ``up`` ("z" or "y"),
``view`` ((elevation, azimuth) degrees), ``distance``, ``hint``, ``grab``, ``label``,
``description``; ``Scene.describe()``.
``ThreePanel(scene, index)``; ``body_mesh(faces, colors)``: triangles of a
:mod:`rotlab.shapes` model, as sent to the scene; ``BUNDLE``: the path of the built JS.
"""

from __future__ import annotations

import pathlib

import anywidget
import matplotlib.colors as mcolors
import numpy as np
import traitlets as T

import rotlab
from rotlab import shapes, style

from .panel import Handle, Panel

__all__ = ["Scene", "ThreePanel", "body_mesh", "BUNDLE"]

#: The built three.js bundle (made by ``npm run build`` in ``js/``).
BUNDLE = pathlib.Path(__file__).parent.parent / "static" / "scene.js"

_RUN_ME = "{name}: run this cell to see it (widgets show only while the kernel runs)"


def _r(a, nd=4):
    """A JSON-ready nested list of floats rounded to ``nd`` decimals."""
    return np.round(np.asarray(a, dtype=float), nd).tolist()


def _m(R):
    """A 3x3 matrix as 9 numbers, row by row."""
    return _r(np.asarray(R, dtype=float).reshape(9), 6)


def body_mesh(faces, colors):
    """Triangles of a polygon model (``shapes.airplane_model()``), as the scene draws them.

    Parameters
    ----------
    faces : array_like, shape (n, 4, 3)
        Quads in the body frame; a triangle repeats its last vertex.
    colors : sequence of n colours

    Returns
    -------
    vertices : list of float
        9 numbers per triangle.
    tri_colors : list of str
        One ``"#rrggbb"`` per triangle.

    Examples
    --------
    >>> from rotlab import scene, shapes
    >>> v, c = scene.body_mesh(*shapes.airplane_model())
    >>> len(v) == 9 * len(c), c[0]
    (True, '#2c3e50')
    """
    faces = np.asarray(faces, dtype=float)
    verts, cols = [], []
    for quad, color in zip(faces, colors):
        hexc = mcolors.to_hex(color)
        tris = [(0, 1, 2)]
        if not np.allclose(quad[3], quad[2]) and not np.allclose(quad[3], quad[0]):
            tris.append((0, 2, 3))
        for tri in tris:
            verts.append(quad[list(tri)])
            cols.append(hexc)
    return _r(np.concatenate(verts).ravel()), cols


def _pose_words(name, m):
    """``"airplane turned 80° about (0.58, 0.58, 0.58)"`` for a pose ``m`` (9 numbers)."""
    return shapes.pose_words(name, m)


# --------------------------------------------------------------------------- the widget
class Scene(anywidget.AnyWidget):
    """The live 3D view: three.js in the browser, poses from the kernel.

    Attributes (synced traits)
    --------------------------
    objects : list of dict
        What is drawn: ``{"id", "kind", "panel", ...}`` (kinds ``body``, ``frame``,
        ``arrow``, ``line``, ``points``, ``sphere``, ``ring``, ``text``); sent once: the
        objects of :meth:`add` join it at the next :meth:`flush`, all in one message.
    state : dict
        Object id -> its pose: ``m`` (3x3 matrix, 9 numbers row by row), ``o`` (origin),
        ``a``/``b`` (arrow start and end), ``pts`` (points of a path), ``p`` and ``text``
        (a label), ``visible``.
    panels : list of dict
        Side-by-side panels sharing one view point: ``{"title", "title_color", "legend"}``.
    width, height : int
        Canvas size in CSS pixels (all panels together).
    up : {"z", "y"}
        Which world axis points up on the screen ("z", the course's convention, or "y").
    view : [float, float]
        Home view point (elevation, azimuth) in degrees, as matplotlib's ``view_init``.
    distance : float
        Home camera distance of an empty scene; once objects are drawn the home view fits
        them (the browser frames the sphere about the origin that holds them all).
    grab : dict
        Set by the browser during an arcball drag (or a keyboard grab: key g, then the
        arrows): ``{"id", "q": [w, x, y, z], "drag": n}``, the world rotation from the
        start of drag ``n`` to now.
    label : str
        The scene's accessible name (what a screen reader calls it).
    description : str
        What it shows and the current pose, in words (:meth:`describe`, set at each
        :meth:`flush`), read out politely by a screen reader as it changes.

    Examples
    --------
    >>> from rotlab.scene import Scene
    >>> s = Scene(panels=[{"title": "demo"}])
    >>> i = s.add("frame", labels=["x", "y", "z"], colors=["red", "green", "blue"])
    >>> s.pose(i, m=[1, 0, 0, 0, 1, 0, 0, 0, 1]); s.flush()
    >>> s.state[i]["m"]
    [1, 0, 0, 0, 1, 0, 0, 0, 1]
    >>> s
    <rotlab Scene: run this cell to see it (widgets show only while the kernel runs)>
    """

    _esm = BUNDLE
    objects = T.List(T.Dict()).tag(sync=True)
    state = T.Dict().tag(sync=True)
    panels = T.List(T.Dict(), default_value=[{}]).tag(sync=True)
    width = T.Int(560).tag(sync=True)
    height = T.Int(400).tag(sync=True)
    up = T.Unicode("z").tag(sync=True)
    view = T.List(T.Float(), default_value=list(shapes.DEFAULT_VIEW)).tag(sync=True)
    distance = T.Float(6.0).tag(sync=True)
    hint = T.Unicode("drag: turn the view · wheel: zoom").tag(sync=True)
    grab = T.Dict().tag(sync=True)
    label = T.Unicode("3D view").tag(sync=True)
    description = T.Unicode("").tag(sync=True)

    @T.validate("up")
    def _check_up(self, proposal):
        if proposal["value"] not in ("z", "y"):
            raise T.TraitError(f"up: expected 'z' or 'y', got {proposal['value']!r}")
        return proposal["value"]

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._pending = {}
        self._added = []
        self._count = 0
        self._grab_callbacks = []
        self.flush_count = 0
        self.observe(self._grabbed, names="grab")

    def __repr__(self):
        return f"<{_RUN_ME.format(name='rotlab Scene')}>"

    def add(self, kind, panel=0, *, grab=False, **params):
        """Add an object; returns its id. It joins ``objects`` and goes to the browser with
        the next :meth:`flush`, with every other object added since the last one (so that
        building a scene of n objects sends them once, not n growing lists)."""
        self._count += 1
        oid = f"{kind}{self._count}"
        spec = {"id": oid, "kind": kind, "panel": int(panel), "grab": bool(grab)}
        spec.update(params)
        self._added.append(spec)
        return oid

    def pose(self, oid, **values):
        """Set (part of) an object's pose; sent with the next :meth:`flush`."""
        self._pending.setdefault(oid, {}).update(values)

    def flush(self):
        """Send the objects added and the poses set since the last flush, in one message."""
        with self.hold_sync():
            if self._added:
                self.objects = self.objects + self._added
                self._added = []
            if self._pending:
                new = dict(self.state)
                for oid, vals in self._pending.items():
                    new[oid] = {**new.get(oid, {}), **vals}
                self._pending = {}
                self.state = new
            text = self.describe()
            if text != self.description:
                self.description = text
        self.flush_count += 1

    def describe(self):
        """What the scene shows and the current pose of each named body, in words.

        The browser reads it out (politely) to a screen reader as the poses change: the
        scene itself does no maths. A body's pose is told as one rotation (axis-angle) from
        its rest pose; panels with a title are named.

        Examples
        --------
        >>> import rotlab
        >>> from rotlab.scene import Scene, ThreePanel
        >>> s = Scene(panels=[{"title": "intrinsic"}])
        >>> h = ThreePanel(s, 0).airplane(rotlab.Quaternion.from_axis_angle(
        ...     [1, 1, 1], 80, degrees=True).to_matrix())
        >>> s.flush(); s.description
        'intrinsic: airplane turned 80° about (0.58, 0.58, 0.58).'
        >>> h.update(None); s.flush(); s.description
        'intrinsic: airplane at rest (not turned).'
        """
        panels = self.panels or [{}]
        said = [[] for _ in panels]
        for spec in self.objects:
            name, pose = spec.get("name"), self.state.get(spec["id"], {})
            if spec["kind"] != "body" or not name or pose.get("visible") is False:
                continue
            if "m" not in pose or not 0 <= spec.get("panel", 0) < len(panels):
                continue
            said[spec["panel"]].append(_pose_words(name, pose["m"]))
        parts = []
        for spec, words in zip(panels, said):
            if not words:
                continue
            title = spec.get("title")
            parts.append((f"{title}: " if title else "") + "; ".join(words) + ".")
        return " ".join(parts)

    def on_grab(self, callback):
        """Call ``callback(object_id, dq, drag)`` (``dq`` a :class:`rotlab.Quaternion`)
        whenever the browser reports a drag on a grabbable object."""
        self._grab_callbacks.append(callback)

    def _grabbed(self, change):
        g = change["new"]
        if not g or "q" not in g:
            return
        dq = rotlab.Quaternion(np.asarray(g["q"], dtype=float)).normalized()
        for cb in self._grab_callbacks:
            cb(g.get("id"), dq, g.get("drag"))


# --------------------------------------------------------------------------- panels
class ThreePanel(Panel):
    """One panel of a :class:`Scene`: the methods of :class:`rotlab.scene.panel.Panel`."""

    def __init__(self, scene, index):
        self.scene = scene
        self.index = index

    def _add(self, kind, **params):
        return self.scene.add(kind, self.index, **params)

    def _vis(self, ids):
        def set_(flag):
            for i in ids:
                self.scene.pose(i, visible=flag)
        return set_

    # ---- bodies
    def body(self, faces, colors, R=None, *, scale=1.0, alpha=1.0, grab=False, edges=None,
             name=None):
        verts, cols = body_mesh(faces, colors)
        params = {"vertices": verts, "colors": cols, "scale": float(scale),
                  "opacity": float(alpha)}
        if name:
            params["name"] = str(name)
        if edges is not None:
            params["edges"] = _r(np.asarray(edges).ravel())
            params["edge_color"] = style.VIEW_COLOR       # what the camera sees
        oid = self._add("body", grab=grab, **params)
        return self._posed(oid, R)

    def _posed(self, oid, R):
        """A handle whose ``update(R)`` turns scene object ``oid`` to rotation R (a body, a frame)."""
        handle = Handle(None, self._vis([oid]), [oid])

        def update(R=None):
            handle.R = shapes.as_matrix(R)
            self.scene.pose(oid, m=_m(handle.R))
        handle._update = update
        update(R)
        return handle

    # ---- frames, arrows, labels
    def frame(self, R=None, *, labels=("x", "y", "z"), colors=None, length=1.0, world=False):
        colors = list(colors or [(style.LIGHT_AXIS_COLORS if world else style.AXIS_COLORS)[c]
                                 for c in "xyz"])
        oid = self._add("frame", colors=colors, labels=list(labels) if labels else None,
                        length=float(length), radius=0.011 if world else 0.02,
                        head=0.09 if world else 0.12, label_size=0.15)
        return self._posed(oid, R)

    def arrow(self, start, end, *, color, width=2.0, head=0.12):
        oid = self._add("arrow", color=color, radius=0.008 * width, head=head)
        handle = Handle(None, self._vis([oid]), [oid])

        def update(start, end):
            handle.start = np.asarray(start, dtype=float)
            handle.end = np.asarray(end, dtype=float)
            self.scene.pose(oid, a=_r(start), b=_r(end))
        handle._update = update
        update(start, end)
        return handle

    def text(self, xyz, string, *, color="#222222", size=0.15):
        oid = self._add("text", color=color, text=string, size=size)

        def update(xyz=None, string=None, away=None):     # the label stays centred
            vals = {}
            if xyz is not None:
                vals["p"] = _r(xyz)
            if string is not None:
                vals["text"] = string
            self.scene.pose(oid, **vals)
        update(xyz, string)
        return Handle(update, self._vis([oid]), [oid])

    # ---- paths
    def path(self, points, *, color="#000000", width=2.0, dashed=False, alpha=1.0,
             endpoint=False, dot=0.045):
        lid = self._add("line", color=color, width=float(width), dashed=bool(dashed),
                        opacity=float(alpha))
        ids = [lid]
        pid = None
        if endpoint:
            pid = self._add("points", color=color, size=dot)
            ids.append(pid)

        handle = Handle(None, self._vis(ids), ids)

        def update(points):
            pts = np.asarray(points, dtype=float).reshape(-1, 3)
            handle.points = pts
            self.scene.pose(lid, pts=_r(pts))
            if pid is not None:
                self.scene.pose(pid, pts=_r(pts[-1:]))
        handle._update = update
        update(points)
        return handle

    def points(self, points, *, color="#000000", size=0.05):
        oid = self._add("points", color=color, size=size)
        handle = Handle(None, self._vis([oid]), [oid])

        def update(points):
            handle.points = np.asarray(points, dtype=float).reshape(-1, 3)
            self.scene.pose(oid, pts=_r(handle.points))
        handle._update = update
        update(points)
        return handle

    def unit_sphere(self, *, meridians=12, parallels=7):
        oid = self._add("sphere", meridians=meridians, parallels=parallels)
        return Handle(lambda: None, self._vis([oid]), [oid])

    # ---- compound: axis with angle arc, gimbal
    def axis_angle(self, axis, angle, *, degrees=False, length=1.35, radius=0.45, height=0.6,
                   color=style.AXIS_COLOR, label="n"):
        back = self._add("line", color=color, width=1.5, dashed=True, opacity=1.0)
        ax_arrow = self._add("arrow", color=color, radius=0.014, head=0.14)
        arc = self._add("line", color=color, width=3.0, opacity=1.0)
        spokes = self._add("line", color=color, width=1.0, opacity=0.7)
        head = self._add("arrow", color=color, radius=0.0, head=0.13)
        # the label sits just past the arrow's tip, beside it on the screen (anchor "away"):
        # never over the arrow, nor over a frame axis the arrow runs along
        text = self._add("text", color=color, text="", size=0.14, anchor="away")
        ids = [back, ax_arrow, arc, spokes, head, text]
        handle = Handle(None, self._vis(ids), ids)
        handle.label = label

        def update(axis, angle, degrees=False):
            g = shapes.axis_angle_geometry(axis, angle, degrees=degrees, length=length,
                                           radius=radius, height=height)
            sc = self.scene
            sc.pose(back, pts=_r(g["back"]))
            sc.pose(ax_arrow, a=[0.0, 0.0, 0.0], b=_r(g["tip"]))
            sc.pose(arc, pts=_r(g["arc"]))
            sc.pose(spokes, pts=_r(g["spokes"]))
            if g["head"] is None:
                sc.pose(head, visible=False)
            else:
                sc.pose(head, visible=handle.visible, a=_r(g["head"][0]), b=_r(g["head"][1]))
            sc.pose(text, p=_r(g["tip"] + 0.04 * g["axis"]), d=_r(g["axis"]),
                    text=shapes.axis_angle_label(handle.label, g["angle"]))
            handle.axis, handle.angle = g["axis"], g["angle"]
        handle._update = update
        update(axis, angle, degrees=degrees)
        return handle

    def gimbal(self, angles, seq, *, degrees=False, radii=(1.0, 0.86, 0.72)):
        reach = shapes.gimbal_rings(angles, seq, degrees=degrees, radii=radii)["axle"]
        ring_ids = [self._add("ring", radius=float(r), tube=0.028, axle=float(a),
                              color="#888888")
                    for r, a in zip(radii, reach)]
        handle = Handle(None, self._vis(ring_ids), ring_ids)

        def update(angles, seq=None, degrees=False):
            if seq is not None:
                handle.seq = seq
            g = shapes.gimbal_rings(angles, handle.seq, degrees=degrees, radii=radii)
            for oid, P, c in zip(ring_ids, g["planes"], g["colors"]):
                self.scene.pose(oid, m=_m(P), color=c)
            handle.frames, handle.colors, handle.axes_letters = (g["frames"], g["colors"],
                                                                 g["letters"])
            handle.planes = g["planes"]
        handle._update = update
        handle.seq = seq
        handle.ring_axes = lambda: handle.planes[:, :, 0].copy()
        handle.ring_normals = lambda: handle.planes[:, :, 2].copy()
        update(angles, seq, degrees=degrees)
        return handle

    # ---- panel texts
    def title(self, text, color=None):
        panels = [dict(p) for p in self.scene.panels]
        panels[self.index].update(title=text, title_color=color or "#333333")
        if panels != self.scene.panels:
            self.scene.panels = panels

    def legend(self, rows):
        panels = [dict(p) for p in self.scene.panels]
        panels[self.index]["legend"] = [[t, c] for t, c in rows]
        if panels != self.scene.panels:
            self.scene.panels = panels
