"""The package's import structure: no circles, no imports between rotlab's own modules inside functions.

Every ``rotlab/**/*.py`` is parsed with :mod:`ast` (nothing is imported), so a module added
later (the ``rotlab/exercises/`` package, a new scene module) is covered without editing this
file. An edge A -> B means that module A imports module B, at any depth: at the top of the
module, under ``if``/``try``, in a class body or inside a function. Relative imports are
resolved against the importing module's package; ``from . import name`` is an edge to the
submodule ``name`` if there is one, else to the package; ``import rotlab.x`` and
``from rotlab.x import y`` are edges to ``rotlab.x`` (and to ``rotlab.x.y`` if that is a
module). Dynamic imports (``importlib.import_module(...)``, ``__import__(...)``) inside the
package count as imports too: with a constant name they are resolved like an import
statement, with a computed name they are reported as unresolvable.

Two rules, both checked on the real tree and, to prove that the checks can fail, on small
synthetic trees written to ``tmp_path``:

* the graph of intra-package imports has no cycle (function-level imports included);
* no import of a rotlab module happens inside a function (deferred imports of optional
  third-party packages, e.g. matplotlib inside a function, are fine). There is no exception.

And the layers (issues 11 and 17), named in one place, :data:`LAYERS`, from the bottom up:
every module of the package sits in one layer and imports only modules of the layers below
it (so two modules of one layer, e.g. the two renderers or two notebooks' explorers, never
import each other); a module added later must be placed in the table. On top of the ranks:

* the geometry (:data:`GEOMETRY`, ``rotlab.shapes``) imports no third-party package but
  numpy: no matplotlib, no anywidget, no widget library;
* a renderer (:data:`RENDERERS`) imports nothing that is another renderer's own (its module,
  its drawing library): the three.js scene never touches :mod:`rotlab.plot` or matplotlib's
  figures, the matplotlib panel never anywidget;
* no module uses a private name (``_x``) of a module outside its own subpackage
  (``rotlab.scene.*``, ``rotlab.widgets.*``, ``rotlab.exercises.*``, ``rotlab.grading.*``; the
  core's layers share theirs).

``python tests/test_structure.py`` prints the table of modules, their lines, and whom each
imports (function-level imports marked), as recorded in the reports of issues 11 and 17.
"""

from __future__ import annotations

import ast
import sys
from dataclasses import dataclass
from pathlib import Path

PACKAGE_ROOT = Path(__file__).resolve().parent.parent / "rotlab"


@dataclass(frozen=True)
class Import:
    source: str        # importing module, e.g. "rotlab.euler"
    target: str        # imported module, e.g. "rotlab.quaternion" (or "?" when not resolvable)
    lineno: int
    in_function: bool  # inside a def / lambda (at any depth)


def module_names(root: Path) -> dict[str, Path]:
    """Dotted module name -> file, for every .py under the package directory ``root``."""
    names = {}
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        names[".".join(parts)] = path
    return names


def _package_of(module: str, path: Path) -> str:
    return module if path.name == "__init__.py" else module.rpartition(".")[0]


def _resolve_relative(module: str, path: Path, level: int, name: str | None) -> str:
    base = _package_of(module, path)
    for _ in range(level - 1):
        base = base.rpartition(".")[0]
    return f"{base}.{name}" if name else base


def _targets(dotted: str, names: set[str], imported: list[str] | None) -> list[str]:
    """Modules of the package that an import of ``dotted`` (and its from-list) loads."""
    if imported is None:  # import a.b.c
        return [dotted] if dotted in names else []
    out = []
    for sub in imported:  # from a.b import c, d: the submodule c where there is one, else a.b
        target = f"{dotted}.{sub}" if f"{dotted}.{sub}" in names else dotted
        if target in names and target not in out:
            out.append(target)
    return out


class _Visitor(ast.NodeVisitor):
    def __init__(self, module: str, path: Path, names: set[str], top: str):
        self.module, self.path, self.names, self.top = module, path, names, top
        self.depth = 0  # function nesting
        self.found: list[Import] = []
        self.external: list[tuple[str, int]] = []   # third-party / stdlib imports (dotted)
        self.aliases: dict[str, str] = {}           # local name -> rotlab module it is bound to
        self.private: list[tuple[str, str, int]] = []  # (module, private name, line) used

    def _add(self, targets, node):
        for t in targets:
            self.found.append(Import(self.module, t, node.lineno, self.depth > 0))

    def _function(self, node):
        self.depth += 1
        self.generic_visit(node)
        self.depth -= 1

    visit_FunctionDef = visit_AsyncFunctionDef = visit_Lambda = _function

    def visit_Import(self, node):
        for alias in node.names:
            if alias.name == self.top or alias.name.startswith(self.top + "."):
                self._add(_targets(alias.name, self.names, None), node)
                if alias.asname:
                    self.aliases[alias.asname] = alias.name
                else:
                    self.aliases[alias.name.partition(".")[0]] = self.top
            else:
                self.external.append((alias.name, node.lineno))

    def visit_ImportFrom(self, node):
        if node.level:
            dotted = _resolve_relative(self.module, self.path, node.level, node.module)
        else:
            dotted = node.module or ""
            if not (dotted == self.top or dotted.startswith(self.top + ".")):
                self.external.extend((f"{dotted}.{a.name}", node.lineno) for a in node.names)
                return
        self._add(_targets(dotted, self.names, [a.name for a in node.names]), node)
        for a in node.names:
            sub = f"{dotted}.{a.name}"
            if sub in self.names:                 # from rotlab import plot: a module
                self.aliases[a.asname or a.name] = sub
            elif a.name.startswith("_") and not a.name.startswith("__") and dotted in self.names:
                self.private.append((dotted, a.name, node.lineno))

    def visit_Attribute(self, node):
        # plot._as_matrix, rotlab.plot._x: a private name of a rotlab module
        chain, value = [node.attr], node.value
        while isinstance(value, ast.Attribute):
            chain.append(value.attr)
            value = value.value
        if isinstance(value, ast.Name) and value.id in self.aliases:
            module = self.aliases[value.id]
            for name in reversed(chain):
                if f"{module}.{name}" in self.names:
                    module = f"{module}.{name}"
                    continue
                if name.startswith("_") and not name.startswith("__"):
                    self.private.append((module, name, node.lineno))
                break
        self.generic_visit(node)

    def visit_Call(self, node):
        func = node.func
        name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
        if name in ("import_module", "__import__") and node.args:
            arg = node.args[0]
            if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                text = arg.value
                if text.startswith("."):
                    level = len(text) - len(text.lstrip("."))
                    dotted = _resolve_relative(self.module, self.path, level, text.lstrip(".") or None)
                    self._add(_targets(dotted, self.names, None), node)
                elif text == self.top or text.startswith(self.top + "."):
                    self._add(_targets(text, self.names, None), node)
            else:
                # A computed module name: cannot be checked, so it is reported.
                self.found.append(Import(self.module, "?", node.lineno, self.depth > 0))
        self.generic_visit(node)


def _visit_all(root: Path) -> tuple[dict[str, Path], dict[str, _Visitor]]:
    files = module_names(root)
    # each check reads the whole package: parsed once per state of its files (a file changed, added or removed
    # is a new key), not once per check
    key = (str(root), tuple((m, p.stat().st_mtime_ns, p.stat().st_size) for m, p in files.items()))
    if key not in _VISITED:
        names = set(files)
        visitors = {}
        for module, path in files.items():
            visitor = _Visitor(module, path, names, root.name)
            visitor.visit(ast.parse(path.read_text(encoding="utf-8"), filename=str(path)))
            visitors[module] = visitor
        _VISITED[key] = visitors
    return files, _VISITED[key]


_VISITED: dict = {}


def package_imports(root: Path = PACKAGE_ROOT) -> tuple[dict[str, Path], list[Import]]:
    """All intra-package imports of the package in directory ``root``."""
    files, visitors = _visit_all(root)
    found = []
    for module, visitor in visitors.items():
        found.extend(i for i in visitor.found if i.target != module)
    return files, found


def external_imports(root: Path = PACKAGE_ROOT) -> dict[str, list[tuple[str, int]]]:
    """Module -> the modules outside the package it imports (dotted, ``a.b`` for ``from a
    import b``), with their lines."""
    return {m: v.external for m, v in _visit_all(root)[1].items()}


def private_uses(root: Path = PACKAGE_ROOT) -> dict[str, list[tuple[str, str, int]]]:
    """Module -> the private names of other package modules it uses: (module, name, line)."""
    return {m: [u for u in v.private if u[0] != m] for m, v in _visit_all(root)[1].items()}


def find_cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (or a self loop), by Tarjan."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []
    counter = [0]

    def strongconnect(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                strongconnect(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1 or v in edges.get(v, ()):
                out.append(sorted(comp))

    for v in sorted(edges):
        if v not in index:
            strongconnect(v)
    return out


def cycle_through(component: list[str], edges: dict[str, set[str]]) -> list[str]:
    """A shortest cycle from the first module of a strongly connected component back to it."""
    start = component[0]
    inside = set(component)
    paths = {start: [start]}
    frontier = [start]
    while frontier:
        nxt = []
        for v in frontier:
            for w in sorted(edges.get(v, ())):
                if w == start:
                    return paths[v] + [start]
                if w in inside and w not in paths:
                    paths[w] = paths[v] + [w]
                    nxt.append(w)
        frontier = nxt
    raise AssertionError(f"{component} is not a cycle")  # pragma: no cover


def import_graph(imports: list[Import]) -> dict[str, set[str]]:
    edges: dict[str, set[str]] = {}
    for i in imports:
        edges.setdefault(i.source, set()).add(i.target)
    return edges


def problems(root: Path = PACKAGE_ROOT) -> list[str]:
    """Every violation of the two rules, as readable lines (empty: the structure is fine)."""
    _, imports = package_imports(root)
    edges = import_graph(imports)
    out = [f"import cycle: {' -> '.join(cycle_through(c, edges))}" for c in find_cycles(edges)]
    for i in imports:
        if i.target == "?":
            out.append(f"{i.source}:{i.lineno}: dynamic import with a computed name")
        elif i.in_function:
            out.append(f"{i.source}:{i.lineno}: imports {i.target} inside a function")
    return out


# --------------------------------------------------------------------------- the real tree
def test_the_package_is_found():
    files, imports = package_imports()
    assert {"rotlab", "rotlab.quaternion", "rotlab.euler", "rotlab._validation"} <= set(files)
    assert any(i.source == "rotlab" and i.target == "rotlab.quaternion" for i in imports)


def test_no_import_cycles_and_no_function_level_imports():
    assert problems() == []


_NOTEBOOKS = ("nb01_keyframing", "nb02_rotation_groups", "nb03_basic_rotations", "nb04_euler_angles",
              "nb05_arbitrary_axis", "nb06_quaternions", "nb07_slerp")

#: The layers of the package, bottom up: (what the layer is, its modules). A module imports only
#: modules of the layers below its own. The first nine are the core (``import rotlab``); the
#: course modules above them are imported by name (``from rotlab import widgets``).
LAYERS = (
    ("input checks", ("rotlab._validation",)),
    ("kernels: basic rotations", ("rotlab.basic",)),
    ("kernels: axis-angle", ("rotlab._axis_angle_kernels",)),
    ("kernels: quaternions", ("rotlab._quaternion_kernels",)),
    ("kernels: Euler angles", ("rotlab._euler_kernels",)),
    ("checked conversions", ("rotlab.axis_angle", "rotlab.euler", "rotlab.groups")),
    ("the value class", ("rotlab.quaternion",)),
    ("interpolation", ("rotlab.interpolation",)),
    ("the core package", ("rotlab",)),
    # the course
    ("nbgrader's region markers, read and written (plain text; the tools, the reference solutions, the grader)",
     ("rotlab.regions",)),
    ("colours (plain data)", ("rotlab.style",)),
    ("shapes and scene geometry, below both renderers (numpy)", ("rotlab.shapes",)),
    ("matplotlib drawing (the notebooks' figures)", ("rotlab.plot",)),
    ("the description of a 3D view: Panel, Handle", ("rotlab.scene.panel",)),
    ("renderers", ("rotlab.scene.three", "rotlab.scene.mpl")),
    ("the stage: picks a renderer", ("rotlab.scene.stage",)),
    ("the scene package", ("rotlab.scene",)),
    ("browser-side controls: Play, slider names", ("rotlab.widgets.controls",)),
    ("explorer machinery", ("rotlab.widgets.explorer",)),
    ("explorers, one module per notebook", tuple(f"rotlab.widgets.{n}" for n in _NOTEBOOKS)),
    ("the widgets package", ("rotlab.widgets",)),
    # the grader's kernel half, below the checker that records with it (rotlab.grading; no nbgrader)
    ("grading, in the kernel: the learner's side of a recorded call", ("rotlab.grading.learner_side",)),
    ("grading, in the kernel: what a learner's function runs; answers as plain data",
     ("rotlab.grading.recorder", "rotlab.grading.plain")),
    ("exercises: what the learner reads (the feedback and hint boxes, numbers in words)", ("rotlab.exercises.boxes",)),
    ("exercises: tolerances (typed-in and computed numbers)", ("rotlab.exercises.tolerances",)),
    ("exercises: the checkers' toolkit (outcomes, answers to arrays, comparing rotations)",
     ("rotlab.exercises.toolkit",)),
    ("exercises: the library standing in for the learner's code", ("rotlab.exercises.stand_ins",)),
    ("exercises: the registry and the public API (check, hint, configure)", ("rotlab.exercises.engine",)),
    ("the check's kernel handler, the reference solutions", ("rotlab.exercises.kernel", "rotlab.exercises.reference")),
    ("exercises, one module per notebook", tuple(f"rotlab.exercises.{n}" for n in _NOTEBOOKS)),
    ("the exercises package", ("rotlab.exercises",)),
    ("grading, in the kernel: the grader's agent", ("rotlab.grading.agent",)),
    # the learner's own copy of the course (`make lab`; standard library only, not imported by rotlab)
    ("the learner's copy of the course", ("rotlab.learner_copy",)),
    # instructors' tools (not imported by rotlab)
    ("grading: a class's autograde run, the learners' validate config", ("rotlab.grading.runs", "rotlab.grading.learners")),
    ("grading: notebook scan, reports", ("rotlab.grading.scan", "rotlab.grading.reports")),
    ("grading: hidden cases as data; the grading kernel's sandbox; the second run's bare package; bounded outputs, "
     "sanitized learner markup",
     ("rotlab.grading.hidden", "rotlab.grading.sandbox", "rotlab.grading.bare", "rotlab.grading.outputs",
      "rotlab.grading.sanitize")),
    ("grading: the grader's verdict", ("rotlab.grading.judge",)),
    ("grading: requests to the kernel's agent", ("rotlab.grading.link",)),
    ("grading: the second run, where the library cannot stand in", ("rotlab.grading.second_run",)),
    ("grading: nbgrader preprocessors", ("rotlab.grading.preprocessors",)),
    ("the grading package", ("rotlab.grading", "rotlab.grading.__main__")),
)
CORE = frozenset(m for _, mods in LAYERS[:9] for m in mods)
#: The view (what draws) and the exercises (what checks) do not import each other.
VIEW = frozenset(m for m in (mm for _, mods in LAYERS for mm in mods)
                 if m.split(".")[1:2] in (["shapes"], ["plot"], ["scene"], ["widgets"]))
EXERCISES = frozenset(m for _, mods in LAYERS for m in mods if m.startswith("rotlab.exercises"))
#: The geometry below both renderers, and the only third-party package it may import.
GEOMETRY = {"rotlab.shapes": ("numpy",)}
#: Each renderer with what is its own: no other renderer imports any of it.
RENDERERS = {
    "rotlab.scene.three": ("rotlab.scene.three", "anywidget"),
    "rotlab.scene.mpl": ("rotlab.scene.mpl", "rotlab.plot", "matplotlib.figure",
                         "matplotlib.pyplot", "matplotlib.backends", "mpl_toolkits"),
}


def _rank(layers=LAYERS) -> dict[str, int]:
    return {m: i for i, (_, mods) in enumerate(layers) for m in mods}


def _within(name: str, prefixes) -> bool:
    return any(name == p or name.startswith(p + ".") for p in prefixes)


def layer_problems(root: Path = PACKAGE_ROOT, layers=LAYERS, geometry=None,
                   renderers=None) -> list[str]:
    """Every import against the layers, the geometry's and the renderers' rules."""
    geometry = GEOMETRY if geometry is None else geometry
    renderers = RENDERERS if renderers is None else renderers
    files, imports = package_imports(root)
    rank = _rank(layers)
    out = [f"{m}: in no layer of LAYERS (tests/test_structure.py): place it"
           for m in files if m not in rank]
    out += [f"LAYERS names {m}, which does not exist" for m in rank if m not in files]
    for i in imports:
        if i.source in rank and i.target in rank and rank[i.target] >= rank[i.source]:
            out.append(f"{i.source}:{i.lineno}: imports {i.target}, which is not below it "
                       f"({layers[rank[i.source]][0]!r} imports {layers[rank[i.target]][0]!r})")
    external = external_imports(root)
    for module, allowed in geometry.items():
        for name, line in external.get(module, []):
            if not _within(name, ("__future__", *allowed)):
                out.append(f"{module}:{line}: the geometry imports {name} (only "
                           f"{', '.join(allowed)})")
    for module in renderers:
        others = [o for r, own in renderers.items() if r != module for o in own]
        reached = [(i.target, i.lineno) for i in imports if i.source == module]
        reached += external.get(module, [])
        for name, line in reached:
            if _within(name, others):
                out.append(f"{module}:{line}: a renderer imports {name}, another renderer's")
    return out


def private_problems(root: Path = PACKAGE_ROOT, core=CORE) -> list[str]:
    """Uses of a private name of a module outside the user's own subpackage."""
    files = module_names(root)

    def package(m):
        return _package_of(m, files[m])

    out = []
    for module, uses in private_uses(root).items():
        for target, name, line in sorted(set(uses), key=lambda u: (u[2], u[0], u[1])):
            same = package(module) == package(target) != root.name
            if not same and not (module in core and target in core):
                out.append(f"{module}:{line}: uses {target}.{name}, a private name of "
                           "another room")
    return out


def test_layers_run_one_way():
    """Each module imports only from the layers below it (issues 11 and 17)."""
    assert layer_problems() == []
    # the core never imports the course modules (plot, widgets, exercises, style, ...)
    _, imports = package_imports()
    assert not [i for i in imports if i.source in CORE and i.target not in CORE]
    # the view and the exercises are apart
    assert "rotlab.scene.three" in VIEW and "rotlab.exercises.engine" in EXERCISES
    assert not [i for i in imports if (i.source in VIEW and i.target in EXERCISES)
                or (i.source in EXERCISES and i.target in VIEW)]


def test_no_private_names_across_rooms():
    assert private_problems() == []


def test_the_geometry_is_numpy_only_and_the_renderers_apart():
    external = external_imports()
    assert {n.partition(".")[0] for n, _ in external["rotlab.shapes"]} <= {"__future__", "numpy"}
    mpl_own = RENDERERS["rotlab.scene.mpl"]
    assert not [n for n, _ in external["rotlab.scene.three"] if _within(n, mpl_own)]
    assert not [n for n, _ in external["rotlab.scene.mpl"] if _within(n, ("anywidget",))]


# --------------------------------------------------------------------------- the checks can fail
def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    root = tmp_path / "rotlab"
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return root


def test_a_cycle_is_found(tmp_path):
    root = _tree(tmp_path, {
        "__init__.py": "from .a import f\n",
        "a.py": "from .b import g\n\ndef f():\n    return g()\n",
        "b.py": "import numpy as np\nfrom . import c\n\ndef g():\n    return 1\n",
        "c.py": "from rotlab.a import f\n",   # a -> b -> c -> a
    })
    found = problems(root)
    assert found == ["import cycle: rotlab.a -> rotlab.b -> rotlab.c -> rotlab.a"]


def test_a_cycle_through_a_function_level_import_is_found(tmp_path):
    root = _tree(tmp_path, {
        "__init__.py": "",
        "euler.py": "from .quaternion import mul\n",
        "quaternion.py": "def mul():\n    from .euler import x\n    return x\n",
    })
    found = problems(root)
    assert "import cycle: rotlab.euler -> rotlab.quaternion -> rotlab.euler" in found
    assert "rotlab.quaternion:2: imports rotlab.euler inside a function" in found


def test_relative_imports_in_subpackages_resolve(tmp_path):
    root = _tree(tmp_path, {
        "__init__.py": "from .exercises import check\n",
        "exercises/__init__.py": "from .engine import check\nfrom . import nb04\n",
        "exercises/engine.py": "from .. import quaternion\n\ndef check():\n    pass\n",
        "exercises/nb04.py": "from .engine import check\nimport rotlab.exercises.engine\n",
        "quaternion.py": "import rotlab\n",  # quaternion -> rotlab -> exercises -> engine -> quaternion
    })
    files, imports = package_imports(root)
    assert "rotlab.exercises.nb04" in files
    edges = import_graph(imports)
    assert edges["rotlab.exercises"] == {"rotlab.exercises.engine", "rotlab.exercises.nb04"}
    assert edges["rotlab.exercises.engine"] == {"rotlab.quaternion"}
    assert problems(root) == [
        "import cycle: rotlab -> rotlab.exercises -> rotlab.exercises.engine -> rotlab.quaternion -> rotlab"
    ]


def test_function_level_and_dynamic_imports_are_reported(tmp_path):
    root = _tree(tmp_path, {
        "__init__.py": (
            "def __getattr__(name):\n"
            "    import importlib\n"
            "    return importlib.import_module(f'.{name}', __name__)\n"
        ),
        "plot.py": "def figure():\n    import matplotlib.pyplot as plt\n    from . import style\n    return plt\n",
        "style.py": "def later():\n    return __import__('rotlab.plot')\n",
    })
    found = problems(root)
    assert found == [
        "import cycle: rotlab.plot -> rotlab.style -> rotlab.plot",
        "rotlab:3: dynamic import with a computed name",
        "rotlab.plot:3: imports rotlab.style inside a function",
        "rotlab.style:2: imports rotlab.plot inside a function",
    ]
    # matplotlib inside a function is a third-party deferred import: not reported
    assert not [p for p in found if "matplotlib" in p]


_SCENE_TREE = {
    "__init__.py": "",
    "shapes.py": "import numpy as np\n",
    "plot.py": "import matplotlib.colors\nfrom . import shapes\n",
    "scene/__init__.py": "from .three import Scene\nfrom .mpl import Panel\n",
    "scene/three.py": "import anywidget\nfrom .. import shapes\n",
    "scene/mpl.py": "from rotlab import plot, shapes\n",
}
_SCENE_LAYERS = (("the package", ("rotlab",)), ("geometry", ("rotlab.shapes",)),
                 ("drawing", ("rotlab.plot",)),
                 ("renderers", ("rotlab.scene.three", "rotlab.scene.mpl")),
                 ("scene", ("rotlab.scene",)))


def _layer_check(tmp_path, **changes):
    root = _tree(tmp_path, {**_SCENE_TREE, **changes})
    return layer_problems(root, _SCENE_LAYERS)


def test_the_synthetic_scene_tree_passes(tmp_path):
    assert _layer_check(tmp_path) == []


def test_a_renderer_importing_another_renderer_is_found(tmp_path):
    found = _layer_check(tmp_path, **{"scene/three.py": "from . import mpl\n"})
    assert "rotlab.scene.three:1: a renderer imports rotlab.scene.mpl, another renderer's" in found
    assert any("imports rotlab.scene.mpl, which is not below it" in p for p in found)
    found = _layer_check(tmp_path, **{"scene/three.py": "from rotlab.plot import draw_frame\n"})
    assert found == ["rotlab.scene.three:1: a renderer imports rotlab.plot, another renderer's"]
    found = _layer_check(tmp_path, **{"scene/mpl.py": "import anywidget\nfrom .. import plot\n"})
    assert found == ["rotlab.scene.mpl:1: a renderer imports anywidget, another renderer's"]
    found = _layer_check(tmp_path, **{"scene/three.py": "from mpl_toolkits.mplot3d import art3d\n"})
    assert found == ["rotlab.scene.three:1: a renderer imports mpl_toolkits.mplot3d.art3d, "
                     "another renderer's"]


def test_the_geometry_importing_a_drawing_library_is_found(tmp_path):
    found = _layer_check(tmp_path, **{"shapes.py": "import numpy\nimport matplotlib.colors as mc\n"
                                      "from anywidget import AnyWidget\n"})
    assert found == ["rotlab.shapes:2: the geometry imports matplotlib.colors (only numpy)",
                     "rotlab.shapes:3: the geometry imports anywidget.AnyWidget (only numpy)"]
    found = _layer_check(tmp_path, **{"shapes.py": "def f():\n    import matplotlib.pyplot\n"})
    assert found == ["rotlab.shapes:2: the geometry imports matplotlib.pyplot (only numpy)"]
    found = _layer_check(tmp_path, **{"shapes.py": "from . import plot\n"})
    assert any("rotlab.shapes:1: imports rotlab.plot, which is not below it" in p for p in found)


def test_an_unplaced_module_is_found(tmp_path):
    found = _layer_check(tmp_path, **{"scene/webgpu.py": "from .. import shapes\n"})
    assert found == [
        "rotlab.scene.webgpu: in no layer of LAYERS (tests/test_structure.py): place it"]


def test_a_private_name_of_another_room_is_found(tmp_path):
    root = _tree(tmp_path, {
        **_SCENE_TREE,
        "scene/three.py": "from rotlab import plot\nfrom ..shapes import _unit\n\n"
                          "def f(R):\n    return plot._as_matrix(R)\n",
        "scene/panel.py": "def _vis():\n    pass\n",
        "scene/mpl.py": "from .panel import _vis\nimport rotlab.plot\nx = rotlab.plot.DEFAULT\n",
    })
    assert private_problems(root, core=frozenset()) == [
        "rotlab.scene.three:2: uses rotlab.shapes._unit, a private name of another room",
        "rotlab.scene.three:5: uses rotlab.plot._as_matrix, a private name of another room",
    ]


def test_a_clean_tree_passes(tmp_path):
    root = _tree(tmp_path, {
        "__init__.py": "from .b import g\n",
        "a.py": "import math\n",
        "b.py": "from .a import math\n\ndef g():\n    import scipy\n    return scipy\n",
    })
    assert problems(root) == []


# --------------------------------------------------------------------------- the table
def table(root: Path = PACKAGE_ROOT) -> str:
    files, imports = package_imports(root)
    rank = _rank()
    rows = ["| layer | module | lines | imports (module level) | imports inside functions |",
            "|---:|---|---:|---|---|"]
    short = lambda m: m.removeprefix("rotlab.") if m != "rotlab" else "rotlab"  # noqa: E731
    for module, path in sorted(files.items(), key=lambda kv: (rank.get(kv[0], -1), kv[0])):
        lines = len(path.read_text(encoding="utf-8").splitlines())
        top = sorted({short(i.target) for i in imports if i.source == module and not i.in_function})
        deferred = sorted({short(i.target) for i in imports if i.source == module and i.in_function})
        layer = rank.get(module, "?")
        rows.append(f"| {layer} | {short(module)} | {lines} | {', '.join(top)} | "
                    f"{', '.join(deferred)} |")
    cycles = find_cycles(import_graph(imports))
    rows.append("")
    edges = import_graph(imports)
    rows.append("cycles: " + ("; ".join(f"{{{', '.join(map(short, c))}}}, e.g. "
                                        + " -> ".join(map(short, cycle_through(c, edges))) for c in cycles)
                              if cycles else "none"))
    return "\n".join(rows)


if __name__ == "__main__":
    print(table(Path(sys.argv[1]) if len(sys.argv) > 1 else PACKAGE_ROOT))
