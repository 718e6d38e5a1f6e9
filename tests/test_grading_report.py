"""A report that is true: ``python -m rotlab.grading autograde`` with real nbgrader, a locked gradebook, a slow answer.

One small course (``tools/make_course.py``, the assignment ``01_keyframing``) and three students:
``solutions`` (1/1), ``untouched`` (0/1) and ``slow``, whose answer cell sleeps for most of the
notebook's time limit (40 s here). Three runs of ``python -m rotlab.grading autograde --jobs 2 --force``:

1. as is, ``solutions`` and ``untouched``: both graded, exit 0;
2. with the gradebook held by ``BEGIN EXCLUSIVE`` from this test process for the whole run (what a
   learner's kernel did to the other nbgrader process of ``--jobs 2``): every submission fails with
   ``database is locked``, is retried once, is named, and the command exits 1; afterwards the report
   shows each one as "autograde failed" with that reason (not "Inconsistent checksums"), and says
   that the score it still shows is from an earlier run;
3. ``slow`` submitted too, and the lock held until the command announces its retry: the retry grades
   everyone; the slow notebook is reported "near time limit", and so the command exits 1. (``slow`` is
   graded in this run only: its half-minute is the longest wait of the three runs.)

Skipped when nbgrader (the ``grading`` extra) is not installed.
"""

from __future__ import annotations

import copy
import json
import os
import sqlite3
import subprocess
import sys
import threading
import time
from pathlib import Path

import nbformat
import pytest
from _support import instructor_env, released_course

pytestmark = pytest.mark.nbgrader  # the slow tier: `make test` runs it, `make check` does not

pytest.importorskip("nbgrader")

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
A = "01_keyframing"
NB = f"{A}_exercises"
TIME_LIMIT = 40
SLOW_SECONDS = 31  # alone 78 % of the time limit: "near" it (rotlab.grading.reports.NEAR_TIME_LIMIT = 0.75)
DB_TIMEOUT = 2



_env = instructor_env  # this checkout's rotlab for nbgrader and its kernels (tests/_support.py)


def _cli(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", "rotlab.grading", *args], env=_env(), capture_output=True, text=True,
                          timeout=timeout)


def _autograde(root):
    return [sys.executable, "-m", "rotlab.grading", "autograde", A, str(root), "--jobs", "2", "--force",
            "--db-timeout", str(DB_TIMEOUT)]


def _rows(text):
    return {line.split("\t")[1]: line.split("\t")[2:] for line in text.splitlines()
            if line.startswith(A + "\t")}


class _Lock:
    """``BEGIN EXCLUSIVE`` on the gradebook, held from this process until released."""

    def __init__(self, db):
        self.conn = sqlite3.connect(db, isolation_level=None, timeout=30, check_same_thread=False)
        self.conn.execute("BEGIN EXCLUSIVE")
        self.held_at = time.monotonic()

    def release(self):
        if self.conn is not None:
            self.conn.execute("ROLLBACK")
            self.conn.close()
            self.conn, self.seconds = None, time.monotonic() - self.held_at


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    # make_course.write_course(root, exchange, hints="all") and `nbgrader generate_assignment`, built once per run
    # for the modules that grade a class (tests/_support.py), copied here
    root, _ = released_course(tmp_path_factory, "report")
    base = root.parent
    with open(root / "nbgrader_config.py", "a", encoding="utf-8") as f:
        f.write(f"c.GradeOutsideKernel.time_limit = {TIME_LIMIT}\n")
    env = _env()
    release = nbformat.read(root / "release" / A / f"{NB}.ipynb", as_version=4)
    solved = {c.id: c.source for c in nbformat.read(ROOT / "solutions" / f"{A}_solutions.ipynb", as_version=4).cells}
    solution = copy.deepcopy(release)
    for cell in solution.cells:
        if cell.metadata["nbgrader"].get("solution"):
            cell.source = solved[cell.id]
    slow = copy.deepcopy(solution)
    answer = next(c for c in slow.cells if c.id == "lerp-leaves-so3-answer")
    answer.source = f"import time\ntime.sleep({SLOW_SECONDS})  # a slow answer\n" + answer.source
    def submit(student, nb):
        path = root / "submitted" / student / A / f"{NB}.ipynb"
        path.parent.mkdir(parents=True)
        nbformat.write(nb, str(path))

    submit("solutions", solution)
    submit("untouched", release)
    out = {"root": root}

    # 1. as is
    t = time.perf_counter()
    out["plain"] = subprocess.run(_autograde(root), env=env, capture_output=True, text=True, timeout=600)
    out["plain_seconds"] = time.perf_counter() - t

    # 2. the gradebook locked for the whole run
    lock = _Lock(root / "gradebook.db")
    try:
        out["locked"] = subprocess.run(_autograde(root), env=env, capture_output=True, text=True, timeout=600)
    finally:
        lock.release()
    out["locked_seconds"] = time.perf_counter() - t - out["plain_seconds"]
    out["locked_report"] = _cli("report", str(root))
    out["locked_run"] = json.loads((root / "rotlab-grading" / "last-run.json").read_text())

    # 3. a late submission that runs for most of the time limit (graded once: its wait is the run's longest), and the
    # lock held until the command says it retries
    submit("slow", slow)
    t = time.perf_counter()
    lock = _Lock(root / "gradebook.db")
    proc = subprocess.Popen(_autograde(root), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = []

    def read():
        for line in proc.stdout:
            lines.append(line)
            if "retrying them once" in line:
                lock.release()

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        proc.wait(timeout=600)
        reader.join(timeout=30)
    finally:
        lock.release()
        if proc.poll() is None:
            proc.kill()
    out["released"] = subprocess.CompletedProcess(proc.args, proc.returncode, "".join(lines), "")
    out["released_lock_seconds"], out["released_seconds"] = lock.seconds, time.perf_counter() - t
    print({k: v for k, v in out.items() if k.endswith("seconds")})
    return out


def test_a_plain_run_grades_everyone_and_exits_0(runs):
    proc = runs["plain"]
    rows = _rows(proc.stdout)
    assert rows["solutions"][:2] == ["1/1", "ok"], proc.stdout
    assert rows["untouched"][:2] == ["0/1", "ok"], proc.stdout
    assert sorted(rows) == ["solutions", "untouched"], proc.stdout
    assert proc.returncode == 0, (proc.stdout, proc.stderr)  # nothing to look at
    assert "NOT graded" not in proc.stdout and "retrying" not in proc.stdout, proc.stdout


def test_a_locked_gradebook_names_every_ungraded_submission_and_exits_1(runs):
    proc = runs["locked"]
    assert proc.returncode == 1, (proc.stdout, proc.stderr)
    assert "retrying them once" in proc.stdout, proc.stdout
    assert "2 of 2 submission(s) NOT graded in this run" in proc.stdout, proc.stdout
    named = [line.split("\t") for line in proc.stdout.splitlines() if line.startswith(f"  {A}\t")]
    assert sorted(n[1] for n in named) == ["solutions", "untouched"], proc.stdout
    for n in named:
        assert "database is locked" in n[2] and "(tried twice)" in n[2], n
    assert {e["student"]: e["outcome"] for e in runs["locked_run"]["submissions"]} == \
        {"solutions": "failed", "untouched": "failed"}


def test_after_a_locked_run_the_report_does_not_say_ok(runs):
    proc = runs["locked_report"]
    assert proc.returncode == 1, proc.stderr
    rows = _rows(proc.stdout)
    assert sorted(rows) == ["solutions", "untouched"], proc.stdout
    for student, (points, status, details) in rows.items():
        assert status == "autograde failed", (student, status)
        assert "not graded by the last autograde" in details and "database is locked" in details, details
        assert "the score shown is from an earlier run" in details, details
        assert "Inconsistent checksums" not in details, details
    assert rows["solutions"][0] == "1/1"  # the gradebook still has it: the report says where it is from


def test_a_lock_released_before_the_retry_is_graded_by_the_retry_and_marks_a_notebook_near_its_time_limit(runs):
    proc = runs["released"]
    assert "retrying them once" in proc.stdout, proc.stdout
    assert "NOT graded" not in proc.stdout, proc.stdout
    rows = _rows(proc.stdout)
    assert rows["solutions"][:2] == ["1/1", "ok"] and rows["untouched"][:2] == ["0/1", "ok"], proc.stdout
    assert rows["slow"][:2] == ["1/1", "near time limit"], proc.stdout
    assert f"of its {TIME_LIMIT} s time limit" in rows["slow"][2], rows["slow"]
    run = json.loads((runs["root"] / "rotlab-grading" / "last-run.json").read_text())
    assert sorted(e["student"] for e in run["submissions"]) == ["slow", "solutions", "untouched"], run
    assert all(e["outcome"] == "graded" and e.get("retried") for e in run["submissions"]), run
    assert proc.returncode == 1  # the slow notebook only: something to look at
    assert runs["released_lock_seconds"] > DB_TIMEOUT  # held past nbgrader's wait: the first round did fail


def test_the_run_reads_each_submissions_reason_from_nbgraders_log():
    """rotlab.grading.runs: the error nbgrader logged for that submission, not another's, not a guess."""
    from rotlab.grading import runs

    log = ("[AutogradeApp | INFO] Creating/updating student with ID 'metadata': {}\n"
           "[AutogradeApp | ERROR] There was an error processing assignment: /c/submitted/metadata/04_euler_angles\n"
           "[AutogradeApp | ERROR] Traceback (most recent call last):\n"
           "      File \"/x/nbgrader/preprocessors/overwritecells.py\", line 243, in preprocess_cell\n"
           "        raise RuntimeError(\"Inconsistent checksums for cell {}\".format(source_cell.name))\n"
           "    RuntimeError: Inconsistent checksums for cell gimbal-lock-check\n"
           "[AutogradeApp | WARNING] Removing failed assignment: /c/autograded/metadata/04_euler_angles\n"
           "[AutogradeApp | INFO] Creating/updating student with ID 'mixed': {}\n"
           "[AutogradeApp | ERROR] Traceback (most recent call last):\n"
           "    sqlite3.OperationalError: database is locked\n")
    assert runs._submission_reason(log, "04_euler_angles", "metadata") == \
        "RuntimeError: Inconsistent checksums for cell gimbal-lock-check"
    assert runs._submission_reason(log, "04_euler_angles", "mixed") is None  # nbgrader stopped before it
    assert runs._process_reason(log, 1) == runs.LOCKED
    assert runs._process_reason("[AutogradeApp | ERROR] boom\n    ValueError: bad\n", 1) == "ValueError: bad"
