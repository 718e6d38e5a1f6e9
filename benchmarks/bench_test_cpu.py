"""Where `make test`'s CPU goes: the whole suite (or some files) run as `make test` runs it, every process sampled.

    .venv/bin/python benchmarks/bench_test_cpu.py                        # the whole of make test's pytest
    .venv/bin/python benchmarks/bench_test_cpu.py --workers 2
    .venv/bin/python benchmarks/bench_test_cpu.py --per-test -- tests/browser/test_exercises_in_browser.py

It runs ``python -m pytest`` with the Makefile's flags (three pytest-xdist workers, ``--dist loadfile``, the
doctests and strict nbval; with arguments after ``--``, those files instead of the whole suite) and, once a
second, reads every process's CPU time from ``/proc``. At the end it prints the CPU seconds of each kind of
process (Chromium, kernels, nbgrader, JupyterLab's server, the pytest workers, ...: by command line), the share of
the two cores kept busy (``/proc/stat``), and a line every 30 s with what was busiest then. ``--per-test`` adds
each test's CPU (the whole machine's, setup and teardown included; meaningful with one worker, so it implies
``--workers 0``), slowest first. Everything goes to ``artifacts/bench_test_cpu.json`` too.

This is how issue 26's numbers were found: Chromium was 46 % of the busy CPU of a whole run, a typed character
in an exercise's answer cell about 20 ms of it, and both workers waited on the nbgrader class for the first five
minutes with the cores 60 % busy (the order of the files in the root conftest.py came from that).

The machine's speed changes by the hour (`make check`'s tests: 26.9 s at 14:44, 35.2 s at 16:17, the same day and
code): a fixed piece of Python (``reference_seconds``) is timed every 30 s, and the run's time is given in units of
its median too, so that two runs compare.

Processes that start and end between two samples are missed; a process already running at the start (the
machine's own, the kernel's threads) counts only what it does from then on.
A script, not a test: timings on this machine are noisy, so nothing here passes or fails.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
HZ = os.sysconf("SC_CLK_TCK")
#: (what a command line contains, the kind it is counted as), first match wins.
KINDS = (("chrom", "chromium"), ("ipykernel", "kernel"), ("jupyterhub-singleuser", "hub server"),
         ("rotlab_hub.singleuser", "hub server"), ("jupyterhub", "jupyterhub"),
         ("configurable-http-proxy", "proxy"), ("nbgrader", "nbgrader"), ("rotlab.grading", "rotlab.grading"),
         ("sphinx", "sphinx"), ("build_site", "sphinx"), ("jupyterlab", "jupyter server"),
         ("jupyter-lab", "jupyter server"), ("jupyter", "jupyter other"), ("esbuild", "node"), ("node", "node"),
         ("bwrap", "bwrap"), ("pip", "pip"), ("exec(eval(sys.stdin.readline()))", "pytest worker"),
         ("pytest", "pytest"), ("python", "python other"))


def kind(cmdline: str, comm: str) -> str:
    for key, name in KINDS:
        if key in cmdline:
            return name
    return comm


def reference_seconds(n: int = 2_000_000) -> float:
    """CPU seconds of a fixed piece of pure Python (about 0.05 s): how fast this machine runs it at the moment.

    This piece itself varies by 2x from one minute to the next, so the sampler times it every 30 s through the
    run and the run is compared by the median. The calling thread's CPU only (the sampler's)."""
    t0, s = time.thread_time(), 0
    for i in range(n):
        s += i
    return time.thread_time() - t0


def busy_seconds() -> tuple[float, float]:
    """(busy, all) CPU seconds of the machine since boot (/proc/stat's first line)."""
    with open("/proc/stat") as f:
        v = list(map(int, f.readline().split()[1:9]))
    return (sum(v) - v[3] - v[4]) / HZ, sum(v) / HZ


class Sampler(threading.Thread):
    def __init__(self, every: float = 1.0):
        super().__init__(daemon=True)
        self.every, self.stop, self.seen, self.timeline, self.references = every, threading.Event(), {}, [], []
        self.busy0 = busy_seconds()

    def sample(self, first: bool) -> None:
        for pid in os.listdir("/proc"):
            if not pid.isdigit():
                continue
            try:
                with open(f"/proc/{pid}/stat") as f:
                    text = f.read()
                close = text.rfind(")")
                comm, fields = text[text.find("(") + 1:close], text[close + 2:].split()
                ticks, key = int(fields[11]) + int(fields[12]), (pid, fields[19])
                if key not in self.seen:
                    with open(f"/proc/{pid}/cmdline", "rb") as f:
                        cmd = f.read().replace(b"\0", b" ").decode(errors="replace")
                    # a process already running at the start: only what it does from now on counts
                    self.seen[key] = [kind(cmd, comm), ticks if first else 0, ticks]
                self.seen[key][2] = ticks
            except (OSError, IndexError, ValueError):
                pass

    def kinds(self) -> dict:
        out = {}
        for name, start, ticks in self.seen.values():
            out[name] = out.get(name, 0.0) + (ticks - start) / HZ
        return dict(sorted(out.items(), key=lambda kv: -kv[1]))

    def processes(self) -> dict:
        """How many processes of each kind were seen (those that ran at least one sample's while)."""
        out = {}
        for name, _, _ in self.seen.values():
            out[name] = out.get(name, 0) + 1
        return out

    def run(self) -> None:
        t0, first, last = time.monotonic(), True, 0.0
        while not self.stop.is_set():
            self.sample(first)
            first = False
            now = time.monotonic() - t0
            if now - last >= 30:
                last = now
                self.references.append(reference_seconds())
                self.timeline.append([round(now), round(busy_seconds()[0] - self.busy0[0], 1), self.kinds()])
            self.stop.wait(self.every)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    """With ``--per-test``, pytest loads this module as a plugin (``-p bench_test_cpu``): each test's CPU (the whole
    machine's, setup and teardown included) and wall time, a JSON line each in $BENCH_TEST_CPU_OUT."""
    busy, t = busy_seconds()[0], time.monotonic()
    yield
    with open(os.environ["BENCH_TEST_CPU_OUT"], "a") as f:
        f.write(json.dumps({"test": item.nodeid, "cpu": round(busy_seconds()[0] - busy, 2),
                            "wall": round(time.monotonic() - t, 2)}) + "\n")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=3, help="pytest-xdist workers (make test: 3; 0: none)")
    ap.add_argument("--per-test", action="store_true", help="each test's CPU too (one process: --workers 0)")
    ap.add_argument("pytest_args", nargs="*", help="after --: files or options for pytest instead of the whole suite")
    args = ap.parse_args(argv)
    workers = 0 if args.per_test else args.workers
    base = Path(tempfile.mkdtemp(prefix="bench-test-cpu-"))
    cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--basetemp", str(base / "tmp"),
           "--doctest-modules", "-p", "nbval", "--nbval", "--nbval-current-env",
           "--nbval-sanitize-with", "tests/nbval_sanitize.cfg"]
    if workers:
        cmd += ["-n", str(workers), "--dist", "loadfile", "--no-loadscope-reorder"]
    env = dict(os.environ)
    per_test = base / "per-test.jsonl"
    if args.per_test:
        here = str(Path(__file__).resolve().parent)
        env["PYTHONPATH"] = os.pathsep.join([here, str(ROOT), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
        env["BENCH_TEST_CPU_OUT"] = str(per_test)
        cmd += ["-p", "bench_test_cpu"]
    cmd += args.pytest_args
    sampler = Sampler()
    sampler.start()
    t0 = time.monotonic()
    code = subprocess.run(cmd, cwd=ROOT, env=env).returncode
    wall = time.monotonic() - t0
    sampler.stop.set()
    sampler.join()
    refs = sorted(sampler.references or [reference_seconds()])
    ref = refs[len(refs) // 2]
    busy, everything = (a - b for a, b in zip(busy_seconds(), sampler.busy0))
    kinds = {k: round(v, 1) for k, v in sampler.kinds().items() if v >= 0.5}
    processes = sampler.processes()
    print(f"\npytest exited {code} after {wall:.0f} s; the machine's CPU busy {busy:.0f} s of {everything:.0f} s "
          f"({100 * busy / everything:.0f} % of its {os.cpu_count()} cores)")
    print(f"the reference (reference_seconds, {len(refs)} times): median {1000 * ref:.0f} ms (from {1000 * refs[0]:.0f} "
          f"to {1000 * refs[-1]:.0f}); the run took {wall / ref:,.0f} of them, its busy CPU {busy / ref:,.0f}")
    print("CPU seconds by kind of process, and how many of that kind were seen:")
    for name, seconds in kinds.items():
        print(f"  {seconds:8.1f}  {100 * seconds / busy:5.1f} %  {processes[name]:5d}  {name}")
    print("every 30 s: cores busy, and the busiest kinds then")
    prev = (0, 0.0, {})
    for t, b, k in sampler.timeline:
        delta = sorted(((n, v - prev[2].get(n, 0.0)) for n, v in k.items()), key=lambda kv: -kv[1])[:3]
        print(f"  {t:5d} s {100 * (b - prev[1]) / max(t - prev[0], 1):4.0f} %  "
              + ", ".join(f"{n} {v:.0f} s" for n, v in delta if v >= 1))
        prev = (t, b, k)
    tests = []
    if per_test.exists():
        tests = sorted((json.loads(line) for line in per_test.read_text().splitlines()), key=lambda r: -r["cpu"])
        print("slowest tests by CPU (whole machine; setup and teardown included):")
        for r in tests[:30]:
            print(f"  {r['cpu']:7.1f} s CPU {r['wall']:7.1f} s wall  {r['test']}")
    out = ROOT / "artifacts" / "bench_test_cpu.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"command": cmd, "exit": code, "wall_s": round(wall, 1), "busy_s": round(busy, 1),
                               "all_s": round(everything, 1), "reference_s": [round(r, 4) for r in refs], "kinds": kinds,
                               "processes": {k: processes[k] for k in kinds}, "timeline": sampler.timeline,
                               "tests": tests}, indent=1) + "\n")
    print(f"written: {out}")
    return code


if __name__ == "__main__":
    sys.exit(main())
