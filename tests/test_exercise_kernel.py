"""A check cell run before its answer cell, in a real kernel (issue 16).

``check("euler-80", classic_angles, seq=classic_seq)`` with the answer cell
skipped raised ``NameError: classic_seq`` with a traceback. ``import
rotlab.exercises`` registers, inside an IPython kernel only, a NameError
handler: the learner sees a feedback box ("Run the answer cell first (or fix
it, if it failed): ... is not defined.") and a one-line error instead of the
traceback; the cell still fails, so "Run all" stops there and nbgrader gives it
no points. Every other NameError keeps IPython's traceback.
"""

from __future__ import annotations

import nbformat
import pytest
from nbclient import NotebookClient

from rotlab.exercises import kernel

CELLS = [
    "import rotlab.exercises\nfrom rotlab.exercises import check",
    # 1: the answer cell was never run
    'feedback = check("euler-80", classic_angles, seq=classic_seq, degrees=True)\ndisplay(feedback)',
    # 2: the answer cell failed half way: classic_angles exists, classic_seq not
    "classic_angles = [1.0, 2.0, 3.0]",
    'feedback = check(\n    "euler-80",\n    classic_angles,\n    seq=classic_seq,\n    degrees=True,\n)\ndisplay(feedback)',
    # 4: a NameError of the learner's own, not in a check call
    "undefined_thing + 1",
    # 5: a NameError inside a function the cell calls (a bug there, not a skipped cell)
    "def f():\n    return check('rx', nope)\n\nf()",
    # 6: the imports cell skipped in a fresh namespace: check itself is undefined
    "del check\nfeedback = check('rx', rot_x)",
    "print('kernel alive')",
]


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in CELLS]
    path = tmp_path_factory.mktemp("kernel")
    NotebookClient(nb, timeout=120, kernel_name="python3", allow_errors=True,
                   resources={"metadata": {"path": str(path)}}).execute()
    return nb.cells


def _kinds(cell):
    return [o.output_type for o in cell.outputs]


def _error(cell):
    return next(o for o in cell.outputs if o.output_type == "error")


@pytest.mark.parametrize("i, name", [(1, "classic_angles"), (3, "classic_seq")])
def test_a_check_before_its_answer_cell_shows_feedback_not_a_traceback(executed, i, name):
    cell = executed[i]
    assert _kinds(cell) == ["display_data", "error"], _kinds(cell)
    box = cell.outputs[0].data
    expected = f"Run the answer cell first (or fix it, if it failed): {name} is not defined."
    assert box["text/plain"] == f"euler-80: not attempted. {expected}"
    assert expected in box["text/html"] and "Not attempted" in box["text/html"]
    err = _error(cell)
    # the cell still fails (nbgrader: no points; Run all stops), with one line and no frames
    assert err.ename == "NameError" and err.traceback == [f"NameError: name '{name}' is not defined (see the box above)"]


def test_other_name_errors_keep_their_traceback(executed):
    for i in (4, 5):
        cell = executed[i]
        assert _kinds(cell) == ["error"], _kinds(cell)
        err = _error(cell)
        assert err.ename == "NameError" and len(err.traceback) > 1 and "Traceback" in "".join(err.traceback)
        assert "see the box above" not in "".join(err.traceback)


def test_an_undefined_check_points_to_the_imports_cell(executed):
    cell = executed[6]
    assert _kinds(cell) == ["display_data", "error"], _kinds(cell)
    assert "Run the notebook's first code cell (the imports) first: check is not defined." in cell.outputs[0].data["text/plain"]


def test_the_kernel_goes_on(executed):
    assert executed[-1].outputs[0].text == "kernel alive\n"


def test_outside_a_kernel_nothing_is_installed():
    assert kernel.install() is False   # pytest is no IPython kernel

    class Shell:  # a kernel whose custom exception handler is someone else's: left alone
        kernel = object()
        custom_exceptions = (KeyError,)

        def set_custom_exc(self, *args):  # pragma: no cover - must not be called
            raise AssertionError("replaced another handler")

    assert kernel.install(Shell()) is False


def test_the_statement_is_read_from_the_cell_source():
    src = 'x = 1\nfeedback = check(\n    "slerp",\n    my_slerp,\n)\n'
    assert kernel.check_cell_name_error(src, 4, "my_slerp") == (
        "slerp", "Run the answer cell first (or fix it, if it failed): my_slerp is not defined.")
    assert kernel.check_cell_name_error(src, 1, "x") is None            # not a check statement
    assert kernel.check_cell_name_error("print(y)\n", 1, "y") is None
    assert kernel.check_cell_name_error("check('rx', a)\nb\n", 2, "b") is None
