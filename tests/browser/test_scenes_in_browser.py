"""The 3D scenes (rotlab.scene, three.js) of every lecture notebook, in JupyterLab.

:func:`check_scenes`, run by ``test_lectures_in_browser.py::test_scenes`` on each lecture
notebook (opened and run once there for all its checks), for every widget that holds a
scene (``.rotlab-scene``, carrying ``data-frames``, the number of frames drawn):

- the scene has a WebGL context;
- a slider step (keyboard) draws a new frame whose pixels differ;
- a mouse drag on an empty part of the view orbits: new frames, other pixels, and the
  displayed numbers (the object's pose) stay as they were; "reset view" brings the home
  view back (the same pixels), the "z up"/"y up" button turns the view and back;
- where an object can be grabbed (``data-grabbable``), a drag starting on it (a point
  where the scene's ``rotlabPick`` says a press would grab it) turns it: the displayed
  quaternion (or matrix) changes;
- and (:func:`outside_requests`) the page asked for nothing outside 127.0.0.1.

There the window is 1000 px wide with the file browser open, and no explorer may be wider
than its output area (:data:`OVERFLOW_JS`); every angle slider (a range of 90 or more) gives
at least 1 px of track per degree (:data:`SLIDER_PX_JS`), for 1-degree steps by mouse.
``test_notebooks_in_browser.py::test_notebook7`` does the same for the first scene of
notebook 4 in Notebook 7. Screenshots of every scene land in ``artifacts/browser/scenes/``.

``test_drag_a_keyframe_in_the_slerp_explorer`` drags a keyframe ghost of the slerp
explorer (a notebook of its own, written into the server's copy) and checks, in the
kernel, that the key turned by the arcball rotation of that drag and that the paths on the
sphere moved, and on the page that the readouts and the sphere panel's pixels followed.
"""

from __future__ import annotations

import re
import secrets
import time
from pathlib import Path
from urllib.parse import urlparse

import pytest

from jupyter_page import ARTIFACTS, JS_HASH, TEXT_JS, NotebookRun, expected_from_file, lecture_notebooks, wait_for

NOTEBOOKS = lecture_notebooks()
IDS = [p.stem for p in NOTEBOOKS]


SCENES_JS = "(el) => {" + JS_HASH + r"""
  return Array.from(el.querySelectorAll(".rotlab-scene")).map((r) => {
    const c = r.querySelector("canvas");
    const gl = c ? (c.getContext("webgl2") || c.getContext("webgl")) : null;
    const b = c.getBoundingClientRect();
    return {frames: Number(r.getAttribute("data-frames")), webgl: !!gl,
            renderer: gl ? String(gl.getParameter(gl.RENDERER)) : "",
            grabbable: Number(r.getAttribute("data-grabbable") || 0),
            panels: Number(r.getAttribute("data-panels") || 1),
            x: b.left, y: b.top, w: b.width, h: b.height, pix: hash(c.toDataURL())};
  });
}"""

# the displayed numbers of a widget (its HTML displays), without the slider read-outs


def _scenes(run, i):
    return run.widget(i).evaluate(SCENES_JS)


def _text(run, i):
    return run.widget(i).evaluate(TEXT_JS)


def _drag(page, x0, y0, dx, dy, steps=8):
    page.mouse.move(x0, y0)
    page.mouse.down()
    for k in range(1, steps + 1):
        page.mouse.move(x0 + dx * k / steps, y0 + dy * k / steps)
        time.sleep(0.05)
    page.mouse.up()


HIT_JS = r"""([x, y]) => { const el = document.elementFromPoint(x, y);
  return !!el && el.tagName === "CANVAS" && !!el.closest(".rotlab-scene"); }"""


def _on_canvas(page, x, y):
    """Is the point (viewport pixels) on a scene's canvas, not under a toolbar?"""
    return page.evaluate(HIT_JS, [x, y])


# where a press would grab something: a grid over each panel, with the id it would grab, kept
# only where a press 2 px away in any direction grabs the same (a thin sliver of a body seen
# edge-on is not a spot to press: a fraction of a pixel decides it). Coordinates are not rounded.
PICKS_JS = r"""(el, step) => {
  const r = el.querySelector(".rotlab-scene");
  const c = r.querySelector("canvas").getBoundingClientRect();
  const out = [];
  for (let y = c.top + step / 2; y < c.bottom; y += step)
    for (let x = c.left + step / 2; x < c.right; x += step) {
      const id = r.rotlabPick(x, y);
      if (id && [[-2, -2], [2, -2], [-2, 2], [2, 2]].every(([dx, dy]) => r.rotlabPick(x + dx, y + dy) === id))
        out.push([x, y, id]);
    }
  return out;
}"""


def _grab_spot(page, run, i, want=None, step=6):
    """A point (viewport pixels, on the canvas) where a press grabs ``want`` (or anything):
    of the points of the grid where it does, the one with the most such neighbours."""
    hits = [(x, y) for x, y, oid in run.widget(i).evaluate(PICKS_JS, step)
            if want is None or oid == want]
    hits = [p for p in hits if _on_canvas(page, *p)]
    if not hits:
        return None
    return max(hits, key=lambda p: sum(abs(p[0] - q[0]) <= 2 * step and abs(p[1] - q[1])
                                       <= 2 * step for q in hits))


def _quaternion_line(text):
    m = re.search(r"\(w, x, y, z\) = \([^)]*\)", text)
    return m.group(0) if m else None


def _open_and_run(page, server, path, frontend):
    rel = f"notebooks/{path.name}"
    if frontend == "lab":
        url = server.url(f"/lab/workspaces/s{secrets.token_hex(4)}/tree/{rel}")
    else:
        url = server.url(f"/notebooks/{rel}")
    run = NotebookRun(path.stem, frontend, page, expected_from_file(path))
    run.open(url)
    st = run.run_all()
    server.remember_kernels()
    return run, st


def check_scenes(page, run, st, *, first_only=False, shots: Path | None = None,
                  keys=("ArrowRight",)):
    def scenes_drawn():
        return [i for i in range(len(st["widgets"])) if run.widget(i).locator(".rotlab-scene").count()]

    # On a loaded machine the widget views attach their scenes after run_all returns (seen in two make test
    # runs for notebook 6, which passed alone): wait for them, up to a minute.
    with_scene = wait_for(scenes_drawn, timeout=60.0, interval=0.5)
    assert with_scene, f"{run.name}: no 3D scene (every lecture notebook has one)"
    report = []
    for i in with_scene[:1] if first_only else with_scene:
        w = run.widget(i)
        w.scroll_into_view_if_needed()
        sc = wait_for(lambda: [s for s in _scenes(run, i) if s["frames"] > 0] and _scenes(run, i))
        assert sc and all(s["webgl"] for s in sc), f"{run.name} widget {i}: no WebGL: {sc}"
        s0 = sc[0]
        res = {"widget": i, "renderer": s0["renderer"], "grabbable": s0["grabbable"]}

        # 1. a slider step draws a new frame with other pixels
        if st["widgets"][i]["sliders"]:
            nudge = run.nudge_slider(i, keys=keys)
            after = wait_for(lambda: (lambda s: s if s["frames"] > s0["frames"]
                                   and s["pix"] != s0["pix"] else None)(_scenes(run, i)[0]))
            assert after, (f"{run.name} widget {i}: a slider step drew no new frame "
                           f"(frames {s0['frames']} -> {_scenes(run, i)[0]['frames']}): {nudge}")
            res["slider_s"] = nudge["response_s"]
        time.sleep(0.3)

        # 2. a drag on an empty corner orbits: new frames, new pixels, same numbers
        w.locator(".rotlab-scene canvas").first.scroll_into_view_if_needed()
        time.sleep(0.3)
        s1 = _scenes(run, i)[0]
        text1 = _text(run, i)
        pw = s1["w"] / s1["panels"]
        spots = [(s1["x"] + fx * pw, s1["y"] + fy * s1["h"])
                 for fx, fy in ((0.1, 0.5), (0.1, 0.3), (0.1, 0.7), (0.9, 0.5))]
        spots = [p for p in spots if _on_canvas(page, *p)]
        assert spots, f"{run.name} widget {i}: the scene is covered (no point on its canvas)"
        _drag(page, *spots[0], 90, 40)
        s2 = wait_for(lambda: (lambda s: s if s["frames"] > s1["frames"] and s["pix"] != s1["pix"]
                            else None)(_scenes(run, i)[0]))
        assert s2, f"{run.name} widget {i}: dragging the view drew nothing new"
        time.sleep(0.5)
        assert _text(run, i) == text1, (f"{run.name} widget {i}: orbiting the view changed "
                                        "the displayed numbers (it must not move the object)")
        res["orbit_frames"] = s2["frames"] - s1["frames"]
        # the reset-view button brings the home view back: the same picture as before
        w.locator(".rotlab-scene .rs-reset").first.click()
        back = wait_for(lambda: (lambda s: s if s["frames"] > s2["frames"] else None)(
            _scenes(run, i)[0]))
        assert back and back["pix"] == s1["pix"], (
            f"{run.name} widget {i}: reset view did not bring back the home view")
        # z up <-> y up: another view, and back
        up = w.locator(".rotlab-scene .rs-up").first
        up.click()
        flipped = wait_for(lambda: (lambda s: s if s["frames"] > back["frames"]
                                 and s["pix"] != back["pix"] else None)(_scenes(run, i)[0]))
        assert flipped, f"{run.name} widget {i}: the up-axis button changed nothing"
        up.click()
        wait_for(lambda: _scenes(run, i)[0]["pix"] == s1["pix"])

        # 3. grabbing the object turns it: the displayed quaternion (or matrix) changes
        if s1["grabbable"]:
            time.sleep(0.3)
            s3 = _scenes(run, i)[0]
            before = _text(run, i)
            spot = _grab_spot(page, run, i)
            assert spot, (f"{run.name} widget {i}: {s3['grabbable']} grabbable object(s), "
                          "but no point of the canvas grabs one")
            _drag(page, *spot, 70, 25)
            changed = wait_for(lambda: _text(run, i) != before, timeout=20)
            after = _text(run, i)
            assert changed, f"{run.name} widget {i}: grabbing the object changed no number"
            q0, q1 = _quaternion_line(before), _quaternion_line(after)
            if q0 is not None:
                assert q1 is not None and q1 != q0, (
                    f"{run.name} widget {i}: the displayed quaternion did not follow the "
                    f"drag: {q0!r} -> {q1!r}")
            res["grab"] = [q0, q1]
        if shots is not None:
            w.screenshot(path=str(shots / f"{run.name}-widget{i}.png"))
        report.append(res)
    return report


def outside_requests(page):
    bad = []
    for url in page.requests:
        u = urlparse(url)
        if u.scheme in ("data", "blob", "about"):
            continue
        if u.hostname != "127.0.0.1":
            bad.append(url)
    return bad


# how far each explorer (or a box inside it that scrolls or clips) is wider than it shows
OVERFLOW_JS = r"""() => Array.from(document.querySelectorAll("[data-rotlab-widget]"))
  .filter(el => el.querySelector(".rotlab-scene"))
  .map(el => {
    const boxes = [el, ...Array.from(el.querySelectorAll("*"))
      .filter(e => getComputedStyle(e).overflowX !== "visible" && !e.closest(".rs-sr"))];
    const worst = boxes.reduce((a, e) => (e.scrollWidth - e.clientWidth > a.scroll - a.client
      ? {scroll: e.scrollWidth, client: e.clientWidth, box: String(e.className).slice(0, 50)} : a),
      {scroll: 0, client: 0, box: ""});
    return {widget: el.getAttribute("data-rotlab-widget"), ...worst};
  })"""


# the drawn track of every slider with a range of 90 or more (degrees) in an explorer
SLIDER_PX_JS = r"""() => Array.from(document.querySelectorAll("[data-rotlab-widget]"))
  .filter(el => el.querySelector(".rotlab-scene"))
  .flatMap(el => Array.from(el.querySelectorAll(".widget-slider")).map(s => {
    const h = s.querySelector(".noUi-handle"), t = s.querySelector(".noUi-target");
    const label = s.querySelector(".widget-label");
    return {widget: el.getAttribute("data-rotlab-widget"),
            slider: label ? label.textContent.trim() : "",
            range: Number(h.getAttribute("aria-valuemax")) - Number(h.getAttribute("aria-valuemin")),
            px: t.getBoundingClientRect().width};
  }))
  .filter(s => s.range >= 90)"""


# --------------------------------------------------------------------------- grab a keyframe
_GRAB_NOTEBOOK = [
    "import json\nfrom rotlab import widgets\nw = widgets.slerp_explorer(t=0.35)",
    "w",
    # what the kernel holds now: the keys, the ghosts' ids, the view, a path on the sphere
    'print(json.dumps({"q1": w.q1.array.tolist(), "q2": w.q2.array.tolist(),\n'
    '    "ids": {g: w.handles[g].ids[0] for g in w.grab_targets},\n'
    '    "view": w.scene.view, "up": w.scene.up, "panels": len(w.scene.panels),\n'
    '    "path": w.scene.state[w.handles["paths"][0].ids[0]]["pts"],\n'
    '    "keys_text": w.displays["keys"].value}))',
]

_CELL_OUTPUT_JS = r"""(i) => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  const outs = nb.widgets[i].model.outputs.toJSON();
  return outs.filter(o => o.output_type === "stream").map(o => [].concat(o.text).join("")).join("");
}"""

_RUN_CELL_JS = r"""(i) => { const nb = window.jupyterapp.shell.currentWidget.content;
  nb.activeCellIndex = i; window.jupyterapp.commands.execute("notebook:run-cell"); }"""


def _write_notebook(path, sources):
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python",
                                 "name": "python3"}
    nb.cells = [nbformat.v4.new_code_cell(src) for src in sources]
    nbformat.write(nb, str(path))


def _kernel_state(page, run, cell=2, old=None, timeout=30):
    import json

    def read():
        text = page.evaluate(_CELL_OUTPUT_JS, cell).strip()
        return text if text and text != old else None
    text = wait_for(read, timeout=timeout)
    assert text, f"{run.name}: cell {cell} printed nothing new"
    return text, json.loads(text)


def _arcball(view, up, rect, panels, start, end):
    """The rotation scene.js reports for a drag from ``start`` to ``end`` (viewport pixels)
    in panel 0 from the home view: the arcball of the ball around the origin's image."""
    import numpy as np

    elev, azim = np.radians(view)
    ce, se, ca, sa = np.cos(elev), np.sin(elev), np.cos(azim), np.sin(azim)
    if up == "y":
        back, upw = np.array([ce * sa, se, ce * ca]), np.array([0.0, 1, 0])
    else:
        back, upw = np.array([ce * ca, ce * sa, se]), np.array([0.0, 0, 1])
    right = np.cross(upw, back)
    right /= np.linalg.norm(right)
    upc = np.cross(back, right)
    x0, y0, w, h = rect
    pw = w / panels
    cx, cy, rad = x0 + pw / 2, y0 + h / 2, 0.42 * min(pw, h)

    def ball(p):
        x, y = (p[0] - cx) / rad, -(p[1] - cy) / rad
        d2 = x * x + y * y
        z = np.sqrt(1 - d2) if d2 <= 0.5 else 0.5 / np.sqrt(d2)
        v = np.array([x, y, z]) / np.linalg.norm([x, y, z])
        return v[0] * right + v[1] * upc + v[2] * back

    v0, v1 = ball(start), ball(end)
    q = np.concatenate([[1.0 + v0 @ v1], np.cross(v0, v1)])
    return q / np.linalg.norm(q)


def _qmul(a, b):
    import numpy as np

    w1, v1, w2, v2 = a[0], np.asarray(a[1:]), b[0], np.asarray(b[1:])
    return np.concatenate([[w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1 + np.cross(v1, v2)])


@pytest.mark.parametrize("target", ["ghost1", "ghost2"])
def test_drag_a_keyframe_in_the_slerp_explorer(page, jupyter_server, notebook_root, target):
    import numpy as np

    path = notebook_root / "notebooks" / f"zz_grab_{target}.ipynb"
    _write_notebook(path, _GRAB_NOTEBOOK)
    shots = ARTIFACTS / "scenes"
    shots.mkdir(parents=True, exist_ok=True)
    page.set_viewport_size({"width": 1000, "height": 900})
    run, st = _open_and_run(page, jupyter_server, path, "lab")
    text0, k0 = _kernel_state(page, run)
    key, other = ("q1", "q2") if target == "ghost1" else ("q2", "q1")
    w = run.widget(0)
    w.scroll_into_view_if_needed()
    sc = wait_for(lambda: [s for s in _scenes(run, 0) if s["frames"] > 0])
    assert sc and sc[0]["grabbable"] == 2, f"two ghosts to grab: {sc}"
    time.sleep(0.5)
    s0 = _scenes(run, 0)[0]
    rect = (s0["x"], s0["y"], s0["w"], s0["h"])
    pw = s0["w"] / s0["panels"]
    sphere = {"x": s0["x"] + pw + 2, "y": s0["y"] + 24, "width": pw - 4, "height": s0["h"] - 48}
    sphere0 = page.screenshot(clip=sphere)
    page_text0 = _text(run, 0)
    w.screenshot(path=str(shots / f"slerp-grab-{target}-before.png"))

    spot = _grab_spot(page, run, 0, want=k0["ids"][target], step=4)
    assert spot, f"no point of the view grabs {target}"
    end = (spot[0] + 60, spot[1] + 20)
    assert _on_canvas(page, *end)
    page.mouse.move(*spot)
    page.mouse.down()
    for k in range(1, 11):
        page.mouse.move(spot[0] + (end[0] - spot[0]) * k / 10,
                        spot[1] + (end[1] - spot[1]) * k / 10)
        time.sleep(0.05)
    time.sleep(0.8)                                  # still held: the ghost shows brighter
    w.screenshot(path=str(shots / f"slerp-grab-{target}-during.png"))
    page.mouse.up()
    changed = wait_for(lambda: _text(run, 0) != page_text0, timeout=20)
    assert changed, f"dragging {target} changed no number on the page"
    time.sleep(1.0)                                  # the last drag step, and its frame
    w.screenshot(path=str(shots / f"slerp-grab-{target}-after.png"))

    page.evaluate(_RUN_CELL_JS, 2)
    _, k1 = _kernel_state(page, run, old=text0)
    # the grabbed key turned by the rotation of the drag (world frame, on the left); the
    # other key stayed where it was
    dq = _arcball(k0["view"], k0["up"], rect, k0["panels"], spot, end)
    want = _qmul(dq, np.array(k0[key]))
    got = np.array(k1[key])
    turned = np.degrees(2 * np.arccos(min(1.0, abs(dq[0]))))
    assert turned > 10, f"the drag turned by only {turned:.1f} degrees"
    assert np.allclose(got, want, atol=0.01), (
        f"{key} after the drag: {got}, expected dq * {key} = {want} (dq = {dq})")
    assert np.allclose(k1[other], k0[other])
    # the paths on the sphere moved: in the kernel's sent state and on the screen
    assert not np.allclose(k1["path"], k0["path"], atol=1e-3)
    assert page.screenshot(clip=sphere) != sphere0, "the sphere panel did not change"
    # the readouts show the new keys
    assert k1["keys_text"] != k0["keys_text"]
    fmt = "(" + ", ".join(f"{round(v, 3) + 0.0: .3f}" for v in got) + ")"   # format_vector
    assert fmt in _text(run, 0), f"the page does not show {key} = {fmt}"
    errors = run.state()["errors"]
    assert not errors, f"error(s) after the drag: {errors}"
    assert not outside_requests(page), f"requests outside 127.0.0.1: {outside_requests(page)}"
