r"""After autograde: what did not grade cleanly, what the class got wrong, and grading a class on every core.

``python -m rotlab.grading report [COURSE_DIR]``
    One line per assignment and student: the score and every submission that
    did not grade cleanly ("autograde failed", with "time limit" where the
    grader killed a notebook's kernel, or the reason the last autograde run
    did not grade it; "needs manual grade", with the reasons; "near time
    limit", a notebook that took most of its time limit). Exits 1 when there
    is anything to look at.

``python -m rotlab.grading mistakes [COURSE_DIR] [--png FILE] [--csv FILE]``
    Per exercise, how many students made each named mistake (degrees for
    radians, a transposed matrix, intrinsic for extrinsic, q for -q and the
    long way round, ...), read from the grader's verdicts: a table, and a bar
    chart to put on a slide.

``python -m rotlab.grading validate-config [--into DIR]``
    The ``nbgrader_config.py`` lines that make a learner's ``nbgrader validate``
    (and the Validate button) decide with the course's grader
    (:mod:`rotlab.grading.learners`).

``python -m rotlab.grading autograde ASSIGNMENT [COURSE_DIR] --jobs N [--force] [--db-timeout S]``
    ``nbgrader autograde`` for the whole class in N processes at once
    (:mod:`rotlab.grading.runs`): every submission the run did not grade is
    named with the reason, one stopped by a locked gradebook is tried once
    more, and the command exits 1 if any is left. Then the report, which
    reads the run's record: a score left from an earlier run is not "ok".
"""

from __future__ import annotations

import csv
import json
import os
import re
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path

from .learners import validate_config, write_validate_config
from .runs import RESULTS_DIR, last_run
from .runs import autograde as run_autograde

__all__ = ["report", "mistakes", "mistake_of", "MISTAKES", "autograde"]


#: Named mistakes, first match wins: (name, pattern on the feedback message). The checks word each
#: diagnosis alike across exercises, so a pattern names one misconception wherever it is made.
MISTAKES = (
    ("kept the head angle you were given", r"the (?:triple|head angle) you were given"),
    ("library stand-in", r"does not count until your own code|stops the check from seeing"),
    # before the units: these messages name degrees too ("give at least one decimal in degrees")
    ("typed too coarsely", r"too coarse for this check|give at least (?:one|\d+) decimals?"),
    ("off by more than rounding explains", r"more than (?:rounding|computing error)"),
    ("degrees for radians (or back)", r"as degrees; the angle is in radians|radians, not \d+ degrees|in degrees, not radians|"
                                      r"degrees=True|deg2rad|in radians|in degrees"),
    ("intrinsic for extrinsic", r"intrinsic and extrinsic|upper.case|lower.case|rotating axes|fixed axes"),
    ("transposed matrix (the inverse)", r"transpose|inverse rotation|the inverse"),
    ("q for -q / the long way round", r"long way|short way|shortest|-q\b|q and -q|dot product .* negative"),
    ("multiplication order", r"opposite order|p q instead of q p|order of|applied first|commutative"),
    ("a sign slip", r"sign"),
    ("not normalised", r"unit quaternion|normali[sz]|norm is|unit length|unit vector"),
    ("close, but not to 1e-6 (a rounded result?)", r"return (?:it|them) unrounded"),
    ("wrong shape or type", r"should be|shape|wants a value|wants your function"),
    ("the function raised", r"your function raised"),
)
NOT_ATTEMPTED_NAME = "not attempted"
LOCKED_TEXT = "database is locked"
OTHER = "other"


def mistake_of(status: str, message: str) -> str | None:
    """The named mistake of a verdict (None when it passed).

    >>> mistake_of("wrong", "For angle = 0.3: your matrix is the transpose of the expected one, i.e. the inverse rotation")
    'transposed matrix (the inverse)'
    >>> mistake_of("not attempted", "Replace the ... by your answer")
    'not attempted'
    >>> mistake_of("wrong", "Your h = 30.01 is, within rounding, the head angle you were given (30): find a triple "
    ...            "with a clearly different h.")
    'kept the head angle you were given'
    >>> mistake_of("wrong", "33 (number 1 of 3) is typed as a whole number, too coarse for this check: give at least 2 decimals.")
    'typed too coarsely'
    >>> mistake_of("correct", "Your Rz matches eq. 5")
    """
    if status == "correct":
        return None
    if status == "not attempted":
        return NOT_ATTEMPTED_NAME
    for name, pattern in MISTAKES:
        if re.search(pattern, message, flags=re.IGNORECASE):
            return name
    return OTHER


def _results(root: Path, with_paths=False):
    """(assignment, student, notebook, record[, path]) of every grader results file."""
    base = root / RESULTS_DIR
    for path in sorted(base.glob("*/*/*.json")):
        try:
            record = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        if path.parent.parent.name == "logs":
            continue
        yield (path.parent.parent.name, path.parent.name, path.stem, record) + ((path,) if with_paths else ())


#: A notebook that took more than this share of its time limit is marked: on a slower or busier machine the
#: grader would have killed it.
NEAR_TIME_LIMIT = 0.75


def _when(t: float) -> str:
    return time.strftime("%Y-%m-%d %H:%M", time.localtime(t))


def _edited_metadata(root: Path, gb, assignment: str, student: str, notebook: str) -> str | None:
    """Why nbgrader stops on this submission with "Inconsistent checksums" (None: it would not).

    nbgrader's OverwriteCells puts each locked cell's source back and checks the checksum, which also covers the
    cell's nbgrader metadata: a check cell whose metadata the learner edited cannot be restored, and nbgrader
    drops the whole notebook.
    """
    import copy

    import nbformat
    from nbgrader import utils
    from nbgrader.api import MissingEntry

    path = root / "submitted" / student / assignment / f"{notebook}.ipynb"
    try:
        nb = nbformat.read(str(path), as_version=4)
    except Exception:  # noqa: BLE001 - unreadable: nbgrader says why in its log
        return None
    for cell in nb.cells:
        meta = cell.get("metadata", {}).get("nbgrader", {}) or {}
        gid = meta.get("grade_id")
        if gid is None:
            continue
        try:
            source = gb.find_source_cell(gid, notebook, assignment)
        except MissingEntry:
            continue
        if not source.locked:
            continue
        cell = copy.deepcopy(cell)
        cell.source = source.source
        cell.metadata.nbgrader["locked"] = True
        cell.metadata.nbgrader["checksum"] = source.checksum
        if utils.is_grade(cell):
            try:
                cell.metadata.nbgrader["points"] = float(gb.find_graded_cell(gid, notebook, assignment).max_score)
            except MissingEntry:
                pass
        if utils.compute_checksum(cell) != source.checksum:
            return (f"{notebook}: the nbgrader metadata of the locked cell {gid} was edited, so nbgrader stopped "
                    f"('Inconsistent checksums for cell {gid}') and wrote no autograded notebook")
    return None


def report(course_dir=".", out=None) -> list:
    """Rows (assignment, student, score, max_score, status, details) for every submission; print them.

    ``status`` is ``"ok"``, ``"autograde failed"``, ``"needs manual grade"``, ``"near time limit"`` or
    ``"not autograded"``. With the record of the last ``python -m rotlab.grading autograde`` (:mod:`.runs`),
    a submission that run did not grade is "autograde failed" with the run's reason, whatever score the
    gradebook keeps from before, and a result older than the run says so.
    """
    from nbgrader.api import Gradebook, MissingEntry

    out = sys.stdout if out is None else out
    root = Path(course_dir).resolve()
    records = {(a, s, n): (r, p) for a, s, n, r, p in _results(root, with_paths=True)}
    run = last_run(root) or {}
    in_run = {(e["assignment"], e["student"]): e for e in run.get("submissions", [])}
    # rotlab.grading.sandbox: graded with c.GradeOutsideKernel.sandbox = "off" (the learner's code had the grader's rights)
    unsandboxed = {(a, s) for (a, s, n), (r, _) in records.items() if r.get("sandbox") == "off"}
    rows = []
    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        for assignment in sorted(gb.assignments, key=lambda a: a.name):
            expected = sorted(nb.name for nb in assignment.notebooks)
            students = sorted({p.parent.name for p in (root / "submitted").glob(f"*/{assignment.name}") if p.is_dir()})
            for student in students:
                submitted = sorted(p.stem for p in (root / "submitted" / student / assignment.name).glob("*.ipynb"))
                graded_dir = root / "autograded" / student / assignment.name
                details = []
                entry = in_run.get((assignment.name, student))
                if entry is not None and entry.get("outcome") == "failed":
                    details.append(f"not graded by the last autograde ({_when(run['started'])}): {entry.get('reason')}"
                                   + (" (tried twice)" if entry.get("retried") else ""))
                try:
                    sub = gb.find_submission(assignment.name, student)
                except MissingEntry:
                    rows.append((assignment.name, student, None, None,
                                 "autograde failed" if details else "not autograded",
                                 " | ".join(details) or "run nbgrader autograde"))
                    continue
                if details:
                    details.append("the score shown is from an earlier run")
                elif run and (entry is None or entry.get("outcome") == "skipped"):
                    times = [p.stat().st_mtime for (a, s, n), (_, p) in records.items()
                             if a == assignment.name and s == student]
                    if times and max(times) < run.get("started", 0):
                        details.append(f"graded before the last autograde ({_when(max(times))})")
                failed = [n for n in submitted if n in expected and not (graded_dir / f"{n}.ipynb").exists()]
                slow = []
                for n in submitted:
                    record = records.get((assignment.name, student, n), ({}, None))[0]
                    limit, seconds = record.get("limit"), record.get("seconds")
                    if n not in failed and limit and seconds is not None and seconds >= NEAR_TIME_LIMIT * limit:
                        slow.append(f"{n}: took {seconds:.0f} s of its {limit} s time limit (a slower or busier "
                                    "machine would have killed its kernel; look for slow code)")
                if failed:
                    for n in failed:
                        record = records.get((assignment.name, student, n), ({}, None))[0]
                        if record.get("status") == "time limit":
                            details.append(f"{n}: time limit ({record.get('limit')} s): the grader killed its kernel; "
                                           "look for an endless loop or a hang")
                        elif entry is None or entry.get("outcome") != "failed":
                            details.append(_edited_metadata(root, gb, assignment.name, student, n)
                                           or f"no autograded notebook for {n} (nbgrader's autograde log says why; "
                                              "`python -m rotlab.grading autograde` keeps the reason for this report)")
                    status = "autograde failed"
                elif details and details[0].startswith("not graded"):
                    status = "autograde failed"
                elif sub.needs_manual_grade:
                    status = "needs manual grade"
                elif slow:
                    status = "near time limit"
                else:
                    status = "ok"
                details += slow
                if sub.needs_manual_grade:
                    for nb in sub.notebooks:
                        flagged = sorted(g.name for g in nb.grades if g.needs_manual_grade)
                        if not flagged:
                            continue
                        why = []
                        path = graded_dir / f"{nb.name}.ipynb"
                        if path.exists():
                            why = json.loads(path.read_text(encoding="utf-8")).get("metadata", {}).get("rotlab_integrity", [])
                        details.append(f"{nb.name}: " + ("; ".join(why) if why else "cells " + ", ".join(flagged)))
                if (assignment.name, student) in unsandboxed:
                    details.append("not sandboxed: graded with c.GradeOutsideKernel.sandbox = 'off', the learner's "
                                   "code ran with the grader's rights")
                rows.append((assignment.name, student, sub.score, sub.max_score, status, " | ".join(details)))
    for a, s, score, max_score, status, details in rows:
        points = "" if score is None else f"{score:g}/{max_score:g}"
        print(f"{a}\t{s}\t{points}\t{status}" + (f"\t{details}" if details else ""), file=out)
    return rows


def mistakes(course_dir=".", out=None, png=None, csv_path=None) -> dict:
    """{exercise: Counter(mistake -> number of students)} from the grader's verdicts; print a table, draw a chart.

    A student counts once per exercise and mistake, however many check cells of that exercise show it
    (euler-80 has two); "of" is the number of students graded on the exercise.
    """
    out = sys.stdout if out is None else out
    root = Path(course_dir).resolve()
    who: dict = defaultdict(lambda: defaultdict(set))
    students: dict = defaultdict(set)
    for assignment, student, notebook, record in _results(root):
        for gid, cell in (record.get("cells") or {}).items():
            exercise = cell.get("exercise", gid)
            students[exercise].add(student)
            status = cell.get("status", "")
            if status == "correct" and cell.get("graded"):
                status = "wrong"
            name = mistake_of(status, cell.get("message", "") + " " + cell.get("graded", ""))
            if name is not None:
                who[exercise][name].add(student)
    counts = {ex: Counter({name: len(s) for name, s in names.items()}) for ex, names in who.items()}
    rows = [(ex, name, n, len(students[ex])) for ex in sorted(counts) for name, n in counts[ex].most_common()]
    print("exercise\tmistake\tstudents\tof", file=out)
    for ex, name, n, total in rows:
        print(f"{ex}\t{name}\t{n}\t{total}", file=out)
    if csv_path:
        with open(csv_path, "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(["exercise", "mistake", "students", "of"])
            w.writerows(rows)
    if png:
        _chart([r for r in rows if r[1] != NOT_ATTEMPTED_NAME], png)
    return counts


def _chart(rows, path, top=15) -> list:
    """Draw the bar chart of ``rows`` into ``path``; its x ticks (whole numbers of students)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    rows = sorted(rows, key=lambda r: -r[2])[:top][::-1]
    fig, ax = plt.subplots(figsize=(9, 0.45 * max(len(rows), 1) + 1.4), dpi=120)
    labels = [f"{ex}: {name}" for ex, name, _, _ in rows]
    ax.barh(range(len(rows)), [r[2] for r in rows], color="#1565c0")
    ax.set_yticks(range(len(rows)), labels)
    for i, (_, _, n, total) in enumerate(rows):
        ax.text(n, i, f" {n} of {total}", va="center")
    ax.set_xlabel("students who made the mistake")
    ax.set_title("What the class got wrong (rotlab's named mistakes)")
    ax.set_xlim(0, max([r[2] for r in rows] + [1]) * 1.25)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))  # a number of students
    fig.tight_layout()
    fig.savefig(path)
    ticks = [float(t) for t in ax.get_xticks()]
    plt.close(fig)
    return ticks


def autograde(assignment: str, course_dir=".", jobs: int = 1, force=False, extra=(), db_timeout: float = 120) -> int:
    """Autograde every student's submission of ``assignment`` ("*": all) in ``jobs`` nbgrader processes at once
    (:func:`rotlab.grading.runs.autograde`): 0 when every submission was graded, else 1 after naming them."""
    return run_autograde(assignment, course_dir, jobs, force, extra, db_timeout)


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m rotlab.grading", description="rotlab's nbgrader helpers")
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("report", help="list every submission and those that did not grade cleanly")
    rep.add_argument("course_dir", nargs="?", default=".", help="the course folder (with gradebook.db)")
    mis = sub.add_parser("mistakes", help="per exercise, how many students made each named mistake")
    mis.add_argument("course_dir", nargs="?", default=".")
    mis.add_argument("--png", help="write a bar chart to this PNG file")
    mis.add_argument("--csv", help="write the table to this CSV file")
    ag = sub.add_parser("autograde", help="nbgrader autograde on every core, then the report")
    ag.add_argument("assignment", help='an assignment name, or "*" for all')
    ag.add_argument("course_dir", nargs="?", default=".")
    ag.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="nbgrader processes at once (default: cores)")
    ag.add_argument("--force", action="store_true", help="grade again what was graded")
    ag.add_argument("--db-timeout", type=float, default=120,
                    help="seconds nbgrader waits for the gradebook's lock before it fails (default 120)")
    vc = sub.add_parser("validate-config", help="the nbgrader_config.py lines for a learner's nbgrader validate")
    vc.add_argument("--into", help="append them to this folder's nbgrader_config.py (e.g. ~/.jupyter) instead of printing")
    args = parser.parse_args(argv)
    if args.command == "validate-config":
        if args.into:
            print(f"nbgrader validate now uses rotlab's grader: {write_validate_config(args.into)}")
        else:
            sys.stdout.write(validate_config())
        return 0
    if args.command == "mistakes":
        mistakes(args.course_dir, png=args.png, csv_path=args.csv)
        return 0
    status = 0
    if args.command == "autograde":
        status = autograde(args.assignment, args.course_dir, args.jobs, args.force, db_timeout=args.db_timeout)
    try:
        rows = report(args.course_dir)
    except Exception as exc:  # noqa: BLE001 - sqlalchemy's OperationalError (a locked gradebook), say
        if LOCKED_TEXT not in str(exc):
            raise
        print(f"report: the gradebook is locked by another program ({LOCKED_TEXT}); run the report again later",
              file=sys.stderr)
        return 1
    return 1 if status or any(r[4] != "ok" for r in rows) else 0
