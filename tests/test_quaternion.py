"""quaternion: the algebra of §5, for floats, batches and sympy symbols."""

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from sympy.algebras.quaternion import Quaternion as SympyQuaternion

from conftest import BASIS, INF, NAN, SHAPES, ZERO, quaternions, random_unit, unit_quaternions
from quatbook import Quaternion
from quatbook.symbolic import quaternion_symbols, verify
from tolerances import CHAIN, EXP_LOG_PER_UNIT, UNIT, WELL_CONDITIONED

i, j, k, one = BASIS["i"], BASIS["j"], BASIS["k"], BASIS["1"]


def allclose(p, q, **kw):
    return np.allclose(p.as_array(), q.as_array(), **kw)


def test_hamilton_rules_eq_25_26():
    assert i * i == j * j == k * k == i * j * k == -one
    assert i * j == k and j * k == i and k * i == j
    assert j * i == -k and k * j == -i and i * k == -j


def test_from_array_and_back(shape):
    a = np.random.default_rng(0).normal(size=shape + (4,))
    q = Quaternion.from_array(a)
    assert q.shape == shape
    assert np.array_equal(q.as_array(), a)
    assert np.array_equal(q.scalar, a[..., 0])
    assert np.array_equal(q.vector, a[..., 1:])


@pytest.mark.parametrize("bad", [np.zeros(3), np.zeros((2, 5)), 1.0])
def test_from_array_wrong_last_axis(bad):
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\)"):
        Quaternion.from_array(bad)


def test_product_matches_numpy_batch_and_broadcast(shape):
    p, q = random_unit(shape, 1), random_unit(shape, 2)
    pq = p * q
    assert pq.shape == shape
    flat_p, flat_q = p.as_array().reshape(-1, 4), q.as_array().reshape(-1, 4)
    expected = np.array([(Quaternion.from_array(a) * Quaternion.from_array(b)).as_array() for a, b in zip(flat_p, flat_q)])
    assert np.allclose(pq.as_array().reshape(-1, 4), expected)
    assert (p * one).shape == shape  # broadcasting against a single quaternion


def test_scalar_multiplication_and_division_eq_42():
    q = Quaternion(1, 2, 3, 4)
    assert 2 * q == q * 2 == Quaternion(2, 4, 6, 8)
    assert q / 2 == Quaternion(0.5, 1, 1.5, 2)
    assert Quaternion(2, 0, 0, 0) * q == 2 * q  # eq. 43: a real quaternion acts as a scalar
    lam = np.array([1.0, 2.0, 3.0])
    assert (lam * q).shape == (3,)


def test_quaternion_division_is_refused_clearly():
    with pytest.raises(TypeError, match="ambiguous"):
        Quaternion(1, 2, 3, 4) / Quaternion(1, 0, 0, 0)
    with pytest.raises(ValueError, match="divide a quaternion by zero"):
        Quaternion(1, 2, 3, 4) / 0


def test_normalise_article_example_eq_59_61():
    q = Quaternion(1, 4, 4, -4)
    assert q.norm() == 7
    assert allclose(q.normalized(), Quaternion(1 / 7, 4 / 7, 4 / 7, -4 / 7))
    exact = Quaternion(sympy.Integer(1), 4, 4, -4)
    assert exact.normalized() == Quaternion(sympy.Rational(1, 7), sympy.Rational(4, 7), sympy.Rational(4, 7), sympy.Rational(-4, 7))


def test_real_pure_unit_predicates():
    assert Quaternion(3, 0, 0, 0).is_real() and not Quaternion(3, 1, 0, 0).is_real()
    assert Quaternion(0, 1, 2, 3).is_pure() and not Quaternion(1, 1, 2, 3).is_pure()
    assert Quaternion(0, 0.6, 0.8, 0).is_unit() and not Quaternion(0, 1, 1, 0).is_unit()
    batch = Quaternion.from_array([[0, 1, 0, 0], [1, 1, 0, 0]])
    assert list(batch.is_pure()) == [True, False]


def test_real_and_pure_products_eq_40_46():
    assert Quaternion(2, 0, 0, 0) * Quaternion(3, 0, 0, 0) == Quaternion(6, 0, 0, 0)
    a, b = np.array([1.0, 2, 3]), np.array([-2.0, 0.5, 4])
    prod = Quaternion.pure(a) * Quaternion.pure(b)
    assert np.isclose(prod.scalar, -a @ b) and np.allclose(prod.vector, np.cross(a, b))


def test_dot_and_angle_eq_67_69():
    p, q = Quaternion(1, 0, 0, 0), Quaternion(1, 1, 0, 0)
    assert p.dot(q) == 1
    assert np.isclose(p.angle_to(q), np.pi / 4)
    assert np.isclose(p.angle_to(p), 0)  # clipping keeps acos(1 + ε) finite


def test_exact_identities_on_symbols():
    p, q = quaternion_symbols("p"), quaternion_symbols("q")
    verify(q * q.conjugate(), q.norm_squared(), "q q* = |q|^2")  # eq. 57
    verify(q * q.inverse(), 1, "q q^-1 = 1")  # eq. 63
    verify((p * q).conjugate(), q.conjugate() * p.conjugate(), "(pq)* = q* p*")
    verify((p * q).norm_squared(), p.norm_squared() * q.norm_squared(), "|pq|^2 = |p|^2 |q|^2")
    # eq. 38: the compact form equals the long form eq. 31 computed by the core
    sa, sb = p.scalar, q.scalar
    a, b = sympy.Matrix(p.vector), sympy.Matrix(q.vector)
    compact = Quaternion(sa * sb - a.dot(b), *(sa * b + sb * a + a.cross(b)))
    verify(p * q, compact, "eq. 31 = eq. 38")


def test_non_commutative_symbolically():
    p, q = quaternion_symbols("p"), quaternion_symbols("q")
    diff = (p * q - q * p)
    a, b = sympy.Matrix(p.vector), sympy.Matrix(q.vector)
    verify(diff, Quaternion(0, *(2 * a.cross(b))), "pq − qp = [0, 2 a × b]")


def test_product_against_sympy_quaternion_oracle():
    p, q = quaternion_symbols("p"), quaternion_symbols("q")
    ours = p * q
    theirs = SympyQuaternion(*p.components) * SympyQuaternion(*q.components)
    verify(ours, Quaternion(theirs.a, theirs.b, theirs.c, theirs.d), "product = sympy's")
    verify(q.inverse(), Quaternion(*(lambda r: (r.a, r.b, r.c, r.d))(SympyQuaternion(*q.components).inverse())), "inverse = sympy's")


@given(quaternions(), quaternions(), quaternions())
def test_associative(p, q, r):
    assert allclose((p * q) * r, p * (q * r), rtol=0, atol=CHAIN * p.norm() * q.norm() * r.norm())


@given(quaternions(), quaternions(), quaternions())
def test_distributive(p, q, r):
    assert allclose(p * (q + r), p * q + p * r, rtol=0, atol=CHAIN * p.norm() * (q.norm() + r.norm()))


@given(quaternions(), quaternions())
def test_conjugate_anti_automorphism(p, q):
    assert allclose((p * q).conjugate(), q.conjugate() * p.conjugate(), rtol=0, atol=WELL_CONDITIONED * p.norm() * q.norm())


@given(quaternions(), quaternions())
def test_norm_multiplicative(p, q):
    assert np.isclose((p * q).norm(), p.norm() * q.norm(), rtol=WELL_CONDITIONED, atol=0)


@given(quaternions())
def test_inverse_law(q):
    assert allclose(q * q.inverse(), one, rtol=0, atol=WELL_CONDITIONED)
    assert allclose(q.inverse() * q, one, rtol=0, atol=WELL_CONDITIONED)


@given(quaternions())
@settings(max_examples=200)
def test_exp_log_round_trip(q):
    assert allclose(q.log().exp(), q, rtol=0, atol=EXP_LOG_PER_UNIT * (1 + abs(np.log(q.norm()))) * q.norm())


@given(unit_quaternions())
def test_log_of_unit_is_pure_eq_93(q):
    assert abs(q.log().scalar) <= UNIT


@given(quaternions())
def test_integer_powers_match_products(q):
    n = q.norm()
    for power, expected in ((2, q * q), (-1, q.inverse()), (0, one), (1, q)):  # eq. 94, eq. 95
        size = n**power
        tol = EXP_LOG_PER_UNIT * (1 + abs(np.log(size))) * size
        assert allclose(q**power, expected, rtol=0, atol=tol)


def test_exp_of_zero_and_negative_real_log_are_finite():
    assert ZERO.exp() == one
    log = Quaternion(-2, 0, 0, 0).log()
    assert allclose(log.exp(), Quaternion(-2, 0, 0, 0))


@pytest.mark.parametrize("method", ["inverse", "normalized", "log"])
def test_zero_quaternion_errors(method):
    with pytest.raises(ValueError, match="zero quaternion"):
        getattr(ZERO, method)()
    batch = Quaternion.from_array([[1.0, 0, 0, 0], [0, 0, 0, 0]])
    with pytest.raises(ValueError, match="zero quaternion"):
        getattr(batch, method)()


def test_sympy_components_flow_through_every_operation():
    q = quaternion_symbols("q")
    assert q.is_symbolic and not Quaternion(1, 2, 3, 4).is_symbolic
    assert isinstance((q * q).s, sympy.Expr)
    assert q.as_array().dtype == object and q.vector.shape == (3,)


def test_indexing_and_iteration():
    q = random_unit((5,))
    assert q[1:3].shape == (2,)
    assert len(list(q)) == 5
    with pytest.raises(TypeError):
        len(Quaternion(1, 0, 0, 0))


def test_nan_and_inf_propagate_only_into_algebra_not_rotations():
    from quatbook import rotate

    for bad in (NAN, INF):
        with pytest.raises(ValueError, match="must be a finite number"):
            rotate(bad, [1, 0, 0])


@pytest.mark.parametrize("s", [-3.0, -1.0, 0.5, 1.0])
def test_log_exp_with_a_vector_part_whose_squares_are_denormal(s):
    """Found by hypothesis: with v = 1.6e-158, √(x²) lost digits and q**1 drifted by 5e-9."""
    q = Quaternion(s, 1.6e-158, 0, 0)
    assert allclose(q**1, q, rtol=CHAIN, atol=UNIT)  # the tiny x comes back as rounding: sin(fl(π)) ≠ 0
    assert allclose(q.log().exp(), q, rtol=CHAIN, atol=UNIT)


def test_from_array_takes_a_quaternion_as_it_is():
    q = Quaternion(1.0, 2, 3, 4)
    assert Quaternion.from_array(q) is q


def test_latex_of_an_exact_quaternion_puts_the_scalar_first():
    theta = sympy.Symbol("theta", real=True)
    q = Quaternion(sympy.cos(theta / 2), 0, 0, sympy.sin(theta / 2))
    assert q._repr_latex_() == r"$\cos{\left(\frac{\theta}{2} \right)} + \sin{\left(\frac{\theta}{2} \right)}\,k$"
    assert Quaternion(1, sympy.Symbol("a") - 1, 0, 0)._repr_latex_() == r"$1 + \left(a - 1\right)\,i$"
    assert Quaternion(sympy.Integer(0), 0, 0, 0)._repr_latex_() == "$0$"
    assert Quaternion(1.0, 0, 0, 0)._repr_latex_() is None  # numbers print as numbers
