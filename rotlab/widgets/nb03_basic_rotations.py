"""Notebook 3, basic rotations: R_x, R_y, R_z (eqs. 3-5).

Explorers: ``basic_rotation_explorer``.

The shared machinery (the :class:`~rotlab.widgets.explorer.Explorer` box, controls, grabs,
formatting) is :mod:`rotlab.widgets.explorer`; the 3D view is described through the
panels of a :class:`rotlab.scene.Stage`, the same for both renderers.
"""

from __future__ import annotations

import ipywidgets as W
import numpy as np

import rotlab
from rotlab import style

from .explorer import (
    DEFAULT_DPI,
    _LABEL_WIDTH,
    Explorer,
    _angle_after_twist,
    _deg,
    _html_value,
    _pre,
    _set_values,
    _slider,
    _stage,
    format_matrix,
    format_number,
)

__all__ = ["basic_rotation_explorer"]

def basic_rotation_explorer(axis="z", angle=30.0, *, renderer="three", dpi=DEFAULT_DPI):
    """Rotate the airplane about x, y or z (eqs. 3-5) and watch the matrix.

    Parameters
    ----------
    axis : {"x", "y", "z"}, optional
        Initial axis.
    angle : float, optional
        Initial angle in degrees (right-hand rule: counter-clockwise seen from the tip).
    renderer : {"three", "matplotlib"}, optional
        A live three.js scene, or matplotlib images drawn in the kernel.
    dpi : float, optional
        Image resolution (matplotlib).

    Returns
    -------
    Explorer
        ``controls``: ``"axis"`` (ToggleButtons x/y/z), ``"angle"`` (degrees).
        ``R``: the current matrix, ``rotlab.rx/ry/rz(angle, degrees=True)``.
        ``handles``: ``"airplane"``, ``"frame"`` (rotated x'y'z'), ``"world"``, ``"axis"``.
        ``grab_targets``: ``"airplane"``; grabbing it turns it about the chosen axis (the
        angle follows).

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import basic_rotation_explorer
    >>> w = basic_rotation_explorer()
    >>> w.controls["axis"].value = "y"
    >>> w.controls["angle"].value = -45
    >>> np.allclose(w.R, rotlab.ry(-45, degrees=True))
    True
    """
    if axis not in ("x", "y", "z"):
        raise ValueError(f"axis: expected 'x', 'y' or 'z', got {axis!r}")
    st = _stage(renderer, dpi=dpi, grab=True)
    P = st.panels[0]
    world = P.frame(world=True, length=1.1)
    airplane = P.airplane(scale=0.72, grab=True)
    frame = P.frame(labels=("x'", "y'", "z'"), length=0.95)
    if frame.inner is not None:   # matplotlib: one label lies on the axis, keep it readable
        for text in frame.inner.texts:
            text.set_bbox(dict(boxstyle="round,pad=0.1", facecolor="white", edgecolor="none",
                               alpha=0.75))
    arc = P.axis_angle([0, 0, 1], 0.0, length=1.5, radius=0.55, height=0.7, label=axis)
    controls = {
        "axis": W.ToggleButtons(options=["x", "y", "z"], value=axis, description="axis",
                                style={"description_width": _LABEL_WIDTH, "button_width": "50px"}),
        "angle": _slider("angle φ (°)", angle, -180, 180),
    }
    displays = {"matrix": W.HTML(), "trig": W.HTML()}
    funcs = {"x": rotlab.rx, "y": rotlab.ry, "z": rotlab.rz}

    def update(w):
        a, phi = w.controls["axis"].value, w.controls["angle"].value
        R = funcs[a](phi, degrees=True)
        w.R, w.axis, w.angle = R, a, phi
        airplane.update(R)
        frame.update(R)
        arc.label = a
        arc.update(np.eye(3)["xyz".index(a)], phi, degrees=True)
        w.controls["angle"].style.handle_color = style.AXIS_COLORS[a]
        w.matrix_display.value = _html_value(f"R<sub>{a}</sub>(φ), φ = {_deg(phi)}",
                                             format_matrix(R))
        c, s = np.cos(np.radians(phi)), np.sin(np.radians(phi))
        w.displays["trig"].value = _pre(f"cos φ = {format_number(c)}\nsin φ = {format_number(s)}"
                                        f"\ncolumns = images of x, y, z")

    def on_grab(w, dq, start):
        a = w.controls["axis"].value
        _set_values(w, {"angle": _angle_after_twist(a, start["R"], dq.array[0], dq.array[1:])})

    return Explorer(name="basic_rotation_explorer", title="Basic rotations R_x, R_y, R_z",
                    hint="pick an axis, drag the angle"
                         + (" (or the airplane)" if st.scene is not None else ""),  # matplotlib: no grab
                    stage=st, controls=controls, displays=displays, update=update,
                    on_grab={"airplane": on_grab},
                    handles={"airplane": airplane, "frame": frame, "world": world,
                             "axis": arc})
