"""Time quatbook's batch operations against numpy-quaternion, scipy's Rotation and pyquaternion.

Set-up (once):   pip install -r requirements.txt -r benchmarks/requirements.txt
Run:             python3 benchmarks/core_vs_peers.py            (N = 10⁶, best of 5)
                 python3 benchmarks/core_vs_peers.py --n 100000 --repeat 3    (a quick look)

All four libraries get the same random inputs in one process: N unit quaternions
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
"""

from __future__ import annotations

import argparse
import gc
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _machine import header  # noqa: E402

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


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=10**6, help="batch size N (default 10⁶)")
    parser.add_argument("--repeat", type=int, default=5, help="runs per figure, the best is kept (default 5)")
    parser.add_argument("--slice", type=int, default=10**4, help="inputs pyquaternion runs on, then scaled to N")
    parser.add_argument("--seed", type=int, default=20261212)
    args = parser.parse_args(argv)
    n, m = args.n, min(args.slice, args.n)

    print(
        header(
            "quatbook against numpy-quaternion, scipy Rotation and pyquaternion",
            {
                "quatbook": quatbook.__version__,
                "numpy-quat.": npq.__version__,
                "scipy": __import__("scipy").__version__,
                "pyquaternion": getattr(pyquaternion, "__version__", "0.9.9"),
                "batch": f"N = {n:,} (pyquaternion on {m:,}, scaled ×{n / m:g}); best of {args.repeat}",
            },
        )
    )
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

    print("\n## Goals")
    goals = []
    for op in OPERATIONS:
        goals.append((f"{op} at least as fast as scipy's Rotation", times[op, "quatbook"] / times[op, "scipy"], 1.0))
    for op in ("compose", "rotate", "inverse"):
        goals.append((f"{op} within 4× of numpy-quaternion", times[op, "quatbook"] / times[op, "numpy-quaternion"], 4.0))
    for op in ("slerp", "squad"):
        goals.append((f"{op} no slower than numpy-quaternion", times[op, "quatbook"] / times[op, "numpy-quaternion"], 1.0))
    for text, ratio, limit in goals:
        print(f"{'met ' if ratio <= limit else 'MISS'}  {text:<48} ratio {ratio:6.3f} (goal ≤ {limit:g})")
    print(f"\n{sum(r <= l for _, r, l in goals)} of {len(goals)} goals met.")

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


if __name__ == "__main__":
    main()
