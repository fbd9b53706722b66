"""interpolation: lerp, nlerp, slerp and squad (§7)."""

import numpy as np
import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from conftest import random_unit, unit_quaternions
from quatbook import (
    Quaternion,
    angular_speed,
    lerp,
    make_continuous,
    nlerp,
    slerp,
    slerp_by_power,
    slerp_path,
    squad,
    squad_control_points,
    squad_path,
)
from quatbook.symbolic import verify
from tolerances import CHAIN, FINITE_DIFFERENCE, PEERS, WELL_CONDITIONED

ts = st.floats(min_value=0, max_value=1)


def same_rotation(p, q, atol=WELL_CONDITIONED):
    return np.allclose(np.abs(np.sum(np.asarray(p) * np.asarray(q), axis=-1)), 1, rtol=0, atol=atol)


@given(unit_quaternions(), unit_quaternions())
def test_slerp_endpoints(q1, q2):
    assert np.allclose(slerp(q1, q2, 0).as_array(), q1.as_array(), rtol=0, atol=WELL_CONDITIONED)
    end = slerp(q1, q2, 1)
    assert same_rotation(end.as_array(), q2.as_array())


@given(unit_quaternions(), unit_quaternions(), ts)
def test_slerp_is_unit_and_takes_the_short_way(q1, q2, t):
    q = slerp(q1, q2, t)
    assert np.isclose(q.norm(), 1)
    # the short way: the angle travelled from q1 never exceeds 90° in 4D
    assert q.dot(q1) >= -WELL_CONDITIONED


@given(unit_quaternions(), unit_quaternions())
def test_slerp_constant_speed(q1, q2):
    path = slerp(q1, q2, np.linspace(0, 1, 41))
    speed = angular_speed(path, 1 / 40)
    assert np.allclose(speed, speed.mean(), rtol=0, atol=CHAIN * 40)  # an angle error of CHAIN per step of 1/40


def test_slerp_against_scipy():
    q1, q2 = random_unit((), 1), random_unit((), 2)
    t = np.linspace(0, 1, 11)
    ours = slerp(q1, q2, t).as_array()
    keys = Rotation.from_quat(np.stack([q1.as_array(), q2.as_array()]), scalar_first=True)
    theirs = Slerp([0, 1], keys)(t).as_quat(scalar_first=True)
    assert same_rotation(ours, theirs, atol=PEERS)


@given(unit_quaternions(), unit_quaternions(), ts)
def test_power_form_equals_sin_form_eq_96_98(q1, q2, t):
    a = slerp(q1, q2, t, shortest=False).as_array()
    b = slerp_by_power(q1, q2, t).as_array()
    if q1.dot(q2) > -0.999:  # near θ = π the power form picks a different, equally short circle
        assert np.allclose(a, b, rtol=0, atol=CHAIN)


def test_power_form_equals_sin_form_symbolically():
    """By symmetry q1 = 1 and q2 = [cos θ, sin θ k] is the general case (left-multiply by q1).

    With 0 < θ < π, acos(cos θ) = θ and |sin θ| = sin θ; sympy.S.One keeps the arithmetic exact.
    """
    theta, t = sympy.symbols("theta t", positive=True)
    q1, q2 = Quaternion(sympy.S.One, 0, 0, 0), Quaternion(sympy.cos(theta), 0, 0, sympy.sin(theta))
    in_range = {sympy.acos(sympy.cos(theta)): theta, sympy.Abs(sympy.sin(theta)): sympy.sin(theta)}
    power = Quaternion(*(sympy.simplify(sympy.simplify(c).subs(in_range)) for c in slerp_by_power(q1, q2, t).components))
    sin_form = (sympy.sin((1 - t) * theta) * q1 + sympy.sin(t * theta) * q2) / sympy.sin(theta)
    verify(power, Quaternion(*(sympy.simplify(sympy.expand_trig(c)) for c in sin_form.components)), "eq. 96 = eq. 98")


@pytest.mark.parametrize("offset", [0.0, 1e-9, 1e-6, 1e-3])
def test_equal_and_nearly_equal_inputs_give_finite_unit_results(offset):
    q1 = Quaternion.from_axis_angle([1, 2, 3], 0.4)
    q2 = Quaternion.from_axis_angle([1, 2, 3], 0.4 + offset)
    q = slerp(q1, q2, np.linspace(0, 1, 7))
    assert np.all(np.isfinite(q.as_array())) and np.allclose(q.norm(), 1)


def test_opposite_inputs_short_and_long_way():
    q1 = Quaternion.from_axis_angle([0, 0, 1], 0.3)
    t = np.linspace(0, 1, 9)
    short = slerp(q1, -q1, t)
    assert np.allclose(short.as_array(), q1.as_array())  # −q1 is the same rotation: stand still
    long = slerp(q1, -q1, t, shortest=False)
    assert np.all(np.isfinite(long.as_array())) and np.allclose(long.norm(), 1)
    assert np.allclose(long[-1].as_array(), -q1.as_array())


def test_long_way_is_the_complement():
    q1 = Quaternion(1, 0, 0, 0)
    q2 = -Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)  # dot < 0: same rotation as +q2
    short = angular_speed(slerp(q1, q2, np.linspace(0, 1, 11)), 0.1)
    long = angular_speed(slerp(q1, q2, np.linspace(0, 1, 11), shortest=False), 0.1)
    assert np.allclose(short, np.pi / 2) and np.allclose(long, 3 * np.pi / 2)


def test_arrays_in_arrays_out_and_batches():
    q1, q2 = random_unit((12, 7, 3), 1), random_unit((12, 7, 3), 2)
    out = slerp(q1.as_array(), q2.as_array(), 0.25)
    assert isinstance(out, np.ndarray) and out.shape == (12, 7, 3, 4)
    t = np.random.default_rng(0).uniform(size=(12, 7, 3))
    assert slerp(q1, q2, t).shape == (12, 7, 3)
    assert slerp(q1[0, 0, 0], q2[0, 0, 0], np.linspace(0, 1, 5)).shape == (5,)


def test_slerp_rejects_zero_and_nan():
    with pytest.raises(ValueError, match="zero quaternion"):
        slerp(Quaternion(0, 0, 0, 0), Quaternion(1, 0, 0, 0), 0.5)
    with pytest.raises(ValueError, match="must be a finite number"):
        slerp(Quaternion(np.nan, 0, 0, 0), Quaternion(1, 0, 0, 0), 0.5)


def test_lerp_leaves_the_sphere_and_nlerp_returns():
    q1, q2 = Quaternion(1, 0, 0, 0), Quaternion.from_axis_angle([0, 0, 1], 2.0)
    assert lerp(q1, q2, 0.5).norm() < 1
    assert np.isclose(nlerp(q1, q2, 0.5).norm(), 1)
    # nlerp is on the same great circle as slerp, but not at constant speed
    speed = angular_speed(nlerp(q1, q2, np.linspace(0, 1, 41)), 1 / 40)
    assert speed.max() / speed.min() > 1.1
    assert same_rotation(nlerp(q1, q2, 0.5).as_array(), slerp(q1, q2, 0.5).as_array())


def keys_fixture(n=5, seed=3):
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(n, 3))
    angles = np.cumsum(rng.uniform(0.4, 1.0, size=n))
    return make_continuous(Quaternion.from_axis_angle(axes, angles))


def test_control_points_ends_and_textbook_form():
    keys = keys_fixture()
    s = squad_control_points(keys)
    assert np.allclose(s[0].as_array(), keys[0].as_array()) and np.allclose(s[-1].as_array(), keys[-1].as_array())
    for i in range(1, len(keys) - 1):
        qi, inv = keys[i], keys[i].inverse()
        textbook = qi * (((inv * keys[i + 1]).log() + (inv * keys[i - 1]).log()) * -0.25).exp()
        assert np.allclose(s[i].as_array(), textbook.as_array())


def test_control_points_array_in_array_out_and_errors():
    keys = keys_fixture().as_array()
    assert squad_control_points(keys).shape == keys.shape
    with pytest.raises(ValueError, match=r"\(n, 4\)"):
        squad_control_points(keys[0])


def test_squad_passes_through_keys_and_is_c1():
    keys = keys_fixture(6)
    n = len(keys)
    at_keys = squad_path(keys, np.arange(n, dtype=float))
    assert same_rotation(at_keys.as_array(), keys.as_array())
    h = 1e-4
    for i in range(1, n - 1):
        # angular velocity just before and just after key i
        before = squad_path(keys, np.array([i - 2 * h, i - h]))
        after = squad_path(keys, np.array([i + h, i + 2 * h]))
        w_before = (before[0].conjugate() * before[1]).log().vector / h * 2
        w_after = (after[0].conjugate() * after[1]).log().vector / h * 2
        # body-frame velocities at slightly different points: compare in the world frame
        w_before_world = before[1].rotate(w_before)
        w_after_world = after[0].rotate(w_after)
        assert np.allclose(w_before_world, w_after_world, rtol=0, atol=FINITE_DIFFERENCE * np.linalg.norm(w_after_world))


def test_piecewise_slerp_has_a_kink_at_the_keys():
    keys = keys_fixture(6)
    h = 1e-4
    kinks = []
    for i in range(1, len(keys) - 1):
        before = slerp_path(keys, np.array([i - 2 * h, i - h]))
        after = slerp_path(keys, np.array([i + h, i + 2 * h]))
        w_b = before[1].rotate((before[0].conjugate() * before[1]).log().vector)
        w_a = after[0].rotate((after[0].conjugate() * after[1]).log().vector)
        kinks.append(np.linalg.norm(w_a - w_b) / np.linalg.norm(w_a))
    assert max(kinks) > 0.1


def test_squad_endpoints_direct_call():
    keys = keys_fixture(4)
    s = squad_control_points(keys)
    assert np.allclose(squad(keys[1], keys[2], s[1], s[2], 0.0).as_array(), keys[1].as_array())
    assert np.allclose(squad(keys[1], keys[2], s[1], s[2], 1.0).as_array(), keys[2].as_array())
    out = squad(keys[1], keys[2], s[1], s[2], np.linspace(0, 1, 7))
    assert out.shape == (7,) and np.allclose(out.norm(), 1)


def test_make_continuous_and_path_errors():
    keys = keys_fixture(4).as_array()
    flipped = keys * np.array([[1], [-1], [1], [-1]])
    fixed = make_continuous(flipped)
    assert np.all(np.sum(fixed[:-1] * fixed[1:], axis=-1) >= 0)
    with pytest.raises(ValueError, match=r"\[0, 3\]"):
        squad_path(keys, 3.5)
    with pytest.raises(ValueError, match="at least two keys"):
        squad_path(keys[:1], 0.0)


def test_slerp_between_quaternions_one_rounding_apart():
    """Found by hypothesis: q̂₂ − q̂₁ parallel to q̂₁ (the same direction, norms one rounding apart)
    made |ê|² = |d|² − (q̂₁·d)² round below 0, and slerp returned NaN. It must return q₁ (= q₂)."""
    q1 = Quaternion(0, 0.5773502691896258, 0.5773502691896258, 0.5773502691896258)
    q2 = Quaternion(0, 0.5773502691896257, 0.5773502691896257, 0.5773502691896257)
    for t in (0.0, 0.5, 1.0, np.linspace(0, 1, 5)):
        for shortest in (True, False):
            path = np.atleast_2d(slerp(q1, q2, t, shortest=shortest).as_array())
            assert np.all(np.isfinite(path))
            assert np.abs(path - q1.as_array()).max() <= 4e-16
