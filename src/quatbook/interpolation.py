"""Interpolating orientations: lerp, nlerp, SLERP and SQUAD (article §7).

Each function takes :class:`~quatbook.Quaternion` objects or arrays ``[..., 4]``
and returns the same kind it was given (a Quaternion if any quaternion argument
was one, else an array). The parameter ``t`` is a number, an array or a sympy
expression, and broadcasts against the quaternions' batch shape like numpy.
Each function is one call of the boundary (:func:`quatbook.boundary.guard`) on a
formula of :mod:`quatbook.formulas`, or a composition of such calls.
"""

from __future__ import annotations

import numpy as np
import sympy

from . import formulas, kinds
from .boundary import SCALAR, direction, guard, quaternion, scalar
from .quaternion import Quaternion, as_quaternion

__all__ = ["lerp", "nlerp", "slerp", "slerp_by_power", "make_continuous", "squad_control_points", "squad",
           "squad_path", "slerp_path", "angular_speed"]

_UNDECIDED = ("{} needs the sign of q1·q2 to choose the short way; pass shortest=False to interpolate "
              "between q1 and q2 exactly as given")


def _orientation(name):
    return direction(name, f"{name} is the zero quaternion, which is no orientation")


#: The interpolation parameter t, refused where 2t(1 − t) (squad's weight) would be beyond the largest float.
_T = scalar("t", refuse=(formulas.beyond_interpolation, "t is too large: |t| must be at most 1e150, beyond which the "
                         "angle tΩ (and squad's 2t(1 − t)) is no longer a finite float"))
_Q1, _Q2 = _orientation("q1"), _orientation("q2")

# The formulas behind the functions.
_LERP = guard(formulas.lerp, quaternion("q1"), quaternion("q2"), scalar("t"), returns=Quaternion, what="lerp")
_SHORTEST_NLERP = guard(formulas.shortest_nlerp, _Q1, _Q2, scalar("t"), returns=Quaternion, what="nlerp",
                        undecided=_UNDECIDED.format("nlerp"))
_NLERP = guard(formulas.nlerp, _Q1, _Q2, scalar("t"), returns=Quaternion, what="nlerp",
               refuse=(formulas.through_zero, "nlerp passes through the zero quaternion here (q₂ = −q₁ at t = ½), "
                                              "which has no direction"))
_SHORTEST_SLERP = guard(formulas.shortest_slerp, _Q1, _Q2, _T, returns=Quaternion, what="slerp",
                        undecided=_UNDECIDED.format("slerp"))
_SLERP = guard(formulas.slerp, _Q1, _Q2, _T, returns=Quaternion, what="slerp")
_CONTROL_POINT = guard(formulas.squad_control_point, _orientation("the keys"), _orientation("the keys"),
                       _orientation("the keys"), returns=Quaternion, what="squad_control_points")
_SQUAD = guard(formulas.squad, _Q1, _Q2, _orientation("s1"), _orientation("s2"), _T, returns=Quaternion, what="squad")
_ANGLE_BETWEEN_SAMPLES = guard(formulas.rotation_angle, quaternion("the orientations"), quaternion("the orientations"),
                               returns=SCALAR, what="the angle between samples")


def lerp(q1, q2, t):
    """Plain linear interpolation (1 − t) q₁ + t q₂ (eq. 89 applied to quaternions).

    The result leaves the unit sphere (its norm dips below 1 between the ends),
    which is why it is not a rotation without normalising; see :func:`nlerp`.
    """
    return _LERP(q1, q2, t)


def nlerp(q1, q2, t, shortest: bool = True):
    """Normalised linear interpolation: (1 − t) q̂₁ + t q̂₂, normalised.

    Cheap and on the right great circle, but it does not move at constant
    angular speed (it is fastest in the middle). With ``shortest`` it first
    replaces q₂ by −q₂ when q₁·q₂ < 0, as slerp does (§7.1.4).

    Raises
    ------
    ValueError
        If an input is zero, or (with ``shortest=False``) the path passes through
        zero: q₂ = −q₁ at t = ½.
    TypeError
        If exact input leaves the sign of q₁·q₂ open (pass ``shortest=False``).
    """
    # with the flip q̂₁·q̂₂ ≥ 0, so the short way never passes through 0; the long way may
    return (_SHORTEST_NLERP if kinds.flag(shortest, "shortest") else _NLERP)(q1, q2, t)


def slerp(q1, q2, t, shortest: bool = True):
    """Spherical linear interpolation (eq. 98 with Ω from eq. 99).

    q_t = sin((1 − t)Ω)/sin Ω · q₁ + sin(tΩ)/sin Ω · q₂,  cos Ω = q̂₁·q̂₂

    Parameters
    ----------
    q1, q2 : Quaternion or array_like (..., 4)
        The orientations at t = 0 and t = 1. They are normalised first.
    t : float, array_like or sympy expression
        The interpolation parameter, usually in [0, 1]. Broadcasts against the batch shape.
    shortest : bool
        If True (the default) and q₁·q₂ < 0, use −q₂ instead, which is the same
        rotation, so that the path takes the short way round in rotation space (§7.1.4).
        With False the path may take the long way: useful for showing the pitfall.

    Returns
    -------
    Quaternion or ndarray
        Unit quaternions, finite for every input, including q₁ = ±q₂.

    Raises
    ------
    ValueError
        If q₁ or q₂ is zero, or a value is NaN or infinite.
    TypeError
        If t is missing, or exact input leaves the sign of q₁·q₂ open (pass ``shortest=False``).

    Notes
    -----
    The formula is :func:`quatbook.formulas.slerp` (with :func:`~quatbook.formulas.shortest_slerp`
    for the short way): eq. 98 in the form cos(tΩ) q̂₁ + sin(tΩ) ê, accurate for every angle.
    See :func:`slerp_by_power` for the equivalent form q₁ (q₁⁻¹ q₂)ᵗ of eq. 96.

    Examples
    --------
    >>> from quatbook import from_axis_angle
    >>> round(slerp(Quaternion(1, 0, 0, 0), from_axis_angle([0, 0, 1], 2.0), 0.25).to_axis_angle()[1], 12)
    0.5
    """
    return (_SHORTEST_SLERP if kinds.flag(shortest, "shortest") else _SLERP)(q1, q2, t)


def slerp_by_power(q1, q2, t):
    """SLERP as the fractional difference q₁ (q₁⁻¹ q₂)ᵗ (eq. 90 and eq. 96).

    The power is qᵗ = exp(t log q) (eq. 91). This takes whichever way round
    q₁⁻¹q₂ points, with no sign flip, and is equal to :func:`slerp` with
    ``shortest=False``. It also works on sympy quaternions.
    """
    a = _unit(q1, "q1")  # orientations: unit first, as in slerp
    b = _unit(q2, "q2")
    result = a * (a.inverse() * b) ** t
    return result if isinstance(q1, Quaternion) or isinstance(q2, Quaternion) else result.as_array()


def _unit(q, name) -> Quaternion:
    """q/|q| as a Quaternion, a zero q refused under its name."""
    return _UNITS[name](as_quaternion(q, name))


_KEYS_IN_RANGE = guard(formulas.itself, _orientation("the keys"), returns=Quaternion, what="the keys")
_UNITS = {name: guard(formulas.normalized, _orientation(name), returns=Quaternion, what="q / |q|")
          for name in ("q1", "q2", "the keys", "the orientations")}


def make_continuous(keys):
    """Flip signs along a sequence of keys so that consecutive keys have q_i · q_{i+1} ≥ 0 (§7.1.4, eq. 67).

    q and −q are the same rotation, but slerp and squad between q_i and q_{i+1}
    take the long way when their dot product is negative. Run this first.

    Parameters
    ----------
    keys : Quaternion of shape (n,) or array_like (n, 4)

    Raises
    ------
    ValueError
        If the keys are not a sequence of shape (n, 4), or a key is zero.
    TypeError
        If exact keys leave the sign of a dot product open.
    """
    q = _keys(keys)
    if len(q) < 2:
        return keys if isinstance(keys, Quaternion) else q.as_array()
    units = _KEYS_IN_RANGE(q)  # tiny keys times 2ᵏ: no underflow in the dot products
    negative = q.kind.decide(units[:-1].dot(units[1:]) < 0, "make_continuous needs the sign of q_i · q_(i+1)")
    flipped = np.concatenate([[False], np.cumsum(negative) % 2 == 1])  # q_n is compared with q_(n−1) as it was flipped
    result = q * np.where(flipped, -1, 1)
    return result if isinstance(keys, Quaternion) else result.as_array()


def _keys(keys) -> Quaternion:
    q = as_quaternion(keys, "the keys")
    if len(q.shape) != 1:
        raise ValueError(f"keys must be a sequence of quaternions with shape (n, 4); got batch shape {q.shape}.")
    return q


def squad_control_points(keys):
    """The SQUAD helper quaternions s_i of eq. 101.

    s_i = exp(−(log(q_{i+1} q_i⁻¹) + log(q_{i−1} q_i⁻¹)) / 4) q_i,  with s_0 = q_0 and s_{n−1} = q_{n−1}.

    This right-multiplied form equals the more common q_i exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1}))/4),
    because log(q a q⁻¹) = q (log a) q⁻¹. The keys are used as given: make
    their signs consistent first with :func:`make_continuous`.

    Parameters
    ----------
    keys : Quaternion of shape (n,) or array_like (n, 4)
        Unit key orientations q_0 … q_{n−1}.

    Returns
    -------
    Quaternion or ndarray of shape (n, 4)
        The control points, one per key.

    Raises
    ------
    ValueError
        If the keys are not a sequence of shape (n, 4), or a key is zero.
    """
    q = _keys(keys)
    _unit(q, "the keys")  # refuses a zero key, by index
    if len(q) <= 2:
        return keys if isinstance(keys, Quaternion) else q.as_array()
    controls = q.as_array()
    controls[1:-1] = _CONTROL_POINT(q[:-2], q[1:-1], q[2:]).as_array()  # eq. 101 for each inner key
    result = Quaternion.from_array(controls)
    return result if isinstance(keys, Quaternion) else result.as_array()


def squad(q1, q2, s1, s2, t):
    """Spherical quadrangle interpolation (eq. 103).

    squad(q_i, q_{i+1}, s_i, s_{i+1}, t) = slerp(slerp(q_i, q_{i+1}, t), slerp(s_i, s_{i+1}, t), 2t(1 − t))

    All three slerps are taken without the sign flip, as the curve must stay
    the one that the control points s_i (eq. 101) were built for: give keys
    with consistent signs (see :func:`make_continuous`). At t = 0 and t = 1
    the weight 2t(1 − t) is 0, so the curve passes through q_i and q_{i+1}.

    Raises
    ------
    ValueError
        If a quaternion is zero, or a value is NaN or infinite.
    TypeError
        If t is missing.
    """
    return _SQUAD(q1, q2, s1, s2, t)


def _segments(keys, u):
    """Split a global parameter u ∈ [0, n − 1] into a segment index i and a local t ∈ [0, 1]."""
    q = make_continuous(_keys(keys))
    q.kind.refuse("a path through keys needs numbers: the segment index floor(u) is not defined for symbols.")
    n = q.shape[0]
    if n < 2:
        raise ValueError("a path needs at least two keys.")
    kind, (u,) = kinds.arguments((u, "the path parameter u"))
    kind.refuse("a path through keys needs a numeric u: the segment index floor(u) is not defined for symbols.")
    u = np.asarray(u)
    if np.any(u < 0) or np.any(u > n - 1):
        raise ValueError(f"the path parameter must lie in [0, {n - 1}] for {n} keys.")
    start = np.minimum(np.floor(u), n - 2)  # of u's own float type, so that t = u − i keeps float32
    return q, start.astype(int), u - start


def squad_path(keys, u):
    """Evaluate the SQUAD curve through n keys at the global parameter u ∈ [0, n − 1].

    Segment i joins key i to key i + 1, with local parameter t = u − i, using
    squad (eq. 103) and the control points of eq. 101. Signs are made
    consistent first (:func:`make_continuous`). The curve is C¹: its angular
    velocity is continuous through the keys.
    """
    q, i, t = _segments(keys, u)
    s = squad_control_points(q)
    result = squad(q[i], q[i + 1], s[i], s[i + 1], t)
    return result if isinstance(keys, Quaternion) else result.as_array()


def slerp_path(keys, u):
    """Piecewise slerp (eq. 98) through n keys at the global parameter u ∈ [0, n − 1].

    Continuous, but its angular velocity jumps at every key: the kink that SQUAD removes.
    """
    q, i, t = _segments(keys, u)
    result = slerp(q[i], q[i + 1], t)
    return result if isinstance(keys, Quaternion) else result.as_array()


def angular_speed(orientations, dt):
    """The angular speed |ω| along a sampled path of unit quaternions, by finite differences of eq. 90.

    Between neighbours q_n and q_{n+1} the rotation q_n⁻¹ q_{n+1} turns by the angle of
    :func:`quatbook.rotation.rotation_angle`; dividing by dt gives the speed. Returns an array one
    shorter than the path.

    Raises
    ------
    ValueError
        If the orientations are not a path of shape (n, 4) with n ≥ 2, one is zero, or dt is not a positive number.
    TypeError
        For exact input (finite differences are a numeric tool).
    """
    q = as_quaternion(orientations, "the orientations")
    if len(q.shape) != 1 or q.shape[0] < 2:
        raise ValueError("the orientations must be a path of at least two quaternions, shape (n, 4) with n ≥ 2; "
                         f"got batch shape {q.shape}.")
    q.kind.refuse("angular_speed needs numbers: it takes finite differences of a sampled path.")
    kind, (step,) = kinds.arguments((dt, "dt"))
    kind.refuse("angular_speed needs a numeric dt: it takes finite differences of a sampled path.")
    if np.any(np.asarray(step) <= 0):
        raise ValueError("dt must be a positive number (the time between samples).")
    q = _unit(q, "the orientations")  # unit first: the neighbours' products stay representable
    angles = _ANGLE_BETWEEN_SAMPLES(q[:-1], q[1:])
    with np.errstate(over="ignore"):
        speed = np.asarray(angles / step)
    if not np.all(np.isfinite(speed)):
        raise OverflowError("angular_speed overflows: dt is too small for the angles between the samples.")
    return speed
