"""Hints escalate when the hint cell is run again (issue 8) and are graduated (issue 9).

``hint(id)`` with no level shows the next hint on every call, per exercise,
for as long as the kernel runs: 1, 2, ... up to the last, which then stays and
says it is the last. An explicit level still shows that level. (What the first
hint may not give away is tested in test_exercise_messages.py.)
"""

from __future__ import annotations

import numpy as np
import pytest

from rotlab import exercises as ex
from rotlab.exercises import hint


@pytest.fixture(autouse=True)
def _fresh_kernel():
    saved = dict(ex._hint_level)
    ex._hint_level.clear()
    yield
    ex._hint_level.clear()
    ex._hint_level.update(saved)


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
def test_rerunning_a_hint_cell_escalates_then_stays_at_the_last(exercise_id):
    total = len(ex.EXERCISES[exercise_id].hints)
    shown = [hint(exercise_id) for _ in range(total + 2)]
    assert [h.level for h in shown] == list(range(1, total + 1)) + [total, total]
    assert [h.text for h in shown[:total]] == list(ex.EXERCISES[exercise_id].hints)
    assert all("last hint" in repr(h) for h in shown[total - 1:])
    assert not any("last hint" in repr(h) for h in shown[:total - 1])
    assert f"hint 1 of {total}" in repr(shown[0])


def test_escalation_is_per_exercise():
    assert hint("slerp").level == 1 and hint("slerp").level == 2
    assert hint("rx").level == 1
    assert hint("slerp").level == 3


def test_an_explicit_level_shows_that_level():
    for _ in range(3):
        assert hint("euler-80", 1).level == 1   # the old hint cells: the same hint each time
    total = len(ex.EXERCISES["euler-80"].hints)
    assert total >= 3
    assert hint("euler-80", 3).level == 3
    assert hint("euler-80", 2).level == 2
    assert hint("euler-80").level == 4 if total >= 4 else 3   # no level goes on from the highest shown
    assert hint("euler-80", np.int64(2)).level == 2
    assert "Level must be" in hint("euler-80", 0).text and "Level must be" in hint("euler-80", True).text


def test_every_exercise_has_graduated_hints():
    for e in ex.EXERCISES.values():
        assert len(e.hints) >= 2, e.id
        assert len(set(e.hints)) == len(e.hints), e.id
