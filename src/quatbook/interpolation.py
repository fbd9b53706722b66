"""Interpolating orientations: lerp, nlerp, SLERP and SQUAD (article §7).

Each function takes :class:`~quatbook.Quaternion` objects or arrays ``[..., 4]``
and returns the same kind it was given (a Quaternion if any quaternion argument
was one, else an array). The parameter ``t`` is a number, an array or a sympy
expression, and broadcasts against the quaternions' batch shape like numpy.
"""

from __future__ import annotations

import math

import numpy as np
import sympy

from . import _kinds
from ._kinds import ARRAY, EXACT, FLOAT
from .quaternion import (
    Quaternion,
    UnsafeBlock,
    _direction,
    _to_exact,
    as_float64_if_float,
    _normalized,
    as_quaternion,
    like_input,
    unit_named,
    elementwise,
    norm_squared_in_range,
)


def _units_of_one_kind(quaternions, names, t):
    """The unit quaternions (checked non-zero, each named in errors) and t, all of one kind:
    ``(kind, [components of each], t)``. Exact wins over numbers, under the mixing rule."""
    t_kind, t = _parameter_and_kind(t)
    units = [unit_named(as_quaternion(q, name), name) for q, name in zip(quaternions, names)]
    kinds = {u._kind for u in units} | {t_kind}
    if EXACT in kinds:
        t = t if t_kind is EXACT else _kinds.exact(np.asarray(t) if t_kind is ARRAY else t, "t")
        return EXACT, [_to_exact(u._c, u._kind, name) for u, name in zip(units, names)], t
    if kinds == {FLOAT}:
        return FLOAT, [u._c for u in units], t
    return ARRAY, [as_float64_if_float(u._kind, u._c) for u in units], t


def _interpolate(formulas, quaternions, names, t):
    """Run an interpolation formula (``formulas[kind]``, on unit components and t) as a Quaternion.

    A batch is read once: each block is checked and normalised on the way (``prepare``);
    if a block holds a zero quaternion or one whose norm needs scaling, the careful path
    normalises everything first and names the argument at fault.
    """
    qs = [as_quaternion(q, name) for q, name in zip(quaternions, names)]
    t_kind, t_value = _parameter_and_kind(t)
    if t_kind is not EXACT and np.size(t_value):
        largest = _LARGEST_T if np.result_type(t_value) != np.float32 else _LARGEST_T32
        if float(np.max(np.abs(t_value))) > largest:
            raise ValueError(f"t is {float(np.max(np.abs(t_value))):g} in size: it must be at most {largest:g}, "
                             "beyond which the angle tΩ (and squad's 2t(1 − t)) is no longer a finite float.")
    kinds = {q._kind for q in qs} | {t_kind}
    if ARRAY in kinds and EXACT not in kinds:
        components = [c for q in qs for c in as_float64_if_float(q._kind, q._c)]
        try:
            return Quaternion._make(ARRAY, elementwise(_normalising_first(formulas[ARRAY], len(qs)), *components,
                                                       t_value, prepare=_norms_squared))
        except UnsafeBlock:
            pass
    kind, units, t_value = _units_of_one_kind(qs, names, t_value)
    components = [c for unit in units for c in unit]
    if kind is ARRAY:
        return Quaternion._make(ARRAY, elementwise(formulas[ARRAY], *components, t_value))
    return Quaternion._make(kind, formulas[kind](*components, t_value))


#: The largest |t| that slerp and squad accept (float64, float32): 2t(1 − t) must stay finite.
_LARGEST_T, _LARGEST_T32 = 1e150, 1e18


def _norms_squared(*components):
    """The ``prepare`` of :func:`_interpolate`: |q|² of each quaternion (the last component is t), or None."""
    squares = []
    for n in range(0, len(components) - 1, 4):
        n2 = norm_squared_in_range(*components[n:n + 4])
        if n2 is None:
            return None
        squares += n2
    return tuple(squares)


def _normalising_first(formula, count):
    """``formula`` on ``count`` quaternions normalised on the way, from their checked |q|² (after t)."""
    unit = _normalized(ARRAY)

    def normalising(*args):
        components, t, squares = args[:4 * count], args[4 * count], args[4 * count + 1:]
        units = [c for n in range(count) for c in unit(*components[4 * n:4 * n + 4], squares[n])]
        return formula(*units, t)

    return normalising


def lerp(q1, q2, t):
    """Plain linear interpolation (1 − t) q₁ + t q₂ (eq. 89 applied to quaternions).

    The result leaves the unit sphere (its norm dips below 1 between the ends),
    which is why it is not a rotation without normalising; see :func:`nlerp`.
    """
    a, b = as_quaternion(q1, "q1"), as_quaternion(q2, "q2")
    t = _parameter(t)
    return like_input((1 - t) * a + t * b, q1, q2)


def _parameter(t, name="t"):
    """The interpolation parameter as a float, an array or a sympy expression; refused if missing or not a number."""
    return _parameter_and_kind(t, name)[1]


def _parameter_and_kind(t, name="t"):
    if t is None:
        raise TypeError(f"{name} is missing (None): give the interpolation parameter, a number or an array.")
    kind, (value,) = _kinds.arguments((t, name))
    return kind, value


def nlerp(q1, q2, t, shortest: bool = True):
    """Normalised linear interpolation: (1 − t) q₁ + t q₂, normalised.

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
    kind, (a, b), t = _units_of_one_kind((q1, q2), ("q1", "q2"), t)
    if shortest:
        dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
        one = dot * 0 + 1  # of the components' type (float32 stays float32)
        sign = one - kind.indicator(kind.decide(dot < 0, _UNDECIDED.format("nlerp"))) * one * 2
        b = tuple(sign * c for c in b)
    mixed = Quaternion._make(kind, tuple((1 - t) * p + t * q for p, q in zip(a, b)))
    try:
        result = mixed.normalized()
    except ValueError as error:
        raise ValueError(f"nlerp passes through the zero quaternion here (q₂ = −q₁ at t = ½): {error}") from None
    return like_input(result, q1, q2)


_UNDECIDED = (
    "{} needs the sign of q1·q2 to choose the short way; pass shortest=False to interpolate "
    "between q1 and q2 exactly as given"
)
_UNDECIDED_SLERP = _UNDECIDED.format("slerp")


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
    Eq. 98 is evaluated in the equivalent form q_t = cos(tΩ) q̂₁ + sin(tΩ) ê, where
    ê = (q̂₂ − cos Ω q̂₁)/sin Ω is the unit quaternion perpendicular to q̂₁ in the plane
    of q̂₁ and q̂₂ (substituting ê gives eq. 98 back; the book proves it with sympy).
    This form never divides by sin Ω, so it has no 0/0 for equal inputs and no
    cancellation for nearly opposite ones, where eq. 98 written out adds two huge,
    nearly opposite terms. For numbers, Ω = 2 atan2(|q̂₁ − q̂₂|, |q̂₁ + q̂₂|), which is accurate
    at every angle, and ê is built from q̂₂ ∓ q̂₁ (the smaller one), which is exact in
    floating point where the two nearly cancel. When the long way is asked for between
    exactly opposite quaternions (Ω = π), every great circle is a shortest path;
    the one through q̂₁ i is used, and likewise ê = q̂₁ i where q̂₁ = q̂₂ (any ê works there).
    See :func:`slerp_by_power` for the equivalent form q₁ (q₁⁻¹ q₂)ᵗ of eq. 96.

    Examples
    --------
    >>> from quatbook import from_axis_angle
    >>> round(slerp(Quaternion(1, 0, 0, 0), from_axis_angle([0, 0, 1], 2.0), 0.25).to_axis_angle()[1], 12)
    0.5
    """
    return like_input(_slerp(q1, q2, t, shortest, ("q1", "q2")), q1, q2)


def _slerp(q1, q2, t, shortest, names):
    """:func:`slerp` returning a Quaternion; ``names`` name q1 and q2 in error messages."""
    if shortest is not True and shortest is not False:
        raise TypeError(f"shortest must be True or False; got {shortest!r}.")
    if type(q1) is Quaternion and type(q2) is Quaternion and q1._kind is FLOAT and q2._kind is FLOAT \
            and type(t) in (float, int) and abs(t) <= _LARGEST_T:  # the fast path: two plain-float quaternions
        a, b = _unit_floats(q1, names[0]), _unit_floats(q2, names[1])
        return Quaternion._make(FLOAT, _SLERP[FLOAT, shortest](*a, *b, float(t)))
    return _interpolate(_SLERPS[shortest], (q1, q2), names, t)


def _slerp_formula(f, shortest):
    """The body of :func:`slerp` on unit components, for the kind ``f`` (see its Notes)."""
    sqrt, cos, sin, atan2, acos = f.sqrt, f.cos, f.sin, f.atan2, getattr(f, "acos", None)
    sign, indicator, is_zero, nonnegative = f.sign, f.indicator, f.is_zero, getattr(f, "nonnegative", None)
    exact = f is EXACT

    def formula(s1, x1, y1, z1, s2, x2, y2, z2, t):
        dot = s1 * s2 + x1 * x2 + y1 * y2 + z1 * z2
        if shortest:
            flip = sign(dot, _UNDECIDED_SLERP)  # −1 where q̂₁·q̂₂ < 0: use −q̂₂, the same rotation
            s2, x2, y2, z2, dot = flip * s2, flip * x2, flip * y2, flip * z2, flip * dot
        # ê ∝ d − (q̂₁·d) q̂₁ for d = q̂₂ (exactly), or for numbers the smaller of q̂₂ ∓ q̂₁, which floating
        # point computes exactly where the two nearly cancel (after the flip it is always q̂₂ − q̂₁).
        if exact:
            theta = acos(dot)  # eq. 99, as written
            d0, d1, d2, d3, a_dot_d = s2, x2, y2, z2, dot
        else:
            if shortest:
                d0, d1, d2, d3 = s2 - s1, x2 - x1, y2 - y1, z2 - z1
            else:
                toward = -sign(dot)
                d0, d1, d2, d3 = s2 + toward * s1, x2 + toward * x1, y2 + toward * y1, z2 + toward * z1
            a_dot_d = s1 * d0 + x1 * d1 + y1 * d2 + z1 * d3
            # Ω = 2 atan2(|q̂₁ − q̂₂|, |q̂₁ + q̂₂|), from |d| and |q̂₁ ± q̂₂|² = 4 − |d|² (the larger one, ≥ 2)
            dd = d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3
            near, far = sqrt(dd), sqrt(4 - dd)
            if shortest:
                theta = 2 * atan2(near, far)
            else:
                long_way = indicator(dot < 0)  # d = q̂₂ + q̂₁: then |q̂₁ − q̂₂| is the far one
                theta = 2 * atan2(near + long_way * (far - near), far + long_way * (near - far))
        e0, e1, e2, e3 = d0 - a_dot_d * s1, d1 - a_dot_d * x1, d2 - a_dot_d * y1, d3 - a_dot_d * z1  # ⟂ q̂₁
        if exact:
            length = sqrt(e0 * e0 + e1 * e1 + e2 * e2 + e3 * e3)
        else:  # |e|² = |d|² − (q̂₁·d)²: at most half of |d|² cancels, except where d ∥ q̂₁ and |e| = 0,
            length = sqrt(nonnegative(dd - a_dot_d * a_dot_d))  # where rounding may leave a tiny negative
        degenerate = indicator(is_zero(length))  # q̂₂ = ±q̂₁
        c, s = cos(t * theta), sin(t * theta)
        w = s / (length + degenerate)  # sin tΩ / |e|, so that sin tΩ ê = w e (and 0, not 0/0, at q̂₂ = q̂₁)
        if shortest:  # here Ω ≤ 90°, so e = 0 only at Ω = 0, where sin tΩ = 0: ê is never needed
            return c * s1 + w * e0, c * x1 + w * e1, c * y1 + w * e2, c * z1 + w * e3
        sd = s * degenerate  # the long way at Ω = 180°: ê = q̂₁ i = [−x₁, s₁, z₁, −y₁] ⟂ q̂₁
        return (c * s1 + w * e0 - sd * x1, c * x1 + w * e1 + sd * s1,
                c * y1 + w * e2 + sd * z1, c * z1 + w * e3 - sd * y1)

    return formula


#: The slerp formula for each kind, with and without the short-way flip.
_SLERP = {(kind, shortest): _slerp_formula(kind, shortest) for kind in (FLOAT, ARRAY, EXACT) for shortest in (True, False)}


#: The slerp formulas by kind, with (True) and without (False) the short-way flip.
_SLERPS = {shortest: {kind: _SLERP[kind, shortest] for kind in (FLOAT, ARRAY, EXACT)} for shortest in (True, False)}


def _squad_formula(f):
    """Eq. 103 on unit components (q₁, q₂, s₁, s₂, t), three slerps without the flip, in one pass."""
    slerp_ = _SLERP[f, False]

    def formula(*args):
        q1, q2, s1, s2, t = args[0:4], args[4:8], args[8:12], args[12:16], args[16]
        along_keys = slerp_(*q1, *q2, t)
        along_controls = slerp_(*s1, *s2, t)
        return slerp_(*along_keys, *along_controls, 2 * t * (1 - t))

    return formula


_SQUAD = {kind: _squad_formula(kind) for kind in (FLOAT, ARRAY, EXACT)}


def _unit_floats(q: Quaternion, what: str) -> tuple:
    """The components of q / |q| for a plain-float q (the fast path of :func:`_unit`)."""
    s, x, y, z = q._c
    n2 = s * s + x * x + y * y + z * z
    if not _kinds.in_safe_range(n2):
        return unit_named(q, what)._c
    r = 1 / math.sqrt(n2)
    return s * r, x * r, y * r, z * r


def slerp_by_power(q1, q2, t):
    """SLERP as the fractional difference q₁ (q₁⁻¹ q₂)ᵗ (eq. 90 and eq. 96).

    The power is qᵗ = exp(t log q) (eq. 91). This takes whichever way round
    q₁⁻¹q₂ points, with no sign flip, and is equal to :func:`slerp` with
    ``shortest=False``. It also works on sympy quaternions.
    """
    a = unit_named(as_quaternion(q1, "q1"), "q1")  # orientations: unit first, as in slerp
    b = unit_named(as_quaternion(q2, "q2"), "q2")
    return like_input(a * (a.inverse() * b) ** _parameter(t), q1, q2)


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
        If the keys are not a sequence of shape (n, 4).
    TypeError
        If exact keys leave the sign of a dot product open.
    """
    q = as_quaternion(keys, "the keys")
    if len(q.shape) != 1:
        raise ValueError(f"keys must be a sequence of quaternions with shape (n, 4); got batch shape {q.shape}.")
    if len(q) == 0:
        return like_input(q, keys)
    rows = list(q.as_array())
    directions = q.as_array() if q.is_symbolic else unit_named(q, "the keys").as_array()  # tiny keys: no underflow
    flipped = False
    for n in range(1, len(rows)):
        negative = q._kind.decide(np.dot(directions[n - 1], directions[n]) < 0, "make_continuous needs the sign of q_i · q_(i+1)")
        flipped = flipped != bool(negative)  # q_n is compared with q_(n−1) as it was flipped
        if flipped:
            rows[n] = -rows[n]
    return like_input(Quaternion.from_array(np.array(rows)), keys)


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
    q = as_quaternion(keys, "the keys")
    if len(q.shape) != 1:
        raise ValueError(f"keys must be a sequence of quaternions with shape (n, 4); got batch shape {q.shape}.")
    _direction(q, "a key is the zero quaternion, which is no orientation")
    if len(q) <= 2:
        return like_input(q, keys)
    previous, current, following = q[:-2], q[1:-1], q[2:]
    inverse = current.inverse()
    minus_quarter = sympy.Rational(-1, 4) if q.is_symbolic else -0.25
    tangent = ((following * inverse).log() + (previous * inverse).log()) * minus_quarter
    controls = q.as_array()
    controls[1:-1] = (tangent.exp() * current).as_array()
    return like_input(Quaternion.from_array(controls), keys)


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
    result = _interpolate(_SQUAD, (q1, q2, s1, s2), ("q1", "q2", "s1", "s2"), t)
    return like_input(result, q1, q2, s1, s2)


def _segments(keys, u):
    """Split a global parameter u ∈ [0, n − 1] into a segment index i and a local t ∈ [0, 1]."""
    q = make_continuous(as_quaternion(keys, "the keys"))
    if q.is_symbolic:
        raise TypeError("a path through keys needs numbers: the segment index floor(u) is not defined for symbols.")
    n = q.shape[0]
    if n < 2:
        raise ValueError("a path needs at least two keys.")
    if u is None:
        raise TypeError("u is missing (None): give the path parameter, a number or an array.")
    kind, (u,) = _kinds.arguments((u, "the path parameter u"))
    if kind is EXACT:
        raise TypeError("a path through keys needs a numeric u: the segment index floor(u) is not defined for symbols.")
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
    s = as_quaternion(squad_control_points(q))
    result = squad(q[i], q[i + 1], s[i], s[i + 1], t)
    return like_input(result, keys)


def slerp_path(keys, u):
    """Piecewise slerp (eq. 98) through n keys at the global parameter u ∈ [0, n − 1].

    Continuous, but its angular velocity jumps at every key: the kink that SQUAD removes.
    """
    q, i, t = _segments(keys, u)
    return like_input(slerp(q[i], q[i + 1], t), keys)


def angular_speed(orientations, dt):
    """The angular speed |ω| along a sampled path of unit quaternions, by finite differences of eq. 90.

    Between neighbours q_n and q_{n+1} the rotation q_n⁻¹ q_{n+1} turns by
    2 atan2(|v|, |s|); dividing by dt gives the speed. Returns an array one shorter than the path.

    Raises
    ------
    ValueError
        If dt is not a positive number.
    TypeError
        For exact input (finite differences are a numeric tool).
    """
    q = as_quaternion(orientations, "the orientations")
    if q.is_symbolic:
        raise TypeError("angular_speed needs numbers: it takes finite differences of a sampled path.")
    kind, (dt,) = _kinds.arguments((dt, "dt"))
    if kind is EXACT:
        raise TypeError("angular_speed needs a numeric dt: it takes finite differences of a sampled path.")
    if np.any(np.asarray(dt) <= 0):
        raise ValueError("dt must be a positive number (the time between samples).")
    q = unit_named(q, "the orientations")  # unit first: the product of tiny or huge neighbours stays representable
    step = q[:-1].conjugate() * q[1:]
    vlen = np.hypot(np.hypot(step.x, step.y), step.z)
    with np.errstate(over="ignore"):
        speed = 2 * np.arctan2(vlen, np.abs(step.s)) / dt
    if not np.all(np.isfinite(speed)):
        raise OverflowError("angular_speed overflows: dt is too small for the angles between the samples.")
    return speed
