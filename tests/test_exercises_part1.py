"""Tests for the Part I exercise checkers: right answers in every accepted form pass, typical slips fail
with the message that names the slip."""

import numpy as np
import pytest
import sympy
from sympy.algebras.quaternion import Quaternion as SympyQuaternion

from quatbook import I, J, K, Quaternion
from quatbook import complex_plane as cp
from quatbook.complex_plane import ComplexNumber
from quatbook.exercises import check, exercise_ids

PART1_IDS = ["intro-1", "intro-2"] + [f"complex-numbers-{n}" for n in (1, 2, 3)] + [
    f"powers-of-i-{n}" for n in (1, 2, 3)] + [f"complex-plane-and-rotors-{n}" for n in (1, 2, 3)] + [
    f"quaternion-algebra-{n}" for n in (1, 2, 3, 4)]

sqrt3 = sympy.sqrt(3)

RIGHT = {
    "intro-1": [1, K * J * I, [1, 0, 0, 0], SympyQuaternion(1, 0, 0, 0)],
    "intro-2": [[0.8, 0.2, 0.4, 0.4], Quaternion(0.8, 0.2, 0.4, 0.4), np.array([0.8, 0.2, 0.4, 0.4])],
    "complex-numbers-1": [11 - 10j, ComplexNumber(11, -10), (11, -10), 11 - 10 * sympy.I],
    "complex-numbers-2": [(-5 + 14j) / 17, sympy.Rational(-5, 17) + sympy.Rational(14, 17) * sympy.I,
                          cp.divide((3, 2), (1, -4)), (-5 / 17, 14 / 17)],
    "complex-numbers-3": [13, 13.0, sympy.sqrt(169), np.float64(13)],
    "powers-of-i-1": [-1j, ComplexNumber(0, -1), -sympy.I, (0, -1)],
    "powers-of-i-2": [1j, sympy.I, cp.power_of_i(-15)],
    "powers-of-i-3": [-1j, -sympy.I],
    "complex-plane-and-rotors-1": [4 - 3j, (4, -3), 4 - 3 * sympy.I],
    "complex-plane-and-rotors-2": [cp.rotate((2, 1), np.pi / 3), 1 - sqrt3 / 2 + (sqrt3 + sympy.Rational(1, 2)) * sympy.I,
                                   complex(1 - np.sqrt(3) / 2, np.sqrt(3) + 0.5)],
    "complex-plane-and-rotors-3": [3 * np.pi / 4, 3 * sympy.pi / 4, np.radians(135)],
    "quaternion-algebra-1": [[4, 7, -1, 0], Quaternion(1, 2, 0, -1) * Quaternion(3, 0, 1, 1),
                             SympyQuaternion(4, 7, -1, 0)],
    "quaternion-algebra-2": [Quaternion(1, -4, -4, 4) / 49, [sympy.Rational(1, 49), sympy.Rational(-4, 49),
                             sympy.Rational(-4, 49), sympy.Rational(4, 49)], Quaternion(1, 4, 4, -4).inverse()],
    "quaternion-algebra-3": [np.pi / 3, sympy.pi / 3, sympy.acos(sympy.Rational(1, 2))],
    "quaternion-algebra-4": [[0, 6, -6, -2], Quaternion(0, 6, -6, -2)],
}

#: (exercise, wrong answer, a phrase the explanation must contain)
WRONG = [
    ("intro-1", -1, "i j k = −1"),
    ("intro-1", K * J, "only k j"),
    ("intro-2", [0.2, 0.4, 0.4, 0.8], "scalar last"),
    ("intro-2", [0.8, 0.4, 0.4, 0.2], "reversed the whole list"),
    ("intro-2", [-0.8, -0.2, -0.4, -0.4], "−q"),
    ("complex-numbers-1", -5 - 10j, "i² = +1"),
    ("complex-numbers-1", 3 - 8j, "real part by real part"),
    ("complex-numbers-1", (3 + 2j) * (1 + 4j), "conjugate"),
    ("complex-numbers-2", -5 + 14j, "forgot the bottom"),
    ("complex-numbers-2", (1 - 4j) / (3 + 2j), "other way up"),
    ("complex-numbers-2", (11 - 10j) / 17, "z₂ itself"),
    ("complex-numbers-2", 3 - 0.5j, "part by part"),
    ("complex-numbers-2", (-5 + 14j) / np.sqrt(17), "not by |z₂|"),
    ("complex-numbers-3", 169, "square root"),
    ("complex-numbers-3", -119, "a² − b²"),
    ("complex-numbers-3", 17, "a + |b|"),
    ("powers-of-i-1", 1j, "backwards"),
    ("powers-of-i-1", -1, "modulo 4"),
    ("powers-of-i-2", -1j, "that is i^15"),
    ("powers-of-i-2", 1, "modulo 4"),
    ("powers-of-i-3", 1, "multiplied the exponents"),
    ("powers-of-i-3", 2 + 1j, "one of 1, i, −1, −i"),
    ("complex-plane-and-rotors-1", -4 + 3j, "counter-clockwise"),
    ("complex-plane-and-rotors-1", -3 - 4j, "half turn"),
    ("complex-plane-and-rotors-1", 3 - 4j, "mirror image"),
    ("complex-plane-and-rotors-2", cp.rotate((2, 1), 60.0), "60 radians"),
    ("complex-plane-and-rotors-2", cp.rotate((2, 1), -np.pi / 3), "clockwise"),
    ("complex-plane-and-rotors-2", cp.rotor(np.pi / 3), "rotor q itself"),
    ("complex-plane-and-rotors-3", 135, "degrees"),
    ("complex-plane-and-rotors-3", -3 * np.pi / 4, "other way"),
    ("complex-plane-and-rotors-3", np.pi, "π is the direction"),
    ("complex-plane-and-rotors-3", 5 * np.pi / 4, "other way (clockwise)"),  # −3π/4 + 2π: up to whole turns
    ("complex-plane-and-rotors-3", 3 * np.pi / 2, "twice θ (135°): a factor of 2 too many"),  # a rotor has no half angle
    # the general slips of a complex product and of an angle reach Part I through the helpers:
    ("complex-plane-and-rotors-1", -4 - 3j, "you used i² = +1"),
    ("complex-plane-and-rotors-2", complex(2 * 0.5, 1 * np.sqrt(3) / 2), "real part by real part"),
    ("powers-of-i-2", -1, "-15 = 4·(-4) + 1"),
    ("quaternion-algebra-1", Quaternion(3, 0, 1, 1) * Quaternion(1, 2, 0, -1), "that is q p, not p q"),
    ("quaternion-algebra-1", [3, 0, 0, -1], "component by component"),
    ("quaternion-algebra-1", [4, 6, 1, -2], "cross product"),
    ("quaternion-algebra-1", [2, 7, -1, 0], "with a minus"),
    ("quaternion-algebra-2", [1, -4, -4, 4], "conjugate q*"),
    ("quaternion-algebra-2", np.array([1, -4, -4, 4]) / 7, "not by |q| = 7"),
    ("quaternion-algebra-2", np.array([1, 4, 4, -4]) / 7, "normalised"),
    ("quaternion-algebra-2", np.array([1, 4, 4, -4]) / 49, "q itself by 49"),
    ("quaternion-algebra-3", 60, "degrees"),
    ("quaternion-algebra-3", 0.5, "arccosine"),
    ("quaternion-algebra-3", 2 * np.pi / 3, "2Ω"),
    ("quaternion-algebra-3", np.pi / 6, "half of Ω (60°): a factor of 2 missing"),
    ("quaternion-algebra-4", 0, "do not commute"),
    ("quaternion-algebra-4", [0, 3, -3, -1], "2 a × b"),
    ("quaternion-algebra-4", [0, -6, 6, 2], "qp − pq"),
    ("quaternion-algebra-4", Quaternion(2, 1, 1, 0) * Quaternion(1, 0, -1, 3), "pq alone"),
]


def test_every_part1_exercise_has_a_checker():
    assert set(PART1_IDS) <= set(exercise_ids())
    assert set(RIGHT) == set(PART1_IDS)


@pytest.mark.parametrize("exercise", PART1_IDS)
def test_right_answers_pass_in_every_form(exercise):
    for answer in RIGHT[exercise]:
        feedback = check(exercise, answer)
        assert feedback.correct, f"{exercise}: {answer!r} rejected: {feedback.message}"


@pytest.mark.parametrize("exercise, answer, phrase", WRONG)
def test_typical_slips_are_named(exercise, answer, phrase):
    feedback = check(exercise, answer)
    assert not feedback.correct
    assert phrase in feedback.message, feedback.message


@pytest.mark.parametrize("exercise", PART1_IDS)
def test_the_placeholder_answer_does_not_raise(exercise):
    feedback = check(exercise, ...)
    assert not feedback.correct and "replace the ..." in feedback.message


@pytest.mark.parametrize("exercise, answer", [
    ("complex-numbers-1", "11 - 10i"),
    ("complex-numbers-1", sympy.Symbol("a") + 1),
    ("quaternion-algebra-1", [1, 2, 3]),
    ("quaternion-algebra-2", Quaternion(np.zeros(3), 0, 0, 0)),
    ("complex-numbers-3", 13 + 1j),
])
def test_answers_of_the_wrong_kind_get_a_verdict_not_a_crash(exercise, answer):
    feedback = check(exercise, answer)
    assert not feedback.correct and feedback.message


def test_rotor_angle_accepts_whole_turns_added():
    feedback = check("complex-plane-and-rotors-3", 3 * np.pi / 4 + 2 * np.pi)
    assert feedback.correct and "whole number of turns" in feedback.message and "θ = 135° = 3π/4" in feedback.message


def test_a_truth_value_or_a_string_is_refused_with_a_reason():
    assert "a truth value" in check("complex-numbers-3", True).message
    assert "a truth value" in check("intro-1", np.True_).message  # not read as the number 1, the right answer
    assert "not a string" in check("complex-numbers-1", "11 - 10i").message
    assert "4 numbers" in check("quaternion-algebra-1", [1, 2]).message
