"""Set up an nbgrader course folder for rotlab in one step (README, "For instructors").

    .venv/bin/python tools/make_course.py DIR [--exchange EXCHANGE] [--course-id rotlab] [--no-generate]
    make course DIR=...                      # the same, with the project's .venv

Creates in DIR:

* ``source/<NN_name>/<NN_name>.ipynb``: one assignment per lecture notebook,
  copied from ``solutions/`` (the single source; hidden tests included);
* ``nbgrader_config.py``: the course id, the absolute course root, an
  exchange directory of your choice (default ``DIR/exchange``, created here;
  nbgrader's default ``/usr/local/share/nbgrader/exchange`` needs root), an execution
  timeout, and rotlab's three preprocessors (``rotlab.grading``): no false
  "checksum has changed" warnings for untouched check cells, and notebooks
  whose code tampers with the library or the test cells flagged for manual
  grading, and the learners' feedback without the hidden tests;
* ``release/<NN_name>/``: the student versions (``nbgrader generate_assignment``),
  unless ``--no-generate``.

Run again with the same DIR to refresh ``source/`` and the release after a
change to ``solutions/`` (the gradebook and submissions are kept).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"

CONFIG = '''\
# nbgrader configuration of a rotlab course, written by rotlab's tools/make_course.py.
# Run every nbgrader command from this folder (elsewhere nbgrader only warns and grades nothing).
import os

from nbconvert.preprocessors import ClearMetadataPreprocessor, CSSHTMLHeaderPreprocessor
from nbgrader.preprocessors import (AssignLatePenalties, CheckCellMetadata, ClearOutput, DeduplicateIds, Execute,
                                    GetGrades, IgnorePattern, LimitOutput, OverwriteKernelspec, SaveAutoGrades)

c = get_config()  # noqa: F821 (nbgrader provides it)
c.CourseDirectory.course_id = {course_id!r}
c.CourseDirectory.root = {root!r}
# release_assignment, fetch_assignment, submit and collect go through this folder: every learner
# and the instructor must be able to write to it (nbgrader's default /usr/local/share/nbgrader/exchange needs root).
c.Exchange.root = {exchange!r}
c.Execute.timeout = 300

# Grading relies on the hidden tests, never on rotlab's strict feedback mode.
os.environ.pop("ROTLAB_STRICT_CHECKS", None)

# rotlab.grading.OverwriteCells: no "checksum has changed" warning for an untouched check cell (nbgrader #1961).
c.Autograde.sanitize_preprocessors = [ClearOutput, DeduplicateIds, OverwriteKernelspec,
                                      "rotlab.grading.OverwriteCells", CheckCellMetadata]
# rotlab.grading.FlagTampering: a notebook that rebinds rotlab/numpy/builtins, edits sys.modules, edits a
# locked cell or deletes a check cell gets 0 automatic points and "needs manual grade", with the reasons.
c.Autograde.autograde_preprocessors = [Execute, IgnorePattern, ClearMetadataPreprocessor, LimitOutput,
                                       SaveAutoGrades, "rotlab.grading.FlagTampering", AssignLatePenalties,
                                       CheckCellMetadata]
# rotlab.grading.FeedbackForLearners: the learners' feedback (generate_feedback) shows their explanation and the
# [graded] reason, never the hidden tests (their inputs and expected values); the formgrader still shows them.
c.GenerateFeedback.preprocessors = [GetGrades, "rotlab.grading.FeedbackForLearners", CSSHTMLHeaderPreprocessor]
'''


def assignments() -> list:
    """One assignment per lecture notebook: the notebook's stem (``04_euler_angles``)."""
    return [p.stem for p in sorted(SOLUTIONS.glob("*.ipynb"))]


def write_course(course: Path, exchange: Path, course_id: str = "rotlab") -> None:
    course.mkdir(parents=True, exist_ok=True)
    exchange.mkdir(parents=True, exist_ok=True)
    try:
        exchange.chmod(0o777)  # learners write their submissions into it
    except PermissionError:
        pass
    for name in assignments():
        dest = course / "source" / name
        dest.mkdir(parents=True, exist_ok=True)
        shutil.copy(SOLUTIONS / f"{name}.ipynb", dest / f"{name}.ipynb")
    (course / "nbgrader_config.py").write_text(
        CONFIG.format(course_id=course_id, root=str(course), exchange=str(exchange)), encoding="utf-8")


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
    parser.add_argument("--exchange", type=Path, help="the exchange directory (default: DIR/exchange)")
    parser.add_argument("--course-id", default="rotlab")
    parser.add_argument("--no-generate", action="store_true", help="do not run nbgrader generate_assignment")
    args = parser.parse_args(argv)
    course = args.dir.expanduser().resolve()
    exchange = (args.exchange or course / "exchange").expanduser().resolve()
    try:
        exchange.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        print(f"make_course: cannot create the exchange directory {exchange} ({e.strerror}). Create it once as an "
              f"administrator (sudo mkdir -m 777 {exchange}) or choose another one with --exchange (make course "
              "EXCHANGE=...).", file=sys.stderr)
        return 2
    write_course(course, exchange, args.course_id)
    print(f"course folder: {course}\nexchange:      {exchange}\nassignments:   {', '.join(assignments())}")
    if not args.no_generate:
        nbgrader(["generate_assignment", "*", "--force"], course)
        print(f"student versions in {course / 'release'}")
    print("next: cd", course, "&& nbgrader release_assignment 01_keyframing   (README, 'For instructors')")
    return 0


if __name__ == "__main__":
    sys.exit(main())
