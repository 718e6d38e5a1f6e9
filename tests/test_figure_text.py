"""Every static figure has a text alternative computed from what it draws (issue 16).

- ``rotlab.plot.describe_figure`` says what the handles draw *now* (a frame turned after it
  was drawn is described turned), titles, labelled lines with their ranges, legends, texts.
- ``figure_bundle`` gives PNG + ``<img alt=...>`` HTML (JupyterLab's HTML renderer keeps
  ``alt``; its image renderer ignores metadata) + the description as text/plain.
- ``enable_text_alternatives`` in a real IPython shell with the inline PNG formatter: one
  PNG drawn, the same bytes in image/png and in the HTML.
- The committed lecture notebooks: every image output carries a true description (not
  matplotlib's ``<Figure size ...>``), the same in alt, text/plain and metadata.
"""

import base64
import html
import json
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import rotlab  # noqa: E402
from rotlab import plot  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = (sorted((ROOT / "notebooks").glob("*.ipynb")) + sorted((ROOT / "exercises").glob("*.ipynb"))
             + sorted((ROOT / "solutions").glob("*.ipynb")))   # 07's keyframe-speed plot, drawn by a course cell


def test_pose_of_handles_is_said_as_drawn_now():
    fig, ax = plot.figure3d(pyplot=False, titles=["turns"])
    frame = plot.draw_frame(ax, labels=("x'", "y'", "z'"))
    plane = plot.draw_airplane(ax, alpha=0.25)
    words = plot.describe_figure(fig)
    assert words.startswith("3D view “turns”, seen from elevation 22°, azimuth -58°: ")
    assert "frame x', y', z' at rest (not turned)" in words
    assert "faint airplane (a ghost) at rest" in words
    # the frame's own arrows are not listed as arrows of their own
    assert "arrow" not in words
    frame.update(rotlab.rx(60, degrees=True))
    plane.update(rotlab.axis_angle_to_matrix([1, 1, 1], 80, degrees=True))
    words = plot.describe_figure(fig)
    assert "frame x', y', z' turned 60° about (1.00, 0.00, 0.00)" in words
    assert "faint airplane (a ghost) turned 80° about (0.58, 0.58, 0.58)" in words
    plane.update(np.diag([1.0, 1.0, 0.0]))
    assert "distorted: not a rotation" in plot.describe_figure(fig)


def test_axis_angle_paths_sphere_gimbal_and_texts():
    fig, axes = plot.figure3d(2, pyplot=False, titles=["a", "b"])
    plot.draw_unit_sphere(axes[0])
    plot.draw_axis_angle(axes[0], [0, 0, 2], 45, degrees=True, label="n")
    pts = plot.great_circle([1, 0, 0], [0, 1, 0], n=9)
    plot.draw_sphere_path(axes[0], pts, label="slerp")
    axes[0].text(0, 0, 1.2, "north")
    plot.draw_gimbal(axes[1], [30, 90, 10], "XYZ", degrees=True)
    words = plot.describe_figure(fig)
    assert words.startswith("2 panels. Panel 1: 3D view “a”")
    one, two = words.split("Panel 2: ")
    assert "a wireframe unit sphere" in one
    assert "rotation axis n along (0.00, 0.00, 1.00) with an arc of 45° around it" in one
    assert ("path “slerp” on the unit sphere of 9 points from (1.00, 0.00, 0.00) to "
            "(0.00, 1.00, 0.00)") in one
    assert "labels “north”" in one and "45°" not in two
    assert "gimbal of sequence 'XYZ' at angles (30°, 90°, 10°)" in two
    assert "in gimbal lock" in two


def test_2d_plot_labels_ranges_and_legend():
    from matplotlib.figure import Figure

    fig = Figure()
    ax = fig.add_subplot()
    t = np.linspace(0, 1, 11)
    ax.plot(t, 2 * t, label="lerp")
    ax.plot(t, t ** 2)
    ax.set_xlabel("t")
    ax.set_ylabel("angle (degrees)")
    ax.set_title("speed")
    ax.legend()
    words = plot.describe_figure(fig)
    assert words.startswith("plot “speed” of “angle (degrees)” against “t” (x from ")
    assert "line “lerp” (y from 0 to 2)" in words
    assert "1 unlabelled line" in words and "legend: lerp" in words


def test_bundle_alt_is_the_description_escaped():
    fig, ax = plot.figure3d(pyplot=False, titles=['a "quoted" <title> & more'])
    plot.draw_frame(ax)
    data, meta = plot.figure_bundle(fig)
    words = data["text/plain"]
    assert set(data) == {"text/html", "text/plain"}     # the PNG once, inside the HTML
    assert words == plot.describe_figure(fig) == meta["text/html"]["alt"]
    m = re.fullmatch(r'<img alt="([^"]*)" src="data:image/png;base64,([A-Za-z0-9+/=]+)">',
                     data["text/html"])
    assert m, data["text/html"][:200]
    assert html.unescape(m.group(1)) == words and "<title>" in words
    assert base64.b64decode(m.group(2))[:8] == b"\x89PNG\r\n\x1a\n"
    data, _ = plot.figure_bundle(fig, (b"\x89PNG", {"width": 300, "height": 200}))
    assert ' width="300" height="200" src="data:image/png;base64,iVBORw==' in data["text/html"]


def test_ipython_inline_figures_get_alt_text_and_one_png():
    pytest.importorskip("IPython")
    from IPython.core.interactiveshell import InteractiveShell
    from IPython.core.pylabtools import select_figure_formats
    from matplotlib.figure import Figure

    shell = InteractiveShell.instance()
    shown = []
    try:
        assert plot.enable_text_alternatives(shell)
        shell.display_pub.publish = lambda data, metadata=None, **kw: shown.append(data)
        fig, ax = plot.figure3d(pyplot=False)
        plot.draw_airplane(ax, rotlab.rz(90, degrees=True))
        shell.display_formatter.format(fig)             # no inline backend: the words
        assert shown == [{"text/plain": plot.describe_figure(fig)}]
        # the inline backend set up after rotlab.plot was imported (`%matplotlib inline`)
        select_figure_formats(shell, {"png"})
        pf = shell.display_formatter.formatters["image/png"]
        inner, calls = pf.lookup_by_type(Figure), []
        pf.for_type(Figure, lambda f: calls.append(1) or inner(f))
        shown.clear()
        data, meta = shell.display_formatter.format(fig)
        assert (data, meta) == ({}, {}), "the bare PNG was shown as well"
        (out,) = shown
        assert set(out) == {"text/html", "text/plain"}
        assert out["text/plain"] == "3D view, seen from elevation 22°, azimuth -58°: " \
            "airplane turned 90° about (0.00, 0.00, 1.00)"
        assert 'src="data:image/png;base64,iVBOR' in out["text/html"]
        assert len(calls) == 1, f"the PNG was drawn {len(calls)} times"
    finally:
        InteractiveShell.clear_instance()


def _figure_outputs(path):
    nb = json.loads(path.read_text())
    for i, cell in enumerate(nb["cells"]):
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            if "image/png" in data or "".join(data.get("text/html", "")).startswith("<img"):
                yield i, out


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_committed_figures_carry_their_description(path):
    for i, out in _figure_outputs(path):
        data = out["data"]
        where = f"{path.name} cell {i}"
        assert "image/png" not in data, f"{where}: a bare image/png (JupyterLab reads no alt)"
        words = "".join(data.get("text/plain", ""))
        assert not words.startswith("<Figure"), f"{where}: no description ({words})"
        assert re.match(r"(“[^”]*”\. )?(3D view|plot|\d+ panels\.)", words), f"{where}: {words}"
        page = "".join(data["text/html"])
        m = re.match(r'<img alt="([^"]+)"( width="\d+" height="\d+")? src="data:image/png;base64,'
                     r'[A-Za-z0-9+/=]{1000,}">$', page)
        assert m and html.unescape(m.group(1)) == words, f"{where}: alt is not the description"
    if path.parent.name == "notebooks":
        assert any(True for _ in _figure_outputs(path)) or "plot." not in path.read_text(), path
