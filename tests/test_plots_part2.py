"""Tests for Part II's figures and sliders: quatbook.plots.rotation, .interpolation and .euler.

Every live slider is drawn at every combination of its extremes (no exception, nothing NaN), and
every kernel-free plotly slider is checked step by step: finite data, the right number of steps,
end values included, and a page weight well under 1 MB.
"""

import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from quatbook import Quaternion, from_axis_angle, from_euler, slerp  # noqa: E402
from quatbook.plots import euler, interpolation, rotation, scene  # noqa: E402

ALL_SLIDERS = [(module.__name__.split(".")[-1], name, slider)
               for module in (rotation, interpolation, euler) for name, slider in module.SLIDERS.items()]


def plotted_numbers(fig):
    """Every number a matplotlib figure draws: line data (2D and 3D), collections and texts with 'nan'."""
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
        texts += [t.get_text() for t in ax.texts] + [ax.get_title()]
    texts += [t.get_text() for t in fig.texts]
    if fig._suptitle is not None:
        texts.append(fig._suptitle.get_text())
    return numbers, texts


@pytest.mark.parametrize("module, name, slider", ALL_SLIDERS, ids=[f"{m}:{n}" for m, n, _ in ALL_SLIDERS])
def test_every_live_slider_at_its_extremes(module, name, slider):
    assert slider.name == name
    for values in slider.extremes():
        for arg, (lo, hi, step, initial) in slider.controls.items():
            assert lo <= initial <= hi and step > 0
        fig = plt.figure(figsize=(8, 5))
        slider.draw(fig, **values)
        numbers, texts = plotted_numbers(fig)
        plt.close(fig)
        assert numbers, f"{name} drew nothing at {values}"
        for array in numbers:
            assert np.all(np.isfinite(array)), f"{name} plotted NaN or inf at {values}"
        assert not any("nan" in text.lower().split() for text in texts), f"{name} shows NaN at {values}"


def test_angle_sliders_run_from_0_to_360_degrees():
    assert rotation.SLIDERS["half-angle"].controls["theta"][:2] == (0.0, 360.0)
    assert rotation.SLIDERS["axis-angle"].controls["angle"][:2] == (0.0, 360.0)
    assert interpolation.SLIDERS["slerp"].controls["t"][:2] == (0.0, 1.0)
    assert euler.SLIDERS["gimbal"].controls["pitch"][:2] == (-90.0, 90.0)


def test_zero_axis_gives_a_message_not_a_crash():
    fig = plt.figure()
    rotation.draw_axis_angle(fig, angle=90.0, axis_x=0.0, axis_y=0.0, axis_z=0.0)
    numbers, texts = plotted_numbers(fig)
    plt.close(fig)
    assert any("no direction" in text for text in texts)
    assert all(np.all(np.isfinite(a)) for a in numbers)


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


def steps_of(figure):
    return figure.layout.sliders[0].steps


def finite_restyles(figure):
    for step in steps_of(figure):
        restyle = step.args[0]
        for key in ("x", "y", "z"):
            for values in restyle.get(key, []):
                if values is not None:
                    assert np.all(np.isfinite(np.asarray(values, dtype=float))), (step.label, key)


FIGURES = {
    "half-angle": (rotation.half_angle_figure, 361, "0°", "360°"),
    "axis-angle": (rotation.axis_angle_figure, 361, "0°", "360°"),
    "slerp": (interpolation.slerp_figure, 101, "0", "1"),
    "squad": (interpolation.squad_figure, 401, "0.00", "4.00"),
    "gimbal": (euler.gimbal_figure, 181, "-90°", "90°"),
    "same-motion": (euler.same_motion_figure, 91, "0°", "90°"),
}

#: The most one figure may add to its page in the HTML book (its controls, readouts and step data).
FIGURE_HTML_BYTES = 250_000


@pytest.mark.parametrize("name", FIGURES)
def test_kernel_free_figures(name):
    check_kernel_free_figure(name, *FIGURES[name])


def check_kernel_free_figure(name, build, n_steps, first, last):
    """The figure has n_steps steps from ``first`` to ``last``, none coarser than 1° (or 0.01), all finite,
    and adds less than FIGURE_HTML_BYTES to its page."""
    from quatbook.plots.interactive import show

    figure = build()
    steps = steps_of(figure)
    assert len(steps) == n_steps
    assert steps[0].label == first and steps[-1].label == last
    finite_restyles(figure)
    values = np.array([float(step.label.rstrip("°")) for step in steps])
    fine_enough = 1.0 if first.endswith("°") else 0.01  # issue 12: no coarser than 1°, or 0.01 in t or u
    assert np.all(np.diff(values) <= fine_enough + 1e-12), f"{name}: steps of {np.diff(values).max()}"
    html = show(figure)._repr_html_()
    assert len(html.encode()) < FIGURE_HTML_BYTES, f"{name}: {len(html.encode())} bytes in the page"
    assert "NaN" not in shown_text(html)


def shown_text(figure_html: str) -> str:
    """A figure's HTML without its packed step data (base64, in which "NaN" may occur by chance; the data
    themselves cannot hold NaN: quatbook.plots.explorable.pack_spec refuses it)."""
    return re.sub(r'<script type="text/plain" class="quatbook-spec"[^>]*>[^<]*</script>', "", figure_html)


def test_axis_angle_steps_hold_the_cores_box_for_every_axis():
    """Every step stores the box as the core turns it, all three coordinates, for each preset axis."""
    figure = rotation.axis_angle_figure()
    step = steps_of(figure)[90]
    per_axis = len(figure.data) // len(rotation.PRESET_AXES)
    for a, axis in enumerate(rotation.PRESET_AXES.values()):
        box, _fin = scene.object_vertices(from_axis_angle(axis, np.radians(90.0)))
        stored = np.array([step.args[0][key][a * per_axis] for key in ("x", "y", "z")]).T
        assert np.allclose(stored, box, atol=1e-5), axis


def test_axis_angle_buttons_switch_whole_groups_of_traces():
    figure = rotation.axis_angle_figure()
    buttons = figure.layout.updatemenus[0].buttons
    assert len(buttons) == len(rotation.PRESET_AXES)
    for b in buttons:
        visible = b.args[0]["visible"]
        assert len(visible) == len(figure.data)
        assert sum(visible) == len(figure.data) // len(buttons)


def test_slerp_ways_short_and_long():
    start, middle, end = (interpolation.slerp_ways(t) for t in (0.0, 0.5, 1.0))
    assert start["short_turned"] == pytest.approx(0.0, abs=1e-6) and start["long_turned"] == pytest.approx(0.0, abs=1e-6)
    assert middle["short_turned"] == pytest.approx(45.0) and middle["long_turned"] == pytest.approx(135.0)
    assert end["short_turned"] == pytest.approx(90.0) and end["long_turned"] == pytest.approx(270.0)
    assert start["dot"] < 0
    # both ends are the same orientation, reached two ways
    assert abs(float(end["short"].dot(end["long"]))) == pytest.approx(1.0)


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


@pytest.mark.parametrize("pitch", [-90.0, 90.0])
def test_gimbal_lock_detected_and_angles_recovered(pitch):
    d = euler.gimbal_axes(30.0, pitch, 40.0)
    assert d["locked"] and d["axes_angle"] == pytest.approx(0.0, abs=1e-6)
    recovered = from_euler(*np.radians(d["recovered"]))
    assert abs(float(recovered.dot(d["q"]))) == pytest.approx(1.0)


def test_gimbal_status_names_what_survives_the_lock():
    assert "only yaw − roll counts" in euler._status(euler.gimbal_axes(30.0, 90.0, 40.0))
    assert "only yaw + roll counts" in euler._status(euler.gimbal_axes(30.0, -90.0, 40.0))
    assert "GIMBAL" not in euler._status(euler.gimbal_axes(30.0, 60.0, 40.0))


def test_gimbal_free_case():
    d = euler.gimbal_axes(30.0, 0.0, 40.0)
    assert not d["locked"] and d["axes_angle"] == pytest.approx(90.0)
    assert d["recovered"] == pytest.approx((30.0, 0.0, 40.0))


def test_ring_lies_around_its_axis():
    circle = euler.ring([0.0, 0.0, 1.0], 1.5)
    assert np.allclose(circle[:, 2], 0.0) and np.allclose(np.linalg.norm(circle, axis=1), 1.5)


def test_object_traces_follow_the_quaternion():
    q = from_axis_angle([0, 0, 1], np.pi / 2)
    box, fin = scene.object_vertices(q)
    assert np.allclose(box, Quaternion.from_array(q.as_array()).rotate(scene.object_vertices(Quaternion(1.0, 0, 0, 0))[0]))
    mesh, outline = scene.object_traces(q)
    assert np.allclose(mesh["x"], box[:, 0]) and len(mesh["i"]) == 12
    assert np.allclose(slerp(q, q, 0.5).as_array(), q.as_array())


def _pixels(fig):
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba(), dtype=int)


def _moves(slider):
    rest = {arg: initial for arg, (_lo, _hi, _step, initial) in slider.controls.items()}
    moves = slider.extremes()[:8] + [rest]
    if "axis_x" in slider.controls:  # the zero axis (a message), then a real axis again
        moves += [dict(rest, axis_x=0.0, axis_y=0.0, axis_z=0.0), rest]
    return moves


@pytest.mark.parametrize("module, name, slider", ALL_SLIDERS, ids=[f"{m}:{n}" for m, n, _ in ALL_SLIDERS])
def test_a_reused_figure_shows_what_a_fresh_one_shows(module, name, slider):
    """live_widget draws every move into the same figure: the picture must not depend on the moves before."""
    reused = plt.figure(figsize=(8, 5))
    reused.add_subplot().plot([0, 1])  # something else in the figure first: the draw function must replace it
    axes = None
    for values in _moves(slider):
        slider.draw(reused, **values)
        fresh = plt.figure(figsize=(8, 5))
        slider.draw(fresh, **values)
        a, b = _pixels(reused), _pixels(fresh)
        plt.close(fresh)
        differing = (np.abs(a - b).max(axis=-1) > 40).mean()
        assert differing < 1e-3, f"{name} at {values}: {differing:.2%} of the pixels differ from a fresh figure"
        if axes is None:
            axes = list(reused.axes)
        assert reused.axes == axes, f"{name} built new axes instead of reusing them"
    plt.close(reused)


@pytest.mark.parametrize("draw", [interpolation.plot_speed_comparison, interpolation.plot_angular_velocity],
                         ids=lambda f: f.__name__)
def test_static_figures_fit_a_phone(draw):
    """At most 4.5 in wide with no text under 9 pt: readable when a phone shrinks it to its column."""
    from quatbook.plots.style import phone_problems

    fig = draw()
    try:
        assert phone_problems(fig) == []
    finally:
        plt.close(fig)


def test_phone_problems_names_a_wide_figure_and_its_small_text():
    from quatbook.plots.style import phone_problems

    fig = plt.figure(figsize=(9, 3))
    fig.subplots().set_title("tiny", fontsize=7)
    try:
        problems = phone_problems(fig)
    finally:
        plt.close(fig)
    assert any("in wide as saved" in p for p in problems) and any("'tiny' is 7 pt" in p for p in problems), problems
