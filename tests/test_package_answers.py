"""The package a graded class installs holds no answer.

A graded class installs rotlab from its wheel or sdist (README, "For
instructors"), never a clone: the repository's ``solutions/`` stays for
self-paced learners. Both archives are built here with the build backend and
every text file in them is searched for

* every line of every solution region of ``solutions/*.ipynb`` (normalised:
  spaces squeezed; lines that say nothing on their own, like ``return q``, a
  bare ``### END SOLUTION`` or ``q = np.asarray(q, dtype=float)``, are left
  out; ``ALLOWED`` names the two a checker holds as its own reference, with why);
* the value exercises' answers in the forms a learner would copy (the Euler
  angles of the 80-degree rotation, the commutator, the slerp step, the
  composed matrix);
* the hidden tests (their marker and their helpers).

It also checks that neither archive carries ``solutions/``, ``source/`` or a
notebook.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import tarfile
import zipfile

import numpy as np
import pytest

import rotlab
from _support import nbformat, ROOT

BEGIN, END = "### BEGIN SOLUTION", "### END SOLUTION"
#: Value answers, as regexes over the package's text (numbers in the roundings a learner would type).
VALUE_ANSWERS = {
    "euler-80 (yxz)": r"33\.1\d*\s*,\s*57\.[56]\d*",
    "euler-80 (ZXZ)": r"70\.8\d*\s*,\s*63\.3\d*",
    "euler-80-other": r"213\.1\d*\s*,\s*122\.4\d*",
    "non-commutative": r"0\s*,\s*-6\s*,\s*6\s*,\s*12\b",
    "slerp-speed": r"0\.2094",
    "composition-order": r"\[\[0,\s*0,\s*1\],\s*\[1,\s*0,\s*0\],\s*\[0,\s*1,\s*0\]\]",
    "lerp-leaves-so3": r"det_M\s*=\s*0\.25",
}
HIDDEN_MARKERS = ("BEGIN HIDDEN TESTS", "_g_cases", "_g_why")
#: Solution lines the package may hold, each with the reason: a checker needs its own reference.
ALLOWED = {
    'return "rotation" if np.linalg.det(A) > 0 else "reflection"':
        "classify-matrices' checker (nb02._classify): the rule the lecture states, det = +1 or -1",
    "u = (t - times[i]) / (times[i + 1] - times[i])":
        "the keyframe checker's local parameter (the exercise is the segment search and slerp on it)",
}
#: Lines that say nothing on their own: an argument made an array.
_PLUMBING = re.compile(r"^\w+(, \w+)* = (np\.asarray\(\w+, dtype=float\)(, )?)+$")


def _norm(line: str) -> str:
    return " ".join(line.split())


def solution_lines() -> dict:
    """{normalised line: where} for the telling lines of every solution region."""
    out = {}
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            inside = False
            for line in cell.source.split("\n"):
                if line.strip() == BEGIN:
                    inside = True
                elif line.strip() == END:
                    inside = False
                elif inside:
                    text = _norm(line.split("  #")[0])
                    # long enough to be telling, and code (not a comment line)
                    if len(text) >= 24 and not text.startswith("#") and not _PLUMBING.match(text):
                        out.setdefault(text, f"{path.name}:{cell.id}")
    return out


@pytest.fixture(scope="module")
def archives(tmp_path_factory):
    # Built in a copy of what goes into the archives (building in the repository would leave build/ and
    # *.egg-info there, and a stale build/ can break a later wheel build).
    src = tmp_path_factory.mktemp("src")
    for name in ("pyproject.toml", "README.md", "LICENSE", "MANIFEST.in"):
        if (ROOT / name).exists():
            shutil.copy(ROOT / name, src / name)
    skip = shutil.ignore_patterns("__pycache__", "*.pyc", "node_modules", ".cache")
    for folder in ("rotlab", "js"):
        shutil.copytree(ROOT / folder, src / folder, ignore=skip)
    out = tmp_path_factory.mktemp("dist")
    code = ("import sys\nfrom setuptools import build_meta\nout = sys.argv[1]\n"
            "print(build_meta.build_sdist(out))\nprint(build_meta.build_wheel(out))\n")
    proc = subprocess.run([sys.executable, "-c", code, str(out)], cwd=src, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    (sdist,), (wheel,) = sorted(out.glob("*.tar.gz")), sorted(out.glob("*.whl"))
    texts = {}
    with tarfile.open(sdist) as tar:
        for m in tar.getmembers():
            if m.isfile():
                texts[f"sdist:{m.name}"] = tar.extractfile(m).read().decode("utf-8", "replace")
    with zipfile.ZipFile(wheel) as z:
        for name in z.namelist():
            texts[f"wheel:{name}"] = z.read(name).decode("utf-8", "replace")
    return texts


@pytest.mark.build
def test_the_archives_carry_no_solutions_or_notebooks(archives):
    bad = [n for n in archives if "/solutions/" in n or "/source/" in n or n.endswith(".ipynb")]
    assert not bad, bad
    assert any(n.endswith("rotlab/exercises/engine.py") for n in archives)  # the checks are there, answers are not


@pytest.mark.build
def test_no_solution_code_in_the_package(archives):
    lines = solution_lines()
    assert len(lines) > 40  # the search has something to find
    found = []
    for name, text in archives.items():
        normalised = {_norm(line) for line in text.split("\n")}
        found += [f"{name}: {line!r} (from {where})" for line, where in lines.items()
                  if line in normalised and line not in ALLOWED]
    assert not found, "\n".join(found)


@pytest.mark.build
@pytest.mark.parametrize("exercise", sorted(VALUE_ANSWERS))
def test_no_value_answer_in_the_package(archives, exercise):
    pattern = re.compile(VALUE_ANSWERS[exercise])
    found = [name for name, text in archives.items() if pattern.search(text)]
    assert not found, (exercise, found)


@pytest.mark.build
def test_no_hidden_test_in_the_package(archives):
    # in code (the README and the package metadata name the marker, to explain it; rotlab/regions.py, the one
    # reader and writer of the markers, names the marker, and nothing else of a hidden test)
    found = [(name, m) for name, text in archives.items() for m in HIDDEN_MARKERS
             if m in text and name.endswith((".py", ".js"))
             and not name.endswith(("rotlab/grading/preprocessors.py", "rotlab/grading/judge.py"))
             and not (name.endswith("rotlab/regions.py") and m == "BEGIN HIDDEN TESTS")]
    assert not found, found


def _typed_answers() -> dict:
    """The value answers as computed here with rotlab, written as a learner would type or copy them."""
    R = rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True)
    h, p, r = rotlab.camera_angles(R, degrees=True)
    qa, pa = rotlab.Quaternion([1.0, 2.0, 0.0, 1.0]), rotlab.Quaternion([0.0, 1.0, 3.0, -1.0])
    R_xz = np.rint(rotlab.rz(90, degrees=True) @ rotlab.rx(90, degrees=True)).astype(int)
    M = (np.eye(3) + rotlab.rz(120, degrees=True)) / 2

    def listed(values, fmt):
        return ", ".join(format(float(v), fmt) for v in values)

    return {
        "euler-80 (yxz)": listed([h, p, r], ".2f"),
        "euler-80 (ZXZ)": listed(rotlab.matrix_to_euler(R, "ZXZ", degrees=True), ".2f"),
        "euler-80-other": listed([h + 180, 180 - p, r + 180], ".2f"),
        "non-commutative": listed((qa * pa - pa * qa).array, "g"),
        "slerp-speed": format(np.radians(120) / 10, ".4f"),  # slerp's constant step
        "composition-order": str(R_xz.tolist()),
        "lerp-leaves-so3": f"det_M = {np.linalg.det(M):.2f}",
    }


def test_the_allowed_lines_are_solution_lines():
    """Each allowed line is still in a solution (else the allowance hides nothing and should go)."""
    assert set(ALLOWED) <= set(solution_lines())
    assert not _PLUMBING.match('return "rotation" if np.linalg.det(A) > 0 else "reflection"')
    assert _PLUMBING.match("q1, q2 = np.asarray(q1, dtype=float), np.asarray(q2, dtype=float)")


def test_the_search_finds_what_it_looks_for():
    """The patterns match the answers they guard (else the searches above could not fail)."""
    typed = _typed_answers()
    assert set(typed) == set(VALUE_ANSWERS)
    for exercise, pattern in VALUE_ANSWERS.items():
        assert re.search(pattern, typed[exercise]), (exercise, typed[exercise])
