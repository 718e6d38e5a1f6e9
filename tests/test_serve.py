"""`make lab` serves the whole course, and every link in it opens.

The server is started exactly the way ``make lab`` starts it: the commands are
read from ``make -n lab`` (so the Makefile and this test cannot drift apart): its
``jupyter trust`` step, then ``jupyter lab`` with the same arguments, run from the
repository root with this environment's JupyterLab, headless (``--no-browser``),
on a free port on 127.0.0.1 with a random token, with its own Jupyter config,
data and runtime directories. Then:

* the file ``make lab`` opens first is notebook 1, and the server serves it;
* every relative link in every lecture and exercise notebook (markdown links and
  HTML ``href``s, e.g. "Exercises: ../exercises/01_keyframing.ipynb") is fetched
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


def make_lab_commands() -> tuple[list[str], list[list[str]]]:
    """What ``make lab`` runs (from ``make -n lab``), past the install step.

    Returns the arguments it passes to ``jupyter lab`` and the other ``jupyter``
    commands it runs first (``jupyter trust``), each as an argument list after
    ``jupyter``.
    """
    make = shutil.which("make")
    if make is None:
        pytest.skip("make is not installed: cannot read how `make lab` starts JupyterLab")
    out = subprocess.run(
        [make, "--no-print-directory", "-n", "-s", "-B", "lab", "BIN=BIN", "STAMP=",
         "TRUST_STAMP=" + str(Path(os.devnull))],
        cwd=ROOT, capture_output=True, text=True, check=True,
    ).stdout
    lines = [line.split(" > ")[0] for line in out.splitlines() if line.startswith("BIN/jupyter ")]
    commands = [shlex.split(line) for line in lines]
    lab = [c for c in commands if c[1] == "lab"]
    assert len(lab) == 1, f"`make -n lab` should run `jupyter lab` once:\n{out}"
    before = [c[1:] for c in commands[: commands.index(lab[0])]]
    return [a for a in lab[0][2:] if a != "--allow-root"], before


def make_lab_argv() -> list[str]:
    return make_lab_commands()[0]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class LabServer:
    def __init__(self, argv: list[str], home: Path, before: list[list[str]] = ()):
        self.port = _free_port()
        self.token = secrets.token_hex(24)
        self.base = f"http://127.0.0.1:{self.port}"
        self.runtime = home / "runtime"
        self.log_path = home / "server.log"
        env = dict(os.environ)
        env.update(
            JUPYTER_RUNTIME_DIR=str(self.runtime),
            JUPYTER_CONFIG_DIR=str(home / "config"),
            JUPYTERLAB_SETTINGS_DIR=str(home / "settings"),
            JUPYTERLAB_WORKSPACES_DIR=str(home / "workspaces"),
            JUPYTER_DATA_DIR=str(home / "data"),  # the notebook signatures of `jupyter trust`
        )
        env.pop("JUPYTER_TOKEN", None)
        bindir = Path(sys.executable).parent
        for args in before:  # e.g. `jupyter trust notebooks/*.ipynb ...`, as make runs it
            exe = shutil.which(f"jupyter-{args[0]}", path=str(bindir)) or shutil.which(f"jupyter-{args[0]}")
            assert exe, f"`make lab` runs `jupyter {args[0]}`, which is not installed"
            subprocess.run([exe, *args[1:]], cwd=ROOT, env=env, check=True, capture_output=True)
        cmd = [
            sys.executable, "-m", "jupyterlab", *argv,
            "--no-browser",
            "--ServerApp.ip=127.0.0.1",
            f"--ServerApp.port={self.port}",
            "--ServerApp.port_retries=0",
            f"--IdentityProvider.token={self.token}",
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

    def wait_ready(self) -> None:
        t0 = time.monotonic()
        while time.monotonic() - t0 < START_TIMEOUT:
            if self.proc.poll() is not None:
                pytest.fail(f"jupyter lab exited with code {self.proc.returncode}:\n{self.log()}")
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


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    argv, before = make_lab_commands()
    server = LabServer(argv, tmp_path_factory.mktemp("make-lab"), before)
    try:
        server.wait_ready()
        yield server
    finally:
        server.stop()


def test_make_lab_serves_the_repository_root(lab):
    status, body = lab.get("/api/contents/?content=1")
    assert status == 200, status
    names = {item["name"] for item in json.loads(body)["content"]}
    assert {"notebooks", "exercises", "solutions"} <= names, (
        f"`make lab` should serve the repository root; its root lists {sorted(names)}"
    )


def test_make_lab_opens_notebook_1(lab):
    # jupyter_server writes the page it would open in the browser (--no-browser or
    # not) to jpserver-file-to-run-<pid>-open.html in the runtime directory.
    t0 = time.monotonic()
    pages = []
    while not pages and time.monotonic() - t0 < 20:
        pages = list(lab.runtime.glob("jpserver-file-to-run-*-open.html"))
        time.sleep(0.2)
    assert pages, (
        "`make lab` opens no file: jupyter lab wrote no jpserver-file-to-run-*-open.html "
        f"(command: {shlex.join(lab.cmd)})"
    )
    url = re.search(r'url=([^"]+)"', pages[0].read_text()).group(1)
    path = urllib.parse.urlsplit(url).path
    assert path == f"/lab/tree/{FIRST_NOTEBOOK}", f"`make lab` opens {url}, not {FIRST_NOTEBOOK}"
    status, _ = lab.get(path)
    assert status == 200, f"the page `make lab` opens ({path}) answers {status}"
    status, _ = lab.get(f"/api/contents/{FIRST_NOTEBOOK}?content=0")
    assert status == 200, f"{FIRST_NOTEBOOK}: contents API answers {status}"


@pytest.mark.parametrize(
    "notebook", [p.relative_to(ROOT).as_posix() for p in _course_notebooks()]
)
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
