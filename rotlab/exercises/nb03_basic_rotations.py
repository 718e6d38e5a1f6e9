"""Notebook 3, basic rotations: Rx, Ry, Rz (eqs. 3-5) and the order of composition.

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine.exercise` under the notebook's name.
"""

from __future__ import annotations

import math

import rotlab

from .engine import exercise
from .tolerances import typed_close, typed_miss, typed_near
from .toolkit import (
    Wrong,
    as_array,
    diagnose,
    is_rotation,
    matrix_defect,
    matrix_function_check,
    require_function,
    require_value,
)

NOTEBOOK = "03_basic_rotations"

_ANGLE_CASES = [((0.3,), "for angle = 0.3"), ((-1.2,), "for angle = -1.2"), ((2.5,), "for angle = 2.5"),
                ((math.pi / 2,), "for angle = pi/2")]
_BASIC = {"x": rotlab.rx, "y": rotlab.ry, "z": rotlab.rz}
#: Where the two sines of each basic rotation sit (row, column), numpy counting from 0.
_SINES = {"x": ((1, 2), (2, 1)), "y": ((0, 2), (2, 0)), "z": ((0, 1), (1, 0))}


def _basic_checker(axis):
    ref = _BASIC[axis]
    eq = {"x": 3, "y": 4, "z": 5}[axis]

    def checker(answer):
        func = require_function(answer)

        def alternatives(a):
            alts = [(ref(a, degrees=True), "your function treats the angle as degrees; the angle is in radians "
                                           "(do not convert it with np.deg2rad or np.radians).")]
            for at in _SINES[axis]:  # one sine with the wrong sign: both the same sign
                M = ref(a).copy()
                M[at] = -M[at]
                alts.append((M, f"the two sines in your matrix have the same sign; in R{axis} one of them carries "
                                f"a minus sign (eq. {eq}), and which one decides the direction of the turn."))
            for other, f in _BASIC.items():
                if other != axis:
                    alts.append((f(a), f"that is the rotation about the {other} axis, not the {axis} axis."))
                    alts.append((f(a).T, f"that is the inverse rotation about the {other} axis; you want the {axis} axis."))
            return alts

        matrix_function_check(func, _ANGLE_CASES, ref, alternatives)
        return f"Your R{axis} matches eq. {eq} for every angle tried."

    return checker


exercise("rx", NOTEBOOK, "function", "Implement Rx (eq. 3)",
          nudges=["Rx leaves the x axis alone: its first row and its first column are those of the identity.",
                  "In the yz plane Rx turns like a 2D rotation by the angle; by the right-hand rule about x, "
                  "y turns towards z."],
          stronger=["Column j of a matrix is where it sends e_j: Rx(a) e_y = (0, cos a, sin a). Work out Rx(a) e_z "
                    "the same way (it turns towards -y), then write the matrix row by row (np.array takes rows)."],
          allow=(), points=1, library=("rx",))(_basic_checker("x"))
exercise("ry", NOTEBOOK, "function", "Implement Ry (eq. 4)",
          nudges=["Ry leaves the y axis alone: its middle row and its middle column are those of the identity.",
                  "By the right-hand rule about y, z turns towards x (z x = y), and x turns towards -z."],
          stronger=["Careful: in Ry the minus sign is below the diagonal, at row 3, column 1 (R[2, 0] in numpy): "
                    "Ry(a) e_x = (cos a, 0, -sin a) is the first column."],
          allow=(), points=1, library=("ry",))(_basic_checker("y"))
exercise("rz", NOTEBOOK, "function", "Implement Rz (eq. 5)",
          nudges=["Rz leaves the z axis alone: its last row and its last column are those of the identity.",
                  "In the xy plane Rz turns like the 2D rotation matrix: x turns towards y."],
          stronger=["Rz(a) e_x = (cos a, sin a, 0) is the first column; the second, Rz(a) e_y, is that vector turned "
                    "by another 90 degrees about z."],
          allow=(), points=1, library=("rz",))(_basic_checker("z"))


@exercise(
    "composition-order", NOTEBOOK, "value",
    "First about x, then about z",
    nudges=[
        "With column vectors, v' = R2 @ (R1 @ v): which of the two matrices stands on the right?",
        "The functions rotlab.rx and rotlab.rz build the two turns by 90 degrees (mind degrees=True, or use np.pi / 2); or write the "
        "integer matrices of eqs. 3 and 5 by hand.",
    ],
    stronger=[
        "Check your matrix column by column: column j is where e_j ends up. The turn about x leaves e_x alone and "
        "the one about z then takes it to e_y, so the first column must be (0, 1, 0).",
    ],
    points=1,
)
def _check_composition(answer):
    got = as_array(require_value(answer), (3, 3))
    rx90, rz90 = rotlab.rx(90, degrees=True), rotlab.rz(90, degrees=True)
    expected = rz90 @ rx90
    if typed_close(got, expected):
        return "Rz(90) @ Rx(90): the rotation applied first stands on the right. (Rx(90) @ Rz(90) is a different rotation.)"
    alts = [
        (rx90 @ rz90, "You applied the rotations in the opposite order: with column vectors, R2 @ R1 applies R1 "
                      "first, so the matrix that acts first stands on the right."),
        (expected.T, "Your matrix is the transpose of the expected one (the inverse rotation)."),
        (rotlab.rz(90) @ rotlab.rx(90), "You used 90 radians, not 90 degrees: use degrees=True or np.pi/2."),
        (rz90.T @ rx90.T, "Both of your quarter turns go the wrong way (-90 degrees): by the right-hand rule +90 "
                          "degrees about z takes x to y, and about x takes y to z."),
        (rz90 @ rx90.T, "Your turn about x goes the wrong way (-90 degrees): by the right-hand rule +90 degrees "
                        "about x takes y to z."),
        (rz90.T @ rx90, "Your turn about z goes the wrong way (-90 degrees): by the right-hand rule +90 degrees "
                        "about z takes x to y."),
        (rz90, "That is the turn about z alone: the rotation turns about x first, then about z."),
        (rx90, "That is the turn about x alone: the rotation turns about x first, then about z."),
    ]
    # Not "neither Rz(90) @ Rx(90) nor ...": that would name the answer to a learner who had no idea.
    base = ((matrix_defect(got) + ".") if not is_rotation(got, 1e-2) else
            "That is a rotation, but not 'x first, then z': follow e_x, e_y and e_z through the quarter turn "
            "about x and then the one about z, and compare with the columns of your matrix (where it sends them).")
    if typed_near(got, expected) and not any(typed_close(got, a) for a, _ in alts):
        raise Wrong(f"Close, but {typed_miss(got, expected)}")
    raise Wrong(diagnose(got, expected, alts, typed_close, base))
