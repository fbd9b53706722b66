"""Checkers for the exercises of Part I (the introduction and chapters 1–4).

As in Parts II and III, every expected answer is computed by the core
(:mod:`quatbook.complex_plane`, :class:`quatbook.Quaternion`), never typed in, and
every checker is one call of the package's helpers (:func:`~quatbook.exercises.same_complex`,
:func:`~quatbook.exercises.same_product`, ...). They accept every equivalent form of an
answer (a ComplexNumber, a Python complex, a pair (a, b), a sympy number; a Quaternion,
a list [s, x, y, z], sympy's Quaternion or a real number) and diagnose the slips of
its kind. A checker adds the slips of its own exercise (``mistakes=``), the working
for a right answer (``right=``) and a hint for any other wrong one (``hint=``).
"""

from __future__ import annotations

import math

import numpy as np

from .. import complex_plane as cp
from ..quaternion import ONE, I, J, K, Quaternion
from . import checker, same_angle, same_complex, same_complex_product, same_number, same_product, same_quaternion
from . import quaternion_text


# ------------------------------------------------------------------ the introduction
@checker("intro-1")
def _intro_1(answer):
    """k j i, by Hamilton's rules (eq. 1 and eq. 26)."""
    return same_quaternion(answer, K * J * I, what="k j i", mistakes=[
        (I * J * K, "that is i j k = −1. Reversing the order of the factors changes the product: "
                    "work it out as (k j) i, with k j = −i."),
        (K * J, "that is only k j; multiply it by i on the right as well."),
        (0, "the product of unit quaternions is never 0: every unit has |·| = 1, and |pq| = |p||q|."),
    ], right="k j = −i, and (−i) i = −i² = 1, so k j i = 1.",
        hint="Use k j = −i (one of the six products worked out in the introduction, eq. 26), then (−i) i = −i².")


#: The SciPy quaternion of exercise intro-2, in SciPy's scalar-last order [x, y, z, w].
SCIPY_XYZW = (0.2, 0.4, 0.4, 0.8)


@checker("intro-2")
def _intro_2(answer):
    """SciPy's scalar-last [x, y, z, w] in this book's scalar-first [s, x, y, z]."""
    x, y, z, w = SCIPY_XYZW
    expected = Quaternion(w, x, y, z)
    return same_quaternion(answer, expected, mistakes=[
        (SCIPY_XYZW, "that is still SciPy's order, scalar last. Move w = 0.8 to the front."),
        (SCIPY_XYZW[::-1], "you reversed the whole list. Only the scalar moves to the front; "
                           "x, y, z keep their order."),
        (-expected, "that is −q. It is a different quaternion (although in Part II you will see it "
                    "describes the same rotation). Keep the signs as SciPy gives them."),
    ], right="the scalar w = 0.8 goes first, then x, y, z in their own order.",
        hint="Write [w, x, y, z]: the scalar first, then the three vector components in order.")


# ------------------------------------------------------------------ chapter 1: complex numbers
#: The two numbers of the chapter 1 exercises: z₁ = 3 + 2i and z₂ = 1 − 4i.
Z1, Z2 = cp.ComplexNumber(3, 2), cp.ComplexNumber(1, -4)


@checker("complex-numbers-1")
def _complex_numbers_1(answer):
    """(3 + 2i)(1 − 4i) by eq. 8; i² = +1, parts multiplied separately and z₂* are diagnosed by the helper."""
    return same_complex_product(answer, Z1, Z2, right="3 − 12i + 2i − 8i² = 11 − 10i.",
                                hint="Expand (3 + 2i)(1 − 4i) term by term and replace i² by −1.")


@checker("complex-numbers-2")
def _complex_numbers_2(answer):
    """(3 + 2i)/(1 − 4i) by eq. 13."""
    top, bottom = cp.multiply(Z1, cp.conjugate(Z2)), cp.absolute_squared(Z2)
    return same_complex(answer, cp.divide(Z1, Z2), mistakes=[
        (top, "you multiplied the top by z₂* but forgot the bottom: divide by z₂ z₂* = 1² + 4² = 17."),
        (cp.divide(Z2, Z1), "that is z₂ / z₁, the other way up."),
        (cp.scale(1 / bottom, cp.multiply(Z1, Z2)), "you multiplied the top by z₂ itself; the trick needs its "
                                                    "conjugate z₂* = 1 + 4i."),
        (cp.ComplexNumber(Z1.re / Z2.re, Z1.im / Z2.im), "complex numbers do not divide part by part: multiply "
                                                          "above and below by z₂*."),
        (cp.scale(1 / np.sqrt(bottom), top), "divide by |z₂|² = 17, not by |z₂| = √17."),
    ], right="(3 + 2i)(1 + 4i) / 17 = (−5 + 14i)/17.",
        hint="Multiply top and bottom by z₂* = 1 + 4i; the bottom becomes the real number 17.")


@checker("complex-numbers-3")
def _complex_numbers_3(answer):
    """|5 − 12i| by eq. 12."""
    z = cp.ComplexNumber(5, -12)
    a, b = z
    return same_number(answer, cp.absolute(z), what="|5 − 12i|", mistakes=[
        (cp.absolute_squared(z), "that is z z* = |z|² = 169; take its square root."),
        (a * a - b * b, "that is a² − b². The absolute value adds the squares: a² + b²."),
        (a + abs(b), "|z| is not a + |b|: it is the length √(a² + b²) of the arrow (Pythagoras)."),
        (a - b, "|z| is not a − b: it is √(a² + b²)."),
    ], right="√(25 + 144) = √169 = 13.", hint="|z| = √(a² + b²), the length of the arrow from 0 to z.")


# ------------------------------------------------------------------ chapter 2: powers of i
_POWERS = ("1", "i", "−1", "−i")


def _power_of_i(answer, n: int, question: str, slip: tuple):
    """Is the answer iⁿ? ``slip`` is the exercise's own (wrong answer, why); the other powers of i are named."""
    r = n % 4
    steps = f"{n} = 4·{n // 4} + {r}" if n >= 0 else f"{n} = 4·({n // 4}) + {r}"
    others = [(cp.power_of_i(k), f"your answer is i^{k} = {_POWERS[k]}. Reduce the exponent modulo 4: {steps}.")
              for k in range(4)]
    return same_complex(answer, cp.power_of_i(n), mistakes=[slip, *others], right=f"{question} = i^{r} = {_POWERS[r]}.",
                        hint="Every power of i is one of 1, i, −1, −i: reduce the exponent modulo 4.")


@checker("powers-of-i-1")
def _powers_of_i_1(answer):
    """i^2027 (eq. 14 and its period 4)."""
    return _power_of_i(answer, 2027, "i^2027", (cp.power_of_i(-2027), (
        "that is i^(−2027): you walked the cycle backwards (clockwise). Positive powers turn counter-clockwise.")))


@checker("powers-of-i-2")
def _powers_of_i_2(answer):
    """i^(−15) (eq. 15)."""
    return _power_of_i(answer, -15, "i^(−15)", (cp.power_of_i(15), (
        "that is i^15. A negative exponent means the inverse: i^(−15) = 1 / i^15, i.e. 15 steps clockwise, "
        "which lands somewhere else.")))


@checker("powers-of-i-3")
def _powers_of_i_3(answer):
    """The product i¹ i² i³ ⋯ i¹⁰ = i^(1 + 2 + ⋯ + 10) = i^55."""
    n = sum(range(1, 11))
    return _power_of_i(answer, n, f"i¹ i² ⋯ i¹⁰ = i^{n}", (cp.power_of_i(math.prod(range(1, 11))), (
        "you multiplied the exponents. Powers of the same base add their exponents: iᵐ iⁿ = i^(m+n).")))


# ------------------------------------------------------------------ chapter 3: the plane and rotors
@checker("complex-plane-and-rotors-1")
def _rotors_1(answer):
    """3 + 4i turned 90° clockwise: multiply by −i."""
    z = cp.ComplexNumber(3, 4)
    return same_complex_product(answer, z, cp.ComplexNumber(0, -1), names=("3 + 4i", "−i"), mistakes=[
        (cp.multiply(z, cp.I_UNIT), "that is a 90° turn counter-clockwise (multiplying by i). Clockwise is −i."),
        (cp.scale(-1, z), "that is a half turn (180°), multiplying by −1 = i²."),
        (cp.conjugate(z), "that is the mirror image in the real axis (the conjugate), not a turn. Multiply by −i."),
        (cp.rotate(z, -90.0), "you turned by 90 radians, not 90°: the core's angles are in radians. Use −np.pi / 2 "
                              "or np.radians(-90), or simply multiply by −i."),
    ], right="(3 + 4i)(−i) = −3i − 4i² = 4 − 3i.", hint="A clockwise quarter turn multiplies by −i.")


@checker("complex-plane-and-rotors-2")
def _rotors_2(answer):
    """2 + i turned 60° counter-clockwise: p q with the rotor q = cos 60° + i sin 60° (eq. 21–22)."""
    p, q = cp.ComplexNumber(2, 1), cp.rotor(np.pi / 3)
    return same_complex_product(answer, p, q, names=("p", "q"), mistakes=[
        (cp.rotate(p, 60.0), "you turned by 60 radians, not 60°. The core works in radians: use np.pi / 3 "
                             "or np.radians(60)."),
        (cp.rotate(p, -np.pi / 3), "that is a turn of −60° (clockwise). Use q = cos 60° + i sin 60°."),
        (q, "that is the rotor q itself. Multiply p = 2 + i by it."),
    ], right="(2 + i)(1/2 + (√3/2)i) = (1 − √3/2) + (√3 + 1/2)i ≈ 0.134 + 2.232i.",
        hint="Multiply p = 2 + i by q = cos 60° + i sin 60° = 1/2 + (√3/2) i, using eq. 22.")


@checker("complex-plane-and-rotors-3")
def _rotors_3(answer):
    """The angle θ ∈ [0, 2π) whose rotor turns 1 + i onto −√2; right up to whole turns."""
    theta = float(np.angle(complex(-np.sqrt(2), 0) / complex(1, 1))) % (2 * np.pi)
    return same_angle(answer, theta, whole_turns=True, half_angle=False, what="θ", mistakes=[
        (-theta, "that turns the other way (clockwise). Counter-clockwise from 45° to 180° is +135°."),
        (np.pi, "π is the direction of −√2 itself; the turn starts from 1 + i, which already points at π/4."),
    ], right="1 + i points at 45°, −√2 at 180°, so θ = 135° = 3π/4.",
        hint="Find the direction of 1 + i and of −√2; θ is the difference.")


# ------------------------------------------------------------------ chapter 4: quaternion algebra
#: The quaternions of exercise quaternion-algebra-1: p = 1 + 2i − k and q = 3 + j + k.
P1, Q1 = Quaternion(1, 2, 0, -1), Quaternion(3, 0, 1, 1)


@checker("quaternion-algebra-1")
def _algebra_1(answer):
    """p q by eq. 31 / eq. 38; q p, the components one by one, a × b and the sign of a·b diagnosed by the helper."""
    return same_product(answer, P1, Q1, names=("p", "q"), right=f"pq = {quaternion_text(P1 * Q1)}.",
                        hint="Use eq. 38: [s_a s_b − a·b, s_a b + s_b a + a × b].")


#: The article's quaternion of eq. 59, q = [1, 4i + 4j − 4k].
Q59 = Quaternion(1, 4, 4, -4)


@checker("quaternion-algebra-2")
def _algebra_2(answer):
    """The inverse of [1, 4i + 4j − 4k] by eq. 62."""
    return same_quaternion(answer, Q59.inverse(), what="q⁻¹", mistakes=[
        (Q59.conjugate(), "that is the conjugate q*. It is the inverse only for unit quaternions (eq. 66); "
                          "here |q| = 7, so divide by |q|² = 49."),
        (Q59.conjugate() / Q59.norm(), "divide the conjugate by |q|² = 49, not by |q| = 7."),
        (Q59.normalized(), "that is the normalised quaternion q/|q| (eq. 61), not the inverse."),
        (Q59 / Q59.norm_squared(), "you divided q itself by 49; the inverse uses the conjugate: "
                                   "negate the vector part."),
    ], right="q⁻¹ = q*/|q|² = [1, −4i − 4j + 4k]/49, and q q⁻¹ = 1.",
        hint="q⁻¹ = q* / |q|² (eq. 62): negate the vector part, then divide by 1 + 16 + 16 + 16.")


@checker("quaternion-algebra-3")
def _algebra_3(answer):
    """The angle Ω between [1, 0] and [1/2, (1/2, 1/2, 1/2)] by eq. 68; degrees for radians diagnosed by the helper."""
    omega = float(ONE.angle_to(Quaternion(0.5, 0.5, 0.5, 0.5)))
    return same_angle(answer, omega, half_angle=False, what="Ω", mistakes=[
        (np.cos(omega), "that is cos Ω = q₁·q₂; now take the arccosine."),
        (2 * omega, "that is 2Ω. Eq. 68 gives Ω itself; the doubled angle appears in Part II as a rotation angle."),
    ], right="q₁·q₂ = 1/2 and both have norm 1, so Ω = arccos(1/2) = π/3.",
        hint="cos Ω = q₁·q₂ / (|q₁||q₂|), eq. 68.")


#: The quaternions of exercise quaternion-algebra-4: p = 2 + i + j, q = 1 − j + 3k.
P4, Q4 = Quaternion(2, 1, 1, 0), Quaternion(1, 0, -1, 3)


@checker("quaternion-algebra-4")
def _algebra_4(answer):
    """pq − qp = [0, 2 a × b] for p = 2 + i + j, q = 1 − j + 3k."""
    expected = P4 * Q4 - Q4 * P4
    return same_quaternion(answer, expected, what="pq − qp", mistakes=[
        (0, "quaternions do not commute: pq − qp is zero only when the vector parts are parallel."),
        (Quaternion.pure(np.cross(P4.vector, Q4.vector)), "that is [0, a × b]; both products contain a × b, with "
                                                          "opposite signs, so the difference is 2 a × b."),
        (-expected, "that is qp − pq; the sign flips with the order."),
        (P4 * Q4, "that is pq alone; subtract qp from it."),
    ], right=f"the scalar parts and the s_a b + s_b a terms cancel; what is left is [0, 2 a × b] = {quaternion_text(expected)}.",
        hint="By eq. 38 the only part of pq that changes with the order is a × b.")
