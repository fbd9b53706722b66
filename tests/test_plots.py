"""The figures and sliders of every chapter (quatbook.plots), run over the registry of the book's sliders.

* The layer: quatbook.plots.SLIDERS and HTML_SLIDERS gather every chapter module's sliders, and the
  presentation modules take the core only through its public names, and nothing private from one another.
* The live notebook sliders (SLIDERS): each drawn at its extremes (no exception, nothing NaN), and a
  figure reused from move to move shows what a fresh one shows.
* The kernel-free figures of the HTML book (HTML_SLIDERS): each built once per session with the book's
  steps and checked step by step (finite, the right steps, none coarser than 1° or 0.01, well under
  1 MB in its page); the structural tests use coarse figures (a few steps).
* The static figures: readable on a phone.
* Then each chapter's own pictures, by subject: the complex plane, quaternion algebra, rotations,
  interpolation, Euler angles, the 3-sphere.
"""

import ast
import re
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
from quatbook.plots import (CHAPTER_MODULES, HTML_SLIDERS, SLIDERS, algebra, euler, hypersphere,  # noqa: E402
                            interpolation, plane, rotation, scene)
from quatbook.plots.interactive import show  # noqa: E402
from quatbook.plots.style import phone_problems  # noqa: E402

#: Under pytest-xdist the module's tests run in one worker: the book's figures are built once (book_figure).
pytestmark = pytest.mark.xdist_group("plots")

#: What each kernel-free figure of the book holds: its number of steps, its first and last labels, and the
#: arguments that build a coarse version of it (a few steps) for the structural tests.
BOOK_STEPS = {
    "double-cover": (721, "0°", "720°", {"step_degrees": 30}),
    "slerp-on-s3": (101, "0.00", "1.00", {"steps": 11}),
    "squad-on-s3": (401, "0.00", "4.00", {"steps": 9}),
    "fibre": (181, "0°", "180°", {"step_degrees": 10}),
}

#: The most one figure may add to its page in the HTML book (its controls, readouts and step data).
FIGURE_HTML_BYTES = 250_000


@pytest.fixture(scope="session")
def book_figure():
    """``book_figure(name)``: the kernel-free figure of HTML_SLIDERS[name] with the book's steps, built once
    per session on first use (the 12 take some seconds). Every test that asks shares it: read it, never change it."""
    built = {}

    def figure(name):
        if name not in built:
            built[name] = HTML_SLIDERS[name]()
        return built[name]

    return figure


def coarse_figure(name):
    """The kernel-free figure of HTML_SLIDERS[name] with a few steps (BOOK_STEPS), for the structural tests."""
    return HTML_SLIDERS[name](**BOOK_STEPS[name][3])


def steps_of(figure):
    return figure.layout.sliders[0].steps


def new_figure(figsize=(8, 5)) -> Figure:
    """A matplotlib figure drawn by Agg, outside pyplot: the kind live_widget draws each move into."""
    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    return fig


NAN_WORD = re.compile(r"\bnan\b", re.I)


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


def _pixels(fig):
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba(), dtype=int)


# =================================================================== the registry and the layer
def test_the_registry_gathers_every_chapter_modules_sliders_once():
    assert len(SLIDERS) == sum(len(module.SLIDERS) for module in CHAPTER_MODULES), "a slider name is used twice"
    assert len(HTML_SLIDERS) == sum(len(module.HTML_SLIDERS) for module in CHAPTER_MODULES), "a figure name is used twice"
    assert all(slider.name == name for name, slider in SLIDERS.items())
    assert set(BOOK_STEPS) == set(HTML_SLIDERS), "BOOK_STEPS says what each registered figure holds"


def test_every_live_slider_has_a_kernel_free_twin():
    """DESIGN.md: each notebook slider needs a counterpart that works in the browser alone."""
    assert set(SLIDERS) <= set(HTML_SLIDERS), set(SLIDERS) - set(HTML_SLIDERS)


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
    from .explorable import explorable_html
    return q._c
'''
    problems = layer_problems(source, "quatbook.plots.example")
    assert len(problems) == 7, problems
    for expected in ("quatbook._kinds is the core's inside", "quatbook.quaternion is the core's inside",
                     "_kinds is not a public name of quatbook", "_scene is private to quatbook.plots.rotation",
                     "quatbook.plots.explorable is imported inside a function", "._c is the core's own"):
        assert any(expected in p for p in problems), (expected, problems)


# =================================================================== live notebook sliders
SLIDER_NAMES = list(SLIDERS)


@pytest.mark.parametrize("name", SLIDER_NAMES)
def test_slider_controls_are_well_formed(name):
    for arg, (lo, hi, step, initial) in SLIDERS[name].controls.items():
        assert lo < hi and step > 0 and lo <= initial <= hi, arg


@pytest.mark.parametrize("name", SLIDER_NAMES)
def test_every_live_slider_is_finite_at_its_extremes(name):
    slider = SLIDERS[name]
    for values in slider.extremes():
        fig = new_figure()
        slider.draw(fig, **values)
        numbers, texts = plotted_numbers(fig)
        assert numbers, f"{name} drew nothing at {values}"
        for array in numbers:
            assert np.all(np.isfinite(array)), f"{name} plotted NaN or inf at {values}"
        assert not any(NAN_WORD.search(text) for text in texts), f"{name} shows NaN at {values}"


#: Moves worth making beyond the extremes, by slider (the zero axis of the explorables is refused by
#: their own validation: tests/test_explorable_widgets.py).
EXTRA_MOVES: dict = {}


@pytest.mark.parametrize("name", SLIDER_NAMES)
def test_a_reused_figure_shows_what_a_fresh_one_shows(name):
    """live_widget draws every move into the same figure: the picture must not depend on the moves before."""
    slider = SLIDERS[name]
    reused = new_figure()
    reused.add_subplot().plot([0, 1])  # something else in the figure first: the draw function must replace it
    axes = None
    moves = slider.extremes() + [dict(slider.start(), **extra) for extra in EXTRA_MOVES.get(name, [])]
    for values in moves:
        slider.draw(reused, **values)
        fresh = new_figure()
        slider.draw(fresh, **values)
        differing = (np.abs(_pixels(reused) - _pixels(fresh)).max(axis=-1) > 40).mean()
        assert differing < 1e-3, f"{name} at {values}: {differing:.2%} of the pixels differ from a fresh figure"
        axes = axes or list(reused.axes)
        assert reused.axes == axes, f"{name} built new axes instead of reusing them"


# =================================================================== kernel-free figures
FIGURE_NAMES = list(HTML_SLIDERS)


def shown_text(figure_html: str) -> str:
    """A figure's HTML without its packed step data (base64, in which "NaN" may occur by chance; the data
    themselves cannot hold NaN: quatbook.plots.explorable.pack_spec refuses it)."""
    return re.sub(r'<script type="text/plain" class="quatbook-spec"[^>]*>[^<]*</script>', "", figure_html)


@pytest.mark.parametrize("name", FIGURE_NAMES)
def test_the_book_figure_has_every_step_finite_and_fine_and_fits_its_page(name, book_figure):
    """n steps from the first label to the last, none coarser than 1° (or 0.01), all finite, and the figure adds
    less than FIGURE_HTML_BYTES to its page."""
    n_steps, first, last, _coarse = BOOK_STEPS[name]
    figure = book_figure(name)
    steps = steps_of(figure)
    assert len(steps) == n_steps
    assert steps[0].label == first and steps[-1].label == last
    for step in steps:
        for key in ("x", "y", "z"):
            for values in step.args[0].get(key, []):
                if values is not None:
                    assert np.all(np.isfinite(np.asarray(values, dtype=float))), (step.label, key)
    values = np.array([float(step.label.rstrip("°")) for step in steps])
    fine_enough = 1.0 if first.endswith("°") else 0.01  # issue 12: no coarser than 1°, or 0.01 in t or u
    assert np.all(np.diff(values) <= fine_enough + 1e-12), f"{name}: steps of {np.diff(values).max()}"
    html = show(figure)._repr_html_()
    assert len(html.encode()) < FIGURE_HTML_BYTES, f"{name}: {len(html.encode())} bytes in the page"
    assert "NaN" not in shown_text(html)


@pytest.mark.parametrize("name", FIGURE_NAMES)
def test_each_step_moves_something_and_keeps_the_traces(name):
    """A coarse figure: every step restyles one list per trace, and the first move of the slider changes the figure."""
    figure = coarse_figure(name)
    steps = steps_of(figure)
    assert 3 <= len(steps) <= 40
    for step in steps:
        restyle = step.args[0]
        assert restyle and all(len(values) == len(figure.data) for values in restyle.values()), step.label
    assert any(steps[0].args[0][key] != steps[1].args[0][key] for key in steps[0].args[0])


# =================================================================== static figures
STATIC_FIGURES = [plane.operations_figure, plane.powers_of_i_figure, plane.quarter_turns_figure,
                  algebra.multiplication_table_figure, algebra.cycle_figure, interpolation.plot_speed_comparison,
                  interpolation.plot_angular_velocity, hypersphere.plot_circle_projection]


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


def test_object_traces_follow_the_quaternion():
    q = from_axis_angle([0, 0, 1], np.pi / 2)
    box, fin = scene.object_vertices(q)
    assert np.allclose(box, q.rotate(scene.object_vertices(ONE)[0]))
    mesh, outline = scene.object_traces(q)
    assert mesh["type"] == "mesh3d" and np.allclose(mesh["x"], box[:, 0]) and len(mesh["i"]) == 12
    assert np.allclose(outline["x"][:3], fin[:, 0])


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


def test_the_double_cover_readout_names_infinity_at_360_degrees():
    step = steps_of(coarse_figure("double-cover"))[12]  # 30° apart
    assert step.label == "360°"
    texts = [t for t in step.args[0]["text"] if t]
    assert any("at infinity" in str(t) for t in texts), texts


@pytest.mark.parametrize("beta", [0.0, 0.5, 1.0, 10.0, 60.0, 90.0, 179.0, 180.0])
def test_each_fibre_is_drawn_as_one_unbroken_curve(beta):
    """The clipped picture of a fibre has no jump: no step between neighbours longer than a few samples' worth."""
    curve = hypersphere.fibre(hypersphere.direction(beta))
    assert len(curve) > 20 and np.all(np.linalg.norm(curve, axis=1) <= hypersphere.SHOWN + 1e-12)
    jumps = np.linalg.norm(np.diff(curve, axis=0), axis=1)
    assert jumps.max() < 0.5, (beta, jumps.max())


def test_the_fibres_at_the_two_ends_are_the_z_axis_and_the_unit_circle():
    """w = z: the rotations about z, whose projection is the z axis. w = −z: the half turns about axes in the xy plane."""
    line = hypersphere.fibre(hypersphere.direction(0.0))
    assert np.allclose(line[:, :2], 0, atol=1e-12)
    assert line[:, 2].min() < -0.9 * hypersphere.SHOWN and line[:, 2].max() > 0.9 * hypersphere.SHOWN
    circle = hypersphere.fibre(hypersphere.direction(180.0))
    assert np.allclose(circle[:, 2], 0, atol=1e-12) and np.allclose(np.linalg.norm(circle, axis=1), 1, atol=1e-12)


def test_slerp_on_s3_ends_at_antipodes():
    """At t = 1 the long way is at q₂ and the short way at −q₂: in projection, p and −p/|p|²."""
    end = hypersphere.slerp_ways_on_s3(1.0)
    p = stereographic_projection(interpolation.SLERP_Q2)
    assert np.allclose(stereographic_projection(end["long"]), p, atol=1e-12)
    assert np.allclose(stereographic_projection(end["short"]), -p / (p @ p), atol=1e-12)


def test_a_projected_rotation_lies_on_its_axis():
    q = from_axis_angle([1.0, 2.0, 2.0], 1.0)
    assert np.allclose(stereographic_projection(q), np.tan(0.25) * np.array([1, 2, 2]) / 3)
