"""Every example in the core's docstrings runs, and shows what it says (as in rowan's test suite).

The modules are listed one by one: ``--doctest-modules`` over the whole package would also
import the plotting and notebook modules, which are heavy and have no examples to check.
"""

import doctest
import importlib

import pytest

#: The core modules, and whether each is expected to carry examples.
MODULES = {
    "quatbook.quaternion": True,
    "quatbook.rotation": True,
    "quatbook.euler": True,
    "quatbook.interpolation": True,
    "quatbook.hypersphere": True,
    "quatbook.symbolic": True,
    "quatbook.kinds": False,
    "quatbook.boundary": False,
    "quatbook.formulas": False,
    "quatbook.complex_plane": False,
}


@pytest.mark.parametrize("name", list(MODULES))
def test_docstring_examples(name):
    """doctest finds the module's examples (where it has some) and every one of them passes."""
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    report = []
    for test in finder.find(module):
        runner.run(test, out=report.append)
    results = runner.summarize(verbose=False)
    if MODULES[name]:
        assert results.attempted > 0, f"{name} has no docstring examples any more"
    assert results.failed == 0, "".join(report)
