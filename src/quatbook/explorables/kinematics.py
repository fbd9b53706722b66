"""The explorable of kinematics (angular velocity), and its readout computed by the Python core.

:class:`SpinExplorable`: a body turning from q₀ = 1 at a constant angular velocity ω (world frame),
so that its orientation is exactly q(t) = exp(½ ω t) (eq. 92), beside what three integrators of
q̇ = ½ ω q make of it with the step dt (:func:`quatbook.integrate_angular_velocity`, not normalised):
Euler's, the midpoint rule's and RK4's. The left scene is space (ω, the body turned by the exact q,
and the body's x axis under each method); the right scene is the projected 3-sphere (``s3_view.js``),
with the exact path of q and each method's points q̂ₖ. The page computes with the same step formulas,
compiled (:mod:`quatbook.formulas`: ``exponential_step``, ``euler_step``, ``midpoint_step``, ``rk4_step``).
"""

from __future__ import annotations

import math

import numpy as np
import traitlets

from .. import Quaternion, integrate_angular_velocity, rotation_angle
from ..plots import hypersphere as drawings
from .base import Explorable, turned_object, vector_in_picture
from .plane import decimal
from .space import quaternion_text, vector_text

__all__ = ["SpinExplorable", "DT_CHOICES", "T_MAX", "METHOD_NAMES", "steps_to"]

#: The longest time the figure runs, in seconds (a whole number of steps for every dt).
T_MAX = 10.0
#: The integrators' steps the reader chooses from, in seconds.
DT_CHOICES = (0.05, 0.1, 0.25, 0.5)
#: The methods drawn beside the exact turn, as the core names them, and as the readout does.
METHOD_NAMES = {"euler": "Euler", "midpoint": "midpoint", "rk4": "RK4"}
#: Above this turn per step (|ω| dt, radians) the notes call the step too coarse.
COARSE = 1.0


def steps_to(t: float, dt: float) -> int:
    """The number of steps of length dt nearest t (a tie goes up): the page's twin, floor(t/dt + ½)."""
    return math.floor(t / dt + 0.5 + 1e-9)


def _time(self, proposal):
    t = proposal["value"]
    if not 0 <= t <= T_MAX:  # NaN fails too
        raise ValueError(f"t must be a time in [0, {T_MAX:g}] seconds; got {t!r}.")
    return t


class SpinExplorable(Explorable):
    """Kinematics: q(t) = exp(½ ω t) for a constant ω (eq. 92), beside Euler, midpoint and RK4 steps of q̇ = ½ ω q."""

    figure = "spin"
    parts = ("s3_view",)
    #: The largest |ω| (radians per second): the left scene's extent, in which ω is drawn.
    limit = 2.5
    omega = traitlets.List([0.4, 0.3, 1.2], help="the angular velocity ω in the world frame, radians per second").tag(sync=True)
    t = traitlets.Float(6.0, help=f"the time in seconds, from 0 to {T_MAX:g}").tag(sync=True)
    dt = traitlets.Float(0.5, help=f"the integrators' step in seconds, one of {', '.join(map(str, DT_CHOICES))}").tag(sync=True)
    _t = traitlets.validate("t")(_time)

    @classmethod
    def constants(cls) -> dict:
        return {"LIMIT": cls.limit, "SHOWN": drawings.SHOWN, "AT_INFINITY": drawings.AT_INFINITY, "T_MAX": T_MAX,
                "DT_CHOICES": list(DT_CHOICES), "COARSE": COARSE, **turned_object(0.8)}

    @traitlets.validate("omega")
    def _omega(self, proposal):
        omega = vector_in_picture(proposal, math.inf)  # three finite numbers, or an error that names omega
        speed = math.hypot(*omega)
        if speed > self.limit:
            raise ValueError(f"omega = {omega} is too fast for the scene: |ω| = {speed:.3g} rad/s, "
                             f"and it must be at most {self.limit:g} rad/s.")
        return omega

    @traitlets.validate("dt")
    def _dt(self, proposal):
        dt = proposal["value"]
        if dt not in DT_CHOICES:
            raise ValueError(f"dt must be one of {', '.join(map(str, DT_CHOICES))} seconds; got {dt!r}.")
        return dt

    def exact(self, t: float) -> Quaternion:
        """q(t) = exp(½ ω t) (eq. 92), from q₀ = 1."""
        return Quaternion(0.0, *(c * t / 2 for c in self.omega)).exp()

    def methods(self) -> dict[str, Quaternion]:
        """Each method's q at its last step (the step nearest t), not normalised."""
        n = steps_to(self.t, self.dt)
        omegas = np.tile(np.asarray(self.omega, dtype=float), (n, 1))
        return {method: integrate_angular_velocity(Quaternion(1.0, 0.0, 0.0, 0.0), omegas, self.dt, method, normalize=False)[-1]
                for method in METHOD_NAMES} if n else {method: Quaternion(1.0, 0.0, 0.0, 0.0) for method in METHOD_NAMES}

    def describe(self) -> list[str]:
        n = steps_to(self.t, self.dt)
        exact = self.exact(n * self.dt)
        lines = [f"ω = {vector_text(self.omega)} rad/s, |ω| = {decimal(math.hypot(*self.omega))} rad/s",
                 f"t = {decimal(self.t, 2)} s: q(t) = exp(½ ω t) = {quaternion_text(self.exact(self.t).components)}",
                 f"dt = {decimal(self.dt, 2)} s: n = {n} {'step' if n == 1 else 'steps'}, to n dt = {decimal(n * self.dt, 2)} s"]
        for method, q in self.methods().items():
            error = math.degrees(float(rotation_angle(q.normalized(), exact)))
            lines.append(f"{METHOD_NAMES[method]}: qₙ = {quaternion_text(q.components)}, "
                         f"off by {decimal(error, 2)}°, |qₙ| − 1 = {decimal(float(q.norm()) - 1)}")
        return lines
