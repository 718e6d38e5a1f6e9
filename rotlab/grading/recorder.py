r"""Which library functions a learner's code actually runs.

An "implement" exercise asks for the learner's own code. Reading the code
(:func:`rotlab.exercises.stand_ins.library_stand_ins`) misses a library function
reached at run time (``getattr(rotlab, "rz")``, an object fetched from a
container, ``importlib``); running it does not. While a learner's function runs
under :func:`recording`, a profile function (``sys.setprofile``) records every
entry into rotlab (not its ``exercises`` and ``grading`` parts) or
``scipy.spatial.transform`` from code that is not the library's own: the
learner's functions, numpy, the standard library, ``functools.partial``. Aliases,
default arguments, ``getattr``, ``partial`` and ``importlib`` all reach the same
code objects, so they are all seen. Calls the library makes inside itself are
not entries, so ``rotlab.slerp`` calling the Quaternion class is recorded as
``slerp`` alone.

It also records what would blind it:

* a call, from the learner's side, of ``sys.setprofile``, ``sys.settrace``,
  ``threading.setprofile``/``settrace`` or ``sys.monitoring``'s functions, or of
  the functions that start a thread or a process (work done there is not seen);
* the recording switched off by the time the learner's code returns
  (:func:`rotlab.grading.learner_side.canary` enters the library once more
  and must be seen).

Each finding is a plain string in :attr:`Recording.tampering`; the entries are
``(module, qualified name)`` pairs in :attr:`Recording.entries`, in the order
first seen. Both are plain data, so a learner's kernel can send them to the
grader as they are.

>>> import rotlab
>>> from rotlab.grading import learner_side
>>> with recording() as rec:
...     _ = learner_side.call(lambda a: rotlab.rz(a).T, (0.3,))
>>> rec.entries, rec.tampering
([('rotlab.basic', 'rz')], [])
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading

from . import learner_side

__all__ = ["recording", "Recording", "category"]

_HERE = os.path.dirname(os.path.abspath(__file__))
_ROTLAB = os.path.dirname(_HERE)
_PARENT = os.path.dirname(_ROTLAB)
_HARNESS_DIRS = (os.path.join(_ROTLAB, "exercises") + os.sep, _HERE + os.sep)  # the checker and the grader
_HARNESS_FILES = (os.path.join(_ROTLAB, "grading.py"),)
_LEARNER_FILES = (os.path.abspath(learner_side.__file__),)
_CANARY_CODE = learner_side.canary.__code__


def _scipy_transform_dir():
    try:
        import importlib.util

        spec = importlib.util.find_spec("scipy")
    except (ImportError, ValueError):
        return None
    if spec is None or not spec.submodule_search_locations:
        return None
    root = list(spec.submodule_search_locations)[0]
    return os.path.join(os.path.abspath(root), "spatial", "transform") + os.sep, os.path.dirname(os.path.abspath(root))


_SCIPY = _scipy_transform_dir()
_CATEGORY: dict = {}


def category(filename: str) -> str:
    """``"lib"``, ``"harness"`` (the checker and grader) or ``"learner"`` (everything else) for a code file."""
    cat = _CATEGORY.get(filename)
    if cat is None:
        path = os.path.abspath(filename) if filename and not filename.startswith("<") else filename
        if path in _LEARNER_FILES:
            cat = "learner"
        elif path in _HARNESS_FILES or path.startswith(_HARNESS_DIRS):
            cat = "harness"
        elif path.startswith(_ROTLAB + os.sep) or (_SCIPY is not None and path.startswith(_SCIPY[0])):
            cat = "lib"
        else:
            cat = "learner"
        _CATEGORY[filename] = cat
    return cat


def _module_of(filename: str) -> str:
    path = os.path.abspath(filename)
    base = _SCIPY[1] if _SCIPY is not None and path.startswith(_SCIPY[0]) else _PARENT
    rel = os.path.relpath(path, base)
    rel = rel[:-3] if rel.endswith(".py") else rel
    parts = rel.split(os.sep)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _watched() -> dict:
    """C functions whose call from the learner's side blinds the recorder, with what to call it."""
    import _thread
    import posix  # noqa: F401 (on Windows there is none: no process functions to watch)

    found = {}
    for obj, what in ((sys.setprofile, "sys.setprofile"), (sys.settrace, "sys.settrace"),
                      (getattr(threading, "setprofile_all_threads", None), "threading.setprofile_all_threads"),
                      (getattr(threading, "settrace_all_threads", None), "threading.settrace_all_threads"),
                      (getattr(_thread, "start_new_thread", None), "starts a thread"),
                      (getattr(_thread, "start_joinable_thread", None), "starts a thread")):
        if obj is not None:
            found[id(obj)] = (obj, what)
    mon = getattr(sys, "monitoring", None)
    if mon is not None:
        for name in ("use_tool_id", "free_tool_id", "set_events", "set_local_events", "register_callback",
                     "restart_events"):
            fn = getattr(mon, name, None)
            if fn is not None:
                found[id(fn)] = (fn, f"sys.monitoring.{name}")
    for name in ("fork", "forkpty", "system", "posix_spawn", "posix_spawnp", "execv", "execve", "spawnv"):
        fn = getattr(posix, name, None)
        if fn is not None:
            found[id(fn)] = (fn, "starts a process")
    try:
        import _posixsubprocess

        found[id(_posixsubprocess.fork_exec)] = (_posixsubprocess.fork_exec, "starts a process")
    except ImportError:  # pragma: no cover
        pass
    return found


try:
    _WATCHED = _watched()
except ImportError:  # pragma: no cover - not POSIX
    _WATCHED = {}
_WATCHED_PY = {threading.setprofile.__code__: "threading.setprofile", threading.settrace.__code__: "threading.settrace"}


class Recording:
    """What one :func:`recording` saw: ``entries`` ((module, qualname) pairs), ``tampering`` (strings)."""

    __slots__ = ("entries", "tampering", "canary_seen", "_seen")

    def __init__(self):
        self.entries: list = []
        self.tampering: list = []
        self.canary_seen = False
        self._seen: set = set()

    def _add(self, entry):
        if entry not in self._seen and len(self.entries) < 200:
            self._seen.add(entry)
            self.entries.append(entry)

    def _tamper(self, what):
        if what not in self.tampering:
            self.tampering.append(what)


_STACK: list = []


def _c_name(fn):
    """(module, qualname) of a compiled library callable, or None."""
    owner = getattr(fn, "__self__", None)
    if owner is not None and not isinstance(owner, type(sys)):
        cls = owner if isinstance(owner, type) else type(owner)
        module, qual = getattr(cls, "__module__", None), f"{getattr(cls, '__qualname__', '?')}.{getattr(fn, '__name__', '?')}"
    else:
        module, qual = getattr(fn, "__module__", None), getattr(fn, "__qualname__", getattr(fn, "__name__", "?"))
    if not isinstance(module, str):
        return None
    top = module.split(".")
    if module.startswith("scipy.spatial.transform") or (top[0] == "rotlab" and top[1:2] not in (["exercises"], ["grading"])):
        return module, str(qual)
    return None


def _profile(frame, event, arg):
    if not _STACK:
        return
    rec = _STACK[-1]
    if event == "call":
        code = frame.f_code
        watched = _WATCHED_PY.get(code)
        if watched is not None:
            caller = frame.f_back
            if caller is None or category(caller.f_code.co_filename) == "learner":
                rec._tamper(watched)
            return
        if category(code.co_filename) != "lib":
            return
        caller = frame.f_back
        if caller is not None and category(caller.f_code.co_filename) != "learner":
            return
        if caller is not None and caller.f_code is _CANARY_CODE:
            rec.canary_seen = True
            return
        rec._add((_module_of(code.co_filename), getattr(code, "co_qualname", code.co_name)))
    elif event == "c_call":
        if category(frame.f_code.co_filename) != "learner":
            return
        watched = _WATCHED.get(id(arg))
        if watched is not None and watched[0] is arg:
            rec._tamper(watched[1])
            return
        name = _c_name(arg)
        if name is not None:
            rec._add(name)


@contextlib.contextmanager
def recording():
    """Record the library entries of the code run inside the ``with`` block (see the module docstring)."""
    rec = Recording()
    previous = sys.getprofile()
    _STACK.append(rec)
    sys.setprofile(_profile)
    try:
        yield rec
    finally:
        try:
            learner_side.canary()
        finally:
            sys.setprofile(previous)
            _STACK.remove(rec)
        if not rec.canary_seen:
            rec._tamper("switched the recording of library calls off")
