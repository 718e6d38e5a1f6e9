r"""The grader's verdict on one check cell, decided in the grader's own process.

The learner's kernel hands over answers (:mod:`rotlab.grading.agent`), as
plain JSON data; everything that decides points is here, in a process that
never ran the learner's code:

* :func:`parse_check_call` reads a check cell (``feedback = check("euler-80",
  angles, seq=seq, degrees=degrees)``) for the exercise and the names of its
  answers;
* :func:`judge` asks the kernel for those values, rebuilds them, and runs the
  same :func:`rotlab.exercises.feedback` a learner's ``check()`` runs, here.
  A learner's function is a :class:`RemoteFunction`: calling it sends the
  inputs to the kernel and returns what the learner's function returned there,
  so the checker asks for exactly the inputs it needs (a run that meets an
  input it has no result for stops, the kernel is asked, and the checker runs
  again from the start: it is deterministic, and each round costs one request).
  Then, for a function, the course's hidden cases (:mod:`rotlab.grading.hidden`:
  a record of inputs and expected values, data checked by a checker of this
  package) run here too, on inputs the learner never saw;
* library functions the learner's function ran (recorded in the kernel) make
  the case earn nothing; an attempt to blind that record flags the notebook
  for a person (:attr:`Verdict.flags`).

>>> link = LocalLink({"angles": [10.0, 20.0, 30.0], "seq": "yxz", "degrees": True})
>>> v = judge(link, parse_check_call('feedback = check("euler-80", angles, seq=seq, degrees=degrees)'))
>>> v.passed, v.status
(False, 'wrong')
>>> judge(LocalLink({}), parse_check_call('feedback = check("euler-80", angles, seq=seq, degrees=True)')).message
"The answer cell did not run, or it failed: name 'angles' is not defined. Run the cell that defines angles (fix it first if it shows an error), then this one."
"""

from __future__ import annotations

import ast
import json
from dataclasses import dataclass, field

import numpy as np

from rotlab.exercises import boxes, engine, stand_ins

from . import hidden as hidden_cases
from . import plain
from .agent import Agent
from .bare import ABSENT_MODULE, ABSENT_TYPE, absent_names

__all__ = ["CheckSpec", "parse_check_call", "judge", "Verdict", "RemoteFunction", "LocalLink", "GraderError"]

#: Round trips allowed for one check cell (each checker run that meets a new input costs one).
MAX_ROUNDS = 400


class GraderError(RuntimeError):
    """The kernel gave no usable answer (no reply, a malformed message, too many requests)."""


class _NeedCall(BaseException):
    """A RemoteFunction met an input it has no result for (BaseException: no checker's ``except`` stops it)."""

    def __init__(self, fn, args, kwargs):
        super().__init__("need a call")
        self.fn, self.args, self.kwargs = fn, args, kwargs


@dataclass(frozen=True)
class CheckSpec:
    """A check cell's ``check(...)`` call: the exercise id and, for each argument, a name or a constant."""

    exercise: str
    args: tuple       # (("name", "angles") | ("const", value), ...)
    kwargs: tuple     # ((key, ("name", ...) | ("const", ...)), ...)

    def names(self) -> list:
        out = []
        for kind, v in [*self.args, *(a for _, a in self.kwargs)]:
            if kind == "name" and v not in out:
                out.append(v)
        return out


def parse_check_call(source: str) -> CheckSpec:
    """The first ``check("id", ...)`` call of a check cell's source (answers: names or literal constants).

    >>> parse_check_call('feedback = check("euler-80", angles, seq=seq, degrees=True)\\ndisplay(feedback)')
    CheckSpec(exercise='euler-80', args=(('name', 'angles'),), kwargs=(('seq', ('name', 'seq')), ('degrees', ('const', True))))
    """
    tree = ast.parse(source)
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "check"
                and node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str)):
            def arg(n):
                if isinstance(n, ast.Name):
                    return ("name", n.id)
                try:
                    return ("const", ast.literal_eval(n))
                except ValueError:
                    raise ValueError(f"check cell argument {ast.unparse(n)!r} is neither a name nor a constant") from None
            return CheckSpec(node.args[0].value, tuple(arg(a) for a in node.args[1:]),
                             tuple((k.arg, arg(k.value)) for k in node.keywords))
    raise ValueError("no check(\"exercise-id\", ...) call in this check cell")


class LocalLink:
    """A link to an :class:`~rotlab.grading.agent.Agent` in this process (tests; JSON text still crosses)."""

    def __init__(self, namespace: dict):
        self.agent = Agent(namespace)

    def request(self, method: str, text: str) -> str:
        return getattr(self.agent, method)(text)


def _request(link, method: str, payload: dict) -> dict:
    try:
        reply = plain.loads(link.request(method, plain.dumps(payload)))
    except GraderError:
        raise
    except (ValueError, TypeError, json.JSONDecodeError) as exc:
        raise GraderError(f"the kernel's answer to {method} was not plain data ({exc})") from None
    if not isinstance(reply, dict):
        raise GraderError(f"the kernel's answer to {method} was not an object")
    if "error" in reply:
        raise GraderError(f"the kernel could not answer {method}: {reply['error']}")
    return reply


def _raise_like(info: dict):
    base = plain.exception_type(str(info.get("type", "Exception")), str(info.get("module", "builtins")))
    message = str(info.get("message", ""))
    cls = type(base.__name__, (base,), {"__str__": lambda self: message, "__module__": base.__module__})
    return cls(message)


class RemoteFunction:
    """The grader's handle on a learner's function in the kernel: calls go there, results come back as data."""

    _rotlab_remote = True

    def __init__(self, link, handle: int, name: str, static_stand_ins=(), static_direct=None):
        self._link, self._handle = link, handle
        self.__name__ = self.__qualname__ = name
        self.static_stand_ins = list(static_stand_ins)
        self.static_direct = static_direct
        self._results: dict = {}
        self.calls = 0

    def _key(self, args, kwargs) -> str:
        return plain.dumps(plain.encode([list(args), dict(kwargs)]))

    def __call__(self, *args, **kwargs):
        key = self._key(args, kwargs)
        res = self._results.get(key)
        if res is None:
            raise _NeedCall(self, args, kwargs)
        for a, after in zip(args, res.get("args_after") or ()):
            if after is not None and isinstance(a, np.ndarray):
                try:
                    np.copyto(a, plain.decode(after))
                except (ValueError, TypeError):
                    pass
        if "raised" in res:
            raise _raise_like(res["raised"])
        return plain.decode(res["out"])

    def _fetch(self, args, kwargs) -> None:
        payload = {"handle": self._handle, "args": [plain.encode(a) for a in args],
                   "kwargs": {k: plain.encode(v) for k, v in kwargs.items()}}
        reply = _request(self._link, "call", payload)
        if "out" not in reply and "raised" not in reply:
            raise GraderError("the kernel's answer to a call had neither a result nor an exception")
        _check_call_reply(reply)
        self._results[self._key(args, kwargs)] = reply
        self.calls += 1

    def entries(self) -> list:
        seen, out = set(), []
        for res in self._results.values():
            for e in res.get("entries", ()):
                if isinstance(e, list) and len(e) == 2 and tuple(e) not in seen:
                    seen.add(tuple(e))
                    out.append(tuple(e))
        return out

    def absent(self) -> list:
        """The library functions it reached for that were not there (the second run: rotlab.grading.bare)."""
        return absent_names(res["raised"].get("message", "") for res in self._results.values()
                            if isinstance(res.get("raised"), dict) and res["raised"].get("type") == ABSENT_TYPE
                            and res["raised"].get("module") == ABSENT_MODULE)

    def tampering(self) -> list:
        out = []
        for res in self._results.values():
            for t in res.get("tampering", ()):
                if isinstance(t, str) and t not in out:
                    out.append(t)
        return out


def _check_call_reply(reply: dict) -> None:
    """Refuse, before any checker sees it, a call's answer that is not what the grader reads (GraderError)."""
    try:
        if "out" in reply:
            plain.decode(reply["out"])
        for after in _list(reply.get("args_after")):
            if after is not None:
                plain.decode(after)
    except plain.PlainDataError as exc:
        raise GraderError(f"the learner's function returned what the grader does not read ({exc})") from None
    if "raised" in reply:
        info = reply["raised"]
        if not isinstance(info, dict):
            raise GraderError("the kernel's answer to a call was malformed")
        reply["raised"] = {k: _short(info.get(k, default), 2000)
                           for k, default in (("type", "Exception"), ("module", "builtins"), ("message", ""))}
    reply["entries"], reply["tampering"] = _list(reply.get("entries")), _list(reply.get("tampering"))


def _rounds(run):
    """``run()`` again after each input a RemoteFunction had no result for has been fetched."""
    for _ in range(MAX_ROUNDS):
        try:
            return run()
        except _NeedCall as need:
            need.fn._fetch(need.args, need.kwargs)
    raise GraderError(f"the check needed more than {MAX_ROUNDS} calls of the learner's function")


@dataclass
class Verdict:
    """The grader's verdict on one check cell: what the feedback box says, and why the points were given or not."""

    exercise: str
    status: str
    message: str
    graded: str = ""              # why no points, beyond the feedback ("hidden case 2 of 6: wrong result")
    flags: list = field(default_factory=list)   # reasons for a person to grade the notebook
    calls: int = 0
    function: bool = False        # the answer checked is a learner's function
    absent: list = field(default_factory=list)  # library functions it reached for that were not there

    @property
    def passed(self) -> bool:
        return self.status == boxes.CORRECT and not self.graded

    @property
    def feedback(self) -> boxes.Feedback:
        ex = engine.EXERCISES.get(self.exercise)
        return boxes.Feedback(self.exercise, ex.title if ex else "unknown exercise", self.status, self.message)

    def as_dict(self) -> dict:
        return {"exercise": self.exercise, "status": self.status, "message": self.message, "graded": self.graded,
                "flags": list(self.flags), "passed": self.passed, "calls": self.calls}


def _handle(value) -> int:
    if type(value) is not int or not 0 <= value < 1_000_000:
        raise GraderError("the kernel's answer named a function by a malformed handle")
    return value


def _list(value) -> list:
    if value is None:
        return []
    if not isinstance(value, list) or len(value) > 1000:
        raise GraderError("the kernel's answer was malformed (a list expected)")
    return value


def _short(value, limit: int = 200) -> str:
    """A name the kernel sent, as a string of at most ``limit`` characters (only ever shown, never run)."""
    return str(value)[:limit] if isinstance(value, (str, int, float)) else "?"


def _missing_message(name: str, why: str) -> str:
    if why.startswith("name ") and why.endswith("is not defined"):
        return engine.not_run_message(name)  # what the learner's kernel shows for the same check cell
    return f"{name} cannot be graded: {why}."


def judge(link, spec: CheckSpec, hidden: hidden_cases.Record | None = None) -> Verdict:
    """The verdict on one check cell (see the module docstring); ``hidden``: the check cell's hidden cases.

    ``hidden`` is the course's record for the cell (:mod:`rotlab.grading.hidden`): inputs and expected values
    as data, checked by a checker of this package chosen by its id. No text read from the gradebook or a
    notebook is executed here.
    """
    names = spec.names()
    reply = _request(link, "values", {"exercise": spec.exercise, "names": names}) if names else {"values": []}
    got = reply.get("values")
    if not isinstance(got, list) or len(got) != len(names):
        raise GraderError("the kernel's answer to values did not match the request")
    values, functions = {}, []
    for name, data in zip(names, got):
        if isinstance(data, dict) and "missing" in data:
            return Verdict(spec.exercise, boxes.NOT_ATTEMPTED, _missing_message(name, _short(data["missing"], 500)))
        if isinstance(data, dict) and data.get("t") == "function":
            fn = RemoteFunction(link, _handle(data.get("handle")), _short(data.get("name", name)),
                                [_short(s) for s in _list(data.get("static"))],
                                _short(data["direct"]) if isinstance(data.get("direct"), str) else None)
            functions.append(fn)
            values[name] = fn
        elif isinstance(data, dict) and data.get("t") == "class":
            values[name] = type(_short(data.get("name", "Class")) or "Class", (), {})
        else:
            try:
                values[name] = plain.decode(data)
            except plain.PlainDataError as exc:  # what no answer is (MemoryError, RecursionError included): a person looks
                return Verdict(spec.exercise, boxes.INVALID, f"{name} cannot be graded: {exc}.",
                               flags=[f"the kernel's answer {name} is not an answer the grader reads ({exc})"])

    def value(a):
        return values[a[1]] if a[0] == "name" else a[1]

    args = [value(a) for a in spec.args]
    kwargs = {k: value(a) for k, a in spec.kwargs}
    fb = _rounds(lambda: engine.feedback(spec.exercise, *args, **kwargs))
    verdict = Verdict(spec.exercise, fb.status, fb.message, function=bool(args) and isinstance(args[0], RemoteFunction))
    if fb.passed and hidden is not None and hidden.checker is not None:
        answer = values.get(spec.args[0][1]) if spec.args and spec.args[0][0] == "name" else None
        if not isinstance(answer, RemoteFunction):
            verdict.graded = "the hidden cases need a function, and the answer is not one"
        else:  # data (the course's record) checked by the grader's own checker: nothing read is executed
            verdict.graded = _rounds(lambda: hidden_cases.run_cases(hidden, answer))
    ex = engine.EXERCISES.get(spec.exercise)
    for fn in functions:
        tampering = fn.tampering()
        if tampering:
            verdict.flags.append(f"while {fn.__name__} ran: " + "; ".join(tampering))
            if verdict.status == boxes.CORRECT:
                verdict.status, verdict.message = boxes.INVALID, stand_ins.tampering_message(fn, tampering)
        elif ex is not None and ex.allow is not None and verdict.status == boxes.CORRECT:
            found = stand_ins.ran_stand_ins(fn.entries(), ex.allow, ex.deny)
            if found:
                verdict.status, verdict.message = boxes.INVALID, stand_ins.ran_message(ex, fn, found)
        verdict.calls += fn.calls
        verdict.absent += [n for n in fn.absent() if n not in verdict.absent]
    return verdict
