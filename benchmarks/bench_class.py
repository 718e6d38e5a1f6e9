"""Grading a class: wall time of autograding N simulated students, on 1 and on every core.

    .venv/bin/python benchmarks/bench_class.py --students 10 --jobs 1,2
    .venv/bin/python benchmarks/bench_class.py --students 3 --jobs 1 --sandbox bwrap,off --rounds 2
    .venv/bin/python benchmarks/bench_class.py --students 3 --jobs 1 --sandbox bwrap,bwrap-first --rounds 2

A course from ``tools/make_course.py`` in a temporary folder (all seven
notebooks), N students whose submissions are nbgrader's release with every
answer filled in from ``solutions/`` (two in three) or left untouched (one in
three), then ``python -m rotlab.grading autograde "*" --jobs J --force`` once
per J. As a reference in the same run (the machine's speed cancels out): the
seven solution notebooks executed once with plain nbclient, no grading. It
prints, per J: the wall time, seconds per student, the ratio per student to
the reference, the projected time for a class of 200, and the median and
slowest notebook as the grader timed it (``rotlab-grading/.../*.json``).
With ``--sandbox bwrap,off`` each J runs once per sandbox setting (``GradeOutsideKernel.sandbox``),
alternating, ``--rounds`` times, and the last line gives the sandbox's cost: the ratio of the summed
wall times, bwrap over off. The setting ``bwrap-first`` is the sandbox without the second run
(``GradeOutsideKernel.second_run = False``, rotlab.grading.second_run): ``--sandbox bwrap,bwrap-first`` gives the
second run's cost.

A script, not a test: ``tests/test_nbgrader.py`` grades a small class.
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import make_course  # noqa: E402  (a script in tools/, not a package)

from rotlab.grading import reports  # noqa: E402

NOTEBOOKS = make_course.assignments()


def _env() -> dict:
    env = dict(os.environ)
    env.pop("ROTLAB_STRICT_CHECKS", None)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env["PYTHONPATH"] = str(ROOT)
    env.setdefault("MPLBACKEND", "Agg")
    return env


def _solved(release, name):
    nb = copy.deepcopy(release)
    solved = {c.id: c for c in nbformat.read(ROOT / "solutions" / f"{name}_solutions.ipynb", as_version=4).cells}
    for cell in nb.cells:
        if cell.metadata.get("nbgrader", {}).get("solution"):
            cell.source = solved[cell.id].source
    return nb


def reference_seconds() -> float:
    """The seven solution notebooks run once with plain nbclient (what executing them costs, ungraded)."""
    start = time.perf_counter()
    for name in NOTEBOOKS:
        nb = nbformat.read(ROOT / "solutions" / f"{name}_solutions.ipynb", as_version=4)
        NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(ROOT / "solutions")}}).execute()
    return time.perf_counter() - start


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--students", type=int, default=10)
    ap.add_argument("--jobs", default="1,2", help="comma-separated values of --jobs to try")
    ap.add_argument("--sandbox", default="bwrap", help="comma-separated GradeOutsideKernel.sandbox settings to try")
    ap.add_argument("--rounds", type=int, default=1, help="runs of each setting, alternating")
    args = ap.parse_args(argv)
    os.environ.update({k: v for k, v in _env().items() if k in ("PATH", "PYTHONPATH", "MPLBACKEND")})
    os.environ.pop("ROTLAB_STRICT_CHECKS", None)

    with tempfile.TemporaryDirectory() as tmp:
        root, exchange = Path(tmp) / "course", Path(tmp) / "exchange"
        make_course.write_course(root, exchange, hints="all")
        subprocess.run([str(Path(sys.executable).parent / "nbgrader"), "generate_assignment", "*", "--force"],
                       cwd=root, env=_env(), check=True, capture_output=True)
        release = {n: nbformat.read(root / "release" / n / make_course.notebook_name(n), as_version=4) for n in NOTEBOOKS}
        for i in range(args.students):
            student = f"s{i:03d}"
            for n in NOTEBOOKS:
                nb = release[n] if i % 3 == 2 else _solved(release[n], n)
                path = root / "submitted" / student / n / make_course.notebook_name(n)
                path.parent.mkdir(parents=True, exist_ok=True)
                nbformat.write(nb, str(path))

        ref = reference_seconds()
        print(f"reference: the 7 solution notebooks run once, ungraded (nbclient): {ref:.1f} s")
        print(f"{'jobs':>4} {'sandbox':>11} {'students':>8} {'wall s':>8} {'s/student':>9} {'x ref':>6} "
              f"{'200 students':>12} {'median nb s':>11} {'max nb s':>8}")
        walls = {}
        for _ in range(args.rounds):
            for jobs in [int(j) for j in args.jobs.split(",")]:
                for mode in args.sandbox.split(","):
                    start = time.perf_counter()
                    extra = ((f"--GradeOutsideKernel.sandbox={mode}",) if mode != "bwrap-first" else
                             ("--GradeOutsideKernel.sandbox=bwrap", "--GradeOutsideKernel.second_run=False"))
                    status = reports.autograde("*", root, jobs=jobs, force=True, extra=extra)
                    wall = time.perf_counter() - start
                    walls.setdefault(mode, []).append(wall)
                    records = [json.loads(p.read_text()) for p in (root / reports.RESULTS_DIR).rglob("*.json")]
                    seconds = [r["seconds"] for r in records if "seconds" in r]
                    second = [r.get("second_run") or {} for r in records]
                    kernels = sum(r.get("kernels", 0) for r in second)
                    failed = sum(r.get("failed", 0) for r in second)
                    spent = sum(r.get("seconds", 0) for r in second)
                    per = wall / args.students
                    print(f"{jobs:>4} {mode:>11} {args.students:>8} {wall:>8.1f} {per:>9.2f} {per / ref:>6.2f} "
                          f"{200 * per / 3600:>10.2f} h {statistics.median(seconds):>11.2f} {max(seconds):>8.2f}"
                          + (f"  second run: {kernels} kernels, {spent:.1f} s, {failed} answers failed it" if kernels else "")
                          + ("" if status == 0 else f"  (autograde exited {status})"), flush=True)
        if "bwrap" in walls and "off" in walls:
            print(f"sandbox cost: bwrap/off = {sum(walls['bwrap']) / sum(walls['off']):.3f} "
                  f"(summed wall {sum(walls['bwrap']):.1f} s / {sum(walls['off']):.1f} s over {args.rounds} round(s))")
        if "bwrap" in walls and "bwrap-first" in walls:
            print(f"second run's cost: bwrap/bwrap-first = {sum(walls['bwrap']) / sum(walls['bwrap-first']):.3f} "
                  f"(summed wall {sum(walls['bwrap']):.1f} s / {sum(walls['bwrap-first']):.1f} s over {args.rounds} "
                  "round(s))")
    return 0


if __name__ == "__main__":
    sys.exit(main())
