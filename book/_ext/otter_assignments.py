"""Autograded assignments (otter-grader) made from the book's chapters, and a CSV of grades.

This is book tooling, not part of the ``quatbook`` package that students install.
Run at the root of the book (or ``make assignments``)::

    python book/_ext/otter_assignments.py assign            # every chapter with checked exercises
    python book/_ext/otter_assignments.py grade 05-rotations submissions/*.ipynb --csv grades.csv

(with ``--book <folder>`` it runs from anywhere).

``assign`` writes, for each chapter, ``_build/assignments/<chapter>/``:

* ``<chapter>.ipynb``, the source in otter-grader's "Otter Assign" format,
  which a teacher may edit (points, wording) and run ``otter assign`` on again;
* ``dist/student/<chapter>.ipynb``, the notebook to hand out;
* ``dist/autograder/<chapter>.ipynb``, the solutions, and the autograder zip file
  that ``grade`` (or ``otter run``, or Gradescope) uses.

Every exercise that the chapter checks with ``check("id", answer)`` becomes a graded
question worth one point. The student's answer goes into ``answer_<id>``
(``answer_rotations_1``), so that the answers of one notebook do not overwrite each other.
Every other exercise ("show", "prove", "explain why") becomes a question marked by hand, with
a text cell and a code cell for the answer.

The solutions come from the chapter too: each exercise's solution code calls
``check("id", <expression>)``, and that expression (with the solution's other lines)
becomes the solution. ``otter assign`` runs the tests against the solutions, so a
solution that the checker rejects stops the assignment.

With ``--exam`` the student notebook has no ``check(...)`` lines and does not import
``check``, and its folder carries quatbook's answer-free wheel (no checker, no exercise's
data), which its setup cell installs. Without it (the default, for homework), each answer
cell ends with ``check(...)``, as in the book.

``grade`` (``class_grades.py``) runs each submission in a sandbox of its own
(``grading_sandbox.py``: bubblewrap, else a watched throwaway venv), reads its answers as
data, and decides right or wrong with the book's checkers in a second sandbox (``answer_checker.py``): the
student's code never runs where the checkers are. The autograder zip's hidden tests are
otter's own, for Gradescope or ``otter run``: those run in the student's kernel, which the
student's code can change, so they are for practice, not for marks.
"""

from __future__ import annotations

import argparse
import ast
import os
import re
import shutil
import subprocess
import sys
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

import jupytext
import nbformat

sys.path.insert(0, str(Path(__file__).resolve().parent))
import class_grades  # noqa: E402
import grading_sandbox  # noqa: E402
from class_grades import MANUAL_PROMPT, answer_name  # noqa: E402
from notebook_editions import (_OPEN, _clean_metadata, _parse_directive, _title, build_wheel,  # noqa: E402
                               checked_exercises, find_book_root, myst_to_markdown, published_wheel,
                               setup_source, toc_sources, wheel_name)

POINTS_PER_QUESTION = 1
_ANSWERED_CALL = re.compile(r"""^check\(\s*["'](?P<id>[^"']+)["']\s*,\s*answer\s*\)\s*$""", re.MULTILINE)
_INLINE_CHECK = re.compile(r"""`(check\(\s*["'][^"']+["']\s*,.*?\))`""")
_ANSWER = re.compile(r"(?<![\w.])answer(?!\w)")


@dataclass
class Solution:
    """What a chapter's solution to one checked exercise computes: its other lines and its answer."""

    lines: list[str] = field(default_factory=list)
    expression: str = ""


def _check_calls(code: str):
    """The ``check("id", expression)`` statements of a cell: (statement, id, expression source)."""
    source = "\n".join("" if line.lstrip().startswith(("%", "!")) else line for line in code.split("\n"))
    for statement in ast.parse(source).body:
        call = statement.value if isinstance(statement, ast.Expr) else None
        if (isinstance(call, ast.Call) and isinstance(call.func, ast.Name) and call.func.id == "check"
                and len(call.args) == 2 and isinstance(call.args[0], ast.Constant)):
            yield statement, call.args[0].value, ast.get_source_segment(source, call.args[1])


def _solution_of(cells: list[str]) -> dict[str, Solution]:
    """The solutions that one solution block's code cells give (usually one exercise's)."""
    found: dict[str, Solution] = {}
    lines: list[str] = []
    for code in cells:
        calls = {statement.lineno: (exercise, expression) for statement, exercise, expression in _check_calls(code)}
        for number, line in enumerate(code.split("\n"), start=1):
            if number in calls:
                exercise, expression = calls[number]
                found[exercise] = Solution(list(lines), expression)
            elif not line.lstrip().startswith("%"):
                lines.append(line)
    return found


def chapter_solutions(notebook) -> dict[str, Solution]:
    """Every checked exercise's solution in a chapter (read by jupytext), by exercise id.

    A gated solution (``{solution-start}`` … ``{solution-end}``) gives its code cells; a
    ``{solution}`` directive gives the ``check("id", …)`` written as inline code in its text.
    """
    solutions: dict[str, Solution] = {}
    gated: list[str] | None = None
    for cell in notebook.cells:
        if cell.cell_type == "code":
            if gated is not None:
                gated.append(cell.source)
            continue
        lines = cell.source.split("\n")
        i = 0
        while i < len(lines):
            opening = _OPEN.match(lines[i])
            if not opening:
                i += 1
                continue
            name, _, _, body, i = _parse_directive(lines, i)
            if name == "solution-start":
                gated = []
            elif name == "solution-end" and gated is not None:
                solutions.update(_solution_of(gated))
                gated = None
            elif name == "solution":
                inline = [m[1] for m in _INLINE_CHECK.finditer("\n".join(body))]
                solutions.update(_solution_of(["\n".join(inline)]) if inline else {})
    return solutions


def _raw(text: str):
    return nbformat.v4.new_raw_cell(text)


def _code(text: str):
    return nbformat.v4.new_code_cell(text)


def _test(header: dict, function: str):
    config = "\n".join(f"{key}: {value}" for key, value in header.items())
    return _code(f'""" # BEGIN TEST CONFIG\n{config}\n""" # END TEST CONFIG\n{function}')


def question_cells(exercise_id: str, given: list[str], solution: Solution, exam: bool) -> list:
    """One graded question in Otter Assign's format: answer cell, public and hidden tests."""
    name = answer_name(exercise_id)
    rename = lambda text: _ANSWER.sub(name, text)  # noqa: E731 - one line, used four times
    answer_cell = [rename(line) for line in given]
    if solution.lines:
        answer_cell += ["# BEGIN SOLUTION NO PROMPT", *map(rename, solution.lines), "# END SOLUTION"]
    answer_cell.append(f"{name} = {rename(solution.expression)}  # SOLUTION")
    if not exam:
        answer_cell.append(f'check("{exercise_id}", {name})')
    # ``env`` is the notebook's global variables, after it has run from the top (otter passes them in).
    never_set = f"{name} was never set: its cell raised an error, or was not run."
    answered = textwrap.dedent(f"""\
        def test_answered(env):
            assert "{name}" in env, "{never_set}"
            assert env["{name}"] is not ..., "{exercise_id} has no answer yet: replace the ... by your answer."
        """)
    right = textwrap.dedent(f"""\
        def test_right(env):
            from quatbook.exercises import check
            assert "{name}" in env, "{never_set}"
            feedback = check("{exercise_id}", env["{name}"])
            assert feedback.correct, feedback.message
        """)
    config = {"name": exercise_id, "points": POINTS_PER_QUESTION, "check_cell": "false"}
    return [
        _raw("# BEGIN QUESTION\n" + "\n".join(f"{k}: {v}" for k, v in config.items())),
        _raw("# BEGIN SOLUTION"),
        _code("\n".join(answer_cell)),
        _raw("# END SOLUTION"),
        _raw("# BEGIN TESTS"),
        _test({"hidden": "false", "points": 0}, answered),
        _test({"hidden": "true", "points": POINTS_PER_QUESTION}, right),
        _raw("# END TESTS"),
        _raw("# END QUESTION"),
    ]


def manual_question_cells(exercise_id: str, title: str) -> list:
    """One question marked by hand (a "show", "prove" or "explain why" exercise), in Otter Assign's
    format: a prompt, then a text cell and a code cell for the student's answer."""
    config = {"name": exercise_id, "manual": "true", "points": POINTS_PER_QUESTION}
    return [
        _raw("# BEGIN QUESTION\n" + "\n".join(f"{k}: {v}" for k, v in config.items())),
        nbformat.v4.new_markdown_cell(MANUAL_PROMPT.format(title=title or "the exercise", exercise=exercise_id)),
        _raw("# BEGIN SOLUTION"),
        nbformat.v4.new_markdown_cell("See the chapter's solution to this exercise."),
        _code(f"# your working for {exercise_id} here (if any)"),
        _raw("# END SOLUTION"),
        _raw("# END QUESTION"),
    ]


_EXERCISE = re.compile(r"^ {0,3}(?:`{3,}|:{3,})\{exercise(?:-start)?\}\s*(?P<title>.*)$")
_LABEL = re.compile(r"^:label:\s*(?P<id>\S+)\s*$")


def _split_at_exercises(text: str) -> list[str]:
    """A markdown cell's text, cut before each exercise, so that each exercise starts a cell."""
    parts, current = [], []
    for line in text.split("\n"):
        if _EXERCISE.match(line) and any(l.strip() for l in current):
            parts.append("\n".join(current))
            current = []
        current.append(line)
    return parts + ["\n".join(current)]


def _exercise_of(text: str) -> tuple[str, str] | None:
    """(id, title) of the exercise that ``text`` starts with, if it starts with one."""
    lines = [line for line in text.split("\n") if line.strip()]
    opening = _EXERCISE.match(lines[0]) if lines else None
    label = next((_LABEL.match(line) for line in lines[1:6] if _LABEL.match(line)), None)
    return (label["id"], opening["title"].strip()) if opening and label else None


_HEADING = re.compile(r"^(?P<level>#{1,6})\s+(?P<title>.*)$")


def _exercises_section(notebook) -> list:
    """The cells of the chapter's exercise sections: from each heading that starts with
    "Exercises" (``## Exercises``, ``### Exercises for lesson 4A``) to the next heading of
    the same or a higher level."""
    cells, inside, level = [], False, 0
    for cell in notebook.cells:
        if cell.cell_type != "markdown":
            if inside:
                cells.append(cell)
            continue
        kept = []
        for line in cell.source.split("\n"):
            heading = _HEADING.match(line)
            if heading and heading["title"].startswith("Exercises"):
                inside, level = True, len(heading["level"])
            elif heading and len(heading["level"]) <= level:
                inside, level = False, 0
            if inside:
                kept.append(line)
        if kept:
            cells.append(nbformat.v4.new_markdown_cell("\n".join(kept)))
    return cells


def _assignment_config(name: str, wheel: str) -> str:
    return "\n".join([
        "# ASSIGNMENT CONFIG",
        f"name: {name}",
        "init_cell: false",          # students check with the book's check(), not with otter
        "check_all_cell: false",
        "export_cell: false",
        "run_tests: true",           # the solutions must pass their own tests
        "solutions_pdf: false",
        "requirements:",             # for otter grade or Gradescope, which build a grading image
        f"  - {wheel}",
        "tests:",
        "  files: false",
        "  ok_format: false",
        "generate:",
        "  pdf: false",
    ])


_CHECK_IMPORT = re.compile(r"^from quatbook\.exercises import check$\n?", re.MULTILINE)


def _without_check(code: str) -> str:
    """A setup or imports cell without ``from quatbook.exercises import check`` (for an exam)."""
    return _CHECK_IMPORT.sub("", code)


def master_notebook(source: Path | str, wheel: str, version: str, exam: bool = False):
    """The Otter Assign source notebook of one chapter, or None if it has no checked exercise.

    Raises
    ------
    ValueError
        If a checked exercise has no solution that calls ``check("id", …)``.
    """
    source = Path(source)
    notebook = jupytext.read(source)
    solutions = chapter_solutions(notebook)
    section = _exercises_section(notebook)
    if not any(_ANSWERED_CALL.search(c.source) for c in section if c.cell_type == "code"):
        return None
    title = _title(notebook) or source.stem
    imports = next(c.source for c in notebook.cells if c.cell_type == "code" and "book-only" not in c.metadata.get("tags", []))
    setup = setup_source(wheel, version)
    if exam:  # no check in an exam: not imported, and not in the answer-free wheel handed out beside it
        imports = _without_check(imports)
        setup = _without_check(setup_source(f"python/{wheel_name(version)}", version))
    kind = "test: the answer cells do not say whether you are right" if exam else "homework"
    cells = [
        _raw(_assignment_config(source.stem, wheel)),
        nbformat.v4.new_markdown_cell(
            f"# Exercises: {title}\n\nAn autograded {kind}. Replace each `...` in `answer_… = ...` by your "
            "answer and run the cell. Run every cell from the top before you hand the notebook in: "
            "Kernel → Restart Kernel and Run All Cells."),
        _code(setup),
        _code(imports),
    ]
    state = {"in_solution": False}
    checked = set(checked_exercises(source))
    for cell in section:
        if cell.cell_type == "markdown":
            for part in _split_at_exercises(cell.source):
                text = myst_to_markdown(part, "student", state)
                if text.strip():
                    cells.append(nbformat.v4.new_markdown_cell(text))
                exercise = _exercise_of(part)
                if exercise and exercise[0] not in checked:
                    cells += manual_question_cells(*exercise)
            continue
        if state["in_solution"] or "solution" in cell.metadata.get("tags", []):
            continue
        asked = _ANSWERED_CALL.search(cell.source)
        if not asked:
            cells.append(_code(cell.source))
            continue
        exercise_id = asked["id"]
        if exercise_id not in solutions:
            raise ValueError(
                f"{source.name}: exercise {exercise_id!r} has no solution that calls check({exercise_id!r}, …); "
                "the autograder needs one to test its tests.")
        given = [line for line in cell.source.split("\n")
                 if not line.startswith("answer = ...") and not _ANSWERED_CALL.match(line)]
        cells += question_cells(exercise_id, given, solutions[exercise_id], exam)
    master = nbformat.v4.new_notebook(cells=cells)
    _clean_metadata(master)
    return master


def assign(source: Path | str, out_dir: Path | str, wheel: str, version: str, exam: bool = False) -> Path | None:
    """Write one chapter's Otter Assign source and run ``otter assign`` on it; return ``dist/``.

    ``otter assign`` runs the solutions against the tests and stops with an error if one fails.
    """
    master = master_notebook(source, wheel, version, exam)
    if master is None:
        return None
    folder = Path(out_dir) / Path(source).stem
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{Path(source).stem}.ipynb"
    nbformat.write(master, path)
    dist = folder / "dist"
    shutil.rmtree(dist, ignore_errors=True)  # no stale autograder zip of an earlier run
    done = subprocess.run([sys.executable, "-m", "otter", "assign", "--no-pdfs", path.name, "dist"],
                          cwd=folder, capture_output=True, text=True)
    if done.returncode != 0:
        # otter's own message, without the traceback above it
        message = done.stderr.split("RuntimeError: ", 1)[-1] if "RuntimeError: " in done.stderr else done.stderr
        raise RuntimeError(f"otter assign failed for {Path(source).name}: {message}")
    if exam:  # the student folder carries the answer-free wheel, which its setup cell installs
        build_wheel(find_book_root(source), dist / "student" / "python", answer_free=True)
    return dist


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    make = commands.add_parser("assign", help="write the assignments of every chapter with checked exercises")
    make.add_argument("chapters", nargs="*", help="chapter files (default: every chapter in _toc.yml)")
    make.add_argument("--out", default="_build/assignments")
    make.add_argument("--exam", action="store_true", help="leave the check(...) lines out of the student notebook")
    marking = commands.add_parser("grade", help="grade submissions, each in a sandbox of its own, into a CSV of grades")
    marking.add_argument("chapter", help="the chapter's name, e.g. 05-rotations")
    marking.add_argument("submissions", nargs="+")
    marking.add_argument("--out", default="_build/assignments", help="where assign wrote the assignments")
    marking.add_argument("--csv", default="final_grades.csv", help="the grades (rewritten after every submission)")
    marking.add_argument("--reports", help="a folder for each submission's report (.txt) and answers to mark by hand (.html)")
    marking.add_argument("--roster", help="a CSV with a column 'id' (and any others, a name say): one row per student")
    marking.add_argument("--id-pattern", default=class_grades.DEFAULT_ID_PATTERN,
                         help="a regular expression with a group 'id' that finds the student's id in a file's name "
                              "(default: the name up to its first '_')")
    marking.add_argument("--isolation", choices=grading_sandbox.ISOLATIONS, default="auto",
                         help="bubblewrap (a sandbox per submission), venv (no sandbox: a watched throwaway venv), "
                              "or auto: bubblewrap if it works here (default)")
    defaults = grading_sandbox.Limits()
    for name, help_text in (("cell_timeout", "seconds a cell may run"), ("timeout", "seconds a submission may take"),
                            ("memory_mb", "memory of each process, in MB"), ("processes", "processes and threads"),
                            ("output_mb", "output kept from a notebook, in MB")):
        marking.add_argument(f"--{name.replace('_', '-')}", type=int, default=getattr(defaults, name),
                             help=f"{help_text} (default {getattr(defaults, name)})")
    for command in (make, marking):
        command.add_argument("--book", default=".", help="the book's folder, or one inside it (default: this folder)")
    args = parser.parse_args(argv)
    root = find_book_root(args.book)
    if args.command == "assign":
        wheel, version = published_wheel(root)
        wheel = os.environ.get("QUATBOOK_WHEEL") or wheel  # the setup cell's rule (notebook_editions.setup_source)
        chapters = [Path(c) for c in args.chapters] or toc_sources(root)
        for chapter in chapters:
            dist = assign(chapter, root / args.out, wheel, version, args.exam)
            if dist is not None:
                print(f"{chapter.name}: {dist}")
    else:
        master = root / args.out / args.chapter / f"{args.chapter}.ipynb"
        if not master.is_file():
            raise SystemExit(f"no assignment {master.relative_to(root)}: run `python book/_ext/otter_assignments.py assign` "
                             f"(or `make assignments`) first, or pass --out with the folder it wrote.")
        limits = grading_sandbox.Limits(**{name: getattr(args, name) for name in
                                           ("cell_timeout", "timeout", "memory_mb", "processes", "output_mb")})
        try:
            table, failed = class_grades.grade_class(
                root, master, [Path(s) for s in args.submissions], Path(args.csv),
                Path(args.reports) if args.reports else None, Path(args.roster) if args.roster else None,
                args.id_pattern, args.isolation, limits)
        except (ValueError, grading_sandbox.GraderFilesChanged) as error:
            raise SystemExit(f"grading stopped: {error}") from None
        print(f"wrote {args.csv}: {len(table)} rows; {failed} submission(s) could not be graded")
        raise SystemExit(class_grades.exit_status(failed))

if __name__ == "__main__":
    main()
