"""Figures and sliders for Euler angles and gimbal lock (article §7 intro and §8).

The Euler angles are the core's intrinsic z-y′-x″ sequence (yaw ψ about z, pitch β
about the new y, roll φ about the newest x; :func:`~quatbook.from_euler`; the book writes
β for the pitch, which many texts call θ). For each set of angles the figure draws the
three axes the rotations turn about, in the world frame, with the circle each rotation
moves along. At β = ±90° the roll axis lands on the line of the yaw axis (on −z at +90°,
where yaw and roll turn opposite ways and only ψ − φ counts; on +z at −90°, where they turn
the same way and only ψ + φ counts): two sliders then act along one line, and one degree of
freedom is lost.

Chapter 8's two figures are explorables (:mod:`quatbook.explorables.euler`), which draw a ring of
:data:`RADII` round each axis; :func:`gimbal_axes` is what their readout reads.
"""

from __future__ import annotations

import numpy as np
from quatbook import from_euler, is_gimbal_locked, to_euler

#: The radii of the yaw, pitch and roll rings: nested, like the gimbals of a platform.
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
