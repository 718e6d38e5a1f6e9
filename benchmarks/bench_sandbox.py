"""The grading sandbox's cost per notebook: a kernel started, one cell run, shut down, with and without it.

    .venv/bin/python benchmarks/bench_sandbox.py --rounds 10

Alternates a plain ``AsyncKernelManager`` kernel and a ``rotlab.grading.sandbox.SandboxedKernelManager``
one, ``--rounds`` times each (so that a busy machine slows both alike), each running ``import numpy,
rotlab`` as the exercise notebooks' first cell does, and prints the median seconds of each and their
difference: what the sandbox adds to every graded notebook. ``benchmarks/bench_class.py --sandbox
bwrap,off`` measures the same on a whole class (noisier: minutes per run).
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import sys
import tempfile
import time

from jupyter_client.manager import AsyncKernelManager

from rotlab.grading.sandbox import SandboxedKernelManager, probe


async def one(cls, cwd) -> float:
    start = time.perf_counter()
    km = cls(kernel_name="python3")
    await km.start_kernel(cwd=cwd)
    kc = km.client()
    kc.start_channels()
    try:
        await kc.wait_for_ready(timeout=120)
        reply = await kc.execute_interactive("import numpy, rotlab", timeout=120)
        assert reply["content"]["status"] == "ok", reply["content"]
    finally:
        kc.stop_channels()
        await km.shutdown_kernel(now=False)
    return time.perf_counter() - start


async def main_async(rounds: int) -> None:
    print(f"sandbox: {probe()}")
    times = {"plain": [], "sandbox": []}
    with tempfile.TemporaryDirectory() as cwd:
        for _ in range(rounds):
            times["plain"].append(await one(AsyncKernelManager, cwd))
            times["sandbox"].append(await one(SandboxedKernelManager, cwd))
    plain, boxed = statistics.median(times["plain"]), statistics.median(times["sandbox"])
    print(f"kernel start + import numpy, rotlab + shutdown, median of {rounds}: plain {plain:.2f} s, "
          f"sandboxed {boxed:.2f} s, the sandbox adds {boxed - plain:+.2f} s per notebook ({boxed / plain:.2f}x)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=10)
    args = ap.parse_args(argv)
    asyncio.run(main_async(args.rounds))
    return 0


if __name__ == "__main__":
    sys.exit(main())
