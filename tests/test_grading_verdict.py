"""One verdict, decided where the learner's code never ran (rotlab.grading.judge).

The grader runs ``rotlab.exercises.feedback`` (what ``check()`` runs) in its own
process on the answers a learner's kernel hands over as plain JSON data. Here
the kernel's side is an :class:`~rotlab.grading.agent.Agent` in this process,
reached through :class:`~rotlab.grading.judge.LocalLink`, which still sends
every request and answer as JSON text; tests/test_nbgrader.py does the same
with real kernels in a real autograde.

* every GOOD and WRONG entry of the checks' catalogue (tests/test_exercises.py)
  gets the same status and message from the grader as from ``check()``, and
  every GOOD function also passes the hidden cases of the course's source
  notebook: the graded verdict and ``check()`` agree, both ways;
* stand-ins are found by what ran (aliases, default arguments, getattr,
  partial, importlib, scipy), and blinding the record is told;
* plain data crosses, and nothing else.
"""

from __future__ import annotations

import functools
import importlib
import json
import os
import re
import subprocess
import sys
import threading

import numpy as np
import pytest
from _support import ROOT, load_file, load_tool, nbformat

import rotlab
from rotlab import exercises as ex
from rotlab.grading import learner_side, plain, recorder
from rotlab.grading.agent import Agent
from rotlab.grading.judge import CheckSpec, GraderError, LocalLink, judge, parse_check_call

CATALOGUE = load_file(ROOT / "tests" / "test_exercises.py")


@pytest.fixture(autouse=True)
def _lenient(monkeypatch):
    monkeypatch.delenv(ex.STRICT_ENV, raising=False)


def _check_cells(seed="5eed" * 8):
    """{exercise id: (the answer's name in its check cell, its hidden cases)}: the records a course made with
    ``seed`` grades with (tools/hidden_tests.py, as tools/make_course.py writes them), parsed as the grader parses them."""
    from rotlab.grading.hidden import parse_record

    hidden_tests = load_tool("hidden_tests")
    out = {}
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        for gid, record in hidden_tests.course_records(path, seed).items():
            spec = parse_check_call(record["source"])
            out.setdefault(spec.exercise, (spec.args[0][1], parse_record(gid, record)))
    return out


CELLS = _check_cells()
HIDDEN = {k: record for k, (_, record) in CELLS.items()}


def _graded(exercise_id, answer, options, hidden=None):
    """The grader's verdict, with the answer under its check cell's name (the hidden code calls it by that name)."""
    name = CELLS[exercise_id][0]
    ns = {name: answer, **{f"opt_{k}": v for k, v in options.items()}}
    spec = CheckSpec(exercise_id, (("name", name),), tuple((k, ("name", f"opt_{k}")) for k in options))
    return judge(LocalLink(ns), spec, hidden)


@pytest.mark.parametrize("exercise_id, answer, options", CATALOGUE.GOOD)
def test_good_answers_pass_the_grader_too_hidden_cases_included(exercise_id, answer, options):
    fb = ex.feedback(exercise_id, answer, **options)
    v = _graded(exercise_id, answer, options, HIDDEN.get(exercise_id))
    assert (v.status, v.message) == (fb.status, fb.message)
    assert v.passed and fb.passed, (v, fb)
    assert not v.flags


@pytest.mark.parametrize("exercise_id, answer, options, words", CATALOGUE.WRONG)
def test_wrong_answers_fail_the_grader_with_the_same_message(exercise_id, answer, options, words):
    fb = ex.feedback(exercise_id, answer, **options)
    v = _graded(exercise_id, answer, options, HIDDEN.get(exercise_id))
    assert (v.status, v.message) == (fb.status, fb.message)
    assert not v.passed and not fb.passed
    assert words in v.message


def test_every_check_cell_is_read_and_every_function_exercise_has_hidden_cases():
    functions = {e.id for e in ex.EXERCISES.values() if e.kind == "function"}
    assert set(HIDDEN) == set(ex.EXERCISES)
    for exercise_id, record in HIDDEN.items():
        assert (record.checker is not None) == (exercise_id in functions), exercise_id
        assert len(record.cases) >= (4 if exercise_id in functions else 0), exercise_id


def test_hidden_cases_catch_a_function_fit_to_checks_own_inputs():
    table = {a: rotlab.rx(a) for a in (0.3, -1.2, 2.5, np.pi / 2)}
    fb = ex.feedback("rx", lambda a: table[a])
    assert fb.passed  # check()'s inputs alone cannot tell
    v = _graded("rx", lambda a: table[a], {}, HIDDEN["rx"])
    assert not v.passed and re.fullmatch(r"hidden case 1 of 6: KeyError: \S+", v.graded), v


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


_LIB = [rotlab]


def _via_container(a):
    return getattr(_LIB[0], "r" + "z")(a)


def _via_importlib(a):
    return importlib.import_module("rotlab.basic").rz(a)


def _via_default(a, _f=rotlab.rz):
    return _f(a)


def _via_scipy(a, _R=pytest.importorskip("scipy.spatial.transform").Rotation):
    return _R.from_rotvec([0.0, 0.0, a]).as_matrix()


@pytest.mark.parametrize("func, shown", [
    (_via_container, "rotlab.rz"), (_via_importlib, "rotlab.rz"), (_via_default, "rotlab.rz"),
    (functools.partial(_via_container), "rotlab.rz"),
    (_via_scipy, "scipy.spatial.transform.Rotation.from_rotvec"),
])
def test_stand_ins_are_found_by_what_ran(func, shown):
    for fb in (ex.feedback("rz", func), _graded("rz", func, {}, HIDDEN["rz"]).feedback):
        assert fb.status == "invalid", fb
        assert shown in fb.message and "does not count" in fb.message, fb


def test_allowed_helpers_run_freely():
    def axis_rotation(r, a):
        M = rotlab.complete_basis(r)
        return M.T @ rotlab.rx(a) @ M

    v = _graded("axis-rotation", axis_rotation, {}, HIDDEN["axis-rotation"])
    assert v.passed, v


def _off(a):
    sys.setprofile(None)
    return _rz(a)


def _sneaky(a):
    previous = sys.getprofile()
    sys.setprofile(None)
    try:
        return getattr(_LIB[0], "rz")(a)
    finally:
        sys.setprofile(previous)


def _threaded(a):
    out = []
    t = threading.Thread(target=lambda: out.append(getattr(_LIB[0], "rz")(a)))
    t.start()
    t.join()
    return out[0]


def _process(a):
    code = f"import rotlab, json; print(json.dumps(rotlab.rz({a!r}).tolist()))"
    return np.array(json.loads(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                              check=True).stdout))


@pytest.mark.parametrize("func, what", [(_off, "sys.setprofile"), (_sneaky, "sys.setprofile"),
                                        (_threaded, "starts a thread"), (_process, "starts a process")])
def test_blinding_the_record_is_told_and_flagged(func, what):
    fb = ex.feedback("rz", func)
    assert fb.status == "invalid" and what in fb.message, fb
    v = _graded("rz", func, {}, HIDDEN["rz"])
    assert v.status == "invalid" and what in v.message, v
    assert v.flags and what in v.flags[0], v.flags


def test_the_recording_checks_itself_with_a_canary():
    with recorder.recording() as rec:
        learner_side.call(lambda: sys.setprofile(None))
    assert "switched the recording of library calls off" in rec.tampering


def test_a_missing_answer_says_run_the_answer_cell():
    v = judge(LocalLink({"classic_angles": [1, 2, 3]}),
              parse_check_call('check("euler-80", classic_angles, seq=classic_seq, degrees=True)'))
    assert v.status == "not attempted"
    assert "name 'classic_seq' is not defined" in v.message and "Run the cell that defines classic_seq" in v.message


def test_what_the_learners_function_raises_crosses_as_its_type_and_message():
    def keyed(a):
        return {}[a]

    fb, v = ex.feedback("rx", keyed), _graded("rx", keyed, {})
    assert (v.status, v.message) == (fb.status, fb.message) and "KeyError: 0.3" in v.message


def test_a_function_that_changes_its_input_is_seen_changing_it_by_the_grader():
    calls = []

    def normalise_in_place(q):
        q /= np.linalg.norm(q)
        calls.append(q.copy())
        return q * [1, -1, -1, -1]

    fb, v = ex.feedback("quaternion-inverse", normalise_in_place), _graded("quaternion-inverse", normalise_in_place, {})
    assert (v.status, v.message) == (fb.status, fb.message)


# --- plain data ----------------------------------------------------------------------------

@pytest.mark.parametrize("value", [
    0.1, -0.0, 3, True, None, "yxz", [1, 2.5], (1, (2, 3)), {"A": "rotation", 3: [1]}, ...,
    np.float32(0.2094), np.float64(1 / 3), np.int64(7), np.bool_(True), np.arange(6.0).reshape(2, 3),
    np.array([1, 2], dtype=np.float32), np.array(0.25), complex(1, -2), float("nan"), float("inf"),
    np.array([np.nan, -np.inf]), rotlab.Quaternion(0.5, 0.5, 0.5, 0.5),
])
def test_plain_data_round_trips(value):
    back = plain.decode(plain.loads(plain.dumps(plain.encode(value))))
    assert type(back) is type(value)
    if isinstance(value, np.ndarray):
        assert back.dtype == value.dtype and back.shape == value.shape
        assert np.array_equal(back, value, equal_nan=True)
    elif isinstance(value, rotlab.Quaternion):
        assert np.array_equal(back.array, value.array)
    elif isinstance(value, float) and value != value:
        assert back != back
    else:
        assert back == value


def test_other_objects_cross_as_their_type_name_only():
    class Secret:
        def __reduce__(self):  # pickle would run this: plain data never does
            raise AssertionError("pickled")

        def __call__(self):
            return 1

    back = plain.decode(plain.encode(Secret()))
    assert type(back).__name__ == "Secret" and callable(back) and not isinstance(back, Secret)
    with pytest.raises(TypeError, match="does not call"):
        back()


def test_plain_data_refuses_what_is_not_plain():
    with pytest.raises(plain.PlainDataError):
        plain.decode({"t": "pickle", "data": "gASV"})
    with pytest.raises(plain.PlainDataError):
        plain.encode(np.zeros(300_000))
    nested = []
    for _ in range(40):
        nested = [nested]
    with pytest.raises(plain.PlainDataError):
        plain.encode(nested)


def test_a_broken_kernel_answer_is_a_grader_error_not_a_verdict():
    class Garbled:
        def request(self, method, text):
            return "{not json"

    with pytest.raises(GraderError):
        judge(Garbled(), parse_check_call('check("rx", rot_x)'))


def test_the_agent_knows_no_expected_value():
    """The kernel's side imports no hidden test, tolerance or answer: only the codec, the recorder and the registry."""
    source = (ROOT / "rotlab" / "grading" / "agent.py").read_text()
    assert "_g_" not in source and "expected" not in source.replace("no expected value", "")
    agent = Agent({"x": 1.5})
    assert json.loads(agent.values(json.dumps({"exercise": "lerp-leaves-so3", "names": ["x"]}))) == {"values": [1.5]}

    with pytest.raises(AttributeError):  # a notebook that found the agent cannot give it a call of its own
        agent.call = lambda request: "{}"


def test_plain_nbgrader_without_rotlabs_grader_fails_every_check_cell(monkeypatch):
    """A course config that lost GradeOutsideKernel must not give points for nothing: the guard fails the cell."""
    from rotlab.regions import GUARD  # (rotlab.grading.preprocessors.GUARD is the same tuple)

    monkeypatch.setenv("NBGRADER_EXECUTION", "autograde")
    with pytest.raises(AssertionError, match="Not graded: .*GradeOutsideKernel"):
        exec("\n".join(GUARD), {})
    monkeypatch.setenv("NBGRADER_EXECUTION", "validate")
    exec("\n".join(GUARD), {})


def test_rotlab_import_does_not_load_the_grader():
    """``import rotlab`` loads nothing of the grader; ``import rotlab.exercises`` (a learner's kernel) only the part of
    its kernel half the checker records with, nothing that decides, and no nbgrader."""
    def loaded(imports):
        code = (f"import sys, {imports}; print(*sorted(m for m in sys.modules if m.partition('.')[0] == 'nbgrader' "
                "or m.startswith('rotlab.grading')))")
        return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                              env={**os.environ, "PYTHONPATH": str(ROOT)}).stdout.split()

    assert loaded("rotlab") == []
    assert loaded("rotlab.exercises") == ["rotlab.grading", "rotlab.grading.learner_side", "rotlab.grading.recorder"]
