"""Notebook 2's rotation-or-reflection explorer shows the pink wing, mirrored or not (issue 28).

"Tick mirror: the pink wing changes sides" is only seen if the wing is in sight. From the
course's usual view point (elevation 22, azimuth -58: the -y side) the left (+y, pink) wing,
turned up by the default 40 degrees and then mirrored down (z -> -z), hid behind the fuselage.

The explorer's home view is rasterized here in plain numpy: every face of the marked airplane,
posed as the explorer poses it, projected along the home view direction (as scene.js places the
camera: orthographic here, close enough for what covers what at this distance), a depth test
per sample. Checked, unmirrored and mirrored, for each axis at the default angle: most of the
pink face is in front (not covered), and it is a fair share of the airplane's picture.
"""

from __future__ import annotations

import numpy as np
import pytest

import rotlab
from rotlab import shapes, widgets
from rotlab.widgets import MARK_COLOR, marked_airplane_model

MIN_VISIBLE = 0.9   # of the pink face's own projected area, not covered by another face
MIN_SHARE = 0.1     # of the airplane's picture


def _home_view_direction(view, up="z"):
    """Unit vector from the origin to the home view point (scene.js; as tests/test_scene.py)."""
    elev, azim = np.radians(view)
    ce, se, ca, sa = np.cos(elev), np.sin(elev), np.cos(azim), np.sin(azim)
    if up == "y":
        return np.array([ce * sa, se, ce * ca])
    return np.array([ce * ca, ce * sa, se])


def pink_in_sight(R, view, up="z", n=300) -> tuple[float, float]:
    """(fraction of the pink face not covered, its share of the picture) seen from ``view``."""
    faces, colors = marked_airplane_model()
    pink = colors.index(MARK_COLOR)
    F = np.einsum("ij,fkj->fki", R, np.asarray(faces, float))
    d = _home_view_direction(view, up)
    upv = np.array([0.0, 1.0, 0.0]) if up == "y" else np.array([0.0, 0.0, 1.0])
    u = np.cross(upv, d)
    u /= np.linalg.norm(u)
    v = np.cross(d, u)
    P = np.stack([F @ u, F @ v, F @ d], axis=-1)           # screen x, y and nearness
    flat = P[..., :2].reshape(-1, 2)
    X, Y = np.meshgrid(np.linspace(flat[:, 0].min(), flat[:, 0].max(), n),
                       np.linspace(flat[:, 1].min(), flat[:, 1].max(), n))
    near = np.full(X.shape, -np.inf)
    owner = np.full(X.shape, -1)
    own = np.zeros(X.shape, bool)
    for fi, poly in enumerate(P):
        for k in range(1, len(poly) - 1):                  # a fan of triangles
            a, b, c = poly[0], poly[k], poly[k + 1]
            den = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1])
            if abs(den) < 1e-12:
                continue                                   # seen edge-on
            l1 = ((b[1] - c[1]) * (X - c[0]) + (c[0] - b[0]) * (Y - c[1])) / den
            l2 = ((c[1] - a[1]) * (X - c[0]) + (a[0] - c[0]) * (Y - c[1])) / den
            l3 = 1 - l1 - l2
            inside = (l1 >= 0) & (l2 >= 0) & (l3 >= 0)
            z = l1 * a[2] + l2 * b[2] + l3 * c[2]
            front = inside & (z > near)
            near[front], owner[front] = z[front], fi
            if fi == pink:
                own |= inside
    return float((owner == pink).sum() / max(own.sum(), 1)), float(own.sum() / max((owner >= 0).sum(), 1))


def test_the_measure_sees_the_old_view_hide_the_mirrored_wing():
    """The measure can fail: from the course's usual view the mirrored wing is half hidden."""
    S = np.diag([1.0, 1.0, -1.0])
    visible, _ = pink_in_sight(S @ rotlab.rx(40, degrees=True), shapes.DEFAULT_VIEW)
    assert visible < 0.6, visible
    visible, _ = pink_in_sight(rotlab.rx(40, degrees=True), shapes.DEFAULT_VIEW)
    assert visible > MIN_VISIBLE, visible


@pytest.mark.parametrize("axis", ["x", "y", "z"])
@pytest.mark.parametrize("mirror", [False, True])
def test_the_pink_wing_is_in_sight_in_the_home_view(axis, mirror):
    w = widgets.rotation_or_reflection_explorer(axis=axis)
    w.controls["mirror"].value = mirror
    scene = w.stage.scene
    visible, share = pink_in_sight(w.R, scene.view, scene.up)
    assert visible >= MIN_VISIBLE and share >= MIN_SHARE, (
        f"axis {axis}, mirror {mirror}: from the home view {scene.view} {visible:.0%} of the pink wing is "
        f"in sight, {share:.0%} of the picture")


def test_the_matplotlib_view_is_the_same():
    w = widgets.rotation_or_reflection_explorer(renderer="matplotlib")
    ax = w.stage.figure.axes[0]
    assert (ax.elev, ax.azim) == pytest.approx(tuple(widgets.rotation_or_reflection_explorer().stage.scene.view))
