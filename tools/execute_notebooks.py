"""Re-execute course notebooks in place, deterministically.

    .venv/bin/python tools/execute_notebooks.py            # notebooks/ and solutions/
    .venv/bin/python tools/execute_notebooks.py notebooks/04_euler_angles.ipynb

Each notebook runs top to bottom in a fresh kernel of the current environment
with its working directory set to the notebook's folder, PYTHONHASHSEED=0 and
the inline matplotlib backend. Notebooks seed their own randomness and fix
their figure sizes, so only images and widget ids change between runs; nbval
does not compare those. Cells tagged ``raises-exception`` may raise.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_DIRS = ("notebooks", "solutions")


def execute(path: Path) -> float:
    nb = nbformat.read(path, as_version=4)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    start = time.perf_counter()
    client = NotebookClient(
        nb,
        timeout=600,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
        record_timing=False,
    )
    client.execute()
    nbformat.write(nb, path)
    return time.perf_counter() - start


def main(argv: list[str]) -> int:
    os.environ["PYTHONHASHSEED"] = "0"
    os.environ.pop("MPLBACKEND", None)
    os.environ.setdefault("ROTLAB_STRICT_CHECKS", "1")
    paths = [Path(a) for a in argv] or [p for d in DEFAULT_DIRS for p in sorted((ROOT / d).glob("*.ipynb"))]
    for p in paths:
        seconds = execute(p.resolve())
        print(f"{seconds:6.1f} s  {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
