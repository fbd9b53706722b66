"""The explorables of Euler angles (chapter 8), and their readouts computed by the Python core.

* :class:`GimbalExplorable`: yaw, pitch and roll as three rings to turn by their handles; at pitch
  ±90° the roll ring lands on the yaw ring and the lost direction is drawn (gimbal lock).
* :class:`SameMotionExplorable`: yaw and roll moved together (ψ = φ = a) at a pitch of your choice
  and at 90°, where the object does not move. Two scenes, one camera.

Both draw the rings with ``gimbal_rings.js``; the angles follow the core's intrinsic z-y′-x″
sequence (:func:`quatbook.from_euler`, :func:`quatbook.to_euler`).
"""

from __future__ import annotations

import math

import traitlets

from .. import from_euler, to_euler
from ..plots import euler as drawings
from .base import Explorable, turned_object
from .plane import decimal
from .space import quaternion_text

__all__ = ["GimbalExplorable", "SameMotionExplorable"]


def angle_in(lowest: float, highest: float):
    """A trait validation: an angle in degrees in [lowest, highest], or a ValueError that names it."""
    def validate(self, proposal):
        angle = proposal["value"]
        if not lowest <= angle <= highest:  # NaN fails too
            raise ValueError(f"{proposal['trait'].name} must be an angle in [{lowest:g}°, {highest:g}°]; got {angle!r}.")
        return angle
    return validate


class _Rings(Explorable):
    """What chapter 8's two figures share: the rings' radii, the object and the scene's extent."""

    limit = 2.0

    @classmethod
    def constants(cls) -> dict:
        return {"LIMIT": cls.limit, "RADII": drawings.RADII, **turned_object(0.7)}


class GimbalExplorable(_Rings):
    """Chapter 8: the three turns of from_euler(ψ, β, φ) as rings; gimbal lock at β = ±90°."""

    figure = "gimbal"
    parts = ("gimbal_rings",)
    yaw = traitlets.Float(30.0, help="yaw ψ about z, in degrees").tag(sync=True)
    pitch = traitlets.Float(40.0, help="pitch β about the new y, in degrees").tag(sync=True)
    roll = traitlets.Float(20.0, help="roll φ about the newest x, in degrees").tag(sync=True)
    _yaw_and_roll = traitlets.validate("yaw", "roll")(angle_in(-180, 180))
    _pitch = traitlets.validate("pitch")(angle_in(-90, 90))

    def describe(self) -> list[str]:
        data = drawings.gimbal_axes(self.yaw, self.pitch, self.roll)
        back = to_euler(data["q"], atol=1e-6)
        return [f"yaw ψ = {decimal(self.yaw, 0)}°, pitch β = {decimal(self.pitch, 0)}°, roll φ = {decimal(self.roll, 0)}°",
                f"q = from_euler(ψ, β, φ) = {quaternion_text(data['q'].components)}",
                f"angle between the yaw axis and the roll axis: {decimal(data['axes_angle'], 1)}°",
                f"to_euler(q) gives back ({', '.join(f'{decimal(math.degrees(float(a)), 1)}°' for a in back)})"]


class SameMotionExplorable(_Rings):
    """Chapter 8: yaw = roll = a at a free pitch and at pitch 90°, where only ψ − φ counts."""

    figure = "same_motion"
    parts = ("gimbal_rings",)
    a = traitlets.Float(30.0, help="yaw = roll = a, in degrees").tag(sync=True)
    pitch = traitlets.Float(60.0, help="the first scene's pitch, in degrees").tag(sync=True)
    _a = traitlets.validate("a")(angle_in(0, 90))
    _pitch = traitlets.validate("pitch")(angle_in(-90, 90))

    def describe(self) -> list[str]:
        free, locked = (from_euler(*(math.radians(angle) for angle in (self.a, pitch, self.a))) for pitch in (self.pitch, 90.0))
        return [f"yaw = roll = a = {decimal(self.a, 0)}°", f"pitch {decimal(self.pitch, 0)}°: q = {quaternion_text(free.components)}",
                f"pitch 90°: q = {quaternion_text(locked.components)}"]
