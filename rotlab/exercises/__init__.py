r"""Instant feedback for the course's exercises: ``check``, ``hint``, ``solution``.

>>> import rotlab
>>> from rotlab.exercises import check, feedback, hint
>>> feedback("euler-80", [10.0, 20.0, 30.0], seq="yxz", degrees=True)   # not the answer
euler-80: not quite. These 'yxz' angles (degrees) rebuild a rotation that is 45 degrees away from the target.
>>> feedback("rz", rotlab.rx)           # doctest: +ELLIPSIS
rz: cannot check this answer. That is rotlab's own rx (rotlab.rx), not your code: ...
>>> hint("euler-80", 1)                 # doctest: +ELLIPSIS
euler-80, hint 1 of 4 (a nudge): Two steps: ...

A wrong answer gives, for example, ``rx: not quite. For angle = 0.3: your
matrix is the transpose of the expected one, i.e. the inverse rotation: ...``,
a placeholder ``euler-80: not attempted. Replace the ... by your answer
and run the cell again.`` and the library standing in for the learner's code
``rz: cannot check this answer. That is rotlab's own rz (rotlab.rz), not your
code: the exercise is to write it yourself ...``.

``check(exercise_id, answer, **options)`` returns a :class:`Feedback`: a
boolean ``.passed``, a ``.status`` (``"correct"``, ``"wrong"``,
``"not attempted"`` or ``"invalid"``), a message in the learner's terms, an
HTML rendering for the notebook and a deterministic plain-text repr.

* Answers are compared as **rotations**, not as numbers: q and -q, the other
  branch of Euler angles, angles shifted by 2 pi and axis-angle (-n, -a) all
  pass. Typed-in values ("compute this value" exercises) get the tolerance
  their rounding explains: half a unit of each number's last typed decimal
  (for three angles, summed into a bound on the rotation: one decimal in
  degrees allows 0.15 degrees, see :data:`TYPED_DEGREES`), so hand rounding
  passes and a one-degree slip does not.
* For a function, the checker calls it on a fixed list of inputs and reports
  the first one on which it fails, with a diagnosis (transpose, inverse,
  degrees for radians, the long way round, conjugate instead of inverse, ...).
* An "implement" exercise does not accept rotlab's (or scipy's) own
  function in place of the learner's: ``rot_x = rotlab.rx``, a partial, a
  bound method, or a function that only calls the library
  (:func:`~rotlab.exercises.stand_ins.library_stand_ins`); each exercise lists
  the rotlab helpers its code may use.
* "Not attempted" (the answer is ``...`` or the function still raises
  ``NotImplementedError``) is told apart from "wrong"; a wrong type or shape
  gets a friendly message, never a traceback from the checker.
* Strict mode: with the environment variable ``ROTLAB_STRICT_CHECKS=1`` a
  check that does not pass raises :class:`ExerciseCheckFailed`, so that
  running the solution notebooks proves every check accepts its reference
  answer (``tools/execute_notebooks.py`` and the test suite turn it on).

``hint(exercise_id)`` returns the next of the exercise's graduated hints each
time it is called (so re-running a hint cell escalates, up to the last hint,
which then stays); ``hint(exercise_id, level)`` a given one. The first hints
are nudges that point the way; then come stronger hints that give more away.
No hint holds the solution's code or the answer (``tests/test_exercise_solution.py``
compares them with the solution notebooks). ``configure(hints="nudges")``
(a graded course) stops :func:`hint` at the last nudge, saying that the course
allows no further hints; ``configure(hints="all")`` is the default.

``solution(exercise_id)`` is its own, explicit step (as learntools'
``q.solution()``): in a clone of the course repository it shows the reference
solution, read when called from the exercise's notebook in ``solutions/``
(found from the working directory, or from the environment variable
``ROTLAB_SOLUTIONS``; :mod:`rotlab.exercises.reference`). This package holds no
solution text: where there is no solutions folder (a graded course installs
the package only) it says that solutions are not part of the installation and
that the instructor releases them.

In an IPython kernel, ``import rotlab.exercises`` also turns the NameError of a
check cell run before its answer cell (or after it failed) into a feedback box,
"The answer cell did not run, or it failed: name '...' is not defined. Run the
cell that defines ...", the grader's words for the same missing answer
(:mod:`rotlab.exercises.kernel`); other NameErrors are shown as usual. A check
run after its answer cell failed, on a value left from an earlier run, says so
("not attempted") instead of checking that old value.

Where things are, one job a module: the registry, :func:`check`, :func:`hint`,
:func:`configure` and strict mode are :mod:`rotlab.exercises.engine`; what the
learner reads (the :class:`Feedback` and :class:`Hint` boxes, as text and HTML)
is :mod:`rotlab.exercises.boxes`; the toolkit the checkers are written with (the
shared "not attempted" / "invalid" / "your function raised" paths, answers to
arrays, comparing rotations) is :mod:`rotlab.exercises.toolkit`, the tolerances
:mod:`rotlab.exercises.tolerances`; the library standing in for the learner's
code is found by :mod:`rotlab.exercises.stand_ins`; :func:`solution` is in
:mod:`rotlab.exercises.reference`, the kernel's NameError handler in
:mod:`rotlab.exercises.kernel`; each lecture notebook's exercises, with their
cases, diagnoses and hints, are in their own module, ``nb01_keyframing`` ...
``nb07_slerp`` (to add an exercise to notebook 4, open ``nb04_euler_angles``).

The conventions are rotlab's: column vectors, active rotations, radians unless
``degrees=True``, quaternions (w, x, y, z), Euler sequences upper case
intrinsic and lower case extrinsic.
"""

from __future__ import annotations

from .boxes import Feedback, Hint
from .engine import (
    EXERCISES,
    STRICT_ENV,
    Exercise,
    ExerciseCheckFailed,
    _hint_level,
    check,
    configure,
    exercise_ids,
    feedback,
    hint,
    strict_mode,
)
from .tolerances import COMPUTED_ATOL, TYPED_ATOL, TYPED_DEGREES

# Importing the topic modules registers their exercises, in the notebooks' order.
from . import nb01_keyframing, nb02_rotation_groups, nb03_basic_rotations  # noqa: F401  (registers them)
from . import nb04_euler_angles, nb05_arbitrary_axis, nb06_quaternions, nb07_slerp  # noqa: F401  (registers them)
from .nb02_rotation_groups import CLASSIFY_MATRICES
from .nb04_euler_angles import EULER_80_MATRIX
from .nb06_quaternions import COMMUTATOR_P, COMMUTATOR_Q
from .nb07_slerp import KEYFRAME_TIMES, SPEED_Q2_AXIS, SPEED_Q2_DEGREES, keyframe_keys
from .reference import SOLUTIONS_ENV, Solution, solution
from . import kernel as _kernel

_kernel.install()  # in an IPython kernel only: a check run before its answer cell gets feedback, not a traceback

__all__ = [
    "check",
    "feedback",
    "hint",
    "solution",
    "configure",
    "Solution",
    "SOLUTIONS_ENV",
    "Feedback",
    "Hint",
    "ExerciseCheckFailed",
    "EXERCISES",
    "exercise_ids",
    "strict_mode",
    "STRICT_ENV",
    "keyframe_keys",
]
