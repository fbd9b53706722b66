"""The explorables of interpolation (chapters 6–7), and their readouts computed by the Python core.

* :class:`SlerpExplorable` (ch. 6): q₁ and q₂ as orientations (an axis to drag and an angle each), t
  to scrub; the object turns by slerp (eq. 98), beside nlerp and lerp, the short way or as written.
* :class:`SquadExplorable` (ch. 7): keys to drag (each key turns so that the object's nose follows the
  handle), u to scrub; SQUAD (eq. 101, 103) against piecewise slerp, with the plot of |ω| following u.

In a notebook: ``w = SlerpExplorable(); w`` shows it; ``w.t = 0.25`` moves it and ``w.way = "long"``
takes eq. 98 as written; ``w = SquadExplorable(); w.keyframes`` reads the keys as dragged.
"""

from __future__ import annotations

import math

import numpy as np
import traitlets

from .. import Quaternion, angular_speed, from_axis_angle, lerp, nlerp, slerp, slerp_path, squad_path
from ..plots import interpolation
from .base import Explorable, finite_angle, turned_object, vector_in_picture
from .plane import decimal
from .space import quaternion_text, vector_text

__all__ = ["SlerpExplorable", "SquadExplorable"]


def _start_of(q) -> tuple[list[float], float]:
    """The axis (rounded) and the angle in degrees of a chapter's quaternion: where a figure starts."""
    axis, angle = q.to_axis_angle()
    return [round(float(c), 3) for c in axis], round(math.degrees(float(angle)), 1)


_AXIS1, _ANGLE1 = _start_of(interpolation.SLERP_Q1)
_AXIS2, _ANGLE2 = _start_of(interpolation.SLERP_Q2)


def _turned(q1, q) -> float:
    """How far q has turned the object from q₁, in degrees: twice the 4D angle between them (eq. 68, 88)."""
    return math.degrees(2 * float(q1.angle_to(q)))


class SlerpExplorable(Explorable):
    """Chapter 6: the object turned from q₁ to q₂ by slerp (eq. 98), with nlerp and lerp beside it."""

    figure = "slerp"
    limit = 1.8
    axis1 = traitlets.List(_AXIS1, help="the axis of q₁ (any non-zero length)").tag(sync=True)
    angle1 = traitlets.Float(_ANGLE1, help="the angle of q₁, in degrees").tag(sync=True)
    axis2 = traitlets.List(_AXIS2, help="the axis of q₂ (any non-zero length)").tag(sync=True)
    angle2 = traitlets.Float(_ANGLE2, help="the angle of q₂, in degrees").tag(sync=True)
    t = traitlets.Float(0.25, help="the interpolation parameter, from 0 to 1").tag(sync=True)
    way = traitlets.Enum(["short", "long"], "short", help="short: −q₂ where q₁·q₂ < 0 (§7.1.4); long: eq. 98 as written").tag(sync=True)

    @classmethod
    def constants(cls) -> dict:
        return {"LIMIT": cls.limit, "AXIS_LENGTH": 1.5, **turned_object(0.6),
                "NOSE": (1.2 * interpolation.NOSE).tolist()}  # the nose sticks out of the box, which is 1.2 long

    @traitlets.validate("axis1", "axis2")
    def _direction(self, proposal):
        return vector_in_picture(proposal, math.inf, nonzero=True)

    @traitlets.validate("angle1", "angle2")
    def _angle(self, proposal):
        return finite_angle(proposal)

    @traitlets.validate("t")
    def _between_0_and_1(self, proposal):
        t = proposal["value"]
        if not 0 <= t <= 1:
            raise ValueError(f"t must lie in [0, 1]; got {t!r}.")
        return t

    def describe(self) -> list[str]:
        units = [[c / math.hypot(*axis) for c in axis] for axis in (self.axis1, self.axis2)]
        q1, q2 = (from_axis_angle(unit, math.radians(angle)) for unit, angle in zip(units, (self.angle1, self.angle2)))
        short = self.way == "short"
        target = -q2 if short and float(q1.dot(q2)) < 0 else q2
        slerped = slerp(q1, q2, self.t, shortest=short)
        lerped = lerp(q1, target, self.t)
        total = _turned(q1, target)
        of = f"of {decimal(total, 1)}°"
        try:
            nlerped = nlerp(q1, q2, self.t, shortest=short)
            nlerp_line = f"nlerp: {quaternion_text(nlerped.components)}, turned {decimal(_turned(q1, nlerped), 1)}° {of}"
        except ValueError:  # (1 − t) q₁ + t q₂ = 0
            nlerp_line = "nlerp: none, since (1 − t) q₁ + t q₂ = 0 has no direction"
        return [*(f"q{'₁₂'[n]} = {decimal(angle, 1)}° about {vector_text(unit)} = {quaternion_text(q.components)}"
                  for n, (unit, angle, q) in enumerate(zip(units, (self.angle1, self.angle2), (q1, q2)))),
                f"q₁·q₂ = {decimal(float(q1.dot(q2)))}; t = {decimal(self.t, 2)}",
                f"slerp: {quaternion_text(slerped.components)}, turned {decimal(_turned(q1, slerped), 1)}° {of}",
                nlerp_line,
                f"lerp: {quaternion_text(lerped.components)}, |lerp| = {decimal(float(np.asarray(lerped.norm())))}"]


#: The step of u over which the readout measures |ω| (the page uses the same, from constants()).
SPEED_STEP = 1e-3


def keys_in_picture(proposal, count: int) -> list[list[float]]:
    """``count`` key orientations, each four finite numbers [s, x, y, z] and not all 0, or a ValueError
    that names the key (a trait's validation: the widget keeps its old keys)."""
    value = proposal["value"]
    try:
        keys = [[float(c) for c in key] for key in value]
    except (TypeError, ValueError):
        raise ValueError(f"keyframes must be {count} quaternions [s, x, y, z]; got {value!r}.") from None
    if len(keys) != count or any(len(key) != 4 for key in keys):
        raise ValueError(f"keyframes must be {count} quaternions [s, x, y, z]; got {value!r}.")
    for n, key in enumerate(keys):
        if not all(math.isfinite(c) for c in key):
            raise ValueError(f"key q{n} = {key} must be finite.")
        if not any(key):
            raise ValueError(f"key q{n} is the zero quaternion, which is no orientation.")
    return keys


class SquadExplorable(Explorable):
    """Chapter 7: SQUAD (eq. 103) against piecewise slerp (eq. 98) through five keys, and |ω| along u."""

    figure = "squad"
    parts = ("key_paths",)
    limit = 1.6
    # (not ``keys``: a widget's ``keys`` are the names of its synced traits)
    keyframes = traitlets.List([[round(float(c), 4) for c in key] for key in interpolation.squad_keys().as_array()],
                               help="the five key orientations [s, x, y, z]").tag(sync=True)
    u = traitlets.Float(1.5, help="where along the path: key i at u = i").tag(sync=True)

    @classmethod
    def constants(cls) -> dict:
        return {"LIMIT": cls.limit, **turned_object(0.5),
                "NOSE": (1.2 * interpolation.NOSE).tolist(), "STEP": SPEED_STEP}

    @traitlets.validate("keyframes")
    def _keys(self, proposal):
        return keys_in_picture(proposal, len(interpolation.SQUAD_KEYS_AXIS_ANGLE))

    @traitlets.validate("u")
    def _along(self, proposal):
        u, last = proposal["value"], len(self.keyframes) - 1
        if not 0 <= u <= last:
            raise ValueError(f"u must lie in [0, {last}] for {last + 1} keys; got {u!r}.")
        return u

    def describe(self) -> list[str]:
        keys, u, last = Quaternion.from_array(np.array(self.keyframes)), self.u, len(self.keyframes) - 1
        i = min(math.floor(u), last - 1)
        ends = (u, u + SPEED_STEP) if u + SPEED_STEP <= last else (u - SPEED_STEP, u)

        def speed(path) -> float:
            return float(np.degrees(angular_speed(path(keys, np.array(ends)), SPEED_STEP))[0])

        return [f"u = {decimal(u, 2)}: from q{'₀₁₂₃₄₅₆₇₈₉'[i]} to q{'₀₁₂₃₄₅₆₇₈₉'[i + 1]}, t = {decimal(u - i, 2)}",
                f"SQUAD: {quaternion_text(squad_path(keys, u).components)}",
                f"piecewise slerp: {quaternion_text(slerp_path(keys, u).components)}",
                f"|ω|: SQUAD {decimal(speed(squad_path), 1)}°, piecewise slerp {decimal(speed(slerp_path), 1)}° per unit u"]
