r"""After autograde: what did not grade cleanly, what the class got wrong, and grading a class on every core.

``python -m rotlab.grading report [COURSE_DIR]``
    One line per assignment and student: the score and every submission that
    did not grade cleanly ("autograde failed", with "time limit" where the
    grader killed a notebook's kernel; "needs manual grade", with the reasons).
    Exits 1 when there is anything to look at.

``python -m rotlab.grading mistakes [COURSE_DIR] [--png FILE] [--csv FILE]``
    Per exercise, how many students made each named mistake (degrees for
    radians, a transposed matrix, intrinsic for extrinsic, q for -q and the
    long way round, ...), read from the grader's verdicts: a table, and a bar
    chart to put on a slide.

``python -m rotlab.grading autograde ASSIGNMENT [COURSE_DIR] --jobs N [--force]``
    ``nbgrader autograde`` for the whole class in N processes at once, each on
    its own share of the students (nbgrader's ``student_id_exclude``), all
    writing to the one gradebook (SQLite, with a long busy timeout, so that
    writes wait for each other instead of failing). Then the report.
"""

from __future__ import annotations

import csv
import json
import os
import re
import subprocess
import sys
from collections import Counter, defaultdict
from pathlib import Path

__all__ = ["report", "mistakes", "mistake_of", "MISTAKES", "autograde"]

RESULTS_DIR = "rotlab-grading"

#: Named mistakes, first match wins: (name, pattern on the feedback message). The checks word each
#: diagnosis alike across exercises, so a pattern names one misconception wherever it is made.
MISTAKES = (
    ("library stand-in", r"does not count until your own code|stops the check from seeing"),
    ("degrees for radians (or back)", r"as degrees; the angle is in radians|radians, not \d+ degrees|in degrees, not radians|"
                                      r"degrees=True|deg2rad|in radians|in degrees"),
    ("intrinsic for extrinsic", r"intrinsic and extrinsic|upper.case|lower.case|rotating axes|fixed axes"),
    ("transposed matrix (the inverse)", r"transpose|inverse rotation|the inverse"),
    ("q for -q / the long way round", r"long way|short way|shortest|-q\b|q and -q|dot product .* negative"),
    ("multiplication order", r"opposite order|p q instead of q p|order of|applied first|commutative"),
    ("a sign slip", r"sign"),
    ("not normalised", r"unit quaternion|normali[sz]|norm is|unit length|unit vector"),
    ("rounded too coarsely", r"decimals|rounding|rounded"),
    ("wrong shape or type", r"should be|shape|wants a value|wants your function"),
    ("the function raised", r"your function raised"),
)
NOT_ATTEMPTED_NAME = "not attempted"
OTHER = "other"


def mistake_of(status: str, message: str) -> str | None:
    """The named mistake of a verdict (None when it passed).

    >>> mistake_of("wrong", "For angle = 0.3: your matrix is the transpose of the expected one, i.e. the inverse rotation")
    'transposed matrix (the inverse)'
    >>> mistake_of("not attempted", "Replace the ... by your answer")
    'not attempted'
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


def _results(root: Path):
    """(assignment, student, notebook, record) of every grader results file."""
    base = root / RESULTS_DIR
    for path in sorted(base.glob("*/*/*.json")):
        try:
            record = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        yield path.parent.parent.name, path.parent.name, path.stem, record


def report(course_dir=".", out=None) -> list:
    """Rows (assignment, student, score, max_score, status, details) for every submission; print them.

    ``status`` is ``"ok"``, ``"autograde failed"``, ``"needs manual grade"`` or ``"not autograded"``.
    """
    from nbgrader.api import Gradebook, MissingEntry

    out = sys.stdout if out is None else out
    root = Path(course_dir).resolve()
    records = list(_results(root))
    limits = {(a, s, n): r for a, s, n, r in records if r.get("status") == "time limit"}
    # rotlab.grading.sandbox: graded with c.GradeOutsideKernel.sandbox = "off" (the learner's code had the grader's rights)
    unsandboxed = {(a, s) for a, s, n, r in records if r.get("sandbox") == "off"}
    rows = []
    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        for assignment in sorted(gb.assignments, key=lambda a: a.name):
            expected = sorted(nb.name for nb in assignment.notebooks)
            students = sorted({p.parent.name for p in (root / "submitted").glob(f"*/{assignment.name}") if p.is_dir()})
            for student in students:
                submitted = sorted(p.stem for p in (root / "submitted" / student / assignment.name).glob("*.ipynb"))
                graded_dir = root / "autograded" / student / assignment.name
                details = []
                try:
                    sub = gb.find_submission(assignment.name, student)
                except MissingEntry:
                    rows.append((assignment.name, student, None, None, "not autograded", "run nbgrader autograde"))
                    continue
                failed = [n for n in submitted if n in expected and not (graded_dir / f"{n}.ipynb").exists()]
                if failed:
                    for n in failed:
                        limit = limits.get((assignment.name, student, n))
                        if limit is not None:
                            details.append(f"{n}: time limit ({limit.get('limit')} s): the grader killed its kernel; "
                                           "look for an endless loop or a hang")
                        else:
                            details.append(f"no autograded notebook for {n} (see the autograde log, e.g. "
                                           "'Inconsistent checksums': a check cell's metadata was edited)")
                    status = "autograde failed"
                elif sub.needs_manual_grade:
                    status = "needs manual grade"
                else:
                    status = "ok"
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
    """{exercise: Counter(mistake -> number of students)} from the grader's verdicts; print a table, draw a chart."""
    out = sys.stdout if out is None else out
    root = Path(course_dir).resolve()
    counts: dict = defaultdict(Counter)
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
                counts[exercise][name] += 1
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
    return dict(counts)


def _chart(rows, path, top=15) -> None:
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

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
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def autograde(assignment: str, course_dir=".", jobs: int = 1, force=False, extra=()) -> int:
    """Autograde every student's submission of ``assignment`` ("*": all) in ``jobs`` nbgrader processes at once."""
    root = Path(course_dir).resolve()
    pattern = "*" if assignment == "*" else assignment
    students = sorted({p.parent.name for p in (root / "submitted").glob(f"*/{pattern}") if p.is_dir()})
    jobs = max(1, min(int(jobs), len(students) or 1))
    shares = [students[i::jobs] for i in range(jobs)]
    bin_dir = Path(sys.executable).parent
    env = dict(os.environ)
    env["PATH"] = f"{bin_dir}{os.pathsep}{env.get('PATH', '')}"
    db = f"sqlite:///{root / 'gradebook.db'}?timeout=120"
    procs = []
    for share in shares:
        others = [s for s in students if s not in share]
        cmd = [str(bin_dir / "nbgrader"), "autograde", assignment, f"--CourseDirectory.db_url={db}"]
        if others:
            cmd.append("--CourseDirectory.student_id_exclude=" + ",".join(others))
        if force:
            cmd.append("--force")
        cmd += list(extra)
        procs.append(subprocess.Popen(cmd, cwd=root, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                      text=True))
    status = 0
    for p in procs:
        output, _ = p.communicate()
        status = status or p.returncode
        sys.stdout.write(output[-4000:] if p.returncode else "")
    return status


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
    args = parser.parse_args(argv)
    if args.command == "mistakes":
        mistakes(args.course_dir, png=args.png, csv_path=args.csv)
        return 0
    if args.command == "autograde":
        autograde(args.assignment, args.course_dir, args.jobs, args.force)
    rows = report(args.course_dir)
    return 1 if any(r[4] != "ok" for r in rows) else 0
