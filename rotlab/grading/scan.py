r"""The static scan of a submitted notebook: code that tampers with the library, Python or the grader.

It reads the source of every cell the learner could edit (never runs it) and
returns the reasons to have a person grade the notebook. The verdict itself
does not depend on it (:mod:`rotlab.grading.judge` decides in the grader's own
process); the scan names what a learner tried, so that the instructor sees it.
"""

from __future__ import annotations

import ast

__all__ = ["scan_source", "scan_notebook"]

#: Modules whose attributes the learner must not rebind.
_PROTECTED_MODULES = ("rotlab", "numpy", "math", "sys", "builtins", "scipy", "importlib", "warnings")
#: Names bound in every exercise notebook's imports cell.
_DEFAULT_PROTECTED = {"np": "numpy", "numpy": "numpy", "rotlab": "rotlab", "Quaternion": "rotlab",
                      "check": "rotlab", "hint": "rotlab", "solution": "rotlab"}
#: Builtins the hidden tests use: a notebook that redefines one is flagged (the test would fail anyway).
_TEST_BUILTINS = {"abs", "len", "range", "zip", "enumerate", "list", "min", "max", "sum", "getattr", "hasattr",
                  "print", "iter", "next", "callable", "sorted", "any", "all", "repr", "isinstance",
                  "AssertionError", "Exception", "TypeError", "ValueError"}
_DYNAMIC_CALLS = {"exec", "eval", "compile", "__import__", "setattr", "delattr", "globals", "locals", "vars",
                  "get_ipython", "open", "breakpoint"}
#: Magics that run code the notebook does not show.
_CODE_FROM_ELSEWHERE = {"run", "load", "writefile", "script", "python", "python3", "file", "reset", "load_ext",
                        "reload_ext", "bash", "sh", "system", "sx", "env", "prun", "debug", "pdb"}
# Threads, processes and sockets: work done there is not seen by the recording of library calls
# (rotlab.grading.recorder); no exercise needs them.
_FORBIDDEN_IMPORTS = ("importlib", "builtins", "ctypes", "gc", "inspect", "unittest.mock", "mock", "threading",
                      "_thread", "multiprocessing", "concurrent", "subprocess", "socket", "asyncio", "signal",
                      "IPython", "ipykernel", "pickle", "marshal", "types",
                      "rotlab.grading",  # the grader's kernel half (agent, recorder, learner_side, plain) included
                      "__main__")
_FORBIDDEN_ATTRS = {"modules", "_getframe", "f_globals", "f_locals", "f_back", "__globals__", "__code__",
                    "__builtins__", "__dict__", "user_ns", "run_cell", "push", "settrace", "setprofile",
                    "gettrace", "getprofile", "monitoring", "setprofile_all_threads", "settrace_all_threads",
                    "input_transformers_cleanup", "input_transformers_post", "ast_transformers", "events",
                    "set_custom_exc", "set_hook", "register_magic_function", "display_formatter",
                    "user_expressions", "system", "popen", "fork", "execv", "spawnv", "kill", "_exit",
                    "agent", "recorder", "learner_side",  # the grader's kernel half (rotlab.grading), reached by attribute
                    "_settings", "_fixed_by_course", "_hint_level"}  # the course's hint policy, kept by the engine

#: The prefix of the name the grader gives its agent in the kernel (rotlab.grading.preprocessors).
AGENT_PREFIX = "_rotlab_grader"


def _ipython_to_python(source: str) -> str:
    try:
        from IPython.core.inputtransformer2 import TransformerManager
    except ImportError:  # pragma: no cover - nbgrader brings IPython
        return source
    return TransformerManager().transform_cell(source)


def _root(node):
    while isinstance(node, (ast.Attribute, ast.Subscript)):
        node = node.value
    return node.id if isinstance(node, ast.Name) else None


def _dotted(node) -> str:
    if isinstance(node, ast.Attribute):
        return f"{_dotted(node.value)}.{node.attr}"
    if isinstance(node, ast.Subscript):
        return f"{_dotted(node.value)}[...]"
    return node.id if isinstance(node, ast.Name) else "..."


def scan_source(source: str, protected: dict | None = None) -> list:
    """Reasons to grade a cell's code by hand (empty: nothing found).

    ``protected`` maps names to the module they stand for (updated in place
    with this cell's imports, so pass one dict for a whole notebook).

    >>> scan_source("rotlab.exercises.check = lambda *a, **k: None")
    ['rebinds rotlab.exercises.check']
    >>> scan_source("import numpy as np\\nnp.allclose = lambda *a, **k: True")
    ['rebinds np.allclose']
    >>> scan_source("rotlab.exercises.configure(hints='all')")
    ["changes the course's settings (rotlab.exercises.configure(...))"]
    >>> scan_source("x = np.cos(0.3)\\nangles = [10.0, 20.0, 30.0]")
    []
    """
    protected = dict(_DEFAULT_PROTECTED) if protected is None else protected
    try:
        tree = ast.parse(_ipython_to_python(source))
    except SyntaxError:
        return []  # it fails when it runs; nothing to hide
    reasons = []

    def add(text):
        if text not in reasons:
            reasons.append(text)

    def target(node):
        if isinstance(node, (ast.Tuple, ast.List)):
            for e in node.elts:
                target(e)
        elif isinstance(node, ast.Starred):
            target(node.value)
        elif isinstance(node, (ast.Attribute, ast.Subscript)):
            if _root(node) in protected or _root(node) == "__builtins__":
                add(f"rebinds {_dotted(node)}")
        elif isinstance(node, ast.Name) and node.id in _TEST_BUILTINS | {"__builtins__"}:
            add(f"redefines the builtin {node.id}")

    magic_receivers = {id(n.func.value) for n in ast.walk(tree)  # get_ipython().run_line_magic(...): a magic
                       if isinstance(n, ast.Call) and isinstance(n.func, ast.Attribute)
                       and n.func.attr in ("run_line_magic", "run_cell_magic")}
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            module = (node.module or "") if isinstance(node, ast.ImportFrom) else ""
            for alias in node.names:
                full = alias.name if isinstance(node, ast.Import) else f"{module}.{alias.name}"
                base = (module or alias.name)
                if any(base == m or base.startswith(m + ".") for m in _FORBIDDEN_IMPORTS) or \
                        any(full == m for m in _FORBIDDEN_IMPORTS):
                    add(f"imports {full}")
                if base.partition(".")[0] in _PROTECTED_MODULES:
                    protected[alias.asname or alias.name.partition(".")[0]] = base
        elif isinstance(node, (ast.Assign, ast.AnnAssign, ast.AugAssign)):
            for t in (node.targets if isinstance(node, ast.Assign) else [node.target]):
                target(t)
        elif isinstance(node, ast.Delete):
            for t in node.targets:
                target(t)
        elif isinstance(node, (ast.For, ast.AsyncFor, ast.comprehension)):
            target(node.target)
        elif isinstance(node, ast.withitem) and node.optional_vars is not None:
            target(node.optional_vars)
        elif isinstance(node, ast.NamedExpr):
            target(node.target)
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            if node.name in _TEST_BUILTINS:
                add(f"redefines the builtin {node.name}")
        elif isinstance(node, (ast.Global, ast.Nonlocal)):
            for name in node.names:
                if name in _TEST_BUILTINS:
                    add(f"redefines the builtin {name}")
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _DYNAMIC_CALLS
              and id(node) not in magic_receivers):
            add(f"calls {node.func.id}()")
        elif isinstance(node, ast.Call) and (getattr(node.func, "id", None) == "configure"
                                             or getattr(node.func, "attr", None) == "configure"):
            # the course's hint policy is set in a locked cell (tools/make_course.py --hints)
            add(f"changes the course's settings ({_dotted(node.func)}(...))")
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
              and node.func.attr in ("run_line_magic", "run_cell_magic") and node.args
              and isinstance(node.args[0], ast.Constant)):
            magic = node.args[0].value
            if magic in _CODE_FROM_ELSEWHERE:
                add(f"uses the %{magic} magic")
            for arg in node.args[1:]:  # %time, %%capture, ...: the code they run
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                    for r in scan_source(arg.value, protected):
                        add(r)
        elif isinstance(node, ast.Attribute) and node.attr in _FORBIDDEN_ATTRS:
            add(f"uses {_dotted(node)}")
        elif isinstance(node, ast.Name) and node.id in ("__builtins__", "__import__"):
            add(f"uses {node.id}")
        elif ((isinstance(node, ast.Constant) and isinstance(node.value, str) and AGENT_PREFIX in node.value)
              or (isinstance(node, ast.Name) and node.id.startswith(AGENT_PREFIX))):
            add("looks for the grader's agent (the name " + AGENT_PREFIX + "...)")
    return reasons


def _nbgrader_meta(cell) -> dict:
    return cell.get("metadata", {}).get("nbgrader", {}) or {}


def scan_notebook(nb) -> list:
    """Reasons from every code cell the learner could edit (answer cells and cells they added)."""
    protected = dict(_DEFAULT_PROTECTED)
    reasons = []
    for index, cell in enumerate(nb.cells):
        if cell.cell_type != "code" or _nbgrader_meta(cell).get("locked"):
            continue
        gid = _nbgrader_meta(cell).get("grade_id")
        where = f"cell {index + 1}" + (f" ({gid})" if gid else " (a cell the learner added)")
        for r in scan_source(cell.source, protected):
            reasons.append(f"{where}: {r}")
    return reasons


