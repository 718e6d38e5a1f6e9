"""`make lab` serves the learner's own copy of the course, and every link in it opens.

The server is started exactly the way ``make lab`` starts it: the commands are
read from ``make -n lab`` (so the Makefile and this test cannot drift apart): its
``python -m rotlab.learner_copy`` step (the learner's copy, here in a temporary
folder: ``MY_COURSE=...``), then ``jupyter lab`` with the same arguments, run from the
repository root with this environment's JupyterLab, headless (``--no-browser``),
on a free port on 127.0.0.1 with a random token, with its own Jupyter config,
data and runtime directories. Then:

* the server serves the learner's copy (notebooks/ and exercises/), not the repository;
* the page ``make lab`` opens first is notebook 1 (JupyterLab's landing page), and the server
  serves it; headless (no web browser to start), ``make lab`` says so in a sentence, starts
  JupyterLab with ``--no-browser`` (no "No web browser found" warning), and the address the
  server prints, opened in Chromium, shows notebook 1 (not the Launcher) with Notebook 7's
  "Notebook" button; ``/tree`` (Notebook 7) answers;
* a notebook saved through the server (as JupyterLab autosaves) lands in the copy, and the
  course's tracked files stay as they were;
* every relative link in every lecture and exercise notebook (markdown links and
  HTML ``href``s, e.g. "Exercises: ../exercises/01_keyframing_exercises.ipynb") is fetched
  through the server's contents API, ``/api/contents/<path>``: a link that the
  learner would click and get "Could not find path" fails here, naming the
  notebook, the link and the HTTP status;
* with notebook 1's kernel started and a cell run through the server (as
  JupyterLab does), the server and the kernel print no warning, and nothing from
  nbgrader (the grading extra, installed in the test environment), to the
  learner's terminal.
"""

from __future__ import annotations

import json
import os
import posixpath
import re
import secrets
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
COURSE_DIRS = ("notebooks", "exercises")
FIRST_NOTEBOOK = "notebooks/01_keyframing.ipynb"
START_TIMEOUT = 90  # seconds; the machine may be loaded
ARTIFACTS = ROOT / "artifacts" / "browser"  # git-ignored (tests/browser writes its screenshots there too)


def _course_notebooks() -> list[Path]:
    return [p for d in COURSE_DIRS for p in sorted((ROOT / d).glob("*.ipynb"))]


# --------------------------------------------------------------------------- links

_MATH = re.compile(r"\$\$.*?\$\$|\$[^$\n]+\$", re.S)
_CODE = re.compile(r"```.*?```|`[^`\n]*`", re.S)
_MD_LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
_HTML_LINK = re.compile(r"""(?:href|src)\s*=\s*["']([^"']+)["']""", re.I)


def relative_links(markdown: str) -> list[str]:
    """The relative link targets in a markdown cell (math and code stripped first).

    >>> relative_links("See [ex](../exercises/01.ipynb), [web](https://x.org), "
    ...                "$R_x(a)$, [top](#Intro) and <a href='02.ipynb#Summary'>next</a>.")
    ['../exercises/01.ipynb', '02.ipynb#Summary']
    """
    text = _CODE.sub(" ", _MATH.sub(" ", markdown))
    found = _MD_LINK.findall(text) + _HTML_LINK.findall(text)
    out = []
    for target in found:
        parsed = urllib.parse.urlsplit(target)
        if parsed.scheme or parsed.netloc or target.startswith(("#", "/")):
            continue  # web links, in-page anchors and absolute paths are not course files
        out.append(target)
    return out


def _links_by_notebook() -> dict[str, list[str]]:
    import nbformat

    links = {}
    for path in _course_notebooks():
        nb = nbformat.read(path, as_version=4)
        rel = path.relative_to(ROOT).as_posix()
        links[rel] = [
            link for cell in nb.cells if cell.cell_type == "markdown"
            for link in relative_links(cell.source)
        ]
    return links


def test_the_course_notebooks_link_to_each_other():
    """Guard against a check that cannot fail: the links this test opens exist."""
    links = _links_by_notebook()
    lectures = [k for k in links if k.startswith("notebooks/")]
    assert lectures, "no lecture notebooks found"
    missing = [k for k in lectures if not any("../exercises/" in link for link in links[k])]
    assert not missing, f"lecture notebooks without a link to their exercises: {missing}"
    back = [k for k in links if k.startswith("exercises/")
            and not any("../notebooks/" in link for link in links[k])]
    assert not back, f"exercise notebooks without a link back to their lecture: {back}"


# --------------------------------------------------------------------------- the server


def _make_lab_dry_run(my_course: Path | None = None, env: dict | None = None) -> str:
    make = shutil.which("make")
    if make is None:
        pytest.skip("make is not installed: cannot read how `make lab` starts JupyterLab")
    extra = [f"MY_COURSE={my_course}"] if my_course is not None else []
    return subprocess.run(
        [make, "--no-print-directory", "-n", "-s", "-B", "lab", "BIN=BIN", "STAMP=", *extra],
        cwd=ROOT, capture_output=True, text=True, check=True, env=env,
    ).stdout


def make_lab_says(my_course: Path | None = None, env: dict | None = None) -> list[str]:
    """What ``make lab`` echoes to the learner before JupyterLab starts (its ``echo`` lines)."""
    out = _make_lab_dry_run(my_course, env)
    return [" ".join(shlex.split(line)[1:]) for line in out.splitlines() if line.startswith("echo ")]


def make_lab_commands(my_course: Path | None = None, env: dict | None = None) -> tuple[list[str], list[list[str]]]:
    """What ``make lab`` runs (from ``make -n lab``), past the install step.

    Returns the arguments it passes to ``jupyter lab`` and the venv commands it runs
    first (``BIN/python -m rotlab.learner_copy ...``), each as an argument list starting
    with ``BIN/<program>``; the bytecode step (``compileall``) is left out. ``my_course``
    is passed as ``MY_COURSE`` (where the learner's copy goes); ``env`` is make's
    environment (whether a web browser can be started depends on it).
    """
    out = _make_lab_dry_run(my_course, env)
    lines = [line.split(" > ")[0] for line in out.splitlines()
             if line.startswith("BIN/") and "compileall" not in line]
    commands = [shlex.split(line) for line in lines]
    lab = [c for c in commands if c[:2] == ["BIN/jupyter", "lab"]]
    assert len(lab) == 1, f"`make -n lab` should run `jupyter lab` once:\n{out}"
    before = commands[: commands.index(lab[0])]
    return [a for a in lab[0][2:] if a != "--allow-root"], before


def make_lab_argv(my_course: Path | None = None) -> list[str]:
    return make_lab_commands(my_course)[0]


def _venv_program(name: str) -> str:
    """``BIN/<name>`` of ``make -n lab``: this environment's python, or its jupyter subcommand."""
    if name == "python":
        return sys.executable
    bindir = Path(sys.executable).parent
    exe = shutil.which(name, path=str(bindir)) or shutil.which(name)
    assert exe, f"`make lab` runs {name}, which is not installed"
    return exe


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class LabServer:
    """``jupyter lab`` with ``argv``, on 127.0.0.1, after the commands ``before``.

    With ``token=False`` the server makes its own token, as under ``make lab``, and prints it:
    :meth:`wait_ready` reads it from the address the server prints.
    """

    def __init__(self, argv: list[str], home: Path, before: list[list[str]] = (), *, token: bool = True,
                 env: dict | None = None):
        self.port = _free_port()
        self.token = secrets.token_hex(24) if token else None
        self.base = f"http://127.0.0.1:{self.port}"
        self.runtime = home / "runtime"
        self.log_path = home / "server.log"
        env = dict(os.environ if env is None else env)
        env.update(
            JUPYTER_RUNTIME_DIR=str(self.runtime),
            JUPYTER_CONFIG_DIR=str(home / "config"),
            JUPYTERLAB_SETTINGS_DIR=str(home / "settings"),
            JUPYTERLAB_WORKSPACES_DIR=str(home / "workspaces"),
            JUPYTER_DATA_DIR=str(home / "data"),  # the notebook signatures of `jupyter trust`
        )
        env.pop("JUPYTER_TOKEN", None)
        self.before_output = []
        for args in before:  # `python -m rotlab.learner_copy --course . --into ...`, as make runs it
            argv0 = _venv_program(args[0].removeprefix("BIN/"))
            if Path(argv0).name == "jupyter" and len(args) > 1:
                argv0, args = _venv_program(f"jupyter-{args[1]}"), args[1:]
            done = subprocess.run([argv0, *args[1:]], cwd=ROOT, env=env, capture_output=True, text=True)
            assert done.returncode == 0, f"`make lab` step {shlex.join(args)} failed:\n{done.stdout}{done.stderr}"
            self.before_output.append(done.stdout)
        cmd = [
            sys.executable, "-m", "jupyterlab", *argv,
            *([] if "--no-browser" in argv else ["--no-browser"]),  # `make lab` adds it where headless
            "--ServerApp.ip=127.0.0.1",
            f"--ServerApp.port={self.port}",
            "--ServerApp.port_retries=0",
            *([f"--IdentityProvider.token={self.token}"] if self.token else []),
        ]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            cmd.append("--allow-root")
        self.cmd = cmd
        self._log = open(self.log_path, "wb")
        self.proc = subprocess.Popen(
            cmd, cwd=ROOT, env=env, stdout=self._log, stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL, start_new_session=True,
        )

    def get(self, path: str, timeout=20) -> tuple[int, bytes]:
        req = urllib.request.Request(
            self.base + path, headers={"Authorization": f"token {self.token}"}
        )
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return r.status, r.read()
        except urllib.error.HTTPError as e:
            return e.code, e.read()

    def printed_urls(self) -> list[str]:
        """The server's own addresses (with a token) that it printed to the terminal."""
        return sorted(set(re.findall(rf"http://127\.0\.0\.1:{self.port}/\S*token=\w+", self.log())))

    def wait_ready(self) -> None:
        t0 = time.monotonic()
        while time.monotonic() - t0 < START_TIMEOUT:
            if self.proc.poll() is not None:
                pytest.fail(f"jupyter lab exited with code {self.proc.returncode}:\n{self.log()}")
            if self.token is None:
                urls = self.printed_urls()
                if not urls:
                    time.sleep(0.25)
                    continue
                self.token = urllib.parse.parse_qs(urllib.parse.urlsplit(urls[0]).query)["token"][0]
            try:
                if self.get("/api/status", timeout=2)[0] == 200:
                    return
            except (urllib.error.URLError, ConnectionError, OSError):
                pass
            time.sleep(0.25)
        pytest.fail(f"jupyter lab did not answer within {START_TIMEOUT} s:\n{self.log()}")

    def log(self) -> str:
        self._log.flush()
        return self.log_path.read_text(errors="replace")

    def stop(self) -> None:
        if self.proc.poll() is None:
            # Its own session and process group (start_new_session): no kernel was started.
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)
        self._log.close()


def _tracked_state() -> tuple[str, dict[str, bytes]]:
    """``git status --porcelain`` and the bytes of every course notebook in the repository."""
    status = ""
    if shutil.which("git") and (ROOT / ".git").exists():
        status = subprocess.run(["git", "status", "--porcelain", "--", *COURSE_DIRS], cwd=ROOT,
                                capture_output=True, text=True, check=True).stdout
    return status, {p.relative_to(ROOT).as_posix(): p.read_bytes() for p in _course_notebooks()}


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    home = tmp_path_factory.mktemp("make-lab")
    my_course = home / "my-course"
    tracked_before = _tracked_state()
    argv, before = make_lab_commands(my_course)
    server = LabServer(argv, home, before)
    server.my_course, server.tracked_before = my_course, tracked_before
    try:
        server.wait_ready()
        yield server
    finally:
        server.stop()


@pytest.mark.kernel
def test_make_lab_serves_the_learners_copy(lab):
    assert any("rotlab.learner_copy" in " ".join(c) for c in make_lab_commands(lab.my_course)[1]), (
        "`make lab` should make the learner's copy (python -m rotlab.learner_copy) before serving it")
    assert f"--ServerApp.root_dir={lab.my_course}" in lab.cmd, lab.cmd
    status, body = lab.get("/api/contents/?content=1")
    assert status == 200, status
    names = {item["name"] for item in json.loads(body)["content"]}
    assert set(COURSE_DIRS) <= names, f"`make lab` should serve the learner's copy; its root lists {sorted(names)}"
    assert "solutions" not in names and "rotlab" not in names, (
        f"`make lab` serves the repository, not the learner's copy: {sorted(names)}")
    copied = sorted(p.relative_to(lab.my_course).as_posix() for d in COURSE_DIRS
                    for p in (lab.my_course / d).glob("*.ipynb"))
    assert copied == sorted(p.relative_to(ROOT).as_posix() for p in _course_notebooks())
    assert "Made your own copy of the course" in "".join(lab.before_output), lab.before_output


@pytest.mark.kernel
def test_saving_through_the_server_leaves_the_tracked_files_unchanged(lab):
    """Save a lecture and an exercise notebook as JupyterLab autosaves them: they land in the copy."""
    saved = {}
    for path in (FIRST_NOTEBOOK, _course_notebooks()[-1].relative_to(ROOT).as_posix()):
        status, body = lab.get(f"/api/contents/{path}?content=1&type=notebook")
        assert status == 200, (path, status)
        model = json.loads(body)
        marker = f"# saved by test_serve {secrets.token_hex(4)}"
        model["content"]["cells"].append({"cell_type": "code", "source": marker, "metadata": {},
                                          "outputs": [], "execution_count": None, "id": "zz-test-serve"})
        req = urllib.request.Request(
            lab.base + "/api/contents/" + urllib.parse.quote(path), method="PUT",
            data=json.dumps({"type": "notebook", "format": "json", "content": model["content"]}).encode(),
            headers={"Authorization": f"token {lab.token}", "Content-Type": "application/json"})
        with urllib.request.urlopen(req, timeout=30) as r:
            assert r.status == 200, (path, r.status)
        saved[path] = marker
    for path, marker in saved.items():
        assert marker in (lab.my_course / path).read_text(encoding="utf-8"), f"{path}: not saved into the copy"
    status_before, bytes_before = lab.tracked_before
    status_after, bytes_after = _tracked_state()
    assert status_after == status_before, f"git status changed:\nbefore:\n{status_before}\nafter:\n{status_after}"
    changed = [p for p in bytes_before if bytes_after.get(p) != bytes_before[p]]
    assert not changed, f"saving through `make lab`'s server changed tracked course files: {changed}"
    assert not any(marker in data.decode("utf-8", "replace") for data in bytes_after.values()
                   for marker in saved.values())


def _put_notebook(lab, path: str, content: dict) -> None:
    req = urllib.request.Request(
        lab.base + "/api/contents/" + urllib.parse.quote(path), method="PUT",
        data=json.dumps({"type": "notebook", "format": "json", "content": content}).encode(),
        headers={"Authorization": f"token {lab.token}", "Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=30) as r:
        assert r.status == 200, r.status


@pytest.mark.kernel
def test_the_server_saves_widget_outputs_as_their_fallback(lab):
    """issue 28: autosaved with its widget views, a learner's notebook reopened as "model not found"."""
    path = FIRST_NOTEBOOK
    status, body = lab.get(f"/api/contents/{path}?content=1&type=notebook")
    assert status == 200, (path, status)
    original = json.loads(body)["content"]
    content = json.loads(body)["content"]
    view = "application/vnd.jupyter.widget-view+json"
    fallback = "<rotlab explorer: run this cell to see it (widgets show only while the kernel runs)>"
    # trusted, as JupyterLab marks a cell the learner ran (untrusted, the server warns on save)
    content["cells"].append({"cell_type": "code", "source": "explorer", "metadata": {"trusted": True}, "execution_count": 3,
                             "id": "zz-widget-view", "outputs": [{
                                 "output_type": "execute_result", "execution_count": 3, "metadata": {},
                                 "data": {"text/plain": fallback,
                                          view: {"version_major": 2, "version_minor": 0, "model_id": "f00d"}}}]})
    content["metadata"]["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    try:
        _put_notebook(lab, path, content)
        saved = json.loads((lab.my_course / path).read_text(encoding="utf-8"))
    finally:  # as it was: later tests open it
        _put_notebook(lab, path, original)
    out = [c for c in saved["cells"] if c.get("id") == "zz-widget-view"][0]["outputs"][0]
    assert view not in out["data"], "the server saved a widget view: it reopens as 'model not found'"
    assert "".join(out["data"]["text/plain"]) == fallback and out["metadata"].get("rotlab_widget") is True, out
    assert "widgets" not in saved["metadata"]
    assert not any(view in o.get("data", {}) for c in saved["cells"] for o in c.get("outputs", []))


FIRST_PAGE = f"/lab/tree/{FIRST_NOTEBOOK}"


def _opened_page(runtime: Path) -> str:
    """The address in the page jupyter_server writes for the browser to open (jpserver-<pid>-open.html)."""
    t0, pages = time.monotonic(), []
    while not pages and time.monotonic() - t0 < 20:
        pages = [p for p in runtime.glob("jpserver-*-open.html") if "file-to-run" not in p.name]
        time.sleep(0.2)
    assert pages, f"jupyter lab wrote no jpserver-*-open.html in {runtime}"
    return re.search(r'url=([^"]+)"', pages[0].read_text()).group(1)


@pytest.mark.kernel
def test_make_lab_opens_notebook_1(lab):
    # jupyter_server writes the page it opens in the browser (--no-browser or not) to
    # jpserver-<pid>-open.html in the runtime directory: JupyterLab's landing page.
    url = _opened_page(lab.runtime)
    path = urllib.parse.urlsplit(url).path
    assert path == FIRST_PAGE, f"`make lab` opens {url}, not {FIRST_NOTEBOOK}"
    status, _ = lab.get(path)
    assert status == 200, f"the page `make lab` opens ({path}) answers {status}"
    status, _ = lab.get(f"/api/contents/{FIRST_NOTEBOOK}?content=0")
    assert status == 200, f"{FIRST_NOTEBOOK}: contents API answers {status}"


def _headless_env() -> dict:
    """This environment without a display or a $BROWSER: no web browser for Python to start."""
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "BROWSER")}
    probe = subprocess.run([sys.executable, "-c", "import webbrowser; webbrowser.get()"], env=env,
                           capture_output=True)
    if probe.returncode == 0:
        pytest.skip("a web browser (a console one?) can be started here even without a display")
    return env


_OPEN_IN_CHROMIUM = r"""
() => {
  const tab = document.querySelector('#jp-main-dock-panel .lm-TabBar-tab.jp-mod-current .lm-TabBar-tabLabel');
  const panel = [...document.querySelectorAll('.jp-NotebookPanel')].find(p => !p.classList.contains('lm-mod-hidden'));
  const launcher = [...document.querySelectorAll('.jp-Launcher')].filter(l => l.offsetParent !== null);
  const first = panel && panel.querySelector('.jp-Cell .jp-RenderedMarkdown h1');
  const tools = panel ? [...panel.querySelectorAll('.jp-Toolbar-item')].map(t => t.textContent.trim()) : [];
  return {tab: tab ? tab.textContent : null, heading: first ? first.textContent : null,
          launchers: launcher.length, title: document.title, notebook7: tools.includes('Notebook')};
}
"""


def _open_in_chromium(url: str, shot: Path) -> dict:
    """Open ``url`` in Debian's Chromium (Playwright), wait for notebook 1's heading; what is shown."""
    from playwright.sync_api import sync_playwright

    chromium = os.environ.get("ROTLAB_CHROMIUM", "/usr/bin/chromium")
    if not Path(chromium).exists():
        pytest.fail(f"no Chromium at {chromium} (sudo apt-get install chromium)")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=[
            "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader", "--disable-quic",
            "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync"])
        try:
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            page.goto(url, wait_until="domcontentloaded", timeout=90_000)
            try:
                page.wait_for_selector(".jp-NotebookPanel .jp-RenderedMarkdown h1", timeout=90_000)
            except Exception:  # noqa: BLE001 - say what opened instead
                pass
            page.wait_for_timeout(1500)
            seen = page.evaluate(_OPEN_IN_CHROMIUM)
            seen["url"] = page.url
            page.screenshot(path=str(shot))
            return seen
        finally:
            browser.close()


@pytest.mark.browser
@pytest.mark.kernel
def test_headless_make_lab_prints_notebook_1s_address_which_opens_notebook_1(tmp_path):
    """issue 28: headless, `make lab` printed ".../lab?token=...", the Launcher, and "No web browser found".

    The server is started from `make -n lab`'s own lines in an environment with no web browser
    to start (no display, no $BROWSER), with the token it makes itself, as a learner's is. The
    address it prints is read from its terminal output and opened in Chromium: notebook 1 is
    the tab that opens, not the Launcher.
    """
    from concurrent.futures import ThreadPoolExecutor

    env = _headless_env()
    my_course = tmp_path / "my-course"
    said = make_lab_says(my_course, env)
    argv, before = make_lab_commands(my_course, env)
    assert "--no-browser" in argv, f"headless, `make lab` should start JupyterLab with --no-browser: {argv}"
    sentence = [line for line in said if "no web browser" in line.lower()]
    assert sentence and FIRST_PAGE in sentence[0], f"`make lab` does not say where to open notebook 1: {said}"
    server = LabServer(argv, tmp_path, before, token=False, env=env)
    try:
        server.wait_ready()
        log = server.log()
        assert "No web browser found" not in log, log
        urls = server.printed_urls()
        assert urls, f"the server printed no address with its token:\n{log}"
        paths = {urllib.parse.urlsplit(u).path for u in urls}
        assert paths == {FIRST_PAGE}, f"`make lab` prints {urls}, not notebook 1's address {FIRST_PAGE}"
        assert urllib.parse.urlsplit(_opened_page(server.runtime)).path == FIRST_PAGE
        shot = ARTIFACTS / "make-lab-headless-first-page.png"
        shot.parent.mkdir(parents=True, exist_ok=True)
        # In a thread of its own: another test of the session may hold Playwright's sync API in this one.
        with ThreadPoolExecutor(1) as pool:
            seen = pool.submit(_open_in_chromium, urls[0], shot).result()
        assert seen["tab"] == Path(FIRST_NOTEBOOK).name and seen["launchers"] == 0, (
            f"the printed address opens {seen}, not notebook 1 (screenshot {shot})")
        assert seen["heading"] and seen["heading"].startswith("1 · Keyframing"), seen
        # Notebook 7 (a runtime dependency): the same server serves it, and the toolbar opens it.
        assert seen["notebook7"], f"no 'Notebook' button in notebook 1's toolbar (screenshot {shot})"
        status, _ = server.get("/tree/notebooks")
        assert status == 200, f"`make lab`'s server does not serve Notebook 7 (/tree): HTTP {status}"
    finally:
        status, body = server.get("/api/sessions") if server.token else (0, b"[]")
        for session in json.loads(body) if status == 200 else []:  # the kernel the page started
            urllib.request.urlopen(urllib.request.Request(
                server.base + f"/api/sessions/{session['id']}", method="DELETE",
                headers={"Authorization": f"token {server.token}"}), timeout=60).close()
        server.stop()


@pytest.mark.parametrize(
    "notebook", [p.relative_to(ROOT).as_posix() for p in _course_notebooks()]
)
@pytest.mark.kernel
def test_every_link_opens_through_the_server(lab, notebook):
    links = _links_by_notebook()[notebook]
    failures = []
    for link in links:
        target = urllib.parse.unquote(urllib.parse.urlsplit(link).path)
        path = posixpath.normpath(posixpath.join(posixpath.dirname(notebook), target))
        if path.startswith(".."):
            failures.append(f"{link!r} points outside the course ({path})")
            continue
        status, body = lab.get("/api/contents/" + urllib.parse.quote(path) + "?content=0")
        if status != 200:
            reason = body.decode(errors="replace")[:200]
            failures.append(f"{link!r} -> /api/contents/{path}: HTTP {status} {reason}")
    assert not failures, f"{notebook}: broken link(s) under `make lab`:\n  " + "\n  ".join(failures)


def _run_in_kernel(lab, kernel_id: str, code: str, timeout=60.0) -> str:
    """Execute ``code`` through the server's websocket, as JupyterLab does; return its stdout."""
    import asyncio
    import uuid

    from tornado.httpclient import HTTPRequest
    from tornado.websocket import websocket_connect

    async def run():
        url = f"ws://127.0.0.1:{lab.port}/api/kernels/{kernel_id}/channels?session_id={uuid.uuid4().hex}"
        ws = await websocket_connect(
            HTTPRequest(url, headers={"Authorization": f"token {lab.token}"}, connect_timeout=20)
        )
        msg_id = uuid.uuid4().hex
        await ws.write_message(json.dumps({
            "header": {"msg_id": msg_id, "username": "test", "session": uuid.uuid4().hex,
                       "msg_type": "execute_request", "version": "5.3"},
            "parent_header": {}, "metadata": {}, "channel": "shell",
            "content": {"code": code, "silent": False, "store_history": False,
                        "user_expressions": {}, "allow_stdin": False},
        }))
        out, deadline = [], time.monotonic() + timeout
        while time.monotonic() < deadline:
            raw = await asyncio.wait_for(ws.read_message(), deadline - time.monotonic())
            if raw is None:
                break
            msg = json.loads(raw)
            if msg.get("parent_header", {}).get("msg_id") != msg_id:
                continue
            if msg["msg_type"] == "stream":
                out.append(msg["content"]["text"])
            if msg["msg_type"] == "status" and msg["content"]["execution_state"] == "idle":
                break
        ws.close()
        return "".join(out)

    # In a thread of its own: another test of the session (Playwright's sync API, in
    # tests/browser) may have left an event loop running in this one, where asyncio.run refuses.
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(1) as pool:
        return pool.submit(lambda: asyncio.run(run())).result()


@pytest.mark.kernel
def test_make_lab_runs_a_notebook_and_prints_no_warning_nor_anything_from_nbgrader(lab):
    """Open notebook 1 and its kernel as JupyterLab does, run a cell, then read the terminal."""
    status, _ = lab.get(f"/api/contents/{FIRST_NOTEBOOK}?content=1&type=notebook")
    assert status == 200, status
    body = json.dumps({"path": FIRST_NOTEBOOK, "type": "notebook", "name": "",
                       "kernel": {"name": "python3"}}).encode()
    req = urllib.request.Request(
        lab.base + "/api/sessions", data=body, method="POST",
        headers={"Authorization": f"token {lab.token}", "Content-Type": "application/json"},
    )
    with urllib.request.urlopen(req, timeout=60) as r:
        session = json.loads(r.read())
    try:
        out = _run_in_kernel(lab, session["kernel"]["id"], "print(6 * 7)")
        assert out.strip() == "42", f"the kernel did not run a cell through the server: {out!r}"
    finally:
        urllib.request.urlopen(urllib.request.Request(
            lab.base + f"/api/sessions/{session['id']}", method="DELETE",
            headers={"Authorization": f"token {lab.token}"}), timeout=60).close()
    time.sleep(1.0)  # let the kernel's shutdown reach the log
    log = lab.log()
    assert "Jupyter Server" in log and "is running at" in log, log
    bad = [
        line for line in log.splitlines()
        if re.match(r"\[(W|E) ", line) or "nbgrader" in line.lower() or "warning" in line.lower()
        or "error" in line.lower()
    ]
    assert not bad, "`make lab` prints warnings or nbgrader output:\n" + "\n".join(bad)
