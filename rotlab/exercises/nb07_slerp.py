"""Notebook 7, slerp: eq. 40, its constant speed, animating keyframes.

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine.exercise` under the notebook's name.
"""

from __future__ import annotations

import numpy as np

import rotlab
from rotlab import Quaternion

from .boxes import fmt
from .engine import exercise
from .tolerances import COMPUTED_ATOL, TYPED_ATOL, typed_close, typed_miss, typed_near
from .toolkit import Wrong, as_array, call, case, diagnose, require_function, require_value, same_q, unit_q

NOTEBOOK = "07_slerp"

#: Why a slerp can fail on the degenerate cases: the words for each (see _slerp_cases).
_SAME, _OPPOSITE, _NEAR = "the same", "opposite", "nearly equal"


def _slerp_cases():
    """((q1, q2, t), where, degenerate) triples: general pairs, then equal, opposite and nearly equal keys."""
    q1 = Quaternion.from_axis_angle([0, 0, 1], 0.4).array
    q2 = Quaternion.from_axis_angle([1, 1, 0], 1.9).array
    q3 = Quaternion.from_axis_angle([1, -2, 0.5], 2.6).array
    neg = -Quaternion.from_axis_angle([0, 1, 0], 1.2).array  # a negative dot product with q1
    cases = []
    for a, b, name in ((q1, q2, "q1 = 0.4 about z, q2 = 1.9 about (1, 1, 0)"),
                       (q2, q3, "q1 = 1.9 about (1, 1, 0), q2 = 2.6 about (1, -2, 0.5)"),
                       (q1, neg, "q1 = 0.4 about z, q2 = -(1.2 about y) (q1 . q2 < 0)")):
        for t in (0.0, 0.25, 0.5, 0.8, 1.0):
            cases.append(((a.copy(), b.copy(), t), f"for {name}, t = {t}", None))
    nudge = Quaternion.from_axis_angle([1, 0, 0], 2e-9).array  # turns q1 by 2e-9 rad: |q1 - q2| = 1e-9
    near = (Quaternion(q1) * Quaternion(nudge)).array
    for b, name, kind in ((q1, "q1 = q2 = 0.4 about z", _SAME),
                          (-q1, "q1 = 0.4 about z, q2 = -q1 (the same rotation, the other sign)", _OPPOSITE),
                          (near, "q1 = 0.4 about z, q2 = q1 turned by 2e-9 rad (|q1 - q2| = 1e-9)", _NEAR)):
        for t in (0.25, 0.5):
            cases.append(((q1.copy(), b.copy(), t), f"for {name}, t = {t}", kind))
    return cases


def _short(a, b):
    """q2 with the sign that makes q1 . q2 >= 0 (the short way round)."""
    return b if float(np.dot(a, b)) >= 0 else -b


def _power_form(a, b, t, kind):
    """The learner's power forms with q1 on the wrong side: (q1^-1 q2)^t q1 ("right") or q1 (q2 q1^-1)^t ("mixed")."""
    q1, q2 = Quaternion(a), Quaternion(_short(a, b))
    if kind == "right":
        return ((q1.conj() * q2) ** t * q1).array
    return (q1 * (q2 * q1.conj()) ** t).array


def _slerp_at(a, b, t):
    """Slerp at any t (the short way), also outside [0, 1]: what a slip in the angle or in t gives."""
    return (Quaternion(a) * (Quaternion(a).conj() * Quaternion(_short(a, b))) ** t).array


def _degenerate_message(kind) -> str:
    where = {_SAME: "q1 and q2 are equal, so the angle theta between them is 0",
             _OPPOSITE: "q2 = -q1, so theta is 0 after the sign flip (180 degrees without it)",
             _NEAR: "q1 and q2 are 1e-9 apart, so theta is about 1e-9 and rounds to 0 in arccos"}[kind]
    return (f"your slerp returned NaN or infinite values: here {where}, and sin(theta) = 0. "
            "A formula that divides by sin(theta) needs a guard for that case (e.g. return q1, or nlerp, "
            "when theta is tiny), or use atan2 and the vector part as in eq. 40.")


@exercise(
    "slerp", NOTEBOOK, "function",
    "Implement slerp by eq. 40",
    nudges=[
        "Eq. 40: slerp(q1, q2, t) = q1 (q1^-1 q2)^t. For unit q1, q1^-1 = q1*.",
        "Write r = q1* q2 = (cos phi, sin phi u); then r^t = (cos(t phi), sin(t phi) u).",
    ],
    stronger=[
        "Get phi from r's scalar part and the length of its vector part with np.arctan2 (arccos loses accuracy "
        "near phi = 0); u is the vector part made unit length.",
        "If q1 . q2 < 0, replace q2 by -q2 first (the same rotation), or the interpolation takes the long way round. "
        "And when q1 and q2 are (nearly) the same rotation, phi = 0: do not divide by sin(phi) or |r_v| there.",
    ],
    allow=("Quaternion", "Quaternion.*"),
    points=2,
    library=("slerp",),
)
def _check_slerp(answer):
    func = require_function(answer)
    for (a, b, t), where, degenerate in _slerp_cases():
        expected = rotlab.slerp(a, b, t)
        with case(where):
            got = as_array(call(func, (a.copy(), b.copy(), t)), (4,), "your quaternion", finite=False)
            if not np.all(np.isfinite(got)):
                raise Wrong(_degenerate_message(degenerate) if degenerate else "your slerp returned NaN or infinite values.")
            unit_q(got, "your quaternion")
            if same_q(got, expected, COMPUTED_ATOL):
                continue
            alts = [
                (rotlab.slerp(a, b, t, shortest=False), "this is the long way round: when q1 . q2 < 0, use -q2 (the same rotation) so that the path is at most 180 degrees."),
                (rotlab.nlerp(a, b, t), "that is nlerp (normalized lerp): the right path, but not at constant speed."),
                (rotlab.nlerp(a, b, t, shortest=False), "that is nlerp the long way round: neither the short path nor constant speed."),
                (rotlab.slerp(b, a, t), "your slerp runs from q2 to q1: at t = 0 it must give q1."),
                (rotlab.slerp(a, b, 1 - t), "your slerp runs from q2 to q1: at t = 0 it must give q1."),
                (_power_form(a, b, t, "right"), "you multiplied in the wrong order: (q1^-1 q2)^t q1 is not eq. 40; "
                                                "q1 stands on the left, q1 (q1^-1 q2)^t (quaternions do not commute)."),
                (_power_form(a, b, t, "mixed"), "you mixed the two forms: q1^-1 q2 goes with q1 on the left, "
                                                "q1 (q1^-1 q2)^t, and q2 q1^-1 with q1 on the right, (q2 q1^-1)^t q1."),
                (_slerp_at(a, b, 2 * t), "your slerp goes twice as far: with r = q1^-1 q2 = (cos phi, sin phi u), phi "
                                         "is half the rotation angle, and r^t = (cos(t phi), sin(t phi) u)."),
                (_slerp_at(a, b, t / 2), "your slerp goes half as far: r^t = (cos(t phi), sin(t phi) u) with phi the "
                                         "angle of r = (cos phi, sin phi u) itself, not phi/2."),
            ]
            raise Wrong(diagnose(got, expected, alts, lambda x, y: same_q(x, y, COMPUTED_ATOL),
                                   f"expected the rotation {fmt(Quaternion(expected).canonical().array)}, got {fmt(got)}."))
    return ("Your slerp follows q1 (q1^-1 q2)^t the short way round for every pair and t tried, "
            "including equal, opposite and nearly equal keys.")


SPEED_Q2_AXIS = (1.0, 2.0, 3.0)
SPEED_Q2_DEGREES = 120.0


def _speed_reference(kind="slerp"):
    q1 = Quaternion.identity()
    q2 = Quaternion.from_axis_angle(SPEED_Q2_AXIS, SPEED_Q2_DEGREES, degrees=True)
    f = {"slerp": rotlab.slerp, "nlerp": rotlab.nlerp, "lerp": rotlab.lerp}[kind]
    qs = f(q1, q2, np.linspace(0, 1, 11)).array
    qs = qs / np.linalg.norm(qs, axis=-1, keepdims=True)
    d = np.abs(np.einsum("ij,ij->i", qs[:-1], qs[1:]))
    return 2 * np.arccos(np.clip(d, -1, 1))


@exercise(
    "slerp-speed", NOTEBOOK, "value",
    "Slerp turns at constant speed",
    nudges=[
        "Sample q(t) = slerp(q1, q2, t) at the 11 times t = 0, 0.1, ..., 1 (np.linspace makes them), then look at "
        "each pair of consecutive samples.",
        "Give the 10 angles in radians, as an array of shape (10,).",
    ],
    stronger=[
        "The rotation angle between consecutive samples a and b is the angle of a^-1 b: 2 arccos(|a . b|) for unit "
        "quaternions (clip the dot product to 1 against rounding).",
    ],
    points=1,
)
def _check_speed(answer):
    try:
        eleven = not isinstance(answer, (str, bytes, dict)) and answer is not ... and np.size(answer) == 11
    except Exception:  # a ragged list: as_array says what is wrong with it
        eleven = False
    got = as_array(require_value(answer), (10,), "your angles",
                 note=" (11 samples have 10 steps between consecutive ones)" if eleven else "")
    expected = _speed_reference()
    if not typed_close(got, expected) and typed_close(np.deg2rad(got), expected):
        # degrees converted from radians typed rounded (np.degrees([0.1234] * 10)): their many decimals
        # would give them the computed-answer tolerance, and the diagnosis below would miss them
        raise Wrong("Degrees given where radians were asked: convert with np.deg2rad.")
    if typed_close(got, expected):
        return (f"All ten steps are {fmt(expected[0])} rad = {fmt(np.rad2deg(expected[0]), 2)} degrees: "
                "slerp turns at constant angular speed.")
    alts = [
        (np.rad2deg(expected), "Degrees given where radians were asked: convert with np.deg2rad."),
        (expected / 2, "These are half the rotation angles: the 4D angle arccos(a . b) between unit quaternions is half the rotation angle."),
        (_speed_reference("nlerp"), "Your steps vary: these come from nlerp (or lerp), which moves faster in the middle. Use slerp."),
        (_speed_reference("nlerp") / 2, "These are nlerp's steps, and half angles: use slerp and 2 arccos(|a . b|)."),
        (np.cumsum(expected), "These are the angles from q1 to each sample, summed up: give the angle of each step, "
                              "between consecutive samples a and b."),
    ]
    base = ("Your steps are not all equal: slerp's should be." if np.ptp(got) > TYPED_ATOL
            else "Your steps are equal, but ten of them do not add up to the whole turn from q1 to q2.")
    if typed_near(got, expected) and not any(typed_close(got, a) for a, _ in alts):
        raise Wrong(f"Close, but {typed_miss(got, expected)}")
    raise Wrong(diagnose(got, expected, alts, typed_close, base))


KEYFRAME_TIMES = (0.0, 1.0, 3.0, 4.0)


def keyframe_keys() -> np.ndarray:
    """The keys of the keyframe exercise: four unit quaternions, (4, 4), the third with a negative dot product."""
    keys = Quaternion.from_euler([[0, 0, 0], [90, 0, 0], [90, 60, 0], [30, 60, 120]], "XYZ", degrees=True).array.copy()
    keys[2] = -keys[2]  # the same rotation, stored with the other sign
    return keys


@exercise(
    "keyframes", NOTEBOOK, "function",
    "Animate keyframes",
    nudges=[
        "Find the segment: the i with times[i] <= t <= times[i + 1] (np.searchsorted helps).",
        "Within a segment slerp's parameter runs from 0 to 1: rescale t by the segment's start time and length.",
        "The key stored with a negative sign: q and -q are the same rotation, but slerp between q1 and -q2 goes the "
        "long way round. Look at the dot product of each segment's two keys.",
    ],
    stronger=[
        "Slerp the two keys of that segment at the local parameter, with your slerp or rotlab.slerp (given two "
        "arrays it returns an array; given two Quaternions, a Quaternion, whose .array is the 4 numbers); at the "
        "last key time, stay in the last segment. If you write the slerp yourself, flip the second key to -key "
        "where the dot product is negative (rotlab.slerp does that by default).",
    ],
    allow=("slerp", "nlerp", "Quaternion", "Quaternion.*"),
    points=2,
    library=("QuaternionSpline",),
)
def _check_keyframes(answer):
    func = require_function(answer)
    times = np.array(KEYFRAME_TIMES)
    keys = keyframe_keys()
    spline = rotlab.QuaternionSpline(times, keys)
    for t in (0.0, 0.5, 1.0, 1.5, 2.2, 3.0, 3.6, 4.0):
        where = f"at t = {t}"
        i = int(min(np.searchsorted(times, t, side="right") - 1, len(times) - 2))
        u = (t - times[i]) / (times[i + 1] - times[i])
        expected = rotlab.slerp(keys[i], keys[i + 1], u)
        with case(where):
            got = as_array(call(func, (times.copy(), keys.copy(), t)), (4,), "your quaternion")
            unit_q(got, "your quaternion")
            if same_q(got, expected, COMPUTED_ATOL) or same_q(got, spline(t).array, COMPUTED_ATOL):
                continue
            alts = [
                (rotlab.slerp(keys[i], keys[i + 1], t), "you used t itself; use the local parameter, t rescaled to run from 0 to 1 over its segment."),
                (rotlab.slerp(keys[i], keys[i + 1], u, shortest=False), "this is the long way round between two keys: flip a key to -key when the dot product is negative."),
                (rotlab.nlerp(keys[i], keys[i + 1], u), "that is nlerp between the keys: the right path, not at constant speed."),
            ]
            k = [j for j, tk in enumerate(times) if tk == t]
            if not k:  # between key times (at a key time the base message says which key it must be)
                length = times[i + 1] - times[i]
                for u_bad in (t - times[i], t - i):
                    if length != 1 and abs(u_bad - u) > 1e-12:
                        alts.append((_slerp_at(keys[i], keys[i + 1], u_bad),
                                     f"right keys ({i} and {i + 1}), wrong local parameter: this segment lasts "
                                     f"{fmt(length)}, and the local parameter divides by that length."))
                for j in range(len(keys)):
                    alts.append((keys[j], f"that is key {j} itself: between key times the animation moves between "
                                          "the two keys around t."))
                for j in range(len(keys) - 1):
                    # the segment j (from t's integer part, say) with the local parameter, or with u = t - j
                    for u_j in ((t - times[j]) / (times[j + 1] - times[j]), t - j):
                        if j != i:
                            alts.append((_slerp_at(keys[j], keys[j + 1], u_j),
                                         f"that comes from keys {j} and {j + 1}, but t = {t} lies between times[{i}] = "
                                         f"{fmt(times[i])} and times[{i + 1}] = {fmt(times[i + 1])}: find the segment "
                                         "from the times (they are not evenly spaced)."))
            base = (f"at a key time your animation must be at key {k[0]}." if k
                    else f"between keys {i} and {i + 1} expected the rotation {fmt(Quaternion(expected).canonical().array)}, got {fmt(got)}.")
            raise Wrong(diagnose(got, expected, alts, lambda x, y: same_q(x, y, COMPUTED_ATOL), base))
    return "Your animation passes through every key and slerps the short way in between."
