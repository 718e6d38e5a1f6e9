"""The explorers' shared machinery: the :class:`Explorer` box, its controls, grabs and texts.

Every explorer of :mod:`rotlab.widgets` is a function in the module of its notebook
(``nb03_basic_rotations`` ... ``nb07_slerp``) that describes its 3D view through the panels
of a :func:`rotlab.scene.stage` (the same code for both renderers), builds its controls
with the helpers here (``_slider``, ``_dropdown``, ``_t_controls``, ...), and returns an
:class:`Explorer`: an ``ipywidgets.VBox`` with the title, the view, the controls and the
text displays, which redraws (once) whenever a control moves and turns a grabbed object
(``Explorer.grab``) by setting the controls.

What lives here, and nowhere else: the layout (widths, the label column), the redraw
cycle (:meth:`Explorer.redraw`, :meth:`Explorer.hold`, control syncing), grabbing
(:class:`_Grab`, :func:`_key_grabs`, :func:`_angle_after_twist`), the text formats
(:func:`format_matrix`, ...) and the helpers that more than one notebook's explorers share
(:data:`SEQUENCES`, :func:`_seq_label`, :func:`_axis_sliders`, :data:`_METHODS`). A helper
used by one notebook's explorers only lives in that notebook's module.

This module imports :mod:`rotlab`, :mod:`rotlab.scene` and ipywidgets; never a renderer
module or :mod:`rotlab.plot` directly.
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
from rotlab import scene, style

from .controls import ControlNames, Player

__all__ = [
    "Explorer",
    "SEQUENCES",
    "DEFAULT_DPI",
    "format_number",
    "format_vector",
    "format_matrix",
    "format_quaternion",
]

#: Image resolution of the explorers' matplotlib figures (``renderer="matplotlib"``).
DEFAULT_DPI = 80

_TB = tuple(s.upper() for s in rotlab.TAIT_BRYAN_SEQUENCES)
_CLASSIC = tuple(s.upper() for s in rotlab.CLASSIC_SEQUENCES)
#: All 24 Euler sequences: the 12 intrinsic (upper case) then the 12 extrinsic (lower case).
SEQUENCES = _TB + _CLASSIC + tuple(s.lower() for s in _TB + _CLASSIC)

# pre-wrap: a long line (a quaternion) wraps at a space where the output area is narrow
_PRE = ('<pre style="margin:0; padding:2px 0; font-size:13px; line-height:1.3; '
        'font-family:var(--jp-code-font-family, monospace); white-space:pre-wrap">{}</pre>')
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
        # rows wrap, and no control is wider than the output area (down to 320 px)
        rows = [W.HBox([_inline(c) for c in r],
                       layout=W.Layout(align_items="center", grid_gap="0 12px",
                                       flex_flow="row wrap", max_width="100%"))
                if len(r) > 1 else _inline(r[0]) for r in control_rows]
        ctrl_box = W.VBox(rows, layout=W.Layout(width="auto", max_width="100%",
                                                margin="6px 0 2px 0"))
        shown = []
        for key, d in self.displays.items():
            if all(d is not other for other in shown):
                if fixed_height and key in fixed_height:
                    # at least this high (the layout does not jump as the text changes),
                    # higher where a narrow output area wraps the text: nothing is cut
                    d.layout.min_height = fixed_height[key]
                if d.layout.max_width is None:
                    d.layout.max_width = "calc(100% - 4px)"   # inside, beside its margins
                shown.append(d)
        disp_box = W.HBox(shown, layout=W.Layout(flex_flow="row wrap", grid_gap="4px 24px",
                                                 align_items="flex-start",
                                                 max_width=f"{_CONTROL_WIDTH}px"))
        if self.scene is not None:
            self.scene.label = f"{title}: 3D view"
        # ControlNames: draws nothing; names the slider handles for screen readers
        super().__init__([head, stage.widget, ctrl_box, disp_box, self.message, ControlNames()],
                         **kwargs)
        # the narrow layout (ControlNames' CSS): control rows stack in a narrow output area
        self.add_class("rotlab-explorer")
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
        linked = [n for n, c in self.controls.items() if isinstance(c, (W.Play, Player))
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
        return W.HBox([label, control], layout=W.Layout(align_items="center",
                                                        flex_flow="row wrap"))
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
                         layout=W.Layout(width=f"{width}px", max_width="calc(100% - 4px)"))


def _dropdown(options, value, description):
    return W.Dropdown(options=options, value=value, description=description,
                      style={"description_width": _LABEL_WIDTH},
                      layout=W.Layout(width="380px", max_width="calc(100% - 4px)"))


_T_STEPS = 100


def _t_controls(t, interval=60, steps=_T_STEPS):
    """A t slider in [0, 1] and a Play control (0..steps) linked to it by :func:`_sync_t`."""
    # beside the Play control (about 200 px) with a 12 px gap: 566 px in all; they wrap
    slider = _slider("t", t, 0.0, 1.0, step=1.0 / steps, readout_format=".2f", width=354)
    play = Player(value=int(round(t * steps)), min=0, max=steps, step=1,
                  interval=interval, description="play t from 0 to 1",
                  layout=W.Layout(flex="0 1 auto"))
    play._rotlab_steps = steps
    return slider, play


def _sync_t(w, name, change):
    """Keep ``t = play / steps`` both ways (runs inside ``Explorer.hold``)."""
    steps = getattr(w.controls["play"], "_rotlab_steps", _T_STEPS)
    if name == "play":
        w.controls["t"].value = change["new"] / steps
    elif name == "t":
        w.controls["play"].value = int(round(change["new"] * steps))


def _stage(renderer, ncols=1, *, dpi=DEFAULT_DPI, grab=False, **kwargs):
    """``scene.stage`` with the hint at the foot of the view; ``grab``: True (the object can
    be grabbed) or what can be ("a faint keyframe")."""
    hint = scene.KEYS_HINT
    if grab:
        what = "the object" if grab is True else grab
        hint = (f"drag {what}, or press g then the arrow keys: turn it · drag elsewhere or "
                "arrow keys: turn the view · wheel or + / −: zoom · 0: reset view")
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


# --------------------------------------------------------------------------- shared by explorers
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


def _seq_label(s):
    kind = "proper Euler" if s[0].lower() == s[2].lower() else "Tait-Bryan"
    mode = "intrinsic" if s.isupper() else "extrinsic"
    return f"{s}  ({kind}, {mode})"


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


# the methods of the interpolation explorer, keyed as in ``matrices``, with their style key
_METHODS = {"matrix lerp": "lerp", "slerp": "slerp", "euler lerp": "euler"}
