"""The quaternion q = s + xi + yj + zk = [s, v] and its algebra (article §5).

Conventions: Hamilton's i² = j² = k² = ijk = −1 with ij = k; scalar first,
``[s, x, y, z]``. A :class:`Quaternion` holds four components of one kind (see
:mod:`quatbook.kinds`): plain floats for a single float64 quaternion, numpy
arrays for a batch of shape ``(...)`` or for float32, sympy expressions for
exact work. The components are copied when the quaternion is built and can
never change afterwards.

Each operation is one call of :func:`quatbook.boundary.compute` on a formula of
:mod:`quatbook.formulas`: ``q * p`` is :func:`~quatbook.formulas.hamilton_product`, ``q.inverse()``
is :func:`~quatbook.formulas.inverse`, and so on. The rotation methods (``q.rotate``,
``q.to_matrix`` …) are the functions of :mod:`quatbook.rotation` and :mod:`quatbook.euler`,
called on the same formulas.
"""

from __future__ import annotations

import numbers

import numpy as np
import sympy

from . import formulas, kinds
from .boundary import (MATRIX, SCALAR, VECTOR, Value, compute, direction, euler_axes, frozen, logarithm, power,
                       quaternion, rotation_matrix, scalar, vector)

_NAMES = ("the scalar part s", "the component x", "the component y", "the component z")

#: The messages for a zero quaternion or axis where a direction is needed.
ZERO_ROTATION = "the zero quaternion is not a rotation: give a non-zero quaternion"
ZERO_AXIS = "the rotation axis has length zero, so it has no direction: give a non-zero axis"


class Quaternion(Value):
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

    Notes
    -----
    A quaternion is immutable: nothing can be assigned to it, its arrays are read-only
    views, and ``pickle`` and ``copy`` keep them so. It is **not hashable**: ``==`` compares
    values (a float quaternion equals an exact one with the same numbers, and a batch compares
    as a whole), which no hash could follow; use ``q.as_array().tobytes()`` as a key if needed.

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

    __slots__ = ()
    size = 4
    __array_ufunc__ = None  # so that ``ndarray * Quaternion`` calls Quaternion.__rmul__
    __hash__ = None

    def __init__(self, s, x=0, y=0, z=0):
        try:
            self._c
        except AttributeError:
            kind, components = kinds.arguments(*zip((s, x, y, z), _NAMES), copy=True)
            object.__setattr__(self, "_kind", kind)
            object.__setattr__(self, "_c", frozen(kind, components))
        else:
            raise TypeError("a Quaternion cannot be changed once built: make a new one instead.")

    # ----------------------------------------------------------------- building
    @classmethod
    def from_array(cls, array) -> "Quaternion":
        """Build from ``array[..., 4]`` holding ``[s, x, y, z]`` on its last axis (the ordered pair [s, v] of eq. 28, scalar first).

        A Quaternion is taken as it is.

        Raises
        ------
        ValueError
            If the last axis does not have 4 entries, or an entry is NaN or infinite.
        TypeError
            If the entries are not real numbers or sympy expressions.
        """
        return as_quaternion(array, "the quaternion array")

    @classmethod
    def from_scalar_vector(cls, s, v) -> "Quaternion":
        """Build the ordered pair [s, v] of eq. 28 from a scalar and ``v[..., 3]``."""
        return compute(formulas.quaternion_sum, scalar(s, "the scalar part s"), 0, 0, 0, 0, vector(v, "the vector part"),
                       returns=cls, what="[s, v]")

    @classmethod
    def pure(cls, v) -> "Quaternion":
        """The pure quaternion [0, v] of eq. 44, for ``v[..., 3]``."""
        return cls.from_scalar_vector(0, v)

    @classmethod
    def identity(cls) -> "Quaternion":
        """The identity [1, 0] = 1 of eq. 63, which rotates nothing."""
        return cls(1, 0, 0, 0)

    @classmethod
    def from_axis_angle(cls, axis, angle) -> "Quaternion":
        """The rotation quaternion q = [cos θ/2, sin θ/2 v̂] (eq. 88). See :func:`quatbook.rotation.from_axis_angle`."""
        return compute(formulas.axis_angle_quaternion, vector(axis, "the rotation axis", zero=ZERO_AXIS, scaling=direction),
                       scalar(angle, "the angle"), returns=cls, what="the rotation quaternion")

    @classmethod
    def from_matrix(cls, matrix, atol=None) -> "Quaternion":
        """The unit quaternion of the rotation nearest to a 3×3 matrix (§8). See :func:`quatbook.rotation.from_matrix`."""
        return compute(formulas.matrix_quaternion, rotation_matrix(matrix, "the rotation matrix", atol), returns=cls,
                       what="the quaternion of the matrix")

    @classmethod
    def from_euler(cls, first, second, third, seq: str = "ZYX") -> "Quaternion":
        """The quaternion of three Euler angles (§8), by default intrinsic z-y′-x″. See :func:`quatbook.euler.from_euler`."""
        return compute(formulas.euler_quaternion, *euler_turns(first, second, third, seq), returns=cls,
                       what="the quaternion of the Euler angles")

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
        return self._kind.stack(self._c[1:])

    @property
    def shape(self) -> tuple:
        """The batch shape ``(...)``; ``()`` for a single quaternion."""
        return np.shape(self._c[0])

    @property
    def dtype(self):
        """``numpy.float64``, ``numpy.float32``, or ``object`` for an exact quaternion."""
        return np.result_type(self._c[0]) if not self.is_symbolic else np.dtype(object)

    @property
    def is_symbolic(self) -> bool:
        """True when the components are sympy expressions (the exact kind)."""
        return self._kind.exact

    def as_array(self) -> np.ndarray:
        """The components as a new array ``[..., 4]``, scalar first as in eq. 28 (an object array for sympy)."""
        return self._kind.stack(self._c)

    def __len__(self) -> int:
        if not self.shape:
            raise TypeError("a single quaternion has no length; only a batch of quaternions has one")
        return self.shape[0]

    def __getitem__(self, index) -> "Quaternion":
        """Index the batch, e.g. ``q[0]`` or ``q[2:5]``."""
        if not self.shape:
            raise TypeError("a single quaternion cannot be indexed; use q.components or q.as_array()")
        parts = [c[index] for c in self._c]
        if not self.is_symbolic and all(np.ndim(p) == 0 for p in parts) and self.dtype == np.float64:
            return Quaternion(*(float(p) for p in parts))
        return type(self)._trusted(self._kind, parts)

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
        """Show an exact quaternion as s + xi + yj + zk in notebooks, the scalar first."""
        if not self.is_symbolic or self.shape:
            return None
        terms = []
        for c, unit in zip(self._c, ("", "i", "j", "k")):
            if c == 0:
                continue
            text = sympy.latex(c)
            if unit and isinstance(c, sympy.Add):
                text = rf"\left({text}\right)"
            terms.append(text + (rf"\,{unit}" if unit else ""))
        body = " + ".join(terms).replace("+ -", "- ") if terms else "0"
        return f"${body}$"

    # ---------------------------------------------------------- the operations
    def __add__(self, other):
        """q_a + q_b = [s_a + s_b, a + b] (eq. 30); q + λ adds λ to the scalar part (eq. 43)."""
        if isinstance(other, Quaternion):
            return compute(formulas.quaternion_sum, quaternion(self, "the left quaternion"),
                           quaternion(other, "the right quaternion"), returns=Quaternion, what="q + p")
        if _is_scalar_like(other):
            return compute(formulas.quaternion_sum, quaternion(self, "the quaternion"), scalar(other, "the scalar"),
                           0, 0, 0, returns=Quaternion, what="q + λ")
        return NotImplemented

    __radd__ = __add__

    def __sub__(self, other):
        """q_a − q_b = [s_a − s_b, a − b] (eq. 30)."""
        if isinstance(other, Quaternion):
            return compute(formulas.quaternion_difference, quaternion(self, "the left quaternion"),
                           quaternion(other, "the right quaternion"), returns=Quaternion, what="q − p")
        if _is_scalar_like(other):
            return compute(formulas.quaternion_difference, quaternion(self, "the quaternion"),
                           scalar(other, "the scalar"), 0, 0, 0, returns=Quaternion, what="q − λ")
        return NotImplemented

    def __rsub__(self, other):
        if _is_scalar_like(other):
            return compute(formulas.quaternion_difference, scalar(other, "the scalar"), 0, 0, 0,
                           quaternion(self, "the quaternion"), returns=Quaternion, what="λ − q")
        return NotImplemented

    def __neg__(self):
        """−q = [−s, −v]: for a unit quaternion, the same rotation as q."""
        return compute(formulas.scalar_multiple, -1, quaternion(self, "the quaternion"), returns=Quaternion, what="−q")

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
            return compute(formulas.hamilton_product, quaternion(self, "the left quaternion"),
                           quaternion(other, "the right quaternion"), returns=Quaternion, what="q p")
        if _is_scalar_like(other):
            return compute(formulas.scalar_multiple, scalar(other, "the scalar"), quaternion(self, "the quaternion"),
                           returns=Quaternion, what="λ q")
        return NotImplemented

    def __rmul__(self, other):
        """λq = [λs, λv] (eq. 42) for a scalar or an array of scalars λ."""
        if _is_scalar_like(other):
            return compute(formulas.scalar_multiple, scalar(other, "the scalar"), quaternion(self, "the quaternion"),
                           returns=Quaternion, what="λ q")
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
            return compute(formulas.scalar_quotient, quaternion(self, "the quaternion"),
                           scalar(other, "the scalar", zero="cannot divide a quaternion by zero"),
                           returns=Quaternion, what="q / λ")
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
        t_kind, (t_value,) = kinds.arguments((t, "the exponent t"))
        base = self * sympy.Integer(1) if t_kind.exact else self  # an exact power of a whole-number q is exact
        zero = base._kind.is_zero(base.norm())
        if not np.any(zero):
            return (t_value * base.log()).exp()
        positive = kinds.decide(t_value > 0, "0 ** t is defined only for t > 0") if base.is_symbolic else t_value > 0
        if not np.all(np.logical_or(positive, np.logical_not(zero))):
            raise ValueError("0 ** t is undefined for t ≤ 0: 0⁰ and negative powers of the zero quaternion do not exist.")
        nonzero = base + zero  # any non-zero value will do where q = 0: 1 there
        return (t_value * nonzero.log()).exp() * np.logical_not(zero)

    def __eq__(self, other):
        """Exact equality of all components (use :meth:`isclose` for floats)."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        difference = self - other
        if difference.is_symbolic:
            return all(np.all(simplifies_to_zero(c)) for c in difference.components)
        return self.shape == other.shape and bool(np.array_equal(self.as_array(), other.as_array()))

    # ------------------------------------------------------------ §5.4 – §5.14
    def conjugate(self) -> "Quaternion":
        """The conjugate q* = [s, −v] (eq. 53)."""
        return compute(formulas.conjugate, quaternion(self, "the quaternion"), returns=Quaternion, what="q*")

    def norm_squared(self):
        """|q|² = s² + x² + y² + z² = q q* (eq. 54 and eq. 57).

        Raises ``OverflowError`` where |q|² exceeds the largest float (|q| > 1.3e154): use :meth:`norm`.
        """
        return compute(formulas.norm_squared, quaternion(self, "the quaternion"), returns=SCALAR, what="|q|²")

    def norm(self):
        """The norm |q| = √(s² + v²) (eq. 56), scaled so that no finite q overflows or underflows."""
        return compute(formulas.norm, quaternion(self, "the quaternion", scaling=power(1)), returns=SCALAR, what="|q|")

    def normalized(self) -> "Quaternion":
        """The unit quaternion q / |q| (eq. 58).

        Raises
        ------
        ValueError
            If q (or any quaternion of a batch) is zero: it has no direction.
        """
        return compute(formulas.normalized, quaternion(self, "the quaternion", scaling=direction,
                                                       zero="cannot normalise the zero quaternion: it has no direction"),
                       returns=Quaternion, what="q / |q|")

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
        return compute(formulas.inverse, quaternion(self, "the quaternion", scaling=power(-1),
                                                    zero="the zero quaternion has no inverse (|q|² = 0 in q* / |q|²)"),
                       returns=Quaternion, what="q⁻¹")

    def dot(self, other) -> "Quaternion":
        """The dot product q₁·q₂ = s₁s₂ + x₁x₂ + y₁y₂ + z₁z₂ (eq. 67)."""
        return compute(formulas.dot, quaternion(self, "the quaternion"), quaternion(other, "the other quaternion"),
                       returns=SCALAR, what="q₁·q₂")

    def angle_to(self, other):
        """The angle Ω between two quaternions as 4-vectors: cos Ω = q₁·q₂ / (|q₁||q₂|) (eq. 68).

        Computed as atan2(sin Ω, cos Ω) for numbers (accurate near 0 and π, where acos loses half
        the digits); as acos(q̂₁·q̂₂) for exact input.

        Raises
        ------
        ValueError
            If either quaternion is zero.
        """
        return compute(formulas.angle_between, direction_of(self, "the quaternion", None),
                       direction_of(other, "the other quaternion", None), returns=SCALAR, what="the angle")

    def is_real(self, atol=None):
        """True where q = [s, 0] (eq. 39), to within ``atol`` (default: a few roundings of q's type, :func:`quatbook.kinds.roundings`)."""
        atol, within = _default(atol, self, kinds.roundings), self._kind.within
        return within(self.x, atol) & within(self.y, atol) & within(self.z, atol)

    def is_pure(self, atol=None):
        """True where q = [0, v] (eq. 44), to within ``atol`` (default: a few roundings of q's type)."""
        return self._kind.within(self.s, _default(atol, self, kinds.roundings))

    def is_unit(self, atol=None):
        """True where |q| = 1 (a unit quaternion, §5.8 and eq. 58; every rotation quaternion is one),
        to within ``atol`` (default: a few roundings of q's type)."""
        return self._kind.within(self.norm() - 1, _default(atol, self, kinds.roundings))

    def isclose(self, other, atol=None, rotation: bool = False):
        """True where the two quaternions are within ``atol`` of each other (as 4-vectors).

        With ``rotation=True``, q and −q count as equal, as they stand for the same rotation.
        See :func:`quatbook.rotation.isclose`.
        """
        return are_close(self, other, atol, rotation)

    # ---------------------------------------------------------- exp, log (§7.1)
    def exp(self) -> "Quaternion":
        """The exponential exp([s, v]) = e^s [cos|v|, sin|v| v̂] (eq. 92, for any quaternion).

        Raises
        ------
        OverflowError
            If e^s is larger than the largest float (s > 709.78), or |v| is.
        """
        return compute(formulas.exponential, quaternion(self, "the quaternion"), returns=Quaternion, what="exp q")

    def log(self) -> "Quaternion":
        """The logarithm log q = [ln|q|, v̂ acos(s/|q|)] (eq. 93, for any non-zero quaternion).

        For a unit quaternion [cos α, sin α v̂] this is the article's [0, α v̂]. A negative real
        quaternion [s, 0] has many logarithms; this one returns [ln|s|, π i].

        Raises
        ------
        ValueError
            If q is zero: log 0 is undefined.
        """
        return compute(formulas.logarithm, quaternion(self, "the quaternion", scaling=logarithm,
                                                      zero="the logarithm of the zero quaternion is undefined"),
                       returns=Quaternion, what="log q")

    # ----------------------------------------------------------- rotation (§6)
    def rotate(self, v):
        """Rotate ``v[..., 3]``: the vector part of q [0, v] q⁻¹ (eq. 86–88). See :func:`quatbook.rotation.rotate`."""
        return compute(formulas.rotated, direction_of(self, "the rotation quaternion"), vector(v, "the vector to rotate"),
                       returns=VECTOR, what="the rotated vector")

    def to_matrix(self):
        """The 3×3 rotation matrix of q (the matrix form of eq. 86–88). See :func:`quatbook.rotation.to_matrix`."""
        return compute(formulas.rotation_matrix, direction_of(self, "the rotation quaternion"), returns=MATRIX,
                       what="the rotation matrix")

    def to_axis_angle(self):
        """The axis v̂ and angle θ with q = ±[cos θ/2, sin θ/2 v̂] (eq. 88 read backwards). See :func:`quatbook.rotation.to_axis_angle`."""
        return compute(formulas.axis_and_angle, direction_of(self, "the rotation quaternion"), returns=(VECTOR, SCALAR),
                       what="the axis and angle")

    def to_euler(self, seq: str = "ZYX", atol=None):
        """Euler angles of q (§8); by default the intrinsic z-y′-x″ (yaw, pitch, roll). See :func:`quatbook.euler.to_euler`."""
        return euler_angles_of(self, seq, atol)


# ------------------------------------------------------------------ the arguments the class shares
def direction_of(q, name: str, zero=ZERO_ROTATION):
    """A quaternion argument of which only the direction q/|q| matters: any size works, and zero is refused
    (with ``zero``, or else a message naming the argument)."""
    return quaternion(q, name, zero=zero or f"{name} is the zero quaternion, which has no direction", scaling=direction)


def euler_turns(first, second, third, seq):
    """The arguments of :func:`quatbook.formulas.euler_quaternion`: the three angles and their axes, in the
    order of intrinsic turns (an extrinsic sequence turns about fixed axes: the reverse order)."""
    axes, intrinsic = euler_axes(seq)
    angles = [scalar(first, "the first angle"), scalar(second, "the second angle"), scalar(third, "the third angle")]
    if not intrinsic:
        axes, angles = axes[::-1], angles[::-1]
    return (*angles, *axes)


def euler_angles_of(q, seq, atol):
    """The Euler angles of q for the sequence ``seq``: :func:`quatbook.formulas.euler_angles` behind the boundary."""
    axes, intrinsic = euler_axes(seq)
    i, j, k = axes if not intrinsic else axes[::-1]
    q = as_quaternion(q, "the rotation quaternion")
    atol = _default(atol, q, kinds.roundings)
    return compute(formulas.euler_angles, direction_of(q, "the rotation quaternion"), i, j, k, int(intrinsic), atol,
                   returns=(SCALAR, SCALAR, SCALAR), what="the Euler angles",
                   numbers_only="to_euler needs numbers: its branch choice (at gimbal lock, and the quadrant of each "
                                "angle) cannot be decided for sympy expressions. Pass floats, e.g. "
                                "Quaternion(*map(float, q.components)).")


def are_close(q1, q2, atol, rotation):
    """True where |q₁ − q₂| ≤ atol, or also |q₁ + q₂| ≤ atol with ``rotation`` (the body of ``isclose``)."""
    rotation = kinds.flag(rotation, "rotation")
    a, b = as_quaternion(q1, "q1"), as_quaternion(q2, "q2")
    atol = _default(atol, a, kinds.half_the_digits, b)
    minus, plus = compute(formulas.distances, quaternion(a, "q1"), quaternion(b, "q2"), returns=(SCALAR, SCALAR),
                          what="|q₁ ∓ q₂|")
    kind = a._kind if a.is_symbolic or not b.is_symbolic else b._kind
    close = kind.within(minus, atol)
    return close | kind.within(plus, atol) if rotation else close


def _default(atol, q, rule, other=None):
    """``atol`` checked, or the default tolerance of ``rule`` for q's float type (float32 only if both are)."""
    if atol is not None:
        return kinds.tolerance(atol)
    dtype = q.dtype if other is None or other.dtype == q.dtype else np.float64
    return rule(dtype)


# ------------------------------------------------------------------ helpers of the class
def _is_scalar_like(value) -> bool:
    """True for what may be a scalar factor λ (a number, array or sympy value); the kinds decide the rest."""
    return not isinstance(value, Quaternion) and (
        isinstance(value, (numbers.Number, np.ndarray, np.generic, sympy.Basic, list, tuple)) or value is None
    )


def as_quaternion(value, what: str = "the quaternion") -> Quaternion:
    """Accept a :class:`Quaternion` or an array-like ``[..., 4]`` ([s, x, y, z], eq. 29) and return a Quaternion."""
    if isinstance(value, Quaternion):
        return value
    names = [f"{what}: {name}" for name in _NAMES]
    kind, components = kinds.arguments(*zip(kinds.last_axis(value, 4, what), names), copy=True)
    return Quaternion._trusted(kind, components)


def simplifies_to_zero(value):
    """True where an exact value (an expression or an object array of them) simplifies to 0."""
    return np.vectorize(lambda v: sympy.simplify(v) == 0, otypes=[bool])(np.asarray(value, dtype=object))


#: The quaternion units of eq. 32, i = [0, i], j = [0, j], k = [0, k], and 1 = [1, 0]. They cannot be changed.
ONE = Quaternion(1, 0, 0, 0)
I = Quaternion(0, 1, 0, 0)
J = Quaternion(0, 0, 1, 0)
K = Quaternion(0, 0, 0, 1)
