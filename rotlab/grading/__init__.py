r"""Graded use of the course with nbgrader: the verdict is decided where the learner's code never ran.

The grader, both halves. The half that decides is the instructor's: nbgrader imports it
from the course's ``nbgrader_config.py`` (written by ``tools/make_course.py``). The half that
runs in the learner's kernel hands over answers and never decides: the agent
(:mod:`rotlab.grading.agent`), the record of the library functions a learner's function runs
(:mod:`rotlab.grading.recorder`, with :mod:`rotlab.grading.learner_side`, the frame it calls
the learner's code from) and the JSON codec (:mod:`rotlab.grading.plain`). The checker
(:mod:`rotlab.exercises`) records with the same recorder, so ``import rotlab.exercises`` loads
this package; ``import rotlab`` does not. Nothing here imports nbgrader at import time: only
the preprocessors and the report need it.

How a notebook is graded (:mod:`rotlab.grading.preprocessors`):

1. ``GradeOutsideKernel`` (nbgrader's ``Execute``, extended) starts the
   learner's kernel, installs the grader's agent before any learner cell runs
   (:mod:`rotlab.grading.agent`), and runs the notebook with every check
   cell's hidden region removed: no hidden input, expected value, tolerance or
   comparison enters that kernel.
2. It then asks the agent for each check cell's answers: the values of the
   names passed to ``check(...)`` and, for a function, what it returns on the
   grader's inputs, with the library functions it ran. Only plain JSON data
   crosses (:mod:`rotlab.grading.plain`).
3. The verdict (:mod:`rotlab.grading.judge`) is computed here: the same
   :func:`rotlab.exercises.feedback` as the learner's ``check()``, then the
   course's hidden cases (:mod:`rotlab.grading.hidden`: records of inputs and
   expected values in ``source/``, checked against the hashes ``make course``
   recorded, and checked by the grader's own checkers: data, never code). The
   check cell's outputs become the
   grader's own feedback box and, for no points, an error: nbgrader's
   ``SaveAutoGrades`` gives exactly the grader's points.
4. Each function answer of an "implement" exercise that passed is checked
   again in a second sandboxed kernel whose ``rotlab`` has no body for what the
   exercise asks for (:mod:`rotlab.grading.second_run`, :mod:`rotlab.grading.bare`):
   the stand-in verdict does not rest on the record of library calls kept in the
   learner's kernel, which its code could switch off.
5. ``FlagTampering`` flags the notebook for a person when the static scan
   (:mod:`rotlab.grading.scan`) or the agent found tampering.

What crosses from the kernel is bounded: answers (:func:`rotlab.grading.plain.decode` reads only
what an answer can be), messages and outputs in bytes, every MIME type (:mod:`rotlab.grading.outputs`);
and the learner's HTML, JavaScript and markdown markup reach the formgrader and the feedback as text
(:mod:`rotlab.grading.sanitize`).

Every kernel that runs learner code runs in a bubblewrap sandbox (:mod:`rotlab.grading.sandbox`):
no course file, no home, no network, no process left behind.

After autograde, ``python -m rotlab.grading report | mistakes | autograde | validate-config``
(:mod:`rotlab.grading.reports`; a class graded in parallel, with a record of what the run left
ungraded and why: :mod:`rotlab.grading.runs`; the lines a learner's ``nbgrader validate`` needs to
decide with this grader: :mod:`rotlab.grading.learners`). The preprocessors live in
:mod:`rotlab.grading.preprocessors`, which imports nbgrader; this package
itself does not.
"""

# The package itself imports nothing: a learner's kernel loads only the kernel half it uses.
__all__: list = []
