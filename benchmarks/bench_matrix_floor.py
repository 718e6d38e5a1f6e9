"""How close can numpy come to scipy's quaternion -> matrix? (issue 11)

``benchmarks/bench_library.py`` times ``Quaternion(a).to_matrix()`` against
``Rotation.from_quat(a).as_matrix()`` for 10^5 unit quaternions. This script splits
rotlab's side into its parts and times, in the same process and alternating with scipy,
a *floor*: the least work any program made of numpy ufunc calls must do to produce the
matrices, with no validation, no normalisation and no check at all:

* reading the quaternions once into component rows (one transposed copy, as every
  contiguous ufunc needs them),
* nine multiplications, one per matrix entry (every entry of R is a quadratic form in
  q, so it takes at least one product; the floor counts one and no addition),
* writing the nine entry rows once into the (N, 3, 3) output (one transposed copy),

each done in blocks of rows, as rotlab's kernel does (whole-array calls are slower: the
temporaries leave the cache). The floor is not a correct program: it leaves out the
normalisation by the squared norm (four squares, their sum, 2 / n^2, the scaling: eleven
more passes per quaternion), the norm check and the additions. What rotlab's kernel adds
beyond the floor is exactly those; its additions go to one matrix product per block. The
last line compares what is left of scipy's time for them with what they cost here.

Run from the repository root::

    .venv/bin/python benchmarks/bench_matrix_floor.py [--n 100000] [--repeat 20] [--timer wall|cpu]
"""

from __future__ import annotations

import argparse
import time
import timeit

import numpy as np
from scipy.spatial.transform import Rotation

from rotlab import Quaternion
from rotlab._quaternion_kernels import _CHUNK, quaternion_to_matrix


def floor(q):
    """Nine products per quaternion, one transposed read, one transposed write: no more."""
    rows = q.shape[0]
    out = np.empty((rows, 9))
    m = min(_CHUNK, rows)
    T, o = np.empty((4, m)), np.empty((9, m))
    mul = np.multiply
    for lo in range(0, rows, _CHUNK):
        block = q[lo:lo + _CHUNK]
        if block.shape[0] != m:
            m = block.shape[0]
            T, o = T[:, :m], o[:, :m]
        T[...] = block.T
        mul(T[1:], T[1:], out=o[0:3])         # xx, yy, zz
        mul(T[0], T[1:], out=o[3:6])          # wx, wy, wz
        mul(T[1], T[2:], out=o[6:8])          # xy, xz
        mul(T[2], T[3], out=o[8])             # yz
        out[lo:lo + m] = o.T
    return out.reshape(rows, 3, 3)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=100_000, help="batch size (default 10^5)")
    parser.add_argument("--repeat", type=int, default=20, help="repeats per row and side (default 20)")
    parser.add_argument("--timer", choices=("cpu", "wall"), default="wall",
                        help="wall time (default) or the process's CPU time")
    args = parser.parse_args(argv)
    timer = time.process_time if args.timer == "cpu" else time.perf_counter

    rng = np.random.default_rng(0)
    q = rng.standard_normal((args.n, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    q_xyzw = np.ascontiguousarray(q[:, [1, 2, 3, 0]])
    held = Quaternion(q)

    assert np.allclose(Quaternion(q).to_matrix(), Rotation.from_quat(q_xyzw).as_matrix(), atol=1e-12)
    rows = [
        ("scipy: Rotation.from_quat(a).as_matrix()", lambda: Rotation.from_quat(q_xyzw).as_matrix()),
        ("rotlab: Quaternion(a).to_matrix()", lambda: Quaternion(q).to_matrix()),
        ("  of which Quaternion(a) (validate, copy)", lambda: Quaternion(q)),
        ("  of which the kernel (held object)", lambda: held.to_matrix()),
        ("  the kernel without the object", lambda: quaternion_to_matrix(q, checked=True)),
        ("floor: 9 products + 2 transposed copies", lambda: floor(q)),
        ("  the output alone: np.empty((N, 9)) filled", lambda: np.empty((args.n, 9)).fill(0.0)),
    ]
    number = max(1, int(0.05 / max(1e-7, min(timeit.repeat(rows[0][1], number=1, repeat=3)))))
    best = {name: float("inf") for name, _ in rows}
    for _ in range(args.repeat):  # alternate the rows, so that load hits all alike
        for name, fn in rows:
            best[name] = min(best[name], timeit.timeit(fn, number=number, timer=timer) / number)
    ref = best[rows[0][0]]
    print(f"N = {args.n:,}, {args.timer} time, min over {args.repeat} repeats of {number} calls\n")
    print("| what | time | / scipy |")
    print("|---|---:|---:|")
    for name, _ in rows:
        print(f"| {name} | {best[name] * 1e3:.3f} ms | {best[name] / ref:.2f} |")
    budget = ref - best[rows[2][0]]
    fl, kernel = best[rows[5][0]], best[rows[3][0]]
    print(f"\nAt 1.0x, the kernel may take scipy's time minus Quaternion(a): {budget * 1e3:.3f} ms. The floor uses "
          f"{fl * 1e3:.3f} ms of it, leaving {(budget - fl) * 1e3:.3f} ms for the normalisation (squares, their sum, "
          f"2 / n^2, the scaling) and the sums, which rotlab's kernel does in {(kernel - fl) * 1e3:.3f} ms.")


if __name__ == "__main__":
    main()
