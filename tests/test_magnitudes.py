"""Property tests over every magnitude a float can hold comfortably: |q| from 1e-300 to 1e300.

Norms formed naively (s² + x² + y² + z²) overflow above 1.3e154 and underflow below
1.5e-154, and that is where the review of issue 10 found most of its silent wrong
answers. Hypothesis draws a direction (a unit quaternion, or a unit axis) and a scale
10^k for k anywhere in [−300, 300], for single quaternions (the plain-float path) and
for batches whose members have different scales (the numpy path, scaled per batch).
Every tolerance is relative to the size of the values compared (tests/tolerances.py).
"""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from quatbook import Quaternion, from_axis_angle, rotate, rotation_angle, slerp, to_matrix
from tolerances import CHAIN, EXP_LOG_PER_UNIT, UNIT, WELL_CONDITIONED

EXAMPLES = settings(max_examples=120, deadline=None)

unit_interval = st.floats(min_value=-1, max_value=1, allow_nan=False, width=64)
exponents = st.integers(min_value=-300, max_value=300)
mantissas = st.floats(min_value=1, max_value=10, exclude_max=True)


@st.composite
def directions(draw, n):
    """A unit vector with n components (not too close to zero before normalising)."""
    v = np.array(draw(st.lists(unit_interval, min_size=n, max_size=n)))
    length = np.linalg.norm(v)
    assume(length > 1e-3)
    return v / length


@st.composite
def scales(draw, low=-300, high=300):
    """m · 10^k with 1 ≤ m < 10 and k in [low, high]."""
    k = draw(st.integers(min_value=low, max_value=high))
    return draw(mantissas) * 10.0**k


@st.composite
def scaled_quaternions(draw, batch=None, exponent_ranges=None):
    """(q, û, |q|): a single quaternion or a batch of 3, each member a unit û times its own scale m · 10^k.

    ``batch`` fixes the form (else it is drawn); ``exponent_ranges`` gives each member's range of k.
    """
    batch = draw(st.booleans()) if batch is None else batch
    n = 3 if batch else 1
    ranges = exponent_ranges or [(-300, 300)] * n
    units = np.array([draw(directions(4)) for _ in range(n)])
    sizes = np.array([draw(scales(low, high)) for low, high in ranges])
    q = units * sizes[:, None]
    if not batch:
        return Quaternion(*q[0].tolist()), units[0], sizes[0]
    return Quaternion.from_array(q), units, sizes


@st.composite
def pairs(draw, product_within=None):
    """Two drawn quaternions of the same form (both single or both batches).

    With ``product_within = e``, the second's scales are drawn so that |p||q| stays within 1e±e.
    """
    batch = draw(st.booleans())
    first = draw(scaled_quaternions(batch))
    ranges = None
    if product_within is not None:
        exponents = np.floor(np.log10(np.atleast_1d(first[2]))).astype(int)
        ranges = [(max(-300, -product_within - k), min(300, product_within - k - 1)) for k in exponents]
    return first, draw(scaled_quaternions(batch, ranges))


def components(q):
    return q.as_array() if isinstance(q, Quaternion) else np.asarray(q)


def length_of(v):
    """|v| along the last axis, scaled so that it neither overflows nor underflows (np.linalg.norm does)."""
    v = np.asarray(v, dtype=float)
    m = np.max(np.abs(v), axis=-1, keepdims=True)
    m = np.where(m > 0, m, 1.0)
    return m[..., 0] * np.linalg.norm(v / m, axis=-1)


def assert_relative(actual, expected, tol, scale):
    """|actual − expected| ≤ tol · scale, row by row for a batch (scale broadcasts against the rows)."""
    a, e = components(actual), components(expected)
    error = np.max(np.abs(a - e), axis=-1) if a.ndim else np.abs(a - e)
    assert np.all(error <= tol * np.asarray(scale)), f"error {error} > {tol} × {scale}"


@EXAMPLES
@given(scaled_quaternions())
def test_norm_is_right_at_every_magnitude(drawn):
    """|q| = 10^k |û| with a relative error of a few roundings (a scaled norm: no overflow, no underflow)."""
    q, _, size = drawn
    assert_relative(np.atleast_1d(q.norm())[:, None], np.atleast_1d(size)[:, None], UNIT, size)


@EXAMPLES
@given(scaled_quaternions())
def test_normalized_is_unit_at_every_magnitude(drawn):
    """q / |q| is a unit quaternion, equal to the direction û it was made from."""
    q, unit, _ = drawn
    n = q.normalized()
    assert np.all(np.abs(np.asarray(n.norm()) - 1) <= UNIT)
    assert_relative(n, unit, WELL_CONDITIONED, 1)


@EXAMPLES
@given(scaled_quaternions())
def test_inverse_law_at_every_magnitude(drawn):
    """q q⁻¹ = q⁻¹ q = 1, and |q⁻¹| = 1/|q|, for |q| from 1e-300 to 1e300."""
    q, _, size = drawn
    inverse = q.inverse()
    one = np.broadcast_to([1.0, 0, 0, 0], q.shape + (4,))
    assert_relative(q * inverse, one, CHAIN, 1)
    assert_relative(inverse * q, one, CHAIN, 1)
    assert_relative(np.atleast_1d(inverse.norm())[:, None], np.atleast_1d(1 / size)[:, None], WELL_CONDITIONED, 1 / size)


@EXAMPLES
@given(scaled_quaternions(), directions(3), scales(-290, 290))
def test_rotate_preserves_length_and_ignores_the_scale_of_q(drawn, direction, length):
    """|rotate(q, v)| = |v| and rotate(q, v) = rotate(q̂, v), for q and v of any magnitude."""
    q, unit, _ = drawn
    v = direction * length
    turned = rotate(q, v)
    lengths = length_of(turned)
    assert np.all(np.abs(lengths - length) <= WELL_CONDITIONED * length)
    assert_relative(turned, rotate(Quaternion.from_array(unit), v), WELL_CONDITIONED, length)


@EXAMPLES
@given(scaled_quaternions())
def test_to_matrix_is_orthogonal_at_every_magnitude(drawn):
    """to_matrix(q) is a rotation matrix (R Rᵀ = I, det R = 1), the same one as for the direction û."""
    q, unit, _ = drawn
    m = to_matrix(q)
    gram = m @ np.swapaxes(m, -1, -2)
    assert np.max(np.abs(gram - np.eye(3))) <= WELL_CONDITIONED
    assert np.max(np.abs(np.linalg.det(m) - 1)) <= WELL_CONDITIONED
    assert np.max(np.abs(m - to_matrix(Quaternion.from_array(unit)))) <= WELL_CONDITIONED


@EXAMPLES
@given(scaled_quaternions())
def test_exp_of_log_at_every_magnitude(drawn):
    """exp(log q) = q: ln|q| is at most 691 in size here, so e^(ln|q|) is representable.

    The relative error grows with |ln|q||, as e^x turns an absolute error of x into a relative one.
    """
    q, _, size = drawn
    tol = EXP_LOG_PER_UNIT * (1 + np.abs(np.log(size)))
    assert_relative(q.log().exp(), q, tol, size)
    assert_relative(q ** 1, q, tol, size)


@EXAMPLES
@given(directions(3), scales(), st.floats(min_value=-10, max_value=10))
def test_from_axis_angle_with_an_axis_of_any_length_is_unit(direction, length, angle):
    """from_axis_angle(axis, θ) is unit and depends only on the axis' direction, for |axis| from 1e-300 to 1e300."""
    q = from_axis_angle(direction * length, angle)
    assert abs(q.norm() - 1) <= UNIT
    assert_relative(q, from_axis_angle(direction, angle), WELL_CONDITIONED, 1)
    batch = from_axis_angle(np.stack([direction * length, direction]), angle)
    assert_relative(batch[0], q, WELL_CONDITIONED, 1)


@EXAMPLES
@given(pairs(), st.floats(min_value=0, max_value=1))
def test_slerp_and_rotation_angle_ignore_magnitudes(pair, t):
    """slerp and rotation_angle normalise first: scaling the inputs by 1e±300 changes nothing.

    (The short-way choice flips at q₁·q₂ = 0, so it is compared only where the sign is clear.)
    """
    (q1, u1, _), (q2, u2, _) = pair
    p1, p2 = Quaternion.from_array(u1), Quaternion.from_array(u2)
    assert_relative(slerp(q1, q2, t, shortest=False), slerp(p1, p2, t, shortest=False), WELL_CONDITIONED, 1)
    if np.all(np.abs(np.sum(u1 * u2, axis=-1)) > 1e-6):
        assert_relative(slerp(q1, q2, t), slerp(p1, p2, t), WELL_CONDITIONED, 1)
    assert np.all(np.abs(np.asarray(rotation_angle(q1, q2)) - np.asarray(rotation_angle(p1, p2))) <= WELL_CONDITIONED)


@EXAMPLES
@given(pairs(product_within=290))
def test_norm_is_multiplicative_while_the_product_is_a_float(pair):
    """|p q| = |p||q| at any magnitudes whose product lies in 1e±290 (the product itself is not rescaled)."""
    (p, _, a), (q, _, b) = pair
    product = np.asarray(a) * np.asarray(b)
    assert np.all(np.abs(np.asarray((p * q).norm()) - product) <= CHAIN * product)


def test_results_beyond_the_largest_float_raise_overflow_error():
    """A product or inverse too large for a float is an OverflowError, not inf."""
    huge, tiny = Quaternion(1e200, 0, 0, 0), Quaternion(1e-310, 0, 0, 0)
    with pytest.raises(OverflowError):
        huge * huge
    with pytest.raises(OverflowError):
        Quaternion.from_array([[1e200, 0, 0, 0]]) * huge
    with pytest.raises(OverflowError):
        tiny.inverse()
    with pytest.raises(OverflowError):
        Quaternion(710.0, 0, 0, 0).exp()
    assert Quaternion(1e200, 1e200, 0, 0).norm() == pytest.approx(math.sqrt(2) * 1e200, rel=UNIT)
