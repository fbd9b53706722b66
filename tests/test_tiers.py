"""The two tiers of the test suite, and a check that keeps them apart.

``make test-fast`` runs ``pytest -m "not book"``: every test that needs no built book, no Jupyter
kernel, no Chromium, no otter and no pip, in under 3 minutes. Node may run there, for plain scripts
(tests/test_formulas_in_javascript.py runs the compiled formulas in it; ``make install`` installs Node
for MathJax), but MathJax's typesetting stays in the book tier. The tests that need one of
them carry the marker ``book`` (registered in pyproject.toml): a whole module with
``pytestmark = pytest.mark.book`` (test_browser, test_jupyterlab, test_install_from_site), single
tests with ``@pytest.mark.book`` elsewhere. ``make test`` runs both tiers.

A test left unmarked by mistake would make the everyday tier slow (a book build takes minutes) or
fail on a machine without Chromium. The check here reads the code of every test collected with it,
and of the fixtures and the module's own helpers that the test uses: an unmarked test that reaches
one of the book tier's entry points below fails it.
"""

from __future__ import annotations

import ast
import functools
import inspect

import pytest

#: The book tier's entry points, by the name a test calls them (a function, or an attribute of a module).
BOOK_TIER_NAMES = {
    "ensure_build": "builds the book (browser_support.ensure_build)",
    "ensure_student_build": "builds the student edition (browser_support.ensure_student_build)",
    "launch_chromium": "starts Chromium",
    "in_chromium": "starts Chromium",
    "sync_playwright": "starts Chromium",
    "NotebookClient": "runs a Jupyter kernel",
    "typeset": "runs MathJax in Node (static_maths.typeset)",
    "build_wheel": "builds a wheel with pip",
    "publish_wheel": "builds a wheel with pip",
}
#: Entry points known by their module too, whose own names are too common to go by alone.
BOOK_TIER_CALLS = {
    ("student_edition", "build"): "builds the student edition",
    ("oa", "assign"): "runs otter assign",
    ("oa", "grade"): "grades with otter",
    ("venv", "create"): "makes an environment for pip",
}
#: Programs that a test's ``subprocess.run([...])`` must not start in the everyday tier.
BOOK_TIER_PROGRAMS = {"npm", "pip", "jupyter-book", "otter"}


def _entry_points(function: ast.AST) -> list[str]:
    """The book tier's entry points that one function's code calls (or names)."""
    found = []
    for node in ast.walk(function):
        if isinstance(node, ast.Name) and node.id in BOOK_TIER_NAMES:
            found.append(f"{node.id} {BOOK_TIER_NAMES[node.id]}")
        elif isinstance(node, ast.Attribute):
            if node.attr in BOOK_TIER_NAMES:
                found.append(f"{node.attr} {BOOK_TIER_NAMES[node.attr]}")
            elif isinstance(node.value, ast.Name) and (node.value.id, node.attr) in BOOK_TIER_CALLS:
                found.append(f"{node.value.id}.{node.attr} {BOOK_TIER_CALLS[node.value.id, node.attr]}")
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and isinstance(node.func.value, ast.Name)
              and node.func.value.id == "subprocess" and node.args and isinstance(node.args[0], ast.List)):
            programs = {e.value for e in node.args[0].elts if isinstance(e, ast.Constant)} & BOOK_TIER_PROGRAMS
            found += [f"subprocess starts {program}" for program in sorted(programs)]
    return found


def book_tier_uses(source: str, roots: list[str]) -> list[str]:
    """What of the book tier a test reaches, in the source of its module.

    ``roots`` are the test function's name and the fixtures it asks for. From these the module's own
    functions (fixtures and helpers) that they name are followed, and the code of each is read for
    the entry points above. Returns ``"function: what it calls"`` for each use.
    """
    functions = _module_functions(source)
    todo, seen, uses = [name for name in roots if name in functions], set(), []
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        entry_points, named = functions[name]
        uses += [f"{name}: {use}" for use in entry_points]
        todo += named
    return uses


@functools.lru_cache(maxsize=None)
def _module_functions(source: str) -> dict:
    """Each top-level function of a module's source: its entry points, and the module's functions it names
    (read once per module, not once per test)."""
    nodes = {node.name: node for node in ast.parse(source).body if isinstance(node, ast.FunctionDef)}
    return {name: (_entry_points(node), [n.id for n in ast.walk(node) if isinstance(n, ast.Name) and n.id in nodes])
            for name, node in nodes.items()}


def test_no_unmarked_test_needs_the_book_tier(request):
    """Every test collected with this one (all of them under `make test`, the everyday tier under `make test-fast`)."""
    sources, problems = {}, []
    for item in request.session.items:
        if not isinstance(item, pytest.Function) or item.get_closest_marker("book"):
            continue
        module = item.module.__name__
        if module not in sources:
            sources[module] = inspect.getsource(item.module)
        for use in book_tier_uses(sources[module], [item.originalname, *item.fixturenames]):
            problems.append(f"{item.nodeid} -> {use}")
    assert not problems, "mark these tests @pytest.mark.book (or their module with pytestmark):\n" + "\n".join(problems)


SAMPLE = '''
import subprocess
import pytest
from browser_support import ensure_build

@pytest.fixture
def site():
    return ensure_build()

def _run(notebook):
    return NotebookClient(notebook).execute()

def _typeset_twice():
    return [static_maths.typeset([]) for _ in range(2)]

def test_asks_for_the_build(site):
    assert site

def test_runs_a_kernel_through_a_helper():
    _run(None)

def test_typesets_through_two_helpers():
    _run_later = _typeset_twice
    return _run_later()

def test_runs_npm():
    subprocess.run(["npm", "ci"], check=True)

def test_makes_the_student_edition():
    student_edition.build(".")

def test_is_plain_python(tmp_path):
    assert subprocess.run is not None and build(tmp_path) is None
'''


@pytest.mark.parametrize("test, expected", [
    ("test_asks_for_the_build", ["site: ensure_build builds the book (browser_support.ensure_build)"]),
    ("test_runs_a_kernel_through_a_helper", ["_run: NotebookClient runs a Jupyter kernel"]),
    ("test_typesets_through_two_helpers", ["_typeset_twice: typeset runs MathJax in Node (static_maths.typeset)"]),
    ("test_runs_npm", ["test_runs_npm: subprocess starts npm"]),
    ("test_makes_the_student_edition", ["test_makes_the_student_edition: student_edition.build builds the student edition"]),
    ("test_is_plain_python", []),
])
def test_the_check_follows_fixtures_and_helpers_to_the_book_tier(test, expected):
    fixtures = {"test_asks_for_the_build": ["site"], "test_is_plain_python": ["tmp_path"]}.get(test, [])
    assert book_tier_uses(SAMPLE, [test, *fixtures]) == expected
