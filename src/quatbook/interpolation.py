"""Interpolating orientations: lerp, nlerp, SLERP and SQUAD (article §7).

Each function takes :class:`~quatbook.Quaternion` objects or arrays ``[..., 4]``
and returns the same kind it was given (a Quaternion if any input was one).
The parameter ``t`` is a number or an array, and broadcasts against the
quaternions' batch shape like numpy.
"""

from __future__ import annotations

import numpy as np
import sympy

from ._backend import functions_for, is_symbolic, require_finite, require_nonzero
from .quaternion import Quaternion, as_quaternion, elementwise


def _unit(q, what: str) -> Quaternion:
    """q / |q| (eq. 58), after checking that q is finite and not zero."""
    q = as_quaternion(q)
    require_finite(*q.components, what=what)
    n2 = q.norm_squared()
    require_nonzero(n2, f"{what} is the zero quaternion, which is no orientation.")
    return q / functions_for(n2).sqrt(n2)  # what q.normalized() computes, without working out |q|² again


def _like_input(result: Quaternion, *inputs):
    """Return a Quaternion if any input was one, else an array [..., 4]."""
    if any(isinstance(q, Quaternion) for q in inputs):
        return result
    return result.as_array()


def lerp(q1, q2, t):
    """Plain linear interpolation (1 − t) q₁ + t q₂ (eq. 89 applied to quaternions).

    The result leaves the unit sphere (its norm dips below 1 between the ends),
    which is why it is not a rotation without normalising; see :func:`nlerp`.
    """
    a, b = as_quaternion(q1), as_quaternion(q2)
    return _like_input((1 - np.asarray(t)) * a + np.asarray(t) * b, q1, q2)


def nlerp(q1, q2, t, shortest: bool = True):
    """Normalised linear interpolation: (1 − t) q₁ + t q₂, normalised.

    Cheap and on the right great circle, but it does not move at constant
    angular speed (it is fastest in the middle). With ``shortest`` it first
    replaces q₂ by −q₂ when q₁·q₂ < 0, as slerp does (§7.1.4).
    """
    a, b = _unit(q1, "q1"), _unit(q2, "q2")
    if shortest:
        b = np.where(a.dot(b) < 0, -1.0, 1.0) * b
    t = np.asarray(t, dtype=float)
    return _like_input(((1 - t) * a + t * b).normalized(), q1, q2)


def slerp(q1, q2, t, shortest: bool = True):
    """Spherical linear interpolation (eq. 98 with θ from eq. 99).

    q_t = sin((1 − t)θ)/sin θ · q₁ + sin(tθ)/sin θ · q₂,  cos θ = q₁·q₂ / (|q₁||q₂|)

    Parameters
    ----------
    q1, q2 : Quaternion or array_like (..., 4)
        The orientations at t = 0 and t = 1. They are normalised first.
    t : float or array_like
        The interpolation parameter, usually in [0, 1]. Broadcasts against the batch shape.
    shortest : bool
        If True (the default) and q₁·q₂ < 0, use −q₂ instead, which is the same
        rotation, so that the path takes the short way round (§7.1.4).
        With False the path may take the long way: useful for showing the pitfall.

    Returns
    -------
    Quaternion or ndarray
        Unit quaternions, finite for every input, including q₁ = ±q₂.

    Raises
    ------
    ValueError
        If q₁ or q₂ is zero, or holds NaN or infinity.

    Notes
    -----
    The weights are evaluated as ``(1 − t) · sinc((1 − t)θ) / sinc(θ)`` with
    sinc x = sin x / x, which is the same number as sin((1 − t)θ)/sin θ but
    tends to the linear weights 1 − t and t as θ → 0. That is the article's
    fall-back to linear interpolation for tiny angles (§7.1.4), with no
    threshold and no division by zero. When the long way is asked for between
    exactly opposite quaternions (θ = π), every great circle is a shortest
    path; the one through q₁ i is used. Symbolic input uses eq. 98 as written.
    See :func:`slerp_by_power` for the equivalent form q₁ (q₁⁻¹ q₂)ᵗ of eq. 96.
    """
    if is_symbolic(t, *as_quaternion(q1).components, *as_quaternion(q2).components):
        a, b = as_quaternion(q1), as_quaternion(q2)
        theta = sympy.acos(a.dot(b) / (a.norm() * b.norm()))
        result = (sympy.sin((1 - t) * theta) * a + sympy.sin(t * theta) * b) / sympy.sin(theta)
        return _like_input(result, q1, q2)
    a, b = as_quaternion(q1), as_quaternion(q2)

    def on_block(s1, x1, y1, z1, s2, x2, y2, z2, t):
        return _slerp_numeric(Quaternion(s1, x1, y1, z1), Quaternion(s2, x2, y2, z2), t, shortest).components

    components = elementwise(
        on_block, *a.components, *b.components, np.asarray(t, dtype=float),
        validate=lambda: (_unit(q1, "q1"), _unit(q2, "q2")),
    )
    return _like_input(Quaternion(*components), q1, q2)


def _slerp_numeric(a, b, t, shortest):
    """Eq. 98 on numbers: the body of :func:`slerp`, run on a block of the batch at a time."""
    a, b = _unit(a, "q1"), _unit(b, "q2")
    cos_theta = a.dot(b)
    if shortest:
        sign = np.where(cos_theta < 0, -1.0, 1.0)
        b, cos_theta = sign * b, sign * cos_theta
    theta = np.arccos(np.clip(cos_theta, -1.0, 1.0))
    sinc_theta = np.sinc(theta / np.pi)  # sin θ / θ: 1 at θ = 0, 0 only at θ = π
    opposite = sinc_theta < 1e-12
    safe = np.where(opposite, 1.0, sinc_theta)
    w1 = (1 - t) * np.sinc((1 - t) * theta / np.pi) / safe
    w2 = t * np.sinc(t * theta / np.pi) / safe
    result = w1 * a + w2 * b
    if np.any(opposite):
        # θ = π on the long way: turn through the great circle from q₁ towards q₁ i (q₁ · q₁ i = 0).
        around = np.cos(np.pi * t) * a + np.sin(np.pi * t) * (a * Quaternion(0, 1, 0, 0))
        result = Quaternion(*(np.where(opposite, g, r) for r, g in zip(result.components, around.components)))
    return result


def slerp_by_power(q1, q2, t):
    """SLERP as the fractional difference q₁ (q₁⁻¹ q₂)ᵗ (eq. 90 and eq. 96).

    The power is qᵗ = exp(t log q) (eq. 91). This takes whichever way round
    q₁⁻¹q₂ points, with no sign flip, and is equal to :func:`slerp` with
    ``shortest=False``. It also works on sympy quaternions.
    """
    a, b = as_quaternion(q1), as_quaternion(q2)
    return _like_input(a * (a.inverse() * b) ** t, q1, q2)


def make_continuous(keys):
    """Flip signs along a sequence of keys so that consecutive keys have q_i · q_{i+1} ≥ 0 (§7.1.4, eq. 67).

    q and −q are the same rotation, but slerp and squad between q_i and q_{i+1}
    take the long way when their dot product is negative. Run this first.

    Parameters
    ----------
    keys : Quaternion of shape (n,) or array_like (n, 4)
    """
    q = as_quaternion(keys)
    array = q.as_array().astype(float).copy()
    if array.ndim != 2:
        raise ValueError(f"keys must be a sequence of quaternions with shape (n, 4); got {array.shape}.")
    for i in range(1, len(array)):
        if np.dot(array[i - 1], array[i]) < 0:
            array[i] = -array[i]
    return _like_input(Quaternion.from_array(array), keys)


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
        If the keys are not a sequence of shape (n, 4), or are zero, NaN or infinite.
    """
    q = as_quaternion(keys)
    if len(q.shape) != 1:
        raise ValueError(f"keys must be a sequence of quaternions with shape (n, 4); got batch shape {q.shape}.")
    require_finite(*q.components, what="the keys")
    array = q.as_array().astype(float)
    controls = array.copy()
    if len(array) > 2:
        previous, current, following = (Quaternion.from_array(array[sl]) for sl in (slice(0, -2), slice(1, -1), slice(2, None)))
        inverse = current.inverse()
        tangent = ((following * inverse).log() + (previous * inverse).log()) * (-0.25)
        controls[1:-1] = (tangent.exp() * current).as_array()
    return _like_input(Quaternion.from_array(controls), keys)


def squad(q1, q2, s1, s2, t):
    """Spherical quadrangle interpolation (eq. 103).

    squad(q_i, q_{i+1}, s_i, s_{i+1}, t) = slerp(slerp(q_i, q_{i+1}, t), slerp(s_i, s_{i+1}, t), 2t(1 − t))

    All three slerps are taken without the sign flip, as the curve must stay
    the one that the control points s_i (eq. 101) were built for: give keys
    with consistent signs (see :func:`make_continuous`). At t = 0 and t = 1
    the weight 2t(1 − t) is 0, so the curve passes through q_i and q_{i+1}.
    """
    t = np.asarray(t, dtype=float)
    along_keys = slerp(q1, q2, t, shortest=False)
    along_controls = slerp(s1, s2, t, shortest=False)
    result = slerp(along_keys, along_controls, 2 * t * (1 - t), shortest=False)
    return _like_input(as_quaternion(result), q1, q2, s1, s2)


def _segments(keys, u):
    """Split a global parameter u ∈ [0, n − 1] into a segment index i and a local t ∈ [0, 1]."""
    q = make_continuous(as_quaternion(keys))
    n = q.shape[0]
    if n < 2:
        raise ValueError("a path needs at least two keys.")
    u = np.asarray(u, dtype=float)
    require_finite(u, what="the path parameter")
    if np.any(u < 0) or np.any(u > n - 1):
        raise ValueError(f"the path parameter must lie in [0, {n - 1}] for {n} keys.")
    i = np.minimum(np.floor(u).astype(int), n - 2)
    return q, i, u - i


def squad_path(keys, u):
    """Evaluate the SQUAD curve through n keys at the global parameter u ∈ [0, n − 1].

    Segment i joins key i to key i + 1, with local parameter t = u − i, using
    squad (eq. 103) and the control points of eq. 101. Signs are made
    consistent first (:func:`make_continuous`). The curve is C¹: its angular
    velocity is continuous through the keys.
    """
    q, i, t = _segments(keys, u)
    s = as_quaternion(squad_control_points(q))
    result = squad(q[i], q[i + 1], s[i], s[i + 1], t)
    return _like_input(result, keys)


def slerp_path(keys, u):
    """Piecewise slerp (eq. 98) through n keys at the global parameter u ∈ [0, n − 1].

    Continuous, but its angular velocity jumps at every key: the kink that SQUAD removes.
    """
    q, i, t = _segments(keys, u)
    return _like_input(slerp(q[i], q[i + 1], t), keys)


def angular_speed(orientations, dt):
    """The angular speed |ω| along a sampled path of unit quaternions, by finite differences of eq. 90.

    Between neighbours q_n and q_{n+1} the rotation q_n⁻¹ q_{n+1} turns by
    2 atan2(|v|, |s|); dividing by dt gives the speed. Returns an array one shorter than the path.
    """
    q = as_quaternion(orientations)
    step = q[:-1].conjugate() * q[1:]
    vlen = np.sqrt(step.x ** 2 + step.y ** 2 + step.z ** 2)
    return 2 * np.arctan2(vlen, np.abs(step.s)) / dt
