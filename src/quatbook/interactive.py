"""Glue for the book's two kinds of slider.

1. In a live notebook: ipywidgets sliders that call the core module on every move
   (see the ``quatbook.plots`` modules for each chapter's widgets).
2. In the HTML book, where no kernel runs: plotly figures whose slider steps
   were all computed by the core module at build time. :func:`slider_figure`
   builds one from a function of the slider value, and :func:`show` displays it
   without embedding plotly.js (the book loads one shared local copy).
"""

from __future__ import annotations

import itertools
from typing import Callable, Iterable, Sequence

import numpy as np
import plotly.graph_objects as go

_figure_ids = itertools.count()


def slider_figure(
    traces_at: Callable[[float], Sequence[go.BaseTraceType]],
    values: Iterable[float],
    label: Callable[[float], str] = lambda v: f"{v:g}",
    prefix: str = "",
    layout: dict | None = None,
    annotations_at: Callable[[float], list] | None = None,
    active: int = 0,
) -> go.Figure:
    """A plotly figure with one slider whose every step the core computed ahead of time.

    Parameters
    ----------
    traces_at : callable
        ``traces_at(value)`` returns the list of traces to show at that slider value.
        Every call must return the same number and kinds of traces.
    values : iterable of float
        The slider positions, e.g. angles in radians.
    label : callable
        The text of each step, e.g. ``lambda t: f"{np.degrees(t):.0f}°"``.
    prefix : str
        Text before the current value, e.g. ``"θ = "``.
    layout : dict
        Extra layout settings (axes, title, size).
    annotations_at : callable, optional
        ``annotations_at(value)`` returns plotly annotations (e.g. a readout of the quaternion).
    active : int
        The index of the step shown first.
    """
    values = list(values)
    if not values:
        raise ValueError("a slider needs at least one value.")
    per_step = [list(traces_at(v)) for v in values]
    figure = go.Figure(data=per_step[active])
    steps = []
    for value, traces in zip(values, per_step):
        restyle = {}
        for key in ("x", "y", "z", "text", "u", "v", "w", "i", "j", "k"):
            if all(hasattr(t, key) for t in traces) and any(getattr(t, key) is not None for t in traces):
                restyle[key] = [_plain(getattr(t, key)) for t in traces]
        relayout = {"annotations": annotations_at(value)} if annotations_at else {}
        steps.append({"method": "update", "label": label(value), "args": [restyle, relayout]})
    figure.update_layout(
        sliders=[{"active": active, "currentvalue": {"prefix": prefix}, "pad": {"t": 40}, "steps": steps}],
        margin={"l": 10, "r": 10, "t": 40, "b": 10},
        **(layout or {}),
    )
    if annotations_at:
        figure.update_layout(annotations=annotations_at(values[active]))
    return figure


def _plain(value):
    """Plotly data as plain lists, so that restyle arguments serialise compactly."""
    if value is None:
        return None
    return np.round(np.asarray(value, dtype=float), 5).tolist() if _numeric(value) else list(value)


def _numeric(value) -> bool:
    try:
        np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return False
    return True


class PlotlyHTML:
    """A plotly figure shown as a bare ``<div>``: the page supplies plotly.js once.

    In the HTML book the shared local plotly.js renders it; in JupyterLab the
    plotly mimetype renders it as well.
    """

    def __init__(self, figure: go.Figure):
        self.figure = figure

    def _repr_html_(self) -> str:
        div_id = f"quatbook-figure-{next(_figure_ids)}"
        return self.figure.to_html(
            full_html=False,
            include_plotlyjs=False,
            div_id=div_id,
            config={"displaylogo": False, "responsive": True},
        )


def show(figure: go.Figure) -> PlotlyHTML:
    """Display a plotly figure for the HTML book (use as the last line of a cell)."""
    return PlotlyHTML(figure)


def quaternion_readout(q, digits: int = 3) -> str:
    """A one-line readout 'q = [s, (x, y, z)]' of a single quaternion, for slider labels."""
    s, x, y, z = (float(c) + 0.0 for c in q.components)  # + 0.0 turns −0.0 into 0.0
    f = f"{{:+.{digits}f}}"
    return f"q = [{f.format(s)}, ({f.format(x)}, {f.format(y)}, {f.format(z)})]"


# --------------------------------------------------------------- live notebook sliders
from dataclasses import dataclass, field  # noqa: E402


@dataclass
class LiveSlider:
    """A notebook slider: which figure it draws, and the controls that drive it.

    Parameters
    ----------
    name : str
        A short id, e.g. ``"rotor"``.
    draw : callable
        ``draw(fig, **values)`` draws the picture for those slider values into the
        matplotlib figure ``fig`` (which it may clear first). It is what runs on every
        slider move, so it should be cheap; it must not produce NaN at the extremes.
    controls : dict
        ``{argument: (minimum, maximum, step, initial)}``; angles are in degrees.
    """

    name: str
    draw: "Callable"
    controls: dict = field(default_factory=dict)

    def extremes(self) -> list[dict]:
        """Every combination of each control at its minimum, maximum and initial value."""
        combos = [{}]
        for arg, (lo, hi, _step, initial) in self.controls.items():
            combos = [dict(c, **{arg: v}) for c in combos for v in (lo, hi, initial)]
        return combos


def live_widget(slider: LiveSlider, figsize=(6, 4)):
    """The ipywidgets UI of a :class:`LiveSlider`: sliders, and a figure redrawn on each move.

    Works with the plain inline backend (no ipympl): each move redraws one
    persistent figure and shows it in an ``ipywidgets.Output``.
    """
    import ipywidgets as widgets
    import matplotlib.pyplot as plt
    from IPython.display import display

    was_interactive = plt.isinteractive()
    plt.ioff()
    fig = plt.figure(figsize=figsize)
    if was_interactive:
        plt.ion()
    output = widgets.Output()
    sliders = {
        arg: widgets.FloatSlider(min=lo, max=hi, step=step, value=initial, description=arg, continuous_update=True)
        for arg, (lo, hi, step, initial) in slider.controls.items()
    }

    def redraw(_change=None):
        fig.clear()
        slider.draw(fig, **{arg: w.value for arg, w in sliders.items()})
        with output:
            output.clear_output(wait=True)
            display(fig)

    for w in sliders.values():
        w.observe(redraw, names="value")
    redraw()
    return widgets.VBox([*sliders.values(), output])
