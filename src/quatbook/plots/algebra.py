"""Drawings and sliders for quaternion algebra (the introduction and chapter 4, article §1 and §5).

Every product shown here is computed by :class:`quatbook.Quaternion`. The module holds

* :func:`units_table` and :func:`multiplication_table_figure`: Hamilton's table of
  1, i, j, k (eq. 25–26) above the cycle i → j → k that the cross product shares (eq. 27),
  drawn narrow enough for a phone (:mod:`quatbook.plots.style`);
* :func:`polar_quaternion`, the quaternion cos α + sin α û used by the sliders;
* the live notebook slider ``SLIDERS["product-order"]`` (pq next to qp), drawn by
  :func:`draw_product_order`, and its kernel-free plotly twin :func:`product_order_figure`.
"""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from quatbook import ONE, I, J, K, Quaternion

from .interactive import LiveSlider, quaternion_readout, reuse_figure, slider_figure
from .style import SMALLEST_PT, WIDTH

BLUE, ORANGE, GREEN, RED, GREY = "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#7f7f7f"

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


def product_order_state(alpha: float, beta: float, gamma: float) -> dict:
    """p, q, pq, qp and pq − qp for p = cos α_p + sin α_p i and q = cos α_q + sin α_q (cos δ i + sin δ j).

    Angles in degrees: ``alpha`` = α_p and ``beta`` = α_q are the angles inside p and q, ``gamma`` = δ
    the angle between the directions of their pure parts, so the commutator
    pq − qp = [0, 2 a × b] (from eq. 38) is 2 sin α_p sin α_q sin δ k.
    """
    for name, value in (("alpha", alpha), ("beta", beta), ("gamma", gamma)):
        if not np.isfinite(value):
            raise ValueError(f"{name} must be a finite number of degrees; got {value!r}.")
    a, b, g = np.radians([alpha, beta, gamma])
    p = polar_quaternion(a, [1.0, 0.0, 0.0])
    q = polar_quaternion(b, [np.cos(g), np.sin(g), 0.0])
    return {"p": p, "q": q, "pq": p * q, "qp": q * p, "difference": p * q - q * p}


COMPONENTS = ["s", "x (i)", "y (j)", "z (k)"]


def _readouts(state: dict) -> list[str]:
    lines = []
    for key in ("p", "q", "pq", "qp"):
        lines.append(f"{key:>3}" + quaternion_readout(state[key])[1:])
    lines.append("pq − qp" + quaternion_readout(state["difference"])[1:])
    return lines


def _build_product_order(fig: Figure, state: dict) -> None:
    """The axes of the pq-and-qp bars, with the bars themselves (their heights change on each move)."""
    ax = state["ax"] = fig.add_subplot()
    x = np.arange(4)
    state["pq"] = ax.bar(x - 0.2, np.zeros(4), width=0.4, color=BLUE, label="pq")
    state["qp"] = ax.bar(x + 0.2, np.zeros(4), width=0.4, color=ORANGE, label="qp")
    ax.axhline(0, color="black", lw=0.8)
    ax.set_xticks(x, COMPONENTS)
    ax.set_ylim(-1.1, 1.1)
    ax.set_yticks([-1, -0.5, 0, 0.5, 1])  # five numbers, not eleven: less text to render on each move
    ax.set_ylabel("component")
    ax.legend(loc="upper right", fontsize=9)
    fig.subplots_adjust(bottom=0.36)


def draw_product_order(fig: Figure, alpha: float = 60.0, beta: float = 45.0, gamma: float = 90.0) -> None:
    """Bars of the four components of pq next to those of qp (angles in degrees; see :func:`product_order_state`).

    The axes and bars are built on the first call; later calls on the same figure set the
    bar heights and the texts (:func:`quatbook.plots.interactive.reuse_figure`).
    """
    state = product_order_state(alpha, beta, gamma)
    bars = reuse_figure(fig, "product-order", _build_product_order)
    for key in ("pq", "qp"):
        for rectangle, height in zip(bars[key], np.asarray(state[key].as_array(), dtype=float)):
            rectangle.set_height(height)
    bars["ax"].set_title(f"α_p = {float(alpha):.0f}°, α_q = {float(beta):.0f}°, δ = {float(gamma):.0f}°", fontsize=10)
    fig.text(0.02, 0.01, "\n".join(_readouts(state)), family="monospace", fontsize=8, va="bottom")


SLIDERS = {
    "product-order": LiveSlider(
        "product-order",
        draw_product_order,
        {"alpha": (0.0, 360.0, 5.0, 60.0), "beta": (0.0, 360.0, 5.0, 45.0), "gamma": (0.0, 180.0, 5.0, 90.0)},
    ),
}

#: The choices of p in the kernel-free figure: (button label, α in degrees, γ in degrees).
P_PRESETS = [
    ("δ = 90°: perpendicular axes", 60.0, 90.0),
    ("δ = 45°", 60.0, 45.0),
    ("δ = 0°: the same axis", 60.0, 0.0),
]


def product_order_figure(step_degrees: float = 1.0, alpha: float = 60.0) -> go.Figure:
    """The kernel-free pq-versus-qp figure for the HTML book.

    The slider moves α_q, the angle inside q = cos α_q + sin α_q (cos δ i + sin δ j); the buttons
    choose δ, the angle between the pure parts of p and q (p = cos α_p + sin α_p i).
    Every step is computed at build time by :func:`product_order_state`.
    """
    if not step_degrees > 0:
        raise ValueError(f"the step must be a positive number of degrees; got {step_degrees!r}.")
    betas = np.arange(0.0, 360.0 + step_degrees / 2, step_degrees)
    x = np.arange(4)  # numeric positions (labelled s, x, y, z), so that the readout text can sit at x = −0.45

    def traces_at(beta):
        traces = []
        for n, (_label, _a, gamma) in enumerate(P_PRESETS):
            state = product_order_state(alpha, beta, gamma)
            visible = n == 0
            traces.append(dict(type="bar", x=x, y=np.asarray(state["pq"].as_array(), dtype=float), name="pq",
                               marker={"color": BLUE}, visible=visible, showlegend=n == 0, legendgroup="pq"))
            traces.append(dict(type="bar", x=x, y=np.asarray(state["qp"].as_array(), dtype=float), name="qp",
                               marker={"color": ORANGE}, visible=visible, showlegend=n == 0, legendgroup="qp"))
            # The readout: shown as text under the figure in the HTML book (quatbook.plots.explorable).
            traces.append(dict(type="scatter", x=[-0.45], y=[-1.3], mode="text", text=["<br>".join(_readouts(state))],
                               textposition="bottom right", textfont={"family": "monospace", "size": 12},
                               visible=visible, showlegend=False, hoverinfo="skip", meta="readout"))
        return traces

    per_group = 3
    buttons = []
    for n, (label, a, gamma) in enumerate(P_PRESETS):
        visible = [g == n for g in range(len(P_PRESETS)) for _ in range(per_group)]
        buttons.append({"method": "restyle", "label": label, "args": [{"visible": visible}]})
    figure = slider_figure(
        traces_at,
        betas,
        label=lambda d: f"{d:.0f}°",
        prefix="α_q (angle inside q) = ",
        active=int(np.argmin(np.abs(betas - 45))),
        layout={
            "barmode": "group",
            "yaxis": {"range": [-1.15, 1.15], "tickvals": [-1, -0.5, 0, 0.5, 1], "title": "component"},
            "xaxis": {"range": [-0.5, 3.5], "tickvals": list(range(4)), "ticktext": COMPONENTS},
            "height": 420,
            "showlegend": True,
            "legend": {"orientation": "h", "x": 1.0, "xanchor": "right", "y": 1.02, "yanchor": "bottom"},
            "updatemenus": [{"type": "buttons", "direction": "right", "buttons": buttons, "x": 0.0, "y": 1.12,
                             "xanchor": "left", "yanchor": "bottom", "showactive": True}],
        },
    )
    # Room for the tick labels (s, x (i), …, and −0.5) on a phone's narrow plot.
    figure.update_layout(margin={"l": 45, "r": 10, "t": 40, "b": 45})
    return figure

#: The kernel-free figures of the HTML book, by slider name: a live slider of :data:`SLIDERS` and its twin
#: share a name. Both are gathered, with every other chapter's, in :mod:`quatbook.plots`.
HTML_SLIDERS = {"product-order": product_order_figure}
