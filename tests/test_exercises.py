"""The exercise registry and the generic checkers of quatbook.exercises.

Each generic helper is tried on a right answer, on its accepted equivalents
(−q, a matrix, another form of the same expression) and on the typical
mistakes it promises to diagnose, so that the feedback a student reads is tested.
"""

import re
from pathlib import Path

import numpy as np
import pytest
import sympy

from quatbook import Quaternion, from_axis_angle, slerp
from quatbook import exercises as ex
from quatbook.complex_plane import ComplexNumber
from quatbook.exercises import RIGHT_WITHIN, ROUNDED_WITHIN, AnswerError, Feedback, check, checker, exercise_ids

BOOK = Path(__file__).resolve().parents[1] / "book"
Q45 = from_axis_angle([0, 0, 1], np.pi / 4)


@pytest.fixture
def registered():
    """Register throw-away checkers and remove them afterwards."""
    added = []

    def add(exercise_id, function):
        checker(exercise_id)(function)
        added.append(exercise_id)

    yield add
    for exercise_id in added:
        del ex._CHECKERS[exercise_id]


# ------------------------------------------------------------------ the registry
def test_check_gives_feedback_for_right_and_wrong(registered):
    registered("test-rotation", lambda a: ex.same_rotation(a, Q45))
    right = check("test-rotation", Q45)
    assert isinstance(right, Feedback) and right and right.exercise == "test-rotation"
    assert repr(right).startswith("✔ right (test-rotation)")
    assert right._repr_markdown_().startswith("✔ **Right.**")
    wrong = check("test-rotation", Quaternion(np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)))
    assert not wrong and "half angle" in wrong.message and "90°" in wrong.message and "45°" in wrong.message
    assert wrong._repr_markdown_().startswith("✘ **Not yet.**")


def test_unanswered_and_unreadable_answers_never_raise(registered):
    registered("test-any", lambda a: ex.same_rotation(a, Q45))
    for answer in (..., [..., 0, 0, 0], None, "q", [1, 2, 3], {"s": 1}, np.full(4, np.nan), Quaternion.from_array(np.ones((2, 4)))):
        feedback = check("test-any", answer)
        assert not feedback and feedback.message
    assert "replace the ..." in check("test-any", ...).message
    assert "3 numbers" in check("test-any", [1, 2, 3]).message
    assert "NaN" in check("test-any", np.full(4, np.nan)).message


def test_checker_may_return_bool_or_feedback_and_a_broken_one_is_reported(registered):
    registered("test-bool", lambda a: a == 3)
    registered("test-feedback", lambda a: Feedback("ignored", True, "fine"))
    registered("test-broken", lambda a: 1 / 0)
    assert check("test-bool", 3) and not check("test-bool", 4)
    assert check("test-feedback", 0).exercise == "test-feedback"
    broken = check("test-broken", 1)
    assert not broken and "ZeroDivisionError" in broken.message


def test_registry_rejects_duplicates_bad_ids_and_unknown_exercises(registered):
    registered("test-once", lambda a: True)

    def another_checker(answer):  # defined elsewhere than the first: not a cell run again
        return True

    with pytest.raises(ValueError, match="already has a checker"):
        checker("test-once")(another_checker)
    for bad in ("", "two words", None, "-leading"):
        with pytest.raises(ValueError, match="exercise id"):
            checker(bad)
    unknown = check("nope", 1)  # a mistyped id is feedback, not a traceback
    assert not unknown and "there is no exercise 'nope'" in unknown.message and "test-once" in unknown.message
    typo = check("test-onse", 1)
    assert not typo and "did you mean 'test-once'?" in typo.message
    assert "test-once" in exercise_ids() and exercise_ids("test-on") == ["test-once"]


def test_readers_refuse_truth_values_and_read_a_real_number_as_a_quaternion():
    for reader in (ex.as_number_answer, ex.as_complex_answer, ex.as_quaternion_answer, ex.as_vector_answer):
        for truth in (True, np.False_):
            with pytest.raises(AnswerError, match="a truth value"):
                reader(truth)
    for real in (2, 2.0, np.float32(2), sympy.Integer(2)):
        assert ex.as_quaternion_answer(real).as_array().tolist() == [2, 0, 0, 0]
    with pytest.raises(AnswerError, match="4 numbers"):
        ex.as_quaternion_answer(2j)  # a complex number is not the quaternion [λ, 0]
    assert ex.same_choice(True, True)[0] and ex.same_choice("false", False)[0]  # True/False options still read


# ------------------------------------------------------------------- rotations
@pytest.mark.parametrize(
    "answer, fragment",
    [
        (Q45, "a turn of 45° about (0, 0, 1)"),
        (-Q45, "double cover"),
        (list(Q45.components), "45°"),
        (Q45.to_matrix(), "45°"),
        (sympy.algebras.quaternion.Quaternion(sympy.cos(sympy.pi / 8), 0, 0, sympy.sin(sympy.pi / 8)), "45°"),
    ],
)
def test_same_rotation_accepts_equivalent_answers(answer, fragment):
    correct, message = ex.same_rotation(answer, Q45)
    assert correct and fragment in message


@pytest.mark.parametrize(
    "answer, fragment",
    [
        (Quaternion(np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)), "rotates by 90°, the exercise asks for 45°: did you forget the half angle"),
        (-Quaternion(np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)), "forget the half angle"),
        (from_axis_angle([0, 0, 1], np.pi / 8), "halved twice"),
        (from_axis_angle([0, 0, 1], 45), "np.radians(45)"),
        (Q45.conjugate(), "the other way"),
        (from_axis_angle([0, 0, -1], np.pi / 4), "the other way"),
        (Quaternion(Q45.x, Q45.y, Q45.z, Q45.s), "scalar is written last"),
        (2 * Q45, "divide it by q.norm()"),
        (from_axis_angle([0, 0, 1], np.pi / 3), "the axis is right"),
        (from_axis_angle([1, 0, 0], np.pi / 4), "the angle is right (45°), but the axis"),
        (Quaternion(0, 0, 0, 0), "zero quaternion"),
    ],
)
def test_same_rotation_diagnoses_typical_mistakes(answer, fragment):
    correct, message = ex.same_rotation(answer, Q45)
    assert not correct and fragment in message


def test_same_rotation_extremes_and_custom_mistakes():
    identity = Quaternion(1, 0, 0, 0)
    assert ex.same_rotation(identity, identity)[0] and ex.same_rotation(-identity, identity)[0]
    assert "identity" in ex.same_rotation(identity, identity)[1]
    half_turn = from_axis_angle([0, 1, 0], np.pi)
    assert ex.same_rotation(-half_turn, half_turn)[0]
    assert not ex.same_rotation(identity, half_turn)[0]
    assert ex.same_rotation(2 * Q45, Q45, require_unit=False)[0]
    special = from_axis_angle([1, 1, 0], 1.0)
    correct, message = ex.same_rotation(-special, Q45, mistakes=[(special, "a custom hint")])
    assert not correct and message == "a custom hint"


def test_same_composition_diagnoses_the_order_of_multiplication():
    q1, q2 = from_axis_angle([1, 0, 0], 0.3), from_axis_angle([0, 1, 0], 1.0)
    assert ex.same_composition(q2 * q1, q1, q2)[0]
    assert ex.same_composition(-(q2 * q1), q1, q2)[0]
    correct, message = ex.same_composition(q1 * q2, q1, q2)
    assert not correct and "wrong order" in message


def test_same_rotated_vector():
    p = [1.0, 0.0, 0.0]
    assert ex.same_rotated_vector(Q45.rotate(p), Q45, p)[0]
    assert ex.same_rotated_vector(Quaternion.pure(Q45.rotate(p)), Q45, p)[0]
    assert "q⁻¹ p q" in ex.same_rotated_vector(Q45.conjugate().rotate(p), Q45, p)[1]
    assert "twice the angle" in ex.same_rotated_vector((Q45 * Q45).rotate(p), Q45, p)[1]
    assert "vector part of q p" in ex.same_rotated_vector((Q45 * Quaternion.pure(p)).vector, Q45, p)[1]


def test_same_slerp_diagnoses_the_long_way_round():
    q1, q2 = from_axis_angle([0, 0, 1], 0.2), -from_axis_angle([0, 0, 1], 2.5)
    assert q1.dot(q2) < 0
    assert ex.same_slerp(slerp(q1, q2, 0.3), q1, q2, 0.3)[0]
    assert ex.same_slerp(-slerp(q1, q2, 0.3), q1, q2, 0.3)[0]
    correct, message = ex.same_slerp(slerp(q1, q2, 0.3, shortest=False), q1, q2, 0.3)
    assert not correct and "long way round" in message
    assert "swapped" in ex.same_slerp(slerp(q2, q1, 0.3), q1, q2, 0.3)[1]
    a, b = from_axis_angle([0, 0, 1], 0.0), from_axis_angle([0, 0, 1], 2.0)
    assert "lerp" in ex.same_slerp(0.7 * a + 0.3 * b, a, b, 0.3)[1]


# -------------------------------------------------------------- algebra
def test_same_product_and_same_quaternion():
    a, b = Quaternion(1, 2, 3, 4), Quaternion(0.5, -1, 2, 0.3)
    assert ex.same_product(a * b, a, b)[0]
    assert "wrong order" in ex.same_product(b * a, a, b)[1]
    no_cross = a * b - Quaternion.pure(np.cross(a.vector, b.vector))
    assert "cross product" in ex.same_product(no_cross, a, b)[1]
    assert "minus the answer" in ex.same_product(-(a * b), a, b)[1]
    assert "conjugate" in ex.same_quaternion(a.conjugate(), a)[1]
    assert "scalar is written last" in ex.same_quaternion([2, 3, 4, 1], a)[1]


def test_same_product_names_the_factors_and_the_component_by_component_slip():
    p, q = Quaternion(1, 2, 0, -1), Quaternion(3, 0, 1, 1)
    assert "that is q p, not p q" in ex.same_product(q * p, p, q, names=("p", "q"))[1]
    one_by_one = [1 * 3, 2 * 0, 0 * 1, -1 * 1]
    assert "component by component" in ex.same_product(one_by_one, p, q)[1]
    plus_dot = [1 * 3 + np.dot(p.vector, q.vector), *(p * q).vector]  # s_a s_b + a·b in the scalar part
    assert "wrong sign of a·b" in ex.same_product(plus_dot, p, q)[1]


def test_same_complex_product_diagnoses_the_slips_of_eq_8():
    z1, z2 = 3 + 2j, 1 - 4j
    assert ex.same_complex_product(z1 * z2, z1, z2)[0]
    assert "i² = +1: the term b₁b₂i² = (2)(−4)i² is +8, not −8" in ex.same_complex_product(-5 - 10j, z1, z2)[1]
    assert "real part by real part" in ex.same_complex_product(3 - 8j, z1, z2)[1]
    assert "conjugate of z₂, 1 + 4i" in ex.same_complex_product(z1 * z2.conjugate(), z1, z2)[1]
    assert "conjugate of p" in ex.same_complex_product(z1.conjugate() * z2, z1, z2, names=("p", "q"))[1]
    assert "the conjugate of the answer" in ex.same_complex_product((z1 * z2).conjugate(), z1, z2)[1]


def test_right_and_hint_words_of_an_exercise():
    mistakes = [(169, "that is |z|²; take its square root.")]
    kwargs = dict(mistakes=mistakes, right="√169 = 13.", hint="|z| = √(a² + b²).")
    assert ex.same_number(13, 13, **kwargs) == (True, "√169 = 13.")
    assert ex.same_number(169, 13, **kwargs) == (False, "that is |z|²; take its square root.")  # its own: no hint
    assert ex.same_number(-13, 13, **kwargs) == (False, "you have -13: the right size, but the wrong sign. |z| = √(a² + b²).")
    assert ex.same_number(5, 13, **kwargs) == (False, "you have 5; that is not the value. |z| = √(a² + b²).")
    assert ex.same_complex(1j, 1j, right="i.")[1] == "i."
    assert ex.same_complex(-2 - 1j, 2 + 1j, hint="Count again.")[1].endswith("(a half turn away). Count again.")
    assert ex.same_quaternion([0, 0, 1, 1], Quaternion(1, 0, 0, 0), hint="Use k j = −i.")[1] == "you have [0, (0, 1, 1)]; that is not the quaternion. Use k j = −i."
    assert ex.same_product([0, 0, 0, 0], Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0), right="i j = k.")[0] is False


def test_same_angle_up_to_whole_turns():
    theta = 3 * np.pi / 4
    correct, message = ex.same_angle(theta + 2 * np.pi, theta, whole_turns=True, right="θ = 3π/4.")
    assert correct and message.startswith("θ = 3π/4.") and "+1 × 360°" in message and "whole number of turns" in message
    assert ex.same_angle(theta, theta, whole_turns=True, right="θ = 3π/4.") == (True, "θ = 3π/4.")
    assert not ex.same_angle(theta + 2 * np.pi, theta)[0]  # without whole_turns the exact angle is asked for
    assert "turning the other way" in ex.same_angle(2 * np.pi - theta, theta, whole_turns=True)[1]
    assert "long way round" in ex.same_angle(2 * np.pi - theta, theta)[1]
    clockwise = [(-theta, "clockwise")]
    assert ex.same_angle(-theta + 4 * np.pi, theta, whole_turns=True, mistakes=clockwise)[1] == "clockwise"
    assert "in degrees" in ex.same_angle(135, theta, whole_turns=True)[1]
    assert "half angle" in ex.same_angle(2 * theta, theta)[1]  # a rotation's angle: q holds θ/2
    assert ex.same_angle(2 * theta, theta, half_angle=False)[1].endswith("twice the angle (135°): a factor of 2 too many.")


# ------------------------------------------------------------------ sympy
def test_same_expression_up_to_simplification_and_symbol_names():
    theta = sympy.symbols("theta", real=True)
    plain = sympy.Symbol("theta")  # a student's symbol without assumptions
    assert ex.same_expression(sympy.cos(plain) ** 2 - sympy.sin(plain) ** 2, sympy.cos(2 * theta))[0]
    assert ex.same_expression("2*sin(theta)*cos(theta)", sympy.sin(2 * theta))[0]
    assert "minus" in ex.same_expression(-sympy.sin(2 * theta), sympy.sin(2 * theta))[1]
    assert "twice" in ex.same_expression(2 * sympy.sin(theta / 2), sympy.sin(theta / 2))[1]
    assert "does not depend" in ex.same_expression(sympy.sin(theta) + sympy.Symbol("t"), sympy.sin(theta))[1]
    assert "depends on theta" in ex.same_expression(sympy.Integer(3), sympy.sin(theta))[1]
    q = Quaternion(sympy.cos(theta / 2), 0, 0, sympy.sin(theta / 2))
    assert ex.same_expression(q * q.conjugate(), Quaternion(1, 0, 0, 0))[0]
    assert "4 component(s)" in ex.same_expression(sympy.Integer(1), Quaternion(1, 0, 0, 0))[1]


# ------------------------------------------------------------------ numbers
def test_numbers_angles_complex_vectors_choices():
    assert ex.same_number(0.5000000001, 0.5)[0]
    assert "wrong sign" in ex.same_number(-0.5, 0.5)[1]
    assert "twice" in ex.same_number(1.0, 0.5)[1]
    assert ex.same_angle(np.pi / 4, np.pi / 4)[0] and ex.same_angle(45, np.pi / 4, degrees=True)[0]
    assert "in degrees" in ex.same_angle(45, np.pi / 4)[1]
    assert "in radians" in ex.same_angle(np.pi / 4, np.pi / 4, degrees=True)[1]
    assert "half angle" in ex.same_angle(np.pi / 2, np.pi / 4)[1]
    assert "long way round" in ex.same_angle(2 * np.pi - 1.0, 1.0)[1]
    assert ex.same_complex((3, 4), 3 + 4j)[0] and ex.same_complex(ComplexNumber(3, 4), 3 + 4j)[0]
    assert ex.same_complex(3 + 4 * sympy.I, 3 + 4j)[0]
    assert "conjugate" in ex.same_complex(3 - 4j, 3 + 4j)[1]
    assert "quarter turn" in ex.same_complex(-4 + 3j, 3 + 4j)[1]
    assert ex.same_vector(Quaternion(0, 1, 2, 3), [1, 2, 3])[0]
    assert "opposite" in ex.same_vector([-1, -2, -3], [1, 2, 3])[1]
    assert ex.same_choice(" b) ", "B")[0] and ex.same_choice("True", True)[0]
    assert ex.same_choice("a", "B", explanations={"A": "A rotates twice"}) == (False, "A rotates twice")
    with pytest.raises(AnswerError):
        ex.same_number("0.5", 0.5)
    with pytest.raises(AnswerError, match="symbols"):
        ex.same_number(sympy.Symbol("x"), 0.5)


# --------------------------------------------------------- the book's exercises
CHAPTERS = sorted(p for p in BOOK.glob("[0-9][0-9]-*.md"))
CHECK_CALL = re.compile(r"""check\(\s*["']([^"']+)["']""")


def test_every_exercise_in_the_book_has_a_checker():
    known = set(exercise_ids())
    used = {(p.name, i) for p in CHAPTERS for i in CHECK_CALL.findall(p.read_text(encoding="utf-8"))}
    assert not {u for u in used if u[1] not in known}, "check() calls with no registered checker"


@pytest.mark.parametrize("chapter", CHAPTERS, ids=lambda p: p.stem)
def test_every_chapter_has_two_checked_exercises(chapter):
    ids = set(CHECK_CALL.findall(chapter.read_text(encoding="utf-8"))) & set(exercise_ids())
    assert len(ids) >= 2, f"{chapter.name} has {len(ids)} checked exercise(s): {sorted(ids)}"


PAGES = sorted(BOOK.glob("*.md"))
FROM_THE_CHECKERS = re.compile(
    r"from\s+quatbook\.exercises(?P<module>\.\w+)?\s+import\s+(?P<names>\([^)]*\)|[^\n]*)"
    r"|import\s+quatbook\.exercises\b[^\n]*|from\s+quatbook\s+import\s+[^\n]*\bexercises\b[^\n]*")


def imported_from_the_checkers(text: str) -> set[str]:
    """What a page imports from quatbook.exercises, in code cells, code blocks or prose: the names from the
    package itself, and whole statements for a module of it (``from quatbook.exercises.part2 import ...``)."""
    found = set()
    for match in FROM_THE_CHECKERS.finditer(text):
        if match["names"] is None or match["module"]:
            found.add(match[0].strip())
            continue
        names = match["names"].split("#")[0].strip("() \n")
        found |= {name.split(" as ")[0].strip() for name in names.split(",") if name.strip()}
    return found


def test_the_import_finder_sees_every_form():
    text = ("from quatbook.exercises import check\nfrom quatbook.exercises import (checker,\n    same_rotation as sr)\n"
            "from quatbook.exercises.part2 import SQUAD_2_KEYS\nimport quatbook.exercises\n"
            "from quatbook import Quaternion, exercises\n")
    assert imported_from_the_checkers(text) == {
        "check", "checker", "same_rotation", "from quatbook.exercises.part2 import SQUAD_2_KEYS",
        "import quatbook.exercises", "from quatbook import Quaternion, exercises"}


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.stem)
def test_a_page_imports_nothing_from_the_checkers_but_check(page):
    """What a student reads and runs holds no expected answers: a chapter states its own data and imports
    only ``check``. The teacher's guide may import what its "add your own exercise" section shows."""
    text = page.read_text(encoding="utf-8")
    allowed = {"check"}
    if page.name == "teachers-guide.md":
        allowed |= {"checker", "exercise_ids"} | set(re.findall(r"`(same_\w+)`", text))
    assert imported_from_the_checkers(text) <= allowed, f"{page.name} imports from the checkers"


def test_the_teachers_guide_lists_every_helper_and_no_other():
    listed = set(re.findall(r"`(same_\w+)`", (BOOK / "teachers-guide.md").read_text(encoding="utf-8")))
    assert listed == {name for name in ex.__all__ if name.startswith("same_")}


# ------------------------------------------------------- the tolerance policy, on the real checkers

ROUNDED_NOTE = "Right to about 3 significant digits"


@pytest.mark.parametrize("exercise, exact, rounded", [
    ("complex-plane-and-rotors-2", (2 + 1j) * complex(0.5, np.sqrt(3) / 2), 0.134 + 2.232j),  # the solution's printout
    ("quaternion-algebra-3", np.pi / 3, 1.047),
    ("rotations-1", [np.sqrt(0.5), 0, np.sqrt(0.5), 0], [0.707, 0, 0.707, 0]),
    ("slerp-1", [np.cos(np.pi / 12), 0, 0, np.sin(np.pi / 12)], [0.966, 0, 0, 0.259]),
])
def test_exact_answers_are_right_and_rounded_ones_are_accepted_with_a_nudge(exercise, exact, rounded):
    right = check(exercise, exact)
    assert right and ROUNDED_NOTE not in right.message
    nudged = check(exercise, rounded)
    assert nudged and ROUNDED_NOTE in nudged.message


def test_the_policy_is_one_pair_of_tolerances():
    assert RIGHT_WITHIN == 1e-9 and ROUNDED_WITHIN == 5e-3
    assert check("quaternion-algebra-3", np.pi / 3 + 0.02).correct is False  # 2 significant digits: not yet


def test_rotations_1_wants_a_unit_quaternion_and_diagnoses_degrees_and_order():
    assert not check("rotations-1", [1, 0, 1, 0])  # the right direction, but not unit
    assert "length is |q| = 1.414" in check("rotations-1", [1, 0, 1, 0]).message
    assert "in degrees" in check("rotations-1", [np.cos(45), 0, np.sin(45), 0]).message
    assert "scalar is written last" in check("rotations-1", [0, np.sqrt(0.5), 0, np.sqrt(0.5)]).message
    matrix = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]  # 90° about y
    assert check("rotations-1", matrix)
    assert check("rotations-1", [-np.sqrt(0.5), 0, -np.sqrt(0.5), 0])  # −q


def test_slerp_1_names_both_mistakes_that_give_60_degrees_and_lerp():
    """60° about z is slerp at t = 2/3, and also slerp towards a q₂ built without the half angle: both are named."""
    two_thirds = [np.cos(np.pi / 6), 0, 0, np.sin(np.pi / 6)]  # slerp at t = 2/3: 60° about z
    message = check("slerp-1", two_thirds).message
    assert "1 − t" in message and "without the half angle" in message
    lerp = [1 - 1 / 3 * (1 - np.sqrt(0.5)), 0, 0, np.sqrt(0.5) / 3]
    assert "lerp" in check("slerp-1", lerp).message
    rounded_two_thirds = [0.866, 0, 0, 0.5]
    assert "1 − t" in check("slerp-1", rounded_two_thirds).message  # a rounded mistake is still named


@pytest.mark.parametrize("exercise", exercise_ids())
@pytest.mark.parametrize("answer", [None, "0.5", float("nan"), complex(float("nan"), 1), [1, 2], [[1, 2], [3, 4]],
                                    np.inf, True])
def test_every_exercise_meets_odd_answers_with_a_plain_message(exercise, answer):
    feedback = check(exercise, answer)
    assert feedback.correct is False and feedback.message
    assert "could not be checked" not in feedback.message, feedback.message  # an explained refusal, not a crash


def test_part_one_checkers_add_the_general_diagnoses_to_their_own_hints():
    turned_30 = (2 + 1j) * complex(np.sqrt(3) / 2, 0.5)  # p turned by 30° instead of 60°
    message = check("complex-plane-and-rotors-2", turned_30).message
    assert "right length" in message and "turned by -30°" in message and "eq. 22" in message
    assert "the conjugate of the answer" in check("complex-numbers-1", 11 + 10j).message
    inverse = [1 / 49, -4 / 49, -4 / 49, 4 / 49]  # q⁻¹ of eq. 59's q = [1, 4i + 4j − 4k], for quaternion-algebra-2
    assert check("quaternion-algebra-2", inverse)
    minus = [-c for c in inverse]  # not one of the exercise's own slips: the general diagnosis names it
    assert "minus the answer" in check("quaternion-algebra-2", minus).message


# ------------------------------------------------------------------ messages that point the right way
def _cases_of_the_class_review():
    """The answers a review, tried as a teacher grading a class, found answered wrongly or vaguely:
    each with words its message must have and words it must not."""
    from quatbook.exercises.part2 import ROTATIONS_4

    qx, qy = from_axis_angle(*ROTATIONS_4["first"]), from_axis_angle(*ROTATIONS_4["second"])
    p, q120 = np.array([1.0, 0.0, 0.0]), from_axis_angle((1, 1, 1), 2 * np.pi / 3)
    return [
        ("rotations-4", (qy * qx).conjugate(), ["the other way", "inverse"], []),
        ("rotations-2", (q120 * Quaternion.pure(p)).vector, ["vector part of q p", "sandwich"], ["normalise"]),
        ("slerp-1", [np.cos(np.pi / 6), 0, 0, np.sin(np.pi / 6)], ["without the half angle", "1 − t"], []),
        ("comparison-2", tuple(np.radians([40.0, 90.0, 0.0])), ["radians", "degrees"], []),
        ("rotations-2", from_axis_angle((1, 1, 1), 120.0).rotate(p), ["degrees", "radians"], []),
        ("rotations-4", from_axis_angle((0, 1, 0), 90.0) * from_axis_angle((1, 0, 0), 90.0), ["degrees", "radians"], []),
        ("comparison-1", from_axis_angle((0, 0, 1), 90.0).to_matrix(), ["90 radians", "degrees"], []),
        ("complex-plane-and-rotors-1", (3 + 4j) * np.exp(-90j), ["90 radians"], []),
        ("intro-2", [8, 2, 4, 4], ["10 times the answer", "right order"], ["scalar first"]),
        ("complex-numbers-2", -0.29 + 0.82j, ["rounded"], ["Multiply top and bottom", "turned by"]),
        ("rotations-1", ([0, 1, 0], np.pi / 2), ["axis and an angle", "the right rotation", "from_axis_angle"], ["inhomogeneous"]),
        ("rotations-1", ([0, 0, 1], np.pi / 2), ["axis and an angle", "about (0, 0, 1)", "from_axis_angle"], []),
    ]


@pytest.mark.parametrize("exercise, answer, has, has_not", _cases_of_the_class_review(),
                         ids=lambda c: c if isinstance(c, str) else "")
def test_a_known_wrong_answer_gets_the_message_that_explains_it(exercise, answer, has, has_not):
    feedback = check(exercise, answer)
    assert not feedback.correct
    assert [words for words in has if words not in feedback.message] == [], feedback.message
    assert [words for words in has_not if words in feedback.message] == [], feedback.message


def test_an_axis_angle_pair_is_refused_by_name_wherever_a_quaternion_is_read():
    with pytest.raises(AnswerError, match="an axis and an angle.*from_axis_angle"):
        ex.as_quaternion_answer(([0, 1, 0], np.pi / 2))
    assert ex.axis_angle_pair(([0, 1, 0], np.pi / 2))[1] == pytest.approx(np.pi / 2)
    assert ex.axis_angle_pair([1, 0, 0, 0]) is None and ex.axis_angle_pair(([1, 0], 1.0)) is None


def test_a_rounded_quaternion_or_number_is_called_rounded_and_a_far_one_is_not():
    q = from_axis_angle((0, 0, 1), np.pi / 3)
    near = np.round(q.as_array(), 2) + [0, 0, 0, 0.004]  # rounded to 2 decimals, then a little more
    assert "rounded" in ex.same_quaternion(near, q, atol=1e-9)[1]
    assert "rounded" not in ex.same_quaternion(q.as_array() + 0.05, q, atol=1e-9)[1]
    assert "rounded" in ex.same_number(1.05, 1.0472, atol=1e-9)[1]


def test_a_checker_cell_run_again_replaces_its_checker_and_a_taken_id_is_refused():
    source = ("from quatbook.exercises import checker\n"
              "@checker('my-class-rerun')\n"
              "def _(answer):\n    return answer == {n}, 'checked'\n")
    cell = {"__name__": "__main__"}
    try:
        exec(source.format(n=1), cell)
        exec(source.format(n=2), cell)  # the teacher edits the cell and runs it again
        assert check("my-class-rerun", 2).correct and not check("my-class-rerun", 1).correct
        with pytest.raises(ValueError, match="'rotations-1' already has a checker"):
            exec(source.replace("my-class-rerun", "rotations-1").format(n=1), {"__name__": "__main__"})
    finally:
        ex._CHECKERS.pop("my-class-rerun", None)
