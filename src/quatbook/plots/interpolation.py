"""Figures and sliders for interpolation (article §7): SLERP, its two pitfalls, and SQUAD.

All orientations are computed by the core (:func:`~quatbook.slerp`,
:func:`~quatbook.squad_path`, :func:`~quatbook.slerp_path` …); this module draws them.

Chapter 6's figure (slerp beside nlerp and lerp, the short way or as written) is the explorable
:class:`quatbook.explorables.interpolation.SlerpExplorable`; :func:`slerp_ways` gives the chapter's
table of the short and the long way between :data:`SLERP_Q1` and :data:`SLERP_Q2`.

Sliders registered in :data:`SLIDERS`:

* ``"squad"`` — a parameter u along a path through five keys: SQUAD (eq. 103)
  next to piecewise slerp, with the angular velocity of both.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import plotly.graph_objects as go

from quatbook import (Quaternion, angular_speed, from_axis_angle, lerp, make_continuous, nlerp, slerp, slerp_path,
                      squad_path)

from .interactive import LiveSlider, reuse_figure, slider_figure
from .scene import draw_object, object_traces, readout, scene_layout, setup_axes3d
from .style import SMALLEST_PT, WIDTH

#: The slerp example: q₂ is q₁ followed by 270° about a tilted axis, so q₁·q₂ = cos 135° < 0.
SLERP_Q1 = from_axis_angle([1.0, 0.0, 0.0], np.radians(20.0))
SLERP_AXIS = np.array([0.2, 0.3, 1.0])
SLERP_Q2 = SLERP_Q1 * from_axis_angle(SLERP_AXIS, np.radians(270.0))

#: Five key orientations for the squad path (axis, angle in degrees).
SQUAD_KEYS_AXIS_ANGLE = [
    ((0.0, 0.0, 1.0), 0.0),
    ((0.0, 0.0, 1.0), 80.0),
    ((1.0, 0.0, 0.0), 90.0),
    ((0.0, 1.0, 1.0), 150.0),
    ((1.0, 1.0, 0.0), 60.0),
]

#: The point of the object whose trail is drawn (the tip of its long side).
NOSE = np.array([1.0, 0.0, 0.0])


def squad_keys() -> Quaternion:
    """The five key quaternions of the squad examples, with consistent signs (make_continuous)."""
    keys = np.array([from_axis_angle(axis, np.radians(angle)).as_array() for axis, angle in SQUAD_KEYS_AXIS_ANGLE])
    return make_continuous(Quaternion.from_array(keys))


def turned_so_far(q1, qt) -> float:
    """The rotation angle in degrees from q₁ to q_t: twice the 4D angle between them (eq. 68, eq. 88)."""
    return float(np.degrees(2 * q1.angle_to(qt)))


def slerp_ways(t) -> dict:
    """The short and the long way from SLERP_Q1 to SLERP_Q2 at t, and how far each has turned."""
    short = slerp(SLERP_Q1, SLERP_Q2, t)  # flips q₂ → −q₂ because q₁·q₂ < 0
    long = slerp(SLERP_Q1, SLERP_Q2, t, shortest=False)  # eq. 98 as written
    return {
        "short": short,
        "long": long,
        "short_turned": turned_so_far(SLERP_Q1, short),
        "long_turned": turned_so_far(SLERP_Q1, long),
        "dot": float(SLERP_Q1.dot(SLERP_Q2)),
    }


def _trail(path_quaternions, point=NOSE):
    return path_quaternions.rotate(np.broadcast_to(point, path_quaternions.shape + (3,)))


def speed_comparison(q1=None, q2=None, samples: int = 201) -> dict:
    """Angular speed along [0, 1] of slerp, nlerp and lerp, and the norm of lerp, from q₁ to q₂.

    lerp's quaternions are not unit, but as rotations they point the same way as
    nlerp's, so their angular speed is the same; what differs is the norm, which dips.
    """
    q1 = SLERP_Q1 if q1 is None else q1
    q2 = SLERP_Q1 * from_axis_angle(SLERP_AXIS, np.radians(160.0)) if q2 is None else q2
    t = np.linspace(0, 1, samples)
    dt = t[1] - t[0]
    paths = {
        "slerp": slerp(q1, q2, t),
        "nlerp": nlerp(q1, q2, t),
        "lerp (normalised to rotate)": lerp(q1, q2, t).normalized(),
    }
    return {
        "t_mid": (t[:-1] + t[1:]) / 2,
        "t": t,
        "speed": {name: np.degrees(angular_speed(path, dt)) for name, path in paths.items()},
        "lerp_norm": np.asarray(lerp(q1, q2, t).norm()),
    }


def plot_speed_comparison(fig=None):
    """Angular speed of slerp, nlerp and lerp (top) and the norm of lerp's quaternions (below).

    The two plots share the t axis and are stacked, so that they fit the width of a phone
    (:mod:`quatbook.plots.style`).
    """
    import matplotlib.pyplot as plt

    fig = fig or plt.figure(figsize=(WIDTH, 5.6), layout="constrained")
    data = speed_comparison()
    top, bottom = fig.subplots(2, 1, sharex=True)
    styles = {"slerp": "-", "nlerp": "--", "lerp (normalised to rotate)": ":"}
    for name, speed in data["speed"].items():
        top.plot(data["t_mid"], speed, styles[name], lw=2, label=name)
    top.set_ylabel("angular speed\n(° per unit t)")
    top.set_title("a 160° turn: how fast does each move?")
    top.legend(fontsize=SMALLEST_PT)
    bottom.plot(data["t"], data["lerp_norm"], lw=2, color="tab:purple")
    bottom.axhline(1, color="0.6", lw=1)
    bottom.set_xlabel("t")
    bottom.set_ylabel("|lerp(q₁, q₂, t)|")
    bottom.set_title("lerp leaves the unit sphere")
    return fig


# ------------------------------------------------------------ squad
@lru_cache(maxsize=4)
def squad_comparison(samples: int = 401) -> dict:
    """SQUAD and piecewise slerp through :func:`squad_keys`, sampled, with their angular velocities.

    The angular velocity (in the world frame) is ω ≈ 2 log(q_{n+1} q_n⁻¹) / Δu, by the core's log (eq. 93).
    The result is cached (it does not depend on the slider), so treat it as read-only.
    """
    keys = squad_keys()
    u = np.linspace(0, len(keys) - 1, samples)
    du = u[1] - u[0]
    out = {"keys": keys, "u": u, "u_mid": (u[:-1] + u[1:]) / 2}
    for name, function in (("squad", squad_path), ("slerp", slerp_path)):
        path = function(keys, u)
        omega = 2 * np.asarray((path[1:] * path[:-1].conjugate()).log().vector, dtype=float) / du
        out[name] = path
        out[name + "_omega"] = np.degrees(omega)
        out[name + "_speed"] = np.degrees(angular_speed(path, du))
    return out


def plot_angular_velocity(fig=None):
    """The three components of the angular velocity along piecewise slerp (top) and along SQUAD (below).

    The two plots share both axes and are stacked, so that they fit the width of a phone
    (:mod:`quatbook.plots.style`).
    """
    import matplotlib.pyplot as plt

    fig = fig or plt.figure(figsize=(WIDTH, 5.6), layout="constrained")
    data = squad_comparison()
    axes = fig.subplots(2, 1, sharex=True, sharey=True)
    for ax, name, title in ((axes[0], "slerp", "piecewise slerp: jumps at every key"), (axes[1], "squad", "SQUAD: continuous (C¹)")):
        for c, label in enumerate("xyz"):
            ax.plot(data["u_mid"], data[name + "_omega"][:, c], lw=2, label=f"ω_{label}")
        for key in range(len(data["keys"])):
            ax.axvline(key, color="0.8", lw=1, zorder=0)
        ax.set_title(title, fontsize=10)
        ax.set_ylabel("ω (° per unit u)")
    axes[1].set_xlabel("u (key i at u = i)")
    axes[0].legend(fontsize=SMALLEST_PT, ncols=3)
    return fig


def _build_squad(fig, state):
    """The squad slider's two scenes (trails and keys) and its speed plot: everything but the object and u."""
    data = squad_comparison(samples=161)
    key_tips = _trail(data["keys"])
    for n, name in enumerate(("squad", "slerp")):
        ax = fig.add_subplot(2, 2, n + 1, projection="3d")
        setup_axes3d(ax, "SQUAD (eq. 103)" if name == "squad" else "piecewise slerp", limit=1.2,
                      tick_labels=False)
        ax.plot(*_trail(data[name]).T, color="tab:blue" if name == "squad" else "tab:orange", lw=1.5)
        ax.scatter(*key_tips.T, color="k", s=12)
    ax = fig.add_subplot(2, 1, 2)
    ax.plot(data["u_mid"], data["squad_speed"], color="tab:blue", lw=2, label="SQUAD")
    ax.plot(data["u_mid"], data["slerp_speed"], color="tab:orange", lw=2, label="piecewise slerp")
    ax.set_xlabel("u")
    ax.set_ylabel("|ω| (°/unit u)")
    ax.legend(fontsize=8, loc="upper right")
    state["u_line"] = ax.axvline(1.0, color="k", lw=1)
    fig.subplots_adjust(left=0.08, right=0.97, bottom=0.09, top=0.93, hspace=0.25)


def draw_squad(fig, u: float = 1.5):
    """Draw the object at u on SQUAD (left) and on piecewise slerp (right), with the nose trails and keys.

    The scenes and the speed plot are built on the first call; later calls on the same
    figure redraw the objects, move the u line and rewrite the texts
    (:func:`quatbook.plots.interactive.reuse_figure`).
    """
    keys = squad_comparison(samples=161)["keys"]
    state = reuse_figure(fig, "squad", _build_squad)
    for ax, name in zip(state["axes"], ("squad", "slerp")):
        q = (squad_path if name == "squad" else slerp_path)(keys, u)
        draw_object(ax, q, alpha=0.6, scale=0.5)
        ax.text2D(0.0, 0.95, readout(q), transform=ax.transAxes, fontsize=7, family="monospace")
    state["u_line"].set_xdata([u, u])
    fig.suptitle(f"u = {u:.2f}", fontsize=10)


def squad_figure(steps: int = 401) -> go.Figure:
    """The kernel-free squad slider: u along the path, SQUAD (left) next to piecewise slerp (right)."""
    data = squad_comparison(samples=97)
    keys = data["keys"]
    key_tips = _trail(keys)
    trails = {name: _trail(data[name]) for name in ("squad", "slerp")}
    colours = {"squad": "#1f77b4", "slerp": "#ff7f0e"}
    max_speed = float(max(data["squad_speed"].max(), data["slerp_speed"].max()))

    @lru_cache(maxsize=None)
    def on_paths(u):
        """The orientation at u on SQUAD and on piecewise slerp, computed once for the traces and the readouts."""
        return {"squad": squad_path(keys, u), "slerp": slerp_path(keys, u)}

    def traces(u):
        out = []
        for scene, name in (("scene", "squad"), ("scene2", "slerp")):
            q = on_paths(u)[name]
            tip = q.rotate(NOSE)
            out += object_traces(q, scene=scene, opacity=0.7, scale=0.45)
            out.append(dict(type="scatter3d", x=[0, tip[0]], y=[0, tip[1]], z=[0, tip[2]], mode="lines",
                            line={"color": "black", "width": 3}, scene=scene, showlegend=False, hoverinfo="skip"))
            out.append(dict(type="scatter3d", x=trails[name][:, 0], y=trails[name][:, 1], z=trails[name][:, 2],
                            mode="lines", line={"color": colours[name], "width": 4}, scene=scene, showlegend=False,
                            hoverinfo="skip"))
            out.append(dict(type="scatter3d", x=key_tips[:, 0], y=key_tips[:, 1], z=key_tips[:, 2], mode="markers",
                            marker={"size": 4, "color": "black"}, scene=scene, showlegend=False, hoverinfo="skip"))
            out.append(dict(type="scatter3d", x=[tip[0]], y=[tip[1]], z=[tip[2]], mode="markers",
                            marker={"size": 6, "color": colours[name]}, scene=scene, showlegend=False,
                            hoverinfo="skip"))
        for name, label in (("squad", "SQUAD"), ("slerp", "piecewise slerp")):
            out.append(dict(type="scatter", x=data["u_mid"], y=data[name + "_speed"], mode="lines", name=label,
                            line={"color": colours[name], "width": 2}, xaxis="x", yaxis="y"))
        out.append(dict(type="scatter", x=[u, u], y=[0, max_speed * 1.05], mode="lines",
                        line={"color": "black", "width": 1}, showlegend=False, xaxis="x", yaxis="y", hoverinfo="skip"))
        return out

    def annotations(u):
        notes = []
        for x, name, title in ((0.25, "squad", "SQUAD (eq. 103)"), (0.75, "slerp", "piecewise slerp")):
            q = on_paths(u)[name]
            notes.append({"x": x, "y": 0.4, "yanchor": "top", "xanchor": "center", "xref": "paper", "yref": "paper", "showarrow": False,
                          "font": {"family": "monospace", "size": 11}, "text": f"<b>{title}</b><br>{readout(q)}"})
        return notes

    return slider_figure(
        traces, np.linspace(0, len(keys) - 1, steps), label=lambda u: f"{u:.2f}", prefix="u = ",
        annotations_at=annotations, active=steps // 3,
        layout={
            "scene": scene_layout([0.0, 0.5], limit=1.1, domain_y=(0.4, 1.0), ticks=False),
            "scene2": scene_layout([0.5, 1.0], limit=1.1, domain_y=(0.4, 1.0), ticks=False),
            "xaxis": {"domain": [0.08, 0.98], "anchor": "y", "title": {"text": "u (key i at u = i)"}},
            "yaxis": {"domain": [0.0, 0.28], "anchor": "x", "title": {"text": "|ω| (°/unit u)"}, "range": [0, max_speed * 1.05]},
            "height": 640, "legend": {"orientation": "h", "x": 0.0, "y": 0.31, "font": {"size": 10}},
        },
    )


SLIDERS = {
    "squad": LiveSlider("squad", draw_squad, {"u": (0.0, float(len(SQUAD_KEYS_AXIS_ANGLE) - 1), 0.05, 1.5)}),
}

#: The kernel-free figures of the HTML book, by slider name: a live slider of :data:`SLIDERS` and its twin
#: share a name. Both are gathered, with every other chapter's, in :mod:`quatbook.plots`.
HTML_SLIDERS = {"squad": squad_figure}
