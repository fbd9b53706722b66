"""Figures and sliders for rotations (article §6): the half-angle discovery and axis-angle.

Everything numeric here is computed by the core (:class:`~quatbook.Quaternion`,
:func:`~quatbook.from_axis_angle`); this module only measures and draws.

One slider is registered in :data:`SLIDERS`:

* ``"half-angle"`` — the article's vectors (p = 2i, v̂ = (i + k)/√2, eq. 81) with
  q = [cos α, sin α v̂] (eq. 71; α is the angle inside q, which the article calls θ).
  It shows qp next to q p q⁻¹: the real part, the length of the vector part and the
  angle actually turned about v̂.

The axis-angle figure (an object turned by q = [cos θ/2, sin θ/2 v̂], eq. 88) is the explorable
:class:`quatbook.explorables.space.AxisAngleExplorable`.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import plotly.graph_objects as go

from quatbook import Quaternion, from_axis_angle

from .interactive import LiveSlider, reuse_figure, slider_figure
from .scene import readout, scene_layout, setup_axes3d

#: The article's example (eq. 81): the axis 45° away from p, and p itself.
ARTICLE_AXIS = np.array([np.sqrt(2) / 2, 0.0, np.sqrt(2) / 2])
ARTICLE_P = np.array([2.0, 0.0, 0.0])


# ------------------------------------------------------------------ measuring
def turned_about(axis, before, after) -> float:
    """The angle in degrees, in [0, 360), by which ``after`` is turned from ``before`` about ``axis``.

    Both vectors are projected on the plane perpendicular to the axis and the
    signed angle between the projections is measured (right-hand rule). This is
    the "angle actually turned" of a rotation about that axis; it is NaN-free:
    if a projection is (almost) zero, the answer is 0.
    """
    n = np.asarray(axis, dtype=float)
    n = n / np.linalg.norm(n)
    a = np.asarray(before, dtype=float)
    b = np.asarray(after, dtype=float)
    a_perp = a - np.dot(a, n) * n
    b_perp = b - np.dot(b, n) * n
    if np.linalg.norm(a_perp) < 1e-12 or np.linalg.norm(b_perp) < 1e-12:
        return 0.0
    angle = np.degrees(np.arctan2(np.dot(n, np.cross(a_perp, b_perp)), np.dot(a_perp, b_perp)))
    angle = angle % 360.0
    return 0.0 if np.isclose(angle, 360.0) else float(angle)


def half_angle_comparison(theta_degrees: float) -> dict:
    """qp and q p q⁻¹ for the article's vectors at one angle α, with q = [cos α, sin α v̂] (eq. 71).

    ``theta_degrees`` is that angle α inside q, in degrees (the name is kept for callers).

    Returns
    -------
    dict
        ``q``, ``qp`` and ``sandwich`` (Quaternions) and, for each product, its real
        part, the length of its vector part, its full norm, the component of its
        vector part along v̂ (p has √2 there) and the angle (degrees) by which its
        vector part is turned from p about v̂.
    """
    theta = np.radians(theta_degrees)
    q = Quaternion.from_scalar_vector(np.cos(theta), np.sin(theta) * ARTICLE_AXIS)  # eq. 71, no half angle
    p = Quaternion.pure(ARTICLE_P)  # eq. 72
    qp = q * p  # eq. 82
    sandwich = q * p * q.inverse()  # eq. 86
    result = {"q": q, "theta": theta_degrees}
    for name, product in (("qp", qp), ("sandwich", sandwich)):
        vector = product.vector
        result[name] = product
        result[name + "_real"] = float(np.round(product.scalar, 12)) + 0.0  # no "−0.000" in readouts
        result[name + "_length"] = float(np.linalg.norm(vector))
        result[name + "_norm"] = float(product.norm())
        result[name + "_along"] = float(np.dot(vector, ARTICLE_AXIS))
        result[name + "_turned"] = turned_about(ARTICLE_AXIS, ARTICLE_P, vector)
    return result


def _cone_circle(axis, p, n=73):
    """The circle that p sweeps when it is truly rotated about the axis (computed with eq. 88)."""
    angles = np.linspace(0, 2 * np.pi, n)
    q = from_axis_angle(np.broadcast_to(axis, (n, 3)), angles)
    return q.rotate(np.broadcast_to(p, (n, 3)))


@lru_cache(maxsize=1)
def _article_circle() -> np.ndarray:
    """The cone circle of the article's p about its axis, computed once for the live slider."""
    return _cone_circle(ARTICLE_AXIS, ARTICLE_P)


# ------------------------------------------------------------ matplotlib (live)
def _arrow3d(ax, vector, color, label=None, lw=2.5):
    x, y, z = vector
    ax.plot([0, x], [0, y], [0, z], color=color, lw=lw, label=label)
    ax.scatter([x], [y], [z], color=color, s=18)


_HALF_ANGLE_PANELS = (
    ("qp", "qp  (eq. 82)", "tab:red"),
    ("sandwich", "q p q⁻¹  (eq. 86)", "tab:green"),
)


def _build_half_angle(fig, state):
    """The two scenes of the half-angle slider with what does not move: the circle, v̂ and p."""
    circle = _article_circle()
    state["vectors"] = []
    for n, (_name, title, color) in enumerate(_HALF_ANGLE_PANELS):
        ax = fig.add_subplot(1, 2, n + 1, projection="3d")
        setup_axes3d(ax, title, tick_labels=False)
        ax.plot(*circle.T, color="0.75", lw=1)
        _arrow3d(ax, 2 * ARTICLE_AXIS, "0.3", "axis v̂", lw=1.5)
        _arrow3d(ax, ARTICLE_P, "tab:blue", "p = 2i")
        state["vectors"].append(ax.plot([0, 0], [0, 0], [0, 0], color=color, lw=2.5, label="vector part")[0])
        if n == 0:
            ax.legend(loc="upper left", fontsize=7)
    fig.subplots_adjust(bottom=0.28, top=0.88, left=0.0, right=0.95, wspace=0.05)


def draw_half_angle(fig, theta: float = 45.0):
    """Draw qp (left) and q p q⁻¹ (right) for q = [cos α, sin α v̂] with the article's p and v̂.

    ``theta`` is the angle α inside q, in degrees. The grey circle is where p goes under true rotations about v̂.
    The scenes are built on the first call; later calls on the same figure move the
    vector parts and rewrite the texts (:func:`quatbook.plots.interactive.reuse_figure`).
    """
    data = half_angle_comparison(theta)
    state = reuse_figure(fig, "half-angle", _build_half_angle)
    for n, (name, _title, color) in enumerate(_HALF_ANGLE_PANELS):
        x, y, z = data[name].vector
        state["vectors"][n].set_data_3d([0, x], [0, y], [0, z])
        state["axes"][n].scatter([x], [y], [z], color=color, s=18)
        fig.text(
            0.12 + 0.5 * n,
            0.02,
            f"real part {data[name + '_real']:+.3f}\n"
            f"|vector part| {data[name + '_length']:.3f}\n"
            f"along v̂ {data[name + '_along']:+.3f}\n"
            f"turned about v̂ {data[name + '_turned']:.1f}°",
            fontsize=9,
            family="monospace",
        )
    fig.suptitle(f"α = {theta:.0f}°   q = [cos α, sin α v̂]:  {readout(data['q'])}", fontsize=9)


# ------------------------------------------------------------ plotly (kernel-free)
def _arrow_trace(vector, color, name, scene, width=6):
    return dict(type="scatter3d", x=[0, vector[0]], y=[0, vector[1]], z=[0, vector[2]], mode="lines+markers",
                line={"color": color, "width": width}, marker={"size": [0, 4], "color": color}, name=name,
                scene=scene)


def half_angle_figure(step_degrees: float = 1.0) -> go.Figure:
    """The kernel-free half-angle slider: qp (left) next to q p q⁻¹ (right), α from 0° to 360°.

    The default step of 1° gives 361 steps; the slider starts at the article's 45°.
    """
    circle = _cone_circle(ARTICLE_AXIS, ARTICLE_P)
    angles = np.arange(0.0, 360.0 + step_degrees / 2, step_degrees)

    def traces(theta):
        data = half_angle_comparison(theta)
        out = []
        for scene, name, color in (("scene", "qp", "#d62728"), ("scene2", "sandwich", "#2ca02c")):
            out += [
                dict(type="scatter3d", x=circle[:, 0], y=circle[:, 1], z=circle[:, 2], mode="lines",
                     line={"color": "#bbbbbb", "width": 2}, name="true rotations of p", scene=scene,
                     showlegend=scene == "scene"),
                _arrow_trace(2 * ARTICLE_AXIS, "#444444", "axis v̂", scene, width=3),
                _arrow_trace(ARTICLE_P, "#1f77b4", "p = 2i", scene),
                _arrow_trace(data[name].vector, color, "vector part of qp" if name == "qp" else "vector part of q p q⁻¹", scene),
            ]
        for trace in out[4:7]:
            trace["showlegend"] = False
        return out

    def annotations(theta):
        data = half_angle_comparison(theta)
        notes = []
        for x, name, title in ((0.25, "qp", "qp"), (0.75, "sandwich", "q p q⁻¹")):
            notes.append({
                "x": x, "y": 0.27, "yanchor": "top", "xanchor": "center", "xref": "paper", "yref": "paper", "showarrow": False,
                "align": "left", "font": {"family": "monospace", "size": 11},
                "text": (f"<b>{title}</b><br>real part {data[name + '_real']:+.3f}<br>"
                         f"|vector part| {data[name + '_length']:.3f}<br>"
                         f"along v̂ {data[name + '_along']:+.3f}<br>"
                         f"turned about v̂ {data[name + '_turned']:.0f}°"),
            })
        notes.append({"x": 0.0, "xanchor": "left", "y": 1.13, "xref": "paper", "yref": "paper", "showarrow": False,
                      "font": {"family": "monospace", "size": 11},
                      "text": f"q = [cos α, sin α v̂] = {readout(data['q'])[4:]}"})
        return notes

    figure = slider_figure(
        traces, angles, label=lambda a: f"{a:.0f}°", prefix="α = ", annotations_at=annotations,
        active=int(round(45 / step_degrees)),
        layout={"scene": scene_layout([0.0, 0.5], domain_y=(0.0, 1.0), ticks=False),
                "scene2": scene_layout([0.5, 1.0], domain_y=(0.0, 1.0), ticks=False), "height": 440,
                "legend": {"orientation": "h", "y": 1.02, "yanchor": "bottom", "x": 0.0, "font": {"size": 10}}},
    )
    figure.update_layout(margin={"l": 10, "r": 10, "t": 50, "b": 10})
    return figure



SLIDERS = {
    "half-angle": LiveSlider("half-angle", draw_half_angle, {"theta": (0.0, 360.0, 5.0, 45.0)}),
}

#: The kernel-free figures of the HTML book, by slider name: a live slider of :data:`SLIDERS` and its twin
#: share a name. Both are gathered, with every other chapter's, in :mod:`quatbook.plots`.
HTML_SLIDERS = {"half-angle": half_angle_figure}
