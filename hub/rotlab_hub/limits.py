"""Limits per learner, not per process: a cgroup per server, and private mounts.

A memory limit per process (``prlimit --as``) lets one learner hold three 1.2 GiB processes; the
number of processes a learner may start was the system's (``ulimit -u`` 96,345); ``/tmp`` and the
24 GiB ``/dev/shm`` tmpfs were shared by all, and procfs showed every user's command lines. So
each server (and everything it starts: kernels, terminals, whatever a learner runs from them) is
put, before it becomes the user, into

* a **cgroup of its own** (``rotlab-hub-XXXX/NAME``): memory (``memory.limit_in_bytes``, with swap
  ``memory.memsw.limit_in_bytes`` where there is one; cgroup v2 ``memory.max``), tasks
  (``pids.max``: processes and threads) and CPU (``cpu.cfs_quota_us``; v2 ``cpu.max``). Where
  systemd runs, ``systemd-run --scope -p MemoryMax= -p TasksMax=`` would do the same; this hub
  writes the cgroup files itself, which works with or without systemd (here: no systemd, cgroup v1
  mounted read-write at ``/sys/fs/cgroup/{memory,pids,cpu}``, cgroup2 with no controllers). On a
  host with neither, the hub logs that it runs without the cgroup, and the per-process memory
  limit and the per-user ``RLIMIT_NPROC`` (``prlimit --nproc``, set in the server's command) hold
  alone. Stopping the server kills what is left in its cgroup (a process started with
  ``start_new_session=True`` outlives its kernel, not its cgroup);
* a **mount namespace of its own**, with a private ``/tmp`` and ``/dev/shm`` (tmpfs, each capped,
  and what is in them counts against the learner's memory cgroup) and a procfs instance mounted
  ``hidepid=invisible`` (the learner sees their own processes only; the host's ``/proc`` is left
  as it is). The host's ``/tmp`` must hold nothing the server needs (its home, the hub's folders):
  where it does, the private ``/tmp`` is left out and the log says so.

Every function that runs in the child (``in_child``) runs between fork and exec, as root.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import signal
import time
from pathlib import Path

CGROUP_ROOT = Path("/sys/fs/cgroup")
CFS_PERIOD = 100_000

CLONE_NEWNS = 0x00020000
MS_NOSUID, MS_NODEV, MS_NOEXEC, MS_BIND, MS_REC, MS_PRIVATE = 2, 4, 8, 4096, 16384, 1 << 18


def _write(path: Path, value) -> None:
    with open(path, "w") as fh:
        fh.write(str(value))


def cgroup_version(root: Path = CGROUP_ROOT) -> int | None:
    """1 or 2: which cgroup hierarchy has the memory and pids controllers writable here; None: neither."""
    if (root / "memory" / "cgroup.procs").exists() and (root / "pids" / "cgroup.procs").exists():
        return 1 if os.access(root / "memory", os.W_OK) and os.access(root / "pids", os.W_OK) else None
    controllers = root / "cgroup.controllers"
    if controllers.exists() and {"memory", "pids"} <= set(controllers.read_text().split()):
        return 2 if os.access(root, os.W_OK) else None
    return None


def make_cgroup(group: str, name: str, memory: int, tasks: int, cpus: float | None,
                root: Path = CGROUP_ROOT) -> list:
    """Make (as root) the server's cgroup with its limits; returns the ``cgroup.procs`` files to join."""
    version = cgroup_version(root)
    if version == 1:
        procs = []
        for controller in ("memory", "pids", "cpu"):
            base = root / controller
            if not (base / "cgroup.procs").exists():
                continue
            d = base / group / name
            d.mkdir(parents=True, exist_ok=True)
            if controller == "memory":
                _write(d / "memory.limit_in_bytes", memory)
                if (d / "memory.memsw.limit_in_bytes").exists():
                    try:
                        _write(d / "memory.memsw.limit_in_bytes", memory)
                    except OSError:  # no swap accounting on this kernel
                        pass
            elif controller == "pids":
                _write(d / "pids.max", tasks)
            else:
                if cpus:
                    _write(d / "cpu.cfs_period_us", CFS_PERIOD)
                    _write(d / "cpu.cfs_quota_us", int(cpus * CFS_PERIOD))
                _weigh_class(base / group, "cpu.shares", 1024, 262144)
            procs.append(d / "cgroup.procs")
        return procs
    if version == 2:
        parent = root / group
        parent.mkdir(exist_ok=True)
        wanted = {"memory", "pids"} | ({"cpu"} if cpus else set())
        for d in (root, parent):
            have = set((d / "cgroup.controllers").read_text().split())
            _write(d / "cgroup.subtree_control", " ".join(f"+{c}" for c in sorted(wanted & have)))
        d = parent / name
        d.mkdir(exist_ok=True)
        _write(d / "memory.max", memory)
        if (d / "memory.swap.max").exists():
            _write(d / "memory.swap.max", 0)
        _write(d / "pids.max", tasks)
        if cpus and (d / "cpu.max").exists():
            _write(d / "cpu.max", f"{int(cpus * CFS_PERIOD)} {CFS_PERIOD}")
        if (parent / "cpu.weight").exists():
            _weigh_class(parent, "cpu.weight", 100, 10000)
        return [d / "cgroup.procs"]
    return []


def _weigh_class(parent: Path, knob: str, one: int, most: int) -> None:
    """The CPU weight of the hub's cgroup: as much as its servers would weigh as processes of their own (one
    each). A cgroup weighs as one process against the processes beside it, so with the default weight the
    whole class would get one process's share of a busy machine (seen here: spawns 3 to 4 times slower)."""
    servers = sum(1 for d in parent.iterdir() if d.is_dir())
    _write(parent / knob, min(most, one * max(1, servers)))


def join(procs_files) -> None:
    """In the child: move this process into the server's cgroups (its children follow)."""
    pid = str(os.getpid())
    for path in procs_files:
        _write(path, pid)


def end_cgroup(procs_files, timeout: float = 2) -> None:
    """SIGKILL whatever is left in the server's cgroups, then remove them."""
    deadline = time.monotonic() + timeout
    for path in procs_files:
        path = Path(path)
        while path.exists():
            pids = [int(p) for p in path.read_text().split()]
            for pid in pids:
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            try:
                path.parent.rmdir()
                break
            except OSError:
                if time.monotonic() > deadline:
                    break
                time.sleep(0.1)


def remove_group(group: str, root: Path = CGROUP_ROOT) -> None:
    """Remove the hub's (empty) cgroup folders, once its servers are gone."""
    for d in (root / "memory" / group, root / "pids" / group, root / "cpu" / group, root / group):
        if d.is_dir():
            for sub in d.iterdir():
                if sub.is_dir():
                    end_cgroup([sub / "cgroup.procs"], timeout=2)
            try:
                d.rmdir()
            except OSError:
                pass


def _libc():
    libc = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
    libc.mount.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_ulong, ctypes.c_char_p]
    return libc


def _check(rc, what):
    if rc != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"{what}: {os.strerror(err)}")


def private_mounts(tmp_size: int | None, shm_size: int, hide_processes: bool = True, binds=()) -> None:
    """In the child, as root: a mount namespace of its own, with a private /tmp (unless tmp_size is None) and
    /dev/shm, a procfs that shows this user's processes only, and each (source, target) of binds bind-mounted,
    in order, with what is mounted under source (the learner's own view of the exchange: rotlab_hub.disks)."""
    libc = _libc()
    _check(libc.unshare(CLONE_NEWNS), "unshare(CLONE_NEWNS)")
    _check(libc.mount(b"none", b"/", None, MS_REC | MS_PRIVATE, None), "mount --make-rprivate /")
    for source, target in binds:
        _check(libc.mount(os.fsencode(source), os.fsencode(target), None, MS_BIND | MS_REC, None),
               f"mount --rbind {source} {target}")
    flags = MS_NOSUID | MS_NODEV
    if tmp_size is not None:
        _check(libc.mount(b"tmpfs", b"/tmp", b"tmpfs", flags, f"size={tmp_size},mode=1777".encode()), "mount /tmp")
    _check(libc.mount(b"tmpfs", b"/dev/shm", b"tmpfs", flags, f"size={shm_size},mode=1777".encode()),
           "mount /dev/shm")
    if hide_processes:
        _check(libc.mount(b"proc", b"/proc", b"proc", flags | MS_NOEXEC, b"hidepid=invisible"),
               "mount proc hidepid=invisible")


def under(path, folder) -> bool:
    path, folder = os.path.realpath(path), os.path.realpath(folder)
    return path == folder or path.startswith(folder.rstrip("/") + "/")
