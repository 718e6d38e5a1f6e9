"""What each user's server runs, as that user: ``python -m rotlab_hub.singleuser [ARGS]``.

On a first start it copies the course's lecture notebooks (``ROTLAB_HUB_NOTEBOOKS``, a
read-only folder of the hub) to ``~/notebooks``; a folder that is there already is left as it
is (the learner's own work). Then it becomes ``jupyterhub-singleuser ARGS`` (same process, so
the memory limit set around it holds for the server and every kernel it starts).
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path


def copy_notebooks(source: Path, home: Path) -> None:
    dest = home / "notebooks"
    if dest.exists() or dest.is_symlink() or not source.is_dir():
        return
    shutil.copytree(source, dest, copy_function=shutil.copyfile)  # the learner's own files, their umask


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    source = os.environ.get("ROTLAB_HUB_NOTEBOOKS")
    if source:
        copy_notebooks(Path(source), Path.home())
    exe = Path(sys.executable).with_name("jupyterhub-singleuser")
    os.execv(str(exe), [str(exe), *argv])


if __name__ == "__main__":
    main()
