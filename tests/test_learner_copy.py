"""The learner's own copy (rotlab/learner_copy.py, run by `make lab`): an update never loses an answer.

* A course update taken as README's quick start says (``git pull``, then ``make lab``'s copy
  step) in a clone of the real course: the learner's answer is kept, the course's new text is
  in, the pull does not conflict and ``git status --porcelain`` stays empty.
* Each rule on small synthetic notebooks: running a notebook (outputs) is no edit; a file the
  course did not change is never touched; edits outside the answer cells, or an answer cell
  the new version no longer has, keep the learner's file beside the new one; nothing is deleted.

(tests/test_serve.py runs the served course and saves through the server.)
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from rotlab import learner_copy
from rotlab.learner_copy import RECORD, update

ROOT = Path(__file__).resolve().parents[1]
GIT = ["git", "-c", "user.name=rotlab test", "-c", "user.email=test@example.invalid",
       "-c", "init.defaultBranch=main", "-c", "pull.rebase=false", "-c", "advice.detachedHead=false"]


def _git(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([*GIT, *args], cwd=cwd, capture_output=True, text=True)


def _nb(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def _save(path: Path, nb: dict) -> None:
    path.write_text(json.dumps(nb, indent=1) + "\n", encoding="utf-8")


def _cell(nb: dict, cell_id: str) -> dict:
    return next(c for c in nb["cells"] if c.get("id") == cell_id)


def _src(cell: dict) -> str:
    return "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]


def _copy_step(clone: Path) -> str:
    """The copy step as `make lab` runs it, from the clone's root."""
    done = subprocess.run([sys.executable, "-m", "rotlab.learner_copy", "--course", ".", "--into", "my-course",
                           "--no-sign"], cwd=clone, capture_output=True, text=True,
                          env={**__import__("os").environ, "PYTHONPATH": str(ROOT)})
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.mark.skipif(shutil.which("git") is None, reason="git is not installed")
def test_a_course_update_keeps_the_answer_and_pulls_without_conflict(tmp_path):
    upstream, clone = tmp_path / "upstream", tmp_path / "clone"
    upstream.mkdir()
    for d in learner_copy.COURSE_FOLDERS:
        shutil.copytree(ROOT / d, upstream / d)
    shutil.copy(ROOT / ".gitignore", upstream / ".gitignore")
    assert _git(upstream, "init", "-q").returncode == 0
    _git(upstream, "add", "-A")
    assert _git(upstream, "commit", "-q", "-m", "the course").returncode == 0
    assert _git(tmp_path, "clone", "-q", str(upstream), str(clone)).returncode == 0

    out = _copy_step(clone)
    assert "Made your own copy of the course in my-course/" in out, out
    exercise = next(iter(sorted((clone / "my-course" / "exercises").glob("04_*.ipynb"))))
    rel_ex = exercise.relative_to(clone / "my-course").as_posix()
    lecture_rel = next(iter(sorted((upstream / "notebooks").glob("02_*.ipynb")))).relative_to(upstream).as_posix()

    # The learner answers, runs the notebook (outputs), and runs a lecture notebook too.
    mine = _nb(exercise)
    answer_cell = next(c for c in mine["cells"] if learner_copy._is_answer(c))
    answer_id, answer = answer_cell["id"], 'seq = "yxz"\nangles = [1.0, 2.0, 3.0]  # my answer\n'
    answer_cell["source"] = answer
    answer_cell["outputs"] = [{"output_type": "stream", "name": "stdout", "text": "ran\n"}]
    mine["cells"].append(_empty_cell("shift-enter-1"))  # Shift+Enter on the last cell (issue 28: "kept")
    _save(exercise, mine)
    lecture = _nb(clone / "my-course" / lecture_rel)
    code = next(c for c in lecture["cells"] if c["cell_type"] == "code")
    code["outputs"], code["execution_count"] = [{"output_type": "stream", "name": "stdout", "text": "x\n"}], 7
    lecture["cells"].append(_empty_cell("shift-enter-2"))
    _save(clone / "my-course" / lecture_rel, lecture)
    assert _git(clone, "status", "--porcelain").stdout == ""

    # The course changes: an exercise's text and a lecture notebook.
    up_ex, up_lec = _nb(upstream / rel_ex), _nb(upstream / lecture_rel)
    task = next(c for c in up_ex["cells"] if c["cell_type"] == "markdown")
    task["source"] = _src(task) + "\n\nA clearer sentence from the course update."
    lec_md = next(c for c in up_lec["cells"] if c["cell_type"] == "markdown")
    lec_md["source"] = _src(lec_md) + "\n\nA lecture update."
    _save(upstream / rel_ex, up_ex)
    _save(upstream / lecture_rel, up_lec)
    _git(upstream, "commit", "-q", "-am", "course update")

    pulled = _git(clone, "pull", "-q")
    assert pulled.returncode == 0, pulled.stdout + pulled.stderr
    out = _copy_step(clone)
    assert f"merged  my-course/{rel_ex}" in out and answer_id in out, out
    assert f"updated my-course/{lecture_rel}" in out, out
    assert len(out.strip().splitlines()) == 2, out  # one line per file, only the two that changed

    merged = _nb(exercise)
    assert _src(_cell(merged, answer_id)) == answer, "the learner's answer was lost"
    assert "A clearer sentence from the course update." in json.dumps(merged), "the update is not in"
    assert "A lecture update." in (clone / "my-course" / lecture_rel).read_text(encoding="utf-8")
    assert _git(clone, "status", "--porcelain").stdout == ""
    assert not list((clone / "my-course").rglob("*.yours-*")), "nothing needed keeping"

    # Nothing changed since: the next `make lab` writes nothing and says so.
    before = {p: p.read_bytes() for p in (clone / "my-course").rglob("*.ipynb")}
    assert "is up to date with the course" in _copy_step(clone)
    assert before == {p: p.read_bytes() for p in (clone / "my-course").rglob("*.ipynb")}


# --------------------------------------------------------------------------- the rules, one by one


def _notebook(*cells) -> dict:
    return {"nbformat": 4, "nbformat_minor": 5, "metadata": {}, "cells": [dict(c) for c in cells]}


def _md(cid, text, locked=True):
    return {"id": cid, "cell_type": "markdown", "source": text,
            "metadata": {"nbgrader": {"solution": False, "grade": False, "locked": locked}}}


def _code(cid, text, answer=False):
    meta = {"nbgrader": {"solution": answer, "grade": False, "locked": not answer}}
    return {"id": cid, "cell_type": "code", "source": text, "metadata": meta, "outputs": [],
            "execution_count": None}


@pytest.fixture
def course(tmp_path):
    root = tmp_path / "course"
    (root / "notebooks").mkdir(parents=True)
    (root / "exercises").mkdir()
    _save(root / "notebooks" / "01_a.ipynb", _notebook(_md("t", "# Lecture"), _code("c", "x = 1")))
    _save(root / "exercises" / "01_a_exercises.ipynb",
          _notebook(_md("task", "Do it."), _code("ans", "x = ...", answer=True), _code("chk", "check(x)")))
    return root


def _course_edit(course: Path, rel: str, cid: str, text: str) -> None:
    nb = _nb(course / rel)
    _cell(nb, cid)["source"] = text
    _save(course / rel, nb)


def test_first_run_copies_everything_and_a_second_changes_nothing(course, tmp_path):
    into = tmp_path / "mine"
    changes = update(course, into, when="T")
    assert sorted((c.path, c.what) for c in changes) == [
        ("exercises/01_a_exercises.ipynb", "added"), ("notebooks/01_a.ipynb", "added")]
    assert (into / "notebooks" / "01_a.ipynb").read_bytes() == (course / "notebooks" / "01_a.ipynb").read_bytes()
    assert (into / RECORD).is_file()
    assert update(course, into, when="T") == []


def test_a_run_notebook_is_not_an_edit_and_is_replaced(course, tmp_path):
    into = tmp_path / "mine"
    update(course, into)
    mine = _nb(into / "notebooks" / "01_a.ipynb")
    _cell(mine, "c")["outputs"] = [{"output_type": "stream", "name": "stdout", "text": "1\n"}]
    mine["metadata"]["language_info"] = {"name": "python"}
    _save(into / "notebooks" / "01_a.ipynb", mine)
    _course_edit(course, "notebooks/01_a.ipynb", "t", "# Lecture, updated")
    changes = update(course, into, when="T")
    assert [(c.path, c.what) for c in changes] == [("notebooks/01_a.ipynb", "updated")]
    assert "# Lecture, updated" in (into / "notebooks" / "01_a.ipynb").read_text()
    assert changes[0].line("my-course").startswith("updated my-course/notebooks/01_a.ipynb")


def test_an_unchanged_course_file_is_never_touched(course, tmp_path):
    into = tmp_path / "mine"
    update(course, into)
    nb = _nb(into / "notebooks" / "01_a.ipynb")
    nb["cells"].append(_code("mine", "my own experiment"))
    _save(into / "notebooks" / "01_a.ipynb", nb)
    data = (into / "notebooks" / "01_a.ipynb").read_bytes()
    _course_edit(course, "exercises/01_a_exercises.ipynb", "task", "Do it, now.")
    assert [c.path for c in update(course, into)] == ["exercises/01_a_exercises.ipynb"]
    assert (into / "notebooks" / "01_a.ipynb").read_bytes() == data


def test_an_edit_outside_the_answers_keeps_the_learners_file_beside(course, tmp_path):
    into = tmp_path / "mine"
    update(course, into)
    ex = into / "exercises" / "01_a_exercises.ipynb"
    mine = _nb(ex)
    _cell(mine, "ans")["source"] = "x = 42"
    _cell(mine, "chk")["source"] = "print('I changed the check')"
    mine["cells"].append(_code("scratch", "my notes"))
    _save(ex, mine)
    original = ex.read_bytes()
    _course_edit(course, "exercises/01_a_exercises.ipynb", "task", "Do it, now.")
    changes = update(course, into, when="20261221-1200")
    assert [(c.what, c.kept, c.carried) for c in changes] == [
        ("kept", "exercises/01_a_exercises.yours-20261221-1200.ipynb", ("ans",))]
    assert (into / changes[0].kept).read_bytes() == original, "the learner's own file must be kept whole"
    new = _nb(ex)
    assert _src(_cell(new, "task")) == "Do it, now." and _src(_cell(new, "ans")) == "x = 42"
    assert _src(_cell(new, "chk")) == "check(x)"  # the course's check, not the edited one
    line = changes[0].line("my-course")
    assert line == ("kept    my-course/exercises/01_a_exercises.ipynb: the course's new version, with your answers "
                    "carried in (ans); your edited file is kept as "
                    "my-course/exercises/01_a_exercises.yours-20261221-1200.ipynb"), line
    # A second update on the same day keeps a second file, never overwriting the first.
    mine = _nb(ex)
    mine["cells"].append(_code("scratch2", "more notes"))
    _save(ex, mine)
    _course_edit(course, "exercises/01_a_exercises.ipynb", "task", "Do it, again.")
    again = update(course, into, when="20261221-1200")
    assert again[0].kept == "exercises/01_a_exercises.yours-20261221-1200-2.ipynb"
    assert (into / changes[0].kept).read_bytes() == original


def _empty_cell(cid: str, kind: str = "code") -> dict:
    """A cell as JupyterLab adds it on Shift+Enter in the last cell: no source, no nbgrader metadata."""
    cell = {"id": cid, "cell_type": kind, "source": [], "metadata": {}}
    if kind == "code":
        cell.update(outputs=[], execution_count=None)
    return cell


@pytest.mark.parametrize("rel", ["exercises/01_a_exercises.ipynb", "notebooks/01_a.ipynb"])
def test_an_empty_cell_the_learner_added_is_no_edit(course, tmp_path, rel):
    """issue 28: Shift+Enter on the last cell adds an empty cell; the next update "kept" a .yours file."""
    into = tmp_path / "mine"
    update(course, into)
    path = into / rel
    mine = _nb(path)
    if rel.startswith("exercises/"):
        _cell(mine, "ans")["source"] = "x = 42"
    mine["cells"].insert(1, _empty_cell("blank-md", "markdown"))     # an empty cell in between, too
    mine["cells"].append(_empty_cell("blank-1"))
    mine["cells"].append({**_empty_cell("blank-2"), "source": ["\n", "   "]})  # only whitespace
    _save(path, mine)
    first = "task" if rel.startswith("exercises/") else "t"
    _course_edit(course, rel, first, "Updated text.")
    changes = update(course, into, when="T")
    want = "merged" if rel.startswith("exercises/") else "updated"
    assert [(c.path, c.what, c.kept) for c in changes] == [(rel, want, None)], [c.line() for c in changes]
    assert not list(path.parent.glob("*.yours-*")), "an empty added cell made the update keep a file"
    new = _nb(path)
    assert _src(_cell(new, first)) == "Updated text."
    if rel.startswith("exercises/"):
        assert _src(_cell(new, "ans")) == "x = 42"


def test_a_written_cell_the_learner_added_is_still_an_edit(course, tmp_path):
    """The other side of the empty-cell rule: an added cell with text in it keeps the file."""
    into = tmp_path / "mine"
    update(course, into)
    path = into / "notebooks" / "01_a.ipynb"
    mine = _nb(path)
    mine["cells"].append(_empty_cell("blank-1"))
    mine["cells"].append({**_empty_cell("note"), "source": ["# my note"]})
    _save(path, mine)
    _course_edit(course, "notebooks/01_a.ipynb", "t", "Updated text.")
    [change] = update(course, into, when="T")
    assert change.what == "kept" and "my note" in (into / change.kept).read_text()


def test_emptying_a_course_cell_is_an_edit(course, tmp_path):
    """A course cell the learner cleared is not an added empty cell: it counts."""
    into = tmp_path / "mine"
    update(course, into)
    path = into / "notebooks" / "01_a.ipynb"
    mine = _nb(path)
    _cell(mine, "c")["source"] = ""
    _save(path, mine)
    _course_edit(course, "notebooks/01_a.ipynb", "t", "Updated text.")
    [change] = update(course, into, when="T")
    assert change.what == "kept"


def test_an_answer_cell_the_update_removed_is_kept(course, tmp_path):
    into = tmp_path / "mine"
    update(course, into)
    ex = into / "exercises" / "01_a_exercises.ipynb"
    mine = _nb(ex)
    _cell(mine, "ans")["source"] = "x = 42"
    _save(ex, mine)
    up = _nb(course / "exercises" / "01_a_exercises.ipynb")
    up["cells"] = [c for c in up["cells"] if c["id"] != "ans"] + [_code("ans2", "y = ...", answer=True)]
    _save(course / "exercises" / "01_a_exercises.ipynb", up)
    [change] = update(course, into, when="T")
    assert change.what == "kept" and change.carried == ()
    assert "x = 42" in (into / change.kept).read_text()
    assert "x = 42" not in ex.read_text() and "y = ..." in ex.read_text()


def test_an_unreadable_copy_is_kept_and_a_deleted_one_comes_back(course, tmp_path):
    into = tmp_path / "mine"
    update(course, into)
    (into / "exercises" / "01_a_exercises.ipynb").write_text("{ half a notebo")
    (into / "notebooks" / "01_a.ipynb").unlink()
    _course_edit(course, "exercises/01_a_exercises.ipynb", "task", "Do it, now.")
    changes = {c.path: c for c in update(course, into, when="T")}
    assert changes["notebooks/01_a.ipynb"].what == "added"
    kept = changes["exercises/01_a_exercises.ipynb"]
    assert kept.what == "kept" and (into / kept.kept).read_text() == "{ half a notebo"


def test_a_notebook_the_course_dropped_stays_in_the_copy(course, tmp_path):
    into = tmp_path / "mine"
    update(course, into)
    (course / "notebooks" / "01_a.ipynb").unlink()
    assert update(course, into) == []
    assert (into / "notebooks" / "01_a.ipynb").is_file()


def test_bad_places_are_refused_with_a_clear_message(course, tmp_path, capsys):
    with pytest.raises(ValueError, match="cannot be inside the course's own folders"):
        update(course, course / "exercises" / "mine")
    with pytest.raises(FileNotFoundError, match="holds no course notebooks"):
        update(tmp_path / "nowhere", tmp_path / "mine")
    assert learner_copy.main(["--course", str(tmp_path / "nowhere"), "--into", str(tmp_path / "m")]) == 2
    assert "holds no course notebooks" in capsys.readouterr().err


VIEW = "application/vnd.jupyter.widget-view+json"


def _with_widget_view(nb: dict, cid: str, text: str = "<rotlab explorer: run this cell to see it>") -> dict:
    _cell(nb, cid)["outputs"] = [{"output_type": "display_data", "metadata": {},
                                  "data": {"text/plain": text, VIEW: {"model_id": "f00d", "version_major": 2}}}]
    nb["metadata"]["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    return nb


def test_a_copy_saved_with_widget_views_is_cleaned_and_nothing_else_changes(course, tmp_path):
    # issue 28: JupyterLab saved the learner's notebook with its widget views, which reopen as
    # "Error displaying widget: model not found"; the next `make lab` saves them as their fallback text
    into = tmp_path / "mine"
    update(course, into)
    path = into / "notebooks" / "01_a.ipynb"
    mine = _with_widget_view(_nb(path), "c")
    mine["cells"].append(_code("own", "my own experiment"))
    _save(path, mine)
    changes = update(course, into, when="T")
    assert [(c.path, c.what) for c in changes] == [("notebooks/01_a.ipynb", "cleaned")]
    assert "model not found" in changes[0].line("my-course")
    cleaned = _nb(path)
    out = _cell(cleaned, "c")["outputs"][0]
    assert VIEW not in out["data"] and out["data"]["text/plain"] == "<rotlab explorer: run this cell to see it>"
    assert out["metadata"] == {"rotlab_widget": True} and "widgets" not in cleaned["metadata"]
    assert _src(_cell(cleaned, "own")) == "my own experiment"   # the learner's own cell stays
    assert update(course, into, when="T") == []                 # once clean, left alone


def test_the_servers_pre_save_hook_saves_widget_views_as_their_text():
    nb = _with_widget_view(_notebook(_code("c", "explorer")), "c", "<x: run this cell to see it>")
    model = {"type": "notebook", "content": nb}
    learner_copy.pre_save_hook(model=model, path="notebooks/01_a.ipynb", contents_manager=None)
    out = nb["cells"][0]["outputs"][0]
    assert out["data"] == {"text/plain": "<x: run this cell to see it>"} and out["metadata"]["rotlab_widget"]
    assert "widgets" not in nb["metadata"]
    text = {"type": "file", "content": "not a notebook"}
    learner_copy.pre_save_hook(model=text, path="a.txt", contents_manager=None)
    assert text == {"type": "file", "content": "not a notebook"}
