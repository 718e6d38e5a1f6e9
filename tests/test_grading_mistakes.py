"""``python -m rotlab.grading mistakes``: students, not check cells; labels that say what the message says; whole ticks.

Built on the grader's results files (``rotlab-grading/<assignment>/<student>/<notebook>.json``, as
rotlab.grading.preprocessors writes them), with messages the checkers really give.
"""

from __future__ import annotations

import json

import pytest

from rotlab.exercises import feedback
from rotlab.grading import reports

pytest.importorskip("matplotlib")


def _write(root, student, cells):
    path = root / reports.RESULTS_DIR / "04_euler_angles" / student / "04_euler_angles_exercises.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"status": "graded", "seconds": 3.0, "limit": 240, "flags": [], "cells": cells}))


def _cell(exercise, fb, graded=""):
    return {"exercise": exercise, "status": fb.status, "message": fb.message, "graded": graded}


def test_mistakes_count_students_with_real_messages(tmp_path):
    radians = feedback("euler-80", [0.5777, 1.0053, 0.5777], seq="yxz", degrees=True)  # radians given as degrees
    same_h = feedback("gimbal-lock", [30.01, 90, 5], degrees=True)
    assert same_h.status == "wrong" and "within rounding, the head angle you were given" in same_h.message, same_h
    # two check cells of euler-80 (the camera's triple and the classic one) with the same mistake: one student
    _write(tmp_path, "ann", {"euler-80-check": _cell("euler-80", radians),
                             "euler-80-classic-check": _cell("euler-80", radians),
                             "gimbal-lock-check": _cell("gimbal-lock", same_h)})
    _write(tmp_path, "bob", {"euler-80-check": _cell("euler-80", feedback("euler-80", [33.1, 57.6, 33.1], seq="yxz",
                                                                          degrees=True)),
                             "gimbal-lock-check": _cell("gimbal-lock", same_h)})
    _write(tmp_path, "cem", {"euler-80-check": _cell("euler-80", radians)})
    counts = reports.mistakes(tmp_path, out=open(tmp_path / "table.txt", "w"), csv_path=tmp_path / "m.csv")
    name = reports.mistake_of(radians.status, radians.message)
    assert counts["euler-80"][name] == 2  # ann and cem, not 3 (ann's two cells)
    assert sum(counts["euler-80"].values()) == 2
    # "h = 30.01 is, within rounding, the head angle you were given": not "rounded too coarsely"
    assert dict(counts["gimbal-lock"]) == {"kept the head angle you were given": 2}
    rows = (tmp_path / "m.csv").read_text().splitlines()
    assert f"euler-80,{name},2,3" in rows, rows


def test_labels_say_what_the_message_says():
    coarse = feedback("euler-80", [33, 58, 33], seq="yxz", degrees=True)
    assert reports.mistake_of(coarse.status, coarse.message) == "typed too coarsely", coarse
    off = feedback("euler-80", [33.5, 57.6, 33.1], seq="yxz", degrees=True)
    assert reports.mistake_of(off.status, off.message) == "off by more than rounding explains", off


def test_the_chart_has_whole_ticks(tmp_path):
    ticks = reports._chart([("euler-80", "degrees for radians (or back)", 2, 3), ("rx", "library stand-in", 1, 3)],
                           tmp_path / "m.png")
    assert ticks and all(t == int(t) for t in ticks), ticks
    assert (tmp_path / "m.png").stat().st_size > 5_000
