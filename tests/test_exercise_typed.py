"""Typed-in answers: the tolerance is what the learner's rounding explains (issue 8).

A number typed with d decimals is off by at most half a unit of its last
decimal. For three Euler angles the rotation is then off by at most the sum of
the three half units (changing one angle by delta turns the rotation by exactly
|delta|): one decimal in degrees allows 0.15 degrees, while a one-degree slip
in one angle turns the rotation by one degree. Both sides of every tolerance
are tested here, for every exercise where a learner types numbers.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotlab
from rotlab import exercises as ex
from rotlab.exercises import check
from rotlab.exercises.tolerances import TYPED_FLOOR_DEGREES, decimals, half_units, typed_rotation_tol

SEQS = list(rotlab.CLASSIC_SEQUENCES + rotlab.TAIT_BRYAN_SEQUENCES)
SEQS += [s.upper() for s in SEQS]
R80 = rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True)


@pytest.fixture(autouse=True)
def _lenient(monkeypatch):
    monkeypatch.delenv(ex.STRICT_ENV, raising=False)


def rot_deg(A, B):
    c = (np.trace(np.asarray(A).T @ np.asarray(B)) - 1) / 2
    return math.degrees(math.acos(min(1.0, max(-1.0, c))))


def test_decimals_reads_what_was_typed():
    assert [decimals(v) for v in (33, 33.1, 57.57, 0.2094, 33.1 + 180, 180 - 57.6, -146.9)] == [0, 1, 2, 4, 1, 1, 1]
    assert decimals(np.degrees(0.578)) >= 10  # a computed value
    assert np.allclose(half_units([33.1, 57.6, 33]), [0.05, 0.05, 0.5])


def test_the_rotation_bound_follows_the_rounding():
    def tol_deg(angles, degrees=True):
        return math.degrees(typed_rotation_tol(angles, degrees))

    assert math.isclose(tol_deg([33.1, 57.6, 33.1]), 0.15, abs_tol=1e-9)              # 3 x 0.05
    assert math.isclose(tol_deg([33.13, 57.57, 33.13]), TYPED_FLOOR_DEGREES, abs_tol=1e-9)  # floor
    assert math.isclose(tol_deg([33, 58, 33]), ex.TYPED_DEGREES, abs_tol=1e-9)        # 1.5, capped
    assert math.isclose(tol_deg([0.578, 1.005, 0.578], False), math.degrees(3 * 0.0005), abs_tol=1e-9)


def test_the_bound_is_sound_for_every_sequence_and_many_rotations():
    """Rounding the angles of any rotation to one decimal never turns it by more than the bound."""
    rng = np.random.default_rng(2026)
    worst = 0.0
    for R in rotlab.random_rotation(300, rng=rng):
        for seq in SEQS[::3]:
            angles = np.round(rotlab.matrix_to_euler(R, seq, degrees=True), 1)
            worst = max(worst, rot_deg(rotlab.euler_to_matrix(angles, seq, degrees=True), R))
    assert worst <= 0.15 + 1e-9
    assert worst > 0.05  # the bound is not loose by an order of magnitude


@pytest.mark.parametrize("seq", SEQS)
def test_euler_80_one_decimal_passes_and_a_one_degree_slip_fails(seq):
    for proper_branch in (False, True):
        a, b, c = rotlab.matrix_to_euler(R80, seq, degrees=True)
        if proper_branch:
            classic = seq[0].lower() == seq[2].lower()
            a, b, c = a + 180, (-b if classic else 180 - b), c + 180
        angles = np.round([a, b, c], 1)
        assert check("euler-80", angles, seq=seq, degrees=True).passed
        for i in range(3):
            slip = angles.copy()
            slip[i] += 1.0
            fb = check("euler-80", slip, seq=seq, degrees=True)
            assert not fb.passed, (seq, slip)
            got = rotlab.euler_to_matrix(slip, seq, degrees=True)
            if "Close, but" in fb.message:
                stated = float(fb.message.split("give is ")[1].split(" degrees")[0])
                assert abs(stated - rot_deg(got, R80)) <= 0.005 + 1e-9
                assert 0.85 <= stated <= 1.15


def test_euler_80_two_decimals_allow_less():
    cam = rotlab.camera_angles(R80, degrees=True)
    assert check("euler-80", np.round(cam, 2), seq="yxz", degrees=True).passed
    assert not check("euler-80", np.round(cam, 2) + [0, 0.1, 0], seq="yxz", degrees=True).passed
    assert check("euler-80", np.round(cam, 1) + [0, 0.04, 0], seq="yxz", degrees=True).passed  # 57.6 -> 57.64: 2 decimals
    assert check("euler-80", np.round(np.deg2rad(cam), 3), seq="yxz").passed          # radians, 3 decimals
    assert not check("euler-80", np.round(np.deg2rad(cam), 2), seq="yxz").passed      # radians, 2: too coarse


def test_euler_80_other_both_sides():
    h, p, r = rotlab.camera_angles(R80, degrees=True)
    other = np.round([h + 180, 180 - p, r + 180], 1)
    assert check("euler-80-other", other).passed
    assert check("euler-80-other", other - [360, 0, 360]).passed
    for i in range(3):
        slip = other.copy()
        slip[i] += 1.0
        assert not check("euler-80-other", slip).passed, slip


def test_gimbal_both_sides():
    assert check("gimbal-lock", [40, 90, -10]).passed
    assert check("gimbal-lock", [40.5, 90, -10.5]).passed
    assert check("gimbal-lock", np.round(np.deg2rad([40, 90, -10]), 4), degrees=False).passed
    assert not check("gimbal-lock", [40, 90, -9]).passed          # one degree off
    assert not check("gimbal-lock", [40.2, 90, -10]).passed       # 0.2 degrees off, beyond 0.15
    assert not check("gimbal-lock", [40, 90.5, -10]).passed       # the pitch is no rounding of 90


@pytest.mark.parametrize("value, passes", [
    (0.25, True), (0.250, True), (np.float32(0.25), True), (0.25 + 1e-12, True),
    (0.2501, False), (0.3, False), (0.2, False), (0.26, False),
])
def test_lerp_det_both_sides(value, passes):
    assert check("lerp-leaves-so3", value).passed is passes


def test_composition_both_sides():
    exact = rotlab.rz(90, degrees=True) @ rotlab.rx(90, degrees=True)
    assert check("composition-order", exact).passed
    assert check("composition-order", [[0, 0, 1], [1, 0, 0], [0, 1, 0]]).passed
    assert check("composition-order", np.round(exact, 3)).passed
    assert not check("composition-order", [[0, 0, 1], [1, 0, 0], [0, 0.99, 0]]).passed
    assert not check("composition-order", [[0, 0, 1], [1, 0, 0], [0, 1, 0.01]]).passed


def test_commutator_both_sides():
    assert check("non-commutative", [0, -6, 6, 12]).passed
    assert check("non-commutative", [1e-16, -6.0, 6.0, 12.0]).passed
    assert not check("non-commutative", [0, -6, 6, 12.03]).passed
    assert not check("non-commutative", [0, -6.1, 6, 12]).passed


@pytest.mark.parametrize("steps, passes", [
    ([0.2094] * 10, True), ([0.209] * 10, True), ([0.21] * 10, True), ([0.20944] * 10, True),
    ([0.2095] * 10, False), ([0.2] * 10, False), ([0.21] * 9 + [0.22], False), ([0.2093] * 10, False),
])
def test_slerp_speed_both_sides(steps, passes):
    assert check("slerp-speed", steps).passed is passes


# --------------------------------------------------------------------------
# Scalars and yes/no options as a numpy user types them.
# --------------------------------------------------------------------------

@pytest.mark.parametrize("value", [0.25, np.float64(0.25), np.float32(0.25), np.array(0.25), np.array([0.25]),
                                   [0.25], (0.25,), np.array([[0.25]])])
def test_scalar_forms_are_accepted(value):
    assert check("lerp-leaves-so3", value).passed


@pytest.mark.parametrize("value, words", [
    (np.array([0.25, 0.25]), "single number, but it has 2 numbers"),
    ([0.25, 0.5], "single number, but it has 2 numbers"),
    (True, "should be a number"), (np.True_, "should be a number"), (np.array([True]), "should be a number"),
    ("0.25", "should be a number"),
])
def test_ambiguous_scalars_are_rejected_with_a_reason(value, words):
    fb = check("lerp-leaves-so3", value)
    assert fb.status == "invalid" and words in fb.message, repr(fb)


@pytest.mark.parametrize("degrees, ok", [(True, True), (1, True), (np.True_, True), (np.int64(1), True),
                                         (False, False), (0, False), (np.False_, False)])
def test_degrees_flags(degrees, ok):
    fb = check("euler-80", [33.1, 57.6, 33.1], seq="yxz", degrees=degrees)
    assert fb.passed is ok, repr(fb)
    if not ok:
        assert "look like degrees" in fb.message


@pytest.mark.parametrize("degrees", ["yes", 2, -1, 1.5, None, [True]])
def test_ambiguous_degrees_are_rejected(degrees):
    for exercise_id, opts in (("euler-80", {"seq": "yxz"}), ("euler-80-other", {}), ("gimbal-lock", {})):
        fb = check(exercise_id, [33.1, 57.6, 33.1], degrees=degrees, **opts)
        assert fb.status == "invalid" and "Degrees must be True or False" in fb.message, repr(fb)
