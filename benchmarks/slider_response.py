"""Time every live notebook slider: the work done per slider move, figure redrawn.

Run:   python3 benchmarks/slider_response.py            (all sliders, 25 positions per control)
       python3 benchmarks/slider_response.py --profile  (also profile the slowest slider)

The sliders are the :class:`quatbook.plots.interactive.LiveSlider` objects of the registry
``quatbook.plots.SLIDERS``, which gathers every chapter module's. One move does what
:func:`quatbook.plots.interactive.live_widget` does when a slider's value changes:

1. ``slider.draw(fig, **values)`` on the same figure as the move before — the core's
   maths and the matplotlib drawing. live_widget does not clear the figure: each draw
   function builds its axes on the first call and afterwards only redraws what moves
   (``quatbook.plots.interactive.reuse_figure``);
2. render the figure to PNG with ``quatbook.plots.interactive.render_png`` (one plain
   ``savefig``), the bytes that live_widget puts in its ``ipywidgets.Image``.

For comparison the script also times step 3 done the way ``display(fig)`` does it
under the inline backend (``print_figure(fig, "png", bbox_inches="tight")``, which
lays the figure out twice): that is what live_widget did before it used render_png
(column ``inline ms``: draw + that PNG). Column ``re-PNG ms`` renders the same figure
a second time, nothing changed: the floor of a move at this figure size and dpi.
Column ``fresh ms`` is the move as it was before the figure was reused: ``fig.clear()``,
draw (building every axes again), PNG.

The figure has the size the book's notebook cell gives it (read from the
``live_widget(..., figsize=...)`` calls in ``book/*.md``; (6, 4) otherwise). Each
control is swept over its range with the others at their initial values, and the
extremes (``slider.extremes()``: each control at its minimum and maximum) are added. The first move of each
slider is a warm-up (font and artist caches) and is not counted. What the browser
and the widget protocol add on top (sending ~50 kB of PNG to the page) is not
measured here. Goal: under 50 ms per move.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import os
import pstats
import re
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _machine import header  # noqa: E402

import quatbook.plots  # noqa: E402
from IPython.core.pylabtools import print_figure  # noqa: E402
from quatbook.plots.interactive import LiveSlider  # noqa: E402

try:
    from quatbook.plots.interactive import render_png  # noqa: E402
except ImportError:  # an older quatbook: live_widget displayed the figure inline
    render_png = None


def inline_png(fig):
    """What ``display(fig)`` renders under the inline backend."""
    return print_figure(fig, "png", bbox_inches="tight")

GOAL_MS = 50.0
BOOK = Path(__file__).resolve().parent.parent / "book"


def discover_sliders():
    """Every live slider of the book, from the registry quatbook.plots.SLIDERS: {name: (module, slider)}."""
    return {name: (slider.draw.__module__, slider) for name, slider in quatbook.plots.SLIDERS.items()}


def book_figsizes():
    """{slider name: figsize} from the ``live_widget(...SLIDERS["name"], figsize=(w, h))`` cells of the book."""
    sizes = {}
    pattern = re.compile(r'live_widget\(\s*[\w.]*SLIDERS\[["\']([\w-]+)["\']\]\s*(?:,\s*figsize\s*=\s*\(([^)]*)\))?')
    for chapter in sorted(BOOK.glob("*.md")):
        for name, size in pattern.findall(chapter.read_text(encoding="utf-8")):
            if size:
                sizes[name] = tuple(float(v) for v in size.split(","))
    return sizes


def positions(slider: LiveSlider, per_control: int):
    """Slider values to visit: each control swept over its range (others at rest), then the extremes."""
    rest = {arg: initial for arg, (_lo, _hi, _step, initial) in slider.controls.items()}
    moves = [dict(rest)]  # the warm-up draw
    for arg, (lo, hi, step, _initial) in slider.controls.items():
        for value in np.linspace(lo, hi, per_control):
            value = lo + round((value - lo) / step) * step  # a value the slider can take
            moves.append(dict(rest, **{arg: float(min(max(value, lo), hi))}))
    moves += slider.extremes()
    return moves


def one_move(fig, slider, values, render, clear=False):
    """Draw (on the figure as the last move left it, or cleared); render PNG. Returns (draw s, render s, PNG bytes)."""
    start = time.perf_counter()
    if clear:
        fig.clear()
    slider.draw(fig, **values)
    drawn = time.perf_counter()
    png = render(fig)
    done = time.perf_counter()
    return drawn - start, done - drawn, len(png or b"")


def time_slider(slider, figsize, per_control):
    fig = plt.figure(figsize=figsize)
    moves = positions(slider, per_control)
    one_move(fig, slider, moves[0], RENDER)  # warm-up
    draw, render, size, inline, again, fresh = [], [], [], [], [], []
    for values in moves[1:]:
        d, r, n = one_move(fig, slider, values, RENDER)
        draw.append(d)
        render.append(r)
        size.append(n)
        start = time.perf_counter()
        RENDER(fig)  # the same figure once more: its axes and ticks already exist
        again.append(time.perf_counter() - start)
        if RENDER is not inline_png:
            start = time.perf_counter()
            inline_png(fig)  # the same picture, rendered as display(fig) would
            inline.append(time.perf_counter() - start)
    for values in moves[1:]:  # the same moves with the figure cleared every time (the axes built again)
        d, r, _n = one_move(fig, slider, values, RENDER, clear=True)
        fresh.append(d + r)
    plt.close(fig)
    total = np.array(draw) + np.array(render)
    return {
        "moves": len(total),
        "median": np.median(total) * 1e3,
        "max": total.max() * 1e3,
        "draw": np.median(draw) * 1e3,
        "render": np.median(render) * 1e3,
        "inline": (np.median(np.array(draw) + np.array(inline)) * 1e3) if inline else float("nan"),
        "png_kb": np.median(size) / 1024,
        "again": np.median(again) * 1e3,
        "fresh": np.median(fresh) * 1e3,
        "worst": moves[1:][int(total.argmax())],
    }


RENDER = render_png or inline_png


CATEGORIES = (  # (name, test on a cProfile entry's file and function); the first match counts
    ("core maths", lambda f, n: "/quatbook/" in f and "/plots/" not in f),
    ("plots module", lambda f, n: "/quatbook/plots/" in f),
    ("text and fonts", lambda f, n: "ft2font" in n or any(k in f for k in ("/matplotlib/text", "font_manager",
                                                                          "mathtext", "textpath"))
                                    or "draw_text" in n),
    ("PNG encoding", lambda f, n: "ImagingEncoder" in n or "/PIL/" in f),
    ("3D axes", lambda f, n: "mplot3d" in f),
    ("ticks and axes", lambda f, n: any(k in f for k in ("/matplotlib/axis.py", "/matplotlib/ticker", "/axes/_base",
                                                         "/matplotlib/spines"))),
    ("other matplotlib", lambda f, n: "/matplotlib/" in f or "matplotlib" in n),
)


def profile_slider(slider, figsize, moves=10):
    """cProfile of a few moves of one slider: (share of own time per category, pstats.Stats)."""
    fig = plt.figure(figsize=figsize)
    values = positions(slider, moves)
    one_move(fig, slider, values[0], RENDER)
    profiler = cProfile.Profile()
    profiler.enable()
    for v in values[1 : moves + 1]:
        one_move(fig, slider, v, RENDER)
    profiler.disable()
    plt.close(fig)
    stats = pstats.Stats(profiler, stream=io.StringIO())
    shares = {name: 0.0 for name, _ in CATEGORIES}
    shares["numpy, python, other"] = 0.0
    for (filename, _line, function), (_cc, _nc, own, _cum, _callers) in stats.stats.items():
        for name, test in CATEGORIES:
            if test(filename, function):
                shares[name] += own
                break
        else:
            shares["numpy, python, other"] += own
    total = sum(shares.values()) or 1.0
    return {name: value / total for name, value in shares.items()}, stats


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--per-control", type=int, default=15, help="positions per control in the sweep")
    parser.add_argument("--profile", action="store_true", help="profile the slowest slider (and any over the goal)")
    parser.add_argument("--only", nargs="*", help="slider names to time (default: all)")
    args = parser.parse_args(argv)

    print(header("Live notebook sliders: time per move (draw on the reused figure, render PNG)",
                 {"matplotlib": f"{matplotlib.__version__} (Agg, as the inline backend; figure.dpi "
                                f"{plt.rcParams['figure.dpi']:g})"}))
    sliders = discover_sliders()
    sizes = book_figsizes()
    if args.only:
        sliders = {k: v for k, v in sliders.items() if k in args.only}
    print(f"\nFound {len(sliders)} sliders in quatbook.plots: {', '.join(sliders)}")
    print(f"PNG rendered by {RENDER.__module__}.{RENDER.__name__}; 'inline' = the same move with "
          "display(fig)'s tight-bbox PNG instead.\n")
    print(f"{'slider':<15} {'module':<29} {'figsize':<11} {'moves':>5} {'median ms':>10} {'max ms':>8} "
          f"{'draw ms':>8} {'PNG ms':>7} {'PNG kB':>7} {'inline ms':>10} {'re-PNG ms':>10} {'fresh ms':>9}  goal (median and max < 50 ms)")
    results = {}
    for name, (module, slider) in sliders.items():
        figsize = sizes.get(name, (6, 4))
        r = results[name] = time_slider(slider, figsize, args.per_control)
        verdict = "met" if r["max"] < GOAL_MS else ("median met, max MISSES" if r["median"] < GOAL_MS else "MISS")
        print(f"{name:<15} {module:<29} {str(figsize):<11} {r['moves']:>5} {r['median']:>10.1f} {r['max']:>8.1f} "
              f"{r['draw']:>8.1f} {r['render']:>7.1f} {r['png_kb']:>7.0f} {r['inline']:>10.1f} {r['again']:>10.1f} {r['fresh']:>9.1f}  {verdict}")
    misses = [n for n, r in results.items() if r["median"] >= GOAL_MS]
    print(f"\n{len(results) - len(misses)} of {len(results)} sliders have a median move under {GOAL_MS:g} ms; "
          f"{sum(r['max'] < GOAL_MS for r in results.values())} have every move under it.")
    for name, r in results.items():
        if r["max"] >= GOAL_MS:
            print(f"  slowest move of {name}: {r['max']:.1f} ms at {r['worst']}")
    if args.profile and results:
        targets = misses or [max(results, key=lambda n: results[n]["median"])]
        print("\n## What bounds each move: share of the profiled time (cProfile, own time, 10 moves)\n")
        names = [name for name, _ in CATEGORIES] + ["numpy, python, other"]
        print(f"{'slider':<15} " + " ".join(f"{n:>14}" for n in names))
        profiles = {}
        for name in targets:
            shares, profiles[name] = profile_slider(sliders[name][1], sizes.get(name, (6, 4)))
            print(f"{name:<15} " + " ".join(f"{shares[n]:>13.0%} " for n in names))
        slowest = max(targets, key=lambda n: results[n]["median"])
        out = io.StringIO()
        profiles[slowest].stream = out
        profiles[slowest].sort_stats("cumulative").print_stats(22)
        print(f"\n## Profile of the slowest, '{slowest}', by cumulative time\n")
        print("\n".join(line for line in out.getvalue().splitlines() if line.strip())[:6000])


if __name__ == "__main__":
    main()
