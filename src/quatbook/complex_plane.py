"""Complex numbers z = a + bi, their operations, powers of i and rotors (article §2–4).

A complex number is held as the pair ``ComplexNumber(re, im)``. Each part is a number, a
numpy array or a sympy expression, so every formula below is checked against Python's
``complex`` and derived symbolically with the same code. The functions are under the core's
contract (:mod:`quatbook`): each is one call of a formula behind the boundary
on a formula of :mod:`quatbook.formulas` (:func:`quatbook.boundary.guard`), so ints become floats before any arithmetic, float32
stays float32, ``None``, strings, NaN and infinity are refused with the argument named, and
moduli and quotients are scaled, so that any finite input from 1e-300 to 1e300 works.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import sympy

from . import formulas, kinds
from .boundary import SCALAR, Shape, guard, option, pair, power, scalar

__all__ = ["ComplexNumber", "as_complex_number", "to_python_complex", "add", "subtract", "scale", "multiply", "square",
           "conjugate", "absolute_squared", "absolute", "divide", "I_UNIT", "power_of_i", "rotor", "rotate",
           "as_matrix", "rotor_matrix"]


class ComplexNumber(NamedTuple):
    """z = a + bi with real part ``re`` = a and imaginary part ``im`` = b (eq. 4)."""

    re: object
    im: object

    def __complex__(self) -> complex:
        return complex(self.re, self.im)

    def __repr__(self) -> str:
        return f"ComplexNumber(re={self.re!r}, im={self.im!r})"


def _build(kind, parts):
    re, im = (kind.scalar(p) for p in parts)
    return ComplexNumber(re, im)


#: A complex number as a formula's result.
COMPLEX = Shape("complex number", 2, _build)


def _parts(z, name: str):
    """The real and imaginary parts of z, as given: a ComplexNumber, a complex, a pair (a, b), a real number or array."""
    if isinstance(z, ComplexNumber) or (type(z) is tuple and len(z) == 2):
        return z[0], z[1]
    if isinstance(z, (complex, np.complexfloating)):
        return z.real, z.imag
    if isinstance(z, np.ndarray) and np.iscomplexobj(z):
        return z.real, z.imag
    if z is None or isinstance(z, (str, bytes)):
        raise TypeError(f"{name} must be a complex number (a ComplexNumber, a complex, a pair (a, b) or a real number); "
                        f"got {kinds.describe(z)}.")
    return z, 0


def _complex(name: str, zero=None, scaling=None):
    """A complex-number argument: its two parts under one name, checked and scaled together."""
    return pair(name, ("the real part", "the imaginary part"), _parts, zero=zero, scaling=scaling)


_Z, _Z1, _Z2, _THETA = _complex("z"), _complex("z₁"), _complex("z₂"), scalar("θ")

# The formulas behind the functions.
_AS_COMPLEX = guard(formulas.complex_sum, _Z, option("0"), option("0"), returns=COMPLEX, what="z")
_SUM = guard(formulas.complex_sum, _Z1, _Z2, returns=COMPLEX, what="z₁ + z₂")
_DIFFERENCE = guard(formulas.complex_difference, _Z1, _Z2, returns=COMPLEX, what="z₁ − z₂")
_SCALED = guard(formulas.complex_scaled, scalar("the factor λ"), _Z, returns=COMPLEX, what="λz")
_PRODUCT = guard(formulas.complex_product, _Z1, _Z2, returns=COMPLEX, what="z₁ z₂")
_SQUARE = guard(formulas.complex_square, _Z, returns=COMPLEX, what="z²")
_CONJUGATE = guard(formulas.complex_conjugate, _Z, returns=COMPLEX, what="z*")
_ABSOLUTE_SQUARED = guard(formulas.complex_absolute_squared, _Z, returns=SCALAR, what="|z|²")
_ABSOLUTE = guard(formulas.complex_absolute, _complex("z", scaling=power(1)), returns=SCALAR, what="|z|")
_QUOTIENT = guard(formulas.complex_quotient, _complex("z₁", scaling=power(1)),
                  _complex("z₂", "cannot divide by the complex number 0 (a₂² + b₂² = 0 in eq. 13)", power(-1)),
                  returns=COMPLEX, what="z₁ / z₂")
_ROTOR = guard(formulas.rotor, _THETA, returns=COMPLEX, what="the rotor")
_ROTATED = guard(formulas.complex_rotated, _Z, _THETA, returns=COMPLEX, what="z q")


def as_complex_number(z) -> ComplexNumber:
    """Accept a ComplexNumber, a Python complex, a real number or a pair (a, b): z = a + bi (eq. 4), checked."""
    return _AS_COMPLEX(z, 0, 0)


def to_python_complex(z) -> complex:
    """The Python ``complex`` a + bj of a single numeric complex number z = a + bi (eq. 4)."""
    z = as_complex_number(z)
    return complex(float(z.re), float(z.im))


def add(z1, z2) -> ComplexNumber:
    """(a₁ + b₁i) + (a₂ + b₂i) = (a₁ + a₂) + (b₁ + b₂)i (eq. 5)."""
    return _SUM(z1, z2)


def subtract(z1, z2) -> ComplexNumber:
    """(a₁ + b₁i) − (a₂ + b₂i) = (a₁ − a₂) + (b₁ − b₂)i (eq. 6)."""
    return _DIFFERENCE(z1, z2)


def scale(factor, z) -> ComplexNumber:
    """λ(a + bi) = λa + λbi (eq. 7)."""
    return _SCALED(factor, z)


def multiply(z1, z2) -> ComplexNumber:
    """(a₁ + b₁i)(a₂ + b₂i) = (a₁a₂ − b₁b₂) + (a₁b₂ + b₁a₂)i (eq. 8), using i² = −1."""
    return _PRODUCT(z1, z2)


def square(z) -> ComplexNumber:
    """(a + bi)² = (a² − b²) + 2abi (eq. 9)."""
    return _SQUARE(z)


def conjugate(z) -> ComplexNumber:
    """The conjugate z* = a − bi (eq. 10)."""
    return _CONJUGATE(z)


def absolute_squared(z):
    """z z* = a² + b² (eq. 11): a real number. An OverflowError where it is beyond the largest float: use :func:`absolute`."""
    return _ABSOLUTE_SQUARED(z)


def absolute(z):
    """The absolute value |z| = √(z z*) = √(a² + b²) (eq. 12), scaled: no finite z overflows or underflows."""
    return _ABSOLUTE(z)


def divide(z1, z2) -> ComplexNumber:
    """The quotient z₁/z₂, found by multiplying above and below by z₂* (eq. 13).

    z₁/z₂ = (a₁a₂ + b₁b₂)/(a₂² + b₂²) + (b₁a₂ − a₁b₂)/(a₂² + b₂²) i

    Where a₂² + b₂² (or the numerator) would overflow or underflow, z₁ and z₂ are first multiplied by
    powers of two, exactly, and the quotient by their ratio; so (1e200 + 1e200i)/(1e200 + 2e200i) is
    0.6 − 0.2i, and 1/(1e-200 + 1e-200i) is 5e199 − 5e199i.

    Raises
    ------
    ValueError
        If z₂ is zero: there is nothing to divide by.
    """
    return _QUOTIENT(z1, z2)


I_UNIT = ComplexNumber(0, 1)


def power_of_i(n: int) -> ComplexNumber:
    """iⁿ for any integer n, by repeated multiplication (eq. 14 and eq. 15).

    Each positive step multiplies by i, each negative step by i⁻¹ = −i, so the
    sequence runs 1, i, −1, −i, 1, … (period 4) one way and 1, −i, −1, i, 1, … the other.
    The exponent is first reduced modulo 4, which that period justifies.

    Raises
    ------
    ValueError
        If n is not an integer.
    """
    if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)):
        raise ValueError(f"powers of i are defined here for integer exponents; got {n!r}.")
    step = I_UNIT if n >= 0 else ComplexNumber(0, -1)  # i or i⁻¹ = −i
    result = ComplexNumber(1.0, 0.0)
    for _ in range(abs(int(n)) % 4):
        result = multiply(result, step)
    return result


def rotor(theta) -> ComplexNumber:
    """The rotor q = cos θ + i sin θ (eq. 21): a unit complex number."""
    return _ROTOR(theta)


def rotate(z, theta) -> ComplexNumber:
    """Turn z counter-clockwise by θ about the origin: z q with the rotor q (eq. 22).

    a′ + b′i = (a cos θ − b sin θ) + (a sin θ + b cos θ)i
    """
    return _ROTATED(z, theta)


#: A 2×2 matrix: ndarray ``(..., 2, 2)``, or a sympy.Matrix for one exact value.
MATRIX_2X2 = Shape("2×2 matrix", 4, lambda kind, c: kind.matrix(c, 2))
_MATRIX = guard(formulas.complex_matrix, _Z, returns=MATRIX_2X2, what="the matrix of z")


def as_matrix(z):
    """The 2×2 real matrix [[a, −b], [b, a]] that acts like z (the form in eq. 23).

    Multiplying complex numbers is multiplying these matrices; for the rotor
    this is the familiar rotation matrix [[cos θ, −sin θ], [sin θ, cos θ]].
    Returns a sympy.Matrix for exact input.
    """
    return _MATRIX(z)


def rotor_matrix(theta):
    """The rotation matrix [[cos θ, −sin θ], [sin θ, cos θ]] of the rotor (eq. 23)."""
    return as_matrix(rotor(theta))

