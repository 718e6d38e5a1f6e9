"""How fast is rotlab next to scipy.spatial.transform.Rotation?

One run times both libraries on the same machine, for a batch of N = 10^5 rotations and
for a single rotation, on the operations the course uses:

    composition / Hamilton product, rotating vectors, matrix -> quaternion,
    quaternion -> matrix (from an array, and from ready objects), Euler -> matrix,
    matrix -> Euler, slerp between pairs

and prints a markdown table with the ratio rotlab / scipy (below 1: rotlab is faster).
Goal of issue 2: no row above 1.

What is timed is the same work on both sides: where one side must build an object from an
array (scipy's ``Rotation.from_quat``, rotlab's ``Quaternion(array)``), so must the
other; where both start from ready objects, both do. Each row's comment says exactly what
is inside the timed call. Inputs are the same rotations for both libraries, converted to
each one's quaternion order outside the timing: rotlab (w, x, y, z), scipy (x, y, z, w).
Before timing, every row checks that both sides computed the same result.

Each time is the minimum over ``--repeat`` repeats (default 15; at least 3 for calls
slower than ``--target``, so that a row costs at most ~1.5 s per side) of the mean over
``number`` calls, with ``number`` chosen so that a repeat lasts about ``--target``
seconds (default 0.05). The repeats of rotlab and scipy alternate, so that load from
other processes on a shared machine hits both alike; the minimum is the least noisy
estimate of what the code itself costs. ``--timer cpu`` measures the process's CPU time
instead of wall time (``time.process_time``): time spent waiting for a core on a loaded
machine is then not counted (all rows here run on one thread; a multi-threaded call would
count the CPU time of every thread).

Run from the repository root::

    .venv/bin/python benchmarks/bench_library.py [--repeat 15] [--target 0.05] [--n 100000] [--only TEXT]
                                                 [--timer wall|cpu]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
import timeit
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

import rotlab
from rotlab import Quaternion


def _xyzw(q_wxyz):
    return np.ascontiguousarray(q_wxyz[..., [1, 2, 3, 0]])


def _same_rotation_quats(a_wxyz, b_xyzw):
    a = np.asarray(a_wxyz)
    b = np.asarray(b_xyzw)[..., [3, 0, 1, 2]]
    err = np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))
    return float(np.max(err))


def make_rows(n, seed=0):
    """(op, rotlab callable, scipy callable, check) for batch size n (n == 1: single rotation)."""
    rng = np.random.default_rng(seed)
    single = n == 1
    shape = () if single else (n,)

    q1 = rng.standard_normal(shape + (4,))
    q1 /= np.linalg.norm(q1, axis=-1, keepdims=True)
    q2 = rng.standard_normal(shape + (4,))
    q2 /= np.linalg.norm(q2, axis=-1, keepdims=True)
    q1_s, q2_s = _xyzw(q1), _xyzw(q2)
    v = rng.standard_normal(shape + (3,))
    angles = rng.uniform(-np.pi, np.pi, shape + (3,))
    angles[..., 1] = rng.uniform(-1.5, 1.5, shape)  # away from gimbal lock for "xyz"
    t = rng.uniform(0, 1, shape)
    if single:
        t = float(t)

    # ready-made objects (built outside the timing) for the rows that start from objects
    Q1, Q2 = Quaternion(q1), Quaternion(q2)
    S1, S2 = Rotation.from_quat(q1_s), Rotation.from_quat(q2_s)
    R = Q1.to_matrix()

    rows = []

    # composition: product of two ready objects, giving a new object on both sides
    # rotlab: Quaternion * Quaternion (Hamilton product, eqs. 23-26)
    # scipy:  Rotation * Rotation
    rows.append((
        "composition (q2 q1)",
        lambda: Q2 * Q1,
        lambda: S2 * S1,
        lambda a, b: _same_rotation_quats(a.array, b.as_quat()),
    ))

    # rotating vectors with a ready object; the result is a plain array on both sides
    # rotlab: Quaternion.rotate(v) (eq. 37);  scipy: Rotation.apply(v)
    rows.append((
        "rotate vectors",
        lambda: Q1.rotate(v),
        lambda: S1.apply(v),
        lambda a, b: float(np.max(np.abs(a - b))),
    ))

    # matrix -> quaternion: from a (..., 3, 3) array to an object holding quaternions;
    # both validate the input (rotlab: is it a rotation; scipy: determinant / orthogonalization)
    # rotlab: Quaternion.from_matrix(R);  scipy: Rotation.from_matrix(R)
    rows.append((
        "matrix -> quaternion",
        lambda: Quaternion.from_matrix(R),
        lambda: Rotation.from_matrix(R),
        lambda a, b: _same_rotation_quats(a.array, b.as_quat()),
    ))

    # quaternion -> matrix: from a quaternion array, object construction included on both
    # rotlab: Quaternion(q).to_matrix();  scipy: Rotation.from_quat(q_xyzw).as_matrix()
    rows.append((
        "quaternion -> matrix (from an array)",
        lambda: Quaternion(q1).to_matrix(),
        lambda: Rotation.from_quat(q1_s).as_matrix(),
        lambda a, b: float(np.max(np.abs(a - b))),
    ))

    # quaternion -> matrix from ready objects (issue 11's "held object" row): no construction
    # on either side. scipy's Rotation already holds normalised quaternions and converts them
    # in one compiled loop; rotlab's Quaternion holds the array as given (any norm) and its
    # numpy kernel checks and divides by n(q)^2 (eq. 37 for any q): per block of rows, one
    # transpose in, 32 element-wise arithmetic passes (20 ufunc calls), one transpose out.
    # rotlab: Q.to_matrix();  scipy: S.as_matrix()
    rows.append((
        "quaternion -> matrix (held objects)",
        lambda: Q1.to_matrix(),
        lambda: S1.as_matrix(),
        lambda a, b: float(np.max(np.abs(a - b))),
    ))

    # Euler -> matrix, extrinsic "xyz": array in, array out
    # rotlab: euler_to_matrix(angles, "xyz");  scipy: Rotation.from_euler("xyz", angles).as_matrix()
    rows.append((
        "Euler -> matrix (xyz)",
        lambda: rotlab.euler_to_matrix(angles, "xyz"),
        lambda: Rotation.from_euler("xyz", angles).as_matrix(),
        lambda a, b: float(np.max(np.abs(a - b))),
    ))

    # matrix -> Euler, extrinsic "xyz": array in, array out
    # rotlab: matrix_to_euler(R, "xyz");  scipy: Rotation.from_matrix(R).as_euler("xyz")
    rows.append((
        "matrix -> Euler (xyz)",
        lambda: rotlab.matrix_to_euler(R, "xyz"),
        lambda: Rotation.from_matrix(R).as_euler("xyz"),
        lambda a, b: float(np.max(np.abs(a - b))),
    ))

    # slerp between pairs: n independent pairs (q1_i, q2_i), each at its own t_i, from ready
    # objects to an object. scipy's Slerp interpolates along one key sequence, so the same
    # work is written with the formula Slerp.__call__ uses, the lecture's eq. 40:
    #   q1 (q1^-1 q2)^t  =  S1 * Rotation.from_rotvec(t * (S1.inv() * S2).as_rotvec())
    # (shortest path on both sides). rotlab: slerp(Q1, Q2, t).
    t_col = t if single else t[:, None]
    rows.append((
        "slerp between pairs",
        lambda: rotlab.slerp(Q1, Q2, t),
        lambda: S1 * Rotation.from_rotvec(t_col * (S1.inv() * S2).as_rotvec()),
        lambda a, b: _same_rotation_quats(a.array, b.as_quat()),
    ))
    return rows


#: The clock of every measurement: wall time (the default) or, with ``--timer cpu``, CPU time.
_CLOCK = {"wall": time.perf_counter, "cpu": time.process_time}
_clock = _CLOCK["wall"]


def _number(fn, target):
    """Calls per repeat so that one repeat lasts about ``target`` seconds."""
    timer = timeit.Timer(fn, timer=_clock)
    number = 1
    while True:
        elapsed = timer.timeit(number)
        if elapsed >= target or number >= 10**6:
            return max(1, int(number * target / max(elapsed, 1e-9)))
        number *= 10


def paired_best_times(ours, theirs, repeat, target, budget=1.5):
    """Min over interleaved repeats of the mean time per call, for both sides.

    The repeats alternate between the two libraries, so that a burst of load from other
    processes on a shared machine hits both sides alike; the minimum keeps the quietest.
    Calls slower than ``target`` get fewer repeats (at least 3), so that a row costs at
    most about ``budget`` seconds per side.
    """
    t_ours, t_theirs = timeit.Timer(ours, timer=_clock), timeit.Timer(theirs, timer=_clock)
    n_ours, n_theirs = _number(ours, target), _number(theirs, target)
    best_ours = t_ours.timeit(n_ours) / n_ours
    best_theirs = t_theirs.timeit(n_theirs) / n_theirs
    slowest = max(best_ours * n_ours, best_theirs * n_theirs)
    for _ in range(max(3, min(repeat, int(budget / slowest))) - 1):
        best_ours = min(best_ours, t_ours.timeit(n_ours) / n_ours)
        best_theirs = min(best_theirs, t_theirs.timeit(n_theirs) / n_theirs)
    return best_ours, best_theirs


def fmt(seconds):
    if seconds < 1e-3:
        return f"{seconds * 1e6:.1f} us"
    return f"{seconds * 1e3:.2f} ms"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100_000, help="batch size (default 10^5)")
    parser.add_argument("--repeat", type=int, default=15, help="timeit repeats per row and side (default 15)")
    parser.add_argument("--target", type=float, default=0.05, help="seconds per repeat (default 0.05)")
    parser.add_argument("--only", default="", help="run only the rows whose name contains this text")
    parser.add_argument("--timer", choices=sorted(_CLOCK), default="wall",
                        help="wall time (default) or the process's CPU time, which a loaded machine disturbs less")
    args = parser.parse_args()
    global _clock
    _clock = _CLOCK[args.timer]

    print(f"rotlab {rotlab.__version__}, numpy {np.__version__}, scipy {scipy.__version__}, "
          f"Python {platform.python_version()}, {os.cpu_count()} CPU(s)")
    print(f"min over {args.repeat} interleaved repeats (each ~{args.target:g} s) of the mean {args.timer} time per call\n")
    print("| op | N | rotlab | scipy | rotlab/scipy |")
    print("|---|---:|---:|---:|---:|")
    worst = 0.0
    for n in (args.n, 1):
        for op, ours, theirs, check in make_rows(n):
            if args.only not in op:
                continue
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # no gimbal-lock or other warnings while timing
                err = check(ours(), theirs())
                if not err < 1e-12:
                    raise AssertionError(f"{op}, N={n}: rotlab and scipy disagree by {err:.3g}")
                t_ours, t_theirs = paired_best_times(ours, theirs, args.repeat, args.target)
            ratio = t_ours / t_theirs
            worst = max(worst, ratio)
            print(f"| {op} | {n:,} | {fmt(t_ours)} | {fmt(t_theirs)} | {ratio:.2f} |", flush=True)
    print(f"\nlargest ratio: {worst:.2f} ({'rotlab no slower than scipy on any row' if worst <= 1 else 'goal missed'})")


if __name__ == "__main__":
    main()
