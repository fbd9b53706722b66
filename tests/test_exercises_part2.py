"""Tests for Part II's exercise checkers: right answers pass in every equivalent form, typical
mistakes fail with a message that names the mistake, and the "..." placeholder never raises."""

import re
from pathlib import Path

import jupytext
import numpy as np
import pytest
import sympy as sp

import quatbook
from quatbook import (Quaternion, from_axis_angle, from_euler, from_matrix, lerp, make_continuous, nlerp, slerp,
                      squad_control_points, to_matrix)
from quatbook.exercises import check, exercise_ids
from quatbook.exercises import part2

BOOK = Path(__file__).resolve().parents[1] / "book"

PART2_IDS = ["rotations-1", "rotations-2", "rotations-4", "slerp-1", "slerp-2", "slerp-3",
             "squad-1", "squad-2", "squad-5", "comparison-1", "comparison-2", "comparison-3", "comparison-5"]


def test_all_part2_checkers_are_registered():
    assert set(PART2_IDS) <= set(exercise_ids())


def stated_in_chapter(chapter: str, exercise_id: str) -> dict:
    """The names that a chapter's answer cell for ``exercise_id`` defines, run as a student runs it.

    A chapter states an exercise's data itself, in the cell that ends with ``answer = ...`` and
    ``check("id", answer)``: those two lines are left out, the rest runs with ``np`` and quatbook's
    public names.
    """
    cells = [c.source for c in jupytext.read(BOOK / chapter).cells
             if c.cell_type == "code" and f'check("{exercise_id}", answer)' in c.source and "answer = ..." in c.source]
    assert len(cells) == 1, f"{chapter}: {len(cells)} answer cells for {exercise_id}"
    given = [line for line in cells[0].split("\n") if not line.startswith(("answer = ...", "check("))]
    names = {"np": np, "print": lambda *args, **kwargs: None, **{n: getattr(quatbook, n) for n in quatbook.__all__}}
    exec("\n".join(given), names)
    return names


def _arrays(values) -> np.ndarray:
    return np.array([v.as_array() if isinstance(v, Quaternion) else v for v in values], dtype=float)


#: (chapter, exercise, the names its answer cell defines, the checker's copy of them)
STATED_DATA = [
    ("06-slerp.md", "slerp-2", ("q1", "q2"), lambda: [part2.SLERP_2["q1"], part2.SLERP_2["q2"]]),
    ("07-squad.md", "squad-1", ("k0", "k1", "k2"), lambda: part2.SQUAD_KEYS.as_array()),
    ("07-squad.md", "squad-2", ("stored",), lambda: [part2.SQUAD_2_KEYS]),
    ("08-quaternions-matrices-euler-angles.md", "comparison-3", ("matrix",), lambda: [part2.COMPARISON_3["matrix"]]),
]


@pytest.mark.parametrize("chapter, exercise_id, names, checkers_copy", STATED_DATA, ids=[d[1] for d in STATED_DATA])
def test_a_chapter_states_the_data_that_its_checker_has(chapter, exercise_id, names, checkers_copy):
    """The student sees the data in the chapter; the checker keeps its own copy, and the two agree."""
    stated = stated_in_chapter(chapter, exercise_id)
    np.testing.assert_allclose(_arrays(stated[n] for n in names), _arrays(checkers_copy()), rtol=0, atol=1e-15)


def test_every_answer_cell_that_states_data_is_compared_with_its_checker():
    stating = set()
    for chapter in sorted(BOOK.glob("[0-9][0-9]-*.md")):
        for cell in jupytext.read(chapter).cells:
            lines = [line for line in cell.source.split("\n") if line.strip()]
            if cell.cell_type == "code" and any(line.startswith("answer = ...") for line in lines):
                if any(not line.startswith(("answer = ...", "check(")) for line in lines):
                    stating |= set(re.findall(r'check\("([^"]+)", answer\)', cell.source))
    assert stating == {d[1] for d in STATED_DATA}


@pytest.mark.parametrize("exercise", PART2_IDS)
def test_ellipsis_gives_feedback(exercise):
    feedback = check(exercise, ...)
    assert not feedback.correct and "replace the ..." in feedback.message


@pytest.mark.parametrize("exercise", PART2_IDS)
def test_nonsense_does_not_raise(exercise):
    for answer in ("a string", [1, 2], [[np.nan] * 4]):
        assert not check(exercise, answer).correct


# ---------------------------------------------------------------- rotations
def test_rotations_1():
    q = from_axis_angle([0, 1, 0], np.pi / 2)
    r = sp.sqrt(2) / 2
    for answer in (q, -q, q.as_array(), [r, 0, r, 0], Quaternion(r, 0, r, 0)):
        assert check("rotations-1", answer).correct
    assert "half angle" in check("rotations-1", [0, 0, 1, 0]).message
    assert "other way" in check("rotations-1", q.conjugate()).message
    assert "axis" in check("rotations-1", from_axis_angle([1, 0, 0], np.pi / 2)).message
    assert "norm" in check("rotations-1", 2 * q).message  # accepted, with a note


def test_rotations_2():
    q = from_axis_angle([1, 1, 1], 2 * np.pi / 3)
    assert check("rotations-2", q.rotate([1, 0, 0])).correct
    assert check("rotations-2", Quaternion.pure(q.rotate([1, 0, 0]))).correct
    assert check("rotations-2", [0, 1, 0]).correct
    assert "sandwich" in check("rotations-2", q * Quaternion(0, 1, 0, 0)).message
    assert "240" in check("rotations-2", q.inverse().rotate([1, 0, 0])).message
    assert "length" in check("rotations-2", [0, 2, 0]).message


def test_rotations_4():
    qx, qy = from_axis_angle([1, 0, 0], np.pi / 2), from_axis_angle([0, 1, 0], np.pi / 2)
    assert check("rotations-4", qy * qx).correct and check("rotations-4", -(qy * qx)).correct
    assert "order" in check("rotations-4", qx * qy).message


# ---------------------------------------------------------------- slerp
def test_slerp_1():
    q1, q2 = Quaternion(1.0, 0, 0, 0), from_axis_angle([0, 0, 1], np.pi / 2)
    assert check("slerp-1", slerp(q1, q2, 1 / 3)).correct
    assert check("slerp-1", -from_axis_angle([0, 0, 1], np.pi / 6)).correct
    assert check("slerp-1", [sp.cos(sp.pi / 12), 0, 0, sp.sin(sp.pi / 12)]).correct
    assert "nlerp" in check("slerp-1", nlerp(q1, q2, 1 / 3)).message
    assert "lerp" in check("slerp-1", lerp(q1, q2, 1 / 3)).message
    assert not check("slerp-1", from_axis_angle([0, 0, 1], np.pi / 3)).correct


def test_slerp_2():
    q1, q2 = part2.SLERP_2["q1"], part2.SLERP_2["q2"]
    assert float(q1.dot(q2)) < 0
    assert check("slerp-2", slerp(q1, q2, 0.5)).correct
    assert check("slerp-2", -slerp(q1, q2, 0.5)).correct
    assert "long way" in check("slerp-2", slerp(q1, q2, 0.5, shortest=False)).message


def test_slerp_3():
    assert check("slerp-3", [0, 0, 0, sp.pi / 3]).correct
    assert check("slerp-3", from_axis_angle([0, 0, 1], 2 * np.pi / 3).log()).correct
    assert "full rotation angle" in check("slerp-3", [0, 0, 0, 2 * np.pi / 3]).message
    assert "radians" in check("slerp-3", [0, 0, 0, 60]).message
    assert "pure" in check("slerp-3", [1, 0, 0, np.pi / 3]).message


# ---------------------------------------------------------------- squad
def test_squad_1():
    keys = part2.SQUAD_KEYS
    s1 = squad_control_points(keys)[1]
    assert check("squad-1", s1).correct and check("squad-1", -s1).correct
    q0, q1, q2 = keys[0], keys[1], keys[2]
    inverse = q1.inverse()
    bend = (q2 * inverse).log() + (q0 * inverse).log()
    assert "minus" in check("squad-1", (bend * 0.25).exp() * q1).message
    assert "by 4" in check("squad-1", (bend * -0.5).exp() * q1).message
    assert "final factor" in check("squad-1", (bend * -0.25).exp()).message


def test_squad_2():
    keys = part2.SQUAD_2_KEYS
    fixed = make_continuous(keys)
    assert check("squad-2", fixed).correct and check("squad-2", -fixed).correct
    assert check("squad-2", Quaternion.from_array(fixed)).correct
    naive = keys.copy()
    for i in range(1, len(keys)):
        if np.dot(keys[i - 1], keys[i]) < 0:
            naive[i] = -keys[i]
    assert not np.allclose(naive, fixed)
    assert "after its own flip" in check("squad-2", naive).message
    assert "as given" in check("squad-2", keys).message
    changed = fixed.copy()
    changed[2] = [1, 0, 0, 0]
    assert "only flip signs" in check("squad-2", changed).message
    assert "shape" in check("squad-2", fixed[:3]).message


# ---------------------------------------------------------------- comparison
def test_comparison_1():
    m = to_matrix(from_axis_angle([0, 0, 1], np.pi / 2))
    assert check("comparison-1", m).correct and check("comparison-1", [[0, -1, 0], [1, 0, 0], [0, 0, 1]]).correct
    assert "transpose" in check("comparison-1", m.T).message


def test_comparison_2():
    assert check("comparison-2", (50, 90, 30)).correct
    assert check("comparison-2", np.degrees(from_euler_to_angles(np.radians([20.0, 90.0, 0.0])))).correct
    assert "given" in check("comparison-2", (30, 90, 10)).message
    assert "difference" in check("comparison-2", (20, 90, 20)).message
    assert not check("comparison-2", (30, 80, 10)).correct


def from_euler_to_angles(angles):
    from quatbook import to_euler

    return np.array(to_euler(from_euler(*angles), atol=1e-6))


def test_comparison_3():
    m = part2.COMPARISON_3["matrix"]
    q = from_matrix(m)
    assert check("comparison-3", q).correct and check("comparison-3", -q).correct
    assert "inverse" in check("comparison-3", q.conjugate()).message


def test_squad_5_the_turn_of_a_squad_about_one_axis_is_derived():
    """Every equivalent form of θ(t) = 2πt(1 − t) is right (sympy or text); each named slip gets its message."""
    t = sp.Symbol("t")
    t_real = part2.SQUAD_5["t"]
    assert part2.squad_5_turn().equals(2 * sp.pi * t_real * (1 - t_real))  # the core's squad, read off
    for answer in (2 * sp.pi * t * (1 - t), sp.pi * 2 * t * (1 - t), "2*pi*t - 2*pi*t**2", sp.Symbol("t", real=True) * 2 * sp.pi
                   - 2 * sp.pi * sp.Symbol("t", positive=True) ** 2):
        assert check("squad-5", answer).correct, answer
    assert "twice it" in check("squad-5", sp.pi * t * (1 - t)).message
    assert "outer weight 2t(1 − t) alone" in check("squad-5", 2 * t * (1 - t)).message
    assert "other way round" in check("squad-5", sp.pi * (1 - 2 * t * (1 - t))).message
    assert "steady rate" in check("squad-5", sp.pi * t).message
    assert not check("squad-5", 4 * t).correct


def test_comparison_5_the_trace_of_a_rotation_matrix_is_derived():
    theta = sp.Symbol("theta")
    for answer in (1 + 2 * sp.cos(theta), 4 * sp.cos(theta / 2) ** 2 - 1, "3 - 4*sin(theta/2)**2",
                   1 + 2 * (sp.cos(theta / 2) ** 2 - sp.sin(theta / 2) ** 2)):
        assert check("comparison-5", answer).correct, answer
    assert "subtract the 1" in check("comparison-5", 4 * sp.cos(theta / 2) ** 2).message
    assert "s = cos(θ/2)" in check("comparison-5", 4 * sp.cos(theta) ** 2 - 1).message
    assert "turns by θ itself" in check("comparison-5", 1 + 2 * sp.cos(theta / 2)).message
    assert "identity" in check("comparison-5", 3).message
    # the trace is the same about every axis: the checker's turn about z stands for all of them
    axis = np.array(sp.symbols("a b c", real=True), dtype=object)
    assert sp.simplify(to_matrix(from_axis_angle(axis, theta)).trace() - (1 + 2 * sp.cos(theta))) == 0

