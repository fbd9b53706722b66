"""Autograded assignments (``book/_ext/otter_assignments.py``): otter-grader notebooks made from
the chapters, and grading without Docker into a CSV of grades.

The fast tests read every chapter: every registered checker becomes a graded question, and every
chapter's own solution, run as the assignment runs it, is right by its checker. The slow test makes
chapter 5's assignment with ``otter assign`` (which runs the solutions against the tests), grades
four submissions with ``otter.api.grade_submission`` and compares the CSV with the scores the
answers deserve.
"""

from __future__ import annotations

import csv
import re
from pathlib import Path

import nbformat
import numpy as np
import pytest

import otter_assignments as oa
from notebook_editions import published_wheel, toc_sources

from quatbook.exercises import check, exercise_ids

#: Under pytest-xdist the module's tests run in one worker: otter assign runs once per module (masters, rotations).
pytestmark = pytest.mark.xdist_group("autograding")

REPO = Path(__file__).resolve().parents[1]

WHEEL, VERSION = published_wheel(REPO)


def _questions(master) -> dict[str, str]:
    """Question name → its answer cell, in an Otter Assign source notebook."""
    found, name = {}, None
    for cell in master.cells:
        if cell.cell_type == "raw" and cell.source.startswith("# BEGIN QUESTION"):
            name = re.search(r"^name: (\S+)$", cell.source, re.M)[1]
        elif cell.cell_type == "code" and name and name not in found:
            found[name] = cell.source
    return found


@pytest.fixture(scope="module")
def masters():
    return {source.stem: oa.master_notebook(source, WHEEL, VERSION) for source in toc_sources(REPO)}


def test_every_checked_exercise_is_a_graded_question_exactly_once(masters):
    names = [name for master in masters.values() if master for name in _questions(master)]
    assert sorted(names) == exercise_ids()
    assert masters["teachers-guide"] is None and masters["04-quaternion-algebra"] is not None


def _without_magics(code: str) -> str:
    return "\n".join(line for line in code.split("\n") if not line.lstrip().startswith(("%", "!")))


@pytest.fixture(scope="module")
def solutions(masters) -> dict:
    """Every checked exercise's answer, as the assignment's answer cells with their solutions compute it:
    in order, after the chapter's imports (no kernel)."""
    answers = {}
    for master in masters.values():
        if master is None:
            continue
        namespace: dict = {}
        exec(_without_magics(master.cells[3].source), namespace)  # the chapter's imports
        for exercise, cell in _questions(master).items():
            code = re.sub(r"^# (BEGIN|END) SOLUTION.*$", "", cell, flags=re.M).replace("# SOLUTION", "")
            exec(_without_magics(code), namespace)
            answers[exercise] = namespace[oa.answer_name(exercise)]
    return answers


def test_each_chapters_own_solution_is_right_when_run_as_the_assignment_runs_it(solutions):
    for exercise, answer in solutions.items():
        feedback = check(exercise, answer)
        assert feedback.correct, f"{exercise}: {feedback.message}"


def test_the_answer_cell_hides_the_solution_behind_otters_markers_and_keeps_the_given_data(masters):
    cells = _questions(masters["06-slerp"])
    assert cells["slerp-2"].split("\n")[:2] == [
        "q1 = from_axis_angle([1, 0, 0], np.radians(10))", "q2 = -from_axis_angle([0, 1, 0], np.radians(70))"]
    assert "answer_slerp_2 = slerp(q1, q2, 0.5)  # SOLUTION" in cells["slerp-2"]
    assert cells["slerp-1"].count("# BEGIN SOLUTION NO PROMPT") == 1  # the solution's other lines
    assert 'check("slerp-1", answer_slerp_1)' in cells["slerp-1"]
    exam = _questions(oa.master_notebook(REPO / "book" / "06-slerp.md", WHEEL, VERSION, exam=True))
    assert not any("check(" in cell for cell in exam.values())


def test_a_checked_exercise_without_a_solution_stops_the_assignment(tmp_path):
    chapter = (REPO / "book" / "05-rotations.md").read_text(encoding="utf-8")
    unsolved = chapter.replace('check("rotations-4", qy * qx)', 'print("see above")')
    (tmp_path / "05-rotations.md").write_text(unsolved, encoding="utf-8")
    with pytest.raises(ValueError, match="rotations-4"):
        oa.master_notebook(tmp_path / "05-rotations.md", WHEEL, VERSION)


# ------------------------------------------------------------ otter assign and grading, chapter 5
@pytest.fixture(scope="module")
def rotations(tmp_path_factory):
    out = tmp_path_factory.mktemp("assignments")
    return oa.assign(REPO / "book" / "05-rotations.md", out, WHEEL, VERSION)


def _submission(student: Path, answers: dict[str, str], path: Path) -> Path:
    notebook = nbformat.read(student, as_version=4)
    for cell in notebook.cells:
        for exercise, answer in answers.items():
            cell.source = cell.source.replace(f"{oa.answer_name(exercise)} = ...", f"{oa.answer_name(exercise)} = {answer}")
    nbformat.write(notebook, path)
    return path


@pytest.mark.book
def test_the_student_notebook_has_no_solution_and_no_hidden_test(rotations):
    text = (rotations / "student" / "05-rotations.ipynb").read_text(encoding="utf-8")
    for solution in ("qy * qx", "q.rotate([1, 0, 0])", "sp.sqrt(2)/2", "feedback.correct"):
        assert solution not in text
    for exercise in ("rotations-1", "rotations-2", "rotations-4"):
        assert f"{oa.answer_name(exercise)} = ...\\n" in text and f'check(\\"{exercise}\\"' in text


@pytest.mark.book
def test_grading_gives_each_submission_the_score_its_answers_deserve(rotations, tmp_path):
    student = rotations / "student" / "05-rotations.ipynb"
    ada = _submission(student, {
        "rotations-1": "-from_axis_angle([0, 1, 0], np.pi / 2)",                                   # −q: right
        "rotations-2": "[1, 0, 0]",                                                                # not turned
        "rotations-4": "from_axis_angle([1, 0, 0], np.pi / 2) * from_axis_angle([0, 1, 0], np.pi / 2)",  # q_x q_y
    }, tmp_path / "ada.ipynb")
    bo = _submission(student, {
        "rotations-1": "[0.707, 0, 0.707, 0]",                                                     # rounded: right
        "rotations-2": "undefined_name",                                                           # a NameError
        "rotations-4": "[0.5, 0.5, 0.5, -0.5]",                                                     # right
    }, tmp_path / "bo.ipynb")
    blank = _submission(student, {}, tmp_path / "blank.ipynb")
    solutions = rotations / "autograder" / "05-rotations.ipynb"
    table = tmp_path / "final_grades.csv"
    oa.grade(oa.autograder_zip(rotations), [ada, bo, blank, solutions], table, reports=tmp_path / "reports")
    rows = {row["file"]: row for row in csv.DictReader(table.open(encoding="utf-8"))}
    scores = {file: [float(row[q]) for q in ("rotations-1", "rotations-2", "rotations-4")] + [float(row["total_points_earned"])]
              for file, row in rows.items()}
    assert scores == {
        "points-per-question": [1, 1, 1, 3],
        "ada.ipynb": [1, 0, 0, 1],
        "bo.ipynb": [1, 0, 1, 2],
        "blank.ipynb": [0, 0, 0, 0],
        "05-rotations.ipynb": [1, 1, 1, 3],
    }
    report = (tmp_path / "reports" / "ada.txt").read_text(encoding="utf-8")
    assert "wrong multiplication order" in report          # the checker's own diagnosis reaches the teacher
    assert "no answer yet" in (tmp_path / "reports" / "blank.txt").read_text(encoding="utf-8")
    assert "answer_rotations_2 was never set: its cell raised an error" in (tmp_path / "reports" / "bo.txt").read_text(encoding="utf-8")
    assert "that is p itself" in report


@pytest.mark.book
def test_a_solution_its_checker_rejects_stops_otter_assign(tmp_path):
    chapter = (REPO / "book" / "05-rotations.md").read_text(encoding="utf-8")
    (tmp_path / "05-rotations.md").write_text(chapter.replace("qy * qx)", "qx * qy)"), encoding="utf-8")
    with pytest.raises(RuntimeError, match="(?s)rotations-4.*wrong multiplication order"):
        oa.assign(tmp_path / "05-rotations.md", tmp_path / "out", WHEEL, VERSION)


def test_the_commands_take_the_books_folder_from_anywhere(tmp_path, monkeypatch):
    """``--book`` (the option find_book_root's message names): the book is found from another folder."""
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError, match="no _toc.yml"):
        oa.main(["grade", "05-rotations", "a.ipynb"])  # not inside the book, and no --book
    with pytest.raises(FileNotFoundError, match="no autograder zip in .*nowhere"):
        oa.main(["grade", "05-rotations", "a.ipynb", "--book", str(REPO), "--out", "nowhere"])


def test_every_quaternion_checker_names_the_conjugate_and_every_rotation_checker_degrees(solutions):
    """Through every checker whose right answer is a quaternion: its conjugate (for a rotation, the same
    angle the other way) is named as such; and where the answer is a rotation (−q is right too), the
    angle given in degrees to radian functions is named."""
    from quatbook import Quaternion
    from quatbook.exercises import AnswerError, as_quaternion_answer, same_turn

    problems, rotation_exercises = [], []
    for exercise, right in solutions.items():
        try:
            q = as_quaternion_answer(right)
        except (AnswerError, TypeError, ValueError):
            continue  # a number, a vector, a matrix, an expression
        conjugate = q.conjugate()
        is_rotation = abs(float(q.norm()) - 1) < 1e-9 and check(exercise, -q).correct
        pure = abs(float(q.s)) < 1e-9  # then q* = −q, and "minus the answer" is the right name for it
        if not pure and (not same_turn(conjugate, q, 1e-9) if is_rotation else not np.allclose(conjugate.as_array(), q.as_array())):
            message = check(exercise, conjugate).message
            if not any(words in message for words in ("other way", "inverse", "conjugate")):
                problems.append(f"{exercise}, its conjugate: {message}")
        if is_rotation:
            rotation_exercises.append(exercise)
            axis, angle = q.to_axis_angle() if float(q.s) >= 0 else (-q).to_axis_angle()
            in_degrees = Quaternion.from_axis_angle(axis, np.degrees(angle))
            if not same_turn(in_degrees, q, 1e-6):
                message = check(exercise, in_degrees).message
                if "degrees" not in message:
                    problems.append(f"{exercise}, its angle in degrees: {message}")
    assert len(rotation_exercises) >= 5, rotation_exercises
    assert problems == [], "\n".join(problems)
