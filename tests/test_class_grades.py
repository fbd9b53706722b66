"""A class's grades (``book/_ext/class_grades.py``): a row for every submission and every student of the
roster, written as it goes, marks by hand kept, and an exit status that counts what could not be graded.

These tests replace the sandbox by made-up runs (``grading_sandbox.Run``), so they check the bookkeeping
alone; tests/test_autograding.py runs real submissions, honest and hostile, in bubblewrap.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import nbformat
import pytest

import class_grades
import grading_sandbox
from grading_sandbox import Run

REPO = Path(__file__).resolve().parents[1]
RIGHT = {"answer_rotations_1": {"list": [{"float": "nan"}, 0, 1, 0]},  # wrong: NaN
         "answer_rotations_2": {"list": [{"int": "0"}, {"int": "1"}, {"int": "0"}]},
         "answer_rotations_4": {"list": [0.5, 0.5, 0.5, -0.5]}}


def _master(path: Path) -> Path:
    cells = [nbformat.v4.new_raw_cell(f"# BEGIN QUESTION\nname: {name}\npoints: {points}" + ("\nmanual: true" if manual else ""))
             for name, points, manual in (("rotations-1", 1, False), ("rotations-2", 2, False),
                                          ("rotations-3", 1, True), ("rotations-4", 1, False))]
    nbformat.write(nbformat.v4.new_notebook(cells=cells), path)
    return path


@pytest.fixture
def graded(tmp_path, monkeypatch):
    """grade_class with made-up runs: ``runs`` maps a file's name to the Run it gives."""
    runs: dict[str, Run] = {}
    monkeypatch.setattr(grading_sandbox, "answer_free_site", lambda root, scratch: scratch)
    monkeypatch.setattr(grading_sandbox, "bubblewrap_works", lambda: None)
    monkeypatch.setattr(grading_sandbox, "run_submission", lambda path, *args: runs[Path(path).name])
    monkeypatch.setattr(grading_sandbox, "checker_command", lambda: [sys.executable, str(grading_sandbox.CHECKER)])

    def grade(files, **options):
        paths = []
        for name in files:
            (tmp_path / name).write_text("{}")
            paths.append(tmp_path / name)
        table, failed = class_grades.grade_class(REPO, _master(tmp_path / "master.ipynb"), paths,
                                                 tmp_path / "grades.csv", say=lambda text: None, **options)
        with open(tmp_path / "grades.csv", newline="", encoding="utf-8") as handle:
            return list(csv.DictReader(handle)), failed

    return runs, grade, tmp_path


def test_every_submission_gets_a_row_with_its_status_and_the_exit_status_counts_the_failures(graded):
    runs, grade, _ = graded
    runs.update({
        "s1_rot.ipynb": Run("ran", answers=RIGHT, failing_cells=[]),
        "s2_rot.ipynb": Run("kernel died", "the kernel died in code cell 9"),
        "s3_rot.ipynb": Run("timed out", "the notebook ran for more than 600 s"),
        "s4_rot.ipynb": Run("unreadable", "the file is not a notebook"),
        "s5_rot.ipynb": Run("sandbox refused", "bubblewrap did not start the notebook"),
        "s6_rot.ipynb": Run("ran", answers={}, failing_cells=[{"cell": 4, "error": "NameError: name 'q' is not defined"}]),
    })
    rows, failed = grade(sorted(runs))
    assert [(r["student"], r["status"], r["total"]) for r in rows] == [
        ("s1", "graded", "3"), ("s2", "kernel died", "0"), ("s3", "timed out", "0"), ("s4", "unreadable", "0"),
        ("s5", "sandbox refused", "0"), ("s6", "graded", "0")]
    assert failed == 4 and class_grades.exit_status(failed) == 4 and class_grades.exit_status(500) == 100
    assert rows[0]["rotations-1"] == "0" and rows[0]["rotations-2"] == "2" and rows[0]["possible"] == "5"
    assert rows[1]["reason"] == "the kernel died in code cell 9"
    assert "code cell 4, NameError" in rows[5]["reason"]
    assert list(rows[0]) == ["student", "file", "submitted", "status", "reason", "rotations-1", "rotations-2",
                             "rotations-3 (by hand)", "rotations-4", "total", "possible", "isolation"]


def test_the_roster_names_every_student_and_the_missing_ones_get_a_row(graded):
    runs, grade, folder = graded
    (folder / "roster.csv").write_text("id,name\nada,Ada Lovelace\nbo,Bo Diddley\ncy,Cy Young\n", encoding="utf-8")
    runs.update({"ada_05.ipynb": Run("ran", answers=RIGHT, failing_cells=[]),
                 "zed_05.ipynb": Run("ran", answers={}, failing_cells=[])})
    rows, _ = grade(["ada_05.ipynb", "zed_05.ipynb"], roster=folder / "roster.csv")
    by_student = {r["student"]: r for r in rows}
    assert by_student["ada"]["name"] == "Ada Lovelace" and by_student["ada"]["total"] == "3"
    assert by_student["bo"]["status"] == "missing" and by_student["cy"]["status"] == "missing"
    assert "not in the roster" in by_student["zed"]["reason"]


def test_two_files_with_one_id_are_both_graded_and_both_say_so(graded):
    runs, grade, _ = graded
    runs.update({"ada_first.ipynb": Run("ran", answers=RIGHT, failing_cells=[]),
                 "ada_second.ipynb": Run("ran", answers={}, failing_cells=[])})
    rows, _ = grade(["ada_first.ipynb", "ada_second.ipynb"])
    assert [(r["file"], r["total"], r["reason"]) for r in rows] == [
        ("ada_first.ipynb", "3", "2 submissions have this id"), ("ada_second.ipynb", "0", "2 submissions have this id")]


def test_a_roster_without_an_id_column_or_with_an_id_twice_is_refused(tmp_path):
    (tmp_path / "a.csv").write_text("name\nAda\n", encoding="utf-8")
    with pytest.raises(ValueError, match="a column named 'id'"):
        class_grades.read_roster(tmp_path / "a.csv")
    (tmp_path / "b.csv").write_text("id\nada\nada\n", encoding="utf-8")
    with pytest.raises(ValueError, match="ids twice: ada"):
        class_grades.read_roster(tmp_path / "b.csv")


@pytest.mark.parametrize("name, pattern, expected", [
    ("s1234_05-rotations.ipynb", class_grades.DEFAULT_ID_PATTERN, "s1234"),
    ("ada.ipynb", class_grades.DEFAULT_ID_PATTERN, "ada"),
    ("Ada Lovelace_1234_assignsubmission_file_05-rotations.ipynb", r"_(?P<id>\d+)_assignsubmission", "1234"),
    ("odd.ipynb", r"(?P<id>\d+)", "odd"),  # no match: the file's stem
])
def test_the_student_id_comes_from_the_file_name_by_a_pattern(name, pattern, expected):
    assert class_grades.student_id(Path(name), pattern) == expected


def test_grading_again_keeps_the_marks_given_by_hand_and_counts_them(graded):
    runs, grade, folder = graded
    runs.update({"ada_05.ipynb": Run("ran", answers=RIGHT, failing_cells=[])})
    rows, _ = grade(["ada_05.ipynb"])
    assert rows[0]["rotations-3 (by hand)"] == "" and rows[0]["total"] == "3"
    table = (folder / "grades.csv").read_text(encoding="utf-8")
    (folder / "grades.csv").write_text(table.replace(",graded,,0,2,,1,", ",graded,,0,2,0.5,1,"), encoding="utf-8")
    rows, _ = grade(["ada_05.ipynb"])
    assert rows[0]["rotations-3 (by hand)"] == "0.5" and rows[0]["total"] == "3.5"


def test_an_interrupted_run_keeps_the_rows_it_wrote(graded):
    runs, grade, folder = graded
    runs.update({"a_1.ipynb": Run("ran", answers=RIGHT, failing_cells=[]),
                 "b_1.ipynb": Run("ran", answers=RIGHT, failing_cells=[])})
    with pytest.raises(KeyError):  # the third submission has no run: grading stops there
        grade(["a_1.ipynb", "b_1.ipynb", "c_1.ipynb"])
    with open(folder / "grades.csv", newline="", encoding="utf-8") as handle:
        assert [r["student"] for r in csv.DictReader(handle)] == ["a", "b"]


def test_the_reports_escape_the_students_text_and_show_the_answers_to_mark_by_hand(graded):
    runs, grade, folder = graded
    notebook = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_markdown_cell("<!-- BEGIN QUESTION -->\n\n" + class_grades.MANUAL_PROMPT.format(
            title="The other way round", exercise="rotations-3")),
        nbformat.v4.new_markdown_cell("Associativity: <script>alert(1)</script>"),
        nbformat.v4.new_code_cell("verify(...)", outputs=[nbformat.v4.new_output("stream", text="✔ proved")]),
        nbformat.v4.new_markdown_cell("<!-- END QUESTION -->"),
        nbformat.v4.new_markdown_cell("not part of the answer")])
    runs.update({"ada_05.ipynb": Run("ran", answers=RIGHT, failing_cells=[], notebook=notebook)})
    grade(["ada_05.ipynb"], reports=folder / "reports")
    page = (folder / "reports" / "ada.html").read_text(encoding="utf-8")
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in page and "<script>" not in page
    assert "✔ proved" in page and "not part of the answer" not in page
    assert "rotations-2: 2/2" in (folder / "reports" / "ada.txt").read_text(encoding="utf-8")
    assert nbformat.read(folder / "reports" / "ada-as-run.ipynb", as_version=4).cells[2].source == "verify(...)"


def test_an_isolation_that_cannot_run_here_is_refused_with_what_to_do(graded, monkeypatch):
    _, grade, _ = graded
    monkeypatch.setattr(grading_sandbox, "bubblewrap_works", lambda: "bubblewrap (bwrap) is not installed")
    with pytest.raises(ValueError, match="apt install bubblewrap.*--isolation venv"):
        grade([], isolation="bubblewrap")
    with pytest.raises(ValueError, match="one of auto, bubblewrap, venv"):
        grade([], isolation="docker")


@pytest.mark.parametrize("line", [
    '{"status": "ran", "answers": [1]}', '{"status": "ran", "answers": {"a": 1}, "failing_cells": ["x"]}',
    '[1]', '{"status": "owned"}', '{"answers": ' + "[" * 990 + "]" * 990 + "}", '{"status": "ran", "notebook": 3}',
])
def test_a_malformed_result_from_the_sandbox_is_an_error_row_not_a_crash(tmp_path, line):
    (tmp_path / "result.txt").write_text("noise\n" + grading_sandbox.submission_runner.RESULT_MARK + line + "\n")
    (tmp_path / "errors.txt").write_text("")
    run = grading_sandbox._result(tmp_path / "result.txt", tmp_path / "errors.txt", 0, "bubblewrap")
    assert (run.status, run.reason) == ("error", "the runner's result could not be read")


def test_a_submission_that_is_a_symbolic_link_is_not_followed(tmp_path):
    (tmp_path / "secret.txt").write_text("TOP SECRET: the expected answer is [0, 1, 0]")
    (tmp_path / "s1_05.ipynb").symlink_to(tmp_path / "secret.txt")
    run = grading_sandbox.run_submission(tmp_path / "s1_05.ipynb", [], grading_sandbox.Limits(), "bubblewrap", tmp_path)
    assert run.status == "unreadable" and "symbolic link" in run.reason and "SECRET" not in run.reason


def test_no_cell_of_the_csv_is_a_formula_and_reports_of_look_alike_ids_do_not_overwrite_each_other(graded):
    runs, grade, folder = graded
    names = ['=HYPERLINK("https:example.org","click")_x.ipynb', "x y_1.ipynb", "x?y_1.ipynb"]
    runs.update({name: Run("ran", answers=RIGHT, failing_cells=[]) for name in names})
    rows, _ = grade(names, reports=folder / "reports")
    assert rows[0]["student"] == "'=HYPERLINK(\"https:example.org\",\"click\")"
    assert sorted(p.name for p in (folder / "reports").glob("*.txt"))[-2:] == ["x_y-2.txt", "x_y.txt"]
    table = (folder / "grades.csv").read_text(encoding="utf-8")  # a mark by hand for the first row, then again
    (folder / "grades.csv").write_text(table.replace(",graded,,0,2,,1,", ",graded,,0,2,1,1,", 1), encoding="utf-8")
    rows, _ = grade(names)
    assert rows[0]["rotations-3 (by hand)"] == "1" and rows[0]["total"] == "4"


def test_the_fingerprint_sees_a_changed_cache_file(tmp_path):
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    (cache / "check.cpython-311.pyc").write_bytes(b"old")
    before = grading_sandbox.fingerprint([tmp_path])
    (cache / "check.cpython-311.pyc").write_bytes(b"new")
    assert grading_sandbox.changed_files(before, grading_sandbox.fingerprint([tmp_path])) == [str(cache / "check.cpython-311.pyc")]


def test_a_malformed_notebook_text_that_cannot_be_written_and_escape_codes_still_give_rows(graded):
    """The notebook is the student's data: odd shapes, a lone surrogate, a terminal's escape codes."""
    runs, grade, folder = graded
    odd = {"cells": [{"cell_type": "markdown", "source": "<!-- BEGIN QUESTION -->\n\n" + class_grades.MANUAL_PROMPT.format(
        title="t", exercise="rotations-3")}, {"cell_type": "code", "source": ["x"], "outputs": [{"output_type": "display_data",
        "data": [1]}, "not an output"]}, "not a cell"]}
    runs.update({"odd_1.ipynb": Run("ran", answers={"answer_rotations_2": {"unreadable": "\ud800"}}, failing_cells=[],
                                    notebook=odd),
                 "esc_1.ipynb": Run("ran", answers={}, failing_cells=[{"cell": 1, "error": "\x1b]0;owned\x07\x1b[2K[9/9] x: graded"}])})
    rows, _ = grade(["odd_1.ipynb", "esc_1.ipynb"], reports=folder / "reports")
    assert [r["status"] for r in rows] == ["graded", "graded"]
    assert "\x1b" not in (folder / "grades.csv").read_text(encoding="utf-8") and "?]0;owned?" in rows[1]["reason"]
    assert "could not be sent" in (folder / "reports" / "odd.txt").read_text(encoding="utf-8") or \
        "does not read" in (folder / "reports" / "odd.txt").read_text(encoding="utf-8")


def test_a_pipe_or_a_folder_handed_in_is_unreadable_and_does_not_block(tmp_path):
    import os
    os.mkfifo(tmp_path / "pipe_1.ipynb")
    (tmp_path / "folder_1.ipynb").mkdir()
    for name in ("pipe_1.ipynb", "folder_1.ipynb"):
        run = grading_sandbox.run_submission(tmp_path / name, [], grading_sandbox.Limits(), "bubblewrap", tmp_path)
        assert run.status == "unreadable" and "not a file" in run.reason
