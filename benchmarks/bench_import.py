"""How much does ``import rotlab`` cost on top of ``import numpy``?

Each sample is a fresh interpreter that times one import statement with
``time.process_time``, the CPU time of that process (interpreter start-up is not counted;
on a shared machine the CPU time is far less disturbed by other processes than the wall
time): ``import numpy`` alone, or ``import rotlab`` (which
imports numpy too). The two kinds of run alternate, ``--n`` of each (default 31), so that load
from other processes hits both alike. Two ratios are printed: of the minima (the least noisy
estimate of what the code costs, as in bench_library.py) and of the medians.

rotlab is measured in two states, each from its own copy of the package in a temporary
directory (the working tree is not touched):

* ``compiled``: with bytecode (``__pycache__``), as after ``pip install``, or after the first
  import from a source tree where Python may write bytecode;
* ``source``: with no bytecode and ``PYTHONDONTWRITEBYTECODE=1``, so that every import compiles
  rotlab's sources again. This is the state of a source checkout on a machine that sets
  PYTHONDONTWRITEBYTECODE (this one does): numpy, installed with its bytecode, is unaffected.

The difference between the two is the time spent compiling rotlab; what remains in the
compiled state is what rotlab's modules execute at import. The last column sums the self
times of the ``rotlab.*`` lines of ``python -X importtime -c "import rotlab"`` (median over
the runs), which does not depend on how long numpy took.

Run from the repository root::

    python benchmarks/bench_import.py [--n 31] [--also DIR]

``--also DIR`` measures a second copy of the package (e.g. an older rotlab/ exported with
``git archive``) in the same interleaved loop, for a before/after comparison.
"""

from __future__ import annotations

import argparse
import compileall
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CODE = "import time; t = time.process_time(); import {0}; print(time.process_time() - t)"


def one(module: str, path: str, env: dict) -> float:
    # cwd=path: ``python -c`` puts the working directory first on sys.path, before PYTHONPATH,
    # so run from the copy (never from the repository root, whose rotlab/ would win).
    env = dict(env, PYTHONPATH=path)
    out = subprocess.run([sys.executable, "-c", CODE.format(module)], env=env, check=True,
                         capture_output=True, text=True, cwd=path)
    return float(out.stdout)


def own(path: str, env: dict) -> float:
    """Seconds spent in rotlab's own modules: the sum of their self times in ``-X importtime``."""
    env = dict(env, PYTHONPATH=path)
    err = subprocess.run([sys.executable, "-X", "importtime", "-c", "import rotlab"], env=env, check=True,
                         capture_output=True, text=True, cwd=path).stderr
    total = 0
    for line in err.splitlines():
        parts = line.split("|")
        if len(parts) == 3 and parts[2].strip().split(".")[0] == "rotlab":
            total += int(parts[0].split(":")[1])
    return total * 1e-6


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=31, help="runs of each kind (default 31)")
    parser.add_argument("--also", type=Path, help="a second rotlab package directory to measure alongside")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        states = {}
        sources = [("", ROOT / "rotlab")] + ([(f" {args.also}", args.also)] if args.also else [])
        for (label, package), kind in [(src, kind) for src in sources for kind in ("compiled", "source")]:
            state = kind + label
            dest = Path(tmp, f"{len(states)}")
            shutil.copytree(package, dest / "rotlab",
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
            env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONPYCACHEPREFIX")}
            env["PYTHONDONTWRITEBYTECODE"] = "1"
            if kind == "compiled":
                compileall.compile_dir(str(dest / "rotlab"), quiet=1)
            states[state] = (str(dest), env)

        times = {"numpy": [], **{state: [] for state in states}}
        own_times = {state: [] for state in states}
        base_env = states["source"][1]
        one("rotlab", *states["compiled"])  # warm the OS file cache once
        for _ in range(args.n):
            times["numpy"].append(one("numpy", tmp, base_env))  # tmp holds no numpy, no rotlab
            for state, (path, env) in states.items():
                times[state].append(one("rotlab", path, env))
                own_times[state].append(own(path, env))

    print(f"Python {sys.version.split()[0]}, {args.n} interleaved runs of each (fresh interpreters)")
    print("| import | min | median | ratio of minima | ratio of medians | rotlab's modules (median) |")
    print("|---|---:|---:|---:|---:|---:|")
    lo = {k: min(v) for k, v in times.items()}
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"| numpy | {lo['numpy'] * 1e3:.1f} ms | {med['numpy'] * 1e3:.1f} ms | 1 | 1 | |")
    for state in states:
        print(f"| rotlab ({state}) | {lo[state] * 1e3:.1f} ms | {med[state] * 1e3:.1f} ms | "
              f"{lo[state] / lo['numpy']:.3f} | {med[state] / med['numpy']:.3f} | "
              f"{statistics.median(own_times[state]) * 1e3:.1f} ms |")
    print("\nrotlab's modules: the sum of the self times of rotlab.* in `python -X importtime -c 'import rotlab'`")

if __name__ == "__main__":
    main()
