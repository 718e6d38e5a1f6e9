"""The exercise notebooks, taken as a learner takes them: in JupyterLab, in Chromium.

For each notebook in ``exercises/`` (picked up automatically), in a fresh workspace:

- signed as a learner's own copy is, it opens trusted, and scrolled through logs no console
  error (``test_console_on_open.open_signed``);
- it opens with no unsaved changes;
- "run all" leaves no cell with an error or a traceback, and every check cell
  (nbgrader ``grade``) shows a rendered feedback box saying "not attempted",
  read from the page, with the message ``rotlab.exercises.check`` gives for the
  untouched notebook; axe-core finds nothing serious or critical in those boxes and
  rotlab's other outputs (``test_a11y_in_browser.axe_violations``);
- for one exercise (``WRONG`` below: a mistake learners make, e.g. degrees where
  radians are asked, a transposed matrix, a cross product the wrong way round),
  the wrong answer goes into the answer cell's editor, its own lines typed key by
  key (the cell's given lines, its ``def`` and ``return``, as they were), the
  answer cell and its check cell are run with Shift+Enter, and the feedback box
  must show the very message that ``check(id, that_answer)`` returns in this
  process (the notebook's cells executed here the same way, strict checks off),
  drawn as not passed (the verdict's label, and the colour of its bar and badge), with no traceback in the
  kernel (strict mode is off in a learner's server);
- then the solution (the solution notebook's answer cell, its solution region
  included, markers dropped) is pasted over it (each line one text input, as a
  paste puts it: :meth:`jupyter_page.LearnerCells.type_source`), and the box says correct;
- a hint is asked for twice (the notebook's hint cell run again, or a cell the
  learner adds, ``hint("id")``), and the second box is the next hint: hint 1,
  then hint 2, each with the text ``rotlab.exercises`` holds for it.

Screenshots of every box (not attempted, wrong, right, both hints) land in
``artifacts/browser/exercises/`` (git-ignored); the times in ``timings.json``.
"""

from __future__ import annotations

import contextlib
import html
import io
import json
import re
import time
from pathlib import Path

import pytest

from jupyter_page import (
    ARTIFACTS,
    REPO,
    TIMINGS,
    LearnerCells,
    NotebookError,
    NotebookRun,
    assert_opens_clean,
    exercise_notebooks,
    wait_for,
)
from test_a11y_in_browser import ROTLAB_OUTPUTS, axe_violations
from test_console_on_open import open_signed, report_console

NOTEBOOKS = exercise_notebooks()
IDS = [p.stem for p in NOTEBOOKS]
SOLUTIONS = REPO / "solutions"
SHOTS = ARTIFACTS / "exercises"

# One wrong answer per notebook, of a kind learners type: (exercise id, answer
# cell's grade_id, check cell's grade_id, the lines typed where the notebook
# says "# YOUR CODE HERE" (and, for a function, instead of its
# ``raise NotImplementedError()``), at that line's indentation).
WRONG = {
    "01_keyframing": ("lerp-leaves-so3", "lerp-leaves-so3-answer", "lerp-leaves-so3-check", [
        "det_M = np.linalg.det(R1 + R2)   # forgot the 1/2",
    ]),
    "02_rotation_groups": ("classify-matrices", "classify-matrices-answer", "classify-matrices-check", [
        # B swaps x and y: it looks like a quarter turn, but det B = -1
        'classes = {"A": "rotation", "B": "rotation", "C": "not orthogonal", "D": "reflection",',
        '           "E": "rotation", "F": "not orthogonal"}',
    ]),
    "03_basic_rotations": ("rx", "basic-answer", "rx-check", [
        "c, s = np.cos(angle), np.sin(angle)",
        "return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])   # the transpose",
    ]),
    "04_euler_angles": ("euler-80", "euler-80-classic-answer", "euler-80-classic-check", [
        # issue 28: the classic-sequence task said "Correct" to a Tait-Bryan sequence
        'classic_seq = "XYZ"   # three different axes: not a classic sequence',
        "R = rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True)",
        "classic_angles = rotlab.matrix_to_euler(R, classic_seq, degrees=True)",
    ]),
    "05_arbitrary_axis": ("complete-basis", "complete-basis-answer", "complete-basis-check", [
        "r = np.asarray(r, dtype=float)",
        "s = np.array([-r[1], r[0], 0.0])   # not normalised, and zero for r along z",
        "t = np.cross(r, s)",
        "return np.array([r, s, t])",
    ]),
    "06_quaternions": ("hamilton-product", "hamilton-product-answer", "hamilton-product-check", [
        "qs, qv = q[0], np.asarray(q[1:], dtype=float)",
        "ps, pv = p[0], np.asarray(p[1:], dtype=float)",
        "return np.concatenate([[qs * ps - qv @ pv], np.cross(pv, qv) + ps * qv + qs * pv])",
    ]),
    "07_slerp": ("slerp", "slerp-answer", "slerp-check", [
        # Shoemake's sin form with no guard and no short way round
        "q1, q2 = np.asarray(q1, dtype=float), np.asarray(q2, dtype=float)",
        "phi = np.arccos(np.clip(q1 @ q2, -1, 1))",
        "return (np.sin((1 - t) * phi) * q1 + np.sin(t * phi) * q2) / np.sin(phi)",
    ]),
}


def _norm(text: str) -> str:
    return " ".join(str(text).split())


def _rgb(hex_colour: str) -> str:
    h = hex_colour.lstrip("#")
    return "rgb({}, {}, {})".format(*(int(h[i:i + 2], 16) for i in (0, 2, 4)))


def _read(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def _source(cell) -> str:
    s = cell["source"]
    return "".join(s) if isinstance(s, list) else s


def _grade_id(cell):
    return cell.get("metadata", {}).get("nbgrader", {}).get("grade_id")


def _cell_by_id(nb: dict, grade_id: str) -> dict:
    for c in nb["cells"]:
        if _grade_id(c) == grade_id:
            return c
    raise AssertionError(f"no cell {grade_id!r}")


def wrong_source(template: str, lines: list[str]) -> str:
    """The answer cell with ``lines`` where its first "# YOUR CODE HERE" stub stands."""
    src = template.split("\n")
    for k, line in enumerate(src):
        if line.strip() == "# YOUR CODE HERE":
            indent = line[: len(line) - len(line.lstrip())]
            end = k + 1
            if end < len(src) and src[end].strip() == "raise NotImplementedError()":
                end += 1
            return "\n".join(src[:k] + [indent + x for x in lines] + src[end:])
    raise AssertionError(f"no '# YOUR CODE HERE' in {template!r}")


def right_source(solution_cell: dict) -> str:
    """The solution notebook's answer cell, its solution region in, the markers out."""
    lines = _source(solution_cell).split("\n")
    assert any("### BEGIN SOLUTION" in x for x in lines)
    return "\n".join(x for x in lines if x.strip() not in ("### BEGIN SOLUTION", "### END SOLUTION"))


class LearnerKernel:
    """The notebook's code cells executed in this process, as the learner's kernel runs them.

    ``run_all()`` gives each check cell's ``feedback``; ``run(source)`` runs one
    more cell (the edited answer cell, then its check cell) in the same namespace.
    """

    def __init__(self):
        import matplotlib

        matplotlib.use("Agg")
        self.ns = {"display": lambda *a, **k: None, "__name__": "__main__"}

    def run(self, source: str):
        self.ns.pop("feedback", None)
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            exec(compile(source, "<cell>", "exec"), self.ns)
        return self.ns.get("feedback")

    def run_all(self, nb: dict) -> dict:
        import matplotlib.pyplot as plt

        feedback = {}
        for c in nb["cells"]:
            if c["cell_type"] == "code":
                fb = self.run(_source(c))
                if c["metadata"].get("nbgrader", {}).get("grade"):
                    feedback[_grade_id(c)] = fb
        plt.close("all")
        return feedback


def _assert_colours(box, colour: str, what: str):
    """The bar and the verdict badge in the verdict's colour, the badge's text white."""
    colour = _rgb(colour)
    drawn = (box["borderColor"], box["headBackground"], box["headColor"])
    assert drawn == (colour, colour, "rgb(255, 255, 255)"), (
        f"{what}: the box should be drawn in {colour} (bar, badge) with white badge text; "
        f"the page draws bar {drawn[0]}, badge {drawn[1]}, badge text {drawn[2]}"
    )


def _assert_box(box, fb, what: str):
    """The rendered box shows ``fb`` (a rotlab Feedback): its verdict, id, title and message."""
    from rotlab.exercises import boxes

    assert box is not None, f"{what}: no rendered HTML output (no feedback box) in the check cell"
    text = _norm(box["text"])
    label = boxes.LABEL[fb.status].capitalize()
    icon = html.unescape(boxes.ICON[fb.status])
    assert text.startswith(_norm(f"{icon} {label}")), (
        f"{what}: the box should open with {icon} {label!r}; it reads {text!r}"
    )
    assert fb.exercise_id in text and _norm(fb.title) in text, f"{what}: id/title missing in {text!r}"
    assert text.endswith(_norm(fb.message)), (
        f"{what}: the box shows\n  {text!r}\nbut check() in Python says\n  {_norm(fb.message)!r}"
    )
    _assert_colours(box, boxes.COLOUR[fb.status], f"{what} ({fb.status})")
    assert box["scrollWidth"] <= box["clientWidth"] + 1, (
        f"{what}: the box's text overflows it ({box['scrollWidth']} px in {box['clientWidth']} px)"
    )
    for raw in ("&lt;", "&gt;", "&amp;", "Feedback(", "<div", "<span"):
        assert raw not in box["text"], f"{what}: raw markup {raw!r} in the box: {text!r}"


def _assert_no_errors(run: NotebookRun, cells: LearnerCells, what: str):
    errors = run.state()["errors"]
    assert not errors, f"{what}: cell error(s): {errors}"
    shown = [
        (c["index"], o["mime"], o["text"][:300])
        for c in cells.cells()
        for o in c["outputs"]
        if "Traceback" in o["text"] or o["mime"] == "application/vnd.jupyter.stderr"
    ]
    assert not shown, f"{what}: a traceback, error or warning on the page: {shown}"


def _run_all(run: NotebookRun, cells: LearnerCells, timeout=120.0) -> float:
    t0 = time.monotonic()
    run.page.evaluate("{ window.jupyterapp.commands.execute('notebook:run-all-cells'); }")
    stable = 0
    while True:
        st = run.state()
        if st.get("errors"):
            raise NotebookError(f"{run.name}: cell error(s) after run-all: {st['errors']}")
        cs = cells.cells()
        code = [c for c in cs if c["type"] == "code"]
        if st["kernel"] == "idle" and all(c["count"] is not None and not c["running"] for c in code):
            stable += 1
            if stable >= 3:
                return time.monotonic() - t0
        else:
            stable = 0
        if time.monotonic() - t0 > timeout:
            raise NotebookError(
                f"{run.name}: run-all did not finish within {timeout:.0f} s: kernel {st['kernel']}, "
                f"{sum(c['count'] is None for c in code)} code cells not run"
            )
        time.sleep(0.1)


def _shot(cells: LearnerCells, i: int, name: str):
    SHOTS.mkdir(parents=True, exist_ok=True)
    loc = cells.cell(i).locator(".jp-OutputArea-output[data-mime-type='text/html']").first
    loc.scroll_into_view_if_needed()
    loc.screenshot(path=str(SHOTS / f"{name}.png"))


def _answer(run, cells, i_answer, i_check, source, what, keyed=None):
    """Type ``source`` into the answer cell (``keyed``: the lines typed key by key, the others pasted;
    :meth:`LearnerCells.type_source`), Shift+Enter it and its check cell; return the box."""
    typed = cells.type_source(i_answer, source, keyed)
    assert typed == source, (
        f"{what}: the editor holds other text than was typed:\n{typed!r}\nwanted\n{source!r}"
    )
    before = cells.counts()
    kb = run.page.keyboard
    kb.press("Shift+Enter")  # runs the answer cell; the check cell below is selected
    cells.wait_executed([i_answer], before)
    active = run.page.evaluate("() => window.jupyterapp.shell.currentWidget.content.activeCellIndex")
    assert active == i_check, f"{what}: after Shift+Enter, cell {active} is selected, not the check cell"
    kb.press("Shift+Enter")
    cells.wait_executed([i_check], before)
    return cells.box(i_check)


def _hint_twice(run, cells, exercise_id, i_hint, name):
    """Show two hints in one cell: the notebook's hint cell (``i_hint``, run once by run-all)
    run again, or a cell the learner adds below, run twice; each box must be the next of
    the exercise's hints, as rotlab holds them."""
    from rotlab.exercises import EXERCISES, boxes as feedback_boxes

    kb = run.page.keyboard
    boxes = []
    if i_hint is None:
        kb.press("Escape")
        kb.press("b")  # a new cell below, as a learner adds one
        i_hint = run.page.evaluate("() => window.jupyterapp.shell.currentWidget.content.activeCellIndex")
        typed = cells.type_source(i_hint, f'hint("{exercise_id}")')
        assert typed == f'hint("{exercise_id}")', f"{name}: the new cell holds {typed!r}"
    else:
        boxes.append(cells.box(i_hint))  # run-all showed the first hint already
        _shot(cells, i_hint, f"{name}-hint1")
        cells.cell(i_hint).locator(".cm-content").click()
    while len(boxes) < 2:
        before = cells.counts()
        kb.press("Control+Enter")  # run in place
        cells.wait_executed([i_hint], before)
        boxes.append(cells.box(i_hint))
        _shot(cells, i_hint, f"{name}-hint{len(boxes)}")
    hints = EXERCISES[exercise_id].hints
    texts = []
    for level, box in enumerate(boxes, start=1):
        assert box is not None, f"{name}: the hint cell shows no box"
        _assert_colours(box, feedback_boxes.HINT_COLOUR, f"{name}, hint {level}")
        text = _norm(box["text"])
        assert text.startswith(f"Hint {level} of {len(hints)}"), f"{name}: hint {level} reads {text!r}"
        assert text.endswith(_norm(hints[level - 1])), (
            f"{name}: hint {level} shows {text!r}; rotlab's hint {level} is {hints[level - 1]!r}"
        )
        texts.append(text)
    assert texts[0] != texts[1], f"{name}: running the hint cell again shows the same hint: {texts[0]!r}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_exercise_notebook_as_a_learner(page, jupyter_server, path, monkeypatch):
    from rotlab.exercises import STRICT_ENV

    monkeypatch.delenv(STRICT_ENV, raising=False)  # as in the learner's kernel
    name = path.stem.removesuffix("_exercises")  # WRONG is keyed by the lecture notebook's name
    assert name in WRONG, f"{name}: add a wrong answer for this exercise notebook to WRONG"
    exercise_id, answer_id, check_id, wrong_lines = WRONG[name]
    nb = _read(path)
    solution = _read(SOLUTIONS / f"{name}_solutions.ipynb")

    # What the learner's kernel should say, computed here.
    untouched = LearnerKernel().run_all(nb)
    assert untouched and all(fb is not None for fb in untouched.values()), untouched
    wrong_src = wrong_source(_source(_cell_by_id(nb, answer_id)), wrong_lines)
    right_src = right_source(_cell_by_id(solution, answer_id))
    check_src = _source(_cell_by_id(nb, check_id))
    k = LearnerKernel()
    k.run_all(nb)
    k.run(wrong_src)
    fb_wrong = k.run(check_src)
    assert fb_wrong.exercise_id == exercise_id and fb_wrong.status == "wrong", (
        f"{name}: WRONG's answer should be judged wrong, check() says {fb_wrong!r}"
    )
    k.run(right_src)
    fb_right = k.run(check_src)
    assert fb_right.passed, f"{name}: the solution's answer does not pass here: {fb_right!r}"

    run = NotebookRun(name, "lab", page, {"cells": len(nb["cells"]), "widgets": 0})
    TIMINGS[f"exercises/{name}"] = run.timings
    cells = LearnerCells(page)
    t0 = time.monotonic()
    try:
        # the learner's own copy is signed (trusted): opened so and scrolled through, it logs no console error
        rel = f"exercises/{path.name}"
        _, found = open_signed(page, jupyter_server, rel, path, run=run)
        assert not any(found.values()), report_console(rel, found)
        assert_opens_clean(page, name)

        run.timings["run_all_done_s"] = round(_run_all(run, cells), 2)
        jupyter_server.remember_kernels()
        _assert_no_errors(run, cells, f"{name} after run-all")
        page_cells = cells.cells()
        checks = [c for c in page_cells if c["grade"]]
        assert {c["grade_id"] for c in checks} == set(untouched), (
            f"{name}: the page's check cells {[c['grade_id'] for c in checks]} are not the file's"
        )
        for c in checks:
            # the box as drawn: at load 12 the last box of notebook 6 was once read off the page (its computed
            # styles all empty: the node was replaced while it was read; its text was there); read it again
            box = wait_for(lambda: (lambda b: b if b and b.get("borderColor") else None)(cells.box(c["index"])),
                           timeout=15.0, interval=0.5) or cells.box(c["index"])
            fb = untouched[c["grade_id"]]
            assert fb.status == "not attempted", f"{name}: untouched {c['grade_id']} gives {fb!r}"
            _assert_box(box, fb, f"{name}, untouched {c['grade_id']}")
            assert "not attempted" in _norm(box["text"]).lower()
        # axe-core on rotlab's feedback and hint boxes as the learner first sees them (test_a11y_in_browser)
        found = axe_violations(page, ROTLAB_OUTPUTS)
        assert not found, f"{name}: axe-core, serious/critical:\n" + json.dumps(found, indent=1)
        i_check = cells.index(check_id)
        i_answer = cells.index(answer_id)
        _shot(cells, i_check, f"{name}-{exercise_id}-0-not-attempted")

        # the learner's own lines typed key by key, the cell's given lines (its def, its return) kept as they were
        own = {w.strip() for w in wrong_lines}
        keyed = {n for n, line in enumerate(wrong_src.split("\n")) if line.strip() in own}
        assert len(keyed) >= len(own), (keyed, own)
        box = _answer(run, cells, i_answer, i_check, wrong_src, f"{name}, wrong {exercise_id}", keyed)
        _shot(cells, i_check, f"{name}-{exercise_id}-1-wrong")
        _assert_box(box, fb_wrong, f"{name}, wrong {exercise_id}")
        assert "not quite" in box["text"].lower()
        _assert_no_errors(run, cells, f"{name} after the wrong answer")

        # then the whole right answer pasted over it (written elsewhere, or copied from a class-mate)
        box = _answer(run, cells, i_answer, i_check, right_src, f"{name}, right {exercise_id}", keyed=set())
        _shot(cells, i_check, f"{name}-{exercise_id}-2-right")
        _assert_box(box, fb_right, f"{name}, right {exercise_id}")
        _assert_no_errors(run, cells, f"{name} after the right answer")

        hint_cells = [
            c["index"] for c in cells.cells()
            if c["type"] == "code" and re.fullmatch(rf'\s*hint\("{re.escape(exercise_id)}"\)\s*', c["source"])
        ]
        _hint_twice(run, cells, exercise_id, hint_cells[0] if hint_cells else None, f"{name}-{exercise_id}")
        _assert_no_errors(run, cells, f"{name} after the hints")
    finally:
        run.timings["total_s"] = round(time.monotonic() - t0, 2)
        try:
            SHOTS.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(SHOTS / f"{name}.png"))
        except Exception:
            pass
