"""A check cell run before its answer cell (or after the answer cell failed): feedback, not a traceback.

``check("euler-80", classic_angles, seq=classic_seq)`` in a cell whose answer
cell was skipped raises ``NameError: name 'classic_seq' is not defined`` before
``check`` is even called, so the checker cannot catch it. :func:`install`
(called by ``import rotlab.exercises``) registers, only inside an IPython
kernel, a custom exception handler for NameError (IPython's
``set_custom_exc``): when the failing statement of the cell is a
``check(...)`` call and the undefined name is one it passes, the learner sees
a feedback box, "The answer cell did not run, or it failed: name
'classic_seq' is not defined. Run the cell that defines classic_seq (fix it
first if it shows an error), then this one." (the grader's words for the same
missing answer, :func:`~rotlab.exercises.engine.not_run_message`), and a
one-line error instead of the traceback.
The cell still fails (an ``error`` output): "Run all" stops there as before,
and nbgrader gives it no points. Every other NameError is shown exactly as
IPython shows it.

A check cell run after its answer cell failed, where the answer still holds
an earlier value, would check that stale value. :func:`install` also registers
two cell events: after a cell fails, the names it assigns (read from its source,
also when it does not parse) are marked as left from before; a cell that runs
cleanly and assigns them again clears the mark. Before a cell runs, each
``check("<id>", ...)`` in it that passes a marked name is noted, and
:func:`~rotlab.exercises.check` then answers "not attempted: your answer cell
failed when it last ran (SyntaxError), so ... still holds the value from
before" instead of checking the old value.

The handler does nothing where another custom exception handler is already
installed (it would replace it) and nothing outside a kernel (plain Python,
pytest, a terminal IPython).
"""

from __future__ import annotations

import ast
import linecache
import re
import sys

from . import engine
from .boxes import NOT_ATTEMPTED, Feedback
from .engine import EXERCISES, NOT_ANSWERED, not_run_message, stale_answer_message

__all__ = ["install", "check_cell_name_error", "assigned_names", "mark_run", "stale_checks"]

#: Names a notebook's first code cell defines: undefined means the imports cell was not run.
_IMPORTED = frozenset({"check", "hint", "solution", "np", "rotlab", "Quaternion", "display"})


def _calls_check(node) -> bool:
    func = node.func
    return (isinstance(func, ast.Name) and func.id == "check") or (isinstance(func, ast.Attribute) and func.attr == "check")


def check_cell_name_error(source: str, lineno: int, name: str):
    """(exercise id, message) if line ``lineno`` of ``source`` lies in a statement calling ``check("<id>", ...)``
    that uses the undefined ``name``; else None."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return None
    for stmt in ast.walk(tree):
        if not isinstance(stmt, ast.stmt) or isinstance(stmt, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            continue
        if not (stmt.lineno <= lineno <= (stmt.end_lineno or stmt.lineno)):
            continue
        for node in ast.walk(stmt):
            if not (isinstance(node, ast.Call) and _calls_check(node)):
                continue
            used = {n.id for n in ast.walk(node) if isinstance(n, ast.Name)}
            if name not in used:
                continue
            first = node.args[0] if node.args else None
            exercise_id = first.value if isinstance(first, ast.Constant) and isinstance(first.value, str) else None
            if name in _IMPORTED:
                message = (f"Run the notebook's first code cell (the imports) first: {name} is not defined.")
            else:
                message = not_run_message(name)
            return exercise_id, message
    return None


def _innermost(tb):
    while tb.tb_next is not None:
        tb = tb.tb_next
    return tb


def _handler(shell, etype, value, tb, tb_offset=None):
    """IPython's custom exception handler for NameError (see :func:`install`)."""
    found = None
    try:
        name = getattr(value, "name", None)
        if name is None:  # Python < 3.10: read it from the message
            text = str(value)
            name = text.split("'")[1] if text.count("'") >= 2 else None
        last = _innermost(tb) if tb is not None else None
        if name and last is not None:
            filename = last.tb_frame.f_code.co_filename
            # only the cell's own top-level code: a NameError inside a function the cell calls is a bug there
            if last.tb_frame.f_code.co_name == "<module>" and last.tb_frame.f_globals is shell.user_ns:
                source = "".join(linecache.getlines(filename))
                found = check_cell_name_error(source, last.tb_lineno, name)
    except Exception:  # never let the handler hide the learner's error
        found = None
    if found is None:
        shell.showtraceback((etype, value, tb), tb_offset=tb_offset)
        return None
    exercise_id, message = found
    ex = EXERCISES.get(exercise_id) if exercise_id else None
    feedback = Feedback(ex.id if ex else str(exercise_id or "check"), ex.title if ex else "", NOT_ATTEMPTED, message)
    try:
        from IPython.display import display

        display(feedback)
    except Exception:
        print(repr(feedback), file=sys.stdout)
    # The cell must still fail (an error output: "Run all" stops, nbgrader gives no points), with one line
    # instead of the traceback. (IPython 8 and later ignore what a custom handler returns.)
    shell._showtraceback(etype, value, [f"{etype.__name__}: {value} (see the box above)"])
    return None


#: Names assigned by a cell that failed when it last ran: {name: the error's type name}.
_failed: dict = {}
_ASSIGNED_LINE = re.compile(r"^(?:def|class)\s+([A-Za-z_]\w*)|^([A-Za-z_]\w*(?:\s*,\s*[A-Za-z_]\w*)*)\s*(?::[^=]*)?=(?!=)")


def assigned_names(source: str) -> set:
    """The names a cell's top-level code assigns (``x = ...``, ``a, b = ...``, ``def f``); read line by line
    when the cell does not parse (a SyntaxError in an answer cell).

    >>> sorted(assigned_names("seq = 'yxz'\\nangles = [1, 2,\\ndef f(x):\\n    y = 2"))
    ['angles', 'f', 'seq']
    """
    try:
        tree = ast.parse(source)
    except SyntaxError:
        tree = None
    if tree is not None:
        out = set()
        for stmt in tree.body:
            if isinstance(stmt, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                out.add(stmt.name)
                continue
            for node in ast.walk(stmt):
                if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
                    out.add(node.id)
        return out
    out = set()
    for line in source.split("\n"):
        m = _ASSIGNED_LINE.match(line)
        if m:
            out.update(n.strip() for n in (m.group(1) or m.group(2)).split(","))
    return out


#: The line nbgrader's release puts in an answer cell (at the top level of a value exercise's cell).
_UNTOUCHED_RAISE = re.compile(r"^raise NotImplementedError\(\)\s*(?:#.*)?$", flags=re.M)


def mark_run(failed: dict, source: str, error: str | None) -> None:
    """After a cell ran: mark the names it assigns as left from before (``error``: its error's type name), or
    clear them when it ran cleanly. ``failed`` is this kernel's ``_failed``, or the grader's own record of its
    run (rotlab.grading.preprocessors). A cell that stopped on its untouched ``raise NotImplementedError()``
    marks them :data:`~rotlab.exercises.engine.NOT_ANSWERED`: the check then says "you have not answered yet".

    >>> failed = {}
    >>> mark_run(failed, "angles = ...\\n# YOUR CODE HERE\\nraise NotImplementedError()", "NotImplementedError")
    >>> failed
    {'angles': 'not answered'}
    """
    if error == "NotImplementedError" and _UNTOUCHED_RAISE.search(source):
        error = NOT_ANSWERED
    for name in assigned_names(source):
        if error is None:
            failed.pop(name, None)
        else:
            failed[name] = error


def stale_checks(source: str, failed: dict | None = None) -> dict:
    """{exercise id: message} for each ``check("<id>", ...)`` in ``source`` that passes a name marked failed
    (in ``failed``; by default this kernel's marks)."""
    _failed_here = _failed if failed is None else failed
    if not _failed_here:
        return {}
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return {}
    out = {}
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Call) and _calls_check(node) and node.args
                and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str)):
            continue
        names = []
        for n in ast.walk(node):
            if isinstance(n, ast.Name) and n.id in _failed_here and n.id not in names:
                names.append(n.id)
        if names:
            out[node.args[0].value] = stale_answer_message(names, _failed_here[names[0]])
    return out


def _pre_run_cell(info=None):
    engine._stale_answers.clear()
    try:
        engine._stale_answers.update(stale_checks(getattr(info, "raw_cell", "") or ""))
    except Exception:  # never stand in the learner's way
        engine._stale_answers.clear()


def _post_run_cell(result=None):
    engine._stale_answers.clear()
    try:
        source = getattr(getattr(result, "info", None), "raw_cell", "") or ""
        error = getattr(result, "error_before_exec", None) or getattr(result, "error_in_exec", None)
        mark_run(_failed, source, None if error is None else type(error).__name__)
    except Exception:
        pass


def install(shell=None) -> bool:
    """Register the NameError handler in the running IPython kernel; True if it is installed.

    Outside an IPython kernel, or where another custom exception handler is
    installed, it does nothing and returns False.
    """
    if shell is None:
        ipython = sys.modules.get("IPython")
        get = getattr(ipython, "get_ipython", None)
        shell = get() if get is not None else None
    if shell is None or getattr(shell, "kernel", None) is None:
        return False  # not a kernel: plain Python, pytest, terminal IPython
    current = tuple(getattr(shell, "custom_exceptions", ()))
    if current and getattr(shell, "_rotlab_name_error_handler", False):
        return True  # installed already (the module imported again)
    if current:
        return False  # someone else's handler: leave it
    shell.set_custom_exc((NameError,), _handler)
    shell._rotlab_name_error_handler = True
    events = getattr(shell, "events", None)
    if events is not None:
        events.register("pre_run_cell", _pre_run_cell)
        events.register("post_run_cell", _post_run_cell)
    return True
