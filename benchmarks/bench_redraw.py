"""How long does a matplotlib explorer take to redraw, with rotlab's PNG encoder or Pillow's?

``renderer="matplotlib"`` draws every explorer as a PNG in the kernel: a control moves, the
explorer recomputes, :class:`rotlab.plot.LiveFigure` re-draws the moving artists (blitting)
and encodes the canvas as a PNG for an ``ipywidgets.Image``. The encoder is
:func:`rotlab.plot.encode_png` (no row filter, one zlib stream); the question of issue 17
was whether Pillow, which matplotlib already depends on, could write that PNG instead
without making a redraw more than 10 % slower.

For every explorer of :mod:`rotlab.widgets` (and the two widgets of notebooks 1 and 2)
with ``renderer="matplotlib"`` at the default dpi, this script moves the explorer's first
slider step by step and times each whole redraw (``slider.value = v`` until the PNG is
set: recompute, draw, encode), alternating blocks of redraws with the two encoders in the
same process, so that both see the same machine load. It prints, per explorer, the
median redraw with each encoder, their ratio (Pillow / rotlab), the median encode alone,
and the PNG sizes. No assertion: the numbers go into ``encode_png``'s docstring.

Run from the repository root (one at a time on a shared machine)::

    .venv/bin/python benchmarks/bench_redraw.py [--rounds 12] [--block 10] [--only euler]
"""

from __future__ import annotations

import argparse
import io
import statistics
import time

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

import rotlab  # noqa: E402
from rotlab import plot, widgets  # noqa: E402

CASES = {
    "basic_rotation_explorer": lambda: widgets.basic_rotation_explorer(renderer="matplotlib"),
    "euler_explorer": lambda: widgets.euler_explorer(renderer="matplotlib"),
    "camera_explorer": lambda: widgets.camera_explorer(renderer="matplotlib"),
    "axis_angle_explorer": lambda: widgets.axis_angle_explorer(renderer="matplotlib"),
    "quaternion_explorer": lambda: widgets.quaternion_explorer(renderer="matplotlib"),
    "slerp_explorer": lambda: widgets.slerp_explorer(renderer="matplotlib"),
    "interpolation_explorer": lambda: widgets.interpolation_explorer(renderer="matplotlib"),
    "keyframe_player": lambda: widgets.keyframe_player(np.eye(3), rotlab.rz(150, degrees=True),
                                                       renderer="matplotlib"),
    "rotation_or_reflection_explorer":
        lambda: widgets.rotation_or_reflection_explorer(renderer="matplotlib"),
}


def pillow_png(rgba, compress_level=2):
    """The same picture written by Pillow: RGBA buffer -> RGB image -> PNG (its row filters)."""
    arr = np.asarray(rgba)
    image = Image.frombuffer("RGBA", (arr.shape[1], arr.shape[0]), arr, "raw", "RGBA", 0, 1)
    out = io.BytesIO()
    image.convert("RGB").save(out, format="PNG", compress_level=compress_level)
    return out.getvalue()


ENCODERS = {"rotlab": plot.encode_png, "pillow": pillow_png}


def _use(live, encode):
    live._encode = lambda: encode(live.figure.canvas.buffer_rgba(), live.compress_level)


def _first_slider(w):
    for c in w.controls.values():
        if c.__class__.__name__ == "FloatSlider":
            return c
    raise LookupError(f"{w.name}: no slider")


def measure(make, rounds, block):
    w = make()
    slider = _first_slider(w)
    lo, hi, step = slider.min, slider.max, slider.step
    values = np.arange(lo + step, hi, step)
    times = {name: [] for name in ENCODERS}
    i = 0
    for _ in range(rounds):
        for name, encode in ENCODERS.items():
            _use(w.live, encode)
            for _ in range(block):
                v = float(values[i % len(values)])
                i += 1
                n = w.redraw_count
                t0 = time.perf_counter()
                slider.value = v
                dt = time.perf_counter() - t0
                assert w.redraw_count == n + 1, "the slider did not redraw once"
                times[name].append(dt)
    encode_ms, sizes = {}, {}
    buf = w.live.figure.canvas.buffer_rgba()
    for name, encode in ENCODERS.items():
        ts = []
        for _ in range(5 * block):
            t0 = time.perf_counter()
            png = encode(buf, w.live.compress_level)
            ts.append(time.perf_counter() - t0)
        encode_ms[name] = 1e3 * statistics.median(ts)
        sizes[name] = len(png)
    a, b = (np.asarray(Image.open(io.BytesIO(ENCODERS[k](buf)))) for k in ENCODERS)
    assert np.array_equal(a, b), "the two encoders wrote different pictures"
    redraw_ms = {k: 1e3 * statistics.median(v) for k, v in times.items()}
    return redraw_ms, encode_ms, sizes, w.live.size


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=12, help="alternations of the two encoders")
    ap.add_argument("--block", type=int, default=10, help="redraws per encoder per round")
    ap.add_argument("--only", default="", help="only explorers whose name contains this")
    args = ap.parse_args(argv)
    print(f"matplotlib renderer, dpi {widgets.DEFAULT_DPI}: median of "
          f"{args.rounds * args.block} slider redraws per encoder (alternating blocks of "
          f"{args.block}); encode: the PNG alone")
    print(f"{'widget':32s} {'pixels':>9s} {'rotlab ms':>9s} {'pillow ms':>9s} {'ratio':>6s}"
          f" {'enc rotlab':>10s} {'enc pillow':>10s} {'kB rotlab':>9s} {'kB pillow':>9s}")
    ratios = []
    for name, make in CASES.items():
        if args.only and args.only not in name:
            continue
        redraw, enc, size, (pw, ph) = measure(make, args.rounds, args.block)
        ratio = redraw["pillow"] / redraw["rotlab"]
        ratios.append(ratio)
        print(f"{name:32s} {f'{pw}x{ph}':>9s} {redraw['rotlab']:9.1f} {redraw['pillow']:9.1f}"
              f" {ratio:6.2f} {enc['rotlab']:10.1f} {enc['pillow']:10.1f}"
              f" {size['rotlab'] / 1e3:9.1f} {size['pillow'] / 1e3:9.1f}")
    if ratios:
        print(f"median ratio pillow / rotlab over the explorers: {statistics.median(ratios):.2f}"
              f" (range {min(ratios):.2f}-{max(ratios):.2f})")


if __name__ == "__main__":
    main()
