"""Drive one notebook in JupyterLab 4 or Notebook 7 through Playwright.

Both frontends expose ``window.jupyterapp`` (the server runs with
``expose_app_in_browser``) and share JupyterLab's notebook widgets, so one
set of page-side probes works for both:

- the notebook is ready when its cells are attached, the kernel is idle and
  the ipywidgets renderer is registered with the notebook's rendermime
  (before that, a widget comes out as its text repr);
- "run all" is the ``notebook:run-all-cells`` command;
- a *widget* is a top-level ``application/vnd.jupyter.widget-view+json``
  output; it has *rendered* when it has children and, if it has a slider, a
  figure (an ``img`` with a source, or a 3D scene that has drawn a frame);
- its *figure* is the set of ``img`` sources inside it and the pixels of its
  3D scenes (``.rotlab-scene`` canvases), its *text* the text
  of its HTML / Label / Textarea / Output contents with the slider read-outs
  left out (they change with the slider by construction).
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

WIDGET_MIME = "application/vnd.jupyter.widget-view+json"

#: The text of a widget's HTML parts (an explorer's readouts), joined by lines.
TEXT_JS = r"""(el) => Array.from(el.querySelectorAll(".widget-html-content"))
  .map(n => n.innerText || n.textContent || "").join("\n")"""


def wait_for(pred, timeout=20.0, interval=0.1):
    """``pred()``'s first truthy value within ``timeout`` seconds, else its value at the end."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        out = pred()
        if out:
            return out
        time.sleep(interval)
    return pred()
REPO = Path(__file__).resolve().parents[2]
ARTIFACTS = REPO / "artifacts" / "browser"
TIMINGS: dict[str, dict] = {}  # "<frontend>/<notebook>" -> times, for the summary


def notebooks_dir() -> Path:
    """The notebooks under test: ``notebooks/``, or ``$ROTLAB_BROWSER_NOTEBOOKS``."""
    return Path(os.environ.get("ROTLAB_BROWSER_NOTEBOOKS", REPO / "notebooks")).resolve()


def lecture_notebooks() -> list[Path]:
    return sorted(notebooks_dir().glob("*.ipynb"))


def exercises_dir() -> Path:
    """The learner's exercise notebooks: ``exercises/``, or ``$ROTLAB_BROWSER_EXERCISES``."""
    return Path(os.environ.get("ROTLAB_BROWSER_EXERCISES", REPO / "exercises")).resolve()


def exercise_notebooks() -> list[Path]:
    return sorted(exercises_dir().glob("*.ipynb"))

_STATE_JS = r"""
(mime) => {
  const app = window.jupyterapp;
  if (!app) return {ready: false, why: "window.jupyterapp is missing"};
  const panel = app.shell.currentWidget;
  if (!panel || !panel.content || !panel.sessionContext || !panel.content.widgets)
    return {ready: false, why: "no notebook panel is current"};
  const nb = panel.content;
  const kernel = panel.sessionContext.session && panel.sessionContext.session.kernel;
  // A widget view's output node carries no data-mime-type: find it from the
  // cell model (output j of a cell is child j of its output area).
  const top = [];
  nb.widgets.forEach((cell) => {
    if (cell.model.type !== "code" || !cell.outputArea) return;
    const outs = cell.model.outputs ? cell.model.outputs.toJSON() : [];
    outs.forEach((o, j) => {
      if (!(o.data && o.data[mime])) return;
      const child = cell.outputArea.widgets[j];
      const el = child && (child.node.querySelector(".jp-OutputArea-output") || child.node);
      if (el) top.push(el);
    });
  });
  const sel = ".jupyter-widgets";
  const widgets = top.map((el, i) => {
    el.setAttribute("data-rotlab-widget", String(i));
    const imgs = Array.from(el.querySelectorAll("img")).filter(im => im.src);
    const scenes = Array.from(el.querySelectorAll(".rotlab-scene canvas"));
    return {
      children: el.querySelectorAll(".jupyter-widgets").length,
      // a 3D scene counts as a figure once it has drawn a frame
      scenes: scenes.filter(c => Number(c.closest(".rotlab-scene").getAttribute("data-frames")) > 0).length,
      // rendered without the widget renderer: its text/plain repr instead
      repr: el.getAttribute("data-mime-type") === "text/plain"
          ? (el.textContent || "").slice(0, 120) : null,
      sliders: el.querySelectorAll(".widget-slider .noUi-handle").length,
      imgs: imgs.length,
      cell: Array.from(nb.node.querySelectorAll(".jp-Cell")).indexOf(el.closest(".jp-Cell")),
    };
  });
  const errors = [];
  const reprs = [];
  nb.widgets.forEach((cell, i) => {
    if (cell.model.type !== "code") return;
    const tags = (cell.model.getMetadata && cell.model.getMetadata("tags")) || [];
    const outs = cell.model.outputs ? cell.model.outputs.toJSON() : [];
    for (const o of outs) {
      if (o.output_type === "error" && !tags.includes("raises-exception"))
        errors.push({cell: i, ename: o.ename, evalue: String(o.evalue).slice(0, 300)});
    }
  });
  // Errors that happen inside a widget (an Output widget's traceback, a view
  // that failed to render) are not in the cell model: look at the page.
  widgets.forEach(w => { if (w.repr) reprs.push({cell: w.cell, text: w.repr}); });
  nb.node.querySelectorAll(".jp-OutputArea-output").forEach(el => {
    const t = el.textContent || "";
    const cell = Array.from(nb.node.querySelectorAll(".jp-Cell")).indexOf(el.closest(".jp-Cell"));
    if (t.includes("Error displaying widget") || t.includes("Failed to load model class"))
      errors.push({cell, ename: "WidgetRenderError", evalue: t.slice(0, 300)});
    else if (el.closest(sel) && t.includes("Traceback (most recent call last)"))
      errors.push({cell, ename: "ErrorInsideWidget", evalue: t.slice(0, 300)});
  });
  const prompts = Array.from(nb.node.querySelectorAll(".jp-CodeCell .jp-InputPrompt"))
      .map(p => p.textContent || "");
  return {
    ready: true,
    path: panel.context ? panel.context.path : null,
    ncells: nb.widgets.length,
    kernel: kernel ? kernel.status : "none",
    widgetRenderer: nb.rendermime.mimeTypes.includes(mime),
    pending: prompts.filter(t => t.includes("*")).length,
    executed: prompts.filter(t => /\[\d+\]/.test(t)).length,
    widgets, errors, reprs,
    dialog: !!document.querySelector(".jp-Dialog"),
  };
}
"""

_SNAPSHOT_JS = r"""
(el) => {
  const hash = (s) => {  // FNV-1a over the whole string: images differ anywhere
    let h = 0x811c9dc5;
    for (let i = 0; i < s.length; i++) { h ^= s.charCodeAt(i); h = Math.imul(h, 0x01000193); }
    return (h >>> 0).toString(16) + ":" + s.length;
  };
  const imgs = Array.from(el.querySelectorAll("img")).filter(im => im.src).map(im => hash(im.src));
  // a 3D scene's picture: its canvas pixels (the renderer keeps its drawing buffer)
  el.querySelectorAll(".rotlab-scene canvas").forEach(c => imgs.push(hash(c.toDataURL())));
  const parts = [];
  const textSel = [
    ".widget-html-content", ".widget-htmlmath-content", ".widget-label:not(.widget-readout)",
    ".jp-OutputArea-output[data-mime-type^='application/vnd.jupyter.std']",
    ".jp-OutputArea-output[data-mime-type='text/plain']",
    ".jp-OutputArea-output[data-mime-type='text/html']",
    ".jp-OutputArea-output[data-mime-type='text/markdown']",
    ".jp-OutputArea-output[data-mime-type='text/latex']",
  ].join(", ");
  el.querySelectorAll(textSel).forEach(n => {
    if (n.closest(".widget-slider, .widget-readout")) return;
    if (n.parentElement && n.parentElement.closest(textSel)) return;  // counted once
    parts.push((n.innerText || n.textContent || "").trim());
  });
  el.querySelectorAll("textarea").forEach(t => parts.push(t.value));
  const handle = el.querySelector(".widget-slider .noUi-handle");
  const slider = handle ? handle.closest(".widget-slider") : null;
  const label = slider ? slider.querySelector(".widget-label") : null;
  const readout = slider ? slider.querySelector(".widget-readout") : null;
  return {
    imgs,
    text: parts.filter(Boolean).join("\n"),
    slider: label ? (label.innerText || label.textContent || "").trim() : "",
    readout: readout ? (readout.innerText || readout.textContent || "").trim() : "",
    now: handle ? handle.getAttribute("aria-valuenow") : null,
    max: handle ? handle.getAttribute("aria-valuemax") : null,
  };
}
"""


#: Output metadata of a widget output saved as its text fallback (tools/execute_notebooks.py).
WIDGET_MARK = "rotlab_widget"


def expected_from_file(path: Path) -> dict:
    """What the committed notebook says: number of cells and of widget outputs.

    A widget output is saved as its text fallback, marked ``metadata.rotlab_widget``
    (tools/execute_notebooks.py saves no widget view); a widget view counts too.
    """
    nb = json.loads(path.read_text())
    widgets = sum(
        1
        for c in nb["cells"]
        if c["cell_type"] == "code"
        for o in c.get("outputs", [])
        if WIDGET_MIME in o.get("data", {}) or (o.get("metadata") or {}).get(WIDGET_MARK)
    )
    return {"cells": len(nb["cells"]), "widgets": widgets}


class NotebookError(AssertionError):
    pass


@dataclass
class NotebookRun:
    name: str
    frontend: str
    page: object
    expected: dict
    timings: dict = field(default_factory=dict)
    last: dict = field(default_factory=dict)

    # ---------------------------------------------------------------- probes
    def state(self) -> dict:
        self.last = self.page.evaluate(_STATE_JS, WIDGET_MIME)
        return self.last

    def _poll(self, pred, timeout: float, what: str, interval=0.1):
        t0 = time.monotonic()
        while True:
            st = self.state()
            if st.get("dialog"):
                self._accept_dialog()
            if pred(st):
                return time.monotonic() - t0
            if time.monotonic() - t0 > timeout:
                raise NotebookError(
                    f"{self.frontend}/{self.name}: timed out after {timeout:.0f} s waiting for "
                    f"{what}; last state: {json.dumps(_short(st))}"
                )
            time.sleep(interval)

    def _accept_dialog(self):
        # e.g. "Select Kernel" when a notebook's kernelspec is unknown.
        btn = self.page.locator(".jp-Dialog .jp-mod-accept")
        if btn.count():
            btn.first.click()

    # ---------------------------------------------------------------- steps
    def open(self, url: str, timeout=120.0, settle=1.0, path: str | None = None):
        """Load ``url`` (a JupyterLab or Notebook 7 address of the notebook); with ``url`` None, open ``path``
        (relative to the server's root) in the JupyterLab app already on the page, as its file browser does."""
        t0 = time.monotonic()
        if url is not None:
            self.page.goto(url, wait_until="domcontentloaded", timeout=timeout * 1000)
        else:
            self.page.evaluate("p => { window.jupyterapp.commands.execute('docmanager:open', {path: p}); }", path)
        self._poll(
            lambda st: st.get("ready")
            and (path is None or st["path"] == path)
            and st["ncells"] >= self.expected["cells"]
            and st["kernel"] == "idle"
            and st["widgetRenderer"],
            timeout,
            "the notebook to open with an idle kernel and the widget renderer registered",
        )
        # The renderer is registered; give the widget manager a moment to
        # finish attaching to the kernel's comm channel.
        time.sleep(settle)
        self.timings["open_s"] = round(time.monotonic() - t0, 2)

    def run_all(self, timeout=240.0):
        t0 = time.monotonic()
        self.page.evaluate("window.jupyterapp.commands.execute('notebook:run-all-cells')")
        want = max(1, self.expected["widgets"])

        def rendered(st):
            ws = st["widgets"]
            return len(ws) >= want and all(
                w["children"] > 0 and (w["sliders"] == 0 or w["imgs"] > 0 or w["scenes"] > 0)
                for w in ws
            )

        def done(st):
            return st["kernel"] == "idle" and st["pending"] == 0 and st["executed"] > 0

        rendered_at = done_at = None
        stable = 0
        while True:
            st = self.state()
            now = time.monotonic() - t0
            if st.get("dialog"):
                self._accept_dialog()
            if rendered_at is None and rendered(st):
                rendered_at = now
            if done(st):
                stable += 1
                if stable >= 3 and done_at is None:
                    done_at = now
            else:
                stable = 0
            if st["errors"]:
                break  # run-all stops at an error; report it below
            if done_at is not None and (rendered_at is not None or now - done_at > 10):
                break
            if now > timeout:
                break
            time.sleep(0.1)
        self.timings.update(
            widgets=len(st["widgets"]),
            widgets_rendered_s=None if rendered_at is None else round(rendered_at, 2),
            run_all_done_s=None if done_at is None else round(done_at, 2),
        )
        if st["errors"]:
            raise NotebookError(
                f"{self.frontend}/{self.name}: cell error(s) after run-all: "
                + "; ".join(f"cell {e['cell']}: {e['ename']}: {e['evalue']}" for e in st["errors"])
            )
        if done_at is None:
            raise NotebookError(
                f"{self.frontend}/{self.name}: run-all did not finish within {timeout:.0f} s "
                f"(kernel {st['kernel']}, {st['pending']} cells pending)"
            )
        if st["reprs"]:
            raise NotebookError(
                f"{self.frontend}/{self.name}: widget(s) shown as their text repr, not "
                f"rendered (widget manager not attached?): {st['reprs']}"
            )
        if rendered_at is None:
            raise NotebookError(
                f"{self.frontend}/{self.name}: widgets not all rendered "
                f"(the notebook file has {self.expected['widgets']} widget output(s); "
                f"the page shows {json.dumps(st['widgets'])}; a widget with a slider "
                "must show a figure)"
            )
        return st

    def widget(self, i: int):
        return self.page.locator(f'[data-rotlab-widget="{i}"]')

    def snapshot(self, i: int) -> dict:
        return self.widget(i).evaluate(_SNAPSHOT_JS)

    def nudge_slider(self, i: int, keys=("ArrowRight",), timeout=45.0) -> dict:
        """Step the widget's first slider with the keyboard; wait for figure and text to change.

        ``keys`` are tried in order until the slider's value moves (a key the
        page swallows leaves it where it was); at its maximum the opposite
        key is used (ArrowLeft, PageDown).
        """
        w = self.widget(i)
        w.scroll_into_view_if_needed()
        before = self.snapshot(i)
        at_max = before["now"] is not None and before["now"] == before["max"]
        opposite = {"ArrowRight": "ArrowLeft", "PageUp": "PageDown", "ArrowUp": "ArrowDown"}
        handle = w.locator(".widget-slider .noUi-handle").first
        tried = []
        t0 = time.monotonic()
        for key in keys:
            key = opposite.get(key, key) if at_max else key
            tried.append(key)
            handle.focus()
            t0 = time.monotonic()
            self.page.keyboard.press(key)
            moved = False
            while time.monotonic() - t0 < 1.5:
                now = handle.get_attribute("aria-valuenow")
                if now != before["now"]:
                    moved = True
                    break
                time.sleep(0.05)
            if moved:
                break
        after = before
        while time.monotonic() - t0 < timeout:
            after = self.snapshot(i)
            if after["imgs"] and after["imgs"] != before["imgs"] and after["text"] != before["text"]:
                # let a redraw in two steps (clear, then draw) settle
                time.sleep(0.3)
                after = self.snapshot(i)
                if after["imgs"] and after["imgs"] != before["imgs"]:
                    break
            time.sleep(0.1)
        elapsed = time.monotonic() - t0
        return {
            "slider": before["slider"],
            "keys": tried,
            "key": tried[-1],
            "value": [before["now"], after["now"]],
            "readout": [before["readout"], after["readout"]],
            "figure_changed": bool(after["imgs"]) and after["imgs"] != before["imgs"],
            "text_changed": after["text"] != before["text"],
            "text_has_numbers": any(ch.isdigit() for ch in after["text"]),
            "response_s": round(elapsed, 2),
            "text_before": before["text"][-400:],
            "text_after": after["text"][-400:],
        }


def _short(st: dict) -> dict:
    out = {k: v for k, v in st.items() if k not in ("widgets",)}
    if "widgets" in st:
        out["widgets"] = st["widgets"][:10]
    return out


# --------------------------------------------------------------------------- cells
#
# Driving single cells as a learner does: type into a cell's CodeMirror editor
# with the keyboard, run it with Shift+Enter / Ctrl+Enter, read what its
# outputs show on the page (the rendered DOM, not the notebook model).

# Wait for what JupyterLab writes into the model once the kernel is up (kernelspec from
# kernel.spec, language_info from kernel.info), then read the unsaved-changes flag.
DIRTY_JS = """async () => {
  const p = window.jupyterapp.shell.currentWidget;
  const kernel = p.sessionContext.session && p.sessionContext.session.kernel;
  if (kernel) { await kernel.info; await kernel.spec; }
  return {dirty: p.context.model.dirty, tab: p.title.className};
}"""


def assert_opens_clean(page, name: str):
    """The notebook open in JupyterLab shows no unsaved changes once its kernel is up.

    JupyterLab rewrites ``metadata.kernelspec`` and ``language_info`` from the kernel
    it starts, so committed metadata that differs marks the notebook modified at once
    (``tests/test_notebook_files.py`` guards the files).
    """
    page.evaluate(DIRTY_JS)
    time.sleep(1.0)  # the metadata updates land just after those promises resolve
    st = page.evaluate(DIRTY_JS)
    assert not st["dirty"], (
        f"{name} shows unsaved changes right after opening (tab classes: {st['tab']!r}); "
        "compare the file's metadata with what JupyterLab writes (kernelspec, language_info)"
    )

_CELLS_JS = r"""
() => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  return nb.widgets.map((cell, i) => {
    const meta = (cell.model.getMetadata && cell.model.getMetadata("nbgrader")) || {};
    const code = cell.model.type === "code";
    const prompt = cell.node.querySelector(".jp-InputPrompt");
    const outs = code && cell.outputArea
      ? Array.from(cell.outputArea.node.querySelectorAll(".jp-OutputArea-output")) : [];
    return {
      index: i,
      type: cell.model.type,
      grade_id: meta.grade_id || null,
      grade: !!meta.grade,
      source: cell.model.sharedModel.getSource(),
      count: code ? cell.model.executionCount : null,
      running: !!(prompt && (prompt.textContent || "").includes("*")),
      outputs: outs.map(el => ({
        mime: el.getAttribute("data-mime-type"),
        text: el.innerText || el.textContent || "",
      })),
    };
  });
}
"""

# The first block of a cell's HTML output (a Feedback or Hint box) as the page
# draws it (scrolled on screen): its visible text, its first and second lines (header, message), and
# the computed colours that tell the verdict apart.
_BOX_JS = r"""
async (i) => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  const cell = nb.widgets[i];
  const out = cell.outputArea && cell.outputArea.node.querySelector(
      ".jp-OutputArea-output[data-mime-type='text/html']");
  if (!out) return null;
  // Off-screen cells are skipped by content-visibility (JupyterLab's default windowing):
  // their innerText is empty until they are laid out. Bring the box on screen first.
  out.scrollIntoView({block: "center"});
  await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  const box = out.firstElementChild;
  if (!box) return {text: out.innerText, html: out.innerHTML};
  const head = box.querySelector("span, strong, b");
  const cs = getComputedStyle(box);
  const r = box.getBoundingClientRect();
  return {
    text: box.innerText,
    html: box.innerHTML,
    className: box.className,
    status: box.getAttribute("data-status"),
    borderColor: cs.borderLeftColor,
    headColor: head ? getComputedStyle(head).color : null,
    headBackground: head ? getComputedStyle(head).backgroundColor : null,
    headText: head ? head.innerText : null,
    width: r.width, scrollWidth: box.scrollWidth, clientWidth: box.clientWidth,
    outWidth: out.getBoundingClientRect().width,
    mathjax: box.querySelectorAll("mjx-container, .MathJax").length,
  };
}
"""


class LearnerCells:
    """One open notebook's cells, driven with the keyboard (the notebook must be current)."""

    def __init__(self, page):
        self.page = page

    def cells(self) -> list[dict]:
        return self.page.evaluate(_CELLS_JS)

    def index(self, grade_id: str) -> int:
        for c in self.cells():
            if c["grade_id"] == grade_id:
                return c["index"]
        raise AssertionError(f"no cell with nbgrader grade_id {grade_id!r} on the page")

    def cell(self, i: int):
        return self.page.locator(".jp-Notebook .jp-Cell").nth(i)

    def box(self, i: int) -> dict | None:
        return self.page.evaluate(_BOX_JS, i)

    def type_source(self, i: int, text: str, keyed=None) -> str:
        """Replace cell ``i``'s source by ``text``, typed key by key into its editor.

        CodeMirror indents a new line by itself; a learner then fixes the
        indentation. Here each new line's automatic indentation is selected
        (Shift+Home) and typed over, so the cell ends up holding ``text``
        exactly. ``keyed``: the numbers of the lines typed key by key (default:
        all); each other line goes in as one text input, as a paste puts it
        (typed, a line costs the machine about 20 ms of CPU a character here:
        notebook 3's 361-character answer, 8.7 s). Returns what the cell's model
        then holds.
        """
        cell = self.cell(i)
        cell.scroll_into_view_if_needed()
        cell.locator(".cm-content").click()
        kb = self.page.keyboard
        kb.press("Control+a")
        lines = text.split("\n")
        for n, line in enumerate(lines):
            if n:
                kb.press("Enter")
                kb.press("Shift+Home")
                if not line:
                    kb.type(" ")
                    kb.press("Backspace")
                    continue
            if not line:
                kb.press("Delete")
            elif keyed is None or n in keyed:
                kb.type(line)
            else:
                kb.insert_text(line)
        return self.cells()[i]["source"]

    def wait_executed(self, indices, before: dict, timeout=60.0) -> float:
        """Wait until each cell in ``indices`` has a new execution count and none runs."""
        t0 = time.monotonic()
        while True:
            cs = self.cells()
            done = all(
                cs[i]["count"] is not None and cs[i]["count"] != before.get(i) and not cs[i]["running"]
                for i in indices
            )
            if done:
                return time.monotonic() - t0
            if time.monotonic() - t0 > timeout:
                raise NotebookError(
                    f"cells {list(indices)} did not finish running within {timeout:.0f} s: "
                    + json.dumps([{k: cs[i][k] for k in ("index", "count", "running")} for i in indices])
                )
            time.sleep(0.05)

    def counts(self) -> dict:
        return {c["index"]: c["count"] for c in self.cells()}


#: A JS snippet defining ``hash(s)`` (FNV-1a and the length): the browser tests compare canvases' pixels by it.
JS_HASH = r"""
  const hash = (s) => {
    let h = 0x811c9dc5;
    for (let i = 0; i < s.length; i++) { h ^= s.charCodeAt(i); h = Math.imul(h, 0x01000193); }
    return (h >>> 0).toString(16) + ":" + s.length;
  };
"""
