r"""Autograde a class in several nbgrader processes at once, and keep a true record of the run.

``python -m rotlab.grading autograde ASSIGNMENT [COURSE_DIR] --jobs N [--force]`` (:func:`autograde`)
starts N ``nbgrader autograde`` processes, each on its own share of the students
(nbgrader's ``student_id_exclude``), all writing to the one gradebook (SQLite, which
waits ``--db-timeout`` seconds for a lock instead of failing at once). Then, for every
(assignment, student) of the run, it looks at what the run left behind, not at what
nbgrader meant to do:

* graded: every notebook of the submission has an autograded copy written by this run;
* skipped: graded before, and the run was without ``--force`` (nbgrader keeps it);
* failed: anything else, with the reason read from that process's log (the error
  nbgrader logged for that submission, the grader's "time limit" record, or what
  stopped the whole process before it got there, such as ``database is locked``).

A submission left ungraded because the gradebook was locked (another program held
it longer than nbgrader waits) is graded again once, after the other processes have
ended. Every submission still not graded is named, and the command exits 1.

The run is recorded in ``rotlab-grading/last-run.json`` beside the gradebook, which
``python -m rotlab.grading report`` reads: a score left from an earlier run is then
not shown as "ok".
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

__all__ = ["autograde", "last_run", "RESULTS_DIR", "RUN_FILE", "LOCKED"]

#: The grader's results beside the gradebook: ``<assignment>/<student>/<notebook>.json`` (rotlab.grading.preprocessors),
#: the run record and the run's nbgrader logs.
RESULTS_DIR = "rotlab-grading"
#: The run record, in RESULTS_DIR.
RUN_FILE = "last-run.json"
#: What SQLite says when it waited for a lock and gave up.
LOCKED = "database is locked"

_EXCEPTION_LINE = re.compile(r"^(?:[A-Za-z_][\w.]*\.)?([A-Za-z_]\w*(?:Error|Exception|Exit|Limit|Interrupt)): ?(.*)$")
_LOG_RECORD = re.compile(r"^\[\w+ \| \w+\]")


def last_run(root) -> dict | None:
    """The record of the last ``python -m rotlab.grading autograde`` in this course (None if there is none)."""
    path = Path(root) / RESULTS_DIR / RUN_FILE
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def _pairs(root: Path, assignment: str) -> list:
    """(assignment, student) of every submission the run is asked to grade."""
    pattern = "*" if assignment == "*" else assignment
    return sorted((p.name, p.parent.name) for p in (root / "submitted").glob(f"*/{pattern}") if p.is_dir())


def _notebooks(root: Path, assignment: str, student: str) -> list:
    """The submitted notebooks nbgrader grades: those with a source notebook of the same name."""
    source = {p.stem for p in (root / "source" / assignment).glob("*.ipynb")}
    return sorted(p.stem for p in (root / "submitted" / student / assignment).glob("*.ipynb") if p.stem in source)


def _graded_since(root: Path, assignment: str, student: str, since: float) -> bool:
    names = _notebooks(root, assignment, student)
    graded = root / "autograded" / student / assignment
    return bool(names) and all((graded / f"{n}.ipynb").exists() and (graded / f"{n}.ipynb").stat().st_mtime >= since
                               for n in names)


def _exception(text: str) -> str | None:
    """The last "SomeError: message" line of a traceback (the error's class without its module)."""
    found = None
    for line in text.splitlines():
        m = _EXCEPTION_LINE.match(line.strip())
        if m and not line.startswith("["):
            found = f"{m.group(1)}: {m.group(2)}".strip()
    return found


def _block(log: str, start: int) -> str:
    """The log from ``start`` to the next log record that is not the traceback of this one."""
    lines, out = log[start:].splitlines()[1:], []
    for line in lines:
        if _LOG_RECORD.match(line) and "Traceback (most recent call last)" not in line:
            break
        out.append(line)
    return "\n".join(out)


def _submission_reason(log: str, assignment: str, student: str) -> str | None:
    """Why nbgrader's log says this submission failed (None: the log names no error for it)."""
    where = re.escape(f"submitted{os.sep}{student}{os.sep}{assignment}")
    m = None
    for m in re.finditer(rf"There was an error processing assignment: \S*{where}\s*$", log, flags=re.M):
        pass
    if m is not None:
        block = _block(log, m.start())
        if LOCKED in block:
            return LOCKED
        return _exception(block) or "nbgrader logged an error for it (see its log)"
    if re.search(rf"While processing assignment \S*{where}, the kernel became unresponsive", log):
        return "the kernel became unresponsive and nbgrader could not interrupt it"
    return None


def _process_reason(log: str, code: int) -> str:
    """What stopped an nbgrader process (for the submissions it never got to)."""
    if LOCKED in log:
        return LOCKED
    return _exception(log) or f"nbgrader exited {code}"


def _time_limit(root: Path, assignment: str, student: str, since: float) -> str | None:
    for n in _notebooks(root, assignment, student):
        path = root / RESULTS_DIR / assignment / student / f"{n}.json"
        try:
            if path.stat().st_mtime < since:
                continue
            record = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        if record.get("status") == "time limit":
            return f"{n}: time limit ({record.get('limit')} s): the grader killed its kernel"
    return None


def _start(root: Path, assignment: str, share: list, everyone: list, force: bool, extra, db_timeout: float,
           log_path: Path):
    bin_dir = Path(sys.executable).parent
    env = dict(os.environ)
    env["PATH"] = f"{bin_dir}{os.pathsep}{env.get('PATH', '')}"  # nbgrader shells out to `alembic`
    db = f"sqlite:///{root / 'gradebook.db'}?timeout={db_timeout:g}"
    cmd = [str(bin_dir / "nbgrader"), "autograde", assignment, f"--CourseDirectory.db_url={db}"]
    others = [s for s in everyone if s not in share]
    if others:
        cmd.append("--CourseDirectory.student_id_exclude=" + ",".join(others))
    if force:
        cmd.append("--force")
    cmd += list(extra)
    log_path.parent.mkdir(parents=True, exist_ok=True)
    log = open(log_path, "w+", encoding="utf-8")  # a file, not a pipe: nothing blocks while we wait
    proc = subprocess.Popen(cmd, cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT, text=True)
    proc.log, proc.share, proc.assignment, proc.log_path = log, share, assignment, log_path
    return proc


def _wait(proc) -> str:
    proc.wait()
    proc.log.seek(0)
    text = proc.log.read()
    proc.log.close()
    return text


def _round(root, commands, everyone, force, extra, db_timeout, since, outcomes, tried, out) -> list:
    """Run the commands ((assignment, students) each) at once; record each submission's outcome. The locked ones."""
    first = len(list((root / RESULTS_DIR / "logs").glob("autograde-*.log")))  # the retry's come after the first round's
    procs = [_start(root, a, share, everyone, force, extra, db_timeout,
                    root / RESULTS_DIR / "logs" / f"autograde-{first + i + 1}.log") for i, (a, share) in enumerate(commands)]
    locked = []
    for proc in procs:
        log = _wait(proc)
        pairs = [(a, s) for a, s in outcomes if s in proc.share and (proc.assignment == "*" or a == proc.assignment)]
        for a, s in pairs:
            if _graded_since(root, a, s, since):
                outcomes[(a, s)] = {"outcome": "graded", **({"retried": True} if (a, s) in tried else {})}
                continue
            if outcomes[(a, s)].get("outcome") == "skipped":
                continue
            reason = _time_limit(root, a, s, since) or _submission_reason(log, a, s)
            if reason is None and proc.returncode != 0:
                reason = _process_reason(log, proc.returncode)
                if reason != LOCKED:
                    reason = f"nbgrader stopped before it graded this submission ({reason})"
            if reason is None:
                reason = "nbgrader wrote no autograded notebook for it (see its log)"
            if reason == LOCKED:
                locked.append((a, s))
                reason = (f"the gradebook was locked by another program for longer than nbgrader waits "
                          f"({db_timeout:g} s): {LOCKED}")
            outcomes[(a, s)] = {"outcome": "failed", "reason": reason, "retried": (a, s) in tried}
        if proc.returncode != 0:
            print(f"autograde: nbgrader exited {proc.returncode} ({_process_reason(log, proc.returncode)}); "
                  f"its log: {proc.log_path}", file=out, flush=True)
    return locked


def autograde(assignment: str, course_dir=".", jobs: int = 1, force=False, extra=(), db_timeout: float = 120,
              out=None) -> int:
    """Autograde every submission of ``assignment`` ("*": all) in ``jobs`` nbgrader processes at once.

    Returns 0 when every submission was graded (or, without ``force``, kept from before), else 1, after
    naming each one that was not and why. A submission stopped by a locked gradebook is tried once more.
    """
    out = sys.stdout if out is None else out
    root = Path(course_dir).resolve()
    pairs = _pairs(root, assignment)
    students = sorted({s for _, s in pairs})
    outcomes = {}
    for a, s in pairs:
        before = (root / "autograded" / s / a).is_dir()
        outcomes[(a, s)] = {"outcome": "skipped"} if before and not force else {"outcome": "not run"}
    started = time.time()
    for old in (root / RESULTS_DIR / "logs").glob("autograde-*.log"):
        old.unlink()  # the logs are the last run's
    jobs = max(1, min(int(jobs), len(students) or 1))
    commands = [(assignment, students[i::jobs]) for i in range(jobs)]
    tried: set = set()
    locked = _round(root, commands, students, force, extra, db_timeout, started, outcomes, tried, out)
    if locked:
        names = ", ".join(f"{a}/{s}" for a, s in locked)
        print(f"autograde: the gradebook was locked ({LOCKED}) for {len(locked)} submission(s): {names}; "
              "retrying them once", file=out, flush=True)
        tried.update(locked)
        retry = {}
        for a, s in locked:
            retry.setdefault(a, []).append(s)
        _round(root, sorted(retry.items()), students, force, extra, db_timeout, started, outcomes, tried, out)
    failed = [(a, s, o) for (a, s), o in sorted(outcomes.items()) if o["outcome"] not in ("graded", "skipped")]
    record = {"assignment": assignment, "started": started, "finished": time.time(), "force": bool(force),
              "jobs": jobs, "db_timeout": db_timeout,
              "submissions": [{"assignment": a, "student": s, **o} for (a, s), o in sorted(outcomes.items())]}
    path = root / RESULTS_DIR / RUN_FILE
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(record, indent=1), encoding="utf-8")
    if failed:
        print(f"autograde: {len(failed)} of {len(pairs)} submission(s) NOT graded in this run:", file=out)
        for a, s, o in failed:
            again = " (tried twice)" if o.get("retried") else ""
            print(f"  {a}\t{s}\t{o.get('reason', 'not graded')}{again}", file=out)
        out.flush()
        return 1
    return 0
