"""How fast do the explorers of ``rotlab.widgets`` answer in a real browser?

For every explorer (and the two widgets of notebooks 1 and 2), once with the 3D scene
(``renderer="three"``, the default) and once with ``renderer="matplotlib"``, this script
opens one notebook in JupyterLab in headless Chromium (SwiftShader WebGL, as in
``tests/browser``), focuses the widget's first slider and presses ArrowRight again and
again. It measures, in the page, the time from the key press (a ``keydown`` listener in the
capture phase) to the next drawn picture: the scene's ``data-frames`` attribute changing
(a MutationObserver), or for matplotlib the new image's ``load`` event. The whole round
trip is in it: slider -> kernel -> rotlab -> poses (or a PNG) -> browser -> drawn.

It also measures frames per second while orbiting a scene, twice: with Playwright's mouse
(drags across the view in many small steps), and with the button pressed and one pointer
move per animation frame dispatched in the page. Beside each: pointer moves per second and
the page's animation frames per second in the same time. The scene draws at most one
frame per animation frame (it counts frames in which it drew twice) and one per pointer
move, so with Playwright's mouse it draws at the rate Playwright delivers moves (24 to
58 per second here, measured), and at the display's rate when a move comes every frame. And
"draw ms", the median time the scene's own ``render`` call took (``data-draw-ms``).

Goal: key-to-frame median <= 45 ms for every explorer's scene; orbiting at the display's
rate (60 fps). Run from the repository root (one browser run at a time on a shared
machine)::

    .venv/bin/python benchmarks/bench_widgets.py [--repeat 25] [--only euler]

Chromium: ``/usr/bin/chromium`` (or ``$ROTLAB_CHROMIUM``); needs the test extra
(Playwright, JupyterLab).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))

from conftest import CHROMIUM, CHROMIUM_ARGS, JupyterServer  # noqa: E402
from jupyter_page import NotebookRun  # noqa: E402

CASES = [
    ("basic_rotation_explorer", "widgets.basic_rotation_explorer(renderer={r!r})"),
    ("euler_explorer", "widgets.euler_explorer(renderer={r!r})"),
    ("camera_explorer", "widgets.camera_explorer(renderer={r!r})"),
    ("axis_angle_explorer", "widgets.axis_angle_explorer(renderer={r!r})"),
    ("quaternion_explorer", "widgets.quaternion_explorer(renderer={r!r})"),
    ("slerp_explorer", "widgets.slerp_explorer(t=0.2, renderer={r!r})"),
    ("interpolation_explorer", "widgets.interpolation_explorer(t=0.2, renderer={r!r})"),
    ("keyframe_player", "widgets.keyframe_player(np.eye(3), rotlab.rz(150, degrees=True), "
                        "renderer={r!r})"),
    ("rotation_or_reflection_explorer",
     "widgets.rotation_or_reflection_explorer(renderer={r!r})"),
]
RENDERERS = ("three", "matplotlib")

_ARM_JS = r"""
(el) => {
  window.__t0 = null; window.__t1 = null;
  document.addEventListener("keydown", () => {
    if (window.__t0 === null) window.__t0 = performance.now();
  }, {capture: true, once: true});
  const root = el.querySelector(".rotlab-scene");
  if (root) {
    const obs = new MutationObserver(() => {
      if (window.__t1 === null && window.__t0 !== null) {
        window.__t1 = performance.now(); obs.disconnect();
      }
    });
    obs.observe(root, {attributes: true, attributeFilter: ["data-frames"]});
  } else {
    const img = el.querySelector("img");
    const obs = new MutationObserver(() => {
      obs.disconnect();
      img.addEventListener("load", () => {
        if (window.__t1 === null) window.__t1 = performance.now();
      }, {once: true});
    });
    obs.observe(img, {attributes: true, attributeFilter: ["src"]});
  }
}
"""

_FRAMES_JS = r"""(el) => { const r = el.querySelector(".rotlab-scene");
  return r ? Number(r.getAttribute("data-frames")) : null; }"""
_DRAW_MS_JS = r"""(el) => { const r = el.querySelector(".rotlab-scene");
  return r ? Number(r.getAttribute("data-draw-ms")) : null; }"""


def _notebook(path: Path) -> list[tuple[str, str]]:
    cells = ["import numpy as np\nimport rotlab\nfrom rotlab import widgets"]
    order = []
    for name, src in CASES:
        for r in RENDERERS:
            cells.append(src.format(r=r))
            order.append((name, r))
    nb = {"cells": [{"cell_type": "code", "metadata": {}, "source": c, "outputs": [],
                     "execution_count": None} for c in cells],
          "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                      "language": "python"}},
          "nbformat": 4, "nbformat_minor": 5}
    path.write_text(json.dumps(nb))
    return order


def _key_to_frame(page, run, i, repeat):
    w = run.widget(i)
    w.scroll_into_view_if_needed()
    handle = w.locator(".widget-slider .noUi-handle").first
    handle.focus()
    times, draws, key = [], [], "ArrowRight"
    for _ in range(repeat + 2):
        now, top = handle.get_attribute("aria-valuenow"), handle.get_attribute("aria-valuemax")
        if now == top:
            key = "ArrowLeft"
        elif now == handle.get_attribute("aria-valuemin"):
            key = "ArrowRight"
        w.evaluate(_ARM_JS)
        handle.press(key)
        t_end = time.monotonic() + 10
        dt = None
        while time.monotonic() < t_end:
            t0, t1 = page.evaluate("() => [window.__t0, window.__t1]")
            if t0 is not None and t1 is not None:
                dt = t1 - t0
                break
            time.sleep(0.005)
        if dt is not None:
            times.append(dt)
            draw = w.evaluate(_DRAW_MS_JS)
            if draw is not None:
                draws.append(draw)
        time.sleep(0.12)                 # let the kernel go idle between presses
    return times[2:], draws[2:]          # the first presses warm up


# Counters in the page while orbiting: pointer moves that reached the canvas, animation
# frames (requestAnimationFrame callbacks: the display's rate), frames the scene drew, and
# animation frames in which it drew more than once (there should be none).
_ORBIT_ARM_JS = r"""(el) => {
  const root = el.querySelector(".rotlab-scene"), c = root.querySelector("canvas");
  const p = {moves: 0, rafs: 0, multi: 0, root, canvas: c, t0: performance.now(), stop: false,
             f0: Number(root.getAttribute("data-frames"))};
  p.onMove = () => { p.moves += 1; };
  c.addEventListener("pointermove", p.onMove, {capture: true});
  let last = p.f0;
  const tick = () => {
    const f = Number(root.getAttribute("data-frames"));
    p.rafs += 1; if (f - last > 1) p.multi += 1; last = f;
    if (!p.stop) requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  window.__orbit = p;
}"""
_ORBIT_READ_JS = r"""() => {
  const p = window.__orbit; p.stop = true;
  p.canvas.removeEventListener("pointermove", p.onMove, {capture: true});
  const secs = (performance.now() - p.t0) / 1000;
  const frames = Number(p.root.getAttribute("data-frames")) - p.f0;
  return {secs, fps: frames / secs, moves_per_s: p.moves / secs, rafs_per_s: p.rafs / secs,
          multi: p.multi, frames, moves: p.moves};
}"""
# With the mouse button really pressed (an active pointer for OrbitControls' capture), one
# synthetic pointermove per animation frame for `secs` seconds: input at the display's rate.
_ORBIT_SYNTH_JS = r"""([x, y, secs]) => new Promise((done) => {
  const c = window.__orbit.canvas, t0 = performance.now();
  const tick = () => {
    const t = (performance.now() - t0) / 1000;
    c.dispatchEvent(new PointerEvent("pointermove", {pointerId: 1, pointerType: "mouse",
      isPrimary: true, buttons: 1, bubbles: true,
      clientX: x + 150 * Math.sin(3 * t), clientY: y + 20 * Math.sin(5 * t)}));
    if (t < secs) requestAnimationFrame(tick); else done();
  };
  requestAnimationFrame(tick);
})"""


def _orbit_fps(page, run, i):
    """Orbit twice: Playwright's mouse (240-step drags), and one move per animation frame."""
    w = run.widget(i)
    canvas = w.locator(".rotlab-scene canvas").first
    box = canvas.bounding_box()
    panels = int(w.locator(".rotlab-scene").first.get_attribute("data-panels") or 1)
    x0, y0 = box["x"] + 0.08 * box["width"] / panels, box["y"] + 0.15 * box["height"]
    page.mouse.move(x0, y0)
    w.evaluate(_ORBIT_ARM_JS)
    page.mouse.down()
    page.mouse.move(x0 + 200, y0 + 60, steps=240)
    page.mouse.move(x0, y0, steps=240)
    page.mouse.up()
    mouse = page.evaluate(_ORBIT_READ_JS)
    time.sleep(0.1)
    page.mouse.move(x0, y0)
    page.mouse.down()
    w.evaluate(_ORBIT_ARM_JS)
    page.evaluate(_ORBIT_SYNTH_JS, [x0, y0, 2.0])
    per_frame = page.evaluate(_ORBIT_READ_JS)
    page.mouse.up()
    time.sleep(0.1)
    return {"mouse": mouse, "per_frame": per_frame}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=25, help="key presses per widget")
    ap.add_argument("--only", default="", help="only explorers whose name contains this")
    args = ap.parse_args(argv)
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        (tmp / "root" / "notebooks").mkdir(parents=True)
        order = _notebook(tmp / "root" / "notebooks" / "bench.ipynb")
        server = JupyterServer(tmp / "root", tmp / "home")
        try:
            server.wait_ready()
            with sync_playwright() as pw:
                browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS,
                                             headless=True)
                page = browser.new_page(viewport={"width": 1280, "height": 900})
                run = NotebookRun("bench", "lab", page,
                                  {"cells": len(order) + 1, "widgets": len(order)})
                run.open(server.url("/lab/workspaces/bench/tree/notebooks/bench.ipynb"))
                run.run_all(timeout=300)
                server.remember_kernels()
                time.sleep(2)
                results = {}
                for i, (name, r) in enumerate(order):
                    if args.only and args.only not in name:
                        continue
                    t, draws = _key_to_frame(page, run, i, args.repeat)
                    fps = _orbit_fps(page, run, i) if r == "three" else None
                    results.setdefault(name, {})[r] = (t, fps, draws)
                browser.close()
        finally:
            server.stop()

    print(f"key press -> next drawn frame, JupyterLab in headless Chromium (SwiftShader), "
          f"median of {args.repeat} presses (p90 beside it); draw ms: the scene's render call")
    print(f"{'widget':34s} {'scene ms':>9s} {'p90':>6s} {'mpl ms':>8s} {'p90':>6s} "
          f"{'mpl/scene':>9s} {'draw ms':>8s}")
    for name, res in results.items():
        row = [f"{name:34s}"]
        med = {}
        for r in RENDERERS:
            t, _, _ = res.get(r, ([], None, []))
            if t:
                med[r] = statistics.median(t)
                p90 = sorted(t)[int(0.9 * (len(t) - 1))]
                row.append(f"{med[r]:9.1f} {p90:6.1f}" if r == "three"
                           else f"{med[r]:8.1f} {p90:6.1f}")
            else:
                row.append(f"{'-':>9s} {'-':>6s}" if r == "three" else f"{'-':>8s} {'-':>6s}")
        ratio = med["matplotlib"] / med["three"] if len(med) == 2 else float("nan")
        _, _, draws = res.get("three", ([], None, []))
        row.append(f"{ratio:9.2f}")
        row.append(f"{statistics.median(draws):8.1f}" if draws else f"{'-':>8s}")
        print(" ".join(row))
    print()
    print("orbiting (scene): frames drawn per second while dragging; rAF/s: the page's "
          "animation frames per second (the display's rate) in the same time; 2+: animation "
          "frames in which the scene drew more than once.\n"
          "  Playwright mouse: page.mouse.move(steps=240) drags; the scene draws one frame per "
          "pointer move, so its fps is the rate at which Playwright delivers moves.\n"
          "  1 move/frame: the button really pressed, then one pointermove per animation "
          "frame dispatched in the page for 2 s (input at the display's rate).")
    print(f"{'widget':34s} {'mouse fps':>9s} {'moves/s':>8s} {'rAF/s':>6s} {'2+':>3s} "
          f"{'1/frame fps':>11s} {'rAF/s':>6s} {'2+':>3s}")
    for name, res in results.items():
        _, orbit, _ = res.get("three", ([], None, []))
        if not orbit:
            continue
        m, f = orbit["mouse"], orbit["per_frame"]
        print(f"{name:34s} {m['fps']:9.1f} {m['moves_per_s']:8.1f} {m['rafs_per_s']:6.1f} "
              f"{m['multi']:3d} {f['fps']:11.1f} {f['rafs_per_s']:6.1f} {f['multi']:3d}")


if __name__ == "__main__":
    main()
