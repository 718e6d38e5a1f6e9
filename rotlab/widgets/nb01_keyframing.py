"""Notebook 1, keyframing: matrix lerp beside slerp between two keyframes.

Explorers: ``keyframe_player``. (Notebook 1 also shows
:func:`rotlab.widgets.interpolation_explorer`, which lives with slerp in ``nb07_slerp``.)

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
    _METHODS,
    Explorer,
    _html_value,
    _stage,
    _sync_t,
    _t_controls,
    format_matrix,
    format_number,
)

__all__ = ["keyframe_player"]

def keyframe_player(K0, K1, *, steps=50, renderer="three", dpi=DEFAULT_DPI):
    """Notebook 1's player: matrix lerp (left) beside slerp (right) between two keyframes.

    Parameters
    ----------
    K0, K1 : array_like, shape (3, 3)
        The two keyframes (rotation matrices).
    steps : int, optional
        Number of steps of the Play control from t = 0 to 1.

    Returns
    -------
    Explorer
        ``controls``: ``"play"``, ``"t"``; ``matrices`` = {``"matrix lerp"``:
        ``rotlab.matrix_lerp(K0, K1, t)``, ``"slerp"``: ``rotlab.slerp(q0, q1,
        t).to_matrix()``}; ``displays``: ``"matrix lerp"``, ``"slerp"`` (matrix and det).
        Nothing to grab (``grab_targets`` is empty): the player does not draw its keys.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import keyframe_player
    >>> w = keyframe_player(np.eye(3), rotlab.rz(180, degrees=True))
    >>> w.controls["t"].value = 0.5
    >>> round(float(np.linalg.det(w.matrices["matrix lerp"])), 6) + 0.0
    0.0
    """
    K0, K1 = np.asarray(K0, dtype=float), np.asarray(K1, dtype=float)
    for name, K in (("K0", K0), ("K1", K1)):
        if K.shape != (3, 3) or not rotlab.is_rotation(K):
            raise ValueError(f"{name}: expected a 3x3 rotation matrix, got {K!r}")
    methods = ("matrix lerp", "slerp")
    colors = {m: style.METHOD_COLORS[_METHODS[m]] for m in methods}
    st = _stage(renderer, 2, dpi=dpi, figsize=(7.4, 3.7), titles=list(methods))
    parts = {}
    for m, P in zip(methods, st.panels):
        P.title(m, colors[m])
        P.frame(world=True, length=1.1)
        parts[m] = (P.airplane(scale=0.9), P.frame(labels=None, length=1.0))
    q0, q1 = rotlab.Quaternion.from_matrix(K0), rotlab.Quaternion.from_matrix(K1)
    tslider, play = _t_controls(0.0, interval=80, steps=steps)
    controls = {"play": play, "t": tslider}
    displays = {m: W.HTML() for m in methods}

    def update(w):
        t = w.controls["t"].value
        w.matrices = {"matrix lerp": rotlab.matrix_lerp(K0, K1, t),
                      "slerp": rotlab.slerp(q0, q1, t).to_matrix()}
        w.R = w.matrices["slerp"]
        for m in methods:
            M = w.matrices[m]
            for handle in parts[m]:
                handle.update(M)
            w.displays[m].value = _html_value(
                f"<span style='color:{colors[m]}'>&#9632;</span> {m}",
                f"{format_matrix(M)}\ndet = {format_number(np.linalg.det(M))}")

    return Explorer(name="keyframe_player", title="Matrix lerp against slerp",
                    hint="press play: the lerped airplane flattens around t = 0.5",
                    stage=st, controls=controls, displays=displays, update=update,
                    sync=_sync_t, control_rows=[[play, tslider]],
                    handles={m: parts[m][0] for m in methods})
