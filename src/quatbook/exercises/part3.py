"""Checkers for the exercises of Part III: the unit quaternions as the 3-sphere (chapter 9), and the
rotations of four dimensions behind the half angle (chapter 10), and rotations that move (chapter 11).

As in Part II, every expected answer is computed by the core (here
:mod:`quatbook.hypersphere` and :mod:`quatbook.four_dimensions`), never typed in, and each checker names the slips that
the chapter's pictures make likely: projecting from +1 instead of −1, forgetting to
divide by 1 + s, the sign of s outside the unit sphere, the half angle taken twice.
"""

from __future__ import annotations

import numpy as np
import sympy

from ..four_dimensions import left_multiplication_matrix, right_multiplication_matrix
from ..kinematics import angular_velocity, integrate_angular_velocity
from ..hypersphere import inverse_stereographic_projection, rotations_taking, stereographic_projection
from ..quaternion import Quaternion
from ..rotation import from_axis_angle, rotation_between
from . import (as_expression_answer, as_quaternion_answer, checker, quaternion_text, same_angle, same_expression,
               same_quaternion, same_rotation, same_vector, tolerance, vector_text)

#: sphere-1: the point q = [1/2, 1/2, 1/2, 1/2] of S³, to project.
SPHERE_1 = Quaternion(0.5, 0.5, 0.5, 0.5)


@checker("sphere-1")
def _sphere_1(answer):
    """The projection v/(1 + s) of [1/2, 1/2, 1/2, 1/2]."""
    v = SPHERE_1.vector
    return same_vector(answer, stereographic_projection(SPHERE_1), what="the projected point", mistakes=[
        (v, "that is the vector part v itself: the projection divides it by 1 + s."),
        (v / (1 - SPHERE_1.scalar), "that is v/(1 − s), the projection from +1: the book projects from −1, p = v/(1 + s)."),
    ])


#: sphere-2: the point of ℝ³ to lift back onto S³.
SPHERE_2 = np.array([0.0, 0.0, 2.0])


@checker("sphere-2")
def _sphere_2(answer):
    """The unit quaternion that projects to (0, 0, 2): the lift [(1 − |p|²)/(1 + |p|²), 2p/(1 + |p|²)]."""
    expected = inverse_stereographic_projection(SPHERE_2)
    r2 = float(SPHERE_2 @ SPHERE_2)
    return same_quaternion(answer, expected, what="the point of S³", mistakes=[
        (Quaternion(-expected.scalar, *expected.vector),
         "the sign of s is wrong: a point outside the unit sphere (|p| > 1) comes from the half s < 0 of S³."),
        (Quaternion(1 - r2, *(2 * SPHERE_2)),
         "that is (1 + |p|²) q: it points the right way from the origin but is not a unit quaternion; "
         "divide by 1 + |p|²."),
        (-expected, f"that is −q, the antipode: it projects to −p/|p|² = {vector_text(stereographic_projection(-expected))}, "
                    "not to p. Here the point of S³ matters, not only the rotation."),
    ])


#: sphere-3: the axis, and the point on it that the rotation's quaternion is to project to.
SPHERE_3 = {"axis": (0.0, 0.0, 1.0), "point": 1.0}


@checker("sphere-3")
def _sphere_3(answer):
    """The angle θ ∈ [0°, 360°) of the turn about z whose quaternion projects to (0, 0, 1): tan(θ/4) = 1, θ = 180°."""
    expected = 4 * np.arctan(SPHERE_3["point"])  # p = tan(θ/4) v̂
    return same_angle(answer, expected, degrees=True, mistakes=[
        (2 * np.arctan(SPHERE_3["point"]),
         "at θ = 90°, q = [cos 45°, sin 45° k] projects to tan 22.5° k: the projection halves the angle inside q "
         "once more, so the point is tan(θ/4) v̂, not tan(θ/2) v̂."),
        (2 * np.pi + expected, "540° reaches the unit sphere too, on the far side: its point is (0, 0, −1)."),
    ])


#: sphere-4: the two directions; the exercise asks for the half turn among the rotations taking one to the other.
SPHERE_4 = {"from": (1.0, 0.0, 0.0), "to": (0.0, 1.0, 0.0)}


@checker("sphere-4")
def _sphere_4(answer):
    """The half turn (180°) that takes x to y: q(π) = q₀ x̂ of :func:`~quatbook.rotations_taking`, whose scalar
    part is 0 (q₀ turns about x × y, perpendicular to x), the half turn about (x + y)/√2."""
    a, b = SPHERE_4["from"], SPHERE_4["to"]
    half_turn = rotations_taking(a, b, np.pi)
    return same_rotation(answer, half_turn, mistakes=[
        (rotation_between(a, b), "that rotation takes x to y, but it is the shortest one, a 90° turn about z: "
                                 "the exercise asks for the one on the same circle that turns by 180°."),
        (from_axis_angle([0, 0, 1], np.pi), "a half turn about z takes x to −x, not to y."),
    ])


#: sphere-6: how far from the origin q = [cos α, sin α v̂] is drawn, derived as an expression in α (0 < α < π).
SPHERE_6 = {"alpha": sympy.Symbol("alpha", positive=True)}


@checker("sphere-6")
def _sphere_6(answer):
    """|p| = sin α/(1 + cos α) = tan(α/2), the length of the core's projection of [cos α, sin α i]
    (the same for every axis v̂), through :func:`same_expression`."""
    alpha = SPHERE_6["alpha"]
    p = stereographic_projection(Quaternion(sympy.cos(alpha), sympy.sin(alpha), sympy.Integer(0), sympy.Integer(0)))
    assert p[1] == 0 and p[2] == 0, p
    expected = p[0]  # positive for 0 < α < π
    verdict = same_expression(answer, expected, what="|p|", mistakes=[
        (expected.subs(alpha, alpha / 2), "that is the length for a rotation angle α, tan(α/4): here α is already "
                                          "the angle inside q, half the rotation angle."),
        (expected ** 2, "that is |p|² = (1 − s)/(1 + s): take its square root."),
        (sympy.sin(alpha), "that is |v| = sin α itself: the projection divides v by 1 + s."),
        (sympy.sin(alpha) / (1 - sympy.cos(alpha)), "that is |v|/(1 − s), the projection from +1: the book projects "
                                                     "from −1, p = v/(1 + s)."),
        (sympy.tan(alpha), "that is tan α: dividing sin α by 1 + cos α halves the angle, tan(α/2)."),
    ])
    if verdict[0]:
        return True, ("|p| = sin α/(1 + cos α) = tan(α/2): 0 at the identity, 1 for a half turn (α = 90°), "
                      "without bound as α → 180°, that is as q → −1.")
    return verdict


# ------------------------------------------------------------------ chapter 10: why the half angle
#: four-d-1: the rotation (axis z, 120°) whose q turns the plane of 1 and k by p ↦ qp.
FOUR_D_1 = {"axis": (0.0, 0.0, 1.0), "angle": np.radians(120)}


def _turn_of_one(matrix):
    """The angle by which a 4×4 matrix turns 1 towards k, in the plane of 1 and k (radians)."""
    image = np.asarray(matrix, dtype=float) @ [1.0, 0.0, 0.0, 0.0]
    return float(np.arctan2(image[3], image[0]))


@checker("four-d-1")
def _four_d_1(answer):
    """α = 60°: p ↦ qp turns the plane of 1 and k by the angle inside q, half the rotation's 120°."""
    q = from_axis_angle(FOUR_D_1["axis"], FOUR_D_1["angle"])
    expected = _turn_of_one(left_multiplication_matrix(q))
    return same_angle(answer, expected, degrees=True, whole_turns=True, mistakes=[
        (FOUR_D_1["angle"], "120° is the turn of space that the sandwich q p q⁻¹ makes; each side of it, qp alone "
                            "included, turns by half of that."),
        (_turn_of_one(right_multiplication_matrix(q.inverse())),
         "−60° is the turn of p ↦ pq⁻¹, multiplying on the right: in the plane of 1 and k it turns the other way."),
        (0.0, "0° is the sandwich's turn of this plane, where its two sides cancel; qp alone turns it."),
    ])


#: four-d-2: the symbol α of q = [cos α, sin α v̂], for the pair of turns of p ↦ q p q.
ALPHA = sympy.Symbol("alpha", real=True)


def _cosines_and_sines(angles):
    return [f(angle) for angle in angles for f in (sympy.cos, sympy.sin)]


@checker("four-d-2")
def _four_d_2(answer):
    """(2α, 0): p ↦ q p q turns the plane of 1 and v̂ by 2α and leaves the plane ⊥ v̂ alone, computed as
    L(q) R(q) for the axis k (the turns of the two planes do not depend on the axis)."""
    angles = as_expression_answer(answer)
    if not isinstance(angles, list) or len(angles) != 2:
        return False, ("give two angles as a pair, (the turn of the plane of 1 and v̂, the turn of the plane ⊥ v̂), "
                       "each an expression in alpha.")
    q = Quaternion(sympy.cos(ALPHA), 0, 0, sympy.sin(ALPHA))
    both = left_multiplication_matrix(q) * right_multiplication_matrix(q)
    one, u = both * sympy.Matrix([1, 0, 0, 0]), both * sympy.Matrix([0, 1, 0, 0])   # u = i, u′ = k × i = j
    expected = [one[0], one[3], u[1], u[2]]   # the cosine and sine of each turn, read off the images
    right, _ = same_expression(_cosines_and_sines(angles), expected, what="the two turns")
    if right:
        return True, "2α and 0: q p q swings 1 towards the axis by 2α and leaves the plane of space perpendicular to it alone."
    for wrong, why in [((ALPHA, ALPHA), "α and α are the turns of p ↦ qp alone; the q on the right turns the planes as well."),
                       ((0, 2 * ALPHA), "0 and 2α are the turns of the true sandwich q p q⁻¹; with q on the right instead "
                                        "of q⁻¹ the right factor turns each plane the other way."),
                       ((2 * ALPHA, 2 * ALPHA), "the right factor q turns the plane ⊥ v̂ by −α, not +α: "
                                                "u q = cos α u − sin α u′."),
                       ((0, 0), "in the plane of 1 and v̂ both factors turn the same way here, so the turns add.")]:
        if same_expression(_cosines_and_sines(angles), _cosines_and_sines(wrong))[0]:
            return False, why
    return False, ("those are not the turns of p ↦ q p q. Work out q·1·q = q² and q u q for u ⊥ v̂, and read off "
                   "each plane's angle.")


#: four-d-3: the rotation p ↦ a p b of ℝ⁴ whose fixed plane the student finds.
FOUR_D_3 = {"a": Quaternion(0.0, 1.0, 0.0, 0.0), "b": Quaternion(0.0, 0.0, 1.0, 0.0)}


@checker("four-d-3")
def _four_d_3(answer):
    """Any non-zero p with i p j = p: the plane of 1 + k and j − i (the kernel of L(i) R(j) − I)."""
    p = as_quaternion_answer(answer)
    a, b = FOUR_D_3["a"], FOUR_D_3["b"]
    length = float(np.sqrt(p.norm_squared()))
    if length <= tolerance():
        return False, "0 is left where it is by every linear map: find a non-zero quaternion."
    image = a * p * b
    if same_quaternion(image, p, atol=tolerance() * max(1.0, length))[0]:
        return True, (f"i p j = p for p = {quaternion_text(p)}: it lies in the plane of 1 + k and j − i, "
                      "which p ↦ i p j leaves where it is.")
    if same_quaternion(b * p * a, p, atol=tolerance() * max(1.0, length))[0]:
        return False, ("that p is fixed by j p i, with the sides swapped: here i multiplies on the left and j on the right. "
                       "Its conjugate p* is a right answer, since conjugating j p i = p gives i p* j = p*.")
    return False, (f"i p j = {quaternion_text(image)} for your p = {quaternion_text(p)}, so it moves. Write "
                   "p = s + xi + yj + zk, multiply out i p j, and compare component by component.")


# ------------------------------------------------------------------ chapter 11: rotations that move
#: kinematics-1: the constant world-frame angular velocity (rad/s), held for 1 s from q₀ = 1.
KINEMATICS_1 = {"omega": (0.0, 0.0, np.pi / 2), "duration": 1.0}


@checker("kinematics-1")
def _kinematics_1(answer):
    """exp(½ ω t) for ω = (0, 0, π/2) and t = 1 s: the quarter turn about z (either sign)."""
    omega, duration = np.array(KINEMATICS_1["omega"]), KINEMATICS_1["duration"]
    expected = integrate_angular_velocity([1.0, 0, 0, 0], [omega], duration)[-1]
    return same_rotation(answer, Quaternion.from_array(expected), mistakes=[
        (Quaternion.pure(omega * duration).exp(), "that is exp(ω t), without the ½: it turns by twice the angle, 180°."),
        (Quaternion(1.0, *(omega * duration / 2)), "that is one Euler step, 1 + ½ ω t: the first terms of the exponential only."),
    ])


#: kinematics-2: the symbols of the rate |ω| and the step Δt, for the factor of one Euler step.
KINEMATICS_2 = {"speed": sympy.Symbol("speed", positive=True), "step": sympy.Symbol("step", positive=True)}


@checker("kinematics-2")
def _kinematics_2(answer):
    """1 + speed²·step²/4: |q|² after one unnormalised Euler step from a unit q, computed by the core."""
    w, h = KINEMATICS_2["speed"], KINEMATICS_2["step"]
    expected = integrate_angular_velocity(Quaternion(1, 0, 0, 0), [[0, 0, w]], h, "euler", normalize=False)[1].norm_squared()
    return same_expression(answer, expected, what="the factor of |q|²", mistakes=[
        (1 + w**2 * h**2, "that is 1 + |ω Δt|²: the step multiplies q by 1 + ½ ω Δt, with the ½."),
        (sympy.sqrt(1 + w**2 * h**2 / 4), "that is the factor of |q|, not of |q|²."),
        (1 + w * h / 2, "the vector part ½ ω Δt adds to |q|² through its square: 1² + |½ ω Δt|²."),
        ((1 + w * h / 2) ** 2, "1 + ½ ω Δt is a quaternion [1, ½ ω Δt], not a number: its |·|² is 1² + |½ ω Δt|²."),
    ])


#: kinematics-3: two orientations dt apart, the second turned by 0.1 rad about the body's x axis.
KINEMATICS_3 = {"dt": 0.05, "axis": (1.0, 0.0, 0.0), "angle": 0.1}


@checker("kinematics-3")
def _kinematics_3(answer):
    """ω = 2 log(q₀⁻¹ q₁)/Δt = (2, 0, 0) rad/s, by :func:`~quatbook.angular_velocity`."""
    dt = KINEMATICS_3["dt"]
    q1 = from_axis_angle(KINEMATICS_3["axis"], KINEMATICS_3["angle"])
    expected = angular_velocity(np.stack([[1.0, 0, 0, 0], q1.as_array()]), dt, "body")[0]
    return same_vector(answer, expected, what="the angular velocity", mistakes=[
        (expected / 2, "that is log(q₀⁻¹q₁)/Δt: the quaternion holds half the angle, so ω = 2 log(q₀⁻¹q₁)/Δt."),
        (expected * dt, "that is the angle turned, ω Δt, in radians: divide by Δt = 0.05 s."),
        (np.degrees(expected), "that is in degrees per second: the exercise asks for rad/s."),
    ])
