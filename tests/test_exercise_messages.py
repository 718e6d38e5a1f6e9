"""What the checks say must be true, said once, and give nothing away.

* Every diagnostic sentence that states a number states a true one: each test
  below triggers one diagnosis, parses the numbers out of the message and
  recomputes them from the inputs (issue 8, lerp-leaves-so3 said det(R1 + R2)
  gives 1; it gives 2).
* When the learner's function raises, the input it raised on is named exactly
  once (issue 8: "For R = E(...): for R = E(...): your function raised ...").
* A correct answer's feedback does not print another exercise's answer
  (issue 8: euler-80 printed the other Euler branch, the next exercise's answer).
"""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest

import rotlab
from rotlab import Quaternion
from rotlab import exercises as ex
from rotlab.exercises import check

from _support import ROOT

from test_exercises import (CAM, GOOD, R80, keyframer, my_complete_basis, my_hamilton, my_rx, my_slerp,
                            shoemake_unguarded)

NUMBER = r"-?\d+(?:\.\d+)?(?:e-?\d+)?"


@pytest.fixture(autouse=True)
def _lenient(monkeypatch):
    monkeypatch.delenv(ex.STRICT_ENV, raising=False)


def numbers(text):
    return [float(x) for x in re.findall(NUMBER, text)]


def after(message, words):
    """The numbers in ``message`` right after ``words`` (a tuple in parentheses or one number)."""
    i = message.index(words) + len(words)
    rest = message[i:].lstrip()
    if rest.startswith("("):
        return np.array(numbers(rest[:rest.index(")") + 1]))
    return float(re.match(NUMBER, rest).group(0))


def rot_deg(A, B):
    c = (np.trace(np.asarray(A).T @ np.asarray(B)) - 1) / 2
    return math.degrees(math.acos(min(1.0, max(-1.0, c))))


def close_to(stated, true, digits):
    """A number printed with ``digits`` decimals is the true one, rounded."""
    return np.allclose(stated, true, rtol=0, atol=0.5 * 10.0 ** -digits + 1e-12)


# --------------------------------------------------------------------------
# Numbers in messages are true.
# --------------------------------------------------------------------------

DET_M = float(np.linalg.det((np.eye(3) + rotlab.rz(120, degrees=True)) / 2))


def test_lerp_correct_states_the_determinant_and_the_factors():
    fb = check("lerp-leaves-so3", DET_M)
    assert fb.passed
    assert close_to(after(fb.message, "det M ="), DET_M, 4)
    assert close_to(after(fb.message, "by the factor"), DET_M, 4)
    assert close_to(after(fb.message, "lengths there by"), math.sqrt(DET_M), 4)
    # the xy block of M scales lengths by cos(phi/2), areas by its square: the claim itself is true
    block = ((np.eye(3) + rotlab.rz(120, degrees=True)) / 2)[:2, :2]
    assert np.allclose(np.linalg.svd(block)[1], math.sqrt(DET_M))


def test_lerp_one_does_not_claim_det_of_the_sum_is_one():
    fb = check("lerp-leaves-so3", 1.0)
    assert not fb.passed and "rotation would give" in fb.message
    assert "det(R1 + R2)" not in fb.message  # it is 2, not 1 (the old message said 1)


def test_lerp_det_of_the_sum_is_stated_truly():
    R1, R2 = np.eye(3), rotlab.rz(120, degrees=True)
    summed = float(np.linalg.det(R1 + R2))
    fb = check("lerp-leaves-so3", summed)
    assert "det(R1 + R2)" in fb.message
    assert close_to(numbers(fb.message)[0], summed, 4) and close_to(summed, 2.0, 9)
    # ... and it does not hand over the answer: no det(R1 + R2) / 2^3 (that is 2 / 8 = det M)
    assert "2^3" not in fb.message and "/ 8" not in fb.message and not any(close_to(x, DET_M, 4) for x in numbers(fb.message))
    assert "determinant of M itself" in fb.message


def test_lerp_one_half_does_not_hand_over_the_answer():
    # 0.5 is the square root of det M, and also what a learner guesses for "the halfway matrix": the old
    # "That is the square root of det M" gave 0.25 away (review2)
    fb = check("lerp-leaves-so3", math.sqrt(DET_M))
    assert not fb.passed and "square root" not in fb.message and "halfway rule" in fb.message, fb.message
    assert not any(close_to(x, DET_M, 4) for x in numbers(fb.message)), fb.message
    A = np.eye(3) + rotlab.rz(120, degrees=True)  # what it states is true: halving divides det by 8
    assert np.isclose(np.linalg.det(0.5 * A), np.linalg.det(A) / 8) and "divides its determinant by 8" in fb.message


def test_lerp_near_miss_states_the_rounding_but_not_the_distance():
    fb = check("lerp-leaves-so3", 0.2501)
    assert close_to(after(fb.message, "(at most"), 0.00005, 6)
    assert abs(0.2501 - DET_M) > 0.00005
    # "0.0001 away" would leave two candidates, 0.2500 and 0.2502, one of them the answer
    assert not any(close_to(x, abs(0.2501 - DET_M), 6) for x in numbers(fb.message)), fb.message
    assert not any(close_to(x, DET_M, 4) for x in numbers(fb.message)), fb.message


def test_too_few_decimals_near_miss_asks_for_decimals_without_the_distance():
    fb = check("lerp-leaves-so3", 0.3)
    assert not fb.passed and "give at least 2 decimals" in fb.message, fb.message
    assert sorted(set(numbers(fb.message))) == [0.3, 2.0], fb.message


def test_classify_names_the_property_that_tells_each_wrong_one():
    # issue 28: it stated the determinant ("det B = -1"), which left one word to pick; now it names what to
    # look at, and that property is the one that differs between the learner's word and the truth
    fb = check("classify-matrices", {"A": "rotation", "B": "rotation", "C": "not orthogonal", "D": "rotation",
                                     "E": "reflection", "F": "not orthogonal"})
    assert "det B =" not in fb.message and "det E =" not in fb.message
    for name in "BDE":   # rotation vs reflection: both orthogonal, the determinant's sign differs
        A = np.array(ex.CLASSIFY_MATRICES[name], float)
        assert np.allclose(A.T @ A, np.eye(3)) and f"{name}: you said" in fb.message and f"look at det {name}" in fb.message


def test_basic_rotation_states_the_true_rotation_distance():
    fb = check("rx", lambda a: my_rx(2 * a))
    assert fb.message.startswith("For angle = 0.3:")
    assert close_to(after(fb.message, "differ by a rotation of"), rot_deg(my_rx(0.6), rotlab.rx(0.3)), 1)


def test_matrix_defect_states_true_det_and_orthogonality_error():
    bad = lambda a: np.array([[np.cos(a), 0, np.sin(a)], [0, 2, 0], [-np.sin(a), 0, np.cos(a)]])  # noqa: E731
    fb = check("ry", bad)
    M = bad(0.3)
    assert close_to(after(fb.message, "det ="), np.linalg.det(M), 3)
    assert close_to(after(fb.message, "max|R^T R - I| ="), np.max(np.abs(M.T @ M - np.eye(3))), 3)


@pytest.mark.parametrize("angles, options", [
    ([33.1, 58.6, 33.1], {"seq": "yxz", "degrees": True}),
    ([33, 58, 33], {"seq": "yxz", "degrees": True}),
    ([33.13, 57.67, 33.13], {"seq": "yxz", "degrees": True}),
    (np.array(CAM) + [3, 0, 0], {"seq": "yxz", "degrees": True}),
    ([0.58, 1.0, 0.58], {"seq": "yxz"}),
    ([70.8, 64.3, -19.2], {"seq": "ZXZ", "degrees": True}),
])
def test_euler_80_near_miss_states_the_true_rotation_distance(angles, options):
    fb = check("euler-80", angles, **options)
    assert not fb.passed and "Close, but" in fb.message
    got = rotlab.euler_to_matrix(angles, options["seq"], degrees=options.get("degrees", False))
    assert close_to(after(fb.message, "give is"), rot_deg(got, R80), 2)
    half = sum(0.5 * 10.0 ** -ex.tolerances.decimals(a) for a in angles)  # per angle: its own last decimal
    bound = half if options.get("degrees") else math.degrees(half)
    mixed = len({ex.tolerances.decimals(a) for a in angles}) > 1
    if bound > ex.TYPED_DEGREES + 1e-9 and mixed:  # 1.0 among 0.58s: no bound from a "whole number" 1.0 (review2)
        assert "by up to" not in fb.message and "give every angle with at least one decimal" in fb.message
    elif bound > ex.TYPED_DEGREES + 1e-9:  # typed too coarsely: the message says so, and by how much
        assert close_to(after(fb.message, "by up to"), bound, 2) and "give at least one decimal" in fb.message
    else:                                # typed finely enough: the slip is more than rounding
        assert "by up to" not in fb.message and "check each angle" in fb.message
    stated_tol = after(fb.message, "allows (") if "allows (" in fb.message else after(fb.message, "(at most")
    assert close_to(stated_tol, min(max(bound, ex.tolerances.TYPED_FLOOR_DEGREES), ex.TYPED_DEGREES), 2)


def test_euler_80_far_off_states_the_true_distance():
    fb = check("euler-80", [80, 80, 80], seq="yxz", degrees=True)
    assert close_to(after(fb.message, "rotation that is"),
                    rot_deg(rotlab.euler_to_matrix([80, 80, 80], "yxz", degrees=True), R80), 1)


@pytest.mark.parametrize("angles", [[10, 20, 30], [213.1, 123.4, 213.1]])
def test_euler_80_other_states_the_true_distance(angles):
    fb = check("euler-80-other", angles)
    words = "give is" if "Close" in fb.message else "angles is"
    assert close_to(after(fb.message, words), rot_deg(rotlab.camera_matrix(*angles, degrees=True), R80),
                    2 if "Close" in fb.message else 1)


def test_gimbal_states_the_pitch_and_the_distance():
    fb = check("gimbal-lock", [40, 80, 10])
    assert close_to(after(fb.message, "yours is"), 80, 2)
    for angles in ([60, 90, 10], [40, 90, -9]):
        fb = check("gimbal-lock", angles)
        target = rotlab.camera_matrix(30, 90, 0, degrees=True)
        assert close_to(after(fb.message, "differ by"), rot_deg(rotlab.camera_matrix(*angles, degrees=True), target), 2)
        assert np.allclose(numbers(fb.message)[:3], angles)  # E(h, p, r) names the learner's own angles


def test_complete_basis_states_true_lengths():
    fb = check("complete-basis", lambda r: my_complete_basis(r) * [[1], [2], [1]])
    r = np.array([1.0, 2, 3]) / np.linalg.norm([1.0, 2, 3])
    assert close_to(after(fb.message, "s has length"), 2 * np.linalg.norm(my_complete_basis(r)[1]), 4)


def test_axis_angle_states_the_true_axis_length():
    fb = check("axis-angle", lambda R: (3 * np.array([1.0, 2, 2]) / 3, 0.9))
    assert close_to(after(fb.message, "axis has length"), 3.0, 4)


def test_hamilton_states_expected_and_got():
    wrong = lambda q, p: np.asarray(q) + np.asarray(p) + [1, 0, 0, 0]  # noqa: E731
    fb = check("hamilton-product", wrong)
    q, p = np.array([0.0, 1, 0, 0]), np.array([0.0, 0, 1, 0])
    assert np.allclose(after(fb.message, "expected"), my_hamilton(q, p))
    assert np.allclose(after(fb.message, "got"), wrong(q, p))


def test_commutator_states_the_true_difference():
    q, p = np.array(ex.COMMUTATOR_Q), np.array(ex.COMMUTATOR_P)
    diff = my_hamilton(q, p) - my_hamilton(p, q)
    fb = check("non-commutative", diff)
    assert np.allclose(after(fb.message, "(0, 2 qv x pv) ="), diff)
    assert np.allclose(diff, np.r_[0, 2 * np.cross(q[1:], p[1:])])
    fb = check("non-commutative", [1, 2, 3, 4])
    assert np.allclose(after(fb.message, "Your"), [1, 2, 3, 4]) and "is not q p - p q" in fb.message


def test_inverse_states_the_true_norm_and_product():
    fb = check("quaternion-inverse", lambda q: np.asarray(q) * [1, -1, -1, -1])
    assert close_to(after(fb.message, "n(q)^2 ="), 30.0, 4)
    fb = check("quaternion-inverse", lambda q: 2 * np.asarray(q))
    q = np.array([1.0, 2, 3, 4])
    assert np.allclose(after(fb.message, "your inverse is"), my_hamilton(q, 2 * q))


def test_rotate_states_expected_and_got():
    fb = check("rotate-vector", lambda q, v: np.asarray(v) * 2.0)
    assert np.allclose(after(fb.message, "expected"), [0, 1, 0], atol=1e-4)
    assert np.allclose(after(fb.message, "got"), [2, 0, 0])


def test_two_vectors_states_true_angles_and_images():
    long_way = lambda s, t: np.r_[0, (s + t) / np.linalg.norm(s + t)] if np.linalg.norm(s + t) > 1e-9 else None  # noqa: E731
    fb = check("two-vectors", long_way)
    s, t = np.array([1.0, 0, 0]), np.array([0.0, 1, 0])
    q = long_way(s, t)
    assert close_to(after(fb.message, "it turns by"), math.degrees(2 * math.atan2(np.linalg.norm(q[1:]), abs(q[0]))), 1)
    assert close_to(after(fb.message, "angle between s and t is"), math.degrees(math.acos(s @ t)), 1)
    off = lambda s, t: Quaternion.from_axis_angle([0, 0, 1], 1.0).array  # noqa: E731  (x to (cos 1, sin 1, 0))
    fb = check("two-vectors", off)
    assert np.allclose(after(fb.message, "turns s to"), Quaternion(off(s, t)).rotate(s), atol=5e-4)
    fb = check("two-vectors", lambda s, t: np.zeros(4))
    assert "s x t = 0" not in fb.message  # true only for antiparallel inputs; the first case is s = x, t = y


def test_slerp_states_expected_and_got():
    wrong = lambda a, b, t: np.array([1.0, 0, 0, 0])  # noqa: E731
    fb = check("slerp", wrong)
    assert fb.message.startswith("For q1 = 0.4 about z, q2 = 1.9 about (1, 1, 0), t = 0.0:")
    q1 = Quaternion.from_axis_angle([0, 0, 1], 0.4).canonical().array
    assert np.allclose(after(fb.message, "expected the rotation"), q1, atol=5e-5)
    assert np.allclose(after(fb.message, "got"), [1, 0, 0, 0])


def test_slerp_speed_states_true_steps():
    step = 2 * math.asin(math.sin(math.radians(120) / 20))  # = 12 degrees of rotation
    fb = check("slerp-speed", [0.2094] * 10)
    assert close_to(after(fb.message, "All ten steps are"), math.radians(12), 4)
    assert close_to(after(fb.message, "rad ="), 12.0, 2) and close_to(math.degrees(step), 12, 9)
    fb = check("slerp-speed", [0.3] * 10)
    assert "do not add up to the whole turn" in fb.message and 10 * 0.3 != math.radians(ex.SPEED_Q2_DEGREES)
    assert not any(close_to(x, 12, 2) or close_to(x, math.radians(12), 4) for x in numbers(fb.message)), fb.message
    fb = check("slerp-speed", [0.2095] * 10)
    assert close_to(after(fb.message, "(at most"), 0.00005, 6) and abs(0.2095 - math.radians(12)) > 0.00005
    assert not any(close_to(x, abs(0.2095 - math.radians(12)), 6) for x in numbers(fb.message)), fb.message


def test_keyframes_states_expected_and_got():
    keys = ex.keyframe_keys()
    half_z = np.array([0.0, 0, 0, 1])  # no key, and nothing a known slip gives
    fb = check("keyframes", lambda times, keys, t: half_z if t > 0 else keys[0])
    assert fb.message.startswith("At t = 0.5:")
    expected = rotlab.slerp(keys[0], keys[1], 0.5)
    assert np.allclose(after(fb.message, "expected the rotation"), Quaternion(expected).canonical().array, atol=5e-5)
    assert np.allclose(after(fb.message, "got"), half_z, atol=5e-5)
    good = keyframer(my_slerp)
    fb = check("keyframes", lambda times, keys, t: good(times, keys, t) if t != 1.0 else keys[3])
    assert fb.message.startswith("At t = 1.0:") and "must be at key 1" in fb.message


# --------------------------------------------------------------------------
# The input a learner's function raised on is named exactly once.
# --------------------------------------------------------------------------

FUNCTION_EXERCISES = [e for e in ex.EXERCISES if ex.EXERCISES[e].kind == "function"]


def _raises_index_error(*args):
    return [][1]


def _raises_on_second_call():
    calls = []

    def func(*args):
        calls.append(1)
        if len(calls) == 2:
            raise ValueError("boom")
        return None

    return func


@pytest.mark.parametrize("exercise_id", FUNCTION_EXERCISES)
def test_a_raising_function_names_its_input_once(exercise_id):
    fb = check(exercise_id, _raises_index_error)
    assert fb.status == "wrong" and not fb.passed, repr(fb)
    head, sep, rest = fb.message.partition(": your function raised IndexError")
    assert sep, repr(fb)
    assert head.startswith(("For ", "At ")) and ":" not in head, repr(fb)
    assert fb.message.lower().count(head.lower()) == 1, repr(fb)
    assert fb.message.count("your function raised") == 1, repr(fb)


def test_every_function_exercise_is_covered():
    """The records (``kind`` beside each checker) against the solution notebooks: an exercise whose check cell
    is handed a function that its notebook defines (``def rot_x(``) is a function exercise, and no other."""
    checked, handed_functions = set(), set()
    for name in sorted({e.notebook for e in ex.EXERCISES.values()}):
        nb = json.loads((ROOT / "solutions" / f"{name}_solutions.ipynb").read_text(encoding="utf-8"))
        code = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
        for exercise_id, answer in re.findall(r'^feedback = check\("([\w-]+)", (\w+)', code, re.M):
            checked.add(exercise_id)
            if re.search(rf"^def {answer}\(", code, re.M):
                handed_functions.add(exercise_id)
    assert checked == set(ex.EXERCISES)  # every check cell read, so the test below can fail
    assert set(FUNCTION_EXERCISES) == handed_functions, sorted(set(FUNCTION_EXERCISES) ^ handed_functions)


# --------------------------------------------------------------------------
# No spoilers: a correct answer's feedback (and any hint) shows no other exercise's answer.
# --------------------------------------------------------------------------

#: Text that is (part of) an exercise's answer.
ANSWERS = {
    "lerp-leaves-so3": ["0.25", "quarter"],
    "classify-matrices": ["B: reflection", "D: reflection", '"B": "reflection"', '"D": "reflection"'],
    "rx": ["[0, np.cos(a), -np.sin(a)]"],
    "ry": ["[-np.sin(a), 0, np.cos(a)]"],
    "rz": ["[np.sin(a), np.cos(a), 0]"],
    "composition-order": ["rotlab.rz(90, degrees=True) @ rotlab.rx(90, degrees=True)", "[[0, 0, 1], [1, 0, 0], [0, 1, 0]]"],
    "euler-80": ["33.1", "57.6", "57.57", "70.8", "70.9", "63.3", "19.2"],
    "euler-80-other": ["213.1", "146.9", "122.4", "h + 180, 180 - p, r + 180"],
    "camera-angles": ["atan2(-R31, R33), p = arcsin(R32), r = atan2(-R12, R22)"],
    "gimbal-lock": ["Rz(h + r) Rx(90)", "40, 90, -10"],
    "complete-basis": ["np.array([r, s, t])"],
    "axis-rotation": ["M.T @ rotlab.rx(alpha) @ M", "M^T Rx(alpha) M"],
    "axis-angle": ["eigenvector of R for the eigenvalue 1"],
    "hamilton-product": ["qv x pv + ps qv + qs pv", "np.cross(qv, pv) + ps * qv + qs * pv"],
    "non-commutative": ["-6, 6, 12"],
    "quaternion-inverse": ["q* / n(q)^2"],
    "rotate-vector": ["q (0, v) q*"],
    "two-vectors": ["(1 + s . t, s x t)"],
    "slerp": ["atan2(|r_v|, r_s)"],
    "slerp-speed": ["0.2094", "12 degrees"],
    "keyframes": ["slerp(keys[i], keys[i + 1], u)"],
}


def _others(exercise_id):
    return [(other, words) for other, ws in ANSWERS.items() if other != exercise_id for words in ws]


@pytest.mark.parametrize("exercise_id, answer, options", GOOD)
def test_correct_feedback_gives_no_other_exercise_s_answer(exercise_id, answer, options):
    fb = check(exercise_id, answer, **options)
    assert fb.passed, repr(fb)
    leaks = [(other, words) for other, words in _others(exercise_id) if words in fb.message]
    assert not leaks, (repr(fb), leaks)


def test_euler_80_feedback_does_not_print_the_other_branch():
    for angles in ([33.1, 57.6, 33.1], CAM, [-146.9, 122.4, -146.9]):
        fb = check("euler-80", angles, seq="yxz", degrees=True)
        assert fb.passed
        assert not [x for x in numbers(fb.message) if abs(x) > 100 or 30 < abs(x) < 80], repr(fb)
        assert "other solution" not in fb.message


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
def test_hints_give_no_other_exercise_s_answer_and_the_first_not_its_own(exercise_id):
    hints = ex.EXERCISES[exercise_id].hints
    for level, text in enumerate(hints, 1):
        leaks = [(other, words) for other, words in _others(exercise_id) if words in text]
        assert not leaks, (exercise_id, level, leaks)
    own = [w for w in ANSWERS.get(exercise_id, []) if w in hints[0]]
    assert not own, (exercise_id, "hint 1 gives the answer", own)


def test_camera_angles_first_hint_points_the_way_only():
    first = ex.EXERCISES["camera-angles"].hints[0]
    assert "atan2" not in first and "arcsin" not in first
    # issue 16: the last hint was the solution, h = atan2(-R31, R33), ...; the solution is solution()'s
    assert not any("atan2(-R31, R33)" in h for h in ex.EXERCISES["camera-angles"].hints)


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # the unguarded formula divides 0 by 0 on purpose
def test_shoemake_message_names_the_case():
    fb = check("slerp", shoemake_unguarded)
    assert fb.message.startswith("For q1 = q2 = 0.4 about z, t = 0.25:"), repr(fb)
    assert "sin(theta) = 0" in fb.message and "guard" in fb.message


# --------------------------------------------------------------------------
# The inputs a message names are the inputs used.
# --------------------------------------------------------------------------

def test_unit_norm_diagnosis_states_the_true_norm():
    fb = check("two-vectors", lambda s, t: np.r_[1 + np.dot(s, t), np.cross(s, t)])
    assert close_to(after(fb.message, "its norm is"), math.sqrt(2), 4)


def test_left_handed_basis_really_has_det_minus_one():
    wrong = lambda r: my_complete_basis(r)[[0, 2, 1]]  # noqa: E731
    fb = check("complete-basis", wrong)
    assert "det M = -1" in fb.message
    assert math.isclose(np.linalg.det(wrong(np.array([1.0, 2, 3]) / math.sqrt(14))), -1)


def test_gimbal_h_minus_r_diagnosis_is_true():
    fb = check("gimbal-lock", [40, 90, 10])
    assert "h - r = 30" in fb.message and 40 - 10 == 30


def test_the_180_degree_case_is_the_matrix_it_names():
    from rotlab.exercises.nb05_arbitrary_axis import _AXIS_ANGLE_CASES, _axis_angle_matrix

    (axis, alpha), where = _AXIS_ANGLE_CASES[-1]
    named = np.array(numbers(where)[:9]).reshape(3, 3)
    assert np.allclose(_axis_angle_matrix(axis, alpha), named, rtol=0, atol=1e-15)
    assert np.allclose(rotlab.axis_angle_to_matrix([1, 1, 0], 180, degrees=True), named)
    for (axis, alpha), where in _AXIS_ANGLE_CASES[:-1]:
        assert close_to(numbers(where)[0], alpha, 9)


def test_the_nearly_equal_slerp_keys_are_what_the_message_says():
    from rotlab.exercises.nb07_slerp import _slerp_cases

    near = [(a, b) for (a, b, t), where, kind in _slerp_cases() if kind == "nearly equal"]
    a, b = near[0]
    assert math.isclose(np.linalg.norm(a - b), 1e-9, rel_tol=1e-3)            # |q1 - q2| = 1e-9
    assert np.arccos(np.clip(a @ b, -1, 1)) == 0.0                              # and arccos rounds theta to 0
    same = [(a, b) for (a, b, t), where, kind in _slerp_cases() if kind == "the same"][0]
    assert np.array_equal(*same)
    opposite = [(a, b) for (a, b, t), where, kind in _slerp_cases() if kind == "opposite"][0]
    assert np.array_equal(opposite[0], -opposite[1])


# ---------------------------------------------------------------------------
# Found taking the course as a learner (review): each message below was wrong,
# noisy or unhelpful on an answer students type.
# ---------------------------------------------------------------------------

def _record(exercise, answer, **options):
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fb = check(exercise, answer, **options)
    return fb, [str(w.message) for w in caught]


def test_a_learner_functions_numpy_warnings_do_not_reach_the_check_cell():
    # The check feeds equal keys on purpose; numpy's "invalid value encountered in divide"
    # (with the kernel's temporary file path) used to appear above the feedback.
    fb, warned = _record("slerp", shoemake_unguarded)
    assert not fb.passed and "sin(theta) = 0" in fb.message
    assert warned == []
    with np.errstate(all="warn"):
        before = np.geterr()
        check("slerp", shoemake_unguarded)
        assert np.geterr() == before  # the learner's own numpy settings are left as they were


def _two_vectors_normalized_cross(s, t):
    """The textbook axis-angle recipe: normalizes s x t, so NaN where s x t = 0."""
    axis = np.cross(s, t)
    axis = axis / np.linalg.norm(axis)
    angle = np.arccos(np.clip(s @ t, -1, 1))
    return np.r_[np.cos(angle / 2), np.sin(angle / 2) * axis]


def test_two_vectors_nan_at_opposite_vectors_says_why():
    fb, warned = _record("two-vectors", _two_vectors_normalized_cross)
    assert not fb.passed and "antiparallel" in fb.message and warned == []
    assert "t = -s, so s x t = 0" in fb.message and "perpendicular to s" in fb.message
    s, t = np.array([0.0, 0, 1]), np.array([0.0, 0, -1])
    assert np.allclose(np.cross(s, t), 0) and np.allclose(s @ t, -1)  # what it states is true


def test_two_vectors_nan_at_equal_vectors_says_why():
    def guarded_only_opposite(s, t):
        if s @ t < -1 + 1e-9:
            return np.r_[0.0, rotlab.complete_basis(s)[1]]
        return _two_vectors_normalized_cross(s, t)

    fb, warned = _record("two-vectors", guarded_only_opposite)
    assert not fb.passed and "s = t = (0, 1, 1)/sqrt(2)" in fb.message and warned == []
    assert "t = s, so s x t = 0" in fb.message and "nothing to turn" in fb.message


def _axis_from_skew(R, normalize):
    """Axis from R - R^T (fails at 180 degrees, where R - R^T = 0)."""
    angle = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    n = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return (n / np.linalg.norm(n) if normalize else n / (2 * np.sin(angle))), angle


@pytest.mark.parametrize("normalize, says", [(False, "length 0"), (True, "NaN")])
def test_axis_angle_from_the_skew_part_at_180_degrees_points_to_the_eigenvector(normalize, says):
    fb, warned = _record("axis-angle", lambda R: _axis_from_skew(R, normalize))
    assert not fb.passed and "180 degrees" in fb.message and says in fb.message and warned == []
    assert "R - R^T = 0" in fb.message and "eigenvector for eigenvalue 1" in fb.message
    from rotlab.exercises.nb05_arbitrary_axis import _AXIS_ANGLE_CASES, _axis_angle_matrix

    (axis, alpha), _ = _AXIS_ANGLE_CASES[-1]
    R = _axis_angle_matrix(axis, alpha)
    assert np.array_equal(R - R.T, np.zeros((3, 3)))  # the sentence is true of the matrix tried


def test_gimbal_pitch_alone_in_radians_is_not_told_to_pass_degrees_false():
    fb = check("gimbal-lock", (40, np.pi / 2, -10), degrees=True)
    assert not fb.passed and "degrees=False" not in fb.message
    assert "1.5708" in fb.message and "as 90" in fb.message
    assert check("gimbal-lock", (40, 90, -10), degrees=True).passed  # the fix it suggests passes
    # all three in radians: passing degrees=False is the right advice there, and it works
    rad = np.radians([40, 90, -10])
    assert "degrees=False" in check("gimbal-lock", rad, degrees=True).message
    assert check("gimbal-lock", rad, degrees=False).passed


def test_basic_rotation_transpose_message_speaks_of_signs_not_factors():
    def rz_transposed(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])

    fb = check("rz", rz_transposed)
    assert not fb.passed and "transpose" in fb.message and "signs of the sines" in fb.message
    assert "factors" not in fb.message  # Rz(angle) is one matrix: there is no order of factors to check


def test_keyframes_last_hint_is_true_about_what_rotlab_slerp_returns():
    text = ex.hint("keyframes", len(ex.EXERCISES["keyframes"].hints)).text
    keys = ex.keyframe_keys()
    assert isinstance(rotlab.slerp(keys[0], keys[1], 0.5), np.ndarray)          # arrays in, an array out
    assert isinstance(rotlab.slerp(Quaternion(keys[0]), Quaternion(keys[1]), 0.5), Quaternion)
    assert "two arrays it returns an array" in text and "slerp's .array)" not in text
    # following the hint with the keys as they come (arrays) passes
    assert check("keyframes", keyframer(rotlab.slerp)).passed


def test_keyframes_hints_cover_the_negative_key_the_task_warns_about():
    # issue 28: the task says "one key is stored with a negative sign"; none of its three hints said so
    hints = ex.EXERCISES["keyframes"].hints
    nudges = hints[:ex.EXERCISES["keyframes"].nudges]
    assert any("negative sign" in h and "dot product" in h for h in nudges), nudges
    assert any("-key" in h and "dot product is negative" in h for h in hints), hints
    keys = ex.keyframe_keys()   # and it is true: one segment's keys have a negative dot product
    assert any(float(np.dot(a, b)) < 0 for a, b in zip(keys[:-1], keys[1:]))


def test_classify_reads_as_one_sentence_per_matrix():
    fb = check("classify-matrices", {"A": "rotation", "B": "rotation", "C": "not orthogonal", "D": "rotation",
                                     "E": "rotation", "F": "not orthogonal"})
    parts = fb.message.rstrip(".").split("; ")
    assert all(part.count(" but ") == 0 for part in parts), parts  # was "you said 'rotation', but B^T B = I but det B = -1"
    assert "B: you said 'rotation'; look at det B (eq. 2: its sign tells rotations and reflections apart)" in fb.message


def test_complete_basis_that_always_zeroes_r_x_fails_along_x_as_graded():
    # s = (0, -r_z, r_y) is eq. 13 only when |r_x| is the smallest; for r = (1, 0, 0) it is 0. The
    # graded test has r = (1, 0, 0): the self-paced check passed this answer while grading gave 0.
    def always_zero_x(r):
        s = np.array([0.0, -r[2], r[1]])
        s = s / np.linalg.norm(s)
        return np.array([r, s, np.cross(r, s)])

    fb, warned = _record("complete-basis", always_zero_x)
    assert not fb.passed and fb.message.startswith("For r = (1, 0, 0): s is zero (or NaN)") and warned == []
    assert "smallest magnitude" in fb.message
    assert check("complete-basis", my_complete_basis).passed
    assert check("complete-basis", rotlab.complete_basis).status == "invalid"  # the library still does not count


# ---------------------------------------------------------------------------
# Found taking every exercise again with students' wrong answers (review2): each test
# below failed before its fix.
# ---------------------------------------------------------------------------

def test_one_decimal_either_side_is_told_alike_and_truly():
    # 0.25 rounds to 0.3 (half up): "0.3 is not within rounding of the right value" was false, and
    # 0.2, as far from 0.25 as 0.3, got the bare "det M is not 0.2" by float noise.
    for typed in (0.2, 0.3):
        fb = check("lerp-leaves-so3", typed)
        assert not fb.passed and "typed with one decimal, too coarse for this check" in fb.message, fb.message
        assert "not within rounding" not in fb.message and "give at least 2 decimals" in fb.message
    fb = check("slerp-speed", [0.2] * 10)  # 0.2094 rounds to 0.2: it is within rounding, only too coarse
    assert "not within rounding" not in fb.message and "(number 1 of 10)" in fb.message, fb.message
    assert fb.message.count("rounding") <= 1 and fb.message.count("0.2 ") == 1, fb.message


def test_a_near_miss_names_its_entry_once():
    fb = check("composition-order", [[0, 0, 1], [1, 0, 0], [0, 0.99, 0]])
    assert "0.99 (row 3, column 2) is off by more than rounding to 2 decimals" in fb.message, fb.message
    assert fb.message.count("rounding") == 1, fb.message  # was "Close, but not within rounding: ... rounding ..."
    fb = check("non-commutative", [0, -6, 6, 11.99])
    assert "11.99 (number 4 of 4)" in fb.message and fb.message.count("11.99") == 1, fb.message


def test_a_rounded_matrix_is_not_called_det_1_and_error_0():
    fb = check("rx", lambda a: np.round(my_rx(a), 4))
    assert "det = 1, max|R^T R - I| = 0)" not in fb.message, fb.message  # true numbers, shown apart from 1 and 0
    M = np.round(my_rx(0.3), 4)
    det, err = np.linalg.det(M), np.max(np.abs(M.T @ M - np.eye(3)))
    stated_det, stated_err = after(fb.message, "det ="), after(fb.message, "max|R^T R - I| =")
    digits = len(str(stated_err).split(".")[1])
    assert stated_det != 1 and stated_err != 0 and close_to(stated_err, err, digits)
    assert close_to(stated_det, det, len(str(stated_det).split(".")[1])), fb.message
    assert "rounded" in fb.message


def test_an_orthogonal_matrix_with_det_minus_one_is_called_a_reflection():
    fb = check("composition-order", [[0, 0, 1], [1, 0, 0], [0, -1, 0]])
    assert "orthogonal but has det = -1: a reflection" in fb.message, fb.message
    assert np.isclose(np.linalg.det([[0, 0, 1], [1, 0, 0], [0, -1, 0]]), -1)


def test_a_rounded_unit_quaternion_is_not_said_to_have_norm_1_not_1():
    fb = check("slerp", lambda a, b, t: np.round(my_slerp(a, b, t), 4))
    assert "its norm is 1, not 1" not in fb.message, fb.message
    stated = after(fb.message, "its norm is")
    assert stated != 1 and "rounded" in fb.message
    # the stated norm is the true one at the digits shown (first failing case: the named one)
    from rotlab.exercises.nb07_slerp import _slerp_cases
    for (a, b, t), where, _ in _slerp_cases():
        if fb.message.startswith(where[0].upper() + where[1:]):
            n = np.linalg.norm(np.round(my_slerp(a, b, t), 4))
            assert close_to(stated, n, len(str(stated).split(".")[1])), (stated, n)
            break
    else:
        raise AssertionError(fb.message)


def test_only_rotate_vector_is_told_to_return_a_vector_part():
    q = Quaternion.from_matrix(R80).array
    fb = check("euler-80", q, seq="yxz", degrees=True)  # a quaternion for Euler angles: not "its vector part"
    assert not fb.passed and "vector part" not in fb.message, fb.message
    fb = check("gimbal-lock", [30, 90, 0, 0])
    assert "vector part" not in fb.message, fb.message
    fb = check("rotate-vector", lambda q, v: my_hamilton(my_hamilton(q, np.r_[0, v]), q * [1, -1, -1, -1]))
    assert "vector part" in fb.message, fb.message


def test_plural_answers_are_spoken_of_in_the_plural():
    fb = check("camera-angles", lambda R: None)
    assert "your angles are None" in fb.message, fb.message
    fb = check("euler-80", [np.nan, 57.6, 33.1], seq="yxz", degrees=True)
    assert "Angles contain NaN" in fb.message, fb.message
    fb = check("gimbal-lock", [40, 90])
    assert "but they have shape (2,)" in fb.message, fb.message


def test_a_scalar_and_a_vector_returned_apart_are_told_to_be_joined():
    fb = check("hamilton-product", lambda q, p: (my_hamilton(q, p)[0], my_hamilton(q, p)[1:]))
    assert fb.status == "invalid" and "join them" in fb.message and "np.concatenate" in fb.message, fb.message


def test_euler_80_with_1_0_among_two_decimals_states_no_bound_of_29_degrees():
    # np.round(radians, 2) gives (0.58, 1.0, 0.58): 1.0 counted as a whole number made the bound 29.22 degrees
    fb = check("euler-80", [0.58, 1.0, 0.58], seq="yxz")
    assert not fb.passed and "by up to" not in fb.message and not [x for x in numbers(fb.message) if x > 5], fb.message
    assert "0 to 2 decimals" not in fb.message and "at least one decimal in degrees" in fb.message


def test_one_degree_is_singular():
    fb = check("gimbal-lock", [40, 90, -11])
    assert "they differ by 1 degree." in fb.message and "1 degrees" not in fb.message, fb.message


def test_classify_does_not_hand_back_the_answer_key_for_a_blind_guess():
    fb = check("classify-matrices", dict.fromkeys("ABCDEF", "rotation"))
    assert not fb.passed
    for word in ("a reflection", "not orthogonal (", "so C is not orthogonal", ": a rotation"):
        assert word not in fb.message, (word, fb.message)
    # issue 28: "B: you said 'rotation', but det B = -1" all but gave the answer; it names the property to look at
    assert "det B = -1" not in fb.message and "det D = -1" not in fb.message and "not the identity" not in fb.message
    assert "look at det B" in fb.message and "look at det D" in fb.message and "look at C^T C" in fb.message
    for name in "BD":   # and it points at the property that does tell them apart
        assert np.isclose(np.linalg.det(np.array(ex.CLASSIFY_MATRICES[name], float)), -1)
    C = np.array(ex.CLASSIFY_MATRICES["C"], float)
    assert not np.allclose(C.T @ C, np.eye(3))
    assert not any(f"{n}: you said" in fb.message for n in "AE")   # the right ones (rotations) are not named


def test_classify_takes_the_usual_spellings_and_explains_orthogonal():
    answer = {"A": "proper rotation", "B": "Reflexion", "C": "not-orthogonal", "D": "point reflection",
              "E": "special orthogonal", "F": "non orthogonal"}
    assert check("classify-matrices", answer).passed
    fb = check("classify-matrices", {**answer, "B": "orthogonal"})
    assert fb.status == "invalid" and "both orthogonal: say which" in fb.message, fb.message


def test_composition_order_does_not_name_the_answer_for_an_unrelated_rotation():
    for wrong in (rotlab.ry(90, degrees=True), rotlab.rz(90, degrees=True) @ rotlab.ry(90, degrees=True)):
        fb = check("composition-order", wrong)
        assert not fb.passed and "Rz(90) @ Rx(90)" not in fb.message and "Rz @ Rx" not in fb.message, fb.message


@pytest.mark.parametrize("answer, words", [
    (rotlab.rz(-90, degrees=True) @ rotlab.rx(-90, degrees=True), "Both of your quarter turns go the wrong way"),
    (rotlab.rz(90, degrees=True) @ rotlab.rx(-90, degrees=True), "Your turn about x goes the wrong way"),
    (rotlab.rz(-90, degrees=True) @ rotlab.rx(90, degrees=True), "Your turn about z goes the wrong way"),
    (rotlab.rz(90, degrees=True), "the turn about z alone"),
    (rotlab.rx(90, degrees=True), "the turn about x alone"),
])
def test_composition_order_names_the_single_slip(answer, words):
    fb = check("composition-order", answer)
    assert not fb.passed and words in fb.message, fb.message
    # the right-hand-rule facts it states are true
    assert np.allclose(rotlab.rz(90, degrees=True) @ [1, 0, 0], [0, 1, 0])
    assert np.allclose(rotlab.rx(90, degrees=True) @ [0, 1, 0], [0, 0, 1])


def test_camera_angles_that_round_do_not_pass():
    good = lambda R: (math.atan2(-R[2, 0], R[2, 2]), math.asin(R[2, 1]), math.atan2(-R[0, 1], R[1, 1]))  # noqa: E731
    fb = check("camera-angles", lambda R: np.round(good(R), 2))
    assert not fb.passed and "if you rounded them" in fb.message, fb.message
    assert check("camera-angles", good).passed


def test_gimbal_pitch_minus_90_is_gimbal_lock_too():
    fb = check("gimbal-lock", [40, -90, -10])
    assert not fb.passed and "gimbal lock happens there" not in fb.message
    assert "gimbal lock too" in fb.message and "+90" in fb.message, fb.message
    for h, r in ((40, -10), (0, 30), (60, 0)):  # "is never E(30, 90, 0)": true
        assert rot_deg(rotlab.camera_matrix(h, -90, r, degrees=True), rotlab.camera_matrix(30, 90, 0, degrees=True)) > 1


def test_gimbal_degrees_passed_as_radians_says_so():
    fb = check("gimbal-lock", [40, 90, -10], degrees=False)
    assert "5156" not in fb.message and "pass degrees=True" in fb.message, fb.message


def test_euler_80_other_names_any_partial_change():
    h, p, r = CAM
    for partial in ([h + 180, 180 - p, r], [h, 180 - p, r + 180]):
        fb = check("euler-80-other", partial)
        assert "Changing only some of the angles" in fb.message, fb.message


def test_euler_80_other_first_hint_does_not_state_the_pitch_rule():
    assert "180 - p" not in ex.EXERCISES["euler-80-other"].hints[0]


def _basis_by(r, pick, swap=True, negate=True):
    """Eq. 13 with one slip: zero component ``pick(|r|)``, optionally without the swap or the sign."""
    r = np.asarray(r, float)
    i = int(pick(np.abs(r)))
    j, k = [x for x in range(3) if x != i]
    s = np.zeros(3)
    s[j], s[k] = ((-r[k] if negate else r[k]), r[j]) if swap else (-r[j], r[k])
    s = s / np.linalg.norm(s)
    return np.array([r, s, np.cross(r, s)])


def test_complete_basis_slip_in_s_is_not_reported_as_one_in_t():
    # without the sign of eq. 13, s is not perpendicular to r and t = r x s comes out short: the message
    # said "t has length 0.4569: compute it from the normalized s", though s was normalized
    fb = check("complete-basis", lambda r: _basis_by(r, np.argmin, negate=False))
    assert "s is not perpendicular to r" in fb.message and "t has length" not in fb.message, fb.message
    fb = check("complete-basis", lambda r: _basis_by(r, np.argmin, swap=False))
    assert "s is not perpendicular to r" in fb.message, fb.message


def test_complete_basis_zeroing_the_largest_is_not_called_always_the_same():
    fb = check("complete-basis", lambda r: _basis_by(r, np.argmax))
    assert "s is zero (or NaN)" in fb.message and "or the largest" in fb.message, fb.message
    assert "zeroing always the same component leaves" not in fb.message


def test_complete_basis_rounded_is_told_it_was_rounded():
    fb = check("complete-basis", lambda r: np.round(my_complete_basis(r), 3))
    assert "rounded" in fb.message and "must be r itself" not in fb.message, fb.message


def _eig_axis(R, which=None):
    w, V = np.linalg.eig(R)
    k = int(np.argmin(np.abs(w - 1))) if which is None else which
    n = np.real(V[:, k])
    return n / np.linalg.norm(n)


def test_axis_angle_wrong_eigenvector_is_not_told_to_normalize():
    # np.linalg.eig(R)[1][:, 0] is (for these R) the eigenvector of a complex eigenvalue: its real part has
    # length 0.7071, and normalizing it would not make it the axis
    fb = check("axis-angle", lambda R: (np.real(np.linalg.eig(R)[1][:, 0]), math.acos(np.clip((np.trace(R) - 1) / 2, -1, 1))))
    assert "not fixed by R" in fb.message and "unit vector" not in fb.message, fb.message
    assert "eigenvalue is 1" in fb.message


@pytest.mark.parametrize("acos", [math.acos, np.arccos])
def test_axis_angle_unclipped_arccos_at_180_degrees_says_why(acos):
    def axis_angle(R):
        n = _eig_axis(R)
        a = acos((np.trace(R) - 1) / 2)
        s = np.dot(n, [R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
        return (n, a) if s >= 0 else (-n, a)

    fb, warned = _record("axis-angle", axis_angle)
    assert not fb.passed and "180 degrees" in fb.message and warned == []
    stated = float(re.search(r"\(trace R - 1\)/2 = (-?[0-9.]+)", fb.message).group(1))
    from rotlab.exercises.nb05_arbitrary_axis import _AXIS_ANGLE_CASES, _axis_angle_matrix
    (axis, alpha), _ = _AXIS_ANGLE_CASES[-1]
    R = _axis_angle_matrix(axis, alpha)
    assert stated == (np.trace(R) - 1) / 2 and stated < -1  # the number it states is exact, and outside [-1, 1]
    assert "np.clip" in fb.message
    assert check("axis-angle", my_axis_angle_clipped).passed  # the fix it suggests passes


def my_axis_angle_clipped(R):
    n = _eig_axis(R)
    a = math.acos(float(np.clip((np.trace(R) - 1) / 2, -1, 1)))
    s = np.dot(n, [R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return (n, a) if s >= 0 else (-n, a)


def test_axis_angle_rounded_axis_or_angle_is_told_it_was_rounded():
    fb = check("axis-angle", lambda R: (np.round(my_axis_angle_clipped(R)[0], 3), my_axis_angle_clipped(R)[1]))
    assert "rounded" in fb.message and "not fixed by R" not in fb.message, fb.message
    fb = check("axis-angle", lambda R: (my_axis_angle_clipped(R)[0], round(my_axis_angle_clipped(R)[1], 3)))
    assert "rounded" in fb.message, fb.message


def test_hamilton_negated_product_is_not_called_p_q():
    # at q = i, p = j, -(q p) = -k = p q: the message said "you computed p q instead of q p"
    fb = check("hamilton-product", lambda q, p: -my_hamilton(q, p))
    assert "p q instead of q p" not in fb.message and "sign is flipped everywhere" in fb.message, fb.message
    fb = check("hamilton-product", lambda q, p: my_hamilton(p, q))
    assert "p q instead of q p" in fb.message  # the real swap is still named


def test_hamilton_that_rounds_or_normalizes_does_not_pass_or_says_so():
    fb = check("hamilton-product", lambda q, p: np.round(my_hamilton(q, p), 3))
    assert not fb.passed, fb.message
    fb = check("hamilton-product", lambda q, p: my_hamilton(q, p) / np.linalg.norm(my_hamilton(q, p)))
    assert "normalized the product" in fb.message, fb.message


def test_rotate_vector_reading_q_as_xyzw_is_not_called_twice_the_angle():
    def xyzw(q, v):
        x, y, z, w = q
        qq = np.array([w, x, y, z])
        return my_hamilton(my_hamilton(qq, np.r_[0, v]), qq * [1, -1, -1, -1])[1:]

    fb = check("rotate-vector", xyzw)
    assert "twice the angle" not in fb.message and "(x, y, z, w)" in fb.message, fb.message
    fb = check("rotate-vector", lambda q, v: my_hamilton(my_hamilton(q, np.r_[0, v]), q)[1:])
    assert "both sides" in fb.message, fb.message
    fb = check("rotate-vector", lambda q, v: my_hamilton(my_hamilton(q, np.r_[v, 0]), q * [1, -1, -1, -1])[1:])
    assert "(x, y, z, 0)" in fb.message, fb.message


def test_two_vectors_identity_for_opposite_vectors_is_not_called_twice_as_far():
    def identity_when_opposite(s, t):
        if s @ t < -1 + 1e-9:
            return np.array([1.0, 0, 0, 0])
        q = np.r_[1 + s @ t, np.cross(s, t)]
        return q / np.linalg.norm(q)

    fb = check("two-vectors", identity_when_opposite)
    assert "twice as far" not in fb.message and "leaves s where it is" in fb.message, fb.message
    assert "half turn" in fb.message
    fb = check("two-vectors", lambda s, t: np.roll(solution_rotation_between(s, t), -1))
    assert "(x, y, z, w)" in fb.message, fb.message


def solution_rotation_between(s, t):
    d = s @ t
    if d < -1 + 1e-12:
        return np.r_[0.0, my_complete_basis(s)[1]]
    q = np.r_[1 + d, np.cross(s, t)]
    return q / np.linalg.norm(q)


@pytest.mark.parametrize("answer, words", [
    (np.r_[-6, 6, 12, 0], "(x, y, z, w)"),
    (my_hamilton(np.array(ex.COMMUTATOR_P), np.array(ex.COMMUTATOR_Q)), "p q alone"),
    ([0, -6, -6, 12], "compute q p and p q with your hamilton function"),
])
def test_non_commutative_names_the_slip(answer, words):
    fb = check("non-commutative", answer)
    assert not fb.passed and words in fb.message, fb.message


def test_inverse_with_every_sign_flipped_says_so():
    fb = check("quaternion-inverse", lambda q: -np.asarray(q) * [1, -1, -1, -1] / np.dot(q, q))
    assert "every sign of your inverse is flipped" in fb.message, fb.message
    q = np.array([1.0, 2, 3, 4])
    assert np.allclose(my_hamilton(q, -(q * [1, -1, -1, -1]) / 30), [-1, 0, 0, 0])  # "q times it is (-1, 0, 0, 0)"


def _slerp_power(q1, q2, t, order):
    q1, q2 = Quaternion(q1), Quaternion(q2)
    if q1.dot(q2) < 0:
        q2 = -q2
    if order == "right":
        return ((q1.conj() * q2) ** t * q1).array
    return (q1 * (q2 * q1.conj()) ** t).array


@pytest.mark.parametrize("answer, words", [
    (lambda a, b, t: _slerp_power(a, b, t, "right"), "wrong order"),
    (lambda a, b, t: _slerp_power(a, b, t, "mixed"), "mixed the two forms"),
    (lambda a, b, t: my_slerp(a, b, 2 * t), "twice as far"),
    (lambda a, b, t: my_slerp(a, b, t / 2), "half as far"),
])
def test_slerp_names_the_slip(answer, words):
    fb = check("slerp", answer)
    assert not fb.passed and words in fb.message and "expected the rotation" not in fb.message, fb.message


def test_slerp_speed_cumulative_angles_and_eleven_values_say_so():
    from test_exercises import speed_steps
    steps = speed_steps(my_slerp)
    fb = check("slerp-speed", np.cumsum(steps))
    assert "summed up" in fb.message, fb.message
    fb = check("slerp-speed", np.r_[0.0, steps])
    assert fb.status == "invalid" and "11 samples have 10 steps" in fb.message, fb.message


def test_keyframes_a_held_key_and_the_wrong_segment_say_so():
    fb = check("keyframes", lambda times, keys, t: keys[0])
    assert fb.message.startswith("At t = 0.5:") and "that is key 0 itself" in fb.message, fb.message

    def unit_spacing(times, keys, t):  # segment floor(t): right for keys 0..1, not for 1..3
        i = int(min(math.floor(t), len(times) - 2))
        return rotlab.slerp(keys[i], keys[i + 1], (t - times[i]) / (times[i + 1] - times[i]))

    fb = check("keyframes", unit_spacing)
    assert fb.message.startswith("At t = 2.2:") and "times[1] = 1 and times[2] = 3" in fb.message, fb.message

    def unit_spacing_and_u(times, keys, t):  # the same segment, with u = t - i as if the keys were 1 apart
        i = int(min(math.floor(t), len(times) - 2))
        return rotlab.slerp(keys[i], keys[i + 1], t - i)

    fb = check("keyframes", unit_spacing_and_u)  # first wrong at t = 1.5: keys 1 and 2, u = 0.5 (it is 0.25)
    assert fb.message.startswith("At t = 1.5:") and "wrong local parameter: this segment lasts 2" in fb.message, fb.message
    assert ex.KEYFRAME_TIMES[2] - ex.KEYFRAME_TIMES[1] == 2
    times = np.array(ex.KEYFRAME_TIMES)
    assert times[1] <= 2.2 <= times[2] and (times[1], times[2]) == (1, 3)  # what it states is true


def test_float32_answers_typed_with_one_decimal_pass():
    # np.float32(0.2094) is 0.20940000116...: read as 12 decimals, it got the computed-answer tolerance
    assert check("slerp-speed", np.array([0.2094] * 10, dtype=np.float32)).passed
    assert check("euler-80", np.array([33.1, 57.6, 33.1], dtype=np.float32), seq="yxz", degrees=True).passed
    assert not check("euler-80", np.array([33.1, 58.6, 33.1], dtype=np.float32), seq="yxz", degrees=True).passed


def test_a_string_for_a_number_is_asked_for_a_number():
    fb = check("lerp-leaves-so3", "0.25")
    assert fb.status == "invalid" and "should be a number, but it is a str" in fb.message, fb.message
    assert "shape ()" not in fb.message


@pytest.mark.parametrize("exercise_id, sines", [("rx", ((1, 2), (2, 1))), ("ry", ((0, 2), (2, 0))), ("rz", ((0, 1), (1, 0)))])
def test_basic_rotation_with_both_sines_of_one_sign_says_so(exercise_id, sines):
    from test_exercises import my_ry, my_rz
    ref = {"rx": my_rx, "ry": my_ry, "rz": my_rz}[exercise_id]
    for at in sines:
        def slip(a, at=at):
            M = np.array(ref(a), dtype=float)
            M[at] = -M[at]
            return M

        fb = check(exercise_id, slip)
        assert "two sines in your matrix have the same sign" in fb.message, fb.message
        M = slip(0.3)
        assert np.sign(M[sines[0]]) == np.sign(M[sines[1]])  # what it states is true of the matrix


def test_camera_angles_with_arctan_instead_of_arctan2_says_so():
    def with_arctan(R):
        return (math.atan(-R[2, 0] / R[2, 2]), math.asin(R[2, 1]), math.atan(-R[0, 1] / R[1, 1]))

    fb = check("camera-angles", with_arctan)
    assert "off by 180 degrees" in fb.message and "np.arctan2" in fb.message, fb.message
    h, p, r = 2.5, -1.0, 1.9  # the case it fails on: E(h=2.5, p=-1.0, r=1.9); atan gives h - pi and r - pi
    assert fb.message.startswith("For R = E(h=2.5, p=-1.0, r=1.9)")
    R = rotlab.camera_matrix(h, p, r)
    assert np.isclose(abs(with_arctan(R)[0] - h), math.pi) and np.isclose(abs(with_arctan(R)[2] - r), math.pi)


@pytest.mark.parametrize("turn, name", [(rotlab.ry, "Ry"), (rotlab.rz, "Rz")])
def test_axis_rotation_about_the_wrong_frame_axis_says_so(turn, name):
    fb = check("axis-rotation", lambda r, a: my_complete_basis(r).T @ turn(a) @ my_complete_basis(r))
    assert f"you turned with {name}" in fb.message and "Rx(alpha)" in fb.message, fb.message


# ---------------------------------------------------------------------------
# Issue 16: sentences start with a capital; what the new diagnoses state is true.
# ---------------------------------------------------------------------------

#: Words after which a full stop does not end a sentence.
_ABBREVIATIONS = ("e.g.", "i.e.", "eq.", "eqs.", "vs.", "etc.", "cf.")


def sentences(message):
    """The sentences of a message: split after . ! ? followed by a space (not after an abbreviation)."""
    out, start = [], 0
    for m in re.finditer(r"(?<=[^\s.])[.!?](?=\s+\S)", message):   # not " . " (a dot product) or "..."
        head = message[start:m.end()]
        if head.rstrip().lower().endswith(_ABBREVIATIONS):
            continue
        out.append(head.strip())
        start = m.end()
    out.append(message[start:].strip())
    return [s for s in out if s]


def _starts_with_a_capital(sentence):
    """Its first letter or digit is a capital (a sentence in parentheses or quotes counts by its first word)."""
    return sentence.lstrip("(\"'")[:1].isupper()


def test_the_sentence_splitter_finds_lower_case_starts():
    assert sentences("Radians given. e.g. this is one. Eq. 12 is. If q1 . q2 < 0 or the ... stays. fine") == [
        "Radians given.", "e.g. this is one.", "Eq. 12 is.", "If q1 . q2 < 0 or the ... stays.", "fine"]
    assert not _starts_with_a_capital("det M is not 0.3") and _starts_with_a_capital("Your det M")


def _all_catalogue_feedback():
    from test_exercises import OPTIONS, WRONG
    for exercise_id, answer, options in GOOD:
        yield check(exercise_id, answer, **options)
    for exercise_id, answer, options, _ in WRONG:
        yield check(exercise_id, answer, **options)
    for exercise_id in ex.EXERCISES:  # placeholders, wrong types, functions returning wrong types
        yield check(exercise_id, ..., **OPTIONS.get(exercise_id, {}))
        for bad in ("hello", None, 3, [1, 2], {"a": 1}, object(), np.zeros((5, 5)), [[1, 2], [3]]):
            yield check(exercise_id, bad, **OPTIONS.get(exercise_id, {}))
        if ex.EXERCISES[exercise_id].kind == "function":
            for result in ("text", None, [1, 2], np.full(3, np.nan), np.zeros((3, 4)), object()):
                yield check(exercise_id, lambda *args, result=result: result)
    yield check("nope", 1)
    yield check("rx", rotlab.rx, seq="xyz")


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_every_sentence_of_every_catalogue_message_starts_with_a_capital():
    # issue 16: "a list that is not all numbers" / messages that began "your answer should be ..." or "det M is not"
    bad = []
    for fb in _all_catalogue_feedback():
        bad += [(fb.exercise_id, s) for s in sentences(fb.message) if not _starts_with_a_capital(s)]
    assert not bad, bad


@pytest.mark.parametrize("exercise_id", list(ex.EXERCISES))
def test_every_sentence_of_every_hint_starts_with_a_capital(exercise_id):
    bad = [s for h in ex.EXERCISES[exercise_id].hints for s in sentences(h) if not _starts_with_a_capital(s)]
    assert not bad, (exercise_id, bad)


@pytest.mark.parametrize("angles, options, unit", [
    (np.radians([33.1, 57.6, 33.1]), {"seq": "yxz", "degrees": True}, "radians"),
    ([0.58, 1.0, 0.58], {"seq": "yxz", "degrees": True}, "radians"),
    ([0.578, 1.005, 0.578], {"seq": "yxz", "degrees": True}, "radians"),
    (np.degrees([0.578, 1.005, 0.578]), {"seq": "yxz", "degrees": False}, "degrees"),
    ([33.1, 57.6, 33.1], {"seq": "yxz"}, "degrees"),
])
def test_euler_80_unit_slip_is_found_within_the_typed_rounding_and_states_true_numbers(angles, options, unit):
    # issue 16: np.radians([33.1, 57.6, 33.1]) with degrees=True was "78.7 degrees away"
    fb = check("euler-80", angles, **options)
    assert not fb.passed
    assert ("Radians given where degrees were asked" if unit == "radians" else "look like degrees") in fb.message, fb.message
    other = not options.get("degrees", False)
    err = rot_deg(rotlab.euler_to_matrix(angles, options["seq"], degrees=other), R80)
    fixed = check("euler-80", angles, seq=options["seq"], degrees=other)
    if "Read as" in fb.message:   # near, not within the pass tolerance: the distance it states is true
        assert close_to(after(fb.message, "they are"), err, 2) and not fixed.passed, fb.message
        assert "Close, but" in fixed.message   # "with the unit fixed, the check tells you whether they are precise enough"
    else:                         # within it: the unit is all that is wrong
        assert fixed.passed, fixed.message


@pytest.mark.parametrize("angles, options", [
    (np.radians([213.1, 122.4, 213.1]), {"degrees": True}),
    ([3.72, 2.14, 3.72], {"degrees": True}),
    (np.degrees([3.7197, 2.1368, 3.7197]), {"degrees": False}),
])
def test_euler_80_other_unit_slip_is_found_within_the_typed_rounding(angles, options):
    fb = check("euler-80-other", angles, **options)
    assert ("Radians given" if options["degrees"] else "look like degrees") in fb.message, fb.message
    err = rot_deg(rotlab.camera_matrix(*angles, degrees=not options["degrees"]), R80)
    if "Read as" in fb.message:
        assert close_to(after(fb.message, "they are"), err, 2), fb.message


def test_converted_typed_angles_pass_with_the_right_unit():
    assert check("euler-80", np.radians([33.1, 57.6, 33.1]), seq="yxz").passed
    assert check("euler-80", np.degrees([0.578, 1.005, 0.578]), seq="yxz", degrees=True).passed
    # ... and a slip in them is still one: the bound is that of the numbers typed before the conversion
    fb = check("euler-80", np.radians([33.1, 58.6, 33.1]), seq="yxz")
    assert not fb.passed and "one decimal in degrees (then converted)" in fb.message, fb.message
    assert close_to(after(fb.message, "(at most"), 0.15, 2)


def _fitting(angles, degrees):
    from rotlab.exercises.nb04_euler_angles import _ALL_SEQS
    tol = math.degrees(ex.tolerances.typed_rotation_tol(angles, degrees))
    return {s for s in _ALL_SEQS if rot_deg(rotlab.euler_to_matrix(angles, s, degrees=degrees), R80) <= tol}


@pytest.mark.parametrize("angles, seq, classic", [
    ([62.0, 17.0, 62.0], "yxz", False),            # extrinsic xyz angles (issue 16: told only 'YXZ')
    ([70.8, 63.3, -19.2], "yxz", False),           # ZXZ angles (issue 16: told to pass 'zyz')
    ([70.8, 63.3, -19.2], "xyz", False),
    (list(CAM), "YXZ", False),
    (list(CAM), "xyz", False),
    (list(CAM), "zxz", True),                      # the camera's angles in the classic task: only Tait-Bryan fit
    ([70.8, 63.3, -19.2], "xyx", True),            # the classic task: a classic sequence is named
    ([-19.2, 63.3, 70.8], "zyz", True),
])
def test_euler_80_names_one_sequence_the_angles_fit_and_counts_the_others(angles, seq, classic):
    # issue 16 had the message name every sequence that fits; issue 28 found six names too many: it names the one
    # that matters (the case-swapped sequence, else one of the task's kind) and says "and N other sequences"
    fb = check("euler-80", angles, seq=seq, degrees=True, classic=classic)
    fits = _fitting(angles, True) - {seq}
    assert len(fits) > 1 and seq not in _fitting(angles, True)
    named = set(re.findall(r"'([xyzXYZ]{3})'", fb.message)) - {seq}
    assert len(named) == 1 and named <= fits, (fb.message, fits)
    assert f"{len(fits) - 1} other sequence{'s' if len(fits) > 2 else ''}" in fb.message, fb.message
    assert "Intrinsic and extrinsic are mixed up" not in fb.message   # not when six sequences fit
    swapped = seq.swapcase()
    if swapped in fits:   # the one named, as a question
        assert named == {swapped}, fb.message
        assert "are upper and lower case mixed up?" in fb.message or "either intrinsic and extrinsic" in fb.message
    elif classic and any(s.lower() in rotlab.CLASSIC_SEQUENCES for s in fits):
        assert named.pop().lower() in rotlab.CLASSIC_SEQUENCES, fb.message
    elif "yxz" in fits:
        assert named == {"yxz"}, fb.message
    else:   # the notebook's classic example, issue 16
        assert named == {"ZXZ"} or not {"ZXZ"} & fits, fb.message


@pytest.mark.parametrize("seq", [s for s in rotlab.TAIT_BRYAN_SEQUENCES] + [s.upper() for s in rotlab.TAIT_BRYAN_SEQUENCES])
def test_euler_80_classic_task_refuses_tait_bryan_sequences(seq):
    # issue 28: the classic-sequence task ("first and third axis the same") said "Correct" to classic_seq = "XYZ"
    angles = rotlab.matrix_to_euler(R80, seq, degrees=True)
    assert check("euler-80", angles, seq=seq, degrees=True).passed             # the camera task takes any sequence
    fb = check("euler-80", angles, seq=seq, degrees=True, classic=True)
    assert not fb.passed and fb.status == "wrong"
    assert f"{seq!r} is not a classic Euler sequence" in fb.message and "same axis first and third" in fb.message


@pytest.mark.parametrize("seq", [s for s in rotlab.CLASSIC_SEQUENCES] + [s.upper() for s in rotlab.CLASSIC_SEQUENCES])
def test_euler_80_classic_task_takes_every_classic_sequence(seq):
    angles = rotlab.matrix_to_euler(R80, seq, degrees=True)
    assert check("euler-80", np.round(angles, 1), seq=seq, degrees=True, classic=True).passed


@pytest.mark.parametrize("i, name, seq, classic", [
    (0, "head angle h", "yxz", False), (1, "pitch p", "yxz", False), (2, "roll r", "yxz", False),
    (0, "first angle (about z)", "ZXZ", True), (1, "second angle (about x)", "ZXZ", True),
    (2, "third angle (about z)", "zyz", True),
])
def test_euler_80_names_the_angle_with_the_wrong_sign(i, name, seq, classic):
    # issue 28: a sign slip got only "rebuild a rotation that is 66.3 degrees away from the target"
    angles = np.round(rotlab.matrix_to_euler(R80, seq, degrees=True), 1)
    angles[i] = -angles[i]
    fb = check("euler-80", angles, seq=seq, degrees=True, classic=classic)
    assert not fb.passed and f"Your {name} has the wrong sign" in fb.message, fb.message
    angles[i] = -angles[i]
    assert check("euler-80", angles, seq=seq, degrees=True, classic=classic).passed   # the fix it names works


def test_euler_80_says_x_y_z_look_alike_truly():
    # "the rotation about (1, 1, 1)/sqrt(3) looks the same from x, y and z": the cyclic permutation of the axes
    P = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]], float)
    assert np.allclose(P @ R80 @ P.T, R80) and np.isclose(np.linalg.det(P), 1)


def test_hamilton_entry_wise_product_is_named_and_true():
    # issue 16: q * p on numpy arrays was told "the scalar part is right" (at q = i, p = j both scalars are 0)
    fb = check("hamilton-product", lambda q, p: np.asarray(q) * np.asarray(p))
    assert "entry by entry" in fb.message and "scalar part is right" not in fb.message, fb.message
    q, p = np.array([1.0, 2, 3, 4]), np.array([5.0, 6, 7, 8])
    hq = my_hamilton(q, p)   # "every entry of q p involves all four of q and of p": each depends on each input
    for i in range(4):
        for k in range(4):
            dq = np.zeros(4)
            dq[k] = 1e-3
            assert abs(my_hamilton(q + dq, p)[i] - hq[i]) > 1e-6 and abs(my_hamilton(q, p + dq)[i] - hq[i]) > 1e-6


def test_hamilton_part_right_is_said_only_when_it_is_right_on_every_input():
    scalar_only = lambda q, p: np.r_[my_hamilton(q, p)[0], 0.0, 0.0, 0.0]  # noqa: E731
    fb = check("hamilton-product", scalar_only)
    assert "scalar part is right on every input tried" in fb.message, fb.message
    zeros = lambda q, p: np.zeros(4)  # noqa: E731  (right scalar at q = i, p = j only)
    fb = check("hamilton-product", zeros)
    assert "part is right" not in fb.message and "expected (0, 0, 0, 1), got (0, 0, 0, 0)" in fb.message, fb.message


@pytest.mark.parametrize("exercise_id, answer, options, words", [
    ("composition-order", rotlab.rx(90, degrees=True) @ rotlab.rz(90, degrees=True), {}, "Rz @ Rx"),
    ("gimbal-lock", [40, 90, 10], {}, "h + r"),
    ("quaternion-inverse", lambda q: np.asarray(q) * [1, -1, -1, -1], {}, "q* / n(q)^2"),
    ("rotate-vector", lambda q, v: my_hamilton(my_hamilton(np.asarray(q) * [1, -1, -1, -1], np.r_[0, v]), q)[1:], {},
     "q (0, v) q*"),
    ("axis-rotation", lambda r, a: my_complete_basis(r) @ my_rx(a) @ my_complete_basis(r).T, {}, "M^T Rx(alpha) M"),
    ("complete-basis", lambda r: my_complete_basis(r).T, {}, "np.array([r, s, t])"),
    ("keyframes", keyframer(my_slerp, local=False), {}, "(t - times[i]) / (times[i+1] - times[i])"),
])
def test_wrong_answer_feedback_does_not_hand_over_the_answer(exercise_id, answer, options, words):
    # issue 16: "'x first, then z' is Rz @ Rx", "E(h, 90, r) = Rz(h + r) Rx(90)", "q^-1 = q* / n(q)^2", ...
    fb = check(exercise_id, answer, **options)
    assert not fb.passed and words not in fb.message, fb.message
