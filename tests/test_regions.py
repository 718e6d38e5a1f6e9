"""rotlab.regions, the one reader and writer of nbgrader's region markers, read as nbgrader reads them.

The tools (make_exercises, hidden_tests, new_exercise), the reference solutions and the grader
(rotlab.grading.preprocessors) all go through it; here it is checked against nbgrader's own
ClearHiddenTests and ClearSolutions on every cell of solutions/ and on crafted edge cases.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from rotlab import regions
from rotlab.regions import RegionError

ROOT = Path(__file__).resolve().parent.parent

EDGES = [
    "a\n### BEGIN HIDDEN TESTS\nb\n### END HIDDEN TESTS\nc",
    "x = 1  # BEGIN HIDDEN TESTS here\nsecret\n   ### END HIDDEN TESTS (indented, words after)\ny",
    "### END HIDDEN TESTS\nno region opened",
    "two\n### BEGIN HIDDEN TESTS\n1\n### END HIDDEN TESTS\nmid\n### BEGIN HIDDEN TESTS\n2\n### END HIDDEN TESTS",
    "",
    "no marker at all\n",
    "def f():\n    ### BEGIN SOLUTION\n    return 1\n    ### END SOLUTION\n",
    "### BEGIN SOLUTION\nanswer = 2\n### END SOLUTION",
]
BROKEN = {
    "hidden": ["### BEGIN HIDDEN TESTS\nnever closed", "### BEGIN HIDDEN TESTS\n### BEGIN HIDDEN TESTS\n### END HIDDEN TESTS"],
    "solution": ["### BEGIN SOLUTION\nnever closed", "### BEGIN SOLUTION\n### BEGIN SOLUTION\n### END SOLUTION"],
}


def _sources():
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        for cell in json.loads(path.read_text(encoding="utf-8"))["cells"]:
            src = cell["source"]
            yield f"{path.name}:{cell.get('id')}", cell["cell_type"], "".join(src) if isinstance(src, list) else src


def test_regions_strip_and_keep():
    src = EDGES[1]
    assert regions.strip(src, "hidden") == "y"
    assert regions.regions(src, "hidden") == ["secret"]
    assert regions.without_markers(src, "hidden") == "secret\ny"
    assert regions.strip(EDGES[2], "hidden") == "no region opened"  # an END alone: dropped, as nbgrader drops it
    assert regions.regions(EDGES[3], "hidden") == ["1", "2"] and regions.strip(EDGES[3], "hidden") == "two\nmid"
    assert regions.has_region(EDGES[0], "hidden") and not regions.has_region(EDGES[0], "solution")
    assert regions.strip(EDGES[0], "solution") == EDGES[0]


@pytest.mark.parametrize("kind", sorted(BROKEN))
def test_a_nested_or_unclosed_region_is_an_error(kind):
    for src in BROKEN[kind]:
        for read in (regions.strip, regions.regions, regions.without_markers, regions.has_region):
            with pytest.raises(RegionError):
                read(src, kind)
        with pytest.raises(ValueError):  # make_exercises' callers catch ValueError, nbgrader's RuntimeError
            regions.strip(src, kind)
        with pytest.raises(RuntimeError):
            regions.strip(src, kind)


def test_replace_keeps_the_indent_of_the_begin_line():
    src = EDGES[6]
    assert regions.replace(src, "solution", lambda ind: [ind + "# YOUR CODE HERE", ind + "raise NotImplementedError()"]) == (
        "def f():\n    # YOUR CODE HERE\n    raise NotImplementedError()\n", True)
    assert regions.replace("x = 1", "solution", lambda ind: ["stub"]) == ("x = 1", False)


def test_with_hidden_writes_what_strip_and_regions_read_back():
    visible = 'feedback = check("ry", rot_y)\ndisplay(feedback)'
    cell = regions.with_hidden(visible, "\n".join(regions.GUARD))
    assert regions.strip(cell, "hidden") == visible
    assert regions.regions(cell, "hidden") == ["\n".join(regions.GUARD)]
    assert cell.split("\n")[len(visible.split("\n"))] == regions.BEGIN_HIDDEN and cell.endswith(regions.END_HIDDEN)
    with pytest.raises(RegionError):
        regions.with_hidden(cell, "again")


def test_the_same_reading_as_nbgraders_own():
    """On every cell of solutions/ and the edge cases: what is left, and whether a region was found, are what
    nbgrader's ClearHiddenTests and ClearSolutions find (their errors on broken regions too)."""
    pytest.importorskip("nbgrader")
    from nbformat.v4 import new_code_cell, new_markdown_cell
    from nbgrader.preprocessors import ClearHiddenTests, ClearSolutions

    cases = list(_sources()) + [(f"edge {i}", "code", s) for i, s in enumerate(EDGES)]
    assert sum(regions.has_region(s, "hidden") for _, _, s in cases) >= 20  # the check cells are in
    assert sum(regions.has_region(s, "solution") for _, _, s in cases) >= 20
    clear_solutions = ClearSolutions()
    clear_solutions.code_stub = {"python": "# YOUR CODE HERE\nraise NotImplementedError()"}
    for where, cell_type, src in cases:
        cell = (new_code_cell if cell_type == "code" else new_markdown_cell)(src)
        found = ClearHiddenTests()._remove_hidden_test_region(cell)
        assert (regions.strip(src, "hidden"), regions.has_region(src, "hidden")) == (cell.source, found), where
        cell = (new_code_cell if cell_type == "code" else new_markdown_cell)(src)
        found = clear_solutions._replace_solution_region(cell, "python")
        ours, ours_found = regions.replace(src, "solution", lambda ind: [ind + "# YOUR CODE HERE",
                                                                         ind + "raise NotImplementedError()"]
                                           if cell_type == "code" else [ind + "YOUR ANSWER HERE"])
        assert ours_found == found, where
        if cell_type == "code":
            assert ours == cell.source, where
    for kind, srcs in BROKEN.items():
        for src in srcs:
            with pytest.raises(RuntimeError):
                if kind == "hidden":
                    ClearHiddenTests()._remove_hidden_test_region(new_code_cell(src))
                else:
                    clear_solutions._replace_solution_region(new_code_cell(src), "python")


def test_the_tools_and_the_grader_use_it():
    """No other reader of the markers: the tools, the reference solutions and the grader call rotlab.regions."""
    from _support import load_tool

    make_exercises, hidden_tests = load_tool("make_exercises"), load_tool("hidden_tests")
    assert make_exercises.strip_hidden_tests(EDGES[1]) == regions.strip(EDGES[1], "hidden")
    for name, path in {"make_exercises": "tools/make_exercises.py", "hidden_tests": "tools/hidden_tests.py",
                       "new_exercise": "tools/new_exercise.py", "reference": "rotlab/exercises/reference.py",
                       "preprocessors": "rotlab/grading/preprocessors.py"}.items():
        text = (ROOT / path).read_text(encoding="utf-8")
        assert "regions" in text, name
        code = "\n".join(line for line in text.split("\n") if not line.lstrip().startswith("#"))
        # no literal marker in the code (docstrings and comments may name them): the module's constants are used
        assert '"### BEGIN' not in code and "'### BEGIN" not in code, name
        assert '"BEGIN HIDDEN' not in code and '"BEGIN SOLUTION' not in code, name
    assert hidden_tests.GUARD is regions.GUARD
