"""rotlab.widgets, headless: move every control of every explorer and check what it drives.

No frontend is needed: setting a control's ``.value`` runs the explorer's observer at once,
which recomputes, rewrites the text displays and sends the new view: the poses of the
3D scene (``renderer="three"``, the default) or new PNG bytes in an ``ipywidgets.Image``
(``renderer="matplotlib"``). The scene itself (poses sent, grabbing) is tested in
``tests/test_scene.py``.
"""

import io
import json
import re
import subprocess
import sys
import warnings

import matplotlib

matplotlib.use("Agg")

import ipywidgets as W  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PIL import Image  # noqa: E402

import rotlab  # noqa: E402
from rotlab import plot, scene, widgets  # noqa: E402
from rotlab.widgets.controls import Player  # noqa: E402

EXPLORERS = sorted(n for n in widgets.__all__ if n.endswith("_explorer"))


def picture(w):
    """What the explorer last sent to the browser: scene poses and panels, or the PNG."""
    if w.scene is not None:
        return json.dumps([w.scene.state, w.scene.panels], sort_keys=True)
    return w.image.value


def descendants(widget):
    yield widget
    for child in getattr(widget, "children", ()):
        yield from descendants(child)


class Probe:
    """Remember image bytes and redraw count, to check that a move redrew exactly once."""

    def __init__(self, w):
        self.w = w
        self.png = picture(w)
        self.count = w.redraw_count

    def redrew(self, times=1):
        w = self.w
        changed = picture(w) != self.png and w.redraw_count == self.count + times
        self.png, self.count = picture(w), w.redraw_count
        return changed


def shown(w, text):
    """Is ``text`` (e.g. a formatted matrix) in one of the explorer's HTML displays?"""
    return any(text in d.value for d in w.displays.values())


# --------------------------------------------------------------------------- every explorer
def test_the_seven_explorers_exist():
    assert set(EXPLORERS) >= {"basic_rotation_explorer", "euler_explorer", "camera_explorer",
                              "axis_angle_explorer", "quaternion_explorer", "slerp_explorer",
                              "interpolation_explorer"}


@pytest.mark.parametrize("name", EXPLORERS)
def test_explorer_is_a_widget_tree_with_scene_controls_and_displays(name):
    w = getattr(widgets, name)()
    assert isinstance(w, W.Widget) and isinstance(w, widgets.Explorer)
    tree = list(descendants(w))
    assert w.scene in tree and isinstance(w.scene, scene.Scene) and w.image is None
    assert w.scene.objects and w.scene.state                # drawn once at construction
    for control in w.controls.values():
        assert control in tree
    for display in w.displays.values():
        assert display in tree and isinstance(display, W.HTML)
    assert w.matrix_display is not None and w.matrix_display in tree
    assert w.redraw_count == 1


@pytest.mark.parametrize("name", EXPLORERS)
def test_matplotlib_renderer_is_a_png_of_the_figure(name):
    w = getattr(widgets, name)(renderer="matplotlib")
    tree = list(descendants(w))
    assert w.scene is None
    assert w.image in tree and isinstance(w.image, W.Image) and w.image.format == "png"
    img = Image.open(io.BytesIO(w.image.value))
    assert img.format == "PNG" and img.size == w.live.size
    assert w.redraw_count == 1
    assert w.image.width == str(img.size[0])


#: Words that promise the learner can turn an object with the mouse.
_GRAB_WORDS = re.compile(r"\bgrab|\bdrag (?:the |a )?(?:airplane|camera|object|faint keyframe)|\(or the airplane\)", re.I)


def _words(w) -> str:
    """Everything an explorer writes for the learner: its HTML and labels, the scene's hint line."""
    out = [getattr(d, "value", "") for d in descendants(w) if isinstance(d, (W.HTML, W.Label))]
    out += [getattr(d, "description", "") or "" for d in descendants(w)]
    if w.scene is not None:
        out.append(w.scene.hint)
    return " ".join(o for o in out if isinstance(o, str))


@pytest.mark.parametrize("name", EXPLORERS)
def test_only_the_live_scene_says_drag_the_airplane(name):
    """With renderer="matplotlib" (a PNG: dragging it does nothing) no title or hint says grab or drag the object."""
    still = getattr(widgets, name)(renderer="matplotlib")
    found = _GRAB_WORDS.findall(_words(still))
    assert not found, f"{name}(renderer='matplotlib') promises a grab it cannot do: {found}"
    live = getattr(widgets, name)()
    if live.grab_targets:  # the check can fail: the live scene does say it
        assert _GRAB_WORDS.search(_words(live)), f"{name}: the live scene never says what to drag"


@pytest.mark.parametrize("renderer", scene.RENDERERS)
@pytest.mark.parametrize("name", EXPLORERS)
def test_every_control_redraws_exactly_once(name, renderer):
    w = getattr(widgets, name)(renderer=renderer)
    probe = Probe(w)
    for key, control in w.controls.items():
        if isinstance(control, Player):
            new = control.value + 10
        elif isinstance(control, W.Checkbox):
            new = not control.value
        elif isinstance(control, (W.Dropdown, W.ToggleButtons)):
            values = [o[1] if isinstance(o, tuple) else o for o in control.options]
            new = values[(values.index(control.value) + 1) % len(values)]
        else:
            up = control.value + 7 * control.step
            new = up if up <= control.max else control.value - 7 * control.step
        control.value = new
        assert w.redraw_count == probe.count + 1, f"{name}: {key} did not redraw once"
        probe.count = w.redraw_count
        if (name, key) != ("quaternion_explorer", "negate"):   # -q: the same picture
            assert picture(w) != probe.png, f"{name}: {key} left the picture unchanged"
        probe.png = picture(w)


@pytest.mark.parametrize("name", EXPLORERS + ["keyframe_player"])
def test_explorer_text_repr_says_to_run_the_cell(name):
    fn = getattr(widgets, name)
    w = fn(np.eye(3), rotlab.rz(90, degrees=True)) if name == "keyframe_player" else fn()
    # the text/plain output of a notebook cell showing the explorer (nbval compares it, and
    # it is all JupyterLab shows of a saved notebook until the cell runs again)
    assert repr(w) == f"<{name}: run this cell to see it (widgets show only while the " \
                      "kernel runs)>"
    from IPython.core.formatters import DisplayFormatter

    data, _ = DisplayFormatter().format(w)
    assert data["text/plain"] == repr(w)          # not cut short by ipywidgets (110 chars)
    assert "application/vnd.jupyter.widget-view+json" in data
    data, _ = DisplayFormatter().format(w.scene)
    assert data["text/plain"].startswith("<rotlab Scene: run this cell")


@pytest.mark.parametrize("name", EXPLORERS)
def test_explorers_do_not_touch_pyplot(name):
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    getattr(widgets, name)()
    assert plt.get_fignums() == before


def test_hold_batches_changes_into_one_redraw():
    w = widgets.euler_explorer()
    probe = Probe(w)
    with w.hold():
        for k in ("alpha", "beta", "gamma"):
            w.controls[k].value = 45
        assert w.redraw_count == probe.count
    assert probe.redrew()
    assert np.allclose(w.R, rotlab.euler_to_matrix([45, 45, 45], "XYZ", degrees=True))


def test_import_rotlab_stays_light():
    code = ("import sys, rotlab; bad = [m for m in ('matplotlib', 'ipywidgets') "
            "if m in sys.modules]; print(bad); sys.exit(1 if bad else 0)")
    subprocess.run([sys.executable, "-c", code], check=True)


# --------------------------------------------------------------------------- formatting
def test_formatting_is_fixed_decimal():
    assert widgets.format_matrix(np.eye(3) * -1e-12) == "\n".join(["[ 0.000  0.000  0.000]"] * 3)
    assert widgets.format_matrix(rotlab.rx(30, degrees=True), 2).splitlines()[1] == \
        "[ 0.00  0.87 -0.50]"
    q = rotlab.Quaternion.from_axis_angle([0, 0, 1], 90, degrees=True)
    assert widgets.format_quaternion(q) == "(w, x, y, z) = ( 0.707,  0.000,  0.000,  0.707)"
    assert widgets.format_vector([1, -2, 3], 1) == "( 1.0, -2.0,  3.0)"


# --------------------------------------------------------------------------- basic rotations
@pytest.mark.parametrize("axis", "xyz")
def test_basic_rotation_axis_and_angle(axis):
    w = widgets.basic_rotation_explorer(axis="z", angle=10)
    probe = Probe(w)
    w.controls["axis"].value = axis
    if axis != "z":
        assert probe.redrew()
    fn = {"x": rotlab.rx, "y": rotlab.ry, "z": rotlab.rz}[axis]
    for angle in (-135, 0, 45, 180):
        w.controls["angle"].value = angle
        assert probe.redrew()
        R = fn(angle, degrees=True)
        assert np.allclose(w.R, R)
        assert widgets.format_matrix(R) in w.matrix_display.value
        assert f"{float(angle):.1f}°" in w.matrix_display.value
        assert np.allclose(w.handles["airplane"].R, R)
        assert np.allclose(w.handles["frame"].R, R)
        assert np.allclose(w.handles["axis"].axis, np.eye(3)["xyz".index(axis)])
        assert np.isclose(w.handles["axis"].angle, np.radians(angle))
    assert w.controls["angle"].style.handle_color == plot.AXIS_COLORS[axis]


# --------------------------------------------------------------------------- Euler
def test_euler_dropdown_has_all_24_sequences():
    w = widgets.euler_explorer()
    values = [v for _, v in w.controls["sequence"].options]
    assert len(values) == 24 == len(set(values))
    assert {v for v in values if v.isupper()} == {v.upper() for v in values if v.islower()}
    assert set(w.controls["convention"].options) == {"intrinsic", "extrinsic"}


@pytest.fixture(scope="module")
def shared_euler():
    return widgets.euler_explorer("XYZ", angles=(25, -35, 50))


@pytest.mark.parametrize("seq", widgets.SEQUENCES)
def test_euler_matrix_and_gimbal_follow_every_sequence(shared_euler, seq):
    w = shared_euler
    with w.hold():
        w.controls["sequence"].value = "YXY" if seq != "YXY" else "XYZ"
        for key, value in (("alpha", 25), ("beta", -35), ("gamma", 50)):
            w.controls[key].value = value
    probe = Probe(w)
    w.controls["sequence"].value = seq
    assert probe.redrew()
    assert w.controls["convention"].value == ("intrinsic" if seq.isupper() else "extrinsic")
    for key, value in (("alpha", -70), ("beta", 40), ("gamma", 110)):
        w.controls[key].value = value
        assert probe.redrew()
    angles = [-70, 40, 110]
    R = rotlab.euler_to_matrix(angles, seq, degrees=True)
    assert np.allclose(w.R, R)
    assert widgets.format_matrix(R) in w.matrix_display.value
    assert np.allclose(w.handles["gimbal"].frames[2], R)
    assert np.allclose(w.handles["airplane"].R, R)
    assert np.allclose(rotlab.euler_to_matrix(w.recovered, seq, degrees=True), R)
    assert widgets.format_vector(w.recovered, 1) in w.displays["recovered"].value
    assert w.controls["alpha"].description.startswith("α about " + seq[0])
    assert w.controls["gamma"].style.handle_color == plot.AXIS_COLORS[seq[2].lower()]


def test_euler_convention_toggle_switches_case_and_matrix():
    w = widgets.euler_explorer("ZYX", angles=(30, 20, 10))
    R_int = w.R
    probe = Probe(w)
    w.controls["convention"].value = "extrinsic"
    assert probe.redrew()                                   # one redraw, not two
    assert w.controls["sequence"].value == "zyx" and w.seq == "zyx"
    assert np.allclose(w.R, rotlab.euler_to_matrix([30, 20, 10], "zyx", degrees=True))
    assert not np.allclose(w.R, R_int)
    assert "Rx(γ) Ry(β) Rz(α)" in w.matrix_display.value  # extrinsic zyx: Rx(γ)Ry(β)Rz(α)
    w.controls["sequence"].value = "YXY"
    assert probe.redrew()
    assert w.controls["convention"].value == "intrinsic"


@pytest.mark.parametrize("seq,lock", [("XYZ", 90), ("XYZ", -90), ("zyx", 90), ("YXZ", -90),
                                      ("ZXZ", 0), ("zxz", 180), ("YZY", -180)])
def test_euler_gimbal_lock_indicator(seq, lock):
    w = widgets.euler_explorer(seq, angles=(30, 45, 20))
    assert not w.gimbal_lock and w.lock_state == "off"
    assert "no gimbal lock" in w.displays["lock"].value
    probe = Probe(w)
    w.controls["beta"].value = lock
    assert probe.redrew()
    assert w.gimbal_lock and w.lock_state == "on"
    assert "GIMBAL LOCK" in w.displays["lock"].value
    # the rings visibly align: outer and middle ring in one plane
    normals = w.handles["gimbal"].ring_normals()
    assert np.isclose(abs(normals[0] @ normals[1]), 1.0)
    # matrix_to_euler warned (caught), set the third angle to 0 and still rebuilds R
    assert w.recovered[2] == 0.0
    assert np.allclose(rotlab.euler_to_matrix(w.recovered, seq, degrees=True), w.R)
    assert "gimbal lock" in w.displays["recovered"].value
    w.controls["beta"].value = lock - 5 if lock > 0 else lock + 5
    assert w.lock_state == "near" and not w.gimbal_lock
    assert "close to gimbal lock" in w.displays["lock"].value
    w.controls["beta"].value = lock / 2 + 45 if seq[0].lower() == seq[2].lower() else lock / 2
    assert w.lock_state == "off"


def test_euler_explorer_emits_no_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        w = widgets.euler_explorer("XYZ")
        w.controls["beta"].value = 90


def test_explorers_reject_bad_initial_values():
    with pytest.raises(ValueError, match="seq"):
        widgets.euler_explorer("XYX_")
    with pytest.raises(ValueError, match="axis"):
        widgets.basic_rotation_explorer(axis="w")
    with pytest.raises(ValueError, match="preset"):
        widgets.interpolation_explorer("sideways")
    with pytest.raises(ValueError, match="seq"):
        widgets.interpolation_explorer(seq="xYz")


@pytest.mark.parametrize("name", EXPLORERS)
def test_angle_sliders_span_at_most_a_full_turn(name):
    # 1-degree steps by mouse need about 1 px per degree: a 360-degree range on the
    # controls' width (the browser test measures the drawn track); 720 would give 0.5 px
    w = getattr(widgets, name)()
    for key, c in w.controls.items():
        if isinstance(c, W.FloatSlider) and c.step == 1.0:
            assert c.max - c.min <= 360, f"{name}: slider {key!r} spans {c.min}..{c.max}"
            assert c.layout.width == f"{widgets.explorer._CONTROL_WIDTH}px", (name, key, c.layout.width)
            assert c.readout, f"{name}: slider {key!r} shows no editable value"


def test_initial_values_outside_the_sliders_are_refused_or_kept_in_direction():
    with pytest.raises(ValueError, match=r"angle φ \(°\): expected a value from 0 to 360, got -90"):
        widgets.quaternion_explorer(angle=-90)
    with pytest.raises(ValueError, match="from -180 to 180, got 200"):
        widgets.basic_rotation_explorer(angle=200)
    with pytest.raises(ValueError, match="axis: expected three components"):
        widgets.axis_angle_explorer(axis=(1, 0))
    w = widgets.axis_angle_explorer(axis=(0, 2, 4), angle=30)       # scaled, same direction
    assert [w.controls[c].value for c in "xyz"] == [0.0, 0.5, 1.0]
    assert np.allclose(w.R, rotlab.axis_angle_to_matrix([0, 2, 4], 30, degrees=True))


# --------------------------------------------------------------------------- camera
def test_camera_explorer_head_pitch_roll():
    w = widgets.camera_explorer(h=10, p=20, r=30)
    probe = Probe(w)
    for key, value in (("h", -60), ("p", 35), ("r", 120)):
        w.controls[key].value = value
        assert probe.redrew()
    R = rotlab.camera_matrix(-60, 35, 120, degrees=True)
    assert np.allclose(w.R, R)
    assert widgets.format_matrix(R) in w.matrix_display.value
    assert np.allclose(w.recovered, rotlab.camera_angles(R, degrees=True))
    assert np.allclose(w.recovered, [-60, 35, 120])
    assert np.allclose(w.handles["camera"].R, R)
    assert np.allclose(w.handles["view"].end, -1.25 * R[:, 2])     # looks along -z'
    assert not w.gimbal_lock
    w.controls["p"].value = 90
    assert w.gimbal_lock and "GIMBAL LOCK" in w.displays["lock"].value
    assert np.allclose(rotlab.camera_matrix(*w.recovered, degrees=True), w.R)


# --------------------------------------------------------------------------- axis-angle
def test_axis_angle_explorer_components_and_angle():
    w = widgets.axis_angle_explorer()
    assert np.allclose(w.R, rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True))
    probe = Probe(w)
    for key, value in (("x", 0.2), ("y", -0.5), ("z", 0.9), ("angle", 250)):
        w.controls[key].value = value
        assert probe.redrew()
    n = np.array([0.2, -0.5, 0.9])
    R = rotlab.axis_angle_to_matrix(n, 250, degrees=True)
    assert np.allclose(w.R, R)
    assert widgets.format_matrix(R) in w.matrix_display.value
    assert np.allclose(w.axis, n / np.linalg.norm(n))
    axis, angle = w.recovered
    assert np.isclose(np.degrees(angle), 110)                        # 250° = 110° about -n
    assert np.allclose(axis, -w.axis)
    assert widgets.format_vector(axis) in w.displays["recovered"].value
    assert np.allclose(w.handles["axis"].axis, w.axis)
    assert np.allclose(w.basis, rotlab.complete_basis(w.axis))


def test_axis_angle_explorer_basis_checkbox():
    w = widgets.axis_angle_explorer(show_basis=False)
    basis = w.handles["basis"]
    assert not basis.visible and w.scene.state[basis.ids[0]]["visible"] is False
    probe = Probe(w)
    w.controls["basis"].value = True
    assert probe.redrew()
    assert basis.visible and w.scene.state[basis.ids[0]]["visible"] is True
    assert np.allclose(basis.R, rotlab.complete_basis(w.axis).T)       # columns r, s, t
    m = w.handles["basis"].R
    assert np.allclose(np.reshape(w.scene.state[basis.ids[0]]["m"], (3, 3)), m, atol=1e-6)


def test_axis_angle_explorer_basis_checkbox_matplotlib():
    w = widgets.axis_angle_explorer(show_basis=False, renderer="matplotlib")
    basis = w.handles["basis"]
    assert not any(a.get_visible() for a in basis.artists)
    w.controls["basis"].value = True
    assert all(a.get_visible() for a in basis.artists)
    assert np.allclose(np.column_stack([a.end for a in basis.inner.arrows]) / basis.inner.length,
                       rotlab.complete_basis(w.axis).T)                 # r, s, t


def test_axis_angle_explorer_zero_axis_shows_a_message():
    w = widgets.axis_angle_explorer(axis=(0, 0, 1), angle=30)
    probe = Probe(w)
    w.controls["z"].value = 0.0
    assert "must not be zero" in w.message.value
    assert picture(w) == probe.png and w.redraw_count == probe.count
    w.controls["x"].value = 1.0
    assert probe.redrew() and w.message.value == ""
    assert np.allclose(w.R, rotlab.rx(30, degrees=True))


# --------------------------------------------------------------------------- quaternion
def test_quaternion_explorer_axis_angle_and_negation():
    w = widgets.quaternion_explorer()
    probe = Probe(w)
    for key, value in (("x", 1.0), ("y", 0.5), ("z", 0.0), ("angle", 120)):
        w.controls[key].value = value
        assert probe.redrew()
    q = rotlab.Quaternion.from_axis_angle([1, 0.5, 0], 120, degrees=True)
    assert np.allclose(w.q.array, q.array)
    assert widgets.format_quaternion(q) in w.quaternion_display.value
    assert widgets.format_matrix(q.to_matrix()) in w.matrix_display.value
    assert np.allclose(w.v_rotated, q.rotate(w.v))
    assert widgets.format_vector(q.rotate(w.v)) in w.displays["vector"].value
    assert np.allclose(w.handles["v_rotated"].end, q.rotate(w.v))
    R, png = w.R, picture(w)
    w.controls["negate"].value = True
    assert w.redraw_count == probe.count + 1
    assert np.allclose(w.q.array, -q.array)
    assert widgets.format_quaternion(-q) in w.quaternion_display.value
    assert np.allclose(w.R, R)                                   # -q: the same rotation
    assert picture(w) == png                                     # ...and the same picture


def test_quaternion_explorer_full_turn_is_minus_one():
    w = widgets.quaternion_explorer(axis=(0, 1, 0), angle=0)
    w.controls["angle"].value = 360
    assert np.allclose(w.q.array, [-1, 0, 0, 0])
    assert np.allclose(w.R, np.eye(3))
    assert "(w, x, y, z) = (-1.000,  0.000,  0.000,  0.000)" in w.quaternion_display.value


# --------------------------------------------------------------------------- slerp
def test_slerp_explorer_t_slider_and_play_are_linked():
    w = widgets.slerp_explorer(t=0.0)
    t, play = w.controls["t"], w.controls["play"]
    assert isinstance(play, Player)
    probe = Probe(w)
    play.value = 30
    assert t.value == pytest.approx(0.3)
    assert probe.redrew()                                         # once, not twice
    t.value = 0.75
    assert play.value == 75
    assert probe.redrew()
    assert w.q.same_rotation(rotlab.slerp(w.q1, w.q2, 0.75))
    assert widgets.format_quaternion(w.q) in w.quaternion_display.value
    assert widgets.format_matrix(w.q.to_matrix()) in w.matrix_display.value
    for i, dot in enumerate(w.handles["dots"]):
        assert np.allclose(dot.points[-1], w.R[:, i])             # tips on the sphere


def test_slerp_explorer_endpoints_and_shortest_switch():
    w = widgets.slerp_explorer(t=0.0)
    assert w.q1.dot(w.q2) < 0                                     # so "shortest" matters
    assert w.q.same_rotation(w.q1)
    w.controls["t"].value = 1.0
    assert w.q.same_rotation(w.q2)
    w.controls["t"].value = 0.5
    short = w.q
    assert "110.0°" in w.displays["angle"].value
    probe = Probe(w)
    w.controls["shortest"].value = False
    assert probe.redrew()
    assert not w.q.same_rotation(short)
    assert w.q.same_rotation(rotlab.slerp(w.q1, w.q2, 0.5, shortest=False))
    assert "250.0°" in w.displays["angle"].value
    # the path of x' runs along a circle about the rotation axis: all points equally far
    path = w.handles["paths"][0].points
    assert np.allclose(np.linalg.norm(path, axis=1), 1.0)


def test_slerp_explorer_accepts_keyframes():
    q1 = rotlab.Quaternion.identity()
    q2 = rotlab.Quaternion.from_axis_angle([0, 0, 1], 90, degrees=True)
    w = widgets.slerp_explorer(q1, q2, t=0.5)
    assert w.q.same_rotation(rotlab.Quaternion.from_axis_angle([0, 0, 1], 45, degrees=True))
    with pytest.raises(ValueError, match="q1"):
        widgets.slerp_explorer(np.zeros(3), q2)


# --------------------------------------------------------------------------- comparison
def test_interpolation_explorer_methods_side_by_side():
    w = widgets.interpolation_explorer(preset="large turn", t=0.0)
    assert len(w.stage.panels) == 3
    probe = Probe(w)
    w.controls["t"].value = 0.4
    assert probe.redrew() and w.controls["play"].value == 40
    R1, R2 = w.R1, w.R2
    q1, q2 = rotlab.Quaternion.from_matrix(R1), rotlab.Quaternion.from_matrix(R2)
    expected = {"slerp": rotlab.slerp(q1, q2, 0.4).to_matrix(),
                "matrix lerp": rotlab.matrix_lerp(R1, R2, 0.4),
                "euler lerp": rotlab.euler_lerp(rotlab.matrix_to_euler(R1, "XYZ"),
                                                rotlab.matrix_to_euler(R2, "XYZ"), 0.4, "XYZ")}
    for m, M in expected.items():
        assert np.allclose(w.matrices[m], M)
        assert widgets.format_matrix(M) in w.displays[m].value
        assert np.allclose(w.handles[m].R, M)
        assert f"det = {widgets.format_number(np.linalg.det(M))}" in w.displays[m].value
    assert rotlab.is_rotation(w.matrices["slerp"]) and rotlab.is_rotation(w.matrices["euler lerp"])
    assert not rotlab.is_rotation(w.matrices["matrix lerp"])
    assert np.linalg.det(w.matrices["matrix lerp"]) < 0.9              # it shrinks
    assert w.matrix_display is w.displays["slerp"]


def test_interpolation_explorer_preset_and_sequence():
    w = widgets.interpolation_explorer(t=0.5)
    probe = Probe(w)
    w.controls["preset"].value = "half turn about z"
    assert probe.redrew()
    assert np.allclose(w.R2, rotlab.rz(180, degrees=True))
    assert np.allclose(w.matrices["matrix lerp"], np.diag([0.0, 0.0, 1.0]))    # collapsed
    w.controls["seq"].value = "zyx"
    assert probe.redrew()
    a1 = rotlab.matrix_to_euler(w.R1, "zyx")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        a2 = rotlab.matrix_to_euler(w.R2, "zyx")
    assert np.allclose(w.matrices["euler lerp"], rotlab.euler_lerp(a1, a2, 0.5, "zyx"))
    assert "Euler lerp (zyx)" in w.displays["euler lerp"].value
    # the nose path of the matrix lerp is a straight chord through the sphere
    path = w.handles["matrix lerp path"].points
    assert np.linalg.norm(path, axis=1).min() < 0.05
