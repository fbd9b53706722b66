"""The boundary: where values enter the core, are checked once, and where results leave it.

Every public function of the core is its docstring and one call of a formula behind the
boundary, a :class:`Guarded` formula, made once with :func:`guard`::

    _ROTATE = guard(formulas.rotated, direction("the rotation quaternion"), vector("the vector to rotate"),
                    returns=VECTOR, what="the rotated vector")

    def rotate(q, v):
        \"\"\"...\"\"\"
        return _ROTATE(q, v)

Calling it

1. reads each argument under its name by its *role* (:func:`quaternion`, :func:`direction`,
   :func:`vector`, :func:`scalar`, :func:`pair`, :func:`matrix`, :func:`option`): its kind, its
   components, and a ``TypeError`` or ``ValueError`` naming it for anything else;
2. brings the arguments to one kind (:func:`quatbook.kinds.common_kind`, under the mixing rule);
3. checks what the formula needs (a direction is not zero) and, where a norm would overflow or
   underflow, multiplies the components by a power of two first, which is exact, and undoes it
   in the result (the *careful path*);
4. runs the formula on the kind's road: plain floats in one call (one float64 value takes a
   fast road that touches no numpy), an array in cache-sized blocks, sympy in one call;
5. checks the result (finite) and shapes it by the return-type rule of :mod:`quatbook`.

The formulas themselves (:mod:`quatbook.formulas`) do none of this: they are the equations.

:class:`Value` is what the core's values share: components of one kind, read-only, kept
read-only through ``pickle`` and ``copy``. :class:`~quatbook.Quaternion` is one.
"""

from __future__ import annotations

import math

import numpy as np
import sympy

from . import formulas, kinds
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

    def __delattr__(self, name):
        raise AttributeError(f"a {type(self).__name__} cannot be changed once built: make a new one instead.")

    @classmethod
    def _trusted(cls, kind, components):
        """A value from components of one kind that the core computed (already checked)."""
        value = object.__new__(cls)
        _SET_KIND(value, kind)
        _SET_COMPONENTS(value, kind.frozen(components))
        return value

    @property
    def kind(self):
        """The kind of the components: :data:`quatbook.kinds.FLOAT`, :data:`~quatbook.kinds.ARRAY` or
        :data:`~quatbook.kinds.EXACT`, whose elementary functions and road a formula takes."""
        return self._kind

    def __reduce__(self):
        return (_rebuild, (type(self), self._kind.name, self._c))

    def __copy__(self):
        return self  # immutable: a copy may be the value itself

    def __deepcopy__(self, memo):
        return self


_SET_KIND, _SET_COMPONENTS = Value._kind.__set__, Value._c.__set__


def _rebuild(cls, kind_name, components):
    """Unpickle a value: its components are frozen again (pickle hands back writeable arrays)."""
    kind = {FLOAT.name: FLOAT, ARRAY.name: ARRAY, EXACT.name: EXACT}[kind_name]
    return cls._trusted(kind, components)


# ------------------------------------------------------------------------------ roles
class Role(tuple):
    """What a formula's argument is: its name in errors, its number of components, and what the formula needs of it.

    ``zero`` is the message for a zero value, which is then refused; ``scaling`` says how the result
    changes when the value is multiplied by 2ᵏ (:func:`unchanged`, :func:`power`, :func:`logarithm`),
    which lets the boundary rescale a value whose squared norm would overflow or underflow;
    ``refuse`` is a pair (formula, message): the value is refused where that formula is true;
    ``split`` reads a value given in a form of its own (a complex number) into its components.
    A size of 0 is an option, passed to the formula as it is.
    """

    __slots__ = ()

    name = property(lambda self: self[0])
    size = property(lambda self: self[1])
    zero = property(lambda self: self[2])
    scaling = property(lambda self: self[3])
    refuse = property(lambda self: self[4])
    split = property(lambda self: self[5])
    parts = property(lambda self: self[6])

    def components(self, value):
        """``(kind, values)`` of a Value, or ``(None, values)`` of a value still to be read."""
        if self.split is not None:
            return None, self.split(value, self.name)
        if isinstance(value, Value):
            if value.size != self.size:
                raise TypeError(f"{self.name} must have {self.size} components; got a {type(value).__name__}.")
            return value._kind, value._c
        if self.size == 1:
            return None, (value,)
        if self.size == 9:
            return None, _matrix_entries(value, self.name)
        return None, kinds.last_axis(value, self.size, self.name)

    def names(self):
        """The names of the components in errors: "the rotation axis: x" …"""
        if self.size == 1:
            return (self.name,)
        return tuple(f"{self.name}: {part}" for part in self.parts)


def _role(name, size, zero=None, scaling=None, refuse=None, split=None, parts=None):
    return Role((name, size, zero, scaling, refuse, split, parts or _PARTS.get(size)))


_PARTS = {4: ("the scalar part s", "the component x", "the component y", "the component z"), 3: ("x", "y", "z"),
          9: tuple(f"entry ({r}, {c})" for r in range(3) for c in range(3))}


def quaternion(name, zero=None, scaling=None, refuse=None) -> Role:
    """A quaternion: a :class:`Value` of size 4 or an array_like ``[..., 4]``, scalar first.

    Parameters
    ----------
    zero : str, optional
        The message for a zero quaternion, which is then refused (ValueError, naming the first index of a batch).
    scaling : callable, optional
        How the result changes when this quaternion is multiplied by 2ᵏ: :func:`unchanged`,
        :func:`power` or :func:`logarithm`. With it, a quaternion whose |q|² would overflow or
        underflow is multiplied by a power of two first (exactly), and the result is corrected.
    refuse : (formula, str), optional
        A formula of the components that is true where the value must be refused, and the message.
    """
    return _role(name, 4, zero, scaling, refuse)


def direction(name, zero=None, refuse=None) -> Role:
    """A quaternion of which only the direction q/|q| matters (a rotation, an orientation): any size works,
    and zero is refused, with ``zero`` or a message naming the argument."""
    return _role(name, 4, zero or f"{name} is the zero quaternion, which has no direction", unchanged, refuse)


def vector(name, zero=None, scaling=None, refuse=None) -> Role:
    """A 3-vector, array_like ``[..., 3]``; ``zero``, ``scaling`` and ``refuse`` as for :func:`quaternion`."""
    return _role(name, 3, zero, scaling, refuse)


def scalar(name, zero=None, refuse=None) -> Role:
    """A real number (or an array of them, or a sympy expression); ``zero`` and ``refuse`` as for :func:`quaternion`."""
    return _role(name, 1, zero, None, refuse)


def pair(name, parts, split, zero=None, scaling=None) -> Role:
    """A value of two components given in a form of its own (a complex number): ``split(value, name)``
    returns its components, each named by ``parts``; ``zero`` and ``scaling`` apply to them together."""
    return _role(name, 2, zero, scaling, None, split, parts)


def matrix(name) -> Role:
    """A 3×3 matrix of numbers, array_like ``[..., 3, 3]``, read as its nine entries row by row."""
    return _role(name, 9)


def option(name) -> Role:
    """A setting passed to the formula as it is (a tolerance already checked, an axis of an Euler sequence)."""
    return _role(name, 0)


def unchanged(f, results, k, columns):
    """The scaling of an argument whose size the result ignores (a direction: rotate, normalized, slerp …)."""
    return results


def power(degree):
    """The scaling of an argument of which the result is homogeneous of ``degree``: r(2ᵏq) = 2^(degree·k) r(q)."""
    def undo(f, results, k, columns):
        return tuple(f.ldexp(r, -degree * k) for r in results)
    return undo


def logarithm(f, results, k, columns):
    """The scaling of log q: log(2ᵏ q) = log q + [k ln 2, 0]."""
    return (results[0] - k * LN2,) + tuple(results[1:])


def real_power(f, results, k, columns):
    """The scaling of q^t (the exponent t is the column after q's four): (2ᵏq)^t = 2^(kt) q^t."""
    factor = f.exp(-k * columns[4] * LN2)
    return tuple(r * factor for r in results)


def _matrix_entries(value, name):
    """The nine entries of a matrix ``[..., 3, 3]``, row by row (numbers or sympy)."""
    if isinstance(value, sympy.MatrixBase):
        value = np.array(value.tolist(), dtype=object)
    m = kinds.as_array(value, name)
    if m.ndim < 2 or m.shape[-2:] != (3, 3):
        raise ValueError(f"{name} must have shape (..., 3, 3); got shape {m.shape}.")
    return [m[..., r, c] for r in range(3) for c in range(3)]


def _matrices_of_numbers(value, name, size, atol, exact_message):
    """A matrix argument read as numbers: refused with ``exact_message`` if exact, checked for shape
    ``(..., size, size)`` and finite entries, float64 (float32 kept); and the tolerance ``atol`` resolved
    (by default :func:`quatbook.kinds.half_the_digits` of its float type)."""
    if isinstance(value, sympy.MatrixBase) or kinds.is_exact(
            value if isinstance(value, np.ndarray) else np.asarray(value, dtype=object)):
        raise TypeError(exact_message)
    m = kinds.as_array(value, name)
    if m.ndim < 2 or m.shape[-2:] != (size, size):
        raise ValueError(f"{name} must have shape (..., {size}, {size}); got shape {m.shape}.")
    m = m.astype(np.float32 if m.dtype == np.float32 else np.float64)
    kinds.require_finite_array(m, name)
    return m, kinds.half_the_digits(m.dtype) if atol is None else kinds.tolerance(atol)


def _first_index(bad, m) -> str:
    """' (at index (2,))' for the first True of ``bad`` in a batch of matrices; '' for one matrix."""
    return "" if m.ndim == 2 else f" (at index {tuple(int(i) for i in np.argwhere(bad)[0])})"


def nearest_rotation(value, name, atol):
    """A matrix argument made a rotation: checked (shape, numbers, finite, within ``atol`` of a rotation),
    and, if only nearly orthogonal (drift, rounded entries), replaced by the rotation nearest to it in the
    Frobenius norm, U Vᵀ from its singular value decomposition R = U Σ Vᵀ (its polar factor).

    ``atol`` (how far R Rᵀ may be from I, and det R from 1) defaults to :func:`quatbook.kinds.half_the_digits`.
    """
    m, atol = _matrices_of_numbers(value, name, 3, atol,
                                   "from_matrix needs numbers: its choice of the best-conditioned row and of the nearest "
                                   "rotation cannot be made for sympy entries. Convert with numpy.array(R, dtype=float).")
    entries = [m[..., i, j] for i in range(3) for j in range(3)]
    try:
        gram_error, det_error = ARRAY.evaluate(formulas.rotation_defect, entries, name)
    except OverflowError:  # entries whose squares overflow: a rotation's lie in [−1, 1], so clipped at ±2 they still fail
        gram_error, det_error = ARRAY.evaluate(formulas.rotation_defect, [np.clip(e, -2, 2) for e in entries], name)
    not_rotation = (gram_error > atol) | (det_error > atol)
    if np.any(not_rotation):
        raise ValueError(
            f"{name} is not a rotation{_first_index(not_rotation, m)}: it must be orthonormal (R Rᵀ = I) with determinant +1, "
            f"to within atol = {atol:.3g}. Re-orthonormalise it first, or pass a larger atol."
        )
    drifted = gram_error > 8 * kinds.epsilon(m.dtype)
    if np.any(drifted):
        u, _, vt = np.linalg.svd(m[drifted].astype(np.float64))
        m = m.copy()
        m[drifted] = u @ vt
    return m


def rotation_of_four_dimensions(value, name, atol):
    """A 4×4 matrix argument checked to be a rotation of ℝ⁴: shape ``(..., 4, 4)``, numbers, finite,
    M Mᵀ = I and det M = +1 to within ``atol`` (by default :func:`quatbook.kinds.half_the_digits`)."""
    m, atol = _matrices_of_numbers(value, name, 4, atol,
                                   f"{name} must hold numbers: finding its two factors needs from_matrix, which cannot "
                                   "work with sympy entries. Convert with numpy.array(M, dtype=float).")
    gram_error = np.max(np.abs(m @ np.swapaxes(m, -1, -2) - np.eye(4, dtype=m.dtype)), axis=(-2, -1))
    not_rotation = (gram_error > atol) | (np.abs(np.linalg.det(m) - 1) > atol)
    if np.any(not_rotation):
        raise ValueError(f"{name} is not a rotation of ℝ⁴{_first_index(not_rotation, m)}: it must be orthonormal (M Mᵀ = I) with "
                         f"determinant +1, to within atol = {atol:.3g}. A determinant of −1 is a reflection, "
                         "p ↦ a p* b, which no pair of factors a p b gives.")
    return m


_AXES = "xyz"


def euler_axes(seq):
    """The axis indices (0, 1, 2 for x, y, z) of an Euler sequence such as ``"ZYX"``, and whether it is intrinsic
    (upper case) or extrinsic (lower case); a ValueError for anything else."""
    known = _SEQUENCES.get(seq) if type(seq) is str else None
    if known is not None:
        return known
    if not isinstance(seq, str) or len(seq) != 3 or not (seq.isupper() or seq.islower()) \
            or any(a not in _AXES for a in seq.lower()) or seq[0] == seq[1] or seq[1] == seq[2]:
        raise ValueError(
            f"seq must be three axes from 'xyz' (extrinsic) or 'XYZ' (intrinsic), with no axis twice "
            f"in a row, such as 'ZYX' or 'zxz'; got {seq!r}."
        )
    _SEQUENCES[seq] = known = tuple(_AXES.index(a) for a in seq.lower()), seq.isupper()
    return known


#: The sequences read so far (at most 24), so that a call in a loop reads its string once.
_SEQUENCES = {}


# ------------------------------------------------------------------------------ returns
class Shape:
    """How the components a formula returns leave the core: as a vector, a scalar, a matrix …"""

    def __init__(self, name, size, build):
        self.name, self.size, self.build = name, size, build

    def __repr__(self):
        return f"<returns {self.name}>"


#: A vector, ndarray ``(..., 3)`` (an object array for exact input).
VECTOR = Shape("vector", 3, lambda kind, c: kind.stack(c))
#: A scalar: a Python float for one float64 value, an ndarray (or numpy scalar) for a batch or float32, sympy for exact.
SCALAR = Shape("scalar", 1, lambda kind, c: kind.scalar(c[0]))
#: A 3×3 matrix, ndarray ``(..., 3, 3)``; a ``sympy.Matrix`` for one exact value.
MATRIX = Shape("matrix", 9, lambda kind, c: kind.matrix(c, 3))
#: A 4×4 matrix, ndarray ``(..., 4, 4)``; a ``sympy.Matrix`` for one exact value.
MATRIX_4 = Shape("4×4 matrix", 16, lambda kind, c: kind.matrix(c, 4))


def _build(returns, kind, results, arrays_only):
    """The results shaped by ``returns``: a Shape, a Value subclass (or an array ``[..., n]`` of its
    components when the call's quaternions were all plain arrays), or a tuple of them."""
    if isinstance(returns, tuple):
        out, start = [], 0
        for shape in returns:
            out.append(_build(shape, kind, results[start:start + shape.size], arrays_only))
            start += shape.size
        return tuple(out)
    if isinstance(returns, Shape):
        return returns.build(kind, results)
    if arrays_only:
        return kind.stack(results)
    return returns._trusted(kind, results)


# ------------------------------------------------------------------------------ the guarded formula
def guard(formula, *roles, returns, what: str, numbers_only: str | None = None, undecided: str | None = None,
          refuse=None) -> "Guarded":
    """A formula of :mod:`quatbook.formulas` behind the boundary, called with its arguments in the order of ``roles``.

    Parameters
    ----------
    formula : callable
        ``formula(f, *components)``, with ``f`` the kind's namespace.
    roles : Role
        What each argument is: :func:`quaternion`, :func:`direction`, :func:`vector`, :func:`scalar`,
        :func:`pair`, :func:`matrix` or :func:`option`.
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
    return Guarded(formula, roles, returns, what, numbers_only, undecided, refuse)


class Guarded:
    """A formula behind the boundary (see :func:`guard`); calling it runs the formula on checked arguments."""

    def __init__(self, formula, roles, returns, what, numbers_only, undecided, refuse):
        self.formula, self.roles, self.returns, self.what = formula, roles, returns, what
        self.numbers_only, self.undecided, self.refuse = numbers_only, undecided, refuse
        self.checks, position = [], 0
        for role in roles:
            size = role.size or 1
            if role.zero is not None or role.scaling is not None or role.refuse is not None:
                self.checks.append((position, size, role.zero, role.scaling, role.refuse))
            position += size
        self.careful = bool(self.checks or refuse)
        self.quaternions = [n for n, role in enumerate(roles) if role.size == 4]
        self.value_class = returns if isinstance(returns, type) and issubclass(returns, Value) else None
        self.sizes = tuple(role.size for role in roles)
        #: True when every argument is a quaternion (then the fast road reads them with the quickest check).
        self.values_only = all(role.size == 4 for role in roles) and not self.checks
        #: True when the formula returns only scalars (a tuple of floats on the fast road).
        self.scalars = isinstance(returns, tuple) and all(shape is SCALAR for shape in returns)
        self.__doc__ = f"{formula.__name__}, behind the boundary: {', '.join(role.name for role in roles)}."

    def __repr__(self):
        return f"<{self.formula.__name__} behind the boundary>"

    def __call__(self, *values):
        values_only = self.values_only  # then each argument is a Quaternion (or the general road reads it)
        columns = _value_floats(values) if values_only else _plain_floats(self.sizes, values)
        if columns is None:  # a batch, float32, an exact value, or something to name in an error
            return self._general(values)
        # the fast road: one float64 value, plain Python floats, no numpy
        results = _on_floats(self, columns) if self.careful else FLOAT.evaluate(self.formula, columns, self.what)
        if self.value_class is None:
            return self.build_floats(results)
        if not values_only and self._arrays_only(values):
            return FLOAT.stack(results)
        value = object.__new__(self.value_class)
        _SET_KIND(value, FLOAT)
        _SET_COMPONENTS(value, results if type(results) is tuple else tuple(results))
        return value

    def build_floats(self, results):
        """What a call on plain floats returns, when it is not a Value: a scalar, a tuple of them, a vector …"""
        if self.returns is SCALAR:
            return results[0]
        if self.scalars:
            return tuple(results)
        return _build(self.returns, FLOAT, results, False)

    def _general(self, values):
        """Every other call: read and check the arguments, pair their kinds, run the formula on their road."""
        kind, columns = read(self.roles, values)
        if self.numbers_only is not None:
            kind.refuse(self.numbers_only)
        run = _careful(self.formula, self.checks, self.refuse) if self.careful else self.formula
        try:
            results = kind.evaluate(run, columns, self.what)
        except kinds.Undecidable as error:
            if self.undecided is None:
                raise
            raise TypeError(f"{self.undecided} ({error})") from None
        return _build(self.returns, kind, results, self._arrays_only(values))

    def _arrays_only(self, values) -> bool:
        """True when the call had quaternion arguments and none of them was a Value (they were plain arrays)."""
        for n in self.quaternions:
            if isinstance(values[n], Value):
                return False
        return bool(self.quaternions)


def read(roles, values):
    """The common kind and the components of every argument, converted to it (each named in errors).

    The float type follows numpy's rule: float32 survives only where every numpy float value is
    float32. Plain Python numbers, lists of them, and integer or bool arrays are weak: where they
    meet a quaternion's arrays they take its float type.
    """
    if len(values) != len(roles):
        raise TypeError(f"{len(roles)} arguments expected ({', '.join(r.name for r in roles)}), got {len(values)}.")
    given = [role.components(value) if role.size else (FLOAT, (value,)) for role, value in zip(roles, values)]
    raw = [(v, name) for (kind, parts), role in zip(given, roles) if kind is None
           for v, name in zip(parts, role.names())]
    raw_kind, raw_values = kinds.arguments(*raw) if raw else (FLOAT, [])
    values_kinds = [k for (k, _), role in zip(given, roles) if k is not None and role.size]
    kind = kinds.common_kind(raw_kind, *values_kinds)
    columns, weak, position = [], [], 0
    for (own, parts), role, value in zip(given, roles, values):
        if own is None:
            parts, position = raw_values[position:position + len(parts)], position + len(parts)
            own = raw_kind
            if kind is ARRAY and values_kinds and not _numpy_floats(value):
                weak.extend(range(len(columns), len(columns) + len(parts)))
        if role.size:
            parts = kinds.to_kind(parts, own, kind, role.names())
        columns.extend(parts)
    if weak:
        dtype = np.result_type(*(c for n, c in enumerate(columns) if n not in weak and isinstance(c, (np.ndarray, np.generic))))
        for n in weak:
            columns[n] = np.asarray(columns[n], dtype=dtype)[()]
    shapes, position = [], 0
    for role in roles:  # the batch shapes must broadcast: a clear error naming the two that do not
        size = role.size or 1
        if role.size:
            parts = columns[position:position + size]
            same = all(np.shape(c) == np.shape(parts[0]) for c in parts)
            shapes += [(role.name, np.shape(parts[0]))] if same else list(zip(role.names(), map(np.shape, parts)))
        position += size
    kinds.batch_shape(shapes)
    return kind, columns


def _numpy_floats(value) -> bool:
    """True for a numpy float array or scalar, whose float type counts (numpy's float64 scalar included)."""
    if isinstance(value, (tuple, list)):  # the parts of a complex number, say
        return any(_numpy_floats(v) for v in value)
    return isinstance(value, (np.ndarray, np.floating)) and np.asarray(value).dtype.kind == "f"


#: Ints up to this size become floats on the fast road; a larger one is named by the general road.
_BIG_INT = 2 ** 1000
_SQRT_TINY, _SQRT_HUGE = math.sqrt(kinds.TINY), math.sqrt(kinds.HUGE)


def _value_floats(values):
    """The components of the arguments when each is a single float64 Value (a Quaternion of plain floats), else
    None: the general road then reads them."""
    columns = ()
    try:
        for value in values:
            if value._kind is not FLOAT:
                return None
            columns += value._c  # checked finite when it was built
    except AttributeError:  # not a Value
        return None
    return columns


def _plain_floats(sizes, values):
    """The columns when every argument is one float64 value held as plain Python floats (a single float64
    Quaternion, a float, a list of floats), else None: the general road then reads them."""
    if len(values) != len(sizes):
        return None
    columns = []
    for size, value in zip(sizes, values):
        if isinstance(value, Value):
            if value._kind is not FLOAT or value.size != size:
                return None
            columns += value._c  # checked finite when it was built
        elif size == 0:
            columns.append(value)  # an option
        elif size == 1:
            kind = type(value)
            if kind is float:
                if value - value != 0:  # NaN or infinity: the general road names it
                    return None
                columns.append(value)
            elif kind is int and -_BIG_INT < value < _BIG_INT:
                columns.append(float(value))
            else:
                return None
        else:
            kind = type(value)
            if kind is np.ndarray and value.shape == (size,) and value.dtype == np.float64:
                value = value.tolist()
            elif not isinstance(value, (list, tuple)) or len(value) != size:
                return None
            for c in value:
                if type(c) is float:
                    if c - c != 0:
                        return None
                    columns.append(c)
                elif type(c) is int and -_BIG_INT < c < _BIG_INT:
                    columns.append(float(c))
                else:
                    return None
    return columns


def _on_floats(guarded, columns):
    """The careful checks and the formula on plain floats (:func:`_careful` for one float64 value, faster)."""
    corrections = None
    for start, size, zero, scaling, refusal in guarded.checks:
        if zero is not None or scaling is not None:
            part = columns[start:start + size]
            length = math.hypot(*part)
            if not _SQRT_TINY <= length <= _SQRT_HUGE:
                if length == 0:
                    if zero is not None:
                        raise ValueError(zero)
                elif scaling is not None:
                    k = -math.frexp(max([abs(c) for c in part]))[1]
                    columns[start:start + size] = [math.ldexp(c, k) for c in part]
                    corrections = (corrections or []) + [(scaling, k)]
        if refusal is not None and refusal[0](FLOAT, *columns[start:start + size])[0]:
            raise ValueError(refusal[1])
    if guarded.refuse is not None and guarded.refuse[0](FLOAT, *columns)[0]:
        raise ValueError(guarded.refuse[1])
    if corrections is None:
        return FLOAT.evaluate(guarded.formula, columns, guarded.what)

    def corrected(f, *columns):
        results = guarded.formula(f, *columns)
        for scaling, k in corrections:
            results = scaling(f, results, k, columns)
        return results

    return FLOAT.evaluate(corrected, columns, guarded.what)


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
            results = scaling(f, results, k, columns)
        return results

    return run
