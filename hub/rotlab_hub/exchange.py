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
  so a link swapped in after the check is not followed either. Nor is a submission too big to copy
  (over nbgrader's ``CourseDirectory.max_dir_size``, counting a sparse file whole), with more than
  ``max_entries`` files or folders nesting deeper than ``max_depth``: nbgrader's own collect stopped
  for the whole class at the first submission over its size ("Directory size is too big"), and a walk
  of a deep one would go on without end; the log names the learner and the size, and the rest of the
  class is collected. With learners' disks (``rotlab_hub.disks``) each learner's submissions are on
  their own disk, and ``learner_inbounds`` names those folders.

A learner's Unix id is their ``/etc/passwd`` entry's; on Zero to JupyterHub (``hub/z2jh``), where the
image's passwd knows no learner, it is ``hashed_uid(name)`` (the chart's ``hub.extraConfig`` runs each
server as that uid) when ``ROTLAB_HUB_HASHED_UIDS=1`` is set in the instructor's environment.
"""

from __future__ import annotations

import glob
import hashlib
import os
import pwd
import shutil
import stat
import tempfile

from nbgrader.exchange.default import ExchangeCollect, ExchangeSubmit
from nbgrader.utils import ignore_patterns
from traitlets import Integer, Unicode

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


#: what collect takes from one submission at most: files and folders, and folders deep (the bytes: nbgrader's
#: ``CourseDirectory.max_dir_size``, 100 MB by default). A submission is a notebook or three and two text files.
MAX_ENTRIES = 2000
MAX_DEPTH = 16


def _mib(n: int) -> str:
    return f"{n / (1 << 20):.1f} MiB"


def refusal(path: str, uid: int | None, max_bytes: int | None = None, max_entries: int = MAX_ENTRIES,
            max_depth: int = MAX_DEPTH) -> str | None:
    """Why the submission folder at path may not be collected as the work of the user with Unix id uid (None
    if it may): it, or anything in it, is a symbolic link, is neither a folder nor a regular file, or is not
    that user's; or it holds more than max_bytes (file sizes as ``ls`` gives them, so a sparse file counts
    whole), more than max_entries files and folders, or folders more than max_depth deep. Checked with
    ``lstat``: nothing is followed; the walk stops at the first reason, so it takes no longer than
    max_entries ``lstat`` calls however big or deep the submission is."""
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
    total = entries = 0
    todo = [(path, 0)]
    while todo:
        folder, depth = todo.pop()
        try:
            with os.scandir(folder) as found:
                for entry in found:
                    entries += 1
                    if entries > max_entries:
                        return f"it holds more than {max_entries} files and folders"
                    st = entry.stat(follow_symlinks=False)
                    reason = bad(entry.path, st)
                    if reason:
                        return reason
                    if stat.S_ISDIR(st.st_mode):
                        if depth + 1 >= max_depth:
                            return f"its folders nest more than {max_depth} deep"
                        todo.append((entry.path, depth + 1))
                    else:
                        total += st.st_size
                        if max_bytes is not None and total > max_bytes:
                            return f"it holds {_mib(total)} or more, over collect's limit of {_mib(max_bytes)}"
        except OSError as e:
            return f"{os.path.relpath(folder, os.path.dirname(path))} cannot be read ({e.strerror})"
    return None


class UnsafeSubmission(Exception):
    pass


class OwnerCheckedCollect(ExchangeCollect):
    """nbgrader's collect, skipping every submission filed under a name other than its Unix owner's, every
    submission holding a link or anything but that owner's folders and regular files, and every one too big or
    too deep to copy; it reads the learners' own inbound folders too (``learner_inbounds``)."""

    learner_inbounds = Unicode("", config=True, help=(
        "A glob of more inbound folders (each learner's own, on their disk: rotlab_hub.disks), read beside "
        "the exchange's."))
    max_entries = Integer(MAX_ENTRIES, config=True, help="Files and folders one submission may hold.")
    max_depth = Integer(MAX_DEPTH, config=True, help="How deep one submission's folders may nest.")

    def _max_bytes(self):
        return 1000 * self.coursedir.max_dir_size  # nbgrader's own limit (kilobytes)

    def _path_to_record(self, path):
        """nbgrader's record of the submission at path, marked ``forged`` if it may not be collected (the log
        says why, once: init_src may ask twice)."""
        seen = self.__dict__.setdefault("_records", {})
        if path not in seen:
            seen[path] = self._checked_record(path)
        return dict(seen[path])

    def _checked_record(self, path):
        record = super()._path_to_record(path)
        record["filename"] = path  # absolute: copy_files joins it to the exchange's inbound, which keeps it whole
        uid = uid_of(record["username"])
        if os.lstat(path).st_uid != uid:
            self.log.error("Not collected: %s is filed as %s's submission but was made by %s",
                           path, record["username"], _owner(path))
            return self._refused(record, path)
        reason = refusal(path, uid, self._max_bytes(), self.max_entries, self.max_depth)
        if reason:
            self.log.error("Not collected: %s, %s's submission: %s", path, record["username"], reason)
            return self._refused(record, path)
        return record

    @staticmethod
    def _refused(record, path):
        record["forged"] = True
        # a name of its own, so that it never groups with (and hides) the learner's real submissions
        record["username"] = f"\0forged:{path}"
        return record

    def init_src(self):
        super().init_src()  # its checks, the due date (self.duedate) and the exchange's inbound
        if self.learner_inbounds:  # then the same choice again, over the exchange's and every learner's inbound
            name = f"{self.coursedir.student_id or '*'}+{self.coursedir.assignment_id}+*"
            paths = glob.glob(os.path.join(self.inbound_path, name))
            for folder in sorted(glob.glob(self.learner_inbounds)):
                paths += glob.glob(os.path.join(glob.escape(folder), name))
            groups = {}
            for path in paths:
                record = self._path_to_record(path)
                groups.setdefault(record["username"], []).append(record)
            self.src_records = [self._chosen(v) for v in groups.values()]
        self.src_records = [r for r in self.src_records if not r.get("forged")]

    def _chosen(self, records):
        """The learner's submission to collect, as nbgrader's init_src picks it: the latest, or with
        ``--before-duedate`` the latest before the due date."""
        records = self._sort_by_timestamp(records)
        if self.duedate is not None and self.before_duedate:
            return next((r for r in records if r["timestamp"] <= self.duedate), records[0])
        return records[0]

    def do_copy(self, src, dest, log=None):
        """nbgrader's copy (its ignore, include and size options), opening nothing through a link: a file or
        folder that changed into a link, or into another's file, or grew past the limits since ``refusal``
        looked stops the copy of this submission (and only this one)."""
        student = os.path.basename(src).rsplit("+", 3)[0]
        try:
            self._copy_plain(src, dest, uid_of(student))
        except UnsafeSubmission as e:
            shutil.rmtree(dest, ignore_errors=True)
            self.log.error("Not collected: %s changed while it was copied: %s", src, e)

    def _copy_plain(self, src, dest, uid):
        ignore = ignore_patterns(exclude=self.coursedir.ignore, include=self.coursedir.include,
                                 max_file_size=self.coursedir.max_file_size, log=self.log)
        budget = {"bytes": self._max_bytes(), "entries": self.max_entries}
        top = os.open(src, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW)
        try:
            self._check(os.fstat(top), src, uid, stat.S_ISDIR)
            for dirpath, dirnames, filenames, dirfd in os.fwalk(src, dir_fd=None, follow_symlinks=False):
                rel = os.path.relpath(dirpath, src)
                self._check(os.fstat(dirfd), dirpath, uid, stat.S_ISDIR)
                skip = set(ignore(dirpath, dirnames + filenames))
                dirnames[:] = [d for d in dirnames if d not in skip]
                budget["entries"] -= len(dirnames) + len(filenames)
                if budget["entries"] < 0 or (dirnames and rel.count(os.sep) + 2 >= self.max_depth):
                    raise UnsafeSubmission(f"{rel} grew past {self.max_entries} entries or {self.max_depth} "
                                           "folders deep")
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
                        budget["bytes"] -= st.st_size
                        if budget["bytes"] < 0:
                            raise UnsafeSubmission(f"{os.path.join(rel, name)} took it past {_mib(self._max_bytes())}")
                        with open(os.path.join(out, name), "wb") as copy:
                            _copy_at_most(fh, copy, st.st_size)  # a file still growing stops at its size now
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


def _copy_at_most(src, dest, size: int, chunk: int = 1 << 20) -> None:
    while size > 0:
        data = src.read(min(chunk, size))
        if not data:
            break
        dest.write(data)
        size -= len(data)
