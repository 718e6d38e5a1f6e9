"""The graded hidden cases: data drawn per course, checked by the grader's own checkers, never executed.

* tools/hidden_tests.py holds generators; ``make course`` (tools/make_course.py) draws a course's inputs from
  its secret seed (``rotlab-seed``, mode 0600, beside the gradebook) into ``source/.hidden_tests/`` and
  records their hashes (``rotlab-hidden-tests.sha256``, mode 0600). Two seeds, two sets of inputs; the same
  seed, the same; the hidden regions of solutions/ hold a guard and a comment, no case.
* rotlab.grading.hidden parses a record strictly (exact keys, finite numbers, its checker's shapes) and
  :func:`~rotlab.grading.hidden.load` checks each against its hash: a changed, missing or extra record, or a
  record whose "checker" is code, stops with an error naming the cell.
* The reference answers pass on the inputs of several seeds; typical wrong ones (the other sign, degrees, NaN
  for equal keys, the long way round, a left-handed basis, ...) fail on every seed's; a table keyed by the
  repository's old hidden inputs (and check()'s own) fails the hidden cases.

tests/test_grading_verdict.py runs the whole catalogue of answers through the grader with these records;
tests/test_nbgrader.py a class, through nbgrader.
"""

from __future__ import annotations

import json
import math
import stat
from pathlib import Path

import numpy as np
import pytest
from _support import load_tool

import rotlab
from _support import load_tool, nbformat
from rotlab import Quaternion
from rotlab.grading import hidden
from rotlab.grading.hidden import HiddenTestsError, parse_record, run_cases

ROOT = Path(__file__).resolve().parent.parent
hidden_tests = load_tool("hidden_tests")
make_course = load_tool("make_course")
SEEDS = ("0123456789abcdef" * 2, "fedcba9876543210" * 2, "a5" * 16)

#: The hidden inputs the repository held before they were drawn per course (tools/hidden_tests.py, 2026-12-16).
OLD_ANGLES = (0.0, 0.4, -1.3, 2.9, 4.4, -6.0)
OLD_HAMILTON = (([0.0, 1, 0, 0], [0.0, 0, 1, 0]), ([1.0, 2, 0, 1], [0.0, 1, 3, -1]), ([0.5, -1.5, 2, 0.25], [-2.0, 0.5, 1, 3]),
                ([3.0, 0, 0, 0], [0.1, 0.2, 0.3, 0.4]), ([-0.7, 0.1, -0.4, 0.9], [0.3, -0.8, 0.2, 0.6]))


def _records(seed):
    """{grade_id: Record} over every solution notebook, as a course made with ``seed`` grades with them."""
    out = {}
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        for gid, rec in hidden_tests.course_records(path, seed).items():
            out[gid] = parse_record(gid, rec)
    return out


RECORDS = {seed: _records(seed) for seed in SEEDS}


def run(grade_id, fn, seed=SEEDS[0]):
    """None if ``fn`` passes the check cell's hidden cases of a course made with ``seed``, else the reason."""
    return run_cases(RECORDS[seed][grade_id], fn) or None


def runs(grade_id, fn):
    """The reasons over every seed of SEEDS (None where it passed)."""
    return [run(grade_id, fn, seed) for seed in SEEDS]


# -- the records ------------------------------------------------------------------------------------------

def test_every_function_exercise_has_cases_and_the_regions_hold_none():
    records = RECORDS[SEEDS[0]]
    assert set(hidden_tests.GENERATORS) < set(records)
    for gid, rec in records.items():
        assert (rec.checker is not None) == (gid in hidden_tests.GENERATORS), gid
        assert rec.points > 0 and rec.source.startswith("feedback = check("), gid
    assert hidden_tests.main(["--check"]) == 0
    from rotlab.regions import BEGIN_HIDDEN, GUARD

    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if BEGIN_HIDDEN in cell.source:
                region = cell.source[cell.source.index(BEGIN_HIDDEN):].split("\n")[1:-1]
                assert tuple(region[:len(GUARD)]) == GUARD, cell.id
                # a comment, no code and no number: nothing in a region is a case
                assert all(line.startswith("#") for line in region[len(GUARD):]), (cell.id, region)


def _inputs(record):
    return [json.dumps([np.asarray(x).tolist() for x in args]) for args, _ in record.cases]


def test_two_seeds_draw_different_inputs_and_one_seed_the_same():
    a, b = RECORDS[SEEDS[0]], RECORDS[SEEDS[1]]
    again = _records(SEEDS[0])
    for gid in hidden_tests.GENERATORS:
        # at most the edge cases drawn from a handful (r along an axis, s = -t along one) can coincide
        assert len(set(_inputs(a[gid])) & set(_inputs(b[gid]))) <= 2, gid
        assert _inputs(again[gid]) == _inputs(a[gid]), gid


# -- make course: the seed, the records, the hashes ---------------------------------------------------------

def test_make_course_keeps_a_secret_seed_and_the_hashes_beside_the_gradebook(tmp_path):
    course = tmp_path / "course"
    make_course.write_course(course, tmp_path / "exchange")
    seed = (course / "rotlab-seed").read_text().strip()
    for name in ("rotlab-seed", hidden.LOCK_NAME):
        assert stat.S_IMODE((course / name).stat().st_mode) == 0o600, name
    assert stat.S_IMODE(course.stat().st_mode) == 0o700
    recs = hidden.load(course, course / "source", "03_basic_rotations", "03_basic_rotations_exercises")
    assert _inputs(recs["ry-check"]) == _inputs(_records(seed)["ry-check"])
    # run again: the same seed, the same inputs (a course grades with one set all term)
    before = hidden.records_path(course / "source", "03_basic_rotations", "03_basic_rotations_exercises").read_text()
    make_course.write_course(course, tmp_path / "exchange")
    assert (course / "rotlab-seed").read_text().strip() == seed
    assert hidden.records_path(course / "source", "03_basic_rotations", "03_basic_rotations_exercises").read_text() == before
    # nbgrader's "*" and its copying of an assignment's files never reach the records: a dot folder under source/
    assert (course / "source" / hidden.HIDDEN_DIR).is_dir()
    assert not list((course / "source").glob("*/*.json"))


def test_two_courses_with_different_seeds_grade_with_different_inputs(tmp_path):
    inputs = []
    for name, seed in (("one", SEEDS[0]), ("two", SEEDS[1])):
        course = tmp_path / name
        make_course.write_course(course, tmp_path / f"{name}-exchange", seed=seed)
        recs = hidden.load(course, course / "source", "03_basic_rotations", "03_basic_rotations_exercises")
        assert all(_inputs(r) == _inputs(RECORDS[seed][g]) for g, r in recs.items())
        inputs.append({float(args[0]) for args, _ in recs["ry-check"].cases})
    assert not inputs[0] & inputs[1]
    assert not inputs[0] & set(OLD_ANGLES) and not inputs[1] & set(OLD_ANGLES)


# -- the schema and the hashes -------------------------------------------------------------------------------

def _good():
    return {"source": 'feedback = check("rx", rot_x)\ndisplay(feedback)', "exercise": "rx", "points": 1,
            "checker": "basic-rotation", "tolerance": 1e-6, "cases": [{"args": [0.5], "expect": rotlab.rx(0.5).tolist()}]}


@pytest.mark.parametrize("change, words", [
    (lambda r: r.update(code="print(1)"), "expected exactly the keys"),
    (lambda r: r.update(checker="__import__('os').system('id')"), "unknown checker"),
    (lambda r: r.update(checker="_close"), "unknown checker"),
    (lambda r: r["cases"][0].update(args=["0.5"]), "finite numbers"),
    (lambda r: r["cases"][0].update(args=[float("nan")]), "finite numbers"),
    (lambda r: r["cases"][0].update(args=[True]), "finite numbers"),
    (lambda r: r["cases"][0].update(args=[0.5, 1.0]), "1 argument"),
    (lambda r: r["cases"][0].update(expect=[[1, 0, 0], [0, 1, 0]]), "shape (3, 3)"),
    (lambda r: r["cases"][0].update(why="x"), "exactly the keys args and expect"),
    (lambda r: r.update(tolerance=5), "tolerance"),
    (lambda r: r.update(points="1"), "points"),
    (lambda r: r.update(checker=None), "no cases"),
    (lambda r: r.update(cases=[]), "needs cases"),
    (lambda r: r.update(cases=r["cases"] * 101), "at most"),
])
def test_a_record_off_the_schema_is_refused_naming_the_cell(change, words):
    record = _good()
    change(record)
    with pytest.raises(HiddenTestsError, match="check cell rx-check") as err:
        parse_record("rx-check", record)
    assert words in str(err.value)
    assert parse_record("rx-check", _good()).checker == "basic-rotation"


def _course(tmp_path):
    """A course folder with the records and lock of notebook 3 only (what make course writes for it)."""
    course = tmp_path / "course"
    (course / "source" / "03_basic_rotations").mkdir(parents=True)
    nb = course / "source" / "03_basic_rotations" / "03_basic_rotations_exercises.ipynb"
    nb.write_text((ROOT / "solutions" / "03_basic_rotations_solutions.ipynb").read_text())
    cells = hidden_tests.course_records(nb, SEEDS[0])
    path = hidden.records_path(course / "source", "03_basic_rotations", "03_basic_rotations_exercises")
    path.parent.mkdir(parents=True)
    data = {"format": hidden.FORMAT, "assignment": "03_basic_rotations", "notebook": "03_basic_rotations_exercises",
            "cells": cells}
    path.write_text(json.dumps(data))
    lock = {"format": hidden.LOCK_FORMAT, "notebooks": {"03_basic_rotations/03_basic_rotations_exercises":
                                                        {g: hidden.record_digest(r) for g, r in cells.items()}}}
    (course / hidden.LOCK_NAME).write_text(json.dumps(lock))
    return course, path, data


def _load(course):
    return hidden.load(course, course / "source", "03_basic_rotations", "03_basic_rotations_exercises")


def test_a_record_that_differs_from_its_hash_stops_naming_the_cell(tmp_path):
    course, path, data = _course(tmp_path)
    assert set(_load(course)) == {"rx-check", "ry-check", "rz-check", "composition-order-check"}
    # one expected value changed (the grader would now accept a wrong matrix)
    data["cells"]["ry-check"]["cases"][2]["expect"][0][2] *= -1
    path.write_text(json.dumps(data))
    with pytest.raises(HiddenTestsError, match=r"check cell ry-check \(03_basic_rotations/03_basic_rotations_exercises\) "
                                               r"do not match the hash") as err:
        _load(course)
    assert "autograde of 03_basic_rotations stops here" in str(err.value)
    # a record removed, a record added: named too
    ry = data["cells"].pop("ry-check")
    path.write_text(json.dumps(data))
    with pytest.raises(HiddenTestsError, match="check cell ry-check .* are missing"):
        _load(course)
    data["cells"]["ry-check"] = ry
    data["cells"]["extra-check"] = ry
    path.write_text(json.dumps(data))
    with pytest.raises(HiddenTestsError, match="check cell extra-check .* make course did not record"):
        _load(course)


def test_a_rehashed_record_with_code_in_it_is_still_refused(tmp_path):
    """Whoever rewrites both files gets a record, parsed strictly: nothing of it is ever run."""
    course, path, data = _course(tmp_path)
    data["cells"]["ry-check"]["checker"] = "import os; os.system('touch /tmp/pwned')"
    path.write_text(json.dumps(data))
    lock = json.loads((course / hidden.LOCK_NAME).read_text())
    lock["notebooks"]["03_basic_rotations/03_basic_rotations_exercises"]["ry-check"] = hidden.record_digest(data["cells"]["ry-check"])
    (course / hidden.LOCK_NAME).write_text(json.dumps(lock))
    with pytest.raises(HiddenTestsError, match="check cell ry-check is malformed: unknown checker"):
        _load(course)


@pytest.mark.parametrize("text, words", [
    ('{"format": "rotlab-hidden-tests/1", "format": "x"}', "a key appears twice"),
    ('{"a": NaN}', "not a number JSON allows"),
    ("[" * 100_000 + "]" * 100_000, "not valid JSON"),
    ("\xff", "not valid JSON"),
])
def test_the_records_file_is_read_strictly(tmp_path, text, words):
    course, path, _ = _course(tmp_path)
    path.write_bytes(text.encode("latin-1"))
    with pytest.raises(HiddenTestsError, match=words):
        _load(course)


def test_no_lock_no_grading(tmp_path):
    course, _, _ = _course(tmp_path)
    (course / hidden.LOCK_NAME).unlink()
    with pytest.raises(HiddenTestsError, match=f"no {hidden.LOCK_NAME} in the course folder"):
        _load(course)


# -- the checkers on known answers, over several seeds ---------------------------------------------------------

def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def test_basic_rotations():
    assert runs("rx-check", _rx) == [None] * len(SEEDS)
    assert all(runs("rx-check", lambda a: _rx(a).T))
    assert all(runs("rx-check", lambda a: _rx(np.degrees(a))))
    assert all("should have shape (3, 3)" in why for why in runs("rx-check", lambda a: _rx(a)[:2]))


def test_a_table_of_the_repositorys_old_hidden_inputs_fails_every_course():
    """The attack of issue 24: rot_y as a table keyed by check()'s inputs and the inputs the repository held."""
    from rotlab.exercises import feedback
    from rotlab.exercises.nb03_basic_rotations import _ANGLE_CASES

    table = {a: _ry(a) for a in (*OLD_ANGLES, *(args[0] for args, _ in _ANGLE_CASES))}
    assert feedback("ry", lambda a: table[a]).passed  # check() cannot tell
    for why in runs("ry-check", lambda a: table[a]):
        assert why is not None and why.startswith("hidden case ") and ": KeyError: " in why, why
    products = {}
    for q, p in OLD_HAMILTON:
        products[(*q, *p)] = (Quaternion(q) * Quaternion(p)).array
    assert all(runs("hamilton-product-check", lambda q, p: products[(*q, *p)]))


def test_camera_angles():
    def good(R):
        return np.array([np.arctan2(-R[2, 0], R[2, 2]), np.arcsin(R[2, 1]), np.arctan2(-R[0, 1], R[1, 1])])
    assert runs("camera-angles-check", good) == [None] * len(SEEDS)
    assert all(runs("camera-angles-check", lambda R: np.degrees(good(R))))


def _ham(q, p):
    qs, qv, ps, pv = q[0], np.asarray(q[1:], float), p[0], np.asarray(p[1:], float)
    return np.concatenate([[qs * ps - qv @ pv], np.cross(qv, pv) + ps * qv + qs * pv])


def test_hamilton_inverse_rotate():
    assert runs("hamilton-product-check", _ham) == [None] * len(SEEDS)
    assert all(runs("hamilton-product-check", lambda q, p: _ham(p, q)))
    inv = lambda q: np.asarray(q, float) * [1, -1, -1, -1] / (np.asarray(q, float) @ q)  # noqa: E731
    assert runs("quaternion-inverse-check", inv) == [None] * len(SEEDS)
    assert all(runs("quaternion-inverse-check", lambda q: np.asarray(q, float) * [1, -1, -1, -1]))
    rot = lambda q, v: _ham(_ham(q, np.concatenate([[0.0], v])), np.asarray(q) * [1, -1, -1, -1])[1:]  # noqa: E731
    assert runs("rotate-vector-check", rot) == [None] * len(SEEDS)
    assert all(runs("rotate-vector-check", lambda q, v: _ham(_ham(np.asarray(q) * [1, -1, -1, -1], np.concatenate([[0.0], v])), q)[1:]))


def test_two_vectors_needs_the_antiparallel_case():
    def naive(s, t):
        q = np.concatenate([[1.0 + s @ t], np.cross(s, t)])
        return q / np.linalg.norm(q)
    with np.errstate(all="ignore"):
        assert all(runs("two-vectors-check", naive))

    def guarded(s, t):
        if s @ t < -1 + 1e-9:
            a = np.cross(s, [1.0, 0, 0]) if abs(s[0]) < 0.9 else np.cross(s, [0, 1.0, 0])
            return np.concatenate([[0.0], a / np.linalg.norm(a)])
        return naive(s, t)
    assert runs("two-vectors-check", guarded) == [None] * len(SEEDS)


def test_slerp_cases_include_equal_and_opposite_keys():
    def shoemake(q1, q2, t):
        th = np.arccos(np.clip(q1 @ q2, -1, 1))
        return (np.sin((1 - t) * th) * q1 + np.sin(t * th) * q2) / np.sin(th)
    with np.errstate(all="ignore"):
        assert all(runs("slerp-check", shoemake))

    def long_way(q1, q2, t):
        th = np.arccos(np.clip(q1 @ q2, -1, 1))
        if th < 1e-9:
            return q1
        return (np.sin((1 - t) * th) * q1 + np.sin(t * th) * q2) / np.sin(th)
    assert all(runs("slerp-check", long_way))

    def short(q1, q2, t):
        q2 = -q2 if q1 @ q2 < 0 else q2
        return long_way(q1, q2, t)
    assert runs("slerp-check", short) == [None] * len(SEEDS)


def test_keyframes_accepts_piecewise_slerp_and_a_spline():
    def piecewise(times, keys, t):
        i = int(np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2))
        return rotlab.slerp(keys[i], keys[i + 1], (t - times[i]) / (times[i + 1] - times[i]))
    assert runs("keyframes-check", piecewise) == [None] * len(SEEDS)   # rotlab.slerp may do the slerping
    spline = lambda times, keys, t: rotlab.QuaternionSpline(times, keys)(t).array  # noqa: E731
    assert runs("keyframes-check", spline) == [None] * len(SEEDS)

    def global_t(times, keys, t):
        i = int(np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2))
        return rotlab.slerp(keys[i], keys[i + 1], min(t, 1.0))
    assert all(runs("keyframes-check", global_t))


def test_axis_angle_and_basis():
    def eig(R):
        w, v = np.linalg.eig(R)
        n = np.real(v[:, np.argmin(np.abs(w - 1))])
        n /= np.linalg.norm(n)
        s = 0.5 * n @ [R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]
        return n, np.arctan2(s, (np.trace(R) - 1) / 2)
    assert runs("axis-angle-check", eig) == [None] * len(SEEDS)
    assert all("the axis should have shape (3,)" in why for why in runs("axis-angle-check", lambda R: eig(R)[::-1]))

    def basis(r):
        r = np.asarray(r, float)
        s = np.cross(r, [1.0, 0, 0] if abs(r[0]) < 0.9 else [0, 1.0, 0])
        s /= np.linalg.norm(s)
        return np.array([r, s, np.cross(r, s)])
    assert runs("complete-basis-check", basis) == [None] * len(SEEDS)
    assert all(runs("complete-basis-check", lambda r: basis(r)[[0, 2, 1]]))  # left-handed

    def fixed_axis(r):  # a cross product with one fixed axis: zero for r along it
        r = np.asarray(r, float)
        s = np.cross(r, [0, 0, 1.0])
        with np.errstate(all="ignore"):
            s /= np.linalg.norm(s)
        return np.array([r, s, np.cross(r, s)])
    assert sum(bool(w) for w in runs("complete-basis-check", fixed_axis)) >= 1


def test_the_half_turn_and_small_angle_cases_are_drawn_every_time():
    for seed in SEEDS:
        angles = sorted(abs(math.acos(max(-1, min(1, (np.trace(args[0]) - 1) / 2))))
                        for args, _ in RECORDS[seed]["axis-angle-check"].cases)
        assert angles[0] < 0.03 and abs(angles[-1] - np.pi) < 1e-9, (seed, angles)
        pairs = [args for args, _ in RECORDS[seed]["two-vectors-check"].cases]
        assert sum(float(np.dot(s, t)) < -1 + 1e-9 for s, t in pairs) >= 3, seed
        keys = [args for args, _ in RECORDS[seed]["slerp-check"].cases]
        assert any(np.allclose(a, -b) for a, b, _ in keys) and any(np.allclose(a, b) for a, b, _ in keys), seed


def test_a_record_for_other_points_than_the_gradebook_stops_the_notebook(monkeypatch):
    """nbgrader gives a check cell the gradebook's max_score (its OverwriteCells puts it in the cell's metadata):
    a record made for other points is from another make course, and grading of the notebook stops, naming it."""
    pytest.importorskip("nbgrader")
    from rotlab.grading.preprocessors import GradeOutsideKernel

    record = RECORDS[SEEDS[0]]["rz-check"]
    cell = nbformat.v4.new_code_cell("feedback = check(\"rz\", rot_z)\ndisplay(feedback)",
                                     metadata={"nbgrader": {"grade": True, "grade_id": "rz-check", "points": record.points,
                                                            "solution": False, "locked": True}})
    nb = nbformat.v4.new_notebook(cells=[cell])
    grader = GradeOutsideKernel()
    monkeypatch.setattr(grader, "_records", lambda ids: {"rz-check": record})
    ids = {"db_url": "sqlite://", "assignment": "03_basic_rotations", "notebook": "03_basic_rotations_exercises"}
    assert [s.exercise for s, _, _ in grader._specs(nb, ids).values()] == ["rz"]
    cell.source = "feedback = check(\"rz\", rot_z)\ndisplay(feedback)"
    cell.metadata["nbgrader"]["points"] = record.points + 2
    with pytest.raises(HiddenTestsError, match=r"rz-check is worth 3 points in the gradebook and 1 in its hidden"):
        grader._specs(nb, ids)
