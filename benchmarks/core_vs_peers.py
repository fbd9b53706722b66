"""Time quatbook against numpy-quaternion, scipy's Rotation and pyquaternion: one call on a single quaternion, and batches.

Set-up (once):   pip install -r requirements.txt -r benchmarks/requirements.txt
Run:             python3 benchmarks/core_vs_peers.py                   (both tables: per call, then N = 10⁶, best of 5)
                 python3 benchmarks/core_vs_peers.py --per-call-only   (the per-call table alone, ~15 s)
                 python3 benchmarks/core_vs_peers.py --batch-only --n 100000 --repeat 3    (a quick look at batches)

**Per call (single quaternions).** One float64 quaternion (quatbook holds it as four
Python floats, its fast path), timed with ``timeit`` for one call in µs, best of
``--per-call-repeat`` measurements of at least ``--per-call-time`` seconds each, the three
columns taking turns. The statements timed are the calls themselves (no wrapper):

* quatbook:      ``q * p``, ``q.rotate(v)`` with v a list of 3 floats and with v an ndarray of
                 shape (3,), ``slerp(q, p, t)``, ``Quaternion.from_axis_angle(axis, angle)`` (axis a
                 list), ``q.to_matrix()``, ``q.inverse()``, ``q.normalized()``;
* pyquaternion:  ``q * p``, ``q.rotate(v)``, ``Quaternion.slerp(q, p, t)``,
                 ``Quaternion(axis=axis, angle=angle)``, ``q.rotation_matrix``, ``q.inverse``,
                 ``q.normalised``;
* plain Python:  the same maths on 4-tuples of floats, written below in this file
                 (:func:`hamilton`, :func:`rotated`, :func:`plain_slerp`, ...), with no checks:
                 what a user could write in a few lines. They take any non-zero quaternion as
                 quatbook does (rotate and to_matrix divide by |q|², slerp normalises its inputs
                 and uses acos, from_axis_angle normalises the axis with math.sqrt). For the
                 ndarray vector the formula runs on ``v.tolist()`` and returns a tuple.

q and p are unit quaternions 0.6 rad apart on the 4-sphere (so that pyquaternion's slerp
takes its slerp branch, not its lerp one, and nobody flips a sign). pyquaternion's
``normalised`` returns a copy without dividing when |q| is 1 to 1e-14, so a second row
times it (and the others) on 2q. All three are first checked to agree (up to q ↔ −q) on
200 random inputs. Goals (issue 10, item 7): every operation at most 0.5× pyquaternion,
and q * p, rotate, slerp and from_axis_angle at most 5× plain Python.

**Batches.** All four libraries get the same random inputs in one process: N unit quaternions
q₁, q₂, squad's keys q₁, q₃ and control points s₁, s₃, N vectors and N parameters t ∈ [0, 1].
Each library holds them in its own container, built before the clock starts:

* quatbook: ``Quaternion.from_array(a)`` of the ``(N, 4)`` array (scalar first);
* numpy-quaternion: ``quaternion.as_quat_array(a)`` (a view of the same array);
* scipy: ``Rotation.from_quat(a[:, [1, 2, 3, 0]])`` (scipy is scalar last);
* pyquaternion: one ``pyquaternion.Quaternion`` object per quaternion. Python
  objects are slow to build and to use, so it runs on the first ``--slice``
  inputs and its time is scaled up by N / slice.

Operations, and what each peer runs for them:

* compose    q₁ q₂ (eq. 31): ``q1 * q2`` in every library (scipy: ``r1 * r2``).
* rotate     q v q⁻¹ (eq. 88): ``q.rotate(v)``; numpy-quaternion has no element-wise
             rotate (``rotate_vectors`` rotates every vector by every quaternion), so it
             runs the sandwich ``as_vector_part(q * from_vector_part(v) * q.conj())``,
             its fastest way; scipy ``r.apply(v)``; pyquaternion ``q.rotate(v)``.
* inverse    q⁻¹ (eq. 62): ``q.inverse()``, ``np.reciprocal(q)``, ``r.inv()``, ``q.inverse``.
* to_matrix  the 3×3 matrices: ``q.to_matrix()``, ``as_rotation_matrix``, ``r.as_matrix()``,
             ``q.rotation_matrix``.
* slerp      N independent pairs, each at its own t (eq. 98): ``slerp(q1, q2, t)``;
             numpy-quaternion ``np.slerp_vectorized``; pyquaternion ``Quaternion.slerp``.
             scipy's ``Slerp`` interpolates one sequence of keys at many times, not N
             separate pairs, so for scipy slerp is eq. 96 written with its own
             composition: ``r1 * Rotation.from_rotvec(t * (r1.inv() * r2).as_rotvec())``.
* squad      eq. 103, slerp(slerp(q₁, q₃, t), slerp(s₁, s₃, t), 2t(1 − t)):
             quatbook ``squad``; numpy-quaternion ``np.squad_vectorized(t, q1, s1, s3, q3)``
             (the same formula in C); scipy and pyquaternion have no squad, so it is
             built from their slerp above, three slerps per eq. 103.

The inputs are chosen so that every library means the same thing: q₁·q₂ ≥ 0 (so the
short way round that quatbook and pyquaternion pick is the path numpy-quaternion
and scipy take too); squad's keys are within 120° of each other and each control
point is within 25° of its key, as squad's control points are, so that none of its
three slerps has a negative dot product (there quatbook's squad keeps the long way,
by design, and the peers' slerps do not). The script checks that all libraries agree (up to q ↔ −q) on
those inputs before it reports any time.

Each figure is the best of ``--repeat`` runs, the four libraries taking turns run by
run; the ratio is quatbook's time divided by the peer's (below 1: quatbook is faster).
Goals (issue 10, item 7): compose ≤ 4× and rotate ≤ 1.5× numpy-quaternion, slerp and
squad ≤ 1× numpy-quaternion, and every operation ≤ 1× scipy.
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import sys
import time
import timeit

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _machine import header, load_average  # noqa: E402

try:
    import pyquaternion
    import quaternion as npq  # numpy-quaternion
    from scipy.spatial.transform import Rotation
except ImportError as missing:  # pragma: no cover - a set-up message
    sys.exit(
        f"{missing}.\nThis benchmark compares quatbook with other libraries. Install them with\n"
        "    pip install -r benchmarks/requirements.txt\n(scipy comes with the main requirements.txt)."
    )

import quatbook
from quatbook import Quaternion, slerp, squad

OPERATIONS = ("compose", "rotate", "inverse", "to_matrix", "slerp", "squad")
PEERS = ("numpy-quaternion", "scipy", "pyquaternion")
#: Batch goals against numpy-quaternion (issue 10, item 7); every operation must also be ≤ 1× scipy.
BATCH_GOALS_NUMPY_QUATERNION = (("compose", 4.0), ("rotate", 1.5), ("slerp", 1.0), ("squad", 1.0))


# ------------------------------------------------------------------ the inputs
def random_unit_quaternions(rng, n):
    """Uniformly random unit quaternions, shape (n, 4), scalar first."""
    a = rng.normal(size=(n, 4))
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def near(rng, keys, max_degrees):
    """Unit quaternions within ``max_degrees`` of ``keys``: keys ⊗ [cos θ/2, sin θ/2 û]."""
    n = len(keys)
    axis = rng.normal(size=(n, 3))
    angle = np.radians(max_degrees) * rng.random(n)
    turn = Quaternion.from_axis_angle(axis, angle)
    return (Quaternion.from_array(keys) * turn).as_array()


def make_inputs(n, seed):
    rng = np.random.default_rng(seed)
    q1 = random_unit_quaternions(rng, n)
    q2 = random_unit_quaternions(rng, n)
    q2 *= np.where(np.sum(q1 * q2, axis=1) < 0, -1.0, 1.0)[:, None]  # the short way: q₁·q₂ ≥ 0
    # squad's keys: q₃ within 120° of q₁, and control points within 25° of their keys.
    q3 = near(rng, q1, 120)
    s1, s3 = near(rng, q1, 25), near(rng, q3, 25)
    v = rng.normal(size=(n, 3))
    t = rng.random(n)
    return {"q1": q1, "q2": q2, "q3": q3, "s1": s1, "s3": s3, "v": v, "t": t}


def to_scipy(a):
    return Rotation.from_quat(a[:, [1, 2, 3, 0]])


def from_scipy(r):
    return r.as_quat()[:, [3, 0, 1, 2]]


# ---------------------------------------------------- what each library runs
def scipy_slerp(r1, r2, t):
    """Eq. 96, q₁ (q₁⁻¹ q₂)ᵗ, with scipy's composition and rotation vectors."""
    return r1 * Rotation.from_rotvec((r1.inv() * r2).as_rotvec() * np.asarray(t)[:, None])


def pyq_squad(a, b, c, d, t):
    """Eq. 103 from pyquaternion's slerp."""
    slerp_ = pyquaternion.Quaternion.slerp
    return slerp_(slerp_(a, b, t), slerp_(c, d, t), 2 * t * (1 - t))


def build_cases(data, m):
    """For each operation: the function each library runs, on its own containers."""
    core = {k: Quaternion.from_array(data[k]) for k in ("q1", "q2", "q3", "s1", "s3")}
    nq = {k: npq.as_quat_array(data[k]) for k in ("q1", "q2", "q3", "s1", "s3")}
    sp = {k: to_scipy(data[k]) for k in ("q1", "q2", "q3", "s1", "s3")}
    pq = {k: [pyquaternion.Quaternion(row) for row in data[k][:m]] for k in ("q1", "q2", "q3", "s1", "s3")}
    v, t = data["v"], data["t"]
    vm, tm = list(v[:m]), list(t[:m])
    P = pyquaternion.Quaternion

    cases = {
        "compose": {
            "quatbook": lambda: core["q1"] * core["q2"],
            "numpy-quaternion": lambda: nq["q1"] * nq["q2"],
            "scipy": lambda: sp["q1"] * sp["q2"],
            "pyquaternion": lambda: [a * b for a, b in zip(pq["q1"], pq["q2"])],
        },
        "rotate": {
            "quatbook": lambda: core["q1"].rotate(v),
            "numpy-quaternion": lambda: npq.as_vector_part(nq["q1"] * npq.from_vector_part(v) * nq["q1"].conj()),
            "scipy": lambda: sp["q1"].apply(v),
            "pyquaternion": lambda: [a.rotate(x) for a, x in zip(pq["q1"], vm)],
        },
        "inverse": {
            "quatbook": lambda: core["q1"].inverse(),
            "numpy-quaternion": lambda: np.reciprocal(nq["q1"]),
            "scipy": lambda: sp["q1"].inv(),
            "pyquaternion": lambda: [a.inverse for a in pq["q1"]],
        },
        "to_matrix": {
            "quatbook": lambda: core["q1"].to_matrix(),
            "numpy-quaternion": lambda: npq.as_rotation_matrix(nq["q1"]),
            "scipy": lambda: sp["q1"].as_matrix(),
            "pyquaternion": lambda: [a.rotation_matrix for a in pq["q1"]],
        },
        "slerp": {
            "quatbook": lambda: slerp(core["q1"], core["q2"], t),
            "numpy-quaternion": lambda: np.slerp_vectorized(nq["q1"], nq["q2"], t),
            "scipy": lambda: scipy_slerp(sp["q1"], sp["q2"], t),
            "pyquaternion": lambda: [P.slerp(a, b, x) for a, b, x in zip(pq["q1"], pq["q2"], tm)],
        },
        "squad": {
            "quatbook": lambda: squad(core["q1"], core["q3"], core["s1"], core["s3"], t),
            "numpy-quaternion": lambda: np.squad_vectorized(t, nq["q1"], nq["s1"], nq["s3"], nq["q3"]),
            "scipy": lambda: scipy_slerp(
                scipy_slerp(sp["q1"], sp["q3"], t), scipy_slerp(sp["s1"], sp["s3"], t), 2 * t * (1 - t)
            ),
            "pyquaternion": lambda: [
                pyq_squad(a, b, c, d, x) for a, b, c, d, x in zip(pq["q1"], pq["q3"], pq["s1"], pq["s3"], tm)
            ],
        },
    }
    return cases


# -------------------------------------------------------------- agreement
def as_plain(op, library, result):
    """Any library's result as a float array: (n, 4) quaternions, (n, 3) vectors or (n, 3, 3)."""
    if library == "quatbook":
        return result.as_array() if isinstance(result, Quaternion) else np.asarray(result)
    if library == "numpy-quaternion":
        return npq.as_float_array(result) if result.dtype == np.quaternion else np.asarray(result)
    if library == "scipy":
        if op == "rotate":
            return np.asarray(result)
        if op == "to_matrix":
            return np.asarray(result)
        return from_scipy(result)
    # pyquaternion: a list of objects or arrays
    if op in ("rotate", "to_matrix"):
        return np.array(result)
    return np.array([p.elements for p in result])


def max_difference(op, a, b):
    """The largest component difference, counting q and −q as the same for quaternion results."""
    if op in ("rotate", "to_matrix"):
        return float(np.max(np.abs(a - b)))
    same = np.max(np.abs(a - b), axis=-1)
    flipped = np.max(np.abs(a + b), axis=-1)
    return float(np.max(np.minimum(same, flipped)))


def check_agreement(cases, m):
    """Run every case once and compare each peer's result with quatbook's."""
    table = {}
    for op, runs in cases.items():
        core = as_plain(op, "quatbook", runs["quatbook"]())
        for peer in PEERS:
            result = as_plain(op, peer, runs[peer]())
            table[op, peer] = max_difference(op, core[: len(result)], result)
    return table


# ------------------------------------------------------------------ timing
def one_time(function):
    """One wall-clock time of function(), in seconds, with the garbage collector off."""
    gc.collect()
    gc.disable()
    try:
        start = time.perf_counter()
        function()
        return time.perf_counter() - start
    finally:
        gc.enable()


def best_time(function, repeat):
    """The best of ``repeat`` times of function(), in seconds."""
    return min(one_time(function) for _ in range(repeat))


def best_times(functions: dict, repeat):
    """{name: best of ``repeat`` times}, the functions taking turns, so that a change in the
    machine's load during the runs affects all of them alike."""
    times = {name: [] for name in functions}
    for _ in range(repeat):
        for name, function in functions.items():
            times[name].append(one_time(function))
    return {name: min(t) for name, t in times.items()}


# ============================================================ per call: single quaternions
# The same maths as quatbook's single-quaternion operations, on tuples of floats, with no
# checks: the "plain-Python tuple formula" of the goals.
def hamilton(a, b):
    """q_a q_b (eq. 31) on 4-tuples."""
    sa, xa, ya, za = a
    sb, xb, yb, zb = b
    return (
        sa * sb - xa * xb - ya * yb - za * zb,
        sa * xb + sb * xa + ya * zb - yb * za,
        sa * yb + sb * ya + za * xb - zb * xa,
        sa * zb + sb * za + xa * yb - xb * ya,
    )


def rotated(q, v):
    """The vector part of q [0, v] q⁻¹ (eq. 86–88) for any non-zero q, as a 3-tuple."""
    s, x, y, z = q
    vx, vy, vz = v
    n2 = s * s + x * x + y * y + z * z
    a = (s * s - (x * x + y * y + z * z)) / n2
    b = 2 * (x * vx + y * vy + z * vz) / n2
    c = 2 * s / n2
    return (
        a * vx + b * x + c * (y * vz - z * vy),
        a * vy + b * y + c * (z * vx - x * vz),
        a * vz + b * z + c * (x * vy - y * vx),
    )


def plain_slerp(a, b, t):
    """Eq. 98 on the normalised inputs, the short way, θ = acos(â·b̂) (nlerp when they nearly coincide)."""
    sa, xa, ya, za = a
    sb, xb, yb, zb = b
    na = math.sqrt(sa * sa + xa * xa + ya * ya + za * za)
    nb = math.sqrt(sb * sb + xb * xb + yb * yb + zb * zb)
    sa, xa, ya, za = sa / na, xa / na, ya / na, za / na
    sb, xb, yb, zb = sb / nb, xb / nb, yb / nb, zb / nb
    dot = sa * sb + xa * xb + ya * yb + za * zb
    if dot < 0:
        sb, xb, yb, zb, dot = -sb, -xb, -yb, -zb, -dot
    if dot > 0.9995:
        u, w = 1 - t, t
        s, x, y, z = u * sa + w * sb, u * xa + w * xb, u * ya + w * yb, u * za + w * zb
        n = math.sqrt(s * s + x * x + y * y + z * z)
        return (s / n, x / n, y / n, z / n)
    theta = math.acos(dot)
    sin_theta = math.sin(theta)
    u = math.sin((1 - t) * theta) / sin_theta
    w = math.sin(t * theta) / sin_theta
    return (u * sa + w * sb, u * xa + w * xb, u * ya + w * yb, u * za + w * zb)


def plain_from_axis_angle(axis, angle):
    """[cos θ/2, sin θ/2 v̂] (eq. 88), v̂ = v/|v| with math.sqrt."""
    ax, ay, az = axis
    half = angle / 2
    w = math.sin(half) / math.sqrt(ax * ax + ay * ay + az * az)
    return (math.cos(half), w * ax, w * ay, w * az)


def plain_matrix(q):
    """The 3×3 rotation matrix of any non-zero q, as a nested tuple (2 read as 2/|q|²)."""
    s, x, y, z = q
    two = 2 / (s * s + x * x + y * y + z * z)
    return (
        (1 - two * (y * y + z * z), two * (x * y - s * z), two * (x * z + s * y)),
        (two * (x * y + s * z), 1 - two * (x * x + z * z), two * (y * z - s * x)),
        (two * (x * z - s * y), two * (y * z + s * x), 1 - two * (x * x + y * y)),
    )


def plain_inverse(q):
    """q* / |q|² (eq. 62)."""
    s, x, y, z = q
    n2 = s * s + x * x + y * y + z * z
    return (s / n2, -x / n2, -y / n2, -z / n2)


def plain_normalized(q):
    """q / |q| (eq. 58)."""
    s, x, y, z = q
    n = math.sqrt(s * s + x * x + y * y + z * z)
    return (s / n, x / n, y / n, z / n)


#: The per-call rows: (name, statement for quatbook, for pyquaternion, for plain Python, result kind).
#: The names in the statements are those of :func:`per_call_namespace`; each is timed as written.
PER_CALL = (
    ("q * p", "q * p", "pq * pp", "hamilton(a, b)", "quaternion"),
    ("q.rotate(v), v a list", "q.rotate(v)", "pq.rotate(v)", "rotated(a, v)", "vector"),
    ("q.rotate(v), v an ndarray", "q.rotate(va)", "pq.rotate(va)", "rotated(a, va.tolist())", "vector"),
    ("slerp(q, p, t)", "slerp(q, p, t)", "P.slerp(pq, pp, t)", "plain_slerp(a, b, t)", "quaternion"),
    ("from_axis_angle(axis, θ)", "Quaternion.from_axis_angle(axis, angle)", "P(axis=axis, angle=angle)",
     "plain_from_axis_angle(axis, angle)", "quaternion"),
    ("q.to_matrix()", "q.to_matrix()", "pq.rotation_matrix", "plain_matrix(a)", "matrix"),
    ("q.inverse()", "q.inverse()", "pq.inverse", "plain_inverse(a)", "quaternion"),
    ("q.normalized()", "q.normalized()", "pq.normalised", "plain_normalized(a)", "quaternion"),
    ("q.normalized(), |q| = 2", "q2.normalized()", "pq2.normalised", "plain_normalized(a2)", "quaternion"),
)
PER_CALL_COLUMNS = ("quatbook", "pyquaternion", "plain Python")

#: Goals of issue 10, item 7, for single quaternions: (rows, column, limit).
PER_CALL_GOALS = (
    ([row[0] for row in PER_CALL], "pyquaternion", 0.5),
    (["q * p", "q.rotate(v), v a list", "q.rotate(v), v an ndarray", "slerp(q, p, t)", "from_axis_angle(axis, θ)"],
     "plain Python", 5.0),
)


def per_call_namespace(a, b, v, t, axis, angle):
    """The names the per-call statements use, for quaternions a, b (4-tuples), a vector, t, an axis and an angle."""
    a2 = tuple(2.0 * c for c in a)
    return {
        "Quaternion": Quaternion, "slerp": slerp, "P": pyquaternion.Quaternion,
        "q": Quaternion(*a), "p": Quaternion(*b), "q2": Quaternion(*a2),
        "pq": pyquaternion.Quaternion(*a), "pp": pyquaternion.Quaternion(*b), "pq2": pyquaternion.Quaternion(*a2),
        "a": tuple(a), "b": tuple(b), "a2": a2,
        "v": list(v), "va": np.array(v, dtype=float), "t": float(t), "axis": list(axis), "angle": float(angle),
        "hamilton": hamilton, "rotated": rotated, "plain_slerp": plain_slerp,
        "plain_from_axis_angle": plain_from_axis_angle, "plain_matrix": plain_matrix,
        "plain_inverse": plain_inverse, "plain_normalized": plain_normalized,
    }


def _per_call_plain(result):
    """A per-call result as a float array: (4,) quaternion, (3,) vector or (3, 3) matrix."""
    if isinstance(result, Quaternion):
        return np.array(result.components, dtype=float)
    if isinstance(result, pyquaternion.Quaternion):
        return np.array(result.elements, dtype=float)
    return np.array(result, dtype=float)


def _per_call_difference(kind, x, y):
    if kind == "quaternion":
        return float(min(np.max(np.abs(x - y)), np.max(np.abs(x + y))))
    return float(np.max(np.abs(x - y)))


def check_per_call_agreement(rng, cases=200):
    """Run every per-call statement on ``cases`` random inputs; the largest difference from quatbook per row and column."""
    worst = {(row[0], column): 0.0 for row in PER_CALL for column in PER_CALL_COLUMNS[1:]}
    for _ in range(cases):
        a, b = random_unit_quaternions(rng, 2)
        if a @ b < 0:
            b = -b  # pyquaternion's slerp flips q0 in place otherwise
        ns = per_call_namespace(a.tolist(), b.tolist(), rng.normal(size=3).tolist(), float(rng.random()),
                                rng.normal(size=3).tolist(), float(rng.uniform(-np.pi, np.pi)))
        for name, *statements, kind in PER_CALL:
            core = _per_call_plain(eval(statements[0], ns))
            for column, statement in zip(PER_CALL_COLUMNS[1:], statements[1:]):
                other = _per_call_plain(eval(statement, ns))
                worst[name, column] = max(worst[name, column], _per_call_difference(kind, core, other))
    return worst


def per_call_inputs():
    """The timed inputs: unit q, p with q·p = cos 0.6 (0 < q·p < 0.9995), a vector, t, a non-unit axis and an angle."""
    q = plain_from_axis_angle((0.3, -1.2, 2.0), 1.1)
    turn = plain_from_axis_angle((1.0, 0.4, -0.7), 1.2)  # p = q · turn: 0.6 rad from q on the 4-sphere
    p = hamilton(q, turn)
    return q, p, [0.5, -1.5, 2.5], 0.3, [0.3, -1.2, 2.0], 1.1


def time_per_call(statements: dict, namespace, repeat, min_time):
    """{column: best time of one call, s}: ``timeit`` with enough loops for ``min_time`` s per measurement,
    best of ``repeat`` measurements, the columns taking turns (gc off during each, as timeit does)."""
    timers, loops = {}, {}
    for column, statement in statements.items():
        timer = timeit.Timer(statement, globals=namespace)
        number = 1
        while True:  # calibrate: loops for at least min_time
            elapsed = timer.timeit(number)
            if elapsed >= min_time / 4:
                break
            number *= 10 if elapsed < min_time / 40 else 2
        timers[column], loops[column] = timer, max(1, math.ceil(number * min_time / max(elapsed, 1e-9)))
    best = {column: math.inf for column in statements}
    for _ in range(repeat):
        for column, timer in timers.items():
            best[column] = min(best[column], timer.timeit(loops[column]) / loops[column])
    return best


def per_call_table(args):
    """Print the per-call table and its goals; return (goals met, goals)."""
    q, p, v, t, axis, angle = per_call_inputs()
    ns = per_call_namespace(q, p, v, t, axis, angle)
    fast = ns["q"]._kind is quatbook.kinds.FLOAT if hasattr(ns["q"], "_kind") else "unknown"
    print(f"\n## Per call: one float64 quaternion (quatbook's fast path, kind FLOAT: {fast})")
    print(f"load average at the start: {load_average()}")

    agreement = check_per_call_agreement(np.random.default_rng(args.seed))
    # pyquaternion's slerp is a normalised lerp when q·p > 0.9995; the plain slerp's acos loses digits there too.
    tolerance = {key: 1e-9 for key in agreement}
    tolerance["slerp(q, p, t)", "pyquaternion"] = tolerance["slerp(q, p, t)", "plain Python"] = 1e-6
    print("\n### Agreement with quatbook on 200 random inputs (largest component difference, q ≡ −q)")
    print(f"{'operation':<28}" + "".join(f"{c:>16}" for c in PER_CALL_COLUMNS[1:]))
    honest = True
    for name, *_ in PER_CALL:
        cells = []
        for column in PER_CALL_COLUMNS[1:]:
            d = agreement[name, column]
            ok = d <= tolerance[name, column]
            honest &= ok
            cells.append(f"{d:>14.1e} {'✓' if ok else '✗'}")
        print(f"{name:<28}" + "".join(cells))
    print("All agree (tolerance 1e-9; 1e-6 for the slerps, which switch to nlerp near q = p)." if honest else
          "\nSome results disagree beyond the tolerance: the timings below compare different things.")

    print(f"\n### Time of one call (µs), best of {args.per_call_repeat} (≥ {args.per_call_time:g} s each); "
          "ratio = quatbook ÷ column")
    print(f"{'operation':<28}" + "".join(f"{c:>14}" for c in PER_CALL_COLUMNS) + f"{'÷ pyquaternion':>17}{'÷ plain Python':>17}")
    times = {}
    for name, *statements, _ in PER_CALL:
        best = time_per_call(dict(zip(PER_CALL_COLUMNS, statements)), ns, args.per_call_repeat, args.per_call_time)
        for column in PER_CALL_COLUMNS:
            times[name, column] = best[column]
        cells = "".join(f"{best[c] * 1e6:>14.3f}" for c in PER_CALL_COLUMNS)
        ratios = "".join(f"{best['quatbook'] / best[c]:>17.3f}" for c in PER_CALL_COLUMNS[1:])
        print(f"{name:<28}{cells}{ratios}")
    print(f"load average at the end: {load_average()}")

    print("\n### What each column runs (timeit statements)")
    for name, *statements, _ in PER_CALL:
        print(f"{name:<28}" + " | ".join(statements))

    print("\n### Goals (single quaternions)")
    goals = []
    for rows, column, limit in PER_CALL_GOALS:
        for name in rows:
            ratio = times[name, "quatbook"] / times[name, column]
            goals.append((f"{name} ≤ {limit:g}× {column}", ratio, limit))
    for text, ratio, limit in goals:
        print(f"{'met ' if ratio <= limit else 'MISS'}  {text:<50} ratio {ratio:6.3f} (goal ≤ {limit:g})")
    met = sum(r <= l for _, r, l in goals)
    print(f"\n{met} of {len(goals)} per-call goals met.")
    return met, len(goals)


# ============================================================ batches
def batch_table(args):
    """Print the batch tables (agreement, times, goals, context); return (goals met, goals)."""
    n, m = args.n, min(args.slice, args.n)
    print(f"\n## Batches: N = {n:,} (pyquaternion on {m:,}, scaled ×{n / m:g}); best of {args.repeat}")
    print(f"load average at the start: {load_average()}")
    data = make_inputs(n, args.seed)
    cases = build_cases(data, m)

    print("\n## Agreement with quatbook (largest component difference, q ≡ −q)")
    agreement = check_agreement(cases, m)
    # pyquaternion's slerp switches to a normalised lerp when q₁·q₂ > 0.9995 (angles under
    # about 3.6°), which is off by up to ~1e-6 there: its slerp and squad get that tolerance.
    tolerance = {(op, peer): 1e-9 for op in OPERATIONS for peer in PEERS}
    tolerance["slerp", "pyquaternion"] = tolerance["squad", "pyquaternion"] = 1e-6
    print(f"{'operation':<10} " + " ".join(f"{p:>17}" for p in PEERS))
    honest = True
    for op in OPERATIONS:
        cells = []
        for peer in PEERS:
            d = agreement[op, peer]
            ok = d <= tolerance[op, peer]
            honest &= ok
            cells.append(f"{d:>15.1e} {'✓' if ok else '✗'}")
        print(f"{op:<10} " + " ".join(cells))
    if not honest:
        print("\nSome results disagree beyond the tolerance: the timings below compare different things.")
    else:
        print("All agree (tolerance 1e-9; 1e-6 for pyquaternion's slerp and squad).")

    print(f"\n## Time per batch of N = {n:,} (ms), best of {args.repeat}; ratio = quatbook ÷ peer")
    libraries = ("quatbook",) + PEERS
    print(f"{'operation':<10} " + " ".join(f"{lib:>16}" for lib in libraries) + "   " + " ".join(
        f"{'÷ ' + p:>18}" for p in PEERS
    ))
    times = {}
    for op in OPERATIONS:
        best = best_times({lib: cases[op][lib] for lib in libraries}, args.repeat)
        for lib in libraries:
            times[op, lib] = best[lib] * (n / m if lib == "pyquaternion" else 1.0)
        row = " ".join(f"{times[op, lib] * 1e3:>16.1f}" for lib in libraries)
        ratios = " ".join(f"{times[op, 'quatbook'] / times[op, p]:>18.3f}" for p in PEERS)
        print(f"{op:<10} {row}   {ratios}")
    print(f"load average at the end: {load_average()}")

    print("\n## Goals (batches)")
    goals = []
    for op in OPERATIONS:  # every operation, to_matrix and inverse included
        goals.append((f"{op} ≤ 1× scipy's Rotation", times[op, "quatbook"] / times[op, "scipy"], 1.0))
    for op, limit in BATCH_GOALS_NUMPY_QUATERNION:
        goals.append((f"{op} ≤ {limit:g}× numpy-quaternion", times[op, "quatbook"] / times[op, "numpy-quaternion"], limit))
    for text, ratio, limit in goals:
        print(f"{'met ' if ratio <= limit else 'MISS'}  {text:<48} ratio {ratio:6.3f} (goal ≤ {limit:g})")
    met = sum(r <= l for _, r, l in goals)
    print(f"\n{met} of {len(goals)} batch goals met.")

    # Context, not goals: what the containers cost, and the inverse of a unit quaternion.
    q1 = data["q1"]
    core_q1 = Quaternion.from_array(q1)
    extras = {
        "quatbook Quaternion.from_array(a)  (4 contiguous components)": lambda: Quaternion.from_array(q1),
        "quatbook q.as_array()": lambda: core_q1.as_array(),
        "numpy-quaternion as_quat_array(a)  (a view)": lambda: npq.as_quat_array(q1),
        "scipy Rotation.from_quat(a[:, [1, 2, 3, 0]])  (copies, normalises)": lambda: to_scipy(q1),
        "quatbook q.conjugate()  (= q⁻¹ for a unit q, eq. 66)": lambda: core_q1.conjugate(),
        "scipy r.inv()  (a conjugate: a Rotation is always unit)": cases["inverse"]["scipy"],
    }
    print(f"\n## For context (ms, best of {args.repeat}): building the containers, and q* against scipy's inverse")
    for text, function in extras.items():
        print(f"{best_time(function, args.repeat) * 1e3:9.1f}  {text}")
    return met, len(goals)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    only = parser.add_mutually_exclusive_group()
    only.add_argument("--per-call-only", action="store_true", help="only the per-call table of single quaternions (~15 s)")
    only.add_argument("--batch-only", action="store_true", help="only the batch tables")
    parser.add_argument("--n", type=int, default=10**6, help="batch size N (default 10⁶)")
    parser.add_argument("--repeat", type=int, default=5, help="runs per batch figure, the best is kept (default 5)")
    parser.add_argument("--slice", type=int, default=10**4, help="inputs pyquaternion runs on, then scaled to N")
    parser.add_argument("--per-call-repeat", type=int, default=7,
                        help="measurements per per-call figure, the best is kept (default 7)")
    parser.add_argument("--per-call-time", type=float, default=0.05,
                        help="seconds of calls in each per-call measurement (default 0.05)")
    parser.add_argument("--seed", type=int, default=20261212)
    args = parser.parse_args(argv)

    print(
        header(
            "quatbook against numpy-quaternion, scipy Rotation and pyquaternion",
            {
                "quatbook": quatbook.__version__,
                "numpy-quat.": npq.__version__,
                "scipy": __import__("scipy").__version__,
                "pyquaternion": getattr(pyquaternion, "__version__", "0.9.9"),
            },
        )
    )
    summary = []
    if not args.batch_only:
        summary.append(("per-call", *per_call_table(args)))
    if not args.per_call_only:
        summary.append(("batch", *batch_table(args)))
    print("\n## Summary: " + "; ".join(f"{met} of {total} {name} goals met" for name, met, total in summary) + ".")


if __name__ == "__main__":
    main()
