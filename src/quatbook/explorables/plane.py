"""The explorables of the complex plane (chapters 1–3), and their readouts computed by the Python core.

* :class:`ComplexOperations` (ch. 1): drag z₁ and z₂; their sum, difference, product or quotient follows.
* :class:`PowersOfI` (ch. 2): step n through the powers iⁿ, and drag z to see i·z as a quarter turn.
* :class:`RotorExplorable` (ch. 3): drag the rotor q = cos θ + i sin θ round the unit circle, and
  the point p that it turns (eq. 21–22).

In a notebook: ``w = ComplexOperations(); w`` shows it; ``w.z1 = [2, -1]`` moves z₁ and ``w.z1``
reads where the reader dragged it.
"""

from __future__ import annotations

import math

import traitlets

from .. import complex_plane as cp
from .base import Explorable, finite_angle, point_in_picture

__all__ = ["ComplexOperations", "PowersOfI", "RotorExplorable"]

#: The operations of ComplexOperations, with the core function and the symbol of each.
OPERATIONS = {"sum": (cp.add, "z₁ + z₂"), "difference": (cp.subtract, "z₁ − z₂"),
              "product": (cp.multiply, "z₁z₂"), "quotient": (cp.divide, "z₁/z₂")}


def decimal(x: float, digits: int = 3) -> str:
    """x with ``digits`` decimals and a true minus sign, as the page writes it (−0.000 reads 0.000)."""
    text = f"{x:.{digits}f}"
    return f"{0:.{digits}f}" if float(text) == 0 else text.replace("-", "−")


def complex_text(z, digits: int = 3) -> str:
    """a + bi as the page writes it: ``3.000 + 1.000i``, ``0.500 − 0.866i``."""
    imaginary = decimal(abs(z.im), digits)
    negative = z.im < 0 and float(imaginary) != 0
    return f"{decimal(z.re, digits)} {'−' if negative else '+'} {imaginary}i"


def superscript(n: int) -> str:
    """n as a superscript, as the page writes iⁿ: 3 → ³, −2 → ⁻²."""
    return str(n).translate(str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"))


class ComplexOperations(Explorable):
    """Chapter 1: z₁ and z₂ on the plane, and z₁ + z₂, z₁ − z₂, z₁z₂ or z₁/z₂ (eq. 5, 6, 8, 13)."""

    figure = "complex_operations"
    limit = 5.0
    z1 = traitlets.List([3.0, 1.0]).tag(sync=True)
    z2 = traitlets.List([1.0, 2.0]).tag(sync=True)
    operation = traitlets.Enum(list(OPERATIONS), "sum").tag(sync=True)

    @traitlets.validate("z1", "z2")
    def _in_picture(self, proposal):
        return point_in_picture(proposal, self.limit)

    def describe(self) -> list[str]:
        z1, z2 = cp.ComplexNumber(*self.z1), cp.ComplexNumber(*self.z2)
        lines = [f"z₁ = {complex_text(z1)}, |z₁| = {decimal(cp.absolute(z1))}",
                 f"z₂ = {complex_text(z2)}, |z₂| = {decimal(cp.absolute(z2))}"]
        operation, symbol = OPERATIONS[self.operation]
        if self.operation == "quotient" and z2 == (0, 0):
            return lines + [f"{symbol}: none, since z₂ = 0"]
        return lines + [f"{symbol} = {complex_text(operation(z1, z2))}"]


class PowersOfI(Explorable):
    """Chapter 2: iⁿ for an integer n (eq. 14–15), and z beside i·z, a quarter turn (eq. 16)."""

    figure = "powers_of_i"
    n = traitlets.Int(1).tag(sync=True)
    z = traitlets.List([2.0, 1.0]).tag(sync=True)

    @traitlets.validate("z")
    def _in_picture(self, proposal):
        return point_in_picture(proposal, self.limit)

    @traitlets.validate("n")
    def _in_range(self, proposal):
        n = proposal["value"]
        if not -8 <= n <= 8:
            raise ValueError(f"n must be an integer from −8 to 8; got {n}.")
        return n

    def describe(self) -> list[str]:
        z = cp.ComplexNumber(*self.z)
        power = cp.power_of_i(self.n)
        return [f"i{superscript(self.n)} = {complex_text(power, 0)}",
                f"z = {complex_text(z)}",
                f"i·z = {complex_text(cp.multiply(cp.I_UNIT, z))}",
                f"iⁿ·z = {complex_text(cp.multiply(power, z))}"]


class RotorExplorable(Explorable):
    """Chapter 3: the rotor q = cos θ + i sin θ (eq. 21) and the point p turned by it, p q (eq. 22)."""

    figure = "rotor"
    theta = traitlets.Float(30.0, help="the angle θ in degrees").tag(sync=True)
    p = traitlets.List([2.0, 1.0]).tag(sync=True)

    @traitlets.validate("p")
    def _in_picture(self, proposal):
        return point_in_picture(proposal, self.limit)

    @traitlets.validate("theta")
    def _angle(self, proposal):
        return finite_angle(proposal)

    def describe(self) -> list[str]:
        p = cp.ComplexNumber(*self.p)
        q = cp.rotor(math.radians(self.theta))
        return [f"θ = {decimal(self.theta, 1)}°",
                f"q = cos θ + i sin θ = {complex_text(q)}",
                f"p = {complex_text(p)}",
                f"p q = {complex_text(cp.rotate(p, math.radians(self.theta)))}"]
