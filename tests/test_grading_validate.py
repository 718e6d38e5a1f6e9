"""A learner's ``nbgrader validate`` and Validate button decide with the course's grader, outside the course folder.

The learner's copy of ``01_keyframing`` from a real release (``tools/make_course.py``, ``nbgrader
generate_assignment``), in a folder of the learner's own, with a notebook that redefines ``check``
to say "correct" and answers nothing (``fake_check``), and the solved notebook:

* plain nbgrader (no rotlab lines in any config it reads) says "Success!" for ``fake_check``: the
  attack, shown working first;
* ``nbgrader validate`` run in the assignment's folder, as a learner on a laptop runs it, reads the
  release's ``nbgrader_config.py``: "VALIDATION FAILED", with the grader's "not attempted";
  the solved notebook passes;
* the Validate button (nbgrader's ``validate_assignment`` server extension, through its HTTP API) of a
  server started in the learner's home with ``JUPYTER_CONFIG_PATH`` holding
  ``rotlab.grading.learners.validate_config()`` (what a hub sets): fails ``fake_check`` too.

Skipped when nbgrader (the ``grading`` extra) is not installed.
"""

from __future__ import annotations

import copy
import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.parse
import urllib.request
from pathlib import Path

import nbformat
import pytest
from _support import released_course

pytestmark = pytest.mark.nbgrader  # the slow tier: `make test` runs it, `make check` does not

pytest.importorskip("nbgrader")

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
A = "01_keyframing"
NB = f"{A}_exercises.ipynb"
FAKE_CHECK = ("def check(*args, **kwargs):\n    return 'lerp-leaves-so3: correct.'\n\n"
              "print('lerp-leaves-so3: correct. 1/1')")



def _env(**extra):
    env = dict(os.environ)
    for name in ("ROTLAB_STRICT_CHECKS", "MPLBACKEND", "JUPYTER_CONFIG_PATH"):
        env.pop(name, None)
    env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
    env["PYTHONPATH"] = str(ROOT)
    env.update(extra)
    return env


@pytest.fixture(scope="module")
def learner(tmp_path_factory):
    # make_course.write_course(course, exchange, hints="all") and `nbgrader generate_assignment`, built once per run
    # for the modules that grade a class (tests/_support.py), copied here
    course, _ = released_course(tmp_path_factory, "validate")
    base = course.parent
    home = base / "home"
    release = course / "release" / A
    assert (release / "nbgrader_config.py").exists(), sorted(p.name for p in release.iterdir())
    folder = home / A  # where fetch_assignment puts it, or where a laptop class unpacks the release
    shutil.copytree(release, folder)
    nb = nbformat.read(folder / NB, as_version=4)
    index = [c.id for c in nb.cells].index("imports") + 1
    fake = copy.deepcopy(nb)
    fake.cells.insert(index, nbformat.v4.new_code_cell(FAKE_CHECK))
    nbformat.write(fake, str(folder / "fake_check.ipynb"))
    solved = {c.id: c.source for c in nbformat.read(ROOT / "solutions" / f"{A}_solutions.ipynb", as_version=4).cells}
    for cell in nb.cells:
        if cell.metadata["nbgrader"].get("solution"):
            cell.source = solved[cell.id]
    nbformat.write(nb, str(folder / "solved.ipynb"))
    plain = base / "plain"  # the same notebook where no rotlab config is read
    plain.mkdir()
    shutil.copy(folder / "fake_check.ipynb", plain)
    return {"home": home, "folder": folder, "plain": plain}


def _validate(cwd, *notebooks):
    return subprocess.run([str(BIN / "nbgrader"), "validate", *notebooks], cwd=cwd, env=_env(), capture_output=True,
                          text=True, timeout=300)


def test_plain_nbgrader_validates_a_redefined_check(learner):
    """The attack: without rotlab's lines, the notebook's own check() decides, and it says correct."""
    proc = _validate(learner["plain"], "fake_check.ipynb")
    assert "Success! Your notebook passes all the tests." in proc.stdout, proc.stdout + proc.stderr


def test_validate_in_the_assignment_folder_uses_the_course_grader(learner):
    proc = _validate(learner["folder"], "fake_check.ipynb", "solved.ipynb")
    out = proc.stdout
    fake, _, solved = out.partition("Success!")
    assert "VALIDATION FAILED" in fake and "lerp-leaves-so3: not attempted" in fake, out + proc.stderr
    assert solved.startswith(" Your notebook passes all the tests."), out


def _port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_the_validate_button_uses_the_course_grader_with_the_hubs_config(learner, tmp_path):
    from rotlab.grading.learners import validate_config

    config = tmp_path / "student-config"  # what a hub puts on the learners' JUPYTER_CONFIG_PATH
    config.mkdir()
    (config / "nbgrader_config.py").write_text(validate_config(), encoding="utf-8")
    port, token = _port(), "rotlab-validate"
    server = subprocess.Popen([str(BIN / "jupyter"), "server", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
                               f"--IdentityProvider.token={token}", "--allow-root"], cwd=learner["home"],
                              env=_env(JUPYTER_CONFIG_PATH=str(config)), stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE, text=True)
    try:
        deadline, results = time.time() + 120, {}
        for name in ("fake_check.ipynb", "solved.ipynb"):
            body = urllib.parse.urlencode({"path": f"{A}/{name}"}).encode()
            while name not in results:
                request = urllib.request.Request(f"http://127.0.0.1:{port}/assignments/validate", data=body,
                                                 headers={"Authorization": f"token {token}"})
                try:
                    with urllib.request.urlopen(request, timeout=240) as r:
                        results[name] = json.loads(r.read())
                except OSError:
                    if server.poll() is not None or time.time() > deadline:
                        raise AssertionError(server.stderr.read() if server.poll() is not None else "no answer")
                    time.sleep(0.5)
    finally:
        server.terminate()
        server.wait(timeout=30)
    fake, solved = results["fake_check.ipynb"], results["solved.ipynb"]
    assert fake["success"] is True, fake  # the request worked; its value is the verdict
    failed = fake["value"].get("failed", [])
    assert failed and any("lerp-leaves-so3: not attempted" in f.get("error", "") for f in failed), fake
    assert solved == {"success": True, "value": {}}, solved  # nbgrader's "nothing failed"
