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

import numpy as np  # noqa: F401 (the examples use it)

from . import formulas, kinds
from .boundary import VECTOR, direction, guard, vector
from .quaternion import Quaternion
from .rotation import from_axis_angle, rotation_between

__all__ = ["stereographic_projection", "inverse_stereographic_projection", "rotations_taking"]

_POLE = "q is a negative real number, the pole −1 after normalising, which the projection sends to infinity"
_PROJECTION = guard(formulas.stereographic_projection,
                    direction("q", "q is the zero quaternion, which is no point of the sphere",
                              refuse=(formulas.at_the_pole, _POLE)),
                    returns=VECTOR, what="the projected point")
_LIFT = guard(formulas.inverse_stereographic_projection, vector("the point p"), returns=Quaternion, what="the lifted point")


def stereographic_projection(q):
    """Project the unit quaternion q̂ = q/|q| from −1 onto the 3D space of pure quaternions.

    For q̂ = [s, v] the line from the pole −1 through q̂ meets the space s = 0 at

        p = v / (1 + s),

    the 3D picture of S³ that Hanson (2006) and Eater and Sanderson use. It is a one-to-one map of
    S³ without −1 onto all of ℝ³ (its inverse is :func:`inverse_stereographic_projection`): 1 goes to
    the origin, the pure unit quaternions (s = 0) stay on the unit sphere, the half s < 0 goes outside
    it and −1 to infinity. A non-unit q is normalised first, so q and 2q project to the same point.
    The formula is :func:`quatbook.formulas.stereographic_projection`.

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
    return _PROJECTION(q)


def inverse_stereographic_projection(p) -> Quaternion:
    """Lift a point p of the 3D space of pure quaternions to the unit quaternion that projects to it.

    The line from −1 through [0, p] meets S³ again at

        q = [(1 − |p|²) / (1 + |p|²), 2p / (1 + |p|²)],

    a unit quaternion for every p, never −1, and the inverse of :func:`stereographic_projection`
    (:func:`quatbook.formulas.inverse_stereographic_projection`, which never overflows).

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Any finite point (numbers or sympy expressions).

    Returns
    -------
    Quaternion
        A unit quaternion.

    Examples
    --------
    >>> inverse_stereographic_projection([0, 0, 1])
    Quaternion(0, 0, 0, 1)
    >>> inverse_stereographic_projection([0, 0, 0])
    Quaternion(1, 0, 0, 0)
    >>> inverse_stereographic_projection([1e300, 0, 0])  # far out: next to −1
    Quaternion(-1, 2e-300, 0, 0)
    """
    return _LIFT(p)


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
    _, (twist,) = kinds.arguments((twist, "the twist τ"))  # checked under its own name
    return first * from_axis_angle(a, twist)
