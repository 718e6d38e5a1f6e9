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

import contextlib
import html as _html
import json as _json
import os
import re
import warnings

import ipywidgets as W
import numpy as np

import rotlab
from rotlab import plot, scene, style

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

#: Image resolution of the explorers' matplotlib figures (``renderer="matplotlib"``).
DEFAULT_DPI = 80

_TB = tuple(s.upper() for s in rotlab.TAIT_BRYAN_SEQUENCES)
_CLASSIC = tuple(s.upper() for s in rotlab.CLASSIC_SEQUENCES)
#: All 24 Euler sequences: the 12 intrinsic (upper case) then the 12 extrinsic (lower case).
SEQUENCES = _TB + _CLASSIC + tuple(s.lower() for s in _TB + _CLASSIC)

_GHOST_ALPHA = 0.16
_PRE = ('<pre style="margin:0; padding:2px 0; font-size:13px; line-height:1.3; '
        'font-family:var(--jp-code-font-family, monospace); white-space:pre">{}</pre>')
#: Width of a slider: the output area of a 1000 px wide JupyterLab with the file browser
#: open is 568 px (measured). With 90 px labels, a 566 px slider has 380 px of track
#: (label, 14 px, track, 10 px, 72 px read-out): 1.06 px per degree for 360 degrees.
_CONTROL_WIDTH = 566
#: Width of the controls' labels (sliders, toggle buttons, drop-downs: one column).
_LABEL_WIDTH = "90px"
_RUN_ME = "{name}: run this cell to see it (widgets show only while the kernel runs)"


# --------------------------------------------------------------------------- formatting
def format_number(x, decimals=3):
    """One number with fixed decimals and a sign column; never prints ``-0.000``.

    Examples
    --------
    >>> from rotlab.widgets import format_number
    >>> format_number(-1e-9), format_number(0.5), format_number(-2 / 3, 2)
    (' 0.000', ' 0.500', '-0.67')
    """
    v = round(float(x), decimals) + 0.0
    s = f"{v:.{decimals}f}"
    return s if s.startswith("-") else " " + s


def format_vector(v, decimals=3):
    """A vector as ``( 0.577,  0.577,  0.577)``.

    Examples
    --------
    >>> from rotlab.widgets import format_vector
    >>> format_vector([1, 0, -0.5], 2)
    '( 1.00,  0.00, -0.50)'
    """
    return "(" + ", ".join(format_number(x, decimals) for x in np.ravel(v)) + ")"


def format_matrix(M, decimals=3):
    """A matrix as rows of fixed-decimal numbers in brackets, one row per line.

    Examples
    --------
    >>> import rotlab
    >>> from rotlab.widgets import format_matrix
    >>> print(format_matrix(rotlab.rz(90, degrees=True)))
    [ 0.000 -1.000  0.000]
    [ 1.000  0.000  0.000]
    [ 0.000  0.000  1.000]
    """
    M = np.asarray(M, dtype=float)
    cells = [[format_number(x, decimals) for x in row] for row in M]
    width = max(len(c) for row in cells for c in row)
    return "\n".join("[" + " ".join(c.rjust(width) for c in row) + "]" for row in cells)


def format_quaternion(q, decimals=3):
    """A quaternion in (w, x, y, z) order, e.g. ``(w, x, y, z) = ( 0.924,  0.000, ...)``.

    Examples
    --------
    >>> import rotlab
    >>> from rotlab.widgets import format_quaternion
    >>> format_quaternion(rotlab.Quaternion(1, 0, 0, 0), 1)
    '(w, x, y, z) = ( 1.0,  0.0,  0.0,  0.0)'
    """
    arr = q.array if isinstance(q, rotlab.Quaternion) else np.asarray(q, dtype=float)
    return "(w, x, y, z) = " + format_vector(arr, decimals)


def _pre(text):
    return _PRE.format(_html.escape(text, quote=False))


def _deg(x):
    return f"{float(x):.1f}°"


# --------------------------------------------------------------------------- explorer box
class Explorer(W.VBox):
    """The widget an explorer returns: 3D view, controls and text displays, with handles.

    The layout is a column that fits a 1000 px browser window with JupyterLab's file
    browser open: title, the 3D view, the controls (sliders long enough for 1° steps by
    mouse), then the text displays. Status texts sit below the controls and have a fixed
    height, so that nothing above them moves when they change.

    Attributes
    ----------
    controls : dict of str -> ipywidgets.Widget
        The controls by name (e.g. ``"angle"``); setting ``.value`` redraws at once.
    stage : rotlab.scene.Stage
        The 3D view (its ``panels`` and ``widget``), for either renderer.
    scene : rotlab.scene.Scene or None
        The live three.js view (``renderer="three"``).
    image, figure, live :
        The ``ipywidgets.Image``, matplotlib figure and :class:`rotlab.plot.LiveFigure`
        (``renderer="matplotlib"``), else None.
    handles : dict of str -> handle
        The drawn objects (airplane, frames, gimbal, ...).
    displays : dict of str -> ipywidgets.HTML
        Text displays by name; ``matrix_display`` and ``quaternion_display`` are two of them.
    name : str
        The explorer function's name; ``repr(w)`` (the text/plain of a notebook cell that
        shows the explorer, all a saved notebook keeps) says to run the cell.
    grab_targets : tuple of str
        What the learner can grab and turn: the names of the handles of the grabbable
        objects (``("airplane",)``, ``("camera",)``, ``("ghost1", "ghost2")`` for two
        keyframes, ...), the values :meth:`grab` takes as ``target``; empty if nothing.

    Parameters
    ----------
    on_grab : dict of str -> callable, or callable, optional
        The grabbable objects: handle name -> ``on_grab(w, dq, start)``, which sets the
        controls (or keys) so that the object is turned by ``dq`` (a unit
        :class:`rotlab.Quaternion`, world frame) from where it was when the drag began;
        ``start`` is ``{"R": w.R, "q": w.q}`` at that moment. A value may also be a
        ``_Grab`` with a ``start`` of its own (the keyframes: see ``_key_grabs``). A bare
        callable is one target named ``"object"``, whichever grabbable object is dragged.
    """

    def __init__(self, *, title, controls, displays, handles, update, stage=None, hint=None,
                 sync=None, on_grab=None, name="explorer", control_rows=None,
                 fixed_height=None, live=None, **kwargs):
        if stage is None:
            if live is None:
                raise TypeError("Explorer: pass stage= (rotlab.scene.stage(...)) or live= "
                                "(a rotlab.plot.LiveFigure)")
            stage = scene.Stage.from_live(live)
        self.name = name
        self.stage = stage
        self.scene = stage.scene
        self.image = stage.image
        self.figure = stage.figure
        self.live = stage.live
        self.controls = dict(controls)
        self.displays = dict(displays)
        self.handles = dict(handles)
        self.matrix_display = self.displays.get("matrix")
        self.quaternion_display = self.displays.get("quaternion")
        self.message = W.HTML("", layout=W.Layout(min_height="22px"))
        self._update = update
        self._sync = sync
        if callable(on_grab):
            on_grab = {"object": on_grab}
        self._grabs = {name: g if isinstance(g, _Grab) else _Grab(g)
                       for name, g in (on_grab or {}).items()}
        self.grab_targets = tuple(self._grabs)
        # scene object id -> grab target (the handles' objects; a list of handles: each)
        self._grab_ids = {oid: name for name in self._grabs
                          for h in _as_list(self.handles.get(name, [])) for oid in h.ids}
        self._drag = (None, None)
        self._holding = 0
        self._pending = False
        head = W.HTML(f"<b style='font-size:14px'>{_html.escape(title)}</b>"
                      + (f"<span style='color:#555'> &mdash; {_html.escape(hint)}</span>"
                         if hint else ""),
                      layout=W.Layout(max_width=f"{_CONTROL_WIDTH}px"))
        if control_rows is None:
            control_rows = [[c] for c in self.controls.values()]
        rows = [W.HBox([_inline(c) for c in r],
                       layout=W.Layout(align_items="center", grid_gap="0 12px"))
                if len(r) > 1 else _inline(r[0]) for r in control_rows]
        ctrl_box = W.VBox(rows, layout=W.Layout(width="auto", margin="6px 0 2px 0"))
        shown = []
        for key, d in self.displays.items():
            if all(d is not other for other in shown):
                if fixed_height and key in fixed_height:
                    d.layout.height = fixed_height[key]
                    d.layout.overflow = "hidden"
                shown.append(d)
        disp_box = W.HBox(shown, layout=W.Layout(flex_flow="row wrap", grid_gap="4px 24px",
                                                 align_items="flex-start",
                                                 max_width=f"{_CONTROL_WIDTH}px"))
        super().__init__([head, stage.widget, ctrl_box, disp_box, self.message], **kwargs)
        for name_, control in self.controls.items():
            if control.has_trait("value"):
                control.observe(self._observer(name_), names="value")
        if self.scene is not None and self._grabs:
            self.scene.on_grab(self._grabbed)
        self.redraw()

    def __repr__(self):
        # all that a saved notebook shows before the cell runs again: say so
        return f"<{_RUN_ME.format(name=self.name)}>"

    @property
    def redraw_count(self):
        """Number of times the view was sent (1 right after construction)."""
        return self.stage.render_count

    @contextlib.contextmanager
    def hold(self):
        """Change several controls at once with a single redraw at the end.

        Examples
        --------
        >>> from rotlab import widgets
        >>> w = widgets.euler_explorer()
        >>> n = w.redraw_count
        >>> with w.hold():
        ...     w.controls["alpha"].value = 10
        ...     w.controls["beta"].value = 20
        >>> w.redraw_count - n
        1
        """
        self._holding += 1
        try:
            yield self
        finally:
            self._holding -= 1
            if self._holding == 0 and self._pending:
                self._pending = False
                self.redraw()

    def _observer(self, name):
        def changed(change):
            if self._holding:        # inside hold() or a sync: redraw once at the end
                self._pending = True
                return
            with self.hold():
                self._pending = True
                if self._sync is not None:
                    self._sync(self, name, change)
        return changed

    def redraw(self):
        """Recompute from the controls, update the texts, send the new view.

        The new view is sent first and the texts right after it (held back with
        ``hold_sync``), so that the browser draws the picture before it lays out the text.
        """
        with contextlib.ExitStack() as texts:
            for d in self.displays.values():
                texts.enter_context(d.hold_sync())
            try:
                self._update(self)
            except ValueError as err:  # e.g. a zero rotation axis: keep the last picture
                self.message.value = ("<span style='color:#b03a2e'>"
                                      f"{_html.escape(str(err))}</span>")
                return
            self.stage.render()
        if self.message.value:
            self.message.value = ""

    def grab(self, dq, drag=None, target=None):
        """Turn a grabbable object by the quaternion ``dq`` (world frame) since the drag began.

        This is what an arcball drag on the object in the browser does (the scene reports
        which object, ``dq`` and the drag's number); without ``drag`` every call is a drag
        of its own. The explorer sets its controls (or keyframes) to the new pose, so the
        picture and the numbers follow.

        Parameters
        ----------
        dq : rotlab.Quaternion or array_like (w, x, y, z)
            The rotation since the drag began, applied on the left (world frame, active).
        drag : hashable, optional
            The drag's number: calls with the same number (and target) measure from the
            pose at the first of them.
        target : str, optional
            Which object (one of :attr:`grab_targets`); may be left out where there is one.

        Raises
        ------
        TypeError
            If nothing can be grabbed in this explorer.
        ValueError
            If ``target`` is not one of :attr:`grab_targets` (or left out where there are
            several).

        Examples
        --------
        >>> import numpy as np, rotlab
        >>> from rotlab import widgets
        >>> w = widgets.euler_explorer("ZYX", angles=(0, 0, 0))
        >>> w.grab(rotlab.Quaternion.from_axis_angle([0, 0, 1], 40, degrees=True))
        >>> round(w.controls["alpha"].value, 6), np.allclose(w.R, rotlab.rz(40, degrees=True))
        (40.0, True)
        """
        if not self._grabs:
            raise TypeError(f"{self.name}: the object cannot be grabbed in this explorer")
        valid = ", ".join(map(repr, self.grab_targets))
        if target is None:
            if len(self._grabs) > 1:
                raise ValueError(f"{self.name}: target: say which object to turn, one of "
                                 f"{valid}")
            target = self.grab_targets[0]
        elif target not in self._grabs:
            raise ValueError(f"{self.name}: target: expected one of {valid}, got {target!r}")
        dq = dq if isinstance(dq, rotlab.Quaternion) else rotlab.Quaternion(dq)
        g = self._grabs[target]
        if drag is None or (drag, target) != self._drag[0]:
            self._drag = ((drag, target), g.start(self))
        with self.hold():
            g.turn(self, dq.normalized(), self._drag[1])
            self._pending = True

    def _grabbed(self, oid, dq, drag):
        target = self._grab_ids.get(oid)
        if target is None and len(self._grabs) == 1:
            target = self.grab_targets[0]
        if target is None:
            raise ValueError(f"{self.name}: the scene reported a drag on {oid!r}, which is "
                             f"none of {', '.join(map(repr, self.grab_targets))}")
        self.grab(dq, drag=drag, target=target)

    def text(self):
        """All displayed text (HTML tags removed), e.g. for a quick look or a test."""
        return "\n".join(_html.unescape(re.sub(r"<[^>]+>", "", d.value))
                         for d in self.displays.values())


    def static_table(self, max_bytes=350_000):
        """The explorer's views over the range of its one slider, for a page without a kernel.

        A static copy of the course (``make site``) has no kernel to recompute the view
        when a control moves. For an explorer with one slider (``t``, an angle; a Play
        control linked to it counts with it), this sweeps the slider over its range in
        its own steps, and with it each drop-down, toggle or check box whose options still
        fit in ``max_bytes`` of JSON (fewest options first), and records what rotlab
        computed for each setting: the scene's poses and the text displays. The page then
        only looks the view up; the scene does no maths. The controls are put back as they
        were, and nothing is sent to the browser while sweeping.

        Parameters
        ----------
        max_bytes : int, optional
            A budget for the table's size as compact JSON: a discrete control joins the
            sweep only if the table, estimated from the slider's own sweep, stays within it.
            The slider is always swept.

        Returns
        -------
        dict or None
            None if the explorer has no live scene or not exactly one slider. Otherwise
            ``{"swept": [{"id", "name", "values"}], "linked": [{"id", "name", "steps"}],
            "fixed": [names], "texts": {model id: [prefix, suffix]}, "entries": {key:
            [state, texts]}}``: ``swept`` are the controls the table covers (widget model
            ids, their values in sweep order), ``linked`` the Play controls that drive the
            slider (``slider = play / steps``), ``fixed`` the controls it does not cover
            (they need a running kernel); a key is the indices of the swept controls' values
            joined by ``","``; ``state`` holds only the poses (object id -> pose) that differ
            from the scene's current ``state``; a text display's value is ``prefix +
            texts[model id] + suffix`` (its parts common to every setting stored once).

        Examples
        --------
        >>> from rotlab import widgets
        >>> w = widgets.rotation_or_reflection_explorer(axis="x", angle=40)
        >>> table = w.static_table()
        >>> [c["name"] for c in table["swept"]], table["fixed"], len(table["entries"])
        (['angle', 'mirror'], ['axis'], 722)
        >>> w.controls["angle"].value, w.controls["mirror"].value
        (40.0, False)
        >>> widgets.euler_explorer().static_table() is None
        True
        """
        if self.scene is None:
            return None
        sliders = [n for n, c in self.controls.items()
                   if isinstance(c, (W.FloatSlider, W.IntSlider))]
        if len(sliders) != 1:
            return None
        linked = [n for n, c in self.controls.items() if isinstance(c, W.Play)
                  and hasattr(c, "_rotlab_steps")]
        (slider,) = sliders
        c = self.controls[slider]
        n = int(round((c.max - c.min) / c.step))
        values = {slider: [round(c.min + i * c.step, 10) for i in range(n + 1)]}
        options = {}
        for name, ctl in self.controls.items():
            if isinstance(ctl, W.Checkbox):
                options[name] = [False, True]
            elif isinstance(ctl, (W.Dropdown, W.ToggleButtons)):
                options[name] = list(ctl._options_values)
        table = self._sweep(values)
        size = len(_json.dumps(table, separators=(",", ":")))
        count = len(values[slider])
        for name in sorted(options, key=lambda k: len(options[k])):
            if size * len(options[name]) <= max_bytes:
                values[name] = options[name]
                size *= len(options[name])
                count *= len(options[name])
        while len(values) > 1:       # the estimate can fall short: check, and drop the last
            table = self._sweep(values)
            if len(_json.dumps(table, separators=(",", ":"))) <= max_bytes:
                break
            values.popitem()
            if len(values) == 1:
                table = self._sweep(values)
        table["linked"] = [{"id": self.controls[k].model_id, "name": k,
                            "steps": self.controls[k]._rotlab_steps} for k in linked]
        table["fixed"] = [k for k in self.controls if k not in values and k not in linked]
        return table

    def _sweep(self, values):
        """Set the controls to every combination of ``values`` (name -> list); record."""
        names = list(values)
        start = {k: ctl.value for k, ctl in self.controls.items() if ctl.has_trait("value")}
        base_state = self.scene.state
        shown = list({id(d): d for d in self.displays.values()}.values())
        base_text = {d.model_id: d.value for d in shown}
        states, texts = {}, {d.model_id: {} for d in shown}
        with contextlib.ExitStack() as stack:
            for w in [self.scene, *shown, *self.controls.values()]:
                stack.enter_context(w.hold_sync())
            for idx in np.ndindex(*[len(values[k]) for k in names]):
                key = ",".join(map(str, idx))
                with self.hold():
                    for k, i in zip(names, idx):
                        self.controls[k].value = values[k][i]
                states[key] = {oid: _coarse(pose) for oid, pose in self.scene.state.items()
                               if pose != base_state.get(oid)}
                for d in shown:
                    texts[d.model_id][key] = d.value
            with self.hold():
                for k, v in start.items():
                    self.controls[k].value = v
        common = {}
        for mid, by_key in texts.items():
            every = [base_text[mid], *by_key.values()]
            pre = os.path.commonprefix(every)
            suf = os.path.commonprefix([v[len(pre):][::-1] for v in every])[::-1]
            common[mid] = [pre, suf]
        entries = {}
        for key, state in states.items():
            middle = {}
            for mid, by_key in texts.items():
                v = by_key[key]
                if v != base_text[mid]:
                    pre, suf = common[mid]
                    middle[mid] = v[len(pre):len(v) - len(suf)]
            entries[key] = [state, middle]
        return {"swept": [{"id": self.controls[k].model_id, "name": k, "values": values[k]}
                          for k in names],
                "texts": common, "entries": entries}


def _coarse(pose):
    """A pose for a lookup table: matrices to 4 decimals, points to 3 (a tenth of a pixel
    for a unit-size object on a 560 px canvas)."""
    def rnd(v, nd):
        if isinstance(v, float):
            return round(v, nd) + 0.0
        if isinstance(v, list):
            return [rnd(x, nd) for x in v]
        return v
    return {k: rnd(v, 4 if k == "m" else 3) for k, v in pose.items()}


def _as_list(h):
    return h if isinstance(h, (list, tuple)) else [h]


class _Grab:
    """A grabbable object of an explorer: what a drag on it starts from and what it does.

    ``start(w)``: what the drag is measured from (by default ``{"R": w.R, "q": w.q}``);
    ``turn(w, dq, start)``: set the controls (or keys) for the drag ``dq`` since then.
    """

    def __init__(self, turn, start=None):
        self.turn = turn
        self.start = start or (lambda w: {"R": np.array(w.R), "q": getattr(w, "q", None)})


def _key_grabs(keys, ghosts, then=None):
    """Grab targets for keyframe ghosts: ghost handle name -> the key it shows.

    Dragging the ghost of key ``k`` sets ``keys[k]`` to the drag composed with the key at
    drag start, active and in the world frame like every grab: ``dq * q`` for a
    quaternion key, ``dq.to_matrix() @ R`` for a matrix. ``then(w)``, if given, runs
    after (inside the same hold: one redraw).
    """
    def grab(key):
        def turn(w, dq, k0):
            keys[key] = dq * k0 if isinstance(k0, rotlab.Quaternion) else dq.to_matrix() @ k0
            if then is not None:
                then(w)
        return _Grab(turn, start=lambda w: keys[key])
    return {ghost: grab(key) for ghost, key in ghosts.items()}


def _inline(control):
    """ToggleButtons with their label on the same line as the buttons (like a slider's)."""
    if isinstance(control, W.ToggleButtons) and control.description:
        label = W.HTML(f"<div style='text-align:right; padding-right:8px'>"
                       f"{_html.escape(control.description)}</div>",
                       layout=W.Layout(width=control.style.description_width or _LABEL_WIDTH,
                                       flex="0 0 auto"))
        control.description = ""
        control.style.description_width = "0px"
        return W.HBox([label, control], layout=W.Layout(align_items="center"))
    return control


def _slider(description, value, lo, hi, step=1.0, color=None, readout_format=".0f",
            width=_CONTROL_WIDTH):
    if not lo <= value <= hi:
        raise ValueError(f"{description}: expected a value from {lo:g} to {hi:g}, got {value!r}")
    style_ = {"description_width": _LABEL_WIDTH}
    if color is not None:
        style_["handle_color"] = color
    return W.FloatSlider(value=value, min=lo, max=hi, step=step, description=description,
                         continuous_update=True, readout_format=readout_format, style=style_,
                         layout=W.Layout(width=f"{width}px"))


def _dropdown(options, value, description):
    return W.Dropdown(options=options, value=value, description=description,
                      style={"description_width": _LABEL_WIDTH}, layout=W.Layout(width="380px"))


_T_STEPS = 100


def _t_controls(t, interval=60, steps=_T_STEPS):
    """A t slider in [0, 1] and a Play control (0..steps) linked to it by :func:`_sync_t`."""
    # beside the 200 px Play control with a 12 px gap: 566 px in all
    slider = _slider("t", t, 0.0, 1.0, step=1.0 / steps, readout_format=".2f", width=354)
    play = W.Play(value=int(round(t * steps)), min=0, max=steps, step=1,
                  interval=interval, description="play", layout=W.Layout(width="200px",
                                                                         flex="0 0 auto"))
    play._rotlab_steps = steps
    return slider, play


def _sync_t(w, name, change):
    """Keep ``t = play / steps`` both ways (runs inside ``Explorer.hold``)."""
    steps = getattr(w.controls["play"], "_rotlab_steps", _T_STEPS)
    if name == "play":
        w.controls["t"].value = change["new"] / steps
    elif name == "t":
        w.controls["play"].value = int(round(change["new"] * steps))


#: A view from nearer the (1, 1, 1) direction, so that arcs about tilted axes are not
#: seen edge-on.
_TILTED_VIEW = (26.0, -36.0)


def _stage(renderer, ncols=1, *, dpi=DEFAULT_DPI, grab=False, **kwargs):
    """``scene.stage`` with the hint at the foot of the view; ``grab``: True (the object can
    be grabbed) or what can be ("a faint keyframe")."""
    hint = "drag: turn the view · wheel: zoom"
    if grab:
        what = "the object" if grab is True else grab
        hint = f"drag {what}: turn it · drag elsewhere: turn the view · wheel: zoom"
    return scene.stage(renderer, ncols, dpi=dpi, hint=hint, **kwargs)


def _html_value(label, text):
    return f"<div style='font-size:13px; margin-top:4px'>{label}</div>" + _pre(text)


def _quiet(fn, *args):
    """Call a rotlab conversion with its gimbal-lock warning silenced."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rotlab.GimbalLockWarning)
        return fn(*args)


def _wrap180(deg):
    return (float(deg) + 180.0) % 360.0 - 180.0


def _set_values(w, values):
    """Set several controls (inside a hold: one redraw)."""
    for key, v in values.items():
        c = w.controls[key]
        c.value = float(np.clip(v, c.min, c.max))


# --------------------------------------------------------------------------- basic rotations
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
                    hint="pick an axis, drag the angle (or the airplane)",
                    stage=st, controls=controls, displays=displays, update=update,
                    on_grab={"airplane": on_grab},
                    handles={"airplane": airplane, "frame": frame, "world": world,
                             "axis": arc})


# sin and cos of a basic rotation's angle: R[_OFF] = sin, R[_DIAG] = cos
_OFF = {"x": (2, 1), "y": (0, 2), "z": (1, 0)}
_DIAG = {"x": (1, 1), "y": (2, 2), "z": (0, 0)}


def _angle_after_twist(a, R0, w, u):
    """The angle (degrees, wrapped to (-180, 180]) of a basic rotation about axis ``a`` after a
    drag: the angle of ``R0`` about ``a`` plus the twist about ``a`` of the drag quaternion
    (w, u) (swing-twist decomposition: only that part of the drag turns about the axis)."""
    n = np.eye(3)["xyz".index(a)]
    twist = 2.0 * np.degrees(np.arctan2(u @ n, w))
    phi0 = np.degrees(np.arctan2(R0[_OFF[a]], R0[_DIAG[a]]))
    return _wrap180(phi0 + twist)


# --------------------------------------------------------------------------- Euler angles
def _seq_label(s):
    kind = "proper Euler" if s[0].lower() == s[2].lower() else "Tait-Bryan"
    mode = "intrinsic" if s.isupper() else "extrinsic"
    return f"{s}  ({kind}, {mode})"


def _euler_formula(seq):
    """``R = Rx(α) Ry(β) Rz(γ)`` for intrinsic XYZ, ``R = Rz(γ) Ry(β) Rx(α)`` for xyz."""
    names = ("α", "β", "γ")
    parts = [f"R{c.lower()}({n})" for c, n in zip(seq, names)]
    return "R = " + " ".join(parts if seq.isupper() else parts[::-1])


def _lock_state(seq, middle_deg, near=10.0, tol=0.5):
    """'on' within ``tol`` degrees of the lock value, 'near' within ``near``, else 'off'."""
    if seq[0].lower() == seq[2].lower():     # proper Euler: locks at 0 and 180
        dist = abs(np.degrees(np.arcsin(abs(np.sin(np.radians(middle_deg))))))
    else:                                    # Tait-Bryan: locks at +-90
        dist = abs(np.degrees(np.arcsin(abs(np.cos(np.radians(middle_deg))))))
    return "on" if dist <= tol else ("near" if dist <= near else "off")


_LOCK_HEIGHT = "54px"


def _lock_html(state, seq, name, value):
    lock = "0° or 180°" if seq[0].lower() == seq[2].lower() else "±90°"
    if state == "on":
        style_, text = ("background:#c0392b; color:white",
                        f"GIMBAL LOCK: {name} = {_deg(value)}. The outer and inner rings now "
                        "turn about the same axis; one degree of freedom is lost.")
    elif state == "near":
        style_, text = ("background:#f9e79f; color:#4d3b00",
                        f"close to gimbal lock ({name} = {_deg(value)}, locks at {lock})")
    else:
        style_, text = ("background:#eaecee; color:#555",
                        f"no gimbal lock ({name} locks at {lock})")
    return (f"<div style='{style_}; padding:3px 8px; border-radius:4px; font-size:13px; "
            f"margin:4px 0; width:540px; box-sizing:border-box'>&#9679; "
            f"{_html.escape(text)}</div>")


def _recovered(fn, *args):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = fn(*args)
    locked = any(issubclass(c.category, rotlab.GimbalLockWarning) for c in caught)
    return out, locked


def _ring_rows(seq, colors, primes=True):
    names = ("α", "β", "γ")
    pr = ("", "′", "″") if (seq.isupper() and primes) else ("", "", "")
    order = [0, 1, 2] if seq.isupper() else [2, 1, 0]
    return [(f"{('outer', 'middle', 'inner')[i]} ring: {names[k]} about {seq[k]}{pr[k]}",
             colors[i]) for i, k in enumerate(order)]


def euler_explorer(seq="XYZ", angles=(30.0, 20.0, 10.0), *, renderer="three",
                   dpi=DEFAULT_DPI):
    """Euler angles with a three-ring gimbal: 12 sequences, intrinsic or extrinsic.

    Parameters
    ----------
    seq : str, optional
        Initial sequence (upper case intrinsic, lower case extrinsic), one of
        :data:`SEQUENCES`.
    angles : (float, float, float), optional
        Initial angles in degrees, in the order of ``seq``.
    renderer : {"three", "matplotlib"}, optional
    dpi : float, optional

    Returns
    -------
    Explorer
        ``controls``: ``"sequence"`` (Dropdown of the 24 sequences), ``"convention"``
        (ToggleButtons intrinsic/extrinsic, kept in step with the case of the sequence),
        ``"alpha"``, ``"beta"``, ``"gamma"`` (degrees).
        ``R`` = ``rotlab.euler_to_matrix(angles, seq, degrees=True)``; ``q`` =
        ``rotlab.Quaternion.from_matrix(R)``; ``seq``; ``angles``;
        ``gimbal_lock`` (bool) and ``lock_state`` ("off", "near", "on");
        ``recovered``: ``rotlab.matrix_to_euler(R, seq, degrees=True)``.
        ``displays``: ``"lock"`` (the gimbal-lock indicator), ``"matrix"``,
        ``"quaternion"``, ``"recovered"``. ``handles``: ``"gimbal"``, ``"airplane"``.
        ``grab_targets``: ``"airplane"``; grabbing it turns it; the angles are
        ``matrix_to_euler`` of the new pose.

    Examples
    --------
    >>> from rotlab.widgets import euler_explorer
    >>> w = euler_explorer("ZYX")
    >>> w.controls["beta"].value = 90
    >>> w.gimbal_lock, "GIMBAL LOCK" in w.displays["lock"].value
    (True, True)
    >>> w.controls["convention"].value = "extrinsic"
    >>> w.controls["sequence"].value
    'zyx'
    """
    if seq not in SEQUENCES:
        raise ValueError(f"seq: expected one of {', '.join(SEQUENCES)}, got {seq!r}")
    st = _stage(renderer, dpi=dpi, grab=True)
    P = st.panels[0]
    gimbal = P.gimbal(np.radians(angles), seq)
    airplane = P.airplane(gimbal.frames[2], scale=0.52, grab=True)
    controls = {
        "sequence": _dropdown([(_seq_label(s), s) for s in SEQUENCES], seq, "sequence"),
        "convention": W.ToggleButtons(options=["intrinsic", "extrinsic"],
                                      value="intrinsic" if seq.isupper() else "extrinsic",
                                      description="axes",
                                      tooltips=["rotate about the turned axes (upper case)",
                                                "rotate about the fixed axes (lower case)"],
                                      style={"description_width": _LABEL_WIDTH,
                                             "button_width": "88px"}),
        "alpha": _slider("α", angles[0], -180, 180),
        "beta": _slider("β", angles[1], -180, 180),
        "gamma": _slider("γ", angles[2], -180, 180),
    }
    displays = {"lock": W.HTML(), "matrix": W.HTML(), "quaternion": W.HTML(),
                "recovered": W.HTML()}
    names = ("α", "β", "γ")

    def update(w):
        s = w.controls["sequence"].value
        ang = np.array([w.controls[k].value for k in ("alpha", "beta", "gamma")])
        R = rotlab.euler_to_matrix(ang, s, degrees=True)
        w.R, w.seq, w.angles = R, s, ang
        w.q = rotlab.Quaternion.from_matrix(R)
        gimbal.update(np.radians(ang), s)
        airplane.update(R)
        primes = ("", "′", "″") if s.isupper() else ("", "", "")
        for i, key in enumerate(("alpha", "beta", "gamma")):
            c = s[i]
            w.controls[key].description = f"{names[i]} about {c}{primes[i]}"
            w.controls[key].style.handle_color = style.AXIS_COLORS[c.lower()]
        P.legend(_ring_rows(s, gimbal.colors))
        w.lock_state = _lock_state(s, ang[1])
        w.gimbal_lock = w.lock_state == "on"
        w.displays["lock"].value = _lock_html(w.lock_state, s, "β", ang[1])
        w.matrix_display.value = _html_value(
            f"{_euler_formula(s)}, {'intrinsic' if s.isupper() else 'extrinsic'} {s}",
            format_matrix(R))
        w.quaternion_display.value = _html_value("q = Quaternion.from_matrix(R)",
                                                 format_quaternion(w.q))
        rec, locked = _recovered(rotlab.matrix_to_euler, R, s, True)
        w.recovered = rec
        note = "  (gimbal lock: γ set to 0)" if locked else ""
        w.displays["recovered"].value = _html_value(
            f"matrix_to_euler(R, '{s}') in degrees", format_vector(rec, 1) + note)

    def on_grab(w, dq, start):
        R = dq.to_matrix() @ start["R"]
        ang = _quiet(rotlab.matrix_to_euler, R, w.controls["sequence"].value, True)
        _set_values(w, dict(zip(("alpha", "beta", "gamma"), ang)))

    return Explorer(name="euler_explorer", title="Euler angles and gimbal lock",
                    hint="drag β to ±90° (Tait-Bryan) or 0° (proper Euler) and watch two rings "
                         "align; or grab the airplane", stage=st, controls=controls,
                    displays=displays, update=update, on_grab={"airplane": on_grab},
                    handles={"gimbal": gimbal, "airplane": airplane},
                    sync=_sync_case, fixed_height={"lock": _LOCK_HEIGHT},
                    control_rows=[[controls["sequence"]], [controls["convention"]],
                                  [controls["alpha"]], [controls["beta"]],
                                  [controls["gamma"]]])


def _sync_case(w, name, change):
    """Keep the case of the sequence and the intrinsic/extrinsic toggle in step."""
    seqw, conv = w.controls["sequence"], w.controls["convention"]
    if name == "sequence":
        want = "intrinsic" if change["new"].isupper() else "extrinsic"
        if conv.value != want:
            conv.value = want
    elif name == "convention":
        s = seqw.value
        want = s.upper() if change["new"] == "intrinsic" else s.lower()
        if s != want:
            seqw.value = want


# --------------------------------------------------------------------------- camera
def _lens_view(h, p, r, up="z", *, turn=35.0):
    """A home view point (elevation, azimuth) in degrees from which the camera's lens shows.

    The camera at ``camera_matrix(h, p, r)`` looks along ``d = -R[:, 2]``; the view point is
    ``turn`` degrees around the screen-up axis from ``d`` (the lens and the body's side in
    sight), its elevation half of ``d``'s, within -20..30 degrees (the rings and the
    frustum read, and the view stays near the course's usual one). For ``up="y"`` the
    angles are about y, as the scene's home view reads them.
    """
    d = -rotlab.camera_matrix(h, p, r, degrees=True)[:, 2]
    if up == "y":
        horiz, vert = (d[2], d[0]), d[1]           # azimuth measured from +z towards +x
    else:
        horiz, vert = (d[0], d[1]), d[2]           # azimuth measured from +x towards +y
    elev = float(np.clip(0.5 * np.degrees(np.arcsin(np.clip(vert, -1, 1))), -20.0, 30.0))
    if np.hypot(*horiz) < 1e-6:
        return (elev, plot.DEFAULT_VIEW[1])
    azim = float(np.degrees(np.arctan2(horiz[1], horiz[0])) + turn)
    return (round(elev, 1), round((azim + 180.0) % 360.0 - 180.0, 1))


def camera_explorer(h=-50.0, p=20.0, r=0.0, *, up="z", renderer="three", dpi=DEFAULT_DPI):
    """The lecture's camera: head h about y, pitch p about x, roll r about z (eq. 7).

    ``E(h, p, r) = Rz(r) Rx(p) Ry(h)`` (extrinsic "yxz"); the camera looks along -z (its
    view frustum) with +y up. The gimbal shows where pitch = ±90° locks head and roll
    together, and the angles recovered by eqs. 8-10 (``rotlab.camera_angles``) are shown
    beside the matrix.

    Parameters
    ----------
    h, p, r : float, optional
        Degrees.
    up : {"z", "y"}, optional
        Which world axis is up on the screen: the course's z, or y as in the camera's
        own convention (three.js renderer).

    Returns
    -------
    Explorer
        ``controls``: ``"h"``, ``"p"``, ``"r"`` (degrees). ``R`` =
        ``rotlab.camera_matrix(h, p, r, degrees=True)``; ``recovered`` =
        ``rotlab.camera_angles(R, degrees=True)``; ``gimbal_lock``, ``lock_state``.
        ``handles``: ``"camera"``, ``"gimbal"``, ``"view"`` (the viewing direction arrow).
        ``grab_targets``: ``"camera"``; grabbing it turns it; h, p, r are ``camera_angles``
        of the new pose.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import camera_explorer
    >>> w = camera_explorer()
    >>> w.controls["p"].value = -90
    >>> w.gimbal_lock, np.allclose(w.R, rotlab.camera_matrix(-50, -90, 0, degrees=True))
    (True, True)
    """
    # the live scene's home view shows the lens side; the matplotlib fallback keeps the
    # course's usual view (its axes panes read poorly from below)
    view = _lens_view(h, p, r, up) if renderer == "three" else plot.DEFAULT_VIEW
    st = _stage(renderer, dpi=dpi, grab=True, up=up, view=view)
    P = st.panels[0]
    gimbal = P.gimbal(np.radians([h, p, r]), "yxz")
    cam = P.camera(scale=0.5, grab=True)
    view = P.arrow((0, 0, 0), (0, 0, -1), color=style.VIEW_COLOR, width=2.0, head=0.1)
    view_text = P.text((0, 0, -1.3), "view", color=style.VIEW_COLOR)
    controls = {
        "h": _slider("head h (y)", h, -180, 180, color=style.AXIS_COLORS["y"]),
        "p": _slider("pitch p (x)", p, -180, 180, color=style.AXIS_COLORS["x"]),
        "r": _slider("roll r (z)", r, -180, 180, color=style.AXIS_COLORS["z"]),
    }
    displays = {"lock": W.HTML(), "matrix": W.HTML(), "quaternion": W.HTML(),
                "recovered": W.HTML()}
    names = {"h": "head h about y", "p": "pitch p about x", "r": "roll r about z"}

    def update(w):
        hh, pp, rr = (w.controls[k].value for k in "hpr")
        R = rotlab.camera_matrix(hh, pp, rr, degrees=True)
        w.R = R
        w.q = rotlab.Quaternion.from_matrix(R)
        gimbal.update(np.radians([hh, pp, rr]), "yxz")
        cam.update(R)
        d = -R[:, 2]
        view.update(0.42 * d, 1.25 * d)
        if isinstance(P, scene.MatplotlibPanel):
            ha, va = plot._away_alignment(P.ax, d)
            view_text.inner.set_horizontalalignment(ha)
            view_text.inner.set_verticalalignment(va)
        view_text.update(1.38 * d)
        P.legend([(f"{('outer', 'middle', 'inner')[i]} ring: {names[k]}", c)
                  for i, (k, c) in enumerate(zip("rph", gimbal.colors))])
        w.lock_state = _lock_state("yxz", pp)
        w.gimbal_lock = w.lock_state == "on"
        w.displays["lock"].value = _lock_html(w.lock_state, "yxz", "p", pp)
        w.matrix_display.value = _html_value("E(h, p, r) = Rz(r) Rx(p) Ry(h)", format_matrix(R))
        w.quaternion_display.value = _html_value("q = Quaternion.from_matrix(E)",
                                                 format_quaternion(w.q))
        rec, locked = _recovered(rotlab.camera_angles, R, True)
        w.recovered = rec
        note = "  (gimbal lock: r set to 0)" if locked else ""
        w.displays["recovered"].value = _html_value(
            "eqs. 8-10: (h, p, r) = camera_angles(E), degrees", format_vector(rec, 1) + note)

    def on_grab(w, dq, start):
        R = dq.to_matrix() @ start["R"]
        _set_values(w, dict(zip("hpr", _quiet(rotlab.camera_angles, R, True))))

    return Explorer(name="camera_explorer", title="Camera head / pitch / roll (eq. 7)",
                    hint="drag the pitch to ±90° and head and roll turn about the same axis",
                    stage=st, controls=controls, displays=displays, update=update,
                    on_grab={"camera": on_grab}, fixed_height={"lock": _LOCK_HEIGHT},
                    handles={"camera": cam, "gimbal": gimbal, "view": view})


# --------------------------------------------------------------------------- axis-angle
def _axis_sliders(axis):
    a = np.asarray(axis, dtype=float)
    if a.shape != (3,):
        raise ValueError(f"axis: expected three components (x, y, z), got {axis!r}")
    big = np.max(np.abs(a))
    if big > 1.0:                          # the same direction, within the sliders' -1..1
        a = a / big
    return {c: _slider(f"axis {c}", float(v), -1.0, 1.0, step=0.01, readout_format=".2f",
                       color=style.AXIS_COLORS[c]) for c, v in zip("xyz", a)}


def _read_axis(w):
    v = np.array([w.controls[c].value for c in "xyz"], dtype=float)
    if np.linalg.norm(v) < 1e-12:
        raise ValueError("The rotation axis must not be zero: move one of the axis sliders.")
    return v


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


# --------------------------------------------------------------------------- quaternion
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


# --------------------------------------------------------------------------- slerp
def _default_keys():
    q1 = rotlab.Quaternion.from_euler([-20.0, 10.0, 0.0], "ZYX", degrees=True)
    # 250 degrees about a tilted axis: stored with w < 0, so q1 . q2 < 0 and the
    # "shortest" switch makes a visible difference (110 degrees one way, 250 the other).
    q2 = q1 * rotlab.Quaternion.from_axis_angle([0.3, -0.4, 1.0], 250.0, degrees=True)
    return q1, q2


def _as_unit_quaternion(q, name):
    arr = q.array if isinstance(q, rotlab.Quaternion) else np.asarray(q, dtype=float)
    if arr.shape != (4,):
        raise ValueError(f"{name}: expected one quaternion (w, x, y, z), got shape {arr.shape}")
    return rotlab.Quaternion(arr).normalized()


#: The slerp explorer's key names "q1", "q2": their colour, and how far out along the ghost's
#: nose (x') they sit (the ghost's nose tip is at 0.5).
_KEY_COLOR = "#566573"
_KEY_LABEL = 0.64


def slerp_explorer(q1=None, q2=None, t=0.35, *, shortest=True, renderer="three",
                   dpi=DEFAULT_DPI):
    """Slerp between two orientations (eq. 40), with the paths of the axes on the sphere.

    Parameters
    ----------
    q1, q2 : rotlab.Quaternion, optional
        Keyframes; by default two orientations 250° (or, the short way, 110°) apart.
    t : float, optional
        Initial interpolation parameter in [0, 1].
    shortest : bool, optional
        Initial state of the "shortest path" checkbox (``slerp(..., shortest=...)``).

    Returns
    -------
    Explorer
        ``controls``: ``"t"`` (FloatSlider), ``"play"`` (ipywidgets.Play, linked to t:
        ``t = play / 100``), ``"shortest"`` (Checkbox). ``q`` = ``rotlab.slerp(q1, q2, t,
        shortest)``, ``R`` = ``q.to_matrix()``, ``q1``, ``q2`` (the keys, as grabbed).
        ``displays``: ``"quaternion"``, ``"keys"`` (q1, q2, q1·q2), ``"matrix"``,
        ``"angle"``.
        ``handles``: ``"airplane"``, ``"frame"``, ``"ghost1"``, ``"ghost2"`` (the keys),
        ``"key names"`` (the labels q1, q2 at the ghosts' noses), ``"paths"`` (x, y, z
        tips for all t), ``"dots"`` (the tips now), ``"axis"``.
        ``grab_targets``: ``"ghost1"``, ``"ghost2"``: dragging a faint keyframe airplane
        turns that key, ``q1`` becomes ``dq * q1`` (world frame, ``dq`` the drag since it
        began), and the paths, the axis, the airplane at t and the numbers follow.

    Examples
    --------
    >>> import rotlab
    >>> from rotlab.widgets import slerp_explorer
    >>> w = slerp_explorer()
    >>> w.controls["play"].value = 50          # the Play control drives t
    >>> w.controls["t"].value
    0.5
    >>> w.q.same_rotation(rotlab.slerp(w.q1, w.q2, 0.5))
    True
    >>> dq = rotlab.Quaternion.from_axis_angle([0, 0, 1], 30, degrees=True)
    >>> q2 = w.q2
    >>> w.grab(dq, target="ghost2")            # what dragging the second ghost does
    >>> w.q2.same_rotation(dq * q2), w.q.same_rotation(rotlab.slerp(w.q1, dq * q2, 0.5))
    (True, True)
    """
    if q1 is None or q2 is None:
        d1, d2 = _default_keys()
        q1 = d1 if q1 is None else q1
        q2 = d2 if q2 is None else q2
    keys = {"q1": _as_unit_quaternion(q1, "q1"), "q2": _as_unit_quaternion(q2, "q2")}
    q1, q2 = keys["q1"], keys["q2"]
    st = _stage(renderer, 2, dpi=dpi, grab="a faint keyframe",
                titles=["orientation at t", "tips of x′, y′, z′ on the unit sphere"])
    P, S = st.panels
    world = P.frame(world=True, length=1.1)
    # the two keyframes as small, faint ghosts, so that the current airplane reads clearly
    ghost1 = P.airplane(q1.to_matrix(), scale=0.5, alpha=_GHOST_ALPHA, grab=True)
    ghost2 = P.airplane(q2.to_matrix(), scale=0.5, alpha=_GHOST_ALPHA, grab=True)
    # their names just past their noses: where to grab them, in the faint crowd
    names = [P.text(_KEY_LABEL * q.to_matrix()[:, 0], k, color=_KEY_COLOR, size=0.14)
             for k, q in keys.items()]
    airplane = P.airplane(scale=0.7)
    frame = P.frame(labels=("x'", "y'", "z'"), length=0.95)
    S.unit_sphere()
    S.frame(world=True, length=1.0)
    paths = [S.path(np.zeros((2, 3)), color=style.AXIS_COLORS[c], width=2.0, alpha=0.75)
             for c in "xyz"]
    dots = [S.points(np.zeros((1, 3)), color=style.AXIS_COLORS[c], size=0.055) for c in "xyz"]
    axis_line = S.path(np.zeros((2, 3)), color=style.AXIS_COLOR, width=1.8, dashed=True)
    tslider, play = _t_controls(t)
    controls = {"t": tslider, "play": play,
                "shortest": W.Checkbox(value=shortest, description="shortest path "
                                       "(use −q2 if q1·q2 < 0)", indent=False)}
    displays = {"quaternion": W.HTML(), "keys": W.HTML(), "matrix": W.HTML(),
                "angle": W.HTML()}
    ts = np.linspace(0.0, 1.0, 61)
    state = {}

    def update(w):
        tt = w.controls["t"].value
        sh = w.controls["shortest"].value
        q1, q2 = keys["q1"], keys["q2"]
        key = (sh, *q1.array, *q2.array)
        if state.get("key") != key:        # the paths change only with the keys or the switch
            for ghost, name, q in zip((ghost1, ghost2), names, (q1, q2)):
                Rk = q.to_matrix()
                ghost.update(Rk)
                name.update(_KEY_LABEL * Rk[:, 0])
            Rs = rotlab.slerp(q1, q2, ts, shortest=sh).to_matrix()
            for i in range(3):
                paths[i].update(Rs[:, :, i])
            end = -q2 if (sh and q1.dot(q2) < 0) else q2
            rel = (q1.conj() * end).array
            vnorm = np.linalg.norm(rel[1:])
            theta = 2.0 * np.arctan2(vnorm, rel[0])        # in [0, 2 pi]: may be the long way
            axis_w = q1.rotate(rel[1:] / vnorm) if vnorm > 1e-12 else np.array([0.0, 0, 1])
            axis_line.update(np.stack([-1.2 * axis_w, 1.2 * axis_w]))
            state.update(key=key, theta=theta)
        q = rotlab.slerp(q1, q2, tt, shortest=sh)
        R = q.to_matrix()
        w.q, w.R, w.q1, w.q2 = q, R, q1, q2
        airplane.update(R)
        frame.update(R)
        for i in range(3):
            dots[i].update(R[:, i][None])
        theta = state["theta"]
        w.quaternion_display.value = _html_value(
            "q(t) = slerp(q1, q2, t) = q1 (q1⁻¹ q2)ᵗ",
            f"{format_quaternion(q)}\n|q(t)| = {format_number(q.norm())}")
        w.displays["keys"].value = _html_value(
            "keyframes, (w, x, y, z)" + (": grab a faint airplane to turn it"
                                         if st.scene is not None else ""),
            f"q1 = {format_vector(q1.array)}\nq2 = {format_vector(q2.array)}\n"
            f"q1·q2 = {format_number(q1.dot(q2))}")
        w.matrix_display.value = _html_value("R(t)", format_matrix(R))
        w.displays["angle"].value = _html_value(
            "turned so far / total (constant speed)",
            f"{_deg(np.degrees(tt * theta))} / {_deg(np.degrees(theta))}")

    return Explorer(name="slerp_explorer", title="Slerp: constant speed along the great circle",
                    hint="press play; untick 'shortest' to go the long way round"
                         + ("; grab a faint keyframe airplane to turn it"
                            if st.scene is not None else ""),
                    stage=st, controls=controls, displays=displays, update=update,
                    sync=_sync_t, control_rows=[[play, tslider], [controls["shortest"]]],
                    on_grab=_key_grabs(keys, {"ghost1": "q1", "ghost2": "q2"}),
                    handles={"airplane": airplane, "frame": frame, "ghost1": ghost1,
                             "ghost2": ghost2, "key names": names, "paths": paths,
                             "dots": dots, "axis": axis_line, "world": world})


# --------------------------------------------------------------------------- comparison
_PRESETS = {
    "quarter turn about z": (np.eye(3), "z90"),
    "large turn": (np.eye(3), "large"),
    "half turn about z": (np.eye(3), "z180"),
    "tumble": ("tumble1", "tumble2"),
}


def _preset_matrices(name):
    if name not in _PRESETS:
        raise ValueError(f"preset: expected one of {', '.join(_PRESETS)}, got {name!r}")
    out = []
    for spec in _PRESETS[name]:
        if isinstance(spec, np.ndarray):
            out.append(spec)
        elif spec == "z90":
            out.append(rotlab.rz(90, degrees=True))
        elif spec == "z180":
            out.append(rotlab.rz(180, degrees=True))
        elif spec == "large":
            out.append(rotlab.axis_angle_to_matrix([1.0, 1.0, 0.3], 150, degrees=True))
        elif spec == "tumble1":
            out.append(rotlab.euler_to_matrix([30, 0, 20], "ZYX", degrees=True))
        else:
            out.append(rotlab.euler_to_matrix([150, -50, 140], "ZYX", degrees=True))
    return out


#: The interpolation explorer's "keyframes" choice once a key was grabbed (the keys as turned).
_GRABBED = "grabbed keys"

# the methods of the interpolation explorer, keyed as in ``matrices``, with their style key
_METHODS = {"matrix lerp": "lerp", "slerp": "slerp", "euler lerp": "euler"}


def interpolation_explorer(preset="large turn", t=0.5, *, seq="XYZ", renderer="three",
                           dpi=DEFAULT_DPI):
    """Matrix lerp, slerp and Euler-angle lerp between the same two keyframes, side by side.

    The matrix lerp ``(1-t) R1 + t R2`` (eq. 39) shrinks and shears the airplane; the
    Euler lerp stays a rotation but takes a detour; slerp turns about one axis at constant
    speed. Each panel draws the path of the nose tip for all t. Panels and colours follow
    :data:`rotlab.style.METHOD_ORDER` and :data:`rotlab.style.METHOD_COLORS`.

    Parameters
    ----------
    preset : {"quarter turn about z", "large turn", "half turn about z", "tumble"}
        The two keyframes.
    t : float, optional
    seq : str, optional
        Euler sequence used for the Euler-angle interpolation (one of :data:`SEQUENCES`).

    Returns
    -------
    Explorer
        ``controls``: ``"t"``, ``"play"`` (linked to t), ``"preset"`` (the presets, and
        ``"grabbed keys"``, which it shows once a key was grabbed), ``"seq"``.
        ``matrices``: dict ``"matrix lerp"``, ``"slerp"``, ``"euler lerp"`` -> 3x3 at t
        (``rotlab.matrix_lerp``, ``rotlab.slerp``, ``rotlab.euler_lerp``); ``R1``, ``R2``
        (the keys). ``displays``: one per method with the matrix, its determinant and
        ``|MᵀM - I|``; ``matrix_display`` is the slerp one. ``handles``: per method
        ``"<method>"`` (airplane), ``"<method> path"`` and ``"<method> dot"``; ``"ghost1"``,
        ``"ghost2"`` (the two keys, one faint airplane per panel).
        ``grab_targets``: ``"ghost1"``, ``"ghost2"``: dragging a key's faint airplane in
        any panel turns that key, ``R1`` becomes ``dq.to_matrix() @ R1`` (world frame),
        in all three panels, with their paths and numbers; choosing a preset again
        brings its keys back.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import interpolation_explorer
    >>> w = interpolation_explorer("half turn about z")
    >>> w.controls["t"].value = 0.5
    >>> np.allclose(w.matrices["matrix lerp"], np.diag([0, 0, 1]))   # collapsed
    True
    >>> dq = rotlab.Quaternion.from_axis_angle([1, 0, 0], 40, degrees=True)
    >>> w.grab(dq, target="ghost1")            # what dragging the first key's ghost does
    >>> np.allclose(w.R1, rotlab.rx(40, degrees=True)), w.controls["preset"].value
    (True, 'grabbed keys')
    """
    if seq not in SEQUENCES:
        raise ValueError(f"seq: expected one of {', '.join(SEQUENCES)}, got {seq!r}")
    if preset not in _PRESETS:
        raise ValueError(f"preset: expected one of {', '.join(map(repr, _PRESETS))}, "
                         f"got {preset!r}")
    methods = sorted(_METHODS, key=lambda m: style.METHOD_ORDER.index(_METHODS[m]))
    colors = {m: style.METHOD_COLORS[_METHODS[m]] for m in methods}
    titles = {"matrix lerp": "matrix lerp (eq. 39)", "slerp": "slerp (eq. 40)",
              "euler lerp": "Euler lerp"}
    st = _stage(renderer, 3, dpi=dpi, figsize=(10.5, 3.9), titles=[titles[m] for m in methods],
                grab="a faint keyframe")
    handles, ghosts = {}, {}
    panel = dict(zip(methods, st.panels))
    for m in methods:
        P = panel[m]
        P.title(titles[m], colors[m])          # the colour of the method's path
        P.unit_sphere(meridians=8, parallels=5)
        ghosts[m] = (P.airplane(scale=0.7, alpha=_GHOST_ALPHA, grab=True),
                     P.airplane(scale=0.7, alpha=_GHOST_ALPHA, grab=True))
        handles[m] = P.airplane(scale=0.7)
        handles[m + " path"] = P.path(np.zeros((2, 3)), color=colors[m], width=2.2)
        handles[m + " dot"] = P.points(np.zeros((1, 3)), color=colors[m], size=0.05)
    handles["ghost1"] = [ghosts[m][0] for m in methods]
    handles["ghost2"] = [ghosts[m][1] for m in methods]
    tslider, play = _t_controls(t)
    controls = {"t": tslider, "play": play,
                "preset": _dropdown(list(_PRESETS) + [_GRABBED], preset, "keyframes"),
                "seq": _dropdown([(_seq_label(s), s) for s in SEQUENCES], seq, "Euler seq.")}
    displays = {m: W.HTML() for m in methods}
    displays["matrix"] = displays["slerp"]
    ts = np.linspace(0.0, 1.0, 41)
    state = {}
    keys = {}          # "R1", "R2" and the preset they came from

    def interpolate(R1, R2, s, tt):
        q1 = rotlab.Quaternion.from_matrix(R1)
        q2 = rotlab.Quaternion.from_matrix(R2)
        a1 = _quiet(rotlab.matrix_to_euler, R1, s)
        a2 = _quiet(rotlab.matrix_to_euler, R2, s)
        return {"slerp": rotlab.slerp(q1, q2, tt).to_matrix(),
                "matrix lerp": rotlab.matrix_lerp(R1, R2, tt),
                "euler lerp": rotlab.euler_lerp(a1, a2, tt, s)}

    def update(w):
        name, s, tt = w.controls["preset"].value, w.controls["seq"].value, w.controls["t"].value
        if name != _GRABBED and keys.get("preset") != name:
            keys["R1"], keys["R2"] = _preset_matrices(name)
            keys["preset"] = name
        R1, R2 = keys["R1"], keys["R2"]
        w.R1, w.R2 = R1, R2
        key = (s, R1.tobytes(), R2.tobytes())
        if state.get("key") != key:
            full = interpolate(R1, R2, s, ts)
            for m in methods:
                ghosts[m][0].update(R1)
                ghosts[m][1].update(R2)
                handles[m + " path"].update(full[m][:, :, 0])
            panel["euler lerp"].title(f"Euler lerp ({s})", colors["euler lerp"])
            state["key"] = key
        now = interpolate(R1, R2, s, tt)
        w.matrices = now
        w.R = now["slerp"]
        for m in methods:
            M = now[m]
            handles[m].update(M)
            handles[m + " dot"].update(M[:, 0][None])
            err = np.linalg.norm(M.T @ M - np.eye(3))
            label = {"slerp": "slerp", "matrix lerp": "matrix lerp (1-t) R1 + t R2",
                     "euler lerp": f"Euler lerp ({s})"}[m]
            w.displays[m].value = _html_value(
                f"<span style='color:{colors[m]}'>&#9632;</span> {label}",
                f"{format_matrix(M)}\ndet = {format_number(np.linalg.det(M))}"
                f"\n|MᵀM − I| = {format_number(err)}")

    def grabbed(w):
        keys["preset"] = None                       # choosing any preset brings its keys
        w.controls["preset"].value = _GRABBED       # inside the grab's hold: one redraw

    return Explorer(name="interpolation_explorer", title="Three ways to interpolate",
                    hint="drag t: only slerp keeps the airplane rigid and on the shortest path "
                         "(faint: the keyframes" + (", grab to turn" if st.scene is not None
                                                    else "") + "; line: the nose tip's path)",
                    stage=st, controls=controls, displays=displays, update=update,
                    sync=_sync_t, handles=handles,
                    on_grab=_key_grabs(keys, {"ghost1": "R1", "ghost2": "R2"}, then=grabbed),
                    control_rows=[[play, tslider], [controls["preset"]], [controls["seq"]]])


# --------------------------------------------------------------------------- notebook 1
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


# --------------------------------------------------------------------------- notebook 2
#: Colour of the left (+y) wing of the marked airplane (notebook 2).
MARK_COLOR = "#e377c2"


def marked_airplane_model():
    """The airplane of :func:`rotlab.plot.airplane_model` with its left (+y) wing pink.

    A mirror image then shows at a glance: the pink wing changes sides.

    Examples
    --------
    >>> from rotlab.widgets import marked_airplane_model, MARK_COLOR
    >>> faces, colors = marked_airplane_model()
    >>> colors.count(MARK_COLOR)
    1
    """
    faces, colors = plot.airplane_model()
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
    st = _stage(renderer, dpi=dpi, grab=True, zoom=0.95)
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
                    hint="drag the angle (or the airplane), then tick mirror: the pink wing "
                         "changes sides",
                    stage=st, controls=controls, displays=displays, update=update,
                    on_grab={"airplane": on_grab}, handles={"airplane": body, "frame": frame})

