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

``python tests/test_structure.py`` prints the table of modules, their lines, and whom each
imports (function-level imports marked), as recorded in the report of issue 11.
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

    def visit_ImportFrom(self, node):
        if node.level:
            dotted = _resolve_relative(self.module, self.path, node.level, node.module)
        else:
            dotted = node.module or ""
            if not (dotted == self.top or dotted.startswith(self.top + ".")):
                return
        self._add(_targets(dotted, self.names, [a.name for a in node.names]), node)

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


def package_imports(root: Path = PACKAGE_ROOT) -> tuple[dict[str, Path], list[Import]]:
    """All intra-package imports of the package in directory ``root``."""
    files = module_names(root)
    names = set(files)
    found = []
    for module, path in files.items():
        visitor = _Visitor(module, path, names, root.name)
        visitor.visit(ast.parse(path.read_text(encoding="utf-8"), filename=str(path)))
        found.extend(i for i in visitor.found if i.target != module)
    return files, found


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


def test_layers_run_one_way():
    """The core's layers (issue 11): kernels import only checks, conversions only kernels and checks."""
    layer = {  # an import must go to a lower rank
        "rotlab._validation": 0,                  # input checks
        "rotlab.basic": 1,                        # kernels, bottom up
        "rotlab._axis_angle_kernels": 2,
        "rotlab._quaternion_kernels": 3,
        "rotlab._euler_kernels": 4,
        "rotlab.axis_angle": 5, "rotlab.euler": 5, "rotlab.groups": 5,  # checked conversions
        "rotlab.quaternion": 6,                   # the value class
        "rotlab.interpolation": 7,
        "rotlab": 8,
    }
    _, imports = package_imports()
    for i in imports:
        if i.source in layer and i.target in layer:
            assert layer[i.target] < layer[i.source], \
                f"{i.source} (rank {layer[i.source]}) imports {i.target} (rank {layer[i.target]})"
    # the core never imports the course modules (plot, widgets, exercises, style)
    core = set(layer)
    assert not [i for i in imports if i.source in core and i.target not in core]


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
    rows = ["| module | lines | imports (module level) | imports inside functions |", "|---|---:|---|---|"]
    short = lambda m: m.removeprefix("rotlab.") if m != "rotlab" else "rotlab"  # noqa: E731
    for module, path in files.items():
        lines = len(path.read_text(encoding="utf-8").splitlines())
        top = sorted({short(i.target) for i in imports if i.source == module and not i.in_function})
        deferred = sorted({short(i.target) for i in imports if i.source == module and i.in_function})
        rows.append(f"| {short(module)} | {lines} | {', '.join(top)} | {', '.join(deferred)} |")
    cycles = find_cycles(import_graph(imports))
    rows.append("")
    edges = import_graph(imports)
    rows.append("cycles: " + ("; ".join(f"{{{', '.join(map(short, c))}}}, e.g. "
                                        + " -> ".join(map(short, cycle_through(c, edges))) for c in cycles)
                              if cycles else "none"))
    return "\n".join(rows)


if __name__ == "__main__":
    print(table(Path(sys.argv[1]) if len(sys.argv) > 1 else PACKAGE_ROOT))
