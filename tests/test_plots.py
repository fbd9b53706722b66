"""The static figures of every chapter (quatbook.plots), and what the chapters' tables and explorables measure.

* The layer: the presentation modules take the core only through its public names, and nothing
  private from one another.
* The static figures: finite, and readable on a phone.
* Then each chapter's own pictures, by subject: the complex plane, quaternion algebra, rotations,
  interpolation, Euler angles, the 3-sphere.
"""

import ast
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

import quatbook  # noqa: E402
import quatbook.plots  # noqa: E402
from quatbook import ONE, I, J, K, Quaternion, from_axis_angle, from_euler, slerp, stereographic_projection  # noqa: E402
from quatbook import complex_plane as cp  # noqa: E402
from quatbook.plots import algebra, euler, hypersphere, interpolation, kinematics, plane, rotation, scene  # noqa: E402
from quatbook.plots.style import phone_problems  # noqa: E402

def new_figure(figsize=(8, 5)) -> Figure:
    """A matplotlib figure drawn by Agg, outside pyplot."""
    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    return fig


def plotted_numbers(fig):
    """Every number a matplotlib figure draws (lines 2D and 3D, collections, patches) and every text it shows."""
    numbers, texts = [], []
    for ax in fig.axes:
        for line in ax.get_lines():
            data = line.get_data_3d() if hasattr(line, "get_data_3d") else line.get_data()
            numbers.extend(np.asarray(d, dtype=float).ravel() for d in data)
        for collection in ax.collections:
            for attribute in ("_vec", "_offsets3d"):
                if hasattr(collection, attribute):
                    value = getattr(collection, attribute)
                    numbers.extend(np.asarray(v, dtype=float).ravel() for v in (value if isinstance(value, tuple) else [value]))
            if hasattr(collection, "get_offsets"):
                numbers.append(np.asarray(collection.get_offsets(), dtype=float).ravel())
        numbers.extend(np.asarray(patch.get_path().vertices, dtype=float).ravel() for patch in ax.patches)
        texts += [t.get_text() for t in ax.texts] + [ax.get_title()]
    texts += [t.get_text() for t in fig.texts]
    if fig._suptitle is not None:
        texts.append(fig._suptitle.get_text())
    return numbers, texts


# =================================================================== the layer
#: The attributes of the core's objects that are its own business.
CORE_PRIVATE_ATTRIBUTES = {"_c", "_kind", "_make"}


def layer_problems(source: str, module: str) -> list[str]:
    """What breaks the presentation layer's rules in one module's source (``module`` is its dotted name).

    It takes core names only from ``quatbook`` itself, and only names of ``quatbook.__all__``; it
    imports no private name from another module; its imports from quatbook sit at the top of the module
    (an import inside a function hides an arrow, and can hide an import circle); and it touches no
    private attribute of the core's objects.
    """
    package = module.rsplit(".", 1)[0] if not module.endswith("__init__") else module.removesuffix(".__init__")
    problems = []
    tree = ast.parse(source)
    top_level = {id(node) for node in tree.body}
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and node.attr in CORE_PRIVATE_ATTRIBUTES:
            problems.append(f"line {node.lineno}: .{node.attr} is the core's own")
        if not isinstance(node, (ast.Import, ast.ImportFrom)):
            continue
        if isinstance(node, ast.Import):
            targets = [(alias.name, None) for alias in node.names]
        else:
            base = package.split(".")[: len(package.split(".")) - node.level + 1] if node.level else []
            source_module = ".".join(base + ([node.module] if node.module else []))
            targets = [(source_module, alias.name) for alias in node.names]
        for imported, name in targets:
            if not (imported == "quatbook" or imported.startswith("quatbook.")):
                continue
            if id(node) not in top_level:
                problems.append(f"line {node.lineno}: {imported} is imported inside a function")
            in_plots = imported == "quatbook.plots" or imported.startswith("quatbook.plots.")
            if not in_plots and imported != "quatbook":
                problems.append(f"line {node.lineno}: {imported} is the core's inside: import from quatbook")
            if imported == "quatbook" and name is not None and name not in quatbook.__all__:
                problems.append(f"line {node.lineno}: {name} is not a public name of quatbook")
            if name is not None and name.startswith("_"):
                problems.append(f"line {node.lineno}: {name} is private to {imported}")
    return problems


@pytest.mark.parametrize("path", sorted(Path(quatbook.plots.__file__).parent.glob("*.py")), ids=lambda p: p.name)
def test_the_presentation_layer_uses_public_names_only(path):
    module = f"quatbook.plots.{path.stem}"
    assert layer_problems(path.read_text(encoding="utf-8"), module) == []


def test_the_layer_check_finds_each_kind_of_breach():
    source = '''
from quatbook._kinds import arguments
from ..quaternion import Quaternion
from quatbook import _kinds
from .rotation import _scene
from quatbook import Quaternion, from_axis_angle

def f(q):
    from .scene import object_vertices
    return q._c
'''
    problems = layer_problems(source, "quatbook.plots.example")
    assert len(problems) == 7, problems
    for expected in ("quatbook._kinds is the core's inside", "quatbook.quaternion is the core's inside",
                     "_kinds is not a public name of quatbook", "_scene is private to quatbook.plots.rotation",
                     "quatbook.plots.scene is imported inside a function", "._c is the core's own"):
        assert any(expected in p for p in problems), (expected, problems)


# =================================================================== static figures
STATIC_FIGURES = [plane.operations_figure, plane.powers_of_i_figure, plane.quarter_turns_figure,
                  algebra.multiplication_table_figure, algebra.cycle_figure, interpolation.plot_speed_comparison,
                  interpolation.plot_angular_velocity, hypersphere.plot_circle_projection,
                  kinematics.plot_integrators, kinematics.plot_gyroscope]


@pytest.mark.parametrize("draw", STATIC_FIGURES, ids=lambda f: f"{f.__module__.rsplit('.', 1)[-1]}.{f.__name__}")
def test_static_figures_are_finite_and_fit_a_phone(draw):
    """Finite data, at most 4.5 in wide and no text under 9 pt: readable when a phone shrinks it to its column."""
    fig = draw()
    try:
        assert fig.axes and all(np.all(np.isfinite(a)) for a in plotted_numbers(fig)[0])
        assert phone_problems(fig) == []
    finally:
        plt.close(fig)


def test_phone_problems_names_a_wide_figure_and_its_small_text():
    fig = new_figure((9, 3))
    fig.subplots().set_title("tiny", fontsize=7)
    problems = phone_problems(fig)
    assert any("in wide as saved" in p for p in problems) and any("'tiny' is 7 pt" in p for p in problems), problems


# =================================================================== the complex plane (chapters 1-3)
def test_quarter_turns_walk_back_to_p():
    walk = plane.quarter_turns(cp.ComplexNumber(2, 1), 4)
    assert [complex(*z) for z in walk] == [2 + 1j, -1 + 2j, -2 - 1j, 1 - 2j, 2 + 1j]


def test_format_complex():
    assert [plane.format_complex(z) for z in [(2, 1), (-1, 2), (-2, -1), (1, -2), (0, 1), (0, -1), (0, 0), (-0.0, 0)]] == [
        "2 + i", "−1 + 2i", "−2 − i", "1 − 2i", "i", "−i", "0", "0"]


def test_powers_of_i_figure_refuses_an_empty_range():
    with pytest.raises(ValueError):
        plane.powers_of_i_figure(3, 1)


# =================================================================== quaternion algebra (chapter 4)
def test_polar_quaternion_is_unit_and_validates_its_axis():
    q = algebra.polar_quaternion(0.3, [0, 0, 5])
    assert np.isclose(q.norm(), 1) and np.allclose(q.vector, [0, 0, np.sin(0.3)])
    with pytest.raises(ValueError):
        algebra.polar_quaternion(0.3, [0, 0, 0])
    with pytest.raises(ValueError):
        algebra.polar_quaternion(0.3, [1, 0])


def test_units_table_is_hamiltons():
    assert algebra.units_table() == [
        ["1", "i", "j", "k"],
        ["i", "−1", "k", "−j"],
        ["j", "−k", "−1", "i"],
        ["k", "j", "−i", "−1"],
    ]
    with pytest.raises(ValueError):
        algebra.unit_name(Quaternion(1, 1, 0, 0))


def test_unit_name_reads_signs():
    assert algebra.unit_name(-K) == "−k" and algebra.unit_name(ONE) == "1" and algebra.unit_name(I * J) == "k"
    assert algebra.unit_name(J * I) == "−k"


# =================================================================== rotations (chapter 5)
def test_half_angle_comparison_reproduces_the_article_at_45_degrees():
    d = rotation.half_angle_comparison(45.0)
    assert d["qp_real"] == pytest.approx(-1.0)            # eq. 83
    assert d["qp_length"] == pytest.approx(np.sqrt(3))    # eq. 83
    assert d["qp_norm"] == pytest.approx(2.0)             # |qp| = |q||p|
    assert d["sandwich_real"] == pytest.approx(0.0, abs=1e-12)   # eq. 86
    assert d["sandwich_length"] == pytest.approx(2.0)     # eq. 87
    assert d["sandwich_turned"] == pytest.approx(90.0)    # twice 45°
    assert d["qp_turned"] == pytest.approx(45.0)          # the perpendicular part turns by θ
    assert d["sandwich_along"] == pytest.approx(np.sqrt(2))
    assert d["qp_along"] == pytest.approx(1.0)            # cos 45° · √2


@pytest.mark.parametrize("theta", [0.0, 30.0, 90.0, 180.0, 270.0, 360.0])
def test_sandwich_always_turns_twice_the_angle(theta):
    d = rotation.half_angle_comparison(theta)
    assert d["sandwich_length"] == pytest.approx(2.0)
    expected = (2 * theta) % 360.0
    assert min(abs(d["sandwich_turned"] - expected), 360 - abs(d["sandwich_turned"] - expected)) < 1e-6


def test_turned_about_range_and_degenerate_input():
    assert rotation.turned_about([0, 0, 1], [1, 0, 0], [0, 1, 0]) == pytest.approx(90.0)
    assert rotation.turned_about([0, 0, 1], [1, 0, 0], [0, -1, 0]) == pytest.approx(270.0)
    assert rotation.turned_about([0, 0, 1], [0, 0, 1], [1, 0, 0]) == 0.0   # along the axis: no turn defined
    for angle in np.linspace(0, 2 * np.pi, 13):
        turned = rotation.turned_about([1, 1, 0], [1, 0, 0], from_axis_angle([1, 1, 0], angle).rotate([1, 0, 0]))
        assert 0.0 <= turned < 360.0


def test_the_object_turns_with_the_quaternion():
    q = from_axis_angle([0, 0, 1], np.pi / 2)
    box, fin = scene.object_vertices(q)
    assert np.allclose(box, q.rotate(scene.object_vertices(ONE)[0])) and np.allclose(fin, q.rotate(scene.FIN))


# =================================================================== interpolation (chapters 6-7)
def test_slerp_ways_short_and_long():
    start, middle, end = (interpolation.slerp_ways(t) for t in (0.0, 0.5, 1.0))
    assert start["short_turned"] == pytest.approx(0.0, abs=1e-6) and start["long_turned"] == pytest.approx(0.0, abs=1e-6)
    assert middle["short_turned"] == pytest.approx(45.0) and middle["long_turned"] == pytest.approx(135.0)
    assert end["short_turned"] == pytest.approx(90.0) and end["long_turned"] == pytest.approx(270.0)
    assert start["dot"] < 0
    # both ends are the same orientation, reached two ways
    assert abs(float(end["short"].dot(end["long"]))) == pytest.approx(1.0)
    assert np.allclose(slerp(end["short"], end["short"], 0.5).as_array(), end["short"].as_array())


def test_speed_comparison_slerp_constant_nlerp_not():
    data = interpolation.speed_comparison()
    slerp_speed = data["speed"]["slerp"]
    nlerp_speed = data["speed"]["nlerp"]
    assert np.ptp(slerp_speed) < 1e-6 * slerp_speed.mean()
    assert nlerp_speed.max() > 1.1 * nlerp_speed.min()
    assert data["lerp_norm"].min() < 0.8 and data["lerp_norm"].max() == pytest.approx(1.0)


def test_squad_comparison_velocity_continuous_at_keys_and_slerp_jumps():
    data = interpolation.squad_comparison(samples=801)
    u_mid = data["u_mid"]
    for key in (1, 2, 3):
        before, after = np.searchsorted(u_mid, key) - 1, np.searchsorted(u_mid, key)
        squad_jump = np.linalg.norm(data["squad_omega"][after] - data["squad_omega"][before])
        slerp_jump = np.linalg.norm(data["slerp_omega"][after] - data["slerp_omega"][before])
        assert slerp_jump > 20 * squad_jump


def test_squad_keys_are_sign_consistent():
    keys = interpolation.squad_keys().as_array()
    assert np.all(np.einsum("ij,ij->i", keys[:-1], keys[1:]) >= 0)


# =================================================================== Euler angles (chapter 8)
@pytest.mark.parametrize("pitch", [-90.0, 90.0])
def test_gimbal_lock_detected_and_angles_recovered(pitch):
    d = euler.gimbal_axes(30.0, pitch, 40.0)
    assert d["locked"] and d["axes_angle"] == pytest.approx(0.0, abs=1e-6)
    recovered = from_euler(*np.radians(d["recovered"]))
    assert abs(float(recovered.dot(d["q"]))) == pytest.approx(1.0)


def test_gimbal_free_case():
    d = euler.gimbal_axes(30.0, 0.0, 40.0)
    assert not d["locked"] and d["axes_angle"] == pytest.approx(90.0)
    assert d["recovered"] == pytest.approx((30.0, 0.0, 40.0))


# =================================================================== the 3-sphere (chapter 9)
def test_the_double_cover_passes_its_landmarks():
    """0° at the origin, 180° on the unit sphere at +z, 360° at infinity (drawn on the edge), 540° at −z, 720° home."""
    expected = {0: [0, 0, 0], 180: [0, 0, 1], 540: [0, 0, -1], 720: [0, 0, 0]}
    for degrees, point in expected.items():
        state = hypersphere.double_cover_state(degrees)
        assert np.allclose(state["shown"], point, atol=1e-12), (degrees, state["shown"])
    pole = hypersphere.double_cover_state(360)
    assert pole["distance"] == np.inf and np.allclose(pole["shown"], [0, 0, hypersphere.SHOWN])
    assert "at infinity" in hypersphere.distance_text(pole["distance"])
    for degrees in (359, 361):  # just either side: far out, drawn on the edge, on opposite ends of the axis
        state = hypersphere.double_cover_state(degrees)
        assert state["distance"] > 200 and np.linalg.norm(state["shown"]) == pytest.approx(hypersphere.SHOWN)
    assert hypersphere.double_cover_state(359)["shown"][2] > 0 > hypersphere.double_cover_state(361)["shown"][2]


def test_a_projected_rotation_lies_on_its_axis():
    q = from_axis_angle([1.0, 2.0, 2.0], 1.0)
    assert np.allclose(stereographic_projection(q), np.tan(0.25) * np.array([1, 2, 2]) / 3)
