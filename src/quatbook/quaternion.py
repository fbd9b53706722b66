"""The quaternion q = s + xi + yj + zk = [s, v] and its algebra (article §5).

Conventions: Hamilton's i² = j² = k² = ijk = −1 with ij = k; scalar first,
``[s, x, y, z]``. A :class:`Quaternion` holds four components of one kind (see
:mod:`quatbook._kinds`): plain floats for a single float64 quaternion, numpy
arrays for a batch of shape ``(...)`` or for float32, sympy expressions for
exact work. The components are copied when the quaternion is built and can
never change afterwards.

The formulas at the bottom of this module (:func:`hamilton_product` and its
neighbours) are written once, with ``+ − × ÷`` and the functions of the kind
they are given, and serve all three kinds.
"""

from __future__ import annotations

import math
import numbers

import numpy as np
import sympy

from . import _kinds
from ._kinds import ARRAY, EXACT, FLOAT, HUGE, TINY, in_safe_range

#: Large batches are computed :data:`BLOCK` quaternions at a time (see :func:`elementwise`).
#: 16000 float64 numbers are 125 KiB: the formula's temporaries stay in the processor's
#: cache, and they are just under the 128 KiB above which the C library's malloc may
#: hand out fresh pages from the operating system (slow) instead of reusing its own.
BLOCK = 16000

_NAMES = ("the scalar part s", "the component x", "the component y", "the component z")


class UnsafeBlock(Exception):
    """Raised by :func:`elementwise` when ``check`` refuses the input: the caller then takes its careful path."""


def elementwise(formula, *components, stacked: bool = False, prepare=None):
    """Evaluate ``formula(*components)``, one formula for every element, block by block.

    ``formula`` takes components (numbers, arrays or sympy expressions) and
    returns a tuple of results, e.g. the four components of a product. Written
    on whole arrays, a formula with thirty operations makes thirty passes over
    memory, each with a temporary array as large as the batch. For a large
    batch this function instead runs the very same formula on consecutive
    blocks of :data:`BLOCK` elements, whose temporaries stay in the processor's
    cache; the numbers are exactly those of one call on the whole batch.
    Sympy expressions, single numbers and small batches are passed straight to
    ``formula``. Formulas never raise: inputs are checked at the boundary.

    Parameters
    ----------
    formula : callable
        ``formula(*components) -> tuple`` computing each element from the same
        element of every input (no reductions across the batch).
    components : numbers or arrays
        Broadcast together like numpy arrays.
    stacked : bool
        Return one array with the results on a new last axis, written block by
        block (so a 3×3 matrix needs no separate stacking pass).
    prepare : callable, optional
        ``prepare(*components) -> tuple or None``, run on each block (while it is in
        the cache) before the formula: the validation of the boundary, done in the same
        pass. It returns values that the formula takes after the components (such as
        a checked |q|²), or None to refuse the block, which raises :class:`UnsafeBlock`
        so that the caller can take a slower, careful path (e.g. scaled norms).
    """
    if any(isinstance(c, np.ndarray) and c.ndim and c.dtype != object for c in components):
        shape = np.broadcast_shapes(*(np.shape(c) for c in components))
        size = math.prod(shape)
        if size > 2 * BLOCK:
            return _in_blocks(formula, components, shape, size, stacked, prepare)
    if prepare is not None:
        extra = prepare(*components)
        if extra is None:
            raise UnsafeBlock
        components = components + extra
    results = formula(*components)
    if stacked:
        return np.stack(np.broadcast_arrays(*results), axis=-1)
    return results


def _in_blocks(formula, components, shape, size, stacked, prepare):
    """The loop of :func:`elementwise`: flatten the batch, run ``formula`` on each block, gather."""
    flat = [c if np.ndim(c) == 0 else np.broadcast_to(c, shape).reshape(-1) for c in components]
    out = None
    for start in range(0, size, BLOCK):
        block = slice(start, start + BLOCK)
        parts = [c if np.ndim(c) == 0 else c[block] for c in flat]
        if prepare is not None:
            extra = prepare(*parts)
            if extra is None:
                raise UnsafeBlock
            parts += extra
        results = formula(*parts)
        if out is None:  # one buffer for all the results, k contiguous rows (written fast, without strides)
            out = np.empty((len(results), size), np.result_type(*results))
        for k, result in enumerate(results):
            out[k, block] = result
    if stacked:  # the results on a last axis: a transposed view of the rows, no copy
        return out.T.reshape(shape + (len(out),))
    return tuple(row.reshape(shape) for row in out)


def norm_squared_in_range(s, x, y, z, *others):
    """A ``prepare`` for :func:`elementwise`: ``(|q|²,)`` of the first four components, or None
    unless |q|² lies where unscaled formulas are accurate (which also means q ≠ 0)."""
    with np.errstate(over="ignore", under="ignore"):  # out of range is found below, and handled by the caller
        n2 = s * s + x * x + y * y + z * z
    return (n2,) if in_safe_range(n2) else None


def _frozen(kind, components):
    """Components of one kind, broadcast to one shape and read-only (arrays) or left as they are."""
    if kind is FLOAT:
        return tuple(components)
    if kind is EXACT:
        if not any(isinstance(c, np.ndarray) for c in components):
            return tuple(components)
        shape = np.broadcast_shapes(*(np.shape(c) for c in components))
        out = []
        for c in components:
            a = np.empty(shape, dtype=object)
            a[...] = c
            out.append(_read_only_view(a))
        return tuple(out)
    shapes = [np.shape(c) for c in components]
    if not shapes[0] and all(s == () for s in shapes):
        dtype = np.result_type(*components)
        return tuple(dtype.type(c) for c in components)  # numpy scalars (float32) are immutable
    shape = np.broadcast_shapes(*shapes)
    out = []
    for c in components:
        if np.shape(c) != shape:
            c = np.broadcast_to(c, shape)  # a read-only view
        else:
            c = _read_only_view(c)
        out.append(c)
    return tuple(out)


def _read_only_view(array):
    """A read-only view of a read-only array: numpy refuses to make it writeable again."""
    if array.flags.writeable:
        array.flags.writeable = False
    view = array.view()
    view.flags.writeable = False
    return view


def _kind_of_pair(a, b):
    """The kind of a result made from two kinds (numbers mix freely; exact absorbs whole numbers)."""
    if a is b:
        return a
    if EXACT in (a, b):
        return EXACT
    return ARRAY


def as_float64_if_float(kind, components):
    """A single float64 quaternion (or vector) as numpy float64 scalars, so that meeting a float32
    batch gives float64, as numpy would for a float64 array (plain floats would leave it float32)."""
    if kind is FLOAT:
        return tuple(np.float64(c) for c in components)
    return components


def _to_exact(components, kind, what):
    """Components of another kind, made exact under the mixing rule of :mod:`quatbook._kinds`."""
    if kind is EXACT:
        return components
    return tuple(_kinds.exact(np.asarray(c) if kind is ARRAY else c, f"{what}, {name}") for c, name in zip(components, _NAMES))


def _scalar_argument(value, what="the scalar"):
    """Read a scalar factor λ (a number, an array of numbers or a sympy expression)."""
    return _kinds.arguments((value, what))


class Quaternion:
    """A quaternion q = [s, v] = s + xi + yj + zk (eq. 24 and eq. 28).

    Parameters
    ----------
    s, x, y, z : number, array_like or sympy expression
        The scalar part ``s`` and the vector part ``v = (x, y, z)``. Arrays
        broadcast against each other like numpy arrays, so one ``Quaternion``
        can hold a batch of shape ``(...)``. Ints and bools become floats;
        float32 arrays stay float32; sympy expressions make an exact quaternion.

    Raises
    ------
    TypeError
        If a component is not a real number or sympy expression (complex, str, None …),
        or mixes a float with an exact value.
    ValueError
        If a component is NaN or infinite.

    Examples
    --------
    >>> i, j, k = Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0), Quaternion(0, 0, 0, 1)
    >>> i * j * k
    Quaternion(-1, 0, 0, 0)
    >>> Quaternion(1, 2, 3, "4")
    Traceback (most recent call last):
    ...
    TypeError: the component z must be a real number, an array of real numbers or a sympy expression; got str '4'.
    """

    __slots__ = ("_c", "_kind")
    __array_ufunc__ = None  # so that ``ndarray * Quaternion`` calls Quaternion.__rmul__

    def __init__(self, s, x=0, y=0, z=0):
        try:
            self._c
        except AttributeError:
            self._kind, self._c = _read_components((s, x, y, z), _NAMES)
        else:
            raise TypeError("a Quaternion cannot be changed once built: make a new one instead.")

    @classmethod
    def _make(cls, kind, components) -> "Quaternion":
        """A quaternion from trusted components (results of the core's own formulas)."""
        q = object.__new__(cls)
        q._c = _frozen(kind, components) if kind is not FLOAT else tuple(components)
        q._kind = kind
        return q

    # ----------------------------------------------------------------- building
    @classmethod
    def from_array(cls, array) -> "Quaternion":
        """Build from ``array[..., 4]`` holding ``[s, x, y, z]`` on its last axis (the ordered pair [s, v] of eq. 28, scalar first).

        Raises
        ------
        ValueError
            If the last axis does not have 4 entries, or an entry is NaN or infinite.
        TypeError
            If the entries are not real numbers or sympy expressions.
        """
        return _named(_kinds.last_axis(array, 4, "the quaternion array"), "the quaternion array")

    @classmethod
    def from_scalar_vector(cls, s, v) -> "Quaternion":
        """Build the ordered pair [s, v] of eq. 28 from a scalar and ``v[..., 3]``."""
        kind, c = _read_components((s, *_kinds.last_axis(v, 3, "the vector part")),
                                   (_NAMES[0], "the vector part: x", "the vector part: y", "the vector part: z"))
        return cls._make(kind, c)

    @classmethod
    def pure(cls, v) -> "Quaternion":
        """The pure quaternion [0, v] of eq. 44, for ``v[..., 3]``."""
        return cls.from_scalar_vector(0, v)

    @classmethod
    def from_axis_angle(cls, axis, angle) -> "Quaternion":
        """The rotation quaternion q = [cos θ/2, sin θ/2 v̂] (eq. 88). See :func:`quatbook.rotation.from_axis_angle`."""
        return _rotation.from_axis_angle(axis, angle)

    @classmethod
    def from_matrix(cls, matrix) -> "Quaternion":
        """The unit quaternion of a 3×3 rotation matrix (§8). See :func:`quatbook.rotation.from_matrix`."""
        return _rotation.from_matrix(matrix)

    @classmethod
    def from_euler(cls, yaw, pitch, roll, seq: str = "ZYX") -> "Quaternion":
        """The quaternion of three Euler angles (§8), by default intrinsic z-y′-x″. See :func:`quatbook.euler.from_euler`."""
        return _euler.from_euler(yaw, pitch, roll, seq=seq)

    @classmethod
    def identity(cls) -> "Quaternion":
        """The identity [1, 0] = 1 of eq. 63, which rotates nothing."""
        return cls._make(FLOAT, (1.0, 0.0, 0.0, 0.0))

    # -------------------------------------------------------------- looking in
    s = property(lambda self: self._c[0], doc="The scalar part s (read-only).")
    x = property(lambda self: self._c[1], doc="The i component (read-only).")
    y = property(lambda self: self._c[2], doc="The j component (read-only).")
    z = property(lambda self: self._c[3], doc="The k component (read-only).")

    @property
    def components(self) -> tuple:
        """The tuple ``(s, x, y, z)``."""
        return self._c

    @property
    def scalar(self):
        """The scalar part ``s``, with shape ``(...)``."""
        return self._c[0]

    @property
    def vector(self):
        """The vector part ``v = (x, y, z)`` with shape ``(..., 3)`` (an object array for sympy)."""
        return _stack(self._kind, self._c[1:])

    @property
    def shape(self) -> tuple:
        """The batch shape ``(...)``; ``()`` for a single quaternion."""
        return () if self._kind is FLOAT else np.shape(self._c[0])

    @property
    def dtype(self):
        """``numpy.float64``, ``numpy.float32``, or ``object`` for an exact quaternion."""
        if self._kind is FLOAT:
            return np.dtype(np.float64)
        if self._kind is EXACT:
            return np.dtype(object)
        return np.result_type(self._c[0])

    @property
    def is_symbolic(self) -> bool:
        """True when the components are sympy expressions (the exact kind)."""
        return self._kind is EXACT

    def as_array(self) -> np.ndarray:
        """The components as a new array ``[..., 4]``, scalar first as in eq. 28 (an object array for sympy)."""
        return _stack(self._kind, self._c)

    def __len__(self) -> int:
        if not self.shape:
            raise TypeError("a single quaternion has no length; only a batch of quaternions has one")
        return self.shape[0]

    def __getitem__(self, index) -> "Quaternion":
        """Index the batch, e.g. ``q[0]`` or ``q[2:5]``."""
        if not self.shape:
            raise TypeError("a single quaternion cannot be indexed; use q.components or q.as_array()")
        parts = [c[index] for c in self._c]
        if self._kind is EXACT:
            return Quaternion._make(EXACT, parts)
        if all(np.ndim(p) == 0 for p in parts) and self.dtype == np.float64:
            return Quaternion._make(FLOAT, [float(p) for p in parts])
        return Quaternion._make(ARRAY, [np.array(p) if np.ndim(p) else p for p in parts])

    def __iter__(self):
        for n in range(len(self)):
            yield self[n]

    def __repr__(self) -> str:
        if self.shape:
            return f"Quaternion(shape={self.shape})\n{self.as_array()!r}"

        def show(c):
            if isinstance(c, (float, np.floating)) and float(c).is_integer():
                return repr(int(c)) if abs(c) < 1e15 else repr(float(c))
            return repr(c.item()) if isinstance(c, np.generic) else repr(c)

        return "Quaternion(" + ", ".join(show(c) for c in self._c) + ")"

    def _repr_latex_(self):
        """Show an exact quaternion as s + xi + yj + zk in notebooks."""
        if self._kind is not EXACT or self.shape:
            return None
        i, j, k = sympy.symbols("i j k", commutative=False)
        s, x, y, z = self._c
        return "$" + sympy.latex(s + x * i + y * j + z * k, order="none") + "$"

    # ---------------------------------------------------------- the operations
    def _pair(self, other):
        """The kind and the components of self and another quaternion, made compatible."""
        a, b = self._c, other._c
        kind = _kind_of_pair(self._kind, other._kind)
        if kind is EXACT:
            a = _to_exact(a, self._kind, "the left quaternion")
            b = _to_exact(b, other._kind, "the right quaternion")
        elif kind is ARRAY:
            a, b = as_float64_if_float(self._kind, a), as_float64_if_float(other._kind, b)
        return kind, a, b

    def _with_scalar(self, value):
        """The kind, own components and a scalar λ converted to a common kind."""
        kind, (lam,) = _scalar_argument(value)
        kind = _kind_of_pair(self._kind, kind)
        c = self._c
        if kind is EXACT:
            c = _to_exact(c, self._kind, "the quaternion")
            lam = _kinds.exact(np.asarray(lam) if isinstance(lam, np.ndarray) else lam, "the scalar")
        elif kind is ARRAY:
            c = as_float64_if_float(self._kind, c)  # a float64 quaternion keeps float64 against a float32 λ
        return kind, c, lam

    def __add__(self, other):
        """q_a + q_b = [s_a + s_b, a + b] (eq. 30); q + λ adds λ to the scalar part (eq. 43)."""
        if isinstance(other, Quaternion):
            kind, a, b = self._pair(other)
            return _checked(kind, (a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]), "q + p")
        if _is_scalar_like(other):
            kind, (s, x, y, z), lam = self._with_scalar(other)
            return _checked(kind, (s + lam, x, y, z), "q + λ")
        return NotImplemented

    __radd__ = __add__

    def __sub__(self, other):
        """q_a − q_b = [s_a − s_b, a − b] (eq. 30)."""
        if isinstance(other, Quaternion):
            kind, a, b = self._pair(other)
            return _checked(kind, (a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]), "q − p")
        if _is_scalar_like(other):
            kind, (s, x, y, z), lam = self._with_scalar(other)
            return _checked(kind, (s - lam, x, y, z), "q − λ")
        return NotImplemented

    def __rsub__(self, other):
        if _is_scalar_like(other):
            kind, (s, x, y, z), lam = self._with_scalar(other)
            return _checked(kind, (lam - s, -x, -y, -z), "λ − q")
        return NotImplemented

    def __neg__(self):
        """−q = [−s, −v]: for a unit quaternion, the same rotation as q."""
        s, x, y, z = self._c
        return Quaternion._make(self._kind, (-s, -x, -y, -z))

    def __pos__(self):
        return self

    def __mul__(self, other):
        """The Hamilton product q_a q_b (eq. 31), or λq = [λs, λv] for a scalar λ (eq. 42).

        Written out component by component (eq. 31)::

            s = s_a s_b − x_a x_b − y_a y_b − z_a z_b
            x = s_a x_b + s_b x_a + y_a z_b − y_b z_a
            y = s_a y_b + s_b y_a + z_a x_b − z_b x_a
            z = s_a z_b + s_b z_a + x_a y_b − x_b y_a

        which is the compact form [s_a s_b − a·b, s_a b + s_b a + a × b] (eq. 38).
        """
        if isinstance(other, Quaternion):
            if self._kind is FLOAT and other._kind is FLOAT:  # the fast path: plain floats
                return _checked(FLOAT, hamilton_product(*self._c, *other._c), "q p")
            kind, a, b = self._pair(other)
            with np.errstate(over="ignore", invalid="ignore"):  # an overflow is reported by _checked, below
                product = elementwise(hamilton_product, *a, *b)
            return _checked(kind, product, "q p")
        if _is_scalar_like(other):
            kind, (s, x, y, z), lam = self._with_scalar(other)
            return _checked(kind, (s * lam, x * lam, y * lam, z * lam), "λ q")
        return NotImplemented

    def __rmul__(self, other):
        """λq = [λs, λv] (eq. 42) for a scalar or an array of scalars λ."""
        if _is_scalar_like(other):
            kind, (s, x, y, z), lam = self._with_scalar(other)
            return _checked(kind, (lam * s, lam * x, lam * y, lam * z), "λ q")
        return NotImplemented

    def __truediv__(self, other):
        """q / λ = [s/λ, v/λ] for a scalar λ (the division of eq. 58).

        Raises
        ------
        ValueError
            If λ is zero (anywhere in an array of λ).
        """
        if isinstance(other, Quaternion):
            raise TypeError(
                "q / p is ambiguous for quaternions because the product does not commute: "
                "write q * p.inverse() or p.inverse() * q."
            )
        if _is_scalar_like(other):
            kind, (s, x, y, z), lam = self._with_scalar(other)
            require_nonzero(kind, lam, "cannot divide a quaternion by zero")
            return _checked(kind, (s / lam, x / lam, y / lam, z / lam), "q / λ")
        return NotImplemented

    def __rtruediv__(self, other):
        raise TypeError(
            "λ / q is ambiguous for quaternions: write λ * q.inverse() for the inverse of eq. 62."
        )

    def __pow__(self, t):
        """The real power q^t = exp(t log q) (eq. 91), for any non-zero q and real t.

        For the zero quaternion, 0^t = 0 when t > 0 (so ``Quaternion(0, 0, 0, 0) ** 2`` is zero);
        0^t for t ≤ 0 is undefined and raises ``ValueError``.
        """
        if isinstance(t, Quaternion):
            raise TypeError("a quaternion can only be raised to a real power t.")
        kind, (t_value,) = _scalar_argument(t, "the exponent t")
        if kind is EXACT and self._kind is not EXACT:  # an exact power of a whole-number quaternion is exact
            return Quaternion._make(EXACT, _to_exact(self._c, self._kind, "the quaternion")) ** t_value
        zero = self._zero_mask()
        if not np.any(zero):
            return (t_value * self.log()).exp()
        if kind is EXACT or self._kind is EXACT:
            positive = EXACT.decide(t_value > 0, "0 ** t is defined only for t > 0")
        else:
            positive = np.asarray(t_value) > 0
        if not np.all(positive | ~np.asarray(zero)):
            raise ValueError("0 ** t is undefined for t ≤ 0: 0⁰ and negative powers of the zero quaternion do not exist.")
        f = self._kind
        s, x, y, z = self._c
        safe = Quaternion._make(f, (f.where(zero, 1, s), x, y, z))  # any non-zero value will do where q = 0
        power = (t * safe.log()).exp()
        return Quaternion._make(power._kind, tuple(power._kind.where(zero, 0 * c, c) for c in power._c))

    def __eq__(self, other):
        """Exact equality of all components (use :meth:`isclose` for floats)."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        if EXACT in (self._kind, other._kind):
            _, a, b = self._pair(other)
            return all(np.all(simplifies_to_zero(p - q)) for p, q in zip(a, b))
        return bool(np.array_equal(self.as_array(), other.as_array()))

    __hash__ = None

    # ------------------------------------------------------------ §5.4 – §5.14
    def conjugate(self) -> "Quaternion":
        """The conjugate q* = [s, −v] (eq. 53)."""
        s, x, y, z = self._c
        return Quaternion._make(self._kind, (s, -x, -y, -z))

    def norm_squared(self):
        """|q|² = s² + x² + y² + z² = q q* (eq. 54 and eq. 57).

        Raises ``OverflowError`` where |q|² exceeds the largest float (|q| > 1.3e154): use :meth:`norm`.
        """
        (n2,) = elementwise(_norm_squared, *self._c)
        _check_result(self._kind, (n2,), "|q|²")
        return n2

    def norm(self):
        """The norm |q| = √(s² + v²) (eq. 56), scaled so that no finite q overflows or underflows."""
        return _norm(self._kind, self._c)

    def normalized(self) -> "Quaternion":
        """The unit quaternion q / |q| (eq. 58).

        Raises
        ------
        ValueError
            If q (or any quaternion of a batch) is zero: it has no direction.
        """
        kind = self._kind
        if kind is FLOAT:
            s, x, y, z = self._c
            n2 = s * s + x * x + y * y + z * z
            if TINY <= n2 <= HUGE:  # the fast path; else scale first, below
                r = 1 / math.sqrt(n2)
                return Quaternion._make(FLOAT, (s * r, x * r, y * r, z * r))
        elif kind is ARRAY:
            try:
                return Quaternion._make(ARRAY, elementwise(_normalized(ARRAY), *self._c, prepare=norm_squared_in_range))
            except UnsafeBlock:
                pass
        c, n2 = _direction(self, "cannot normalise the zero quaternion: it has no direction")
        return Quaternion._make(kind, elementwise(_normalized(kind), *c, n2))

    def inverse(self) -> "Quaternion":
        """The inverse q⁻¹ = q* / |q|² (eq. 62), so that q q⁻¹ = 1 (eq. 63).

        For a unit quaternion this is just the conjugate (eq. 66).

        Raises
        ------
        ValueError
            If q is zero: the zero quaternion has no inverse.
        OverflowError
            If |q| is so small (below about 1e-308) that 1/|q| is not a float.
        """
        kind = self._kind
        if kind is FLOAT:
            s, x, y, z = self._c
            n2 = s * s + x * x + y * y + z * z
            if TINY <= n2 <= HUGE:  # the fast path: 1/|q|² cannot overflow
                return Quaternion._make(FLOAT, _inverse(s, x, y, z, n2))
        elif kind is ARRAY:
            try:
                return Quaternion._make(ARRAY, elementwise(_inverse, *self._c, prepare=norm_squared_in_range))
            except UnsafeBlock:
                pass
        c, n2, scale = _direction(self, "the zero quaternion has no inverse (|q|² = 0 in q* / |q|²)", with_scale=True)
        if scale is None:
            return Quaternion._make(kind, elementwise(_inverse, *c, n2))
        # q = scale·c, so q⁻¹ = (c*/|c|²)/scale: divided last, so that a huge scale cannot overflow |c|²·scale
        return _checked(kind, tuple(v / scale for v in elementwise(_inverse, *c, n2)), "q⁻¹")

    def dot(self, other: "Quaternion"):
        """The dot product q₁·q₂ = s₁s₂ + x₁x₂ + y₁y₂ + z₁z₂ (eq. 67)."""
        kind, a, b = self._pair(as_quaternion(other, "the other quaternion"))
        value = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
        _check_result(kind, (value,), "q₁·q₂")
        return value

    def angle_to(self, other: "Quaternion"):
        """The angle Ω between two quaternions as 4-vectors: cos Ω = q₁·q₂ / (|q₁||q₂|) (eq. 68).

        Computed as 2 atan2(|q̂₁ − q̂₂|, |q̂₁ + q̂₂|) for numbers (accurate near 0 and π,
        where acos loses half the digits); as acos(q̂₁·q̂₂) for exact input.

        Raises
        ------
        ValueError
            If either quaternion is zero.
        """
        a = self.normalized()
        b = as_quaternion(other, "the other quaternion").normalized()
        kind, a, b = a._pair(b)
        return sphere_angle(kind, a, b)

    def is_real(self, atol: float = 1e-12):
        """True where q = [s, 0] (eq. 39)."""
        return _is_zero(self.x, atol) & _is_zero(self.y, atol) & _is_zero(self.z, atol)

    def is_pure(self, atol: float = 1e-12):
        """True where q = [0, v] (eq. 44)."""
        return _is_zero(self.s, atol)

    def is_unit(self, atol: float = 1e-12):
        """True where |q| = 1 (a unit quaternion, §5.8 and eq. 58; every rotation quaternion is one)."""
        n = self.norm()
        return _is_zero(n * n - 1 if self._kind is EXACT else n - 1, atol)

    def isclose(self, other, atol: float = 1e-9, rotation: bool = False):
        """True where the two quaternions are within ``atol`` of each other (as 4-vectors).

        With ``rotation=True``, q and −q count as equal, as they stand for the same rotation.
        """
        return _rotation.isclose(self, other, atol=atol, rotation=rotation)

    def _zero_mask(self):
        """True where q is the zero quaternion (a bool, or a bool array for a batch)."""
        if self._kind is FLOAT:
            return not any(self._c)
        if self._kind is EXACT:
            (n2,) = _norm_squared(*self._c)
            return np.vectorize(lambda v: v.is_zero is True, otypes=[bool])(np.asarray(n2, dtype=object))[()]
        s, x, y, z = self._c
        return (s == 0) & (x == 0) & (y == 0) & (z == 0)

    # ---------------------------------------------------------- exp, log, power
    def exp(self) -> "Quaternion":
        """The exponential exp([s, v]) = e^s [cos|v|, sin|v| v̂] (eq. 92, for any quaternion).

        The article states the pure case exp([0, αv̂]) = [cos α, sin α v̂]; the
        factor e^s handles a non-zero scalar part. ``sin|v| v̂`` is computed as
        ``sinc|v| · v`` with sinc x = sin x / x, which is 1 at 0, so exp(0) = 1 with no NaN.

        Raises
        ------
        OverflowError
            If e^s is larger than the largest float (s > 709.78).
        """
        kind = self._kind
        if kind is not EXACT:
            s = self._c[0]
            if np.any(np.asarray(s) > 709.78):
                raise OverflowError(f"exp(q) overflows: the scalar part s = {np.max(s)} makes e^s larger than any float.")
            try:
                _norm(kind, self._c[1:] + (0 * s,))  # |v|, the angle of cos |v| and sin |v|
            except OverflowError:
                raise OverflowError("exp(q) cannot be computed: |v| is beyond the largest float (1.8e308).") from None
        return _checked(kind, _exponential(kind, *self._c), "exp q")

    def log(self) -> "Quaternion":
        """The logarithm log q = [ln|q|, v̂ acos(s/|q|)] (eq. 93, for any non-zero quaternion).

        For a unit quaternion [cos α, sin α v̂] this is the article's [0, α v̂].
        For numbers the angle acos(s/|q|) is computed as atan2(|v|, s), the same
        number but accurate near 0 and π; exact input uses acos as written. A
        negative real quaternion [s, 0] has many logarithms; this one returns [ln|s|, π i].

        Raises
        ------
        ValueError
            If q is zero: log 0 is undefined.
        """
        c, n2, scale = _direction(self, "the logarithm of the zero quaternion is undefined", with_scale=True)
        return Quaternion._make(self._kind, _logarithm(self._kind, c, n2, scale))

    # ----------------------------------------------------------- rotation (§6)
    def rotate(self, v):
        """Rotate ``v[..., 3]``: the vector part of q [0, v] q⁻¹ (eq. 86–88). See :func:`quatbook.rotation.rotate`."""
        return _rotation.rotate(self, v)

    def to_matrix(self):
        """The 3×3 rotation matrix of q (the matrix form of eq. 86–88). See :func:`quatbook.rotation.to_matrix`."""
        return _rotation.to_matrix(self)

    def to_axis_angle(self):
        """The axis v̂ and angle θ with q = ±[cos θ/2, sin θ/2 v̂] (eq. 88 read backwards). See :func:`quatbook.rotation.to_axis_angle`."""
        return _rotation.to_axis_angle(self)

    def to_euler(self, seq: str = "ZYX"):
        """Euler angles of q (§8); by default the intrinsic z-y′-x″ (yaw, pitch, roll). See :func:`quatbook.euler.to_euler`."""
        return _euler.to_euler(self, seq=seq)


# ------------------------------------------------------------------ helpers of the class
def _is_scalar_like(value) -> bool:
    """True for what may be a scalar factor λ (a number, array or sympy value); the kinds decide the rest."""
    return not isinstance(value, Quaternion) and (
        isinstance(value, (numbers.Number, np.ndarray, np.generic, sympy.Basic, list, tuple)) or value is None
    )


def _stack(kind, components):
    """Put components on a new last axis: a float array, or an object array for exact ones."""
    if kind is FLOAT:
        return np.array(components)
    if kind is EXACT:
        shape = np.shape(components[0])
        out = np.empty(shape + (len(components),), dtype=object)
        for n, c in enumerate(components):
            out[..., n] = c
        return out
    return np.stack(np.broadcast_arrays(*components), axis=-1)


def _check_result(kind, values, what):
    """Raise ``OverflowError`` if a numeric result overflowed (finite input, infinite output)."""
    if kind is FLOAT:
        # a finite sum means every term is finite; only an infinite one needs a closer look
        if not math.isfinite(sum(values)) and not all(math.isfinite(v) for v in values):
            raise OverflowError(f"{what} overflows: the result is larger than the largest float (1.8e308).")
    elif kind is ARRAY:
        for v in values:
            index = _kinds.first_bad(np.asarray(v))
            if index is not None:
                where = f" at index {index}" if np.ndim(v) else ""
                raise OverflowError(f"{what} overflows{where}: the result is larger than the largest float.")


def _checked(kind, components, what) -> Quaternion:
    """A quaternion of results, after checking that none overflowed."""
    _check_result(kind, components, what)
    return Quaternion._make(kind, components)


def require_nonzero(kind, value, message):
    """Raise ``ValueError(message)``, naming the first index of a batch, where ``value`` is zero
    (for exact input: provably zero)."""
    zero = kind.is_zero(value)
    if np.any(zero):
        raise ValueError(message + _at_first(zero) + ".")


def _norm(kind, c):
    """|q| (eq. 56) without overflow or underflow: plain for exact input, scaled for numbers."""
    if kind is FLOAT:
        norm = math.hypot(*c)
        _check_result(FLOAT, (norm,), "|q|")
        return norm
    with np.errstate(over="ignore", under="ignore"):  # an |q|² out of range is rescaled below
        (n2,) = elementwise(_norm_squared, *c)
    if kind is EXACT:
        return EXACT.sqrt(n2)
    if in_safe_range(n2):
        return np.sqrt(n2)
    m = ARRAY.largest(*c)
    safe = np.where(m > 0, m, 1.0)
    with np.errstate(over="ignore"):  # |q| itself may be beyond the largest float: reported just below
        norm = m * np.sqrt(_norm_squared(*(x / safe for x in c))[0])
    _check_result(ARRAY, (norm,), "|q|")
    return norm


def _direction(q, zero_message, with_scale=False):
    """Components of q (rescaled if |q|² would overflow or underflow) and their |q|², checked non-zero.

    Returns ``(components, n2)``, or ``(components, n2, scale)`` with q = scale · components;
    ``scale`` is 1.0 for numbers left as they were (None for an unscaled batch, 1 for exact input).
    Raises ``ValueError(zero_message)``, with the first index for a batch, if q is zero.
    """
    kind, c = q._kind, q._c
    if kind is FLOAT:
        n2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]
        scale = 1.0
        if not in_safe_range(n2):
            scale = max(abs(v) for v in c)
            if scale == 0:
                raise ValueError(zero_message + ".")
            c = tuple(v / scale for v in c)
            n2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]
        return (c, n2, scale) if with_scale else (c, n2)
    with np.errstate(over="ignore", under="ignore"):  # an |q|² out of range is rescaled below
        (n2,) = elementwise(_norm_squared, *c)
    if kind is EXACT:
        require_nonzero(EXACT, n2, zero_message)
        return (c, n2, sympy.Integer(1)) if with_scale else (c, n2)
    scale = None
    if not in_safe_range(n2):
        scale = ARRAY.largest(*c)
        require_nonzero(ARRAY, scale, zero_message)
        c = tuple(v / scale for v in c)
        (n2,) = elementwise(_norm_squared, *c)
    return (c, n2, scale) if with_scale else (c, n2)


def _at_first(flags) -> str:
    if np.ndim(flags) == 0:
        return ""
    return f" (at index {tuple(int(i) for i in np.argwhere(flags)[0])})"


def sphere_angle(kind, a, b):
    """The angle between unit quaternions a, b on the 4-sphere (eq. 68–69 for |a| = |b| = 1).

    For numbers: Ω = 2 atan2(|a − b|, |a + b|), accurate for every angle (acos(a·b)
    loses half its digits near 0 and π). For exact input: Ω = acos(a·b), as written.
    """
    if kind is EXACT:
        return EXACT.acos(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])
    (s1, x1, y1, z1), (s2, x2, y2, z2) = a, b
    ds, dx, dy, dz = s1 - s2, x1 - x2, y1 - y2, z1 - z2
    hs, hx, hy, hz = s1 + s2, x1 + x2, y1 + y2, z1 + z2
    diff = kind.sqrt(ds * ds + dx * dx + dy * dy + dz * dz)  # unit inputs: no scaling needed
    total = kind.sqrt(hs * hs + hx * hx + hy * hy + hz * hz)
    return 2 * kind.atan2(diff, total)


def like_input(result: Quaternion, *inputs):
    """The return-type rule: a Quaternion if any quaternion argument was one, else an array [..., 4]."""
    if any(isinstance(q, Quaternion) for q in inputs):
        return result
    return result.as_array()


def unit_named(q: Quaternion, what: str) -> Quaternion:
    """q / |q| (eq. 58) for a quaternion meant as an orientation, refusing zero under the argument's name."""
    c, n2 = _direction(q, f"{what} is the zero quaternion, which is no orientation")
    return Quaternion._make(q._kind, _normalized(q._kind)(*c, n2))


def as_quaternion(value, what: str = "the quaternion") -> Quaternion:
    """Accept a :class:`Quaternion` or an array-like ``[..., 4]`` ([s, x, y, z], eq. 29) and return a Quaternion."""
    if isinstance(value, Quaternion):
        return value
    return _named(_kinds.last_axis(value, 4, what), what)


def _read_components(values, names):
    """The kind and the frozen components of a new quaternion, each checked under its name."""
    kind, values = _kinds.arguments(*zip(values, names), copy=True)
    return kind, _frozen(kind, values)


def _named(components, what: str) -> Quaternion:
    """A Quaternion whose errors name the argument ``what`` as well as the component."""
    q = object.__new__(Quaternion)
    q._kind, q._c = _read_components(components, [f"{what}: {name}" for name in _NAMES])
    return q


def _is_zero(value, atol):
    """True where ``value`` is within ``atol`` of 0 (exactly 0 for exact input): a Python bool for one value."""
    atol = _kinds.tolerance(atol)
    if isinstance(value, sympy.Basic) or (isinstance(value, np.ndarray) and value.dtype == object):
        result = simplifies_to_zero(value)
    else:
        result = np.abs(value) <= atol
    return bool(result) if np.ndim(result) == 0 else result


def simplifies_to_zero(value):
    """True where an exact value (an expression or an object array of them) simplifies to 0."""
    return np.vectorize(lambda v: sympy.simplify(v) == 0, otypes=[bool])(np.asarray(value, dtype=object))


# ------------------------------------------------ the formulas, one element at a time
def hamilton_product(sa, xa, ya, za, sb, xb, yb, zb):
    """The Hamilton product q_a q_b of eq. 31, on components (numbers, arrays or sympy).

    Returns the components ``(s, x, y, z)`` of [s_a s_b − a·b, s_a b + s_b a + a × b] (eq. 38).
    """
    return (
        sa * sb - xa * xb - ya * yb - za * zb,
        sa * xb + sb * xa + ya * zb - yb * za,
        sa * yb + sb * ya + za * xb - zb * xa,
        sa * zb + sb * za + xa * yb - xb * ya,
    )


def _norm_squared(s, x, y, z):
    """|q|² = s² + x² + y² + z² (eq. 57), as a 1-tuple for :func:`elementwise`."""
    return (s * s + x * x + y * y + z * z,)


def _inverse(s, x, y, z, n2):
    """q⁻¹ = q* / |q|² = [s, −v] / |q|² (eq. 62), given |q|²."""
    r = 1 / n2
    minus_r = -r
    return s * r, x * minus_r, y * minus_r, z * minus_r


def _normalized(kind):
    """q / |q| (eq. 58) given |q|², with the square root of the kind."""
    sqrt = kind.sqrt

    def formula(s, x, y, z, n2):
        r = 1 / sqrt(n2)
        return s * r, x * r, y * r, z * r

    return formula


def _exponential(f, s, x, y, z):
    """e^s [cos|v|, sinc|v| v] (eq. 92), with |v| by the kind's hypot (no overflow)."""
    angle = f.hypot(x, y, z)
    scale = f.exp(s)
    weight = scale * f.sinc(angle)
    return scale * f.cos(angle), weight * x, weight * y, weight * z


def _logarithm(f, c, n2, scale):
    """[ln|q|, v̂ α] with α = acos(s/|q|) (eq. 93); the components c = q / scale have |c|² = n2."""
    s, x, y, z = c
    log_norm = f.log(n2) / 2
    if scale is not None and (f is not FLOAT or scale != 1.0):
        log_norm = log_norm + f.log(scale)
    if f is EXACT:
        return _exact_logarithm(s, x, y, z, n2, log_norm)
    ux, uy, uz, vlen = unit_vector(f, x, y, z)  # v̂ and |v|, accurate even for a subnormal v
    angle = f.atan2(vlen, s)  # acos(s/|q|), accurately
    if f is FLOAT:
        if vlen == 0:
            return log_norm, (math.pi if s < 0 else 0.0), 0.0, 0.0
        return log_norm, ux * angle, uy * angle, uz * angle
    negative_real = (vlen == 0) & (s < 0)
    return log_norm, np.where(negative_real, math.pi, ux * angle), uy * angle, uz * angle


def unit_vector(f, x, y, z):
    """The unit vector v̂ = v/|v| and the length |v| of v = (x, y, z), as (x̂, ŷ, ẑ, |v|); (0, 0, 0, 0) for v = 0.

    For numbers, v is first divided by its largest component, which IEEE division does exactly
    to the last bit even for subnormal components: |v| of a subnormal v is itself subnormal and
    has lost bits, so v/|v| would not be a unit vector to full precision. Exactly, v/√(v·v).
    """
    if f is EXACT:
        length = f.sqrt(x * x + y * y + z * z)
        safe = length + f.indicator(f.is_zero(length))
        return x / safe, y / safe, z / safe, length
    largest = f.largest(x, y, z)
    if f is FLOAT and 1e-290 < largest < 1e290:  # the common case: no scaling needed
        length = math.hypot(x, y, z)
        return x / length, y / length, z / length, length
    safe = largest + f.indicator(f.is_zero(largest))
    xs, ys, zs = x / safe, y / safe, z / safe  # the largest is ±1
    scaled = f.hypot(xs, ys, zs)
    unit_safe = scaled + f.indicator(f.is_zero(scaled))
    return xs / unit_safe, ys / unit_safe, zs / unit_safe, largest * scaled


def _exact_logarithm(s, x, y, z, n2, log_norm):
    def one(s, x, y, z, n2, log_norm):
        v2 = x * x + y * y + z * z
        if v2.is_zero is True or sympy.simplify(v2) == 0:
            negative = sympy.ask(sympy.Q.negative(s))
            return (log_norm, sympy.pi if negative else sympy.Integer(0), sympy.Integer(0), sympy.Integer(0))
        w = sympy.acos(s / sympy.sqrt(n2)) / sympy.sqrt(v2)
        return (log_norm, w * x, w * y, w * z)

    if any(isinstance(v, np.ndarray) for v in (s, x, y, z)):
        parts = np.vectorize(one, otypes=[object] * 4)(s, x, y, z, n2, log_norm)
        return tuple(parts)
    return one(s, x, y, z, n2, log_norm)


#: The quaternion units of eq. 32, i = [0, i], j = [0, j], k = [0, k], and 1 = [1, 0]. They cannot be changed.
ONE = Quaternion(1, 0, 0, 0)
I = Quaternion(0, 1, 0, 0)
J = Quaternion(0, 0, 1, 0)
K = Quaternion(0, 0, 0, 1)

# The methods that rotate (q.rotate, q.to_matrix …) are written in rotation.py and euler.py, which build on
# this module; they are bound here, once, after everything they import from this module exists.
from . import euler as _euler  # noqa: E402
from . import rotation as _rotation  # noqa: E402
