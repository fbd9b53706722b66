"""The two kinds of value the core computes with, and the roads a formula takes for each.

* **numeric**: floating-point numbers. float64 by default; float32 is kept end to end
  when every numpy float argument is float32 (plain Python numbers, lists of them and
  integer arrays adapt; a float64 array or a float64 quaternion makes the result float64,
  as in numpy). Python ints, numpy ints and bools are turned into floats before any
  arithmetic. A single float64 value is held as plain Python floats (the kind :data:`FLOAT`),
  so one quaternion costs no numpy call; anything with a batch shape, or float32, is held
  as numpy arrays (:data:`ARRAY`).
* **exact**: sympy expressions (:data:`EXACT`), alone or in object arrays for a batch.

Anything else (complex numbers, strings, None, other objects) is refused with a
``TypeError`` that names the argument; NaN and infinity with a ``ValueError``.

**Mixing the kinds.** Whole numbers are exact in both worlds: an int, or a float
that is a whole number (``1.0``, ``-2.0``), becomes a sympy ``Integer`` when it meets
an exact value, so ``quatbook.I * q`` works for a symbolic ``q``. Any other float
meeting an exact value is refused with a ``TypeError``: it would put rounding
error into a result that claims to be exact. Write ``sympy.Rational(1, 2)`` (or, if
floats are what you want, ``sympy.Float(0.5)``) instead.

**A kind is a namespace.** The formulas of :mod:`quatbook.formulas` are written once, with
``+ − × ÷`` and the elementary functions of the kind they are handed (``f.sqrt``,
``f.atan2``, ``f.where`` …), so one formula serves floats, arrays and sympy. Each kind also
knows its *road*: how to run a formula on its values (:meth:`Float.evaluate`: one call;
:meth:`Array.evaluate`: block by block, so that a formula's temporaries stay in the
processor's cache; :meth:`Exact.evaluate`: one call, no rounding to check).

**Tolerances follow the precision.** A default tolerance is a number of roundings of the
value's own float type (:func:`roundings`), or the square root of its epsilon where half the
digits is the honest limit of a comparison (:func:`half_the_digits`): 3.6e-15 and 1.5e-8 for
float64, 1.9e-6 and 3.5e-4 for float32.
"""

from __future__ import annotations

import functools
import math
import numbers
import operator

import numpy as np
import sympy

# ---------------------------------------------------------------------------------- precision
#: Squared norms inside [TINY, HUGE] can be formed from unscaled components without overflow
#: or harmful underflow; outside it, the boundary first multiplies the components by a power
#: of two (exactly), so that any finite input from 1e-300 to 1e300 works.
TINY, HUGE = 16 * np.finfo(np.float64).tiny, 1 / (16 * np.finfo(np.float64).tiny)
_RANGE = {np.dtype(np.float64): (TINY, HUGE),
          np.dtype(np.float32): (16 * np.finfo(np.float32).tiny, 1 / (16 * np.finfo(np.float32).tiny))}

#: How many roundings :func:`roundings` allows: what a few operations on values of size 1 lose.
ROUNDINGS = 16


@functools.lru_cache(maxsize=None)
def epsilon(dtype) -> float:
    """The machine epsilon of a float type: 2.2e-16 for float64, 1.2e-7 for float32 (float64's for exact values)."""
    dtype = np.dtype(dtype)
    return float(np.finfo(dtype if dtype.kind == "f" else np.float64).eps)


@functools.lru_cache(maxsize=None)
def roundings(dtype) -> float:
    """The tolerance of a value the core computes to rounding error: :data:`ROUNDINGS` epsilons of its type.

    3.6e-15 for float64, 1.9e-6 for float32. ``is_unit``, ``is_real`` and ``is_pure`` use it.
    """
    return ROUNDINGS * epsilon(dtype)


@functools.lru_cache(maxsize=None)
def half_the_digits(dtype) -> float:
    """The square root of the epsilon of a float type: 1.5e-8 for float64, 3.5e-4 for float32.

    The honest limit where a comparison loses half the digits: two quaternions computed by
    different roads (``isclose``), an angle read near gimbal lock (``to_euler``), a matrix that
    is a rotation only to its rounding (``from_matrix``).
    """
    return math.sqrt(epsilon(dtype))


# ---------------------------------------------------------------------------------- the kinds
class ElementError(ValueError):
    """An input element that the formulas cannot take (a zero where a direction is needed).

    Raised by the boundary's checks inside a road with the index of the element within the
    values the road was running on; :meth:`Array.evaluate` adds the block's offset, so the
    message names the element's place in the whole batch.
    """

    def __init__(self, message: str, flat_index=None):
        super().__init__(message)
        self.message, self.flat_index = message, flat_index


class Float:
    """A single float64 value as plain Python floats: the fast road (the math module, no numpy)."""

    name = "float"
    exact = False
    sqrt, sin, cos, exp, log, log1p, atan2 = math.sqrt, math.sin, math.cos, math.exp, math.log, math.log1p, math.atan2
    hypot, abs, pi = math.hypot, abs, math.pi
    dtype = np.dtype(np.float64)

    @staticmethod
    def where(condition, a, b):
        """a where the condition holds, else b."""
        return a if condition else b

    # The helpers below that are builtins (C functions, not Python ones) cost one call each on the fast road.
    #: True where the value is 0 (``not value`` for a float: 0.0 and −0.0 are false, NaN is not).
    is_zero = operator.not_
    #: −1 where value < 0 (or is −0.0), else +1: copysign(1, value).
    sign = functools.partial(math.copysign, 1.0)
    #: The sign σ with which x − σy avoids cancellation (see :func:`quatbook.formulas.perpendicular_part`).
    cancellation_sign = sign

    @staticmethod
    def largest(*values):
        """The largest |value|."""
        return max(map(abs, values))

    @staticmethod
    def nonnegative(value):
        """max(value, 0): for a difference that is ≥ 0 in exact arithmetic but may round below 0."""
        return value if value > 0 else 0.0

    @staticmethod
    def angle(x, y, r):
        """The angle of the point (x, y) (at the distance r from the origin): atan2(y, x)."""
        return math.atan2(y, x)

    @staticmethod
    def log_near_one(x, x_minus_1):
        """ln x, given x and x − 1 (formed without cancellation): log1p(x − 1) near 1, where ln x is small
        and log(x) would lose its digits, and log(x) elsewhere."""
        return math.log1p(x_minus_1) if 0.5 < x < 2 else math.log(x)

    @staticmethod
    def within(value, atol):
        """True where |value| ≤ atol."""
        return abs(value) <= atol

    @staticmethod
    def first_true(flag):
        """0 (the index of the one value) if the flag is set, else None."""
        return 0 if flag else None

    # ---------------------------------------------------------------- the road
    def evaluate(self, formula, columns, what):
        """Run the formula once on plain floats; an infinite result from finite input is an OverflowError."""
        try:
            results = formula(self, *columns)
        except ElementError as error:
            raise ValueError(error.message) from None
        except (OverflowError, ValueError):  # math's range and domain errors: an intermediate beyond the largest float
            raise OverflowError(f"{what} overflows: a value on the way is larger than the largest float (1.8e308).") from None
        total = sum(results)
        if total - total != 0:  # a finite sum has finite terms; inf − inf and NaN − NaN are NaN
            raise OverflowError(f"{what} overflows: the result is larger than the largest float (1.8e308).")
        return results

    @staticmethod
    def in_range(n2):
        return TINY <= n2 <= HUGE

    @staticmethod
    def scale_exponent(n2, *components):
        """``(k, zero)``: 2ᵏ times the components has its largest entry in [0.5, 1); ``zero`` is 0 (the
        index of the one value) when every component is zero (then k = 0), else None."""
        largest = max(map(abs, components))
        return (0, 0) if largest == 0 else (-math.frexp(largest)[1], None)

    @staticmethod
    def ldexp(value, k):
        """value · 2ᵏ, exactly."""
        return math.ldexp(value, k)

    @staticmethod
    def stack(components):
        return np.array(components)

    @staticmethod
    def scalar(value):
        return value

    @staticmethod
    def frozen(components) -> tuple:
        """The components as a tuple of floats (immutable as they are)."""
        return tuple(components)

    @staticmethod
    def refuse(message):
        """Nothing: numbers are what a numeric function needs (an exact value raises ``TypeError(message)``)."""

    @staticmethod
    def decide(condition, why=""):
        return bool(condition)

    @staticmethod
    def dtype_of(component):
        return np.dtype(np.float64)

    @staticmethod
    def matrix(entries, n):
        return np.array(entries).reshape(n, n)

    @staticmethod
    def all_zero(values) -> bool:
        return all(v == 0 for v in values)

    @staticmethod
    def zero_where(values):
        """True where every value is 0 (a bool for one value)."""
        return not any(values)


class Array:
    """Numbers in numpy arrays (float64 or float32): batches, and float32 single values."""

    name = "array"
    exact = False
    sqrt, sin, cos, exp, log, log1p, atan2 = np.sqrt, np.sin, np.cos, np.exp, np.log, np.log1p, np.arctan2
    abs, pi = np.abs, math.pi
    where = staticmethod(np.where)

    #: Large batches run :data:`BLOCK` elements at a time: 16000 float64 numbers are 125 KiB, so a formula's
    #: temporaries stay in the processor's cache, just under the 128 KiB above which the C library's malloc may
    #: hand out fresh pages from the operating system (slow) instead of reusing its own.
    BLOCK = 16000

    @classmethod
    def hypot(cls, *values):
        """√(a² + b² + …) without overflow or underflow: the square root of the sum of squares where that
        sum is in range (one rounding more than numpy's hypot, and many times faster), numpy's hypot elsewhere."""
        squares = values[0] * values[0]
        for v in values[1:]:
            squares = squares + v * v
        if cls.in_range(squares):
            return np.sqrt(squares)
        return functools.reduce(np.hypot, values)

    @staticmethod
    def is_zero(value):
        return value == 0

    @staticmethod
    def sign(value):
        """−1 where value < 0 (or is −0.0), else +1, of value's own float type."""
        return np.copysign(1, value)

    #: The sign σ with which x − σy avoids cancellation (see :func:`quatbook.formulas.perpendicular_part`).
    cancellation_sign = sign

    @staticmethod
    def largest(*values):
        """The largest |value|, element by element."""
        return functools.reduce(np.maximum, [np.abs(v) for v in values])

    @staticmethod
    def nonnegative(value):
        """max(value, 0): for a difference that is ≥ 0 in exact arithmetic but may round below 0."""
        return np.maximum(value, 0)

    @staticmethod
    def angle(x, y, r):
        """The angle of the point (x, y) (at the distance r from the origin): atan2(y, x)."""
        return np.arctan2(y, x)

    @staticmethod
    def log_near_one(x, x_minus_1):
        """ln x, given x and x − 1 (formed without cancellation): log1p(x − 1) near 1, log(x) elsewhere."""
        return np.where((0.5 < x) & (x < 2), np.log1p(x_minus_1), np.log(x))

    @staticmethod
    def within(value, atol):
        """True where |value| ≤ atol (a Python bool for a single value)."""
        close = np.abs(value) <= atol
        return bool(close) if np.ndim(close) == 0 else close

    @staticmethod
    def first_true(flags):
        """The flat index of the first set flag, or None."""
        flags = np.asarray(flags).reshape(-1)
        return int(np.argmax(flags)) if flags.any() else None

    # ---------------------------------------------------------------- the road
    def evaluate(self, formula, columns, what):
        """Run the formula on whole arrays, or, for a large batch, on consecutive blocks of :data:`BLOCK` elements.

        Written on whole arrays, a formula with thirty operations makes thirty passes over memory,
        each with a temporary as large as the batch; block by block its temporaries stay in the
        cache. The numbers are exactly those of one call on the whole batch. Returns the results
        as arrays of the batch shape; an infinite result is an OverflowError naming its index.
        """
        shape = np.broadcast_shapes(*(np.shape(c) for c in columns))
        size = math.prod(shape)
        with np.errstate(all="ignore"):  # overflow is reported below; where() computes both branches
            if size <= 2 * self.BLOCK:
                try:
                    results = tuple(np.asarray(r) for r in formula(self, *columns))
                except ElementError as error:
                    raise ValueError(error.message + _at(error.flat_index, shape)) from None
                out = np.empty((len(results),) + shape, np.result_type(*results))
                for n, result in enumerate(results):
                    out[n] = result
                _require_finite(out, 0, shape, what)
            else:
                out = self._in_blocks(formula, columns, shape, size, what)
        return tuple(out)

    def _in_blocks(self, formula, columns, shape, size, what):
        """The loop of :meth:`evaluate`: flatten the batch, run the formula on each block (checking its results
        while they are in the cache), gather the rows."""
        flat = [c if np.ndim(c) == 0 else np.broadcast_to(c, shape).reshape(-1) for c in columns]
        out = None
        for start in range(0, size, self.BLOCK):
            block = slice(start, start + self.BLOCK)
            try:
                results = formula(self, *[c if np.ndim(c) == 0 else c[block] for c in flat])
            except ElementError as error:
                raise ValueError(error.message + _at(start + error.flat_index, shape)) from None
            if out is None:  # one buffer for all the results: k contiguous rows, written fast
                out = np.empty((len(results), size), np.result_type(*results))
            rows = out[:, block]
            for k, result in enumerate(results):
                rows[k] = result
            _require_finite(rows, start, shape, what)
        return out.reshape((len(out),) + shape)

    @staticmethod
    def in_range(n2):
        if n2.size == 0:
            return True
        low, high = _RANGE[n2.dtype]
        return bool(low <= n2.min() and n2.max() <= high)

    @staticmethod
    def scale_exponent(n2, *components):
        """``(k, zero)``: for each element, 2ᵏ times its components has its largest entry in [0.5, 1)
        (k = 0 for an element that is all zeros); ``zero`` is the flat index of the first such element, or None."""
        largest = functools.reduce(np.maximum, [np.abs(c) for c in components])
        exponent = -np.frexp(largest)[1]
        zero = largest == 0
        return exponent, (int(np.argmax(zero.reshape(-1))) if zero.any() else None)

    @staticmethod
    def ldexp(value, k):
        """value · 2ᵏ, exactly, of value's own float type."""
        return np.ldexp(value, k).astype(value.dtype, copy=False)

    @staticmethod
    def stack(components):
        return np.stack(np.broadcast_arrays(*components), axis=-1)

    @staticmethod
    def scalar(value):
        return value[()] if isinstance(value, np.ndarray) else value

    @staticmethod
    def refuse(message):
        """Nothing: numbers are what a numeric function needs."""

    @staticmethod
    def decide(condition, why=""):
        return condition

    @staticmethod
    def dtype_of(component):
        return np.result_type(component)

    @staticmethod
    def matrix(entries, n):
        stacked = Array.stack(entries)
        return stacked.reshape(stacked.shape[:-1] + (n, n))

    @staticmethod
    def all_zero(values) -> bool:
        return all(bool(np.all(v == 0)) for v in values)

    @staticmethod
    def zero_where(values):
        """True where every value is 0, element by element (a bool for one value)."""
        zero = functools.reduce(np.logical_and, [v == 0 for v in values])
        return bool(zero) if np.ndim(zero) == 0 else zero

    @staticmethod
    def frozen(components) -> tuple:
        """The components broadcast to one shape as read-only arrays (numpy scalars for one value, which are immutable)."""
        if not any(isinstance(c, np.ndarray) and c.ndim for c in components):
            dtype = np.result_type(*components)
            return tuple(dtype.type(c) for c in components)
        shape = np.broadcast_shapes(*(np.shape(c) for c in components))
        return tuple(read_only_view(np.broadcast_to(c, shape) if np.shape(c) != shape else np.asarray(c))
                     for c in components)


def _each(function):
    """Apply a sympy function to an expression, or to each entry of an object array."""
    vectorized = np.vectorize(function, otypes=[object])

    def apply(*args):
        if any(isinstance(a, np.ndarray) for a in args):
            return vectorized(*args)
        return function(*args)

    return apply


class Undecidable(TypeError):
    """A condition on exact values that the symbols leave open (is s < 0 for a symbol s?)."""


def _provably_true(condition) -> bool:
    try:
        return _decide_one(condition, "")
    except Undecidable:
        return False


def decide(condition, why: str):
    """The truth of a condition on exact values (a bool array for an object array), or a TypeError
    saying ``why`` when the symbols leave it open."""
    if isinstance(condition, np.ndarray):
        return np.vectorize(lambda c: _decide_one(c, why), otypes=[bool])(condition)
    return _decide_one(condition, why)


def _decide_one(condition, why):
    if isinstance(condition, (bool, np.bool_)):
        return bool(condition)
    truth = condition if isinstance(condition, sympy.logic.boolalg.BooleanAtom) else sympy.simplify(condition)
    if truth is sympy.true:
        return True
    if truth is sympy.false:
        return False
    raise Undecidable(f"{why}: {condition} cannot be decided for these symbols.")


#: value < 0 for each entry of an object array (or for one expression), as sympy relations: numpy's own ``<`` on an
#: object array asks each relation for its truth, which sympy cannot give for symbols.
_below_zero = np.frompyfunc(lambda v: v < 0, 1, 1)


def _expanded_log1p(x):
    return sympy.log(sympy.expand(1 + x))


class Exact:
    """sympy expressions: exact numbers and symbols, alone or in object arrays."""

    name = "exact"
    exact = True
    sqrt, sin, cos, exp, log, atan2, acos, abs = (
        staticmethod(_each(g)) for g in (sympy.sqrt, sympy.sin, sympy.cos, sympy.exp, sympy.log, sympy.atan2,
                                         sympy.acos, sympy.Abs)
    )
    #: log(1 + x), expanded first: exactly there is no cancellation to avoid, and sympy simplifies the expanded form.
    log1p = staticmethod(_each(_expanded_log1p))

    @staticmethod
    def log_near_one(x, x_minus_1):
        """ln x: exactly, no digits are lost anywhere."""
        return Exact.log(x)
    pi = sympy.pi
    dtype = np.dtype(object)

    @staticmethod
    def hypot(*values):
        return Exact.sqrt(sum(v * v for v in values))

    @staticmethod
    def is_zero(value):
        """True where ``value`` is provably zero; an expression sympy cannot decide counts as non-zero."""
        if isinstance(value, np.ndarray):
            return np.vectorize(lambda v: v.is_zero is True, otypes=[bool])(value)
        return value.is_zero is True

    @staticmethod
    def where(condition, a, b):
        """a where the condition holds, else b; a TypeError where the symbols leave the condition open."""
        condition = decide(condition, "the branch cannot be chosen")
        if isinstance(condition, np.ndarray) and condition.ndim:
            shape = np.broadcast_shapes(condition.shape, np.shape(a), np.shape(b))
            out = np.empty(shape, dtype=object)
            out[...] = np.where(condition, np.asarray(a, dtype=object), np.asarray(b, dtype=object))
            return out
        return a if condition else b

    @staticmethod
    def sign(value):
        """−1 where value < 0, else +1; a TypeError where the symbols leave the sign open."""
        return Exact.where(_below_zero(value), sympy.Integer(-1), sympy.Integer(1))

    @staticmethod
    def cancellation_sign(value):
        """0: numbers form x − σy with σ = ±1 to avoid cancellation; exactly there is none to avoid,
        and σ = 0 leaves the expressions as the article writes them."""
        return sympy.Integer(0)

    @staticmethod
    def largest(*values):
        """1: numbers divide by their largest component to avoid overflow; exactly that changes nothing."""
        return sympy.Integer(1)

    @staticmethod
    def nonnegative(value):
        return value

    @staticmethod
    def angle(x, y, r):
        """The angle of the point (x, y) at the distance r from the origin: acos(x / r), the form sympy simplifies."""
        return Exact.acos(x / r)

    @staticmethod
    def first_true(flags):
        """The flat index of the first flag that provably holds, or None (a flag the symbols leave open does not)."""
        flags = np.vectorize(_provably_true, otypes=[bool])(np.asarray(flags, dtype=object)).reshape(-1)
        return int(np.argmax(flags)) if flags.any() else None

    @staticmethod
    def within(value, atol):
        """True where value simplifies to 0: exactly, close is equal (``atol`` plays no part)."""
        zero = np.vectorize(lambda v: sympy.simplify(v) == 0, otypes=[bool])(np.asarray(value, dtype=object))
        return bool(zero) if zero.ndim == 0 else zero

    # ---------------------------------------------------------------- the road
    def evaluate(self, formula, columns, what):
        """Run the formula once: sympy has no rounding, overflow or cache to mind."""
        try:
            return tuple(formula(self, *columns))
        except ElementError as error:
            shape = np.broadcast_shapes(*(np.shape(c) for c in columns))
            raise ValueError(error.message + _at(error.flat_index, shape)) from None

    @staticmethod
    def in_range(n2):
        """True unless a squared norm is provably zero: exactly, nothing overflows, so nothing is rescaled."""
        return not np.any(Exact.is_zero(n2))

    @staticmethod
    def scale_exponent(n2, *components):
        """``(0, zero)``: no scaling; ``zero`` is the flat index of the first provably zero element, or None."""
        zero = np.asarray(Exact.is_zero(n2)).reshape(-1)
        return 0, (int(np.argmax(zero)) if zero.any() else None)

    @staticmethod
    def ldexp(value, k):
        return value

    @staticmethod
    def stack(components):
        shape = np.broadcast_shapes(*(np.shape(c) for c in components))
        out = np.empty(shape + (len(components),), dtype=object)
        for n, c in enumerate(components):
            out[..., n] = c
        return out

    @staticmethod
    def scalar(value):
        return value[()] if isinstance(value, np.ndarray) and value.ndim == 0 else value

    @staticmethod
    def refuse(message):
        """A function that needs numbers refuses exact input: ``TypeError(message)``."""
        raise TypeError(message)

    decide = staticmethod(decide)

    @staticmethod
    def dtype_of(component):
        return np.dtype(object)

    @staticmethod
    def matrix(entries, n):
        """A sympy.Matrix for one exact value, an object array ``(..., n, n)`` for a batch."""
        if not any(isinstance(e, np.ndarray) and e.ndim for e in entries):
            return sympy.Matrix(n, n, [Exact.scalar(e) for e in entries])
        stacked = Exact.stack(entries)
        return stacked.reshape(stacked.shape[:-1] + (n, n))

    @staticmethod
    def all_zero(values) -> bool:
        """True when every value simplifies to 0."""
        return all(bool(np.all(Exact.within(v, 0))) for v in values)

    @staticmethod
    def zero_where(values):
        """True where every value is provably 0, element by element."""
        zero = functools.reduce(np.logical_and, [Exact.is_zero(v) for v in values])
        return bool(zero) if np.ndim(zero) == 0 else zero

    @staticmethod
    def frozen(components) -> tuple:
        """Expressions as they are (immutable), or object arrays of one shape, read-only, for a batch."""
        if not any(isinstance(c, np.ndarray) and c.ndim for c in components):
            return tuple(c[()] if isinstance(c, np.ndarray) else c for c in components)
        shape = np.broadcast_shapes(*(np.shape(c) for c in components))
        out = []
        for c in components:
            a = np.empty(shape, dtype=object)
            a[...] = c
            out.append(read_only_view(a))
        return tuple(out)


FLOAT, ARRAY, EXACT = Float(), Array(), Exact()


def read_only_view(array):
    """A read-only view of a read-only array: numpy refuses to make it writeable again."""
    if array.flags.writeable:
        array.flags.writeable = False
    view = array.view()
    view.flags.writeable = False
    return view


def _require_finite(rows, start, shape, what):
    """OverflowError naming the first element of ``rows`` (results k × elements, the first at ``start`` of the
    batch) that is not finite: finite input gave a result beyond the largest float."""
    total = rows.sum(axis=0) if rows.ndim > 1 else rows  # finite terms give a finite sum, but for overflow
    if np.isfinite(total).all():
        return
    bad = (~np.isfinite(rows).all(axis=0)).reshape(-1) if rows.ndim > 1 else ~np.isfinite(rows).reshape(-1)
    if bad.any():
        index = start + int(np.argmax(bad))
        raise OverflowError(f"{what} overflows{_at(index, shape)}: the result is larger than the largest float.")


def _at(index, shape, flat=True) -> str:
    """" (at index (i, j))" for a batch, "" for a single value."""
    if not shape or index is None:
        return ""
    if flat:
        index = np.unravel_index(int(index), shape)
    return f" (at index {tuple(int(i) for i in index)})"


def within(value, atol):
    """True where |value| ≤ atol, for a value of any kind (an exact value: where it simplifies to 0)."""
    if is_exact(value):
        return EXACT.within(value, atol)
    return ARRAY.within(value, atol)


def common_kind(*kinds):
    """The kind of a result made from values of these kinds: exact wins, then arrays, then plain floats."""
    if EXACT in kinds:
        return EXACT
    if ARRAY in kinds:
        return ARRAY
    return FLOAT


# ------------------------------------------------------------------------- reading one value
_BAD_TYPE = (
    "{what} must be a real number, an array of real numbers or a sympy expression; "
    "got {got}."
)

_EXACT_BAD = (sympy.nan, sympy.oo, -sympy.oo, sympy.zoo)


def describe(value) -> str:
    """The type and a short repr of a value, for error messages."""
    text = repr(value)
    if len(text) > 40:
        text = text[:37] + "..."
    return f"{type(value).__name__} {text}"


def _exact_scalar(value, what: str):
    """A sympy expression from a sympy value, an int or a whole-number float; refuse the rest."""
    if isinstance(value, sympy.Basic):
        if not isinstance(value, sympy.Expr):
            raise TypeError(_BAD_TYPE.format(what=what, got=describe(value)))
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
    raise TypeError(_BAD_TYPE.format(what=what, got=describe(value)))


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


def as_exact(values, kind, names):
    """Values of another kind, made exact under the mixing rule, each named in errors."""
    if kind is EXACT:
        return tuple(values)
    return tuple(exact(np.asarray(v) if kind is ARRAY else v, name) for v, name in zip(values, names))


def as_float64_array(values, kind):
    """Values of a single float64 value as numpy float64 scalars, so that meeting a float32 batch gives
    float64, as numpy would for a float64 array (plain Python floats would leave it float32)."""
    return tuple(np.float64(v) for v in values) if kind is FLOAT else tuple(values)


def to_kind(values, kind, target, names):
    """Values of ``kind`` converted to ``target`` (the common kind of a computation)."""
    if target is EXACT:
        return as_exact(values, kind, names)
    if target is ARRAY:
        return as_float64_array(values, kind)
    return tuple(values)


def _array(value, what: str) -> np.ndarray:
    """A numpy array of ``value``, refusing what is not real numbers (but letting sympy through as objects)."""
    if value is None or isinstance(value, (str, bytes)):
        raise TypeError(_BAD_TYPE.format(what=what, got=describe(value)))
    if isinstance(value, np.ma.MaskedArray):
        raise TypeError(f"{what} is a masked array, whose mask quatbook would ignore: fill it (.filled()) "
                        "or drop the masked entries (.compressed()) first.")
    try:
        array = np.asarray(value)
    except (ValueError, TypeError) as error:  # ragged lists
        raise TypeError(_BAD_TYPE.format(what=what, got=describe(value))) from error
    if array.dtype.kind not in "biufO":
        raise TypeError(_BAD_TYPE.format(what=what, got=describe(value)))
    if array.dtype.kind == "O":
        for entry in array.flat:
            if not isinstance(entry, (sympy.Basic, numbers.Real, np.number, np.bool_)) or isinstance(entry, complex):
                raise TypeError(_BAD_TYPE.format(what=what, got=describe(entry)))
    return array


def as_array(value, what: str) -> np.ndarray:
    """``value`` as a numpy array of real numbers (or of sympy expressions), refused by name otherwise."""
    return _array(value, what)


def is_numpy(value) -> bool:
    """True for numpy arrays and numpy scalars, whose float type counts; plain Python numbers, lists
    of them, and numpy float64 scalars (a subclass of Python's float) adapt to the others."""
    return isinstance(value, np.ndarray) or (isinstance(value, np.generic) and not isinstance(value, float))


def _has_exact(array) -> bool:
    return array.dtype == object and any(isinstance(e, sympy.Basic) for e in array.flat)


def is_exact(*values) -> bool:
    """True when any value is a sympy expression (or an object array holding one)."""
    return any(isinstance(v, sympy.Basic) or (isinstance(v, np.ndarray) and _has_exact(v)) for v in values)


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


def _plain_float(value, what: str) -> float:
    try:
        value = float(value)
    except OverflowError:  # an int beyond the largest float
        raise ValueError(f"{what} is an int of {len(str(abs(value)))} digits, beyond the largest float (1.8e308).") from None
    if not math.isfinite(value):
        raise ValueError(f"{what} is {value}: it must be a finite number.")
    return value


def _object_ints_to_float(array, what):
    """An object array of Python ints and floats (no sympy) as floats, naming an int beyond the largest float."""
    out = np.empty(array.shape, dtype=np.float64)
    for index, entry in np.ndenumerate(array):
        out[index] = _plain_float(entry, f"{what} at index {index}" if array.ndim else what)
    return out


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
        return FLOAT, [_plain_float(v, what) for v, what in named]
    arrays = [v if isinstance(v, sympy.Basic) else _array(v, what) for v, what in named]
    if any(isinstance(a, sympy.Basic) or _has_exact(a) for a in arrays):
        return EXACT, [exact(a, what) for a, (_, what) in zip(arrays, named)]
    # Numbers: float32 survives only if every float array is float32 (plain Python numbers are weak).
    if dtype is None:
        floats = [a.dtype for a, (v, _) in zip(arrays, named) if a.dtype.kind == "f" and is_numpy(v)]
        dtype = np.float32 if floats and all(d == np.float32 for d in floats) else np.float64
    values = []
    for a, (_, what) in zip(arrays, named):
        if a.dtype == object:  # Python ints too large for int64 land here: convert one by one, by name
            a = _object_ints_to_float(a, what)
        a = a.astype(dtype, copy=copy)
        require_finite_array(a, what)
        values.append(a)
    if dtype == np.float64 and all(a.ndim == 0 for a in values):
        return FLOAT, [float(a) for a in values]
    return ARRAY, values


def batch_shape(named_shapes) -> tuple:
    """The shape that the batch shapes ``[(name, shape), …]`` broadcast to, or a ValueError naming the two that do not."""
    try:
        return np.broadcast_shapes(*(shape for _, shape in named_shapes))
    except ValueError:
        for n, (first, a) in enumerate(named_shapes):
            for second, b in named_shapes[n + 1:]:
                try:
                    np.broadcast_shapes(a, b)
                except ValueError:
                    raise ValueError(f"{first} (batch shape {a}) and {second} (batch shape {b}) do not broadcast "
                                     "against each other, as numpy arrays would have to.") from None
        raise


def whole_number(value, what: str) -> int:
    """``value`` as an int ≥ 0 (a count, a size, a seed); a TypeError or ValueError naming ``what`` otherwise."""
    if isinstance(value, (float, np.floating)) and not math.isfinite(value):
        raise ValueError(f"{what} is {value}: it must be a whole number ≥ 0.")
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{what} must be an int ≥ 0; got {describe(value)}.")
    if value < 0:
        raise ValueError(f"{what} is {value}: it must not be negative.")
    return int(value)


def tolerance(atol, what: str = "atol") -> float:
    """``atol`` as a float, refused unless it is a finite number ≥ 0."""
    if isinstance(atol, (bool, np.bool_)) or not isinstance(atol, (numbers.Real, np.floating, np.integer)):
        raise TypeError(f"{what} must be a number (a tolerance); got {describe(atol)}.")
    if not (math.isfinite(atol) and atol >= 0):
        raise ValueError(f"{what} is {atol}: a tolerance must be a finite number ≥ 0.")
    return float(atol)


def flag(value, what: str) -> bool:
    """``value`` as a bool, refused unless it is True or False (a string such as "no" is not a flag)."""
    if value is True or value is False or isinstance(value, np.bool_):
        return bool(value)
    raise TypeError(f"{what} must be True or False; got {value!r}.")


def last_axis(value, size: int, what: str):
    """Split an array_like whose last axis has ``size`` entries into ``size`` components.

    Raises ``ValueError`` for a wrong last axis and ``TypeError`` for values that are not real numbers.
    """
    if type(value) in (list, tuple) and len(value) == size and all(type(v) in (float, int) for v in value):
        return list(value)  # the fast path: a plain list of numbers
    array = _array(value, what)
    if array.ndim == 0 or array.shape[-1] != size:
        raise ValueError(
            f"{what} must have shape (..., {size}), with the {size} components on the last axis; "
            f"got shape {array.shape}."
        )
    return [array[..., n] for n in range(size)]
