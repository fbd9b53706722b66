"""The explorables of the 3-sphere (chapter 9), and their readouts computed by the Python core.

Each pairs an object (its orientation) with its quaternion on S³ seen by stereographic projection
(``s3_view.js``; :func:`quatbook.stereographic_projection`), the two scenes on one camera:

* :class:`DoubleCoverExplorable`: the object turned by θ about v̂, and q running out to infinity at
  360° and back by 720°; drag the axis, or q itself anywhere in the projection.
* :class:`SlerpOnS3Explorable`: chapter 6's short and long ways as two arcs of one great circle.
* :class:`SquadOnS3Explorable`: chapter 7's SQUAD and piecewise slerp through the five keys.
* :class:`FibreExplorable`: the circle of all rotations that take z to w (eq. fibre), among the
  circles of the Hopf fibration; drag w, or q(τ) along its circle.
"""

from __future__ import annotations

import math

import traitlets

from .. import from_axis_angle, rotations_taking, slerp, slerp_path, squad_path, stereographic_projection
from ..plots import hypersphere as drawings
from ..plots import interpolation
from .base import Explorable, turned_object, vector_in_picture
from .euler import angle_in
from .plane import decimal
from .space import quaternion_text, vector_text

__all__ = ["DoubleCoverExplorable", "SlerpOnS3Explorable", "SquadOnS3Explorable", "FibreExplorable"]

_SUBSCRIPTS = "₀₁₂₃₄₅₆₇₈₉"


def projected_text(q) -> str:
    """The readout's line for where q projects (the twin of s3_view.js's projectedText)."""
    shown, distance = drawings.projected(q)
    if distance == math.inf:
        return "p: at infinity (q = −1, the pole)"
    return f"p = {vector_text(stereographic_projection(q))}, {drawings.distance_text(distance)}"


class _OnS3(Explorable):
    """What chapter 9's figures share: the picture's extent, the object, and the ball that is shown."""

    parts = ("s3_view",)
    limit = drawings.SHOWN

    @classmethod
    def constants(cls) -> dict:
        return {"LIMIT": cls.limit, "SHOWN": drawings.SHOWN, "AT_INFINITY": drawings.AT_INFINITY,
                **turned_object(0.6)}


class DoubleCoverExplorable(_OnS3):
    """Chapter 9: the object turned by θ about v̂, and q = [cos θ/2, sin θ/2 v̂] projected, for θ from 0° to 720°."""

    figure = "double_cover"
    axis = traitlets.List(drawings.DOUBLE_COVER_AXIS.tolist(), help="the axis v (any non-zero length)").tag(sync=True)
    theta = traitlets.Float(90.0, help="the angle θ in degrees, from 0 to 720").tag(sync=True)
    _theta = traitlets.validate("theta")(angle_in(0, 720))

    @traitlets.validate("axis")
    def _direction(self, proposal):
        return vector_in_picture(proposal, math.inf, nonzero=True)

    def describe(self) -> list[str]:
        unit = [c / math.hypot(*self.axis) for c in self.axis]
        q = from_axis_angle(unit, math.radians(self.theta))
        return [f"θ = {decimal(self.theta, 1)}° about v̂ = {vector_text(unit)} ({decimal(self.theta / 360, 2)} turns)",
                f"q = [cos θ/2, sin θ/2 v̂] = {quaternion_text(q.components)}", projected_text(q)]


class SlerpOnS3Explorable(_OnS3):
    """Chapter 9: slerp from chapter 6's q₁ to q₂, the short way and as written, on one projected great circle."""

    figure = "slerp_on_s3"
    t = traitlets.Float(0.5, help="the interpolation parameter, from 0 to 1").tag(sync=True)
    way = traitlets.Enum(["short", "long"], "short", help="which way the object takes").tag(sync=True)
    _t = traitlets.validate("t")(angle_in(0, 1))

    @classmethod
    def constants(cls) -> dict:
        q1, q2 = interpolation.SLERP_Q1, interpolation.SLERP_Q2
        return {**super().constants(), "Q1": q1.as_array().tolist(), "Q2": q2.as_array().tolist(),
                "OMEGA": math.degrees(float(q1.angle_to(q2)))}

    def describe(self) -> list[str]:
        ways = {name: slerp(interpolation.SLERP_Q1, interpolation.SLERP_Q2, self.t, shortest=name == "short") for name in ("short", "long")}
        return [f"t = {decimal(self.t, 2)}; the object takes {'the short way' if self.way == 'short' else 'the long way'}",
                *(f"{name} way: q = {quaternion_text(q.components)}, {projected_text(q)}" for name, q in ways.items())]


class SquadOnS3Explorable(_OnS3):
    """Chapter 9: SQUAD and piecewise slerp through chapter 7's five keys, in projection."""

    figure = "squad_on_s3"
    parts = ("s3_view", "key_paths")
    u = traitlets.Float(1.5, help="where along the path: key i at u = i").tag(sync=True)
    _u = traitlets.validate("u")(angle_in(0, len(interpolation.SQUAD_KEYS_AXIS_ANGLE) - 1))

    @classmethod
    def constants(cls) -> dict:
        return {**super().constants(), "KEYS": interpolation.squad_keys().as_array().tolist()}

    def describe(self) -> list[str]:
        keys, u = interpolation.squad_keys(), self.u
        i = min(math.floor(u), len(keys) - 2)
        return [f"u = {decimal(u, 2)}: from q{_SUBSCRIPTS[i]} to q{_SUBSCRIPTS[i + 1]}",
                f"SQUAD: q = {quaternion_text(squad_path(keys, u).components)}, {projected_text(squad_path(keys, u))}",
                f"piecewise slerp: q = {quaternion_text(slerp_path(keys, u).components)}, {projected_text(slerp_path(keys, u))}"]


class FibreExplorable(_OnS3):
    """Chapter 9: every rotation that takes z to w, q(τ) = q₀ [cos τ/2, sin τ/2 ẑ] (eq. fibre), projected."""

    figure = "fibre"
    chi = traitlets.Float(60.0, help="χ, the angle of w from z, in degrees").tag(sync=True)
    xi = traitlets.Float(0.0, help="ξ, w turned about z, in degrees").tag(sync=True)
    tau = traitlets.Float(90.0, help="the twist τ about z, in degrees, from 0 to 720").tag(sync=True)
    _chi = traitlets.validate("chi")(angle_in(0, 180))
    _xi = traitlets.validate("xi")(angle_in(0, 360))
    _tau = traitlets.validate("tau")(angle_in(0, 720))

    def describe(self) -> list[str]:
        w = drawings.direction(self.chi, self.xi)
        q0 = rotations_taking(drawings.FIBRE_FROM, w, 0.0)
        q = rotations_taking(drawings.FIBRE_FROM, w, math.radians(self.tau))
        return [f"w = {vector_text(w)}: χ = {decimal(self.chi, 1)}° from z, ξ = {decimal(self.xi, 1)}°",
                f"q₀ = rotation_between(z, w) = {quaternion_text(q0.components)}",
                f"τ = {decimal(self.tau, 1)}°: q(τ) = q₀ [cos τ/2, sin τ/2 ẑ] = {quaternion_text(q.components)}",
                f"q(τ) z q(τ)* = {vector_text(q.rotate(drawings.FIBRE_FROM))}", projected_text(q)]
