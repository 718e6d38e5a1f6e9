"""Interactive explorers for the lecture: one ``*_explorer`` function per topic.

Each explorer returns an :class:`Explorer`, an ``ipywidgets.VBox`` holding a figure (an
``ipywidgets.Image`` with PNG bytes), the controls and text displays of the current matrix
or quaternion. It does not display itself: put it last in a notebook cell, or call
``IPython.display.display(w)``. Moving a control updates the figure and the text at once.

The figure is one matplotlib :class:`~matplotlib.figure.Figure` that is never rebuilt: the
artists are moved in place and :class:`rotlab.plot.LiveFigure` re-draws only them over a
cached background, so a redraw costs a fraction of a full canvas draw. No matplotlib
backend or Jupyter extension beyond ipywidgets is needed (JupyterLab 4, Notebook 7).

Sliders are in degrees, converted explicitly with ``degrees=True`` when calling rotlab.
Quaternions are shown in (w, x, y, z) order.

Public API
----------
Explorers (keyword arguments are the initial values; ``dpi`` sets the image resolution)
    ``basic_rotation_explorer(axis="z", angle=30.0, *, dpi=80)``;
    ``euler_explorer(seq="XYZ", angles=(30.0, 20.0, 10.0), *, dpi=80)``;
    ``camera_explorer(h=-50.0, p=20.0, r=0.0, *, dpi=80)``;
    ``axis_angle_explorer(axis=(1.0, 1.0, 1.0), angle=80.0, *, show_basis=False, dpi=80)``;
    ``quaternion_explorer(axis=(0.0, 0.0, 1.0), angle=90.0, *, vector=(0.0, 0.8, 0.5), dpi=80)``;
    ``slerp_explorer(q1=None, q2=None, t=0.35, *, shortest=True, dpi=80)``;
    ``interpolation_explorer(preset="large turn", t=0.5, *, seq="XYZ", dpi=80)``.
``Explorer`` attributes (for notebooks and tests)
    ``controls`` (dict name -> widget), ``image`` (``ipywidgets.Image``), ``figure``,
    ``live`` (:class:`rotlab.plot.LiveFigure`), ``handles`` (dict of plot handles),
    ``displays`` (dict name -> ``ipywidgets.HTML``), ``matrix_display``,
    ``quaternion_display`` (or None), ``redraw_count``, ``redraw()``, ``hold()``, ``text()``,
    plus the current values an explorer computes (``R``, ``q``, ``gimbal_lock``, ...,
    documented per explorer).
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
import warnings

import ipywidgets as W
import numpy as np

import rotlab
from rotlab import plot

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
]

#: Image resolution of the explorers (dots per inch of their matplotlib figures).
DEFAULT_DPI = 80

_TB = tuple(s.upper() for s in rotlab.TAIT_BRYAN_SEQUENCES)
_CLASSIC = tuple(s.upper() for s in rotlab.CLASSIC_SEQUENCES)
#: All 24 Euler sequences: the 12 intrinsic (upper case) then the 12 extrinsic (lower case).
SEQUENCES = _TB + _CLASSIC + tuple(s.lower() for s in _TB + _CLASSIC)

_GHOST_ALPHA = 0.18
_PRE = ('<pre style="margin:0; padding:2px 0; font-size:13px; line-height:1.3; '
        'font-family:var(--jp-code-font-family, monospace); white-space:pre">{}</pre>')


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
    """The widget an explorer returns: figure, controls and text displays, with handles.

    Attributes
    ----------
    controls : dict of str -> ipywidgets.Widget
        The controls by name (e.g. ``"angle"``); setting ``.value`` redraws at once.
    image : ipywidgets.Image
        The figure as PNG bytes (``image.value``); it changes on every redraw.
    figure : matplotlib.figure.Figure
        The one figure that is updated in place.
    live : rotlab.plot.LiveFigure
        Renders ``figure`` (``live.render_count`` counts redraws).
    handles : dict of str -> plot handle
        The drawn objects (airplane, frames, gimbal, ...), see :mod:`rotlab.plot`.
    displays : dict of str -> ipywidgets.HTML
        Text displays by name; ``matrix_display`` and ``quaternion_display`` are two of them.
    name : str
        The explorer function's name; ``repr(w)`` is ``"<name: control, ...>"``, short and
        stable (it is the text/plain output of a notebook cell that shows the explorer).
    """

    def __init__(self, *, title, live, controls, displays, handles, update, wide=False,
                 hint=None, sync=None, display_row=False, name="explorer", **kwargs):
        self.name = name
        self.figure = live.figure
        self.live = live
        self.controls = dict(controls)
        self.displays = dict(displays)
        self.handles = dict(handles)
        self.matrix_display = self.displays.get("matrix")
        self.quaternion_display = self.displays.get("quaternion")
        self.message = W.HTML("")
        self._update = update
        self._sync = sync
        self._holding = 0
        self._pending = False
        w, h = live.size
        self.image = W.Image(format="png", width=w, height=h,
                             layout=W.Layout(width=f"{w}px", max_width="100%", height="auto",
                                             flex="0 0 auto"))
        head = W.HTML(f"<b style='font-size:14px'>{_html.escape(title)}</b>"
                      + (f"<span style='color:#555'> &mdash; {_html.escape(hint)}</span>"
                         if hint else ""))
        ctrl_box = W.VBox([c for c in self.controls.values()],
                          layout=W.Layout(width="auto", min_width="340px"))
        shown = []
        for d in self.displays.values():
            if all(d is not other for other in shown):
                shown.append(d)
        disp_box = W.VBox(shown + [self.message],
                          layout=W.Layout(width="auto", min_width="300px"))
        if display_row:      # one display under each panel
            disp_box = W.VBox([W.HBox(shown, layout=W.Layout(flex_flow="row wrap",
                                                             grid_gap="4px 28px")),
                               self.message])
            ctrl_row = W.HBox(list(self.controls.values()),
                              layout=W.Layout(flex_flow="row wrap", align_items="center",
                                              grid_gap="2px 12px"))
            body = [self.image, ctrl_row, disp_box]
        elif wide:
            body = [self.image, W.HBox([ctrl_box, disp_box],
                                       layout=W.Layout(flex_flow="row wrap",
                                                       grid_gap="6px 24px"))]
        else:
            side = W.VBox([ctrl_box, disp_box], layout=W.Layout(margin="0 0 0 12px"))
            body = [W.HBox([self.image, side], layout=W.Layout(flex_flow="row wrap",
                                                               align_items="flex-start"))]
        super().__init__([head] + body, **kwargs)
        for name, control in self.controls.items():
            if control.has_trait("value"):
                control.observe(self._observer(name), names="value")
        self.redraw()

    def __repr__(self):
        # short and stable: it is the text/plain of a notebook cell showing the explorer
        return f"<{self.name}: {', '.join(self.controls)}>"

    @property
    def redraw_count(self):
        """Number of times the figure was rendered (1 right after construction)."""
        return self.live.render_count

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
        """Recompute from the controls, update the texts, re-render the image."""
        try:
            self._update(self)
        except ValueError as err:  # e.g. a zero rotation axis: keep the last picture
            self.message.value = ("<span style='color:#b03a2e'>"
                                  f"{_html.escape(str(err))}</span>")
            return
        self.message.value = ""
        self.image.value = self.live.render()

    def text(self):
        """All displayed text (HTML tags removed), e.g. for a quick look or a test."""
        import re

        return "\n".join(_html.unescape(re.sub(r"<[^>]+>", "", d.value))
                         for d in self.displays.values())


def _slider(description, value, lo, hi, step=1.0, color=None, readout_format=".0f"):
    style = {"description_width": "92px"}
    if color is not None:
        style["handle_color"] = color
    return W.FloatSlider(value=value, min=lo, max=hi, step=step, description=description,
                         continuous_update=True, readout_format=readout_format, style=style,
                         layout=W.Layout(width="340px"))


_T_STEPS = 100


def _t_controls(t, interval=60):
    """A t slider in [0, 1] and a Play control (0..100) linked to it by :func:`_sync_t`."""
    slider = _slider("t", t, 0.0, 1.0, step=1.0 / _T_STEPS, readout_format=".2f")
    play = W.Play(value=int(round(t * _T_STEPS)), min=0, max=_T_STEPS, step=1,
                  interval=interval, description="play", layout=W.Layout(width="160px"))
    return slider, play


def _sync_t(w, name, change):
    """Keep ``t = play / 100`` both ways (runs inside ``Explorer.hold``)."""
    if name == "play":
        w.controls["t"].value = change["new"] / _T_STEPS
    elif name == "t":
        w.controls["play"].value = int(round(change["new"] * _T_STEPS))


def _new_figure(ncols, dpi, figsize=None, titles=None, lim=1.25, ticks=(-1, 0, 1),
                view=plot.DEFAULT_VIEW, zoom=1.1):
    fig, axes = plot.figure3d(ncols, figsize=figsize, dpi=dpi, pyplot=False, titles=titles,
                              lim=lim, ticks=ticks, view=view, zoom=zoom)
    return fig, axes


#: A view from nearer the (1, 1, 1) direction, so that arcs about tilted axes are not
#: seen edge-on.
_TILTED_VIEW = (26.0, -36.0)


def _world_frame(ax, length=1.1):
    return plot.draw_frame(ax, colors=[plot.LIGHT_AXIS_COLORS[c] for c in "xyz"],
                           labels=None, lw=1.6, length=length, zorder=1.2, head=0.09)


def _html_value(label, text):
    return f"<div style='font-size:13px; margin-top:4px'>{label}</div>" + _pre(text)


# --------------------------------------------------------------------------- basic rotations
def basic_rotation_explorer(axis="z", angle=30.0, *, dpi=DEFAULT_DPI):
    """Rotate the airplane about x, y or z (eqs. 3-5) and watch the matrix.

    Parameters
    ----------
    axis : {"x", "y", "z"}, optional
        Initial axis.
    angle : float, optional
        Initial angle in degrees (right-hand rule: counter-clockwise seen from the tip).
    dpi : float, optional
        Image resolution.

    Returns
    -------
    Explorer
        ``controls``: ``"axis"`` (ToggleButtons x/y/z), ``"angle"`` (degrees).
        ``R``: the current matrix, ``rotlab.rx/ry/rz(angle, degrees=True)``.
        ``handles``: ``"airplane"``, ``"frame"`` (rotated x'y'z'), ``"world"``, ``"axis"``.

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
    fig, ax = _new_figure(1, dpi)
    world = _world_frame(ax)
    airplane = plot.draw_airplane(ax, scale=0.72)
    frame = plot.draw_frame(ax, labels=("x'", "y'", "z'"), length=0.95)
    for text in frame.texts:      # one of them lies on the rotation axis: keep it readable
        text.set_bbox(dict(boxstyle="round,pad=0.1", facecolor="white", edgecolor="none",
                           alpha=0.75))
    arc = plot.draw_axis_angle(ax, [0, 0, 1], 0.0, length=1.5, radius=0.55, height=0.7,
                               label=axis)
    live = plot.LiveFigure(fig).add(airplane, frame, arc)
    controls = {
        "axis": W.ToggleButtons(options=["x", "y", "z"], value=axis, description="axis",
                                style={"description_width": "92px", "button_width": "50px"}),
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
        w.controls["angle"].style.handle_color = plot.AXIS_COLORS[a]
        w.matrix_display.value = _html_value(f"R<sub>{a}</sub>(φ), φ = {_deg(phi)}",
                                             format_matrix(R))
        c, s = np.cos(np.radians(phi)), np.sin(np.radians(phi))
        w.displays["trig"].value = _pre(f"cos φ = {format_number(c)}\nsin φ = {format_number(s)}"
                                        f"\ncolumns = images of x, y, z")

    return Explorer(name="basic_rotation_explorer", title="Basic rotations R_x, R_y, R_z",
                    hint="pick an axis, drag the angle",
                    live=live, controls=controls, displays=displays, update=update,
                    handles={"airplane": airplane, "frame": frame, "world": world,
                             "axis": arc})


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


def _lock_html(state, seq, name, value):
    lock = "0° or 180°" if seq[0].lower() == seq[2].lower() else "±90°"
    if state == "on":
        style, text = ("background:#c0392b; color:white",
                       f"GIMBAL LOCK: {name} = {_deg(value)}. The outer and inner rings now "
                       "turn about the same axis; one degree of freedom is lost.")
    elif state == "near":
        style, text = ("background:#f9e79f; color:#4d3b00",
                       f"close to gimbal lock ({name} = {_deg(value)}, locks at {lock})")
    else:
        style, text = ("background:#eaecee; color:#555",
                       f"no gimbal lock ({name} locks at {lock})")
    return (f"<div style='{style}; padding:3px 8px; border-radius:4px; font-size:13px; "
            f"margin:4px 0'>&#9679; {_html.escape(text)}</div>")


def _recovered(fn, *args):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = fn(*args)
    locked = any(issubclass(c.category, rotlab.GimbalLockWarning) for c in caught)
    return out, locked


def _set_static_text(live, text, string, color=None):
    """Change a text that is part of the cached background; re-cache only if it changed."""
    import matplotlib.colors as mcolors

    if text.get_text() != string or (color is not None
                                     and not mcolors.same_color(text.get_color(), color)):
        text.set_text(string)
        if color is not None:
            text.set_color(color)
        live.invalidate()


def _ring_legend(ax, n=3):
    texts = []
    for i in range(n):
        texts.append(ax.figure.text(0.015, 0.985 - 0.055 * i, "", fontsize=11,
                                    fontweight="bold", va="top", ha="left", zorder=5,
                                    bbox=dict(boxstyle="square,pad=0.12", facecolor="white",
                                              edgecolor="none", alpha=0.9)))
    return texts


def euler_explorer(seq="XYZ", angles=(30.0, 20.0, 10.0), *, dpi=DEFAULT_DPI):
    """Euler angles with a three-ring gimbal: 12 sequences, intrinsic or extrinsic.

    Parameters
    ----------
    seq : str, optional
        Initial sequence (upper case intrinsic, lower case extrinsic), one of
        :data:`SEQUENCES`.
    angles : (float, float, float), optional
        Initial angles in degrees, in the order of ``seq``.
    dpi : float, optional

    Returns
    -------
    Explorer
        ``controls``: ``"sequence"`` (Dropdown of the 24 sequences), ``"convention"``
        (ToggleButtons intrinsic/extrinsic, kept in step with the case of the sequence),
        ``"alpha"``, ``"beta"``, ``"gamma"`` (degrees).
        ``R`` = ``rotlab.euler_to_matrix(angles, seq, degrees=True)``; ``seq``; ``angles``;
        ``gimbal_lock`` (bool) and ``lock_state`` ("off", "near", "on");
        ``recovered``: ``rotlab.matrix_to_euler(R, seq, degrees=True)``.
        ``displays``: ``"matrix"``, ``"lock"`` (the gimbal-lock indicator), ``"recovered"``.
        ``handles``: ``"gimbal"``, ``"airplane"``.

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
    fig, ax = _new_figure(1, dpi)
    gimbal = plot.draw_gimbal(ax, np.radians(angles), seq)
    airplane = plot.draw_airplane(ax, gimbal.frames[2], scale=0.52)
    legend = _ring_legend(ax)
    live = plot.LiveFigure(fig).add(gimbal, airplane)     # the legend is background
    controls = {
        "sequence": W.Dropdown(options=[(_seq_label(s), s) for s in SEQUENCES], value=seq,
                               description="sequence", style={"description_width": "92px"},
                               layout=W.Layout(width="340px")),
        "convention": W.ToggleButtons(options=["intrinsic", "extrinsic"],
                                      value="intrinsic" if seq.isupper() else "extrinsic",
                                      description="axes",
                                      tooltips=["rotate about the turned axes (upper case)",
                                                "rotate about the fixed axes (lower case)"],
                                      style={"description_width": "92px",
                                             "button_width": "88px"}),
        "alpha": _slider("α", angles[0], -180, 180),
        "beta": _slider("β", angles[1], -180, 180),
        "gamma": _slider("γ", angles[2], -180, 180),
    }
    displays = {"matrix": W.HTML(), "lock": W.HTML(), "recovered": W.HTML()}
    names = ("α", "β", "γ")

    def update(w):
        s = w.controls["sequence"].value
        ang = np.array([w.controls[k].value for k in ("alpha", "beta", "gamma")])
        R = rotlab.euler_to_matrix(ang, s, degrees=True)
        w.R, w.seq, w.angles = R, s, ang
        gimbal.update(np.radians(ang), s)
        airplane.update(R)
        primes = ("", "′", "″") if s.isupper() else ("", "", "")
        for i, key in enumerate(("alpha", "beta", "gamma")):
            c = s[i]
            w.controls[key].description = f"{names[i]} about {c}{primes[i]}"
            w.controls[key].style.handle_color = plot.AXIS_COLORS[c.lower()]
        # legend: rings outer -> inner with their angles
        order = [0, 1, 2] if s.isupper() else [2, 1, 0]
        for i, (text, color) in enumerate(zip(legend, gimbal.colors)):
            k = order[i]
            _set_static_text(live, text, f"{('outer', 'middle', 'inner')[i]} ring: {names[k]} "
                             f"about {s[k]}{primes[k]}", color)
        w.lock_state = _lock_state(s, ang[1])
        w.gimbal_lock = w.lock_state == "on"
        w.displays["lock"].value = _lock_html(w.lock_state, s, "β", ang[1])
        w.matrix_display.value = _html_value(
            f"{_euler_formula(s)}, {'intrinsic' if s.isupper() else 'extrinsic'} {s}",
            format_matrix(R))
        rec, locked = _recovered(rotlab.matrix_to_euler, R, s, True)
        w.recovered = rec
        note = ("\n(gimbal lock: γ set to 0, the angles\n still rebuild R)" if locked else "")
        w.displays["recovered"].value = _html_value(
            f"matrix_to_euler(R, '{s}') in degrees", format_vector(rec, 1) + note)

    return Explorer(name="euler_explorer", title="Euler angles and gimbal lock",
                    hint="drag β to ±90° (Tait-Bryan) or 0° (proper Euler) and watch two rings "
                         "align", live=live, controls=controls, displays=displays,
                    update=update, handles={"gimbal": gimbal, "airplane": airplane},
                    sync=_sync_case)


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
def camera_explorer(h=-50.0, p=20.0, r=0.0, *, dpi=DEFAULT_DPI):
    """The lecture's camera: head h about y, pitch p about x, roll r about z (eq. 7).

    ``E(h, p, r) = Rz(r) Rx(p) Ry(h)`` (extrinsic "yxz"); the camera looks along -z with
    +y up. The gimbal shows where pitch = ±90° locks head and roll together, and the
    angles recovered by eqs. 8-10 (``rotlab.camera_angles``) are shown beside the matrix.

    Returns
    -------
    Explorer
        ``controls``: ``"h"``, ``"p"``, ``"r"`` (degrees). ``R`` =
        ``rotlab.camera_matrix(h, p, r, degrees=True)``; ``recovered`` =
        ``rotlab.camera_angles(R, degrees=True)``; ``gimbal_lock``, ``lock_state``.
        ``handles``: ``"camera"``, ``"gimbal"``, ``"view"`` (the viewing direction arrow).

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import camera_explorer
    >>> w = camera_explorer()
    >>> w.controls["p"].value = -90
    >>> w.gimbal_lock, np.allclose(w.R, rotlab.camera_matrix(-50, -90, 0, degrees=True))
    (True, True)
    """
    fig, ax = _new_figure(1, dpi)
    gimbal = plot.draw_gimbal(ax, np.radians([h, p, r]), "yxz")
    camera = plot.draw_camera(ax, scale=0.5)
    view = plot.draw_arrow(ax, (0, 0, 0), (0, 0, -1), color="#ff7f0e", lw=2.0, head=0.1,
                           zorder=3.9)
    view_text = ax.text(0, 0, 0, "view", color="#d35400", fontsize=11, ha="center",
                        va="center", zorder=4,
                        bbox=dict(boxstyle="round,pad=0.15", facecolor="white",
                                  edgecolor="none", alpha=0.85))
    legend = _ring_legend(ax)
    live = plot.LiveFigure(fig).add(gimbal, camera, view, view_text)
    controls = {
        "h": _slider("head h (y)", h, -180, 180, color=plot.AXIS_COLORS["y"]),
        "p": _slider("pitch p (x)", p, -180, 180, color=plot.AXIS_COLORS["x"]),
        "r": _slider("roll r (z)", r, -180, 180, color=plot.AXIS_COLORS["z"]),
    }
    displays = {"matrix": W.HTML(), "lock": W.HTML(), "recovered": W.HTML()}
    names = {"h": "head h about y", "p": "pitch p about x", "r": "roll r about z"}

    def update(w):
        hh, pp, rr = (w.controls[k].value for k in "hpr")
        R = rotlab.camera_matrix(hh, pp, rr, degrees=True)
        w.R = R
        gimbal.update(np.radians([hh, pp, rr]), "yxz")
        camera.update(R)
        d = -R[:, 2]
        view.update(0.42 * d, 1.25 * d)
        ha, va = plot._away_alignment(ax, d)
        view_text.set_horizontalalignment(ha)
        view_text.set_verticalalignment(va)
        plot._set_text_3d(view_text, 1.3 * d)
        for text, color, key in zip(legend, gimbal.colors, "rph"):
            _set_static_text(live, text, f"{('outer', 'middle', 'inner')['rph'.index(key)]} "
                             f"ring: {names[key]}", color)
        w.lock_state = _lock_state("yxz", pp)
        w.gimbal_lock = w.lock_state == "on"
        w.displays["lock"].value = _lock_html(w.lock_state, "yxz", "p", pp)
        w.matrix_display.value = _html_value("E(h, p, r) = Rz(r) Rx(p) Ry(h)", format_matrix(R))
        rec, locked = _recovered(rotlab.camera_angles, R, True)
        w.recovered = rec
        note = "\n(gimbal lock: r set to 0)" if locked else ""
        w.displays["recovered"].value = _html_value(
            "eqs. 8-10: (h, p, r) = camera_angles(R), degrees", format_vector(rec, 1) + note)

    return Explorer(name="camera_explorer", title="Camera head / pitch / roll (eq. 7)",
                    hint="drag the pitch to ±90° and head and roll turn about the same axis",
                    live=live, controls=controls, displays=displays, update=update,
                    handles={"camera": camera, "gimbal": gimbal, "view": view})


# --------------------------------------------------------------------------- axis-angle
def _axis_sliders(axis):
    return {c: _slider(f"axis {c}", float(v), -1.0, 1.0, step=0.05, readout_format=".2f",
                       color=plot.AXIS_COLORS[c]) for c, v in zip("xyz", axis)}


def _read_axis(w):
    v = np.array([w.controls[c].value for c in "xyz"], dtype=float)
    if np.linalg.norm(v) < 1e-12:
        raise ValueError("The rotation axis must not be zero: move one of the axis sliders.")
    return v


def axis_angle_explorer(axis=(1.0, 1.0, 1.0), angle=80.0, *, show_basis=False,
                        dpi=DEFAULT_DPI):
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

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import axis_angle_explorer
    >>> w = axis_angle_explorer()
    >>> w.controls["angle"].value = 120
    >>> np.allclose(w.R, rotlab.axis_angle_to_matrix([1, 1, 1], 120, degrees=True))
    True
    """
    fig, ax = _new_figure(1, dpi, view=_TILTED_VIEW, zoom=0.97)
    world = _world_frame(ax)
    airplane = plot.draw_airplane(ax, scale=0.7)
    frame = plot.draw_frame(ax, labels=("x'", "y'", "z'"), length=0.95)
    arc = plot.draw_axis_angle(ax, axis, angle, degrees=True, length=1.45, radius=0.42,
                               height=0.8, label="n")
    basis = plot.draw_frame(ax, colors=[plot.AXIS_COLOR, "#e67e22", "#8e6c3a"],
                            labels=("r", "s", "t"), lw=2.0, length=0.7, zorder=3.6)
    live = plot.LiveFigure(fig).add(airplane, frame, arc, basis)
    controls = dict(_axis_sliders(axis))
    controls["angle"] = _slider("angle (°)", angle, -360, 360)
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
        for a in basis.artists:
            a.set_visible(w.controls["basis"].value)
        w.displays["axis"].value = _html_value(
            "unit axis r = n / |n|, angle", f"{format_vector(w.axis)}, {_deg(phi)}")
        w.matrix_display.value = _html_value("R = axis_angle_to_matrix(r, angle)",
                                             format_matrix(R))
        rec_axis, rec_angle = rotlab.matrix_to_axis_angle(R)
        w.recovered = (rec_axis, rec_angle)
        w.displays["recovered"].value = _html_value(
            "back from R (eigenvector of eigenvalue 1): axis, angle",
            f"{format_vector(rec_axis)}, {_deg(np.degrees(rec_angle))}")

    return Explorer(name="axis_angle_explorer", title="Rotation about an arbitrary axis",
                    hint="set the axis and angle; above 180° the recovered axis flips",
                    live=live, controls=controls, displays=displays, update=update,
                    handles={"airplane": airplane, "frame": frame, "axis": arc,
                             "basis": basis, "world": world})


# --------------------------------------------------------------------------- quaternion
def quaternion_explorer(axis=(0.0, 0.0, 1.0), angle=90.0, *, vector=(0.0, 0.8, 0.5),
                        dpi=DEFAULT_DPI):
    """The unit quaternion (cos φ/2, sin φ/2 r) of eq. 34, and q (0, v) q* rotating v.

    Parameters
    ----------
    axis : (float, float, float), optional
    angle : float, optional
        Degrees, from -360 to 360: at 360° q = -1 but the rotation is the identity.
    vector : (float, float, float), optional
        The vector v rotated by eq. 37, drawn in grey, its image in black.

    Returns
    -------
    Explorer
        ``controls``: ``"x"``, ``"y"``, ``"z"``, ``"angle"``, ``"negate"`` (Checkbox: use
        -q, the same rotation). ``q`` (a :class:`rotlab.Quaternion`, negated if asked),
        ``R`` = ``q.to_matrix()``, ``v``, ``v_rotated`` = ``q.rotate(v)``.
        ``displays``: ``"quaternion"``, ``"matrix"``, ``"vector"``.
        ``handles``: ``"airplane"``, ``"axis"``, ``"v"``, ``"v_rotated"``, ``"path"``.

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
    v = np.asarray(vector, dtype=float)
    fig, ax = _new_figure(1, dpi)
    world = _world_frame(ax)
    airplane = plot.draw_airplane(ax, scale=0.65)
    arc = plot.draw_axis_angle(ax, axis, angle, degrees=True, length=1.45, radius=0.35,
                               height=0.85, label="r")
    varrow = plot.draw_arrow(ax, (0, 0, 0), v, color="0.55", lw=2.2, zorder=3.7)
    warrow = plot.draw_arrow(ax, (0, 0, 0), v, color="black", lw=2.4, zorder=3.8)
    vtext = ax.text(*(1.12 * v), "v", color="0.4", fontsize=12, ha="center", va="center",
                    zorder=4)
    wtext = ax.text(0, 0, 0, "v'", color="black", fontsize=12, ha="center", va="center",
                    zorder=4)
    path = plot.draw_sphere_path(ax, [v, v], color="black", lw=1.2, linestyle=":",
                                 endpoint=False)
    live = plot.LiveFigure(fig).add(airplane, arc, warrow, wtext, path)
    controls = dict(_axis_sliders(axis))
    controls["angle"] = _slider("angle φ (°)", angle, -360, 360)
    controls["negate"] = W.Checkbox(value=False, description="use −q (the same rotation)",
                                    indent=False)
    displays = {"quaternion": W.HTML(), "matrix": W.HTML(), "vector": W.HTML()}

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
        plot._set_text_3d(wtext, 1.12 * vr)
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
        w.displays["vector"].value = _html_value(
            "eq. 37: v' = vector part of q (0, v) q*",
            f"v  = {format_vector(v)}\nv' = {format_vector(vr)}")

    return Explorer(name="quaternion_explorer", title="Unit quaternions rotate vectors",
                    hint="turn φ to 360°: q becomes −1, the airplane is back where it started",
                    live=live, controls=controls, displays=displays, update=update,
                    handles={"airplane": airplane, "axis": arc, "v": varrow,
                             "v_rotated": warrow, "path": path, "world": world,
                             "v_text": vtext})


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


def slerp_explorer(q1=None, q2=None, t=0.35, *, shortest=True, dpi=DEFAULT_DPI):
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
        shortest)``, ``R`` = ``q.to_matrix()``, ``q1``, ``q2``.
        ``displays``: ``"quaternion"``, ``"matrix"``, ``"angle"``.
        ``handles``: ``"airplane"``, ``"frame"``, ``"ghost1"``, ``"ghost2"``, ``"paths"``
        (x, y, z tips for all t), ``"dots"`` (the tips now).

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
    """
    if q1 is None or q2 is None:
        d1, d2 = _default_keys()
        q1 = d1 if q1 is None else q1
        q2 = d2 if q2 is None else q2
    q1, q2 = _as_unit_quaternion(q1, "q1"), _as_unit_quaternion(q2, "q2")
    fig, (ax, ax2) = _new_figure(2, dpi, titles=["orientation at t", "tips of x', y', z' on "
                                                 "the unit sphere"])
    world = _world_frame(ax)
    # the two keyframes as small, faint ghosts, so that the current airplane reads clearly
    ghost1 = plot.draw_airplane(ax, q1.to_matrix(), scale=0.5, alpha=0.1, lw=0.2, zorder=2.0)
    ghost2 = plot.draw_airplane(ax, q2.to_matrix(), scale=0.5, alpha=0.1, lw=0.2, zorder=2.1)
    airplane = plot.draw_airplane(ax, scale=0.7)
    frame = plot.draw_frame(ax, labels=("x'", "y'", "z'"), length=0.95)
    plot.draw_unit_sphere(ax2)
    _world_frame(ax2, length=1.0)
    paths, dots = [], []
    for c in "xyz":
        paths.append(plot.draw_sphere_path(ax2, np.zeros((2, 3)), color=plot.AXIS_COLORS[c],
                                           lw=1.6, endpoint=False, alpha=0.7))
        dots.append(plot.draw_sphere_path(ax2, np.zeros((1, 3)), color=plot.AXIS_COLORS[c],
                                          lw=0, markersize=9))
    axis_line = plot.draw_sphere_path(ax2, np.zeros((2, 3)), color=plot.AXIS_COLOR, lw=1.5,
                                      linestyle="--", endpoint=False)
    live = plot.LiveFigure(fig).add(airplane, frame, *paths, *dots, axis_line)
    tslider, play = _t_controls(t)
    controls = {"t": tslider, "play": play,
                "shortest": W.Checkbox(value=shortest, description="shortest path "
                                       "(use −q2 if q1·q2 < 0)", indent=False)}
    displays = {"quaternion": W.HTML(), "matrix": W.HTML(), "angle": W.HTML()}
    ts = np.linspace(0.0, 1.0, 61)
    state = {}

    def update(w):
        tt = w.controls["t"].value
        sh = w.controls["shortest"].value
        if state.get("shortest") != sh:    # the whole path changes only with the switch
            qs = rotlab.slerp(q1, q2, ts, shortest=sh)
            Rs = qs.to_matrix()
            for i in range(3):
                paths[i].update(Rs[:, :, i])
            end = -q2 if (sh and q1.dot(q2) < 0) else q2
            rel = (q1.conj() * end).array
            vnorm = np.linalg.norm(rel[1:])
            theta = 2.0 * np.arctan2(vnorm, rel[0])        # in [0, 2 pi]: may be the long way
            axis_w = q1.rotate(rel[1:] / vnorm) if vnorm > 1e-12 else np.array([0.0, 0, 1])
            axis_line.update(np.stack([-1.2 * axis_w, 1.2 * axis_w]))
            state.update(shortest=sh, theta=theta)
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
            f"{format_quaternion(q)}\n|q(t)| = {format_number(q.norm())}\n"
            f"q1·q2 = {format_number(q1.dot(q2))}")
        w.matrix_display.value = _html_value("R(t)", format_matrix(R))
        w.displays["angle"].value = _html_value(
            "turned so far / total (constant speed)",
            f"{_deg(np.degrees(tt * theta))} / {_deg(np.degrees(theta))}")

    return Explorer(name="slerp_explorer", title="Slerp: constant speed along the great circle",
                    hint="press play; untick 'shortest' to go the long way round",
                    live=live, controls=controls, displays=displays, update=update, wide=True,
                    sync=_sync_t,
                    handles={"airplane": airplane, "frame": frame, "ghost1": ghost1,
                             "ghost2": ghost2, "paths": paths, "dots": dots,
                             "axis": axis_line, "world": world})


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


def interpolation_explorer(preset="large turn", t=0.5, *, seq="XYZ", dpi=DEFAULT_DPI):
    """Slerp, matrix lerp and Euler-angle lerp between the same two keyframes, side by side.

    The matrix lerp ``(1-t) R1 + t R2`` (eq. 39) shrinks and shears the airplane; the
    Euler lerp stays a rotation but takes a detour; slerp turns about one axis at constant
    speed. Each panel draws the path of the nose tip for all t.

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
        ``controls``: ``"t"``, ``"play"`` (linked to t), ``"preset"``, ``"seq"``.
        ``matrices``: dict ``"slerp"``, ``"matrix lerp"``, ``"euler lerp"`` -> 3x3 at t
        (``rotlab.slerp``, ``rotlab.matrix_lerp``, ``rotlab.euler_lerp``); ``R1``, ``R2``.
        ``displays``: one per method (``"slerp"``, ``"matrix lerp"``, ``"euler lerp"``)
        with the matrix, its determinant and ``|MᵀM - I|``; ``matrix_display`` is the
        slerp one. ``handles``: per method ``"<method>"`` (airplane) and
        ``"<method> path"``.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import interpolation_explorer
    >>> w = interpolation_explorer("half turn about z")
    >>> w.controls["t"].value = 0.5
    >>> np.allclose(w.matrices["matrix lerp"], np.diag([0, 0, 1]))   # collapsed
    True
    """
    if seq not in SEQUENCES:
        raise ValueError(f"seq: expected one of {', '.join(SEQUENCES)}, got {seq!r}")
    if preset not in _PRESETS:
        raise ValueError(f"preset: expected one of {', '.join(map(repr, _PRESETS))}, "
                         f"got {preset!r}")
    methods = ("slerp", "matrix lerp", "euler lerp")
    colors = {"slerp": plot.AXIS_COLOR, "matrix lerp": "#d35400", "euler lerp": "#16a085"}
    fig, axes = _new_figure(3, dpi, figsize=(10.5, 3.9),
                            titles=["slerp (eq. 40)", "matrix lerp (eq. 39)", "Euler lerp"])
    handles, ghosts, arts = {}, {}, []
    for ax, m in zip(axes, methods):
        ax.title.set_color(colors[m])          # the colour of the method's path
        plot.draw_unit_sphere(ax, meridians=8, parallels=5, alpha=0.18)
        ghosts[m] = (plot.draw_airplane(ax, scale=0.7, alpha=_GHOST_ALPHA, zorder=2.0),
                     plot.draw_airplane(ax, scale=0.7, alpha=_GHOST_ALPHA, zorder=2.1))
        handles[m] = plot.draw_airplane(ax, scale=0.7)
        handles[m + " path"] = plot.draw_sphere_path(ax, np.zeros((2, 3)), color=colors[m],
                                                     lw=2.0, endpoint=True, markersize=6)
        arts += [handles[m], handles[m + " path"], *ghosts[m]]
    euler_title = axes[2].title
    live = plot.LiveFigure(fig).add(*arts)
    tslider, play = _t_controls(t)
    controls = {"t": tslider, "play": play,
                "preset": W.Dropdown(options=list(_PRESETS), value=preset,
                                     description="keyframes",
                                     style={"description_width": "92px"},
                                     layout=W.Layout(width="340px")),
                "seq": W.Dropdown(options=[(_seq_label(s), s) for s in SEQUENCES], value=seq,
                                  description="Euler seq.", style={"description_width": "92px"},
                                  layout=W.Layout(width="340px"))}
    displays = {m: W.HTML() for m in methods}
    displays["matrix"] = displays["slerp"]
    ts = np.linspace(0.0, 1.0, 41)
    state = {}

    def interpolate(R1, R2, s, tt):
        q1 = rotlab.Quaternion.from_matrix(R1)
        q2 = rotlab.Quaternion.from_matrix(R2)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rotlab.GimbalLockWarning)
            a1 = rotlab.matrix_to_euler(R1, s)
            a2 = rotlab.matrix_to_euler(R2, s)
        return {"slerp": rotlab.slerp(q1, q2, tt).to_matrix(),
                "matrix lerp": rotlab.matrix_lerp(R1, R2, tt),
                "euler lerp": rotlab.euler_lerp(a1, a2, tt, s)}

    def update(w):
        name, s, tt = w.controls["preset"].value, w.controls["seq"].value, w.controls["t"].value
        R1, R2 = _preset_matrices(name)
        w.R1, w.R2 = R1, R2
        if state.get("key") != (name, s):
            for m in methods:
                ghosts[m][0].update(R1)
                ghosts[m][1].update(R2)
            full = interpolate(R1, R2, s, ts)
            for m in methods:
                handles[m + " path"].line.set_data_3d(*full[m][:, :, 0].T)
            _set_static_text(live, euler_title, f"Euler lerp ({s})")
            state["key"] = (name, s)
        now = interpolate(R1, R2, s, tt)
        w.matrices = now
        for m in methods:
            M = now[m]
            handles[m].update(M)
            handles[m + " path"].dot.set_data_3d([M[0, 0]], [M[1, 0]], [M[2, 0]])
            err = np.linalg.norm(M.T @ M - np.eye(3))
            label = {"slerp": "slerp", "matrix lerp": "matrix lerp (1-t) R1 + t R2",
                     "euler lerp": f"Euler lerp ({s})"}[m]
            w.displays[m].value = _html_value(
                f"<span style='color:{colors[m]}'>&#9632;</span> {label}",
                f"{format_matrix(M)}\ndet = {format_number(np.linalg.det(M))}"
                f"\n|MᵀM − I| = {format_number(err)}")

    return Explorer(name="interpolation_explorer", title="Three ways to interpolate",
                    hint="drag t: only slerp keeps the airplane rigid and on the shortest path "
                         "(faint: the two keyframes; line: the path of the nose tip)",
                    live=live, controls=controls, displays=displays, update=update, wide=True,
                    sync=_sync_t, handles=handles, display_row=True)
