"""rotlab.plot: the helpers draw the artists asked for, and move them in place."""

import io

import matplotlib

matplotlib.use("Agg")

import matplotlib.colors as mcolors  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PIL import Image  # noqa: E402

import rotlab  # noqa: E402
from rotlab import plot, shapes  # noqa: E402

RNG = np.random.default_rng(20240611)
ALL_SEQS = [s for s in ("xyz", "yzx", "zxy", "xzy", "zyx", "yxz",
                        "zxz", "xyx", "yzy", "zyz", "xzx", "yxy")]
ALL_SEQS = ALL_SEQS + [s.upper() for s in ALL_SEQS]


@pytest.fixture
def ax():
    fig, ax = plot.figure3d(pyplot=False)
    return ax


def rgb(color):
    return np.array(mcolors.to_rgb(color))


# --------------------------------------------------------------------------- axes
def test_figure3d_equal_aspect_limits_and_labels():
    fig, axes = plot.figure3d(2, pyplot=False, lim=1.5, titles=["a", "b"])
    assert len(axes) == 2 and len(fig.axes) == 2
    for ax, title in zip(axes, "ab"):
        lims = np.array([ax.get_xlim(), ax.get_ylim(), ax.get_zlim()])
        assert np.allclose(lims, [[-1.5, 1.5]] * 3)
        aspect = np.asarray(ax.get_box_aspect())
        assert np.allclose(aspect / aspect[0], 1.0)          # equal aspect
        assert [a.get_label_text() for a in (ax.xaxis, ax.yaxis, ax.zaxis)] == ["x", "y", "z"]
        for axis, c in zip((ax.xaxis, ax.yaxis, ax.zaxis), "xyz"):
            assert mcolors.same_color(axis.label.get_color(), plot.AXIS_COLORS[c])
        assert ax.get_title() == title
    assert tuple(fig.get_size_inches()) == (9.0, 4.5)


def test_figure3d_without_pyplot_is_not_registered():
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    plot.figure3d(pyplot=False)
    assert plt.get_fignums() == before
    fig, _ = plot.figure3d()             # the pyplot one is (for inline display)
    assert plt.get_fignums() == before + [fig.number]
    plt.close(fig)


def test_axis_colours_are_red_green_blue():
    for c, channel in zip("xyz", range(3)):
        assert np.argmax(rgb(plot.AXIS_COLORS[c])) == channel
        assert np.argmax(rgb(plot.LIGHT_AXIS_COLORS[c])) == channel


# --------------------------------------------------------------------------- frames
def test_frame_has_three_arrows_red_green_blue_along_columns(ax):
    R = rotlab.random_rotation(rng=RNG)
    frame = plot.draw_frame(ax, R, origin=(0.1, 0.2, 0.3), length=0.8,
                            labels=("x'", "y'", "z'"))
    assert len(frame.arrows) == 3
    for i, (arrow, c) in enumerate(zip(frame.arrows, "xyz")):
        assert arrow.color == plot.AXIS_COLORS[c]
        assert mcolors.same_color(arrow.shaft.get_color(), plot.AXIS_COLORS[c])
        assert np.allclose(arrow.start, [0.1, 0.2, 0.3])
        assert np.allclose(arrow.end, np.array([0.1, 0.2, 0.3]) + 0.8 * R[:, i])
    assert [t.get_text() for t in frame.texts] == ["x'", "y'", "z'"]
    for t, c in zip(frame.texts, "xyz"):
        assert mcolors.same_color(t.get_color(), plot.AXIS_COLORS[c])


def test_frame_update_moves_the_same_artists(ax):
    frame = plot.draw_frame(ax)
    shafts = [a.shaft for a in frame.arrows]
    n_children = len(ax.get_children())
    R = rotlab.rz(90, degrees=True)
    frame.update(R)
    assert [a.shaft for a in frame.arrows] == shafts
    assert len(ax.get_children()) == n_children          # nothing new was created
    xs, ys, zs = frame.arrows[0].shaft.get_data_3d()
    assert np.allclose([xs[0], ys[0], zs[0]], 0)
    assert np.allclose(frame.arrows[0].end, [0, 1, 0])   # x' = R e_x = y
    assert np.allclose(frame.R, R)


def test_frame_rejects_bad_matrices(ax):
    with pytest.raises(ValueError, match="R"):
        plot.draw_frame(ax, np.eye(2))
    with pytest.raises(ValueError, match="finite"):
        plot.draw_frame(ax, np.full((3, 3), np.nan))


# --------------------------------------------------------------------------- bodies
def test_airplane_vertices_are_rotated_base_vertices(ax):
    plane = plot.draw_airplane(ax, scale=0.8)
    faces, colors = plot.airplane_model()
    assert np.allclose(plane.base_faces, 0.8 * faces)
    for R in rotlab.random_rotation(5, rng=RNG):
        plane.update(R)
        expected = np.einsum("ij,fvj->fvi", R, plane.base_faces)     # v' = R v
        assert np.allclose(plane.faces, expected)
    assert isinstance(plane.collection, plot.Poly3DCollection)
    assert plane.artists == [plane.collection]


def test_airplane_has_fuselage_wings_fin_and_a_distinct_nose():
    faces, colors = plot.airplane_model()
    assert faces.shape[1:] == (4, 3) and len(colors) == len(faces) >= 15
    nose = faces[..., 0].max()
    nose_faces = [c for f, c in zip(faces, colors) if np.isclose(f[:, 0].max(), nose)]
    assert set(nose_faces) == {shapes.MODEL_COLORS["nose"]}
    others = {c for c in colors if c != shapes.MODEL_COLORS["nose"]}
    assert shapes.MODEL_COLORS["nose"] not in others and len(others) >= 3
    # the fin is the only thing well above the fuselage, the wings span far in y
    assert faces[..., 2].max() > 0.4 and abs(faces[..., 2].min()) < 0.2
    assert faces[..., 1].max() > 0.8 and np.isclose(faces[..., 1].min(), -faces[..., 1].max())
    # no colour means an axis colour (red/green/blue belong to x, y, z)
    for c in set(colors):
        assert c not in plot.AXIS_COLORS.values()


def test_airplane_nose_and_up_options():
    faces, _ = plot.airplane_model(nose="-z", up="y")
    pts = faces.reshape(-1, 3)
    assert np.isclose(pts[:, 2].min(), -1.0)                     # nose along -z
    assert pts[:, 1].max() > 0.4 and pts[:, 1].min() > -0.2      # fin along +y
    with pytest.raises(ValueError, match="perpendicular"):
        plot.airplane_model(nose="x", up="-x")
    with pytest.raises(ValueError):
        plot.airplane_model(nose="w")


def test_airplane_accepts_non_rotations(ax):
    plane = plot.draw_airplane(ax)
    M = rotlab.matrix_lerp(np.eye(3), rotlab.rz(180, degrees=True), 0.5)   # collapses xy
    plane.update(M)
    assert np.allclose(plane.faces[..., :2], 0)


def test_camera_model_looks_along_minus_z(ax):
    faces, colors = plot.camera_model()
    front = [f for f, c in zip(faces, colors) if c == shapes.MODEL_COLORS["glass"]]
    assert len(front) == 1 and np.allclose(front[0][:, 2], -1.0)
    cam = plot.draw_camera(ax, rotlab.camera_matrix(30, 10, 0, degrees=True), scale=0.5)
    assert np.allclose(cam.faces, cam.base_faces @ cam.R.T)


# --------------------------------------------------------------------------- axis-angle
@pytest.mark.parametrize("axis,angle", [([1, 1, 1], 80), ([0, 0, 2], -120), ([1, 0, 0], 270),
                                        ([0.3, -0.2, 0.9], 5)])
def test_axis_angle_arc_turns_s_by_the_angle(ax, axis, angle):
    h = plot.draw_axis_angle(ax, axis, angle, degrees=True, radius=0.5, height=0.6)
    n = np.asarray(axis, float) / np.linalg.norm(axis)
    assert np.allclose(h.axis, n) and np.isclose(h.angle, np.radians(angle))
    assert np.allclose(h.axis_arrow.end, h.length * n)
    pts = np.column_stack(h.arc.get_data_3d())
    c = 0.6 * n
    assert np.allclose(np.linalg.norm(pts - c, axis=1), 0.5)        # on the circle
    assert np.allclose((pts - c) @ n, 0)                            # perpendicular to n
    s = rotlab.complete_basis(n)[1]
    assert np.allclose(pts[0], c + 0.5 * s)                         # starts at s (eq. 13)
    R = rotlab.axis_angle_to_matrix(n, angle, degrees=True)
    assert np.allclose(pts[-1], c + 0.5 * R @ s)                    # ends at R s
    assert h.text.get_text().endswith(f"{angle:.0f}°")


def test_axis_angle_update_and_zero_axis(ax):
    h = plot.draw_axis_angle(ax, [1, 0, 0], 0.0)
    assert not h.arc_head.head.get_visible()                        # no arrow at angle 0
    h.update([0, 1, 0], np.pi / 2)
    assert h.arc_head.head.get_visible()
    with pytest.raises(ValueError, match="non-zero"):
        h.update([0, 0, 0], 1.0)


# --------------------------------------------------------------------------- sphere
def test_unit_sphere_and_great_circle(ax):
    wire = plot.draw_unit_sphere(ax, alpha=0.2)
    assert wire.get_alpha() == 0.2 and wire in ax.collections
    a, b = np.array([1.0, 0, 0]), np.array([0, 0.6, 0.8])
    p = plot.great_circle(a, b, n=33)
    assert p.shape == (33, 3)
    assert np.allclose(np.linalg.norm(p, axis=1), 1)
    assert np.allclose(p[0], a) and np.allclose(p[-1], b)
    steps = np.arccos(np.clip(np.sum(p[1:] * p[:-1], axis=1), -1, 1))
    assert np.allclose(steps, steps[0])                             # constant speed
    anti = plot.great_circle(a, -a, n=5)
    assert np.allclose(anti[-1], -a) and np.allclose(np.linalg.norm(anti, axis=1), 1)


def test_sphere_path_updates_in_place(ax):
    path = plot.draw_sphere_path(ax, plot.great_circle([1, 0, 0], [0, 1, 0]), color="k",
                                 label="geodesic")
    line = path.line
    new = plot.great_circle([0, 0, 1], [0, 1, 0], n=10)
    path.update(new)
    assert path.line is line
    assert np.allclose(np.column_stack(line.get_data_3d()), new)
    assert np.allclose(np.column_stack(path.dot.get_data_3d()), new[-1:])
    assert line.get_label() == "geodesic"


# --------------------------------------------------------------------------- gimbal
@pytest.mark.parametrize("seq", ALL_SEQS)
def test_gimbal_frames_end_in_the_euler_rotation(seq):
    angles = RNG.uniform(-np.pi, np.pi, 3)
    F = plot.gimbal_frames(angles, seq)
    assert np.allclose(F[2], rotlab.euler_to_matrix(angles, seq))


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_gimbal_rings_align_exactly_at_gimbal_lock(ax, seq):
    lock = plot.gimbal_lock_value(seq)
    g = plot.draw_gimbal(ax, [0.4, lock, -0.7], seq)
    assert len(g.rings) == 3 and len(set(g.colors)) == 3            # three colours
    normals, axes = g.ring_normals(), g.ring_axes()
    assert np.isclose(abs(normals[0] @ normals[1]), 1.0)            # outer, middle coplanar
    assert np.isclose(abs(axes[0] @ axes[2]), 1.0)                  # outer, inner axes parallel
    for other in (lock + np.pi, -lock) if lock else (np.pi,):       # the other lock value(s)
        g.update([0.4, other, -0.7])
        assert np.isclose(abs(g.ring_normals()[0] @ g.ring_normals()[1]), 1.0)
    g.update([0.4, lock + 0.5, -0.7])                               # away from the lock
    assert abs(g.ring_normals()[0] @ g.ring_normals()[1]) < 0.95
    assert abs(g.ring_axes()[0] @ g.ring_axes()[2]) < 0.95


def test_gimbal_ring_geometry_and_colours(ax):
    g = plot.draw_gimbal(ax, [10, 20, 30], "XYZ", degrees=True, radii=(1.0, 0.8, 0.6))
    for (back, front), r, c, normal in zip(g.rings, g.radii, "xyz", g.ring_normals()):
        assert mcolors.same_color(front.get_color(), plot.AXIS_COLORS[c])
        assert mcolors.same_color(back.get_color(), plot.AXIS_COLORS[c])
        pts = np.vstack([np.column_stack(a.get_data_3d()) for a in (back, front)])
        pts = pts[~np.isnan(pts).any(axis=1)]
        ring = pts[np.isclose(np.linalg.norm(pts, axis=1), r)]
        assert len(ring) > 50
        assert np.allclose(ring @ normal, 0)                        # a flat circle
    assert g.axes_letters == "xyz"
    assert plot.draw_gimbal(ax, [0, 0, 0], "xyz").axes_letters == "zyx"   # extrinsic: reversed
    zxz = plot.draw_gimbal(ax, [0.1, 0.2, 0.3], "ZXZ")
    assert len(set(zxz.colors)) == 3                                # z used twice: two shades
    for bad, err in (("XYZX", ValueError), ("xYz", ValueError), ("xxy", ValueError),
                     (123, TypeError)):
        with pytest.raises(err):
            plot.draw_gimbal(ax, [0, 0, 0], bad)


def test_gimbal_ring_contains_its_rotation_axis(ax):
    g = plot.draw_gimbal(ax, RNG.uniform(-3, 3, 3), "ZYX")
    for (u, v), axis in zip(g._planes, g.ring_axes()):
        n = np.cross(u, v)
        assert np.isclose(n @ axis, 0)               # each ring turns about a diameter


def test_gimbal_lock_values():
    assert plot.gimbal_lock_value("XYZ") == pytest.approx(np.pi / 2)
    assert plot.gimbal_lock_value("yxz") == pytest.approx(np.pi / 2)
    assert plot.gimbal_lock_value("ZXZ") == 0.0


# --------------------------------------------------------------------------- rendering
def _scene():
    fig, (ax1, ax2) = plot.figure3d(2, pyplot=False, titles=["a", "b"])
    plane = plot.draw_airplane(ax1)
    frame = plot.draw_frame(ax1)
    gimbal = plot.draw_gimbal(ax2, [0.2, 0.3, 0.4], "XYZ")
    arc = plot.draw_axis_angle(ax2, [1, 1, 0], 1.0)
    label = fig.text(0.5, 0.02, "t = 0")
    return fig, [plane, frame, gimbal, arc, label]


def test_live_figure_blit_matches_a_full_redraw():
    fig, items = _scene()
    live = plot.LiveFigure(fig).add(*items)
    png0 = live.render()
    plane, frame, gimbal, arc, label = items
    R = rotlab.euler_to_matrix([40, -30, 70], "ZYX", degrees=True)
    plane.update(R)
    frame.update(R)
    gimbal.update([1.0, 0.5, -0.4])
    arc.update([0, 1, 1], 2.0)
    label.set_text("t = 1")
    png1 = live.render()
    blitted = live.rgba()
    assert png1 != png0 and live.render_count == 2
    live.set_blit(False)
    live.render()
    full = live.rgba()
    diff = np.abs(blitted.astype(int) - full.astype(int))
    assert diff.mean() < 0.5 and (diff.max(axis=-1) > 60).mean() < 0.003
    img = Image.open(io.BytesIO(png1))
    assert img.size == live.size == (648, 324)


def test_live_figure_only_moving_artists_are_animated():
    fig, items = _scene()
    wire = plot.draw_unit_sphere(fig.axes[1])
    live = plot.LiveFigure(fig).add(*items)
    assert all(a.get_animated() for a in items[0].artists + items[2].artists)
    assert not wire.get_animated()
    live.set_blit(False)
    assert not any(a.get_animated() for a in items[0].artists)


def test_encode_png_round_trip():
    rgba = RNG.integers(0, 256, size=(7, 11, 4), dtype=np.uint8)
    out = np.asarray(Image.open(io.BytesIO(plot.encode_png(rgba))))
    assert out.shape == (7, 11, 3) and np.array_equal(out, rgba[..., :3])
