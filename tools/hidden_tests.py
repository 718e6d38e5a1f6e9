"""The graded hidden cases: generators here, the inputs a course grades with drawn by ``make course``.

    .venv/bin/python tools/hidden_tests.py            # rewrite the hidden regions of solutions/*.ipynb
    .venv/bin/python tools/hidden_tests.py --check    # exit 1 if a region is out of date

Every check cell of a solution notebook has the same shape::

    feedback = check("rx", rot_x)         # the learner's feedback: text only, it does not grade
    display(feedback)
    ### BEGIN HIDDEN TESTS
    ...                                   # written by this tool: a guard and a comment, no case
    ### END HIDDEN TESTS

The region holds no input, no expected value and no code the grader runs: only
a guard (a kernel that plain nbgrader autogrades fails the cell and says why,
instead of passing it with nothing checked) and a comment naming the checker.

The cases themselves are data. For each function exercise, :data:`GENERATORS`
draws hidden inputs from a random generator, with the edge cases each exercise
needs (a half turn, antiparallel vectors, equal and opposite keys, ...), and
rotlab computes their expected values. ``tools/make_course.py`` calls
:func:`course_records` with the course's secret seed (kept with the gradebook,
mode 0600): each course grades with its own inputs, which neither this
repository, its ``solutions/``, nor the learners' image holds. The grader checks
them with the checkers of :mod:`rotlab.grading.hidden`, by id. A value exercise
is graded by ``feedback()`` alone; its record has no checker.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
from pathlib import Path

import nbformat
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

import rotlab  # noqa: E402
from rotlab import Quaternion  # noqa: E402
from rotlab.grading.hidden import CHECKERS  # noqa: E402  (the grader's checkers, by id)
from rotlab import regions  # noqa: E402  (the one reader and writer of the markers)
from rotlab.regions import GUARD  # noqa: E402  (written here, never run by the grader)
from rotlab.grading.judge import parse_check_call  # noqa: E402

TOLERANCE = 1e-6

VALUE_ONLY = """\
# Graded by rotlab.exercises.feedback (the check() above), run in the grader's own process on the answer's value."""

FUNCTION_CASES = """\
# Hidden cases: data, not code. make course (tools/make_course.py) draws this course's inputs from its secret
# seed into source/.hidden_tests/; rotlab's grader checks them in its own process (checker {checker!r} of
# rotlab.grading.hidden), never in the learner's kernel."""


# ---------------------------------------------------------------------------
# Generators: the cases of one check cell, for a random generator. Each is
# (args, expect) of the shapes rotlab.grading.hidden.CHECKERS[checker] takes;
# expected values come from rotlab.
# ---------------------------------------------------------------------------

def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _direction(rng):
    return _unit(rng.normal(size=3))


def _axis_aligned(rng):
    v = np.zeros(3)
    v[rng.integers(3)] = rng.choice([-1.0, 1.0])
    return v


def _perpendicular(rng, v):
    return _unit(np.cross(v, _direction(rng)))


def _quaternion(rng):
    return Quaternion.from_axis_angle(_direction(rng), rng.uniform(0.3, 3.0))


def _basic(axis):
    def gen(rng):
        # both signs, past a half turn and past a whole one (radians)
        angles = [rng.uniform(-0.5, 0.5), rng.uniform(0.5, 2.0), rng.uniform(-2.0, -0.5), rng.uniform(2.2, 3.1),
                  rng.uniform(3.3, 6.2), rng.uniform(-6.2, -3.3)]
        return [([a], getattr(rotlab, "r" + axis)(a)) for a in rng.permutation(angles)]
    return gen


def _camera_angles(rng):
    # |p| < pi/2 (the triple is unique up to 2 pi in h and r): one pitch near the limit, one near 0
    ps = [rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.choice([-1.0, 1.0]) * rng.uniform(1.35, 1.5),
          rng.uniform(-0.08, 0.08), rng.uniform(-1.2, 1.2)]
    hpr = [(rng.uniform(-np.pi, np.pi), p, rng.uniform(-np.pi, np.pi)) for p in ps]
    return [([rotlab.camera_matrix(*a)], None) for a in hpr]


def _complete_basis(rng):
    # axis-aligned r (a cross product with a fixed axis fails for one of them), nearly aligned, general
    rs = [_axis_aligned(rng), _axis_aligned(rng), _unit(_axis_aligned(rng) + 0.02 * rng.normal(size=3)),
          _direction(rng), _direction(rng), _direction(rng)]
    return [([r], None) for r in rs]


def _axis_rotation(rng):
    angles = [rng.uniform(0.3, 1.5), -rng.uniform(1.5, 3.0), rng.uniform(3.0, 3.14), rng.uniform(0.01, 0.08),
              rng.uniform(3.3, 6.2)]
    axes = [_axis_aligned(rng), _direction(rng), _direction(rng), _direction(rng), _direction(rng)]
    return [([n, a], rotlab.axis_angle_to_matrix(n, a)) for n, a in zip(axes, angles)]


def _axis_angle(rng):
    # a half turn (the axis from the symmetric part), a small angle, general ones of both signs
    aa = [(_direction(rng), rng.uniform(0.3, 2.8)), (_direction(rng), np.pi), (_axis_aligned(rng), rng.uniform(0.005, 0.02)),
          (_direction(rng), rng.uniform(1.5, 3.0)), (_direction(rng), -rng.uniform(0.3, 2.8))]
    return [([rotlab.axis_angle_to_matrix(n, a)], None) for n, a in aa]


def _hamilton_product(rng):
    # multiples of two distinct imaginary units (i j = k and its kin), a real scalar times q, general non-unit pairs
    i, j = rng.choice([1, 2, 3], size=2, replace=False)
    e = np.eye(4)
    pairs = [(rng.choice([-1.0, 1.0]) * rng.uniform(0.5, 2.0) * e[i], rng.choice([-1.0, 1.0]) * rng.uniform(0.5, 2.0) * e[j]),
             (np.array([rng.uniform(0.5, 3.0), 0, 0, 0]), rng.normal(size=4))]
    pairs += [(rng.normal(scale=1.5, size=4), rng.normal(scale=1.5, size=4)) for _ in range(3)]
    return [([q, p], (Quaternion(q) * Quaternion(p)).array) for q, p in pairs]


def _quaternion_inverse(rng):
    qs = [np.array([rng.uniform(0.5, 3.0), 0, 0, 0]), np.concatenate([[0.0], rng.uniform(0.5, 3.0) * _direction(rng)]),
          _quaternion(rng).array]
    qs += [rng.normal(scale=1.5, size=4) for _ in range(2)]
    return [([q], Quaternion(q).inv().array) for q in qs]


def _rotate_vector(rng):
    n = _axis_aligned(rng)
    qv = [(Quaternion.from_axis_angle(n, np.pi / 2), _perpendicular(rng, n)), (_quaternion(rng), rng.normal(size=3)),
          (-_quaternion(rng), rng.normal(size=3)), (_quaternion(rng), 2 * rng.normal(size=3))]
    return [([q.array, v], q.to_matrix() @ v) for q, v in qv]


def _two_vectors(rng):
    # parallel, antiparallel (axis-aligned and general), nearly antiparallel, perpendicular, general
    s = [_direction(rng) for _ in range(7)]
    a = _axis_aligned(rng)
    st = [(s[0], _perpendicular(rng, s[0])), (a, -a), (s[1], -s[1]), (s[2], s[2]),
          (s[3], _direction(rng)), (s[4], _unit(-s[4] + 1e-7 * _perpendicular(rng, s[4]))), (s[5], _direction(rng))]
    return [([u, v], np.cos(np.arccos(np.clip(u @ v, -1, 1)) / 2)) for u, v in st]


def _slerp(rng):
    q1s = [_quaternion(rng) for _ in range(5)]
    q2s = [_quaternion(rng), q1s[1], -q1s[2], q1s[3] * Quaternion.from_axis_angle(_direction(rng), 1e-6), -_quaternion(rng)]
    cases = []
    for q1, q2 in zip(q1s, q2s):
        for tt in (0.0, rng.uniform(0.1, 0.45), rng.uniform(0.55, 0.9), 1.0):
            cases.append(([q1.array, q2.array, tt], rotlab.slerp(q1, q2, tt).array))
    return cases


def _keyframes(rng):
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.4, 2.0, size=4))])
    keys = np.array([_quaternion(rng).array for _ in range(5)])
    keys[rng.integers(1, 5)] *= -1  # a key on the other side: the short way must flip it
    spline = rotlab.QuaternionSpline(times, keys)
    ts = [times[0], times[2], times[4], *(rng.uniform(times[i], times[i + 1]) for i in range(4)), rng.uniform(times[0], times[4])]
    cases = []
    for tt in ts:
        i = int(min(np.searchsorted(times, tt, side="right") - 1, len(times) - 2))
        u = (tt - times[i]) / (times[i + 1] - times[i])
        cases.append(([times, keys, float(tt)],
                      [Quaternion(rotlab.slerp(keys[i], keys[i + 1], u)).array, Quaternion(spline(tt)).array]))
    return cases


#: grade_id -> (checker id, generator(rng) -> [(args, expect), ...]): one per function exercise's check cell.
GENERATORS = {
    "rx-check": ("basic-rotation", _basic("x")),
    "ry-check": ("basic-rotation", _basic("y")),
    "rz-check": ("basic-rotation", _basic("z")),
    "camera-angles-check": ("camera-angles", _camera_angles),
    "complete-basis-check": ("complete-basis", _complete_basis),
    "axis-rotation-check": ("axis-rotation", _axis_rotation),
    "axis-angle-check": ("axis-angle", _axis_angle),
    "hamilton-product-check": ("hamilton-product", _hamilton_product),
    "quaternion-inverse-check": ("quaternion-inverse", _quaternion_inverse),
    "rotate-vector-check": ("rotate-vector", _rotate_vector),
    "two-vectors-check": ("two-vectors", _two_vectors),
    "slerp-check": ("slerp", _slerp),
    "keyframes-check": ("keyframes", _keyframes),
}


def _json(x):
    """Nested lists of Python floats (no -0.0 from a rounding, no numpy scalars)."""
    if isinstance(x, (list, tuple, np.ndarray)):
        return [_json(e) for e in x]
    v = float(x)
    return 0.0 if v == 0 else v


def rng_for(seed: str, grade_id: str) -> np.random.Generator:
    """The random generator of one check cell in a course: from the course's secret seed and the cell's id."""
    digest = hashlib.sha256(f"rotlab hidden cases|{seed}|{grade_id}".encode()).digest()
    return np.random.default_rng(int.from_bytes(digest, "big"))


def hidden_cases(grade_id: str, seed: str) -> tuple:
    """(checker id, cases as JSON data) of a function exercise's check cell, for a course's seed."""
    checker, generate = GENERATORS[grade_id]
    cases = generate(rng_for(seed, grade_id))
    spec = CHECKERS[checker]
    out = []
    for args, expect in cases:
        args = [_json(a) for a in args]
        assert len(args) == len(spec.args), grade_id
        out.append({"args": args, "expect": None if expect is None else _json(expect)})
    return checker, out


def course_records(notebook: Path, seed: str) -> dict:
    """{grade_id: record} for every check cell of a course's source notebook (rotlab.grading.hidden's schema)."""
    nb = nbformat.read(notebook, as_version=4)
    records = {}
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader", {})
        if not (meta.get("grade") and cell.cell_type == "code"):
            continue
        gid = meta["grade_id"]
        source = regions.strip(cell.source, "hidden").strip("\n")
        record = {"source": source, "exercise": parse_check_call(source).exercise, "points": meta.get("points", 0),
                  "checker": None, "tolerance": TOLERANCE, "cases": []}
        if gid in GENERATORS:
            record["checker"], record["cases"] = hidden_cases(gid, seed)
        records[gid] = record
    return records


# ---------------------------------------------------------------------------
# The hidden regions of solutions/ (no case in them).
# ---------------------------------------------------------------------------

def hidden_region(grade_id: str) -> str:
    """The region: the guard (for a kernel that plain nbgrader autogrades), then what grades the cell."""
    guard = "\n".join(GUARD)
    if grade_id not in GENERATORS:
        return guard + "\n" + VALUE_ONLY
    return guard + "\n" + FUNCTION_CASES.format(checker=GENERATORS[grade_id][0])


def visible_part(source: str) -> str:
    """The check cell without its hidden region and without a trailing display (which goes before the region)."""
    lines = [l for l in regions.strip(source, "hidden").split("\n") if l.strip()]
    if "display(feedback)" not in lines:
        lines.append("display(feedback)")
    return "\n".join(lines)


def updated_notebooks() -> dict:
    out = {}
    for path in sorted(SOLUTIONS.glob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            meta = cell.metadata.get("nbgrader", {})
            if meta.get("grade") and cell.cell_type == "code":
                cell.source = regions.with_hidden(visible_part(cell.source), hidden_region(meta["grade_id"]))
        out[path] = nbformat.writes(nb) + "\n"
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="do not write; fail if a hidden region is out of date")
    args = parser.parse_args(argv)
    stale = []
    for path, text in updated_notebooks().items():
        if path.read_text(encoding="utf-8") != text:
            stale.append(path)
            if not args.check:
                path.write_text(text, encoding="utf-8")
    for p in stale:
        print(("out of date: " if args.check else "wrote ") + str(p.relative_to(ROOT)))
    return 1 if (stale and args.check) else 0


if __name__ == "__main__":
    sys.exit(main())
