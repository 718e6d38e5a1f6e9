r"""The toolkit the topic modules' checkers are written with (``nb01_keyframing`` ... ``nb07_slerp``).

* the outcomes a checker raises: :class:`Wrong`, :class:`Invalid`, :class:`NotAttempted` (all
  :class:`Outcome`), so that the "not attempted", "invalid" and "your function raised" paths are worded
  alike in every exercise; :func:`case` reports an outcome on the input it happened on;
* answers to numbers: :func:`require_value`, :func:`require_function`, :func:`as_array`,
  :func:`as_scalar`, :func:`bool_option` (a wrong type or shape gets a friendly message, never a
  traceback);
* calling a learner's function: :func:`call` (``NotImplementedError`` is "not attempted"),
  :func:`holds_on_all` (a diagnosis is stated only when it holds on every input);
* comparing rotations: :func:`close`, :func:`rot_angle`, :func:`is_rotation`, :func:`matrix_defect`,
  :func:`same_q`, :func:`unit_q`, :func:`unit`, and :func:`diagnose`, which picks the named wrong
  answer an answer matches; :func:`matrix_function_check` runs all of that for a function returning
  3x3 matrices.

The tolerances are in :mod:`rotlab.exercises.tolerances`, the words for numbers in
:mod:`rotlab.exercises.boxes`, the registry (:func:`~rotlab.exercises.engine.exercise`) in
:mod:`rotlab.exercises.engine`.

>>> import numpy as np
>>> as_array([[1, 0], [0, 1]], (3, 3))
Traceback (most recent call last):
...
rotlab.exercises.toolkit.Invalid: your answer should be a 3x3 matrix, but it has shape (2, 2).
>>> with case("for angle = 0.3"):
...     raise Wrong("your matrix is the transpose of the expected one.")
Traceback (most recent call last):
...
rotlab.exercises.toolkit.Wrong: For angle = 0.3: your matrix is the transpose of the expected one.
"""

from __future__ import annotations

import contextlib
import io
import warnings

import numpy as np

from rotlab import Quaternion
from rotlab.grading import learner_side

from .boxes import INVALID, NOT_ATTEMPTED, WRONG, fmt, fmt_apart, fmt_degrees
from .tolerances import COMPUTED_ATOL

__all__ = ["Outcome", "Wrong", "Invalid", "NotAttempted", "case", "require_value", "require_function", "as_array",
           "as_scalar", "bool_option", "kind_of", "call", "holds_on_all", "close", "rot_angle", "is_rotation",
           "matrix_defect", "same_q", "unit_q", "unit", "diagnose", "matrix_function_check"]


class Outcome(Exception):
    """A checker's verdict. ``where`` is the input it happened on, once :func:`_in` has added it."""

    status = WRONG

    def __init__(self, message: str, where: str | None = None):
        super().__init__(message)
        self.message = message
        self.where = where


class Wrong(Outcome):
    status = WRONG


class Invalid(Outcome):
    status = INVALID


class NotAttempted(Outcome):
    status = NOT_ATTEMPTED


_VALUE_NOT_ATTEMPTED = "Replace the ... by your answer and run the cell again."
_FUNC_NOT_ATTEMPTED = "Your function still raises NotImplementedError: replace that line by your code and run the cell again."


# ---------------------------------------------------------------------------
# Answers to arrays, calling learners' functions, comparing rotations.
# ---------------------------------------------------------------------------

def kind_of(x) -> str:
    if isinstance(x, np.ndarray):
        return f"an array of shape {x.shape}"
    if callable(x):
        return "a function"
    return f"a {type(x).__name__}"


def require_value(answer):
    if answer is ...:
        raise NotAttempted(_VALUE_NOT_ATTEMPTED)
    if callable(answer) and not isinstance(answer, Quaternion):
        raise Invalid("This exercise wants a value, but you gave a function: call it and pass its result.")
    return answer


def require_function(answer):
    if answer is ...:
        raise NotAttempted("Replace the ... by your function and run the cell again.")
    if not callable(answer) or isinstance(answer, type):
        raise Invalid(f"This exercise wants your function itself (e.g. check(id, my_function)), but you gave {kind_of(answer)}.")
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


def as_array(x, shape, what="your answer", finite=True, note="") -> np.ndarray:
    """Convert to a float array of the given shape or raise a friendly Invalid.

    ``note`` is added to a wrong-shape message (e.g. what a 4-number result means for this exercise).
    """
    are, it = ("are", "they") if _plural(what) else ("is", "it")
    if x is None:
        raise Invalid(f"{what} {are} None: did you forget a return statement?")
    if x is ...:
        raise NotAttempted(_VALUE_NOT_ATTEMPTED)
    if isinstance(x, Quaternion):
        x = x.array
    if isinstance(x, (str, bytes, dict)):
        want = "a number" if shape == () else f"numbers of shape {shape}"
        raise Invalid(f"{what} should be {want}, but {it} {are} {kind_of(x)}.")
    if isinstance(x, (np.ndarray, complex, np.complexfloating)) and np.iscomplexobj(x):
        z = np.asarray(x)
        if np.max(np.abs(z.imag), initial=0.0) > 1e-9:
            raise Invalid(f"{what} contains complex numbers; rotations are real (np.linalg.eig returns complex "
                           "arrays: take np.real(...) of the eigenvector you need).")
        x = z.real
    try:
        arr = np.array(x, dtype=float)
    except (TypeError, ValueError):
        joined = _parts(x)
        if joined is not None and joined.size == int(np.prod(shape)) and len(shape) == 1:
            raise Invalid(f"{what} should be one array of {shape[0]} numbers, but {it} {are} {kind_of(x)} of "
                           f"{len(x)} pieces of different sizes: join them, e.g. np.concatenate([[s], v]).") from None
        ragged = _ragged(x)
        if ragged:
            if it == "they":
                ragged = ragged.replace("its ", "their ", 1).replace("it mixes", "they mix", 1)
            raise Invalid(f"{what} should be {_shape_words(shape)}, but {ragged}.") from None
        raise Invalid(f"{what} should be numbers of shape {shape}, but {it} {are} {kind_of(x)} that is not all numbers.") from None
    if arr.shape != tuple(shape):
        want = _shape_words(shape)
        hint_4 = " (a quaternion has 4 numbers, (w, x, y, z))" if shape == (4,) else ""
        has = "have" if _plural(what) else "has"
        raise Invalid(f"{what} should be {want}{hint_4}{note}, but {it} {has} shape {arr.shape}.")
    if finite and not np.all(np.isfinite(arr)):
        raise Wrong(f"{what} contain{'' if _plural(what) else 's'} NaN or infinite values.")
    return arr


def as_scalar(x, what="your answer") -> float:
    """One number: a Python or numpy number, a 0-d array or any one-element array or list.

    Booleans and anything with more than one number are rejected with a message.
    """
    if isinstance(x, (bool, np.bool_)) or (isinstance(x, np.ndarray) and x.dtype == bool):
        raise Invalid(f"{what} should be a number, but it is {x!r}.")
    if isinstance(x, (list, tuple, np.ndarray)):
        try:
            arr = np.asarray(x, dtype=float)
        except (TypeError, ValueError):
            arr = None
        if arr is not None and arr.size == 1:
            return float(as_array(arr.reshape(()), (), what))
        if arr is not None and arr.size > 1:
            raise Invalid(f"{what} should be a single number, but it has {arr.size} numbers (shape {arr.shape}).")
    return float(as_array(x, (), what))


def bool_option(value, name="degrees") -> bool:
    """A yes/no option: True/False, numpy booleans, or the numbers 1 and 0."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)) and value in (0, 1):
        return bool(value)
    raise Invalid(f"{name} must be True or False (1 or 0 also work), got {value!r}.")


def call(func, args):
    """Call a learner's function; NotImplementedError means not attempted.

    The message says what happened, not on which input: :func:`_in` (or the
    :func:`case` block around the call) adds that, once.
    """
    try:
        # The checks feed degenerate inputs on purpose (equal keys, antiparallel vectors): numpy's
        # "invalid value encountered in divide" would only repeat, with a temporary file path, what
        # the feedback then explains about the NaN the function returned.
        with np.errstate(all="ignore"):
            return learner_side.call(func, args)
    except NotImplementedError:
        raise NotAttempted(_FUNC_NOT_ATTEMPTED) from None
    except Exception as exc:
        raise Wrong(f"your function raised {type(exc).__name__}: {exc}") from None


def holds_on_all(func, cases, alt_of, same) -> bool:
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


def _in(where, out: Outcome):
    """Prefix an outcome's message by the input it happened on (once: an outcome that has it keeps it)."""
    if isinstance(out, NotAttempted) or out.where is not None:
        return out
    return type(out)(f"{where[0].upper() + where[1:]}: {out.message}", where=where)


@contextlib.contextmanager
def case(where):
    """``with case("for angle = 0.3"): ...``: an outcome raised inside is reported on that input."""
    try:
        yield
    except Outcome as out:
        raise _in(where, out) from None


def rot_angle(A, B) -> float:
    """The angle (radians) of the rotation A^T B, for rotation matrices A and B."""
    c = (np.trace(np.asarray(A).T @ np.asarray(B)) - 1.0) / 2.0
    return float(np.arccos(np.clip(c, -1.0, 1.0)))


def is_rotation(M, atol=1e-6) -> bool:
    return bool(np.max(np.abs(M.T @ M - np.eye(3))) <= atol and np.linalg.det(M) > 0)


_NEAR_ROTATION = 2e-2


def matrix_defect(M) -> str:
    """Why ``M`` (not a rotation to 1e-6) is not one, in words; every number stated is true to its last digit."""
    err = float(np.max(np.abs(M.T @ M - np.eye(3))))
    det = float(np.linalg.det(M))
    if err <= 1e-6 and det < 0:
        return (f"your matrix is orthogonal but has det = {fmt(det, 3)}: a reflection, not a rotation "
                "(a sign or a row/column order is off)")
    if err < _NEAR_ROTATION and det > 0:
        return (f"your matrix is close to a rotation but not one (det = {fmt_apart(det, 1.0, 3)}, "
                f"max|R^T R - I| = {fmt_apart(err, 0.0, 3)}); if you rounded its entries, return them "
                "unrounded: the check compares to 1e-6")
    return f"your matrix is not a rotation (det = {fmt(det, 3)}, max|R^T R - I| = {fmt(err, 3)})"


def close(a, b, atol) -> bool:
    return bool(np.allclose(a, b, rtol=0.0, atol=atol))


def same_q(a, b, atol) -> bool:
    """Same rotation for unit quaternion arrays (q and -q)."""
    return bool(min(np.linalg.norm(a - b), np.linalg.norm(a + b)) <= atol)


def unit_q(q, what, atol=1e-6):
    n = float(np.linalg.norm(q))
    if abs(n - 1.0) > atol:
        rounded = (" (if you rounded it, return it unrounded: the check needs the norm within 1e-6 of 1)"
                   if abs(n - 1.0) < 5e-3 else "")
        raise Wrong(f"{what} is not a unit quaternion: its norm is {fmt_apart(n, 1.0)}, not 1{rounded}.")
    return q


def diagnose(got, expected, alternatives, same, base_message):
    """Return the message of the first alternative that ``got`` matches, else base_message."""
    for alt, message in alternatives:
        try:
            if alt is not None and same(got, alt):
                return message
        except Exception:  # an alternative that cannot be built is simply skipped
            continue
    return base_message


def matrix_function_check(func, cases, expected_of, alternatives_of, what="your matrix"):
    """Run a function returning 3x3 matrices over ``cases`` ((args, description) pairs)."""
    for args, where in cases:
        expected = expected_of(*args)
        with case(where):
            got = as_array(call(func, args), (3, 3), what)
            if close(got, expected, COMPUTED_ATOL):
                continue
            if not is_rotation(got, 1e-6):
                base = matrix_defect(got) + "."
            else:
                base = f"your matrix is a rotation, but not the expected one (they differ by a rotation of {fmt_degrees(np.rad2deg(rot_angle(got, expected)), 1)})."
            alts = [(expected.T, "your matrix is the transpose of the expected one, i.e. the inverse rotation: "
                                 "check the signs of the sines (right-hand rule).")]
            alts += alternatives_of(*args)
            msg = diagnose(got, expected, alts, lambda a, b: close(a, b, 1e-6), base)
            raise Wrong(msg)


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)
