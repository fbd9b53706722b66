"""Rotations: axis-angle, the sandwich q p q⁻¹, matrices, comparing and sampling rotations (article §6 and §8).

Rotations are active: a vector p turns into p′ = q p q⁻¹, with the rotation
quaternion q = [cos θ/2, sin θ/2 v̂] of eq. 88. Angles are in radians.
Euler angles live in :mod:`quatbook.euler`.
"""

from __future__ import annotations

import math

import numpy as np
import sympy

from . import _kinds
from ._kinds import ARRAY, EXACT, FLOAT, HUGE, TINY
from .quaternion import (
    Quaternion,
    UnsafeBlock,
    _check_result,
    _direction,
    _kind_of_pair,
    _stack,
    _to_exact,
    as_float64_if_float,
    as_quaternion,
    elementwise,
    like_input,
    norm_squared_in_range,
    require_nonzero,
    simplifies_to_zero,
    sphere_angle,
    unit_named,
    unit_vector,
)

_ZERO_ROTATION = "the zero quaternion is not a rotation: give a non-zero quaternion"


# ------------------------------------------------------------------ axis and angle
def from_axis_angle(axis, angle) -> Quaternion:
    """The rotation quaternion q = [cos θ/2, sin θ/2 v̂] (eq. 88).

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        The axis of rotation v. It need not have unit length: it is normalised to v̂ here
        (with a scaled length, so 1e-200 and 1e200 are fine).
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
    plain = _kinds.plain_floats(axis, 3)
    if plain is not None and (type(angle) is float or (type(angle) is int and abs(angle) < 2**1000)):  # the fast path
        length = math.hypot(*plain)
        if not 1e-290 < length < math.inf or not math.isfinite(angle):  # zero, tiny, non-finite: the general path
            return _from_axis_angle(axis, angle)
        half = angle / 2
        sin_half = math.sin(half)  # times v/|v|, divided first: a subnormal |v| must not overflow sin/|v|
        return Quaternion._make(FLOAT, (math.cos(half), plain[0] / length * sin_half,
                                        plain[1] / length * sin_half, plain[2] / length * sin_half))
    return _from_axis_angle(axis, angle)


def _from_axis_angle(axis, angle) -> Quaternion:
    """:func:`from_axis_angle` for any kind of input (the general path)."""
    kind, (ax, ay, az, angle) = _kinds.arguments(*_kinds.named_components(axis, 3, "the rotation axis"), (angle, "the angle"))
    ux, uy, uz, length = unit_vector(kind, ax, ay, az)
    require_nonzero(kind, length, "the rotation axis has length zero, so it has no direction: give a non-zero axis")
    return Quaternion._make(kind, elementwise(_axis_angle_formula(kind), ux, uy, uz, angle))


def _axis_angle_formula(f):
    def formula(ux, uy, uz, angle):
        """The components of [cos θ/2, sin θ/2 v̂] (eq. 88), for the unit axis v̂."""
        half = angle / 2
        sin_half = f.sin(half)
        return f.cos(half), ux * sin_half, uy * sin_half, uz * sin_half

    return formula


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
    q = as_quaternion(q, "the rotation quaternion")
    (s, x, y, z), _ = _direction(q, _ZERO_ROTATION)
    f = q._kind
    ux, uy, uz, vlen = unit_vector(f, x, y, z)
    angle = 2 * f.atan2(vlen, s)
    turning = f.decide(vlen > 0, "to_axis_angle needs to know whether q is the identity")
    one, zero = (sympy.Integer(1), sympy.Integer(0)) if f is EXACT else (s * 0 + 1, s * 0)  # of q's own type
    axis = (f.where(turning, ux, one), f.where(turning, uy, zero), f.where(turning, uz, zero))
    if f is FLOAT:
        axis = tuple(float(a) for a in axis)
    return _stack(f, axis), angle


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
    Multiplying out q [0, v] q* with q = [s, u] by eq. 38 gives

        q [0, v] q* = [0, (s² − u·u) v + 2 (u·v) u + 2 s (u × v)],

    and q⁻¹ = q*/|q|² (eq. 62) divides that by |q|². Writing it out saves the
    two full quaternion products of the sandwich; :func:`rotate_by_sandwich`
    computes the products literally and the tests check that both agree.

    Examples
    --------
    >>> rotate(from_axis_angle([0, 0, 1], math.pi / 2), [1, 0, 0]).round(12)
    array([0., 1., 0.])
    """
    q = as_quaternion(q, "the rotation quaternion")
    plain = _kinds.plain_floats(v, 3) if q._kind is FLOAT else None
    if plain is not None:  # the fast path: one quaternion, one vector of plain numbers
        vx, vy, vz = plain
        if not (math.isfinite(vx) and math.isfinite(vy) and math.isfinite(vz)):
            _kinds.require_finite_array(np.array([vx, vy, vz]), "the vector to rotate")
        s, x, y, z = q._c
        n2 = s * s + x * x + y * y + z * z
        if not TINY <= n2 <= HUGE:
            (s, x, y, z), n2 = _direction(q, _ZERO_ROTATION)
        rotated = _rotated(s, x, y, z, vx, vy, vz, 1 / math.sqrt(n2))
        _check_result(FLOAT, rotated, "the rotated vector")
        return np.array(rotated)
    kind, (vx, vy, vz) = _kinds.arguments(*_kinds.named_components(v, 3, "the vector to rotate"))
    common = _kind_of_pair(q._kind, kind)
    if common is EXACT:
        if q._kind is not EXACT:
            q = Quaternion._make(EXACT, _to_exact(q._c, q._kind, "the rotation quaternion"))
        else:
            vx, vy, vz = (_kinds.exact(np.asarray(c) if kind is ARRAY else c, "the vector to rotate") for c in (vx, vy, vz))
        (s, x, y, z), n2 = _direction(q, _ZERO_ROTATION)
        return _stack(EXACT, _rotated(s, x, y, z, vx, vy, vz, 1 / EXACT.sqrt(n2)))
    if _kinds._is_numpy(v) and v.dtype == np.float64:  # a float64 array makes a float32 q give float64
        vx, vy, vz = as_float64_if_float(kind, (vx, vy, vz))
    try:  # one pass, checking on the way that |q|² needs no scaling
        out = elementwise(_rotated, *q._c, vx, vy, vz, stacked=True, prepare=_inverse_norm_in_range)
    except UnsafeBlock:
        (s, x, y, z), n2 = _direction(q, _ZERO_ROTATION)
        out = elementwise(_rotated, s, x, y, z, vx, vy, vz, 1 / np.sqrt(n2), stacked=True)
    _check_result(ARRAY, (out,), "the rotated vector")
    return out


def _rotated(s, ux, uy, uz, vx, vy, vz, inverse_norm):
    """The components of (s² − u·u) v + 2 (u·v) u + 2 s (u × v) for the unit q̂ = [s, u] / |q| (see :func:`rotate`).

    Dividing q by |q| first (``inverse_norm`` = 1/|q|) keeps every term below 2|v|, whatever the size of q.
    """
    s, ux, uy, uz = s * inverse_norm, ux * inverse_norm, uy * inverse_norm, uz * inverse_norm
    a = s * s - (ux * ux + uy * uy + uz * uz)  # s² − u·u
    b = 2 * (ux * vx + uy * vy + uz * vz)  # 2 (u·v)
    c = 2 * s
    return (
        a * vx + b * ux + c * (uy * vz - uz * vy),
        a * vy + b * uy + c * (uz * vx - ux * vz),
        a * vz + b * uz + c * (ux * vy - uy * vx),
    )


def _inverse_norm_in_range(s, x, y, z, *others):
    """The ``prepare`` of the one-pass rotate: ``(1/|q|,)``, or None when |q|² needs scaling (or q = 0)."""
    n2 = norm_squared_in_range(s, x, y, z)
    return None if n2 is None else (1 / np.sqrt(n2[0]),)


def rotate_by_sandwich(q, v):
    """Rotate vectors by literally computing q [0, v] q⁻¹ with two Hamilton products (eq. 86).

    Slower than :func:`rotate`, but it is the article's formula as written.
    Returns the vector part of the result, shape ``(..., 3)``.

    Raises
    ------
    ValueError
        If q is zero or v has the wrong shape; NaN and infinity are refused where the quaternions are built.
    """
    q = as_quaternion(q, "the rotation quaternion")
    kind, (vx, vy, vz) = _kinds.arguments(*_kinds.named_components(v, 3, "the vector to rotate"))
    p = Quaternion(0, vx, vy, vz) if kind is not EXACT else Quaternion._make(EXACT, (sympy.Integer(0), vx, vy, vz))
    if not q.is_symbolic:  # q/|q| rotates alike, and keeps the two products of tiny or huge q representable
        q = q.normalized()
    return (q * p * q.inverse()).vector


# ------------------------------------------------------------------ matrices
def to_matrix(q):
    """The 3×3 rotation matrix R with R v = q [0, v] q⁻¹ (the matrix form of eq. 86–88).

    For q = [s, (x, y, z)] with |q| = 1::

        R = [[1 − 2(y² + z²),  2(xy − sz),      2(xz + sy)    ],
             [2(xy + sz),      1 − 2(x² + z²),  2(yz − sx)    ],
             [2(xz − sy),      2(yz + sx),      1 − 2(x² + y²)]]

    A non-unit q gives the same rotation: each 2 is read as 2/|q|².

    Returns
    -------
    ndarray, shape (..., 3, 3); a sympy.Matrix for a single exact q (an object array for an exact batch)

    Raises
    ------
    ValueError
        If q is zero.
    """
    q = as_quaternion(q, "the rotation quaternion")
    if q._kind is FLOAT:
        s, x, y, z = c = q._c
        n2 = s * s + x * x + y * y + z * z
        if not TINY <= n2 <= HUGE:
            c, n2 = _direction(q, _ZERO_ROTATION)
        return np.array(_matrix_entries(*c, n2)).reshape(3, 3)
    if q._kind is ARRAY:
        try:  # one pass, checking on the way that |q|² needs no scaling
            nine = elementwise(_matrix_entries, *q._c, stacked=True, prepare=norm_squared_in_range)
        except UnsafeBlock:
            c, n2 = _direction(q, _ZERO_ROTATION)
            nine = elementwise(_matrix_entries, *c, n2, stacked=True)
        return nine.reshape(nine.shape[:-1] + (3, 3))
    c, n2 = _direction(q, _ZERO_ROTATION)  # exact input
    entries = _matrix_entries(*c, n2)
    if not q.shape:
        return sympy.Matrix([entries[0:3], entries[3:6], entries[6:9]])
    nine = _stack(EXACT, entries)
    return nine.reshape(nine.shape[:-1] + (3, 3))


def _matrix_entries(s, x, y, z, n2):
    """The nine entries of R (see :func:`to_matrix`), row by row, given |q|².

    Each 2 of the matrix is read as 2/|q|², so that a non-unit q needs no square root;
    the twelve products 2x·x, 2x·y … are formed once and shared between the entries.
    """
    two = 2 / n2
    tx, ty, tz = two * x, two * y, two * z
    txx, tyy, tzz = tx * x, ty * y, tz * z
    txy, txz, tyz = tx * y, tx * z, ty * z
    tsx, tsy, tsz = tx * s, ty * s, tz * s
    return (
        1 - (tyy + tzz), txy - tsz, txz + tsy,
        txy + tsz, 1 - (txx + tzz), tyz - tsx,
        txz - tsy, tyz + tsx, 1 - (txx + tyy),
    )


def from_matrix(matrix, atol: float = 1e-6) -> Quaternion:
    """The unit quaternion (with s ≥ 0) of the rotation nearest to a 3×3 matrix: the inverse of :func:`to_matrix` (§8).

    For a matrix that is a rotation to rounding error, Shepperd's method: the
    symmetric matrix 4 q qᵀ can be read off R, and its row with the largest
    diagonal entry is the best-conditioned multiple of q. For a matrix that is
    only nearly orthogonal (drift, rounded entries), Bar-Itzhack's method: the
    eigenvector of the largest eigenvalue of a symmetric 4×4 matrix built from
    R, which is the quaternion of the rotation nearest to R (in the Frobenius norm).

    Parameters
    ----------
    matrix : array_like, shape (..., 3, 3)
        Rotation matrices (orthonormal, determinant +1), to within ``atol``.
    atol : float
        How far R Rᵀ may be from the identity, and det R from 1.

    Raises
    ------
    ValueError
        If the shape is not (..., 3, 3), an entry is NaN or infinite, or a matrix
        is not within ``atol`` of a rotation (the first such index is named).
    TypeError
        For exact (sympy) matrices: choosing the branch and the nearest rotation needs numbers.
    """
    if isinstance(matrix, sympy.MatrixBase) or (isinstance(matrix, np.ndarray) and matrix.dtype == object):
        raise TypeError(
            "from_matrix needs numbers: its choice of the best-conditioned row and of the nearest "
            "rotation cannot be made for sympy entries. Convert with numpy.array(R, dtype=float)."
        )
    atol = _kinds.tolerance(atol)
    m = _kinds._array(matrix, "the rotation matrix")
    if m.dtype == object:
        raise TypeError(
            "from_matrix needs numbers: its choice of the best-conditioned row and of the nearest "
            "rotation cannot be made for sympy entries. Convert with numpy.array(R, dtype=float)."
        )
    if m.ndim < 2 or m.shape[-2:] != (3, 3):
        raise ValueError(f"a rotation matrix must have shape (..., 3, 3); got shape {m.shape}.")
    m = m.astype(np.float32 if m.dtype == np.float32 else np.float64)
    _kinds.require_finite_array(m, "the rotation matrix")
    gram_error = np.abs(m @ np.swapaxes(m, -1, -2) - np.eye(3)).max(axis=(-2, -1))
    not_rotation = (gram_error > atol) | (np.abs(np.linalg.det(m) - 1) > atol)
    if np.any(not_rotation):
        where = "" if m.ndim == 2 else f" (at index {tuple(int(i) for i in np.argwhere(not_rotation)[0])})"
        raise ValueError(
            f"the matrix is not a rotation{where}: it must be orthonormal (R Rᵀ = I) with determinant +1, "
            f"to within atol = {atol}. Re-orthonormalise it first, or pass a larger atol."
        )
    m00, m01, m02 = m[..., 0, 0], m[..., 0, 1], m[..., 0, 2]
    m10, m11, m12 = m[..., 1, 0], m[..., 1, 1], m[..., 1, 2]
    m20, m21, m22 = m[..., 2, 0], m[..., 2, 1], m[..., 2, 2]
    four_q_qT = np.stack(
        [
            np.stack([1 + m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01], axis=-1),
            np.stack([m21 - m12, 1 + m00 - m11 - m22, m01 + m10, m02 + m20], axis=-1),
            np.stack([m02 - m20, m01 + m10, 1 - m00 + m11 - m22, m12 + m21], axis=-1),
            np.stack([m10 - m01, m02 + m20, m12 + m21, 1 - m00 - m11 + m22], axis=-1),
        ],
        axis=-2,
    )
    diagonal = np.diagonal(four_q_qT, axis1=-2, axis2=-1)
    best = np.argmax(diagonal, axis=-1)[..., None, None]
    row = np.take_along_axis(four_q_qT, best, axis=-2)[..., 0, :]
    drifted = gram_error > 8 * np.finfo(m.dtype).eps
    if np.any(drifted):
        # Bar-Itzhack: 4 q qᵀ above is 4 q qᵀ only for an exact rotation; for any R the eigenvector
        # of its largest eigenvalue (of the symmetric matrix K = 4 q qᵀ − 1 + trace terms) is the
        # quaternion of the nearest rotation. numpy's eigh sorts eigenvalues in ascending order.
        _, vectors = np.linalg.eigh(four_q_qT[drifted])
        row[drifted] = vectors[..., :, -1]
    row = row / np.linalg.norm(row, axis=-1, keepdims=True)
    row = np.where(row[..., :1] < 0, -row, row)  # q and −q are the same rotation: choose s ≥ 0
    return Quaternion.from_array(row)


# ------------------------------------------------------------------ two directions
def rotation_between(a, b) -> Quaternion:
    """The shortest-arc unit quaternion that turns direction a onto direction b (eq. 88).

    With â, b̂ unit, the angle between them is θ = 2 atan2(|â − b̂|, |â + b̂|) and
    the axis is â × b̂ = â × (â + b̂), so eq. 88 gives

        q = [cos θ/2, sin θ/2 n̂] = [|â + b̂|/2, |â − b̂|/2 · n̂],  n̂ = â × (â + b̂) / |â × (â + b̂)|.

    Every piece is computed without cancellation, so the result is accurate right up to
    opposite directions. For exactly opposite directions any perpendicular axis works; one is chosen.

    Raises
    ------
    ValueError
        If a or b has zero length, the wrong shape, or non-finite entries.
    TypeError
        If exact input leaves open whether the directions are opposite.
    """
    kind, (ax, ay, az, bx, by, bz) = _kinds.arguments(*_kinds.named_components(a, 3, "the first direction"),
                                                      *_kinds.named_components(b, 3, "the second direction"))
    f = kind
    ax, ay, az, na = unit_vector(f, ax, ay, az)
    bx, by, bz, nb = unit_vector(f, bx, by, bz)
    require_nonzero(kind, na, "the first direction has length zero, so it has no direction")
    require_nonzero(kind, nb, "the second direction has length zero, so it has no direction")
    hx, hy, hz = ax + bx, ay + by, az + bz  # â + b̂
    cx, cy, cz = ay * hz - az * hy, az * hx - ax * hz, ax * hy - ay * hx  # â × (â + b̂) = â × b̂
    nx, ny, nz, clen = unit_vector(f, cx, cy, cz)  # n̂, accurate even where â × b̂ is subnormal
    half_sum, half_diff = f.hypot(hx, hy, hz) / 2, f.hypot(ax - bx, ay - by, az - bz) / 2
    opposite = f.is_zero(clen)  # â × b̂ = 0: b̂ = â (then half_diff = 0 and any axis will do) or b̂ = −â
    if f is EXACT:  # decided once; an expression that sympy cannot prove zero counts as non-zero
        if not np.any(opposite):
            return Quaternion._make(EXACT, (half_sum, half_diff * nx, half_diff * ny, half_diff * nz))
        nx, ny, nz = _perpendicular(f, ax, ay, az)
        return Quaternion._make(EXACT, (half_sum, half_diff * nx, half_diff * ny, half_diff * nz))
    px, py, pz = _perpendicular(f, ax, ay, az)
    components = (half_sum, half_diff * f.where(opposite, px, nx), half_diff * f.where(opposite, py, ny),
                  half_diff * f.where(opposite, pz, nz))
    if f is FLOAT:
        components = tuple(float(c) for c in components)
    return Quaternion._make(kind, components)


def _perpendicular(f, ax, ay, az):
    """A unit vector perpendicular to the unit â: â × x̂ normalised, or â × ŷ where â is nearly along x̂."""
    use_y = f.decide((np.abs(ax) if f is ARRAY else abs(ax)) > 0.9, "rotation_between")
    px, py, pz = f.where(use_y, -az, 0 * ax), f.where(use_y, 0 * ax, az), f.where(use_y, ax, -ay)
    return unit_vector(f, px, py, pz)[:3]


# ------------------------------------------------------------------ comparing rotations
def rotation_angle(q1, q2):
    """The angle of the rotation that takes orientation q₁ to orientation q₂: their distance in rotation space.

    q and −q are the same rotation, so this is 2 · min(Ω, π − Ω)·… written accurately: with
    unit q̂₁, q̂₂ put on the same side (q̂₁·q̂₂ ≥ 0), ω = 4 atan2(|q̂₁ − q̂₂|, |q̂₁ + q̂₂|) ∈ [0, π].
    It equals the angle of q₂ q₁⁻¹ (eq. 88 read backwards): twice the angle Ω of eq. 68–69
    on the 4-sphere, after choosing the nearer of q₂ and −q₂. Exact input uses 2 acos(|q̂₁·q̂₂|).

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
    a = unit_named(as_quaternion(q1, "q1"), "q1")
    b = unit_named(as_quaternion(q2, "q2"), "q2")
    kind, a, b = a._pair(b)
    dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
    if kind is EXACT:
        return 2 * EXACT.acos(_kinds._each(sympy.Abs)(dot))
    one = dot * 0 + 1  # of the components' type: float32 stays float32
    sign = one - kind.indicator(dot < 0) * one * 2
    return 2 * sphere_angle(kind, a, tuple(sign * c for c in b))


def rotation_distance(q1, q2):
    """The chordal distance between two rotations: min(|q̂₁ − q̂₂|, |q̂₁ + q̂₂|) for the unit quaternions.

    It is 0 for the same rotation (q̂₂ = ±q̂₁) and at most √2; it grows like half of
    :func:`rotation_angle` for nearby rotations (2 sin(ω/4) exactly).
    """
    a = unit_named(as_quaternion(q1, "q1"), "q1")
    b = unit_named(as_quaternion(q2, "q2"), "q2")
    kind, a, b = a._pair(b)
    diff = kind.hypot(*(p - q for p, q in zip(a, b)))
    total = kind.hypot(*(p + q for p, q in zip(a, b)))
    if kind is EXACT:
        return _kinds._each(sympy.Min)(diff, total)
    return np.minimum(diff, total)[()] if kind is ARRAY else min(diff, total)


def isclose(q1, q2, atol: float = 1e-9, rotation: bool = False):
    """True where |q₁ − q₂| ≤ atol (as 4-vectors); with ``rotation=True``, also where |q₁ + q₂| ≤ atol.

    ``rotation=True`` treats q and −q as equal, as rotations they are. For exact
    input, closeness is equality: the difference must simplify to zero.
    """
    atol = _kinds.tolerance(atol)
    a, b = as_quaternion(q1, "q1"), as_quaternion(q2, "q2")
    kind, a, b = a._pair(b)
    if kind is EXACT:
        result = np.all([simplifies_to_zero(p - q) for p, q in zip(a, b)], axis=0)
        if rotation:
            result = result | np.all([simplifies_to_zero(p + q) for p, q in zip(a, b)], axis=0)
        return result[()] if np.ndim(result) else bool(result)
    close = kind.hypot(*(p - q for p, q in zip(a, b))) <= atol
    if rotation:
        close = close | (kind.hypot(*(p + q for p, q in zip(a, b))) <= atol)
    return bool(close) if np.ndim(close) == 0 else close


def allclose(q1, q2, atol: float = 1e-9, rotation: bool = False) -> bool:
    """True when :func:`isclose` holds for every quaternion of the two batches."""
    return bool(np.all(isclose(q1, q2, atol=atol, rotation=rotation)))


# ------------------------------------------------------------------ many rotations
def random_rotations(size=None, seed=None) -> Quaternion:
    """Uniformly distributed random rotations, by Shoemake's method (Graphics Gems III, 1992).

    With u₁, u₂, u₃ uniform in [0, 1):
    q = [√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃, √u₁ cos 2πu₃],
    which is uniform on the unit 3-sphere, so the rotations are uniform (Haar measure).

    Parameters
    ----------
    size : int or tuple of ints, optional
        The batch shape; ``None`` for a single quaternion.
    seed : int or numpy.random.Generator, optional
        Same seed, same rotations.
    """
    rng = np.random.default_rng(_seed(seed))
    shape = () if size is None else _batch_shape(size)
    u1, u2, u3 = rng.random((3,) + shape)
    a, b = np.sqrt(1 - u1), np.sqrt(u1)
    components = (a * np.sin(2 * np.pi * u2), a * np.cos(2 * np.pi * u2), b * np.sin(2 * np.pi * u3), b * np.cos(2 * np.pi * u3))
    if size is None:
        return Quaternion._make(FLOAT, tuple(float(c) for c in components))
    return Quaternion._make(ARRAY, components)


def _batch_shape(size) -> tuple:
    """``size`` (an int or a tuple of ints ≥ 0) as a shape; a TypeError or ValueError naming it otherwise."""
    return tuple(_kinds.whole_number(n, "size") for n in (size if isinstance(size, tuple) else (size,)))


def _seed(seed):
    """``seed`` for numpy's default_rng: None, a Generator, or an int ≥ 0 (checked by name)."""
    if seed is None or isinstance(seed, np.random.Generator):
        return seed
    return _kinds.whole_number(seed, "seed")


def mean_rotation(q, weights=None) -> Quaternion:
    """The average of several rotations, by Markley's method (Markley et al. 2007).

    With M = Σ wᵢ q̂ᵢ q̂ᵢᵀ (4×4, unchanged when any q̂ᵢ is replaced by −q̂ᵢ), the mean is
    the unit eigenvector of M's largest eigenvalue: the rotation that minimises the
    weighted sum of squared chordal distances (:func:`rotation_distance`) to the qᵢ.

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
        If there are no rotations, a weight is negative, or all weights are zero.
    TypeError
        For exact input: an eigenvector of a symbolic matrix is not what this needs.
    """
    quaternions = as_quaternion(q, "the rotations")
    if quaternions._kind is EXACT:
        raise TypeError("mean_rotation needs numbers: it takes an eigenvector, which is not exact for symbols.")
    dtype = quaternions.dtype
    array = np.atleast_2d(unit_named(quaternions, "the rotations").as_array()).reshape(-1, 4).astype(np.float64)
    if len(array) == 0:
        raise ValueError("mean_rotation needs at least one rotation.")
    if weights is None:
        w = np.ones(len(array))
    else:
        kind, (w,) = _kinds.arguments((weights, "the weights"), dtype=np.float64)
        if kind is EXACT:
            raise TypeError("mean_rotation needs numeric weights: it takes an eigenvector, which is not exact for symbols.")
        w = np.asarray(w, dtype=np.float64).reshape(-1)
        if w.shape != (len(array),) and w.size != 1:
            raise ValueError(f"the weights must be one per rotation: {len(array)} rotations, got {w.size} weights.")
        w = np.broadcast_to(w, (len(array),))
        if np.any(w < 0):
            raise ValueError(f"the weights must be non-negative: the weight at index {int(np.argmax(w < 0))} is {w[w < 0][0]}.")
        if not np.any(w > 0):
            raise ValueError("the weights must not all be zero.")
        w = w / w.max()  # only their ratios matter; this keeps Σ w q qᵀ from overflowing
    m = (array * w[:, None]).T @ array
    _, vectors = np.linalg.eigh(m)
    mean = vectors[:, -1]
    if mean[0] < 0:
        mean = -mean
    return like_input(Quaternion.from_array(mean.astype(dtype)), q)
