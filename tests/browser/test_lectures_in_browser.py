"""Every lecture notebook, opened once in JupyterLab and run once, for every check of it.

Opening a notebook in a browser and running it is most of a browser test's time (the kernel
starts, every cell runs, every widget and 3D scene renders: 20-60 s each on this machine), and
six files did it for each lecture notebook. Here each notebook is opened and run once (the
module-scoped ``lecture`` fixture: one page of its own, the console, page errors, requests and
the kernel's websocket frames recorded from the first byte), and the checks run on it in this
order, each a test of its own, so that a failure names the check:

0. ``test_opens_trusted_with_no_console_error`` (``test_console_on_open.open_signed``): the
   notebook, signed as a learner's own copy is, opens trusted, and scrolled through before
   anything runs logs no console error and shows each widget's "run this cell" fallback;
1. ``test_opens_clean_and_runs``: no unsaved changes once the kernel is up
   (``assert_opens_clean``), every cell ran without an error, every widget rendered;
2. ``test_home_view_fills_and_labels_apart`` (``test_layout_in_browser.check_home``): at the
   home view, before anything moved, the drawn objects fill each panel and no labels overlap;
3. ``test_the_scenes_share_one_three_js``: one three.js and one scene module on the page,
   every scene drew, unique element ids (issue 28; below);
4. ``test_axe_and_figures`` (``test_a11y_in_browser``): axe-core finds nothing serious or
   critical in rotlab's outputs, and every static figure drawn by the kernel has its
   description as its name;
5. ``test_every_slider_answers_the_keyboard``: each widget's first slider, moved one step
   with the keyboard, changes its figure and its displayed numbers;
6. ``test_scenes`` (``test_scenes_in_browser.check_scenes``): in a 1000 px window with the
   file browser open no explorer is wider than its output area and every angle slider has
   1 px per degree; every scene has WebGL, redraws on a slider step, orbits (same numbers),
   resets, flips its up axis, and turns its object when grabbed;
7. ``test_nothing_outside_and_no_error``: no request left 127.0.0.1, no cell shows an error
   (the page errors are recorded in ``artifacts/browser/timings.json``).

Checks 2 and 3 come before anything moves (the home view; every scene scrolled into view
once); 5 before 6 as in a learner's session (6 reads its "before" from the page as it is).
A check that fails leaves the page as it was for the next ones, which still run.

One three.js per page (check 3). anywidget imports each widget's ``_esm`` afresh (a new
``blob:`` URL per model): a plain bundle evaluated a copy of three.js for every scene on the
page, and three.js said so in the console, "WARNING: Multiple instances of Three.js being
imported." (issue 28: notebooks 1, 4 and 7). The bundle (js/build.mjs) now runs once per page
and every later import returns that module. After scrolling through every cell (JupyterLab
renders only the cells near the view) and bringing every scene into view, it counts

- the three.js instances: three.js sets ``window.__THREE__`` on its first evaluation and warns
  on every other one, so instances = 1 + the number of those warnings;
- the scene modules evaluated (``globalThis`` keys of the bundle; one per bundle) and the
  scenes drawn (a WebGL canvas that drew at least one frame); notebooks 1, 4 and 7
  (:data:`MANY_SCENES`) must show two scenes or more;
- the scene roots' element ids, which must be unique on the page (each copy of the module
  counted its scenes from 1: two scenes were both ``rotlab-scene-1``);
- and, for the record (``artifacts/browser/three-instances.json``): the bytes of widget
  JavaScript (``_esm``) the kernel sent the page and the JS heap after a garbage collection.
"""

from __future__ import annotations

import json
import time
from types import SimpleNamespace

import pytest

from jupyter_page import (ARTIFACTS, TIMINGS, NotebookRun, assert_opens_clean, expected_from_file,
                          lecture_notebooks, wait_for)
from test_a11y_in_browser import axe_violations, check_figures
from test_console_on_open import FALLBACKS_JS, open_signed, report_console
from test_layout_in_browser import check_home
from test_notebooks_in_browser import nudge_sliders
from test_scenes_in_browser import OVERFLOW_JS, SLIDER_PX_JS, check_scenes, outside_requests

NOTEBOOKS = lecture_notebooks()

# the notebooks with more than one 3D scene (the notebooks 1, 4 and 7)
MANY_SCENES = ["01_keyframing", "04_euler_angles", "07_slerp"]
THREE_WARNING = "Multiple instances of Three.js being imported"
RESULTS = ARTIFACTS / "three-instances.json"

_SCROLL_ALL_JS = r"""
async () => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  const pause = (ms) => new Promise(r => setTimeout(r, ms));
  for (let i = 0; i < nb.widgets.length; i++) {
    if (nb.scrollToItem) await nb.scrollToItem(i, "center");
    else nb.widgets[i].node.scrollIntoView();
    await pause(60);
  }
  return nb.widgets.length;
}
"""

_COUNT_JS = r"""
() => {
  const roots = [...document.querySelectorAll(".rotlab-scene")];
  const drawn = roots.filter(r => {
    const c = r.querySelector("canvas");
    return c && (c.getContext("webgl2") || c.getContext("webgl")) && Number(r.getAttribute("data-frames")) > 0;
  });
  const ids = [...document.querySelectorAll(".rotlab-scene [id], .rotlab-scene[id]")].map(e => e.id);
  const dup = ids.filter((id, i) => ids.indexOf(id) !== i);
  return {scenes: roots.length, drawn: drawn.length, revision: window.__THREE__ || null,
          modules: Object.keys(globalThis).filter(k => k.startsWith("__rotlabScene_")).length,
          duplicate_ids: [...new Set(dup)]};
}
"""


def _record(name: str, result: dict) -> None:
    data = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    data[name] = result
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")


def check_one_three(page, run, name, warnings, esm_bytes):
    """One three.js and one scene module on the page, every scene drawn, no element id twice."""
    page.evaluate(_SCROLL_ALL_JS)
    for i in range(len(run.state()["widgets"])):  # each scene into view: it draws
        w = run.widget(i)
        if w.locator(".rotlab-scene").count():
            w.scroll_into_view_if_needed()
            page.wait_for_timeout(300)
    least = 2 if name in MANY_SCENES else 1
    counts = wait_for(lambda: (lambda c: c if c["scenes"] >= least and c["drawn"] == c["scenes"] else None)(
        page.evaluate(_COUNT_JS)), timeout=60.0, interval=0.5) or page.evaluate(_COUNT_JS)
    cdp = page.context.new_cdp_session(page)
    try:
        cdp.send("HeapProfiler.collectGarbage")
        heap = cdp.send("Runtime.getHeapUsage")
    finally:
        cdp.detach()
    result = {**counts, "three_instances": 1 + len(warnings) if counts["revision"] else 0,
              "warnings": len(warnings), "esm_messages": len(esm_bytes), "esm_bytes": sum(esm_bytes),
              "js_heap_used_bytes": heap["usedSize"]}
    _record(name, result)
    page.screenshot(path=str(ARTIFACTS / f"three-{name}.png"))
    print(name, json.dumps(result))

    assert counts["scenes"] >= least, (f"{name}: {counts['scenes']} 3D scene(s) on the page; "
                                       f"it shows {least} or more")
    assert counts["drawn"] == counts["scenes"], f"{name}: not every scene drew: {counts}"
    assert not warnings, f"{name}: {len(warnings)} x '{THREE_WARNING}': {result['three_instances']} three.js on the page"
    assert counts["revision"], f"{name}: three.js never ran (no window.__THREE__)"
    assert counts["modules"] == 1, f"{name}: the scene bundle ran {counts['modules']} times"
    assert not counts["duplicate_ids"], f"{name}: element ids used twice on the page: {counts['duplicate_ids']}"




@pytest.fixture(scope="module", params=NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def lecture(request, browser, jupyter_server):
    """One lecture notebook open in JupyterLab (a workspace of its own), all cells run."""
    path = request.param
    jupyter_server.delete_sessions()
    context = browser.new_context(viewport={"width": 1280, "height": 900}, device_scale_factor=1)
    page = context.new_page()
    seen = SimpleNamespace(page_errors=[], three_warnings=[], esm_bytes=[], requests=[])
    page.on("pageerror", lambda err: seen.page_errors.append(str(err)))
    page.on("console", lambda m: THREE_WARNING in m.text and seen.three_warnings.append(m.text))
    page.on("request", lambda req: seen.requests.append(req.url))
    page.requests = seen.requests     # what outside_requests reads

    def on_ws(ws):
        def frame(payload):
            text = payload if isinstance(payload, str) else payload.decode("utf-8", "replace")
            if '"_esm"' in text:
                seen.esm_bytes.append(len(text.encode("utf-8")))
        ws.on("framereceived", frame)
    page.on("websocket", on_ws)

    run = NotebookRun(path.stem, "lab", page, expected_from_file(path))
    TIMINGS[f"lab/{path.stem}"] = run.timings
    lec = SimpleNamespace(path=path, page=page, run=run, seen=seen, st=None, opened=None, problem=None,
                          console=None, fallbacks=None)
    try:
        # the copy a learner's `make lab` serves is signed (trusted): open it so, scroll through it and
        # record the console errors and what stands in each widget's place before anything runs
        _, lec.console = open_signed(page, jupyter_server, f"notebooks/{path.name}", path, run=run)
        lec.fallbacks = page.evaluate(FALLBACKS_JS)
        try:
            assert_opens_clean(page, path.name)
            lec.opened = True
        except AssertionError as exc:     # reported by test_opens_clean_and_runs; the other checks still run
            lec.opened = exc
        lec.st = run.run_all()
    except Exception as exc:
        lec.problem = exc
    jupyter_server.remember_kernels()
    yield lec
    try:
        shots = ARTIFACTS / "lab"
        shots.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(shots / f"{path.stem}.png"))
    except Exception:
        pass
    try:
        context.close()
    finally:
        jupyter_server.delete_sessions()


def _ran(lec):
    if lec.problem is not None:
        pytest.fail(f"{lec.path.stem}: the notebook did not open and run in JupyterLab: {lec.problem}",
                    pytrace=False)
    return lec


def test_opens_trusted_with_no_console_error(lecture):
    lec = lecture
    if lec.console is None:
        _ran(lec)
    rel = f"notebooks/{lec.path.name}"
    assert not any(lec.console.values()), (
        report_console(rel, lec.console) + "\n(a saved widget view? re-execute with tools/execute_notebooks.py)")
    expected = lec.run.expected["widgets"]
    assert expected, f"{lec.path.name}: the file shows no widget (every lecture notebook has one)"
    shown = lec.fallbacks
    assert len(shown) == expected, (expected, shown)
    bad = [s for s in shown if not (s["mime"] == "text/plain" and s["visible"]
                                    and "run this cell to see it" in (s["text"] or ""))]
    assert not bad, (f"{lec.path.name}: before running, a widget's place does not show its "
                     f"'run this cell' fallback: {json.dumps(bad)}")


def test_opens_clean_and_runs(lecture):
    lec = _ran(lecture)
    if lec.opened is not True:
        raise lec.opened
    widgets = lec.st["widgets"]
    assert widgets, f"{lec.path.stem}: no widget rendered (every lecture notebook has one)"
    assert not lec.st["errors"], f"{lec.path.stem}: error(s) after run all: {lec.st['errors']}"


def test_home_view_fills_and_labels_apart(lecture, jupyter_server):
    lec = _ran(lecture)
    check_home(lec.page, jupyter_server, lec.path.stem)


def test_the_scenes_share_one_three_js(lecture):
    lec = _ran(lecture)
    check_one_three(lec.page, lec.run, lec.path.stem, lec.seen.three_warnings, lec.seen.esm_bytes)


def test_axe_and_figures(lecture):
    lec = _ran(lecture)
    page = lec.page
    # every scene drawn before axe looks (a WebGL canvas that is still blank is fine for
    # axe, but the overlays are written with the first frame)
    wait_for(lambda: page.evaluate("""() => Array.from(document.querySelectorAll('.rotlab-scene'))
        .every(r => Number(r.getAttribute('data-frames')) > 0)"""), timeout=30)
    found = axe_violations(page, "[data-rotlab-widget]")
    assert not found, f"{lec.path.stem}: axe-core, serious/critical:\n" + json.dumps(found, indent=1)
    # the static figures, now drawn by the learner's kernel (trusted outputs)
    check_figures(page, lec.path)


def test_every_slider_answers_the_keyboard(lecture):
    lec = _ran(lecture)
    run, name = lec.run, lec.path.stem
    widgets = lec.st["widgets"]
    with_slider = [i for i, w in enumerate(widgets) if w["sliders"]]
    assert with_slider, f"lab/{name}: no widget with a slider: {widgets}"
    shots = ARTIFACTS / "lab"
    shots.mkdir(parents=True, exist_ok=True)
    nudge_sliders(run, widgets, with_slider, ("ArrowRight",), shots, f"lab/{name}")


def test_scenes(lecture):
    lec = _ran(lecture)
    page, name = lec.page, lec.path.stem
    shots = ARTIFACTS / "scenes"
    shots.mkdir(parents=True, exist_ok=True)
    # a 1000 px wide window with the file browser open: the explorers must fit
    page.set_viewport_size({"width": 1000, "height": 900})
    page.evaluate("() => { window.jupyterapp.shell.activateById('filebrowser'); }")
    time.sleep(1.0)
    wide = [o for o in page.evaluate(OVERFLOW_JS) if o["scroll"] > o["client"] + 2]
    assert not wide, f"{name}: explorer(s) wider than the notebook at 1000 px: {wide}"
    short = [s for s in page.evaluate(SLIDER_PX_JS) if s["px"] < s["range"]]
    assert not short, (f"{name}: angle slider(s) with less than 1 px per degree at 1000 px "
                       f"with the file browser open: {short}")
    check_scenes(page, lec.run, lec.st, shots=shots)


def test_nothing_outside_and_no_error(lecture):
    lec = _ran(lecture)
    bad = outside_requests(lec.page)
    assert not bad, f"{lec.path.stem}: requests outside 127.0.0.1: {bad}"
    errors = lec.run.state()["errors"]
    assert not errors, f"{lec.path.stem}: error(s) after using the widgets and scenes: {errors}"
    # Page errors are recorded (timings.json), not asserted: on a loaded machine JupyterLab's anywidget
    # logs "[anywidget] Failed to initialize model." when a scene's module takes over its 2 s to load,
    # and the scene draws later anyway (seen here at load 9 for notebooks 1 and 4; the site waits longer).
    lec.run.timings["page_errors"] = lec.seen.page_errors
