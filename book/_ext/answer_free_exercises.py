"""quatbook's exercises, in the answer-free edition: no checker and no exercise's data.

The answer-free wheel (``otter_assignments.py assign --exam``, and the grader's sandbox) has this
module in place of the ``quatbook.exercises`` package, so that nothing a student's notebook can
import holds an expected answer. ``check`` only says that it cannot check.
"""

NOT_HERE = ("this is quatbook's answer-free edition (for an exam, or for grading): it holds no exercise's "
            "answer, so it cannot say whether {exercise!r} is right. Your answers are graded after you hand "
            "the notebook in.")


class NotChecked:
    """What :func:`check` gives in this edition: neither right nor wrong."""

    correct = None

    def __init__(self, exercise):
        self.exercise = exercise
        self.message = NOT_HERE.format(exercise=exercise)

    def __bool__(self) -> bool:
        return False

    def __repr__(self) -> str:
        return f"not checked ({self.exercise}): {self.message}"


def check(exercise_id, answer) -> NotChecked:
    """Say that this edition cannot check an answer (the full edition's ``check`` can)."""
    return NotChecked(exercise_id)
