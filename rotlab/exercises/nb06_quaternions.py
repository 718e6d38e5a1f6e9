"""Notebook 6, quaternions: the Hamilton product, q p - p q, the inverse, rotating a vector, the rotation between two vectors.

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine.exercise` under the notebook's name.
"""

from __future__ import annotations

import math

import numpy as np

from rotlab import Quaternion

from .boxes import fmt, fmt_degrees
from .engine import exercise
from .tolerances import COMPUTED_ATOL, typed_close, typed_miss, typed_near
from .toolkit import (
    Wrong,
    as_array,
    call,
    case,
    close,
    diagnose,
    holds_on_all,
    require_function,
    require_value,
    same_q,
    unit,
    unit_q,
)

NOTEBOOK = "06_quaternions"

def _hamilton(q, p):
    return (Quaternion(q) * Quaternion(p)).array


_PRODUCT_CASES = [
    (([0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]), "for q = i, p = j"),
    (([1.0, 2.0, 3.0, 4.0], [5.0, 6.0, 7.0, 8.0]), "for q = (1, 2, 3, 4), p = (5, 6, 7, 8)"),
    (([0.5, -1.0, 0.0, 2.0], [-1.5, 0.25, 3.0, -0.5]), "for q = (0.5, -1, 0, 2), p = (-1.5, 0.25, 3, -0.5)"),
    # unit quaternions whose product uses every decimal (the products above have at most four, so a
    # function that rounds its result passed them)
    ((list(Quaternion.from_axis_angle([1.0, 2.0, 3.0], 1.0).array), list(Quaternion.from_axis_angle([0.0, 1.0, -1.0], 2.0).array)),
     "for q = 1 rad about (1, 2, 3)/|(1, 2, 3)|, p = 2 rad about (0, 1, -1)/sqrt(2)"),
]


def _xyzw_product(q, p):
    """The product as if the arrays were scalar-last (x, y, z, w)."""
    q, p = np.asarray(q), np.asarray(p)
    r = _hamilton(np.r_[q[3], q[:3]], np.r_[p[3], p[:3]])
    return np.r_[r[1:], r[0]]


@exercise(
    "hamilton-product", NOTEBOOK, "function",
    "Implement the Hamilton product (eqs. 23-27)",
    nudges=[
        "Split each quaternion into its scalar part (the first number) and its vector part (the other three).",
        "Eq. 27 writes q p with a dot product and a cross product of the vector parts (np.dot, np.cross); numpy's "
        "* on two arrays multiplies entry by entry, which is not the Hamilton product.",
    ],
    stronger=[
        "Eq. 27 in words: the scalar part is the product of the scalars minus the dot product of the vector parts; "
        "the vector part adds the cross product of the vector parts and each vector part scaled by the other "
        "quaternion's scalar. Return one array of 4 numbers, the scalar first (np.concatenate joins a one-element "
        "list and a 3-vector).",
    ],
    allow=(),
    points=1,
    library=("Quaternion.__mul__",),
)
def _check_hamilton(answer):
    func = require_function(answer)
    cases = [((np.array(q), np.array(p)), where) for (q, p), where in _PRODUCT_CASES]
    for (q, p), where in cases:
        expected = _hamilton(q, p)
        with case(where):
            got = as_array(call(func, (q.copy(), p.copy())), (4,), "your product")
            if close(got, expected, COMPUTED_ATOL):
                continue
            same = lambda a, b: close(a, b, COMPUTED_ATOL)  # noqa: E731
            # Each diagnosis must hold on every case: at q = i, p = j, -(q p) = -k is p q.
            alts = [
                (lambda q, p: np.asarray(q) * np.asarray(p),
                 "you multiplied the two arrays entry by entry (numpy's q * p): numpy's * knows nothing of "
                 "quaternions. The Hamilton product mixes the components: every entry of q p involves all four of "
                 "q and of p (eqs. 23-27)."),
                (lambda q, p: _hamilton(p, q), "you computed p q instead of q p (the cross product term has the wrong sign): the product is not commutative."),
                (_xyzw_product, "you treated the quaternions as (x, y, z, w); rotlab's order is (w, x, y, z): the scalar comes first."),
                (lambda q, p: -_hamilton(q, p), "the sign is flipped everywhere."),
                (lambda q, p: _hamilton(q, p) / np.linalg.norm(_hamilton(q, p)),
                 "you normalized the product: q p of non-unit quaternions is not a unit quaternion; return it as it is."),
            ]
            for alt_of, message in alts:
                if same(got, alt_of(q, p)) and holds_on_all(func, cases, alt_of, same):
                    raise Wrong(message)
            # "part right" only when it is right on every input: at q = i, p = j the scalar part of q p is 0,
            # which an entry-wise product (or any function returning a 0 there) also gives.
            part = lambda s: (lambda a, b: close(a[s], b[s], COMPUTED_ATOL))  # noqa: E731
            if close(got[1:], expected[1:], COMPUTED_ATOL) and holds_on_all(func, cases, _hamilton, part(slice(1, None))):
                base = ("the vector part is right on every input tried, but the scalar part is not: compare it with "
                        "eq. 27 term by term.")
            elif close(got[0], expected[0], COMPUTED_ATOL) and holds_on_all(func, cases, _hamilton, part(slice(0, 1))):
                base = ("the scalar part is right on every input tried, but the vector part is not: compare it with "
                        "eq. 27 term by term.")
            else:
                base = f"expected {fmt(expected)}, got {fmt(got)}."
            raise Wrong(base)
    return "Your product matches eqs. 23-27, including i j = k."


COMMUTATOR_Q = (1.0, 2.0, 0.0, 1.0)
COMMUTATOR_P = (0.0, 1.0, 3.0, -1.0)


@exercise(
    "non-commutative", NOTEBOOK, "value",
    "q p - p q",
    nudges=[
        "Two products, q p and p q, with your hamilton function (or rotlab.Quaternion's *), then their difference.",
    ],
    stronger=[
        "Check your result with eq. 27: only the term qv x pv changes sign when q and p swap, so the scalar part "
        "of the difference is 0.",
    ],
    points=1,
)
def _check_commutator(answer):
    got = as_array(require_value(answer), (4,))
    q, p = np.array(COMMUTATOR_Q), np.array(COMMUTATOR_P)
    expected = _hamilton(q, p) - _hamilton(p, q)
    if typed_close(got, expected):
        return f"Your q p - p q = (0, 2 qv x pv) = {fmt(expected)} is not zero: the product is not commutative."
    alts = [
        (np.zeros(4), "Zero would mean q and p commute; they do only when their vector parts are parallel."),
        (-expected, "The sign is flipped: you computed p q - q p."),
        (expected / 2, "That is half of q p - p q: check the factor of each term."),
        (_hamilton(q, p), "That is q p alone; subtract p q."),
        (_hamilton(p, q), "That is p q alone; compute q p - p q."),
        (np.r_[expected[1:], expected[0]], "You wrote the difference as (x, y, z, w); rotlab's order is (w, x, y, z): "
                                           "the scalar comes first."),
        (_xyzw_product(q, p) - _xyzw_product(p, q), "You read qa and pa as (x, y, z, w); they are (w, x, y, z): the "
                                                    "scalar comes first."),
    ]
    if typed_near(got, expected) and not any(typed_close(got, a) for a, _ in alts):
        raise Wrong(f"Close, but {typed_miss(got, expected)}")
    raise Wrong(diagnose(got, expected, alts, typed_close,
                           f"Your {fmt(got)} is not q p - p q: compute q p and p q with your hamilton function and subtract."))


_INVERSE_CASES = [
    (([1.0, 2.0, 3.0, 4.0],), "for q = (1, 2, 3, 4)"),
    (([0.5, -0.5, 0.5, 0.5],), "for q = (0.5, -0.5, 0.5, 0.5)"),
    (([2.0, 0.0, 0.0, 0.0],), "for q = (2, 0, 0, 0)"),
    (([0.0, 0.0, -3.0, 0.0],), "for q = (0, 0, -3, 0)"),
]


@exercise(
    "quaternion-inverse", NOTEBOOK, "function",
    "The inverse of a quaternion (eq. 31)",
    nudges=[
        "Eq. 29: the conjugate negates the vector part. Eq. 30: n(q)^2 = q . q (the sum of squares).",
        "Test your function: hamilton(q, inverse(q)) should be (1, 0, 0, 0), also for a q that is not a unit quaternion.",
    ],
    stronger=[
        "Eq. 31 scales the conjugate by one over the squared norm (not the norm): q q* = n(q)^2, so that is what "
        "q times your result must be divided by.",
    ],
    allow=("Quaternion", "Quaternion.*"),
    deny=("Quaternion.inv", "Quaternion.__truediv__", "Quaternion.__rtruediv__", "Quaternion.__pow__"),
    points=1,
    library=("Quaternion.inv",),
)
def _check_inverse(answer):
    func = require_function(answer)
    for (q,), where in _INVERSE_CASES:
        q = np.array(q)
        conj = q * np.array([1.0, -1.0, -1.0, -1.0])
        n2 = float(q @ q)
        expected = conj / n2
        with case(where):
            got = as_array(call(func, (q.copy(),)), (4,), "your inverse")
            if close(got, expected, COMPUTED_ATOL):
                continue
            alts = [
                (conj, f"that is the conjugate q*, not the inverse: q q* = n(q)^2, and here n(q)^2 = {fmt(n2)}, "
                       "not 1. They agree only for unit quaternions."),
                (conj / math.sqrt(n2), f"you divided the conjugate by n(q): q times your inverse is then "
                                       f"({fmt(math.sqrt(n2))}, 0, 0, 0) = (n(q), 0, 0, 0), not 1 (eq. 31)."),
                (q / n2, "you forgot to conjugate: negate the vector part (eq. 29)."),
                (-q, "-q is the same rotation as q, not its inverse."),
                (-expected, "every sign of your inverse is flipped, so q times it is (-1, 0, 0, 0), not 1: the "
                            "conjugate negates the vector part only (eq. 29), not the scalar."),
            ]
            raise Wrong(diagnose(got, expected, alts, lambda a, b: close(a, b, COMPUTED_ATOL),
                                   f"q times your inverse is {fmt(_hamilton(q, got))}, not (1, 0, 0, 0)."))
    return "Your inverse gives q q^-1 = 1 for every q tried, unit or not."


def _rotate_cases():
    qs = [Quaternion.from_axis_angle([0, 0, 1], math.pi / 2), Quaternion.from_axis_angle([1, 2, 2], 1.1),
          Quaternion.from_axis_angle([-1, 0.5, 3], 2.8)]
    vs = [[1.0, 0.0, 0.0], [0.5, -2.0, 1.0], [3.0, 1.0, -1.0]]
    names = ["q = 90 degrees about z, v = (1, 0, 0)", "q = 1.1 rad about (1, 2, 2)/3, v = (0.5, -2, 1)",
             "q = 2.8 rad about (-1, 0.5, 3)/|.|, v = (3, 1, -1)"]
    return [((q.array.copy(), np.array(v)), "for " + n) for q, v, n in zip(qs, vs, names)]


@exercise(
    "rotate-vector", NOTEBOOK, "function",
    "Rotate a vector with a unit quaternion (eq. 37)",
    nudges=[
        "Eq. 37 sandwiches v, written as a pure quaternion (scalar 0), between q and its conjugate.",
        "The conjugate q* negates the vector part of q (eq. 29); the scalar of a pure quaternion comes first.",
    ],
    stronger=[
        "Two Hamilton products: q times the pure quaternion of v, then that times the conjugate. The result is a "
        "pure quaternion (0, v'): return its vector part, 3 numbers.",
    ],
    allow=("Quaternion", "Quaternion.*"),
    deny=("Quaternion.rotate", "Quaternion.to_matrix", "Quaternion.to_axis_angle", "Quaternion.to_euler"),
    points=1,
    library=("Quaternion.rotate",),
)
def _check_rotate(answer):
    func = require_function(answer)
    for (q, v), where in _rotate_cases():
        expected = Quaternion(q).rotate(v)
        with case(where):
            out = call(func, (q.copy(), v.copy()))
            got = as_array(out, (3,), "your rotated vector",
                         note=" (the product of eq. 37 is a pure quaternion (0, v'): return its vector part)" if np.size(out) == 4 else "")
            if close(got, expected, COMPUTED_ATOL):
                continue
            same = lambda a, b: close(a, b, COMPUTED_ATOL)  # noqa: E731
            # Each diagnosis must hold on every case: at 90 degrees about z, reading q as (x, y, z, w)
            # turns (1, 0, 0) as twice the angle does.
            alts = [
                (lambda q, v: Quaternion(q).conj().rotate(v), "you rotated by the inverse: your result is q* (0, v) q, "
                                                              "with q and its conjugate on the wrong sides (eq. 37)."),
                (lambda q, v: (Quaternion(q) * Quaternion(q)).rotate(v), "you rotated by twice the angle: q appears "
                                                                         "twice on one side of v (eq. 37 has q once)."),
                (lambda q, v: Quaternion(np.r_[q[3], q[:3]]).rotate(v),
                 "you read q as (x, y, z, w); rotlab's order is (w, x, y, z): the scalar comes first."),
                (lambda q, v: (Quaternion(q) * Quaternion(0.0, *v) * Quaternion(q)).vector,
                 "you multiplied by q on both sides: eq. 37's right-hand factor is q's conjugate, not q."),
                (lambda q, v: (Quaternion(q) * Quaternion(*v, 0.0) * Quaternion(q).conj()).array[1:],
                 "you wrote v as the quaternion (x, y, z, 0); the pure quaternion is (0, x, y, z), the scalar 0 first."),
                (lambda q, v: (Quaternion(q) * Quaternion(*v, 0.0) * Quaternion(q).conj()).array[:3],
                 "you wrote v as the quaternion (x, y, z, 0); the pure quaternion is (0, x, y, z), the scalar 0 first."),
            ]
            for alt_of, message in alts:
                if same(got, alt_of(q, v)) and holds_on_all(func, _rotate_cases(), alt_of, same):
                    raise Wrong(message)
            raise Wrong(f"expected {fmt(expected)}, got {fmt(got)}.")
    return "Your q (0, v) q* rotates every test vector correctly."


def _two_vector_cases():
    rng = np.random.default_rng(7)
    a, b = unit(rng.normal(size=3)), unit(rng.normal(size=3))
    cases = [
        ((np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])), "for s = (1, 0, 0), t = (0, 1, 0)"),
        ((a, b), f"for s = {fmt(a, 3)}, t = {fmt(b, 3)}"),
        ((np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0])), "for the antiparallel s = (0, 0, 1), t = (0, 0, -1)"),
        ((unit([1.0, 2.0, 2.0]), -unit([1.0, 2.0, 2.0])), "for the antiparallel s = (1, 2, 2)/3, t = -s"),
        ((unit([0.0, 1.0, 1.0]), unit([0.0, 1.0, 1.0])), "for s = t = (0, 1, 1)/sqrt(2)"),
    ]
    return cases


@exercise(
    "two-vectors", NOTEBOOK, "function",
    "The quaternion that rotates s onto t (the lecture's question)",
    nudges=[
        "The shortest rotation turns about the axis s x t by the angle between s and t: cos(angle) = s . t.",
        "Eq. 34: q = (cos(angle/2), sin(angle/2) u) with u the unit axis.",
    ],
    stronger=[
        "Mind t = -s: then s x t = 0 gives no axis, and the rotation is a half turn about a vector perpendicular "
        "to s; eq. 13 of notebook 5 builds such a vector.",
        "Without trigonometry: the half-angle formulas turn cos(angle) = s . t into cos(angle/2) and sin(angle/2); "
        "the length of s x t is sin(angle).",
    ],
    allow=("complete_basis", "cross_matrix", "axis_angle_to_matrix", "Quaternion", "Quaternion.*"),
    deny=("Quaternion.from_two_vectors",),
    points=2,
    library=("Quaternion.from_two_vectors",),
)
def _check_two_vectors(answer):
    func = require_function(answer)
    for (s, t), where in _two_vector_cases():
        with case(where):
            q = as_array(call(func, (s.copy(), t.copy())), (4,), "your quaternion", finite=False)
            if not np.all(np.isfinite(q)):
                if s @ t < -1 + 1e-9:
                    raise Wrong("your quaternion contains NaN or infinite values: here t = -s, so s x t = 0 and "
                                 "normalizing it (or a quaternion built from it alone) divides by zero. For opposite vectors the "
                                 "axis cannot come from s x t: pick an axis perpendicular to s.")
                if s @ t > 1 - 1e-9:
                    raise Wrong("your quaternion contains NaN or infinite values: here t = s, so s x t = 0 and "
                                 "normalizing the axis divides by zero. When s and t are the same there is nothing "
                                 "to turn: guard that case.")
                raise Wrong("your quaternion contains NaN or infinite values.")
            n = float(np.linalg.norm(q))
            if n < 1e-12:
                if s @ t < -1 + 1e-9:
                    raise Wrong("your quaternion is zero (s x t = 0 and 1 + s . t = 0 here): pick an axis perpendicular to s.")
                raise Wrong("your quaternion is zero, which is no rotation: a rotation's quaternion has norm 1.")
            unit_q(q, "your quaternion")
            moved = Quaternion(q).rotate(s)
            angle = 2 * math.atan2(np.linalg.norm(q[1:]), abs(q[0]))  # rotation angle in [0, pi]
            shortest = math.acos(float(np.clip(s @ t, -1, 1)))
            if close(moved, t, COMPUTED_ATOL) and abs(angle - shortest) <= 1e-6:
                continue
            if close(moved, t, COMPUTED_ATOL):
                raise Wrong(f"your rotation takes s onto t, but not the shortest way: it turns by {fmt_degrees(np.rad2deg(angle), 1)}, "
                             f"while the angle between s and t is {fmt(np.rad2deg(shortest), 1)}. Turn about s x t.")
            if close(moved, s, COMPUTED_ATOL):
                # checked before "twice as far": at t = -s twice the half turn is the identity too
                raise Wrong("your quaternion leaves s where it is (it is the identity, or turns about s itself)"
                             + (": for t = -s a half turn is needed, about any axis perpendicular to s." if s @ t < -1 + 1e-9
                                else ", but t is not s."))
            if close(Quaternion(q).conj().rotate(s), t, COMPUTED_ATOL):
                raise Wrong("your rotation turns the wrong way (it takes t onto s): the axis is s x t, not t x s.")
            ref = Quaternion.from_two_vectors(s, t)
            if s @ t > -1 + 1e-9 and same_q(q, np.r_[ref.array[1:], ref.array[0]], 1e-6):
                raise Wrong("you returned (x, y, z, w); rotlab's order is (w, x, y, z): the scalar comes first.")
            half = ref ** 2
            if same_q(q, half.array, 1e-6):
                raise Wrong("your rotation goes twice as far: eq. 34 uses half the angle, cos(angle/2) and sin(angle/2).")
            raise Wrong(f"your quaternion turns s to {fmt(moved, 3)}, not to t.")
    return "Your quaternion turns s onto t the short way, including the antiparallel and parallel cases."
