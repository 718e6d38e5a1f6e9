"""The matplotlib renderer: an explorer's 3D view as PNG images drawn in the kernel.

:class:`MatplotlibPanel` is one 3D axes of a figure made by :func:`rotlab.plot.figure3d`:
the methods of the description :class:`rotlab.scene.panel.Panel`, each drawing with a
:mod:`rotlab.plot` handle (which takes its geometry from :mod:`rotlab.shapes`) and
registering its artists as moving parts of a :class:`rotlab.plot.LiveFigure`, so that a
redraw re-draws only them (blitting) and encodes one PNG. For environments without WebGL:
``renderer="matplotlib"`` in any explorer.

This module imports :mod:`rotlab.plot`, :mod:`rotlab.shapes` and :mod:`rotlab.scene.panel`,
never the other renderer (:mod:`rotlab.scene.three`) nor anywidget.
"""

from __future__ import annotations

import matplotlib.colors as mcolors
import numpy as np

from rotlab import plot, shapes, style

from .panel import Handle, Panel

__all__ = ["MatplotlibPanel"]

_MIRRORED = ("R", "start", "end", "points", "axis", "angle", "frames", "colors",
             "axes_letters")


def _mirror(handle, inner):
    """Copy the pose attributes of a :mod:`rotlab.plot` handle onto our handle."""
    for key in _MIRRORED:
        if hasattr(inner, key):
            setattr(handle, key, getattr(inner, key))


def _mpl_visible(artists):
    def set_(flag):
        for a in artists:
            a.set_visible(flag)
    return set_


class MatplotlibPanel(Panel):
    """One 3D axes drawn by :mod:`rotlab.plot`: the methods of :class:`rotlab.scene.panel.Panel`."""

    def __init__(self, ax, live):
        self.ax = ax
        self.live = live
        self._legend = []

    def _wrap(self, h, update=None):
        self.live.add(h)
        handle = Handle(None, _mpl_visible(h.artists), artists=h.artists, inner=h)
        inner_update = update or h.update

        def mirrored(*args, **kwargs):
            inner_update(*args, **kwargs)
            _mirror(handle, h)
        handle._update = mirrored
        _mirror(handle, h)
        return handle

    def body(self, faces, colors, R=None, *, scale=1.0, alpha=1.0, grab=False, edges=None,
             name=None):
        ghost = alpha < 1
        h = plot.Body(self.ax, faces, colors, R, scale=scale, alpha=alpha,
                      lw=0.2 if ghost else 0.4, zorder=2.0 if ghost else 2.5)
        return self._wrap(h)

    def frame(self, R=None, *, labels=("x", "y", "z"), colors=None, length=1.0, world=False):
        if world:     # static: part of the cached background
            h = plot.draw_frame(self.ax, R, colors=[style.LIGHT_AXIS_COLORS[c] for c in "xyz"],
                                labels=None, lw=1.6, length=length, zorder=1.2, head=0.09)
            handle = Handle(h.update, _mpl_visible(h.artists), artists=h.artists, inner=h)
            handle.R = h.R
            return handle
        h = plot.draw_frame(self.ax, R, labels=labels, colors=colors, length=length)
        return self._wrap(h)

    def arrow(self, start, end, *, color, width=2.0, head=0.12):
        return self._wrap(plot.draw_arrow(self.ax, start, end, color=color, lw=width,
                                          head=head, zorder=3.8))

    def text(self, xyz, string, *, color="#222222", size=0.15):
        t = self.ax.text(*np.asarray(xyz, dtype=float), string, color=color, fontsize=12,
                         ha="center", va="center", zorder=4,
                         bbox=dict(boxstyle="round,pad=0.15", facecolor="white",
                                   edgecolor="none", alpha=0.8))
        self.live.add(t)

        def update(xyz=None, string=None, away=None):
            if away is not None:      # run away from the origin along ``away`` on the screen
                ha, va = shapes.away_alignment(away, self.ax.elev, self.ax.azim)
                t.set_horizontalalignment(ha)
                t.set_verticalalignment(va)
            if xyz is not None:
                plot.set_text_position(t, np.asarray(xyz, dtype=float))
            if string is not None:
                t.set_text(string)
        return Handle(update, _mpl_visible([t]), artists=[t], inner=t)

    def path(self, points, *, color="#000000", width=2.0, dashed=False, alpha=1.0,
             endpoint=False, dot=0.045):
        h = plot.draw_sphere_path(self.ax, points, color=color, lw=width,
                                  linestyle="--" if dashed else "-", alpha=alpha,
                                  endpoint=endpoint, markersize=6)
        return self._wrap(h)

    def points(self, points, *, color="#000000", size=0.05):
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        (line,) = self.ax.plot(*pts.T, "o", color=color, markersize=180 * size,
                               markeredgecolor="white", zorder=3.6)
        self.live.add(line)

        handle = Handle(None, _mpl_visible([line]), artists=[line], inner=line)

        def update(points):
            handle.points = np.asarray(points, dtype=float).reshape(-1, 3)
            line.set_data_3d(*handle.points.T)
        handle._update = update
        update(pts)
        return handle

    def unit_sphere(self, *, meridians=12, parallels=7):
        coll = plot.draw_unit_sphere(self.ax, meridians=meridians, parallels=parallels)
        return Handle(lambda: None, _mpl_visible([coll]), artists=[coll], inner=coll)

    def axis_angle(self, axis, angle, *, degrees=False, length=1.35, radius=0.45, height=0.6,
                   color=style.AXIS_COLOR, label="n"):
        h = plot.draw_axis_angle(self.ax, axis, angle, degrees=degrees, length=length,
                                 radius=radius, height=height, color=color, label=label)
        handle = self._wrap(h)
        handle.label = label

        def update(axis, angle, degrees=False):
            h.label = handle.label
            h.update(axis, angle, degrees=degrees)
            handle.axis, handle.angle = h.axis, h.angle
        handle._update = update
        handle.axis, handle.angle = h.axis, h.angle
        return handle

    def gimbal(self, angles, seq, *, degrees=False, radii=(1.0, 0.86, 0.72)):
        h = plot.draw_gimbal(self.ax, angles, seq, degrees=degrees, radii=radii)
        handle = self._wrap(h)

        def update(angles, seq=None, degrees=False):
            h.update(angles, seq, degrees=degrees)
            handle.frames, handle.colors, handle.axes_letters = h.frames, h.colors, \
                h.axes_letters
        handle._update = update
        handle.frames, handle.colors, handle.axes_letters = h.frames, h.colors, h.axes_letters
        handle.ring_axes, handle.ring_normals = h.ring_axes, h.ring_normals
        return handle

    def title(self, text, color=None):
        t = self.ax.title
        if t.get_text() != text or (color is not None
                                    and not mcolors.same_color(t.get_color(), color)):
            t.set_text(text)
            if color is not None:
                t.set_color(color)
            self.live.invalidate()

    def legend(self, rows):
        fig = self.ax.figure
        # inside the figure even where the zoomed 3D axes reach past its left edge
        x0 = max(self.ax.get_position().x0, 0.0) + 0.01
        while len(self._legend) < len(rows):
            i = len(self._legend)
            self._legend.append(fig.text(x0, 0.985 - 0.055 * i, "", fontsize=11,
                                         fontweight="bold", va="top", ha="left", zorder=5,
                                         bbox=dict(boxstyle="square,pad=0.12",
                                                   facecolor="white", edgecolor="none",
                                                   alpha=0.9)))
        changed = False
        for text, (string, color) in zip(self._legend, rows):
            if text.get_text() != string or not mcolors.same_color(text.get_color(), color):
                text.set_text(string)
                text.set_color(color)
                changed = True
        if changed:
            self.live.invalidate()
