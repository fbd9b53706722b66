"""The student edition of the HTML book (``book/_ext/student_edition.py``): the same chapters,
with the exercises and their checkers, and without solutions, notes for the teacher, the
teacher's guide, teacher notebooks or the pages' sources.

The build tests compare the student edition with the teacher build that the browser tests use
(``_build/html``, built first when stale). The student edition is the one ``make book`` built when it
is fresh, and is built now otherwise, sharing the teacher build's execution cache
(``browser_support.ensure_student_build``): ``make test`` builds no edition twice.
The browser tests then read three of its pages as the teacher edition's pages are read
(test_browser.py): offline, every figure drawn and every slider moved, no maths or phone-width
faults, and axe-core finding nothing serious on a dark phone screen with everything opened.
"""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

import student_edition
from edition_blocks import edition_only_words
from browser_support import (PHONE, LocalServer, OfflineContext, axe_violations, check_page, ensure_build,
                             ensure_student_build, in_chromium, open_everything, page_url_path)

REPO = Path(__file__).resolve().parents[1]

SOLUTION = re.compile(r'class="[^"]*\bsolution\b')


def test_the_student_config_differs_from_the_teachers_only_where_it_must():
    config, toc = student_edition.student_config(REPO)
    assert config["sphinx"]["config"]["quatbook_edition"] == "student"
    assert all(Path(p).is_absolute() for p in config["sphinx"]["local_extensions"].values())
    assert Path(config["execute"]["cache"]) == REPO / "_build" / ".jupyter_cache"  # chapters are not run again
    files = re.findall(r"'file': '([^']+)'", str(toc))
    assert "book/teachers-guide" not in files and "book/05-rotations" in files


def test_a_toc_entry_is_removed_with_its_subtree_wherever_it_is():
    toc = {"root": "intro", "parts": [{"caption": "A", "chapters": [
        {"file": "a", "sections": [{"file": "guide"}, {"file": "b"}]}, {"file": "guide", "sections": [{"file": "c"}]}]}]}
    assert student_edition._without_pages(toc, ("guide",)) == {
        "root": "intro", "parts": [{"caption": "A", "chapters": [{"file": "a", "sections": [{"file": "b"}]}]}]}


@pytest.fixture(scope="module")
def student_build():
    try:
        return ensure_student_build(REPO)
    except FileNotFoundError as missing:
        pytest.skip(str(missing))


@pytest.fixture(scope="module")
def editions(student_build):
    return ensure_build(REPO).html, student_build.html


@pytest.mark.book
def test_the_student_edition_builds_without_warnings(student_build):
    if not student_build.built_now:
        pytest.skip(f"reused the fresh student edition in {student_build.html}")
    assert student_build.returncode == 0, "the student edition did not build without warnings (-W)"


@pytest.mark.book
def test_the_student_edition_has_the_exercises_but_no_solutions(editions):
    teacher, student = editions
    chapters = sorted(p.name for p in (teacher / "book").glob("0*.html"))
    assert chapters and chapters == sorted(p.name for p in (student / "book").glob("0*.html"))
    for name in chapters:
        mine, theirs = (student / "book" / name).read_text(), (teacher / "book" / name).read_text()
        assert mine.count('class="exercise') == theirs.count('class="exercise') > 0, name
        assert SOLUTION.search(theirs) and not SOLUTION.search(mine), f"{name}: a solution is left"
        assert "teacher-only" not in mine and "teacher notebook" not in mine and "Teacher .ipynb" not in mine, name
        assert "_sources/" not in mine, name


@pytest.mark.book
def test_the_student_edition_has_no_teacher_files_or_pages(editions):
    teacher, student = editions
    assert (teacher / "book" / "teachers-guide.html").is_file() and not (student / "book" / "teachers-guide.html").exists()
    assert not (student / "_sources").exists()
    notebooks = sorted(p.name for p in (student / "notebooks").iterdir())
    assert notebooks and all(n.endswith("-student.ipynb") for n in notebooks)
    assert sorted(p.name for p in (student / "python").iterdir()) == sorted(p.name for p in (teacher / "python").iterdir())
    index_teacher, index_student = ((e / "searchindex.js").read_text() for e in (teacher, student))
    assert "Solution to Exercise" in index_teacher and "Solution to Exercise" not in index_student
    assert "teachers-guide" in index_teacher and "teachers-guide" not in index_student


@pytest.mark.book
def test_no_student_notebook_of_either_site_has_a_note_for_the_teacher(editions):
    """Every student notebook that either site offers: none of the chapters' teacher-only blocks."""
    notes = [note for chapter in (REPO / "book").glob("*.md") for note in edition_only_words(chapter, "teacher-only")]
    offered = [path for site in editions for path in sorted((site / "notebooks").glob("*-student.ipynb"))]
    assert notes and len(offered) >= 2 * 10
    for path in offered:
        text = "\n".join(cell.source for cell in nbformat.read(path, as_version=4).cells)
        assert [note for note in notes if note in text] == [], path


@pytest.mark.book
def test_each_edition_says_what_it_holds_of_the_solutions(editions):
    teacher, student = ((site / "book" / "intro.html").read_text(encoding="utf-8") for site in editions)
    folded, none = "only after you have tried", "This edition has no solutions"
    assert folded in teacher and none not in teacher
    assert none in student and folded not in student


#: The student pages read in the browser: the start, a chapter whose solutions hold code cells and
#: figures (5), and one whose exercises come with given data (6).
STUDENT_PAGES = ["book/intro", "book/05-rotations", "book/06-slerp"]


@pytest.fixture(scope="module")
def student_site(editions):
    with LocalServer(editions[1]) as server:
        yield server


def _offline_problems(browser, url):
    context = OfflineContext(browser)
    try:
        report = check_page(context, url)
    finally:
        context.close()
    return report.problems(), report.math_elements


def _axe_on_a_dark_phone(browser, url):
    context = OfflineContext(browser, viewport=PHONE, color_scheme="dark")
    try:
        tab = context.context.new_page()
        tab.goto(url, wait_until="load")
        open_everything(tab)
        return axe_violations(tab)
    finally:
        context.close()


@pytest.mark.book
@pytest.mark.parametrize("page", STUDENT_PAGES)
def test_a_student_page_works_offline_like_the_teachers(page, student_site):
    problems, maths = in_chromium(_offline_problems, student_site.url + page_url_path(page))
    assert not problems, f"{page}:\n  " + "\n  ".join(problems)
    assert maths > 0


@pytest.mark.book
@pytest.mark.parametrize("page", STUDENT_PAGES)
def test_a_student_page_has_no_serious_accessibility_violation_on_a_dark_phone(page, student_site):
    violations = in_chromium(_axe_on_a_dark_phone, student_site.url + page_url_path(page))
    assert not violations, "\n".join(violations)
