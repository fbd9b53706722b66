"""Figures and sliders for interpolation (article §7): SLERP, its two pitfalls, and SQUAD.

All orientations are computed by the core (:func:`~quatbook.slerp`,
:func:`~quatbook.squad_path`, :func:`~quatbook.slerp_path` …); this module draws them.

Chapter 6's figure (slerp beside nlerp and lerp, the short way or as written) is the explorable
:class:`quatbook.explorables.interpolation.SlerpExplorable`; :func:`slerp_ways` gives the chapter's
table of the short and the long way between :data:`SLERP_Q1` and :data:`SLERP_Q2`.

Chapter 7's figure (SQUAD against piecewise slerp through keys to drag) is the explorable
:class:`quatbook.explorables.interpolation.SquadExplorable`; :func:`squad_keys` gives its five keys,
:func:`squad_comparison` and :func:`plot_angular_velocity` the chapter's plot of ω.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from quatbook import (Quaternion, angular_speed, from_axis_angle, lerp, make_continuous, nlerp, slerp, slerp_path,
                      squad_path)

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
