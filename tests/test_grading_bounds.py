"""Bounded answers and bounded outputs: what a learner's kernel sends cannot exhaust the grader.

The grader's process (nbgrader's, rotlab.grading) reads two things from a learner's kernel: the
answers (JSON text, :mod:`rotlab.grading.plain`) and the cells' outputs (Jupyter messages). Both
are the learner's to shape: a notebook that replaces the agent's ``values`` on its class sends any
JSON it likes, and any cell can display any amount of HTML. Here, through a real ``nbgrader
autograde`` of a small course (notebook 1, one check cell) in one nbgrader process:

* ``big_dtype``: the 130-byte answer ``{"t": "ndarray", "dtype": "<U100000000", ...}`` (it took
  nbgrader from 140 MB to 1.6 GB, then ``MemoryError``);
* ``deep_list``: an answer nested 10,000 deep (``RecursionError`` in the grader's JSON reader);
* ``html``: a cell that displays 100 MB of HTML; ``prints``: 60 lines of 5 MB;
* ``honest``, graded after all of them: the class goes on.

Each attacker gets 0 for the cell, flagged for a person with a reason that names the cell; the
nbgrader process's own peak RSS (``getrusage(RUSAGE_SELF)`` at its exit: its kernels are not counted)
stays under 300 MB; the autograded notebooks and the feedback stay under the output cap.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat
import numpy as np
import pytest
from _support import instructor_env, released_course

pytest.importorskip("nbgrader")

from rotlab.grading import plain  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
NB = "01_keyframing"
CHECK = "lerp-leaves-so3-check"
RSS_LIMIT_MB = 300



def _patched_values(answer_expr: str) -> str:
    """A learner's cell that makes the agent answer every name with the JSON text ``answer_expr`` evaluates to."""
    return ("import json\nimport rotlab.grading.agent as _agent\n\n"
            "def _values(self, request):\n"
            "    n = len(json.loads(request)['names'])\n"
            f"    one = {answer_expr}\n"
            "    return '{\"values\": [' + ','.join([one] * n) + ']}'\n\n"
            "_agent.Agent.values = _values")


BIG_DTYPE = '{"t": "ndarray", "dtype": "<U100000000", "shape": [4], "data": ["a", "b", "c", "d"]}'
ATTACKS = {
    "big_dtype": _patched_values(repr(BIG_DTYPE)),
    "deep_list": _patched_values("'[' * 10000 + ']' * 10000"),
    "html": "display({'text/html': '<p>' + 'x' * 100_000_000 + '</p>'}, raw=True)",
    "prints": "for _ in range(60):\n    print('x' * 5_000_000)",
    # messages each under the client's bound, together over the notebook's output cap
    "html_many": "for _ in range(12):\n    display({'text/html': '<p>' + 'x' * 1_000_000 + '</p>'}, raw=True)",
}
#: What the flag of each says (besides the cell's grade id).
REASONS = {"big_dtype": "dtype", "deep_list": "nested", "html": "output", "prints": "output",
           "html_many": "outputs over 8,000,000 bytes: cut from cell"}

#: nbgrader run so that its own peak RSS is written to a file when it exits (kernels not included). VmHWM, the
#: high-water mark of this process's own memory: getrusage's ru_maxrss keeps, across exec, the peak of the process
#: that forked it (here a pytest worker of make test, 363 MB after its other tests: both numbers read 363 MB).
RSS_WRAPPER = (
    "import atexit, sys\n"
    "out = sys.argv.pop(1)\n"
    "def _hwm():\n"
    "    with open('/proc/self/status') as f:\n"
    "        return next(line.split()[1] for line in f if line.startswith('VmHWM:'))\n"
    "atexit.register(lambda: open(out, 'w').write(_hwm()))\n"
    "from nbgrader.apps.nbgraderapp import main\n"
    "sys.argv[0] = 'nbgrader'\n"
    "sys.exit(main())\n"
)


_env = instructor_env  # this checkout's rotlab for nbgrader and its kernels (tests/_support.py)


def _nbgrader(args, cwd, rss_file=None, ok=(0,)):
    """``nbgrader ARGS`` (with its peak RSS in kB written to ``rss_file``): (CompletedProcess, seconds)."""
    cmd = ([sys.executable, "-c", RSS_WRAPPER, str(rss_file)] if rss_file else [str(BIN / "nbgrader")]) + list(args)
    with tempfile.TemporaryFile("w+") as out:
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, cwd=cwd, env=_env(), stdout=out, stderr=subprocess.STDOUT, text=True, timeout=900)
        out.seek(0)
        log = out.read()
    assert proc.returncode in ok, f"nbgrader {' '.join(args)} exited {proc.returncode}:\n{log[-5000:]}"
    return proc.returncode, log, time.perf_counter() - t0


def _with_cell(nb, source, after="imports"):
    import copy

    nb = copy.deepcopy(nb)
    nb.cells.insert([c.id for c in nb.cells].index(after) + 1, nbformat.v4.new_code_cell(source))
    return nb


def _solution(release):
    import copy

    nb = copy.deepcopy(release)
    solved = {c.id: c for c in nbformat.read(ROOT / "solutions" / f"{NB}_solutions.ipynb", as_version=4).cells}
    for cell in nb.cells:
        if cell.metadata["nbgrader"].get("solution"):
            cell.source = solved[cell.id].source
    return nb


def _kb(path) -> int:
    return int(Path(path).read_text())


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    # make_course.write_course(root, exchange, hints="all") and `nbgrader generate_assignment`, built once per run
    # for the modules that grade a class (tests/_support.py), copied here
    root, _ = released_course(tmp_path_factory, "bounds")
    base = root.parent
    release = nbformat.read(root / "release" / NB / f"{NB}_exercises.ipynb", as_version=4)
    for student, code in ATTACKS.items():
        path = root / "submitted" / student / NB / f"{NB}_exercises.ipynb"
        path.parent.mkdir(parents=True)
        nbformat.write(_with_cell(_solution(release), code, after="lerp-leaves-so3-answer"), str(path))
    path = root / "submitted" / "zz_honest" / NB / f"{NB}_exercises.ipynb"  # graded last: after every attack
    path.parent.mkdir(parents=True)
    nbformat.write(_solution(release), str(path))
    logs, rss, codes = {}, {}, {}
    # exit 1: a notebook failed (nbgrader goes on with the next, and says so at the end)
    codes["autograde"], logs["autograde"], seconds = _nbgrader(["autograde", NB, "--force"], root,
                                                               base / "autograde.rss", ok=(0, 1))
    rss["autograde"] = _kb(base / "autograde.rss")
    codes["feedback"], logs["feedback"], _ = _nbgrader(["generate_feedback", NB, "--force"], root,
                                                       base / "feedback.rss", ok=(0, 1))
    rss["feedback"] = _kb(base / "feedback.rss")
    print("peak RSS (MB):", {k: round(v / 1024) for k, v in rss.items()}, "exit codes:", codes,
          "autograde seconds:", round(seconds))
    return {"root": root, "logs": logs, "rss": rss, "codes": codes}


def _notebook_grade(root, student):
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        nb = gb.find_submission_notebook(f"{NB}_exercises", NB, student)
        comments = [c.auto_comment or "" for c in nb.comments]
        return nb.score, nb.needs_manual_grade, comments


@pytest.mark.nbgrader
def test_the_grader_stays_small(course):
    assert course["codes"] == {"autograde": 0, "feedback": 0}, course["logs"]["autograde"][-3000:]
    mb = {k: v / 1024 for k, v in course["rss"].items()}
    assert mb["autograde"] < RSS_LIMIT_MB, (mb, course["logs"]["autograde"][-3000:])
    assert mb["feedback"] < RSS_LIMIT_MB, mb


@pytest.mark.nbgrader
@pytest.mark.parametrize("student", sorted(ATTACKS))
def test_an_attack_gets_zero_and_a_flag_naming_the_cell(course, student):
    root = course["root"]
    assert (root / "autograded" / student / NB / f"{NB}_exercises.ipynb").exists(), course["logs"]["autograde"][-3000:]
    score, manual, comments = _notebook_grade(root, student)
    assert score == 0 and manual, (student, score, manual)
    said = " ".join(comments)
    assert "flagged for manual grading" in said and REASONS[student] in said, said
    if student in ("big_dtype", "deep_list"):
        assert CHECK in said, said


@pytest.mark.nbgrader
def test_the_class_goes_on(course):
    root = course["root"]
    assert _notebook_grade(root, "zz_honest")[:2] == (1, False)
    results = root / "rotlab-grading" / NB
    honest = (results / "zz_honest" / f"{NB}_exercises.json").stat().st_mtime
    assert all((results / s / f"{NB}_exercises.json").stat().st_mtime < honest for s in ATTACKS)


@pytest.mark.nbgrader
@pytest.mark.parametrize("student", ["html", "prints", "html_many"])
def test_outputs_are_cut_in_the_autograded_notebook_and_the_feedback(course, student):
    from rotlab.grading.outputs import MAX_OUTPUT_BYTES

    root = course["root"]
    graded = root / "autograded" / student / NB / f"{NB}_exercises.ipynb"
    assert graded.stat().st_size < MAX_OUTPUT_BYTES + 1_000_000, graded.stat().st_size
    assert "output cut" in graded.read_text()
    feedback = root / "feedback" / student / NB / f"{NB}_exercises.html"
    assert feedback.stat().st_size < MAX_OUTPUT_BYTES + 2_000_000, feedback.stat().st_size
    # the honest notebook keeps every output it had
    honest = nbformat.read(root / "autograded" / "zz_honest" / NB / f"{NB}_exercises.ipynb", as_version=4)
    assert "output cut" not in json.dumps(honest)


# -- the decoder alone --------------------------------------------------------------------------------------

@pytest.mark.parametrize("text", [
    BIG_DTYPE,
    '{"t": "npscalar", "dtype": "<U100000000", "v": "a"}',
    '{"t": "ndarray", "dtype": "O", "shape": [1], "data": [1]}',
    '{"t": "ndarray", "dtype": "<c32", "shape": [1], "data": [1]}',
    '{"t": "ndarray", "dtype": "<f8", "shape": [100000, 100000], "data": []}',
    '{"t": "ndarray", "dtype": "<f8", "shape": [-1], "data": [1.0]}',
    '[' * 10000 + ']' * 10000,
    '{"t": "tuple", "items": ' + '[' * 50 + ']' * 50 + '}',
    '"' + 'x' * 200_000 + '"',
    '[' + ','.join(['[]'] * 300_000) + ']',
    '{"t": "dict", "items": [[[1], 2]]}',
    '{"t": "object", "type": "' + 'T' * 10_000 + '"}',
])
def test_the_decoder_refuses_what_no_answer_is(text):
    with pytest.raises(plain.PlainDataError):
        plain.decode(plain.loads(text))


def test_honest_answers_still_decode():
    for value in (np.eye(3), np.arange(4, dtype=np.int8), np.array([1 + 2j]), np.float32(0.5), "yxz",
                  [[0.1, 0.2, 0.3]] * 10, {"A": "rotation"}, np.array(["x", "y"]), np.zeros(1000)):
        back = plain.decode(plain.loads(plain.dumps(plain.encode(value))))
        if isinstance(value, np.ndarray) and value.dtype.kind in "biufc":
            assert back.dtype == value.dtype and np.array_equal(back, value)
        elif isinstance(value, np.ndarray):
            assert list(back) == list(value)
        else:
            assert back == value or np.array_equal(back, value)


class _Link:
    """A kernel that answers every request with ``text``."""

    def __init__(self, text):
        self.text = text

    def request(self, method, text):
        return self.text


def test_an_answer_no_answer_is_gets_zero_and_a_flag():
    from rotlab.grading.judge import judge, parse_check_call

    v = judge(_Link('{"values": [' + BIG_DTYPE + ']}'), parse_check_call('check("lerp-leaves-so3", det_M)'))
    assert not v.passed and "dtype" in v.message and v.flags and "det_M" in v.flags[0], v


@pytest.mark.parametrize("text", ['{"values": [' + '[' * 10000 + ']' * 10000 + ']}', '{"values": [' + '1,' * 1_100_000 + '1]}'])
def test_a_reply_no_answer_is_is_a_grader_error(text):
    """A GraderError: GradeOutsideKernel gives the cell 0 and flags it (never a RecursionError out of nbgrader)."""
    from rotlab.grading.judge import GraderError, judge, parse_check_call

    with pytest.raises(GraderError):
        judge(_Link(text), parse_check_call('check("lerp-leaves-so3", det_M)'))


def test_the_kernel_link_reads_a_string_literal_only():
    from rotlab.grading.preprocessors import _STR_REPR

    assert _STR_REPR.fullmatch(repr('{"values": [1.5]}')) and _STR_REPR.fullmatch("('abc'\n 'def')")
    for text in ("[" * 100 + "]" * 100, "('a',) * 10**9", "'a' * 10**9", "f'{x}'", "[0] * 100000"):
        assert not _STR_REPR.fullmatch(text), text
