r"""A copy of rotlab without what an exercise asks the learner to write: the ground of the stand-in verdict.

An "implement" exercise (``check("rz", rot_z)``) must not earn points for a
function that hands the work to the library (``rotlab.rz``, or
``rotlab.axis_angle_to_matrix([0, 0, 1], a)``, or scipy's ``Rotation``). The
learner's kernel records the library calls it sees (:mod:`rotlab.grading.recorder`),
but a record kept in the learner's own kernel can be switched off by the
learner's code. So the grader also asks a second kernel, one in which those
functions do not exist: :func:`build` writes a copy of the ``rotlab`` package in
which, for one exercise's rule (its ``allow`` and ``deny`` patterns, the same
rule as :func:`rotlab.exercises.stand_ins.ran_stand_ins`), every library function
the rule does not allow has no body: calling it raises :class:`LibraryAbsent`,
and its code is nowhere in that kernel's file system (no ``__pycache__``, no
scipy ``spatial.transform``, no ``rotlab.exercises`` checkers or references, nothing of the grader but its agent and codec).
:mod:`rotlab.grading.preprocessors` binds that copy over the package in a
sandbox (:mod:`rotlab.grading.sandbox`), runs the learner's notebook there and
checks the learner's function again; what passed in the first kernel must pass
here too.

What stays is what the allowed functions need: their bodies, and, followed
through the source (names, ``module.attr``, ``Class.attr``, and a method of any
library class named by ``obj.attr``), whatever they call; what the package
runs when imported; and what the grader's codec (:mod:`rotlab.grading.plain`)
uses to send an answer (a Quaternion's constructor and ``array``). Operators
(``q * p`` is ``Quaternion.__mul__``) count only where the rule allows the
method: no allowed function of this package multiplies Quaternions without
the rule allowing ``Quaternion.*``. :func:`kept` says what stays, for a test
to read.

>>> keep = kept(allow=("rx",))
>>> ("rotlab.basic", "rx") in keep, ("rotlab.basic", "rz") in keep
(True, False)
"""

from __future__ import annotations

import ast
import functools
import os
import shutil
from pathlib import Path

import rotlab
from rotlab.exercises.stand_ins import ran_stand_ins, shown_name

__all__ = ["build", "kept", "LIBRARY_MODULES", "ABSENT_TYPE", "ABSENT_MODULE", "absent_names"]

_PACKAGE = Path(rotlab.__file__).resolve().parent

#: The exception a function without its body raises in the bare package (type name, module).
ABSENT_TYPE, ABSENT_MODULE = "LibraryAbsent", "rotlab._absent"

#: What the grader's codec needs of the library to send an answer (rotlab.grading.plain).
_CODEC_NEEDS = (("rotlab.quaternion", "Quaternion.__init__"), ("rotlab.quaternion", "Quaternion.array"))

#: Operators and the methods they call (implicit calls the source shows no name for).
_OPERATOR_METHODS = ("__mul__", "__rmul__", "__truediv__", "__rtruediv__", "__add__", "__radd__", "__sub__",
                     "__rsub__", "__neg__", "__pos__", "__pow__", "__rpow__", "__matmul__", "__rmatmul__", "__eq__",
                     "__ne__", "__getitem__", "__len__", "__iter__", "__bool__", "__array__", "__repr__", "__hash__",
                     "__reduce__", "__abs__", "__lt__", "__le__", "__gt__", "__ge__", "__contains__", "__call__")


def _module_name(path: Path) -> str:
    rel = path.relative_to(_PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _resolve_relative(module: str, level: int, target: str | None, is_package: bool) -> str:
    base = module.split(".")
    if not is_package:
        base = base[:-1]
    if level > 1:
        base = base[: len(base) - (level - 1)]
    return ".".join(base + ([target] if target else []))


class _Module:
    def __init__(self, name: str, path: Path):
        self.name, self.path = name, path
        self.is_package = path.name == "__init__.py"
        self.tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        self.functions: dict = {}   # qualname -> FunctionDef
        self.classes: dict = {}     # name -> ClassDef
        self.namespace: dict = {}   # name -> ("def", qual) | ("class", name) | ("module", mod) | ("import", mod, name)
        self.imports: set = set()
        for node in self.tree.body:
            self._top(node)

    def _top(self, node) -> None:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            self.functions[node.name] = node
            self.namespace[node.name] = ("def", node.name)
        elif isinstance(node, ast.ClassDef):
            self.classes[node.name] = node
            self.namespace[node.name] = ("class", node.name)
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    self.functions[f"{node.name}.{item.name}"] = item
        elif isinstance(node, ast.ImportFrom):
            mod = _resolve_relative(self.name, node.level, node.module, self.is_package) if node.level else node.module
            if not (mod or "").startswith("rotlab"):
                return
            for alias in node.names:
                local = alias.asname or alias.name
                sub = f"{mod}.{alias.name}"
                if (_PACKAGE.parent / Path(*sub.split("."))).with_suffix(".py").exists():
                    self.namespace[local] = ("module", sub)
                    self.imports.add(sub)
                else:
                    self.namespace[local] = ("import", mod, alias.name)
                    self.imports.add(mod)
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("rotlab"):
                    self.namespace[alias.asname or alias.name.split(".")[0]] = ("module", alias.asname and alias.name
                                                                                or "rotlab")
                    self.imports.add(alias.name)
        elif isinstance(node, ast.Assign) and isinstance(node.value, ast.Name):
            for t in node.targets:
                if isinstance(t, ast.Name) and node.value.id in self.namespace:
                    self.namespace[t.id] = self.namespace[node.value.id]
        elif isinstance(node, (ast.If, ast.Try)):
            for sub in [*node.body, *getattr(node, "orelse", []), *getattr(node, "finalbody", []),
                        *(s for h in getattr(node, "handlers", []) for s in h.body)]:
                self._top(sub)


@functools.lru_cache(maxsize=1)
def _library() -> dict:
    """The library's modules: ``rotlab`` and what it imports, transitively (not exercises, grading, widgets)."""
    modules, todo = {}, ["rotlab"]
    while todo:
        name = todo.pop()
        if name in modules:
            continue
        rel = Path(*name.split("."))
        path = _PACKAGE.parent / rel / "__init__.py"
        if not path.exists():
            path = (_PACKAGE.parent / rel).with_suffix(".py")
        if not path.exists():
            continue
        mod = modules[name] = _Module(name, path)
        todo += [m for m in mod.imports if m not in modules]
    return modules


#: The library's modules, by name (what the bare package holds, bodies removed or kept).
LIBRARY_MODULES = tuple(sorted(_library()))


def _resolve(mod: str, name: str, _depth: int = 0):
    """What ``name`` is in module ``mod``: ("def", mod, qual) | ("class", mod, name) | ("module", mod) | None."""
    m = _library().get(mod)
    if m is None or _depth > 20:
        return None
    ref = m.namespace.get(name)
    if ref is None:
        return None
    if ref[0] in ("def", "class"):
        return (ref[0], mod, ref[1])
    if ref[0] == "module":
        return ref if ref[1] in _library() else None
    return _resolve(ref[1], ref[2], _depth + 1)


def _methods_named(attr: str):
    for mod in _library().values():
        for cls in mod.classes:
            if f"{cls}.{attr}" in mod.functions:
                yield (mod.name, f"{cls}.{attr}")


def _references(mod: str, node) -> set:
    """The library functions ``node``'s source names (see the module docstring); classes as their constructors."""
    out: set = set()

    def add(ref):
        if ref is None:
            return
        if ref[0] == "def":
            out.add((ref[1], ref[2]))
        elif ref[0] == "class":
            m = _library()[ref[1]]
            for meth in ("__init__", "__new__", "__post_init__"):
                if f"{ref[2]}.{meth}" in m.functions:
                    out.add((ref[1], f"{ref[2]}.{meth}"))

    def value_of(expr):
        if isinstance(expr, ast.Name):
            return _resolve(mod, expr.id)
        if isinstance(expr, ast.Attribute):
            base = value_of(expr.value)
            if base is not None and base[0] == "module":
                return _resolve(base[1], expr.attr)
        return None

    for sub in ast.walk(node):
        if isinstance(sub, ast.Name) and isinstance(sub.ctx, ast.Load):
            add(_resolve(mod, sub.id))
        elif isinstance(sub, ast.Attribute):
            base = value_of(sub.value)
            if base is not None and base[0] == "module":
                add(_resolve(base[1], sub.attr))
            elif base is not None and base[0] == "class":
                if f"{base[2]}.{sub.attr}" in _library()[base[1]].functions:
                    out.add((base[1], f"{base[2]}.{sub.attr}"))
            else:  # self.x, q.x, cls.x: any library class's method of that name
                out.update(_methods_named(sub.attr))
        elif isinstance(sub, ast.Constant) and isinstance(sub.value, str) and sub.value.isidentifier():
            out.update(_methods_named(sub.value))  # getattr(self, "name")
    return out


def _import_time(mod: _Module):
    """What the module runs when imported: every statement but function bodies (decorators and defaults stay)."""
    for node in mod.tree.body:
        yield from _outside_bodies(node)


def _outside_bodies(node):
    if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
        yield from node.decorator_list
        yield from node.args.defaults
        yield from (d for d in node.args.kw_defaults if d is not None)
        if node.returns is not None:
            yield node.returns
    elif isinstance(node, ast.ClassDef):
        yield from node.decorator_list
        yield from node.bases
        for item in node.body:
            yield from _outside_bodies(item)
    else:
        yield node


def _allowed(module: str, qualname: str, allow, deny) -> bool:
    return not ran_stand_ins([(module, qualname)], allow, deny)


def kept(allow=(), deny=()) -> frozenset:
    """The (module, qualname) of every library function whose body the bare package for this rule keeps."""
    return _kept(tuple(allow), tuple(deny))


@functools.lru_cache(maxsize=None)
def _kept(allow: tuple, deny: tuple) -> frozenset:
    lib = _library()
    roots = set(_CODEC_NEEDS)
    for mod in lib.values():
        for qual in mod.functions:
            if _allowed(mod.name, qual, allow, deny):
                roots.add((mod.name, qual))
        for node in _import_time(mod):
            roots |= _references(mod.name, node)
    keep, todo = set(), list(roots)
    while todo:
        item = todo.pop()
        if item in keep or item[0] not in lib or item[1] not in lib[item[0]].functions:
            continue
        keep.add(item)
        node = lib[item[0]].functions[item[1]]
        todo += [r for r in _references(item[0], ast.Module(body=node.body, type_ignores=[])) if r not in keep]
    return frozenset(keep)


class _Strip(ast.NodeTransformer):
    """Function bodies the rule does not keep become ``raise LibraryAbsent(...)``."""

    def __init__(self, module: str, keep: frozenset):
        self.module, self.keep, self.scope = module, keep, []

    def visit_ClassDef(self, node):
        self.scope.append(node.name)
        self.generic_visit(node)
        self.scope.pop()
        return node

    def visit_FunctionDef(self, node):  # not visited further: a nested function goes with its parent's body
        qual = ".".join([*self.scope, node.name])
        if (self.module, qual) in self.keep:
            return node
        doc = node.body[0] if (node.body and isinstance(node.body[0], ast.Expr)
                               and isinstance(getattr(node.body[0], "value", None), ast.Constant)
                               and isinstance(node.body[0].value.value, str)) else None
        message = (f"{shown_name(self.module, qual)} is not here: while your answer is checked, the library has only "
                   "what this exercise lets you use")
        raise_stmt = ast.parse(f"raise __import__({ABSENT_MODULE!r}, fromlist=['x']).{ABSENT_TYPE}({message!r})").body[0]
        node.body = ([doc] if doc is not None else []) + [raise_stmt]
        return node

    visit_AsyncFunctionDef = visit_FunctionDef


_ABSENT_SOURCE = f'''"""What a library function without its body raises (rotlab.grading.bare)."""


class {ABSENT_TYPE}(Exception):
    """This library function is not in the package while the answer is checked."""
'''


_BARE_GRADING_INIT = '''"""The grader's kernel half in the bare kernel (rotlab.grading.bare): its agent and its codec, nothing that decides."""
'''


def absent_names(messages) -> list:
    """The library names in :class:`LibraryAbsent` messages (what a learner's function tried to use)."""
    out = []
    for m in messages:
        name = str(m).split(" ", 1)[0][:120]
        if name.replace(".", "").replace("_", "").isalnum() and name not in out:
            out.append(name)
    return out


def build(dest, allow=(), deny=(), keyframe_keys=None) -> Path:
    """Write the bare ``rotlab`` package for the rule (``allow``, ``deny``) into ``dest`` (``dest/rotlab``).

    ``keyframe_keys``: the data ``rotlab.exercises.keyframe_keys()`` gives (the notebooks read it), as a nested
    list; the bare ``rotlab.exercises`` has no checker, reference or hint, only that data and a ``check`` that
    checks nothing.
    """
    keep = kept(allow, deny)
    root = Path(dest) / "rotlab"
    if root.exists():
        shutil.rmtree(root)
    for name, mod in _library().items():
        rel = mod.path.relative_to(_PACKAGE)
        out = root / rel
        out.parent.mkdir(parents=True, exist_ok=True)
        tree = _Strip(name, keep).visit(ast.parse(mod.path.read_text(encoding="utf-8")))
        out.write_text(ast.unparse(ast.fix_missing_locations(tree)) + "\n", encoding="utf-8")
    (root / "_absent.py").write_text(_ABSENT_SOURCE, encoding="utf-8")
    here = Path(__file__).resolve().parent
    grading = root / "grading"  # the grader's kernel half only: its agent and codec, nothing that decides
    grading.mkdir()
    (grading / "__init__.py").write_text(_BARE_GRADING_INIT, encoding="utf-8")
    shutil.copy2(here / "plain.py", grading / "plain.py")
    shutil.copy2(here / "bare_agent.py.in", grading / "agent.py")
    ex = root / "exercises"
    ex.mkdir()
    init = (here / "bare_exercises.py.in").read_text(encoding="utf-8")
    init = init.replace("_KEYFRAME_KEYS = None", f"_KEYFRAME_KEYS = {keyframe_keys!r}")
    (ex / "__init__.py").write_text(init, encoding="utf-8")
    for path in root.rglob("*"):
        os.chmod(path, 0o755 if path.is_dir() else 0o644)
    os.chmod(root, 0o755)
    return root
