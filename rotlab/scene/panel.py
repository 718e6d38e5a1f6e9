"""The description of a 3D view, which both renderers take: the panel methods and their handle.

An explorer describes what it draws by calling the methods of a :class:`Panel`
(``panel.airplane(R)``, ``panel.frame(R, labels=...)``, ``panel.gimbal(angles, seq)``, ...)
and later moving what it drew with the returned :class:`Handle` (``handle.update(...)``,
``handle.set_visible(flag)``). Each renderer is one subclass of :class:`Panel`, in its own
module, with exactly these methods and signatures (``tests/test_scene.py`` compares them):

* :class:`rotlab.scene.three.ThreePanel`: a panel of the live three.js scene,
  :class:`rotlab.scene.three.Scene` (the poses go to the browser);
* :class:`rotlab.scene.mpl.MatplotlibPanel`: a 3D axes drawn by :mod:`rotlab.plot` into a PNG.

Neither renderer imports the other; both take their shapes from :mod:`rotlab.shapes`.
:func:`rotlab.scene.stage` picks one. Adding a renderer: a module with a subclass of
:class:`Panel` implementing every method below, and a branch in :func:`rotlab.scene.stage`.
Adding a shape: its geometry in :mod:`rotlab.shapes`, its method here (the description, once),
then in each renderer.

This module imports only :mod:`rotlab.shapes` (the models that ``airplane`` and ``camera``
pass on to ``body``) and :mod:`rotlab.style` (default colours): no renderer, no widget.
"""

from __future__ import annotations

from rotlab import shapes, style

__all__ = ["Panel", "Handle", "PANEL_METHODS"]


class Handle:
    """What a panel method returns: ``update(...)`` moves it, ``set_visible`` hides it.

    Attributes
    ----------
    ids : list of str
        The ids of its objects in the three.js scene (empty for matplotlib).
    artists : list
        Its matplotlib artists (empty for three.js).
    inner : object or None
        The renderer's own object, where there is one (the :mod:`rotlab.plot` handle).
    visible : bool
    R, start, end, points, axis, angle, frames, colors, axes_letters :
        The pose last drawn, where the shape has one (e.g. ``R`` of a body or frame).
    """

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


class Panel:
    """One panel of an explorer's 3D view: what can be drawn in it.

    Every method adds a shape and returns a :class:`Handle` whose ``update`` takes the
    same pose arguments as the method (``update(R)`` for a body or a frame,
    ``update(start, end)`` for an arrow, ...). ``grab=True`` makes an object draggable in
    the three.js scene (matplotlib ignores it). Colours are the course's
    (:mod:`rotlab.style`) unless given.
    """

    # ---- bodies
    def body(self, faces, colors, R=None, *, scale=1.0, alpha=1.0, grab=False, edges=None,
             name=None):
        """A rigid polygon model (faces (n, 4, 3) in the body frame, one colour each) turned by
        ``R``; ``edges``: line segments turned with it (three.js; matplotlib draws none);
        ``name`` (``"airplane"``): what the scene's text description calls it, with its pose
        (three.js; a body without a name is left out of the description)."""
        raise NotImplementedError

    def airplane(self, R=None, *, scale=0.75, alpha=1.0, grab=False, model=None,
                 name="airplane"):
        """The airplane of :func:`rotlab.shapes.airplane_model` (or ``model``, a
        ``(faces, colors)`` pair) turned by ``R``."""
        faces, colors = model if model is not None else shapes.airplane_model()
        return self.body(faces, colors, R, scale=scale, alpha=alpha, grab=grab, name=name)

    def camera(self, R=None, *, scale=0.6, grab=False, name="camera"):
        """The lecture's camera (:func:`rotlab.shapes.camera_model`, looking along -z) with its
        view frustum (:func:`rotlab.shapes.camera_frustum`), turned by ``R``."""
        faces, colors = shapes.camera_model()
        return self.body(faces, colors, R, scale=scale, grab=grab,
                         edges=shapes.camera_frustum(), name=name)

    # ---- frames, arrows, labels
    def frame(self, R=None, *, labels=("x", "y", "z"), colors=None, length=1.0, world=False):
        """Three labelled arrows along the columns of ``R``; ``world=True``: the fixed
        reference frame (light colours, thinner, no labels in matplotlib)."""
        raise NotImplementedError

    def arrow(self, start, end, *, color, width=2.0, head=0.12):
        """An arrow from ``start`` to ``end``; ``update(start, end)``."""
        raise NotImplementedError

    def text(self, xyz, string, *, color="#222222", size=0.15):
        """A label at ``xyz``; ``update(xyz=None, string=None, away=None)`` moves it, changes
        its text, and with a direction ``away`` (matplotlib) aligns it so that it runs away
        from the origin along that direction on the screen (three.js centres it)."""
        raise NotImplementedError

    # ---- paths
    def path(self, points, *, color="#000000", width=2.0, dashed=False, alpha=1.0,
             endpoint=False, dot=0.045):
        """A polyline through ``points`` (n, 3), with a dot at its last point if ``endpoint``;
        ``update(points)``."""
        raise NotImplementedError

    def points(self, points, *, color="#000000", size=0.05):
        """Dots at ``points`` (n, 3); ``update(points)``."""
        raise NotImplementedError

    def unit_sphere(self, *, meridians=12, parallels=7):
        """A faint wireframe unit sphere (:func:`rotlab.shapes.sphere_lines`); static."""
        raise NotImplementedError

    # ---- compound: axis with angle arc, gimbal
    def axis_angle(self, axis, angle, *, degrees=False, length=1.35, radius=0.45, height=0.6,
                   color=style.AXIS_COLOR, label="n"):
        """A rotation axis and the arc of its angle (:func:`rotlab.shapes.axis_angle_geometry`),
        labelled ``"<label>, 60°"``; ``update(axis, angle, degrees=False)``; ``handle.label``
        may be changed before an update."""
        raise NotImplementedError

    def gimbal(self, angles, seq, *, degrees=False, radii=(1.0, 0.86, 0.72)):
        """Three nested rings turned by the Euler angles of ``seq``
        (:func:`rotlab.shapes.gimbal_rings`); ``update(angles, seq=None, degrees=False)``;
        the handle has ``frames``, ``colors``, ``axes_letters``, ``ring_axes()`` and
        ``ring_normals()``."""
        raise NotImplementedError

    # ---- panel texts
    def title(self, text, color=None):
        """The panel's title (and its colour)."""
        raise NotImplementedError

    def legend(self, rows):
        """Rows of (text, colour) in the panel's top-left corner."""
        raise NotImplementedError


#: The methods every renderer's panel has, with the signatures of :class:`Panel`.
PANEL_METHODS = tuple(name for name, value in vars(Panel).items()
                      if callable(value) and not name.startswith("_"))
