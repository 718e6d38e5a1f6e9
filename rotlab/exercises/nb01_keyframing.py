"""Notebook 1, keyframing: the halfway matrix between two keyframes (lerp leaves SO(3)).

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine.exercise` under the notebook's name.
"""

from __future__ import annotations

import math

import numpy as np

import rotlab

from .boxes import fmt
from .engine import exercise
from .tolerances import typed_close, typed_miss, typed_near
from .toolkit import Wrong, as_scalar, diagnose, require_value

NOTEBOOK = "01_keyframing"

_LERP_DEG = 120.0


@exercise(
    "lerp-leaves-so3", NOTEBOOK, "value",
    "The halfway matrix between two keyframes is not a rotation",
    nudges=[
        "M is the entry-wise average of the two keyframe matrices. A rotation has det = 1: compute det M and see "
        "whether M is one.",
        "R1 is the identity and R2 the turn by 120 degrees about z (mind degrees=True); numpy's linear algebra "
        "module, np.linalg, has a determinant function.",
    ],
    stronger=[
        "By hand: for R2 = Rz(phi), the xy block of M is ((1 + cos phi)/2, -sin(phi)/2; sin(phi)/2, (1 + cos phi)/2) "
        "and the z entry is 1, so det M is the determinant of that 2x2 block; put in phi = 120 degrees.",
    ],
    points=1,
)
def _check_lerp_det(answer):
    got = as_scalar(require_value(answer))
    R2 = rotlab.rz(_LERP_DEG, degrees=True)
    expected = float(np.linalg.det((np.eye(3) + R2) / 2))
    if typed_close(got, expected):
        return (f"Yes, det M = {fmt(expected, 4)}: the halfway matrix shrinks areas in the xy plane by the factor "
                f"{fmt(expected, 4)} (lengths there by {fmt(math.sqrt(expected), 4)}), so it is not a rotation "
                "(a rotation keeps det = 1 and lengths).")
    radians = float(np.linalg.det((np.eye(3) + rotlab.rz(_LERP_DEG)) / 2))
    summed = float(np.linalg.det(np.eye(3) + R2))
    alts = [
        (radians, "You built Rz with 120 radians, not 120 degrees: use rotlab.rz(120, degrees=True) or np.deg2rad(120)."),
        (1.0, "A rotation would give 1, and M is not a rotation: take the determinant of M = (R1 + R2)/2 itself."),
        (summed, f"Your {fmt(summed, 4)} is det(R1 + R2): you left out the 1/2 of M = (R1 + R2)/2: "
                 "take the determinant of M itself."),
        (-expected, "The sign is flipped: the determinant of M is positive here."),
        # 0.5 is also the natural guess for "the halfway matrix": naming it the square root of det M
        # would hand over the answer (0.25) to a learner who computed nothing.
        (math.sqrt(expected), "Your 0.5 is not det M: the determinant does not follow the halfway rule (det(c A) = "
                              "c^3 det A in 3D, so halving a matrix divides its determinant by 8). Build M = (R1 + R2)/2 "
                              "and take its determinant."),
    ]
    if typed_near(got, expected) and not any(typed_close(got, a) for a, _ in alts):
        raise Wrong(f"Close, but {typed_miss(got, expected)}")
    raise Wrong(diagnose(got, expected, alts, typed_close,
                           f"Your {fmt(got)} is not det M: build the halfway matrix M of the task and take its "
                           "determinant (numpy's np.linalg has the function)."))
