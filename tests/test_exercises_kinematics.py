"""Tests for chapter 11's exercise checkers (rotations that move): right answers pass in every equivalent
form, the slips of the ½ in q̇ = ½ ω q, of |·|² and of units fail with a message that names them."""

import numpy as np
import pytest
import sympy as sp

from quatbook import Quaternion, from_axis_angle
from quatbook.exercises import check, exercise_ids

IDS = ["kinematics-1", "kinematics-2", "kinematics-3"]


def test_the_checkers_are_registered():
    assert set(IDS) <= set(exercise_ids())


@pytest.mark.parametrize("exercise", IDS)
def test_ellipsis_and_nonsense_give_feedback(exercise):
    assert "replace the ..." in check(exercise, ...).message
    for answer in ("a string", [1, 2], [[np.nan] * 4], None):
        assert not check(exercise, answer).correct


def test_kinematics_1_the_exponential_of_half_omega_t():
    quarter = from_axis_angle([0, 0, 1], np.pi / 2)
    r = sp.sqrt(2) / 2
    for answer in (quarter, -quarter, [r, 0, 0, r], quarter.as_array()):
        assert check("kinematics-1", answer).correct, answer
    assert "without the ½" in check("kinematics-1", Quaternion.pure([0, 0, np.pi / 2]).exp()).message
    assert "Euler step" in check("kinematics-1", [1, 0, 0, np.pi / 4]).message


def test_kinematics_2_the_factor_of_one_euler_step():
    w, h = sp.symbols("speed step")
    for answer in (1 + w**2 * h**2 / 4, 1 + (w * h / 2) ** 2, "1 + (speed*step)**2/4", 1 + sp.Symbol("speed", positive=True) ** 2 * h**2 / 4):
        assert check("kinematics-2", answer).correct, answer
    assert "with the ½" in check("kinematics-2", 1 + w**2 * h**2).message
    assert "not of |q|²" in check("kinematics-2", sp.sqrt(1 + w**2 * h**2 / 4)).message
    assert "not a number" in check("kinematics-2", (1 + w * h / 2) ** 2).message
    assert "through its square" in check("kinematics-2", 1 + w * h / 2).message


def test_kinematics_3_the_angular_velocity_from_two_samples():
    for answer in ([2, 0, 0], np.array([2.0, 0, 0]), Quaternion.pure([2, 0, 0])):
        assert check("kinematics-3", answer).correct, answer
    assert "half the angle" in check("kinematics-3", [1, 0, 0]).message
    assert "divide by Δt" in check("kinematics-3", [0.1, 0, 0]).message
    assert "degrees" in check("kinematics-3", [np.degrees(2), 0, 0]).message
