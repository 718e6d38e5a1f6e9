"""Shared helpers for the rotlab test suite (not a test module).

Everything here is written independently of rotlab, straight from the lecture's
equations, so that the tests compare rotlab with a second implementation and
not with itself.
"""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path

import numpy as np
from hypothesis import settings
from hypothesis import strategies as st

import rotlab

#: All 24 Euler sequences: upper case = intrinsic, lower case = extrinsic.
_TAIT_BRYAN = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"]
_PROPER = ["xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
LOWER_SEQS = _TAIT_BRYAN + _PROPER
SEQS = LOWER_SEQS + [s.upper() for s in LOWER_SEQS]
assert len(set(SEQS)) == 24

#: Hypothesis settings for property tests, relative to the active profile (the root
#: conftest.py): ``PROP`` half its ``max_examples``, ``PROP_FEW`` (tests parametrized over
#: 24 sequences) a fifth. Under the default ``ci`` profile (derandomized, no example
#: database, 100 examples) that is 50 and 20; under ``--hypothesis-profile=thorough``
#: 2500 and 1000. Everything else (derandomize, database) comes from the profile.
_BASE = settings.default.max_examples
PROP = settings(max_examples=max(1, _BASE // 2))
PROP_FEW = settings(max_examples=max(1, _BASE // 5))


class LazyModule:
    """A module imported on its first attribute access, not when a test file is collected.

    ``nbclient`` costs about 0.6 s of CPU to import, and 2 s where jsonschema loads ``rfc3987_syntax``
    (which builds its parsers at import; the test extra installs ``rfc3987`` so that it does not):
    a test file that imports it or ``nbformat`` at the top pays that before its first test, even
    when only one of its tests reads a notebook.
    ``from _support import nbformat`` is the module itself once used.
    """

    def __init__(self, name: str):
        self._name = name

    def __getattr__(self, attr):
        if attr.startswith("_"):  # pytest looks for fixture markers on every module global at collection
            raise AttributeError(attr)
        return getattr(importlib.import_module(self._name), attr)

    def __repr__(self) -> str:
        return f"<lazy module {self._name!r}>"


nbformat = LazyModule("nbformat")
nbclient = LazyModule("nbclient")


#: The repository root (tests/ is one level below).
ROOT = Path(__file__).resolve().parent.parent


def load_file(path) -> object:
    """A fresh module from a Python file outside the package (a tool, another test file)."""
    path = Path(path)
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def load_tool(name: str) -> object:
    """The module of ``tools/<name>.py`` (the tools are scripts, not a package)."""
    return load_file(ROOT / "tools" / f"{name}.py")


def is_proper_euler(seq: str) -> bool:
    return seq[0].lower() == seq[2].lower()


# --- reference implementations written from the slides ------------------------------

def ref_basic(axis: str, phi: float) -> np.ndarray:
    """Eqs. 3-5 typed in literally."""
    c, s = np.cos(phi), np.sin(phi)
    if axis.lower() == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]], dtype=float)
    if axis.lower() == "y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]], dtype=float)
    if axis.lower() == "z":
        return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]], dtype=float)
    raise AssertionError(axis)


def ref_euler(angles, seq: str) -> np.ndarray:
    """Intrinsic "ABC": R_A(a) R_B(b) R_C(c); extrinsic "abc": R_c(c) R_b(b) R_a(a)."""
    a, b, c = angles
    A, B, C = (ref_basic(ch, ang) for ch, ang in zip(seq, (a, b, c)))
    if seq.isupper():
        return A @ B @ C
    return C @ B @ A


def ref_hamilton(q, p) -> np.ndarray:
    """Eqs. 23-26 typed in literally; q, p are (w, x, y, z) arrays (broadcast)."""
    q = np.asarray(q, float)
    p = np.asarray(p, float)
    qs, qx, qy, qz = np.moveaxis(q, -1, 0)
    ps, px, py, pz = np.moveaxis(p, -1, 0)
    return np.stack(
        [
            qs * ps - qx * px - qy * py - qz * pz,
            qy * pz - qz * py + ps * qx + qs * px,
            qz * px - qx * pz + ps * qy + qs * py,
            qx * py - qy * px + ps * qz + qs * pz,
        ],
        axis=-1,
    )


def ref_quat_to_matrix(q) -> np.ndarray:
    """Matrix of the unit quaternion q (w, x, y, z) by rotating the basis with eq. 37."""
    q = np.asarray(q, float)
    qc = q * np.array([1.0, -1.0, -1.0, -1.0])
    cols = []
    for e in np.eye(3):
        pure = np.concatenate([[0.0], e])
        cols.append(ref_hamilton(ref_hamilton(q, pure), qc)[..., 1:])
    return np.stack(cols, axis=-1)


def ref_rodrigues(axis, angle) -> np.ndarray:
    u = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * (K @ K)


def random_unit_quats(rng: np.random.Generator, n: int) -> np.ndarray:
    q = rng.standard_normal((n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def random_matrices(rng: np.random.Generator, n: int) -> np.ndarray:
    """Uniform random rotations built without rotlab (via the reference formula)."""
    q = random_unit_quats(rng, n)
    w, x, y, z = q.T
    R = np.empty((n, 3, 3))
    R[:, 0, 0] = 1 - 2 * (y * y + z * z)
    R[:, 0, 1] = 2 * (x * y - w * z)
    R[:, 0, 2] = 2 * (x * z + w * y)
    R[:, 1, 0] = 2 * (x * y + w * z)
    R[:, 1, 1] = 1 - 2 * (x * x + z * z)
    R[:, 1, 2] = 2 * (y * z - w * x)
    R[:, 2, 0] = 2 * (x * z - w * y)
    R[:, 2, 1] = 2 * (y * z + w * x)
    R[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return R


# --- small utilities -------------------------------------------------------------------

def qarr(x) -> np.ndarray:
    """The (w, x, y, z) array of a Quaternion, or the array itself."""
    if isinstance(x, rotlab.Quaternion):
        return np.asarray(x.array)
    return np.asarray(x, dtype=float)


def to_scipy_quat(q) -> np.ndarray:
    """(w, x, y, z) -> scipy's default (x, y, z, w)."""
    return np.asarray(q)[..., [1, 2, 3, 0]]


def from_scipy_quat(q) -> np.ndarray:
    """scipy's (x, y, z, w) -> (w, x, y, z)."""
    return np.asarray(q)[..., [3, 0, 1, 2]]


def quat_sign_error(a, b) -> np.ndarray:
    """Distance between quaternions up to sign (q and -q are the same rotation)."""
    a, b = qarr(a), qarr(b)
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


def angle_wrap(d) -> np.ndarray:
    """Map angle differences into [-pi, pi)."""
    return (np.asarray(d) + np.pi) % (2 * np.pi) - np.pi


def euler_condition(angles, seq: str) -> np.ndarray:
    """How much rounding in a rotation can move its first and third Euler angles.

    Near gimbal lock only their sum (or difference) is determined: a change of
    eps in R moves each of them by about eps / cos(b) for a Tait-Bryan sequence
    (lock at b = +-pi/2) and eps / sin(b) for a classic one (lock at 0 and pi),
    b the middle angle. Tolerances on the outer angles are scaled by this factor
    (capped, so that at lock itself any pair with the right sum passes).
    """
    b = np.asarray(angles, float)[..., 1]
    distance = np.abs(np.sin(b)) if is_proper_euler(seq) else np.abs(np.cos(b))
    return 1.0 / np.maximum(distance, 1e-300)


def assert_same_euler(got, expected, seq: str, atol: float = 1e-14) -> None:
    """Two Euler triples of one sequence describe the same rotation, and agree as angles
    to ``atol`` (middle angle) and ``atol`` times the conditioning (outer angles)."""
    got, expected = np.asarray(got, float), np.asarray(expected, float)
    np.testing.assert_allclose(rotlab.euler_to_matrix(got, seq), rotlab.euler_to_matrix(expected, seq),
                               rtol=0, atol=10 * atol)
    d = angle_wrap(got - expected)
    assert np.all(np.abs(d[..., 1]) <= atol), f"middle angles differ by {d[..., 1]}"
    outer_tol = atol * np.minimum(euler_condition(expected, seq), 1e15)
    assert np.all(np.abs(d[..., [0, 2]]) <= outer_tol[..., None]), (
        f"outer angles differ by {d[..., [0, 2]]}, more than {atol:g} x condition {euler_condition(expected, seq)}")


def max_abs(a) -> float:
    return float(np.max(np.abs(a)))


# --- hypothesis strategies ---------------------------------------------------------------

finite = dict(allow_nan=False, allow_infinity=False)


def _flush_tiny(x: float) -> float:
    """Components are 0 or at least 1e-100 in size: squares of smaller numbers underflow,
    which is tested on purpose in test_quaternion.py, not by every property test."""
    return 0.0 if abs(x) < 1e-100 else x


def comps(lo, hi):
    return st.floats(lo, hi, **finite).map(_flush_tiny)


angles = st.floats(-np.pi, np.pi, **finite)
wide_angles = st.floats(-4 * np.pi, 4 * np.pi, **finite)
unit_interval = st.floats(0.0, 1.0, **finite)


def _normalize(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


vectors = st.tuples(*[comps(-10, 10)] * 3).map(np.array)
nonzero_vectors = vectors.filter(lambda v: np.linalg.norm(v) > 1e-3)
unit_vectors = st.tuples(*[comps(-1, 1)] * 3).filter(
    lambda v: np.linalg.norm(v) > 0.1
).map(_normalize)

_SPECIAL_QUATS = [
    np.array([1.0, 0, 0, 0]),
    np.array([0.0, 1, 0, 0]),  # pi about x
    np.array([0.0, 0, 1, 0]),
    np.array([0.0, 0, 0, 1]),
    _normalize([0.0, 1, 1, 1]),  # pi about the diagonal
    _normalize([1e-9, 1, -2, 0.5]),  # just below pi
    _normalize([1.0, 1e-9, 0, 0]),  # almost the identity
    _normalize([1.0, 1, 0, 0]),
    _normalize([-0.5, 0.5, 0.5, 0.5]),
]

unit_quats = st.one_of(
    st.tuples(*[comps(-1, 1)] * 4)
    .filter(lambda v: np.linalg.norm(v) > 0.1)
    .map(_normalize),
    st.sampled_from(_SPECIAL_QUATS),
)

any_quats = st.tuples(*[comps(-5, 5)] * 4).map(np.array)
nonzero_quats = any_quats.filter(lambda v: np.linalg.norm(v) > 1e-2)
rotations = unit_quats.map(ref_quat_to_matrix)
seqs = st.sampled_from(SEQS)


def instructor_env() -> dict:
    """The environment of an instructor's nbgrader command in the tests: this checkout's rotlab (for nbgrader
    and its kernels), the venv's tools first on PATH (nbgrader shells out to `alembic`), and none of a
    learner's settings (``ROTLAB_STRICT_CHECKS``, ``MPLBACKEND``)."""
    env = dict(os.environ)
    env.pop("ROTLAB_STRICT_CHECKS", None)
    env.pop("MPLBACKEND", None)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env["PYTHONPATH"] = str(ROOT)
    return env


def _run_folder(tmp_path_factory) -> Path:
    """This test run's temporary folder, shared by its pytest-xdist workers (each has popen-gwN in it)."""
    run = tmp_path_factory.getbasetemp()
    return run.parent if os.environ.get("PYTEST_XDIST_WORKER") else run


def once(tmp_path_factory, key: str, build) -> Path:
    """The folder ``key`` of this test run, made by ``build(folder)`` the first time any worker asks for it (under
    a lock: a worker that asks while another builds waits for it); a build that raises leaves nothing behind."""
    import fcntl
    import shutil

    run = _run_folder(tmp_path_factory)
    folder = run / key
    with open(run / f"{key}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (run / f"{key}.built").exists():
            shutil.rmtree(folder, ignore_errors=True)
            folder.mkdir()
            try:
                build(folder)
            except BaseException:
                shutil.rmtree(folder, ignore_errors=True)
                raise
            (run / f"{key}.built").touch()
    return folder


def released_course(tmp_path_factory, name: str) -> tuple[Path, Path]:
    """A course as ``make course DIR=...`` makes it (tools/make_course.py ``write_course(..., hints="all")``, then
    ``nbgrader generate_assignment "*" --force``), copied into a new folder ``name`` of this session's temporary
    directory: ``(course, exchange)``, the course's nbgrader_config.py pointing at the copy (its root, gradebook and
    exchange). The course is built once per test run (:func:`once`) and shared by the modules that grade a class
    (test_nbgrader, test_grading_bounds, test_grading_report, test_grading_validate): under ``make test``'s
    pytest-xdist workers, the first to ask builds it and the other copies the same one. Each copy has the same
    secret seed and so the same hidden inputs: a course of its own to change, grade and remove."""
    import shutil
    import subprocess

    def build(template):
        load_tool("make_course").write_course(template / "course", template / "exchange", hints="all")
        done = subprocess.run([str(Path(sys.executable).parent / "nbgrader"), "generate_assignment", "*", "--force"],
                              cwd=template / "course", env=instructor_env(), capture_output=True, text=True)
        assert done.returncode == 0, f"nbgrader generate_assignment failed:\n{done.stdout}\n{done.stderr}"

    template = once(tmp_path_factory, "released-course", build)
    base = tmp_path_factory.mktemp(name)
    course, exchange = base / "course", base / "exchange"
    shutil.copytree(template / "course", course, symlinks=True)
    shutil.copytree(template / "exchange", exchange, symlinks=True)
    config = course / "nbgrader_config.py"
    text = config.read_text(encoding="utf-8")
    for old, new in ((template / "course", course), (template / "exchange", exchange)):
        assert str(old) in text, (old, text)
        text = text.replace(str(old), str(new))
    config.write_text(text, encoding="utf-8")
    return course, exchange


def run_untouched(tmp_path_factory, name: str):
    """``exercises/<name>_exercises.ipynb`` run top to bottom, untouched, as a learner's kernel runs it (nbclient; no
    strict checks, the inline backend as in JupyterLab; raises on any error): the executed notebook. Run once per
    test run (:func:`once`) for test_exercise_notebooks and test_released_answers, which read its outputs."""
    exercises = ROOT / "exercises"

    def build(folder):
        nb = nbformat.read(exercises / f"{name}_exercises.ipynb", as_version=4)
        saved = {k: os.environ.pop(k) for k in ("ROTLAB_STRICT_CHECKS", "MPLBACKEND") if k in os.environ}
        try:  # the kernel inherits this process's environment
            nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                                    resources={"metadata": {"path": str(exercises)}}).execute()
        finally:
            os.environ.update(saved)
        nbformat.write(nb, str(folder / f"{name}_exercises.ipynb"))

    return nbformat.read(once(tmp_path_factory, f"untouched-{name}", build) / f"{name}_exercises.ipynb", as_version=4)
