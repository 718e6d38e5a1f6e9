"""Install, start and try rotlab's class hub (README, "A class on one server"). Run as root.

    python3 -m rotlab_hub install --prefix /srv/rotlab-hub --instructor NAME (--students A,B,... | --students-group G)
    python3 -m rotlab_hub start   --prefix /srv/rotlab-hub          # the hub, in the foreground
    python3 -m rotlab_hub release --prefix /srv/rotlab-hub 04_euler_angles
    python3 -m rotlab_hub try     [--students 3] [--port 8000]      # `make hub`: demo users, 127.0.0.1 only

(from ``hub/``, or with ``PYTHONPATH=hub``). Standard library only: it runs with the system
Python and builds everything else:

* ``PREFIX/venv``: the users' environment, one for learners and instructor: JupyterHub,
  jupyterhub-idle-culler, nbgrader, JupyterLab, and rotlab installed from a wheel built from the
  repository (not editable: no ``solutions/``, no ``exercises/`` source, no clone);
* ``PREFIX/proxy``: configurable-http-proxy from ``hub/package-lock.json`` (``npm ci``);
* ``PREFIX/share/notebooks``: the lecture notebooks (read-only; each user's server copies them
  to ``~/notebooks`` on its first start);
* ``PREFIX/etc``: ``jupyterhub_config.py``, ``hub.json`` (the settings), and one Jupyter config
  folder per role (``student/``, ``instructor/``: nbgrader's exchange and plugins, which
  nbgrader extensions each role sees);
* ``PREFIX/exchange``: nbgrader's exchange, root-owned, mode 1777 (world-writable as nbgrader
  needs, sticky so that nobody can rename or remove the course's folder in it); a learner's server sees
  it as a folder on that learner's disk (``rotlab_hub.disks``);
* ``PREFIX/disks``: each learner's disk, their home and their submissions (``rotlab_hub.disks``; root only);
* ``PREFIX/state``: the hub's database, cookie secret and pid files (root only, 0700);
* ``PREFIX/run``: each user's Jupyter runtime folder (kernels' connection files and sockets), made at spawn;
* the instructor's ``~/rotlab`` (a copy of the repository unless one is there) and
  ``~/rotlab-course`` (``tools/make_course.py``: nbgrader's course folder, instructor only, 0700).
"""

from __future__ import annotations

import argparse
import contextlib
import fcntl
import grp
import hashlib
import json
import os
import pwd
import re
import secrets
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

from rotlab_hub import disks
from rotlab_hub.config import DEFAULTS, group_members

HUB_DIR = Path(__file__).resolve().parent.parent          # the repository's hub/
REPO = HUB_DIR.parent
# The users' environment besides rotlab (whose own dependencies come from its wheel).
REQUIREMENTS = ["jupyterhub>=5", "jupyterhub-idle-culler>=1.2", "nbgrader>=0.9"]
COPY_IGNORE = shutil.ignore_patterns(".git", ".venv", "node_modules", "build", "*.egg-info", "__pycache__",
                                     ".pytest_cache", ".hypothesis", "artifacts", ".ipynb_checkpoints")
TEST_GECOS = "rotlab hub test user"
STUDENT_DISABLED_SERVER_EXTENSIONS = ["nbgrader.server_extensions.formgrader", "nbgrader.server_extensions.course_list"]
STUDENT_DISABLED_LAB_PLUGINS = ["@jupyter/nbgrader:formgrader", "@jupyter/nbgrader:create-assignment",
                                "@jupyter/nbgrader:course-list"]


def log(*args):
    print("rotlab-hub:", *args, flush=True)


def run(cmd, **kw):
    kw.setdefault("check", True)
    return subprocess.run([str(c) for c in cmd], **kw)


def _digest(*parts) -> str:
    h = hashlib.sha256()
    for p in parts:
        h.update(p if isinstance(p, bytes) else str(p).encode())
    return h.hexdigest()[:16]


@contextlib.contextmanager
def _locked(path: Path):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        yield


# --- the environment -------------------------------------------------------------------------

def stage_source(source: Path, dest: Path) -> Path:
    """A clean copy of the repository (no venv, no git, no build leftovers) to build from."""
    shutil.copytree(source, dest, ignore=COPY_IGNORE, symlinks=True)
    return dest


def build_wheels(python: Path, source: Path, out: Path) -> list:
    """rotlab's wheel and rotlab_hub's, built from a staged copy so the repository stays untouched.

    Both are pure Python. Where this Python (the one running deploy: `make test`'s venv, say) already has
    the build backend that both pyproject.toml files ask for, it builds them with that one; otherwise pip
    builds each in an isolated build environment that it fills from the index first (measured here on 2
    cores: 5.7 s isolated and 2.6 s with the backend at hand when quiet; 66 s and 9 s under a load of 10)."""
    builder = sys.executable if _has_build_backend(sys.executable, source) else None
    with tempfile.TemporaryDirectory(prefix="rotlab-hub-build-") as tmp:
        staged = stage_source(source, Path(tmp) / "src")
        run([builder or python, "-m", "pip", "wheel", "--disable-pip-version-check", "-q", "--no-deps",
             *(["--no-build-isolation"] if builder else []), "-w", out, staged, staged / "hub"])
    return sorted(out.glob("*.whl"))


def _has_build_backend(python, source: Path) -> bool:
    """Whether ``python`` has pip and the setuptools that rotlab's and rotlab_hub's ``[build-system]`` require
    (``requires = ["setuptools>=N"]``, nothing else)."""
    wanted = []
    for pyproject in (source / "pyproject.toml", source / "hub" / "pyproject.toml"):
        found = re.search(r'^requires = \["setuptools>=(\d+)"\]$', pyproject.read_text(), re.MULTILINE)
        if not found:
            return False
        wanted.append(int(found.group(1)))
    probe = run([python, "-c", "import importlib.metadata as m, pip; print(m.version('setuptools'))"],
                check=False, capture_output=True, text=True)
    major = probe.stdout.strip().split(".")[0]
    return probe.returncode == 0 and major.isdigit() and int(major) >= max(wanted)


def base_python() -> str:
    """A Python every user may run: the system's (a pyenv or conda Python under /root is not)."""
    return os.environ.get("ROTLAB_HUB_PYTHON") or ("/usr/bin/python3" if Path("/usr/bin/python3").exists()
                                                   else sys.executable)


def ensure_venv(venv: Path, source: Path) -> None:
    """Create (or bring up to date) the users' venv and install rotlab and rotlab_hub into it from wheels."""
    with _locked(venv.with_name(venv.name + ".lock")):
        stamp = venv / ".rotlab-hub-stamp"
        want = _digest(base_python(), *REQUIREMENTS, (source / "pyproject.toml").read_bytes(),
                       (source / "hub" / "pyproject.toml").read_bytes())
        python = venv / "bin" / "python"
        with tempfile.TemporaryDirectory(prefix="rotlab-hub-wheels-") as tmp:
            if not python.exists():
                run([base_python(), "-m", "venv", venv])
            wheels = build_wheels(python, source, Path(tmp))
            if not stamp.exists() or stamp.read_text() != want:
                log(f"installing the users' environment in {venv} (a minute on a fresh machine)")
                run([python, "-m", "pip", "install", "--disable-pip-version-check", "-q", "--upgrade", "pip"])
                run([python, "-m", "pip", "install", "--disable-pip-version-check", "-q", *wheels, *REQUIREMENTS])
                stamp.write_text(want)
            # the same version number every time: reinstall so the venv has this checkout's code
            run([python, "-m", "pip", "install", "--disable-pip-version-check", "-q", "--no-deps",
                 "--force-reinstall", *wheels])
        run([python, "-m", "compileall", "-q", venv / "lib"], stdout=subprocess.DEVNULL)
        venv.chmod(0o755)  # every user runs it


def ensure_proxy(proxy: Path) -> Path:
    """configurable-http-proxy, exactly as hub/package-lock.json pins it."""
    with _locked(proxy.with_name(proxy.name + ".lock")):
        lock = (HUB_DIR / "package-lock.json").read_bytes()
        stamp = proxy / ".rotlab-hub-stamp"
        exe = proxy / "node_modules" / ".bin" / "configurable-http-proxy"
        if not (exe.exists() and stamp.exists() and stamp.read_text() == _digest(lock)):
            if not shutil.which("npm"):
                raise SystemExit("rotlab-hub: npm is needed for configurable-http-proxy (apt-get install npm)")
            proxy.mkdir(parents=True, exist_ok=True)
            for name in ("package.json", "package-lock.json"):
                shutil.copy(HUB_DIR / name, proxy / name)
            log(f"installing configurable-http-proxy in {proxy}")
            run(["npm", "ci", "--omit=dev", "--no-audit", "--no-fund", "--loglevel=error"], cwd=proxy)
            stamp.write_text(_digest(lock))
    return exe


# --- users ------------------------------------------------------------------------------------

def home_of(name: str) -> Path:
    return Path(pwd.getpwnam(name).pw_dir)


def create_user(name: str, home: Path | None = None, password: str | None = None, gecos: str = TEST_GECOS,
                groups=()) -> str:
    """A Unix user, with a home as ``useradd -m`` makes it (0755 on Debian 12: ``install`` makes it 0700) and a
    password for PAM; returns the password."""
    cmd = ["useradd", "--create-home", "--shell", "/bin/bash", "--comment", gecos]
    if home:
        home.parent.mkdir(parents=True, exist_ok=True)
        home.parent.chmod(0o755)
        cmd += ["--home-dir", home]
    if groups:
        cmd += ["--groups", ",".join(groups)]
    run([*cmd, name])
    password = password or secrets.token_urlsafe(12)
    run(["chpasswd"], input=f"{name}:{password}\n", text=True)
    return password


def remove_user(name: str) -> None:
    run(["userdel", "--force", "--remove", name], check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    run(["groupdel", name], check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def make_homes_private(names) -> list:
    """Mode 0700 for each user's home (``useradd -m`` makes 0755 on Debian 12, where login.defs sets no
    HOME_MODE, and learners could read each other's notebooks); returns "NAME (was MODE)" for each changed."""
    changed = []
    for name in names:
        home = home_of(name)
        st = home.lstat()
        if not home.is_dir() or home.is_symlink() or home == Path("/"):
            raise SystemExit(f"rotlab-hub: {name}'s home {home} is not a folder of their own; fix it first")
        if st.st_uid != pwd.getpwnam(name).pw_uid:
            raise SystemExit(f"rotlab-hub: {name}'s home {home} belongs to uid {st.st_uid}; fix it first")
        if st.st_mode & 0o077:
            home.chmod(0o700)
            changed.append(f"{name} (was {oct(st.st_mode & 0o777)[2:]})")
    return changed


def make_instructor_files_private(name: str) -> None:
    """The instructor's IPython folder 0700 and its history 0600 (made empty here if missing): the kernel makes
    history.sqlite with the user's umask (0644 here), and the instructor's kernels run nbgrader on the class's work."""
    home = home_of(name)
    pw = pwd.getpwnam(name)
    ipython = home / ".ipython"
    for d in (ipython, ipython / "profile_default"):
        if not d.exists():
            d.mkdir(mode=0o700)
            os.chown(d, pw.pw_uid, pw.pw_gid)
        if not d.is_symlink():
            d.chmod(0o700)
    history = ipython / "profile_default" / "history.sqlite"
    if not os.path.lexists(history):  # empty: IPython makes its tables in it, and the mode stays
        fd = os.open(history, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o600)
        os.fchown(fd, pw.pw_uid, pw.pw_gid)
        os.close(fd)
    if not history.is_symlink():
        history.chmod(0o600)


def kill_processes_of(name: str) -> None:
    """SIGKILL, by pid, whatever a (test) user still runs: a server or kernel that outlived the hub."""
    uid = pwd.getpwnam(name).pw_uid
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            with contextlib.suppress(OSError):
                if proc.stat().st_uid == uid:
                    os.kill(int(proc.name), signal.SIGKILL)


def test_users(prefix: str = "rlstu") -> list:
    """Users that a test or `make hub` made (by name prefix and the test comment): safe to remove."""
    return [p.pw_name for p in pwd.getpwall() if p.pw_name.startswith(prefix) and p.pw_gecos == TEST_GECOS]


def as_user(name: str, cmd, settings: dict, role: str = "instructor", cwd=None, **kw):
    """Run cmd as a Unix user, with that user's hub environment (the venv, the role's Jupyter config)."""
    from rotlab_hub.config import user_environment

    env = {"HOME": str(home_of(name)), "USER": name, "LOGNAME": name, "LANG": "C.UTF-8",
           **user_environment(settings, role)}
    envargs = [f"{k}={v}" for k, v in env.items()]
    return run(["runuser", "-u", name, "--", "env", "-i", *envargs, *cmd], cwd=cwd or env["HOME"], **kw)


# --- the hub's files ---------------------------------------------------------------------------

def _learners_validate_config() -> str:
    """rotlab.grading.learners.validate_config(), read from this checkout (the hub's Python need not have rotlab):
    the lines that make a learner's ``nbgrader validate`` and Validate button decide with the course's grader."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("_rotlab_learners", REPO / "rotlab" / "grading" / "learners.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.validate_config()


def write_role_configs(settings: dict) -> None:
    etc = Path(settings["etc"])
    student, instructor = etc / "student", etc / "instructor"
    for d in (student / "labconfig", instructor):
        d.mkdir(parents=True, exist_ok=True)
    common = (f"c = get_config()  # noqa: F821\n"
              f"c.CourseDirectory.course_id = {settings['course_id']!r}\n"
              f"c.Exchange.root = {settings['exchange']!r}\n")
    (student / "nbgrader_config.py").write_text(
        "# Learners' nbgrader config (rotlab_hub): the course's exchange; submissions private to learner and instructor.\n"
        + common + 'c.ExchangeFactory.submit = "rotlab_hub.exchange.PrivateSubmit"\n' + _learners_validate_config())
    (student / "jupyter_server_config.json").write_text(json.dumps(
        {"ServerApp": {"jpserver_extensions": {e: False for e in STUDENT_DISABLED_SERVER_EXTENSIONS}}}, indent=2))
    (student / "labconfig" / "page_config.json").write_text(json.dumps(
        {"disabledExtensions": {p: True for p in STUDENT_DISABLED_LAB_PLUGINS}}, indent=2))
    course_config = Path(settings["course"]) / "nbgrader_config.py"
    (instructor / "nbgrader_config.py").write_text(
        "# The instructor's nbgrader config (rotlab_hub): the course folder's own config (tools/make_course.py),\n"
        "# so that the formgrader, started from the home folder, grades as `nbgrader` does from the course folder;\n"
        "# then the hub's exchange, and a collect that refuses submissions filed under another learner's name.\n"
        "import os\n" + common
        + f"if os.path.exists({str(course_config)!r}):\n    load_subconfig({str(course_config)!r})  # noqa: F821\n"
        + f"c.CourseDirectory.root = {settings['course']!r}\n"
        + f"c.Exchange.root = {settings['exchange']!r}\n"
        + 'c.ExchangeFactory.collect = "rotlab_hub.exchange.OwnerCheckedCollect"\n'
        + (f"c.OwnerCheckedCollect.learner_inbounds = {disks.inbound_glob(settings)!r}\n"
           if disks.enabled(settings) else ""))
    for path in (etc, student, student / "labconfig", instructor):
        path.chmod(0o755)


def make_course(settings: dict, source: Path) -> None:
    """The instructor's copy of the repository and nbgrader course folder, made as the instructor."""
    inst = settings["instructor"]
    pw = pwd.getpwnam(inst)
    clone = Path(settings["instructor_source"])
    if not clone.exists():
        stage_source(source, clone)
        run(["chown", "-R", f"{pw.pw_uid}:{pw.pw_gid}", clone])
    if not clone.is_symlink():
        clone.chmod(0o700)  # it has solutions/ and tools/hidden_tests.py
    exchange = Path(settings["exchange"])
    exchange.mkdir(parents=True, exist_ok=True)
    exchange.chmod(0o1777)
    python = Path(settings["venv"]) / "bin" / "python"
    as_user(inst, [python, clone / "tools" / "make_course.py", settings["course"], "--exchange", exchange,
                   "--course-id", settings["course_id"], "--hints", hint_policy(settings)], settings,
            stdout=subprocess.DEVNULL)
    Path(settings["course"]).chmod(0o700)
    exchange.chmod(0o1777)  # make_course.py may have set 0777 (it runs as the instructor, who does not own it)


def hint_policy(settings: dict) -> str:
    """How far ``hint()`` goes in the release (``make_course.py --hints``): the settings' ``hints``, else
    ``nudges`` where the users' rotlab has ``rotlab.exercises.configure`` (which that policy writes into
    each release), else ``all`` (the self-paced default, which writes nothing)."""
    if settings.get("hints"):
        return settings["hints"]
    python = Path(settings["venv"]) / "bin" / "python"
    probe = run([python, "-c", "import rotlab.exercises as e; print(hasattr(e, 'configure'))"],
                capture_output=True, text=True, cwd="/")
    if probe.stdout.strip() == "True":
        return "nudges"
    log("this rotlab has no rotlab.exercises.configure: releasing with every hint (make_course.py --hints all)")
    return "all"


def release(settings: dict, assignments) -> None:
    nbgrader = Path(settings["venv"]) / "bin" / "nbgrader"
    for name in assignments:
        as_user(settings["instructor"], [nbgrader, "release_assignment", name, "--force"], settings,
                cwd=settings["course"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def install(prefix: Path, instructor: str, students=(), students_group=None, source: Path = REPO,
            venv: Path | None = None, proxy: Path | None = None, **options) -> dict:
    """Everything but the users themselves (they must exist); returns the settings (PREFIX/etc/hub.json)."""
    prefix = prefix.resolve()
    prefix.mkdir(parents=True, exist_ok=True)
    prefix.chmod(0o755)
    home = home_of(instructor)
    settings = {
        **DEFAULTS,
        "prefix": str(prefix), "venv": str(venv or prefix / "venv"), "proxy": str(proxy or prefix / "proxy"),
        "etc": str(prefix / "etc"), "state": str(prefix / "state"), "runtime": str(prefix / "run"), "notebooks": str(prefix / "share" / "notebooks"),
        "exchange": str(prefix / "exchange"), "disks": str(prefix / "disks"),
        "instructor": instructor, "instructor_source": str(home / "rotlab"), "course": str(home / "rotlab-course"),
        "students": list(students), "students_group": students_group,
    }
    settings.update({k: v for k, v in options.items() if v is not None})
    users = [instructor, *students, *(group_members(students_group) if students_group else [])]
    changed = make_homes_private(dict.fromkeys(users))
    if changed:
        log(f"made {len(changed)} home folder(s) private (0700), readable by their owner only: {', '.join(changed)}")
    make_instructor_files_private(instructor)
    ensure_venv(Path(settings["venv"]), source)
    ensure_proxy(Path(settings["proxy"]))
    notebooks = Path(settings["notebooks"])
    shutil.rmtree(notebooks, ignore_errors=True)
    notebooks.mkdir(parents=True)
    for nb in sorted((source / "notebooks").glob("*.ipynb")):
        shutil.copyfile(nb, notebooks / nb.name)
        (notebooks / nb.name).chmod(0o644)
    for d in (notebooks, notebooks.parent):
        d.chmod(0o755)
    state = Path(settings["state"])
    state.mkdir(exist_ok=True)
    state.chmod(0o700)
    runtime = Path(settings["runtime"])  # each user's runtime folder in it is made by the hub at spawn
    runtime.mkdir(exist_ok=True)
    os.chown(runtime, 0, 0)
    runtime.chmod(0o711)
    etc = Path(settings["etc"])
    etc.mkdir(exist_ok=True)
    shutil.copyfile(HUB_DIR / "jupyterhub_config.py", etc / "jupyterhub_config.py")
    (etc / "hub.json").write_text(json.dumps(settings, indent=2) + "\n")
    write_role_configs(settings)
    make_course(settings, source)
    if disks.enabled(settings):
        if not settings.get("private_mounts", True):
            raise SystemExit("rotlab-hub: learners' disks (user_disk_limit) need the servers' private mounts: "
                             "their inbound folder is bound in each server's mount namespace")
        try:
            made = disks.ensure_all(settings)
        except disks.DiskError as e:
            raise SystemExit(f"rotlab-hub: {e}") from None
        disks.prepare_exchange(settings)
        log(f"{len(made)} learner(s) each on a disk of {settings['user_disk_limit']} (home and submissions): "
            f"{Path(settings['disks'])}")
    else:
        log("no disk per learner (user_disk_limit 0): one learner can fill the disk of the homes and the exchange")
    return settings


# --- the image for Zero to JupyterHub (hub/z2jh) -------------------------------------------------

IMAGE_REPO_DIR = "/srv/rotlab"          # repo2docker --target-repo-dir: not under the home volume
IMAGE_EXCHANGE = "/srv/nbgrader/exchange"  # the shared exchange volume's mount (hub/z2jh/config.yaml)
# solutions/ and tools/hidden_tests.py hold the answers and the hidden tests' inputs: the image is the learners' too
IMAGE_LEAVE_OUT = ("solutions", "hidden_tests.py", "tests", "benchmarks", ".ci", "site")
IMAGE_REQUIREMENTS = """\
# repo2docker's requirements for rotlab's class image (written by `python3 -m rotlab_hub image`).
# The course package (its dependencies come from pyproject.toml), nbgrader and the exchange plugins.
.
./hub
nbgrader>=0.9
# the single-user server's JupyterHub, as the chart's hub (jupyterhub 4.4.0 runs JupyterHub 5.5)
jupyterhub>=5.5,<6
"""


def image_context(dest: Path, source: Path = REPO, course_id: str = DEFAULTS["course_id"]) -> Path:
    """The folder to build the Zero to JupyterHub image from with repo2docker: the repository without the
    solutions, the tests or the site; binder/requirements.txt installing the course (not editable), nbgrader and
    rotlab_hub; etc/student and etc/instructor, the roles' Jupyter config folders (the chart's hook picks one)."""
    dest = Path(dest)
    if dest.exists():
        raise SystemExit(f"rotlab-hub: {dest} exists; give a new folder")
    shutil.copytree(source, dest, ignore=shutil.ignore_patterns(*IMAGE_LEAVE_OUT, ".git", ".venv", "node_modules",
                                                                "build", "*.egg-info", "__pycache__", ".pytest_cache",
                                                                ".hypothesis", "artifacts", ".ipynb_checkpoints"))
    (dest / "binder" / "requirements.txt").write_text(IMAGE_REQUIREMENTS)
    settings = {"etc": str(dest / "etc"), "course_id": course_id, "exchange": IMAGE_EXCHANGE,
                "course": "/home/jovyan/rotlab-course"}
    write_role_configs(settings)
    return dest


# --- running it ---------------------------------------------------------------------------------

def hub_command(settings: dict) -> list:
    return [str(Path(settings["venv"]) / "bin" / "jupyterhub"), "-f", str(Path(settings["etc"]) / "jupyterhub_config.py")]


def hub_environment(settings: dict) -> dict:
    return {"PATH": f"{Path(settings['venv']) / 'bin'}:/usr/local/bin:/usr/bin:/bin", "LANG": "C.UTF-8",
            "HOME": "/root", "ROTLAB_HUB_SETTINGS": str(Path(settings["etc"]) / "hub.json")}


def mount_disks(settings: dict) -> None:
    """Every learner's disk mounted, and their home on it (after a reboot; the hub also does it at each spawn)."""
    if disks.enabled(settings):
        disks.ensure_all(settings)


def start(settings: dict, log_file=None) -> subprocess.Popen:
    mount_disks(settings)
    return subprocess.Popen(hub_command(settings), cwd=settings["state"], env=hub_environment(settings), stdout=log_file,
                            stderr=subprocess.STDOUT if log_file else None, start_new_session=True)


def private_log(path: Path):
    """The hub's log, opened for appending, readable by root only (it names users, paths and token notes)."""
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND | os.O_NOFOLLOW, 0o600)
    os.fchmod(fd, 0o600)
    return os.fdopen(fd, "ab")


def hub_url(settings: dict) -> str:
    scheme = "https" if settings.get("ssl_cert") else "http"
    return f"{scheme}://{settings['ip']}:{settings['port']}"


def wait_ready(settings: dict, proc: subprocess.Popen | None = None, timeout: float = 60) -> None:
    deadline = time.monotonic() + timeout
    url = hub_url(settings) + "/hub/api/"
    while time.monotonic() < deadline:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"the hub exited with {proc.returncode}")
        try:
            with urllib.request.urlopen(url, timeout=2) as r:
                if r.status == 200:
                    return
        except OSError:
            time.sleep(0.3)
    raise TimeoutError(f"the hub did not answer on {url} within {timeout} s")


def children_of(pid: int) -> list:
    """The pids whose parent is pid (the hub's proxy, services and servers each run in a session of their own)."""
    out = []
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            with contextlib.suppress(OSError, IndexError, ValueError):
                if int((proc / "stat").read_text().rsplit(")", 1)[1].split()[1]) == pid:
                    out.append(int(proc.name))
    return out


def stop(proc: subprocess.Popen, timeout: float = 60) -> None:
    """SIGTERM to the hub: it stops the proxy, the servers and their kernels (LocalProcessSpawner); here it
    spent 30 s stopping the idle culler. Whatever it started and left running (a hub killed mid-cleanup
    leaves its proxy and services: seen with `make hub`) is killed by pid afterwards."""
    if proc.poll() is None:
        children = children_of(proc.pid)
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        for pid in children:
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.kill(pid, signal.SIGKILL)


class Sandbox:
    """A whole hub with throw-away users (names ``rlstuNN``, instructor ``rlstuprof``) under one folder:
    for `make hub`, the tests and the benchmark. Everything it made goes again on ``close()``."""

    GROUP = "rlstugrp"

    def __init__(self, base: Path, students: int = 3, port: int = 8000, cache: Path | None = None,
                 instructor: str = "rlstuprof", via_group: int = 0, **options):
        """``via_group``: the last this many learners are members of the Unix group ``rlstugrp`` (``install
        --students-group``), not listed by name."""
        for name in test_users():  # leftovers of a run that was killed
            remove_user(name)
        self.base = Path(base)
        self.base.mkdir(parents=True, exist_ok=True)
        self.base.chmod(0o755)
        self.students = [f"rlstu{i:02d}" for i in range(1, students + 1)]
        self.instructor = instructor
        self.passwords = {}
        self.proc = None
        cache = Path(cache) if cache else self.base
        self.group = self.GROUP if via_group else None
        listed = self.students[:len(self.students) - via_group]
        try:
            if self.group:
                run(["groupdel", self.group], check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                run(["groupadd", self.group])
            for name in [instructor, *self.students]:
                groups = [self.group] if self.group and name in self.students and name not in listed else []
                self.passwords[name] = create_user(name, self.base / "home" / name, groups=groups)
            self.settings = install(self.base / "hub", instructor, listed, self.group, port=port,
                                    venv=cache / "venv", proxy=cache / "proxy", **options)
        except BaseException:
            self.close()
            raise

    def start(self, log_path: Path | None = None) -> None:
        self._log = private_log(log_path or self.base / "jupyterhub.log")
        self.proc = start(self.settings, self._log)
        wait_ready(self.settings, self.proc)

    @property
    def url(self) -> str:
        return hub_url(self.settings)

    def close(self, remove_files: bool = True) -> None:
        if self.proc is not None:
            stop(self.proc)
            self.proc = None
        for name in [self.instructor, *self.students]:
            with contextlib.suppress(KeyError):
                pwd.getpwnam(name)
                kill_processes_of(name)
                disks.release(getattr(self, "settings", None) or {"disks": str(self.base / "hub" / "disks")}, name)
                remove_user(name)
        if getattr(self, "group", None):
            run(["groupdel", self.group], check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if getattr(self, "settings", None):
            from rotlab_hub import limits
            from rotlab_hub.config import cgroup_name

            limits.remove_group(cgroup_name(self.settings))
        if remove_files:
            shutil.rmtree(self.base / "hub", ignore_errors=True)
            shutil.rmtree(self.base / "home", ignore_errors=True)


# --- command line -------------------------------------------------------------------------------

def _settings(prefix) -> dict:
    return json.loads((Path(prefix) / "etc" / "hub.json").read_text())


def command_line() -> argparse.ArgumentParser:
    """``python -m rotlab_hub``'s arguments (their defaults: ``config.DEFAULTS``)."""
    parser = argparse.ArgumentParser(prog="python -m rotlab_hub", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("install", help="install or update the hub for existing Unix users")
    p.add_argument("--prefix", type=Path, required=True)
    p.add_argument("--instructor", required=True, help="the instructor's Unix user")
    p.add_argument("--students", default="", help="learners' Unix users, comma-separated")
    p.add_argument("--students-group", help="or: every member of this Unix group is a learner")
    p.add_argument("--source", type=Path, default=REPO, help="the repository to build from (default: this one)")
    p.add_argument("--ip", default=DEFAULTS["ip"], help=f"where the hub listens (default {DEFAULTS['ip']})")
    p.add_argument("--port", type=int, default=DEFAULTS["port"])
    p.add_argument("--mem-limit", default=DEFAULTS["mem_limit"], help="per server and per kernel (prlimit --as)")
    p.add_argument("--cull-timeout", type=int, default=DEFAULTS["cull_timeout"],
                   help="stop servers idle this many seconds")
    p.add_argument("--user-disk-limit", default=DEFAULTS["user_disk_limit"],
                   help=f"each learner's disk, their home and submissions together (default "
                        f"{DEFAULTS['user_disk_limit']}; grow it by installing again with more; 0: no disks, no limit)")
    p.add_argument("--hints", choices=("nudges", "all"),
                   help="how far hint() goes in the release (make_course.py --hints; default nudges where rotlab has it)")
    p.add_argument("--ssl-cert")
    p.add_argument("--ssl-key")
    for name in ("start", "release"):
        q = sub.add_parser(name)
        q.add_argument("--prefix", type=Path, required=True)
        if name == "release":
            q.add_argument("assignments", nargs="+")
    im = sub.add_parser("image", help="the folder to build the Zero to JupyterHub image from (repo2docker)")
    im.add_argument("dest", type=Path)
    t = sub.add_parser("try", help="a hub with demo users on 127.0.0.1 (make hub); removed again on Ctrl-C")
    t.add_argument("--students", type=int, default=3)
    t.add_argument("--port", type=int, default=8000)
    t.add_argument("--base", type=Path, default=Path("/var/tmp/rotlab-hub-try"))
    return parser


def main(argv=None) -> int:
    parser = command_line()
    args = parser.parse_args(argv)
    if args.command == "image":
        log(f"image context in {image_context(args.dest)}: build it with jupyter-repo2docker --no-run "
            f"--target-repo-dir {IMAGE_REPO_DIR} --image-name IMAGE {args.dest}")
        return 0
    if os.geteuid() != 0:
        parser.error("run it as root: the hub starts each user's server as that user")

    if args.command == "install":
        students = [s for s in args.students.split(",") if s]
        if not students and not args.students_group:
            parser.error("give --students or --students-group")
        if args.students_group:
            grp.getgrnam(args.students_group)
        settings = install(args.prefix, args.instructor, students, args.students_group, args.source.resolve(),
                           ip=args.ip, port=args.port, mem_limit=args.mem_limit, cull_timeout=args.cull_timeout,
                           user_disk_limit=args.user_disk_limit,
                           ssl_cert=args.ssl_cert, ssl_key=args.ssl_key, hints=args.hints)
        log(f"installed; start it with: python3 -m rotlab_hub start --prefix {settings['prefix']}")
        return 0
    if args.command == "start":
        settings = _settings(args.prefix)
        mount_disks(settings)
        os.chdir(settings["state"])
        os.execve(hub_command(settings)[0], hub_command(settings), hub_environment(settings))
    if args.command == "release":
        release(_settings(args.prefix), args.assignments)
        return 0
    if args.command == "try":
        box = Sandbox(args.base, students=args.students, port=args.port, cache=args.base / "cache")
        try:
            release(box.settings, [p.stem.removesuffix("_solutions") for p in sorted(Path(box.settings["instructor_source"], "solutions").glob("*.ipynb"))])
            box.start(args.base / "jupyterhub.log")
            print(f"\nrotlab's class hub: {box.url}  (log: {args.base / 'jupyterhub.log'})")
            for name, password in box.passwords.items():
                role = "instructor (Nbgrader > Formgrader)" if name == box.instructor else "learner"
                print(f"  {name:10} password {password}   {role}")
            print("Ctrl-C stops it and removes these users again.")
            signal.signal(signal.SIGTERM, lambda *a: (_ for _ in ()).throw(KeyboardInterrupt))
            while box.proc.poll() is None:
                time.sleep(1)
        except KeyboardInterrupt:
            pass
        finally:
            box.close()
        return 0
    return 1
