"""How accurate each integrator of quatbook.kinematics is on a coning motion, and how far it drifts off the unit sphere.

Run:   python3 benchmarks/kinematics_integrators.py                  (60 s of motion, dt = 0.1, 0.05, 0.01, 0.005, 0.001)
       python3 benchmarks/kinematics_integrators.py --duration 10 --dt 0.1 0.01

The motion is the textbook coning motion q(t) = exp(½ Ω t ẑ) exp(½ β x̂) exp(−½ Ω t ẑ): a tilt by β
whose axis turns about z at the rate Ω. Its world-frame angular velocity is, in closed form
(derived with sympy in tests/test_kinematics.py),

    ω(t) = Ω (−sin β sin Ωt, sin β cos Ωt, 1 − cos β).

Each step holds ω at its value in the middle of the step, and ``integrate_angular_velocity``
steps from q(0) with each method. The script prints, for each method and step size:

* the error at the end, ‖q_n − q(T)‖ (the nearer of ±q(T)), with ``normalize=True``;
* the angle of the turn from q_n to q(T) (``rotation_angle``), with ``normalize=True``;
* the drift |q_n| − 1 with ``normalize=False`` (euler and midpoint grow, rk4 sinks, the
  exponential keeps |q| = 1 to its rounding);
* the order measured from the errors of consecutive step sizes, log(e₁/e₂)/log(dt₁/dt₂).

A second table integrates a constant ω (whose exact answer is exp(½ ω T) q₀) without
normalising: there the orders are 1, 2 and 4, and the exponential is exact to rounding.

These are the figures the kinematics chapter computes in the book. Holding ω over a step
ignores how its direction turns within the step, so every method, the exponential too, is of
second order here (the coning error); euler not normalised is of first order.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from _machine import header
from quatbook import from_axis_angle, integrate_angular_velocity, rotation_angle
from quatbook.kinematics import METHODS


def coning(t, rate, tilt):
    """The exact orientation at the time t."""
    turn = from_axis_angle([0, 0, 1], rate * t)
    return turn * from_axis_angle([1, 0, 0], tilt) * turn.inverse()


def coning_omega(t, rate, tilt):
    """The world-frame angular velocity at the times t, shape (n, 3)."""
    return rate * np.stack([-np.sin(tilt) * np.sin(rate * t), np.sin(tilt) * np.cos(rate * t),
                            (1 - np.cos(tilt)) * np.ones_like(t)], axis=-1)


def run(duration, steps, rate, tilt):
    exact = coning(duration, rate, tilt)
    start = coning(0.0, rate, tilt)
    rows = []
    for method in METHODS:
        previous = None
        for dt in steps:
            n = round(duration / dt)
            dt = duration / n
            omega = coning_omega((np.arange(n) + 0.5) * dt, rate, tilt)
            began = time.perf_counter()
            q = integrate_angular_velocity(start, omega, dt, method)[-1]
            seconds = time.perf_counter() - began
            drifted = integrate_angular_velocity(start, omega, dt, method, normalize=False)[-1]
            a, e = q.as_array(), exact.as_array()
            error = min(np.linalg.norm(a - e), np.linalg.norm(a + e))
            order = "" if previous is None else f"{math.log(previous[1] / error) / math.log(previous[0] / dt):6.2f}"
            rows.append((method, dt, n, error, rotation_angle(q, exact), drifted.norm() - 1, order, seconds))
            previous = (dt, error)
    return rows


def constant(duration, steps, omega):
    """The error at the end of a turn at a constant ω (exact answer exp(½ ω T) q₀), not normalised, and its order."""
    start = from_axis_angle([1, 1, 0], 0.3)
    exact = from_axis_angle(omega, np.linalg.norm(omega) * duration) * start
    rows = []
    for method in METHODS:
        previous = None
        for dt in steps:
            n = round(duration / dt)
            dt = duration / n
            q = integrate_angular_velocity(start, np.tile(omega, (n, 1)), dt, method, normalize=False)[-1]
            error = float(np.linalg.norm(q.as_array() - exact.as_array()))
            order = "" if previous is None or error < 1e-13 else \
                f"{math.log(previous[1] / error) / math.log(previous[0] / dt):6.2f}"
            rows.append((method, dt, error, order))
            previous = (dt, error)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--duration", type=float, default=60.0, help="the time integrated over (default 60)")
    parser.add_argument("--dt", type=float, nargs="+", default=[0.1, 0.05, 0.01, 0.005, 0.001], help="the step sizes")
    parser.add_argument("--rate", type=float, default=2.0, help="the coning rate Ω in rad per unit time (default 2)")
    parser.add_argument("--tilt", type=float, default=0.3, help="the coning half-angle β in radians (default 0.3)")
    args = parser.parse_args()
    print(header("quatbook.kinematics: integrators on a coning motion",
                 {"motion": f"coning, Ω = {args.rate} rad/s, β = {args.tilt} rad, over {args.duration} s, "
                            "ω sampled at mid-step"}))
    print()
    print(f"{'method':<12} {'dt':>7} {'steps':>7} {'error ‖q−q(T)‖':>15} {'angle (rad)':>12} "
          f"{'drift |q|−1':>12} {'order':>6} {'time (s)':>9}")
    print(f"{'':<12} {'':>7} {'':>7} {'normalised':>15} {'normalised':>12} {'not normalised':>12}")
    for method, dt, n, error, angle, drift, order, seconds in run(args.duration, args.dt, args.rate, args.tilt):
        print(f"{method:<12} {dt:7.4g} {n:7d} {error:15.3e} {angle:12.3e} {drift:12.3e} {order:>6} {seconds:9.2f}")
    omega = np.array([0.4, -1.0, 0.7])
    print()
    print(f"constant ω = {omega.tolist()} rad/s over 2 s from q₀ = exp(0.15 (x̂ + ŷ)/√2), not normalised: "
          "the orders 1, 2, 4 (the exponential exact)")
    print(f"{'method':<12} {'dt':>7} {'error ‖q−q(T)‖':>15} {'order':>6}")
    for method, dt, error, order in constant(2.0, [0.1, 0.05, 0.025], omega):
        print(f"{method:<12} {dt:7.4g} {error:15.3e} {order:>6}")


if __name__ == "__main__":
    main()
