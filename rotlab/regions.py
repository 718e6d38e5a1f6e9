"""nbgrader's region markers in a cell's source: the one reader and writer.

Two kinds of region, spelled as nbgrader spells them, so that an instructor's plain nbgrader reads
the same notebooks:

* ``"solution"``: ``### BEGIN SOLUTION`` ... ``### END SOLUTION``, the answer. The learner's copy
  has a stub in its place (tools/make_exercises.py; nbgrader's ``ClearSolutions``).
* ``"hidden"``: ``### BEGIN HIDDEN TESTS`` ... ``### END HIDDEN TESTS``, the part of a check cell
  no learner sees (tools/make_exercises.py, tools/hidden_tests.py, rotlab's grader; nbgrader's
  ``ClearHiddenTests``). rotlab's grader never runs it: the first lines are :data:`GUARD`, and the
  cases are data (:mod:`rotlab.grading.hidden`).

A line is a marker as nbgrader reads one: it *contains* the marker's words (``BEGIN HIDDEN TESTS``),
whatever else is on the line; the whole line goes. A region opened inside another of its kind, or
never closed, is a :class:`RegionError`; an ``END`` line outside a region is dropped, as nbgrader drops it.

Standard library only: the tools, the exercises' reference solutions and the grader import it without
nbgrader or nbformat.

>>> cell = 'feedback = check("ry", rot_y)\\n### BEGIN HIDDEN TESTS\\nsecret = 1\\n### END HIDDEN TESTS'
>>> strip(cell, "hidden")
'feedback = check("ry", rot_y)'
>>> regions(cell, "hidden")
['secret = 1']
>>> with_hidden('feedback = check("ry", rot_y)', "secret = 1") == cell
True
>>> replace("def f(x):\\n    ### BEGIN SOLUTION\\n    return x\\n    ### END SOLUTION", "solution",
...         lambda indent: [indent + "raise NotImplementedError()"])
('def f(x):\\n    raise NotImplementedError()', True)
"""

from __future__ import annotations

import re
from typing import Callable, Iterator

__all__ = ["BEGIN_SOLUTION", "END_SOLUTION", "BEGIN_HIDDEN", "END_HIDDEN", "WORDS", "GUARD", "RegionError",
           "marks", "regions", "strip", "without_markers", "replace", "with_hidden", "has_region"]

BEGIN_SOLUTION, END_SOLUTION = "### BEGIN SOLUTION", "### END SOLUTION"
BEGIN_HIDDEN, END_HIDDEN = "### BEGIN HIDDEN TESTS", "### END HIDDEN TESTS"

#: The words nbgrader looks for in a line, per kind (its ``begin_solution_delimeter`` and
#: ``begin_test_delimeter`` defaults, and their ends).
WORDS = {"solution": ("BEGIN SOLUTION", "END SOLUTION"), "hidden": ("BEGIN HIDDEN TESTS", "END HIDDEN TESTS")}

#: The first lines of every hidden region (tools/hidden_tests.py writes them): in a kernel that plain nbgrader
#: autogrades (rotlab's grader not configured), the cell fails and says why, instead of passing with nothing
#: checked. rotlab's grader never runs a hidden region.
GUARD = (
    "import os as _g_os",
    "if _g_os.environ.get('NBGRADER_EXECUTION') == 'autograde':",
    "    raise AssertionError('Not graded: this check cell is graded by rotlab.grading.preprocessors.GradeOutsideKernel, which "
    "this course does not use; see the nbgrader_config.py written by rotlab\\'s tools/make_course.py')",
)


class RegionError(ValueError, RuntimeError):
    """A region opened inside another of its kind, or never closed (a RuntimeError too, as nbgrader's own
    ClearHiddenTests raises)."""


def marks(source: str, kind: str) -> Iterator[tuple[str, str]]:
    """Each line of ``source`` with where it stands: ``"begin"``, ``"end"`` (a marker line), ``"inside"``
    (in a region) or ``"outside"``. Every other function of this module reads a source through this one.

    >>> [m for m, _ in marks("a\\n### BEGIN SOLUTION\\nb\\n### END SOLUTION", "solution")]
    ['outside', 'begin', 'inside', 'end']
    """
    begin, end = WORDS[kind]
    inside = False
    for line in source.split("\n"):
        if begin in line:
            if inside:
                raise RegionError(f"nested {begin}")
            inside = True
            yield "begin", line
        elif end in line:
            inside = False
            yield "end", line
        else:
            yield ("inside" if inside else "outside"), line
    if inside:
        raise RegionError(f"{begin} without {end}")


def has_region(source: str, kind: str) -> bool:
    """Whether ``source`` opens a region of this kind (read to its end: a broken region is an error here too)."""
    return "begin" in [m for m, _ in marks(source, kind)]


def strip(source: str, kind: str) -> str:
    """``source`` without its regions of this kind, marker lines included (what nbgrader's ClearHiddenTests
    leaves of a check cell, for ``"hidden"``)."""
    return "\n".join(line for m, line in marks(source, kind) if m == "outside")


def without_markers(source: str, kind: str) -> str:
    """``source`` with the marker lines of this kind removed and the regions' text kept."""
    return "\n".join(line for m, line in marks(source, kind) if m in ("outside", "inside"))


def regions(source: str, kind: str) -> list[str]:
    """The text of each region of this kind, between its markers."""
    out, current = [], None
    for m, line in marks(source, kind):
        if m == "begin":
            current = []
        elif m == "end":
            if current is not None:
                out.append("\n".join(current))
            current = None
        elif m == "inside":
            current.append(line)
    return out


def replace(source: str, kind: str, stub: Callable[[str], list[str]]) -> tuple[str, bool]:
    """``source`` with each region of this kind (markers included) replaced by ``stub(indent)``'s lines,
    ``indent`` being the ``BEGIN`` line's leading whitespace; and whether a region was found."""
    out, found = [], False
    for m, line in marks(source, kind):
        if m == "begin":
            found = True
            out.extend(stub(re.match(r"\s*", line).group(0)))
        elif m == "outside":
            out.append(line)
    return "\n".join(out), found


def with_hidden(visible: str, region: str) -> str:
    """A check cell's source: ``visible`` (no hidden region of its own), then ``region`` between the hidden
    markers."""
    if has_region(visible, "hidden"):
        raise RegionError("the visible part already holds a hidden region")
    return f"{visible}\n{BEGIN_HIDDEN}\n{region}\n{END_HIDDEN}"
