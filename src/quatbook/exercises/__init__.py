"""Checkers for the book's exercises: ``check("rotations-2", answer)`` says right or wrong, and why.

Each chapter's checkers live in a module of this package and register
themselves with :func:`checker`. A checker receives the student's answer and
returns a :class:`Feedback`. It accepts every equivalent answer: q and −q for
a rotation, sympy expressions equal up to simplification, floats up to round-off.
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass
from typing import Callable

_CHECKERS: dict[str, Callable] = {}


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


def checker(exercise_id: str):
    """Register ``function(answer) -> (correct, message)`` as the checker of an exercise."""

    def register(function):
        if exercise_id in _CHECKERS:
            raise ValueError(f"exercise {exercise_id!r} already has a checker.")
        _CHECKERS[exercise_id] = function
        return function

    return register


def _load_all() -> None:
    for module in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{module.name}")


def exercise_ids() -> list[str]:
    """Every exercise that has a checker."""
    _load_all()
    return sorted(_CHECKERS)


def check(exercise_id: str, answer) -> Feedback:
    """Check a student's answer to an exercise and explain the verdict.

    Raises
    ------
    ValueError
        If no exercise has that id (the message lists the ids that exist).
    """
    _load_all()
    if exercise_id not in _CHECKERS:
        raise ValueError(f"there is no exercise {exercise_id!r}; the exercises are: {', '.join(sorted(_CHECKERS))}.")
    if answer is ...:
        return Feedback(exercise_id, False, "replace the ... with your answer, then run the cell again.")
    try:
        correct, message = _CHECKERS[exercise_id](answer)
    except (TypeError, ValueError, AttributeError) as error:
        return Feedback(exercise_id, False, f"the answer could not be checked: {error}")
    return Feedback(exercise_id, bool(correct), message)
