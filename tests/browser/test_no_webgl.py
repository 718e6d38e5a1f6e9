"""Without WebGL the 3D scene says so, and names the way out: ``renderer="matplotlib"``.

The committed bundle (rotlab/static/scene.js, what every explorer's scene runs) is rendered
into a bare page by its anywidget ``render`` with a stand-in model, in Chromium started with
WebGL turned off (``--disable-webgl --disable-3d-apis``), and once with WebGL (SwiftShader)
to show that the message is not always there. No Jupyter server is needed.
"""

from __future__ import annotations

import pytest

from conftest import CHROMIUM, CHROMIUM_ARGS
from jupyter_page import ARTIFACTS, REPO

pytestmark = pytest.mark.browser

BUNDLE = REPO / "rotlab" / "static" / "scene.js"
PAGE = """<!doctype html><html><body><div id="out" style="width:600px"></div>
<script type="module">
import widget from "http://rotlab.test/scene.js";
const model = { get: (k) => ({ panels: [{ title: "" }], objects: [], state: {}, width: 560, height: 400,
                               up: "z", view: [25, 35], distance: 6, hint: "", label: "test" })[k],
                on() {}, off() {}, set() {}, save_changes() {}, send() {} };
try { widget.render({ model, el: document.getElementById("out") }); window.rendered = "ok"; }
catch (e) { window.rendered = "threw: " + e; }
</script></body></html>"""


def _render(session_browser, extra_args):
    # A second Chromium with other flags, from the session's own Playwright (tests/browser/conftest.py):
    # a sync_playwright() of its own fails once the session's is running ("Sync API inside the asyncio loop").
    args = [a for a in CHROMIUM_ARGS if a != "--enable-unsafe-swiftshader"] + extra_args
    browser = session_browser.browser_type.launch(executable_path=CHROMIUM, args=args, headless=True)
    try:
        page = browser.new_page(viewport={"width": 700, "height": 300})
        page.route("http://rotlab.test/scene.js", lambda r: r.fulfill(
            body=BUNDLE.read_text(encoding="utf-8"), content_type="text/javascript",
            headers={"Access-Control-Allow-Origin": "*"}))
        page.route("http://rotlab.test/", lambda r: r.fulfill(body=PAGE, content_type="text/html"))
        page.goto("http://rotlab.test/")
        page.wait_for_function("() => window.rendered !== undefined", timeout=30_000)
        result = page.evaluate("""() => ({rendered: window.rendered,
            webgl: document.querySelector('.rotlab-scene')?.getAttribute('data-webgl'),
            note: document.querySelector('.rs-no-webgl')?.textContent || null,
            role: document.querySelector('.rs-no-webgl')?.getAttribute('role') || null,
            canvas: !!document.querySelector('.rotlab-scene canvas')})""")
        shots = ARTIFACTS / "no-webgl"
        shots.mkdir(parents=True, exist_ok=True)
        result["box"] = page.evaluate("() => JSON.stringify(document.querySelector('.rotlab-scene').getBoundingClientRect())")
        page.screenshot(path=str(shots / ("off.png" if "--disable-webgl" in extra_args else "on.png")), full_page=True)
        return result
    finally:
        browser.close()


def test_without_webgl_the_scene_names_renderer_matplotlib(browser):
    off = _render(browser, ["--disable-webgl", "--disable-3d-apis"])
    assert off["rendered"] == "ok", off  # no exception in render: the message instead
    assert off["webgl"] == "0" and not off["canvas"], off
    assert off["note"] and "WebGL" in off["note"] and 'renderer="matplotlib"' in off["note"], off
    assert off["role"] == "status", off  # a screen reader hears it


def test_with_webgl_there_is_no_such_message(browser):
    on = _render(browser, ["--enable-unsafe-swiftshader"])
    assert on["canvas"] and on["note"] is None and on["webgl"] is None, on
