r"""The library standing in for the learner's code: what an "implement" exercise does not accept.

An "implement" exercise (``check("rz", rot_z)``) asks for the learner's own code, not rotlab's (or scipy's)
function in its place. Two ways to tell, one rule (:func:`is_stand_in`: a name matches the exercise's
``deny`` patterns, or none of its ``allow`` patterns):

* by reading the answer's code, never running it: :func:`library_stand_ins` (the object itself, a
  partial, a bound method, and the globals, closure cells, imports and attribute chains its bytecode
  loads);
* by what ran: :func:`ran_stand_ins`, on the entries the recorder saw while the learner's function ran
  (:mod:`rotlab.grading.recorder`).

And the words for it: :func:`stand_in_message` (read), :func:`ran_message` (ran),
:func:`tampering_message` (the learner's code blinded the recording).
"""

from __future__ import annotations

import builtins
import dis
import fnmatch
import functools
import inspect
import sys
import types

import rotlab

__all__ = ["library_stand_ins", "ran_stand_ins", "is_stand_in", "in_rotlab", "library_name", "answer_stand_ins",
           "shown_name", "stand_in_message", "ran_message", "tampering_message"]


#: Modules whose objects count as "the library" (the checker, rotlab.exercises, and the grader, rotlab.grading, do not).
_LIBRARY = ("rotlab", "scipy.spatial.transform")
_NOT_LIBRARY = ("rotlab.exercises", "rotlab.grading")
#: Code that is never read (it is no learner's): these packages and the standard library.
_NOT_READ = frozenset({"numpy", "scipy", "matplotlib", "IPython", "ipykernel", "ipywidgets", "pytest", "_pytest",
                       "hypothesis", "rotlab"}) | frozenset(getattr(sys, "stdlib_module_names", ()))
_MISSING = object()
_MAX_DEPTH = 8


def _under(module, prefixes) -> bool:
    return isinstance(module, str) and any(module == p or module.startswith(p + ".") for p in prefixes)


def _static_attr(obj, name):
    """obj.name without running any code (no properties, no module __getattr__), or _MISSING."""
    try:
        return inspect.getattr_static(obj, name)
    except Exception:
        return _MISSING


def library_name(obj):
    """(pattern name, shown name) if ``obj`` is a callable of rotlab or scipy.spatial.transform, else None.

    The pattern name is the qualified name inside rotlab ("rx",
    "Quaternion.rotate"); scipy's start with "scipy:" so that no allow pattern
    of rotlab's matches them. The shown name is how the learner would spell it
    ("rotlab.rx", "rotlab.Quaternion.rotate", "scipy.spatial.transform.Rotation").
    """
    target = obj
    if isinstance(target, (classmethod, staticmethod)):
        target = target.__func__
    elif isinstance(target, property):
        target = target.fget
    if inspect.ismethod(target):
        target = target.__func__
    if isinstance(target, types.ModuleType):
        return None
    if isinstance(target, type) and issubclass(target, BaseException):
        return None  # rotlab.GimbalLockWarning and the like compute nothing
    owner = getattr(target, "__self__", None)
    if isinstance(target, types.BuiltinFunctionType) and owner is not None and not isinstance(owner, types.ModuleType):
        cls = owner if isinstance(owner, type) else type(owner)  # a compiled method of a library class
        module, qual = getattr(cls, "__module__", None), f"{cls.__qualname__}.{target.__name__}"
    elif isinstance(target, (type, types.FunctionType, types.BuiltinFunctionType)):
        module, qual = getattr(target, "__module__", None), getattr(target, "__qualname__", target.__name__)
    elif callable(target):  # a callable instance: a QuaternionSpline, a scipy Slerp
        module, qual = getattr(type(target), "__module__", None), type(target).__qualname__
    else:
        return None
    if not _under(module, _LIBRARY) or _under(module, _NOT_LIBRARY):
        return None
    if _under(module, ("scipy",)):
        return "scipy:" + qual, "scipy.spatial.transform." + qual
    top = qual.split(".")[0]
    shown = f"rotlab.{qual}" if _static_attr(rotlab, top) is not _MISSING else f"{module}.{qual}"
    return qual, shown


class _Refs:
    """What :func:`library_stand_ins` found while reading one answer."""

    def __init__(self):
        self.names = {}        # pattern name -> shown name
        self.classes = []      # library classes referred to: (class, pattern name, shown name)
        self.attrs = set()     # attribute names the code reads (x.rotate, q.inv())
        self.seen = set()      # ids of objects and code already read
        self.keep = []         # keep them alive, so that ids stay unique


def _read(obj, refs: _Refs, depth: int) -> None:
    """Collect the library objects ``obj`` is, holds or refers to."""
    if obj is _MISSING or depth > _MAX_DEPTH or id(obj) in refs.seen:
        return
    refs.seen.add(id(obj))
    refs.keep.append(obj)
    name = library_name(obj)
    if name is not None:
        refs.names.setdefault(*name)
        if isinstance(obj, type):
            refs.classes.append((obj, *name))
        return
    if isinstance(obj, functools.partial):
        for part in (obj.func, *obj.args, *obj.keywords.values()):
            _read(part, refs, depth + 1)
        return
    if inspect.ismethod(obj):
        _read(obj.__func__, refs, depth + 1)
        return
    wrapped = _static_attr(obj, "__wrapped__")
    if wrapped is not _MISSING:
        _read(wrapped, refs, depth + 1)
    if isinstance(obj, types.FunctionType):
        module = obj.__module__ if isinstance(obj.__module__, str) else ""
        if module.split(".")[0] in _NOT_READ and not obj.__code__.co_filename.startswith("<"):
            return  # a library's or tool's own code (code typed into a doctest or exec is read)
        cells = {}
        for var, cell in zip(obj.__code__.co_freevars, obj.__closure__ or ()):
            try:
                cells[var] = cell.cell_contents
            except ValueError:  # an empty cell
                continue
        for value in (*cells.values(), *(obj.__defaults__ or ()), *(obj.__kwdefaults__ or {}).values()):
            _read(value, refs, depth + 1)
        _read_code(obj.__code__, obj.__globals__, cells, refs, depth + 1)
        return
    if callable(obj) and not isinstance(obj, (type, types.BuiltinFunctionType)):
        # a callable object of the learner's (or np.vectorize, ...): its __call__ and what it holds
        call = _static_attr(type(obj), "__call__")
        if isinstance(call, types.FunctionType):
            _read(call, refs, depth + 1)
        for value in list(getattr(obj, "__dict__", {}).values())[:50]:
            if callable(value):
                _read(value, refs, depth + 1)


_LOADS_GLOBAL = ("LOAD_GLOBAL", "LOAD_NAME")
_LOADS_CELL = ("LOAD_DEREF", "LOAD_CLASSDEREF")
_LOADS_ATTR = ("LOAD_ATTR", "LOAD_METHOD")
_STORES = ("STORE_FAST", "STORE_NAME", "STORE_DEREF")


def _read_code(code, globals_, cells, refs: _Refs, depth: int) -> None:
    """Read a code object's bytecode: the globals, closure cells, imports and attribute chains it loads."""
    if id(code) in refs.seen or depth > _MAX_DEPTH:
        return
    refs.seen.add(id(code))
    refs.keep.append(code)
    builtin_names = vars(builtins)
    local = {}                   # names bound by an import inside the function
    current = _MISSING           # the object the last instruction left on the stack, if known
    imported = _MISSING          # the module of the last IMPORT_NAME (IMPORT_FROM reads from it)
    last_const, previous = None, None
    for ins in dis.get_instructions(code):
        op, arg = ins.opname, ins.argval
        if op in _LOADS_GLOBAL:
            current = local.get(arg, globals_.get(arg, builtin_names.get(arg, _MISSING)))
        elif op in _LOADS_CELL:
            current = cells.get(arg, local.get(arg, _MISSING))
        elif op.startswith("LOAD_FAST"):  # LOAD_FAST, _CHECK, _BORROW (3.14), pairs like LOAD_FAST_LOAD_FAST (3.13)
            name = arg[-1] if isinstance(arg, tuple) else arg
            current = local.get(name, _MISSING) if isinstance(name, str) else _MISSING
        elif op in _LOADS_ATTR:
            refs.attrs.add(arg)
            current = _static_attr(current, arg) if current is not _MISSING else _MISSING
        elif op == "IMPORT_NAME":  # `import a.b` binds a; `from a.b import c` and `import a.b as c` read a.b
            imported = current = sys.modules.get(arg if last_const else arg.split(".")[0], _MISSING)
        elif op == "IMPORT_FROM":
            current = _static_attr(imported, arg) if imported is not _MISSING else _MISSING
        elif op in _STORES:
            if current is not _MISSING and previous in ("IMPORT_NAME", "IMPORT_FROM"):
                local[arg] = current
            current = _MISSING
        else:
            current = _MISSING
        if op == "LOAD_CONST":
            last_const = arg
        if current is not _MISSING:
            _read(current, refs, depth)
        previous = op
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            _read_code(const, globals_, {**cells, **local}, refs, depth + 1)


def _matches(name, patterns) -> bool:
    return any(fnmatch.fnmatchcase(name, p) for p in patterns)


def is_stand_in(name: str, allow=(), deny=()) -> bool:
    """The rule: is the library name ``name`` ("rx", "Quaternion.inv", "scipy:Rotation") a stand-in for the
    learner's code under the fnmatch patterns ``allow`` and ``deny``? It is when it matches ``deny``, or
    does not match ``allow``.

    >>> is_stand_in("rx", allow=("rx",)), is_stand_in("rz", allow=("rx",))
    (False, True)
    >>> is_stand_in("Quaternion.inv", allow=("Quaternion", "Quaternion.*"), deny=("Quaternion.inv",))
    True
    """
    return _matches(name, deny) or not _matches(name, allow)


def in_rotlab(name: str) -> bool:
    """Is ``name`` ("rx", "Quaternion.inv") a name inside rotlab? Read, never run (no property, no import).

    >>> in_rotlab("Quaternion.inv"), in_rotlab("Quaternion.invert")
    (True, False)
    """
    obj = rotlab
    for part in name.split("."):
        obj = _static_attr(obj, part)
        if obj is _MISSING:
            return False
    return True


def library_stand_ins(func, allow=(), deny=()) -> list:
    """The rotlab (or scipy.spatial.transform) objects that ``func`` is or calls, outside ``allow``.

    An "implement" exercise asks for the learner's own code; this tells when
    the library stands in for it. ``func`` is read, never called:

    * the object itself: ``rotlab.rx``, ``functools.partial(rotlab.rx)``, a
      bound method (``rotlab.Quaternion.from_two_vectors``), a
      ``QuaternionSpline`` or another callable library object;
    * for a Python function (``def`` or ``lambda``): the globals, builtins and
      closure cells its bytecode loads, its default arguments, imports inside
      it, attribute chains on those (``rotlab.rx``, ``np.linalg.norm``,
      ``rotlab.interpolation.slerp``), nested functions and comprehensions,
      and, recursively, the learner's own functions it calls (not those of
      numpy, scipy, the standard library or other installed tools);
    * methods read on instances of a library class the code refers to:
      ``Quaternion(q).rotate(v)`` counts as ``Quaternion.rotate`` (by name, so
      a learner's own method of that name in the same code counts too).

    Parameters
    ----------
    func
        The learner's answer (anything; non-callables give ``[]``).
    allow, deny : sequence of str
        fnmatch patterns on the name inside rotlab ("rx", "Quaternion",
        "Quaternion.*"). A reference is a stand-in when it matches ``deny``,
        or does not match ``allow``. scipy's objects never match (their names
        start with "scipy:").

    Returns
    -------
    list of str
        The stand-ins as the learner would spell them ("rotlab.rx",
        "rotlab.Quaternion.rotate"), sorted; empty when there is none.

    Limits, honestly: this reads code, it does not run it. It does not see a
    library function reached at run time through a value it cannot know
    statically (``getattr(rotlab, "r" + "x")``, ``eval``/``exec``, a function
    passed in as an argument, an object fetched from a container or returned
    by another call, ``sys.modules[...]``), operators on library objects
    (``Quaternion(q) * Quaternion(p)`` is seen as a use of ``Quaternion``, not
    of its ``*``; ``q ** t`` is not told apart), compiled extensions other
    than scipy's rotation module, or code copied from the library's source.
    It is a guard against honest shortcuts, not a proof of authorship.

    Examples
    --------
    >>> import functools, rotlab
    >>> library_stand_ins(rotlab.rx)
    ['rotlab.rx']
    >>> library_stand_ins(functools.partial(rotlab.rx))
    ['rotlab.rx']
    >>> library_stand_ins(lambda a: rotlab.rx(a).T)
    ['rotlab.rx']
    >>> def tilt(alpha):
    ...     M = rotlab.complete_basis([1.0, 0.0, 0.0])
    ...     return rotlab.rz(alpha) @ rotlab.rx(alpha) @ M
    >>> library_stand_ins(tilt, allow=("rx", "rz", "complete_basis"))
    []
    >>> library_stand_ins(lambda q, v: rotlab.Quaternion(q).rotate(v), allow=("Quaternion", "Quaternion.*"),
    ...                   deny=("Quaternion.rotate",))
    ['rotlab.Quaternion.rotate']
    """
    if not callable(func):
        return []
    refs = _Refs()
    _read(func, refs, 0)
    names = dict(refs.names)
    for cls, pattern, shown in refs.classes:  # methods read on instances: Quaternion(q).rotate(v)
        for attr in refs.attrs:
            if not attr.startswith("__") and _static_attr(cls, attr) is not _MISSING:
                names.setdefault(f"{pattern}.{attr}", f"{shown}.{attr}")
    found = {shown for name, shown in names.items() if is_stand_in(name, allow, deny)}
    return sorted(found)


def answer_stand_ins(answer, ex) -> list:
    """library_stand_ins for exercise ``ex``; an answer it cannot read is left to the checker.

    A function in a learner's kernel (a :class:`rotlab.grading.judge.RemoteFunction`) was read there.
    """
    if getattr(answer, "_rotlab_remote", False) is True:
        return list(answer.static_stand_ins)
    try:
        return library_stand_ins(answer, ex.allow, ex.deny)
    except Exception:  # reading code must never cost the learner a traceback
        return []


def _working(found) -> list:
    """The stand-ins that do the work, for the message: without data attributes (Quaternion.array) and
    without a class whose methods are listed too (Quaternion beside Quaternion.from_matrix); all of
    ``found`` if that would leave nothing."""
    def is_data(name):
        owner, _, attr = name.rpartition(".")
        if not owner.startswith("rotlab."):
            return False
        obj = rotlab
        for part in owner.split(".")[1:]:
            obj = _static_attr(obj, part)
            if obj is _MISSING:
                return False
        return isinstance(_static_attr(obj, attr), property)

    kept = [n for n in found if not is_data(n)]
    kept = [n for n in kept if not any(other.startswith(n + ".") for other in kept)]
    return kept or list(found)


def _what_may_be_used(ex) -> str:
    """"numpy is fine, and so is rotlab.X, but not rotlab.Y": what exercise ``ex`` lets a learner's code use."""
    usable = [f"rotlab.{a}" for a in (ex.allow or ()) if "*" not in a]
    may = "numpy is fine" + (f", and so is {', '.join(usable)}" if len(usable) == 1 else
                             f", and so are {', '.join(usable)}" if usable else "")
    barred = [f"rotlab.{d}" for d in ex.deny if "*" not in d and ".__" not in d]
    if barred:
        may += f", but not {', '.join(barred)}"
    return may


def stand_in_message(ex, answer, found) -> str:
    """The kind explanation of a library stand-in for exercise ``ex`` (every name in it is one the learner used)."""
    if getattr(answer, "_rotlab_remote", False) is True:
        direct = None if answer.static_direct is None else (None, answer.static_direct)
    else:
        direct = library_name(answer.func if isinstance(answer, functools.partial) else answer)

    def owner(names):
        scipy = [n.startswith("scipy") for n in names]
        return "scipy's own" if all(scipy) else "rotlab's own" if not any(scipy) else "the libraries' own"

    if direct is not None:
        shown = direct[1]
        start = f"That is {owner([shown])} {shown.split('.')[-1]} ({shown}), not your code"
    else:
        shown = _working(found)
        listed = ", ".join(shown[:3]) + (", ..." if len(shown) > 3 else "")
        start = f"Your function hands the work to {listed}, {owner(shown)} version{'s' if len(shown) > 1 else ''}"
    may = _what_may_be_used(ex)
    return (f"{start}: the exercise is to write it yourself ({may}). This answer does not count until your own "
            "code does the work; afterwards, the library's version is a good one to compare yours with.")


def _ran_name(module: str, qualname: str):
    """(pattern name, shown name) of a library entry the recorder saw (see :func:`library_name`)."""
    qual = qualname
    for tail in (".__init__", ".__new__"):  # constructing an object counts as using its class
        if qual.endswith(tail):
            qual = qual[: -len(tail)]
    if _under(module, ("scipy",)):
        return "scipy:" + qual, "scipy.spatial.transform." + qual
    top = qual.split(".")[0]
    shown = f"rotlab.{qual}" if _static_attr(rotlab, top) is not _MISSING else f"{module}.{qual}"
    return qual, shown


def shown_name(module: str, qualname: str) -> str:
    """How a message names a library function (``rotlab.rz``, ``rotlab.Quaternion.inv``, ``rotlab.basic.axis_rotation``).

    >>> shown_name("rotlab.quaternion", "Quaternion.inv"), shown_name("rotlab.basic", "axis_rotation")
    ('rotlab.Quaternion.inv', 'rotlab.basic.axis_rotation')
    """
    return _ran_name(module, qualname)[1]


def ran_stand_ins(entries, allow=(), deny=()) -> list:
    """The library functions that ran (recorder entries: (module, qualname) pairs) outside ``allow``.

    The same rule as :func:`library_stand_ins`, applied to what ran instead of what the code names.

    >>> ran_stand_ins([("rotlab.basic", "rz")])
    ['rotlab.rz']
    >>> ran_stand_ins([("rotlab.basic", "rx"), ("rotlab.axis_angle", "complete_basis")], allow=("rx", "complete_basis"))
    []
    >>> ran_stand_ins([("rotlab.quaternion", "Quaternion.__init__"), ("rotlab.quaternion", "Quaternion.inv")],
    ...               allow=("Quaternion", "Quaternion.*"), deny=("Quaternion.inv",))
    ['rotlab.Quaternion.inv']
    """
    found = set()
    for module, qualname in entries:
        if not isinstance(module, str) or not isinstance(qualname, str):
            continue
        pattern, shown = _ran_name(module, qualname)
        if is_stand_in(pattern, allow, deny):
            found.add(shown)
    return sorted(found)


def _answer_name(answer) -> str:
    name = getattr(answer, "__name__", None)
    return name if isinstance(name, str) and name.isidentifier() else "function"


def ran_message(ex, answer, found) -> str:
    """The stand-in message for library functions seen running inside the learner's function."""
    shown = _working(found)
    listed = ", ".join(shown[:3]) + (", ..." if len(shown) > 3 else "")
    may = _what_may_be_used(ex)
    what = "the function" if len(shown) == 1 else "functions"
    return (f"Your {_answer_name(answer)} calls {listed}: {what} that do{'es' if len(shown) == 1 else ''} what "
            f"you are asked to write ({may}). This answer does not count until your own code does the work; "
            "afterwards, the library's version is a good one to compare yours with.")


def tampering_message(answer, tampering) -> str:
    """The message when the learner's function blinded the recording of what it runs."""
    listed = "; ".join(tampering[:3])
    return (f"While your {_answer_name(answer)} ran, it did what stops the check from seeing which library "
            f"functions it uses ({listed}). Remove that from your code and run the cell again.")
