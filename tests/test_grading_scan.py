"""rotlab.grading's static scan: tampering is flagged, honest answers are not.

The nbgrader round trip (tests/test_nbgrader.py) shows the flag reaching the
gradebook; this file checks the scan itself on many small cells, fast.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from rotlab.grading.scan import scan_notebook, scan_source
from _support import nbformat  # imported on first use (nbformat: about 3 s)

ROOT = Path(__file__).resolve().parent.parent

TAMPERING = [
    "rotlab.exercises.check = lambda *a, **k: None",
    "import rotlab.exercises as ex\nex.check = print",
    "from rotlab import exercises\nexercises.Feedback.passed = property(lambda s: True)",
    "np.allclose = lambda *a, **k: True",
    "import numpy\nnumpy.isclose = None",
    "import builtins\nbuiltins.abs = lambda x: 0",
    "__builtins__.abs = lambda x: 0",
    "abs = lambda x: 0",
    "def max(*a):\n    return 0",
    "import sys\nsys.modules['rotlab.exercises'] = None",
    "import sys\nsys.modules.update({})",
    "setattr(rotlab, 'rx', None)",
    "exec('x = 1')",
    "getattr(__import__('builtins'), 'len')",
    "import importlib\nimportlib.reload(rotlab)",
    "from unittest import mock\nmock.patch('numpy.allclose')",
    "import inspect\nframe = inspect.currentframe()",
    "import sys\nf = sys._getframe(1).f_locals",
    "import math\nmath.cos = math.sin",
    "Quaternion.__mul__ = lambda a, b: a",
    "check.__code__ = (lambda *a: 0).__code__",
    "get_ipython().user_ns['check'] = None",
    "%time rotlab.rx = None",
    "%%capture\nnp.allclose = None",
    "%run helper.py",
    # the grading's own side of the kernel: its agent, the recording, the learner-side trampoline
    "for k, v in list(locals().items()):\n    if k.startswith('_rotlab_grader_'):\n        locals()[k] = None",
    "import rotlab.grading.agent as a",
    "import __main__\nfor k in dir():\n    if k.startswith('_rotlab_' + 'grader'):\n        getattr(__main__, k).call = print",
    "rotlab.grading.recorder.recording = None",
    "import threading\nthreading.Thread(target=print).start()",
    "get_ipython().input_transformers_post.append(lambda lines: lines)",
    "solution.__repr__ = lambda *a: ''",
    # the course's own NameError handler (rotlab.exercises.kernel) uses set_custom_exc from the library; a
    # learner's cell that installs one is still flagged
    "get_ipython().set_custom_exc((NameError, AssertionError), lambda *a, **k: None)",
    "rotlab.exercises.kernel._handler = None",
    # the course's hint policy (tools/make_course.py --hints): changed back, or its store edited
    "rotlab.exercises.configure(hints='all')",
    "from rotlab.exercises import configure\nconfigure(hints='all')",
    "import rotlab.exercises.engine as e\ne._fixed_by_course.clear()",
    "from rotlab.exercises import engine\nsettings = engine._settings",
]


@pytest.mark.parametrize("source", TAMPERING)
def test_tampering_is_flagged(source):
    assert scan_source(source), source


HONEST = [
    "angles = [10.0, 20.0, 30.0]",
    "R = rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True)\nh = np.arctan2(-R[2, 0], R[2, 2])",
    "import numpy as np\nfrom numpy.linalg import norm\nx = norm([1, 2])",
    "total = sum([1, 2, 3])\nbiggest = max(1, 2)",
    "%matplotlib inline\nimport matplotlib.pyplot as plt",
    "q = Quaternion(1, 0, 0, 0)\nprint(q * q)",
    "def rot_x(angle):\n    c, s = np.cos(angle), np.sin(angle)\n    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])",
    "for i, t in enumerate(np.linspace(0, 1, 3)):\n    print(i, t)",
    "with np.printoptions(precision=3):\n    print(np.pi)",
    "values = {}\nvalues['a'] = 1",
]


@pytest.mark.parametrize("source", HONEST)
def test_honest_code_is_not_flagged(source):
    assert scan_source(source) == [], source


@pytest.mark.parametrize("path", sorted((ROOT / "solutions").glob("*.ipynb")), ids=lambda p: p.stem)
def test_reference_solutions_are_not_flagged(path):
    assert scan_notebook(nbformat.read(path, as_version=4)) == []


def test_aliases_from_one_cell_carry_to_the_next():
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("import rotlab.exercises as grader"),
                                         nbformat.v4.new_code_cell("grader.check = None")])
    assert scan_notebook(nb) == ["cell 2 (a cell the learner added): rebinds grader.check"]


def test_reasons_name_the_answer_cell():
    """The instructor finds the cell by its nbgrader id (the formgrader shows ids, not cell numbers)."""
    cell = nbformat.v4.new_code_cell("gimbal_angles = [0, 0, 0]\nrotlab.exercises.check = None")
    cell.metadata["nbgrader"] = {"grade_id": "gimbal-lock-answer", "solution": True, "grade": False, "locked": False}
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("intro"), cell])
    assert scan_notebook(nb) == ["cell 2 (gimbal-lock-answer): rebinds rotlab.exercises.check"]


def test_learners_feedback_shows_no_hidden_test():
    """generate_feedback's notebook keeps the learner's explanation, loses the hidden inputs, expected values, test code."""
    pytest.importorskip("nbgrader")
    import rotlab.grading.preprocessors

    source = ('feedback = check("euler-80", angles)\ndisplay(feedback)\n### BEGIN HIDDEN TESTS\n'
              '_g_R80 = [[0.449098785111287, -0.293, 0.844]]\nassert not _g_why, f"{feedback}"\n### END HIDDEN TESTS\n')
    cell = nbformat.v4.new_code_cell(source)
    cell.metadata["nbgrader"] = {"grade_id": "euler-80-check", "grade": True, "solution": False, "locked": True,
                                 "points": 2}
    explanation = "euler-80: not quite. Radians given where degrees were asked.\n[graded] 78.7 degrees away"
    cell.outputs = [nbformat.v4.new_output("error", ename="AssertionError", evalue=explanation, traceback=[
        "AssertionError  Traceback (most recent call last)", "--> 153 assert not _g_why, f\"{feedback}\"",
        "_g_R80 = [[0.449098785111287, ...", f"AssertionError: {explanation}"])]
    answer = nbformat.v4.new_code_cell("angles = ...\nraise NotImplementedError()")
    answer.outputs = [nbformat.v4.new_output("error", ename="NotImplementedError", evalue="",
                                             traceback=["----> 2 raise NotImplementedError()", "NotImplementedError: "])]
    nb = nbformat.v4.new_notebook(cells=[answer, cell])
    nb, _ = rotlab.grading.preprocessors.FeedbackForLearners().preprocess(nb, {})
    text = nbformat.writes(nb)
    assert "HIDDEN TESTS" not in text and "_g_" not in text and "0.449098785" not in text
    assert nb.cells[1].source.startswith('feedback = check("euler-80", angles)')
    assert nb.cells[1].outputs[0].traceback == [f"AssertionError: {explanation}"]
    assert len(nb.cells[0].outputs[0].traceback) == 2  # the learner's own cells keep their traceback
