"""The laws of quaternion algebra and rotation, checked on every kind of value the core takes.

The ``kind`` fixture (conftest.py) holds the same quaternions p, q, r and vector v as a
single float64 quaternion, as float32, as a batch of three and as exact sympy values.
One law, one test; each runs four times. For exact values a law holds when the
difference simplifies to zero, which is a proof about the very code being taught; for
numbers it holds to the tolerance of the kind (tests/tolerances.py), scaled by the size
of the values compared.
"""

import numpy as np
import pytest
import sympy

from quatbook import from_matrix, rotate, rotate_by_sandwich, slerp, to_matrix


def size(*quaternions):
    """The largest |q| (as a float) of the given quaternions, for scaling a tolerance."""
    return max(float(np.max(np.asarray(q.norm(), dtype=float))) for q in quaternions)


def test_associativity(kind):
    """(p q) r = p (q r): the Hamilton product is associative (§5.5)."""
    p, q, r = kind.p, kind.q, kind.r
    assert kind.close((p * q) * r, p * (q * r), size(p) * size(q) * size(r))


def test_distributivity(kind):
    """p (q + r) = p q + p r."""
    p, q, r = kind.p, kind.q, kind.r
    assert kind.close(p * (q + r), p * q + p * r, size(p) * (size(q) + size(r)))


def test_product_does_not_commute(kind):
    """p q ≠ q p in general (§5.5): the commutator of these p, q is not zero."""
    p, q = kind.p, kind.q
    assert not kind.close(p * q, q * p, size(p) * size(q))


def test_conjugate_of_a_product_reverses_the_order(kind):
    """(p q)* = q* p* (eq. 55)."""
    p, q = kind.p, kind.q
    assert kind.close((p * q).conjugate(), q.conjugate() * p.conjugate(), size(p) * size(q))


def test_norm_is_multiplicative(kind):
    """|p q| = |p| |q| (eq. 57)."""
    for a, b in ((kind.p, kind.q), (kind.q, kind.r), (kind.r, kind.p)):
        assert kind.close((a * b).norm(), a.norm() * b.norm(), size(a) * size(b))


def test_norm_squared_is_q_times_its_conjugate(kind):
    """q q* = |q|² (eq. 54), a real quaternion."""
    for a in (kind.p, kind.q, kind.r):
        product = a * a.conjugate()
        assert kind.close(product.scalar, a.norm_squared(), size(a) ** 2)
        assert kind.close(product.vector, np.zeros(np.shape(product.vector)), size(a) ** 2)


def test_inverse_law(kind):
    """q q⁻¹ = q⁻¹ q = 1 (eq. 63), for unit and non-unit q."""
    for a in (kind.p, kind.q, kind.r):
        one = np.broadcast_to([1, 0, 0, 0], a.shape + (4,))
        assert kind.close(a * a.inverse(), one)
        assert kind.close(a.inverse() * a, one)


def test_inverse_of_a_product(kind):
    """(p q)⁻¹ = q⁻¹ p⁻¹."""
    p, q = kind.p, kind.q
    assert kind.close((p * q).inverse(), q.inverse() * p.inverse(), 1 / (size(p) * size(q)) + 1)


def test_exp_of_log_is_the_identity(kind):
    """exp(log q) = q (eq. 92–93), for unit and non-unit q."""
    for a in (kind.p, kind.q, kind.r):
        assert kind.close(a.log().exp(), a, size(a))


def test_log_of_a_unit_quaternion_is_pure(kind):
    """log [cos θ, sin θ v̂] = [0, θ v̂]: the scalar part of the log of a unit quaternion is 0."""
    for a in (kind.p, kind.q, kind.r):
        assert kind.close(a.normalized().log().scalar, np.zeros(a.shape))


def test_normalized_is_unit(kind):
    """|q / |q|| = 1 (eq. 58)."""
    for a in (kind.p, kind.r):
        assert kind.close(a.normalized().norm(), np.ones(a.shape))


def test_matrix_round_trip(kind):
    """from_matrix(to_matrix(q)) is ±q̂, the same rotation (numbers only: exact input is refused by name)."""
    for a in (kind.p, kind.q, kind.r):
        if kind.exact:
            with pytest.raises(TypeError, match="from_matrix"):
                from_matrix(to_matrix(a))
            continue
        back = from_matrix(to_matrix(a)).as_array()
        unit = a.normalized().as_array()
        sign = np.sign(np.sum(back * unit, axis=-1, keepdims=True))
        assert kind.close(back * sign, unit)


def test_matrix_is_orthogonal_with_determinant_one(kind):
    """R Rᵀ = I and det R = 1 for the matrix of any non-zero q."""
    for a in (kind.p, kind.q, kind.r):
        m = to_matrix(a)
        if kind.exact:
            assert sympy.simplify(m * m.T - sympy.eye(3)) == sympy.zeros(3, 3)
            assert sympy.simplify(m.det() - 1) == 0
        else:
            m = np.asarray(m, dtype=float)
            assert kind.close(m @ np.swapaxes(m, -1, -2), np.broadcast_to(np.eye(3), m.shape))
            assert kind.close(np.linalg.det(m), np.ones(a.shape))


def test_double_cover(kind):
    """q and −q turn every vector alike: rotate(q, v) = rotate(−q, v) (§6)."""
    for a in (kind.p, kind.q, kind.r):
        assert kind.close(rotate(a, kind.v), rotate(-a, kind.v), np.max(np.abs(np.asarray(kind.v, dtype=float))))


def test_rotate_is_the_sandwich_and_the_matrix(kind):
    """rotate(q, v) = vector part of q [0, v] q⁻¹ (eq. 86) = R v."""
    scale = np.max(np.abs(np.asarray(kind.v, dtype=float)))
    for a in (kind.p, kind.q, kind.r):
        turned = rotate(a, kind.v)
        assert kind.close(turned, rotate_by_sandwich(a, kind.v), scale)
        m = to_matrix(a)
        if kind.exact:
            by_matrix = np.array((m * sympy.Matrix(kind.v)).T.tolist()[0], dtype=object)
        else:
            by_matrix = np.einsum("...ij,...j->...i", m, np.asarray(kind.v))
        assert kind.close(turned, by_matrix, scale)


def test_rotate_preserves_length(kind):
    """|q v q⁻¹| = |v|."""
    v = kind.v
    for a in (kind.p, kind.q, kind.r):
        turned = rotate(a, v)
        if kind.exact:
            assert sympy.simplify(sum(c * c for c in turned) - sum(c * c for c in v)) == 0
        else:
            lengths = np.linalg.norm(np.asarray(turned, dtype=float), axis=-1)
            assert kind.close(lengths, np.linalg.norm(np.asarray(v, dtype=float), axis=-1), np.max(lengths))


def test_rotations_compose_as_products(kind):
    """rotate(p q, v) = rotate(p, rotate(q, v)): turning by q, then by p, is turning by p q."""
    p, q, v = kind.p, kind.q, kind.v
    scale = np.max(np.abs(np.asarray(v, dtype=float)))
    assert kind.close(rotate(p * q, v), rotate(p, rotate(q, v)), scale)


def test_slerp_endpoints(kind):
    """slerp(p, q, 0) = p̂ and slerp(p, q, 1) = ±q̂, the sign chosen for the short way (§7)."""
    p, q = kind.p, kind.q
    assert kind.close(slerp(p, q, 0), p.normalized())
    dot = p.dot(q)
    if kind.exact:
        sign = -1 if bool(dot < 0) else 1
    else:
        sign = np.where(np.asarray(dot) < 0, -1.0, 1.0)[..., None]
    assert kind.close(slerp(p, q, 1), q.normalized().as_array() * sign)
    assert kind.close(slerp(p, q, 1, shortest=False), q.normalized())


def test_slerp_stays_on_the_unit_sphere(kind):
    """Every slerp point between two quaternions is a unit quaternion."""
    t = sympy.Rational(1, 3) if kind.exact else 1 / 3
    for a, b in ((kind.p, kind.q), (kind.p, kind.r), (kind.q, kind.r)):
        assert kind.close(slerp(a, b, t).norm_squared(), np.ones(a.shape))
