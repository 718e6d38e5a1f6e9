"""Every lecture notebook in Notebook 7 (``/notebooks/...``), run the way a learner meets it.

For each notebook in ``notebooks/`` (picked up automatically): open it in Notebook 7, run all
cells, wait for the kernel to go idle, assert that no cell shows an error, then move the first
widget's first slider one step with the keyboard and assert that the figure it drives (an
``img`` source, or the pixels of its 3D scene) and its displayed matrix / quaternion text both
change. For notebook 4 the first scene is then checked as in JupyterLab
(``test_scenes_in_browser.check_scenes``: WebGL, slider step, orbit, reset, up axis, grab) and
no request may leave 127.0.0.1. In JupyterLab, every lecture notebook is opened and run once
for all its checks: ``test_lectures_in_browser.py``.

Screenshots land in ``artifacts/browser/<frontend>/`` (git-ignored), the
times from "run all" to all widgets rendered in ``artifacts/browser/timings.json``
and in the terminal summary.

Run only the browser tests: ``.venv/bin/python -m pytest tests/browser`` (or ``-m browser``);
``-m "not browser"`` leaves them out. ``ROTLAB_BROWSER_NOTEBOOKS=DIR`` points
them at other notebooks, ``ROTLAB_CHROMIUM=PATH`` at another Chromium.
"""

from __future__ import annotations

import pytest

from jupyter_page import ARTIFACTS, TIMINGS, NotebookRun, expected_from_file, lecture_notebooks
from test_scenes_in_browser import check_scenes, outside_requests

NOTEBOOKS = lecture_notebooks()
IDS = [p.stem for p in NOTEBOOKS]


def nudge_sliders(run, widgets, targets, keys, shots, key):
    """Move the first slider of each widget in ``targets`` one step with ``keys``; assert that its
    figure and its displayed numbers changed (a screenshot of each widget in ``shots``)."""
    results = []
    for i in targets:
        res = run.nudge_slider(i, keys=keys)
        res["widget"] = i
        res["cell"] = widgets[i]["cell"]
        results.append(res)
        run.widget(i).screenshot(path=str(shots / f"{run.name}-widget{i}.png"))
    run.timings["slider_response_s"] = [r["response_s"] for r in results]
    run.timings["keys"] = sorted({k for r in results for k in r["keys"]})
    bad = [
        r for r in results
        if not (r["figure_changed"] and r["text_changed"] and r["text_has_numbers"])
    ]
    assert not bad, f"{key}: widget(s) did not respond to the keyboard: " + "; ".join(
        f"widget {r['widget']} (cell {r['cell']}, slider {r['slider']!r}, keys {r['keys']}, "
        f"value {r['value'][0]} -> {r['value'][1]}, "
        f"read-out {r['readout'][0]!r} -> {r['readout'][1]!r}): "
        f"figure changed={r['figure_changed']}, text changed={r['text_changed']}, "
        f"text has numbers={r['text_has_numbers']}; text now {r['text_after']!r}"
        for r in bad
    )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook7(page, jupyter_server, path):
    # Notebook 7.6 swallows ArrowLeft/Right/Up/Down in command mode (its
    # heading / cursor shortcuts win over the focused slider handle), while
    # PageUp / PageDown / Home / End reach the slider: try ArrowRight first,
    # then PageUp (noUiSlider's bigger keyboard step). The summary reports
    # which key moved it.
    keys = ("ArrowRight", "PageUp")
    run = NotebookRun(path.stem, "notebook7", page, expected_from_file(path))
    key = f"notebook7/{path.stem}"
    TIMINGS[key] = run.timings
    shots = ARTIFACTS / "notebook7"
    shots.mkdir(parents=True, exist_ok=True)
    try:
        run.open(jupyter_server.url(f"/notebooks/notebooks/{path.name}"))
        st = run.run_all()
        jupyter_server.remember_kernels()
        widgets = st["widgets"]
        assert widgets, f"{key}: no widget rendered (every lecture notebook has one)"
        with_slider = [i for i, w in enumerate(widgets) if w["sliders"]]
        assert with_slider, f"{key}: no widget with a slider: {widgets}"
        nudge_sliders(run, widgets, with_slider[:1], keys, shots, key)
        errors = run.state()["errors"]
        assert not errors, f"{key}: error(s) after moving sliders: {errors}"
        if path.stem.startswith("04"):
            check_scenes(page, run, st, first_only=True, keys=keys)
            assert not outside_requests(page), f"requests outside 127.0.0.1: {outside_requests(page)}"
    finally:
        try:
            if run.last.get("widgets"):
                run.widget(0).scroll_into_view_if_needed(timeout=5000)
            page.screenshot(path=str(shots / f"{path.stem}.png"))
        except Exception:
            pass
