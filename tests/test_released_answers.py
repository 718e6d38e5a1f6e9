"""No exercise's answer in what a learner gets before answering.

Every released notebook (``exercises/``; nbgrader's release differs only by
``raise NotImplementedError()`` lines, see tests/test_nbgrader.py) is run
untouched, as a learner's kernel would (no strict checks), and its sources and
every output (text, HTML, streams) are searched for the answers of its
exercises, in the usual roundings; the README is searched for all of them.
Narrative cells after an exercise may show the learner's own result once it
passes, so they print nothing of the answer while it is "not attempted".
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from _support import nbformat, run_untouched  # nbformat: imported on first use (about 3 s)

ROOT = Path(__file__).resolve().parent.parent
EXERCISES = ROOT / "exercises"

# Answers (and giveaway formulas) per notebook, as regexes over the text a learner sees.
ANSWERS = {
    "01_keyframing": {
        "lerp-leaves-so3": [r"(?<![\d.])0\.250*(?!\d)", r"\b1\s*/\s*4\b", r"\ba quarter\b", r"det M\(t\) = 0\.2500"],
    },
    "02_rotation_groups": {
        "classify-matrices": [r"['\"][A-F]['\"]\s*:\s*['\"](rotation|reflection|not orthogonal)['\"]",
                              r"\b[A-F]: orthogonal (True|False)", r"point reflection", r"\b[A-F]\b is a (rotation|reflection)"],
    },
    "03_basic_rotations": {
        "composition-order": [r"\[\[0\.?\s+0\.?\s+1\.?\]\s*\[1\.?\s+0\.?\s+0\.?\]\s*\[0\.?\s+1\.?\s+0\.?\]\]",
                              r"Rz\s*@\s*Rx\s*:", r"R_?z\(90\)\s*@?\s*R_?x\(90\)"],
    },
    "04_euler_angles": {
        "euler-80 (yxz)": [r"(?<![\d.])33\.1\d*", r"(?<![\d.])57\.[56]\d*"],
        "euler-80 (ZXZ)": [r"(?<![\d.])70\.(8|9)\d*", r"(?<![\d.])63\.3\d*", r"(?<![\d.])19\.(1|2)\d*"],
        "euler-80-other": [r"(?<![\d.])213\.1\d*", r"(?<![\d.])122\.4\d*", r"(?<![\d.])146\.(8|9)\d*",
                           r"180\S*\s*-\s*p\b", r"\bh\s*\+\s*180"],
        "gimbal-lock": [r"\bh\s*\+\s*r\b", r"30\s*-\s*h\b"],
        "camera-angles": [r"arctan2\(\s*-\s*R\[2,\s*0\]"],
    },
    "05_arbitrary_axis": {},
    "06_quaternions": {
        "non-commutative": [r"-6\.?,?\s+6\.?,?\s+12\b", r"\(0, -6, 6, 12\)", r"x=-6, y=6, z=12"],
        "two-vectors": [r"1 \+ s \. t", r"\(1 \+ s\s*\\cdot\s*t", r"any axis perpendicular to"],
    },
    "07_slerp": {
        "slerp-speed": [r"(?<![\d.])0\.209\d*", r"\b12\.\s+12\.", r"\b12 degrees\b", r"2\s*(pi|π|\\pi)\s*/\s*30"],
    },
}


def _texts(nb):
    """Everything a learner sees in the notebook: sources and outputs."""
    for cell in nb.cells:
        yield f"cell {cell.id} (source)", cell.source
        for out in cell.get("outputs", []):
            if "text" in out:
                yield f"cell {cell.id} (output)", out["text"]
            for mime, data in out.get("data", {}).items():
                if mime.startswith("text/"):
                    yield f"cell {cell.id} ({mime})", data if isinstance(data, str) else "".join(data)


def _find(texts, answers):
    hits = []
    for where, text in texts:
        for exercise, patterns in answers.items():
            for pattern in patterns:
                m = re.search(pattern, text)
                if m:
                    hits.append(f"{exercise}: {m.group(0)!r} in {where}")
    return hits


@pytest.mark.kernel
@pytest.mark.parametrize("name", sorted(ANSWERS))
def test_released_notebook_run_untouched_shows_no_answer(name, tmp_path_factory):
    # run as a learner's kernel runs it (no strict checks, the inline backend), once per test run for this test and
    # test_exercise_notebooks (tests/_support.py)
    nb = run_untouched(tmp_path_factory, name)
    hits = _find(_texts(nb), ANSWERS[name])
    assert not hits, f"exercises/{name}_exercises.ipynb gives answers away: {hits}"


def test_the_patterns_find_the_answers_in_the_solutions():
    """The search is not vacuous: the executed solution notebooks do show these answers."""
    for name, answers in ANSWERS.items():
        if not answers:
            continue
        nb = nbformat.read(ROOT / "solutions" / f"{name}_solutions.ipynb", as_version=4)
        found = {h.split(":")[0] for h in _find(_texts(nb), answers)}
        assert found == set(answers), (name, set(answers) - found)


def test_readme_gives_no_answer():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    every = {f"{n}/{e}": p for n, answers in ANSWERS.items() for e, p in answers.items()}
    hits = _find([("README.md", text)], every)
    assert not hits, hits


@pytest.mark.parametrize("lecture", sorted(p.name for p in (ROOT / "notebooks").glob("*.ipynb")))
def test_lecture_notebooks_do_not_show_the_composition_order_answer(lecture):
    """The committed, executed lecture notebooks (a learner reads them before the exercises) show no matrix that
    is composition-order's answer R_xz = Rz(90) Rx(90): not 03's "Rx Ry" product, not 06's matrix of q_rot."""
    nb = nbformat.read(ROOT / "notebooks" / lecture, as_version=4)
    hits = _find(_texts(nb), {"composition-order": ANSWERS["03_basic_rotations"]["composition-order"]})
    assert not hits, hits
