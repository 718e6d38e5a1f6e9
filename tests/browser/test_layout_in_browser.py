"""At the home view the drawn objects fill the canvas and no two labels overlap (issue 16).

For each lecture notebook, run in JupyterLab with its widgets shown
(``test_lectures_in_browser.py::test_home_view_fills_and_labels_apart``, by :func:`check_home`,
before anything on the page moved), every scene at its initial pose and home view reports (``root.rotlabLayout()`` in ``js/src/scene.js``), per
panel, the screen box of what it draws (the vertices of every visible mesh and line) and
the card of every label. Asserted for each panel:

- fill: the objects' box, clipped to the panel, is at least half the panel's smaller side
  (its larger extent, width or height);
- no two label cards overlap (by more than half a pixel each way).

Run: ``.venv/bin/python -m pytest tests/browser/test_layout_in_browser.py``.
"""

from __future__ import annotations

import json
import secrets
import time
from pathlib import Path

import pytest

from jupyter_page import NotebookRun, lecture_notebooks

NOTEBOOKS = lecture_notebooks()

# JupyterLab 4 windows long notebooks: a cell scrolled out of view is detached from the page
# (TESTING-NOTES). So walk the notebook's cells, scroll each one that shows a widget into view,
# wait for its scenes to draw, and read their layout while they are attached.
LAYOUT_JS = r"""async () => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  const pause = (ms) => new Promise(r => setTimeout(r, ms));
  const out = [];
  for (let i = 0; i < nb.widgets.length; i++) {
    const cell = nb.widgets[i];
    if (cell.model.type !== "code" || !cell.model.outputs) continue;
    const outs = cell.model.outputs.toJSON();
    if (!outs.some(o => o.data && o.data["application/vnd.jupyter.widget-view+json"])) continue;
    if (nb.scrollToItem) await nb.scrollToItem(i, "center"); else cell.node.scrollIntoView();
    let scenes = [];
    for (let t = 0; t < 150; t++) {            // up to 30 s for the scenes to draw a frame
      scenes = Array.from(cell.node.querySelectorAll(".rotlab-scene"));
      const drawn = scenes.length > 0 && scenes.every(r => Number(r.getAttribute("data-frames")) > 0);
      if (drawn || (scenes.length === 0 && t >= 25)) break;   // a widget with no scene: 5 s
      await pause(200);
    }
    for (const r of scenes) {
      r.scrollIntoView({block: "center"});
      out.push(r.rotlabLayout ? r.rotlabLayout() : null);
    }
  }
  return out;
}"""


def fill_ratio(panel):
    o, w, h = panel["objects"], panel["width"], panel["height"]
    if not all(map(lambda v: abs(v) < 1e9, o.values())):
        return 0.0
    bw = max(0.0, min(o["right"], w) - max(o["left"], 0.0))
    bh = max(0.0, min(o["bottom"], h) - max(o["top"], 0.0))
    return max(bw, bh) / min(w, h)


def overlaps(panel):
    labels, out = panel["labels"], []
    for i in range(len(labels)):
        for j in range(i):
            a, b = labels[i], labels[j]
            dx = min(a["right"], b["right"]) - max(a["left"], b["left"])
            dy = min(a["bottom"], b["bottom"]) - max(a["top"], b["top"])
            if dx > 0.5 and dy > 0.5:
                out.append((b["text"], a["text"], round(dx, 1), round(dy, 1)))
    return out


def test_checks_can_fail():
    panel = {"width": 400, "height": 300,
             "objects": {"left": 100, "right": 220, "top": 100, "bottom": 200},
             "labels": [{"text": "y", "left": 10, "right": 30, "top": 10, "bottom": 25},
                        {"text": "y'", "left": 20, "right": 40, "top": 15, "bottom": 30},
                        {"text": "z", "left": 40, "right": 60, "top": 15, "bottom": 30}]}
    assert fill_ratio(panel) == pytest.approx(120 / 300)
    assert overlaps(panel) == [("y", "y'", 10, 10)]


def test_basis_shown_fills_and_labels_apart(page, jupyter_server, notebook_root):
    # notebook 5's explorer with the basis r, s, t drawn too (the issue: ten arrows in the
    # middle third, labels piled up)
    import nbformat

    name = f"basis_{secrets.token_hex(3)}.ipynb"
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python",
                                 "name": "python3"}
    nb.cells = [nbformat.v4.new_code_cell("from rotlab import widgets"),
                nbformat.v4.new_code_cell("widgets.axis_angle_explorer(show_basis=True)")]
    nbformat.write(nb, str(notebook_root / "notebooks" / name))
    url = jupyter_server.url(f"/lab/workspaces/l{secrets.token_hex(4)}/tree/notebooks/{name}")
    run = NotebookRun("basis", "lab", page, {"cells": 2, "widgets": 1})
    run.open(url)
    run.run_all()
    jupyter_server.remember_kernels()
    report = check_home(page, jupyter_server, "basis-shown")
    assert {"r", "s", "t"} <= set(report[0]["labels"]), report


def check_home(page, jupyter_server, stem):
    scenes = page.evaluate(LAYOUT_JS)
    assert scenes and all(scenes), f"{stem}: no scene reports its layout"
    report, bad = [], []
    for s, panels in enumerate(scenes):
        for p, panel in enumerate(panels):
            f = fill_ratio(panel)
            clash = overlaps(panel)
            report.append({"scene": s, "panel": p, "fill": round(f, 2),
                           "distance": round(panel["distance"], 2), "fit": panel["fitRadius"],
                           "n": panel["allLabels"],
                           "labels": [lab["text"] for lab in panel["labels"]]})
            if f < 0.5:
                bad.append(f"scene {s} panel {p}: objects fill {f:.2f} of the smaller side")
            if clash:
                bad.append(f"scene {s} panel {p}: labels overlap {clash}")
    out = Path(jupyter_server.log_path).parent / f"layout-{stem}.json"
    out.write_text(json.dumps(report, indent=1))
    for i in range(page.locator(".rotlab-scene").count()):   # the scenes attached now (windowing)
        w = page.locator(".rotlab-scene").nth(i)
        w.scroll_into_view_if_needed()
        w.screenshot(path=str(out.with_name(f"layout-{stem}-{i}.png")))
    assert not bad, f"{stem}:\n" + "\n".join(bad)
    return report


# issue 28: at 320 px the scene's legend covered 55% of the canvas, at 200% zoom with the file browser
# open 70% (of a 128 x 91 px canvas), and lay over the hint text
LEGEND_JS = r"""() => Array.from(document.querySelectorAll(".rotlab-scene")).map(root => {
  const c = root.querySelector("canvas").getBoundingClientRect();
  const hint = root.querySelector(".rs-hint");
  const h = hint ? hint.getBoundingClientRect() : null;
  const cut = (a, b) => Math.max(0, Math.min(a.right, b.right) - Math.max(a.left, b.left))
                        * Math.max(0, Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top));
  let onCanvas = 0, onHint = 0, rows = 0;
  for (const lg of root.querySelectorAll(".rs-legend")) {
    for (const row of lg.children) {
      rows += 1;
      const r = row.getBoundingClientRect();
      onCanvas += cut(r, c);
      if (h) onHint += cut(r, h);
    }
  }
  return {canvas: [Math.round(c.width), Math.round(c.height)], rows,
          covered: c.width * c.height > 0 ? onCanvas / (c.width * c.height) : 1, onHint};
})"""


def legend_problems(scenes, most=0.25):
    """What is wrong with each scene's legend: more than ``most`` of the canvas covered, or over the hint."""
    bad = []
    for i, s in enumerate(scenes):
        if s["rows"] and s["covered"] > most:
            bad.append(f"scene {i} ({s['canvas'][0]}x{s['canvas'][1]} px): the legend covers {s['covered']:.0%}")
        if s["onHint"] > 0.5:
            bad.append(f"scene {i}: the legend lies over the hint text")
    return bad


def test_legend_checks_can_fail():
    assert legend_problems([{"rows": 3, "covered": 0.55, "onHint": 40.0, "canvas": [300, 220]}]) == [
        "scene 0 (300x220 px): the legend covers 55%", "scene 0: the legend lies over the hint text"]
    assert legend_problems([{"rows": 3, "covered": 0.1, "onHint": 0.0, "canvas": [600, 420]}]) == []


@pytest.mark.parametrize("width, zoom, file_browser", [(320, 1, False), (640, 2, True)],
                         ids=["320px", "200%-zoom-file-browser"])
def test_the_legend_covers_at_most_a_quarter_of_the_canvas(browser, jupyter_server, notebook_root,
                                                           width, zoom, file_browser):
    import nbformat

    name = f"legend_{secrets.token_hex(3)}.ipynb"
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python",
                                 "name": "python3"}
    nb.cells = [nbformat.v4.new_code_cell("from rotlab import widgets"),
                nbformat.v4.new_code_cell("widgets.camera_explorer()"),
                nbformat.v4.new_code_cell("widgets.euler_explorer()")]
    nbformat.write(nb, str(notebook_root / "notebooks" / name))
    jupyter_server.delete_sessions()
    # 200% zoom is the page at half the CSS width, drawn at twice the pixels
    context = browser.new_context(viewport={"width": width, "height": 900}, device_scale_factor=zoom)
    try:
        page = context.new_page()
        run = NotebookRun("legend", "lab", page, {"cells": 3, "widgets": 2})
        run.open(jupyter_server.url(f"/lab/workspaces/l{secrets.token_hex(4)}/tree/notebooks/{name}"))
        # the file browser open (at 320 px it would cover the whole notebook) or the left area collapsed
        page.evaluate("(open) => { const s = window.jupyterapp.shell; "
                      "if (open) s.activateById('filebrowser'); else s.collapseLeft(); }", file_browser)
        run.run_all()
        page.wait_for_timeout(1500)
        scenes = page.evaluate(LEGEND_JS)
        shots = Path(jupyter_server.log_path).parent
        page.screenshot(path=str(shots / f"legend-{width}-{zoom}.png"), full_page=True)
    finally:
        context.close()
        jupyter_server.remember_kernels()
        jupyter_server.delete_sessions()
    (shots / f"legend-{width}-{zoom}.json").write_text(json.dumps(scenes, indent=1))
    assert len(scenes) == 2 and any(s["rows"] == 3 for s in scenes), scenes   # a legend to measure
    bad = legend_problems(scenes)
    assert not bad, f"{width} px at {zoom * 100}%:\n" + "\n".join(bad) + f"\n{scenes}"


PRESSED_JS = r"""() => Array.from(document.querySelectorAll(".widget-toggle-buttons button.widget-toggle-button"))
  .map(b => ({text: (b.textContent || "").trim(), pressed: b.getAttribute("aria-pressed"),
              active: b.classList.contains("mod-active")}))"""


def test_axis_toggle_buttons_say_which_is_pressed(page, jupyter_server, notebook_root):
    # issue 28: the x/y/z axis buttons carried no aria-pressed: the chosen axis was not announced
    import nbformat

    name = f"toggles_{secrets.token_hex(3)}.ipynb"
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python",
                                 "name": "python3"}
    nb.cells = [nbformat.v4.new_code_cell("from rotlab import widgets"),
                nbformat.v4.new_code_cell("widgets.rotation_or_reflection_explorer(axis='x')")]
    nbformat.write(nb, str(notebook_root / "notebooks" / name))
    run = NotebookRun("toggles", "lab", page, {"cells": 2, "widgets": 1})
    run.open(jupyter_server.url(f"/lab/workspaces/t{secrets.token_hex(4)}/tree/notebooks/{name}"))
    run.run_all()
    jupyter_server.remember_kernels()
    page.wait_for_timeout(500)
    before = page.evaluate(PRESSED_JS)
    assert [b["text"] for b in before] == ["x", "y", "z"], before
    assert [b["pressed"] for b in before] == ["true", "false", "false"], before
    page.locator(".widget-toggle-buttons button.widget-toggle-button", has_text="y").first.click()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        after = page.evaluate(PRESSED_JS)
        if [b["pressed"] for b in after] == ["false", "true", "false"]:
            break
        page.wait_for_timeout(100)
    assert [b["pressed"] for b in after] == ["false", "true", "false"], after
    assert all((b["pressed"] == "true") == b["active"] for b in after), after
