"""Sphinx extension: the equation index must say, truthfully, how each of the 103 equations is checked.

The appendix's table has a row per article equation with a **kind** column. When the book is built
(and in ``tests/test_equation_index.py``), this module reads the book's sources and reports, as a
build warning (an error under ``-W``), every row that

* is missing, repeated, or has no kind from :data:`KINDS`;
* claims a *general proof* while no chapter has a ``verify(...)`` without ``case=`` or
  ``definition=True`` whose label names the equation ("eq. 57: …");
* claims a *proof for a special case* while no chapter has a ``verify(..., case=…)`` naming it;
* claims an *exact worked example* while no chapter has a ``verify`` naming it;
* claims a *numeric check* while no chapter has a ``verify_numerically`` naming it and the row
  names no test of the suite;
* names a ``test_…`` that does not exist in ``tests/``;

and every ``{eq}`` reference to a label that is not defined, or defined twice.

Part III's equations, beyond the article, have named labels (``eq-stereographic``) and a table of their
own, a row per label (``| {eq}`eq-stereographic` | what | kind | how |``). Their numbers follow the
article's and move when an equation is added before them, so a row names its checks by their labels
instead, in double quotes ("L(q) p = q p"). The build fails if such a label has no row or two; if a row
names no kind, or quotes a label that no check on the equation's page starts with; and if its kind is not
backed by a quoted check of that kind (a general proof by a ``verify`` without ``case=`` or
``definition=True``, a special case by one with ``case=``, an exact example by a ``verify``, a numeric
check by a ``verify_numerically`` or a named test). It reads code cells
with :mod:`ast`, so it sees the calls as Python sees them. Labels must be string literals, in the
call or, for a call in a loop whose label is a variable, anywhere in the same cell.

It runs at every build, unlike a notebook cell, which the execution cache would skip when only
the table's Markdown changed.
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from pathlib import Path

from quatbook import symbolic

PAGE = "appendix-errata-and-equation-index.md"
EQUATIONS = range(1, 104)

# The words of the verdicts, taken from the code that prints them; "definition" is also the kind of
# an equation that only gives something a name.
GENERAL, SPECIAL, EXACT, NUMERIC = symbolic.GENERAL, symbolic.SPECIAL_CASE, symbolic.EXACT_EXAMPLE, symbolic.NUMERIC
DEFINITION = symbolic.DEFINITION
KINDS = (GENERAL, SPECIAL, EXACT, NUMERIC, DEFINITION)

CODE_CELL = re.compile(r"^```\{code-cell\}[^\n]*\n(.*?)^```", re.MULTILINE | re.DOTALL)
ROW = re.compile(r"^\| (\d+) \|(.*)\|\s*$", re.MULTILINE)
EQ_LABEL = re.compile(r"^\$\$ *\((eq-\d+)\)", re.MULTILINE)
NAMED_LABEL = re.compile(r"^\$\$ *\((eq-[a-z][\w-]*)\)", re.MULTILINE)
NAMED_ROW = re.compile(r"^\| \{eq\}`(eq-[a-z][\w-]*)` \|(.*)\|\s*$", re.MULTILINE)
QUOTED = re.compile(r'"([^"]+)"')
EQ_REFERENCE = re.compile(r"\{eq\}`(eq-\d+)`")
TEST_NAME = re.compile(r"`(test_\w+)`")


@dataclass(frozen=True)
class Check:
    """One verify/verify_numerically call found in a chapter's code."""
    page: str
    function: str          # "verify" or "verify_numerically"
    label: str
    special_case: bool     # verify(..., case=...)
    definition: bool       # verify(..., definition=True)

    def equations(self) -> set[int]:
        """The equations its label names before the first colon: 'eq. 33–37, 38: …' → {33, …, 38}."""
        head = self.label.split(":", 1)[0]
        if not head.lstrip().startswith("eq"):
            return set()
        numbers = set()
        for first, last in re.findall(r"(\d+)(?:\s*[–-]\s*(\d+))?", head):
            numbers.update(range(int(first), int(last or first) + 1))
        return numbers


def _code(cell: str) -> str:
    lines = cell.splitlines()
    if lines and lines[0].strip() == "---":  # options as a YAML block between two "---" lines
        lines = lines[lines.index("---", 1) + 1:] if "---" in lines[1:] else lines
    while lines and lines[0].startswith(":"):
        lines.pop(0)  # options as lines such as ":tags: [hide-input]"
    return "\n".join(line for line in lines if not line.lstrip().startswith(("%", "!")))


def _label_node(call: ast.Call, function: str) -> ast.expr | None:
    """The label argument: verify(lhs, rhs, label) or verify_numerically(label, …), by position or keyword."""
    position = 2 if function == "verify" else 0
    return call.args[position] if len(call.args) > position else next(
        (k.value for k in call.keywords if k.arg == "label"), None)


def checks_in(page: str, text: str) -> list[Check]:
    """Every verify(lhs, rhs, label) and verify_numerically(label, …) call in a page's code cells."""
    found = []
    for cell in CODE_CELL.findall(text):
        try:
            tree = ast.parse(_code(cell))
        except SyntaxError as error:
            raise ValueError(f"{page}: a code cell does not parse ({error})") from error
        calls = sorted((n for n in ast.walk(tree) if isinstance(n, ast.Call)), key=lambda n: (n.lineno, n.col_offset))
        # Labels a loop passes to verify ("for product, expected, label in table: verify(..., label)"):
        # every literal of the cell that reads like a label ("eq. 26: ij = k") counts for such calls.
        label_like = [n.value for n in ast.walk(tree) if isinstance(n, ast.Constant)
                      and isinstance(n.value, str) and re.match(r"eq\. ?\d", n.value)]
        for call in calls:
            name = getattr(call.func, "id", getattr(call.func, "attr", None))
            if name not in ("verify", "verify_numerically"):
                continue
            special = any(k.arg == "case" for k in call.keywords)
            definition = any(k.arg == "definition" and getattr(k.value, "value", False) is True for k in call.keywords)
            node = _label_node(call, name)
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                labels = [node.value]
            else:
                labels = label_like if isinstance(node, ast.Name) else []
            found += [Check(page, name, label, special, definition) for label in labels]
    return found


def rows_of(page_text: str) -> dict[int, list[str]]:
    """Equation number → its row's cells after the number (what, where, kind, how)."""
    rows: dict[int, list[list[str]]] = {}
    for number, rest in ROW.findall(page_text):
        rows.setdefault(int(number), []).append([cell.strip() for cell in rest.split(" | ")])
    return rows


def kinds_of(cells: list[str]) -> list[str]:
    return [kind for kind in KINDS if kind in cells[2].lower()] if len(cells) >= 4 else []


def problems(book: Path, tests: Path) -> list[str]:
    """Everything wrong with the equation index and the equation labels, as sentences (empty if none)."""
    sources = {path.name: path.read_text(encoding="utf-8") for path in sorted(book.glob("*.md"))}
    found: list[str] = []
    rows = rows_of(sources[PAGE])
    checks = [check for name, text in sources.items() for check in checks_in(name, text)]
    test_names = {name for path in tests.glob("test_*.py")
                  for name in re.findall(r"^def (test_\w+)", path.read_text(encoding="utf-8"), re.MULTILINE)}

    def named(number: int, function: str, special: bool | None = None) -> bool:
        """A check of this function names the equation (and, for special=False, proves a theorem:
        no case= and no definition=True)."""
        return any(number in c.equations() and c.function == function
                   and (special is None or c.special_case == special)
                   and not (special is False and c.definition) for c in checks)

    for number in EQUATIONS:
        if number not in rows:
            found.append(f"eq. {number} has no row in the equation index")
            continue
        if len(rows[number]) > 1:
            found.append(f"eq. {number} has {len(rows[number])} rows in the equation index")
        cells = rows[number][0]
        kinds = kinds_of(cells)
        if not kinds:
            found.append(f"eq. {number}: the row names no kind of check (one of {', '.join(KINDS)})")
        tests_named = TEST_NAME.findall(cells[-1])
        for test in tests_named:
            if test not in test_names:
                found.append(f"eq. {number}: the row names {test}, which is not a test in {tests.name}/")
        if GENERAL in kinds and not named(number, "verify", special=False):
            found.append(f"eq. {number}: '{GENERAL}', but no verify without case= or definition=True names eq. {number}")
        if SPECIAL in kinds and not named(number, "verify", special=True):
            found.append(f"eq. {number}: '{SPECIAL}', but no verify(..., case=...) names eq. {number}")
        if EXACT in kinds and not named(number, "verify"):
            found.append(f"eq. {number}: '{EXACT}', but no verify names eq. {number}")
        if NUMERIC in kinds and not (named(number, "verify_numerically") or tests_named):
            found.append(f"eq. {number}: '{NUMERIC}', but neither a verify_numerically nor a test names it")
    for number in sorted(set(rows) - set(EQUATIONS)):
        found.append(f"the equation index has a row for eq. {number}, which the article does not have")

    found += named_equation_problems(sources, checks, test_names)

    defined: dict[str, list[str]] = {}
    for name, text in sources.items():
        for label in EQ_LABEL.findall(text) + NAMED_LABEL.findall(text):
            defined.setdefault(label, []).append(name)
    for name, text in sources.items():
        for label in sorted(set(EQ_REFERENCE.findall(text)) - set(defined)):
            found.append(f"{name} refers to {label}, which no page defines")
    found += [f"{label} is defined more than once: {', '.join(names)}"
              for label, names in defined.items() if len(names) > 1]
    return found


def named_rows_of(page_text: str) -> dict[str, list[list[str]]]:
    """Part III's label → its rows' cells after the label (what, kind, how)."""
    rows: dict[str, list[list[str]]] = {}
    for label, rest in NAMED_ROW.findall(page_text):
        rows.setdefault(label, []).append([cell.strip() for cell in rest.split(" | ")])
    return rows


def named_equation_problems(sources: dict[str, str], checks: list[Check], test_names: set[str]) -> list[str]:
    """Everything wrong with the rows of Part III's named equations (see the module's text)."""
    found = []
    rows = named_rows_of(sources[PAGE])
    pages = {label: name for name, text in sources.items() for label in NAMED_LABEL.findall(text)}
    for label in sorted(set(pages) - set(rows)):
        found.append(f"{label} ({pages[label]}) has no row in the equation index")
    for label, label_rows in rows.items():
        if label not in pages:
            found.append(f"the equation index has a row for {label}, which no page defines")
            continue
        if len(label_rows) > 1:
            found.append(f"{label} has {len(label_rows)} rows in the equation index")
        cells = label_rows[0]
        kinds = [kind for kind in KINDS if len(cells) >= 3 and kind in cells[1].lower()]
        if not kinds:
            found.append(f"{label}: the row names no kind of check (one of {', '.join(KINDS)})")
        quoted = [text.replace("\\|", "|") for text in QUOTED.findall(cells[-1])]   # a table writes | as \|
        named = []
        for text in quoted:
            matching = [c for c in checks if c.page == pages[label] and c.label.startswith(text)]
            if not matching:
                found.append(f'{label}: the row quotes "{text}", but no check on {pages[label]} has that label')
            named += matching
        tests_named = TEST_NAME.findall(cells[-1])
        for test in tests_named:
            if test not in test_names:
                found.append(f"{label}: the row names {test}, which is not a test")
        backed = {GENERAL: any(c.function == "verify" and not c.special_case and not c.definition for c in named),
                  SPECIAL: any(c.function == "verify" and c.special_case for c in named),
                  EXACT: any(c.function == "verify" for c in named),
                  NUMERIC: any(c.function == "verify_numerically" for c in named) or bool(tests_named),
                  DEFINITION: True}
        for kind in kinds:
            if not backed[kind]:
                found.append(f"{label}: '{kind}', but the row quotes no check of that kind")
    return found


def kind_counts(book: Path) -> dict[str, int]:
    """How many of the 103 rows name each kind (a row may name several)."""
    rows = rows_of((book / PAGE).read_text(encoding="utf-8"))
    return {kind: sum(kind in kinds_of(cells[0]) for cells in rows.values()) for kind in KINDS}


def kind_counts_sentence(book: Path) -> str:
    """'Of the 103 rows, 61 name a general proof, …': the index's totals, counted from its rows, and
    the chapters' definition checks, counted from their code."""
    counts = kind_counts(book)
    shares = [f"{counts[kind]} {'an' if kind[0] in 'aeiou' else 'a'} *{kind}*" for kind in KINDS]
    definitions = sum(check.definition for path in sorted(book.glob("*.md"))
                      for check in checks_in(path.name, path.read_text(encoding="utf-8")))
    named = named_rows_of((book / PAGE).read_text(encoding="utf-8"))
    beyond = {kind: sum(kind in rows[0][1].lower() for rows in named.values() if len(rows[0]) >= 3) for kind in KINDS}
    beyond_shares = [f"{beyond[kind]} {'an' if kind[0] in 'aeiou' else 'a'} *{kind}*" for kind in KINDS if beyond[kind]]
    beyond_shares[:1] = [share.replace(" ", " name ", 1) for share in beyond_shares[:1]]
    return (f"Of the {len(EQUATIONS)} rows, " + ", ".join([shares[0].replace(" ", " name ", 1)] + shares[1:-1]) + f" and {shares[-1]} (a row may name "
            f"two kinds). Of Part III's {len(named)} equations, " + ", ".join(beyond_shares[:-1])
            + (" and " if len(beyond_shares) > 1 else "") + (beyond_shares[-1] if beyond_shares else "none")
            + f". In the chapters, {definitions} `verify` checks are definition checks, counted apart from the proofs.")


def _count_at_build(app, config) -> None:
    """The substitution {{ equation_index_totals }}, so that the appendix's totals are counted, not typed."""
    book = Path(app.srcdir) / "book"
    if (book / PAGE).exists():
        config.myst_substitutions = {**config.myst_substitutions,
                                     "equation_index_totals": kind_counts_sentence(book)}


def _check_at_build(app) -> None:
    from sphinx.util import logging

    logger = logging.getLogger(__name__)
    root = Path(app.srcdir)
    if not (root / "book" / PAGE).exists():
        return  # a build of a single page (jupyter-book build book/<page>.md): there is no index to check
    for problem in problems(root / "book", root / "tests"):
        logger.warning(f"equation index: {problem}", location=f"book/{PAGE.removesuffix('.md')}")


def setup(app):
    app.connect("config-inited", _count_at_build)
    app.connect("builder-inited", _check_at_build)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
