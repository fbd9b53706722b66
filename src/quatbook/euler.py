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

from . import kinds
from .boundary import euler_axes
from .quaternion import EULER_MATRIX, FROM_EULER, Quaternion, euler_angles_of, euler_turns

__all__ = ["from_euler", "euler_to_matrix", "to_euler", "is_gimbal_locked"]


def from_euler(yaw, pitch, roll, seq: str = "ZYX") -> Quaternion:
    """The quaternion of three Euler angles: the half-angle quaternions (eq. 88) of the three turns, multiplied (eq. 31).

    For the default intrinsic z-y′-x″ sequence, q = q_z(ψ) q_y(β) q_x(φ). An intrinsic
    sequence multiplies its turns left to right; an extrinsic one right to left
    (``"zyx"`` gives q = q_x(φ) q_y(β) q_z(ψ)). See :func:`quatbook.formulas.euler_quaternion`.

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
    return FROM_EULER(*euler_turns(yaw, pitch, roll, seq))


def euler_to_matrix(yaw, pitch, roll, seq: str = "ZYX"):
    """The rotation matrix of three Euler angles, as a product of three coordinate-axis rotations (§8).

    Each factor is the 3D form of the rotor matrix of eq. 23 about one axis; for
    ``"ZYX"``, R = R_z(ψ) R_y(β) R_x(φ) (:func:`quatbook.formulas.euler_matrix`).
    Shape ``(..., 3, 3)``; a sympy.Matrix for exact angles.
    """
    return EULER_MATRIX(*euler_turns(yaw, pitch, roll, seq))


def to_euler(q, atol=None, seq: str = "ZYX"):
    """The three Euler angles of a rotation quaternion (§8); by default yaw ψ, pitch β, roll φ of ``"ZYX"``.

    Read directly off the quaternion by the method of Bernardes and Viollet (2022), which SciPy
    uses too (:func:`quatbook.formulas.euler_angles`): every angle comes from an atan2, so the
    result is accurate everywhere, right up to gimbal lock.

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
    atol : float, optional
        How close (in radians) the middle angle must be to its lock to count as locked. By default
        a few roundings of q's float type (:func:`quatbook.kinds.roundings`: 3.6e-15 for float64):
        just off the lock the outer angles are ill-conditioned one by one, but the three of them
        still give back the rotation to rounding error, which setting the third to 0 would not.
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
    return euler_angles_of(q, seq, atol)


def is_gimbal_locked(pitch, atol=None, seq: str = "ZYX"):
    """True where the middle Euler angle is at its lock: ±90° for Tait–Bryan sequences
    (|cos β| ≤ ``atol``), 0° or 180° for proper Euler sequences (|sin β| ≤ ``atol``); §7 and §8.

    ``atol`` defaults to :func:`quatbook.kinds.roundings` of β's float type, as in :func:`to_euler`.
    Raises ``TypeError`` for exact input (whether cos β = 0 is a numeric test here).
    """
    axes, _ = euler_axes(seq)
    kind, (beta,) = kinds.arguments((pitch, "the middle angle"))
    kind.refuse("is_gimbal_locked needs numbers: it tests |cos β| ≤ atol, a numeric tolerance.")
    atol = kinds.roundings(np.result_type(beta)) if atol is None else kinds.tolerance(atol)
    test = np.abs(np.sin(beta)) if axes[0] == axes[2] else np.abs(np.cos(beta))
    locked = test <= atol
    return bool(locked) if np.ndim(locked) == 0 else locked
