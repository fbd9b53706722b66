"""Answers as data (``book/_ext/answer_data.py``): what a student's kernel sends the grader, and what the
grader builds from it without running anything the kernel wrote.

Established here: every chapter solution's answer survives the trip (kernel → JSON → grader) and is
still right by its checker; data of a form the grader does not read, or too large, is refused with a
reason; text that sympy would evaluate as code never reaches a checker. These are checks on sample
inputs (the chapters' answers and the forms listed), not a proof that no other input can harm the grader.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import answer_checker
import answer_data
import grading_sandbox
from answer_data import UnreadableAnswer, answers_as_data, read_answer

from quatbook import Quaternion, from_axis_angle
from quatbook.complex_plane import ComplexNumber
from quatbook.exercises import check


def _trip(value):
    """A value sent as the kernel sends it (through JSON) and read back as the grader reads it."""
    data = json.loads(json.dumps(answers_as_data({"answer": value}, ["answer"])))["answer"]
    return read_answer(data)


@pytest.mark.parametrize("value", [
    0, -7, 2**80, 1.5, float("nan"), float("inf"), 3 - 4j, True, None, "b", ..., [1, 2.5, 3j], (1, (2, 3)),
    np.float32(0.25), np.int64(3), np.array([[1.0, 2.0], [3.0, 4.0]]), np.array([1, 2], dtype=np.float32),
    np.array([sp.Rational(1, 3), sp.sqrt(2)], dtype=object), sp.Rational(-5, 17) + 14 * sp.I / 17, sp.pi / 3,
    sp.cos(sp.Symbol("t", real=True)) ** 2, sp.Float("0.1", 30), sp.Matrix([[0, -1], [1, sp.Rational(1, 2)]]), sp.oo,
    Quaternion(1, 2, 3, 4), Quaternion(sp.sqrt(2) / 2, 0, sp.sqrt(2) / 2, 0), ComplexNumber(0.5, -2.0),
    Quaternion.from_array(np.arange(8.0).reshape(2, 4) + 1),
], ids=repr)
def test_a_value_comes_back_as_it_was_sent(value):
    back = _trip(value)
    assert type(back) is type(value) or (isinstance(value, sp.Basic) and isinstance(back, sp.Basic))
    if isinstance(value, Quaternion):
        assert np.array_equal(back.as_array(), value.as_array())
    elif isinstance(value, np.ndarray):
        assert back.dtype == value.dtype and back.shape == value.shape and np.array_equal(back, value)
    elif isinstance(value, sp.MatrixBase):
        assert back.shape == value.shape and sp.simplify(back - value).is_zero_matrix
    elif isinstance(value, sp.Basic):
        assert back == value or sp.simplify(back - value) == 0
    elif isinstance(value, float) and np.isnan(value):
        assert np.isnan(back)
    else:
        assert back == value or back is value


def test_every_chapter_answer_is_still_right_after_the_trip():
    """The answers as the chapters' solutions compute them (a few of each kind), sent and read back."""
    answers = {
        "rotations-1": [sp.sqrt(2) / 2, 0, sp.sqrt(2) / 2, 0],
        "rotations-2": from_axis_angle([1, 1, 1], 2 * np.pi / 3).rotate([1, 0, 0]),
        "rotations-4": from_axis_angle([0, 1, 0], np.pi / 2) * from_axis_angle([1, 0, 0], np.pi / 2),
        "complex-numbers-2": sp.Rational(-5, 17) + 14 * sp.I / 17,
        "quaternion-algebra-3": sp.pi / 3,
        "complex-plane-and-rotors-2": ComplexNumber(0.13397459621556163, 2.232050807568877),
        "comparison-2": (50, 90, 30),
        "sphere-1": np.array([sp.Rational(1, 3)] * 3, dtype=object),
    }
    for exercise, answer in answers.items():
        assert check(exercise, answer).correct, exercise
        assert check(exercise, _trip(answer)).correct, exercise


@pytest.mark.parametrize("data, reason", [
    ({"unreadable": "scipy.spatial.transform._rotation.Rotation"}, "Rotation, which the grader does not read"),
    ({"pickle": "gASV..."}, "unknown form"),
    ({"int": "9" * 1000}, "at most 400 digits"),
    ({"array": [1, 2, 3], "dtype": "<f8", "shape": [2, 2]}, "do not fill its shape"),
    ({"array": [], "dtype": "<U5", "shape": [0]}, "does not read"),
    ({"sympy": {"apply": "Function", "args": []}}, "Function, which the grader does not read"),
    ({"sympy": {"apply": "Pow", "args": [{"integer": "10"}, {"integer": "100000"}]}}, "exponent over 1000"),
    ({"sympy": {"constant": "__class__"}}, "does not read"),
    ({"list": [{"list": []}] * (answer_data.MOST_ITEMS + 1)}, "larger than the grader reads"),
    (json.loads("[" * 50 + "]" * 50), "unknown form"),
    ({"sympy": {"rational": ["1", "0"]}}, "denominator 0"),
])
def test_data_the_grader_does_not_read_is_refused_with_a_reason(data, reason):
    with pytest.raises(UnreadableAnswer, match=reason):
        read_answer(data)


def test_nesting_deeper_than_the_limit_is_refused():
    data = {"int": "1"}
    for _ in range(answer_data.MOST_DEPTH + 5):
        data = {"list": [data]}
    with pytest.raises(UnreadableAnswer, match="levels deep"):
        read_answer(data)


@pytest.mark.parametrize("text", ["b", "True", "cos(t)**2", "x^2 + 2*x", "(1, 0, 0)", "sqrt(3)/2", "-pi/3", "1e-3"])
def test_words_and_arithmetic_are_safe_text(text):
    assert answer_data.is_safe_text(text)


@pytest.mark.parametrize("text", [
    "__import__('os').system('id')", "open('/etc/passwd').read()", "breakpoint()", "input()", "x.__class__",
    "lambda: 0", "[c for c in ()]", "eval('1')", "getattr(x, y)", "2**10**10", "2**(10**10)", "9**99999",
    "factorial(10**9)", "'quoted'", "a if b else c",
])
def test_text_sympy_would_run_as_code_is_not_safe(text):
    assert not answer_data.is_safe_text(text)


def test_a_text_answer_that_would_run_code_is_marked_wrong_without_running(tmp_path):
    """sympy's sympify evaluates text with Python's eval: the grader must never hand it such text."""
    marker = tmp_path / "ran"
    text = f"__import__('pathlib').Path({str(marker)!r}).touch()"
    points, message = answer_checker.mark("complex-numbers-2", 1, {"list": [text]})
    assert points == 0 and "is not read by the grader" in message
    points, message = answer_checker.mark("complex-numbers-2", 1, text)
    assert points == 0 and not marker.exists()
    hidden = {"array": [{"tuple": [1.0, text]}] * 20, "dtype": "<f8,|O", "shape": [5, 4]}  # strings in a structured array
    points, message = answer_checker.mark("squad-2", 1, hidden)
    assert points == 0 and "does not read" in message and not marker.exists()


def test_an_answer_that_keeps_the_checker_busy_costs_only_its_own_marks():
    """A C-level computation that SIGALRM cannot stop: the checker's process is killed at its time limit,
    and the question it was on, and those after it, are marked as not reached."""
    slow = {"list": [{"sympy": {"apply": "floor", "args": [{"apply": "Pow", "args": [
        {"integer": "10"}, {"apply": "Mul", "args": [{"integer": "1000"}] * 3}]}]}}, 0, 0, 0]}
    right = {"list": [0, 1, 0]}
    questions = [{"name": "rotations-2", "points": 1, "answer": "a"}, {"name": "rotations-1", "points": 1, "answer": "b"},
                 {"name": "rotations-4", "points": 1, "answer": "c"}]
    verdicts = grading_sandbox.check_answers(questions, {"a": right, "b": slow, "c": right}, "venv", timeout=8)
    assert verdicts["rotations-2"][0] == 1 and set(verdicts) == {"rotations-2"}


def test_the_kernel_side_uses_nothing_but_the_standard_library_numpy_and_sympy():
    """The encoder runs in the student's kernel, where quatbook may be any edition: it names no quatbook import."""
    namespace: dict = {}
    exec(answer_data.ENCODER, namespace)  # the source as sent, defined on its own
    assert namespace["answers_as_data"]({"a": Quaternion(1, 0, 0, 0), "b": 2}, ["a", "b", "c"]) == {
        "a": {"quaternion": {"array": [1.0, 0.0, 0.0, 0.0], "dtype": "<f8", "shape": [4]}}, "b": {"int": "2"}}
    assert "import quatbook" not in answer_data.ENCODER and "from quatbook" not in answer_data.ENCODER
    assert Path(answer_data.__file__).name == "answer_data.py"
