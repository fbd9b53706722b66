"""The quaternion q = s + xi + yj + zk = [s, v] and its algebra (article §5).

Conventions: Hamilton's i² = j² = k² = ijk = −1 with ij = k; scalar first,
``[s, x, y, z]``. A :class:`Quaternion` holds four components. Each is a
number, a numpy array (all four broadcast together, so one object can stand
for a whole batch of shape ``(...)``) or a sympy expression.
"""

from __future__ import annotations

import math
import numbers

import numpy as np
import sympy

from ._backend import NUMERIC, as_components, functions_for, is_symbolic, require_nonzero

#: Large batches are computed :data:`BLOCK` quaternions at a time (see :func:`elementwise`).
#: 16000 float64 numbers are 125 KiB: the formula's temporaries stay in the processor's
#: cache, and they are just under the 128 KiB above which the C library's malloc may
#: hand out fresh pages from the operating system (slow) instead of reusing its own.
BLOCK = 16000


def elementwise(formula, *components, stacked: bool = False, validate=None):
    """Evaluate ``formula(*components)``, one formula for every element, block by block.

    ``formula`` takes components (numbers, arrays or sympy expressions) and
    returns a tuple of results, e.g. the four components of a product. Written
    on whole arrays, a formula with thirty operations makes thirty passes over
    memory, each with a temporary array as large as the batch. For a large
    batch this function instead runs the very same formula on consecutive
    blocks of :data:`BLOCK` elements, whose temporaries stay in the processor's
    cache; the numbers are exactly those of one call on the whole batch.
    Sympy expressions, single numbers and small batches are passed straight to
    ``formula``.

    Parameters
    ----------
    formula : callable
        ``formula(*components) -> tuple`` computing each element from the same
        element of every input (no reductions across the batch).
    components : numbers, arrays or sympy expressions
        Broadcast together like numpy arrays.
    stacked : bool
        For numeric input: return one array with the results on a new last axis,
        written block by block (so a 3×3 matrix needs no separate stacking pass).
    validate : callable, optional
        If ``formula`` raises ``ValueError`` on some block, ``validate()`` checks
        the whole input in the documented order first, so the error raised is the
        one a single call on the whole batch would raise.
    """
    if any(isinstance(c, np.ndarray) and c.ndim for c in components) and not is_symbolic(*components):
        try:
            shape = np.broadcast_shapes(*(np.shape(c) for c in components))
            size = math.prod(shape)
            if size > 2 * BLOCK:
                return _in_blocks(formula, components, shape, size, stacked)
        except ValueError:
            if validate is not None:
                validate()
            raise
    results = formula(*components)
    if stacked:
        return np.stack(np.broadcast_arrays(*results), axis=-1)
    return results


def _in_blocks(formula, components, shape, size, stacked):
    """The loop of :func:`elementwise`: flatten the batch, run ``formula`` on each block, gather."""
    flat = [c if np.ndim(c) == 0 else np.broadcast_to(c, shape).reshape(-1) for c in components]
    out = None
    for start in range(0, size, BLOCK):
        block = slice(start, start + BLOCK)
        results = formula(*(c if np.ndim(c) == 0 else c[block] for c in flat))
        if out is None:  # one buffer for all the results: (size, k) when stacked, else k contiguous rows
            dtype = np.result_type(*results)
            out = np.empty((size, len(results)) if stacked else (len(results), size), dtype)
        for k, result in enumerate(results):
            if stacked:
                out[block, k] = result
            else:
                out[k, block] = result
    if stacked:
        return out.reshape(shape + (out.shape[-1],))
    return tuple(row.reshape(shape) for row in out)


def _prepare(components):
    """Broadcast numeric components together; sympify symbolic ones."""
    if is_symbolic(*components):
        return tuple(sympy.sympify(c) for c in components)
    arrays = np.broadcast_arrays(*(np.asarray(c) for c in components))
    if arrays[0].ndim == 0:
        return tuple(a[()] for a in arrays)
    return tuple(arrays)


def _is_scalar_like(value) -> bool:
    """True for a number, a numpy array of numbers or a sympy expression (not a Quaternion)."""
    return isinstance(value, (numbers.Number, np.ndarray, np.generic, sympy.Basic))


class Quaternion:
    """A quaternion q = [s, v] = s + xi + yj + zk (eq. 24 and eq. 28).

    Parameters
    ----------
    s, x, y, z : number, array_like or sympy expression
        The scalar part ``s`` and the vector part ``v = (x, y, z)``.
        Arrays broadcast against each other like numpy arrays, so one
        ``Quaternion`` can hold a batch of shape ``(...)``.

    Examples
    --------
    >>> i, j, k = Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0), Quaternion(0, 0, 0, 1)
    >>> i * j * k
    Quaternion(-1, 0, 0, 0)
    """

    __slots__ = ("s", "x", "y", "z")
    __array_ufunc__ = None  # so that ``ndarray * Quaternion`` calls Quaternion.__rmul__

    def __init__(self, s, x=0, y=0, z=0):
        self.s, self.x, self.y, self.z = _prepare((s, x, y, z))

    # ----------------------------------------------------------------- building
    @classmethod
    def from_array(cls, array) -> "Quaternion":
        """Build from ``array[..., 4]`` holding ``[s, x, y, z]`` on its last axis (the ordered pair [s, v] of eq. 28, scalar first).

        Raises
        ------
        ValueError
            If the last axis does not have 4 entries.
        """
        components = as_components(array, 4, "a quaternion array")
        if not is_symbolic(*components):
            # One contiguous array per component: the last axis of ``array`` is strided,
            # and every later operation runs faster on contiguous components.
            components = tuple(c if c.flags.c_contiguous else c.copy() for c in components)
        return cls(*components)

    @classmethod
    def from_scalar_vector(cls, s, v) -> "Quaternion":
        """Build the ordered pair [s, v] of eq. 28 from a scalar and ``v[..., 3]``."""
        x, y, z = as_components(v, 3, "the vector part")
        return cls(s, x, y, z)

    @classmethod
    def pure(cls, v) -> "Quaternion":
        """The pure quaternion [0, v] of eq. 44, for ``v[..., 3]``."""
        return cls.from_scalar_vector(0, v)

    @classmethod
    def from_axis_angle(cls, axis, angle) -> "Quaternion":
        """The rotation quaternion q = [cos θ/2, sin θ/2 v̂] (eq. 88). See :func:`quatbook.rotation.from_axis_angle`."""
        from .rotation import from_axis_angle

        return from_axis_angle(axis, angle)

    @classmethod
    def from_matrix(cls, matrix) -> "Quaternion":
        """The unit quaternion of a 3×3 rotation matrix (§8, the inverse of the matrix form of eq. 86–88). See :func:`quatbook.rotation.from_matrix`."""
        from .rotation import from_matrix

        return from_matrix(matrix)

    @classmethod
    def from_euler(cls, yaw, pitch, roll) -> "Quaternion":
        """The quaternion of intrinsic z-y′-x″ Euler angles: three half-angle quaternions (eq. 88) multiplied (§8). See :func:`quatbook.rotation.from_euler`."""
        from .rotation import from_euler

        return from_euler(yaw, pitch, roll)

    @classmethod
    def identity(cls) -> "Quaternion":
        """The identity [1, 0] = 1 of eq. 63, which rotates nothing."""
        return cls(1, 0, 0, 0)

    # -------------------------------------------------------------- looking in
    @property
    def components(self) -> tuple:
        """The tuple ``(s, x, y, z)``."""
        return (self.s, self.x, self.y, self.z)

    @property
    def scalar(self):
        """The scalar part ``s``, with shape ``(...)``."""
        return self.s

    @property
    def vector(self):
        """The vector part ``v = (x, y, z)`` with shape ``(..., 3)`` (an object array for sympy)."""
        if self.is_symbolic:
            return np.array([self.x, self.y, self.z], dtype=object)
        return np.stack([self.x, self.y, self.z], axis=-1)

    @property
    def shape(self) -> tuple:
        """The batch shape ``(...)``; ``()`` for a single quaternion."""
        return () if self.is_symbolic else np.shape(self.s)

    @property
    def is_symbolic(self) -> bool:
        """True when the components are sympy expressions."""
        return is_symbolic(*self.components)

    def as_array(self) -> np.ndarray:
        """The components as an array ``[..., 4]``, scalar first as in eq. 28 (an object array for sympy)."""
        if self.is_symbolic:
            return np.array(self.components, dtype=object)
        return np.stack(self.components, axis=-1)

    def __len__(self) -> int:
        if not self.shape:
            raise TypeError("a single quaternion has no length; only a batch of quaternions has one")
        return self.shape[0]

    def __getitem__(self, index) -> "Quaternion":
        """Index the batch, e.g. ``q[0]`` or ``q[2:5]``."""
        if not self.shape:
            raise TypeError("a single quaternion cannot be indexed; use q.components or q.as_array()")
        return Quaternion(*(np.asarray(c)[index] for c in self.components))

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

        return "Quaternion(" + ", ".join(show(c) for c in self.components) + ")"

    def _repr_latex_(self):
        """Show a symbolic quaternion as s + xi + yj + zk in notebooks."""
        if not self.is_symbolic:
            return None
        i, j, k = sympy.symbols("i j k", commutative=False)
        return "$" + sympy.latex(self.s + self.x * i + self.y * j + self.z * k, order="none") + "$"

    # ---------------------------------------------------------- the operations
    def __add__(self, other):
        """q_a + q_b = [s_a + s_b, a + b] (eq. 30)."""
        if isinstance(other, Quaternion):
            return Quaternion(self.s + other.s, self.x + other.x, self.y + other.y, self.z + other.z)
        if _is_scalar_like(other):
            return Quaternion(self.s + other, self.x, self.y, self.z)
        return NotImplemented

    __radd__ = __add__

    def __sub__(self, other):
        """q_a − q_b = [s_a − s_b, a − b] (eq. 30)."""
        if isinstance(other, Quaternion):
            return Quaternion(self.s - other.s, self.x - other.x, self.y - other.y, self.z - other.z)
        if _is_scalar_like(other):
            return Quaternion(self.s - other, self.x, self.y, self.z)
        return NotImplemented

    def __rsub__(self, other):
        if _is_scalar_like(other):
            return Quaternion(other - self.s, -self.x, -self.y, -self.z)
        return NotImplemented

    def __neg__(self):
        """−q = [−s, −v]: for a unit quaternion, the same rotation as q."""
        return Quaternion(-self.s, -self.x, -self.y, -self.z)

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
            return Quaternion(*elementwise(hamilton_product, *self.components, *other.components))
        if _is_scalar_like(other):
            return Quaternion(self.s * other, self.x * other, self.y * other, self.z * other)
        return NotImplemented

    def __rmul__(self, other):
        """λq = [λs, λv] (eq. 42) for a scalar or an array of scalars λ."""
        if _is_scalar_like(other):
            return Quaternion(other * self.s, other * self.x, other * self.y, other * self.z)
        return NotImplemented

    def __truediv__(self, other):
        """q / λ = [s/λ, v/λ] for a scalar λ (the division of eq. 58)."""
        if isinstance(other, Quaternion):
            raise TypeError(
                "q / p is ambiguous for quaternions because the product does not commute: "
                "write q * p.inverse() or p.inverse() * q."
            )
        if _is_scalar_like(other):
            if not is_symbolic(other) and np.any(np.asarray(other) == 0):
                raise ValueError("cannot divide a quaternion by zero.")
            return Quaternion(self.s / other, self.x / other, self.y / other, self.z / other)
        return NotImplemented

    def __rtruediv__(self, other):
        raise TypeError(
            "λ / q is ambiguous for quaternions: write λ * q.inverse() for the inverse of eq. 62."
        )

    def __pow__(self, t):
        """The real power q^t = exp(t log q) (eq. 91), for any non-zero q and real t."""
        if isinstance(t, Quaternion):
            raise TypeError("a quaternion can only be raised to a real power t.")
        return (t * self.log()).exp()

    def __eq__(self, other):
        """Exact equality of all components (use :func:`numpy.allclose` on arrays for floats)."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        if self.is_symbolic or other.is_symbolic:
            return all(sympy.simplify(a - b) == 0 for a, b in zip(self.components, other.components))
        return bool(np.array_equal(self.as_array(), other.as_array()))

    __hash__ = None

    # ------------------------------------------------------------ §5.4 – §5.14
    def conjugate(self) -> "Quaternion":
        """The conjugate q* = [s, −v] (eq. 53)."""
        return Quaternion(self.s, -self.x, -self.y, -self.z)

    def norm_squared(self):
        """|q|² = s² + x² + y² + z² = q q* (eq. 54 and eq. 57)."""
        return elementwise(_norm_squared, *self.components)[0]

    def norm(self):
        """The norm |q| = √(s² + v²) (eq. 56)."""
        return functions_for(self.s).sqrt(self.norm_squared())

    def normalized(self) -> "Quaternion":
        """The unit quaternion q / |q| (eq. 58).

        Raises
        ------
        ValueError
            If q (or any quaternion of a batch) is zero: it has no direction.
        """
        norm = self.norm()
        require_nonzero(norm, "cannot normalise the zero quaternion: it has no direction.")
        return self / norm

    def inverse(self) -> "Quaternion":
        """The inverse q⁻¹ = q* / |q|² (eq. 62), so that q q⁻¹ = 1 (eq. 63).

        For a unit quaternion this is just the conjugate (eq. 66).

        Raises
        ------
        ValueError
            If q is zero: the zero quaternion has no inverse.
        """
        return Quaternion(*elementwise(_inverse, *self.components))

    def dot(self, other: "Quaternion"):
        """The dot product q₁·q₂ = s₁s₂ + x₁x₂ + y₁y₂ + z₁z₂ (eq. 67)."""
        other = as_quaternion(other)
        return self.s * other.s + self.x * other.x + self.y * other.y + self.z * other.z

    def angle_to(self, other: "Quaternion"):
        """The angle θ between two quaternions as 4-vectors: cos θ = q₁·q₂ / (|q₁||q₂|) (eq. 68).

        Raises
        ------
        ValueError
            If either quaternion is zero.
        """
        other = as_quaternion(other)
        n2 = self.norm_squared() * other.norm_squared()
        require_nonzero(n2, "the angle to or from the zero quaternion is undefined.")
        f = functions_for(n2)
        cosine = self.dot(other) / f.sqrt(n2)
        if f is NUMERIC:
            return np.arccos(np.clip(cosine, -1.0, 1.0))  # clip: round-off can give 1 + 1e-16
        return f.acos(cosine)

    def is_real(self, atol: float = 1e-12):
        """True where q = [s, 0] (eq. 39)."""
        return _is_zero(self.x, atol) & _is_zero(self.y, atol) & _is_zero(self.z, atol)

    def is_pure(self, atol: float = 1e-12):
        """True where q = [0, v] (eq. 44)."""
        return _is_zero(self.s, atol)

    def is_unit(self, atol: float = 1e-12):
        """True where |q| = 1 (a unit quaternion, §5.8 and eq. 58; every rotation quaternion is one)."""
        return _is_zero(self.norm_squared() - 1, atol)

    # ---------------------------------------------------------- exp, log, power
    def exp(self) -> "Quaternion":
        """The exponential exp([s, v]) = e^s [cos|v|, sin|v| v̂] (eq. 92, for any quaternion).

        The article states the pure case exp([0, θv̂]) = [cos θ, sin θ v̂]; the
        factor e^s handles a non-zero scalar part. ``sin|v| v̂`` is computed as
        ``(sin|v| / |v|) v``, which tends to ``v`` as |v| → 0, so exp(0) = 1 with no NaN.
        """
        f = functions_for(*self.components)
        angle = f.sqrt(self.x * self.x + self.y * self.y + self.z * self.z)
        scale = f.exp(self.s)
        if f is NUMERIC:
            sin_over_angle = np.sinc(angle / np.pi)  # sin(|v|)/|v|, equal to 1 at |v| = 0
        else:
            sin_over_angle = sympy.Integer(1) if sympy.simplify(angle) == 0 else sympy.sin(angle) / angle
        return Quaternion(
            scale * f.cos(angle),
            scale * sin_over_angle * self.x,
            scale * sin_over_angle * self.y,
            scale * sin_over_angle * self.z,
        )

    def log(self) -> "Quaternion":
        """The logarithm log q = [ln|q|, v̂ acos(s/|q|)] (eq. 93, for any non-zero quaternion).

        For a unit quaternion [cos θ, sin θ v̂] this is the article's [0, θ v̂].
        The angle acos(s/|q|) is computed as atan2(|v|, s), the same number but
        accurate near 0 and π. A negative real quaternion [s, 0] has many
        logarithms; this one returns [ln|s|, π i].

        Raises
        ------
        ValueError
            If q is zero: log 0 is undefined.
        """
        n2 = self.norm_squared()
        require_nonzero(n2, "the logarithm of the zero quaternion is undefined.")
        f = functions_for(*self.components)
        v2 = self.x * self.x + self.y * self.y + self.z * self.z
        vlen = f.sqrt(v2)
        log_norm = f.log(n2) / 2
        if f is NUMERIC:
            # |v| by hypot, not √(x² + y² + z²): the squares of a tiny vector part (1e-158, say)
            # fall into the denormals and lose digits, and v̂ = v/|v| would then not be a unit vector.
            vlen = np.hypot(np.hypot(self.x, self.y), self.z)
            angle = np.arctan2(vlen, self.s)  # acos(s/|q|), accurately
            safe = np.where(vlen > 0, vlen, 1.0)
            ux, uy, uz = self.x / safe, self.y / safe, self.z / safe  # v̂, or 0 where v = 0
            negative_real = (vlen == 0) & (self.s < 0)
            return Quaternion(log_norm, np.where(negative_real, np.pi, angle * ux), angle * uy, angle * uz)
        if sympy.simplify(v2) == 0:
            if sympy.ask(sympy.Q.negative(self.s)):
                return Quaternion(log_norm, sympy.pi, 0, 0)
            return Quaternion(log_norm, 0, 0, 0)
        factor = sympy.acos(self.s / f.sqrt(n2)) / vlen
        return Quaternion(log_norm, factor * self.x, factor * self.y, factor * self.z)

    # ----------------------------------------------------------- rotation (§6)
    def rotate(self, v):
        """Rotate ``v[..., 3]``: the vector part of q [0, v] q⁻¹ (eq. 86–88). See :func:`quatbook.rotation.rotate`."""
        from .rotation import rotate

        return rotate(self, v)

    def to_matrix(self):
        """The 3×3 rotation matrix of q (the matrix form of eq. 86–88), shape ``(..., 3, 3)``. See :func:`quatbook.rotation.to_matrix`."""
        from .rotation import to_matrix

        return to_matrix(self)

    def to_axis_angle(self):
        """The axis v̂ and angle θ with q = ±[cos θ/2, sin θ/2 v̂] (eq. 88 read backwards). See :func:`quatbook.rotation.to_axis_angle`."""
        from .rotation import to_axis_angle

        return to_axis_angle(self)

    def to_euler(self):
        """The intrinsic z-y′-x″ angles (yaw, pitch, roll) of §8, where gimbal lock lives. See :func:`quatbook.rotation.to_euler`."""
        from .rotation import to_euler

        return to_euler(self)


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


def _inverse(s, x, y, z):
    """q⁻¹ = q* / |q|² = [s, −v] / |q|² (eq. 62), refusing the zero quaternion."""
    (n2,) = _norm_squared(s, x, y, z)
    require_nonzero(n2, "the zero quaternion has no inverse (|q|² = 0 in q* / |q|²).")
    return s / n2, -x / n2, -y / n2, -z / n2


def _is_zero(value, atol):
    if is_symbolic(value):
        return sympy.simplify(value) == 0
    return np.abs(value) <= atol


def as_quaternion(value) -> Quaternion:
    """Accept a :class:`Quaternion` or an array-like ``[..., 4]`` ([s, x, y, z], eq. 29) and return a Quaternion."""
    if isinstance(value, Quaternion):
        return value
    return Quaternion.from_array(value)


#: The quaternion units of eq. 32, i = [0, i], j = [0, j], k = [0, k], and 1 = [1, 0].
ONE = Quaternion(1, 0, 0, 0)
I = Quaternion(0, 1, 0, 0)
J = Quaternion(0, 0, 1, 0)
K = Quaternion(0, 0, 0, 1)
