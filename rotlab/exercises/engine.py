r"""The registry of exercises and the public API: :func:`~rotlab.exercises.check`, :func:`~rotlab.exercises.hint`.

This module knows nothing about any particular exercise. It holds

* the registry: :class:`Exercise` (one exercise's record), :data:`EXERCISES`, the
  :func:`exercise` decorator the topic modules register their checkers with, :func:`exercise_ids`,
  :func:`library_functions`;
* the public :func:`check` and :func:`feedback` (the same verdict, never raising), strict mode
  (:func:`strict_mode`, :class:`ExerciseCheckFailed`), the messages of an answer that is not there
  (:func:`not_run_message`, :func:`stale_answer_message`), and :func:`hint` with the course's hint
  policy (:func:`configure`).

Its rooms: what the learner reads (:class:`~rotlab.exercises.boxes.Feedback`,
:class:`~rotlab.exercises.boxes.Hint`) is :mod:`rotlab.exercises.boxes`; the checkers are written
with :mod:`rotlab.exercises.toolkit` and :mod:`rotlab.exercises.tolerances`; the library standing
in for the learner's code is found by :mod:`rotlab.exercises.stand_ins`, from the code and, through
:mod:`rotlab.grading.recorder`, from what ran.

The exercises themselves live in one module per lecture notebook
(``nb01_keyframing`` ... ``nb07_slerp``), which import this module; this
module never imports them. The package ``rotlab.exercises`` imports them once,
which registers their exercises.
"""

from __future__ import annotations

import contextlib
import os
from dataclasses import dataclass
from typing import Callable

import numpy as np

import rotlab
from rotlab.grading import recorder

from .boxes import CORRECT, INVALID, NOT_ATTEMPTED, NUDGE, STRONGER, Feedback, Hint
from .stand_ins import (answer_stand_ins, in_rotlab, is_stand_in, ran_message, ran_stand_ins, stand_in_message,
                        tampering_message)
from .toolkit import Outcome

__all__ = [
    "check",
    "feedback",
    "hint",
    "configure",
    "ExerciseCheckFailed",
    "Exercise",
    "EXERCISES",
    "exercise",
    "exercise_ids",
    "library_functions",
    "strict_mode",
    "STRICT_ENV",
    "not_run_message",
    "not_answered_message",
    "stale_answer_message",
    "NOT_ANSWERED",
]

#: Environment variable that turns a failed check into an exception.
STRICT_ENV = "ROTLAB_STRICT_CHECKS"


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
    #: (see :func:`~rotlab.exercises.stand_ins.library_stand_ins`). None: no such check (value exercises).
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


def exercise(id, notebook, kind, title, nudges, stronger=(), options=(), allow=None, deny=(), points=1,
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
            if not in_rotlab(name):
                raise ValueError(f"exercise {id!r}: library={name!r} is not a name inside rotlab")
            if not is_stand_in(name, allow, deny):
                raise ValueError(f"exercise {id!r}: library={name!r} is allowed by allow=..., so it would pass as "
                                 "the learner's code: deny it, or narrow allow")
    elif library:
        raise ValueError(f"exercise {id!r}: only a function exercise names library functions")

    def register(func):
        EXERCISES[id] = Exercise(id, notebook, kind, title, tuple(nudges) + tuple(stronger), func, tuple(options),
                                 None if allow is None else tuple(allow), tuple(deny), len(nudges), checks, library)
        return func

    return register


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
            fb = Feedback(ex.id, ex.title, INVALID, stand_in_message(ex, answer, found))
        else:
            fb = _run_checker(ex, answer, options)
    return fb


def _run_checker(ex, answer, options) -> Feedback:
    """Run ``ex``'s checker on ``answer``; for an "implement" exercise, while recording what the function runs.

    The checker calls the learner's function only through :func:`~rotlab.exercises.toolkit.call` and
    :func:`~rotlab.exercises.toolkit.holds_on_all`. An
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
        except Outcome as out:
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
