"""The equation index's build check (book/_ext/equation_index.py): it passes on the book, and fails when it should."""

import shutil
from pathlib import Path

import pytest

import equation_index

REPO = Path(__file__).resolve().parents[1]

PAGE = equation_index.PAGE


def test_every_equation_has_a_truthful_row():
    assert equation_index.problems(REPO / "book", REPO / "tests") == []


def test_every_row_names_a_kind():
    counts = equation_index.kind_counts(REPO / "book")
    assert sum(counts.values()) >= 103 and counts[equation_index.GENERAL] > 0, counts


@pytest.fixture()
def book(tmp_path):
    """A copy of the book's sources and tests, to break on purpose."""
    shutil.copytree(REPO / "book", tmp_path / "book", ignore=shutil.ignore_patterns("_static", "_ext"))
    shutil.copytree(REPO / "tests", tmp_path / "tests", ignore=shutil.ignore_patterns("__pycache__"))
    return tmp_path


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    assert old in text, old
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


def _problems(book: Path) -> list[str]:
    return equation_index.problems(book / "book", book / "tests")


def test_a_missing_row_fails(book):
    index = book / "book" / PAGE
    row = next(line for line in index.read_text().splitlines() if line.startswith("| 57 |"))
    _edit(index, row + "\n", "")
    assert "eq. 57 has no row in the equation index" in _problems(book)


def test_a_row_without_a_kind_fails(book):
    index = book / "book" / PAGE
    row = next(line for line in index.read_text().splitlines() if line.startswith("| 57 |"))
    _edit(index, row, row.replace("| general proof |", "| checked |"))
    assert any(p.startswith("eq. 57: the row names no kind") for p in _problems(book))


def test_a_claimed_proof_without_a_verify_fails(book):
    for page in (book / "book").glob("*.md"):
        page.write_text(page.read_text(encoding="utf-8").replace("eq. 57:", "eq. fifty-seven:"), encoding="utf-8")
    assert "eq. 57: 'general proof', but no verify without case= or definition=True names eq. 57" in _problems(book)


def test_a_definition_check_is_not_a_general_proof(book):
    index = book / "book" / PAGE
    row = next(line for line in index.read_text().splitlines() if line.startswith("| 53 |"))
    _edit(index, row, row.replace("| definition |", "| general proof |"))
    assert "eq. 53: 'general proof', but no verify without case= or definition=True names eq. 53" in _problems(book)


def test_a_claimed_special_case_needs_case(book):
    index = book / "book" / PAGE
    row = next(line for line in index.read_text().splitlines() if line.startswith("| 57 |"))
    _edit(index, row, row.replace("| general proof |", "| proof for a special case |"))
    assert "eq. 57: 'proof for a special case', but no verify(..., case=...) names eq. 57" in _problems(book)


def test_a_test_that_does_not_exist_fails(book):
    index = book / "book" / PAGE
    row = next(line for line in index.read_text().splitlines() if line.startswith("| 57 |"))
    _edit(index, row, row[:-1] + "`test_that_was_renamed` |")
    assert "eq. 57: the row names test_that_was_renamed, which is not a test in tests/" in _problems(book)


def test_an_undefined_label_fails(book):
    index = book / "book" / PAGE
    _edit(index, "{eq}`eq-57`", "{eq}`eq-570`")
    assert f"{PAGE} refers to eq-570, which no page defines" in _problems(book)


def test_labels_are_read_from_the_calls_as_python_sees_them():
    text = '''
```{code-cell} ipython3
---
tags: [hide-input]
---
display(verify(a, b, "eq. 33–35, 38: the expansion"))
verify(a, b, label="eq. 93: log", case="the axis k")
verify_numerically("eq. 5: sums", x, y, at="100 pairs", atol=0)
verify(a, b, f"eq. {n}: not a literal")
```

```{code-cell} ipython3
table = [(i * j, k, "eq. 26: ij = k"), (j * i, -k, "eq. 26: ji = −k")]
for product, expected, label in table:
    verify(product, expected, label)
```
'''
    checks = equation_index.checks_in("page.md", text)
    assert [(c.function, sorted(c.equations()), c.special_case) for c in checks] == [
        ("verify", [33, 34, 35, 38], False), ("verify", [93], True), ("verify_numerically", [5], False),
        ("verify", [26], False), ("verify", [26], False)]


def test_the_totals_are_counted_from_the_rows_and_the_chapters(book):
    before = equation_index.kind_counts(book / "book")
    index = book / "book" / PAGE
    row = next(line for line in index.read_text().splitlines() if line.startswith("| 57 |"))
    _edit(index, row, row.replace("| general proof |", "| definition |"))
    after = equation_index.kind_counts(book / "book")
    assert after[equation_index.GENERAL] == before[equation_index.GENERAL] - 1
    assert after[equation_index.DEFINITION] == before[equation_index.DEFINITION] + 1
    sentence = equation_index.kind_counts_sentence(book / "book")
    assert f"{after[equation_index.GENERAL]} name a *general proof*" in sentence
    written = sum(page.read_text(encoding="utf-8").count("definition=True") for page in (book / "book").glob("*.md")
                  if page.name != PAGE)   # the index's prose names the keyword; its code does not use it
    assert written >= 7 and f"In the chapters, {written} `verify` checks are definition checks" in sentence


def test_a_named_equation_of_part_iii_needs_a_row(book):
    index = book / "book" / PAGE
    row = next(line for line in index.read_text().splitlines() if line.startswith("| {eq}`eq-two-planes-right` |"))
    _edit(index, row + "\n", "")
    assert any(p.startswith("eq-two-planes-right (10-why-the-half-angle.md) has no row") for p in _problems(book))


def test_a_part_iii_row_must_quote_checks_that_exist_and_back_its_kind(book):
    index = book / "book" / PAGE
    row = next(line for line in index.read_text().splitlines() if line.startswith("| {eq}`eq-left-right-matrices` |"))
    _edit(index, row, row.replace('"[q]_L p = q p"', '"[q]_L p = p q"'))
    assert 'eq-left-right-matrices: the row quotes "[q]_L p = p q", but no check on 10-why-the-half-angle.md has that label' \
        in _problems(book)
    # a definition check quoted for a general proof does not back it
    stereographic = next(line for line in index.read_text().splitlines() if line.startswith("| {eq}`eq-stereographic` |"))
    _edit(index, stereographic, stereographic.replace('"−q projects to −p/\\|p\\|²" for every $p \\ne 0$; ', ""))
    assert "eq-stereographic: 'general proof', but the row quotes no check of that kind" in _problems(book)
