"""The formulas compiled to JavaScript give the Python core's numbers, in Node.

The HTML book's explorables compute with :func:`quatbook.explorables.javascript.formulas_module`:
quatbook.formulas compiled by PScript, run on ``namespace.js``. For every formula, this runs the
compiled code in Node on 10 000 random inputs and on the edges (angles 0, 2π, 1e-8 and π − 1e-8,
equal and opposite quaternions, the gimbal lock of every Euler sequence, the poles of the
projection), and compares each result with the formula run by Python on plain floats
(:data:`quatbook.kinds.FLOAT`, the math module):

* **bit for bit** where a formula (and every formula it calls) is IEEE arithmetic alone
  (+ − × ÷ and √, which IEEE 754 rounds correctly in both languages, and the exact
  choices where, sign, largest …);
* **within 2 ulp** where JavaScript's ``Math`` functions enter (sin, cos, exp, atan2, hypot, log),
  which may round differently from the C library's. The ulp is that of the result's largest
  component: a component that cancels to nearly 0 (a rotated vector's third coordinate, say)
  has no digits of its own to compare.

What it establishes: at these sample points, the page's numbers are the core's. It is not a proof
for all inputs. ``pytest -s -k table`` prints the table of worst differences.
"""

from __future__ import annotations

import ast
import inspect
import json
import math
import shutil
import subprocess

import numpy as np
import pytest

from quatbook import formulas, kinds
from quatbook.explorables.javascript import FORMULA_NAMES, formulas_module

#: Node runs the compiled formulas (make install installs it, with npm, for MathJax): a machine without it fails here.
NODE = shutil.which("node") or pytest.fail("Node is needed to run the compiled formulas: `make install` installs it")

SAMPLES = 10_000
#: The namespace's functions that IEEE 754 rounds correctly (or that only choose or compare):
#: a formula that uses no other computes the same bits in Python and JavaScript.
EXACT_FUNCTIONS = {"sqrt", "abs", "pi", "where", "is_zero", "sign", "cancellation_sign", "largest", "nonnegative"}
#: The namespace's Math functions: each result within 2 ulp of Python's (the C library's).
ULP_LIMIT = 2
#: A formula that composes them: within 16 ulp of its scale. A 1-ulp difference in sin or atan2
#: is amplified by what follows it (e^s cos|v| times e^s; two angles near π added to a small one),
#: so the formula's difference is the Math functions' times the formula's condition, not 2 ulp.
FORMULA_ULP_LIMIT = 16
#: The edges every angle parameter is tried at (radians).
EDGE_ANGLES = [0.0, 2 * math.pi, 1e-8, math.pi - 1e-8, -1e-8, math.pi, -math.pi, math.pi / 2]
#: The namespace's functions that JavaScript's Math computes, with the inputs they are tried on.
ELEMENTARY = {
    "sin": [(-10, 10)], "cos": [(-10, 10)], "exp": [(-20, 20)], "atan2": [(-3, 3), (-3, 3)],
    "hypot": [(-3, 3)] * 3, "angle": [(-3, 3), (-3, 3), (0, 1)], "log_near_one": [(0.01, 10), (-1, 1)],
}


#: Configurations (parameters that are not data): every Euler sequence, intrinsic and extrinsic.
AXES = [(0, 1, 2), (2, 1, 0), (0, 1, 0), (2, 0, 2), (1, 2, 0), (0, 2, 1)]


def _calls(function) -> set[str]:
    """The names of the namespace's functions that a formula uses, with those of the formulas it calls."""
    tree = ast.parse(inspect.getsource(function))
    used = {n.attr for n in ast.walk(tree) if isinstance(n, ast.Attribute) and getattr(n.value, "id", "") == "f"}
    for n in ast.walk(tree):
        if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id in FORMULA_NAMES \
                and n.func.id != function.__name__:
            used |= _calls(getattr(formulas, n.func.id))
    return used


def _is_arithmetic(name: str) -> bool:
    return _calls(getattr(formulas, name)) <= EXACT_FUNCTIONS


# ---------------------------------------------------------------- inputs
def _unit_quaternions(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def _matrices(rng, n):
    """Rotation matrices (row by row), made by the core's own formula from random unit quaternions."""
    return np.array([formulas.rotation_matrix(kinds.FLOAT, *q) for q in _unit_quaternions(rng, n)])


def _quaternion_pairs(rng, n):
    """Pairs (q₁, q₂), with the edges: equal, opposite, 1e-8 apart, and at right angles."""
    q1 = _unit_quaternions(rng, n)
    q2 = _unit_quaternions(rng, n)
    edges = []
    for q in _unit_quaternions(rng, 8):
        turn = formulas.axis_angle_quaternion(kinds.FLOAT, 0.3, -0.5, 0.8, 2e-8)
        near = formulas.hamilton_product(kinds.FLOAT, *q, *turn)
        edges += [np.r_[q, q], np.r_[q, -q], np.r_[q, near], np.r_[q, -np.array(near)],
                  np.r_[q, [-q[1], q[0], q[3], -q[2]]]]
    return np.vstack([np.hstack([q1, q2]), edges])


def _gimbal_locks(axes):
    """Unit quaternions at the gimbal lock of the sequence: the middle angle at its two locked values."""
    proper = axes[0] == axes[2]
    locked = [0.0, math.pi] if proper else [math.pi / 2, -math.pi / 2]
    return np.array([formulas.euler_quaternion(kinds.FLOAT, a, middle, b, *axes)
                     for middle in locked for a, b in [(0.3, -1.1), (2.0, 0.5), (0.0, 0.0)]])


def _column(name, rng, n):
    """Random values for one data parameter, by what its name says it is."""
    if name in {"theta", "angle", "first", "second", "third"}:
        values = rng.uniform(-2 * math.pi, 2 * math.pi, n)
        values[:len(EDGE_ANGLES)] = EDGE_ANGLES
        return values
    if name == "t":
        values = rng.uniform(-0.5, 1.5, n)
        values[:4] = [0.0, 1.0, 0.5, 1e-8]
        return values
    if name in {"u1", "u2", "u3"}:
        return rng.uniform(0, 1, n)
    values = rng.uniform(-2, 2, n)
    values[:3] = [1.0, -1.0, 0.5]
    return values


def _inputs(name: str, config: dict, rng) -> np.ndarray:
    """The rows of data for one formula: SAMPLES random rows and its edges (configuration left out)."""
    if name.startswith("f."):
        rows = np.column_stack([rng.uniform(low, high, 10 * SAMPLES) for low, high in ELEMENTARY[name[2:]]])
        if name == "f.log_near_one":  # x and x − 1, as the formulas hand them
            rows[:, 1] = rows[:, 0] - 1
        return rows
    parameters = [p for p in list(inspect.signature(getattr(formulas, name)).parameters)[1:] if p not in config]
    n = SAMPLES
    if parameters[:9] == ["m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22"]:
        rows = _matrices(rng, n)
        edges = [formulas.rotation_matrix(kinds.FLOAT, *q) for q in
                 [(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1), (0, 0.6, 0.8, 0), (1e-8, 1, 0, 0)]]
        rows = np.vstack([rows, edges])
    elif parameters[:8] == ["s1", "x1", "y1", "z1", "s2", "x2", "y2", "z2"]:
        pairs = _quaternion_pairs(rng, n)
        rest = [_column(p, rng, len(pairs)) for p in parameters[8:]]
        rows = np.column_stack([pairs, *rest]) if rest else pairs
    elif parameters[:4] == ["s", "x", "y", "z"] and name == "euler_angles":
        rows = np.vstack([_unit_quaternions(rng, n), _gimbal_locks((config["i"], config["j"], config["k"]))])
    elif parameters[:4] == ["s", "x", "y", "z"] and name in {"stereographic_projection", "at_the_pole"}:
        # near the pole −1 (the pole itself has no image: the boundary refuses it, and so must the page)
        poles = [(1, 0, 0, 0), (-1 + 1e-8, 1e-4, 0, 0), (-1 + 1e-15, 0, 4e-8, 0), (0, 1, 0, 0)]
        if name == "at_the_pole":
            poles.append((-1, 0, 0, 0))
        rows = np.vstack([_unit_quaternions(rng, n), poles])
    else:
        rows = np.column_stack([_column(p, rng, n) for p in parameters])
        if name == "inverse_stereographic_projection":
            rows = np.vstack([rows, [(0, 0, 0), (1e150, 0, 0), (1e-8, 0, 0), (1, 1, 1)]])
    return np.ascontiguousarray(rows, dtype=np.float64)


def _cases():
    """(name, configuration) for every formula: every Euler sequence for the ones that take one."""
    for name in FORMULA_NAMES:
        parameters = set(inspect.signature(getattr(formulas, name)).parameters)
        if {"i", "j", "k"} <= parameters:
            for axes in AXES:
                for intrinsic in (True, False):
                    yield name, dict(i=axes[0], j=axes[1], k=axes[2], intrinsic=intrinsic, atol=1e-12)
        elif {"axis1", "axis2", "axis3"} <= parameters:
            for axes in AXES:
                yield name, dict(axis1=axes[0], axis2=axes[1], axis3=axes[2])
        elif "axis" in parameters:
            for axis in range(3):
                yield name, dict(axis=axis)
        elif {"body", "normalize"} <= parameters:  # the kinematics' steps: both frames, normalised or not
            for body in (0, 1):
                for normalize in (0, 1):
                    yield name, dict(body=body, normalize=normalize)
        elif "body" in parameters:
            for body in (0, 1):
                yield name, dict(body=body)
        elif "normalize" in parameters:
            for normalize in (0, 1):
                yield name, dict(normalize=normalize)
        else:
            yield name, {}


CASES = [(f"f.{name}", {}) for name in ELEMENTARY] + list(_cases())


def _parameters(name):
    if name.startswith("f."):
        return [f"a{n}" for n in range(len(ELEMENTARY[name[2:]]))]
    return list(inspect.signature(getattr(formulas, name)).parameters)[1:]


def _python(name, config, rows):
    if name.startswith("f."):
        function = getattr(kinds.FLOAT, name[2:])
        return np.array([[float(function(*row))] for row in rows.tolist()])
    function = getattr(formulas, name)
    parameters = _parameters(name)
    results = []
    for row in rows:
        data = iter(row.tolist())
        arguments = [config[p] if p in config else next(data) for p in parameters]
        results.append([float(r) for r in function(kinds.FLOAT, *arguments)])
    return np.array(results)


NODE_RUNNER = """
import { readFileSync, writeFileSync } from "node:fs";
import * as formulas from "./formulas.mjs";
const jobs = JSON.parse(readFileSync("jobs.json", "utf8"));
for (const job of jobs) {
  const raw = readFileSync(job.input);
  const rows = new Float64Array(raw.buffer, raw.byteOffset, raw.byteLength / 8);
  // "f.sin": one of the namespace's functions, alone
  const formula = job.name.startsWith("f.") ? ((f, ...a) => [f[job.name.slice(2)](...a)]) : formulas[job.name];
  const out = [];
  for (let r = 0; r < job.rows; r++) {
    const data = rows.subarray(r * job.width, (r + 1) * job.width);
    let d = 0;
    const args = job.parameters.map((p) => (p in job.config ? job.config[p] : data[d++]));
    out.push(...formula(formulas.f, ...args));
  }
  writeFileSync(job.output, Buffer.from(new Float64Array(out).buffer));
}
"""


@pytest.fixture(scope="module")
def comparison(tmp_path_factory):
    """For every case: the inputs, Python's results and JavaScript's, computed in one Node run."""
    folder = tmp_path_factory.mktemp("formulas-js")
    (folder / "formulas.mjs").write_text(formulas_module(), encoding="utf-8")
    (folder / "run.mjs").write_text(NODE_RUNNER, encoding="utf-8")
    rng = np.random.default_rng(24)
    jobs, cases = [], []
    for number, (name, config) in enumerate(CASES):
        rows = _inputs(name, config, rng)
        (folder / f"in{number}.bin").write_bytes(rows.tobytes())
        parameters = _parameters(name)
        config_js = {k: (int(v) if isinstance(v, bool) else v) for k, v in config.items()}
        jobs.append(dict(name=name, config=config_js, parameters=parameters, rows=len(rows), width=rows.shape[1],
                         input=f"in{number}.bin", output=f"out{number}.bin"))
        cases.append((name, config, rows))
    (folder / "jobs.json").write_text(json.dumps(jobs), encoding="utf-8")
    subprocess.run([NODE, "run.mjs"], cwd=folder, check=True, timeout=300)
    results = {}
    for number, (name, config, rows) in enumerate(cases):
        python = _python(name, config, rows)
        javascript = np.frombuffer((folder / f"out{number}.bin").read_bytes()).reshape(python.shape)
        results[number] = (name, config, rows, python, javascript)
    return results


def _ulps(python: np.ndarray, javascript: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Each row's largest difference, in ulps of the row's scale: its largest number in or out, and at least 1."""
    scale = np.maximum(1.0, np.maximum(np.max(np.abs(python), axis=1), np.max(np.abs(rows), axis=1)))
    return np.max(np.abs(python - javascript), axis=1) / np.spacing(scale)


def _ulps_of_result(python: np.ndarray, javascript: np.ndarray) -> np.ndarray:
    """Each difference in ulps of the result itself (for the namespace's functions, one number each)."""
    return np.max(np.abs(python - javascript) / np.spacing(np.abs(python)), axis=1)


def _worst(name, rows, python, javascript) -> float:
    if name.startswith("f."):
        return float(np.max(_ulps_of_result(python, javascript)))
    return float(np.max(_ulps(python, javascript, rows)))


def _kind_of_comparison(name) -> str:
    if name.startswith("f."):
        return "the result's ulp"
    return "bit for bit" if _is_arithmetic(name) else "ulp of scale"


@pytest.mark.parametrize("number", range(len(CASES)),
                         ids=[f"{n}-{'-'.join(map(str, c.values()))}" if c else n for n, c in CASES])
def test_javascript_gives_the_cores_numbers(comparison, number):
    name, config, rows, python, javascript = comparison[number]
    assert np.all(np.isfinite(python)), f"{name}: the inputs must be in the formula's domain"
    if name.startswith("f.") or not _is_arithmetic(name):
        ulps = _ulps_of_result(python, javascript) if name.startswith("f.") else _ulps(python, javascript, rows)
        limit = ULP_LIMIT if name.startswith("f.") else FORMULA_ULP_LIMIT
        worst = int(np.argmax(ulps))
        assert ulps[worst] <= limit, (f"{name}: {ulps[worst]:.1f} ulp at {rows[worst].tolist()} → Python "
                                      f"{python[worst].tolist()}, JavaScript {javascript[worst].tolist()}")
    else:
        same = python.view(np.int64) == javascript.view(np.int64)
        bad = np.flatnonzero(~same.all(axis=1))
        assert not bad.size, (f"{name} is arithmetic alone, yet {bad.size} of {len(rows)} rows differ in their bits;"
                              f" first: {rows[bad[0]].tolist()} → Python {python[bad[0]].tolist()},"
                              f" JavaScript {javascript[bad[0]].tolist()}")


def test_table(comparison):
    """The note's table: each formula, how many inputs, how it is compared, and the worst difference."""
    worst = {}
    for name, config, rows, python, javascript in comparison.values():
        inputs, ulps = worst.get(name, (0, 0.0))
        worst[name] = (inputs + len(rows), max(ulps, _worst(name, rows, python, javascript)))
    print(f"\n{'formula':34} {'inputs':>7}  {'compared':16} {'worst (ulp)':>11}")
    for name in [f"f.{n}" for n in ELEMENTARY] + list(FORMULA_NAMES):
        inputs, ulps = worst[name]
        print(f"{name:34} {inputs:7d}  {_kind_of_comparison(name):16} {ulps:11.2f}")
    assert set(worst) == {f"f.{n}" for n in ELEMENTARY} | set(FORMULA_NAMES)
