"""Complex numbers z = a + bi, their operations, powers of i and rotors (article §2–4).

A complex number is held as the pair ``ComplexNumber(re, im)``. Each part can
be a number, a numpy array or a sympy expression, so every formula below can be
checked against Python's ``complex`` and derived symbolically with the same code.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ._kinds import is_exact, kind_of


class ComplexNumber(NamedTuple):
    """z = a + bi with real part ``re`` = a and imaginary part ``im`` = b (eq. 4)."""

    re: object
    im: object

    def __complex__(self) -> complex:
        return complex(self.re, self.im)

    def __repr__(self) -> str:
        return f"ComplexNumber(re={self.re!r}, im={self.im!r})"


def as_complex_number(z) -> ComplexNumber:
    """Accept a ComplexNumber, a Python complex, a real number or a pair (a, b): z = a + bi (eq. 4)."""
    if isinstance(z, ComplexNumber):
        return z
    if isinstance(z, complex):
        return ComplexNumber(z.real, z.imag)
    if isinstance(z, tuple) and len(z) == 2:
        return ComplexNumber(*z)
    if isinstance(z, np.ndarray) and np.iscomplexobj(z):
        return ComplexNumber(z.real, z.imag)
    return ComplexNumber(z, 0)


def to_python_complex(z) -> complex:
    """The Python ``complex`` a + bj of a single numeric complex number z = a + bi (eq. 4)."""
    z = as_complex_number(z)
    return complex(float(z.re), float(z.im))


def add(z1, z2) -> ComplexNumber:
    """(a₁ + b₁i) + (a₂ + b₂i) = (a₁ + a₂) + (b₁ + b₂)i (eq. 5)."""
    (a1, b1), (a2, b2) = as_complex_number(z1), as_complex_number(z2)
    return ComplexNumber(a1 + a2, b1 + b2)


def subtract(z1, z2) -> ComplexNumber:
    """(a₁ + b₁i) − (a₂ + b₂i) = (a₁ − a₂) + (b₁ − b₂)i (eq. 6)."""
    (a1, b1), (a2, b2) = as_complex_number(z1), as_complex_number(z2)
    return ComplexNumber(a1 - a2, b1 - b2)


def scale(factor, z) -> ComplexNumber:
    """λ(a + bi) = λa + λbi (eq. 7)."""
    a, b = as_complex_number(z)
    return ComplexNumber(factor * a, factor * b)


def multiply(z1, z2) -> ComplexNumber:
    """(a₁ + b₁i)(a₂ + b₂i) = (a₁a₂ − b₁b₂) + (a₁b₂ + b₁a₂)i (eq. 8), using i² = −1."""
    (a1, b1), (a2, b2) = as_complex_number(z1), as_complex_number(z2)
    return ComplexNumber(a1 * a2 - b1 * b2, a1 * b2 + b1 * a2)


def square(z) -> ComplexNumber:
    """(a + bi)² = (a² − b²) + 2abi (eq. 9)."""
    a, b = as_complex_number(z)
    return ComplexNumber(a * a - b * b, 2 * a * b)


def conjugate(z) -> ComplexNumber:
    """The conjugate z* = a − bi (eq. 10)."""
    a, b = as_complex_number(z)
    return ComplexNumber(a, -b)


def absolute_squared(z):
    """z z* = a² + b² (eq. 11): a real number."""
    a, b = as_complex_number(z)
    return a * a + b * b


def absolute(z):
    """The absolute value |z| = √(z z*) = √(a² + b²) (eq. 12)."""
    a, b = as_complex_number(z)
    return kind_of(a, b).sqrt(absolute_squared(z))


def divide(z1, z2) -> ComplexNumber:
    """The quotient z₁/z₂, found by multiplying above and below by z₂* (eq. 13).

    z₁/z₂ = (a₁a₂ + b₁b₂)/(a₂² + b₂²) + (b₁a₂ − a₁b₂)/(a₂² + b₂²) i

    Raises
    ------
    ValueError
        If z₂ is zero (numerically): there is nothing to divide by.
    """
    (a1, b1), (a2, b2) = as_complex_number(z1), as_complex_number(z2)
    denominator = a2 * a2 + b2 * b2
    if not is_exact(denominator) and np.any(np.asarray(denominator) == 0):
        raise ValueError("cannot divide by the complex number 0 (a₂² + b₂² = 0 in eq. 13).")
    return ComplexNumber((a1 * a2 + b1 * b2) / denominator, (b1 * a2 - a1 * b2) / denominator)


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
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise ValueError(f"powers of i are defined here for integer exponents; got {n!r}.")
    step = I_UNIT if n >= 0 else ComplexNumber(0, -1)  # i or i⁻¹ = −i
    result = ComplexNumber(1, 0)
    for _ in range(abs(int(n)) % 4):
        result = multiply(result, step)
    return result


def rotor(theta) -> ComplexNumber:
    """The rotor q = cos θ + i sin θ (eq. 21): a unit complex number."""
    f = kind_of(theta)
    return ComplexNumber(f.cos(theta), f.sin(theta))


def rotate(z, theta) -> ComplexNumber:
    """Turn z counter-clockwise by θ about the origin: z q with the rotor q (eq. 22).

    a′ + b′i = (a cos θ − b sin θ) + (a sin θ + b cos θ)i
    """
    return multiply(z, rotor(theta))


def as_matrix(z):
    """The 2×2 real matrix [[a, −b], [b, a]] that acts like z (the form in eq. 23).

    Multiplying complex numbers is multiplying these matrices; for the rotor
    this is the familiar rotation matrix [[cos θ, −sin θ], [sin θ, cos θ]].
    Returns an object array for sympy input.
    """
    a, b = as_complex_number(z)
    if is_exact(a, b):
        import sympy

        return sympy.Matrix([[a, -b], [b, a]])
    a, b = np.broadcast_arrays(np.asarray(a), np.asarray(b))
    return np.stack([np.stack([a, -b], axis=-1), np.stack([b, a], axis=-1)], axis=-2)


def rotor_matrix(theta):
    """The rotation matrix [[cos θ, −sin θ], [sin θ, cos θ]] of the rotor (eq. 23)."""
    return as_matrix(rotor(theta))
