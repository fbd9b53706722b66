"""kinematics: integrating angular velocity into orientations, and back (issue 26, part 2).

Closed forms first (a constant ω, and a coning motion whose ω is derived with sympy from the
exact q(t)), then the two frames, the round trips, scipy as an oracle, every kind of value, the
errors, the edges and the drift off the unit sphere.
"""

import math

import numpy as np
import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, RotationSpline

from conftest import random_unit
from quatbook import Quaternion, allclose, angular_velocity, from_axis_angle, integrate_angular_velocity
from quatbook.kinematics import FRAMES, METHODS
from tolerances import CHAIN, EPS32, FLOAT32, ORDER_RATIO, PEERS, WELL_CONDITIONED

#: One constant angular velocity and a starting orientation that is not the identity.
OMEGA = np.array([0.4, -1.0, 0.7])
Q0 = from_axis_angle([1, 1, 0], 0.3)
#: The coning motion q(t) = exp(½ Ω t ẑ) exp(½ β x̂) exp(−½ Ω t ẑ): the axis of a tilt by β turns about z at the rate Ω.
CONING_RATE, CONING_ANGLE = 2.0, 0.3
#: The order of each method, not normalised (then the norm's error counts), and normalised.
ORDERS = {"euler": 1, "midpoint": 2, "rk4": 4}
ORDERS_NORMALISED = {"euler": 2, "midpoint": 2, "rk4": 4}


def constant_turn(t, q0=Q0, omega=OMEGA):
    """exp(½ ω t) q₀: the exact orientation after turning at the constant world ω for the time t."""
    return from_axis_angle(omega, np.linalg.norm(omega) * t) * q0


def coning(t):
    """The coning motion's exact orientation at the times t."""
    turn = from_axis_angle([0, 0, 1], CONING_RATE * np.asarray(t, dtype=float))
    return turn * from_axis_angle([1, 0, 0], CONING_ANGLE) * turn.inverse()


def coning_omega(t, frame="world"):
    """The coning motion's angular velocity, derived in test_coning_angular_velocity_is_derived_exactly:
    Ω (−sin β sin Ωt, sin β cos Ωt, ±(1 − cos β)), + in the world frame and − in the body frame."""
    t = np.asarray(t, dtype=float)
    rate, beta = CONING_RATE, CONING_ANGLE
    along_z = 1 if frame == "world" else -1
    return rate * np.stack([-np.sin(beta) * np.sin(rate * t), np.sin(beta) * np.cos(rate * t),
                            along_z * (1 - np.cos(beta)) * np.ones_like(t)], axis=-1)


def distance(p, q):
    """|p − q| as 4-vectors (the drift off the unit sphere counts), the nearer of ±q (one rotation)."""
    p, q = np.asarray(p.as_array(), dtype=float), np.asarray(q.as_array(), dtype=float)
    return float(min(np.linalg.norm(p - q), np.linalg.norm(p + q)))


def ratios(errors):
    return np.array(errors[:-1]) / np.array(errors[1:])


# ================================================================ closed forms
def test_the_exponential_method_is_exact_for_a_constant_omega():
    for frame in FRAMES:
        n, dt = 200, 0.01
        q = integrate_angular_velocity(Q0, np.tile(OMEGA, (n, 1)), dt, frame=frame)
        omega = OMEGA if frame == "world" else Q0.rotate(OMEGA)  # ω_world = q₀ ω_body q₀⁻¹, constant for a fixed axis
        expected = constant_turn(np.arange(n + 1) * dt, omega=omega)
        assert np.abs(q.as_array() - expected.as_array()).max() <= n * WELL_CONDITIONED


@pytest.mark.parametrize("normalize", [False, True], ids=["not-normalised", "normalised"])
@pytest.mark.parametrize("method", list(ORDERS))
def test_each_method_converges_with_its_order_for_a_constant_omega(method, normalize):
    """Halving dt divides the error at t = 2 by 2ᵖ. Normalised, euler's step is a turn by 2 atan(|ω|dt/2)
    instead of |ω|dt about the right axis, an error of third order per step: euler becomes second order."""
    errors = []
    for n in (20, 40, 80):
        q = integrate_angular_velocity(Q0, np.tile(OMEGA, (n, 1)), 2.0 / n, method, normalize=normalize)
        errors.append(distance(q[-1], constant_turn(2.0)))
    order = (ORDERS_NORMALISED if normalize else ORDERS)[method]
    assert np.allclose(ratios(errors), 2 ** order, rtol=ORDER_RATIO, atol=0), (errors, ratios(errors))


def test_normalised_euler_turns_by_twice_the_arctangent():
    """(1 + Ω)/|1 + Ω| = [cos φ, sin φ ω̂] with tan φ = |Ω| = |ω| dt/2: a turn by 2 atan(|ω| dt/2) about ω̂."""
    dt = 0.5
    q = integrate_angular_velocity(Q0, [OMEGA], dt, "euler")
    expected = from_axis_angle(OMEGA, 2 * math.atan(np.linalg.norm(OMEGA) * dt / 2)) * Q0
    assert np.abs(q[-1].as_array() - expected.as_array()).max() <= WELL_CONDITIONED


def test_coning_angular_velocity_is_derived_exactly():
    """ω = 2 q̇ q⁻¹ (world) and 2 q⁻¹ q̇ (body) of q(t) = exp(½Ωt ẑ) exp(½β x̂) exp(−½Ωt ẑ), by sympy on quatbook's
    own exact quaternions: the closed forms of coning_omega."""
    t, rate, beta = sympy.symbols("t Omega beta", real=True)
    turn = Quaternion(sympy.cos(rate * t / 2), 0, 0, sympy.sin(rate * t / 2))
    tilt = Quaternion(sympy.cos(beta / 2), sympy.sin(beta / 2), 0, 0)
    q = turn * tilt * turn.conjugate()  # unit quaternions (cos² + sin² = 1): each inverse is the conjugate
    q_dot = Quaternion(*(sympy.diff(c, t) for c in q.components))
    world = [rate * -sympy.sin(beta) * sympy.sin(rate * t), rate * sympy.sin(beta) * sympy.cos(rate * t),
             rate * (1 - sympy.cos(beta))]
    body = world[:2] + [-world[2]]
    for product, expected in ((2 * q_dot * q.conjugate(), world), (2 * q.conjugate() * q_dot, body)):
        assert sympy.simplify(product.scalar) == 0
        for component, value in zip(product.vector, expected):
            assert sympy.simplify(sympy.expand(sympy.expand_trig(sympy.simplify(component) - value))) == 0


@pytest.mark.parametrize("frame", FRAMES)
@pytest.mark.parametrize("method", METHODS)
def test_coning_sampled_at_mid_steps_converges_with_order_two(method, frame):
    """ω held over each step ignores how its direction turns within the step: every method, the exponential
    too, is limited to second order (euler not normalised: first, by its drift off the sphere)."""
    expected = coning(6.0)
    for normalize in (True, False) if method == "euler" else (True,):
        errors = []
        for n in (300, 600, 1200):
            dt = 6.0 / n
            omega = coning_omega((np.arange(n) + 0.5) * dt, frame)
            q = integrate_angular_velocity(coning(0.0), omega, dt, method, frame, normalize=normalize)
            errors.append(distance(q[-1], expected))
        order = 2 if normalize else 1
        assert np.allclose(ratios(errors), 2 ** order, rtol=ORDER_RATIO, atol=0), (normalize, errors, ratios(errors))
        assert errors[-1] < (1e-4 if normalize else 1e-2)


def test_one_step_is_the_cut_exponential_series_exactly():
    """Not normalised, one step of euler, midpoint and rk4 is (1 + Ω + … + Ωᵖ/p!) q₀ with Ω = ½ ω dt: the
    exponential's series cut after its term of the method's order, proved by sympy for symbolic ω and dt."""
    wx, wy, wz = sympy.symbols("omega_x omega_y omega_z", real=True)
    dt = sympy.Symbol("dt", positive=True)
    q0 = Quaternion(sympy.Rational(1, 2), sympy.Rational(1, 2), sympy.Rational(-1, 2), sympy.Rational(1, 2))
    half = Quaternion(0, wx * dt / 2, wy * dt / 2, wz * dt / 2)
    one = Quaternion(sympy.Integer(1), 0, 0, 0)
    for method, order in ORDERS.items():
        for frame in FRAMES:
            series, term = one, one
            for p in range(1, order + 1):
                term = term * half / p
                series = series + term
            expected = series * q0 if frame == "world" else q0 * series
            q = integrate_angular_velocity(q0, [[wx, wy, wz]], dt, method, frame, normalize=False)
            assert q.is_symbolic and q.shape == (2,)
            assert all(sympy.expand(a - b) == 0 for a, b in zip(q[1].components, expected.components)), (method, frame)


@pytest.mark.parametrize("method", list(ORDERS))
def test_the_drift_off_the_unit_sphere_is_measurable_and_has_its_closed_form(method):
    """Not normalised, each step multiplies |q|² by 1 + a² (euler), 1 + a⁴/4 (midpoint) or 1 − a⁶/72 + a⁸/576
    (rk4), with a = |ω| dt/2: euler and midpoint grow off the sphere, rk4 sinks inside it."""
    n, dt = 600, 0.1  # 60 time units
    a = np.linalg.norm(OMEGA) * dt / 2
    factor = {"euler": 1 + a ** 2, "midpoint": 1 + a ** 4 / 4, "rk4": 1 - a ** 6 / 72 + a ** 8 / 576}[method]
    q = integrate_angular_velocity(Q0, np.tile(OMEGA, (n, 1)), dt, method, normalize=False)
    norms = np.asarray(q.norm())
    assert np.allclose(norms, factor ** (np.arange(n + 1) / 2), rtol=n * CHAIN, atol=0)
    drift = norms[-1] - 1
    if method == "rk4":
        assert -1e-3 < drift < -1e-7 and np.all(np.diff(norms) < 0)
    else:
        assert drift > 1e-4 and np.all(np.diff(norms) > 0)
    assert abs(np.asarray(integrate_angular_velocity(Q0, np.tile(OMEGA, (n, 1)), dt, normalize=False).norm())[-1] - 1) \
        <= n * WELL_CONDITIONED  # the exponential keeps |q| = 1, to its rounding
    assert np.allclose(integrate_angular_velocity(Q0, np.tile(OMEGA, (n, 1)), dt, method).norm(), 1, rtol=0,
                       atol=WELL_CONDITIONED)


# ================================================================ the two frames
@pytest.mark.parametrize("normalize", [True, False])
@pytest.mark.parametrize("method", METHODS)
def test_body_omega_is_the_world_omega_seen_from_the_body(method, normalize):
    """ω_body = q⁻¹ ω_world q at the start of each step gives the same orientations (ω q = q (q⁻¹ ω q)), for every method."""
    rng = np.random.default_rng(4)
    world = rng.normal(size=(30, 3))
    dt = 0.05
    q = integrate_angular_velocity(Q0, world, dt, method, "world", normalize)
    body = q[:-1].conjugate().rotate(world)  # rotate normalises: q̂* ω q̂ = q⁻¹ ω q
    again = integrate_angular_velocity(Q0, body, dt, method, "body", normalize)
    assert np.abs(again.as_array() - q.as_array()).max() <= 30 * CHAIN


def test_angular_velocity_of_the_coning_motion_in_both_frames():
    """From samples of the exact q(t), every dt: the closed forms at the middle of each step, to O(dt²)."""
    t = np.linspace(0, 1, 101)
    q = coning(t)
    for frame in FRAMES:
        assert np.allclose(angular_velocity(q, 0.01, frame), coning_omega(t[:-1] + 0.005, frame), rtol=0, atol=1e-4)
    world = angular_velocity(q, 0.01)
    body = q[:-1].conjugate().rotate(world)  # the world's ω seen from the body at the start of the step
    assert np.allclose(angular_velocity(q, 0.01, frame="body"), body, rtol=0, atol=CHAIN / 0.01)


# ================================================================ round trips
@pytest.mark.parametrize("frame", FRAMES)
def test_angular_velocity_inverts_the_exponential_integration(frame):
    rng = np.random.default_rng(5)
    omega, dt = rng.normal(size=(50, 3)) * 3, 0.1  # |ω| dt < π on every step
    q = integrate_angular_velocity(Q0, omega, dt, frame=frame)
    assert np.abs(angular_velocity(q, dt, frame) - omega).max() <= 50 * CHAIN / dt


@pytest.mark.parametrize("frame", FRAMES)
def test_integration_reproduces_sampled_orientations_up_to_sign(frame):
    q = random_unit((40,), seed=6).as_array()
    signs = np.where(np.random.default_rng(7).random(40) < 0.5, -1.0, 1.0)[:, None]
    flipped = q * signs
    dt = np.random.default_rng(8).uniform(0.05, 0.2, size=39)
    omega = angular_velocity(flipped, dt, frame)
    assert np.allclose(omega, angular_velocity(q, dt, frame), rtol=0, atol=CHAIN / dt.min())  # the signs change nothing
    assert np.all(np.linalg.norm(omega, axis=-1) * dt <= math.pi + CHAIN)  # the shorter way: no 2π jump
    again = integrate_angular_velocity(flipped[0], omega, dt, frame=frame)
    assert allclose(again, q, atol=40 * CHAIN, rotation=True)


def test_a_sign_flip_between_samples_gives_no_jump():
    q = from_axis_angle([0, 0, 1], np.linspace(0, 1, 11)).as_array()
    q[5:] *= -1
    omega = angular_velocity(q, 0.1)
    assert np.allclose(omega, [0, 0, 1], rtol=0, atol=1e-13)


@given(st.lists(st.floats(min_value=-10, max_value=10), min_size=3, max_size=3),
       st.floats(min_value=1e-3, max_value=0.15), st.sampled_from(FRAMES))
def test_round_trip_property(omega, dt, frame):
    """For any ω with |ω| dt < π: integrating three exponential steps and reading the velocities back gives ω."""
    steps = np.tile(omega, (3, 1))
    q = integrate_angular_velocity(Q0, steps, dt, frame=frame)
    assert np.allclose(q.norm(), 1, rtol=0, atol=WELL_CONDITIONED)
    assert np.abs(angular_velocity(q, dt, frame) - steps).max() <= CHAIN / dt


# ================================================================ scipy as an oracle (scalar last)
def scipy_rotations(q):
    return Rotation.from_quat(np.asarray(q.as_array() if isinstance(q, Quaternion) else q), scalar_first=True)


def test_exponential_steps_agree_with_scipys_rotation_vectors():
    """exp(½ ω dt) is Rotation.from_rotvec(ω dt); scipy's r₁ * r₂ is the product q₁ q₂ (r₂ first, then r₁)."""
    rng = np.random.default_rng(9)
    omega, dt = rng.normal(size=(100, 3)), 0.05
    for frame in FRAMES:
        r = scipy_rotations(Q0)
        theirs = [r]
        for w in omega:
            turn = Rotation.from_rotvec(w * dt)
            r = turn * r if frame == "world" else r * turn
            theirs.append(r)
        ours = integrate_angular_velocity(Q0, omega, dt, frame=frame)
        expected = Quaternion.from_array(np.stack([t.as_quat(scalar_first=True) for t in theirs]))
        assert allclose(ours, expected, atol=100 * PEERS, rotation=True)


def test_angular_velocity_agrees_with_scipys_relative_rotation_vectors():
    """World: (r_(k+1) r_k⁻¹).as_rotvec()/dt; body: (r_k⁻¹ r_(k+1)).as_rotvec()/dt (both the shorter turn)."""
    q = random_unit((200,), seed=10)
    r = scipy_rotations(q)
    dt = 0.1
    world = (r[1:] * r[:-1].inv()).as_rotvec() / dt
    body = (r[:-1].inv() * r[1:]).as_rotvec() / dt
    assert np.abs(angular_velocity(q, dt) - world).max() <= PEERS * math.pi / dt
    assert np.abs(angular_velocity(q, dt, frame="body") - body).max() <= PEERS * math.pi / dt


def test_rotation_splines_angular_rate_is_the_body_frame_velocity():
    """Checked, not assumed: for a turn at a constant body ω from q₀ ≠ 1 (whose world ω = q₀ ω q₀⁻¹ is constant
    too, and different), RotationSpline's angular rate at the samples is the body ω, to rounding."""
    body = np.array([0.3, -0.5, 0.8])
    dt = 0.05
    q = integrate_angular_velocity(Q0, np.tile(body, (40, 1)), dt, frame="body")
    rate = RotationSpline(np.arange(41) * dt, scipy_rotations(q))(np.arange(41) * dt, 1)
    assert np.abs(rate - body).max() <= 40 * CHAIN
    assert np.abs(rate - Q0.rotate(body)).max() > 0.1  # not the world ω
    assert np.abs(angular_velocity(q, dt, frame="body") - rate[:-1]).max() <= 40 * CHAIN
    # on the coning motion the spline's rate is the body ω, to the spline's own error (its world ω is the opposite)
    t = np.linspace(0, 2, 401)
    rate = RotationSpline(t, scipy_rotations(coning(t)))(t[1:-1], 1)
    assert np.abs(rate - coning_omega(t[1:-1], "body")).max() < 1e-3 < np.abs(rate - coning_omega(t[1:-1])).max()


# ================================================================ every kind
def test_float32_in_float32_out():
    q0 = Quaternion.from_array(Q0.as_array().astype(np.float32))
    omega = np.tile(OMEGA, (20, 1)).astype(np.float32)
    for method in METHODS:
        q = integrate_angular_velocity(q0, omega, np.float32(0.1), method)
        assert q.dtype == np.float32 and q.shape == (21,)
        reference = integrate_angular_velocity(Q0, np.tile(OMEGA, (20, 1)), 0.1, method)
        assert np.abs(q.as_array() - reference.as_array()).max() <= 20 * FLOAT32
    assert integrate_angular_velocity(q0, omega.tolist(), 0.1).dtype == np.float32  # lists and floats are weak
    assert integrate_angular_velocity(q0, omega.astype(np.float64), 0.1).dtype == np.float64  # as numpy would
    w = angular_velocity(q, np.float32(0.1))
    assert w.dtype == np.float32 and w.shape == (20, 3)
    assert np.abs(w - OMEGA).max() <= 20 * EPS32 * 16 / 0.1
    assert angular_velocity(q, [0.1] * 20).dtype == np.float32


def test_a_batch_of_starting_orientations():
    q0 = random_unit((5,), seed=11)
    omega = np.random.default_rng(12).normal(size=(10, 5, 3))
    q = integrate_angular_velocity(q0, omega, 0.1, "rk4")
    assert q.shape == (11, 5)
    for m in range(5):
        one = integrate_angular_velocity(q0[m], omega[:, m], 0.1, "rk4")
        assert np.abs(q[:, m].as_array() - one.as_array()).max() <= WELL_CONDITIONED
    assert np.abs(angular_velocity(q, 0.1, "world") - angular_velocity(q, [0.1] * 10)).max() == 0
    assert angular_velocity(q, np.full(10, 0.1)).shape == (10, 5, 3)
    same = integrate_angular_velocity(q0, omega[:, 0], 0.1)  # one ω for every starting orientation
    assert same.shape == (11, 5)
    spread = integrate_angular_velocity(Q0, omega, 0.1)  # one q0, a batch of ω
    assert spread.shape == (11, 5)


def test_plain_arrays_in_arrays_out_and_lists():
    q = integrate_angular_velocity([1, 0, 0, 0], [[0, 0, 1]] * 3, 0.5)
    assert isinstance(q, np.ndarray) and q.shape == (4, 4)
    assert np.allclose(q[-1], [math.cos(0.75), 0, 0, math.sin(0.75)])
    assert np.allclose(angular_velocity(q.tolist(), 0.5), [[0, 0, 1]] * 3)


def test_per_step_lengths():
    dt = np.array([0.1, 0.2, 0.05, 0.3])
    q = integrate_angular_velocity(Q0, np.tile(OMEGA, (4, 1)), dt)
    assert allclose(q, constant_turn(np.concatenate([[0], np.cumsum(dt)])), atol=4 * WELL_CONDITIONED)
    assert np.allclose(angular_velocity(q, dt), OMEGA, rtol=0, atol=CHAIN / dt.min())
    assert allclose(integrate_angular_velocity(Q0, np.tile(OMEGA, (4, 1)), dt.tolist()), q, atol=0)


def test_exact_input_exponential_and_euler():
    """Exactly: two exponential steps of a quarter turn about z (normalize=False, so that no √(sin² + cos²)
    appears) and the inverse, and the euler and exponential steps with symbols."""
    one = Quaternion(sympy.Integer(1), 0, 0, 0)
    q = integrate_angular_velocity(one, [[0, 0, sympy.pi]] * 2, sympy.Rational(1, 2), normalize=False)
    assert q.is_symbolic and q.shape == (3,)
    assert q[1] == Quaternion(sympy.sqrt(2) / 2, 0, 0, sympy.sqrt(2) / 2) and q[2] == Quaternion(0, 0, 0, 1)
    w = angular_velocity(q, sympy.Rational(1, 2))
    assert w.dtype == object and all(sympy.simplify(a - b) == 0 for a, b in zip(w.flat, [0, 0, sympy.pi] * 2))
    rate, dt = sympy.Symbol("w", positive=True), sympy.Symbol("dt", positive=True)
    step = integrate_angular_velocity(one, [[0, 0, rate]], dt, "euler", normalize=False)
    assert step[1] == Quaternion(1, 0, 0, rate * dt / 2)
    turned = integrate_angular_velocity(one, [[0, 0, rate]], dt, normalize=False)[1]
    assert all(sympy.simplify(a - b) == 0 for a, b in
               zip(turned.components, (sympy.cos(rate * dt / 2), 0, 0, sympy.sin(rate * dt / 2))))


@pytest.mark.parametrize("method", METHODS)
def test_exact_numbers_give_the_floats_numbers(method):
    """Every method works exactly (normalised too); its numbers are those of the float road."""
    q0 = Quaternion(sympy.Rational(1, 2), sympy.Rational(1, 2), sympy.Rational(1, 2), sympy.Rational(1, 2))
    omega = [[sympy.Rational(1, 3), 0, -1], [sympy.Integer(2), sympy.Rational(1, 2), 0]]
    exact = integrate_angular_velocity(q0, omega, sympy.Rational(1, 10), method)
    numbers = integrate_angular_velocity(Quaternion(0.5, 0.5, 0.5, 0.5), [[1 / 3, 0, -1], [2, 0.5, 0]], 0.1, method)
    values = np.array([[float(sympy.N(c, 30)) for c in row] for row in exact.as_array()])
    assert np.abs(values - numbers.as_array()).max() <= WELL_CONDITIONED


# ================================================================ errors name their argument
@pytest.mark.parametrize("call, error, match", [
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]], 0.1, "rk5"), ValueError,
     "method must be one of 'euler', 'midpoint', 'rk4', 'exponential'; got 'rk5'"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]], 0.1, frame="space"), ValueError,
     "frame must be one of 'world', 'body'"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]], 0.1, method=None), ValueError, "method"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]], 0.0), ValueError, "dt must be positive"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]] * 2, [0.1, -0.1]), ValueError, "dt must be positive.*index 1"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]], math.nan), ValueError, "dt is nan"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]], math.inf), ValueError, "dt is inf"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]] * 2, [0.1] * 3), ValueError, r"dt .*shape \(2,\)"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]], "0.1"), TypeError, "dt"),
    (lambda: integrate_angular_velocity(Q0, [0, 0, 1], 0.1), ValueError, r"omega must have shape \(n, 3\)"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1, 0]], 0.1), ValueError, "omega must have shape"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1], [0, math.nan, 0]], 0.1), ValueError,
     r"omega is nan at index \(1, 1\)"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, "1"]], 0.1), TypeError, "omega"),
    (lambda: integrate_angular_velocity(random_unit((5,)), np.zeros((3, 4, 3)), 0.1), ValueError,
     "q0 .*omega .*broadcast"),
    (lambda: integrate_angular_velocity([0, 0, 0, 0], [[0, 0, 1]], 0.1), ValueError, "q0 is the zero quaternion"),
    (lambda: integrate_angular_velocity([1, 0, 0], [[0, 0, 1]], 0.1), ValueError, r"q0 must have shape \(\.\.\., 4\)"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, 1]], 0.1, normalize="no"), TypeError, "normalize"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, sympy.Symbol("w")]], sympy.Symbol("dt")), TypeError,
     "dt must be positive.*sympy.Symbol"),
    (lambda: integrate_angular_velocity(Q0, [[0, 0, sympy.Symbol("w")]], 0.1), TypeError, "dt is the float"),
    (lambda: angular_velocity(Q0, 0.1), ValueError, "q must be a sequence of orientations"),
    (lambda: angular_velocity(random_unit((3,)), 0.1, frame="inertial"), ValueError, "frame must be one of"),
    (lambda: angular_velocity(random_unit((3,)), -1), ValueError, "dt must be positive"),
    (lambda: angular_velocity(random_unit((3,)), [0.1]), ValueError, r"dt .*shape \(2,\)"),
    (lambda: angular_velocity([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 0]], 0.1), ValueError,
     r"q holds the zero quaternion.*index \(2,\)"),
    (lambda: angular_velocity([[1, 0, 0, 0], [math.nan, 1, 0, 0]], 0.1), ValueError, "q.*nan"),
    (lambda: angular_velocity([[1, 0, 0, 0], [0, 1, 0, 0]], 1e-310), OverflowError, "angular velocity overflows"),
], ids=lambda value: None)
def test_errors_name_their_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()


def test_an_undecidable_sign_is_a_clear_type_error():
    a = sympy.Symbol("a", real=True)
    q = np.array([[1, 0, 0, 0], [sympy.cos(a), 0, 0, sympy.sin(a)]], dtype=object)
    with pytest.raises(TypeError, match="angular_velocity needs the sign"):
        angular_velocity(q, 1)


# ================================================================ edges
def test_no_steps_gives_just_q0_and_one_sample_no_velocity():
    for method in METHODS:
        q = integrate_angular_velocity(Q0, np.zeros((0, 3)), 0.1, method)
        assert q.shape == (1,) and allclose(q[0], Q0, atol=WELL_CONDITIONED)
    assert angular_velocity(Q0.as_array()[None], 0.1).shape == (0, 3)


def test_q0_is_normalised():
    q = integrate_angular_velocity(Q0 * 3.0, [[0, 0, 1]], 0.1)
    assert allclose(q[0], Q0, atol=WELL_CONDITIONED)


@pytest.mark.parametrize("method", METHODS)
def test_zero_omega_stands_still(method):
    q = integrate_angular_velocity(Q0, np.zeros((10, 3)), 0.1, method, normalize=False)
    assert np.abs(q.as_array() - q[0].as_array()).max() == 0
    assert np.abs(angular_velocity(q, 0.1)).max() == 0


@pytest.mark.parametrize("method", METHODS)
def test_tiny_and_huge_steps(method):
    """dt = 1e-300 moves nothing; the exponential takes dt = 1e6 (a turn by 10⁶ radians) as one exact turn."""
    q = integrate_angular_velocity(Q0, [OMEGA], 1e-300, method)
    assert np.abs(q[1].as_array() - Q0.as_array()).max() <= WELL_CONDITIONED
    huge = integrate_angular_velocity(Q0, [OMEGA], 1e6, "exponential")
    angle = np.linalg.norm(OMEGA) * 1e6
    assert distance(huge[1], constant_turn(1e6)) <= 4 * angle * np.finfo(float).eps
    assert np.isclose(huge[1].norm(), 1, rtol=0, atol=WELL_CONDITIONED)
