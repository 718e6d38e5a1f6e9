r"""The grader's agent in a learner's kernel: it hands over answers, never verdicts.

When a notebook is graded (:class:`rotlab.grading.preprocessors.GradeOutsideKernel`), the
grader starts the learner's kernel, installs this agent *before* any of the
learner's cells run, runs the notebook, and then asks the agent, through the
kernel's ``user_expressions`` (no cell is run for it), for

* :meth:`Agent.values`: the values of the names a check cell passes to
  ``check(...)`` (the learner's answers), as plain data; a function is given a
  handle instead, with what reading its code finds
  (:func:`~rotlab.exercises.stand_ins.library_stand_ins`);
* :meth:`Agent.call`: what a learner's function returns on the grader's inputs,
  with the library functions it ran and anything that blinded that record
  (:mod:`rotlab.grading.recorder`).

Every request and every answer is JSON text (:mod:`rotlab.grading.plain`).
The agent knows no expected value, tolerance or comparison: those stay in the
grader's process. What the learner's code does to the agent (replace it, feed
it other answers) can change the answers it reports, never the grader's
verdict on them; the agent reports what it can see of such meddling (threads
the notebook started, the recording switched off) so that the grader can flag
the notebook for a person to grade.
"""

from __future__ import annotations

import contextlib
import functools
import io
import sys
import threading
import warnings

import numpy as np

from rotlab.exercises.engine import EXERCISES
from rotlab.exercises.stand_ins import answer_stand_ins, library_name

from . import learner_side, plain, recorder

__all__ = ["Agent", "install"]


class Agent:
    """Answers the grader's requests in the learner's kernel (see the module docstring)."""

    # No instance attributes can be added: a notebook cannot put its own ``call`` on the agent it found.
    __slots__ = ("_ns", "_functions", "_baseline", "_dumps", "_loads", "_encode", "_decode")

    def __init__(self, namespace: dict):
        self._ns = namespace
        self._functions: dict = {}
        self._baseline = {t.ident for t in threading.enumerate()}
        self._dumps, self._loads, self._encode, self._decode = plain.dumps, plain.loads, plain.encode, plain.decode

    # -- requests ---------------------------------------------------------------
    def values(self, request: str) -> str:
        """``{"exercise": id, "names": [...]}`` -> ``{"values": [...]}``: each an encoded value or ``{"missing": why}``."""
        try:
            req = self._loads(request)
            exercise = str(req.get("exercise", ""))
            out = [self._value(str(name), exercise) for name in req["names"]]
            return self._dumps({"values": out})
        except Exception as exc:  # noqa: BLE001 - report, never raise into the grader's request
            return self._dumps({"error": f"{type(exc).__name__}: {exc}"})

    def call(self, request: str) -> str:
        """``{"handle": h, "args": [...], "kwargs": {...}}`` -> what the function returned or raised, and what ran."""
        try:
            req = self._loads(request)
            func = self._functions[int(req["handle"])]
            args = [self._decode(a) for a in req["args"]]
            kwargs = {str(k): self._decode(v) for k, v in req.get("kwargs", {}).items()}
        except Exception as exc:  # noqa: BLE001
            return self._dumps({"error": f"{type(exc).__name__}: {exc}"})
        before = [a.copy() if isinstance(a, np.ndarray) else None for a in args]
        result: dict = {}
        sink = io.StringIO()
        with recorder.recording() as rec:
            try:
                with np.errstate(all="ignore"), warnings.catch_warnings(), \
                        contextlib.redirect_stdout(sink), contextlib.redirect_stderr(sink):
                    warnings.simplefilter("ignore")
                    out = learner_side.call(func, args, kwargs)
                result["out"] = self._encode(out)
            except BaseException as exc:  # noqa: BLE001 - the learner's exception is an answer too
                if isinstance(exc, (KeyboardInterrupt, SystemExit)):
                    result["raised"] = {"type": type(exc).__name__, "module": "builtins", "message": "interrupted"}
                else:
                    result["raised"] = {"type": type(exc).__name__, "module": type(exc).__module__,
                                        "message": str(exc)[:2000]}
        after = []
        for old, new in zip(before, args):
            after.append(self._encode(new) if old is not None and (old.shape != new.shape or
                                                                   not np.array_equal(old, new, equal_nan=True)) else None)
        if any(a is not None for a in after):
            result["args_after"] = after
        tampering = list(rec.tampering)
        extra = [t for t in threading.enumerate() if t.ident not in self._baseline and t.is_alive()]
        if extra:
            tampering.append(f"a thread the notebook started ({extra[0].name}) is running, and work done there is "
                             "not seen")
        result["entries"] = [list(e) for e in rec.entries]
        result["tampering"] = tampering
        try:
            return self._dumps(result)
        except plain.PlainDataError as exc:
            return self._dumps({"raised": {"type": "ValueError", "module": "builtins", "message": str(exc)},
                                "entries": result["entries"], "tampering": tampering})

    # -- helpers ----------------------------------------------------------------
    def _value(self, name: str, exercise: str):
        if not name.isidentifier():
            return {"missing": f"{name!r} is not a name"}
        if name not in self._ns:
            return {"missing": f"name {name!r} is not defined"}
        value = self._ns[name]
        if isinstance(value, type):
            return {"t": "class", "name": getattr(value, "__name__", "?")}
        if callable(value) and not _is_quaternion(value):
            handle = len(self._functions)
            self._functions[handle] = value
            found, direct = self._static_stand_ins(value, exercise)
            return {"t": "function", "handle": handle, "name": _name(value, name), "static": found, "direct": direct}
        try:
            return self._encode(value)
        except plain.PlainDataError as exc:
            return {"missing": str(exc)}

    @staticmethod
    def _static_stand_ins(func, exercise: str):
        """What reading ``func``'s code finds (library_stand_ins), and the library function it is, if it is one."""
        ex = EXERCISES.get(exercise)
        if ex is None or ex.allow is None:
            return [], None
        found = answer_stand_ins(func, ex)
        direct = library_name(func.func if isinstance(func, functools.partial) else func)
        return found, (None if direct is None else direct[1])


def _is_quaternion(value) -> bool:
    t = type(value)
    return t.__name__ == "Quaternion" and t.__module__.startswith("rotlab")


def _name(func, default: str) -> str:
    name = getattr(func, "__name__", None)
    return name if isinstance(name, str) and name.isidentifier() else default


def install(name: str) -> None:
    """Put an :class:`Agent` into the kernel's user namespace under ``name`` (the grader's random name)."""
    from IPython import get_ipython

    shell = get_ipython()
    ns = shell.user_ns if shell is not None else sys.modules["__main__"].__dict__
    ns[name] = Agent(ns)
