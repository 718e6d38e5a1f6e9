"""Each learner's disk: a size limit on what one learner can put in their home and in the exchange.

Without it, a learner's 2 GiB written into their home or into nbgrader's inbound folder (mode
1777 and 2733, on the root filesystem) went onto the disk the hub itself, its database and every
other learner's home live on: one learner could fill it for all. So every learner gets a
filesystem of their own, an ext4 image of ``user_disk_limit`` bytes (a sparse file: it takes
only what is written), loop-mounted by root:

* ``PREFIX/disks/NAME.img`` (root only, 0600, in a folder root's, 0711): the image;
* ``PREFIX/disks/mnt/NAME`` (its root folder, root's, 0711): where it is mounted, holding
  ``home/`` (the learner's, 0700; bind-mounted on the learner's home from ``/etc/passwd``, so the
  home is the same over SSH as on the hub), ``inbound/`` (the learner's, in the instructor's
  group, set-group-id, 2770: nbgrader's inbound folder for this learner alone) and ``exchange/``
  (root's, 1777: the exchange as the learner's server shows it);
* the learner's server (``rotlab_hub.limits``, in its own mount namespace) sees ``exchange/`` at the
  exchange's place, with the course's real folder in it (released assignments, feedback: the
  instructor's) and their own ``inbound/`` as its inbound (``exchange_binds``): ``nbgrader submit``,
  and anything else a learner writes anywhere in the exchange, lands on their own disk. The
  instructor's collect (``rotlab_hub.exchange.OwnerCheckedCollect``) reads every learner's
  ``inbound/`` beside the exchange's own. The exchange itself stays as nbgrader wants it (1777, its
  inbound 2733: nbgrader's release insists on the first): a learner logged in over SSH, outside
  the hub, writes there and into the host's ``/tmp`` unlimited; keep learners off SSH
  (``DenyGroups`` in ``sshd_config``).

A learner at their limit gets ``ENOSPC`` ("No space left on device") on their own disk, in their
home or in a submission, and nobody else notices. Why not quotas: the usual way on a Debian or
Ubuntu server, user quotas (``usrquota``, ``setquota``), needs the kernel's quota format support
(``CONFIG_QFMT_V2``) and a filesystem mounted with quotas; this machine's kernel has neither quota
format (ext4 refuses ``-O quota``: "The kernel was not built with CONFIG_QUOTA and CONFIG_QFMT_V2";
XFS without ``CONFIG_XFS_QUOTA``; tmpfs without ``CONFIG_TMPFS_QUOTA``), and a quota would
also need the homes and the exchange on one filesystem that has it. A loop-mounted ext4 image
needs only the loop driver and ext4 (in every Debian and Ubuntu kernel), and works the same on any
filesystem underneath. Its cost: a loop device per learner, the images must be mounted again after
a reboot (``start`` and every spawn do it), and a limit is grown in place (``resize2fs``: online
where root may, else while the learner's server is stopped) but never shrunk.
"""

from __future__ import annotations

import contextlib
import os
import pwd
import shutil
import stat
import subprocess
from pathlib import Path

IMAGE_SUFFIX = ".img"
#: the smallest disk that holds a learner's start (the lecture notebooks, Jupyter's and IPython's own files)
SMALLEST = 32 << 20


class DiskError(RuntimeError):
    """A learner's disk cannot be made or mounted (the message says why and what to do)."""


#: mkfs.ext4, losetup, resize2fs, e2fsck, dumpe2fs, runuser are in sbin, which the hub's own PATH leaves out
TOOLS_PATH = "/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"


def _run(cmd, **kw):
    kw.setdefault("check", True)
    kw.setdefault("capture_output", True)
    kw.setdefault("env", {**os.environ, "PATH": TOOLS_PATH, "LC_ALL": "C"})
    return subprocess.run([str(c) for c in cmd], text=True, **kw)


def enabled(settings: dict) -> bool:
    """Whether the learners have disks: the install made their folder (``disks``) and the limit is not 0."""
    from rotlab_hub.config import parse_bytes, with_defaults

    return bool(settings.get("disks")) and parse_bytes(with_defaults(settings)["user_disk_limit"]) > 0


def image(settings: dict, name: str) -> Path:
    return Path(settings["disks"]) / f"{name}{IMAGE_SUFFIX}"


def mount_root(settings: dict, name: str) -> Path:
    return Path(settings["disks"]) / "mnt" / name


def inbound(settings: dict, name: str) -> Path:
    """The learner's own inbound folder, on their disk (the server sees it at the exchange's COURSE/inbound)."""
    return mount_root(settings, name) / "inbound"


def inbound_glob(settings: dict) -> str:
    """Every learner's inbound folder, as a glob (the instructor's collect reads them all)."""
    return str(Path(settings["disks"]) / "mnt" / "*" / "inbound")


def exchange_inbound(settings: dict) -> Path:
    return Path(settings["exchange"]) / settings["course_id"] / "inbound"


def _size(settings: dict) -> int:
    from rotlab_hub.config import parse_bytes, with_defaults

    size = parse_bytes(with_defaults(settings)["user_disk_limit"])
    if size < SMALLEST:
        raise DiskError(f"user_disk_limit {settings['user_disk_limit']} is below {SMALLEST >> 20} MiB, "
                         "too small for a learner's start")
    return size


def _log(*args):
    print("rotlab-hub:", *args, flush=True)


def ensure(settings: dict, name: str) -> Path:
    """Make (first time) and mount the learner's disk, and bind its ``home/`` on their home; returns the disk's
    root. Idempotent: the hub calls it before each of the learner's spawns, ``install`` and ``start`` for all."""
    pw = pwd.getpwnam(name)
    instructor_gid = pwd.getpwnam(settings["instructor"]).pw_gid
    img, root = image(settings, name), mount_root(settings, name)
    size = _size(settings)
    # the images root's alone; the list of disks open (the instructor's collect globs it; the names are passwd's)
    for d, mode in ((Path(settings["disks"]), 0o711), (root.parent, 0o755)):
        d.mkdir(parents=True, exist_ok=True)
        os.chown(d, 0, 0)
        d.chmod(mode)
    fresh = not img.exists()
    if fresh:
        with open(img, "xb") as fh:
            os.fchmod(fh.fileno(), 0o600)
            fh.truncate(size)  # sparse: the host's disk holds only what the learner writes
        _run(["mkfs.ext4", "-q", "-F", "-m", "0", "-L", f"rotlab-{name}"[:16],
              "-E", "lazy_itable_init=1,lazy_journal_init=1,nodiscard,root_owner=0:0", img])
    root.mkdir(exist_ok=True)
    if not fresh:
        _grow(settings, name, size)
    if not os.path.ismount(root):
        # the loop device the image is still on (a server's mount namespace holds it), else a new one: never two
        # devices, and so never two filesystems' worth of caches, over one image
        attached = _loops(img)
        done = _run(["mount", "-o", "nosuid,nodev", attached[0], root] if attached else
                    ["mount", "-o", "loop,nosuid,nodev", img, root], check=False)
        if done.returncode:
            raise DiskError(f"{name}'s disk {img} cannot be mounted ({done.stderr.strip()[-300:]}); this host needs "
                            "loop devices (/dev/loop-control) and ext4, or user_disk_limit 0 (no disks, no limit)")
    root.chmod(0o711)
    home_disk, inbox = root / "home", root / "inbound"
    if not home_disk.exists():
        home_disk.mkdir(mode=0o700)
        os.chown(home_disk, pw.pw_uid, pw.pw_gid)
        home = Path(pw.pw_dir)
        if home.is_dir() and not home.is_symlink() and not _bound(home, root):
            # the home's files so far (useradd's skeleton, or more) come along; they stay underneath, unseen. The
            # learner copies them, so that a link they swap in meanwhile gives them nothing they could not read
            done = _run(["runuser", "-u", name, "--", "cp", "-a", "--", f"{home}/.", home_disk], check=False, cwd="/")
            if done.returncode:
                shutil.rmtree(home_disk, ignore_errors=True)
                raise DiskError(f"{name}'s home {home} could not be copied onto their disk of {size >> 20} MiB "
                                f"({done.stderr.strip()[-300:]}): raise user_disk_limit or clean the home first")
        home_disk.chmod(0o700)
    if not inbox.exists():
        inbox.mkdir()
    view = root / "exchange"  # the exchange, as the learner's server shows it (exchange_binds)
    course = view / settings["course_id"]
    for d in (view, course):  # root's folders, made before the view is opened to all (1777, sticky: they stay)
        if d.is_symlink() or (d.exists() and not d.is_dir()):
            d.unlink()
        d.mkdir(exist_ok=True)
        os.lchown(d, 0, 0)
    course.chmod(0o755)
    view.chmod(0o1777)
    os.chown(inbox, pw.pw_uid, instructor_gid)  # files made in it get the instructor's group (set-group-id)
    inbox.chmod(0o2770)
    bind_home(name, root)
    return root


def _bound(home: Path, root: Path) -> bool:
    """Whether home already shows the disk's home/ (the same device and inode)."""
    with contextlib.suppress(OSError):
        a, b = os.stat(home), os.stat(root / "home")
        return (a.st_dev, a.st_ino) == (b.st_dev, b.st_ino)
    return False


def bind_home(name: str, root: Path) -> None:
    home = Path(pwd.getpwnam(name).pw_dir)
    if _bound(home, root):
        return
    if home.is_symlink() or not home.is_dir():
        raise DiskError(f"{name}'s home {home} is not a folder; fix it first")
    if os.path.ismount(home):
        raise DiskError(f"{name}'s home {home} is a mount point of something else; give the learner "
                         "a home on the root filesystem, or set user_disk_limit 0 and limit it your way")
    _run(["mount", "--bind", root / "home", home])


def _fs_size(img: Path) -> int:
    """The size of the ext4 filesystem in img, from its superblock (the image file may be larger)."""
    head = dict(line.split(":", 1) for line in _run(["dumpe2fs", "-h", img]).stdout.splitlines() if ":" in line)
    return int(head["Block count"]) * int(head["Block size"])


def _loops(img: Path) -> list:
    return [line.split(":", 1)[0] for line in _run(["losetup", "-j", img]).stdout.splitlines() if line]


def _grow(settings: dict, name: str, size: int) -> None:
    """Grow the learner's disk to size, keeping its files; never shrink one. Online (the loop device's capacity,
    then resize2fs on the mounted disk) where root may (it needs CAP_SYS_RESOURCE, which this test machine's root
    lacks: "Permission denied to resize filesystem"); otherwise offline: unmounted, checked, grown, mounted
    again, once no server of the learner's holds it (their server's mount namespace keeps it mounted)."""
    img = image(settings, name)
    have = _fs_size(img)
    if size < have:
        _log(f"{name}'s disk stays at {have >> 20} MiB: a disk is never shrunk (user_disk_limit is {size >> 20} MiB)")
        return
    if size == have:
        return
    if img.stat().st_size < size:
        with open(img, "r+b") as fh:
            fh.truncate(size)
    for device in _loops(img)[:1]:
        _run(["losetup", "-c", device])
        if _run(["resize2fs", device], check=False).returncode == 0:
            _log(f"{name}'s disk grown from {have >> 20} to {size >> 20} MiB (online)")
            return
    release(settings, name)
    if _loops(img):  # still mounted in a server's mount namespace
        _log(f"{name}'s disk stays at {have >> 20} MiB while their server runs: install again once it has stopped")
        return
    _run(["e2fsck", "-f", "-p", img])
    _run(["resize2fs", img])
    _log(f"{name}'s disk grown from {have >> 20} to {size >> 20} MiB")


def release(settings: dict, name: str) -> None:
    """Unmount the learner's home and disk (the test's and `make hub`'s users, before they are removed)."""
    root = mount_root(settings, name)
    if not os.path.ismount(root):
        return
    with contextlib.suppress(KeyError):
        home = Path(pwd.getpwnam(name).pw_dir)
        while _bound(home, root):
            if _run(["umount", home], check=False).returncode:
                _run(["umount", "--lazy", home], check=False)
                break
    if _run(["umount", root], check=False).returncode:
        _run(["umount", "--lazy", root], check=False)


def prepare_exchange(settings: dict) -> None:
    """The course's folder and inbound folder in the exchange, as nbgrader's release makes them (the
    instructor's; the inbound 2733), so that every learner's server can bind them from its first start."""
    pw = pwd.getpwnam(settings["instructor"])
    course = Path(settings["exchange"]) / settings["course_id"]
    for d, mode in ((course, 0o755), (exchange_inbound(settings), 0o2733)):
        if not d.exists():
            d.mkdir()
            os.chown(d, pw.pw_uid, pw.pw_gid)
            d.chmod(mode)


def exchange_binds(settings: dict, name: str) -> list:
    """What the learner's server binds, in order, in its mount namespace (``rotlab_hub.limits``): the learner sees
    the exchange as a folder on their own disk (``exchange/``, 1777 as nbgrader wants its exchange), holding the
    course's real folder (the released assignments, the feedback), whose ``inbound`` is their own disk's. So
    whatever a learner writes anywhere in the exchange lands on their disk. Every source and target is a folder
    that root made under the disk's root (root's, 0711) or the instructor's course folder: no learner can turn
    one into a link for root to follow."""
    root, course = mount_root(settings, name), settings["course_id"]
    real = Path(settings["exchange"])
    st = os.lstat(real / course)
    if not stat.S_ISDIR(st.st_mode) or st.st_uid != pwd.getpwnam(settings["instructor"]).pw_uid:
        raise DiskError(f"the exchange's {real / course} is not the instructor's folder: run install again")
    return [(str(real / course), str(root / "exchange" / course)),
            (str(root / "inbound"), str(root / "exchange" / course / "inbound")),
            (str(root / "exchange"), str(real))]


def usage(settings: dict, name: str) -> tuple:
    """(bytes used, bytes of the disk) of the learner's disk, as df counts them."""
    st = os.statvfs(mount_root(settings, name))
    return (st.f_blocks - st.f_bfree) * st.f_frsize, st.f_blocks * st.f_frsize


def learners(settings: dict) -> list:
    from rotlab_hub.config import group_members

    names = list(settings.get("students", []))
    if settings.get("students_group"):
        with contextlib.suppress(KeyError):
            names += group_members(settings["students_group"])
    return [n for n in dict.fromkeys(names) if n != settings["instructor"]]


def ensure_all(settings: dict) -> list:
    return [ensure(settings, name) for name in learners(settings)]
