r"""``solution(exercise_id)``: the reference solution, read from the course's solution notebooks.

Like Kaggle learntools' ``q.solution()``, but the package holds no solution
text: a self-paced learner works in a clone of the course repository, whose
``solutions/`` folder holds the solution notebooks (the single source of the
exercises). :func:`solution` reads the exercise's solution regions (between
``### BEGIN SOLUTION`` and ``### END SOLUTION``) from there each time it is
called. It finds the folder

* in the environment variable ``ROTLAB_SOLUTIONS`` (a folder holding
  ``04_euler_angles_solutions.ipynb`` and the others), or else
* as ``solutions/`` in the current working directory or one of its parents
  (an exercise notebook's kernel runs in ``exercises/``, next to it).

A graded course installs the package only (and nbgrader's release has no
solutions): there :func:`solution` says that solutions are not part of the
installation and that the instructor releases them.

Which cells belong to an exercise is read from the notebook itself: its
check cells call ``check("<id>", name, ...)``, and the solution cell before
each that defines ``name`` (``def name(...)`` or ``name = ...``) is the answer.
"""

from __future__ import annotations

import ast
import html
import json
import os
import re
from pathlib import Path

from .. import regions
from .boxes import box_html
from .engine import EXERCISES

__all__ = ["solution", "Solution", "SOLUTIONS_ENV"]

#: Environment variable naming the folder of solution notebooks.
SOLUTIONS_ENV = "ROTLAB_SOLUTIONS"

BEGIN, END = regions.BEGIN_SOLUTION, regions.END_SOLUTION
_COLOUR = "#6a1b9a"
_NOT_INSTALLED = ("Solutions are not part of this installation of rotlab: in a graded course your instructor "
                  "releases them. (In a clone of the course repository, run this from a notebook in exercises/, "
                  f"or set the environment variable {SOLUTIONS_ENV} to the repository's solutions folder.)")


class Solution:
    """What :func:`solution` returns: ``.exercise_id``, ``.found``, ``.code``, ``.text``, ``.path``.

    ``.code`` is the reference code (empty if none was found), ``.text`` what
    is shown: the code, or why there is none.
    """

    __slots__ = ("exercise_id", "found", "code", "text", "path")

    def __init__(self, exercise_id, found, code, text, path=None):
        self.exercise_id, self.found, self.code, self.text, self.path = exercise_id, found, code, text, path

    def __repr__(self) -> str:
        if not self.found:
            return f"{self.exercise_id}: no solution shown. {self.text}"
        return f"{self.exercise_id}: reference solution (from {self.path}):\n\n{self.code}"

    __str__ = __repr__

    def _repr_html_(self) -> str:
        if not self.found:
            return box_html(_COLOUR, "Solution", f"<code>{html.escape(self.exercise_id)}</code>",
                             html.escape(self.text))
        return box_html(
            _COLOUR, "Solution",
            f"<code>{html.escape(self.exercise_id)}</code> <em>reference solution, from {html.escape(str(self.path))}"
            "</em>",
            '<pre style="margin: 0.3em 0; white-space: pre-wrap;">' + html.escape(self.code) + "</pre>"
            "Compare it with yours: there is more than one right way.",
        )


def solution_file(notebook: str) -> str:
    """The file name of a lecture notebook's solution notebook: ``04_euler_angles_solutions.ipynb``."""
    return f"{notebook}_solutions.ipynb"


def _solutions_dir(notebook: str) -> Path | None:
    """The folder holding ``<notebook>_solutions.ipynb``, or None."""
    name = solution_file(notebook)
    env = os.environ.get(SOLUTIONS_ENV, "").strip()
    if env:
        folder = Path(env).expanduser()
        return folder if (folder / name).is_file() else None
    here = Path.cwd().resolve()
    for folder in (here, *here.parents):
        candidate = folder / "solutions"
        if (candidate / name).is_file():
            return candidate
    return None


def _cell_source(cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def _visible_check(source: str) -> str:
    """A check cell's own lines, without its marked regions (the grader's code there is not the learner's)."""
    return regions.strip(regions.strip(source, "hidden"), "solution")


def _without_markers(source: str) -> str:
    return regions.without_markers(source, "solution")


def _checked_names(source: str, exercise_id: str) -> list:
    """The names a check cell passes to ``check("<exercise_id>", name, ...)``."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return []
    names = []
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and len(node.args) >= 2 and isinstance(node.args[0], ast.Constant)
                and node.args[0].value == exercise_id and isinstance(node.args[1], ast.Name)
                and ((isinstance(node.func, ast.Name) and node.func.id == "check")
                     or (isinstance(node.func, ast.Attribute) and node.func.attr == "check"))):
            names.append(node.args[1].id)
    return names


def _definition(source: str, name: str):
    """The part of a solution cell that defines ``name``: a function's ``def`` block, or the whole cell for
    an assignment; None if the cell does not define it."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return None
    lines = source.split("\n")
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name == name:
            end = node.end_lineno  # the last statement; the indented comments after it (### END SOLUTION) too
            while end < len(lines) and lines[end][:1] in (" ", "\t") and lines[end].strip().startswith("#"):
                end += 1
            first = node.lineno - 1 - len(node.decorator_list)
            return "\n".join(lines[first:end]).rstrip()
    for node in ast.walk(tree):
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(
            node, (ast.AnnAssign, ast.AugAssign)) else []
        for target in targets:
            if any(isinstance(t, ast.Name) and t.id == name for t in ast.walk(target)):
                # the learner's placeholder line (name = ...) is overwritten by the solution: leave it out
                placeholder = re.compile(rf"^\s*{re.escape(name)}\s*=\s*\.\.\.\s*(#.*)?$")
                return "\n".join(line for line in lines if not placeholder.match(line))
    return None


def solution_cells(exercise_id: str, folder=None) -> list:
    """The answer cells of an exercise in its solution notebook: a list of dicts with ``grade_id``,
    ``code`` (the part that defines the answer, solution markers removed) and ``regions`` (the text
    between the markers only: what the learner's copy leaves out). Empty if there is no notebook."""
    ex = EXERCISES.get(exercise_id)
    if ex is None:
        return []
    folder = Path(folder) if folder is not None else _solutions_dir(ex.notebook)
    if folder is None or not (folder / solution_file(ex.notebook)).is_file():
        return []
    nb = json.loads((folder / solution_file(ex.notebook)).read_text(encoding="utf-8"))
    cells = nb.get("cells", [])
    found, seen = [], set()
    for i, cell in enumerate(cells):
        if cell.get("cell_type") != "code":
            continue
        for name in _checked_names(_visible_check(_cell_source(cell)), exercise_id):
            for j in range(i - 1, -1, -1):
                prev = cells[j]
                if not prev.get("metadata", {}).get("nbgrader", {}).get("solution"):
                    continue
                source = _cell_source(prev)   # an answer cell: its solution region, no grader's code
                part = _definition(source, name)
                if part is None:
                    continue
                key = (j, part)
                if key not in seen:
                    seen.add(key)
                    found.append({"grade_id": prev.get("metadata", {}).get("nbgrader", {}).get("grade_id", ""),
                                  "code": _without_markers(part).strip("\n"), "regions": _regions(part)})
                break
    return found


def _regions(source: str) -> list:
    return regions.regions(source, "solution")


def solution(exercise_id) -> Solution:
    """The reference solution of an exercise, for a self-paced learner (like learntools' ``q.solution()``).

    Read at call time from the exercise's solution notebook in the course
    repository's ``solutions/`` folder (found from the current directory, or
    given by the environment variable ``ROTLAB_SOLUTIONS``). Where there is
    no such folder (a graded course installs the package only), it says that
    solutions are not part of this installation and that the instructor
    releases them. It is not a hint: try :func:`~rotlab.exercises.hint` first.

    Examples
    --------
    >>> import os
    >>> from rotlab.exercises import solution
    >>> os.environ["ROTLAB_SOLUTIONS"] = "/nonexistent"
    >>> print(solution("rx"))                  # doctest: +ELLIPSIS
    rx: no solution shown. Solutions are not part of this installation of rotlab: ...
    >>> del os.environ["ROTLAB_SOLUTIONS"]
    """
    ex = EXERCISES.get(exercise_id) if isinstance(exercise_id, str) else None
    if ex is None:
        return Solution(str(exercise_id), False, "",
                        f"There is no exercise {exercise_id!r}. Known ids: {', '.join(EXERCISES)}.")
    folder = _solutions_dir(ex.notebook)
    if folder is None:
        return Solution(ex.id, False, "", _NOT_INSTALLED)
    cells = solution_cells(ex.id, folder)
    path = folder / solution_file(ex.notebook)
    if not cells:
        return Solution(ex.id, False, "", f"{path} has no answer cell for {ex.id!r}.", path)
    try:
        shown = Path(os.path.relpath(path))
    except ValueError:  # another drive (Windows)
        shown = path
    return Solution(ex.id, True, "\n\n".join(c["code"] for c in cells), "", shown)
