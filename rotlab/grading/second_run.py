r"""The second run: each function answer that passed is checked again where the library cannot stand in.

:class:`~rotlab.grading.preprocessors.GradeOutsideKernel` grades a notebook in one sandboxed
kernel; there, a learner's ``rot_z`` that calls ``rotlab.rz`` is caught by the record of
library calls its kernel keeps (:mod:`rotlab.grading.recorder`). That record lives in the
learner's kernel, so the learner's code can switch it off (``sys.setprofile`` reached from C,
the library called through the checker's own helpers, the agent's class patched). So for
every check cell whose answer is a function of an "implement" exercise and passed,
:func:`check_again` starts a second sandboxed kernel in which the package is the bare copy
for that exercise's rule (:mod:`rotlab.grading.bare`: every library function the exercise
does not allow has no body, its code is nowhere in that file system, scipy's
``spatial.transform`` and matplotlib's ``mplot3d`` are empty), runs the notebook's code there, and gives the learner's
function the same check and hidden cases again, in the grader's process (:func:`judge`).
Nothing the learner's code does in either kernel can make the second one find the
library's code: what passes there was done by the learner's own code (or by what the
exercise allows). Check cells with the same rule share one second kernel.

:func:`combine` turns the two verdicts into one: a function that passes both keeps its
points; one that fails the second run earns nothing, with the library functions it
reached for named (``Your rot_z calls rotlab.rz ...``), or, if it failed in another way,
the second run's message, flagged for a person (an honest function gives the same
results in both kernels). A second run that cannot finish (its time, a sandbox that does
not start) leaves the cell at 0, flagged.

Cost: one more kernel per rule per notebook (notebooks 3 and 4 one each, 5 three, 6 four,
7 two, with this course's exercises), each running the notebook's code once.
"""

from __future__ import annotations

import importlib.util
import os
import secrets
import tempfile
import time

from jupyter_core.utils import run_sync

from rotlab.exercises import boxes, engine, stand_ins

from . import bare
from . import sandbox as _sandbox
from .judge import GraderError, Verdict, judge
from .link import KernelLink

__all__ = ["groups", "check_again", "combine", "hidden_folders"]


def _package_folder(package: str, *sub) -> str | None:
    try:
        spec = importlib.util.find_spec(package)
    except (ImportError, ValueError):
        return None
    if spec is None or not spec.submodule_search_locations:
        return None
    for root in spec.submodule_search_locations:
        folder = os.path.join(root, *sub)
        if os.path.isdir(folder):
            return folder
    return None


def hidden_folders() -> list:
    """What the second run shows empty, found without importing it: the other rotation libraries at hand, scipy's
    ``spatial/transform`` (``Rotation``, ``Slerp``) and matplotlib's ``mplot3d`` (its ``_Quaternion`` multiplies,
    inverts and turns one vector onto another)."""
    return [f for f in (_package_folder("scipy", "spatial", "transform"), _package_folder("mpl_toolkits", "mplot3d"))
            if f]


def _exercise(spec):
    if isinstance(spec, Exception):
        return None
    ex = engine.EXERCISES.get(spec.exercise)
    if ex is None or ex.allow is None or not spec.args or spec.args[0][0] != "name":
        return None
    return ex


def groups(specs: dict, verdicts: dict) -> dict:
    """``{(allow, deny): [cell index, ...]}``: the check cells a second run checks (a passed function answer)."""
    out: dict = {}
    for index, (spec, _record, _source) in specs.items():
        ex = _exercise(spec)
        verdict = verdicts.get(index)
        if ex is None or verdict is None or not verdict.passed or not verdict.function:
            continue
        out.setdefault((tuple(ex.allow), tuple(ex.deny or ())), []).append(index)
    return out


class _Client:
    """What :class:`~rotlab.grading.link.KernelLink` needs of a client: ``kc`` and ``wait_for_reply``."""

    def __init__(self, km, kc, deadline: float):
        self.km, self.kc, self.deadline = km, kc, deadline

    def wait_for_reply(self, msg_id, timeout=None):
        """The shell reply to ``msg_id``; None past the deadline or once the kernel has died."""
        while True:
            left = self.deadline - time.monotonic()
            if left <= 0:
                return None
            try:
                msg = run_sync(self.kc.get_shell_msg)(timeout=min(left, 2.0))
            except Exception:  # noqa: BLE001 - queue.Empty: wait on, while the kernel lives
                if not run_sync(self.km.is_alive)():
                    return None
                continue
            if msg.get("parent_header", {}).get("msg_id") == msg_id:
                return msg


def _code_cells(nb, specs) -> list:
    """The notebook's code cells, in order, as the second kernel runs them: every one but the check cells."""
    out = []
    for index, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        if index in specs:
            continue  # a check cell: nothing of it defines an answer (the bare check() checks nothing anyway)
        out.append(cell.source)
    return out


def check_again(nb, specs: dict, indices: list, rule: tuple, *, cwd: str | None, kernel_name: str,
                deadline: float, keyframe_keys) -> dict:
    """``{cell index: Verdict | str}``: each check cell judged again in a bare kernel for ``rule``; a str says why
    the second run could not judge it."""
    allow, deny = rule
    with tempfile.TemporaryDirectory(prefix="rotlab-bare-") as folder:
        package = str(bare.build(folder, allow, deny, keyframe_keys=keyframe_keys))
        hide = hidden_folders()
        km = _sandbox.SandboxedKernelManager(kernel_name=kernel_name, package=package, hide=hide)
        km.client_class = "rotlab.grading.outputs.BoundedKernelClient"
        try:
            run_sync(km.start_kernel)(cwd=cwd)
        except Exception as exc:  # noqa: BLE001 - no second kernel: the cells cannot be confirmed
            km.remove_sandbox()
            return {i: f"its sandbox did not start ({exc})" for i in indices}
        kc = km.client()
        try:
            kc.start_channels(shell=True, iopub=False, stdin=False, hb=False, control=False)
            client = _Client(km, kc, deadline)
            if client.wait_for_reply(kc.kernel_info()) is None:
                return {i: "its kernel did not start in time" for i in indices}
            name = "_rotlab_bare_" + secrets.token_hex(8)
            reply = client.wait_for_reply(kc.execute(f"import rotlab.grading.agent as _a\n_a.install({name!r})\ndel _a",
                                                     silent=True, store_history=False, allow_stdin=False))
            if reply is None or reply["content"].get("status") != "ok":
                return {i: "the grader's agent could not be installed in it" for i in indices}
            for source in _code_cells(nb, specs):
                reply = client.wait_for_reply(kc.execute(f"{name}.run({source!r})", silent=True, store_history=False,
                                                         allow_stdin=False))
                if reply is None:
                    return {i: "the notebook's code did not finish within the time limit" for i in indices}
            link = KernelLink(client, name)
            out = {}
            for index in indices:
                spec, record, _source = specs[index]
                try:
                    out[index] = judge(link, spec, record)
                except GraderError as exc:
                    out[index] = f"the grader could not read the answer there: {exc}"
            return out
        finally:
            try:
                kc.stop_channels()
            except Exception:  # noqa: BLE001
                pass
            try:
                run_sync(km.shutdown_kernel)(now=True)
            except Exception:  # noqa: BLE001
                pass
            km.remove_sandbox()


class _Named:
    def __init__(self, name):
        self.__name__ = name


def combine(first: Verdict, second, function_name: str) -> Verdict:
    """The verdict of a check cell from its first run and its second (a Verdict, or why there is none)."""
    if isinstance(second, Verdict) and second.passed:
        return first
    ex = engine.EXERCISES.get(first.exercise)
    first.status = boxes.INVALID
    if isinstance(second, Verdict) and second.absent:
        first.message = stand_ins.ran_message(ex, _Named(function_name), [n for n in second.absent])
        first.graded = ("in the grader's second run, where the library has only what this exercise lets you use, it "
                        f"called {', '.join(second.absent)}")
        return first
    if isinstance(second, Verdict):
        why = second.graded or second.message
        first.message = (f"Your {function_name} passes where the whole library is at hand, but not where it has only "
                         f"what this exercise lets you use (the grader's second run): {why}")
        first.graded = f"the grader's second run, without the library: {why}"
        first.flags.append(f"{function_name} passed the first run and failed the second, without the library ({why})")
        return first
    first.message = (f"The grader could not check {function_name} a second time, without the library ({second}); "
                     "it earns nothing until a person has looked.")
    first.graded = f"no second run: {second}"
    first.flags.append(f"the second run of {function_name}, without the library, did not finish: {second}")
    return first
