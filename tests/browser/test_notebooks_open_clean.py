"""Every lecture notebook opens in JupyterLab without the unsaved-changes dot.

JupyterLab rewrites a notebook's ``metadata.kernelspec`` from the kernel it
starts; a committed notebook whose kernelspec differs (it used to say "Python 3"
where ipykernel's kernel is "Python 3 (ipykernel)") is marked modified as soon
as its kernel is up. ``tests/test_notebook_files.py`` guards the files; this
test watches the model in the real frontend: after opening, with the kernel
idle and a few seconds more, ``context.model.dirty`` must still be false.
"""

from __future__ import annotations

import secrets
import time

import pytest

from jupyter_page import NotebookRun, expected_from_file, lecture_notebooks

NOTEBOOKS = lecture_notebooks()

_DIRTY_JS = """() => {
  const p = window.jupyterapp.shell.currentWidget;
  return {dirty: p.context.model.dirty, tab: p.title.className};
}"""


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_opens_without_unsaved_changes(page, jupyter_server, path):
    url = jupyter_server.url(f"/lab/workspaces/c{secrets.token_hex(4)}/tree/notebooks/{path.name}")
    run = NotebookRun(path.stem, "lab", page, expected_from_file(path))
    run.open(url)
    jupyter_server.remember_kernels()
    time.sleep(3)  # the kernelspec / language_info updates arrive just after the kernel is idle
    st = page.evaluate(_DIRTY_JS)
    assert not st["dirty"], (
        f"{path.name} shows unsaved changes right after opening (tab classes: {st['tab']!r}); "
        "compare the file's metadata with what JupyterLab writes (kernelspec, language_info)"
    )
