"""The explorable of chapter 10: left and right multiplication as turns of two planes of ℝ⁴.

:class:`TwoPlanesExplorable`: q = [cos α, sin α v̂]. p ↦ qp turns the plane of 1 and v̂ by α and the
plane of space perpendicular to v̂ by α; p ↦ pq⁻¹ turns the first by −α and the second by α; the
sandwich q p q⁻¹ (their product) turns the first by 0 and the second by 2α: a turn of space by 2α.
The readout measures each turn from the matrices [q]_L and [q⁻¹]_R of :mod:`quatbook.four_dimensions`,
and the page from the same formulas, compiled.
"""

from __future__ import annotations

import math

import numpy as np
import traitlets

from .. import Quaternion
from ..four_dimensions import left_multiplication_matrix, right_multiplication_matrix
from .base import finite_angle, turned_object
from .plane import decimal
from .space import AxisAndVector, quaternion_text, vector_text

__all__ = ["TwoPlanesExplorable", "plane_basis", "signed_degrees"]


def plane_basis(unit, p) -> tuple[np.ndarray, np.ndarray]:
    """u and u′ = v̂ × u, a basis of the plane perpendicular to v̂: u along p's part perpendicular to v̂,
    or, for a p along v̂, along v̂ × e for the coordinate axis e least aligned with v̂."""
    unit, p = np.asarray(unit, dtype=float), np.asarray(p, dtype=float)
    perpendicular = p - (p @ unit) * unit
    length = math.hypot(*perpendicular)
    if length <= 1e-9 * max(1.0, math.hypot(*p)):
        perpendicular = np.cross(unit, np.eye(3)[int(np.argmin(np.abs(unit)))])
        length = math.hypot(*perpendicular)
    u = perpendicular / length
    return u, np.cross(unit, u)


def signed_degrees(radians: float) -> str:
    """An angle of (−180°, 180°] as the page writes a turn: ``+40.0°``, ``−40.0°``, ``0.0°``."""
    text = decimal(math.degrees(radians), 1)
    return ("+" if float(text.replace("−", "-")) > 0 else "") + text + "°"


class TwoPlanesExplorable(AxisAndVector):
    """Chapter 10: the two planes that p ↦ qp, p ↦ pq⁻¹ and p ↦ q p q⁻¹ turn, for q = [cos α, sin α v̂]."""

    figure = "two_planes"
    alpha = traitlets.Float(40.0, help="the angle α inside q, in degrees").tag(sync=True)
    axis = traitlets.List([0.3, 0.2, 1.0], help="the axis v (any non-zero length)").tag(sync=True)
    p = traitlets.List([1.2, 0.0, 0.4], help="the vector p, whose part perpendicular to v̂ gives u").tag(sync=True)

    @classmethod
    def constants(cls) -> dict:
        return {"LIMIT": cls.limit, "AXIS_LENGTH": 1.6, **turned_object(0.7)}

    @traitlets.validate("alpha")
    def _angle(self, proposal):
        return finite_angle(proposal)

    def describe(self) -> list[str]:
        unit = np.array(self.axis) / math.hypot(*self.axis)
        alpha = math.radians(self.alpha)
        q = Quaternion.from_scalar_vector(math.cos(alpha), math.sin(alpha) * unit)
        u, w = plane_basis(unit, self.p)
        one, u4 = np.array([1.0, 0, 0, 0]), np.concatenate([[0.0], u])
        left, right = left_multiplication_matrix(q), right_multiplication_matrix(q.inverse())

        def turns(matrix):
            """The turn of the plane of 1 and v̂ (where 1 goes) and of the plane ⊥ v̂ (where u goes)."""
            image_of_one, image_of_u = matrix @ one, matrix @ u4
            return (signed_degrees(math.atan2(image_of_one[1:] @ unit, image_of_one[0])),
                    signed_degrees(math.atan2(image_of_u[1:] @ w, image_of_u[1:] @ u)))

        (a1, b1), (a2, b2), (a3, b3) = turns(left), turns(right), turns(left @ right)
        return [f"α = {decimal(self.alpha, 1)}° about v̂ = {vector_text(unit)}",
                f"q = [cos α, sin α v̂] = {quaternion_text(q.components)}",
                f"p ↦ qp turns the plane of 1 and v̂ by {a1}, the plane ⊥ v̂ by {b1}",
                f"p ↦ pq⁻¹ turns them by {a2} and {b2}",
                f"p ↦ q p q⁻¹ turns them by {a3} and {b3}",
                f"p = {vector_text(self.p)}, p′ = q p q⁻¹ = {vector_text(q.rotate(self.p))}"]
