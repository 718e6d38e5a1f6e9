"""Notebook 2, rotation groups: is it a rotation or a reflection?

Explorers: ``rotation_or_reflection_explorer``, ``marked_airplane_model``, ``MARK_COLOR``.

The shared machinery (the :class:`~rotlab.widgets.explorer.Explorer` box, controls, grabs,
formatting) is :mod:`rotlab.widgets.explorer`; the 3D view is described through the
panels of a :class:`rotlab.scene.Stage`, the same for both renderers.
"""

from __future__ import annotations

import ipywidgets as W
import numpy as np

import rotlab
from rotlab import shapes, style

from .explorer import (
    DEFAULT_DPI,
    _LABEL_WIDTH,
    Explorer,
    _angle_after_twist,
    _html_value,
    _pre,
    _set_values,
    _slider,
    _stage,
    format_matrix,
    format_number,
)

__all__ = ["marked_airplane_model", "rotation_or_reflection_explorer", "MARK_COLOR"]

#: Colour of the left (+y) wing of the marked airplane (notebook 2): :data:`rotlab.style.MARK_COLOR`.
MARK_COLOR = style.MARK_COLOR
#: Home view of the rotation-or-reflection explorer, (elevation, azimuth) degrees: from the +y
#: side, the pink wing's side. From the course's usual view point (-y side, ``DEFAULT_VIEW``)
#: the pink wing, turned up by the default 40 degrees and then mirrored down, hid behind the
#: fuselage (45% of it in sight), and about y, mirrored, it was seen edge-on. From here it is in
#: full sight for each axis, mirrored or not (tests/test_marked_airplane_view.py).
MARK_VIEW = (22.0, 80.0)


def marked_airplane_model():
    """The airplane of :func:`rotlab.shapes.airplane_model` with its left (+y) wing pink.

    A mirror image then shows at a glance: the pink wing changes sides.

    Examples
    --------
    >>> from rotlab.widgets import marked_airplane_model, MARK_COLOR
    >>> faces, colors = marked_airplane_model()
    >>> colors.count(MARK_COLOR)
    1
    """
    faces, colors = shapes.airplane_model()
    centres = faces.mean(axis=1)
    wing = colors[int(np.argmax(np.abs(centres[:, 1])))]    # the faces reaching furthest out
    colors = [MARK_COLOR if c == wing and centres[i, 1] > 0 else c
              for i, c in enumerate(colors)]
    return faces, colors


def rotation_or_reflection_explorer(axis="x", angle=40.0, *, renderer="three",
                                    dpi=DEFAULT_DPI):
    """Notebook 2: turn the marked airplane about x, y or z, then mirror it (z -> -z).

    Returns
    -------
    Explorer
        ``controls``: ``"axis"``, ``"angle"`` (degrees), ``"mirror"`` (Checkbox).
        ``R`` = ``S @ R_axis(angle)`` with ``S = diag(1, 1, -1)`` when mirrored, else
        ``R_axis(angle)``. ``displays``: ``"matrix"``, ``"checks"`` (AᵀA, det A).
        ``grab_targets``: ``"airplane"``; grabbing it turns it about the chosen axis (the
        angle follows), mirrored or not.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab.widgets import rotation_or_reflection_explorer
    >>> w = rotation_or_reflection_explorer()
    >>> w.controls["mirror"].value = True
    >>> round(float(np.linalg.det(w.R)), 6), "left-handed" in w.text()
    (-1.0, True)
    """
    if axis not in ("x", "y", "z"):
        raise ValueError(f"axis: expected 'x', 'y' or 'z', got {axis!r}")
    S = np.diag([1.0, 1.0, -1.0])
    st = _stage(renderer, dpi=dpi, grab=True, zoom=0.95, view=MARK_VIEW)
    P = st.panels[0]
    P.frame(world=True, length=1.1)
    body = P.airplane(scale=0.9, model=marked_airplane_model(), grab=True)
    frame = P.frame(labels=("x'", "y'", "z'"), length=1.0)
    controls = {
        "axis": W.ToggleButtons(options=["x", "y", "z"], value=axis, description="axis",
                                style={"description_width": _LABEL_WIDTH, "button_width": "50px"}),
        "angle": _slider("angle (°)", angle, -180, 180),
        "mirror": W.Checkbox(value=False, description="mirror z → −z afterwards",
                             indent=False),
    }
    displays = {"matrix": W.HTML(), "checks": W.HTML()}
    basic = {"x": rotlab.rx, "y": rotlab.ry, "z": rotlab.rz}

    def update(w):
        A = basic[w.controls["axis"].value](w.controls["angle"].value, degrees=True)
        if w.controls["mirror"].value:
            A = S @ A
        w.R = A
        body.update(A)
        frame.update(A)
        det = np.linalg.det(A)
        kind = "rotation: in SO(3)" if det > 0 else "reflection: in O(3), not in SO(3)"
        w.displays["matrix"].value = _html_value("A", format_matrix(A))
        w.displays["checks"].value = (
            _html_value("AᵀA", format_matrix(A.T @ A))
            + _pre(f"det A = {format_number(det)}\n{kind}\n"
                   f"frame: {'right' if det > 0 else 'left'}-handed"))

    def on_grab(w, dq, start):
        # as in basic_rotation_explorer: the part of the drag that turns about the axis.
        # Mirrored, A = S R and dq A = S (S dq S) R, where S dq S turns about -S u (u: the
        # axis of dq) by the same angle: it is that rotation's twist that adds to the angle.
        R0, u = start["R"], dq.array[1:]
        if w.controls["mirror"].value:
            R0, u = S @ R0, -(S @ u)
        a = w.controls["axis"].value
        _set_values(w, {"angle": _angle_after_twist(a, R0, dq.array[0], u)})

    return Explorer(name="rotation_or_reflection_explorer", title="Rotation or reflection?",
                    hint="drag the angle" + (" (or the airplane)" if st.scene is not None else "")
                         + ", then tick mirror: the pink wing changes sides",  # matplotlib: no grab
                    stage=st, controls=controls, displays=displays, update=update,
                    on_grab={"airplane": on_grab}, handles={"airplane": body, "frame": frame})
