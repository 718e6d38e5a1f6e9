"""The graded hidden cases themselves (tools/hidden_tests.py), run in-process on known answers.

A check cell's hidden region is the grader's: rotlab.grading.preprocessors.GradeOutsideKernel
removes it before the learner's kernel runs the notebook and runs it in its own
process after ``feedback()`` passed (tests/test_grading_verdict.py runs it that
way, on the whole catalogue; tests/test_nbgrader.py through nbgrader). Here each
region runs in a fresh namespace holding a learner's function: the reference
answers pass, and typical wrong ones (the other sign, degrees, NaN for equal
keys, the long way round, a left-handed basis, ...) fail on the hidden inputs.
Value exercises have no hidden cases: their region says so.
"""

from __future__ import annotations

import builtins
from pathlib import Path

import numpy as np
import pytest

import rotlab
from _support import load_tool, nbformat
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
    """None if the hidden cases pass for these answers, else the grader's reason (``_g_why``)."""
    from rotlab.grading.preprocessors import hidden_region

    ns = {"__builtins__": builtins, "__name__": "__main__", "feedback": "(feedback)", **answers}
    exec(compile(hidden_region(REGIONS[grade_id]), f"<{grade_id}>", "exec"), ns)
    return ns.get("_g_why") or None


def test_every_check_cell_has_a_generated_region():
    assert set(hidden_tests._tests()) < set(REGIONS)
    assert hidden_tests.main(["--check"]) == 0


def test_value_regions_hold_no_hidden_case_and_every_region_starts_with_the_guard():
    from rotlab.grading.preprocessors import GUARD, hidden_region

    for gid, src in REGIONS.items():
        lines = src.split("\n")[1:]
        assert tuple(lines[:len(GUARD)]) == GUARD, gid
        if gid not in hidden_tests._tests():
            assert hidden_region(src) == hidden_tests.VALUE_ONLY, gid


def hidden_region_code(src):
    from rotlab.grading.preprocessors import hidden_region

    return hidden_region(src)


def test_expected_values_are_literals_not_the_library():
    """The hidden expected values were computed once, by the tool: the region calls neither rotlab nor numpy's comparisons."""
    for gid, src in REGIONS.items():
        code = [line for line in hidden_region_code(src).split("\n") if not line.lstrip().startswith(("#", '"""'))]
        assert not any("rotlab" in line for line in code), gid
        assert "allclose" not in src and "isclose" not in src, gid


# -- function exercises ------------------------------------------------------

def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def test_basic_rotations():
    assert run("rx-check", rot_x=_rx) is None
    assert run("rx-check", rot_x=lambda a: _rx(a).T) is not None
    assert run("rx-check", rot_x=lambda a: _rx(np.degrees(a))) is not None


def test_camera_angles():
    def good(R):
        return np.array([np.arctan2(-R[2, 0], R[2, 2]), np.arcsin(R[2, 1]), np.arctan2(-R[0, 1], R[1, 1])])
    assert run("camera-angles-check", camera_angles=good) is None
    assert run("camera-angles-check", camera_angles=lambda R: np.degrees(good(R))) is not None


def test_hamilton_inverse_rotate():
    def ham(q, p):
        qs, qv, ps, pv = q[0], np.asarray(q[1:], float), p[0], np.asarray(p[1:], float)
        return np.concatenate([[qs * ps - qv @ pv], np.cross(qv, pv) + ps * qv + qs * pv])
    assert run("hamilton-product-check", hamilton=ham) is None
    assert run("hamilton-product-check", hamilton=lambda q, p: ham(p, q)) is not None
    inv = lambda q: np.asarray(q, float) * [1, -1, -1, -1] / (np.asarray(q, float) @ q)  # noqa: E731
    assert run("quaternion-inverse-check", inverse=inv) is None
    assert run("quaternion-inverse-check", inverse=lambda q: np.asarray(q, float) * [1, -1, -1, -1]) is not None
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


def test_keyframes_accepts_piecewise_slerp():
    def piecewise(times, keys, t):
        i = int(np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2))
        return rotlab.slerp(keys[i], keys[i + 1], (t - times[i]) / (times[i + 1] - times[i]))
    assert run("keyframes-check", animate=piecewise) is None   # rotlab.slerp may do the slerping
    # the hidden cases accept a spline through the keys too (the task allows one)
    spline = lambda times, keys, t: rotlab.QuaternionSpline(times, keys)(t).array  # noqa: E731
    assert run("keyframes-check", animate=spline) is None
    def global_t(times, keys, t):
        i = int(np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2))
        return rotlab.slerp(keys[i], keys[i + 1], min(t, 1.0))
    assert run("keyframes-check", animate=global_t) is not None


def test_axis_angle_and_basis():
    def aa(R):
        return rotlab.Quaternion.from_matrix(R).to_axis_angle()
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
