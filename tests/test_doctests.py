"""Every example in the package's docstrings runs, and shows what it says (as in rowan's test suite).

The modules are found, not listed: every module of the ``quatbook`` package (its subpackages
too), so that a new module's examples run from the day it is added. The examples are the ones
the API reference in the book shows (``book/api/``).
"""

import doctest
import importlib
import pkgutil

import pytest

import quatbook

#: Modules that carry examples today: if one loses them all, that is a mistake, not a refactoring.
MUST_HAVE_EXAMPLES = {
    "quatbook.quaternion", "quatbook.rotation", "quatbook.euler", "quatbook.interpolation", "quatbook.kinematics",
    "quatbook.hypersphere", "quatbook.symbolic",
}


def package_modules(package=quatbook) -> list[str]:
    """The package and every module in it, subpackages included, by name."""
    found = [package.__name__]
    found += [info.name for info in pkgutil.walk_packages(package.__path__, prefix=package.__name__ + ".")]
    return sorted(found)


MODULES = package_modules()


def test_the_modules_are_found():
    assert {"quatbook", "quatbook.complex_plane", "quatbook.plots.style"} | MUST_HAVE_EXAMPLES <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    """doctest finds the module's examples (where it has some) and every one of them passes."""
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    report = []
    for test in finder.find(module, name):  # the module's own objects: an imported name runs where it is defined
        runner.run(test, out=report.append)
    results = runner.summarize(verbose=False)
    if name in MUST_HAVE_EXAMPLES:
        assert results.attempted > 0, f"{name} has no docstring examples any more"
    assert results.failed == 0, "".join(report)

