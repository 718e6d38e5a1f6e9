r"""The sandbox every grading kernel runs in: the learner's code gets no rights of the grader's.

During ``nbgrader autograde`` (and ``validate``), the kernel that runs a learner's notebook
would otherwise run as whoever grades: the instructor, with the gradebook, the course's
``nbgrader_config.py``, ``source/``, the other students' submissions, the grader's own
package, the instructor's home and tokens all in reach. :class:`SandboxedKernelManager`
(nbgrader's ``Execute`` uses it through ``GradeOutsideKernel.kernel_manager_class``) starts
the kernel under bubblewrap (``bwrap``), with:

- **its own identity**: a new user namespace (uid ``nobody`` inside, no capabilities, no
  further namespaces), a new PID namespace (every process the learner starts dies with the
  kernel: a session leader cannot escape it), and new IPC, UTS and cgroup namespaces;
- **a file system of its own**: read-only, the system's ``/usr``, the Python the grader runs
  (its venv and base installation) and the ``rotlab`` package (nothing else of the folder
  that holds it: an editable install's clone shows only ``rotlab/``, no ``solutions/``); its
  notebook's folder is a size-limited tmpfs holding a copy of that folder's files, and ``/tmp``
  (the scratch ``HOME``) another; all of it is thrown away with the kernel. No course file,
  no home, no other user's file is there;
- **no network**: a new network namespace with only its loopback; the grader talks to it over
  Unix sockets (ZeroMQ ``ipc``) in a private folder bound into the sandbox;
- **limits**: address space, file size, open files and processes (``setrlimit``), and,
  where the grader may create cgroups (as root), a pids and a memory cgroup per kernel
  (``RLIMIT_NPROC`` does not bind a process whose real uid is root);
- **an environment built from nothing**: a scratch ``HOME``, the venv's ``PATH``, one BLAS
  thread, ``NBGRADER_EXECUTION``; no ``JUPYTERHUB_*``, ``JPY_*``, token or instructor path.

The verdict, the gradebook and the results files stay in nbgrader's process, which never
runs learner code (:mod:`rotlab.grading.preprocessors`).

:func:`probe` says whether a sandbox can start on this machine, and if not, why and how to
enable one. Without one, ``GradeOutsideKernel`` refuses to autograde unless the course
opts out by name (``c.GradeOutsideKernel.sandbox = "off"``); the report then says so on
every row.
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import signal
import subprocess
import sys
import sysconfig
import tempfile
import time
from pathlib import Path

from jupyter_client.manager import AsyncKernelManager
from traitlets import Integer, List, Unicode

import rotlab

__all__ = ["SandboxedKernelManager", "SandboxUnavailable", "probe", "bwrap_args", "HOW_TO_ENABLE", "OPT_OUT"]

#: The value of ``c.GradeOutsideKernel.sandbox`` that grades without a sandbox.
OPT_OUT = "off"

HOW_TO_ENABLE = (
    "rotlab grades every notebook in a bubblewrap sandbox, so that a learner's code cannot change the gradebook, "
    "the course or the grader. Install it (Debian/Ubuntu: `sudo apt-get install bubblewrap`; Fedora: `sudo dnf "
    "install bubblewrap`) and allow unprivileged user namespaces if the system forbids them (`sudo sysctl "
    "kernel.unprivileged_userns_clone=1`; Ubuntu 24.04 and later: `sudo sysctl "
    "kernel.apparmor_restrict_unprivileged_userns=0`, or an AppArmor profile for bwrap). On a machine with no "
    "sandbox (macOS, say), grade on one that has it, or, for code you trust, opt out by name: "
    f"c.GradeOutsideKernel.sandbox = {OPT_OUT!r} in nbgrader_config.py (every row of the report then says "
    "'not sandboxed')."
)


class SandboxUnavailable(RuntimeError):
    """No sandbox can start here: the message says why and how to enable one."""


#: Inside the sandbox: the folder of the kernel's sockets, and its connection file (read-only).
SOCKETS, CONNECTION = "/.rotlab-run", "/.rotlab-connection.json"

# Runs outside the sandbox, as the grader, before bwrap: joins the kernel's cgroups, sets the limits, execs bwrap.
# Python in isolated mode with no site: nothing of the course or the environment is imported.
_LAUNCHER = r"""
import os, resource, sys
spec = __import__("json").loads(sys.argv[1])
for procs in spec["cgroups"]:
    with open(procs, "w") as f:
        f.write(str(os.getpid()))
for name, value in spec["rlimits"].items():
    limit = getattr(resource, name)
    hard = resource.getrlimit(limit)[1]  # never above a limit set from outside (a hub's prlimit, say)
    value = value if hard == resource.RLIM_INFINITY else min(value, hard)
    resource.setrlimit(limit, (value, value))
os.execvp(sys.argv[2], sys.argv[2:])
"""

# Runs inside the sandbox as its first process: copies the notebook's folder into the kernel's tmpfs, then
# becomes the kernel. A copy that does not fit (a submission larger than the disk limit) leaves what fit.
_PRELUDE = 'cp -R -p /.rotlab-notebook/. . 2>/dev/null; cp -R /.rotlab-home/. "$HOME" 2>/dev/null; exec "$@"'


@functools.lru_cache(maxsize=None)
def _bwrap() -> str | None:
    return shutil.which("bwrap") or next((p for p in ("/usr/bin/bwrap", "/usr/local/bin/bwrap") if os.access(p, os.X_OK)),
                                         None)


@functools.lru_cache(maxsize=None)
def _python_roots() -> tuple:
    """The folders the grader's Python needs, read-only: the venv, the base installation, rotlab's package."""
    roots = {sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix,
             str(Path(sys.executable).parent)}
    for key in ("stdlib", "platstdlib", "purelib", "platlib"):
        path = sysconfig.get_paths().get(key)
        if path:
            roots.add(path)
    # the interpreter the venv's python links to (pyenv's, say): its real folder
    roots.add(str(Path(os.path.realpath(sys.executable)).parent.parent))
    roots.add(str(Path(rotlab.__file__).resolve().parent))
    roots = sorted({os.path.realpath(r) for r in roots if r and os.path.isdir(r)} | {r for r in roots if r and os.path.isdir(r)})
    # drop the ones inside another, and the system's /usr (bound whole)
    out = []
    for r in roots:
        if r == "/usr" or r.startswith("/usr/"):
            continue
        if any(r != o and r.startswith(o.rstrip("/") + "/") for o in roots if not (o == "/usr" or o.startswith("/usr/"))):
            continue
        out.append(r)
    return tuple(out)


def bwrap_args(*, workdir: str, source: str | None, home_seed: str | None, connection: str | None, disk: int,
               env: dict, package: str | None = None, hide=()) -> list[str]:
    """The bwrap command line up to (not including) the command that runs inside.

    ``package``: a folder bound, read-only, in place of the ``rotlab`` package (the bare package of
    :mod:`rotlab.grading.bare`); ``hide``: folders shown empty (scipy's ``spatial/transform`` there).
    """
    args = [_bwrap() or "bwrap",
            "--unshare-all", "--unshare-user", "--disable-userns", "--die-with-parent", "--new-session",
            "--cap-drop", "ALL", "--uid", "65534", "--gid", "65534", "--hostname", "rotlab-sandbox",
            "--ro-bind", "/usr", "/usr"]
    for name in ("bin", "sbin", "lib", "lib32", "lib64", "libx32"):
        path = Path("/") / name
        if path.is_symlink():
            args += ["--symlink", os.readlink(path), str(path)]
        elif path.is_dir():
            args += ["--ro-bind", str(path), str(path)]
    for etc in ("/etc/ld.so.cache", "/etc/localtime", "/etc/alternatives", "/etc/fonts", "/etc/mime.types",
                "/etc/ssl/certs"):
        if os.path.exists(etc):
            args += ["--ro-bind", etc, etc]
    # /tmp first: what is bound below may lie in it (a course, a venv or a clone in /tmp)
    args += ["--proc", "/proc", "--dev", "/dev", "--size", str(disk), "--tmpfs", "/tmp"]
    for root in _python_roots():
        args += ["--ro-bind", root, root]
        real = os.path.realpath(root)
        if real != root:
            args += ["--ro-bind", real, real]
    if package:
        for target in sorted({str(Path(rotlab.__file__).parent), str(Path(rotlab.__file__).resolve().parent)}):
            args += ["--ro-bind", package, target]
    for folder in hide:
        if os.path.isdir(folder):
            args += ["--size", "4096", "--tmpfs", folder, "--remount-ro", folder]
    args += ["--size", str(disk), "--tmpfs", workdir,
             # the kernel's Unix sockets: a small tmpfs of its own, which the grader reaches through /proc/PID/root
             "--size", str(1 << 20), "--tmpfs", SOCKETS]
    if connection:
        args += ["--ro-bind", connection, CONNECTION]
    if source:
        args += ["--ro-bind", source, "/.rotlab-notebook"]
    if home_seed:
        args += ["--ro-bind", home_seed, "/.rotlab-home"]
    args += ["--remount-ro", "/", "--clearenv"]
    for key, value in env.items():
        args += ["--setenv", key, value]
    args += ["--chdir", workdir]
    return args


def _sandbox_env(venv_bin: str, execution: str | None) -> dict:
    env = {"HOME": "/tmp/home", "PATH": f"{venv_bin}:/usr/local/bin:/usr/bin:/bin", "LANG": "C.UTF-8",
           "TMPDIR": "/tmp", "IPYTHONDIR": "/tmp/home/.ipython", "MPLCONFIGDIR": "/tmp/home/.config/matplotlib",
           "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "NUMEXPR_NUM_THREADS": "1",
           "PYTHONNOUSERSITE": "1", "PYTHONDONTWRITEBYTECODE": "1", "USER": "nobody", "LOGNAME": "nobody",
           # the kernel's parent is the sandbox's init (pid 1): ipykernel then neither polls it nor prints its
           # "When using the `ipython kernel` entry point, Ctrl-C will not work" note
           "JPY_PARENT_PID": "1"}
    if execution:
        env["NBGRADER_EXECUTION"] = execution
    # the grader's own rotlab (its folder holds nothing else in the sandbox: only the package is bound)
    env["PYTHONPATH"] = str(Path(rotlab.__file__).resolve().parent.parent)
    return env


@functools.lru_cache(maxsize=None)
def probe() -> str:
    """A sandbox that runs Python here: its description ("bwrap 0.12.0"); else :class:`SandboxUnavailable`."""
    bwrap = _bwrap()
    if not bwrap:
        raise SandboxUnavailable("bubblewrap (bwrap) is not installed. " + HOW_TO_ENABLE)
    try:
        version = subprocess.run([bwrap, "--version"], capture_output=True, text=True, timeout=20).stdout.strip()
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise SandboxUnavailable(f"bwrap does not run ({exc}). " + HOW_TO_ENABLE) from None
    with tempfile.TemporaryDirectory(prefix="rotlab-probe-") as box:
        work = os.path.join(box, "work")
        os.mkdir(work)
        cmd = bwrap_args(workdir=work, source=None, home_seed=None, connection=None, disk=1 << 20,
                         env=_sandbox_env(str(Path(sys.executable).parent), None))
        cmd += [sys.executable, "-I", "-c", "import json, os; print(json.dumps([os.getuid(), os.listdir('/')]))"]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise SandboxUnavailable(f"bwrap could not start Python ({exc}). " + HOW_TO_ENABLE) from None
        if proc.returncode != 0:
            raise SandboxUnavailable(f"bwrap could not start a sandbox here: {proc.stderr.strip() or proc.stdout.strip()}. "
                                     + HOW_TO_ENABLE)
    return version or "bwrap"


def _cgroup_dirs(name: str) -> dict:
    """Per controller (pids, memory), a new cgroup folder for one kernel, where the grader may create one."""
    base = Path("/sys/fs/cgroup")
    found = {}
    if (base / "cgroup.controllers").exists():  # cgroup v2 only
        enabled = (base / "cgroup.subtree_control").read_text().split() if (base / "cgroup.subtree_control").exists() else []
        if {"pids", "memory"} & set(enabled):
            found["v2"] = base / "rotlab" / name
    else:
        for ctl in ("pids", "memory"):
            if (base / ctl / "cgroup.procs").exists():
                found[ctl] = base / ctl / "rotlab" / name
    made = {}
    for ctl, path in found.items():
        try:
            path.mkdir(parents=True, exist_ok=True)
        except OSError:
            continue
        made[ctl] = path
    return made


def _user_tasks(uid: int) -> int:
    """The tasks (threads included, as RLIMIT_NPROC counts them) that ``uid`` runs on this machine now."""
    count = 0
    for proc in os.scandir("/proc"):
        if not proc.name.isdigit():
            continue
        try:
            with open(f"/proc/{proc.name}/status") as f:
                fields = dict(line.split(":", 1) for line in f if ":" in line)
            if int(fields["Uid"].split()[0]) == uid:
                count += int(fields["Threads"])
        except (OSError, KeyError, ValueError):
            continue
    return count


def _kill_cgroup(path: Path) -> None:
    procs = path / "cgroup.procs"
    for _ in range(50):
        try:
            pids = [int(p) for p in procs.read_text().split()]
        except OSError:
            return
        if not pids:
            break
        for pid in pids:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        time.sleep(0.02)
    try:
        path.rmdir()
    except OSError:
        pass


class SandboxedKernelManager(AsyncKernelManager):
    """A kernel manager whose kernels run in a bubblewrap sandbox (module docstring)."""

    memory = Integer(2 << 30, help="Bytes of memory the kernel may use (address space; a memory cgroup as root)"
                     ).tag(config=True)
    processes = Integer(128, help="Processes and threads the sandbox may hold at once").tag(config=True)
    disk = Integer(256 << 20, help="Bytes the kernel may write, in its notebook's folder and in /tmp each").tag(
        config=True)
    file_size = Integer(128 << 20, help="Bytes of the largest file the kernel may write").tag(config=True)
    open_files = Integer(256, help="Files the kernel may hold open at once").tag(config=True)
    execution = Unicode("autograde", help="NBGRADER_EXECUTION in the kernel").tag(config=True)
    package = Unicode("", help="A folder bound in place of the rotlab package (rotlab.grading.bare); '' for rotlab's own")
    hide = List(Unicode(), help="Folders the kernel sees empty")

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        probe()
        self._box = tempfile.mkdtemp(prefix="rotlab-sandbox-")
        self.transport = "ipc"
        self.connection_file = os.path.join(self._box, "kernel.json")
        self.ip = SOCKETS + "/k"  # as the kernel sees it; the grader's path is set once the sandbox exists
        self._cgroups = {}

    # jupyter_client's interrupt by signal reaches bwrap's process group, not the kernel (a session of its own):
    # ask the kernel to interrupt itself (ipykernel signals its own process group).
    async def _async_interrupt_kernel(self) -> None:
        if self.has_kernel:
            msg = self.session.msg("interrupt_request", content={})
            self._connect_control_socket()
            self.session.send(self._control_socket, msg)
            return
        await super()._async_interrupt_kernel()

    async def _async_launch_kernel(self, kernel_cmd, **kw):
        source = kw.pop("cwd", None)
        source = os.path.realpath(source) if source and os.path.isdir(source) else None
        workdir = source or "/tmp/work"
        given = kw.get("env") or os.environ
        venv_bin = str(Path(sys.executable).parent)
        env = _sandbox_env(venv_bin, given.get("NBGRADER_EXECUTION", self.execution))
        home_seed = self._home_seed()
        inner = bwrap_args(workdir=workdir, source=source, home_seed=home_seed, connection=self.connection_file,
                           disk=self.disk, env=env, package=self.package or None, hide=tuple(self.hide))
        inner += ["/bin/sh", "-c", _PRELUDE, "sh"] + [CONNECTION if a == self.connection_file else a for a in kernel_cmd]
        self._cgroups = _cgroup_dirs(os.path.basename(self._box))
        procs = []
        for ctl, path in self._cgroups.items():
            try:
                if ctl in ("pids", "v2"):
                    (path / "pids.max").write_text(str(self.processes))
                if ctl == "memory":
                    (path / "memory.limit_in_bytes").write_text(str(self.memory))
                if ctl == "v2" and (path / "memory.max").exists():
                    (path / "memory.max").write_text(str(self.memory))
                procs.append(str(path / "cgroup.procs"))
            except OSError:
                continue
        # RLIMIT_NPROC binds at every level of user namespaces: in the sandbox's (its own tasks) and in the
        # grader's (all the grader's user's tasks on the machine). So the limit is what that user runs now plus
        # the sandbox's share: the learner's code may start `processes` tasks, not fewer because the
        # instructor's own server runs kernels. (Root is exempt from it: the pids cgroup holds the kernel there.)
        nproc = self.processes + (_user_tasks(os.getuid()) if os.getuid() != 0 else 0)
        spec = {"cgroups": procs,
                "rlimits": {"RLIMIT_AS": self.memory, "RLIMIT_FSIZE": self.file_size, "RLIMIT_NOFILE": self.open_files,
                            "RLIMIT_NPROC": nproc, "RLIMIT_CORE": 0}}
        cmd = [sys.executable, "-I", "-S", "-c", _LAUNCHER, json.dumps(spec)] + inner
        kw["env"] = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8"}
        kw["cwd"] = self._box
        self.log.debug("rotlab sandbox: %s", cmd)
        await super()._async_launch_kernel(cmd, **kw)
        # The grader's way to the kernel's sockets: through the sandbox's root, seen from here.
        self.ip = f"/proc/{self._sandbox_pid()}/root{SOCKETS}/k"

    def _sandbox_pid(self, seconds: float = 30.0) -> int:
        """The pid (here) of the sandbox's first process, bwrap's child: its root is the sandbox's."""
        pid = self.provisioner.pid
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            try:
                children = Path(f"/proc/{pid}/task/{pid}/children").read_text().split()
            except OSError:
                children = []
            if children:
                return int(children[0])
            if self.provisioner.process is not None and self.provisioner.process.poll() is not None:
                raise RuntimeError(f"the grading sandbox did not start (bwrap exited with {self.provisioner.process.returncode})")
            time.sleep(0.005)
        raise RuntimeError("the grading sandbox did not start within 30 s")

    def _home_seed(self) -> str | None:
        """matplotlib's font cache for the scratch HOME (else each kernel builds it again: seconds).

        Found where matplotlib keeps it (``MPLCONFIGDIR``, else ``$XDG_CACHE_HOME/matplotlib`` or
        ``~/.cache/matplotlib``), without importing matplotlib into the grader."""
        cache = Path(os.environ.get("MPLCONFIGDIR") or Path(os.environ.get("XDG_CACHE_HOME") or
                                                          Path.home() / ".cache") / "matplotlib")
        fonts = sorted(cache.glob("fontlist-*.json")) if cache.is_dir() else []
        if not fonts:
            return None
        seed = os.path.join(self._box, "home")
        target = Path(seed) / ".config" / "matplotlib"
        target.mkdir(parents=True, exist_ok=True)
        for f in fonts:
            shutil.copy2(f, target / f.name)
        return seed

    async def _async_cleanup_resources(self, restart: bool = False) -> None:
        await super()._async_cleanup_resources(restart=restart)
        if not restart:
            self.remove_sandbox()

    def remove_sandbox(self) -> None:
        """Kill whatever is left in the kernel's cgroups and remove its folder."""
        for path in self._cgroups.values():
            _kill_cgroup(path)
        self._cgroups = {}
        shutil.rmtree(self._box, ignore_errors=True)

    def __del__(self):
        try:
            self.remove_sandbox()
        except Exception:  # noqa: BLE001 - at interpreter exit
            pass
