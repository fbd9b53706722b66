"""Tests for chapter 10's exercise checkers (why the half angle): right answers pass in every equivalent
form, the slips that the chapter's table of turns makes likely fail with a message that names them."""

import numpy as np
import pytest
import sympy as sp

from quatbook import Quaternion, from_axis_angle, left_multiplication_matrix
from quatbook.exercises import check, exercise_ids

IDS = ["four-d-1", "four-d-2", "four-d-3"]
ALPHA = sp.Symbol("alpha")


def test_the_checkers_are_registered():
    assert set(IDS) <= set(exercise_ids())


@pytest.mark.parametrize("exercise", IDS)
def test_ellipsis_and_nonsense_give_feedback(exercise):
    assert "replace the ..." in check(exercise, ...).message
    for answer in ("a string", [1, 2], [[np.nan] * 4], None):
        assert not check(exercise, answer).correct


def test_four_d_1_one_side_turns_by_the_half_angle():
    image = left_multiplication_matrix(from_axis_angle([0, 0, 1], np.radians(120))) @ [1, 0, 0, 0]
    for answer in (60, 60.0, np.degrees(np.arctan2(image[3], image[0])), sp.Integer(60)):
        assert check("four-d-1", answer).correct, answer
    assert "sandwich" in check("four-d-1", 120).message
    assert "pq⁻¹" in check("four-d-1", -60).message
    assert "cancel" in check("four-d-1", 0).message


def test_four_d_2_the_other_sandwich_turns_the_wrong_plane():
    for answer in ((2 * ALPHA, 0), [2 * ALPHA, 0], ("2*alpha", "0"), (2 * ALPHA - 2 * sp.pi, 0),
                   (2 * sp.Symbol("alpha", real=True), sp.Integer(0))):
        assert check("four-d-2", answer).correct, answer
    assert "p ↦ qp alone" in check("four-d-2", (ALPHA, ALPHA)).message
    assert "true sandwich" in check("four-d-2", (0, 2 * ALPHA)).message
    assert "−α, not +α" in check("four-d-2", (2 * ALPHA, 2 * ALPHA)).message
    assert "as a pair" in check("four-d-2", 2 * ALPHA).message
    assert "not the turns" in check("four-d-2", (3 * ALPHA, 0)).message


def test_four_d_3_any_point_of_the_fixed_plane():
    for answer in ([1, 0, 0, 1], [0, -1, 1, 0], [2, 3, -3, 2], Quaternion(0.5, -1, 1, 0.5), [sp.Rational(1, 2), 0, 0, sp.Rational(1, 2)]):
        assert check("four-d-3", answer).correct, answer
    assert "non-zero" in check("four-d-3", [0, 0, 0, 0]).message
    assert "sides swapped" in check("four-d-3", [1, 0, 0, -1]).message   # fixed by j p i instead
    assert "so it moves" in check("four-d-3", [1, 0, 0, 0]).message
