"""Project-wide pytest configuration (at the root, so that it applies to every
invocation: `make test`, `pytest notebooks/04_euler_angles.ipynb`, ...).

* nbval compares notebook outputs strictly, except stderr streams: warnings
  that a library prints to stderr vary between versions and are not part of
  what a notebook teaches. An error still fails the cell (nbval checks for
  errors separately).
* Exercise checks run in strict mode for the whole session: a check that does
  not pass raises (rotlab.exercises.ExerciseCheckFailed). nbval's kernels
  (--nbval-current-env) inherit this environment, so running solutions/*.ipynb
  proves that every check accepts its reference answer. Tests that look at the
  feedback of wrong answers unset it themselves (tests/test_exercises.py).
* conftest.py files are configuration, not modules to doctest: with
  --doctest-modules, collecting two of them under the one module name
  "conftest" fails.
* Tiers: every test in a slow tier (nbval's notebook cells, the browser, the nbgrader class,
  the hub, the site, the network, kernels and servers, builds: ``SLOW_TIERS``) is also
  marked ``slow``. ``make check`` runs the rest (``-m "not slow"``, well under a minute);
  ``make test`` runs everything. nbval is off unless asked for (``-p nbval --nbval ...``, as
  ``make test`` does): a notebook given on the command line without it is an error, not
  silently nothing.
* Hypothesis profiles. ``ci`` (the default, used by ``make test`` and CI) is
  derandomized and keeps no example database: every run, on every machine,
  tries the same examples, so a result never depends on luck or on a
  ``.hypothesis/`` directory left by an earlier run. ``thorough`` is for a
  deeper search by hand before a release: 50 times the examples, drawn
  afresh on every run (``print_blob`` prints how to replay a failure):

      python -m pytest tests/ --hypothesis-profile=thorough -p no:cacheprovider
      ROTLAB_HYPOTHESIS_PROFILE=thorough python -m pytest tests/test_euler.py

  The per-test example counts of tests/_support.py (``PROP``, ``PROP_FEW``)
  scale with the profile's ``max_examples``.
"""

import os
import re

import pytest
from hypothesis import settings

os.environ["ROTLAB_STRICT_CHECKS"] = "1"

settings.register_profile("ci", derandomize=True, database=None, deadline=None, max_examples=100)
settings.register_profile("thorough", derandomize=False, database=None, deadline=None, max_examples=5000,
                          print_blob=True)
# --hypothesis-profile=NAME (hypothesis' pytest plugin) loads later and wins over this.
settings.load_profile(os.environ.get("ROTLAB_HYPOTHESIS_PROFILE", "ci"))


#: Modules --doctest-modules would import only to find no example: importing
#: rotlab/grading/preprocessors.py imports nbgrader (about 3 s); tests/test_nbgrader.py uses it.
NO_DOCTESTS = ("rotlab/grading/preprocessors.py",)


#: The slow tiers: a test with one of these markers also gets ``slow``, which ``make check``
#: deselects (``-m "not slow"``) and ``make test`` runs (pyproject.toml describes each marker).
SLOW_TIERS = ("nbval", "browser", "nbgrader", "hub", "site", "network", "kernel", "build")


#: ``make check`` (``-m "not slow"``) does not import what it would deselect whole: tests/browser/ (every test
#: there is ``browser``) and a test file whose module ``pytestmark`` is a slow tier (importing test_nbgrader or
#: test_formgrader_in_browser imports nbgrader and nbformat: seconds in each worker). The tests selected are the same.
_SLOW_MODULE = re.compile(rf"^pytestmark = pytest\.mark\.({'|'.join(SLOW_TIERS)})\b", re.M)


def _wholly_slow(path, config) -> bool:
    if config.option.markexpr.strip() != "not slow":
        return False
    if path.is_relative_to(config.rootpath / "tests" / "browser"):
        return True
    return path.suffix == ".py" and path.name.startswith("test_") and bool(
        _SLOW_MODULE.search(path.read_text(encoding="utf-8")))


def pytest_ignore_collect(collection_path, config):
    if collection_path.name == "conftest.py":
        return True
    if collection_path.is_relative_to(config.rootpath):
        rel = collection_path.relative_to(config.rootpath).as_posix()
        if rel in NO_DOCTESTS and ">>>" not in collection_path.read_text(encoding="utf-8"):  # (an example added: collected)
            return True
        if _wholly_slow(collection_path, config):
            return True
    return None




def pytest_configure(config):
    notebooks = [a for a in config.args if a.split("::")[0].endswith(".ipynb")]
    if notebooks and not config.pluginmanager.has_plugin("nbval"):
        raise pytest.UsageError(
            f"{notebooks[0]}: notebooks run under nbval, which is off by default (pyproject.toml's addopts); "
            "add: -p nbval --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg")


#: The order in which ``make test``'s two pytest-xdist workers take the files (``--dist loadfile
#: --no-loadscope-reorder`` keeps the collection order; xdist's own order is by number of tests, which
#: put the few long tests of test_nbgrader and test_hub last, with one worker idle while the other ran
#: them): files of the costliest tier first, then by their number of slow tests, then the rest as collected.
TIER_COST = ("nbgrader", "hub", "browser", "site", "nbval", "network", "kernel", "build")


def _longest_files_first(items):
    rank = {}
    for item in items:
        path = item.nodeid.split("::")[0]
        tiers = [i for i, t in enumerate(TIER_COST) if item.get_closest_marker(t)]
        cost, count = rank.get(path, (len(TIER_COST), 0))
        rank[path] = (min([cost, *tiers]), count - (1 if tiers else 0))
    items.sort(key=lambda item: rank[item.nodeid.split("::")[0]])  # stable: a file's tests keep their order


def pytest_collection_modifyitems(session, config, items):
    # Called after tests/browser/conftest.py's (which adds `browser`) and before pytest's -m selection.
    for item in items:
        parent = getattr(item, "parent", None)
        skip = getattr(parent, "skip_compare", None)
        if skip is not None and "stderr" not in skip:
            parent.skip_compare = tuple(skip) + ("stderr",)
        if item.path.suffix == ".ipynb":
            item.add_marker(pytest.mark.nbval)
        if any(item.get_closest_marker(tier) for tier in SLOW_TIERS):
            item.add_marker(pytest.mark.slow)
    _longest_files_first(items)
