"""Drawings and sliders for the complex plane (chapters 1–3 of the book, article §2–4).

Every point drawn here is computed by :mod:`quatbook.complex_plane`; this module
only decides where the ink goes. It holds

* matplotlib figures: :func:`operations_figure` (§2), :func:`powers_of_i_figure` (§3),
  :func:`quarter_turns_figure` (§4, eq. 16–20), each at most :data:`~quatbook.plots.style.WIDTH`
  inches wide with no text under :data:`~quatbook.plots.style.SMALLEST_PT` points, so that a phone
  can read them;
The figures a reader grabs (z₁ and z₂, the powers of i, the rotor of §4.1) are the explorables of
:mod:`quatbook.explorables.plane`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from quatbook import complex_plane as cp

from .style import SMALLEST_PT, WIDTH

#: Colours used consistently in Part I.
BLUE, ORANGE, GREEN, RED, GREY = "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#7f7f7f"


def xy(z) -> tuple[float, float]:
    """The point (a, b) of the complex number a + bi, as two floats."""
    c = cp.as_complex_number(z)
    return float(c.re), float(c.im)


def setup_plane(ax, limit: float = 3.0, title: str | None = None) -> None:
    """Draw the real and imaginary axes on ``ax`` with equal scales, from −limit to limit."""
    ax.axhline(0, color="black", lw=0.8, zorder=0)
    ax.axvline(0, color="black", lw=0.8, zorder=0)
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_aspect("equal")
    ax.grid(True, color="#dddddd", lw=0.6)
    ax.set_xlabel("real part", fontsize=SMALLEST_PT)
    ax.set_ylabel("imaginary part", fontsize=SMALLEST_PT)
    ax.tick_params(labelsize=SMALLEST_PT)
    if title:
        ax.set_title(title, fontsize=10)


def arrow(ax, z, start=0, color=BLUE, label: str | None = None, offset=(6, 6), fontsize: float = 10) -> None:
    """An arrow from ``start`` to ``z`` (both complex numbers), with an optional label at the tip."""
    x0, y0 = xy(start)
    x1, y1 = xy(z)
    ax.annotate("", xy=(x1, y1), xytext=(x0, y0),
                arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.6, "shrinkA": 0, "shrinkB": 0})
    if label:
        ax.annotate(label, (x1, y1), textcoords="offset points", xytext=offset, color=color, fontsize=fontsize)


def operations_figure(z1=cp.ComplexNumber(3, 1), z2=cp.ComplexNumber(1, 2)) -> Figure:
    """Four pictures of §2: the sum (eq. 5), a scalar multiple (eq. 7), the conjugate (eq. 10), |z| (eq. 12).

    Two by two, with short titles (the caption says what each shows) and the axes labelled on the
    outside only, so that the four fit the width of a phone.

    Parameters
    ----------
    z1, z2 : complex-like
        The two numbers drawn (a ComplexNumber, a Python complex or a pair).
    """
    z1, z2 = cp.as_complex_number(z1), cp.as_complex_number(z2)
    fig = Figure(figsize=(WIDTH, 4.5), layout="constrained")
    axes = fig.subplots(2, 2, sharex=True, sharey=True)
    limit = 1.2 * max(float(cp.absolute(cp.add(z1, z2))), 1.5 * float(cp.absolute(z1)), 2.5)

    ax = axes[0, 0]
    setup_plane(ax, limit, "sum (eq. 5)")
    total = cp.add(z1, z2)
    arrow(ax, z1, color=BLUE, label="$z_1$")
    arrow(ax, z2, color=ORANGE, label="$z_2$")
    arrow(ax, total, start=z1, color=ORANGE)
    arrow(ax, total, start=z2, color=BLUE)
    arrow(ax, total, color=GREEN, label="$z_1+z_2$", offset=(-40, 6))

    ax = axes[0, 1]
    setup_plane(ax, limit, "scalar multiple (eq. 7)")
    arrow(ax, cp.scale(1.5, z1), color=GREEN, label=r"$1.5\,z_1$", offset=(-10, 8))
    arrow(ax, z1, color=BLUE, label="$z_1$", offset=(6, -12))
    arrow(ax, cp.scale(-1, z1), color=RED, label="$-z_1$", offset=(-20, -14))

    ax = axes[1, 0]
    setup_plane(ax, limit, "conjugate (eq. 10)")
    arrow(ax, z2, color=ORANGE, label="$z_2$")
    arrow(ax, cp.conjugate(z2), color=RED, label="$z_2^*$")
    x, y = xy(z2)
    ax.plot([x, x], [y, -y], ls=":", color=GREY)

    ax = axes[1, 1]
    r = float(cp.absolute(z1))
    setup_plane(ax, limit, "absolute value (eq. 12)")
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(r * np.cos(t), r * np.sin(t), color=GREY, lw=1, ls="--")
    arrow(ax, z1, color=BLUE, label="$z_1$", offset=(-14, 4))
    ax.text(0, r + 0.3, f"$|z_1| = {r:.3f}$", ha="center", va="bottom", color=BLUE, fontsize=SMALLEST_PT)
    x, y = xy(z1)
    ax.plot([x, x], [0, y], color=BLUE, lw=0.8, ls=":")
    ax.annotate(f"a = {x:g}", (x / 2, 0), textcoords="offset points", xytext=(0, -12), ha="center", fontsize=SMALLEST_PT)
    ax.annotate(f"b = {y:g}", (x, y / 2), textcoords="offset points", xytext=(5, -3), fontsize=SMALLEST_PT)
    for ax in axes.flat:
        ax.label_outer()  # axis labels and tick numbers on the outer edges only
    return fig


def format_complex(z, digits: int = 3) -> str:
    """a + bi as text, e.g. '2 + i', '−1 + 2i', '1 − 2i', '0.5 − 0.866i' (−0 shown as 0)."""
    a, b = (round(v, digits) + 0.0 for v in xy(z))
    num = lambda v: f"{v:.{digits}f}".rstrip("0").rstrip(".")
    if b == 0:
        return num(a).replace("-", "−")
    im = "i" if abs(b) == 1 else f"{num(abs(b))}i"
    if a == 0:
        return ("−" if b < 0 else "") + im
    return f"{num(a)} {'−' if b < 0 else '+'} {im}".replace("-", "−")


def _exponent_label(exponents) -> str:
    """'n = 1, −3, 5': the exponents as plain numbers (superscripts would be too small on a phone)."""
    return "n = " + ", ".join(str(n).replace("-", "−") for n in exponents)


def powers_of_i_figure(n_min: int = -8, n_max: int = 8) -> Figure:
    """iⁿ for n_min ≤ n ≤ n_max (eq. 14–15): where the powers land, and the period-4 wave they make.

    Top: the four values 1, i, −1, −i on the unit circle, each labelled with the
    exponents that land on it, and the quarter turns that multiplying by i makes.
    Below: the real and imaginary parts of iⁿ against n. (One above the other, not side
    by side, so that both fit the width of a phone.)
    """
    if n_min > n_max:
        raise ValueError(f"n_min ({n_min}) must not exceed n_max ({n_max}).")
    exponents = list(range(n_min, n_max + 1))
    values = [cp.power_of_i(n) for n in exponents]
    fig = Figure(figsize=(WIDTH, 6.2), layout="constrained")
    left, right = fig.subplots(2, 1, height_ratios=[1.2, 1])

    setup_plane(left, 1.6, "where $i^n$ lands")
    left.set_xlim(-2.7, 2.7)  # wider than tall: room for the labels beside 1 and −1
    t = np.linspace(0, 2 * np.pi, 200)
    left.plot(np.cos(t), np.sin(t), color=GREY, lw=0.8, ls="--")
    landing = {}
    for n, v in zip(exponents, values):
        landing.setdefault(xy(v), []).append(n)
    offsets = {(1.0, 0.0): (0.12, 0.12), (0.0, 1.0): (0.1, 0.15), (-1.0, 0.0): (-0.1, 0.12), (0.0, -1.0): (0.1, -0.25)}
    for (x, y), ns in landing.items():
        left.plot(x, y, "o", color=BLUE, ms=7)
        dx, dy = offsets.get((x, y), (0.1, 0.1))
        shown = sorted(ns, key=abs)[:5]
        left.text(x + dx, y + dy, _exponent_label(shown), fontsize=SMALLEST_PT, ha="left" if dx > 0 else "right")
    for start in range(4):  # the quarter turn from iⁿ to iⁿ⁺¹, computed by the core
        a = np.pi / 2 * start + 0.2
        b = np.pi / 2 * (start + 1) - 0.2
        s = np.linspace(a, b, 30)
        left.plot(0.8 * np.cos(s), 0.8 * np.sin(s), color=ORANGE, lw=1.2)
        left.annotate("", xy=(0.8 * np.cos(b), 0.8 * np.sin(b)), xytext=(0.8 * np.cos(b - 0.05), 0.8 * np.sin(b - 0.05)),
                      arrowprops={"arrowstyle": "-|>", "color": ORANGE})
    left.text(0, 0, "× i\n(90° turn)", ha="center", va="center", fontsize=SMALLEST_PT, color=ORANGE)

    re = [float(v.re) for v in values]
    im = [float(v.im) for v in values]
    right.axhline(0, color="black", lw=0.8)
    right.plot(exponents, re, "o-", color=BLUE, label="real part of $i^n$")
    right.plot(exponents, im, "s--", color=RED, label="imaginary part of $i^n$")
    for start in range(n_min - n_min % 4, n_max + 1, 4):
        right.axvspan(start - 0.5, start + 3.5, color="#f3f3f3" if (start // 4) % 2 else "white", zorder=0)
    right.set_xlim(n_min - 0.5, n_max + 0.5)
    right.set_ylim(-1.4, 1.6)
    right.set_xticks(exponents)
    right.set_xlabel("exponent n", fontsize=9)
    right.set_title("the pattern repeats every 4 steps (shaded blocks)", fontsize=10)
    right.legend(loc="upper center", fontsize=SMALLEST_PT, ncols=2, handlelength=1.5, columnspacing=1)
    right.tick_params(labelsize=SMALLEST_PT)
    return fig


def quarter_turns(p=cp.ComplexNumber(2, 1), turns: int = 4) -> list[cp.ComplexNumber]:
    """p, p i, p i², … : the points of eq. 16–20, each found by multiplying the last one by i."""
    points = [cp.as_complex_number(p)]
    for _ in range(turns):
        points.append(cp.multiply(points[-1], cp.I_UNIT))
    return points


def quarter_turns_figure(p=cp.ComplexNumber(2, 1)) -> Figure:
    """The article's walk p → q → r → s → t = p (eq. 16–20), each step a multiplication by i."""
    points = quarter_turns(p, 4)
    names = ["p", "q", "r", "s", "t"]
    fig = Figure(figsize=(WIDTH, WIDTH), layout="constrained")
    ax = fig.subplots()
    r = float(cp.absolute(points[0]))
    setup_plane(ax, 1.5 * r + 0.3, "multiplying by i, four times")
    t = np.linspace(0, 2 * np.pi, 300)
    ax.plot(r * np.cos(t), r * np.sin(t), color=GREY, lw=0.8, ls="--")
    for n, (z, name) in enumerate(zip(points[:4], names)):
        x, y = xy(z)
        arrow(ax, z, color=BLUE)
        label = f"${name}$ = {format_complex(z)}"
        if n == 0:
            label += "\n(= $t$)"
        ax.annotate(label, (x, y), textcoords="offset points", xytext=(8 if x >= 0 else -8, 6 if y >= 0 else -14),
                    ha="left" if x >= 0 else "right", fontsize=10, color=BLUE)
    for a, b in zip(points[:-1], points[1:]):  # a quarter arc from each point to the next
        start, end = np.angle(cp.to_python_complex(a)), np.angle(cp.to_python_complex(b))
        end = start + (end - start) % (2 * np.pi)
        s = np.linspace(start + 0.12, end - 0.12, 40)
        ax.plot(0.55 * r * np.cos(s), 0.55 * r * np.sin(s), color=ORANGE, lw=1.2)
        ax.annotate("", xy=(0.55 * r * np.cos(s[-1]), 0.55 * r * np.sin(s[-1])),
                    xytext=(0.55 * r * np.cos(s[-2]), 0.55 * r * np.sin(s[-2])),
                    arrowprops={"arrowstyle": "-|>", "color": ORANGE})
        mid = (s[0] + s[-1]) / 2
        ax.text(0.38 * r * np.cos(mid), 0.38 * r * np.sin(mid), "×i", color=ORANGE, ha="center", va="center", fontsize=10)
    return fig


