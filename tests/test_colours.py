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


# --------------------------------------------------------------------------- what the course says
# issue 28: notebook 1 said "the orange nose" (it is dark slate), notebook 4 "the orange-red arrow" (deep
# pink), exercise 7 drew slerp in matplotlib's default blue. Every colour word in a notebook's markdown,
# in a string of its code (titles, legends, labels) and in a hint names one thing of style.COLOR_WORDS,
# and that thing's colour is what the word says.
import ast  # noqa: E402
import colorsys  # noqa: E402
import json  # noqa: E402
import re  # noqa: E402
from pathlib import Path  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb")) + sorted((ROOT / "solutions").glob("*.ipynb"))

#: Colour words (compounds first: "dark yellow" is one word here, not "dark" and "yellow").
WORDS = ["orange-red", "dark yellow", "deep pink", "dark slate", "red", "green", "blue", "purple", "violet",
         "magenta", "pink", "orange", "yellow", "teal", "cyan", "turquoise", "grey", "gray", "maroon", "brown",
         "black", "olive", "gold", "golden", "lilac", "lavender", "navy", "crimson", "scarlet"]
_WORD_RE = re.compile(r"(?<![\w-])(" + "|".join(re.escape(w) for w in WORDS) + r")(?![\w-])", re.I)

#: How the prose names each thing of style.COLOR_WORDS (regexes, searched in the word's sentence).
NOUNS = {
    "x axis": [r"\bx\b", r"\bpitch\b", r"nose tip"],
    "y axis": [r"\by\b", r"\bhead\b"],
    "z axis": [r"\bz\b", r"\broll\b"],
    "rotation axis": [r"\baxis\b", r"\barc\b", r"\\mathbf [rw]"],
    "basis s": [r"\\mathbf s"],
    "basis t": [r"\\mathbf t"],
    "view direction": [r"\bview\b", r"\barrow\b"],
    "lerp": [r"\blerp\b", r"\bchord\b"],
    "nlerp": [r"\bnlerp\b"],
    "slerp": [r"\bslerp\b"],
    "Euler lerp": [r"\bEuler lerp\b"],
    "spline": [r"\bspline\b", r"QuaternionSpline"],
    "nose": [r"\bnose\b"],
    "fin": [r"\bfin\b"],
    "marked wing": [r"\bwing\b"],
    "guide": [r"\bgeodesic\b", r"great circle", r"\|ω\|"],
    "key lines": [r"\bkeys?\b"],
}


def colour_words(hexc) -> set:
    """The words a colour may be called (HSV hue, saturation and value of the sRGB colour)."""
    r, g, b = _rgb(hexc)
    h, s, v = colorsys.rgb_to_hsv(r, g, b)
    h *= 360
    if v < 0.2 and s < 0.5 or s < 0.12 and v < 0.25:
        return {"black"}
    if s < 0.15:
        return {"grey", "gray"}
    if 180 <= h < 250 and v < 0.4:
        return {"dark slate"}
    if h < 12 or h >= 345:
        return {"red"} if v >= 0.55 else {"maroon"}
    if h < 38:
        return {"orange"} if v >= 0.6 else {"brown"}
    if h < 65:
        return {"yellow"} if v >= 0.85 else {"dark yellow"}
    if h < 165:
        return {"green"}
    if h < 195:
        return {"teal"}
    if h < 250:
        return {"blue"}
    if h < 300:
        return {"purple"}
    return {"pink"} if v >= 0.75 else {"deep pink"}


def test_the_colour_namer_names_what_issue_28_found_misnamed():
    assert colour_words(style.MODEL_COLORS["nose"]) == {"dark slate"}      # "the orange nose"
    assert colour_words(style.VIEW_COLOR) == {"deep pink"}                 # "the orange-red arrow"
    assert colour_words("#1f77b4") == {"blue"} and colour_words("#ff7f0e") == {"orange"}  # matplotlib C0, C1
    assert colour_words("#d35400") == {"orange"} and colour_words("#ffffff") == {"grey", "gray"}


@pytest.mark.parametrize("thing", style.COLOR_WORDS)
def test_each_colour_word_of_the_palette_is_its_colour(thing):
    word, colour = style.COLOR_WORDS[thing]
    assert word in colour_words(colour), (thing, word, colour, colour_words(colour))


def test_the_palette_is_what_is_drawn():
    from rotlab import shapes, widgets

    assert shapes.MODEL_COLORS is style.MODEL_COLORS and widgets.MARK_COLOR == style.MARK_COLOR
    faces, colors = widgets.marked_airplane_model()
    assert colors.count(style.MARK_COLOR) == 1
    _, plain = shapes.airplane_model()
    assert style.MODEL_COLORS["nose"] in plain and style.MODEL_COLORS["fin"] in plain
    assert set(NOUNS) == set(style.COLOR_WORDS)


def _sentences(text):
    """Sentences of prose (a colour word and the thing it names stand in one)."""
    return [s for s in re.split(r"(?<=[.;!?])\s+|\n\s*\n|\n(?=\s*[-*] )", text) if s.strip()]


def _code_strings(source):
    """The string constants of a code cell (titles, legends, labels), not its comments."""
    try:
        tree = ast.parse("\n".join(l for l in source.splitlines() if not l.lstrip().startswith(("%", "!"))))
    except SyntaxError:
        return []
    return [n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)]


def _texts():
    """(where, text) for every markdown cell and code string of the lecture and solution notebooks,
    and every hint."""
    from rotlab import exercises as ex

    out = []
    for path in NOTEBOOKS:
        for i, cell in enumerate(json.loads(path.read_text(encoding="utf-8"))["cells"]):
            src = "".join(cell["source"])
            where = f"{path.parent.name}/{path.name} cell {i}"
            if cell["cell_type"] == "markdown":
                out.append((where, src))
            elif cell["cell_type"] == "code":
                out += [(where + " (a string)", s) for s in _code_strings(src)]
    for e in ex.EXERCISES.values():
        out += [(f"hint {k + 1} of {e.id}", h) for k, h in enumerate(e.hints)]
    return out


def misnamed_colours(texts):
    """Each colour word whose sentence names no thing of style.COLOR_WORDS with that word."""
    bad = []
    for where, text in texts:
        for sentence in _sentences(text):
            for m in _WORD_RE.finditer(sentence):
                word = m.group(1).lower().replace("gray", "grey")
                things = [t for t, (w, _) in style.COLOR_WORDS.items() if w == word]
                if not any(re.search(n, sentence) for t in things for n in NOUNS[t]):
                    bad.append(f"{where}: {word!r} in {sentence.strip()[:160]!r}")
    return bad


def test_the_finder_finds_issue_28s_colour_words():
    # the prose issue 28 quoted, as it stood: each is found
    found = misnamed_colours([
        ("nb 1", "Here are the two keys. The orange nose and the yellow fin make the orientation unambiguous;"),
        ("nb 4", "Each angle alone, applied to the camera (it looks along the orange-red arrow, −z′)."),
        ("nb 7", "The blue line is piecewise slerp."),
    ])
    assert len(found) == 3, found
    assert not misnamed_colours([("nb 1", "The dark slate nose and the yellow fin make it unambiguous.")])


def test_every_colour_word_names_the_colour_drawn():
    bad = misnamed_colours(_texts())
    assert not bad, ("colour words that name no colour of rotlab.style.COLOR_WORDS (add the thing there, "
                     "or say the colour it is):\n" + "\n".join(bad))


def _plot_calls(source):
    try:
        tree = ast.parse("\n".join(l for l in source.splitlines() if not l.lstrip().startswith(("%", "!"))))
    except SyntaxError:
        return []
    return [n for n in ast.walk(tree) if isinstance(n, ast.Call) and isinstance(n.func, ast.Attribute)
            and n.func.attr in ("plot", "scatter", "step", "fill_between")]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_labelled_lines_take_their_colour_from_the_palette(path):
    # exercise 7 drew piecewise slerp and the spline in matplotlib's default colours (blue and orange,
    # lerp's colour elsewhere): a line with a legend label names its colour
    bad = []
    for i, cell in enumerate(json.loads(path.read_text(encoding="utf-8"))["cells"]):
        if cell["cell_type"] != "code":
            continue
        for call in _plot_calls("".join(cell["source"])):
            kws = {k.arg for k in call.keywords}
            if "label" in kws and not kws & {"color", "c", "colors", None}:   # None: **style_of_the_line
                bad.append(f"cell {i}, line {call.lineno}: {ast.unparse(call)[:120]}")
    assert not bad, f"{path.name}: labelled lines in matplotlib's default colours:\n" + "\n".join(bad)


def test_the_palettes_colours_are_not_typed_in_again():
    # notebook 2 typed its wing's pink as "#e377c2" beside widgets.MARK_COLOR: the palette is the one source.
    # Notebook 7 drew its "few great circles" in "#9ecae1" and "#a6dba0": the reference z and y axes' colours.
    palette = ({c.lower() for _, c in style.COLOR_WORDS.values()} | {c.lower() for c in style.MODEL_COLORS.values()}
               | {c.lower() for c in MEANINGS.values()})
    chromatic = {c for c in palette if colorsys.rgb_to_hsv(*_rgb(c))[1] >= 0.15}   # pale greys are everywhere
    bad = []
    for path in NOTEBOOKS:
        for i, cell in enumerate(json.loads(path.read_text(encoding="utf-8"))["cells"]):
            if cell["cell_type"] == "code":
                for s in _code_strings("".join(cell["source"])):
                    if s.lower() in palette or any(s.lower() != p and re.fullmatch(r"#[0-9a-fA-F]{6}", s)
                                                   and difference(s, p) < SAME for p in chromatic):
                        bad.append(f"{path.name} cell {i}: {s}")
    assert not bad, "colours typed in where rotlab.style has them:\n" + "\n".join(bad)
