"""The committed notebooks, as files: they open clean and stay light.

* **No unsaved-changes dot on opening.** JupyterLab rewrites a notebook's
  ``metadata.kernelspec`` from the kernel it starts (name, display name,
  language). The notebooks used to say ``"display_name": "Python 3"`` while
  ipykernel's ``python3`` kernel calls itself "Python 3 (ipykernel)", so every
  notebook was marked modified as soon as its kernel started. Every committed
  notebook must carry exactly ipykernel's spec, as ``tools/execute_notebooks.py``
  writes it. The file must also be what JupyterLab would write back: nbformat
  4.5 or later, valid, every cell with an id (JupyterLab adds missing ones).
* **No widget state.** anywidget keeps its whole JS bundle (about 0.5 MB with
  three.js) in the saved state of every widget instance. Committed notebooks
  carry no widget state and no bundle, and none weighs more than 1 MB.
  ``tools/execute_notebooks.py`` (``make notebooks``) saves no widget state: the
  last test runs it on a small notebook with a widget and looks.
* **No widget views.** A saved ``application/vnd.jupyter.widget-view+json`` output
  names a model that exists only while the kernel that made it runs: a trusted
  notebook shows "Error displaying widget: model not found" on open (and logs it in
  the console). Each widget output is saved as its ``text/plain`` fallback
  ("<...: run this cell to see it ...>"), marked ``metadata.rotlab_widget``.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from _support import load_tool, nbformat

ROOT = Path(__file__).resolve().parents[1]
DIRS = ("notebooks", "solutions", "exercises")
NOTEBOOKS = [p for d in DIRS for p in sorted((ROOT / d).glob("*.ipynb"))]
IDS = [p.relative_to(ROOT).as_posix() for p in NOTEBOOKS]
MAX_BYTES = 1_000_000
WIDGET_STATE_MIME = "application/vnd.jupyter.widget-state+json"
WIDGET_VIEW_MIME = "application/vnd.jupyter.widget-view+json"
# What an anywidget instance's saved state holds: its ES module source.
BUNDLE_MARKERS = ('"_esm"', '"_anywidget_id"', "three.module", "WebGLRenderer")


execute_notebooks = load_tool("execute_notebooks")


def test_every_course_folder_has_notebooks():
    for d in DIRS:
        assert list((ROOT / d).glob("*.ipynb")), f"{d}/ has no notebooks"


def test_the_kernelspec_is_the_one_jupyterlab_writes():
    from jupyter_client.kernelspec import KernelSpecManager

    expected = execute_notebooks.kernelspec()
    assert expected["name"] == "python3" and expected["language"] == "python", expected
    # The kernel JupyterLab starts for these notebooks reports this display name.
    spec = KernelSpecManager().get_kernel_spec(expected["name"])
    assert spec.display_name == expected["display_name"], (
        f"this environment's python3 kernel is {spec.display_name!r} ({spec.resource_dir}), "
        f"ipykernel's is {expected['display_name']!r}"
    )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook_opens_clean(path):
    rel = path.relative_to(ROOT).as_posix()
    raw = json.loads(path.read_text(encoding="utf-8"))
    assert raw["metadata"].get("kernelspec") == execute_notebooks.kernelspec(), (
        f"{rel}: kernelspec {raw['metadata'].get('kernelspec')} is not ipykernel's "
        f"{execute_notebooks.kernelspec()}; JupyterLab rewrites it when the kernel starts, "
        "so the notebook shows unsaved changes as soon as it opens. "
        "Re-execute it with tools/execute_notebooks.py"
        + (" (and regenerate exercises/ with tools/make_exercises.py)" if rel.startswith("exercises/") else "")
    )
    assert (raw["nbformat"], raw["nbformat_minor"]) >= (4, 5), (
        f"{rel}: nbformat {raw['nbformat']}.{raw['nbformat_minor']}; JupyterLab writes 4.5 "
        "(cell ids)"
    )
    missing = [i for i, c in enumerate(raw["cells"]) if not c.get("id")]
    assert not missing, f"{rel}: cells without an id: {missing}"
    nbformat.validate(nbformat.reads(path.read_text(encoding="utf-8"), as_version=4))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook_carries_no_widget_state_and_stays_small(path):
    rel = path.relative_to(ROOT).as_posix()
    text = path.read_text(encoding="utf-8")
    nb = json.loads(text)
    assert "widgets" not in nb["metadata"], (
        f"{rel}: saved widget state in metadata.widgets "
        f"({len(json.dumps(nb['metadata']['widgets'])) // 1000} kB); "
        "re-execute with tools/execute_notebooks.py, which saves none"
    )
    with_state = [
        i for i, c in enumerate(nb["cells"]) for o in c.get("outputs", [])
        if WIDGET_STATE_MIME in o.get("data", {})
    ]
    assert not with_state, f"{rel}: widget state in the outputs of cells {with_state}"
    # a saved widget view names a model that no longer exists: a trusted notebook shows
    # "Error displaying widget: model not found" on open (tools/execute_notebooks.py)
    views = [i for i, c in enumerate(nb["cells"]) for o in c.get("outputs", [])
             if WIDGET_VIEW_MIME in o.get("data", {})]
    assert not views, (f"{rel}: widget views saved in the outputs of cells {views}; "
                       "re-execute with tools/execute_notebooks.py, which saves their text")
    bundle = [m for m in BUNDLE_MARKERS if m in text]
    assert not bundle, f"{rel}: holds a widget's JS bundle (found {bundle})"
    size = path.stat().st_size
    assert size <= MAX_BYTES, f"{rel} weighs {size / 1e6:.2f} MB, more than {MAX_BYTES / 1e6:.0f} MB"


def test_execute_notebooks_saves_no_widget_state_and_no_widget_view(tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["widgets"] = {WIDGET_STATE_MIME: {"state": {"stale": {}}, "version_major": 2,
                                                   "version_minor": 0}}
    nb.cells = [nbformat.v4.new_code_cell("import ipywidgets\nipywidgets.IntSlider(3)")]
    path = tmp_path / "widget.ipynb"
    nbformat.write(nb, path)
    execute_notebooks.execute(path)
    out = json.loads(path.read_text(encoding="utf-8"))
    outputs = out["cells"][0]["outputs"]
    # the widget is saved as its text fallback, marked; no widget view (its model is gone)
    shown = [o for o in outputs if o.get("output_type") == "execute_result"]
    assert len(shown) == 1, f"the widget cell's result is missing: {outputs}"
    assert "IntSlider(value=3)" in shown[0]["data"]["text/plain"], shown
    assert WIDGET_VIEW_MIME not in shown[0]["data"], f"a widget view was saved: {shown}"
    assert shown[0]["metadata"].get(execute_notebooks.WIDGET_MARK) is True, shown
    assert "widgets" not in out["metadata"], "tools/execute_notebooks.py saved widget state"
    assert out["metadata"]["kernelspec"] == execute_notebooks.kernelspec()


# --------------------------------------------------------------------------- the lecture text

LECTURES = sorted((ROOT / "notebooks").glob("*.ipynb"))
# A cell that builds a slider: an explorer, or an ipywidgets slider made in the notebook.
_SLIDER_MAKERS = ("_explorer(", "Slider(")


@pytest.mark.parametrize("path", LECTURES, ids=[p.stem for p in LECTURES])
def test_notebooks_with_sliders_explain_the_keyboard_in_notebook_7(path):
    """Notebook 7 takes the arrow keys: every notebook with sliders says what to use there."""
    nb = nbformat.read(path, as_version=4)
    makers = [i for i, c in enumerate(nb.cells)
              if c.cell_type == "code" and any(m in c.source for m in _SLIDER_MAKERS)]
    if not makers:
        return
    first = makers[0]
    before = " ".join(c.source for c in nb.cells[:first] if c.cell_type == "markdown")
    assert "Notebook 7" in before and "PageUp" in before, (
        f"{path.name}: cell {first} makes a slider, but no markdown cell before it tells "
        "Notebook 7 users how to move a slider from the keyboard (PageUp / PageDown, typing "
        "the value): Notebook 7 takes the arrow keys"
    )


def test_every_lecture_notebook_has_a_slider():
    """The check above must have something to check."""
    def has_slider(path):
        return any(c.cell_type == "code" and any(m in c.source for m in _SLIDER_MAKERS)
                   for c in nbformat.read(path, as_version=4).cells)

    assert LECTURES and all(map(has_slider, LECTURES)), [p.name for p in LECTURES if not has_slider(p)]
