"""rotation: the half-angle quaternion, the sandwich, matrices and Euler angles (§6, §8)."""

import numpy as np
import pytest
import sympy
from hypothesis import given
from scipy.spatial.transform import Rotation

from conftest import SHAPES, random_unit, unit_quaternions, vectors
from quatbook import (
    Quaternion,
    euler_to_matrix,
    from_axis_angle,
    from_euler,
    from_matrix,
    is_gimbal_locked,
    mean_rotation,
    rotate,
    rotate_by_sandwich,
    rotation_angle,
    rotation_between,
    rotation_distance,
    to_axis_angle,
    to_euler,
    to_matrix,
)
from quatbook.symbolic import quaternion_symbols, vector_symbols, verify
from tolerances import UNIT, WELL_CONDITIONED

SQRT2 = np.sqrt(2)


def test_perpendicular_case_eq_77_80():
    """qp with q = [cos 45°, sin 45° k] and p = [0, 2i] turns p by 45° (eq. 79), keeping |p| = 2 (eq. 80)."""
    q = Quaternion(np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4))
    qp = q * Quaternion.pure([2, 0, 0])
    assert np.allclose(qp.as_array(), [0, SQRT2, SQRT2, 0])
    assert np.isclose(qp.norm(), 2)


def test_non_perpendicular_case_eq_81_83():
    """With v̂ = (i + k)/√2 the product qp is [−1, √2 i + j]: not pure, and of length √3."""
    v = np.array([1, 0, 1]) / SQRT2
    q = Quaternion.from_scalar_vector(np.cos(np.pi / 4), np.sin(np.pi / 4) * v)
    qp = q * Quaternion.pure([2, 0, 0])
    assert np.allclose(qp.as_array(), [-1, SQRT2, 1, 0])
    assert np.isclose(np.linalg.norm(qp.vector), np.sqrt(3))


def test_sandwich_turns_twice_as_far_eq_84_87():
    v = np.array([1, 0, 1]) / SQRT2
    q = Quaternion.from_scalar_vector(np.cos(np.pi / 4), np.sin(np.pi / 4) * v)
    assert np.allclose(q.inverse().as_array(), 0.5 * np.array([SQRT2, -1, 0, -1]))  # eq. 85
    p_turned = q * Quaternion.pure([2, 0, 0]) * q.inverse()
    assert np.allclose(p_turned.as_array(), [0, 1, SQRT2, 1])  # eq. 86
    assert np.isclose(p_turned.norm(), 2)  # eq. 87
    angle = np.degrees(np.arccos(np.dot(p_turned.vector, [2, 0, 0]) / 4))
    # p makes 45° with the axis, so a 90° turn about it moves p through a chord angle of 60°
    expected = np.degrees(np.arccos(np.dot(Rotation.from_rotvec(np.pi / 2 * v).apply([2, 0, 0]), [2, 0, 0]) / 4))
    assert np.isclose(angle, expected)


def test_half_angle_quaternion_eq_88_rotates_by_theta():
    v = np.array([1, 0, 1])
    q = Quaternion.from_axis_angle(v, np.pi / 4)
    expected = Rotation.from_rotvec(np.pi / 4 * v / np.linalg.norm(v)).apply([2, 0, 0])
    assert np.allclose(q.rotate([2, 0, 0]), expected)


def test_against_scipy_rotation(shape):
    q = random_unit(shape, 3)
    v = np.random.default_rng(4).normal(size=shape + (3,))
    r = Rotation.from_quat(q.as_array().reshape(-1, 4), scalar_first=True)
    assert np.allclose(q.rotate(v).reshape(-1, 3), r.apply(v.reshape(-1, 3)))
    assert np.allclose(q.to_matrix().reshape(-1, 3, 3), r.as_matrix())
    assert q.to_matrix().shape == shape + (3, 3)


def test_from_axis_angle_against_scipy_and_non_unit_axis():
    axes = np.random.default_rng(5).normal(size=(50, 3)) * 7
    angles = np.random.default_rng(6).uniform(-7, 7, size=50)
    q = Quaternion.from_axis_angle(axes, angles)
    unit = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    expected = Rotation.from_rotvec(unit * angles[:, None]).as_quat(scalar_first=True)
    dots = np.abs(np.sum(q.as_array() * expected, axis=-1))
    assert np.allclose(dots, 1)  # the same rotation, up to the sign q ↔ −q
    assert np.allclose(q.norm(), 1)


@given(unit_quaternions(), vectors)
def test_rotate_equals_literal_sandwich(q, v):
    assert np.allclose(rotate(q, v), rotate_by_sandwich(q, v), rtol=0, atol=WELL_CONDITIONED * max(1, np.linalg.norm(v)))


@given(unit_quaternions(), vectors)
def test_double_cover(q, v):
    """q and −q give the same rotation."""
    assert np.allclose(rotate(q, v), rotate(-q, v), rtol=0, atol=WELL_CONDITIONED * max(1, np.linalg.norm(v)))
    assert np.allclose(to_matrix(q), to_matrix(-q), rtol=0, atol=UNIT)


@given(unit_quaternions())
def test_matrix_round_trip(q):
    back = from_matrix(to_matrix(q))
    assert np.isclose(abs(back.dot(q)), 1, rtol=0, atol=WELL_CONDITIONED)
    assert back.scalar >= 0
    r = to_matrix(q)
    assert np.allclose(r @ r.T, np.eye(3), rtol=0, atol=WELL_CONDITIONED)
    assert np.isclose(np.linalg.det(r), 1, rtol=0, atol=WELL_CONDITIONED)


def test_from_matrix_batches_and_all_branches():
    q = random_unit((12, 7, 3), 7)
    back = from_matrix(to_matrix(q))
    assert back.shape == (12, 7, 3)
    assert np.allclose(np.abs(np.sum(back.as_array() * q.as_array(), axis=-1)), 1)
    for pi_turn in ([1, 0, 0], [0, 1, 0], [0, 0, 1]):  # trace = −1: the s-branch would divide by ~0
        q = Quaternion.from_axis_angle(pi_turn, np.pi)
        assert np.allclose(abs(from_matrix(q.to_matrix()).dot(q)), 1)


def test_non_unit_quaternion_rotates_like_its_normalisation():
    q = Quaternion(2, 1, -3, 0.5)
    assert np.allclose(q.rotate([1, 2, 3]), q.normalized().rotate([1, 2, 3]))
    assert np.allclose(q.to_matrix(), q.normalized().to_matrix())


def test_axis_angle_round_trip():
    q = Quaternion.from_axis_angle([0, 3, 4], 1.2)
    axis, angle = to_axis_angle(q)
    assert np.allclose(axis, [0, 0.6, 0.8]) and np.isclose(angle, 1.2)
    axis, angle = to_axis_angle(Quaternion(1, 0, 0, 0))
    assert np.isclose(angle, 0) and np.all(np.isfinite(axis))


def test_rotation_between_directions():
    rng = np.random.default_rng(8)
    a, b = rng.normal(size=(20, 3)), rng.normal(size=(20, 3))
    q = rotation_between(a, b)
    unit = lambda x: x / np.linalg.norm(x, axis=-1, keepdims=True)
    assert np.allclose(unit(q.rotate(a)), unit(b))
    opposite = rotation_between([1, 0, 0], [-1, 0, 0])
    assert np.allclose(opposite.rotate([1, 0, 0]), [-1, 0, 0])


def test_euler_against_scipy():
    rng = np.random.default_rng(9)
    angles = rng.uniform(-1.5, 1.5, size=(40, 3))
    yaw, pitch, roll = angles.T
    q = from_euler(yaw, pitch, roll)
    expected = Rotation.from_euler("ZYX", angles).as_matrix()
    assert np.allclose(q.to_matrix(), expected)
    assert np.allclose(euler_to_matrix(yaw, pitch, roll), expected)
    back = np.stack(to_euler(q), axis=-1)
    assert np.allclose(back, angles)


@pytest.mark.parametrize("pitch", [np.pi / 2, -np.pi / 2])
def test_exact_gimbal_lock_is_detected_and_round_trips(pitch):
    """arcsin(−R₂₀) is only good to ~1e-8 rad near ±90°; the lock must still be found."""
    rng = np.random.default_rng(12)
    for yaw, roll in rng.uniform(-np.pi, np.pi, size=(50, 2)):
        q = from_euler(yaw, pitch, roll)
        back = from_euler(*to_euler(q))
        assert np.allclose(back.to_matrix(), q.to_matrix(), rtol=0, atol=WELL_CONDITIONED)
        assert to_euler(q)[2] == 0


def test_near_gimbal_lock_round_trips():
    for offset in (1e-4, 1e-6, 1e-8):
        q = from_euler(0.5, np.pi / 2 - offset, 0.2)
        assert np.allclose(from_euler(*to_euler(q)).to_matrix(), q.to_matrix(), rtol=0, atol=WELL_CONDITIONED)


def test_gimbal_lock_loses_a_degree_of_freedom():
    """At pitch 90°, yaw and roll turn about the same axis: only yaw − roll matters."""
    pitch = np.pi / 2
    a = from_euler(0.7, pitch, 0.2)
    b = from_euler(0.9, pitch, 0.4)  # both yaw and roll +0.2: the same rotation
    assert np.allclose(a.to_matrix(), b.to_matrix())
    assert is_gimbal_locked(pitch) and not is_gimbal_locked(0.3)
    yaw, p, roll = to_euler(a)
    assert np.isclose(p, pitch, rtol=0, atol=WELL_CONDITIONED) and roll == 0
    assert np.isclose(yaw, 0.5, rtol=0, atol=WELL_CONDITIONED)
    assert np.allclose(from_euler(yaw, p, roll).to_matrix(), a.to_matrix(), rtol=0, atol=WELL_CONDITIONED)


def test_sandwich_is_pure_length_preserving_rodrigues_symbolically():
    theta = sympy.symbols("theta", real=True)
    n = sympy.Matrix(sympy.symbols("n_x n_y n_z", real=True))
    p = sympy.Matrix(vector_symbols("p"))
    q = Quaternion(sympy.cos(theta / 2), *(sympy.sin(theta / 2) * n))
    unit = {n[2] ** 2: 1 - n[0] ** 2 - n[1] ** 2}
    turned = q * Quaternion.pure(list(p)) * q.conjugate()  # q⁻¹ = q* for unit q (eq. 66)
    scalar = sympy.simplify(sympy.expand(turned.scalar))
    assert scalar == 0
    rodrigues = p * sympy.cos(theta) + n.cross(p) * sympy.sin(theta) + n * n.dot(p) * (1 - sympy.cos(theta))
    for got, want in zip(turned.vector, rodrigues):
        assert sympy.simplify(sympy.expand(sympy.expand_trig(got - want)).subs(unit)) == 0


def test_symbolic_rotate_matches_symbolic_matrix():
    q = quaternion_symbols("q")
    v = vector_symbols("v")
    verify(sympy.Matrix(rotate(q, v)), q.to_matrix() * sympy.Matrix(v), "rotate = matrix")


@pytest.mark.parametrize("axis", [[0, 0, 0], np.zeros((2, 3))])
def test_zero_axis_is_a_clear_error(axis):
    with pytest.raises(ValueError, match="length zero"):
        Quaternion.from_axis_angle(axis, 1.0)


@pytest.mark.parametrize(
    "call",
    [
        lambda: Quaternion.from_axis_angle([np.nan, 0, 1], 1.0),
        lambda: Quaternion.from_axis_angle([0, 0, 1], np.inf),
        lambda: Quaternion(1, 0, 0, 0).rotate([np.nan, 0, 0]),
        lambda: Quaternion(np.inf, 0, 0, 0).to_matrix(),
        lambda: from_matrix(np.full((3, 3), np.nan)),
        lambda: from_euler(np.nan, 0, 0),
    ],
)
def test_nan_and_inf_are_refused(call):
    with pytest.raises(ValueError, match="must be a finite number"):
        call()


def test_wrong_shapes_and_non_rotations():
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        Quaternion(1, 0, 0, 0).rotate([1, 2])
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        Quaternion.from_axis_angle([1, 2, 3, 4], 1)
    with pytest.raises(ValueError, match=r"\(\.\.\., 3, 3\)"):
        from_matrix(np.eye(4))
    with pytest.raises(ValueError, match="not a rotation"):
        from_matrix(2 * np.eye(3))
    with pytest.raises(ValueError, match="not a rotation"):
        from_matrix(np.diag([1.0, 1.0, -1.0]))  # a reflection
    with pytest.raises(ValueError, match="zero quaternion is not a rotation"):
        Quaternion(0, 0, 0, 0).rotate([1, 0, 0])


@pytest.mark.parametrize("shape", SHAPES)
def test_shapes_broadcast_vector_against_batch(shape):
    q = random_unit(shape, 11)
    assert q.rotate([1.0, 0, 0]).shape == shape + (3,)


def test_mean_rotation_is_markleys_not_the_angles_least_squares():
    """Turns about z by 0°, 0° and 180°: Markley's mean is 0° (it maximises Σ (q·qᵢ)²), while the turn that
    minimises the sum of squared rotation angles is 60°, and of squared chordal distances about 53°."""
    keys = [from_axis_angle([0, 0, 1], np.radians(a)) for a in (0, 0, 180)]
    mean = mean_rotation(Quaternion.from_array(np.array([k.as_array() for k in keys])))
    assert rotation_angle(mean, keys[0]) <= 1e-12
    candidates = np.radians(np.linspace(0, 180, 18001))
    turns = from_axis_angle([0, 0, 1], candidates)
    squared_angles = sum(rotation_angle(turns, k) ** 2 for k in keys)
    squared_chords = sum(rotation_distance(turns, k) ** 2 for k in keys)
    assert abs(np.degrees(candidates[np.argmin(squared_angles)]) - 60) <= 0.01
    assert abs(np.degrees(candidates[np.argmin(squared_chords)]) - 53.13) <= 0.01
