"""Notebook 3, basic rotations: Rx, Ry, Rz (eqs. 3-5) and the order of composition.

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine._exercise` under the notebook's name.
"""

from __future__ import annotations

import math

import rotlab

from .engine import (
    _array,
    _diagnose,
    _exercise,
    _is_rotation,
    _matrix_defect,
    _matrix_function_check,
    _require_function,
    _require_value,
    _typed_close,
    _typed_miss,
    _typed_near,
    _Wrong,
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
        func = _require_function(answer)

        def alternatives(a):
            alts = [(ref(a, degrees=True), "your function treats the angle as degrees; the angle is in radians "
                                           "(use np.cos(angle), not np.cos(np.deg2rad(angle))).")]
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

        _matrix_function_check(func, _ANGLE_CASES, ref, alternatives)
        return f"Your R{axis} matches eq. {eq} for every angle tried."

    return checker


_exercise("rx", NOTEBOOK, "function", "Implement Rx (eq. 3)",
          ["Rx leaves the x axis alone: its first row and column are (1, 0, 0).",
           "The yz block turns the yz plane like the 2D rotation matrix, with cosines on the diagonal; "
           "y turns towards z, so the minus sign sits above the diagonal.",
           "np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])"], allow=())(_basic_checker("x"))
_exercise("ry", NOTEBOOK, "function", "Implement Ry (eq. 4)",
          ["Ry leaves the y axis alone: its middle row and column are (0, 1, 0).",
           "Careful: in Ry the minus sign is below the diagonal, at row 3, column 1 (z x = y, so z turns towards x).",
           "np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])"], allow=())(_basic_checker("y"))
_exercise("rz", NOTEBOOK, "function", "Implement Rz (eq. 5)",
          ["Rz leaves the z axis alone: its last row and column are (0, 0, 1).",
           "Rz turns x towards y: Rz(a) @ (1, 0, 0) = (cos a, sin a, 0).",
           "np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])"], allow=())(_basic_checker("z"))


@_exercise(
    "composition-order", NOTEBOOK, "value",
    "First about x, then about z",
    [
        "With column vectors, v' = R2 @ (R1 @ v): the rotation applied first stands on the right.",
        "Write it as rotlab.rz(90, degrees=True) @ rotlab.rx(90, degrees=True), or multiply the integer matrices by hand.",
    ],
)
def _check_composition(answer):
    got = _array(_require_value(answer), (3, 3))
    rx90, rz90 = rotlab.rx(90, degrees=True), rotlab.rz(90, degrees=True)
    expected = rz90 @ rx90
    if _typed_close(got, expected):
        return "Rz(90) @ Rx(90): the rotation applied first stands on the right. (Rx(90) @ Rz(90) is a different rotation.)"
    alts = [
        (rx90 @ rz90, "You applied the rotations in the opposite order: R2 @ R1 applies R1 first, so 'x first, then z' is Rz @ Rx."),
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
    base = ((_matrix_defect(got) + ".") if not _is_rotation(got, 1e-2) else
            "That is a rotation, but not 'x first, then z': follow e_x, e_y and e_z through the quarter turn "
            "about x and then the one about z, and compare with the columns of your matrix (where it sends them).")
    if _typed_near(got, expected) and not any(_typed_close(got, a) for a, _ in alts):
        raise _Wrong(f"Close, but {_typed_miss(got, expected)}")
    raise _Wrong(_diagnose(got, expected, alts, _typed_close, base))
