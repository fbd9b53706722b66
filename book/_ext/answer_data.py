"""A submission's answers as plain data: written in the student's kernel, read by the grader.

The grader never runs a line of the student's code, and never unpickles or evaluates anything
that the student's kernel wrote. :func:`answers_as_data` runs in the kernel (the grader sends
its source there, after the submission's own cells) and turns each answer into JSON: numbers,
lists, tuples, numpy arrays, quatbook's ``Quaternion`` and ``ComplexNumber``, and sympy
expressions as trees of named operations. :func:`read_answer` builds the values again in the
grader, from a fixed list of types and sympy functions; anything else is refused with a reason.

What the kernel sends is only data: a forged value is an answer like any other, and is graded as one.
"""

from __future__ import annotations

import ast
import inspect
import math
import re

import numpy as np
import sympy

#: What one answer may hold, at most: array entries, nodes of a sympy tree, nesting, digits of an integer.
MOST_ITEMS = 100_000
MOST_DEPTH = 40
MOST_DIGITS = 400


class UnreadableAnswer(ValueError):
    """An answer that the grader cannot read as data; the message says why (it goes into the report)."""


# ------------------------------------------------------------------ in the student's kernel
def answers_as_data(namespace: dict, names: list[str]) -> dict:
    """Each of ``names`` found in ``namespace`` (the kernel's globals), as JSON-ready data.

    This function runs in the student's kernel: it uses only the standard library, and numpy and
    sympy if the kernel has imported them. Its source is sent there as it is (``ENCODER``).
    """
    import math as _math
    import sys as _sys

    numpy, sympy = _sys.modules.get("numpy"), _sys.modules.get("sympy")

    def number(x):
        return x if _math.isfinite(x) else {"float": repr(x)}

    def tree(expr):  # a sympy expression as named operations, down to numbers and symbols
        if expr.is_Symbol:
            return {"symbol": expr.name, "assumptions": dict(expr.assumptions0)}
        if expr.is_Integer:
            return {"integer": str(expr)}
        if expr.is_Rational:
            return {"rational": [str(expr.p), str(expr.q)]}
        if expr.is_Float:
            return {"sympy_float": str(expr), "precision": expr._prec}
        if not expr.args:
            return {"constant": type(expr).__name__}
        return {"apply": type(expr).__name__, "args": [tree(a) for a in expr.args]}

    def data(value):
        kind = type(value)
        where = f"{kind.__module__}.{kind.__qualname__}"
        if value is None or value is Ellipsis or kind in (bool, str):
            return {"ellipsis": True} if value is Ellipsis else value
        if kind is int:
            return {"int": str(value)}
        if kind is float:
            return number(value)
        if kind is complex:
            return {"complex": [number(value.real), number(value.imag)]}
        if kind in (list, tuple):
            return {kind.__name__: [data(v) for v in value]}
        if where.startswith("quatbook.") and kind.__name__ == "Quaternion":
            return {"quaternion": data(value.as_array())}
        if where.startswith("quatbook.") and kind.__name__ == "ComplexNumber":
            return {"complex_number": [data(value.re), data(value.im)]}
        if numpy is not None and isinstance(value, numpy.ndarray):
            return {"array": [data(v) for v in value.ravel().tolist()] if value.dtype != object
                    else [data(v) for v in value.ravel()], "dtype": value.dtype.str, "shape": list(value.shape)}
        if numpy is not None and isinstance(value, numpy.generic):
            return {"scalar": data(value.item()), "dtype": value.dtype.str}
        if sympy is not None and isinstance(value, sympy.MatrixBase):
            return {"matrix": [[tree(sympy.sympify(e)) for e in row] for row in value.tolist()]}
        if sympy is not None and isinstance(value, sympy.Basic):
            return {"sympy": tree(value)}
        return {"unreadable": where}

    found = {}
    for name in names:
        if name in namespace:
            try:
                found[name] = data(namespace[name])
            except Exception as error:  # noqa: BLE001 - a value that breaks the encoder is reported, not raised
                found[name] = {"not_sent": f"{type(error).__name__}: {error}"[:300]}
    return found


#: The source sent to the kernel: :func:`answers_as_data` itself.
ENCODER = inspect.getsource(answers_as_data)


# ------------------------------------------------------------------------------ in the grader
#: The arrays the grader reads: these dtypes exactly (no fields, no sub-arrays, no strings).
_DTYPES = {np.dtype(name).str: np.dtype(name) for name in (
    "bool", "int8", "int16", "int32", "int64", "uint8", "uint16", "uint32", "uint64", "float16", "float32", "float64",
    "complex64", "complex128")} | {"|O": object}
_SYMPY_OPERATIONS = {name: getattr(sympy, name) for name in (
    "Add", "Mul", "Pow", "sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "atan2", "acot",
    "sinh", "cosh", "tanh", "asinh", "acosh", "atanh", "exp", "log", "Abs", "sign", "re", "im", "conjugate",
    "arg", "floor", "ceiling", "Min", "Max", "Tuple")}
_SYMPY_CONSTANTS = {name: getattr(sympy.S, name) for name in (
    "Pi", "Exp1", "ImaginaryUnit", "Infinity", "NegativeInfinity", "ComplexInfinity", "NaN", "Zero", "One",
    "NegativeOne", "Half", "EulerGamma", "GoldenRatio", "BooleanTrue", "BooleanFalse")}
_SYMPY_ASSUMPTIONS = {"real", "positive", "negative", "nonnegative", "nonpositive", "integer", "rational",
                      "complex", "commutative", "finite", "zero", "nonzero", "imaginary", "extended_real"}


def _integer(text, where: str) -> int:
    if not isinstance(text, str) or not re.fullmatch(r"-?\d{1,%d}" % MOST_DIGITS, text):
        raise UnreadableAnswer(f"{where}: an integer with at most {MOST_DIGITS} digits was expected")
    return int(text)


def _float(value, where: str) -> float:
    if isinstance(value, dict) and set(value) == {"float"} and value["float"] in ("nan", "inf", "-inf"):
        return float(value["float"])
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    raise UnreadableAnswer(f"{where}: a number was expected")


class _Reader:
    """Builds one answer from its data, counting what it builds against :data:`MOST_ITEMS`."""

    def __init__(self):
        self.items = 0

    def _count(self, depth: int, n: int = 1):
        self.items += n
        if self.items > MOST_ITEMS or depth > MOST_DEPTH:
            raise UnreadableAnswer(f"the answer is larger than the grader reads ({MOST_ITEMS} entries, "
                                   f"{MOST_DEPTH} levels deep)")

    def value(self, data, depth: int = 0):
        self._count(depth)
        if data is None or isinstance(data, (bool, str)):
            return data
        if isinstance(data, float):
            return data
        if isinstance(data, int):
            return data
        if not isinstance(data, dict) or len(data) == 0:
            raise UnreadableAnswer("the answer's data has an unknown form")
        key = next(iter(data))
        if key == "ellipsis":
            return ...
        if key == "float":
            return _float(data, "a number")
        if key == "int":
            return _integer(data["int"], "an integer")
        if key == "complex":
            real, imag = self._pair(data["complex"])
            return complex(_float(real, "a complex number"), _float(imag, "a complex number"))
        if key in ("list", "tuple"):
            items = self._sequence(data[key], depth)
            return items if key == "list" else tuple(items)
        if key == "array":
            return self._array(data, depth)
        if key == "scalar":
            kind = self._dtype(data.get("dtype"))
            return np.array(self.value(data["scalar"], depth + 1), dtype=kind)[()]
        if key == "quaternion":
            from quatbook import Quaternion
            return Quaternion.from_array(self.value(data["quaternion"], depth + 1))
        if key == "complex_number":
            from quatbook.complex_plane import ComplexNumber
            return ComplexNumber(*(self.value(part, depth + 1) for part in self._pair(data["complex_number"])))
        if key == "sympy":
            return self._tree(data["sympy"], depth + 1)
        if key == "matrix":
            rows = self._sequence(data["matrix"], depth, lambda row, d: [self._tree(e, d + 1) for e in self._list(row)])
            return sympy.Matrix(rows)
        if key == "unreadable":
            raise UnreadableAnswer(f"the answer is a {str(data['unreadable'])[:120]}, which the grader does not read: "
                                   "give numbers, a list, a numpy array, a Quaternion or a sympy expression")
        if key == "not_sent":
            raise UnreadableAnswer(f"the answer could not be sent from the kernel ({str(data['not_sent'])[:200]})")
        raise UnreadableAnswer(f"the answer's data has an unknown form ({key[:40]!r})")

    @staticmethod
    def _list(data):
        if not isinstance(data, list):
            raise UnreadableAnswer("the answer's data has an unknown form (a list was expected)")
        return data

    def _pair(self, data):
        if not isinstance(data, list) or len(data) != 2:
            raise UnreadableAnswer("the answer's data has an unknown form (a pair was expected)")
        return data

    def _sequence(self, data, depth: int, item=None):
        item = item or self.value
        return [item(entry, depth + 1) for entry in self._list(data)]

    @staticmethod
    def _dtype(text):
        if not isinstance(text, str) or text not in _DTYPES:
            raise UnreadableAnswer(f"an array of {str(text)[:20]!r}, which the grader does not read")
        return _DTYPES[text]

    def _array(self, data, depth: int):
        kind = self._dtype(data.get("dtype"))
        shape = self._list(data.get("shape"))
        if not all(isinstance(n, int) and not isinstance(n, bool) and 0 <= n <= MOST_ITEMS for n in shape):
            raise UnreadableAnswer("an array with an unreadable shape")
        entries = self._list(data["array"])
        if math.prod(shape) != len(entries):
            raise UnreadableAnswer("an array whose entries do not fill its shape")
        self._count(depth, len(entries))
        values = [self.value(entry, depth + 1) for entry in entries]
        built = np.empty(len(values), dtype=kind)
        built[:] = values if kind is not object else np.array(values + [None], dtype=object)[:-1]
        return built.reshape(shape)

    def _tree(self, data, depth: int):
        """A sympy expression from its tree, built only from the operations and constants above."""
        self._count(depth)
        if not isinstance(data, dict) or not data:
            raise UnreadableAnswer("a sympy expression with an unknown form")
        if "symbol" in data:
            name, assumptions = data["symbol"], data.get("assumptions", {})
            if not isinstance(name, str) or len(name) > 50 or not isinstance(assumptions, dict):
                raise UnreadableAnswer("a sympy symbol with an unreadable name")
            kept = {k: v for k, v in assumptions.items() if k in _SYMPY_ASSUMPTIONS and isinstance(v, bool)}
            return sympy.Symbol(name, **kept)
        if "integer" in data:
            return sympy.Integer(_integer(data["integer"], "a sympy integer"))
        if "rational" in data:
            p, q = (_integer(n, "a sympy fraction") for n in self._pair(data["rational"]))
            if q == 0:
                raise UnreadableAnswer("a sympy fraction with the denominator 0")
            return sympy.Rational(p, q)
        if "sympy_float" in data:
            text, precision = data["sympy_float"], data.get("precision", 53)
            if (not isinstance(text, str) or not re.fullmatch(r"-?[\d.]{1,%d}(e-?\d{1,5})?" % MOST_DIGITS, text)
                    or not isinstance(precision, int) or not 1 <= precision <= 4 * MOST_DIGITS):
                raise UnreadableAnswer("a sympy float that the grader does not read")
            return sympy.Float(text, precision=precision)
        if "constant" in data:
            if data["constant"] not in _SYMPY_CONSTANTS:
                raise UnreadableAnswer(f"a sympy expression with {str(data['constant'])[:40]}, which the grader does not read")
            return _SYMPY_CONSTANTS[data["constant"]]
        operation = data.get("apply")
        if operation not in _SYMPY_OPERATIONS:
            raise UnreadableAnswer(f"a sympy expression with {str(operation)[:40]}, which the grader does not read")
        args = [self._tree(a, depth + 1) for a in self._list(data.get("args"))]
        if operation == "Pow" and len(args) == 2 and args[1].is_Integer and abs(int(args[1])) > 1000:
            raise UnreadableAnswer("a sympy power with an exponent over 1000")
        if operation == "Tuple":
            return _SYMPY_OPERATIONS[operation](*args)
        return _SYMPY_OPERATIONS[operation](*args, evaluate=False)


def read_answer(data):
    """The answer that ``data`` (one entry of :func:`answers_as_data`) describes.

    Raises
    ------
    UnreadableAnswer
        If the data is not of a form the grader reads, or is too large.
    """
    try:
        return _Reader().value(data)
    except UnreadableAnswer:
        raise
    except (ValueError, TypeError, OverflowError, RecursionError, KeyError, AttributeError, MemoryError) as error:
        raise UnreadableAnswer(f"the grader could not read the answer ({type(error).__name__}: {str(error)[:200]})") from None


#: A text answer reaches the checker only if it is a word or an arithmetic expression (sympy reads
#: text with Python's eval, so nothing else may reach it): names without ``_``, numbers, + − * / ^ **,
#: brackets and commas, and calls of the functions below.
_TEXT_CALLS = {"sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "atan2", "acot", "sinh", "cosh",
               "tanh", "exp", "log", "ln", "sqrt", "cbrt", "Abs", "abs", "sign", "re", "im", "conjugate", "arg",
               "Rational", "floor", "ceiling"}


def is_safe_text(text: str) -> bool:
    """True if ``text`` is safe to hand to sympy: a word, or arithmetic on names, numbers and the functions above."""
    if len(text) > 2000:
        return False
    try:
        tree = ast.parse(text.replace("^", "**"), mode="eval")
    except (SyntaxError, ValueError):
        return False
    allowed = (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow, ast.USub,
               ast.UAdd, ast.Tuple, ast.List, ast.Load, ast.Call, ast.Name, ast.Constant)
    for node in ast.walk(tree):
        if not isinstance(node, allowed):
            return False
        if isinstance(node, ast.Name) and not re.fullmatch(r"[A-Za-z][A-Za-z0-9]{0,30}", node.id):
            return False
        if isinstance(node, ast.Constant) and (isinstance(node.value, (str, bytes)) or node.value is Ellipsis):
            return False
        if isinstance(node, ast.Call) and (not isinstance(node.func, ast.Name) or node.func.id not in _TEXT_CALLS
                                           or node.keywords):
            return False
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow) and not _small_exponent(node.right):
            return False
    return True


def _small_exponent(node) -> bool:
    """An exponent sympy can use at once: a name, a number up to 1000, its negative, or a fraction of numbers."""
    if isinstance(node, ast.UnaryOp):
        return _small_exponent(node.operand)
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div):
        return _small_exponent(node.left) and _small_exponent(node.right)
    if isinstance(node, ast.Constant):
        return isinstance(node.value, (int, float)) and abs(node.value) <= 1000
    return isinstance(node, ast.Name)


def texts_in(value):
    """Every str inside an answer (in lists, tuples and object arrays)."""
    if isinstance(value, str):
        yield value
    elif isinstance(value, (list, tuple)):
        for item in value:
            yield from texts_in(item)
    elif isinstance(value, np.ndarray) and value.dtype == object:
        for item in value.ravel():
            yield from texts_in(item)
