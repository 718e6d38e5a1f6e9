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
"""

import os

os.environ["ROTLAB_STRICT_CHECKS"] = "1"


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
