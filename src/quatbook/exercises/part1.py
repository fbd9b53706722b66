"""Checkers for the exercises of Part I (the introduction and chapters 1–4).

Every expected answer is computed here by the core (:mod:`quatbook.complex_plane`,
:class:`quatbook.Quaternion`), never typed in. A checker accepts any equivalent
form of the right answer (a ComplexNumber, a Python complex, a pair (a, b), a
sympy expression; a Quaternion, a list [s, x, y, z] or sympy's Quaternion) and
compares numbers up to round-off. When an answer is wrong it tries to recognise
the usual slip and says so.
"""

from __future__ import annotations

import numbers

import numpy as np
import sympy

from .. import complex_plane as cp
from ..quaternion import ONE, I, J, K, Quaternion
from . import (AnswerError, as_complex_answer, as_number_answer, as_quaternion_answer, checker, complex_mistake,
               quaternion_mistake)
from . import tolerance as current_tolerance

# ------------------------------------------------------------------ reading answers
# The package's readers, so that every exercise reads answers alike (NaN, None, text, shapes).

def as_python_complex(answer) -> complex:
    """Read an answer as a Python complex: ComplexNumber, complex, (a, b), a real number or a sympy number.

    Raises
    ------
    AnswerError
        If the answer is not a single finite complex number (e.g. it still holds symbols).
    """
    return as_complex_answer(answer)


def as_real(answer) -> float:
    """Read an answer as a real number (int, float, numpy or sympy number).

    Raises
    ------
    AnswerError
        If the answer is not a single finite real number.
    """
    if isinstance(answer, (bool, np.bool_)):
        raise AnswerError(f"your answer is {answer}, a truth value; the exercise asks for a number.")
    return as_number_answer(answer)


def as_components(answer) -> np.ndarray:
    """Read an answer as the four numbers [s, x, y, z] of a quaternion.

    Accepts what :func:`~quatbook.exercises.as_quaternion_answer` accepts, and a real
    number λ, the quaternion [λ, 0].

    Raises
    ------
    AnswerError
        If the answer is not one quaternion.
    """
    if isinstance(answer, (numbers.Real, np.number, sympy.Number)) and not isinstance(answer, (bool, np.bool_)):
        return np.array([as_real(answer), 0.0, 0.0, 0.0])
    return np.asarray(as_quaternion_answer(answer).as_array(), dtype=float)


def close(a, b, tolerance: float | None = None) -> bool:
    """True when two numbers or arrays agree within the tolerance of the checker's run
    (:func:`quatbook.exercises.tolerance`)."""
    atol = current_tolerance() if tolerance is None else tolerance
    return bool(np.allclose(np.asarray(a, dtype=complex), np.asarray(b, dtype=complex), atol=atol, rtol=0))


def _c(z) -> complex:
    return cp.to_python_complex(z)


def _q(q: Quaternion) -> np.ndarray:
    return np.asarray(q.as_array(), dtype=float)


def _fmt_q(values) -> str:
    return "[" + ", ".join(f"{float(v) + 0.0:g}" for v in values) + "]"


def _diagnose(value, expected, slips, right: str, fallback: str):
    """Compare with the right answer, then with each (wrong answer, explanation) in ``slips``, then
    with the package's general mistakes for complex numbers and quaternions (a sign, the conjugate,
    a factor ±i, a turn, the scalar written last): their diagnosis comes before the ``fallback`` hint."""
    if close(value, expected):
        return True, right
    for wrong, why in slips:
        if close(value, wrong):
            return False, why
    general = None
    if np.ndim(value) == 0 and np.iscomplexobj(expected):
        general = complex_mistake(complex(value), complex(expected))
    elif np.shape(value) == (4,) and np.shape(expected) == (4,):
        general = quaternion_mistake(Quaternion.from_array(value), Quaternion.from_array(expected))
    return False, f"{general} {fallback}" if general else fallback


# ------------------------------------------------------------------ the introduction

@checker("intro-1")
def _intro_1(answer):
    """k j i, by Hamilton's rules (eq. 1 and eq. 26)."""
    value = as_components(answer)
    expected = _q(K * J * I)
    return _diagnose(value, expected, [
        (_q(I * J * K), "that is i j k = −1. Reversing the order of the factors changes the product: "
                        "work it out as (k j) i, with k j = −i."),
        (_q(K * J), "that is only k j; multiply it by i on the right as well."),
        (np.zeros(4), "the product of unit quaternions is never 0: every unit has |·| = 1, and |pq| = |p||q|."),
    ], "k j = −i, and (−i) i = −i² = 1, so k j i = 1.",
        "Use k j = −i (one of the six products worked out in the introduction, eq. 26), then (−i) i = −i².")


#: The SciPy quaternion of exercise intro-2, in SciPy's scalar-last order [x, y, z, w].
SCIPY_XYZW = (0.2, 0.4, 0.4, 0.8)


@checker("intro-2")
def _intro_2(answer):
    """SciPy's scalar-last [x, y, z, w] in this book's scalar-first [s, x, y, z]."""
    x, y, z, w = SCIPY_XYZW
    value = as_components(answer)
    expected = _q(Quaternion(w, x, y, z))
    return _diagnose(value, expected, [
        (np.array(SCIPY_XYZW), "that is still SciPy's order, scalar last. Move w = 0.8 to the front."),
        (np.array(SCIPY_XYZW[::-1]), "you reversed the whole list. Only the scalar moves to the front; "
                                     "x, y, z keep their order."),
        (-expected, "that is −q. It is a different quaternion (although in Part II you will see it "
                    "describes the same rotation). Keep the signs as SciPy gives them."),
    ], "the scalar w = 0.8 goes first, then x, y, z in their own order.",
        "Write [w, x, y, z]: the scalar first, then the three vector components in order.")


# ------------------------------------------------------------------ chapter 1: complex numbers

#: The two numbers of the chapter 1 exercises: z₁ = 3 + 2i and z₂ = 1 − 4i.
Z1, Z2 = cp.ComplexNumber(3, 2), cp.ComplexNumber(1, -4)


@checker("complex-numbers-1")
def _complex_numbers_1(answer):
    """(3 + 2i)(1 − 4i) by eq. 8."""
    value = as_python_complex(answer)
    (a1, b1), (a2, b2) = Z1, Z2
    return _diagnose(value, _c(cp.multiply(Z1, Z2)), [
        (complex(a1 * a2 + b1 * b2, a1 * b2 + b1 * a2),
         "you used i² = +1: the term b₁b₂i² = (2)(−4)i² is +8, not −8."),
        (complex(a1 * a2, b1 * b2), "you multiplied real part by real part and imaginary part by imaginary part. "
                                    "Expand all four products (eq. 8)."),
        (_c(cp.multiply(Z1, cp.conjugate(Z2))), "you multiplied by the conjugate of z₂, 1 + 4i, instead of z₂."),
    ], "3 − 12i + 2i − 8i² = 11 − 10i.",
        "Expand (3 + 2i)(1 − 4i) term by term and replace i² by −1.")


@checker("complex-numbers-2")
def _complex_numbers_2(answer):
    """(3 + 2i)/(1 − 4i) by eq. 13."""
    value = as_python_complex(answer)
    top = cp.multiply(Z1, cp.conjugate(Z2))
    return _diagnose(value, _c(cp.divide(Z1, Z2)), [
        (_c(top), "you multiplied the top by z₂* but forgot the bottom: divide by z₂ z₂* = 1² + 4² = 17."),
        (_c(cp.divide(Z2, Z1)), "that is z₂ / z₁, the other way up."),
        (_c(cp.multiply(Z1, Z2)) / 17, "you multiplied the top by z₂ itself; the trick needs its conjugate z₂* = 1 + 4i."),
        (complex(3 / 1, 2 / -4), "complex numbers do not divide part by part: multiply above and below by z₂*."),
        (_c(top) / np.sqrt(17), "divide by |z₂|² = 17, not by |z₂| = √17."),
    ], "(3 + 2i)(1 + 4i) / 17 = (−5 + 14i)/17.",
        "Multiply top and bottom by z₂* = 1 + 4i; the bottom becomes the real number 17.")


@checker("complex-numbers-3")
def _complex_numbers_3(answer):
    """|5 − 12i| by eq. 12."""
    z = cp.ComplexNumber(5, -12)
    value = as_real(answer)
    a, b = z
    return _diagnose(value, float(cp.absolute(z)), [
        (float(cp.absolute_squared(z)), "that is z z* = |z|² = 169; take its square root."),
        (a * a - b * b, "that is a² − b². The absolute value adds the squares: a² + b²."),
        (a + abs(b), "|z| is not a + |b|: it is the length √(a² + b²) of the arrow (Pythagoras)."),
        (a - b, "|z| is not a − b: it is √(a² + b²)."),
    ], "√(25 + 144) = √169 = 13.",
        "|z| = √(a² + b²), the length of the arrow from 0 to z.")


# ------------------------------------------------------------------ chapter 2: powers of i

def _power_slip(value, expected_exponent: int, question: str):
    """Explain which power of i the answer is, if it is one."""
    right = cp.power_of_i(expected_exponent)
    if close(value, _c(right)):
        return True, f"{question} = i^{expected_exponent % 4} = " + _name_of_power(expected_exponent % 4) + "."
    for r in range(4):
        if close(value, _c(cp.power_of_i(r))):
            return False, (f"your answer is i^{r} = {_name_of_power(r)}. Reduce the exponent modulo 4: "
                           f"{expected_exponent} = 4·{expected_exponent // 4} + {expected_exponent % 4}.")
    return False, "every power of i is one of 1, i, −1, −i: reduce the exponent modulo 4."


def _name_of_power(r: int) -> str:
    return ["1", "i", "−1", "−i"][r % 4]


@checker("powers-of-i-1")
def _powers_of_i_1(answer):
    """i^2027 (eq. 14 and its period 4)."""
    value = as_python_complex(answer)
    if close(value, _c(cp.power_of_i(-2027))):
        return False, "that is i^(−2027): you walked the cycle backwards (clockwise). Positive powers turn counter-clockwise."
    return _power_slip(value, 2027, "i^2027")


@checker("powers-of-i-2")
def _powers_of_i_2(answer):
    """i^(−15) (eq. 15)."""
    value = as_python_complex(answer)
    if close(value, _c(cp.power_of_i(15))):
        return False, ("that is i^15. A negative exponent means the inverse: i^(−15) = 1 / i^15, "
                       "i.e. 15 steps clockwise, which lands somewhere else.")
    return _power_slip(value, -15, "i^(−15)")


@checker("powers-of-i-3")
def _powers_of_i_3(answer):
    """The product i¹ i² i³ ⋯ i¹⁰ = i^(1 + 2 + ⋯ + 10) = i^55."""
    value = as_python_complex(answer)
    product = cp.ComplexNumber(1, 0)
    for n in range(1, 11):
        product = cp.multiply(product, cp.power_of_i(n))
    if not close(value, _c(product)) and close(value, _c(cp.power_of_i(int(np.prod(range(1, 11))) % 4))):
        return False, "you multiplied the exponents. Powers of the same base add their exponents: iᵐ iⁿ = i^(m+n)."
    return _power_slip(value, 55, "i¹ i² ⋯ i¹⁰ = i^55")


# ------------------------------------------------------------------ chapter 3: the plane and rotors

@checker("complex-plane-and-rotors-1")
def _rotors_1(answer):
    """3 + 4i turned 90° clockwise: multiply by −i."""
    z = cp.ComplexNumber(3, 4)
    value = as_python_complex(answer)
    return _diagnose(value, _c(cp.multiply(z, cp.ComplexNumber(0, -1))), [
        (_c(cp.multiply(z, cp.I_UNIT)), "that is a 90° turn counter-clockwise (multiplying by i). Clockwise is −i."),
        (_c(cp.scale(-1, z)), "that is a half turn (180°), multiplying by −1 = i²."),
        (_c(cp.conjugate(z)), "that is the mirror image in the real axis (the conjugate), not a turn. "
                              "Multiply by −i."),
    ], "(3 + 4i)(−i) = −3i − 4i² = 4 − 3i.",
        "A clockwise quarter turn multiplies by −i.")


@checker("complex-plane-and-rotors-2")
def _rotors_2(answer):
    """2 + i turned 60° counter-clockwise by the rotor (eq. 21–22)."""
    p = cp.ComplexNumber(2, 1)
    value = as_python_complex(answer)
    return _diagnose(value, _c(cp.rotate(p, np.pi / 3)), [
        (_c(cp.rotate(p, 60.0)), "you turned by 60 radians, not 60°. The core works in radians: use np.pi / 3 "
                                 "or np.radians(60)."),
        (_c(cp.rotate(p, -np.pi / 3)), "that is a turn of −60° (clockwise). Use q = cos 60° + i sin 60°."),
        (_c(cp.rotor(np.pi / 3)), "that is the rotor q itself. Multiply p = 2 + i by it."),
    ], "(2 + i)(1/2 + (√3/2)i) = (1 − √3/2) + (√3 + 1/2)i ≈ 0.134 + 2.232i.",
        "Multiply p = 2 + i by q = cos 60° + i sin 60° = 1/2 + (√3/2) i, using eq. 22.")


@checker("complex-plane-and-rotors-3")
def _rotors_3(answer):
    """The angle θ ∈ [0, 2π) whose rotor turns 1 + i onto −√2."""
    value = as_real(answer)
    start, target = complex(1, 1), complex(-np.sqrt(2), 0)
    theta = float(np.angle(target / start)) % (2 * np.pi)
    if close(np.cos(value), np.cos(theta)) and close(np.sin(value), np.sin(theta)):
        if 0 <= value < 2 * np.pi:
            return True, "1 + i points at 45°, −√2 at 180°, so θ = 135° = 3π/4."
        return True, f"Correct up to a whole number of turns; in [0, 2π) it is 3π/4 ≈ {theta:.4f}."
    if close(value, np.degrees(theta)):
        return False, "that is the angle in degrees; the book's functions take radians. Convert it with np.radians."
    if close(np.cos(value), np.cos(-theta)) and close(np.sin(value), np.sin(-theta)):
        return False, "that turns the other way (clockwise). Counter-clockwise from 45° to 180° is +135°."
    if close(value, np.pi):
        return False, "π is the direction of −√2 itself; the turn starts from 1 + i, which already points at π/4."
    return False, "Find the direction of 1 + i and of −√2; θ is the difference."


# ------------------------------------------------------------------ chapter 4: quaternion algebra

#: The quaternions of exercises quaternion-algebra-1: p = 1 + 2i − k and q = 3 + j + k.
P1, Q1 = Quaternion(1, 2, 0, -1), Quaternion(3, 0, 1, 1)


@checker("quaternion-algebra-1")
def _algebra_1(answer):
    """p q by eq. 31 / eq. 38."""
    value = as_components(answer)
    sa, sb = P1.scalar, Q1.scalar
    a, b = P1.vector, Q1.vector
    return _diagnose(value, _q(P1 * Q1), [
        (_q(Q1 * P1), "you multiplied in the order qp; the exercise asks for pq. Quaternion products do not commute: "
                      "here they differ by 2 a × b."),
        (_q(P1) * _q(Q1), "you multiplied component by component. Use the product of eq. 38: "
                          "[s_a s_b − a·b, s_a b + s_b a + a × b]."),
        (np.concatenate([[sa * sb - np.dot(a, b)], sa * b + sb * a]),
         "you left out the cross product a × b in the vector part."),
        (np.concatenate([[sa * sb + np.dot(a, b)], sa * b + sb * a + np.cross(a, b)]),
         "the scalar part is s_a s_b − a·b, with a minus: i² = j² = k² = −1."),
    ], "pq = " + _fmt_q(_q(P1 * Q1)) + ".",
        "Use eq. 38: [s_a s_b − a·b, s_a b + s_b a + a × b].")


#: The article's quaternion of eq. 59, q = [1, 4i + 4j − 4k].
Q59 = Quaternion(1, 4, 4, -4)


@checker("quaternion-algebra-2")
def _algebra_2(answer):
    """The inverse of [1, 4i + 4j − 4k] by eq. 62."""
    value = as_components(answer)
    return _diagnose(value, _q(Q59.inverse()), [
        (_q(Q59.conjugate()), "that is the conjugate q*. It is the inverse only for unit quaternions (eq. 66); "
                              "here |q| = 7, so divide by |q|² = 49."),
        (_q(Q59.conjugate() / 7), "divide the conjugate by |q|² = 49, not by |q| = 7."),
        (_q(Q59.normalized()), "that is the normalised quaternion q/|q| (eq. 61), not the inverse."),
        (_q(Q59 / 49), "you divided q itself by 49; the inverse uses the conjugate: negate the vector part."),
    ], "q⁻¹ = q*/|q|² = [1, −4i − 4j + 4k]/49, and q q⁻¹ = 1.",
        "q⁻¹ = q* / |q|² (eq. 62): negate the vector part, then divide by 1 + 16 + 16 + 16.")


@checker("quaternion-algebra-3")
def _algebra_3(answer):
    """The angle Ω between [1, 0] and [1/2, (1/2, 1/2, 1/2)] by eq. 68."""
    q1, q2 = ONE, Quaternion(0.5, 0.5, 0.5, 0.5)
    omega = float(q1.angle_to(q2))
    value = as_real(answer)
    return _diagnose(value, omega, [
        (np.degrees(omega), "that is the angle in degrees; the book's functions return radians (π/3)."),
        (float(np.cos(omega)), "that is cos Ω = q₁·q₂; now take the arccosine."),
        (2 * omega, "that is 2Ω. Eq. 68 gives Ω itself; the doubled angle appears in Part II as a rotation angle."),
    ], "q₁·q₂ = 1/2 and both have norm 1, so Ω = arccos(1/2) = π/3.",
        "cos Ω = q₁·q₂ / (|q₁||q₂|), eq. 68.")


#: The quaternions of exercise quaternion-algebra-4: p = 2 + i + j, q = 1 − j + 3k.
P4, Q4 = Quaternion(2, 1, 1, 0), Quaternion(1, 0, -1, 3)


@checker("quaternion-algebra-4")
def _algebra_4(answer):
    """pq − qp = [0, 2 a × b] for p = 2 + i + j, q = 1 − j + 3k."""
    value = as_components(answer)
    expected = _q(P4 * Q4 - Q4 * P4)
    cross = np.cross(P4.vector, Q4.vector)
    return _diagnose(value, expected, [
        (np.zeros(4), "quaternions do not commute: pq − qp is zero only when the vector parts are parallel."),
        (np.concatenate([[0], cross]), "that is [0, a × b]; both products contain a × b, with opposite signs, "
                                       "so the difference is 2 a × b."),
        (-expected, "that is qp − pq; the sign flips with the order."),
        (_q(P4 * Q4), "that is pq alone; subtract qp from it."),
    ], "the scalar parts and the s_a b + s_b a terms cancel; what is left is [0, 2 a × b] = "
       + _fmt_q(expected) + ".",
        "By eq. 38 the only part of pq that changes with the order is a × b.")
