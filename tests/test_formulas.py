"""The formulas of quatbook.formulas keep their rules: plain arithmetic, one namespace, compilable to JavaScript.

Each rule is checked mechanically, so that a formula that breaks it fails here:

* the module imports nothing, and no formula raises, tries, loops, imports or builds a function;
* every ``f.<name>`` a formula calls is one of the namespace's elementary functions, and every kind
  (FLOAT, ARRAY, EXACT) has each of them;
* no ``if`` reads the data: run on numpy arrays of two elements, an ``if`` on data would ask numpy
  for the truth of an array and fail;
* PScript compiles every formula (and the whole module) to JavaScript, the subset issue 24 needs;
* every docstring says what the formula is (an equation of the article, or the method it follows).
"""

import ast
import inspect
import re

import numpy as np
import pytest
from pscript import py2js

from quatbook import formulas, kinds

SOURCE = inspect.getsource(formulas)
TREE = ast.parse(SOURCE)
FUNCTIONS = [node for node in TREE.body if isinstance(node, ast.FunctionDef)]
NAMES = [node.name for node in FUNCTIONS]

#: The elementary functions a formula may take from its namespace f: what a JavaScript namespace must offer.
NAMESPACE = {"sqrt", "sin", "cos", "exp", "atan2", "hypot", "abs", "pi", "where", "is_zero", "sign",
             "cancellation_sign", "largest", "nonnegative", "angle", "log_near_one"}

#: Formula parameters that are a configuration, not data (ints chosen by the boundary from an argument such as seq).
CONFIGURATION = {"axis": 2, "axis1": 2, "axis2": 1, "axis3": 0, "i": 2, "j": 1, "k": 0, "intrinsic": 1, "atol": 1e-12,
                 "body": 1, "normalize": 1}


def test_the_module_imports_nothing():
    assert not [node for node in ast.walk(TREE) if isinstance(node, (ast.Import, ast.ImportFrom))]


@pytest.mark.parametrize("node", FUNCTIONS, ids=NAMES)
def test_a_formula_is_plain_arithmetic(node):
    forbidden = (ast.Raise, ast.Try, ast.For, ast.While, ast.With, ast.Lambda, ast.ListComp, ast.GeneratorExp,
                 ast.DictComp, ast.SetComp, ast.FunctionDef, ast.ClassDef, ast.Global, ast.Nonlocal, ast.Pow)
    found = [type(n).__name__ for n in ast.walk(node) if isinstance(n, forbidden) and n is not node]
    assert not found, f"{node.name} uses {found}"
    assert node.args.args[0].arg == "f", f"{node.name}: the namespace comes first, as f"


@pytest.mark.parametrize("node", FUNCTIONS, ids=NAMES)
def test_a_formula_takes_only_the_namespaces_elementary_functions(node):
    used = {n.attr for n in ast.walk(node) if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name)
            and n.value.id == "f"}
    other = {n.value.id for n in ast.walk(node) if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name)
             and n.value.id != "f"}
    assert used <= NAMESPACE, f"{node.name} calls f.{sorted(used - NAMESPACE)}"
    assert not other, f"{node.name} reaches into {sorted(other)}"


@pytest.mark.parametrize("kind", [kinds.FLOAT, kinds.ARRAY, kinds.EXACT], ids=lambda k: k.name)
def test_every_kind_offers_the_whole_namespace(kind):
    assert all(hasattr(kind, name) for name in NAMESPACE), sorted(n for n in NAMESPACE if not hasattr(kind, n))


def _arguments(function, rng):
    """Data for each parameter (two-element arrays of values in (0.1, 0.9)), and ints for the configuration."""
    names = list(inspect.signature(function).parameters)[1:]
    return [CONFIGURATION[n] if n in CONFIGURATION else rng.uniform(0.1, 0.9, size=2) for n in names]


@pytest.mark.parametrize("name", NAMES)
def test_no_if_reads_the_data(name):
    """On arrays, a data-dependent ``if`` would raise 'the truth value of an array … is ambiguous'."""
    function = getattr(formulas, name)
    with np.errstate(all="ignore"):
        results = function(kinds.ARRAY, *_arguments(function, np.random.default_rng(1)))
    assert isinstance(results, tuple) and results, f"{name} must return a tuple of components"
    assert all(np.shape(r) in ((), (2,)) for r in results)


@pytest.mark.parametrize("name", NAMES)
def test_a_formula_gives_the_same_numbers_on_floats_and_arrays(name):
    """The same formula on the two roads: plain floats (the math module) and numpy, element by element."""
    function = getattr(formulas, name)
    arguments = _arguments(function, np.random.default_rng(2))
    with np.errstate(all="ignore"):
        on_arrays = [np.broadcast_to(r, (2,)) for r in function(kinds.ARRAY, *arguments)]
    for n in range(2):
        on_floats = function(kinds.FLOAT, *(a[n].item() if isinstance(a, np.ndarray) else a for a in arguments))
        np.testing.assert_allclose([float(r) for r in on_floats], [r[n] for r in on_arrays], rtol=4e-16, atol=1e-300)


@pytest.mark.parametrize("name", NAMES)
def test_pscript_compiles_every_formula(name):
    javascript = py2js(getattr(formulas, name))
    assert f"function flx_{name}" in javascript


def test_pscript_compiles_the_whole_module():
    javascript = py2js(SOURCE)
    for name in NAMES:
        assert re.search(rf"\b{name} = function flx_{name}\b", javascript), name


@pytest.mark.parametrize("node", FUNCTIONS, ids=NAMES)
def test_every_docstring_says_what_the_formula_is(node):
    doc = ast.get_docstring(node) or ""
    assert len(doc) > 20, f"{node.name} has no docstring worth the name"
