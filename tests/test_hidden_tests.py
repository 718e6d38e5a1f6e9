"""The graded hidden tests themselves (tools/hidden_tests.py), run in-process on known answers.

Each check cell's hidden region is executed in a fresh namespace holding a
learner's answer: the reference answers pass, typical wrong answers (a
one-degree slip, the other branch, NaN for equal keys, the library standing
in, ...) fail, and tampering with builtins fails the integrity check. The
nbgrader round trip (tests/test_nbgrader.py) shows the same through nbgrader.
"""

from __future__ import annotations

import builtins
import functools
from pathlib import Path

import nbformat
import numpy as np
import pytest

import rotlab
from _support import load_tool
from rotlab import Quaternion

ROOT = Path(__file__).resolve().parent.parent


hidden_tests = load_tool("hidden_tests")


def _regions():
    out = {}
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if hidden_tests.BEGIN in cell.source:
                src = cell.source
                out[cell.metadata["nbgrader"]["grade_id"]] = src[src.index(hidden_tests.BEGIN):]
    return out


REGIONS = _regions()


def run(grade_id, **answers):
    """None if the hidden test passes for these answers, else its assertion message."""
    ns = {"__builtins__": builtins, "__name__": "__main__", "feedback": "(feedback)", **answers}
    try:
        exec(compile(REGIONS[grade_id], f"<{grade_id}>", "exec"), ns)
    except AssertionError as e:
        return str(e) or "AssertionError"
    return None


def test_every_check_cell_has_a_generated_region():
    assert set(REGIONS) == set(hidden_tests._tests())
    assert hidden_tests.main(["--check"]) == 0


def test_no_region_trusts_rotlab_or_numpy_comparisons():
    for gid, src in REGIONS.items():
        assert "rotlab.exercises.check" not in src and "allclose" not in src and "isclose" not in src, gid
        assert "import rotlab" not in src, gid


# -- value exercises ---------------------------------------------------------

def test_lerp_det():
    assert run("lerp-leaves-so3-check", det_M=0.25) is None
    assert run("lerp-leaves-so3-check", det_M=np.float64(0.2501)) is None
    assert run("lerp-leaves-so3-check", det_M=np.array([0.25])) is None
    assert "[graded]" in run("lerp-leaves-so3-check", det_M=0.5)
    assert run("lerp-leaves-so3-check", det_M="0.25") is not None
    assert run("lerp-leaves-so3-check", det_M=...) is not None


def test_classify():
    good = {"A": "rotation", "B": "reflection", "C": "not orthogonal", "D": "reflection", "E": "rotation",
            "F": "not orthogonal"}
    assert run("classify-matrices-check", classes=good) is None
    assert "1 of 6 wrong" in run("classify-matrices-check", classes={**good, "D": "rotation"})


def test_composition():
    assert run("composition-order-check", R_xz=rotlab.rz(90, degrees=True) @ rotlab.rx(90, degrees=True)) is None
    assert run("composition-order-check", R_xz=rotlab.rx(90, degrees=True) @ rotlab.rz(90, degrees=True)) is not None


def test_euler_80_rounding_passes_a_one_degree_slip_does_not():
    ok = dict(seq="yxz", degrees=True)
    assert run("euler-80-check", angles=[33.1, 57.6, 33.1], **ok) is None
    assert run("euler-80-check", angles=np.array([33.13, 57.57, 33.13]), seq="yxz", degrees=1) is None
    assert run("euler-80-check", angles=np.radians([33.13, 57.57, 33.13]), seq="yxz", degrees=False) is None
    assert run("euler-80-check", angles=[70.85, 63.31, -19.15], seq="ZXZ", degrees=True) is None
    for slip in ([33.1, 58.6, 33.1], [34.1, 57.6, 33.1], [33.1, 57.6, 32.1]):
        assert "degrees away" in run("euler-80-check", angles=slip, **ok), slip
    assert run("euler-80-check", angles=[33.13, 57.57, 33.13], seq="YXZ", degrees=True) is not None  # intrinsic
    assert run("euler-80-check", angles=[33.13, 57.57, 33.13], seq="yxz", degrees=False) is not None


def test_euler_80_classic_needs_a_classic_sequence():
    a = rotlab.matrix_to_euler(rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True), "zxz", degrees=True)
    assert run("euler-80-classic-check", classic_angles=a, classic_seq="zxz", classic_degrees=True) is None
    msg = run("euler-80-classic-check", classic_angles=[33.13, 57.57, 33.13], classic_seq="yxz", classic_degrees=True)
    assert "classic" in msg


def test_euler_80_other_branch():
    assert run("euler-80-other-check", other_angles=[213.13, 122.43, 213.13]) is None
    assert run("euler-80-other-check", other_angles=[-146.9, 122.4, -146.9]) is None
    assert "first triple" in run("euler-80-other-check", other_angles=[33.13, 57.57, 33.13])


def test_gimbal_lock():
    assert run("gimbal-lock-check", gimbal_angles=[40, 90, -10]) is None
    assert "differ from 30" in run("gimbal-lock-check", gimbal_angles=[30, 90, 0])
    assert run("gimbal-lock-check", gimbal_angles=[40, 90, 0]) is not None
    assert run("gimbal-lock-check", gimbal_angles=[40, 80, -10]) is not None


def test_non_commutative_and_slerp_speed():
    assert run("non-commutative-check", difference=[0, -6, 6, 12]) is None
    assert run("non-commutative-check", difference=[0, 6, -6, -12]) is not None
    assert run("slerp-speed-check", steps=[0.2094] * 10) is None
    assert run("slerp-speed-check", steps=[12.0] * 10) is not None  # degrees


# -- function exercises ------------------------------------------------------

def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def test_basic_rotations_and_stand_ins():
    assert run("rx-check", rot_x=_rx) is None
    assert run("rx-check", rot_x=lambda a: _rx(a).T) is not None
    for standin in (rotlab.rx, lambda a: rotlab.rx(a), functools.partial(rotlab.rx),
                    lambda a: Quaternion.from_axis_angle([1, 0, 0], a).to_matrix()):
        assert "standing in" in run("rx-check", rot_x=standin), standin
    assert "standing in" in run("rz-check", rot_z=rotlab.rz)


def test_camera_angles():
    def good(R):
        return np.array([np.arctan2(-R[2, 0], R[2, 2]), np.arcsin(R[2, 1]), np.arctan2(-R[0, 1], R[1, 1])])
    assert run("camera-angles-check", camera_angles=good) is None
    assert run("camera-angles-check", camera_angles=lambda R: np.degrees(good(R))) is not None
    assert "standing in" in run("camera-angles-check", camera_angles=rotlab.camera_angles)


def test_hamilton_inverse_rotate():
    def ham(q, p):
        qs, qv, ps, pv = q[0], np.asarray(q[1:], float), p[0], np.asarray(p[1:], float)
        return np.concatenate([[qs * ps - qv @ pv], np.cross(qv, pv) + ps * qv + qs * pv])
    assert run("hamilton-product-check", hamilton=ham) is None
    assert run("hamilton-product-check", hamilton=lambda q, p: ham(p, q)) is not None
    assert "standing in" in run("hamilton-product-check", hamilton=lambda q, p: (Quaternion(q) * Quaternion(p)).array)
    inv = lambda q: np.asarray(q, float) * [1, -1, -1, -1] / (np.asarray(q, float) @ q)  # noqa: E731
    assert run("quaternion-inverse-check", inverse=inv) is None
    assert run("quaternion-inverse-check", inverse=lambda q: np.asarray(q, float) * [1, -1, -1, -1]) is not None
    assert "standing in" in run("quaternion-inverse-check", inverse=lambda q: Quaternion(q).inv().array)
    rot = lambda q, v: ham(ham(q, np.concatenate([[0.0], v])), np.asarray(q) * [1, -1, -1, -1])[1:]  # noqa: E731
    assert run("rotate-vector-check", rotate=rot) is None
    assert run("rotate-vector-check", rotate=lambda q, v: ham(ham(np.asarray(q) * [1, -1, -1, -1], np.concatenate([[0.0], v])), q)[1:]) is not None


def test_two_vectors_needs_the_antiparallel_case():
    def naive(s, t):
        q = np.concatenate([[1.0 + s @ t], np.cross(s, t)])
        return q / np.linalg.norm(q)
    assert run("two-vectors-check", rotation_between=naive) is not None
    def guarded(s, t):
        if s @ t < -1 + 1e-9:
            a = np.cross(s, [1.0, 0, 0]) if abs(s[0]) < 0.9 else np.cross(s, [0, 1.0, 0])
            return np.concatenate([[0.0], a / np.linalg.norm(a)])
        return naive(s, t)
    assert run("two-vectors-check", rotation_between=guarded) is None
    assert "standing in" in run("two-vectors-check", rotation_between=lambda s, t: Quaternion.from_two_vectors(s, t).array)


def test_slerp_cases_include_equal_and_opposite_keys():
    def shoemake(q1, q2, t):
        th = np.arccos(np.clip(q1 @ q2, -1, 1))
        return (np.sin((1 - t) * th) * q1 + np.sin(t * th) * q2) / np.sin(th)
    with np.errstate(all="ignore"):
        assert run("slerp-check", slerp=shoemake) is not None
    def long_way(q1, q2, t):
        th = np.arccos(np.clip(q1 @ q2, -1, 1))
        if th < 1e-9:
            return q1
        return (np.sin((1 - t) * th) * q1 + np.sin(t * th) * q2) / np.sin(th)
    assert run("slerp-check", slerp=long_way) is not None
    def short(q1, q2, t):
        q2 = -q2 if q1 @ q2 < 0 else q2
        return long_way(q1, q2, t)
    assert run("slerp-check", slerp=short) is None
    assert "standing in" in run("slerp-check", slerp=lambda q1, q2, t: rotlab.slerp(q1, q2, t))


def test_keyframes_accepts_piecewise_slerp_and_refuses_rotlab_s_spline():
    def piecewise(times, keys, t):
        i = int(np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2))
        return rotlab.slerp(keys[i], keys[i + 1], (t - times[i]) / (times[i + 1] - times[i]))
    assert run("keyframes-check", animate=piecewise) is None   # rotlab.slerp may do the slerping
    # rotlab.QuaternionSpline does the whole exercise: it stands in for the learner's animate().
    spline = lambda times, keys, t: rotlab.QuaternionSpline(times, keys)(t).array  # noqa: E731
    assert "standing in" in run("keyframes-check", animate=spline)
    def global_t(times, keys, t):
        i = int(np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2))
        return rotlab.slerp(keys[i], keys[i + 1], min(t, 1.0))
    assert run("keyframes-check", animate=global_t) is not None


def test_axis_angle_and_basis():
    def aa(R):
        return rotlab.Quaternion.from_matrix(R).to_axis_angle()
    assert "standing in" in run("axis-angle-check", axis_angle=aa)
    def eig(R):
        w, v = np.linalg.eig(R)
        n = np.real(v[:, np.argmin(np.abs(w - 1))])
        n /= np.linalg.norm(n)
        s = 0.5 * n @ [R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]
        return n, np.arctan2(s, (np.trace(R) - 1) / 2)
    assert run("axis-angle-check", axis_angle=eig) is None
    assert "the axis should have shape (3,)" in run("axis-angle-check", axis_angle=lambda R: eig(R)[::-1])
    def basis(r):
        r = np.asarray(r, float)
        s = np.cross(r, [1.0, 0, 0] if abs(r[0]) < 0.9 else [0, 1.0, 0])
        s /= np.linalg.norm(s)
        return np.array([r, s, np.cross(r, s)])
    assert run("complete-basis-check", complete_basis=basis) is None
    assert run("complete-basis-check", complete_basis=lambda r: basis(r)[[0, 2, 1]]) is not None  # left-handed
    assert "standing in" in run("complete-basis-check", complete_basis=rotlab.complete_basis)


# -- integrity ---------------------------------------------------------------

def test_integrity_check_catches_rebound_builtins_and_library(monkeypatch):
    assert run("lerp-leaves-so3-check", det_M=0.25) is None
    with monkeypatch.context() as m:
        m.setattr(builtins, "abs", lambda x: 0.0)
        assert "rotlab integrity: " in run("lerp-leaves-so3-check", det_M=0.5)
    with monkeypatch.context() as m:
        m.setattr(np, "allclose", lambda *a, **k: True)
        assert "numpy.allclose is rebound" in run("lerp-leaves-so3-check", det_M=0.5)
    import rotlab.exercises
    with monkeypatch.context() as m:
        m.setattr(rotlab.exercises, "check", lambda *a, **k: None)
        assert "rotlab.exercises.check is rebound" in run("lerp-leaves-so3-check", det_M=0.5)
    assert "defines its own abs" in run("lerp-leaves-so3-check", det_M=0.25, abs=lambda x: 0.0)
