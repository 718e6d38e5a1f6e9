"""Notebook 6, quaternions: q = (cos φ/2, sin φ/2 r) and q (0, v) q* (eqs. 34-37).

Explorers: ``quaternion_explorer``.

The shared machinery (the :class:`~rotlab.widgets.explorer.Explorer` box, controls, grabs,
formatting) is :mod:`rotlab.widgets.explorer`; the 3D view is described through the
panels of a :class:`rotlab.scene.Stage`, the same for both renderers.
"""

from __future__ import annotations

import ipywidgets as W
import numpy as np

import rotlab

from .explorer import (
    DEFAULT_DPI,
    SEQUENCES,
    Explorer,
    _axis_sliders,
    _deg,
    _html_value,
    _quiet,
    _read_axis,
    _set_values,
    _slider,
    _stage,
    format_matrix,
    format_number,
    format_quaternion,
    format_vector,
)

__all__ = ["quaternion_explorer"]

def quaternion_explorer(axis=(0.0, 0.0, 1.0), angle=90.0, *, vector=(0.0, 0.8, 0.5),
                        seq="XYZ", renderer="three", dpi=DEFAULT_DPI):
    """The unit quaternion (cos φ/2, sin φ/2 r) of eq. 34, and q (0, v) q* rotating v.

    Parameters
    ----------
    axis : (float, float, float), optional
    angle : float, optional
        Degrees, from 0 to 360: at 360° q = -1 but the rotation is the identity (a
        negative angle is the same as a positive one about the flipped axis).
    vector : (float, float, float), optional
        The vector v rotated by eq. 37, drawn in grey, its image in black.
    seq : str, optional
        The Euler sequence whose angles are shown beside q (one of :data:`SEQUENCES`).

    Returns
    -------
    Explorer
        ``controls``: ``"x"``, ``"y"``, ``"z"``, ``"angle"``, ``"negate"`` (Checkbox: use
        -q, the same rotation). ``q`` (a :class:`rotlab.Quaternion`, negated if asked),
        ``R`` = ``q.to_matrix()``, ``v``, ``v_rotated`` = ``q.rotate(v)``, ``euler`` =
        ``rotlab.matrix_to_euler(R, seq, degrees=True)``.
        ``displays``: ``"quaternion"``, ``"matrix"``, ``"euler"``, ``"vector"``.
        ``handles``: ``"airplane"``, ``"axis"``, ``"v"``, ``"v_rotated"``, ``"path"``.
        ``grab_targets``: ``"airplane"``; grabbing it turns it: ``q`` becomes ``dq * q`` and
        axis and angle follow.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import quaternion_explorer, format_quaternion
    >>> w = quaternion_explorer()
    >>> w.controls["angle"].value = 60
    >>> w.q.same_rotation(rotlab.Quaternion.from_axis_angle([0, 0, 1], 60, degrees=True))
    True
    >>> format_quaternion(w.q) in w.quaternion_display.value
    True
    """
    if seq not in SEQUENCES:
        raise ValueError(f"seq: expected one of {', '.join(SEQUENCES)}, got {seq!r}")
    v = np.asarray(vector, dtype=float)
    controls = dict(_axis_sliders(axis))       # first: they check the axis
    st = _stage(renderer, dpi=dpi, grab=True)
    P = st.panels[0]
    world = P.frame(world=True, length=1.1)
    airplane = P.airplane(scale=0.65, grab=True)
    # the axis arrow is shorter than the world axes (1.1): along z it does not hide z's label
    arc = P.axis_angle(axis, angle, degrees=True, length=1.0, radius=0.3, height=0.72,
                       label="r")
    varrow = P.arrow((0, 0, 0), v, color="#8c8c8c", width=2.2)
    warrow = P.arrow((0, 0, 0), v, color="#000000", width=2.4)
    P.text(1.12 * v, "v", color="#666666")
    wtext = P.text(1.12 * v, "v'", color="#000000")
    path = P.path([v, v], color="#000000", width=1.4, dashed=True)
    # 0..360 (not -360..360): 1 px per degree by mouse; q(-φ) is q(φ) about the flipped axis
    controls["angle"] = _slider("angle φ (°)", angle, 0, 360)
    controls["negate"] = W.Checkbox(value=False, description="use −q (the same rotation)",
                                    indent=False)
    displays = {"quaternion": W.HTML(), "matrix": W.HTML(), "euler": W.HTML(),
                "vector": W.HTML()}

    def update(w):
        n = _read_axis(w)
        phi = w.controls["angle"].value
        q = rotlab.Quaternion.from_axis_angle(n, phi, degrees=True)
        if w.controls["negate"].value:
            q = -q
        R = q.to_matrix()
        vr = q.rotate(v)
        w.q, w.R, w.v, w.v_rotated = q, R, v, vr
        airplane.update(R)
        arc.update(n, phi, degrees=True)
        warrow.update((0, 0, 0), vr)
        wtext.update(1.12 * vr)
        steps = np.linspace(0.0, 1.0, 49)
        qs = rotlab.Quaternion.from_axis_angle(n, steps * phi, degrees=True)
        path.update(qs.rotate(np.broadcast_to(v, (len(steps), 3))))
        half = np.radians(phi) / 2
        sign = "−" if w.controls["negate"].value else ""
        w.quaternion_display.value = _html_value(
            f"q = {sign}(cos φ/2, sin φ/2 r), φ/2 = {_deg(np.degrees(half))}",
            f"{format_quaternion(q)}\n|q| = {format_number(q.norm())}\n"
            f"−q = {format_vector((-q).array)} (same R)")
        w.matrix_display.value = _html_value("R = q.to_matrix()", format_matrix(R))
        w.euler = _quiet(rotlab.matrix_to_euler, R, seq, True)
        w.displays["euler"].value = _html_value(f"Euler angles {seq} (degrees)",
                                                format_vector(w.euler, 1))
        w.displays["vector"].value = _html_value(
            "eq. 37: v' = vector part of q (0, v) q*",
            f"v  = {format_vector(v)}\nv' = {format_vector(vr)}")

    def on_grab(w, dq, start):
        q = dq * start["q"]
        if w.controls["negate"].value:
            q = -q
        n, phi = q.to_axis_angle(degrees=True)        # phi in [0, 360]: the sign of q kept
        vals = {"angle": phi}
        if 1e-9 < phi < 360.0 - 1e-9:                 # else no rotation: keep the axis
            vals.update(zip("xyz", n))
        _set_values(w, vals)

    return Explorer(name="quaternion_explorer", title="Unit quaternions rotate vectors",
                    hint="turn φ to 360°: q becomes −1, the airplane is back where it started",
                    stage=st, controls=controls, displays=displays, update=update,
                    on_grab={"airplane": on_grab},
                    handles={"airplane": airplane, "axis": arc, "v": varrow,
                             "v_rotated": warrow, "path": path, "world": world,
                             "v_text": wtext})
