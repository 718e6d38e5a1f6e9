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
