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
    DEFINITION,
    EXACT_EXAMPLE,
    GENERAL,
    NUMERIC,
    SPECIAL_CASE,
    Verified,
    exact_units,
    vector_symbols,
    verify,
    verify_numerically,
)


def test_verify_passes_true_identities_and_shows_a_check_mark():
    q = quaternion_symbols("q")
    result = verify(q * q.conjugate(), q.norm_squared(), "q q* = |q|^2")
    assert repr(result) == "✔ q q* = |q|^2 (general proof, all real s_q, x_q, y_q, z_q)"
    assert result.kind == GENERAL
    assert result._repr_markdown_() == "✔ q q* = |q|^2 *(general proof, all real s_q, x_q, y_q, z_q)*"


def test_each_verdict_names_its_kind():
    one, i, j, k = exact_units()
    assert verify(i * j * k, -1, "ijk = -1").kind == EXACT_EXAMPLE
    assert verify(I * J * K, -1, "ijk = -1").kind == NUMERIC          # computed with the float units
    assert verify(i * j * k, Quaternion(-1, 0, 0, 0), "ijk = -1").kind == EXACT_EXAMPLE  # a whole-number expectation
    assert verify(Quaternion(0.5, 0, 0, 0) * 2, 1, "½ · 2 = 1").kind == NUMERIC
    theta = sympy.symbols("theta", positive=True)
    x = sympy.symbols("x", real=True)
    assert verify(sympy.Float(1.5) + x, x + sympy.Rational(3, 2), "1.5 + x").kind == NUMERIC
    special = verify(Quaternion(sympy.cos(theta), 0, 0, sympy.sin(theta)).norm_squared(), 1, "|q| = 1", case="the axis k")
    assert special.kind == SPECIAL_CASE
    assert repr(special) == "✔ |q| = 1 (proof for a special case, the axis k; all positive theta)"
    branch = verify(sympy.acos(sympy.cos(theta)).subs(sympy.acos(sympy.cos(theta)), theta), theta, "acos(cos θ) = θ",
                    where="0 < θ < π")
    assert branch.kind == GENERAL and branch.scope == "all positive theta, where 0 < θ < π"
    mixed = verify(x + theta, theta + x, "sum")
    assert mixed.scope == "all positive theta; all real x"
    p, q, r = quaternion_symbols("p"), quaternion_symbols("q"), quaternion_symbols("r")
    assert verify(p * q, p * q).scope == "all real s_p, x_p, y_p, z_p, s_q, x_q, y_q, z_q"
    assert verify((p * q) * r, p * (q * r)).scope == "all real s_p, x_p, y_p, z_p, s_q, x_q, … (12 symbols)"
    with pytest.raises(ValueError, match="kind must be one of"):
        Verified("x", "a hunch")


def test_a_definition_is_its_own_kind_and_needs_symbols_and_exact_input():
    q = quaternion_symbols("q")
    conjugate = Quaternion(q.scalar, *(-q.vector))
    checked = verify(q.conjugate(), conjugate, "eq. 53", definition=True)
    assert checked.kind == DEFINITION
    assert checked.scope == "the code computes it for all real s_q, x_q, y_q, z_q"
    assert verify(q.inverse(), q.conjugate() / q.norm_squared(), "eq. 62", definition=True,
                  where="q ≠ 0").scope.endswith(", where q ≠ 0")
    with pytest.raises(AssertionError, match="does not hold"):   # a wrong definition still fails
        verify(q.conjugate(), q, "not eq. 53", definition=True)
    one, i, j, k = exact_units()
    for lhs, rhs, options in [(i.conjugate(), -i, {}),                       # no symbols: an example, not a definition
                              (I.conjugate(), -I, {}),                       # floats
                              (q.conjugate(), conjugate, {"case": "q = i"})]:
        with pytest.raises(ValueError, match="needs symbols, exact input and no case="):
            verify(lhs, rhs, "eq. 53", definition=True, **options)


def test_numeric_check_states_its_points_and_fails_when_it_should():
    passed = verify_numerically("sin² + cos² = 1", np.sin([0.1, 2.0]) ** 2 + np.cos([0.1, 2.0]) ** 2, [1, 1],
                                at="2 sample angles", atol=1e-15)
    assert passed.kind == NUMERIC and "at 2 sample angles" in repr(passed)
    with pytest.raises(AssertionError, match="fails at 2 points: largest difference 0.1 > tolerance 0.01"):
        verify_numerically("wrong", [1.0, 2.1], [1.0, 2.0], at="2 points", atol=0.01)
    with pytest.raises(AssertionError, match="fails"):
        verify_numerically("nan is not a pass", [np.nan], [0.0], at="1 point", atol=1.0)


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
