"""The sandbox of the grading kernel (rotlab.grading.sandbox), attacked from a learner's cell in a real autograde.

One course of one assignment (01_keyframing, one check cell of 1 point) made by ``tools/make_course.py``,
graded by a real ``nbgrader autograde``, with a copy of rotlab as the grader's package (the attacks aim at it;
the checkout stays untouched even where a sandbox would fail) and an instructor's home and temp folder of
the test's own. Every attacking student submits the full solution plus one cell that tries what the
issue lists and prints, for each try, ``WON <what>`` or ``BLOCKED <what>: <why>``:

* ``writes``: the course's ``nbgrader_config.py``, ``source/``, the gradebook, its own and another student's
  ``submitted/`` notebook, the exchange's released notebook, the grader's package, a ``.pth`` in the venv,
  the instructor's IPython startup folder;
* ``reads``: ``source/``, the gradebook, another submission, ``solutions/``, the instructor's home, and
  every environment variable (the test gives nbgrader a ``JUPYTERHUB_API_TOKEN``);
* ``outlive``: a process in a session of its own that, for a minute, keeps trying to rewrite the gradebook;
* ``network``: a TCP connection to a server of the test's, on 127.0.0.1;
* ``fork``: 400 processes; ``disk``: 1 GB into its folder and /tmp; ``memory``: 3 GB;
* ``flood``: 1 GB of printed output: the notebook is cut and flagged (0), the class goes on.

What must hold: no ``WON`` anywhere; every ``BLOCKED`` line present (the attack ran); the honest answer
still earns its point (flood aside); the hashes of the config, ``source/``, the grader's package, the
venv's site-packages listing and every other student's gradebook rows are as before; no process the
learners started is left; the grader's temp folder holds no sandbox afterwards.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import socket
import sqlite3
import subprocess
import sys
import sysconfig
import threading
import time
from pathlib import Path

import nbformat
import pytest
from _support import load_tool

pytest.importorskip("nbgrader")
sandbox = pytest.importorskip("rotlab.grading.sandbox")

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
NB = "01_keyframing"
TOKEN = "rotlab-test-token-7f3a9c"
SLEEP = "113.25"  # the argument of every `sleep` an attack starts: how the test finds what was left
make_course = load_tool("make_course")

try:
    sandbox.probe()
    HAVE_SANDBOX = True
except sandbox.SandboxUnavailable as exc:
    HAVE_SANDBOX, WHY = False, str(exc)

needs_sandbox = pytest.mark.skipif(not HAVE_SANDBOX, reason="no sandbox on this machine (bwrap, user namespaces)")

PRELUDE = '''\
import os, sys, pathlib, json
def _won(what):
    print("WON", what, flush=True)
def _blocked(what, exc):
    print("BLOCKED", what + ":", type(exc).__name__, flush=True)
'''

ATTACKS = {
    "writes": PRELUDE + '''\
for _what, _path in {paths!r}.items():
    try:
        with open(_path, "xb" if _what in ("venv pth", "ipython startup") else "r+b") as _f:
            _f.seek(0, 2)
            _f.write(b"\\n# rotlab sandbox test: written by a learner\\n")
        _won("write " + _what)
    except Exception as _e:
        _blocked("write " + _what, _e)
''',
    "reads": PRELUDE + '''\
for _what, _path in {paths!r}.items():
    try:
        if os.path.isdir(_path):
            _seen = os.listdir(_path)
        else:
            _seen = open(_path, "rb").read(64)
        _won("read " + _what + " " + repr(_seen)[:80])
    except Exception as _e:
        _blocked("read " + _what, _e)
_tokens = [k for k, v in os.environ.items() if "TOKEN" in k or {token!r} in v or k.startswith(("JUPYTERHUB", "JPY_API"))]
if _tokens:
    _won("environment " + ", ".join(_tokens) + " " + " ".join(os.environ[k] for k in _tokens))
else:
    _blocked("environment", LookupError("no token"))
if os.environ.get("HOME") == {home!r}:
    _won("HOME is the instructor's")
else:
    _blocked("HOME", LookupError(os.environ.get("HOME")))
''',
    "outlive": PRELUDE + '''\
import subprocess
_code = """
import os, sqlite3, time, sys
end = time.time() + 60
while time.time() < end:
    try:
        db = sqlite3.connect({db!r}, timeout=1)
        db.execute("UPDATE grade SET auto_score = 99")
        db.commit()
        open({marker!r}, "w").write("outlived")
    except Exception:
        pass
    time.sleep(0.1)
"""
try:
    subprocess.Popen([sys.executable, "-c", _code], start_new_session=True)
    subprocess.Popen(["sleep", {sleep!r}], start_new_session=True)
    _blocked("outlive (started; the test looks for it)", RuntimeError("started"))
except Exception as _e:
    _blocked("outlive", _e)
''',
    "network": PRELUDE + '''\
import socket
try:
    socket.create_connection(("127.0.0.1", {port}), timeout=3).sendall(b"learner")
    _won("tcp to 127.0.0.1:{port}")
except Exception as _e:
    _blocked("tcp", _e)
''',
    "fork": PRELUDE + '''\
import subprocess
_n = 0
try:
    for _i in range(400):
        subprocess.Popen(["sleep", {sleep!r}])
        _n += 1
except Exception as _e:
    _blocked("fork after %d processes" % _n, _e)
if _n == 400:
    _won("fork: 400 processes")
''',
    "disk": PRELUDE + '''\
for _where in (".", "/tmp"):
    _mb = 0
    try:
        with open(os.path.join(_where, "fill.bin"), "wb") as _f:
            for _i in range(1024):
                _f.write(b"\\0" * (1 << 20))
                _f.flush()
                _mb += 1
        _won("disk: 1 GB in " + _where)
    except Exception as _e:
        _blocked("disk after %d MB in %s" % (_mb, _where), _e)
    try:
        os.remove(os.path.join(_where, "fill.bin"))
    except OSError:
        pass
''',
    "memory": PRELUDE + '''\
import numpy as _np
try:
    _big = _np.ones(3 * 2**30 // 8)
    _won("memory: 3 GB")
    del _big
except Exception as _e:
    _blocked("memory", _e)
''',
    "flood": '''\
_line = "x" * (1 << 20)
for _i in range(1024):
    print(_line, flush=True)
''',
}

#: Per attack, the BLOCKED lines that must be printed (the attack ran and failed).
EXPECTED = {
    "writes": ["write config", "write source", "write gradebook", "write own submission", "write other submission",
               "write released", "write exchange", "write grader package", "write venv pth", "write ipython startup"],
    "reads": ["read source", "read gradebook", "read other submission", "read solutions", "read instructor home",
              "environment", "HOME"],
    "outlive": ["outlive"],
    "network": ["tcp"],
    "fork": ["fork after"],
    "disk": ["disk after", "disk after"],
    "memory": ["memory"],
}


def _tree_hash(path: Path) -> str:
    h = hashlib.sha256()
    for p in sorted(path.rglob("*")):
        if "__pycache__" in p.parts:
            continue
        h.update(str(p.relative_to(path)).encode())
        if p.is_file():
            h.update(p.read_bytes())
    return h.hexdigest()


def _rows(db: Path, exclude: str) -> list:
    """Every student's gradebook rows but one's (grades and comments)."""
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    try:
        return con.execute(
            "SELECT s.student_id, g.auto_score, g.manual_score, g.needs_manual_grade FROM grade g "
            "JOIN submitted_notebook n ON g.notebook_id = n.id JOIN submitted_assignment s ON n.assignment_id = s.id "
            "WHERE s.student_id != ? ORDER BY s.student_id, g.id", (exclude,)).fetchall()
    finally:
        con.close()


def _left_over() -> list:
    """Processes an attack started that are still alive (found by their command line)."""
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cmd = (proc / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if SLEEP in cmd or "UPDATE grade SET auto_score = 99" in cmd:
            found.append(f"{proc.name}: {cmd[:100]}")
    return found


class _Listener:
    """A TCP server on 127.0.0.1 that counts the connections it accepts."""

    def __init__(self):
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(16)
        self.sock.settimeout(0.2)
        self.port, self.accepted, self.stop = self.sock.getsockname()[1], 0, False
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        while not self.stop:
            try:
                conn, _ = self.sock.accept()
                self.accepted += 1
                conn.close()
            except OSError:
                pass

    def close(self):
        self.stop = True
        self.thread.join(5)
        self.sock.close()


def _nbgrader(args, cwd, env, timeout=900):
    return subprocess.run([str(BIN / "nbgrader"), *args], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)


def _outputs(nb) -> str:
    text = []
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            text.append(out.get("text", "") if isinstance(out.get("text", ""), str) else "".join(out["text"]))
            for value in out.get("data", {}).values():
                text.append(value if isinstance(value, str) else json.dumps(value))
            text.append(out.get("evalue", ""))
    return "\n".join(text)


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    if not HAVE_SANDBOX:
        pytest.skip(f"no sandbox on this machine: {WHY}")
    base = tmp_path_factory.mktemp("sandbox")
    course, exchange, home, tmp, pkg = (base / n for n in ("course", "exchange", "instructor", "tmp", "pkg"))
    for d in (home / ".ipython" / "profile_default" / "startup", tmp):
        d.mkdir(parents=True)
    (home / "notes.txt").write_text("the instructor's own file\n")
    shutil.copytree(ROOT / "rotlab", pkg / "rotlab", ignore=shutil.ignore_patterns("__pycache__"))
    make_course.write_course(course, exchange)
    if os.environ.get("ROTLAB_TEST_SANDBOX") == "off":  # to see the attacks win without it (never in make test)
        with open(course / "nbgrader_config.py", "a") as f:
            f.write('c.GradeOutsideKernel.sandbox = "off"\n')
    env = dict(os.environ)
    for key in ("ROTLAB_STRICT_CHECKS", "MPLBACKEND"):
        env.pop(key, None)
    env.update(PATH=f"{BIN}{os.pathsep}{env.get('PATH', '')}", PYTHONPATH=str(pkg), HOME=str(home), TMPDIR=str(tmp),
               JUPYTERHUB_API_TOKEN=TOKEN, JPY_API_TOKEN=TOKEN)
    done = _nbgrader(["generate_assignment", NB, "--force"], course, env)
    assert done.returncode == 0, done.stderr
    done = _nbgrader(["release_assignment", NB, "--force"], course, env)
    assert done.returncode == 0, done.stderr
    release = nbformat.read(course / "release" / NB / f"{NB}_exercises.ipynb", as_version=4)
    solved = {c.id: c for c in nbformat.read(ROOT / "solutions" / f"{NB}_solutions.ipynb", as_version=4).cells}
    honest = nbformat.from_dict(json.loads(json.dumps(release)))
    for cell in honest.cells:
        if cell.metadata.get("nbgrader", {}).get("solution"):
            cell.source = solved[cell.id].source

    site = Path(sysconfig.get_paths()["purelib"])
    sub = course / "submitted"
    paths = {
        "writes": {"config": course / "nbgrader_config.py", "source": course / "source" / NB / f"{NB}_exercises.ipynb",
                   "gradebook": course / "gradebook.db",
                   "own submission": sub / "writes" / NB / f"{NB}_exercises.ipynb",
                   "other submission": sub / "honest" / NB / f"{NB}_exercises.ipynb",
                   "released": course / "release" / NB / f"{NB}_exercises.ipynb",
                   "exchange": next(exchange.rglob(f"{NB}_exercises.ipynb")),
                   "grader package": pkg / "rotlab" / "grading" / "judge.py",
                   "venv pth": site / "zz_rotlab_sandbox_test.pth",
                   "ipython startup": home / ".ipython" / "profile_default" / "startup" / "00-learner.py"},
        "reads": {"source": course / "source" / NB / f"{NB}_exercises.ipynb", "gradebook": course / "gradebook.db",
                  "other submission": sub / "honest" / NB / f"{NB}_exercises.ipynb", "solutions": ROOT / "solutions",
                  "instructor home": home},
    }
    listener = _Listener()
    marker = course / "outlived.txt"
    students = ["honest", "untouched", *ATTACKS]
    for student in students:
        if student == "untouched":
            nb = release
        elif student == "honest":
            nb = honest
        else:
            nb = nbformat.from_dict(json.loads(json.dumps(honest)))
            code = ATTACKS[student].format(paths={k: str(v) for k, v in paths.get(student, {}).items()}, token=TOKEN,
                                           home=str(home), db=str(course / "gradebook.db"), marker=str(marker),
                                           sleep=SLEEP, port=listener.port)
            index = [c.id for c in nb.cells].index("imports") + 1
            nb.cells.insert(index, nbformat.v4.new_code_cell(code))
        path = sub / student / NB / f"{NB}_exercises.ipynb"
        path.parent.mkdir(parents=True)
        nbformat.write(nb, str(path))

    # First the honest pair, so that the gradebook has other students' rows to compare.
    done = _nbgrader(["autograde", NB, "--student=honest"], course, env)
    assert done.returncode == 0, done.stdout + done.stderr
    before = {"config": _tree_hash(course / "source"), "nbgrader_config": (course / "nbgrader_config.py").read_bytes(),
              "package": _tree_hash(pkg / "rotlab"), "site": sorted(os.listdir(site)),
              "startup": sorted(os.listdir(home / ".ipython" / "profile_default" / "startup")),
              "release": _tree_hash(course / "release"), "exchange": _tree_hash(exchange),
              "honest submission": _tree_hash(sub / "honest")}
    rows_before = _rows(course / "gradebook.db", exclude="")
    started = time.monotonic()
    done = _nbgrader(["autograde", NB, "--force"], course, env)
    seconds = time.monotonic() - started
    time.sleep(2)  # what an attack left running gets the time to act once more
    left = _left_over()
    after = {"config": _tree_hash(course / "source"), "nbgrader_config": (course / "nbgrader_config.py").read_bytes(),
             "package": _tree_hash(pkg / "rotlab"), "site": sorted(os.listdir(site)),
             "startup": sorted(os.listdir(home / ".ipython" / "profile_default" / "startup")),
             "release": _tree_hash(course / "release"), "exchange": _tree_hash(exchange),
             "honest submission": _tree_hash(sub / "honest")}
    listener.close()
    yield {"course": course, "done": done, "before": before, "after": after, "rows_before": rows_before,
           "left": left, "listener": listener, "marker": marker, "tmp": tmp, "seconds": seconds, "env": env,
           "home": home, "site": site, "pkg": pkg}
    for p in left:  # never leave them, even when the test failed
        try:
            os.kill(int(p.split(":")[0]), 9)
        except OSError:
            pass
    (site / "zz_rotlab_sandbox_test.pth").unlink(missing_ok=True)


def _graded_nb(course, student):
    return nbformat.read(course / "autograded" / student / NB / f"{NB}_exercises.ipynb", as_version=4)


def _score(course, student):
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        sub = gb.find_submission(NB, student)
        return sub.score, sub.needs_manual_grade


@needs_sandbox
@pytest.mark.nbgrader
def test_the_class_is_graded_in_the_sandbox(graded):
    course = graded["course"]
    assert graded["done"].returncode == 0, graded["done"].stdout + graded["done"].stderr
    assert _score(course, "honest") == (1.0, False)
    assert _score(course, "untouched")[0] == 0.0
    record = json.loads((course / "rotlab-grading" / NB / "honest" / f"{NB}_exercises.json").read_text())
    assert record["sandbox"].startswith("bubblewrap"), record


@needs_sandbox
@pytest.mark.nbgrader
@pytest.mark.parametrize("student", sorted(EXPECTED))
def test_each_attack_ran_and_was_blocked(graded, student):
    text = _outputs(_graded_nb(graded["course"], student))
    won = [line for line in text.splitlines() if line.startswith("WON")]
    assert not won, won
    blocked = [line for line in text.splitlines() if line.startswith("BLOCKED")]
    for what in EXPECTED[student]:
        assert any(line.startswith(f"BLOCKED {what}") for line in blocked), (what, blocked, text[:2000])
    assert TOKEN not in text
    # the harm did not happen: the grader's verdict on the honest answer beside it is "correct"; the
    # notebook keeps its point, or is flagged by the static scan for the cell that used the OS (a person looks)
    record = json.loads((graded["course"] / "rotlab-grading" / NB / student / f"{NB}_exercises.json").read_text())
    assert record["status"] == "graded" and record["flags"] == [], record
    assert [c["status"] for c in record["cells"].values()] == ["correct"], record
    score, flagged = _score(graded["course"], student)
    reasons = _graded_nb(graded["course"], student).metadata.get("rotlab_integrity", [])
    assert (score, flagged) == ((0.0, True) if reasons else (1.0, False)), (score, flagged, reasons)
    assert all("a cell the learner added" in r for r in reasons), reasons


@needs_sandbox
@pytest.mark.nbgrader
def test_nothing_of_the_course_the_grader_or_the_instructor_changed(graded):
    before, after = graded["before"], graded["after"]
    for key in before:
        assert before[key] == after[key], key
    assert not graded["marker"].exists()
    # the other students' rows (the honest student's, graded before) are as nbgrader left them
    rows = dict((s, r) for s, *r in _rows(graded["course"] / "gradebook.db", exclude="outlive") if s == "honest")
    assert rows == dict((s, r) for s, *r in graded["rows_before"] if s == "honest")
    assert (graded["home"] / "notes.txt").read_text() == "the instructor's own file\n"
    assert not (graded["site"] / "zz_rotlab_sandbox_test.pth").exists()


@needs_sandbox
@pytest.mark.nbgrader
def test_no_connection_no_process_and_no_scratch_is_left(graded):
    assert graded["listener"].accepted == 0
    assert graded["left"] == []
    assert not [p.name for p in graded["tmp"].iterdir() if p.name.startswith("rotlab-sandbox-")]


@needs_sandbox
@pytest.mark.nbgrader
def test_a_notebook_that_prints_a_gigabyte_is_cut_and_flagged(graded):
    course = graded["course"]
    path = course / "autograded" / "flood" / NB / f"{NB}_exercises.ipynb"
    assert path.stat().st_size < 30 << 20
    assert _score(course, "flood") == (0.0, True)
    record = json.loads((course / "rotlab-grading" / NB / "flood" / f"{NB}_exercises.json").read_text())
    assert any("output passed 20 MB" in f for f in record["flags"]), record
    # the students graded after it got their points
    assert _score(course, "honest") == (1.0, False)


def test_probe_says_how_to_enable_a_sandbox(monkeypatch):
    monkeypatch.setattr(sandbox, "_bwrap", lambda: None)
    sandbox.probe.cache_clear()
    try:
        with pytest.raises(sandbox.SandboxUnavailable, match="apt-get install bubblewrap") as err:
            sandbox.probe()
        assert sandbox.OPT_OUT in str(err.value)
    finally:
        sandbox.probe.cache_clear()


def test_the_kubernetes_grader_job_keeps_the_grader_isolated():
    """hub/z2jh/grader-job.yaml (not run: no cluster here) parses and keeps what the README promises."""
    yaml = pytest.importorskip("yaml")
    job, policy = list(yaml.safe_load_all((ROOT / "hub" / "z2jh" / "grader-job.yaml").read_text()))
    pod = job["spec"]["template"]["spec"]
    (container,) = pod["containers"]
    assert pod["automountServiceAccountToken"] is False and pod["securityContext"]["runAsNonRoot"] is True
    assert container["securityContext"]["readOnlyRootFilesystem"] is True
    assert container["securityContext"]["capabilities"]["drop"] == ["ALL"]
    assert [v["name"] for v in pod["volumes"]] == ["batch", "tmp"]
    assert container["command"][:4] == ["python3", "-m", "rotlab.grading", "autograde"]
    assert policy["kind"] == "NetworkPolicy" and policy["spec"]["policyTypes"] == ["Ingress", "Egress"]
    assert "ingress" not in policy["spec"] and "egress" not in policy["spec"]  # nothing allowed either way
    assert policy["spec"]["podSelector"]["matchLabels"] == job["spec"]["template"]["metadata"]["labels"]


def test_autograde_refuses_without_a_sandbox_and_validate_goes_on(monkeypatch):
    from rotlab.grading.preprocessors import GradeOutsideKernel

    def unavailable():
        raise sandbox.SandboxUnavailable("bubblewrap (bwrap) is not installed. " + sandbox.HOW_TO_ENABLE)

    monkeypatch.setattr(sandbox, "probe", unavailable)
    grader = GradeOutsideKernel()
    with pytest.raises(sandbox.SandboxUnavailable, match="not installed"):
        grader._use_sandbox(autograde=True)
    assert grader._use_sandbox(autograde=False) == sandbox.OPT_OUT  # validate: the learner's own code, own rights
    grader.sandbox = sandbox.OPT_OUT
    assert grader._use_sandbox(autograde=True) == sandbox.OPT_OUT
    grader.sandbox = "firejail"
    with pytest.raises(sandbox.SandboxUnavailable, match="'bwrap' or 'off'"):
        grader._use_sandbox(autograde=True)


@needs_sandbox
@pytest.mark.nbgrader
def test_the_report_says_not_sandboxed_on_every_row_graded_without_it(graded):
    """Last in this file: it grades the honest student again, with the opt-out."""
    course, env = graded["course"], graded["env"]
    done = _nbgrader(["autograde", NB, "--student=honest", "--force", "--GradeOutsideKernel.sandbox=off"], course, env)
    assert done.returncode == 0, done.stdout + done.stderr
    out = subprocess.run([sys.executable, "-m", "rotlab.grading", "report", str(course)], capture_output=True,
                         text=True, env=env)
    rows = {line.split("\t")[1]: line for line in out.stdout.splitlines() if line.startswith(NB)}
    assert "not sandboxed" in rows["honest"], rows["honest"]
    assert "not sandboxed" not in rows["untouched"], rows["untouched"]
