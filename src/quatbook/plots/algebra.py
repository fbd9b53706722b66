"""Drawings and sliders for quaternion algebra (the introduction and chapter 4, article §1 and §5).

Every product shown here is computed by :class:`quatbook.Quaternion`. The module holds

* :func:`units_table` and :func:`multiplication_table_figure`: Hamilton's table of
  1, i, j, k (eq. 25–26) above the cycle i → j → k that the cross product shares (eq. 27),
  drawn narrow enough for a phone (:mod:`quatbook.plots.style`);
* :func:`polar_quaternion`, the quaternion cos α + sin α û of chapter 4's figure pq next to qp
  (the explorable :class:`quatbook.explorables.space.ProductOrderExplorable`).
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from quatbook import ONE, I, J, K, Quaternion

from .style import SMALLEST_PT, WIDTH

BLUE, ORANGE, GREY = "#1f77b4", "#ff7f0e", "#7f7f7f"

UNITS = {"1": ONE, "i": I, "j": J, "k": K}


def unit_name(q: Quaternion) -> str:
    """The name '1', '−1', 'i', '−i', … of ± a quaternion unit.

    Raises
    ------
    ValueError
        If q is not ± one of 1, i, j, k.
    """
    for name, unit in UNITS.items():
        if q == unit:
            return name
        if q == -unit:
            return "−" + name
    raise ValueError(f"{q!r} is not ±1, ±i, ±j or ±k.")


def units_table() -> list[list[str]]:
    """Hamilton's multiplication table: row a, column b holds the name of the product a b (eq. 25–26)."""
    return [[unit_name(a * b) for b in UNITS.values()] for a in UNITS.values()]


def draw_cycle(ax, labels=("i", "j", "k"), title: str | None = None,
               note: str | None = "with the arrows: +\nagainst them: −") -> None:
    """The circle i → j → k → i: going with the arrows gives +, against them − (eq. 26–27).

    ``note`` is written inside the circle (None: nothing, e.g. when a small circle has no room).
    """
    angles = np.radians([90, 330, 210])
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-1.5, 1.6)
    ax.set_aspect("equal")
    ax.axis("off")
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(np.cos(t), np.sin(t), color=GREY, lw=1)
    for a, name in zip(angles, labels):
        ax.plot(np.cos(a), np.sin(a), "o", ms=26, color="white", mec=BLUE, mew=2)
        ax.text(np.cos(a), np.sin(a), name, ha="center", va="center", fontsize=14, color=BLUE, fontweight="bold")
    for a in angles:  # clockwise arrows from each unit to the next
        b = a - np.radians(60)
        ax.annotate("", xy=(np.cos(b - 0.05), np.sin(b - 0.05)), xytext=(np.cos(b + 0.05), np.sin(b + 0.05)),
                    arrowprops={"arrowstyle": "-|>", "color": ORANGE, "lw": 2, "mutation_scale": 18})
    if note:
        ax.text(0, 0.05, note, ha="center", va="center", fontsize=SMALLEST_PT)
    if title:
        ax.set_title(title, fontsize=10)


def cycle_figure() -> Figure:
    """Hamilton's rule as a picture: the cycle i → j → k → i (eq. 1 and eq. 26), with the products checked by the core."""
    fig = Figure(figsize=(4.2, 4.0), layout="constrained")
    ax = fig.subplots()
    names = {(a, b): unit_name(UNITS[a] * UNITS[b]) for a in "ijk" for b in "ijk" if a != b}
    draw_cycle(ax, ("i", "j", "k"),
               f"ij = {names['i', 'j']}, jk = {names['j', 'k']}, ki = {names['k', 'i']};  "
               f"ji = {names['j', 'i']}, kj = {names['k', 'j']}, ik = {names['i', 'k']}")
    return fig


def multiplication_table_figure() -> Figure:
    """Hamilton's table (computed by the core, eq. 25–26) above the cycle it shares with × (eq. 27).

    The table spans the width; the two cycles, for i, j, k and for x, y, z, sit side by side below it.
    """
    table = units_table()
    names = list(UNITS)
    fig = Figure(figsize=(WIDTH, 5.2), layout="constrained")
    panels = fig.subplot_mosaic([["table", "table"], ["units", "vectors"]], height_ratios=[1.3, 1])
    left, mid, right = panels["table"], panels["units"], panels["vectors"]
    left.set_xlim(0, 5)
    left.set_ylim(0, 5)
    left.invert_yaxis()
    left.axis("off")
    left.set_title("row × column, e.g. row i, column j: ij = k", fontsize=10)
    for c, name in enumerate(names):
        left.text(c + 1.5, 0.5, name, ha="center", va="center", fontsize=13, fontweight="bold", color=BLUE)
        left.text(0.5, c + 1.5, name, ha="center", va="center", fontsize=13, fontweight="bold", color=BLUE)
    for r in range(4):
        for c in range(4):
            entry = table[r][c]
            negative = entry.startswith("−")
            left.add_patch(Rectangle((c + 1, r + 1), 1, 1, facecolor="#fde0dc" if negative else "#e3f0fb",
                                     edgecolor="white", lw=2))
            left.text(c + 1.5, r + 1.5, entry, ha="center", va="center", fontsize=13)
    draw_cycle(mid, ("i", "j", "k"), "quaternion units:\nij = k, ji = −k", note=None)
    draw_cycle(right, ("x", "y", "z"), "unit vectors:\nx × y = z, y × x = −z", note=None)
    fig.supxlabel("around either circle: with the arrows +, against them −", fontsize=10)
    return fig


# ------------------------------------------------------------------ pq next to qp (§5.3)

def polar_quaternion(angle, axis) -> Quaternion:
    """The unit quaternion cos α + sin α û = [cos α, sin α û] (the binary form s + v q̂ of eq. 51–52).

    It is the quaternion analogue of the rotor cos θ + i sin θ of eq. 21, with the
    unit pure quaternion û in the place of i. (It is *not* yet the rotation quaternion
    of Part II, which uses the half angle.)

    Parameters
    ----------
    angle : float
        α in radians.
    axis : array_like, shape (3,)
        The direction u; it is normalised to û here.

    Raises
    ------
    ValueError
        If the axis has zero length or is not finite.
    """
    u = np.asarray(axis, dtype=float)
    if u.shape != (3,):
        raise ValueError(f"the axis must have 3 components; got shape {u.shape}.")
    length = float(np.linalg.norm(u))
    if not np.isfinite(length) or length == 0:
        raise ValueError("the axis must be a finite, non-zero 3-vector: it gives the direction of the pure part.")
    return Quaternion.from_scalar_vector(np.cos(angle), np.sin(angle) * u / length)
