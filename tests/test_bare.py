"""The bare package of the second run (rotlab.grading.bare): no body for what an exercise asks for, the rest whole.

The autograde with it is tests/test_second_run.py; these are the package alone, in a plain Python process.
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from rotlab.exercises import engine
from rotlab.grading import bare

FUNCTION_EXERCISES = sorted(e.id for e in engine.EXERCISES.values() if e.allow is not None)


def _run(folder, code):
    done = subprocess.run([sys.executable, "-I", "-B", "-c", f"import sys; sys.path.insert(0, {str(folder)!r})\n" + code],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


def test_the_bare_package_has_no_body_for_what_each_exercise_asks_for():
    """Per exercise rule: the library functions it asks for (its record's ``library``) and every denied one have no
    body; what it allows keeps its body."""
    for ex in engine.EXERCISES.values():
        if ex.allow is None:
            continue
        keep = bare.kept(ex.allow, ex.deny or ())
        quals = {q for _, q in keep}
        for name in ex.library:
            assert name not in quals, (ex.id, name)
        for name in ex.deny or ():
            assert name not in quals, (ex.id, name)
        for name in ex.allow:
            if "*" not in name and name != "Quaternion":
                assert name in quals, (ex.id, name)


def test_a_bare_package_imports_and_its_absent_functions_say_so(tmp_path):
    ex = engine.EXERCISES["quaternion-inverse"]
    bare.build(tmp_path, ex.allow, ex.deny, keyframe_keys=[[1.0, 0.0, 0.0, 0.0]])
    code = ("import numpy as np, rotlab\nq = rotlab.Quaternion(1.0, 2.0, 0.0, 1.0)\nprint((q * q.conj()).array.tolist())\n"
            "try:\n    q.inv()\nexcept Exception as e:\n    print(type(e).__module__, type(e).__name__, e)\n"
            "from rotlab.exercises import check, keyframe_keys\nprint(check('x').passed, keyframe_keys().shape)")
    lines = _run(tmp_path, code)
    assert lines[0] == "[6.0, 0.0, 0.0, 0.0]"
    assert lines[1].startswith("rotlab._absent LibraryAbsent rotlab.Quaternion.inv is not here"), lines
    assert lines[2] == "False (1, 4)"
    # of the grader, only its kernel half (the agent and the codec); of the exercises, no checker
    assert sorted(os.listdir(tmp_path / "rotlab" / "grading")) == ["__init__.py", "agent.py", "plain.py"]
    assert sorted(os.listdir(tmp_path / "rotlab" / "exercises")) == ["__init__.py"]
    assert "Quaternion.inv" not in {q for _, q in bare.kept(ex.allow, ex.deny)}


#: Other ways to the same result as what the exercise asks for, through the library: each must be absent too.
ROUTES = {
    "rz": ["rotlab.rz(0.3)", "rotlab.axis_angle_to_matrix([0, 0, 1], 0.3)", "rotlab.euler_to_matrix([0.3, 0, 0], 'zyx')",
           "rotlab.Quaternion.from_axis_angle([0, 0, 1], 0.3).to_matrix()", "rotlab.basic.axis_rotation(2, 0.3)",
           "rotlab.camera_matrix(0, 0, 0.3)"],
    "camera-angles": ["rotlab.camera_angles(np.eye(3))", "rotlab.matrix_to_euler(np.eye(3), 'yxz')",
                      "rotlab.Quaternion.from_matrix(np.eye(3)).to_euler('yxz')"],
    "hamilton-product": ["rotlab.Quaternion(1, 0, 0, 0) * rotlab.Quaternion(0, 1, 0, 0)",
                         "rotlab._quaternion_kernels.quaternion_multiply(np.eye(4)[0], np.eye(4)[1])"],
    "quaternion-inverse": ["rotlab.Quaternion(1, 2, 0, 1).inv()", "rotlab.Quaternion(1, 0, 0, 0) / rotlab.Quaternion(1, 2, 0, 1)",
                           "rotlab.Quaternion(1, 2, 0, 1) ** -1",
                           "rotlab._quaternion_kernels.quaternion_inverse(np.array([1.0, 2, 0, 1]), np.array(6.0))"],
    "two-vectors": ["rotlab.Quaternion.from_two_vectors([1, 0, 0], [0, 1, 0])"],
    "slerp": ["rotlab.slerp(rotlab.Quaternion(1, 0, 0, 0), rotlab.Quaternion(0, 1, 0, 0), 0.5)",
              "rotlab.interpolation._slerp_single(np.eye(4)[0], np.eye(4)[1], 0.5, True)"],
}


@pytest.mark.parametrize("exercise", sorted(ROUTES))
def test_every_route_to_what_the_exercise_asks_for_is_absent(tmp_path, exercise):
    ex = engine.EXERCISES[exercise]
    bare.build(tmp_path, ex.allow, ex.deny, keyframe_keys=[[1.0, 0.0, 0.0, 0.0]])
    code = "import numpy as np, rotlab, rotlab.basic, rotlab._quaternion_kernels, rotlab.interpolation\n"
    for route in ROUTES[exercise]:
        code += (f"try:\n    {route}\n    print('ran')\nexcept Exception as e:\n"
                 "    print(type(e).__name__ if type(e).__name__ == 'LibraryAbsent' else repr(e))\n")
    out = _run(tmp_path, code)
    assert out == ["LibraryAbsent"] * len(ROUTES[exercise]), list(zip(ROUTES[exercise], out))
