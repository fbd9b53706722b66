"""quatbook: the core package of *Understanding Quaternions, an interactive book*.

Conventions, used everywhere in the package and the book:

* **Hamilton's convention**: i² = j² = k² = ijk = −1 and ij = k, ji = −k (eq. 25–26).
* **Scalar first**: a quaternion is ``[s, x, y, z]``, the article's ordered pair [s, v] (eq. 28).
  (SciPy's ``Rotation`` is scalar-last by default; sympy's Quaternion is scalar-first.)
* **Active rotation**: p′ = q p q⁻¹ with q = [cos θ/2, sin θ/2 v̂] (eq. 88). Angles are in
  radians in the API; sliders in the book label them in degrees.
* **Arrays first**: every operation accepts a single quaternion or a batch of shape
  ``(..., 4)`` and broadcasts like numpy.
* **Generic over number types**: floats, numpy arrays and sympy expressions go through the
  same code, so sympy can prove identities about the code being taught.

Modules: :mod:`~quatbook.complex_plane` (§2–4), :mod:`~quatbook.quaternion` (§5),
:mod:`~quatbook.rotation` (§6, §8), :mod:`~quatbook.interpolation` (§7) and
:mod:`~quatbook.symbolic` (sympy helpers).
"""

from . import complex_plane, interpolation, rotation, symbolic
from .interpolation import (
    angular_speed,
    lerp,
    make_continuous,
    nlerp,
    slerp,
    slerp_by_power,
    slerp_path,
    squad,
    squad_control_points,
    squad_path,
)
from .quaternion import ONE, I, J, K, Quaternion, as_quaternion
from .rotation import (
    euler_to_matrix,
    from_axis_angle,
    from_euler,
    from_matrix,
    is_gimbal_locked,
    rotate,
    rotate_by_sandwich,
    rotation_between,
    to_axis_angle,
    to_euler,
    to_matrix,
)

__version__ = "0.1.0"

__all__ = [
    "Quaternion", "as_quaternion", "ONE", "I", "J", "K",
    "from_axis_angle", "to_axis_angle", "rotate", "rotate_by_sandwich", "to_matrix", "from_matrix",
    "from_euler", "to_euler", "euler_to_matrix", "is_gimbal_locked", "rotation_between",
    "lerp", "nlerp", "slerp", "slerp_by_power", "squad", "squad_control_points", "squad_path",
    "slerp_path", "make_continuous", "angular_speed",
    "complex_plane", "interpolation", "rotation", "symbolic",
]
