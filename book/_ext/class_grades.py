"""Grade a class's submissions of one assignment into a CSV: one row per student, always.

For each submission, in turn:

1. the notebook runs in a sandbox of its own (``grading_sandbox.py``: bubblewrap, or a watched
   throwaway venv where bubblewrap is missing), and its answers come back as data;
2. a process of its own, which never runs a line of a submission's code, reads that data
   (``answer_data.py``) and asks the book's checkers, ``quatbook.exercises.check``, whether
   each answer is right (``answer_checker.py``: in bubblewrap too, with limits on memory and time);
3. its row is written to the CSV at once (the file is rewritten after every submission), so
   that an interrupted run keeps what it graded.

A row has the student's id, the file, the time it was handed in (the file's modification time),
a status (``graded``, or why not: ``kernel died``, ``timed out``, ``unreadable``, ``sandbox
refused``, ``error``, ``missing`` for a student of the roster without a file), a reason, one
column per question, ``total`` and ``possible``. The questions marked by hand ("show", "prove",
"explain why") have an empty column each, ``<id> (by hand)``, for the teacher to fill in; grading
again keeps what was filled in, and counts it in ``total``. With a reports folder, each
submission also gets ``<id>.txt`` (every question: points and the checker's message) and
``<id>.html``, the answers to mark by hand, to read in a browser, and ``<id>-as-run.ipynb``, the
notebook with the outputs it gave.
"""

from __future__ import annotations

import csv
import datetime
import html
import os
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import nbformat

import grading_sandbox as sandbox

#: A student's id, from the file's name, when there is no roster to say otherwise: everything before
#: the first "_" (``s1234_05-rotations.ipynb`` → ``s1234``), or the whole name without ``.ipynb``.
DEFAULT_ID_PATTERN = r"^(?P<id>[^_]+?)(?:_.*)?\.ipynb$"
#: The prompt of a question marked by hand, in the assignment; the export finds each one's answer by it.
MANUAL_PROMPT = ("**Your answer to “{title}” ({exercise})**, marked by hand: your reasoning in the text cell below, "
                 "any code in the code cell.")
MANUAL_PROMPT_ID = re.compile(r"\*\*Your answer to “(?P<title>.*)” \((?P<id>[A-Za-z0-9_.-]+)\)\*\*, marked by hand")
GRADED = ("graded", "missing")


@dataclass
class Question:
    """One question of an assignment: its exercise id, its points, and whether it is marked by hand."""

    name: str
    points: float = 1
    manual: bool = False

    @property
    def column(self) -> str:
        return f"{self.name} (by hand)" if self.manual else self.name


def questions_of(master: Path | str) -> list[Question]:
    """The questions of an Otter Assign source notebook (the teacher may have edited their points)."""
    found = []
    for cell in nbformat.read(master, as_version=4).cells:
        if cell.cell_type == "raw" and cell.source.startswith("# BEGIN QUESTION"):
            config = dict(re.findall(r"^(\w+):\s*(.+?)\s*$", cell.source, re.MULTILINE))
            found.append(Question(config["name"], float(config.get("points", 1)), config.get("manual") == "true"))
    return found


@dataclass
class Row:
    student: str
    file: str = ""
    submitted: str = ""
    status: str = "graded"
    reason: str = ""
    points: dict = field(default_factory=dict)
    messages: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)


# --------------------------------------------------------------------------------- the students
def read_roster(path: Path | str) -> list[dict]:
    """The roster: a CSV with a column ``id`` (any other columns, a name say, are copied to the grades).

    Raises
    ------
    ValueError
        If the file has no ``id`` column, or an id twice.
    """
    with open(path, newline="", encoding="utf-8-sig") as handle:
        rows = list(csv.DictReader(handle))
    if not rows or "id" not in rows[0]:
        raise ValueError(f"the roster {path} needs a header row with a column named 'id' (the student's id).")
    ids = [row["id"].strip() for row in rows]
    twice = sorted({i for i in ids if ids.count(i) > 1})
    if twice:
        raise ValueError(f"the roster {path} has these ids twice: {', '.join(twice)}.")
    return [{**row, "id": row["id"].strip()} for row in rows]


def student_id(path: Path, pattern: str) -> str:
    """The student's id in a submission's file name, by ``pattern`` (a regular expression with a group ``id``)."""
    found = re.search(pattern, Path(path).name)
    return found["id"] if found and found.groupdict().get("id") else Path(path).stem


def handed_in(path: Path) -> str:
    """When the file was last changed (UTC, to the second), or "" if it cannot be read."""
    try:
        return datetime.datetime.fromtimestamp(path.stat().st_mtime, datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    except OSError:
        return ""


# --------------------------------------------------------------------------------- right or wrong
def grade_run(run: sandbox.Run, questions: list[Question], isolation: str) -> tuple[dict, dict]:
    """Points and messages for every automatically graded question of one run, from the book's
    checkers in a process of their own (``answer_checker.py``)."""
    auto = [q for q in questions if not q.manual]
    job = [{"name": q.name, "points": q.points, "answer": answer_name(q.name)} for q in auto]
    verdicts = sandbox.check_answers(job, run.answers or {}, isolation)
    points = {q.name: verdicts.get(q.name, (0, ""))[0] for q in auto}
    messages = {q.name: clean(verdicts.get(q.name, (0, GAVE_UP))[1]) for q in auto}
    return points, messages


GAVE_UP = ("the checker was stopped before it marked this answer (this answer, or one before it, took all its "
           "time or memory).")


def answer_name(exercise_id: str) -> str:
    """The variable that holds a question's answer: ``answer_rotations_1`` for ``rotations-1``."""
    return "answer_" + re.sub(r"\W", "_", exercise_id)


# ------------------------------------------------------------------------------------- the CSV
def columns(questions: list[Question], roster_columns: list[str]) -> list[str]:
    return (["student", *roster_columns, "file", "submitted", "status", "reason"]
            + [q.column for q in questions] + ["total", "possible", "isolation"])


def marks_by_hand(csv_path: Path, questions: list[Question]) -> dict:
    """What the teacher has filled in by hand in an earlier CSV: (student, file) → column → mark."""
    if not csv_path.is_file():
        return {}
    manual = [q.column for q in questions if q.manual]
    with open(csv_path, newline="", encoding="utf-8") as handle:
        return {(_plain(row.get("student", "")), _plain(row.get("file", ""))):
                {c: _plain(row[c]) for c in manual if (row.get(c) or "").strip()} for row in csv.DictReader(handle)}


def _plain(text: str) -> str:
    """A cell as it was before :func:`_inert`."""
    return text[1:] if text.startswith("'") and text[1:2] in FORMULA_STARTS else text


def _number(text: str) -> float | None:
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def csv_row(row: Row, questions: list[Question], kept: dict, isolation: str) -> dict:
    by_hand = kept.get((row.student, row.file), {})
    values = {"student": row.student, **row.extra, "file": row.file, "submitted": row.submitted,
              "status": row.status, "reason": row.reason, "isolation": isolation}
    total = 0.0
    for question in questions:
        if question.manual:
            values[question.column] = by_hand.get(question.column, "")
            total += _number(values[question.column]) or 0
        else:
            values[question.column] = _points(row.points.get(question.name, 0))
            total += row.points.get(question.name, 0)
    values["total"], values["possible"] = _points(total), _points(sum(q.points for q in questions))
    return values


def _points(value: float) -> str:
    return f"{value:g}"


#: The first characters that make a spreadsheet read a cell as a formula.
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def _inert(value: str) -> str:
    """A cell a spreadsheet shows as text: one that starts with = + - @ (a formula) gets a ' before it."""
    text = str(value)
    if text[:1] in FORMULA_STARTS and _number(text) is None:
        return "'" + text
    return text


def write_csv(path: Path, rows: list[dict], header: list[str]) -> None:
    """Write the whole table to ``path`` at once (a temporary file renamed over it); no cell is a formula."""
    rows = [{key: _inert(value) for key, value in row.items()} for row in rows]
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", newline="", encoding="utf-8", dir=path.parent, delete=False,
                                     suffix=".csv.part") as handle:
        writer = csv.DictWriter(handle, fieldnames=header, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(handle.name, path)


# --------------------------------------------------------------------------------- reports
def _safe_name(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.@-]", "_", text)[:80] or "submission"


def text_report(row: Row, questions: list[Question]) -> str:
    lines = [f"{row.student}  ({row.file}, handed in {row.submitted or 'at an unknown time'})",
             f"status: {row.status}" + (f": {row.reason}" if row.reason else ""), ""]
    for question in questions:
        if question.manual:
            lines.append(f"{question.name}: marked by hand ({_points(question.points)} point(s)); see the .html report")
        else:
            lines.append(f"{question.name}: {_points(row.points.get(question.name, 0))}/{_points(question.points)}  "
                         f"{row.messages.get(question.name, '')}")
    return "\n".join(lines) + "\n"


def _source(cell: dict) -> str:
    """A cell's source as one text (nbformat allows a list of lines; it is the student's data)."""
    source = cell.get("source", "")
    return "".join(map(str, source)) if isinstance(source, list) else str(source)


def manual_answers(notebook: dict | None) -> dict[str, list]:
    """Each question marked by hand → the student's cells for it (between otter's question markers),
    after its title (a str)."""
    found, current = {}, None
    cells = (notebook or {}).get("cells", []) if isinstance(notebook, dict) else []
    for cell in (c for c in cells if isinstance(c, dict)) if isinstance(cells, list) else []:
        source = _source(cell)
        prompt = MANUAL_PROMPT_ID.search(source)
        if cell.get("cell_type") == "markdown" and source.startswith("<!-- BEGIN QUESTION -->") and prompt:
            current = found.setdefault(prompt["id"], [prompt["title"]])
            continue
        if source.startswith("<!-- END QUESTION -->"):
            current = None
        elif current is not None:
            current.append(cell)
    return found


def _output_text(out) -> str:
    """The text of one output of the student's notebook (whatever its shape: it is the student's data)."""
    if not isinstance(out, dict):
        return ""
    data = out.get("data") if isinstance(out.get("data"), dict) else {}
    text = out.get("text") or data.get("text/plain") or (
        f"{out.get('ename')}: {out.get('evalue')}" if out.get("output_type") == "error" else "")
    return "".join(map(str, text)) if isinstance(text, list) else str(text)


def clean(text) -> str:
    """Text from a submission, safe to print, to write as UTF-8 and to open in a spreadsheet's cell:
    control characters (a terminal's escape sequences) and lone surrogates become "?"."""
    text = str(text).encode("utf-8", "replace").decode("utf-8")
    return "".join(c if c in "\n\t" or (c.isprintable() or c == " ") else "?" for c in text)


def html_report(row: Row, questions: list[Question], notebook: dict | None) -> str:
    """A page with the automatic marks and, for each question marked by hand, the student's answer
    (its text as plain text and its code with its text output: nothing of the student's runs in it)."""
    answers = manual_answers(notebook)
    escape = html.escape
    parts = [f"<!DOCTYPE html><html lang='en'><meta charset='utf-8'><title>{escape(row.student)}</title>",
             "<style>body{font:16px/1.5 system-ui,sans-serif;max-width:50rem;margin:2rem auto;padding:0 1rem}"
             "pre{background:#f4f4f4;padding:.5rem;overflow:auto;white-space:pre-wrap}td,th{padding:.2rem .6rem;"
             "text-align:left;vertical-align:top}@media(prefers-color-scheme:dark){body{background:#111;color:#eee}"
             "pre{background:#222}}</style>",
             f"<h1>{escape(row.student)}</h1><p>{escape(row.file)}, handed in {escape(row.submitted or 'at an unknown time')}. "
             f"Status: {escape(row.status)}{(': ' + escape(row.reason)) if row.reason else ''}.</p>",
             "<h2>Marked automatically</h2><table><tr><th>question</th><th>points</th><th>the checker said</th></tr>"]
    for question in questions:
        if not question.manual:
            parts.append(f"<tr><td>{escape(question.name)}</td><td>{_points(row.points.get(question.name, 0))}/"
                         f"{_points(question.points)}</td><td>{escape(row.messages.get(question.name, ''))}</td></tr>")
    parts.append("</table>")
    for question in (q for q in questions if q.manual):
        title, *cells = answers.get(question.name) or [""]
        parts.append(f"<h2>{escape(question.name)}{(', “' + escape(title) + '”') if title else ''}: to mark by hand "
                     f"({_points(question.points)} point{'s' if question.points != 1 else ''})</h2>")
        if not cells:
            parts.append("<p><em>No answer cells for this question were found in the notebook.</em></p>")
        for cell in (c for c in cells if isinstance(c, dict)):
            source = _source(cell)
            label = "text" if cell.get("cell_type") == "markdown" else "code"
            parts.append(f"<p><strong>{label}</strong></p><pre>{escape(clean(source))}</pre>")
            for out in cell.get("outputs", []) if label == "code" else []:
                text = _output_text(out)
                if text:
                    parts.append(f"<pre>{escape(clean(text[:20000]))}</pre>")
    return "\n".join(parts) + "\n</html>\n"


# --------------------------------------------------------------------------------- the class
def grade_class(root: Path, master: Path, submissions: list[Path], csv_path: Path, reports: Path | None = None,
                roster: Path | None = None, id_pattern: str = DEFAULT_ID_PATTERN, isolation: str = "auto",
                limits: sandbox.Limits | None = None, say=print) -> tuple[list[dict], int]:
    """Grade ``submissions`` of the assignment ``master``; write ``csv_path`` after each one.

    Returns the table's rows and how many submissions could not be graded.

    Raises
    ------
    sandbox.GraderFilesChanged
        Without bubblewrap, if a submission changed the grader's own files (the CSV so far is kept).
    ValueError
        If ``isolation`` is ``bubblewrap`` and bubblewrap cannot run here, or the roster is malformed.
    """
    limits = limits or sandbox.Limits()
    questions = questions_of(master)
    names = [answer_name(q.name) for q in questions if not q.manual]
    students = read_roster(roster) if roster else []
    roster_columns = [c for c in (students[0] if students else {}) if c != "id"]
    header = columns(questions, roster_columns)
    kept = marks_by_hand(csv_path, questions)
    isolation = _choose(isolation, say)
    table: list[dict] = []
    failed = 0
    with tempfile.TemporaryDirectory(prefix="grading-") as scratch:
        scratch = Path(scratch)
        site_dir = sandbox.answer_free_site(root, scratch)
        python = sandbox.throwaway_venv(scratch, site_dir) if isolation == "venv" else None
        watched = _watched(root, master, submissions, roster, site_dir, python) + [Path(csv_path)] + \
            ([Path(reports)] if reports is not None else [])
        by_id = {s["id"]: s for s in students}
        used: set = set()
        for number, path in enumerate(submissions, start=1):
            path = Path(path)
            row = Row(clean(student_id(path, id_pattern)), clean(path.name), handed_in(path))
            if students:
                row.extra = {c: by_id.get(row.student, {}).get(c, "") for c in roster_columns}
            before = sandbox.fingerprint(watched) if isolation == "venv" else None
            run = sandbox.run_submission(path, names, limits, isolation, site_dir, python)
            if before is not None:
                changed = sandbox.changed_files(before, sandbox.fingerprint(watched))
                if changed:
                    raise sandbox.GraderFilesChanged(
                        f"{path.name} changed the grader's own files, so grading stopped here (the grades of the "
                        f"{number - 1} submissions before it are in {csv_path}): {', '.join(changed[:5])}. Grade with "
                        "bubblewrap, where a submission cannot reach them, and restore these files before grading again.")
            row.status = "graded" if run.status == "ran" else run.status
            row.reason = clean(run.reason)
            if run.status == "ran":
                row.points, row.messages = grade_run(run, questions, isolation)
                if run.failing_cells:
                    first = run.failing_cells[0]
                    row.reason = clean(f"{len(run.failing_cells)} cell(s) raised an error, the first: code cell "
                                       f"{str(first.get('cell'))[:10]}, {str(first.get('error'))[:300]}")
            else:
                failed += 1
            if students and row.student not in by_id:
                row.reason = (row.reason + "; " if row.reason else "") + f"the id {row.student!r} is not in the roster"
            table.append(csv_row(row, questions, kept, isolation))
            write_csv(csv_path, table, header)
            if reports is not None:
                try:
                    _write_reports(Path(reports), _report_name(row.student, used), row, questions, run.notebook)
                except (Exception, RecursionError) as error:  # noqa: BLE001 - a report never stops the class's grading
                    say(f"{row.student}: its report could not be written ({type(error).__name__}: {clean(error)[:200]})")
            say(f"[{number}/{len(submissions)}] {row.student}: {row.status}, {table[-1]['total']}/{table[-1]['possible']}"
                + (f" ({row.reason})" if row.reason else ""))
    ids = [r["student"] for r in table]
    for values in table:  # two files with one id: both graded, and both say so
        if ids.count(values["student"]) > 1:
            values["reason"] = (values["reason"] + "; " if values["reason"] else "") + \
                f"{ids.count(values['student'])} submissions have this id"
    seen = set(ids)
    for student in students:
        if student["id"] not in seen:
            missing = Row(student["id"], status="missing", reason="no submission has this id",
                          extra={c: student.get(c, "") for c in roster_columns})
            table.append(csv_row(missing, questions, kept, isolation))
    write_csv(csv_path, table, header)
    return table, failed


def _choose(isolation: str, say) -> str:
    if isolation not in sandbox.ISOLATIONS:
        raise ValueError(f"the isolation is one of {', '.join(sandbox.ISOLATIONS)}, not {isolation!r}.")
    if isolation == "venv":
        say(UNSANDBOXED)
        return "venv"
    why_not = sandbox.bubblewrap_works()
    if why_not is None:
        return "bubblewrap"
    if isolation == "bubblewrap":
        raise ValueError(f"{why_not}: install it (Debian, Ubuntu: sudo apt install bubblewrap), or pass --isolation venv.")
    say(f"{why_not}. {UNSANDBOXED}")
    return "venv"


UNSANDBOXED = ("Grading WITHOUT a sandbox: each submission runs in a throwaway venv, with limits on time, memory "
               "and processes, but with your permissions. It can read any file you can (the expected answers too) "
               "and write where you can; the grader stops if its own files change. For a class, install bubblewrap "
               "(sudo apt install bubblewrap) and grade again. A process a submission starts may also outlive it, and "
               "change files after the grader has looked.")


def _watched(root: Path, master: Path, submissions: list[Path], roster: Path | None, site_dir: Path,
             python: Path | None) -> list[Path]:
    """The grader's own files, fingerprinted around each submission without bubblewrap."""
    quatbook = sandbox.teachers_quatbook()
    found = [root / "book" / "_ext", Path(master).parent, site_dir, *map(Path, submissions)]
    found += [p for p in (quatbook, roster, python.parent.parent if python else None) if p is not None]
    return [Path(p) for p in found]


def _report_name(student: str, used: set) -> str:
    """The reports' file name for a student: their id made safe for a file, numbered if already taken."""
    name, number = _safe_name(student), 1
    while name.lower() in used:
        number += 1
        name = f"{_safe_name(student)}-{number}"
    used.add(name.lower())
    return name


def _write_reports(folder: Path, name: str, row: Row, questions: list[Question], notebook) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{name}.txt").write_text(text_report(row, questions), encoding="utf-8")
    (folder / f"{name}.html").write_text(html_report(row, questions, notebook), encoding="utf-8")
    if notebook:  # as it ran, every output kept (Jupyter opens it untrusted: none of its scripts run)
        try:
            nbformat.write(nbformat.from_dict(notebook), folder / f"{name}-as-run.ipynb")
        except Exception as error:  # noqa: BLE001 - a malformed notebook is noted, not raised
            (folder / f"{name}-as-run.txt").write_text(f"the notebook as run could not be written: {error}\n")


def exit_status(failed: int) -> int:
    """The grade command's exit status: how many submissions could not be graded (at most 100)."""
    return min(failed, 100)

