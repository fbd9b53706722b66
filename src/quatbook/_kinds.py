"""The two kinds of value the core computes with, decided once, where a value enters.

* **numeric**: floating-point numbers. float64 by default; float32 is kept end to end
  when every numpy float argument is float32 (plain Python numbers, lists of them and
  integer arrays adapt; a float64 array or a float64 quaternion makes the result float64,
  as in numpy). Python ints, numpy ints and bools are turned into floats before any arithmetic. A single float64 quaternion is held as four plain
  Python floats (the kind :data:`FLOAT`), so one quaternion costs no numpy call;
  anything with a batch shape, or float32, is held as numpy arrays (:data:`ARRAY`).
* **exact**: sympy expressions (:data:`EXACT`), alone or in object arrays for a batch.

Anything else (complex numbers, strings, None, other objects) is refused with a
``TypeError`` that names the argument; NaN and infinity with a ``ValueError``.

**Mixing the kinds.** Whole numbers are exact in both worlds: an int, or a float
that is a whole number (``1.0``, ``-2.0``), becomes a sympy ``Integer`` when it meets
an exact value, so ``quatbook.I * q`` works for a symbolic ``q``. Any other float
meeting an exact value is refused with a ``TypeError``: it would put rounding
error into a result that claims to be exact. Write ``sympy.Rational(1, 2)`` (or, if
floats are what you want, ``sympy.Float(0.5)``) instead.

Each kind is a namespace of the elementary functions (``sqrt``, ``atan2``, ``where`` …)
that the formulas in :mod:`quatbook.quaternion`, :mod:`quatbook.rotation` and
:mod:`quatbook.interpolation` call, so one formula serves all three kinds.
"""

from __future__ import annotations

import functools
import math
import numbers

import numpy as np
import sympy

#: Squared norms inside [TINY, HUGE] can be formed from unscaled components without
#: overflow or harmful underflow; outside it the components are first divided by the
#: largest of them (a scaled norm), so that any finite input from 1e-300 to 1e300 works.
TINY, HUGE = 16 * np.finfo(np.float64).tiny, 1 / (16 * np.finfo(np.float64).tiny)
_TINY32, _HUGE32 = 16 * np.finfo(np.float32).tiny, 1 / (16 * np.finfo(np.float32).tiny)


def in_safe_range(n2) -> bool:
    """True when every squared norm in ``n2`` lies where unscaled formulas are accurate."""
    if isinstance(n2, float):
        return TINY <= n2 <= HUGE
    if n2.size == 0:
        return True
    lo, hi = (_TINY32, _HUGE32) if n2.dtype == np.float32 else (TINY, HUGE)
    return bool(lo <= n2.min() and n2.max() <= hi)

_BAD_TYPE = (
    "{what} must be a real number, an array of real numbers or a sympy expression; "
    "got {got}."
)


def _describe(value) -> str:
    text = repr(value)
    if len(text) > 40:
        text = text[:37] + "..."
    return f"{type(value).__name__} {text}"


class _Float:
    """A single float64 quaternion as plain Python floats: the fast path (the math module)."""

    name = "float"
    exact = False
    sqrt, sin, cos, exp, log, atan2, hypot = math.sqrt, math.sin, math.cos, math.exp, math.log, math.atan2, math.hypot
    pi = math.pi

    @staticmethod
    def where(condition, a, b):
        return a if condition else b

    @staticmethod
    def sinc(x):
        """sin x / x, equal to 1 at x = 0."""
        return math.sin(x) / x if x else 1.0

    @staticmethod
    def largest(*values):
        return max(abs(v) for v in values)

    @staticmethod
    def decide(condition, why: str):
        return bool(condition)

    @staticmethod
    def is_zero(value):
        return value == 0

    @staticmethod
    def indicator(condition):
        """1.0 where the condition holds, else 0.0: a number to compute with."""
        return 1.0 if condition else 0.0

    @staticmethod
    def sign(value, why: str = ""):
        """−1 where value < 0 (or is −0.0), else +1."""
        return math.copysign(1.0, value)

    @staticmethod
    def nonnegative(value):
        """max(value, 0): for a difference that is ≥ 0 in exact arithmetic but may round below 0."""
        return value if value > 0 else 0.0


class _Array:
    """Numbers in numpy arrays (float64 or float32): batches, and float32 single values."""

    name = "array"
    exact = False
    sqrt, sin, cos, exp, log, atan2 = np.sqrt, np.sin, np.cos, np.exp, np.log, np.arctan2
    pi = math.pi
    where = staticmethod(np.where)

    @staticmethod
    def hypot(*values):
        """√(a² + b² + …) without overflow or underflow."""
        return functools.reduce(np.hypot, values)

    @staticmethod
    def is_zero(value):
        return value == 0

    @staticmethod
    def indicator(condition):
        """1 where the condition holds, else 0 (a bool array: numpy computes with it without changing the float type)."""
        return condition

    @staticmethod
    def sign(value, why: str = ""):
        """−1 where value < 0 (or is −0.0), else +1, of value's own float type."""
        return np.copysign(1, value)

    @staticmethod
    def nonnegative(value):
        """max(value, 0): for a difference that is ≥ 0 in exact arithmetic but may round below 0."""
        return np.maximum(value, 0)

    @staticmethod
    def sinc(x):
        """sin x / x, equal to 1 at x = 0 (numpy's sinc is sin(πx)/(πx))."""
        return np.sinc(x / np.pi)

    @staticmethod
    def largest(*values):
        return np.maximum.reduce([np.abs(v) for v in values])

    @staticmethod
    def decide(condition, why: str):
        return condition


def _each(function):
    """Apply a sympy function to an expression, or to each entry of an object array."""
    vectorized = np.vectorize(function, otypes=[object])

    def apply(*args):
        if any(isinstance(a, np.ndarray) for a in args):
            return vectorized(*args)
        return function(*args)

    return apply


def _decide_one(condition, why):
    """The truth of a sympy condition, or a TypeError when the symbols leave it open."""
    if isinstance(condition, (bool, np.bool_)):
        return bool(condition)
    truth = condition if isinstance(condition, sympy.logic.boolalg.BooleanAtom) else sympy.simplify(condition)
    if truth is sympy.true:
        return True
    if truth is sympy.false:
        return False
    raise TypeError(f"{why}: {condition} cannot be decided for these symbols.")


class _Exact:
    """sympy expressions: exact numbers and symbols, alone or in object arrays."""

    name = "exact"
    exact = True
    sqrt, sin, cos, exp, log, atan2, acos = (
        staticmethod(_each(g)) for g in (sympy.sqrt, sympy.sin, sympy.cos, sympy.exp, sympy.log, sympy.atan2, sympy.acos)
    )
    sinc = staticmethod(_each(lambda x: sympy.Integer(1) if x.is_zero is True else sympy.sin(x) / x))
    pi = sympy.pi

    @staticmethod
    def hypot(*values):
        return _Exact.sqrt(sum(v * v for v in values))

    @staticmethod
    def is_zero(value):
        """True where ``value`` is provably zero; an expression sympy cannot decide counts as non-zero."""
        if isinstance(value, np.ndarray):
            return np.vectorize(lambda v: v.is_zero is True, otypes=[bool])(value)
        return value.is_zero is True

    @staticmethod
    def sign(value, why: str = ""):
        """−1 where value < 0, else +1; a TypeError (saying ``why``) where the symbols leave it open."""
        negative = _Exact.decide(value < 0, why)
        if isinstance(negative, np.ndarray):
            return np.where(negative, sympy.Integer(-1), sympy.Integer(1)).astype(object)
        return sympy.Integer(-1) if negative else sympy.Integer(1)

    @staticmethod
    def indicator(condition):
        """sympy 1 where the condition holds, else 0 (sympy does not compute with Python bools)."""
        if isinstance(condition, np.ndarray):
            return np.vectorize(lambda c: sympy.Integer(int(c)), otypes=[object])(condition)
        return sympy.Integer(int(condition))

    @staticmethod
    def largest(*values):
        return sympy.Integer(1)  # scaling is for floating point only: exactly, it changes nothing

    @staticmethod
    def decide(condition, why: str):
        if isinstance(condition, np.ndarray):
            return np.vectorize(lambda c: _decide_one(c, why), otypes=[bool])(condition)
        return _decide_one(condition, why)

    @staticmethod
    def where(condition, a, b):
        condition = _Exact.decide(condition, "the branch cannot be chosen")
        if isinstance(condition, np.ndarray) and condition.ndim:
            shape = np.broadcast_shapes(condition.shape, np.shape(a), np.shape(b))
            out = np.empty(shape, dtype=object)
            out[...] = np.where(condition, np.asarray(a, dtype=object), np.asarray(b, dtype=object))
            return out
        return a if condition else b


FLOAT, ARRAY, EXACT = _Float(), _Array(), _Exact()

_EXACT_BAD = (sympy.nan, sympy.oo, -sympy.oo, sympy.zoo)


# ----------------------------------------------------------------- reading one value
def _exact_scalar(value, what: str):
    """A sympy expression from a sympy value, an int or a whole-number float; refuse the rest."""
    if isinstance(value, sympy.Basic):
        if not isinstance(value, sympy.Expr):
            raise TypeError(_BAD_TYPE.format(what=what, got=_describe(value)))
        if value.has(*_EXACT_BAD):
            raise ValueError(f"{what} is {value}: it must be finite.")
        if value.is_extended_real is False:
            raise TypeError(f"{what} is {value}, which is not real: quaternion components are real numbers.")
        return value
    if isinstance(value, (bool, np.bool_, numbers.Integral)):
        return sympy.Integer(int(value))
    if isinstance(value, (float, np.floating)):
        if math.isfinite(value) and float(value).is_integer():
            return sympy.Integer(int(value))
        raise TypeError(
            f"{what} is the float {value!r}, mixed with exact sympy values: that would put rounding "
            "error into an exact result. Write it exactly (e.g. sympy.Rational(1, 2)), or as "
            "sympy.Float if floats are what you want, or pass only numbers."
        )
    raise TypeError(_BAD_TYPE.format(what=what, got=_describe(value)))


def exact(value, what: str):
    """``value`` as a sympy expression, or an object array of them (see the mixing rule above)."""
    if isinstance(value, np.ndarray) and value.ndim:
        out = np.empty(value.shape, dtype=object)
        for index, entry in np.ndenumerate(value):
            out[index] = _exact_scalar(entry, f"{what} at index {index}")
        return out
    if isinstance(value, np.ndarray):
        value = value[()]
    return _exact_scalar(value, what)


def _array(value, what: str) -> np.ndarray:
    """A numpy array of ``value``, refusing what is not real numbers (but letting sympy through as objects)."""
    if value is None or isinstance(value, (str, bytes)):
        raise TypeError(_BAD_TYPE.format(what=what, got=_describe(value)))
    if isinstance(value, np.ma.MaskedArray):
        raise TypeError(f"{what} is a masked array, whose mask quatbook would ignore: fill it (.filled()) "
                        "or drop the masked entries (.compressed()) first.")
    try:
        array = np.asarray(value)
    except (ValueError, TypeError) as error:  # ragged lists
        raise TypeError(_BAD_TYPE.format(what=what, got=_describe(value))) from error
    if array.dtype.kind not in "biufO":
        raise TypeError(_BAD_TYPE.format(what=what, got=_describe(value)))
    if array.dtype.kind == "O":
        for entry in array.flat:
            if not isinstance(entry, (sympy.Basic, numbers.Real, np.number, np.bool_)) or isinstance(entry, complex):
                raise TypeError(_BAD_TYPE.format(what=what, got=_describe(entry)))
    return array


def _is_numpy(value) -> bool:
    """True for numpy arrays and numpy scalars, whose float type counts; plain Python numbers, lists
    of them, and numpy float64 scalars (a subclass of Python's float) adapt to the others."""
    return isinstance(value, np.ndarray) or (isinstance(value, np.generic) and not isinstance(value, float))


def _has_exact(array) -> bool:
    return array.dtype == object and any(isinstance(e, sympy.Basic) for e in array.flat)


def is_exact(*values) -> bool:
    """True when any value is a sympy expression (or an object array holding one)."""
    return any(isinstance(v, sympy.Basic) or (isinstance(v, np.ndarray) and _has_exact(v)) for v in values)


def kind_of(*values):
    """EXACT if any value is exact, else ARRAY (whose numpy functions take plain numbers too)."""
    return EXACT if is_exact(*values) else ARRAY


def first_bad(array) -> tuple | None:
    """The index of the first NaN or infinity in ``array``, or None when all entries are finite."""
    with np.errstate(over="ignore", invalid="ignore"):  # a sum that overflows is looked at closer below
        total = array.sum() if array.ndim else array
    if np.isfinite(total):
        return None  # a sum is finite only if every entry is (it may overflow: then look closer)
    bad = np.argwhere(~np.isfinite(array))
    return tuple(int(i) for i in bad[0]) if len(bad) else None


def require_finite_array(array, what: str) -> None:
    """Raise ``ValueError`` naming ``what`` and the first index where ``array`` is NaN or infinite."""
    index = first_bad(array)
    if index is not None:
        where = f" at index {index}" if array.ndim else ""
        raise ValueError(f"{what} is {array[index]}{where}: it must be a finite number.")


def arguments(*named, dtype=None, copy=False):
    """Read several arguments at once, decide their common kind, and convert them to it.

    Parameters
    ----------
    named : pairs ``(value, what)``
        Each value (number, array_like or sympy expression) with the words that name it in errors.

    Returns
    -------
    kind, values
        The kind (:data:`FLOAT`, :data:`ARRAY` or :data:`EXACT`) and the converted values:
        Python floats for FLOAT, float arrays for ARRAY, sympy expressions (or object arrays)
        for EXACT. The values are not broadcast against each other. With ``copy``, float
        arrays are always new arrays (for values that will be kept, like a quaternion's
        components); otherwise an array that already has the right dtype is used as it is.
    """
    if all(type(v) in (float, int) for v, _ in named):  # the fast path: plain numbers
        values = []
        for v, what in named:
            try:
                v = float(v)
            except OverflowError:  # an int beyond the largest float
                raise ValueError(f"{what} is an int of {len(str(abs(v)))} digits, beyond the largest float (1.8e308).") from None
            if not math.isfinite(v):
                raise ValueError(f"{what} is {v}: it must be a finite number.")
            values.append(v)
        return FLOAT, values
    arrays = [
        v if isinstance(v, sympy.Basic) else _array(v, what) for v, what in named
    ]
    if any(isinstance(a, sympy.Basic) or _has_exact(a) for a in arrays):
        return EXACT, [exact(a, what) for a, (_, what) in zip(arrays, named)]
    # Numbers: float32 survives only if every float array is float32 (plain Python numbers are weak).
    if dtype is None:
        floats = [a.dtype for a, (v, _) in zip(arrays, named) if a.dtype.kind == "f" and _is_numpy(v)]
        dtype = np.float32 if floats and all(d == np.float32 for d in floats) else np.float64
    values = []
    for a, (_, what) in zip(arrays, named):
        a = a.astype(dtype, copy=copy)
        require_finite_array(a, what)
        values.append(a)
    if dtype == np.float64 and all(a.ndim == 0 for a in values):
        return FLOAT, [float(a) for a in values]
    return ARRAY, values


def plain_floats(value, size: int):
    """``value`` as a list of ``size`` Python floats when it is a plain list or tuple of numbers
    (np.float64 counts: it is a float), or a float64 array of shape (size,); None otherwise
    (then the general path decides). NaN and infinity are left for the caller to check."""
    kind = type(value)
    if kind is list or kind is tuple:
        if len(value) != size:
            return None
        out = []
        for v in value:
            if isinstance(v, float):
                out.append(float(v))
            elif type(v) is int and abs(v) < 2**1000:  # a larger int is named by the general path
                out.append(float(v))
            else:
                return None
        return out
    if kind is np.ndarray and value.shape == (size,) and value.dtype == np.float64:
        return value.tolist()
    return None


def named_components(value, size: int, what: str) -> list:
    """``(component, name)`` pairs of an array_like ``[..., size]``, named "what: x" and so on, for :func:`arguments`."""
    letters = "sxyz" if size == 4 else "xyz"
    return [(c, f"{what}: {letter}") for c, letter in zip(last_axis(value, size, what), letters)]


def whole_number(value, what: str) -> int:
    """``value`` as an int ≥ 0 (a count, a size, a seed); a TypeError or ValueError naming ``what`` otherwise."""
    if isinstance(value, (float, np.floating)) and not math.isfinite(value):
        raise ValueError(f"{what} is {value}: it must be a whole number ≥ 0.")
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{what} must be an int ≥ 0; got {_describe(value)}.")
    if value < 0:
        raise ValueError(f"{what} is {value}: it must not be negative.")
    return int(value)


def tolerance(atol, what: str = "atol") -> float:
    """``atol`` as a float, refused unless it is a finite number ≥ 0."""
    if isinstance(atol, (bool, np.bool_)) or not isinstance(atol, (numbers.Real, np.floating, np.integer)):
        raise TypeError(f"{what} must be a number (a tolerance); got {_describe(atol)}.")
    if not (math.isfinite(atol) and atol >= 0):
        raise ValueError(f"{what} is {atol}: a tolerance must be a finite number ≥ 0.")
    return float(atol)


def last_axis(value, size: int, what: str):
    """Split an array_like whose last axis has ``size`` entries into ``size`` components.

    Raises ``ValueError`` for a wrong last axis and ``TypeError`` for values that are not real numbers.
    """
    if isinstance(value, (list, tuple)) and len(value) == size and all(type(v) in (float, int) for v in value):
        return list(value)  # the fast path: a plain list of numbers
    array = _array(value, what)
    if array.ndim == 0 or array.shape[-1] != size:
        raise ValueError(
            f"{what} must have shape (..., {size}), with the {size} components on the last axis; "
            f"got shape {array.shape}."
        )
    return [array[..., n] for n in range(size)]
