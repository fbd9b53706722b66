"""Chapter 9's drawings: the unit quaternions as the 3-sphere S³, seen by stereographic projection.

Every point drawn is computed by the core (:func:`~quatbook.stereographic_projection`,
:func:`~quatbook.from_axis_angle`, :func:`~quatbook.rotations_taking`); this module clips what runs
off to infinity (:func:`projected`) and draws the static picture of the circle projected
(:func:`plot_circle_projection`). The chapter's four figures are explorables
(:mod:`quatbook.explorables.hypersphere`), which read :data:`SHOWN`, :func:`projected` and
:func:`distance_text` for their readouts.

A projected point farther out than :data:`SHOWN` is drawn on the edge of that ball, and its
readout says how far it really is (or that it is at infinity).
"""

from __future__ import annotations

import numpy as np

from quatbook import from_axis_angle, stereographic_projection

from .style import SMALLEST_PT, WIDTH

#: Projected points are drawn out to this distance from the origin; farther ones sit on its edge.
SHOWN = 2.5
#: A point projected farther out than this is −1 up to rounding (|v| < 2e-12 on the sphere): at infinity.
#: from_axis_angle(axis, 2π) is [−1, 1.2e-16 v̂], since sin π is 1.2e-16 in floating point.
AT_INFINITY = 1e12
#: The axis of the double-cover figure.
DOUBLE_COVER_AXIS = np.array([0.0, 0.0, 1.0])
#: The fibre figure's fixed direction d (the z axis): the fibres are of the rotations taking d to w.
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



# ------------------------------------------------------------------ the circle of rotations taking a to w
def direction(chi_degrees: float, xi_degrees: float = 0.0) -> np.ndarray:
    """The unit vector w at angle β from the z axis, turned by γ about it."""
    chi, xi = np.radians(chi_degrees), np.radians(xi_degrees)
    return np.array([np.sin(chi) * np.cos(xi), np.sin(chi) * np.sin(xi), np.cos(chi)])
