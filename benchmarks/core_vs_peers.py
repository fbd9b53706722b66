"""Time quatbook against numpy-quaternion, scipy's Rotation and pyquaternion: one call on a single quaternion, and batches.

Set-up (once):   pip install -r requirements.txt -r benchmarks/requirements.txt
Run:             python3 benchmarks/core_vs_peers.py                   (both tables: per call, then N = 10⁶, best of 5)
                 python3 benchmarks/core_vs_peers.py --per-call-only   (the per-call table alone, ~30 s)
                 python3 benchmarks/core_vs_peers.py --batch-only --n 100000 --repeat 3    (a quick look at batches)

The goals are those of issue 23, item 8 (ratios in one process); they replace issue 10's.

**Per call (single quaternions).** One float64 quaternion (quatbook holds it as four
Python floats, its fast path), timed with ``timeit`` for one call in µs, best of
``--per-call-repeat`` measurements of at least ``--per-call-time`` seconds each, the three
columns taking turns. The statements timed are the calls themselves (no wrapper):

* quatbook:      ``q * p``, ``q.rotate(v)`` with v a list of 3 floats and with v an ndarray of
                 shape (3,), ``slerp(q, p, t)``, ``Quaternion.from_axis_angle(axis, angle)`` (axis a
                 list), ``q.to_matrix()``, ``q.inverse()``, ``q.normalized()``, ``to_euler(q)``,
                 ``from_euler(yaw, pitch, roll)``, ``q.exp()``, ``q.log()``, ``q ** t`` and
                 ``rotation_angle(q, p)`` (the functions are quatbook's top-level ones);
* pyquaternion:  ``q * p``, ``q.rotate(v)``, ``Quaternion.slerp(q, p, t)``,
                 ``Quaternion(axis=axis, angle=angle)``, ``q.rotation_matrix``, ``q.inverse``,
                 ``q.normalised``, ``Quaternion.exp(q)``, ``Quaternion.log(q)``, ``q ** t`` and
                 ``2 * Quaternion.distance(q, p)``; nothing (—) for to_euler and from_euler, see below;
* plain Python:  the same maths on 4-tuples of floats, written below in this file
                 (:func:`hamilton`, :func:`rotated`, :func:`plain_slerp`, ...), with no checks:
                 what a user could write in a few lines. They take any non-zero quaternion as
                 quatbook does (rotate and to_matrix divide by |q|², slerp normalises its inputs
                 and uses acos, from_axis_angle normalises the axis with math.sqrt). For the
                 ndarray vector the formula runs on ``v.tolist()`` and returns a tuple. The six
                 rows of issue 23:

                 - :func:`plain_euler_zyx`: the Bernardes–Viollet ZYX angles, the method of
                   ``quatbook.formulas.euler_angles`` written out for ZYX (three ``math.atan2``, two
                   ``math.hypot``, the same gimbal-lock test within 16 eps, the outer angles wrapped
                   into (−π, π]); not the classic atan2/asin formula, which loses digits near the lock.
                   No normalisation: every atan2 is unchanged when q is scaled;
                 - :func:`plain_from_euler`: q_z(ψ) q_y(β) q_x(φ), the product of the three
                   half-angle quaternions multiplied out (the zero components dropped);
                 - :func:`plain_exp`: e^s [cos|v|, sin|v| v̂] (eq. 92);
                 - :func:`plain_log`: [ln|q|, α v̂] (eq. 93) in its accurate form, as quatbook's:
                   α = atan2(|v|, s), and ln|q| = ½ log1p(|q|² − 1) with |q|² − 1 = (s − 1)(s + 1) + |v|²
                   near |q| = 1 (½ log |q|² elsewhere);
                 - :func:`plain_power`: exp(t log q) in polar form, |q|ᵗ [cos tα, sin tα v̂] (eq. 91),
                   α and ln|q| as in plain_log;
                 - :func:`plain_rotation_angle`: 2 atan2(|v|, |s|) of q* p, the accurate form (the other
                   one, 2 acos(|q·p|), loses half the digits near 0 and is not timed); no normalisation
                   (atan2 needs none).

q and p are unit quaternions 0.6 rad apart on the 4-sphere (so that pyquaternion's slerp
takes its slerp branch, not its lerp one, and nobody flips a sign). pyquaternion's
``normalised`` returns a copy without dividing when |q| is 1 to 1e-14, so a second row
times it (and the others) on 2q. What pyquaternion has, and does not:

* ``yaw_pitch_roll``, despite its docstring (z-y′-x″), returns the angles of the *extrinsic*
  zyx sequence (q = q_x(φ) q_y(β) q_z(ψ)), quatbook's ``to_euler(q, "zyx")``, not ZYX: it is not
  the same thing, and its cell is empty (the agreement section prints its distance from both).
  pyquaternion has no from_euler.
* ``Quaternion.distance(q, p)`` is |log(q⁻¹ p)|, half the rotation angle when q·p ≥ 0 and π
  minus that when q·p < 0, so ``2 * Quaternion.distance(q, p)`` is ``rotation_angle(q, p)`` on
  inputs with q·p ≥ 0, which these are (every random pair of the agreement check too).
  ``absolute_distance`` is a chord, not an angle.

All three columns are first checked to agree on 200 random inputs (rotations up to q ↔ −q;
exp, log and q ** t component by component; angles as angles, modulo 2π). Goals (issue 23,
item 8): ``q * p``, both rotates, ``slerp`` and ``from_axis_angle`` at most 3× plain Python;
``to_euler``, ``from_euler``, ``exp``, ``log``, ``q ** t`` and ``rotation_angle`` at most 5× plain
Python. pyquaternion is reported, with no goal; to_matrix, inverse and normalized have none.

**Batches.** All four libraries get the same random inputs in one process: N unit quaternions
q₁, q₂, squad's keys q₁, q₃ and control points s₁, s₃, N vectors and N parameters t ∈ [0, 1];
and for issue 23's operations N non-unit quaternions (normal components: |q| from 0.03 to 6),
N axes that are not unit (|axis| from 0.03 to 5) and N angles in [−π, π], N pure quaternions
[0, v] (v normal), q₁ turned to s ≥ 0, the N matrices R(q₁) (quatbook's to_matrix, made
C-contiguous), and N rotations within 60° of one rotation. Each library holds them in its own
container, built before the clock starts:

* quatbook: ``Quaternion.from_array(a)`` of the ``(N, 4)`` array (scalar first);
* numpy-quaternion: ``quaternion.as_quat_array(a)`` (a view of the same array);
* scipy: ``Rotation.from_quat(a[:, [1, 2, 3, 0]])`` (scipy is scalar last);
* pyquaternion: one ``pyquaternion.Quaternion`` object per quaternion. Python
  objects are slow to build and to use, so it runs on the first ``--slice``
  inputs and its time is scaled up by N / slice.

Operations, and what each peer runs for them (— where a peer has nothing of the kind):

* compose    q₁ q₂ (eq. 31): ``q1 * q2`` in every library (scipy: ``r1 * r2``).
* rotate     q v q⁻¹ (eq. 88): ``q.rotate(v)``; numpy-quaternion has no element-wise
             rotate (``rotate_vectors`` rotates every vector by every quaternion), so it
             runs the sandwich ``as_vector_part(q * from_vector_part(v) * q.conj())``,
             its fastest way; scipy ``r.apply(v)``; pyquaternion ``q.rotate(v)``.
* inverse    q⁻¹ (eq. 62): ``q.inverse()``, ``np.reciprocal(q)``, ``r.inv()``, ``q.inverse``.
* normalized q / |q| (eq. 58) of the non-unit quaternions: ``q.normalized()``;
             numpy-quaternion ``q / np.abs(q)`` (faster here than its ``np.normalized`` ufunc,
             timed for context); scipy ``Rotation.from_quat(a)``, which normalises, on the
             scalar-last copy of the array made before the clock; pyquaternion ``q.normalised``.
* to_matrix  the 3×3 matrices: ``q.to_matrix()``, ``as_rotation_matrix``, ``r.as_matrix()``,
             ``q.rotation_matrix``.
* from_matrix  the unit quaternion of R(q₁): ``quatbook.from_matrix(R)`` (checks that each R is
             a rotation to 1.5e-8 and replaces one that has drifted by more than 8 eps by its polar
             factor, then Shepperd's method); numpy-quaternion
             ``from_rotation_matrix(R, nonorthogonal=False)``, Markley's method, the same reading
             of the entries (its default, Bar-Itzhack's eigenvector, runs a Python loop of one
             scipy ``eigh`` per matrix: minutes for N = 10⁶); scipy ``Rotation.from_matrix(R)``
             (it orthogonalises, then Markley's method; ``assume_valid=True``, which skips that,
             is timed for context); pyquaternion ``Quaternion(matrix=R)``.
* from_axis_angle  [cos θ/2, sin θ/2 û] (eq. 88) from axes that are *not* unit and angles:
             ``Quaternion.from_axis_angle(axes, angles)``, which normalises the axes; the peers
             take a rotation vector θ û, so the normalisation is *included* in their timed
             statements: numpy-quaternion ``from_rotation_vector(axes / |axes| * angles)``, scipy
             ``Rotation.from_rotvec(axes / |axes| * angles)`` (|axes| by ``np.linalg.norm``);
             pyquaternion ``Quaternion(axis=axis, angle=angle)`` normalises its axis itself.
* rotation_angle  the angle of the turn from q₁ to q₂, in [0, π]: ``rotation_angle(q1, q2)``;
             numpy-quaternion ``rotation_intrinsic_distance(q1, q2)``, which is that angle itself,
             not twice it (its ``rotor_intrinsic_distance`` is 2 |log(q₁/q₂)|, which tells q₂
             from −q₂); scipy ``(r1.inv() * r2).magnitude()``; pyquaternion
             ``2 * Quaternion.distance(q1, q2)`` (q₁·q₂ ≥ 0 here, see the per-call notes).
* exp        exp([0, v]) (eq. 92) of the pure quaternions: ``q.exp()``, ``np.exp(q)``,
             ``Quaternion.exp(q)``; scipy has no quaternion exponential, but for a pure
             quaternion exp([0, v]) is the rotation of rotation vector 2v, so its closest
             equivalent, timed, is ``Rotation.from_rotvec(2 * v)`` (it keeps the sign: it gives
             exp([0, v]) itself, checked component by component).
* log        log q (eq. 93) of the unit quaternions with s ≥ 0: ``q.log()``, ``np.log(q)``,
             ``Quaternion.log(q)``; scipy has no logarithm, but for a unit q with s ≥ 0,
             log q = [0, rotvec/2], so its closest equivalent, timed, is ``r.as_rotvec()``
             (checked as [0, rotvec/2]; s ≥ 0 because as_rotvec picks that sign of q).
* slerp      N independent pairs, each at its own t (eq. 98): ``slerp(q1, q2, t)``;
             numpy-quaternion ``np.slerp_vectorized``; pyquaternion ``Quaternion.slerp``.
             scipy's ``Slerp`` interpolates one sequence of keys at many times, not N
             separate pairs, so for scipy slerp is eq. 96 written with its own
             composition: ``r1 * Rotation.from_rotvec(t * (r1.inv() * r2).as_rotvec())``.
* squad      eq. 103, slerp(slerp(q₁, q₃, t), slerp(s₁, s₃, t), 2t(1 − t)):
             quatbook ``squad``; numpy-quaternion ``np.squad_vectorized(t, q1, s1, s3, q3)``
             (the same formula in C); scipy and pyquaternion have no squad, so it is
             built from their slerp above, three slerps per eq. 103.
* mean_rotation  Markley's average of the N rotations near one: ``mean_rotation(q)``; scipy
             ``r.mean()`` (the same method: the top eigenvector of Σ qᵢ qᵢᵀ); numpy-quaternion and
             pyquaternion have none.

The inputs are chosen so that every library means the same thing: q₁·q₂ ≥ 0 (so the
short way round that quatbook and pyquaternion pick is the path numpy-quaternion
and scipy take too); squad's keys are within 120° of each other and each control
point is within 25° of its key, as squad's control points are, so that none of its
three slerps has a negative dot product (there quatbook's squad keeps the long way,
by design, and the peers' slerps do not); the rotations averaged lie within 60° of one, so that
their mean is well defined (for uniformly random rotations Σ qᵢ qᵢᵀ is nearly I/4 and its top
eigenvector is noise). The script checks that all libraries agree with quatbook (rotations up
to q ↔ −q; normalized, exp and log component by component; angles and matrices directly) on
those inputs before it reports any time.

Each figure is the best of ``--repeat`` runs, the four libraries taking turns run by
run; the ratio is quatbook's time divided by the peer's (below 1: quatbook is faster).
Goals (issue 23, item 8), where "the faster peer" is the smaller of numpy-quaternion's and
scipy's times among those that exist for the operation (pyquaternion, a Python loop, is
reported but in no goal): ``q * p`` ≤ 2× numpy-quaternion; rotate, inverse, from_matrix,
from_axis_angle, rotation_angle, exp and log ≤ 1.5× the faster peer; mean_rotation ≤ 1.5×
scipy; slerp, to_matrix and normalized ≤ 1× the faster peer. squad is reported, with no goal.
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
from quatbook import Quaternion, from_euler, mean_rotation, rotation_angle, slerp, squad, to_euler

OPERATIONS = (
    "compose", "rotate", "inverse", "normalized", "to_matrix", "from_matrix", "from_axis_angle",
    "rotation_angle", "exp", "log", "slerp", "squad", "mean_rotation",
)
PEERS = ("numpy-quaternion", "scipy", "pyquaternion")
#: Batch goals of issue 23, item 8: (operation, the peers whose faster time is the reference, limit).
BATCH_GOALS = (
    ("compose", ("numpy-quaternion",), 2.0),
    *((op, ("numpy-quaternion", "scipy"), 1.5)
      for op in ("rotate", "inverse", "from_matrix", "from_axis_angle", "rotation_angle", "exp", "log")),
    ("mean_rotation", ("scipy",), 1.5),
    *((op, ("numpy-quaternion", "scipy"), 1.0) for op in ("slerp", "to_matrix", "normalized")),
)
#: How batch results are compared: rotations up to q ↔ −q unless named here.
BATCH_COMPARISON = {"rotate": "direct", "to_matrix": "direct", "rotation_angle": "direct",
                    "normalized": "direct", "exp": "direct", "log": "direct"}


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
    # Issue 23's operations, drawn after the others (which stay what they were for a seed).
    qn = rng.normal(size=(n, 4))  # normalized: not unit
    axes = rng.normal(size=(n, 3))  # from_axis_angle: axes not unit
    angles = rng.uniform(-np.pi, np.pi, n)
    pure = np.zeros((n, 4))  # exp: pure quaternions [0, v]
    pure[:, 1:] = rng.normal(size=(n, 3))
    qpos = q1 * np.where(q1[:, :1] < 0, -1.0, 1.0)  # log: q₁ with s ≥ 0
    matrices = np.ascontiguousarray(Quaternion.from_array(q1).to_matrix())  # from_matrix: R(q₁)
    cluster = near(rng, np.repeat(random_unit_quaternions(rng, 1), n, axis=0), 60)  # mean_rotation
    return {"q1": q1, "q2": q2, "q3": q3, "s1": s1, "s3": s3, "v": v, "t": t, "qn": qn, "axes": axes,
            "angles": angles, "pure": pure, "qpos": qpos, "matrices": matrices, "cluster": cluster}


def to_scipy(a):
    return Rotation.from_quat(a[:, [1, 2, 3, 0]])


def from_scipy(r):
    return r.as_quat()[..., [3, 0, 1, 2]]


def unit_rows(a):
    """Each row of a divided by its length (the normalisation the peers' from_axis_angle runs)."""
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


# ---------------------------------------------------- what each library runs
def scipy_slerp(r1, r2, t):
    """Eq. 96, q₁ (q₁⁻¹ q₂)ᵗ, with scipy's composition and rotation vectors."""
    return r1 * Rotation.from_rotvec((r1.inv() * r2).as_rotvec() * np.asarray(t)[:, None])


def pyq_squad(a, b, c, d, t):
    """Eq. 103 from pyquaternion's slerp."""
    slerp_ = pyquaternion.Quaternion.slerp
    return slerp_(slerp_(a, b, t), slerp_(c, d, t), 2 * t * (1 - t))


def build_cases(data, m):
    """For each operation: the function each library runs, on its own containers (None: it has none)."""
    keys = ("q1", "q2", "q3", "s1", "s3", "qn", "pure", "qpos", "cluster")
    core = {k: Quaternion.from_array(data[k]) for k in keys}
    nq = {k: npq.as_quat_array(data[k]) for k in keys}
    sp = {k: to_scipy(data[k]) for k in ("q1", "q2", "q3", "s1", "s3", "qpos", "cluster")}
    pq = {k: [pyquaternion.Quaternion(row) for row in data[k][:m]] for k in keys if k != "cluster"}
    v, t = data["v"], data["t"]
    vm, tm = list(v[:m]), list(t[:m])
    qn_xyzw = np.ascontiguousarray(data["qn"][:, [1, 2, 3, 0]])  # scipy's input for normalized
    matrices, axes, angles = data["matrices"], data["axes"], data["angles"]
    pure_v = np.ascontiguousarray(data["pure"][:, 1:])  # scipy's exp: the vector parts
    axes_m, angles_m, matrices_m = list(axes[:m]), angles[:m].tolist(), list(matrices[:m])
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
        "normalized": {
            "quatbook": lambda: core["qn"].normalized(),
            "numpy-quaternion": lambda: nq["qn"] / np.abs(nq["qn"]),
            "scipy": lambda: Rotation.from_quat(qn_xyzw),
            "pyquaternion": lambda: [a.normalised for a in pq["qn"]],
        },
        "to_matrix": {
            "quatbook": lambda: core["q1"].to_matrix(),
            "numpy-quaternion": lambda: npq.as_rotation_matrix(nq["q1"]),
            "scipy": lambda: sp["q1"].as_matrix(),
            "pyquaternion": lambda: [a.rotation_matrix for a in pq["q1"]],
        },
        "from_matrix": {
            "quatbook": lambda: quatbook.from_matrix(matrices),
            "numpy-quaternion": lambda: npq.from_rotation_matrix(matrices, nonorthogonal=False),
            "scipy": lambda: Rotation.from_matrix(matrices),
            "pyquaternion": lambda: [P(matrix=r) for r in matrices_m],
        },
        "from_axis_angle": {
            "quatbook": lambda: Quaternion.from_axis_angle(axes, angles),
            "numpy-quaternion": lambda: npq.from_rotation_vector(unit_rows(axes) * angles[:, None]),
            "scipy": lambda: Rotation.from_rotvec(unit_rows(axes) * angles[:, None]),
            "pyquaternion": lambda: [P(axis=a, angle=b) for a, b in zip(axes_m, angles_m)],
        },
        "rotation_angle": {
            "quatbook": lambda: rotation_angle(core["q1"], core["q2"]),
            "numpy-quaternion": lambda: npq.rotation_intrinsic_distance(nq["q1"], nq["q2"]),
            "scipy": lambda: (sp["q1"].inv() * sp["q2"]).magnitude(),
            "pyquaternion": lambda: [2 * P.distance(a, b) for a, b in zip(pq["q1"], pq["q2"])],
        },
        "exp": {
            "quatbook": lambda: core["pure"].exp(),
            "numpy-quaternion": lambda: np.exp(nq["pure"]),
            "scipy": lambda: Rotation.from_rotvec(2 * pure_v),
            "pyquaternion": lambda: [P.exp(a) for a in pq["pure"]],
        },
        "log": {
            "quatbook": lambda: core["qpos"].log(),
            "numpy-quaternion": lambda: np.log(nq["qpos"]),
            "scipy": lambda: sp["qpos"].as_rotvec(),
            "pyquaternion": lambda: [P.log(a) for a in pq["qpos"]],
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
        "mean_rotation": {
            "quatbook": lambda: mean_rotation(core["cluster"]),
            "numpy-quaternion": None,
            "scipy": lambda: sp["cluster"].mean(),
            "pyquaternion": None,
        },
    }
    return cases


# -------------------------------------------------------------- agreement
def as_plain(op, library, result):
    """Any library's result as a float array: quaternions (..., 4), vectors (n, 3), matrices (n, 3, 3), angles (n,)."""
    if library == "quatbook":
        return result.as_array() if isinstance(result, Quaternion) else np.asarray(result)
    if library == "numpy-quaternion":
        return npq.as_float_array(result) if result.dtype == np.quaternion else np.asarray(result)
    if library == "scipy":
        if isinstance(result, Rotation):
            return from_scipy(result)
        if op == "log":  # a rotation vector: log q = [0, rotvec / 2]
            return np.concatenate([np.zeros((len(result), 1)), np.asarray(result) / 2], axis=1)
        return np.asarray(result)
    # pyquaternion: a list of objects, of arrays or of floats
    if result and isinstance(result[0], pyquaternion.Quaternion):
        return np.array([p.elements for p in result])
    return np.array(result)


def max_difference(op, a, b):
    """The largest component difference, counting q and −q as the same for the rotations (not for
    normalized, exp or log, whose results are the quaternions themselves)."""
    if BATCH_COMPARISON.get(op) == "direct":
        return float(np.max(np.abs(a - b)))
    same = np.max(np.abs(a - b), axis=-1)
    flipped = np.max(np.abs(a + b), axis=-1)
    return float(np.max(np.minimum(same, flipped)))


def check_agreement(cases, m):
    """Run every case once and compare each peer's result with quatbook's (None where the peer has none)."""
    table = {}
    for op, runs in cases.items():
        core = as_plain(op, "quatbook", runs["quatbook"]())
        for peer in PEERS:
            if runs[peer] is None:
                table[op, peer] = None
                continue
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


#: The gimbal-lock test of to_euler: the middle angle within this of its lock (quatbook's default
#: atol for float64, 16 eps: quatbook.kinds.roundings).
LOCK = 16 * sys.float_info.epsilon


def plain_euler_zyx(q):
    """Yaw ψ, pitch β, roll φ (intrinsic z-y′-x″) of any non-zero q, by Bernardes and Viollet (2022), as
    quatbook.formulas.euler_angles does for ZYX: the middle angle 2 atan2(√(c² + d²), √(a² + b²)) − π/2 and
    the outer ones the sum and difference of atan2(b, a) and atan2(d, c), for a, b, c, d = s − y, x + z,
    y + s, z − x; at the lock the third is 0 and the first takes the whole turn; wrapped into (−π, π].
    No normalisation: every atan2 is unchanged when q is scaled."""
    s, x, y, z = q
    a, b, c, d = s - y, x + z, y + s, z - x
    middle = 2 * math.atan2(math.hypot(c, d), math.hypot(a, b))
    half_sum, half_difference = math.atan2(b, a), math.atan2(d, c)
    if middle <= LOCK:  # β = −90°: only ψ + φ is determined
        yaw, roll = 2 * half_sum, 0.0
    elif middle >= math.pi - LOCK:  # β = +90°: only ψ − φ
        yaw, roll = 2 * half_difference, 0.0
    else:
        yaw, roll = half_sum + half_difference, half_sum - half_difference
    if yaw > math.pi:
        yaw -= 2 * math.pi
    elif yaw <= -math.pi:
        yaw += 2 * math.pi
    if roll > math.pi:
        roll -= 2 * math.pi
    elif roll <= -math.pi:
        roll += 2 * math.pi
    return yaw, middle - math.pi / 2, roll


def plain_from_euler(yaw, pitch, roll):
    """q_z(ψ) q_y(β) q_x(φ) (intrinsic z-y′-x″): the product of the three half-angle quaternions (eq. 88, 31),
    multiplied out with the zero components dropped."""
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    return (
        cy * cp * cr + sy * sp * sr,
        cy * cp * sr - sy * sp * cr,
        cy * sp * cr + sy * cp * sr,
        sy * cp * cr - cy * sp * sr,
    )


def plain_exp(q):
    """exp([s, v]) = e^s [cos|v|, sin|v| v̂] (eq. 92)."""
    s, x, y, z = q
    angle = math.sqrt(x * x + y * y + z * z)
    scale = math.exp(s)
    w = scale * math.sin(angle) / angle if angle else scale
    return (scale * math.cos(angle), w * x, w * y, w * z)


def plain_log(q):
    """log q = [ln|q|, α v̂] (eq. 93), α = atan2(|v|, s), ln|q| = ½ log1p(|q|² − 1) near |q| = 1 with
    |q|² − 1 = (s − 1)(s + 1) + |v|² (no cancellation), ½ ln|q|² elsewhere; a negative real gives [ln|s|, π i]."""
    s, x, y, z = q
    v2 = x * x + y * y + z * z
    n2 = s * s + v2
    log_norm = 0.5 * (math.log1p((s - 1) * (s + 1) + v2) if 0.5 < n2 < 2 else math.log(n2))
    length = math.sqrt(v2)
    alpha = math.atan2(length, s)
    if not length:
        return (log_norm, alpha, 0.0, 0.0)
    w = alpha / length
    return (log_norm, w * x, w * y, w * z)


def plain_power(q, t):
    """q^t = exp(t log q) (eq. 91) in polar form, |q|ᵗ [cos tα, sin tα v̂], with α and ln|q| as in plain_log."""
    s, x, y, z = q
    v2 = x * x + y * y + z * z
    n2 = s * s + v2
    log_norm = 0.5 * (math.log1p((s - 1) * (s + 1) + v2) if 0.5 < n2 < 2 else math.log(n2))
    length = math.sqrt(v2)
    angle = t * math.atan2(length, s)
    scale = math.exp(t * log_norm)
    if not length:
        return (scale * math.cos(angle), scale * math.sin(angle), 0.0, 0.0)
    w = scale * math.sin(angle) / length
    return (scale * math.cos(angle), w * x, w * y, w * z)


def plain_rotation_angle(a, b):
    """The angle of the turn from a to b, in [0, π]: 2 atan2(|v|, |s|) of [s, v] = a* b, for any non-zero a, b
    (the accurate form; 2 acos(|â·b̂|) loses half the digits near 0)."""
    sa, xa, ya, za = a
    sb, xb, yb, zb = b
    s = sa * sb + xa * xb + ya * yb + za * zb
    x = sa * xb - sb * xa - ya * zb + yb * za
    y = sa * yb - sb * ya - za * xb + zb * xa
    z = sa * zb - sb * za - xa * yb + xb * ya
    return 2 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(s))


#: The per-call rows: (name, statement for quatbook, for pyquaternion (None: it has none), for plain Python,
#: how results are compared). The names in the statements are those of :func:`per_call_namespace`; each is
#: timed as written.
PER_CALL = (
    ("q * p", "q * p", "pq * pp", "hamilton(a, b)", "rotation"),
    ("q.rotate(v), v a list", "q.rotate(v)", "pq.rotate(v)", "rotated(a, v)", "direct"),
    ("q.rotate(v), v an ndarray", "q.rotate(va)", "pq.rotate(va)", "rotated(a, va.tolist())", "direct"),
    ("slerp(q, p, t)", "slerp(q, p, t)", "P.slerp(pq, pp, t)", "plain_slerp(a, b, t)", "rotation"),
    ("from_axis_angle(axis, θ)", "Quaternion.from_axis_angle(axis, angle)", "P(axis=axis, angle=angle)",
     "plain_from_axis_angle(axis, angle)", "rotation"),
    ("q.to_matrix()", "q.to_matrix()", "pq.rotation_matrix", "plain_matrix(a)", "direct"),
    ("q.inverse()", "q.inverse()", "pq.inverse", "plain_inverse(a)", "rotation"),
    ("q.normalized()", "q.normalized()", "pq.normalised", "plain_normalized(a)", "rotation"),
    ("q.normalized(), |q| = 2", "q2.normalized()", "pq2.normalised", "plain_normalized(a2)", "rotation"),
    ("to_euler(q)", "to_euler(q)", None, "plain_euler_zyx(a)", "angles"),
    ("from_euler(ψ, β, φ)", "from_euler(yaw, pitch, roll)", None, "plain_from_euler(yaw, pitch, roll)", "rotation"),
    ("q.exp()", "q.exp()", "P.exp(pq)", "plain_exp(a)", "direct"),
    ("q.log()", "q.log()", "P.log(pq)", "plain_log(a)", "direct"),
    ("q ** t", "q ** t", "pq ** t", "plain_power(a, t)", "direct"),
    ("rotation_angle(q, p)", "rotation_angle(q, p)", "2 * P.distance(pq, pp)", "plain_rotation_angle(a, b)", "angles"),
)
PER_CALL_COLUMNS = ("quatbook", "pyquaternion", "plain Python")

#: Goals of issue 23, item 8, for single quaternions: (rows, column, limit).
PER_CALL_GOALS = (
    (["q * p", "q.rotate(v), v a list", "q.rotate(v), v an ndarray", "slerp(q, p, t)", "from_axis_angle(axis, θ)"],
     "plain Python", 3.0),
    (["to_euler(q)", "from_euler(ψ, β, φ)", "q.exp()", "q.log()", "q ** t", "rotation_angle(q, p)"],
     "plain Python", 5.0),
)


def per_call_namespace(a, b, v, t, axis, angle, euler):
    """The names the per-call statements use, for quaternions a, b (4-tuples), a vector, t, an axis, an angle
    and three Euler angles (yaw, pitch, roll)."""
    a2 = tuple(2.0 * c for c in a)
    yaw, pitch, roll = euler
    return {
        "Quaternion": Quaternion, "slerp": slerp, "P": pyquaternion.Quaternion,
        "to_euler": to_euler, "from_euler": from_euler, "rotation_angle": rotation_angle,
        "q": Quaternion(*a), "p": Quaternion(*b), "q2": Quaternion(*a2),
        "pq": pyquaternion.Quaternion(*a), "pp": pyquaternion.Quaternion(*b), "pq2": pyquaternion.Quaternion(*a2),
        "a": tuple(a), "b": tuple(b), "a2": a2,
        "v": list(v), "va": np.array(v, dtype=float), "t": float(t), "axis": list(axis), "angle": float(angle),
        "yaw": float(yaw), "pitch": float(pitch), "roll": float(roll),
        "hamilton": hamilton, "rotated": rotated, "plain_slerp": plain_slerp,
        "plain_from_axis_angle": plain_from_axis_angle, "plain_matrix": plain_matrix,
        "plain_inverse": plain_inverse, "plain_normalized": plain_normalized,
        "plain_euler_zyx": plain_euler_zyx, "plain_from_euler": plain_from_euler, "plain_exp": plain_exp,
        "plain_log": plain_log, "plain_power": plain_power, "plain_rotation_angle": plain_rotation_angle,
    }


def _per_call_plain(result):
    """A per-call result as a float array: (4,) quaternion, (3,) vector or angles, (3, 3) matrix, or () angle."""
    if isinstance(result, Quaternion):
        return np.array(result.components, dtype=float)
    if isinstance(result, pyquaternion.Quaternion):
        return np.array(result.elements, dtype=float)
    return np.array(result, dtype=float)


def _angle_difference(x, y):
    """The largest difference between angles, modulo 2π."""
    return float(np.max(np.abs(np.remainder(np.asarray(x) - np.asarray(y) + np.pi, 2 * np.pi) - np.pi)))


def _per_call_difference(kind, x, y):
    if kind == "rotation":  # q and −q are one rotation
        return float(min(np.max(np.abs(x - y)), np.max(np.abs(x + y))))
    if kind == "angles":
        return _angle_difference(x, y)
    return float(np.max(np.abs(x - y)))


def check_per_call_agreement(rng, cases=200):
    """Run every per-call statement on ``cases`` random inputs: the largest difference from quatbook per row and
    column (None where pyquaternion has nothing), and how far pyquaternion's ``yaw_pitch_roll`` is from
    quatbook's ``to_euler`` in the sequences ZYX and zyx."""
    worst = {(name, column): (None if statement is None else 0.0)
             for name, _, *statements, _ in PER_CALL for column, statement in zip(PER_CALL_COLUMNS[1:], statements)}
    yaw_pitch_roll = {"ZYX": 0.0, "zyx": 0.0}
    for _ in range(cases):
        a, b = random_unit_quaternions(rng, 2)
        if a @ b < 0:
            b = -b  # pyquaternion's slerp flips q0 in place otherwise, and 2 distance(q, p) is the angle for q·p ≥ 0
        euler = rng.uniform(-1, 1, 3) * np.array([np.pi, np.pi / 2, np.pi])
        ns = per_call_namespace(a.tolist(), b.tolist(), rng.normal(size=3).tolist(), float(rng.random()),
                                rng.normal(size=3).tolist(), float(rng.uniform(-np.pi, np.pi)), euler.tolist())
        for name, *statements, kind in PER_CALL:
            core = _per_call_plain(eval(statements[0], ns))
            for column, statement in zip(PER_CALL_COLUMNS[1:], statements[1:]):
                if statement is not None:
                    other = _per_call_plain(eval(statement, ns))
                    worst[name, column] = max(worst[name, column], _per_call_difference(kind, core, other))
        angles = ns["pq"].yaw_pitch_roll  # last: it normalises pq in place
        for seq in yaw_pitch_roll:
            yaw_pitch_roll[seq] = max(yaw_pitch_roll[seq], _angle_difference(angles, to_euler(ns["q"], seq=seq)))
    return worst, yaw_pitch_roll


def per_call_inputs():
    """The timed inputs: unit q, p with q·p = cos 0.6 (0 < q·p < 0.9995), a vector, t, a non-unit axis, an angle
    and three Euler angles."""
    q = plain_from_axis_angle((0.3, -1.2, 2.0), 1.1)
    turn = plain_from_axis_angle((1.0, 0.4, -0.7), 1.2)  # p = q · turn: 0.6 rad from q on the 4-sphere
    p = hamilton(q, turn)
    return q, p, [0.5, -1.5, 2.5], 0.3, [0.3, -1.2, 2.0], 1.1, (0.7, -0.4, 1.9)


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


def _cell(value, width, form):
    """A table cell: the number in ``form``, or — where there is none."""
    return f"{'—':>{width}}" if value is None else f"{value:>{width}{form}}"


def per_call_table(args):
    """Print the per-call table and its goals; return (goals met, goals)."""
    q, p, v, t, axis, angle, euler = per_call_inputs()
    ns = per_call_namespace(q, p, v, t, axis, angle, euler)
    fast = ns["q"]._kind is quatbook.kinds.FLOAT if hasattr(ns["q"], "_kind") else "unknown"
    print(f"\n## Per call: one float64 quaternion (quatbook's fast path, kind FLOAT: {fast})")
    print(f"load average at the start: {load_average()}")

    agreement, yaw_pitch_roll = check_per_call_agreement(np.random.default_rng(args.seed))
    # pyquaternion's slerp is a normalised lerp when q·p > 0.9995; the plain slerp's acos loses digits there too.
    tolerance = {key: 1e-9 for key in agreement}
    tolerance["slerp(q, p, t)", "pyquaternion"] = tolerance["slerp(q, p, t)", "plain Python"] = 1e-6
    print("\n### Agreement with quatbook on 200 random inputs (largest difference: rotations up to q ≡ −q, "
          "angles modulo 2π, exp, log and q ** t component by component)")
    print(f"{'operation':<28}" + "".join(f"{c:>16}" for c in PER_CALL_COLUMNS[1:]))
    honest = True
    for name, *_ in PER_CALL:
        cells = []
        for column in PER_CALL_COLUMNS[1:]:
            d = agreement[name, column]
            if d is None:
                cells.append(f"{'—':>14}  ")
                continue
            ok = d <= tolerance[name, column]
            honest &= ok
            cells.append(f"{d:>14.1e} {'✓' if ok else '✗'}")
        print(f"{name:<28}" + "".join(cells))
    print("All agree (tolerance 1e-9; 1e-6 for the slerps, which switch to nlerp near q = p)." if honest else
          "\nSome results disagree beyond the tolerance: the timings below compare different things.")
    print(f"pyquaternion's yaw_pitch_roll (not timed) against quatbook's to_euler: {yaw_pitch_roll['ZYX']:.1e} "
          f"from to_euler(q, 'ZYX'), {yaw_pitch_roll['zyx']:.1e} from to_euler(q, 'zyx') (extrinsic).")

    print(f"\n### Time of one call (µs), best of {args.per_call_repeat} (≥ {args.per_call_time:g} s each); "
          "ratio = quatbook ÷ column")
    print(f"{'operation':<28}" + "".join(f"{c:>14}" for c in PER_CALL_COLUMNS) + f"{'÷ pyquaternion':>17}{'÷ plain Python':>17}")
    times = {}
    for name, *statements, _ in PER_CALL:
        timed = {c: s for c, s in zip(PER_CALL_COLUMNS, statements) if s is not None}
        best = time_per_call(timed, ns, args.per_call_repeat, args.per_call_time)
        for column in PER_CALL_COLUMNS:
            times[name, column] = best.get(column)
        cells = "".join(_cell(None if times[name, c] is None else times[name, c] * 1e6, 14, ".3f")
                        for c in PER_CALL_COLUMNS)
        ratios = "".join(_cell(None if times[name, c] is None else times[name, "quatbook"] / times[name, c], 17, ".3f")
                         for c in PER_CALL_COLUMNS[1:])
        print(f"{name:<28}{cells}{ratios}", flush=True)
    print(f"load average at the end: {load_average()}")

    print("\n### What each column runs (timeit statements)")
    for name, *statements, _ in PER_CALL:
        print(f"{name:<28}" + " | ".join("—" if s is None else s for s in statements))

    print("\n### Goals (single quaternions, issue 23)")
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

    print("\n## Agreement with quatbook (largest difference: rotations up to q ≡ −q; normalized, exp and log "
          "component by component; matrices, vectors and angles directly; — where the peer has none)")
    agreement = check_agreement(cases, m)
    # pyquaternion's slerp switches to a normalised lerp when q₁·q₂ > 0.9995 (angles under
    # about 3.6°), which is off by up to ~1e-6 there: its slerp and squad get that tolerance.
    tolerance = {(op, peer): 1e-9 for op in OPERATIONS for peer in PEERS}
    tolerance["slerp", "pyquaternion"] = tolerance["squad", "pyquaternion"] = 1e-6
    print(f"{'operation':<16} " + " ".join(f"{p:>17}" for p in PEERS))
    honest = True
    for op in OPERATIONS:
        cells = []
        for peer in PEERS:
            d = agreement[op, peer]
            if d is None:
                cells.append(f"{'—':>15}  ")
                continue
            ok = d <= tolerance[op, peer]
            honest &= ok
            cells.append(f"{d:>15.1e} {'✓' if ok else '✗'}")
        print(f"{op:<16} " + " ".join(cells))
    if not honest:
        print("\nSome results disagree beyond the tolerance: the timings below compare different things.")
    else:
        print("All agree (tolerance 1e-9; 1e-6 for pyquaternion's slerp and squad).")

    print(f"\n## Time per batch of N = {n:,} (ms), best of {args.repeat}; ratio = quatbook ÷ peer")
    libraries = ("quatbook",) + PEERS
    print(f"{'operation':<16} " + " ".join(f"{lib:>16}" for lib in libraries) + "   " + " ".join(
        f"{'÷ ' + p:>18}" for p in PEERS
    ))
    times = {}
    for op in OPERATIONS:
        runs = {lib: cases[op][lib] for lib in libraries if cases[op][lib] is not None}
        best = best_times(runs, args.repeat)
        for lib in libraries:
            times[op, lib] = None if lib not in best else best[lib] * (n / m if lib == "pyquaternion" else 1.0)
        row = " ".join(_cell(None if times[op, lib] is None else times[op, lib] * 1e3, 16, ".1f") for lib in libraries)
        ratios = " ".join(_cell(None if times[op, p] is None else times[op, "quatbook"] / times[op, p], 18, ".3f")
                          for p in PEERS)
        print(f"{op:<16} {row}   {ratios}", flush=True)
    print(f"load average at the end: {load_average()}")

    print("\n## Goals (batches, issue 23; the faster peer: the smaller time of numpy-quaternion and scipy)")
    goals = []
    for op, peers, limit in BATCH_GOALS:
        have = [p for p in peers if times[op, p] is not None]
        faster = min(have, key=lambda p: times[op, p])
        reference = faster if len(peers) == 1 else f"the faster peer, {faster}"
        goals.append((f"{op} ≤ {limit:g}× {reference}", times[op, "quatbook"] / times[op, faster], limit))
    for text, ratio, limit in goals:
        print(f"{'met ' if ratio <= limit else 'MISS'}  {text:<58} ratio {ratio:6.3f} (goal ≤ {limit:g})")
    met = sum(r <= l for _, r, l in goals)
    print(f"\n{met} of {len(goals)} batch goals met.")

    # Context, not goals: what the containers cost, the inverse of a unit quaternion, and the peers' other roads.
    q1, matrices = data["q1"], data["matrices"]
    core_q1 = Quaternion.from_array(q1)
    nq_qn = npq.as_quat_array(data["qn"])
    extras = {
        "quatbook Quaternion.from_array(a)  (4 contiguous components)": lambda: Quaternion.from_array(q1),
        "quatbook q.as_array()": lambda: core_q1.as_array(),
        "numpy-quaternion as_quat_array(a)  (a view)": lambda: npq.as_quat_array(q1),
        "scipy Rotation.from_quat(a[:, [1, 2, 3, 0]])  (copies, normalises)": lambda: to_scipy(q1),
        "quatbook q.conjugate()  (= q⁻¹ for a unit q, eq. 66)": lambda: core_q1.conjugate(),
        "scipy r.inv()  (a conjugate: a Rotation is always unit)": cases["inverse"]["scipy"],
        "numpy-quaternion np.normalized(q)  (the ufunc; the table times q / np.abs(q))": lambda: np.normalized(nq_qn),
        "scipy Rotation.from_matrix(R, assume_valid=True)  (no orthogonalisation)":
            lambda: Rotation.from_matrix(matrices, assume_valid=True),
    }
    print(f"\n## For context (ms, best of {args.repeat}): building the containers, q* against scipy's inverse, "
          "the peers' other roads")
    for text, function in extras.items():
        print(f"{best_time(function, args.repeat) * 1e3:9.1f}  {text}")
    return met, len(goals)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    only = parser.add_mutually_exclusive_group()
    only.add_argument("--per-call-only", action="store_true", help="only the per-call table of single quaternions (~30 s)")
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
