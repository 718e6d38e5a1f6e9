"""nbgrader exchange plugins for a hub where every learner is a Unix user.

nbgrader's default exchange (``nbgrader.exchange.default``) files a submission under
``inbound/<student>+<assignment>+<timestamp>+<random>`` and relies on that name staying
secret: the folder itself is made world-writable (0777) and its files world-readable (0644).
And ``nbgrader submit --student SOMEONE`` files it under any name: ``collect`` only warns
that the owner differs ("cheating attempt?") and collects it as SOMEONE's.

* ``PrivateSubmit`` (learners' config: ``c.ExchangeFactory.submit``): the submission is
  readable by its learner and the instructor only: its folders 0770 and its files 0640 (instead
  of 0777 / 0644), all of them in the instructor's group. nbgrader makes the inbound folder
  set-group-id for this, but its copy resets the submission folder's mode before it writes
  ``timestamp.txt`` and ``submission_secret.txt``, which then get the learner's group; they are
  rewritten through a file made in the inbound folder (so in the instructor's group).
* ``OwnerCheckedCollect`` (instructor's config: ``c.ExchangeFactory.collect``): a submission
  whose Unix owner is not the learner it names is not collected; the log says so, and the
  learner's own latest submission is collected instead. Nor is a submission that holds anything
  but folders and regular files of that learner's own: collect runs as the instructor, and
  nbgrader's copy follows symbolic links, so a learner's hand-made submission whose notebook
  links to the course's source notebook was collected as the source, hidden tests and
  solutions included (and a FIFO would stop collect for good). The copy itself opens every file
  without following links and checks what it opened (``os.fwalk``, ``O_NOFOLLOW``, ``fstat``),
  so a link swapped in after the check is not followed either.

A learner's Unix id is their ``/etc/passwd`` entry's; on Zero to JupyterHub (``hub/z2jh``), where the
image's passwd knows no learner, it is ``hashed_uid(name)`` (the chart's ``hub.extraConfig`` runs each
server as that uid) when ``ROTLAB_HUB_HASHED_UIDS=1`` is set in the instructor's environment.
"""

from __future__ import annotations

import hashlib
import os
import pwd
import shutil
import stat
import tempfile

from nbgrader.exchange.default import ExchangeCollect, ExchangeSubmit
from nbgrader.utils import ignore_patterns

DIR_MODE = 0o770
FILE_MODE = 0o640


class PrivateSubmit(ExchangeSubmit):
    """nbgrader's submit, leaving the submission readable by its owner and the instructors' group only."""

    def copy_files(self):
        super().copy_files()
        dest = os.path.join(self.inbound_path, self.assignment_filename)
        group = os.stat(self.inbound_path).st_gid
        for dirpath, dirnames, filenames in os.walk(dest):
            for name in filenames:
                path = os.path.join(dirpath, name)
                if os.stat(path).st_gid != group:
                    self._regroup(path)
                os.chmod(path, FILE_MODE)
            os.chmod(dirpath, DIR_MODE)

    def _regroup(self, path):
        """Give path the inbound folder's group: a learner may not chgrp to a group they are not in, but a
        file they create in a set-group-id folder gets its group, and a rename keeps it."""
        fd, tmp = tempfile.mkstemp(dir=self.inbound_path, prefix=".rotlab-hub-")
        try:
            with os.fdopen(fd, "wb") as out, open(path, "rb") as src:
                shutil.copyfileobj(src, out)
            os.replace(tmp, path)
        except BaseException:
            os.unlink(tmp)
            raise


UID_BASE, UID_SPAN = 200_000, 1_000_000


def hashed_uid(name: str) -> int:
    """A learner's Unix id where no passwd entry gives one: from their hub name, the same in every pod."""
    return UID_BASE + int.from_bytes(hashlib.sha256(name.encode()).digest()[:8], "big") % UID_SPAN


def uid_of(name: str) -> int | None:
    if os.environ.get("ROTLAB_HUB_HASHED_UIDS") == "1":
        return hashed_uid(name)
    try:
        return pwd.getpwnam(name).pw_uid
    except KeyError:
        return None


def _name_of(uid: int) -> str:
    if os.environ.get("ROTLAB_HUB_HASHED_UIDS") != "1":
        try:
            return pwd.getpwuid(uid).pw_name
        except KeyError:
            pass
    return f"uid {uid}"


def _owner(path: str) -> str:
    return _name_of(os.lstat(path).st_uid)


def refusal(path: str, uid: int | None) -> str | None:
    """Why the submission folder at path may not be collected as the work of the user with Unix id uid (None
    if it may): it, or anything in it, is a symbolic link, is neither a folder nor a regular file, or is not
    that user's. Checked with ``lstat``: nothing is followed."""
    def bad(p, st):
        rel = os.path.relpath(p, os.path.dirname(path))
        if stat.S_ISLNK(st.st_mode):
            return f"{rel} is a symbolic link (to {os.readlink(p)})"
        if not (stat.S_ISREG(st.st_mode) or stat.S_ISDIR(st.st_mode)):
            return f"{rel} is not a regular file"
        if st.st_uid != uid:
            return f"{rel} belongs to {_name_of(st.st_uid)}"
        return None

    reason = bad(path, os.lstat(path))
    if reason or not os.path.isdir(path):
        return reason
    for dirpath, dirnames, filenames in os.walk(path):  # os.walk does not descend into links to folders
        for name in dirnames + filenames:
            p = os.path.join(dirpath, name)
            reason = bad(p, os.lstat(p))
            if reason:
                return reason
    return None


class UnsafeSubmission(Exception):
    pass


class OwnerCheckedCollect(ExchangeCollect):
    """nbgrader's collect, skipping every submission filed under a name other than its Unix owner's, and every
    submission holding a link or anything but that owner's folders and regular files."""

    def _path_to_record(self, path):
        record = super()._path_to_record(path)
        uid = uid_of(record["username"])
        if os.lstat(path).st_uid != uid:
            self.log.error("Not collected: %s is filed as %s's submission but was made by %s",
                           path, record["username"], _owner(path))
            return self._refused(record, path)
        reason = refusal(path, uid)
        if reason:
            self.log.error("Not collected: %s holds more than %s's own files: %s", path, record["username"], reason)
            return self._refused(record, path)
        return record

    @staticmethod
    def _refused(record, path):
        record["forged"] = True
        # a name of its own, so that it never groups with (and hides) the learner's real submissions
        record["username"] = f"\0forged:{path}"
        return record

    def init_src(self):
        super().init_src()
        self.src_records = [r for r in self.src_records if not r.get("forged")]

    def do_copy(self, src, dest, log=None):
        """nbgrader's copy (its ignore, include and size options), opening nothing through a link: a file or
        folder that changed into a link, or into another's file, since ``refusal`` looked stops the copy."""
        student = os.path.basename(src).rsplit("+", 3)[0]
        try:
            self._copy_plain(src, dest, uid_of(student))
        except UnsafeSubmission as e:
            shutil.rmtree(dest, ignore_errors=True)
            self.log.error("Not collected: %s changed while it was copied: %s", src, e)

    def _copy_plain(self, src, dest, uid):
        dir_size = self.get_size(src)
        if dir_size > 1000 * self.coursedir.max_dir_size:
            self.log.error("Directory size is too big")
            raise RuntimeError(f"Directory size is too big. Size is {dir_size}, maximum size is "
                               f"{1000 * self.coursedir.max_dir_size}")
        ignore = ignore_patterns(exclude=self.coursedir.ignore, include=self.coursedir.include,
                                 max_file_size=self.coursedir.max_file_size, log=self.log)
        top = os.open(src, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW)
        try:
            self._check(os.fstat(top), src, uid, stat.S_ISDIR)
            for dirpath, dirnames, filenames, dirfd in os.fwalk(src, dir_fd=None, follow_symlinks=False):
                rel = os.path.relpath(dirpath, src)
                self._check(os.fstat(dirfd), dirpath, uid, stat.S_ISDIR)
                skip = set(ignore(dirpath, dirnames + filenames))
                dirnames[:] = [d for d in dirnames if d not in skip]
                out = os.path.normpath(os.path.join(dest, rel))
                os.makedirs(out, exist_ok=True)
                for name in dirnames + filenames:
                    st = os.lstat(name, dir_fd=dirfd)
                    if stat.S_ISLNK(st.st_mode) or (name in filenames and not stat.S_ISREG(st.st_mode)):
                        raise UnsafeSubmission(f"{os.path.join(rel, name)} is not a plain file")
                for name in filenames:
                    if name in skip:
                        continue
                    fd = os.open(name, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK, dir_fd=dirfd)
                    with os.fdopen(fd, "rb") as fh:
                        st = os.fstat(fd)
                        self._check(st, os.path.join(dirpath, name), uid, stat.S_ISREG)
                        with open(os.path.join(out, name), "wb") as copy:
                            shutil.copyfileobj(fh, copy)
                    os.chmod(os.path.join(out, name), stat.S_IMODE(st.st_mode) & 0o755 | 0o600)
                    os.utime(os.path.join(out, name), ns=(st.st_atime_ns, st.st_mtime_ns))
        finally:
            os.close(top)

    @staticmethod
    def _check(st, path, uid, kind):
        if not kind(st.st_mode):
            raise UnsafeSubmission(f"{path} is not a plain file or folder")
        if st.st_uid != uid:
            raise UnsafeSubmission(f"{path} belongs to {_name_of(st.st_uid)}")
