"""Right or wrong, for one submission's answers: the book's checkers, in a process of their own.

The grader (``class_grades.py``) starts this script for each submission and writes its job on stdin
(JSON): the questions, each with its exercise id and points, and the answers as data
(``answer_data.py``). The script reads each answer without running anything the student wrote,
asks ``quatbook.exercises.check``, and prints one line of JSON per question as soon as it is
marked: ``{"name": ..., "points": ..., "message": ...}``.

It runs in a process of its own, with limits on memory and CPU time, and (with bubblewrap) in a
sandbox without network or a writable folder, so that an answer made to be slow, or too large, or
to find a hole in a checker, costs its own submission its marks and nothing else: the grader kills
it when it runs past its time, and marks the questions it had not reached.
"""

from __future__ import annotations

import json
import resource
import signal
import sys
from contextlib import contextmanager

from submission_runner import give_up_root

#: Seconds the checker may take over one answer (a sympy expression can be made slow to simplify),
#: before the hard limits of the process (CPU time, and the grader's clock) stop it.
CHECK_SECONDS = 20
NOT_ANSWERED = "not answered: its variable was never set (its cell raised an error, or was deleted)."


class _TooSlow(Exception):
    pass


@contextmanager
def _at_most(seconds: int):
    """Stop the block after ``seconds`` of Python work (SIGALRM; C code that never returns to Python is
    stopped by the process's CPU limit instead)."""
    def stop(signum, frame):
        raise _TooSlow
    previous = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def mark(exercise_id: str, points: float, data) -> tuple[float, str]:
    """The points and the message for one answer's data, from the book's own checker."""
    import answer_data
    from quatbook.exercises import check
    if data is None:
        return 0, NOT_ANSWERED
    try:
        answer = answer_data.read_answer(data)
    except answer_data.UnreadableAnswer as error:
        return 0, f"{error}."
    unsafe = [text for text in answer_data.texts_in(answer) if not answer_data.is_safe_text(text)]
    if unsafe:
        return 0, (f"the text {unsafe[0][:60]!r} is not read by the grader: give a number, a list or a sympy "
                   "expression (text answers may hold only names, numbers, + − * / ^, brackets and maths functions).")
    try:
        with _at_most(CHECK_SECONDS):
            feedback = check(exercise_id, answer)
    except _TooSlow:
        return 0, f"the checker gave up after {CHECK_SECONDS} s on this answer (an expression too large to compare)."
    except (Exception, RecursionError, MemoryError) as error:  # noqa: BLE001 - one answer never stops the others
        return 0, f"the checker could not read this answer ({type(error).__name__}: {str(error)[:200]})."
    return (points if feedback.correct else 0), feedback.message


def main() -> None:
    sys.setrecursionlimit(10_000)
    job = json.loads(sys.stdin.read())
    if job.get("give_up_root"):  # in bubblewrap as root (no user namespace): become nobody first
        give_up_root()
    limits = job["limits"]
    resource.setrlimit(resource.RLIMIT_AS, (limits["memory_mb"] << 20,) * 2)
    resource.setrlimit(resource.RLIMIT_CPU, (limits["cpu_seconds"],) * 2)
    for question in job["questions"]:
        points, message = mark(question["name"], question["points"], job["answers"].get(question["answer"]))
        print(json.dumps({"name": question["name"], "points": points, "message": message}), flush=True)


if __name__ == "__main__":
    main()
