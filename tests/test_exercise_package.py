"""The layout of ``rotlab.exercises``: one engine, one module per lecture notebook.

* each lecture notebook's exercises are defined in ``rotlab/exercises/nbNN_<notebook>.py``
  and nowhere else, so whoever adds an exercise to notebook 4 opens one file;
* the engine never imports a topic module (only the package ``__init__`` does);
* no import inside a function between rotlab's own modules.
"""

from __future__ import annotations

import ast
from pathlib import Path

import rotlab
from rotlab import exercises as ex
from rotlab.exercises import engine

PACKAGE = Path(ex.__file__).parent
LECTURES = ["01_keyframing", "02_rotation_groups", "03_basic_rotations", "04_euler_angles",
            "05_arbitrary_axis", "06_quaternions", "07_slerp"]


def _tree(name):
    return ast.parse((PACKAGE / f"{name}.py").read_text(encoding="utf-8"))


def test_one_module_per_lecture_notebook_holds_its_exercises():
    modules = sorted(p.stem for p in PACKAGE.glob("nb*.py"))
    assert modules == [f"nb{stem}" for stem in LECTURES]
    for e in ex.EXERCISES.values():
        assert e.checker.__module__ == f"rotlab.exercises.nb{e.notebook}", e.id
    assert [e.notebook for e in ex.EXERCISES.values()] == sorted(e.notebook for e in ex.EXERCISES.values())


def test_public_api_is_the_engine_s():
    for name in ("check", "hint", "Feedback", "Hint", "EXERCISES", "exercise_ids", "strict_mode",
                 "ExerciseCheckFailed", "STRICT_ENV"):
        assert getattr(ex, name) is getattr(engine, name), name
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
    targets, nested = _rotlab_imports(_tree("engine"), "engine")
    assert not [t for t in targets if "nb0" in t], targets
    assert not nested
    for stem in LECTURES:
        targets, nested = _rotlab_imports(_tree(f"nb{stem}"), stem)
        assert not nested, nested
        # a topic module uses the engine and the library, never another topic module
        assert not [t for t in targets if "nb0" in t], (stem, targets)
    targets, nested = _rotlab_imports(_tree("__init__"), "__init__")
    assert not nested
    imported = " ".join(targets)
    assert all(f"nb{stem}" in imported for stem in LECTURES), targets
