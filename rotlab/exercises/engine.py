r"""The checking engine behind :func:`rotlab.exercises.check` and :func:`~rotlab.exercises.hint`.

This module knows nothing about any particular exercise. It holds

* what the learner sees: :class:`Feedback` (``.passed``, ``.status``,
  ``.message``; ``str(feedback)`` is the one-line text, ``_repr_html_`` the
  coloured box) and :class:`Hint`;
* the outcomes a checker raises (:class:`_Wrong`, :class:`_Invalid`,
  :class:`_NotAttempted`) and the "not attempted", "invalid" and "your
  function raised" paths, so that every exercise words them alike;
* the registry (:data:`EXERCISES`, :func:`_exercise`, :func:`exercise_ids`),
  strict mode (:func:`strict_mode`, :class:`ExerciseCheckFailed`) and the
  public :func:`check` and :func:`hint`;
* helpers the topic modules share: answers to arrays, calling a learner's
  function, comparing rotations, formatting numbers, picking a diagnosis,
  tolerances for typed-in numbers (:func:`_typed_atol`,
  :func:`_typed_rotation_tol`);
* :func:`library_stand_ins`, which tells when an "implement" exercise is
  answered by rotlab's (or scipy's) own function instead of the learner's.

The exercises themselves live in one module per lecture notebook
(``nb01_keyframing`` ... ``nb07_slerp``), which import this module; this
module never imports them. The package ``rotlab.exercises`` imports them once,
which registers their exercises.
"""

from __future__ import annotations

import builtins
import contextlib
import dis
import fnmatch
import functools
import html
import inspect
import io
import math
import os
import sys
import types
import warnings
from dataclasses import dataclass
from typing import Callable

import numpy as np

import rotlab
from rotlab import Quaternion

from rotlab.grading import learner_side, recorder

__all__ = [
    "check",
    "feedback",
    "hint",
    "configure",
    "Feedback",
    "Hint",
    "ExerciseCheckFailed",
    "EXERCISES",
    "exercise_ids",
    "strict_mode",
    "STRICT_ENV",
    "library_stand_ins",
]

#: Environment variable that turns a failed check into an exception.
STRICT_ENV = "ROTLAB_STRICT_CHECKS"

# Typed-in answers. A number typed with d decimals is the true value rounded,
# so it is off by at most half a unit of its last decimal, 0.5 * 10**-d. For
# three Euler (or camera) angles, changing one angle by delta turns the
# rotation by exactly |delta| (the rotation distance is invariant under the
# other factors), so rounding turns the rotation by at most the sum of the
# three half units: 3 * 0.05 = 0.15 degrees for one decimal in degrees, while
# a one-degree slip in one angle turns it by one degree.

#: Largest tolerance, in degrees of rotation, for typed angles: one decimal in
#: degrees per angle (3 x 0.05). Coarser typing (whole degrees) must round less.
TYPED_DEGREES = 0.15

#: Smallest tolerance, in degrees of rotation, for angles typed with many
#: digits or computed (a rounded value used along the way, e.g. sqrt(3) = 1.732).
TYPED_FLOOR_DEGREES = 0.05

#: Largest entry-wise tolerance for typed numbers and matrices (two to three
#: decimals); below it, half a unit of each number's last typed decimal.
TYPED_ATOL = 5e-3

#: Smallest entry-wise tolerance for typed numbers (computed ones carry rounding noise).
TYPED_FLOOR_ATOL = 1e-6

#: Tolerance for results computed by a learner's function.
COMPUTED_ATOL = 1e-6

CORRECT, WRONG, NOT_ATTEMPTED, INVALID = "correct", "wrong", "not attempted", "invalid"
_LABEL = {CORRECT: "correct", WRONG: "not quite", NOT_ATTEMPTED: "not attempted", INVALID: "cannot check this answer"}
# The verdict is a badge: white bold text on the verdict's colour, so that it reads on any
# page, JupyterLab Light's white and Dark's #111 alike (as bare coloured text, the red and
# blue verdicts had 3.4:1 and 3.3:1 on the dark background, the orange 3.1:1 on white,
# below WCAG AA's 4.5:1). Every colour gives its white text at least 4.5:1
# (tests/test_feedback_html.py).
_COLOUR = {CORRECT: "#2e7d32", WRONG: "#c62828", NOT_ATTEMPTED: "#757575", INVALID: "#b85600"}
_HINT_COLOUR = "#1565c0"
_ICON = {CORRECT: "&#10004;", WRONG: "&#10008;", NOT_ATTEMPTED: "&#8230;", INVALID: "?"}


def _box_html(colour: str, badge: str, head: str, body: str) -> str:
    """A feedback or hint box: a ``colour`` bar, the ``badge`` (HTML) and ``head``, then ``body``.

    Plain inline styles only (no classes, no ``<style>``): they survive JupyterLab's
    sanitizer for untrusted notebooks and nbgrader's feedback pages alike.
    """
    return (
        f'<div style="border-left: 4px solid {colour}; padding: 0.3em 0.8em; margin: 0.3em 0;">'
        f'<span style="background-color: {colour}; color: #ffffff; font-weight: bold; '
        f'padding: 0.05em 0.4em; border-radius: 3px;">{badge}</span> {head}<br>{body}</div>'
    )


def strict_mode() -> bool:
    """True when ``ROTLAB_STRICT_CHECKS`` is set to 1/true/yes, or under ``nbgrader validate``.

    nbgrader sets ``NBGRADER_EXECUTION=validate`` in the kernel it validates a
    notebook in: there a check that does not pass raises, so that validate fails
    and names the exercise, while a learner's own kernel never shows a traceback
    for a wrong answer. (Autograde sets ``NBGRADER_EXECUTION=autograde``: the
    hidden tests grade there, and the check cells only display feedback.)
    """
    if os.environ.get("NBGRADER_EXECUTION") == "validate":
        return True
    return os.environ.get(STRICT_ENV, "").strip().lower() in ("1", "true", "yes", "on")


class ExerciseCheckFailed(AssertionError):
    """Raised by :func:`check` in strict mode when an answer does not pass."""


class Feedback:
    """The result of :func:`check`: ``.passed``, ``.status``, ``.message``.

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
        return f"{self.exercise_id}: {_LABEL[self.status]}. {self.message}"

    __str__ = __repr__

    def _repr_html_(self) -> str:
        return _box_html(
            _COLOUR[self.status],
            f"{_ICON[self.status]} {html.escape(_LABEL[self.status].capitalize())}",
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
        return _box_html(
            _HINT_COLOUR,
            f'Hint {self.level} of {self.total}{last}',
            f"<code>{html.escape(self.exercise_id)}</code>{tier}",
            html.escape(self.text) + note,
        )


# ---------------------------------------------------------------------------
# Outcomes raised inside checkers.
# ---------------------------------------------------------------------------

class _Outcome(Exception):
    """A checker's verdict. ``where`` is the input it happened on, once :func:`_in` has added it."""

    status = WRONG

    def __init__(self, message: str, where: str | None = None):
        super().__init__(message)
        self.message = message
        self.where = where


class _Wrong(_Outcome):
    status = WRONG


class _Invalid(_Outcome):
    status = INVALID


class _NotAttempted(_Outcome):
    status = NOT_ATTEMPTED


_VALUE_NOT_ATTEMPTED = "Replace the ... by your answer and run the cell again."
_FUNC_NOT_ATTEMPTED = "Your function still raises NotImplementedError: replace that line by your code and run the cell again."


def not_run_message(name: str) -> str:
    """What a check says when the answer ``name`` it is given is not defined (its answer cell was not run, or failed).

    One sentence for both places that see it: the learner's kernel, where the check cell's NameError
    becomes a feedback box (:mod:`rotlab.exercises.kernel`), and the grader, which asks the kernel
    for the answer and finds none (:mod:`rotlab.grading.judge`).

    >>> not_run_message("classic_seq")
    "The answer cell did not run, or it failed: name 'classic_seq' is not defined. Run the cell that defines classic_seq (fix it first if it shows an error), then this one."
    """
    return (f"The answer cell did not run, or it failed: name {name!r} is not defined. Run the cell that defines "
            f"{name} (fix it first if it shows an error), then this one.")


@dataclass(frozen=True)
class Exercise:
    """One exercise of the catalogue."""

    id: str
    notebook: str
    kind: str  # "value" or "function"
    title: str
    #: The hints in order: first the nudges, then the stronger hints.
    hints: tuple
    checker: Callable
    options: tuple = ()
    #: For "implement" exercises: the rotlab names (fnmatch patterns on the
    #: qualified name, e.g. "rx", "Quaternion.*") the learner's code may use;
    #: every other rotlab (or scipy.spatial.transform) object is a stand-in
    #: (see :func:`library_stand_ins`). None: no such check (value exercises).
    allow: tuple | None = None
    #: Patterns that are stand-ins even where ``allow`` matches them.
    deny: tuple = ()
    #: How many of ``hints`` are nudges (the rest are stronger hints).
    nudges: int = 0
    #: The graded check cells of the solution notebook, ``((grade_id, points), ...)``: usually
    #: one, ``"<id>-check"`` (tests/test_exercise_steps.py compares them with the notebook's
    #: nbgrader metadata).
    checks: tuple = ()
    #: For "implement" exercises: the library functions that do what it asks, by their name inside
    #: rotlab ("rx", "Quaternion.inv"): the learner's code must not call them (each is a stand-in
    #: under ``allow``/``deny``; tests/test_exercise_stand_ins.py hands each one in, in several forms).
    library: tuple = ()

    @property
    def points(self) -> int:
        """The exercise's points in a graded course: the sum over its check cells."""
        return sum(p for _, p in self.checks)

    def tier(self, level: int) -> str:
        """"nudge" or "stronger" for hint ``level`` (from 1)."""
        return NUDGE if level <= self.nudges else STRONGER


EXERCISES: dict[str, Exercise] = {}


def _exercise(id, notebook, kind, title, nudges, stronger=(), options=(), allow=None, deny=(), points=1,
              library=()):
    """Register the decorated checker as exercise ``id`` of ``notebook``: the exercise's record.

    ``nudges`` point the way; ``stronger`` hints give more away, but neither
    holds the solution's code or the answer (tests/test_exercise_hints.py
    compares them with the solution notebooks). ``kind`` is "value" or
    "function"; every "function" exercise asks the learner to write the
    function, so it gives ``allow`` (possibly empty) and ``library``, the
    library functions that would answer it (at least one; each must be a
    stand-in under ``allow`` and ``deny``). ``points``: the graded points of
    its check cell ``"<id>-check"``, or ``{grade_id: points}`` for an exercise
    checked in several cells. The record holds no answer: the package a graded
    class installs must not (tests/test_package_answers.py); right and wrong
    answers are in the tests and the solution notebook (README, "Adding an exercise").
    """
    if kind not in ("value", "function"):
        raise ValueError(f"exercise {id!r}: kind is 'value' or 'function', not {kind!r}")
    if kind == "function" and allow is None:
        raise ValueError(f"exercise {id!r}: a function exercise says which rotlab names it allows (allow=...)")
    if not nudges:
        raise ValueError(f"exercise {id!r}: give at least one nudge")
    checks = tuple((points if isinstance(points, dict) else {f"{id}-check": points}).items())
    if not checks or not all(isinstance(p, int) and p > 0 for _, p in checks):
        raise ValueError(f"exercise {id!r}: points are whole numbers above 0, not {points!r}")
    library = tuple(library)
    if kind == "function":
        if not library:
            raise ValueError(f"exercise {id!r}: a function exercise names the library functions that would answer "
                             "it (library=(...)): the learner's code must not call them")
        for name in library:
            if _rotlab_object(name) is _MISSING:
                raise ValueError(f"exercise {id!r}: library={name!r} is not a name inside rotlab")
            if not (_matches(name, deny) or not _matches(name, allow)):
                raise ValueError(f"exercise {id!r}: library={name!r} is allowed by allow=..., so it would pass as "
                                 "the learner's code: deny it, or narrow allow")
    elif library:
        raise ValueError(f"exercise {id!r}: only a function exercise names library functions")

    def register(func):
        EXERCISES[id] = Exercise(id, notebook, kind, title, tuple(nudges) + tuple(stronger), func, tuple(options),
                                 None if allow is None else tuple(allow), tuple(deny), len(nudges), checks, library)
        return func

    return register


def _rotlab_object(name: str):
    """The object that ``name`` ("rx", "Quaternion.inv") is inside rotlab, or _MISSING (read, never run)."""
    obj = rotlab
    for part in name.split("."):
        obj = _static_attr(obj, part)
        if obj is _MISSING:
            return _MISSING
    return obj


def library_functions(exercise_id: str) -> list:
    """The library functions that would answer exercise ``exercise_id`` (its record's ``library``), as objects.

    >>> [f.__qualname__ for f in library_functions("quaternion-inverse")]
    ['Quaternion.inv']
    """
    out = []
    for name in EXERCISES[exercise_id].library:
        obj = rotlab
        for part in name.split("."):
            obj = getattr(obj, part)
        out.append(obj)
    return out


def exercise_ids(notebook: str | None = None) -> list:
    """Ids of all exercises, or of one notebook's (e.g. ``"04_euler_angles"``)."""
    return [e.id for e in EXERCISES.values() if notebook is None or e.notebook == notebook]


# ---------------------------------------------------------------------------
# The public functions.
# ---------------------------------------------------------------------------

def check(exercise_id, answer=..., **options) -> Feedback:
    """Check an answer and return a :class:`Feedback` (raise in strict mode if it fails).

    The grader (:mod:`rotlab.grading`) decides a graded notebook's points with the same
    function, :func:`feedback`, run in its own process on the answers the learner's kernel
    hands over: what ``check`` says here is the grade's verdict, except that the grader
    also tries a function on inputs of its own.

    Parameters
    ----------
    exercise_id : str
        The id shown in the exercise, e.g. ``"euler-80"``.
    answer
        A value, or your function (not its result) for "implement" exercises.
    **options
        Extra information some exercises need, e.g. ``seq=`` and ``degrees=``
        for ``"euler-80"``.
    """
    stale = _stale_answers.get(exercise_id) if isinstance(exercise_id, str) else None
    if stale and exercise_id in EXERCISES:
        ex = EXERCISES[exercise_id]
        fb = Feedback(ex.id, ex.title, NOT_ATTEMPTED, stale)
    else:
        fb = feedback(exercise_id, answer, **options)
    if strict_mode() and not fb.passed:
        raise ExerciseCheckFailed(repr(fb))
    return fb


#: Set by :mod:`rotlab.exercises.kernel` while a check cell runs in a kernel: {exercise id: message} for a check
#: whose answer comes from an answer cell that failed when it last ran (the value is left from before). Only
#: :func:`check` reads it; the grader (:func:`feedback`) runs every cell afresh and sees no such value.
_stale_answers: dict = {}


#: What :func:`rotlab.exercises.kernel.mark_run` records for an answer cell that failed on the
#: ``raise NotImplementedError()`` line nbgrader's release puts there: the learner has not answered yet.
NOT_ANSWERED = "not answered"


def not_answered_message() -> str:
    """What a check says after its answer cell stopped on nbgrader's untouched ``raise NotImplementedError()``.

    >>> not_answered_message()
    'You have not answered yet: your answer cell still has its raise NotImplementedError() line. Put your answer in place of it (and of any ...), run that cell, then this one.'
    """
    return ("You have not answered yet: your answer cell still has its raise NotImplementedError() line. Put your "
            "answer in place of it (and of any ...), run that cell, then this one.")


def stale_answer_message(names, error: str) -> str:
    """What a check says when its answer ``names`` come from an answer cell that failed (``error``) when it last ran.

    >>> stale_answer_message(["classic_seq"], "SyntaxError")
    'Your answer cell failed when it last ran (SyntaxError), so classic_seq still holds the value from before: fix that cell and run it, then this one.'
    """
    names = list(names)
    if error == NOT_ANSWERED:
        return not_answered_message()
    listed = names[0] if len(names) == 1 else ", ".join(names[:-1]) + f" and {names[-1]}"
    hold = "holds" if len(names) == 1 else "hold"
    return (f"Your answer cell failed when it last ran ({error}), so {listed} still {hold} the value from before: "
            "fix that cell and run it, then this one.")


def feedback(exercise_id, answer=..., **options) -> Feedback:
    """The :class:`Feedback` of :func:`check`, never raising (strict mode is the caller's business)."""
    ex = EXERCISES.get(exercise_id) if isinstance(exercise_id, str) else None
    if ex is None:
        known = ", ".join(EXERCISES)
        fb = Feedback(str(exercise_id), "unknown exercise", INVALID,
                      f"There is no exercise {exercise_id!r}. Known ids: {known}.")
    else:
        unknown = sorted(set(options) - set(ex.options))
        if unknown:
            allowed = ", ".join(ex.options) or "none"
            fb = Feedback(ex.id, ex.title, INVALID,
                          f"check({ex.id!r}, ...) does not take the option(s) {', '.join(unknown)} "
                          f"(it takes: {allowed}).")
        elif ex.allow is not None and (found := answer_stand_ins(answer, ex)):
            fb = Feedback(ex.id, ex.title, INVALID, _stand_in_message(ex, answer, found))
        else:
            fb = _run_checker(ex, answer, options)
    return fb


def _run_checker(ex, answer, options) -> Feedback:
    """Run ``ex``'s checker on ``answer``; for an "implement" exercise, while recording what the function runs.

    The checker calls the learner's function only through :func:`_call` and :func:`_holds_on_all`. An
    answer that is a :class:`rotlab.grading.judge.RemoteFunction` (the grader's handle on a function in the
    learner's kernel) brings its own record, made in that kernel; any other function is recorded here
    (:mod:`rotlab.grading.recorder`). Library functions that stand in for the learner's code, found by
    what ran, make the answer "invalid" whatever the checker said.
    """
    remote = getattr(answer, "_rotlab_remote", False) is True
    record = ex.kind == "function" and ex.allow is not None and callable(answer) and not remote
    with (recorder.recording() if record else contextlib.nullcontext()) as rec:
        try:
            message = ex.checker(answer, **options)
            fb = Feedback(ex.id, ex.title, CORRECT, message)
        except _Outcome as out:
            fb = Feedback(ex.id, ex.title, out.status, out.message)
        except Exception as exc:  # a checker must never show a traceback
            fb = Feedback(ex.id, ex.title, INVALID,
                          f"The checker could not use this answer ({type(exc).__name__}: {exc}).")
    if remote:
        entries, tampering = answer.entries(), answer.tampering()
    elif rec is not None:
        entries, tampering = rec.entries, rec.tampering
    else:
        return fb
    if tampering:
        return Feedback(ex.id, ex.title, INVALID, tampering_message(answer, tampering))
    if ex.allow is not None and (found := ran_stand_ins(entries, ex.allow, ex.deny)):
        return Feedback(ex.id, ex.title, INVALID, ran_message(ex, answer, found))
    return fb


_hint_level: dict[str, int] = {}

#: What :func:`hint` may show: "all" (nudges, then stronger hints) or "nudges" (set by :func:`configure`).
_HINT_MODES = ("all", "nudges")
_settings = {"hints": "all"}
#: The settings a course fixed (``configure(..., course=True)``, the line tools/make_course.py writes
#: into a graded release): a later call cannot change them.
_fixed_by_course: dict = {}
_NO_FURTHER = "This course allows no further hints for this exercise."


def configure(hints=None, *, course=False) -> dict:
    """Set how much help the course gives; returns the settings now in force.

    Parameters
    ----------
    hints : {"all", "nudges"}, optional
        ``"all"`` (the default, for self-paced learners): :func:`hint` goes on
        from the nudges to the stronger hints. ``"nudges"`` (a graded course):
        :func:`hint` stops at the last nudge of each exercise and says that the
        course allows no further hints.
    course : bool
        Set by the course (the line ``make course`` writes into a graded
        release): the setting then holds for the rest of the kernel, and a
        later ``configure`` that would change it raises ``PermissionError``.
        (The grader's scan also names every ``configure`` call in a learner's
        cell.)

    Examples
    --------
    >>> from rotlab.exercises import configure
    >>> configure(hints="nudges")
    {'hints': 'nudges'}
    >>> configure(hints="all")
    {'hints': 'all'}
    """
    if not isinstance(course, bool):
        raise TypeError(f"course must be True or False, got {course!r}")
    if hints is not None:
        if hints not in _HINT_MODES:
            raise ValueError(f"hints must be one of {', '.join(map(repr, _HINT_MODES))}, got {hints!r}")
        fixed = _fixed_by_course.get("hints")
        if fixed is not None and hints != fixed:
            raise PermissionError(f"This course set hints={fixed!r}; a notebook cannot change it "
                                  f"(ask your instructor).")
        _settings["hints"] = hints
        if course:
            _fixed_by_course["hints"] = hints
    elif course:
        raise ValueError("course=True needs the setting to fix, e.g. configure(hints='nudges', course=True)")
    return dict(_settings)


def hint(exercise_id, level=None) -> Hint:
    """The next hint for an exercise, or the hint of a given ``level`` (from 1).

    Without a level, each call (per exercise, for as long as the kernel runs)
    shows the next hint: 1, 2, ... up to the last, which then stays and says
    it is the last. So re-running a hint cell ``hint("slerp")`` escalates. An
    explicit level shows that hint; later calls without a level go on from the
    highest hint seen. The first hints are nudges, the later ones stronger
    hints (``.tier``); under ``configure(hints="nudges")`` only the nudges are
    shown, and asking for more says that the course allows no further hints.
    The reference solution is not a hint: :func:`rotlab.exercises.solution`.
    """
    ex = EXERCISES.get(exercise_id) if isinstance(exercise_id, str) else None
    if ex is None:
        return Hint(str(exercise_id), 1, 1, f"There is no exercise {exercise_id!r}. Known ids: {', '.join(EXERCISES)}.")
    limited = _settings["hints"] == "nudges"
    total = ex.nudges if limited else len(ex.hints)
    if isinstance(level, np.integer):
        level = int(level)
    note = ""
    if level is None:
        wanted = _hint_level.get(ex.id, 0) + 1
        level = min(wanted, total)
        if limited and wanted > total:
            note = _NO_FURTHER
    elif isinstance(level, bool) or not isinstance(level, int) or not 1 <= level <= len(ex.hints):
        return Hint(ex.id, 1, total, f"Level must be a whole number from 1 to {total}; here is hint 1: {ex.hints[0]}",
                    ex.tier(1), limited=limited)
    elif level > total:  # a stronger hint, in a course that gives nudges only
        return Hint(ex.id, total, total, ex.hints[total - 1], ex.tier(total),
                    f"Hint {level} is a stronger hint. {_NO_FURTHER}", limited=True)
    _hint_level[ex.id] = max(_hint_level.get(ex.id, 0), level)
    return Hint(ex.id, level, total, ex.hints[level - 1], ex.tier(level), note, limited=limited)


# ---------------------------------------------------------------------------
# Helpers: answers to arrays, calling learners' functions, formatting.
# ---------------------------------------------------------------------------

def _fmt(x, digits=4) -> str:
    """A deterministic short form of a number or array (no -0)."""
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 0:
        v = round(float(arr), digits)
        text = f"{v:.{digits}f}".rstrip("0").rstrip(".")
        return "0" if text in ("-0", "", "-") else text
    return "(" + ", ".join(_fmt(v, digits) for v in arr.ravel()) + ")"


def _degrees(x, digits=1) -> str:
    """An angle in degrees in words: "0.3 degrees", "1 degree"."""
    text = _fmt(x, digits)
    return f"{text} degree" + ("" if text == "1" else "s")


def _kind(x) -> str:
    if isinstance(x, np.ndarray):
        return f"an array of shape {x.shape}"
    if callable(x):
        return "a function"
    return f"a {type(x).__name__}"


def _require_value(answer):
    if answer is ...:
        raise _NotAttempted(_VALUE_NOT_ATTEMPTED)
    if callable(answer) and not isinstance(answer, Quaternion):
        raise _Invalid("This exercise wants a value, but you gave a function: call it and pass its result.")
    return answer


def _require_function(answer):
    if answer is ...:
        raise _NotAttempted("Replace the ... by your function and run the cell again.")
    if not callable(answer) or isinstance(answer, type):
        raise _Invalid(f"This exercise wants your function itself (e.g. check(id, my_function)), but you gave {_kind(answer)}.")
    return answer


def _plural(what) -> bool:
    """Is ``what`` ("your angles", "angles", "your answer") a plural noun?"""
    return what.split()[-1] in ("angles", "steps")


def _parts(x):
    """The numbers of a tuple or list of numbers and arrays (a scalar and a vector, say), or None."""
    if not isinstance(x, (tuple, list)) or not x:
        return None
    try:
        parts = [np.asarray(p, dtype=float).ravel() for p in x]
    except (TypeError, ValueError):
        return None
    if len({p.size for p in parts}) < 2:
        return None  # all parts alike: a plain nested list, not pieces to join
    return np.concatenate(parts)


def _shape_words(shape) -> str:
    """What an answer of ``shape`` is, in words: "a single number", "a 3x3 matrix", "4 numbers"."""
    if shape == ():
        return "a single number"
    if tuple(shape) == (3, 3):
        return "a 3x3 matrix"
    return f"{shape[0]} numbers" if len(shape) == 1 else f"an array of shape {shape}"


def _ragged(x, depth=0) -> str:
    """Why nested lists ``x`` make no array, if their rows differ in length: "its rows differ in length
    (3, 3 and 2 numbers)"; "" if that is not what is wrong."""
    if not isinstance(x, (list, tuple)) or depth > 4:
        return ""
    rows = [r for r in x if isinstance(r, (list, tuple, np.ndarray))]
    if not rows:
        return ""
    if len(rows) < len(x):
        return "it mixes numbers and rows of numbers"
    lengths = [len(r) for r in rows]
    if len(set(lengths)) > 1:
        listed = ", ".join(map(str, lengths[:-1])) + f" and {lengths[-1]}"
        what = "rows" if depth == 0 else f"rows at depth {depth + 1}"
        return f"its {what} differ in length ({listed} numbers)" if depth == 0 else f"its {what} differ in length ({listed} entries)"
    for r in rows:
        inner = _ragged(list(r) if isinstance(r, np.ndarray) else r, depth + 1)
        if inner:
            return inner
    return ""


def _array(x, shape, what="your answer", finite=True, note="") -> np.ndarray:
    """Convert to a float array of the given shape or raise a friendly _Invalid.

    ``note`` is added to a wrong-shape message (e.g. what a 4-number result means for this exercise).
    """
    are, it = ("are", "they") if _plural(what) else ("is", "it")
    if x is None:
        raise _Invalid(f"{what} {are} None: did you forget a return statement?")
    if x is ...:
        raise _NotAttempted(_VALUE_NOT_ATTEMPTED)
    if isinstance(x, Quaternion):
        x = x.array
    if isinstance(x, (str, bytes, dict)):
        want = "a number" if shape == () else f"numbers of shape {shape}"
        raise _Invalid(f"{what} should be {want}, but {it} {are} {_kind(x)}.")
    if isinstance(x, (np.ndarray, complex, np.complexfloating)) and np.iscomplexobj(x):
        z = np.asarray(x)
        if np.max(np.abs(z.imag), initial=0.0) > 1e-9:
            raise _Invalid(f"{what} contains complex numbers; rotations are real (np.linalg.eig returns complex "
                           "arrays: take np.real(...) of the eigenvector you need).")
        x = z.real
    try:
        arr = np.array(x, dtype=float)
    except (TypeError, ValueError):
        joined = _parts(x)
        if joined is not None and joined.size == int(np.prod(shape)) and len(shape) == 1:
            raise _Invalid(f"{what} should be one array of {shape[0]} numbers, but {it} {are} {_kind(x)} of "
                           f"{len(x)} pieces of different sizes: join them, e.g. np.concatenate([[s], v]).") from None
        ragged = _ragged(x)
        if ragged:
            if it == "they":
                ragged = ragged.replace("its ", "their ", 1).replace("it mixes", "they mix", 1)
            raise _Invalid(f"{what} should be {_shape_words(shape)}, but {ragged}.") from None
        raise _Invalid(f"{what} should be numbers of shape {shape}, but {it} {are} {_kind(x)} that is not all numbers.") from None
    if arr.shape != tuple(shape):
        want = _shape_words(shape)
        hint_4 = " (a quaternion has 4 numbers, (w, x, y, z))" if shape == (4,) else ""
        has = "have" if _plural(what) else "has"
        raise _Invalid(f"{what} should be {want}{hint_4}{note}, but {it} {has} shape {arr.shape}.")
    if finite and not np.all(np.isfinite(arr)):
        raise _Wrong(f"{what} contain{'' if _plural(what) else 's'} NaN or infinite values.")
    return arr


def _scalar(x, what="your answer") -> float:
    """One number: a Python or numpy number, a 0-d array or any one-element array or list.

    Booleans and anything with more than one number are rejected with a message.
    """
    if isinstance(x, (bool, np.bool_)) or (isinstance(x, np.ndarray) and x.dtype == bool):
        raise _Invalid(f"{what} should be a number, but it is {x!r}.")
    if isinstance(x, (list, tuple, np.ndarray)):
        try:
            arr = np.asarray(x, dtype=float)
        except (TypeError, ValueError):
            arr = None
        if arr is not None and arr.size == 1:
            return float(_array(arr.reshape(()), (), what))
        if arr is not None and arr.size > 1:
            raise _Invalid(f"{what} should be a single number, but it has {arr.size} numbers (shape {arr.shape}).")
    return float(_array(x, (), what))


def _bool_option(value, name="degrees") -> bool:
    """A yes/no option: True/False, numpy booleans, or the numbers 1 and 0."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)) and value in (0, 1):
        return bool(value)
    raise _Invalid(f"{name} must be True or False (1 or 0 also work), got {value!r}.")


def _call(func, args):
    """Call a learner's function; NotImplementedError means not attempted.

    The message says what happened, not on which input: :func:`_in` (or the
    :func:`_case` block around the call) adds that, once.
    """
    try:
        # The checks feed degenerate inputs on purpose (equal keys, antiparallel vectors): numpy's
        # "invalid value encountered in divide" would only repeat, with a temporary file path, what
        # the feedback then explains about the NaN the function returned.
        with np.errstate(all="ignore"):
            return learner_side.call(func, args)
    except NotImplementedError:
        raise _NotAttempted(_FUNC_NOT_ATTEMPTED) from None
    except Exception as exc:
        raise _Wrong(f"your function raised {type(exc).__name__}: {exc}") from None


def _holds_on_all(func, cases, alt_of, same) -> bool:
    """Does the learner's ``func`` give ``alt_of(*args)`` on every case ((args, where) pairs)?

    A diagnosis read off one input can be a coincidence (at q = i, p = j, -(q p) is p q; at 90 degrees
    about z, reading q as (x, y, z, w) turns x like twice the angle): a checker states one only when the
    function does that on every input tried. The extra calls print nothing and warn nothing.
    """
    for args, _ in cases:
        try:
            copies = tuple(a.copy() if isinstance(a, np.ndarray) else a for a in args)
            with np.errstate(all="ignore"), contextlib.redirect_stdout(io.StringIO()), warnings.catch_warnings():
                warnings.simplefilter("ignore")
                got = np.asarray(learner_side.call(func, copies), dtype=float)
            alt = np.asarray(alt_of(*args), dtype=float)
            if got.shape != alt.shape or not same(got, alt):
                return False
        except Exception:
            return False
    return True


def _in(where, out: _Outcome):
    """Prefix an outcome's message by the input it happened on (once: an outcome that has it keeps it)."""
    if isinstance(out, _NotAttempted) or out.where is not None:
        return out
    return type(out)(f"{where[0].upper() + where[1:]}: {out.message}", where=where)


@contextlib.contextmanager
def _case(where):
    """``with _case("for angle = 0.3"): ...``: an outcome raised inside is reported on that input."""
    try:
        yield
    except _Outcome as out:
        raise _in(where, out) from None


def _rot_angle(A, B) -> float:
    """The angle (radians) of the rotation A^T B, for rotation matrices A and B."""
    c = (np.trace(np.asarray(A).T @ np.asarray(B)) - 1.0) / 2.0
    return float(np.arccos(np.clip(c, -1.0, 1.0)))


def _is_rotation(M, atol=1e-6) -> bool:
    return bool(np.max(np.abs(M.T @ M - np.eye(3))) <= atol and np.linalg.det(M) > 0)


def _fmt_apart(x, ref, digits=4) -> str:
    """``x`` with the fewest decimals (``digits`` up to 12) that tell it apart from ``ref``.

    So that a message never reads "its norm is 1, not 1" for a norm of 1.00002.
    """
    for d in range(digits, 13):
        if _fmt(x, d) != _fmt(ref, d):
            return _fmt(x, d)
    return _fmt(x, 12)


#: Below this orthogonality error a matrix that is no rotation is "close to one" (rounded entries, a slip).
_NEAR_ROTATION = 2e-2


def _matrix_defect(M) -> str:
    """Why ``M`` (not a rotation to 1e-6) is not one, in words; every number stated is true to its last digit."""
    err = float(np.max(np.abs(M.T @ M - np.eye(3))))
    det = float(np.linalg.det(M))
    if err <= 1e-6 and det < 0:
        return (f"your matrix is orthogonal but has det = {_fmt(det, 3)}: a reflection, not a rotation "
                "(a sign or a row/column order is off)")
    if err < _NEAR_ROTATION and det > 0:
        return (f"your matrix is close to a rotation but not one (det = {_fmt_apart(det, 1.0, 3)}, "
                f"max|R^T R - I| = {_fmt_apart(err, 0.0, 3)}); if you rounded its entries, return them "
                "unrounded: the check compares to 1e-6")
    return f"your matrix is not a rotation (det = {_fmt(det, 3)}, max|R^T R - I| = {_fmt(err, 3)})"


def _close(a, b, atol) -> bool:
    return bool(np.allclose(a, b, rtol=0.0, atol=atol))


def _same_q(a, b, atol) -> bool:
    """Same rotation for unit quaternion arrays (q and -q)."""
    return bool(min(np.linalg.norm(a - b), np.linalg.norm(a + b)) <= atol)


def _unit_q(q, what, atol=1e-6):
    n = float(np.linalg.norm(q))
    if abs(n - 1.0) > atol:
        rounded = (" (if you rounded it, return it unrounded: the check needs the norm within 1e-6 of 1)"
                   if abs(n - 1.0) < 5e-3 else "")
        raise _Wrong(f"{what} is not a unit quaternion: its norm is {_fmt_apart(n, 1.0)}, not 1{rounded}.")
    return q


def _diagnose(got, expected, alternatives, same, base_message):
    """Return the message of the first alternative that ``got`` matches, else base_message."""
    for alt, message in alternatives:
        try:
            if alt is not None and same(got, alt):
                return message
        except Exception:  # an alternative that cannot be built is simply skipped
            continue
    return base_message


def _matrix_function_check(func, cases, expected_of, alternatives_of, what="your matrix"):
    """Run a function returning 3x3 matrices over ``cases`` ((args, description) pairs)."""
    for args, where in cases:
        expected = expected_of(*args)
        with _case(where):
            got = _array(_call(func, args), (3, 3), what)
            if _close(got, expected, COMPUTED_ATOL):
                continue
            if not _is_rotation(got, 1e-6):
                base = _matrix_defect(got) + "."
            else:
                base = f"your matrix is a rotation, but not the expected one (they differ by a rotation of {_degrees(np.rad2deg(_rot_angle(got, expected)), 1)})."
            alts = [(expected.T, "your matrix is the transpose of the expected one, i.e. the inverse rotation: "
                                 "check the signs of the sines (right-hand rule).")]
            alts += alternatives_of(*args)
            msg = _diagnose(got, expected, alts, lambda a, b: _close(a, b, 1e-6), base)
            raise _Wrong(msg)


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


# ---------------------------------------------------------------------------
# Tolerances for typed-in numbers: half a unit of the last typed decimal.
# ---------------------------------------------------------------------------

def _decimals(value) -> int:
    """How many decimals a number was typed with: 12.5 -> 1, 12 -> 0, 0.1234 -> 4.

    A computed number (np.degrees(...), 57.2957...) has as many as a float
    holds; this stops at 12. 0.1 + 0.2 (= 0.30000000000000004) counts as 1.
    """
    v = float(value)
    if not math.isfinite(v):
        return 12
    for d in range(12):
        # a double typed with d decimals, or a float32 of one (np.float32(0.1234) is 0.12340000271797...)
        if abs(v - round(v, d)) <= 1e-12 * max(1.0, abs(v)) or (d < 8 and float(np.float32(round(v, d))) == v):
            return d
    return 12


def _half_units(values) -> np.ndarray:
    """Half a unit of each value's last typed decimal (how far rounding can have moved it)."""
    arr = np.asarray(values, dtype=float)
    return np.array([0.5 * 10.0 ** -_decimals(v) for v in arr.ravel()]).reshape(arr.shape)


def _typed_atol(values, cap=TYPED_ATOL, floor=TYPED_FLOOR_ATOL) -> np.ndarray:
    """Entry-wise tolerances for typed numbers: their half units, clipped to [floor, cap]."""
    return np.clip(_half_units(values), floor, cap)


def _typed_close(got, expected, cap=TYPED_ATOL, floor=TYPED_FLOOR_ATOL) -> bool:
    """Is every typed number within rounding (its half unit, clipped) of the expected one?"""
    got, expected = np.asarray(got, dtype=float), np.asarray(expected, dtype=float)
    return bool(np.all(np.abs(got - expected) <= _typed_atol(got, cap, floor) + 1e-12))


def _typed_near(got, expected, cap=TYPED_ATOL) -> bool:
    """Close enough to call a miss "close" (every entry within 10 times the largest tolerance).

    The bound is inclusive with room for float noise, so that 0.2 and 0.3, both 0.05 from 0.25, are
    treated alike.
    """
    return bool(np.all(np.abs(np.asarray(got, dtype=float) - np.asarray(expected, dtype=float)) <= 10 * cap * (1 + 1e-9)))


def _typed_miss(got, expected, cap=TYPED_ATOL, floor=TYPED_FLOOR_ATOL) -> str:
    """Why typed numbers near the expected ones do not pass, in words (every number stated is true).

    Names the entry furthest outside its tolerance and either how many
    decimals to give (when its typed precision is coarser than ``cap``) or the
    most rounding to its decimals can explain. It does not say how far off the
    entry is: a distance d leaves two candidates, value - d and value + d, one
    of them the answer.
    """
    shape = np.shape(got)
    got, expected = np.asarray(got, dtype=float).ravel(), np.asarray(expected, dtype=float).ravel()
    err = np.abs(got - expected)
    i = int(np.argmax(np.round(err - _typed_atol(got, cap, floor), 12)))  # ties (float noise) go to the first
    value, d = got[i], _decimals(got[i])
    if len(shape) == 2:
        where = f" (row {i // shape[1] + 1}, column {i % shape[1] + 1})"
    else:
        where = f" (number {i + 1} of {got.size})" if got.size > 1 else ""
    if 0.5 * 10.0 ** -d > cap * (1 + 1e-9):
        # Typed too coarsely for the check: whether or not the right value rounds to it, say only that.
        need = math.ceil(-math.log10(2 * cap) - 1e-9)
        typed = "as a whole number" if d == 0 else f"with {'one decimal' if d == 1 else f'{d} decimals'}"
        return f"{_fmt(value, 6)}{where} is typed {typed}, too coarse for this check: give at least {need} decimals."
    head = f"{_fmt(value, 6)}{where} is off by more than"
    if d >= 7:
        return f"{head} computing error explains (at most {_fmt(floor, 6)})."
    return f"{head} rounding to {d} decimals explains (at most {_fmt(max(0.5 * 10.0 ** -d, floor), 6)})."


def _typed_rotation_tol(angles, degrees) -> float:
    """How far (radians) the rotation of three typed angles may be from the right one.

    Rounding each angle by at most its half unit h_i turns the rotation by at
    most h_1 + h_2 + h_3 (see the note above :data:`TYPED_DEGREES`), clipped
    to [TYPED_FLOOR_DEGREES, TYPED_DEGREES] degrees.
    """
    total_deg = _typed_rounding_degrees(angles, degrees)
    return math.radians(min(max(total_deg, TYPED_FLOOR_DEGREES), TYPED_DEGREES)) + 1e-12


def _typed_rounding_degrees(angles, degrees) -> float:
    """How far (degrees) rounding can have turned the rotation of three typed angles: the sum of their half
    units, or, for angles converted from numbers typed in the other unit (np.radians([10.1, 20.2, 30.3])
    with degrees=False), the half units of those numbers, whichever is larger."""
    arr = np.asarray(angles, dtype=float)
    total = float(np.sum(_half_units(arr)))
    as_typed = total if degrees else math.degrees(total)
    converted = float(np.sum(_half_units(np.rad2deg(arr) if not degrees else np.deg2rad(arr))))
    as_converted = converted if not degrees else math.degrees(converted)
    return max(as_typed, as_converted)


def _other_unit_tol(angles, degrees) -> float:
    """How far (radians) the rotation of ``angles`` read in the other unit may be from the right one for
    the diagnosis "wrong unit" (the angles are in degrees if ``degrees`` is False, in radians if True).

    The angles may have been typed in that unit (each off by half a unit of its last decimal there:
    ``[0.12, 1.0, 0.34]`` in radians), or typed in the unit passed and converted (``np.radians([10.1,
    20.2, 30.3])`` with ``degrees=True``: many decimals, but each the conversion of a one-decimal
    number). The larger of the two rounding bounds, capped at 5 degrees (beyond that, "close" means
    little) and at least :data:`TYPED_FLOOR_DEGREES`. Not a pass: only which unit the angles are in.
    """
    arr = np.asarray(angles, dtype=float)
    in_other = float(np.sum(_half_units(arr)))                 # typed in the other unit
    in_other_rad = math.radians(in_other) if not degrees else in_other
    converted = np.deg2rad(arr) if not degrees else np.rad2deg(arr)   # the same numbers in the unit passed
    from_passed = float(np.sum(_half_units(converted)))
    from_passed_rad = math.radians(from_passed) if degrees else from_passed
    bound = max(in_other_rad, from_passed_rad)
    return math.radians(min(max(math.degrees(bound), TYPED_FLOOR_DEGREES), 5.0)) + 1e-12


def _other_unit_note(degrees, err, passes) -> str:
    """What to add to a wrong-unit diagnosis when the angles, read in the other unit, are near but not
    within what the check accepts: how near (every number true), so that the learner knows what comes next."""
    if passes:
        return ""
    unit = "radians" if degrees else "degrees"
    return (f" Read as {unit}, they are {_degrees(math.degrees(err), 2)} from the rotation, which rounding them "
            "can explain; with the unit fixed, the check tells you whether they are precise enough.")


def _typed_rotation_miss(angles, degrees, err) -> str:
    """Why three typed angles whose rotation is ``err`` radians off do not pass (every number stated is true)."""
    arr = np.asarray(angles, dtype=float)
    bound = float(np.sum(_half_units(arr)))
    bound_deg = bound if degrees else math.degrees(bound)
    tol_deg = math.degrees(_typed_rotation_tol(angles, degrees) - 1e-12)
    precision = _typed_precision(angles)
    head = f"the rotation your angles give is {_degrees(math.degrees(err), 2)} away from the right one"
    converted_deg = _typed_rounding_degrees(angles, degrees)
    if converted_deg > bound_deg:
        # The angles are conversions of numbers typed in the other unit (np.radians of one-decimal degrees):
        # describe those numbers, not the conversion's many decimals.
        other = np.rad2deg(arr) if not degrees else np.deg2rad(arr)
        unit = "degrees" if not degrees else "radians"
        precision = f"{_typed_precision(other)} in {unit} (then converted)"
        if converted_deg > TYPED_DEGREES + 1e-9:
            typed = "as" if precision.startswith("whole") else "with"
            return (f"{head}. Typed {typed} {precision}, rounding alone could turn it by up to "
                    f"{_degrees(converted_deg, 2)}, more than this check allows ({_degrees(tol_deg, 2)}): give at "
                    "least one decimal in degrees.")
        return (f"{head}, more than rounding to {precision} explains (at most {_degrees(tol_deg, 2)}): check each "
                "angle (one degree off in one angle turns the rotation by one degree).")
    if bound_deg > TYPED_DEGREES + 1e-9:
        more = "" if degrees else " (about three in radians)"
        if " to " in precision:
            # Mixed: 1.0 among 0.58s reads as a whole number, and its half unit (0.5 rad = 29 degrees) is no
            # bound the learner would recognise: say what to do only.
            return (f"{head}, more than this check allows ({_degrees(tol_deg, 2)}): give every angle with at "
                    f"least one decimal in degrees{more}.")
        typed = f"as {precision}" if precision == "whole numbers" else f"with {precision}"
        return (f"{head}. Typed {typed}, rounding alone could turn it by up to {_degrees(bound_deg, 2)}, "
                f"more than this check allows ({_degrees(tol_deg, 2)}): give at least one decimal in degrees{more}.")
    if min(_decimals(a) for a in np.ravel(angles)) >= 7:
        return f"{head}, more than computing error explains (at most {_degrees(tol_deg, 2)}): check each angle."
    return (f"{head}, more than rounding to {precision} explains (at most {_degrees(tol_deg, 2)}): check each "
            "angle (one degree off in one angle turns the rotation by one degree).")


def _typed_precision(values) -> str:
    """Words for how the numbers were typed: 'whole numbers', 'one decimal', '3 decimals', '0 to 2 decimals'."""
    ds = [_decimals(v) for v in np.asarray(values, dtype=float).ravel()]
    if min(ds) != max(ds):
        return f"{min(ds)} to {max(ds)} decimals"
    return {0: "whole numbers", 1: "one decimal"}.get(ds[0], f"{ds[0]} decimals")


# ---------------------------------------------------------------------------
# The library standing in for the learner's code.
# ---------------------------------------------------------------------------

#: Modules whose objects count as "the library" (the checker, rotlab.exercises, and the grader, rotlab.grading, do not).
_LIBRARY = ("rotlab", "scipy.spatial.transform")
_NOT_LIBRARY = ("rotlab.exercises", "rotlab.grading")
#: Code that is never read (it is no learner's): these packages and the standard library.
_NOT_READ = frozenset({"numpy", "scipy", "matplotlib", "IPython", "ipykernel", "ipywidgets", "pytest", "_pytest",
                       "hypothesis", "rotlab"}) | frozenset(getattr(sys, "stdlib_module_names", ()))
_MISSING = object()
_MAX_DEPTH = 8


def _under(module, prefixes) -> bool:
    return isinstance(module, str) and any(module == p or module.startswith(p + ".") for p in prefixes)


def _static_attr(obj, name):
    """obj.name without running any code (no properties, no module __getattr__), or _MISSING."""
    try:
        return inspect.getattr_static(obj, name)
    except Exception:
        return _MISSING


def library_name(obj):
    """(pattern name, shown name) if ``obj`` is a callable of rotlab or scipy.spatial.transform, else None.

    The pattern name is the qualified name inside rotlab ("rx",
    "Quaternion.rotate"); scipy's start with "scipy:" so that no allow pattern
    of rotlab's matches them. The shown name is how the learner would spell it
    ("rotlab.rx", "rotlab.Quaternion.rotate", "scipy.spatial.transform.Rotation").
    """
    target = obj
    if isinstance(target, (classmethod, staticmethod)):
        target = target.__func__
    elif isinstance(target, property):
        target = target.fget
    if inspect.ismethod(target):
        target = target.__func__
    if isinstance(target, types.ModuleType):
        return None
    if isinstance(target, type) and issubclass(target, BaseException):
        return None  # rotlab.GimbalLockWarning and the like compute nothing
    owner = getattr(target, "__self__", None)
    if isinstance(target, types.BuiltinFunctionType) and owner is not None and not isinstance(owner, types.ModuleType):
        cls = owner if isinstance(owner, type) else type(owner)  # a compiled method of a library class
        module, qual = getattr(cls, "__module__", None), f"{cls.__qualname__}.{target.__name__}"
    elif isinstance(target, (type, types.FunctionType, types.BuiltinFunctionType)):
        module, qual = getattr(target, "__module__", None), getattr(target, "__qualname__", target.__name__)
    elif callable(target):  # a callable instance: a QuaternionSpline, a scipy Slerp
        module, qual = getattr(type(target), "__module__", None), type(target).__qualname__
    else:
        return None
    if not _under(module, _LIBRARY) or _under(module, _NOT_LIBRARY):
        return None
    if _under(module, ("scipy",)):
        return "scipy:" + qual, "scipy.spatial.transform." + qual
    top = qual.split(".")[0]
    shown = f"rotlab.{qual}" if _static_attr(rotlab, top) is not _MISSING else f"{module}.{qual}"
    return qual, shown


class _Refs:
    """What :func:`library_stand_ins` found while reading one answer."""

    def __init__(self):
        self.names = {}        # pattern name -> shown name
        self.classes = []      # library classes referred to: (class, pattern name, shown name)
        self.attrs = set()     # attribute names the code reads (x.rotate, q.inv())
        self.seen = set()      # ids of objects and code already read
        self.keep = []         # keep them alive, so that ids stay unique


def _read(obj, refs: _Refs, depth: int) -> None:
    """Collect the library objects ``obj`` is, holds or refers to."""
    if obj is _MISSING or depth > _MAX_DEPTH or id(obj) in refs.seen:
        return
    refs.seen.add(id(obj))
    refs.keep.append(obj)
    name = library_name(obj)
    if name is not None:
        refs.names.setdefault(*name)
        if isinstance(obj, type):
            refs.classes.append((obj, *name))
        return
    if isinstance(obj, functools.partial):
        for part in (obj.func, *obj.args, *obj.keywords.values()):
            _read(part, refs, depth + 1)
        return
    if inspect.ismethod(obj):
        _read(obj.__func__, refs, depth + 1)
        return
    wrapped = _static_attr(obj, "__wrapped__")
    if wrapped is not _MISSING:
        _read(wrapped, refs, depth + 1)
    if isinstance(obj, types.FunctionType):
        module = obj.__module__ if isinstance(obj.__module__, str) else ""
        if module.split(".")[0] in _NOT_READ and not obj.__code__.co_filename.startswith("<"):
            return  # a library's or tool's own code (code typed into a doctest or exec is read)
        cells = {}
        for var, cell in zip(obj.__code__.co_freevars, obj.__closure__ or ()):
            try:
                cells[var] = cell.cell_contents
            except ValueError:  # an empty cell
                continue
        for value in (*cells.values(), *(obj.__defaults__ or ()), *(obj.__kwdefaults__ or {}).values()):
            _read(value, refs, depth + 1)
        _read_code(obj.__code__, obj.__globals__, cells, refs, depth + 1)
        return
    if callable(obj) and not isinstance(obj, (type, types.BuiltinFunctionType)):
        # a callable object of the learner's (or np.vectorize, ...): its __call__ and what it holds
        call = _static_attr(type(obj), "__call__")
        if isinstance(call, types.FunctionType):
            _read(call, refs, depth + 1)
        for value in list(getattr(obj, "__dict__", {}).values())[:50]:
            if callable(value):
                _read(value, refs, depth + 1)


_LOADS_GLOBAL = ("LOAD_GLOBAL", "LOAD_NAME")
_LOADS_CELL = ("LOAD_DEREF", "LOAD_CLASSDEREF")
_LOADS_ATTR = ("LOAD_ATTR", "LOAD_METHOD")
_STORES = ("STORE_FAST", "STORE_NAME", "STORE_DEREF")


def _read_code(code, globals_, cells, refs: _Refs, depth: int) -> None:
    """Read a code object's bytecode: the globals, closure cells, imports and attribute chains it loads."""
    if id(code) in refs.seen or depth > _MAX_DEPTH:
        return
    refs.seen.add(id(code))
    refs.keep.append(code)
    builtin_names = vars(builtins)
    local = {}                   # names bound by an import inside the function
    current = _MISSING           # the object the last instruction left on the stack, if known
    imported = _MISSING          # the module of the last IMPORT_NAME (IMPORT_FROM reads from it)
    last_const, previous = None, None
    for ins in dis.get_instructions(code):
        op, arg = ins.opname, ins.argval
        if op in _LOADS_GLOBAL:
            current = local.get(arg, globals_.get(arg, builtin_names.get(arg, _MISSING)))
        elif op in _LOADS_CELL:
            current = cells.get(arg, local.get(arg, _MISSING))
        elif op.startswith("LOAD_FAST"):  # LOAD_FAST, _CHECK, _BORROW (3.14), pairs like LOAD_FAST_LOAD_FAST (3.13)
            name = arg[-1] if isinstance(arg, tuple) else arg
            current = local.get(name, _MISSING) if isinstance(name, str) else _MISSING
        elif op in _LOADS_ATTR:
            refs.attrs.add(arg)
            current = _static_attr(current, arg) if current is not _MISSING else _MISSING
        elif op == "IMPORT_NAME":  # `import a.b` binds a; `from a.b import c` and `import a.b as c` read a.b
            imported = current = sys.modules.get(arg if last_const else arg.split(".")[0], _MISSING)
        elif op == "IMPORT_FROM":
            current = _static_attr(imported, arg) if imported is not _MISSING else _MISSING
        elif op in _STORES:
            if current is not _MISSING and previous in ("IMPORT_NAME", "IMPORT_FROM"):
                local[arg] = current
            current = _MISSING
        else:
            current = _MISSING
        if op == "LOAD_CONST":
            last_const = arg
        if current is not _MISSING:
            _read(current, refs, depth)
        previous = op
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            _read_code(const, globals_, {**cells, **local}, refs, depth + 1)


def _matches(name, patterns) -> bool:
    return any(fnmatch.fnmatchcase(name, p) for p in patterns)


def library_stand_ins(func, allow=(), deny=()) -> list:
    """The rotlab (or scipy.spatial.transform) objects that ``func`` is or calls, outside ``allow``.

    An "implement" exercise asks for the learner's own code; this tells when
    the library stands in for it. ``func`` is read, never called:

    * the object itself: ``rotlab.rx``, ``functools.partial(rotlab.rx)``, a
      bound method (``rotlab.Quaternion.from_two_vectors``), a
      ``QuaternionSpline`` or another callable library object;
    * for a Python function (``def`` or ``lambda``): the globals, builtins and
      closure cells its bytecode loads, its default arguments, imports inside
      it, attribute chains on those (``rotlab.rx``, ``np.linalg.norm``,
      ``rotlab.interpolation.slerp``), nested functions and comprehensions,
      and, recursively, the learner's own functions it calls (not those of
      numpy, scipy, the standard library or other installed tools);
    * methods read on instances of a library class the code refers to:
      ``Quaternion(q).rotate(v)`` counts as ``Quaternion.rotate`` (by name, so
      a learner's own method of that name in the same code counts too).

    Parameters
    ----------
    func
        The learner's answer (anything; non-callables give ``[]``).
    allow, deny : sequence of str
        fnmatch patterns on the name inside rotlab ("rx", "Quaternion",
        "Quaternion.*"). A reference is a stand-in when it matches ``deny``,
        or does not match ``allow``. scipy's objects never match (their names
        start with "scipy:").

    Returns
    -------
    list of str
        The stand-ins as the learner would spell them ("rotlab.rx",
        "rotlab.Quaternion.rotate"), sorted; empty when there is none.

    Limits, honestly: this reads code, it does not run it. It does not see a
    library function reached at run time through a value it cannot know
    statically (``getattr(rotlab, "r" + "x")``, ``eval``/``exec``, a function
    passed in as an argument, an object fetched from a container or returned
    by another call, ``sys.modules[...]``), operators on library objects
    (``Quaternion(q) * Quaternion(p)`` is seen as a use of ``Quaternion``, not
    of its ``*``; ``q ** t`` is not told apart), compiled extensions other
    than scipy's rotation module, or code copied from the library's source.
    It is a guard against honest shortcuts, not a proof of authorship.

    Examples
    --------
    >>> import functools, rotlab
    >>> library_stand_ins(rotlab.rx)
    ['rotlab.rx']
    >>> library_stand_ins(functools.partial(rotlab.rx))
    ['rotlab.rx']
    >>> library_stand_ins(lambda a: rotlab.rx(a).T)
    ['rotlab.rx']
    >>> def tilt(alpha):
    ...     M = rotlab.complete_basis([1.0, 0.0, 0.0])
    ...     return rotlab.rz(alpha) @ rotlab.rx(alpha) @ M
    >>> library_stand_ins(tilt, allow=("rx", "rz", "complete_basis"))
    []
    >>> library_stand_ins(lambda q, v: rotlab.Quaternion(q).rotate(v), allow=("Quaternion", "Quaternion.*"),
    ...                   deny=("Quaternion.rotate",))
    ['rotlab.Quaternion.rotate']
    """
    if not callable(func):
        return []
    refs = _Refs()
    _read(func, refs, 0)
    names = dict(refs.names)
    for cls, pattern, shown in refs.classes:  # methods read on instances: Quaternion(q).rotate(v)
        for attr in refs.attrs:
            if not attr.startswith("__") and _static_attr(cls, attr) is not _MISSING:
                names.setdefault(f"{pattern}.{attr}", f"{shown}.{attr}")
    found = {shown for name, shown in names.items() if _matches(name, deny) or not _matches(name, allow)}
    return sorted(found)


def answer_stand_ins(answer, ex) -> list:
    """library_stand_ins for exercise ``ex``; an answer it cannot read is left to the checker.

    A function in a learner's kernel (a :class:`rotlab.grading.judge.RemoteFunction`) was read there.
    """
    if getattr(answer, "_rotlab_remote", False) is True:
        return list(answer.static_stand_ins)
    try:
        return library_stand_ins(answer, ex.allow, ex.deny)
    except Exception:  # reading code must never cost the learner a traceback
        return []


def _working(found) -> list:
    """The stand-ins that do the work, for the message: without data attributes (Quaternion.array) and
    without a class whose methods are listed too (Quaternion beside Quaternion.from_matrix); all of
    ``found`` if that would leave nothing."""
    def is_data(name):
        owner, _, attr = name.rpartition(".")
        if not owner.startswith("rotlab."):
            return False
        obj = rotlab
        for part in owner.split(".")[1:]:
            obj = _static_attr(obj, part)
            if obj is _MISSING:
                return False
        return isinstance(_static_attr(obj, attr), property)

    kept = [n for n in found if not is_data(n)]
    kept = [n for n in kept if not any(other.startswith(n + ".") for other in kept)]
    return kept or list(found)


def _what_may_be_used(ex) -> str:
    """"numpy is fine, and so is rotlab.X, but not rotlab.Y": what exercise ``ex`` lets a learner's code use."""
    usable = [f"rotlab.{a}" for a in (ex.allow or ()) if "*" not in a]
    may = "numpy is fine" + (f", and so is {', '.join(usable)}" if len(usable) == 1 else
                             f", and so are {', '.join(usable)}" if usable else "")
    barred = [f"rotlab.{d}" for d in ex.deny if "*" not in d and ".__" not in d]
    if barred:
        may += f", but not {', '.join(barred)}"
    return may


def _stand_in_message(ex, answer, found) -> str:
    """The kind explanation of a library stand-in for exercise ``ex`` (every name in it is one the learner used)."""
    if getattr(answer, "_rotlab_remote", False) is True:
        direct = None if answer.static_direct is None else (None, answer.static_direct)
    else:
        direct = library_name(answer.func if isinstance(answer, functools.partial) else answer)

    def owner(names):
        scipy = [n.startswith("scipy") for n in names]
        return "scipy's own" if all(scipy) else "rotlab's own" if not any(scipy) else "the libraries' own"

    if direct is not None:
        shown = direct[1]
        start = f"That is {owner([shown])} {shown.split('.')[-1]} ({shown}), not your code"
    else:
        shown = _working(found)
        listed = ", ".join(shown[:3]) + (", ..." if len(shown) > 3 else "")
        start = f"Your function hands the work to {listed}, {owner(shown)} version{'s' if len(shown) > 1 else ''}"
    may = _what_may_be_used(ex)
    return (f"{start}: the exercise is to write it yourself ({may}). This answer does not count until your own "
            "code does the work; afterwards, the library's version is a good one to compare yours with.")


def _ran_name(module: str, qualname: str):
    """(pattern name, shown name) of a library entry the recorder saw (see :func:`library_name`)."""
    qual = qualname
    for tail in (".__init__", ".__new__"):  # constructing an object counts as using its class
        if qual.endswith(tail):
            qual = qual[: -len(tail)]
    if _under(module, ("scipy",)):
        return "scipy:" + qual, "scipy.spatial.transform." + qual
    top = qual.split(".")[0]
    shown = f"rotlab.{qual}" if _static_attr(rotlab, top) is not _MISSING else f"{module}.{qual}"
    return qual, shown


def shown_name(module: str, qualname: str) -> str:
    """How a message names a library function (``rotlab.rz``, ``rotlab.Quaternion.inv``, ``rotlab.basic.axis_rotation``).

    >>> shown_name("rotlab.quaternion", "Quaternion.inv"), shown_name("rotlab.basic", "axis_rotation")
    ('rotlab.Quaternion.inv', 'rotlab.basic.axis_rotation')
    """
    return _ran_name(module, qualname)[1]


def ran_stand_ins(entries, allow=(), deny=()) -> list:
    """The library functions that ran (recorder entries: (module, qualname) pairs) outside ``allow``.

    The same rule as :func:`library_stand_ins`, applied to what ran instead of what the code names.

    >>> ran_stand_ins([("rotlab.basic", "rz")])
    ['rotlab.rz']
    >>> ran_stand_ins([("rotlab.basic", "rx"), ("rotlab.axis_angle", "complete_basis")], allow=("rx", "complete_basis"))
    []
    >>> ran_stand_ins([("rotlab.quaternion", "Quaternion.__init__"), ("rotlab.quaternion", "Quaternion.inv")],
    ...               allow=("Quaternion", "Quaternion.*"), deny=("Quaternion.inv",))
    ['rotlab.Quaternion.inv']
    """
    found = set()
    for module, qualname in entries:
        if not isinstance(module, str) or not isinstance(qualname, str):
            continue
        pattern, shown = _ran_name(module, qualname)
        if _matches(pattern, deny) or not _matches(pattern, allow):
            found.add(shown)
    return sorted(found)


def _answer_name(answer) -> str:
    name = getattr(answer, "__name__", None)
    return name if isinstance(name, str) and name.isidentifier() else "function"


def ran_message(ex, answer, found) -> str:
    """The stand-in message for library functions seen running inside the learner's function."""
    shown = _working(found)
    listed = ", ".join(shown[:3]) + (", ..." if len(shown) > 3 else "")
    may = _what_may_be_used(ex)
    what = "the function" if len(shown) == 1 else "functions"
    return (f"Your {_answer_name(answer)} calls {listed}: {what} that do{'es' if len(shown) == 1 else ''} what "
            f"you are asked to write ({may}). This answer does not count until your own code does the work; "
            "afterwards, the library's version is a good one to compare yours with.")


def tampering_message(answer, tampering) -> str:
    """The message when the learner's function blinded the recording of what it runs."""
    listed = "; ".join(tampering[:3])
    return (f"While your {_answer_name(answer)} ran, it did what stops the check from seeing which library "
            f"functions it uses ({listed}). Remove that from your code and run the cell again.")
