"""Figures and sliders for Euler angles and gimbal lock (article §7 intro and §8).

The Euler angles are the core's intrinsic z-y′-x″ sequence (yaw ψ about z, pitch β
about the new y, roll φ about the newest x; :func:`~quatbook.from_euler`; the book writes
β for the pitch, which many texts call θ). For each set of angles the figure draws the
three axes the rotations turn about, in the world frame, with the circle each rotation
moves along. At β = ±90° the roll axis lands on the line of the yaw axis (on −z at +90°,
where yaw and roll turn opposite ways and only ψ − φ counts; on +z at −90°, where they turn
the same way and only ψ + φ counts): two sliders then act along one line, and one degree of
freedom is lost.

Slider registered in :data:`SLIDERS`: ``"gimbal"`` (yaw, pitch, roll in degrees).
"""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go

from quatbook import from_axis_angle, from_euler, is_gimbal_locked, to_euler

from .interactive import LiveSlider, reuse_figure, slider_figure
from .scene import draw_object, object_traces, readout, scene_layout, setup_axes3d

COLOURS = {"yaw": "#1f77b4", "pitch": "#2ca02c", "roll": "#d62728"}
RADII = {"yaw": 1.7, "pitch": 1.5, "roll": 1.3}


def gimbal_axes(yaw: float, pitch: float, roll: float) -> dict:
    """The world-frame axes of the three rotations for angles in degrees, and what they imply.

    Returns
    -------
    dict
        ``q`` (the core's from_euler), the unit axes ``yaw``, ``pitch``, ``roll``,
        ``axes_angle`` (degrees between the lines of the yaw and the roll axis, 0 at gimbal lock), ``locked``
        (the core's is_gimbal_locked) and ``recovered`` (the core's to_euler, in degrees).
    """
    psi, beta, phi = np.radians([yaw, pitch, roll])
    q_yaw = from_euler(psi, 0.0, 0.0)
    q_yaw_pitch = from_euler(psi, beta, 0.0)
    q = from_euler(psi, beta, phi)
    axes = {
        "yaw": np.array([0.0, 0.0, 1.0]),
        "pitch": q_yaw.rotate([0.0, 1.0, 0.0]),
        "roll": q_yaw_pitch.rotate([1.0, 0.0, 0.0]),
    }
    cosine = np.clip(abs(np.dot(axes["yaw"], axes["roll"])), 0.0, 1.0)  # the angle between two lines
    return {
        "q": q,
        **axes,
        "axes_angle": float(np.degrees(np.arccos(cosine))),
        "locked": bool(is_gimbal_locked(beta, atol=1e-6)),
        "recovered": tuple(round(float(np.degrees(a)), 6) + 0.0 for a in to_euler(q, atol=1e-6)),
    }


def ring(axis, radius: float, n: int = 61) -> np.ndarray:
    """The circle of the given radius around ``axis`` (the path a rotation about it moves along)."""
    axis = np.asarray(axis, dtype=float)
    start = np.cross(axis, [1.0, 0.0, 0.0])
    if np.linalg.norm(start) < 1e-6:
        start = np.cross(axis, [0.0, 1.0, 0.0])
    start = radius * start / np.linalg.norm(start)
    angles = np.linspace(0, 2 * np.pi, n)
    return from_axis_angle(np.broadcast_to(axis, (n, 3)), angles).rotate(np.broadcast_to(start, (n, 3)))


def _status(data) -> str:
    """The status line: at the lock, whether roll turns about the yaw axis reversed (+90°) or the same way (−90°)."""
    if data["locked"]:
        if np.dot(data["yaw"], data["roll"]) < 0:  # pitch +90°: the roll axis is −z
            return "GIMBAL LOCK: roll axis = −(yaw axis), only yaw − roll counts"
        return "GIMBAL LOCK: roll axis = yaw axis, only yaw + roll counts"
    return f"angle between yaw axis and roll axis: {data['axes_angle']:.0f}°"


def _build_gimbal(fig, state):
    """The scene of the gimbal slider with one circle and one dashed line per rotation axis (moved on each call)."""
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    setup_axes3d(ax, "", limit=1.8, tick_labels=False)  # the rings and axes matter here, not the numbers
    state["rings"], state["lines"] = {}, {}
    for name in ("yaw", "pitch", "roll"):
        state["rings"][name] = ax.plot([0, 0], [0, 0], [0, 0], color=COLOURS[name], lw=2)[0]
        state["lines"][name] = ax.plot([0, 0], [0, 0], [0, 0], color=COLOURS[name], lw=1.5, ls="--",
                                       label=f"{name} axis")[0]
    ax.legend(loc="upper left", fontsize=8)


def draw_gimbal(fig, yaw: float = 30.0, pitch: float = 40.0, roll: float = 20.0):
    """Draw the object, the three rotation axes and their circles for yaw, pitch, roll in degrees.

    The scene is built on the first call; later calls on the same figure move the circles
    and axes, redraw the object and rewrite the title (:func:`quatbook.plots.interactive.reuse_figure`).
    """
    data = gimbal_axes(yaw, pitch, roll)
    state = reuse_figure(fig, "gimbal", _build_gimbal)
    ax = state["axes"][0]
    for name in ("yaw", "pitch", "roll"):
        axis = data[name]
        state["rings"][name].set_data_3d(*ring(axis, RADII[name]).T)
        state["lines"][name].set_data_3d(*np.array([-1.9 * axis, 1.9 * axis]).T)
    draw_object(ax, data["q"], alpha=0.7)
    psi, beta, phi = data["recovered"]
    ax.set_title(
        f"yaw {yaw:.0f}°, pitch {pitch:.0f}°, roll {roll:.0f}°   {readout(data['q'])}\n"
        f"{_status(data)}\nto_euler gives back ({psi:.0f}°, {beta:.0f}°, {phi:.0f}°)",
        fontsize=9,
        color="tab:red" if data["locked"] else "black",
    )


def _gimbal_traces(yaw, pitch, roll, scene="scene"):
    data = gimbal_axes(yaw, pitch, roll)
    out = object_traces(data["q"], scene=scene, opacity=0.8)
    for name in ("yaw", "pitch", "roll"):
        circle = ring(data[name], RADII[name])
        line = np.array([-1.9 * data[name], 1.9 * data[name]])
        out.append(dict(type="scatter3d", x=circle[:, 0], y=circle[:, 1], z=circle[:, 2], mode="lines",
                        name=f"{name} circle", line={"color": COLOURS[name], "width": 5}, scene=scene,
                        hoverinfo="skip"))
        out.append(dict(type="scatter3d", x=line[:, 0], y=line[:, 1], z=line[:, 2], mode="lines", name=f"{name} axis",
                        line={"color": COLOURS[name], "width": 3, "dash": "dash"}, scene=scene, hoverinfo="skip",
                        showlegend=False))
    return out, data


def gimbal_figure(yaw: float = 30.0, roll: float = 40.0, step: float = 1.0) -> go.Figure:
    """The kernel-free gimbal-lock slider: pitch from −90° to 90° with yaw and roll fixed."""
    pitches = np.arange(-90.0, 90.0 + step / 2, step)

    def annotations(pitch):
        data = gimbal_axes(yaw, pitch, roll)
        psi, beta, phi = data["recovered"]
        return [{"x": 0.0, "y": 1.08, "xref": "paper", "yref": "paper", "showarrow": False, "align": "left",
                 "font": {"family": "monospace", "size": 11, "color": "#d62728" if data["locked"] else "black"},
                 "text": (f"yaw {yaw:.0f}°, pitch {pitch:.0f}°, roll {roll:.0f}°   {readout(data['q'])}<br>"
                          f"{_status(data)}<br>to_euler gives back ({psi:.0f}°, {beta:.0f}°, {phi:.0f}°)")}]

    figure = slider_figure(
        lambda pitch: _gimbal_traces(yaw, pitch, roll)[0], pitches, label=lambda p: f"{p:.0f}°", prefix="pitch = ",
        annotations_at=annotations, active=int(np.argmin(np.abs(pitches - 40.0))),
        layout={"scene": scene_layout([0.0, 1.0], limit=1.9, domain_y=(0.0, 1.0)), "height": 520,
                "legend": {"x": 1.0, "xanchor": "right", "y": 1.0}},
    )
    figure.update_layout(margin={"t": 10})
    return figure


def same_motion_figure(pitch_free: float = 60.0, step: float = 1.0) -> go.Figure:
    """Slider a: yaw = a and roll = a together, at pitch 60° (left) and at pitch 90° (right, locked: nothing moves)."""
    values = np.arange(0.0, 90.0 + step / 2, step)

    def traces(a):
        left, _ = _gimbal_traces(a, pitch_free, a, scene="scene")
        right, _ = _gimbal_traces(a, 90.0, a, scene="scene2")
        for trace in right:
            trace["showlegend"] = False
        return left + right

    def annotations(a):
        notes = []
        for x, pitch in ((0.25, pitch_free), (0.75, 90.0)):
            q = from_euler(*np.radians([a, pitch, a]))
            notes.append({"x": x, "y": 0.16, "yanchor": "top", "xanchor": "center", "xref": "paper", "yref": "paper", "showarrow": False,
                          "font": {"family": "monospace", "size": 11},
                          "text": f"<b>pitch {pitch:.0f}°</b>, yaw = roll = {a:.0f}°<br>{readout(q)}"})
        return notes

    return slider_figure(
        traces, values, label=lambda a: f"{a:.0f}°", prefix="yaw = roll = ", annotations_at=annotations,
        layout={"scene": scene_layout([0.0, 0.5], limit=1.9, domain_y=(0.0, 1.0), ticks=False),
                "scene2": scene_layout([0.5, 1.0], limit=1.9, domain_y=(0.0, 1.0), ticks=False), "height": 440,
                "showlegend": False},
    )


SLIDERS = {
    "gimbal": LiveSlider(
        "gimbal",
        draw_gimbal,
        {"yaw": (-180.0, 180.0, 5.0, 30.0), "pitch": (-90.0, 90.0, 5.0, 40.0), "roll": (-180.0, 180.0, 5.0, 20.0)},
    ),
}

#: The kernel-free figures of the HTML book, by slider name: a live slider of :data:`SLIDERS` and its twin
#: share a name. Both are gathered, with every other chapter's, in :mod:`quatbook.plots`.
HTML_SLIDERS = {"gimbal": gimbal_figure, "same-motion": same_motion_figure}
