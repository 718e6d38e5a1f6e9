"""The learner's side of a recorded call (see :mod:`rotlab.grading.recorder`).

The recorder tells the learner's code from the checker's by the file a frame's
code comes from. The checker calls a learner's function through :func:`call`,
whose frame counts as the learner's: so ``rot_x = rotlab.rx`` (the library
function itself, called straight from here) is seen entering the library from
the learner's side, just as a ``def`` that calls ``rotlab.rx`` is.
:func:`canary` enters the library from here too, after the learner's code has
returned: if the recorder did not see it, the learner's code switched the
recording off.
"""

from rotlab.basic import rx as _canary_target


def call(func, args=(), kwargs=None):
    """``func(*args, **kwargs)``, from the learner's side."""
    return func(*args, **(kwargs or {}))


def canary():
    """Enter the library once from the learner's side (the recorder checks that it saw this)."""
    _canary_target(0.0)
