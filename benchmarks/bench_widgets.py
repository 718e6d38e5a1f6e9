"""How fast do the explorers of ``rotlab.widgets`` redraw?

For each explorer this script sets its main control to a new value again and again and
measures the median time from the assignment to the finished redraw (new PNG bytes in the
``ipywidgets.Image``: the observer runs synchronously, so the assignment returns only when
the image is ready). Beside it, matplotlib's own floor: the time to render one empty 3D
axes in a figure of the same size and dpi to PNG (``fig.savefig``, what the inline backend
does for every figure). For the two- and three-panel explorers the floor of the same number
of empty 3D axes is shown too. Goal: each explorer within 1.5x of the one-axes floor.

Run from the repository root::

    MPLBACKEND=Agg .venv/bin/python benchmarks/bench_widgets.py [--repeat 25] [--no-blit]

``--no-blit`` also times every explorer with full canvas redraws (artists still updated in
place), to show what the cached background saves.
"""

from __future__ import annotations

import argparse
import io
import statistics
import time

import matplotlib

matplotlib.use("Agg")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from rotlab import widgets  # noqa: E402

# explorer, the control that is dragged, and the value it gets at step i (never twice in a row)
CASES = [
    ("basic_rotation_explorer", "angle", lambda i: -90 + (i * 7) % 180),
    ("euler_explorer", "beta", lambda i: -80 + (i * 7) % 160),
    ("camera_explorer", "p", lambda i: -80 + (i * 7) % 160),
    ("axis_angle_explorer", "angle", lambda i: -170 + (i * 11) % 340),
    ("quaternion_explorer", "angle", lambda i: -350 + (i * 13) % 700),
    ("slerp_explorer", "t", lambda i: ((i * 7) % 100) / 100),
    ("interpolation_explorer", "t", lambda i: ((i * 7) % 100) / 100),
]


def empty_figure(figsize, dpi, naxes):
    """A figure of ``naxes`` empty 3D axes and a function rendering it to PNG bytes."""
    fig = Figure(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    for k in range(naxes):
        fig.add_subplot(1, naxes, k + 1, projection="3d")

    def render(_):
        buf = io.BytesIO()
        fig.savefig(buf, format="png")

    render(0)
    return render


def interleaved_medians(fns, repeat):
    """Median ms of each function, timed in turn (so that machine load hits all alike)."""
    times = [[] for _ in fns]
    for i in range(repeat):
        for fn, out in zip(fns, times):
            t0 = time.perf_counter()
            fn(i)
            out.append(time.perf_counter() - t0)
    return [1e3 * statistics.median(t) for t in times]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=25)
    parser.add_argument("--no-blit", action="store_true",
                        help="also time full canvas redraws")
    args = parser.parse_args(argv)

    header = (f"{'explorer':<24} {'control':<8} {'pixels':>9} {'redraw ms':>10} "
              f"{'floor ms':>9} {'ratio':>6} {'floor_n ms':>10} {'ratio_n':>7}")
    if args.no_blit:
        header += f" {'no-blit ms':>10}"
    print(header)
    print("-" * len(header))
    worst = 0.0
    for name, control, values in CASES:
        w = getattr(widgets, name)()
        fig = w.figure
        naxes = len(fig.axes)
        slider = w.controls[control]
        start = w.redraw_count

        def move(i, slider=slider, values=values):
            slider.value = values(i)

        move(0)
        move(1)      # warm up (the first blit caches the background)
        size = tuple(fig.get_size_inches())
        floors = [empty_figure(size, fig.dpi, 1)]
        if naxes > 1:
            floors.append(empty_figure(size, fig.dpi, naxes))
        t, floor1, *rest = interleaved_medians([move] + floors, args.repeat)
        floorn = rest[0] if rest else floor1
        assert w.redraw_count - start == args.repeat + 2, "every move must redraw once"
        wpx, hpx = w.live.size
        line = (f"{name:<24} {control:<8} {f'{wpx}x{hpx}':>9} {t:>10.1f} {floor1:>9.1f} "
                f"{t / floor1:>6.2f} {floorn:>10.1f} {t / floorn:>7.2f}")
        if args.no_blit:
            w.live.set_blit(False)
            t_full = interleaved_medians([move], max(5, args.repeat // 3))[0]
            w.live.set_blit(True)
            line += f" {t_full:>10.1f}"
        print(line, flush=True)
        worst = max(worst, t / floor1)
    ref = interleaved_medians([empty_figure((5, 5), 72, 1)], args.repeat)[0]
    print(f"\nreference: one empty 3D axes, 5x5 inch at 72 dpi: {ref:.1f} ms")
    print(f"\nworst ratio to the one-axes floor: {worst:.2f} (goal <= 1.5)")


if __name__ == "__main__":
    main()
