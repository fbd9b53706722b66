"""Rotations of four dimensions, and why a rotation of space needs the half angle (beyond the article).

Multiplying by a unit quaternion keeps lengths (|qp| = |q||p|), so p ↦ q p and p ↦ p q are
rotations of ℝ⁴, the space of all quaternions. Their matrices are [q]_L and [q]_R:

* :func:`left_multiplication_matrix` gives [q]_L, with [q]_L p = q p for p as a column [s, x, y, z];
* :func:`right_multiplication_matrix` gives [q]_R, with [q]_R p = p q.

For q = [cos α, sin α v̂], [q]_L turns two perpendicular planes of ℝ⁴, each by α: the plane of 1
and v̂, and the plane of the pure quaternions perpendicular to v̂. A rotation that turns two
perpendicular planes by the same angle is called *isoclinic* (or a Clifford rotation). [q⁻¹]_R,
that is p ↦ p q⁻¹, turns the same two planes by α, but the other way in the plane of 1 and v̂.
The sandwich q p q⁻¹ is the product [q]_L [q⁻¹]_R of the two (they commute): the turns cancel in
the plane of 1 and v̂, which keeps the scalar part and the axis, and add in the other. That
plane is the plane of space perpendicular to the axis, turned by 2α. So a rotation of space by
θ needs α = θ/2: the half angle of eq. 88.

* :func:`left_and_right_factors` finds, for any rotation M of ℝ⁴, the unit quaternions a and b
  with M p = a p b. Every rotation of ℝ⁴ has this form (Cayley, 1855), and (a, b) and (−a, −b)
  give the same one.
"""

from __future__ import annotations

import numpy as np  # noqa: F401 (the examples use it)

from . import formulas
from .boundary import MATRIX_4, guard, quaternion, rotation_of_four_dimensions
from .quaternion import Quaternion
from .rotation import from_matrix

__all__ = ["left_multiplication_matrix", "right_multiplication_matrix", "left_and_right_factors"]

_LEFT = guard(formulas.left_multiplication_matrix, quaternion("q"), returns=MATRIX_4, what="the matrix [q]_L")
_RIGHT = guard(formulas.right_multiplication_matrix, quaternion("q"), returns=MATRIX_4, what="the matrix [q]_R")


def left_multiplication_matrix(q):
    """The 4×4 matrix [q]_L of left multiplication, p ↦ q p: [q]_L p = q p for p as a column [s, x, y, z].

    The Hamilton product (eq. 31) is linear in each factor, so multiplying by a fixed q on the left
    is a matrix (:func:`quatbook.formulas.left_multiplication_matrix`). For a unit q it is a rotation
    of ℝ⁴ that turns the plane of 1 and v̂ and the plane perpendicular to it, each by the angle α of
    q = [cos α, sin α v̂].

    Parameters
    ----------
    q : Quaternion or array_like, shape (..., 4)
        Any quaternion (numbers or sympy expressions).

    Returns
    -------
    ndarray, shape (..., 4, 4); a sympy.Matrix for a single exact q

    Examples
    --------
    >>> L = left_multiplication_matrix([0, 0, 0, 1])  # k
    >>> L @ np.array([0, 1, 0, 0])                     # k i = j
    array([0., 0., 1., 0.])
    """
    return _LEFT(q)


def right_multiplication_matrix(q):
    """The 4×4 matrix [q]_R of right multiplication, p ↦ p q: [q]_R p = p q for p as a column [s, x, y, z].

    As :func:`left_multiplication_matrix`, with the product's other factor fixed
    (:func:`quatbook.formulas.right_multiplication_matrix`). [a]_L and [b]_R commute, since
    (a p) b = a (p b): the associative law (eq. 35) written with matrices.

    Parameters
    ----------
    q : Quaternion or array_like, shape (..., 4)
        Any quaternion (numbers or sympy expressions).

    Returns
    -------
    ndarray, shape (..., 4, 4); a sympy.Matrix for a single exact q

    Examples
    --------
    >>> R = right_multiplication_matrix([0, 0, 0, 1])  # k
    >>> R @ np.array([0, 1, 0, 0])                      # i k = −j
    array([ 0.,  0., -1.,  0.])
    """
    return _RIGHT(q)


def left_and_right_factors(matrix, atol=None) -> tuple[Quaternion, Quaternion]:
    """The unit quaternions a and b with M p = a p b, for a rotation M of ℝ⁴.

    M sends 1 to a·1·b = ab. Multiplying its results on the right by (ab)⁻¹ gives the map
    p ↦ a p b (ab)⁻¹ = a p a⁻¹, the sandwich of a: it fixes 1, and its lower-right 3×3 block is the
    rotation matrix of a, which :func:`~quatbook.from_matrix` reads (with the scalar part of a
    made ≥ 0). Then b = a⁻¹ (ab). The other answer is (−a, −b): the same rotation of ℝ⁴.

    Parameters
    ----------
    matrix : array_like, shape (..., 4, 4)
        Rotations of ℝ⁴: orthonormal, with determinant +1, to within ``atol``.
    atol : float, optional
        How far M Mᵀ may be from the identity, and det M from 1; by default the square root of the
        epsilon of the matrix's float type (1.5e-8 for float64).

    Returns
    -------
    (Quaternion, Quaternion)
        a (its scalar part ≥ 0) and b, unit quaternions.

    Raises
    ------
    ValueError
        If the shape is not (..., 4, 4), an entry is NaN or infinite, or a matrix is not a rotation
        (a determinant of −1 is a reflection, which has no such factors).
    TypeError
        For sympy entries: from_matrix needs numbers.

    Examples
    --------
    >>> from quatbook import from_axis_angle
    >>> a, b = from_axis_angle([0, 0, 1], 1.0), from_axis_angle([1, 0, 0], 2.0)
    >>> M = left_multiplication_matrix(a) @ right_multiplication_matrix(b)
    >>> found_a, found_b = left_and_right_factors(M)
    >>> bool(found_a.isclose(a) and found_b.isclose(b))
    True
    """
    m = rotation_of_four_dimensions(matrix, "the matrix M", atol)
    ab = Quaternion.from_array(m[..., :, 0])                    # M·1 = a·1·b = ab
    sandwich = right_multiplication_matrix(ab.conjugate()) @ m  # p ↦ (a p b)(ab)⁻¹ = a p a⁻¹, as |ab| = 1
    a = from_matrix(sandwich[..., 1:, 1:], atol=atol)
    return a, a.conjugate() * ab
