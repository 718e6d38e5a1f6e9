"""Shared pytest configuration.

Notebook items collected by nbval compare their outputs strictly, except
stderr streams: warnings and progress text that a library prints to stderr
vary between versions and are not part of what a notebook teaches (an error
still fails the cell, because nbval checks for errors separately).
"""


def pytest_collection_modifyitems(session, config, items):
    for item in items:
        parent = getattr(item, "parent", None)
        skip = getattr(parent, "skip_compare", None)
        if skip is not None and "stderr" not in skip:
            parent.skip_compare = tuple(skip) + ("stderr",)


# Exercise checks run in strict mode for the whole test session: a check that
# does not pass raises (rotlab.exercises.ExerciseCheckFailed). nbval's kernels
# (--nbval-current-env) inherit this environment, so running solutions/*.ipynb
# proves that every check accepts its reference answer. Tests that look at the
# feedback of wrong answers unset it themselves (tests/test_exercises.py).
import os as _os

_os.environ["ROTLAB_STRICT_CHECKS"] = "1"
