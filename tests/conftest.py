"""Named edge cases and hypothesis strategies shared by the tests (style of quaternionic's conftest)."""

import numpy as np
import pytest
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from quatbook import Quaternion

#: Batch shapes every array operation is checked on (as in rowan's tests).
SHAPES = [(), (1,), (3, 4), (12, 7, 3)]

ZERO = Quaternion(0, 0, 0, 0)
BASIS = {"1": Quaternion(1, 0, 0, 0), "i": Quaternion(0, 1, 0, 0), "j": Quaternion(0, 0, 1, 0), "k": Quaternion(0, 0, 0, 1)}
#: Components that no Quaternion accepts: each is refused, by name, where it enters.
NAN = [np.nan, 0.0, 0.0, 0.0]
INF = [np.inf, 0.0, 0.0, 0.0]


def random_unit(shape=(), seed=0):
    """Random unit quaternions with a fixed seed: uniform on the 3-sphere."""
    q = np.random.default_rng(seed).normal(size=shape + (4,))
    return Quaternion.from_array(q / np.linalg.norm(q, axis=-1, keepdims=True))


@pytest.fixture(params=SHAPES, ids=lambda s: f"shape{s}")
def shape(request):
    return request.param


finite = st.floats(min_value=-10, max_value=10, allow_nan=False, allow_infinity=False, width=64)
quaternion_arrays = hnp.arrays(np.float64, (4,), elements=finite)


@st.composite
def quaternions(draw, min_norm=1e-2):
    """Arbitrary quaternions with |q| ≥ min_norm, so inverses and logs stay well conditioned."""
    a = draw(quaternion_arrays)
    if np.linalg.norm(a) < min_norm:
        a = a + np.array([1.0, 0, 0, 0])
    return Quaternion.from_array(a)


@st.composite
def unit_quaternions(draw):
    return draw(quaternions(min_norm=0.1)).normalized()


vectors = hnp.arrays(np.float64, (3,), elements=finite)
