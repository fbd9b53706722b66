"""The package's structure keeps its rules: layers that point one way, no private names across modules,
and few choices by kind outside quatbook.kinds.

* import-linter (``lint-imports``, configured in pyproject.toml) finds no import circle anywhere in
  quatbook, and no arrow from a lower layer of the core to a higher one, or from the core to the
  exercises and figures;
* no module imports a private name (``_name``) from another module, or reads one off an imported module;
* at most :data:`KIND_BRANCHES` places outside quatbook.kinds choose what to do by the kind of a value
  (``kind is FLOAT``, ``q.is_symbolic``, ``kind.exact`` in a condition): the kinds' own methods do the rest.
"""

import ast
import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

PACKAGE = pathlib.Path(__file__).resolve().parents[1] / "src" / "quatbook"
MODULES = sorted(p for p in PACKAGE.rglob("*.py"))
ROOT = PACKAGE.parents[1]

#: The most places outside quatbook.kinds that may choose by kind (issue 23: at most 10, each where the
#: work truly differs by kind).
KIND_BRANCHES = 10


def _lint_imports():
    executable = shutil.which("lint-imports", path=str(pathlib.Path(sys.executable).parent)) or shutil.which("lint-imports")
    return subprocess.run([executable, str(ROOT / "pyproject.toml")], cwd=ROOT, capture_output=True,
                          text=True)


def test_import_linter_contracts_are_kept():
    result = _lint_imports()
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-2000:]
    assert re.search(r"\b0 broken\b", result.stdout.lower().split("contracts:")[-1]), result.stdout[-3000:]


def test_the_circle_contract_can_fail(tmp_path):
    """The same kind of contract, on a two-module package with a circle, is broken (so passing above means something)."""
    package = tmp_path / "circle"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "a.py").write_text("from . import b\n")
    (package / "b.py").write_text("from . import a\n")
    config = tmp_path / "pyproject.toml"
    config.write_text('[tool.importlinter]\nroot_package = "circle"\n\n[[tool.importlinter.contracts]]\n'
                      'name = "No circles"\ntype = "acyclic_siblings"\nancestors = ["circle"]\n')
    executable = shutil.which("lint-imports", path=str(pathlib.Path(sys.executable).parent)) or shutil.which("lint-imports")
    result = subprocess.run([executable, str(config)], cwd=tmp_path, capture_output=True, text=True,
                            env={**os.environ, "PYTHONPATH": str(tmp_path)})
    assert result.returncode != 0 and re.search(r"\b1 broken\b", result.stdout.lower()), result.stdout[-2000:]


def _module_name(path):
    return ".".join(path.relative_to(PACKAGE.parent).with_suffix("").parts).removesuffix(".__init__")


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_private_name_from_another_module(path):
    tree = ast.parse(path.read_text())
    imported_modules = set()
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            for alias in node.names:
                if alias.name.startswith("_") and not alias.name.startswith("__"):
                    found.append(f"from {'.' * node.level}{node.module or ''} import {alias.name}")
                if node.module is None:  # from . import kinds: a module
                    imported_modules.add(alias.asname or alias.name)
        elif isinstance(node, ast.Import):
            for alias in node.names:
                imported_modules.add((alias.asname or alias.name).split(".")[0])
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in imported_modules \
                and node.attr.startswith("_") and not node.attr.startswith("__"):
            found.append(f"{node.value.id}.{node.attr}")
    assert not found, found


def _kind_branches(path):
    """The conditions (if, conditional expressions, boolean operations) that ask for a value's kind."""
    tree = ast.parse(path.read_text())
    found = []

    def asks_kind(test):
        for n in ast.walk(test):
            if isinstance(n, ast.Compare) and any(isinstance(op, (ast.Is, ast.IsNot)) for op in n.ops) and any(
                    isinstance(c, ast.Name) and c.id in ("FLOAT", "ARRAY", "EXACT") for c in [n.left, *n.comparators]):
                return True
            if isinstance(n, ast.Attribute) and n.attr in ("exact", "is_symbolic"):
                return True
        return False

    for node in ast.walk(tree):
        if isinstance(node, (ast.If, ast.IfExp, ast.While)) and asks_kind(node.test):
            found.append(f"{path.name}:{node.lineno}")
        elif isinstance(node, ast.comprehension) and any(asks_kind(c) for c in node.ifs):
            found.append(f"{path.name}:{node.ifs[0].lineno}")
    return found


def test_few_choices_by_kind_outside_the_kinds():
    branches = [b for path in MODULES if path.name != "kinds.py" for b in _kind_branches(path)]
    print("\n".join(branches))
    assert len(branches) <= KIND_BRANCHES, branches


def test_the_branch_count_can_fail(tmp_path):
    """The count finds a kind test where there is one (so that the limit above means something)."""
    sample = tmp_path / "sample.py"
    sample.write_text("def f(kind, q):\n    if kind is FLOAT:\n        return 1\n    return 2 if q.is_symbolic else 3\n")
    assert len(_kind_branches(sample)) == 2
