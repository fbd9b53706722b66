"""The tolerances of the core tests, named once.

Every comparison of floating-point results in the core tests uses one of these
names, so that a reader can see what "close" means and why. Most are a small
multiple of the machine epsilon: a function that is accurate loses only a few
roundings, and a test that allowed more would not notice when it lost more.
Relative tolerances are multiplied by the size of the result by the test.
"""

import numpy as np

#: The machine epsilon of float64 (2.2e-16): the spacing of floats just above 1.
EPS = float(np.finfo(np.float64).eps)
#: The machine epsilon of float32 (1.2e-7).
EPS32 = float(np.finfo(np.float32).eps)

#: |‖q‖ − 1| of a unit result (normalized, slerp, from_axis_angle, random rotations): a few roundings, ≈ 8.9e-16.
UNIT = 4 * EPS
#: Error of a well-conditioned result of size ~1 from a short chain of formulas (a product, rotate, to_matrix, a round trip): ≈ 1.8e-15.
WELL_CONDITIONED = 8 * EPS
#: Relative error after several products and square roots (three-factor associativity, squad, exact-vs-float comparisons): ≈ 1.4e-14.
CHAIN = 64 * EPS
#: Relative error of exp(log q) per unit of |ln|q||, since e^x turns an absolute error in x into a relative one.
EXP_LOG_PER_UNIT = 8 * EPS
#: Relative error of float32 results, kept float32 end to end (the CHAIN of float32): ≈ 7.6e-6.
FLOAT32 = 64 * EPS32
#: Difference from scipy.spatial.transform on the same input, both being accurate: ≈ 1.8e-15.
PEERS = 8 * EPS
#: Difference from a reference computed to 50 digits (mpmath) from the same binary inputs: ≈ 1.8e-15.
REFERENCE = 8 * EPS
#: Seeded sampling statistics (e.g. mean of q qᵀ over 20000 uniform rotations): ~5 standard deviations (0.25/√N each).
STATISTICAL = 0.01
#: Relative agreement of angular velocities from finite differences with step h = 1e-4 either side of a squad key: O(h).
FINITE_DIFFERENCE = 1e-2
#: Relative agreement of a measured error ratio, when dt is halved, with 2ᵖ for an integrator of order p (1, 2 or 4): 5 %.
ORDER_RATIO = 0.05
