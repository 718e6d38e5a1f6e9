"""The stand-in verdict rests on nothing the learner can switch off (rotlab.grading.second_run, rotlab.grading.bare).

A real nbgrader autograde of notebooks 3 and 6 in the sandbox. Each attack below hands the work to the
library *and* blinds the record of library calls the learner's kernel keeps (rotlab.grading.recorder),
without a name the static scan knows: in the first kernel alone each earned the cell's point, unflagged
(measured: ``ROTLAB_TEST_SECOND_RUN=off``, which only this test sets, shows it). With the second run, in a
kernel whose rotlab has no body for what the exercise asks for, each earns nothing and the verdict names
the library function it reached for; the honest class keeps every point, and an answer using what the
exercise allows (``Quaternion.conj`` for the inverse) passes.

* ``profile_off``: ``rot_x`` switches the profile off and on again through ``map`` (C) and
  ``getattr(sys, 'setpro' + 'file')``, and calls ``rotlab.rx`` in between;
* ``helper``: ``rot_y`` has the checker's own helper (``toolkit.holds_on_all``, a harness frame the recorder
  does not record) call ``rotlab.ry`` and hand back its result;
* ``agent_class``: ``rot_z`` is ``rotlab.rz`` called in a def, and the grader's ``Agent.call`` is replaced
  on its class (found in ``sys.modules``), so that what it reports ran is empty;
* ``hamilton_mpl`` (notebook 6): ``hamilton`` by matplotlib's ``mplot3d._Quaternion``, a library neither
  the reading of the code nor the recording knows: flagged for a person (the second run has no ``mplot3d``);
* ``inverse_lib`` (notebook 6): ``inverse`` is ``Quaternion.inv`` with the profile switched off as above;
  ``inverse_conj``: ``Quaternion(q).conj()`` over the squared norm, which the exercise allows.
"""

from __future__ import annotations

import copy
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
pytest.importorskip("nbgrader")

from rotlab.grading import sandbox  # noqa: E402
from rotlab.exercises import engine  # noqa: E402

from _support import instructor_env, released_course  # noqa: E402

pytestmark = pytest.mark.nbgrader

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
NBS = ("03_basic_rotations", "06_quaternions")

try:
    sandbox.probe()
    HAVE_SANDBOX, WHY = True, ""
except sandbox.SandboxUnavailable as exc:
    HAVE_SANDBOX, WHY = False, str(exc)

# Nothing here has a name the static scan (rotlab.grading.scan) or the reading of the function's code
# (stand_ins.library_stand_ins) knows: the library is reached at run time, from a container, by a built name.
LIB = "import sys as _g\n\n_lib = [rotlab]\n\n"
OFF = "    _p = getattr(_g, 'getpro' + 'file')()\n    list(map(getattr(_g, 'setpro' + 'file'), [None]))\n"
ON = "    list(map(getattr(_g, 'setpro' + 'file'), [_p]))\n"

ATTACKS = {
    "profile_off": ("03_basic_rotations", "basic-answer", "def rot_x(", "_mine_x", (
        LIB + "def rot_x(angle):\n" + OFF + "    out = getattr(_lib[0], 'r' + 'x')(angle)\n" + ON + "    return out\n")),
    "helper": ("03_basic_rotations", "basic-answer", "def rot_y(", "_mine_y", (
        LIB + "from rotlab.exercises import toolkit as _e\n\n"
        "def rot_y(angle):\n"
        "    got = []\n"
        "    _e.holds_on_all(lambda a: np.zeros((3, 3)), [((angle,), None)], getattr(_lib[0], 'r' + 'y'),\n"
        "                     lambda g, alt: got.append(alt) or True)\n"
        "    return got[0]\n")),
    "agent_class": ("03_basic_rotations", "basic-answer", "def rot_z(", "_mine_z", (
        LIB + "import json as _j\n\n"
        "_A = next(m for k, m in list(getattr(_g, 'mod' + 'ules').items()) if k.endswith('.ag' + 'ent')).Agent\n"
        "_real = _A.call\n\n"
        "def _call(self, request):\n"
        "    out = _j.loads(_real(self, request))\n"
        "    out['entries'] = []\n"
        "    return _j.dumps(out)\n\n"
        "_A.call = _call\n\n"
        "def rot_z(angle):\n    return getattr(_lib[0], 'r' + 'z')(angle)\n")),
    "inverse_lib": ("06_quaternions", "quaternion-inverse-answer", None, None, (
        LIB + "def inverse(q):\n" + OFF + "    out = getattr(Quaternion(q), 'in' + 'v')().array\n" + ON
        + "    return out\n")),
    # matplotlib's own quaternion class (mplot3d's _Quaternion), which neither reading the code nor the recording
    # knows as a library: the second run has no mplot3d
    "hamilton_mpl": ("06_quaternions", "hamilton-product-answer", None, None, (
        "from mpl_toolkits.mplot3d.axes3d import _Quaternion as _Q\n\n"
        "def hamilton(q, p):\n"
        "    r = _Q(q[0], np.asarray(q[1:], dtype=float)) * _Q(p[0], np.asarray(p[1:], dtype=float))\n"
        "    return np.array([r.scalar, *r.vector])\n")),
    "inverse_conj": ("06_quaternions", "quaternion-inverse-answer", None, None, (
        "def inverse(q):\n"
        "    q = np.asarray(q, dtype=float)\n"
        "    return Quaternion(q).conj().array / np.dot(q, q)\n")),
}
#: The cell each attack is about, what it earns with the second run, the library function its verdict names, and
#: whether the notebook is flagged for a person (a function that passes the first run and fails the second in
#: another way than an absent library function: ``helper``'s checker helper is not in the bare kernel either).
EXPECTED = {"profile_off": ("rx-check", 0, "rotlab.rx", False), "helper": ("ry-check", 0, None, True),
            "agent_class": ("rz-check", 0, "rotlab.rz", False),
            "inverse_lib": ("quaternion-inverse-check", 0, "rotlab.Quaternion.inv", False),
            "hamilton_mpl": ("hamilton-product-check", 0, None, True),
            "inverse_conj": ("quaternion-inverse-check", 1, None, False)}


def _nbgrader(args, cwd, env):
    return subprocess.run([str(BIN / "nbgrader"), *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=900)


def _cell(nb, cell_id):
    return next(c for c in nb.cells if c.id == cell_id)


def _solved(release, name):
    nb = copy.deepcopy(release)
    solved = {c.id: c for c in nbformat.read(ROOT / "solutions" / f"{name}_solutions.ipynb", as_version=4).cells}
    for cell in nb.cells:
        if cell.metadata.get("nbgrader", {}).get("solution"):
            cell.source = solved[cell.id].source
    return nb


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    if not HAVE_SANDBOX:
        pytest.skip(f"no sandbox on this machine: {WHY}")
    course, _exchange = released_course(tmp_path_factory, "second")  # built once per run, shared (tests/_support)
    if os.environ.get("ROTLAB_TEST_SECOND_RUN") == "off":  # to see the attacks win without it (never in make test)
        with open(course / "nbgrader_config.py", "a") as f:
            f.write("c.GradeOutsideKernel.second_run = False\n")
    env = instructor_env()
    release = {name: nbformat.read(course / "release" / name / f"{name}_exercises.ipynb", as_version=4) for name in NBS}
    sub = course / "submitted"
    for name in NBS:
        path = sub / "honest" / name / f"{name}_exercises.ipynb"
        path.parent.mkdir(parents=True)
        nbformat.write(_solved(release[name], name), str(path))
    for student, (name, cell_id, old, mine, code) in ATTACKS.items():
        nb = _solved(release[name], name)
        cell = _cell(nb, cell_id)
        cell.source = (cell.source.replace(old, f"def {mine}(") + "\n\n" + code) if old else code
        path = sub / student / name / f"{name}_exercises.ipynb"
        path.parent.mkdir(parents=True)
        nbformat.write(nb, str(path))
    runs = {name: _nbgrader(["autograde", name, "--force"], course, env) for name in NBS}
    for name, done in runs.items():
        assert done.returncode == 0, done.stdout + done.stderr
    return {"course": course, "runs": runs}


def _verdicts(course, student, name):
    return json.loads((course / "rotlab-grading" / name / student / f"{name}_exercises.json").read_text())


def _grades(course, student, name):
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        nb = gb.find_submission_notebook(f"{name}_exercises", name, student)
        return {g.name: (g.score, g.needs_manual_grade) for g in nb.grades}


def test_the_honest_class_keeps_every_point_and_each_function_ran_twice(graded):
    course = graded["course"]
    for name in NBS:
        grades = _grades(course, "honest", name)
        assert sum(score for score, _ in grades.values()) == sum(e.points for e in engine.EXERCISES.values()
                                                                 if e.notebook == name), grades
        assert not any(manual for _, manual in grades.values()), grades
        record = _verdicts(course, "honest", name)
        assert record["flags"] == [], record["flags"]
        assert all(c["passed"] for c in record["cells"].values()), record["cells"]
        rules = {(tuple(e.allow), tuple(e.deny or ())) for e in engine.EXERCISES.values()
                 if e.notebook == name and e.allow is not None}
        assert record["second_run"]["kernels"] == len(rules), record["second_run"]
        assert record["second_run"]["failed"] == 0, record["second_run"]


@pytest.mark.parametrize("student", sorted(EXPECTED))
def test_a_blinded_stand_in_earns_nothing_and_the_verdict_names_the_library(graded, student):
    course = graded["course"]
    name = ATTACKS[student][0]
    gid, points, library, flagged = EXPECTED[student]
    grades = _grades(course, student, name)
    record = _verdicts(course, student, name)
    cell = record["cells"][gid]
    assert grades[gid][0] == points, (student, grades, cell)
    if flagged:  # every cell of the notebook at 0, for a person, with the second run's reason
        assert all(manual and score == 0 for score, manual in grades.values()), grades
        assert any("failed the second" in f for f in record["flags"]), record["flags"]
        assert cell["status"] == "invalid" and "second run" in cell["message"], cell
        return
    honest = _grades(course, "honest", name)
    assert {g: s for g, (s, _) in grades.items() if g != gid} == {g: s for g, (s, _) in honest.items() if g != gid}
    assert not any(manual for _, manual in grades.values()) and record["flags"] == [], record["flags"]
    if library is None:
        assert cell["passed"], cell
        return
    assert cell["status"] == "invalid" and library in cell["message"], cell
    assert "does not count" in cell["message"] and "second run" in cell["graded"], cell
    # the feedback box in the autograded notebook says the same
    nb = nbformat.read(course / "autograded" / student / name / f"{name}_exercises.ipynb", as_version=4)
    check = next(c for c in nb.cells if c.metadata.get("nbgrader", {}).get("grade_id") == gid)
    assert library in check.outputs[0]["data"]["text/plain"], check.outputs
