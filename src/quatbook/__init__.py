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

**The contract.** A value is *numeric* (float64 by default; float32 kept when every array
argument is float32; ints and bools become floats first) or *exact* (sympy expressions).
Anything else (complex, str, None, other objects) raises ``TypeError`` naming the argument;
NaN or infinity raises ``ValueError`` naming it (and the first bad index of a batch), and so
does a zero quaternion or axis where a direction is needed. Whole numbers join exact work
as sympy Integers; any other float meeting an exact value raises ``TypeError``. A function
that cannot work exactly (``to_euler``, ``from_matrix``, ``mean_rotation`` …) says so with a
``TypeError``. A numeric result too large for a float raises ``OverflowError``.

**Return types.** A quaternion-valued function returns a :class:`Quaternion`, except that a
function given its quaternions only as plain arrays returns an array ``[..., 4]``. Vectors
come back as ndarrays ``(..., 3)`` (object arrays for exact input), matrices as ndarrays
``(..., 3, 3)`` (a ``sympy.Matrix`` for a single exact quaternion), scalars as Python floats
for one float64 quaternion, ndarrays for a batch or float32, sympy expressions for exact input.
Quaternions are immutable: their components are copied when built and are read-only.

Modules: :mod:`~quatbook.complex_plane` (§2–4), :mod:`~quatbook.quaternion` (§5),
:mod:`~quatbook.rotation` (§6, §8), :mod:`~quatbook.euler` (§8),
:mod:`~quatbook.interpolation` (§7), :mod:`~quatbook.kinematics` (angular velocity and its integration:
beyond the article), :mod:`~quatbook.hypersphere` (the unit quaternions as the
3-sphere, seen by stereographic projection: beyond the article), :mod:`~quatbook.four_dimensions`
(left and right multiplication as rotations of ℝ⁴: why the half angle, beyond the article) and :mod:`~quatbook.symbolic` (sympy helpers);
:mod:`~quatbook.kinds` holds the two kinds and the rule for mixing them, :mod:`~quatbook.formulas` the
equations (one plain function each), and :mod:`~quatbook.boundary` the one place where arguments
are read and checked and results shaped.
"""

from . import (boundary, complex_plane, euler, formulas, four_dimensions, hypersphere, interpolation, kinematics, kinds,
               rotation, symbolic)
from .euler import euler_to_matrix, from_euler, is_gimbal_locked, to_euler
from .four_dimensions import left_and_right_factors, left_multiplication_matrix, right_multiplication_matrix
from .hypersphere import inverse_stereographic_projection, rotations_taking, stereographic_projection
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
from .kinematics import angular_velocity, integrate_angular_velocity
from .quaternion import ONE, I, J, K, Quaternion, as_quaternion
from .rotation import (
    allclose,
    from_axis_angle,
    from_matrix,
    isclose,
    mean_rotation,
    random_rotations,
    rotate,
    rotate_by_sandwich,
    rotation_angle,
    rotation_between,
    rotation_distance,
    to_axis_angle,
    to_matrix,
)

__version__ = "0.2.0"

__all__ = [
    "Quaternion", "as_quaternion", "ONE", "I", "J", "K",
    "from_axis_angle", "to_axis_angle", "rotate", "rotate_by_sandwich", "to_matrix", "from_matrix",
    "from_euler", "to_euler", "euler_to_matrix", "is_gimbal_locked", "rotation_between",
    "rotation_angle", "rotation_distance", "isclose", "allclose", "random_rotations", "mean_rotation",
    "lerp", "nlerp", "slerp", "slerp_by_power", "squad", "squad_control_points", "squad_path",
    "slerp_path", "make_continuous", "angular_speed", "integrate_angular_velocity", "angular_velocity",
    "stereographic_projection", "inverse_stereographic_projection", "rotations_taking",
    "left_multiplication_matrix", "right_multiplication_matrix", "left_and_right_factors",
    "boundary", "complex_plane", "euler", "formulas", "four_dimensions", "hypersphere", "interpolation", "kinematics",
    "kinds", "rotation", "symbolic",
]
