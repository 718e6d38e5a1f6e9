"""Graded use with nbgrader: the solution notebooks are an nbgrader source.

Builds a course in a temporary folder (the README's "For instructors" steps),
runs ``nbgrader generate_assignment``, and autogrades two submissions: the
solutions (full marks) and nbgrader's untouched student version (zero). Also
checks that nbgrader's student version says the same as our generated
``exercises/`` (they differ only where a "compute this value" answer sits at
the top level of a cell: nbgrader's stub raises there, ours leaves the
``answer = ...`` placeholder so the notebook runs top to bottom).

Skipped when nbgrader (the ``grading`` extra) is not installed.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader")

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENT = "rotlab"
BIN = Path(sys.executable).parent


def _run(args, cwd):
    env = dict(os.environ)
    env.pop("ROTLAB_STRICT_CHECKS", None)  # grading relies on the hidden asserts, as an instructor's setup would
    env.pop("MPLBACKEND", None)
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"  # nbgrader shells out to `alembic`
    proc = subprocess.run([str(BIN / "nbgrader"), *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, f"nbgrader {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}"
    return proc


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    root = tmp_path_factory.mktemp("course")
    (root / "nbgrader_config.py").write_text(
        "c = get_config()\n"
        f"c.CourseDirectory.course_id = {ASSIGNMENT!r}\n"
        f"c.CourseDirectory.root = {str(root)!r}\n"
        "c.Execute.timeout = 300\n"
    )
    shutil.copytree(ROOT / "solutions", root / "source" / ASSIGNMENT, ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    _run(["generate_assignment", ASSIGNMENT, "--force"], root)
    release = root / "release" / ASSIGNMENT
    for student, folder in (("instructor_solutions", ROOT / "solutions"), ("untouched", release)):
        dest = root / "submitted" / student / ASSIGNMENT
        dest.mkdir(parents=True)
        for nb in sorted(folder.glob("*.ipynb")):
            shutil.copy(nb, dest / nb.name)
    proc = _run(["autograde", ASSIGNMENT, "--force"], root)
    # A grade cell's execute_result would be read as partial credit: check cells display() their feedback.
    assert "cannot be converted to" not in proc.stdout + proc.stderr
    return root


def _scores(root):
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        out = {}
        for student in ("instructor_solutions", "untouched"):
            sub = gb.find_submission(ASSIGNMENT, student)
            out[student] = (sub.score, sub.max_score, {nb.name: (nb.score, nb.max_score) for nb in sub.notebooks})
        return out


def test_release_matches_the_generated_exercises(course):
    release = course / "release" / ASSIGNMENT
    names = sorted(p.name for p in release.glob("*.ipynb"))
    assert names == sorted(p.name for p in (ROOT / "exercises").glob("*.ipynb"))
    for name in names:
        theirs = nbformat.read(release / name, as_version=4)
        ours = nbformat.read(ROOT / "exercises" / name, as_version=4)
        assert [c.id for c in theirs.cells] == [c.id for c in ours.cells]
        for a, b in zip(theirs.cells, ours.cells):
            if a.source != b.source:  # only a top-level answer region: nbgrader adds the raise
                assert a.source.replace("# YOUR CODE HERE\nraise NotImplementedError()", "# YOUR CODE HERE") == b.source, (name, a.id)
            assert a.metadata["nbgrader"]["grade_id"] == b.metadata["nbgrader"]["grade_id"]


def test_autograde_solutions_full_marks_untouched_zero(course):
    scores = _scores(course)
    score, max_score, per_notebook = scores["instructor_solutions"]
    assert max_score > 0 and score == max_score, per_notebook
    assert len(per_notebook) == 7
    score, max_score, per_notebook = scores["untouched"]
    assert score == 0 and max_score > 0, per_notebook
