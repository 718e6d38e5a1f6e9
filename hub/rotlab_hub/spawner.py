"""The class hub's spawner: each user's server as that user, reachable by the hub and its proxy only.

``ClassSpawner`` is JupyterHub's ``LocalProcessSpawner`` (one process per user, run as that Unix user in
their home) with one change to where the server listens. A TCP port on 127.0.0.1 can be bound by any
local user: a learner who binds another's port while that server is stopped receives the other's
requests, token included, once the hub routes to the port (seen here: "ready" in 0.1 s). So no server
listens on TCP. Before it starts the server, the hub (root) binds a Unix socket at
``STATE/servers/UID.sock`` (``config.server_socket``: the hub's state folder, root only, 0700) and
hands the listening socket to the server process (``pass_fds``); ``rotlab_hub.singleuser`` serves on
it (``--sock`` with that path, so Jupyter Server knows it is on a Unix socket). The hub and
configurable-http-proxy, both root, connect to ``http+unix://`` that path; no learner can create,
replace or connect to anything in that folder, their own server's socket included.

It also holds each server to limits per learner (``rotlab_hub.limits``): a cgroup of its own
(memory, tasks, CPU) that the server joins before it becomes the user, and a mount namespace with a
private ``/tmp`` and ``/dev/shm`` and a procfs that shows the learner's own processes only.
"""

from __future__ import annotations

import os
import pwd
import socket
import string
from pathlib import Path

from jupyterhub.spawner import LocalProcessSpawner
from traitlets import Bool, Float, Integer, List, Unicode

from rotlab_hub import limits
from rotlab_hub.config import DEFAULTS, parse_bytes

# Jupyter Server accepts --sock only with its default port (it then binds no port at all).
JUPYTER_DEFAULT_PORT = 8888
# Bytes left as they are in a socket's URL; JupyterHub's HTTP client lowercases the URL's host (yarl),
# so upper-case letters are percent-encoded too, and the path comes back unchanged.
_URL_SAFE = set(string.ascii_lowercase + string.digits + "._-~")
FD_ENV = "ROTLAB_HUB_SERVER_FD"


def socket_url(path) -> str:
    """``http+unix://`` and the socket's path, percent-encoded (every byte but ``[a-z0-9._-~]``)."""
    return "http+unix://" + "".join(c if c in _URL_SAFE else "".join(f"%{b:02X}" for b in c.encode())
                                    for c in str(path))


def bind_server_socket(path: Path) -> socket.socket:
    """A listening Unix socket at path, made by root in a root-only folder (anything at path goes first)."""
    folder = path.parent
    folder.mkdir(mode=0o700, parents=True, exist_ok=True)
    os.chown(folder, 0, 0)
    folder.chmod(0o700)
    if os.path.lexists(path):
        os.unlink(path)
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        sock.bind(str(path))
        os.chmod(path, 0o600)
        sock.listen(128)
    except BaseException:
        sock.close()
        raise
    return sock


class ClassSpawner(LocalProcessSpawner):
    """``LocalProcessSpawner`` whose servers listen on a Unix socket that the hub binds (module docstring)."""

    socket_dir = Unicode(config=True, help="Root-only folder of the servers' Unix sockets (one per Unix id).")
    cgroup = Unicode("", config=True, help="The hub's cgroup (each server gets CGROUP/NAME); empty: none.")
    memory_max = Integer(parse_bytes(DEFAULTS["user_mem_limit"]), config=True,
                         help="Bytes of memory for the server and all it starts.")
    tasks_max = Integer(DEFAULTS["user_tasks_limit"], config=True,
                        help="Processes and threads for the server and all it starts.")
    cpu_max = Float(DEFAULTS["user_cpu_limit"], config=True,
                    help="CPUs (a share of time) for the server and all it starts; 0: no limit.")
    private_mounts = Bool(DEFAULTS["private_mounts"], config=True,
                          help="A mount namespace with a private /tmp, /dev/shm and procfs.")
    tmp_size = Integer(parse_bytes(DEFAULTS["user_tmp_size"]), config=True, help="Bytes of the server's private /tmp.")
    shm_size = Integer(parse_bytes(DEFAULTS["user_shm_size"]), config=True,
                       help="Bytes of the server's private /dev/shm.")
    needed_paths = List(Unicode(), config=True, help="Folders the server needs (a private /tmp would hide them).")
    binds = List(config=True, help="(source, target) folders bind-mounted in the server's mount namespace; set per "
                                   "spawn (the exchange as a folder on the learner's own disk: rotlab_hub.disks).")

    @property
    def socket_path(self) -> Path:
        return Path(self.socket_dir) / f"{pwd.getpwnam(self.user.name).pw_uid}.sock"

    # JupyterHub keeps a server's address as proto, ip and port, and builds its URL as proto://ip:port, which
    # cannot name a Unix socket; a server's connect_url takes precedence over those, for the proxy's route
    # and for the hub's own requests. It is set on every access: JupyterHub makes a new Server object
    # whenever the database's changes.
    def _get_server(self):
        server = LocalProcessSpawner.server.fget(self)
        if server is not None and server.proto == "http+unix":
            url = socket_url(self.socket_path)
            if not server.connect_url.startswith(url + "/"):
                server.connect_url = url
        return server

    server = property(_get_server, LocalProcessSpawner.server.fset)

    def get_args(self):
        return [*super().get_args(), f"--sock={self.socket_path}"]

    def _cgroup_procs(self) -> list:
        """The server's cgroups' ``cgroup.procs`` files that exist (v1: one per controller; v2: one)."""
        if not self.cgroup:
            return []
        root = limits.CGROUP_ROOT
        found = [root / c / self.cgroup / self.user.name / "cgroup.procs" for c in ("memory", "pids", "cpu")]
        found.append(root / self.cgroup / self.user.name / "cgroup.procs")
        return [p for p in found if p.exists()]

    def _preexec(self, procs, tmp_size):
        become_user = self.make_preexec_fn(self.user.name)
        private, shm, hide, binds = self.private_mounts, self.shm_size, True, [tuple(b) for b in self.binds]

        def preexec():
            limits.join(procs)
            if private:
                limits.private_mounts(tmp_size, shm, hide, binds)
            become_user()
        return preexec

    async def start(self):
        procs = []
        if self.cgroup:
            limits.end_cgroup(self._cgroup_procs())  # what a server stopped earlier left (cannot happen: stop ends it)
            try:
                procs = limits.make_cgroup(self.cgroup, self.user.name, self.memory_max, self.tasks_max, self.cpu_max)
            except OSError as e:
                self.log.warning("%s's server runs without a cgroup (%s): no memory, task or CPU limit per learner, "
                                 "only per process", self.user.name, e)
            if not procs:
                self.log.warning("%s's server runs without a cgroup: this host has no writable memory and pids "
                                 "cgroup controllers; only the per-process limits hold", self.user.name)
        tmp_size = self.tmp_size
        home = pwd.getpwnam(self.user.name).pw_dir
        hidden = [p for p in [home, *self.needed_paths] if limits.under(p, "/tmp")]
        if hidden:
            tmp_size = None
            self.log.warning("%s's server keeps the host's /tmp: %s is in it", self.user.name, ", ".join(hidden))
        sock = bind_server_socket(self.socket_path)
        try:
            self.port = JUPYTER_DEFAULT_PORT  # not bound: only so that Jupyter Server accepts --sock
            fd = sock.fileno()
            self.environment = {**self.environment, FD_ENV: str(fd)}
            self.popen_kwargs = {**self.popen_kwargs, "pass_fds": (fd,), "preexec_fn": self._preexec(procs, tmp_size)}
            await super().start()
        finally:
            sock.close()  # the server has its own copy now
        return socket_url(self.socket_path)

    async def stop(self, now=False):
        await super().stop(now=now)
        limits.end_cgroup(self._cgroup_procs())  # the kernels and whatever else the learner left running
        if os.path.lexists(self.socket_path):
            os.unlink(self.socket_path)
