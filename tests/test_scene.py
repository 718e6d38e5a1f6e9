"""rotlab.scene, headless: what each explorer sends to the 3D scene, and what a drag does.

No browser: the poses the kernel sends are the ``state`` trait of the :class:`Scene`
(object id -> pose), so a test reads them back and compares with rotlab. A drag on the
object in the browser sets the ``grab`` trait; setting it here does the same.
The browser side (WebGL, frames, pixels, mouse) is tested in
``tests/browser/test_scenes_in_browser.py``.
"""

import json
import re
import warnings

import matplotlib

matplotlib.use("Agg")

import ipywidgets as W  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import rotlab  # noqa: E402
from rotlab import plot, scene, shapes, style, widgets  # noqa: E402

EXPLORERS = sorted(n for n in widgets.__all__ if n.endswith("_explorer"))
GRABBABLE = ["basic_rotation_explorer", "euler_explorer", "camera_explorer",
             "axis_angle_explorer", "quaternion_explorer", "rotation_or_reflection_explorer",
             "slerp_explorer", "interpolation_explorer"]


def sent(w, handle):
    """The pose last sent for ``handle`` (its first object)."""
    return w.scene.state[handle.ids[0]]


def sent_matrix(w, handle):
    return np.reshape(sent(w, handle)["m"], (3, 3))


def make(name, **kwargs):
    fn = getattr(widgets, name)
    if name == "keyframe_player":
        return fn(np.eye(3), rotlab.rz(150, degrees=True) @ rotlab.rx(30, degrees=True),
                  **kwargs)
    return fn(**kwargs)


# --------------------------------------------------------------------------- the widget
def test_scene_is_an_anywidget_with_the_bundle_inside_the_package():
    import anywidget

    assert issubclass(scene.Scene, anywidget.AnyWidget)
    assert scene.BUNDLE.is_file() and scene.BUNDLE.parent.name == "static"
    assert scene.BUNDLE.parent.parent == __import__("pathlib").Path(rotlab.__file__).parent
    s = scene.Scene()
    assert len(s._esm) > 100_000               # three.js is in it, not loaded from elsewhere


def test_bundle_loads_nothing_from_the_network():
    js = scene.BUNDLE.read_text(encoding="utf-8")
    # no import of another module, no fetch, no web fonts: everything is in the bundle
    assert not [m for m in ("import(", "fetch(", "@import", "fonts.googleapis", "unpkg.com",
                            "cdn.jsdelivr", "esm.sh", "XMLHttpRequest") if m in js]
    # one self-contained ES module: no static import statements left by the bundler
    assert not re.search(r"(^|[;}])\s*import\s*[{*\w]", js)
    assert "export" in js


class _Messages:
    """Every comm message the scenes send (``Scene._send``), while in the ``with``."""

    def __init__(self, monkeypatch):
        self.sent = []
        send = scene.Scene._send

        def spy(widget, msg, buffers=None):
            self.sent.append(msg)
            return send(widget, msg, buffers)
        monkeypatch.setattr(scene.Scene, "_send", spy)

    def with_key(self, key):
        return [m for m in self.sent if key in m.get("state", {})]


def test_objects_added_go_out_once_in_flush(monkeypatch):
    msgs = _Messages(monkeypatch)
    s = scene.Scene()
    msgs.sent.clear()                           # what the widget sends when it is made
    sets = []
    s.observe(lambda c: sets.append(len(c["new"])), names="objects")
    ids = [s.add("points", i % 2, color="#000000", size=0.05) for i in range(200)]
    for i, oid in enumerate(ids):
        s.pose(oid, pts=[[0.0, 0.0, i / 200]])
    assert msgs.sent == [] and s.objects == [] and sets == []    # nothing sent yet
    s.flush()
    assert sets == [200]                                       # one trait set, one message
    assert len(msgs.sent) == 1
    state = msgs.sent[0]["state"]
    assert set(state) == {"objects", "state"}                  # objects and poses together
    assert [o["id"] for o in state["objects"]] == ids == [o["id"] for o in s.objects]
    assert s.state[ids[-1]]["pts"] == [[0.0, 0.0, 199 / 200]]
    # later adds join the list at the next flush; a flush with nothing new sends nothing
    late = s.add("text", text="late")
    s.flush()
    s.flush()
    assert sets == [200, 201] and len(msgs.with_key("objects")) == 2
    assert s.objects[-1]["id"] == late and len(msgs.sent) == 2


@pytest.mark.parametrize("name", ["slerp_explorer", "interpolation_explorer"])
def test_building_an_explorer_sends_its_objects_once(monkeypatch, name):
    msgs = _Messages(monkeypatch)
    w = make(name)
    sent = msgs.with_key("objects")
    assert len(sent) == 1 and len(sent[0]["state"]["objects"]) == len(w.scene.objects) > 10
    assert not [m for m in msgs.sent if "state" in m["state"] and m is not sent[0]]


def test_matplotlib_stage_panels_are_the_figure_axes():
    st = scene.stage("matplotlib", 3, titles=["a", "b", "c"])
    assert [p.ax for p in st.panels] == st.figure.axes and len(st.panels) == 3
    assert st.image is st.widget and (int(st.image.width), int(st.image.height)) == st.live.size
    assert [p.ax.get_title() for p in st.panels] == ["a", "b", "c"]


@pytest.mark.parametrize("renderer", [scene.ThreePanel, scene.MatplotlibPanel])
def test_both_renderers_take_the_same_description(renderer):
    """Every method of the description (scene.Panel) exists in each renderer's panel, with the
    same signature: an explorer's code runs unchanged on either."""
    import inspect

    assert issubclass(renderer, scene.Panel)
    assert ({"body", "airplane", "frame", "axis_angle", "gimbal", "legend"}
            <= set(scene.PANEL_METHODS))
    for name in scene.PANEL_METHODS:
        mine, described = getattr(renderer, name), getattr(scene.Panel, name)
        assert inspect.signature(mine) == inspect.signature(described), (renderer, name)
        if mine is described:           # taken from the description (airplane, camera)
            continue
        assert "NotImplementedError" not in inspect.getsource(mine), (renderer, name)


@pytest.mark.parametrize("renderer", scene.RENDERERS)
def test_a_label_moved_with_a_direction_keeps_the_description(renderer):
    st = scene.stage(renderer)
    label = st.panels[0].text((0, 0, -1.3), "view", color=style.VIEW_COLOR)
    d = np.array([0.0, 0.0, -1.0])
    label.update(1.38 * d, away=d)            # what the camera explorer does
    st.render()
    if renderer == "three":                  # the scene's label is centred on its point
        assert st.scene.state[label.ids[0]]["p"] == [0.0, 0.0, -1.38]
    else:                                    # below the origin on the screen: hangs down
        assert label.inner.get_verticalalignment() == "top"
        assert [float(c) for c in label.inner.get_position_3d()] == [0.0, 0.0, -1.38]


def test_synced_state_is_small_and_objects_are_sent_once():
    w = widgets.euler_explorer()
    objects = w.scene.objects
    sends = []
    w.scene.observe(lambda c: sends.append(c["name"]), names=["objects", "state"])
    for a in range(10, 60, 5):
        w.controls["beta"].value = a
    assert sends == ["state"] * 10                 # poses only, one message per step
    assert w.scene.objects is objects
    assert len(json.dumps(w.scene.state)) < 4000   # a few matrices, not meshes


def test_scene_rejects_a_bad_up_axis_and_renderer():
    with pytest.raises(Exception, match="up"):
        scene.Scene(up="x")
    with pytest.raises(ValueError, match="renderer"):
        widgets.euler_explorer(renderer="vtk")
    with pytest.raises(ValueError, match="up"):
        widgets.camera_explorer(up="x")


def test_camera_explorer_can_show_y_up():
    assert widgets.camera_explorer().scene.up == "z"          # the course's convention
    assert widgets.camera_explorer(up="y").scene.up == "y"


def test_body_mesh_is_few_triangles():
    for faces, colors in (plot.airplane_model(), plot.camera_model(),
                          widgets.marked_airplane_model()):
        verts, cols = scene.body_mesh(faces, colors)
        assert len(verts) == 9 * len(cols) and len(cols) < 100


# --------------------------------------------------------------------------- every explorer
@pytest.mark.parametrize("name", EXPLORERS + ["keyframe_player"])
def test_every_explorer_builds_its_scene(name):
    w = make(name)
    assert isinstance(w.scene, scene.Scene) and w.scene in w.children
    kinds = {o["kind"] for o in w.scene.objects}
    assert kinds & {"body"}, f"{name}: no airplane or camera in the scene"
    ids = {o["id"] for o in w.scene.objects}
    assert set(w.scene.state) <= ids
    assert len(w.scene.panels) == len(w.stage.panels)
    # a few thousand triangles at most (SwiftShader in the browser tests)
    tris = sum(len(o["colors"]) for o in w.scene.objects if o["kind"] == "body")
    assert tris < 1000


@pytest.mark.parametrize("name", EXPLORERS + ["keyframe_player"])
def test_both_renderers_draw_the_same_description(name):
    a, b = make(name), make(name, renderer="matplotlib")
    assert a.handles.keys() == b.handles.keys()
    for key, h in a.handles.items():
        hs = h if isinstance(h, list) else [h]
        ms = b.handles[key] if isinstance(b.handles[key], list) else [b.handles[key]]
        for x, y in zip(hs, ms):
            for attr in ("R", "end", "points", "axis", "angle", "frames"):
                if hasattr(x, attr):
                    assert np.allclose(getattr(x, attr), getattr(y, attr)), (key, attr)


# --------------------------------------------------------------------------- controls -> poses
def test_basic_rotation_sends_the_exact_matrix():
    w = widgets.basic_rotation_explorer()
    for axis, fn in (("x", rotlab.rx), ("y", rotlab.ry), ("z", rotlab.rz)):
        w.controls["axis"].value = axis
        for angle in (-170, -30, 0, 75, 180):
            w.controls["angle"].value = angle
            R = fn(angle, degrees=True)
            assert np.allclose(sent_matrix(w, w.handles["airplane"]), R, atol=1e-6)
            assert np.allclose(sent_matrix(w, w.handles["frame"]), R, atol=1e-6)
            arc = w.handles["axis"]
            g = plot.axis_angle_geometry(np.eye(3)["xyz".index(axis)], angle, degrees=True,
                                         length=1.5, radius=0.55, height=0.7)
            assert np.allclose(w.scene.state[arc.ids[2]]["pts"], g["arc"], atol=1e-4)


def test_euler_sends_gimbal_rings_and_airplane():
    w = widgets.euler_explorer("ZYX")
    for seq in ("ZYX", "xyz", "ZXZ"):
        w.controls["sequence"].value = seq
        for key, value in (("alpha", 40), ("beta", -25), ("gamma", 130)):
            w.controls[key].value = value
        R = rotlab.euler_to_matrix([40, -25, 130], seq, degrees=True)
        assert np.allclose(sent_matrix(w, w.handles["airplane"]), R, atol=1e-6)
        rings = plot.gimbal_rings(np.radians([40, -25, 130]), seq)
        for oid, P, color in zip(w.handles["gimbal"].ids, rings["planes"], rings["colors"]):
            assert np.allclose(np.reshape(w.scene.state[oid]["m"], (3, 3)), P, atol=1e-6)
            assert w.scene.state[oid]["color"] == color
        legend = w.scene.panels[0]["legend"]
        assert [c for _, c in legend] == rings["colors"]


def test_camera_sends_the_camera_and_its_view_arrow():
    w = widgets.camera_explorer()
    for key, value in (("h", 70), ("p", -40), ("r", 15)):
        w.controls[key].value = value
    R = rotlab.camera_matrix(70, -40, 15, degrees=True)
    assert np.allclose(sent_matrix(w, w.handles["camera"]), R, atol=1e-6)
    assert np.allclose(sent(w, w.handles["view"])["b"], -1.25 * R[:, 2], atol=1e-4)
    cam = next(o for o in w.scene.objects if o["id"] == w.handles["camera"].ids[0])
    edges = np.reshape(cam["edges"], (-1, 3))
    assert edges[:, 2].max() < 0                   # the frustum lies along -z
    view = next(o for o in w.scene.objects if o["id"] == w.handles["view"].ids[0])
    assert view["color"] == style.VIEW_COLOR


def test_axis_angle_sends_rotation_and_basis():
    w = widgets.axis_angle_explorer()
    for key, value in (("x", 0.3), ("y", -0.6), ("z", 0.2), ("angle", 200)):
        w.controls[key].value = value
    n = np.array([0.3, -0.6, 0.2])
    R = rotlab.axis_angle_to_matrix(n, 200, degrees=True)
    assert np.allclose(sent_matrix(w, w.handles["airplane"]), R, atol=1e-6)
    assert np.allclose(sent_matrix(w, w.handles["basis"]),
                       rotlab.complete_basis(n / np.linalg.norm(n)).T, atol=1e-6)
    basis = next(o for o in w.scene.objects if o["id"] == w.handles["basis"].ids[0])
    assert basis["colors"] == [style.BASIS_COLORS[c] for c in "rst"]


def test_quaternion_sends_q_and_rotated_vector():
    w = widgets.quaternion_explorer()
    for key, value in (("x", 1.0), ("y", 1.0), ("z", 0.0), ("angle", 300)):
        w.controls[key].value = value
    q = rotlab.Quaternion.from_axis_angle([1, 1, 0], 300, degrees=True)
    assert np.allclose(sent_matrix(w, w.handles["airplane"]), q.to_matrix(), atol=1e-6)
    assert np.allclose(sent(w, w.handles["v_rotated"])["b"], q.rotate(w.v), atol=1e-4)


def test_slerp_and_interpolation_send_the_interpolated_poses():
    w = widgets.slerp_explorer()
    w.controls["t"].value = 0.6
    R = rotlab.slerp(w.q1, w.q2, 0.6).to_matrix()
    assert np.allclose(sent_matrix(w, w.handles["airplane"]), R, atol=1e-6)
    w = widgets.interpolation_explorer("large turn")
    w.controls["t"].value = 0.3
    for m, M in w.matrices.items():
        assert np.allclose(sent_matrix(w, w.handles[m]), M, atol=1e-6)
    assert np.allclose(sent_matrix(w, w.handles["matrix lerp"]),
                       rotlab.matrix_lerp(w.R1, w.R2, 0.3), atol=1e-6)


def test_interpolation_panels_follow_the_course_order_and_colours():
    w = widgets.interpolation_explorer()
    order = [p["title"].split(" ")[0].lower() for p in w.scene.panels]
    assert order == ["matrix", "slerp", "euler"]          # lerp, slerp, Euler: METHOD_ORDER
    keys = {"matrix": "lerp", "slerp": "slerp", "euler": "euler"}
    for p, o in zip(w.scene.panels, order):
        assert p["title_color"] == style.METHOD_COLORS[keys[o]]
    k = widgets.keyframe_player(np.eye(3), rotlab.rz(90, degrees=True))
    assert [p["title"] for p in k.scene.panels] == ["matrix lerp", "slerp"]
    assert [p["title_color"] for p in k.scene.panels] == [style.METHOD_COLORS["lerp"],
                                                         style.METHOD_COLORS["slerp"]]


def test_keyframe_player_matches_notebook_1():
    K0, K1 = np.eye(3), rotlab.rz(150, degrees=True) @ rotlab.ry(-30, degrees=True)
    w = widgets.keyframe_player(K0, K1)
    q0, q1 = rotlab.Quaternion.from_matrix(K0), rotlab.Quaternion.from_matrix(K1)
    w.controls["play"].value = 25
    assert w.controls["t"].value == pytest.approx(0.5)
    assert np.allclose(sent_matrix(w, w.handles["matrix lerp"]),
                       rotlab.matrix_lerp(K0, K1, 0.5), atol=1e-6)
    assert np.allclose(sent_matrix(w, w.handles["slerp"]),
                       rotlab.slerp(q0, q1, 0.5).to_matrix(), atol=1e-6)
    assert "det = " in w.displays["matrix lerp"].value
    with pytest.raises(ValueError, match="K1"):
        widgets.keyframe_player(K0, np.diag([1.0, 1.0, -1.0]))


def test_rotation_or_reflection_explorer_mirrors_the_marked_airplane():
    w = widgets.rotation_or_reflection_explorer(axis="y", angle=30)
    R = rotlab.ry(30, degrees=True)
    assert np.allclose(sent_matrix(w, w.handles["airplane"]), R, atol=1e-6)
    w.controls["mirror"].value = True
    A = np.diag([1.0, 1.0, -1.0]) @ R
    assert np.allclose(sent_matrix(w, w.handles["airplane"]), A, atol=1e-6)
    assert np.linalg.det(sent_matrix(w, w.handles["frame"])) == pytest.approx(-1)
    assert "det A = -1.000" in w.text() and "left-handed" in w.text()
    body = next(o for o in w.scene.objects if o["id"] == w.handles["airplane"].ids[0])
    assert widgets.MARK_COLOR in body["colors"]


# --------------------------------------------------------------------------- grabbing
def _drag(w, dq, n):
    """What the browser does during drag number n: set the grab trait."""
    oid = next(o["id"] for o in w.scene.objects if o.get("grab"))
    w.scene.grab = {"id": oid, "q": list(dq.array), "drag": n}


@pytest.mark.parametrize("name", GRABBABLE)
def test_the_object_is_grabbable(name):
    w = make(name)
    assert [o for o in w.scene.objects if o.get("grab")], f"{name}: nothing to grab"


def test_grab_in_euler_explorer_updates_angles_matrix_and_quaternion():
    w = widgets.euler_explorer("ZYX", angles=(10, 20, 30))
    R0 = w.R
    dq = rotlab.Quaternion.from_axis_angle([1, 2, 0.5], 35, degrees=True)
    _drag(w, dq, 1)
    R = dq.to_matrix() @ R0
    assert np.allclose(w.R, R)
    expected = rotlab.matrix_to_euler(R, "ZYX", degrees=True)
    assert np.allclose([w.controls[k].value for k in ("alpha", "beta", "gamma")], expected)
    assert widgets.format_matrix(R) in w.matrix_display.value
    q = rotlab.Quaternion.from_matrix(R)
    assert widgets.format_quaternion(q) in w.quaternion_display.value
    assert np.allclose(sent_matrix(w, w.handles["airplane"]), R, atol=1e-6)
    # the same drag, further: measured from where it started, not from the last step
    dq2 = rotlab.Quaternion.from_axis_angle([1, 2, 0.5], 50, degrees=True)
    _drag(w, dq2, 1)
    assert np.allclose(w.R, dq2.to_matrix() @ R0)
    # a new drag starts from the new pose
    R1 = w.R
    _drag(w, dq, 2)
    assert np.allclose(w.R, dq.to_matrix() @ R1)


def test_grab_through_gimbal_lock_shows_on_rings_and_numbers():
    w = widgets.euler_explorer("XYZ", angles=(0, 0, 0))
    with warnings.catch_warnings():
        warnings.simplefilter("error")             # the explorer silences its own warning
        _drag(w, rotlab.Quaternion.from_axis_angle([0, 1, 0], 90, degrees=True), 1)
    assert w.gimbal_lock and "GIMBAL LOCK" in w.displays["lock"].value
    normals = w.handles["gimbal"].ring_normals()
    assert np.isclose(abs(normals[0] @ normals[1]), 1.0)     # two rings in one plane
    assert np.allclose(w.R, rotlab.ry(90, degrees=True))


def test_grab_in_quaternion_explorer_composes_quaternions():
    w = widgets.quaternion_explorer(axis=(0, 0, 1), angle=90)
    q0 = w.q
    dq = rotlab.Quaternion.from_axis_angle([1, 0, 0], 60, degrees=True)
    _drag(w, dq, 1)
    assert w.q.same_rotation(dq * q0)
    assert widgets.format_quaternion(w.q) in w.quaternion_display.value
    assert widgets.format_matrix(w.R) in w.matrix_display.value
    assert widgets.format_vector(rotlab.matrix_to_euler(w.R, "XYZ", degrees=True), 1) \
        in w.displays["euler"].value
    # through the full turn the sign of q carries on (no jump to the other hemisphere)
    w = widgets.quaternion_explorer(axis=(0, 0, 1), angle=300)
    q0 = w.q
    dq = rotlab.Quaternion.from_axis_angle([0, 0, 1], 50, degrees=True)
    _drag(w, dq, 1)
    assert np.allclose(w.q.array, (dq * q0).array)


@pytest.mark.parametrize("name", ["camera_explorer", "axis_angle_explorer",
                                  "basic_rotation_explorer"])
def test_grab_in_other_explorers(name):
    w = make(name)
    R0 = w.R
    n = {"basic_rotation_explorer": [0, 0, 1]}.get(name, [0.2, 1.0, -0.4])
    dq = rotlab.Quaternion.from_axis_angle(n, 40, degrees=True)
    _drag(w, dq, 1)
    assert np.allclose(w.R, dq.to_matrix() @ R0)
    assert widgets.format_matrix(w.R) in w.matrix_display.value
    assert np.allclose(sent_matrix(w, w.handles.get("airplane") or w.handles["camera"]), w.R,
                       atol=1e-6)


@pytest.mark.parametrize("axis", ["x", "y", "z"])
@pytest.mark.parametrize("mirror", [False, True])
def test_grab_in_rotation_or_reflection_explorer_turns_about_the_axis(axis, mirror):
    w = widgets.rotation_or_reflection_explorer(axis=axis, angle=30)
    w.controls["mirror"].value = mirror
    n = np.eye(3)["xyz".index(axis)]
    A0 = w.R
    dq = rotlab.Quaternion.from_axis_angle(n, 40, degrees=True)
    _drag(w, dq, 1)
    assert np.allclose(w.R, dq.to_matrix() @ A0)              # the airplane follows the drag
    assert np.isclose(np.linalg.det(w.R), -1.0 if mirror else 1.0)
    assert widgets.format_matrix(w.R) in w.displays["matrix"].value
    assert np.allclose(sent_matrix(w, w.handles["airplane"]), w.R, atol=1e-6)
    # a drag about another axis keeps only its twist about the chosen one; mirrored, the
    # twist of S dq S (what the drag does to the unmirrored R in A = S R)
    w.controls["angle"].value = 0
    dq = rotlab.Quaternion.from_axis_angle(n + np.roll(n, 1), 50, degrees=True)
    _drag(w, dq, 2)
    S = np.diag([1.0, 1.0, -1.0])
    q = rotlab.Quaternion.from_matrix(S @ dq.to_matrix() @ S) if mirror else dq
    twist = 2.0 * np.degrees(np.arctan2(q.array[1:] @ n, q.array[0]))
    assert abs(twist) > 10 and np.isclose(w.controls["angle"].value, twist)
    R = {"x": rotlab.rx, "y": rotlab.ry, "z": rotlab.rz}[axis](twist, degrees=True)
    assert np.allclose(w.R, S @ R if mirror else R)


def test_not_grabbable_explorers_say_so():
    w = make("keyframe_player")          # draws no keyframes: nothing to grab
    assert not [o for o in w.scene.objects if o.get("grab")] and w.grab_targets == ()
    with pytest.raises(TypeError, match="cannot be grabbed"):
        w.grab(rotlab.Quaternion.identity())


def _ts(n):
    return np.linspace(0.0, 1.0, n)


def _assert_slerp_follows_keys(w):
    """Everything the slerp explorer shows is computed from its keys w.q1, w.q2."""
    sh, t = w.controls["shortest"].value, w.controls["t"].value
    for ghost, key, name in zip(("ghost1", "ghost2"), (w.q1, w.q2), w.handles["key names"]):
        assert np.allclose(sent_matrix(w, w.handles[ghost]), key.to_matrix(), atol=1e-6)
        # the key's name sits just past the ghost's nose (at 0.5 along its x')
        p = np.asarray(sent(w, name)["p"])
        assert np.allclose(p / np.linalg.norm(p), key.to_matrix()[:, 0], atol=1e-3)
        assert 0.5 < np.linalg.norm(p) < 0.8
    Rs = rotlab.slerp(w.q1, w.q2, _ts(61), shortest=sh).to_matrix()
    for i, path in enumerate(w.handles["paths"]):
        assert np.allclose(sent(w, path)["pts"], Rs[:, :, i], atol=1e-4)
    q = rotlab.slerp(w.q1, w.q2, t, shortest=sh)
    assert w.q.same_rotation(q) and np.allclose(w.R, q.to_matrix())
    assert np.allclose(sent_matrix(w, w.handles["airplane"]), q.to_matrix(), atol=1e-6)
    for i, dot in enumerate(w.handles["dots"]):
        assert np.allclose(sent(w, dot)["pts"], q.to_matrix()[:, i][None], atol=1e-4)
    end = -w.q2 if (sh and w.q1.dot(w.q2) < 0) else w.q2
    axis = w.q1.rotate((w.q1.conj() * end).to_axis_angle()[0])
    ends = np.asarray(sent(w, w.handles["axis"])["pts"])
    assert np.allclose(ends, [-1.2 * axis, 1.2 * axis], atol=1e-4)
    keys = w.displays["keys"].value
    assert widgets.format_vector(w.q1.array) in keys and widgets.format_vector(w.q2.array) in keys
    assert widgets.format_number(w.q1.dot(w.q2)) in keys
    assert widgets.format_quaternion(w.q) in w.quaternion_display.value
    assert widgets.format_matrix(w.R) in w.matrix_display.value


@pytest.mark.parametrize("target, key, other", [("ghost1", "q1", "q2"), ("ghost2", "q2", "q1")])
def test_grab_a_keyframe_in_slerp_explorer(target, key, other):
    w = widgets.slerp_explorer(t=0.4)
    assert w.grab_targets == ("ghost1", "ghost2")
    k0, fixed = getattr(w, key), getattr(w, other)
    path0 = sent(w, w.handles["paths"][0])["pts"]
    n = w.redraw_count
    dq = rotlab.Quaternion.from_axis_angle([0.3, -1.0, 0.6], 35, degrees=True)
    w.grab(dq, drag=1, target=target)
    assert w.redraw_count == n + 1                          # one redraw per drag step
    assert np.allclose(getattr(w, key).array, (dq * k0).array)      # exactly dq, sign kept
    assert getattr(w, other) is fixed
    assert sent(w, w.handles["paths"][0])["pts"] != path0           # the paths moved
    _assert_slerp_follows_keys(w)
    # the same drag, further: from where the key was when it began
    dq2 = rotlab.Quaternion.from_axis_angle([0.3, -1.0, 0.6], 60, degrees=True)
    w.grab(dq2, drag=1, target=target)
    assert np.allclose(getattr(w, key).array, (dq2 * k0).array)
    _assert_slerp_follows_keys(w)
    # the long way round follows the grabbed keys too
    w.controls["shortest"].value = False
    _assert_slerp_follows_keys(w)
    # a new drag starts from the new key
    k1 = getattr(w, key)
    w.grab(dq, drag=2, target=target)
    assert np.allclose(getattr(w, key).array, (dq * k1).array)
    _assert_slerp_follows_keys(w)


def test_the_browser_drag_on_a_ghost_turns_that_key():
    w = widgets.slerp_explorer()
    q1, q2 = w.q1, w.q2
    dq = rotlab.Quaternion.from_axis_angle([1, 0, 0], 50, degrees=True)
    w.scene.grab = {"id": w.handles["ghost2"].ids[0], "q": list(dq.array), "drag": 7}
    assert np.allclose(w.q2.array, (dq * q2).array) and w.q1 is q1
    # drag 7 went on, now on the other ghost: a drag of its own, from q1
    w.scene.grab = {"id": w.handles["ghost1"].ids[0], "q": list(dq.array), "drag": 7}
    assert np.allclose(w.q1.array, (dq * q1).array)
    _assert_slerp_follows_keys(w)
    with pytest.raises(ValueError, match="ghost1"):           # not a grabbable object
        w.scene.grab = {"id": w.handles["airplane"].ids[0], "q": [1, 0, 0, 0], "drag": 8}


def test_a_bad_grab_target_names_the_valid_ones():
    w = widgets.slerp_explorer()
    dq = rotlab.Quaternion.from_axis_angle([0, 0, 1], 10, degrees=True)
    with pytest.raises(ValueError, match=r"expected one of 'ghost1', 'ghost2', got 'q3'"):
        w.grab(dq, target="q3")
    with pytest.raises(ValueError, match=r"which object.*'ghost1', 'ghost2'"):
        w.grab(dq)                                            # two keys: say which
    w = widgets.euler_explorer()
    with pytest.raises(ValueError, match=r"expected one of 'airplane', got 'ghost1'"):
        w.grab(dq, target="ghost1")
    R0 = w.R
    w.grab(dq, target="airplane")                             # its one target, by name
    assert np.allclose(w.R, dq.to_matrix() @ R0)
    assert widgets.camera_explorer().grab_targets == ("camera",)


@pytest.mark.parametrize("name", GRABBABLE[:6])
def test_single_object_explorers_grab_their_object(name):
    w = make(name)
    assert len(w.grab_targets) == 1
    obj = w.handles[w.grab_targets[0]]
    grabbable = [o["id"] for o in w.scene.objects if o.get("grab")]
    assert grabbable == obj.ids


def test_grab_a_keyframe_in_interpolation_explorer():
    w = widgets.interpolation_explorer("quarter turn about z", t=0.3, seq="ZYX")
    assert w.grab_targets == ("ghost1", "ghost2")
    R1, R2 = w.R1, w.R2
    dq = rotlab.Quaternion.from_axis_angle([1, 1, 0], 70, degrees=True)
    w.scene.grab = {"id": w.handles["ghost2"][2].ids[0], "q": list(dq.array), "drag": 1}
    assert np.allclose(w.R2, dq.to_matrix() @ R2) and np.allclose(w.R1, R1)
    assert w.controls["preset"].value == "grabbed keys"
    q1, q2 = rotlab.Quaternion.from_matrix(w.R1), rotlab.Quaternion.from_matrix(w.R2)
    a1, a2 = (rotlab.matrix_to_euler(R, "ZYX") for R in (w.R1, w.R2))
    full = {"slerp": rotlab.slerp(q1, q2, _ts(41)).to_matrix(),
            "matrix lerp": rotlab.matrix_lerp(w.R1, w.R2, _ts(41)),
            "euler lerp": rotlab.euler_lerp(a1, a2, _ts(41), "ZYX")}
    for k, m in enumerate(("matrix lerp", "slerp", "euler lerp")):
        # every panel's ghost of key 2 turned, its path and its airplane at t follow
        assert np.allclose(sent_matrix(w, w.handles["ghost2"][k]), w.R2, atol=1e-6)
        assert np.allclose(sent_matrix(w, w.handles["ghost1"][k]), R1, atol=1e-6)
        assert np.allclose(sent(w, w.handles[m + " path"])["pts"], full[m][:, :, 0],
                           atol=1e-4)
        assert np.allclose(sent_matrix(w, w.handles[m]), w.matrices[m], atol=1e-6)
        assert widgets.format_matrix(w.matrices[m]) in w.displays[m].value
    assert np.allclose(w.matrices["slerp"], rotlab.slerp(q1, q2, 0.3).to_matrix())
    # t and the sequence keep the grabbed keys; a preset brings its own keys back
    w.controls["t"].value = 0.8
    w.controls["seq"].value = "XYZ"
    assert np.allclose(w.R2, dq.to_matrix() @ R2)
    w.controls["preset"].value = "quarter turn about z"
    assert np.allclose(w.R2, R2) and np.allclose(sent_matrix(w, w.handles["ghost2"][0]), R2,
                                                  atol=1e-6)


# --------------------------------------------------------------------------- layout
def _all(w):
    yield w
    for c in getattr(w, "children", ()):
        yield from _all(c)


@pytest.mark.parametrize("name", EXPLORERS + ["keyframe_player"])
def test_layout_fits_and_sliders_allow_one_degree_steps(name):
    w = make(name)
    assert w.scene.width <= 600       # JupyterLab at 1000 px with the file browser open
    for c in w.controls.values():
        if isinstance(c, W.FloatSlider) and c.max - c.min >= 360:
            width = int(c.layout.width.rstrip("px"))
            desc = int(c.style.description_width.rstrip("px"))
            track = width - desc - 70          # minus the read-out
            assert width <= 600
            if c.max - c.min == 360:           # at least 1 px per degree
                assert track >= 360, (name, track)
        if isinstance(c, W.FloatSlider):
            assert c.readout          # the value is shown, and editable (ipywidgets 8)


@pytest.mark.parametrize("name", ["euler_explorer", "camera_explorer"])
def test_gimbal_lock_banner_does_not_move_the_controls(name):
    w = make(name)
    lock = w.displays["lock"]
    # a box at least as high as its longest text at full width (the controls below do not
    # move as it changes), growing where a narrow output area wraps the text (none is cut)
    assert lock.layout.min_height and lock.layout.overflow != "hidden"
    order = list(_all(w))
    # the controls come before (above) every status text
    last_control = max(order.index(c) for c in w.controls.values())
    assert order.index(lock) > last_control



# --------------------------------------------------------------------------- readable at a glance
def _home_view_direction(scn):
    """Unit vector from the origin to the scene's home view point (as scene.js places it)."""
    elev, azim = np.radians(scn.view)
    ce, se, ca, sa = np.cos(elev), np.sin(elev), np.cos(azim), np.sin(azim)
    if scn.up == "y":
        return np.array([ce * sa, se, ce * ca])
    return np.array([ce * ca, ce * sa, se])


@pytest.mark.parametrize("hpr", [(30, 20, 0), (-50, 20, 0), (0, 0, 0), (120, -60, 30),
                                 (0, 90, 0)])
@pytest.mark.parametrize("up", ["z", "y"])
def test_camera_explorer_home_view_shows_the_lens(hpr, up):
    w = widgets.camera_explorer(*hpr, up=up)
    lens = -rotlab.camera_matrix(*hpr, degrees=True)[:, 2]      # the camera looks along -z
    v = _home_view_direction(w.scene)
    assert v @ lens > 0.25, f"{hpr}, up={up}: the lens faces away from the home view point"
    assert -20 <= w.scene.view[0] <= 30


def test_camera_lens_is_a_distinct_colour():
    faces, colors = plot.camera_model()
    lens, nose = shapes.MODEL_COLORS["lens"], shapes.MODEL_COLORS["nose"]
    assert colors.count(lens) == 4 and lens not in {colors[0], nose}


def test_axis_angle_label_sits_beside_the_tip():
    w = widgets.quaternion_explorer()
    texts = [o for o in w.scene.objects if o["kind"] == "text" and o.get("anchor") == "away"]
    assert len(texts) == 1
    st = w.scene.state[texts[0]["id"]]
    assert st["text"].startswith("r, 90")
    assert np.allclose(st["d"], [0, 0, 1])
    # just past the tip of an axis arrow shorter than the world z axis (1.1): z's label
    # (beyond 1.1) stays clear of the arrow, and the label stays inside the canvas
    assert 1.0 <= st["p"][2] <= 1.1 and np.allclose(st["p"][:2], 0)
    arrow_tip = max(np.linalg.norm(w.scene.state[o["id"]].get("b", [0, 0, 0]))
                    for o in w.scene.objects if o["kind"] == "arrow"
                    and o["color"] == texts[0]["color"])
    assert arrow_tip <= 1.0 + 1e-9


def test_matplotlib_camera_keeps_the_usual_view_and_legend_inside():
    w = widgets.camera_explorer(30, 20, 0, renderer="matplotlib")
    ax = w.stage.figure.axes[0]
    assert (ax.elev, ax.azim) == pytest.approx(plot.DEFAULT_VIEW)
    legend = w.stage.panels[0]._legend
    assert len(legend) == 3 and all(t.get_position()[0] > 0 for t in legend)


def test_keyframes_grab_alike_with_the_matplotlib_renderer():
    dq = rotlab.Quaternion.from_axis_angle([0.2, 0.4, 1.0], 45, degrees=True)
    a, b = widgets.slerp_explorer(), widgets.slerp_explorer(renderer="matplotlib")
    for w in (a, b):
        w.grab(dq, target="ghost2")
    assert np.allclose(a.q2.array, b.q2.array)
    for key in ("ghost2", "airplane"):
        assert np.allclose(a.handles[key].R, b.handles[key].R)
    assert np.allclose(a.handles["paths"][1].points, b.handles["paths"][1].points)
    assert "grab" in a.displays["keys"].value and "grab" not in b.displays["keys"].value


def test_an_explorer_given_one_grab_callable_names_it_object():
    st = scene.stage("three")
    body = st.panels[0].airplane(grab=True)
    turned = []

    def update(w):
        w.R = np.eye(3)
    w = widgets.Explorer(title="t", controls={}, displays={}, handles={"body": body},
                         update=update, stage=st,
                         on_grab=lambda w, dq, start: turned.append((dq, start["R"])))
    assert w.grab_targets == ("object",)
    dq = rotlab.Quaternion.from_axis_angle([1, 0, 0], 20, degrees=True)
    st.scene.grab = {"id": body.ids[0], "q": list(dq.array), "drag": 1}
    assert len(turned) == 1 and turned[0][0].same_rotation(dq)
