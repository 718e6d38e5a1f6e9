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
#: rotlab/grading/preprocessors.py imports nbgrader (about 2 s of CPU); tests/test_nbgrader.py uses it.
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


#: The order in which ``make test``'s pytest-xdist workers take the files (``--dist loadfile
#: --no-loadscope-reorder`` keeps the collection order; xdist's own order is by number of tests, which
#: put the few long tests of test_nbgrader and test_hub last, with one worker idle while the other ran
#: them). Two kinds of slow file: those that mostly *wait* (the nbgrader class: kernels left to time out, time
#: limits, a gradebook's lock; the hub: servers starting and stopping), and those that keep a core *busy*
#: (Chromium: the browser tests and the site). A whole run measured here (``/proc/stat``, 30 s apart) kept the
#: two cores 60 % busy while both workers ran waiting files, and about 90 % while both ran busy ones; so they are
#: taken in turn, a waiting file, a busy one, a waiting one (xdist gives the first to one worker, the second to
#: the other, and each its next as it runs out), each kind longest first; then the other slow tiers, then the
#: rest as collected. With that order a third worker (``make test``: ``-n 3``) fills what waiting leaves of the
#: cores: 98 % busy, 995 s for the whole run where two workers took 1,057 s.
WAITING_TIERS = ("nbgrader", "hub")
BUSY_TIERS = ("browser", "site")
#: Seconds each long file took in a whole `make test` run here (main 388212e, quiet, summed per file from
#: ``--junitxml``): only the order above depends on them (longest first within a kind; a file not named here
#: comes after those that are, by its number of tests).
SECONDS = {
    "tests/browser/test_lectures_in_browser.py": 318, "tests/test_site.py": 297,
    "tests/browser/test_exercises_in_browser.py": 245, "tests/browser/test_a11y_in_browser.py": 198,
    "tests/test_nbgrader.py": 187, "tests/test_grading_report.py": 129,
    "tests/browser/test_notebooks_in_browser.py": 111, "tests/test_hub.py": 91, "tests/test_colab.py": 77,
    "tests/test_sandbox.py": 62, "tests/test_grading_bounds.py": 57, "tests/browser/test_layout_in_browser.py": 47,
    "tests/test_second_run.py": 37, "tests/browser/test_scenes_in_browser.py": 30,
    "tests/browser/test_formgrader_in_browser.py": 29, "tests/browser/test_console_on_open.py": 27,
    "tests/test_serve.py": 26,
}


def _kind(tiers) -> int:
    """0: waiting, 1: busy, 2: another slow tier, 3: none (``tiers``: a file's markers of SLOW_TIERS)."""
    for kind, group in enumerate((WAITING_TIERS, BUSY_TIERS)):
        if any(t in group for t in tiers):
            return kind
    return 2 if tiers else 3


def _longest_files_first(items):
    files = {}  # path -> [tiers, number of slow tests], in collection order
    for item in items:
        path = item.nodeid.split("::")[0]
        tiers = [t for t in SLOW_TIERS if item.get_closest_marker(t)]
        entry = files.setdefault(path, [set(), 0])
        entry[0].update(tiers)
        entry[1] += 1 if tiers else 0
    by_kind = {k: [] for k in range(4)}
    for path, (tiers, count) in files.items():
        by_kind[_kind(tiers)].append(path)
    for kind in (0, 1, 2):
        by_kind[kind].sort(key=lambda path: (-SECONDS.get(path, 0), -files[path][1]))
    waiting, busy = by_kind[0], by_kind[1]
    order = [path for pair in zip(waiting, busy) for path in pair]
    order += waiting[len(busy):] + busy[len(waiting):] + by_kind[2] + by_kind[3]
    rank = {path: i for i, path in enumerate(order)}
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
