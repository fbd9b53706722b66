"""hypersphere: stereographic projection of S³ and the circles of rotations taking one direction to another."""

import math

import mpmath
import numpy as np
import pytest
import sympy
from hypothesis import assume, given
from hypothesis import strategies as st

from conftest import SHAPES, random_unit, unit_quaternions, vectors
from quatbook import (
    Quaternion,
    from_axis_angle,
    inverse_stereographic_projection,
    rotations_taking,
    slerp,
    stereographic_projection,
)
from quatbook.symbolic import quaternion_symbols, vector_symbols, verify
from tolerances import CHAIN, FLOAT32, REFERENCE, UNIT, WELL_CONDITIONED


# ------------------------------------------------------------------ where the landmarks go
@pytest.mark.parametrize(
    "q, p",
    [([1, 0, 0, 0], [0, 0, 0]), ([0, 1, 0, 0], [1, 0, 0]), ([0, 0, 1, 0], [0, 1, 0]), ([0, 0, 0, 1], [0, 0, 1]),
     ([0, 0, 0, -1], [0, 0, -1]), ([3, 0, 4, 0], [0, 0.5, 0]), ([-3, 0, 4, 0], [0, 2, 0]), ([2, 0, 0, 0], [0, 0, 0])],
    ids=["1", "i", "j", "k", "-k", "3+4j", "-3+4j", "2"],
)
def test_landmarks_project_where_the_picture_says(q, p):
    """1 → the origin, the pure units stay on the unit sphere, s > 0 inside it, s < 0 outside; q and 2q alike.

    [3, 0, 4, 0]/5 = [0.6, 0.8 j] goes to 0.8/1.6 = 0.5 along j, and [−0.6, 0.8 j] to 0.8/0.4 = 2."""
    assert np.allclose(stereographic_projection(q), p, rtol=0, atol=WELL_CONDITIONED)
    assert np.allclose(inverse_stereographic_projection(p).as_array(), np.array(q) / np.linalg.norm(q),
                       rtol=0, atol=WELL_CONDITIONED)


@pytest.mark.parametrize("q", [[-1, 0, 0, 0], [-1e-300, 0, 0, 0], [-7, 0.0, -0.0, 0]])
def test_the_pole_has_no_image(q):
    """A negative real number is the pole −1 once normalised: a ValueError, not inf or NaN."""
    with pytest.raises(ValueError, match="negative real number"):
        stereographic_projection(q)


def test_the_pole_in_a_batch_is_named_by_its_index():
    with pytest.raises(ValueError, match=r"at index \(1, 0\)"):
        stereographic_projection([[[1, 0, 0, 0]], [[-2, 0, 0, 0]]])


def test_zero_is_no_point_of_the_sphere():
    with pytest.raises(ValueError, match="zero quaternion"):
        stereographic_projection([0, 0, 0, 0])


def test_so_near_the_pole_that_the_point_is_beyond_the_largest_float():
    """[−1, 1e-310 i] projects to about 2e310 i: an OverflowError says so."""
    with pytest.raises(OverflowError, match="projected point"):
        stereographic_projection([-1, 1e-310, 0, 0])


# ------------------------------------------------------------------ one map and its inverse
@given(unit_quaternions())
def test_lifting_the_projection_gives_the_quaternion_back(q):
    # not the pole, nor so near it that |p| ≈ 2/|v| is beyond the largest float (the OverflowError tested above)
    assume(not (q.scalar < 0 and np.max(np.abs(q.vector)) < 1e-300))
    back = inverse_stereographic_projection(stereographic_projection(q))
    assert np.allclose(back.as_array(), q.as_array(), rtol=0, atol=WELL_CONDITIONED)


@given(vectors)
def test_projecting_the_lift_gives_the_point_back(p):
    lifted = inverse_stereographic_projection(p)
    assert abs(lifted.norm() - 1) <= UNIT
    assert np.allclose(stereographic_projection(lifted), p, rtol=CHAIN, atol=WELL_CONDITIONED)


@pytest.mark.parametrize("length", [1e-300, 1e-150, 1e-8, 1.0, 1e8, 1e150, 1e300])
def test_any_finite_point_lifts_and_comes_back(length):
    """|p| from 1e-300 to 1e300: no overflow in |p|², and p comes back to CHAIN relative accuracy."""
    p = length * np.array([2.0, -3.0, 6.0]) / 7
    q = inverse_stereographic_projection(p)
    assert abs(q.norm() - 1) <= UNIT
    assert np.allclose(stereographic_projection(q), p, rtol=CHAIN, atol=0)


@pytest.mark.parametrize("epsilon", [1e-3, 1e-8, 1e-12, 1e-100])
def test_points_near_the_pole_keep_their_digits(epsilon):
    """q = [−cos ε, sin ε i] projects to sin ε / (1 − cos ε) i = cot(ε/2) i. Written v / (1 + s), the
    1 + s would lose every digit of cos ε; the core's v̂ (1 − s)/|v| keeps them (reference: mpmath, 500 digits, the naive formula)."""
    q = [-math.cos(epsilon), math.sin(epsilon), 0.0, 0.0]
    with mpmath.workdps(500):  # enough for ε = 1e-100, where √(s² + x²) + s is about 1e-200
        s, x = (mpmath.mpf(c) for c in q[:2])
        expected = float(x / (mpmath.sqrt(s * s + x * x) + s))
    assert stereographic_projection(q)[0] == pytest.approx(expected, rel=REFERENCE)


@pytest.mark.parametrize("shape", SHAPES, ids=lambda s: f"shape{s}")
def test_batches_of_any_shape_agree_with_single_calls(shape):
    q = random_unit(shape, seed=3)
    p = stereographic_projection(q)
    assert p.shape == shape + (3,)
    singles = np.reshape([stereographic_projection(one) for one in q.as_array().reshape(-1, 4)], shape + (3,))
    assert np.allclose(p, singles, rtol=0, atol=WELL_CONDITIONED)
    lifted = inverse_stereographic_projection(p)
    assert lifted.shape == shape
    assert np.allclose(lifted.as_array(), q.as_array(), rtol=0, atol=WELL_CONDITIONED)


def test_float32_stays_float32_and_ints_become_floats():
    q32 = random_unit((5,), seed=4).as_array().astype(np.float32)
    p32 = stereographic_projection(q32)
    assert p32.dtype == np.float32 and inverse_stereographic_projection(p32).dtype == np.float32
    assert np.allclose(inverse_stereographic_projection(p32).as_array(), q32, rtol=0, atol=FLOAT32)
    assert stereographic_projection(np.array([3, 0, 4, 0], dtype=np.int8)).tolist() == [0.0, 0.5, 0.0]
    assert inverse_stereographic_projection([0, 2, 0]).components == (-0.6, 0.0, 0.8, 0.0)


# ------------------------------------------------------------------ proofs on the core's own code
def test_the_lift_is_a_unit_quaternion_and_the_projection_undoes_it_for_every_point():
    """General proofs, for all real p: |lift p| = 1 and projection(lift p) = p."""
    p = vector_symbols("p")
    lifted = inverse_stereographic_projection(p)
    assert verify(lifted.norm_squared(), 1).kind == "general proof"
    assert verify(stereographic_projection(lifted), p).kind == "general proof"


def test_the_lift_undoes_the_projection_for_every_quaternion_off_the_negative_reals():
    """lift(projection q) = q/|q| for symbolic q (where it is defined: q neither 0 nor a negative real)."""
    q = quaternion_symbols("q")
    verify(inverse_stereographic_projection(stereographic_projection(q)), q.normalized(),
           where="q is not 0 or a negative real")


def test_exact_points_project_exactly():
    """[1/2, 1/2, 1/2, 1/2] projects to (1/3, 1/3, 1/3) and [−3, 0, 4, 0] (s < 0, |q| = 5) to (0, 2, 0), exactly."""
    half = sympy.Rational(1, 2)
    assert list(stereographic_projection(Quaternion(half, half, half, half))) == [sympy.Rational(1, 3)] * 3
    assert list(stereographic_projection(Quaternion(sympy.Integer(-3), 0, 4, 0))) == [0, 2, 0]
    assert inverse_stereographic_projection([0, sympy.Integer(2), 0]) == Quaternion(sympy.Rational(-3, 5), 0, sympy.Rational(4, 5), 0)


# ------------------------------------------------------------------ great circles
@given(vectors, st.floats(0, 2 * math.pi * 0.999))
def test_a_rotation_projects_onto_its_axis_at_tan_quarter_angle(axis, angle):
    """q = [cos θ/2, sin θ/2 v̂] goes to tan(θ/4) v̂ (numeric, at the sampled axes and angles below 360°):
    the great circle through 1 and v̂ is the line through the origin along v̂."""
    assume(np.linalg.norm(axis) > 1e-3)
    unit = axis / np.linalg.norm(axis)
    p = stereographic_projection(from_axis_angle(axis, angle))
    assert np.allclose(p, math.tan(angle / 4) * unit, rtol=CHAIN, atol=WELL_CONDITIONED)


def test_turning_past_360_degrees_comes_back_from_the_other_side():
    """At 360° q = −1 has no image; just before, the point is far out along +axis, just after far out along −axis."""
    axis = [0, 0, 1]
    before, after = (stereographic_projection(from_axis_angle(axis, 2 * math.pi + d))[2] for d in (-1e-6, 1e-6))
    assert before > 1e6 and after < -1e6
    with pytest.raises(ValueError, match="negative real"):
        stereographic_projection(Quaternion(-1, 0, 0, 0))
    assert np.allclose(stereographic_projection(from_axis_angle(axis, 4 * math.pi - 1e-9)), 0, atol=1e-9)


def test_a_great_circle_missing_1_and_the_pole_projects_onto_a_circle():
    """The great circle through a = 0.6 + 0.8i and b = 0.6j + 0.8k (at right angles in ℝ⁴; 1 and −1 are not
    on it) projects onto a circle (numeric, at 360 points): all in one plane, all at one distance from a centre."""
    a, b = np.array([0.6, 0.8, 0, 0]), np.array([0, 0, 0.6, 0.8])
    angles = np.linspace(0, 2 * np.pi, 360, endpoint=False)
    points = stereographic_projection(np.cos(angles)[:, None] * a + np.sin(angles)[:, None] * b)
    offsets = points - points.mean(axis=0)
    normal = np.linalg.svd(offsets)[2][-1]
    size = np.abs(offsets).max()
    assert np.abs(offsets @ normal).max() <= CHAIN * size  # one plane
    # |p − c|² = r² is linear in c and r² − |c|²: 2 p·c + (r² − |c|²) = |p|², solved by least squares.
    solution = np.linalg.lstsq(np.c_[2 * points, np.ones(len(points))], (points ** 2).sum(axis=1), rcond=None)[0]
    radii = np.linalg.norm(points - solution[:3], axis=1)
    assert np.ptp(radii) <= CHAIN * radii.max()


# ------------------------------------------------------------------ rotations taking one direction to another
@given(vectors, vectors, st.floats(-20, 20))
def test_every_rotation_on_the_circle_takes_a_to_b(a, b, twist):
    assume(np.linalg.norm(a) > 1e-3 and np.linalg.norm(b) > 1e-3)
    q = rotations_taking(a, b, twist)
    assert abs(q.norm() - 1) <= UNIT
    assert np.allclose(q.rotate(a / np.linalg.norm(a)), b / np.linalg.norm(b), rtol=0, atol=CHAIN)


def test_the_rotations_taking_a_to_b_form_one_great_circle_of_period_4pi():
    """The fibre lies in one 2-plane through the origin of ℝ⁴ (rank 2), on the unit sphere, so it is a great
    circle; τ + 2π gives −q (the same rotation) and τ + 4π q again."""
    a, b = [1.0, 2.0, 2.0], [0.0, -3.0, 4.0]
    twists = np.linspace(0, 4 * np.pi, 200)
    q = rotations_taking(a, b, twists).as_array()
    singular = np.linalg.svd(q, compute_uv=False)
    assert singular[2] <= CHAIN * singular[0] and singular[1] > 0.5 * singular[0]
    assert np.allclose(rotations_taking(a, b, twists + 2 * np.pi).as_array(), -q, atol=CHAIN)
    assert np.allclose(q[0], q[-1], atol=CHAIN)


def test_the_circle_is_slerp_continued_all_the_way_round():
    """The fibre is the great circle through q(0) and q(π): slerp between them, run on past t = 1, traces it."""
    a, b = [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]
    start, quarter = rotations_taking(a, b, 0.0), rotations_taking(a, b, 1.0)
    ts = np.linspace(0, 4 * np.pi, 9)
    assert np.allclose(slerp(start, quarter, ts, shortest=False).as_array(),
                       rotations_taking(a, b, ts).as_array(), atol=CHAIN)


def test_the_circle_takes_a_to_b_for_every_twist_exactly():
    """A proof for one pair of directions (â = i, b̂ = j), for every twist τ: q(τ) i q(τ)* = j."""
    tau = sympy.Symbol("tau", real=True)
    q = rotations_taking([sympy.Integer(1), 0, 0], [0, 1, 0], tau)
    assert verify(q.rotate([sympy.Integer(1), 0, 0]), [0, 1, 0], case="a = i, b = j").kind == "proof for a special case"
    assert verify(q.norm_squared(), 1, case="a = i, b = j").kind == "proof for a special case"
