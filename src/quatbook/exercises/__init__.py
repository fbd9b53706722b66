"""Checkers for the book's exercises: ``check("rotations-2", answer)`` says right or wrong, and why.

Each chapter's checkers live in a module of this package (``part1.py``, ``part2.py``,
``part3.py``) and register themselves with :func:`checker`. A checker receives
the student's answer and returns ``(correct, message)`` (or a :class:`Feedback`).
It accepts every equivalent answer: q and −q for a rotation, sympy expressions
equal up to simplification, floats up to round-off.

Most checkers are one line, thanks to the generic helpers below. Each helper
returns ``(correct, message)`` and diagnoses the typical mistakes of its kind::

    @checker("rotations-2")
    def _(answer):
        return same_rotation(answer, from_axis_angle([0, 0, 1], np.pi / 4))

==============================  ====================================================================
helper                          accepts, and diagnoses
==============================  ====================================================================
:func:`same_rotation`           q or −q, a 3×3 matrix; the forgotten half angle, degrees for
                                radians, the inverse (turning the other way), scalar-last order
:func:`same_composition`        q₂q₁ for "q₁ first, then q₂"; the wrong order of multiplication
:func:`same_quaternion`         exactly this quaternion (sign matters), a real number λ as [λ, 0];
                                −q, q*, scalar-last order
:func:`same_product`            the Hamilton product a b; b a, components multiplied one by one,
                                a forgotten a × b, the sign of a·b
:func:`same_rotated_vector`     q p q⁻¹; q⁻¹ p q, a missing q⁻¹, a doubled angle
:func:`same_slerp`              slerp(q₁, q₂, t) up to sign; the long way round, swapped ends, lerp
:func:`same_expression`         sympy expressions equal up to simplification; sign, factor 2,
                                missing or extra symbols
:func:`same_number`             floats up to round-off; sign, factor 2
:func:`same_angle`              an angle in radians (or degrees), up to whole turns if asked;
                                degrees for radians, the half angle, −θ, 360° − θ
:func:`same_complex`            complex, ComplexNumber or (a, b); conjugate, sign, a turn of 90°,
                                swapped parts, the right length turned
:func:`same_complex_product`    the product z₁ z₂ (eq. 8); i² = +1, parts multiplied separately,
                                a conjugated factor
:func:`same_vector`             3-vectors or pure quaternions; the sign
:func:`same_choice`             one of several options (a letter, a word, True/False)
==============================  ====================================================================

Every helper takes ``mistakes=[(wrong_value, "what went wrong"), ...]`` for the
mistakes specific to one exercise; they are compared the same way as the answer,
and before the helper's own diagnoses. The helpers for numbers, angles, complex
numbers and quaternions also take ``right="..."``, what to say to a right answer
(the working, say), and ``hint="..."``, a sentence that follows the diagnosis of a
wrong answer that none of the exercise's ``mistakes`` explains::

    @checker("complex-numbers-1")
    def _(answer):
        return same_complex_product(answer, 3 + 2j, 1 - 4j, right="3 − 12i + 2i − 8i² = 11 − 10i.",
                                    hint="Expand (3 + 2i)(1 − 4i) term by term and replace i² by −1.")

An answer that cannot be read raises :class:`AnswerError`, which :func:`check`
turns into feedback: a student's cell never stops the notebook with a traceback.

**One tolerance policy** for every exercise, applied by :func:`check`. It runs the
checker twice if need be: first with numbers compared to within :data:`RIGHT_WITHIN`
(1e-9: round-off), then to within :data:`ROUNDED_WITHIN` (5e-3: what rounding numbers
of size about 1 to 3 significant digits leaves, as in ``0.134 + 2.232j`` or ``1.047``
for π/3). Right in the first run is right; right only in the second is accepted, with a
nudge to keep more digits; otherwise the second run's diagnosis is shown, so that a
rounded answer with a typical mistake is still recognised. Every comparison in the
checkers reads the tolerance of the run from :func:`tolerance`.
"""

from __future__ import annotations

import cmath
import contextlib
import contextvars
import difflib
import importlib
import math
import numbers
import pkgutil
import re
from dataclasses import dataclass
from typing import Callable, Iterable

import numpy as np
import sympy

from ..complex_plane import ComplexNumber
from ..quaternion import Quaternion

_CHECKERS: dict[str, Callable] = {}
_ID_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
_NOT_ANSWERED = "replace the ... with your answer, then run the cell again."

#: Numbers this close to the right ones are right (round-off).
RIGHT_WITHIN = 1e-9
#: Numbers this close are right to about 3 significant digits: accepted, with a nudge.
ROUNDED_WITHIN = 5e-3
_ROUNDED_NOTE = (" (Right to about 3 significant digits. Keep more digits, or an exact form such as "
                 "np.pi / 3 or np.sqrt(2) / 2, and the answer is exact.)")
_TOLERANCE = contextvars.ContextVar("tolerance", default=RIGHT_WITHIN)
#: The name the tolerance had before the policy (code written for it keeps working): :data:`RIGHT_WITHIN`.
ATOL = RIGHT_WITHIN


def tolerance() -> float:
    """The tolerance of the current run of a checker: :data:`RIGHT_WITHIN`, then :data:`ROUNDED_WITHIN`."""
    return _TOLERANCE.get()


@contextlib.contextmanager
def _compared_within(atol: float):
    token = _TOLERANCE.set(atol)
    try:
        yield
    finally:
        _TOLERANCE.reset(token)


# ======================================================================== registry
@dataclass
class Feedback:
    """The verdict on one answer: ``correct`` and a sentence that explains it."""

    exercise: str
    correct: bool
    message: str

    def __bool__(self) -> bool:
        return self.correct

    def __repr__(self) -> str:
        mark = "✔ right" if self.correct else "✘ not yet"
        return f"{mark} ({self.exercise}): {self.message}"

    def _repr_markdown_(self) -> str:
        mark = "✔ **Right.**" if self.correct else "✘ **Not yet.**"
        return f"{mark} {self.message}"


class AnswerError(ValueError):
    """The answer cannot be read as what the exercise asks for; the message tells the student why."""


def checker(exercise_id: str):
    """Register ``function(answer) -> (correct, message)`` as the checker of an exercise.

    The function may also return a bare ``bool`` or a :class:`Feedback`. Ids are
    short and stable, e.g. ``"rotations-2"``: letters, digits, ``-``, ``_`` and ``.``.

    Defining the checker again, in the same module and under the same name (a notebook cell run a
    second time), replaces it.

    Raises
    ------
    ValueError
        If the id is malformed, or already has a checker defined elsewhere.
    """
    if not isinstance(exercise_id, str) or not _ID_PATTERN.match(exercise_id):
        raise ValueError(
            f"an exercise id is a short word such as 'rotations-2' (letters, digits, '-', '_', '.'); got {exercise_id!r}."
        )

    def register(function):
        known = _CHECKERS.get(exercise_id)
        where = lambda f: (getattr(f, "__module__", None), getattr(f, "__qualname__", None))  # noqa: E731
        if known is not None and where(known) != where(function):
            raise ValueError(f"exercise {exercise_id!r} already has a checker ({'.'.join(map(str, where(known)))}); "
                             "give yours another id.")
        _CHECKERS[exercise_id] = function
        return function

    return register


def _load_all() -> None:
    for module in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{module.name}")


def exercise_ids(prefix: str = "") -> list[str]:
    """Every exercise that has a checker (only those starting with ``prefix``, if given)."""
    _load_all()
    return sorted(i for i in _CHECKERS if i.startswith(prefix))


def check(exercise_id: str, answer) -> Feedback:
    """Check a student's answer to an exercise and explain the verdict, under the tolerance policy.

    An unanswered exercise (``answer = ...``), an answer that cannot be read and an
    exercise id that does not exist give a "not yet" :class:`Feedback` that says why,
    never an exception, so that a student notebook runs from top to bottom.
    """
    _load_all()
    if exercise_id not in _CHECKERS:
        near = difflib.get_close_matches(str(exercise_id), list(_CHECKERS), n=1)
        hint = f"did you mean {near[0]!r}?" if near else f"the exercises are: {', '.join(sorted(_CHECKERS))}."
        return Feedback(str(exercise_id), False, f"there is no exercise {exercise_id!r}; {hint}")
    if _contains_ellipsis(answer):
        return Feedback(exercise_id, False, _NOT_ANSWERED)
    with _compared_within(RIGHT_WITHIN):
        verdict = _run(exercise_id, answer)
    if verdict.correct:
        return verdict
    with _compared_within(ROUNDED_WITHIN):
        rounded = _run(exercise_id, answer)
    if rounded.correct:
        return Feedback(exercise_id, True, rounded.message + _ROUNDED_NOTE)
    return rounded


def _run(exercise_id: str, answer) -> Feedback:
    """One run of a checker, its verdict as :class:`Feedback` (an unreadable answer is a "not yet")."""
    try:
        verdict = _CHECKERS[exercise_id](answer)
    except ValueError as error:  # AnswerError, or a checker's own "this is not a quaternion" message
        return Feedback(exercise_id, False, str(error))
    except Exception as error:  # noqa: BLE001 - a student's odd answer must not stop the notebook
        return Feedback(
            exercise_id,
            False,
            f"the answer could not be checked ({type(error).__name__}: {error}). "
            "Check that it is the kind of object the exercise asks for.",
        )
    if isinstance(verdict, Feedback):
        return Feedback(exercise_id, verdict.correct, verdict.message)
    if isinstance(verdict, (bool, np.bool_)):
        return Feedback(exercise_id, bool(verdict), "that is right." if verdict else "that is not the answer.")
    correct, message = verdict
    return Feedback(exercise_id, bool(correct), message)


def _contains_ellipsis(answer) -> bool:
    if answer is ...:
        return True
    if isinstance(answer, (list, tuple)):
        return any(_contains_ellipsis(a) for a in answer)
    if isinstance(answer, np.ndarray) and answer.dtype == object:
        return any(a is ... for a in answer.flat)
    return False


# ===================================================================== formatting
def _num(x) -> str:
    x = float(x) + 0.0
    if abs(x - round(x)) < 1e-9:
        return str(int(round(x)))
    return f"{x:.4g}"


def _deg(radians) -> str:
    return f"{_num(math.degrees(float(radians)))}°"


def vector_text(v) -> str:
    """A vector as the feedback prints it: (x, y, z), each number rounded for reading."""
    return "(" + ", ".join(_num(c) for c in np.asarray(v, dtype=float)) + ")"


def quaternion_text(q: Quaternion) -> str:
    """A quaternion as the feedback prints it: [s, (x, y, z)], each number rounded for reading."""
    s, x, y, z = (float(c) for c in q.components)
    return f"[{_num(s)}, {vector_text([x, y, z])}]"


def _cplx(z: complex) -> str:
    re_, im = _num(z.real), _num(abs(z.imag))
    return f"{re_} {'-' if z.imag < 0 else '+'} {im}i"


# ====================================================================== coercion
def _reject_odd(answer, what: str):
    if answer is None:
        raise AnswerError(f"your answer is None: the cell computes nothing. Give {what}.")
    if isinstance(answer, (bool, np.bool_)):
        raise AnswerError(f"your answer is {answer}, a truth value; give {what}.")
    if isinstance(answer, str) and what != "an expression":
        raise AnswerError(f"your answer is the text {answer!r}; give {what}, not a string.")


def _finite(values: np.ndarray, what: str) -> np.ndarray:
    if not np.all(np.isfinite(values)):
        raise AnswerError(f"{what} contains NaN or infinity: check for a division by zero.")
    return values


def axis_angle_pair(answer) -> tuple[np.ndarray, float] | None:
    """The answer read as an (axis, angle) pair, ``([x, y, z], θ)``, or None if it is not one."""
    if not isinstance(answer, (tuple, list)) or len(answer) != 2 or isinstance(answer[1], (list, tuple, np.ndarray)):
        return None
    try:
        axis = np.array([float(sympy.N(c)) if isinstance(c, sympy.Basic) else float(c) for c in answer[0]])
        angle = float(sympy.N(answer[1])) if isinstance(answer[1], sympy.Basic) else float(answer[1])
    except (TypeError, ValueError):
        return None
    return (axis, angle) if axis.shape == (3,) and np.all(np.isfinite(axis)) and math.isfinite(angle) else None


def _from_pair(pair: tuple[np.ndarray, float]) -> str:
    """The call that makes the quaternion of an (axis, angle) pair, as a student would type it."""
    axis, angle = pair
    return f"from_axis_angle({vector_text(axis)}, {_num(angle)})"


def _pair_refused(pair: tuple[np.ndarray, float]) -> AnswerError:
    axis, angle = pair
    return AnswerError(
        f"you gave an axis and an angle, {vector_text(axis)} and {_num(angle)} rad; the exercise asks for the "
        f"quaternion [s, x, y, z] itself: {_from_pair(pair)} turns the pair into it.")


def as_quaternion_answer(answer) -> Quaternion:
    """Read a single numeric quaternion from a student's answer.

    Accepts a :class:`~quatbook.Quaternion`, sympy's own Quaternion, four
    numbers ``[s, x, y, z]`` (list, tuple or array), or a real number λ, which
    is the quaternion [λ, 0]. Sympy numbers such as ``sqrt(2)/2`` are evaluated.

    Raises
    ------
    AnswerError
        If the answer is not one quaternion with four finite numbers.
    """
    _reject_odd(answer, "a quaternion [s, x, y, z]")
    pair = axis_angle_pair(answer)
    if pair is not None:
        raise _pair_refused(pair)
    if isinstance(answer, numbers.Real):  # int, float, numpy and sympy real numbers: λ = [λ, 0]
        answer = [as_number_answer(answer), 0, 0, 0]
    if isinstance(answer, sympy.algebras.quaternion.Quaternion):
        answer = [answer.a, answer.b, answer.c, answer.d]
    if isinstance(answer, Quaternion):
        if answer.shape:
            raise AnswerError(f"your answer is a batch of quaternions with shape {answer.shape}; give a single one.")
        answer = list(answer.components)
    try:
        values = np.array([complex(sympy.N(c)) if isinstance(c, sympy.Basic) else c for c in np.ravel(np.asarray(answer, dtype=object))])
    except (TypeError, ValueError) as error:
        raise AnswerError(f"your answer cannot be read as a quaternion [s, x, y, z] of numbers ({error}).") from None
    if values.size == 3:
        raise AnswerError("your answer has 3 numbers; a quaternion has 4, the scalar first: [s, x, y, z].")
    if values.size != 4 or np.ndim(answer) > 1:
        raise AnswerError(f"a quaternion has 4 numbers [s, x, y, z]; your answer has shape {np.shape(answer)}.")
    values = values.astype(complex)
    if np.any(np.abs(values.imag) > 1e-12):
        raise AnswerError("your quaternion has complex components; its four components are real numbers.")
    return Quaternion.from_array(_finite(values.real.astype(float), "your quaternion"))


def as_number_answer(answer) -> float:
    """Read one real number (int, float, numpy or sympy number, 1-element array).

    Raises
    ------
    AnswerError
        If the answer is not a single finite real number.
    """
    _reject_odd(answer, "a number")
    if isinstance(answer, Quaternion):
        raise AnswerError("your answer is a quaternion; the exercise asks for a single number.")
    if isinstance(answer, sympy.Basic):
        if answer.free_symbols:
            raise AnswerError(f"your answer {answer} still contains the symbols {sorted(map(str, answer.free_symbols))}; give a number.")
        answer = complex(sympy.N(answer))
    if np.size(answer) != 1:
        raise AnswerError(f"the exercise asks for one number; your answer has shape {np.shape(answer)}.")
    try:
        value = complex(np.ravel(np.asarray(answer))[0])
    except (TypeError, ValueError):
        raise AnswerError(f"your answer {answer!r} is not a number.") from None
    if abs(value.imag) > 1e-12:
        raise AnswerError(f"your answer {_cplx(value)} is complex; the exercise asks for a real number.")
    return float(_finite(np.array(value.real), "your number"))


def as_complex_answer(answer) -> complex:
    """Read one complex number: ``complex``, :class:`~quatbook.complex_plane.ComplexNumber`, a pair ``(a, b)``, sympy.

    Raises
    ------
    AnswerError
        If the answer is not a single finite complex number.
    """
    _reject_odd(answer, "a complex number such as 3 + 4j")
    if isinstance(answer, ComplexNumber) or (isinstance(answer, (tuple, list)) and len(answer) == 2):
        re_, im = (complex(sympy.N(c)) if isinstance(c, sympy.Basic) else c for c in answer)
        try:
            value = complex(re_) + 1j * complex(im)
        except (TypeError, ValueError):
            raise AnswerError(f"the pair {answer!r} is not two numbers (a, b) for a + bi.") from None
    elif isinstance(answer, sympy.Basic):
        if answer.free_symbols:
            raise AnswerError(f"your answer {answer} still contains the symbols {sorted(map(str, answer.free_symbols))}.")
        value = complex(sympy.N(answer))
    elif isinstance(answer, Quaternion):
        raise AnswerError("your answer is a quaternion; the exercise asks for a complex number a + bi.")
    else:
        if np.size(answer) != 1:
            raise AnswerError(f"the exercise asks for one complex number; your answer has shape {np.shape(answer)}.")
        try:
            value = complex(np.ravel(np.asarray(answer))[0])
        except (TypeError, ValueError):
            raise AnswerError(f"your answer {answer!r} is not a complex number (write 3 + 4j in Python).") from None
    if not cmath.isfinite(value):
        raise AnswerError("your complex number contains NaN or infinity.")
    return value


def as_vector_answer(answer, size: int = 3) -> np.ndarray:
    """Read a vector of ``size`` real numbers; for 3-vectors a pure quaternion [0, v] is accepted too.

    Raises
    ------
    AnswerError
        If the answer does not have ``size`` finite numbers.
    """
    _reject_odd(answer, f"a vector of {size} numbers")
    if isinstance(answer, Quaternion) or (size == 3 and np.size(answer) == 4 and not isinstance(answer, sympy.Basic)):
        q = as_quaternion_answer(answer)
        if size != 3 or abs(float(q.s)) > tolerance():
            raise AnswerError(f"your answer is a quaternion with scalar part {_num(q.s)}; the exercise asks for a vector.")
        return np.array([q.x, q.y, q.z], dtype=float)
    try:
        values = np.array(
            [float(sympy.N(c)) if isinstance(c, sympy.Basic) else float(c) for c in np.ravel(np.asarray(answer, dtype=object))]
        )
    except (TypeError, ValueError):
        raise AnswerError(f"your answer cannot be read as a vector of {size} real numbers.") from None
    if values.size != size:
        raise AnswerError(f"the exercise asks for a vector of {size} numbers; yours has {values.size}.")
    return _finite(values, "your vector")


def as_expression_answer(answer):
    """Read a sympy expression: an expression, a number, a string such as ``"cos(t)**2"``, or a
    :class:`~quatbook.Quaternion`, matrix or list of them (returned as a list of components)."""
    _reject_odd(answer, "an expression")
    if isinstance(answer, Quaternion):
        return [sympy.sympify(c) for c in answer.components]
    if isinstance(answer, sympy.algebras.quaternion.Quaternion):
        return [answer.a, answer.b, answer.c, answer.d]
    if isinstance(answer, sympy.MatrixBase):
        return list(answer)
    if isinstance(answer, (list, tuple, np.ndarray)):
        return [as_expression_answer(a) for a in np.ravel(np.asarray(answer, dtype=object))]
    try:
        return sympy.sympify(answer)
    except (sympy.SympifyError, TypeError, SyntaxError):
        raise AnswerError(f"sympy cannot read your answer {answer!r} as an expression.") from None


# ======================================================================== numbers
def _matches(found: Callable[[object], bool], mistakes: Iterable) -> str | None:
    for wrong, message in mistakes:
        try:
            if found(wrong):
                return message
        except (AnswerError, TypeError, ValueError):
            continue
    return None


def close(a, b, atol: float) -> bool:
    """True when two numbers or arrays agree to within ``atol`` (absolute)."""
    return bool(np.allclose(a, b, rtol=0, atol=atol))


def _wrong(own: str | None, general: str | None, fallback: str, hint: str, method_right: str | None = None):
    """The verdict on a wrong answer: the exercise's own diagnosis ``own`` (from ``mistakes=``) alone;
    otherwise the helper's ``general`` diagnosis, followed by the exercise's ``hint``; otherwise
    ``method_right`` alone, a diagnosis that says the method was right (rounded numbers, a scale
    factor), which a hint about the method would contradict; otherwise the ``fallback`` and the hint."""
    if own:
        return False, own
    if general:
        return False, f"{general} {hint}".strip()
    if method_right:
        return False, method_right
    return False, f"{fallback} {hint}".strip()


#: Numbers this close to the right ones, though not within :data:`ROUNDED_WITHIN`, look rounded to
#: 2 decimals: the diagnosis says so, and no hint about the method follows.
LOOKS_ROUNDED_WITHIN = 1e-2


def rounded_note(shown: str, distance: float, atol: float) -> str | None:
    """The diagnosis of an answer ``distance`` from the right one, when that is more than the run's
    tolerance ``atol`` but within :data:`LOOKS_ROUNDED_WITHIN`: it was rounded (or None)."""
    if atol < distance <= LOOKS_ROUNDED_WITHIN:
        return (f"you have {shown}, {_num(distance)} from the answer: the method looks right, but the numbers were "
                "rounded too far (about 3 significant digits are accepted). Keep every digit Python gives, or an "
                "exact form such as (-5 + 14j) / 17 or np.sqrt(2) / 2.")
    return None


def same_number(answer, expected, *, atol: float | None = None, what: str = "the value", mistakes: Iterable = (),
                right: str | None = None, hint: str = ""):
    """Is the answer the real number ``expected`` (within ``atol``)?

    Diagnoses a wrong sign and a factor of 2 or ½ (for angles, see :func:`same_angle`).

    Parameters
    ----------
    answer : number
        The student's answer: int, float, numpy or sympy number (a truth value is refused).
    expected : float
    what : str
        What the number is, for the messages ("|5 − 12i|").
    mistakes : iterable of (value, str)
        The exercise's own typical wrong answers and what went wrong.
    right : str, optional
        What to say to a right answer, in place of "{what} is {expected}.".
    hint : str
        A sentence that follows the diagnosis of a wrong answer that none of ``mistakes`` explains.
    """
    atol = tolerance() if atol is None else atol
    value = as_number_answer(answer)
    expected = float(expected)
    if close(value, expected, atol):
        return True, right or f"{what} is {_num(expected)}."
    own = _matches(lambda w: close(value, float(w), atol), mistakes)
    return _wrong(own, _number_mistake(value, expected, atol, what), f"you have {_num(value)}; that is not {what}.", hint,
                  rounded_note(_num(value), abs(value - expected), atol))


def _number_mistake(value: float, expected: float, atol: float, what: str) -> str | None:
    """What a wrong number says about the mistake (or None): the sign, a factor 2 or ½."""
    if expected == 0:
        return None
    if close(value, -expected, atol):
        return f"you have {_num(value)}: the right size, but the wrong sign."
    if close(value, 2 * expected, atol):
        return f"you have {_num(value)}, twice {what}: a factor of 2 too many."
    if close(value, expected / 2, atol):
        return f"you have {_num(value)}, half of {what}: a factor of 2 missing."
    return None


def same_angle(answer, expected, *, degrees: bool = False, whole_turns: bool = False, half_angle: bool = True,
               what: str = "the angle", mistakes: Iterable = (), right: str | None = None, hint: str = ""):
    """Is the answer the angle ``expected`` (given in radians)?

    The student answers in radians, or in degrees with ``degrees=True``.
    Diagnoses degrees for radians (and back), the half or double angle, 360° − θ
    and −θ. ``mistakes``, ``right`` and ``hint`` work as in :func:`same_number`.

    Parameters
    ----------
    whole_turns : bool
        If True, an angle is right up to whole turns (θ + k·360°, the same direction), and so are
        the mistakes: for the angle of a rotor or a direction. Then −θ and 360° − θ are one mistake.
    half_angle : bool
        If True (the default: the angle θ of a rotation, whose quaternion holds θ/2), twice or half
        the angle is diagnosed as the half angle forgotten or taken twice; if False (a rotor's angle,
        the angle between two quaternions), as a plain factor of 2.
    """
    value = as_number_answer(answer)
    expected = float(expected)
    unit = math.degrees if degrees else (lambda x: x)
    turn, atol = unit(2 * math.pi), tolerance() * (100 if degrees else 1)
    shown = _deg

    def turns_away(radians) -> float:
        return (value - unit(radians)) / turn

    def same(radians):
        difference = value - unit(radians)
        if whole_turns:
            difference -= turn * round(turns_away(radians))
        return abs(difference) <= atol

    shown_value = f"{_num(value)}°" if degrees else f"{_num(value)} rad = {_deg(value)}"
    if same(expected):
        message = right or f"{what} is {shown(expected)}" + ("." if degrees else f" = {_num(expected)} rad.")
        turns = round(turns_away(expected))
        if turns:
            message += (f" Yours, {shown_value}, differs from it by {turns:+d} × 360°: right up to a whole number "
                        "of turns, which end in the same place.")
        return True, message
    own = _matches(lambda w: same(float(w)), mistakes)
    general = None
    if not degrees and close(value, math.degrees(expected), max(1e-4, 100 * tolerance())):
        general = f"you gave {what} in degrees ({_num(value)}); the exercise asks for radians: np.radians({_num(value)})."
    elif degrees and close(value, expected, tolerance()) and expected != 0:
        general = f"you gave {what} in radians ({_num(value)}); the exercise asks for degrees: np.degrees({_num(value)})."
    elif expected != 0 and same(2 * expected):
        general = f"you have {shown_value}, twice {what} ({shown(expected)}): " + (
            "did you forget the half angle, or double it twice?" if half_angle else "a factor of 2 too many.")
    elif expected != 0 and same(expected / 2):
        general = f"you have {shown_value}, half of {what} ({shown(expected)}): " + (
            "the half angle goes into q, but q turns by the whole angle." if half_angle else "a factor of 2 missing.")
    elif expected != 0 and same(-expected):
        general = f"you have {shown_value}: the right size, but turning the other way."
    elif expected != 0 and same(2 * math.pi - expected):
        general = f"you have {shown_value}, which is 360° − {shown(expected)}: the long way round. The exercise asks for {shown(expected)}."
    return _wrong(own, general, f"you have {shown_value}; the exercise asks for a different angle.", hint)


def same_complex(answer, expected, *, atol: float | None = None, mistakes: Iterable = (), right: str | None = None,
                 hint: str = ""):
    """Is the answer the complex number ``expected``?

    Accepts ``complex`` (3 + 4j), ComplexNumber, a pair (a, b) or a sympy
    number. Diagnoses the conjugate, the sign, a turn by ±90° (a factor ±i),
    swapped real and imaginary parts and the right length turned by another
    angle (:func:`complex_mistake`). ``mistakes``, ``right`` and ``hint`` work as
    in :func:`same_number`.
    """
    atol = tolerance() if atol is None else atol
    z = as_complex_answer(answer)
    e = complex(expected.re, expected.im) if isinstance(expected, ComplexNumber) else complex(expected)

    def same(w):
        w = complex(w.re, w.im) if isinstance(w, ComplexNumber) else complex(w)
        return abs(z - w) <= atol

    if same(e):
        return True, right or f"the number is {_cplx(e)}."
    return _wrong(_matches(same, mistakes), complex_mistake(z, e, atol), f"you have {_cplx(z)}; that is not the answer.", hint,
                  rounded_note(_cplx(z), abs(z - e), atol))


def complex_mistake(z: complex, e: complex, atol: float | None = None) -> str | None:
    """What a wrong complex number ``z`` says about the mistake, when ``e`` is right (or None):
    the conjugate, the sign, a factor ±i, swapped parts, or the right length in the wrong direction."""
    atol = tolerance() if atol is None else atol
    z, e = complex(z), complex(e)

    def same(w):
        return abs(z - w) <= atol

    if e != 0:
        if same(e.conjugate()):
            return f"you have {_cplx(z)}, the conjugate of the answer: check the sign of the imaginary part (i² = −1)."
        if same(-e):
            return f"you have {_cplx(z)}: the right size, the wrong sign (a half turn away)."
        if same(1j * e) or same(-1j * e):
            return f"you have {_cplx(z)}: a quarter turn (a factor ±i) away from the answer; count the powers of i again."
        if same(complex(e.imag, e.real)):
            return f"you have {_cplx(z)}: the real and imaginary parts are swapped."
        if abs(abs(z) - abs(e)) <= atol and abs(z - e) > LOOKS_ROUNDED_WITHIN:  # nearer: rounded (same_complex)
            turn = math.degrees(cmath.phase(z / e))
            return (f"you have {_cplx(z)}: the right length |z| = {_num(abs(e))}, but turned by {_num(turn)}° "
                    "from the answer.")
    return None


def _signed(x: float) -> str:
    return f"{'-' if x < 0 else '+'}{_num(abs(x))}"


def same_complex_product(answer, z1, z2, *, names: tuple[str, str] = ("z₁", "z₂"), mistakes: Iterable = (),
                         right: str | None = None, hint: str = ""):
    """Is the answer the complex product z₁ z₂ (eq. 8)?

    Diagnoses i² = +1 in place of −1, real parts and imaginary parts multiplied
    separately, and one factor replaced by its conjugate; then what
    :func:`same_complex` diagnoses. ``names`` are the factors' names in the
    exercise, for the messages; ``mistakes``, ``right`` and ``hint`` work as in
    :func:`same_number`.
    """
    z1 = complex(z1.re, z1.im) if isinstance(z1, ComplexNumber) else complex(z1)
    z2 = complex(z2.re, z2.im) if isinstance(z2, ComplexNumber) else complex(z2)
    (a1, b1), (a2, b2) = (z1.real, z1.imag), (z2.real, z2.imag)
    first, second = names
    known = [
        (complex(a1 * a2 + b1 * b2, a1 * b2 + b1 * a2),
         f"you used i² = +1: the term b₁b₂i² = ({_num(b1)})({_num(b2)})i² is {_signed(-b1 * b2)}, not "
         f"{_signed(b1 * b2)}.".replace("-", "−")),
        (complex(a1 * a2, b1 * b2), "you multiplied real part by real part and imaginary part by imaginary part. "
                                    "Expand all four products (eq. 8)."),
        (z1 * z2.conjugate(), f"you multiplied by the conjugate of {second}, {_cplx(z2.conjugate())}, instead of {second}."),
        (z1.conjugate() * z2, f"you used the conjugate of {first}, {_cplx(z1.conjugate())}, instead of {first}."),
    ]
    return same_complex(answer, z1 * z2, mistakes=[*mistakes, *known], right=right, hint=hint)


def same_vector(answer, expected, *, atol: float | None = None, what: str = "the vector", mistakes: Iterable = ()):
    """Is the answer the vector ``expected`` (a pure quaternion [0, v] is accepted)? Diagnoses −v and the length."""
    atol = tolerance() if atol is None else atol
    expected = np.asarray(expected, dtype=float)
    v = as_vector_answer(answer, expected.size)
    if close(v, expected, atol):
        return True, f"{what} is {vector_text(expected)}."
    message = _matches(lambda w: close(v, np.asarray(w, dtype=float), atol), mistakes)
    if message:
        return False, message
    if close(v, -expected, atol):
        return False, f"you have {vector_text(v)}, which points the opposite way."
    rounded = rounded_note(vector_text(v), float(np.max(np.abs(v - expected))), atol)
    if rounded:
        return False, rounded
    if abs(np.linalg.norm(v) - np.linalg.norm(expected)) <= atol:
        return False, f"you have {vector_text(v)}: the right length, the wrong direction."
    return False, f"you have {vector_text(v)}; that is not {what}."


# ==================================================================== quaternions
def _qclose(a: Quaternion, b: Quaternion, atol: float) -> bool:
    return close(a.as_array().astype(float), b.as_array().astype(float), atol)


def same_turn(a: Quaternion, b: Quaternion, atol: float) -> bool:
    """True when a = ±b (both unit): they rotate alike."""
    return _qclose(a, b, atol) or _qclose(a, -b, atol)


def _scalar_last(q: Quaternion) -> Quaternion:
    return Quaternion(q.x, q.y, q.z, q.s)


def _turn(q: Quaternion) -> tuple[np.ndarray, float]:
    """Axis and angle θ ∈ [0°, 180°] of the rotation of a unit q (sign chosen so that s ≥ 0)."""
    q = q if float(q.s) >= 0 else -q
    axis, angle = q.to_axis_angle()
    return np.asarray(axis, dtype=float), float(angle)


def _describe(q: Quaternion) -> str:
    axis, angle = _turn(q)
    if angle < 1e-9:
        return "no turn at all (the identity)"
    return f"a turn of {_deg(angle)} about {vector_text(axis)}"


def same_quaternion(answer, expected, *, atol: float | None = None, what: str = "the quaternion", mistakes: Iterable = (),
                    right: str | None = None, hint: str = ""):
    """Is the answer exactly the quaternion ``expected`` (the sign matters)?

    For algebra exercises (products, conjugates, inverses). A real number λ is
    read as the quaternion [λ, 0]. Diagnoses −q, the conjugate q*, and a scalar
    written last (:func:`quaternion_mistake`). ``mistakes``, ``right`` and ``hint``
    work as in :func:`same_number`.
    """
    atol = tolerance() if atol is None else atol
    q = as_quaternion_answer(answer)
    e = expected if isinstance(expected, Quaternion) else Quaternion.from_array(expected)
    if _qclose(q, e, atol):
        return True, right or f"{what} is {quaternion_text(e)}."
    own = _matches(lambda w: _qclose(q, as_quaternion_answer(w), atol), mistakes)
    return _wrong(own, quaternion_mistake(q, e, atol), f"you have {quaternion_text(q)}; that is not {what}.", hint,
                  _scaled_or_rounded(q, e, atol))


def quaternion_mistake(q: Quaternion, e: Quaternion, atol: float | None = None) -> str | None:
    """What a wrong quaternion ``q`` says about the mistake, when ``e`` is right exactly (or None):
    −q, the conjugate q*, or the scalar written last."""
    atol = tolerance() if atol is None else atol
    if _qclose(q, -e, atol):
        return f"you have {quaternion_text(q)}, which is minus the answer: look for a sign error."
    if _qclose(q, e.conjugate(), atol):
        return f"you have {quaternion_text(q)}, the conjugate of the answer: the vector part has the wrong sign."
    if _qclose(q, _scalar_last(e), atol):
        return f"you have {quaternion_text(q)}: the scalar is written last (SciPy's order); quatbook writes [s, x, y, z]."
    return None


def _scaled_or_rounded(q: Quaternion, e: Quaternion, atol: float) -> str | None:
    """The diagnosis of a quaternion whose method looks right: λ times the answer, or the answer rounded."""
    qa, ea = np.asarray(q.as_array(), dtype=float), np.asarray(e.as_array(), dtype=float)
    scale = float(qa @ ea) / float(ea @ ea) if float(ea @ ea) > 0 else 0.0
    if abs(scale) > atol and not close(abs(scale), 1.0, atol) and close(qa, scale * ea, atol):
        return (f"you have {quaternion_text(q)}, which is {_num(scale)} times the answer: the components are in the "
                "right order and the right proportions, but not the right size. Use the numbers as given.")
    return rounded_note(quaternion_text(q), float(np.max(np.abs(qa - ea))), atol)


def same_product(answer, a, b, *, atol: float | None = None, names: tuple[str, str] = ("a", "b"), mistakes: Iterable = (),
                 right: str | None = None, hint: str = ""):
    """Is the answer the Hamilton product a b (eq. 31, eq. 38)?

    Diagnoses b a (the product does not commute), the components multiplied one
    by one, the cross product a × b left out, and +a·b in place of −a·b in the
    scalar part; then what :func:`same_quaternion` diagnoses. ``names`` are the
    factors' names in the exercise, for the messages; ``mistakes``, ``right`` and
    ``hint`` work as in :func:`same_number`.
    """
    atol = tolerance() if atol is None else atol
    a = a if isinstance(a, Quaternion) else Quaternion.from_array(a)
    b = b if isinstance(b, Quaternion) else Quaternion.from_array(b)
    va, vb = np.asarray(a.vector, dtype=float), np.asarray(b.vector, dtype=float)
    sa, sb = float(a.s), float(b.s)
    no_cross = Quaternion.from_scalar_vector(sa * sb - va @ vb, sa * vb + sb * va)
    plus_dot = Quaternion.from_scalar_vector(sa * sb + va @ vb, sa * vb + sb * va + np.cross(va, vb))
    one_by_one = Quaternion.from_array(np.asarray(a.as_array(), dtype=float) * np.asarray(b.as_array(), dtype=float))
    first, second = names
    eq_38 = "[s_a, a][s_b, b] = [s_a s_b − a·b, s_a b + s_b a + a × b] (eq. 38)"
    known = [
        (b * a, f"you multiplied in the wrong order: that is {second} {first}, not {first} {second}. The Hamilton "
                "product does not commute (ij = k but ji = −k): the cross product a × b changes sign, so the two "
                "orders differ by 2 a × b."),
        (one_by_one, f"you multiplied component by component. Use the product {eq_38}."),
        (no_cross, f"you left out the cross product a × b in the vector part: {eq_38}."),
        (plus_dot, "the scalar part has the wrong sign of a·b: since i² = j² = k² = −1, it is s_a s_b − a·b, "
                   "with a minus (eq. 38)."),
    ]
    return same_quaternion(answer, a * b, atol=atol, what="the product", mistakes=[*mistakes, *known], right=right,
                           hint=hint)


def _rotation_from_answer(answer) -> Quaternion:
    if isinstance(answer, (np.ndarray, list, tuple, sympy.MatrixBase)) and np.shape(answer) == (3, 3):
        try:
            # rounded entries are drift to from_matrix: it takes the nearest rotation within the run's tolerance
            return Quaternion.from_matrix(np.asarray(answer, dtype=float), atol=max(tolerance(), 1e-6))
        except ValueError as error:
            raise AnswerError(f"your 3×3 matrix is not a rotation matrix: {error}") from None
    return as_quaternion_answer(answer)


def same_rotation(answer, expected, *, atol: float | None = None, require_unit: bool = True, mistakes: Iterable = ()):
    """Does the answer describe the same rotation as the unit quaternion ``expected``?

    q and −q are both right (the double cover: −q turns the long way round to
    the same place). A 3×3 rotation matrix is accepted too. The feedback
    diagnoses the forgotten half angle ([cos θ, sin θ v̂] turns by 2θ), the
    angle given in degrees to numpy's radian functions, turning the other way
    (q* or q⁻¹), the scalar written last, and a quaternion that is not of unit
    length. ``mistakes`` are compared up to sign as well.

    Parameters
    ----------
    answer : Quaternion, sequence of 4 numbers or 3×3 matrix
    expected : Quaternion or array_like (4,)
        A unit quaternion (eq. 88).
    require_unit : bool
        If True (the default), a non-unit answer is wrong, with a hint to normalise it.
    """
    atol = tolerance() if atol is None else atol
    e = expected if isinstance(expected, Quaternion) else Quaternion.from_array(expected)
    e = e.normalized()
    pair = axis_angle_pair(answer)
    if pair is not None:
        return _pair_verdict(pair, e, atol)
    q = _rotation_from_answer(answer)
    norm = float(q.norm())
    if norm < atol:
        return False, "the zero quaternion is not a rotation; a rotation quaternion has length 1."
    unit = q / norm
    right_way = same_turn(unit, e, atol)
    if right_way and (abs(norm - 1) <= atol or not require_unit):
        if _qclose(unit, e, atol):
            return True, f"q = {quaternion_text(e)} is {_describe(e)}."
        return True, (
            f"you have −q = {quaternion_text(unit)}, and −q rotates exactly like q = {quaternion_text(e)}: {_describe(e)}. "
            "(−q turns by 360° − θ the other way round and ends in the same place: the double cover.)"
        )
    if right_way:
        return False, (
            f"your quaternion points the right way, but its length is |q| = {_num(norm)}; a rotation "
            "quaternion has length 1: divide it by q.norm() (eq. 58)."
        )
    length_note = "" if abs(norm - 1) <= atol else f" (Also, its length is {_num(norm)}, not 1.)"
    message = _matches(lambda w: same_turn(unit, _rotation_from_answer(w).normalized(), atol), mistakes)
    if message:
        return False, message + length_note
    axis, angle = _turn(e)
    got_axis, got_angle = _turn(unit)
    if angle > 1e-9 and same_turn(unit, e.conjugate(), atol):
        also = ("" if not same_turn(unit, e * e, atol) else
                f" (For {_deg(angle)}, forgetting the half angle gives this same quaternion: [cos θ, sin θ v̂] turns "
                f"by {_deg(2 * angle)}, which is {_deg(2 * math.pi - 2 * angle)} the other way.)")
        return False, (
            f"your quaternion turns by the right angle, {_deg(angle)}, but the other way: it is the inverse q* of the "
            "answer. Check the sign of the angle, the direction of the axis (right-hand rule) and, for a product, "
            "the order of its factors." + also + length_note
        )
    if same_turn(unit, e * e, atol) and angle > 1e-9:
        return False, (
            f"your quaternion rotates by {_deg(got_angle)}, the exercise asks for {_deg(angle)}: did you forget "
            "the half angle? A turn by θ is q = [cos θ/2, sin θ/2 v̂] (eq. 88)." + length_note
        )
    if angle > 1e-9 and same_turn(unit * unit, e, atol):
        return False, (
            f"your quaternion rotates by {_deg(got_angle)}, half of the {_deg(angle)} asked for: the angle was "
            "halved twice. q = [cos θ/2, sin θ/2 v̂] already turns by the whole θ." + length_note
        )
    for turn_axis in (axis, -axis):
        for turn in (angle, 2 * math.pi - angle, -angle):
            wrong = Quaternion.from_axis_angle(turn_axis, math.degrees(turn))
            if angle > 1e-9 and same_turn(unit, wrong, atol):
                return False, (
                    f"it looks as if the angle went into cos and sin in degrees ({_num(math.degrees(turn))}); "
                    f"numpy's functions take radians: use np.radians({_num(math.degrees(turn))})." + length_note
                )
    if same_turn(unit, _scalar_last(e).normalized(), atol):
        return False, "the scalar is written last (SciPy's order); quatbook writes [s, x, y, z]." + length_note
    if angle > 1e-9 and got_angle > 1e-9 and abs(abs(float(axis @ got_axis)) - 1) <= 1e-6:
        return False, f"the axis is right, but your quaternion is {_describe(unit)}; the exercise asks for {_describe(e)}." + length_note
    if abs(got_angle - angle) <= 1e-6 and angle > 1e-9:
        return False, f"the angle is right ({_deg(angle)}), but the axis is {vector_text(got_axis)}; the exercise asks for {vector_text(axis)}." + length_note
    return False, f"your quaternion is {_describe(unit)}; the exercise asks for {_describe(e)}." + length_note


def _pair_verdict(pair: tuple[np.ndarray, float], e: Quaternion, atol: float):
    """An (axis, angle) pair given where a rotation quaternion is asked for: what it turns, and how to give q."""
    axis, angle = pair
    ask = f" Give the quaternion itself: {_from_pair(pair)} makes it from the pair."
    if np.linalg.norm(axis) <= atol:
        return False, "you gave an axis of length zero, which has no direction, and an angle." + ask
    q = Quaternion.from_axis_angle(axis, angle)
    if same_turn(q, e, atol):
        return False, f"you gave an axis and an angle: the right rotation, {_describe(e)}." + ask
    return False, f"you gave an axis and an angle, {_describe(q)}; the exercise asks for {_describe(e)}." + ask


def _in_degrees(q: Quaternion) -> Quaternion:
    """The rotation q would be if its angle, in degrees, had gone into cos and sin as radians."""
    axis, angle = _turn(q)
    return Quaternion.from_axis_angle(axis, math.degrees(angle)) if angle > 1e-9 else q


DEGREES_FOR_RADIANS = ("it looks as if an angle went into cos and sin in degrees; numpy's functions (and the "
                       "core's) take radians: use np.radians(…).")


def same_composition(answer, first, second, *, atol: float | None = None, mistakes: Iterable = ()):
    """Is the answer the rotation "``first``, then ``second``", i.e. the product q₂ q₁?

    Since p′ = q₂ (q₁ p q₁⁻¹) q₂⁻¹ = (q₂q₁) p (q₂q₁)⁻¹, the rotation applied
    first stands on the right. Diagnoses q₁ q₂, the wrong order of multiplication.
    """
    atol = tolerance() if atol is None else atol
    first = first if isinstance(first, Quaternion) else Quaternion.from_array(first)
    second = second if isinstance(second, Quaternion) else Quaternion.from_array(second)
    wrong_order = (
        first * second,
        "you multiplied in the wrong order: q₁ q₂ applies q₂ first. To apply q₁ first and then q₂, "
        "write q₂ q₁ (the rotation applied first stands on the right, next to p).",
    )
    degrees = (_in_degrees(second) * _in_degrees(first), DEGREES_FOR_RADIANS)
    return same_rotation(answer, second * first, atol=atol, mistakes=[*mistakes, wrong_order, degrees])


def same_rotated_vector(answer, q, p, *, atol: float | None = None, mistakes: Iterable = ()):
    """Is the answer p′ = q p q⁻¹ (eq. 86), the vector p rotated by q?

    Diagnoses q⁻¹ p q (the other way), the vector part of q p (the sandwich
    without q⁻¹) and a rotation by twice the angle (q built without the half angle).
    """
    atol = tolerance() if atol is None else atol
    q = q if isinstance(q, Quaternion) else Quaternion.from_array(q)
    p = np.asarray(p, dtype=float)
    qp = (q * Quaternion.pure(p)).vector
    known = [
        (q.conjugate().rotate(p), "you rotated the other way: that is q⁻¹ p q. The rotation is p′ = q p q⁻¹ (eq. 86)."),
        (np.asarray(qp, dtype=float), "that is the vector part of q p alone: the rotation needs the whole sandwich q p q⁻¹ (eq. 86)."),
        ((q * q).rotate(p), "your vector turned by twice the angle: did you build q without the half angle? q = [cos θ/2, sin θ/2 v̂] (eq. 88)."),
        (_in_degrees(q.normalized()).rotate(p), DEGREES_FOR_RADIANS),
    ]
    return same_vector(answer, q.rotate(p), atol=atol, what="the rotated vector", mistakes=[*mistakes, *known])


def same_slerp(answer, q1, q2, t, *, atol: float | None = None, mistakes: Iterable = ()):
    """Is the answer the orientation slerp(q₁, q₂, t) (eq. 98), up to sign?

    Diagnoses the long way round (no flip of q₂ when q₁·q₂ < 0), swapped ends
    (or 1 − t), and the plain linear interpolation (lerp), which is not unit length.
    """
    atol = tolerance() if atol is None else atol
    from ..interpolation import lerp, nlerp, slerp

    q1 = q1 if isinstance(q1, Quaternion) else Quaternion.from_array(q1)
    q2 = q2 if isinstance(q2, Quaternion) else Quaternion.from_array(q2)
    q = _rotation_from_answer(answer)
    expected = slerp(q1, q2, t)
    known = [
        (slerp(q1, q2, t, shortest=False), "that is the long way round: q₁·q₂ < 0, so replace q₂ by −q₂ (the same "
                                           "orientation) before interpolating, and slerp takes the short arc."),
        (slerp(q2, q1, t), "you swapped the ends (or used 1 − t): at t = 0 slerp starts at q₁."),
        (nlerp(q1, q2, t), "that is nlerp, the normalised straight line: it follows the same arc as slerp, but not "
                           "at constant speed, so in between it is elsewhere (eq. 98 gives slerp)."),
    ]
    lerped = lerp(q1, q2, t)
    if not _qclose(lerped.normalized(), expected, atol) and _qclose(q, lerped, atol):
        return False, "that is the plain linear interpolation (lerp): it cuts through the sphere, so it is not of unit length."
    return same_rotation(q, expected, atol=atol, require_unit=True, mistakes=[*mistakes, *known])


# ===================================================================== sympy
def _unify_symbols(answer, expected):
    """Rename the answer's symbols onto the expected ones with the same name (so that
    ``sympy.symbols("theta")`` matches ``sympy.symbols("theta", real=True)``)."""
    by_name = {str(s): s for s in expected.free_symbols}
    return answer.subs({s: by_name[str(s)] for s in answer.free_symbols if str(s) in by_name and s != by_name[str(s)]})


def _equal_expressions(a, b) -> bool:
    difference = sympy.sympify(a - b)
    symbols = sorted(difference.free_symbols, key=str)
    if not symbols:
        return abs(complex(sympy.N(difference))) <= 1e-9 or sympy.simplify(difference) == 0
    rng = np.random.default_rng(7)
    try:
        for _ in range(6):
            point = {s: sympy.Float(rng.uniform(0.15, 1.3)) for s in symbols}
            if abs(complex(sympy.N(difference.subs(point)))) > 1e-8:
                return False
        return True
    except (TypeError, ValueError):
        return sympy.simplify(difference) == 0


def same_expression(answer, expected, *, what: str = "the expression", mistakes: Iterable = ()):
    """Is the answer equal to the sympy expression ``expected`` up to simplification?

    Both may be single expressions, or quaternions, matrices or lists of them
    (compared component by component). The answer's symbols are matched to the
    expected ones by name, so assumptions such as ``real=True`` do not matter.
    Equality is decided at random points (and by ``sympy.simplify`` where the
    expression cannot be evaluated). Diagnoses a wrong sign, a factor of 2 or ½,
    and symbols that are missing or extra.
    """
    got = as_expression_answer(answer)
    want = as_expression_answer(expected)
    got_list, want_list = (got if isinstance(got, list) else [got]), (want if isinstance(want, list) else [want])
    if len(got_list) != len(want_list):
        return False, f"{what} has {len(want_list)} component(s); your answer has {len(got_list)}."
    reference = sympy.Add(*[sympy.Symbol("_")] + [w for w in want_list])
    got_list = [_unify_symbols(sympy.sympify(g), reference) for g in got_list]

    def equal(candidates):
        return all(_equal_expressions(g, c) for g, c in zip(got_list, candidates))

    def as_list(value):
        value = as_expression_answer(value)
        return value if isinstance(value, list) else [value]

    if equal(want_list):
        shown = ", ".join(str(w) for w in want_list)
        return True, f"{what} is {shown} (up to simplification)." if len(shown) < 120 else f"that is {what}, up to simplification."
    message = _matches(lambda w: equal(as_list(w)), mistakes)
    if message:
        return False, message
    if any(w != 0 for w in want_list):
        if equal([-w for w in want_list]):
            return False, "your answer is minus the right one: look for a sign error."
        if equal([2 * w for w in want_list]):
            return False, "your answer is twice the right one: a factor of 2 too many (a half angle forgotten?)."
        if equal([w / 2 for w in want_list]):
            return False, "your answer is half the right one: a factor of 2 missing."
    got_symbols = set().union(*(sympy.sympify(g).free_symbols for g in got_list))
    want_symbols = set().union(*(sympy.sympify(w).free_symbols for w in want_list))
    missing = sorted(str(s) for s in want_symbols - got_symbols)
    extra = sorted(str(s) for s in got_symbols - want_symbols)
    if extra:
        return False, f"your answer contains {', '.join(extra)}, which {what} does not depend on."
    if missing:
        return False, f"{what} depends on {', '.join(missing)}, but your answer does not."
    return False, f"your answer is not equal to {what}, even after simplification."


# ================================================================== choices
def _normal(option) -> str:
    return re.sub(r"\s+", " ", str(option).strip().lower().strip("()."))


def same_choice(answer, expected, *, explanations: dict | None = None):
    """Is the answer the option ``expected`` (case and spacing ignored: "B", "b", " b) ")?

    ``explanations`` maps wrong options to the reason they are wrong; True/False
    answers may be given as bools.
    """
    if not isinstance(answer, (str, bool, np.bool_)):
        _reject_odd(answer, "one of the options")
    if isinstance(expected, bool) or isinstance(answer, bool):
        if not isinstance(answer, (bool, np.bool_)) and _normal(answer) in ("true", "false"):
            answer = _normal(answer) == "true"
        if not isinstance(answer, (bool, np.bool_)):
            raise AnswerError("the exercise asks for True or False.")
        if bool(answer) == bool(expected):
            return True, f"{bool(expected)} is right."
        reason = (explanations or {}).get(bool(answer))
        return False, reason or f"{bool(answer)} is not right."
    if isinstance(answer, numbers.Number) and not isinstance(answer, str):
        answer = str(answer)
    if _normal(answer) == _normal(expected):
        return True, f"{expected} is right."
    for option, reason in (explanations or {}).items():
        if _normal(option) == _normal(answer):
            return False, reason
    return False, f"{answer!r} is not the right option."


__all__ = [
    "ATOL", "RIGHT_WITHIN", "ROUNDED_WITHIN", "tolerance", "complex_mistake", "quaternion_mistake", "AnswerError", "Feedback", "check", "checker", "exercise_ids",
    "as_quaternion_answer", "as_number_answer", "as_complex_answer", "as_vector_answer", "as_expression_answer",
    "same_number", "same_angle", "same_complex", "same_complex_product", "same_vector", "same_quaternion", "same_product",
    "same_rotation", "same_composition", "same_rotated_vector", "same_slerp", "same_expression", "same_choice",
]
