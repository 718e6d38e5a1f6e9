"""Matplotlib helpers for drawing rotations: frames, an airplane, axes, arcs, gimbals.

Every ``draw_*`` function takes a 3D axes, adds a few artists to it and returns a small
*handle* object.  A handle keeps its artists in ``.artists`` and has an ``update(...)``
method that moves them **in place** (``set_data_3d``, ``set_verts``, ...) instead of
creating new ones, so that an interactive widget can redraw a figure at the cost of one
canvas draw.  :class:`LiveFigure` goes one step further: it caches everything that does
not move (axes, panes, ticks, labels) and re-draws only the handles' artists (blitting),
returning PNG bytes ready for an ``ipywidgets.Image``.

Where this sits: the shapes and their geometry (meshes, arcs, rings, paths, label
placement) are computed by :mod:`rotlab.shapes`, below both renderers; this module turns
them into matplotlib artists (and shades, orders and blits them). The notebooks draw their
figures with it directly; the explorers' matplotlib renderer,
:class:`rotlab.scene.mpl.MatplotlibPanel`, draws with its handles. The geometry names the
notebooks call as ``plot.<name>`` (``airplane_model``, ``great_circle``, ...) are
:mod:`rotlab.shapes`'s, importable from here too.

Conventions (the same as :mod:`rotlab`): right-handed frames, column vectors, active
rotations ``v' = R v``, angles in radians unless ``degrees=True``; x, y and z are always
drawn red, green and blue (:data:`AXIS_COLORS`).

Public API
----------
Constants
    ``AXIS_COLORS``, ``LIGHT_AXIS_COLORS``, ``AXIS_COLOR``, ``DEFAULT_VIEW``
Figures and axes
    ``figure3d(ncols=1, *, figsize=None, dpi=None, lim=1.25, titles=None, view=DEFAULT_VIEW,
    pyplot=True, ticks=(-1, 0, 1), fontsize=11, zoom=1.1)`` -> ``(fig, ax)`` or
    ``(fig, [ax, ...])`` (``pyplot=False``: a standalone Agg figure, never shown by itself);
    ``setup_axes3d(ax, *, lim=1.25, title=None, labels=("x", "y", "z"), ticks=(-1, 0, 1),
    view=DEFAULT_VIEW, fontsize=11, zoom=1.1)`` -> ``ax``;
    ``LiveFigure(fig, *, blit=True, compress_level=2)`` with ``.add(*handles_or_artists)``,
    ``.render() -> bytes`` (PNG), ``.invalidate()``, ``.set_blit(flag)``, ``.rgba()``,
    ``.size``, ``.render_count``, ``.png``; ``encode_png(rgba, compress_level=2)``
Handles (each has ``.artists`` and ``.update(...)``)
    ``draw_arrow(ax, start, end, *, color, lw=2.5, head=0.12, alpha=1.0, zorder=3,
    linestyle="-")`` -> ``Arrow3D`` (``.shaft``, ``.head``, ``.update(start, end)``);
    ``draw_frame(ax, R=None, *, origin=(0, 0, 0), length=1.0, labels=("x", "y", "z"),
    colors=None, lw=2.5, alpha=1.0, linestyle="-", fontsize=12, zorder=3, head=0.12)``
    -> ``Frame`` (``.arrows``, ``.texts``, ``.update(R, origin=None)``);
    ``draw_airplane(ax, R=None, *, scale=0.75, nose="x", up="z", alpha=1.0, edgecolor="0.25",
    lw=0.4, zorder=2.5, origin=(0, 0, 0))`` -> ``Body`` (``.collection``, ``.base_faces``,
    ``.faces``, ``.update(R)``; any 3x3 matrix, so a non-rotation visibly distorts it);
    ``Body(ax, faces, colors, R=None, *, scale=1.0, ...)`` for a model of your own;
    ``draw_camera(ax, R=None, *, scale=0.6, alpha=1.0, ...)`` -> ``Body``
    (the lecture's camera: looks along -z, up is +y);
    ``draw_axis_angle(ax, axis, angle, *, degrees=False, length=1.35, radius=0.45, height=0.6,
    color=AXIS_COLOR, label="n", zorder=2.8)`` -> ``AxisAngle``;
    ``draw_unit_sphere(ax, *, meridians=12, parallels=7, color="0.55", alpha=0.25, lw=0.6)``
    -> ``Line3DCollection`` (static);
    ``draw_sphere_path(ax, points, *, color="k", lw=2.0, label=None, endpoint=True,
    zorder=3.5)`` -> ``SpherePath``;
    ``draw_gimbal(ax, angles, seq, *, degrees=False, radii=(1.0, 0.86, 0.72), lw=5.0)``
    -> ``Gimbal`` (``.rings``, ``.colors``, ``.frames``, ``.ring_axes()``,
    ``.ring_normals()``, ``.update(angles, seq=None, degrees=False)``)

Zorder: the course's 3D axes use ``computed_zorder=False`` and fixed layers (sphere 1,
back halves of gimbal rings 1.5, bodies 2.5, axis-angle 2.8, frames 3, sphere paths 3.5,
front halves of rings 3.8), so that blitted and full redraws agree.
Models and geometry (from :mod:`rotlab.shapes`)
    ``airplane_model(nose="x", up="z")`` and ``camera_model()`` -> ``(faces, colors)``
    with faces of shape (n, 4, 3) in the body frame; ``great_circle(a, b, n=65)`` -> (n, 3);
    ``gimbal_frames(angles, seq, degrees=False)`` -> (3, 3, 3) partial rotations;
    ``gimbal_lock_value(seq)`` -> the middle angle (radians) at which ``seq`` locks;
    ``gimbal_rings(angles, seq)``, ``axis_angle_geometry(axis, angle)``.
Text
    ``set_text_position(text, xyz)`` moves a text of a 3D axes in place.
Text alternatives (what a screen reader reads for a figure)
    ``describe_figure(fig)`` and ``describe_axes(ax)``: what the figure draws, in words,
    computed from its handles and artists; ``figure_bundle(fig, png=None)`` -> ``(data,
    metadata)``: PNG, an HTML ``<img alt=...>`` and the description as plain text;
    ``enable_text_alternatives(ip=None)``: show every figure of an IPython session so
    (done on import in a kernel).

Examples
--------
>>> import numpy as np
>>> from rotlab import plot
>>> fig, ax = plot.figure3d(pyplot=False)
>>> frame = plot.draw_frame(ax)
>>> [a.color for a in frame.arrows] == [plot.AXIS_COLORS[c] for c in "xyz"]
True
>>> plane = plot.draw_airplane(ax)
>>> R = np.array([[0., -1, 0], [1, 0, 0], [0, 0, 1]])   # 90 degrees about z
>>> plane.update(R)
>>> np.allclose(plane.faces, plane.base_faces @ R.T)
True
"""

from __future__ import annotations

import struct
import zlib

import matplotlib.colors as mcolors
import numpy as np
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import art3d  # noqa: F401  (registers the 3d projection)
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from rotlab import shapes, style
from rotlab.shapes import (
    DEFAULT_VIEW,
    airplane_model,
    axis_angle_geometry,
    camera_model,
    gimbal_frames,
    gimbal_lock_value,
    gimbal_rings,
    great_circle,
)

__all__ = [
    "AXIS_COLORS",
    "LIGHT_AXIS_COLORS",
    "AXIS_COLOR",
    "DEFAULT_VIEW",
    "figure3d",
    "setup_axes3d",
    "LiveFigure",
    "encode_png",
    "Arrow3D",
    "Frame",
    "Body",
    "AxisAngle",
    "SpherePath",
    "Gimbal",
    "draw_arrow",
    "draw_frame",
    "draw_airplane",
    "draw_camera",
    "draw_axis_angle",
    "draw_unit_sphere",
    "draw_sphere_path",
    "draw_gimbal",
    "airplane_model",
    "camera_model",
    "great_circle",
    "gimbal_frames",
    "gimbal_lock_value",
    "gimbal_rings",
    "axis_angle_geometry",
    "set_text_position",
    "describe_figure",
    "describe_axes",
    "figure_bundle",
    "enable_text_alternatives",
]

#: Colours of the x, y and z axes, used everywhere in the course (red, green, blue);
#: the course palette lives in :mod:`rotlab.style`.
AXIS_COLORS = style.AXIS_COLORS
#: Lighter versions of :data:`AXIS_COLORS`, for reference (world) frames.
LIGHT_AXIS_COLORS = style.LIGHT_AXIS_COLORS
#: Colour of a rotation axis and its angle arc (purple: not one of x, y, z).
AXIS_COLOR = style.AXIS_COLOR

_LETTERS = "xyz"


# --------------------------------------------------------------------------- helpers
def _eye_vector(ax):
    """Unit vector from the origin towards the viewer of a 3D axes."""
    return shapes.eye_vector(ax.elev, ax.azim)


def _light_vector(ax):
    """A light coming from behind the viewer's left shoulder, slightly from above."""
    eye = _eye_vector(ax)
    left = np.cross([0.0, 0.0, 1.0], eye)
    if np.linalg.norm(left) < 1e-9:
        left = np.array([0.0, 1.0, 0.0])
    left = left / np.linalg.norm(left)
    return shapes.unit(eye + 0.45 * left + 0.45 * np.array([0.0, 0.0, 1.0]))


def _shade(rgba, faces, light):
    """Two-sided Lambert shading of quads ``faces`` (n, 4, 3); ``rgba`` is (n, 4)."""
    n = np.cross(faces[:, 2] - faces[:, 0], faces[:, 3] - faces[:, 1])
    norm = np.linalg.norm(n, axis=1)
    norm[norm == 0] = 1.0
    k = np.abs(n @ light) / norm
    out = rgba.copy()
    out[:, :3] = rgba[:, :3] * (0.62 + 0.38 * k)[:, None]
    return out


def set_text_position(text, xyz):
    """Move a text of a 3D axes (``ax.text(x, y, z, ...)``) to ``xyz``, in place.

    Examples
    --------
    >>> from rotlab import plot
    >>> fig, ax = plot.figure3d(pyplot=False)
    >>> t = ax.text(0, 0, 0, "v")
    >>> plot.set_text_position(t, (0.5, 0.0, 1.0))
    >>> [float(c) for c in t.get_position_3d()]
    [0.5, 0.0, 1.0]
    """
    if hasattr(text, "set_position_3d"):
        text.set_position_3d(xyz)
    else:  # matplotlib < 3.7
        text.set_x(xyz[0])
        text.set_y(xyz[1])
        text.set_3d_properties(xyz[2], None)


# --------------------------------------------------------------------------- figures
def setup_axes3d(ax, *, lim=1.25, title=None, labels=("x", "y", "z"), ticks=(-1, 0, 1),
                 view=DEFAULT_VIEW, fontsize=11, zoom=1.1):
    """Make a 3D axes ready for rotations: equal aspect, limits, coloured axis labels.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The axes to set up.
    lim : float, optional
        Every axis runs from ``-lim`` to ``lim``; the box aspect is 1:1:1, so a unit
        length is drawn the same on x, y and z (equal aspect).
    title : str, optional
        Axes title.
    labels : tuple of 3 str or None, optional
        Axis labels, drawn in the axis colours (red, green, blue). ``None`` hides them.
    ticks : sequence of float or None, optional
        Tick positions on all three axes (few ticks keep the figure readable and fast).
    view : (float, float), optional
        (elevation, azimuth) in degrees.
    fontsize : float, optional
        Font size of labels and title (tick labels are two points smaller).
    zoom : float, optional
        Size of the 3D box inside the axes (matplotlib's default 1 leaves wide margins).

    Returns
    -------
    Axes3D
        ``ax`` itself.

    Examples
    --------
    >>> from rotlab import plot
    >>> fig, ax = plot.figure3d(pyplot=False, lim=1.5)
    >>> [float(v) for v in ax.get_xlim()]
    [-1.5, 1.5]
    """
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_box_aspect((1, 1, 1), zoom=zoom)
    ax.set_proj_type("persp", focal_length=2.0)
    ax.computed_zorder = False
    if view is not None:
        ax.view_init(elev=view[0], azim=view[1])
    if ticks is not None:
        ax.set_xticks(ticks)
        ax.set_yticks(ticks)
        ax.set_zticks(ticks)
    ax.tick_params(labelsize=fontsize - 2, pad=-1)
    if labels is not None:
        for axis, text, c in zip((ax.xaxis, ax.yaxis, ax.zaxis), labels, _LETTERS):
            axis.set_label_text(text, color=AXIS_COLORS[c], fontsize=fontsize + 1,
                                fontweight="bold")
            axis.labelpad = -3
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_pane_color((0.96, 0.96, 0.97, 1.0))
        axis._axinfo["grid"]["color"] = (0.82, 0.82, 0.85, 1.0)
        axis._axinfo["grid"]["linewidth"] = 0.6
    if title is not None:
        ax.set_title(title, fontsize=fontsize + 1, pad=0)
    return ax


def figure3d(ncols=1, *, figsize=None, dpi=None, lim=1.25, titles=None, view=DEFAULT_VIEW,
             pyplot=True, ticks=(-1, 0, 1), fontsize=11, zoom=1.1):
    """Create a figure with ``ncols`` 3D axes side by side, each set up by :func:`setup_axes3d`.

    Parameters
    ----------
    ncols : int, optional
        Number of 3D panels in one row.
    figsize : (float, float), optional
        Inches. Default: (5, 5) for one panel, (9, 4.5) for two, (4 * ncols, 4.1) beyond.
    dpi : float, optional
        Dots per inch; default is matplotlib's ``figure.dpi``.
    lim, view, ticks, fontsize, zoom :
        Passed to :func:`setup_axes3d`.
    titles : sequence of str, optional
        One title per panel.
    pyplot : bool, optional
        ``True`` (default) creates the figure through ``matplotlib.pyplot`` so that it is
        shown inline in a notebook; ``False`` creates a standalone
        :class:`matplotlib.figure.Figure` with an Agg canvas (for widgets and tests: it is
        never displayed by itself and never leaks into pyplot's figure list).

    Returns
    -------
    fig : matplotlib.figure.Figure
    ax : Axes3D or list of Axes3D
        One axes if ``ncols == 1``, otherwise a list.
    """
    if figsize is None:
        figsize = {1: (5.0, 5.0), 2: (9.0, 4.5)}.get(ncols, (4.0 * ncols, 4.1))
    if pyplot:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=figsize, dpi=dpi)
    else:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        fig = Figure(figsize=figsize, dpi=dpi if dpi is not None else 72)
        FigureCanvasAgg(fig)
    axes = []
    for i in range(ncols):
        ax = fig.add_subplot(1, ncols, i + 1, projection="3d")
        setup_axes3d(ax, lim=lim, title=None if titles is None else titles[i], view=view,
                     ticks=ticks, fontsize=fontsize, zoom=zoom)
        # no background patch: the figure is white anyway, and an opaque patch of the next
        # panel would paint over this panel's z tick labels and z label
        ax.patch.set_visible(False)
        axes.append(ax)
    # the z tick labels and the z label stick out to the right of each 3D box (by about
    # 2 * fontsize points): a single panel is shifted left a bit; several panels get that
    # room between them and at the right edge, in inches, whatever the figure width
    if ncols == 1:
        left, right, wspace = -0.035, 0.955, 0.0
    else:
        room = (2.0 * fontsize + 8.0) / 72.0
        width = fig.get_figwidth()
        left, right = 0.0, 1.0 - (room + 0.12) / width
        panel = ((right - left) * width - (ncols - 1) * room) / ncols
        wspace = room / panel
    fig.subplots_adjust(left=left, right=right, bottom=0.02,
                        top=0.95 if titles is not None else 0.99, wspace=wspace)
    return fig, axes[0] if ncols == 1 else axes


class LiveFigure:
    """Render a figure again and again, re-drawing only the artists that move.

    The first :meth:`render` draws the whole figure with the moving artists hidden and
    keeps that picture (axes, panes, ticks, labels, static artists) as a background; each
    later call restores the background and draws only the moving artists on top, in the
    same depth order :class:`~mpl_toolkits.mplot3d.axes3d.Axes3D` would use. Call
    :meth:`invalidate` after changing anything static (a title, a legend, the view).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure with an Agg canvas (``figure3d(pyplot=False)``).
    blit : bool, optional
        ``False`` redraws the whole figure every time (slower, for comparison).
    compress_level : int, optional
        zlib level of the PNG (2 is fast and only slightly larger than 6).

    Attributes
    ----------
    render_count : int
        How many times :meth:`render` ran.
    png : bytes
        The last rendered PNG.
    """

    def __init__(self, fig, *, blit=True, compress_level=2):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        if not isinstance(fig.canvas, FigureCanvasAgg):
            FigureCanvasAgg(fig)
        self.figure = fig
        self.blit = bool(blit)
        self.compress_level = compress_level
        self._dynamic = []
        self._background = None
        self.render_count = 0
        self.png = b""

    def add(self, *items):
        """Register handles (anything with ``.artists``) or artists as moving parts."""
        for item in items:
            arts = getattr(item, "artists", None)
            for a in arts if arts is not None else [item]:
                if a not in self._dynamic:
                    self._dynamic.append(a)
                    a.set_animated(self.blit)
        self._background = None
        return self

    def invalidate(self):
        """Forget the cached background (call after changing a static artist)."""
        self._background = None

    def set_blit(self, blit):
        """Switch blitting on or off (off: every render is a full ``canvas.draw()``)."""
        self.blit = bool(blit)
        for a in self._dynamic:
            a.set_animated(self.blit)
        self._background = None

    @property
    def size(self):
        """Width and height of the rendered image in pixels."""
        return self.figure.canvas.get_width_height()

    def _draw_dynamic(self, renderer):
        by_axes = {}
        loose = []
        for a in self._dynamic:
            if not a.get_visible():
                continue
            if a.axes is not None:
                by_axes.setdefault(a.axes, []).append(a)
            else:
                loose.append(a)
        for ax, arts in by_axes.items():
            projectable = [a for a in arts if hasattr(a, "do_3d_projection")]
            if getattr(ax, "computed_zorder", False):
                offset = max(axis.get_zorder() for axis in ax._axis_map.values()) + 1
                for i, a in enumerate(sorted(projectable, key=lambda a: a.do_3d_projection(),
                                             reverse=True)):
                    a.zorder = offset + i
            else:
                for a in projectable:
                    a.do_3d_projection()
            for a in sorted(arts, key=lambda a: a.get_zorder()):
                a.draw(renderer)
        for a in sorted(loose, key=lambda a: a.get_zorder()):
            a.draw(renderer)

    def render(self):
        """Draw the figure and return it as PNG bytes."""
        canvas = self.figure.canvas
        if not self.blit:
            canvas.draw()
        else:
            if self._background is None or self._background[1] != canvas.get_width_height():
                canvas.draw()
                self._background = (canvas.copy_from_bbox(self.figure.bbox),
                                    canvas.get_width_height())
            else:
                canvas.restore_region(self._background[0])
            self._draw_dynamic(canvas.get_renderer())
        self.render_count += 1
        self.png = self._encode()
        return self.png

    def rgba(self):
        """The current canvas as an (h, w, 4) uint8 array (a copy)."""
        return np.array(self.figure.canvas.buffer_rgba())

    def _encode(self):
        return encode_png(self.figure.canvas.buffer_rgba(), self.compress_level)


def _png_chunk(tag, data):
    return (struct.pack(">I", len(data)) + tag + data
            + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))


def encode_png(rgba, compress_level=2):
    """Encode an (h, w, 4) uint8 RGBA buffer as an opaque RGB PNG (fast, no filtering).

    Matplotlib's and Pillow's PNG writers choose a row filter per line, which costs more
    than the plain zlib stream written here; for flat-coloured plots the files are about
    as small. This is why the encoder is kept although Pillow (a matplotlib dependency)
    writes PNGs: issue 17 allowed Pillow if an explorer's redraw stayed within 10 %, and
    it does not. Measured with ``benchmarks/bench_redraw.py`` (2026-12, Pillow 13.0,
    matplotlib 3.11, numpy 2.4, two shared cores; both encoders alternating in one
    process, 120 slider redraws each, the nine explorers with ``renderer="matplotlib"`` at
    80 dpi): a whole redraw (recompute, blit, encode) takes 7-20 ms with this encoder and
    1.23 times as long with Pillow's (median over the explorers; 1.08 to 1.72); the
    encode alone 2.1-8.6 ms here against 4.0-13.2 ms (``compress_level=2`` for both;
    matplotlib's ``print_png`` about 27 ms for 400 x 400 px), and Pillow's files are
    3-13 % larger. The pictures decode to the same pixels.

    Examples
    --------
    >>> import io, numpy as np
    >>> from PIL import Image
    >>> from rotlab.plot import encode_png
    >>> rgba = np.zeros((2, 3, 4), np.uint8); rgba[..., 0] = 255; rgba[..., 3] = 255
    >>> png = encode_png(rgba)
    >>> np.asarray(Image.open(io.BytesIO(png)))[0, 0].tolist()
    [255, 0, 0]
    """
    arr = np.asarray(rgba)
    h, w = arr.shape[:2]
    raw = np.zeros((h, 3 * w + 1), dtype=np.uint8)
    raw[:, 1:].reshape(h, w, 3)[...] = arr[..., :3]
    return (b"\x89PNG\r\n\x1a\n"
            + _png_chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
            + _png_chunk(b"IDAT", zlib.compress(raw.tobytes(), compress_level))
            + _png_chunk(b"IEND", b""))



# --------------------------------------------------------------------------- text alternatives
# Every figure shown in a notebook carries a text alternative computed from what it draws:
# each handle notes itself on its axes (``ax._rotlab_drawn``) and says what it shows, now
# (``describe()``); :func:`describe_figure` adds the titles, texts, lines and legends that
# were drawn without a handle. :func:`figure_bundle` is what a notebook shows for a figure:
# the PNG, an HTML ``<img alt="...">`` of the same PNG (JupyterLab's image renderer ignores
# alt text; its HTML renderer keeps ``alt`` and ``data:`` sources, even untrusted), and the
# description as the plain text. Importing this module registers it for every matplotlib
# figure in a running IPython (:func:`enable_text_alternatives`).
class _Said:
    """Something drawn without a handle of its own (the unit sphere): fixed words."""

    def __init__(self, words, artists):
        self.words, self.artists = words, list(artists)

    def describe(self):
        return self.words


def _note(ax, handle):
    drawn = ax.__dict__.setdefault("_rotlab_drawn", [])
    drawn.append(handle)


def _forget(ax, *handles):
    drawn = ax.__dict__.get("_rotlab_drawn", [])
    ax._rotlab_drawn = [h for h in drawn if all(h is not x for x in handles)]


def _vec(v):
    return shapes.vector_words(v)


def _quote(text):
    return "\u201c" + " ".join(str(text).split()) + "\u201d"


def _span(values):
    a = np.asarray(values, dtype=float)
    a = a[np.isfinite(a)]
    return None if a.size == 0 else (float(a.min()), float(a.max()))


def _num(x):
    t = "0" if abs(x) < 1e-9 else f"{x:.3g}"          # rounding noise (1e-16) is a zero
    return "0" if t == "-0" else t


def _range(axis, lo, hi):
    a, b = _num(lo), _num(hi)
    return f"{axis} = {a}" if a == b else f"{axis} from {a} to {b}"


def describe_axes(ax):
    """What one axes (a panel) of a figure shows, in words (see :func:`describe_figure`)."""
    parts = []
    drawn = list(ax.__dict__.get("_rotlab_drawn", []))
    owned = {id(a) for h in drawn for a in getattr(h, "artists", [])}
    is3d = hasattr(ax, "get_zlim")
    title = ax.get_title() or ax.get_title(loc="left") or ax.get_title(loc="right")
    head = ("3D view" if is3d else "plot") + (f" {_quote(title)}" if title else "")
    if is3d:
        head += f", seen from elevation {ax.elev:.0f}°, azimuth {ax.azim:.0f}°"
    else:
        xl, yl = ax.get_xlabel(), ax.get_ylabel()
        if yl:
            head += f" of {_quote(yl)}"
        if xl:
            head += f" against {_quote(xl)}"
        x0, x1 = ax.get_xlim()
        y0, y1 = ax.get_ylim()
        head += f" ({_range('x', x0, x1)}, {_range('y', y0, y1)})"
    parts.extend(h.describe() for h in drawn)
    legend = ax.get_legend()
    legend_texts = [t.get_text() for t in legend.get_texts()] if legend else []
    unlabelled = 0
    for line in ax.get_lines():
        if id(line) in owned or not line.get_visible():
            continue
        label = line.get_label()
        if label.startswith("_") or not label:
            unlabelled += 1
            continue
        words = f"line {_quote(label)}"
        if not is3d:
            y = _span(line.get_ydata())
            if y is not None:
                words += f" ({_range('y', *y)})"
        parts.append(words)
    if unlabelled:
        parts.append(f"{unlabelled} unlabelled line{'s' if unlabelled > 1 else ''}")
    texts = [t.get_text() for t in ax.texts
             if id(t) not in owned and t.get_visible() and t.get_text().strip()]
    if texts:
        parts.append("labels " + ", ".join(_quote(t) for t in texts))
    if legend_texts:
        parts.append("legend: " + ", ".join(legend_texts))
    return head + (": " + "; ".join(parts) if parts else ": empty")


def describe_figure(fig):
    """A figure's text alternative: what each panel draws, computed from its artists.

    Poses are said as the live scenes say them (:func:`rotlab.shapes.pose_words`); 2D plots
    give their axis labels, ranges and the labelled lines.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab import plot
    >>> fig, ax = plot.figure3d(pyplot=False, titles=["Rz(90°)"])
    >>> f = plot.draw_frame(ax, rotlab.rz(90, degrees=True), labels=("x'", "y'", "z'"))
    >>> plane = plot.draw_airplane(ax, alpha=0.25)
    >>> print(plot.describe_figure(fig))
    3D view “Rz(90°)”, seen from elevation 22°, azimuth -58°: frame x', y', z' turned 90° \
about (0.00, 0.00, 1.00); faint airplane (a ghost) at rest (not turned)
    """
    axes = [a for a in fig.get_axes() if a.get_visible() and a.get_label() != "<colorbar>"]
    sup = fig._suptitle.get_text() if getattr(fig, "_suptitle", None) else ""
    panels = [describe_axes(a) for a in axes]
    if len(panels) == 1:
        body = panels[0]
    else:
        body = f"{len(panels)} panels. " + " ".join(
            f"Panel {i}: {p}." for i, p in enumerate(panels, 1))
    return (f"{_quote(sup)}. " if sup else "") + body


def figure_bundle(fig, png=None):
    """What a notebook shows for ``fig``: ``(data, metadata)`` with a text alternative.

    ``data`` has ``text/html``, an ``<img>`` of the figure's PNG whose ``alt`` is
    :func:`describe_figure` (JupyterLab's HTML renderer keeps ``alt`` and ``data:``
    sources, in untrusted notebooks too; its ``image/png`` renderer drops any alt text),
    and ``text/plain``, the description (what a frontend that shows no HTML prints). The
    PNG is in the bundle once, inside the HTML (no ``image/png`` copy: a notebook keeps
    its size). ``png`` is made here unless given (bytes, base64, or the inline backend's
    retina ``(png, {"width", "height"})`` pair); ``None`` for a figure with nothing drawn.

    Examples
    --------
    >>> from rotlab import plot
    >>> fig, ax = plot.figure3d(pyplot=False)
    >>> frame = plot.draw_frame(ax)
    >>> data, meta = plot.figure_bundle(fig)
    >>> sorted(data), data["text/html"].startswith('<img alt="3D view, seen from')
    (['text/html', 'text/plain'], True)
    >>> meta["text/html"]["alt"] == data["text/plain"]
    True
    """
    import base64
    import html

    if png is None:
        from IPython.core.pylabtools import print_figure

        png = print_figure(fig, "png", bbox_inches="tight")
    size = {}
    if isinstance(png, tuple):                       # the inline backend's retina PNG
        png, size = png[0], dict(png[1] or {})
    if png is None:                                  # a figure with nothing to draw
        return None
    b64 = png if isinstance(png, str) else base64.b64encode(png).decode("ascii")
    words = describe_figure(fig)
    dims = "".join(f' {k}="{int(size[k])}"' for k in ("width", "height") if k in size)
    tag = (f'<img alt="{html.escape(words, quote=True)}"{dims} '
           f'src="data:image/png;base64,{b64}">')
    return {"text/html": tag, "text/plain": words}, {"text/html": {"alt": words}}


def enable_text_alternatives(ip=None):
    """Show every matplotlib figure of the IPython session ``ip`` with its description.

    The inline backend's ``plt.show()`` displays each figure; from now on that display is
    :func:`figure_bundle` of the PNG the session's own PNG formatter makes (so its
    ``%config InlineBackend`` settings hold), published in place of the bare ``image/png``
    (an IPython display formatter for :class:`matplotlib.figure.Figure`). A session with
    no PNG formatter for figures (no inline backend) shows the description. Done when
    :mod:`rotlab.plot` is imported in a kernel; returns whether it was.
    """
    try:
        from IPython import get_ipython
        from IPython.display import publish_display_data
    except ImportError:                              # pragma: no cover - no IPython
        return False
    ip = ip or get_ipython()
    if ip is None or not hasattr(ip, "display_formatter"):
        return False
    formatters = ip.display_formatter.formatters

    def show(fig):
        try:        # matplotlib_inline re-registers its printer at each backend set-up
            make = formatters["image/png"].lookup_by_type(Figure)
        except KeyError:
            make = None
        bundle = figure_bundle(fig, make(fig)) if make is not None else None
        # no PNG to show (no inline backend, or nothing drawn): the words alone
        publish_display_data(*(bundle or ({"text/plain": describe_figure(fig)}, {})))

    ip.display_formatter.ipython_display_formatter.for_type(Figure, show)
    return True

# --------------------------------------------------------------------------- arrows
class Arrow3D:
    """An arrow: a shaft (``Line3D``) and a cone head (``Poly3DCollection``).

    Attributes
    ----------
    shaft : mpl_toolkits.mplot3d.art3d.Line3D
    head : mpl_toolkits.mplot3d.art3d.Poly3DCollection
    color : str
    start, end : ndarray, shape (3,)
    """

    _SIDES = 10

    def __init__(self, ax, start, end, *, color, lw=2.5, head=0.12, alpha=1.0, zorder=3,
                 linestyle="-"):
        self.ax = ax
        self.color = color
        self.head_length = head
        self._rgba = np.array(mcolors.to_rgba(color, alpha))
        (self.shaft,) = ax.plot([0, 1], [0, 0], [0, 0], color=color, lw=lw, alpha=alpha,
                                solid_capstyle="round", linestyle=linestyle, zorder=zorder)
        self.head = Poly3DCollection(np.zeros((self._SIDES, 4, 3)), facecolors=color,
                                     edgecolors="none", zorder=zorder + 0.01)
        ax.add_collection3d(self.head)
        self.artists = [self.shaft, self.head]
        self.update(start, end)
        _note(ax, self)

    def describe(self):
        """This arrow in words, for the figure's text alternative."""
        return f"arrow from {_vec(self.start)} to {_vec(self.end)}"

    def update(self, start, end):
        """Move the arrow to go from ``start`` to ``end``."""
        self.start = np.asarray(start, dtype=float)
        self.end = np.asarray(end, dtype=float)
        g = shapes.arrow_geometry(self.start, self.end, self.head_length, self._SIDES)
        self.shaft.set_data_3d(*g["shaft"].T)
        if g["faces"] is None:
            self.head.set_visible(False)
            return
        self.head.set_visible(True)
        self.head.set_verts(g["faces"])
        rgba = np.repeat(self._rgba[None], self._SIDES, axis=0)
        self.head.set_facecolor(_shade(rgba, g["faces"], _light_vector(self.ax)))


def draw_arrow(ax, start, end, *, color, lw=2.5, head=0.12, alpha=1.0, zorder=3,
               linestyle="-"):
    """Draw an arrow from ``start`` to ``end``; returns an :class:`Arrow3D` handle."""
    return Arrow3D(ax, start, end, color=color, lw=lw, head=head, alpha=alpha, zorder=zorder,
                   linestyle=linestyle)


class Frame:
    """Three labelled arrows along the columns of a rotation (or any 3x3) matrix.

    Attributes
    ----------
    arrows : list of Arrow3D
        The x, y and z arrows, coloured red, green and blue by default.
    texts : list of matplotlib.text.Text
        Their labels.
    R : ndarray, shape (3, 3)
        The current matrix; arrow ``i`` points along column ``R[:, i]``.
    """

    def __init__(self, ax, R=None, *, origin=(0, 0, 0), length=1.0, labels=("x", "y", "z"),
                 colors=None, lw=2.5, alpha=1.0, linestyle="-", fontsize=12, zorder=3,
                 head=0.12):
        self.ax = ax
        self.length = float(length)
        colors = colors or [AXIS_COLORS[c] for c in _LETTERS]
        self.arrows = [Arrow3D(ax, (0, 0, 0), (1, 0, 0), color=c, lw=lw, alpha=alpha,
                               zorder=zorder, linestyle=linestyle, head=head) for c in colors]
        self.texts = []
        if labels is not None:
            for text, c in zip(labels, colors):
                self.texts.append(ax.text(0, 0, 0, text, color=c, fontsize=fontsize,
                                          fontweight="bold", ha="center", va="center",
                                          alpha=alpha, zorder=zorder + 0.5))
        self.artists = [a for arrow in self.arrows for a in arrow.artists] + self.texts
        self.labels = None if labels is None else tuple(labels)
        _forget(ax, *self.arrows)
        _note(ax, self)
        self.update(R, origin=origin)

    def describe(self):
        """This frame in words: its labels and its orientation."""
        name = f"frame {', '.join(self.labels)}" if self.labels else "unlabelled frame"
        if np.any(np.abs(self.origin) > 1e-9):
            name += f" at {_vec(self.origin)}"
        return shapes.pose_words(name, self.R)

    def update(self, R=None, origin=None):
        """Point the arrows along the columns of ``R`` (identity if None)."""
        self.R = shapes.as_matrix(R)
        if origin is not None:
            self.origin = np.asarray(origin, dtype=float)
        for i, arrow in enumerate(self.arrows):
            arrow.update(self.origin, self.origin + self.length * self.R[:, i])
        for i, text in enumerate(self.texts):
            set_text_position(text, self.origin + (self.length + 0.13) * self.R[:, i])


def draw_frame(ax, R=None, *, origin=(0, 0, 0), length=1.0, labels=("x", "y", "z"),
               colors=None, lw=2.5, alpha=1.0, linestyle="-", fontsize=12, zorder=3,
               head=0.12):
    """Draw a coordinate frame: x, y, z arrows (red, green, blue) along the columns of R.

    Parameters
    ----------
    ax : Axes3D
    R : array_like, shape (3, 3), optional
        Orientation of the frame (identity: the world frame). Any 3x3 matrix is drawn,
        so a matrix that is not a rotation shows up as a sheared frame.
    origin : array_like, shape (3,), optional
    length : float, optional
        Arrow length.
    labels : tuple of 3 str or None, optional
        Text at the arrow tips, e.g. ``("x'", "y'", "z'")``.
    colors : sequence of 3 colours, optional
        Default :data:`AXIS_COLORS`; :data:`LIGHT_AXIS_COLORS` suits a reference frame.
    lw, alpha, linestyle, fontsize, zorder, head :
        Styling (``head`` is the cone length).

    Returns
    -------
    Frame
        Call ``frame.update(R)`` to turn it in place.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import plot
    >>> fig, ax = plot.figure3d(pyplot=False)
    >>> f = plot.draw_frame(ax, labels=("x'", "y'", "z'"))
    >>> len(f.arrows), [t.get_text() for t in f.texts]
    (3, ["x'", "y'", "z'"])
    """
    return Frame(ax, R, origin=origin, length=length, labels=labels, colors=colors, lw=lw,
                 alpha=alpha, linestyle=linestyle, fontsize=fontsize, zorder=zorder,
                 head=head)


# --------------------------------------------------------------------------- bodies

class Body:
    """A rigid polygon model (airplane, camera) drawn as one ``Poly3DCollection``.

    Attributes
    ----------
    collection : mpl_toolkits.mplot3d.art3d.Poly3DCollection
    base_faces : ndarray, shape (n, 4, 3)
        The model in its body frame, already scaled.
    faces : ndarray, shape (n, 4, 3)
        The faces as drawn: ``base_faces @ R.T``, i.e. every vertex ``v`` becomes ``R v``.
    R : ndarray, shape (3, 3)
    """

    def __init__(self, ax, faces, colors, R=None, *, scale=1.0, alpha=1.0, edgecolor="0.25",
                 lw=0.4, zorder=2.5, origin=(0, 0, 0)):
        self.ax = ax
        self.base_faces = np.asarray(faces, dtype=float) * float(scale)
        self.origin = np.asarray(origin, dtype=float)
        self._rgba = np.array([mcolors.to_rgba(c, alpha) for c in colors])
        self.collection = Poly3DCollection(self.base_faces, facecolors=self._rgba,
                                           edgecolors=mcolors.to_rgba(edgecolor, alpha),
                                           linewidths=lw, zorder=zorder)
        ax.add_collection3d(self.collection)
        self.artists = [self.collection]
        self.name = "body"
        self.faint = alpha < 0.5
        _note(ax, self)
        self.update(R)

    def describe(self):
        """This body in words: its name and its pose (a faint one is called a ghost)."""
        name = f"faint {self.name} (a ghost)" if self.faint else self.name
        return shapes.pose_words(name, self.R)

    def update(self, R=None):
        """Draw the model turned by ``R`` (any 3x3 matrix: a non-rotation distorts it)."""
        self.R = shapes.as_matrix(R)
        self.faces = self.base_faces @ self.R.T + self.origin
        self.collection.set_verts(self.faces)
        self.collection.set_facecolor(_shade(self._rgba, self.faces, _light_vector(self.ax)))


def draw_airplane(ax, R=None, *, scale=0.75, nose="x", up="z", alpha=1.0, edgecolor="0.25",
                  lw=0.4, zorder=2.5, origin=(0, 0, 0)):
    """Draw the airplane of :func:`airplane_model` turned by ``R``.

    Parameters
    ----------
    ax : Axes3D
    R : array_like, shape (3, 3), optional
        Orientation (identity: nose along ``nose``, fin along ``up``).
    scale : float, optional
        Half the length of the airplane.
    nose, up : str, optional
        Body axes of the nose and the fin, see :func:`airplane_model`.
    alpha : float, optional
        Transparency (e.g. 0.25 for a "ghost" keyframe).
    edgecolor, lw, zorder, origin :
        Styling and position.

    Returns
    -------
    Body
        ``body.update(R)`` turns it in place.
    """
    faces, colors = airplane_model(nose, up)
    body = Body(ax, faces, colors, R, scale=scale, alpha=alpha, edgecolor=edgecolor, lw=lw,
                zorder=zorder, origin=origin)
    body.name = "airplane"
    return body


def draw_camera(ax, R=None, *, scale=0.6, alpha=1.0, edgecolor="0.2", lw=0.4, zorder=2.5,
                origin=(0, 0, 0)):
    """Draw the camera of :func:`camera_model` (looks along -z, up +y) turned by ``R``.

    Returns
    -------
    Body
    """
    faces, colors = camera_model()
    body = Body(ax, faces, colors, R, scale=scale, alpha=alpha, edgecolor=edgecolor, lw=lw,
                zorder=zorder, origin=origin)
    body.name = "camera"
    return body


# --------------------------------------------------------------------------- axis-angle
class AxisAngle:
    """A rotation axis through the origin and an arc showing the angle around it.

    Attributes
    ----------
    axis_arrow : Arrow3D
        The axis, pointing along ``n``; a dashed line continues it through the origin.
    arc : Line3D
        Circle arc around the axis from the reference direction ``s`` (the lecture's
        eq. 13) through ``angle``, counter-clockwise seen from the tip of ``n``
        (right-hand rule); a cone at its end shows the direction.
    spokes : Line3D
        Two thin radii from the axis to the ends of the arc.
    text : Text
        ``"<label>, 60°"`` just beyond the tip of the axis.
    """

    def __init__(self, ax, axis, angle, *, degrees=False, length=1.35, radius=0.45,
                 height=0.6, color=AXIS_COLOR, label="n", zorder=2.8, fontsize=11):
        self.ax = ax
        self.length, self.radius, self.height = length, radius, height
        self.label = label
        (self.back,) = ax.plot([0, 0], [0, 0], [0, 0], color=color, lw=1.5, linestyle="--",
                               zorder=zorder)
        self.axis_arrow = Arrow3D(ax, (0, 0, 0), (0, 0, 1), color=color, lw=2.0, head=0.14,
                                  zorder=zorder)
        (self.arc,) = ax.plot([0, 0], [0, 0], [0, 0], color=color, lw=2.2, zorder=zorder)
        (self.spokes,) = ax.plot([0, 0], [0, 0], [0, 0], color=color, lw=0.9, alpha=0.7,
                                 zorder=zorder)
        self.arc_head = Arrow3D(ax, (0, 0, 0), (0, 0, 1), color=color, lw=0.0, head=0.11,
                                zorder=zorder)
        self.arc_head.shaft.set_visible(False)
        self.text = ax.text(0, 0, 0, "", color=color, fontsize=fontsize, ha="center",
                            va="center", zorder=zorder + 0.5,
                            bbox=dict(boxstyle="round,pad=0.15", facecolor="white",
                                      edgecolor="none", alpha=0.75))
        self.artists = ([self.back] + self.axis_arrow.artists + [self.arc, self.spokes]
                        + [self.arc_head.head, self.text])
        _forget(ax, self.axis_arrow, self.arc_head)
        _note(ax, self)
        self.update(axis, angle, degrees=degrees)

    def describe(self):
        """The axis and the arc in words."""
        name = f"rotation axis {self.label}" if self.label else "rotation axis"
        return (f"{name} along {_vec(self.axis)} with an arc of "
                f"{np.degrees(self.angle):.0f}° around it")

    def update(self, axis, angle, degrees=False):
        """Show the rotation by ``angle`` about ``axis`` (need not be unit, not zero)."""
        g = axis_angle_geometry(axis, angle, degrees=degrees, length=self.length,
                                radius=self.radius, height=self.height)
        n = g["axis"]
        self.axis, self.angle = n, g["angle"]
        self.back.set_data_3d(*g["back"].T)
        self.axis_arrow.update(np.zeros(3), g["tip"])
        self.arc.set_data_3d(*g["arc"].T)
        self.spokes.set_data_3d(*g["spokes"].T)
        if g["head"] is not None:
            self.arc_head.head.set_visible(True)
            self.arc_head.update(*g["head"])
            self.arc_head.shaft.set_visible(False)
        else:
            self.arc_head.head.set_visible(False)
        # the text starts just beyond the tip and runs away from the axis on screen, so it
        # does not cover a frame label lying along the same axis
        ha, va = shapes.away_alignment(n, self.ax.elev, self.ax.azim)
        self.text.set_horizontalalignment(ha)
        self.text.set_verticalalignment(va)
        set_text_position(self.text, g["text_at"])
        self.text.set_text(shapes.axis_angle_label(self.label, self.angle))


def draw_axis_angle(ax, axis, angle, *, degrees=False, length=1.35, radius=0.45, height=0.6,
                    color=AXIS_COLOR, label="n", zorder=2.8, fontsize=11):
    """Draw a rotation axis and the arc of the rotation angle around it.

    Parameters
    ----------
    ax : Axes3D
    axis : array_like, shape (3,)
        Rotation axis (normalised here; must not be zero).
    angle : float
        Rotation angle, radians unless ``degrees=True``; the arc turns by the right-hand
        rule around ``axis`` starting at the lecture's second basis vector ``s`` (eq. 13).
    length : float, optional
        Length of the drawn axis arrow.
    radius, height : float, optional
        Radius of the arc and where along the axis its centre sits.
    color, label, zorder, fontsize :
        Styling; ``label`` prefixes the angle text (``"n, 45°"``).

    Returns
    -------
    AxisAngle
        ``handle.update(axis, angle)`` moves it in place.
    """
    return AxisAngle(ax, axis, angle, degrees=degrees, length=length, radius=radius,
                     height=height, color=color, label=label, zorder=zorder, fontsize=fontsize)


# --------------------------------------------------------------------------- sphere
def draw_unit_sphere(ax, *, meridians=12, parallels=7, color="0.55", alpha=0.25, lw=0.6,
                     zorder=1):
    """Draw a faint wireframe unit sphere; returns its ``Line3DCollection`` (static).

    Examples
    --------
    >>> from rotlab import plot
    >>> fig, ax = plot.figure3d(pyplot=False)
    >>> wire = plot.draw_unit_sphere(ax, meridians=8, parallels=5)
    >>> wire.get_alpha()
    0.25
    """
    segs = shapes.sphere_lines(meridians, parallels)
    coll = Line3DCollection(segs, colors=color, linewidths=lw, alpha=alpha, zorder=zorder)
    ax.add_collection3d(coll)
    _note(ax, _Said("a wireframe unit sphere", [coll]))
    return coll


class SpherePath:
    """A polyline (e.g. on the unit sphere) with an optional dot at its last point.

    Attributes
    ----------
    line : Line3D
    dot : Line3D or None
        A single marker at the last point.
    points : ndarray, shape (n, 3)
    """

    def __init__(self, ax, points, *, color="k", lw=2.0, label=None, endpoint=True,
                 zorder=3.5, linestyle="-", alpha=1.0, markersize=7):
        (self.line,) = ax.plot([0, 0], [0, 0], [0, 0], color=color, lw=lw, label=label,
                               zorder=zorder, linestyle=linestyle, alpha=alpha)
        self.dot = None
        self.artists = [self.line]
        if endpoint:
            (self.dot,) = ax.plot([0], [0], [0], "o", color=color, markersize=markersize,
                                  markeredgecolor="white", markeredgewidth=1.0,
                                  zorder=zorder + 0.1, alpha=alpha)
            self.artists.append(self.dot)
        self.label = label
        _note(ax, self)
        self.update(points)

    def describe(self):
        """The path in words: its label, where it starts and ends."""
        name = f"path {_quote(self.label)}" if self.label else "a path"
        p = self.points
        if len(p) == 1:
            return f"{name}: one point at {_vec(p[0])}"
        end = " (marked with a dot)" if self.dot is not None else ""
        on = " on the unit sphere" if np.allclose(np.linalg.norm(p, axis=1), 1, atol=1e-3) else ""
        return f"{name}{on} of {len(p)} points from {_vec(p[0])} to {_vec(p[-1])}{end}"

    def update(self, points):
        """Replace the path by ``points`` (shape (n, 3))."""
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        self.points = pts
        self.line.set_data_3d(*pts.T)
        if self.dot is not None:
            self.dot.set_data_3d(pts[-1:, 0], pts[-1:, 1], pts[-1:, 2])


def draw_sphere_path(ax, points, *, color="k", lw=2.0, label=None, endpoint=True, zorder=3.5,
                     linestyle="-", alpha=1.0, markersize=7):
    """Draw a path of points (typically on the unit sphere); returns a :class:`SpherePath`.

    Parameters
    ----------
    ax : Axes3D
    points : array_like, shape (n, 3)
    color, lw, label, linestyle, alpha, markersize, zorder :
        Styling; ``label`` appears in ``ax.legend()``.
    endpoint : bool, optional
        Mark the last point with a dot (e.g. the current position of a moving point).
    """
    return SpherePath(ax, points, color=color, lw=lw, label=label, endpoint=endpoint,
                      zorder=zorder, linestyle=linestyle, alpha=alpha, markersize=markersize)


# --------------------------------------------------------------------------- gimbal
class Gimbal:
    """Three nested rings turned by the three Euler angles of a sequence.

    The outer ring turns about its fixed axis, carries the middle ring's pivots, which
    carries the inner ring's pivots; the object sits in the inner ring. Ring ``i`` lies in
    the plane spanned by its own rotation axis and the next ring's pivot axis, so at gimbal
    lock (middle angle +-90 deg for Tait-Bryan, 0/180 deg for proper Euler sequences) the
    outer and middle rings lie in one plane and the outer and inner axes are parallel.

    Each ring is drawn in the colour of its rotation axis (x red, y green, z blue); when a
    proper Euler sequence uses an axis twice, the inner ring gets a darker shade.

    Attributes
    ----------
    rings : list of (Line3D, Line3D)
        For outer, middle, inner: the half behind the centre and the half in front (drawn
        behind and in front of the object).
    colors : list of str
        Ring colours, outer to inner.
    axes_letters : str
        Rotation axes of the rings, outer to inner (e.g. ``"zyx"`` for extrinsic ``"xyz"``).
    frames : ndarray, shape (3, 3, 3)
        :func:`gimbal_frames` of the current angles.
    """

    def __init__(self, ax, angles, seq, *, degrees=False, radii=(1.0, 0.86, 0.72), lw=5.0,
                 zorder_back=1.5, zorder_front=3.8, n=97):
        self.ax = ax
        self.radii = radii
        self._n = n
        self.rings = []
        for _ in range(3):
            (back,) = ax.plot([0, 0], [0, 0], [0, 0], lw=lw, zorder=zorder_back,
                              solid_capstyle="butt", alpha=0.55)
            (front,) = ax.plot([0, 0], [0, 0], [0, 0], lw=lw, zorder=zorder_front,
                               solid_capstyle="butt")
            self.rings.append((back, front))
        self.artists = [a for pair in self.rings for a in pair]
        _note(ax, self)
        self.update(angles, seq, degrees=degrees)

    def describe(self):
        """The gimbal in words: its sequence, ring axes and whether it is locked."""
        a = self.ring_axes()
        locked = bool(np.isclose(abs(a[0] @ a[2]), 1.0, atol=1e-6))
        deg = ", ".join(f"{v:.0f}°" for v in np.degrees(self.angles))
        return (f"gimbal of sequence {self.seq!r} at angles ({deg}): three rings turning "
                f"about {', '.join(self.axes_letters)} (outer to inner)"
                + (", in gimbal lock (outer and inner axes parallel)" if locked else ""))

    def ring_axes(self):
        """Unit rotation axes of the outer, middle and inner ring, as rows (3, 3)."""
        idx = ["xyz".index(c) for c in self.axes_letters]
        return np.stack([self.frames[i][:, idx[i]] for i in range(3)])

    def ring_normals(self):
        """Unit normals of the planes of the outer, middle and inner ring (3, 3)."""
        return np.stack([np.cross(u, v) for u, v in self._planes])

    def update(self, angles, seq=None, degrees=False):
        """Turn the rings to ``angles`` (and optionally switch to another sequence)."""
        rings = gimbal_rings(angles, self.seq if seq is None else seq, degrees=degrees,
                             radii=self.radii)
        if seq is not None:
            self.seq = seq
        a = np.asarray(angles, dtype=float)
        self.angles = np.radians(a) if degrees else a
        self.axes_letters = rings["letters"]
        self.frames = rings["frames"]
        self.colors = colors = rings["colors"]
        self._planes = [(P[:, 0], P[:, 1]) for P in rings["planes"]]
        eye = _eye_vector(self.ax)
        for i, pts in enumerate(shapes.gimbal_ring_lines(rings, self._n)):
            # matplotlib has no depth buffer: the half of the ring behind the centre is drawn
            # behind the object, the half in front of it in front
            front = pts @ eye >= 0
            # grow each half by one point so that the halves meet without a gap
            grow_f = front | np.roll(front, 1) | np.roll(front, -1)
            grow_b = ~front | np.roll(~front, 1) | np.roll(~front, -1)
            back_pts = np.where(grow_b[:, None], pts, np.nan)
            front_pts = np.where(grow_f[:, None], pts, np.nan)
            back, fr = self.rings[i]
            back.set_data_3d(*back_pts.T)
            fr.set_data_3d(*front_pts.T)
            back.set_color(colors[i])
            fr.set_color(colors[i])


def draw_gimbal(ax, angles, seq, *, degrees=False, radii=(1.0, 0.86, 0.72), lw=5.0,
                zorder_back=1.5, zorder_front=3.8):
    """Draw a three-ring gimbal for the Euler sequence ``seq`` at ``angles``.

    Parameters
    ----------
    ax : Axes3D
    angles : array_like, shape (3,)
        The three Euler angles, in the order of ``seq``.
    seq : str
        One of the 12 sequences (upper case intrinsic, lower case extrinsic).
    degrees : bool, optional
    radii : (float, float, float), optional
        Outer, middle, inner ring radius.
    lw : float, optional
        Ring line width in points.

    Returns
    -------
    Gimbal
        ``gimbal.update(angles, seq=None)`` turns it in place.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlab import plot
    >>> fig, ax = plot.figure3d(pyplot=False)
    >>> g = plot.draw_gimbal(ax, [30, 90, 10], "XYZ", degrees=True)   # gimbal lock
    >>> a = g.ring_axes()
    >>> bool(np.isclose(abs(a[0] @ a[2]), 1.0))   # outer and inner axes are parallel
    True
    """
    return Gimbal(ax, angles, seq, degrees=degrees, radii=radii, lw=lw,
                  zorder_back=zorder_back, zorder_front=zorder_front)


enable_text_alternatives()
