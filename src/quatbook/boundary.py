"""The boundary: where values enter the core, are checked once, and where results leave it.

Every public function of the core is its docstring, its arguments, and one call of
:func:`compute`, which

1. reads each argument under its name (:func:`quaternion`, :func:`vector`, :func:`scalar`):
   its kind, its components, and a ``TypeError`` or ``ValueError`` naming it for anything else;
2. brings the arguments to one kind (:func:`quatbook.kinds.common_kind`, under the mixing rule);
3. checks what the formula needs (a direction is not zero) and, where a norm would overflow or
   underflow, multiplies the components by a power of two first, which is exact, and undoes it
   in the result (the *careful path*);
4. runs the formula on the kind's road (one call of plain floats, cache-sized blocks of an
   array, or sympy);
5. checks the result (finite) and shapes it by the return-type rule of :mod:`quatbook`.

The formulas themselves (:mod:`quatbook.formulas`) do none of this: they are the equations.

:class:`Value` is what the core's values share: components of one kind, read-only, kept
read-only through ``pickle`` and ``copy``. :class:`~quatbook.Quaternion` is one.
"""

from __future__ import annotations

import math

import numpy as np
import sympy

from . import kinds
from .kinds import ARRAY, EXACT, FLOAT, ElementError

#: ln 2, for undoing a scaling by 2ᵏ inside a logarithm.
LN2 = math.log(2)


# ------------------------------------------------------------------------------ values
class Value:
    """Components of one kind, read-only: the base of :class:`~quatbook.Quaternion`.

    A single float64 value holds plain Python floats; a batch or float32 holds read-only
    numpy arrays (views that numpy refuses to make writeable again); an exact value holds
    sympy expressions. Nothing can be assigned after construction, and ``pickle``, ``copy``
    and ``copy.deepcopy`` give values that are just as read-only.
    """

    __slots__ = ("_c", "_kind")
    #: The number of components (4 for a quaternion).
    size = 0

    def __setattr__(self, name, value):
        raise AttributeError(f"a {type(self).__name__} cannot be changed once built: make a new one instead.")

    __delattr__ = __setattr__

    @classmethod
    def _trusted(cls, kind, components):
        """A value from components of one kind that the core computed (already checked)."""
        value = object.__new__(cls)
        object.__setattr__(value, "_kind", kind)
        object.__setattr__(value, "_c", frozen(kind, components))
        return value

    def __reduce__(self):
        return (_rebuild, (type(self), self._kind.name, self._c))

    def __copy__(self):
        return self  # immutable: a copy may be the value itself

    def __deepcopy__(self, memo):
        return self


def _rebuild(cls, kind_name, components):
    """Unpickle a value: its components are frozen again (pickle hands back writeable arrays)."""
    kind = {FLOAT.name: FLOAT, ARRAY.name: ARRAY, EXACT.name: EXACT}[kind_name]
    return cls._trusted(kind, components)


def frozen(kind, components) -> tuple:
    """Components of one kind broadcast to one shape and read-only (arrays), or plain floats and sympy as they are."""
    if kind is FLOAT:
        return tuple(components)
    if not any(isinstance(c, np.ndarray) and c.ndim for c in components):
        if kind is EXACT:
            return tuple(c[()] if isinstance(c, np.ndarray) else c for c in components)
        dtype = np.result_type(*components)
        return tuple(dtype.type(c) for c in components)  # numpy scalars (float32) are immutable
    shape = np.broadcast_shapes(*(np.shape(c) for c in components))
    out = []
    for c in components:
        if kind is EXACT:
            a = np.empty(shape, dtype=object)
            a[...] = c
            c = a
        elif np.shape(c) != shape:
            c = np.broadcast_to(c, shape)  # a read-only view
        out.append(_read_only_view(np.asarray(c)))
    return tuple(out)


def _read_only_view(array):
    """A read-only view of a read-only array: numpy refuses to make it writeable again."""
    if array.flags.writeable:
        array.flags.writeable = False
    view = array.view()
    view.flags.writeable = False
    return view


# ------------------------------------------------------------------------------ arguments
class Argument:
    """One argument of a formula: its value, its name in errors, and what the formula needs of it.

    ``zero`` is the message for a zero value, which is then refused; ``scaling`` says how the result
    changes when the value is multiplied by 2ᵏ (:func:`direction`, :func:`power`, :func:`logarithm`),
    which lets the boundary rescale a value whose squared norm would overflow or underflow;
    ``refuse`` is a pair (formula, message): the value is refused where that formula is true.
    """

    __slots__ = ("value", "name", "size", "zero", "scaling", "refuse", "parts")

    def __init__(self, value, name, size, zero=None, scaling=None, refuse=None, parts=None):
        self.value, self.name, self.size = value, name, size
        self.zero, self.scaling, self.refuse, self.parts = zero, scaling, refuse, parts

    def components(self):
        """``(kind, values)`` of a Value, or ``(None, values)`` of a value still to be read."""
        value = self.value
        if self.parts is not None:
            return None, value
        if isinstance(value, Value):
            if value.size != self.size:
                raise TypeError(f"{self.name} must have {self.size} components; got a {type(value).__name__}.")
            return value._kind, value._c
        if self.size == 1:
            return None, (value,)
        return None, kinds.last_axis(value, self.size, self.name)

    def names(self):
        """The names of the components in errors: "the rotation axis: x" …"""
        if self.parts is not None:
            return tuple(f"{self.name}: {part}" for part in self.parts)
        if self.size == 1:
            return (self.name,)
        return tuple(f"{self.name}: {letter}" for letter in _LETTERS[self.size])


def quaternion(value, name, zero=None, scaling=None, refuse=None) -> Argument:
    """A quaternion argument: a :class:`Value` of size 4 or an array_like ``[..., 4]``, scalar first.

    Parameters
    ----------
    zero : str, optional
        The message for a zero quaternion, which is then refused (ValueError, naming the first index of a batch).
    scaling : callable, optional
        How the result changes when this quaternion is multiplied by 2ᵏ: :func:`direction`,
        :func:`power` or :func:`logarithm`. With it, a quaternion whose |q|² would overflow or
        underflow is multiplied by a power of two first (exactly), and the result is corrected.
    refuse : (formula, str), optional
        A formula of the components that is true where the value must be refused, and the message.
    """
    return Argument(value, name, 4, zero, scaling, refuse)


def vector(value, name, zero=None, scaling=None, refuse=None) -> Argument:
    """A 3-vector argument, array_like ``[..., 3]``; ``zero``, ``scaling`` and ``refuse`` as for :func:`quaternion`."""
    return Argument(value, name, 3, zero, scaling, refuse)


def scalar(value, name, zero=None, refuse=None) -> Argument:
    """A real number (or an array of them, or a sympy expression); ``zero`` and ``refuse`` as for :func:`quaternion`."""
    return Argument(value, name, 1, zero, None, refuse)


def pair(values, name, parts, zero=None, scaling=None) -> Argument:
    """An argument given as its components (a complex number's real and imaginary parts), each named
    by ``parts``; ``zero`` and ``scaling`` apply to them together, as for :func:`quaternion`."""
    return Argument(tuple(values), name, len(values), zero, scaling, None, tuple(parts))


class MatrixArgument(Argument):
    """A 3×3 rotation matrix, array_like ``[..., 3, 3]``, read as its nine entries row by row.

    Numbers only. A matrix within ``atol`` of a rotation (R Rᵀ = I, det R = 1) is taken; one that is
    only nearly orthogonal (drift, rounded entries) is first replaced by the rotation nearest to it in
    the Frobenius norm, U Vᵀ from its singular value decomposition R = U Σ Vᵀ (the polar factor).
    """

    __slots__ = ("atol",)

    def __init__(self, value, name, atol):
        super().__init__(value, name, 9)
        self.atol = atol

    def components(self):
        if isinstance(self.value, sympy.MatrixBase) or kinds.is_exact(np.asarray(self.value, dtype=object)):
            raise TypeError(
                "from_matrix needs numbers: its choice of the best-conditioned row and of the nearest "
                "rotation cannot be made for sympy entries. Convert with numpy.array(R, dtype=float)."
            )
        m = kinds.as_array(self.value, self.name)
        if m.ndim < 2 or m.shape[-2:] != (3, 3):
            raise ValueError(f"{self.name} must have shape (..., 3, 3); got shape {m.shape}.")
        m = m.astype(np.float32 if m.dtype == np.float32 else np.float64)
        kinds.require_finite_array(m, self.name)
        atol = kinds.half_the_digits(m.dtype) if self.atol is None else kinds.tolerance(self.atol)
        gram_error = np.abs(m @ np.swapaxes(m, -1, -2) - np.eye(3)).max(axis=(-2, -1))
        not_rotation = (gram_error > atol) | (np.abs(np.linalg.det(m) - 1) > atol)
        if np.any(not_rotation):
            where = "" if m.ndim == 2 else f" (at index {tuple(int(i) for i in np.argwhere(not_rotation)[0])})"
            raise ValueError(
                f"{self.name} is not a rotation{where}: it must be orthonormal (R Rᵀ = I) with determinant +1, "
                f"to within atol = {atol:.3g}. Re-orthonormalise it first, or pass a larger atol."
            )
        drifted = gram_error > 8 * kinds.epsilon(m.dtype)
        if np.any(drifted):
            u, _, vt = np.linalg.svd(m[drifted].astype(np.float64))
            m = m.copy()
            m[drifted] = u @ vt
        return None, [m[..., r, c] for r in range(3) for c in range(3)]


def rotation_matrix(value, name, atol=None) -> MatrixArgument:
    """A rotation matrix argument (see :class:`MatrixArgument`); ``atol`` defaults to :func:`quatbook.kinds.half_the_digits`."""
    return MatrixArgument(value, name, atol)


_AXES = "xyz"


def euler_axes(seq):
    """The axis indices (0, 1, 2 for x, y, z) of an Euler sequence such as ``"ZYX"``, and whether it is intrinsic
    (upper case) or extrinsic (lower case); a ValueError for anything else."""
    if not isinstance(seq, str) or len(seq) != 3 or not (seq.isupper() or seq.islower()) \
            or any(a not in _AXES for a in seq.lower()) or seq[0] == seq[1] or seq[1] == seq[2]:
        raise ValueError(
            f"seq must be three axes from 'xyz' (extrinsic) or 'XYZ' (intrinsic), with no axis twice "
            f"in a row, such as 'ZYX' or 'zxz'; got {seq!r}."
        )
    return [_AXES.index(a) for a in seq.lower()], seq.isupper()


def direction(f, results, k):
    """The scaling of an argument whose size the result ignores (rotate, normalized, slerp …)."""
    return results


def power(degree):
    """The scaling of an argument of which the result is homogeneous of ``degree``: r(2ᵏq) = 2^(degree·k) r(q)."""
    def undo(f, results, k):
        return tuple(f.ldexp(r, -degree * k) for r in results)
    undo.degree = degree
    return undo


def logarithm(f, results, k):
    """The scaling of log q: log(2ᵏ q) = log q + [k ln 2, 0]."""
    return (results[0] - k * LN2,) + tuple(results[1:])


_LETTERS = {4: ("the scalar part s", "the component x", "the component y", "the component z"), 3: ("x", "y", "z"),
            9: tuple(f"entry ({r}, {c})" for r in range(3) for c in range(3))}


def read(arguments):
    """The common kind and the components of every argument, converted to it (each named in errors).

    The float type follows numpy's rule: float32 survives only where every numpy float value is
    float32. Plain Python numbers, lists of them, and integer or bool arrays are weak: where they
    meet a quaternion's arrays they take its float type.
    """
    given = [a.components() if isinstance(a, Argument) else (FLOAT, (a,)) for a in arguments]
    raw = [(v, name) for (kind, values), a in zip(given, arguments) if kind is None
           for v, name in zip(values, a.names())]
    raw_kind, raw_values = kinds.arguments(*raw) if raw else (FLOAT, [])
    values_kinds = [k for (k, _), a in zip(given, arguments) if k is not None and isinstance(a, Argument)]
    kind = kinds.common_kind(raw_kind, *values_kinds)
    columns, weak, position = [], [], 0
    for (own, values), a in zip(given, arguments):
        if own is None:
            values, position = raw_values[position:position + len(values)], position + len(values)
            own = raw_kind
            if kind is ARRAY and values_kinds and not _numpy_floats(a.value):
                weak.extend(range(len(columns), len(columns) + len(values)))
        if isinstance(a, Argument):
            values = kinds.to_kind(values, own, kind, a.names())
        columns.extend(values)
    if weak:
        dtype = np.result_type(*(c for n, c in enumerate(columns) if n not in weak and isinstance(c, (np.ndarray, np.generic))))
        for n in weak:
            columns[n] = np.asarray(columns[n], dtype=dtype)[()]
    return kind, columns


def _numpy_floats(value) -> bool:
    """True for a numpy float array or scalar, whose float type counts (numpy's float64 scalar included)."""
    if isinstance(value, tuple) and not isinstance(value, Value):  # the parts of a complex number
        return any(_numpy_floats(v) for v in value)
    return isinstance(value, (np.ndarray, np.floating)) and np.asarray(value).dtype.kind == "f"


# ------------------------------------------------------------------------------ returns
class Shape:
    """How the components a formula returns leave the core: as a vector, a scalar, a matrix …"""

    def __init__(self, name, size, build):
        self.name, self.size, self.build = name, size, build

    def __repr__(self):
        return f"<returns {self.name}>"


def _matrix(kind, entries):
    if kind is EXACT and not any(isinstance(e, np.ndarray) and e.ndim for e in entries):
        return sympy.Matrix(3, 3, [kinds.EXACT.scalar(e) for e in entries])
    nine = kind.stack(entries)
    return nine.reshape(nine.shape[:-1] + (3, 3))


#: A vector, ndarray ``(..., 3)`` (an object array for exact input).
VECTOR = Shape("vector", 3, lambda kind, c: kind.stack(c))
#: A scalar: a Python float for one float64 value, an ndarray (or numpy scalar) for a batch or float32, sympy for exact.
SCALAR = Shape("scalar", 1, lambda kind, c: kind.scalar(c[0]))
#: A 3×3 matrix, ndarray ``(..., 3, 3)``; a ``sympy.Matrix`` for one exact value.
MATRIX = Shape("matrix", 9, _matrix)


def _split(returns, results):
    """The results of a formula, split over a tuple of shapes."""
    out, start = [], 0
    for shape in returns:
        size = shape.size
        out.append(results[start:start + size])
        start += size
    return out


def _build(returns, kind, results, arrays_only):
    if isinstance(returns, tuple):
        return tuple(_build(r, kind, part, arrays_only) for r, part in zip(returns, _split(returns, results)))
    if isinstance(returns, type) and issubclass(returns, Value):
        value = returns._trusted(kind, results)
        return kind.stack(value._c) if arrays_only else value
    return returns.build(kind, results)


# ------------------------------------------------------------------------------ the one call
def compute(formula, *arguments, returns, what: str, numbers_only: str | None = None, undecided: str | None = None,
            refuse=None):
    """Run ``formula`` on the arguments: read, check, choose the road, check and shape the result.

    Parameters
    ----------
    formula : callable
        ``formula(f, *components)`` from :mod:`quatbook.formulas`, with ``f`` the kind's namespace.
    arguments : Argument or plain Python value
        :func:`quaternion`, :func:`vector`, :func:`scalar` and :func:`rotation_matrix` arguments;
        anything else (a tolerance, an axis of an Euler sequence) is passed to the formula as it is.
    returns : Shape, a Value subclass, or a tuple of them
        What the formula's components become. A Value subclass (:class:`~quatbook.Quaternion`)
        comes back as that class, except that a call whose quaternion arguments were all given as
        plain arrays gets an array ``[..., 4]`` back (the return-type rule of :mod:`quatbook`).
    what : str
        The result's name in an OverflowError ("the rotated vector").
    numbers_only : str, optional
        For a function that cannot work exactly: the TypeError's message for sympy input.
    undecided : str, optional
        What the TypeError says first when the formula meets a condition that sympy cannot decide
        for the symbols given (is q₁·q₂ < 0?).
    refuse : (formula, str), optional
        A formula of all the arguments' components that is true where they must be refused, and the message.
    """
    kind, columns = read(arguments)
    if numbers_only is not None and kind.exact:
        raise TypeError(numbers_only)
    checks = _checks(arguments)
    run = _careful(formula, checks, refuse) if checks or refuse else formula
    try:
        results = kind.evaluate(run, columns, what)
    except kinds.Undecidable as error:
        if undecided is None:
            raise
        raise TypeError(f"{undecided} ({error})") from None
    quaternions = [a for a in arguments if isinstance(a, Argument) and a.size == 4]
    arrays_only = bool(quaternions) and not any(isinstance(a.value, Value) for a in quaternions)
    return _build(returns, kind, results, arrays_only)


def _checks(arguments):
    """``(first column, size, zero message, scaling, refusal)`` of each argument that asks for a check."""
    checks, position = [], 0
    for a in arguments:
        size = a.size if isinstance(a, Argument) else 1
        if isinstance(a, Argument) and (a.zero is not None or a.scaling is not None or a.refuse is not None):
            checks.append((position, size, a.zero, a.scaling, a.refuse))
        position += size
    return checks


def _careful(formula, checks, refuse=None):
    """``formula`` behind the checks of its arguments: zeros refused, out-of-range norms scaled by 2ᵏ first.

    Runs on the kind's road (inside each block of a batch). Where every |q|² is in range (the
    common case) this costs one sum of squares per checked argument; elsewhere the components are
    multiplied by the power of two that brings their largest to [0.5, 1), exactly, and the
    argument's ``scaling`` corrects the result.
    """
    def run(f, *columns):
        columns = list(columns)
        corrections = []
        for start, size, zero, scaling, refusal in checks:
            part = columns[start:start + size]
            if zero is not None or scaling is not None:
                n2 = part[0] * part[0]
                for c in part[1:]:
                    n2 = n2 + c * c
                if not f.in_range(n2):
                    k, first_zero = f.scale_exponent(n2, *part)
                    if first_zero is not None and zero is not None:
                        raise ElementError(zero, first_zero)
                    if scaling is not None:
                        part = [f.ldexp(c, k) for c in part]
                        columns[start:start + size] = part
                        corrections.append((scaling, k))
            if refusal is not None:
                first = f.first_true(refusal[0](f, *part)[0])
                if first is not None:
                    raise ElementError(refusal[1], first)
        if refuse is not None:
            first = f.first_true(refuse[0](f, *columns)[0])
            if first is not None:
                raise ElementError(refuse[1], first)
        results = formula(f, *columns)
        for scaling, k in corrections:
            results = scaling(f, results, k)
        return results

    return run
