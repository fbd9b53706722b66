"""Rotations: axis-angle, the sandwich q p q⁻¹, matrices, comparing and sampling rotations (article §6 and §8).

Rotations are active: a vector p turns into p′ = q p q⁻¹, with the rotation
quaternion q = [cos θ/2, sin θ/2 v̂] of eq. 88. Angles are in radians.
Euler angles live in :mod:`quatbook.euler`. Each function is one call of the
boundary (:func:`quatbook.boundary.guard`) on a formula of :mod:`quatbook.formulas`.
"""

from __future__ import annotations

import math

import numpy as np

from . import formulas, kinds
from .boundary import SCALAR, direction, guard, nearest_rotation, scalar, unchanged, vector
from .quaternion import (ZERO_ROTATION, FROM_AXIS_ANGLE, FROM_MATRIX, ROTATE, TO_AXIS_ANGLE, TO_MATRIX, Quaternion, are_close,
                         as_quaternion)

__all__ = ["from_axis_angle", "to_axis_angle", "rotate", "rotate_by_sandwich", "to_matrix", "from_matrix",
           "rotation_between", "rotation_angle", "rotation_distance", "isclose", "allclose", "random_rotations",
           "mean_rotation"]


def _orientation(name):
    return direction(name, f"{name} is the zero quaternion, which is no orientation")


# The formulas behind the functions (rotate, to_matrix, to_axis_angle, from_axis_angle and from_matrix share theirs
# with the methods of Quaternion, in quatbook.quaternion).
_SHORTEST_ARC = guard(formulas.shortest_arc,
                      vector("the first direction", "the first direction has length zero, so it has no direction",
                             scaling=unchanged),
                      vector("the second direction", "the second direction has length zero, so it has no direction",
                             scaling=unchanged),
                      returns=Quaternion, what="the rotation between the directions")
_ROTATION_ANGLE = guard(formulas.rotation_angle, _orientation("q1"), _orientation("q2"), returns=SCALAR,
                        what="the rotation angle")
_CHORDAL_DISTANCE = guard(formulas.chordal_distance, _orientation("q1"), _orientation("q2"), returns=SCALAR,
                          what="the rotation distance")
_UNIFORM_ROTATION = guard(formulas.uniform_rotation, scalar("u₁"), scalar("u₂"), scalar("u₃"), returns=Quaternion,
                          what="the random rotation")
_UNITS = guard(formulas.normalized, direction("the rotation quaternion", ZERO_ROTATION), returns=Quaternion, what="q / |q|")
_ORIENTATIONS = guard(formulas.normalized, direction("the rotations", "the rotations hold the zero quaternion, which is "
                                                     "no orientation"), returns=Quaternion, what="the rotations")


# ------------------------------------------------------------------ axis and angle
def from_axis_angle(axis, angle) -> Quaternion:
    """The rotation quaternion q = [cos θ/2, sin θ/2 v̂] (eq. 88).

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        The axis of rotation v. It need not have unit length: it is normalised to v̂ here
        (any finite length works, 1e-300 and 1e300 too).
    angle : float, array_like or sympy expression
        The angle θ in radians, counter-clockwise when looking down the axis
        towards the origin (the right-hand rule).

    Returns
    -------
    Quaternion
        A unit quaternion; ``q.rotate(p)`` turns p by θ about v̂.

    Raises
    ------
    ValueError
        If the axis does not have 3 components or has length zero, or a value is NaN or infinite.
    TypeError
        If a value is not a real number or sympy expression.

    Notes
    -----
    The article first tries q = [cos α, sin α v̂] (eq. 71) and finds that the
    sandwich q p q⁻¹ turns p by 2α (eq. 86–87); so α = θ/2 turns it by θ.

    Examples
    --------
    >>> from_axis_angle([0, 0, 2], math.pi / 2)
    Quaternion(0.7071067811865476, 0, 0, 0.7071067811865475)
    """
    return FROM_AXIS_ANGLE(axis, angle)


def to_axis_angle(q):
    """The unit axis v̂ and the angle θ ∈ [0, 2π] with q/|q| = [cos θ/2, sin θ/2 v̂] (eq. 88 read backwards).

    Returns
    -------
    axis : ndarray, shape (..., 3)
        The unit axis (an object array for exact input); ``[1, 0, 0]`` where the
        rotation is the identity (any axis would do).
    angle : float, ndarray of shape (...) or sympy expression
        θ = 2 atan2(|v|, s). Since q and −q rotate alike, θ and 2π − θ about −v̂ describe the same turn.

    Raises
    ------
    ValueError
        If q is zero.
    TypeError
        If q is exact and its symbols leave open whether it is the identity.
    """
    return TO_AXIS_ANGLE(q)


# ------------------------------------------------------------------ the sandwich
def rotate(q, v):
    """Rotate vectors: the vector part of q [0, v] q⁻¹ (eq. 86–88).

    Parameters
    ----------
    q : Quaternion or array_like (..., 4)
        Any non-zero quaternion; only its direction matters, since (λq) p (λq)⁻¹ = q p q⁻¹.
    v : array_like, shape (..., 3)
        The vectors to rotate. Broadcasts against q's batch shape.

    Returns
    -------
    ndarray, shape (..., 3)
        The rotated vectors (an object array for exact input).

    Raises
    ------
    ValueError
        If v does not have 3 components, q is zero, or a value is NaN or infinite.

    Notes
    -----
    The formula, :func:`quatbook.formulas.rotated`, multiplies q [0, v] q* out by eq. 38, which
    saves the two full products of the sandwich; :func:`rotate_by_sandwich` computes the products
    literally and the tests check that both agree.

    Examples
    --------
    >>> rotate(from_axis_angle([0, 0, 1], math.pi / 2), [1, 0, 0]).round(12)
    array([0., 1., 0.])
    """
    return ROTATE(q, v)


def rotate_by_sandwich(q, v):
    """Rotate vectors by literally computing q [0, v] q⁻¹ with two Hamilton products (eq. 86).

    Slower than :func:`rotate`, but it is the article's formula as written.
    Returns the vector part of the result, shape ``(..., 3)``.

    Raises
    ------
    ValueError
        If q is zero or v has the wrong shape; NaN and infinity are refused where the quaternions are built.
    """
    q = _UNITS(as_quaternion(q, "the rotation quaternion"))  # q/|q| rotates alike, and keeps the products representable
    return (q * Quaternion.pure(v) * q.inverse()).vector


# ------------------------------------------------------------------ matrices
def to_matrix(q):
    """The 3×3 rotation matrix R with R v = q [0, v] q⁻¹ (the matrix form of eq. 86–88).

    See :func:`quatbook.formulas.rotation_matrix` for the entries. A non-unit q gives the same rotation.

    Returns
    -------
    ndarray, shape (..., 3, 3); a sympy.Matrix for a single exact q (an object array for an exact batch)

    Raises
    ------
    ValueError
        If q is zero.
    """
    return TO_MATRIX(q)


def from_matrix(matrix, atol=None) -> Quaternion:
    """The unit quaternion (with s ≥ 0) of the rotation nearest to a 3×3 matrix: the inverse of :func:`to_matrix` (§8).

    Shepperd's method (:func:`quatbook.formulas.matrix_quaternion`) reads the quaternion off the
    matrix. A matrix that is only nearly orthogonal (drift, rounded entries) is first replaced by
    the rotation nearest to it in the Frobenius norm (its polar factor U Vᵀ).

    Parameters
    ----------
    matrix : array_like, shape (..., 3, 3)
        Rotation matrices (orthonormal, determinant +1), to within ``atol``.
    atol : float, optional
        How far R Rᵀ may be from the identity, and det R from 1. By default the square root of the
        epsilon of the matrix's float type (:func:`quatbook.kinds.half_the_digits`: 1.5e-8 for float64).

    Raises
    ------
    ValueError
        If the shape is not (..., 3, 3), an entry is NaN or infinite, or a matrix
        is not within ``atol`` of a rotation (the first such index is named).
    TypeError
        For exact (sympy) matrices: choosing the branch and the nearest rotation needs numbers.
    """
    return FROM_MATRIX(nearest_rotation(matrix, "the rotation matrix", atol))


# ------------------------------------------------------------------ two directions
def rotation_between(a, b) -> Quaternion:
    """The shortest-arc unit quaternion that turns direction a onto direction b (eq. 88).

    See :func:`quatbook.formulas.shortest_arc`: every piece is computed without cancellation, so the
    result is accurate right up to opposite directions. For exactly opposite directions any
    perpendicular axis works; one is chosen.

    Raises
    ------
    ValueError
        If a or b has zero length, the wrong shape, or non-finite entries.
    TypeError
        If exact input leaves open whether the directions are opposite.
    """
    return _SHORTEST_ARC(a, b)


# ------------------------------------------------------------------ comparing rotations
def rotation_angle(q1, q2):
    """The angle of the rotation that takes orientation q₁ to orientation q₂: their distance in rotation space.

    It equals the angle of q₂ q₁⁻¹ (eq. 88 read backwards): twice the angle Ω of eq. 68–69
    on the 4-sphere, after choosing the nearer of q₂ and −q₂ (:func:`quatbook.formulas.rotation_angle`).

    Raises
    ------
    ValueError
        If either quaternion is zero.

    Examples
    --------
    >>> q = from_axis_angle([0, 0, 1], 0.5)
    >>> round(rotation_angle(q, -from_axis_angle([0, 0, 1], 0.8)), 12)
    0.3
    """
    return _ROTATION_ANGLE(q1, q2)


def rotation_distance(q1, q2):
    """The chordal distance between two rotations: min(|q̂₁ − q̂₂|, |q̂₁ + q̂₂|) for the unit quaternions.

    It is 0 for the same rotation (q̂₂ = ±q̂₁) and at most √2; it grows like half of
    :func:`rotation_angle` for nearby rotations (2 sin(ω/4) exactly).
    """
    return _CHORDAL_DISTANCE(q1, q2)


def isclose(q1, q2, atol=None, rotation: bool = False):
    """True where |q₁ − q₂| ≤ atol (as 4-vectors); with ``rotation=True``, also where |q₁ + q₂| ≤ atol.

    ``rotation=True`` treats q and −q as equal, as rotations they are. ``atol`` defaults to the square
    root of the epsilon of the quaternions' float type (:func:`quatbook.kinds.half_the_digits`: 1.5e-8
    for float64, 3.5e-4 for float32). For exact input, closeness is equality: the difference must
    simplify to zero.
    """
    return are_close(q1, q2, atol, rotation)


def allclose(q1, q2, atol=None, rotation: bool = False) -> bool:
    """True when :func:`isclose` holds for every quaternion of the two batches."""
    return bool(np.all(isclose(q1, q2, atol=atol, rotation=rotation)))


# ------------------------------------------------------------------ many rotations
def random_rotations(size=None, seed=None) -> Quaternion:
    """Uniformly distributed random rotations, by Shoemake's method (:func:`quatbook.formulas.uniform_rotation`).

    Parameters
    ----------
    size : int or tuple of ints, optional
        The batch shape; ``None`` for a single quaternion.
    seed : int or numpy.random.Generator, optional
        Same seed, same rotations.
    """
    rng = np.random.default_rng(_seed(seed))
    shape = () if size is None else _batch_shape(size)
    u1, u2, u3 = (u[()] if size is None else u for u in rng.random((3,) + shape))
    if size is None:
        u1, u2, u3 = float(u1), float(u2), float(u3)
    return _UNIFORM_ROTATION(u1, u2, u3)


def _batch_shape(size) -> tuple:
    """``size`` (an int or a tuple of ints ≥ 0) as a shape; a TypeError or ValueError naming it otherwise."""
    return tuple(kinds.whole_number(n, "size") for n in (size if isinstance(size, tuple) else (size,)))


def _seed(seed):
    """``seed`` for numpy's default_rng: None, a Generator, or an int ≥ 0 (checked by name)."""
    if seed is None or isinstance(seed, np.random.Generator):
        return seed
    return kinds.whole_number(seed, "seed")


def mean_rotation(q, weights=None) -> Quaternion:
    """The average of several rotations, by Markley's method (Markley et al. 2007).

    With M = Σ wᵢ q̂ᵢ q̂ᵢᵀ (4×4, unchanged when any q̂ᵢ is replaced by −q̂ᵢ), the mean is the unit
    eigenvector of M's largest eigenvalue. It maximises Σ wᵢ (q·q̂ᵢ)², which is the same as
    minimising Σ wᵢ ‖R(q) − R(q̂ᵢ)‖²_F, the weighted squared distances between the rotation matrices
    (‖R(p) − R(q)‖²_F = 8 (1 − (p·q)²)). It is not the minimiser of the squared rotation angles: for
    turns about z by 0°, 0° and 180° it is 0°, where the angles' minimiser is 60°.

    Parameters
    ----------
    q : Quaternion or array_like, shape (n, 4)
        The rotations (non-zero; they are normalised).
    weights : array_like, shape (n,), optional
        Non-negative weights, not all zero; equal weights by default.

    Returns
    -------
    Quaternion or ndarray of shape (4,)
        A single unit quaternion, with s ≥ 0 (an array if the rotations were given as a plain array).

    Raises
    ------
    ValueError
        If there are no rotations, the weights are not one per rotation, a weight is negative, or all are zero.
    TypeError
        For exact input: an eigenvector of a symbolic matrix is not what this needs.
    """
    quaternions = as_quaternion(q, "the rotations")
    quaternions.kind.refuse("mean_rotation needs numbers: it takes an eigenvector, which is not exact for symbols.")
    dtype = quaternions.dtype
    units = [np.asarray(c, dtype=np.float64).reshape(-1) for c in _ORIENTATIONS(quaternions).components]
    if units[0].size == 0:
        raise ValueError("mean_rotation needs at least one rotation.")
    w = _weights(weights, units[0].size)
    weighted = [c * w for c in units]
    m = np.array([[np.dot(a, b) for b in units] for a in weighted])  # Σ wₖ qₖ qₖᵀ, the 4×4 matrix of Markley's method
    _, vectors = np.linalg.eigh(m)
    mean = vectors[:, -1]
    if mean[0] < 0:
        mean = -mean
    result = Quaternion.from_array(mean.astype(dtype))
    return result if isinstance(q, Quaternion) else result.as_array()


def _weights(weights, n):
    """The weights of :func:`mean_rotation` as a float64 array (n,), scaled to a largest of 1, checked by name."""
    if weights is None:
        return np.ones(n)
    kind, (w,) = kinds.arguments((weights, "the weights"), dtype=np.float64)
    kind.refuse("mean_rotation needs numeric weights: it takes an eigenvector, which is not exact for symbols.")
    w = np.asarray(w, dtype=np.float64)
    if w.ndim == 0:
        w = np.full(n, float(w))
    if w.shape != (n,):
        raise ValueError(f"the weights must be one per rotation, shape ({n},): {n} rotations, got shape {w.shape}.")
    if np.any(w < 0):
        raise ValueError(f"the weights must be non-negative: the weight at index {int(np.argmax(w < 0))} is {w[w < 0][0]}.")
    if not np.any(w > 0):
        raise ValueError("the weights must not all be zero.")
    return w / w.max()  # only their ratios matter; this keeps Σ w q qᵀ from overflowing
