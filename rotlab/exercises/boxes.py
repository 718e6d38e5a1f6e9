r"""What a learner reads: the feedback and hint boxes, as text and as HTML, and the numbers in their messages.

* the four verdicts (:data:`CORRECT`, :data:`WRONG`, :data:`NOT_ATTEMPTED`, :data:`INVALID`), their
  words (:data:`LABEL`), colours (:data:`COLOUR`) and icons (:data:`ICON`);
* :class:`Feedback` (``.passed``, ``.status``, ``.message``; ``str(feedback)`` is the one-line text,
  ``_repr_html_`` the coloured box) and :class:`Hint` (a nudge or a stronger hint), both drawn by
  :func:`box_html`;
* how a message writes a number, an angle, a number told apart from another: :func:`fmt`,
  :func:`fmt_degrees`, :func:`fmt_apart`.

>>> Feedback("rx", "The rotation about x", WRONG, "your matrix is the transpose of the expected one.")
rx: not quite. Your matrix is the transpose of the expected one.
>>> fmt(0.30000000000000004), fmt([1.0, -0.0, 2.5]), fmt_degrees(1.0), fmt_apart(1.00002, 1.0)
('0.3', '(1, 0, 2.5)', '1 degree', '1.00002')

Nothing here knows an exercise: the registry and :func:`~rotlab.exercises.check` are in
:mod:`rotlab.exercises.engine`.
"""

from __future__ import annotations

import html

import numpy as np

__all__ = ["CORRECT", "WRONG", "NOT_ATTEMPTED", "INVALID", "LABEL", "COLOUR", "HINT_COLOUR", "ICON", "NUDGE",
           "STRONGER", "box_html", "Feedback", "Hint", "fmt", "fmt_degrees", "fmt_apart"]

CORRECT, WRONG, NOT_ATTEMPTED, INVALID = "correct", "wrong", "not attempted", "invalid"
LABEL = {CORRECT: "correct", WRONG: "not quite", NOT_ATTEMPTED: "not attempted", INVALID: "cannot check this answer"}
# The verdict is a badge: white bold text on the verdict's colour, so that it reads on any
# page, JupyterLab Light's white and Dark's #111 alike (as bare coloured text, the red and
# blue verdicts had 3.4:1 and 3.3:1 on the dark background, the orange 3.1:1 on white,
# below WCAG AA's 4.5:1). Every colour gives its white text at least 4.5:1
# (tests/test_feedback_html.py).
COLOUR = {CORRECT: "#2e7d32", WRONG: "#c62828", NOT_ATTEMPTED: "#757575", INVALID: "#b85600"}
HINT_COLOUR = "#1565c0"
ICON = {CORRECT: "&#10004;", WRONG: "&#10008;", NOT_ATTEMPTED: "&#8230;", INVALID: "?"}


def box_html(colour: str, badge: str, head: str, body: str) -> str:
    """A feedback or hint box: a ``colour`` bar, the ``badge`` (HTML) and ``head``, then ``body``.

    Plain inline styles only (no classes, no ``<style>``): they survive JupyterLab's
    sanitizer for untrusted notebooks and nbgrader's feedback pages alike.
    """
    return (
        f'<div style="border-left: 4px solid {colour}; padding: 0.3em 0.8em; margin: 0.3em 0;">'
        f'<span style="background-color: {colour}; color: #ffffff; font-weight: bold; '
        f'padding: 0.05em 0.4em; border-radius: 3px;">{badge}</span> {head}<br>{body}</div>'
    )


class Feedback:
    """The result of :func:`~rotlab.exercises.check`: ``.passed``, ``.status``, ``.message``.

    * ``.passed`` (bool, also ``bool(feedback)``): the answer is right.
    * ``.status``: ``"correct"``, ``"wrong"``, ``"not attempted"`` or ``"invalid"``.
    * ``.message`` (str): the explanation in the learner's terms, without the
      exercise id and verdict.
    * ``str(feedback)`` (= ``repr``): one deterministic line of text (no
      addresses, no timings), ``"<id>: <verdict>. <message>"``, e.g. for an
      assertion message in a graded test.
    * ``_repr_html_``: the coloured box a notebook shows.
    """

    __slots__ = ("exercise_id", "title", "status", "message")

    def __init__(self, exercise_id: str, title: str, status: str, message: str):
        self.exercise_id = exercise_id
        self.title = title
        self.status = status
        self.message = _capitalized(message)

    @property
    def passed(self) -> bool:
        return self.status == CORRECT

    def __bool__(self) -> bool:
        return self.passed

    def __repr__(self) -> str:
        return f"{self.exercise_id}: {LABEL[self.status]}. {self.message}"

    __str__ = __repr__

    def _repr_html_(self) -> str:
        return box_html(
            COLOUR[self.status],
            f"{ICON[self.status]} {html.escape(LABEL[self.status].capitalize())}",
            f"<code>{html.escape(self.exercise_id)}</code> <em>{html.escape(self.title)}</em>",
            html.escape(self.message),
        )


def _capitalized(message: str) -> str:
    """``message`` with its first letter upper case: a message may begin with a helper's lower-case
    phrase ("your angles should be ...") that, inside a case, follows "For angle = 0.3: "."""
    if isinstance(message, str) and message[:1].islower():
        return message[0].upper() + message[1:]
    return message


#: Hint tiers: a nudge points the way; a stronger hint gives more away (never the solution's code).
NUDGE, STRONGER = "nudge", "stronger"


class Hint:
    """One hint: ``.level``, ``.total``, ``.text``, ``.tier`` (``"nudge"`` or ``"stronger"``).

    ``.total`` is the number of hints this course shows for the exercise (only the nudges under
    ``configure(hints="nudges")``); ``.note`` is said after the text (e.g. that no further hints
    are allowed).
    """

    __slots__ = ("exercise_id", "level", "total", "text", "tier", "note", "limited")

    def __init__(self, exercise_id, level, total, text, tier=None, note="", limited=False):
        self.exercise_id, self.level, self.total, self.text = exercise_id, level, total, text
        self.tier, self.note, self.limited = tier, note, limited

    def _status(self) -> str:
        words = {NUDGE: "a nudge", STRONGER: "a stronger hint"}.get(self.tier, "")
        if self.level >= self.total:
            last = "the last hint this course allows" if self.limited else "that is the last hint"
            words = f"{words}; {last}" if words else last
        return f" ({words})" if words else ""

    def __repr__(self) -> str:
        note = f" {self.note}" if self.note else ""
        return f"{self.exercise_id}, hint {self.level} of {self.total}{self._status()}: {self.text}{note}"

    __str__ = __repr__

    def _repr_html_(self) -> str:
        last = " (the last)" if self.level >= self.total else ""
        tier = {NUDGE: ", a nudge", STRONGER: ", a stronger hint"}.get(self.tier, "")
        note = f"<br><em>{html.escape(self.note)}</em>" if self.note else ""
        return box_html(
            HINT_COLOUR,
            f'Hint {self.level} of {self.total}{last}',
            f"<code>{html.escape(self.exercise_id)}</code>{tier}",
            html.escape(self.text) + note,
        )


# ---------------------------------------------------------------------------
# Numbers in messages.
# ---------------------------------------------------------------------------

def fmt(x, digits=4) -> str:
    """A deterministic short form of a number or array (no -0)."""
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 0:
        v = round(float(arr), digits)
        text = f"{v:.{digits}f}".rstrip("0").rstrip(".")
        return "0" if text in ("-0", "", "-") else text
    return "(" + ", ".join(fmt(v, digits) for v in arr.ravel()) + ")"


def fmt_degrees(x, digits=1) -> str:
    """An angle in degrees in words: "0.3 degrees", "1 degree"."""
    text = fmt(x, digits)
    return f"{text} degree" + ("" if text == "1" else "s")


def fmt_apart(x, ref, digits=4) -> str:
    """``x`` with the fewest decimals (``digits`` up to 12) that tell it apart from ``ref``.

    So that a message never reads "its norm is 1, not 1" for a norm of 1.00002.
    """
    for d in range(digits, 13):
        if fmt(x, d) != fmt(ref, d):
            return fmt(x, d)
    return fmt(x, 12)
