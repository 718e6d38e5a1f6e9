"""How many learners does one machine's class hub (hub/) hold?

For each class size N given, a whole hub as ``make hub`` makes one (``rotlab_hub.deploy.Sandbox``:
N throw-away Unix users ``rlstu01`` ..., an instructor, everything on 127.0.0.1, all removed
afterwards), then N simulated learners at once (``rotlab_hub.client``, REST API and kernel
websockets, one thread each):

1. log in (PAM) and start their servers, in parallel: the time until every server is ready;
2. each opens a kernel and runs a lecture notebook, every code cell in order, all at the same
   time: the notebook's wall time per learner (median, slowest);
3. with every server and kernel still running: the memory each learner holds, as the
   proportional set size (PSS: shared pages split between the processes sharing them) of all
   processes of that Unix user, from ``/proc/PID/smaps_rollup``; and the drop in the machine's
   MemAvailable since before the servers started, divided by N, as a cross-check;
4. throughout, a prober (as the instructor) asks the hub ``GET /hub/api/users/NAME`` every
   0.25 s, and the learners' own hub requests are timed too: median and p95 of both.

From these, how many learners one 24 GiB / 2-core node serves:

* by memory: ``(24 GiB - reserve) / PSS per learner``, with the reserve for the system, the hub,
  the proxy and the instructor (``--reserve``, default 2 GiB);
* by CPU, when all of them run the notebook at the same moment: the number for which that
  wall time stays under ``--budget`` seconds (default 60), scaling the CPU seconds that one
  learner's run cost here (the users' CPU time, ``/proc/PID/stat``) by the node's 2 cores.

Run as root from the repository root (it creates Unix users; the users' venv is cached in
``ROTLAB_HUB_CACHE``, default ``/var/tmp/rotlab-hub-cache``, as in tests/test_hub.py; never run
it at the same time as tests/test_hub.py: both use the ``rlstu*`` names)::

    python benchmarks/bench_hub.py [--students 10 20 40] [--notebook 03_basic_rotations]

Prints one table row per class size, in Markdown.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import pwd
import shutil
import statistics
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "hub"))

from rotlab_hub import deploy  # noqa: E402
from rotlab_hub.client import User  # noqa: E402

GiB = 1 << 30
CACHE = Path(os.environ.get("ROTLAB_HUB_CACHE", "/var/tmp/rotlab-hub-cache"))
CLK_TCK = os.sysconf("SC_CLK_TCK")


def mem_available() -> int:
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemAvailable:"):
            return int(line.split()[1]) * 1024
    raise RuntimeError("no MemAvailable in /proc/meminfo")


def processes_of(uid: int):
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                if proc.stat().st_uid == uid:
                    yield proc
            except OSError:
                pass


def pss_of(uid: int) -> int:
    total = 0
    for proc in processes_of(uid):
        try:
            for line in (proc / "smaps_rollup").read_text().splitlines():
                if line.startswith("Pss:"):
                    total += int(line.split()[1]) * 1024
        except OSError:
            pass
    return total


def cpu_seconds_of(uid: int) -> float:
    """User + system CPU time of the user's live processes and their waited-for children."""
    total = 0
    for proc in processes_of(uid):
        try:
            fields = (proc / "stat").read_text().rsplit(")", 1)[1].split()
            total += sum(int(f) for f in fields[11:15])  # utime stime cutime cstime
        except (OSError, IndexError, ValueError):
            pass
    return total / CLK_TCK


def quantile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


class Prober(threading.Thread):
    """Asks the hub about one user every ``every`` seconds until stopped; keeps the response times."""

    def __init__(self, user: User, every: float = 0.25):
        super().__init__(daemon=True)
        self.user, self.every, self.times = user, every, []
        self.halt = threading.Event()

    def run(self):
        while not self.halt.is_set():
            t0 = time.perf_counter()
            try:
                self.user.hub("GET", f"users/{self.user.name}", timeout=30)
                self.times.append(time.perf_counter() - t0)
            except Exception:  # noqa: BLE001 (a timeout is a data point too)
                self.times.append(30.0)
            self.halt.wait(self.every)


def measure(n: int, notebook: str, port: int) -> dict:
    base = Path(tempfile.mkdtemp(prefix="rotlab-hub-bench-"))
    box = deploy.Sandbox(base, students=n, port=port, cache=CACHE, cull_timeout=86400)
    try:
        box.start()
        before = mem_available()
        instructor = User(box.url, box.instructor, box.passwords[box.instructor])
        instructor.login()
        prober = Prober(instructor)
        prober.start()
        users = [User(box.url, name, box.passwords[name]) for name in box.students]
        with ThreadPoolExecutor(max_workers=n) as pool:
            t0 = time.perf_counter()
            list(pool.map(lambda u: u.login(), users))
            list(pool.map(lambda u: u.spawn(timeout=600), users))
            spawned = time.perf_counter() - t0
            uids = {u.name: pwd.getpwnam(u.name).pw_uid for u in users}
            cpu0 = {name: cpu_seconds_of(uid) for name, uid in uids.items()}

            def learner(user):
                start = time.perf_counter()
                kernel = None
                try:
                    kernel = user.kernel()
                    nb = user.read_notebook(f"notebooks/{notebook}.ipynb")
                    start = time.perf_counter()
                    errors = kernel.run_notebook(nb, timeout=900)
                except Exception as e:  # noqa: BLE001 (counted and shown, the others go on)
                    errors = [f"{type(e).__name__}: {str(e)[:200]}"]
                for e in errors:
                    print(f"  {user.name}: {e}", flush=True)
                return kernel, time.perf_counter() - start, errors

            t1 = time.perf_counter()
            runs = list(pool.map(learner, users))
            all_done = time.perf_counter() - t1
        time.sleep(2)  # let the kernels settle (idle) before reading memory
        pss = [pss_of(uid) for uid in uids.values()]
        cpu = [cpu_seconds_of(uid) - cpu0[name] for name, uid in uids.items()]
        after = mem_available()
        prober.halt.set()
        prober.join()
        errors = sum(len(e) for _, _, e in runs)
        walls = [w for _, w, _ in runs]
        learner_hub = [t for u in users for _, t in u.timings]
        for kernel, _, _ in runs:
            if kernel is not None:
                with contextlib.suppress(Exception):
                    kernel.close()
        return {
            "n": n, "spawned": spawned, "errors": errors,
            "wall_median": statistics.median(walls), "wall_max": max(walls), "all_done": all_done,
            "pss": statistics.median(pss), "pss_max": max(pss), "avail_drop": (before - after) / n,
            "cpu": statistics.median(cpu),
            "probe_p50": quantile(prober.times, 0.5), "probe_p95": quantile(prober.times, 0.95),
            "hub_p50": quantile(learner_hub, 0.5), "hub_p95": quantile(learner_hub, 0.95),
        }
    finally:
        box.close()
        with contextlib.suppress(OSError):
            shutil.copyfile(base / "jupyterhub.log", Path(tempfile.gettempdir()) / f"rotlab-hub-bench-{n}.log")
        shutil.rmtree(base, ignore_errors=True)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--students", type=int, nargs="+", default=[10, 20, 40])
    parser.add_argument("--notebook", default="03_basic_rotations")
    parser.add_argument("--port", type=int, default=28000)
    parser.add_argument("--node-gib", type=float, default=24)
    parser.add_argument("--node-cores", type=int, default=2)
    parser.add_argument("--reserve", type=float, default=2, help="GiB kept for the system, hub, proxy, instructor")
    parser.add_argument("--budget", type=float, default=60, help="seconds a class-wide run-all may take")
    args = parser.parse_args(argv)
    if os.geteuid() != 0:
        parser.error("run it as root: it creates Unix users")
    print(f"machine: {os.cpu_count()} cores, {mem_available() / GiB:.1f} GiB available, load "
          f"{os.getloadavg()[0]:.1f}; notebook {args.notebook}", flush=True)
    rows = []
    for n in args.students:
        r = measure(n, args.notebook, args.port)
        r["by_memory"] = int((args.node_gib - args.reserve) * GiB // r["pss"])
        r["by_cpu"] = int(args.budget * args.node_cores // r["cpu"]) if r["cpu"] else 0
        rows.append(r)
        print(r, flush=True)
    print()
    print("| learners at once | servers ready (s) | notebook wall, median / slowest (s) | errors | "
          "PSS per learner, median / max (MiB) | MemAvailable drop per learner (MiB) | CPU per run (s) | "
          "hub p50 / p95, prober (ms) | hub p50 / p95, learners' requests (ms) | "
          f"per {args.node_gib:g} GiB node: by memory | by CPU (all at once, <= {args.budget:g} s) |")
    print("|" + "---|" * 11)
    for r in rows:
        print(f"| {r['n']} | {r['spawned']:.1f} | {r['wall_median']:.1f} / {r['wall_max']:.1f} | {r['errors']} | "
              f"{r['pss'] / 2**20:.0f} / {r['pss_max'] / 2**20:.0f} | {r['avail_drop'] / 2**20:.0f} | {r['cpu']:.1f} | "
              f"{r['probe_p50'] * 1e3:.0f} / {r['probe_p95'] * 1e3:.0f} | {r['hub_p50'] * 1e3:.0f} / {r['hub_p95'] * 1e3:.0f} | "
              f"{r['by_memory']} | {r['by_cpu']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
