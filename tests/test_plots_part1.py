"""Tests for the Part I drawings and sliders (quatbook.plots.plane and quatbook.plots.algebra)."""

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from matplotlib.figure import Figure

from quatbook import I, J, K, ONE, Quaternion
from quatbook import complex_plane as cp
from quatbook.plots import algebra, plane

ALL_SLIDERS = [(module, name) for module in (plane, algebra) for name in module.SLIDERS]


def _plotted_arrays(fig):
    """Every x/y array drawn in a matplotlib figure (lines and patches)."""
    arrays = []
    for ax in fig.axes:
        for line in ax.get_lines():
            arrays += [np.asarray(line.get_xdata(), dtype=float), np.asarray(line.get_ydata(), dtype=float)]
        for patch in ax.patches:
            arrays.append(np.asarray(patch.get_path().vertices, dtype=float))
        for text in ax.texts:
            assert "nan" not in text.get_text().lower()
    for text in fig.texts:
        assert "nan" not in text.get_text().lower()
    return arrays


@pytest.mark.parametrize("module, name", ALL_SLIDERS)
def test_every_live_slider_is_finite_at_its_extremes(module, name):
    slider = module.SLIDERS[name]
    assert slider.name == name
    for values in slider.extremes():
        fig = Figure()
        slider.draw(fig, **values)
        arrays = _plotted_arrays(fig)
        assert arrays, f"{name} drew nothing at {values}"
        for array in arrays:
            assert np.all(np.isfinite(array)), f"{name} plotted NaN or inf at {values}"


@pytest.mark.parametrize("module, name", ALL_SLIDERS)
def test_slider_controls_are_well_formed(module, name):
    for arg, (lo, hi, step, initial) in module.SLIDERS[name].controls.items():
        assert lo < hi and step > 0 and lo <= initial <= hi, arg


def test_rotor_state_matches_the_core_and_closes_at_360():
    at0, at90, at360 = plane.rotor_state(0), plane.rotor_state(90), plane.rotor_state(360)
    assert np.allclose(complex(*at90["q"]), 1j)
    assert np.allclose(complex(*at90["p_rotated"]), complex(*cp.multiply(plane.P, cp.I_UNIT)))
    assert np.allclose(complex(*at360["p_rotated"]), complex(*at0["p_rotated"]))
    assert np.allclose(at360["flag"].re, plane.FLAG.re) and np.allclose(at360["flag"].im, plane.FLAG.im)
    # a rotation keeps every distance to the origin
    assert np.allclose(np.hypot(*at90["flag"]), np.hypot(*plane.FLAG))


def test_rotor_readout_has_no_negative_zero():
    assert "-0.000" not in plane.rotor_readout(plane.rotor_state(180))
    assert "nan" not in plane.rotor_readout(plane.rotor_state(360)).lower()


def test_rotor_state_rejects_non_finite_angles():
    with pytest.raises(ValueError):
        plane.rotor_state(float("nan"))


def _slider_step_values(fig):
    steps = fig.layout.sliders[0].steps
    return steps, [np.asarray(v, dtype=float) for step in steps for key in ("x", "y")
                   for v in step.args[0].get(key, []) if v is not None and _numeric(v)]


def _numeric(v):
    try:
        np.asarray(v, dtype=float)
    except (TypeError, ValueError):
        return False
    return True


def test_rotor_slider_figure_spans_0_to_360_and_is_finite():
    fig = plane.rotor_slider_figure(step_degrees=5)
    steps, arrays = _slider_step_values(fig)
    assert len(steps) == 73
    assert steps[0].label == "0°" and steps[-1].label == "360°"
    assert all(np.all(np.isfinite(a)) for a in arrays)
    # the rotated point moves: the 90° step differs from the 0° step
    assert steps[0].args[0]["x"] != steps[18].args[0]["x"]
    assert len(fig.to_json()) < 1_000_000


def test_slider_figures_reject_bad_steps():
    with pytest.raises(ValueError):
        plane.rotor_slider_figure(step_degrees=0)
    with pytest.raises(ValueError):
        algebra.product_order_figure(step_degrees=-5)


def test_product_order_state_commutator_is_twice_the_cross_product():
    for alpha, beta, gamma in [(60, 45, 90), (30, 200, 45), (0, 0, 0), (360, 360, 180)]:
        state = algebra.product_order_state(alpha, beta, gamma)
        p, q = state["p"], state["q"]
        expected = 2 * np.cross(p.vector, q.vector)
        assert np.allclose(state["difference"].as_array(), [0, *expected])
        a, b, g = np.radians([alpha, beta, gamma])
        assert np.isclose(state["difference"].z, 2 * np.sin(a) * np.sin(b) * np.sin(g))
        assert np.isclose(p.norm(), 1) and np.isclose(q.norm(), 1)


def test_product_order_figure_is_finite_and_has_one_group_per_preset():
    fig = algebra.product_order_figure(step_degrees=5)
    steps, arrays = _slider_step_values(fig)
    assert len(steps) == 73
    assert all(np.all(np.isfinite(a)) for a in arrays)
    assert len(fig.data) == 3 * len(algebra.P_PRESETS)
    buttons = fig.layout.updatemenus[0].buttons
    assert len(buttons) == len(algebra.P_PRESETS)
    for n, button in enumerate(buttons):
        visible = button.args[0]["visible"]
        assert sum(visible) == 3 and all(visible[3 * n: 3 * n + 3])
    assert len(fig.to_json()) < 1_000_000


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


def test_quarter_turns_walk_back_to_p():
    walk = plane.quarter_turns(cp.ComplexNumber(2, 1), 4)
    assert [complex(*z) for z in walk] == [2 + 1j, -1 + 2j, -2 - 1j, 1 - 2j, 2 + 1j]


def test_format_complex():
    assert [plane.format_complex(z) for z in [(2, 1), (-1, 2), (-2, -1), (1, -2), (0, 1), (0, -1), (0, 0), (-0.0, 0)]] == [
        "2 + i", "−1 + 2i", "−2 − i", "1 − 2i", "i", "−i", "0", "0"]


def test_static_figures_build_and_validate():
    for fig in (plane.operations_figure(), plane.powers_of_i_figure(-8, 8), plane.quarter_turns_figure(),
                algebra.multiplication_table_figure(), algebra.cycle_figure()):
        assert isinstance(fig, Figure) and fig.axes
        for array in _plotted_arrays(fig):
            assert np.all(np.isfinite(array))
    with pytest.raises(ValueError):
        plane.powers_of_i_figure(3, 1)


@pytest.mark.parametrize("draw", [plane.operations_figure, plane.powers_of_i_figure, plane.quarter_turns_figure,
                                  algebra.multiplication_table_figure, algebra.cycle_figure], ids=lambda f: f.__name__)
def test_static_figures_fit_a_phone(draw):
    """At most 4.5 in wide with no text under 9 pt: readable when a phone shrinks it to its column."""
    from quatbook.plots.style import phone_problems

    assert phone_problems(draw()) == []


def _pixels(fig):
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba(), dtype=int)


@pytest.mark.parametrize("module, name", ALL_SLIDERS)
def test_a_reused_figure_shows_what_a_fresh_one_shows(module, name):
    """live_widget draws every move into the same figure: the picture must not depend on the moves before."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    slider = module.SLIDERS[name]
    reused = Figure(figsize=(7, 5.5))
    FigureCanvasAgg(reused)
    reused.add_subplot().plot([0, 1])  # something else in the figure first: the draw function must replace it
    axes = None
    for values in slider.extremes()[:10]:
        slider.draw(reused, **values)
        fresh = Figure(figsize=(7, 5.5))
        FigureCanvasAgg(fresh)
        slider.draw(fresh, **values)
        differing = (np.abs(_pixels(reused) - _pixels(fresh)).max(axis=-1) > 40).mean()
        assert differing < 1e-3, f"{name} at {values}: {differing:.2%} of the pixels differ from a fresh figure"
        axes = axes or list(reused.axes)
        assert reused.axes == axes, f"{name} built new axes instead of reusing them"
