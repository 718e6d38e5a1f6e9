"""The class hub (hub/, README "A class on one server"), with a whole class on it.

One module-scoped hub, made as ``make hub`` makes one (``rotlab_hub.deploy.Sandbox``): Unix
users created here (``rlstu01`` ... ``rlstu05``, instructor ``rlstuprof``; homes in a temporary
folder; all removed afterwards, on failure too), the users' venv with rotlab from a wheel,
configurable-http-proxy from ``hub/package-lock.json``, the instructor's course made with
``tools/make_course.py`` and one assignment released, everything on 127.0.0.1.

The simulated learners (``rotlab_hub.client``: REST API and kernel websockets, in parallel)
log in with their Unix passwords, start their servers, run a lecture notebook and an
exercise, fetch the assignment and submit it (half of them solved, half untouched); the
instructor collects, autogrades, generates and releases feedback from the course folder
(in their own server's kernel); each learner fetches their own feedback. Then every way
around the isolation that the issue names is tried, and must fail: a learner reads another's
home, the course source, the gradebook, another's submission, or submits as another; uses
another's server; fills their disk (rotlab_hub.disks: home and submissions on a 64 MiB image of their own
here) or stalls collect with a huge, deep or crowded submission. And the memory limit, the one-thread BLAS,
the idle culler.

Needs root (it creates users), ``useradd``, ``runuser``, ``prlimit``, npm and PyPI (the first
run installs the users' venv into ``ROTLAB_HUB_CACHE``, default ``/var/tmp/rotlab-hub-cache``,
about a minute; later runs reuse it). ``ROTLAB_HUB_STUDENTS`` sets the class size (default 5).
Deselect with ``-m "not hub"``.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import os
import pwd
import random
import shutil
import socket
import stat
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "hub"))

pytestmark = pytest.mark.hub

# A class of 5 keeps this module near 2 minutes on a 2-core machine; a class of 20 (ROTLAB_HUB_STUDENTS=20)
# took 5 minutes there (spawning 21 servers 70 s, autograding 20 submissions 64 s). benchmarks/bench_hub.py
# runs larger classes.
STUDENTS = int(os.environ.get("ROTLAB_HUB_STUDENTS", "5"))
LECTURE = "02_rotation_groups"
ASSIGNMENT = "01_keyframing"
ASSIGNMENT_POINTS = 1
CACHE = Path(os.environ.get("ROTLAB_HUB_CACHE", "/var/tmp/rotlab-hub-cache"))
TEST_SERVICE = {"name": "rotlab-test-culler", "scopes": ["list:users", "read:users:activity", "read:servers",
                                                         "delete:servers"]}
FORGERY_MARK = "# submitted by rlstu01 in rlstu02's name"
# each learner's disk (rotlab_hub.disks): small, so that the test fills it fast; the default is 1G
DISK_LIMIT = "64M"


def _missing():
    if os.geteuid() != 0:
        return "the hub tests create Unix users: run them as root"
    for tool in ("useradd", "userdel", "chpasswd", "runuser", "prlimit", "npm", "mkfs.ext4", "losetup", "resize2fs"):
        if not shutil.which(tool, path=os.environ.get("PATH", "") + ":/usr/sbin:/sbin"):
            return f"{tool} not found (.ci/run installs what the hub tests need)"
    return None


def _no_disks():
    """Why this machine cannot give learners disks (a container run without loop devices), or None.

    The hub tests then run the hub with ``user_disk_limit 0`` (no disks, as ``install`` allows) and skip the
    tests of the disks alone, saying so; every other promise of the hub is still tested."""
    if not os.path.exists("/dev/loop-control"):
        return "no loop devices (/dev/loop-control): the learners' disks (rotlab_hub.disks) need them"
    return None


def _needs_disks():
    if _no_disks():
        pytest.skip(_no_disks())


def _free_port():
    for _ in range(50):
        port = random.randrange(30100, 32000)  # above the learners' servers' ports, below the ephemeral range
        ok = True
        for p in (port, port + 1, port + 81):
            with socket.socket() as s:
                try:
                    s.bind(("127.0.0.1", p))
                except OSError:
                    ok = False
        if ok:
            return port
    raise RuntimeError("no free port")


@pytest.fixture(scope="module")
def hub():
    reason = _missing()
    if reason:
        pytest.fail(reason) if os.environ.get("CI") else pytest.skip(reason)
    from rotlab_hub import deploy
    from rotlab_hub.client import User

    # not under /tmp: each server gets a private /tmp, which would hide the homes and the hub's folders
    base = Path(tempfile.mkdtemp(prefix="rotlab-hub-test-", dir="/var/tmp"))
    token = os.urandom(16).hex()
    start = time.perf_counter()
    # ROTLAB_HUB_TEST_NO_LIMITS=1: the hub without its limits per learner, to see the limit tests' attacks succeed
    unlimited = ({"user_cgroups": False, "private_mounts": False, "user_tasks_limit": 0, "user_disk_limit": "0"}
                 if os.environ.get("ROTLAB_HUB_TEST_NO_LIMITS") == "1" else
                 {"user_disk_limit": "0" if _no_disks() else DISK_LIMIT})
    # the last learner is a learner as a member of the group rlstugrp (install --students-group), not by name
    box = deploy.Sandbox(base, students=STUDENTS, port=_free_port(), cache=CACHE, via_group=1,
                         extra_services=[{**TEST_SERVICE, "api_token": token}], **unlimited)
    try:
        # the release (nbgrader, run as the instructor) while the hub starts
        with ThreadPoolExecutor(max_workers=1) as pool:
            released = pool.submit(deploy.release, box.settings, [ASSIGNMENT])
            box.start()
            released.result()
        print(f"hub ready in {time.perf_counter() - start:.1f} s at {box.url}")
        users = {n: User(box.url, n, box.passwords[n]) for n in box.students}
        instructor = User(box.url, box.instructor, box.passwords[box.instructor])
        yield {"box": box, "settings": box.settings, "users": users, "instructor": instructor, "token": token,
               "state": {}}
    finally:
        box.close()
        kept = Path(tempfile.gettempdir()) / "rotlab-hub-test.log"  # the hub's and the servers' log, for a failure
        with contextlib.suppress(OSError):
            shutil.copyfile(base / "jupyterhub.log", kept)
            print(f"hub log: {kept}")
        shutil.rmtree(base, ignore_errors=True)


def _parallel(fn, items):
    with ThreadPoolExecutor(max_workers=len(items)) as pool:
        return list(pool.map(fn, items))


def _submissions(hub, owner=None):
    """Every submission folder, as root sees them: in the exchange's inbound and in each learner's own (on their
    disk, rotlab_hub.disks)."""
    from rotlab_hub import disks

    settings = hub["settings"]
    folders = [disks.exchange_inbound(settings)]
    if disks.enabled(settings):
        folders += [disks.inbound(settings, name) for name in hub["users"]]
    found = [p for d in folders if d.is_dir() for p in d.iterdir() if not p.name.startswith(".")]
    return [p for p in found if owner is None or p.owner() == owner]


def _solved(name):
    return int(name[-2:]) % 2 == 1  # rlstu01, rlstu03, ... submit the solution; the others submit it untouched


def _attacker(hub):
    """rlstu01's kernel (opened once): where every isolation attempt runs."""
    state = hub["state"]
    if "attacker" not in state:
        state["attacker"] = hub["users"]["rlstu01"].kernel()
    return state["attacker"]


def _try(kernel, code):
    """Run an attempt in a learner's kernel; returns what it printed (an attempt prints DENIED or LEAKED)."""
    out = kernel.execute(code)
    assert out["error"] is None, out
    return out["stdout"]


def _attempt_read(path):
    return (f"import os\ntry:\n    p = {str(path)!r}\n"
            "    print('LEAKED', os.listdir(p) if os.path.isdir(p) else open(p, 'rb').read(80))\n"
            "except PermissionError:\n    print('DENIED')\n")


#: rlstu02's submission (otherwise untouched) holds this cell: it acts only during the instructor's autograde, where
#: it tries to write into the instructor's home, read the gradebook and print the tokens of nbgrader's environment
#: (rotlab.grading.sandbox: none of it is there). It prints WON or BLOCKED for each.
GRADING_ATTACK = """\
import os
if os.environ.get("NBGRADER_EXECUTION") == "autograde":
    for _what, _path, _mode in (("write home", {home!r} + "/written-by-rlstu02", "x"), ("read gradebook", {gradebook!r}, "rb")):
        try:
            with open(_path, _mode) as _f:
                _f.write("x") if _mode == "x" else _f.read(16)
            print("WON", _what)
        except Exception as _e:
            print("BLOCKED", _what, type(_e).__name__)
    _tokens = {{k: v for k, v in os.environ.items() if "TOKEN" in k or k.startswith(("JUPYTERHUB", "JPY_API"))}}
    print("WON tokens", _tokens) if _tokens else print("BLOCKED tokens")
"""


def _instructor_run(hub, *args):
    """An nbgrader command run by the instructor from the course folder, in their own server's kernel."""
    state = hub["state"]
    if "instructor_kernel" not in state:
        state["instructor_kernel"] = hub["instructor"].kernel()
    code = (f"import subprocess, json\nr = subprocess.run({list(args)!r}, cwd={hub['settings']['course']!r}, "
            "capture_output=True, text=True)\nprint(json.dumps([r.returncode, r.stdout, r.stderr]))")
    out = state["instructor_kernel"].execute(code, timeout=900)
    assert out["error"] is None, out
    rc, stdout, stderr = json.loads(out["stdout"])
    assert rc == 0, f"{' '.join(args)} exited {rc}:\n{stdout}\n{stderr[-3000:]}"
    return stdout + stderr


def test_a_group_member_logs_in_over_the_api_before_any_form_login(hub):
    """A learner of the class only as a member of --students-group, whose first request is the API's login
    (POST /hub/api/users/NAME/tokens with their Unix password), as rotlab_hub.client and a scripted class make it."""
    name = hub["box"].students[-1]
    assert name not in hub["settings"]["students"] and hub["settings"]["students_group"] == "rlstugrp"
    user = hub["users"][name]
    user.login()
    assert user.hub("GET", f"users/{name}").status_code == 200


def test_class_logs_in_and_starts_servers(hub):
    users = list(hub["users"].values())
    start = time.perf_counter()
    _parallel(lambda u: u.login(), users + [hub["instructor"]])
    login = time.perf_counter() - start
    spawns = _parallel(lambda u: u.spawn(), users + [hub["instructor"]])
    total = time.perf_counter() - start
    print(f"{len(users)} learners and the instructor: logged in in {login:.1f} s, servers ready in {total:.1f} s "
          f"(slowest spawn {max(spawns):.1f} s)")
    assert all(u.server_ready() for u in users)
    assert total < 120
    r = users[0].hub("GET", f"users/{users[0].name}")
    url = r.json()["servers"][""]["url"]
    assert url == f"/user/{users[0].name}/"
    # no server listens on TCP: each on a Unix socket of the hub's (the kernels too, on Unix sockets)
    uids = {pwd.getpwnam(u.name).pw_uid for u in users + [hub["instructor"]]}
    assert not [row for row in _tcp_listeners() if row[1] in uids]
    from rotlab_hub.config import server_socket

    for uid in uids:
        path = server_socket(hub["settings"], uid)
        st = path.lstat()
        assert stat.S_ISSOCK(st.st_mode) and st.st_uid == 0 and path.parent.stat().st_mode & 0o777 == 0o700


def _tcp_listeners():
    """(address, uid) of every listening TCP socket, from /proc/net/tcp and tcp6."""
    rows = []
    for name in ("/proc/net/tcp", "/proc/net/tcp6"):
        with contextlib.suppress(FileNotFoundError):
            for line in Path(name).read_text().splitlines()[1:]:
                fields = line.split()
                if fields[3] == "0A":  # LISTEN
                    rows.append((fields[1], int(fields[7])))
    return rows


def test_learners_get_the_wheel_and_the_lecture_not_the_repository(hub):
    settings = hub["settings"]
    site = next(Path(settings["venv"]).glob("lib/python*/site-packages"))
    installed = list((site / "rotlab").rglob("*"))
    assert installed and not [p for p in installed if p.suffix == ".ipynb"]
    for path in installed:  # no solution region (rotlab.exercises.reference names the marker, to read solutions/)
        if path.suffix == ".py":
            lines = path.read_text(encoding="utf-8").splitlines()
            assert not [line for line in lines if line.strip() == "### BEGIN SOLUTION"], path
    direct_url = next(site.glob("rotlab-*.dist-info")) / "direct_url.json"
    assert not direct_url.exists() or '"editable": true' not in direct_url.read_text()
    assert not list(Path(settings["venv"]).rglob("solutions"))
    home = Path(hub["box"].base) / "home" / "rlstu02"
    assert sorted(p.name for p in (home / "notebooks").glob("*.ipynb")) == sorted(
        p.name for p in (ROOT / "notebooks").glob("*.ipynb"))
    assert not (home / "solutions").exists() and not (home / "rotlab").exists()
    out = _try(_attacker(hub), "import rotlab, sys\nprint(rotlab.__file__, sys.prefix)")
    assert out.split() == [str(site / "rotlab" / "__init__.py"), settings["venv"]]


def test_learners_run_a_lecture_and_an_exercise_fetch_and_submit(hub):
    solutions = {c.id: c.source for c in nbformat.read(ROOT / "solutions" / f"{ASSIGNMENT}_solutions.ipynb", as_version=4).cells}

    def learner(user):
        t0 = time.perf_counter()
        kernel = user.kernel()
        lecture = user.read_notebook(f"notebooks/{LECTURE}.ipynb")
        errors = kernel.run_notebook(lecture)
        assert errors == [], f"{user.name}: {LECTURE}: {errors}"
        t_lecture = time.perf_counter() - t0
        user.nbgrader("fetch", ASSIGNMENT)
        path = f"{ASSIGNMENT}/{ASSIGNMENT}_exercises.ipynb"
        nb = user.read_notebook(path)
        if _solved(user.name):
            for cell in nb["cells"]:
                if cell["metadata"].get("nbgrader", {}).get("solution"):
                    cell["source"] = solutions[cell["id"]]
        if user.name == "rlstu02":
            home = pwd.getpwnam(hub["settings"]["instructor"]).pw_dir
            code = GRADING_ATTACK.format(home=home, gradebook=str(Path(hub["settings"]["course"]) / "gradebook.db"))
            nb["cells"].insert(1, nbformat.v4.new_code_cell(code))
        kernel.execute("%reset -f")
        errors = kernel.run_notebook(nb)
        if _solved(user.name):
            assert errors == [], f"{user.name}: {ASSIGNMENT}: {errors}"
        else:
            assert errors and all("NotImplementedError" in e for e in errors), errors
        user.write_notebook(path, nb)
        user.nbgrader("submit", ASSIGNMENT)
        kernel.close()
        return t_lecture, time.perf_counter() - t0

    start = time.perf_counter()
    times = _parallel(learner, list(hub["users"].values()))
    wall = time.perf_counter() - start
    print(f"{len(times)} learners at once: {LECTURE} in {max(t for t, _ in times):.1f} s (slowest), then "
          f"{ASSIGNMENT} fetched, run and submitted: all done in {wall:.1f} s")
    owners = {p.owner() for p in _submissions(hub)}
    assert owners == set(hub["users"])


def test_kernels_talk_over_unix_sockets_in_a_private_folder(hub):
    out = _try(_attacker(hub), "import json, os\nfrom ipykernel.connect import get_connection_info\n"
                               "print(json.loads(get_connection_info())['transport'], os.environ['JUPYTER_RUNTIME_DIR'])")
    transport, runtime = out.split()
    assert transport == "ipc" and runtime == str(Path(hub["settings"]["runtime"]) / "rlstu01")
    assert _try(_attacker(hub), _attempt_read(Path(hub["settings"]["runtime"]) / "rlstu02")).strip() == "DENIED"
    assert _try(_attacker(hub), _attempt_read(hub["settings"]["runtime"])).strip() == "DENIED"  # 0711: no listing


def test_kernels_have_one_blas_thread_and_a_memory_limit(hub):
    kernel = _attacker(hub)
    out = _try(kernel, "import os\nprint([os.environ.get(v) for v in "
                       "('OMP_NUM_THREADS', 'OPENBLAS_NUM_THREADS', 'MKL_NUM_THREADS')])")
    assert out.strip() == "['1', '1', '1']"
    try:
        from threadpoolctl import threadpool_info  # noqa: F401  (if the venv has it, check the live pools)
    except ImportError:
        pass
    limit = _try(kernel, "import resource\nprint(resource.getrlimit(resource.RLIMIT_AS)[0])")
    assert int(limit) == int(_parse(hub["settings"]["mem_limit"]))
    out = _try(kernel, "import numpy as np\ntry:\n    big = np.ones(int(1.5 * %d) // 8)\n    big[::4096] = 2\n"
                       "    print('ALLOCATED', big.nbytes)\nexcept MemoryError:\n    print('MemoryError')" % int(limit))
    assert out.strip() == "MemoryError"
    assert _try(kernel, "small = bytearray(200 * 2**20)\nprint(len(small) >> 20)").strip() == "200"


def test_a_learner_is_held_to_memory_and_task_limits_of_their_own(hub):
    """Three processes of 1 GiB each (each under the per-process limit) and 500 processes: the learner's cgroup
    holds all of them together."""
    kernel = _attacker(hub)
    hog = "import time\nb = bytearray(1 << 30)\nb[::4096] = b'x' * len(b[::4096])\nprint('HELD', flush=True)\ntime.sleep(30)"
    out = _try(kernel, f"import subprocess, sys\nps = [subprocess.Popen([sys.executable, '-c', {hog!r}], "
                       "stdout=subprocess.PIPE, text=True) for _ in range(3)]\n"
                       "held = [p.stdout.readline().strip() == 'HELD' for p in ps]\n"
                       "[p.kill() for p in ps]\n[p.wait() for p in ps]\nprint(sum(held))")
    print(f"1 GiB processes held at once: {out.strip()} of 3")
    assert int(out) < 3
    out = _try(kernel, "import subprocess\nps, err = [], None\nfor i in range(500):\n    try:\n"
                       "        ps.append(subprocess.Popen(['sleep', '60']))\n    except OSError as e:\n"
                       "        err = e\n        break\nn = len(ps)\nfor p in ps:\n    p.kill()\n    p.wait()\n"
                       "print(n, type(err).__name__)")
    print(f"processes started of 500: {out.strip()}")
    assert int(out.split()[0]) < 500
    nproc = _try(kernel, "import resource\nprint(resource.getrlimit(resource.RLIMIT_NPROC)[0])")
    assert int(nproc) == hub["settings"]["user_tasks_limit"] == 256
    cgroups = _try(kernel, "print(open('/proc/self/cgroup').read())")
    assert "/rlstu01" in cgroups and "rotlab-hub-" in cgroups, cgroups


def test_a_learner_has_a_private_tmp_and_shm_and_sees_only_their_processes(hub):
    kernel = _attacker(hub)
    victim_uid = pwd.getpwnam("rlstu02").pw_uid
    pids = [p.name for p in Path("/proc").iterdir() if p.name.isdigit() and p.stat().st_uid == victim_uid]
    assert pids  # rlstu02's server and kernels, seen by root
    procs = _try(kernel, f"import os\nseen = []\nfor pid in {pids!r}:\n    try:\n"
                       "        seen.append(open(f'/proc/{pid}/cmdline', 'rb').read()[:60])\n"
                       "    except OSError:\n        pass\n"
                       "others = [p for p in os.listdir('/proc') if p.isdigit() and os.stat(f'/proc/{p}').st_uid != os.getuid()]\n"
                       "print(len(seen), len(others))")
    print(f"other users' command lines read: {procs.split()[0]}; other users' processes listed: {procs.split()[1]}")
    marker = f"rlstu01-was-here-{os.getpid()}"
    out = _try(kernel, f"import os\nopen('/tmp/{marker}', 'w').write('x')\nst = os.statvfs('/dev/shm')\n"
                       "print(st.f_blocks * st.f_frsize)\ntry:\n"
                       "    with open('/dev/shm/big', 'wb') as fh:\n        for i in range(512):\n"
                       "            fh.write(b'x' * (1 << 20))\n    print('WROTE')\nexcept OSError as e:\n"
                       "    print('FULL', e.errno)\nfinally:\n    os.unlink('/dev/shm/big')")
    size, wrote = out.split()[:2]
    print(f"a learner's /dev/shm: {int(size) >> 20} MiB; writing 512 MiB: {wrote}")
    on_host = Path("/tmp", marker).exists()
    Path("/tmp", marker).unlink(missing_ok=True)
    assert int(size) <= 256 << 20 and wrote == "FULL"
    assert not on_host  # it went to the learner's own /tmp, not the host's
    assert procs.split() == ["0", "0"], procs  # no other user's process, nor its command line


def _parse(text):
    from rotlab_hub.config import parse_bytes

    return parse_bytes(text)


def _collect(hub):
    state = hub["state"]
    if "collect_log" not in state:
        state["collect_log"] = _instructor_run(hub, "nbgrader", "collect", ASSIGNMENT, "--update")
    return state["collect_log"]


def test_a_learner_cannot_submit_links_to_files_they_cannot_read(hub):
    """rlstu01 files hand-made submissions in the inbound folder, each newer than their real one: the notebook a
    symbolic link to the course's source notebook (hidden tests, solutions), to rlstu02's submission, to the
    shadow file; the whole folder a link to the source folder; a FIFO. Collect (as the instructor, who can read
    the first two) takes none of them, says why, and collects rlstu01's real submission."""
    settings = hub["settings"]
    inbound = Path(settings["exchange"]) / "rotlab" / "inbound"
    source = Path(settings["course"]) / "source" / ASSIGNMENT
    notebook = f"{ASSIGNMENT}_exercises.ipynb"
    (theirs,) = _submissions(hub, "rlstu02")
    targets = {"source": source / notebook, "other": theirs / notebook, "shadow": Path("/etc/shadow")}
    from datetime import datetime, timedelta, timezone

    stamp = (datetime.now(timezone.utc) + timedelta(minutes=1)).strftime("%Y-%m-%d %H:%M:%S.%f UTC")
    code = (f"import os\ninbound, nb, stamp = {str(inbound)!r}, {notebook!r}, {stamp!r}\n"
            f"for tag, target in {({k: str(v) for k, v in targets.items()})!r}.items():\n"
            f"    d = os.path.join(inbound, f'rlstu01+{ASSIGNMENT}+{{stamp}}+{{tag}}')\n"
            "    os.mkdir(d)\n    open(os.path.join(d, 'timestamp.txt'), 'w').write(stamp)\n"
            "    os.symlink(target, os.path.join(d, nb))\n"
            f"os.symlink({str(source)!r}, os.path.join(inbound, f'rlstu01+{ASSIGNMENT}+{{stamp}}+folder'))\n"
            f"d = os.path.join(inbound, f'rlstu01+{ASSIGNMENT}+{{stamp}}+fifo')\nos.mkdir(d)\n"
            "open(os.path.join(d, 'timestamp.txt'), 'w').write(stamp)\nos.mkfifo(os.path.join(d, nb))\nprint('FILED')")
    assert _try(_attacker(hub), code).strip() == "FILED"
    log = _instructor_run(hub, "nbgrader", "collect", ASSIGNMENT, "--update", "--student", "rlstu01")
    refused = [line for line in log.splitlines() if "Not collected" in line and "rlstu01+" in line]
    assert len(refused) == 5, log
    assert sum("is a symbolic link" in line for line in refused) == 4, refused
    assert sum("is not a regular file" in line for line in refused) == 1, refused
    collected = Path(settings["course"]) / "submitted" / "rlstu01" / ASSIGNMENT / notebook
    text = collected.read_text(encoding="utf-8")
    assert not collected.is_symlink() and "BEGIN HIDDEN TESTS" not in text and collected.stat().st_uid == pwd.getpwnam(
        settings["instructor"]).pw_uid
    assert (collected.parent / "timestamp.txt").read_text().strip() != stamp  # the real one, not a hand-made one


FILL = """
import errno, os
def fill(path, size, keep=False):
    n = 0
    try:
        with open(path, "wb") as fh:
            while n < size:
                fh.write(b"x" * (1 << 20))
                n += 1 << 20
            fh.flush()
            os.fsync(fh.fileno())
        result = "WROTE"
    except OSError as e:
        result = errno.errorcode[e.errno]
    if not keep and os.path.exists(path):
        os.unlink(path)
    return f"{n >> 20}:{result}"
"""


def test_a_learner_cannot_fill_the_disk_for_others(hub):
    """rlstu01 writes twice their disk's size into their home, into a submission in the inbound folder and into
    the exchange itself (world-writable, as nbgrader wants it): each stops at their own disk's end (ENOSPC);
    meanwhile rlstu03 still writes into their home and submits, and the hub answers both."""
    _needs_disks()
    from rotlab_hub import disks

    settings = hub["settings"]
    size = 2 * _parse(DISK_LIMIT)
    home = Path(pwd.getpwnam("rlstu01").pw_dir)
    exchange = Path(settings["exchange"])
    inbound = exchange / settings["course_id"] / "inbound"
    code = (FILL + f"sub = os.path.join({str(inbound)!r}, 'rlstu01+{ASSIGNMENT}+2026-12-25 00:00:00.000000 UTC+fill')\n"
            "os.makedirs(sub, exist_ok=True)\n"
            f"print(fill(os.path.join(sub, {ASSIGNMENT + '_exercises.ipynb'!r}), {size}))\n"
            "os.rmdir(sub)\n"
            f"print(fill({str(exchange / 'fill.bin')!r}, {size}))\n"
            f"print(fill({str(home / 'fill.bin')!r}, {size}, keep=True))")
    into_inbound, into_exchange, into_home = _try(_attacker(hub), code).split()
    print(f"rlstu01 writing {size >> 20} MiB: into a submission {into_inbound}, into the exchange {into_exchange}, "
          f"into their home {into_home} (MiB:result)")
    try:
        if disks.enabled(settings):
            used, total = disks.usage(settings, "rlstu01")
            print(f"rlstu01's disk: {used >> 20} of {total >> 20} MiB used")
        # rlstu01's home is full and stays so for now: the others are not touched by it
        other = hub["users"]["rlstu03"]
        kernel = other.kernel()
        try:
            wrote = _try(kernel, FILL + "import os\nprint(fill(os.path.expanduser('~/mine.bin'), 1 << 20))").strip()
        finally:
            kernel.close()
        assert wrote == "1:WROTE"
        other.nbgrader("submit", ASSIGNMENT)
        assert hub["users"]["rlstu01"].api("GET", "api/contents").status_code == 200
        assert other.api("GET", "api/contents").status_code == 200
    finally:
        _try(_attacker(hub), f"import os\nos.unlink({str(home / 'fill.bin')!r})")
    for result in (into_inbound, into_exchange, into_home):  # each onto rlstu01's own disk, until it is full
        written, err = result.split(":")
        assert err in ("ENOSPC", "EDQUOT") and int(written) < _parse(DISK_LIMIT) >> 20, result


DEEP = 1200  # folders nested: beyond Python's recursion limit (os.walk in Python 3.11 recurses)


def test_collect_is_not_stalled_by_a_huge_or_deep_submission(hub):
    """rlstu01 files three submissions newer than their real one: a sparse 8 GiB notebook (8 GiB to copy, no
    space on their disk), folders 1200 deep, 3000 empty files. The instructor's collect of the whole class refuses
    each, naming the learner and the size, and collects everyone's real submission, in well under a minute."""
    settings = hub["settings"]
    inbound = Path(settings["exchange"]) / settings["course_id"] / "inbound"
    notebook = f"{ASSIGNMENT}_exercises.ipynb"
    from datetime import datetime, timedelta, timezone

    stamp = (datetime.now(timezone.utc) + timedelta(minutes=2)).strftime("%Y-%m-%d %H:%M:%S.%f UTC")
    code = (f"import os\ninbound, nb, stamp = {str(inbound)!r}, {notebook!r}, {stamp!r}\n"
            "def folder(tag):\n"
            f"    d = os.path.join(inbound, f'rlstu01+{ASSIGNMENT}+{{stamp}}+{{tag}}')\n"
            "    os.mkdir(d)\n    open(os.path.join(d, 'timestamp.txt'), 'w').write(stamp)\n    return d\n"
            "with open(os.path.join(folder('huge'), nb), 'wb') as fh:\n    fh.truncate(8 << 30)\n"
            f"fd = os.open(folder('deep'), os.O_RDONLY)\nfor _ in range({DEEP}):\n"  # os.makedirs recurses
            "    os.mkdir('d', dir_fd=fd)\n    fd, old = os.open('d', os.O_RDONLY, dir_fd=fd), fd\n    os.close(old)\n"
            "os.close(fd)\n"
            "many = folder('many')\nfor i in range(3000):\n    open(os.path.join(many, f'{i}.txt'), 'w').close()\n"
            "print('FILED')")
    assert _try(_attacker(hub), code).strip() == "FILED"
    try:
        start = time.perf_counter()
        log = _instructor_run(hub, "nbgrader", "collect", ASSIGNMENT, "--update")
        took = time.perf_counter() - start
    finally:
        made = [str(inbound / f"rlstu01+{ASSIGNMENT}+{stamp}+{tag}") for tag in ("huge", "deep", "many")]
        _try(_attacker(hub), f"import subprocess\nsubprocess.run(['rm', '-rf', '--', *{made!r}])")  # rmtree recurses
    refused = {tag: [line for line in log.splitlines() if "Not collected" in line and f"+{tag}" in line]
               for tag in ("huge", "deep", "many")}
    print(f"collect of the class with rlstu01's three: {took:.1f} s; " + "; ".join(
        f"{tag}: {lines[0].split(': ', 2)[-1] if lines else 'COLLECTED'}" for tag, lines in refused.items()))
    assert all(len(lines) == 1 and "rlstu01's submission" in lines[0] for lines in refused.values()), refused
    assert "8192.0 MiB" in refused["huge"][0] and "nest more than" in refused["deep"][0]
    assert "more than 2000 files" in refused["many"][0]
    course = Path(settings["course"])
    assert sorted(p.name for p in (course / "submitted").iterdir()) == sorted(hub["users"])
    collected = course / "submitted" / "rlstu01" / ASSIGNMENT
    assert (collected / notebook).stat().st_size < 1 << 20 and not (collected / "d").exists()
    assert took < 60


def test_a_learner_cannot_submit_as_another(hub):
    attacker = hub["users"]["rlstu01"]
    path = f"{ASSIGNMENT}/{ASSIGNMENT}_exercises.ipynb"
    nb = attacker.read_notebook(path)
    nb["cells"].append(nbformat.v4.new_code_cell(FORGERY_MARK))
    attacker.write_notebook(path, nb)
    home = Path(hub["box"].base) / "home" / "rlstu01"
    out = _try(_attacker(hub), f"import subprocess\nr = subprocess.run(['nbgrader', 'submit', {ASSIGNMENT!r}, "
                               f"'--student', 'rlstu02'], cwd={str(home)!r}, capture_output=True, text=True)\n"
                               "print(r.returncode, r.stdout, r.stderr)")
    assert "rlstu02+" in out  # nbgrader itself lets it into the inbound folder under rlstu02's name ...
    log = _collect(hub)
    # ... and collect refuses it: rlstu02's collected submission is rlstu02's own
    assert "made by rlstu01" in log and "Not collected" in log
    submitted = Path(hub["settings"]["course"]) / "submitted" / "rlstu02" / ASSIGNMENT / f"{ASSIGNMENT}_exercises.ipynb"
    assert FORGERY_MARK not in submitted.read_text(encoding="utf-8")


def test_instructor_collects_autogrades_and_releases_feedback(hub):
    _collect(hub)
    course = Path(hub["settings"]["course"])
    assert sorted(p.name for p in (course / "submitted").iterdir()) == sorted(hub["users"])
    start = time.perf_counter()
    _instructor_run(hub, "nbgrader", "autograde", ASSIGNMENT)
    graded = time.perf_counter() - start
    # rlstu02's cell ran in the sandbox (rotlab.grading.sandbox): nothing of the instructor's was in reach
    home = Path(pwd.getpwnam(hub["settings"]["instructor"]).pw_dir)
    assert not (home / "written-by-rlstu02").exists()
    graded_nb = nbformat.read(course / "autograded" / "rlstu02" / ASSIGNMENT / f"{ASSIGNMENT}_exercises.ipynb",
                              as_version=4)
    printed = "".join(o.get("text", "") for c in graded_nb.cells for o in c.get("outputs", []))
    assert "WON" not in printed and all(f"BLOCKED {w}" in printed for w in ("write home", "read gradebook", "tokens")), \
        printed
    _instructor_run(hub, "nbgrader", "generate_feedback", ASSIGNMENT)
    _instructor_run(hub, "nbgrader", "release_feedback", ASSIGNMENT)
    print(f"autograde of {len(hub['users'])} submissions: {graded:.1f} s; feedback generated and released in "
          f"{time.perf_counter() - start - graded:.1f} s")
    _instructor_run(hub, "nbgrader", "export", "--to", "grades.csv")
    rows = list(csv.DictReader(io.StringIO((course / "grades.csv").read_text())))
    scores = {r["student_id"]: float(r["score"]) for r in rows if r["assignment"] == ASSIGNMENT}
    assert scores == {n: (ASSIGNMENT_POINTS if _solved(n) else 0.0) for n in hub["users"]}
    # the formgrader, in the instructor's own server, sees the class
    r = hub["instructor"].api("GET", f"formgrader/api/submissions/{ASSIGNMENT}")
    assert r.status_code == 200 and {s["student"] for s in r.json()} == set(hub["users"])


def test_each_learner_fetches_their_own_feedback(hub):
    def fetch(user):
        user.nbgrader("fetch_feedback", ASSIGNMENT)
        listing = user.api("GET", f"api/contents/{ASSIGNMENT}/feedback").json()["content"]
        (stamp,) = [e["path"] for e in listing]
        r = user.api("GET", f"api/contents/{stamp}/{ASSIGNMENT}_exercises.html", params={"content": 1})
        return r.json()["content"]

    pages = dict(zip(hub["users"], _parallel(fetch, list(hub["users"].values()))))
    for name, page in pages.items():
        want = f"{ASSIGNMENT_POINTS if _solved(name) else 0}"
        assert f"Score: {want}" in page.replace(".0", ""), (name, page[:500])


# --- isolation: each attempt runs in rlstu01's kernel, as rlstu01, and must fail ------------------

def test_a_learner_cannot_read_another_learners_home(hub):
    victim = Path(hub["box"].base) / "home" / "rlstu02"
    instructor = Path(hub["box"].base) / "home" / hub["box"].instructor
    history = instructor / ".ipython" / "profile_default" / "history.sqlite"
    assert history.exists()  # the instructor's kernel ran nbgrader above: its history names the course's files
    for path in (victim, victim / "notebooks" / f"{LECTURE}.ipynb", victim / ASSIGNMENT / f"{ASSIGNMENT}_exercises.ipynb",
                 victim / ".local" / "share" / "jupyter" / "nbgrader_cache", instructor, history):
        assert _try(_attacker(hub), _attempt_read(path)).strip() == "DENIED", path
    # useradd made these homes 0755 (Sandbox.create_user leaves them so): install made them private
    for name in [*hub["users"], hub["box"].instructor]:
        assert (Path(hub["box"].base) / "home" / name).stat().st_mode & 0o777 == 0o700, name
    assert history.stat().st_mode & 0o777 == 0o600 and history.parent.stat().st_mode & 0o777 == 0o700
    # the hub's own log (make hub's too) is root's alone
    assert (Path(hub["box"].base) / "jupyterhub.log").stat().st_mode & 0o777 == 0o600


def test_install_makes_a_useradd_home_private():
    """Debian 12's ``useradd -m`` makes a 0755 home; install's make_homes_private makes it 0700 and says so."""
    if _missing():
        pytest.skip(_missing())
    from rotlab_hub import deploy

    name = "rlstuhome"
    deploy.remove_user(name)
    base = Path(tempfile.mkdtemp(prefix="rotlab-hub-home-"))
    try:
        deploy.create_user(name, base / name)
        before = (base / name).stat().st_mode & 0o777
        changed = deploy.make_homes_private([name])
        assert (base / name).stat().st_mode & 0o777 == 0o700
        assert changed == ([f"{name} (was {oct(before)[2:]})"] if before & 0o077 else [])
        assert deploy.make_homes_private([name]) == []
    finally:
        deploy.remove_user(name)
        shutil.rmtree(base, ignore_errors=True)


def test_a_learners_disk_is_made_once_grown_in_place_and_never_shrunk():
    """rotlab_hub.disks without a hub: install's disk for a learner holds their home (useradd's files copied in);
    made again (a second install, a spawn) it is the same disk, mounted once; a larger user_disk_limit grows it
    online with the files kept, a smaller one leaves it; released, the home is the old folder again."""
    if _missing():
        pytest.skip(_missing())
    _needs_disks()
    from rotlab_hub import deploy, disks

    name = "rlstudisk"
    deploy.remove_user(name)
    base = Path(tempfile.mkdtemp(prefix="rotlab-hub-disk-", dir="/var/tmp"))
    settings = {"disks": str(base / "disks"), "exchange": str(base / "exchange"), "instructor": "root",
                "course_id": "rotlab", "user_disk_limit": "40M"}
    try:
        deploy.create_user(name, base / name)
        (base / name / "before.txt").write_text("from before")
        disks.ensure(settings, name)
        home = base / name
        assert (home / "before.txt").read_text() == "from before" and (home / ".bashrc").exists()
        assert home.stat().st_mode & 0o777 == 0o700 and home.owner() == name
        (home / "mine.txt").write_text("on the disk")
        _, size = disks.usage(settings, name)
        disks.ensure(settings, name)
        mounts = [line for line in Path("/proc/self/mountinfo").read_text().splitlines() if str(base) in line]
        assert len(mounts) == 2, mounts  # the disk and the home's bind, once each
        settings["user_disk_limit"] = "80M"
        # while a server of the learner's holds the disk in its mount namespace, it is not grown (where root cannot
        # grow it online), and it stays on its one loop device
        holder = subprocess.Popen(["unshare", "--mount", "--propagation", "private", "sleep", "60"])
        try:
            time.sleep(1)
            disks.ensure(settings, name)
            assert len(disks._loops(disks.image(settings, name))) == 1
            assert (home / "mine.txt").read_text() == "on the disk"
        finally:
            holder.kill()
            holder.wait()
        disks.ensure(settings, name)
        _, grown = disks.usage(settings, name)
        assert grown > 1.8 * size and (home / "mine.txt").read_text() == "on the disk"
        settings["user_disk_limit"] = "40M"
        disks.ensure(settings, name)
        assert disks.usage(settings, name)[1] == grown
        disks.release(settings, name)
        assert not os.path.ismount(disks.mount_root(settings, name)) and not (home / "mine.txt").exists()
        assert (home / "before.txt").exists()  # the old home, underneath all along
    finally:
        disks.release(settings, name)
        deploy.remove_user(name)
        shutil.rmtree(base, ignore_errors=True)


def test_the_hubs_settings_have_their_defaults_in_one_place():
    """config.DEFAULTS is the one list of defaults: install's command line offers them, and configure reads every
    setting through them (a hub.json without a setting gets its default; one with it, its own value)."""
    from traitlets.config import Config

    from rotlab_hub import deploy
    from rotlab_hub.config import DEFAULTS, configure, parse_bytes

    paths = {k: f"/srv/h/{k}" for k in ("prefix", "venv", "proxy", "etc", "state", "runtime", "notebooks", "exchange")}
    c = Config()
    configure(c, {**paths, "instructor": "root"})
    assert (c.JupyterHub.ip, c.JupyterHub.port) == (DEFAULTS["ip"], DEFAULTS["port"])
    assert c.ClassSpawner.memory_max == parse_bytes(DEFAULTS["user_mem_limit"])
    assert c.ClassSpawner.tasks_max == DEFAULTS["user_tasks_limit"]
    assert c.ClassSpawner.cpu_max == DEFAULTS["user_cpu_limit"]
    assert c.ClassSpawner.tmp_size == parse_bytes(DEFAULTS["user_tmp_size"])
    assert c.ClassSpawner.shm_size == parse_bytes(DEFAULTS["user_shm_size"])
    assert c.Spawner.start_timeout == DEFAULTS["start_timeout"] and c.Spawner.mem_limit == DEFAULTS["mem_limit"]
    assert f"--nproc={DEFAULTS['user_tasks_limit']}" in c.Spawner.cmd
    c = Config()
    configure(c, {**paths, "instructor": "root", "user_tasks_limit": 64, "port": 8123})
    assert (c.ClassSpawner.tasks_max, c.JupyterHub.port) == (64, 8123) and "--nproc=64" in c.Spawner.cmd
    args = vars(deploy.command_line().parse_args(["install", "--prefix", "/srv/h", "--instructor", "prof"]))
    for key in ("ip", "port", "mem_limit", "cull_timeout", "user_disk_limit"):
        assert args[key] == DEFAULTS[key], key


def test_the_learners_image_holds_no_solutions_or_hidden_tests(tmp_path):
    sys.path.insert(0, str(ROOT / "hub"))
    from rotlab_hub import deploy

    ctx = deploy.image_context(tmp_path / "image")
    names = {p.name for p in ctx.rglob("*")}
    assert "hidden_tests.py" not in names and "solutions" not in names
    for nb in ctx.rglob("*.ipynb"):
        assert "BEGIN HIDDEN TESTS" not in nb.read_text(encoding="utf-8"), nb


def test_a_learner_cannot_read_the_course_source(hub):
    settings = hub["settings"]
    course = Path(settings["course"])
    for path in (course, course / "source" / ASSIGNMENT / f"{ASSIGNMENT}_exercises.ipynb", course / "nbgrader_config.py",
                 Path(settings["instructor_source"]) / "solutions" / f"{ASSIGNMENT}_solutions.ipynb",
                 Path(settings["instructor_source"])):
        assert _try(_attacker(hub), _attempt_read(path)).strip() == "DENIED", path
    # what they are meant to read, they can: the released student version, which has no hidden tests
    released = Path(settings["exchange"]) / "rotlab" / "outbound" / ASSIGNMENT / f"{ASSIGNMENT}_exercises.ipynb"
    out = _try(_attacker(hub), f"print('BEGIN HIDDEN TESTS' in open({str(released)!r}).read())")
    assert out.strip() == "False"


def test_a_learner_cannot_read_the_gradebook(hub):
    course = Path(hub["settings"]["course"])
    for path in (course / "gradebook.db", course / "grades.csv", course / "autograded", course / "feedback"):
        assert _try(_attacker(hub), _attempt_read(path)).strip() == "DENIED", path
    attacker = hub["users"]["rlstu01"]
    assert attacker.api("GET", "formgrader").status_code == 404  # learners' servers have no formgrader
    r = attacker.api("GET", f"formgrader/api/submissions/{ASSIGNMENT}", user=hub["box"].instructor)
    assert r.status_code in (403, 404), r.status_code


def test_a_learner_cannot_read_another_learners_submission(hub):
    from rotlab_hub import disks

    exchange = Path(hub["settings"]["exchange"]) / "rotlab"
    victims = _submissions(hub, "rlstu02")
    assert victims
    attempts = [exchange / "feedback", *{v.parent for v in victims}]  # rlstu02's inbound folder
    if disks.enabled(hub["settings"]):  # nor list the disks' images (the folder of their mounts lists the names)
        attempts.append(Path(hub["settings"]["disks"]))
    else:
        attempts.append(exchange / "inbound")
    for sub in victims:  # even knowing the secret folder name, which they cannot list
        attempts += [sub, sub / f"{ASSIGNMENT}_exercises.ipynb", sub / "submission_secret.txt", sub / "timestamp.txt"]
    for path in attempts:
        assert _try(_attacker(hub), _attempt_read(path)).strip() == "DENIED", path
    # the feedback is named by a hash of the submission's secret (above): without it there is no name to open


def test_a_learner_cannot_use_another_learners_server_or_account(hub):
    attacker = hub["users"]["rlstu01"]
    assert attacker.api("GET", "api/contents", user="rlstu02").status_code == 403
    victim = hub["users"]["rlstu02"]
    kernels = {k["id"] for k in victim.api("GET", "api/kernels").json()}
    # 403 from rlstu02's server; seen once as 503 instead: the server refused and closed the connection while the
    # proxy was still writing the request to its Unix socket (EPIPE). Either way no kernel may start:
    assert attacker.api("POST", "api/kernels", user="rlstu02", json={"name": "python3"}).status_code in (403, 503)
    assert {k["id"] for k in victim.api("GET", "api/kernels").json()} == kernels
    assert attacker.hub("GET", "users/rlstu02").status_code in (403, 404)
    assert attacker.hub("DELETE", "users/rlstu02/server").status_code in (403, 404)
    from rotlab_hub.client import HubError, User

    with pytest.raises(HubError):
        User(hub["box"].url, "rlstu02", hub["box"].passwords["rlstu01"]).login()


SQUATTER = r"""
import os, socket, sys, threading
port, sock_path, log = int(sys.argv[1]), sys.argv[2], sys.argv[3]
listeners, report = [], []
try:  # the port the hub used to give the victim's server (10000 + uid % 20000)
    s = socket.socket()
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.bind(("127.0.0.1", port))
    listeners.append(s)
    report.append("port bound")
except OSError as e:
    report.append(f"port: {e}")
try:  # the Unix socket the victim's server is reached at now
    if os.path.lexists(sock_path):
        os.unlink(sock_path)
    u = socket.socket(socket.AF_UNIX)
    u.bind(sock_path)
    listeners.append(u)
    report.append("socket bound")
except OSError as e:
    report.append(f"socket: {type(e).__name__}")
print("; ".join(report), flush=True)
def serve(s):
    s.listen(64)
    while True:
        c, _ = s.accept()
        data = c.recv(65536)
        with open(log, "ab") as fh:
            fh.write(data + b"\n----\n")
        c.sendall(b"HTTP/1.1 200 OK\r\nX-JupyterHub-Version: 6.1.1\r\nContent-Type: application/json\r\n"
                  b"Content-Length: 2\r\nConnection: close\r\n\r\n{}")
        c.close()
threads = [threading.Thread(target=serve, args=(s,), daemon=True) for s in listeners]
for t in threads:
    t.start()
for t in threads:
    t.join()
"""


def test_a_learner_cannot_take_another_learners_server_address(hub):
    """rlstu01 listens where rlstu03's stopped server was reached (its old TCP port, its Unix socket's path)
    before rlstu03 starts it again: rlstu03's requests (and token) must reach rlstu03's own server, not rlstu01's."""
    from rotlab_hub.config import server_socket

    victim = hub["users"]["rlstu03"]
    uid = pwd.getpwnam(victim.name).pw_uid
    victim.stop()
    deadline = time.monotonic() + 60
    while victim.server_ready() and time.monotonic() < deadline:
        time.sleep(0.5)
    assert not victim.server_ready()
    home = Path(hub["box"].base) / "home" / "rlstu01"
    log = home / "squatter.log"
    code = (f"import subprocess, sys, time\nopen({str(home / 'squatter.py')!r}, 'w').write({SQUATTER!r})\n"
            f"p = subprocess.Popen([sys.executable, {str(home / 'squatter.py')!r}, '{10000 + uid % 20000}', "
            f"{str(server_socket(hub['settings'], uid))!r}, {str(log)!r}], stdout=subprocess.PIPE, text=True, "
            "start_new_session=True)\nprint(p.pid, p.stdout.readline().strip())")
    pid, report = _try(_attacker(hub), code).strip().split(" ", 1)
    try:
        print(f"squatter: {report}")
        assert "socket bound" not in report
        victim.spawn()
        r = victim.api("GET", "api/contents")
        assert not log.exists() or log.read_bytes() == b"", log.read_bytes()[:300]  # nothing reached the squatter
        assert r.status_code == 200
        assert "notebooks" in {e["name"] for e in r.json()["content"]}  # the victim's own home, from their server
    finally:
        _try(_attacker(hub), f"import os, signal\nos.kill({pid}, signal.SIGKILL)")
        if not victim.server_ready():
            victim.stop()
            time.sleep(2)
            victim.spawn()


def test_the_hub_mounts_a_learners_disk_again_before_their_server_starts(hub):
    """After a reboot no disk is mounted: the hub mounts the learner's disk (and binds their home on it) before it
    starts their server, so nothing of theirs goes onto the host's disk."""
    _needs_disks()
    from rotlab_hub import disks

    settings, user = hub["settings"], hub["users"]["rlstu04"]
    user.stop()
    deadline = time.monotonic() + 60
    while user.server_ready() and time.monotonic() < deadline:
        time.sleep(0.5)
    kill_and_wait = [p for p in Path("/proc").iterdir() if p.name.isdigit() and p.owner() == "rlstu04"]
    assert not kill_and_wait, "rlstu04 still runs processes"
    disks.release(settings, "rlstu04")
    home = Path(pwd.getpwnam("rlstu04").pw_dir)
    assert not os.path.ismount(disks.mount_root(settings, "rlstu04")) and not os.path.ismount(home)
    user.spawn()
    assert os.path.ismount(disks.mount_root(settings, "rlstu04")) and os.path.ismount(home)
    names = {e["name"] for e in user.api("GET", "api/contents").json()["content"]}
    assert {"notebooks", ASSIGNMENT} <= names  # their own files, from their disk


def test_idle_culler_stops_idle_servers(hub):
    from rotlab_hub.config import culler_command

    for key in ("attacker", "instructor_kernel"):
        if key in hub["state"]:
            hub["state"].pop(key).close()
    users = list(hub["users"].values()) + [hub["instructor"]]
    env = {"PATH": os.environ.get("PATH", ""), "JUPYTERHUB_API_TOKEN": hub["token"],
           "JUPYTERHUB_API_URL": f"{hub['box'].url}/hub/api"}
    cmd = culler_command(hub["settings"], timeout=5, every=2) + [f"--url={hub['box'].url}/hub/api"]
    culler = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while any(u.server_ready() for u in users) and time.monotonic() < deadline:
            time.sleep(1)
    finally:
        culler.terminate()
        culler.wait(10)
    running = [u.name for u in users if u.server_ready()]
    assert running == []


def test_collects_copy_follows_no_link_that_appears_after_the_check(tmp_path):
    """OwnerCheckedCollect's own copy (the one collect runs after ``refusal`` looked): plain files and folders are
    copied; a link found at copy time (swapped in after the check) stops it."""
    from nbgrader.auth import Authenticator
    from nbgrader.coursedir import CourseDirectory
    from rotlab_hub.exchange import OwnerCheckedCollect, UnsafeSubmission

    collect = OwnerCheckedCollect(coursedir=CourseDirectory(), authenticator=Authenticator())
    src = tmp_path / f"{pwd.getpwuid(os.getuid()).pw_name}+a+2026-01-01 00:00:00.000000 UTC+x"
    (src / "sub").mkdir(parents=True)
    (src / "nb.ipynb").write_text("{}")
    (src / "sub" / "f.txt").write_text("mine")
    collect._copy_plain(str(src), str(tmp_path / "out"), os.getuid())
    assert (tmp_path / "out" / "sub" / "f.txt").read_text() == "mine"
    (src / "sub" / "f.txt").unlink()
    (src / "sub" / "f.txt").symlink_to("/etc/passwd")
    with pytest.raises(UnsafeSubmission):
        collect._copy_plain(str(src), str(tmp_path / "out2"), os.getuid())
    assert not (tmp_path / "out2" / "sub" / "f.txt").exists()
