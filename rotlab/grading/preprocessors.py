r"""rotlab's nbgrader preprocessors (imported by nbgrader from the course's ``nbgrader_config.py``).

``GradeOutsideKernel`` (in ``c.Autograde.autograde_preprocessors``, in place of nbgrader's ``Execute``)
    Runs the learner's notebook in a fresh kernel, as ``Execute`` does, but the
    kernel never sees a hidden test: each check cell runs without its hidden
    region. Before the first cell, it installs the grader's agent
    (:mod:`rotlab.grading.agent`) under a random name; after the last, it asks
    the agent for the answers of every check cell, as plain data, and decides
    the verdict here (:func:`rotlab.grading.judge.judge`), in this process. The
    check cell's outputs are then replaced by the grader's own: the feedback
    box and, when the cell earns nothing, an error with the reason. So nbgrader's
    ``SaveAutoGrades`` gives each cell exactly the grader's points; nothing the
    learner's code printed or raised there counts.

    What a check cell runs and its hidden cases come from the course's records
    in ``source/.hidden_tests/`` (:mod:`rotlab.grading.hidden`: data, never
    executed), each checked first against the hash ``make course`` recorded
    beside the gradebook; not from the gradebook's copy of the cell, and not
    from the submitted notebook. A record that differs stops the grading of the
    notebook (and so of its assignment, notebook by notebook) with an error
    naming the cell.

    A hard time limit per notebook (``time_limit``, seconds) kills the kernel's
    process group (not only interrupts it): that notebook fails with "autograde
    failed: time limit" in ``python -m rotlab.grading report``, and nbgrader goes
    on with the next one. A kernel that dies before that (the learner's code
    exited it) leaves every check cell of the notebook at 0, flagged for manual
    grading with that reason, instead of nbgrader dropping the notebook
    unexplained. A cell whose output does not come within ``iopub_timeout``
    (20 s here; nbclient's 4 s failed honest notebooks on a loaded machine)
    means code that broke the kernel's I/O thread: the cells after it do not
    run, the answers so far are graded over the shell channel, and the
    notebook is flagged with that reason.

    In autograde, each function answer that passed is checked again in a second sandboxed kernel per
    exercise rule, whose rotlab has no body for what the exercise asks for (``second_run``,
    :mod:`rotlab.grading.second_run`): what passes the first run by handing the work to the library,
    the record of library calls blinded, earns nothing there.

    Per notebook it writes ``rotlab-grading/<assignment>/<student>/<notebook>.json``
    under the course root (the verdicts, flags and seconds) for the report and
    the class's mistakes.

``OverwriteCells`` (in ``c.Autograde.sanitize_preprocessors``, in place of nbgrader's)
    nbgrader stores each check cell's checksum with its hidden tests, but the
    student's copy has them removed, so plain nbgrader warns "Attribute
    'checksum' ... has changed!" for every check cell (nbgrader issue #1961).
    This puts the hidden region back into an untouched released cell first.

``FlagTampering`` (after ``SaveAutoGrades``)
    Flags a notebook for manual grading (every grade cell: automatic score 0,
    "needs manual grade", the reasons as the answer cells' automatic comment)
    when the static scan (:mod:`rotlab.grading.scan`) finds tampering, a locked
    cell was edited, a check cell was deleted, or the grader's agent reported
    that the recording of library calls was blinded or the kernel did not answer.

``FeedbackForLearners`` (in ``c.GenerateFeedback.preprocessors``, after ``GetGrades``)
    The learner's feedback without the hidden tests (their inputs and expected
    values) and with each failed check's traceback cut to its last line.

:func:`use_in_validate` makes ``nbgrader validate`` run ``GradeOutsideKernel``
too (nbgrader's ``Validator`` has no setting for its preprocessors), so that a
notebook whose checker was rebound does not validate: validate then gives the
verdict of the same grader, without the hidden cases.
"""

from __future__ import annotations

import json
import os
import re
import secrets
import signal
import threading
import time
from pathlib import Path

import nbformat
from jupyter_client.manager import AsyncKernelManager
from jupyter_core.utils import run_sync
from nbclient import NotebookClient
from nbclient.exceptions import CellTimeoutError, DeadKernelError
from nbgrader import utils
from nbgrader.api import Gradebook, MissingEntry
from nbgrader.coursedir import CourseDirectory
from nbgrader.preprocessors import Execute, NbGraderPreprocessor
from nbgrader.preprocessors import OverwriteCells as _OverwriteCells
from traitlets import Bool, Integer, Unicode

from rotlab import regions
from rotlab.exercises import keyframe_keys
from rotlab.exercises.boxes import INVALID, NOT_ATTEMPTED
from rotlab.exercises.kernel import mark_run, stale_checks

from . import hidden as hidden_cases
from .hidden import HiddenTestsError
from .judge import GraderError, Verdict, judge, parse_check_call
from .link import _STR_REPR, MAX_ANSWER_BYTES, KernelLink as _KernelLink  # noqa: F401 - tests read them here
from .outputs import MAX_MESSAGE_BYTES, OutputBudget, cut_note
from .reports import RESULTS_DIR
from .scan import AGENT_PREFIX, scan_notebook
from . import sandbox as _sandbox
from . import second_run

__all__ = ["GradeOutsideKernel", "OverwriteCells", "FlagTampering", "FeedbackForLearners", "use_in_validate",
           "GradingTimeLimit", "results_path", "HIDDEN_BEGIN", "HIDDEN_END"]

HIDDEN_BEGIN, HIDDEN_END = regions.BEGIN_HIDDEN, regions.END_HIDDEN


class GradingTimeLimit(RuntimeError):
    """A notebook ran past its time limit; its kernel was killed."""


def _meta(cell) -> dict:
    return cell.get("metadata", {}).get("nbgrader", {}) or {}


def _points(cell) -> float:
    try:
        return float(_meta(cell).get("points", 0) or 0)
    except (TypeError, ValueError):
        return float("nan")


def strip_hidden(source: str) -> str:
    """A check cell's source without its hidden region (what the learner's kernel runs; rotlab.regions reads the
    markers as nbgrader's ClearHiddenTests does, tests/test_regions.py compares the two)."""
    return regions.strip(source, "hidden")


#: The first lines of every hidden region (rotlab.regions.GUARD): rotlab's grader never runs a hidden region,
#: the cases are data (rotlab.grading.hidden).
GUARD = regions.GUARD


def results_path(root, assignment, student, notebook) -> Path:
    return Path(root) / RESULTS_DIR / assignment / student / f"{notebook}.json"


class GradeOutsideKernel(OutputBudget, Execute):
    """nbgrader's Execute, with the verdict of every check cell decided in this process (module docstring).

    Its kernel's messages and outputs are bounded in bytes (:mod:`rotlab.grading.outputs`: the kernel
    client, :meth:`~rotlab.grading.outputs.OutputBudget.process_message`).
    """

    time_limit = Integer(240, help="Seconds a notebook may run, in all; then its kernel is killed").tag(config=True)

    # nbclient waits 4 s for a cell's output after its reply: too little on a loaded machine (a class graded on
    # every core, a hub under load), where an honest notebook then stopped with "Timeout waiting for IOPub output".
    iopub_timeout = Integer(20, allow_none=False, help="Seconds to wait for a cell's output after its reply").tag(
        config=True)

    sandbox = Unicode("bwrap", help="Where the learner's kernel runs: 'bwrap' (rotlab.grading.sandbox, required for "
                      f"autograde) or {_sandbox.OPT_OUT!r} (no sandbox: the learner's code runs with the grader's "
                      "rights; every row of the report says so)").tag(config=True)

    output_limit = Integer(20 << 20, help="Bytes of output (all MIME types) a notebook may send, in all; past them "
                           "its kernel is stopped, the output cut and the notebook flagged").tag(config=True)

    second_run = Bool(True, help="Check each passed function answer again in a kernel whose rotlab has no body for "
                      "what the exercise asks for (rotlab.grading.second_run); needs the sandbox").tag(config=True)

    def _use_sandbox(self, autograde: bool) -> str:
        """The sandbox this notebook's kernel runs in ("bwrap 0.12.0"), or "off"; autograde without one refuses."""
        if self.sandbox == _sandbox.OPT_OUT:
            self.kernel_manager_class = AsyncKernelManager
            return _sandbox.OPT_OUT
        if self.sandbox != "bwrap":
            raise _sandbox.SandboxUnavailable(f"c.GradeOutsideKernel.sandbox is {self.sandbox!r}: it can be 'bwrap' "
                                              f"or {_sandbox.OPT_OUT!r}")
        try:
            described = _sandbox.probe()
        except _sandbox.SandboxUnavailable:
            if autograde:
                raise
            # validate, which runs the learner's code on the learner's own account: without a sandbox here
            # (a laptop without bubblewrap) it still runs, as the learner's own kernel would.
            self.log.warning("rotlab: no sandbox on this machine; validating without one")
            self.kernel_manager_class = AsyncKernelManager
            return _sandbox.OPT_OUT
        self.kernel_manager_class = _sandbox.SandboxedKernelManager
        return described

    def process_message(self, msg, cell, cell_index):
        """:class:`~rotlab.grading.outputs.OutputBudget`'s, which counts every message's bytes (and keeps none past
        ``max_output_bytes``); past ``output_limit`` bytes sent, the kernel is stopped too: a flood would otherwise
        go on until the time limit."""
        out = super().process_message(msg, cell, cell_index)  # raises CellExecutionComplete on idle (not counted)
        if self._output_spent > self.output_limit and not self._output_cut:
            self._output_cut = True
            self._stop_kernel()
        return out

    def preprocess(self, nb, resources, km=None):
        ids = (resources or {}).get("nbgrader", {}) or {}
        sandboxed = self._use_sandbox(bool(ids.get("db_url")))
        try:
            specs = self._specs(nb, ids)
        except HiddenTestsError as exc:  # nbgrader logs it and goes on with the next notebook
            self.log.error("rotlab: %s", exc)
            self._write_results(ids, {"status": "hidden tests", "reason": str(exc)})
            raise
        self._killed = False
        self._output_cut = False
        self.reset_output_budget()
        started = time.monotonic()
        verdicts, flags, stopped = {}, [], None
        # As nbconvert's ExecutePreprocessor.preprocess (nbgrader's Execute adds none of its own), with the
        # agent installed first and the verdicts decided before the kernel goes.
        NotebookClient.__init__(self, nb, km)
        self.reset_execution_trackers()
        self._check_assign_resources(resources)
        watchdog = threading.Timer(self.time_limit, self._kill)
        watchdog.daemon = True
        try:
            with self.setup_kernel():
                watchdog.start()
                info = self.wait_for_reply(self.kc.kernel_info())
                self.nb.metadata["language_info"] = info["content"]["language_info"]
                name = AGENT_PREFIX + "_" + secrets.token_hex(8)
                self._run_silently(f"import rotlab.grading.agent as _a\n_a.install({name!r})\ndel _a")
                stale = {}
                stopped, readable = self._run_cells(resources, specs, stale)
                if stopped:
                    flags.append(stopped)
                link = _KernelLink(self, name)
                for index, (spec, hidden, source) in specs.items():
                    if not readable:
                        verdicts[index] = _failed_verdict(getattr(spec, "exercise", "?"),
                                                          f"{stopped}, so the grader could not read this answer")
                    elif index in stale:  # the answer cell failed: what its names hold is from before
                        verdicts[index] = Verdict(spec.exercise, NOT_ATTEMPTED, stale[index])
                    else:
                        verdicts[index] = self._judge(link, spec, hidden)
                flags += self.output_flags()
        except Exception as exc:
            if self._killed:
                self._write_results(ids, {"status": "time limit", "limit": self.time_limit, "sandbox": sandboxed})
                raise GradingTimeLimit(f"the notebook ran past its time limit of {self.time_limit} s; "
                                       "its kernel was killed") from None
            raise
        finally:
            watchdog.cancel()
        second = {}
        if ids.get("db_url") and sandboxed != _sandbox.OPT_OUT and self.second_run:
            second = self._second_run(resources, specs, verdicts)
        for index, (spec, hidden, source) in specs.items():
            cell = self.nb.cells[index]
            cell.source = source
            verdict = verdicts[index]
            cell.outputs = self._outputs(verdict)
            flags += [f"{_meta(cell).get('grade_id')}: {f}" for f in verdict.flags]
        record = {"status": "kernel stopped" if stopped else "graded", "seconds": round(time.monotonic() - started, 2),
                  "limit": self.time_limit, "sandbox": sandboxed, "second_run": second, "flags": flags,
                  "cells": {_meta(self.nb.cells[i]).get("grade_id"): v.as_dict() for i, v in verdicts.items()}}
        self.nb.metadata["rotlab_grading"] = {"flags": flags}
        self._write_results(ids, record)
        return self.nb, self.resources

    def _second_run(self, resources, specs, verdicts) -> dict:
        """Each passed function answer judged again where the library cannot stand in (rotlab.grading.second_run).

        One bare kernel per exercise rule, all of them within ``time_limit`` seconds in all; the verdicts in
        ``verdicts`` are replaced by the combined ones. Gives what the results file records of it.
        """
        todo = second_run.groups(specs, verdicts)
        if not todo:
            return {"kernels": 0, "cells": 0, "seconds": 0.0}
        started = time.monotonic()
        deadline = started + self.time_limit
        kernel_name = self.kernel_name or self.nb.metadata.get("kernelspec", {}).get("name", "python3")
        cwd = (resources or {}).get("metadata", {}).get("path") or None
        keys = keyframe_keys().tolist()
        failed = 0
        for rule, indices in todo.items():
            results = second_run.check_again(self.nb, specs, indices, rule, cwd=cwd, kernel_name=kernel_name,
                                             deadline=deadline, keyframe_keys=keys)
            for index in indices:
                spec = specs[index][0]
                name = next((a[1] for a in spec.args[:1] if a[0] == "name"), "function")
                before = verdicts[index].passed
                verdicts[index] = second_run.combine(verdicts[index], results[index], name)
                failed += before and not verdicts[index].passed
        return {"kernels": len(todo), "cells": sum(len(v) for v in todo.values()), "failed": failed,
                "seconds": round(time.monotonic() - started, 2)}

    def create_kernel_manager(self):
        """nbclient's kernel manager, with rotlab's bounded client (:class:`~rotlab.grading.outputs.BoundedKernelClient`)."""
        km = super().create_kernel_manager()
        km.client_class = "rotlab.grading.outputs.BoundedKernelClient"
        return km

    # -- steps ------------------------------------------------------------------------------
    def _specs(self, nb, ids) -> dict:
        """Per check cell: (its check call, its hidden cases or None, its own source); the cell keeps the check call.

        In autograde, the check call that runs is the course's: its record in ``source/`` (rotlab.grading.hidden),
        checked against the hash ``make course`` recorded beside the gradebook (HiddenTestsError, naming the
        cell, when it differs), never the gradebook's or the submitted notebook's text. In validate (no
        gradebook) the learner's copy has no hidden cases: its check cells run as they are, without them.
        """
        records = self._records(ids) if ids.get("db_url") else {}
        specs = {}
        for index, cell in enumerate(nb.cells):
            if not (utils.is_grade(cell) and cell.cell_type == "code"):
                continue
            record = records.get(_meta(cell).get("grade_id"))
            if record is not None and _points(cell) != record.points:
                # nbgrader gives the gradebook's max_score; a record made for other points is from another course
                raise HiddenTestsError(f"check cell {record.grade_id} is worth {_points(cell):g} points in the "
                                       f"gradebook and {record.points:g} in its hidden cases' record: run "
                                       "tools/make_course.py and nbgrader generate_assignment again")
            visible = record.source if record is not None else strip_hidden(cell.source)
            try:
                spec = parse_check_call(visible)
                if record is not None and spec.exercise != record.exercise:
                    raise ValueError(f"the check call is for {spec.exercise}, its hidden cases for {record.exercise}")
            except (ValueError, SyntaxError) as exc:
                spec = exc
            specs[index] = (spec, record, cell.source)
            cell.source = visible
        return specs

    def _records(self, ids) -> dict:
        coursedir = CourseDirectory(config=self.config)
        return hidden_cases.load(coursedir.root, Path(coursedir.root) / coursedir.source_directory,
                                 ids["assignment"], ids["notebook"])

    def _run_cells(self, resources, specs=None, stale=None):
        """Run the notebook's cells: (why the run stopped early or None, whether the kernel can still be asked).

        As the learner's kernel does (:mod:`rotlab.exercises.kernel`), the names a cell assigns are marked
        when it fails and cleared when a later cell assigns them cleanly; a check cell (in ``specs``) that
        passes a marked name gets, in ``stale``, the message the learner's ``check`` shows for it, so the
        grader does not grade a value left from before.
        """
        failed = {}
        for index, cell in enumerate(self.nb.cells):
            if stale is not None and specs and index in specs and not isinstance(specs[index][0], Exception):
                message = stale_checks(cell.source, failed).get(specs[index][0].exercise)
                if message:
                    stale[index] = message
            unanswering = (f"the kernel stopped answering at cell {index + 1} (it ran past {self.timeout} s "
                           "and did not answer after an interrupt)")
            try:
                self.preprocess_cell(cell, resources, index)
            except CellTimeoutError as exc:
                if self._killed:
                    raise
                if "IOPub" not in str(exc) or not self._answers():
                    # no reply; or the reply came, its output did not, and now nothing answers (an endless
                    # loop that ignores the interrupt leaves the cell's output waiting)
                    return unanswering, False
                # The cell ran (its reply came) but its output did not, within iopub_timeout: learner code that
                # broke the kernel's I/O thread (a patched builtin it uses, say), or a message over the client's
                # bound (rotlab.grading.outputs), which closes the output channel. Later cells would each block on
                # their output; the answers so far come over the shell channel.
                cell.outputs.append(nbformat.v4.new_output("stream", name="stderr", text=cut_note(self.max_output_bytes)))
                return (f"the kernel's output stopped at cell {index + 1} (nothing came for {self.iopub_timeout} s "
                        "after the cell ran: its I/O was broken, or it sent a message over the grader's "
                        f"{MAX_MESSAGE_BYTES:,} bytes); the cells after it did not run"), True
            except DeadKernelError:
                if self._killed:
                    raise
                if self._output_cut:
                    return (f"the notebook's output passed {self.output_limit / 2**20:g} MB at cell {index + 1}: the "
                            "grader stopped its kernel and cut the output"), False
                # The learner's code ended its own kernel: no answer can be read, and nbgrader would drop the
                # notebook ("Removing failed assignment") with no reason given.
                return f"the kernel stopped answering at cell {index + 1} (it died)", False
            if self._timed_out(cell) and not self._answers():
                # Past nbgrader's per-cell timeout, interrupted, and still no reply: an endless loop that ignores
                # interrupts, or learner code that broke the kernel's event loop (a patched builtin it uses).
                # Every later cell would wait as long again, up to the time limit.
                return unanswering, False
            if cell.cell_type == "code" and index not in (specs or {}):
                mark_run(failed, cell.source, next((o.get("ename") for o in cell.get("outputs", [])
                                                    if o.get("output_type") == "error"), None))
        return None, True

    @staticmethod
    def _timed_out(cell) -> bool:
        return any(o.get("output_type") == "error" and o.get("ename") == "CellTimeoutError"
                   for o in cell.get("outputs", []))

    def _answers(self, seconds: float = 10.0) -> bool:
        """Whether the kernel answers a request on its shell channel within ``seconds``."""
        msg_id = self.kc.kernel_info()
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            try:
                reply = run_sync(self.kc.get_shell_msg)(timeout=max(0.1, deadline - time.monotonic()))
            except Exception:  # noqa: BLE001 - queue.Empty, or the channel closed: no answer
                return False
            if reply.get("parent_header", {}).get("msg_id") == msg_id:
                return True
        return False

    def _run_silently(self, code: str) -> None:
        msg_id = self.kc.execute(code, silent=True, store_history=False, allow_stdin=False)
        reply = self.wait_for_reply(msg_id)
        if reply is None or reply["content"].get("status") != "ok":
            raise GraderError("the grader's agent could not be installed in the kernel")

    def _judge(self, link, spec, hidden):
        if isinstance(spec, Exception):
            return _failed_verdict("?", f"this check cell has no check call the grader can read ({spec})")
        try:
            return judge(link, spec, hidden)
        except GraderError as exc:
            v = _failed_verdict(spec.exercise, f"the grader could not read this answer from the kernel: {exc}")
            v.flags.append(f"the grader could not read the answer from the kernel ({exc})")
            return v

    def _kill(self) -> None:
        """The time limit: kill the kernel (and, in the sandbox, everything it started)."""
        self._killed = True
        self._stop_kernel()

    def _stop_kernel(self) -> None:
        try:
            pid = self.km.provisioner.pid if self.km is not None and self.km.provisioner is not None else None
        except AttributeError:
            pid = None
        if pid:
            try:
                os.killpg(pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError, OSError):
                try:
                    os.kill(pid, signal.SIGKILL)
                except OSError:
                    pass

    @staticmethod
    def _outputs(verdict) -> list:
        fb = verdict.feedback
        outs = [nbformat.v4.new_output("display_data", data={"text/plain": repr(fb), "text/html": fb._repr_html_()})]
        if not verdict.passed:
            why = verdict.graded or "the check above"
            evalue = f"{fb}\n[graded] {why}"
            outs.append(nbformat.v4.new_output("error", ename="ExerciseCheckFailed", evalue=evalue,
                                               traceback=[f"ExerciseCheckFailed: {evalue}"]))
        return outs

    def _write_results(self, ids, record) -> None:
        if not ids.get("student"):
            return
        coursedir = CourseDirectory(config=self.config)
        path = results_path(coursedir.root, ids["assignment"], ids["student"], ids["notebook"])
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(record, indent=1), encoding="utf-8")


def _failed_verdict(exercise, message):
    return Verdict(exercise, INVALID, message[0].upper() + message[1:] + ".")


class OverwriteCells(_OverwriteCells):
    """nbgrader's OverwriteCells, without the false "checksum has changed" for released check cells."""

    def preprocess_cell(self, cell, resources, cell_index):
        grade_id = _meta(cell).get("grade_id")
        if grade_id is not None:
            try:
                source_cell = self.gradebook.find_source_cell(grade_id, self.notebook_id, self.assignment_id)
            except MissingEntry:
                source_cell = None
            if (source_cell is not None and source_cell.locked and cell.source != source_cell.source
                    and cell.source == strip_hidden(source_cell.source)):
                cell.source = source_cell.source  # the released cell, untouched: put the hidden tests back
        return super().preprocess_cell(cell, resources, cell_index)


class FlagTampering(NbGraderPreprocessor):
    """Flag a notebook for manual grading when its code tampers with the library, the grader or the test cells."""

    def preprocess(self, nb, resources):
        ids = resources["nbgrader"]
        notebook_id, assignment_id, student_id = ids["notebook"], ids["assignment"], ids["student"]
        reasons = []
        with Gradebook(ids["db_url"]) as gb:
            source_nb = gb.find_notebook(notebook_id, assignment_id)
            source_cells = {c.name: c for c in source_nb.source_cells}
            submitted = self._submitted(nb, notebook_id, assignment_id, student_id)
            reasons += scan_notebook(submitted)
            present = set()
            for cell in submitted.cells:
                gid = _meta(cell).get("grade_id")
                if gid is None:
                    continue
                present.add(gid)
                src = source_cells.get(gid)
                if src is not None and src.locked and cell.source not in (src.source, strip_hidden(src.source)):
                    reasons.append(f"the locked cell {gid} was edited (nbgrader graded the original)")
            for gc in source_nb.grade_cells:
                if gc.name not in present:
                    reasons.append(f"the check cell {gc.name} was deleted")
            reasons += list(nb.metadata.get("rotlab_grading", {}).get("flags", []))
            if reasons:
                self.log.warning("rotlab: %s/%s/%s needs manual grading: %s", student_id, assignment_id,
                                 notebook_id, "; ".join(reasons))
                for gc in source_nb.grade_cells:
                    grade = gb.find_grade(gc.name, notebook_id, assignment_id, student_id)
                    grade.auto_score = 0.0
                    grade.needs_manual_grade = True
                comment = "rotlab: flagged for manual grading: " + "; ".join(reasons)
                for sc in source_nb.solution_cells:
                    c = gb.find_comment(sc.name, notebook_id, assignment_id, student_id)
                    c.auto_comment = comment
                gb.db.commit()
        nb.metadata["rotlab_integrity"] = reasons
        return nb, resources

    def _submitted(self, nb, notebook_id, assignment_id, student_id):
        coursedir = CourseDirectory(config=self.config)
        path = Path(coursedir.format_path(coursedir.submitted_directory, student_id, assignment_id)) / f"{notebook_id}.ipynb"
        if path.exists():
            return nbformat.read(str(path), as_version=4)
        self.log.warning("rotlab: no submitted file %s; scanning the autograded copy", path)
        return nb


class FeedbackForLearners(NbGraderPreprocessor):
    """The learner's feedback without the hidden tests: no hidden inputs, expected values or test code."""

    def preprocess_cell(self, cell, resources, cell_index):
        if cell.cell_type == "code" and HIDDEN_BEGIN in cell.source:
            cell.source = strip_hidden(cell.source)
            for out in cell.get("outputs", []):
                if out.get("output_type") == "error":
                    out["traceback"] = [f"{out.get('ename', 'Error')}: {out.get('evalue', '')}"]
        return cell, resources


def use_in_validate() -> None:
    """Make ``nbgrader validate`` execute with :class:`GradeOutsideKernel` (call it from nbgrader_config.py)."""
    from nbgrader.validator import Validator

    trait = Validator.class_traits()["preprocessors"]
    (default,) = trait.default_args  # traitlets keeps a List's default here (it is copied for each Validator)
    trait.default_args = ([GradeOutsideKernel if p is Execute else p for p in default],)

