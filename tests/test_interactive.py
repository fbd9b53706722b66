"""interactive: the plotly slider builder, how a figure is shown, the readout and the live-slider contract."""

import json

import numpy as np
import plotly.io as pio
import pytest

from quatbook import Quaternion
from quatbook.plots import explorable
from quatbook.plots.interactive import (FIGURE_FORMAT, PLOTLY_JSON_LIMIT, LiveSlider, quaternion_readout, show,
                                        slider_figure)
from quatbook.plots.hypersphere import double_cover_figure


def test_readout_shows_components_without_negative_zero():
    q = Quaternion(-1e-17, 0.5, -0.0, np.sqrt(0.75))
    assert quaternion_readout(q) == "q = [+0.000, (+0.500, +0.000, +0.866)]"
    assert quaternion_readout(q, digits=1) == "q = [+0.0, (+0.5, +0.0, +0.9)]"


def test_slider_figure_has_one_step_per_value_with_computed_data():
    angles = np.radians([0, 90, 180, 270, 360])
    fig = slider_figure(
        lambda t: [dict(type="scatter", x=[0, np.cos(t)], y=[0, np.sin(t)], text="arm")],
        angles,
        label=lambda t: f"{np.degrees(t):.0f}°",
        prefix="θ = ",
    )
    steps = fig.layout.sliders[0].steps
    assert [s.label for s in steps] == ["0°", "90°", "180°", "270°", "360°"]
    assert steps[1].args[0]["x"] == [[0.0, 0.0]] and steps[1].args[0]["y"] == [[0.0, 1.0]]
    assert steps[0].args[0]["text"] == ["arm"]  # a string label stays one label


def test_a_3d_figure_with_a_2d_readout_moves_in_z_too():
    """A text readout (2D, no z) beside a 3D point: the steps still carry the point's z (None for the readout).
    Until this was fixed, z was left out of every step of such a figure, so ch. 5's axis-angle object only
    moved in x and y, and ch. 9's double-cover point never moved."""
    fig = slider_figure(
        lambda t: [dict(type="scatter3d", x=[np.cos(t)], y=[0.0], z=[np.sin(t)]), dict(type="scatter", x=[0], y=[0], text=[f"t = {t:.1f}"], mode="text")],
        np.radians([0, 90]),
    )
    steps = fig.layout.sliders[0].steps
    assert steps[1].args[0]["z"] == [[1.0], None]
    assert steps[1].args[0]["text"] == [None, ["t = 1.6"]]


def test_slider_figure_needs_values():
    with pytest.raises(ValueError, match="at least one value"):
        slider_figure(lambda t: [], [])


def test_live_slider_extremes_move_one_control_at_a_time():
    """The start, then each control at its minimum and its maximum with the others at their start: 2n + 1, not 3ⁿ."""
    slider = LiveSlider("demo", lambda fig, a, b, c: None,
                        {"a": (0, 360, 1, 45), "b": (-1, 1, 0.1, 0), "c": (0.0, 1.0, 0.1, 0.5)})
    start = {"a": 45, "b": 0, "c": 0.5}
    assert slider.start() == start
    settings = slider.extremes()
    assert settings[0] == start and len(settings) == 2 * 3 + 1
    for arg, (lo, hi, _step, _initial) in slider.controls.items():
        assert dict(start, **{arg: lo}) in settings and dict(start, **{arg: hi}) in settings
    assert all(sum(s[arg] != start[arg] for arg in start) == 1 for s in settings[1:])


def _turning_figure():
    return slider_figure(
        lambda t: [dict(type="scatter", x=[0, np.cos(t)], y=[0, np.sin(t)], text=["</script><b>", "__DATA__"])],
        np.radians(np.arange(0, 361, 90)),
        label=lambda t: f"{np.degrees(t):.0f}°",
    )


def test_show_offers_plotly_json_for_notebooks_and_html_for_the_book():
    figure = _turning_figure()
    bundle = show(figure)._repr_mimebundle_()
    assert set(bundle) == {"application/vnd.plotly.v1+json", "text/html"}
    # What JupyterLab's plotly renderer gets is what plotly's own notebook renderer would send.
    reference = pio.renderers["plotly_mimetype"].to_mimebundle(figure)["application/vnd.plotly.v1+json"]
    ours = bundle["application/vnd.plotly.v1+json"]
    assert ours["data"] == reference["data"] and ours["layout"] == reference["layout"]
    html = bundle["text/html"]
    assert f'data-quatbook-figure="{FIGURE_FORMAT}"' in html
    assert "* plotly.js v" not in html and "<script src" not in html  # plotly.js is never inside
    assert html.count("</script>") == 2  # its data and its script: the figure's text cannot end either early
    assert "__DATA__" in json.dumps(explorable.spec_in_html(html))  # text that looks like a placeholder stays text


def test_a_book_slider_figure_is_offered_as_html_only_so_that_notebooks_stay_small():
    figure = double_cover_figure(step_degrees=10)
    assert len(figure.to_json()) > PLOTLY_JSON_LIMIT  # 73 steps of plotly's own slider (the book's has 721)
    bundle = show(figure)._repr_mimebundle_()
    assert set(bundle) == {"text/html"}


def test_show_rejects_what_is_not_a_plotly_figure():
    with pytest.raises(ValueError, match="plotly Figure"):
        show({"data": []})
