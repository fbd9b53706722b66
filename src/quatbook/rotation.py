"""Rotations: axis-angle, the sandwich q p q⁻¹, matrices and Euler angles (article §6 and §8).

Rotations are active: a vector p turns into p′ = q p q⁻¹, with the rotation
quaternion q = [cos θ/2, sin θ/2 v̂] of eq. 88. Angles are in radians.
Euler angles use the intrinsic z-y′-x″ sequence (yaw ψ about z, then pitch θ
about the new y, then roll φ about the newest x), so that R = R_z(ψ) R_y(θ) R_x(φ).
"""

from __future__ import annotations

import numpy as np
import sympy

from ._backend import as_components, functions_for, is_symbolic, require_finite, require_nonzero
from .quaternion import Quaternion, _norm_squared, as_quaternion, elementwise

_ZERO_ROTATION = "the zero quaternion is not a rotation: give a non-zero quaternion."


def _stack(values, symbolic: bool = False):
    """Put vector components back on a last axis (an object array for sympy)."""
    if symbolic:
        return np.array(values, dtype=object)
    return np.stack(np.broadcast_arrays(*values), axis=-1)


def _rotation_quaternion(q) -> Quaternion:
    """Validate a quaternion meant to rotate: finite and non-zero."""
    q = as_quaternion(q)
    _rotation_norm_squared(*q.components)
    return q


def _rotation_norm_squared(s, x, y, z):
    """|q|² of a quaternion meant to rotate, after checking it is finite and non-zero."""
    require_finite(s, x, y, z, what="the rotation quaternion")
    (n2,) = _norm_squared(s, x, y, z)
    require_nonzero(n2, _ZERO_ROTATION)
    return n2


def from_axis_angle(axis, angle) -> Quaternion:
    """The rotation quaternion q = [cos θ/2, sin θ/2 v̂] (eq. 88).

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        The axis of rotation v. It need not have unit length: it is normalised to v̂ here.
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
        If the axis does not have 3 components, has zero length, or holds NaN or infinity.

    Notes
    -----
    The article first tries q = [cos θ, sin θ v̂] (eq. 71) and finds that the
    sandwich q p q⁻¹ turns p by 2θ (eq. 86–87); halving the angle fixes it.
    """
    ax, ay, az = as_components(axis, 3, "the rotation axis")
    return Quaternion(*elementwise(_axis_angle_quaternion, ax, ay, az, angle))


def _axis_angle_quaternion(ax, ay, az, angle):
    """The components of [cos θ/2, sin θ/2 v̂] (eq. 88), with v̂ = v/|v|."""
    require_finite(ax, ay, az, angle, what="the axis or the angle")
    f = functions_for(ax, ay, az, angle)
    length_squared = ax * ax + ay * ay + az * az
    require_nonzero(length_squared, "the rotation axis has length zero, so it has no direction: give a non-zero axis.")
    half = angle / 2
    scale = f.sin(half) / f.sqrt(length_squared)
    return f.cos(half), scale * ax, scale * ay, scale * az


def to_axis_angle(q):
    """The unit axis v̂ and the angle θ ∈ [0, 2π] with q/|q| = [cos θ/2, sin θ/2 v̂] (eq. 88 read backwards).

    Returns
    -------
    axis : ndarray, shape (..., 3)
        The unit axis; ``[1, 0, 0]`` where the rotation is the identity (any axis would do).
    angle : ndarray, shape (...)
        θ = 2 atan2(|v|, s). Since q and −q rotate alike, θ and 2π − θ about −v̂ describe the same turn.

    Raises
    ------
    ValueError
        If q is zero, NaN or infinite.
    """
    q = _rotation_quaternion(q).normalized()
    vlen = np.sqrt(q.x * q.x + q.y * q.y + q.z * q.z)
    angle = 2 * np.arctan2(vlen, q.s)
    safe = np.where(vlen > 0, vlen, 1.0)
    axis = np.stack(
        [np.where(vlen > 0, q.x / safe, 1.0), np.where(vlen > 0, q.y / safe, 0.0), np.where(vlen > 0, q.z / safe, 0.0)],
        axis=-1,
    )
    return axis, angle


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
        The rotated vectors (an object array for sympy input).

    Raises
    ------
    ValueError
        If v does not have 3 components, or q is zero, or either holds NaN or infinity.

    Notes
    -----
    Multiplying out q [0, v] q* with q = [s, u] by eq. 38 gives

        q [0, v] q* = [0, (s² − u·u) v + 2 (u·v) u + 2 s (u × v)],

    and q⁻¹ = q*/|q|² (eq. 62) divides that by |q|². Writing it out saves the
    two full quaternion products of the sandwich; :func:`rotate_by_sandwich`
    computes the products literally and the tests check that both agree.
    """
    q = as_quaternion(q)
    try:
        vx, vy, vz = as_components(v, 3, "the vector to rotate")
    except ValueError:
        _rotation_quaternion(q)  # a bad quaternion is reported before a badly shaped vector
        raise
    components = (*q.components, vx, vy, vz)
    if is_symbolic(*components):
        return _stack(_rotated(*components), symbolic=True)

    def validate():
        _rotation_quaternion(q)
        require_finite(vx, vy, vz, what="the vector to rotate")

    return elementwise(_rotated, *components, stacked=True, validate=validate)


def _rotated(s, ux, uy, uz, vx, vy, vz):
    """The components of (s² − u·u) v + 2 (u·v) u + 2 s (u × v), divided by |q|² (see :func:`rotate`)."""
    n2 = _rotation_norm_squared(s, ux, uy, uz)
    require_finite(vx, vy, vz, what="the vector to rotate")
    u_dot_v = ux * vx + uy * vy + uz * vz
    a = (s * s - (ux * ux + uy * uy + uz * uz)) / n2  # (s² − u·u)/|q|²
    b = 2 * u_dot_v / n2  # 2 (u·v)/|q|²
    c = 2 * s / n2  # 2 s/|q|²
    return (
        a * vx + b * ux + c * (uy * vz - uz * vy),
        a * vy + b * uy + c * (uz * vx - ux * vz),
        a * vz + b * uz + c * (ux * vy - uy * vx),
    )


def rotate_by_sandwich(q, v):
    """Rotate vectors by literally computing q [0, v] q⁻¹ with two Hamilton products (eq. 86).

    Slower than :func:`rotate`, but it is the article's formula as written.
    Returns the vector part of the result, shape ``(..., 3)``.
    """
    q = _rotation_quaternion(q)
    p = Quaternion.pure(v)
    return (q * p * q.inverse()).vector


def to_matrix(q):
    """The 3×3 rotation matrix R with R v = q [0, v] q⁻¹ (the matrix form of eq. 86–88).

    For q = [s, (x, y, z)] with |q| = 1::

        R = [[1 − 2(y² + z²),  2(xy − sz),      2(xz + sy)    ],
             [2(xy + sz),      1 − 2(x² + z²),  2(yz − sx)    ],
             [2(xz − sy),      2(yz + sx),      1 − 2(x² + y²)]]

    A non-unit q is normalised first (it gives the same rotation).

    Returns
    -------
    ndarray, shape (..., 3, 3), or sympy.Matrix for symbolic q

    Raises
    ------
    ValueError
        If q is zero, NaN or infinite.
    """
    q = as_quaternion(q)
    if q.is_symbolic:
        entries = _matrix_entries(*q.components)
        return sympy.Matrix([entries[0:3], entries[3:6], entries[6:9]])
    nine = elementwise(_matrix_entries, *q.components, stacked=True, validate=lambda: _rotation_quaternion(q))
    return nine.reshape(nine.shape[:-1] + (3, 3))


def _matrix_entries(s, x, y, z):
    """The nine entries of R (see :func:`to_matrix`), row by row."""
    two = 2 / _rotation_norm_squared(s, x, y, z)  # 2/|q|², so that a non-unit q needs no square root
    return (
        1 - two * (y * y + z * z), two * (x * y - s * z), two * (x * z + s * y),
        two * (x * y + s * z), 1 - two * (x * x + z * z), two * (y * z - s * x),
        two * (x * z - s * y), two * (y * z + s * x), 1 - two * (x * x + y * y),
    )


def from_matrix(matrix, atol: float = 1e-6) -> Quaternion:
    """The unit quaternion (with s ≥ 0) of a 3×3 rotation matrix: the inverse of :func:`to_matrix` (§8).

    Uses Shepperd's method: the symmetric matrix 4 q qᵀ can be read off R, and
    its row with the largest diagonal entry is the best-conditioned multiple of q.

    Parameters
    ----------
    matrix : array_like, shape (..., 3, 3)
        Proper rotation matrices (orthonormal, determinant +1).
    atol : float
        How far R Rᵀ may be from the identity, and det R from 1.

    Raises
    ------
    ValueError
        If the shape is not (..., 3, 3), the entries are not finite, or a matrix is not a rotation.
    """
    m = np.asarray(matrix, dtype=float)
    if m.ndim < 2 or m.shape[-2:] != (3, 3):
        raise ValueError(f"a rotation matrix must have shape (..., 3, 3); got shape {m.shape}.")
    require_finite(m, what="the rotation matrix")
    gram_error = np.abs(m @ np.swapaxes(m, -1, -2) - np.eye(3)).max(axis=(-2, -1))
    if np.any(gram_error > atol) or np.any(np.abs(np.linalg.det(m) - 1) > atol):
        raise ValueError(
            "the matrix is not a rotation: it must be orthonormal (R Rᵀ = I) with determinant +1. "
            "Re-orthonormalise it first, or pass a larger atol."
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
    row = row / np.linalg.norm(row, axis=-1, keepdims=True)
    row = np.where(row[..., :1] < 0, -row, row)  # q and −q are the same rotation: choose s ≥ 0
    return Quaternion.from_array(row)


def rotation_between(a, b) -> Quaternion:
    """The shortest-arc unit quaternion that turns direction a onto direction b.

    With â, b̂ unit, q = normalise([1 + â·b̂, â × b̂]): the half-angle quaternion
    of eq. 88 for the angle between them, about the axis â × b̂. For opposite
    directions any perpendicular axis works; one is chosen.

    Raises
    ------
    ValueError
        If a or b has zero length, the wrong shape, or non-finite entries.
    """
    ax, ay, az = as_components(a, 3, "the first direction")
    bx, by, bz = as_components(b, 3, "the second direction")
    require_finite(ax, ay, az, bx, by, bz, what="the directions")
    na = np.sqrt(ax * ax + ay * ay + az * az)
    nb = np.sqrt(bx * bx + by * by + bz * bz)
    if np.any(na == 0) or np.any(nb == 0):
        raise ValueError("a direction of length zero has no direction: give non-zero vectors.")
    ax, ay, az, bx, by, bz = ax / na, ay / na, az / na, bx / nb, by / nb, bz / nb
    s = 1 + ax * bx + ay * by + az * bz
    cx, cy, cz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    opposite = s < 1e-12
    # For opposite directions, turn by π about a perpendicular axis: â × x̂, or â × ŷ if â ∥ x̂.
    use_y = np.abs(ax) > 0.9
    px = np.where(use_y, -az, 0.0)
    py = np.where(use_y, 0.0, az)
    pz = np.where(use_y, ax, -ay)
    q = Quaternion(
        np.where(opposite, 0.0, s),
        np.where(opposite, px, cx),
        np.where(opposite, py, cy),
        np.where(opposite, pz, cz),
    )
    return q.normalized()


# ------------------------------------------------------------------- Euler angles
def from_euler(yaw, pitch, roll) -> Quaternion:
    """The quaternion of intrinsic z-y′-x″ Euler angles: q = q_z(ψ) q_y(θ) q_x(φ).

    Each factor is a half-angle quaternion (eq. 88) about a coordinate axis, so
    composing rotations is two Hamilton products (eq. 31).

    Parameters
    ----------
    yaw, pitch, roll : float, array_like or sympy expression
        ψ about z, θ about the new y, φ about the newest x, in radians.

    Raises
    ------
    ValueError
        If an angle is NaN or infinite.
    """
    require_finite(yaw, pitch, roll, what="the Euler angles")
    f = functions_for(yaw, pitch, roll)
    qz = Quaternion(f.cos(yaw / 2), 0, 0, f.sin(yaw / 2))
    qy = Quaternion(f.cos(pitch / 2), 0, f.sin(pitch / 2), 0)
    qx = Quaternion(f.cos(roll / 2), f.sin(roll / 2), 0, 0)
    return qz * qy * qx


def euler_to_matrix(yaw, pitch, roll):
    """The matrix R = R_z(ψ) R_y(θ) R_x(φ) of intrinsic z-y′-x″ Euler angles (§8), shape (..., 3, 3).

    Each factor is the 3D form of the rotor matrix of eq. 23 about one coordinate axis.
    """
    require_finite(yaw, pitch, roll, what="the Euler angles")
    cy, sy = np.cos(yaw), np.sin(yaw)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cr, sr = np.cos(roll), np.sin(roll)
    rows = [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
    return np.stack([np.stack(np.broadcast_arrays(*row), axis=-1) for row in rows], axis=-2)


def to_euler(q, atol: float = 1e-9):
    """The intrinsic z-y′-x″ Euler angles (yaw ψ, pitch θ, roll φ) of a rotation quaternion (§8).

    Read off the matrix of :func:`to_matrix`: sin θ = −R₂₀, cos θ = √(R₀₀² + R₁₀²),
    tan ψ = R₁₀/R₀₀, tan φ = R₂₁/R₂₂.

    **Gimbal lock.** At θ = ±90° the first and last rotation axes line up and
    only ψ ∓ φ is determined: a whole line of angle triples gives the same
    rotation, and one degree of freedom is lost. There this function sets φ = 0
    and puts the whole turn into ψ. See :func:`is_gimbal_locked`.

    Returns
    -------
    yaw, pitch, roll : ndarrays of shape (...)
        ψ ∈ (−π, π], θ ∈ [−π/2, π/2], φ ∈ (−π, π].

    Raises
    ------
    ValueError
        If q is zero, NaN or infinite.
    """
    q = as_quaternion(q)
    r00, r01, _, r10, r11, _, r20, r21, r22 = _matrix_entries(*q.components)  # validates q too
    # |cos θ| = hypot(R₀₀, R₁₀). Reading θ with atan2 rather than arcsin(−R₂₀) keeps it accurate
    # near ±90°, where arcsin loses half the digits and would hide an exact gimbal lock.
    cos_pitch = np.hypot(r00, r10)
    pitch = np.asarray(np.arctan2(-r20, cos_pitch))
    locked = cos_pitch <= atol
    yaw = np.where(locked, np.arctan2(-r01, r11), np.arctan2(r10, r00))  # at the lock: ψ ∓ φ, with φ = 0
    roll = np.where(locked, 0.0, np.arctan2(r21, r22))
    return yaw[()], pitch[()], roll[()]  # [()] turns 0-d arrays into plain numbers


def is_gimbal_locked(pitch, atol: float = 1e-9):
    """True where the pitch θ is ±90° (|cos θ| ≤ ``atol``): gimbal lock, the flaw of Euler angles named in §7 and §8."""
    return np.abs(np.cos(pitch)) <= atol
