"""Notebook 2, rotation groups: orthogonal, rotation or reflection.

This notebook's exercises: their cases, diagnoses and hints. Each is registered
with :func:`~rotlab.exercises.engine.exercise` under the notebook's name.
"""

from __future__ import annotations

import numpy as np

from .engine import exercise
from .toolkit import Invalid, NotAttempted, Wrong, kind_of, require_value

NOTEBOOK = "02_rotation_groups"

#: The matrices of the classification exercise (the notebook prints the same ones).
CLASSIFY_MATRICES = {
    "A": [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    "B": [[0, 1, 0], [1, 0, 0], [0, 0, 1]],
    "C": [[1, 1, 0], [0, 1, 0], [0, 0, 1]],
    "D": [[-1, 0, 0], [0, -1, 0], [0, 0, -1]],
    "E": [[0.6, 0, 0.8], [0, 1, 0], [-0.8, 0, 0.6]],
    "F": [[2, 0, 0], [0, 2, 0], [0, 0, 2]],
}
_CLASS_WORDS = {
    "rotation": "rotation", "so(3)": "rotation", "so3": "rotation", "proper": "rotation",
    "proper rotation": "rotation", "special orthogonal": "rotation", "in so(3)": "rotation",
    "reflection": "reflection", "improper": "reflection", "improper rotation": "reflection",
    "reflexion": "reflection", "point reflection": "reflection", "rotoreflection": "reflection",
    "not orthogonal": "not orthogonal", "neither": "not orthogonal", "none": "not orthogonal",
    "not in o(3)": "not orthogonal", "non orthogonal": "not orthogonal", "nonorthogonal": "not orthogonal",
}


def _class_word(word):
    """The class a learner's word names ("Not-orthogonal", "proper rotation"), or None."""
    if not isinstance(word, str):
        return None
    return _CLASS_WORDS.get(" ".join(word.strip().lower().replace("-", " ").replace("_", " ").split()))


def _classify(A) -> str:
    A = np.asarray(A, dtype=float)
    orthogonal = np.max(np.abs(A.T @ A - np.eye(3))) <= 1e-9
    return ("reflection", "rotation")[int(np.linalg.det(A) > 0)] if orthogonal else "not orthogonal"


@exercise(
    "classify-matrices", NOTEBOOK, "value",
    "Orthogonal, rotation or reflection?",
    nudges=[
        "Two questions per matrix: does it keep lengths and angles (eq. 1: is A^T A the identity?), "
        "and if so, does it keep orientation (eq. 2: the sign of det A)?",
        "Orthogonal with det = +1: 'rotation'. Orthogonal with det = -1: 'reflection'. A^T A != I: 'not orthogonal'.",
    ],
    stronger=[
        "In numpy, A.T @ A is A^T A: compare it with the identity, np.eye(3), using np.allclose (the entries are "
        "rounded); np.linalg.det(A) gives det A. For D = -I, mind the dimension: what is (-1)^3?",
    ],
    points=1,
)
def _check_classify(answer):
    answer = require_value(answer)
    names = list(CLASSIFY_MATRICES)
    if isinstance(answer, (list, tuple)) and len(answer) == len(names):
        answer = dict(zip(names, answer))
    if isinstance(answer, dict):
        blank = [n for n in names if answer.get(n, None) is ...]
        if blank:
            raise NotAttempted(f"Replace the ... for {', '.join(blank)} by 'rotation', 'reflection' or 'not orthogonal'.")
    if not isinstance(answer, dict):
        raise Invalid(f"Give a dict such as {{'A': 'rotation', 'B': 'reflection', ...}} (or a list of {len(names)} words in the order A..F), "
                       f"but you gave {kind_of(answer)}.")
    missing = [n for n in names if n not in answer]
    if missing:
        raise Invalid(f"Your dict has no entry for {', '.join(missing)}.")
    problems = []
    for n in names:
        word = answer[n]
        label = _class_word(word)
        if label is None:
            if isinstance(word, str) and word.strip().lower() in ("orthogonal", "o(3)", "in o(3)"):
                raise Invalid(f"{n}: rotations and reflections are both orthogonal: say which, 'rotation' "
                               "(det = +1) or 'reflection' (det = -1).")
            raise Invalid(f"{n}: use one of 'rotation', 'reflection', 'not orthogonal' (got {word!r}).")
        truth = _classify(CLASSIFY_MATRICES[n])
        if label != truth:
            # The property to look at, not its value: "det B = -1" beside "you said 'rotation'" left one word
            # to pick (issue 28), and a blind guess for all six must not come back as the answer key.
            if truth == "not orthogonal" or label == "not orthogonal":
                why = f"look at {n}^T {n} (eq. 1: orthogonal means A^T A = I)"
            else:
                why = f"look at det {n} (eq. 2: its sign tells rotations and reflections apart)"
            problems.append(f"{n}: you said {label!r}; {why}")
    if problems:
        raise Wrong("; ".join(problems) + ".")
    return "All six right: orthogonal means A^T A = I (eq. 1); a rotation also has det = +1 (eq. 2)."
