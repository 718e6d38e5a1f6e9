"""The README's Colab cell, run as written in an environment like Colab's.

Colab ships numpy, matplotlib, ipykernel and ipywidgets 7.7 (with the classic notebook 6.5
packages: Colab's front end is its own, there is no JupyterLab), and imports ipywidgets
while its kernel starts. The README tells a learner to run one cell first: it installs
rotlab without its dependencies (they would pull in JupyterLab and upgrade ipywidgets,
which Colab has already loaded: a restart), then what rotlab needs and Colab lacks.

``test_the_readme_colab_cell_runs_every_lecture`` builds a venv holding what Colab ships,
then, in a kernel of that venv with a stand-in ``google.colab.output`` (its
``enable_custom_widget_manager`` only records the call), runs the README's cell as
written, the git URL of rotlab replaced by a copy of this checkout; checks that nothing
the kernel had loaded was upgraded, that no JupyterLab came in, and that rotlab is the
installed copy; imports ``rotlab.widgets``, checks one exercise (a right and a wrong
answer); then runs every lecture notebook top to bottom (so every explorer is built) in
a fresh kernel of the same venv. It needs a package index (PyPI, through pip's cache):
marker ``network``, skipped with the reason when the index cannot be reached.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
ROTLAB_GIT = "git+https://github.com/rotlab/rotlab"

#: What Colab ships that rotlab uses (pinned where Colab's version matters): ipywidgets 7.7.x,
#: and the classic notebook 6.5 packages that ipywidgets 7's widgetsnbextension asks for
#: (unpinned, pip would take Notebook 7, which brings JupyterLab: Colab has neither).
COLAB_SHIPS = ["numpy", "matplotlib", "ipykernel", "ipywidgets==7.7.1", "notebook==6.5.7"]
#: Dependencies of rotlab (pyproject.toml) that Colab has, or does not use (JupyterLab and
#: Notebook 7, `make lab`'s front ends: Colab is its own, and rotlab imports neither).
COLAB_HAS = {"numpy", "matplotlib", "ipywidgets", "jupyterlab", "notebook"}

# The stand-in for Colab's module: the import works, and the call is recorded. anywidget
# reads output._widgets._installed_url (the custom widget manager's script) once it is on.
STUB = '''\
"""Stand-in for google.colab.output (tests/test_colab.py)."""
from types import SimpleNamespace as _NS

_widgets = _NS(_installed_url=None)
calls = []


def enable_custom_widget_manager():
    calls.append("enable_custom_widget_manager")
    _widgets._installed_url = "https://colab.invalid/colab-cdn-widget-manager/manager.min.js"
'''

# Run in the kernel before anything else, as Colab's kernel does at start: google.colab and
# ipywidgets are loaded. Records the versions of what is loaded, to see an upgrade.
STARTUP = '''\
import importlib.metadata as _md, sys as _sys
import google.colab.output, ipywidgets, IPython, traitlets, numpy, matplotlib
_colab_loaded = {d: _md.version(d) for d in
                 ("ipywidgets", "ipython", "ipykernel", "traitlets", "numpy", "matplotlib")}
'''

AFTER_CELL = '''\
import importlib.metadata as _md, importlib.util as _ilu, sys as _sys
_now = {d: _md.version(d) for d in _colab_loaded}
_changed = {d: (_colab_loaded[d], _now[d]) for d in _now if _now[d] != _colab_loaded[d]}
assert not _changed, f"the Colab cell upgraded what the kernel had loaded (Colab would ask to restart): {_changed}"
assert _ilu.find_spec("jupyterlab") is None, "the Colab cell installed JupyterLab"
assert google.colab.output.calls == ["enable_custom_widget_manager"], google.colab.output.calls
import rotlab, rotlab.widgets, rotlab.exercises
assert "site-packages" in rotlab.__file__, f"rotlab is not the installed copy: {rotlab.__file__}"
print("ipywidgets", ipywidgets.__version__, "anywidget", _md.version("anywidget"))
'''

EXERCISE = '''\
import numpy as np
from rotlab.exercises import check

def rot_x(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])

def rot_x_transposed(angle):
    return rot_x(angle).T

good, bad = check("rx", rot_x), check("rx", rot_x_transposed)
assert good.passed and good.status == "correct", repr(good)
assert not bad.passed and bad.status == "wrong", repr(bad)
display(good)
print(repr(bad))
'''


def colab_cell() -> str:
    """The code of the README's Colab cell: the python block of the Colab paragraph."""
    text = README.read_text()
    start = text.find("- **Colab**")
    assert start >= 0, "README.md has no Colab paragraph ('- **Colab**')"
    m = re.compile(r"```python\n(.*?)```", re.S).search(text, start)
    assert m, "README.md's Colab paragraph has no ```python cell"
    return "\n".join(line[2:] if line.startswith("  ") else line
                     for line in m.group(1).splitlines())


def _pip_lines(cell: str) -> list[str]:
    return [line for line in cell.splitlines() if re.match(r"\s*[!%]pip install\b", line)]


def test_the_colab_cell_installs_what_colab_lacks():
    """Every dependency of rotlab that Colab does not ship is installed by the cell."""
    cell = colab_cell()
    pips = _pip_lines(cell)
    own = [p for p in pips if ROTLAB_GIT in p]
    assert len(own) == 1 and "--no-deps" in own[0], (
        f"the cell must install rotlab from git once, with --no-deps (no JupyterLab): {pips}")
    deps = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    names = {re.match(r"[A-Za-z0-9_.-]+", d).group(0).lower() for d in deps}
    others = " ".join(p for p in pips if p not in own)
    missing = sorted(n for n in names - COLAB_HAS
                     if not re.search(rf"[\s\"']{re.escape(n)}\b", others, re.I))
    assert not missing, f"the Colab cell does not install {missing} (rotlab imports them)"
    assert "enable_custom_widget_manager()" in cell


def _pip(python: Path, *args: str, timeout: int = 900) -> subprocess.CompletedProcess:
    return subprocess.run([str(python), "-m", "pip", *args], capture_output=True, text=True,
                          timeout=timeout)


@pytest.fixture(scope="module")
def colab_venv(tmp_path_factory):
    """A venv with what Colab ships (pip's cache makes a second build quick)."""
    base = tmp_path_factory.mktemp("colab")
    probe = _pip(Path(sys.executable), "download", "--no-deps", "--dest", str(base / "probe"),
                 "ipywidgets==7.7.1", timeout=180)
    if probe.returncode != 0:
        pytest.skip("no package index reachable (pip download ipywidgets==7.7.1 failed): "
                    + probe.stderr.strip().splitlines()[-1][:300])
    venv = base / "venv"
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=300)
    python = venv / "bin" / "python"
    proc = _pip(python, "install", "-q", "--no-compile", *COLAB_SHIPS)
    assert proc.returncode == 0, f"cannot build the Colab-like venv:\n{proc.stderr[-3000:]}"
    check = subprocess.run([str(python), "-c", "import importlib.util as u; "
                            "print(u.find_spec('jupyterlab'), u.find_spec('anywidget'))"],
                           capture_output=True, text=True, check=True)
    assert check.stdout.split() == ["None", "None"], (
        f"the Colab-like venv must hold neither JupyterLab nor anywidget: {check.stdout}")
    print(f"Colab-like venv built in {time.perf_counter() - t0:.1f} s")
    return base, venv


def _kernel(base: Path, venv: Path):
    """A KernelSpecManager whose kernel ``colab`` runs in ``venv``, with the stub importable."""
    from jupyter_client.kernelspec import KernelSpecManager

    stub = base / "stub" / "google" / "colab"
    (stub / "output").mkdir(parents=True, exist_ok=True)
    (stub / "__init__.py").write_text("")
    (stub / "output" / "__init__.py").write_text(STUB)
    spec = base / "kernels" / "colab"
    spec.mkdir(parents=True, exist_ok=True)
    env = {"PYTHONPATH": str(base / "stub"), "PYTHONNOUSERSITE": "1",
           "PATH": f"{venv / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}",
           "VIRTUAL_ENV": str(venv), "MPLBACKEND": "module://matplotlib_inline.backend_inline",
           # a learner's kernel: a wrong answer is told, not raised (the test suite turns it on)
           "ROTLAB_STRICT_CHECKS": "0",
           # Colab's packages come compiled; this venv's are installed --no-compile, so the first kernel writes
           # their bytecode and the next seven read it (where PYTHONDONTWRITEBYTECODE is set, each kernel
           # compiled numpy, matplotlib, ipykernel and ipywidgets afresh)
           "PYTHONDONTWRITEBYTECODE": ""}
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [str(venv / "bin" / "python"), "-m", "ipykernel_launcher", "-f",
                 "{connection_file}"],
        "display_name": "Colab-like", "language": "python", "env": env}))
    return KernelSpecManager(kernel_dirs=[str(base / "kernels")])


def _run(nb, ksm, cwd: Path, what: str):
    import nbformat  # noqa: F401
    from jupyter_client.manager import KernelManager
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    km = KernelManager(kernel_name="colab", kernel_spec_manager=ksm)
    client = NotebookClient(nb, km=km, timeout=600, kernel_name="colab",
                            resources={"metadata": {"path": str(cwd)}})
    try:
        client.execute()
    except CellExecutionError as e:
        pytest.fail(f"{what} fails in the Colab-like venv:\n{e}")
    finally:
        if km.has_kernel:          # nbclient leaves a kernel it was given running
            km.shutdown_kernel(now=True)


def _text(cell) -> str:
    out = []
    for o in cell.get("outputs", []):
        out.append(o.get("text", "") if o["output_type"] == "stream"
                   else o.get("data", {}).get("text/plain", ""))
    return "".join(out)


@pytest.mark.network
def test_the_readme_colab_cell_runs_every_lecture(colab_venv, tmp_path):
    import nbformat

    base, venv = colab_venv
    src = tmp_path / "rotlab-src"          # what the git URL would give: the package source
    src.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE", "MANIFEST.in"):
        if (ROOT / name).exists():
            shutil.copy(ROOT / name, src / name)
    shutil.copytree(ROOT / "rotlab", src / "rotlab",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    cell = colab_cell()
    assert cell.count(ROTLAB_GIT) == 1, cell
    cell = cell.replace(ROTLAB_GIT, str(src))
    ksm = _kernel(base, venv)

    t0 = time.perf_counter()
    v4 = nbformat.v4
    nb = v4.new_notebook(cells=[v4.new_code_cell(STARTUP), v4.new_code_cell(cell),
                                v4.new_code_cell(AFTER_CELL), v4.new_code_cell(EXERCISE)])
    _run(nb, ksm, tmp_path, "The README's Colab cell")
    pip_said = _text(nb.cells[1])
    assert "ERROR" not in pip_said, f"pip failed in the Colab cell:\n{pip_said}"
    assert "anywidget" in _text(nb.cells[2]), _text(nb.cells[2])
    assert "rx: " in _text(nb.cells[3]), _text(nb.cells[3])   # the wrong answer's feedback
    print(f"Colab cell, checks and one exercise: {time.perf_counter() - t0:.1f} s")

    lectures = sorted((ROOT / "notebooks").glob("*.ipynb"))
    assert lectures, "no lecture notebooks"
    for path in lectures:
        t1 = time.perf_counter()
        nb = nbformat.read(path, as_version=4)
        nb.cells.insert(0, v4.new_code_cell(STARTUP))
        _run(nb, ksm, path.parent, path.relative_to(ROOT).as_posix())
        built = sum("application/vnd.jupyter.widget-view+json" in o.get("data", {})
                    for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
        assert built, f"{path.name}: no widget was shown in the Colab-like venv"
        print(f"{path.name}: {built} widgets, {time.perf_counter() - t1:.1f} s")
