"""Checkers for the exercises of Part II: rotations, slerp, squad and the comparison chapter.

Each checker takes a student's answer and returns ``(correct, message)``. Answers
may be :class:`~quatbook.Quaternion` objects, lists or arrays ``[s, x, y, z]`` (or
``[x, y, z]`` for vectors), and may hold sympy numbers such as ``sqrt(2)/2``. A
rotation is accepted as q or −q, since both rotate alike (eq. 88). The expected
answers are computed by the core, never typed in.
"""

from __future__ import annotations

import numpy as np
import sympy

from ..interpolation import make_continuous, slerp, squad, squad_control_points
from ..quaternion import Quaternion
from ..euler import from_euler
from ..rotation import from_axis_angle, from_matrix, to_matrix
from . import (DEGREES_FOR_RADIANS, AnswerError, close as _close_within, same_turn, as_quaternion_answer, as_vector_answer, checker,
               same_composition, same_expression, same_quaternion, same_rotated_vector, same_rotation, same_slerp,
               tolerance)


# ------------------------------------------------------------------ reading answers
def _numbers(answer, size: int, what: str) -> np.ndarray:
    """The answer as ``size`` floats, read by the package's reader
    (:func:`~quatbook.exercises.as_vector_answer`: sympy numbers evaluated, NaN, text and None refused)."""
    if isinstance(answer, sympy.MatrixBase):
        answer = list(answer)
    count = np.size(np.asarray(answer.components if isinstance(answer, Quaternion) else answer, dtype=object))
    if count != size and not isinstance(answer, (str, bytes)) and answer is not None:
        raise AnswerError(f"the exercise asks for {what} ({size} numbers); yours has {count}.")
    return as_vector_answer(answer, size)


def _vector(answer):
    """A 3-vector from a 3-component answer or from a pure quaternion; ``(None, why)`` if it is not pure."""
    if isinstance(answer, Quaternion) or np.size(np.asarray(answer, dtype=object)) == 4:
        q = as_quaternion_answer(answer)
        if abs(q.s) > tolerance():
            return None, (
                f"your answer is the quaternion {_show(q)}, with real part {q.s:+.4f}: a rotated vector "
                "is a pure quaternion. Did you compute qp instead of the sandwich q p q⁻¹?"
            )
        return q.vector, ""
    return _numbers(answer, 3, "a vector [x, y, z]"), ""


def _show(q: Quaternion) -> str:
    return "[" + ", ".join(f"{float(c):+.4f}" for c in q.components) + "]"


def _same_rotation(a: Quaternion, b: Quaternion) -> bool:
    """True when a and b are the same rotation: equal up to sign once normalised (within the run's tolerance)."""
    return same_turn(a.normalized(), b.normalized(), tolerance())


def _close(a, b) -> bool:
    """The package's comparison, within the run's tolerance."""
    return _close_within(a, b, tolerance())


# ------------------------------------------------------------------ rotations (chapter 5)
#: rotations-1: the quaternion of a 90° turn about the y axis.
ROTATIONS_1 = {"axis": (0.0, 1.0, 0.0), "angle": np.pi / 2}


@checker("rotations-1")
def _rotations_1(answer):
    """A unit quaternion (or a rotation matrix) for 90° about y; q and −q are both right (eq. 88)."""
    return same_rotation(answer, from_axis_angle(ROTATIONS_1["axis"], ROTATIONS_1["angle"]))


#: rotations-2: p = (1, 0, 0) turned by 120° about (1, 1, 1).
ROTATIONS_2 = {"axis": (1.0, 1.0, 1.0), "angle": 2 * np.pi / 3, "p": (1.0, 0.0, 0.0)}


@checker("rotations-2")
def _rotations_2(answer):
    """p = (1, 0, 0) turned by 120° about (1, 1, 1) (eq. 86), through :func:`same_rotated_vector`."""
    p = np.array(ROTATIONS_2["p"])
    q = from_axis_angle(ROTATIONS_2["axis"], ROTATIONS_2["angle"])
    v, why = _vector(answer)
    if v is None:
        return False, why
    twice = (from_axis_angle(ROTATIONS_2["axis"], 2 * ROTATIONS_2["angle"]).rotate(p),
             "that is p turned by 240° (or by −120°: the same here). Either the angle was not halved "
             "in q = [cos θ/2, sin θ/2 v̂], or you computed q⁻¹ p q, which turns the other way.")
    unturned = (p, "that is p itself, not turned: compute q [0, p] q⁻¹ (eq. 86).")
    half = ROTATIONS_2["angle"] / 2  # q built from the axis (1, 1, 1) as it is, and p′ = q p q* (not q⁻¹)
    long_q = Quaternion.from_scalar_vector(np.cos(half), np.sin(half) * np.array(ROTATIONS_2["axis"]))
    unnormalised = ((long_q * Quaternion.pure(p) * long_q.conjugate()).vector,
                    f"your vector has length {np.linalg.norm(p) * float(long_q.norm_squared()):.4f}, |q|² times too long: "
                    "q was built from the axis (1, 1, 1) itself. Normalise it first, v̂ = (1, 1, 1)/√3, so that |q| = 1.")
    verdict = same_rotated_vector(v, q, p, mistakes=[unturned, twice, unnormalised])
    if verdict[0]:
        return True, f"120° about (1, 1, 1) cycles the axes: i goes to j, so p′ = {np.round(q.rotate(p), 6) + 0.0}."
    if verdict[1].endswith("; that is not the rotated vector.") and not _close(np.linalg.norm(v), np.linalg.norm(p)):
        return False, verdict[1] + f" Its length is {np.linalg.norm(v):.4f}, but a rotation keeps the length 1 of p."
    return verdict


#: rotations-4: first 90° about x, then 90° about the fixed y axis, as one quaternion.
ROTATIONS_4 = {"first": ((1.0, 0.0, 0.0), np.pi / 2), "second": ((0.0, 1.0, 0.0), np.pi / 2)}


@checker("rotations-4")
def _rotations_4(answer):
    """First 90° about x, then 90° about the fixed y: q_y q_x, through :func:`same_composition`."""
    first = from_axis_angle(*ROTATIONS_4["first"])
    second = from_axis_angle(*ROTATIONS_4["second"])
    mistakes = [
        (first * second, "that is q_x q_y, which turns about the fixed y axis first and then about x (or about x first "
                         "and then about the object's own, turned y axis): wrong multiplication order for two turns "
                         "about fixed axes. In q₂ q₁ p q₁⁻¹ q₂⁻¹ the first rotation sits next to p."),
        (second * from_axis_angle((1.0, 0.0, 0.0), np.pi), "check the half angles: each factor should be [cos 45°, sin 45° axis]."),
    ]
    verdict = same_composition(answer, first, second, mistakes=mistakes)
    if verdict[0]:
        return True, "q = q_y q_x: the rotation applied first stands on the right, next to p."
    return verdict


# ------------------------------------------------------------------ slerp (chapter 6)
#: slerp-1: a third of the way from the identity to 90° about z.
SLERP_1 = {"q1": Quaternion(1.0, 0.0, 0.0, 0.0), "q2": from_axis_angle((0.0, 0.0, 1.0), np.pi / 2), "t": 1 / 3}


@checker("slerp-1")
def _slerp_1(answer):
    """slerp(1, 90° about z, 1/3) = 30° about z (eq. 98); lerp, nlerp, swapped ends diagnosed."""
    q1, t = SLERP_1["q1"], SLERP_1["t"]
    no_half = Quaternion(0.0, 0.0, 0.0, 1.0)  # [cos 90°, sin 90° k]: 90° about z built without the half angle
    return same_slerp(answer, q1, SLERP_1["q2"], t, mistakes=[
        (slerp(q1, no_half, t), "that is 60° about z, twice the answer. Either q₂ was built without the half angle "
                                "([cos 90°, sin 90° k] = k turns by 180°, and a third of that is 60°), or the ends "
                                "are swapped, or 1 − t was used (t = 2/3 of the way is 60° too). q₂ = [cos 45°, sin 45° k], "
                                "and at t = 0 slerp starts at q₁."),
    ])


#: slerp-2: the halfway orientation between two quaternions whose dot product is negative.
SLERP_2 = {"q1": from_axis_angle((1.0, 0.0, 0.0), np.radians(10.0)),
           "q2": -from_axis_angle((0.0, 1.0, 0.0), np.radians(70.0))}


@checker("slerp-2")
def _slerp_2(answer):
    """Halfway between q₁ and q₂ with q₁·q₂ < 0: the short way (eq. 98), through :func:`same_slerp`."""
    q1, q2 = SLERP_2["q1"], SLERP_2["q2"]
    long_way = (slerp(q1, q2, 0.5, shortest=False),
                "that is halfway along the long way round: q₁·q₂ is negative, so replace q₂ by −q₂ first "
                "(the same orientation) and slerp again (§7.1.4).")
    verdict = same_slerp(answer, q1, q2, 0.5, mistakes=[long_way])
    if verdict[0]:
        return True, "halfway along the short way: you flipped q₂ to −q₂ because q₁·q₂ < 0."
    return verdict


#: slerp-3: the logarithm of the rotation by 120° about z.
SLERP_3 = {"q": from_axis_angle((0.0, 0.0, 1.0), 2 * np.pi / 3)}


@checker("slerp-3")
def _slerp_3(answer):
    """log q of 120° about z (eq. 93), through :func:`same_quaternion`."""
    expected = SLERP_3["q"].log()
    mistakes = [
        (2 * expected.as_array(), "that is the full rotation angle 2π/3; the logarithm holds the angle α of "
                                  "q = [cos α, sin α v̂], i.e. half of it."),
        (np.degrees(expected.as_array()), "the angle must be in radians: 60° is π/3."),
    ]
    verdict = same_quaternion(answer, expected, what="log q", mistakes=mistakes)
    if verdict[0]:
        return True, "log [cos 60°, sin 60° k] = [0, (π/3) k]: the half angle, in radians, along the axis."
    if abs(as_quaternion_answer(answer).s) > tolerance():
        return False, "the logarithm of a unit quaternion is pure: its real part is ln|q| = 0 (eq. 93)."
    return verdict


# ------------------------------------------------------------------ squad (chapter 7)
#: squad-1: the control point s₁ for three keys.
SQUAD_KEYS = Quaternion.from_array(np.array([
    from_axis_angle((0.0, 0.0, 1.0), 0.0).as_array(),
    from_axis_angle((0.0, 0.0, 1.0), np.pi / 2).as_array(),
    from_axis_angle((1.0, 0.0, 0.0), np.pi / 2).as_array(),
]))


@checker("squad-1")
def _squad_1(answer):
    """The control point s₁ of three keys (eq. 101), through :func:`same_rotation`."""
    keys = SQUAD_KEYS
    expected = Quaternion.from_array(squad_control_points(keys).as_array()[1])
    q0, q1, q2 = keys[0], keys[1], keys[2]
    inverse = q1.inverse()
    tangent = (q2 * inverse).log() + (q0 * inverse).log()
    mistakes = [
        ((tangent * 0.25).exp() * q1, "the sign: eq. 101 has exp(−(…)/4), a minus in front."),
        ((tangent * -0.5).exp() * q1, "divide the sum of the logarithms by 4, not by 2."),
        ((tangent * -0.25).exp(), "you forgot the final factor q₁: s₁ = exp(…) q₁."),
    ]
    verdict = same_rotation(answer, expected, mistakes=mistakes)
    if verdict[0]:
        return True, "s₁ = exp(−(log(q₂q₁⁻¹) + log(q₀q₁⁻¹))/4) q₁ (eq. 101)."
    return verdict


#: squad-2: make a list of keys sign-consistent.
SQUAD_2_KEYS = np.array([
    from_axis_angle((0.0, 0.0, 1.0), np.radians(a)).as_array() * sign
    for a, sign in ((0.0, 1), (60.0, -1), (120.0, -1), (180.0, 1), (240.0, -1))
])


@checker("squad-2")
def _squad_2(answer):
    array = np.asarray(answer.as_array() if isinstance(answer, Quaternion) else answer, dtype=object)
    if array.shape != SQUAD_2_KEYS.shape:
        return False, f"give all {len(SQUAD_2_KEYS)} keys, as an array of shape {SQUAD_2_KEYS.shape}."
    given = np.vectorize(lambda v: float(sympy.N(v)), otypes=[float])(array)
    expected = make_continuous(SQUAD_2_KEYS)
    for g, k in zip(given, SQUAD_2_KEYS):
        if not (_close(g, k) or _close(g, -k)):
            return False, "only flip signs: each key must stay ±itself, or it changes the orientation."
    if _close(given, expected) or _close(given, -expected):
        return True, "each key now has a non-negative dot product with the one before it."
    if _close(given, SQUAD_2_KEYS):
        return False, "these are the keys as given: flip the sign of each key whose dot product with the previous one is negative."
    dots = np.einsum("ij,ij->i", given[:-1], given[1:])
    bad = int(np.argmax(dots < 0))
    if np.any(dots < 0):
        return False, (f"keys {bad} and {bad + 1} still have a negative dot product ({dots[bad]:+.3f}). "
                       "Compare each key with the previous key after its own flip, not with the original list.")
    return False, "compare each key with the one before it and flip it when the dot product is negative."


#: squad-5: SQUAD with q₁ = q₂ = 1 and s₁ = s₂ = k turns about z only; its turn angle θ(t), derived.
SQUAD_5 = {"t": sympy.Symbol("t", real=True)}


def squad_5_turn():
    """θ(t) of squad(1, 1, k, k, t), read off the core's exact result [cos(θ/2), 0, 0, sin(θ/2)]."""
    one, k = Quaternion(sympy.Integer(1), 0, 0, 0), Quaternion(0, 0, 0, sympy.Integer(1))
    q = squad(one, one, k, k, SQUAD_5["t"])
    half = q.scalar.args[0]
    assert q.scalar == sympy.cos(half) and list(q.vector) == [0, 0, sympy.sin(half)], q
    return 2 * half


@checker("squad-5")
def _squad_5(answer):
    """The turn angle 2πt(1 − t) = π·2t(1 − t) of squad(1, 1, k, k, t), through :func:`same_expression`."""
    theta, t = squad_5_turn(), SQUAD_5["t"]
    weight = theta / sympy.pi  # the outer weight 2t(1 − t): the half turn k is π away from 1
    verdict = same_expression(answer, theta, what="θ(t)", mistakes=[
        (theta / 2, "that is the angle inside the quaternion, θ/2: the turn is twice it (q = [cos θ/2, sin θ/2 k])."),
        (weight, "that is the outer weight 2t(1 − t) alone: the outer slerp goes that fraction of the way from 1 "
                 "to k, whose turn is 180° = π, so θ = π times the weight."),
        (sympy.pi * (1 - weight), "the weight is the other way round: at weight w the outer slerp is w of the way "
                                  "from its first argument, slerp(1, 1, t) = 1, towards slerp(k, k, t) = k."),
        (sympy.pi * t, "that is slerp(1, k, t), a turn growing at a steady rate: SQUAD's outer weight is 2t(1 − t), not t."),
    ])
    if verdict[0]:
        return True, "θ(t) = π · 2t(1 − t): 0 at both keys, largest at t = ½, where it is π/2, a quarter turn."
    return verdict


# ------------------------------------------------------------------ comparison (chapter 8)
#: comparison-1: the matrix of a quaternion.
COMPARISON_1 = {"q": from_axis_angle((0.0, 0.0, 1.0), np.pi / 2)}


@checker("comparison-1")
def _comparison_1(answer):
    m = _numbers(answer, 9, "a 3×3 matrix").reshape(3, 3)
    expected = to_matrix(COMPARISON_1["q"])
    if _close(m, expected):
        return True, "90° about z sends x to y and y to −x: the columns of R are the images of the axes."
    if _close(m, expected.T):
        return False, "that is the transpose, the inverse rotation: the columns (not the rows) are the rotated axes."
    axis, angle = COMPARISON_1["q"].to_axis_angle()
    if _close(m, to_matrix(from_axis_angle(axis, np.degrees(angle)))):
        return False, "that is the matrix of a turn by 90 radians: " + DEGREES_FOR_RADIANS
    return False, "apply q to i, j and k and put the results in the columns of R."


#: comparison-2: a second Euler triple for the same gimbal-locked orientation.
COMPARISON_2 = {"given": (30.0, 90.0, 10.0)}


@checker("comparison-2")
def _comparison_2(answer):
    yaw, pitch, roll = _numbers(answer, 3, "(yaw, pitch, roll) in degrees")
    given = COMPARISON_2["given"]
    if _close([yaw, pitch, roll], given):
        return False, "that is the triple you were given: find a different one."
    target = from_euler(*np.radians(given))
    mine = from_euler(*np.radians([yaw, pitch, roll]))
    if _same_rotation(target, mine):
        return True, (f"yes: at pitch 90° only yaw − roll counts ({yaw:.0f}° − {roll:.0f}° = "
                      f"{(yaw - roll + 180) % 360 - 180:.0f}°), so infinitely many triples give this orientation.")
    if np.isclose(pitch, 90.0) and np.isclose((yaw + roll - 40.0 + 180) % 360 - 180, 0.0):
        return False, "close: at pitch +90° the difference yaw − roll is what counts, not the sum."
    if _same_rotation(target, from_euler(yaw, pitch, roll)) or np.isclose(pitch, np.pi / 2):
        return False, (f"your angles ({yaw:.4g}, {pitch:.4g}, {roll:.4g}) look like radians; the exercise asks for "
                       f"degrees: np.degrees gives ({np.degrees(yaw):.4g}°, {np.degrees(pitch):.4g}°, {np.degrees(roll):.4g}°).")
    return False, "keep pitch at 90° and change yaw and roll by the same amount."


#: comparison-3: the quaternion of a rotation matrix.
COMPARISON_3 = {"matrix": to_matrix(from_axis_angle((1.0, 1.0, 0.0), np.radians(60.0)))}


@checker("comparison-3")
def _comparison_3(answer):
    """The quaternion of a rotation matrix, through :func:`same_rotation` (q or −q; the matrix itself is refused
    below, since the exercise asks to leave matrix form)."""
    expected = from_matrix(COMPARISON_3["matrix"])
    if np.size(np.asarray(answer, dtype=object)) == 9:
        return False, "that is the matrix itself: the exercise asks for its quaternion [s, x, y, z]."
    inverse = (expected.conjugate(), "that is the inverse rotation (the conjugate): did you read the matrix transposed?")
    verdict = same_rotation(answer, expected, mistakes=[inverse])
    if verdict[0]:
        return True, "60° about (1, 1, 0)/√2; q and −q are both right."
    return verdict


#: comparison-5: the trace R₀₀ + R₁₁ + R₂₂ of the matrix of a turn by θ, derived as an expression in θ.
COMPARISON_5 = {"theta": sympy.Symbol("theta", real=True)}


@checker("comparison-5")
def _comparison_5(answer):
    """tr R = 1 + 2 cos θ, the trace of the core's to_matrix for a turn by θ (about z: the trace is the same
    about every axis, as the solution checks), through :func:`same_expression`."""
    theta = COMPARISON_5["theta"]
    zero, one = sympy.Integer(0), sympy.Integer(1)
    expected = to_matrix(from_axis_angle([zero, zero, one], theta)).trace()
    four_s_squared = expected + 1  # 1 + tr R = 4s², with s = cos(θ/2)
    verdict = same_expression(answer, expected, what="the trace", mistakes=[
        (four_s_squared, "that is 1 + tr R = 4s², the step before: subtract the 1."),
        (four_s_squared.subs(theta, 2 * theta) - 1,
         "that is 4s² − 1 with s = cos θ: a turn by θ has s = cos(θ/2), the half angle."),
        (expected.subs(theta, theta / 2), "the half angle belongs to the quaternion: the matrix turns by θ itself, "
                                          "so its trace has cos θ."),
        (expected.subs(theta, 0), "that is the trace of the identity, the turn by 0: the trace depends on θ."),
    ])
    if verdict[0]:
        return True, ("tr R = 4s² − 1 = 4cos²(θ/2) − 1 = 1 + 2cos θ, for every axis: the trace gives the angle of "
                      "a rotation matrix, cos θ = (tr R − 1)/2.")
    return verdict
