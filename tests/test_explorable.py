"""quatbook.plots.explorable: the HTML book's figures, their compact step data, readouts and controls.

What a reader sees in the browser (keyboard, dark mode, phone) is tested in test_browser.py; here
the data the page's script receives is checked against what the core computed. The book's figures
are built here with a few steps (their full versions are checked in test_plots.py).
"""

import json
import re

import numpy as np
import pytest

from quatbook.plots import explorable, hypersphere
from quatbook.plots.explorable import decode_stream, encode_stream, explorable_spec, narrow_layout, quantisation_error
from quatbook.plots.interactive import show, slider_figure


def _dict(figure):
    return json.loads(figure.to_json())


def _figure_with_two_choices(step_degrees=15):
    """A 2D film with a button row choosing one of two groups of traces (as a figure with a choice of axis has)."""
    def traces(angle):
        return [dict(type="scatter", x=[0, np.cos(np.radians(angle))], y=[0, np.sin(np.radians(angle))], visible=True),
                dict(type="scatter", x=[0, np.cos(np.radians(2 * angle))], y=[0, np.sin(np.radians(2 * angle))], visible=False)]
    buttons = [{"method": "restyle", "label": label, "args": [{"visible": [n == 0, n == 1]}]}
               for n, label in enumerate(("once", "twice"))]
    return slider_figure(traces, np.arange(0.0, 360.0 + step_degrees / 2, step_degrees), label=lambda a: f"{a:.0f}°",
                         prefix="θ = ", active=3, layout={"updatemenus": [{"type": "buttons", "buttons": buttons}]})


def test_a_stream_decodes_to_what_was_stored_within_half_a_level():
    rng = np.random.default_rng(3)
    steps = [rng.uniform(-2.5, 1.5, size=40) for _ in range(361)]
    stream = encode_stream(steps)
    back = decode_stream(stream)
    bound = quantisation_error(-2.5, 1.5)
    assert bound < 3.1e-5
    worst = max(np.abs(a - b).max() for a, b in zip(steps, back))
    assert worst <= quantisation_error(stream["low"], stream["low"] + stream["span"]) + 1e-15
    assert stream["lengths"] == 40 and len(back) == 361


def test_streams_of_varying_length_and_constant_value_round_trip():
    steps = [np.full(n, 0.25) for n in (1, 3, 2)]
    stream = encode_stream(steps)
    assert stream["lengths"] == [1, 3, 2] and stream["span"] == 0.0
    assert [list(a) for a in decode_stream(stream)] == [[0.25], [0.25] * 3, [0.25] * 2]


def test_a_smoothly_moving_point_is_stored_as_small_second_differences():
    """A point turning round a circle by 1° a step moves up to 572 levels a step; the second
    differences stored are at most about 10 (the curvature), which deflate shrinks well."""
    angles = np.radians(np.arange(0, 361, 1))
    stream = encode_stream([np.array([np.cos(a), np.sin(a)]) for a in angles])
    levels = np.asarray(stream["levels"]).reshape(2, 361)
    first = np.cumsum(levels, axis=1)
    assert np.abs(first[:, 1:]).max() > 500
    assert np.abs(levels[:, 2:]).max() <= 12, levels[:, :12]
    back = decode_stream(stream)
    assert np.abs(np.array(back)[:, 0] - np.cos(angles)).max() <= quantisation_error(-1, 1) + 1e-12


def test_the_packed_spec_unpacks_to_the_same_spec_and_is_much_smaller():
    """The page stores each figure's spec deflated: it must come back exactly, and be worth it."""
    figure = hypersphere.double_cover_figure(step_degrees=10)
    spec = explorable_spec(_dict(figure))
    packed = explorable.pack_spec(spec)
    assert explorable.unpack_spec(packed) == json.loads(json.dumps(spec))
    assert len(packed) < len(json.dumps(spec, separators=(",", ":"))) / 4
    html = show(figure)._repr_html_()
    in_page = explorable.spec_in_html(html)
    assert {k: in_page[k] for k in spec} == explorable.unpack_spec(packed)  # the page adds its config
    with pytest.raises(ValueError, match="no figure spec"):
        explorable.spec_in_html("<p>no figure</p>")


def test_a_step_with_nan_is_refused_not_drawn():
    with pytest.raises(ValueError, match="NaN or infinity"):
        encode_stream([np.array([0.0, np.nan])])


def test_readout_markup_keeps_bold_and_line_breaks_and_escapes_the_rest():
    assert explorable.readout_html("<b>qp</b><br>real part −1.000") == "<b>qp</b><br>real part −1.000"
    assert explorable.readout_html("a < b & <script>x</script>") == "a &lt; b &amp; &lt;script&gt;x&lt;/script&gt;"


def test_only_what_moves_is_stored_per_step():
    figure = slider_figure(
        lambda t: [dict(type="scatter", x=[0, 1], y=[0, 0], name="still"), dict(type="scatter", x=[0, np.cos(t)], y=[0, np.sin(t)])],
        np.radians(np.arange(0, 361, 1)),
        label=lambda t: f"{np.degrees(t):.0f}°",
        prefix="θ = ",
    )
    spec = explorable_spec(_dict(figure))
    moving = {(s["trace"], s["key"]) for s in spec["slider"]["streams"]}
    assert moving == {(1, "x"), (1, "y")}
    assert spec["slider"]["labels"][:2] == ["0°", "1°"] and spec["slider"]["name"] == "θ"
    x = decode_stream(next(s for s in spec["slider"]["streams"] if s["key"] == "x"))
    assert np.allclose([a[1] for a in x], np.cos(np.radians(np.arange(0, 361))), atol=2e-5)


def test_the_page_gets_the_cores_numbers_for_every_step_of_a_book_figure():
    """double_cover_figure: each decoded step equals the core's plotly step to within half a level."""
    figure = hypersphere.double_cover_figure(step_degrees=20)
    steps = figure.layout.sliders[0].steps
    spec = explorable_spec(_dict(figure))
    assert len(spec["slider"]["labels"]) == len(steps) == 37
    for stream in spec["slider"]["streams"]:
        decoded = decode_stream(stream)
        bound = quantisation_error(stream["low"], stream["low"] + stream["span"]) + 1e-12
        for step, values in zip(steps, decoded):
            core = np.asarray(step.args[0][stream["key"]][stream["trace"]], dtype=float)
            assert np.abs(core - values).max() <= bound


def test_two_sliders_or_dropdowns_are_refused_with_a_reason():
    figure = slider_figure(lambda t: [dict(type="scatter", x=[0, t], y=[0, 0])], [0.0, 1.0])
    twice = _dict(figure)
    twice["layout"]["sliders"] = twice["layout"]["sliders"] * 2
    with pytest.raises(ValueError, match="at most one slider"):
        explorable_spec(twice)
    dropdown = _dict(figure)
    dropdown["layout"]["updatemenus"] = [{"type": "dropdown", "buttons": []}]
    with pytest.raises(ValueError, match="dropdown"):
        explorable_spec(dropdown)


def test_side_by_side_scenes_stack_on_a_narrow_screen_keeping_their_pixels():
    layout = {"height": 440, "margin": {"t": 50, "b": 10},
              "scene": {"domain": {"x": [0, 0.5], "y": [0.0, 1.0]}}, "scene2": {"domain": {"x": [0.5, 1], "y": [0.0, 1.0]}}}
    update = narrow_layout(layout)
    plot = 440 - 60
    assert update["height"] == 440 + plot
    top, bottom = update["scene.domain"]["y"], update["scene2.domain"]["y"]
    assert top == [0.5, 1.0] and bottom == [0.0, 0.5] and update["scene.domain"]["x"] == [0.0, 1.0]
    assert narrow_layout({"scene": {}}) is None  # one scene: nothing to stack


def test_each_figure_asks_for_the_smallest_plotly_bundle():
    assert explorable.bundle_for({"scatter"}) == "basic"
    assert explorable.bundle_for({"scatter", "bar"}) == "basic"
    assert explorable.bundle_for({"scatter3d", "mesh3d", "scatter"}) == "gl3d"
    assert explorable.bundle_for({"bar", "mesh3d"}) == "full"
    assert 'data-quatbook-bundle="basic"' in show(_figure_with_two_choices())._repr_html_()
    assert 'data-quatbook-bundle="gl3d"' in show(hypersphere.double_cover_figure(step_degrees=60))._repr_html_()


def test_the_html_has_labelled_keyboard_controls_and_no_plotly_slider():
    html = show(_figure_with_two_choices())._repr_html_()
    slider = re.search(r'<input type="range" id="([^"]+)" min="0" max="(\d+)" step="1" value="(\d+)" aria-valuetext="([^"]+)">', html)
    assert slider, html[:500]
    assert f'<label for="{slider.group(1)}">' in html
    assert slider.group(2) == "24" and slider.group(3) == "3" and slider.group(4) == "θ = 45°"
    assert html.count('class="quatbook-choice"') == 2
    assert 'aria-pressed="true"' in html and 'class="quatbook-play"' in html
    spec = explorable.spec_in_html(html)
    assert "sliders" not in spec["layout"] and "updatemenus" not in spec["layout"]
    assert html.count("</script>") == 2  # the data and the driver; text in the figure cannot end them early


def test_the_driver_script_ships_with_the_package():
    assert "quatbookExplorable" in explorable.driver_js()
