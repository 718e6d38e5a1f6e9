"""The class hub's JupyterHub configuration, from the settings that ``rotlab_hub.deploy`` writes.

``jupyterhub_config.py`` (installed as ``PREFIX/etc/jupyterhub_config.py``) calls
``configure(c, load_settings())``. Everything a class needs is here:

* PAM login: each learner is a Unix user and logs in with their Unix password; the hub lets in
  the listed learners (or the members of a group, each known to the hub from its start, so that
  they can log in over the API at once) and the instructor; nobody is a hub admin;
* ``rotlab_hub.spawner.ClassSpawner`` (``LocalProcessSpawner``): each server runs as its own user, in
  that user's home (0700), from the hub's venv (the rotlab wheel: no ``solutions/``), with the lecture
  notebooks copied in, and listens on a Unix socket that the hub binds in its own root-only folder (no
  TCP port that another learner could take first);
* a memory limit per process (``prlimit --as``: the server and each of its kernels), processes per
  user (``prlimit --nproc``) and one BLAS / OpenMP thread per kernel; and per server (``rotlab_hub.limits``)
  a cgroup (memory, tasks, CPU for the server and all it starts), a private ``/tmp`` and ``/dev/shm`` and
  a procfs that shows the user's own processes only;
* a disk of each learner's own (``rotlab_hub.disks``: a loop-mounted ext4 image of ``user_disk_limit``
  bytes) holding their home and their submissions: a learner at the limit gets "No space left on
  device", nobody else;
* kernels on Unix sockets in a runtime folder of the user's own (``PREFIX/run/NAME``), not on TCP ports;
* per role, a Jupyter config folder (``JUPYTER_CONFIG_PATH``): learners get nbgrader's
  assignment list (fetch, submit, feedback) but not the formgrader; the instructor gets both;
  nbgrader's exchange is ``PREFIX/exchange``, with ``rotlab_hub.exchange``'s plugins;
* idle culling (``jupyterhub-idle-culler``, a hub-managed service with the least scopes it needs);
* everything bound to the settings' ``ip`` (127.0.0.1 unless you say otherwise).
"""

from __future__ import annotations

import grp
import hashlib
import json
import os
import pwd
import shutil
import sys
from pathlib import Path

from rotlab_hub import disks

THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")

#: The settings of ``hub.json`` that have a default, and the defaults: the one place they are written.
#: ``python -m rotlab_hub install`` (``deploy.install`` and its command line) starts from these, and
#: everything that reads settings (``configure``, the commands below, ``rotlab_hub.disks``) reads them
#: through ``with_defaults``, so a ``hub.json`` written before a setting existed gets its default.
DEFAULTS = {
    "course_id": "rotlab",
    "ip": "127.0.0.1",                 # where the hub listens
    "port": 8000,
    "mem_limit": "2G",                 # per process: the server and each kernel (prlimit --as)
    "cull_timeout": 3600,              # stop servers idle this many seconds
    "user_cgroups": True,              # a cgroup per server (rotlab_hub.limits) with the three limits below
    "user_mem_limit": "2G",            # memory of one learner's server and all it starts
    "user_tasks_limit": 256,           # their processes and threads (also RLIMIT_NPROC); 0: no limit
    "user_cpu_limit": 1.0,             # their CPUs; 0: no limit
    "private_mounts": True,            # a mount namespace per server: private /tmp, /dev/shm, procfs
    "user_tmp_size": "1G",
    "user_shm_size": "256M",
    "user_disk_limit": "1G",           # each learner's disk, home and submissions (rotlab_hub.disks); 0: none
    "start_timeout": 120,
    "http_timeout": 120,
    "concurrent_spawn_limit": 100,
}


def with_defaults(settings: dict) -> dict:
    """The settings with every default (``DEFAULTS``) they leave out."""
    return {**DEFAULTS, **settings}
CULLER_SCOPES = ["list:users", "read:users:activity", "read:servers", "delete:servers"]


def load_settings(path: str | os.PathLike | None = None) -> dict:
    path = Path(path or os.environ.get("ROTLAB_HUB_SETTINGS") or Path(__file__).with_name("hub.json"))
    return json.loads(Path(path).read_text(encoding="utf-8"))


def parse_bytes(text) -> int:
    """``"1.5G"`` -> bytes (K, M, G, T: powers of 1024); an int passes through."""
    if isinstance(text, int):
        return text
    units = {"K": 1 << 10, "M": 1 << 20, "G": 1 << 30, "T": 1 << 40}
    text = str(text).strip().upper().rstrip("B").rstrip("I")
    if text and text[-1] in units:
        return int(float(text[:-1]) * units[text[-1]])
    return int(text)


def culler_command(settings: dict, timeout: int | None = None, every: int | None = None) -> list:
    """The idle culler's command line: stop servers idle for ``timeout`` seconds, checking every ``every``."""
    settings = with_defaults(settings)
    timeout = settings["cull_timeout"] if timeout is None else timeout
    every = settings.get("cull_every", max(10, min(300, timeout // 4))) if every is None else every
    return [str(Path(settings["venv"]) / "bin" / "python"), "-m", "jupyterhub_idle_culler",
            f"--timeout={int(timeout)}", f"--cull-every={int(every)}", "--concurrency=5"]


def spawner_command(settings: dict) -> list:
    """prlimit: the memory limit per process (address space), and the user's processes and threads (RLIMIT_NPROC:
    counted over all of the user's, it holds even where the hub has no cgroup to put the server in)."""
    settings = with_defaults(settings)
    venv = Path(settings["venv"])
    limit = parse_bytes(settings["mem_limit"])
    tasks = int(settings["user_tasks_limit"])  # 0: none
    return ["prlimit", f"--as={limit}", *([f"--nproc={tasks}"] if tasks else []), "--", str(venv / "bin" / "python"),
            "-m", "rotlab_hub.singleuser"]


def cgroup_name(settings: dict) -> str:
    """The hub's cgroup: one per install (its prefix), so that a test's hub and `make hub` never share one."""
    return "rotlab-hub-" + hashlib.sha256(str(settings.get("prefix", settings["state"])).encode()).hexdigest()[:8]


def user_environment(settings: dict, role: str) -> dict:
    venv = Path(settings["venv"])
    env = {var: "1" for var in THREAD_VARS}
    env.update({
        "PATH": f"{venv / 'bin'}:/usr/local/bin:/usr/bin:/bin",  # nbgrader shells out to `alembic`
        "JUPYTER_CONFIG_PATH": str(Path(settings["etc"]) / role),
        "ROTLAB_HUB_NOTEBOOKS": settings["notebooks"],
    })
    return env


# A Unix socket's path holds at most 107 bytes on Linux; a kernel's are RUNTIME/kernel-<uuid>-ipc-<n>.
SOCKET_PATH_MAX = 107
IPC_SUFFIX_LEN = len("/kernel-") + 36 + len("-ipc-99")


def runtime_dir(settings: dict, name: str) -> Path:
    """The user's private Jupyter runtime folder (connection files, kernel sockets): RUNTIME/NAME, mode 0700."""
    return Path(settings["runtime"]) / name


def kernel_transport(settings: dict, name: str) -> str:
    """``ipc`` (Unix sockets in the user's runtime folder) where the path fits, else ``tcp``.

    With TCP, every server picks its kernels' ports on 127.0.0.1 by itself, and when a class starts its kernels
    at once two servers can pick the same port: a kernel then dies with "Address already in use" and, after
    five restarts on that port, is gone (seen with 40 learners here). Unix sockets in a folder of the user's
    own cannot collide, and no other user can connect to them."""
    if "runtime" not in settings:
        return "tcp"
    return "ipc" if len(str(runtime_dir(settings, name))) + IPC_SUFFIX_LEN <= SOCKET_PATH_MAX else "tcp"


def ensure_runtime_dir(settings: dict, name: str, uid: int, gid: int) -> Path:
    """Make (as root, in the hub) the user's runtime folder, owned by them, 0700. Its parent is root's and
    mode 0711, so no user can create, swap or list anything in it."""
    d = runtime_dir(settings, name)
    if os.path.islink(d) or (os.path.lexists(d) and not os.path.isdir(d)):
        os.unlink(d)
    elif os.path.isdir(d) and os.lstat(d).st_uid != uid:
        shutil.rmtree(d)
    d.mkdir(mode=0o700, exist_ok=True)
    os.chown(d, uid, gid)
    os.chmod(d, 0o700)
    return d


def server_socket(settings: dict, uid: int) -> Path:
    """Where the user's server is reached: a Unix socket the hub binds (as root) in its state folder (root only,
    0700), named by the user's Unix id."""
    return Path(settings["state"]) / "servers" / f"{uid}.sock"


def group_members(group: str) -> list:
    """The Unix group's members: those it lists and those whose primary group it is."""
    g = grp.getgrnam(group)
    return sorted(set(g.gr_mem) | {p.pw_name for p in pwd.getpwall() if p.pw_gid == g.gr_gid})


def role_of(settings: dict, name: str) -> str:
    return "instructor" if name == settings["instructor"] else "student"


def configure(c, settings: dict) -> None:
    settings = with_defaults(settings)
    ip, port = settings["ip"], int(settings["port"])
    state = Path(settings["state"])

    c.JupyterHub.ip = ip
    c.JupyterHub.port = port
    c.JupyterHub.hub_ip = "127.0.0.1"
    c.JupyterHub.hub_port = int(settings.get("hub_port", port + 81))
    c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{int(settings.get('proxy_api_port', port + 1))}"
    c.ConfigurableHTTPProxy.command = [str(Path(settings["proxy"]) / "node_modules" / ".bin" / "configurable-http-proxy")]
    c.ConfigurableHTTPProxy.pid_file = str(state / "jupyterhub-proxy.pid")
    c.JupyterHub.db_url = f"sqlite:///{state / 'jupyterhub.sqlite'}"
    c.JupyterHub.cookie_secret_file = str(state / "jupyterhub_cookie_secret")
    c.JupyterHub.pid_file = str(state / "jupyterhub.pid")
    if settings.get("ssl_cert"):
        c.JupyterHub.ssl_cert, c.JupyterHub.ssl_key = settings["ssl_cert"], settings["ssl_key"]

    # Who may log in: Unix users, with their Unix password (PAM). The instructor is not a hub admin
    # (an admin could open the learners' servers); the formgrader needs no admin rights.
    c.JupyterHub.authenticator_class = "pam"
    c.Authenticator.allowed_users = set(settings.get("students", [])) | {settings["instructor"]}
    if settings.get("students_group"):
        c.PAMAuthenticator.allowed_groups = {settings["students_group"]}
        # and the group's members as of the hub's start, by name: JupyterHub puts the allowed users in its
        # database at start-up, and its API login (POST /hub/api/users/NAME/tokens with the password) answers
        # 403 for a user not in it, so a group member could log in over the API only after a first form login
        try:
            c.Authenticator.allowed_users |= set(group_members(settings["students_group"]))
        except KeyError:
            pass  # no such group (yet): its members are let in by allowed_groups at their first form login
    c.Authenticator.admin_users = set()

    # One server per user, as that user, in their home; the memory limit wraps the server and its kernels.
    c.JupyterHub.spawner_class = "rotlab_hub.spawner.ClassSpawner"  # LocalProcessSpawner, on a Unix socket
    c.ClassSpawner.socket_dir = str(server_socket(settings, 0).parent)
    # limits per learner (rotlab_hub.limits): a cgroup per server, a private /tmp, /dev/shm and procfs
    c.ClassSpawner.cgroup = cgroup_name(settings) if settings["user_cgroups"] else ""
    c.ClassSpawner.memory_max = parse_bytes(settings["user_mem_limit"])
    c.ClassSpawner.tasks_max = int(settings["user_tasks_limit"]) or 1 << 22
    c.ClassSpawner.cpu_max = float(settings["user_cpu_limit"])
    c.ClassSpawner.private_mounts = bool(settings["private_mounts"])
    c.ClassSpawner.tmp_size = parse_bytes(settings["user_tmp_size"])
    c.ClassSpawner.shm_size = parse_bytes(settings["user_shm_size"])
    c.ClassSpawner.needed_paths = [settings[k] for k in ("prefix", "venv", "proxy", "etc", "runtime", "notebooks",
                                                         "exchange", "state") if settings.get(k)]
    c.Spawner.cmd = spawner_command(settings)
    c.Spawner.args = ["--MappingKernelManager.transport_encryption=auto"]
    c.Spawner.notebook_dir = "~"
    c.Spawner.default_url = "/lab/tree/notebooks"
    c.Spawner.mem_limit = settings["mem_limit"]  # shown to the server as MEM_LIMIT
    c.Spawner.start_timeout = int(settings["start_timeout"])
    c.Spawner.http_timeout = int(settings["http_timeout"])

    def pre_spawn_hook(spawner):
        name = spawner.user.name
        env = {**spawner.environment, **user_environment(settings, role_of(settings, name))}
        pw = pwd.getpwnam(name)
        if kernel_transport(settings, name) == "ipc":
            env["JUPYTER_RUNTIME_DIR"] = str(ensure_runtime_dir(settings, name, pw.pw_uid, pw.pw_gid))
            # the server's kernels only: nbgrader's (autograde, validate) stay on TCP, since nbclient's kernel
            # manager, given ipc, names its sockets relative to the working folder (the kernel's differs) and
            # never hears from the kernel (tried here)
            spawner.args = [*spawner.args, "--KernelManager.transport=ipc"]
        spawner.environment = env
        spawner.binds = []
        if disks.enabled(settings) and role_of(settings, name) == "student":
            # the learner's own disk (made and mounted if it is not: a reboot, a group member added since install),
            # their home on it, and in their server's mount namespace the exchange as a folder on it
            disks.ensure(settings, name)
            spawner.binds = disks.exchange_binds(settings, name)

    c.Spawner.pre_spawn_hook = pre_spawn_hook
    c.JupyterHub.concurrent_spawn_limit = int(settings["concurrent_spawn_limit"])

    services = [{"name": "idle-culler", "command": culler_command(settings)}]
    roles = [{"name": "idle-culler", "scopes": CULLER_SCOPES, "services": ["idle-culler"]}]
    for extra in settings.get("extra_services", []):  # e.g. the tests' own culler run
        services.append({"name": extra["name"], "api_token": extra["api_token"]})
        roles.append({"name": extra["name"], "scopes": extra["scopes"], "services": [extra["name"]]})
    c.JupyterHub.services = services
    c.JupyterHub.load_roles = roles
    if settings.get("last_activity_interval"):
        c.JupyterHub.last_activity_interval = int(settings["last_activity_interval"])
