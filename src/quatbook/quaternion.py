"""The quaternion q = s + xi + yj + zk = [s, v] and its algebra (article §5).

Conventions: Hamilton's i² = j² = k² = ijk = −1 with ij = k; scalar first,
``[s, x, y, z]``. A :class:`Quaternion` holds four components of one kind (see
:mod:`quatbook.kinds`): plain floats for a single float64 quaternion, numpy
arrays for a batch of shape ``(...)`` or for float32, sympy expressions for
exact work. The components are copied when the quaternion is built and can
never change afterwards.

Each operation is one call of a formula of :mod:`quatbook.formulas` behind the boundary
(:func:`quatbook.boundary.guard`): ``q * p`` is :func:`~quatbook.formulas.hamilton_product`, ``q.inverse()``
is :func:`~quatbook.formulas.inverse`, and so on; the guarded formulas are listed after the class. The rotation methods (``q.rotate``,
``q.to_matrix`` …) are the functions of :mod:`quatbook.rotation` and :mod:`quatbook.euler`,
called on the same formulas.
"""

from __future__ import annotations

import numbers

import numpy as np
import sympy

from . import formulas, kinds
from .boundary import (MATRIX, SCALAR, VECTOR, Value, direction, euler_axes, guard, logarithm, matrix, nearest_rotation,
                       option, power, quaternion, real_power, scalar, unchanged, vector)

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
            kinds.batch_shape(list(zip(_NAMES, map(np.shape, components))))
            object.__setattr__(self, "_kind", kind)
            object.__setattr__(self, "_c", kind.frozen(components))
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
        return _FROM_SCALAR_VECTOR(s, 0, 0, 0, 0, v)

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
        return FROM_AXIS_ANGLE(axis, angle)

    @classmethod
    def from_matrix(cls, matrix, atol=None) -> "Quaternion":
        """The unit quaternion of the rotation nearest to a 3×3 matrix (§8). See :func:`quatbook.rotation.from_matrix`."""
        return FROM_MATRIX(nearest_rotation(matrix, "the rotation matrix", atol))

    @classmethod
    def from_euler(cls, first, second, third, seq: str = "ZYX") -> "Quaternion":
        """The quaternion of three Euler angles (§8), by default intrinsic z-y′-x″. See :func:`quatbook.euler.from_euler`."""
        return FROM_EULER(*euler_turns(first, second, third, seq))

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
        return self._kind.dtype_of(self._c[0])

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
        return as_quaternion([c[index] for c in self._c], "the quaternion", components=True)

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
            return _SUM(self, other)
        if _is_scalar_like(other):
            return _PLUS_SCALAR(self, other, 0, 0, 0)
        return NotImplemented

    __radd__ = __add__

    def __sub__(self, other):
        """q_a − q_b = [s_a − s_b, a − b] (eq. 30)."""
        if isinstance(other, Quaternion):
            return _DIFFERENCE(self, other)
        if _is_scalar_like(other):
            return _MINUS_SCALAR(self, other, 0, 0, 0)
        return NotImplemented

    def __rsub__(self, other):
        if _is_scalar_like(other):
            return _SCALAR_MINUS(other, 0, 0, 0, self)
        return NotImplemented

    def __neg__(self):
        """−q = [−s, −v]: for a unit quaternion, the same rotation as q."""
        return _MULTIPLE(-1, self)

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
            return _PRODUCT(self, other)
        if _is_scalar_like(other):
            return _MULTIPLE(other, self)
        return NotImplemented

    def __rmul__(self, other):
        """λq = [λs, λv] (eq. 42) for a scalar or an array of scalars λ."""
        if _is_scalar_like(other):
            return _MULTIPLE(other, self)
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
            return _QUOTIENT(self, other)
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
        exact_t = type(t) not in (float, int) and kinds.arguments((t, "the exponent t"))[0].exact
        base = self * sympy.Integer(1) if exact_t else self  # an exact power of a whole-number q is exact
        zero = base._kind.zero_where(base._c)
        if zero is False or not np.any(zero):
            return _POWER(base, t)
        t_kind, (t_value,) = kinds.arguments((t, "the exponent t"))
        positive = base._kind.decide(t_value > 0, "0 ** t is defined only for t > 0")
        if not np.all(np.logical_or(positive, np.logical_not(zero))):
            raise ValueError("0 ** t is undefined for t ≤ 0: 0⁰ and negative powers of the zero quaternion do not exist.")
        nonzero = base + zero  # any non-zero value will do where q = 0: 1 there
        return _POWER(nonzero, t_value) * np.logical_not(zero)

    def __eq__(self, other):
        """Exact equality of all components (use :meth:`isclose` for floats)."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        if self.shape != other.shape:
            return False
        difference = self - other
        return difference._kind.all_zero(difference._c)

    # ------------------------------------------------------------ §5.4 – §5.14
    def conjugate(self) -> "Quaternion":
        """The conjugate q* = [s, −v] (eq. 53)."""
        return _CONJUGATE(self)

    def norm_squared(self):
        """|q|² = s² + x² + y² + z² = q q* (eq. 54 and eq. 57).

        Raises ``OverflowError`` where |q|² exceeds the largest float (|q| > 1.3e154): use :meth:`norm`.
        """
        return _NORM_SQUARED(self)

    def norm(self):
        """The norm |q| = √(s² + v²) (eq. 56), scaled so that no finite q overflows or underflows."""
        return _NORM(self)

    def normalized(self) -> "Quaternion":
        """The unit quaternion q / |q| (eq. 58).

        Raises
        ------
        ValueError
            If q (or any quaternion of a batch) is zero: it has no direction.
        """
        return _NORMALIZED(self)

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
        return _INVERSE(self)

    def dot(self, other) -> "Quaternion":
        """The dot product q₁·q₂ = s₁s₂ + x₁x₂ + y₁y₂ + z₁z₂ (eq. 67)."""
        return _DOT(self, other)

    def angle_to(self, other):
        """The angle Ω between two quaternions as 4-vectors: cos Ω = q₁·q₂ / (|q₁||q₂|) (eq. 68).

        Computed as atan2(sin Ω, cos Ω) for numbers (accurate near 0 and π, where acos loses half
        the digits); as acos(q̂₁·q̂₂) for exact input.

        Raises
        ------
        ValueError
            If either quaternion is zero.
        """
        return _ANGLE(self, other)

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
        return _EXP(self)

    def log(self) -> "Quaternion":
        """The logarithm log q = [ln|q|, v̂ acos(s/|q|)] (eq. 93, for any non-zero quaternion).

        For a unit quaternion [cos α, sin α v̂] this is the article's [0, α v̂]. A negative real
        quaternion [s, 0] has many logarithms; this one returns [ln|s|, π i].

        Raises
        ------
        ValueError
            If q is zero: log 0 is undefined.
        """
        return _LOG(self)

    # ----------------------------------------------------------- rotation (§6)
    def rotate(self, v):
        """Rotate ``v[..., 3]``: the vector part of q [0, v] q⁻¹ (eq. 86–88). See :func:`quatbook.rotation.rotate`."""
        return ROTATE(self, v)

    def to_matrix(self):
        """The 3×3 rotation matrix of q (the matrix form of eq. 86–88). See :func:`quatbook.rotation.to_matrix`."""
        return TO_MATRIX(self)

    def to_axis_angle(self):
        """The axis v̂ and angle θ with q = ±[cos θ/2, sin θ/2 v̂] (eq. 88 read backwards). See :func:`quatbook.rotation.to_axis_angle`."""
        return TO_AXIS_ANGLE(self)

    def to_euler(self, seq: str = "ZYX", atol=None):
        """Euler angles of q (§8); by default the intrinsic z-y′-x″ (yaw, pitch, roll). See :func:`quatbook.euler.to_euler`."""
        return euler_angles_of(self, seq, atol)


# ------------------------------------------------------------------ the formulas behind the methods
#: A quaternion argument that only stands for a rotation: its size does not matter, zero is refused.
ROTATION = direction("the rotation quaternion", ZERO_ROTATION)

_SUM = guard(formulas.quaternion_sum, quaternion("the left quaternion"), quaternion("the right quaternion"),
             returns=Quaternion, what="q + p")
_PLUS_SCALAR = guard(formulas.quaternion_sum, quaternion("the quaternion"), scalar("the scalar"), option("0"),
                     option("0"), option("0"), returns=Quaternion, what="q + λ")
_DIFFERENCE = guard(formulas.quaternion_difference, quaternion("the left quaternion"), quaternion("the right quaternion"),
                    returns=Quaternion, what="q − p")
_MINUS_SCALAR = guard(formulas.quaternion_difference, quaternion("the quaternion"), scalar("the scalar"), option("0"),
                      option("0"), option("0"), returns=Quaternion, what="q − λ")
_SCALAR_MINUS = guard(formulas.quaternion_difference, scalar("the scalar"), option("0"), option("0"), option("0"),
                      quaternion("the quaternion"), returns=Quaternion, what="λ − q")
_MULTIPLE = guard(formulas.scalar_multiple, scalar("the scalar"), quaternion("the quaternion"), returns=Quaternion,
                  what="λ q")
_PRODUCT = guard(formulas.hamilton_product, quaternion("the left quaternion"), quaternion("the right quaternion"),
                 returns=Quaternion, what="q p")
_QUOTIENT = guard(formulas.scalar_quotient, quaternion("the quaternion"),
                  scalar("the scalar", zero="cannot divide a quaternion by zero"), returns=Quaternion, what="q / λ")
_CONJUGATE = guard(formulas.conjugate, quaternion("the quaternion"), returns=Quaternion, what="q*")
_NORM_SQUARED = guard(formulas.norm_squared, quaternion("the quaternion"), returns=SCALAR, what="|q|²")
_NORM = guard(formulas.norm, quaternion("the quaternion", scaling=power(1)), returns=SCALAR, what="|q|")
_NORMALIZED = guard(formulas.normalized,
                    direction("the quaternion", "cannot normalise the zero quaternion: it has no direction"),
                    returns=Quaternion, what="q / |q|")
_INVERSE = guard(formulas.inverse, quaternion("the quaternion", scaling=power(-1),
                                              zero="the zero quaternion has no inverse (|q|² = 0 in q* / |q|²)"),
                 returns=Quaternion, what="q⁻¹")
_DOT = guard(formulas.dot, quaternion("the quaternion"), quaternion("the other quaternion"), returns=SCALAR, what="q₁·q₂")
_ANGLE = guard(formulas.angle_between, direction("the quaternion"), direction("the other quaternion"), returns=SCALAR,
               what="the angle")
_EXP = guard(formulas.exponential, quaternion("the quaternion"), returns=Quaternion, what="exp q")
_LOG = guard(formulas.logarithm, quaternion("the quaternion", scaling=logarithm,
                                            zero="the logarithm of the zero quaternion is undefined"),
             returns=Quaternion, what="log q")
_POWER = guard(formulas.power, quaternion("the quaternion", scaling=real_power), scalar("the exponent t"),
               returns=Quaternion, what="q ** t")
_DISTANCES = guard(formulas.distances, quaternion("q1"), quaternion("q2"), returns=(SCALAR, SCALAR), what="|q₁ ∓ q₂|")
_FROM_SCALAR_VECTOR = guard(formulas.quaternion_sum, scalar("the scalar part s"), option("0"), option("0"),
                            option("0"), option("0"), vector("the vector part"), returns=Quaternion, what="[s, v]")

# The rotation methods are the functions of quatbook.rotation and quatbook.euler; these are their formulas,
# which those modules call too.
ROTATE = guard(formulas.rotated, ROTATION, vector("the vector to rotate"), returns=VECTOR, what="the rotated vector")
TO_MATRIX = guard(formulas.rotation_matrix, ROTATION, returns=MATRIX, what="the rotation matrix")
TO_AXIS_ANGLE = guard(formulas.axis_and_angle, ROTATION, returns=(VECTOR, SCALAR), what="the axis and angle")
FROM_AXIS_ANGLE = guard(formulas.axis_angle_quaternion, vector("the rotation axis", zero=ZERO_AXIS, scaling=unchanged),
                         scalar("the angle"), returns=Quaternion, what="the rotation quaternion")
FROM_MATRIX = guard(formulas.matrix_quaternion, matrix("the rotation matrix"), returns=Quaternion,
                     what="the quaternion of the matrix")
FROM_EULER = guard(formulas.euler_quaternion, scalar("the first angle"), scalar("the second angle"),
                    scalar("the third angle"), option("the first axis"), option("the second axis"),
                    option("the third axis"), returns=Quaternion, what="the quaternion of the Euler angles")
TO_EULER = guard(formulas.euler_angles, ROTATION, option("i"), option("j"), option("k"), option("intrinsic"),
                  option("atol"), returns=(SCALAR, SCALAR, SCALAR), what="the Euler angles",
                  numbers_only="to_euler needs numbers: its branch choice (at gimbal lock, and the quadrant of each "
                               "angle) cannot be decided for sympy expressions. Pass floats, e.g. "
                               "Quaternion(*map(float, q.components)).")
EULER_MATRIX = guard(formulas.euler_matrix, scalar("the first angle"), scalar("the second angle"),
                      scalar("the third angle"), option("the first axis"), option("the second axis"),
                      option("the third axis"), returns=MATRIX, what="the matrix of the Euler angles")


def euler_turns(first, second, third, seq):
    """The arguments of the Euler formulas: the three angles and their axes, in the order of intrinsic
    turns (an extrinsic sequence turns about fixed axes: the reverse order)."""
    axes, intrinsic = euler_axes(seq)
    angles = [first, second, third]
    if not intrinsic:
        axes, angles = axes[::-1], angles[::-1]
    return (*angles, *axes)


def euler_angles_of(q, seq, atol):
    """The Euler angles of q for the sequence ``seq`` (the body of ``to_euler``)."""
    axes, intrinsic = euler_axes(seq)
    i, j, k = axes if not intrinsic else axes[::-1]
    q = as_quaternion(q, "the rotation quaternion")
    return TO_EULER(q, i, j, k, int(intrinsic), _default(atol, q, kinds.roundings))


def are_close(q1, q2, atol, rotation):
    """True where |q₁ − q₂| ≤ atol, or also |q₁ + q₂| ≤ atol with ``rotation`` (the body of ``isclose``)."""
    rotation = kinds.flag(rotation, "rotation")
    a, b = as_quaternion(q1, "q1"), as_quaternion(q2, "q2")
    atol = _default(atol, a, kinds.half_the_digits, b)
    minus, plus = _DISTANCES(a, b)
    close = kinds.within(minus, atol)
    return close | kinds.within(plus, atol) if rotation else close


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


def as_quaternion(value, what: str = "the quaternion", components: bool = False) -> Quaternion:
    """Accept a :class:`Quaternion` or an array-like ``[..., 4]`` ([s, x, y, z], eq. 29) and return a Quaternion.

    With ``components``, ``value`` is the four components themselves (numbers or arrays of one batch shape).
    """
    if isinstance(value, Quaternion):
        return value
    names = [f"{what}: {name}" for name in _NAMES]
    parts = value if components else kinds.last_axis(value, 4, what)
    kind, parts = kinds.arguments(*zip(parts, names), copy=True)
    return Quaternion._trusted(kind, parts)


def simplifies_to_zero(value):
    """True where an exact value (an expression or an object array of them) simplifies to 0."""
    return np.vectorize(lambda v: sympy.simplify(v) == 0, otypes=[bool])(np.asarray(value, dtype=object))


#: The quaternion units of eq. 32, i = [0, i], j = [0, j], k = [0, k], and 1 = [1, 0]. They cannot be changed.
ONE = Quaternion(1, 0, 0, 0)
I = Quaternion(0, 1, 0, 0)
J = Quaternion(0, 0, 1, 0)
K = Quaternion(0, 0, 0, 1)
