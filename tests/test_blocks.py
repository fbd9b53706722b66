"""Large batches are computed block by block (quatbook.kinds.Array.evaluate).

The blocked road must give exactly the numbers, shapes and errors of one call on
the whole batch. Setting BLOCK small makes every test batch go through it.
"""

import numpy as np
import pytest
import sympy

import quatbook
from quatbook import Quaternion, formulas, from_axis_angle, kinds, rotate, slerp, squad, to_matrix


def run_both(monkeypatch, compute):
    """compute() with blocks of 3 elements, and with one block for everything."""
    monkeypatch.setattr(kinds.Array, "BLOCK", 3)
    blocked = compute()
    monkeypatch.setattr(kinds.Array, "BLOCK", 10**9)
    whole = compute()
    return blocked, whole


def as_array(value):
    if isinstance(value, Quaternion):
        return value.as_array()
    return np.asarray(value)


rng = np.random.default_rng(5)
A = rng.normal(size=(40, 4))
B = rng.normal(size=(40, 4))
V = rng.normal(size=(40, 3))
T = rng.random(40)

CASES = {
    "compose": lambda: Quaternion.from_array(A) * Quaternion.from_array(B),
    "compose broadcast": lambda: Quaternion.from_array(A[:, None, :]) * Quaternion.from_array(B[None, :5, :]),
    "inverse": lambda: Quaternion.from_array(A).inverse(),
    "norm_squared": lambda: Quaternion.from_array(A.reshape(5, 8, 4)).norm_squared(),
    "rotate": lambda: rotate(A, V),
    "rotate one q": lambda: rotate(A[0], V),
    "rotate one v": lambda: rotate(A, V[0]),
    "to_matrix": lambda: to_matrix(A.reshape(4, 10, 4)),
    "from_axis_angle": lambda: from_axis_angle(V, 7 * T),
    "slerp": lambda: slerp(A, B, T),
    "slerp scalar t": lambda: slerp(Quaternion.from_array(A), B, 0.25),
    "slerp one q1": lambda: slerp(A[0], B, T),
    "slerp long way, opposite": lambda: slerp(A, -A, T, shortest=False),
    "slerp equal": lambda: slerp(A, A, T),
    "squad": lambda: squad(A, B, A + 0.1 * B, B - 0.1 * A, T),
    "rotate, one block rescaled": lambda: rotate(np.where(np.arange(40)[:, None] == 30, 1e-300 * A, A), V),
    "inverse, one block rescaled": lambda: Quaternion.from_array(np.where(np.arange(40)[:, None] == 7, 1e200 * A, A)).inverse(),
}


@pytest.mark.parametrize("name", CASES)
def test_blocks_give_exactly_the_whole_batch_result(monkeypatch, name):
    blocked, whole = run_both(monkeypatch, CASES[name])
    assert type(blocked) is type(whole)
    blocked, whole = as_array(blocked), as_array(whole)
    assert blocked.shape == whole.shape
    np.testing.assert_array_equal(blocked, whole)


def bad_batch(first_fault, late_fault):
    """40 quaternions with one fault early and another late in the batch."""
    a = A.copy()
    for index, fault in ((1, first_fault), (35, late_fault)):
        if fault == "zero":
            a[index] = 0
        elif fault == "nan":
            a[index, 2] = np.nan
    return a


ERROR_CASES = {
    "to_matrix": lambda a: to_matrix(a),
    "rotate": lambda a: rotate(a, V),
    "rotate, bad vector too": lambda a: rotate(a, np.where(np.arange(40)[:, None] == 2, np.inf, V)),
    "inverse": lambda a: Quaternion.from_array(a).inverse(),
    "slerp q1": lambda a: slerp(a, B, T),
    "slerp q2": lambda a: slerp(B, a, T),
    "slerp both": lambda a: slerp(a, a[::-1], T),
    "squad": lambda a: squad(B, B, a, B, T),
}


@pytest.mark.parametrize("name", ERROR_CASES)
@pytest.mark.parametrize("faults", [("zero", "nan"), ("nan", "zero"), ("zero", None), (None, "nan")])
def test_blocks_raise_the_whole_batch_error(monkeypatch, name, faults):
    """A zero quaternion in the first block and a NaN in a later one: the error of the documented order."""
    a = bad_batch(*faults)
    outcomes = []
    for block in (3, 10**9):
        monkeypatch.setattr(kinds.Array, "BLOCK", block)
        try:
            with np.errstate(all="ignore"):
                ERROR_CASES[name](a)
            outcomes.append(None)  # e.g. the inverse of a NaN quaternion: NaN, as documented
        except ValueError as error:
            outcomes.append(str(error))
    assert outcomes[0] == outcomes[1]
    assert outcomes[1] is not None or (name == "inverse" and "zero" not in faults)


def test_a_rescaled_block_gives_what_each_element_gives_alone(monkeypatch):
    """The careful path scales only the elements that need it, by a power of two: exactly the single results."""
    monkeypatch.setattr(kinds.Array, "BLOCK", 3)
    a = A.copy()
    a[30] *= 1e-300
    a[31] *= 1e250
    batch = rotate(a, V)
    for n in (29, 30, 31, 32):
        np.testing.assert_array_equal(batch[n], rotate(Quaternion(*a[n]), V[n]))


def test_symbolic_components_go_straight_to_the_formula():
    s, x, y, z = sympy.symbols("s x y z", real=True)
    result = kinds.EXACT.evaluate(formulas.hamilton_product, (s, x, y, z, s, -x, -y, -z), "q q*")
    assert sympy.simplify(result[0] - (s**2 + x**2 + y**2 + z**2)) == 0
    assert result[1:] == (0, 0, 0)


def test_from_array_gives_contiguous_components_with_the_same_values():
    q = Quaternion.from_array(A)
    assert all(c.flags.c_contiguous for c in q.components)
    np.testing.assert_array_equal(q.as_array(), A)
    assert Quaternion.from_array([1, 2, 3, 4]) == Quaternion(1, 2, 3, 4)
    assert quatbook.Quaternion.from_array(np.ones((0, 4))).shape == (0,)
