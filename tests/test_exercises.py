"""The checks test themselves: for every exercise, known-good and known-equivalent
answers pass, a catalogue of known-wrong answers is rejected with the right
explanation, placeholders are "not attempted", wrong types get a friendly
message, and strict mode raises.

The reference answers here are written straight from the lecture's equations,
independently of the checker's own references.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotlab
from rotlab import Quaternion
from rotlab import exercises as ex
from rotlab.exercises import check, hint


@pytest.fixture(autouse=True)
def _lenient(monkeypatch):
    """The root conftest.py turns strict checks on for notebooks; these tests look at the feedback."""
    monkeypatch.delenv(ex.STRICT_ENV, raising=False)


# --------------------------------------------------------------------------
# Reference answers, from the lecture.
# --------------------------------------------------------------------------

def my_rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def my_ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def my_rz(a):
    c, s = np.cos(a), np.sin(a)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]  # a nested list is fine


def my_camera_angles(R):
    return (math.atan2(-R[2, 0], R[2, 2]), math.asin(R[2, 1]), math.atan2(-R[0, 1], R[1, 1]))


def my_complete_basis(r):
    r = np.asarray(r, float) / np.linalg.norm(r)
    a = np.abs(r)
    if a[0] <= a[1] and a[0] <= a[2]:
        s = np.array([0, -r[2], r[1]])
    elif a[1] <= a[0] and a[1] <= a[2]:
        s = np.array([-r[2], 0, r[0]])
    else:
        s = np.array([-r[1], r[0], 0])
    s = s / np.linalg.norm(s)
    return np.array([r, s, np.cross(r, s)])


def my_axis_rotation(r, alpha):
    M = my_complete_basis(r)
    return M.T @ my_rx(alpha) @ M


def my_axis_angle(R):
    w, V = np.linalg.eig(R)
    n = np.real(V[:, np.argmin(np.abs(w - 1))])
    n = n / np.linalg.norm(n)
    c = (np.trace(R) - 1) / 2
    s = 0.5 * np.dot(n, [R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return n, math.atan2(s, c)


def my_hamilton(q, p):
    qs, qv, ps, pv = q[0], np.asarray(q[1:]), p[0], np.asarray(p[1:])
    return np.concatenate([[qs * ps - qv @ pv], np.cross(qv, pv) + ps * qv + qs * pv])


def conj(q):
    return np.asarray(q) * np.array([1, -1, -1, -1])


def my_inverse(q):
    return conj(q) / np.dot(q, q)


def my_rotate(q, v):
    return my_hamilton(my_hamilton(q, np.r_[0, v]), conj(q))[1:]


def my_two_vectors(s, t):
    d = float(np.dot(s, t))
    if d < -1 + 1e-12:
        n = my_complete_basis(s)[1]
        return np.r_[0.0, n]
    q = np.r_[1 + d, np.cross(s, t)]
    return q / np.linalg.norm(q)


def my_slerp(q1, q2, t, shortest=True):
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    if shortest and q1 @ q2 < 0:
        q2 = -q2
    r = my_hamilton(conj(q1), q2)
    phi = math.atan2(np.linalg.norm(r[1:]), r[0])
    vn = np.linalg.norm(r[1:])
    u = r[1:] / vn if vn > 0 else np.zeros(3)
    return my_hamilton(q1, np.r_[math.cos(t * phi), math.sin(t * phi) * u])


def my_nlerp(q1, q2, t):
    q1, q2 = np.asarray(q1), np.asarray(q2)
    if q1 @ q2 < 0:
        q2 = -q2
    q = (1 - t) * q1 + t * q2
    return q / np.linalg.norm(q)


def keyframer(interp, local=True):
    def animate(times, keys, t):
        i = int(min(np.searchsorted(times, t, side="right") - 1, len(times) - 2))
        u = (t - times[i]) / (times[i + 1] - times[i]) if local else t
        return interp(keys[i], keys[i + 1], u)

    return animate


def speed_steps(interp):
    q1 = np.array([1.0, 0, 0, 0])
    q2 = Quaternion.from_axis_angle([1, 2, 3], 120, degrees=True).array
    qs = [interp(q1, q2, t) for t in np.linspace(0, 1, 11)]
    return np.array([2 * math.acos(min(1.0, abs(float(a @ b)))) for a, b in zip(qs[:-1], qs[1:])])


def shoemake_unguarded(q1, q2, t):
    """Shoemake's sin form, short way round, with no guard for sin(theta) = 0."""
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    if q1 @ q2 < 0:
        q2 = -q2
    theta = np.arccos(np.clip(q1 @ q2, -1, 1))
    return (np.sin((1 - t) * theta) * q1 + np.sin(t * theta) * q2) / np.sin(theta)


def shoemake_guarded(q1, q2, t):
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    if q1 @ q2 < 0:
        q2 = -q2
    theta = np.arccos(np.clip(q1 @ q2, -1, 1))
    if np.sin(theta) < 1e-6:
        q = (1 - t) * q1 + t * q2
        return q / np.linalg.norm(q)
    return (np.sin((1 - t) * theta) * q1 + np.sin(t * theta) * q2) / np.sin(theta)


def solution_slerp(q1, q2, t):
    """The solution notebook's slerp: rotlab.Quaternion's operations are fine inside it."""
    q1, q2 = np.asarray(q1, dtype=float), np.asarray(q2, dtype=float)
    if q1 @ q2 < 0:
        q2 = -q2
    r = Quaternion(q1).conj() * Quaternion(q2)
    phi = np.arctan2(np.linalg.norm(r.vector), r.w)
    u = r.vector / np.linalg.norm(r.vector) if phi > 0 else np.zeros(3)
    r_t = Quaternion(np.cos(t * phi), *(np.sin(t * phi) * u))
    return (Quaternion(q1) * r_t).array


def solution_rotation_between(s, t):
    """The solution notebook's answer: rotlab.complete_basis for the antiparallel case is allowed."""
    s, t = np.asarray(s, dtype=float), np.asarray(t, dtype=float)
    d = s @ t
    if d < -1 + 1e-12:
        return np.concatenate([[0.0], rotlab.complete_basis(s)[1]])
    q = np.concatenate([[1.0 + d], np.cross(s, t)])
    return q / np.linalg.norm(q)


def raises_not_implemented(*args):
    raise NotImplementedError()


R80 = rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True)
CAM = np.rad2deg(my_camera_angles(R80))  # (33.13, 57.57, 33.13)
CLASSES = {"A": "rotation", "B": "reflection", "C": "not orthogonal", "D": "reflection", "E": "rotation",
           "F": "not orthogonal"}
HALF = np.eye(3) / 2 + rotlab.rz(120, degrees=True) / 2
Q, P = np.array([1.0, 2, 0, 1]), np.array([0.0, 1, 3, -1])


def flip_third(animate):
    return lambda times, keys, t: -np.asarray(animate(times, keys, t))


# --------------------------------------------------------------------------
# The catalogue: (id, answer, options) that must pass.
# --------------------------------------------------------------------------

GOOD = [
    ("lerp-leaves-so3", float(np.linalg.det(HALF)), {}),
    ("lerp-leaves-so3", 0.25, {}),
    ("lerp-leaves-so3", np.float64(0.25), {}),
    # a scalar as a numpy user types it: one-element arrays and lists, 0-d arrays, float32
    ("lerp-leaves-so3", np.array([0.25]), {}),
    ("lerp-leaves-so3", [0.25], {}),
    ("lerp-leaves-so3", np.array(0.25), {}),
    ("lerp-leaves-so3", np.float32(0.25), {}),
    ("lerp-leaves-so3", np.array([[0.25]]), {}),
    ("classify-matrices", CLASSES, {}),
    ("classify-matrices", ["Rotation", "reflection", "neither", "improper", "SO(3)", "not orthogonal"], {}),
    ("rx", my_rx, {}),
    ("ry", my_ry, {}),
    ("rz", my_rz, {}),
    ("composition-order", [[0, 0, 1], [1, 0, 0], [0, 1, 0]], {}),
    ("composition-order", rotlab.rz(90, degrees=True) @ rotlab.rx(90, degrees=True), {}),
    # euler-80: the camera angles, typed rounded, the other branch, 2 pi shifts, radians, classic sequences
    ("euler-80", CAM, {"seq": "yxz", "degrees": True}),
    ("euler-80", [33.1, 57.6, 33.1], {"seq": "yxz", "degrees": True}),
    ("euler-80", [33.13, 57.57, 33.13], {"seq": "yxz", "degrees": True}),   # two decimals
    ("euler-80", [33.1, 57.6, 33.1], {"seq": "yxz", "degrees": 1}),       # degrees=1 / np.True_ as a numpy user types
    ("euler-80", [33.1, 57.6, 33.1], {"seq": "yxz", "degrees": np.True_}),
    ("euler-80", np.deg2rad([33.13, 57.57, 33.13]), {"seq": "yxz", "degrees": 0}),
    ("euler-80", np.radians([33.1, 57.6, 33.1]), {"seq": "yxz"}),   # typed in degrees to one decimal, converted
    ("euler-80", [0.578, 1.005, 0.578], {"seq": "yxz"}),                  # radians typed to three decimals
    ("euler-80", [33.1 + 180, 180 - 57.6, 33.1 + 180], {"seq": "yxz", "degrees": True}),
    ("euler-80", [33.1 - 360, 57.6, 33.1 + 720], {"seq": "yxz", "degrees": True}),
    ("euler-80", np.deg2rad([33.13, 57.57, 33.13]), {"seq": "yxz"}),
    ("euler-80", np.deg2rad([33.13, 57.57, 33.13]), {"seq": "yxz", "degrees": False}),
    ("euler-80", [70.8, 63.3, -19.2], {"seq": "ZXZ", "degrees": True}),
    ("euler-80", [-19.2, 63.3, 70.8], {"seq": "zxz", "degrees": True}),
    ("euler-80", [70.8, 63.3, -19.2], {"seq": "ZXZ", "degrees": True, "classic": True}),   # the classic task's own
    ("euler-80", [-19.2, 63.3, 70.8], {"seq": "zxz", "degrees": 1, "classic": np.True_}),
    ("euler-80", [70.8 + 180, -63.3, -19.2 + 180], {"seq": "ZXZ", "degrees": True}),
    ("euler-80", rotlab.matrix_to_euler(R80, "XZY"), {"seq": "XZY"}),
    ("euler-80-other", [CAM[0] + 180, 180 - CAM[1], CAM[2] + 180], {}),
    ("euler-80-other", [-146.9, 122.4, -146.9], {"degrees": True}),
    ("euler-80-other", np.deg2rad([213.13, 122.43, 213.13]), {"degrees": False}),
    ("camera-angles", my_camera_angles, {}),
    ("camera-angles", lambda R: np.array(my_camera_angles(R)) + [2 * np.pi, 0, -2 * np.pi], {}),
    ("camera-angles", lambda R: _other_camera_branch(my_camera_angles(R)), {}),
    ("gimbal-lock", [40, 90, -10], {}),
    ("gimbal-lock", [40, 90, -10], {"degrees": True}),
    ("gimbal-lock", [-150, 90, 180], {}),
    ("gimbal-lock", [0, 90, 30], {}),
    ("gimbal-lock", np.deg2rad([100, 90, -70]), {"degrees": False}),
    ("complete-basis", my_complete_basis, {}),
    ("axis-rotation", my_axis_rotation, {}),
    ("axis-rotation", lambda r, a: rotlab.complete_basis(r).T @ rotlab.rx(a) @ rotlab.complete_basis(r), {}),  # allowed helpers
    ("axis-angle", my_axis_angle, {}),
    ("axis-angle", lambda R: (my_axis_angle(R)[0], np.array([my_axis_angle(R)[1]])), {}),  # a one-element array angle
    ("axis-angle", lambda R: (-my_axis_angle(R)[0], -my_axis_angle(R)[1]), {}),            # (-n, -a)
    ("axis-angle", lambda R: (my_axis_angle(R)[0], my_axis_angle(R)[1] + 2 * np.pi), {}),  # a + 2 pi
    ("axis-angle", lambda R: list(my_axis_angle(R)), {}),
    ("hamilton-product", my_hamilton, {}),
    ("non-commutative", my_hamilton(Q, P) - my_hamilton(P, Q), {}),
    ("non-commutative", [0, -6, 6, 12], {}),
    ("non-commutative", Quaternion(Q) * Quaternion(P) - Quaternion(P) * Quaternion(Q), {}),
    ("quaternion-inverse", my_inverse, {}),
    ("quaternion-inverse", lambda q: Quaternion(q).conj().array / Quaternion(q).norm() ** 2, {}),  # eq. 31 with rotlab's conj
    ("rotate-vector", my_rotate, {}),
    ("rotate-vector", lambda q, v: my_rotate(-np.asarray(q), v), {}),                        # -q is the same rotation
    ("rotate-vector", lambda q, v: (Quaternion(q) * Quaternion(0, *v) * Quaternion(q).conj()).vector, {}),  # eq. 37
    ("two-vectors", my_two_vectors, {}),
    ("two-vectors", lambda s, t: -my_two_vectors(s, t), {}),
    ("two-vectors", solution_rotation_between, {}),
    ("slerp", my_slerp, {}),
    ("slerp", lambda a, b, t: -my_slerp(a, b, t), {}),
    ("slerp", solution_slerp, {}),
    ("slerp", shoemake_guarded, {}),
    ("slerp-speed", speed_steps(my_slerp), {}),
    ("slerp-speed", [0.2094] * 10, {}),
    ("keyframes", keyframer(my_slerp), {}),
    ("keyframes", keyframer(rotlab.slerp), {}),   # the hint allows rotlab.slerp inside the animation
    ("keyframes", flip_third(keyframer(my_slerp)), {}),
]


def _other_camera_branch(hpr):
    h, p, r = hpr
    return (h + np.pi, np.pi - p, r + np.pi)


@pytest.mark.parametrize("exercise_id, answer, options", GOOD)
def test_good_answers_pass(exercise_id, answer, options):
    fb = check(exercise_id, answer, **options)
    assert fb.passed, repr(fb)
    assert fb.status == "correct" and bool(fb) is True


def test_every_exercise_has_good_and_wrong_cases():
    good = {c[0] for c in GOOD}
    wrong = {c[0] for c in WRONG}
    assert good == set(ex.EXERCISES) == wrong
    assert len(ex.EXERCISES) >= 12


# --------------------------------------------------------------------------
# Known-wrong answers: (id, answer, options, words the explanation must contain).
# --------------------------------------------------------------------------

def _deg_rx(a):
    return my_rx(np.deg2rad(a))


def _two_vectors_cross_normalized(s, t):
    """Axis s x t normalized: NaN for opposite (and equal) vectors."""
    axis = np.cross(s, t)
    angle = np.arccos(np.clip(s @ t, -1, 1))
    return np.r_[np.cos(angle / 2), np.sin(angle / 2) * axis / np.linalg.norm(axis)]


def _axis_angle_from_skew(R):
    """Axis from R - R^T: length 0 at 180 degrees."""
    angle = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    return np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * np.sin(angle)), angle


WRONG = [
    ("two-vectors", _two_vectors_cross_normalized, {}, "t = -s, so s x t = 0"),
    ("axis-angle", _axis_angle_from_skew, {}, "eigenvector for eigenvalue 1"),
    ("gimbal-lock", (40, np.pi / 2, -10), {"degrees": True}, "give the pitch in degrees too"),
    ("lerp-leaves-so3", 1.0, {}, "rotation would give"),
    ("lerp-leaves-so3", float(np.linalg.det(np.eye(3) / 2 + rotlab.rz(120) / 2)), {}, "radians, not 120 degrees"),
    ("lerp-leaves-so3", -0.25, {}, "sign is flipped"),
    ("lerp-leaves-so3", 0.5, {}, "does not follow the halfway rule"),
    ("lerp-leaves-so3", 0.3, {}, "0.3 is typed with one decimal, too coarse"),
    ("lerp-leaves-so3", 0.2, {}, "0.2 is typed with one decimal, too coarse"),   # as close as 0.3: told alike (review2)
    ("lerp-leaves-so3", np.float64(0.2501), {}, "more than rounding to 4 decimals explains"),
    ("lerp-leaves-so3", 2.0, {}, "det(R1 + R2)"),
    ("lerp-leaves-so3", np.array([0.25, 0.25]), {}, "single number, but it has 2 numbers"),
    ("lerp-leaves-so3", True, {}, "should be a number"),
    ("lerp-leaves-so3", np.array([True]), {}, "should be a number"),
    ("classify-matrices", {**CLASSES, "D": "rotation"}, {}, "D: you said 'rotation'; look at det D"),
    ("classify-matrices", {**CLASSES, "C": "rotation"}, {}, "C: you said 'rotation'; look at C^T C"),
    ("classify-matrices", {**CLASSES, "F": "rotation", "A": "reflection"}, {}, "A: you said 'reflection'"),
    ("rx", lambda a: my_rx(a).T, {}, "transpose"),
    ("rx", lambda a: my_rx(-a), {}, "transpose"),
    ("rx", _deg_rx, {}, "degrees"),
    ("rx", my_rz, {}, "about the z axis"),
    ("ry", lambda a: my_ry(a).T, {}, "transpose"),   # the classic sign slip of Ry
    ("ry", lambda a: np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [np.sin(a), 0, np.cos(a)]]), {}, "two sines in your matrix have the same sign"),
    ("ry", lambda a: np.array([[np.cos(a), 0, np.sin(a)], [0, 2, 0], [-np.sin(a), 0, np.cos(a)]]), {}, "not a rotation"),
    ("rz", lambda a: my_rx(a), {}, "about the x axis"),
    ("rz", lambda a: np.asarray(my_rz(a)).T, {}, "transpose"),
    ("composition-order", rotlab.rx(90, degrees=True) @ rotlab.rz(90, degrees=True), {}, "opposite order"),
    ("composition-order", (rotlab.rz(90, degrees=True) @ rotlab.rx(90, degrees=True)).T, {}, "transpose"),
    ("composition-order", rotlab.rz(90) @ rotlab.rx(90), {}, "radians"),
    ("composition-order", np.eye(3) * 2, {}, "not a rotation"),
    ("composition-order", [[0, 0, 1], [1, 0, 0], [0, 0.99, 0]], {}, "more than rounding to 2 decimals"),
    # issue 16: a ragged list is told its rows differ in length, not that it is "not all numbers"
    ("composition-order", [[0, 0, 1], [1, 0, 0], [0, 1]], {}, "Your answer should be a 3x3 matrix, but its rows differ in length (3, 3 and 2 numbers)."),
    ("euler-80", [[33.1, 57.6, 33.1], [1, 2]], {"seq": "yxz", "degrees": True}, "but their rows differ in length (3 and 2 numbers)"),
    ("euler-80", np.deg2rad(CAM), {"seq": "yxz", "degrees": True}, "Radians given where degrees were asked"),
    ("euler-80", CAM, {"seq": "yxz"}, "look like degrees"),
    # issue 16: about (1, 1, 1) one triple fits six sequences; the message names them all, the case-swapped first
    ("euler-80", CAM, {"seq": "YXZ", "degrees": True}, "They fit 'yxz' (extrinsic, fixed axes: are upper and lower case mixed up?"),
    ("euler-80", [70.8, 63.3, -19.2], {"seq": "zxz", "degrees": True}, "either intrinsic and extrinsic are mixed up, or the angles are in reverse order"),
    ("euler-80", [-19.2, 63.3, 70.8], {"seq": "ZXZ", "degrees": True}, "either intrinsic and extrinsic are mixed up"),
    ("euler-80", rotlab.matrix_to_euler(R80.T, "yxz", degrees=True), {"seq": "yxz", "degrees": True}, "inverse rotation"),
    ("euler-80", [80, 80, 80], {"seq": "yxz", "degrees": True}, "degrees away from the target"),
    ("euler-80", CAM + [3, 0, 0], {"seq": "yxz", "degrees": True}, "Close, but"),
    # issue 8: a one-degree slip in one angle, typed to one decimal, is not rounding
    ("euler-80", [33.1, 58.6, 33.1], {"seq": "yxz", "degrees": True}, "degrees away from the right one"),
    ("euler-80", [33.13, 57.67, 33.13], {"seq": "yxz", "degrees": True}, "more than rounding to 2 decimals"),
    ("euler-80", [33, 58, 33], {"seq": "yxz", "degrees": True}, "give at least one decimal in degrees"),
    ("euler-80", [0.58, 1.0, 0.58], {"seq": "yxz"}, "about three in radians"),
    ("euler-80", CAM, {"seq": "yxz", "degrees": 2}, "True or False"),
    ("euler-80", [70.8, 63.3, -19.2], {"seq": "xyz", "degrees": True},
     "they fit 'ZXZ' and 5 other sequences"),    # issue 28: six names were too many
    # issue 28: the classic task ("first and third axis the same") said "Correct" to 'XYZ'
    ("euler-80", rotlab.matrix_to_euler(R80, "XYZ", degrees=True), {"seq": "XYZ", "degrees": True, "classic": True},
     "'XYZ' is not a classic Euler sequence"),
    ("euler-80", [33.1, 57.6, -33.1], {"seq": "yxz", "degrees": True}, "Your roll r has the wrong sign"),
    ("euler-80", [70.8, 63.3, -19.2], {"seq": "yxz", "degrees": True}, "'ZXZ'"),   # issue 16: was told only 'zyz'
    ("euler-80", [62.0, 17.0, 62.0], {"seq": "yxz", "degrees": True},               # extrinsic xyz angles, issue 16
     "They fit 'YXZ' (intrinsic, rotating axes: are upper and lower case mixed up? Upper case is intrinsic, lower case "
     "extrinsic) and 5 other sequences"),
    # issue 16: degrees for radians (and the reverse) within what the typed rounding explains
    ("euler-80", np.radians([33.1, 57.6, 33.1]), {"seq": "yxz", "degrees": True}, "Radians given where degrees were asked"),
    ("euler-80", [0.58, 1.0, 0.58], {"seq": "yxz", "degrees": True}, "Radians given where degrees were asked"),
    ("euler-80", np.degrees([0.578, 1.005, 0.578]), {"seq": "yxz"}, "look like degrees"),
    ("euler-80", np.degrees([0.578, 1.005, 0.578]), {"seq": "yxz", "degrees": False}, "look like degrees"),
    ("euler-80-other", CAM, {}, "the triple of eqs. 8-10"),
    ("euler-80-other", [33.1, 180 - 57.6, 33.1], {}, "all three angles differ"),
    ("euler-80-other", [213.1, 123.4, 213.1], {}, "degrees away from the right one"),
    ("euler-80-other", [-146.9, 122.4, -146.9], {"degrees": "yes"}, "True or False"),
    ("euler-80-other", np.deg2rad([213.13, 122.43, 213.13]), {}, "Radians given where degrees were asked"),
    ("euler-80-other", [213.13, 122.43, 213.13], {"degrees": False}, "look like degrees"),
    ("euler-80-other", np.radians([213.1, 122.4, 213.1]), {}, "Radians given where degrees were asked"),   # issue 16
    ("euler-80-other", [3.72, 2.14, 3.72], {}, "Radians given where degrees were asked"),
    ("euler-80-other", np.degrees([3.7197, 2.1368, 3.7197]), {"degrees": False}, "look like degrees"),
    ("euler-80-other", [10, 20, 30], {}, "degrees away"),
    ("camera-angles", lambda R: np.rad2deg(my_camera_angles(R)), {}, "degrees"),
    ("camera-angles", lambda R: my_camera_angles(R)[::-1], {}, "(r, p, h)"),
    ("camera-angles", lambda R: my_camera_angles(R.T), {}, "transposed"),
    ("camera-angles", lambda R: (math.atan2(R[2, 0], R[2, 2]), math.asin(R[2, 1]), math.atan2(-R[0, 1], R[1, 1])), {}, "your h is wrong"),
    ("camera-angles", lambda R: (math.atan2(-R[2, 0], R[2, 2]), math.asin(R[2, 1]), math.atan2(R[1, 1], -R[0, 1])), {}, "your r is wrong"),
    ("camera-angles", lambda R: (R[3, 1], 0, 0), {}, "IndexError"),
    ("camera-angles", rotlab.camera_angles, {}, "rotlab's own camera_angles"),
    ("gimbal-lock", [30, 90, 0], {}, "the triple you were given"),
    ("gimbal-lock", [40, 90, 10], {}, "that is not the combination of h and r that decides the matrix"),
    ("gimbal-lock", [40, 80, 10], {}, "Keep the pitch at 90"),
    ("gimbal-lock", np.deg2rad([40, 90, -10]), {"degrees": True}, "Radians given where degrees were asked"),
    ("gimbal-lock", [60, 90, 10], {}, "different rotation"),
    ("gimbal-lock", [40, 90, -9], {}, "they differ by 1 degree."),           # a one-degree slip in r ("1 degrees" before review2)
    ("gimbal-lock", [40, 89, -10], {}, "Keep the pitch at 90"),
    ("complete-basis", lambda r: my_complete_basis(r).T, {}, "columns"),
    ("complete-basis", lambda r: my_complete_basis(r)[[0, 2, 1]], {}, "left-handed"),
    ("complete-basis", lambda r: my_complete_basis(r) * [[1], [2], [1]], {}, "normalize it (eq. 14)"),
    ("complete-basis", lambda r: np.array([r, r, r]), {}, "perpendicular"),
    ("complete-basis", lambda r: np.eye(3), {}, "first row"),
    ("axis-rotation", lambda r, a: my_axis_rotation(r, -a), {}, "transpose"),
    ("axis-rotation", lambda r, a: my_complete_basis(r) @ my_rx(a) @ my_complete_basis(r).T, {}, "M Rx(alpha) M^T"),
    ("axis-rotation", lambda r, a: my_axis_rotation(r, np.deg2rad(a)), {}, "degrees"),
    ("axis-rotation", lambda r, a: my_axis_rotation(r, 2 * a), {}, "wrong angle"),
    ("axis-rotation", lambda r, a: np.eye(3) + a * rotlab.cross_matrix(r), {}, "not a rotation"),
    ("axis-angle", lambda R: (my_axis_angle(R)[0], np.rad2deg(my_axis_angle(R)[1])), {}, "degrees"),
    ("axis-angle", lambda R: (-my_axis_angle(R)[0], my_axis_angle(R)[1]), {}, "inverse rotation"),
    ("axis-angle", lambda R: (2 * my_axis_angle(R)[0], my_axis_angle(R)[1]), {}, "unit vector"),
    ("axis-angle", lambda R: my_axis_angle(R)[0], {}, "pair (axis, angle)"),
    ("axis-angle", lambda R: my_axis_angle(R)[::-1], {}, "you returned (angle, axis)"),
    ("axis-angle", lambda R: (my_axis_angle(R)[1], list(my_axis_angle(R)[0])), {}, "you returned (angle, axis)"),
    ("axis-angle", lambda R: (my_axis_angle(R)[0], np.array([1.0, 2.0])), {}, "single number, but it has 2 numbers"),
    # the skew-part method breaks down at 180 degrees: reported on that input
    ("axis-angle", lambda R: (lambda v: (v / np.linalg.norm(v), math.acos((np.trace(R) - 1) / 2)))(
        np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])), {}, "180 degrees"),
    ("axis-angle", lambda R: (my_axis_angle(R)[0], math.acos(np.trace(R) / 2 - 0.4)), {}, "angle is not"),
    ("hamilton-product", lambda q, p: my_hamilton(p, q), {}, "p q instead of q p"),
    ("hamilton-product", lambda q, p: np.r_[my_hamilton(np.r_[q[3], q[:3]], np.r_[p[3], p[:3]])[1:],
                                            my_hamilton(np.r_[q[3], q[:3]], np.r_[p[3], p[:3]])[0]], {}, "(x, y, z, w)"),
    ("hamilton-product", lambda q, p: np.r_[q[0] * p[0] + np.dot(q[1:], p[1:]), my_hamilton(q, p)[1:]], {}, "scalar part"),
    ("hamilton-product", lambda q, p: np.asarray(q) * np.asarray(p), {}, "entry by entry (numpy's q * p)"),   # issue 16
    ("hamilton-product", lambda q, p: np.r_[q[0] * p[0], np.zeros(3)], {}, "expected (0, 0, 0, 1), got (0, 0, 0, 0)"),
    ("hamilton-product", lambda q, p: my_hamilton(q, p)[1:], {}, "4 numbers"),
    ("non-commutative", np.zeros(4), {}, "commute"),
    ("non-commutative", my_hamilton(P, Q) - my_hamilton(Q, P), {}, "p q - q p"),
    ("non-commutative", (my_hamilton(Q, P) - my_hamilton(P, Q)) / 2, {}, "half"),
    ("non-commutative", [0, -6, 6, 12.03], {}, "more than rounding to 2 decimals"),
    ("quaternion-inverse", conj, {}, "conjugate"),
    ("quaternion-inverse", lambda q: conj(q) / np.linalg.norm(q), {}, "you divided the conjugate by n(q)"),
    ("quaternion-inverse", lambda q: np.asarray(q) / np.dot(q, q), {}, "forgot to conjugate"),
    ("quaternion-inverse", lambda q: -np.asarray(q), {}, "same rotation"),
    ("rotate-vector", lambda q, v: my_rotate(conj(q), v), {}, "inverse"),
    ("rotate-vector", lambda q, v: my_hamilton(my_hamilton(q, np.r_[0, v]), conj(q)), {}, "vector part"),
    ("rotate-vector", lambda q, v: my_rotate(my_hamilton(q, q), v), {}, "twice the angle"),
    ("two-vectors", lambda s, t: (lambda q: q / np.linalg.norm(q))(np.r_[1 + np.dot(s, t), np.cross(s, t)]), {}, "antiparallel"),
    ("two-vectors", lambda s, t: my_two_vectors(t, s), {}, "t x s"),
    ("two-vectors", lambda s, t: np.r_[1 + np.dot(s, t), np.cross(s, t)], {}, "unit quaternion"),
    ("two-vectors", lambda s, t: np.r_[np.dot(s, t), np.cross(s, t)], {}, "twice as far"),
    ("two-vectors", lambda s, t: my_hamilton(my_two_vectors(s, t), my_two_vectors(s, t)), {}, "twice as far"),
    ("two-vectors", lambda s, t: np.r_[0, (s + t) / np.linalg.norm(s + t)] if np.linalg.norm(s + t) > 1e-9 else my_two_vectors(s, t), {}, "not the shortest"),
    ("two-vectors", lambda s, t: np.zeros(4), {}, "zero"),
    ("slerp", lambda a, b, t: my_slerp(a, b, t, shortest=False), {}, "long way round"),
    ("slerp", my_nlerp, {}, "nlerp"),
    ("slerp", lambda a, b, t: (1 - t) * np.asarray(a) + t * np.asarray(b), {}, "unit quaternion"),
    ("slerp", lambda a, b, t: my_slerp(b, a, t), {}, "from q2 to q1"),
    ("slerp", lambda a, b, t: my_hamilton(my_hamilton(conj(a), b), a), {}, "expected the rotation"),
    # issue 8: Shoemake's sin form with no guard gives NaN for equal, opposite and nearly equal keys
    ("slerp", shoemake_unguarded, {}, "sin(theta) = 0"),
    ("slerp", shoemake_unguarded, {}, "For q1 = q2 = 0.4 about z, t = 0.25"),
    ("slerp-speed", speed_steps(my_nlerp), {}, "nlerp"),
    ("slerp-speed", np.rad2deg(speed_steps(my_slerp)), {}, "Degrees given where radians were asked"),
    ("slerp-speed", np.degrees([0.2094] * 10), {}, "Degrees given where radians were asked"),   # issue 16: typed, then converted
    ("slerp-speed", speed_steps(my_slerp) / 2, {}, "half the rotation angles"),
    ("slerp-speed", [0.3] * 10, {}, "do not add up to the whole turn"),
    ("slerp-speed", list(range(10)), {}, "not all equal"),
    ("slerp-speed", [0.2095] * 10, {}, "more than rounding to 4 decimals"),
    ("slerp-speed", [0.2] * 10, {}, "give at least 2 decimals"),
    ("keyframes", keyframer(my_slerp, local=False), {}, "local parameter"),
    ("keyframes", keyframer(lambda a, b, u: my_slerp(a, b, u, shortest=False)), {}, "long way round"),
    ("keyframes", keyframer(my_nlerp), {}, "nlerp"),
    ("keyframes", lambda times, keys, t: keys[0], {}, "At t = 0.5"),
    ("keyframes", keyframer(lambda a, b, u: (1 - u) * a + u * b), {}, "unit quaternion"),
    ("keyframes", lambda times, keys, t: rotlab.QuaternionSpline(times, keys)(t), {}, "rotlab.QuaternionSpline"),
]


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # some wrong answers divide by zero on purpose
@pytest.mark.parametrize("exercise_id, answer, options, words", WRONG)
def test_wrong_answers_are_rejected_and_explained(exercise_id, answer, options, words):
    fb = check(exercise_id, answer, **options)
    assert not fb.passed, repr(fb)
    assert fb.status in ("wrong", "invalid"), repr(fb)
    assert words in fb.message, repr(fb)


@pytest.mark.parametrize("seq", [s for s in rotlab.CLASSIC_SEQUENCES + rotlab.TAIT_BRYAN_SEQUENCES]
                         + [s.upper() for s in rotlab.CLASSIC_SEQUENCES + rotlab.TAIT_BRYAN_SEQUENCES])
def test_euler_80_accepts_every_sequence_both_branches_and_units(seq):
    a, b, c = rotlab.matrix_to_euler(R80, seq)
    proper = seq[0].lower() == seq[2].lower()
    other = (a + np.pi, -b if proper else np.pi - b, c + np.pi)
    for angles in ((a, b, c), other, (a - 2 * np.pi, b + 2 * np.pi, c)):
        assert check("euler-80", angles, seq=seq).passed
        assert check("euler-80", np.round(np.rad2deg(angles), 1), seq=seq, degrees=True).passed
        assert not check("euler-80", np.rad2deg(angles), seq=seq).passed


def test_complex_answers_get_a_friendly_message():
    fb = check("axis-angle", lambda R: (np.linalg.eig(R)[1][:, 0], 1.0))
    assert fb.status in ("invalid", "wrong") and "complex" in fb.message or "axis" in fb.message, repr(fb)
    real_complex = lambda R: (my_axis_angle(R)[0] + 0j, my_axis_angle(R)[1])  # noqa: E731
    assert check("axis-angle", real_complex).passed


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_functions_report_the_first_failing_input():
    def rx_wrong_for_negative(a):
        return my_rx(a) if a > 0 else my_rx(a).T

    fb = check("rx", rx_wrong_for_negative)
    assert fb.message.startswith("For angle = -1.2:"), repr(fb)
    fb = check("two-vectors", lambda s, t: (lambda q: q / np.linalg.norm(q))(np.r_[1 + np.dot(s, t), np.cross(s, t)]))
    assert fb.message.startswith("For the antiparallel s = (0, 0, 1), t = (0, 0, -1):"), repr(fb)


# --------------------------------------------------------------------------
# Not attempted, wrong types, strict mode, rendering, hints.
# --------------------------------------------------------------------------

OPTIONS = {"euler-80": {"seq": "yxz", "degrees": True}}


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
def test_placeholders_are_not_attempted(exercise_id):
    opts = OPTIONS.get(exercise_id, {})
    fb = check(exercise_id, ..., **opts)
    assert fb.status == "not attempted" and not fb.passed, repr(fb)
    if ex.EXERCISES[exercise_id].kind == "function":
        fb = check(exercise_id, raises_not_implemented)
        assert fb.status == "not attempted", repr(fb)
        assert "NotImplementedError" in fb.message


def test_partly_blank_classification_is_not_attempted():
    fb = check("classify-matrices", {**CLASSES, "C": ..., "E": ...})
    assert fb.status == "not attempted" and "C, E" in fb.message


def test_not_attempted_without_options():
    assert check("euler-80", ...).status == "not attempted"
    assert check("euler-80").status == "not attempted"


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
@pytest.mark.parametrize("bad", ["hello", None, 3, [1, 2], {"a": 1}, object(), np.zeros((5, 5)), [[1, 2], [3]]])
def test_wrong_types_get_a_friendly_message(exercise_id, bad):
    fb = check(exercise_id, bad, **OPTIONS.get(exercise_id, {}))
    assert not fb.passed
    assert fb.status in ("invalid", "wrong"), repr(fb)
    assert "checker could not" not in fb.message, repr(fb)
    assert "Traceback" not in repr(fb)


@pytest.mark.parametrize("exercise_id", [e for e in ex.EXERCISES if ex.EXERCISES[e].kind == "function"])
@pytest.mark.parametrize("result", ["text", None, [1, 2], np.full(3, np.nan), np.zeros((3, 4)), object()])
def test_functions_returning_wrong_types(exercise_id, result):
    fb = check(exercise_id, lambda *args: result)
    assert fb.status in ("invalid", "wrong"), repr(fb)
    assert fb.message.startswith("For ") or fb.message.startswith("At "), repr(fb)
    assert "checker could not" not in fb.message, repr(fb)


def test_function_that_raises_is_wrong_not_a_traceback():
    fb = check("rx", lambda a: 1 / 0)
    assert fb.status == "wrong"
    assert "ZeroDivisionError" in fb.message


def test_value_exercise_given_a_function():
    fb = check("euler-80", lambda: [1, 2, 3], seq="yxz", degrees=True)
    assert fb.status == "invalid" and "call it" in fb.message


def test_bad_options_are_friendly():
    assert "mixed-case" in check("euler-80", CAM, seq="yXz", degrees=True).message
    assert "sequence" in check("euler-80", CAM, degrees=True).message
    assert "True or False" in check("euler-80", CAM, seq="yxz", degrees="yes").message
    fb = check("rx", rotlab.rx, seq="xyz")
    assert fb.status == "invalid" and "does not take" in fb.message
    fb = check("no-such-exercise", 1)
    assert fb.status == "invalid" and "euler-80" in fb.message


def test_strict_mode_raises_on_failure_only(monkeypatch):
    monkeypatch.setenv(ex.STRICT_ENV, "1")
    assert ex.strict_mode()
    assert check("rx", my_rx).passed
    with pytest.raises(ex.ExerciseCheckFailed, match="transpose"):
        check("rx", lambda a: my_rx(a).T)
    with pytest.raises(ex.ExerciseCheckFailed, match="rotlab's own rx"):
        check("rx", rotlab.rx)
    with pytest.raises(ex.ExerciseCheckFailed, match="not attempted"):
        check("euler-80", ..., seq="yxz", degrees=True)
    with pytest.raises(AssertionError):
        check("euler-80", "abc", seq="yxz", degrees=True)
    monkeypatch.setenv(ex.STRICT_ENV, "0")
    assert not ex.strict_mode()
    assert not check("rx", lambda a: my_rx(a).T).passed


def test_feedback_renders_deterministically():
    fb = check("rx", lambda a: my_rx(a).T)
    text = repr(fb)
    assert text == str(fb) == repr(check("rx", lambda a: my_rx(a).T))
    assert text.startswith("rx: not quite. For angle = 0.3:")
    assert "0x" not in text and "<" not in text
    page = fb._repr_html_()
    assert "Not quite" in page and "transpose" in page and "<div" in page
    ok = check("rz", my_rz)
    assert repr(ok) == "rz: correct. Your Rz matches eq. 5 for every angle tried."
    assert fb.message in str(fb) and isinstance(fb.message, str) and fb.passed is False


def test_hints_are_graduated():
    ex._hint_level.pop("slerp", None)
    total = len(ex.EXERCISES["slerp"].hints)
    shown = [hint("slerp") for _ in range(total + 1)]
    first, second, third, again = shown[0], shown[1], shown[total - 1], shown[total]
    assert [h.level for h in shown] == list(range(1, total + 1)) + [total]
    assert len({h.text for h in shown[:total]}) == total
    assert "last hint" in repr(third) and f"1 of {total}" in repr(first)
    assert hint("slerp", 2).text == second.text
    assert "Level must be" in hint("slerp", 9).text
    assert "There is no exercise" in hint("nope").text
    for e in ex.EXERCISES.values():
        assert len(e.hints) >= 2, e.id
        assert "<div" in hint(e.id, 1)._repr_html_()


def test_catalogue_lists_notebooks():
    notebooks = {e.notebook for e in ex.EXERCISES.values()}
    assert notebooks == {"01_keyframing", "02_rotation_groups", "03_basic_rotations", "04_euler_angles",
                         "05_arbitrary_axis", "06_quaternions", "07_slerp"}
    assert ex.exercise_ids("04_euler_angles") == ["euler-80", "euler-80-other", "camera-angles", "gimbal-lock"]


def test_classify_matrices_match_the_notebook_definitions():
    for name, truth in CLASSES.items():
        A = np.array(ex.CLASSIFY_MATRICES[name], float)
        orth = np.allclose(A.T @ A, np.eye(3))
        assert truth == ("not orthogonal" if not orth else "rotation" if np.linalg.det(A) > 0 else "reflection")
