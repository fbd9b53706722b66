"""The unit quaternions as a sphere in four dimensions, S³, seen in three (beyond the article).

A unit quaternion [s, x, y, z] is a point of ℝ⁴ at distance 1 from the origin: the 3-sphere
S³ (§5.12 calls |q| = 1 a unit quaternion; the article stops there). No one can draw ℝ⁴, but
stereographic projection flattens S³ into the 3D space of pure quaternions, as a map flattens
the globe, and keeps circles circles:

* :func:`stereographic_projection` sends q to the point where the line from −1 through q meets
  the space s = 0 of pure quaternions: p = v / (1 + s). The identity 1 goes to the origin, the
  equator s = 0 stays where it is (the unit sphere of ℝ³), and −1 goes to infinity.
* :func:`inverse_stereographic_projection` lifts a point p of ℝ³ back to S³:
  q = [(1 − |p|²) / (1 + |p|²), 2p / (1 + |p|²)].
* :func:`rotations_taking` gives the circle of unit quaternions that all turn one direction onto
  another (a fibre of the Hopf map q ↦ q â q*).

The rotation by θ about v̂, q = [cos θ/2, sin θ/2 v̂] (eq. 88), projects to tan(θ/4) v̂: as θ goes
from 0 to 360° the point runs out along the axis from the origin to infinity (q = −1), and comes
back from the other side only as θ goes on to 720°: the double cover of §6, drawn.
"""

from __future__ import annotations

import numpy as np

from . import _kinds
from ._kinds import ARRAY, EXACT, FLOAT
from .quaternion import (
    Quaternion,
    _check_result,
    _direction,
    _stack,
    as_quaternion,
    elementwise,
    require_nonzero,
    unit_vector,
)
from .rotation import from_axis_angle, rotation_between


def stereographic_projection(q):
    """Project the unit quaternion q̂ = q/|q| from −1 onto the 3D space of pure quaternions.

    For q̂ = [s, v] the line from the pole −1 through q̂ meets the space s = 0 at

        p = v / (1 + s),

    the 3D picture of S³ that Hanson (2006) and Eater and Sanderson use. It is a one-to-one map of
    S³ without −1 onto all of ℝ³ (its inverse is :func:`inverse_stereographic_projection`): 1 goes to
    the origin, the pure unit quaternions (s = 0) stay on the unit sphere, the half s < 0 goes outside
    it and −1 to infinity. A non-unit q is normalised first, so q and 2q project to the same point.

    Parameters
    ----------
    q : Quaternion or array_like, shape (..., 4)
        Non-zero, and not a negative real number (the pole, which has no image).

    Returns
    -------
    ndarray, shape (..., 3)
        The point p (an object array of sympy expressions for exact input).

    Raises
    ------
    ValueError
        If q is zero, or a negative real number [s, 0, 0, 0] with s < 0 (the first index of a batch).
    OverflowError
        If q is so near the pole that p is beyond the largest float.

    Notes
    -----
    Where s < 0, 1 + s loses digits to cancellation; since |v|² = (1 − s)(1 + s) on the sphere, the
    same point is p = v̂ (1 − s) / |v|, which does not. Numbers take that form there; exact input
    keeps v / (|q| + s).

    Examples
    --------
    >>> stereographic_projection([1, 0, 0, 0])
    array([0., 0., 0.])
    >>> stereographic_projection([0, 0, 0, 1])  # k, on the equator: it stays where it is
    array([0., 0., 1.])
    >>> from math import pi
    >>> stereographic_projection(from_axis_angle([0, 0, 1], pi))  # 180° about z: tan 45° ẑ
    array([0., 0., 1.])
    """
    q = as_quaternion(q, "q")
    (s, x, y, z), n2 = _direction(q, "q is the zero quaternion, which is no point of the sphere")
    f = q._kind
    pole = "q is a negative real number, the pole −1 after normalising, which the projection sends to infinity"
    if f is EXACT:
        denominator = EXACT.sqrt(n2) + s  # |q| + s: zero just for the negative reals
        require_nonzero(EXACT, denominator, pole)
        return _stack(EXACT, (x / denominator, y / denominator, z / denominator))
    ux, uy, uz, v_length = unit_vector(f, x, y, z)  # |v| by hypot: a tiny v does not underflow to 0
    require_nonzero(f, f.where(s < 0, v_length, 1.0), pole)
    point = elementwise(_projection_formula(f), s, ux, uy, uz, v_length, f.sqrt(n2))
    _check_result(f, point, "the projected point")
    return _stack(f, point)


def _projection_formula(f):
    def formula(s, ux, uy, uz, v_length, norm):
        """p = v̂ |v| / (|q| + s) where s ≥ 0, and v̂ (|q| − s) / |v|, the same without cancellation, where s < 0."""
        negative = s < 0
        with np.errstate(over="ignore"):  # a point beyond the largest float is reported by the caller
            distance = f.where(negative, (norm - s) / f.where(negative, v_length, 1.0), v_length / (norm + f.where(negative, 0.0, s)))
        return ux * distance, uy * distance, uz * distance

    return formula


def inverse_stereographic_projection(p) -> Quaternion:
    """Lift a point p of the 3D space of pure quaternions to the unit quaternion that projects to it.

    The line from −1 through [0, p] meets S³ again at

        q = [(1 − |p|²) / (1 + |p|²), 2p / (1 + |p|²)],

    a unit quaternion for every p, never −1, and the inverse of :func:`stereographic_projection`.

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Any finite point (numbers or sympy expressions).

    Returns
    -------
    Quaternion
        A unit quaternion.

    Notes
    -----
    For numbers beyond |p| = 1 the formula is used in the form it takes for 1/|p| (the projection
    turns p into p/|p|² when s changes sign), so that |p|² never overflows: a point at 1e300 lifts to
    [−1, 2e-300 p̂] with every digit right. Exact input uses the formula as written, with |p|² = p·p.

    Examples
    --------
    >>> inverse_stereographic_projection([0, 0, 1])
    Quaternion(0, 0, 0, 1)
    >>> inverse_stereographic_projection([0, 0, 0])
    Quaternion(1, 0, 0, 0)
    >>> inverse_stereographic_projection([1e300, 0, 0])  # far out: next to −1
    Quaternion(-1, 2e-300, 0, 0)
    """
    kind, (x, y, z) = _kinds.arguments(*_kinds.named_components(p, 3, "the point p"))
    if kind is EXACT:
        r2 = x * x + y * y + z * z
        return Quaternion._make(EXACT, ((1 - r2) / (1 + r2), 2 * x / (1 + r2), 2 * y / (1 + r2), 2 * z / (1 + r2)))
    ux, uy, uz, r = unit_vector(kind, x, y, z)
    outside = r > 1
    w = kind.where(outside, 1 / kind.where(outside, r, 1.0), r)  # min(r, 1/r): the same formula serves both
    w2 = w * w
    s = kind.where(outside, -1.0, 1.0) * (1 - w2) / (1 + w2)
    v = 2 * w / (1 + w2)  # |v| = 2r / (1 + r²), which is unchanged when r becomes 1/r
    components = (s, ux * v, uy * v, uz * v)
    if kind is FLOAT:
        components = tuple(float(c) for c in components)
    elif kind is ARRAY:
        components = tuple(np.asarray(c, dtype=x.dtype) for c in components)
    return Quaternion._make(kind, components)


def rotations_taking(a, b, twist) -> Quaternion:
    """The unit quaternions that turn direction a onto direction b: one great circle of S³.

    With q₀ = :func:`~quatbook.rotation.rotation_between` (a, b), every rotation that takes â to
    b̂ is a turn about â itself, which leaves â where it is, followed by q₀:

        q(τ) = q₀ [cos τ/2, sin τ/2 â] = cos τ/2 · q₀ + sin τ/2 · q₀ â,   τ ∈ [0, 4π).

    q₀ and q₀ â are unit quaternions at right angles in ℝ⁴, so q(τ) runs once round a great circle
    (a fibre of the Hopf map q ↦ q â q*) as τ runs through 4π; τ and τ + 2π give q and −q, the
    same rotation, so the rotations themselves go round once in 2π.

    Parameters
    ----------
    a, b : array_like, shape (..., 3)
        Non-zero directions (their lengths do not matter).
    twist : float, array_like or sympy expression
        τ, the angle of the turn about â made first, in radians.

    Returns
    -------
    Quaternion
        Unit quaternions q with q [0, â] q* = [0, b̂] (eq. 88's sandwich), broadcast over a, b and τ.

    Raises
    ------
    ValueError
        If a or b has zero length, the wrong shape, or non-finite entries, or τ is not finite.

    Examples
    --------
    >>> q = rotations_taking([1, 0, 0], [0, 1, 0], 1.0)
    >>> np.round(q.rotate([1, 0, 0]), 12) + 0.0
    array([0., 1., 0.])
    """
    first = rotation_between(a, b)  # checks a and b, naming them
    _, (twist,) = _kinds.arguments((twist, "the twist τ"))
    return first * from_axis_angle(a, twist)
