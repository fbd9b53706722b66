"""The core's formulas in JavaScript, compiled from their Python source: no second copy by hand.

The explorables compute in the page (the HTML book has no kernel) with the very functions of
:mod:`quatbook.formulas` that the chapters' proofs run on. PScript compiles that module's source,
unchanged, to JavaScript; ``namespace.js`` supplies the namespace ``f`` of elementary functions
(``Math.sqrt``, ``Math.atan2`` …), the JavaScript twin of :class:`quatbook.kinds.Float`.

Why PScript, not Transcrypt (both were tried on this module): PScript compiles it in 0.04 s to plain
functions with four small helpers (``_pyfunc_op_add`` …), 35 kB without the docstrings; Transcrypt
takes 0.45 s, writes 24 kB but needs its 69 kB runtime, and its output is a tree of modules to
serve. ``tests/test_formulas_in_javascript.py`` runs the compiled module in Node and compares every
formula with Python's on 10 000 random inputs and the edges.

In JavaScript a formula is called as in Python, with ``f`` first, and returns an array::

    const [s, x, y, z] = axis_angle_quaternion(f, 0, 0, 1, Math.PI / 2);
"""

from __future__ import annotations

import functools
import inspect
import json
from importlib import resources

from pscript import py2js

from .. import formulas

#: The formulas, in the order of quatbook.formulas: the names the compiled module defines.
FORMULA_NAMES = tuple(name for name, value in vars(formulas).items()
                      if inspect.isfunction(value) and value.__module__ == formulas.__name__)


def _read(name: str) -> str:
    return resources.files(__package__).joinpath(name).read_text(encoding="utf-8")


@functools.lru_cache(maxsize=None)
def formulas_script() -> str:
    """``namespace.js`` and every formula of :mod:`quatbook.formulas`, compiled: declarations, no exports.

    The explorables put their own code after it (:func:`explorable_module`).
    """
    compiled = py2js(inspect.getsource(formulas), docstrings=False)
    return f"{_read('namespace.js')}\n// quatbook.formulas, compiled by PScript\n{compiled}\n"


def formulas_module() -> str:
    """The formulas as an ES module that exports ``f`` and every formula by name (for Node and tests)."""
    return f"{formulas_script()}export {{ f, {', '.join(FORMULA_NAMES)} }};\n"


def explorable_module(figure: str, constants: dict | None = None, parts: tuple[str, ...] = ()) -> str:
    """The ES module of one explorable: the formulas, the shared runtime and the figure's own file.

    ``figure`` names a file beside this module (``complex_operations`` for ``complex_operations.js``);
    ``constants`` are declared before it (``{"LIMIT": 5}`` gives ``const LIMIT = 5;``), so that a
    number the Python class checks against (the picture's extent) is written in one place.
    ``parts`` are files that figures share (``gimbal_rings`` for chapter 8's two), put before it.
    The module's default export is anywidget's ``{ render }``, which runs the same in a notebook
    (anywidget's model, synced with the kernel) and in the HTML book (the page's model, no kernel).
    """
    declared = "".join(f"const {name} = {json.dumps(value)};\n" for name, value in (constants or {}).items())
    shared = "".join(_read(part + ".js") + "\n" for part in parts)
    return f"{formulas_script()}\n{_read('runtime.js')}\n{declared}{shared}{_read(figure + '.js')}"
