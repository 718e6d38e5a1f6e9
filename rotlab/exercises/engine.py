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
  function, comparing rotations, formatting numbers, picking a diagnosis.

The exercises themselves live in one module per lecture notebook
(``nb01_keyframing`` ... ``nb07_slerp``), which import this module; this
module never imports them. The package ``rotlab.exercises`` imports them once,
which registers their exercises.
"""

from __future__ import annotations

import html
import os
from dataclasses import dataclass
from typing import Callable

import numpy as np

from rotlab import Quaternion

__all__ = [
    "check",
    "hint",
    "Feedback",
    "Hint",
    "ExerciseCheckFailed",
    "EXERCISES",
    "exercise_ids",
    "strict_mode",
    "STRICT_ENV",
]

#: Environment variable that turns a failed check into an exception.
STRICT_ENV = "ROTLAB_STRICT_CHECKS"

#: Tolerance, in degrees of rotation, for rotations typed in by hand
#: (angles rounded to the nearest degree still pass).
TYPED_DEGREES = 1.5

#: Entry-wise tolerance for typed-in matrices and numbers (rounded to ~3 digits).
TYPED_ATOL = 5e-3

#: Tolerance for results computed by a learner's function.
COMPUTED_ATOL = 1e-6

CORRECT, WRONG, NOT_ATTEMPTED, INVALID = "correct", "wrong", "not attempted", "invalid"
_LABEL = {CORRECT: "correct", WRONG: "not quite", NOT_ATTEMPTED: "not attempted", INVALID: "cannot check this answer"}
_COLOUR = {CORRECT: "#2e7d32", WRONG: "#c62828", NOT_ATTEMPTED: "#757575", INVALID: "#ef6c00"}
_ICON = {CORRECT: "&#10004;", WRONG: "&#10008;", NOT_ATTEMPTED: "&#8230;", INVALID: "?"}


def strict_mode() -> bool:
    """True when ``ROTLAB_STRICT_CHECKS`` is set to 1/true/yes."""
    return os.environ.get(STRICT_ENV, "").strip().lower() in ("1", "true", "yes", "on")


class ExerciseCheckFailed(AssertionError):
    """Raised by :func:`check` in strict mode when an answer does not pass."""


class Feedback:
    """The result of :func:`check`: ``.passed``, ``.status``, ``.message``.

    Renders as a coloured box in a notebook and as one plain line of text
    (deterministic: no addresses, no timings).
    """

    __slots__ = ("exercise_id", "title", "status", "message")

    def __init__(self, exercise_id: str, title: str, status: str, message: str):
        self.exercise_id = exercise_id
        self.title = title
        self.status = status
        self.message = message

    @property
    def passed(self) -> bool:
        return self.status == CORRECT

    def __bool__(self) -> bool:
        return self.passed

    def __repr__(self) -> str:
        return f"{self.exercise_id}: {_LABEL[self.status]}. {self.message}"

    __str__ = __repr__

    def _repr_html_(self) -> str:
        colour = _COLOUR[self.status]
        return (
            f'<div style="border-left: 4px solid {colour}; padding: 0.3em 0.8em; margin: 0.3em 0;">'
            f'<span style="color: {colour}; font-weight: bold;">{_ICON[self.status]} '
            f"{html.escape(_LABEL[self.status].capitalize())}</span> "
            f"<code>{html.escape(self.exercise_id)}</code> <em>{html.escape(self.title)}</em><br>"
            f"{html.escape(self.message)}</div>"
        )


class Hint:
    """One hint: ``.level``, ``.total``, ``.text``."""

    __slots__ = ("exercise_id", "level", "total", "text")

    def __init__(self, exercise_id, level, total, text):
        self.exercise_id, self.level, self.total, self.text = exercise_id, level, total, text

    def __repr__(self) -> str:
        more = "" if self.level < self.total else " (that is the last hint)"
        return f"{self.exercise_id}, hint {self.level} of {self.total}{more}: {self.text}"

    __str__ = __repr__

    def _repr_html_(self) -> str:
        return (
            '<div style="border-left: 4px solid #1565c0; padding: 0.3em 0.8em; margin: 0.3em 0;">'
            f'<span style="color: #1565c0; font-weight: bold;">Hint {self.level} of {self.total}</span> '
            f"<code>{html.escape(self.exercise_id)}</code><br>{html.escape(self.text)}</div>"
        )


# ---------------------------------------------------------------------------
# Outcomes raised inside checkers.
# ---------------------------------------------------------------------------

class _Outcome(Exception):
    status = WRONG

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


class _Wrong(_Outcome):
    status = WRONG


class _Invalid(_Outcome):
    status = INVALID


class _NotAttempted(_Outcome):
    status = NOT_ATTEMPTED


_VALUE_NOT_ATTEMPTED = "Replace the ... by your answer and run the cell again."
_FUNC_NOT_ATTEMPTED = "Your function still raises NotImplementedError: replace that line by your code and run the cell again."


@dataclass(frozen=True)
class Exercise:
    """One exercise of the catalogue."""

    id: str
    notebook: str
    kind: str  # "value" or "function"
    title: str
    hints: tuple
    checker: Callable
    options: tuple = ()


EXERCISES: dict[str, Exercise] = {}


def _exercise(id, notebook, kind, title, hints, options=()):
    def register(func):
        EXERCISES[id] = Exercise(id, notebook, kind, title, tuple(hints), func, tuple(options))
        return func

    return register


def exercise_ids(notebook: str | None = None) -> list:
    """Ids of all exercises, or of one notebook's (e.g. ``"04_euler_angles"``)."""
    return [e.id for e in EXERCISES.values() if notebook is None or e.notebook == notebook]


# ---------------------------------------------------------------------------
# The public functions.
# ---------------------------------------------------------------------------

def check(exercise_id, answer=..., **options) -> Feedback:
    """Check an answer and return a :class:`Feedback` (raise in strict mode if it fails).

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
        else:
            try:
                message = ex.checker(answer, **options)
                fb = Feedback(ex.id, ex.title, CORRECT, message)
            except _Outcome as out:
                fb = Feedback(ex.id, ex.title, out.status, out.message)
            except Exception as exc:  # a checker must never show a traceback
                fb = Feedback(ex.id, ex.title, INVALID,
                              f"The checker could not use this answer ({type(exc).__name__}: {exc}).")
    if strict_mode() and not fb.passed:
        raise ExerciseCheckFailed(repr(fb))
    return fb


_hint_level: dict[str, int] = {}


def hint(exercise_id, level=None) -> Hint:
    """The next hint for an exercise (or the hint of a given ``level``, from 1)."""
    ex = EXERCISES.get(exercise_id) if isinstance(exercise_id, str) else None
    if ex is None:
        return Hint(str(exercise_id), 1, 1, f"There is no exercise {exercise_id!r}. Known ids: {', '.join(EXERCISES)}.")
    total = len(ex.hints)
    if level is None:
        level = min(_hint_level.get(ex.id, 0) + 1, total)
    elif isinstance(level, bool) or not isinstance(level, int) or not 1 <= level <= total:
        return Hint(ex.id, 1, total, f"level must be a whole number from 1 to {total}; here is hint 1: {ex.hints[0]}")
    _hint_level[ex.id] = max(_hint_level.get(ex.id, 0), level)
    return Hint(ex.id, level, total, ex.hints[level - 1])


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


def _array(x, shape, what="your answer", finite=True) -> np.ndarray:
    """Convert to a float array of the given shape or raise a friendly _Invalid."""
    if x is None:
        raise _Invalid(f"{what} is None: did you forget a return statement?")
    if x is ...:
        raise _NotAttempted(_VALUE_NOT_ATTEMPTED)
    if isinstance(x, Quaternion):
        x = x.array
    if isinstance(x, (str, bytes, dict)):
        raise _Invalid(f"{what} should be numbers of shape {shape}, but it is {_kind(x)}.")
    if isinstance(x, (np.ndarray, complex, np.complexfloating)) and np.iscomplexobj(x):
        z = np.asarray(x)
        if np.max(np.abs(z.imag), initial=0.0) > 1e-9:
            raise _Invalid(f"{what} contains complex numbers; rotations are real (np.linalg.eig returns complex "
                           "arrays: take np.real(...) of the eigenvector you need).")
        x = z.real
    try:
        arr = np.array(x, dtype=float)
    except (TypeError, ValueError):
        raise _Invalid(f"{what} should be numbers of shape {shape}, but it is {_kind(x)} that is not all numbers.") from None
    if arr.shape != tuple(shape):
        if shape == ():
            want = "a single number"
        elif shape == (3, 3):
            want = "a 3x3 matrix"
        else:
            want = f"{shape[0]} numbers" if len(shape) == 1 else f"an array of shape {shape}"
        hint_4 = " (a quaternion has 4 numbers, (w, x, y, z))" if shape == (4,) else ""
        hint_3 = " (a vector has 3 numbers; for a quaternion result return its vector part)" if shape == (3,) and arr.shape == (4,) else ""
        raise _Invalid(f"{what} should be {want}{hint_4}{hint_3}, but it has shape {arr.shape}.")
    if finite and not np.all(np.isfinite(arr)):
        raise _Wrong(f"{what} contains NaN or infinite values.")
    return arr


def _scalar(x, what="your answer") -> float:
    if isinstance(x, (bool, np.bool_)):
        raise _Invalid(f"{what} should be a number, but it is {x!r}.")
    return float(_array(x, (), what))


def _call(func, args, where):
    """Call a learner's function; NotImplementedError means not attempted."""
    try:
        return func(*args)
    except NotImplementedError:
        raise _NotAttempted(_FUNC_NOT_ATTEMPTED) from None
    except Exception as exc:
        raise _Wrong(f"{where}: your function raised {type(exc).__name__}: {exc}") from None


def _in(where, out: _Outcome):
    """Prefix an outcome's message by the input it happened on."""
    if isinstance(out, _NotAttempted):
        return out
    return type(out)(f"{where[0].upper() + where[1:]}: {out.message}")


def _rot_angle(A, B) -> float:
    """The angle (radians) of the rotation A^T B, for rotation matrices A and B."""
    c = (np.trace(np.asarray(A).T @ np.asarray(B)) - 1.0) / 2.0
    return float(np.arccos(np.clip(c, -1.0, 1.0)))


def _is_rotation(M, atol=1e-6) -> bool:
    return bool(np.max(np.abs(M.T @ M - np.eye(3))) <= atol and np.linalg.det(M) > 0)


def _matrix_defect(M) -> str:
    err = float(np.max(np.abs(M.T @ M - np.eye(3))))
    return f"your matrix is not a rotation (det = {_fmt(np.linalg.det(M), 3)}, max|R^T R - I| = {_fmt(err, 3)})"


def _close(a, b, atol) -> bool:
    return bool(np.allclose(a, b, rtol=0.0, atol=atol))


def _same_q(a, b, atol) -> bool:
    """Same rotation for unit quaternion arrays (q and -q)."""
    return bool(min(np.linalg.norm(a - b), np.linalg.norm(a + b)) <= atol)


def _unit_q(q, what, atol=1e-6):
    n = float(np.linalg.norm(q))
    if abs(n - 1.0) > atol:
        raise _Wrong(f"{what} is not a unit quaternion: its norm is {_fmt(n)}, not 1.")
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
        try:
            got = _array(_call(func, args, where), (3, 3), what)
            if _close(got, expected, COMPUTED_ATOL):
                continue
            if not _is_rotation(got, 1e-6):
                base = _matrix_defect(got) + "."
            else:
                base = f"your matrix is a rotation, but not the expected one (they differ by a rotation of {_fmt(np.rad2deg(_rot_angle(got, expected)), 1)} degrees)."
            alts = [(expected.T, "your matrix is the transpose of the expected one, i.e. the inverse rotation: "
                                 "check the signs of the sines (right-hand rule) and the order of the factors.")]
            alts += alternatives_of(*args)
            msg = _diagnose(got, expected, alts, lambda a, b: _close(a, b, 1e-6), base)
            raise _Wrong(msg)
        except _Outcome as out:
            raise _in(where, out) from None


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)
