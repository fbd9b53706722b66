"""complex_plane: every operation of §2–4 against Python's complex, and symbolically."""

import cmath

import numpy as np
import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st

from quatbook import complex_plane as cp

finite = st.floats(min_value=-1e3, max_value=1e3, allow_nan=False)
complexes = st.builds(complex, finite, finite)


def close(z, c):
    return np.isclose(complex(z), c, rtol=1e-12, atol=1e-9)


@given(complexes, complexes)
def test_add_subtract_multiply_match_python(z1, z2):
    assert close(cp.add(z1, z2), z1 + z2)
    assert close(cp.subtract(z1, z2), z1 - z2)
    assert close(cp.multiply(z1, z2), z1 * z2)


@given(finite, complexes)
def test_scale_square_conjugate_absolute(lam, z):
    assert close(cp.scale(lam, z), lam * z)
    assert close(cp.square(z), z * z)
    assert close(cp.conjugate(z), z.conjugate())
    assert np.isclose(cp.absolute(z), abs(z))
    assert np.isclose(cp.absolute_squared(z), (z * z.conjugate()).real)


@given(complexes, complexes)
def test_divide_matches_python(z1, z2):
    if abs(z2) < 1e-3:
        z2 += 1
    assert close(cp.divide(z1, z2), z1 / z2)


def test_divide_by_zero_is_a_clear_error():
    with pytest.raises(ValueError, match="divide by the complex number 0"):
        cp.divide(1 + 2j, 0)


@pytest.mark.parametrize("n", range(-9, 10))
def test_powers_of_i(n):
    assert np.isclose(complex(cp.power_of_i(n)), 1j**n)


def test_powers_of_i_sequence_of_eq_14_and_15():
    assert [complex(cp.power_of_i(n)) for n in range(7)] == [1, 1j, -1, -1j, 1, 1j, -1]
    assert [complex(cp.power_of_i(-n)) for n in range(7)] == [1, -1j, -1, 1j, 1, -1j, -1]


def test_power_of_i_rejects_non_integers():
    with pytest.raises(ValueError, match="integer"):
        cp.power_of_i(0.5)


def test_p_rotated_four_times_by_i():
    """Eq. 16–20: 2 + i → −1 + 2i → −2 − i → 1 − 2i → 2 + i."""
    walk = [cp.ComplexNumber(2, 1)]
    for _ in range(4):
        walk.append(cp.multiply(walk[-1], cp.I_UNIT))
    assert [complex(z) for z in walk] == [2 + 1j, -1 + 2j, -2 - 1j, 1 - 2j, 2 + 1j]


@given(complexes, st.floats(min_value=-10, max_value=10))
def test_rotor_rotation_matches_polar_form(z, theta):
    assert close(cp.rotate(z, theta), z * cmath.exp(1j * theta))
    assert np.isclose(cp.absolute(cp.rotor(theta)), 1)


def test_rotor_matrix_form_eq_23_symbolically():
    a, b, theta = sympy.symbols("a b theta", real=True)
    rotated = cp.rotate(cp.ComplexNumber(a, b), theta)
    lhs = cp.as_matrix(rotated)
    rhs = cp.rotor_matrix(theta) * cp.as_matrix(cp.ComplexNumber(a, b))
    assert (lhs - rhs).applyfunc(sympy.simplify) == sympy.zeros(2, 2)


def test_symbolic_conjugate_product_and_quotient():
    a1, b1, a2, b2 = sympy.symbols("a1 b1 a2 b2", real=True)
    z1, z2 = cp.ComplexNumber(a1, b1), cp.ComplexNumber(a2, b2)
    zz = cp.multiply(z1, cp.conjugate(z1))
    assert sympy.expand(zz.re) == a1**2 + b1**2 and sympy.expand(zz.im) == 0  # eq. 11
    q = cp.divide(z1, z2)
    back = cp.multiply(q, z2)  # (z1/z2) z2 = z1
    assert sympy.simplify(back.re - a1) == 0 and sympy.simplify(back.im - b1) == 0


def test_arrays_broadcast():
    z = cp.ComplexNumber(np.arange(5.0), np.ones(5))
    r = cp.rotate(z, np.pi / 2)
    assert np.allclose(r.re + 1j * r.im, (np.arange(5.0) + 1j) * 1j)
