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
import json
from dataclasses import dataclass, field
from typing import Callable, Iterable, Sequence

import numpy as np
import plotly.graph_objects as go

from .explorable import STEP_KEYS, explorable_html, is_numeric

_figure_ids = itertools.count()


def slider_figure(
    traces_at: Callable[[float], Sequence[dict]],
    values: Iterable[float],
    label: Callable[[float], str] = lambda v: f"{v:g}",
    prefix: str = "",
    layout: dict | None = None,
    annotations_at: Callable[[float], list] | None = None,
    active: int = 0,
) -> go.Figure:
    """A plotly figure with one slider whose every step the core computed ahead of time.

    The steps stay plain data: ``traces_at`` gives plain dicts, and only the step shown first
    becomes plotly objects (a ``go.Figure``, which checks every property once). Each step of the
    slider holds the numbers of every trace as plain lists (rounded to 5 decimals), which the HTML
    book's page reads (:mod:`quatbook.plots.explorable`).

    Parameters
    ----------
    traces_at : callable
        ``traces_at(value)`` returns the list of traces to show at that slider value, as plotly
        dicts such as ``dict(type="scatter3d", x=..., y=..., z=..., mode="lines")``.
        Every call must return the same number and types of traces.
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
    steps = []
    for value, traces in zip(values, per_step):
        restyle = {}
        for key in STEP_KEYS:
            # A trace without the key (a 2D readout has no z) gets None: "leave it as it is".
            if any(trace.get(key) is not None for trace in traces):
                restyle[key] = [_plain(trace.get(key)) for trace in traces]
        relayout = {"annotations": annotations_at(value)} if annotations_at else {}
        steps.append({"method": "update", "label": label(value), "args": [restyle, relayout]})
    figure = go.Figure(data=per_step[active])
    figure.update_layout(
        sliders=[{"active": active, "currentvalue": {"prefix": prefix}, "pad": {"t": 40}, "steps": steps}],
        margin={"l": 10, "r": 10, "t": 40, "b": 10},
        **(layout or {}),
    )
    if annotations_at:
        figure.update_layout(annotations=steps[active]["args"][1]["annotations"])
    return figure


def _plain(value):
    """Plotly data as plain lists, so that restyle arguments serialise compactly."""
    if value is None:
        return None
    if isinstance(value, str):
        return value  # one label for the whole trace, not a list of its characters
    return np.round(np.asarray(value, dtype=float), 5).tolist() if is_numeric(value) else list(value)


class PlotlyHTML:
    """A plotly figure for both kinds of reader, without plotly.js inside.

    It offers two representations and lets the front end choose:

    * ``application/vnd.plotly.v1+json``: the figure itself, which JupyterLab,
      Notebook 7 and VS Code draw with their own plotly renderer;
    * ``text/html``: a ``<div>`` and a short script calling ``Plotly.newPlot``.
      The HTML book picks this one (MyST-NB renders ``text/html`` before
      unknown types) and loads one shared local copy of plotly.js on the pages
      that have a figure (``book/_ext/offline_assets.py``) when a figure nears
      the screen, so the page works with no network. A front end that shows only HTML and has no plotly.js
      (e.g. Colab) gets plotly.js from its CDN as a last resort; in the book
      that branch never runs, and the browser tests check that no request
      leaves the machine.

    A figure whose plotly JSON would pass :data:`PLOTLY_JSON_LIMIT` (the book's sliders, 91 to 401
    steps, 0.5 to 3 MB each) is offered as ``text/html`` only, which JupyterLab shows too: a saved
    notebook, and the book's ".ipynb" download of a chapter, stays small.
    """

    def __init__(self, figure: go.Figure):
        self.figure = figure

    def _figure_dict(self) -> dict:
        import plotly.io as pio

        return json.loads(pio.to_json(self.figure, validate=False))

    def _repr_mimebundle_(self, include=None, exclude=None) -> dict:
        figure = self._figure_dict()
        html = self._html(figure)
        figure["config"] = dict(PLOTLY_CONFIG)
        if len(json.dumps(figure, separators=(",", ":"))) > PLOTLY_JSON_LIMIT:
            return {"text/html": html}
        return {"application/vnd.plotly.v1+json": figure, "text/html": html}

    def _repr_html_(self) -> str:
        return self._html(self._figure_dict())

    @staticmethod
    def _html(figure: dict) -> str:
        from plotly.offline import get_plotlyjs_version

        return explorable_html(
            figure,
            div_id=f"quatbook-figure-{next(_figure_ids)}",
            config=PLOTLY_CONFIG,
            fallback_js=f"https://cdn.plot.ly/plotly-{get_plotlyjs_version()}.min.js",
            format_version=FIGURE_FORMAT,
        )


#: Version of the figure HTML above. The book's Sphinx extension warns about pages whose
#: figures carry another version: their outputs come from a stale execution cache.
FIGURE_FORMAT = 4

#: The largest plotly JSON (bytes) that :class:`PlotlyHTML` offers beside its HTML.
PLOTLY_JSON_LIMIT = 200_000

#: The plotly config of every book figure: no plotly logo, no link to plotly's cloud.
PLOTLY_CONFIG = {"displaylogo": False, "responsive": True, "showSendToCloud": False}


def show(figure: go.Figure) -> PlotlyHTML:
    """Display a plotly figure in the HTML book and in a live notebook (last line of a cell).

    The book's pages share one local plotly.js; notebooks use their own plotly renderer.
    """
    if not isinstance(figure, go.Figure):
        raise ValueError(f"show() expects a plotly Figure (e.g. from slider_figure), got {type(figure).__name__}.")
    return PlotlyHTML(figure)


def quaternion_readout(q, digits: int = 3) -> str:
    """A one-line readout 'q = [s, (x, y, z)]' of a single quaternion, for slider labels."""
    # Round first, then + 0.0: a component of −1e-17 would otherwise print as "−0.000".
    s, x, y, z = (round(float(c), digits) + 0.0 for c in q.components)
    f = f"{{:+.{digits}f}}"
    return f"q = [{f.format(s)}, ({f.format(x)}, {f.format(y)}, {f.format(z)})]"


# --------------------------------------------------------------- live notebook sliders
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

    def start(self) -> dict:
        """Every control at its initial value: where the slider starts."""
        return {arg: initial for arg, (_lo, _hi, _step, initial) in self.controls.items()}

    def extremes(self) -> list[dict]:
        """The start, then each control at its minimum and at its maximum with the others at their start.

        For n controls that is 2n + 1 settings, where every combination of extremes would be 3ⁿ
        (81 for the four controls of the axis-angle slider).
        """
        settings = [self.start()]
        for arg, (lo, hi, _step, _initial) in self.controls.items():
            settings += [dict(self.start(), **{arg: lo}), dict(self.start(), **{arg: hi})]
        return settings


def reuse_figure(fig, name: str, build: Callable) -> dict:
    """The state a live slider's draw function keeps on ``fig`` between moves.

    On the first call for ``name`` (or when the figure holds anything else) the
    figure is cleared and ``build(fig, state)`` makes the parts that never move:
    axes, limits, ticks, fixed curves. Everything it made is remembered. On
    later calls the artists added after the build (by the previous move) are
    removed, so the draw function only adds what moves: the axes and their ticks,
    the costly part of a redraw, are built once (see benchmarks/slider_response.py).

    Returns
    -------
    dict
        The state: ``build`` may store artists in it (``state["line"] = ...``) for
        the draw function to update with ``set_data``, ``set_text`` and the like.
    """
    state = getattr(fig, "_quatbook_state", None)
    if state is None or state["name"] != name or state["axes"] != fig.axes:
        fig.clear()
        state = {"name": name}
        build(fig, state)
        state["axes"] = list(fig.axes)
        state["static"] = {a for ax in fig.axes for a in ax.get_children()} | set(fig.texts)
        fig._quatbook_state = state
        return state
    keep = state["static"]
    for ax in fig.axes:
        for artist in ax.get_children():
            if artist not in keep:
                artist.remove()
    for text in list(fig.texts):
        if text not in keep and text is not getattr(fig, "_suptitle", None):
            text.remove()
    return state


def render_png(fig) -> bytes:
    """The figure as PNG bytes, drawn once: what a live slider sends to the notebook on each move.

    ``display(fig)`` under the inline backend renders with ``bbox_inches="tight"``,
    which lays the whole figure out twice to trim its margins. The draw functions
    set their own margins, so one plain render shows the same picture, faster
    (see benchmarks/slider_response.py). The PNG is compressed at zlib level 1, not
    6: a few kB more to send to the notebook, several ms less per move.
    """
    import io

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", pil_kwargs={"compress_level": 1})
    return buffer.getvalue()


#: Shown where the sliders were when a saved notebook is opened again (its widgets are gone).
RERUN_NOTE = ("No sliders here? Run the notebook's cells again, from the top, to bring them back: "
              "a saved notebook does not keep its live sliders.")


class RerunNote:
    """The :data:`RERUN_NOTE` as a notebook output, with a class that the live sliders hide."""

    def __init__(self, css_class: str):
        self.css_class = css_class

    def _repr_html_(self) -> str:
        return f'<div class="quatbook-rerun-note {self.css_class}"><em>{RERUN_NOTE}</em></div>'

    def __repr__(self) -> str:
        return RERUN_NOTE


def live_widget(slider: LiveSlider, figsize=(6, 4)):
    """The ipywidgets UI of a :class:`LiveSlider`: sliders, and a figure redrawn on each move.

    Works with the plain inline backend (no ipympl): each move redraws one
    persistent figure (not cleared: the draw function keeps its axes, see
    :func:`reuse_figure`) and shows it as a PNG in an ``ipywidgets.Image``
    (:func:`render_png`), which replaces the picture in place without flicker.

    In a notebook it also shows :data:`RERUN_NOTE` just above the sliders, and the
    sliders carry a style rule that hides it while they live. A saved notebook opened
    again has lost its widgets (JupyterLab says "Error displaying widget: model not
    found"), so the note shows there, saying how to bring them back.
    """
    import uuid

    import ipywidgets as widgets
    from IPython import get_ipython
    from IPython.display import display
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    # A figure pyplot does not know of (drawn by Agg, into PNGs): the notebook shows it only through
    # the widget, never as a second, static copy under the sliders when the cell ends.
    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    image = widgets.Image(format="png")
    sliders = {
        arg: widgets.FloatSlider(min=lo, max=hi, step=step, value=initial, description=arg, continuous_update=True)
        for arg, (lo, hi, step, initial) in slider.controls.items()
    }

    def redraw(_change=None):  # the draw function reuses the figure's axes (reuse_figure)
        slider.draw(fig, **{arg: w.value for arg, w in sliders.items()})
        image.value = render_png(fig)

    for w in sliders.values():
        w.observe(redraw, names="value")
    redraw()
    note = RerunNote(f"quatbook-rerun-{uuid.uuid4().hex[:12]}")
    if get_ipython() is not None:
        display(note)
    hide_note = widgets.HTML(f"<style>.{note.css_class} {{ display: none; }}</style>",
                             layout=widgets.Layout(display="none"))
    return widgets.VBox([*sliders.values(), image, hide_note])
