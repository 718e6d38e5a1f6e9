"""Scaffold a new exercise: its cells in the solution notebook and its record and checker stub.

    .venv/bin/python tools/new_exercise.py 06 unit-inverse --kind function --answer unit_inverse \\
        --library Quaternion.inv [--points 1]
    make exercise NB=06 ID=unit-inverse KIND=function ANSWER=unit_inverse LIBRARY=Quaternion.inv

This is step 1 of the README's "Adding an exercise". It writes

* into ``solutions/NN_*_solutions.ipynb``, before its closing cell, three cells with nbgrader's
  metadata (schema 3): the task (markdown, locked), the answer (``solution``, with a
  ``### BEGIN SOLUTION`` / ``### END SOLUTION`` region) and the check (``grade``, locked, with the
  points), ids ``<id>-task``, ``<id>-answer``, ``<id>-check``;
* at the end of ``rotlab/exercises/nbNN_*.py``, the exercise's record (``@exercise(...)``: id,
  notebook, kind, title, hints, points and, for a function, ``allow`` and ``library``) on a
  checker stub that raises until it is written.

Every placeholder it leaves says ``TODO (step N)``; tests/test_exercise_steps.py fails, naming the
step, while one is left. Nothing is overwritten: an id that exists already is refused.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from rotlab.regions import BEGIN_SOLUTION, END_SOLUTION  # noqa: E402  (this checkout's: the markers' one spelling)

SOLUTIONS = ROOT / "solutions"
TOPICS = ROOT / "rotlab" / "exercises"
TODO = "TODO (step {})"


def _one(pattern: str, where: Path) -> Path:
    found = sorted(where.glob(pattern))
    if len(found) != 1:
        raise SystemExit(f"expected one {where.relative_to(ROOT)}/{pattern}, found {[p.name for p in found]}")
    return found[0]


def nbgrader_meta(grade_id: str, *, solution=False, grade=False, locked=True, points=None) -> dict:
    """nbgrader's cell metadata, schema 3 (points only on a graded cell)."""
    meta = {"grade": grade, "grade_id": grade_id, "locked": locked, "schema_version": 3, "solution": solution}
    if grade:
        meta["points"] = points
    return {"nbgrader": meta}


def cells_for(exercise_id: str, kind: str, answer: str, points: int, number: int) -> list[tuple[str, str, str, dict]]:
    """(cell type, id, source, metadata) of the task, answer and check cells."""
    task = (f"## Exercise {number} · `{exercise_id}`: {TODO.format(3)}, the task in a line\n\n"
            f"{TODO.format(3)}: what to compute or write, with the lecture's equation numbers.")
    if kind == "function":
        body = (f"def {answer}(x):\n"
                f'    """{TODO.format(3)}: what it returns, for which arguments."""\n'
                f"    {BEGIN_SOLUTION}\n"
                f"    raise NotImplementedError  # {TODO.format(3)}: the solution\n"
                f"    {END_SOLUTION}")
    else:
        body = (f"{answer} = ...   # {TODO.format(3)}: what to give, in which units\n"
                f"{BEGIN_SOLUTION}\n"
                f"{answer} = ...   # {TODO.format(3)}: the solution\n"
                f"{END_SOLUTION}")
    check = f'feedback = check("{exercise_id}", {answer})\ndisplay(feedback)'
    return [
        ("markdown", f"{exercise_id}-task", task, nbgrader_meta(f"{exercise_id}-task")),
        ("code", f"{exercise_id}-answer", body, nbgrader_meta(f"{exercise_id}-answer", solution=True, locked=False)),
        ("code", f"{exercise_id}-check", check, nbgrader_meta(f"{exercise_id}-check", grade=True, points=points)),
    ]


def record_for(exercise_id: str, kind: str, points: int, library: tuple) -> str:
    """The record and checker stub appended to the topic module."""
    name = re.sub(r"\W", "_", exercise_id)
    lines = [
        "",
        "",
        "@exercise(",
        f'    "{exercise_id}", NOTEBOOK, "{kind}",',
        f'    "{TODO.format(2)}: the title",',
        f'    nudges=["{TODO.format(2)}: a nudge that points the way"],',
        f'    stronger=["{TODO.format(2)}: a stronger hint (never the solution\'s code)"],',
    ]
    if kind == "function":
        lines += ["    allow=(),  # the rotlab names the learner's code may use",
                  f"    library={tuple(library)!r},".replace("'", '"')]
    lines += [f"    points={points},", ")",
              f"def _check_{name}(answer):",
              f'    raise NotImplementedError("{TODO.format(2)}: the checker of {exercise_id}: its cases, diagnoses '
              'of the named wrong answers, and the message of a right one")', ""]
    return "\n".join(lines)


def scaffold(nb: str, exercise_id: str, kind: str, answer: str, points: int, library=()) -> list[Path]:
    import nbformat  # here, not at the top: nbformat takes about 3 s to import

    if not re.fullmatch(r"[a-z0-9]+(-[a-z0-9]+)*", exercise_id):
        raise SystemExit(f"{exercise_id!r}: an exercise id is lower case words joined by '-' (e.g. unit-inverse)")
    if not answer.isidentifier():
        raise SystemExit(f"{answer!r}: the answer's name must be a Python name")
    if kind not in ("value", "function"):
        raise SystemExit(f"--kind is 'value' or 'function', not {kind!r}")
    if kind == "function" and not library:
        raise SystemExit("a function exercise names the library functions that would answer it: --library "
                         "NAME[,NAME] (inside rotlab, e.g. Quaternion.inv); the learner's code must not call them")
    solution = _one(f"{nb}_*_solutions.ipynb", SOLUTIONS)
    topic = _one(f"nb{nb}_*.py", TOPICS)
    text = topic.read_text(encoding="utf-8")
    if re.search(rf'^\s*"{re.escape(exercise_id)}", NOTEBOOK', text, re.M) or f'"{exercise_id}"' in text:
        raise SystemExit(f"{topic.relative_to(ROOT)} has {exercise_id!r} already")
    book = nbformat.read(solution, as_version=4)
    ids = [c.id for c in book.cells]
    if any(i.startswith(f"{exercise_id}-") for i in ids):
        raise SystemExit(f"{solution.relative_to(ROOT)} has cells of {exercise_id!r} already")
    number = 1 + sum(1 for c in book.cells if c.cell_type == "markdown" and c.source.startswith("## Exercise"))
    at = ids.index("end") if "end" in ids else len(ids)
    new = []
    for cell_type, cell_id, source, meta in cells_for(exercise_id, kind, answer, points, number):
        cell = (nbformat.v4.new_markdown_cell if cell_type == "markdown" else nbformat.v4.new_code_cell)(source)
        cell.id, cell.metadata = cell_id, meta
        new.append(cell)
    book.cells[at:at] = new
    nbformat.write(book, solution)
    topic.write_text(text.rstrip("\n") + "\n" + record_for(exercise_id, kind, points, library), encoding="utf-8")
    return [solution, topic]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("nb", help="the notebook's number, e.g. 06")
    parser.add_argument("id", help="the exercise id, e.g. unit-inverse")
    parser.add_argument("--kind", default="value", choices=("value", "function"))
    parser.add_argument("--answer", help="the name the learner's answer gets (default: the id with _)")
    parser.add_argument("--points", type=int, default=1)
    parser.add_argument("--library", default="", help="function exercises: NAME[,NAME] inside rotlab")
    args = parser.parse_args(argv)
    nb = args.nb.zfill(2)
    answer = args.answer or args.id.replace("-", "_")
    library = tuple(n.strip() for n in args.library.split(",") if n.strip())
    for path in scaffold(nb, args.id, args.kind, answer, args.points, library):
        print(f"wrote {path.relative_to(ROOT)}")
    print("Next: the steps of README.md, 'Adding an exercise' (step 2: the checker, in the topic module); "
          "tests/test_exercise_steps.py names each step still to do.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
