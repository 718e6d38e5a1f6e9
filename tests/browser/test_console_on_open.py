"""Opening a notebook logs no error in the browser console (JupyterLab 4).

:func:`open_signed`, for every lecture notebook (``notebooks/``: the first check of
``test_lectures_in_browser.py``, on the page all its checks then use) and exercise notebook
(``exercises/``: ``test_exercises_in_browser.py``, before the learner runs anything): open it
in a workspace of its own, wait until the kernel is idle and the widget renderer is
registered, scroll through every cell (JupyterLab renders only the cells near the view),
wait a few seconds more. The copy opened is signed for the server, so it opens trusted: what
a learner's own copy is (rotlab.learner_copy signs what it writes, JupyterLab what it saves);
untrusted, JupyterLab would show a saved widget view as its text and hide the error. Fail on any
``console.error`` message or uncaught page error logged since the page started loading.
A committed output that holds a widget view (``application/vnd.jupyter.widget-view+json``)
is shown as its text while the notebook is untrusted, but once trusted it shows "Error
displaying widget: model not found" and logs "widget model not found": its model exists
only once the kernel runs the cell. ``tools/execute_notebooks.py`` saves
each widget output as its text fallback instead; this test also checks that the learner
sees that fallback (the explorer's "run this cell to see it" line) in place of every widget
before running anything.

A learner's notebook is not the committed file: JupyterLab saves it after "run all", with the
live widgets' outputs. ``test_a_run_and_saved_lecture_reopens_clean`` runs notebook 1, saves
it, shuts its kernel down and opens it again in a fresh page: no console error, and the
fallback line in place of every widget (the server saves widget outputs as their text,
``rotlab.learner_copy.pre_save_hook``, as ``make lab`` configures it).

That the widgets render after "run all" is checked by ``test_lectures_in_browser.py`` and
``test_notebooks_in_browser.py``: they count the widgets to expect from the file, counting the
outputs saved as a fallback (``jupyter_page.expected_from_file``).
"""

from __future__ import annotations

import json
import secrets
import shutil
import time

from jupyter_page import ARTIFACTS, NotebookRun, expected_from_file, lecture_notebooks

LECTURES = lecture_notebooks()
SETTLE_S = 3.0   # after the notebook is ready: late errors (widget restore, kernel comm) land

# JupyterLab 4 renders only the cells near the viewport (windowing): a saved widget view
# is rendered, and its error logged, when the learner scrolls to it. Scroll through every
# cell, as a learner reading the notebook does.
_SCROLL_JS = r"""
async () => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  const pause = (ms) => new Promise(r => setTimeout(r, ms));
  for (let i = 0; i < nb.widgets.length; i++) {
    if (nb.scrollToItem) await nb.scrollToItem(i, "start");
    else nb.widgets[i].node.scrollIntoView();
    await pause(40);
  }
  await pause(300);
  return nb.widgets.length;
}
"""

# The text of each output saved in place of a widget, as JupyterLab shows it (scrolled to).
FALLBACKS_JS = r"""
async () => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  const pause = (ms) => new Promise(r => setTimeout(r, ms));
  const shown = [];
  for (let i = 0; i < nb.widgets.length; i++) {
    const cell = nb.widgets[i];
    if (cell.model.type !== "code" || !cell.outputArea) continue;
    const outs = cell.model.outputs ? cell.model.outputs.toJSON() : [];
    for (let j = 0; j < outs.length; j++) {
      const o = outs[j];
      if (!(o.metadata && o.metadata.rotlab_widget)) continue;
      if (nb.scrollToItem) await nb.scrollToItem(i, "center");
      await pause(100);
      const child = cell.outputArea.widgets[j];
      const el = child && child.node.querySelector(".jp-OutputArea-output");
      shown.push({cell: i, mime: el ? el.getAttribute("data-mime-type") : null,
                  text: el ? (el.innerText || "").trim() : null,
                  visible: !!(el && el.getBoundingClientRect().height > 0)});
    }
  }
  return shown;
}
"""


_TRUSTED_JS = r"""
() => {
  // the server marks a signed notebook's code cells trusted (nbformat.sign.NotebookNotary.mark_cells)
  const cells = window.jupyterapp.shell.currentWidget.content.model.cells;
  let code = 0, trusted = 0;
  for (let i = 0; i < cells.length; i++) {
    const c = cells.get(i);
    if (c.type !== "code") continue;
    code += 1;
    if (c.trusted) trusted += 1;
  }
  return code > 0 && trusted === code;
}
"""


def open_signed(page, server, rel: str, path, run=None):
    """Open a copy of ``rel`` signed for the server: trusted, as a learner's own copy is
    (rotlab.learner_copy signs what it writes, JupyterLab what it saves).

    Returns the run and the console errors, as ``{"trusted": [...]}``. Trusted, JupyterLab
    renders every saved output, widget views too, which fail once their models are missing
    (untrusted, it would show only their text: a fresh clone's files hide the error).
    """
    messages = []

    def on_console(msg):
        if msg.type == "error":
            loc = msg.location or {}
            messages.append(f"console.error: {msg.text} ({loc.get('url', '')}:"
                            f"{loc.get('lineNumber', '')})")

    page.on("console", on_console)
    page.on("pageerror", lambda err: messages.append(f"pageerror: {err}"))
    signed = server.root / "signed" / rel
    signed.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(path, signed)
    server.sign(signed)
    url = server.url(f"/lab/workspaces/o{secrets.token_hex(4)}/tree/signed/{rel}")
    run = run or NotebookRun(path.stem, "lab", page, expected_from_file(path))
    run.open(url)
    assert page.evaluate(_TRUSTED_JS), f"{rel}: the signed copy did not open trusted"
    ncells = page.evaluate(_SCROLL_JS)
    assert ncells >= run.expected["cells"], (ncells, run.expected)
    time.sleep(SETTLE_S)
    found = {"trusted": list(messages)}
    server.remember_kernels()
    shots = ARTIFACTS / "on-open"
    shots.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(shots / f"{path.parent.name}-{path.stem}.png"))
    return run, found


def report_console(rel, found) -> str:
    """The console errors of ``found`` (as :func:`open_signed` returns them), in words."""
    return "\n".join(f"{rel} ({how}) logs {len(m)} error(s) in the browser console on open:\n"
                     + "\n".join(m[:5]) for how, m in found.items() if m)


def _listen(page) -> list:
    messages = []

    def on_console(msg):
        if msg.type == "error":
            loc = msg.location or {}
            messages.append(f"console.error: {msg.text} ({loc.get('url', '')}:{loc.get('lineNumber', '')})")

    page.on("console", on_console)
    page.on("pageerror", lambda err: messages.append(f"pageerror: {err}"))
    return messages


def test_a_run_and_saved_lecture_reopens_clean(browser, jupyter_server):
    """issue 28: a learner's saved notebook 1 reopened with 'Error displaying widget: model not found' (twice)."""
    path = LECTURES[0]
    rel = f"reopened/notebooks/{path.name}"
    copy = jupyter_server.root / rel
    copy.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(path, copy)
    expected = expected_from_file(path)
    assert expected["widgets"], f"{path.name} has no widget to reopen"

    # 1. The learner runs everything and saves (as autosave does): the live widgets' outputs are saved.
    jupyter_server.delete_sessions()
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    try:
        page = context.new_page()
        run = NotebookRun(path.stem, "lab", page, expected)
        run.open(jupyter_server.url(f"/lab/workspaces/s{secrets.token_hex(4)}/tree/{rel}"))
        st = run.run_all()
        assert len(st["widgets"]) == expected["widgets"], st["widgets"]
        page.evaluate("async () => { await window.jupyterapp.commands.execute('docmanager:save'); }")
        saved = json.loads(copy.read_text(encoding="utf-8"))
        outs = [o for c in saved["cells"] if c["cell_type"] == "code" for o in c.get("outputs", [])]
        assert sum(1 for o in outs if (o.get("metadata") or {}).get("rotlab_widget")) == expected["widgets"], (
            "the saved file does not hold each widget as its fallback")
        assert not any("application/vnd.jupyter.widget-view+json" in o.get("data", {}) for o in outs), (
            "saved with a widget view: it reopens as 'model not found'")
    finally:
        context.close()
        jupyter_server.delete_sessions()   # the learner closes JupyterLab: the widgets' models are gone

    # 2. The learner reopens it, in a fresh page and workspace: the kernel is new, no model exists.
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    try:
        page = context.new_page()
        messages = _listen(page)
        run = NotebookRun(path.stem, "lab", page, expected)
        run.open(jupyter_server.url(f"/lab/workspaces/r{secrets.token_hex(4)}/tree/{rel}"))
        assert page.evaluate(_TRUSTED_JS), f"{rel}: saved after running, it should reopen trusted"
        page.evaluate(_SCROLL_JS)
        time.sleep(SETTLE_S)
        shown = page.evaluate(FALLBACKS_JS)
        page_text = page.evaluate("() => document.body.innerText")
        shots = ARTIFACTS / "on-open"
        shots.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(shots / f"reopened-{path.stem}.png"))
    finally:
        context.close()
        jupyter_server.remember_kernels()
        jupyter_server.delete_sessions()
    assert not messages, report_console(rel, {"reopened": messages})
    assert "model not found" not in page_text
    assert len(shown) == expected["widgets"], (expected, shown)
    bad = [s for s in shown if not (s["mime"] == "text/plain" and s["visible"]
                                    and "run this cell to see it" in (s["text"] or ""))]
    assert not bad, f"{path.name} reopened: a widget's place does not show its fallback: {json.dumps(bad)}"
