"""Interactive explorers for the lecture: one ``*_explorer`` function per topic.

Each explorer returns an :class:`Explorer`, an ``ipywidgets.VBox`` holding a live 3D view,
the controls and text displays of the current matrix or quaternion. It does not display
itself: put it last in a notebook cell, or call ``IPython.display.display(w)``. Moving a
control updates the view and the text at once.

The 3D view is a :class:`rotlab.scene.Scene` by default (three.js in the browser: drag to
turn the view, wheel to zoom, and in most explorers drag the object itself to turn it, or
in the slerp and interpolation explorers a faint keyframe; the numbers follow, computed
here by rotlab). ``renderer="matplotlib"`` draws the same
description as PNG images in the kernel instead (:mod:`rotlab.plot`, for environments
without WebGL). Each explorer describes its scene once, through the panels of a
:class:`rotlab.scene.Stage`; both renderers draw from that description.

Where things are (as in :mod:`rotlab.exercises`): the shared machinery (the
:class:`Explorer` box, controls, grabs, text formats) is :mod:`rotlab.widgets.explorer`;
each lecture notebook's explorers are in their own module, ``nb01_keyframing`` (the
keyframe player), ``nb02_rotation_groups``, ``nb03_basic_rotations``,
``nb04_euler_angles`` (Euler and camera), ``nb05_arbitrary_axis``, ``nb06_quaternions``,
``nb07_slerp`` (slerp and the three-way interpolation). To add an explorer to notebook 4,
open ``nb04_euler_angles`` and re-export it here. The explorers draw only through
:mod:`rotlab.scene` (never a renderer directly), and take their shapes from
:mod:`rotlab.shapes`.

Sliders are in degrees, converted explicitly with ``degrees=True`` when calling rotlab;
their value is editable (click the number). Quaternions are shown in (w, x, y, z) order.

Public API
----------
Explorers (keyword arguments are the initial values; every explorer also takes
``renderer="three"`` or ``"matplotlib"`` and ``dpi`` for the matplotlib images)
    ``basic_rotation_explorer(axis="z", angle=30.0)``;
    ``euler_explorer(seq="XYZ", angles=(30.0, 20.0, 10.0))``;
    ``camera_explorer(h=-50.0, p=20.0, r=0.0, *, up="z")``;
    ``axis_angle_explorer(axis=(1.0, 1.0, 1.0), angle=80.0, *, show_basis=False)``;
    ``quaternion_explorer(axis=(0.0, 0.0, 1.0), angle=90.0, *, vector=(0.0, 0.8, 0.5))``;
    ``slerp_explorer(q1=None, q2=None, t=0.35, *, shortest=True)``;
    ``interpolation_explorer(preset="large turn", t=0.5, *, seq="XYZ")``.
Widgets of notebooks 1 and 2
    ``keyframe_player(K0, K1, *, steps=50)`` (matrix lerp beside slerp);
    ``rotation_or_reflection_explorer(axis="x", angle=40.0)`` (a mirrored airplane).
``Explorer`` attributes (for notebooks and tests)
    ``controls`` (dict name -> widget), ``stage`` (:class:`rotlab.scene.Stage`), ``scene``
    (the :class:`rotlab.scene.Scene`, or None), ``image``/``figure``/``live`` (matplotlib
    renderer, else None), ``handles`` (dict of drawn objects), ``displays`` (dict name ->
    ``ipywidgets.HTML``), ``matrix_display``, ``quaternion_display`` (or None),
    ``redraw_count``, ``redraw()``, ``hold()``, ``text()``, ``static_table()`` (the views
    over the range of a one-slider explorer, for the course website), ``grab(dq, drag=None,
    target=None)`` (what a drag on a grabbable object in the browser does) and
    ``grab_targets`` (the names ``target`` takes: the airplane or camera, or the keyframes of
    the slerp and interpolation explorers), plus the current values an explorer computes
    (``R``, ``q``, ``gimbal_lock``, ..., documented per explorer).
Formatting helpers (the exact text shown)
    ``format_number(x, decimals=3)``, ``format_vector(v, decimals=3)``,
    ``format_matrix(M, decimals=3)``, ``format_quaternion(q, decimals=3)``.
Constants
    ``SEQUENCES`` (the 24 Euler sequences, intrinsic first), ``DEFAULT_DPI``.

Examples
--------
>>> import numpy as np, rotlab
>>> from rotlab import widgets
>>> w = widgets.basic_rotation_explorer(axis="x", angle=30)
>>> w.controls["angle"].value = 90
>>> np.allclose(w.R, rotlab.rx(90, degrees=True))
True
>>> widgets.format_matrix(w.R) in w.matrix_display.value
True
"""

from __future__ import annotations

from .explorer import (
    DEFAULT_DPI,
    SEQUENCES,
    Explorer,
    format_matrix,
    format_number,
    format_quaternion,
    format_vector,
)
from .nb01_keyframing import keyframe_player
from .nb02_rotation_groups import MARK_COLOR, marked_airplane_model, rotation_or_reflection_explorer
from .nb03_basic_rotations import basic_rotation_explorer
from .nb04_euler_angles import camera_explorer, euler_explorer
from .nb05_arbitrary_axis import axis_angle_explorer
from .nb06_quaternions import quaternion_explorer
from .nb07_slerp import interpolation_explorer, slerp_explorer

__all__ = [
    "Explorer",
    "SEQUENCES",
    "DEFAULT_DPI",
    "format_number",
    "format_vector",
    "format_matrix",
    "format_quaternion",
    "basic_rotation_explorer",
    "euler_explorer",
    "camera_explorer",
    "axis_angle_explorer",
    "quaternion_explorer",
    "slerp_explorer",
    "interpolation_explorer",
    "keyframe_player",
    "rotation_or_reflection_explorer",
    "marked_airplane_model",
    "MARK_COLOR",
]
