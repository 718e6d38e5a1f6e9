r"""Tolerances: for typed-in numbers, half a unit of the last typed decimal; for computed ones, :data:`COMPUTED_ATOL`.

A "compute this value" exercise gets the tolerance its rounding explains, so hand rounding passes and a
one-degree slip does not: :func:`typed_close` (entry-wise, from :func:`half_units`) and
:func:`typed_rotation_tol` (three angles, summed into a bound on the rotation); and, for an answer that
does not pass, words that say why, every number in them true (:func:`typed_miss`,
:func:`typed_rotation_miss`, :func:`other_unit_note`).

>>> decimals(12.5), decimals(0.1 + 0.2), half_units([12.5, 3.0]).tolist()
(1, 1, [0.05, 0.5])
>>> typed_close([0.71], [0.7071]), typed_close([0.72], [0.7071])
(True, False)
"""

from __future__ import annotations

import math

import numpy as np

from .boxes import fmt, fmt_degrees

__all__ = ["TYPED_DEGREES", "TYPED_FLOOR_DEGREES", "TYPED_ATOL", "TYPED_FLOOR_ATOL", "COMPUTED_ATOL", "decimals",
           "half_units", "typed_atol", "typed_close", "typed_near", "typed_miss", "typed_rotation_tol",
           "typed_rotation_miss", "other_unit_tol", "other_unit_note"]

# Typed-in answers. A number typed with d decimals is the true value rounded,
# so it is off by at most half a unit of its last decimal, 0.5 * 10**-d. For
# three Euler (or camera) angles, changing one angle by delta turns the
# rotation by exactly |delta| (the rotation distance is invariant under the
# other factors), so rounding turns the rotation by at most the sum of the
# three half units: 3 * 0.05 = 0.15 degrees for one decimal in degrees, while
# a one-degree slip in one angle turns it by one degree.

#: Largest tolerance, in degrees of rotation, for typed angles: one decimal in
#: degrees per angle (3 x 0.05). Coarser typing (whole degrees) must round less.
TYPED_DEGREES = 0.15

#: Smallest tolerance, in degrees of rotation, for angles typed with many
#: digits or computed (a rounded value used along the way, e.g. sqrt(3) = 1.732).
TYPED_FLOOR_DEGREES = 0.05

#: Largest entry-wise tolerance for typed numbers and matrices (two to three
#: decimals); below it, half a unit of each number's last typed decimal.
TYPED_ATOL = 5e-3

#: Smallest entry-wise tolerance for typed numbers (computed ones carry rounding noise).
TYPED_FLOOR_ATOL = 1e-6

#: Tolerance for results computed by a learner's function.
COMPUTED_ATOL = 1e-6


def decimals(value) -> int:
    """How many decimals a number was typed with: 12.5 -> 1, 12 -> 0, 0.1234 -> 4.

    A computed number (np.degrees(...), 57.2957...) has as many as a float
    holds; this stops at 12. 0.1 + 0.2 (= 0.30000000000000004) counts as 1.
    """
    v = float(value)
    if not math.isfinite(v):
        return 12
    for d in range(12):
        # a double typed with d decimals, or a float32 of one (np.float32(0.1234) is 0.12340000271797...)
        if abs(v - round(v, d)) <= 1e-12 * max(1.0, abs(v)) or (d < 8 and float(np.float32(round(v, d))) == v):
            return d
    return 12


def half_units(values) -> np.ndarray:
    """Half a unit of each value's last typed decimal (how far rounding can have moved it)."""
    arr = np.asarray(values, dtype=float)
    return np.array([0.5 * 10.0 ** -decimals(v) for v in arr.ravel()]).reshape(arr.shape)


def typed_atol(values, cap=TYPED_ATOL, floor=TYPED_FLOOR_ATOL) -> np.ndarray:
    """Entry-wise tolerances for typed numbers: their half units, clipped to [floor, cap]."""
    return np.clip(half_units(values), floor, cap)


def typed_close(got, expected, cap=TYPED_ATOL, floor=TYPED_FLOOR_ATOL) -> bool:
    """Is every typed number within rounding (its half unit, clipped) of the expected one?"""
    got, expected = np.asarray(got, dtype=float), np.asarray(expected, dtype=float)
    return bool(np.all(np.abs(got - expected) <= typed_atol(got, cap, floor) + 1e-12))


def typed_near(got, expected, cap=TYPED_ATOL) -> bool:
    """Close enough to call a miss "close" (every entry within 10 times the largest tolerance).

    The bound is inclusive with room for float noise, so that 0.2 and 0.3, both 0.05 from 0.25, are
    treated alike.
    """
    return bool(np.all(np.abs(np.asarray(got, dtype=float) - np.asarray(expected, dtype=float)) <= 10 * cap * (1 + 1e-9)))


def typed_miss(got, expected, cap=TYPED_ATOL, floor=TYPED_FLOOR_ATOL) -> str:
    """Why typed numbers near the expected ones do not pass, in words (every number stated is true).

    Names the entry furthest outside its tolerance and either how many
    decimals to give (when its typed precision is coarser than ``cap``) or the
    most rounding to its decimals can explain. It does not say how far off the
    entry is: a distance d leaves two candidates, value - d and value + d, one
    of them the answer.
    """
    shape = np.shape(got)
    got, expected = np.asarray(got, dtype=float).ravel(), np.asarray(expected, dtype=float).ravel()
    err = np.abs(got - expected)
    i = int(np.argmax(np.round(err - typed_atol(got, cap, floor), 12)))  # ties (float noise) go to the first
    value, d = got[i], decimals(got[i])
    if len(shape) == 2:
        where = f" (row {i // shape[1] + 1}, column {i % shape[1] + 1})"
    else:
        where = f" (number {i + 1} of {got.size})" if got.size > 1 else ""
    if 0.5 * 10.0 ** -d > cap * (1 + 1e-9):
        # Typed too coarsely for the check: whether or not the right value rounds to it, say only that.
        need = math.ceil(-math.log10(2 * cap) - 1e-9)
        typed = "as a whole number" if d == 0 else f"with {'one decimal' if d == 1 else f'{d} decimals'}"
        return f"{fmt(value, 6)}{where} is typed {typed}, too coarse for this check: give at least {need} decimals."
    head = f"{fmt(value, 6)}{where} is off by more than"
    if d >= 7:
        return f"{head} computing error explains (at most {fmt(floor, 6)})."
    return f"{head} rounding to {d} decimals explains (at most {fmt(max(0.5 * 10.0 ** -d, floor), 6)})."


def typed_rotation_tol(angles, degrees) -> float:
    """How far (radians) the rotation of three typed angles may be from the right one.

    Rounding each angle by at most its half unit h_i turns the rotation by at
    most h_1 + h_2 + h_3 (see the note above :data:`TYPED_DEGREES`), clipped
    to [TYPED_FLOOR_DEGREES, TYPED_DEGREES] degrees.
    """
    total_deg = _typed_rounding_degrees(angles, degrees)
    return math.radians(min(max(total_deg, TYPED_FLOOR_DEGREES), TYPED_DEGREES)) + 1e-12


def _typed_rounding_degrees(angles, degrees) -> float:
    """How far (degrees) rounding can have turned the rotation of three typed angles: the sum of their half
    units, or, for angles converted from numbers typed in the other unit (np.radians([10.1, 20.2, 30.3])
    with degrees=False), the half units of those numbers, whichever is larger."""
    arr = np.asarray(angles, dtype=float)
    total = float(np.sum(half_units(arr)))
    as_typed = total if degrees else math.degrees(total)
    converted = float(np.sum(half_units(np.rad2deg(arr) if not degrees else np.deg2rad(arr))))
    as_converted = converted if not degrees else math.degrees(converted)
    return max(as_typed, as_converted)


def other_unit_tol(angles, degrees) -> float:
    """How far (radians) the rotation of ``angles`` read in the other unit may be from the right one for
    the diagnosis "wrong unit" (the angles are in degrees if ``degrees`` is False, in radians if True).

    The angles may have been typed in that unit (each off by half a unit of its last decimal there:
    ``[0.12, 1.0, 0.34]`` in radians), or typed in the unit passed and converted (``np.radians([10.1,
    20.2, 30.3])`` with ``degrees=True``: many decimals, but each the conversion of a one-decimal
    number). The larger of the two rounding bounds, capped at 5 degrees (beyond that, "close" means
    little) and at least :data:`TYPED_FLOOR_DEGREES`. Not a pass: only which unit the angles are in.
    """
    arr = np.asarray(angles, dtype=float)
    in_other = float(np.sum(half_units(arr)))                 # typed in the other unit
    in_other_rad = math.radians(in_other) if not degrees else in_other
    converted = np.deg2rad(arr) if not degrees else np.rad2deg(arr)   # the same numbers in the unit passed
    from_passed = float(np.sum(half_units(converted)))
    from_passed_rad = math.radians(from_passed) if degrees else from_passed
    bound = max(in_other_rad, from_passed_rad)
    return math.radians(min(max(math.degrees(bound), TYPED_FLOOR_DEGREES), 5.0)) + 1e-12


def other_unit_note(degrees, err, passes) -> str:
    """What to add to a wrong-unit diagnosis when the angles, read in the other unit, are near but not
    within what the check accepts: how near (every number true), so that the learner knows what comes next."""
    if passes:
        return ""
    unit = "radians" if degrees else "degrees"
    return (f" Read as {unit}, they are {fmt_degrees(math.degrees(err), 2)} from the rotation, which rounding them "
            "can explain; with the unit fixed, the check tells you whether they are precise enough.")


def typed_rotation_miss(angles, degrees, err) -> str:
    """Why three typed angles whose rotation is ``err`` radians off do not pass (every number stated is true)."""
    arr = np.asarray(angles, dtype=float)
    bound = float(np.sum(half_units(arr)))
    bound_deg = bound if degrees else math.degrees(bound)
    tol_deg = math.degrees(typed_rotation_tol(angles, degrees) - 1e-12)
    precision = _typed_precision(angles)
    head = f"the rotation your angles give is {fmt_degrees(math.degrees(err), 2)} away from the right one"
    converted_deg = _typed_rounding_degrees(angles, degrees)
    if converted_deg > bound_deg:
        # The angles are conversions of numbers typed in the other unit (np.radians of one-decimal degrees):
        # describe those numbers, not the conversion's many decimals.
        other = np.rad2deg(arr) if not degrees else np.deg2rad(arr)
        unit = "degrees" if not degrees else "radians"
        precision = f"{_typed_precision(other)} in {unit} (then converted)"
        if converted_deg > TYPED_DEGREES + 1e-9:
            typed = "as" if precision.startswith("whole") else "with"
            return (f"{head}. Typed {typed} {precision}, rounding alone could turn it by up to "
                    f"{fmt_degrees(converted_deg, 2)}, more than this check allows ({fmt_degrees(tol_deg, 2)}): give at "
                    "least one decimal in degrees.")
        return (f"{head}, more than rounding to {precision} explains (at most {fmt_degrees(tol_deg, 2)}): check each "
                "angle (one degree off in one angle turns the rotation by one degree).")
    if bound_deg > TYPED_DEGREES + 1e-9:
        more = "" if degrees else " (about three in radians)"
        if " to " in precision:
            # Mixed: 1.0 among 0.58s reads as a whole number, and its half unit (0.5 rad = 29 degrees) is no
            # bound the learner would recognise: say what to do only.
            return (f"{head}, more than this check allows ({fmt_degrees(tol_deg, 2)}): give every angle with at "
                    f"least one decimal in degrees{more}.")
        typed = f"as {precision}" if precision == "whole numbers" else f"with {precision}"
        return (f"{head}. Typed {typed}, rounding alone could turn it by up to {fmt_degrees(bound_deg, 2)}, "
                f"more than this check allows ({fmt_degrees(tol_deg, 2)}): give at least one decimal in degrees{more}.")
    if min(decimals(a) for a in np.ravel(angles)) >= 7:
        return f"{head}, more than computing error explains (at most {fmt_degrees(tol_deg, 2)}): check each angle."
    return (f"{head}, more than rounding to {precision} explains (at most {fmt_degrees(tol_deg, 2)}): check each "
            "angle (one degree off in one angle turns the rotation by one degree).")


def _typed_precision(values) -> str:
    """Words for how the numbers were typed: 'whole numbers', 'one decimal', '3 decimals', '0 to 2 decimals'."""
    ds = [decimals(v) for v in np.asarray(values, dtype=float).ravel()]
    if min(ds) != max(ds):
        return f"{min(ds)} to {max(ds)} decimals"
    return {0: "whole numbers", 1: "one decimal"}.get(ds[0], f"{ds[0]} decimals")
