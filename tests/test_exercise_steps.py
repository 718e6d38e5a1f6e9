"""Every exercise has been through every step of README.md's "Adding an exercise".

An exercise's facts sit in one record beside its checker (``@exercise(...)`` in
``rotlab/exercises/nbNN_*.py``: id, notebook, kind, title, hints, points, ``allow``/``deny``
and ``library``); the solution notebook holds its task, its solution and its graded check
cells; the tests hold its right and wrong answers. Each test below checks one step for
one exercise and, when the step was skipped, says which step it is and what to do (the
steps are numbered as in the README; ``tools/new_exercise.py`` leaves ``TODO (step N)``
wherever there is something to write). Fast: the notebooks are read as JSON.
"""

from __future__ import annotations

import functools
import inspect
import json
import re

import pytest

from _support import ROOT, load_tool
from rotlab import exercises as ex
from rotlab import regions
from rotlab.exercises import reference

SOLUTIONS = ROOT / "solutions"
IDS = list(ex.EXERCISES)
STEP = {
    1: "step 1 (make exercise NB=.. ID=..: the cells in the solution notebook, the record and the checker's stub)",
    2: "step 2 (the checker, its title, hints and record, in rotlab/exercises/nbNN_*.py)",
    3: "step 3 (the task and the solution, in solutions/NN_*_solutions.ipynb)",
    4: "step 4 (a function exercise's generator of hidden cases in tools/hidden_tests.py's GENERATORS, then: "
       "python tools/hidden_tests.py)",
    5: "step 5 (its answers in the tests: GOOD and WRONG in tests/test_exercises.py, "
       "ANSWERS in tests/test_exercise_messages.py)",
    6: "step 6 (make exercises, then re-execute the solution notebook: make notebooks)",
}


def missing(exercise_id: str, step: int, what: str) -> str:
    return f"exercise {exercise_id!r}: {STEP[step]} is not done: {what} (README.md, 'Adding an exercise')"


def _source(cell) -> str:
    return "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]


@functools.cache
def cells(notebook: str) -> tuple:
    path = SOLUTIONS / f"{notebook}_solutions.ipynb"
    return tuple(json.loads(path.read_text(encoding="utf-8"))["cells"]) if path.exists() else ()


def graded_cells(notebook: str) -> dict:
    """{grade_id: cell} of the notebook's graded (check) cells."""
    return {c["metadata"]["nbgrader"]["grade_id"]: c for c in cells(notebook)
            if c.get("metadata", {}).get("nbgrader", {}).get("grade")}


@pytest.mark.parametrize("exercise_id", IDS)
def test_step_1_the_check_cells_carry_the_records_points(exercise_id):
    e = ex.EXERCISES[exercise_id]
    graded = graded_cells(e.notebook)
    assert cells(e.notebook), missing(exercise_id, 1, f"no solutions/{e.notebook}_solutions.ipynb")
    for grade_id, points in e.checks:
        assert grade_id in graded, missing(exercise_id, 1, f"no graded check cell {grade_id!r}")
        meta = graded[grade_id]["metadata"]["nbgrader"]
        assert meta.get("points") == points and meta.get("locked") and not meta.get("solution"), missing(
            exercise_id, 1, f"{grade_id}'s nbgrader metadata says {meta.get('points')} points, the record {points}")
        assert re.search(rf'check\("{re.escape(exercise_id)}"', _source(graded[grade_id])), missing(
            exercise_id, 1, f"{grade_id} does not call check({exercise_id!r}, ...)")


def test_step_1_every_graded_cell_is_an_exercises():
    by_record = {g for e in ex.EXERCISES.values() for g, _ in e.checks}
    for notebook in sorted({e.notebook for e in ex.EXERCISES.values()}):
        stray = sorted(set(graded_cells(notebook)) - by_record)
        assert not stray, (f"{notebook}: graded cells {stray} belong to no exercise's record: give the record "
                           f"points={{...}} naming them, {STEP[1]}")


@pytest.mark.parametrize("exercise_id", IDS)
def test_step_2_the_checker_and_its_record_are_written(exercise_id):
    e = ex.EXERCISES[exercise_id]
    assert "TODO (step 2)" not in inspect.getsource(e.checker), missing(exercise_id, 2, "the checker is a stub")
    left = [t for t in (e.title, *e.hints) if "TODO" in t]
    assert not left, missing(exercise_id, 2, f"TODO left in the title or hints: {left}")


@pytest.mark.parametrize("exercise_id", IDS)
def test_step_3_the_task_and_the_solution_are_written(exercise_id):
    e = ex.EXERCISES[exercise_id]
    answers = reference.solution_cells(exercise_id, SOLUTIONS)
    assert answers and all(a["regions"] and any(r.strip() for r in a["regions"]) for a in answers), missing(
        exercise_id, 3, "no solution region (### BEGIN SOLUTION ... ### END SOLUTION) defines the checked answer")
    left = [c["id"] for c in cells(e.notebook) if c["id"].startswith(exercise_id) and "TODO (step 3)" in _source(c)]
    assert not left, missing(exercise_id, 3, f"TODO left in cells {left}")


@functools.cache
def _hidden_tests():
    return load_tool("hidden_tests")  # (imports the grader, nbgrader's: loaded once, when first needed)


@pytest.mark.parametrize("exercise_id", IDS)
def test_step_4_the_check_cells_have_their_hidden_region(exercise_id):
    e = ex.EXERCISES[exercise_id]
    graded = graded_cells(e.notebook)
    tool = _hidden_tests()
    for grade_id, _ in e.checks:
        if e.kind == "function":
            assert grade_id in tool.GENERATORS, missing(exercise_id, 4, f"no generator of hidden cases for {grade_id}")
        assert regions.has_region(_source(graded.get(grade_id, {"source": ""})), "hidden"), missing(
            exercise_id, 4, f"{grade_id} has no hidden region (python tools/hidden_tests.py writes it)")


@pytest.mark.parametrize("exercise_id", IDS)
def test_step_5_the_tests_know_its_answers(exercise_id):
    from test_exercise_messages import ANSWERS
    from test_exercises import GOOD, WRONG

    assert any(g[0] == exercise_id for g in GOOD), missing(exercise_id, 5, "no right answer in GOOD")
    assert any(w[0] == exercise_id for w in WRONG), missing(exercise_id, 5, "no named wrong answer in WRONG")
    assert ANSWERS.get(exercise_id), missing(exercise_id, 5, "no words that give its answer away in ANSWERS")


@pytest.mark.parametrize("exercise_id", IDS)
def test_step_6_the_learners_notebook_and_the_outputs_are_current(exercise_id):
    e = ex.EXERCISES[exercise_id]
    exercises = json.loads((ROOT / "exercises" / f"{e.notebook}_exercises.ipynb").read_text(encoding="utf-8"))
    ids = {c["id"] for c in exercises["cells"]}
    for grade_id, _ in e.checks:
        assert grade_id in ids, missing(exercise_id, 6, f"exercises/{e.notebook}_exercises.ipynb has no {grade_id}")
        # nbval skips a cell that was never executed, silently: the check would never run under make test
        cell = graded_cells(e.notebook)[grade_id]
        assert cell.get("execution_count") is not None and cell.get("outputs"), missing(
            exercise_id, 6, f"{grade_id} in solutions/{e.notebook}_solutions.ipynb was not executed")


def test_the_steps_fail_on_a_scaffolded_exercise(tmp_path, monkeypatch):
    """Attack: what tools/new_exercise.py writes fails step 2 and step 3 until they are done (and step 1 passes)."""
    tool = load_tool("new_exercise")
    record = tool.record_for("unit-inverse", "function", 1, ("Quaternion.inv",))
    assert "TODO (step 2)" in record and 'library=("Quaternion.inv",)' in record
    made = tool.cells_for("unit-inverse", "function", "unit_inverse", 1, 6)
    assert [c[1] for c in made] == ["unit-inverse-task", "unit-inverse-answer", "unit-inverse-check"]
    assert all("TODO (step 3)" in c[2] for c in made[:2])
    assert made[2][3]["nbgrader"] == {"grade": True, "grade_id": "unit-inverse-check", "locked": True,
                                      "points": 1, "schema_version": 3, "solution": False}
