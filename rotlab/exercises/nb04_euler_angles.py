"""Notebook 4, Euler angles: the 80-degree rotation's angles, its second camera triple, angle extraction (eqs. 8-10), gimbal lock.

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine.exercise` under the notebook's name.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

import rotlab

from .boxes import fmt, fmt_degrees
from .engine import exercise
from .tolerances import (
    COMPUTED_ATOL,
    TYPED_DEGREES,
    other_unit_note,
    other_unit_tol,
    typed_rotation_miss,
    typed_rotation_tol,
)
from .toolkit import (
    Invalid,
    Wrong,
    as_array,
    bool_option,
    call,
    case,
    close,
    require_function,
    require_value,
    rot_angle,
)

NOTEBOOK = "04_euler_angles"

EULER_80_MATRIX = rotlab.axis_angle_to_matrix([1.0, 1.0, 1.0], 80.0, degrees=True)
_ALL_SEQS = [s for s in rotlab.CLASSIC_SEQUENCES + rotlab.TAIT_BRYAN_SEQUENCES] + \
            [s.upper() for s in rotlab.CLASSIC_SEQUENCES + rotlab.TAIT_BRYAN_SEQUENCES]


def _euler_matrix(angles, seq, degrees):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rotlab.euler_to_matrix(angles, seq, degrees=degrees)


def _wrap_deg(a):
    """An angle difference in degrees, wrapped to [-180, 180)."""
    return ((a + 180.0) % 360.0) - 180.0


def _listed(seqs) -> str:
    """'a', 'b' and 'c'."""
    names = [repr(s) for s in seqs]
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + f" and {names[-1]}"


def _check_seq(seq):
    if seq is None:
        raise Invalid("Tell the checker which sequence your angles are for, e.g. check('euler-80', angles, seq='yxz', degrees=True).")
    try:
        rotlab.euler_to_matrix([0.0, 0.0, 0.0], seq)
    except (TypeError, ValueError) as exc:
        raise Invalid(str(exc).rstrip(".") + ".") from None
    return seq


@exercise(
    "euler-80", NOTEBOOK, "value",
    "Euler angles of 80 degrees about (1, 1, 1)/sqrt(3)",
    nudges=[
        "Two steps: build the rotation matrix of 80 degrees about (1, 1, 1)/sqrt(3) (the task names the function "
        "for that), then read angles off it.",
        "For the camera's y-x-z angles apply eqs. 8-10 to that matrix; numpy counts from 0 (R31 is R[2, 0]). "
        "Give at least one decimal in degrees, and tell the check the sequence and the unit (seq=, degrees=).",
    ],
    stronger=[
        "Eq. 9 reads p off a single entry of R; eqs. 8 and 10 each take np.arctan2 of two entries, y first. "
        "The results are radians: convert them before you pass degrees=True.",
        "For a classic sequence, write out its matrix the same way, e.g. Rz(a) Rx(b) Rz(c) for intrinsic 'ZXZ': "
        "one entry is cos b alone, and a and c each come from a pair of entries of one row or column.",
    ],
    options=("seq", "degrees", "classic"),
    points={"euler-80-check": 2, "euler-80-classic-check": 1},
)
def _check_euler_80(answer, seq=None, degrees=False, classic=False):
    answer = require_value(answer)
    angles = as_array(answer, (3,), "angles")
    seq = _check_seq(seq)
    degrees = bool_option(degrees)
    classic = bool_option(classic, "classic")
    if classic and seq.lower() not in rotlab.CLASSIC_SEQUENCES:
        # The task asks for a classic sequence: a Tait-Bryan one is wrong whether or not its angles fit.
        raise Wrong(f"{seq!r} is not a classic Euler sequence: its three axes all differ (a Tait-Bryan sequence, "
                     "like the camera's y-x-z). A classic sequence turns about the same axis first and third, "
                     "e.g. 'ZXZ' or 'zyz'.")
    target = EULER_80_MATRIX
    tol = typed_rotation_tol(angles, degrees)
    got = _euler_matrix(angles, seq, degrees)
    err = rot_angle(got, target)
    unit = "degrees" if degrees else "radians"
    if err <= tol:
        kind = "intrinsic" if seq.isupper() else "extrinsic"
        return f"These {kind} {seq!r} angles rebuild the rotation by 80 degrees about (1, 1, 1)/sqrt(3)."
    fits_target = lambda M, tol=tol: rot_angle(M, target) <= tol  # noqa: E731
    # The other unit, within what rounding explains there (np.radians([10.1, 20.2, 30.3]) with degrees=True
    # has many decimals, each the conversion of a one-decimal number; the pass tolerance of those decimals
    # is far too tight for this diagnosis).
    other_err = rot_angle(_euler_matrix(angles, seq, not degrees), target)
    if other_err <= other_unit_tol(angles, degrees):
        note = other_unit_note(degrees, other_err, other_err <= typed_rotation_tol(angles, not degrees))
        if degrees:
            raise Wrong("Radians given where degrees were asked: your angles fit in radians, but you passed "
                         "degrees=True." + note)
        raise Wrong("Your angles look like degrees, but you did not pass degrees=True (rotlab reads angles as "
                     "radians by default)." + note)
    swapped = seq.lower() if seq.isupper() else seq.upper()
    # Every sequence the angles fit: about (1, 1, 1)/sqrt(3) one triple fits several (x, y and z look alike).
    # The message names one, the one that matters here (the case-swapped sequence, else one of the task's kind:
    # classic for the classic task, the camera's 'yxz' for the other; then the notebook's own 'yxz' and 'ZXZ'),
    # and counts the rest: issue 28 found a list of six sequences too much to read.
    kind_of_task = (lambda s: s.lower() in rotlab.CLASSIC_SEQUENCES) if classic else (lambda s: s == "yxz")
    fits = sorted((s for s in _ALL_SEQS if s != seq and fits_target(_euler_matrix(angles, s, degrees))),
                  key=lambda s: (s != swapped, not kind_of_task(s), s not in ("yxz", "ZXZ"), _ALL_SEQS.index(s)))
    reverse = fits_target(_euler_matrix(angles[::-1], seq, degrees))
    kind = "extrinsic, fixed axes" if swapped.islower() else "intrinsic, rotating axes"
    others = [s for s in fits if s != swapped]
    several = "(about (1, 1, 1)/sqrt(3) one triple fits several sequences)"
    also = (f" They also fit {_n_others(len(others))} {several}: pass the sequence you computed them with."
            if others else "")
    if swapped in fits and reverse:  # intrinsic (a, b, c) is extrinsic (c, b, a): either slip gives this
        raise Wrong(f"Your angles fit {swapped!r} ({kind}), not {seq!r}: either intrinsic and extrinsic are mixed up, "
                     f"or the angles are in reverse order ({seq!r} takes them the other way round). Upper case is "
                     "intrinsic, lower case extrinsic." + also)
    if fits == [swapped]:
        raise Wrong(f"Intrinsic and extrinsic are mixed up: your angles fit {swapped!r} ({kind}), "
                     f"but you said {seq!r}. Upper case is intrinsic, lower case extrinsic.")
    if reverse:
        raise Wrong(f"Your angles are in reverse order for {seq!r}: give them in the order of the sequence's letters."
                     + also)
    if rot_angle(got, target.T) <= tol:
        raise Wrong("Your angles give the inverse rotation (-80 degrees about the axis): check the signs.")
    if len(fits) == 1:
        raise Wrong(f"Your angles fit the sequence {fits[0]!r}, not {seq!r}: pass seq={fits[0]!r}.")
    if fits and swapped in fits:
        raise Wrong(f"Your angles do not fit {seq!r}. They fit {swapped!r} ({kind}: are upper and lower case mixed "
                     f"up? Upper case is intrinsic, lower case extrinsic) and {_n_others(len(others))} {several}: "
                     "pass the sequence you computed them with as seq=.")
    if fits:
        raise Wrong(f"Your angles do not fit {seq!r}, but they fit {fits[0]!r} and {_n_others(len(fits) - 1)} "
                     f"{several}. Pass the sequence you computed them with as seq=.")
    # One angle with the wrong sign (a slip in eq. 8 or 10, or a minus dropped when typing): say which.
    flipped = [i for i in range(3)
               if fits_target(_euler_matrix(np.where(np.arange(3) == i, -angles, angles), seq, degrees))]
    if len(flipped) == 1 and abs(angles[flipped[0]]) > tol:
        raise Wrong(f"Your {_angle_name(seq, flipped[0])} has the wrong sign: with it negated, your {seq!r} angles "
                     "rebuild the rotation.")
    if np.rad2deg(err) < 5:
        raise Wrong(f"Close, but {typed_rotation_miss(angles, degrees, err)}")
    raise Wrong(f"These {seq!r} angles ({unit}) rebuild a rotation that is {fmt_degrees(np.rad2deg(err), 1)} "
                 "away from the target.")


def _n_others(n: int) -> str:
    """'1 other sequence', '5 other sequences'."""
    return f"{n} other sequence{'' if n == 1 else 's'}"


def _angle_name(seq: str, i: int) -> str:
    """How the message names angle ``i`` of ``seq``: the camera's h, p, r for 'yxz', else by place and axis."""
    if seq == "yxz":
        return ("head angle h", "pitch p", "roll r")[i]
    return f"{('first', 'second', 'third')[i]} angle (about {seq[i].lower()})"


@exercise(
    "euler-80-other", NOTEBOOK, "value",
    "The second camera triple of the 80-degree rotation",
    nudges=[
        "Eq. 9 gives p = arcsin(R32) in [-90, 90] degrees, but another pitch has the same sine.",
        "Mirroring the pitch turns the camera upside down; turning head and roll further can turn it back.",
    ],
    stronger=[
        "Take the pitch beyond 90 degrees with the same sine as yours, then find out (with "
        "rotlab.camera_matrix(..., degrees=True) and np.allclose) by how much head and roll must change for the "
        "matrix to come out the same again.",
    ],
    options=("degrees",),
    points=1,
)
def _check_euler_80_other(answer, degrees=True):
    angles = as_array(require_value(answer), (3,), "angles")
    degrees = bool_option(degrees)
    rad = angles if not degrees else np.deg2rad(angles)
    tol = typed_rotation_tol(angles, degrees)
    target = EULER_80_MATRIX
    got = rotlab.camera_matrix(*rad)
    err = rot_angle(got, target)
    if err <= tol:
        if np.cos(rad[1]) > 0:
            raise Wrong("Right rotation, but that is the triple of eqs. 8-10, with p in [-90, 90] degrees: "
                         "give the other one, with the pitch beyond 90 degrees.")
        return ("Right: (h + 180, 180 - p, r + 180) rebuilds the same matrix. Eq. 9 only knows sin p, and "
                "sin p = sin(180 - p); the extra half turns of head and roll undo the mirrored pitch.")
    other_err = rot_angle(rotlab.camera_matrix(*angles, degrees=not degrees), target)
    if other_err <= other_unit_tol(angles, degrees):  # within what rounding explains in that unit
        note = other_unit_note(degrees, other_err, other_err <= typed_rotation_tol(angles, not degrees))
        raise Wrong(("Radians given where degrees were asked: pass degrees=False for radians."
                      if degrees else "Your angles look like degrees: pass degrees=True.") + note)
    h, p, r = rad
    # Undo each of the three changes of the rule in turn: if some (not all) of them were made, say so.
    partial = [(h + np.pi * dh, np.pi - p if dp else p, r + np.pi * dr)
               for dh in (0, 1) for dp in (0, 1) for dr in (0, 1) if (dh, dp, dr) != (0, 0, 0)]
    if any(rot_angle(rotlab.camera_matrix(*a), target) <= tol for a in partial):
        raise Wrong("Changing only some of the angles is not enough: in the second triple all three angles differ "
                     "from those of eqs. 8-10.")
    if np.rad2deg(err) < 5:
        raise Wrong(f"Close, but {typed_rotation_miss(angles, degrees, err)}")
    raise Wrong(f"E(h, p, r) of your angles is {fmt_degrees(np.rad2deg(err), 1)} away from the target rotation.")


def _camera_cases():
    triples = [(0.3, 0.2, -0.4), (2.5, -1.0, 1.9), (-2.8, 1.2, 3.0), (1.0, -0.3, -2.2)]
    cases = [((rotlab.camera_matrix(*t),), f"for R = E(h={t[0]}, p={t[1]}, r={t[2]})") for t in triples]
    # Angles with every decimal used: the triples above have one decimal, so a function that rounds
    # its angles (np.round(..., 2)) passed them all.
    cases.append(((rotlab.axis_angle_to_matrix([1.0, 2.0, 3.0], 1.0),), "for R = rotation by 1 rad about (1, 2, 3)/|(1, 2, 3)|"))
    return cases


@exercise(
    "camera-angles", NOTEBOOK, "function",
    "Angle extraction, eqs. 8-10",
    nudges=[
        "Write out E(h, p, r) = Rz(r) Rx(p) Ry(h) (eq. 7) and look for an entry that holds a single angle, "
        "and for pairs of entries that share a factor cos p.",
        "Eqs. 8-10 read p off one entry and h and r off two entries each; numpy counts from 0 (R32 is R[2, 1]).",
    ],
    stronger=[
        "R32 = sin p gives p (eq. 9). In the bottom row, R31 and R33 hold cos p times sin h and cos h (mind the "
        "sign of R31), and the middle column holds r the same way: np.arctan2(y, x), y first, turns such a pair "
        "into the angle. Return (h, p, r) in radians.",
    ],
    allow=("camera_matrix", "rx", "ry", "rz"),
    points=1,
    library=("camera_angles",),
)
def _check_camera_angles(answer):
    func = require_function(answer)
    for (R,), where in _camera_cases():
        with case(where):
            got = as_array(call(func, (R,)), (3,), "your angles")
            rebuilt = rotlab.camera_matrix(*got)
            if close(rebuilt, R, COMPUTED_ATOL):
                continue
            ref = rotlab.camera_angles(R)
            if close(rotlab.camera_matrix(*got, degrees=True), R, COMPUTED_ATOL):
                raise Wrong("your angles are in degrees: return radians.")
            if close(rotlab.camera_matrix(*got[::-1]), R, COMPUTED_ATOL):
                raise Wrong("you returned (r, p, h): return (h, p, r).")
            if close(got, rotlab.camera_angles(R.T), COMPUTED_ATOL):
                raise Wrong("you read the matrix transposed (R_ij as R_ji): R31 is row 3, column 1, i.e. R[2, 0].")
            wrapped = (got - ref + np.pi) % (2 * np.pi) - np.pi
            if np.max(np.abs(wrapped)) < 5e-3:
                raise Wrong("your angles are close (within 0.005 rad) but not right to 1e-6: if you rounded them, "
                             "return them unrounded; if not, look for a small slip in eqs. 8-10.")
            half_turn = [name for name, d in zip(("h", "p", "r"), wrapped) if abs(abs(d) - np.pi) <= 1e-6]
            if half_turn and all(abs(d) <= 1e-6 or abs(abs(d) - np.pi) <= 1e-6 for d in wrapped) and "p" not in half_turn:
                raise Wrong(f"your {' and '.join(half_turn)} {'is' if len(half_turn) == 1 else 'are'} off by 180 degrees: "
                             "np.arctan(y / x) cannot tell (y, x) from (-y, -x); use np.arctan2(y, x), y first.")
            bad = [name for name, d in zip(("h", "p", "r"), wrapped) if abs(d) > 1e-6]
            raise Wrong(f"your {', '.join(bad)} {'is' if len(bad) == 1 else 'are'} wrong "
                         f"(E(h, p, r) of your angles is not R); check eq{'s' if len(bad) > 1 else ''}. "
                         + ", ".join({'h': '8', 'p': '9', 'r': '10'}[b] for b in bad) + ".")
    return "Eqs. 8-10 recover (h, p, r): E(h, p, r) rebuilds every test matrix."


@exercise(
    "gimbal-lock", NOTEBOOK, "value",
    "Meet gimbal lock: two camera triples, one matrix",
    nudges=[
        "At pitch p = 90 degrees the head axis (y) is turned onto the roll axis: h and r turn about the same line.",
        "Try rotlab.camera_matrix(h, 90, r, degrees=True) for a few h, r and compare with E(30, 90, 0) (np.allclose).",
    ],
    stronger=[
        "At p = +90 degrees the matrix depends on h and r only through one combination of the two: change h by "
        "10 degrees and find the change of r that gives E(30, 90, 0) back.",
    ],
    options=("degrees",),
    points=1,
)
def _check_gimbal(answer, degrees=True):
    angles = as_array(require_value(answer), (3,), "angles")
    degrees = bool_option(degrees)
    deg = angles if degrees else np.rad2deg(angles)
    tol = typed_rotation_tol(angles, degrees)
    tol_deg = math.degrees(tol)
    target = rotlab.camera_matrix(30.0, 90.0, 0.0, degrees=True)
    h, p, r = deg
    if abs(_wrap_deg(p - 90.0)) > tol_deg:
        if not degrees and abs(_wrap_deg(angles[1] - 90.0)) <= TYPED_DEGREES:
            raise Wrong("Your angles look like degrees (pitch 90), but you passed degrees=False: pass degrees=True.")
        if abs(_wrap_deg(p + 90.0)) <= tol_deg:
            raise Wrong("At p = -90 degrees the camera is in gimbal lock too, but E(h, -90, r) is never "
                         "E(30, 90, 0): the exercise's triple has p = +90, so keep the pitch at +90.")
        if degrees and abs(p - math.pi / 2) < 2e-2:
            if max(abs(h), abs(r)) > 2 * math.pi:  # head and roll are plainly degrees: only the pitch is in radians
                raise Wrong(f"Your pitch {fmt(p, 4)} is 90 degrees in radians (pi/2), but your other angles are in "
                             "degrees: give the pitch in degrees too, as 90.")
            raise Wrong("Radians given where degrees were asked: pass degrees=False for radians, or give the pitch as 90.")
        raise Wrong(f"Keep the pitch at 90 degrees (yours is {fmt(p, 2)}): gimbal lock happens there.")
    if abs(_wrap_deg(h - 30.0)) <= tol_deg:
        if abs(_wrap_deg(r)) <= tol_deg:
            raise Wrong("That is the triple you were given (h = 30): find one with a different head angle h.")
        raise Wrong(f"Your h = {fmt(h, 2)} is, within rounding, the head angle you were given (30): find a triple "
                     "with a clearly different h.")
    got = rotlab.camera_matrix(*deg, degrees=True)
    err = rot_angle(got, target)
    if err <= tol:
        return (f"E({fmt(h, 2)}, {fmt(p, 2)}, {fmt(r, 2)}) = E(30, 90, 0): at pitch 90 degrees head and roll turn "
                "about the same axis, only h + r is determined, and one degree of freedom is lost.")
    if abs(_wrap_deg(h - r - 30.0)) <= tol_deg:
        raise Wrong("Your h - r = 30, but at pitch +90 degrees that is not the combination of h and r that "
                     "decides the matrix: try rotlab.camera_matrix(h, 90, r, degrees=True) for a few h and r to see "
                     "which one does.")
    raise Wrong(f"E({fmt(h, 2)}, {fmt(p, 2)}, {fmt(r, 2)}) is a different rotation from E(30, 90, 0): "
                 f"they differ by {fmt_degrees(np.rad2deg(err), 2)}.")
