"""Build the course website: ``make site`` (or ``python tools/build_site.py [OUT]``).

The site is a folder of static files (default ``build/site``) that any web server can
serve: the seven lecture notebooks, run at build time with their outputs and 3D scenes,
and the exercise notebooks as a learner gets them. Steps:

1. Copy ``notebooks/`` and ``exercises/`` into a source folder (``build/site-src``), and
   put one hidden cell at the top of each lecture notebook: after every cell that shows a
   rotlab explorer, it records the explorer's widget ids and, for a one-control explorer,
   its lookup table (``rotlab.widgets.Explorer.static_table``: rotlab computes the views
   over the slider's range) in ``build/site-tables``.
2. Run Sphinx (``site/conf.py``: myst-nb executes the lecture notebooks, keeping their
   widget state; sphinx-book-theme) with the vendored front-end files in ``_static``:
   MathJax 3 from ``site/node_modules`` (``npm ci`` in ``site/``), anywidget's front end
   from the anywidget Python package (made an ES module), rotlab's scene bundle (one copy)
   and ``site/js``, which holds the site's own widget manager (``widgets-site.js``, built
   from ``site/src`` by ``site/build.mjs`` and committed).
3. Post-process each page's saved widget state: every scene's ``_esm`` (the whole 0.5 MB
   bundle, once per scene) becomes a short module that imports the shared scene; drags on
   objects turn the view instead (there is no kernel to turn the object); one-control
   explorers get their lookup table; the controls a table does not cover are disabled, and
   a note above the explorer says what needs a running kernel, with the run links; the
   explorers' words name only what works on the page (no grabbing; touch words on a phone).
4. For a phone on a slow line (benchmarks/bench_site_slow.py; the README has the numbers):
   the figures become files loaded lazily, the saved widget state moves to the end of the
   page, the widget manager (0.49 MB, in place of html-manager's 2.80 MB) is loaded by
   site/js/rotlab-widgets.js (async, beside the scene module) and MathJax after it, the
   scripts in ``<head>`` are deferred, the theme's stylesheets keep only the rules that can
   match (377 KB -> 107 KB) without the icon fonts, the theme's icon script keeps only the
   icons the site uses (1.56 MB -> 0.11 MB); a skip link leads to the first scene.

Nothing is downloaded at build time and nothing on a page is loaded from outside the site.
"""

from __future__ import annotations

import argparse
import html
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SITE = ROOT / "site"
NODE = SITE / "node_modules"

#: Where the notebooks live on GitHub (the run links); override with ROTLAB_SITE_REPO.
REPO = os.environ.get("ROTLAB_SITE_REPO", "rotlab/rotlab")
BRANCH = os.environ.get("ROTLAB_SITE_BRANCH", "main")

# The hidden first cell of each lecture notebook on the site (tag remove-cell: not shown).
HOOK = '''\
import json as _json, pathlib as _pathlib
import rotlab.widgets as _rw
def _rotlab_site_record(result, _dir=_pathlib.Path({tables!r})):
    w = result.result
    if not isinstance(w, _rw.Explorer) or w.scene is None:
        return
    record = {{"notebook": {notebook!r}, "name": w.name, "explorer": w.model_id,
              "scene": w.scene.model_id, "head": w.children[0].model_id,
              "displays": sorted({{d.model_id for d in w.displays.values()}}),
              "controls": {{k: c.model_id for k, c in w.controls.items()}},
              "table": w.static_table()}}
    _dir.mkdir(parents=True, exist_ok=True)
    (_dir / (w.model_id + ".json")).write_text(_json.dumps(record, separators=(",", ":")))
get_ipython().events.register("post_run_cell", _rotlab_site_record)
'''

# The _esm of every scene on the site: the shared module (site/js/rotlab-widgets.js sets the URL).
ESM_STUB = ("const m = await import(window.ROTLAB_SCENE_URL);\n"
            "export default m.default;\n")

# What a scene's foot says on the site: no kernel turns a dragged object, so a drag orbits
# (the keys work on the page too); on a touch screen (scene-site.js picks), the touch words.
SCENE_HINT = "drag or arrow keys: turn the view · wheel or + / −: zoom · 0: reset view"
TOUCH_HINT = "drag: turn the view · pinch: zoom"

# What an explorer's title, hint and texts say that needs a running kernel, taken out on the
# site: dragging an object (no kernel turns it), and the controls a lookup table does not
# cover (by control name). The texts are HTML (a quote is &#x27;) or plain.
_Q = "(?:'|&#x27;)"
KERNEL_ONLY = [r"\s*\(or the airplane\)", r";\s*(?:or\s+)?grab\b[^;<)]*", r",\s*grab to turn\b",
               r":\s*grab a faint airplane to turn it"]
KERNEL_ONLY_CONTROL = {"shortest": rf";\s*untick {_Q}shortest{_Q}[^;<]*", "axis": r"pick an axis, "}

STATE_RE = re.compile(
    r'(<script type="application/vnd\.jupyter\.widget-state\+json">)(.*?)(</script>)', re.S)
VIEW_RE = re.compile(
    r'<script type="application/vnd\.jupyter\.widget-view\+json">\s*(\{.*?\})\s*</script>', re.S)


def vendor(static: Path) -> None:
    """Copy the front-end files the pages load into ``static`` (no source maps)."""
    if not NODE.is_dir():
        sys.exit(f"{NODE} is missing: run `npm ci` in {SITE} first (make site does)")
    v = static / "vendor"
    mj = NODE / "mathjax" / "es5"
    # tex-chtml (it holds the menu and assistive MathML) and what it loads itself: its fonts
    # and the TeX extensions it autoloads (the menu's optional explorer and speech: left out)
    files = ["tex-chtml.js"]
    for f in files:
        (v / "mathjax").mkdir(parents=True, exist_ok=True)
        shutil.copy2(mj / f, v / "mathjax" / f)
    for d in ["output/chtml/fonts/woff-v2", "input/tex/extensions"]:
        shutil.copytree(mj / d, v / "mathjax" / d, dirs_exist_ok=True)
    import anywidget
    (v / "anywidget").mkdir(parents=True, exist_ok=True)
    front = (Path(anywidget.__file__).parent / "nbextension" / "index.js").read_text()
    (v / "anywidget" / "index.js").write_text(anywidget_front_end(front))
    r = static / "rotlab"
    r.mkdir(parents=True, exist_ok=True)
    shutil.copy2(ROOT / "rotlab" / "static" / "scene.js", r / "scene.js")
    for f in [*(SITE / "js").glob("*.js"), SITE / "js" / "widgets-site.css"]:
        shutil.copy2(f, r / f.name)
    shutil.copy2(SITE / "rotlab-site.css", static / "rotlab-site.css")


#: How long anywidget's front end waits for a model's module on the site before it logs
#: "[anywidget] Failed to initialize model." (its own: 2 s, written for a notebook on a fast
#: machine; the scene draws later anyway).
ANYWIDGET_WAIT_MS = 120_000


def anywidget_front_end(index_js: str) -> str:
    """anywidget's front end (``anywidget/nbextension/index.js``, an AMD module) as the site
    loads it: an ES module whose default export is anywidget's factory (given
    ``@jupyter-widgets/base``, it returns ``{AnyModel, AnyView}``; site/js/rotlab-widgets.js
    imports it beside the site's widget manager), and with ANYWIDGET_WAIT_MS in place of its
    2 s wait for a model's module. On a phone with a slow CPU, or any busy machine, the page's
    main thread is busy for more than 2 s while the models are made (MathJax typesets, the
    manager builds a hundred models): a page error although nothing fails.
    rotlab-widgets.js also hands anywidget out only once the scene module is loaded, so that
    the wait covers no download.

    >>> anywidget_front_end('var s = AbortSignal.timeout(2e3);\\ndefine(["@jupyter-widgets/base"], widget_default);\\n')
    'var s = AbortSignal.timeout(120000);\\nexport default widget_default;\\n'
    """
    timer = "AbortSignal.timeout(2e3)"
    amd = re.compile(r'^define\(\["@jupyter-widgets/base"\], (\w+)\);$', re.M)
    if index_js.count(timer) != 1 or len(amd.findall(index_js)) != 1 or re.search(r"\brequire\(", index_js):
        sys.exit(f"anywidget's front end is not laid out as expected (one `{timer}`, one "
                 "`define([\"@jupyter-widgets/base\"], ...)` at the end, no require): see "
                 "tools/build_site.py, anywidget_front_end")
    index_js = index_js.replace(timer, f"AbortSignal.timeout({ANYWIDGET_WAIT_MS})")
    return amd.sub(r"export default \1;", index_js)


#: nbval's cell markers: lines for the test suite, not for a reader of the site.
NBVAL_MARKER = re.compile(r"^# ?NBVAL_[A-Z_]+[ \t]*$")


def without_test_markers(nb: dict) -> dict:
    """``nb`` with the lines that are only nbval cell markers (``# NBVAL_IGNORE_OUTPUT``) taken out of its code cells.

    >>> cell = {"cell_type": "code", "source": ["# NBVAL_IGNORE_OUTPUT\\n", "w = explorer()\\n", "w"]}
    >>> without_test_markers({"cells": [cell]})["cells"][0]["source"]
    ['w = explorer()\\n', 'w']
    """
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            lines = cell["source"].splitlines(keepends=True) if isinstance(cell["source"], str) else cell["source"]
            cell["source"] = [line for line in lines if not NBVAL_MARKER.match(line.rstrip("\n"))]
    return nb


def prepare_sources(src: Path, tables: Path) -> None:
    """The Sphinx source folder: index, lecture notebooks with the hook cell, exercises (no nbval markers)."""
    if src.exists():
        shutil.rmtree(src)
    (src / "notebooks").mkdir(parents=True)
    (src / "exercises").mkdir(parents=True)
    shutil.copy2(SITE / "index.md", src / "index.md")
    for nb_path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        nb = without_test_markers(json.loads(nb_path.read_text()))
        hook = HOOK.format(tables=str(tables), notebook=f"notebooks/{nb_path.name}")
        nb["cells"].insert(0, {"cell_type": "code", "execution_count": None, "id": "rotlab-site",
                               "metadata": {"tags": ["remove-cell"]}, "outputs": [],
                               "source": hook.splitlines(keepends=True)})
        (src / "notebooks" / nb_path.name).write_text(json.dumps(nb, indent=1))
    for nb_path in sorted((ROOT / "exercises").glob("*.ipynb")):
        nb = without_test_markers(json.loads(nb_path.read_text()))
        (src / "exercises" / nb_path.name).write_text(json.dumps(nb, indent=1))


def run_links(notebook: str, depth: int) -> str:
    up = "../" * depth
    binder = (f"https://mybinder.org/v2/gh/{REPO}/HEAD?urlpath=lab/tree/{notebook}")
    colab = f"https://colab.research.google.com/github/{REPO}/blob/{BRANCH}/{notebook}"
    return (f'<a href="{html.escape(binder)}">Binder</a> · '
            f'<a href="{html.escape(colab)}">Colab</a> · '
            f'<a href="{up}_sources/{notebook}" download>download the notebook</a>')


def note(record: dict, depth: int) -> str:
    table = record["table"]
    links = run_links(record["notebook"], depth)
    if table is None:
        text = ("<b>These controls need a running kernel.</b> On this page the explorer shows "
                "the view it was built with, which you can turn (drag) and zoom (wheel or pinch); "
                "its controls are disabled. Run the notebook to use them: ")
        kind = "kernel"
    else:
        names = [c["name"] for c in table["swept"]] + [c["name"] for c in table["linked"]]
        fixed = table["fixed"]
        text = (f"<b>{' and '.join(names)} work{'s' if len(names) == 1 else ''} on this "
                "page</b>: rotlab computed the views when this site was built. ")
        if fixed:
            text += (f"The other control{'s' if len(fixed) > 1 else ''} "
                     f"({', '.join(fixed)}) and dragging the objects need a running kernel: ")
        else:
            text += "Dragging the objects needs a running kernel: "
        kind = "static"
    return (f'<div class="rotlab-static-note" data-kind="{kind}" '
            f'data-explorer="{record["explorer"]}">{text}{links}.</div>\n')


SKIP_LINK = '<div id="pst-skip-link" class="skip-link d-print-none"><a href="#main-content">Skip to main content</a></div>'


def skip_to_scene(text: str) -> str:
    """A second skip link, after the theme's ("Skip to main content"): to the page's first
    3D scene (an anchor at the end of the note above it, after the note's links: the scene is
    the next stop). From the top of the page: Tab, Tab, Enter, Tab."""
    first = text.find('<div class="rotlab-static-note"')
    if first < 0 or SKIP_LINK not in text:
        sys.exit("tools/build_site.py, skip_to_scene: the theme's skip link or the first scene's note is not where expected")
    end = text.index("</div>", first)
    text = text[:end] + '<span id="rotlab-first-scene" tabindex="-1"></span>' + text[end:]
    return text.replace(SKIP_LINK, SKIP_LINK + '\n<div class="skip-link d-print-none rotlab-skip-link">'
                        '<a href="#rotlab-first-scene">Skip to the first 3D scene</a></div>', 1)


def page_words(text: str, fixed=()) -> str:
    """``text`` (an explorer's title and hint, or a text beside it) without what needs a
    running kernel: dragging an object, and the controls in ``fixed`` (KERNEL_ONLY).

    >>> page_words("press play; untick 'shortest' to go the long way round; grab a faint keyframe airplane to turn it", ["shortest"])
    'press play'
    >>> page_words("pick an axis, drag the angle (or the airplane)", ["axis"])
    'drag the angle'
    >>> page_words("(faint: the keyframes, grab to turn; line: the nose tip's path)")
    "(faint: the keyframes; line: the nose tip's path)"
    """
    for pattern in KERNEL_ONLY:
        text = re.sub(pattern, "", text)
    for name in fixed:
        if name in KERNEL_ONLY_CONTROL:
            text = re.sub(KERNEL_ONLY_CONTROL[name], "", text)
    return text


def site_words(models: dict, rec: dict) -> None:
    """What an explorer says on the site (in its saved state ``models``): its title's hint
    only what works on the page (none for an explorer whose controls all need a kernel: the
    note above it says so), the texts beside the view without grab instructions, and the
    scene's foot the words for a touch screen too."""
    table = rec["table"]
    fixed = table["fixed"] if table is not None else list(rec["controls"])
    head = models.get(rec.get("head"), {}).get("state")
    if head is not None:
        if table is None:
            head["value"] = re.sub(r"<span style='color:#555'> &mdash; .*</span>$", "", head["value"], flags=re.S)
        else:
            head["value"] = page_words(head["value"], fixed)
    for did in rec.get("displays", []):
        if did in models and isinstance(models[did]["state"].get("value"), str):
            models[did]["state"]["value"] = page_words(models[did]["state"]["value"], fixed)
    if table is not None:
        table["texts"] = {k: [page_words(pre, fixed), page_words(suf, fixed)]
                          for k, (pre, suf) in table["texts"].items()}
    models[rec["scene"]]["state"]["_rotlab_touch_hint"] = TOUCH_HINT


IMG_DATA = re.compile(r'<img\b([^>]*?)\ssrc="data:image/(png|jpeg);base64,([A-Za-z0-9+/=\s]+)"([^>]*)>')


def figures_as_files(text: str, out: Path, depth: int) -> str:
    """Each figure inlined as base64 (826 KB of notebook 7's 1.25 MB page) written out as a
    file in ``_images/`` (named by its content), loaded lazily: the page's text comes first,
    and a figure far down the page loads when the reader gets near it. Its width and height
    are written in the tag, so that the page does not jump as figures arrive."""
    import base64
    import hashlib
    import struct

    def one(m):
        data = base64.b64decode(re.sub(r"\s", "", m.group(3)))
        kind = "png" if m.group(2) == "png" else "jpg"
        name = hashlib.sha256(data).hexdigest()[:20] + "." + kind
        (out / "_images").mkdir(exist_ok=True)
        (out / "_images" / name).write_bytes(data)
        attrs = m.group(1) + m.group(4).rstrip("/ ")
        size = ""
        if kind == "png" and data[12:16] == b"IHDR" and " width=" not in attrs and " height=" not in attrs:
            w, h = struct.unpack(">II", data[16:24])
            size = f' width="{w}" height="{h}"'
        return (f'<img{m.group(1)} src="{"../" * depth}_images/{name}"{size} loading="lazy" '
                f'decoding="async"{m.group(4)}>')
    return IMG_DATA.sub(one, text)


#: The site's widget manager (site/build.mjs builds it from site/src; committed).
WIDGETS_BUNDLE = SITE / "js" / "widgets-site.js"


def classes_missing(models: dict, bundle: str) -> list[str]:
    """The classes of ``@jupyter-widgets/base`` and ``/controls`` that the saved ``models``
    name and the site's widget manager (the text of site/js/widgets-site.js, whose control
    classes stand in it by name) does not hold.

    >>> m = {"a": {"model_module": "@jupyter-widgets/controls", "model_name": "IntSliderModel",
    ...            "state": {"_view_module": "@jupyter-widgets/controls", "_view_name": "IntSliderView"}}}
    >>> classes_missing(m, "...IntSliderModel:()=>Ab,...")
    ['@jupyter-widgets/controls IntSliderView']
    """
    missing = set()
    for model in models.values():
        st = model.get("state", {})
        for module, name in [(model.get("model_module"), model.get("model_name")),
                             (st.get("_view_module"), st.get("_view_name"))]:
            if module in ("@jupyter-widgets/base", "@jupyter-widgets/controls") and name \
                    and not re.search(rf"\b{re.escape(name)}\b", bundle):
                missing.add(f"{module} {name}")
    return sorted(missing)


MATHJAX_TAG = re.compile(r'<script defer="defer" src="([^"]*/vendor/mathjax/tex-chtml\.js[^"?]*(?:\?[^"]*)?)"></script>')


def mathjax_later(text: str) -> str:
    """On a page with widgets, MathJax's script tag made inert (``data-rotlab-later``):
    site/js/rotlab-widgets.js adds it once the widget files are in. On a slow line MathJax
    (1.2 MB with its fonts) would otherwise share the line with them.

    >>> mathjax_later('<script defer="defer" src="../_static/vendor/mathjax/tex-chtml.js?v=1"></script>')
    '<script type="text/plain" data-rotlab-later="../_static/vendor/mathjax/tex-chtml.js?v=1"></script>'
    """
    return MATHJAX_TAG.sub(r'<script type="text/plain" data-rotlab-later="\1"></script>', text, count=1)


HEAD_SCRIPT = re.compile(r"<script\b([^>]*)>(.*?)</script>", re.S)


def head_scripts_deferred(text: str) -> str:
    """The page's scripts in ``<head>`` that would hold up its text (Sphinx's and the theme's:
    ``documentation_options.js``, ``doctools.js``, the search scripts and index, ~90 KB on
    seven requests) deferred; they keep their order, and so do the one-line settings between
    them (``DOCUMENTATION_OPTIONS.pagename = ...``), as deferred ``data:`` scripts. Left as they
    are: the theme's light/dark switch and MathJax's settings (inline, before anything paints),
    scripts already deferred or async, JSON.

    >>> head_scripts_deferred('<head><script src="a.js"></script><script>DOCUMENTATION_OPTIONS.x = 1;</script>'
    ...     '<script>window.MathJax = {}</script><script defer src="b.js"></script></head><script src="c.js"></script>')
    '<head><script defer src="a.js"></script><script defer src="data:text/javascript,DOCUMENTATION_OPTIONS.x%20%3D%201%3B"></script><script>window.MathJax = {}</script><script defer src="b.js"></script></head><script src="c.js"></script>'
    """
    import urllib.parse
    end = text.index("</head>")

    def one(m):
        attrs, body = m.group(1), m.group(2)
        if re.search(r"\b(?:defer|async|type)\b", attrs):
            return m.group(0)
        if re.search(r"\bsrc=", attrs) and not body.strip():
            return f"<script defer{attrs}></script>"
        if body.strip().startswith("DOCUMENTATION_OPTIONS.") and "\n" not in body.strip():
            return f'<script defer src="data:text/javascript,{urllib.parse.quote(body.strip())}"></script>'
        return m.group(0)
    return HEAD_SCRIPT.sub(one, text[:end]) + text[end:]


def postprocess(out: Path, tables: Path) -> dict:
    """Rewrite the saved widget state of every page; returns what it did, per page."""
    records = {}
    for f in tables.glob("*.json"):
        rec = json.loads(f.read_text())
        records[rec["explorer"]] = rec
    report = {}
    bundle = WIDGETS_BUNDLE.read_text()
    for page in sorted(p for p in out.rglob("*.html") if "_static" not in p.parts):
        text = page.read_text()
        m = STATE_RE.search(text)
        if not m:
            continue
        depth = len(page.relative_to(out).parts) - 1
        state = json.loads(html.unescape(m.group(2)) if "&quot;" in m.group(2) else m.group(2))
        models = state["state"]
        missing = classes_missing(models, bundle)
        if missing:
            sys.exit(f"{page.relative_to(out)} has widgets the site's widget manager does not hold: "
                     f"{', '.join(missing)}. Add their file in site/src/widgets.js, then `node build.mjs` in site/")
        scenes = 0
        for mid, model in models.items():
            st = model.get("state", {})
            if "_esm" in st and model.get("model_name") == "AnyModel" and "objects" in st:  # a scene, not a Player
                st["_esm"] = ESM_STUB
                st["objects"] = [{**o, "grab": False} for o in st.get("objects", [])]
                st["hint"] = SCENE_HINT
                scenes += 1
        explorers = []
        for eid, rec in records.items():
            if eid not in models:
                continue
            explorers.append(rec)
            table = rec["table"]
            covered = set()
            if table is not None:
                models[rec["scene"]]["state"]["_rotlab_table"] = table
                covered = {c["name"] for c in table["swept"]} | {c["name"] for c in table["linked"]}
            for name, cid in rec["controls"].items():
                if name not in covered and cid in models:
                    models[cid]["state"]["disabled"] = True
            site_words(models, rec)
        blob = json.dumps(state, separators=(",", ":")).replace("</", "<\\/")
        # the saved state (up to 0.23 MB) at the end of the page: the text before it shows first
        # (the widget manager reads it from anywhere in the document)
        tag = m.group(1) + blob + m.group(3)
        text = text[:m.start()] + text[m.end():]
        text = text.replace("</body>", tag + "\n</body>", 1)

        def add_note(v):
            view = json.loads(v.group(1))
            rec = records.get(view.get("model_id"))
            return (note(rec, depth) if rec and rec["explorer"] in models else "") + v.group(0)
        text = VIEW_RE.sub(add_note, text)
        text = figures_as_files(text, out, depth)
        text = mathjax_later(text)
        if scenes:
            text = skip_to_scene(text)
        page.write_text(text)
        report[str(page.relative_to(out))] = {
            "scenes": scenes,
            "explorers": [(r["name"], None if r["table"] is None else
                           [c["name"] for c in r["table"]["swept"]]) for r in explorers]}
    return report


def slim(out: Path) -> None:
    """Leave out what no page loads: source maps, the theme's translation catalogues; the
    downloadable notebooks (``_sources``) without their outputs (running one makes them
    again; the page shows them)."""
    for f in list(out.rglob("*.map")):
        f.unlink()
    shutil.rmtree(out / "_static" / "locales", ignore_errors=True)
    for f in (out / "_static").glob("*webpack-macros.html"):    # the theme's templates
        f.unlink()
    for f in (out / "_sources").rglob("*.ipynb"):
        nb = json.loads(f.read_text())
        nb["cells"] = [c for c in nb["cells"] if c.get("id") != "rotlab-site"]
        for c in nb["cells"]:
            if c["cell_type"] == "code":
                c["outputs"], c["execution_count"] = [], None
        nb["metadata"].pop("widgets", None)
        f.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n")


# ---------------------------------------------------------------- the theme's stylesheets
# The stylesheets in a page's <head> hold up its text: the theme's (Bootstrap 5 and
# pydata-sphinx-theme, 377 KB), sphinx-book-theme's, myst-nb's, Sphinx's basic.css (behind an
# @import: one more round trip). Each keeps only the rules whose selectors can match on the
# site: a selector stays if every class and id it names (outside :not(...), :is(...) and
# [attribute] brackets) is a word somewhere in a page or in a script of the site (the
# theme's and Bootstrap's scripts add classes such as "show" at run time), as PurgeCSS does.
# @media/@supports blocks are pruned inside; @font-face, @keyframes and the like are kept,
# except the Font Awesome web fonts' @font-face: the theme's fontawesome.js draws every icon
# as an SVG, and the fonts (225 KB) were loaded all the same, early, beside the scene's files.

def _css_string_end(css: str, i: int) -> int:
    q, i = css[i], i + 1
    while i < len(css) and css[i] != q:
        i += 2 if css[i] == "\\" else 1
    return i + 1


def css_without_comments(css: str) -> tuple[str, str]:
    """``css``'s license notices (``/*! ... */``) and its rules without any comment.

    >>> css_without_comments('/*! MIT, 2020 */a{b:"/*x*/"}/* map */')
    ('/*! MIT, 2020 */\\n', 'a{b:"/*x*/"}')
    """
    out, notices, i, start = [], [], 0, 0
    while i < len(css):
        if css[i] in "\"'":
            i = _css_string_end(css, i)
        elif css.startswith("/*", i):
            out.append(css[start:i])
            j = css.index("*/", i + 2) + 2
            if css.startswith("/*!", i):
                notices.append(css[i:j])
            i = start = j
        else:
            i += 1
    out.append(css[start:])
    return "".join(n + "\n" for n in notices), "".join(out).strip()


def css_blocks(css: str) -> list:
    """``css`` (comments out) as ``(prelude, body)`` pairs at the top level; a statement
    (``@charset ...;``) as ``(statement, None)``."""
    out, i, start = [], 0, 0
    while i < len(css):
        c = css[i]
        if c in "\"'":
            i = _css_string_end(css, i)
            continue
        if c == "{":
            depth, j = 1, i + 1
            while depth:
                if css[j] in "\"'":
                    j = _css_string_end(css, j)
                    continue
                depth += (css[j] == "{") - (css[j] == "}")
                j += 1
            out.append((css[start:i].strip(), css[i + 1:j - 1]))
            i = start = j
            continue
        if c == ";":
            out.append((css[start:i + 1].strip(), None))
            start = i + 1
        i += 1
    if css[start:].strip():
        out.append((css[start:].strip(), None))
    return out


def _selectors(prelude: str) -> list:
    parts, depth, start = [], 0, 0
    for k, c in enumerate(prelude):
        depth += (c in "([") - (c in ")]")
        if c == "," and depth == 0:
            parts.append(prelude[start:k])
            start = k + 1
    return parts + [prelude[start:]]


def _names(selector: str) -> set:
    """The classes and ids a selector needs (none inside brackets; none if it has escapes)."""
    s = None
    while s != selector:
        s, selector = selector, re.sub(r"\([^()]*\)|\[[^\[\]]*\]", "", selector)
    return set() if "\\" in s else set(re.findall(r"[.#](-?[A-Za-z_][\w-]*)", s))


def css_only_used(css: str, words: set) -> str:
    """The rules of ``css`` (comments out) whose selectors can match, given the ``words`` of the site.

    >>> css_only_used(".a,.b .c{x:1}@media (min-width:1px){.d{y:2}}:not(.e) p{z:3}#f{w:4}", {"a", "c"})
    '.a{x:1}:not(.e) p{z:3}'
    >>> css_only_used('@font-face{font-family:"Font Awesome 6 Free"}@font-face{font-family:X}', set())
    '@font-face{font-family:X}'
    """
    kept = []
    for prelude, body in css_blocks(css):
        if body is None:
            kept.append(prelude)
        elif re.match(r"@(?:media|supports|layer|container)\b", prelude):
            inner = css_only_used(body, words)
            if inner:
                kept.append(prelude + "{" + inner + "}")
        elif prelude == "@font-face" and "Font Awesome" in body:
            continue
        elif prelude.startswith("@"):
            kept.append(prelude + "{" + body + "}")
        else:
            selectors = [x.strip() for x in _selectors(prelude) if _names(x) <= words]
            if selectors:
                kept.append(",".join(selectors) + "{" + body + "}")
    return "".join(kept)


def stylesheets_only_used(out: Path, keep: Path | None = None) -> dict:
    """The theme's, myst-nb's and Sphinx's stylesheets of the built site with only the rules
    that can match (see above); theme.css carries basic.css itself instead of an @import.
    The files as they were are copied to ``keep`` (tests/test_site.py compares the pages'
    computed styles with both). Returns the sizes before and after, per file."""
    st = out / "_static"
    words = set()
    for f in [*out.rglob("*.html"), *st.rglob("*.js")]:
        words |= set(re.findall(r"[\w-]+", f.read_text(errors="replace")))
    sizes = {}
    for f in [*(st / "styles").glob("*.css"), *st.glob("mystnb.*.css"), st / "basic.css"]:
        if keep is not None:
            (keep / f.relative_to(out)).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(f, keep / f.relative_to(out))
        if f.name == "theme.css":
            continue
        before = f.stat().st_size
        notices, rules = css_without_comments(f.read_text())
        f.write_text(notices + css_only_used(rules, words) + "\n")
        sizes[str(f.relative_to(out))] = (before, f.stat().st_size)
    theme = st / "styles" / "theme.css"
    if '@import "../basic.css";' not in theme.read_text():
        sys.exit(f"{theme} does not import ../basic.css as expected (tools/build_site.py, stylesheets_only_used)")
    theme.write_text((st / "basic.css").read_text())       # basic.css has no url(): nothing to rebase
    return sizes


FA_ICON = re.compile(r'"?([a-z0-9-]+)"?:\[\d+,\d+,\[([^\]]*)\],"[0-9a-f]*",(?:"[^"]*"|\[[^\]]*\])\]')


def icons_only_used(out: Path) -> tuple[int, int]:
    """The theme's Font Awesome script (``_static/scripts/fontawesome.js``, 1.56 MB: its code
    and some 2,000 icons) with only the icons the site names (``fa-NAME`` in a page or in the
    theme's scripts): about 20. Returns the sizes before and after."""
    fa = out / "_static" / "scripts" / "fontawesome.js"
    text = fa.read_text()
    named = set()
    for f in [*out.rglob("*.html"), *(out / "_static" / "scripts").glob("*.js")]:
        if f != fa:
            named |= set(re.findall(r"\bfa-([a-z0-9-]+)", f.read_text()))
    icons = list(FA_ICON.finditer(text))
    if len(icons) < 1000:
        sys.exit(f"{fa}: {len(icons)} icons found, not laid out as expected (tools/build_site.py, icons_only_used)")
    # the icons stand in runs ("a":[...],"b":[...],...): each run rebuilt with the icons kept
    runs = [[icons[0]]]
    for m in icons[1:]:
        prev = runs[-1][-1]
        if m.start() == prev.end() + 1 and text[prev.end()] == ",":
            runs[-1].append(m)
        else:
            runs.append([m])

    def kept(m):
        aliases = set(re.findall(r'"([a-z0-9-]+)"', m.group(2)))
        return m.group(1) in named or bool(aliases & named)
    for run in reversed(runs):
        text = (text[:run[0].start()] + ",".join(m.group(0) for m in run if kept(m))
                + text[run[-1].end():])
    before = fa.stat().st_size
    fa.write_text(text)
    return before, fa.stat().st_size


def build(out: Path, work: Path) -> dict:
    # absolute: Sphinx runs from the repository root and reads html_static_path relative to
    # site/ (with a relative --work, the static folder was not found)
    out, work = Path(out).resolve(), Path(work).resolve()
    src, tables, static = work / "site-src", work / "site-tables", work / "site-static"
    for d in (tables, static, out):
        if d.exists():
            shutil.rmtree(d)
    vendor(static)
    prepare_sources(src, tables)
    env = dict(os.environ, ROTLAB_SITE_STATIC=str(static),
               PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep))
    env.pop("ROTLAB_STRICT_CHECKS", None)
    subprocess.run([sys.executable, "-m", "sphinx", "-b", "html", "-q", "-W", "--keep-going", "-j", "auto",
                    "-c", str(SITE), "-d", str(work / "site-doctrees"), str(src), str(out)],
                   check=True, env=env, cwd=ROOT)
    report = postprocess(out, tables)
    for page in out.rglob("*.html"):
        if page.name != "search.html" and "_static" not in page.relative_to(out).parts:
            page.write_text(head_scripts_deferred(page.read_text()))
    slim(out)
    icons_only_used(out)
    shutil.rmtree(work / "site-css-full", ignore_errors=True)
    stylesheets_only_used(out, keep=work / "site-css-full")
    (out / ".nojekyll").touch()
    (work / "site-report.json").write_text(json.dumps(report, indent=1) + "\n")
    return report


def sizes(out: Path) -> dict:
    files = [f for f in out.rglob("*") if f.is_file()]
    total = sum(f.stat().st_size for f in files)
    pages = {str(f.relative_to(out)): f.stat().st_size for f in files if f.suffix == ".html"}
    return {"total": total, "pages": pages, "maps": [str(f) for f in files if f.suffix == ".map"]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", default=str(ROOT / "build" / "site"))
    ap.add_argument("--work", default=str(ROOT / "build"), help="folder for intermediate files")
    args = ap.parse_args(argv)
    t0 = time.time()
    report = build(Path(args.out), Path(args.work))
    s = sizes(Path(args.out))
    for page, r in report.items():
        print(f"{page}: {r['scenes']} scene(s); explorers {r['explorers']}")
    biggest = max(s["pages"].items(), key=lambda kv: kv[1])
    print(f"site: {s['total'] / 1e6:.2f} MB in {args.out}; largest page {biggest[0]} "
          f"{biggest[1] / 1e6:.2f} MB; built in {time.time() - t0:.0f} s")
    out = Path(args.out)
    files = sorted((f for f in out.rglob("*") if f.is_file()), key=lambda f: -f.stat().st_size)
    print("largest files: " + ", ".join(f"{f.relative_to(out)} {f.stat().st_size / 1e6:.2f} MB"
                                        for f in files[:5]))


if __name__ == "__main__":
    main()
