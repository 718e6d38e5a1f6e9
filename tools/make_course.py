"""Set up an nbgrader course folder for rotlab in one step (README, "For instructors").

    .venv/bin/python tools/make_course.py DIR [--exchange EXCHANGE] [--course-id rotlab] [--no-generate]
    make course DIR=...                      # the same, with the project's .venv

Creates in DIR:

* ``source/<NN_name>/<NN_name>_exercises.ipynb``: one assignment per lecture notebook,
  copied from ``solutions/<NN_name>_solutions.ipynb`` (the single source; hidden tests
  included), named like the self-paced exercise notebook;
* ``nbgrader_config.py``: the course id, the absolute course root, an
  exchange directory of your choice outside DIR (default ``DIR-exchange`` beside it, created
  here; nbgrader's default ``/usr/local/share/nbgrader/exchange`` needs root), an execution
  timeout, and rotlab's three preprocessors (``rotlab.grading``): no false
  "checksum has changed" warnings for untouched check cells, and notebooks
  whose code tampers with the library or the test cells flagged for manual
  grading, and the learners' feedback without the hidden tests;
* ``source/<NN_name>/nbgrader_config.py``: the lines a learner's ``nbgrader validate`` needs to
  decide with rotlab's grader (``rotlab.grading.learners``), copied into the release;
* ``source/.hidden_tests/<NN_name>/<NN_name>_exercises.json``: each check cell's hidden
  cases as data (``rotlab.grading.hidden``), their inputs drawn by ``tools/hidden_tests.py``'s
  generators from the course's secret seed, so that this course grades with inputs no
  repository or learner's image holds (a dot folder: nbgrader copies none of it into a release);
* ``rotlab-seed`` (mode 0600, beside the gradebook): that seed, made once and kept, so that
  running this again draws the same inputs;
* ``rotlab-hidden-tests.sha256`` (mode 0600, beside the gradebook): the SHA-256 of every
  record; the grader checks each record against it and stops grading an assignment whose
  record differs, naming the cell;
* ``release/<NN_name>/``: the student versions (``nbgrader generate_assignment``),
  unless ``--no-generate``.

Run again with the same DIR to refresh ``source/`` and the release after a
change to ``solutions/`` (the gradebook and submissions are kept).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import secrets
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from make_exercises import exercise_links  # noqa: E402  (a script beside this one, not a package)

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from rotlab.grading.learners import validate_config  # noqa: E402  (this checkout's rotlab)

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"

CONFIG = '''\
# nbgrader configuration of a rotlab course, written by rotlab's tools/make_course.py.
# Run every nbgrader command from this folder (elsewhere nbgrader only warns and grades nothing).
import os

from nbconvert.preprocessors import ClearMetadataPreprocessor, CSSHTMLHeaderPreprocessor
from nbgrader.preprocessors import (AssignLatePenalties, CheckCellMetadata, ClearOutput, DeduplicateIds,
                                    GetGrades, IgnorePattern, LimitOutput, OverwriteKernelspec, SaveAutoGrades)

import rotlab.grading.preprocessors

c = get_config()  # noqa: F821 (nbgrader provides it)
c.CourseDirectory.course_id = {course_id!r}
c.CourseDirectory.root = {root!r}
# The gradebook waits up to 120 s for a lock instead of failing, so that
# `python -m rotlab.grading autograde ASSIGNMENT --jobs N` can grade students in parallel.
c.CourseDirectory.db_url = {db_url!r}
# release_assignment, fetch_assignment, submit and collect go through this folder: every learner
# and the instructor must be able to write to it (nbgrader's default /usr/local/share/nbgrader/exchange needs root).
c.Exchange.root = {exchange!r}
# One cell may run 60 s; one notebook, all of it, 240 s: then rotlab's grader kills its kernel (not only
# interrupts it), the report says "autograde failed: time limit", and nbgrader goes on with the next one.
c.Execute.timeout = 60
c.GradeOutsideKernel.time_limit = 240
# Every grading kernel runs in a bubblewrap sandbox (rotlab.grading.sandbox): the learner's code can read the
# Python environment and its own notebook's folder, write a thrown-away scratch folder, and nothing else: not
# this folder, the gradebook, the grader, your home, the network. Without bubblewrap, autograde refuses to
# start and says how to install it. "off" grades without it, with your rights, for code you trust (every row
# of `python -m rotlab.grading report` then says so).
c.GradeOutsideKernel.sandbox = "bwrap"

# The grade never relies on rotlab's strict feedback mode in the learner's kernel.
os.environ.pop("ROTLAB_STRICT_CHECKS", None)

# rotlab.grading.preprocessors.OverwriteCells: no "checksum has changed" warning for an untouched check cell (nbgrader #1961).
c.Autograde.sanitize_preprocessors = [ClearOutput, DeduplicateIds, OverwriteKernelspec,
                                      "rotlab.grading.preprocessors.OverwriteCells", CheckCellMetadata]
# rotlab.grading.preprocessors.GradeOutsideKernel in place of nbgrader's Execute: the learner's kernel runs the notebook without
# the hidden tests and hands over the answers as plain data; the verdict, the points and the feedback are
# decided in this (nbgrader's) process. rotlab.grading.preprocessors.FlagTampering: a notebook whose code tampers with the
# library, the grader or the test cells gets 0 automatic points and "needs manual grade", with the reasons.
# rotlab.grading.outputs.LimitOutputBytes: outputs capped in bytes, every MIME type (LimitOutput counts stream lines only);
# a notebook over the cap is cut and flagged. rotlab.grading.sanitize.SanitizeLearnerOutput: the learner's HTML,
# JavaScript and markdown markup reach the formgrader and the feedback as text, never as code in the instructor's browser.
c.Autograde.autograde_preprocessors = [rotlab.grading.preprocessors.GradeOutsideKernel, IgnorePattern, ClearMetadataPreprocessor,
                                       LimitOutput, SaveAutoGrades, "rotlab.grading.outputs.LimitOutputBytes",
                                       "rotlab.grading.sanitize.SanitizeLearnerOutput",
                                       "rotlab.grading.preprocessors.FlagTampering",
                                       AssignLatePenalties, CheckCellMetadata]
# nbgrader validate decides with the same grader (without the hidden cases, which stay in source/).
rotlab.grading.preprocessors.use_in_validate()
# rotlab.grading.preprocessors.FeedbackForLearners: the learners' feedback (generate_feedback) shows their explanation and the
# [graded] reason, never the hidden tests (their inputs and expected values); the formgrader still shows them.
c.GenerateFeedback.preprocessors = [GetGrades, "rotlab.grading.preprocessors.FeedbackForLearners",
                                    "rotlab.grading.outputs.LimitOutputBytes", "rotlab.grading.sanitize.SanitizeLearnerOutput",
                                    CSSHTMLHeaderPreprocessor]
'''


def assignments() -> list:
    """One assignment per lecture notebook, named like it (``04_euler_angles``, from
    ``solutions/04_euler_angles_solutions.ipynb``)."""
    return [p.stem.removesuffix("_solutions") for p in sorted(SOLUTIONS.glob("*_solutions.ipynb"))]


def notebook_name(assignment: str) -> str:
    """The notebook in an assignment: named like the self-paced exercise notebook, so that a tab says
    which is which (``04_euler_angles_exercises.ipynb`` beside the lecture's ``04_euler_angles.ipynb``)."""
    return f"{assignment}_exercises.ipynb"


#: The line a graded release's imports cell gets for ``--hints`` (rotlab.exercises.configure).
HINTS_LINE = "rotlab.exercises.configure(hints={hints!r}, course=True)  # set by the course (tools/make_course.py --hints)"


def _with_hint_policy(path: Path, hints: str) -> None:
    """Write the course's hint policy into the notebook's imports cell (the cell that imports rotlab.exercises)."""
    import nbformat

    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code" and "import rotlab.exercises" in cell.source:
            lines = [l for l in cell.source.split("\n") if not l.startswith("rotlab.exercises.configure(")]
            at = max(i for i, l in enumerate(lines) if l.startswith(("import ", "from "))) + 1
            cell.source = "\n".join(lines[:at] + [HINTS_LINE.format(hints=hints)] + lines[at:])
            break
    else:
        raise ValueError(f"{path.name}: no cell imports rotlab.exercises")
    nbformat.write(nb, path)


SEED_NAME = "rotlab-seed"


def course_seed(course: Path, seed: str | None = None) -> str:
    """The course's secret seed: ``seed`` if given (then kept), else the one kept in the course folder, else a new one."""
    from rotlab.grading.hidden import write_private

    path = course / SEED_NAME
    if seed is None and path.exists():
        seed = path.read_text(encoding="utf-8").strip()
    if seed is None:
        seed = secrets.token_hex(16)
    if not re.fullmatch(r"[0-9a-f]{16,128}", seed):
        raise ValueError(f"the course seed should be 16 to 128 lower-case hex digits, not {seed!r}")
    write_private(path, seed + "\n")
    return seed


def write_hidden_tests(course: Path, seed: str) -> dict:
    """The hidden cases of every assignment (source/.hidden_tests/) and their hashes (beside the gradebook)."""
    from hidden_tests import course_records  # noqa: E402  (imports rotlab.grading: nbgrader)
    from rotlab.grading import hidden

    notebooks = {}
    for name in assignments():
        notebook = Path(notebook_name(name)).stem
        cells = course_records(course / "source" / name / notebook_name(name), seed)
        path = hidden.records_path(course / "source", name, notebook)
        path.parent.mkdir(parents=True, exist_ok=True)
        data = {"format": hidden.FORMAT, "assignment": name, "notebook": notebook, "cells": cells}
        hidden.write_private(path, json.dumps(data, indent=1, allow_nan=False) + "\n")
        notebooks[f"{name}/{notebook}"] = {gid: hidden.record_digest(rec) for gid, rec in cells.items()}
    lock = {"format": hidden.LOCK_FORMAT, "notebooks": notebooks}
    hidden.write_private(course / hidden.LOCK_NAME, json.dumps(lock, indent=1, sort_keys=True) + "\n")
    return notebooks


def write_course(course: Path, exchange: Path, course_id: str = "rotlab", hints: str = "nudges",
                 seed: str | None = None) -> None:
    if exchange == course or course in exchange.parents:
        raise ValueError(f"the exchange {exchange} is inside the course folder {course}, which only the instructor "
                         "can read: choose one outside it (--exchange)")
    course.mkdir(parents=True, exist_ok=True)
    exchange.mkdir(parents=True, exist_ok=True)
    try:
        exchange.chmod(0o777)  # learners write their submissions into it
    except PermissionError:
        pass
    for name in assignments():
        dest = course / "source" / name
        dest.mkdir(parents=True, exist_ok=True)
        target = dest / notebook_name(name)
        text = (SOLUTIONS / f"{name}_solutions.ipynb").read_text(encoding="utf-8")
        target.write_text(exercise_links(text), encoding="utf-8")  # links to the next notebook: its exercises
        if hints != "all":  # "all" is the self-paced default: the notebook needs no line for it
            _with_hint_policy(target, hints)
        # The release carries what a learner's `nbgrader validate` needs to use the course's grader (without the
        # hidden cases): validate and the Validate button read nbgrader_config.py from the folder they run in.
        (dest / "nbgrader_config.py").write_text(validate_config(), encoding="utf-8")
    write_hidden_tests(course, course_seed(course, seed))
    (course / "nbgrader_config.py").write_text(
        CONFIG.format(course_id=course_id, root=str(course), exchange=str(exchange),
                      db_url=f"sqlite:///{course / 'gradebook.db'}?timeout=120"), encoding="utf-8")
    # The course folder holds the solutions (source/), the hidden tests, the gradebook and every submission:
    # the instructor's alone. Learners reach only the exchange, which is outside it.
    course.chmod(0o700)


def nbgrader(args, cwd: Path, check=True) -> subprocess.CompletedProcess:
    """Run nbgrader from this Python's environment (it shells out to `alembic`, so its bin goes first on PATH)."""
    bin_dir = Path(sys.executable).parent
    env = dict(os.environ)
    env["PATH"] = f"{bin_dir}{os.pathsep}{env.get('PATH', '')}"
    env.pop("ROTLAB_STRICT_CHECKS", None)
    env.setdefault("PYTHONPATH", str(ROOT))
    proc = subprocess.run([str(bin_dir / "nbgrader"), *args], cwd=cwd, env=env, capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise RuntimeError(f"nbgrader {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", type=Path, help="the course folder (created if missing)")
    parser.add_argument("--exchange", type=Path, help="the exchange directory, outside DIR (default: DIR-exchange)")
    parser.add_argument("--hints", choices=("nudges", "all"), default="nudges",
                        help="how far hint() goes in the release: nudges only (default) or every hint")
    parser.add_argument("--course-id", default="rotlab")
    parser.add_argument("--no-generate", action="store_true", help="do not run nbgrader generate_assignment")
    args = parser.parse_args(argv)
    course = args.dir.expanduser().resolve()
    exchange = (args.exchange or course.with_name(course.name + "-exchange")).expanduser().resolve()
    try:
        exchange.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        print(f"make_course: cannot create the exchange directory {exchange} ({e.strerror}). Create it once as an "
              f"administrator (sudo mkdir -m 777 {exchange}) or choose another one with --exchange (make course "
              "EXCHANGE=...).", file=sys.stderr)
        return 2
    try:
        write_course(course, exchange, args.course_id, args.hints)
    except ValueError as e:
        print(f"make_course: {e}", file=sys.stderr)
        return 2
    print(f"course folder: {course} (readable by you alone: mode 700; it holds the solutions and the gradebook)\n"
          f"exchange:      {exchange} (learners fetch and submit here)\nhints:         {args.hints}\n"
          f"assignments:   {', '.join(assignments())}")
    if not args.no_generate:
        nbgrader(["generate_assignment", "*", "--force"], course)
        print(f"student versions in {course / 'release'}")
    print("next: cd", course, "&& nbgrader release_assignment 01_keyframing   (README, 'For instructors')")
    return 0


if __name__ == "__main__":
    sys.exit(main())
