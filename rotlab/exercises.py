r"""Instant feedback for the course's exercises: ``check``, ``hint``.

>>> import rotlab
>>> from rotlab.exercises import check, hint
>>> check("euler-80", [33.1, 57.6, 33.1], seq="yxz", degrees=True).passed
True
>>> check("rz", rotlab.rz)              # doctest: +ELLIPSIS
rz: correct. Your Rz matches eq. 5 for every angle tried.
>>> hint("euler-80", 1)                 # doctest: +ELLIPSIS
euler-80, hint 1 of 3: First build the rotation matrix: ...

A wrong answer gives, for example, ``rx: not quite. For angle = 0.3: your
matrix is the transpose of the expected one, i.e. the inverse rotation: ...``
and a placeholder ``euler-80: not attempted. Replace the ... by your answer
and run the cell again.``

``check(exercise_id, answer, **options)`` returns a :class:`Feedback`: a
boolean ``.passed``, a ``.status`` (``"correct"``, ``"wrong"``,
``"not attempted"`` or ``"invalid"``), a message in the learner's terms, an
HTML rendering for the notebook and a deterministic plain-text repr.

* Answers are compared as **rotations**, not as numbers: q and -q, the other
  branch of Euler angles, angles shifted by 2 pi and axis-angle (-n, -a) all
  pass. Typed-in values ("compute this value" exercises) get a tolerance that
  suits hand-rounded numbers (see :data:`TYPED_DEGREES`).
* For a function, the checker calls it on a fixed list of inputs and reports
  the first one on which it fails, with a diagnosis (transpose, inverse,
  degrees for radians, the long way round, conjugate instead of inverse, ...).
* "Not attempted" (the answer is ``...`` or the function still raises
  ``NotImplementedError``) is told apart from "wrong"; a wrong type or shape
  gets a friendly message, never a traceback from the checker.
* Strict mode: with the environment variable ``ROTLAB_STRICT_CHECKS=1`` a
  check that does not pass raises :class:`ExerciseCheckFailed`, so that
  running the solution notebooks proves every check accepts its reference
  answer (``tools/execute_notebooks.py`` and the test suite turn it on).

``hint(exercise_id)`` returns the next of the exercise's graduated hints each
time it is called; ``hint(exercise_id, level)`` a given one.

The conventions are rotlab's: column vectors, active rotations, radians unless
``degrees=True``, quaternions (w, x, y, z), Euler sequences upper case
intrinsic and lower case extrinsic.
"""

from __future__ import annotations

import html
import math
import os
from dataclasses import dataclass
from typing import Callable

import numpy as np

import rotlab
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


# ---------------------------------------------------------------------------
# 01 keyframing
# ---------------------------------------------------------------------------

_LERP_DEG = 120.0


@_exercise(
    "lerp-leaves-so3", "01_keyframing", "value",
    "The halfway matrix between two keyframes is not a rotation",
    [
        "Build R1 = I and R2 = rotlab.rz(120, degrees=True), then M = (R1 + R2) / 2.",
        "np.linalg.det(M) gives the determinant. A rotation would have det = 1.",
        "For R2 = Rz(phi), the xy block of M is ((1 + cos phi)/2, -sin(phi)/2; sin(phi)/2, (1 + cos phi)/2); "
        "its determinant is ((1 + cos phi)/2)^2 + (sin(phi)/2)^2.",
    ],
)
def _check_lerp_det(answer):
    got = _scalar(_require_value(answer))
    R2 = rotlab.rz(_LERP_DEG, degrees=True)
    expected = float(np.linalg.det((np.eye(3) + R2) / 2))
    if abs(got - expected) <= TYPED_ATOL:
        return (f"det M = {_fmt(expected, 3)}: the halfway matrix shrinks areas in the xy plane to a quarter, "
                "so it is not a rotation (a rotation keeps det = 1 and lengths).")
    radians = float(np.linalg.det((np.eye(3) + rotlab.rz(_LERP_DEG)) / 2))
    alts = [
        (radians, "You built Rz with 120 radians, not 120 degrees: use rotlab.rz(120, degrees=True) or np.deg2rad(120)."),
        (1.0, "1 is what a rotation would give (and what det(R1 + R2) gives without the 1/2): compute det of M = (R1 + R2)/2 itself."),
        (-expected, "The sign is flipped: the determinant of M is positive here."),
        (math.sqrt(expected), "That is the square root of det M (the factor for lengths, not areas): give det M itself."),
    ]
    raise _Wrong(_diagnose(got, expected, alts, lambda a, b: abs(a - b) <= TYPED_ATOL,
                           f"det M is not {_fmt(got)}: compute M = (R1 + R2)/2 and np.linalg.det(M)."))


# ---------------------------------------------------------------------------
# 02 rotation groups
# ---------------------------------------------------------------------------

#: The matrices of the classification exercise (the notebook prints the same ones).
CLASSIFY_MATRICES = {
    "A": [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    "B": [[0, 1, 0], [1, 0, 0], [0, 0, 1]],
    "C": [[1, 1, 0], [0, 1, 0], [0, 0, 1]],
    "D": [[-1, 0, 0], [0, -1, 0], [0, 0, -1]],
    "E": [[0.6, 0, 0.8], [0, 1, 0], [-0.8, 0, 0.6]],
    "F": [[2, 0, 0], [0, 2, 0], [0, 0, 2]],
}
_CLASS_WORDS = {
    "rotation": "rotation", "so(3)": "rotation", "so3": "rotation", "proper": "rotation",
    "reflection": "reflection", "improper": "reflection", "improper rotation": "reflection",
    "not orthogonal": "not orthogonal", "neither": "not orthogonal", "none": "not orthogonal",
    "not in o(3)": "not orthogonal", "non-orthogonal": "not orthogonal", "nonorthogonal": "not orthogonal",
}


def _classify(A) -> str:
    A = np.asarray(A, dtype=float)
    if np.max(np.abs(A.T @ A - np.eye(3))) > 1e-9:
        return "not orthogonal"
    return "rotation" if np.linalg.det(A) > 0 else "reflection"


@_exercise(
    "classify-matrices", "02_rotation_groups", "value",
    "Orthogonal, rotation or reflection?",
    [
        "For each matrix compute A.T @ A (is it the identity?) and np.linalg.det(A).",
        "Orthogonal with det = +1: 'rotation'. Orthogonal with det = -1: 'reflection'. A^T A != I: 'not orthogonal'.",
        "Careful with D = -I: in 3D its determinant is (-1)^3 = -1.",
    ],
)
def _check_classify(answer):
    answer = _require_value(answer)
    names = list(CLASSIFY_MATRICES)
    if isinstance(answer, (list, tuple)) and len(answer) == len(names):
        answer = dict(zip(names, answer))
    if isinstance(answer, dict):
        blank = [n for n in names if answer.get(n, None) is ...]
        if blank:
            raise _NotAttempted(f"Replace the ... for {', '.join(blank)} by 'rotation', 'reflection' or 'not orthogonal'.")
    if not isinstance(answer, dict):
        raise _Invalid(f"Give a dict such as {{'A': 'rotation', 'B': 'reflection', ...}} (or a list of {len(names)} words in the order A..F), "
                       f"but you gave {_kind(answer)}.")
    missing = [n for n in names if n not in answer]
    if missing:
        raise _Invalid(f"Your dict has no entry for {', '.join(missing)}.")
    problems = []
    for n in names:
        word = answer[n]
        label = _CLASS_WORDS.get(word.strip().lower()) if isinstance(word, str) else None
        if label is None:
            raise _Invalid(f"{n}: use one of 'rotation', 'reflection', 'not orthogonal' (got {word!r}).")
        truth = _classify(CLASSIFY_MATRICES[n])
        if label != truth:
            A = np.asarray(CLASSIFY_MATRICES[n], dtype=float)
            det = _fmt(np.linalg.det(A), 3)
            if truth == "not orthogonal":
                why = f"{n}^T {n} is not the identity, so {n} is not orthogonal (it changes lengths or angles)"
            elif truth == "reflection":
                why = f"{n}^T {n} = I but det {n} = {det}: it is orthogonal and reverses orientation, a reflection"
            else:
                why = f"{n}^T {n} = I and det {n} = {det}: a rotation"
            problems.append(f"{n}: you said {label!r}, but {why}")
    if problems:
        raise _Wrong("; ".join(problems) + ".")
    return "All six right: orthogonal means A^T A = I (eq. 1); a rotation also has det = +1 (eq. 2)."


# ---------------------------------------------------------------------------
# 03 basic rotations
# ---------------------------------------------------------------------------

_ANGLE_CASES = [((0.3,), "for angle = 0.3"), ((-1.2,), "for angle = -1.2"), ((2.5,), "for angle = 2.5"),
                ((math.pi / 2,), "for angle = pi/2")]
_BASIC = {"x": rotlab.rx, "y": rotlab.ry, "z": rotlab.rz}


def _basic_checker(axis):
    ref = _BASIC[axis]
    eq = {"x": 3, "y": 4, "z": 5}[axis]

    def checker(answer):
        func = _require_function(answer)

        def alternatives(a):
            alts = [(ref(a, degrees=True), "your function treats the angle as degrees; the angle is in radians "
                                           "(use np.cos(angle), not np.cos(np.deg2rad(angle))).")]
            for other, f in _BASIC.items():
                if other != axis:
                    alts.append((f(a), f"that is the rotation about the {other} axis, not the {axis} axis."))
                    alts.append((f(a).T, f"that is the inverse rotation about the {other} axis; you want the {axis} axis."))
            return alts

        _matrix_function_check(func, _ANGLE_CASES, ref, alternatives)
        return f"Your R{axis} matches eq. {eq} for every angle tried."

    return checker


_exercise("rx", "03_basic_rotations", "function", "Implement Rx (eq. 3)",
          ["Rx leaves the x axis alone: its first row and column are (1, 0, 0).",
           "The yz block is (cos a, -sin a; sin a, cos a): the minus sign is above the diagonal.",
           "np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])"])(_basic_checker("x"))
_exercise("ry", "03_basic_rotations", "function", "Implement Ry (eq. 4)",
          ["Ry leaves the y axis alone: its middle row and column are (0, 1, 0).",
           "Careful: in Ry the minus sign is below the diagonal, at row 3, column 1 (z x = y, so z turns towards x).",
           "np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])"])(_basic_checker("y"))
_exercise("rz", "03_basic_rotations", "function", "Implement Rz (eq. 5)",
          ["Rz leaves the z axis alone: its last row and column are (0, 0, 1).",
           "Rz turns x towards y: Rz(a) @ (1, 0, 0) = (cos a, sin a, 0).",
           "np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])"])(_basic_checker("z"))


@_exercise(
    "composition-order", "03_basic_rotations", "value",
    "First about x, then about z",
    [
        "With column vectors, v' = R2 @ (R1 @ v): the rotation applied first stands on the right.",
        "Write it as rotlab.rz(90, degrees=True) @ rotlab.rx(90, degrees=True), or multiply the integer matrices by hand.",
    ],
)
def _check_composition(answer):
    got = _array(_require_value(answer), (3, 3))
    rx90, rz90 = rotlab.rx(90, degrees=True), rotlab.rz(90, degrees=True)
    expected = rz90 @ rx90
    if _close(got, expected, TYPED_ATOL):
        return "Rz(90) @ Rx(90): the rotation applied first stands on the right. (Rx(90) @ Rz(90) is a different rotation.)"
    alts = [
        (rx90 @ rz90, "You applied the rotations in the opposite order: R2 @ R1 applies R1 first, so 'x first, then z' is Rz @ Rx."),
        (expected.T, "Your matrix is the transpose of the expected one (the inverse rotation)."),
        (rotlab.rz(90) @ rotlab.rx(90), "You used 90 radians, not 90 degrees: use degrees=True or np.pi/2."),
        (rx90.T @ rz90.T, "You applied the rotations in the opposite order and with the angles negated."),
    ]
    base = (_matrix_defect(got) + ".") if not _is_rotation(got, 1e-2) else "That rotation is neither Rz(90) @ Rx(90) nor a simple mix-up of it."
    raise _Wrong(_diagnose(got, expected, alts, lambda a, b: _close(a, b, TYPED_ATOL), base))


# ---------------------------------------------------------------------------
# 04 Euler angles
# ---------------------------------------------------------------------------

EULER_80_MATRIX = rotlab.axis_angle_to_matrix([1.0, 1.0, 1.0], 80.0, degrees=True)
_ALL_SEQS = [s for s in rotlab.CLASSIC_SEQUENCES + rotlab.TAIT_BRYAN_SEQUENCES] + \
            [s.upper() for s in rotlab.CLASSIC_SEQUENCES + rotlab.TAIT_BRYAN_SEQUENCES]


def _euler_matrix(angles, seq, degrees):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rotlab.euler_to_matrix(angles, seq, degrees=degrees)


def _other_branch(angles, seq):
    """The second Euler triple (radians) of the same rotation, wrapped to (-pi, pi]."""
    a, b, c = angles
    if seq[0].lower() == seq[2].lower():  # classic: (a + pi, -b, c + pi)
        alt = np.array([a + np.pi, -b, c + np.pi])
    else:  # Tait-Bryan: (a + pi, pi - b, c + pi)
        alt = np.array([a + np.pi, np.pi - b, c + np.pi])
    return (alt + np.pi) % (2 * np.pi) - np.pi


def _check_seq(seq):
    if seq is None:
        raise _Invalid("Tell the checker which sequence your angles are for, e.g. check('euler-80', angles, seq='yxz', degrees=True).")
    try:
        rotlab.euler_to_matrix([0.0, 0.0, 0.0], seq)
    except (TypeError, ValueError) as exc:
        raise _Invalid(str(exc)) from None
    return seq


def _check_degrees(degrees):
    if not isinstance(degrees, (bool, np.bool_)):
        raise _Invalid(f"degrees must be True or False, got {degrees!r}.")
    return bool(degrees)


@_exercise(
    "euler-80", "04_euler_angles", "value",
    "Euler angles of 80 degrees about (1, 1, 1)/sqrt(3)",
    [
        "First build the rotation matrix: rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True) (or Rodrigues by hand).",
        "For the camera's y-x-z angles use eqs. 8-10: h = atan2(-R31, R33), p = arcsin(R32), r = atan2(-R12, R22). "
        "In numpy R31 is R[2, 0].",
        "Any sequence works if you say which: check('euler-80', angles, seq='yxz', degrees=True). "
        "rotlab.matrix_to_euler(R, seq, degrees=True) gives the angles for any of the 24 sequences.",
    ],
    options=("seq", "degrees"),
)
def _check_euler_80(answer, seq=None, degrees=False):
    answer = _require_value(answer)
    angles = _array(answer, (3,), "angles")
    seq = _check_seq(seq)
    degrees = _check_degrees(degrees)
    target = EULER_80_MATRIX
    tol = np.deg2rad(TYPED_DEGREES)
    got = _euler_matrix(angles, seq, degrees)
    err = _rot_angle(got, target)
    unit = "degrees" if degrees else "radians"
    if err <= tol:
        rad = np.deg2rad(angles) if degrees else angles
        other = _other_branch(rad, seq)
        other_txt = _fmt(np.rad2deg(other) if degrees else other, 1 if degrees else 3)
        kind = "intrinsic" if seq.isupper() else "extrinsic"
        return (f"These {kind} {seq!r} angles rebuild the rotation by 80 degrees about (1, 1, 1)/sqrt(3). "
                f"The other solution for {seq!r} is {other_txt} {unit}: two triples give every rotation.")
    close = lambda M: _rot_angle(M, target) <= tol  # noqa: E731
    if close(_euler_matrix(angles, seq, not degrees)):
        if degrees:
            raise _Wrong("Radians given where degrees were asked: your angles fit in radians, but you passed degrees=True.")
        raise _Wrong("Your angles look like degrees, but you did not pass degrees=True (rotlab reads angles as radians by default).")
    swapped = seq.lower() if seq.isupper() else seq.upper()
    if close(_euler_matrix(angles, swapped, degrees)):
        raise _Wrong(f"Intrinsic and extrinsic are mixed up: your angles fit {swapped!r} "
                     f"({'extrinsic, fixed axes' if swapped.islower() else 'intrinsic, rotating axes'}), "
                     f"but you said {seq!r}. Upper case is intrinsic, lower case extrinsic.")
    if close(_euler_matrix(angles[::-1], seq, degrees)):
        raise _Wrong(f"Your angles are in reverse order for {seq!r}: give them in the order of the sequence's letters.")
    if _rot_angle(got, target.T) <= tol:
        raise _Wrong("Your angles give the inverse rotation (-80 degrees about the axis): check the signs.")
    for other in _ALL_SEQS:
        if other != seq and close(_euler_matrix(angles, other, degrees)):
            raise _Wrong(f"Your angles fit the sequence {other!r}, not {seq!r}: pass seq={other!r}.")
    off = _fmt(np.rad2deg(err), 1)
    if np.rad2deg(err) < 5:
        raise _Wrong(f"Close, but the rotation is off by {off} degrees: round less (one decimal in degrees is plenty).")
    raise _Wrong(f"These {seq!r} angles ({unit}) rebuild a rotation that is {off} degrees away from the target.")


@_exercise(
    "euler-80-other", "04_euler_angles", "value",
    "The second camera triple of the 80-degree rotation",
    [
        "Eq. 9 gives p = arcsin(R32) in [-90, 90] degrees, but sin p = sin(180 - p).",
        "Mirroring the pitch to 180 - p turns the camera upside down; half a turn more of head and of roll turns it back.",
        "Try (h + 180, 180 - p, r + 180) with your (h, p, r) and check it with rotlab.camera_matrix(..., degrees=True).",
    ],
    options=("degrees",),
)
def _check_euler_80_other(answer, degrees=True):
    angles = _array(_require_value(answer), (3,), "angles")
    degrees = _check_degrees(degrees)
    rad = angles if not degrees else np.deg2rad(angles)
    tol = np.deg2rad(TYPED_DEGREES)
    target = EULER_80_MATRIX
    got = rotlab.camera_matrix(*rad)
    if _rot_angle(got, target) <= tol:
        if np.cos(rad[1]) > 0:
            raise _Wrong("Right rotation, but that is the triple of eqs. 8-10, with p in [-90, 90] degrees: "
                         "give the other one, with the pitch beyond 90 degrees.")
        return ("Right: (h + 180, 180 - p, r + 180) rebuilds the same matrix. Eq. 9 only knows sin p, and "
                "sin p = sin(180 - p); the extra half turns of head and roll undo the mirrored pitch.")
    if _rot_angle(rotlab.camera_matrix(*angles, degrees=not degrees), target) <= tol:
        raise _Wrong("Radians given where degrees were asked: pass degrees=False for radians."
                     if degrees else "Your angles look like degrees: pass degrees=True.")
    h, p, r = rad
    if _rot_angle(rotlab.camera_matrix(h, np.pi - p, r), target) <= tol or _rot_angle(rotlab.camera_matrix(h + np.pi, p, r + np.pi), target) <= tol:
        raise _Wrong("Changing only some of the angles is not enough: the second triple is (h + 180, 180 - p, r + 180), all three change.")
    raise _Wrong(f"E(h, p, r) of your angles is {_fmt(np.rad2deg(_rot_angle(got, target)), 1)} degrees away from the target rotation.")


def _camera_cases():
    triples = [(0.3, 0.2, -0.4), (2.5, -1.0, 1.9), (-2.8, 1.2, 3.0), (1.0, -0.3, -2.2)]
    return [((rotlab.camera_matrix(*t),), f"for R = E(h={t[0]}, p={t[1]}, r={t[2]})") for t in triples]


@_exercise(
    "camera-angles", "04_euler_angles", "function",
    "Angle extraction, eqs. 8-10",
    [
        "h = atan2(-R31, R33), p = arcsin(R32), r = atan2(-R12, R22) (eqs. 8-10).",
        "numpy counts from 0: R31 is R[2, 0], R32 is R[2, 1], R12 is R[0, 1]. np.arctan2(y, x) takes y first.",
        "Return the three angles in radians, in the order (h, p, r).",
    ],
)
def _check_camera_angles(answer):
    func = _require_function(answer)
    for (R,), where in _camera_cases():
        try:
            got = _array(_call(func, (R,), where), (3,), "your angles")
            rebuilt = rotlab.camera_matrix(*got)
            if _close(rebuilt, R, COMPUTED_ATOL):
                continue
            ref = rotlab.camera_angles(R)
            if _close(rotlab.camera_matrix(*got, degrees=True), R, COMPUTED_ATOL):
                raise _Wrong("your angles are in degrees: return radians.")
            if _close(rotlab.camera_matrix(*got[::-1]), R, COMPUTED_ATOL):
                raise _Wrong("you returned (r, p, h): return (h, p, r).")
            if _close(got, rotlab.camera_angles(R.T), COMPUTED_ATOL):
                raise _Wrong("you read the matrix transposed (R_ij as R_ji): R31 is row 3, column 1, i.e. R[2, 0].")
            wrapped = (got - ref + np.pi) % (2 * np.pi) - np.pi
            bad = [name for name, d in zip(("h", "p", "r"), wrapped) if abs(d) > 1e-6]
            raise _Wrong(f"your {', '.join(bad)} {'is' if len(bad) == 1 else 'are'} wrong "
                         f"(E(h, p, r) of your angles is not R); check eq{'s' if len(bad) > 1 else ''}. "
                         + ", ".join({'h': '8', 'p': '9', 'r': '10'}[b] for b in bad) + ".")
        except _Outcome as out:
            raise _in(where, out) from None
    return "Eqs. 8-10 recover (h, p, r): E(h, p, r) rebuilds every test matrix."


@_exercise(
    "gimbal-lock", "04_euler_angles", "value",
    "Meet gimbal lock: two camera triples, one matrix",
    [
        "At pitch p = 90 degrees the head axis (y) is turned onto the roll axis: h and r turn about the same line.",
        "Try rotlab.camera_matrix(h, 90, r, degrees=True) for a few h, r and compare with E(30, 90, 0).",
        "At p = +90 degrees only h + r matters: E(h, 90, r) = Rz(h + r) Rx(90).",
    ],
    options=("degrees",),
)
def _check_gimbal(answer, degrees=True):
    angles = _array(_require_value(answer), (3,), "angles")
    degrees = _check_degrees(degrees)
    deg = angles if degrees else np.rad2deg(angles)
    target = rotlab.camera_matrix(30.0, 90.0, 0.0, degrees=True)
    h, p, r = deg
    if abs(((p - 90.0 + 180.0) % 360.0) - 180.0) > TYPED_DEGREES:
        if degrees and abs(p - math.pi / 2) < 2e-2:
            raise _Wrong("Radians given where degrees were asked: pass degrees=False for radians, or give the pitch as 90.")
        raise _Wrong(f"Keep the pitch at 90 degrees (yours is {_fmt(p, 2)}): gimbal lock happens there.")
    if abs(((h - 30.0 + 180.0) % 360.0) - 180.0) <= TYPED_DEGREES:
        raise _Wrong("That is the triple you were given (h = 30): find one with a different head angle h.")
    got = rotlab.camera_matrix(*deg, degrees=True)
    if _rot_angle(got, target) <= np.deg2rad(TYPED_DEGREES):
        return (f"E({_fmt(h, 1)}, 90, {_fmt(r, 1)}) = E(30, 90, 0): at pitch 90 degrees head and roll turn about "
                "the same axis, only h + r is determined, and one degree of freedom is lost.")
    if abs(((h - r - 30.0 + 180.0) % 360.0) - 180.0) <= TYPED_DEGREES:
        raise _Wrong("Your h - r = 30, but at pitch +90 degrees it is h + r that stays fixed: E(h, 90, r) = Rz(h + r) Rx(90).")
    raise _Wrong(f"E({_fmt(h, 1)}, 90, {_fmt(r, 1)}) is a different rotation from E(30, 90, 0): "
                 f"they differ by {_fmt(np.rad2deg(_rot_angle(got, target)), 1)} degrees.")


# ---------------------------------------------------------------------------
# 05 arbitrary axis
# ---------------------------------------------------------------------------

_BASIS_CASES = [(([1.0, 2.0, 3.0],), "for r = (1, 2, 3)/|(1, 2, 3)|"),
                (([0.0, 0.0, 1.0],), "for r = (0, 0, 1)"),
                (([-3.0, 0.5, 1.0],), "for r = (-3, 0.5, 1)/|(-3, 0.5, 1)|"),
                (([0.2, -0.9, 0.1],), "for r = (0.2, -0.9, 0.1)/|(0.2, -0.9, 0.1)|"),
                (([1.0, 1.0, 1.0],), "for r = (1, 1, 1)/sqrt(3)")]


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


@_exercise(
    "complete-basis", "05_arbitrary_axis", "function",
    "Complete r to an orthonormal basis (eqs. 13-15)",
    [
        "Eq. 13: zero the component of r with the smallest magnitude, swap the other two and negate one of them: that is s, "
        "perpendicular to r.",
        "Eq. 14: divide s by its length. Eq. 15: t = np.cross(r, s).",
        "Return np.array([r, s, t]): r, s, t are the rows of M, so that M @ r = (1, 0, 0).",
    ],
)
def _check_complete_basis(answer):
    func = _require_function(answer)
    for (r,), where in _BASIS_CASES:
        ru = _unit(r)
        try:
            M = _array(_call(func, (ru.copy(),), where), (3, 3), "your M")
            if _close(M[0], ru, COMPUTED_ATOL) and _is_rotation(M, COMPUTED_ATOL):
                continue
            if _close(M[:, 0], ru, COMPUTED_ATOL) and _is_rotation(M, COMPUTED_ATOL):
                raise _Wrong("r, s, t are the columns of your matrix; stack them as rows (np.array([r, s, t])), so that M @ r = e_x.")
            if not _close(M[0], ru, COMPUTED_ATOL):
                raise _Wrong("the first row of M must be r itself.")
            lengths = np.linalg.norm(M, axis=1)
            if abs(lengths[1] - 1) > COMPUTED_ATOL:
                raise _Wrong(f"s has length {_fmt(lengths[1])}, not 1: normalize it (eq. 14).")
            if abs(lengths[2] - 1) > COMPUTED_ATOL:
                raise _Wrong(f"t has length {_fmt(lengths[2])}, not 1: compute it from the normalized s.")
            if abs(np.dot(M[0], M[1])) > COMPUTED_ATOL:
                raise _Wrong("s is not perpendicular to r: check the swap and the sign in eq. 13.")
            if abs(np.dot(M[0], M[2])) > COMPUTED_ATOL or abs(np.dot(M[1], M[2])) > COMPUTED_ATOL:
                raise _Wrong("t is not perpendicular to r and s: t = r x s (eq. 15).")
            raise _Wrong("your basis is left-handed (det M = -1): t must be r x s, not s x r.")
        except _Outcome as out:
            raise _in(where, out) from None
    return "Right-handed and orthonormal, with r as the first row, for every r tried."


_AXIS_CASES = [(([1.0, 2.0, 2.0], 0.7), "for r = (1, 2, 2)/3, alpha = 0.7"),
               (([0.0, 0.0, 1.0], 1.0), "for r = (0, 0, 1), alpha = 1"),
               (([-1.0, 0.5, 0.3], 2.9), "for r = (-1, 0.5, 0.3)/|(-1, 0.5, 0.3)|, alpha = 2.9"),
               (([3.0, -1.0, 0.0], -1.3), "for r = (3, -1, 0)/|(3, -1, 0)|, alpha = -1.3")]


@_exercise(
    "axis-rotation", "05_arbitrary_axis", "function",
    "Rotate about an arbitrary axis, eq. 12",
    [
        "Use your basis: M = complete_basis(r) (or rotlab.complete_basis(r)) has rows r, s, t.",
        "Eq. 12: R = M^T Rx(alpha) M. M takes r to the x axis, Rx turns about it, M^T takes it back.",
        "M.T @ rotlab.rx(alpha) @ M. Check: R @ r == r.",
    ],
)
def _check_axis_rotation(answer):
    func = _require_function(answer)
    for (r, alpha), where in _AXIS_CASES:
        ru = _unit(r)
        expected = rotlab.axis_angle_to_matrix(ru, alpha)
        try:
            got = _array(_call(func, (ru.copy(), alpha), where), (3, 3), "your matrix")
            if _close(got, expected, COMPUTED_ATOL):
                continue
            if not _is_rotation(got, 1e-6):
                raise _Wrong(_matrix_defect(got) + ".")
            M = rotlab.complete_basis(ru)
            alts = [
                (expected.T, "your matrix is the transpose of the expected one: it turns by -alpha. Eq. 12 is M^T Rx(alpha) M, with r, s, t as the rows of M."),
                (M @ rotlab.rx(alpha) @ M.T, "you computed M Rx(alpha) M^T: with r, s, t as the rows of M, eq. 12 is M^T Rx(alpha) M."),
                (rotlab.axis_angle_to_matrix(ru, alpha, degrees=True), "your function treats alpha as degrees; it is in radians."),
            ]
            fixed = bool(np.allclose(got @ ru, ru, atol=1e-6))
            base = ("your matrix keeps r fixed but turns by the wrong angle."
                    if fixed else "your matrix does not keep the axis r fixed (R r != r).")
            raise _Wrong(_diagnose(got, expected, alts, lambda a, b: _close(a, b, 1e-6), base))
        except _Outcome as out:
            raise _in(where, out) from None
    return "M^T Rx(alpha) M matches Rodrigues' formula for every axis and angle tried."


_AXIS_ANGLE_CASES = [
    (([1.0, 2.0, 2.0], 0.9), "for R = rotation by 0.9 about (1, 2, 2)/3"),
    (([0.0, -1.0, 0.0], 2.0), "for R = rotation by 2 about (0, -1, 0)"),
    (([1.0, -1.0, 3.0], 3.0), "for R = rotation by 3 about (1, -1, 3)/|(1, -1, 3)|"),
    (([1.0, 1.0, 0.0], math.pi), "for R = ((0, 1, 0), (1, 0, 0), (0, 0, -1)), a rotation by 180 degrees about (1, 1, 0)/sqrt(2)"),
]


def _axis_angle_matrix(axis, alpha):
    if alpha == math.pi:  # exactly symmetric, as a hand-written 180-degree matrix is: R - R^T = 0
        n = _unit(axis)
        return 2.0 * np.outer(n, n) - np.eye(3)
    return rotlab.axis_angle_to_matrix(axis, alpha)


@_exercise(
    "axis-angle", "05_arbitrary_axis", "function",
    "Recover axis and angle of a rotation matrix",
    [
        "Euler's theorem: the axis is fixed, R n = n: an eigenvector of R for the eigenvalue 1 (np.linalg.eig).",
        "The angle: trace R = 1 + 2 cos(alpha). Its sign goes with the axis: (n, alpha) and (-n, -alpha) are the same rotation; "
        "choose the sign with R - R^T = 2 sin(alpha) [n]_x.",
        "At alpha = 180 degrees R - R^T = 0, so the axis must come from the eigenvector (or from R + I), not from R - R^T.",
    ],
)
def _check_axis_angle(answer):
    func = _require_function(answer)
    for (axis, alpha), where in _AXIS_ANGLE_CASES:
        R = _axis_angle_matrix(axis, alpha)
        try:
            out = _call(func, (R.copy(),), where)
            if not isinstance(out, (tuple, list)) or len(out) != 2:
                raise _Invalid(f"return a pair (axis, angle), but your function returned {_kind(out)}.")
            n = _array(out[0], (3,), "your axis")
            a = _scalar(out[1], "your angle")
            norm = float(np.linalg.norm(n))
            if abs(norm - 1) > 1e-6:
                raise _Wrong(f"your axis has length {_fmt(norm)}; return a unit vector.")
            got = rotlab.axis_angle_to_matrix(n, a)
            if _close(got, R, COMPUTED_ATOL):
                continue
            if _close(rotlab.axis_angle_to_matrix(n, a, degrees=True), R, COMPUTED_ATOL):
                raise _Wrong("your angle is in degrees: return radians.")
            if _close(got, R.T, COMPUTED_ATOL):
                raise _Wrong("(axis, angle) is the inverse rotation: flip the axis or the sign of the angle "
                             "(R - R^T = 2 sin(alpha) [n]_x fixes the sign).")
            if not np.allclose(R @ n, n, atol=1e-6):
                at_pi = " At 180 degrees R - R^T = 0: take the axis from the eigenvector for eigenvalue 1." if alpha == math.pi else ""
                raise _Wrong("your axis is not fixed by R (R n != n)." + at_pi)
            raise _Wrong("your axis is right, but the angle is not: trace R = 1 + 2 cos(alpha).")
        except _Outcome as out:
            raise _in(where, out) from None
    return "Axis and angle rebuild every test rotation, including the 180-degree one."


# ---------------------------------------------------------------------------
# 06 quaternions
# ---------------------------------------------------------------------------

def _hamilton(q, p):
    return (Quaternion(q) * Quaternion(p)).array


_PRODUCT_CASES = [
    (([0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]), "for q = i, p = j"),
    (([1.0, 2.0, 3.0, 4.0], [5.0, 6.0, 7.0, 8.0]), "for q = (1, 2, 3, 4), p = (5, 6, 7, 8)"),
    (([0.5, -1.0, 0.0, 2.0], [-1.5, 0.25, 3.0, -0.5]), "for q = (0.5, -1, 0, 2), p = (-1.5, 0.25, 3, -0.5)"),
]


def _xyzw_product(q, p):
    """The product as if the arrays were scalar-last (x, y, z, w)."""
    q, p = np.asarray(q), np.asarray(p)
    r = _hamilton(np.r_[q[3], q[:3]], np.r_[p[3], p[:3]])
    return np.r_[r[1:], r[0]]


@_exercise(
    "hamilton-product", "06_quaternions", "function",
    "Implement the Hamilton product (eqs. 23-27)",
    [
        "Split each quaternion into scalar and vector part: qs, qv = q[0], q[1:].",
        "Eq. 27: q p = (qs ps - qv . pv, qv x pv + ps qv + qs pv).",
        "np.concatenate([[qs * ps - np.dot(qv, pv)], np.cross(qv, pv) + ps * qv + qs * pv])",
    ],
)
def _check_hamilton(answer):
    func = _require_function(answer)
    for (q, p), where in _PRODUCT_CASES:
        q, p = np.array(q), np.array(p)
        expected = _hamilton(q, p)
        try:
            got = _array(_call(func, (q.copy(), p.copy()), where), (4,), "your product")
            if _close(got, expected, COMPUTED_ATOL):
                continue
            alts = [
                (_hamilton(p, q), "you computed p q instead of q p (the cross product term has the wrong sign): the product is not commutative."),
                (_xyzw_product(q, p), "you treated the quaternions as (x, y, z, w); rotlab's order is (w, x, y, z): the scalar comes first."),
                (-expected, "the sign is flipped everywhere."),
            ]
            if _close(got[1:], expected[1:], COMPUTED_ATOL):
                base = "the vector part is right, but the scalar part is not: it is qs ps - qv . pv."
            elif _close(got[0], expected[0], COMPUTED_ATOL):
                base = "the scalar part is right, but the vector part is not: it is qv x pv + ps qv + qs pv."
            else:
                base = f"expected {_fmt(expected)}, got {_fmt(got)}."
            raise _Wrong(_diagnose(got, expected, alts, lambda a, b: _close(a, b, COMPUTED_ATOL), base))
        except _Outcome as out:
            raise _in(where, out) from None
    return "Your product matches eqs. 23-27, including i j = k."


COMMUTATOR_Q = (1.0, 2.0, 0.0, 1.0)
COMMUTATOR_P = (0.0, 1.0, 3.0, -1.0)


@_exercise(
    "non-commutative", "06_quaternions", "value",
    "q p - p q",
    [
        "Compute both products with your hamilton function (or rotlab.Quaternion's *) and subtract.",
        "In eq. 27 only the term qv x pv changes sign when q and p swap.",
    ],
)
def _check_commutator(answer):
    got = _array(_require_value(answer), (4,))
    q, p = np.array(COMMUTATOR_Q), np.array(COMMUTATOR_P)
    expected = _hamilton(q, p) - _hamilton(p, q)
    if _close(got, expected, TYPED_ATOL):
        return f"q p - p q = (0, 2 qv x pv) = {_fmt(expected)}: not zero, so the product is not commutative."
    alts = [
        (np.zeros(4), "Zero would mean q and p commute; they do only when their vector parts are parallel."),
        (-expected, "The sign is flipped: you computed p q - q p."),
        (expected / 2, "That is half of it: the difference is twice qv x pv."),
        (_hamilton(q, p), "That is q p alone; subtract p q."),
    ]
    raise _Wrong(_diagnose(got, expected, alts, lambda a, b: _close(a, b, TYPED_ATOL),
                           f"q p - p q is not {_fmt(got)}."))


_INVERSE_CASES = [
    (([1.0, 2.0, 3.0, 4.0],), "for q = (1, 2, 3, 4)"),
    (([0.5, -0.5, 0.5, 0.5],), "for q = (0.5, -0.5, 0.5, 0.5)"),
    (([2.0, 0.0, 0.0, 0.0],), "for q = (2, 0, 0, 0)"),
    (([0.0, 0.0, -3.0, 0.0],), "for q = (0, 0, -3, 0)"),
]


@_exercise(
    "quaternion-inverse", "06_quaternions", "function",
    "The inverse of a quaternion (eq. 31)",
    [
        "Eq. 29: the conjugate negates the vector part. Eq. 30: n(q)^2 = q . q (the sum of squares).",
        "Eq. 31: q^-1 = q* / n(q)^2. Test: hamilton(q, inverse(q)) should be (1, 0, 0, 0).",
    ],
)
def _check_inverse(answer):
    func = _require_function(answer)
    for (q,), where in _INVERSE_CASES:
        q = np.array(q)
        conj = q * np.array([1.0, -1.0, -1.0, -1.0])
        n2 = float(q @ q)
        expected = conj / n2
        try:
            got = _array(_call(func, (q.copy(),), where), (4,), "your inverse")
            if _close(got, expected, COMPUTED_ATOL):
                continue
            alts = [
                (conj, f"that is the conjugate q*, not the inverse: q^-1 = q* / n(q)^2, and here n(q)^2 = {_fmt(n2)}. "
                       "They agree only for unit quaternions."),
                (conj / math.sqrt(n2), "you divided by n(q); divide the conjugate by n(q)^2."),
                (q / n2, "you forgot to conjugate: negate the vector part (eq. 29)."),
                (-q, "-q is the same rotation as q, not its inverse."),
            ]
            raise _Wrong(_diagnose(got, expected, alts, lambda a, b: _close(a, b, COMPUTED_ATOL),
                                   f"q times your inverse is {_fmt(_hamilton(q, got))}, not (1, 0, 0, 0)."))
        except _Outcome as out:
            raise _in(where, out) from None
    return "q q^-1 = 1 for every q tried, unit or not."


def _rotate_cases():
    qs = [Quaternion.from_axis_angle([0, 0, 1], math.pi / 2), Quaternion.from_axis_angle([1, 2, 2], 1.1),
          Quaternion.from_axis_angle([-1, 0.5, 3], 2.8)]
    vs = [[1.0, 0.0, 0.0], [0.5, -2.0, 1.0], [3.0, 1.0, -1.0]]
    names = ["q = 90 degrees about z, v = (1, 0, 0)", "q = 1.1 rad about (1, 2, 2)/3, v = (0.5, -2, 1)",
             "q = 2.8 rad about (-1, 0.5, 3)/|.|, v = (3, 1, -1)"]
    return [((q.array.copy(), np.array(v)), "for " + n) for q, v, n in zip(qs, vs, names)]


@_exercise(
    "rotate-vector", "06_quaternions", "function",
    "Rotate a vector with a unit quaternion (eq. 37)",
    [
        "Make the pure quaternion (0, v), multiply q (0, v) q* with your Hamilton product.",
        "The result is a pure quaternion (0, v'): return its vector part, 3 numbers.",
    ],
)
def _check_rotate(answer):
    func = _require_function(answer)
    for (q, v), where in _rotate_cases():
        expected = Quaternion(q).rotate(v)
        try:
            out = _call(func, (q.copy(), v.copy()), where)
            got = _array(out, (3,), "your rotated vector")
            if _close(got, expected, COMPUTED_ATOL):
                continue
            alts = [
                (Quaternion(q).conj().rotate(v), "you rotated by the inverse: that is q* (0, v) q; eq. 37 is q (0, v) q*."),
                ((Quaternion(q) * Quaternion(q)).rotate(v), "you rotated by twice the angle: use q (0, v) q*, with q once on each side."),
            ]
            raise _Wrong(_diagnose(got, expected, alts, lambda a, b: _close(a, b, COMPUTED_ATOL),
                                   f"expected {_fmt(expected)}, got {_fmt(got)}."))
        except _Outcome as out:
            raise _in(where, out) from None
    return "q (0, v) q* rotates every test vector correctly."


def _two_vector_cases():
    rng = np.random.default_rng(7)
    a, b = _unit(rng.normal(size=3)), _unit(rng.normal(size=3))
    cases = [
        ((np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])), "for s = (1, 0, 0), t = (0, 1, 0)"),
        ((a, b), f"for s = {_fmt(a, 3)}, t = {_fmt(b, 3)}"),
        ((np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0])), "for the antiparallel s = (0, 0, 1), t = (0, 0, -1)"),
        ((_unit([1.0, 2.0, 2.0]), -_unit([1.0, 2.0, 2.0])), "for the antiparallel s = (1, 2, 2)/3, t = -s"),
        ((_unit([0.0, 1.0, 1.0]), _unit([0.0, 1.0, 1.0])), "for s = t = (0, 1, 1)/sqrt(2)"),
    ]
    return cases


@_exercise(
    "two-vectors", "06_quaternions", "function",
    "The quaternion that rotates s onto t (the lecture's question)",
    [
        "The shortest rotation turns about the axis s x t by the angle between s and t: cos(angle) = s . t.",
        "Eq. 34: q = (cos(angle/2), sin(angle/2) u) with u the unit axis. (1 + s . t, s x t), normalized, is the same thing.",
        "When t = -s, s x t = 0: any axis perpendicular to s works, e.g. the s of eq. 13 (rotlab.complete_basis(s)[1]).",
    ],
)
def _check_two_vectors(answer):
    func = _require_function(answer)
    for (s, t), where in _two_vector_cases():
        try:
            q = _array(_call(func, (s.copy(), t.copy()), where), (4,), "your quaternion")
            n = float(np.linalg.norm(q))
            if n < 1e-12:
                raise _Wrong("your quaternion is zero (s x t = 0 and 1 + s . t = 0 here): pick an axis perpendicular to s.")
            _unit_q(q, "your quaternion")
            moved = Quaternion(q).rotate(s)
            angle = 2 * math.atan2(np.linalg.norm(q[1:]), abs(q[0]))  # rotation angle in [0, pi]
            shortest = math.acos(float(np.clip(s @ t, -1, 1)))
            if _close(moved, t, COMPUTED_ATOL) and abs(angle - shortest) <= 1e-6:
                continue
            if _close(moved, t, COMPUTED_ATOL):
                raise _Wrong(f"your rotation takes s onto t, but not the shortest way: it turns by {_fmt(np.rad2deg(angle), 1)} degrees, "
                             f"while the angle between s and t is {_fmt(np.rad2deg(shortest), 1)}. Turn about s x t.")
            if _close(Quaternion(q).conj().rotate(s), t, COMPUTED_ATOL):
                raise _Wrong("your rotation turns the wrong way (it takes t onto s): the axis is s x t, not t x s.")
            half = Quaternion.from_two_vectors(s, t) ** 2
            if _same_q(q, half.array, 1e-6):
                raise _Wrong("your rotation goes twice as far: eq. 34 uses half the angle, cos(angle/2) and sin(angle/2).")
            raise _Wrong(f"your quaternion turns s to {_fmt(moved, 3)}, not to t.")
        except _Outcome as out:
            raise _in(where, out) from None
    return "Your quaternion turns s onto t the short way, including the antiparallel and parallel cases."


# ---------------------------------------------------------------------------
# 07 slerp
# ---------------------------------------------------------------------------

def _slerp_cases():
    q1 = Quaternion.from_axis_angle([0, 0, 1], 0.4).array
    q2 = Quaternion.from_axis_angle([1, 1, 0], 1.9).array
    q3 = Quaternion.from_axis_angle([1, -2, 0.5], 2.6).array
    neg = -Quaternion.from_axis_angle([0, 1, 0], 1.2).array  # a negative dot product with q1
    cases = []
    for a, b, name in ((q1, q2, "q1 = 0.4 about z, q2 = 1.9 about (1, 1, 0)"),
                       (q2, q3, "q1 = 1.9 about (1, 1, 0), q2 = 2.6 about (1, -2, 0.5)"),
                       (q1, neg, "q1 = 0.4 about z, q2 = -(1.2 about y) (q1 . q2 < 0)")):
        for t in (0.0, 0.25, 0.5, 0.8, 1.0):
            cases.append(((a.copy(), b.copy(), t), f"for {name}, t = {t}"))
    return cases


@_exercise(
    "slerp", "07_slerp", "function",
    "Implement slerp by eq. 40",
    [
        "Eq. 40: slerp(q1, q2, t) = q1 (q1^-1 q2)^t. For unit q1, q1^-1 = q1*.",
        "Write r = q1* q2 = (cos phi, sin phi u); then r^t = (cos(t phi), sin(t phi) u) with phi = atan2(|r_v|, r_s).",
        "If q1 . q2 < 0, replace q2 by -q2 first (the same rotation), or the interpolation takes the long way round.",
    ],
)
def _check_slerp(answer):
    func = _require_function(answer)
    for (a, b, t), where in _slerp_cases():
        expected = rotlab.slerp(a, b, t)
        try:
            got = _array(_call(func, (a.copy(), b.copy(), t), where), (4,), "your quaternion")
            _unit_q(got, "your quaternion")
            if _same_q(got, expected, COMPUTED_ATOL):
                continue
            alts = [
                (rotlab.slerp(a, b, t, shortest=False), "this is the long way round: when q1 . q2 < 0, use -q2 (the same rotation) so that the path is at most 180 degrees."),
                (rotlab.nlerp(a, b, t), "that is nlerp (normalized lerp): the right path, but not at constant speed."),
                (rotlab.nlerp(a, b, t, shortest=False), "that is nlerp the long way round: neither the short path nor constant speed."),
                (rotlab.slerp(b, a, t), "your slerp runs from q2 to q1: at t = 0 it must give q1."),
                (rotlab.slerp(a, b, 1 - t), "your slerp runs from q2 to q1: at t = 0 it must give q1."),
            ]
            raise _Wrong(_diagnose(got, expected, alts, lambda x, y: _same_q(x, y, COMPUTED_ATOL),
                                   f"expected the rotation {_fmt(Quaternion(expected).canonical().array)}, got {_fmt(got)}."))
        except _Outcome as out:
            raise _in(where, out) from None
    return "Your slerp follows q1 (q1^-1 q2)^t the short way round for every pair and t tried."


SPEED_Q2_AXIS = (1.0, 2.0, 3.0)
SPEED_Q2_DEGREES = 120.0


def _speed_reference(kind="slerp"):
    q1 = Quaternion.identity()
    q2 = Quaternion.from_axis_angle(SPEED_Q2_AXIS, SPEED_Q2_DEGREES, degrees=True)
    f = {"slerp": rotlab.slerp, "nlerp": rotlab.nlerp, "lerp": rotlab.lerp}[kind]
    qs = f(q1, q2, np.linspace(0, 1, 11)).array
    qs = qs / np.linalg.norm(qs, axis=-1, keepdims=True)
    d = np.abs(np.einsum("ij,ij->i", qs[:-1], qs[1:]))
    return 2 * np.arccos(np.clip(d, -1, 1))


@_exercise(
    "slerp-speed", "07_slerp", "value",
    "Slerp turns at constant speed",
    [
        "Sample q(t) = rotlab.slerp(q1, q2, t) at t = 0, 0.1, ..., 1 (np.linspace(0, 1, 11)).",
        "The rotation angle between consecutive samples a and b is the angle of a^-1 b: 2 arccos(|a . b|).",
        "Give the 10 angles in radians, as an array of shape (10,).",
    ],
)
def _check_speed(answer):
    got = _array(_require_value(answer), (10,), "your angles")
    expected = _speed_reference()
    if _close(got, expected, TYPED_ATOL):
        return (f"All ten steps are {_fmt(expected[0])} rad = {_fmt(np.rad2deg(expected[0]), 2)} degrees: "
                "slerp turns at constant angular speed.")
    alts = [
        (np.rad2deg(expected), "Degrees given where radians were asked: convert with np.deg2rad."),
        (expected / 2, "These are half the rotation angles: the 4D angle arccos(a . b) between unit quaternions is half the rotation angle."),
        (_speed_reference("nlerp"), "Your steps vary: these come from nlerp (or lerp), which moves faster in the middle. Use slerp."),
        (_speed_reference("nlerp") / 2, "These are nlerp's steps, and half angles: use slerp and 2 arccos(|a . b|)."),
    ]
    base = ("Your steps are not all equal: slerp's should be." if np.ptp(got) > TYPED_ATOL
            else f"Your steps are equal, but each should be {SPEED_Q2_DEGREES / 10:g} degrees of rotation, in radians.")
    raise _Wrong(_diagnose(got, expected, alts, lambda a, b: _close(a, b, TYPED_ATOL), base))


KEYFRAME_TIMES = (0.0, 1.0, 3.0, 4.0)


def keyframe_keys() -> np.ndarray:
    """The keys of the keyframe exercise: four unit quaternions, (4, 4), the third with a negative dot product."""
    keys = Quaternion.from_euler([[0, 0, 0], [90, 0, 0], [90, 60, 0], [30, 60, 120]], "XYZ", degrees=True).array.copy()
    keys[2] = -keys[2]  # the same rotation, stored with the other sign
    return keys


@_exercise(
    "keyframes", "07_slerp", "function",
    "Animate keyframes",
    [
        "Find the segment: the i with times[i] <= t <= times[i + 1] (np.searchsorted helps).",
        "Use the local parameter u = (t - times[i]) / (times[i + 1] - times[i]), not t itself.",
        "Return slerp(keys[i], keys[i + 1], u) (your slerp or rotlab.slerp's .array). A rotlab.QuaternionSpline is accepted too.",
    ],
)
def _check_keyframes(answer):
    func = _require_function(answer)
    times = np.array(KEYFRAME_TIMES)
    keys = keyframe_keys()
    spline = rotlab.QuaternionSpline(times, keys)
    for t in (0.0, 0.5, 1.0, 1.5, 2.2, 3.0, 3.6, 4.0):
        where = f"at t = {t}"
        i = int(min(np.searchsorted(times, t, side="right") - 1, len(times) - 2))
        u = (t - times[i]) / (times[i + 1] - times[i])
        expected = rotlab.slerp(keys[i], keys[i + 1], u)
        try:
            got = _array(_call(func, (times.copy(), keys.copy(), t), where), (4,), "your quaternion")
            _unit_q(got, "your quaternion")
            if _same_q(got, expected, COMPUTED_ATOL) or _same_q(got, spline(t).array, COMPUTED_ATOL):
                continue
            alts = [
                (rotlab.slerp(keys[i], keys[i + 1], t), "you used t itself; use the local parameter (t - times[i]) / (times[i+1] - times[i])."),
                (rotlab.slerp(keys[i], keys[i + 1], u, shortest=False), "this is the long way round between two keys: flip a key to -key when the dot product is negative."),
                (rotlab.nlerp(keys[i], keys[i + 1], u), "that is nlerp between the keys: the right path, not at constant speed."),
            ]
            k = [j for j, tk in enumerate(times) if tk == t]
            base = (f"at a key time your animation must be at key {k[0]}." if k
                    else f"between keys {i} and {i + 1} expected the rotation {_fmt(Quaternion(expected).canonical().array)}, got {_fmt(got)}.")
            raise _Wrong(_diagnose(got, expected, alts, lambda x, y: _same_q(x, y, COMPUTED_ATOL), base))
        except _Outcome as out:
            raise _in(where, out) from None
    return "Your animation passes through every key and slerps the short way in between."
