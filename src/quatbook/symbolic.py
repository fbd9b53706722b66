"""Stating and proving identities with sympy, on the core code itself.

The chapters build symbolic quaternions here, push them through the very same
:class:`~quatbook.Quaternion` methods that handle numpy arrays, and let sympy
decide whether two sides are equal. Nothing is re-implemented for sympy.

>>> from quatbook.symbolic import quaternion_symbols, verify
>>> q = quaternion_symbols("q")
>>> verify(q * q.conjugate(), q.norm_squared(), "eq. 57: q q* = |q|²")
✔ eq. 57: q q* = |q|² (general proof, all real s_q, x_q, y_q, z_q)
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


def exact_units() -> tuple[Quaternion, Quaternion, Quaternion, Quaternion]:
    """The units 1, i, j, k with sympy Integer components, for exact worked examples (eq. 32).

    ``quatbook.ONE, I, J, K`` hold floats; these hold exact numbers, so products of them are exact.
    """
    zero, one = sympy.Integer(0), sympy.Integer(1)
    return (Quaternion(one, zero, zero, zero), Quaternion(zero, one, zero, zero),
            Quaternion(zero, zero, one, zero), Quaternion(zero, zero, zero, one))


def vector_symbols(name: str = "v", real: bool = True) -> np.ndarray:
    """A 3-vector (x_name, y_name, z_name) of real sympy symbols, as an object array."""
    return np.array(sympy.symbols(f"x_{name} y_{name} z_{name}", real=real), dtype=object)


def _flatten(value) -> list:
    if isinstance(value, Quaternion):
        return [sympy.sympify(c) for c in value.components]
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


# The four kinds of check the book makes, from strongest to weakest, and a fifth that proves nothing
# new: that the core's code computes what a definition says. Every verdict names its kind, so that
# no reader takes a worked example for a proof, or a definition for a theorem.
GENERAL = "general proof"
SPECIAL_CASE = "proof for a special case"
EXACT_EXAMPLE = "exact worked example"
NUMERIC = "numeric check"
DEFINITION = "definition"
KINDS = (GENERAL, SPECIAL_CASE, EXACT_EXAMPLE, NUMERIC, DEFINITION)

# The assumption a symbol was made with, strongest first, as a reader would say it.
_ASSUMPTION_WORDS = (("integer", "integer"), ("positive", "positive"), ("nonnegative", "non-negative"),
                     ("real", "real"))


def _free_symbols(values: list) -> list:
    symbols = set().union(*(v.free_symbols for v in values)) if values else set()
    return sorted(symbols, key=lambda symbol: (str(symbol).rpartition("_")[2], str(symbol)))  # q's together


def _made_of_floats(value, flat: list) -> bool:
    """True if the value (``flat``: its components) was computed in floating point: a float
    Quaternion, float array or float."""
    if isinstance(value, Quaternion):
        return not value.is_symbolic
    if isinstance(value, (float, np.floating)) or (isinstance(value, np.ndarray) and value.dtype.kind == "f"):
        return True
    return any(v.has(sympy.Float) for v in flat)


def _whole_numbers(flat: list) -> bool:
    return all(float(f).is_integer() for v in flat for f in v.atoms(sympy.Float))


def _describe_symbols(symbols: list) -> str:
    """'all real s_q, x_q; all positive θ': for which values a symbolic proof holds."""
    groups: dict[str, list[str]] = {}
    for symbol in symbols:
        word = next((w for key, w in _ASSUMPTION_WORDS if getattr(symbol, f"is_{key}")), "complex")
        groups.setdefault(word, []).append(str(symbol))
    parts = []
    for word, names in groups.items():
        shown = ", ".join(names) if len(names) <= 8 else ", ".join(names[:6]) + f", … ({len(names)} symbols)"
        parts.append(f"all {word} {shown}")
    return "; ".join(parts)


class Verified:
    """The record of a check that passed: shows as '✔ label (what kind of check, for which values)'.

    ``kind`` is one of :data:`KINDS`; ``scope`` says for which values it holds.
    """

    def __init__(self, label: str, kind: str = GENERAL, scope: str = ""):
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}; got {kind!r}")
        self.label, self.kind, self.scope = label, kind, scope

    def _verdict(self) -> str:
        return f"{self.kind}, {self.scope}" if self.scope else self.kind

    def __repr__(self) -> str:
        return f"✔ {self.label} ({self._verdict()})"

    def _repr_markdown_(self) -> str:
        return f"✔ {self.label} *({self._verdict()})*"


def verify(lhs, rhs, label: str = "identity", *, case: str | None = None, where: str | None = None,
           definition: bool = False) -> Verified:
    """Prove lhs = rhs with sympy, or raise ``AssertionError`` showing what is left over.

    Both sides may be Quaternions, vectors, matrices or expressions, built with
    the core code. Use it in chapters so that a false identity breaks the build.

    The verdict says what was proved, from the free symbols of the two sides:

    - symbols and no ``case``: a **general proof**, for all values the symbols allow
      (their assumptions, such as real or positive, are listed);
    - symbols and ``case="…"``: a **proof for a special case**, which ``case`` names
      (for example ``case="the axis k"``);
    - ``where="…"`` states a condition the proof used beyond the symbols' assumptions, such as
      ``where="0 < α < π"`` when a simplification holds only on that branch; the verdict then
      says the proof holds there and nowhere else;
    - symbols and ``definition=True``: a **definition**. The identity is what an equation defines
      (eq. 53: q* = [s, −v]) and the proof shows that the core's code computes it, for all values of
      the symbols; it proves nothing beyond the definition. It needs symbols, exact input and no
      ``case``;
    - no symbols: an **exact worked example** with sympy numbers;
    - ``lhs`` (the side computed) computed in floating point, or ``rhs`` holding a float that is not
      a whole number: a **numeric check**, since floats are rounded. An expected value written with
      whole numbers, such as ``Quaternion(0, 0, 0, 0)``, is exact, as in the core's mixing rule.

    >>> one, i, j, k = exact_units()
    >>> verify(i * j * k, -1, "eq. 25: ijk = −1")
    ✔ eq. 25: ijk = −1 (exact worked example)
    >>> q = quaternion_symbols("q")
    >>> verify(q.conjugate(), Quaternion(q.scalar, *(-q.vector)), "eq. 53: q* = [s, −v]", definition=True)
    ✔ eq. 53: q* = [s, −v] (definition, the code computes it for all real s_q, x_q, y_q, z_q)
    >>> from quatbook import from_axis_angle
    >>> verify(from_axis_angle([0, 0, 1], 0.5).norm(), 1, "|q| = 1")
    ✔ |q| = 1 (numeric check, in floating point)
    """
    leftover = difference(lhs, rhs)
    if not all(_is_zero(d) for d in leftover):
        raise AssertionError(f"{label} does not hold: lhs − rhs simplifies to {leftover}")
    left, right = _flatten(lhs), _flatten(rhs)
    symbols = _free_symbols(left + right)
    if definition:
        if case or not symbols or _made_of_floats(lhs, left) or _made_of_floats(rhs, right):
            raise ValueError(f"{label}: definition=True says the code computes a definition for every value, "
                             "so it needs symbols, exact input and no case=")
        return Verified(label, DEFINITION, "the code computes it for " + _describe_symbols(symbols)
                        + (f", where {where}" if where else ""))
    if _made_of_floats(lhs, left) or (_made_of_floats(rhs, right) and not _whole_numbers(right)):
        return Verified(label, NUMERIC, "in floating point" + (f", at {case}" if case else ""))
    if not symbols:
        return Verified(label, SPECIAL_CASE if case else EXACT_EXAMPLE, case or "")
    scope = _describe_symbols(symbols) + (f", where {where}" if where else "")
    return Verified(label, SPECIAL_CASE, f"{case}; {scope}") if case else Verified(label, GENERAL, scope)


def verify_numerically(label: str, computed, expected, *, at: str, atol: float) -> Verified:
    """Check computed ≈ expected to within ``atol`` at the sample points ``at`` names, or raise.

    The weakest kind of check: it holds at these points, to this tolerance, and says nothing
    about the others. NaN or infinity anywhere fails.

    >>> verify_numerically("1 + 1 = 2", [1 + 1.0], [2], at="one point", atol=0)
    ✔ 1 + 1 = 2 (numeric check, at one point: largest difference 0, tolerance 0)
    """
    gap = np.abs(np.asarray(computed, dtype=float) - np.asarray(expected, dtype=float))
    largest = float(np.max(gap)) if gap.size else 0.0
    if not np.all(np.isfinite(gap)) or largest > atol:
        raise AssertionError(f"{label} fails at {at}: largest difference {largest:.2g} > tolerance {atol:g}")
    return Verified(label, NUMERIC, f"at {at}: largest difference {largest:.2g}, tolerance {atol:g}")


def to_sympy(q: Quaternion) -> SympyQuaternion:
    """The same quaternion as sympy's own ``sympy.algebras.quaternion.Quaternion`` (scalar first too)."""
    return SympyQuaternion(*(sympy.sympify(c) for c in q.components))


def from_sympy(q: SympyQuaternion) -> Quaternion:
    """A :class:`~quatbook.Quaternion` from sympy's own quaternion."""
    return Quaternion(q.a, q.b, q.c, q.d)
