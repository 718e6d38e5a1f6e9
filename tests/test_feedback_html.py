"""The boxes a learner reads: ``Feedback._repr_html_`` and ``Hint._repr_html_``.

How they look in JupyterLab is tested in ``tests/browser/test_exercises_in_browser.py``
(the rendered text, colours, no overflow). Here, without a browser:

* the verdict badge (white bold text on the verdict's colour) is readable on any page
  background: each colour gives white text at least WCAG AA's 4.5:1 contrast (as bare
  coloured text, the red "Not quite" and the blue "Hint" had 3.4:1 and 3.3:1 on JupyterLab
  Dark's #111, the orange "Cannot check this answer" 3.1:1 on white);
* the box shows the verdict, the id, the title and the message, with the learner's
  text escaped (a message quoting ``<``, ``&`` or a string reads as typed, never as markup);
* the markup is well formed and uses inline styles only, which JupyterLab keeps for
  untrusted notebooks.
"""

from __future__ import annotations

import html
import re
from html.parser import HTMLParser

import pytest

from rotlab.exercises import Feedback, Hint, boxes, engine

STATUSES = ["correct", "wrong", "not attempted", "invalid"]
JUPYTERLAB_LIGHT, JUPYTERLAB_DARK = "#ffffff", "#111111"


def luminance(hex_colour: str) -> float:
    """WCAG 2 relative luminance of an sRGB colour ``#rrggbb``."""
    h = hex_colour.lstrip("#")
    lin = []
    for i in (0, 2, 4):
        c = int(h[i:i + 2], 16) / 255
        lin.append(c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4)
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]


def contrast(a: str, b: str) -> float:
    la, lb = sorted((luminance(a), luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def test_contrast_formula_on_known_pairs():
    assert contrast("#000000", "#ffffff") == pytest.approx(21.0)
    assert contrast("#777777", "#ffffff") == pytest.approx(4.48, abs=0.01)  # the classic AA miss
    # Why the verdict is no longer bare coloured text: the red and blue verdicts on JupyterLab
    # Dark, and the old orange on white, are below AA's 4.5:1 for bold text of 14 px.
    assert contrast("#c62828", JUPYTERLAB_DARK) == pytest.approx(3.36, abs=0.01)
    assert contrast("#1565c0", JUPYTERLAB_DARK) == pytest.approx(3.29, abs=0.01)
    assert contrast("#ef6c00", JUPYTERLAB_LIGHT) == pytest.approx(3.08, abs=0.01)


class _Tree(HTMLParser):
    """Tags in order, checked to nest properly; style attributes and visible text collected."""

    VOID = {"br"}

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.styles, self.text, self.attrs = [], [], [], []

    def handle_starttag(self, tag, attrs):
        self.attrs.append((tag, dict(attrs)))
        if tag == "br":
            self.text.append("\n")
        if tag not in self.VOID:
            self.stack.append(tag)
        style = dict(attrs).get("style")
        if style:
            self.styles.append((tag, style))

    def handle_endtag(self, tag):
        assert self.stack and self.stack[-1] == tag, f"</{tag}> closes {self.stack}"
        self.stack.pop()

    def handle_data(self, data):
        self.text.append(data)


def parse(markup: str) -> _Tree:
    tree = _Tree()
    tree.feed(markup)
    tree.close()
    assert not tree.stack, f"unclosed tags: {tree.stack}"
    return tree


def _style(style: str) -> dict:
    return {k.strip(): v.strip() for k, v in (p.split(":", 1) for p in style.split(";") if p.strip())}


def _boxes():
    for status in STATUSES:
        fb = Feedback("rx", "Implement Rx (eq. 3)", status, "For angle = 0.3: your matrix is the transpose.")
        yield status, fb, boxes.COLOUR[status]
    yield "hint", Hint("rx", 1, 3, "Rx leaves the x axis alone."), boxes.HINT_COLOUR
    yield "last hint", Hint("rx", 3, 3, "Rows (1, 0, 0), (0, c, -s), (0, s, c)."), boxes.HINT_COLOUR


@pytest.mark.parametrize("what, box, colour", list(_boxes()), ids=[b[0] for b in _boxes()])
def test_badge_reads_on_light_and_dark_pages(what, box, colour):
    tree = parse(box._repr_html_())
    (div_tag, div), (badge_tag, badge) = tree.styles[0], tree.styles[1]
    assert div_tag == "div" and badge_tag == "span"
    div, badge = _style(div), _style(badge)
    assert div["border-left"] == f"4px solid {colour}"
    assert badge["background-color"] == colour and badge["color"] == "#ffffff"
    assert badge["font-weight"] == "bold"
    ratio = contrast(badge["color"], badge["background-color"])
    assert ratio >= 4.5, f"{what}: white on {colour} is {ratio:.2f}:1, below WCAG AA's 4.5:1"
    # The bar itself is visible on both JupyterLab themes (a non-text element: 3:1 would be
    # WCAG's bar for it; the light theme gets that, the dark one at least 2:1).
    assert contrast(colour, JUPYTERLAB_LIGHT) >= 3 and contrast(colour, JUPYTERLAB_DARK) >= 2
    # Only inline styles: no class, no <style> (the sanitizer of untrusted notebooks drops them).
    assert all("class" not in attrs for _, attrs in tree.attrs)
    assert "<style" not in box._repr_html_() and "<script" not in box._repr_html_()


@pytest.mark.parametrize("status", STATUSES)
def test_feedback_box_text(status):
    fb = Feedback("euler-80", "Euler angles of an 80-degree turn", status, "Your angles rebuild R.")
    text = " ".join("".join(parse(fb._repr_html_()).text).split())
    label = boxes.LABEL[status].capitalize()
    assert text == f"{html.unescape(boxes.ICON[status])} {label} euler-80 Euler angles of an 80-degree turn Your angles rebuild R."
    assert "Feedback(" not in fb._repr_html_()
    assert repr(fb) == f"euler-80: {boxes.LABEL[status]}. Your angles rebuild R."


def test_hint_box_text():
    assert " ".join("".join(parse(Hint("slerp", 2, 3, "Write r = q1* q2.")._repr_html_()).text).split()) == (
        "Hint 2 of 3 slerp Write r = q1* q2."
    )
    assert "Hint 3 of 3 (the last)" in "".join(parse(Hint("slerp", 3, 3, "x")._repr_html_()).text)


def test_learner_text_is_escaped_not_markup():
    quoted = "For classes = {'A': '<b>rotation</b>'}: a & b, 1 < 2 > 0, \"quoted\""
    fb = Feedback("classify-matrices", "Orthogonal <or> rotation?", "wrong", quoted)
    markup = fb._repr_html_()
    assert "<b>" not in markup and "<or>" not in markup
    tree = parse(markup)
    assert [t for t, _ in tree.attrs] == ["div", "span", "code", "em", "br"]
    text = "".join(tree.text)
    assert quoted in text and "Orthogonal <or> rotation?" in text
    hint_markup = Hint("x", 1, 2, "use A < B & C")._repr_html_()
    assert "use A &lt; B &amp; C" in hint_markup


def test_real_feedback_renders_with_the_same_box(monkeypatch):
    """A check's own result goes through the same box (no second rendering path)."""
    from rotlab.exercises import check

    monkeypatch.delenv(engine.STRICT_ENV, raising=False)
    fb = check("rz", ...)
    tree = parse(fb._repr_html_())
    assert _style(tree.styles[1][1])["background-color"] == boxes.COLOUR["not attempted"]
    assert re.search(r"Not attempted\s+rz", "".join(tree.text))
