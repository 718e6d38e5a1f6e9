"""A live 3D scene in the browser, and one description of a scene for two renderers.

:class:`Scene` is an `anywidget <https://anywidget.dev>`_ widget drawn with three.js (the
bundle ``rotlab/static/scene.js`` is built once from ``js/`` and ships in the package: no
node, no network). Python owns the maths: the kernel sends the *poses* (3x3 matrices, arrow
ends, points of paths, all computed by rotlab); the browser only draws them, lets the learner
orbit (drag), zoom (wheel) and reset the view, and reports an arcball drag on a *grabbable*
object as the rotation ``grab = {"id", "q": (w, x, y, z), "drag"}`` from the start of the
drag. The objects (their kind, colours and meshes) are sent once, together at the first
:meth:`Scene.flush` after they were added; each update sends only the poses.

The explorers of :mod:`rotlab.widgets` describe what they draw with a :class:`Stage` of
panels: ``panel.airplane(R)``, ``panel.frame(R, labels=...)``, ``panel.axis_angle(n, phi)``,
``panel.gimbal(angles, seq)``, ... each returning a handle with ``update(...)`` and
``set_visible(flag)``. :func:`stage` makes the stage for ``renderer="three"`` (this scene) or
``renderer="matplotlib"`` (a PNG drawn by :mod:`rotlab.plot`, for environments without
WebGL); the explorer code is the same for both.

Conventions as in :mod:`rotlab`: column vectors, active rotations, quaternions (w, x, y, z).

Public API
----------
``Scene(**traits)``: the widget; ``Scene.add(kind, panel=0, *, grab=False, **params) -> id``,
``Scene.pose(id, **state)``, ``Scene.flush()``, ``Scene.on_grab(callback)``;
traits ``objects``, ``state``, ``panels``, ``width``, ``height``, ``up`` ("z" or "y"),
``view`` ((elevation, azimuth) degrees), ``distance``, ``hint``, ``grab``.
``stage(renderer="three", ncols=1, *, titles=None, width=None, height=None, dpi=80,
view=DEFAULT_VIEW, up="z", zoom=1.1) -> Stage`` with ``.panels``, ``.widget``,
``.render()``, ``.render_count``, ``.renderer``.
``body_mesh(faces, colors)``: triangles of a :mod:`rotlab.plot` model, as sent to the scene.
``RENDERERS`` = ("three", "matplotlib"); ``BUNDLE``: the path of the built JS.

Examples
--------
>>> import numpy as np, rotlab
>>> from rotlab import scene
>>> st = scene.stage("three")
>>> plane = st.panels[0].airplane(rotlab.rz(90, degrees=True), scale=0.7)
>>> st.render()
>>> m = st.widget.state[plane.ids[0]]["m"]
>>> np.allclose(np.reshape(m, (3, 3)), rotlab.rz(90, degrees=True))
True
"""

from __future__ import annotations

import pathlib

import anywidget
import ipywidgets as W
import matplotlib.colors as mcolors
import numpy as np
import traitlets as T

import rotlab
from rotlab import plot, style

__all__ = ["Scene", "Stage", "stage", "body_mesh", "RENDERERS", "BUNDLE"]

#: The two ways of drawing an explorer's 3D view.
RENDERERS = ("three", "matplotlib")
#: The built three.js bundle (made by ``npm run build`` in ``js/``).
BUNDLE = pathlib.Path(__file__).parent / "static" / "scene.js"

_RUN_ME = "{name}: run this cell to see it (widgets show only while the kernel runs)"


def _r(a, nd=4):
    """A JSON-ready nested list of floats rounded to ``nd`` decimals."""
    return np.round(np.asarray(a, dtype=float), nd).tolist()


def _m(R):
    """A 3x3 matrix as 9 numbers, row by row."""
    return _r(np.asarray(R, dtype=float).reshape(9), 6)


def body_mesh(faces, colors):
    """Triangles of a polygon model (``plot.airplane_model()``), as the scene draws them.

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
    >>> from rotlab import plot, scene
    >>> v, c = scene.body_mesh(*plot.airplane_model())
    >>> len(v) == 9 * len(c), c[0]
    (True, '#ff7f0e')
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
    grab : dict
        Set by the browser during an arcball drag: ``{"id", "q": [w, x, y, z], "drag": n}``,
        the world rotation from the start of drag ``n`` to now.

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
    view = T.List(T.Float(), default_value=list(plot.DEFAULT_VIEW)).tag(sync=True)
    distance = T.Float(6.0).tag(sync=True)
    hint = T.Unicode("drag: turn the view · wheel: zoom").tag(sync=True)
    grab = T.Dict().tag(sync=True)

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
        self.flush_count += 1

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


# --------------------------------------------------------------------------- handles
class _Handle:
    """What a panel method returns: ``update(...)`` moves it, ``set_visible`` hides it."""

    def __init__(self, update, visible, ids=(), artists=None, inner=None):
        self._update = update
        self._visible = visible
        self.ids = list(ids)
        self.artists = artists if artists is not None else []
        self.inner = inner
        self.visible = True

    def update(self, *args, **kwargs):
        return self._update(*args, **kwargs)

    def set_visible(self, flag):
        self.visible = bool(flag)
        self._visible(self.visible)


_MIRRORED = ("R", "start", "end", "points", "axis", "angle", "frames", "colors",
             "axes_letters")


def _mirror(handle, inner):
    """Copy the pose attributes of a :mod:`rotlab.plot` handle onto our handle."""
    for key in _MIRRORED:
        if hasattr(inner, key):
            setattr(handle, key, getattr(inner, key))


def _mpl_visible(artists):
    def set_(flag):
        for a in artists:
            a.set_visible(flag)
    return set_


# --------------------------------------------------------------------------- three.js panel
_FRUSTUM_NEAR, _FRUSTUM_FAR = 1.0, 2.6


def _camera_frustum():
    """Edges of the lecture camera's view frustum along -z (body frame, before scale)."""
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


class ThreePanel:
    """One panel of a :class:`Scene`; the same methods as :class:`MatplotlibPanel`."""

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
    def body(self, faces, colors, R=None, *, scale=1.0, alpha=1.0, grab=False, edges=None):
        verts, cols = body_mesh(faces, colors)
        params = {"vertices": verts, "colors": cols, "scale": float(scale),
                  "opacity": float(alpha)}
        if edges is not None:
            params["edges"] = _r(np.asarray(edges).ravel())
            params["edge_color"] = style.VIEW_COLOR       # what the camera sees
        oid = self._add("body", grab=grab, **params)
        handle = _Handle(None, self._vis([oid]), [oid])

        def update(R=None):
            handle.R = plot._as_matrix(R)
            self.scene.pose(oid, m=_m(handle.R))
        handle._update = update
        update(R)
        return handle

    def airplane(self, R=None, *, scale=0.75, alpha=1.0, grab=False, model=None):
        faces, colors = model if model is not None else plot.airplane_model()
        return self.body(faces, colors, R, scale=scale, alpha=alpha, grab=grab)

    def camera(self, R=None, *, scale=0.6, grab=False):
        faces, colors = plot.camera_model()
        return self.body(faces, colors, R, scale=scale, grab=grab, edges=_camera_frustum())

    # ---- frames, arrows, labels
    def frame(self, R=None, *, labels=("x", "y", "z"), colors=None, length=1.0, world=False):
        colors = list(colors or [(style.LIGHT_AXIS_COLORS if world else style.AXIS_COLORS)[c]
                                 for c in "xyz"])
        oid = self._add("frame", colors=colors, labels=list(labels) if labels else None,
                        length=float(length), radius=0.011 if world else 0.02,
                        head=0.09 if world else 0.12, label_size=0.15)
        handle = _Handle(None, self._vis([oid]), [oid])

        def update(R=None):
            handle.R = plot._as_matrix(R)
            self.scene.pose(oid, m=_m(handle.R))
        handle._update = update
        update(R)
        return handle

    def arrow(self, start, end, *, color, width=2.0, head=0.12):
        oid = self._add("arrow", color=color, radius=0.008 * width, head=head)
        handle = _Handle(None, self._vis([oid]), [oid])

        def update(start, end):
            handle.start = np.asarray(start, dtype=float)
            handle.end = np.asarray(end, dtype=float)
            self.scene.pose(oid, a=_r(start), b=_r(end))
        handle._update = update
        update(start, end)
        return handle

    def text(self, xyz, string, *, color="#222222", size=0.15):
        oid = self._add("text", color=color, text=string, size=size)

        def update(xyz=None, string=None):
            vals = {}
            if xyz is not None:
                vals["p"] = _r(xyz)
            if string is not None:
                vals["text"] = string
            self.scene.pose(oid, **vals)
        update(xyz, string)
        return _Handle(update, self._vis([oid]), [oid])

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

        handle = _Handle(None, self._vis(ids), ids)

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
        handle = _Handle(None, self._vis([oid]), [oid])

        def update(points):
            handle.points = np.asarray(points, dtype=float).reshape(-1, 3)
            self.scene.pose(oid, pts=_r(handle.points))
        handle._update = update
        update(points)
        return handle

    def unit_sphere(self, *, meridians=12, parallels=7):
        oid = self._add("sphere", meridians=meridians, parallels=parallels)
        return _Handle(lambda: None, self._vis([oid]), [oid])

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
        handle = _Handle(None, self._vis(ids), ids)
        handle.label = label

        def update(axis, angle, degrees=False):
            g = plot.axis_angle_geometry(axis, angle, degrees=degrees, length=length,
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
                    text=plot.axis_angle_label(handle.label, g["angle"]))
            handle.axis, handle.angle = g["axis"], g["angle"]
        handle._update = update
        update(axis, angle, degrees=degrees)
        return handle

    def gimbal(self, angles, seq, *, degrees=False, radii=(1.0, 0.86, 0.72)):
        ring_ids = [self._add("ring", radius=float(r), tube=0.028, axle=float(a),
                              color="#888888")
                    for r, a in zip(radii, [radii[0] + 0.14, radii[0], radii[1]])]
        handle = _Handle(None, self._vis(ring_ids), ring_ids)

        def update(angles, seq=None, degrees=False):
            if seq is not None:
                handle.seq = seq
            g = plot.gimbal_rings(angles, handle.seq, degrees=degrees, radii=radii)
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
        """Rows of (text, colour) in the panel's top-left corner."""
        panels = [dict(p) for p in self.scene.panels]
        panels[self.index]["legend"] = [[t, c] for t, c in rows]
        if panels != self.scene.panels:
            self.scene.panels = panels


# --------------------------------------------------------------------------- matplotlib panel
class MatplotlibPanel:
    """One 3D axes drawn by :mod:`rotlab.plot`; the same methods as :class:`ThreePanel`."""

    def __init__(self, ax, live):
        self.ax = ax
        self.live = live
        self._legend = []

    def _dyn(self, h):
        self.live.add(h)
        return h

    def _wrap(self, h, update=None):
        self.live.add(h)
        handle = _Handle(None, _mpl_visible(h.artists), artists=h.artists, inner=h)
        inner_update = update or h.update

        def mirrored(*args, **kwargs):
            inner_update(*args, **kwargs)
            _mirror(handle, h)
        handle._update = mirrored
        _mirror(handle, h)
        return handle

    def body(self, faces, colors, R=None, *, scale=1.0, alpha=1.0, grab=False, edges=None):
        ghost = alpha < 1
        h = plot.Body(self.ax, faces, colors, R, scale=scale, alpha=alpha,
                      lw=0.2 if ghost else 0.4, zorder=2.0 if ghost else 2.5)
        return self._wrap(h)

    def airplane(self, R=None, *, scale=0.75, alpha=1.0, grab=False, model=None):
        faces, colors = model if model is not None else plot.airplane_model()
        return self.body(faces, colors, R, scale=scale, alpha=alpha)

    def camera(self, R=None, *, scale=0.6, grab=False):
        faces, colors = plot.camera_model()
        return self.body(faces, colors, R, scale=scale)

    def frame(self, R=None, *, labels=("x", "y", "z"), colors=None, length=1.0, world=False):
        if world:     # static: part of the cached background
            h = plot.draw_frame(self.ax, R, colors=[style.LIGHT_AXIS_COLORS[c] for c in "xyz"],
                                labels=None, lw=1.6, length=length, zorder=1.2, head=0.09)
            handle = _Handle(h.update, _mpl_visible(h.artists), artists=h.artists, inner=h)
            handle.R = h.R
            return handle
        h = plot.draw_frame(self.ax, R, labels=labels, colors=colors, length=length)
        return self._wrap(h)

    def arrow(self, start, end, *, color, width=2.0, head=0.12):
        return self._wrap(plot.draw_arrow(self.ax, start, end, color=color, lw=width,
                                          head=head, zorder=3.8))

    def text(self, xyz, string, *, color="#222222", size=0.15):
        t = self.ax.text(*np.asarray(xyz, dtype=float), string, color=color, fontsize=12,
                         ha="center", va="center", zorder=4,
                         bbox=dict(boxstyle="round,pad=0.15", facecolor="white",
                                   edgecolor="none", alpha=0.8))
        self.live.add(t)

        def update(xyz=None, string=None):
            if xyz is not None:
                plot._set_text_3d(t, np.asarray(xyz, dtype=float))
            if string is not None:
                t.set_text(string)
        return _Handle(update, _mpl_visible([t]), artists=[t], inner=t)

    def path(self, points, *, color="#000000", width=2.0, dashed=False, alpha=1.0,
             endpoint=False, dot=0.045):
        h = plot.draw_sphere_path(self.ax, points, color=color, lw=width,
                                  linestyle="--" if dashed else "-", alpha=alpha,
                                  endpoint=endpoint, markersize=6)
        return self._wrap(h)

    def points(self, points, *, color="#000000", size=0.05):
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        (line,) = self.ax.plot(*pts.T, "o", color=color, markersize=180 * size,
                               markeredgecolor="white", zorder=3.6)
        self.live.add(line)

        handle = _Handle(None, _mpl_visible([line]), artists=[line], inner=line)

        def update(points):
            handle.points = np.asarray(points, dtype=float).reshape(-1, 3)
            line.set_data_3d(*handle.points.T)
        handle._update = update
        update(pts)
        return handle

    def unit_sphere(self, *, meridians=12, parallels=7):
        coll = plot.draw_unit_sphere(self.ax, meridians=meridians, parallels=parallels)
        return _Handle(lambda: None, _mpl_visible([coll]), artists=[coll], inner=coll)

    def axis_angle(self, axis, angle, *, degrees=False, length=1.35, radius=0.45, height=0.6,
                   color=style.AXIS_COLOR, label="n"):
        h = plot.draw_axis_angle(self.ax, axis, angle, degrees=degrees, length=length,
                                 radius=radius, height=height, color=color, label=label)
        handle = self._wrap(h)
        handle.label = label

        def update(axis, angle, degrees=False):
            h.label = handle.label
            h.update(axis, angle, degrees=degrees)
            handle.axis, handle.angle = h.axis, h.angle
        handle._update = update
        handle.axis, handle.angle = h.axis, h.angle
        return handle

    def gimbal(self, angles, seq, *, degrees=False, radii=(1.0, 0.86, 0.72)):
        h = plot.draw_gimbal(self.ax, angles, seq, degrees=degrees, radii=radii)
        handle = self._wrap(h)

        def update(angles, seq=None, degrees=False):
            h.update(angles, seq, degrees=degrees)
            handle.frames, handle.colors, handle.axes_letters = h.frames, h.colors, \
                h.axes_letters
        handle._update = update
        handle.frames, handle.colors, handle.axes_letters = h.frames, h.colors, h.axes_letters
        handle.ring_axes, handle.ring_normals = h.ring_axes, h.ring_normals
        return handle

    def title(self, text, color=None):
        t = self.ax.title
        if t.get_text() != text or (color is not None
                                    and not mcolors.same_color(t.get_color(), color)):
            t.set_text(text)
            if color is not None:
                t.set_color(color)
            self.live.invalidate()

    def legend(self, rows):
        fig = self.ax.figure
        # inside the figure even where the zoomed 3D axes reach past its left edge
        x0 = max(self.ax.get_position().x0, 0.0) + 0.01
        while len(self._legend) < len(rows):
            i = len(self._legend)
            self._legend.append(fig.text(x0, 0.985 - 0.055 * i, "", fontsize=11,
                                         fontweight="bold", va="top", ha="left", zorder=5,
                                         bbox=dict(boxstyle="square,pad=0.12",
                                                   facecolor="white", edgecolor="none",
                                                   alpha=0.9)))
        changed = False
        for text, (string, color) in zip(self._legend, rows):
            if text.get_text() != string or not mcolors.same_color(text.get_color(), color):
                text.set_text(string)
                text.set_color(color)
                changed = True
        if changed:
            self.live.invalidate()


# --------------------------------------------------------------------------- stages
class Stage:
    """The panels of an explorer's 3D view and the widget that shows them.

    Attributes
    ----------
    renderer : {"three", "matplotlib"}
    panels : list of ThreePanel or MatplotlibPanel
    widget : Scene or ipywidgets.Image
        What the explorer puts in its layout.
    scene : Scene or None
    figure, live, image : matplotlib objects (``renderer="matplotlib"``), else None
    render_count : int
        How many times :meth:`render` sent a new picture (or new poses).
    """

    def __init__(self, renderer, panels, widget, *, scene=None, figure=None, live=None):
        self.renderer = renderer
        self.panels = panels
        self.widget = widget
        self.scene = scene
        self.figure = figure
        self.live = live
        self.image = widget if live is not None else None
        self.render_count = 0

    @classmethod
    def from_live(cls, live):
        """A matplotlib stage around a figure drawn by hand (a :class:`plot.LiveFigure`)."""
        pw, ph = live.size
        image = W.Image(format="png", width=pw, height=ph,
                        layout=W.Layout(width=f"{pw}px", max_width="100%", height="auto",
                                        flex="0 0 auto"))
        panels = [MatplotlibPanel(ax, live) for ax in live.figure.axes
                  if hasattr(ax, "get_zlim")]
        return cls("matplotlib", panels, image, figure=live.figure, live=live)

    def render(self):
        """Send what changed: the poses (three) or a new PNG (matplotlib)."""
        if self.scene is not None:
            self.scene.flush()
        else:
            self.widget.value = self.live.render()
        self.render_count += 1


def stage(renderer="three", ncols=1, *, titles=None, width=None, height=None, dpi=80,
          view=plot.DEFAULT_VIEW, up="z", zoom=1.1, figsize=None, hint=None):
    """Make the 3D view of an explorer: ``ncols`` panels side by side.

    Parameters
    ----------
    renderer : {"three", "matplotlib"}
        ``"three"``: a live :class:`Scene` (WebGL); ``"matplotlib"``: PNG images drawn in
        the kernel by :mod:`rotlab.plot`.
    ncols : int
    titles : list of str, optional
    width, height : int, optional
        Size in pixels of the whole view (three); default 560 x 400 for one panel.
    dpi, figsize, zoom : matplotlib options.
    view : (float, float)
        Home (elevation, azimuth) in degrees.
    up : {"z", "y"}
        Screen-up world axis (three; matplotlib always shows z up).

    Returns
    -------
    Stage
    """
    if renderer not in RENDERERS:
        raise ValueError(f"renderer: expected one of {', '.join(map(repr, RENDERERS))}, "
                         f"got {renderer!r}")
    if up not in ("z", "y"):
        raise ValueError(f"up: expected 'z' or 'y', got {up!r}")
    titles = list(titles) if titles is not None else [""] * ncols
    if renderer == "three":
        # at most 560 (+2 border): the output area of a 1000 px wide JupyterLab with the
        # file browser open is 568 px
        w = width or (560 if ncols <= 3 else 200 * ncols)
        h = height or {1: 400, 2: 330, 3: 260}.get(ncols, 260)
        # a narrower panel needs the camera further away to fit the unit-size objects
        dist = 6.0 / zoom * max(1.0, (h / (w / ncols)) ** 0.5)
        sc = Scene(panels=[{"title": t} for t in titles], width=w, height=h, up=up,
                   view=list(view), distance=dist,
                   hint=hint or "drag: turn the view · wheel: zoom",
                   layout=W.Layout(width=f"{w + 2}px", height=f"{h + 2}px",
                                   flex="0 0 auto"))
        return Stage("three", [ThreePanel(sc, i) for i in range(ncols)], sc, scene=sc)
    fig, _ = plot.figure3d(ncols, figsize=figsize, dpi=dpi, pyplot=False,
                           titles=titles if any(titles) else None, view=view, zoom=zoom)
    return Stage.from_live(plot.LiveFigure(fig))      # its panels: the figure's 3D axes
