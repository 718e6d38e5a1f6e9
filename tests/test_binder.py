"""The Binder configuration installs what ``pip install .`` installs.

repo2docker (mybinder.org, BinderHub, a JupyterHub image built from this
repository) runs ``pip install -r binder/requirements.txt`` from the
repository root. That file must install the course package itself, so that
the learners' environment gets exactly the dependencies that
``pyproject.toml`` declares, and nothing that could drift from them.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.specifiers import SpecifierSet
from packaging.utils import canonicalize_name

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]
BINDER = ROOT / "binder"
# `.`, `-e .`, `.[extra]`, `-e .[extra,other]`: the repository itself.
SELF = re.compile(r"^(?:-e\s+|--editable[=\s]+)?\.(?:\[(?P<extras>[^\]]*)\])?$")


@pytest.fixture(scope="module")
def project():
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


@pytest.fixture(scope="module")
def binder_lines():
    path = BINDER / "requirements.txt"
    assert path.is_file(), "binder/requirements.txt is missing"
    lines = []
    for raw in path.read_text().splitlines():
        line = raw.split(" #", 1)[0].strip()
        if line and not line.startswith("#"):
            lines.append(line)
    return lines


def _by_name(reqs):
    return {canonicalize_name(r.name): r for r in reqs}


def test_binder_installs_the_package_itself(binder_lines, project):
    own = [m for m in map(SELF.match, binder_lines) if m]
    assert len(own) == 1, (
        "binder/requirements.txt must install the repository itself exactly once "
        f"(`-e .` or `.`), so it gets pyproject.toml's dependencies; it has {binder_lines}"
    )
    extras = own[0].group("extras")
    for extra in filter(None, (e.strip() for e in (extras or "").split(","))):
        assert extra in project.get("optional-dependencies", {}), f"unknown extra [{extra}]"


def _extras(match):
    return [e.strip() for e in (match.group("extras") or "").split(",") if e.strip()]


def test_binder_installs_the_same_dependencies_as_pyproject(binder_lines, project):
    """What repo2docker ends up with, name by name and specifier by specifier."""
    own = next(m for m in map(SELF.match, binder_lines) if m)
    expected = _by_name(Requirement(r) for r in project["dependencies"])
    for extra in _extras(own):
        expected.update(_by_name(map(Requirement, project["optional-dependencies"][extra])))
    for line in (line for line in binder_lines if not SELF.match(line)):
        assert not line.startswith("-"), f"unexpected pip option in binder/requirements.txt: {line}"
        req = Requirement(line)
        name = canonicalize_name(req.name)
        # Listing a dependency again is allowed only if it says exactly what
        # pyproject.toml says: another pin would give Binder users another
        # environment; another package would be one pyproject lacks.
        assert name in expected, (
            f"binder/requirements.txt installs {line!r}, which pyproject.toml does not declare"
        )
        assert req.specifier == expected[name].specifier, (
            f"binder/requirements.txt has {line!r}, pyproject.toml says {str(expected[name])!r}"
        )


def test_binder_environment_can_render_the_widgets(project):
    """ipywidgets brings jupyterlab_widgets: no extra frontend extension needed."""
    names = {canonicalize_name(Requirement(r).name) for r in project["dependencies"]}
    assert {"ipywidgets", "jupyterlab", "matplotlib", "numpy"} <= names
    assert not (BINDER / "postBuild").exists() or "labextension install" not in (
        BINDER / "postBuild"
    ).read_text(), "a prebuilt extension is enough; `jupyter labextension install` needs node"


def test_binder_python_satisfies_requires_python(project):
    runtime = BINDER / "runtime.txt"
    if not runtime.exists():
        return  # repo2docker's default Python
    text = runtime.read_text().strip()
    m = re.fullmatch(r"python-(\d+\.\d+)", text)
    assert m, f"binder/runtime.txt should read python-X.Y, not {text!r}"
    assert SpecifierSet(project["requires-python"]).contains(m.group(1) + ".0"), (
        f"binder/runtime.txt asks for Python {m.group(1)}, pyproject.toml requires "
        f"{project['requires-python']}"
    )


def test_notebook_7_comes_with_the_course(project):
    """README: `make lab` installs JupyterLab and Notebook 7 (the lectures' keyboard notes cover both)."""
    names = {canonicalize_name(Requirement(r).name) for r in project["dependencies"]}
    assert {"jupyterlab", "notebook"} <= names, sorted(names)
    readme = (BINDER.parent / "README.md").read_text(encoding="utf-8")
    assert "JupyterLab and Notebook 7" in readme
