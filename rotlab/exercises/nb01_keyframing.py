"""Notebook 1, keyframing: the halfway matrix between two keyframes (lerp leaves SO(3)).

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine._exercise` under the notebook's name.
"""

from __future__ import annotations

import math

import numpy as np

import rotlab

from .engine import (
    _diagnose,
    _exercise,
    _fmt,
    _require_value,
    _scalar,
    _typed_close,
    _typed_miss,
    _typed_near,
    _Wrong,
)

NOTEBOOK = "01_keyframing"

_LERP_DEG = 120.0


@_exercise(
    "lerp-leaves-so3", NOTEBOOK, "value",
    "The halfway matrix between two keyframes is not a rotation",
    [
        "M is the entry-wise average of the two keyframe matrices; numpy's linear algebra module has a determinant function.",
        "Build R2 = rotlab.rz(120, degrees=True) and M = (R1 + R2) / 2. A rotation would have det = 1: does M?",
        "np.linalg.det(M) gives it. By hand: for R2 = Rz(phi), the xy block of M is ((1 + cos phi)/2, -sin(phi)/2; "
        "sin(phi)/2, (1 + cos phi)/2) and the z entry is 1, so det M = ((1 + cos phi)/2)^2 + (sin(phi)/2)^2.",
    ],
)
def _check_lerp_det(answer):
    got = _scalar(_require_value(answer))
    R2 = rotlab.rz(_LERP_DEG, degrees=True)
    expected = float(np.linalg.det((np.eye(3) + R2) / 2))
    if _typed_close(got, expected):
        return (f"det M = {_fmt(expected, 4)}: the halfway matrix shrinks areas in the xy plane by the factor "
                f"{_fmt(expected, 4)} (lengths there by {_fmt(math.sqrt(expected), 4)}), so it is not a rotation "
                "(a rotation keeps det = 1 and lengths).")
    radians = float(np.linalg.det((np.eye(3) + rotlab.rz(_LERP_DEG)) / 2))
    summed = float(np.linalg.det(np.eye(3) + R2))
    alts = [
        (radians, "You built Rz with 120 radians, not 120 degrees: use rotlab.rz(120, degrees=True) or np.deg2rad(120)."),
        (1.0, "1 is what a rotation would give, and M is not a rotation: compute np.linalg.det(M) for M = (R1 + R2)/2."),
        (summed, f"{_fmt(summed, 4)} is det(R1 + R2): you left out the 1/2 of M = (R1 + R2)/2: "
                 "take the determinant of M itself."),
        (-expected, "The sign is flipped: the determinant of M is positive here."),
        # 0.5 is also the natural guess for "the halfway matrix": naming it the square root of det M
        # would hand over the answer (0.25) to a learner who computed nothing.
        (math.sqrt(expected), "det M is not 0.5: the determinant does not follow the halfway rule (det(c A) = c^3 det A "
                              "in 3D, so halving a matrix divides its determinant by 8). Build M = (R1 + R2)/2 and "
                              "compute np.linalg.det(M)."),
    ]
    if _typed_near(got, expected) and not any(_typed_close(got, a) for a, _ in alts):
        raise _Wrong(f"Close, but {_typed_miss(got, expected)}")
    raise _Wrong(_diagnose(got, expected, alts, _typed_close,
                           f"det M is not {_fmt(got)}: compute M = (R1 + R2)/2 and np.linalg.det(M)."))
