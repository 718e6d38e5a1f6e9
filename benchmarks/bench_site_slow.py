"""How soon does the course website show text and a 3D scene on a phone on a slow line?

Serves a built site (``make site``: ``build/site``) as plain static files from 127.0.0.1,
once as they are and once gzipped (``Content-Encoding: gzip`` for text files, as most web
servers do; images as they are), and opens one page (by default the heaviest, notebook 7)
in Debian's Chromium with Chromium's own throttling over CDP: "Fast 3G" (1.6 Mbit/s down,
750 kbit/s up, 150 ms round trip: ``Network.emulateNetworkConditions``) and a 4x CPU
slowdown (``Emulation.setCPUThrottlingRate``), a 390x844 touch viewport, cache off.

It prints, per serving and run:

- **first text**: the first contentful paint (``performance.getEntriesByType('paint')``);
  the script says whether the page's title was in the document;
- **first scene**: when the first 3D scene has drawn a frame (``.rotlab-scene`` with
  ``data-frames`` > 0, seen by a MutationObserver installed before the page's own scripts);
- **bytes** transferred until the first scene (on this line, each MB takes 5 s), and the
  page errors and console errors of the load.

``--site`` may be given several times (say a build before a change and one after): the
sites are loaded in turn, run after run, so that each meets the same machine load, and the
script prints each one's medians and their ratios to the first site's. ``--leave-out STEP``
adds a copy of the (last) site with one of ``tools/build_site.py``'s speed steps undone, to
weigh that step on its own: ``icons`` (the theme's whole Font Awesome script again),
``figures`` (the figures inlined as base64 again), ``state`` (the saved widget state back in
``<head>``), ``css`` (the theme's stylesheet blocking the text again).

No assertion: the numbers go into the README ("Read it on the web"). Run from the repository
root (one at a time on a shared machine: CPU throttling multiplies the machine's own load)::

    .venv/bin/python benchmarks/bench_site_slow.py [--site build/site [--site OTHER ...]]
        [--page notebooks/07_slerp.html] [--serve plain,gzip] [--runs 1] [--timeout 180]
        [--cpu 4] [--leave-out icons|figures|state|css]
"""

from __future__ import annotations

import argparse
import functools
import gzip
import http.server
import os
import statistics
import sys
import threading
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = os.environ.get("ROTLAB_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
                 "--disable-quic", "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]
# Chromium DevTools' "Fast 3G" with the issue's figures: bytes per second and ms.
FAST_3G = {"offline": False, "latency": 150, "downloadThroughput": 1.6e6 / 8,
           "uploadThroughput": 750e3 / 8}
CPU_SLOWDOWN = 4
GZIP_TYPES = (".html", ".js", ".css", ".json", ".svg", ".txt", ".ipynb")

# Installed before any script of the page: when the first scene draws its first frame.
WATCH = """
(() => {
  const seen = () => {
    if (window.__rotlabFirstScene) return;
    const s = document.querySelector('.rotlab-scene[data-frames]');
    if (s && +s.dataset.frames > 0) window.__rotlabFirstScene = performance.now();
  };
  new MutationObserver(seen).observe(document, {subtree: true, childList: true,
                                                attributes: true, attributeFilter: ['data-frames']});
})();
"""


#: The steps --leave-out can undo on a copy of a built site. The widget manager step (the
#: site's own bundle in place of html-manager's embed-amd.js and require.js) cannot be undone
#: on a copy: compare with a site built before it (--site OLD --site NEW).
LEAVE_OUT = {"icons": "the theme's whole Font Awesome script again",
             "figures": "the figures inlined as base64 again",
             "state": "the saved widget state back in <head>",
             "css": "the theme's stylesheets whole again (the build keeps them in site-css-full beside the site)"}


def leave_out(site: Path, step: str) -> Path:
    """A copy of ``site`` with one speed step of tools/build_site.py undone."""
    import base64
    import re
    import shutil
    import tempfile
    copy = Path(tempfile.mkdtemp(prefix="rotlab-site-")) / "site"
    shutil.copytree(site, copy)
    if step == "icons":
        import pydata_sphinx_theme
        theme = Path(pydata_sphinx_theme.__file__).parent / "theme" / "pydata_sphinx_theme" / "static"
        shutil.copy2(theme / "scripts" / "fontawesome.js", copy / "_static" / "scripts" / "fontawesome.js")
    elif step == "css":
        full = site.parent / "site-css-full"
        if not full.is_dir():
            sys.exit(f"{full} is missing: build the site with tools/build_site.py (it keeps the full stylesheets there)")
        shutil.copytree(full, copy, dirs_exist_ok=True)
    for page in copy.rglob("*.html"):
        text = page.read_text()
        if step == "figures":
            def inline(m):
                data = (page.parent / m.group(1)).read_bytes()
                return 'src="data:image/png;base64,' + base64.b64encode(data).decode() + '"'
            text = re.sub(r'src="((?:\.\./)*_images/[0-9a-f]+\.png)"(?: width="\d+" height="\d+")? '
                          r'loading="lazy" decoding="async"', inline, text)
        elif step == "state":
            m = re.search(r'<script type="application/vnd\.jupyter\.widget-state\+json">.*?</script>\n', text, re.S)
            if m:
                text = text[:m.start()] + text[m.end():]
                text = text.replace("</head>", m.group(0) + "</head>", 1)
        page.write_text(text)
    return copy


def serve(folder: Path, compress: bool):
    """A static file server on 127.0.0.1 (a thread); with ``compress``, text files gzipped."""
    cache: dict[Path, bytes] = {}

    class Handler(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

        def send_head(self):
            path = Path(self.translate_path(self.path))
            if (compress and path.is_file() and path.suffix in GZIP_TYPES
                    and "gzip" in self.headers.get("Accept-Encoding", "")):
                if path not in cache:
                    cache[path] = gzip.compress(path.read_bytes(), 6)
                body = cache[path]
                self.send_response(200)
                self.send_header("Content-Type", self.guess_type(str(path)))
                self.send_header("Content-Encoding", "gzip")
                self.send_header("Content-Length", str(len(body)))
                self.end_headers()
                import io
                return io.BytesIO(body)
            return super().send_head()

    class Server(http.server.ThreadingHTTPServer):
        daemon_threads = True

        def handle_error(self, request, client_address):
            if not isinstance(sys.exc_info()[1], (BrokenPipeError, ConnectionResetError)):
                super().handle_error(request, client_address)

    server = Server(("127.0.0.1", 0), functools.partial(Handler, directory=str(folder)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def measure(browser, url: str, timeout: float, cpu: float = CPU_SLOWDOWN) -> dict:
    context = browser.new_context(viewport={"width": 390, "height": 844}, is_mobile=True,
                                  has_touch=True, device_scale_factor=2)
    page = context.new_page()
    errors, received = [], {"bytes": 0}
    page.on("pageerror", lambda e: errors.append(f"page error: {e}"))
    page.on("console", lambda m: m.type == "error" and errors.append(f"console: {m.text}"))
    cdp = context.new_cdp_session(page)
    cdp.send("Network.enable")
    cdp.send("Network.setCacheDisabled", {"cacheDisabled": True})
    cdp.send("Network.emulateNetworkConditions", FAST_3G)
    cdp.send("Emulation.setCPUThrottlingRate", {"rate": cpu})
    cdp.on("Network.dataReceived", lambda e: received.__setitem__(
        "bytes", received["bytes"] + e.get("encodedDataLength", 0)))
    page.add_init_script(WATCH)
    page.goto(url, wait_until="commit", timeout=timeout * 1000)
    result = {"first_text": None, "first_scene": None, "errors": errors}
    try:      # polled in the page, twice a second (a poll from here would wait for the busy page)
        page.wait_for_function("() => window.__rotlabFirstScene", timeout=timeout * 1000, polling=500)
        result["bytes_scene"] = received["bytes"]
    except Exception:  # noqa: BLE001 - no scene in time: say so
        pass
    got = page.evaluate("""() => {
        const fcp = performance.getEntriesByType('paint').find(e => e.name === 'first-contentful-paint');
        return {fcp: fcp ? fcp.startTime : null, scene: window.__rotlabFirstScene || null,
                text: !!document.querySelector('main h1, article h1')};
    }""")
    if got["fcp"] is not None:
        result["first_text"] = got["fcp"] / 1000
        result["text_in_page"] = got["text"]
    if got["scene"] is not None:
        result["first_scene"] = got["scene"] / 1000
    page.wait_for_timeout(3000)       # errors logged just after the first scene (anywidget's 2 s timer)
    context.close()
    return result


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--site", action="append",
                    help="a built site (default build/site); give several to compare them in one run")
    ap.add_argument("--page", default="notebooks/07_slerp.html")
    ap.add_argument("--serve", default="plain,gzip", help="plain, gzip or both (comma-separated)")
    ap.add_argument("--runs", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=180, help="seconds per load")
    ap.add_argument("--cpu", type=float, default=CPU_SLOWDOWN,
                    help="CPU slowdown (1: none; the machine's own load counts too)")
    ap.add_argument("--leave-out", choices=sorted(LEAVE_OUT),
                    help="also measure the (last) site with one speed step undone (on a copy)")
    args = ap.parse_args(argv)
    from playwright.sync_api import sync_playwright
    sites = [(s, Path(s)) for s in (args.site or [str(ROOT / "build" / "site")])]
    if args.leave_out:
        sites.append((f"{sites[-1][0]} without the {args.leave_out} step", leave_out(sites[-1][1], args.leave_out)))
    print(f"{args.page}, Fast 3G (1.6 Mbit/s, 150 ms), CPU x{args.cpu:g}, 390x844 touch; "
          f"load average {' '.join(f'{x:.1f}' for x in os.getloadavg())} on {os.cpu_count()} cores")
    results = {}
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        for mode in args.serve.split(","):
            servers = [serve(site, compress=(mode == "gzip")) for _, site in sites]
            for i in range(args.runs):          # the sites in turn, run by run: the same load for each
                for (label, _), server in zip(sites, servers):
                    url = f"http://127.0.0.1:{server.server_address[1]}/{args.page}"
                    r = measure(browser, url, args.timeout, args.cpu)
                    results.setdefault((mode, label), []).append(r)
                    scene = "none" if r["first_scene"] is None else f"{r['first_scene']:.1f} s"
                    text = "none" if r["first_text"] is None else f"{r['first_text']:.1f} s"
                    print(f"  {mode:5} run {i + 1} {label}: first text {text} (the title in the page: "
                          f"{r.get('text_in_page')}), first scene {scene} "
                          f"({r.get('bytes_scene', 0) / 1e6:.2f} MB in), errors {len(r['errors'])}; "
                          f"load {os.getloadavg()[0]:.1f}"
                          + "".join(f"\n      {e[:160]}" for e in r["errors"]), flush=True)
            for server in servers:
                server.shutdown()
                server.server_close()
        browser.close()
    # medians, and each site against the first one (same run, same load)
    for mode in args.serve.split(","):
        med = {}
        for label, _ in sites:
            runs = results[(mode, label)]
            text = [r["first_text"] for r in runs if r["first_text"] is not None]
            scene = [r["first_scene"] for r in runs if r["first_scene"] is not None]
            med[label] = (statistics.median(text) if text else None, statistics.median(scene) if scene else None)
            print(f"  {mode:5} median {label}: first text "
                  f"{'none' if med[label][0] is None else f'{med[label][0]:.1f} s'}, first scene "
                  f"{'none' if med[label][1] is None else f'{med[label][1]:.1f} s'} "
                  f"({len(scene)} of {len(runs)} runs drew a scene)")
        first = sites[0][0]
        for label, _ in sites[1:]:
            ratio = [f"{what} x{med[label][k] / med[first][k]:.2f}" for k, what in enumerate(("text", "scene"))
                     if med[label][k] and med[first][k]]
            print(f"  {mode:5} {label} / {first}: {', '.join(ratio) or 'n/a'}")
    if args.leave_out:                  # the copy made for it
        import shutil
        shutil.rmtree(sites[-1][1].parent, ignore_errors=True)


if __name__ == "__main__":
    main()
