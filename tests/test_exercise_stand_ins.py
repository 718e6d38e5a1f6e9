"""The library does not answer the "implement" exercises (issue 9).

Every function exercise asks the learner to write the function. rotlab's (or
scipy's) own function standing in for it is refused kindly, in every form a
learner might try: the function itself, a partial, a bound method, a lambda or
def that only calls it (by module attribute, by a name imported at the top or
inside the function, through a helper of the learner's, through a closure or
default argument). The helpers an exercise allows (rotlab.rx inside
axis-rotation, rotlab.slerp inside keyframes, ...) still pass.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

import rotlab
from rotlab import Quaternion
from rotlab import exercises as ex
from rotlab.exercises import check
from rotlab.exercises.engine import library_functions
from rotlab.exercises.stand_ins import library_stand_ins

from test_exercises import GOOD


@pytest.fixture(autouse=True)
def _lenient(monkeypatch):
    monkeypatch.delenv(ex.STRICT_ENV, raising=False)


def _def_calling(f):
    def answer(*args):
        return f(*args)

    return answer


def _helper_rx(a):          # a learner's helper that hands the work on
    return rotlab.rx(a)


def _via_helper(a):
    return _helper_rx(a)


def _import_inside(a):
    from rotlab import rx

    return rx(a)


def _import_module_inside(a):
    import rotlab.basic as basic

    return basic.rx(a)


def _default_argument(a, f=rotlab.rx):
    return f(a)


def _comprehension(a):
    return [rotlab.rx(x) for x in (a,)][0]


def _scipy_slerp(q1, q2, t):
    r = Rotation.from_quat(np.array([q1, q2])[:, [1, 2, 3, 0]])
    q = Slerp([0, 1], r)([t]).as_quat()[0]
    return np.r_[q[3], q[:3]]


#: The library functions that answer each "implement" exercise, from its record (``library=`` beside
#: its checker): (exercise id, the library function, None, the name the message must give).
DIRECT = [(e.id, f, None, f"rotlab.{name}")
          for e in ex.EXERCISES.values() if e.kind == "function"
          for name, f in zip(e.library, library_functions(e.id))]
# Other forms a learner might try, the library behind an alias, a helper, another function, scipy:
# (exercise id, None, a stand-in answer, the name the message must give).
FORMS = [
    ("rx", None, lambda a: rotlab.axis_angle_to_matrix([1, 0, 0], a), "rotlab.axis_angle_to_matrix"),
    ("rx", None, lambda a: rotlab.euler_to_matrix([a, 0, 0], "xyz"), "rotlab.euler_to_matrix"),
    ("rx", None, lambda a: Rotation.from_rotvec([a, 0, 0]).as_matrix(), "scipy.spatial.transform.Rotation"),
    ("rx", None, _via_helper, "rotlab.rx"),
    ("rx", None, _import_inside, "rotlab.rx"),
    ("rx", None, _import_module_inside, "rotlab.rx"),
    ("rx", None, _default_argument, "rotlab.rx"),
    ("rx", None, _comprehension, "rotlab.rx"),
    ("rx", None, np.vectorize(rotlab.rx), "rotlab.rx"),
    ("camera-angles", None, lambda R: rotlab.matrix_to_euler(R, "yxz"), "rotlab.matrix_to_euler"),
    ("camera-angles", None, lambda R: Quaternion.from_matrix(R).to_euler("yxz"), "rotlab.Quaternion.from_matrix"),
    ("axis-rotation", None, lambda r, a: Quaternion.from_axis_angle(r, a).to_matrix(), "rotlab.Quaternion"),
    ("axis-angle", None, lambda R: Quaternion.from_matrix(R).to_axis_angle(), "rotlab.Quaternion"),
    ("axis-angle", None, lambda R: (Rotation.from_matrix(R).as_rotvec(), 1.0), "scipy.spatial.transform.Rotation"),
    ("hamilton-product", None, lambda q, p: Quaternion(q) * Quaternion(p), "rotlab.Quaternion"),
    ("hamilton-product", None, lambda q, p: (Quaternion(q) * Quaternion(p)).array, "rotlab.Quaternion"),
    ("quaternion-inverse", None, lambda q: Quaternion(q).inv(), "rotlab.Quaternion.inv"),
    ("rotate-vector", None, lambda q, v: Quaternion(q).rotate(v), "rotlab.Quaternion.rotate"),
    ("rotate-vector", None, lambda q, v: Quaternion(q).to_matrix() @ v, "rotlab.Quaternion.to_matrix"),
    ("rotate-vector", None, lambda q, v: Rotation.from_quat(np.r_[q[1:], q[0]]).apply(v), "scipy.spatial.transform.Rotation"),
    ("two-vectors", None, lambda s, t: Quaternion.from_two_vectors(s, t).array, "rotlab.Quaternion.from_two_vectors"),
    ("slerp", None, lambda a, b, t: rotlab.slerp(a, b, t).array, "rotlab.slerp"),
    ("slerp", None, lambda a, b, t: rotlab.QuaternionSpline([0, 1], [a, b])(t), "rotlab.QuaternionSpline"),
    ("slerp", None, _scipy_slerp, "scipy.spatial.transform"),
    ("keyframes", None, lambda times, keys, t: rotlab.QuaternionSpline(times, keys)(t), "rotlab.QuaternionSpline"),
]
STAND_INS = DIRECT + FORMS


def _forms(library, answer):
    """The library function itself, a partial of it, a lambda and a def that call it; or the given answer."""
    if library is None:
        return [answer]
    return [library, functools.partial(library), lambda *a: library(*a), _def_calling(library)]


@pytest.mark.parametrize("exercise_id, library, answer, name", STAND_INS)
def test_library_stand_ins_are_refused_kindly(exercise_id, library, answer, name):
    for form in _forms(library, answer):
        fb = check(exercise_id, form)
        assert not fb.passed and fb.status == "invalid", (form, repr(fb))
        assert name in fb.message, repr(fb)
        assert "own" in fb.message and "write it yourself" in fb.message, repr(fb)
        assert "does not count" in fb.message


def test_every_implement_exercise_is_guarded_and_covered():
    functions = {e.id for e in ex.EXERCISES.values() if e.kind == "function"}
    assert all(ex.EXERCISES[i].allow is not None for i in functions)
    unnamed = sorted(i for i in functions if not ex.EXERCISES[i].library)
    assert not unnamed, f"give {unnamed} library=(...) in their records: the functions that would answer them"
    assert {s[0] for s in DIRECT} == functions
    values = {e.id for e in ex.EXERCISES.values() if e.kind == "value"}
    assert all(ex.EXERCISES[i].allow is None for i in values)  # computing a value with rotlab is fine


def test_the_direct_form_says_that_is_rotlab_s_own():
    fb = check("rx", rotlab.rx)
    assert fb.message.startswith("That is rotlab's own rx (rotlab.rx), not your code: the exercise is to write it yourself")
    fb = check("slerp", lambda a, b, t: rotlab.slerp(a, b, t))
    assert fb.message.startswith("Your function hands the work to rotlab.slerp, rotlab's own version")
    fb = check("rotate-vector", lambda q, v: Quaternion(q).rotate(v))
    assert "but not rotlab.Quaternion.rotate" in fb.message  # what is allowed, and what not


def test_strict_mode_refuses_stand_ins(monkeypatch):
    monkeypatch.setenv(ex.STRICT_ENV, "1")
    with pytest.raises(ex.ExerciseCheckFailed, match="rotlab's own slerp"):
        check("slerp", rotlab.slerp)


@pytest.mark.parametrize("exercise_id, answer", [
    ("axis-rotation", lambda r, a: rotlab.complete_basis(r).T @ rotlab.rx(a) @ rotlab.complete_basis(r)),
    ("keyframes", lambda times, keys, t: rotlab.slerp(keys[0], keys[1], 0).array),  # wrong, but no stand-in
    ("slerp", lambda a, b, t: (Quaternion(a) * (Quaternion(a).conj() * Quaternion(b)) ** t).array),
    ("two-vectors", lambda s, t: np.r_[0.0, rotlab.complete_basis(s)[1]]),
    ("rotate-vector", lambda q, v: (Quaternion(q) * Quaternion(0, *v) * Quaternion(q).conj()).vector),
])
def test_allowed_helpers_are_not_stand_ins(exercise_id, answer):
    fb = check(exercise_id, answer)
    assert "own" not in fb.message or fb.passed, repr(fb)
    assert not library_stand_ins(answer, ex.EXERCISES[exercise_id].allow, ex.EXERCISES[exercise_id].deny)


@pytest.mark.parametrize("exercise_id, answer, options", [g for g in GOOD if ex.EXERCISES[g[0]].kind == "function"])
def test_no_good_answer_is_taken_for_a_stand_in(exercise_id, answer, options):
    e = ex.EXERCISES[exercise_id]
    assert library_stand_ins(answer, e.allow, e.deny) == []


def test_library_stand_ins_reads_without_calling():
    calls = []

    def answer(a):
        calls.append(a)
        return rotlab.rx(a)

    assert library_stand_ins(answer) == ["rotlab.rx"] and calls == []
    assert library_stand_ins(np.cos) == [] and library_stand_ins(3) == [] and library_stand_ins(None) == []
    assert library_stand_ins(lambda: ex.keyframe_keys()) == []          # the exercises' own helpers are no library
    assert library_stand_ins(lambda: rotlab.GimbalLockWarning) == []    # an exception class computes nothing
    closure = (lambda f: (lambda a: f(a)))(rotlab.ry)
    assert library_stand_ins(closure) == ["rotlab.ry"]
    assert library_stand_ins(closure, allow=("ry",)) == []
    recursive = []

    def loop(a):  # a learner's recursive function terminates the reading
        return loop(a - 1) if a > 0 and recursive else rotlab.rz(a)

    assert library_stand_ins(loop) == ["rotlab.rz"]


def test_an_answer_that_cannot_be_read_goes_to_the_checker():
    class Odd:
        @property
        def __dict__(self):
            raise RuntimeError("no dict")

        def __call__(self, a):
            c, s = np.cos(a), np.sin(a)
            return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])

    with pytest.raises(RuntimeError):
        library_stand_ins(Odd())
    assert check("rx", Odd()).passed  # reading failed quietly; the checker judged the answer


def test_the_message_lists_the_methods_that_do_the_work():
    # (review2) was "hands the work to rotlab.Quaternion, rotlab.Quaternion.array, rotlab.Quaternion.from_matrix"
    fb = check("camera-angles", lambda R: rotlab.Quaternion.from_matrix(R).to_euler("yxz"))
    assert fb.status == "invalid", fb.message
    assert fb.message.startswith("Your function hands the work to rotlab.Quaternion.from_matrix, "
                                 "rotlab.Quaternion.to_euler, rotlab's own versions"), fb.message
    fb = check("hamilton-product", lambda q, p: (rotlab.Quaternion(q) * rotlab.Quaternion(p)).array)
    assert "rotlab.Quaternion.array" not in fb.message and "hands the work to rotlab.Quaternion," in fb.message, fb.message
