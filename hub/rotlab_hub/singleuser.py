"""What each user's server runs, as that user: ``python -m rotlab_hub.singleuser [ARGS]``.

On a first start it copies the course's lecture notebooks (``ROTLAB_HUB_NOTEBOOKS``, a
read-only folder of the hub) to ``~/notebooks``; a folder that is there already is left as it
is (the learner's own work). Then it runs ``jupyterhub-singleuser ARGS`` in the same process (so
the memory limit set around it holds for the server and every kernel it starts), serving on the
listening Unix socket that the hub bound and passed down (``ROTLAB_HUB_SERVER_FD``, see
``rotlab_hub.spawner``) in place of binding one itself.
"""

from __future__ import annotations

import os
import shutil
import socket
import sys
from pathlib import Path

FD_ENV = "ROTLAB_HUB_SERVER_FD"  # rotlab_hub.spawner's (not imported here: it needs JupyterHub's spawner)


def copy_notebooks(source: Path, home: Path) -> None:
    dest = home / "notebooks"
    if dest.exists() or dest.is_symlink() or not source.is_dir():
        return
    shutil.copytree(source, dest, copy_function=shutil.copyfile)  # the learner's own files, their umask


def serve_on_inherited_socket(fd: int) -> None:
    """Make Jupyter Server (given ``--sock``) serve on the listening socket fd instead of binding its path: the
    path is in a folder of the hub's that this user cannot write to."""
    from jupyter_server.serverapp import ServerApp

    def bind(app) -> bool:
        sock = socket.socket(fileno=fd)
        sock.set_inheritable(False)  # not into kernels or terminals
        sock.setblocking(False)  # as Tornado's own bind_unix_socket makes it (its accept loop needs it)
        app.http_server.add_socket(sock)
        return True

    ServerApp._bind_http_server_unix = bind


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    source = os.environ.get("ROTLAB_HUB_NOTEBOOKS")
    if source:
        copy_notebooks(Path(source), Path.home())
    fd = os.environ.pop(FD_ENV, None)
    if fd is not None:
        serve_on_inherited_socket(int(fd))
    from jupyterhub.singleuser import main as singleuser_main

    sys.argv = [str(Path(sys.executable).with_name("jupyterhub-singleuser")), *argv]
    sys.exit(singleuser_main())


if __name__ == "__main__":
    main()
