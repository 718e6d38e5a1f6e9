"""Every learner: the scenes and explorers with the keyboard, at 320 px, and under axe-core.

- each lecture notebook run in JupyterLab with its widgets shown
  (``test_lectures_in_browser.py::test_axe_and_figures``, by :func:`axe_violations`); axe-core (``js/node_modules/axe-core``, a devDependency in ``js/package.json``:
  ``cd js && npm ci``) checks every widget output that rotlab renders (explorers, scenes,
  Play controls); no violation of impact "serious" or "critical" is allowed.
- ``test_keyboard_only``: an explorer driven by keys alone: Tab reaches the canvas, which
  shows a focus ring; the arrows orbit (new pixels, same numbers), + zooms, 0 brings the
  home view back, g then the arrows turn the airplane (the displayed quaternion and the
  kernel's pose change, as for a mouse grab), Esc leaves grab mode; the canvas has an
  accessible name and its polite live description tells the new pose.
- each exercise notebook run as a learner first opens it (every check says "not attempted",
  the hints show; ``test_exercises_in_browser.py::test_exercise_notebook_as_a_learner``, on its
  page before it answers): axe-core on rotlab's feedback and hint boxes (the HTML outputs,
  :data:`ROTLAB_OUTPUTS`) and widgets, no serious or critical violation.
- ``test_200_percent_zoom``: notebook 4 in a 1000 x 900 window at 200% zoom (a 500 x 450
  CSS-pixel viewport at device scale 2), with the file browser closed and then open (250 px
  of the 500: the explorer's output area is then about 130 px, measured here, and the
  explorers take their narrow layout: no prompt column, control rows stacked): every
  control of both explorers inside the output area and the window, clipped by no
  ancestor, and a slider moved by keyboard still turns the scene.
- ``test_figures_have_text_alternatives``: each lecture and exercise notebook opened as a
  learner first opens it (committed outputs, untrusted; all of them in one JupyterLab app, each
  opened as from its file browser): every static figure (an ``img`` in
  an output that is not a widget) has the figure's description as its ``alt``, the one its
  saved ``text/plain`` gives, and Chromium's accessibility tree (over CDP) names
  the image with it; a lecture notebook with figures shows as many as it saved. After
  run-all (trusted outputs from the kernel), ``test_lectures_in_browser.py::test_axe_and_figures``
  checks the alt texts again (:func:`check_figures`).
- ``test_320_px``: explorers (one panel, three panels with a Play control, the Euler
  explorer's menus) in a 320 px wide output area: no part wider than it, the canvas
  resized, the hint wrapped (no word cut), every button, slider and menu inside.

Run: ``.venv/bin/python -m pytest tests/browser/test_a11y_in_browser.py``.
"""

from __future__ import annotations

import json
import re
import secrets
import time
from pathlib import Path

import pytest

from jupyter_page import (JS_HASH, TEXT_JS, NotebookRun, exercise_notebooks, expected_from_file, lecture_notebooks,
                          wait_for)

NOTEBOOKS = lecture_notebooks()
EXERCISES = exercise_notebooks()
AXE = Path(__file__).resolve().parents[2] / "js" / "node_modules" / "axe-core" / "axe.min.js"


SCENE_JS = "(el) => {" + JS_HASH + r"""
  const r = el.querySelector(".rotlab-scene"), c = r.querySelector("canvas");
  const cs = getComputedStyle(c);
  return {frames: Number(r.getAttribute("data-frames")), pix: hash(c.toDataURL()),
          keyGrab: r.getAttribute("data-key-grab") || "",
          mode: (r.querySelector(".rs-mode") || {}).textContent || "",
          hint: (r.querySelector(".rs-hint") || {}).textContent || "",
          label: c.getAttribute("aria-label"), role: c.getAttribute("role"),
          description: (r.querySelector("[aria-live]") || {}).textContent || "",
          focused: document.activeElement === c,
          outline: [cs.outlineStyle, cs.outlineWidth, cs.outlineColor]};
}"""



def _write_notebook(path, sources):
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python",
                                 "name": "python3"}
    nb.cells = [nbformat.v4.new_code_cell(src) for src in sources]
    nbformat.write(nb, str(path))


def _open_and_run(page, server, rel, expected):
    url = server.url(f"/lab/workspaces/a{secrets.token_hex(4)}/tree/{rel}")
    run = NotebookRun(Path(rel).stem, "lab", page, expected)
    run.open(url)
    st = run.run_all()
    server.remember_kernels()
    return run, st


# --------------------------------------------------------------------------- axe-core
AXE_JS = r"""async (sel) => {
  const out = [];
  for (const el of Array.from(document.querySelectorAll(sel))) {
    const r = await axe.run(el, {resultTypes: ["violations"]});
    for (const v of r.violations) {
      if (v.impact !== "serious" && v.impact !== "critical") continue;
      out.push({rule: v.id, impact: v.impact, help: v.help, widget: el.getAttribute("data-rotlab-widget"),
                nodes: v.nodes.slice(0, 4).map(n => [n.target.join(" "), (n.failureSummary || "").slice(0, 240)])});
    }
  }
  return out;
}"""


def axe_violations(page, selector):
    """Serious and critical axe-core violations inside every element matching ``selector``."""
    assert AXE.is_file(), (f"axe-core is missing ({AXE}): run `cd js && npm ci` (it is a "
                           "devDependency of js/package.json)")
    if not page.evaluate("() => !!window.axe"):
        page.add_script_tag(path=str(AXE))
    return page.evaluate(AXE_JS, selector)


ROTLAB_OUTPUTS = "[data-rotlab-widget], .jp-OutputArea-output[data-mime-type='text/html']"


# --------------------------------------------------------------------------- static figures
# bring cell i on screen (JupyterLab detaches cells far out of view), then its figures:
# an img in an output that is not a widget; each is marked for the accessibility query
FIGURES_JS = r"""async (i) => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  await nb.scrollToItem(i, "center");
  await new Promise(r => setTimeout(r, 250));
  const cell = nb.widgets[i];
  return Array.from(cell.node.querySelectorAll(".jp-OutputArea-output img"))
    .filter(img => !img.closest("[data-rotlab-widget], .jupyter-widgets"))
    .map((img, k) => { img.setAttribute("data-fig-check", i + "-" + k);
      return {alt: img.getAttribute("alt"), label: img.getAttribute("aria-label"),
              mime: (img.closest("[data-mime-type]") || {}).dataset?.mimeType || "",
              src: (img.getAttribute("src") || "").slice(0, 22), mark: i + "-" + k}; });
}"""


def _saved_figures(path):
    """(cell index, description) of each figure the committed notebook holds (an image
    output, or rotlab's HTML <img> of one)."""
    nb = json.loads(path.read_text())
    return [(i, "".join(o["data"].get("text/plain", ""))) for i, c in enumerate(nb["cells"])
            for o in c.get("outputs", []) if "image/png" in o.get("data", {})
            or "".join(o.get("data", {}).get("text/html", "")).startswith("<img")]


def _ax_name(cdp, selector):
    """(role, name) of the element ``selector`` in Chromium's accessibility tree."""
    root = cdp.send("DOM.getDocument", {"depth": 0})["root"]["nodeId"]
    nid = cdp.send("DOM.querySelector", {"nodeId": root, "selector": selector})["nodeId"]
    nodes = cdp.send("Accessibility.getPartialAXTree",
                     {"nodeId": nid, "fetchRelatives": False})["nodes"]
    node = next((n for n in nodes if not n.get("ignored")), None)
    return ((node.get("role") or {}).get("value"), (node.get("name") or {}).get("value", "")) \
        if node else (None, "")


def check_figures(page, path):
    want = _saved_figures(path)
    cdp = page.context.new_cdp_session(page)
    figs = []
    try:
        for n, (cell, words) in enumerate(want):
            k = sum(1 for c, _ in want[:n] if c == cell)    # the k-th figure of this cell
            # a cell far down renders its outputs late on a loaded machine (a fresh-clone make test at load 16-20
            # found notebook 5's and 6's last figures not yet there): wait for it, up to a minute
            deadline = time.monotonic() + 60
            while True:
                shown = page.evaluate(FIGURES_JS, cell)
                if len(shown) > k or time.monotonic() > deadline:
                    break
                page.wait_for_timeout(250)
            assert len(shown) > k, f"{path.stem} cell {cell}: figure {k} not shown ({shown})"
            fig = shown[k]
            name = fig["alt"] or fig["label"] or ""
            assert name.strip() and name != "Image", f"{path.stem} cell {cell}: no alt {fig}"
            assert name == words, f"{path.stem} cell {cell}: alt {name[:80]!r} is not {words[:80]!r}"
            assert fig["src"].startswith("data:image/png"), fig
            # Chromium's own accessibility tree (what a screen reader is given, over CDP):
            # an image named with the description
            role, ax_name = _ax_name(cdp, f'[data-fig-check="{fig["mark"]}"]')
            assert role in ("image", "img") and ax_name == words, (
                f"{path.stem} cell {cell}: accessibility tree has {role!r} {ax_name[:60]!r}")
            figs.append(fig)
    finally:
        cdp.detach()
    return figs


FIGURE_NOTEBOOKS = NOTEBOOKS + EXERCISES


@pytest.fixture(scope="module")
def lab(browser, jupyter_server):
    """One JupyterLab page for the figure checks: each notebook is opened in it as from the file browser
    (``docmanager:open``), checked, then its kernel shut down and its tab closed (one start of the app for all
    fourteen, not one each)."""
    jupyter_server.delete_sessions()
    context = browser.new_context(viewport={"width": 1280, "height": 900}, device_scale_factor=1)
    pg = context.new_page()
    pg.goto(jupyter_server.url(f"/lab/workspaces/f{secrets.token_hex(4)}"), wait_until="domcontentloaded",
            timeout=120_000)
    pg.wait_for_function("() => !!window.jupyterapp", timeout=120_000)
    pg.evaluate("async () => { await window.jupyterapp.restored; }")
    yield pg
    try:
        context.close()
    finally:
        jupyter_server.delete_sessions()


@pytest.mark.parametrize("path", FIGURE_NOTEBOOKS,
                         ids=[f"{p.parent.name}-{p.stem}" for p in FIGURE_NOTEBOOKS])
def test_figures_have_text_alternatives(lab, jupyter_server, path):
    rel = f"{path.parent.name}/{path.name}"
    run = NotebookRun(path.stem, "lab", lab, expected_from_file(path))
    try:
        run.open(None, path=rel)
        jupyter_server.remember_kernels()
        figs = check_figures(lab, path)
        if path.parent.name == "notebooks":
            assert figs, f"{path.stem}: a lecture notebook with no static figure shown"
            assert all(f["mime"] == "text/html" for f in figs), figs
    finally:
        lab.evaluate("""async () => { const p = window.jupyterapp.shell.currentWidget;
                        if (p && p.sessionContext) { await p.sessionContext.shutdown(); p.dispose(); } }""")


# --------------------------------------------------------------------------- keyboard only
_KEY_NOTEBOOK = [
    "import json\nfrom rotlab import widgets\nw = widgets.quaternion_explorer()",
    "w",
    'print(json.dumps({"q": w.q.array.tolist()}))',
]


def test_keyboard_only(page, jupyter_server, notebook_root):
    name = f"keys_{secrets.token_hex(3)}.ipynb"
    _write_notebook(notebook_root / "notebooks" / name, _KEY_NOTEBOOK)
    run, st = _open_and_run(page, jupyter_server, f"notebooks/{name}", {"cells": 3, "widgets": 1})
    w = run.widget(0)
    w.scroll_into_view_if_needed()
    scene = lambda: w.evaluate(SCENE_JS)  # noqa: E731
    text = lambda: w.evaluate(TEXT_JS)  # noqa: E731
    s0 = wait_for(lambda: (lambda s: s if s["frames"] > 0 else None)(scene()))
    assert s0, "the scene drew nothing"
    assert s0["role"] == "application" and "3D view" in (s0["label"] or ""), s0
    for key in ("arrow keys", "+ / −", "0: reset", "press g"):
        assert key in s0["hint"], f"the hint does not name {key!r}: {s0['hint']!r}"

    # Tab reaches the canvas: it is the focus stop just before the scene's "reset view"
    w.locator(".rotlab-scene .rs-reset").first.focus()
    page.keyboard.press("Shift+Tab")
    s1 = wait_for(lambda: (lambda s: s if s["focused"] else None)(scene()), timeout=5)
    assert s1, "Shift+Tab from the scene's reset button does not reach its canvas"
    style_, width, _ = s1["outline"]
    assert style_ != "none" and float(width.rstrip("px")) >= 2, f"no focus ring: {s1['outline']}"
    home = s1["pix"]
    numbers = text()

    # orbit: other pixels, the same numbers
    for _ in range(3):
        page.keyboard.press("ArrowLeft")
    s2 = wait_for(lambda: (lambda s: s if s["pix"] != home else None)(scene()))
    assert s2, "ArrowLeft on the focused scene did not turn the view"
    page.keyboard.press("ArrowUp")
    time.sleep(0.5)
    assert text() == numbers, "orbiting with the keys changed the displayed numbers"
    # zoom, then back home
    before = scene()["pix"]
    page.keyboard.press("+")
    assert wait_for(lambda: scene()["pix"] != before), "+ did not zoom"
    page.keyboard.press("0")
    assert wait_for(lambda: scene()["pix"] == home), "0 did not bring the home view back"

    # grab with the keys: g, then arrows turn the airplane; the numbers follow
    page.keyboard.press("g")
    g = wait_for(lambda: (lambda s: s if s["keyGrab"] else None)(scene()), timeout=5)
    assert g and "airplane" in g["mode"], f"g did not start a keyboard grab: {scene()}"
    q_before = re.search(r"\(w, x, y, z\) = \([^)]*\)", numbers)
    for _ in range(4):
        page.keyboard.press("ArrowRight")
    page.keyboard.press("ArrowUp")
    changed = wait_for(lambda: text() != numbers, timeout=20)
    assert changed, "turning the airplane with the keys changed no number"
    q_after = re.search(r"\(w, x, y, z\) = \([^)]*\)", text())
    assert q_before and q_after and q_after.group(0) != q_before.group(0), (q_before, q_after)
    # the kernel holds the new pose: the same quaternion as the page shows
    page.evaluate(r"""() => { const nb = window.jupyterapp.shell.currentWidget.content;
        nb.activeCellIndex = 2; window.jupyterapp.commands.execute("notebook:run-cell"); }""")
    out = wait_for(lambda: page.evaluate(r"""() => {
        const nb = window.jupyterapp.shell.currentWidget.content;
        return nb.widgets[2].model.outputs.toJSON().filter(o => o.output_type === "stream")
          .map(o => [].concat(o.text).join("")).join(""); }""").strip(), timeout=30)
    q = json.loads(out)["q"]
    assert abs(abs(q[0]) - 1) > 1e-3, f"the kernel's quaternion did not turn: {q}"
    # the description (read out politely) tells the new pose
    desc = wait_for(lambda: (lambda s: s["description"] if "turned" in s["description"] else None)(
        scene()), timeout=5)
    assert desc and re.search(r"airplane turned \d+° about \(", desc), scene()["description"]
    # Esc leaves grab mode: the arrows orbit again, the numbers stay
    page.keyboard.press("Escape")
    assert wait_for(lambda: scene()["keyGrab"] == "", timeout=5), "Esc did not leave grab mode"
    held = text()
    page.keyboard.press("ArrowLeft")
    time.sleep(0.6)
    assert text() == held, "after Esc the arrows still turned the airplane"
    errors = run.state()["errors"]
    assert not errors, errors


# --------------------------------------------------------------------------- 320 px
_NARROW_NOTEBOOK = [
    "from rotlab import widgets",
    "widgets.quaternion_explorer()",
    "widgets.interpolation_explorer()",
    "widgets.euler_explorer()",
]

NARROW_JS = r"""(width) => Array.from(document.querySelectorAll("[data-rotlab-widget]")).map(el => {
  el.style.width = width + "px"; el.style.maxWidth = width + "px"; el.style.flex = "0 0 " + width + "px";
  return el.getAttribute("data-rotlab-widget");
})"""

# what sticks out: every control (and the scene's parts) must lie inside the output area,
# and no text box may clip its text
FIT_JS = r"""(el) => {
  const box = el.getBoundingClientRect();
  const bad = [];
  const sel = ["button", ".widget-slider", ".widget-dropdown select", ".widget-toggle-buttons",
               ".rotlab-scene canvas", ".rotlab-scene .rs-hint", ".rotlab-scene",
               ".widget-html", ".widget-readout"].join(", ");
  for (const e of el.querySelectorAll(sel)) {
    const r = e.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue;
    const what = (e.className && String(e.className).slice(0, 40)) || e.tagName;
    if (r.left < box.left - 1 || r.right > box.right + 1)
      bad.push({what, text: (e.textContent || "").slice(0, 30), left: r.left - box.left, right: r.right - box.left});
  }
  for (const e of [el, ...el.querySelectorAll("*")]) {
    if (e.closest(".rs-sr")) continue;     // the screen-reader text: hidden on purpose
    const cs = getComputedStyle(e);
    if (e.scrollWidth > e.clientWidth + 2 && cs.overflowX !== "visible" && e.clientWidth > 0)
      bad.push({what: "clipped " + String(e.className).slice(0, 60), scroll: e.scrollWidth,
                client: e.clientWidth, text: (e.textContent || "").slice(0, 40)});
  }
  const scene = el.querySelector(".rotlab-scene");
  return {bad, width: box.width, canvas: scene ? Number(scene.getAttribute("data-width")) : null};
}"""


# every control of a widget: on the screen (inside the window, not cut by an ancestor that
# clips, such as the notebook panel when the file browser takes the room)
VISIBLE_JS = r"""(el) => {
  const bad = [];
  const sel = ["button", ".widget-slider .noUi-handle", ".widget-slider .widget-label",
               ".widget-readout", ".widget-dropdown select", ".widget-toggle-button",
               ".rotlab-scene canvas", ".rotlab-scene .rs-hint"].join(", ");
  for (const e of el.querySelectorAll(sel)) {
    const r = e.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue;
    const what = ((e.className && String(e.className).slice(0, 30)) || e.tagName) + " "
      + (e.textContent || "").trim().slice(0, 20);
    if (r.left < -1 || r.right > innerWidth + 1) bad.push({what, left: r.left, right: r.right,
                                                           window: innerWidth});
    for (let a = e.parentElement; a && a !== document.body; a = a.parentElement) {
      const cs = getComputedStyle(a);
      if (cs.overflowX === "visible" && cs.overflowY === "visible") continue;
      const q = a.getBoundingClientRect();
      if (r.left < q.left - 1 || r.right > q.right + 1) {
        bad.push({what, clippedBy: String(a.className).slice(0, 50), left: r.left, right: r.right,
                  boxLeft: q.left, boxRight: q.right});
        break;
      }
    }
  }
  return bad;
}"""

AREA_JS = r"""() => {
  const q = (s) => { const e = document.querySelector(s); return e ? e.getBoundingClientRect().width : null; };
  return {window: innerWidth, fileBrowser: q("#jp-left-stack"), notebook: q(".jp-Notebook"),
          widget: q("[data-rotlab-widget]")};
}"""


def test_200_percent_zoom(browser, jupyter_server):
    path = next(p for p in NOTEBOOKS if p.stem.startswith("04"))
    jupyter_server.delete_sessions()
    context = browser.new_context(viewport={"width": 500, "height": 450}, device_scale_factor=2)
    try:
        pg = context.new_page()
        run, st = _open_and_run(pg, jupyter_server, f"notebooks/{path.name}",
                                expected_from_file(path))
        n = len(st["widgets"])
        assert n >= 2
        for browser_open in (False, True):
            if browser_open:
                pg.evaluate("() => { window.jupyterapp.shell.expandLeft('filebrowser'); }")
            else:
                pg.evaluate("() => { window.jupyterapp.shell.collapseLeft(); }")
            time.sleep(1.5)
            area = pg.evaluate(AREA_JS)
            where = "file browser open" if browser_open else "file browser closed"
            if browser_open:
                assert area["fileBrowser"] and area["fileBrowser"] > 100, area
            for i in range(n):
                w = run.widget(i)
                w.scroll_into_view_if_needed()
                time.sleep(0.3)
                fit = w.evaluate(FIT_JS)
                assert not fit["bad"], (f"{path.stem} widget {i} at 200% zoom, {where} "
                                        f"({fit['width']:.0f} px output area): "
                                        + json.dumps(fit["bad"], indent=1))
                hidden = w.evaluate(VISIBLE_JS)
                assert not hidden, (f"{path.stem} widget {i} at 200% zoom, {where} ({area}): "
                                    "not on the screen: " + json.dumps(hidden, indent=1))
                w.screenshot(path=str(Path(jupyter_server.log_path).parent
                                      / f"zoom200-{'fb' if browser_open else 'nofb'}-{i}.png"))
        # file browser open: a slider moved by keyboard still turns the scene
        for i in range(n):
            w = run.widget(i)
            if not w.locator(".rotlab-scene canvas").count() or not w.locator(
                    ".widget-slider .noUi-handle").count():
                continue
            w.scroll_into_view_if_needed()
            before = w.evaluate(SCENE_JS)["pix"]
            w.locator(".widget-slider .noUi-handle").first.focus()
            for _ in range(5):
                pg.keyboard.press("ArrowRight")
            moved = wait_for(lambda: w.evaluate(SCENE_JS)["pix"] != before, timeout=20)
            assert moved, f"{path.stem} widget {i}: a slider moved by keyboard left the scene as it was"
    finally:
        context.close()
        jupyter_server.delete_sessions()


def test_320_px(page, jupyter_server, notebook_root):
    name = f"narrow_{secrets.token_hex(3)}.ipynb"
    _write_notebook(notebook_root / "notebooks" / name, _NARROW_NOTEBOOK)
    run, st = _open_and_run(page, jupyter_server, f"notebooks/{name}", {"cells": 4, "widgets": 3})
    assert page.evaluate(NARROW_JS, 320) == ["0", "1", "2"]
    time.sleep(1.0)
    report = []
    for i in range(3):
        w = run.widget(i)
        w.scroll_into_view_if_needed()
        fit = wait_for(lambda: (lambda f: f if f["canvas"] and f["canvas"] <= 318 else None)(
            w.evaluate(FIT_JS)), timeout=10) or w.evaluate(FIT_JS)
        assert fit["canvas"] and fit["canvas"] <= 318, f"widget {i}: the canvas kept {fit['canvas']} px"
        assert not fit["bad"], f"widget {i} at 320 px: " + json.dumps(fit["bad"], indent=1)
        report.append(fit)
        w.screenshot(path=str(Path(jupyter_server.log_path).parent / f"narrow-{i}.png"))
    found = axe_violations(page, "[data-rotlab-widget]")
    assert not found, "axe-core at 320 px:\n" + json.dumps(found, indent=1)
