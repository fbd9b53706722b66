"""The book's explorables: figures you grab, computing in the page with the core's own formulas.

Each explorable is one `anywidget <https://anywidget.dev>`_ widget (:class:`~quatbook.explorables.base.Explorable`):
in a notebook (JupyterLab, Notebook 7, VS Code, Colab) it is a live widget whose state a cell can
read and set (``w = RotorExplorable(); w.theta = 90``); in the HTML book, where no kernel runs, the
same JavaScript module runs on a model in the page. Its numbers come from :mod:`quatbook.formulas`
compiled to JavaScript (:mod:`quatbook.explorables.javascript`), so the page computes with the very
functions that the chapters' proofs run on.

* :class:`ComplexOperations` (chapter 1): drag z₁ and z₂; their sum, difference, product or quotient.
* :class:`PowersOfI` (chapter 2): the powers iⁿ, and i·z as a quarter turn of any z.
* :class:`RotorExplorable` (chapter 3): drag the rotor q = cos θ + i sin θ and the point p it turns.
* :class:`ProductOrderExplorable` (chapter 4): drag the axes of p and q; pq and qp side by side.
* :class:`HalfAngleExplorable` (chapter 5): qp next to q p q⁻¹ for q = [cos α, sin α v̂]: the sandwich turns by 2α.
* :class:`AxisAngleExplorable` (chapter 5): drag the axis v̂, the vector p and the angle θ; q p q⁻¹ turns p and a box.
* :class:`SlerpExplorable` (chapter 6): q₁ and q₂ as orientations, t to scrub; slerp beside nlerp and lerp.
* :class:`SquadExplorable` (chapter 7): drag the keys; SQUAD against piecewise slerp, with |ω| along the path.
* :class:`GimbalExplorable` (chapter 8): turn the yaw, pitch and roll rings; reach gimbal lock and see the lost direction.
* :class:`SameMotionExplorable` (chapter 8): yaw and roll moved together, at a free pitch and at the lock.
* :class:`DoubleCoverExplorable`, :class:`SlerpOnS3Explorable`, :class:`SquadOnS3Explorable` and :class:`FibreExplorable`
  (chapter 9): an object and its quaternion on the 3-sphere in projection, linked both ways.
* :class:`TwoPlanesExplorable` (chapter 10): the two planes of ℝ⁴ that qp, pq⁻¹ and q p q⁻¹ turn, beside the
  turn of space that the sandwich makes.
* :class:`SpinExplorable` (kinematics): drag the angular velocity ω; the exact turn q(t) = exp(½ ω t) beside
  Euler's, the midpoint rule's and RK4's steps of q̇ = ½ ω q, their error and their drift off the unit sphere.
"""

from .euler import GimbalExplorable, SameMotionExplorable
from .four_dimensions import TwoPlanesExplorable
from .hypersphere import DoubleCoverExplorable, FibreExplorable, SlerpOnS3Explorable, SquadOnS3Explorable
from .interpolation import SlerpExplorable, SquadExplorable
from .kinematics import SpinExplorable
from .plane import ComplexOperations, PowersOfI, RotorExplorable
from .space import AxisAngleExplorable, HalfAngleExplorable, ProductOrderExplorable

__all__ = ["ComplexOperations", "PowersOfI", "RotorExplorable", "ProductOrderExplorable", "HalfAngleExplorable", "AxisAngleExplorable", "SlerpExplorable",
           "SquadExplorable", "GimbalExplorable",
           "SameMotionExplorable",
           "DoubleCoverExplorable", "SlerpOnS3Explorable", "SquadOnS3Explorable", "FibreExplorable",
           "TwoPlanesExplorable", "SpinExplorable"]
