"""Write the graded hidden tests into the check cells of ``solutions/*.ipynb``.

    .venv/bin/python tools/hidden_tests.py            # rewrite the hidden regions
    .venv/bin/python tools/hidden_tests.py --check    # exit 1 if a region is out of date

Every check cell of a solution notebook has the same shape::

    feedback = check("rx", rot_x)         # the learner's feedback: text only, it does not grade
    display(feedback)
    ### BEGIN HIDDEN TESTS
    ...                                   # written by this tool
    ### END HIDDEN TESTS

The hidden region carries its own evidence, so that nothing the learner can
import and rebind earns points:

* **Hidden inputs and expected values, as literals.** This tool computes them
  once, here, with rotlab (the maths is stated in a comment beside each
  exercise below and in the generated region); the region compares the
  learner's answer with them using plain Python only: literal-derived types,
  arithmetic, loops, ``math`` (whose functions are checked to be the C
  originals). No ``numpy.allclose``, nothing from rotlab, not
  ``rotlab.exercises.check``.
* **An integrity check first.** If the notebook rebound attributes of
  ``builtins``, ``math``, ``numpy`` or rotlab (functions whose code does not
  come from the library's files, mock objects), shadowed a builtin name the
  test uses, or replaced an entry of ``sys.modules``, the cell prints
  ``rotlab integrity: ...`` and fails (no points). With the course
  configuration (``tools/make_course.py``), ``rotlab.grading.FlagTampering``
  then marks the notebook "needs manual grade" in the gradebook.
* **No stand-ins.** For an "implement" exercise, the learner's function must
  not be rotlab's or scipy's function (or a wrapper that calls the library
  function that solves the exercise): such an answer gets 0 points.

The assertion message starts with the learner's feedback text, so that the
explanation reaches ``nbgrader generate_feedback`` and the formgrader.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import nbformat
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SOLUTIONS = ROOT / "solutions"
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

import rotlab  # noqa: E402
from rotlab import Quaternion  # noqa: E402
from rotlab.exercises import TYPED_DEGREES  # noqa: E402
from rotlab.grading import MARKER  # noqa: E402  (written here, read by FlagTampering)
from make_exercises import strip_hidden_tests  # noqa: E402  (the one reader of the hidden regions)

BEGIN, END = "### BEGIN HIDDEN TESTS", "### END HIDDEN TESTS"

# ---------------------------------------------------------------------------
# The shared parts of every hidden region (plain Python, executed in the
# learner's kernel after the learner's code).
# ---------------------------------------------------------------------------

HEADER = """\
# Graded here, in plain Python, on inputs the learner never sees (written by tools/hidden_tests.py).
# rotlab's check() above gives the learner's feedback; it does not grade."""

INTEGRITY = '''\
import sys as _g_sys
_g_type = ().__class__.__class__
_g_fn, _g_cfn = (lambda: 0).__class__, [].append.__class__
_g_float, _g_int, _g_bool, _g_list, _g_tuple, _g_str, _g_dict = (
    (0.0).__class__, (0).__class__, True.__class__, [].__class__, ().__class__, "".__class__, {}.__class__)
_g_ns = (lambda: 0).__globals__
_G_BUILTINS = ("abs", "len", "range", "zip", "enumerate", "list", "min", "max", "sum", "getattr", "hasattr", "print",
               "iter", "next", "callable", "sorted", "any", "all", "repr", "isinstance", "__import__",
               "AssertionError", "Exception", "TypeError", "ValueError")
_G_MATH = ("sqrt", "cos", "sin", "acos", "atan2", "pi", "isfinite")


def _g_tampered():
    found = []
    mods = _g_sys.modules
    bi, ma = mods.get("builtins"), mods.get("math")
    if _g_type(bi) is not _g_type(_g_sys) or _g_ns.get("__builtins__", bi) is not bi:
        return ["builtins is replaced"]
    for n in _G_BUILTINS:
        o = bi.__dict__.get(n)
        if n in _g_ns:
            found.append(f"the notebook defines its own {n}")
        if _g_type(o) is _g_cfn:
            ok = o.__self__ is bi and o.__name__ == n
        else:
            ok = _g_type(o) is _g_type and o.__module__ == "builtins" and o.__name__ == n and not o.__flags__ & 512
        if not ok:
            found.append(f"builtins.{n} is rebound")
    if _g_type(ma) is not _g_type(_g_sys) or ma.__name__ != "math":
        found.append("sys.modules['math'] is replaced")
    else:
        for n in _G_MATH:
            o = ma.__dict__.get(n)
            if n == "pi":
                ok = _g_type(o) is _g_float and o == 3.141592653589793
            else:
                ok = _g_type(o) is _g_cfn and o.__self__ is ma and o.__name__ == n
            if not ok:
                found.append(f"math.{n} is rebound")
    roots = {}
    for pkg in ("numpy", "rotlab"):
        m = mods.get(pkg)
        f = getattr(m, "__file__", None)
        if _g_type(m) is not _g_type(_g_sys) or m.__name__ != pkg or _g_type(f) is not _g_str:
            found.append(f"sys.modules[{pkg!r}] is replaced")
        else:
            roots[pkg] = f.replace("\\\\", "/").rpartition("/")[0] + "/"
    std = getattr(mods.get("contextlib"), "__file__", "").replace("\\\\", "/").rpartition("/")[0] + "/"
    for key, m in [(k, v) for k, v in mods.items() if k == "numpy" or k == "rotlab" or k.startswith("rotlab.")]:
        root = roots.get(key.partition(".")[0])
        if root is None:
            continue
        if _g_type(m) is not _g_type(_g_sys) or m.__name__ != key:
            found.append(f"sys.modules[{key!r}] is replaced")
            continue
        values = [(key + "." + n, v) for n, v in m.__dict__.items()]
        for n, v in [(n, v) for n, v in values if _g_type(v) is _g_type and v.__module__ == key]:
            generated = "__dataclass_fields__" in v.__dict__  # dataclass methods are compiled from "<string>"
            for a, w in v.__dict__.items():
                w = getattr(w, "__func__", getattr(w, "fget", w))
                if not (generated and _g_type(w) is _g_fn and w.__code__.co_filename == "<string>"
                        and w.__qualname__.startswith(v.__qualname__ + ".")):
                    values.append((n + "." + a, w))
        for n, v in values:
            code = getattr(v, "__code__", None) if _g_type(v) is _g_fn else None
            if code is not None:
                f = code.co_filename.replace("\\\\", "/")
                if not (f.startswith(root) or (std != "/" and f.startswith(std))):
                    found.append(f"{n} is rebound (to code from {code.co_filename})")
            elif _g_type(v).__module__ in ("__main__", "unittest.mock"):
                found.append(f"{n} is rebound (to a {_g_type(v).__name__})")
    return found


_g_found = _g_tampered()
if _g_found:
    print("''' + MARKER + ''' " + "; ".join(_g_found[:5]) + ". This notebook needs manual grading.")
    raise AssertionError("''' + MARKER + ''' the notebook changes the library or Python itself: " + "; ".join(_g_found[:5]))'''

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

STANDIN = '''\
_G_LIBS = ("rotlab", "scipy")


def _g_lib(o):
    m = getattr(o, "__module__", None) if _g_type(o) is not _g_type(_g_sys) else getattr(o, "__name__", None)
    return _g_type(m) is _g_str and m.partition(".")[0] in _G_LIBS


def _g_standin(f, forbidden, depth=0):
    """Is f rotlab's/scipy's own function, or does it call the library function that solves the exercise?"""
    if depth > 6:
        return False
    inner = getattr(f, "func", None)  # functools.partial
    if inner is not None and _g_type(f).__module__ == "functools":
        return _g_standin(inner, forbidden, depth + 1)
    if _g_type(f) is not _g_fn:
        return _g_lib(f) or _g_lib(_g_type(f)) or _g_standin(getattr(_g_type(f), "__call__", None), forbidden, depth + 1)
    if _g_lib(f):
        return True
    names, todo = [], [f.__code__]
    while todo:
        c = todo.pop()
        names += list(c.co_names) + list(c.co_freevars)
        todo += [k for k in c.co_consts if _g_type(k) is _g_type(f.__code__)]
    objects = [f.__globals__.get(n) for n in names]
    objects += [cell.cell_contents for cell in (f.__closure__ or ()) if cell.cell_contents is not f]
    libs = [o for o in objects if _g_lib(o)]
    for n in names:
        if n in forbidden and any(getattr(o, "__name__", None) == n or hasattr(o, n) for o in libs):
            return True
    return any(_g_standin(o, forbidden, depth + 1) for o in objects
               if o is not f and (_g_type(o) is _g_fn or _g_type(o).__module__ == "functools") and not _g_lib(o))'''

FOOTER = '''\
assert not _g_why, f"{feedback}\\n[graded] {_g_why}"'''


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

def _function_cases(name, forbidden, cases, call, compare, what, shape=None, standin=True, prefix=""):
    """A function exercise: call the learner's function on hidden inputs and compare."""
    lines = [prefix.rstrip("\n")] if prefix else []
    lines += ["_g_why = ''"]
    if standin:
        lines += [
            f"if _g_standin({name}, {tuple(sorted(forbidden))!r}):",
            "    _g_why = 'this is rotlab\\'s (or scipy\\'s) own function standing in for yours: implement it yourself'"]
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
    # Typed-in angles: the checker's bound (rotlab.exercises.TYPED_DEGREES), so that an answer the
    # learner's feedback accepts also earns the points, and validate and the grade agree.
    TOL = repr(TYPED_DEGREES)

    # lerp-leaves-so3: M = (I + Rz(120))/2; its xy block is [[1/4, -sqrt(3)/4], [sqrt(3)/4, 1/4]],
    # det M = 1/16 + 3/16 = 1/4 (the z entry is 1). Typed in: +-5e-3.
    det = float(np.linalg.det((np.eye(3) + rotlab.rz(120, degrees=True)) / 2))
    t["lerp-leaves-so3-check"] = f"""\
# det M with M = (I + Rz(120 deg))/2: xy block [[1/4, -sqrt(3)/4], [sqrt(3)/4, 1/4]], det = 1/16 + 3/16 = 1/4.
try:
    _g_v = _g_shape(det_M, (), "det_M")
    _g_why = "" if abs(_g_v - {_lit(det)}) <= 5e-3 else "det_M is not the determinant of M"
except Exception as _g_e:
    _g_why = f"{{_g_type(_g_e).__name__}}: {{_g_e}}"
"""

    # classify-matrices: A = Rz(90) (rotation), B swaps x and y (det -1), C is a shear, D = -I (det -1),
    # E = Ry(acos 0.6) (rotation), F = 2 I (F^T F = 4 I).
    classes = {"A": "rotation", "B": "reflection", "C": "not orthogonal", "D": "reflection",
               "E": "rotation", "F": "not orthogonal"}
    t["classify-matrices-check"] = f"""\
# A = Rz(90): rotation; B swaps x, y (det -1): reflection; C shear: not orthogonal; D = -I (det -1): reflection;
# E = Ry(acos 0.6): rotation; F = 2 I (F^T F = 4 I): not orthogonal.
_g_exp = {classes!r}
_g_why = ""
if _g_type(classes) is not _g_dict:
    _g_why = "classes should be a dict"
else:
    _g_bad = [k for k in _g_exp if _g_type(classes.get(k)) is not _g_str or classes.get(k).strip().lower() != _g_exp[k]]
    if _g_bad:
        _g_why = f"{{len(_g_bad)}} of 6 wrong"
"""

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

    # composition-order: first Rx(90), then Rz(90): R = Rz(90) Rx(90) = [[0,0,1],[1,0,0],[0,1,0]].
    t["composition-order-check"] = """\
# First Rx(90 deg), then Rz(90 deg): R = Rz(90) Rx(90) = [[0, 0, 1], [1, 0, 0], [0, 1, 0]] (e_x -> e_y, e_y -> e_z).
try:
    _g_v = _g_shape(R_xz, (3, 3), "R_xz")
    _g_why = "" if _g_dist(_g_v, [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]) <= 5e-3 else "R_xz is not that rotation"
except Exception as _g_e:
    _g_why = f"{_g_type(_g_e).__name__}: {_g_e}"
"""

    # euler-80: rebuild the learner's angles in their sequence, compare with R80 (Rodrigues), within the
    # checker's bound for typed angles (TYPED_DEGREES = 0.15 degrees): one-decimal rounding of three angles
    # moves the rotation by at most 3 x 0.05 degrees, a 1-degree slip by ~1. Graded and self-paced agree.
    R80 = rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True)
    r80 = f"""\
# R80 = Rodrigues' formula for 80 degrees about (1, 1, 1)/sqrt(3): R = c I + (1 - c) n n^T + s [n]x,
# c = cos 80, s = sin 80, n n^T = 1/3 (all ones); so the diagonal is c + (1 - c)/3, off-diagonal (1 - c)/3 -+ s/sqrt(3).
_g_R80 = {_lit(R80)}
"""
    for gid, ang, seq, deg, classic in (("euler-80-check", "angles", "seq", "degrees", False),
                                        ("euler-80-classic-check", "classic_angles", "classic_seq", "classic_degrees", True)):
        extra = ("\nif not _g_why and classic_seq[0].lower() != classic_seq[2].lower():\n"
                 "    _g_why = 'a classic Euler sequence has the same first and third axis'\n") if classic else ""
        t[gid] = r80 + f"""\
# The learner's angles, rebuilt in their sequence (rotlab's convention), must be within {TOL} degrees of R80:
# one-decimal rounding moves the rotation by at most 3 x 0.05 degrees, a 1-degree slip in one angle by ~1.
try:
    _g_v = _g_shape({ang}, (3,), "the angles")
    _g_off = _g_angle(_g_euler(_g_v, {seq}, _g_degrees_flag({deg})), _g_R80)
    _g_why = "" if _g_off <= {TOL} else f"the angles rebuild a rotation {{_g_off:.1f}} degrees away from the 80-degree one"
except Exception as _g_e:
    _g_why = f"{{_g_type(_g_e).__name__}}: {{_g_e}}"{extra}
"""

    t["euler-80-other-check"] = r80 + """\
# The second camera triple: E(h, p, r) = Rz(r) Rx(p) Ry(h) (extrinsic 'yxz', degrees) must rebuild R80
# with the pitch beyond 90 degrees (wrapped to (-180, 180]).
try:
    _g_v = _g_shape(other_angles, (3,), "other_angles")
    _g_off = _g_angle(_g_euler(_g_v, "yxz", True), _g_R80)
    _g_p = (_g_v[1] + 180) % 360 - 180
    if _g_off > _G_TOL:
        _g_why = f"the angles rebuild a rotation {_g_off:.2f} degrees away from the 80-degree one"
    elif abs(_g_p) <= 90.5:
        _g_why = "that is the first triple again: the pitch must lie beyond 90 degrees"
    else:
        _g_why = ""
except Exception as _g_e:
    _g_why = f"{_g_type(_g_e).__name__}: {_g_e}"
""".replace("_G_TOL", TOL)

    # camera-angles on hidden E(h, p, r), |p| < 90 degrees: the triple is unique up to 2 pi in h and r.
    hpr = [[0.3, -0.5, 1.1], [-2.6, 1.2, 0.4], [1.9, 0.05, -3.0], [3.0, -1.45, 2.2], [-0.7, 0.9, -1.8]]
    cases = [[rotlab.camera_matrix(*a), a] for a in hpr]
    t["camera-angles-check"] = ("# E(h, p, r) = Rz(r) Rx(p) Ry(h) for hidden (h, p, r) with |p| < pi/2: eqs. 8-10 give them back (mod 2 pi).\n"
                                + _function_cases("camera_angles", {"camera_angles", "matrix_to_euler", "to_euler",
                                                                    "as_euler", "Rotation", "Quaternion", "from_matrix"},
                                                  cases, "camera_angles(_g_np.array(_g_in))",
                                                  "max(abs((a - b + _g_m.pi) % (2 * _g_m.pi) - _g_m.pi) for a, b in zip(_g_out, _g_exp)) <= 1e-6",
                                                  "(h, p, r)", shape=(3,)))

    # gimbal-lock: E(h, 90, r) = Rz(h + r) Rx(90): the same matrix as E(30, 90, 0) iff h + r = 30 (mod 360).
    t["gimbal-lock-check"] = """\
# E(h, 90, r) = Rz(h + r) Rx(90): equal to E(30, 90, 0) iff h + r = 30 (mod 360); the head must differ from 30.
try:
    _g_v = _g_shape(gimbal_angles, (3,), "gimbal_angles")
    _g_off = _g_angle(_g_euler(_g_v, "yxz", True), _g_euler([30.0, 90.0, 0.0], "yxz", True))
    if abs(_g_v[1] - 90) > 0.5:
        _g_why = "the pitch should be 90 degrees"
    elif _g_off > _G_TOL:
        _g_why = f"E(h, 90, r) is {_g_off:.2f} degrees away from E(30, 90, 0)"
    elif abs((_g_v[0] - 30 + 180) % 360 - 180) < 1:
        _g_why = "the head angle must differ from 30 degrees"
    else:
        _g_why = ""
except Exception as _g_e:
    _g_why = f"{_g_type(_g_e).__name__}: {_g_e}"
""".replace("_G_TOL", TOL)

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

    # non-commutative: q p - p q = (0, 2 qv x pv) with qv = (2, 0, 1), pv = (1, 3, -1): 2 (-3, 3, 6) = (-6, 6, 12).
    t["non-commutative-check"] = """\
# q p - p q = (0, 2 qv x pv); qv = (2, 0, 1), pv = (1, 3, -1): qv x pv = (0*(-1) - 1*3, 1*1 - 2*(-1), 2*3 - 0*1) = (-3, 3, 6).
try:
    _g_v = _g_shape(difference, (4,), "difference")
    _g_why = "" if _g_dist(_g_v, [0.0, -6.0, 6.0, 12.0]) <= 5e-3 else "difference is not q p - p q"
except Exception as _g_e:
    _g_why = f"{_g_type(_g_e).__name__}: {_g_e}"
"""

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

    # slerp-speed: slerp from 1 to 120 degrees about (1, 2, 3) in 10 equal steps: each step 12 degrees = 2 pi / 30 rad.
    t["slerp-speed-check"] = f"""\
# Slerp from 1 to 120 degrees about (1, 2, 3) in 10 equal steps of t: each step turns by 12 degrees = 2 pi / 30 rad.
try:
    _g_v = _g_shape(steps, (10,), "steps")
    _g_why = "" if _g_dist(_g_v, [{_lit(2 * np.pi / 30)}] * 10) <= 5e-3 else "steps are not the ten slerp step angles in radians"
except Exception as _g_e:
    _g_why = f"{{_g_type(_g_e).__name__}}: {{_g_e}}"
"""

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
    body = tests[grade_id].rstrip("\n")
    if "_g_standin(" in body:     # a function exercise: the stand-in detector goes first
        body = STANDIN + "\n\n\n" + body
    head, *pieces = NUMBERS.split("\n\n\n")
    parts = [HEADER, INTEGRITY, head, *_needed(pieces, body), body, FOOTER]
    return "\n".join(parts)


def visible_part(source: str) -> str:
    """The check cell without its hidden region and without a trailing display (which goes before the region)."""
    lines = [l for l in strip_hidden_tests(source).split("\n") if l.strip()]
    if "display(feedback)" not in lines:
        lines.append("display(feedback)")
    return "\n".join(lines)


def updated_notebooks() -> dict:
    tests = _tests()
    out = {}
    for path in sorted(SOLUTIONS.glob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            meta = cell.metadata.get("nbgrader", {})
            if meta.get("grade") and cell.cell_type == "code":
                gid = meta["grade_id"]
                if gid not in tests:
                    raise KeyError(f"{path.name}: no hidden test for check cell {gid}")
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
