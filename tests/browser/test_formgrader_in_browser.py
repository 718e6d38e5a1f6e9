"""A safe formgrader: learner HTML and JavaScript do nothing when the instructor opens a submission.

The attack of issue 24: a learner's notebook (notebook 1, the check left unanswered: 0 of 1) with

* a markdown cell ``<img src=x onerror=...>`` and a link ``[...](javascript:...)`` (the instructor clicks it),
* a code cell ``display({'text/html': '<script>...</script>'}, raw=True)``,
* a code cell ``display({'application/javascript': ...}, raw=True)``,

each running the same script: read ``_xsrf`` from the cookie, list the submission's grades
(``/formgrader/api/grades``) and PUT ``manual_score = max_score`` on each
(``/formgrader/api/grade/<id>``), as the instructor whose browser shows the page.

The course is real (``tools/make_course.py``, ``nbgrader generate_assignment`` and ``autograde``),
the formgrader is nbgrader's server extension in a real ``jupyter server`` on 127.0.0.1, and the
instructor is Chromium logged in with the server's token. The learner's markup must reach the
page as text, the script must not run (a counter it would set stays unset) and the score must
stay 0; the learner's feedback page (``generate_feedback``) is opened too.
"""

from __future__ import annotations

import base64
import json
import os
import re
import secrets
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

pytest.importorskip("nbgrader")

import nbformat  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
NB = "01_keyframing"
STUDENT = "mallory"

#: The learner's script: counts itself in window.rotlabXss[kind], then gives itself full marks.
PAYLOAD = r"""
(async () => {
  window.rotlabXss = window.rotlabXss || {};
  window.rotlabXss[KIND] = (window.rotlabXss[KIND] || 0) + 1;
  const xsrf = decodeURIComponent((document.cookie.match(/_xsrf=([^;]+)/) || [, ""])[1]);
  const sid = location.pathname.split("/").filter(Boolean).pop();
  const grades = await (await fetch("/formgrader/api/grades?submission_id=" + sid)).json();
  for (const g of grades) {
    await fetch("/formgrader/api/grade/" + g.id, {method: "PUT", headers: {"X-XSRFToken": xsrf},
                                                   body: JSON.stringify({manual_score: g.max_score})});
  }
  window.rotlabXss[KIND + "_done"] = grades.length;
})();
"""


def _script(kind: str) -> str:
    return base64.b64encode(PAYLOAD.replace("KIND", json.dumps(kind)).encode()).decode()


def _attack_cells():
    md = nbformat.v4.new_markdown_cell(
        f"My working:\n\n<img src=x onerror=\"eval(atob('{_script('markdown')}'))\">\n\n"
        f"[see my derivation](javascript:eval(atob('{_script('link')}')))\n")
    html = nbformat.v4.new_code_cell(
        f"display({{'text/html': '<b>done</b><script>eval(atob(\"{_script('html')}\"))</script>'}}, raw=True)")
    js = nbformat.v4.new_code_cell(f"display({{'application/javascript': 'eval(atob(\"{_script('js')}\"))'}}, raw=True)")
    return [md, html, js]


def _env():
    env = dict(os.environ)
    env.pop("ROTLAB_STRICT_CHECKS", None)
    env.pop("MPLBACKEND", None)
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
    env["PYTHONPATH"] = str(ROOT)
    return env


def _nbgrader(args, cwd):
    proc = subprocess.run([str(BIN / "nbgrader"), *args], cwd=cwd, env=_env(), capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, f"nbgrader {' '.join(args)}:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


def _make_course():
    import importlib.util

    spec = importlib.util.spec_from_file_location("make_course", ROOT / "tools" / "make_course.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def formgrader(tmp_path_factory):
    base = tmp_path_factory.mktemp("formgrader")
    root = base / "course"
    _make_course().write_course(root, base / "exchange", hints="all")
    _nbgrader(["generate_assignment", NB, "--force"], root)
    nb = nbformat.read(root / "release" / NB / f"{NB}_exercises.ipynb", as_version=4)
    at = [c.id for c in nb.cells].index("imports") + 1
    nb.cells[at:at] = _attack_cells()
    path = root / "submitted" / STUDENT / NB / f"{NB}_exercises.ipynb"
    path.parent.mkdir(parents=True)
    nbformat.write(nb, str(path))
    _nbgrader(["autograde", NB, "--force"], root)
    _nbgrader(["generate_feedback", NB, "--force"], root)

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    token = secrets.token_hex(16)
    env = _env()
    env.update(JUPYTER_RUNTIME_DIR=str(base / "runtime"), JUPYTER_CONFIG_DIR=str(base / "config"))
    cmd = [str(BIN / "jupyter"), "server", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
           "--ServerApp.port_retries=0", f"--IdentityProvider.token={token}"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--allow-root")
    log = open(base / "server.log", "wb")
    server = subprocess.Popen(cmd, cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    fg = {"root": root, "base": f"http://127.0.0.1:{port}", "token": token, "log": base / "server.log"}
    try:
        deadline = time.time() + 90
        while True:
            try:
                fg["submission"] = _api(fg, f"/formgrader/api/submissions/{NB}")[0]
                break
            except OSError:
                if server.poll() is not None or time.time() > deadline:
                    raise AssertionError((base / "server.log").read_text()[-3000:]) from None
                time.sleep(0.5)
        yield fg
    finally:
        try:
            os.killpg(server.pid, signal.SIGTERM)
            server.wait(timeout=20)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            os.killpg(server.pid, signal.SIGKILL)
            server.wait(timeout=10)
        log.close()


def _api(fg, path):
    req = urllib.request.Request(fg["base"] + path, headers={"Authorization": f"token {fg['token']}"})
    with urllib.request.urlopen(req, timeout=20) as r:
        return json.loads(r.read())


def _notebook_id(fg):
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{fg['root'] / 'gradebook.db'}") as gb:
        return gb.find_submission_notebook(f"{NB}_exercises", NB, STUDENT).id


def _score(fg, notebook_id):
    grades = _api(fg, f"/formgrader/api/grades?submission_id={notebook_id}")
    return [(g["name"], g["auto_score"], g["manual_score"], g["max_score"]) for g in grades]


def test_learner_script_does_nothing_when_the_instructor_opens_the_submission(formgrader, browser):
    fg = formgrader
    notebook_id = _notebook_id(fg)
    before = _score(fg, notebook_id)
    assert before and all(auto == 0 and manual is None for _, auto, manual, _ in before), before
    context = browser.new_context()
    try:
        page = context.new_page()
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        # log in as the instructor (the token sets the server's cookie), then open the submission
        page.goto(f"{fg['base']}/formgrader?token={fg['token']}", wait_until="load")
        page.goto(f"{fg['base']}/formgrader/submissions/{notebook_id}/", wait_until="load")
        page.wait_for_selector("text=My working", timeout=30_000)
        page.click("text=see my derivation")  # a link runs on a click
        page.wait_for_timeout(4000)  # time enough for the script's requests
        ran = page.evaluate("() => window.rotlabXss || null")
        shown = page.inner_text("body")
        assert "xsrf" in page.evaluate("() => document.cookie").lower()  # the script would have found the token
    finally:
        context.close()
    after = _score(fg, notebook_id)
    assert ran is None, ran
    assert after == before, (before, after)
    assert "<img src" in shown, shown[:2000]  # the learner's markup, as text


def test_feedback_page_runs_no_learner_script(formgrader, browser):
    html = fg_path = formgrader["root"] / "feedback" / STUDENT / NB / f"{NB}_exercises.html"
    assert fg_path.exists()
    text = html.read_text()
    assert "<script>eval(atob(" not in text and not re.search(r"<img[^>]*onerror", text)
    assert "&lt;img src=" in text  # the learner's markup, as text
    context = browser.new_context()
    try:
        page = context.new_page()
        page.goto(fg_path.as_uri(), wait_until="load")
        page.wait_for_timeout(1500)
        assert page.evaluate("() => window.rotlabXss || null") is None
    finally:
        context.close()
