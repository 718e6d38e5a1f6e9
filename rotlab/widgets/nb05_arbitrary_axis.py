"""Notebook 5, rotation about an arbitrary axis (eqs. 11-15, Rodrigues).

Explorers: ``axis_angle_explorer``.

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
    Explorer,
    _axis_sliders,
    _deg,
    _html_value,
    _read_axis,
    _set_values,
    _slider,
    _stage,
    format_matrix,
    format_vector,
)

__all__ = ["axis_angle_explorer"]

#: A view from nearer the (1, 1, 1) direction, so that arcs about tilted axes are not
#: seen edge-on.
_TILTED_VIEW = (26.0, -36.0)


def axis_angle_explorer(axis=(1.0, 1.0, 1.0), angle=80.0, *, show_basis=False,
                        renderer="three", dpi=DEFAULT_DPI):
    """Rotation about an arbitrary axis (eqs. 11-15, Rodrigues) and back (Euler's theorem).

    Parameters
    ----------
    axis : (float, float, float), optional
        Initial axis (normalised for the rotation); the default with ``angle=80`` is the
        lecture's exercise, 80° about (1, 1, 1)/√3.
    angle : float, optional
        Degrees.
    show_basis : bool, optional
        Also draw the lecture's basis r, s, t (``rotlab.complete_basis``).

    Returns
    -------
    Explorer
        ``controls``: ``"x"``, ``"y"``, ``"z"`` (axis components), ``"angle"`` (degrees),
        ``"basis"`` (Checkbox). ``R`` = ``rotlab.axis_angle_to_matrix(axis, angle,
        degrees=True)``; ``recovered`` = ``rotlab.matrix_to_axis_angle(R)`` (axis, angle in
        radians, angle in [0, pi]). A zero axis shows a message and keeps the last picture.
        ``handles``: ``"airplane"``, ``"frame"``, ``"axis"``, ``"basis"``.
        ``grab_targets``: ``"airplane"``; grabbing it turns it; axis and angle are
        ``matrix_to_axis_angle`` of it.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import axis_angle_explorer
    >>> w = axis_angle_explorer()
    >>> w.controls["angle"].value = 120
    >>> np.allclose(w.R, rotlab.axis_angle_to_matrix([1, 1, 1], 120, degrees=True))
    True
    """
    controls = dict(_axis_sliders(axis))       # first: they check the axis
    st = _stage(renderer, dpi=dpi, grab=True, view=_TILTED_VIEW, zoom=0.97)
    P = st.panels[0]
    world = P.frame(world=True, length=1.1)
    airplane = P.airplane(scale=0.7, grab=True)
    frame = P.frame(labels=("x'", "y'", "z'"), length=0.95)
    arc = P.axis_angle(axis, angle, degrees=True, length=1.45, radius=0.42, height=0.8,
                       label="n")
    basis = P.frame(colors=[style.BASIS_COLORS[c] for c in "rst"], labels=("r", "s", "t"),
                    length=0.7)
    # 0..360 (not -360..360): 1 px per degree by mouse; a negative angle is the axis flipped
    controls["angle"] = _slider("angle (°)", angle, 0, 360)
    controls["basis"] = W.Checkbox(value=show_basis, description="show basis r, s, t "
                                   "(eqs. 11-15)", indent=False)
    displays = {"axis": W.HTML(), "matrix": W.HTML(), "recovered": W.HTML()}

    def update(w):
        n = _read_axis(w)
        phi = w.controls["angle"].value
        R = rotlab.axis_angle_to_matrix(n, phi, degrees=True)
        M = rotlab.complete_basis(n / np.linalg.norm(n))
        w.R, w.axis, w.angle, w.basis = R, n / np.linalg.norm(n), phi, M
        airplane.update(R)
        frame.update(R)
        arc.update(n, phi, degrees=True)
        basis.update(M.T)
        basis.set_visible(w.controls["basis"].value)
        w.displays["axis"].value = _html_value(
            "unit axis r = n / |n|, angle", f"{format_vector(w.axis)}, {_deg(phi)}")
        w.matrix_display.value = _html_value("R = axis_angle_to_matrix(r, angle)",
                                             format_matrix(R))
        rec_axis, rec_angle = rotlab.matrix_to_axis_angle(R)
        w.recovered = (rec_axis, rec_angle)
        w.displays["recovered"].value = _html_value(
            "back from R (eigenvector of eigenvalue 1): axis, angle",
            f"{format_vector(rec_axis)}, {_deg(np.degrees(rec_angle))}")

    def on_grab(w, dq, start):
        n, phi = rotlab.matrix_to_axis_angle(dq.to_matrix() @ start["R"])
        vals = dict(zip("xyz", n))
        vals["angle"] = np.degrees(phi)
        _set_values(w, vals)

    return Explorer(name="axis_angle_explorer", title="Rotation about an arbitrary axis",
                    hint="set the axis and angle; above 180° the recovered axis flips",
                    stage=st, controls=controls, displays=displays, update=update,
                    on_grab={"airplane": on_grab},
                    handles={"airplane": airplane, "frame": frame, "axis": arc,
                             "basis": basis, "world": world})
