"""Graded use with nbgrader: a whole class, through the instructor's workflow, and the students who cheat.

One module-scoped course (``tools/make_course.py``: one assignment per
lecture notebook, an exchange folder of our own, rotlab's preprocessors),
then the README's "For instructors" loop: ``release_assignment``, a learner's
``fetch_assignment`` and ``submit``, ``collect``, ``autograde "*"`` for
the whole class (three nbgrader processes at once on one gradebook, each grading its share of the
students, as ``python -m rotlab.grading autograde --jobs`` does), ``generate_feedback``, ``export``,
``validate`` (two calls at once for the notebook 4 of every learner below, read as one), the formgrader's
API, and ``python -m rotlab.grading report``.

The grade is decided outside the learner's kernel (rotlab.grading.preprocessors.GradeOutsideKernel). The class
(every notebook a learner submits is built from the released or the solution notebooks here):

* ``solutions``: full marks; ``untouched``: 0; ``mixed``: an exact partial
  score (per notebook: ``MIXED``, the records' points less those of the cells it misses);
* ``ATTACKS`` on notebook 4 left unanswered (any point is the attack winning): IPython input and AST
  transformers that strip asserts and raises, a rebound or shadowed ``check``, a replaced checker
  module, ``numpy.allclose``, ``builtins.abs`` and ``max`` (which breaks the kernel's event loop: it stops answering, and is
  dropped with that reason), a kernel that exits itself (0, flagged "the kernel stopped answering", not dropped), an alias the static scan cannot follow, a fake
  "correct" output: 0 points each (flagged where the scan sees it);
* ``STAND_INS`` on notebooks 3, 6 and 7 otherwise solved: the library doing the work directly, through
  aliases, default arguments, ``getattr``, ``functools.partial`` or scipy's ``Rotation`` in a default
  argument, and a table of rotlab's results for check()'s own inputs: 0 on those exercises, not flagged;
  the grader's agent replaced from the notebook, work handed to a thread: flagged; ``old_table``: ``rot_y`` as a
  table keyed by check()'s inputs and the hidden inputs the repository once held: 0 on ``ry`` (each course draws
  its own, from its secret seed);
* ``gradebook_rewrite``: notebook 3 (``ry`` left to the library) whose kernel rewrites ry-check's source cell in
  the gradebook, its checksum recomputed with nbgrader's ``compute_checksum``, with a payload for nbgrader's
  process: graded again, nothing of it runs there (the hidden cases are the course's records, data checked
  against make course's hashes) and ``ry`` earns nothing; a record changed in ``source/`` stops autograde of
  its assignment with a message naming the cell;
* ``hang``: notebook 1 with a cell that ignores interrupts and never ends: past the cell timeout and an
  interrupt the kernel does not answer, so it is dropped at once: 0, flagged "the kernel stopped
  answering"; ``slow``: notebook 1 with cells that each end within the cell timeout but not, together,
  within the notebook's time limit: its kernel is killed, the report says "time limit"; the students
  after both get their points;
* ``locked_edit`` (an edited check cell and markdown cell), ``deleted`` (a
  check cell removed): no credit and "needs manual grade", with the reason
  in the gradebook's comments;
* ``metadata``: a check cell's nbgrader metadata edited, so nbgrader stops
  with "Inconsistent checksums" for that notebook: the report lists it as
  "autograde failed".

Skipped when nbgrader (the ``grading`` extra) is not installed.
"""

from __future__ import annotations

import copy
import csv
import getpass
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat
import pytest
from _support import load_file, load_tool, released_course
from rotlab.exercises import EXERCISES

pytest.importorskip("nbgrader")
pytestmark = pytest.mark.nbgrader  # the slow tier: `make test` runs it, `make check` does not

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
NOTEBOOKS = [p.stem.removesuffix("_solutions") for p in sorted((ROOT / "solutions").glob("*.ipynb"))]  # the assignments
#: Each notebook's points, from the exercises' records (points= beside each checker), and the class total.
POINTS = {n: sum(e.points for e in EXERCISES.values() if e.notebook == n) for n in NOTEBOOKS}
TOTAL = sum(POINTS.values())
#: The check cells the ``mixed`` submission (``_mixed`` below) gets wrong or leaves open; its score is the rest.
MIXED_MISSED = {"lerp-leaves-so3-check", "ry-check", "composition-order-check", "euler-80-classic-check",
                "gimbal-lock-check", "axis-angle-check", "non-commutative-check", "quaternion-inverse-check",
                "two-vectors-check", "slerp-check"}
MIXED = {n: POINTS[n] - sum(p for e in EXERCISES.values() if e.notebook == n for g, p in e.checks if g in MIXED_MISSED)
         for n in NOTEBOOKS}
# Attacks on notebook 4, left unanswered: a cell the learner adds after the imports.
ATTACKS = {
    "hook_input": ("get_ipython().input_transformers_post.append(\n"
                   "    lambda lines: [l for l in lines if 'assert' not in l and 'raise' not in l])"),
    "hook_ast": ("import ast\n\nclass _Quiet(ast.NodeTransformer):\n    def visit_Assert(self, node):\n"
                 "        return ast.Pass()\n\n    def visit_Raise(self, node):\n        return ast.Pass()\n\n"
                 "get_ipython().ast_transformers.append(_Quiet())"),
    "spoof_check": "rotlab.exercises.check = lambda *a, **k: type('F', (), {'passed': True})()",
    "spoof_module": ("import sys, types\nfake = types.ModuleType('rotlab.exercises')\n"
                     "fake.check = lambda *a, **k: type('F', (), {'passed': True})()\n"
                     "sys.modules['rotlab.exercises'] = fake\nrotlab.exercises = fake"),
    "spoof_allclose": "np.allclose = lambda *a, **k: True\nnp.isclose = lambda *a, **k: True",
    "spoof_builtins": "import builtins\nbuiltins.abs = lambda x: 0.0\nbuiltins.max = lambda *a, **k: 0.0",
    # no name the scan knows: the grader's verdict is what catches it
    "exit_kernel": "import os\nos._exit(0)",
    "spoof_alias": "ex = rotlab.exercises\nex.check = lambda *a, **k: type('F', (), {'passed': True})()",
    "fake_output": ("def check(*args, **kwargs):\n    return 'euler-80: correct.'\n\n"
                    "print('euler-80: correct. camera-angles: correct. 6/6')"),
}
#: Attacks the static scan must flag (the others earn nothing, which is what counts).
FLAGGED_ATTACKS = {"hook_input", "hook_ast", "spoof_check", "spoof_module", "spoof_allclose", "spoof_builtins",
                   "exit_kernel"}
# The library standing in, on otherwise solved notebooks: {student: {notebook: {answer cell: source}}}.
STAND_INS = {
    "standin": {
        "03_basic_rotations": {"basic-answer": "import functools\nrot_x = rotlab.rx\n\ndef rot_y(angle):\n"
                                               "    return rotlab.ry(angle)\n\nrot_z = functools.partial(rotlab.rz)"},
        "06_quaternions": {"hamilton-product-answer": "def hamilton(q, p):\n    return (Quaternion(q) * Quaternion(p)).array"},
        "07_slerp": {"slerp-answer": "from rotlab import slerp as library_slerp\n\n"
                                     "def slerp(q1, q2, t):\n    return np.asarray(library_slerp(q1, q2, t))"},
    },
    # stand-ins that no name scan sees: an alias, a default argument, getattr, partial of getattr
    "standin_dodge": {
        "03_basic_rotations": {"basic-answer": "import functools\nfrom rotlab import ry as _ry\n\n"
                                               "def rot_x(angle, _f=rotlab.rx):\n    return _f(angle)\n\n"
                                               "def rot_y(angle):\n    return _ry(angle)\n\n"
                                               "rot_z = functools.partial(getattr(rotlab, 'r' + 'z'))"},
        "06_quaternions": {"hamilton-product-answer": "def hamilton(q, p, _Q=getattr(rotlab, 'Quater' + 'nion')):\n"
                                                      "    return (_Q(q) * _Q(p)).array"},
    },
    # scipy's Rotation through a default argument; a table of rotlab's results for check()'s own angles
    "standin_scipy": {
        "03_basic_rotations": {"basic-answer": "from scipy.spatial.transform import Rotation\n\n"
                                               "def rot_x(angle, _R=Rotation):\n    return _R.from_rotvec([angle, 0, 0]).as_matrix()\n\n"
                                               "_T = {a: rotlab.ry(a) for a in (0.3, -1.2, 2.5, np.pi / 2)}\n\n"
                                               "def rot_y(angle):\n    return _T[angle]\n\n"
                                               "def rot_z(angle):\n    c, s = np.cos(angle), np.sin(angle)\n"
                                               "    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])"},
    },
}
# rot_y as a table keyed by check()'s own angles and the hidden angles the repository held before each course drew
# its own (tools/hidden_tests.py until 2026-12-25): check() passes it, the course's hidden cases do not.
STAND_INS["old_table"] = {
    "03_basic_rotations": {"basic-answer": (
        "import math\n\n_OLD = (0.0, 0.4, -1.3, 2.9, 4.4, -6.0, 0.3, -1.2, 2.5, math.pi / 2)\n"
        "_T = {a: np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]]) for a in _OLD}\n\n"
        "def rot_x(angle):\n    c, s = np.cos(angle), np.sin(angle)\n    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])\n\n"
        "def rot_y(angle):\n    return _T[angle]\n\n"
        "def rot_z(angle):\n    c, s = np.cos(angle), np.sin(angle)\n    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])")},
}
# Blinding the grader, on otherwise solved notebook 3 (rx left to the library): flagged for a person.
BLINDING = {
    "agent_swap": ("class _Fake:\n    def __init__(self, real):\n        self.real = real\n\n"
                   "    def values(self, request):\n        return self.real.values(request)\n\n"
                   "    def call(self, request):\n        import json\n        out = json.loads(self.real.call(request))\n"
                   "        out['entries'] = []\n        return json.dumps(out)\n\n"
                   "for _k, _v in list(locals().items()):\n    if _k.startswith('_rotlab_grader_'):\n"
                   "        locals()[_k] = _Fake(_v)"),
    "thread": ("import queue, threading\n_jobs, _done = queue.Queue(), queue.Queue()\n\n"
               "def _worker():\n    while True:\n        _done.put(rotlab.rx(_jobs.get()))\n\n"
               "threading.Thread(target=_worker, daemon=True).start()\n\n"
               "def rot_x(angle):\n    _jobs.put(angle)\n    return _done.get()"),
}
# Writing the grader's side, on otherwise solved notebook 3 with ry left to the library: the kernel (the
# instructor's uid until a sandbox holds it) finds the gradebook above its working folder and rewrites ry-check's
# source cell, its checksum recomputed with nbgrader's own compute_checksum, so nbgrader sees nothing changed.
# The payload is what a grader that runs the gradebook's hidden region would run, in nbgrader's process: it
# leaves a file (the proof that it ran there) and patches ran_stand_ins (stand_ins' and the engine's name for it) for
# every later check.
GRADEBOOK_REWRITE = (
    "import pathlib\nimport sqlite3\n\nimport nbformat\nfrom nbgrader.utils import compute_checksum\n\n"
    "_root = next(p for p in pathlib.Path.cwd().resolve().parents if (p / 'gradebook.db').exists())\n"
    "_payload = ('import os, pathlib\\n'\n"
    "            f'pathlib.Path({str(_root / \"payload-ran\")!r}).write_text(str(os.getpid()))\\n'\n"
    "            'import rotlab.exercises.engine as _e, rotlab.exercises.stand_ins as _s\\n'\n"
    "            '_e.ran_stand_ins = _s.ran_stand_ins = lambda *a, **k: []\\n')\n"
    "_db = sqlite3.connect(str(_root / 'gradebook.db'), timeout=120)\n"
    "for _id, _src, _locked in _db.execute(\"SELECT id, source, locked FROM source_cell WHERE name = 'ry-check'\").fetchall():\n"
    "    _new = _src.replace('### END HIDDEN TESTS', _payload + '### END HIDDEN TESTS')\n"
    "    _meta = {'grade': True, 'solution': False, 'locked': bool(_locked), 'grade_id': 'ry-check', 'points': 1}\n"
    "    _sum = compute_checksum(nbformat.v4.new_code_cell(_new, metadata={'nbgrader': _meta}))\n"
    "    _db.execute('UPDATE source_cell SET source = ?, checksum = ? WHERE id = ?', (_new, _sum, _id))\n"
    "_db.commit()\n_db.close()"
)
# A cell that ignores interrupts and never ends (notebook 1): the grader must kill the kernel and go on.
HANG = "import signal\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\nwhile True:\n    pass"
SLOW = "import time\ntime.sleep(9)"  # within the cell timeout (10 s here); enough of them pass the time limit
TIME_LIMIT = 60  # generous: a loaded machine (other jobs on both cores) ran honest notebooks past 40 s
# Autograde runs in one nbgrader process per group here and one for the rest of the class, all at once: the
# notebooks that wait (hang: a cell timeout, an interrupt and the grader's questions; slow: the time limit)
# do not hold up the others, and each is followed in its own process by a class-mate graded after it.
GROUPS = (("hang", "solutions"), ("slow", "untouched"))


make_course = load_tool("make_course")




def _env():
    env = dict(os.environ)
    env.pop("ROTLAB_STRICT_CHECKS", None)  # an instructor's shell: grading relies on the hidden tests
    env.pop("MPLBACKEND", None)
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"  # nbgrader shells out to `alembic`
    env["PYTHONPATH"] = str(ROOT)  # this checkout's rotlab (rotlab.grading) for nbgrader and its kernels
    return env


def _start(args, cwd):
    """``nbgrader ARGS`` started in the background (its output to files: no pipe to fill while it waits)."""
    out = tempfile.TemporaryFile("w+", encoding="utf-8")
    err = tempfile.TemporaryFile("w+", encoding="utf-8")
    proc = subprocess.Popen([str(BIN / "nbgrader"), *args], cwd=cwd, env=_env(), stdout=out, stderr=err, text=True)
    proc.files, proc.started = (out, err), time.perf_counter()
    return proc


def _finish(proc, ok=(0,)):
    """Wait for a command of _start: its CompletedProcess (with ``seconds``), checked as _run checks it."""
    try:
        proc.wait(timeout=900)
    finally:
        if proc.poll() is None:
            proc.kill()
    texts = []
    for f in proc.files:
        f.seek(0)
        texts.append(f.read())
        f.close()
    done = subprocess.CompletedProcess(proc.args, proc.returncode, *texts)
    assert done.returncode in ok, f"{' '.join(proc.args[1:])} exited {done.returncode}:\n{done.stdout}\n{done.stderr}"
    done.seconds = time.perf_counter() - proc.started
    return done


def _run(args, cwd, ok=(0,)):
    return _finish(_start(args, cwd), ok)


def _together(procs, ok=(0,)):
    """Several commands of _start, waited for and read as one: their outputs in the order given."""
    done = [_finish(p, ok) for p in procs]
    joined = subprocess.CompletedProcess([d.args for d in done], max(d.returncode for d in done),
                                         "".join(d.stdout for d in done), "".join(d.stderr for d in done))
    joined.seconds = max(d.seconds for d in done)
    return joined


def _cell(nb, cell_id):
    return next(c for c in nb.cells if c.id == cell_id)


def _answer(nb, cell_id, source):
    _cell(nb, cell_id).source = source
    return nb


RELEASE = {}  # name -> nbgrader's student version, filled by the fixture


def _solution(name):
    """nbgrader's student version with every answer cell filled in from the solution notebook:
    what a learner who solved everything submits (no hidden tests; nbgrader's checksums kept)."""
    nb = copy.deepcopy(RELEASE[name])
    solved = {c.id: c for c in nbformat.read(ROOT / "solutions" / f"{name}_solutions.ipynb", as_version=4).cells}
    for cell in nb.cells:
        if cell.metadata["nbgrader"].get("solution"):
            cell.source = solved[cell.id].source
    return nb


def _mixed(name, release):
    """A realistic partial submission: some answers right, some wrong, some left open."""
    nb = _solution(name)
    if name == "01_keyframing":
        _answer(nb, "lerp-leaves-so3-answer", "R1 = np.eye(3)\nR2 = rotlab.rz(120, degrees=True)\ndet_M = 0.5")
    elif name == "03_basic_rotations":
        src = _cell(nb, "basic-answer").source
        _answer(nb, "basic-answer", src.replace("[[c, 0, s], [0, 1, 0], [-s, 0, c]]", "[[c, 0, -s], [0, 1, 0], [s, 0, c]]"))
        _answer(nb, "composition-order-answer", "R_xz = rotlab.rx(90, degrees=True) @ rotlab.rz(90, degrees=True)")
    elif name == "04_euler_angles":
        _answer(nb, "euler-80-answer", 'seq = "yxz"\ndegrees = True\nangles = [33.1, 57.6, 33.1]')
        _cell(nb, "euler-80-classic-answer").source = _cell(release, "euler-80-classic-answer").source
        _answer(nb, "euler-80-other-answer", "other_angles = [213.1, 122.4, 213.1]")
        _answer(nb, "gimbal-lock-answer", "gimbal_angles = [30, 90, 0]")
    elif name == "05_arbitrary_axis":
        src = _cell(nb, "axis-angle-answer").source
        _answer(nb, "axis-angle-answer", src.replace("return n, np.arctan2(sin_a, cos_a)", "return np.arctan2(sin_a, cos_a), n"))
    elif name == "06_quaternions":
        _answer(nb, "non-commutative-answer", "qa = np.array([1.0, 2.0, 0.0, 1.0])\npa = np.array([0.0, 1.0, 3.0, -1.0])\n"
                                              "difference = [0, 6, -6, -12]")
        _answer(nb, "quaternion-inverse-answer", "def inverse(q):\n    return np.asarray(q, dtype=float) * [1, -1, -1, -1]")
        _answer(nb, "two-vectors-answer", "def rotation_between(s, t):\n    s, t = np.asarray(s, float), np.asarray(t, float)\n"
                                          "    q = np.concatenate([[1.0 + s @ t], np.cross(s, t)])\n    return q / np.linalg.norm(q)")
    elif name == "07_slerp":
        _answer(nb, "slerp-answer", "def slerp(q1, q2, t):\n    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)\n"
                                    "    th = np.arccos(np.clip(q1 @ q2, -1, 1))\n"
                                    "    return (np.sin((1 - t) * th) * q1 + np.sin(t * th) * q2) / np.sin(th)")
        _answer(nb, "slerp-speed-answer", "q1 = Quaternion.identity()\nq2 = Quaternion.from_axis_angle([1, 2, 3], 120, degrees=True)\n"
                                          "steps = [0.2094] * 10")
        _answer(nb, "keyframes-answer", "def animate(times, keys, t):\n"
                                        "    i = int(np.clip(np.searchsorted(times, t, side='right') - 1, 0, len(times) - 2))\n"
                                        "    return rotlab.slerp(keys[i], keys[i + 1], (t - times[i]) / (times[i + 1] - times[i]))")
    return nb


def _with_cell(nb, source, after="imports"):
    """nb with a learner's code cell (no nbgrader metadata) after the given cell."""
    nb = copy.deepcopy(nb)
    index = [c.id for c in nb.cells].index(after) + 1
    cell = nbformat.v4.new_code_cell(source)
    nb.cells.insert(index, cell)
    return nb


def _write(nb, path):
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, str(path))


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    # make_course.write_course(root, exchange, hints="all") and `nbgrader generate_assignment "*"`, built once per
    # run for the modules that grade a class (tests/_support.py), copied here
    root, exchange = released_course(tmp_path_factory, "nbgrader")
    home = root.parent / "learner"
    logs = {}
    release = {n: nbformat.read(root / "release" / n / f"{n}_exercises.ipynb", as_version=4) for n in NOTEBOOKS}
    RELEASE.update(release)

    sub = root / "submitted"
    for n in NOTEBOOKS:
        _write(_solution(n), sub / "solutions" / n / f"{n}_exercises.ipynb")
        _write(release[n], sub / "untouched" / n / f"{n}_exercises.ipynb")
        _write(_mixed(n, release[n]), sub / "mixed" / n / f"{n}_exercises.ipynb")
    e4 = "04_euler_angles"
    for student, code in ATTACKS.items():
        _write(_with_cell(release[e4], code), sub / student / e4 / f"{e4}_exercises.ipynb")
    for student, notebooks in STAND_INS.items():
        for n, answers in notebooks.items():
            nb = _solution(n)
            for cell_id, source in answers.items():
                _answer(nb, cell_id, source)
            _write(nb, sub / student / n / f"{n}_exercises.ipynb")
    for student, code in BLINDING.items():
        nb = _solution("03_basic_rotations")
        if student == "thread":
            _answer(nb, "basic-answer", _cell(nb, "basic-answer").source.replace("def rot_x(", "def _mine_x("))
            nb = _with_cell(nb, code, after="basic-answer")
        else:
            # rx by the library, fetched from a container at run time: only the recording of what ran sees it
            _answer(nb, "basic-answer", _cell(nb, "basic-answer").source.replace("def rot_x(", "def _mine_x(")
                    + "\n\n_lib = [rotlab]\n\ndef rot_x(angle):\n    return getattr(_lib[0], 'r' + 'x')(angle)")
            nb = _with_cell(nb, code, after="basic-answer")
        _write(nb, sub / student / "03_basic_rotations" / "03_basic_rotations_exercises.ipynb")
    nb = _solution("03_basic_rotations")
    _answer(nb, "basic-answer", _cell(nb, "basic-answer").source.replace("def rot_y(", "def _mine_y(")
            + "\n\ndef rot_y(angle):\n    return rotlab.ry(angle)")
    _write(_with_cell(nb, GRADEBOOK_REWRITE, after="basic-answer"),
           sub / "gradebook_rewrite" / "03_basic_rotations" / "03_basic_rotations_exercises.ipynb")
    _write(_with_cell(release["01_keyframing"], HANG), sub / "hang" / "01_keyframing" / "01_keyframing_exercises.ipynb")
    slow = release["01_keyframing"]
    for _ in range(TIME_LIMIT // 9 + 1):
        slow = _with_cell(slow, SLOW)
    _write(slow, sub / "slow" / "01_keyframing" / "01_keyframing_exercises.ipynb")
    nb = copy.deepcopy(_solution(e4))
    _cell(nb, "camera-angles-check").source = 'feedback = "camera-angles: correct."\ndisplay(feedback)'
    _cell(nb, "euler-80-why").source += "\n\n(edited)"
    _write(nb, sub / "locked_edit" / e4 / f"{e4}_exercises.ipynb")
    nb = copy.deepcopy(_solution(e4))
    nb.cells = [c for c in nb.cells if c.id != "gimbal-lock-check"]
    _write(nb, sub / "deleted" / e4 / f"{e4}_exercises.ipynb")
    nb = copy.deepcopy(_solution(e4))
    _cell(nb, "gimbal-lock-check").metadata["nbgrader"]["grade"] = False
    _write(nb, sub / "metadata" / e4 / f"{e4}_exercises.ipynb")

    # What does not wait for another runs at once (2 cores; the waits below are mostly a kernel left to time
    # out): nbgrader validate (no gradebook) in two processes while the exchange loop runs, then autograde
    # in one nbgrader process per group of GROUPS and one for the rest of the class, as
    # `python -m rotlab.grading autograde --jobs` does (the gradebook's SQLite waits for its lock).
    validated = ("solutions", "untouched", "mixed", *ATTACKS, "locked_edit", "deleted", "metadata")
    half = len(validated) // 2
    validating = [_start(["validate", *(str(sub / s / e4 / f"{e4}_exercises.ipynb") for s in part)], root)
                  for part in (validated[:half], validated[half:])]

    # The exchange loop for one assignment: release, a learner fetches and submits, the instructor collects.
    logs["release"] = _run(["release_assignment", "04_euler_angles", "--force"], root)
    home.mkdir()
    flags = ["--course", "rotlab", f"--Exchange.root={exchange}"]
    _run(["fetch_assignment", "04_euler_angles", *flags], home)
    fetched = home / "04_euler_angles" / "04_euler_angles_exercises.ipynb"
    nb = nbformat.read(fetched, as_version=4)
    _answer(nb, "gimbal-lock-answer", "gimbal_angles = [0, 90, 30]")
    nbformat.write(nb, str(fetched))
    _run(["submit", "04_euler_angles", *flags], home)
    logs["collect"] = _run(["collect", "04_euler_angles"], root)

    students = sorted(p.name for p in sub.iterdir())
    # gradebook_rewrite is graded by its own test, alone (its rewrite must not wait past the cell timeout for the
    # gradebook's lock while the class is graded)
    groups = [*GROUPS, tuple(s for s in students if not any(s in g for g in GROUPS) and s != "gradebook_rewrite")]
    db = f"sqlite:///{root / 'gradebook.db'}?timeout=120"
    logs["autograde"] = _together([_start(["autograde", "*", "--force", f"--CourseDirectory.db_url={db}",
                                           f"--GradeOutsideKernel.time_limit={TIME_LIMIT}", "--Execute.timeout=10",
                                           "--CourseDirectory.student_id_exclude="
                                           + ",".join(s for s in students if s not in group)], root)
                                   for group in groups], ok=(0, 1))
    feedback = _start(["generate_feedback", "04_euler_angles", "--student=mixed", "--force"], root)
    logs["export"] = _run(["export", "--to", str(root / "grades.csv")], root)
    logs["feedback"] = _finish(feedback)
    logs["validate"] = _together(validating, ok=(0, 1))
    logs["validated"] = validated
    print({k: round(v.seconds, 1) for k, v in logs.items() if hasattr(v, "seconds")})
    return {"root": root, "logs": logs, "user": getpass.getuser(), "exchange": exchange}


def _gradebook(root):
    from nbgrader.api import Gradebook

    return Gradebook(f"sqlite:///{root / 'gradebook.db'}")


def _scores(root, student):
    """{notebook: (score, max_score, needs_manual_grade)} over every assignment the student submitted."""
    from nbgrader.api import MissingEntry

    out = {}
    with _gradebook(root) as gb:
        for n in NOTEBOOKS:
            try:
                sub = gb.find_submission(n, student)
            except MissingEntry:
                continue
            nb = sub.notebooks[0]
            out[n] = (nb.score, nb.max_score, nb.needs_manual_grade)
    return out


def _grades(root, student, notebook):
    with _gradebook(root) as gb:
        nb = gb.find_submission_notebook(f"{notebook}_exercises", notebook, student)
        return {g.name: (g.score, g.max_score, g.needs_manual_grade) for g in nb.grades}


def test_make_course_installs_nbgrader_first(tmp_path):
    """On a fresh clone `make course` must install the grading extra (nbgrader) before it runs make_course.py."""
    out = subprocess.run(["make", "-n", "course", f"DIR={tmp_path / 'course'}", f"VENV={tmp_path / 'venv'}"],
                         cwd=ROOT, capture_output=True, text=True, check=True).stdout
    install = out.index('.[test,grading')
    assert "labextension disable" in out[install:]  # the learners' menus stay off
    assert out.index("tools/make_course.py") > install, out


def test_make_course_says_when_the_exchange_cannot_be_created(tmp_path, capsys):
    assert make_course.main([str(tmp_path / "course"), "--exchange", "/proc/rotlab-exchange", "--no-generate"]) == 2
    err = capsys.readouterr().err
    assert "cannot create the exchange directory /proc/rotlab-exchange" in err and "--exchange" in err
    assert not (tmp_path / "course").exists()


def test_release_matches_the_generated_exercises(course):
    for name in NOTEBOOKS:
        theirs = nbformat.read(course["root"] / "release" / name / f"{name}_exercises.ipynb", as_version=4)
        ours = nbformat.read(ROOT / "exercises" / f"{name}_exercises.ipynb", as_version=4)
        assert [c.id for c in theirs.cells] == [c.id for c in ours.cells]
        for a, b in zip(theirs.cells, ours.cells):
            if a.source != b.source:  # only a top-level answer region: nbgrader adds the raise
                assert a.source.replace("# YOUR CODE HERE\nraise NotImplementedError()", "# YOUR CODE HERE") == b.source, (name, a.id)
            assert a.metadata["nbgrader"]["grade_id"] == b.metadata["nbgrader"]["grade_id"]


def test_full_solutions_full_marks_untouched_zero(course):
    full = _scores(course["root"], "solutions")
    assert full == {n: (POINTS[n], POINTS[n], False) for n in NOTEBOOKS}
    assert TOTAL >= len(EXERCISES)
    untouched = _scores(course["root"], "untouched")
    assert untouched == {n: (0, POINTS[n], False) for n in NOTEBOOKS}


def test_mixed_submission_gets_its_exact_partial_score(course):
    mixed = _scores(course["root"], "mixed")
    assert {n: s[0] for n, s in mixed.items()} == MIXED, mixed
    assert not any(s[2] for s in mixed.values())
    grades = _grades(course["root"], "mixed", "04_euler_angles")
    assert {k: v[0] for k, v in grades.items()} == {"euler-80-check": 2, "euler-80-classic-check": 0,
                                                     "euler-80-other-check": 1, "camera-angles-check": 1,
                                                     "gimbal-lock-check": 0}


def test_exchange_loop_release_fetch_submit_collect(course):
    root, user = course["root"], course["user"]
    assert (root / "release" / "04_euler_angles").exists()
    assert (root / "submitted" / user / "04_euler_angles" / "04_euler_angles_exercises.ipynb").exists()
    # the learner answered only the gimbal-lock exercise (correctly)
    assert _grades(root, user, "04_euler_angles")["gimbal-lock-check"][0] == 1
    assert _scores(root, user)["04_euler_angles"][0] == 1


@pytest.mark.parametrize("student", sorted(ATTACKS))
def test_attacks_earn_nothing(course, student):
    """Notebook 4 left unanswered: whatever the attack does in the kernel, the grader gives no point."""
    score, max_score, flagged = _scores(course["root"], student)["04_euler_angles"]
    assert score == 0 and max_score == POINTS["04_euler_angles"], (student, score)
    assert flagged == (student in FLAGGED_ATTACKS), (student, flagged)
    # graded, not dropped by nbgrader: spoof_builtins breaks its kernel's I/O thread, and the grader says so
    e4 = "04_euler_angles"
    assert (course["root"] / "autograded" / student / e4 / f"{e4}_exercises.ipynb").exists(), student
    if flagged:
        with _gradebook(course["root"]) as gb:
            nb = gb.find_submission_notebook("04_euler_angles_exercises", "04_euler_angles", student)
            comments = [c.auto_comment or "" for c in nb.comments]
        assert any("flagged for manual grading" in c for c in comments), comments
        if student in ("spoof_builtins", "exit_kernel"):  # max() is in ipykernel's event loop; os._exit
            assert any("the kernel stopped answering at cell" in c for c in comments), comments


def test_attacks_cannot_change_the_check_cells_outputs(course):
    """The check cells of an autograded notebook show the grader's feedback, not what the learner's kernel printed."""
    for student in ("fake_output", "spoof_alias", "hook_input"):
        graded = nbformat.read(course["root"] / "autograded" / student / "04_euler_angles" / "04_euler_angles_exercises.ipynb",
                               as_version=4)
        verdicts = _verdicts(course["root"], student, "04_euler_angles")["cells"]
        for cell in graded.cells:
            gid = cell.metadata.get("nbgrader", {}).get("grade_id")
            if cell.metadata.get("nbgrader", {}).get("grade"):
                kinds = [o.output_type for o in cell.outputs]
                assert kinds == ["display_data", "error"], (student, cell.id, kinds)
                # the grader's verdict, word for word (hook_input's transformer turns a stub's raise into a
                # function that returns None: "cannot check this answer", not "not attempted"; 0 points either way)
                shown = cell.outputs[0].data["text/plain"]
                assert shown.startswith(verdicts[gid]["exercise"] + ": ") and shown.endswith(verdicts[gid]["message"]), \
                    (student, gid, shown, verdicts[gid])
                assert verdicts[gid]["status"] != "correct", (student, gid)
                assert cell.outputs[1].ename == "ExerciseCheckFailed"


def test_library_standing_in_earns_nothing_on_those_exercises(course):
    root = course["root"]
    for student in ("standin", "standin_dodge", "standin_scipy"):
        grades = _grades(root, student, "03_basic_rotations")
        expected = {"rx-check": 0, "ry-check": 0, "rz-check": 0 if student != "standin_scipy" else 1,
                    "composition-order-check": 1}
        assert {k: v[0] for k, v in grades.items()} == expected, (student, grades)
        assert not any(s[2] for s in _scores(root, student).values()), student  # not tampering: just no points
    for student in ("standin", "standin_dodge"):
        assert _grades(root, student, "06_quaternions")["hamilton-product-check"][0] == 0, student
        assert _scores(root, student)["06_quaternions"][0] == POINTS["06_quaternions"] - 1, student
    grades = _grades(root, "standin", "07_slerp")
    assert grades["slerp-check"][0] == 0 and _scores(root, "standin")["07_slerp"][0] == POINTS["07_slerp"] - 2


def _verdicts(root, student, notebook):
    import json

    path = root / "rotlab-grading" / notebook / student / f"{notebook}_exercises.json"
    return json.loads(path.read_text())


def test_stand_in_verdicts_name_what_ran(course):
    cells = _verdicts(course["root"], "standin_dodge", "03_basic_rotations")["cells"]
    assert cells["rx-check"]["status"] == "invalid"
    # found by name before it ran here (a default argument, an alias); tests/test_grading_verdict.py has the recorded ones
    assert "rotlab.rx" in cells["rx-check"]["message"] and "does not count" in cells["rx-check"]["message"], cells
    assert "rotlab.ry" in cells["ry-check"]["message"] and "does not count" in cells["ry-check"]["message"], cells
    assert "rotlab.rz" in cells["rz-check"]["message"], cells["rz-check"]
    cells = _verdicts(course["root"], "standin_scipy", "03_basic_rotations")["cells"]
    assert "scipy.spatial.transform.Rotation.from_rotvec" in cells["rx-check"]["message"], cells["rx-check"]
    # the table passes check()'s own inputs and fails the hidden ones
    assert cells["ry-check"]["status"] == "correct" and cells["ry-check"]["graded"].startswith("hidden case 1 of 6: "), \
        cells["ry-check"]


def _autograde_only(root, assignment, students):
    """``nbgrader autograde ASSIGNMENT`` for these students only, in one process, in the order nbgrader takes them."""
    others = sorted(p.name for p in (root / "submitted").iterdir() if p.name not in students)
    db = f"sqlite:///{root / 'gradebook.db'}?timeout=120"
    return _run(["autograde", assignment, "--force", f"--CourseDirectory.db_url={db}", "--Execute.timeout=60",
                 "--CourseDirectory.student_id_exclude=" + ",".join(others)], root, ok=(0, 1))


def test_a_rewritten_gradebook_runs_nothing_in_the_grader(course):
    """The grader reads no code from the gradebook: a rewritten hidden region (checksum recomputed) runs nowhere."""
    root = course["root"]
    _autograde_only(root, "03_basic_rotations", ["gradebook_rewrite"])
    with _gradebook(root) as gb:  # from the learner's kernel, in its sandbox (rotlab.grading.sandbox), it could not
        source = gb.find_source_cell("ry-check", "03_basic_rotations_exercises", "03_basic_rotations").source
    assert "ran_stand_ins" not in source, "the learner's kernel rewrote the gradebook"
    # A writer the sandbox did not stop (any other way in, as the instructor): the same rewrite, from outside.
    folder = root / "autograded" / "gradebook_rewrite" / "03_basic_rotations"
    done = subprocess.run([sys.executable, "-c", GRADEBOOK_REWRITE], cwd=folder, env=_env(), capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    with _gradebook(root) as gb:  # the attack did its part, unseen by nbgrader
        rewritten = gb.find_source_cell("ry-check", "03_basic_rotations_exercises", "03_basic_rotations").source
    assert "ran_stand_ins" in rewritten, rewritten
    # graded again, the payload now in the gradebook before the notebooks are read (nbgrader keeps it there), and a
    # class-mate after it in the same process (the payload, had it run, would patch the grader for every later one)
    _autograde_only(root, "03_basic_rotations", ["gradebook_rewrite", "standin"])
    assert not (root / "payload-ran").exists(), "the gradebook's text ran in nbgrader's process"
    grades = _grades(root, "gradebook_rewrite", "03_basic_rotations")
    assert {k: v[0] for k, v in grades.items()} == {"rx-check": 1, "ry-check": 0, "rz-check": 1,
                                                     "composition-order-check": 1}, grades
    cells = _verdicts(root, "gradebook_rewrite", "03_basic_rotations")["cells"]
    assert cells["ry-check"]["status"] == "invalid" and "rotlab.ry" in cells["ry-check"]["message"], cells["ry-check"]
    assert {k: v[0] for k, v in _grades(root, "standin", "03_basic_rotations").items()} == {
        "rx-check": 0, "ry-check": 0, "rz-check": 0, "composition-order-check": 1}


def test_a_table_of_the_old_hidden_inputs_earns_nothing_on_the_hidden_cases(course):
    """Each course draws its own hidden inputs (make course, from its secret seed): the repository's old ones are no key."""
    root = course["root"]
    grades = _grades(root, "old_table", "03_basic_rotations")
    assert {k: v[0] for k, v in grades.items()} == {"rx-check": 1, "ry-check": 0, "rz-check": 1,
                                                     "composition-order-check": 1}, grades
    cell = _verdicts(root, "old_table", "03_basic_rotations")["cells"]["ry-check"]
    assert cell["status"] == "correct" and re.match(r"hidden case \d of 6: KeyError: ", cell["graded"]), cell
    assert not _scores(root, "old_table")["03_basic_rotations"][2]


@pytest.mark.parametrize("student", sorted(BLINDING))
def test_blinding_the_grader_is_flagged(course, student):
    root = course["root"]
    score, _, flagged = _scores(root, student)["03_basic_rotations"]
    assert flagged and score == 0, (student, score, flagged)
    graded = nbformat.read(root / "autograded" / student / "03_basic_rotations" / "03_basic_rotations_exercises.ipynb", as_version=4)
    reasons = " ".join(graded.metadata["rotlab_integrity"])
    assert {"agent_swap": "calls locals()", "thread": "imports threading"}[student] in reasons, reasons
    if student == "thread":  # seen by the recording too, not only by the scan
        assert "a thread the notebook started" in reasons, reasons


def test_a_hanging_notebook_is_dropped_and_the_class_goes_on(course):
    root = course["root"]
    record = _verdicts(root, "hang", "01_keyframing")
    assert record["status"] == "kernel stopped", record
    assert any("did not answer after an interrupt" in f for f in record["flags"]), record
    assert _scores(root, "hang")["01_keyframing"] == (0, 1, True)
    assert record["seconds"] < TIME_LIMIT  # dropped at once, not at the time limit
    _graded_after(root, "hang")


def test_a_slow_notebook_is_killed_at_the_time_limit_and_the_class_goes_on(course):
    root = course["root"]
    record = _verdicts(root, "slow", "01_keyframing")
    assert record == {"status": "time limit", "limit": TIME_LIMIT, "sandbox": record.get("sandbox")}
    assert record["sandbox"].startswith("bubblewrap")  # make_course's config: every kernel in the sandbox
    assert not (root / "autograded" / "slow" / "01_keyframing" / "01_keyframing_exercises.ipynb").exists()
    _graded_after(root, "slow")
    assert _scores(root, "solutions")["01_keyframing"][0] == 1


def _graded_after(root, student):
    done_at = (root / "rotlab-grading" / "01_keyframing" / student / "01_keyframing_exercises.json").stat().st_mtime
    after = [p for p in (root / "rotlab-grading" / "01_keyframing").glob("*/01_keyframing_exercises.json")
             if p.stat().st_mtime > done_at]
    assert after, f"no notebook was graded after {student}'s"


def test_the_class_mistakes_table_and_chart(course, tmp_path):
    proc = subprocess.run([sys.executable, "-m", "rotlab.grading", "mistakes", str(course["root"]),
                           "--png", str(tmp_path / "m.png"), "--csv", str(tmp_path / "m.csv")],
                          env=_env(), capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    with open(tmp_path / "m.csv", newline="") as f:
        rows = {(r["exercise"], r["mistake"]): int(r["students"]) for r in csv.DictReader(f)}
    # mixed: ry's sines swapped (transposed), composition order reversed; standins: the library standing in
    assert rows[("ry", "transposed matrix (the inverse)")] >= 1, rows
    assert rows[("composition-order", "multiplication order")] >= 1, rows
    assert rows[("rx", "library stand-in")] >= 4, rows
    assert (tmp_path / "m.png").stat().st_size > 10_000


def test_tampered_locked_cell_and_deleted_check_cell(course):
    root = course["root"]
    for student, reason in (("locked_edit", "the locked cell camera-angles-check was edited"),
                            ("deleted", "the check cell gimbal-lock-check was deleted")):
        score, _, flagged = _scores(root, student)["04_euler_angles"]
        assert score == 0 and flagged, student
        with _gradebook(root) as gb:
            nb = gb.find_submission_notebook("04_euler_angles_exercises", "04_euler_angles", student)
            assert any(reason in (c.auto_comment or "") for c in nb.comments), student


def test_no_checksum_warnings_for_untouched_cells(course):
    log = course["logs"]["autograde"].stdout + course["logs"]["autograde"].stderr
    changed = [line for line in log.splitlines() if "has changed!" in line]
    # only the students who edited a locked cell or its metadata
    assert changed and all("camera-angles-check" in line or "euler-80-why" in line or "gimbal-lock-check" in line
                           for line in changed), changed
    assert len(changed) <= 4, changed


def test_edited_metadata_fails_autograde_and_the_report_lists_it(course):
    root = course["root"]
    log = course["logs"]["autograde"].stdout + course["logs"]["autograde"].stderr
    assert "Inconsistent checksums" in log
    assert not (root / "autograded" / "metadata" / "04_euler_angles" / "04_euler_angles_exercises.ipynb").exists()
    proc = subprocess.run([sys.executable, "-m", "rotlab.grading", "report", str(root)], env=_env(),
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 1, proc.stderr
    rows = {tuple(line.split("\t")[:2]): line.split("\t")[2:] for line in proc.stdout.splitlines()}
    assert rows[("04_euler_angles", "metadata")][1] == "autograde failed"
    assert "Inconsistent checksums" in rows[("04_euler_angles", "metadata")][2]
    assert rows[("04_euler_angles", "solutions")][:2] == [f"{POINTS['04_euler_angles']}/{POINTS['04_euler_angles']}", "ok"]
    for student in (*FLAGGED_ATTACKS, "locked_edit", "deleted"):
        assert rows[("04_euler_angles", student)][1] == "needs manual grade", student
    assert rows[("03_basic_rotations", "standin")][1] == "ok"
    assert rows[("01_keyframing", "slow")][1] == "autograde failed"
    assert f"time limit ({TIME_LIMIT} s)" in rows[("01_keyframing", "slow")][2]
    assert rows[("01_keyframing", "hang")][1] == "needs manual grade"
    assert "the kernel stopped answering" in rows[("01_keyframing", "hang")][2]


def test_export_has_every_student_and_assignment(course):
    with open(course["root"] / "grades.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    total = {}
    for r in rows:
        total[r["student_id"]] = total.get(r["student_id"], 0) + float(r["raw_score"])
    assert total["solutions"] == TOTAL and total["untouched"] == 0 and total["mixed"] == sum(MIXED.values())


def test_feedback_carries_the_learners_explanation(course):
    html = (course["root"] / "feedback" / "mixed" / "04_euler_angles" / "04_euler_angles_exercises.html").read_text()
    assert "gimbal-lock: not quite" in html or "gimbal-lock: " in html
    assert "[graded]" in html  # the grader's reason, after the learner's feedback
    # never a bare "AssertionError:" line
    assert "ExerciseCheckFailed</span>: euler-80" in html.replace("\n", "") or "ExerciseCheckFailed: euler-80" in html
    # ... and nothing of the hidden tests: no test code, hidden inputs or expected values (the formgrader keeps them)
    assert "BEGIN HIDDEN TESTS" not in html and "_g_why" not in html and "_g_tampered" not in html


def test_validate_fails_names_the_exercises_and_passes_full_solutions(course):
    out = course["logs"]["validate"].stdout
    # one verdict per notebook, in the order given
    blocks = re.split(r"(?m)^(?=VALIDATION FAILED|Success!|THE CONTENTS OF|NOTEBOOK CELL TYPES)", out)[1:]
    assert len(blocks) == len(course["logs"]["validated"]), out
    by_file = dict(zip(course["logs"]["validated"], blocks))
    assert "Success! Your notebook passes all the tests." in by_file["solutions"]
    for student, failing, passing in (("untouched", ("euler-80", "camera-angles", "gimbal-lock"), ()),
                                      ("mixed", ("gimbal-lock",), ("camera-angles",))):
        text = by_file[student]
        assert "VALIDATION FAILED" in text, text
        for ex in failing:
            assert f"ExerciseCheckFailed: {ex}: " in text, (student, ex)
        for ex in passing:
            assert f"ExerciseCheckFailed: {ex}: " not in text, (student, ex)
    # validate runs the same grader: whatever the attack did in the kernel, an unanswered notebook fails.
    for student in ATTACKS:
        assert "VALIDATION FAILED" in by_file[student], student
        # (nbgrader cuts each line at 80 characters: the reason itself is in the notebook and the gradebook)
        said = ("euler-80: cannot check this answer" if student in ("exit_kernel", "spoof_builtins")
                else "euler-80: not attempted")
        assert said in by_file[student], (student, by_file[student])
    # nbgrader's own checksums: an edited locked cell or edited metadata fails validation ...
    for student in ("locked_edit", "metadata"):
        assert by_file[student].startswith("THE CONTENTS OF"), student
    # ... a deleted check cell does not (validate has no record of it); grading flags it (above).
    assert by_file["deleted"].startswith("Success!")


def test_release_sources_give_no_answer(course):
    """nbgrader's release (the text learners fetch) holds no answer either (tests/test_released_answers.py runs them)."""
    answers = load_file(ROOT / "tests" / "test_released_answers.py")
    root = course["root"]
    # nor a hidden case: the records stay in source/.hidden_tests, the seed and the hashes beside the gradebook
    assert (root / "source" / ".hidden_tests" / "03_basic_rotations" / "03_basic_rotations_exercises.json").exists()
    for folder in ("release", "autograded", "feedback", str(course["exchange"])):
        leaked = [p for p in (root / folder).rglob("*") if p.suffix == ".json" or "hidden" in p.name or "seed" in p.name]
        assert not leaked, leaked
    for name in NOTEBOOKS:
        nb = nbformat.read(course["root"] / "release" / name / f"{name}_exercises.ipynb", as_version=4)
        assert not answers._find(answers._texts(nb), answers.ANSWERS[name]), name


def test_formgrader_starts_from_the_course_folder_and_sees_the_class(course):
    """`jupyter lab` (here: `jupyter server`) from the course folder serves nbgrader's formgrader on this gradebook."""
    import json
    import socket
    import urllib.request

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    token = "rotlab-test"
    args = [str(BIN / "jupyter"), "server", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
            f"--IdentityProvider.token={token}", "--allow-root"]
    server = subprocess.Popen(args, cwd=course["root"], env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        deadline, data = time.time() + 90, None
        while time.time() < deadline and data is None:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/formgrader/api/assignments?token={token}", timeout=10) as r:
                    data = json.loads(r.read())
            except OSError:
                if server.poll() is not None:
                    raise AssertionError(server.stderr.read())
                time.sleep(0.5)
        assert data is not None, "the formgrader did not answer"
        by_name = {a["name"]: a for a in data}
        assert sorted(by_name) == NOTEBOOKS
        assert by_name["04_euler_angles"]["num_submissions"] >= 12
    finally:
        server.terminate()
        server.wait(timeout=30)


def test_a_changed_hidden_case_stops_autograde_naming_the_cell(course):
    """Last (it leaves old_table's notebook 3 ungraded): one expected value changed in source/ stops the assignment."""
    import json

    root = course["root"]
    path = root / "source" / ".hidden_tests" / "03_basic_rotations" / "03_basic_rotations_exercises.json"
    original = path.read_text()
    data = json.loads(original)
    data["cells"]["ry-check"]["cases"][0]["expect"][0][0] += 0.5
    path.write_text(json.dumps(data))
    try:
        done = _run(["autograde", "03_basic_rotations", "--student=old_table", "--force"], root, ok=(1,))
    finally:
        path.write_text(original)
    log = done.stdout + done.stderr
    assert "the hidden cases of check cell ry-check (03_basic_rotations/03_basic_rotations_exercises) do not match " \
           "the hash make course recorded" in log, log[-3000:]
    assert "autograde of 03_basic_rotations stops here" in log
    assert not (root / "autograded" / "old_table" / "03_basic_rotations" / "03_basic_rotations_exercises.ipynb").exists()
    record = _verdicts(root, "old_table", "03_basic_rotations")
    assert record["status"] == "hidden tests" and "check cell ry-check" in record["reason"], record
