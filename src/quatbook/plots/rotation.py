"""Figures and sliders for rotations (article §6): the half-angle discovery and axis-angle.

Everything numeric here is computed by the core (:class:`~quatbook.Quaternion`,
:func:`~quatbook.from_axis_angle`); this module only measures and draws.

:func:`half_angle_comparison` measures qp and q p q⁻¹ for the article's vectors (p = 2i,
v̂ = (i + k)/√2, eq. 81) with q = [cos α, sin α v̂] (eq. 71): the chapter's table of angles.

The chapter's two figures are explorables (:mod:`quatbook.explorables.space`):
:class:`~quatbook.explorables.space.HalfAngleExplorable` (qp next to q p q⁻¹) and
:class:`~quatbook.explorables.space.AxisAngleExplorable` (an object turned by q = [cos θ/2, sin θ/2 v̂], eq. 88).
"""

from __future__ import annotations

import numpy as np
from quatbook import Quaternion

#: The article's example (eq. 81): the axis 45° away from p, and p itself.
ARTICLE_AXIS = np.array([np.sqrt(2) / 2, 0.0, np.sqrt(2) / 2])
ARTICLE_P = np.array([2.0, 0.0, 0.0])


# ------------------------------------------------------------------ measuring
def turned_about(axis, before, after) -> float:
    """The angle in degrees, in [0, 360), by which ``after`` is turned from ``before`` about ``axis``.

    Both vectors are projected on the plane perpendicular to the axis and the
    signed angle between the projections is measured (right-hand rule). This is
    the "angle actually turned" of a rotation about that axis; it is NaN-free:
    if a projection is (almost) zero, the answer is 0.
    """
    n = np.asarray(axis, dtype=float)
    n = n / np.linalg.norm(n)
    a = np.asarray(before, dtype=float)
    b = np.asarray(after, dtype=float)
    a_perp = a - np.dot(a, n) * n
    b_perp = b - np.dot(b, n) * n
    if np.linalg.norm(a_perp) < 1e-12 or np.linalg.norm(b_perp) < 1e-12:
        return 0.0
    angle = np.degrees(np.arctan2(np.dot(n, np.cross(a_perp, b_perp)), np.dot(a_perp, b_perp)))
    angle = angle % 360.0
    return 0.0 if np.isclose(angle, 360.0) else float(angle)


def half_angle_comparison(theta_degrees: float) -> dict:
    """qp and q p q⁻¹ for the article's vectors at one angle α, with q = [cos α, sin α v̂] (eq. 71).

    ``theta_degrees`` is that angle α inside q, in degrees (the name is kept for callers).

    Returns
    -------
    dict
        ``q``, ``qp`` and ``sandwich`` (Quaternions) and, for each product, its real
        part, the length of its vector part, its full norm, the component of its
        vector part along v̂ (p has √2 there) and the angle (degrees) by which its
        vector part is turned from p about v̂.
    """
    theta = np.radians(theta_degrees)
    q = Quaternion.from_scalar_vector(np.cos(theta), np.sin(theta) * ARTICLE_AXIS)  # eq. 71, no half angle
    p = Quaternion.pure(ARTICLE_P)  # eq. 72
    qp = q * p  # eq. 82
    sandwich = q * p * q.inverse()  # eq. 86
    result = {"q": q, "theta": theta_degrees}
    for name, product in (("qp", qp), ("sandwich", sandwich)):
        vector = product.vector
        result[name] = product
        result[name + "_real"] = float(np.round(product.scalar, 12)) + 0.0  # no "−0.000" in readouts
        result[name + "_length"] = float(np.linalg.norm(vector))
        result[name + "_norm"] = float(product.norm())
        result[name + "_along"] = float(np.dot(vector, ARTICLE_AXIS))
        result[name + "_turned"] = turned_about(ARTICLE_AXIS, ARTICLE_P, vector)
    return result
