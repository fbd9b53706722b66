"""Stating and proving identities with sympy, on the core code itself.

The chapters build symbolic quaternions here, push them through the very same
:class:`~quatbook.Quaternion` methods that handle numpy arrays, and let sympy
decide whether two sides are equal. Nothing is re-implemented for sympy.

>>> from quatbook.symbolic import quaternion_symbols, verify
>>> q = quaternion_symbols("q")
>>> verify(q * q.conjugate(), q.norm_squared(), "q q* = |q|²")
✔ q q* = |q|²
"""

from __future__ import annotations

import numpy as np
import sympy
from sympy.algebras.quaternion import Quaternion as SympyQuaternion

from .quaternion import Quaternion


def quaternion_symbols(name: str = "q", real: bool = True) -> Quaternion:
    """A quaternion of four real sympy symbols s_name, x_name, y_name, z_name (eq. 29's [s, xi + yj + zk])."""
    s, x, y, z = sympy.symbols(f"s_{name} x_{name} y_{name} z_{name}", real=real)
    return Quaternion(s, x, y, z)


def vector_symbols(name: str = "v", real: bool = True) -> np.ndarray:
    """A 3-vector (x_name, y_name, z_name) of real sympy symbols, as an object array."""
    return np.array(sympy.symbols(f"x_{name} y_{name} z_{name}", real=real), dtype=object)


def _flatten(value) -> list:
    if isinstance(value, Quaternion):
        return list(value.components)
    if isinstance(value, sympy.MatrixBase):
        return list(value)
    if isinstance(value, (np.ndarray, list, tuple)):
        return [sympy.sympify(v) for v in np.asarray(value, dtype=object).ravel()]
    return [sympy.sympify(value)]


def simplify(value):
    """Simplify each component of a Quaternion, array, matrix or expression."""
    if isinstance(value, Quaternion):
        return Quaternion(*(sympy.simplify(c) for c in value.components))
    if isinstance(value, sympy.MatrixBase):
        return value.applyfunc(sympy.simplify)
    if isinstance(value, np.ndarray):
        return np.vectorize(sympy.simplify, otypes=[object])(value)
    return sympy.simplify(value)


def difference(lhs, rhs) -> list:
    """The simplified component-wise differences lhs − rhs (all zero when the identity holds)."""
    if isinstance(lhs, Quaternion) and not isinstance(rhs, Quaternion) and np.ndim(rhs) == 0:
        rhs = Quaternion(rhs)  # a number on one side stands for the real quaternion [λ, 0] (eq. 43)
    if isinstance(rhs, Quaternion) and not isinstance(lhs, Quaternion) and np.ndim(lhs) == 0:
        lhs = Quaternion(lhs)
    left, right = _flatten(lhs), _flatten(rhs)
    if len(left) != len(right):
        raise ValueError(f"cannot compare {len(left)} components with {len(right)}.")
    return [sympy.simplify(sympy.expand(a - b)) for a, b in zip(left, right)]


def is_identity(lhs, rhs) -> bool:
    """True when every component of lhs − rhs simplifies to 0."""
    return all(_is_zero(d) for d in difference(lhs, rhs))


def _is_zero(value) -> bool:
    """True for 0, and for a float 0.0 (which sympy ≥ 1.13 no longer calls equal to 0)."""
    return value == 0 or value.is_zero is True


class Verified:
    """The record of an identity that sympy has proved: shows as '✔ label' in notebooks."""

    def __init__(self, label: str):
        self.label = label

    def __repr__(self) -> str:
        return f"✔ {self.label}"

    def _repr_markdown_(self) -> str:
        return f"✔ **verified:** {self.label}"


def verify(lhs, rhs, label: str = "identity") -> Verified:
    """Prove lhs = rhs symbolically, or raise ``AssertionError`` showing what is left over.

    Both sides may be Quaternions, vectors, matrices or expressions, built with
    the core code. Use it in chapters so that a false identity breaks the build.
    """
    leftover = difference(lhs, rhs)
    if not all(_is_zero(d) for d in leftover):
        raise AssertionError(f"{label} does not hold: lhs − rhs simplifies to {leftover}")
    return Verified(label)


def to_sympy(q: Quaternion) -> SympyQuaternion:
    """The same quaternion as sympy's own ``sympy.algebras.quaternion.Quaternion`` (scalar first too)."""
    return SympyQuaternion(*(sympy.sympify(c) for c in q.components))


def from_sympy(q: SympyQuaternion) -> Quaternion:
    """A :class:`~quatbook.Quaternion` from sympy's own quaternion."""
    return Quaternion(q.a, q.b, q.c, q.d)
