"""An explorer's 3D view: one description of a scene, two renderers.

The explorers of :mod:`rotlab.widgets` describe what they draw with a :class:`Stage` of
panels: ``panel.airplane(R)``, ``panel.frame(R, labels=...)``, ``panel.axis_angle(n, phi)``,
``panel.gimbal(angles, seq)``, ... each returning a handle with ``update(...)`` and
``set_visible(flag)``. :func:`stage` makes the stage for ``renderer="three"`` (a live
three.js :class:`Scene` in the browser: orbit, zoom, and drag objects to turn them) or
``renderer="matplotlib"`` (a PNG drawn in the kernel, for environments without WebGL); the
explorer code is the same for both.

One room per job, each module importing only the ones below it (``tests/test_structure.py``):

=========================  ==============================================================
:mod:`rotlab.shapes`       the geometry, numpy only: meshes, arcs, rings, paths, labels
:mod:`rotlab.plot`         matplotlib artists for those shapes (also used by the notebooks)
``scene.panel``            the description: :class:`Panel` (its methods) and :class:`Handle`
``scene.three``            renderer: the anywidget :class:`Scene` and :class:`ThreePanel`
``scene.mpl``              renderer: :class:`MatplotlibPanel` (draws with :mod:`rotlab.plot`)
``scene.stage``            :func:`stage` and :class:`Stage`: picks a renderer
=========================  ==============================================================

The two renderers never import each other; both take their shapes from
:mod:`rotlab.shapes`.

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
``Panel``, ``Handle``, ``ThreePanel``, ``MatplotlibPanel``: the description and its two
renderers.
``body_mesh(faces, colors)``: triangles of a :mod:`rotlab.shapes` model, as sent to the scene.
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

from .mpl import MatplotlibPanel
from .panel import PANEL_METHODS, Handle, Panel
from .stage import KEYS_HINT, RENDERERS, Stage, stage
from .three import BUNDLE, Scene, ThreePanel, body_mesh

__all__ = ["Scene", "Stage", "stage", "body_mesh", "RENDERERS", "BUNDLE", "Panel", "Handle",
           "PANEL_METHODS", "ThreePanel", "MatplotlibPanel", "KEYS_HINT"]
