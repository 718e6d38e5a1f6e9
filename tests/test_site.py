"""The course website (``make site``, tools/build_site.py): built once for the session.

Checks on the files: every lecture and exercise page is there, sizes (a page at most
1.5 MB with its images, the site at most 15 MB, no source maps), one copy of the scene
bundle for the whole site and none in a page, nothing on a page from outside the site,
every internal link (and its #anchor) resolves, lecture and exercise pages link to each
other, and each lecture page has its run links (Binder, Colab, the notebook to download).

Checks of the lookup tables (no build): an entry is what the explorer shows in a kernel.

Checks in Debian's Chromium (Playwright), every page served from 127.0.0.1: each 3D scene
draws (its canvas is not blank) and orbits under a mouse drag; the slider of each
one-control explorer changes the frame (the view rotlab computed at build time) and its
text, and its Play control moves it; every equation is rendered by MathJax; the controls of the other explorers are disabled, below a note with the run links;
no request leaves 127.0.0.1; nothing is logged as an error. On the same load of each page
(one load for both), before anything is clicked: axe-core and the keyboard (below).

On a phone (issue 27): no page scrolls sideways at 320 or 390 px, a touch drag turns every
scene, nothing is logged as an error with the CPU slowed down 6x, axe-core finds nothing
serious on any page and a few keys reach the first scene; nothing big loads before the text.

``ROTLAB_SITE_DIR=build/site`` tests a site built before (``make site``) instead.
The build needs the front-end files of site/package.json (``npm ci`` in site/: .ci/run
and ``make site`` do it); without npm on the machine the tests skip, saying so.
"""

from __future__ import annotations

import functools
import html.parser
import http.server
import asyncio
import io
import json
import os
import re
import shutil
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

import numpy as np
import pytest

import rotlab

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import build_site  # noqa: E402

pytestmark = pytest.mark.site

LECTURES = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))
EXERCISES = sorted(p.stem for p in (ROOT / "exercises").glob("*.ipynb"))
PAGE_LIMIT = 1.5e6
SITE_LIMIT = 15e6
CHROMIUM = os.environ.get("ROTLAB_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
                 "--disable-quic", "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]


# --------------------------------------------------------------------------- the build
@pytest.fixture(scope="session")
def site(tmp_path_factory):
    if os.environ.get("ROTLAB_SITE_DIR"):     # a site built before (tools/build_site.py OUT)
        out = Path(os.environ["ROTLAB_SITE_DIR"])
        report = json.loads((out.parent / "site-report.json").read_text())
        return {"out": out, "report": report, "seconds": 0.0}
    if not (build_site.NODE).is_dir():
        if shutil.which("npm") is None:
            pytest.skip("npm not found: the site's vendored front end (site/package.json) "
                        "cannot be installed here")
        pytest.fail(f"{build_site.NODE} is missing: run `npm ci` in site/ (make site does)")
    work = tmp_path_factory.mktemp("site-work")
    out = work / "site"
    t0 = time.monotonic()
    report = build_site.build(out, work)
    return {"out": out, "report": report, "seconds": time.monotonic() - t0}


def pages(out):
    return sorted(p for p in out.rglob("*.html") if "_static" not in p.relative_to(out).parts)


class _Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.hrefs, self.srcs, self.ids, self.imgs = [], [], set(), []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "a" and a.get("href"):
            self.hrefs.append(a["href"])
        if tag in ("script", "img", "iframe", "source") and a.get("src"):
            self.srcs.append(a["src"])
        if tag == "img":
            self.imgs.append(a)
        if tag == "link" and a.get("href"):
            self.srcs.append(a["href"])


@functools.lru_cache(maxsize=None)
def parse(path: Path) -> _Links:
    p = _Links()
    p.feed(path.read_text())
    return p


def is_external(url):
    return urllib.parse.urlparse(url).scheme in ("http", "https") or url.startswith("//")


def test_every_notebook_has_a_page(site):
    out = site["out"]
    for stem in LECTURES:
        assert (out / "notebooks" / f"{stem}.html").is_file(), stem
    for stem in EXERCISES:
        assert (out / "exercises" / f"{stem}.html").is_file(), stem
    assert (out / "index.html").is_file()
    print(f"site built in {site['seconds']:.0f} s")


def test_sizes(site):
    out = site["out"]
    files = [f for f in out.rglob("*") if f.is_file()]
    total = sum(f.stat().st_size for f in files)
    assert total <= SITE_LIMIT, f"site: {total / 1e6:.2f} MB"
    assert not [f for f in files if f.suffix == ".map"], "source maps in the site"
    for page in pages(out):
        images = {(page.parent / s).resolve() for s in parse(page).srcs
                  if not is_external(s) and "/_images/" in "/" + s}
        weight = page.stat().st_size + sum(f.stat().st_size for f in images)
        assert weight <= PAGE_LIMIT, f"{page.relative_to(out)}: {weight / 1e6:.2f} MB"


def test_figures_have_their_description(site):
    # every static figure of a lecture page carries its text alternative (rotlab.plot's
    # description of what it draws), as in JupyterLab
    out = site["out"]
    for stem in LECTURES:
        page = out / "notebooks" / f"{stem}.html"
        figures = [a for a in parse(page).imgs if (a.get("src") or "").startswith("data:image/png")
                   or "/_images/" in "/" + (a.get("src") or "")]
        assert figures, f"{stem}: no figure on the page"
        for a in figures:
            alt = (a.get("alt") or "").strip()
            assert alt.startswith(("3D view", "plot", "“")) or re.match(r"\d+ panels\.", alt), (
                f"{stem}: a figure without its description: alt={alt[:80]!r}")


def test_one_copy_of_the_scene_bundle(site):
    out = site["out"]
    bundle = (ROOT / "rotlab" / "static" / "scene.js").read_bytes()
    marker = bundle[2000:2200]         # inside the minified three.js: any copy contains it
    holders = [f for f in out.rglob("*") if f.is_file() and marker in f.read_bytes()]
    assert [f.relative_to(out).as_posix() for f in holders] == ["_static/rotlab/scene.js"]
    assert (out / "_static/rotlab/scene.js").read_bytes() == bundle


def test_the_scenes_saved_state(site):
    """Each scene imports the shared module; no object can be grabbed (no kernel would turn
    it), and the scene's foot says what a drag does here."""
    out = site["out"]
    n = 0
    for page in pages(out):
        m = build_site.STATE_RE.search(page.read_text())
        if not m:
            continue
        for model in json.loads(m.group(2))["state"].values():
            if model["model_name"] != "AnyModel" or "objects" not in model["state"]:
                continue  # not a scene (rotlab's Player and ControlNames are anywidgets too)
            n += 1
            st = model["state"]
            assert st["_esm"] == build_site.ESM_STUB, page
            assert not any(o.get("grab") for o in st["objects"]), page
            assert st["hint"] == build_site.SCENE_HINT, page
    assert n == sum(r["scenes"] for r in site["report"].values()) >= len(LECTURES)


def test_nothing_loaded_from_outside(site):
    out = site["out"]
    for page in pages(out):
        external = [s for s in parse(page).srcs if is_external(s)]
        assert not external, f"{page.relative_to(out)} loads {external}"
        assert "cdn.jsdelivr" not in page.read_text() and "cdnjs" not in page.read_text()


def test_internal_links_resolve(site):
    out = site["out"]
    bad = []
    for page in pages(out):
        for href in parse(page).hrefs + parse(page).srcs:
            if is_external(href) or href.startswith(("mailto:", "javascript:", "data:")):
                continue
            path, _, anchor = urllib.parse.unquote(href.split("?")[0]).partition("#")
            if "?" in href:
                anchor = ""
            target = (page.parent / path).resolve() if path else page
            if target.is_dir():
                target = target / "index.html"
            if not target.is_file():
                bad.append(f"{page.relative_to(out)}: {href}")
            elif anchor and target.suffix == ".html" and anchor not in parse(target).ids:
                bad.append(f"{page.relative_to(out)}: {href} (no such anchor)")
    assert not bad, "\n".join(bad)


def test_lecture_and_exercise_pages_link_each_other(site):
    out = site["out"]
    for stem in LECTURES:
        lecture = parse(out / "notebooks" / f"{stem}.html").hrefs
        assert any(h.split("#")[0] == f"../exercises/{stem}_exercises.html" for h in lecture), stem
        if f"{stem}_exercises" in EXERCISES:
            exercise = parse(out / "exercises" / f"{stem}_exercises.html").hrefs
            assert any(h.split("#")[0] == f"../notebooks/{stem}.html" for h in exercise), stem


def test_run_links(site):
    out = site["out"]
    for folder, stems in (("notebooks", LECTURES), ("exercises", EXERCISES)):
        for stem in stems:
            hrefs = parse(out / folder / f"{stem}.html").hrefs
            nb = f"{folder}/{stem}.ipynb"
            assert any(h.startswith("https://mybinder.org/v2/gh/") and nb in h for h in hrefs), nb
            assert any(h.startswith("https://colab.research.google.com/github/") and nb in h
                       for h in hrefs), nb
            assert f"../_sources/{nb}" in hrefs, nb
            download = json.loads((out / "_sources" / nb).read_text())
            assert all(c.get("id") != "rotlab-site" for c in download["cells"])


def test_explorers_on_the_page(site):
    """Every explorer's scene has the shared module; one-control ones a table, others none."""
    report = site["report"]
    seen = {}
    for page, r in report.items():
        assert r["scenes"] == len(r["explorers"]), page
        for name, swept in r["explorers"]:
            seen.setdefault(name, set()).add(None if swept is None else tuple(swept))
    assert seen["keyframe_player"] == {("t",)}
    assert seen["slerp_explorer"] == {("t",)} or seen["slerp_explorer"] == {("t", "shortest")}
    assert ("angle",) in seen["basic_rotation_explorer"]
    for multi in ("euler_explorer", "camera_explorer", "axis_angle_explorer",
                  "quaternion_explorer"):
        assert seen[multi] == {None}, multi


# --------------------------------------------------------------------------- the lookup tables
def _merged(base, table, key):
    poses, middles = table["entries"][key]
    state = {oid: {**pose, **poses.get(oid, {})} for oid, pose in base.items()}
    texts = {mid: pre + middles[mid] + suf for mid, (pre, suf) in table["texts"].items()
             if mid in middles}
    return state, texts


@pytest.mark.parametrize("make, name, value", [
    (lambda w: w.keyframe_player(np.eye(3), rotlab.rz(150, degrees=True)), "t", 0.62),
    (lambda w: w.basic_rotation_explorer(axis="x", angle=30), "angle", -117.0),
    (lambda w: w.slerp_explorer(), "t", 0.9),
    (lambda w: w.interpolation_explorer("tumble", t=0.2), "t", 0.77),
])
def test_a_table_entry_is_what_rotlab_computes(make, name, value):
    """The page shows table[key] at a slider value: the same poses (to 3-4 decimals) and the
    same texts as the explorer in a kernel at that value."""
    from rotlab import widgets
    w = make(widgets)
    base = {k: dict(v) for k, v in w.scene.state.items()}
    base_texts = {d.model_id: d.value for d in w.displays.values()}
    table = w.static_table()
    (swept,) = [c for c in table["swept"] if c["name"] == name]
    i = min(range(len(swept["values"])), key=lambda j: abs(swept["values"][j] - value))
    key = ",".join(str(i) if c["name"] == name else
                   str(c["values"].index(w.controls[c["name"]].value)) for c in table["swept"])
    state, texts = _merged(base, table, key)
    w.controls[name].value = swept["values"][i]
    for oid, pose in w.scene.state.items():
        for k, v in pose.items():
            if isinstance(v, (list, float)):
                assert np.allclose(np.asarray(state[oid][k], dtype=float),
                                   np.asarray(v, dtype=float), atol=1e-3), (oid, k)
            else:
                assert state[oid][k] == v, (oid, k)
    for d in w.displays.values():      # a text not in the entry is the one shown at first
        assert texts.get(d.model_id, base_texts[d.model_id]) == d.value, d.model_id


def test_no_table_for_explorers_of_several_sliders():
    from rotlab import widgets
    for make in (widgets.euler_explorer, widgets.camera_explorer, widgets.axis_angle_explorer,
                 widgets.quaternion_explorer):
        assert make().static_table() is None
    assert widgets.basic_rotation_explorer(renderer="matplotlib").static_table() is None


def test_the_sources_carry_no_nbval_markers(tmp_path):
    """The site shows the notebooks' code: nbval's markers are for the test suite, not for a reader."""
    marked = [p for p in sorted((ROOT / "notebooks").glob("*.ipynb")) if "# NBVAL_" in p.read_text()]
    assert marked, "no lecture notebook has an nbval marker any more: this test would prove nothing"
    build_site.prepare_sources(tmp_path / "src", tmp_path / "tables")
    for folder in ("notebooks", "exercises"):
        for path in sorted((tmp_path / "src" / folder).glob("*.ipynb")):
            nb = json.loads(path.read_text())
            code = ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code"]
            assert not any("NBVAL_" in line for src in code for line in src.splitlines()), path.name
            original = json.loads((ROOT / folder / path.name).read_text())
            # nothing else was taken out: the same cells, each with the same non-marker lines
            assert len(nb["cells"]) == len(original["cells"]) + (folder == "notebooks")
    before = json.loads(marked[0].read_text())["cells"]
    after = json.loads((tmp_path / "src" / "notebooks" / marked[0].name).read_text())["cells"][1:]
    for b, a in zip(before, after):
        if b["cell_type"] == "code" and "# NBVAL_" in "".join(b["source"]):
            kept = [l for l in "".join(b["source"]).splitlines() if not l.startswith("# NBVAL_")]
            assert "".join(a["source"]).splitlines() == kept


# --------------------------------------------------------------------------- in a browser
@pytest.fixture(scope="session")
def served(site):
    out = site["out"]

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    class Server(http.server.ThreadingHTTPServer):
        def handle_error(self, request, client_address):
            # a page closed while a file was still being sent: not the site's fault
            if not isinstance(sys.exc_info()[1], (BrokenPipeError, ConnectionResetError)):
                super().handle_error(request, client_address)

    server = Server(("127.0.0.1", 0), functools.partial(Quiet, directory=str(out)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="session")
def browser():
    sync_api = pytest.importorskip("playwright.sync_api")
    # In the whole suite an earlier test leaves asyncio's "running loop" of this thread set though no loop
    # runs here (this code is synchronous), and Playwright's sync API then refuses to start ("inside the
    # asyncio loop"). Clear the stale marker for the browser's lifetime; put it back after.
    stale = asyncio.events._get_running_loop()
    asyncio.events._set_running_loop(None)
    with sync_api.sync_playwright() as p:
        try:
            b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        except Exception as err:  # noqa: BLE001 - say why, fail
            pytest.fail(f"Chromium ({CHROMIUM}) did not start: {err}")
        yield b
        b.close()
    asyncio.events._set_running_loop(stale)


def _png_stats(png: bytes):
    from PIL import Image
    img = Image.open(io.BytesIO(png)).convert("RGB")
    colors = img.getcolors(maxcolors=1 << 20) or []
    return len(colors), img


def _differ(a: bytes, b: bytes) -> bool:
    from PIL import ImageChops
    _, ia = _png_stats(a)
    _, ib = _png_stats(b)
    return ia.size != ib.size or ImageChops.difference(ia, ib).getbbox() is not None


WAIT_SCENES = """n => { const s = [...document.querySelectorAll('.rotlab-scene')];
  return s.length === n && s.every(e => +e.dataset.frames > 0); }"""


def _open(browser, url):
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    log = {"errors": [], "outside": [], "failed": []}
    host = urllib.parse.urlparse(url).netloc
    page.on("console", lambda m: m.type == "error" and log["errors"].append(m.text))
    page.on("pageerror", lambda e: log["errors"].append(f"page error: {e}"))

    def request(r):
        u = urllib.parse.urlparse(r.url)
        if u.scheme not in ("data", "blob") and u.netloc != host:
            log["outside"].append(r.url)
    page.on("request", request)
    page.on("requestfailed", lambda r: log["failed"].append(r.url))
    page.on("response", lambda r: r.status >= 400 and log["failed"].append(f"{r.status} {r.url}"))
    page.goto(url, wait_until="load")
    return page, log


def _every_page(out):
    return [p.relative_to(out).as_posix() for p in pages(out)]


def test_pages_in_the_browser(site, served, browser):
    """Every page at 1280x900, loaded once: scenes drawn, equations rendered, axe-core and the
    keyboard (``_axe_and_the_keyboard``), then the scenes orbited and the explorers' controls
    used (``_check_scenes``); no error, nothing from outside, every link to the site answers."""
    out, report = site["out"], site["report"]
    problems = []
    links = set()
    for rel in _every_page(out):
        t0 = time.monotonic()
        page, log = _open(browser, served + rel)
        try:
            links |= {h.split("#")[0] for h in page.eval_on_selector_all(
                "a[href]", "els => els.map(a => a.href)") if h.startswith(served)}
            explorers = report.get(rel, {"explorers": []})["explorers"]
            if explorers:
                page.wait_for_function(WAIT_SCENES, arg=len(explorers), timeout=60_000)
            maths = page.locator(".math").count()
            if maths:
                try:
                    page.wait_for_function(
                        "n => document.querySelectorAll('.math mjx-container').length === n",
                        arg=maths, timeout=30_000)
                except Exception:  # noqa: BLE001 - report, with the count
                    done = page.locator(".math mjx-container").count()
                    problems.append(f"{rel}: {done} of {maths} equations rendered")
            # on the same load (one load of each page for both): axe-core and the keyboard, before any click
            _axe_and_the_keyboard(page, rel, len(explorers), problems)
            if explorers:
                _check_scenes(page, rel, problems)
            page.wait_for_timeout(300)
        finally:
            page.close()
        print(f"{rel}: {time.monotonic() - t0:.1f} s")
        for key in ("errors", "outside", "failed"):
            if log[key]:
                problems.append(f"{rel}: {key}: {log[key]}")
    # every link of every page to the site itself, fetched from the server
    for url in sorted(links):
        try:
            with urllib.request.urlopen(url, timeout=10) as r:
                status = r.status
        except urllib.error.HTTPError as err:
            status = err.code
        if status != 200:
            problems.append(f"link {url}: HTTP {status}")
    assert len(links) > 2 * len(LECTURES), sorted(links)
    assert not problems, "\n".join(problems)


def _check_scenes(page, rel, problems):
    notes = page.locator(".rotlab-static-note")
    for i in range(notes.count()):
        note = notes.nth(i)
        kind = note.get_attribute("data-kind")
        links = note.locator("a").evaluate_all("els => els.map(a => a.href)")
        if not (any("mybinder.org" in h for h in links) and any("colab" in h for h in links)
                and any(h.endswith(".ipynb") for h in links)):
            problems.append(f"{rel}: note {i} lacks run links: {links}")
        box = note.locator("xpath=following-sibling::*[1]")
        scene = box.locator(".rotlab-scene")
        canvas = scene.locator("canvas")
        canvas.scroll_into_view_if_needed()
        page.wait_for_timeout(200)
        before = canvas.screenshot()
        ncolors, _ = _png_stats(before)
        if ncolors < 20:
            problems.append(f"{rel}: scene {i} looks blank ({ncolors} colours)")
        # orbit: drag across the canvas
        bb = canvas.bounding_box()
        x, y = bb["x"] + bb["width"] * 0.3, bb["y"] + bb["height"] * 0.7
        frames = int(scene.get_attribute("data-frames"))
        page.mouse.move(x, y)
        page.mouse.down()
        for k in range(1, 9):
            page.mouse.move(x + 15 * k, y - 4 * k)
        page.mouse.up()
        page.wait_for_function("([el, n]) => +el.dataset.frames > n",
                               arg=[scene.element_handle(), frames], timeout=10_000)
        page.wait_for_timeout(150)
        after = canvas.screenshot()
        if not _differ(before, after):
            problems.append(f"{rel}: scene {i} did not orbit")
        sliders = box.locator(".widget-slider .noUi-target")
        if kind == "static":
            key = scene.get_attribute("data-static-key")
            texts = box.locator(".widget-html").all_inner_texts()
            handle = box.locator(".widget-slider .noUi-handle").first
            handle.focus()
            for _ in range(5):
                handle.press("ArrowRight")
            if scene.get_attribute("data-static-key") == key:     # it was at the end
                for _ in range(10):
                    handle.press("ArrowLeft")
            page.wait_for_function("([el, k]) => el.dataset.staticKey !== k",
                                   arg=[scene.element_handle(), key], timeout=10_000)
            page.wait_for_timeout(150)
            moved = canvas.screenshot()
            if not _differ(after, moved):
                problems.append(f"{rel}: scene {i}: the slider did not change the frame")
            if box.locator(".widget-html").all_inner_texts() == texts:
                problems.append(f"{rel}: scene {i}: the slider did not change the text")
            play = box.locator(".widget-play button, .rotlab-player button").first
            if play.count():             # the Play control moves the slider, as in a kernel
                key = scene.get_attribute("data-static-key")
                play.click()
                try:
                    page.wait_for_function("([el, k]) => el.dataset.staticKey !== k",
                                           arg=[scene.element_handle(), key], timeout=10_000)
                except Exception:  # noqa: BLE001
                    problems.append(f"{rel}: scene {i}: play did not move the view")
                box.locator(".widget-play button, .rotlab-player button").nth(1).click()     # stop
        else:
            live = [j for j in range(sliders.count())
                    if sliders.nth(j).get_attribute("disabled") is None]
            if live:
                problems.append(f"{rel}: scene {i}: {len(live)} slider(s) not disabled")


# --------------------------------------------------------------------------- a phone, a slow line
AXE = ROOT / "js" / "node_modules" / "axe-core" / "axe.min.js"
PHONE = {"viewport": {"width": 390, "height": 844}, "is_mobile": True, "has_touch": True,
         "device_scale_factor": 2}


def test_what_loads_before_the_text(site):
    """Little holds up a page's text: no script in <head> without defer or async (Sphinx's and
    the theme's are deferred by the build), the stylesheets in <head> (with what they import)
    under 150 KB together (the theme's trimmed, tools/build_site.py), the icon script carries
    only the icons the site uses, no figure is inlined, every figure file loads lazily with its
    size given, and on a page with widgets MathJax waits for them (data-rotlab-later)."""
    out = site["out"]
    assert (out / "_static/scripts/fontawesome.js").stat().st_size < 200_000
    for page in pages(out):
        text = page.read_text()
        head = text[:text.index("</head>")]
        rel = page.relative_to(out)
        for m in re.finditer(r"<script\b([^>]*)>", head):
            attrs = m.group(1)
            if "src=" in attrs and page.name != "search.html":
                assert re.search(r"\b(?:defer|async)\b", attrs), f"{rel}: <script{attrs}> holds up the text"
        css = 0
        for m in re.finditer(r'<link\b[^>]*rel="stylesheet"[^>]*>', head):
            href = re.search(r'href="([^"?]+)', m.group(0)).group(1)
            f = (page.parent / href).resolve()
            css += f.stat().st_size
            for imp in re.findall(r'@import\s+(?:url\()?"([^"]+)"', f.read_text()):
                css += (f.parent / imp).stat().st_size
        assert css < 150_000, f"{rel}: {css} bytes of stylesheets before the text"
        assert "Font Awesome" not in "".join(
            b for p, b in build_site.css_blocks(build_site.css_without_comments(
                (out / "_static/styles/pydata-sphinx-theme.css").read_text())[1]) if p == "@font-face"), \
            "the icon fonts are loaded, though fontawesome.js draws the icons"
        assert "data:image/png" not in text, page
        assert "widget-state+json" not in head, f"{rel}: the widget state in <head>"
        if "widget-state+json" in text and "vendor/mathjax" in text:
            assert "data-rotlab-later" in text and 'defer="defer" src="../_static/vendor/mathjax' not in text, rel
        for a in parse(page).imgs:
            if "/_images/" in "/" + (a.get("src") or "") and page.parent.name == "notebooks":
                assert a.get("loading") == "lazy" and a.get("width") and a.get("height"), (page, a)


def test_the_explorers_say_what_works_on_the_page(site):
    """No explorer on the site tells the reader to grab an object (no kernel turns it) or to
    use a control the page cannot move; the explorers whose controls all need a kernel keep
    their title only (the note above says why); on a touch screen the scene's foot says pinch."""
    out = site["out"]
    n = 0
    for page in pages(out):
        m = build_site.STATE_RE.search(page.read_text())
        if not m:
            continue
        models = json.loads(m.group(2))["state"]
        for model in models.values():
            st = model["state"]
            texts = [st.get("value")] if model["model_name"] == "HTMLModel" else []
            texts += [s for pair in st.get("_rotlab_table", {"texts": {}})["texts"].values() for s in pair]
            for t in texts:
                if isinstance(t, str):
                    n += 1
                    assert not re.search(r"\bgrab|untick|pick an axis|\(or the airplane\)", t), (page, t)
            if "objects" in st and model["model_name"] == "AnyModel":
                assert "pinch" in st["_rotlab_touch_hint"], page
    assert n > 20
    assert build_site.page_words("drag β to ±90°; or grab the airplane") == "drag β to ±90°"


def _touch_drag(page, cdp, x, y, dx, dy, steps=8):
    cdp.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": x, "y": y}]})
    for k in range(1, steps + 1):
        cdp.send("Input.dispatchTouchEvent", {"type": "touchMove",
                                              "touchPoints": [{"x": x + dx * k / steps, "y": y + dy * k / steps}]})
        page.wait_for_timeout(16)
    cdp.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})


def test_on_a_phone(site, served, browser):
    """At 320 px and 390 px no page scrolls sideways; on a 390x844 touch screen every scene of
    every lecture page turns under a one-finger drag (the finger on the canvas, nothing on top)
    and its foot names the touch gestures. Each page is loaded once, on a 320 px phone, then
    turned into a 390 px one (the viewport resized, as when a window widens: the page must lay
    itself out again, its width followed)."""
    out, report = site["out"], site["report"]
    problems = []

    def sideways(page, rel, width):
        # against the width asked for: on a phone, window.innerWidth grows with a page
        # that overflows (the browser zooms out to show all of it)
        sw, vw = page.evaluate("document.documentElement.scrollWidth"), width
        if sw > vw:
            wide = page.evaluate("""vw => [...document.querySelectorAll('body *')]
                .filter(e => e.getBoundingClientRect().right > vw + 1)
                .slice(-3).map(e => e.tagName + '.' + e.className + ' ' + e.textContent.slice(0, 40))""", vw)
            problems.append(f"{width} px {rel}: scrolls sideways ({sw} > {vw}): {wide}")

    context = browser.new_context(**{**PHONE, "viewport": {"width": 320, "height": 844}})
    for rel in _every_page(out):
        page = context.new_page()
        page.goto(served + rel, wait_until="load", timeout=120_000)
        n = len(report.get(rel, {"explorers": []})["explorers"])
        if n:
            page.wait_for_function(WAIT_SCENES, arg=n, timeout=60_000)
        page.wait_for_timeout(200)
        sideways(page, rel, 320)
        page.set_viewport_size({"width": 390, "height": 844})
        # laid out again at 390 px: the document's width follows the viewport
        page.wait_for_function("w => document.documentElement.clientWidth === w", arg=390, timeout=10_000)
        page.wait_for_timeout(200)
        sideways(page, rel, 390)
        if n:
            cdp = context.new_cdp_session(page)
            scenes = page.locator(".rotlab-scene")
            for i in range(scenes.count()):
                scene = scenes.nth(i)
                canvas = scene.locator("canvas")
                canvas.scroll_into_view_if_needed()
                page.wait_for_timeout(200)
                if "pinch" not in scene.locator(".rs-hint").inner_text():
                    problems.append(f"{rel}: scene {i}: the hint does not say pinch")
                bb = canvas.bounding_box()
                x, y = bb["x"] + bb["width"] * 0.3, bb["y"] + bb["height"] * 0.6
                on = page.evaluate("([x, y, c]) => document.elementFromPoint(x, y) === c",
                                   [x, y, canvas.element_handle()])
                if not on:
                    problems.append(f"{rel}: scene {i}: a finger at the canvas lands elsewhere")
                before = canvas.screenshot()
                frames = int(scene.get_attribute("data-frames"))
                _touch_drag(page, cdp, x, y, 120, -30)
                try:
                    page.wait_for_function("([el, n]) => +el.dataset.frames > n",
                                           arg=[scene.element_handle(), frames], timeout=10_000)
                except Exception:  # noqa: BLE001 - report
                    problems.append(f"{rel}: scene {i}: no frame after a touch drag")
                    continue
                page.wait_for_timeout(150)
                if not _differ(before, canvas.screenshot()):
                    problems.append(f"{rel}: scene {i}: a touch drag did not turn the view")
        page.close()
    context.close()
    assert not problems, "\n".join(problems)


def test_no_errors_on_a_busy_phone(site, served, browser):
    """Notebook 7 (two scenes, the heaviest page) on a phone with a 6x CPU slowdown: both
    scenes draw and nothing is logged as an error (anywidget's "Failed to initialize model."
    when a model waits more than 2 s for its module)."""
    context = browser.new_context(**PHONE)
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(f"page error: {e}"))
    page.on("console", lambda m: m.type == "error" and errors.append(m.text))
    cdp = context.new_cdp_session(page)
    cdp.send("Emulation.setCPUThrottlingRate", {"rate": 6})
    page.goto(served + "notebooks/07_slerp.html", wait_until="load", timeout=120_000)
    page.wait_for_function(WAIT_SCENES, arg=2, timeout=120_000)
    page.wait_for_timeout(3000)
    context.close()
    assert not errors, errors


def _axe_and_the_keyboard(page, rel, n, problems):
    """axe-core (js/node_modules) on the page: no serious or critical violation; from the top of
    a lecture page (``n`` scenes) at most 20 key presses reach its first scene (Tab, and Enter on
    the skip link to it). Run before anything on the page is clicked (a click moves the point
    Tab starts from)."""
    assert AXE.is_file(), f"axe-core is missing ({AXE}): run `cd js && npm ci`"
    page.add_script_tag(path=str(AXE))
    found = page.evaluate("""async () => {
        const r = await axe.run(document, {resultTypes: ["violations"]});
        return r.violations.filter(v => v.impact === "serious" || v.impact === "critical")
            .map(v => v.id + ": " + v.nodes.length + " " + v.nodes.slice(0, 2).map(n => n.target.join(" ")).join(", "));
    }""")
    if found:
        problems.append(f"{rel}: axe-core: {found}")
    if n:
        page.evaluate("() => { window.scrollTo(0, 0); document.activeElement && document.activeElement.blur(); }")
        # Tab, and Enter on the skip link to the first scene if Tab comes to it
        presses, keys = 0, []
        while presses < 40:
            where = page.evaluate("""() => { const a = document.activeElement;
                return a && a.closest('.rotlab-scene') ? 'scene'
                     : a && a.closest('.rotlab-skip-link') ? 'skip' : ''; }""")
            if where == "scene":
                break
            key = "Enter" if where == "skip" else "Tab"
            page.keyboard.press(key)
            keys.append(key)
            presses += 1
        if presses > 20:
            problems.append(f"{rel}: {presses} key presses to the first scene")
        print(f"{rel}: first scene after {' '.join(keys)}")


# --------------------------------------------------------------------------- the site's own widget manager
WIDGETS = ROOT / "site" / "js" / "widgets-site.js"


def test_the_widget_manager_is_built_from_its_source(tmp_path):
    """site/js/widgets-site.js and .css (committed: `make site` needs no bundler) are what
    site/build.mjs makes of site/src with the locked packages (site/package-lock.json)."""
    node = shutil.which("node")
    if node is None or not (build_site.NODE / "esbuild").is_dir():
        pytest.skip("node or site/node_modules (esbuild) missing: cannot rebuild site/js/widgets-site.js to compare")
    proc = subprocess.run([node, "build.mjs", "--outdir", str(tmp_path)], cwd=ROOT / "site",
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    for name in ("widgets-site.js", "widgets-site.css"):
        assert (tmp_path / name).read_bytes() == (ROOT / "site" / "js" / name).read_bytes(), (
            f"site/js/{name} differs from a fresh build of site/src: run `node build.mjs` in site/ and commit it")


def test_the_widget_manager_sanitizes_as_ipywidgets_does(served, browser):
    """The bundle's stand-in for sanitize-html (site/src/sanitize.js), with the options
    @jupyter-widgets/base-manager gives it, on HTML descriptions that try to run script."""
    page = browser.new_page()
    try:
        page.goto(served + "index.html")
        page.evaluate("async () => { window.__sanitize = (await import('/_static/rotlab/widgets-site.js')).sanitize; }")
        options = {"allowedTags": ["a", "abbr", "b", "code", "em", "i", "img", "li", "ol", "span", "strong", "ul"],
                   "allowedAttributes": {"*": ["aria-*", "class", "style", "title"], "a": ["href"], "img": ["src"],
                                         "style": ["media", "type"]}}
        cases = {
            '<b onclick="alert(1)">bold</b> <i>x</i>': "<b>bold</b> <i>x</i>",
            "<script>window.pwned = 1</script>angle": "angle",
            '<img src="x" onerror="window.pwned = 1">': '<img src="x">',
            '<a href="javascript:window.pwned=1">l</a><a href="https://x.org/">m</a>': '<a>l</a><a href="https://x.org/">m</a>',
            '<div><span aria-label="a" data-x="1" class="c">t</span></div><!-- c -->': '<span aria-label="a" class="c">t</span>',
            '<style>body{display:none}</style><iframe src="https://x.org"></iframe>q': "q",
        }
        for given, expected in cases.items():
            got = page.evaluate("([h, o]) => window.__sanitize(h, o)", [given, options])
            assert got == expected, given
        page.wait_for_timeout(200)
        assert page.evaluate("() => window.pwned") is None
    finally:
        page.close()


def test_no_page_loads_the_old_widget_manager(site):
    """The pages load the site's own manager: no require.js, no embed-amd.js in the site."""
    out = site["out"]
    assert not (out / "_static/vendor/html-manager").exists()
    assert not (out / "_static/vendor/require.min.js").exists()
    assert WIDGETS.stat().st_size < 600_000
    for page in pages(out):
        assert "embed-amd" not in page.read_text() and "require.min.js" not in page.read_text(), page


# the computed styles compared: enough to see a rule of the theme gone
STYLE_PROPS = ["display", "position", "float", "width", "height", "margin-top", "margin-left", "padding-top",
               "padding-left", "color", "background-color", "font-size", "font-weight", "font-family",
               "line-height", "border-top-width", "border-top-color", "visibility", "opacity", "flex-direction",
               "justify-content", "align-items", "gap", "text-align", "text-decoration-line", "overflow-x",
               "box-shadow", "z-index", "top", "left", "white-space", "list-style-type", "grid-template-columns"]
STYLES = """props => [...document.querySelectorAll('body *')]
    .filter(e => !e.closest('.rotlab-scene, mjx-container, .widget-subarea'))
    .map(e => { const cs = getComputedStyle(e);
                return e.tagName + '#' + e.id + '.' + (e.getAttribute('class') || '') + ' '
                       + props.map(p => p + ':' + cs.getPropertyValue(p)).join(';'); })"""


#: A query added to a stylesheet's address so that the page fetches it again (test_the_trimmed_stylesheets_change_nothing's
#: route then answers with the file as it was before the build trimmed it).
FULL_CSS = "rotlab-full-css"
#: Point each same-site ``<link rel=stylesheet>`` whose file is one of ``paths`` at its full version (``full``) or
#: back at the site's own, and wait until every one has loaded; returns how many.
SWAP_CSS = """async ([paths, full]) => {
  const links = [...document.querySelectorAll('link[rel~="stylesheet"]')].filter(l => {
    const u = new URL(l.href, location.href);
    return u.origin === location.origin && paths.includes(u.pathname.replace(/^\\//, ''));
  });
  await Promise.all(links.map(l => new Promise((ok, bad) => {
    const u = new URL(l.href, location.href);
    if (full) u.searchParams.set('""" + FULL_CSS + """', '1'); else u.searchParams.delete('""" + FULL_CSS + """');
    l.addEventListener('load', ok, {once: true});
    l.addEventListener('error', () => bad(new Error('stylesheet ' + u + ' did not load')), {once: true});
    l.href = u.toString();
  })));
  return links.length;
}"""


def test_the_trimmed_stylesheets_change_nothing(site, served, browser):
    """The theme's stylesheets keep only the rules that can match on the site
    (tools/build_site.py, stylesheets_only_used): every element of a lecture page, an exercise
    page, the index and the search page has the same computed style with the trimmed and with
    the full stylesheets (kept beside the site by the build), on a desktop and a phone, light and
    dark, with the search dialog open and the phone's menu shown. Both are read on one load of the
    page, in the same state: the site's stylesheets, then the full ones put in their place."""
    out = site["out"]
    full = out.parent / "site-css-full"
    assert full.is_dir(), full
    originals = {f.relative_to(full).as_posix(): f.read_bytes() for f in full.rglob("*.css")}
    assert (out / "_static/styles/pydata-sphinx-theme.css").stat().st_size < 0.4 * len(
        originals["_static/styles/pydata-sphinx-theme.css"])
    problems = []

    def styles(context, rel, steps):
        """``(trimmed, whole)`` computed styles after each (mode, action) of ``steps``, in turn, on one load of
        ``rel``: read with the site's stylesheets, then with the full ones swapped in (each ``<link>`` pointed at
        its full file: SWAP_CSS, the route below), then the site's put back for the next step."""
        page = context.new_page()
        full = {"on": False}

        def route(r):
            # while the full stylesheets are in, every stylesheet fetched is the full one: the swapped <link>s and
            # theme.css's @import of basic.css
            path = urllib.parse.urlparse(r.request.url).path.lstrip("/")
            if path in originals and full["on"]:
                r.fulfill(body=originals[path], content_type="text/css")
            else:
                r.continue_()
        page.route("**/*.css*", route)
        page.goto(served + rel, wait_until="load", timeout=120_000)
        n = len(site["report"].get(rel, {"explorers": []})["explorers"])
        if n:
            page.wait_for_function(WAIT_SCENES, arg=n, timeout=60_000)
        page.wait_for_function("() => document.querySelectorAll('.math mjx-container').length"
                               " === document.querySelectorAll('.math').length", timeout=60_000)
        # no transitions (the theme's buttons fade their colours in 0.15 s: a busy machine
        # samples them half-way); the same for both stylesheets
        page.add_style_tag(content="*, *::before, *::after { transition: none !important; animation: none !important; }")
        got = []
        for mode, action in steps:
            page.evaluate("m => { document.documentElement.dataset.theme = m; document.documentElement.dataset.mode = m; }",
                          mode)
            if action:
                page.evaluate(action)
            page.wait_for_timeout(500)
            trimmed = page.evaluate(STYLES, STYLE_PROPS)
            full["on"] = True
            swapped = page.evaluate(SWAP_CSS, [sorted(originals), True])
            assert swapped, f"{rel}: no stylesheet of the theme's on the page"
            page.wait_for_timeout(500)
            whole = page.evaluate(STYLES, STYLE_PROPS)
            full["on"] = False
            assert page.evaluate(SWAP_CSS, [sorted(originals), False]) == swapped
            got.append((trimmed, whole))
        page.close()
        return got

    for viewport in ({"width": 1280, "height": 900}, {"width": 390, "height": 844}):
        context = browser.new_context(viewport=viewport)
        # each page loaded once; notebook 7 (two scenes, the heaviest page) seen light, then dark
        for rel, steps in [
                ("notebooks/07_slerp.html", [("light", None), ("dark", None)]),
                ("exercises/03_basic_rotations_exercises.html", [("light", None)]), ("index.html", [("dark", None)]),
                ("search.html", [("light", None)]),
                ("notebooks/01_keyframing.html", [("light",
                 "() => document.querySelector('.search-button__button, button[aria-label*=Search]')?.click()")]),
                ("notebooks/01_keyframing.html", [("light",
                 "() => document.querySelector('.primary-toggle, button[aria-label*=navigation]')?.click()")])]:
            for (mode, action), (trimmed, whole) in zip(steps, styles(context, rel, steps)):
                if len(trimmed) != len(whole):
                    problems.append(f"{viewport['width']} px {rel} {mode}: {len(trimmed)} vs {len(whole)} elements")
                    continue
                diff = [(a, b) for a, b in zip(trimmed, whole) if a != b]
                for a, b in diff[:3]:
                    which = [p for p, q in zip(a.split(";"), b.split(";")) if p != q]
                    problems.append(f"{viewport['width']} px {rel} {mode} {action and 'action'}: {a[:80]}: "
                                    f"{which[:4]} (full: {[q for p, q in zip(a.split(';'), b.split(';')) if p != q][:4]})")
        context.close()
    assert not problems, "\n".join(problems)
