"""Write the graded hidden tests into the check cells of ``solutions/*.ipynb``.

    .venv/bin/python tools/hidden_tests.py            # rewrite the hidden regions
    .venv/bin/python tools/hidden_tests.py --check    # exit 1 if a region is out of date

Every check cell of a solution notebook has the same shape::

    feedback = check("rx", rot_x)         # the learner's feedback: text only, it does not grade
    display(feedback)
    ### BEGIN HIDDEN TESTS
    ...                                   # written by this tool
    ### END HIDDEN TESTS

The hidden region is the grader's, never the learner's kernel's:
``rotlab.grading.preprocessors.GradeOutsideKernel`` removes it before the notebook runs, and
runs it in the grader's own process after ``rotlab.exercises.feedback`` (the
same verdict as the learner's ``check()``) has passed, with the learner's
answers bound to their names: values as plain data, functions as
``RemoteFunction`` handles whose calls go to the learner's kernel and come back
as data. So its hidden inputs and expected values (literals computed here with
rotlab; the maths is stated in a comment beside each) never reach the learner.

Only the "implement" exercises have hidden cases: inputs the learner never
sees, against a function that fits ``check()``'s own inputs and nothing else (a
table of rotlab's results for them). A value exercise is graded by
``feedback()`` alone; its region says so.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

import rotlab  # noqa: E402
from rotlab import Quaternion  # noqa: E402
from make_exercises import strip_hidden_tests  # noqa: E402  (the one reader of the hidden regions)
from rotlab.grading.preprocessors import GUARD  # noqa: E402  (written here, skipped by the grader)

BEGIN, END = "### BEGIN HIDDEN TESTS", "### END HIDDEN TESTS"

# ---------------------------------------------------------------------------
# The shared parts of every hidden region (plain Python, executed in the
# learner's kernel after the learner's code).
# ---------------------------------------------------------------------------

HEADER = """\
# Hidden cases: run by rotlab's grader in its own process, never in the learner's kernel (tools/hidden_tests.py).
# The learner's function is called there through the grader; its results come back as plain data."""

VALUE_ONLY = """\
# Graded by rotlab.exercises.feedback (the check() above), run in the grader's own process on the answer's value."""

PRELUDE = '''\
import sys as _g_sys
_g_type = type
_g_float, _g_int, _g_bool, _g_list, _g_tuple, _g_str, _g_dict = float, int, bool, list, tuple, str, dict'''

NUMBERS = '''\
import math as _g_m
_g_np = _g_sys.modules["numpy"]


def _g_num(x, depth=0):
    """x as nested lists of Python floats (numbers, lists, tuples, numpy arrays and scalars only)."""
    t = _g_type(x)
    if t is _g_float or t is _g_int or t is _g_bool:
        return x + 0.0
    if (t is _g_list or t is _g_tuple) and depth < 4:
        return [_g_num(e, depth + 1) for e in x]
    if t.__module__ == "numpy" and not t.__flags__ & 512 and depth < 4:
        return _g_num(x.tolist(), depth + 1)
    raise TypeError(f"expected numbers, got a {t.__name__}")


def _g_flat(x):
    return [e for row in x for e in _g_flat(row)] if _g_type(x) is _g_list else [x]


def _g_shape(x, shape, what):
    """Nested floats of the given shape ((), (3,), (3, 3), ...), or raise ValueError."""
    v = _g_num(x)
    if shape == ():
        f = _g_flat(v)
        if len(f) != 1:
            raise ValueError(f"{what} should be one number")
        return f[0]
    def ok(y, s):
        if not s:
            return _g_type(y) is _g_float
        return _g_type(y) is _g_list and len(y) == s[0] and all(ok(e, s[1:]) for e in y)
    if not ok(v, shape):
        raise ValueError(f"{what} should have shape {shape}")
    return v


def _g_dist(a, b):
    return max([abs(x - y) for x, y in zip(_g_flat(a), _g_flat(b))] + [0.0])


def _g_mm(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def _g_basic(axis, a):
    c, s = _g_m.cos(a), _g_m.sin(a)
    if axis == "x":
        return [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
    if axis == "y":
        return [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


def _g_euler(angles, seq, degrees):
    """rotlab's convention: upper case intrinsic (R = R1 R2 R3), lower case extrinsic (R = R3 R2 R1)."""
    if (_g_type(seq) is not _g_str or len(seq) != 3 or not (seq.isupper() or seq.islower())
            or any(c not in "xyz" for c in seq.lower()) or seq[0] == seq[1] or seq[1] == seq[2]):
        raise ValueError(f"{seq!r} is not an Euler sequence")
    a = [x * _g_m.pi / 180 if degrees else x for x in angles]
    Ms = [_g_basic(c, x) for c, x in zip(seq.lower(), a)]
    if seq.islower():
        Ms = Ms[::-1]
    return _g_mm(_g_mm(Ms[0], Ms[1]), Ms[2])


def _g_angle(A, B):
    """The rotation angle of A^T B in degrees (0 when A = B)."""
    c = (sum(A[i][j] * B[i][j] for i in range(3) for j in range(3)) - 1) / 2
    return _g_m.acos(max(-1.0, min(1.0, c))) * 180 / _g_m.pi


def _g_degrees_flag(d):
    if _g_type(d) is _g_bool or (_g_type(d) is _g_int and d in (0, 1)):
        return d == 1
    if _g_type(d).__module__ == "numpy" and not _g_type(d).__flags__ & 512:
        return _g_degrees_flag(d.tolist())
    raise ValueError("degrees should be True or False")


def _g_rodrigues(n, a):
    x, y, z = n
    c, s, C = _g_m.cos(a), _g_m.sin(a), 1 - _g_m.cos(a)
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C]]


def _g_hamilton(q, p):
    return [q[0] * p[0] - q[1] * p[1] - q[2] * p[2] - q[3] * p[3],
            q[0] * p[1] + q[1] * p[0] + q[2] * p[3] - q[3] * p[2],
            q[0] * p[2] - q[1] * p[3] + q[2] * p[0] + q[3] * p[1],
            q[0] * p[3] + q[1] * p[2] - q[2] * p[1] + q[3] * p[0]]


def _g_qdist(q, p):
    """How far apart q and p are as rotations (q and -q are the same rotation)."""
    return min(_g_dist(q, p), _g_dist(q, [-e for e in p]))'''

AA_PREFIX = '''\
def _g_aa(res):
    if (_g_type(res) is not _g_tuple and _g_type(res) is not _g_list) or len(res) != 2:
        raise ValueError("return (axis, angle)")
    return [_g_shape(res[0], (3,), "the axis"), _g_shape(res[1], (), "the angle")]
'''


def _lit(x, digits=15) -> str:
    """A Python literal for nested lists of floats."""
    if isinstance(x, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_lit(e, digits) for e in x) + "]"
    v = float(x)
    if abs(v) < 1e-15:
        v = 0.0
    return repr(float(f"{v:.{digits}g}"))


# ---------------------------------------------------------------------------
# One test per check cell (grade_id -> code). Each sets _g_why: "" when the
# answer is right, else the reason (never the expected value).
# ---------------------------------------------------------------------------

def _function_cases(name, forbidden, cases, call, compare, what, shape=None, prefix=""):
    """A function exercise: call the learner's function on hidden inputs and compare.

    ``forbidden`` documents what would stand in for the learner's code; the grader finds stand-ins by what
    ran (rotlab.exercises.recorder, the exercise's ``allow``/``deny``), not by these names.
    """
    lines = [prefix.rstrip("\n")] if prefix else []
    lines += ["_g_why = ''"]
    lines += [
        f"_g_cases = {_cases_lit(cases)}",
        "import warnings as _g_w",
        "for _g_i, (_g_in, _g_exp) in enumerate(_g_cases):",
        "    if _g_why:",
        "        break",
        "    try:",
        "        with _g_w.catch_warnings():",
        "            _g_w.simplefilter('ignore')",
        (f"            _g_out = _g_shape({call}, {shape!r}, {what!r})" if shape is not None else f"            _g_out = {call}"),
        f"        if not ({compare}):",
        f"            _g_why = f'hidden case {{_g_i + 1}} of {{len(_g_cases)}}: wrong result'",
        "    except Exception as _g_e:",
        "        _g_why = f'hidden case {_g_i + 1} of {len(_g_cases)}: {_g_type(_g_e).__name__}: {_g_e}'",
    ]
    return "\n".join(lines)


def _cases_lit(cases) -> str:
    return "[\n" + "".join(f"    {_lit(c)},\n" for c in cases) + "]"


def _tests() -> dict:
    t = {}
    rng = np.random.default_rng(20261216)
    # rx, ry, rz on hidden angles: eqs. 3-5 (expected from rotlab.rx/ry/rz at generation time).
    angles = [0.0, 0.4, -1.3, 2.9, 4.4, -6.0]
    for axis, fname in (("x", "rot_x"), ("y", "rot_y"), ("z", "rot_z")):
        basic = getattr(rotlab, "r" + axis)
        cases = [[a, basic(a)] for a in angles]
        forbidden = {"rx", "ry", "rz", "axis_angle_to_matrix", "axis_angle_to_matrix_via_basis", "euler_to_matrix",
                     "camera_matrix", "Quaternion", "from_axis_angle", "from_euler", "from_rotvec", "to_matrix",
                     "as_matrix", "Rotation"}
        t[f"r{axis}-check"] = (f"# R{axis}(a) of eq. {3 + 'xyz'.index(axis)} for hidden angles a (radians).\n"
                               + _function_cases(fname, forbidden, cases, f"{fname}(_g_in)",
                                                 "_g_dist(_g_out, _g_exp) <= 1e-6", "the matrix", shape=(3, 3)))

    # camera-angles on hidden E(h, p, r), |p| < 90 degrees: the triple is unique up to 2 pi in h and r.
    hpr = [[0.3, -0.5, 1.1], [-2.6, 1.2, 0.4], [1.9, 0.05, -3.0], [3.0, -1.45, 2.2], [-0.7, 0.9, -1.8]]
    cases = [[rotlab.camera_matrix(*a), a] for a in hpr]
    t["camera-angles-check"] = ("# E(h, p, r) = Rz(r) Rx(p) Ry(h) for hidden (h, p, r) with |p| < pi/2: the angles returned must rebuild E.\n"
                                + _function_cases("camera_angles", {"camera_angles", "matrix_to_euler", "to_euler",
                                                                    "as_euler", "Rotation", "Quaternion", "from_matrix"},
                                                  cases, "camera_angles(_g_np.array(_g_in))",
                                                  # as rotations, as check() compares them: the other branch passes too
                                                  "_g_dist(_g_euler(_g_out, 'yxz', False), _g_in) <= 1e-6",
                                                  "(h, p, r)", shape=(3,)))

    # complete-basis: rows r, s, t orthonormal, right-handed (t = r x s), first row r, for hidden unit r.
    rs = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.6, -0.8, 0.0], [-0.36, 0.48, 0.8], [1 / 3, -2 / 3, 2 / 3],
          list(np.array([0.01, 1.0, -0.02]) / np.linalg.norm([0.01, 1.0, -0.02]))]
    cases = [[r, r] for r in rs]
    ortho = ("_g_dist(_g_out[0], _g_exp) <= 1e-6 and _g_dist(_g_mm(_g_out, [list(c) for c in zip(*_g_out)]), "
             "[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]) <= 1e-6 and "
             "_g_dist([_g_out[0][1] * _g_out[1][2] - _g_out[0][2] * _g_out[1][1], _g_out[0][2] * _g_out[1][0] - _g_out[0][0] * _g_out[1][2], "
             "_g_out[0][0] * _g_out[1][1] - _g_out[0][1] * _g_out[1][0]], _g_out[2]) <= 1e-6")
    t["complete-basis-check"] = ("# For hidden unit r: rows r, s, t with M M^T = I, first row r and t = r x s (right-handed).\n"
                                 + _function_cases("complete_basis", {"complete_basis", "axis_angle_to_matrix_via_basis",
                                                                      "Quaternion", "Rotation", "null_space", "orth"},
                                                   cases, "complete_basis(_g_np.array(_g_in))", ortho, "M", shape=(3, 3)))

    # axis-rotation: Rodrigues' matrix (rotlab.axis_angle_to_matrix) for hidden unit axes and angles.
    aa = [([0.0, 0.0, 1.0], 0.8), ([0.6, 0.0, -0.8], -2.2), ([1 / 3, 2 / 3, 2 / 3], 3.1), ([-0.48, 0.36, 0.8], 0.05),
          ([0.0, 1.0, 0.0], 5.0)]
    cases = [[[n, a], rotlab.axis_angle_to_matrix(n, a)] for n, a in aa]
    t["axis-rotation-check"] = ("# Rodrigues: R = cos(a) I + (1 - cos a) r r^T + sin(a) [r]x for hidden unit r and angle a (radians).\n"
                                + _function_cases("axis_rotation", {"axis_angle_to_matrix", "axis_angle_to_matrix_via_basis",
                                                                    "from_axis_angle", "from_rotvec", "Rotation", "to_matrix",
                                                                    "as_matrix", "expm"},
                                                  cases, "axis_rotation(_g_np.array(_g_in[0]), _g_in[1])",
                                                  "_g_dist(_g_out, _g_exp) <= 1e-6", "the matrix", shape=(3, 3)))

    # axis-angle: the learner's (axis, angle) must rebuild hidden matrices (incl. 180 degrees and a small angle).
    aa = [([0.0, 0.6, 0.8], 1.2), ([2 / 3, -1 / 3, 2 / 3], np.pi), ([1.0, 0.0, 0.0], 0.01), ([-0.36, 0.48, -0.8], 2.5),
          ([0.0, 0.0, 1.0], -0.7)]
    cases = [[rotlab.axis_angle_to_matrix(n, a), rotlab.axis_angle_to_matrix(n, a)] for n, a in aa]
    t["axis-angle-check"] = ("# For hidden R (one of 180 degrees): the returned unit axis n and angle a must rebuild R by Rodrigues.\n"
                             + _function_cases("axis_angle", {"matrix_to_axis_angle", "to_axis_angle", "as_rotvec", "Rotation",
                                                              "Quaternion", "from_matrix", "logm"},
                                               cases, "_g_aa(axis_angle(_g_np.array(_g_in)))",
                                               "abs(sum(e * e for e in _g_out[0]) - 1) <= 1e-6 and _g_dist(_g_rodrigues(_g_out[0], _g_out[1]), _g_exp) <= 1e-6",
                                               "(axis, angle)", shape=None, prefix=AA_PREFIX))

    # hamilton-product on hidden quaternion pairs (not unit): eqs. 23-27; i j = k is among them.
    pairs = [([0.0, 1, 0, 0], [0.0, 0, 1, 0]), ([1.0, 2, 0, 1], [0.0, 1, 3, -1]), ([0.5, -1.5, 2, 0.25], [-2.0, 0.5, 1, 3]),
             ([3.0, 0, 0, 0], [0.1, 0.2, 0.3, 0.4]), ([-0.7, 0.1, -0.4, 0.9], [0.3, -0.8, 0.2, 0.6])]
    cases = [[[q, p], (Quaternion(q) * Quaternion(p)).array] for q, p in pairs]
    t["hamilton-product-check"] = ("# q p = (qs ps - qv.pv, qv x pv + ps qv + qs pv) (eqs. 23-27) for hidden q, p; (0,1,0,0)(0,0,1,0) = (0,0,0,1).\n"
                                   + _function_cases("hamilton", {"Quaternion", "Rotation", "__mul__", "quaternion_multiply", "hamilton_product"},
                                                     cases, "hamilton(_g_np.array(_g_in[0]), _g_np.array(_g_in[1]))",
                                                     "_g_dist(_g_out, _g_exp) <= 1e-6", "the product", shape=(4,)))

    # quaternion-inverse: q* / |q|^2 for hidden non-unit q.
    qs = [[1.0, 0, 0, 0], [0.0, 2, 0, 0], [1.0, 2, 3, 4], [-0.5, 0.1, 0.7, -0.2], [3.0, -1, 0.5, 2]]
    cases = [[q, Quaternion(q).inv().array] for q in qs]
    t["quaternion-inverse-check"] = ("# q^-1 = q* / n(q)^2 (eq. 31) for hidden q, unit or not.\n"
                                     + _function_cases("inverse", {"Quaternion", "inv", "Rotation", "inverse", "conj", "pinv"},
                                                       cases, "inverse(_g_np.array(_g_in))",
                                                       "_g_dist(_g_out, _g_exp) <= 1e-6", "the inverse", shape=(4,)))

    # rotate-vector: q (0, v) q* for hidden unit q and v (expected from the rotation matrix of q).
    qv = [(Quaternion.from_axis_angle([1, 2, 2], 1.1), [0.5, -2.0, 1.0]), (Quaternion.from_axis_angle([0, 0, 1], np.pi / 2), [1.0, 0, 0]),
          (Quaternion.from_axis_angle([-3, 1, 0.5], -2.4), [0.0, 1.5, -0.3]), (-Quaternion.from_axis_angle([1, 0, 0], 0.3), [2.0, 1.0, 0.0])]
    cases = [[[q.array, v], q.to_matrix() @ np.array(v)] for q, v in qv]
    t["rotate-vector-check"] = ("# v' = R(q) v, the vector part of q (0, v) q* (eq. 37), for hidden unit q and v.\n"
                                + _function_cases("rotate", {"Quaternion", "rotate", "to_matrix", "Rotation", "apply",
                                                             "quaternion_to_matrix", "as_matrix"},
                                                  cases, "rotate(_g_np.array(_g_in[0]), _g_np.array(_g_in[1]))",
                                                  "_g_dist(_g_out, _g_exp) <= 1e-6", "the vector", shape=(3,)))

    # two-vectors: unit q with q s q* = t and |w| = cos(angle(s, t)/2) (the shortest rotation), for hidden pairs
    # incl. parallel, antiparallel and nearly antiparallel.
    def unit(v):
        v = np.asarray(v, dtype=float)
        return v / np.linalg.norm(v)
    st = [([1, 0, 0], [0, 1, 0]), ([0, 0, 1], [0, 0, -1]), ([1, 1, 1], [-1, -1, -1]), ([0.6, 0.8, 0], [0.6, 0.8, 0]),
          ([1, 2, 3], [-2, 0.5, 1]), ([0, 1, 0], [1e-7, -1, 0]), ([0.36, 0.48, 0.8], [-0.8, 0.6, 0.0])]
    cases = [[[unit(s), unit(t_)], [unit(t_), np.cos(np.arccos(np.clip(unit(s) @ unit(t_), -1, 1)) / 2)]] for s, t_ in st]
    t["two-vectors-check"] = ("# For hidden unit s, t: the unit q must take s onto t (q (0, s) q*) with |w| = cos(angle(s, t)/2), the shortest turn.\n"
                              + _function_cases("rotation_between", {"from_two_vectors", "align_vectors", "Rotation", "from_matrix",
                                                                     "from_rotvec"},
                                                cases, "rotation_between(_g_np.array(_g_in[0]), _g_np.array(_g_in[1]))",
                                                "abs(sum(e * e for e in _g_out) - 1) <= 1e-6 and _g_dist(_g_hamilton(_g_hamilton(_g_out, [0.0] + _g_in[0]), "
                                                "[_g_out[0], -_g_out[1], -_g_out[2], -_g_out[3]])[1:], _g_exp[0]) <= 1e-6 and abs(abs(_g_out[0]) - _g_exp[1]) <= 1e-6",
                                                "the quaternion", shape=(4,)))

    # slerp: q1 (q1^-1 q2)^t the short way, for hidden keys incl. equal, opposite (q2 = -q1) and nearly equal.
    q1s = [Quaternion.from_axis_angle([1, 0, 0], 0.4), Quaternion.from_axis_angle([0, 1, 1], 2.0),
           Quaternion.from_axis_angle([1, -2, 0.5], -1.0), Quaternion.from_axis_angle([0, 0, 1], 3.0)]
    q2s = [Quaternion.from_axis_angle([0, 0, 1], 1.7), q1s[1], -q1s[2], q1s[3] * Quaternion.from_axis_angle([1, 1, 0], 1e-6)]
    q2s.append(-Quaternion.from_axis_angle([2, 1, -1], 2.5))
    q1s.append(Quaternion.from_axis_angle([0.3, 1, 0], 1.0))
    cases = []
    for q1, q2 in zip(q1s, q2s):
        for tt in (0.0, 0.3, 0.75, 1.0):
            cases.append([[q1.array, q2.array, tt], rotlab.slerp(q1, q2, tt).array])
    t["slerp-check"] = ("# slerp(q1, q2, t) = q1 (q1^-1 q2)^t, the short way (q2 -> -q2 when q1.q2 < 0), for hidden keys and t;\n"
                        "# equal keys, q2 = -q1 and nearly equal keys included. The result is compared as a rotation (q or -q).\n"
                        + _function_cases("slerp", {"slerp", "Slerp", "QuaternionSpline", "nlerp"},
                                          cases, "slerp(_g_np.array(_g_in[0]), _g_np.array(_g_in[1]), _g_in[2])",
                                          "_g_qdist(_g_out, _g_exp) <= 1e-6 and abs(sum(e * e for e in _g_out) - 1) <= 1e-6",
                                          "the quaternion", shape=(4,)))

    # keyframes: hidden times and keys; at key times the keys; in between piecewise slerp (short way) or
    # a spline through the keys (values of rotlab.QuaternionSpline), as the task allows; rotlab.slerp may
    # do the slerping, rotlab.QuaternionSpline standing in for the whole animate() earns nothing.
    times = [0.0, 0.5, 2.0, 2.5, 4.0]
    keys = Quaternion.from_axis_angle(rng.normal(size=(5, 3)), rng.uniform(0.5, 2.5, size=5)).array.copy()
    keys[2] *= -1  # a key on the other side: the short way must flip it
    spline = rotlab.QuaternionSpline(np.array(times), keys)
    cases = []
    for tt in (0.0, 0.2, 0.5, 1.1, 2.0, 2.3, 3.4, 4.0):
        i = int(min(np.searchsorted(times, tt, side="right") - 1, len(times) - 2))
        u = (tt - times[i]) / (times[i + 1] - times[i])
        cases.append([tt, [Quaternion(rotlab.slerp(keys[i], keys[i + 1], u)).array, Quaternion(spline(tt)).array]])
    t["keyframes-check"] = (f"# Hidden times and keys; at time t the orientation is piecewise slerp between the keys around t (short way),\n"
                            f"# or a spline through the keys (the task accepts both; not rotlab.QuaternionSpline itself). Expected: both, from rotlab.\n"
                            f"_g_times, _g_keys = {_lit(times)}, {_lit(keys)}\n"
                            + _function_cases("animate", {"QuaternionSpline"}, cases,
                                              "animate(_g_np.array(_g_times), _g_np.array(_g_keys), _g_in)",
                                              "min(_g_qdist(_g_out, _g_exp[0]), _g_qdist(_g_out, _g_exp[1])) <= 1e-6",
                                              "the quaternion", shape=(4,)))
    return t


def _needed(pieces: list, code: str) -> list:
    """The helper pieces (top-level blocks of NUMBERS) that code uses, directly or through another helper."""
    names = [re.match(r"(?:def )?(_g_\w+)", p).group(1) for p in pieces]
    used, todo = set(), [code]
    while todo:
        text = todo.pop()
        for name, piece in zip(names, pieces):
            if name not in used and re.search(rf"\b{name}\b", text):
                used.add(name)
                todo.append(piece)
    return [p for n, p in zip(names, pieces) if n in used]


def hidden_region(grade_id: str, tests: dict) -> str:
    """The region: the guard (for a kernel that plain nbgrader autogrades), then the grader's code."""
    guard = "\n".join(GUARD)
    if grade_id not in tests:
        return guard + "\n" + VALUE_ONLY
    body = tests[grade_id].rstrip("\n")
    head, *pieces = NUMBERS.split("\n\n\n")
    parts = [guard, HEADER, PRELUDE, head, *_needed(pieces, body), body]
    return "\n".join(parts)


def visible_part(source: str) -> str:
    """The check cell without its hidden region and without a trailing display (which goes before the region)."""
    lines = [l for l in strip_hidden_tests(source).split("\n") if l.strip()]
    if "display(feedback)" not in lines:
        lines.append("display(feedback)")
    return "\n".join(lines)


def updated_notebooks() -> dict:
    import nbformat  # here, not at the top: the tests load this tool, and nbformat takes about 3 s to import

    tests = _tests()
    out = {}
    for path in sorted(SOLUTIONS.glob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            meta = cell.metadata.get("nbgrader", {})
            if meta.get("grade") and cell.cell_type == "code":
                gid = meta["grade_id"]
                cell.source = f"{visible_part(cell.source)}\n{BEGIN}\n{hidden_region(gid, tests)}\n{END}"
        out[path] = nbformat.writes(nb) + "\n"
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="do not write; fail if a hidden region is out of date")
    args = parser.parse_args(argv)
    stale = []
    for path, text in updated_notebooks().items():
        if path.read_text(encoding="utf-8") != text:
            stale.append(path)
            if not args.check:
                path.write_text(text, encoding="utf-8")
    for p in stale:
        print(("out of date: " if args.check else "wrote ") + str(p.relative_to(ROOT)))
    return 1 if (stale and args.check) else 0


if __name__ == "__main__":
    sys.exit(main())
