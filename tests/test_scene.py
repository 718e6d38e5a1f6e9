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
from rotlab import plot, scene, style, widgets  # noqa: E402

EXPLORERS = sorted(n for n in widgets.__all__ if n.endswith("_explorer"))
GRABBABLE = ["basic_rotation_explorer", "euler_explorer", "camera_explorer",
             "axis_angle_explorer", "quaternion_explorer", "rotation_or_reflection_explorer"]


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
    w = widgets.slerp_explorer()
    assert not [o for o in w.scene.objects if o.get("grab")]
    with pytest.raises(TypeError, match="cannot be grabbed"):
        w.grab(rotlab.Quaternion.identity())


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
    assert lock.layout.height and lock.layout.overflow == "hidden"     # a fixed box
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
    assert colors.count(plot._LENS) == 4 and plot._LENS not in {colors[0], plot._NOSE}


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
