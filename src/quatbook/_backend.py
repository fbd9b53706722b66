"""Shared plumbing: pick numpy or sympy functions, and validate input.

Every maths function in :mod:`quatbook` is written once. When any input is a
sympy expression the sympy versions of ``sqrt``, ``cos`` … are used, so the
very same code that rotates a million numpy vectors also proves identities.
"""

from __future__ import annotations

import numpy as np
import sympy


def is_symbolic(*values) -> bool:
    """True when any value is a sympy expression (or an object array holding one)."""
    for value in values:
        if isinstance(value, sympy.Basic):
            return True
        if isinstance(value, np.ndarray) and value.dtype == object:
            if any(isinstance(v, sympy.Basic) for v in value.flat):
                return True
    return False


class _Functions:
    """A namespace of elementary functions, for numpy or for sympy."""

    def __init__(self, module):
        self.sqrt = module.sqrt
        self.cos = module.cos
        self.sin = module.sin
        self.exp = module.exp
        self.log = module.log
        if module is np:
            self.acos = np.arccos
            self.atan2 = np.arctan2
        else:
            self.acos = sympy.acos
            self.atan2 = sympy.atan2


NUMERIC = _Functions(np)
SYMBOLIC = _Functions(sympy)


def functions_for(*values) -> _Functions:
    """The numpy functions, or the sympy ones when any value is symbolic."""
    return SYMBOLIC if is_symbolic(*values) else NUMERIC


def as_components(value, size: int, what: str):
    """Split an array-like whose last axis has ``size`` entries into its components.

    Raises
    ------
    ValueError
        If the last axis does not have ``size`` entries.
    """
    array = np.asarray(value)
    if array.ndim == 0 or array.shape[-1] != size:
        raise ValueError(
            f"{what} must have shape (..., {size}), with the {size} components on the last axis; "
            f"got shape {array.shape}."
        )
    if array.dtype == object and array.ndim == 1:
        return tuple(sympy.sympify(c) for c in array)
    return tuple(np.moveaxis(array, -1, 0))


def require_finite(*arrays, what: str) -> None:
    """Raise ``ValueError`` if any numeric value is NaN or infinite (sympy values pass)."""
    if is_symbolic(*arrays):
        return
    for array in arrays:
        if not np.all(np.isfinite(array)):
            raise ValueError(f"{what} contains NaN or infinity; a rotation needs finite numbers.")


def require_nonzero(norm_squared, message: str) -> None:
    """Raise ``ValueError(message)`` if a (squared) norm is zero anywhere."""
    if is_symbolic(norm_squared):
        zero = sympy.simplify(norm_squared) == 0
    else:
        zero = not np.all(norm_squared)  # one pass: is any entry zero?
    if zero:
        raise ValueError(message)
