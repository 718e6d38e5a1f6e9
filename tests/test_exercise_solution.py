"""Hints nudge; the solution is its own step (issue 16).

* ``rotlab.exercises.solution(id)`` shows the reference solution, read at call
  time from ``solutions/`` of the repository (found from the working directory,
  as an exercise notebook's kernel has it, or from ``ROTLAB_SOLUTIONS``); with
  no solutions folder it says that solutions are not part of the installation.
* The installed package holds no solution text: no solution code line of
  ``solutions/*.ipynb`` in ``rotlab/exercises/``, and no exercise's answer in a
  docstring or comment anywhere in ``rotlab/`` (``help()`` would hand it over).
* No hint, and no wrong-answer message, contains the solution's code (normalized
  code lines and expressions of the solution regions), the library functions the
  solution calls that the exercise does not name, or a value answer.
"""

from __future__ import annotations

import ast
import io
import json
import re
import tokenize
from pathlib import Path

import numpy as np
import pytest
from _support import load_tool

import rotlab
from rotlab import exercises as ex
from rotlab.exercises import engine
from rotlab.exercises import check, solution
from rotlab.exercises import reference

from test_exercise_messages import ANSWERS
from test_exercises import WRONG

ROOT = Path(__file__).resolve().parent.parent
make_course = load_tool("make_course")
SOLUTIONS = ROOT / "solutions"
EXERCISE_NOTEBOOKS = ROOT / "exercises"
PACKAGE = ROOT / "rotlab"


@pytest.fixture(autouse=True)
def _lenient(monkeypatch):
    monkeypatch.delenv(ex.STRICT_ENV, raising=False)
    monkeypatch.delenv(reference.SOLUTIONS_ENV, raising=False)


# --------------------------------------------------------------------------
# The solution code, normalized.
# --------------------------------------------------------------------------

def _squash(text: str) -> str:
    return re.sub(r"\s+", "", text)


def _strip_comments(code: str) -> str:
    out = []
    try:
        for tok in tokenize.generate_tokens(io.StringIO(code).readline):
            if tok.type != tokenize.COMMENT:
                out.append(tok)
        return tokenize.untokenize(out)
    except (tokenize.TokenError, IndentationError):
        return re.sub(r"#.*", "", code)


def _visible_text(notebook: str) -> str:
    """Everything the learner's copy of the notebook shows (sources; it is committed without outputs)."""
    nb = json.loads((EXERCISE_NOTEBOOKS / f"{notebook}_exercises.ipynb").read_text(encoding="utf-8"))
    return "\n".join("".join(c["source"]) if isinstance(c["source"], list) else c["source"] for c in nb["cells"])


def solution_pieces(exercise_id: str) -> dict:
    """What of the exercise's solution regions a hint or message must not contain:
    ``code``: normalized code lines and expressions (12 characters or more, not in the learner's copy);
    ``names``: rotlab functions the regions call that the learner's copy of the notebook does not name."""
    e = ex.EXERCISES[exercise_id]
    visible = _squash(_visible_text(e.notebook))
    regions = [r for c in reference.solution_cells(exercise_id, SOLUTIONS) for r in c["regions"]]
    code, names = set(), set()
    for region in regions:
        text = _strip_comments(region)
        for line in text.split("\n"):
            piece = _squash(line)
            if len(piece) >= 12 and piece not in visible:
                code.add(piece)
        try:
            tree = ast.parse(__import__("textwrap").dedent(text))
        except SyntaxError:
            tree = None
        for node in ast.walk(tree) if tree else ():
            if isinstance(node, (ast.Call, ast.BinOp, ast.Return, ast.List, ast.Compare)):
                piece = _squash(ast.unparse(node))
                if len(piece) >= 12 and piece not in visible:
                    code.add(piece)
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id == "rotlab":
                if f"rotlab.{node.attr}" not in visible and f"{node.attr}(" not in visible:
                    names.add(node.attr)
    return {"code": code, "names": names, "regions": regions}


def leaks(text: str, exercise_id: str) -> list:
    pieces = solution_pieces(exercise_id)
    squashed = _squash(text)
    found = [p for p in pieces["code"] if p in squashed]
    found += [f"rotlab.{n}" for n in pieces["names"] if re.search(rf"\b{re.escape(n)}\b", text)]
    for w in ANSWERS.get(exercise_id, []):
        # a number is an answer where it stands alone: 0.25 in "0.25", not in the learner's own "0.2501"
        pattern = rf"(?<![\d.]){re.escape(w)}(?!\d)" if re.fullmatch(r"[\d.]+", w) else re.escape(w)
        if re.search(pattern, text):
            found.append(w)
    return found


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
def test_every_exercise_has_a_solution_region_to_compare_with(exercise_id):
    pieces = solution_pieces(exercise_id)
    assert pieces["regions"] and pieces["code"], exercise_id  # else the leak tests below could not fail


def test_the_leak_test_finds_the_old_hints():
    # the hints issue 16 names: rx and hamilton-product hint 3 were the code, euler-80's named the function
    assert leaks("np.concatenate([[qs * ps - np.dot(qv, pv)], np.cross(qv, pv) + ps * qv + qs * pv])", "hamilton-product")
    assert leaks("rotlab.matrix_to_euler(R, seq, degrees=True) gives the angles", "euler-80")
    assert leaks("Write it as rotlab.rz(90, degrees=True) @ rotlab.rx(90, degrees=True)", "composition-order")
    assert leaks("Use the local parameter u = (t - times[i]) / (times[i + 1] - times[i])", "keyframes")
    assert leaks("np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])", "ry")
    assert not leaks("Ry leaves the y axis alone.", "ry")


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
def test_no_hint_holds_the_solution_or_the_answer(exercise_id):
    for level, text in enumerate(ex.EXERCISES[exercise_id].hints, 1):
        assert not leaks(text, exercise_id), (exercise_id, level, text, leaks(text, exercise_id))


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
@pytest.mark.parametrize("exercise_id, answer, options, words", WRONG)
def test_no_wrong_answer_message_hands_over_the_solution(exercise_id, answer, options, words):
    fb = check(exercise_id, answer, **options)
    assert not fb.passed
    assert not leaks(fb.message, exercise_id), (fb.message, leaks(fb.message, exercise_id))


# --------------------------------------------------------------------------
# Hint tiers and configure().
# --------------------------------------------------------------------------

@pytest.fixture
def fresh_hints():
    saved, settings = dict(ex._hint_level), ex.configure()
    fixed = dict(engine._fixed_by_course)
    ex._hint_level.clear()
    engine._fixed_by_course.clear()
    yield
    ex._hint_level.clear()
    ex._hint_level.update(saved)
    engine._fixed_by_course.clear()
    ex.configure(**settings)
    engine._fixed_by_course.update(fixed)


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
def test_every_exercise_has_nudges_then_stronger_hints(exercise_id, fresh_hints):
    e = ex.EXERCISES[exercise_id]
    assert 1 <= e.nudges < len(e.hints), exercise_id
    tiers = [ex.hint(exercise_id, level).tier for level in range(1, len(e.hints) + 1)]
    assert tiers == ["nudge"] * e.nudges + ["stronger"] * (len(e.hints) - e.nudges)
    assert "(a nudge)" in repr(ex.hint(exercise_id, 1))
    assert "a stronger hint; that is the last hint" in repr(ex.hint(exercise_id, len(e.hints)))


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
def test_nudges_only_stops_at_the_last_nudge_and_says_so(exercise_id, fresh_hints):
    e = ex.EXERCISES[exercise_id]
    assert ex.configure(hints="nudges") == {"hints": "nudges"}
    shown = [ex.hint(exercise_id) for _ in range(len(e.hints) + 2)]
    assert [h.level for h in shown] == list(range(1, e.nudges + 1)) + [e.nudges] * (len(e.hints) + 2 - e.nudges)
    assert [h.text for h in shown] == list(e.hints[:e.nudges]) + [e.hints[e.nudges - 1]] * (len(shown) - e.nudges)
    assert all(h.total == e.nudges and h.tier == "nudge" for h in shown)
    assert "the last hint this course allows" in repr(shown[e.nudges - 1])
    assert "no further hints" not in repr(shown[e.nudges - 1])          # reaching the last nudge is not refused
    assert all("This course allows no further hints" in repr(h) for h in shown[e.nudges:])
    assert not any(text in repr(h) for h in shown for text in e.hints[e.nudges:])
    asked = ex.hint(exercise_id, len(e.hints))                           # asking for a stronger one by level
    assert asked.text == e.hints[e.nudges - 1] and "no further hints" in repr(asked)
    assert "no further hints" in asked._repr_html_()
    ex.configure(hints="all")
    assert ex.hint(exercise_id).text == e.hints[e.nudges]                # self-paced again: on to the stronger hints


def test_a_policy_the_course_set_cannot_be_changed_from_the_notebook(fresh_hints):
    # the line tools/make_course.py writes into a graded release's locked imports cell
    line = make_course.HINTS_LINE.format(hints="nudges")
    exec(line, {"rotlab": rotlab})
    assert ex.configure() == {"hints": "nudges"}
    with pytest.raises(PermissionError, match="This course set hints='nudges'; a notebook cannot change it"):
        ex.configure(hints="all")
    assert ex.configure() == {"hints": "nudges"}
    assert ex.configure(hints="nudges") == {"hints": "nudges"}          # re-running the locked cell is fine
    e = ex.EXERCISES["rx"]
    assert [ex.hint("rx").level for _ in range(len(e.hints) + 1)][-1] == e.nudges
    with pytest.raises(ValueError, match="course=True needs the setting"):
        ex.configure(course=True)
    with pytest.raises(TypeError, match="course must be True or False"):
        ex.configure(hints="nudges", course="yes")


def test_configure_defaults_to_all_and_rejects_other_words(fresh_hints):
    assert ex.configure() == {"hints": "all"}
    with pytest.raises(ValueError, match="nudges"):
        ex.configure(hints="none")
    assert ex.configure() == {"hints": "all"}


# --------------------------------------------------------------------------
# solution(): read from the repository, never from the package.
# --------------------------------------------------------------------------

def test_solution_in_a_clone_reads_the_solution_notebook(monkeypatch):
    monkeypatch.chdir(EXERCISE_NOTEBOOKS)   # where an exercise notebook's kernel runs
    sol = solution("camera-angles")
    assert sol.found and "def camera_angles(R):" in sol.code and "np.arctan2(-R[2, 0], R[2, 2])" in sol.code
    assert str(sol.path) == str(Path("..") / "solutions" / "04_euler_angles_solutions.ipynb")
    assert "### BEGIN SOLUTION" not in sol.code and "HIDDEN" not in sol.code
    assert sol.code in repr(sol) and "reference solution" in repr(sol)
    assert "np.arctan2(-R[2, 0], R[2, 2])" in sol._repr_html_()
    # two check cells, two answer cells; the learner's placeholder lines (angles = ...) are left out
    both = solution("euler-80")
    assert both.code.count("rotlab.axis_angle_to_matrix") == 2 and "matrix_to_euler" in both.code
    assert "angles = ...      # (h, p, r)" not in both.code and 'seq = "yxz"' in both.code
    # one cell with three functions: only the exercise's own
    ry = solution("ry").code
    assert ry.startswith("def rot_y(angle):") and "rot_x" not in ry and "rot_z" not in ry


def test_solution_reads_at_call_time(monkeypatch, tmp_path):
    folder = tmp_path / "mine"
    folder.mkdir()
    nb = json.loads((SOLUTIONS / "03_basic_rotations_solutions.ipynb").read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        src = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        cell["source"] = src.replace("c, s = np.cos(angle), np.sin(angle)", "c, s = np.cos(angle), np.sin(angle)  # edited")
    (folder / "03_basic_rotations_solutions.ipynb").write_text(json.dumps(nb), encoding="utf-8")
    monkeypatch.setenv(reference.SOLUTIONS_ENV, str(folder))
    assert "# edited" in solution("rx").code
    assert not solution("euler-80").found   # that folder has no notebook 4


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
def test_every_exercise_has_a_reference_solution(exercise_id, monkeypatch):
    monkeypatch.chdir(EXERCISE_NOTEBOOKS)
    sol = solution(exercise_id)
    assert sol.found and sol.code.strip(), exercise_id
    compile(sol.code if not sol.code.startswith(" ") else "if True:\n" + sol.code, exercise_id, "exec")


def test_without_solutions_it_says_they_are_not_installed(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)   # a graded class: the package only, no repository around
    sol = solution("rx")
    assert not sol.found and sol.code == ""
    assert "Solutions are not part of this installation of rotlab" in repr(sol)
    assert "your instructor releases them" in repr(sol) and "your instructor releases them" in sol._repr_html_()
    assert "There is no exercise" in repr(solution("nope"))


def _docstrings_and_comments(path: Path) -> str:
    source = path.read_text(encoding="utf-8")
    parts = [tok.string for tok in tokenize.generate_tokens(io.StringIO(source).readline) if tok.type == tokenize.COMMENT]
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.Module, ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            doc = ast.get_docstring(node, clean=False)
            if doc:
                parts.append(doc)
    return "\n".join(parts)


def _text_of(path: Path) -> str:
    """The text in a module that a learner reads (help(), messages, hints): its strings and comments."""
    source = path.read_text(encoding="utf-8")
    parts = [tok.string for tok in tokenize.generate_tokens(io.StringIO(source).readline) if tok.type == tokenize.COMMENT]
    parts += [node.value for node in ast.walk(ast.parse(source))
              if isinstance(node, ast.Constant) and isinstance(node.value, str)]
    return "\n".join(parts)


def test_the_package_holds_no_solution_text():
    # The checkers compute the expected answers (a checker must), but no string or comment of the package
    # (docstrings, messages, hints) holds a line of the solution notebooks: solution() reads them at call time.
    package_code = {p: _squash(_text_of(p)) for p in (PACKAGE / "exercises").glob("*.py")}
    for exercise_id in ex.EXERCISES:
        for region in solution_pieces(exercise_id)["regions"]:
            for line in _strip_comments(region).split("\n"):
                piece = _squash(line)
                if len(piece) < 24 or re.fullmatch(r"(\w+)=np\.asarray\(\1(,dtype=float)?\)", piece):
                    continue   # short lines (c, s = np.cos(a), np.sin(a)) and input conversions are common code
                for path, code in package_code.items():
                    assert piece not in code, (exercise_id, path.name, line)


#: Answers as they would stand in a docstring or comment (the issue: __init__'s doctest showed euler-80's).
DOC_ANSWERS = [r"(?<![\d.])33\.1\d*", r"(?<![\d.])57\.[56]\d", r"(?<![\d.])213\.1", r"(?<![\d.])122\.4",
               r"\b40, 90, -10\b", r"Rz\(h \+ r\)", r"(?<![\d.])0\.2094", r"-6, 6, 12",
               r"\[\[0, 0, 1\], \[1, 0, 0\], \[0, 1, 0\]\]"]


@pytest.mark.parametrize("path", sorted(PACKAGE.rglob("*.py")),
                         ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_answer_in_a_docstring_or_comment_of_the_package(path):
    text = _docstrings_and_comments(path)
    found = [p for p in DOC_ANSWERS if re.search(p, text)]
    assert not found, (path, found)


def test_help_on_rotlab_exercises_shows_no_answer():
    doc = ex.__doc__
    assert "solution(" in doc and "configure(" in doc
    assert not [p for p in DOC_ANSWERS if re.search(p, doc)], doc
