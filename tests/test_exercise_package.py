"""The layout of ``rotlab.exercises``: the engine's rooms, one module per lecture notebook.

* each lecture notebook's exercises are defined in ``rotlab/exercises/nbNN_<notebook>.py``
  and nowhere else, so whoever adds an exercise to notebook 4 opens one file;
* the engine and its rooms (:data:`ROOMS`: the boxes, the tolerances, the toolkit, the stand-ins, the
  registry) never import a topic module (only the package ``__init__`` does);
* a topic module imports only public names of those rooms (no ``_x``);
* no import inside a function between rotlab's own modules.
"""

from __future__ import annotations

import ast
from pathlib import Path

import rotlab
from rotlab import exercises as ex
from rotlab.exercises import boxes, engine

PACKAGE = Path(ex.__file__).parent
LECTURES = ["01_keyframing", "02_rotation_groups", "03_basic_rotations", "04_euler_angles",
            "05_arbitrary_axis", "06_quaternions", "07_slerp"]


#: The engine's rooms: what a topic module is written with.
ROOMS = ("boxes", "tolerances", "toolkit", "stand_ins", "engine")


def _tree(name):
    return ast.parse((PACKAGE / f"{name}.py").read_text(encoding="utf-8"))


def test_one_module_per_lecture_notebook_holds_its_exercises():
    modules = sorted(p.stem for p in PACKAGE.glob("nb*.py"))
    assert modules == [f"nb{stem}" for stem in LECTURES]
    for e in ex.EXERCISES.values():
        assert e.checker.__module__ == f"rotlab.exercises.nb{e.notebook}", e.id
    assert [e.notebook for e in ex.EXERCISES.values()] == sorted(e.notebook for e in ex.EXERCISES.values())


def test_public_api_is_the_engine_s():
    for name in ("check", "hint", "EXERCISES", "exercise_ids", "strict_mode", "ExerciseCheckFailed", "STRICT_ENV"):
        assert getattr(ex, name) is getattr(engine, name), name
    for name in ("Feedback", "Hint"):
        assert getattr(ex, name) is getattr(boxes, name), name
    assert ex.keyframe_keys().shape == (4, 4)
    assert rotlab.exercises is ex


def _rotlab_imports(tree, module):
    """(names imported from rotlab's own modules, whether any such import sits inside a function)."""
    found, nested = [], []
    parents = {child: node for node in ast.walk(tree) for child in ast.iter_child_nodes(node)}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            target = ("." * node.level) + (node.module or "")
        elif isinstance(node, ast.Import):
            target = ",".join(a.name for a in node.names)
        else:
            continue
        if not (target.startswith(".") or "rotlab" in target):
            continue
        if isinstance(node, ast.ImportFrom) and not node.module:  # from . import a, b
            target += ",".join(a.name for a in node.names)
        found.append(target)
        up = parents.get(node)
        while up is not None:
            if isinstance(up, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
                nested.append(f"{module}: {target} inside {getattr(up, 'name', 'lambda')}")
            up = parents.get(up)
    return found, nested


def test_engine_never_imports_a_topic_module_and_no_function_level_imports():
    for room in ROOMS:
        targets, nested = _rotlab_imports(_tree(room), room)
        assert not [t for t in targets if "nb0" in t], (room, targets)
        assert not nested, nested
    for stem in LECTURES:
        targets, nested = _rotlab_imports(_tree(f"nb{stem}"), stem)
        assert not nested, nested
        # a topic module uses the engine and the library, never another topic module
        assert not [t for t in targets if "nb0" in t], (stem, targets)
    targets, nested = _rotlab_imports(_tree("__init__"), "__init__")
    assert not nested
    imported = " ".join(targets)
    assert all(f"nb{stem}" in imported for stem in LECTURES), targets


def _private_uses(tree) -> list:
    """The private names (``_x``) of the engine's rooms a module's tree imports or reads."""
    private = [f"{node.module}.{a.name}" for node in ast.walk(tree)
               if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module in ROOMS
               for a in node.names if a.name.startswith("_")]
    modules = {a.asname or a.name for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)
               and node.level == 1 and not node.module for a in node.names if a.name in ROOMS}
    private += [f"{node.value.id}.{node.attr}" for node in ast.walk(tree) if isinstance(node, ast.Attribute)
                and isinstance(node.value, ast.Name) and node.value.id in modules and node.attr.startswith("_")]
    return private


def test_a_topic_module_uses_only_public_names_of_the_engine_s_rooms():
    """What a topic module is written with is public (issue 26): no ``from .toolkit import _x``, no ``toolkit._x``."""
    for stem in LECTURES:
        tree = _tree(f"nb{stem}")
        assert not _private_uses(tree), (stem, _private_uses(tree))
        assert any(isinstance(node, ast.ImportFrom) and node.module in ROOMS for node in ast.walk(tree)), stem
    # the check finds both ways in (as the topic modules were written before the split)
    before = ast.parse("from .engine import COMPUTED_ATOL, _Wrong, _exercise\nfrom . import toolkit as t\n"
                       "from .toolkit import call\nx = t._in(1, 2) + t.case")
    assert _private_uses(before) == ["engine._Wrong", "engine._exercise", "t._in"]
