"""The scene's JS bundle: built from ``js/`` and shipped inside the package.

- ``test_bundle_is_built_from_the_committed_source``: rebuilds ``rotlab/static/scene.js``
  from ``js/src`` with the locked esbuild and three.js into a temporary file and fails if
  it differs from the committed bundle (someone edited the source and forgot
  ``npm run build``, or edited the bundle by hand). It needs node and the JS dependencies
  (``cd js && npm ci``); where either is missing it is skipped and says which, so that a
  learner's ``make test`` without node still passes; ``make test`` runs ``npm ci`` where npm is found.
- ``test_bundle_is_in_the_wheel_and_the_sdist``: builds both with setuptools' own build
  backend (no ``build`` package, no network, no isolation) into a temporary directory and
  looks for ``rotlab/static/scene.js`` in each, byte for byte; the sdist must also carry
  the JS source it is built from (``MANIFEST.in``: ``js/src``, ``js/package.json``, the
  lockfile, ``js/build.mjs``), and neither carries ``js/node_modules``. It uses the installed
  setuptools (and, before setuptools 70.1, the ``wheel`` package): where that setuptools
  is older than ``build-system.requires`` asks, it is skipped and says so.
"""

import shutil
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
JS = ROOT / "js"
BUNDLE = ROOT / "rotlab" / "static" / "scene.js"


@pytest.mark.build
def test_bundle_is_built_from_the_committed_source(tmp_path):
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed here: cannot rebuild the scene bundle to compare "
                    "(the committed rotlab/static/scene.js is used as it is)")
    if not (JS / "node_modules" / "esbuild").is_dir() or not (JS / "node_modules" / "three").is_dir():
        pytest.skip("js/node_modules is missing: run `cd js && npm ci` to rebuild and compare "
                    "the scene bundle")
    out = tmp_path / "scene.js"
    proc = subprocess.run([node, "build.mjs", "--outfile", str(out)], cwd=JS,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, f"the bundle does not build:\n{proc.stdout}\n{proc.stderr}"
    assert out.read_bytes() == BUNDLE.read_bytes(), (
        "rotlab/static/scene.js differs from a fresh build of js/src: run `cd js && npm run "
        "build` and commit the result")


_BUILD = """
import sys
from setuptools import build_meta
out, what = sys.argv[1:3]          # build_meta rewrites sys.argv
print(build_meta.build_sdist(out))
if what == "wheel":
    print(build_meta.build_wheel(out))
"""


def _build_requirement_unmet():
    """The build-system requirement the installed setuptools does not meet, or None."""
    try:
        import tomllib
    except ImportError:                              # Python 3.10
        import tomli as tomllib
    from importlib.metadata import version

    from packaging.requirements import Requirement

    reqs = tomllib.loads((ROOT / "pyproject.toml").read_text())["build-system"]["requires"]
    for text in reqs:
        req = Requirement(text)
        if req.name == "setuptools" and not req.specifier.contains(version("setuptools"),
                                                                   prereleases=True):
            return f"{text} (installed: setuptools {version('setuptools')})"
    return None


@pytest.mark.build
def test_bundle_is_in_the_wheel_and_the_sdist(tmp_path):
    unmet = _build_requirement_unmet()
    if unmet:
        pytest.skip(f"the build needs {unmet}: pip install -U setuptools, then this test "
                    "builds the wheel and sdist here without network")
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE", "MANIFEST.in"):
        if (ROOT / name).exists():
            shutil.copy(ROOT / name, src / name)
    # the JS source as committed (node_modules too, if installed: the sdist must leave it out)
    shutil.copytree(JS, src / "js", ignore=shutil.ignore_patterns(".cache"))
    shutil.copytree(ROOT / "rotlab", src / "rotlab",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    dist = tmp_path / "dist"
    dist.mkdir()
    proc = subprocess.run([sys.executable, "-c", _BUILD, str(dist), "wheel"], cwd=src,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"build failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
    want = BUNDLE.read_bytes()
    (sdist,) = dist.glob("*.tar.gz")
    with tarfile.open(sdist) as t:
        names = [n for n in t.getnames() if n.endswith("rotlab/static/scene.js")]
        assert names, f"rotlab/static/scene.js is not in the sdist: {t.getnames()}"
        assert t.extractfile(names[0]).read() == want
        top = names[0].split("/")[0]                 # rotlab-<version>/
        js_source = [p for p in sorted(JS.rglob("*")) if p.is_file()
                     and "node_modules" not in p.relative_to(JS).parts]
        assert (JS / "src" / "scene.js") in js_source
        for p in js_source:
            member = f"{top}/js/{p.relative_to(JS).as_posix()}"
            assert member in t.getnames(), (
                f"{member} is not in the sdist: the scene cannot be rebuilt from it "
                "(MANIFEST.in: graft js/src, include js/package.json js/package-lock.json "
                "js/build.mjs)")
            assert t.extractfile(member).read() == p.read_bytes(), member
        assert not [n for n in t.getnames() if "node_modules" in n], "node_modules in the sdist"
    wheels = list(dist.glob("*.whl"))
    assert len(wheels) == 1, f"no wheel built: {sorted(dist.iterdir())}\n{proc.stdout[-1500:]}"
    whl = wheels[0]
    with zipfile.ZipFile(whl) as z:
        assert z.read("rotlab/static/scene.js") == want
        assert not [n for n in z.namelist() if n.startswith("js/")], "the JS source in the wheel"
        # every module, subpackages too (pyproject lists the packages: rotlab.scene, ...)
        modules = {p.relative_to(ROOT).as_posix() for p in (ROOT / "rotlab").rglob("*.py")}
        missing = sorted(modules - set(z.namelist()))
        assert not missing, f"not in the wheel (pyproject.toml [tool.setuptools] packages): {missing}"
