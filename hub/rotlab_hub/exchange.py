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
  learner's own latest submission is collected instead.

A learner's Unix id is their ``/etc/passwd`` entry's; on Zero to JupyterHub (``hub/z2jh``), where the
image's passwd knows no learner, it is ``hashed_uid(name)`` (the chart's ``hub.extraConfig`` runs each
server as that uid) when ``ROTLAB_HUB_HASHED_UIDS=1`` is set in the instructor's environment.
"""

from __future__ import annotations

import hashlib
import os
import pwd
import shutil
import tempfile

from nbgrader.exchange.default import ExchangeCollect, ExchangeSubmit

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


def _owner(path: str) -> str:
    uid = os.stat(path).st_uid
    if os.environ.get("ROTLAB_HUB_HASHED_UIDS") == "1":
        return f"uid {uid}"
    try:
        return pwd.getpwuid(uid).pw_name
    except KeyError:
        return f"uid {uid}"


class OwnerCheckedCollect(ExchangeCollect):
    """nbgrader's collect, skipping every submission filed under a name other than its Unix owner's."""

    def _path_to_record(self, path):
        record = super()._path_to_record(path)
        if os.stat(path).st_uid != uid_of(record["username"]):
            self.log.error("Not collected: %s is filed as %s's submission but was made by %s",
                           path, record["username"], _owner(path))
            record["forged"] = True
            # a name of its own, so that it never groups with (and hides) the learner's real submissions
            record["username"] = f"\0forged:{path}"
        return record

    def init_src(self):
        super().init_src()
        self.src_records = [r for r in self.src_records if not r.get("forged")]
