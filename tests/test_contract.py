"""The core's contract (DESIGN.md, "The core's contract (version 2)"), example by example.

Issue 10 lists what an independent review found at the edges of the core: exact input
taking another road, unchecked types, refused lists, extreme magnitudes, lost digits,
NaN getting through, values changing behind the caller's back. Each finding has a
regression test here, asserting either the right answer or a clear error that names
the argument. Then come the functions the review found missing (random rotations,
distances between rotations, means, all 12 Euler sequences) and the return-type rule.
"""

import copy
import math
import pickle
import warnings

import mpmath
import numpy as np
import pytest
import sympy
from scipy.spatial.transform import Rotation
from sympy import Integer, Rational, Symbol, pi, sqrt

import quatbook
from quatbook import (
    ONE,
    I,
    J,
    K,
    Quaternion,
    allclose,
    angular_speed,
    euler_to_matrix,
    from_axis_angle,
    from_euler,
    from_matrix,
    inverse_stereographic_projection,
    is_gimbal_locked,
    isclose,
    lerp,
    make_continuous,
    mean_rotation,
    nlerp,
    random_rotations,
    rotate,
    rotate_by_sandwich,
    rotation_angle,
    rotation_between,
    rotation_distance,
    rotations_taking,
    slerp,
    slerp_by_power,
    slerp_path,
    squad,
    squad_control_points,
    squad_path,
    stereographic_projection,
    to_axis_angle,
    to_euler,
    to_matrix,
)
from tolerances import CHAIN, EPS, PEERS, REFERENCE, STATISTICAL, UNIT, WELL_CONDITIONED

SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
ALL_SEQUENCES = SEQUENCES + [s.lower() for s in SEQUENCES]


# ---------------------------------------------------------------- helpers
def to_float(value):
    """An exact result (Quaternion, sympy value, Matrix, object array, tuple) as float64 numbers."""
    if isinstance(value, Quaternion):
        return to_float(value.as_array())
    if isinstance(value, tuple):
        return tuple(to_float(v) for v in value)
    if isinstance(value, sympy.MatrixBase):
        return np.array(value.evalf(30).tolist(), dtype=float)
    if isinstance(value, np.ndarray) and value.dtype == object:
        return np.vectorize(lambda e: float(sympy.N(e, 30)), otypes=[float])(value)
    if isinstance(value, sympy.Basic):
        return float(sympy.N(value, 30))
    return np.asarray(value, dtype=float)


def floated(arg):
    """The float twin of an exact argument, for calling the same function on numbers."""
    if isinstance(arg, Quaternion):
        return Quaternion.from_array(to_float(arg))
    if isinstance(arg, (list, tuple)):
        return [floated(a) for a in arg]
    if isinstance(arg, (sympy.Basic, np.ndarray)):
        return to_float(arg)
    return arg


def is_exact(value) -> bool:
    """True when a result is of the exact kind (sympy values, object arrays, sympy.Matrix, exact Quaternions)."""
    if isinstance(value, Quaternion):
        return value.is_symbolic
    if isinstance(value, tuple):
        return all(is_exact(v) for v in value)
    if isinstance(value, np.ndarray):
        return value.dtype == object and all(isinstance(e, sympy.Basic) for e in value.flat)
    return isinstance(value, (sympy.Basic, sympy.MatrixBase))


def assert_close(actual, expected, tol, scale=1.0):
    """Element-wise |actual − expected| ≤ tol · scale, for numbers, arrays, tuples or Quaternions."""
    if isinstance(actual, tuple):
        assert len(actual) == len(expected)
        for a, e in zip(actual, expected):
            assert_close(a, e, tol, scale)
        return
    a = actual.as_array() if isinstance(actual, Quaternion) else np.asarray(actual, dtype=float)
    e = expected.as_array() if isinstance(expected, Quaternion) else np.asarray(expected, dtype=float)
    assert a.shape == e.shape, (a.shape, e.shape)
    error = np.max(np.abs(a - e)) if a.size else 0.0
    assert error <= tol * scale, f"error {error:.3g} > {tol * scale:.3g}\nactual   {a!r}\nexpected {e!r}"


def scipy_rotation(q):
    """The scipy Rotation of a quatbook quaternion (scipy is scalar-last)."""
    a = q.as_array() if isinstance(q, Quaternion) else np.asarray(q, dtype=float)
    return Rotation.from_quat(np.roll(a, -1, axis=-1))


def scipy_quaternion(r):
    """A scipy Rotation as a quatbook Quaternion (scalar first)."""
    return Quaternion.from_array(np.roll(r.as_quat(), 1, axis=-1))


# ================================================================ exact input takes the same road
def test_exact_slerp_takes_the_short_way_like_floats():
    """slerp of exact input flips q₂ to −q₂ when q₁·q₂ < 0, exactly as floats do, and lands on the same number."""
    q1, q2 = Quaternion(Integer(1), 0, 0, 0), Quaternion(-sqrt(2) / 2, sqrt(2) / 2, 0, 0)
    exact = slerp(q1, q2, Rational(1, 2))
    numeric = slerp(Quaternion(1.0, 0, 0, 0), Quaternion(-math.sqrt(0.5), math.sqrt(0.5), 0, 0), 0.5)
    assert exact.is_symbolic
    assert to_float(exact.dot(q1)) > 0  # the short way: the midpoint stays on q₁'s side
    assert_close(to_float(exact), numeric, WELL_CONDITIONED)
    assert_close(to_float(exact), [math.cos(math.pi / 8), -math.sin(math.pi / 8), 0, 0], WELL_CONDITIONED)


def test_exact_long_way_slerp_matches_floats_too():
    """With shortest=False exact and float slerp both take the long way, to the same point."""
    q1, q2 = Quaternion(Integer(1), 0, 0, 0), Quaternion(-sqrt(2) / 2, sqrt(2) / 2, 0, 0)
    exact = slerp(q1, q2, Rational(1, 3), shortest=False)
    numeric = slerp(floated(q1), floated(q2), 1 / 3, shortest=False)
    assert exact.is_symbolic
    assert_close(to_float(exact), numeric, WELL_CONDITIONED)


@pytest.mark.parametrize("t", [Rational(1, 3), Integer(0), Integer(1), Symbol("t", real=True)], ids=str)
def test_exact_slerp_between_equal_inputs_is_that_input(t):
    """slerp(q, q, t) = q for exact q: no 0/0 from sin θ = 0, not even for a symbolic t."""
    for q in (Quaternion(Integer(1), 0, 0, 0), Quaternion(sqrt(2) / 2, 0, 0, sqrt(2) / 2)):
        result = slerp(q, q, t)
        assert result.is_symbolic
        assert result == q
        assert not any(c.has(sympy.nan, sympy.zoo) for c in result.components)


def test_exact_slerp_with_a_symbolic_t_is_the_great_arc():
    """slerp(1, [cos π/4, sin π/4 k], t) = [cos(πt/4), sin(πt/4) k] as an expression in t."""
    t = Symbol("t", real=True)
    result = slerp(Quaternion(Integer(1), 0, 0, 0), Quaternion(sqrt(2) / 2, 0, 0, sqrt(2) / 2), t)
    expected = Quaternion(sympy.cos(pi * t / 4), 0, 0, sympy.sin(pi * t / 4))
    assert result == expected


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda a: Quaternion(a, 0, 0, 0) * Quaternion(0.5, 0, 0, 0), "float 0.5"),
        (lambda a: Quaternion(a, 0, 0, 0) + Quaternion(0.5, 0, 0, 0), "float 0.5"),
        (lambda a: Quaternion(a, 0, 0, 0) * 0.5, "the scalar"),
        (lambda a: Quaternion(a, 0.5, 0, 0), "component x"),
        (lambda a: Quaternion(a, 0, 0, 0) * Quaternion.from_array(np.array([[1.0, 0, 0, 0], [0, 0.5, 0, 0]])), r"index \(1,\)"),
        (lambda a: slerp(Quaternion(Integer(1), 0, 0, 0), Quaternion(0, a, 0, 0), 0.5), r"\bt\b"),
        (lambda a: rotate(Quaternion(a, 0, 0, 0), [0.5, 0, 0]), "vector to rotate"),
        (lambda a: from_axis_angle([a, 0, 0], 0.5), "the angle"),
        (lambda a: from_euler(a, 0.5, 0), "second angle"),
        (lambda a: rotate(Quaternion(math.sqrt(0.5), 0, 0, math.sqrt(0.5)), [a, 0, 0]), "rotation quaternion"),
    ],
    ids=["product", "sum", "scalar", "constructor", "batch", "slerp t", "rotate v", "axis-angle", "euler", "float q, exact v"],
)
def test_mixing_exact_with_a_non_whole_float_is_refused(call, name):
    """A float that is not a whole number meeting an exact value is a TypeError naming it: no silent float contamination."""
    a = Symbol("a", real=True)
    with pytest.raises(TypeError, match=name):
        call(a)


def test_whole_number_floats_join_exact_work():
    """Whole-number floats (quatbook.I, 2.0, a float batch of 0s and 1s) become sympy Integers next to exact values."""
    a = Symbol("a", real=True)
    q = Quaternion(a, 0, 0, 0)
    assert (q * I).is_symbolic and q * I == Quaternion(0, a, 0, 0)
    assert (I * q) == Quaternion(0, a, 0, 0)
    assert q * 2.0 == Quaternion(2 * a, 0, 0, 0)
    assert all(isinstance(c, sympy.Basic) for c in (q * 2.0).components)
    assert Quaternion(a, 1.0, 0, 0) == Quaternion(a, Integer(1), 0, 0)
    batch = q * Quaternion.from_array(np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0]]))
    assert batch.is_symbolic and batch.shape == (2,)
    assert batch[1] == Quaternion(0, a, 0, 0)
    assert (quatbook.K * quatbook.J).is_symbolic is False  # floats alone stay floats


Q_EXACT = Quaternion(sqrt(2) / 2, 0, 0, sqrt(2) / 2)
P_EXACT = Quaternion(sqrt(3) / 2, Rational(1, 2), 0, 0)
R_EXACT = Quaternion(Rational(1, 2), Rational(1, 2), Rational(1, 2), Rational(1, 2))
ONE_EXACT = Quaternion(Integer(1), 0, 0, 0)
KEYS_EXACT = Quaternion.from_array(
    np.array([[1, 0, 0, 0], [sqrt(2) / 2, 0, 0, sqrt(2) / 2], [0, 0, 0, 1], [Rational(1, 2)] * 4], dtype=object)
)
FLIPPED_EXACT = Quaternion.from_array(np.array([[1, 0, 0, 0], [-sqrt(3) / 2, 0, -Rational(1, 2), 0]], dtype=object))

EXACT_CALLS = {
    "squad": (squad, (ONE_EXACT, Q_EXACT, ONE_EXACT, Q_EXACT, Rational(1, 3))),
    "squad with controls": (squad, (ONE_EXACT, Q_EXACT, ONE_EXACT, R_EXACT, Rational(1, 2))),
    "nlerp": (nlerp, (ONE_EXACT, Q_EXACT, Rational(1, 2))),
    "nlerp long": (lambda a, b, t: nlerp(a, b, t, shortest=False), (P_EXACT, -Q_EXACT, Rational(1, 4))),
    "to_axis_angle": (to_axis_angle, (Q_EXACT,)),
    "to_axis_angle identity": (to_axis_angle, (ONE_EXACT,)),
    "euler_to_matrix": (euler_to_matrix, (pi / 2, pi / 3, pi / 4)),
    "euler_to_matrix zxz": (lambda a, b, c: euler_to_matrix(a, b, c, seq="zxz"), (pi / 6, pi / 3, -pi / 4)),
    "rotation_between": (rotation_between, ([Integer(1), 0, 0], [0, 1, 0])),
    "rotation_between oblique": (rotation_between, ([Integer(1), 2, 2], [2, -1, 2])),
    "rotation_between opposite": (rotation_between, ([Integer(0), 3, 4], [0, -3, -4])),
    "make_continuous": (make_continuous, (FLIPPED_EXACT,)),
    "squad_control_points": (squad_control_points, (KEYS_EXACT,)),
    "slerp": (slerp, (P_EXACT, R_EXACT, Rational(2, 5))),
    "lerp": (lerp, (P_EXACT, R_EXACT, Rational(2, 5))),
    "slerp_by_power": (slerp_by_power, (P_EXACT, R_EXACT, Rational(2, 5))),
    "from_euler": (from_euler, (pi / 2, pi / 3, pi / 4)),
    "from_euler xyx": (lambda a, b, c: from_euler(a, b, c, seq="xyx"), (pi / 5, pi / 3, pi / 7)),
    "from_axis_angle": (from_axis_angle, ([Integer(1), 2, 2], pi / 3)),
    "rotate": (rotate, (R_EXACT, [Integer(1), -2, 3])),
    "rotate_by_sandwich": (rotate_by_sandwich, (R_EXACT, [Integer(1), -2, 3])),
    "to_matrix": (to_matrix, (P_EXACT * R_EXACT,)),
    "rotation_angle": (rotation_angle, (P_EXACT, R_EXACT)),
    "rotation_angle opposite sign": (rotation_angle, (P_EXACT, -R_EXACT)),
    "rotation_distance": (rotation_distance, (P_EXACT, R_EXACT)),
    "angle_to": (lambda a, b: a.angle_to(b), (P_EXACT, R_EXACT)),
    "inverse": (lambda a: a.inverse(), (Quaternion(1, Rational(1, 2), -2, 3),)),
    "normalized": (lambda a: a.normalized(), (Quaternion(1, Rational(1, 2), -2, 3),)),
    "exp": (lambda a: a.exp(), (Quaternion(Rational(1, 2), 0, pi / 3, 0),)),
    "log": (lambda a: a.log(), (Quaternion(Integer(1), 1, 0, 0),)),
    "power": (lambda a, t: a ** t, (P_EXACT, Rational(3, 2))),
    "stereographic_projection": (stereographic_projection, (P_EXACT * R_EXACT,)),
    "stereographic_projection s < 0": (stereographic_projection, (Quaternion(-sqrt(3), 0, 1, Rational(1, 2)),)),
    "inverse_stereographic_projection": (inverse_stereographic_projection, ([Rational(1, 2), -2, 3],)),
    "rotations_taking": (rotations_taking, ([Integer(1), 2, 2], [2, -1, 2], pi / 3)),
}


@pytest.mark.parametrize("name", list(EXACT_CALLS))
def test_exact_input_works_and_agrees_with_floats(name):
    """Every function that takes exact input returns an exact result equal (as a number) to the float result."""
    function, args = EXACT_CALLS[name]
    exact = function(*args)
    assert is_exact(exact), f"{name} returned {exact!r}"
    numeric = function(*(floated(a) for a in args))
    assert_close(to_float(exact), numeric, CHAIN)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: to_euler(Q_EXACT), "to_euler"),
        (lambda: to_euler(Q_EXACT, seq="zxz"), "to_euler"),
        (lambda: from_matrix(sympy.eye(3)), "from_matrix"),
        (lambda: from_matrix(np.eye(3, dtype=int).astype(object) * Integer(1)), "from_matrix"),
        (lambda: mean_rotation(KEYS_EXACT), "mean_rotation"),
        (lambda: is_gimbal_locked(pi / 2), "is_gimbal_locked"),
        (lambda: angular_speed(KEYS_EXACT, 1), "angular_speed"),
        (lambda: squad_path(KEYS_EXACT, 1), "path"),
        (lambda: slerp_path(KEYS_EXACT, 1), "path"),
    ],
    ids=["to_euler", "to_euler zxz", "from_matrix Matrix", "from_matrix objects", "mean_rotation",
         "is_gimbal_locked", "angular_speed", "squad_path", "slerp_path"],
)
def test_functions_that_need_numbers_refuse_exact_input_by_name(call, name):
    """A function that cannot work exactly says so with a TypeError that names it."""
    with pytest.raises(TypeError, match=name):
        call()


def test_object_array_of_symbols_keeps_its_batch_shape():
    """An object array of symbols of shape (2, 4) is a batch of two exact quaternions, not one of shape ()."""
    symbols = sympy.symbols("s x y z t u v w", real=True)
    q = Quaternion.from_array(np.array(symbols, dtype=object).reshape(2, 4))
    assert q.shape == (2,) and q.is_symbolic
    assert q[0] == Quaternion(*symbols[:4]) and q[1] == Quaternion(*symbols[4:])
    assert (q * I).shape == (2,)


# ================================================================ types are checked where they enter
@pytest.mark.parametrize("dtype", [np.int8, np.uint8, np.int16, np.int32, np.int64])
def test_integer_arrays_rotate_without_overflow(dtype):
    """rotate(int8 [100, 100, 0, 0], [0, 1, 0]) is a quarter turn about x: [0, 0, 1] (ints become floats first)."""
    q = np.array([100, 100, 0, 0], dtype=dtype)
    assert_close(rotate(q, [0, 1, 0]), [0, 0, 1], WELL_CONDITIONED)
    assert_close(rotate(q, np.array([0, 100, 0], dtype=dtype)), [0, 0, 100], WELL_CONDITIONED, 100)
    assert_close(to_matrix(q), [[1, 0, 0], [0, 0, -1], [0, 1, 0]], WELL_CONDITIONED)
    assert Quaternion.from_array(q).norm_squared() == 20000


def test_huge_int64_components_are_floats_before_arithmetic():
    """int64 components near 2⁶² would overflow in integer arithmetic; as floats they normalise fine."""
    q = Quaternion.from_array(np.array([2**62, 2**62, 0, 0], dtype=np.int64))
    assert_close(q.normalized(), [math.sqrt(0.5), math.sqrt(0.5), 0, 0], UNIT)


def test_bools_become_floats():
    """Quaternion(True, False, False, True) is [1., 0., 0., 1.]: its normalisation is a unit quaternion."""
    q = Quaternion(True, False, False, True)
    assert all(type(c) is float for c in q.components)
    n = q.normalized()
    assert abs(n.norm() - 1) <= UNIT
    assert_close(n, [math.sqrt(0.5), 0, 0, math.sqrt(0.5)], UNIT)
    batch = Quaternion.from_array(np.array([[True, False, False, True]] * 2))
    assert batch.dtype == np.float64
    assert_close(batch.normalized().norm(), [1, 1], UNIT)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: Quaternion(1j, 0, 0, 0), "scalar part s"),
        (lambda: Quaternion(1, complex(2, 0), 0, 0), "component x"),
        (lambda: Quaternion(1, 0, 0, np.complex128(1)), "component z"),
        (lambda: Quaternion(sympy.I, 0, 0, 0), "scalar part s"),
        (lambda: Quaternion(1 + sympy.I, 0, 0, 0), "scalar part s"),
        (lambda: Quaternion.from_array(np.array([1, 0, 0, 0], dtype=complex)), "quaternion array"),
        (lambda: rotate(ONE, [1j, 0, 0]), "vector to rotate"),
        (lambda: from_axis_angle([1, 0, 0], 1j), "the angle"),
        (lambda: from_axis_angle([1j, 0, 0], 1), "rotation axis"),
        (lambda: slerp(ONE, I, 0.5j), r"\bt\b"),
        (lambda: from_euler(0, 1j, 0), "second angle"),
        (lambda: ONE * 1j, "the scalar"),
        (lambda: from_matrix(np.eye(3, dtype=complex)), "rotation matrix"),
        (lambda: random_rotations(1j), "size"),
        (lambda: stereographic_projection([1, 0, 1j, 0]), r"\bq\b"),
        (lambda: inverse_stereographic_projection([1j, 0, 0]), "point p"),
        (lambda: rotations_taking([1, 0, 0], [0, 1, 0], 1j), "twist"),
    ],
    ids=["s", "x", "z", "sympy I", "1+I", "from_array", "rotate v", "angle", "axis", "slerp t", "euler",
         "scalar", "from_matrix", "random size", "projection q", "lifted p", "twist"],
)
def test_complex_numbers_are_refused_by_name(call, name):
    """Complex numbers are not real components: a TypeError names the argument (no complex "rotations")."""
    with pytest.raises(TypeError, match=name):
        call()


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: Quaternion("a", "b", "c", "d"), "scalar part s"),
        (lambda: Quaternion(1, "2", 0, 0), "component x"),
        (lambda: Quaternion(None), "scalar part s"),
        (lambda: Quaternion(1, 0, None, 0), "component y"),
        (lambda: Quaternion(object()), "scalar part s"),
        (lambda: Quaternion(sympy.true), "scalar part s"),
        (lambda: Quaternion.from_array(["1", "0", "0", "0"]), "quaternion array"),
        (lambda: Quaternion.from_array([[1, 0, 0, 0], [1, 0, 0]]), "quaternion array"),
        (lambda: rotate(ONE, ["1", 0, 0]), "vector to rotate"),
        (lambda: from_axis_angle([1, 0, 0], "1"), "the angle"),
        (lambda: slerp(ONE, I, "0.5"), r"\bt\b"),
        (lambda: random_rotations("3"), "size"),
        (lambda: random_rotations(3, seed="x"), "seed"),
    ],
    ids=["strings", "str x", "None", "None y", "object", "sympy bool", "str array", "ragged", "rotate v",
         "angle", "slerp t", "random size", "random seed"],
)
def test_strings_none_and_other_objects_are_refused_by_name(call, name):
    """Strings, None and other objects are refused where they enter, with a TypeError naming the argument."""
    with pytest.raises(TypeError, match=name):
        call()


# ================================================================ lists are array_like
def test_from_euler_accepts_lists():
    """from_euler([0, π/2], [0, π/2], 0) is a batch of two, the same as two single calls."""
    q = from_euler([0, np.pi / 2], [0, np.pi / 2], 0)
    assert q.shape == (2,)
    assert_close(q[0], from_euler(0, 0, 0), UNIT)
    assert_close(q[1], from_euler(np.pi / 2, np.pi / 2, 0), UNIT)
    assert_close(euler_to_matrix([0, np.pi / 2], [0, np.pi / 2], 0), q.to_matrix(), WELL_CONDITIONED)


def test_other_functions_accept_lists():
    """Lists work wherever the docstrings say array_like: angles, t, axes, vectors and quaternions."""
    assert from_axis_angle([0, 0, 1], [0.5, 1.0]).shape == (2,)
    assert slerp(ONE, I, [0, 0.5, 1]).shape == (3,)
    assert_close(rotate([[1, 0, 0, 0], [0, 0, 0, 1]], [1, 0, 0]), [[1, 0, 0], [-1, 0, 0]], WELL_CONDITIONED)
    assert_close(to_euler([[1, 0, 0, 0], [1, 0, 0, 0]]), ([0, 0], [0, 0], [0, 0]), UNIT)
    assert_close(to_matrix([[1, 0, 0, 0]]), [np.eye(3)], UNIT)


# ================================================================ extreme magnitudes
def _single_and_batch(values):
    """The same input as one quaternion (the plain-float fast path) and as a batch of two (numpy)."""
    return [("single", np.asarray(values, dtype=float)), ("batch", np.array([values, values], dtype=float))]


@pytest.mark.parametrize("form", ["single", "batch"])
def test_normalizing_huge_components_does_not_overflow(form):
    """Quaternion(6e199, 8e199, 0, 0).normalized() is [0.6, 0.8, 0, 0], not [0, 0, 0, 0] (scaled norm)."""
    q = Quaternion.from_array(dict(_single_and_batch([6e199, 8e199, 0, 0]))[form])
    expected = np.broadcast_to([0.6, 0.8, 0, 0], q.shape + (4,))
    assert_close(q.normalized(), expected, UNIT)
    assert_close(q.norm(), np.broadcast_to(1e200, q.shape), UNIT, 1e200)


@pytest.mark.parametrize("form", ["single", "batch"])
@pytest.mark.parametrize("scale", [1e155, 1e-155, 1e300, 1e-300])
def test_rotate_by_a_huge_or_tiny_quaternion(form, scale):
    """rotate([0, 0, 0, 1e155], v) is the half turn about z, (x, y, z) → (−x, −y, z); likewise for 1e-155."""
    q = dict(_single_and_batch([0, 0, 0, scale]))[form]
    expected = np.broadcast_to([-1.0, -2.0, 3.0], q.shape[:-1] + (3,))
    assert_close(rotate(q, [1, 2, 3]), expected, WELL_CONDITIONED, 3)
    assert_close(rotate_by_sandwich(Quaternion.from_array(q), [1, 2, 3]), expected, WELL_CONDITIONED, 3)


@pytest.mark.parametrize("form", ["single", "batch"])
@pytest.mark.parametrize("scale", [1e-155, 1e155, 1e-300, 1e300])
def test_to_matrix_of_a_huge_or_tiny_quaternion(form, scale):
    """to_matrix of [1, 2, 0, 0]·1e-155 is that of [1, 2, 0, 0] (as numpy-quaternion, quaternionic and scipy give)."""
    q = dict(_single_and_batch([1 * scale, 2 * scale, 0, 0]))[form]
    expected = np.broadcast_to(scipy_rotation([1, 2, 0, 0]).as_matrix(), q.shape[:-1] + (3, 3))
    assert_close(to_matrix(q), expected, PEERS)


@pytest.mark.parametrize("form", ["single", "batch"])
@pytest.mark.parametrize("length", [1e200, 1e-200, 1e300, 1e-300, 5e-324])
def test_from_axis_angle_with_a_huge_or_tiny_axis(form, length):
    """An axis of length 1e200 or 1e-200 is a direction like any other: the result is unit and equals the unit-axis one."""
    axis = dict(_single_and_batch([length, 0, 0]))[form]
    q = from_axis_angle(axis, 1.0)
    expected = from_axis_angle(np.broadcast_to([1.0, 0, 0], axis.shape), 1.0)
    assert_close(q, expected, UNIT)
    assert_close(q.norm(), np.ones(q.shape), UNIT)


@pytest.mark.parametrize("form", ["single", "batch"])
@pytest.mark.parametrize("x", [1e-300, 1.1125369292536007e-308, 5e-324])
def test_log_and_powers_of_a_negative_quaternion_with_a_tiny_vector_part(form, x):
    """log [−1, (x, 0, 0)] for x down to the smallest float is [0, (π, 0, 0)], and its powers stay finite (hypothesis found inf).

    θ/|v| = π/x overflows although θ v̂ = (π, 0, 0) does not: the weight must not be formed on its own.
    """
    q = Quaternion.from_array(dict(_single_and_batch([-1.0, x, 0, 0]))[form])
    expected = np.broadcast_to([0.0, np.pi, 0, 0], q.shape + (4,))
    assert_close(q.log(), expected, WELL_CONDITIONED, np.pi)
    assert_close(q ** -1, np.broadcast_to([-1.0, 0, 0, 0], q.shape + (4,)), WELL_CONDITIONED)
    assert_close(q ** 2, np.broadcast_to([1.0, 0, 0, 0], q.shape + (4,)), WELL_CONDITIONED)
    assert_close(q.log().exp(), q, WELL_CONDITIONED)


# ================================================================ slerp near opposite inputs
def _reference_slerp(q1, q2, t, digits=50):
    """Eq. 98 evaluated with mpmath to `digits` digits, from the exact binary values of the float inputs."""
    with mpmath.workdps(digits):
        a = [mpmath.mpf(float(c)) for c in q1]
        b = [mpmath.mpf(float(c)) for c in q2]
        na, nb = mpmath.sqrt(sum(c * c for c in a)), mpmath.sqrt(sum(c * c for c in b))
        a, b = [c / na for c in a], [c / nb for c in b]
        theta = mpmath.acos(sum(p * q for p, q in zip(a, b)))
        wa, wb = mpmath.sin((1 - t) * theta) / mpmath.sin(theta), mpmath.sin(t * theta) / mpmath.sin(theta)
        return np.array([float(wa * p + wb * q) for p, q in zip(a, b)])


@pytest.mark.parametrize("offset", [1e-4, 1e-7, 1e-9, 1e-12])
def test_long_way_slerp_near_opposite_inputs_stays_unit_and_hits_q2(offset):
    """slerp([1, 0, 0, δ], [−1, 0, 0, 0], t, shortest=False) is unit to 1e-15, matches eq. 98 in 50 digits, and reaches q₂ at t = 1."""
    q1, q2 = [1, 0, 0, offset], [-1, 0, 0, 0]
    for t in np.linspace(0, 1, 11):
        result = slerp(q1, q2, t, shortest=False)
        assert abs(np.linalg.norm(result) - 1) <= UNIT, t
        assert_close(result, _reference_slerp(q1, q2, mpmath.mpf(float(t))), REFERENCE)
    assert_close(slerp(q1, q2, 1.0, shortest=False), q2, REFERENCE)
    assert_close(slerp(np.array([q1] * 3), np.array([q2] * 3), [0.25, 0.5, 1.0], shortest=False)[-1], q2, REFERENCE)


def test_short_way_slerp_near_opposite_inputs_stands_almost_still():
    """With shortest=True the same inputs are nearly the same rotation: the path stays within δ of q₁."""
    q1, q2 = np.array([1, 0, 0, 1e-7]), np.array([-1, 0, 0, 0])
    for t in (0.0, 0.5, 1.0):
        result = slerp(q1, q2, t)
        assert abs(np.linalg.norm(result) - 1) <= UNIT
        assert_close(result, _reference_slerp(q1, -q2, mpmath.mpf(t)), REFERENCE)


# ================================================================ NaN, infinity and None, for every argument
P = from_axis_angle([0, 0, 1], 1.0)
KEYS = Quaternion.from_array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])


def _q(bad):
    """A quaternion array with one bad component (None makes an object list, as a user's list would)."""
    return [1, 0, bad, 0]


#: (what is called, how the error must name the argument). ``bad`` is NaN, ±inf or None.
ARGUMENTS = {
    "Quaternion s": (lambda bad: Quaternion(bad, 0, 0, 0), "scalar part s"),
    "Quaternion x": (lambda bad: Quaternion(1, bad, 0, 0), "component x"),
    "Quaternion y": (lambda bad: Quaternion(1, 0, bad, 0), "component y"),
    "Quaternion z": (lambda bad: Quaternion(1, 0, 0, bad), "component z"),
    "from_array": (lambda bad: Quaternion.from_array(_q(bad)), "quaternion array|component y"),
    "from_array batch": (lambda bad: Quaternion.from_array([[1, 0, 0, 0], _q(bad)]), r"quaternion array|component y.* at index \(1,\)"),
    "from_scalar_vector s": (lambda bad: Quaternion.from_scalar_vector(bad, [0, 0, 1]), "scalar part s"),
    "from_scalar_vector v": (lambda bad: Quaternion.from_scalar_vector(1, [0, bad, 0]), "vector part|component y"),
    "pure": (lambda bad: Quaternion.pure([0, bad, 0]), "vector part|component y"),
    "from_axis_angle axis": (lambda bad: from_axis_angle([1, bad, 0], 1), "rotation axis"),
    "from_axis_angle angle": (lambda bad: from_axis_angle([1, 0, 0], bad), "the angle"),
    "from_axis_angle angles": (lambda bad: from_axis_angle([1, 0, 0], [0.5, bad]), "the angle"),
    "to_axis_angle": (lambda bad: to_axis_angle(_q(bad)), "rotation quaternion"),
    "rotate q": (lambda bad: rotate(_q(bad), [1, 0, 0]), "rotation quaternion"),
    "rotate v": (lambda bad: rotate(P, [1, 0, bad]), "vector to rotate"),
    "rotate v batch": (lambda bad: rotate(P, [[1, 0, 0], [1, 0, bad]]), "vector to rotate"),
    "rotate_by_sandwich q": (lambda bad: rotate_by_sandwich(_q(bad), [1, 0, 0]), "rotation quaternion"),
    "rotate_by_sandwich v": (lambda bad: rotate_by_sandwich(P, [1, 0, bad]), "vector"),
    "to_matrix": (lambda bad: to_matrix(_q(bad)), "rotation quaternion"),
    "from_matrix": (lambda bad: from_matrix([[1, 0, 0], [0, 1, 0], [0, 0, bad]]), "rotation matrix"),
    "from_matrix atol": (lambda bad: from_matrix(np.eye(3), atol=bad), "atol"),
    "from_euler first": (lambda bad: from_euler(bad, 0, 0), "first angle"),
    "from_euler second": (lambda bad: from_euler(0, bad, 0), "second angle"),
    "from_euler third": (lambda bad: from_euler(0, 0, bad), "third angle"),
    "from_euler list": (lambda bad: from_euler([0, bad], 0, 0), "first angle"),
    "euler_to_matrix": (lambda bad: euler_to_matrix(0, 0, bad), "third angle"),
    "to_euler": (lambda bad: to_euler(_q(bad)), "rotation quaternion"),
    "to_euler atol": (lambda bad: to_euler(P, atol=bad), "atol"),
    "is_gimbal_locked": (lambda bad: is_gimbal_locked(bad), "middle angle"),
    "is_gimbal_locked atol": (lambda bad: is_gimbal_locked(0.1, atol=bad), "atol"),
    "rotation_between a": (lambda bad: rotation_between([1, bad, 0], [0, 1, 0]), "first direction"),
    "rotation_between b": (lambda bad: rotation_between([1, 0, 0], [0, 1, bad]), "second direction"),
    "rotation_angle q1": (lambda bad: rotation_angle(_q(bad), P), "q1"),
    "rotation_angle q2": (lambda bad: rotation_angle(P, _q(bad)), "q2"),
    "rotation_distance q1": (lambda bad: rotation_distance(_q(bad), P), "q1"),
    "rotation_distance q2": (lambda bad: rotation_distance(P, _q(bad)), "q2"),
    "isclose q2": (lambda bad: isclose(P, _q(bad)), "q2"),
    "isclose atol": (lambda bad: isclose(P, P, atol=bad), "atol"),
    "allclose q1": (lambda bad: allclose(_q(bad), P), "q1"),
    "mean_rotation q": (lambda bad: mean_rotation([[1, 0, 0, 0], _q(bad)]), "rotations"),
    "mean_rotation weights": (lambda bad: mean_rotation([[1, 0, 0, 0], [0, 1, 0, 0]], [1, bad]), "weights"),
    "lerp t": (lambda bad: lerp(ONE, P, bad), r"\bt\b"),
    "lerp q1": (lambda bad: lerp(_q(bad), P, 0.5), "q1"),
    "nlerp t": (lambda bad: nlerp(ONE, P, bad), r"\bt\b"),
    "nlerp q2": (lambda bad: nlerp(ONE, _q(bad), 0.5), "q2"),
    "slerp t": (lambda bad: slerp(ONE, P, bad), r"\bt\b"),
    "slerp t array": (lambda bad: slerp(ONE, P, [0.5, bad]), r"\bt\b"),
    "slerp q1": (lambda bad: slerp(_q(bad), P, 0.5), "q1"),
    "slerp q2": (lambda bad: slerp(ONE, _q(bad), 0.5), "q2"),
    "slerp_by_power t": (lambda bad: slerp_by_power(ONE, P, bad), r"\bt\b"),
    "slerp_by_power q2": (lambda bad: slerp_by_power(ONE, _q(bad), 0.5), "q2"),
    "squad t": (lambda bad: squad(ONE, P, ONE, P, bad), r"\bt\b"),
    "squad q1": (lambda bad: squad(_q(bad), P, ONE, P, 0.5), "q1"),
    "squad q2": (lambda bad: squad(ONE, _q(bad), ONE, P, 0.5), "q2"),
    "squad s1": (lambda bad: squad(ONE, P, _q(bad), P, 0.5), "s1"),
    "squad s2": (lambda bad: squad(ONE, P, ONE, _q(bad), 0.5), "s2"),
    "squad_control_points": (lambda bad: squad_control_points([[1, 0, 0, 0], _q(bad), [0, 1, 0, 0]]), "keys"),
    "make_continuous": (lambda bad: make_continuous([[1, 0, 0, 0], _q(bad)]), "keys"),
    "squad_path keys": (lambda bad: squad_path([[1, 0, 0, 0], _q(bad)], 0.5), "keys"),
    "squad_path u": (lambda bad: squad_path(KEYS, bad), r"\bu\b"),
    "slerp_path u": (lambda bad: slerp_path(KEYS, bad), r"\bu\b"),
    "angular_speed orientations": (lambda bad: angular_speed([[1, 0, 0, 0], _q(bad)], 1.0), "orientations"),
    "angular_speed dt": (lambda bad: angular_speed(KEYS, bad), r"\bdt\b"),
    "q * λ": (lambda bad: P * bad, "scalar"),
    "λ * q": (lambda bad: bad * P, "scalar"),
    "q + λ": (lambda bad: P + bad, "scalar"),
    "q / λ": (lambda bad: P / bad, "scalar"),
    "q ** t": (lambda bad: P ** bad, "exponent"),
    "q.dot": (lambda bad: P.dot(_q(bad)), "other quaternion"),
    "q.angle_to": (lambda bad: P.angle_to(_q(bad)), "other quaternion"),
    "q.is_unit atol": (lambda bad: P.is_unit(atol=bad), "atol"),
    "q.isclose atol": (lambda bad: P.isclose(P, atol=bad), "atol"),
    "stereographic_projection": (lambda bad: stereographic_projection(_q(bad)), r"\bq\b"),
    "inverse_stereographic_projection": (lambda bad: inverse_stereographic_projection([1, bad, 0]), "point p"),
    "rotations_taking a": (lambda bad: rotations_taking([1, bad, 0], [0, 1, 0], 1.0), "first direction"),
    "rotations_taking b": (lambda bad: rotations_taking([1, 0, 0], [0, 1, bad], 1.0), "second direction"),
    "rotations_taking twist": (lambda bad: rotations_taking([1, 0, 0], [0, 1, 0], bad), "twist"),
    "random_rotations size": (lambda bad: random_rotations(bad), "size"),
    "random_rotations seed": (lambda bad: random_rotations(2, seed=bad), "seed"),
}
#: Arguments whose documented default is None: for them None is not a missing value.
NONE_IS_THE_DEFAULT = {"random_rotations size", "random_rotations seed", "from_matrix atol", "to_euler atol",
                       "is_gimbal_locked atol", "isclose atol", "q.is_unit atol", "q.isclose atol"}
BAD_VALUES = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf, "None": None}


@pytest.mark.parametrize(
    "argument, bad",
    [
        pytest.param(argument, value, id=f"{argument}-{label}")
        for argument in ARGUMENTS
        for label, value in BAD_VALUES.items()
        if not (value is None and argument in NONE_IS_THE_DEFAULT)
    ],
)
def test_nan_inf_and_none_are_refused_naming_the_argument(argument, bad):
    """NaN or ±inf in any argument is a ValueError naming it; None (a missing value) a TypeError naming it. Nothing returns NaN."""
    call, name = ARGUMENTS[argument]
    expected = TypeError if bad is None else ValueError
    with pytest.raises(expected, match=name):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            result = call(bad)
            pytest.fail(f"{argument} with {bad!r} returned {result!r} instead of raising")


ZERO = Quaternion(0, 0, 0, 0)


@pytest.mark.parametrize(
    "call",
    [
        lambda: ZERO.normalized(),
        lambda: ZERO.inverse(),
        lambda: ZERO.log(),
        lambda: ZERO.angle_to(ONE),
        lambda: rotate(ZERO, [1, 0, 0]),
        lambda: rotate_by_sandwich(ZERO, [1, 0, 0]),
        lambda: to_matrix(ZERO),
        lambda: to_axis_angle(ZERO),
        lambda: to_euler(ZERO),
        lambda: slerp(ZERO, ONE, 0.5),
        lambda: nlerp(ONE, ZERO, 0.5),
        lambda: rotation_angle(ONE, ZERO),
        lambda: from_axis_angle([0, 0, 0], 1.0),
        lambda: rotation_between([0, 0, 0], [1, 0, 0]),
        lambda: ONE / 0,
        lambda: Quaternion(Integer(0), 0, 0, 0).inverse(),
    ],
    ids=["normalized", "inverse", "log", "angle_to", "rotate", "sandwich", "to_matrix", "to_axis_angle",
         "to_euler", "slerp", "nlerp", "rotation_angle", "zero axis", "zero direction", "divide by 0", "exact inverse"],
)
def test_zero_where_a_direction_is_needed_is_a_value_error(call):
    """A zero quaternion, axis or divisor where a direction or an inverse is needed is a ValueError saying so: never NaN."""
    with pytest.raises(ValueError, match="zero"):
        call()


def test_nan_in_a_batch_names_the_first_bad_index():
    """A batch error names the first bad index, so that the user can find it."""
    a = np.zeros((5, 4))
    a[:, 0] = 1
    a[3, 2] = np.nan
    with pytest.raises(ValueError, match=r"\(3,\)"):
        Quaternion.from_array(a)
    with pytest.raises(ValueError, match=r"\(3,"):
        rotate(ONE, a[:, 1:])
    with pytest.raises(ValueError, match=r"index \(1,\)"):
        Quaternion.from_array([[1, 0, 0, 0], [0, 0, 0, 0]]).normalized()


# ================================================================ values never change behind your back
def test_construction_copies_the_callers_array():
    """Quaternion.from_array and Quaternion(s, x, y, z) keep a copy: changing the caller's array changes nothing."""
    array = np.array([1.0, 2, 3, 4])
    q = Quaternion.from_array(array)
    array[0] = 9
    assert q == Quaternion(1, 2, 3, 4)
    batch_array = np.array([[1.0, 2, 3, 4], [5, 6, 7, 8]])
    batch = Quaternion.from_array(batch_array)
    s = np.array([1.0, 2.0])
    built = Quaternion(s, 0, 0, 0)
    batch_array[:] = 0
    s[:] = 0
    assert batch.as_array()[1, 3] == 8 and built.s[1] == 2.0
    out = batch.as_array()
    out[:] = -1  # as_array is a new array
    assert batch.as_array()[0, 0] == 1


def test_components_are_read_only():
    """A quaternion's components cannot be assigned, nor can a batch's arrays be written through."""
    q = Quaternion(1.0, 2, 3, 4)
    for name in ("s", "x", "y", "z", "components", "scalar"):
        with pytest.raises(AttributeError):
            setattr(q, name, 5)
    with pytest.raises(AttributeError):
        q.w = 5  # no new attributes either
    batch = Quaternion.from_array(np.ones((3, 4)))
    with pytest.raises(ValueError, match="read-only"):
        batch.s[0] = 5
    with pytest.raises(ValueError, match="read-only"):
        batch.components[1][...] = 5
    exact = Quaternion.from_array(np.array([[1, 0, 0, 0], [0, 1, 0, 0]], dtype=object) * Integer(1))
    with pytest.raises(ValueError, match="read-only"):
        exact.x[0] = 7
    assert batch == Quaternion.from_array(np.ones((3, 4)))


def test_the_constants_cannot_be_changed():
    """After trying quatbook.J.y = 5 (and friends), J * J is still −1 and ijk = −1."""
    for constant in (ONE, I, J, K):
        with pytest.raises(AttributeError):
            constant.y = 5
        with pytest.raises(AttributeError):
            constant.s = 5
    J.vector[1] = 5  # a new array, not J's storage
    J.as_array()[2] = 5
    assert J * J == -ONE and I * J * K == -ONE
    assert J == Quaternion(0, 0, 1, 0)


@pytest.mark.parametrize("make", [lambda: Quaternion.from_array(np.ones((2, 4))), lambda: Quaternion(1.0, 2, 3, 4),
                                  lambda: Quaternion.from_array(np.float32(np.ones((2, 4)))),
                                  lambda: Quaternion.from_array(np.array([[1, 0, 0, 0], [0, 1, 0, 0]], dtype=object) * Integer(1))],
                         ids=["batch", "single", "float32", "exact batch"])
@pytest.mark.parametrize("copy_of", [lambda q: pickle.loads(pickle.dumps(q)), copy.copy, copy.deepcopy],
                         ids=["pickle", "copy", "deepcopy"])
def test_copies_are_as_read_only_as_the_original(make, copy_of):
    """Found by issue 23's review: an unpickled or deep-copied batch had writeable arrays (c.scalar[0] = 99 worked)."""
    q = make()
    c = copy_of(q)
    assert c == q and type(c) is Quaternion and c.dtype == q.dtype
    if c.shape:
        with pytest.raises(ValueError, match="read-only"):
            c.scalar[0] = 99
        with pytest.raises(ValueError):
            c.s.flags.writeable = True
    with pytest.raises(AttributeError):
        c._c = (5.0, 0, 0, 0)


def test_slots_cannot_be_assigned_after_construction():
    """quatbook.ONE._c = (5, 0, 0, 0) was accepted, after which ONE * ONE was 25."""
    for name, value in (("_c", (5.0, 0.0, 0.0, 0.0)), ("_kind", None)):
        with pytest.raises(AttributeError, match="cannot be changed"):
            setattr(ONE, name, value)
        with pytest.raises(AttributeError, match="cannot be changed"):
            delattr(ONE, name)
    assert ONE * ONE == ONE


def test_quaternions_are_not_hashable_since_equality_is_numeric():
    """Quaternions compare by value (sympy-simplified for exact ones), so they are not hashable."""
    with pytest.raises(TypeError):
        hash(Quaternion(1, 0, 0, 0))


# ================================================================ accuracy at least that of peers
@pytest.mark.parametrize("seq", ["ZYX", "zyx", "XYZ", "YZX", "ZXZ", "zxz", "XYX", "yzy"])
@pytest.mark.parametrize("distance", [1e-2, 1e-4, 1e-5, 1e-6])
@pytest.mark.parametrize("side", [1, -1], ids=["upper", "lower"])
def test_to_euler_round_trip_near_gimbal_lock(seq, distance, side):
    """δ from the lock, to_euler reproduces the rotation to 1e-15 and agrees with scipy's as_euler on the same q.

    The angles themselves are ill-conditioned there (an error of eps/δ is unavoidable), so
    they are compared with scipy's on the same input, and their error with scipy's error.
    """
    proper = seq[0].lower() == seq[2].lower()
    if proper:
        middle = distance if side > 0 else np.pi - distance
    else:
        middle = side * (np.pi / 2 - distance)
    angles = np.array([0.3, middle, 0.2])
    q = from_euler(*angles, seq=seq)
    back = np.array(to_euler(q, seq=seq))
    assert rotation_angle(from_euler(*back, seq=seq), q) <= WELL_CONDITIONED
    theirs = scipy_rotation(q).as_euler(seq)
    assert_close(back, theirs, PEERS, 1 + np.abs(theirs).max())
    ours_error, their_error = np.abs(back - angles).max(), np.abs(theirs - angles).max()
    assert ours_error <= 2 * their_error + PEERS


@pytest.mark.parametrize("seq", ["ZYX", "zyx", "ZXZ"])
@pytest.mark.parametrize("distance", [1e-7, 1e-8, 1e-10, 1e-12, 0.0])
def test_to_euler_reproduces_the_rotation_ever_closer_to_the_lock(seq, distance):
    """Closer still, the rotation comes back as well as scipy's (whose angles snap to the lock below ~1e-7)."""
    proper = seq[0].lower() == seq[2].lower()
    angles = (0.3, distance if proper else np.pi / 2 - distance, 0.2)
    q = from_euler(*angles, seq=seq)
    ours = rotation_angle(from_euler(*to_euler(q, seq=seq), seq=seq), q)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy warns that it snapped to the lock
        r = scipy_rotation(q)
        theirs = (Rotation.from_euler(seq, r.as_euler(seq)).inv() * r).magnitude()
    assert ours <= max(2 * theirs, WELL_CONDITIONED)


def _nearest_rotation(m):
    """The rotation nearest to m in the Frobenius norm: U Vᵀ from the SVD m = U Σ Vᵀ."""
    u, _, vt = np.linalg.svd(m)
    return u @ vt


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("noise", [1e-7, 1e-9, 1e-12])
def test_from_matrix_of_a_nearly_orthogonal_matrix_is_the_nearest_rotation(seed, noise):
    """from_matrix(R + noise) is the rotation U Vᵀ nearest to the matrix, to 1e-15 (not 1.5–4 δ away).

    The default atol (1.5e-8, half the digits of float64) takes drift of 1e-9 and 1e-12; drift of
    1e-7 needs a larger atol, and without one is refused by name."""
    rng = np.random.default_rng(seed)
    noisy = Rotation.random(random_state=seed).as_matrix() + noise * rng.normal(size=(3, 3))
    atol = 1e-6 if noise > 1e-8 else None
    assert_close(to_matrix(from_matrix(noisy, atol=atol)), _nearest_rotation(noisy), WELL_CONDITIONED)
    if atol is not None:
        with pytest.raises(ValueError, match="not a rotation.*atol = 1.49e-08"):
            from_matrix(noisy)


def test_from_matrix_nearest_rotation_for_a_batch():
    """The same for a batch with some drifted and some exact matrices."""
    rng = np.random.default_rng(7)
    matrices = Rotation.random(6, random_state=7).as_matrix()
    matrices[::2] += 1e-7 * rng.normal(size=(3, 3, 3))
    assert_close(to_matrix(from_matrix(matrices, atol=1e-6)), _nearest_rotation(matrices), WELL_CONDITIONED)


@pytest.mark.parametrize(
    "matrix",
    [
        Rotation.from_euler("xyz", [0.1, 0.2, 0.3]).as_matrix() + 1e-3,
        np.diag([1.0, 1.0, -1.0]),
        2 * np.eye(3),
        np.zeros((3, 3)),
        np.full((3, 3), 1e200),
        np.diag([1e300, 1.0, 1.0]),
    ],
    ids=["1e-3 off", "reflection", "scaled", "zero", "squares overflow", "one huge entry"],
)
def test_from_matrix_refuses_a_matrix_far_from_a_rotation(matrix):
    """A matrix that is not near any rotation is a ValueError, not a quaternion."""
    with pytest.raises(ValueError, match="not a rotation"):
        from_matrix(matrix)
    with pytest.raises(ValueError, match=r"not a rotation \(at index \(1,\)\)"):
        from_matrix(np.stack([np.eye(3), matrix]))


def _reference_arc(a, b):
    """The angle θ from a to b and the unit axis a × b/|a × b|, from the exact binary values of a and b, in 50 digits."""
    with mpmath.workdps(50):
        a, b = [mpmath.mpf(float(c)) for c in a], [mpmath.mpf(float(c)) for c in b]
        cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        length = mpmath.sqrt(sum(c * c for c in cross))
        theta = mpmath.atan2(length, sum(p * q for p, q in zip(a, b)))
        return theta, np.array([float(c / length) for c in cross])


@pytest.mark.parametrize("eps", [1e-5, 1e-6, 1.4e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12])
@pytest.mark.parametrize("a", [[1.0, 0, 0], [0.48, 0.6, 0.64], [0.0, -2.0, 1e-3]], ids=["x", "oblique", "long"])
def test_rotation_between_near_opposite_vectors_has_no_cliff(a, eps):
    """rotation_between(a, −a + ε n) is the shortest arc to 1e-15 for every ε from 1e-5 to 1e-12 (no fallback to a half turn).

    It turns â onto b̂, by the angle between them: cos θ/2 = s is right to 1e-15 (a half turn
    would give s = 0, an error of about ε/2), and the axis is perpendicular to â. The axis
    direction itself is as accurate as the problem allows: rounding b̂ by eps tilts a × b by eps/ε.
    """
    a = np.array(a)
    n = np.cross(a, [0.0, 0.0, 1.0]) if abs(a[2]) < 0.9 * np.linalg.norm(a) else np.cross(a, [1.0, 0, 0])
    n /= np.linalg.norm(n)
    b = -a + eps * np.linalg.norm(a) * n
    q = rotation_between(a, b)
    assert abs(q.norm() - 1) <= UNIT
    a_hat, b_hat = a / np.linalg.norm(a), b / np.linalg.norm(b)
    assert_close(q.rotate(a_hat), b_hat, WELL_CONDITIONED)
    theta, axis = _reference_arc(a, b)
    assert abs(q.s - float(mpmath.cos(theta / 2))) <= REFERENCE
    assert abs(np.dot(q.vector, a_hat)) <= WELL_CONDITIONED
    assert_close(q.vector / np.linalg.norm(q.vector), axis, REFERENCE / eps)


def test_rotation_between_exactly_opposite_is_a_half_turn_about_a_perpendicular():
    """For b = −a any perpendicular axis is a shortest arc; the one chosen is perpendicular and unit."""
    for a in ([1.0, 0, 0], [0, 0, 2.0], [0.48, 0.6, 0.64]):
        q = rotation_between(a, -np.array(a))
        assert abs(q.s) <= UNIT and abs(q.norm() - 1) <= UNIT
        assert abs(np.dot(q.vector, a)) <= WELL_CONDITIONED
        assert_close(q.rotate(a), -np.array(a), WELL_CONDITIONED, np.linalg.norm(a))


def test_zero_to_a_positive_power_is_zero():
    """Quaternion(0, 0, 0, 0) ** n = 0 for n > 0 (0ⁿ is defined), for floats, batches and exact zero."""
    zero = Quaternion(0, 0, 0, 0)
    for n in (2, 1, 0.5, 3):
        assert zero ** n == zero
    assert Quaternion(Integer(0), 0, 0, 0) ** 2 == Quaternion(0, 0, 0, 0)
    batch = Quaternion.from_array([[0, 0, 0, 0], [0, 1, 0, 0]]) ** 2
    assert batch[0] == zero
    assert_close(batch[1], [-1, 0, 0, 0], WELL_CONDITIONED)  # i² = −1


@pytest.mark.parametrize("n", [0, -1, -0.5])
def test_zero_to_a_non_positive_power_is_refused(n):
    """0⁰ and 0⁻¹ do not exist: ValueError."""
    with pytest.raises(ValueError, match=r"0 \*\* t"):
        Quaternion(0, 0, 0, 0) ** n
    with pytest.raises(ValueError, match=r"0 \*\* t"):
        Quaternion.from_array([[0, 0, 0, 0], [1, 0, 0, 0]]) ** n


# ================================================================ random rotations
def test_random_rotations_are_seeded():
    """Same seed, same rotations; another seed, others; a Generator works as a seed."""
    a, b, c = random_rotations(5, seed=1), random_rotations(5, seed=1), random_rotations(5, seed=2)
    assert a == b and not np.allclose(a.as_array(), c.as_array())
    assert random_rotations(seed=3) == random_rotations(seed=3)
    assert random_rotations(seed=3).shape == () and random_rotations((2, 3), seed=3).shape == (2, 3)
    assert random_rotations(4, seed=np.random.default_rng(9)) == random_rotations(4, seed=np.random.default_rng(9))


def test_random_rotations_are_unit():
    """Every sample is a unit quaternion."""
    assert_close(random_rotations(1000, seed=0).norm(), np.ones(1000), UNIT)


def test_random_rotations_are_uniform():
    """Uniform on the 3-sphere: the mean of q qᵀ is I/4; uniform rotations: the mean angle is π/2 + 2/π."""
    q = random_rotations(20000, seed=12345).as_array()
    assert_close(q.T @ q / len(q), np.eye(4) / 4, STATISTICAL)
    assert_close(q.mean(axis=0), np.zeros(4), STATISTICAL)
    angles = rotation_angle(Quaternion.from_array(q), ONE)
    assert abs(angles.mean() - (np.pi / 2 + 2 / np.pi)) <= STATISTICAL  # Haar measure: density (1 − cos ω)/π


# ================================================================ angle and distance between rotations
def test_rotation_angle_treats_q_and_minus_q_as_one_rotation():
    """rotation_angle(q, −q) = 0, and rotation_angle is symmetric, within [0, π]."""
    q = random_rotations(50, seed=4)
    p = random_rotations(50, seed=5)
    assert_close(rotation_angle(q, -q), np.zeros(50), WELL_CONDITIONED)
    assert_close(rotation_angle(q, p), rotation_angle(p, q), WELL_CONDITIONED)
    assert_close(rotation_angle(q, p), rotation_angle(q, -p), WELL_CONDITIONED)
    angles = rotation_angle(q, p)
    assert np.all((angles >= 0) & (angles <= np.pi))


def test_rotation_angle_against_scipy():
    """rotation_angle(q₁, q₂) = (r₁⁻¹ r₂).magnitude() of scipy, for a batch of random pairs."""
    q1, q2 = random_rotations(200, seed=6), random_rotations(200, seed=7)
    expected = (scipy_rotation(q1).inv() * scipy_rotation(q2)).magnitude()
    assert_close(rotation_angle(q1, q2), expected, PEERS, np.pi)


def _reference_rotation_angle(q1, q2):
    """The rotation angle 2 acos|q̂₁·q̂₂| from the exact binary values of two float quaternions, in 50 digits."""
    with mpmath.workdps(50):
        a, b = [mpmath.mpf(float(c)) for c in q1], [mpmath.mpf(float(c)) for c in q2]
        dot = sum(p * q for p, q in zip(a, b)) / mpmath.sqrt(sum(c * c for c in a) * sum(c * c for c in b))
        return float(2 * mpmath.acos(min(abs(dot), 1)))


@pytest.mark.parametrize("angle", [1e-12, 1e-8, 1e-4, 1.0, np.pi - 1e-6, np.pi - 1e-10])
def test_rotation_angle_is_accurate_for_small_and_half_turn_angles(angle):
    """The angle between two rotations is right to 1e-15 even when tiny, where acos would lose half the digits (1e-8)."""
    q = from_axis_angle([1, 2, 3], 0.4)
    p = q * from_axis_angle([-2, 0, 1], angle)
    expected = _reference_rotation_angle(q.as_array(), p.as_array())
    assert abs(rotation_angle(q, p) - expected) <= WELL_CONDITIONED
    assert abs(rotation_angle(q, -p) - expected) <= WELL_CONDITIONED
    assert abs(expected - angle) <= WELL_CONDITIONED  # p really is that far from q


def test_rotation_distance_is_a_chordal_metric_on_rotations():
    """rotation_distance(q, −q) = 0; symmetric; at most √2; equal to 2 sin(ω/4) for the rotation angle ω."""
    q, p = random_rotations(100, seed=8), random_rotations(100, seed=9)
    assert_close(rotation_distance(q, -q), np.zeros(100), WELL_CONDITIONED)
    d = rotation_distance(q, p)
    assert_close(d, rotation_distance(p, q), WELL_CONDITIONED)
    assert_close(d, rotation_distance(-q, p), WELL_CONDITIONED)
    assert np.all(d <= math.sqrt(2) + UNIT)
    assert_close(d, 2 * np.sin(rotation_angle(q, p) / 4), WELL_CONDITIONED)
    omega = (scipy_rotation(q).inv() * scipy_rotation(p)).magnitude()
    assert_close(d, 2 * np.sin(omega / 4), PEERS)


def test_isclose_and_allclose_with_rotation_true():
    """isclose(q, −q) is False as 4-vectors but True as rotations; allclose gathers a batch."""
    q = random_rotations(4, seed=10)
    flipped = Quaternion.from_array(q.as_array() * np.array([[1], [-1], [1], [-1]]))
    assert list(isclose(q, flipped)) == [True, False, True, False]
    assert list(isclose(q, flipped, rotation=True)) == [True] * 4
    assert not allclose(q, flipped) and allclose(q, flipped, rotation=True)
    assert allclose(q, -q, rotation=True) and not allclose(q, -q)
    nudged = Quaternion.from_array(q.as_array() + 1e-7)
    assert allclose(q, nudged, atol=1e-6) and not allclose(q, nudged, atol=1e-8)
    assert not isclose(q[0], q[1], rotation=True)
    assert type(isclose(q[0], -q[0], rotation=True)) is bool
    assert q[0].isclose(-q[0], rotation=True)
    assert isclose(Q_EXACT, -Q_EXACT, rotation=True) and not isclose(Q_EXACT, -Q_EXACT)


# ================================================================ the mean of several rotations
def test_mean_of_symmetric_perturbations_is_the_centre_even_with_flipped_signs():
    """q e^(±δ), with random signs flipped (q ≡ −q), average to q exactly: the 4×4 matrix of Markley's method does not see signs."""
    centre = from_axis_angle([1, -1, 2], 0.7)
    rng = np.random.default_rng(11)
    deltas = 0.05 * rng.normal(size=(20, 3))
    turns = Quaternion.pure(np.concatenate([deltas, -deltas])).exp()
    samples = (centre * turns).as_array() * rng.choice([-1, 1], size=(40, 1))
    mean = mean_rotation(Quaternion.from_array(samples))
    assert np.array_equal(mean_rotation(samples), mean.as_array())  # plain arrays in, a plain array out
    assert mean.s >= 0
    assert rotation_angle(mean, centre) <= WELL_CONDITIONED
    assert abs(mean.norm() - 1) <= UNIT


def test_mean_rotation_weights():
    """Weights pull the mean: (w, 0) gives the first rotation; (3, 1) between two turns about one axis lies nearer the first."""
    a, b = from_axis_angle([0, 0, 1], 0.0), from_axis_angle([0, 0, 1], 1.0)
    both = Quaternion.from_array(np.stack([a.as_array(), b.as_array()]))
    assert rotation_angle(mean_rotation(both, [1, 0]), a) <= WELL_CONDITIONED
    assert rotation_angle(mean_rotation(both, [0, 2]), b) <= WELL_CONDITIONED
    assert rotation_angle(mean_rotation(both), from_axis_angle([0, 0, 1], 0.5)) <= WELL_CONDITIONED
    angle = rotation_angle(mean_rotation(both, [3, 1]), a)
    assert 0 < angle < 0.5
    theirs = scipy_quaternion(scipy_rotation(both).mean(weights=[3, 1]))
    assert rotation_angle(mean_rotation(both, [3, 1]), theirs) <= WELL_CONDITIONED
    with pytest.raises(ValueError, match="weights"):
        mean_rotation(both, [-1, 2])
    with pytest.raises(ValueError, match="weights"):
        mean_rotation(both, [0, 0])


@pytest.mark.parametrize("seed", range(4))
def test_mean_rotation_against_scipy(seed):
    """Markley's mean agrees with scipy's Rotation.mean for random clusters, with and without weights."""
    rng = np.random.default_rng(seed)
    centre = random_rotations(seed=seed)
    samples = centre * Quaternion.pure(0.3 * rng.normal(size=(15, 3))).exp()
    weights = rng.random(15)
    for w in (None, weights):
        ours = mean_rotation(samples, w)
        theirs = scipy_quaternion(scipy_rotation(samples).mean(weights=w))
        assert rotation_angle(ours, theirs) <= WELL_CONDITIONED


# ================================================================ all 12 Euler sequences
ANGLES = np.random.default_rng(13).uniform(-np.pi, np.pi, size=(60, 3)) * [1, 0.5, 1]


def _angles_for(seq):
    """Random angles inside the range of seq: the middle in [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler)."""
    angles = ANGLES.copy()
    if seq[0].lower() == seq[2].lower():
        angles[:, 1] = np.abs(angles[:, 1]) * 2
    return angles


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_from_euler_and_euler_to_matrix_against_scipy(seq):
    """from_euler and euler_to_matrix give scipy's rotation for every sequence, intrinsic (upper) and extrinsic (lower)."""
    angles = _angles_for(seq)
    q = from_euler(angles[:, 0], angles[:, 1], angles[:, 2], seq=seq)
    r = Rotation.from_euler(seq, angles)
    assert_close(rotation_angle(q, scipy_quaternion(r)), np.zeros(len(angles)), PEERS)
    assert_close(euler_to_matrix(angles[:, 0], angles[:, 1], angles[:, 2], seq=seq), r.as_matrix(), PEERS)
    assert_close(q.to_matrix(), r.as_matrix(), PEERS)
    single = from_euler(*angles[0], seq=seq)
    assert_close(single, q[0], UNIT)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_to_euler_against_scipy(seq):
    """to_euler gives scipy's angles (as_euler) for every sequence on the same quaternions, and round trips."""
    angles = _angles_for(seq)
    q = from_euler(angles[:, 0], angles[:, 1], angles[:, 2], seq=seq)
    back = np.stack(to_euler(q, seq=seq), axis=-1)
    assert_close(back, scipy_rotation(q).as_euler(seq), PEERS, 2 * np.pi)
    assert_close(back, angles, PEERS, 2 * np.pi)
    single = to_euler(q[0], seq=seq)
    assert_close(single, tuple(back[0]), UNIT)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
@pytest.mark.parametrize("lock", ["upper", "lower"])
def test_gimbal_lock_in_every_sequence(seq, lock):
    """At the lock (±π/2 for Tait–Bryan, 0 or π for proper Euler) the rotation is reproduced and the third angle is 0."""
    proper = seq[0].lower() == seq[2].lower()
    middle = {(False, "upper"): np.pi / 2, (False, "lower"): -np.pi / 2, (True, "upper"): 0.0, (True, "lower"): np.pi}[
        (proper, lock)
    ]
    q = from_euler(0.7, middle, -0.4, seq=seq)
    first, second, third = to_euler(q, seq=seq)
    assert third == 0
    assert abs(second - middle) <= WELL_CONDITIONED * 4
    assert rotation_angle(from_euler(first, second, third, seq=seq), q) <= WELL_CONDITIONED
    assert is_gimbal_locked(second, seq=seq)


def test_intrinsic_and_extrinsic_differ_and_are_reverses():
    """'ZYX' intrinsic equals 'xyz' extrinsic with the angles reversed, and differs from 'zyx' extrinsic."""
    a, b, c = 0.3, -0.5, 1.1
    assert rotation_angle(from_euler(a, b, c, seq="ZYX"), from_euler(c, b, a, seq="xyz")) <= WELL_CONDITIONED
    assert rotation_angle(from_euler(a, b, c, seq="ZYX"), from_euler(a, b, c, seq="zyx")) > 0.1


@pytest.mark.parametrize("seq", ["ZZY", "xyzx", "xYz", "abc", "", 3, None])
def test_invalid_sequences_are_refused(seq):
    """A sequence must be three axes, all upper or all lower case, no axis twice in a row."""
    with pytest.raises(ValueError, match="seq"):
        from_euler(0, 0, 0, seq=seq)
    with pytest.raises(ValueError, match="seq"):
        to_euler(ONE, seq=seq)


# ================================================================ the return-type rule
SINGLE = Quaternion(1.0, 2, 3, 4)
UNIT_Q = from_axis_angle([1, 2, 2], 0.8)


@pytest.mark.parametrize(
    "call",
    [
        lambda: SINGLE.norm(),
        lambda: SINGLE.norm_squared(),
        lambda: SINGLE.dot(UNIT_Q),
        lambda: SINGLE.angle_to(UNIT_Q),
        lambda: SINGLE.s,
        lambda: SINGLE.scalar,
        lambda: rotation_angle(SINGLE, UNIT_Q),
        lambda: rotation_distance(SINGLE, UNIT_Q),
        lambda: to_axis_angle(UNIT_Q)[1],
        lambda: to_euler(UNIT_Q)[0],
        lambda: to_euler(UNIT_Q, seq="zxz")[1],
        lambda: Quaternion.from_array(np.array([1.0, 2, 3, 4])).x,
        lambda: Quaternion(np.float64(1), 0, 0, 0).s,
        lambda: Quaternion.from_array(np.eye(4))[2].y,
    ],
    ids=["norm", "norm_squared", "dot", "angle_to", "s", "scalar", "rotation_angle", "rotation_distance",
         "axis-angle angle", "to_euler", "to_euler zxz", "from_array x", "np.float64", "indexed"],
)
def test_a_single_float64_quaternion_gives_python_floats(call):
    """Scalars of one float64 quaternion are plain Python floats (not numpy scalars, not 0-d arrays)."""
    assert type(call()) is float


@pytest.mark.parametrize(
    "call",
    [
        lambda: SINGLE.is_unit(),
        lambda: SINGLE.is_pure(),
        lambda: SINGLE.is_real(),
        lambda: isclose(SINGLE, UNIT_Q),
        lambda: allclose(SINGLE, UNIT_Q),
        lambda: is_gimbal_locked(0.3),
    ],
    ids=["is_unit", "is_pure", "is_real", "isclose", "allclose", "is_gimbal_locked"],
)
def test_a_single_float64_quaternion_gives_python_bools(call):
    """Truth values of one float64 quaternion are plain Python bools, like its scalars are Python floats."""
    assert type(call()) is bool


def test_single_float64_quaternion_values_and_vectors():
    """Quaternion-valued results are single Quaternions; vectors and matrices are float64 ndarrays."""
    for result in (SINGLE * UNIT_Q, SINGLE.normalized(), SINGLE.inverse(), SINGLE.exp(), SINGLE.log(), SINGLE ** 0.5,
                   slerp(SINGLE, UNIT_Q, 0.3), nlerp(SINGLE, UNIT_Q, 0.3), from_axis_angle([0, 0, 1], 1.0),
                   from_euler(0.1, 0.2, 0.3), from_matrix(np.eye(3)), rotation_between([1, 0, 0], [0, 1, 0]),
                   random_rotations(seed=0), mean_rotation(Quaternion.from_array([[1, 0, 0, 0], [0, 1, 0, 0]]))):
        assert isinstance(result, Quaternion) and result.shape == () and result.dtype == np.float64
        assert all(type(c) is float for c in result.components)
    for result, shape in ((rotate(UNIT_Q, [1, 0, 0]), (3,)), (to_matrix(UNIT_Q), (3, 3)), (UNIT_Q.vector, (3,)),
                          (to_axis_angle(UNIT_Q)[0], (3,)), (euler_to_matrix(0.1, 0.2, 0.3), (3, 3)),
                          (UNIT_Q.as_array(), (4,))):
        assert isinstance(result, np.ndarray) and result.dtype == np.float64 and result.shape == shape


def test_arrays_in_arrays_out_quaternions_in_quaternions_out():
    """A quaternion-valued function given its quaternions as plain arrays returns an array [..., 4]."""
    a, b = np.array([1.0, 0, 0, 0]), np.array([0.0, 1, 0, 0])
    for function in (slerp, nlerp, lerp, slerp_by_power):
        assert isinstance(function(a, b, 0.5), np.ndarray) and function(a, b, 0.5).shape == (4,)
        assert isinstance(function(Quaternion.from_array(a), b, 0.5), Quaternion)
    assert isinstance(squad(a, b, a, b, 0.5), np.ndarray)
    assert isinstance(make_continuous(np.stack([a, -a])), np.ndarray)
    assert isinstance(squad_control_points(np.stack([a, b, a])), np.ndarray)


def test_a_batch_gives_arrays():
    """Scalars of a batch are ndarrays of the batch shape."""
    q = random_rotations((2, 3), seed=1)
    for value in (q.norm(), q.dot(q), rotation_angle(q, ONE), rotation_distance(q, ONE), to_axis_angle(q)[1], to_euler(q)[2]):
        assert isinstance(value, np.ndarray) and value.shape == (2, 3) and value.dtype == np.float64
    assert rotate(q, [1, 0, 0]).shape == (2, 3, 3) and to_matrix(q).shape == (2, 3, 3, 3)


F32 = Quaternion.from_array(np.array([1, 2, 3, 4], dtype=np.float32))
G32 = Quaternion.from_array(np.array([0.5, -0.5, 0.5, 0.5], dtype=np.float32))
B32 = Quaternion.from_array(np.random.default_rng(3).normal(size=(5, 4)).astype(np.float32))

FLOAT32_CALLS = {
    "product": lambda q, p: q * p,
    "scalar product": lambda q, p: 2.5 * q,
    "sum": lambda q, p: q + p,
    "conjugate": lambda q, p: q.conjugate(),
    "normalized": lambda q, p: q.normalized(),
    "inverse": lambda q, p: q.inverse(),
    "norm": lambda q, p: q.norm(),
    "dot": lambda q, p: q.dot(p),
    "exp": lambda q, p: (q / 10).exp(),
    "log": lambda q, p: q.log(),
    "power": lambda q, p: q ** 0.5,
    "rotate": lambda q, p: rotate(q, np.array([1, 0, 0], dtype=np.float32)),
    "rotate list": lambda q, p: rotate(q, [1, 0, 0]),
    "to_matrix": lambda q, p: to_matrix(q),
    "slerp": lambda q, p: slerp(q, p, np.float32(0.3)),
    "slerp python t": lambda q, p: slerp(q, p, 0.3),
    "nlerp": lambda q, p: nlerp(q, p, 0.3),
    "squad": lambda q, p: squad(q, p, q, p, 0.3),
    "to_axis_angle": lambda q, p: to_axis_angle(q)[1],
    "to_euler": lambda q, p: to_euler(q)[0],
    "rotation_angle": lambda q, p: rotation_angle(q, p),
}


@pytest.mark.parametrize("batch", [False, True], ids=["single", "batch"])
@pytest.mark.parametrize("name", list(FLOAT32_CALLS))
def test_float32_is_kept_end_to_end(name, batch):
    """float32 quaternions give float32 results: Quaternions, vectors, matrices and scalars alike."""
    q, p = (B32, B32[::-1]) if batch else (F32, G32)
    result = FLOAT32_CALLS[name](q, p)
    assert result.dtype == np.float32, f"{name} gave {result.dtype}"
    if isinstance(result, np.ndarray) and not batch:
        assert result.shape in ((), (3,), (3, 3))


def test_float32_from_constructors():
    """float32 axes, angles and matrices build float32 quaternions."""
    assert from_axis_angle(np.float32([0, 0, 1]), np.float32(1)).dtype == np.float32
    assert from_euler(np.float32(0.1), np.float32(0.2), np.float32(0.3)).dtype == np.float32
    assert from_matrix(np.eye(3, dtype=np.float32)).dtype == np.float32
    assert (F32 * F32).dtype == np.float32 and (F32 * 2).dtype == np.float32


def test_float32_meeting_a_float64_array_gives_float64():
    """float32 is kept only when every array argument is float32: a float64 array promotes, as in numpy."""
    assert rotate(F32, np.array([1.0, 0, 0])).dtype == np.float64
    assert (F32 * Quaternion.from_array(np.array([[1.0, 0, 0, 0]]))).dtype == np.float64


def test_exact_input_gives_sympy_values_object_arrays_and_matrices():
    """Exact scalars are sympy expressions, vectors object arrays, a single matrix a sympy.Matrix (an object array for a batch)."""
    q = Q_EXACT
    for value in (q.norm(), q.dot(P_EXACT), q.s, rotation_angle(q, P_EXACT), rotation_distance(q, P_EXACT),
                  to_axis_angle(q)[1], q.angle_to(P_EXACT)):
        assert isinstance(value, sympy.Basic)
    for value in (rotate(q, [1, 0, 0]), q.vector, q.as_array(), to_axis_angle(q)[0]):
        assert isinstance(value, np.ndarray) and value.dtype == object and is_exact(value)
    assert isinstance(to_matrix(q), sympy.MatrixBase) and to_matrix(q).shape == (3, 3)
    assert isinstance(euler_to_matrix(pi / 2, 0, 0), sympy.MatrixBase)
    batch = to_matrix(KEYS_EXACT)
    assert isinstance(batch, np.ndarray) and batch.dtype == object and batch.shape == (4, 3, 3)
    for result in (q * P_EXACT, q.inverse(), q.normalized(), slerp(q, P_EXACT, Rational(1, 2)), from_euler(pi, 0, 0),
                   from_axis_angle([0, 0, 1], pi / 3), rotation_between([Integer(1), 0, 0], [0, 0, 1])):
        assert isinstance(result, Quaternion) and result.is_symbolic and result.dtype == object


# ------------------------------------------------------------------ subnormal vector parts
def test_subnormal_vector_parts_keep_full_precision():
    """Found by hypothesis in CI: |v| of a subnormal v is itself subnormal and has lost bits, so
    v/|v| was not a unit vector to full precision; log q then held π(1 ± 1e-13) and exp(log q)
    missed q by 2.4e-14. The core divides v by its largest component first (unit_vector)."""
    q = Quaternion(-1, 2.225073858507e-311, 2.225073858507e-311, 2.225073858507e-311)
    assert np.abs(q.log().exp().as_array() - q.as_array()).max() <= 4 * EPS
    for axis in ([1e-310, 1e-310, 0], np.array([[1e-310, 1e-310, 0.0]] * 3), [5e-324, 0, 0]):
        assert np.all(np.abs(from_axis_angle(axis, 1.0).norm() - 1) <= 2 * EPS)
    assert abs(rotation_between([1e-310, 1e-310, 0], [0, 1, 0]).norm() - 1) <= 2 * EPS
    axis, angle = to_axis_angle(Quaternion(1, 1e-310, 1e-310, 0))
    assert abs(np.linalg.norm(axis) - 1) <= 2 * EPS and np.allclose(axis, [2**-0.5, 2**-0.5, 0], rtol=0, atol=2 * EPS)


# ------------------------------------------------------------------ the ends of the range, and refusals
# Each was found by a review as a silent wrong answer, a NaN or inf that got out, or an error that named
# nothing. Each must stay fixed.
BIG, TINY_Q = 1.7e308, 1e-200


def _close(a, b, atol=WELL_CONDITIONED):
    return np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=0, atol=atol)


def test_huge_and_tiny_inputs_give_right_answers():
    """Inputs near the ends of the float range: the right answer, or an OverflowError."""
    assert _close(from_axis_angle([BIG, BIG, 0], 1.0).as_array(), from_axis_angle([1, 1, 0], 1.0).as_array())
    q = from_axis_angle([1, 2, 3], 0.4)
    assert rotation_angle(mean_rotation(Quaternion.from_array(np.stack([q.as_array()] * 2)), [BIG, BIG]), q) <= UNIT
    keys = np.array([from_axis_angle([0, 0, 1], a).as_array() for a in (0, 0.2, 0.4)])
    keys[1] *= -1
    assert _close(squad_path(keys * TINY_Q, 0.5), squad_path(keys, 0.5))
    assert _close(angular_speed([[TINY_Q, 0, 0, 0], [0, TINY_Q, 0, 0]], 1.0), [np.pi])
    assert _close(rotate_by_sandwich([1e-300, 0, 0, 0], [1e-300, 0, 0]), [1e-300, 0, 0], atol=1e-315)
    assert _close(rotate_by_sandwich([1e10, 0, 0, 0], [1e300, 0, 0]) / 1e300, [1, 0, 0])
    inverse = Quaternion(BIG, BIG, 0, 0).inverse()
    assert _close(inverse.as_array() * BIG, [0.5, -0.5, 0, 0])
    assert _close(slerp_by_power(Quaternion(1e-300, 0, 0, 0), Quaternion(0, 1e300, 0, 0), 0.5).as_array(),
                  [2**-0.5, 2**-0.5, 0, 0])
    assert _close(rotation_between([1, 0, 0], [-1, 1e-310, 0]).as_array(), [5e-311, 0, 0, 1])
    assert _close(rotation_between([BIG, BIG, 0], [-BIG, 0, BIG]).as_array(),
                  rotation_between([1, 1, 0], [-1, 0, 1]).as_array())
    for call in (lambda: Quaternion(BIG, BIG, 0, 0).norm(), lambda: rotate([0, 1, 0, 0], [1.5e308, 0, 0]),
                 lambda: angular_speed([[1, 0, 0, 0], [0, 1, 0, 0]], 5e-324), lambda: Quaternion(0, BIG, BIG, 0).exp()):
        with pytest.raises(OverflowError):
            call()


def test_refusals_name_what_is_wrong():
    """Zero keys, zero orientations, huge t, masked arrays, exact matrices and weights, a bad shortest."""
    cases = [
        (lambda: angular_speed([[1, 0, 0, 0], [0, 0, 0, 0], [1, 0, 0, 0]], 1.0), ValueError, r"index \(1,\)"),
        (lambda: slerp_by_power(ONE, [0, 0, 0, 0], 0.5), ValueError, "q2"),
        (lambda: rotation_angle(ONE, [0, 0, 0, 0]), ValueError, "q2"),
        (lambda: slerp(ONE, I, np.array([BIG])), ValueError, "t is"),
        (lambda: squad(ONE, I, J, K, 1e300), ValueError, "t is"),
        (lambda: slerp(ONE, I, 0.5, shortest="no"), TypeError, "shortest"),
        (lambda: Quaternion.from_array(np.ma.array([1.0, 5, 0, 0], mask=[0, 1, 0, 0])), TypeError, "masked"),
        (lambda: from_matrix([[sympy.Integer(1), 0, 0], [0, 1, 0], [0, 0, 1]]), TypeError, "from_matrix"),
        (lambda: mean_rotation([[1, 0, 0, 0], [0, 1, 0, 0]], [sympy.Rational(1, 3)] * 2), TypeError, "weights"),
        (lambda: mean_rotation([[1, 0, 0, 0]] * 3, np.ones(2)), ValueError, "one per rotation"),
        (lambda: mean_rotation([[1, 0, 0, 0]] * 3, [1, -1, 1]), ValueError, "index 1"),
        (lambda: angular_speed([[1, 0, 0, 0], [0, 1, 0, 0]], sympy.Rational(1, 2)), TypeError, "dt"),
        (lambda: Quaternion(10**400), ValueError, "scalar part"),
        (lambda: from_axis_angle([1, 0, 0], 10**400), ValueError, "angle"),
        (lambda: quatbook.ONE.__init__(2, 0, 0, 0), TypeError, "cannot be changed"),
        # issue 23: errors that named nothing, inputs taken without a check
        (lambda: from_axis_angle(np.array([0, 0, 1.0]), 10**400), ValueError, "the angle is an int of 401 digits"),
        (lambda: from_axis_angle([0, 0, 1], np.array([1, 10**400], dtype=object)), ValueError,
         r"the angle at index \(1,\) is an int"),
        (lambda: rotate(np.ones((2, 4)), np.ones((3, 3))), ValueError,
         r"the rotation quaternion \(batch shape \(2,\)\) and the vector to rotate \(batch shape \(3,\)\)"),
        (lambda: slerp(np.ones((2, 4)), np.ones((3, 4)), 0.5), ValueError, r"q1 \(batch shape \(2,\)\) and q2"),
        (lambda: Quaternion(np.ones(2), np.ones(3)), ValueError, "scalar part s .* and the component x"),
        (lambda: angular_speed([1, 0, 0, 0], 0.1), ValueError, r"a path of at least two quaternions.*shape \(\)"),
        (lambda: angular_speed(np.ones((2, 3, 4)), 0.1), ValueError, r"shape \(n, 4\).*\(2, 3\)"),
        (lambda: nlerp(ONE, I, 0.5, shortest="no"), TypeError, "shortest must be True or False"),
        (lambda: mean_rotation([[1, 0, 0, 0], [0, 1, 0, 0]], weights=[[1, 2]]), ValueError, r"shape \(2,\).*\(1, 2\)"),
    ]
    for call, error, words in cases:
        with pytest.raises(error, match=words):
            call()


def test_components_cannot_be_made_writeable_again():
    """A batch's components are read-only views of read-only arrays: numpy refuses to unlock them."""
    batch = Quaternion.from_array(np.random.default_rng(0).normal(size=(3, 4)))
    with pytest.raises(ValueError):
        batch.s.flags.writeable = True
    assert quatbook.ONE == Quaternion(1, 0, 0, 0)


def test_types_follow_the_rule():
    """float64 quaternions stay float64 against float32 scalars; paths keep float32; exact powers stay exact."""
    q64, f32 = from_axis_angle([1, 2, 3], 0.4), np.float32
    for result in (q64 * f32(2), q64 + f32(1), q64 / f32(3), q64 ** f32(0.5), lerp(q64, I, f32(0.3))):
        assert result.dtype == np.float64
    keys = Quaternion.from_array(np.float32([[1, 0, 0, 0], [0.8, 0.6, 0, 0], [0.6, 0.8, 0, 0]]))
    assert squad_path(keys, np.float32([0.5, 1.2])).dtype == np.float32
    assert slerp_path(keys, np.float32([0.5])).dtype == np.float32
    assert I ** sympy.Rational(1, 2) == Quaternion(sympy.sqrt(2) / 2, sympy.sqrt(2) / 2, 0, 0)
    assert type(is_gimbal_locked(np.float32(1.0))) is bool
    assert type(isclose(Quaternion.from_array(np.float32([1, 0, 0, 0])), ONE)) is bool
    assert make_continuous(np.zeros((0, 4))).shape == (0, 4)
    assert isinstance(mean_rotation([[1, 0, 0, 0], [0, 1, 0, 0]]), np.ndarray)  # plain arrays in, array out
    y = sympy.Symbol("y", real=True)
    assert rotation_between([y, 0, 0], [0, 1, 0]).is_symbolic  # never opposite: no undecidable branch


# ================================================================ tolerances follow the float type
def test_default_tolerances_follow_the_precision():
    """Every float32 unit quaternion is unit under float32's tolerance (1989 of 10 000 were not, at 1e-12)."""
    q32 = Quaternion.from_array(random_rotations(10000, seed=1).as_array().astype(np.float32))
    assert np.all(q32.is_unit())
    q64 = random_rotations(10000, seed=1)
    assert np.all(q64.is_unit())
    assert not np.any((q64 * (1 + 1e-13)).is_unit())  # float64's tolerance is a few roundings, not 1e-12
    assert np.all((q32 * np.float32(1 + 1e-6)).is_unit()) and not np.any((q32 * np.float32(1 + 1e-5)).is_unit())
    assert quatbook.kinds.roundings(np.float64) == 16 * EPS and quatbook.kinds.half_the_digits(np.float32) == np.sqrt(
        np.finfo(np.float32).eps)
    assert isclose(q32[0], q32[0] * np.float32(1 + 1e-4)) and not isclose(q64[0], q64[0] * (1 + 1e-7))


# ================================================================ log and powers near ±1, against 50 digits
def _log_50_digits(q):
    with mpmath.workdps(50):
        s, x, y, z = (mpmath.mpf(float(c)) for c in q)
        norm, length = mpmath.sqrt(s * s + x * x + y * y + z * z), mpmath.sqrt(x * x + y * y + z * z)
        alpha = mpmath.atan2(length, s)
        return [mpmath.log(norm)] + [alpha * c / length for c in (x, y, z)]


def _power_50_digits(q, t):
    with mpmath.workdps(50):
        log_q = _log_50_digits(q)
        t = mpmath.mpf(float(t))
        angle = t * mpmath.sqrt(sum(c * c for c in log_q[1:]))
        scale = mpmath.exp(t * log_q[0])
        return [scale * mpmath.cos(angle)] + [scale * mpmath.sin(angle) * t * c / angle for c in log_q[1:]]


def _normwise(got, reference):
    with mpmath.workdps(50):
        difference = mpmath.sqrt(sum((mpmath.mpf(float(g)) - r) ** 2 for g, r in zip(got, reference)))
        return float(difference / mpmath.sqrt(sum(r * r for r in reference)))


def _near(side, seed=0):
    """Unit quaternions within 1e-3 … 1e-15 of +1 or −1, and the review's point near +1."""
    rng = np.random.default_rng(seed)
    points = []
    for scale in (1e-3, 1e-6, 1e-9, 1e-12, 1e-15):
        for _ in range(6):
            v = rng.normal(size=3) * scale
            q = np.array([side * np.sqrt(1 - v @ v), *v])
            points.append(q / np.linalg.norm(q))
    if side > 0:
        points.append(np.array([1.0, 1.149e-9, -9.772e-9, -9.29e-10]))  # log's scalar part was 0.0, not 4.88e-17
    return np.array(points)


@pytest.mark.parametrize("side", [1, -1], ids=["near +1", "near −1"])
@pytest.mark.parametrize("form", ["single", "batch"])
def test_log_near_plus_and_minus_one_is_within_four_eps(side, form):
    points = _near(side)
    logs = [Quaternion(*q).log().components for q in points] if form == "single" else \
        list(Quaternion.from_array(points).log().as_array())
    worst = max(_normwise(got, _log_50_digits(q)) for got, q in zip(logs, points))
    assert worst <= 4 * EPS, f"{worst / EPS:.2f} eps"


@pytest.mark.parametrize("side", [1, -1], ids=["near +1", "near −1"])
@pytest.mark.parametrize("form", ["single", "batch"])
@pytest.mark.parametrize("t", [0.5, 1 / 3, -0.7, 1.0, 2.0])
def test_powers_near_plus_and_minus_one_are_within_four_eps(side, form, t):
    """q^t = exp(t log q): within 4 eps normwise for |t| ≤ 2 (beyond, the rounding of the angle tα itself
    grows like |t| eps, in any implementation)."""
    points = _near(side, seed=1)
    powers = [(Quaternion(*q) ** t).components for q in points] if form == "single" else \
        list((Quaternion.from_array(points) ** t).as_array())
    worst = max(_normwise(got, _power_50_digits(q, t)) for got, q in zip(powers, points))
    assert worst <= 4 * EPS, f"{worst / EPS:.2f} eps"
