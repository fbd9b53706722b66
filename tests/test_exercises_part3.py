"""Tests for Part III's exercise checkers (chapter 9, the 3-sphere): right answers pass in every equivalent
form, the slips the chapter makes likely fail with a message that names them, and "..." never raises."""

import numpy as np
import pytest
import sympy as sp

from quatbook import Quaternion, from_axis_angle, rotation_between, stereographic_projection
from quatbook.exercises import check, exercise_ids

PART3_IDS = ["sphere-1", "sphere-2", "sphere-3", "sphere-4", "sphere-6"]


def test_all_part3_checkers_are_registered():
    assert set(PART3_IDS) <= set(exercise_ids())


@pytest.mark.parametrize("exercise", PART3_IDS)
def test_ellipsis_gives_feedback(exercise):
    feedback = check(exercise, ...)
    assert not feedback.correct and "replace the ..." in feedback.message


@pytest.mark.parametrize("exercise", PART3_IDS)
def test_nonsense_does_not_raise(exercise):
    for answer in ("a string", [1, 2], [[np.nan] * 4], None):
        assert not check(exercise, answer).correct


def test_sphere_1_the_projection_of_a_half_quaternion():
    third = sp.Rational(1, 3)
    for answer in ([third] * 3, [1 / 3] * 3, np.full(3, 1 / 3), Quaternion.pure([1 / 3] * 3)):
        assert check("sphere-1", answer).correct, answer
    assert "divides it by 1 + s" in check("sphere-1", [0.5, 0.5, 0.5]).message
    assert "from +1" in check("sphere-1", [1, 1, 1]).message
    assert "opposite way" in check("sphere-1", [-third] * 3).message


def test_sphere_2_the_lift_of_a_point_outside_the_unit_sphere():
    fifth = sp.Rational(1, 5)
    assert check("sphere-2", [-3 * fifth, 0, 0, 4 * fifth]).correct
    assert check("sphere-2", Quaternion(-0.6, 0, 0, 0.8)).correct
    assert "sign of s" in check("sphere-2", [0.6, 0, 0, 0.8]).message
    assert "not a unit quaternion" in check("sphere-2", [-3, 0, 0, 4]).message
    assert "antipode" in check("sphere-2", [0.6, 0, 0, -0.8]).message
    # the answer it expects is the point the core projects to (0, 0, 2)
    assert np.allclose(stereographic_projection([-0.6, 0, 0, 0.8]), [0, 0, 2])


def test_sphere_3_the_angle_that_reaches_the_unit_sphere():
    assert check("sphere-3", 180).correct and check("sphere-3", 180.0004).correct
    assert "tan(θ/4)" in check("sphere-3", 90).message
    assert "far side" in check("sphere-3", 540).message
    assert "degrees" in check("sphere-3", np.pi).message
    assert np.allclose(stereographic_projection(from_axis_angle([0, 0, 1], np.pi)), [0, 0, 1])


def test_sphere_4_the_half_turn_that_swaps_x_and_y():
    half_turn = from_axis_angle([1, 1, 0], np.pi)
    r = sp.sqrt(2) / 2
    for answer in (half_turn, -half_turn, [0, r, r, 0], [0, -r, -r, 0]):
        assert check("sphere-4", answer).correct, answer
    assert "shortest" in check("sphere-4", rotation_between([1, 0, 0], [0, 1, 0])).message
    assert "−x" in check("sphere-4", [0, 0, 0, 1]).message
    assert np.allclose(half_turn.rotate([1, 0, 0]), [0, 1, 0])


def test_sphere_6_the_distance_of_a_projected_rotation_is_derived():
    alpha = sp.Symbol("alpha")
    for answer in (sp.tan(alpha / 2), sp.sin(alpha) / (1 + sp.cos(alpha)), "(1 - cos(alpha))/sin(alpha)",
                   sp.sqrt((1 - sp.cos(alpha)) / (1 + sp.cos(alpha)))):
        assert check("sphere-6", answer).correct, answer
    assert "rotation angle α, tan(α/4)" in check("sphere-6", sp.tan(alpha / 4)).message
    assert "square root" in check("sphere-6", sp.tan(alpha / 2) ** 2).message
    assert "divides v by 1 + s" in check("sphere-6", sp.sin(alpha)).message
    assert "from +1" in check("sphere-6", sp.sin(alpha) / (1 - sp.cos(alpha))).message
    assert "halves the angle" in check("sphere-6", sp.tan(alpha)).message
    # the same distance for every axis, as the chapter's solution proves
    q = Quaternion(sp.cos(alpha), sp.sin(alpha) * sp.Rational(3, 5), 0, sp.sin(alpha) * sp.Rational(4, 5))
    p = stereographic_projection(q)
    for value in (0.3, 1.2, 2.9):
        assert float((p @ p).subs(alpha, value)) == pytest.approx(np.tan(value / 2) ** 2, rel=1e-12)

