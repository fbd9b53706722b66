"""Euler angles: three turns about coordinate axes, and where they lose a degree of freedom (article §8).

All 12 sequences, named as in SciPy: upper case for **intrinsic** turns (each about the
axis as already turned: ``"ZYX"`` is yaw ψ about z, then pitch β about the new y, then
roll φ about the newest x, so R = R_z(ψ) R_y(β) R_x(φ)) and lower case for **extrinsic**
turns (each about a fixed axis of the world: ``"zyx"`` turns about z, then the fixed y,
then the fixed x, so R = R_x(φ) R_y(β) R_z(ψ)). Six sequences use three different axes
(Tait–Bryan, e.g. ZYX), six repeat the first axis (proper Euler angles, e.g. ZXZ).
The default everywhere is the book's ``"ZYX"``. Angles are in radians.
"""

from __future__ import annotations

import numpy as np
import sympy

from . import _kinds
from ._kinds import ARRAY, EXACT, FLOAT
from .quaternion import Quaternion, _direction, _stack, as_quaternion

_AXES = "xyz"


def _parse(seq: str):
    """The axis indices of ``seq`` and whether it is intrinsic; a ValueError for anything else."""
    if not isinstance(seq, str) or len(seq) != 3 or not (seq.isupper() or seq.islower()) \
            or any(a not in _AXES for a in seq.lower()) or seq[0] == seq[1] or seq[1] == seq[2]:
        raise ValueError(
            f"seq must be three axes from 'xyz' (extrinsic) or 'XYZ' (intrinsic), with no axis twice "
            f"in a row, such as 'ZYX' or 'zxz'; got {seq!r}."
        )
    return [_AXES.index(a) for a in seq.lower()], seq.isupper()


def _angles(yaw, pitch, roll):
    kind, values = _kinds.arguments((yaw, "the first angle"), (pitch, "the second angle"), (roll, "the third angle"))
    return kind, values


def from_euler(yaw, pitch, roll, seq: str = "ZYX") -> Quaternion:
    """The quaternion of three Euler angles: the half-angle quaternions (eq. 88) of the three turns, multiplied (eq. 31).

    For the default intrinsic z-y′-x″ sequence, q = q_z(ψ) q_y(β) q_x(φ). An intrinsic
    sequence multiplies its turns left to right; an extrinsic one right to left
    (``"zyx"`` gives q = q_x(φ) q_y(β) q_z(ψ)).

    Parameters
    ----------
    yaw, pitch, roll : float, array_like or sympy expression
        The first, second and third angle, in radians (for ``"ZYX"``: ψ about z,
        β about the new y, φ about the newest x).
    seq : str
        One of the 12 sequences, e.g. ``"ZYX"`` (intrinsic) or ``"xyz"`` (extrinsic).

    Raises
    ------
    ValueError
        If an angle is NaN or infinite, or ``seq`` is not a valid sequence.

    Examples
    --------
    >>> import math
    >>> from_euler(math.pi / 2, 0, 0).rotate([1, 0, 0]).round(12) + 0.0
    array([0., 1., 0.])
    """
    axes, intrinsic = _parse(seq)
    kind, angles = _angles(yaw, pitch, roll)
    turns = [_elementary_quaternion(kind, axis, angle) for axis, angle in zip(axes, angles)]
    if not intrinsic:
        turns.reverse()
    return turns[0] * turns[1] * turns[2]


def _elementary_quaternion(f, axis: int, angle) -> Quaternion:
    """[cos θ/2, sin θ/2 e] for the coordinate axis e (eq. 88)."""
    zero = 0 * angle
    components = [f.cos(angle / 2), zero, zero, zero]
    components[1 + axis] = f.sin(angle / 2)
    return Quaternion._make(f, components)


def euler_to_matrix(yaw, pitch, roll, seq: str = "ZYX"):
    """The rotation matrix of three Euler angles, as a product of three coordinate-axis rotations (§8).

    Each factor is the 3D form of the rotor matrix of eq. 23 about one axis; for
    ``"ZYX"``, R = R_z(ψ) R_y(β) R_x(φ). Shape ``(..., 3, 3)``; a sympy.Matrix for exact angles.
    """
    axes, intrinsic = _parse(seq)
    kind, angles = _angles(yaw, pitch, roll)
    factors = [_elementary_matrix(kind, axis, angle) for axis, angle in zip(axes, angles)]
    if not intrinsic:
        factors.reverse()
    rows = _product(_product(factors[0], factors[1]), factors[2])
    if kind is EXACT and not any(isinstance(e, np.ndarray) for row in rows for e in row):
        return sympy.Matrix(rows)
    entries = [e for row in rows for e in row]
    nine = _stack(kind if kind is not FLOAT else ARRAY, [np.asarray(e, dtype=float) if kind is FLOAT else e for e in entries]) \
        if kind is not ARRAY else np.stack(np.broadcast_arrays(*entries), axis=-1)
    return nine.reshape(nine.shape[:-1] + (3, 3))


def _elementary_matrix(f, axis: int, angle):
    """The rotation by ``angle`` about coordinate axis ``axis``, as nested lists of entries."""
    c, s = f.cos(angle), f.sin(angle)
    one, zero = 1 + 0 * angle, 0 * angle
    m = [[one, zero, zero], [zero, one, zero], [zero, zero, one]]
    j, k = (axis + 1) % 3, (axis + 2) % 3
    m[axis][axis] = one
    m[j][j], m[j][k], m[k][j], m[k][k] = c, -s, s, c
    return m


def _product(a, b):
    """The 3×3 matrix product of nested lists (entries may be numbers, arrays or sympy)."""
    return [[a[r][0] * b[0][col] + a[r][1] * b[1][col] + a[r][2] * b[2][col] for col in range(3)] for r in range(3)]


def to_euler(q, atol: float = 1e-9, seq: str = "ZYX"):
    """The three Euler angles of a rotation quaternion (§8); by default yaw ψ, pitch β, roll φ of ``"ZYX"``.

    Read directly off the quaternion by the method of Bernardes and Viollet (2022),
    which SciPy uses too: after a permutation of q's components fitted to ``seq``, the
    middle angle is 2 atan2(√(c² + d²), √(a² + b²)) and the outer two are the sum and
    difference of atan2(b, a) and atan2(d, c). Every angle comes from an atan2, so
    the result is accurate everywhere, right up to gimbal lock.

    **Gimbal lock.** When the middle angle reaches its lock (±90° for Tait–Bryan
    sequences such as ZYX, 0° or 180° for proper Euler sequences such as ZXZ), the
    first and third axes line up and only their sum or difference is determined
    (for ZYX: ψ − φ at β = +90°, ψ + φ at β = −90°). A whole line of angle triples gives
    the same rotation. Within ``atol`` of the lock this function sets the third angle to 0
    and puts the whole turn into the first. See :func:`is_gimbal_locked`.

    Parameters
    ----------
    q : Quaternion or array_like (..., 4)
        Any non-zero quaternion (it is normalised).
    atol : float
        How close (in radians) the middle angle must be to its lock to count as locked.
    seq : str
        One of the 12 sequences; see :mod:`quatbook.euler`.

    Returns
    -------
    first, second, third : floats or ndarrays of shape (...)
        The first and third angle in (−π, π]; the second in [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler).

    Raises
    ------
    ValueError
        If q is zero, or ``seq`` is not a valid sequence.
    TypeError
        For exact input: which branch to take at the lock cannot be decided for symbols.
    """
    axes, intrinsic = _parse(seq)
    atol = _kinds.tolerance(atol)
    q = as_quaternion(q, "the rotation quaternion")
    if q._kind is EXACT:
        raise TypeError(
            "to_euler needs numbers: its branch choice (at gimbal lock, and the quadrant of each angle) "
            "cannot be decided for sympy expressions. Pass floats, e.g. Quaternion(*map(float, q.components))."
        )
    (w, *vector), _ = _direction(q, "the zero quaternion is not a rotation: give a non-zero quaternion")
    w, vector = np.asarray(w), [np.asarray(v) for v in vector]  # float64, or float32 kept
    i, j, k = axes if not intrinsic else axes[::-1]
    symmetric = i == k
    if symmetric:
        k = 3 - i - j
    sign = (i - j) * (j - k) * (k - i) // 2  # +1 for an even permutation of x, y, z, −1 for an odd one
    if symmetric:
        a, b, c, d = w, vector[i], vector[j], vector[k] * sign
    else:
        a, b, c, d = w - vector[j], vector[i] + vector[k] * sign, vector[j] + w, vector[k] * sign - vector[i]
    middle = 2 * np.arctan2(np.hypot(c, d), np.hypot(a, b))
    half_sum, half_diff = np.arctan2(b, a), np.arctan2(d, c)
    at_zero = np.abs(middle) <= atol
    at_pi = np.abs(middle - np.pi) <= atol
    free = ~(at_zero | at_pi)
    # Locked: the third angle is 0 and the first takes the whole turn.
    locked = np.where(at_zero, 2 * half_sum, 2 * half_diff * (1 if intrinsic else -1))
    outer, inner = (half_sum + half_diff, half_sum - half_diff) if intrinsic else (half_sum - half_diff, half_sum + half_diff)
    first, third = np.where(free, outer, locked), np.where(free, inner, 0.0)
    if not symmetric:
        middle = middle - np.pi / 2
        if intrinsic:
            first = first * sign
        else:
            third = third * sign
    first, middle, third = (_wrap(np.asarray(a)) for a in (first, middle, third))
    if q._kind is FLOAT:
        return float(first), float(middle), float(third)
    return first[()], middle[()], third[()]


def _wrap(angle):
    """The angle moved into (−π, π]."""
    wrapped = np.remainder(angle + np.pi, 2 * np.pi) - np.pi
    return np.where(wrapped <= -np.pi, wrapped + 2 * np.pi, wrapped)


def is_gimbal_locked(pitch, atol: float = 1e-9, seq: str = "ZYX"):
    """True where the middle Euler angle is at its lock: ±90° for Tait–Bryan sequences
    (|cos β| ≤ ``atol``), 0° or 180° for proper Euler sequences (|sin β| ≤ ``atol``); §7 and §8.

    Raises ``TypeError`` for exact input (whether cos β = 0 is a numeric test here).
    """
    axes, _ = _parse(seq)
    atol = _kinds.tolerance(atol)
    kind, (pitch,) = _kinds.arguments((pitch, "the middle angle"))
    if kind is EXACT:
        raise TypeError("is_gimbal_locked needs numbers: it tests |cos β| ≤ atol, a numeric tolerance.")
    test = np.abs(np.sin(pitch)) if axes[0] == axes[2] else np.abs(np.cos(pitch))
    locked = test <= atol
    return bool(locked) if np.ndim(locked) == 0 else locked
