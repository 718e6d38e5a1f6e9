"""Notebook 1, keyframing: the halfway matrix between two keyframes (lerp leaves SO(3)).

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine._exercise` under the notebook's name.
"""

from __future__ import annotations

import math

import numpy as np

import rotlab

from .engine import (
    TYPED_ATOL,
    _Wrong,
    _diagnose,
    _exercise,
    _fmt,
    _require_value,
    _scalar,
)

NOTEBOOK = "01_keyframing"

_LERP_DEG = 120.0


@_exercise(
    "lerp-leaves-so3", NOTEBOOK, "value",
    "The halfway matrix between two keyframes is not a rotation",
    [
        "Build R1 = I and R2 = rotlab.rz(120, degrees=True), then M = (R1 + R2) / 2.",
        "np.linalg.det(M) gives the determinant. A rotation would have det = 1.",
        "For R2 = Rz(phi), the xy block of M is ((1 + cos phi)/2, -sin(phi)/2; sin(phi)/2, (1 + cos phi)/2); "
        "its determinant is ((1 + cos phi)/2)^2 + (sin(phi)/2)^2.",
    ],
)
def _check_lerp_det(answer):
    got = _scalar(_require_value(answer))
    R2 = rotlab.rz(_LERP_DEG, degrees=True)
    expected = float(np.linalg.det((np.eye(3) + R2) / 2))
    if abs(got - expected) <= TYPED_ATOL:
        return (f"det M = {_fmt(expected, 3)}: the halfway matrix shrinks areas in the xy plane to a quarter, "
                "so it is not a rotation (a rotation keeps det = 1 and lengths).")
    radians = float(np.linalg.det((np.eye(3) + rotlab.rz(_LERP_DEG)) / 2))
    alts = [
        (radians, "You built Rz with 120 radians, not 120 degrees: use rotlab.rz(120, degrees=True) or np.deg2rad(120)."),
        (1.0, "1 is what a rotation would give (and what det(R1 + R2) gives without the 1/2): compute det of M = (R1 + R2)/2 itself."),
        (-expected, "The sign is flipped: the determinant of M is positive here."),
        (math.sqrt(expected), "That is the square root of det M (the factor for lengths, not areas): give det M itself."),
    ]
    raise _Wrong(_diagnose(got, expected, alts, lambda a, b: abs(a - b) <= TYPED_ATOL,
                           f"det M is not {_fmt(got)}: compute M = (R1 + R2)/2 and np.linalg.det(M)."))
