"""Solution notebooks run their exercise checks in strict mode.

With ``ROTLAB_STRICT_CHECKS=1`` a check that does not pass raises, so strict
nbval on ``solutions/*.ipynb`` proves that every check accepts its reference
answer. nbval's kernels (``--nbval-current-env``) inherit this environment.
``tests/conftest.py`` sets the same for a full ``make test``; this file makes
``pytest solutions/04_euler_angles.ipynb`` strict on its own too.
"""

import os

os.environ["ROTLAB_STRICT_CHECKS"] = "1"
