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

from hypothesis import settings

os.environ["ROTLAB_STRICT_CHECKS"] = "1"

settings.register_profile("ci", derandomize=True, database=None, deadline=None, max_examples=100)
settings.register_profile("thorough", derandomize=False, database=None, deadline=None, max_examples=5000,
                          print_blob=True)
# --hypothesis-profile=NAME (hypothesis' pytest plugin) loads later and wins over this.
settings.load_profile(os.environ.get("ROTLAB_HYPOTHESIS_PROFILE", "ci"))


def pytest_ignore_collect(collection_path, config):
    if collection_path.name == "conftest.py":
        return True
    return None


def pytest_collection_modifyitems(session, config, items):
    for item in items:
        parent = getattr(item, "parent", None)
        skip = getattr(parent, "skip_compare", None)
        if skip is not None and "stderr" not in skip:
            parent.skip_compare = tuple(skip) + ("stderr",)
