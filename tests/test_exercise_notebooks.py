"""The exercise notebooks: generated from the solutions, no solution leaks, and
they run top to bottom untouched with every check saying "not attempted".

The solution notebooks themselves run under strict nbval (``solutions/`` is in
pytest's testpaths, with strict checks on, see the root ``conftest.py``).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from _support import load_tool, nbformat, run_untouched
from rotlab import exercises as ex

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"
EXERCISES = ROOT / "exercises"
LECTURES = ["01_keyframing", "02_rotation_groups", "03_basic_rotations", "04_euler_angles",
            "05_arbitrary_axis", "06_quaternions", "07_slerp"]


make_exercises = load_tool("make_exercises")


def _nbgrader(cell):
    return cell.get("metadata", {}).get("nbgrader", {})


def test_one_exercise_notebook_per_lecture_notebook():
    """Named so that a tab says which is which: 04_euler_angles.ipynb (the lecture) beside
    04_euler_angles_exercises.ipynb (and the instructors' 04_euler_angles_solutions.ipynb)."""
    assert sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb")) == LECTURES
    assert sorted(p.stem for p in SOLUTIONS.glob("*.ipynb")) == [f"{n}_solutions" for n in LECTURES]
    assert sorted(p.stem for p in EXERCISES.glob("*.ipynb")) == [f"{n}_exercises" for n in LECTURES]
    assert len(ex.EXERCISES) >= 12


def test_committed_exercises_are_what_the_generator_makes():
    expected = make_exercises.expected_exercises()
    stale = [p.name for p, text in expected.items() if not p.exists() or p.read_text(encoding="utf-8") != text]
    assert not stale, f"exercises/ is out of date, run: .venv/bin/python tools/make_exercises.py  ({stale})"


def _regions(source, begin, end):
    """Lines strictly inside begin/end regions."""
    inside, lines = False, []
    for line in source.split("\n"):
        if begin in line:
            inside = True
        elif end in line:
            inside = False
        elif inside:
            lines.append(line)
    return lines


@pytest.mark.parametrize("name", LECTURES)
def test_no_solution_text_leaks(name):
    sol = nbformat.read(SOLUTIONS / f"{name}_solutions.ipynb", as_version=4)
    exe = nbformat.read(EXERCISES / f"{name}_exercises.ipynb", as_version=4)
    exercise_text = "\n".join(c.source for c in exe.cells)
    secret, public = [], []
    for cell in sol.cells:
        hidden = _regions(cell.source, "BEGIN SOLUTION", "END SOLUTION") + \
            _regions(cell.source, "BEGIN HIDDEN TESTS", "END HIDDEN TESTS")
        if _nbgrader(cell).get("solution") and "BEGIN SOLUTION" not in cell.source:
            hidden += cell.source.split("\n")  # a whole solution cell
        secret += hidden
        public += [line for line in cell.source.split("\n") if line not in hidden]
    public_text = "\n".join(public)
    leaks = [line.strip() for line in secret
             if len(line.strip()) >= 8 and line.strip() in exercise_text and line.strip() not in public_text]
    assert not leaks, f"solution text in exercises/{name}_exercises.ipynb: {leaks}"
    assert "BEGIN SOLUTION" not in exercise_text and "HIDDEN TESTS" not in exercise_text
    for cell in exe.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None


@pytest.mark.parametrize("name", LECTURES)
def test_solution_notebooks_carry_nbgrader_metadata(name):
    nb = nbformat.read(SOLUTIONS / f"{name}_solutions.ipynb", as_version=4)
    ids, points, answers, checked = set(), 0, 0, set()
    for cell in nb.cells:
        meta = _nbgrader(cell)
        assert meta.get("schema_version") == 3, cell.id
        kinds = (meta["solution"], meta["grade"], meta["locked"])
        assert kinds in ((True, False, False), (False, True, True), (False, False, True)), (cell.id, kinds)
        assert re.fullmatch(r"[A-Za-z0-9_-]+", meta["grade_id"]) and meta["grade_id"] not in ids
        ids.add(meta["grade_id"])
        if meta["grade"]:
            assert cell.cell_type == "code" and meta["points"] > 0
            points += meta["points"]
            checked |= set(re.findall(r'check\("([a-z0-9-]+)"', cell.source))
            assert "BEGIN HIDDEN TESTS" in cell.source
        if meta["solution"]:
            answers += 1
            if cell.cell_type == "code":  # regions only: the rest of an answer cell stays for the learner
                assert "### BEGIN SOLUTION" in cell.source and "### END SOLUTION" in cell.source, cell.id
    assert points > 0 and answers > 0
    assert checked == set(ex.exercise_ids(name)), "every exercise of the catalogue is checked in its notebook"


@pytest.mark.kernel
@pytest.mark.parametrize("name", LECTURES)
def test_exercise_notebooks_run_untouched_and_report_not_attempted(name, tmp_path_factory):
    # a learner's kernel (no ROTLAB_STRICT_CHECKS: checks report, never raise; the inline backend, as in JupyterLab);
    # raises on any error. Run once per test run for this test and test_released_answers (tests/_support.py).
    assert ex.STRICT_ENV == "ROTLAB_STRICT_CHECKS"  # what run_untouched unsets
    nb = run_untouched(tmp_path_factory, name)
    reports = []
    for cell in nb.cells:
        if _nbgrader(cell).get("grade"):
            texts = [o["data"]["text/plain"] for o in cell.outputs if "data" in o and "text/plain" in o["data"]]
            assert texts, f"check cell {cell.id} shows no feedback"
            reports += texts
    assert reports
    for text in reports:
        assert re.match(r"^[a-z0-9-]+: not attempted\. ", text.strip("'\"")), text


def _links(path):
    nb = nbformat.read(path, as_version=4)
    text = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    return set(re.findall(r"\]\(([^)#]+\.ipynb)\)", text))


@pytest.mark.parametrize("i", range(len(LECTURES)))
def test_the_learners_path_links_both_ways(i):
    """A learner can walk the course by its links: each lecture notebook links to its
    exercises and to the previous and next lecture; each exercise notebook links back
    to its lecture. (Taking the course, notebooks 5-7 had no link back to the previous one.)"""
    name = LECTURES[i]
    lecture = _links(ROOT / "notebooks" / f"{name}.ipynb")
    assert f"../exercises/{name}_exercises.ipynb" in lecture
    if i > 0:
        assert f"{LECTURES[i - 1]}.ipynb" in lecture, f"{name} does not link back to {LECTURES[i - 1]}"
    if i < len(LECTURES) - 1:
        assert f"{LECTURES[i + 1]}.ipynb" in lecture, f"{name} does not link on to {LECTURES[i + 1]}"
    exercise = _links(EXERCISES / f"{name}_exercises.ipynb")
    assert f"../notebooks/{name}.ipynb" in exercise
    if i < len(LECTURES) - 1:
        assert f"{LECTURES[i + 1]}_exercises.ipynb" in exercise, f"{name}'s exercises do not link on to the next ones"


@pytest.mark.parametrize("folder", ["solutions", "exercises", "notebooks"])
def test_running_all_cells_spends_no_hint(folder):
    # issue 28: exercise notebook 1 had a cell `hint("lerp-leaves-so3")`; "run all" ran it, so the learner's
    # first own hint() said "Hint 2 of 3". No cell of a course notebook asks for a hint or a solution.
    calls = re.compile(r"^\s*[^#\n]*\b(hint|solution)\(", re.M)
    found = [f"{p.name} cell {i}: {c.source.strip()[:80]!r}"
             for p in sorted((ROOT / folder).glob("*.ipynb"))
             for i, c in enumerate(nbformat.read(p, as_version=4).cells)
             if c.cell_type == "code" and calls.search(c.source)]
    assert not found, "cells that spend a hint when the learner runs all cells:\n" + "\n".join(found)
