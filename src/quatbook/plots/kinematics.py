"""Figures and data for kinematics (beyond the article): a coning motion, its integration, a gyroscope.

The motion is the textbook **coning motion** q(t) = exp(½νt ẑ) exp(½κ x̂) exp(−½νt ẑ): the body is
tilted by κ about an axis that itself turns about z at the rate ν, so its own z axis sweeps a cone.
Its angular velocity has a closed form (chapter 11 derives it with sympy from q(t)):

    ω_world(t) = ν (−sin κ sin νt, sin κ cos νt, 1 − cos κ),
    ω_body(t)  = ν (−sin κ sin νt, sin κ cos νt, −(1 − cos κ)).

Every orientation is computed by the core (:func:`~quatbook.from_axis_angle`,
:func:`~quatbook.integrate_angular_velocity`, :func:`~quatbook.rotation_angle`); this module
samples and draws them.
"""

from __future__ import annotations

import numpy as np

from quatbook import from_axis_angle, integrate_angular_velocity, rotation_angle
from quatbook import kinematics as core_kinematics

from .style import SMALLEST_PT, WIDTH

#: The coning motion's rate ν (radians per second) and tilt κ (radians).
CONING_RATE, CONING_TILT = 2.0, 0.3
#: The integration methods, in the core's order.
METHODS = core_kinematics.METHODS
#: The line style of each method in the figures.
STYLES = {"euler": ":", "midpoint": "--", "rk4": "-.", "exponential": "-"}


def coning_orientation(t):
    """q(t) = exp(½νt ẑ) exp(½κ x̂) exp(−½νt ẑ), for t a number or an array of times (seconds)."""
    t = np.asarray(t, dtype=float)
    z = [0.0, 0.0, 1.0]
    return from_axis_angle(z, CONING_RATE * t) * from_axis_angle([1.0, 0.0, 0.0], CONING_TILT) * from_axis_angle(z, -CONING_RATE * t)


def coning_rate(t, frame: str = "body"):
    """The coning motion's angular velocity at the times t, shape (..., 3), in the body or the world frame."""
    t = np.asarray(t, dtype=float)[..., None]
    sign = -1.0 if frame == "body" else 1.0
    return CONING_RATE * np.concatenate([-np.sin(CONING_TILT) * np.sin(CONING_RATE * t),
                                         np.sin(CONING_TILT) * np.cos(CONING_RATE * t),
                                         sign * (1 - np.cos(CONING_TILT)) * np.ones_like(t)], axis=-1)


def integrate_coning(dt: float, duration: float, method: str, rates=None, normalize: bool = True):
    """Each method's orientations every dt for the coning motion, from body rates held over each step
    (by default the exact rates at the middle of each step), and the true orientations at the same times."""
    n = int(round(duration / dt))
    times = np.arange(n + 1) * dt
    rates = coning_rate(times[:-1] + dt / 2) if rates is None else rates
    q = integrate_angular_velocity(coning_orientation(0.0), rates, dt, method, frame="body", normalize=normalize)
    return times, q, coning_orientation(times)


def integrator_table(steps=(0.1, 0.01), duration: float = 60.0) -> list[dict]:
    """For each step and method: the angle (degrees) between the integrated and the true orientation at
    the end (normalised steps), and the drift |q| − 1 at the end without normalising."""
    rows = []
    for dt in steps:
        for method in METHODS:
            _, q, truth = integrate_coning(dt, duration, method)
            _, drifting, _ = integrate_coning(dt, duration, method, normalize=False)
            rows.append({"dt": dt, "method": method, "error": float(np.degrees(rotation_angle(q[-1], truth[-1]))),
                         "drift": float(drifting[-1].norm() - 1)})
    return rows


def plot_integrators(dt: float = 0.1, duration: float = 60.0, fig=None):
    """Top: each method's angle error against time (log scale); below: its drift |q| − 1 without normalising."""
    import matplotlib.pyplot as plt

    fig = fig or plt.figure(figsize=(WIDTH, 5.6), layout="constrained")
    top, bottom = fig.subplots(2, 1, sharex=True)
    for method in METHODS:
        times, q, truth = integrate_coning(dt, duration, method)
        _, drifting, _ = integrate_coning(dt, duration, method, normalize=False)
        error = np.degrees(rotation_angle(q, truth))
        top.semilogy(times[1:], np.maximum(error[1:], 1e-12), STYLES[method], lw=2, label=method)
        bottom.semilogy(times[1:], np.maximum(np.abs(drifting.norm()[1:] - 1), 1e-16), STYLES[method], lw=2, label=method)
    top.set_ylabel("angle error (°)")
    top.set_title(f"coning motion, dt = {dt} s: error")
    top.legend(fontsize=SMALLEST_PT, ncols=2)
    bottom.set_xlabel("time (s)")
    bottom.set_ylabel("| |q| − 1 |")
    bottom.set_title("drift off the unit sphere, not normalised")
    return fig


def gyroscope_readings(dt: float = 0.01, duration: float = 60.0, bias=(0.05, -0.03, 0.02), noise: float = 0.01,
                       seed: int = 2026):
    """Simulated gyroscope readings of the coning motion, in the body frame (radians per second).

    Each reading is the true rate at the middle of its step, plus a constant ``bias`` (degrees per
    second, per axis) and white noise whose standard deviation over one step is ``noise`` (degrees per
    second) / √dt, from a seeded generator, so the same seed gives the same readings.
    """
    n = int(round(duration / dt))
    rates = coning_rate((np.arange(n) + 0.5) * dt)
    rng = np.random.default_rng(seed)
    return rates + np.radians(bias) + np.radians(noise) / np.sqrt(dt) * rng.standard_normal((n, 3))


def plot_gyroscope(dt: float = 0.01, duration: float = 60.0, fig=None):
    """The angle error of the exponential and the euler step from the gyroscope's readings: exact rates,
    noise only, and bias with noise."""
    import matplotlib.pyplot as plt

    fig = fig or plt.figure(figsize=(WIDTH, 3.4), layout="constrained")
    axes = fig.subplots()
    cases = {"exact rates": gyroscope_readings(dt, duration, bias=(0, 0, 0), noise=0),
             "noise": gyroscope_readings(dt, duration, bias=(0, 0, 0)),
             "bias and noise": gyroscope_readings(dt, duration)}
    for (name, rates), colour in zip(cases.items(), ("tab:green", "tab:blue", "tab:orange")):
        for method in ("exponential", "euler"):
            times, q, truth = integrate_coning(dt, duration, method, rates=rates)
            axes.plot(times, np.degrees(rotation_angle(q, truth)), STYLES[method], color=colour, lw=2,
                      label=f"{name}, {method}")
    axes.set_xlabel("time (s)")
    axes.set_ylabel("angle error (°)")
    axes.set_title("integrating a gyroscope for a minute")
    axes.legend(fontsize=SMALLEST_PT)
    return fig
