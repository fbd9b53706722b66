"""symbolic: the helpers that let the chapters prove identities with the core code."""

import numpy as np
import pytest
import sympy

from quatbook import I, J, K, Quaternion
from quatbook.symbolic import (
    difference,
    from_sympy,
    is_identity,
    quaternion_symbols,
    simplify,
    to_sympy,
    vector_symbols,
    verify,
)


def test_verify_passes_true_identities_and_shows_a_check_mark():
    q = quaternion_symbols("q")
    result = verify(q * q.conjugate(), q.norm_squared(), "q q* = |q|^2")
    assert repr(result) == "✔ q q* = |q|^2"
    assert "verified" in result._repr_markdown_()
    assert verify(I * J * K, -1, "ijk = -1")


def test_verify_refuses_false_identities_with_the_leftover():
    p, q = quaternion_symbols("p"), quaternion_symbols("q")
    with pytest.raises(AssertionError, match="pq = qp does not hold"):
        verify(p * q, q * p, "pq = qp")
    assert not is_identity(p * q, q * p)


def test_difference_shapes_must_match():
    with pytest.raises(ValueError, match="cannot compare 4 components with 3"):
        difference(quaternion_symbols("q"), vector_symbols("v"))


def test_round_trip_with_sympys_quaternion():
    q = quaternion_symbols("q")
    assert is_identity(from_sympy(to_sympy(q)), q)
    p = quaternion_symbols("p")
    assert is_identity(from_sympy(to_sympy(p) * to_sympy(q)), p * q)


def test_simplify_each_kind():
    x = sympy.symbols("x", real=True)
    q = Quaternion(sympy.sin(x) ** 2 + sympy.cos(x) ** 2, 0, 0, 0)
    assert simplify(q) == Quaternion(1, 0, 0, 0)
    assert simplify(sympy.Matrix([sympy.sin(x) ** 2 + sympy.cos(x) ** 2])) == sympy.Matrix([1])
    assert simplify(np.array([sympy.sin(x) ** 2 + sympy.cos(x) ** 2], dtype=object))[0] == 1


def test_symbols_are_real():
    q = quaternion_symbols("a")
    assert [str(c) for c in q.components] == ["s_a", "x_a", "y_a", "z_a"]
    assert all(c.is_real for c in q.components)
    assert q.conjugate().conjugate() == q
