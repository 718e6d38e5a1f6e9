"""Fixtures for the real-browser tests: one Jupyter server, one Chromium.

The server is ``jupyter lab`` on 127.0.0.1 with a random token on a free port,
serving a temporary copy of ``notebooks/`` and ``exercises/`` (JupyterLab
autosaves, and the tests must never touch the committed notebooks), with
strict exercise checks off, as in a learner's ``make lab``. The same server also serves
Notebook 7 (``/tree``, ``/notebooks/...``): the ``notebook`` package is a
server extension that ``jupyter lab`` loads.

Chromium is Debian's ``/usr/bin/chromium`` driven by Playwright for Python
(Playwright's own browser download is not used). If it cannot start, every
browser test fails with a message saying so; nothing is skipped.

Both are started once per session and stopped by their own PIDs in fixture
finalizers, even when a test fails: kernels run in sessions of their own
(jupyter_client starts them with ``start_new_session``), so they are
collected as the server's child processes and killed one by one, and the
server's own process group is killed after them.

Artifacts (git-ignored) go to ``artifacts/browser/``: the server log, one
screenshot per notebook and frontend, and ``timings.json``.
"""

from __future__ import annotations

import asyncio
import base64
import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from jupyter_page import (  # noqa: F401
    ARTIFACTS, TIMINGS, exercises_dir, lecture_notebooks, notebooks_dir,
)

CHROMIUM = os.environ.get("ROTLAB_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--enable-unsafe-swiftshader",  # WebGL by SwiftShader (software), for the 3D scenes
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
SERVER_START_TIMEOUT = 90  # seconds; the machine is shared


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "browser: drives a real Chromium against a Jupyter server (slow)"
    )


def pytest_collection_modifyitems(config, items):
    here = Path(__file__).parent
    for item in items:
        if here in Path(str(item.fspath)).parents:
            item.add_marker(pytest.mark.browser)


# --------------------------------------------------------------------------- timings

def pytest_terminal_summary(terminalreporter):
    if not TIMINGS:
        return
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    (ARTIFACTS / "timings.json").write_text(json.dumps(TIMINGS, indent=2) + "\n")
    tr = terminalreporter
    tr.section("browser timings (seconds from run-all)")
    tr.write_line(
        f"{'notebook':<36} {'widgets':>7} {'rendered':>9} {'run-all done':>13}  keys"
    )
    for key, t in sorted(TIMINGS.items()):
        tr.write_line(
            f"{key:<36} {t.get('widgets', '-'):>7} "
            f"{_fmt(t.get('widgets_rendered_s')):>9} {_fmt(t.get('run_all_done_s')):>13}  "
            + ",".join(t.get("keys", []))
        )


def _fmt(x):
    return "-" if x is None else f"{x:.1f}"


# --------------------------------------------------------------------------- server


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _write_settings(settings_dir: Path) -> None:
    """User-settings overrides for a quiet, deterministic UI."""
    files = {
        # The news / update toast can cover cells.
        "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
            "fetchNews": "false",
            "checkForUpdates": False,
        },
        # Autosave is harmless on the copy, but there is no reason to write.
        "@jupyterlab/docmanager-extension/plugin.jupyterlab-settings": {
            "autosave": False,
        },
    }
    for rel, content in files.items():
        path = settings_dir / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(content))


class JupyterServer:
    def __init__(self, root: Path, workdir: Path):
        self.root = root
        self.port = _free_port()
        self.token = secrets.token_hex(24)
        self.base = f"http://127.0.0.1:{self.port}"
        # one log per pytest-xdist worker (`make test` runs two): both servers would write one file
        worker = os.environ.get("PYTEST_XDIST_WORKER", "")
        self.log_path = ARTIFACTS / (f"server-{worker}.log" if worker else "server.log")
        self.kernels: dict = {}  # pid -> psutil.Process
        settings = workdir / "settings"
        _write_settings(settings)
        # Notebook signatures (trust) in a database and with a secret of this server's own: a
        # notebook a test trusts or saves is not signed in the user's nbsignatures.db (so it
        # opens untrusted again elsewhere), and a test can sign a copy as this server's
        # (``sign``: what a learner's own copy is, since rotlab.learner_copy and JupyterLab
        # sign what they write).
        self.notary_db = workdir / "nbsignatures.db"
        self.notary_secret = workdir / "notebook_secret"
        self.notary_secret.write_bytes(base64.encodebytes(os.urandom(1024)))
        self.notary_secret.chmod(0o600)
        env = dict(os.environ)
        env.update(
            JUPYTERLAB_SETTINGS_DIR=str(settings),
            JUPYTERLAB_WORKSPACES_DIR=str(workdir / "workspaces"),
            JUPYTER_RUNTIME_DIR=str(workdir / "runtime"),
            JUPYTER_CONFIG_DIR=str(workdir / "config"),
            PYDEVD_DISABLE_FILE_VALIDATION="1",
        )
        env.pop("JUPYTER_TOKEN", None)
        # A learner's server (``make lab``): exercise checks report, never raise. The root
        # conftest turns strict checks on for the test session; the lecture notebooks call
        # no check, so this only matters to the exercise notebooks' kernels.
        env.pop("ROTLAB_STRICT_CHECKS", None)
        cmd = [
            sys.executable, "-m", "jupyterlab",
            "--no-browser",
            "--ServerApp.ip=127.0.0.1",
            f"--ServerApp.port={self.port}",
            "--ServerApp.port_retries=0",
            f"--IdentityProvider.token={self.token}",
            f"--ServerApp.root_dir={root}",
            "--LabApp.expose_app_in_browser=True",
            "--JupyterNotebookApp.expose_app_in_browser=True",
            f"--NotebookNotary.db_file={self.notary_db}",
            f"--NotebookNotary.secret_file={self.notary_secret}",
            # As `make lab` runs it: a notebook is saved with each widget output as its text
            # fallback (a saved widget view reopens as "Error displaying widget: model not found").
            "--ContentsManager.pre_save_hook=rotlab.learner_copy.pre_save_hook",
        ]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            cmd.append("--allow-root")
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        self._log = open(self.log_path, "wb")
        self.proc = subprocess.Popen(
            cmd, cwd=root, env=env, stdout=self._log, stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL, start_new_session=True,
        )

    # REST helpers ------------------------------------------------------------
    def api(self, method: str, path: str, body=None, timeout=10):
        req = urllib.request.Request(
            f"{self.base}{path}",
            method=method,
            data=None if body is None else json.dumps(body).encode(),
            headers={"Authorization": f"token {self.token}", "Content-Type": "application/json"},
        )
        with urllib.request.urlopen(req, timeout=timeout) as r:
            data = r.read()
        return json.loads(data) if data else None

    def wait_ready(self) -> float:
        t0 = time.monotonic()
        while time.monotonic() - t0 < SERVER_START_TIMEOUT:
            if self.proc.poll() is not None:
                raise RuntimeError(
                    f"jupyter lab exited with code {self.proc.returncode}:\n{self.log_tail()}"
                )
            try:
                self.api("GET", "/api/status", timeout=2)
                return time.monotonic() - t0
            except (urllib.error.URLError, ConnectionError, OSError):
                time.sleep(0.25)
        raise RuntimeError(
            f"jupyter lab did not answer within {SERVER_START_TIMEOUT} s:\n{self.log_tail()}"
        )

    def log_tail(self, n=40) -> str:
        try:
            self._log.flush()
            return "\n".join(self.log_path.read_text(errors="replace").splitlines()[-n:])
        except OSError:
            return "(no log)"

    def sign(self, path: Path) -> None:
        """Sign the notebook file ``path`` for this server: it opens trusted."""
        import nbformat
        from nbformat.sign import NotebookNotary

        nb = nbformat.read(str(path), as_version=4)
        notary = NotebookNotary(db_file=str(self.notary_db), secret_file=str(self.notary_secret))
        notary.sign(nb)
        notary.store.close()

    def url(self, path: str) -> str:
        sep = "&" if "?" in path else "?"
        return f"{self.base}{path}{sep}token={self.token}"

    def remember_kernels(self) -> None:
        """Record the kernels (the server's child processes) started so far.

        psutil.Process objects, not bare PIDs: psutil refuses to signal a PID
        that has since been reused by another process.
        """
        try:
            import psutil

            for child in psutil.Process(self.proc.pid).children(recursive=True):
                self.kernels.setdefault(child.pid, child)
        except Exception:
            pass

    def delete_sessions(self) -> None:
        """Shut down every session (and its kernel): stale widgets otherwise."""
        self.remember_kernels()
        try:
            for s in self.api("GET", "/api/sessions"):
                try:
                    self.api("DELETE", f"/api/sessions/{s['id']}", timeout=20)
                except Exception:
                    pass
            for k in self.api("GET", "/api/kernels"):
                try:
                    self.api("DELETE", f"/api/kernels/{k['id']}", timeout=20)
                except Exception:
                    pass
        except Exception:
            pass

    def stop(self) -> None:
        self.remember_kernels()
        if self.proc.poll() is None:
            self.delete_sessions()
        # Kernels live in their own sessions: kill each by its PID.
        _kill_processes(list(self.kernels.values()))
        # Then the server's own process group (its pgid is its pid).
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                try:
                    os.killpg(self.proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                self.proc.wait(timeout=10)
        self._log.close()


def _kill_processes(procs) -> None:
    """SIGTERM, then SIGKILL after 5 s, each process that is still the one we saw."""
    if not procs:
        return
    import psutil

    alive = []
    for p in procs:
        try:
            if p.is_running():  # False if the PID now belongs to another process
                p.terminate()
                alive.append(p)
        except psutil.Error:
            pass
    _, still = psutil.wait_procs(alive, timeout=5)
    for p in still:
        try:
            p.kill()
        except psutil.Error:
            pass


@pytest.fixture(scope="session")
def notebook_root(tmp_path_factory) -> Path:
    """A temporary copy of ``notebooks/`` and ``exercises/`` (the server's root is their parent)."""
    src = notebooks_dir()
    root = tmp_path_factory.mktemp("browser-root")
    ignore = shutil.ignore_patterns(".ipynb_checkpoints")
    shutil.copytree(src, root / "notebooks", ignore=ignore)
    shutil.copytree(exercises_dir(), root / "exercises", ignore=ignore)
    return root


@pytest.fixture(scope="session")
def jupyter_server(notebook_root, tmp_path_factory):
    server = JupyterServer(notebook_root, tmp_path_factory.mktemp("jupyter-home"))
    try:
        server.startup_s = server.wait_ready()
    except Exception as exc:
        server.stop()
        pytest.fail(f"Could not start jupyter lab: {exc}", pytrace=False)
    yield server
    server.stop()


# --------------------------------------------------------------------------- browser


@pytest.fixture(scope="session")
def browser():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as exc:  # pragma: no cover - a missing test dependency
        pytest.fail(
            f"Playwright for Python is not installed ({exc}); "
            "install the test extra: pip install -e '.[test]'",
            pytrace=False,
        )
    # Another file's sync Playwright may be running in this process already (tests/test_site.py has its own
    # browser; under `make test`'s two pytest-xdist workers the files' order differs): its loop is then this
    # thread's "running loop", and a second sync_playwright() refuses ("Sync API inside the asyncio loop")
    # though no loop runs here. Clear the marker for the browser's lifetime, as test_site does; put it back after.
    stale = asyncio.events._get_running_loop()
    asyncio.events._set_running_loop(None)
    pw = sync_playwright().start()
    try:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
    except Exception as exc:
        pw.stop()
        asyncio.events._set_running_loop(stale)
        pytest.fail(
            f"Chromium could not start from {CHROMIUM}: {str(exc).splitlines()[0]}\n"
            "The browser tests need Debian's chromium (apt-get install -y chromium "
            "chromium-driver; .ci/run installs it when it is missing). "
            "Playwright's own browser download is not used.",
            pytrace=False,
        )
    yield b
    try:
        b.close()
    finally:
        pw.stop()
        asyncio.events._set_running_loop(stale)


@pytest.fixture
def page(browser, jupyter_server):
    """A fresh page (own context: no shared storage) and no leftover kernels."""
    jupyter_server.delete_sessions()
    context = browser.new_context(viewport={"width": 1280, "height": 900}, device_scale_factor=1)
    pg = context.new_page()
    pg.console_errors = []
    pg.on("pageerror", lambda err: pg.console_errors.append(str(err)))
    pg.requests = []  # every URL the page asked for (the scenes load nothing from outside)
    pg.on("request", lambda req: pg.requests.append(req.url))
    yield pg
    try:
        context.close()
    finally:
        jupyter_server.delete_sessions()
