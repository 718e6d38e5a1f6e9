"""One meaning per colour (rotlab.style), and the colours shown together stay apart for
colour-blind learners.

The course's colours that carry a meaning are all in :mod:`rotlab.style`. Two rules:

* one meaning, one colour: no two meanings share a colour, nor two colours so close that
  they read as one (CIEDE2000 below :data:`SAME`), except where one thing has two names
  (the basis vector r *is* the rotation axis n);
* the colours that one figure or scene tells apart by colour stay apart under the three
  dichromacies (protanopia, deuteranopia, tritanopia), simulated with the matrices of
  Machado, Oliveira & Fernandes (2009, severity 1.0, applied in linear sRGB): CIEDE2000 of
  at least :data:`APART` between each pair of a group, in normal vision and in each
  simulation. The groups are the course's figures where colour alone says which is which:
  the four interpolation methods with the rotation axis (notebook 7's sphere panels and
  legends), the basis r, s, t beside the reference frame (notebook 5), the view direction
  beside the camera's frame (notebook 4). The x, y, z axes are red, green, blue everywhere
  (the house style) and always labelled with their letter, so they are not told apart from
  each other by colour alone (red and green do merge for a deuteranope: the test shows the
  simulation doing so), only from what is drawn beside them.

Line colours also keep a contrast of at least 3:1 against the white background (WCAG 2.1,
1.4.11: graphical objects).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from rotlab import shapes, style

#: Machado et al. 2009, Table 1, severity 1.0 (linear RGB to linear RGB).
MACHADO_2009 = {
    "protanopia": [[0.152286, 1.052583, -0.204868],
                   [0.114503, 0.786281, 0.099216],
                   [-0.003882, -0.048116, 1.051998]],
    "deuteranopia": [[0.367322, 0.860646, -0.227968],
                     [0.280085, 0.672501, 0.047413],
                     [-0.011820, 0.042940, 0.968881]],
    "tritanopia": [[1.255528, -0.076749, -0.178779],
                   [-0.078411, 0.930809, 0.147602],
                   [0.004733, 0.691367, 0.303900]],
}
#: CIEDE2000 below this: two colours read as one.
SAME = 10.0
#: CIEDE2000 at least this between colours told apart by colour alone, under every vision.
APART = 10.0


def _rgb(hexc):
    h = hexc.lstrip("#")
    return np.array([int(h[i:i + 2], 16) for i in (0, 2, 4)]) / 255.0


def _linear(c):
    c = np.asarray(c, dtype=float)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _srgb(c):
    c = np.clip(c, 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)


def simulate(hexc, vision=None):
    """The sRGB colour (0..1) that a dichromat sees for ``hexc`` (None: normal vision)."""
    if vision is None:
        return _rgb(hexc)
    return _srgb(np.array(MACHADO_2009[vision]) @ _linear(_rgb(hexc)))


def lab(rgb):
    """CIE L*a*b* (D65) of an sRGB colour (0..1)."""
    m = np.array([[0.4124564, 0.3575761, 0.1804375],
                  [0.2126729, 0.7151522, 0.0721750],
                  [0.0193339, 0.1191920, 0.9503041]])
    t = (m @ _linear(rgb)) / np.array([0.95047, 1.0, 1.08883])
    f = np.where(t > 216 / 24389, np.cbrt(t), (24389 / 27 * t + 16) / 116)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


def ciede2000(lab1, lab2):
    """CIEDE2000 colour difference (Sharma, Wu & Dalal 2005), kL = kC = kH = 1."""
    L1, a1, b1 = lab1
    L2, a2, b2 = lab2
    cbar = (np.hypot(a1, b1) + np.hypot(a2, b2)) / 2
    g = 0.5 * (1 - np.sqrt(cbar ** 7 / (cbar ** 7 + 25 ** 7)))
    a1p, a2p = (1 + g) * a1, (1 + g) * a2
    c1p, c2p = np.hypot(a1p, b1), np.hypot(a2p, b2)
    h1p = np.degrees(np.arctan2(b1, a1p)) % 360
    h2p = np.degrees(np.arctan2(b2, a2p)) % 360
    dlp, dcp = L2 - L1, c2p - c1p
    dh = 0.0 if c1p * c2p == 0 else h2p - h1p
    dh = dh - 360 if dh > 180 else dh + 360 if dh < -180 else dh
    dhp = 2 * np.sqrt(c1p * c2p) * np.sin(np.radians(dh / 2))
    lbar, cbarp = (L1 + L2) / 2, (c1p + c2p) / 2
    if c1p * c2p == 0:
        hbar = h1p + h2p
    elif abs(h1p - h2p) <= 180:
        hbar = (h1p + h2p) / 2
    else:
        hbar = (h1p + h2p + 360) / 2 if h1p + h2p < 360 else (h1p + h2p - 360) / 2
    t = (1 - 0.17 * np.cos(np.radians(hbar - 30)) + 0.24 * np.cos(np.radians(2 * hbar))
         + 0.32 * np.cos(np.radians(3 * hbar + 6)) - 0.20 * np.cos(np.radians(4 * hbar - 63)))
    dtheta = 30 * np.exp(-(((hbar - 275) / 25) ** 2))
    rc = 2 * np.sqrt(cbarp ** 7 / (cbarp ** 7 + 25 ** 7))
    sl = 1 + 0.015 * (lbar - 50) ** 2 / np.sqrt(20 + (lbar - 50) ** 2)
    sc, sh = 1 + 0.045 * cbarp, 1 + 0.015 * cbarp * t
    rt = -np.sin(np.radians(2 * dtheta)) * rc
    return float(np.sqrt((dlp / sl) ** 2 + (dcp / sc) ** 2 + (dhp / sh) ** 2
                         + rt * (dcp / sc) * (dhp / sh)))


def difference(c1, c2, vision=None):
    return ciede2000(lab(simulate(c1, vision)), lab(simulate(c2, vision)))


def contrast_on_white(hexc):
    c = _linear(_rgb(hexc))
    y = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
    return 1.05 / (y + 0.05)


# --------------------------------------------------------------------------- the method itself
def test_ciede2000_matches_sharma_test_data():
    # pairs 1, 7 and 17 of Sharma, Wu & Dalal (2005), Table 1
    assert ciede2000((50, 2.6772, -79.7751), (50, 0, -82.7485)) == pytest.approx(2.0425, abs=1e-4)
    assert ciede2000((50, 0, 0), (50, -1, 2)) == pytest.approx(2.3669, abs=1e-4)
    assert ciede2000((50, 2.5, 0), (73, 25, -18)) == pytest.approx(27.1492, abs=1e-4)


def test_the_simulation_merges_red_and_green_for_a_deuteranope():
    # the classic confusion: red and green far apart in normal vision, close for a deuteranope
    red, green = style.AXIS_COLORS["x"], style.AXIS_COLORS["y"]
    assert difference(red, green) > 50
    assert difference(red, green, "deuteranopia") < 0.3 * difference(red, green)
    # white stays white
    assert np.allclose(simulate("#ffffff", "protanopia"), 1, atol=1e-3)


# --------------------------------------------------------------------------- the course's colours
VISIONS = (None, "protanopia", "deuteranopia", "tritanopia")

MEANINGS = {
    **{f"axis {a}": c for a, c in style.AXIS_COLORS.items()},
    **{f"reference axis {a}": c for a, c in style.LIGHT_AXIS_COLORS.items()},
    "rotation axis n": style.AXIS_COLOR,
    "basis s": style.BASIS_COLORS["s"],
    "basis t": style.BASIS_COLORS["t"],
    "camera view direction": style.VIEW_COLOR,
    **{f"method {m}": c for m, c in style.METHOD_COLORS.items()},
}
#: one thing, two names: the same colour on purpose
SAME_THING = {("rotation axis n", "basis r")}

#: figure -> (the colours told apart by colour alone, the labelled colours drawn beside them):
#: each pair of the first list, and each of them against each of the second, must stay apart
GROUPS = {
    "notebook 7: the methods and the rotation axis": (
        [*(f"method {m}" for m in style.METHOD_ORDER), "rotation axis n"], []),
    "notebook 5: the basis r, s, t beside the reference frame": (
        ["rotation axis n", "basis s", "basis t"],
        ["reference axis x", "reference axis y", "reference axis z"]),
    "notebook 4: the view direction beside the camera's frame": (
        ["camera view direction"], ["axis x", "axis y", "axis z"]),
}


def _pairs(group):
    apart, beside = GROUPS[group]
    return [*itertools.combinations(apart, 2), *itertools.product(apart, beside)]


def test_one_meaning_per_colour():
    assert style.BASIS_COLORS["r"] == style.AXIS_COLOR      # r is the axis n (eqs. 11-15)
    close = [(a, b, round(difference(MEANINGS[a], MEANINGS[b]), 1))
             for a, b in itertools.combinations(MEANINGS, 2)
             if difference(MEANINGS[a], MEANINGS[b]) < SAME]
    assert not close, f"two meanings, (nearly) one colour (CIEDE2000 < {SAME}): {close}"


def test_the_models_faces_take_no_meaning_colour():
    # the airplane's nose was orange, lerp's colour (and the camera's view direction's)
    for part, colour in shapes.MODEL_COLORS.items():
        if part == "glass":
            assert colour == style.VIEW_COLOR       # the lens looks that way: the same meaning
            continue
        near = [m for m, c in MEANINGS.items() if difference(colour, c) < SAME]
        assert not near, (part, colour, near)


@pytest.mark.parametrize("group", GROUPS)
@pytest.mark.parametrize("vision", VISIONS, ids=lambda v: v or "normal")
def test_colours_shown_together_stay_apart(group, vision):
    near = [(a, b, round(difference(MEANINGS[a], MEANINGS[b], vision), 1))
            for a, b in _pairs(group) if difference(MEANINGS[a], MEANINGS[b], vision) < APART]
    assert not near, (f"{group}, {vision or 'normal vision'}: pairs closer than CIEDE2000 "
                      f"{APART}: {near}")


@pytest.mark.parametrize("name", [n for n in MEANINGS if not n.startswith("reference")])
def test_line_colours_stand_out_on_white(name):
    assert contrast_on_white(MEANINGS[name]) >= 3.0, (name, MEANINGS[name])
