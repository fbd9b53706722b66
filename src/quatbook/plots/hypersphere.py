"""Figures and sliders for chapter 9: the unit quaternions as the 3-sphere S³, seen by stereographic projection.

Every point drawn is computed by the core (:func:`~quatbook.stereographic_projection`,
:func:`~quatbook.from_axis_angle`, :func:`~quatbook.slerp`, :func:`~quatbook.squad_path`,
:func:`~quatbook.rotations_taking`); this module clips what runs off to infinity and draws.

Sliders registered in :data:`SLIDERS`:

* ``"double-cover"`` — an object turned by θ about an axis (left) next to its quaternion
  q = [cos θ/2, sin θ/2 v̂] in projection (right), θ from 0° to 720°: the point runs out along the
  axis to infinity at 360° (q = −1) and comes back from the other side by 720°.
* ``"slerp-on-s3"`` — slerp's short way and long way between the two orientations of chapter 6,
  as two arcs of one projected great circle.
* ``"squad-on-s3"`` — SQUAD and piecewise slerp through chapter 7's five keys, in projection.
* ``"fibre"`` — the circle of all rotations that turn the z axis onto a direction w, as w tilts
  away from z by β (the live version also turns w about z).

A projected point farther out than :data:`SHOWN` is drawn on the edge of that ball, and its
readout says how far it really is (or that it is at infinity).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import plotly.graph_objects as go

from quatbook import from_axis_angle, rotations_taking, slerp, slerp_path, squad_path, stereographic_projection

from .interactive import LiveSlider, reuse_figure, slider_figure
from .interpolation import SLERP_Q1, SLERP_Q2, squad_keys
from .scene import draw_object, object_traces, readout, scene_layout, setup_axes3d
from .style import SMALLEST_PT, WIDTH

#: Projected points are drawn out to this distance from the origin; farther ones sit on its edge.
SHOWN = 2.5
#: A point projected farther out than this is −1 up to rounding (|v| < 2e-12 on the sphere): at infinity.
#: from_axis_angle(axis, 2π) is [−1, 1.2e-16 v̂], since sin π is 1.2e-16 in floating point.
AT_INFINITY = 1e12
#: The axis of the double-cover figure.
DOUBLE_COVER_AXIS = np.array([0.0, 0.0, 1.0])
#: The fibre figure's fixed direction a (the z axis): the fibres are of the rotations taking a to w.
FIBRE_FROM = np.array([0.0, 0.0, 1.0])


# ------------------------------------------------------------------ projecting, with the far points clipped
def projected(q) -> tuple[np.ndarray, float]:
    """Where q projects, clipped to the ball of radius :data:`SHOWN`, and its true distance from the origin.

    The pole −1 has no image: it is drawn on the edge along +z and its distance is ``inf``; so is a q
    that is −1 up to rounding (farther out than :data:`AT_INFINITY`), drawn on the edge where it points.
    """
    try:
        p = stereographic_projection(q)
    except ValueError:  # q = −1, the pole: the point at infinity
        return np.array([0.0, 0.0, SHOWN]), float("inf")
    distance = float(np.linalg.norm(p))
    if distance > AT_INFINITY:
        return p * (SHOWN / distance), float("inf")
    return (p * (SHOWN / distance) if distance > SHOWN else p), distance


def distance_text(distance: float) -> str:
    """How far a projected point is, in words, for readouts."""
    if distance == float("inf"):
        return "at infinity"
    return f"{distance:.3f} from the origin" + (" (off the picture)" if distance > SHOWN else "")


def arc_in_picture(s_start: float, s_quarter: float, samples: int) -> np.ndarray:
    """The angles φ of the part of a great circle c(φ) = cos φ · c(0) + sin φ · c(π/2) that projects inside
    the picture: ``samples`` angles from one edge of the picture to the other, or once round when all of it
    is inside. ``s_start`` and ``s_quarter`` are the scalar parts of c(0) and c(π/2).

    On the circle the scalar part is s(φ) = A cos(φ − φ₀), with A = |(s_start, s_quarter)| and
    φ₀ = atan2(s_quarter, s_start). A point is inside the picture (|p| ≤ :data:`SHOWN`) where
    s ≥ (1 − SHOWN²)/(1 + SHOWN²), since |p|² = (1 − s)/(1 + s): an arc centred on φ₀, which leaves out
    the point nearest −1. Every curve gets the same number of points, so that the page stores a slider's
    steps compactly.
    """
    amplitude, centre = np.hypot(s_start, s_quarter), np.arctan2(s_quarter, s_start)
    edge = (1 - SHOWN**2) / (1 + SHOWN**2)  # the scalar part of the points on the picture's edge
    half_width = np.pi if amplitude <= -edge else np.arccos(edge / amplitude)
    return centre + np.linspace(-half_width, half_width, samples)


def _unit_circles(n: int = 73) -> list[np.ndarray]:
    """The unit sphere's three great circles in the coordinate planes: the image of the pure unit quaternions."""
    t = np.linspace(0, 2 * np.pi, n)
    c, s, z = np.cos(t), np.sin(t), np.zeros(n)
    return [np.c_[c, s, z], np.c_[c, z, s], np.c_[z, c, s]]


def _line3d(points, colour, width=3, scene="scene", dash=None, name=None):
    line = {"color": colour, "width": width}
    if dash:
        line["dash"] = dash
    return dict(type="scatter3d", x=points[:, 0], y=points[:, 1], z=points[:, 2], mode="lines", line=line,
                scene=scene, name=name, showlegend=name is not None, hoverinfo="skip")


def _point3d(point, colour, scene="scene", size=6, text=""):
    return dict(type="scatter3d", x=[point[0]], y=[point[1]], z=[point[2]], mode="markers+text", text=[text],
                textfont={"size": 14}, textposition="top center", marker={"size": size, "color": colour}, scene=scene,
                showlegend=False, hoverinfo="skip")


def _readout_trace(text: str) -> dict:
    """A readout line, shown as text under the figure in the HTML book (quatbook.plots.explorable)."""
    return dict(type="scatter", x=[0.0], y=[0.0], mode="text", text=[text],
                textfont={"family": "monospace", "size": 13}, xaxis="x", yaxis="y", showlegend=False,
                hoverinfo="skip", meta="readout")


def _context_traces(scene: str) -> list:
    """The unit sphere's great circles, in light grey: where the pure unit quaternions (s = 0) go."""
    return [_line3d(circle, "#cccccc", width=2, scene=scene) for circle in _unit_circles()]


def _scene_layout(*limits: float) -> dict:
    """One 3D scene, or two side by side (stacked on a phone by quatbook.plots.explorable), with these axis limits;
    the 2D axes, which only carry the readouts, are hidden."""
    width = 1 / len(limits)
    scenes = {("scene" if n == 0 else f"scene{n + 1}"): scene_layout([n * width, (n + 1) * width], limit=limit,
                                                              domain_y=(0.0, 1.0), ticks=False)
              for n, limit in enumerate(limits)}
    return {**scenes, "height": 460, "showlegend": False, "xaxis": {"visible": False}, "yaxis": {"visible": False}}


def _explorable(traces, values, label, prefix: str, active: int, limits: tuple) -> go.Figure:
    """:func:`~quatbook.plots.interactive.slider_figure` with this chapter's layout and narrow margins."""
    figure = slider_figure(traces, values, label=label, prefix=prefix, active=active, layout=_scene_layout(*limits))
    figure.update_layout(margin={"l": 10, "r": 10, "t": 10, "b": 10})
    return figure


# ------------------------------------------------------------------ one dimension down: the circle onto a line
def plot_circle_projection(fig=None, angles_degrees=(40.0, 120.0, -70.0)):
    """The unit complex numbers (the circle S¹) projected from −1 onto the imaginary axis: one dimension down.

    A unit complex number cos φ + i sin φ is the quaternion [cos φ, sin φ i]; the core's
    :func:`~quatbook.stereographic_projection` sends it to tan(φ/2) on the i axis, where the line
    from −1 through it crosses that axis. (The picture draws the i axis upright, as the complex plane does.)
    """
    import matplotlib.pyplot as plt

    fig = fig or plt.figure(figsize=(WIDTH, WIDTH), layout="constrained")
    ax = fig.subplots()
    phi = np.linspace(0, 2 * np.pi, 361)
    ax.plot(np.cos(phi), np.sin(phi), color="0.5", lw=1.5)
    ax.axhline(0, color="0.8", lw=1)
    ax.axvline(0, color="0.3", lw=1.5)
    ax.plot([-1], [0], "ko")
    ax.annotate("−1, the pole", (-1, 0), xytext=(-1.55, -0.35), fontsize=SMALLEST_PT)
    for angle, colour in zip(angles_degrees, ("tab:blue", "tab:orange", "tab:green")):
        a = np.radians(angle)
        height = float(stereographic_projection([np.cos(a), np.sin(a), 0.0, 0.0])[0])  # tan(φ/2)
        far = (np.cos(a), np.sin(a)) if np.cos(a) > 0 else (0.0, height)  # the line from −1 runs on to the farther one
        ax.plot([-1, far[0]], [0, far[1]], color=colour, lw=1.5)
        ax.plot([np.cos(a)], [np.sin(a)], "o", color=colour)
        ax.plot([0], [height], "s", color=colour)
        ax.annotate(f"φ = {angle:.0f}° → {height:.2f} i".replace("-", "−"), (0, height), xytext=(0.08, height - 0.05),
                    fontsize=SMALLEST_PT, color=colour)
    ax.set_xlim(-1.7, 1.7)
    ax.set_ylim(-1.3, 2.2)
    ax.set_aspect("equal")
    ax.set_xlabel("real part")
    ax.set_ylabel("imaginary part")
    ax.set_title("the circle |z| = 1, projected from −1", fontsize=10)
    return fig


# ------------------------------------------------------------------ the double cover
def double_cover_state(theta_degrees: float, axis=DOUBLE_COVER_AXIS) -> dict:
    """The rotation by θ about the axis, its quaternion and where that projects (eq. 88, then p = v/(1 + s)).

    The projection is tan(θ/4) v̂: the origin at 0°, the unit sphere at 180°, infinity at 360°
    (q = −1), the unit sphere again (on the far side, −v̂) at 540° and the origin at 720°.
    """
    q = from_axis_angle(axis, np.radians(theta_degrees))
    shown, distance = projected(q)
    return {"q": q, "shown": shown, "distance": distance, "theta": theta_degrees}


def _double_cover_text(data) -> str:
    turns = data["theta"] / 360
    return (f"θ = {data['theta']:.0f}° ({turns:.2f} turns): {readout(data['q'])}; "
            f"projected q is {distance_text(data['distance'])}")


@lru_cache(maxsize=1)
def _axis_track() -> np.ndarray:
    """The whole track of the projected q: the axis line, across the picture."""
    unit = DOUBLE_COVER_AXIS / np.linalg.norm(DOUBLE_COVER_AXIS)
    return np.array([-SHOWN * unit, SHOWN * unit])


def _build_double_cover(fig, state):
    left = fig.add_subplot(1, 2, 1, projection="3d")
    setup_axes3d(left, "the object, turned by θ", limit=1.3, tick_labels=False)
    right = fig.add_subplot(1, 2, 2, projection="3d")
    setup_axes3d(right, "its q, projected from −1", limit=SHOWN, tick_labels=False)
    for circle in _unit_circles():
        right.plot(*circle.T, color="0.8", lw=1)
    right.plot(*_axis_track().T, color="0.5", lw=1, ls="--")
    fig.subplots_adjust(bottom=0.12, top=0.9, left=0.0, right=0.97, wspace=0.05)


def draw_double_cover(fig, theta: float = 90.0):
    """Draw the object turned by θ degrees about z (left) and its quaternion in projection (right)."""
    data = double_cover_state(theta)
    left, right = reuse_figure(fig, "double-cover", _build_double_cover)["axes"]
    draw_object(left, data["q"], scale=0.6)
    right.scatter(*data["shown"], color="tab:red", s=30)
    right.plot(*np.array([np.zeros(3), data["shown"]]).T, color="tab:red", lw=2)
    fig.text(0.02, 0.02, _double_cover_text(data), fontsize=8, family="monospace", wrap=True)


def double_cover_figure(step_degrees: float = 1.0) -> go.Figure:
    """The kernel-free double-cover slider: θ from 0° to 720°, the object and its projected quaternion."""
    angles = np.arange(0.0, 720.0 + step_degrees / 2, step_degrees)
    context = _context_traces("scene2") + [_line3d(_axis_track(), "#888888", width=2, scene="scene2", dash="dash")]

    def traces(theta):
        data = double_cover_state(theta)
        mark = "∞" if data["distance"] == float("inf") else ("→ ∞" if data["distance"] > SHOWN else "")
        return (object_traces(data["q"], scene="scene", scale=0.6) + context
                + [_line3d(np.array([np.zeros(3), data["shown"]]), "#d62728", width=5, scene="scene2"),
                   _point3d(data["shown"], "#d62728", scene="scene2", text=mark),
                   _readout_trace(_double_cover_text(data))])

    return _explorable(traces, angles, lambda a: f"{a:.0f}°", "θ = ", int(round(90 / step_degrees)), (1.0, SHOWN))


# ------------------------------------------------------------------ slerp's two ways, on one great circle
@lru_cache(maxsize=1)
def slerp_circle() -> np.ndarray:
    """The projected great circle through chapter 6's q₁ and q₂ (slerp the long way, run on all the way round)."""
    omega = float(np.arccos(np.clip(SLERP_Q1.dot(SLERP_Q2), -1, 1)))  # the 4D angle between them (eq. 68)

    def on_circle(angles):  # slerp at t = φ/Ω is cos φ · q₁ + sin φ · (the unit quaternion ⊥ q₁ towards q₂)
        return slerp(SLERP_Q1, SLERP_Q2, np.asarray(angles) / omega, shortest=False)

    return stereographic_projection(on_circle(arc_in_picture(SLERP_Q1.scalar, float(on_circle(np.pi / 2).scalar), 361)))


def slerp_ways_on_s3(t: float) -> dict:
    """Slerp from q₁ to q₂ at t, the short way and the long way, with where each projects."""
    out = {}
    for name, shortest in (("short", True), ("long", False)):
        q = slerp(SLERP_Q1, SLERP_Q2, t, shortest=shortest)
        out[name] = q
        out[name + "_shown"], out[name + "_distance"] = projected(q)
    return out


def _slerp_text(t: float, data) -> list[str]:
    return [f"t = {t:.2f}. short way (blue): {readout(data['short'])}, {distance_text(data['short_distance'])}",
            f"long way (orange): {readout(data['long'])}, {distance_text(data['long_distance'])}"]


@lru_cache(maxsize=1)
def _slerp_arcs() -> dict:
    ts = np.linspace(0, 1, 121)
    return {name: stereographic_projection(slerp(SLERP_Q1, SLERP_Q2, ts, shortest=name == "short"))
            for name in ("short", "long")}


def _ends() -> dict:
    """q₁, q₂ and −q₂ in projection: the long way ends at q₂, the short way at −q₂ (the same rotation)."""
    return {"q₁": projected(SLERP_Q1)[0], "q₂": projected(SLERP_Q2)[0], "−q₂": projected(-SLERP_Q2)[0]}


def _build_slerp_on_s3(fig, state):
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    setup_axes3d(ax, "slerp from q₁ to q₂, in projection", limit=SHOWN, tick_labels=False)
    ax.plot(*slerp_circle().T, color="0.7", lw=1)
    for name, colour in (("short", "tab:blue"), ("long", "tab:orange")):
        ax.plot(*_slerp_arcs()[name].T, color=colour, lw=2)
    for label, point in _ends().items():
        ax.scatter(*point, color="k", s=12)
        ax.text(*point, " " + label, fontsize=9)
    fig.subplots_adjust(bottom=0.14, top=0.92, left=0.0, right=1.0)


def draw_slerp_on_s3(fig, t: float = 0.5):
    """Draw slerp's short way (blue) and long way (orange) from q₁ to q₂ at t, in projection."""
    data = slerp_ways_on_s3(t)
    ax = reuse_figure(fig, "slerp-on-s3", _build_slerp_on_s3)["axes"][0]
    for name, colour in (("short", "tab:blue"), ("long", "tab:orange")):
        ax.scatter(*data[name + "_shown"], color=colour, s=40)
    fig.text(0.02, 0.02, "\n".join(_slerp_text(t, data)), fontsize=8, family="monospace")


def slerp_on_s3_figure(steps: int = 101) -> go.Figure:
    """The kernel-free slerp slider in projection: both ways from q₁ to q₂ on one great circle, t from 0 to 1."""
    arcs, ends = _slerp_arcs(), _ends()
    fixed = (_context_traces("scene") + [_line3d(slerp_circle(), "#aaaaaa", width=2)]
             + [_line3d(arcs["short"], "#1f77b4", width=6), _line3d(arcs["long"], "#ff7f0e", width=6)]
             + [_point3d(point, "#444444", size=4, text=label) for label, point in ends.items()])

    def traces(t):
        data = slerp_ways_on_s3(t)
        return fixed + [_point3d(data["short_shown"], "#1f77b4", size=8), _point3d(data["long_shown"], "#ff7f0e", size=8),
                        *(_readout_trace(line) for line in _slerp_text(t, data))]

    return _explorable(traces, np.linspace(0, 1, steps), lambda t: f"{t:.2f}", "t = ", steps // 2, (SHOWN,))


# ------------------------------------------------------------------ squad and piecewise slerp, in projection
@lru_cache(maxsize=1)
def squad_paths_on_s3(samples: int = 401) -> dict:
    """SQUAD and piecewise slerp through chapter 7's keys, projected, with the keys' own images."""
    keys = squad_keys()
    u = np.linspace(0, len(keys) - 1, samples)
    return {"u": u, "keys": stereographic_projection(keys),
            "squad": stereographic_projection(squad_path(keys, u)), "slerp": stereographic_projection(slerp_path(keys, u))}


def _squad_text(u: float, on_squad, on_slerp) -> list[str]:
    """The readouts at u: the quaternions at u on SQUAD and on piecewise slerp."""
    return [f"u = {u:.2f}. SQUAD (blue): {readout(on_squad)}", f"piecewise slerp (orange): {readout(on_slerp)}"]


def _build_squad_on_s3(fig, state):
    data = squad_paths_on_s3()
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    limit = max(1.0, 1.05 * float(np.abs(data["keys"]).max()))
    setup_axes3d(ax, "SQUAD (blue) and piecewise slerp (orange), projected", limit=limit, tick_labels=False)
    ax.plot(*data["squad"].T, color="tab:blue", lw=2)
    ax.plot(*data["slerp"].T, color="tab:orange", lw=2)
    ax.scatter(*data["keys"].T, color="k", s=14)
    fig.subplots_adjust(bottom=0.14, top=0.92, left=0.0, right=1.0)


def draw_squad_on_s3(fig, u: float = 1.5):
    """Draw the point u of SQUAD and of piecewise slerp through the keys, in projection."""
    keys = squad_keys()
    ax = reuse_figure(fig, "squad-on-s3", _build_squad_on_s3)["axes"][0]
    on_squad, on_slerp = squad_path(keys, u), slerp_path(keys, u)
    for q, colour in ((on_squad, "tab:blue"), (on_slerp, "tab:orange")):
        ax.scatter(*stereographic_projection(q), color=colour, s=40)
    fig.text(0.02, 0.02, "\n".join(_squad_text(u, on_squad, on_slerp)), fontsize=8, family="monospace")


def squad_on_s3_figure(steps: int = 401) -> go.Figure:
    """The kernel-free squad slider in projection: u along both paths through the five keys."""
    data = squad_paths_on_s3()
    keys = squad_keys()
    limit = max(1.0, 1.05 * float(np.abs(data["keys"]).max()))
    fixed = [_line3d(data["squad"], "#1f77b4", width=5), _line3d(data["slerp"], "#ff7f0e", width=5),
             dict(type="scatter3d", x=data["keys"][:, 0], y=data["keys"][:, 1], z=data["keys"][:, 2],
                  mode="markers+text", text=[f"key {n}" for n in range(len(keys))],
                  marker={"size": 4, "color": "#444444"}, scene="scene", showlegend=False, hoverinfo="skip")]

    def traces(u):
        on_squad, on_slerp = squad_path(keys, u), slerp_path(keys, u)
        return fixed + [_point3d(stereographic_projection(on_squad), "#1f77b4", size=8),
                        _point3d(stereographic_projection(on_slerp), "#ff7f0e", size=8),
                        *(_readout_trace(line) for line in _squad_text(u, on_squad, on_slerp))]

    return _explorable(traces, np.linspace(0, len(keys) - 1, steps), lambda u: f"{u:.2f}", "u = ", steps // 3, (limit,))


# ------------------------------------------------------------------ the circle of rotations taking a to w
def direction(beta_degrees: float, gamma_degrees: float = 0.0) -> np.ndarray:
    """The unit vector w at angle β from the z axis, turned by γ about it."""
    beta, gamma = np.radians(beta_degrees), np.radians(gamma_degrees)
    return np.array([np.sin(beta) * np.cos(gamma), np.sin(beta) * np.sin(gamma), np.cos(beta)])


def fibre(w, samples: int = 121) -> np.ndarray:
    """The projected circle of the rotations taking the z axis to w (:func:`~quatbook.rotations_taking`),
    the part of it inside the picture, as ``samples`` points from one edge of the picture to the other
    (or once round, closed, when all of it is inside).

    The circle is q(τ) = cos τ/2 · q(0) + sin τ/2 · q(π), so its part in the picture is
    :func:`arc_in_picture` in the angle τ/2.
    """
    s0, s1 = (float(rotations_taking(FIBRE_FROM, w, tau).scalar) for tau in (0.0, np.pi))
    return stereographic_projection(rotations_taking(FIBRE_FROM, w, 2 * arc_in_picture(s0, s1, samples)))


@lru_cache(maxsize=1)
def context_fibres() -> list[np.ndarray]:
    """Six fibres over directions on the equator (β = 90°, γ = 0°, 60°, … 300°): circles that link one another."""
    return [fibre(direction(90.0, gamma), samples=121) for gamma in range(0, 360, 60)]


def _fibre_text(beta: float, gamma: float) -> str:
    w = direction(beta, gamma)
    q0 = rotations_taking(FIBRE_FROM, w, 0.0)
    return (f"w = ({w[0]:+.3f}, {w[1]:+.3f}, {w[2]:+.3f}), β = {beta:.0f}° from z. "
            f"The shortest of these rotations: {readout(q0)}")


def _build_fibre(fig, state):
    left = fig.add_subplot(1, 2, 1, projection="3d")
    setup_axes3d(left, "z and w on the unit sphere", limit=1.2, tick_labels=False)
    for circle in _unit_circles():
        left.plot(*circle.T, color="0.8", lw=1)
    left.plot([0, 0], [0, 0], [0, 1], color="k", lw=2)
    right = fig.add_subplot(1, 2, 2, projection="3d")
    setup_axes3d(right, "every q with q z q* = w, projected", limit=SHOWN, tick_labels=False)
    for curve in context_fibres():
        right.plot(*curve.T, color="0.8", lw=1)
    fig.subplots_adjust(bottom=0.12, top=0.9, left=0.0, right=0.97, wspace=0.05)


def draw_fibre(fig, beta: float = 60.0, gamma: float = 0.0):
    """Draw w at β from z (turned by γ about z) on the unit sphere (left) and the circle of rotations taking z to w (right)."""
    left, right = reuse_figure(fig, "fibre", _build_fibre)["axes"]
    w = direction(beta, gamma)
    left.plot([0, w[0]], [0, w[1]], [0, w[2]], color="tab:purple", lw=2.5)
    right.plot(*fibre(w).T, color="tab:purple", lw=2.5)
    fig.text(0.02, 0.02, _fibre_text(beta, gamma), fontsize=8, family="monospace", wrap=True)


def fibre_figure(step_degrees: float = 1.0) -> go.Figure:
    """The kernel-free fibre slider: w tilts from z (β = 0°) to −z (β = 180°); its circle of rotations, projected."""
    betas = np.arange(0.0, 180.0 + step_degrees / 2, step_degrees)
    fixed_left = _context_traces("scene") + [_line3d(np.array([[0, 0, 0], FIBRE_FROM]), "#000000", width=5)]
    fixed_right = [_line3d(curve, "#cccccc", width=2, scene="scene2") for curve in context_fibres()]

    def traces(beta):
        w = direction(beta)
        return (fixed_left + [_line3d(np.array([np.zeros(3), w]), "#9467bd", width=6)] + fixed_right
                + [_line3d(fibre(w), "#9467bd", width=6, scene="scene2"), _readout_trace(_fibre_text(beta, 0.0))])

    return _explorable(traces, betas, lambda b: f"{b:.0f}°", "β = ", int(round(60 / step_degrees)), (1.1, SHOWN))


SLIDERS = {
    "double-cover": LiveSlider("double-cover", draw_double_cover, {"theta": (0.0, 720.0, 5.0, 90.0)}),
    "slerp-on-s3": LiveSlider("slerp-on-s3", draw_slerp_on_s3, {"t": (0.0, 1.0, 0.02, 0.5)}),
    "squad-on-s3": LiveSlider("squad-on-s3", draw_squad_on_s3, {"u": (0.0, 4.0, 0.05, 1.5)}),
    "fibre": LiveSlider("fibre", draw_fibre, {"beta": (0.0, 180.0, 1.0, 60.0), "gamma": (0.0, 360.0, 5.0, 0.0)}),
}

#: The kernel-free figures of the HTML book, by slider name: a live slider of :data:`SLIDERS` and its twin
#: share a name. Both are gathered, with every other chapter's, in :mod:`quatbook.plots`.
HTML_SLIDERS = {"double-cover": double_cover_figure, "slerp-on-s3": slerp_on_s3_figure,
                "squad-on-s3": squad_on_s3_figure, "fibre": fibre_figure}
