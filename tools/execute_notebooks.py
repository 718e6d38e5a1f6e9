"""Re-execute course notebooks in place, deterministically.

    .venv/bin/python tools/execute_notebooks.py            # notebooks/ and solutions/
    .venv/bin/python tools/execute_notebooks.py notebooks/04_euler_angles.ipynb

Each notebook runs top to bottom in a fresh kernel of the current environment
with its working directory set to the notebook's folder, PYTHONHASHSEED=0 and
the inline matplotlib backend. Notebooks seed their own randomness and fix
their figure sizes, so only images and widget ids change between runs; nbval
does not compare those. Cells tagged ``raises-exception`` may raise.

What is written is what JupyterLab itself would write, so that a notebook opens
clean (no unsaved-changes dot) and stays small:

* ``metadata.kernelspec`` is ipykernel's own spec for the ``python3`` kernel
  (display name "Python 3 (ipykernel)"). JupyterLab rewrites the kernelspec
  from the running kernel as soon as the kernel starts; any other display name
  marks the notebook modified the moment it opens.
* No widget state (``metadata.widgets``): anywidget keeps its whole JS bundle in
  every instance's state (about 0.5 MB each; measured: notebook 2 grows from 94 kB
  to 716 kB with its one scene, notebook 7 from 0.88 MB to 2.2 MB), and a
  learner's kernel makes the widgets anew when the cell runs anyway.
* No widget views either: an output saved with an
  ``application/vnd.jupyter.widget-view+json`` entry names a model that exists
  only while the kernel that made it runs. Once the notebook is trusted (a
  learner's saved copy, ``jupyter trust``), JupyterLab renders that entry on open
  and shows "Error displaying widget: model not found" (and logs "widget model
  not found" in the browser console). Each such output keeps its ``text/plain``
  fallback, the explorer's "<... : run this cell to see it ...>" line, and is
  marked ``metadata.rotlab_widget`` (tests/browser count the widgets to expect
  from it). nbval compares neither widget views nor output metadata.

tests/test_notebook_files.py guards all three.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_DIRS = ("notebooks", "solutions")


def kernelspec() -> dict:
    """The ``kernelspec`` metadata JupyterLab writes for ipykernel's ``python3`` kernel."""
    from ipykernel.kernelspec import KERNEL_NAME, get_kernel_dict

    spec = get_kernel_dict()
    return {"name": KERNEL_NAME, "display_name": spec["display_name"], "language": spec["language"]}


# One definition of a widget output saved as its fallback, shared with the learner's server
# (`make lab` sets rotlab.learner_copy.pre_save_hook, which calls the same function).
from rotlab.learner_copy import WIDGET_MARK, WIDGET_VIEW, strip_widget_views  # noqa: E402,F401


def execute(path: Path) -> float:
    # imported here, not at the top: the tests load this tool, and nbformat takes about 3 s to import
    import nbformat
    from jupyter_client.manager import KernelManager
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    nb.metadata["kernelspec"] = kernelspec()
    nb.metadata.pop("widgets", None)  # widget state: see the module docstring
    start = time.perf_counter()
    km = KernelManager(kernel_name="python3")
    if "transport_encryption" in km.trait_names():
        # CurveZMQ keys for the kernel (ipykernel declares support): otherwise every kernel warns
        # "Kernel is running over TCP without encryption".
        km.transport_encryption = "auto"
    client = NotebookClient(
        nb,
        km=km,
        timeout=600,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
        record_timing=False,
        store_widget_state=False,
    )
    client.execute()
    strip_widget_views(nb)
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
