r"""What a learner's ``nbgrader validate`` needs to decide with the course's grader.

nbgrader's ``validate`` (and JupyterLab's Validate button, nbgrader's
``validate_assignment`` server extension) reads ``nbgrader_config.py`` from the
folder it runs in and from the Jupyter config path (``~/.jupyter``,
``JUPYTER_CONFIG_PATH``, ...), never from the instructor's course folder. Without
rotlab's lines there, it runs plain nbgrader: the check cells run in the learner's
own kernel, where a ``check`` the notebook redefined says "correct", and validate
says "Success!".

:func:`validate_config` is those lines: nbgrader's Validator then runs
:class:`rotlab.grading.preprocessors.GradeOutsideKernel`, the grader autograde uses,
which decides each check cell's verdict in nbgrader's process from the answers the
kernel hands over, without the hidden cases (a learner's copy has none). They set
nothing else (no course folder, no gradebook, no exchange), so they go wherever a
learner's nbgrader looks:

* ``tools/make_course.py`` writes them into every assignment (``source/<name>/nbgrader_config.py``),
  so that the release, what ``fetch_assignment`` copies and what a laptop class hands
  round, carries them: ``nbgrader validate`` run in the assignment's folder, and the
  Validate button of a JupyterLab started there, use the course's grader;
* a class hub adds them to the learners' ``nbgrader_config.py`` on ``JUPYTER_CONFIG_PATH``
  (``rotlab_hub``, which calls :func:`validate_config`), so the button uses it from any folder;
* on a laptop, ``python -m rotlab.grading validate-config --into ~/.jupyter`` does the same
  for one user.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["validate_config", "write_validate_config", "MARKER"]

#: The first line of the lines: a config that has it already is left as it is.
MARKER = "# rotlab: nbgrader validate decides with the course's grader (rotlab.grading.learners)"

_LINES = f'''{MARKER}
# nbgrader's Validator runs rotlab.grading.preprocessors.GradeOutsideKernel, the grader autograde uses: the
# verdict is decided in nbgrader's process, not by the notebook's own check(); without the hidden cases.
import rotlab.grading.preprocessors

rotlab.grading.preprocessors.use_in_validate()
get_config().Execute.timeout = 60  # noqa: F821 (nbgrader provides get_config)
get_config().GradeOutsideKernel.time_limit = 240  # noqa: F821
'''


def validate_config() -> str:
    """The ``nbgrader_config.py`` lines that make ``nbgrader validate`` use the course's grader.

    Python source, to write as a learner's ``nbgrader_config.py`` or to append to one (a hub's
    learners' config). It needs ``rotlab`` and ``nbgrader`` in the environment that runs nbgrader.

    >>> text = validate_config()
    >>> text.startswith(MARKER) and "use_in_validate()" in text and "CourseDirectory" not in text
    True
    """
    return _LINES


def write_validate_config(folder) -> Path:
    """Write :func:`validate_config` into ``folder/nbgrader_config.py``, after what is there (once); its path."""
    path = Path(folder).expanduser() / "nbgrader_config.py"
    old = path.read_text(encoding="utf-8") if path.exists() else ""
    if MARKER not in old:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(old + ("\n" if old and not old.endswith("\n") else "") + validate_config(), encoding="utf-8")
    return path
