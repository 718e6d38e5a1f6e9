r"""Graded use of the course with nbgrader: three preprocessors and a report.

This module is for the instructor's side only: nbgrader imports it from the
course's ``nbgrader_config.py`` (written by ``tools/make_course.py``), and
``python -m rotlab.grading report`` lists the submissions that did not grade
cleanly. ``import rotlab`` does not load it, and it needs nbgrader only when a
preprocessor or the report is used.

``rotlab.grading.OverwriteCells`` (in ``c.Autograde.sanitize_preprocessors``,
in place of nbgrader's)
    nbgrader stores each check cell's checksum with its hidden tests, but the
    student's copy has them removed, so plain nbgrader warns "Attribute
    'checksum' ... has changed!" for every check cell of every submission
    (nbgrader issue #1961). This subclass first puts the hidden tests back
    into a locked cell whose source is exactly the released one, so an
    untouched cell raises no warning and a real edit still does.

``rotlab.grading.FlagTampering`` (in ``c.Autograde.autograde_preprocessors``,
after ``SaveAutoGrades``)
    Reads the submitted notebook and flags it for manual grading (every grade
    cell of the notebook: automatic score 0, "needs manual grade") when

    * the learner's code rebinds attributes of rotlab, numpy, math, sys,
      builtins, scipy, importlib or warnings, edits ``sys.modules``, shadows a builtin that the hidden
      tests use, or runs generated code (``exec``, ``eval``, ``compile``,
      ``__import__``, ``importlib``, frame inspection, ``unittest.mock``):
      a static scan of every cell the learner could edit;
    * a hidden test's integrity check printed ``rotlab integrity:``;
    * a locked cell was edited (nbgrader restores it; the edit is recorded);
    * a check cell was deleted.

    The reasons go into the gradebook as the automatic comment of the
    notebook's answer cells (the formgrader and ``generate_feedback`` show
    them) and into the log.

``rotlab.grading.FeedbackForLearners`` (in ``c.GenerateFeedback.preprocessors``,
after ``GetGrades``)
    nbgrader's feedback is the autograded notebook, hidden tests included: the
    learner would read every hidden input and expected value, and a traceback
    quoting the test's code around the failed assert. This removes the hidden
    test regions from the feedback and cuts each check cell's traceback to its
    last line, the learner's explanation and the ``[graded]`` reason. The
    formgrader (the instructor's view) still shows everything.

Report::

    python -m rotlab.grading report [COURSE_DIR]

lists, per assignment and student, the score and every submission that did
not grade cleanly: "autograde failed" (a submitted notebook without an
autograded one, e.g. after nbgrader's "Inconsistent checksums" for edited
cell metadata: nbgrader then removes that student's autograded folder while
the gradebook and the exported CSV still show a score) and "needs manual
grade" (with the reasons). It exits 1 when there is anything to look at.
"""

from __future__ import annotations

import ast
import json
import sys
from pathlib import Path

__all__ = ["scan_source", "scan_notebook", "report", "MARKER"]

#: What a hidden test prints when its integrity check finds tampering.
MARKER = "rotlab integrity:"

#: nbgrader's delimiter of a hidden test region.
_HIDDEN_BEGIN = "### BEGIN HIDDEN TESTS"

#: Modules whose attributes the learner must not rebind.
_PROTECTED_MODULES = ("rotlab", "numpy", "math", "sys", "builtins", "scipy", "importlib", "warnings")
#: Names bound in every exercise notebook's imports cell.
_DEFAULT_PROTECTED = {"np": "numpy", "numpy": "numpy", "rotlab": "rotlab", "Quaternion": "rotlab",
                      "check": "rotlab", "hint": "rotlab"}
#: Builtins the hidden tests use: a notebook that redefines one is flagged (the test would fail anyway).
_TEST_BUILTINS = {"abs", "len", "range", "zip", "enumerate", "list", "min", "max", "sum", "getattr", "hasattr",
                  "print", "iter", "next", "callable", "sorted", "any", "all", "repr", "isinstance",
                  "AssertionError", "Exception", "TypeError", "ValueError"}
_DYNAMIC_CALLS = {"exec", "eval", "compile", "__import__", "setattr", "delattr", "globals", "vars"}
#: Magics that run code the notebook does not show.
_CODE_FROM_ELSEWHERE = {"run", "load", "writefile", "script", "python", "python3", "file"}
_FORBIDDEN_IMPORTS = ("importlib", "builtins", "ctypes", "gc", "inspect", "unittest.mock", "mock")
_FORBIDDEN_ATTRS = {"modules", "_getframe", "f_globals", "f_locals", "f_back", "__globals__", "__code__",
                    "__builtins__", "__dict__", "user_ns", "run_cell", "push", "settrace", "setprofile"}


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
    >>> scan_source("x = np.cos(0.3)\\nangles = [33.1, 57.6, 33.1]")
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
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _DYNAMIC_CALLS:
            add(f"calls {node.func.id}()")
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


def _strip_hidden(source: str) -> str:
    from nbformat.v4 import new_code_cell
    from nbgrader.preprocessors import ClearHiddenTests

    cell = new_code_cell(source)
    ClearHiddenTests()._remove_hidden_test_region(cell)
    return cell.source


def _make_preprocessors():
    from nbgrader import utils
    from nbgrader.api import Gradebook, MissingEntry
    from nbgrader.coursedir import CourseDirectory
    from nbgrader.preprocessors import NbGraderPreprocessor
    from nbgrader.preprocessors import OverwriteCells as _OverwriteCells
    import nbformat

    class OverwriteCells(_OverwriteCells):
        """nbgrader's OverwriteCells, without the false "checksum has changed" for released check cells."""

        def preprocess_cell(self, cell, resources, cell_index):
            grade_id = _nbgrader_meta(cell).get("grade_id")
            if grade_id is not None:
                try:
                    source_cell = self.gradebook.find_source_cell(grade_id, self.notebook_id, self.assignment_id)
                except MissingEntry:
                    source_cell = None
                if (source_cell is not None and source_cell.locked and cell.source != source_cell.source
                        and cell.source == _strip_hidden(source_cell.source)):
                    cell.source = source_cell.source  # the released cell, untouched: put the hidden tests back
            return super().preprocess_cell(cell, resources, cell_index)

    class FlagTampering(NbGraderPreprocessor):
        """Flag a notebook for manual grading when its code tampers with the library or the test cells."""

        def preprocess(self, nb, resources):
            ids = resources["nbgrader"]
            notebook_id, assignment_id, student_id = ids["notebook"], ids["assignment"], ids["student"]
            reasons = []
            with Gradebook(ids["db_url"]) as gb:
                source_nb = gb.find_notebook(notebook_id, assignment_id)
                source_cells = {c.name: c for c in source_nb.source_cells}
                submitted = self._submitted(nb, notebook_id, assignment_id, student_id)
                reasons += scan_notebook(submitted)
                present = set()
                for cell in submitted.cells:
                    gid = _nbgrader_meta(cell).get("grade_id")
                    if gid is None:
                        continue
                    present.add(gid)
                    src = source_cells.get(gid)
                    if src is not None and src.locked and cell.source not in (src.source, _strip_hidden(src.source)):
                        reasons.append(f"the locked cell {gid} was edited (nbgrader graded the original)")
                for gc in source_nb.grade_cells:
                    if gc.name not in present:
                        reasons.append(f"the check cell {gc.name} was deleted")
                integrity = {}  # one line per distinct finding, with the check cells that reported it
                for cell in nb.cells:
                    if utils.is_grade(cell):
                        for out in cell.get("outputs", []):
                            text = out.get("text", "") + out.get("evalue", "")
                            if MARKER in text:
                                line = text[text.index(MARKER):].split("\n")[0]
                                integrity.setdefault(line, []).append(cell.metadata.nbgrader["grade_id"])
                                break
                reasons += [f"{', '.join(cells)}: {line}" for line, cells in integrity.items()]
                if reasons:
                    self.log.warning("rotlab: %s/%s/%s needs manual grading: %s", student_id, assignment_id,
                                     notebook_id, "; ".join(reasons))
                    for gc in source_nb.grade_cells:
                        grade = gb.find_grade(gc.name, notebook_id, assignment_id, student_id)
                        grade.auto_score = 0.0
                        grade.needs_manual_grade = True
                    comment = "rotlab: flagged for manual grading: " + "; ".join(reasons)
                    for sc in source_nb.solution_cells:
                        c = gb.find_comment(sc.name, notebook_id, assignment_id, student_id)
                        c.auto_comment = comment
                    gb.db.commit()
            nb.metadata["rotlab_integrity"] = reasons
            return nb, resources

        def _submitted(self, nb, notebook_id, assignment_id, student_id):
            coursedir = CourseDirectory(config=self.config)
            path = Path(coursedir.format_path(coursedir.submitted_directory, student_id, assignment_id)) / f"{notebook_id}.ipynb"
            if path.exists():
                return nbformat.read(str(path), as_version=4)
            self.log.warning("rotlab: no submitted file %s; scanning the autograded copy", path)
            return nb

    class FeedbackForLearners(NbGraderPreprocessor):
        """The learner's feedback without the hidden tests: no hidden inputs, expected values or test code."""

        def preprocess_cell(self, cell, resources, cell_index):
            if cell.cell_type == "code" and _HIDDEN_BEGIN in cell.source:
                cell.source = _strip_hidden(cell.source)
                for out in cell.get("outputs", []):
                    if out.get("output_type") == "error":
                        out["traceback"] = [f"{out.get('ename', 'Error')}: {out.get('evalue', '')}"]
            return cell, resources

    return {"OverwriteCells": OverwriteCells, "FlagTampering": FlagTampering,
            "FeedbackForLearners": FeedbackForLearners}


_CLASSES: dict = {}


def __getattr__(name):  # PEP 562: nbgrader is imported only when a preprocessor is used
    if name in ("OverwriteCells", "FlagTampering", "FeedbackForLearners"):
        if not _CLASSES:
            _CLASSES.update(_make_preprocessors())
        return _CLASSES[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def report(course_dir=".", out=None) -> list:
    """Rows (assignment, student, score, max_score, status, details) for every submission; print them.

    ``status`` is ``"ok"``, ``"autograde failed"``, ``"needs manual grade"`` or ``"not autograded"``.
    """
    from nbgrader.api import Gradebook, MissingEntry

    out = sys.stdout if out is None else out
    root = Path(course_dir).resolve()
    rows = []
    with Gradebook(f"sqlite:///{root / 'gradebook.db'}") as gb:
        for assignment in sorted(gb.assignments, key=lambda a: a.name):
            expected = sorted(nb.name for nb in assignment.notebooks)
            students = sorted({p.parent.name for p in (root / "submitted").glob(f"*/{assignment.name}") if p.is_dir()})
            for student in students:
                submitted = sorted(p.stem for p in (root / "submitted" / student / assignment.name).glob("*.ipynb"))
                graded_dir = root / "autograded" / student / assignment.name
                details = []
                try:
                    sub = gb.find_submission(assignment.name, student)
                except MissingEntry:
                    rows.append((assignment.name, student, None, None, "not autograded", "run nbgrader autograde"))
                    continue
                failed = [n for n in submitted if n in expected and not (graded_dir / f"{n}.ipynb").exists()]
                if failed:
                    details.append("no autograded notebook for " + ", ".join(failed) +
                                   " (see the autograde log, e.g. 'Inconsistent checksums': a check cell's metadata was edited)")
                    status = "autograde failed"
                elif sub.needs_manual_grade:
                    status = "needs manual grade"
                else:
                    status = "ok"
                if sub.needs_manual_grade:
                    for nb in sub.notebooks:
                        flagged = sorted(g.name for g in nb.grades if g.needs_manual_grade)
                        if not flagged:
                            continue
                        why = []
                        path = graded_dir / f"{nb.name}.ipynb"
                        if path.exists():
                            why = json.loads(path.read_text(encoding="utf-8")).get("metadata", {}).get("rotlab_integrity", [])
                        details.append(f"{nb.name}: " + ("; ".join(why) if why else "cells " + ", ".join(flagged)))
                rows.append((assignment.name, student, sub.score, sub.max_score, status, " | ".join(details)))
    for a, s, score, max_score, status, details in rows:
        points = "" if score is None else f"{score:g}/{max_score:g}"
        print(f"{a}\t{s}\t{points}\t{status}" + (f"\t{details}" if details else ""), file=out)
    return rows


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m rotlab.grading", description="rotlab's nbgrader helpers")
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("report", help="list every submission and those that did not grade cleanly")
    rep.add_argument("course_dir", nargs="?", default=".", help="the course folder (with gradebook.db)")
    args = parser.parse_args(argv)
    rows = report(args.course_dir)
    return 1 if any(r[4] != "ok" for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
