"""Notebook 5, arbitrary axis: completing a basis (eqs. 13-15), rotating about an axis (eq. 12), recovering axis and angle.

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine.exercise` under the notebook's name.
"""

from __future__ import annotations

import math

import numpy as np

import rotlab

from .boxes import fmt, fmt_apart
from .engine import exercise
from .tolerances import COMPUTED_ATOL
from .toolkit import (
    Invalid,
    Wrong,
    as_array,
    as_scalar,
    call,
    case,
    close,
    diagnose,
    is_rotation,
    kind_of,
    matrix_defect,
    require_function,
    rot_angle,
    unit,
)

NOTEBOOK = "05_arbitrary_axis"

_BASIS_CASES = [(([1.0, 2.0, 3.0],), "for r = (1, 2, 3)/|(1, 2, 3)|"),
                (([0.0, 0.0, 1.0],), "for r = (0, 0, 1)"),
                (([-3.0, 0.5, 1.0],), "for r = (-3, 0.5, 1)/|(-3, 0.5, 1)|"),
                (([0.2, -0.9, 0.1],), "for r = (0.2, -0.9, 0.1)/|(0.2, -0.9, 0.1)|"),
                (([1.0, 1.0, 1.0],), "for r = (1, 1, 1)/sqrt(3)"),
                # along x: a recipe that always zeroes r_x (s = (0, -r_z, r_y)) gets s = 0 here; the graded test has it too
                (([1.0, 0.0, 0.0],), "for r = (1, 0, 0)")]


@exercise(
    "complete-basis", NOTEBOOK, "function",
    "Complete r to an orthonormal basis (eqs. 13-15)",
    nudges=[
        "Three steps: a vector s perpendicular to r (eq. 13), made unit length (eq. 14), and t perpendicular to both "
        "(eq. 15). M has r, s, t as its rows.",
        "Eq. 13 builds s from r by zeroing one component and swapping the other two with one sign change; which "
        "component it zeroes matters when r lies along an axis.",
    ],
    stronger=[
        "Eq. 13 zeroes the component of r with the smallest magnitude (np.argmin of np.abs(r) finds it). Eq. 14: "
        "divide s by its length (np.linalg.norm). Eq. 15: t is the cross product of r and s, in that order "
        "(np.cross), so that the basis is right-handed; stack r, s, t as rows, so that M @ r = (1, 0, 0).",
    ],
    allow=("cross_matrix",),
    points=1,
    library=("complete_basis",),
)
def _check_complete_basis(answer):
    func = require_function(answer)
    for (r,), where in _BASIS_CASES:
        ru = unit(r)
        with case(where):
            M = as_array(call(func, (ru.copy(),)), (3, 3), "your M", finite=False)
            if not np.all(np.isfinite(M[1])) or np.linalg.norm(M[1]) < 1e-9:
                raise Wrong("s is zero (or NaN) for this r: eq. 13 zeroes the component of r with the smallest "
                             "magnitude and keeps the other two, so s cannot vanish; zeroing another component (always "
                             "the same one, or the largest) leaves nothing when r points along an axis.")
            if not np.all(np.isfinite(M)):
                raise Wrong("your M contains NaN or infinite values.")
            if close(M[0], ru, COMPUTED_ATOL) and is_rotation(M, COMPUTED_ATOL):
                continue
            if close(M[:, 0], ru, COMPUTED_ATOL) and is_rotation(M, COMPUTED_ATOL):
                raise Wrong("r, s, t are the columns of your matrix; M has them as its rows, so that M @ r = e_x.")
            if not close(M[0], ru, COMPUTED_ATOL):
                if close(M[0], ru, 5e-3):
                    raise Wrong("the first row of M is r only approximately (within 0.005): if you rounded M, return it "
                                 "unrounded (the check compares to 1e-6).")
                raise Wrong("the first row of M must be r itself.")
            # In the order of the recipe: s (eqs. 13, 14), then t (eq. 15), so that a slip in s is not
            # reported as one in t (t = r x s is short when s is not perpendicular to r).
            lengths = np.linalg.norm(M, axis=1)
            s_dir = M[1] / lengths[1]
            if abs(np.dot(M[0], s_dir)) > COMPUTED_ATOL:
                raise Wrong("s is not perpendicular to r: check the swap and the sign in eq. 13.")
            if abs(lengths[1] - 1) > COMPUTED_ATOL:
                raise Wrong(f"s has length {fmt_apart(lengths[1], 1.0)}, not 1: normalize it (eq. 14).")
            if abs(np.dot(M[0], M[2])) > COMPUTED_ATOL or abs(np.dot(M[1], M[2])) > COMPUTED_ATOL:
                raise Wrong("t is not perpendicular to r and s: t = r x s (eq. 15).")
            if abs(lengths[2] - 1) > COMPUTED_ATOL:
                raise Wrong(f"t has length {fmt_apart(lengths[2], 1.0)}, not 1: compute it from the normalized s.")
            raise Wrong("your basis is left-handed (det M = -1): t must be r x s, not s x r.")
    return "Right-handed and orthonormal, with r as the first row, for every r tried."


_AXIS_CASES = [(([1.0, 2.0, 2.0], 0.7), "for r = (1, 2, 2)/3, alpha = 0.7"),
               (([0.0, 0.0, 1.0], 1.0), "for r = (0, 0, 1), alpha = 1"),
               (([-1.0, 0.5, 0.3], 2.9), "for r = (-1, 0.5, 0.3)/|(-1, 0.5, 0.3)|, alpha = 2.9"),
               (([3.0, -1.0, 0.0], -1.3), "for r = (3, -1, 0)/|(3, -1, 0)|, alpha = -1.3")]


@exercise(
    "axis-rotation", NOTEBOOK, "function",
    "Rotate about an arbitrary axis, eq. 12",
    nudges=[
        "Eq. 12 changes the basis so that r becomes the x axis, turns about x, and changes back.",
        "Your complete_basis(r) (or rotlab.complete_basis(r)) gives the M of eq. 12, with rows r, s, t: M takes r "
        "to the x axis, and its transpose M.T takes it back.",
    ],
    stronger=[
        "Read eq. 12 from right to left, as it acts on a vector: into the basis where r is the x axis, the turn "
        "about x (notebook 3's Rx), back out. Check: R @ r == r, and R turns s towards t.",
    ],
    allow=("rx", "ry", "rz", "complete_basis", "cross_matrix"),
    points=1,
    library=("axis_angle_to_matrix", "axis_angle_to_matrix_via_basis"),
)
def _check_axis_rotation(answer):
    func = require_function(answer)
    for (r, alpha), where in _AXIS_CASES:
        ru = unit(r)
        expected = rotlab.axis_angle_to_matrix(ru, alpha)
        with case(where):
            got = as_array(call(func, (ru.copy(), alpha)), (3, 3), "your matrix")
            if close(got, expected, COMPUTED_ATOL):
                continue
            if not is_rotation(got, 1e-6):
                raise Wrong(matrix_defect(got) + ".")
            M = rotlab.complete_basis(ru)
            alts = [
                (expected.T, "your matrix is the transpose of the expected one: it turns by -alpha (check the order "
                             "of the factors and the sign of the turn)."),
                (M @ rotlab.rx(alpha) @ M.T, "you computed M Rx(alpha) M^T, with the change of basis the wrong way "
                                             "round: with r, s, t as the rows of M, M takes r to the x axis, and that "
                                             "must act on the vector first."),
                (rotlab.axis_angle_to_matrix(ru, alpha, degrees=True), "your function treats alpha as degrees; it is in radians."),
                (M.T @ rotlab.ry(alpha) @ M, "you turned with Ry: M takes r to the x axis (r is the first row of M), "
                                            "so the turn in eq. 12 is about x, Rx(alpha)."),
                (M.T @ rotlab.rz(alpha) @ M, "you turned with Rz: M takes r to the x axis (r is the first row of M), "
                                            "so the turn in eq. 12 is about x, Rx(alpha)."),
            ]
            fixed = bool(np.allclose(got @ ru, ru, atol=1e-6))
            base = ("your matrix keeps r fixed but turns by the wrong angle."
                    if fixed else "your matrix does not keep the axis r fixed (R r != r).")
            raise Wrong(diagnose(got, expected, alts, lambda a, b: close(a, b, 1e-6), base))
    return "M^T Rx(alpha) M matches Rodrigues' formula for every axis and angle tried."


_AXIS_ANGLE_CASES = [
    (([1.0, 2.0, 2.0], 0.9), "for R = rotation by 0.9 about (1, 2, 2)/3"),
    (([0.0, -1.0, 0.0], 2.0), "for R = rotation by 2 about (0, -1, 0)"),
    (([1.0, -1.0, 3.0], 3.0), "for R = rotation by 3 about (1, -1, 3)/|(1, -1, 3)|"),
    (([1.0, 1.0, 0.0], math.pi), "for R = ((0, 1, 0), (1, 0, 0), (0, 0, -1)), a rotation by 180 degrees about (1, 1, 0)/sqrt(2)"),
]


def _is_number(x) -> bool:
    """One number (a scalar or a one-element array), not a vector."""
    try:
        return np.size(x) == 1 and not isinstance(x, (str, bytes))
    except Exception:
        return False


def _axis_angle_matrix(axis, alpha):
    if alpha == math.pi:  # exactly symmetric, as a hand-written 180-degree matrix is: R - R^T = 0
        n = unit(axis)
        return 2.0 * np.outer(n, n) - np.eye(3)
    return rotlab.axis_angle_to_matrix(axis, alpha)


@exercise(
    "axis-angle", NOTEBOOK, "function",
    "Recover axis and angle of a rotation matrix",
    nudges=[
        "Euler's theorem: the axis n is the direction R leaves fixed, R n = n; and the trace of R depends only on the angle.",
        "R n = n makes n an eigenvector of R: for which eigenvalue? The trace is 1 + 2 cos(alpha).",
    ],
    stronger=[
        "The function np.linalg.eig gives the eigenvalues and the eigenvectors (as columns), in no fixed order and complex: pick the "
        "column whose eigenvalue is closest to 1 and take np.real of it.",
        "The pairs (n, alpha) and (-n, -alpha) are the same rotation: choose the sign with R - R^T = 2 sin(alpha) [n]_x. "
        "At alpha = 180 degrees R - R^T = 0, so the axis must come from the eigenvector (or from R + I), not from R - R^T.",
    ],
    allow=("axis_angle_to_matrix", "cross_matrix", "complete_basis", "rx", "ry", "rz"),
    points=1,
    library=("matrix_to_axis_angle",),
)
def _check_axis_angle(answer):
    func = require_function(answer)
    for (axis, alpha), where in _AXIS_ANGLE_CASES:
        R = _axis_angle_matrix(axis, alpha)
        with case(where):
            c = (np.trace(R) - 1.0) / 2.0
            clip = (f" Here (trace R - 1)/2 = {float(c)!r}, just outside [-1, 1] by rounding, where arccos is "
                    "undefined: clip it first, np.clip(c, -1, 1).") if abs(c) > 1 else ""
            try:
                out = call(func, (R.copy(),))
            except Wrong as raised:
                if clip and "math domain error" in raised.message:
                    raise Wrong(raised.message.rstrip(".") + "." + clip) from None
                raise
            if not isinstance(out, (tuple, list)) or len(out) != 2:
                raise Invalid(f"return a pair (axis, angle), but your function returned {kind_of(out)}.")
            if _is_number(out[0]) and np.size(out[1]) == 3 and not _is_number(out[1]):
                raise Wrong("you returned (angle, axis): return them the other way round, (axis, angle), the axis first.")
            at_pi = " At 180 degrees R - R^T = 0: take the axis from the eigenvector for eigenvalue 1." if alpha == math.pi else ""
            n = as_array(out[0], (3,), "your axis", finite=False)
            if not np.all(np.isfinite(n)):
                raise Wrong("your axis contains NaN or infinite values." + at_pi)
            if clip and _is_number(out[1]) and not np.all(np.isfinite(np.asarray(out[1], dtype=float))):
                raise Wrong("your angle is NaN." + clip)
            a = as_scalar(out[1], "your angle")
            norm = float(np.linalg.norm(n))
            if norm < 1e-6:
                raise Wrong(f"your axis has length {fmt(norm)}; return a unit vector." + at_pi)
            # The direction first: a vector R does not fix is no axis, whatever its length.
            drift = float(np.max(np.abs(R @ (n / norm) - n / norm)))
            if drift > 1e-2:
                raise Wrong("your axis is not fixed by R (R n != n)" + (
                    ": np.linalg.eig returns the eigenvalues in no fixed order, take the eigenvector whose "
                    "eigenvalue is 1." if not at_pi else "." + at_pi))
            if abs(norm - 1) > 1e-6:
                rounded = " (if you rounded it, return it unrounded)" if abs(norm - 1) < 5e-3 else ""
                raise Wrong(f"your axis has length {fmt_apart(norm, 1.0)}; return a unit vector{rounded}.")
            got = rotlab.axis_angle_to_matrix(n, a)
            if close(got, R, COMPUTED_ATOL):
                continue
            if close(rotlab.axis_angle_to_matrix(n, a, degrees=True), R, COMPUTED_ATOL):
                raise Wrong("your angle is in degrees: return radians.")
            if close(got, R.T, COMPUTED_ATOL):
                raise Wrong("(axis, angle) is the inverse rotation: flip the axis or the sign of the angle "
                             "(R - R^T = 2 sin(alpha) [n]_x fixes the sign).")
            if drift > 1e-6:
                raise Wrong("your axis is close to R's axis (R n differs from n by less than 0.01) but not "
                             "within 1e-6: if you rounded it, return it unrounded.")
            if rot_angle(got, R) < 5e-3:
                raise Wrong("your axis is right and your angle close (within 0.005 rad) but not within 1e-6: if "
                             "you rounded it, return it unrounded.")
            raise Wrong("your axis is right, but the angle is not: trace R = 1 + 2 cos(alpha).")
    return "Axis and angle rebuild every test rotation, including the 180-degree one."
