"""The explorables of rotations in space (chapter 5 on), and their readouts computed by the Python core.

* :class:`ProductOrderExplorable` (ch. 4): p = [cos α_p, sin α_p â] and q = [cos α_q, sin α_q b̂],
  with the axes to drag; pq and qp side by side, differing by [0, 2 a × b] (eq. 31, 38).
* :class:`HalfAngleExplorable` (ch. 5): q = [cos α, sin α v̂], the rotor's analogue with no half angle
  (eq. 71); qp (eq. 82) leaves the circle of true rotations, q p q⁻¹ (eq. 86) turns p by 2α. Two
  scenes, one camera.
* :class:`AxisAngleExplorable` (ch. 5): drag the axis v̂ on its sphere, the vector p, and the angle θ;
  q = [cos θ/2, sin θ/2 v̂] turns p to p′ = q p q⁻¹ and turns a box with it (eq. 86–88).

Their scenes are drawn in SVG by the runtime's orthographic camera, which the reader turns (drag the
background with a mouse, or the arrow keys on the scene); see ``runtime.js``.
"""

from __future__ import annotations

import math

import traitlets

from .. import Quaternion
from ..plots.algebra import polar_quaternion
from ..plots.rotation import turned_about
from .base import Explorable, finite_angle, turned_object, vector_in_picture
from .plane import decimal

__all__ = ["AxisAngleExplorable", "HalfAngleExplorable", "ProductOrderExplorable"]


def vector_text(v, digits: int = 3) -> str:
    """(x, y, z) as the page writes a vector: ``(0.500, 0.866, 0.000)``."""
    return "(" + ", ".join(decimal(float(c), digits) for c in v) + ")"


def quaternion_text(q, digits: int = 3) -> str:
    """[s, x, y, z] as the page writes a quaternion."""
    return "[" + ", ".join(decimal(float(c), digits) for c in q) + "]"


class ProductOrderExplorable(Explorable):
    """Chapter 4: pq next to qp (eq. 31) for p = [cos α_p, sin α_p â], q = [cos α_q, sin α_q b̂]; pq − qp = [0, 2 a × b]."""

    figure = "product_order"
    limit = 1.3
    alpha_p = traitlets.Float(60.0, help="the angle α_p inside p, in degrees").tag(sync=True)
    axis_p = traitlets.List([1.0, 0.0, 0.0], help="the axis of p (any non-zero length)").tag(sync=True)
    alpha_q = traitlets.Float(45.0, help="the angle α_q inside q, in degrees").tag(sync=True)
    axis_q = traitlets.List([0.0, 1.0, 0.0], help="the axis of q (any non-zero length)").tag(sync=True)

    @traitlets.validate("axis_p", "axis_q")
    def _direction(self, proposal):
        return vector_in_picture(proposal, math.inf, nonzero=True)

    @traitlets.validate("alpha_p", "alpha_q")
    def _angle(self, proposal):
        return finite_angle(proposal)

    def describe(self) -> list[str]:
        p, q = (polar_quaternion(math.radians(alpha), [c / math.hypot(*axis) for c in axis])  # math.hypot: no overflow
                for alpha, axis in ((self.alpha_p, self.axis_p), (self.alpha_q, self.axis_q)))
        return [f"p = [cos α_p, sin α_p â] = {quaternion_text(p.components)}",
                f"q = [cos α_q, sin α_q b̂] = {quaternion_text(q.components)}",
                f"pq = {quaternion_text((p * q).components)}", f"qp = {quaternion_text((q * p).components)}",
                f"pq − qp = [0, 2 a × b] = {quaternion_text((p * q - q * p).components)}"]


class AxisAndVector(Explorable):
    """What chapter 5's two figures share: an axis v (any non-zero length) and a vector p inside the scene."""

    limit = 2.2

    @traitlets.validate("axis")
    def _direction(self, proposal):
        return vector_in_picture(proposal, math.inf, nonzero=True)

    @traitlets.validate("p")
    def _in_scene(self, proposal):
        return vector_in_picture(proposal, self.limit)


class HalfAngleExplorable(AxisAndVector):
    """Chapter 5: qp (eq. 82) next to q p q⁻¹ (eq. 86) for q = [cos α, sin α v̂] (eq. 71): the sandwich turns by 2α."""

    figure = "half_angle"
    alpha = traitlets.Float(45.0, help="the angle α inside q, in degrees").tag(sync=True)
    axis = traitlets.List([1.0, 0.0, 1.0], help="the axis v (any non-zero length)").tag(sync=True)
    p = traitlets.List([2.0, 0.0, 0.0], help="the vector p").tag(sync=True)

    @classmethod
    def constants(cls) -> dict:
        return {"LIMIT": cls.limit, "AXIS_LENGTH": 1.6}

    @traitlets.validate("alpha")
    def _angle(self, proposal):
        return finite_angle(proposal)

    def describe(self) -> list[str]:
        unit = [c / math.hypot(*self.axis) for c in self.axis]
        alpha = math.radians(self.alpha)
        q = Quaternion.from_scalar_vector(math.cos(alpha), [math.sin(alpha) * c for c in unit])  # eq. 71
        p = Quaternion.pure(self.p)

        def line(name, product):
            return (f"{name}: real part {decimal(float(product.scalar))}, |vector part| {decimal(math.hypot(*product.vector))}, "
                    f"turned about v̂ {decimal(turned_about(unit, self.p, product.vector), 1)}°")

        return [f"α = {decimal(self.alpha, 1)}° about v̂ = {vector_text(unit)}",
                f"q = [cos α, sin α v̂] = {quaternion_text(q.components)}", f"p = {vector_text(self.p)}",
                line("qp", q * p), line("q p q⁻¹", q * p * q.inverse())]


class AxisAngleExplorable(AxisAndVector):
    """Chapter 5: p and a box turned by q = [cos θ/2, sin θ/2 v̂] (eq. 88), p′ = q p q⁻¹ (eq. 86)."""

    figure = "axis_angle"
    axis = traitlets.List([0.0, 0.0, 1.0], help="the axis v (any non-zero length)").tag(sync=True)
    angle = traitlets.Float(60.0, help="the angle θ in degrees").tag(sync=True)
    p = traitlets.List([1.2, 0.0, 0.6], help="the vector p to turn").tag(sync=True)

    @classmethod
    def constants(cls) -> dict:
        return {"LIMIT": cls.limit, "AXIS_LENGTH": 1.6, **turned_object(0.7)}

    @traitlets.validate("angle")
    def _angle(self, proposal):
        return finite_angle(proposal)

    def describe(self) -> list[str]:
        q = Quaternion.from_axis_angle(self.axis, math.radians(self.angle))
        unit = [c / math.hypot(*self.axis) for c in self.axis]
        return [f"θ = {decimal(self.angle, 1)}° about v̂ = {vector_text(unit)}",
                f"q = [cos θ/2, sin θ/2 v̂] = {quaternion_text(q.components)}",
                f"p = {vector_text(self.p)}",
                f"p′ = q p q⁻¹ = {vector_text(q.rotate(self.p))}"]
