"""four_dimensions: left and right multiplication as rotations of ℝ⁴, and the factors a, b of M p = a p b."""

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.stats import special_ortho_group

from quatbook import (
    Quaternion,
    from_axis_angle,
    left_and_right_factors,
    left_multiplication_matrix,
    random_rotations,
    right_multiplication_matrix,
)
from quatbook.symbolic import quaternion_symbols

UNITS = np.eye(4)  # 1, i, j, k as columns [s, x, y, z]


def test_the_matrices_multiply_as_the_hamilton_product(kind):
    p, q = kind.p, kind.q
    column = kind._entries(p)[..., :, None]
    for matrix, product in ((left_multiplication_matrix(q), q * p), (right_multiplication_matrix(q), p * q)):
        found = (kind._entries(matrix) @ column)[..., 0]
        assert kind.close(found, product, scale=10), (kind, matrix)


def test_the_columns_are_q_times_the_units():
    q = Quaternion(0.5, -1.0, 2.0, 3.0)
    for n, unit in enumerate((Quaternion(1, 0, 0, 0), Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0), Quaternion(0, 0, 0, 1))):
        np.testing.assert_array_equal(left_multiplication_matrix(q)[:, n], (q * unit).as_array())
        np.testing.assert_array_equal(right_multiplication_matrix(q)[:, n], (unit * q).as_array())


def test_float32_stays_float32_batches_keep_their_shape_and_exact_gives_a_sympy_matrix():
    assert left_multiplication_matrix(np.float32([1, 2, 3, 4])).dtype == np.float32
    assert right_multiplication_matrix(random_rotations((2, 3), seed=1)).shape == (2, 3, 4, 4)
    assert isinstance(left_multiplication_matrix(quaternion_symbols("q")), sympy.MatrixBase)
    assert left_multiplication_matrix([1, 2, 3, 4]).dtype == np.float64   # ints become floats


@pytest.mark.parametrize("bad, message", [
    ([1, 2, None, 3], "got NoneType"), ([1, 2, np.nan, 3], "nan"), ([1, 2, 3], "4"), ("abcd", "str")])
def test_bad_quaternions_are_named(bad, message):
    for function in (left_multiplication_matrix, right_multiplication_matrix):
        with pytest.raises((TypeError, ValueError), match=message):
            function(bad)


def test_left_and_right_multiplication_commute_for_all_quaternions():
    a, b = quaternion_symbols("a"), quaternion_symbols("b")
    left, right = left_multiplication_matrix(a), right_multiplication_matrix(b)
    assert sympy.simplify(left * right - right * left) == sympy.zeros(4, 4)


def test_a_unit_quaternion_turns_two_planes_by_its_angle():
    """L(q) and R(q⁻¹) turn the plane of 1, v̂ by +α and −α, and the perpendicular plane both by +α."""
    alpha = 0.7
    axis = np.array([1.0, -2.0, 2.0]) / 3
    q = from_axis_angle(axis, 2 * alpha)              # [cos α, sin α v̂]
    u = np.cross(axis, [1.0, 0, 0]); u /= np.linalg.norm(u)
    w = np.cross(axis, u)
    one, v_hat, u4, w4 = (np.concatenate([[s], v]) for s, v in ((1, [0, 0, 0]), (0, axis), (0, u), (0, w)))
    c, s = np.cos(alpha), np.sin(alpha)
    left, right_inverse = left_multiplication_matrix(q), right_multiplication_matrix(q.inverse())
    np.testing.assert_allclose(left @ one, c * one + s * v_hat, atol=1e-15)
    np.testing.assert_allclose(left @ u4, c * u4 + s * w4, atol=1e-15)
    np.testing.assert_allclose(right_inverse @ one, c * one - s * v_hat, atol=1e-15)
    np.testing.assert_allclose(right_inverse @ u4, c * u4 + s * w4, atol=1e-15)
    sandwich = left @ right_inverse
    np.testing.assert_allclose(sandwich @ one, one, atol=1e-15)
    np.testing.assert_allclose(sandwich @ v_hat, v_hat, atol=1e-15)
    np.testing.assert_allclose(sandwich @ u4, np.cos(2 * alpha) * u4 + np.sin(2 * alpha) * w4, atol=1e-15)
    eigenvalues = np.sort_complex(np.linalg.eigvals(left))
    np.testing.assert_allclose(eigenvalues, np.sort_complex(np.array([c - 1j * s] * 2 + [c + 1j * s] * 2)), atol=1e-7)


def test_the_sandwich_matrix_is_1_beside_the_rotation_matrix():
    q = random_rotations(50, seed=4)
    sandwich = left_multiplication_matrix(q) @ right_multiplication_matrix(q.inverse())
    np.testing.assert_allclose(sandwich[:, 0, 0], 1, atol=1e-15)
    np.testing.assert_allclose(sandwich[:, 1:, 1:], q.to_matrix(), atol=1e-15)
    np.testing.assert_allclose(sandwich[:, 0, 1:], 0, atol=1e-15)
    np.testing.assert_allclose(sandwich[:, 1:, 0], 0, atol=1e-15)


def test_the_factors_of_a_product_are_found_up_to_one_sign():
    a, b = random_rotations(200, seed=5), random_rotations(200, seed=6)
    m = left_multiplication_matrix(a) @ right_multiplication_matrix(b)
    found_a, found_b = left_and_right_factors(m)
    sign = np.where((found_a.as_array() * a.as_array()).sum(-1) < 0, -1.0, 1.0)[:, None]
    np.testing.assert_allclose(found_a.as_array() * sign, a.as_array(), atol=1e-14)
    np.testing.assert_allclose(found_b.as_array() * sign, b.as_array(), atol=1e-14)
    assert np.all(found_a.scalar >= 0)


def test_every_rotation_of_r4_is_a_p_b():
    """Haar-random rotations of ℝ⁴ from scipy (the oracle that knows nothing of quaternions)."""
    m = special_ortho_group.rvs(4, size=500, random_state=7)
    a, b = left_and_right_factors(m)
    np.testing.assert_allclose(left_multiplication_matrix(a) @ right_multiplication_matrix(b), m, atol=1e-13)
    np.testing.assert_allclose(a.norm(), 1, atol=1e-15)
    np.testing.assert_allclose(b.norm(), 1, atol=1e-15)


@settings(max_examples=50, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_minus_a_and_minus_b_give_the_same_rotation(seed):
    a, b = random_rotations(2, seed=seed)
    m = left_multiplication_matrix(a) @ right_multiplication_matrix(b)
    np.testing.assert_allclose(left_multiplication_matrix(-a) @ right_multiplication_matrix(-b), m, atol=1e-15)
    found_a, found_b = left_and_right_factors(m)
    np.testing.assert_allclose(left_multiplication_matrix(found_a) @ right_multiplication_matrix(found_b), m, atol=1e-13)


def test_the_identity_and_minus_the_identity():
    one = Quaternion(1, 0, 0, 0)
    assert left_and_right_factors(UNITS) == (one, one)
    assert left_and_right_factors(-UNITS) == (one, -one)   # −p = 1 p (−1)


def test_float32_matrices_give_float32_factors_within_float32_rounding():
    a, b = random_rotations(2, seed=8)
    m = (left_multiplication_matrix(a) @ right_multiplication_matrix(b)).astype(np.float32)
    found_a, found_b = left_and_right_factors(m)
    assert found_a.dtype == found_b.dtype == np.float32
    assert found_a.isclose(a, atol=1e-6) or found_a.isclose(-a, atol=1e-6)


@pytest.mark.parametrize("bad, error, message", [
    (np.diag([1.0, 1.0, 1.0, -1.0]), ValueError, "determinant \\+1.*reflection"),
    (2 * UNITS, ValueError, "not a rotation of ℝ⁴"),
    (np.eye(3), ValueError, r"shape \(\.\.\., 4, 4\)"),
    (np.where(UNITS == 1, np.nan, 0.0), ValueError, "nan"),
    (sympy.eye(4), TypeError, "numbers"),
    (None, TypeError, "the matrix M"),
])
def test_bad_matrices_are_refused_with_a_reason(bad, error, message):
    with pytest.raises(error, match=message):
        left_and_right_factors(bad)


def test_a_batch_names_the_first_matrix_that_is_not_a_rotation():
    batch = np.stack([UNITS, UNITS, np.diag([1.0, 1.0, 1.0, -1.0])])
    with pytest.raises(ValueError, match=r"at index \(2,\)"):
        left_and_right_factors(batch)


def test_a_slightly_drifted_matrix_is_accepted_and_a_larger_drift_needs_atol():
    a, b = random_rotations(2, seed=9)
    m = left_multiplication_matrix(a) @ right_multiplication_matrix(b)
    found_a, found_b = left_and_right_factors(m + 1e-10)
    assert found_a.isclose(a, atol=1e-9) or found_a.isclose(-a, atol=1e-9)
    with pytest.raises(ValueError, match="atol"):
        left_and_right_factors(m + 1e-4)
    loose = left_and_right_factors(m + 1e-4, atol=1e-2)[0]
    assert loose.isclose(a, atol=1e-3) or loose.isclose(-a, atol=1e-3)
