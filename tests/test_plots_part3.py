"""Tests for Part III's figures and sliders (quatbook.plots.hypersphere, chapter 9): every live slider at
its extremes, every kernel-free slider step by step, and the pictures' landmarks where the core puts them."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from quatbook import from_axis_angle, stereographic_projection  # noqa: E402
from quatbook.plots import hypersphere  # noqa: E402
from quatbook.plots.interpolation import SLERP_Q2  # noqa: E402
from quatbook.plots.style import phone_problems  # noqa: E402
from test_plots_part2 import check_kernel_free_figure, plotted_numbers, steps_of  # noqa: E402


@pytest.mark.parametrize("name", list(hypersphere.SLIDERS))
def test_every_live_slider_at_its_extremes(name):
    slider = hypersphere.SLIDERS[name]
    assert slider.name == name
    for values in slider.extremes():
        fig = plt.figure(figsize=(8, 5))
        slider.draw(fig, **values)
        slider.draw(fig, **values)  # a second move on the same figure, as the widget makes
        numbers, texts = plotted_numbers(fig)
        plt.close(fig)
        assert numbers, f"{name} drew nothing at {values}"
        assert all(np.all(np.isfinite(a)) for a in numbers), f"{name} plotted NaN or inf at {values}"
        assert not any("nan" in text.lower().split() for text in texts), f"{name} shows NaN at {values}"


FIGURES = {
    "double-cover": (hypersphere.double_cover_figure, 721, "0°", "720°"),
    "slerp-on-s3": (hypersphere.slerp_on_s3_figure, 101, "0.00", "1.00"),
    "squad-on-s3": (hypersphere.squad_on_s3_figure, 401, "0.00", "4.00"),
    "fibre": (hypersphere.fibre_figure, 181, "0°", "180°"),
}


@pytest.mark.parametrize("name", FIGURES)
def test_kernel_free_figures(name):
    check_kernel_free_figure(name, *FIGURES[name])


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
    figure = hypersphere.double_cover_figure()
    step = steps_of(figure)[360]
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
    p = stereographic_projection(SLERP_Q2)
    assert np.allclose(stereographic_projection(end["long"]), p, atol=1e-12)
    assert np.allclose(stereographic_projection(end["short"]), -p / (p @ p), atol=1e-12)


def test_a_projected_rotation_lies_on_its_axis():
    q = from_axis_angle([1.0, 2.0, 2.0], 1.0)
    assert np.allclose(stereographic_projection(q), np.tan(0.25) * np.array([1, 2, 2]) / 3)


def test_the_circle_figure_is_readable_on_a_phone():
    fig = hypersphere.plot_circle_projection()
    assert phone_problems(fig) == []
    plt.close(fig)
