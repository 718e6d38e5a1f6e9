"""Generate the learners' exercise notebooks from the solution notebooks.

    .venv/bin/python tools/make_exercises.py            # solutions/NN_name_solutions.ipynb -> exercises/NN_name_exercises.ipynb
    .venv/bin/python tools/make_exercises.py --check    # exit 1 if exercises/ is out of date

``solutions/`` is the single source (edit only there, then run this). The
markings are nbgrader's, so an instructor can also run the course with
``nbgrader generate_assignment`` (see README, "For instructors"):

* ``### BEGIN SOLUTION`` / ``### END SOLUTION``: the region is replaced by
  nbgrader's stub ``# YOUR CODE HERE`` + ``raise NotImplementedError()``,
  indented like the ``BEGIN`` line (inside a function body, so calling the
  function raises and the check reports "not attempted"). In a markdown cell
  the region becomes ``YOUR ANSWER HERE``; a solution cell without a region is
  replaced as a whole. One deliberate difference from nbgrader: a region at
  the top level of a code cell (a "compute this value" answer) becomes only
  ``# YOUR CODE HERE``, without the ``raise``, because the cell assigns the
  placeholder ``answer = ...`` before the region; so an untouched exercise
  notebook runs top to bottom and its checks say "not attempted".
* ``### BEGIN HIDDEN TESTS`` / ``### END HIDDEN TESTS``: removed.
* Outputs and execution counts are cleared; cell ids and nbgrader metadata
  are kept.
* File names say which is which in a tab: ``solutions/04_euler_angles_solutions.ipynb``
  becomes ``exercises/04_euler_angles_exercises.ipynb`` (the lecture notebook is
  ``notebooks/04_euler_angles.ipynb``), and a markdown link to a sibling solution notebook
  (``05_arbitrary_axis_solutions.ipynb``) becomes one to its exercise notebook.
"""

from __future__ import annotations

import argparse
import copy
import re
import sys
from pathlib import Path


ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"
EXERCISES = ROOT / "exercises"

BEGIN_SOLUTION, END_SOLUTION = "BEGIN SOLUTION", "END SOLUTION"
BEGIN_HIDDEN, END_HIDDEN = "BEGIN HIDDEN TESTS", "END HIDDEN TESTS"
CODE_STUB = ["# YOUR CODE HERE", "raise NotImplementedError()"]
TOP_LEVEL_STUB = ["# YOUR CODE HERE"]
TEXT_STUB = ["YOUR ANSWER HERE"]
SOLUTION_SUFFIX, EXERCISE_SUFFIX = "_solutions", "_exercises"
_SIBLING_SOLUTION = re.compile(r"\]\((\d\d_[A-Za-z0-9_]+?)_solutions\.ipynb([#)])")


def exercise_name(solution_name: str) -> str:
    """The exercise notebook's file name for a solution notebook's.

    >>> exercise_name("04_euler_angles_solutions.ipynb")
    '04_euler_angles_exercises.ipynb'
    """
    stem = solution_name.removesuffix(".ipynb")
    if not stem.endswith(SOLUTION_SUFFIX):
        raise ValueError(f"{solution_name}: a solution notebook's name ends in {SOLUTION_SUFFIX}.ipynb")
    return stem[: -len(SOLUTION_SUFFIX)] + EXERCISE_SUFFIX + ".ipynb"


def exercise_links(markdown: str) -> str:
    """Links to sibling solution notebooks, pointed at their exercise notebooks.

    >>> exercise_links("Next: [05](05_arbitrary_axis_solutions.ipynb), [lecture](../notebooks/05_arbitrary_axis.ipynb)")
    'Next: [05](05_arbitrary_axis_exercises.ipynb), [lecture](../notebooks/05_arbitrary_axis.ipynb)'
    """
    return _SIBLING_SOLUTION.sub(r"](\1_exercises.ipynb\2", markdown)


def _is_solution(cell) -> bool:
    return bool(cell.get("metadata", {}).get("nbgrader", {}).get("solution", False))


def strip_hidden_tests(source: str) -> str:
    out, inside = [], False
    for line in source.split("\n"):
        if BEGIN_HIDDEN in line:
            if inside:
                raise ValueError("nested BEGIN HIDDEN TESTS")
            inside = True
        elif END_HIDDEN in line:
            inside = False
        elif not inside:
            out.append(line)
    if inside:
        raise ValueError("BEGIN HIDDEN TESTS without END HIDDEN TESTS")
    return "\n".join(out)


def replace_solutions(source: str, cell_type: str) -> tuple[str, bool]:
    """Replace solution regions by stubs; return (new source, whether a region was found)."""
    out, inside, found = [], False, False
    for line in source.split("\n"):
        if BEGIN_SOLUTION in line:
            if inside:
                raise ValueError("nested BEGIN SOLUTION")
            inside = found = True
            indent = re.match(r"\s*", line).group(0)
            if cell_type != "code":
                stub = TEXT_STUB
            else:
                stub = CODE_STUB if indent else TOP_LEVEL_STUB
            out.extend(indent + s for s in stub)
        elif END_SOLUTION in line:
            inside = False
        elif not inside:
            out.append(line)
    if inside:
        raise ValueError("BEGIN SOLUTION without END SOLUTION")
    return "\n".join(out), found


def make_exercise(nb, source_name: str = ""):
    """The exercise version of a solution notebook (a new notebook; the input is not modified)."""
    nb = copy.deepcopy(nb)
    for cell in nb.cells:
        src = strip_hidden_tests(cell.source)
        src, found = replace_solutions(src, cell.cell_type)
        if _is_solution(cell) and not found:
            src = "\n".join(CODE_STUB if cell.cell_type == "code" else TEXT_STUB)
        if cell.cell_type == "markdown":
            src = exercise_links(src)
        cell.source = src
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
        cell.metadata.pop("execution", None)
    if source_name:
        nb.metadata["rotlab"] = {"generated_from": source_name,
                                 "note": "generated by tools/make_exercises.py; edit the solution notebook instead"}
    return nb


def expected_exercises() -> dict[Path, str]:
    """Map each exercise path to the text the generator writes for it."""
    import nbformat  # here, not at the top: the tests load this tool, and nbformat takes about 3 s to import

    result = {}
    for path in sorted(SOLUTIONS.glob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        ex = make_exercise(nb, f"solutions/{path.name}")
        result[EXERCISES / exercise_name(path.name)] = nbformat.writes(ex) + "\n"
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="do not write; fail if exercises/ differs")
    args = parser.parse_args(argv)
    expected = expected_exercises()
    stale = []
    for path, text in expected.items():
        current = path.read_text(encoding="utf-8") if path.exists() else None
        if current != text:
            stale.append(path)
            if not args.check:
                path.parent.mkdir(exist_ok=True)
                path.write_text(text, encoding="utf-8")
    extra = sorted(set(EXERCISES.glob("*.ipynb")) - set(expected))
    if args.check:
        for p in stale:
            print(f"out of date: {p.relative_to(ROOT)}")
        for p in extra:
            print(f"no solution notebook for: {p.relative_to(ROOT)}")
        return 1 if stale or extra else 0
    for p in stale:
        print(f"wrote {p.relative_to(ROOT)}")
    for p in extra:
        print(f"warning: {p.relative_to(ROOT)} has no solution notebook")
    print(f"{len(expected)} exercise notebook(s) up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
