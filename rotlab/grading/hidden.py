r"""The hidden cases of a course: data, never code.

A check cell's hidden cases are a record, one per check cell, in a JSON file of
the course's ``source/`` folder (``source/.hidden_tests/<assignment>/<notebook>.json``,
written by ``tools/make_course.py``; nbgrader copies nothing from there into a
release or a feedback). A record says::

    {"source": "feedback = check(\"rx\", rot_x)\ndisplay(feedback)",   # the check cell the kernel runs
     "exercise": "rx", "points": 1,
     "checker": "basic-rotation", "tolerance": 1e-06,                # a checker of CHECKERS, by its id
     "cases": [{"args": [0.41], "expect": [[1.0, 0.0, 0.0], ...]}, ...]}

and a value exercise's record has ``"checker": null`` and no cases (its check is
:func:`rotlab.exercises.feedback` alone). The grader parses each record with a
strict schema (:func:`parse_record`: exact keys, finite numbers, the shapes its
checker takes) and runs the checker, code of this module, on the learner's
function: nothing in a record is ever executed.

``make course`` also writes, beside the gradebook in the instructor's course folder,
``rotlab-hidden-tests.sha256`` (mode 0600): the SHA-256 of every record.
:func:`load` checks each record against it first; a record that differs, is
missing or is extra stops the grading of that notebook with an error naming the
cell (:class:`HiddenTestsError`).

>>> rec = parse_record("rx-check", {"source": 'feedback = check("rx", rot_x)', "exercise": "rx", "points": 1,
...                                 "checker": "basic-rotation", "tolerance": 1e-6,
...                                 "cases": [{"args": [0.0], "expect": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}]})
>>> rec.checker, len(rec.cases)
('basic-rotation', 1)
>>> run_cases(rec, lambda a: [[1, 0, 0], [0, 1, 0], [0, 0, 1]])
''
>>> run_cases(rec, lambda a: [[1, 0, 0], [0, 1, 0]])
'hidden case 1 of 1: ValueError: the matrix should have shape (3, 3)'
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["CHECKERS", "Record", "HiddenTestsError", "parse_record", "record_digest", "run_cases", "load",
           "records_path", "write_private", "canonical", "LOCK_NAME", "LOCK_FORMAT", "HIDDEN_DIR", "FORMAT"]

FORMAT = "rotlab-hidden-tests/1"
LOCK_FORMAT = "rotlab-hidden-tests-sha256/1"
#: Beside the gradebook, in the course folder (instructor only, mode 0600).
LOCK_NAME = "rotlab-hidden-tests.sha256"
#: Under the course's source folder: a dot folder, which neither nbgrader's "*" nor its copying of an
#: assignment's other files (source/<assignment>/...) ever reaches.
HIDDEN_DIR = ".hidden_tests"

MAX_FILE_BYTES = 2_000_000
MAX_CASES = 100
MAX_SOURCE = 10_000


class HiddenTestsError(RuntimeError):
    """The course's hidden cases cannot be trusted or read: grading of the notebook stops."""


# -- the checkers: code of this module, chosen by a record's "checker" ------------------------------------

def _floats(x, shape, what):
    """x as a float array of the given shape, or ValueError (numbers only: no strings, objects or dicts)."""
    if isinstance(x, (str, bytes, dict)) or x is None:
        raise ValueError(f"{what} should be numbers")
    try:
        a = np.asarray(x, dtype=float)
    except (ValueError, TypeError, OverflowError):
        raise ValueError(f"{what} should be numbers") from None
    if shape == ():
        if a.size != 1:
            raise ValueError(f"{what} should be one number")
        return a.reshape(())
    if a.shape != shape:
        raise ValueError(f"{what} should have shape {shape}")
    return a


def _dist(a, b) -> float:
    d = np.abs(np.asarray(a, float) - np.asarray(b, float))
    return float(d.max()) if d.size else 0.0


def _qdist(q, p) -> float:
    """How far apart q and p are as rotations (q and -q are the same rotation)."""
    return min(_dist(q, p), _dist(q, -np.asarray(p, float)))


def _basic(axis, a):
    c, s = math.cos(a), math.sin(a)
    return np.array({"x": [[1, 0, 0], [0, c, -s], [0, s, c]], "y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
                     "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis], dtype=float)


def _euler(angles, seq):
    """rotlab's convention: upper case intrinsic (R = R1 R2 R3), lower case extrinsic (R = R3 R2 R1)."""
    Ms = [_basic(c, float(x)) for c, x in zip(seq.lower(), angles)]
    if seq.islower():
        Ms = Ms[::-1]
    return Ms[0] @ Ms[1] @ Ms[2]


def _rodrigues(n, a):
    x, y, z = (float(e) for e in n)
    c, s, C = math.cos(a), math.sin(a), 1 - math.cos(a)
    return np.array([[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
                     [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
                     [z * x * C - y * s, z * y * C + x * s, c + z * z * C]])


def _hamilton(q, p):
    return np.array([q[0] * p[0] - q[1] * p[1] - q[2] * p[2] - q[3] * p[3],
                     q[0] * p[1] + q[1] * p[0] + q[2] * p[3] - q[3] * p[2],
                     q[0] * p[2] - q[1] * p[3] + q[2] * p[0] + q[3] * p[1],
                     q[0] * p[3] + q[1] * p[2] - q[2] * p[1] + q[3] * p[0]])


def _unit(x, tol) -> bool:
    return abs(float(np.sum(np.asarray(x) ** 2)) - 1) <= tol


def _axis_angle(out):
    if not isinstance(out, (tuple, list)) or len(out) != 2:
        raise ValueError("return (axis, angle)")
    return _floats(out[0], (3,), "the axis"), float(_floats(out[1], (), "the angle"))


@dataclass(frozen=True)
class Checker:
    """How one kind of function exercise is checked on a hidden case.

    ``args``: the shape of each argument (``()`` a number, passed as a float; else passed as a numpy array);
    ``expect``: the shape of the expected value (None: the case has none, the checker rebuilds what it needs
    from the inputs); ``holds(out, args, expect, tol)``: whether the learner's result is right (it may raise
    ValueError for a result of the wrong shape or type, which the case reports).
    """

    args: tuple
    expect: tuple | None
    holds: object
    what: str = "the result"


def _close(shape, what):
    return lambda out, args, exp, tol: _dist(_floats(out, shape, what), exp) <= tol


def _camera(out, args, exp, tol):
    return _dist(_euler(_floats(out, (3,), "(h, p, r)"), "yxz"), args[0]) <= tol


def _basis(out, args, exp, tol):
    M = _floats(out, (3, 3), "M")
    return (_dist(M[0], args[0]) <= tol and _dist(M @ M.T, np.eye(3)) <= tol
            and _dist(np.cross(M[0], M[1]), M[2]) <= tol)


def _axis_angle_holds(out, args, exp, tol):
    n, a = _axis_angle(out)
    return _unit(n, tol) and _dist(_rodrigues(n, a), args[0]) <= tol


def _two_vectors(out, args, exp, tol):
    q = _floats(out, (4,), "the quaternion")
    conj = q * [1, -1, -1, -1]
    turned = _hamilton(_hamilton(q, np.concatenate([[0.0], args[0]])), conj)[1:]
    return _unit(q, tol) and _dist(turned, args[1]) <= tol and abs(abs(q[0]) - float(exp)) <= tol


def _slerp(out, args, exp, tol):
    q = _floats(out, (4,), "the quaternion")
    return _qdist(q, exp) <= tol and _unit(q, tol)


def _keyframes(out, args, exp, tol):
    q = _floats(out, (4,), "the quaternion")
    return min(_qdist(q, exp[0]), _qdist(q, exp[1])) <= tol


#: Checker id -> Checker. A record names one; nothing else of a record decides how a case is checked.
CHECKERS = {
    # R(a) for a hidden angle a (radians): the basic rotations, eqs. 3-5
    "basic-rotation": Checker(((),), (3, 3), _close((3, 3), "the matrix"), "the matrix"),
    # the angles returned for a hidden E(h, p, r), |p| < pi/2, must rebuild E = Rz(r) Rx(p) Ry(h)
    "camera-angles": Checker(((3, 3),), None, _camera, "(h, p, r)"),
    # rows r, s, t with M M^T = I, first row r and t = r x s, for a hidden unit r
    "complete-basis": Checker(((3,),), None, _basis, "M"),
    # Rodrigues' matrix for a hidden unit axis and angle
    "axis-rotation": Checker(((3,), ()), (3, 3), _close((3, 3), "the matrix"), "the matrix"),
    # the returned unit axis and angle must rebuild a hidden R by Rodrigues
    "axis-angle": Checker(((3, 3),), None, _axis_angle_holds, "(axis, angle)"),
    # q p for hidden q, p (eqs. 23-27)
    "hamilton-product": Checker(((4,), (4,)), (4,), _close((4,), "the product"), "the product"),
    # q* / n(q)^2 for a hidden q (eq. 31)
    "quaternion-inverse": Checker(((4,),), (4,), _close((4,), "the inverse"), "the inverse"),
    # the vector part of q (0, v) q* for hidden unit q and v (eq. 37)
    "rotate-vector": Checker(((4,), (3,)), (3,), _close((3,), "the vector"), "the vector"),
    # a unit q taking hidden s onto t with |w| = cos(angle(s, t) / 2) (expect: that |w|)
    "two-vectors": Checker(((3,), (3,)), (), _two_vectors, "the quaternion"),
    # slerp(q1, q2, t) the short way, compared as a rotation (q or -q)
    "slerp": Checker(((4,), (4,), ()), (4,), _slerp, "the quaternion"),
    # animate(times, keys, t): piecewise slerp or a spline through the keys (expect: both, as rows)
    "keyframes": Checker(((5,), (5, 4), ()), (2, 4), _keyframes, "the quaternion"),
}


# -- the record and its schema ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Record:
    """One check cell's hidden cases, parsed: what :func:`run_cases` checks."""

    grade_id: str
    source: str
    exercise: str
    points: float
    checker: str | None
    tolerance: float
    cases: tuple      # ((args tuple, expect or None), ...): numpy arrays and floats


_KEYS = {"source", "exercise", "points", "checker", "tolerance", "cases"}


def _fail(grade_id, why):
    raise HiddenTestsError(f"the hidden-test record of check cell {grade_id} is malformed: {why}")


def _number(x) -> bool:
    return type(x) in (int, float) and math.isfinite(x)


def _numbers(x, shape, grade_id, where):
    """x (JSON) as floats of exactly this shape, or HiddenTestsError."""
    def ok(y, s):
        if not s:
            return _number(y)
        return type(y) is list and len(y) == s[0] and all(ok(e, s[1:]) for e in y)
    if not ok(x, shape):
        _fail(grade_id, f"{where} should be finite numbers of shape {shape}")
    return float(x) if shape == () else np.array(x, dtype=float)


def parse_record(grade_id: str, obj) -> Record:
    """A check cell's record, checked against the schema (module docstring); HiddenTestsError if it is off."""
    if type(obj) is not dict or set(obj) != _KEYS:
        _fail(grade_id, f"expected exactly the keys {sorted(_KEYS)}")
    source, exercise, points, checker, tol, cases = (obj[k] for k in
                                                     ("source", "exercise", "points", "checker", "tolerance", "cases"))
    if type(source) is not str or not 0 < len(source) <= MAX_SOURCE:
        _fail(grade_id, "source should be the check cell's code")
    if type(exercise) is not str or not 0 < len(exercise) <= 100:
        _fail(grade_id, "exercise should be an exercise id")
    if not _number(points) or points < 0:
        _fail(grade_id, "points should be a number >= 0")
    if not _number(tol) or not 0 < tol < 1:
        _fail(grade_id, "tolerance should be a number between 0 and 1")
    if type(cases) is not list or len(cases) > MAX_CASES:
        _fail(grade_id, f"cases should be a list of at most {MAX_CASES}")
    if checker is None:
        if cases:
            _fail(grade_id, "a record without a checker has no cases")
        return Record(grade_id, source, exercise, float(points), None, float(tol), ())
    if type(checker) is not str or checker not in CHECKERS:
        _fail(grade_id, f"unknown checker {checker!r}")
    if not cases:
        _fail(grade_id, "a checker needs cases")
    spec, parsed = CHECKERS[checker], []
    for i, case in enumerate(cases, 1):
        if type(case) is not dict or set(case) != {"args", "expect"}:
            _fail(grade_id, f"case {i} should have exactly the keys args and expect")
        if type(case["args"]) is not list or len(case["args"]) != len(spec.args):
            _fail(grade_id, f"case {i} should have {len(spec.args)} argument(s)")
        args = tuple(_numbers(a, s, grade_id, f"case {i}, argument {j}")
                     for j, (a, s) in enumerate(zip(case["args"], spec.args), 1))
        if spec.expect is None:
            if case["expect"] is not None:
                _fail(grade_id, f"case {i}: checker {checker} takes no expected value")
            expect = None
        else:
            expect = _numbers(case["expect"], spec.expect, grade_id, f"case {i}, expect")
        parsed.append((args, expect))
    return Record(grade_id, source, exercise, float(points), checker, float(tol), tuple(parsed))


def run_cases(record: Record, fn) -> str:
    """"" when ``fn`` (the learner's function, or a RemoteFunction) passes every case, else the reason.

    The reason names the case by its number, never its input or expected value.
    """
    if record.checker is None:
        return ""
    spec, n = CHECKERS[record.checker], len(record.cases)
    for i, (args, expect) in enumerate(record.cases, 1):
        call = [float(a) if s == () else np.array(a) for a, s in zip(args, spec.args)]
        try:
            with np.errstate(all="ignore"):
                out = fn(*call)
                ok = spec.holds(out, args, expect, record.tolerance)
        except Exception as exc:  # noqa: BLE001 - the learner's function raised, or its result is malformed
            return f"hidden case {i} of {n}: {type(exc).__name__}: {exc}"
        if not ok:
            return f"hidden case {i} of {n}: wrong result"
    return ""


# -- files: the records in source/, their hashes beside the gradebook ------------------------------------

def canonical(obj) -> bytes:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False).encode()


def record_digest(obj) -> str:
    """The SHA-256 of a record (JSON, canonical form) that ``make course`` records and :func:`load` checks."""
    return hashlib.sha256(canonical(obj)).hexdigest()


def records_path(source_dir, assignment: str, notebook: str) -> Path:
    return Path(source_dir) / HIDDEN_DIR / assignment / f"{notebook}.json"


def _no_duplicates(pairs):
    keys = [k for k, _ in pairs]
    if len(keys) != len(set(keys)):
        raise ValueError("a key appears twice")
    return dict(pairs)


def _strict_json(path: Path):
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise HiddenTestsError(f"cannot read {path}: {exc.strerror or exc}") from None
    if len(data) > MAX_FILE_BYTES:
        raise HiddenTestsError(f"{path} is larger than {MAX_FILE_BYTES} bytes")

    def constant(name):
        raise ValueError(f"{name} is not a number JSON allows")
    try:
        return json.loads(data.decode("utf-8"), object_pairs_hook=_no_duplicates, parse_constant=constant)
    except (ValueError, UnicodeDecodeError, RecursionError) as exc:
        raise HiddenTestsError(f"{path} is not valid JSON ({exc})") from None


def load(course_root, source_dir, assignment: str, notebook: str) -> dict:
    """{grade_id: Record} of one notebook, each record checked against the hash ``make course`` recorded.

    Raises HiddenTestsError, naming the cell, for a record that differs from its hash, is missing or is
    extra, and naming the file for a lock or records file that is missing or not valid JSON.
    """
    lock_path = Path(course_root) / LOCK_NAME
    path = records_path(source_dir, assignment, notebook)
    where = f"{assignment}/{notebook}"
    stop = f"; autograde of {assignment} stops here (run tools/make_course.py again if you changed the course yourself)"
    if not lock_path.exists():
        raise HiddenTestsError(f"no {LOCK_NAME} in the course folder {course_root}: the hidden cases of {where} "
                               f"cannot be checked{stop}")
    lock = _strict_json(lock_path)
    if (type(lock) is not dict or lock.get("format") != LOCK_FORMAT or type(lock.get("notebooks")) is not dict):
        raise HiddenTestsError(f"{lock_path} is not a rotlab hidden-tests lock{stop}")
    hashes = lock["notebooks"].get(where)
    if type(hashes) is not dict:
        raise HiddenTestsError(f"{lock_path} records no hidden cases for {where}{stop}")
    data = _strict_json(path)
    if (type(data) is not dict or set(data) != {"format", "assignment", "notebook", "cells"}
            or data["format"] != FORMAT or data["assignment"] != assignment or data["notebook"] != notebook
            or type(data["cells"]) is not dict):
        raise HiddenTestsError(f"{path} is not the hidden-tests file of {where}{stop}")
    cells = data["cells"]
    for gid in sorted(set(hashes) | set(cells)):
        if gid not in cells:
            raise HiddenTestsError(f"the hidden cases of check cell {gid} ({where}) are missing from {path}{stop}")
        if gid not in hashes:
            raise HiddenTestsError(f"check cell {gid} ({where}) has hidden cases in {path} that make course did "
                                   f"not record{stop}")
        if record_digest(cells[gid]) != hashes[gid]:
            raise HiddenTestsError(f"the hidden cases of check cell {gid} ({where}) do not match the hash make "
                                   f"course recorded in {lock_path}: {path} was changed{stop}")
    return {gid: parse_record(gid, rec) for gid, rec in cells.items()}


def write_private(path: Path, text: str) -> None:
    """Write text to a file only its owner can read (mode 0600), replacing it."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    os.chmod(tmp, 0o600)
    os.replace(tmp, path)
