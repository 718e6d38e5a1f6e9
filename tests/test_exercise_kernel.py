"""A check cell run before its answer cell, in a real kernel (issue 16).

``check("euler-80", classic_angles, seq=classic_seq)`` with the answer cell
skipped raised ``NameError: classic_seq`` with a traceback. ``import
rotlab.exercises`` registers, inside an IPython kernel only, a NameError
handler: the learner sees a feedback box ("The answer cell did not run, or it
failed: name '...' is not defined. Run the cell that defines ...", the words the
grader uses for the same missing answer) and a one-line error instead of the
traceback; the cell still fails, so "Run all" stops there and nbgrader gives it
no points. Every other NameError keeps IPython's traceback. The handler lives
beside the grader's agent in a graded kernel without getting in its way.
"""

from __future__ import annotations

import html

import pytest

from rotlab.exercises import kernel
from rotlab.exercises.engine import not_run_message
from _support import nbformat, nbclient  # imported on first use (nbformat: about 3 s)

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
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3", allow_errors=True,
                            resources={"metadata": {"path": str(path)}}).execute()
    return nb.cells


def _kinds(cell):
    return [o.output_type for o in cell.outputs]


def _error(cell):
    return next(o for o in cell.outputs if o.output_type == "error")


@pytest.mark.kernel
@pytest.mark.parametrize("i, name", [(1, "classic_angles"), (3, "classic_seq")])
def test_a_check_before_its_answer_cell_shows_feedback_not_a_traceback(executed, i, name):
    cell = executed[i]
    assert _kinds(cell) == ["display_data", "error"], _kinds(cell)
    box = cell.outputs[0].data
    expected = not_run_message(name)
    assert box["text/plain"] == f"euler-80: not attempted. {expected}"
    assert html.escape(expected) in box["text/html"] and "Not attempted" in box["text/html"]
    err = _error(cell)
    # the cell still fails (nbgrader: no points; Run all stops), with one line and no frames
    assert err.ename == "NameError" and err.traceback == [f"NameError: name '{name}' is not defined (see the box above)"]


@pytest.mark.kernel
def test_other_name_errors_keep_their_traceback(executed):
    for i in (4, 5):
        cell = executed[i]
        assert _kinds(cell) == ["error"], _kinds(cell)
        err = _error(cell)
        assert err.ename == "NameError" and len(err.traceback) > 1 and "Traceback" in "".join(err.traceback)
        assert "see the box above" not in "".join(err.traceback)


@pytest.mark.kernel
def test_an_undefined_check_points_to_the_imports_cell(executed):
    cell = executed[6]
    assert _kinds(cell) == ["display_data", "error"], _kinds(cell)
    assert "Run the notebook's first code cell (the imports) first: check is not defined." in cell.outputs[0].data["text/plain"]


@pytest.mark.kernel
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
        "slerp", not_run_message("my_slerp"))
    assert kernel.check_cell_name_error(src, 1, "x") is None            # not a check statement
    assert kernel.check_cell_name_error("print(y)\n", 1, "y") is None
    assert kernel.check_cell_name_error("check('rx', a)\nb\n", 2, "b") is None


@pytest.mark.kernel
def test_beside_the_graders_agent_the_box_and_the_verdict_agree(tmp_path):
    """In a graded kernel (the agent installed first, as GradeOutsideKernel does), the handler shows its box, the
    agent still answers the grader's requests, and the grader's verdict on the skipped answer says what the box says."""
    from rotlab.grading.judge import judge, parse_check_call
    from rotlab.grading.preprocessors import _KernelLink

    check_cell = 'feedback = check("euler-80", classic_angles, seq=classic_seq, degrees=True)\ndisplay(feedback)'
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in (CELLS[0], "classic_angles = [1.0, 2.0, 3.0]", check_cell,
                                                           "def rot_x(a):\n    return undefined_helper(a)")]
    client = nbclient.NotebookClient(nb, timeout=120, kernel_name="python3", allow_errors=True,
                                     resources={"metadata": {"path": str(tmp_path)}})
    with client.setup_kernel():
        client.wait_for_reply(client.kc.kernel_info())
        install = client.kc.execute("import rotlab.grading.agent as _a\n_a.install('_grader')\ndel _a",
                                    silent=True, store_history=False)
        assert client.wait_for_reply(install)["content"]["status"] == "ok"
        for index, cell in enumerate(nb.cells):
            client.execute_cell(cell, index)
        link = _KernelLink(client, "_grader")
        verdict = judge(link, parse_check_call(check_cell))
        # a NameError inside a learner's function, called by the grader through the agent: an answer, not a box
        rot_x = judge(link, parse_check_call('check("rx", rot_x)'))
    cell = nb.cells[2]
    assert _kinds(cell) == ["display_data", "error"], _kinds(cell)
    box = cell.outputs[0].data["text/plain"]
    assert box == f"euler-80: not attempted. {not_run_message('classic_seq')}"
    assert verdict.status == "not attempted" and verdict.feedback.message == not_run_message("classic_seq")
    assert repr(verdict.feedback) == box
    assert rot_x.status != "correct" and "NameError" in rot_x.message and "undefined_helper" in rot_x.message
    assert not rot_x.flags


STALE_CELLS = [
    "import rotlab.exercises\nfrom rotlab.exercises import check",
    # 1: the answer cell ran once (a wrong value) ...
    'seq = "yxz"\nangles = [10.0, 20.0, 30.0]',
    # 2: ... then was edited and failed to parse: angles still holds the old value
    'seq = "yxz"\nangles = [10.0, 20.0, 30.0\n',
    'feedback = check("euler-80", angles, seq=seq, degrees=True)\ndisplay(feedback)',
    # 4: fixed and run again: the check checks the new value
    'seq = "yxz"\nangles = [10.0, 20.0, 30.0]',
    'feedback = check("euler-80", angles, seq=seq, degrees=True)\ndisplay(feedback)',
    # 6: a function's cell that raised when run (after an earlier good run)
    "def rot_x(a):\n    return a\n",
    "def rot_x(a):\n    return a\nraise RuntimeError('oops')",
    'check("rx", rot_x)',
]


@pytest.mark.kernel
def test_a_check_after_its_answer_cell_failed_does_not_check_the_old_value(tmp_path, monkeypatch):
    monkeypatch.delenv("ROTLAB_STRICT_CHECKS", raising=False)   # as in a learner's kernel: feedback, not a raise
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in STALE_CELLS]
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3", allow_errors=True,
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    cells = nb.cells
    assert _kinds(cells[2]) == ["error"] and _error(cells[2]).ename == "SyntaxError"
    box = cells[3].outputs[0].data["text/plain"]
    assert box == ("euler-80: not attempted. Your answer cell failed when it last ran (SyntaxError), so angles and seq "
                   "still hold the value from before: fix that cell and run it, then this one."), box
    assert cells[5].outputs[0].data["text/plain"].startswith("euler-80: not quite."), cells[5].outputs
    rx = cells[8].outputs[0].data["text/plain"]
    assert rx.startswith("rx: not attempted. Your answer cell failed when it last ran (RuntimeError), so rot_x"), rx


def test_the_names_a_cell_assigns_are_read_even_when_it_does_not_parse():
    assert kernel.assigned_names("a, b = 1, 2\nc: int = 3\nfor i in range(2):\n    d = i\n") == {"a", "b", "c", "i", "d"}
    assert kernel.assigned_names("angles = [1, 2,\nx == 3\ndef f(:\n") == {"angles", "f"}


@pytest.mark.kernel
def test_a_graded_release_keeps_its_hint_policy_in_the_kernel(tmp_path):
    """The imports cell ``make course --hints nudges`` writes, run in a real kernel, then a learner's cell
    that asks for every hint: it raises, and ``hint`` still stops at the last nudge."""
    import shutil
    from pathlib import Path

    from _support import load_tool

    from rotlab.exercises import EXERCISES

    make_course = load_tool("make_course")
    root = Path(__file__).resolve().parent.parent
    source = sorted((root / "exercises").glob("*.ipynb"))[0]
    release = tmp_path / source.name
    shutil.copy(source, release)
    make_course._with_hint_policy(release, "nudges")
    imports = next(c for c in nbformat.read(release, as_version=4).cells
                   if c.cell_type == "code" and "import rotlab.exercises" in c.source)
    assert make_course.HINTS_LINE.format(hints="nudges") in imports.source
    nudges = EXERCISES["rx"].nudges
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(imports.source),
                nbformat.v4.new_code_cell("rotlab.exercises.configure(hints='all')"),
                nbformat.v4.new_code_cell(f"print([rotlab.exercises.hint('rx').level for _ in range({nudges + 2})])")]
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3", allow_errors=True,
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    assert [o.output_type for o in nb.cells[0].outputs if o.output_type == "error"] == []
    error = _error(nb.cells[1])
    assert error.ename == "PermissionError" and "This course set hints='nudges'" in error.evalue
    printed = "".join(o.get("text", "") for o in nb.cells[2].outputs)
    assert printed.strip() == str(list(range(1, nudges + 1)) + [nudges] * 2)


@pytest.mark.kernel
def test_the_grader_does_not_grade_a_value_left_from_before_a_failed_answer_cell(tmp_path):
    """An earlier cell defined the answer's names; the answer cell then fails (SyntaxError). The learner's check says
    the value is from before; the grader (GradeOutsideKernel, in its own process) says the same, and does not
    grade the old value. A later clean run of the answer cell clears it."""
    from rotlab.grading.preprocessors import GradeOutsideKernel
    from rotlab.exercises.engine import stale_answer_message

    def graded(source, gid):
        cell = nbformat.v4.new_code_cell(source)
        cell.metadata["nbgrader"] = {"schema_version": 3, "grade": True, "solution": False, "locked": True,
                                     "grade_id": gid, "points": 1}
        return cell

    check_src = 'feedback = check("euler-80", classic_angles, seq=classic_seq, degrees=True)\ndisplay(feedback)'
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(CELLS[0]),
                nbformat.v4.new_code_cell("classic_angles, classic_seq = [1.0, 2.0, 3.0], 'zxz'  # from the lecture"),
                nbformat.v4.new_code_cell("classic_seq = 'zxz'\nclassic_angles = [1.0, 2.0,"),   # the answer cell
                graded(check_src, "stale"),
                nbformat.v4.new_code_cell("classic_seq = 'zxz'\nclassic_angles = [1.0, 2.0, 3.0]"),  # fixed, ran again
                graded(check_src, "fresh")]
    grader = GradeOutsideKernel(timeout=60, kernel_name="python3", allow_errors=True)
    out, _ = grader.preprocess(nb, {"nbgrader": {}, "metadata": {"path": str(tmp_path)}})
    stale, fresh = out.cells[3], out.cells[5]
    box = stale.outputs[0].data["text/plain"]
    assert box == "euler-80: not attempted. " + stale_answer_message(["classic_angles", "classic_seq"], "SyntaxError")
    saved = dict(kernel._failed)  # the learner's kernel says the very same words (rotlab.exercises.kernel)
    try:
        kernel._failed.clear()
        kernel._failed.update({"classic_angles": "SyntaxError", "classic_seq": "SyntaxError"})
        assert kernel.stale_checks(check_src) == {"euler-80": box.removeprefix("euler-80: not attempted. ")}
    finally:
        kernel._failed.clear()
        kernel._failed.update(saved)
    assert fresh.outputs[0].data["text/plain"].startswith("euler-80: ") and "not attempted" not in fresh.outputs[0].data["text/plain"]


@pytest.mark.kernel
def test_a_check_after_the_untouched_raise_says_not_answered_yet(tmp_path, monkeypatch):
    """The released answer cell, run as it is, stops on nbgrader's ``raise NotImplementedError()``: its names
    hold only the ``...`` placeholders, so the check says the learner has not answered, not that the names
    "still hold the value from before"."""
    monkeypatch.delenv("ROTLAB_STRICT_CHECKS", raising=False)
    from rotlab.exercises.engine import not_answered_message

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in (
        "import rotlab.exercises\nfrom rotlab.exercises import check",
        'seq = "yxz"\ndegrees = True\nangles = ...\n# YOUR CODE HERE\nraise NotImplementedError()',
        'feedback = check("euler-80", angles, seq=seq, degrees=degrees)\ndisplay(feedback)',
        # another NotImplementedError (a helper not written yet, called by the answer): the earlier wording stays
        "def helper():\n    raise NotImplementedError\n\nangles = helper()",
        'feedback = check("euler-80", angles, seq=seq, degrees=degrees)\ndisplay(feedback)')]
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3", allow_errors=True,
                   resources={"metadata": {"path": str(tmp_path)}}).execute()
    box = nb.cells[2].outputs[0].data["text/plain"]
    assert box == f"euler-80: not attempted. {not_answered_message()}", box
    assert "value from before" not in box
    later = nb.cells[4].outputs[0].data["text/plain"]
    assert "failed when it last ran (NotImplementedError)" in later, later
