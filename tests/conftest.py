"""Named edge cases and hypothesis strategies shared by the tests (style of quaternionic's conftest)."""

import os
import sys

import numpy as np
import pytest
import sympy
from hypothesis import settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from quatbook import Quaternion

# Property tests search at random on a developer's machine, where a new counter-example is news.
# In CI (CI=true) they replay a fixed sequence of examples instead, so that a run is reproducible
# and a red CI always means a change broke something; no deadline, since CI machines are shared.
settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)
settings.register_profile("dev", deadline=None)
settings.load_profile("ci" if os.environ.get("CI") else "dev")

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


# ------------------------------------------------------------------ the kinds of value
#: Three quaternions and a vector, written exactly. Every kind below holds these same numbers.
#: p and r are not unit (so the laws about norms and inverses mean something); q is a unit rotor.
EXACT_VALUES = {
    "p": (sympy.Rational(1, 2), -1, sympy.Rational(3, 2), 2),
    "q": (sympy.sqrt(2) / 2, 0, sympy.sqrt(2) / 2, 0),
    "r": (sympy.sqrt(3), -1, 2, sympy.Rational(1, 3)),
    "v": (1, -2, sympy.Rational(1, 2)),
}


class Kind:
    """The same quaternions p, q, r and vector v, held as one kind of value.

    ``close(actual, expected, scale)`` is the kind's notion of equality: for exact
    values the difference simplifies to zero; for numbers it is within the kind's
    tolerance times ``scale`` (the size of the values compared).
    """

    def __init__(self, name, p, q, r, v, tolerance):
        self.name, self.p, self.q, self.r, self.v, self.tolerance = name, p, q, r, v, tolerance

    @property
    def exact(self) -> bool:
        return self.name == "exact"

    def __repr__(self):
        return f"Kind({self.name})"

    @staticmethod
    def _entries(value):
        if isinstance(value, Quaternion):
            return value.as_array()
        if isinstance(value, sympy.MatrixBase):
            return np.array(value.tolist(), dtype=object)
        return np.asarray(value, dtype=object if _has_sympy(value) else None)

    def close(self, actual, expected, scale=1.0) -> bool:
        a, e = self._entries(actual), self._entries(expected)
        a, e = np.broadcast_arrays(a, e)
        if self.exact:
            return all(_simplifies_to_zero(sympy.sympify(x) - sympy.sympify(y)) for x, y in zip(a.flat, e.flat))
        error = np.max(np.abs(a.astype(float) - e.astype(float)))
        return bool(error <= self.tolerance * scale)


def _simplifies_to_zero(difference) -> bool:
    """True when sympy proves ``difference`` = 0 (expanding first: it makes sums of squares of sines collapse)."""
    if difference == 0:
        return True
    expanded = sympy.expand(difference)
    return expanded == 0 or sympy.simplify(expanded) == 0 or sympy.simplify(difference) == 0


def _has_sympy(value) -> bool:
    return any(isinstance(x, sympy.Basic) for x in np.asarray(value, dtype=object).flat)


def _kind(name):
    from tolerances import CHAIN, FLOAT32

    as_float = {k: np.array([float(c) for c in v]) for k, v in EXACT_VALUES.items()}
    if name == "exact":
        p, q, r = (Quaternion(*(sympy.sympify(c) for c in EXACT_VALUES[k])) for k in "pqr")
        return Kind(name, p, q, r, [sympy.sympify(c) for c in EXACT_VALUES["v"]], 0)
    if name == "float":
        p, q, r = (Quaternion(*as_float[k].tolist()) for k in "pqr")
        return Kind(name, p, q, r, as_float["v"].tolist(), CHAIN)
    if name == "float32":
        p, q, r = (Quaternion.from_array(as_float[k].astype(np.float32)) for k in "pqr")
        return Kind(name, p, q, r, as_float["v"].astype(np.float32), FLOAT32)
    # a batch of three: each of p, q, r runs through all three values, in a different order
    rows = [as_float[k] for k in "pqr"]
    p, q, r = (Quaternion.from_array(np.stack(rows[n:] + rows[:n])) for n in range(3))
    return Kind(name, p, q, r, np.stack([as_float["v"], -as_float["v"], 2 * as_float["v"]]), CHAIN)


KINDS = ["float", "float32", "batch", "exact"]


@pytest.fixture(params=KINDS)
def kind(request):
    """The same quaternions as one float64 value, float32, a batch of three, and exact sympy values."""
    return _kind(request.param)


# ------------------------------------------------------------------ the built book, made while other tests run
#: Fixtures that hand a test the built book (teacher edition) or the student edition beside it.
BUILD_FIXTURES = {"book_build": 1, "student_build": 2}


def _needs_build(item) -> int:
    """0 for a test that needs no built book, 1 for one that needs the book, 2 for the student edition too."""
    return max((BUILD_FIXTURES.get(name, 0) for name in getattr(item, "fixturenames", ())), default=0)


def pytest_collection_modifyitems(items):
    """The tests that need no built book first, then those that read the book, then the student edition:
    the book builds in the background meanwhile (pytest_collection_finish)."""
    items.sort(key=_needs_build)  # stable: the order within each group is pytest's own


def pytest_collection_finish(session):
    """Start building the book, when a test collected needs it and it is stale (browser_support.start_building)."""
    needed = max(map(_needs_build, session.items), default=0)
    if needed:
        from browser_support import start_building

        start_building(student=needed == 2)


def pytest_sessionfinish(session):
    if "browser_support" in sys.modules:
        sys.modules["browser_support"].finish_building()
