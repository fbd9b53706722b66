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


# ------------------------------------------------------------------ the core's contract, for complex numbers
import math  # noqa: E402
import pickle  # noqa: E402

from hypothesis import assume, example, settings  # noqa: E402

EPS = np.finfo(np.float64).eps


@pytest.mark.parametrize(
    "call, right",
    [
        (lambda: cp.absolute((1e200, 1e200)), 1.414213562373095e200),
        (lambda: cp.absolute((3e-200, 4e-200)), 5e-200),
        (lambda: cp.divide((1e200, 1e200), (1e200, 2e200)), 0.6 - 0.2j),
        (lambda: cp.divide((1.0, 0.0), (1e-200, 1e-200)), 5e199 - 5e199j),
        (lambda: cp.multiply((np.int8(100), np.int8(100)), (np.int8(100), np.int8(1))), 9900 + 10100j),
        (lambda: cp.absolute((np.int8(100), np.int8(100))), math.hypot(100, 100)),
    ],
    ids=["absolute huge", "absolute tiny", "divide huge", "divide by tiny", "multiply int8", "absolute int8"],
)
def test_the_reviews_table_gives_the_right_numbers(call, right):
    """Each row of issue 23's table: scaled moduli and quotients, ints turned into floats before any arithmetic."""
    got = call()
    got = complex(got) if isinstance(got, cp.ComplexNumber) else got
    assert abs(got - right) <= 4 * EPS * abs(right)


def test_rotor_of_an_int_is_a_float64_rotor():
    z = cp.rotor(np.int8(3))
    assert type(z.re) is float and z == (math.cos(3), math.sin(3))


def test_float32_stays_float32():
    z = cp.rotate(cp.ComplexNumber(np.float32([1, 2]), np.float32([0, 1])), np.float32(0.5))
    assert z.re.dtype == np.float32 and cp.absolute(z).dtype == np.float32


@pytest.mark.parametrize(
    "call, error, name",
    [
        (lambda: cp.add("a", "b"), TypeError, "z₁"),
        (lambda: cp.conjugate(None), TypeError, r"\bz\b"),
        (lambda: cp.rotor(float("nan")), ValueError, "θ"),
        (lambda: cp.rotor(1j), TypeError, "θ"),
        (lambda: cp.rotor(None), TypeError, "θ"),
        (lambda: cp.multiply((1, math.inf), 2), ValueError, "z₁"),
        (lambda: cp.divide(1, (0.0, 0.0)), ValueError, "divide by the complex number 0"),
        (lambda: cp.add(cp.ComplexNumber(np.ones(2), np.ones(3)), 1), ValueError, "z₁: the real part"),
    ],
    ids=["str", "None", "nan θ", "complex θ", "None θ", "inf", "zero divisor", "ragged parts"],
)
def test_bad_input_is_refused_by_name(call, error, name):
    with pytest.raises(error, match=name):
        call()


# Components drawn over the whole range a float holds comfortably, 1e-300 to 1e300, of either sign.
magnitudes = st.builds(lambda m, e, sign: sign * m * 10.0 ** e, st.floats(1, 10), st.integers(-300, 300),
                       st.sampled_from([-1.0, 1.0]))
wide = st.builds(complex, magnitudes, magnitudes)


@settings(max_examples=300, deadline=None)
@given(wide, wide)
@example(z1=-1 - 2.5e262j, z2=-2e45 - 7e45j)  # a product whose parts are floats but whose modulus is beyond them
def test_against_python_complex_over_the_whole_range(z1, z2):
    """Product, quotient and modulus agree with Python's complex (which scales its division) wherever
    Python's result is a normal float; where the result overflows, quatbook raises OverflowError.

    The error bound is a few roundings of the size the result is formed from: |z₁||z₂| for the
    product and |z₁|/|z₂| for the quotient (each part is a sum of two products, which may cancel)."""
    cases = [(cp.multiply, lambda: z1 * z2, abs(z1) * abs(z2)), (cp.divide, lambda: z1 / z2, abs(z1) / abs(z2)),
             (lambda a, b: cp.absolute(a), lambda: abs(z1), abs(z1))]
    for ours, theirs, size in cases:
        try:
            expected = theirs()
            magnitude = abs(expected)  # |z₁z₂| may overflow where its two parts do not
        except OverflowError:
            continue
        if not 1e-290 < magnitude < 1e290 or not 1e-290 < size < 1e290:
            continue
        got = ours(z1, z2)
        got = complex(got) if isinstance(got, cp.ComplexNumber) else got
        assert abs(got - expected) <= 8 * EPS * size, (ours, z1, z2, got, expected)


def test_results_beyond_the_largest_float_are_overflow_errors():
    with pytest.raises(OverflowError, match="z₁ z₂"):
        cp.multiply((1e200, 0), (1e200, 0))
    with pytest.raises(OverflowError, match="z₁ / z₂"):
        cp.divide((1e200, 0), (1e-200, 0))


def test_a_complex_number_pickles_to_the_same_value():
    z = cp.rotor(0.3)
    assert pickle.loads(pickle.dumps(z)) == z
