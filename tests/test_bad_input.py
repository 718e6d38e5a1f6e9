"""Bad input: wrong shapes, NaN/inf, zero axes and vectors, unknown or mixed-case
sequences, matrices that are not rotations, the zero quaternion, wrong types. Each
raises ValueError (TypeError for a wrong type) with a message that names the
argument and what was given. Nothing returns NaN silently; inputs are never
modified in place."""

import re
import warnings

import numpy as np
import pytest

import rotlab
from rotlab import Quaternion

Q = Quaternion.from_axis_angle([1, 2, 3], 0.4)
Q2 = Quaternion.from_axis_angle([0, 1, 0], 1.0)
NAN, INF = np.nan, np.inf


def raises(exc, fn, *patterns):
    """Call fn, expect exc, and check every regex pattern against the message."""
    with pytest.raises(exc) as info:
        fn()
    msg = str(info.value)
    for p in patterns:
        assert re.search(p, msg, re.IGNORECASE), f"{p!r} not in message: {msg!r}"
    return msg


# --- wrong shapes -------------------------------------------------------------------------------

SHAPE_CASES = [
    ("euler_to_matrix", lambda: rotlab.euler_to_matrix([0.1, 0.2], "xyz"), r"\bangles\b", r"\(2,\)"),
    ("euler_to_matrix_4", lambda: rotlab.euler_to_matrix(np.zeros((5, 4)), "xyz"), r"\bangles\b", r"\(5, 4\)"),
    ("matrix_to_euler", lambda: rotlab.matrix_to_euler(np.eye(2), "xyz"), r"\bR\b", r"\(2, 2\)"),
    ("matrix_to_euler_vec", lambda: rotlab.matrix_to_euler(np.ones(3), "xyz"), r"\bR\b", r"\(3,\)"),
    ("matrix_to_axis_angle", lambda: rotlab.matrix_to_axis_angle(np.eye(4)), r"\bR\b", r"\(4, 4\)"),
    ("camera_angles", lambda: rotlab.camera_angles(np.ones((3, 2))), r"\bR\b", r"\(3, 2\)"),
    ("from_matrix", lambda: Quaternion.from_matrix(np.eye(2)), r"\bR\b", r"\(2, 2\)"),
    ("axis_angle_to_matrix", lambda: rotlab.axis_angle_to_matrix([1, 0], 0.3), r"\baxis\b", r"\(2,\)"),
    ("via_basis", lambda: rotlab.axis_angle_to_matrix_via_basis([1, 0, 0, 0], 0.3), r"\baxis\b", r"\(4,\)"),
    ("axis_angle_broadcast", lambda: rotlab.axis_angle_to_matrix(np.ones((3, 3)), np.ones(4)), r"\baxis\b",
     r"\bangle\b"),
    ("complete_basis", lambda: rotlab.complete_basis([1, 0]), r"\br\b", r"\(2,\)"),
    ("quaternion_3", lambda: Quaternion(np.ones(3)), r"\bq\b", r"\(3,\)", r"w, x, y, z"),
    ("quaternion_scalar", lambda: Quaternion(1.0), r"\bq\b"),
    ("from_axis_angle", lambda: Quaternion.from_axis_angle([1, 0], 0.5), r"\baxis\b", r"\(2,\)"),
    ("from_euler", lambda: Quaternion.from_euler([1, 2, 3, 4], "xyz"), r"\bangles\b", r"\(4,\)"),
    ("from_two_vectors_s", lambda: Quaternion.from_two_vectors([1, 0], [0, 1, 0]), r"\bs\b", r"\(2,\)"),
    ("from_two_vectors_t", lambda: Quaternion.from_two_vectors([1, 0, 0], np.ones((2, 2))), r"\bt\b",
     r"\(2, 2\)"),
    ("rotate", lambda: Q.rotate([1, 2]), r"\bv\b", r"\(2,\)"),
    ("is_rotation", lambda: rotlab.is_rotation(np.ones((2, 3))), r"\bA\b", r"\(2, 3\)"),
    ("is_orthogonal", lambda: rotlab.is_orthogonal(np.ones(3)), r"\bA\b", r"\(3,\)"),
    ("nearest_rotation", lambda: rotlab.nearest_rotation(np.ones((3, 4))), r"\bA\b", r"\(3, 4\)"),
    ("slerp_q1", lambda: rotlab.slerp(np.ones(3), Q2, 0.5), r"\bq1\b", r"\(3,\)"),
    ("slerp_broadcast", lambda: rotlab.slerp(Quaternion.random(3, rng=0), Quaternion.random(4, rng=0), 0.5),
     r"\bq1\b", r"\bq2\b"),
    ("matrix_lerp", lambda: rotlab.matrix_lerp(np.eye(3), np.eye(2), 0.5), r"\bR2\b", r"\(2, 2\)"),
    # issue 16: numpy's bare "shape mismatch" named neither the arguments nor their shapes
    ("product_broadcast", lambda: Quaternion.random(2, rng=0) * Quaternion.random(3, rng=0),
     r"q \* p: q of batch shape \(2,\)", r"\bp of batch shape \(3,\)"),
    ("sum_broadcast", lambda: Quaternion.random(2, rng=0) + Quaternion.random(3, rng=0), r"q \+ p", r"\(2,\)", r"\(3,\)"),
    ("difference_broadcast", lambda: Quaternion.random(2, rng=0) - Quaternion.random(3, rng=0), r"q - p", r"\(3,\)"),
    ("scale_broadcast", lambda: Quaternion.random(2, rng=0) * np.ones(3), r"\bq\b", r"\bs\b", r"\(2,\)", r"\(3,\)"),
    ("rscale_broadcast", lambda: np.ones(3) * Quaternion.random(2, rng=0), r"s \* q", r"\(3,\)"),
    ("divide_broadcast", lambda: Quaternion.random(2, rng=0) / np.ones(3), r"q / s", r"\(3,\)"),
    ("dot_broadcast", lambda: Quaternion.random(2, rng=0).dot(Quaternion.random(3, rng=0)), r"\bother\b", r"\(3,\)"),
    ("same_rotation_broadcast", lambda: Quaternion.random(2, rng=0).same_rotation(Quaternion.random(3, rng=0)),
     r"\bother\b", r"\(2,\)"),
    ("rotate_broadcast", lambda: Quaternion.random(2, rng=0).rotate(np.ones((3, 3))), r"q\.rotate\(v\)",
     r"q of batch shape \(2,\)", r"v of shape \(3, 3\)"),
    ("euler_lerp", lambda: rotlab.euler_lerp([0, 0], [0, 0, 0], 0.5, "xyz"), r"\ba1\b", r"\(2,\)"),
]


@pytest.mark.parametrize("case", SHAPE_CASES, ids=[c[0] for c in SHAPE_CASES])
def test_wrong_shapes(case):
    _, fn, *patterns = case
    msg = raises(ValueError, fn, "shape|broadcast", *patterns)
    assert "shape mismatch" not in msg and "operands could not be broadcast" not in msg, msg


# --- non-finite numbers -----------------------------------------------------------------------

def _rot_with(value):
    R = rotlab.rz(0.3)
    R[0, 0] = value
    return R


FINITE_CASES = [
    ("rx", lambda b: rotlab.rx(b), r"\bangle\b"),
    ("ry_array", lambda b: rotlab.ry([0.0, b]), r"\bangle\b"),
    ("rz", lambda b: rotlab.rz(b, degrees=True), r"\bangle\b"),
    ("euler_to_matrix", lambda b: rotlab.euler_to_matrix([0.1, b, 0.3], "XYZ"), r"\bangles\b"),
    ("matrix_to_euler", lambda b: rotlab.matrix_to_euler(_rot_with(b), "xyz"), r"\bR\b"),
    ("matrix_to_axis_angle", lambda b: rotlab.matrix_to_axis_angle(_rot_with(b)), r"\bR\b"),
    ("camera_matrix", lambda b: rotlab.camera_matrix(0.1, b, 0.2), r"\bp\b"),
    ("camera_angles", lambda b: rotlab.camera_angles(_rot_with(b)), r"\bR\b"),
    ("axis_angle_axis", lambda b: rotlab.axis_angle_to_matrix([1, b, 0], 0.3), r"\baxis\b"),
    ("axis_angle_angle", lambda b: rotlab.axis_angle_to_matrix([1, 0, 0], b), r"\bangle\b"),
    ("via_basis", lambda b: rotlab.axis_angle_to_matrix_via_basis([1, 0, 0], b), r"\bangle\b"),
    ("complete_basis", lambda b: rotlab.complete_basis([b, 0, 1]), r"\br\b"),
    ("is_rotation", lambda b: rotlab.is_rotation(_rot_with(b)), r"\bA\b"),
    ("nearest_rotation", lambda b: rotlab.nearest_rotation(_rot_with(b)), r"\bA\b"),
    ("quaternion4", lambda b: Quaternion(1.0, b, 0.0, 0.0), r"\bx\b"),
    ("quaternion_array", lambda b: Quaternion([1.0, 0.0, b, 0.0]), r"\bq\b"),
    ("from_matrix", lambda b: Quaternion.from_matrix(_rot_with(b)), r"\bR\b"),
    ("from_axis_angle", lambda b: Quaternion.from_axis_angle([0, 0, 1], b), r"\bangle\b"),
    ("from_euler", lambda b: Quaternion.from_euler([b, 0, 0], "zyx"), r"\bangles\b"),
    ("from_two_vectors", lambda b: Quaternion.from_two_vectors([1, 0, 0], [0, b, 1]), r"\bt\b"),
    ("rotate", lambda b: Q.rotate([b, 0, 0]), r"\bv\b"),
    ("scale", lambda b: Q * b, r"finite"),
    ("power", lambda b: Q ** b, r"\bt\b"),
    ("slerp_t", lambda b: rotlab.slerp(Q, Q2, b), r"\bt\b"),
    ("slerp_q2", lambda b: rotlab.slerp(Q, [1.0, b, 0.0, 0.0], 0.5), r"\bq2\b"),
    ("nlerp_t", lambda b: rotlab.nlerp(Q, Q2, b), r"\bt\b"),
    ("matrix_lerp", lambda b: rotlab.matrix_lerp(np.eye(3), _rot_with(b), 0.5), r"\bR2\b"),
    ("euler_lerp", lambda b: rotlab.euler_lerp([0, 0, 0], [0, b, 0], 0.5, "xyz"), r"\ba2\b"),
]


@pytest.mark.parametrize("bad", [NAN, INF, -INF], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("name, fn, pattern", FINITE_CASES, ids=[c[0] for c in FINITE_CASES])
def test_non_finite(name, fn, pattern, bad):
    raises(ValueError, lambda: fn(bad), pattern, "finite|nan|inf")


# --- zero axis / vector / quaternion --------------------------------------------------------

ZERO_CASES = [
    ("axis_angle_to_matrix", lambda: rotlab.axis_angle_to_matrix([0, 0, 0], 0.5), r"\baxis\b"),
    ("via_basis", lambda: rotlab.axis_angle_to_matrix_via_basis([0.0, 0.0, 0.0], 0.5), r"\baxis\b"),
    ("batch_axis", lambda: rotlab.axis_angle_to_matrix([[1, 0, 0], [0, 0, 0]], 0.5), r"\baxis\b"),
    ("complete_basis", lambda: rotlab.complete_basis([0, 0, 0]), r"\br\b"),
    ("from_axis_angle", lambda: Quaternion.from_axis_angle([0, 0, 0], 1.0), r"\baxis\b"),
    ("from_two_vectors_s", lambda: Quaternion.from_two_vectors([0, 0, 0], [1, 0, 0]), r"\bs\b"),
    ("from_two_vectors_t", lambda: Quaternion.from_two_vectors([1, 0, 0], [0, 0, 0]), r"\bt\b"),
    ("inverse", lambda: Quaternion(0, 0, 0, 0).inv(), r"quaternion"),
    ("inverse_in_batch", lambda: Quaternion([[1, 0, 0, 0], [0, 0, 0, 0]]).inv(), r"quaternion"),
    ("normalized", lambda: Quaternion(0, 0, 0, 0).normalized(), r"quaternion"),
    ("to_matrix", lambda: Quaternion(0, 0, 0, 0).to_matrix(), r"quaternion"),
    ("rotate", lambda: Quaternion(0, 0, 0, 0).rotate([1, 0, 0]), r"quaternion"),
    ("log", lambda: Quaternion(0, 0, 0, 0).log(), r"quaternion"),
    ("to_euler", lambda: Quaternion(0, 0, 0, 0).to_euler("xyz"), r"quaternion"),
    ("to_axis_angle", lambda: Quaternion(0, 0, 0, 0).to_axis_angle(), r"quaternion"),
    ("power", lambda: Quaternion(0, 0, 0, 0) ** 0.5, r"quaternion"),
    ("slerp", lambda: rotlab.slerp(Quaternion(0, 0, 0, 0), Q, 0.5), r"\bq1\b"),
    ("divide_by_zero", lambda: Q / 0, r"zero"),
]


@pytest.mark.parametrize("name, fn, pattern", ZERO_CASES, ids=[c[0] for c in ZERO_CASES])
def test_zero_inputs(name, fn, pattern):
    raises(ValueError, fn, pattern, "zero")


def test_inverse_of_zero_quaternion_message():
    msg = raises(ValueError, lambda: Quaternion(0, 0, 0, 0).inv(), "inverse", "zero quaternion")
    assert "nan" not in msg.lower()


# --- sequences ------------------------------------------------------------------------------------

BAD_SEQS = ["xYz", "XyZ", "Zxz", "xyw", "abc", "xxz", "zyy", "XXY", "xy", "xyzx", "", "x y"]


@pytest.mark.parametrize("seq", BAD_SEQS)
def test_bad_sequences(seq):
    R = rotlab.rx(0.3)
    for fn in (
        lambda: rotlab.euler_to_matrix([0.1, 0.2, 0.3], seq),
        lambda: rotlab.matrix_to_euler(R, seq),
        lambda: Quaternion.from_euler([0.1, 0.2, 0.3], seq),
        lambda: Q.to_euler(seq),
        lambda: rotlab.euler_lerp([0, 0, 0], [1, 1, 1], 0.5, seq),
    ):
        raises(ValueError, fn, r"\bseq\b", re.escape(repr(seq)))


def test_mixed_case_message_says_mixed():
    raises(ValueError, lambda: rotlab.euler_to_matrix([0, 0, 0], "xYz"), r"\bseq\b", "mixed", "xYz")


@pytest.mark.parametrize("seq", [3, None, ["x", "y", "z"], b"xyz"])
def test_sequence_of_wrong_type(seq):
    raises(TypeError, lambda: rotlab.euler_to_matrix([0, 0, 0], seq), r"\bseq\b")
    raises(TypeError, lambda: rotlab.matrix_to_euler(np.eye(3), seq), r"\bseq\b")


# --- not a rotation where one is required -----------------------------------------------------

NOT_ROTATIONS = {
    "scaled": 2 * np.eye(3),
    "reflection": np.diag([1.0, 1.0, -1.0]),
    "minus_identity": -np.eye(3),
    "shear": np.array([[1.0, 0.5, 0], [0, 1, 0], [0, 0, 1]]),
    "perturbed": rotlab.rx(0.4) + 1e-3,
    "zeros": np.zeros((3, 3)),
    "one_bad_in_batch": np.stack([np.eye(3), np.diag([1.0, -1.0, 1.0])]),
}


@pytest.mark.parametrize("which", NOT_ROTATIONS)
def test_not_a_rotation_suggests_nearest_rotation(which):
    A = NOT_ROTATIONS[which]
    for fn in (
        lambda: rotlab.matrix_to_euler(A, "xyz"),
        lambda: rotlab.matrix_to_axis_angle(A),
        lambda: rotlab.camera_angles(A),
        lambda: Quaternion.from_matrix(A),
    ):
        raises(ValueError, fn, "nearest_rotation", r"\bR\b", "rotation")


def test_rotation_within_tolerance_gives_finite_results():
    """A rotation that is off by rounding noise is accepted, and no arcsin of 1 + eps gives NaN."""
    R = rotlab.rx(np.pi / 2)
    R[2, 1] = 1.0 + 1e-12  # sin p slightly above 1
    R[1, 1] = 1e-12
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rotlab.GimbalLockWarning)
        assert np.all(np.isfinite(rotlab.camera_angles(R)))
        assert np.all(np.isfinite(rotlab.matrix_to_euler(R, "yxz")))
    axis, angle = rotlab.matrix_to_axis_angle(-np.eye(3) * (1 + 1e-12) + 2 * np.diag([1.0, 0, 0]))
    assert np.all(np.isfinite(axis)) and np.isfinite(angle)
    assert np.all(np.isfinite(Quaternion.from_matrix(np.diag([1.0, -1.0, -1.0]) * (1 + 1e-12)).array))


# --- wrong types ----------------------------------------------------------------------------------

TYPE_CASES = [
    ("rx_str", lambda: rotlab.rx("0.5"), r"\bangle\b"),
    ("rx_none", lambda: rotlab.rx(None), r"\bangle\b"),
    ("degrees_str", lambda: rotlab.rx(0.5, degrees="yes"), r"\bdegrees\b"),
    ("euler_angles_str", lambda: rotlab.euler_to_matrix("abc", "xyz"), r"\bangles\b"),
    ("matrix_none", lambda: rotlab.matrix_to_euler(None, "xyz"), r"\bR\b"),
    ("axis_str", lambda: rotlab.axis_angle_to_matrix("x", 0.5), r"\baxis\b"),
    ("quaternion_str", lambda: Quaternion("wxyz"), r"\bq\b"),
    ("quaternion_two_args", lambda: Quaternion(1.0, 2.0), r"Quaternion"),
    ("quaternion_obj", lambda: Quaternion([1, "a", 0, 0]), r"\bq\b"),
    ("mul_str", lambda: Q * "2", r"Quaternion|str"),
    ("add_number", lambda: Q + 1.0, r"Quaternion|float"),
    ("div_by_quaternion", lambda: Q / Q2, r"Quaternion"),
    ("power_quaternion", lambda: Q ** Q2, r"Quaternion"),
    ("same_rotation_str", lambda: Q.same_rotation("q"), r"\bother\b"),
    ("dot_none", lambda: Q.dot(None), r"\bother\b"),
    ("slerp_str", lambda: rotlab.slerp(Q, "q2", 0.5), r"\bq2\b"),
    ("slerp_shortest", lambda: rotlab.slerp(Q, Q2, 0.5, shortest="no"), r"\bshortest\b"),
    ("random_rng", lambda: rotlab.random_rotation(2, rng="seed"), r"\brng\b"),
    ("random_size", lambda: rotlab.random_rotation("2"), r"\bsize\b"),
    ("atol_str", lambda: rotlab.is_rotation(np.eye(3), atol="tight"), r"\batol\b"),
]


@pytest.mark.parametrize("name, fn, pattern", TYPE_CASES, ids=[c[0] for c in TYPE_CASES])
def test_wrong_types(name, fn, pattern):
    raises(TypeError, fn, pattern)


def test_single_quaternion_is_not_a_sequence():
    with pytest.raises(TypeError):
        len(Q)
    with pytest.raises(TypeError):
        Q[0]


# --- inputs are never modified in place ------------------------------------------------------

def _calls(R, Rb, ang, axis, qa, v, t):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rotlab.GimbalLockWarning)
        rotlab.rx(ang[:, 0], degrees=True)
        rotlab.ry(ang[:, 1])
        rotlab.rz(ang[:, 2], degrees=True)
        rotlab.is_rotation(Rb)
        rotlab.is_orthogonal(Rb)
        rotlab.nearest_rotation(Rb)
        rotlab.complete_basis(axis)
        rotlab.axis_angle_to_matrix(axis, ang[:, 0], degrees=True)
        rotlab.axis_angle_to_matrix_via_basis(axis, ang[:, 0], degrees=True)
        rotlab.matrix_to_axis_angle(R)
        for seq in ("xyz", "ZXZ"):
            rotlab.euler_to_matrix(ang, seq, degrees=True)
            rotlab.matrix_to_euler(R, seq, degrees=True)
            Quaternion.from_euler(ang, seq, degrees=True)
            rotlab.euler_lerp(ang, ang[::-1], t, seq, degrees=True)
        rotlab.camera_matrix(ang[:, 0], ang[:, 1], ang[:, 2], degrees=True)
        rotlab.camera_angles(R, degrees=True)
        q = Quaternion(qa)
        Quaternion(*qa.T)
        Quaternion.from_matrix(R)
        Quaternion.from_axis_angle(axis, ang[:, 1], degrees=True)
        Quaternion.from_two_vectors(axis, v)
        q.rotate(v)
        q * 2.0
        q ** t
        rotlab.slerp(qa, qa[::-1], t)
        rotlab.lerp(qa, qa[::-1], t)
        rotlab.nlerp(qa, qa[::-1], t)
        rotlab.matrix_lerp(R, R[::-1], t)
        rotlab.QuaternionSpline(np.arange(len(qa), dtype=float), qa)(t * (len(qa) - 1))


def _inputs():
    rng = np.random.default_rng(0)
    n = 6
    qa = rng.standard_normal((n, 4))
    qa /= np.linalg.norm(qa, axis=-1, keepdims=True)
    R = Quaternion(qa).to_matrix()
    return dict(
        R=R,
        Rb=R + 1e-3 * rng.standard_normal(R.shape),
        ang=rng.uniform(-170, 170, (n, 3)),
        axis=rng.standard_normal((n, 3)),
        qa=qa,
        v=rng.standard_normal((n, 3)),
        t=np.linspace(0, 1, n),
    )


def test_inputs_are_not_modified():
    inputs = _inputs()
    copies = {k: v.copy() for k, v in inputs.items()}
    _calls(**inputs)
    for k in inputs:
        np.testing.assert_array_equal(inputs[k], copies[k], err_msg=k)


def test_read_only_inputs_work():
    """A function that wrote into its input would raise on a read-only array."""
    inputs = _inputs()
    for a in inputs.values():
        a.flags.writeable = False
    _calls(**inputs)


def test_quaternion_does_not_alias_its_input():
    a = np.array([1.0, 0.0, 0.0, 0.0])
    q = Quaternion(a)
    a[:] = [0.0, 1.0, 0.0, 0.0]
    assert q.w == 1.0
    b = q.array
    with pytest.raises(ValueError):
        b[0] = 3.0
