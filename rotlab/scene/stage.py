"""The stage: an explorer's 3D view, for either renderer.

:func:`stage` makes the panels of a view (``ncols`` side by side) and the widget that shows
them, for ``renderer="three"`` (a live :class:`rotlab.scene.three.Scene`, WebGL) or
``renderer="matplotlib"`` (PNG images drawn in the kernel by :mod:`rotlab.plot`); the
explorer then describes its scene through ``stage.panels`` (the methods of
:class:`rotlab.scene.panel.Panel`) and calls :meth:`Stage.render` after each change. The
explorer code is the same for both renderers.

This is the one module that knows both renderers (:mod:`rotlab.scene.three` and
:mod:`rotlab.scene.mpl`); adding a renderer means a branch here.
"""

from __future__ import annotations

import ipywidgets as W

from rotlab import plot, shapes

from .mpl import MatplotlibPanel
from .three import Scene, ThreePanel

__all__ = ["Stage", "stage", "RENDERERS", "KEYS_HINT"]

#: The two ways of drawing an explorer's 3D view.
RENDERERS = ("three", "matplotlib")
#: The hint line of a scene: what the mouse and the keys do (js/src/scene.js).
KEYS_HINT = "drag or arrow keys: turn the view · wheel or + / −: zoom · 0: reset view"


class Stage:
    """The panels of an explorer's 3D view and the widget that shows them.

    Attributes
    ----------
    renderer : {"three", "matplotlib"}
    panels : list of ThreePanel or MatplotlibPanel
    widget : Scene or ipywidgets.Image
        What the explorer puts in its layout.
    scene : Scene or None
    figure, live, image : matplotlib objects (``renderer="matplotlib"``), else None
    render_count : int
        How many times :meth:`render` sent a new picture (or new poses).
    """

    def __init__(self, renderer, panels, widget, *, scene=None, figure=None, live=None):
        self.renderer = renderer
        self.panels = panels
        self.widget = widget
        self.scene = scene
        self.figure = figure
        self.live = live
        self.image = widget if live is not None else None
        self.render_count = 0

    @classmethod
    def from_live(cls, live):
        """A matplotlib stage around a figure drawn by hand (a :class:`plot.LiveFigure`)."""
        pw, ph = live.size
        image = W.Image(format="png", width=pw, height=ph,
                        layout=W.Layout(width=f"{pw}px", max_width="100%", height="auto",
                                        flex="0 0 auto"))
        panels = [MatplotlibPanel(ax, live) for ax in live.figure.axes
                  if hasattr(ax, "get_zlim")]
        return cls("matplotlib", panels, image, figure=live.figure, live=live)

    def render(self):
        """Send what changed: the poses (three) or a new PNG (matplotlib)."""
        if self.scene is not None:
            self.scene.flush()
        else:
            self.widget.value = self.live.render()
        self.render_count += 1


def stage(renderer="three", ncols=1, *, titles=None, width=None, height=None, dpi=80,
          view=shapes.DEFAULT_VIEW, up="z", zoom=1.1, figsize=None, hint=None):
    """Make the 3D view of an explorer: ``ncols`` panels side by side.

    Parameters
    ----------
    renderer : {"three", "matplotlib"}
        ``"three"``: a live :class:`Scene` (WebGL); ``"matplotlib"``: PNG images drawn in
        the kernel by :mod:`rotlab.plot`.
    ncols : int
    titles : list of str, optional
    width, height : int, optional
        Size in pixels of the whole view (three); default 560 x 400 for one panel.
    dpi, figsize, zoom : matplotlib options.
    view : (float, float)
        Home (elevation, azimuth) in degrees.
    up : {"z", "y"}
        Screen-up world axis (three; matplotlib always shows z up).

    Returns
    -------
    Stage
    """
    if renderer not in RENDERERS:
        raise ValueError(f"renderer: expected one of {', '.join(map(repr, RENDERERS))}, "
                         f"got {renderer!r}")
    if up not in ("z", "y"):
        raise ValueError(f"up: expected 'z' or 'y', got {up!r}")
    titles = list(titles) if titles is not None else [""] * ncols
    if renderer == "three":
        # at most 560 (+2 border) wide, and narrower where the output area is (the scene
        # shrinks with its container, keeping its ratio: 200% zoom, the file browser open)
        w = width or (560 if ncols <= 3 else 200 * ncols)
        h = height or {1: 400, 2: 330, 3: 260}.get(ncols, 260)
        # a narrower panel needs the camera further away to fit the unit-size objects
        dist = 6.0 / zoom * max(1.0, (h / (w / ncols)) ** 0.5)
        sc = Scene(panels=[{"title": t} for t in titles], width=w, height=h, up=up,
                   view=list(view), distance=dist,
                   hint=hint or KEYS_HINT,
                   layout=W.Layout(width="100%", max_width=f"{w + 2}px", flex="0 1 auto"))
        return Stage("three", [ThreePanel(sc, i) for i in range(ncols)], sc, scene=sc)
    fig, _ = plot.figure3d(ncols, figsize=figsize, dpi=dpi, pyplot=False,
                           titles=titles if any(titles) else None, view=view, zoom=zoom)
    return Stage.from_live(plot.LiveFigure(fig))      # its panels: the figure's 3D axes
