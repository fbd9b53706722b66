"""Kinematics: turning an angular velocity into orientations, and orientations back into angular velocities.

An orientation q that turns at the angular velocity ω (a vector, in radians per unit time) changes at
the rate

    q̇ = ½ ω q    (ω in the world frame)        q̇ = ½ q ω    (ω in the body frame)

with ω read as the pure quaternion [0, ω] and the products Hamilton's (eq. 31; ij = k, scalar first).
Both come from the turn at a constant rate. By eq. 88 and eq. 92, exp(½ t ω) = [cos(|ω|t/2),
sin(|ω|t/2) ω̂] turns by the angle |ω| t about ω̂, so a body turned that way from q₀ is at
q(t) = exp(½ t ω) q₀ if ω is fixed in the world, or at q(t) = q₀ exp(½ t ω) if ω is fixed in the
body (turned with it). ω commutes with its own exponential, so d/dt exp(½ t ω) = ½ ω exp(½ t ω),
and differentiating gives q̇ = ½ ω q and q̇ = ½ q ω. The two velocities describe one motion when
ω_world q = q ω_body, that is ω_body = q⁻¹ ω_world q: the world's vector seen from the body.

**Conventions.** These are Hamilton's products, as everywhere in quatbook, with the active rotation
p′ = q p q⁻¹: q takes body coordinates to world coordinates. Texts in the JPL convention (Shuster's
survey of attitude representations, 1993; Trawny and Roumeliotis's indirect Kalman filter for 3D
attitude estimation, 2005) define the product with ij = −k, which is Hamilton's with the factors in
the opposite order, and let q take world coordinates to body coordinates: their kinematic equations
have the products the other way round, and a formula carries over only with every product reversed.
Solà, "Quaternion kinematics for the error-state Kalman filter" (2017), compares the two conventions
(section 3, on quaternion conventions) and derives q̇ = ½ q ω for the local (body) and q̇ = ½ ω q for the
global (world) angular velocity, and their time integration, in section 4 (perturbations, derivatives
and integrals).

:func:`integrate_angular_velocity` steps q̇ through a sequence of angular velocities with one of four
methods; :func:`angular_velocity` is its inverse for the exact (exponential) step. Each step is one
formula of :mod:`quatbook.formulas` behind the boundary (:func:`quatbook.boundary.guard`).
"""

from __future__ import annotations

import numpy as np

from . import formulas, kinds
from .boundary import VECTOR, direction, guard, option, quaternion, scalar, vector
from .quaternion import Quaternion, as_quaternion

__all__ = ["integrate_angular_velocity", "angular_velocity", "METHODS", "FRAMES"]

#: The integration methods of :func:`integrate_angular_velocity`, each a step formula of :mod:`quatbook.formulas`.
METHODS = ("euler", "midpoint", "rk4", "exponential")
#: The frames an angular velocity can be given in.
FRAMES = ("world", "body")

_STEP_FORMULAS = {"euler": formulas.euler_step, "midpoint": formulas.midpoint_step, "rk4": formulas.rk4_step,
                  "exponential": formulas.exponential_step}
_STEPS = {method: guard(formula, quaternion("the orientation"), vector("omega"), scalar("dt"), option("body"),
                        option("normalize"), returns=Quaternion, what="the integrated orientation")
          for method, formula in _STEP_FORMULAS.items()}
_START = guard(formulas.normalized, direction("q0", "q0 is the zero quaternion, which is no orientation"),
               returns=Quaternion, what="q0 / |q0|")
_SAMPLES = guard(formulas.normalized, direction("q", "q holds the zero quaternion, which is no orientation"),
                 returns=Quaternion, what="q / |q|")
_VELOCITY = guard(formulas.step_angular_velocity, quaternion("q"), quaternion("q"), scalar("dt"), option("body"),
                  returns=VECTOR, what="the angular velocity",
                  undecided="angular_velocity needs the sign of q_k·q_(k+1) to take the shorter way")


def integrate_angular_velocity(q0, omega, dt, method: str = "exponential", frame: str = "world",
                               normalize: bool = True):
    """The orientations q₀, q₁, …, qₙ reached from q₀ by turning at the angular velocities ω₀, …, ωₙ₋₁.

    Each ωₖ is held over the k-th step, of length dt, and the step solves q̇ = ½ ω q (``frame="world"``)
    or q̇ = ½ q ω (``frame="body"``) by one of four methods. With Ω = ½ ωₖ dt (a pure quaternion) and
    the world frame (the body frame multiplies on the right instead):

    * ``"exponential"``: qₖ₊₁ = exp(Ω) qₖ, the exact solution for ω constant over the step (eq. 92):
      the turn by |ωₖ| dt about ω̂ₖ (eq. 88);
    * ``"euler"``: qₖ₊₁ = qₖ + dt q̇ₖ = (1 + Ω) qₖ, exp(Ω) cut after its first-order term;
    * ``"midpoint"``: the explicit midpoint rule with ωₖ held over the step, qₖ₊₁ = qₖ + dt q̇(qₖ + (dt/2) q̇ₖ)
      = (1 + Ω + Ω²/2) qₖ, exp(Ω) cut after its second-order term;
    * ``"rk4"``: the classic fourth-order Runge–Kutta step with ωₖ held over the step,
      (1 + Ω + Ω²/2 + Ω³/6 + Ω⁴/24) qₖ, cut after its fourth-order term.

    Only the exponential keeps |q| = 1: since Ω² = −|Ω|², one step multiplies |q|² by 1 + |Ω|² (euler),
    1 + |Ω|⁴/4 (midpoint) or 1 − |Ω|⁶/72 + |Ω|⁸/576 (rk4). With ``normalize`` (the default) each step
    ends with q/|q| (eq. 58); with ``normalize=False`` it does not, and |qₖ| − 1 is the method's drift off
    the unit sphere. Normalised, euler's step is the turn by 2 atan(|ωₖ| dt/2) about ω̂ₖ instead of |ωₖ| dt:
    its error in the orientation is then of second order, not first.

    Parameters
    ----------
    q0 : Quaternion or array_like (4,) or (..., 4)
        The starting orientation (any non-zero quaternion: it is normalised), or a batch of them.
    omega : array_like, shape (n, 3) or (n, ..., 3)
        The angular velocities, one per step (radians per unit time), in the frame ``frame``; a batch
        shape after the first axis broadcasts against q0's. Numbers or sympy expressions.
    dt : float, sympy expression, or array_like of shape (n,)
        The length of every step, or of each step; positive.
    method : {"exponential", "euler", "midpoint", "rk4"}
        The integrator.
    frame : {"world", "body"}
        Whether ω is given in the world (space) frame, q̇ = ½ ω q, or in the body frame, q̇ = ½ q ω.
    normalize : bool
        Whether each step ends with q/|q|. Every method works on exact input; there, normalize=False
        keeps the expressions plain (a normalised exact step carries √(sin² + cos²) factors along).

    Returns
    -------
    Quaternion or ndarray
        The n + 1 orientations q̂₀, q₁, …, qₙ, batch shape (n + 1, ...): a Quaternion, or an array
        (n + 1, ..., 4) if q0 was given as a plain array. float32 in, float32 out; exact in, exact out.
        With ω sampled from a smoothly varying angular velocity, every method's error is at least
        of second order in dt, even the exponential's: holding ω over a step ignores how its
        direction turns during the step (the coning error).

    Raises
    ------
    ValueError
        If method or frame is not one of those listed, omega does not have shape (n, ..., 3), dt is not
        positive or not one per step, q0 is zero, or a value is NaN or infinite (naming it, and its index).
    TypeError
        If a value is not a real number or sympy expression, normalize is not a bool, or exact dt
        leaves open whether it is positive.

    Examples
    --------
    A quarter turn about z in four steps of 0.5 at π/4 radians per unit time:

    >>> import math
    >>> q = integrate_angular_velocity(Quaternion(1, 0, 0, 0), [[0, 0, math.pi / 4]] * 4, 0.5)
    >>> q.shape
    (5,)
    >>> q[-1].isclose(Quaternion.from_axis_angle([0, 0, 1], math.pi / 2))
    True

    Euler's method, not normalised, leaves the unit sphere:

    >>> drifted = integrate_angular_velocity(Quaternion(1, 0, 0, 0), [[0, 0, 1.0]] * 10, 0.1, "euler", normalize=False)
    >>> round(drifted[-1].norm(), 6)
    1.012563
    """
    step = _STEPS[_choice(method, METHODS, "method")]
    body = _frame(frame)
    end = 1 if kinds.flag(normalize, "normalize") else 0
    start = _START(as_quaternion(q0, "q0"))
    n, batch = _steps(omega, start.shape)
    lengths = _step_lengths(dt, n) or [dt] * n
    qs = [start]
    k = 0
    try:
        for k in range(n):
            qs.append(step(qs[-1], omega[k], lengths[k], body, end))
    except (TypeError, ValueError, OverflowError) as error:
        raise type(error)(f"{error} (at step {k})") from None
    result = Quaternion.from_array(np.stack([np.broadcast_to(q.as_array(), batch + (4,)) for q in qs]))
    return result if isinstance(q0, Quaternion) else result.as_array()


def angular_velocity(q, dt, frame: str = "world"):
    """The angular velocities ω₀, …, ωₙ₋₁ that the exponential step needs between orientations sampled every dt.

    ωₖ = 2 log(q̂ₖ₊₁ q̂ₖ⁻¹)/dt in the world frame, 2 log(q̂ₖ⁻¹ q̂ₖ₊₁)/dt in the body frame (log as in
    eq. 93), the inverse of ``integrate_angular_velocity(..., method="exponential")``: it turns q̂ₖ
    into ±q̂ₖ₊₁ in the time dt at a constant rate. q and −q are one orientation (eq. 67), and of the two
    turns the shorter is taken, |ωₖ| dt ≤ π: a sign flip between samples gives no jump of 2π, and the
    integration of these ω reproduces the samples up to sign. Samples that turn by more than half a
    turn between them are read as the shorter turn the other way (the sampling is too coarse).

    Parameters
    ----------
    q : Quaternion or array_like, shape (n + 1, 4) or (n + 1, ..., 4)
        The orientations (non-zero; they are normalised), the first axis being time.
    dt : float, sympy expression, or array_like of shape (n,)
        The time between samples, or between each pair of samples; positive.
    frame : {"world", "body"}
        The frame of the angular velocities returned.

    Returns
    -------
    ndarray, shape (n, ..., 3)
        The angular velocities (an object array for exact input), float32 for float32 input.

    Raises
    ------
    ValueError
        If frame is not "world" or "body", q is not a sequence of quaternions, holds a zero quaternion, dt is not
        positive or not one per step, or a value is NaN or infinite.
    TypeError
        If a value is not a real number or sympy expression, or exact input leaves open the sign of
        q̂ₖ·q̂ₖ₊₁ (which of ±q̂ₖ₊₁ is nearer) or of dt.

    Examples
    --------
    A turn about z at 2 radians per unit time, with the sign of the second sample flipped:

    >>> q = Quaternion.from_axis_angle([0, 0, 1], [0.0, 0.2, 0.4]).as_array() * [[1], [-1], [1]]
    >>> angular_velocity(q, 0.1)[:, 2].round(12)
    array([2., 2.])
    """
    body = _frame(frame)
    samples = as_quaternion(q, "q")
    if len(samples.shape) < 1 or samples.shape[0] < 1:
        raise ValueError("q must be a sequence of orientations, shape (n + 1, 4) or (n + 1, ..., 4) with n ≥ 0; "
                         f"got batch shape {samples.shape}.")
    units = _SAMPLES(samples)  # refuses a zero sample by its index in q; unit, so that the products stay representable
    n = samples.shape[0] - 1
    lengths = dt if _step_lengths(dt, n) is None else _along_time(dt, n, len(samples.shape) - 1)
    return _VELOCITY(units[:-1], units[1:], lengths, body)


# ------------------------------------------------------------------ the arguments
def _choice(value, valid, what):
    """``value`` if it is one of the strings ``valid``; a ValueError naming ``what`` and listing them otherwise."""
    if isinstance(value, str) and value in valid:
        return value
    raise ValueError(f"{what} must be one of {', '.join(repr(v) for v in valid)}; got {value!r}.")


def _frame(frame) -> int:
    """1 for the body frame, 0 for the world frame (the configuration of the formulas)."""
    return 1 if _choice(frame, FRAMES, "frame") == "body" else 0


def _steps(omega, shape):
    """The number of steps n and the batch shape of the result, from omega (n, ..., 3) and q0's batch shape."""
    kind, (w,) = kinds.arguments((omega, "omega"))  # refuses what is not numbers, NaN and infinity, by index
    given = np.shape(w)
    if len(given) < 2 or given[-1] != 3:
        raise ValueError("omega must have shape (n, 3), one angular velocity per step (or (n, ..., 3) for a batch); "
                         f"got shape {given}.")
    return given[0], kinds.batch_shape([("q0", shape), ("omega", given[1:-1])])


def _step_lengths(dt, n):
    """None when dt is one length for every step, else the list of the n lengths; each checked positive, by name."""
    kind, (lengths,) = kinds.arguments((dt, "dt"))
    shape = np.shape(lengths)
    if shape not in ((), (n,)):
        raise ValueError(f"dt must be a positive number, or one step length per step, shape ({n},); got shape {shape}.")
    try:  # element by element, so that a sympy dt is asked too (numpy cannot take the truth of dt > 0 for a symbol)
        positive = np.asarray(kind.decide(_POSITIVE(lengths), "dt must be positive"), dtype=bool)
    except kinds.Undecidable as error:
        raise TypeError(f"{error} Give dt a sign, e.g. sympy.Symbol('dt', positive=True).") from None
    if not positive.all():
        where = f" at index {int(np.argmin(positive))}" if shape else ""
        raise ValueError(f"dt must be positive (the length of a step); got {np.asarray(lengths)[~positive][0]}{where}.")
    if not shape:
        return None
    if isinstance(dt, np.ndarray) and dt.dtype == np.float64:
        return dt.tolist()  # plain floats: the fast road for one quaternion
    return list(dt) if kinds.is_numpy(dt) else lengths.tolist()  # a list of numbers stays weak, as in numpy


#: v > 0 for each element of an array (or for one value), as Python objects: sympy's relations stay relations.
_POSITIVE = np.frompyfunc(lambda v: v > 0, 1, 1)


def _along_time(dt, n, batch_axes):
    """The n step lengths along the first axis, broadcast over a batch of ``batch_axes`` axes: a numpy array keeps
    its float type, a list stays a (nested) list of plain numbers, weak as in numpy."""
    if kinds.is_numpy(dt):
        return np.asarray(dt).reshape((n,) + (1,) * batch_axes)
    nested = list(dt)
    for _ in range(batch_axes):
        nested = [[v] for v in nested]
    return nested
