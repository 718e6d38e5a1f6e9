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

The handler does nothing where another custom exception handler is already
installed (it would replace it) and nothing outside a kernel (plain Python,
pytest, a terminal IPython).
"""

from __future__ import annotations

import ast
import linecache
import sys

from .engine import EXERCISES, NOT_ATTEMPTED, Feedback, not_run_message

__all__ = ["install", "check_cell_name_error"]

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
    return True
