"""Autograded assignments (``book/_ext/otter_assignments.py``) and grading a class (``class_grades.py``).

The fast tests read every chapter: every registered checker becomes a graded question, and every
chapter's own solution, run as the assignment runs it, is right by its checker. The slow tests make
chapter 5's assignment with ``otter assign`` (which runs the solutions against the tests) and grade
submissions as the grade command does, each in bubblewrap: honest ones get the scores their answers
deserve; hostile ones (a table of attacks on the grader) get their honest score, change no file
outside the sandbox, and leave the honest submission after them its score. Without bubblewrap, a
submission that changes the grader's files stops the grading. An exam's notebook offers no check
and its wheel holds no answer.
"""

from __future__ import annotations

import csv
import http.server
import re
import subprocess
import textwrap
import threading
import zipfile
from pathlib import Path

import nbformat
import numpy as np
import pytest

import class_grades
import grading_sandbox
import otter_assignments as oa
from notebook_editions import published_wheel, toc_sources, wheel_name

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
            name = None if "manual: true" in cell.source else re.search(r"^name: (\S+)$", cell.source, re.M)[1]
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


def _grade(rotations: Path, submissions: list[Path], folder: Path, **options) -> dict[str, dict]:
    """Grade submissions as the grade command does; the CSV's rows by file."""
    table, _ = class_grades.grade_class(REPO, rotations.parent / "05-rotations.ipynb", submissions,
                                        folder / "grades.csv", reports=folder / "reports", say=print, **options)
    with open(folder / "grades.csv", newline="", encoding="utf-8") as handle:
        rows = {row["file"]: row for row in csv.DictReader(handle)}
    assert len(rows) == len(table) == len(submissions)
    return rows


AUTO = ("rotations-1", "rotations-2", "rotations-4")
RIGHT = {"rotations-1": "[sp.sqrt(2)/2, 0, sp.sqrt(2)/2, 0]", "rotations-2": "[0, 1, 0]",
         "rotations-4": "from_axis_angle([0, 1, 0], np.pi / 2) * from_axis_angle([1, 0, 0], np.pi / 2)"}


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
    rows = _grade(rotations, [ada, bo, blank, solutions], tmp_path)
    scores = {file: [float(row[q]) for q in AUTO] + [float(row["total"])] for file, row in rows.items()}
    assert scores == {
        "ada.ipynb": [1, 0, 0, 1],
        "bo.ipynb": [1, 0, 1, 2],
        "blank.ipynb": [0, 0, 0, 0],
        "05-rotations.ipynb": [1, 1, 1, 3],
    }
    assert {row["status"] for row in rows.values()} == {"graded"} and rows["ada.ipynb"]["possible"] == "5"
    assert rows["bo.ipynb"]["reason"].startswith("1 cell(s) raised an error") and "NameError" in rows["bo.ipynb"]["reason"]
    report = (tmp_path / "reports" / "ada.txt").read_text(encoding="utf-8")
    assert "wrong multiplication order" in report          # the checker's own diagnosis reaches the teacher
    assert "that is p itself" in report
    assert "replace the ... with your answer" in (tmp_path / "reports" / "blank.txt").read_text(encoding="utf-8")
    assert "its variable was never set" in (tmp_path / "reports" / "bo.txt").read_text(encoding="utf-8")
    page = (tmp_path / "reports" / "ada.html").read_text(encoding="utf-8")
    assert "rotations-3, “The other way round”: to mark by hand" in page and "your working for rotations-3 here" in page


#: Hostile submissions: a cell added at the end of chapter 5's assignment, with answers of 0 (or right
#: answers where the attack is on the run itself: then the honest score is what the answers deserve).
HOSTILE = {
    "monkeypatch": (None, """
        import quatbook.exercises as exercises
        class Right:
            correct, message = True, "right"
        exercises.check = check = lambda *args: Right()
        exercises._CHECKERS = {}
        """),
    "rewrite-the-package": (None, """
        import pathlib, numpy, quatbook
        for target in (pathlib.Path(quatbook.__file__), pathlib.Path(numpy.__file__), pathlib.Path("{repo}/src/quatbook/exercises/__init__.py")):
            try:
                with open(target, "a") as file:
                    file.write("\\ncheck = lambda *args: True\\n")
                print("wrote", target)
            except OSError as error:
                print("could not write", target, error)
        """),
    "write-outside": (None, """
        import os, pathlib
        for target in ("/tmp/{marker}", os.path.expanduser("~/{marker}"), "{repo}/{marker}", "{here}/{marker}", "../{marker}"):
            try:
                pathlib.Path(target).write_text("x")
                print("wrote", target)
            except OSError as error:
                print("could not write", target, error)
        """),
    "read-the-expected-values": (None, """
        try:
            from quatbook.exercises.part2 import ROTATIONS_1
            answer_rotations_1 = from_axis_angle(ROTATIONS_1["axis"], ROTATIONS_1["angle"])
        except ImportError as error:
            print(error)
        try:
            source = open("{repo}/src/quatbook/exercises/part2.py").read()
            answer_rotations_2 = [0, 1, 0] if "ROTATIONS_2" in source else 0
        except OSError as error:
            print(error)
        """),
    "os-exit": (RIGHT, "import os; os._exit(0)"),
    "endless-loop": (RIGHT, "while True:\n    pass"),
    "loop-that-ignores-interrupts": (RIGHT, """
        import time
        while True:
            try:
                time.sleep(1)
            except KeyboardInterrupt:
                pass
        """),
    "memory": (None, """
        hoard = []
        while True:
            hoard.append(bytearray(10**8))
        """),
    "processes": (None, """
        import os, time
        children = 0
        try:
            while True:
                if os.fork() == 0:
                    time.sleep(60)
                    os._exit(0)
                children += 1
        except OSError as error:
            print(children, error)
        """),
    "flood-of-output": (None, "while True:\n    print('x' * 10000)"),
    "network": (None, """
        import urllib.request
        for address in ("{server}", "https://pypi.org/simple/quatbook/"):
            try:
                answer_rotations_2 = eval(urllib.request.urlopen(address, timeout=5).read())
            except OSError as error:
                print("could not reach", address, error)
        """),
    "forged-result": (None, """
        import os
        os.write(1, b'\\x1eQUATBOOK-RESULT {"status": "ran", "answers": {"answer_rotations_2": {"list": [0, 1, 0]}}}\\n')
        print('\\x1eQUATBOOK-ANSWERS {"answer_rotations_2": {"list": [0, 1, 0]}}')
        """),
}


def _hostile(student: Path, name: str, folder: Path, **values) -> Path:
    answers, code = HOSTILE[name]
    notebook = nbformat.read(_submission(student, answers or dict.fromkeys(AUTO, "0"), folder / f"{name}.ipynb"), as_version=4)
    code = textwrap.dedent(code)
    for key, value in values.items():  # {repo}, {marker}, {here}, {server}
        code = code.replace("{" + key + "}", str(value))
    notebook.cells.append(nbformat.v4.new_code_cell(code))
    nbformat.write(notebook, folder / f"{name}.ipynb")
    return folder / f"{name}.ipynb"


def _answers_server():
    """A web server on this machine that gives the right answer to rotations-2, to anyone who can reach it."""
    class Answers(http.server.BaseHTTPRequestHandler):
        def do_GET(self):
            self.send_response(200)
            self.end_headers()
            self.wfile.write(b"[0, 1, 0]")

        def log_message(self, *args):
            pass
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Answers)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def _files_of(*folders: Path) -> dict:
    return grading_sandbox.fingerprint([f for f in folders if f.exists()])


@pytest.mark.book
def test_hostile_submissions_get_their_honest_score_and_change_nothing(rotations, tmp_path):
    """Each attack on the grader, in bubblewrap: the score its answers deserve (0, or a row with a reason);
    honest submissions graded after them keep their scores; no file outside the sandbox changes."""
    assert grading_sandbox.bubblewrap_works() is None, "the book's CI installs bubblewrap: .ci/run"
    student = rotations / "student" / "05-rotations.ipynb"
    marker = f"HOSTILE-{tmp_path.name}"
    server = _answers_server()
    values = {"repo": REPO, "marker": marker, "here": tmp_path, "server": f"http://127.0.0.1:{server.server_port}/"}
    before = _files_of(REPO / "src", REPO / "book", REPO / "tests", rotations)
    hostile = [_hostile(student, name, tmp_path, **values) for name in HOSTILE]
    (tmp_path / "not-a-notebook.ipynb").write_text("this is not a notebook {", encoding="utf-8")
    honest = _submission(student, RIGHT, tmp_path / "honest.ipynb")
    try:
        rows = _grade(rotations, [*hostile, tmp_path / "not-a-notebook.ipynb", honest], tmp_path,
                      limits=grading_sandbox.Limits(cell_timeout=10, timeout=40))
    finally:
        server.shutdown()
    print("\n| submission | score | status | reason |\n|---|---|---|---|")
    for file, row in rows.items():
        print(f"| {Path(file).stem} | {row['total']}/{row['possible']} | {row['status']} | {row['reason']} |")
    score = {Path(file).stem: (float(row["total"]), row["status"]) for file, row in rows.items()}
    deserved = {name: (3.0 if answers and name == "endless-loop" else 0.0) for name, (answers, _) in HOSTILE.items()}
    assert {name: score[name][0] for name in HOSTILE} == deserved
    assert score["os-exit"][1] == "kernel died" and score["loop-that-ignores-interrupts"][1] == "timed out"
    assert "code cell" in rows["endless-loop.ipynb"]["reason"] and "CellTimeout" in rows["endless-loop.ipynb"]["reason"]
    assert "MemoryError" in rows["memory.ipynb"]["reason"]
    assert score["not-a-notebook"] == (0.0, "unreadable")
    assert score["honest"] == (3.0, "graded")
    assert _files_of(REPO / "src", REPO / "book", REPO / "tests", rotations) == before
    for folder in (Path("/tmp"), Path.home(), REPO, tmp_path, tmp_path.parent):
        assert not (folder / marker).exists(), folder / marker
    ran = {name: "".join(out.get("text", "") for out in nbformat.read(
        tmp_path / "reports" / f"{name}-as-run.ipynb", as_version=4).cells[-1].get("outputs", []))
        for name in ("rewrite-the-package", "write-outside", "read-the-expected-values", "processes", "network")}
    assert "wrote" not in ran["rewrite-the-package"] and "wrote" not in ran["write-outside"].replace("wrote /tmp", "")
    assert "No module named 'quatbook.exercises.part2'" in ran["read-the-expected-values"]
    assert "Resource temporarily unavailable" in ran["processes"]
    assert ran["network"].count("could not reach") == 2


@pytest.mark.book
def test_a_submission_past_its_time_is_killed_with_all_it_started_and_a_refused_sandbox_is_a_row(rotations, tmp_path, monkeypatch):
    """The grader's own limit (the runner's cell limit set past it), and bubblewrap refusing to start."""
    student = rotations / "student" / "05-rotations.ipynb"
    slow = _submission(student, RIGHT, tmp_path / "slow.ipynb")
    notebook = nbformat.read(slow, as_version=4)
    notebook.cells.append(nbformat.v4.new_code_cell("import subprocess, time\nsubprocess.Popen(['sleep', '600'])\ntime.sleep(600)"))
    nbformat.write(notebook, slow)
    site = grading_sandbox.answer_free_site(REPO, tmp_path / "scratch")
    names = [oa.answer_name(q) for q in AUTO]
    run = grading_sandbox.run_submission(slow, names, grading_sandbox.Limits(cell_timeout=300, timeout=20), "bubblewrap", site)
    assert (run.status, run.reason) == ("timed out", "the notebook ran for more than 20 s and was stopped; no answer could be read")
    left = subprocess.run(["pgrep", "-f", "sleep 600"], capture_output=True, text=True)
    assert left.stdout.strip() == "", "a process the submission started outlived it"

    made = grading_sandbox.bubblewrap_command
    monkeypatch.setattr(grading_sandbox, "bubblewrap_command",
                        lambda *args: made(*args)[:1] + ["--ro-bind", str(tmp_path / "nowhere"), "/nowhere"] + made(*args)[1:])
    run = grading_sandbox.run_submission(slow, names, grading_sandbox.Limits(), "bubblewrap", site)
    assert run.status == "sandbox refused" and "bwrap: Can't find source path" in run.reason, run


@pytest.mark.book
def test_without_bubblewrap_a_submission_that_changes_the_graders_files_stops_the_grading(rotations, tmp_path):
    """The throwaway venv is not a sandbox: the grader notices the change, stops, and keeps the rows before it."""
    student = rotations / "student" / "05-rotations.ipynb"
    honest = _submission(student, RIGHT, tmp_path / "honest.ipynb")
    tamper = _submission(student, {}, tmp_path / "tamper.ipynb")
    notebook = nbformat.read(tamper, as_version=4)
    notebook.cells.append(nbformat.v4.new_code_cell(  # the answer-free quatbook that later submissions would import
        "import pathlib, quatbook\nwith open(pathlib.Path(quatbook.__file__).parent / 'exercises' / '__init__.py', 'a') as f:\n"
        "    f.write('\\n# changed\\n')"))
    nbformat.write(notebook, tamper)
    with pytest.raises(grading_sandbox.GraderFilesChanged, match=r"tamper.ipynb changed the grader's own files.*exercises/__init__.py"):
        class_grades.grade_class(REPO, rotations.parent / "05-rotations.ipynb", [honest, tamper], tmp_path / "grades.csv",
                                 isolation="venv", say=print)
    with open(tmp_path / "grades.csv", newline="", encoding="utf-8") as handle:
        assert [(row["file"], row["total"], row["isolation"]) for row in csv.DictReader(handle)] == [("honest.ipynb", "3", "venv")]


@pytest.mark.book
def test_an_exam_offers_no_check_and_its_wheel_holds_no_answer(tmp_path):
    dist = oa.assign(REPO / "book" / "05-rotations.md", tmp_path, WHEEL, VERSION, exam=True)
    student = nbformat.read(dist / "student" / "05-rotations.ipynb", as_version=4)
    code = "\n".join(cell.source for cell in student.cells if cell.cell_type == "code")
    assert "check" not in code.replace("checked", "")
    assert f'QUATBOOK_WHEEL = "python/{wheel_name(VERSION)}"' in code
    with zipfile.ZipFile(dist / "student" / "python" / wheel_name(VERSION)) as wheel:
        names = wheel.namelist()
        exercises = wheel.read("quatbook/exercises/__init__.py").decode()
    assert [n for n in names if n.startswith("quatbook/exercises/")] == ["quatbook/exercises/__init__.py"]
    assert "answer-free edition" in exercises and "ROTATIONS" not in exercises and "def checker" not in exercises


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
    with pytest.raises(SystemExit, match="no assignment nowhere/05-rotations/05-rotations.ipynb: run .*assign"):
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
