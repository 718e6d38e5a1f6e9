"""One three.js per page: every 3D scene of a notebook shares it, and every scene still draws.

anywidget imports each widget's ``_esm`` afresh (a new ``blob:`` URL per model): a plain
bundle evaluated a copy of three.js for every scene on the page, and three.js said so in the
console, "WARNING: Multiple instances of Three.js being imported." (issue 28: notebooks 1, 4
and 7). The bundle (js/build.mjs) now runs once per page and every later import returns
that module.

For the notebooks with more than one scene: open the notebook in JupyterLab, run all, scroll
through every cell (JupyterLab renders only the cells near the view), bring every scene into
view, then count

- the three.js instances: three.js sets ``window.__THREE__`` on its first evaluation and warns
  on every other one, so instances = 1 + the number of those warnings;
- the scene modules evaluated (``globalThis`` keys of the bundle; one per bundle) and the
  scenes drawn (a WebGL canvas that drew at least one frame);
- the scene roots' element ids, which must be unique on the page (each copy of the module
  counted its scenes from 1: two scenes were both ``rotlab-scene-1``);
- and, for the record (``artifacts/browser/three-instances.json``): the bytes of widget
  JavaScript (``_esm``) the kernel sent the page and the JS heap after a garbage collection.
"""

from __future__ import annotations

import json
import secrets

import pytest

from jupyter_page import ARTIFACTS, NotebookRun, expected_from_file, lecture_notebooks, wait_for

BY_NAME = {p.stem: p for p in lecture_notebooks()}
# the notebooks with more than one 3D scene (the notebooks 1, 4 and 7)
MANY_SCENES = ["01_keyframing", "04_euler_angles", "07_slerp"]
WARNING = "Multiple instances of Three.js being imported"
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


@pytest.mark.parametrize("name", MANY_SCENES)
def test_the_scenes_of_a_notebook_share_one_three_js(page, jupyter_server, name):
    path = BY_NAME[name]
    warnings, esm_bytes = [], []
    page.on("console", lambda m: WARNING in m.text and warnings.append(m.text))

    def on_ws(ws):
        def frame(payload):
            text = payload if isinstance(payload, str) else payload.decode("utf-8", "replace")
            if '"_esm"' in text:
                esm_bytes.append(len(text.encode("utf-8")))
        ws.on("framereceived", frame)
    page.on("websocket", on_ws)

    run = NotebookRun(name, "lab", page, expected_from_file(path))
    run.open(jupyter_server.url(f"/lab/workspaces/t{secrets.token_hex(4)}/tree/notebooks/{path.name}"))
    run.run_all()
    jupyter_server.remember_kernels()
    page.evaluate(_SCROLL_ALL_JS)
    for i in range(len(run.state()["widgets"])):  # each scene into view: it draws
        w = run.widget(i)
        if w.locator(".rotlab-scene").count():
            w.scroll_into_view_if_needed()
            page.wait_for_timeout(300)
    counts = wait_for(lambda: (lambda c: c if c["scenes"] >= 2 and c["drawn"] == c["scenes"] else None)(
        page.evaluate(_COUNT_JS)), timeout=60.0, interval=0.5) or page.evaluate(_COUNT_JS)
    cdp = page.context.new_cdp_session(page)
    cdp.send("HeapProfiler.collectGarbage")
    heap = cdp.send("Runtime.getHeapUsage")
    result = {**counts, "three_instances": 1 + len(warnings) if counts["revision"] else 0,
              "warnings": len(warnings), "esm_messages": len(esm_bytes), "esm_bytes": sum(esm_bytes),
              "js_heap_used_bytes": heap["usedSize"]}
    _record(name, result)
    page.screenshot(path=str(ARTIFACTS / f"three-{name}.png"))
    print(name, json.dumps(result))

    assert counts["scenes"] >= 2, f"{name}: {counts['scenes']} 3D scene(s) on the page; the test needs two or more"
    assert counts["drawn"] == counts["scenes"], f"{name}: not every scene drew: {counts}"
    assert not warnings, f"{name}: {len(warnings)} x '{WARNING}': {result['three_instances']} three.js on the page"
    assert counts["revision"], f"{name}: three.js never ran (no window.__THREE__)"
    assert counts["modules"] == 1, f"{name}: the scene bundle ran {counts['modules']} times"
    assert not counts["duplicate_ids"], f"{name}: element ids used twice on the page: {counts['duplicate_ids']}"
