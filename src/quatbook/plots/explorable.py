"""The HTML book's kernel-free figures: a plotly drawing driven by ordinary HTML controls.

:func:`quatbook.plots.interactive.slider_figure` builds a plotly figure whose slider steps the core
computed at build time. Plotly's own slider and buttons are drawn in SVG: a keyboard cannot reach
them, a screen reader cannot name them, and on a phone their labels overlap. For the HTML book,
:func:`explorable_html` turns such a figure into

* an ``<input type="range">`` (Tab to it, move it with the arrow keys, Home and End; its name and
  value are read out), with a play button that runs through the steps;
* a row of ``<button aria-pressed>`` for each row of plotly buttons (e.g. the choice of axis);
* readouts as HTML text under the drawing (the figure's annotations, and text traces marked
  ``meta="readout"``), which wrap on a phone instead of overlapping;
* the drawing itself, in colours that follow the book's light or dark mode, with paired 3D scenes
  that turn together when the reader drags one, and stacked one above the other on a phone.

The step data are stored compactly: each number that moves is quantised to 16 bits over the range of
its own stream (its worst error is :func:`quantisation_error`, a few hundred-thousandths of the
figure's extent, far below a pixel), and numbers that do not move between steps are stored once.
A point that moves smoothly is stored as the second differences of its track, a few levels where
its steps are hundreds, and the whole figure's data are then deflated (zlib) into the page, which
unpacks them with the browser's own ``DecompressionStream``.
The script that drives the controls is ``explorable.js``, beside this module.
"""

from __future__ import annotations

import base64
import html
import json
import re
import zlib
from importlib import resources

import numpy as np

#: Keys of a trace that a slider step may change (the ones :func:`slider_figure` restyles).
STEP_KEYS = ("x", "y", "z", "text", "u", "v", "w", "i", "j", "k")
#: The largest stored integer: numbers are quantised to 0 … LEVELS over their stream's range.
LEVELS = 65535
#: Below this width (CSS px of the window) paired scenes stack, as on a phone.
NARROW_PX = 600
#: Extra room (px) on a narrow screen for a legend across the top, which wraps onto more lines there.
LEGEND_ROOM_PX = 50
#: Plotly's tool bar keeps what helps on these figures (zoom, pan, turn, reset, save as PNG).
REMOVED_TOOLS = ["select2d", "lasso2d", "autoScale2d", "toggleSpikelines", "hoverClosestCartesian",
                 "hoverCompareCartesian", "hoverClosest3d", "resetCameraLastSave3d"]
#: The plotly.js bundles on npm and the trace types each can draw (plotly.js-<name>-dist-min).
BUNDLES = {
    "basic": {"scatter", "bar", "pie"},
    "gl3d": {"scatter", "scatter3d", "surface", "mesh3d", "isosurface", "volume", "cone", "streamtube"},
}


def is_numeric(value) -> bool:
    """Whether plotly data (one trace's x, text, ...) reads as numbers; text labels do not."""
    try:
        np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return False
    return True


def quantisation_error(low: float, high: float) -> float:
    """The largest error of a number of [low, high] stored in 16 bits: half a level."""
    return (high - low) / LEVELS / 2


def encode_stream(per_step: list[np.ndarray]) -> dict:
    """One moving array, all steps: 16-bit levels over its range.

    Returns ``{"low", "span", "lengths", "levels"}``; a value is ``low + level * span / LEVELS``.
    ``lengths`` is one number when every step has the same length n: then ``levels`` holds the
    numbers point by point (every step of the first number, then of the second, ...) as second
    differences along each point's track, which are small for a point that moves smoothly. With
    steps of different lengths, ``levels`` holds the levels themselves, step by step.
    """
    flat = [np.asarray(a, dtype=float).ravel() for a in per_step]
    every = np.concatenate(flat) if flat else np.zeros(0)
    if not np.all(np.isfinite(every)):
        raise ValueError("a slider step holds NaN or infinity: the core must give finite values at every step.")
    low = float(every.min()) if every.size else 0.0
    span = float(every.max() - low) if every.size else 0.0
    levels = np.zeros(every.shape, dtype=np.int64) if span == 0 else np.rint((every - low) / span * LEVELS).astype(np.int64)
    lengths = [a.size for a in flat]
    if len(set(lengths)) == 1 and flat:
        tracks = levels.reshape(len(flat), lengths[0]).T  # one row per point, one column per step
        levels = _second_differences(tracks)
    return {
        "low": low,
        "span": span,
        "lengths": lengths[0] if len(set(lengths)) == 1 else lengths,
        "levels": levels.ravel().tolist(),
    }


def _second_differences(tracks: np.ndarray) -> np.ndarray:
    """Each row's second differences, starting from 0: two running sums give the row back."""
    first = np.diff(tracks, axis=1, prepend=0)
    return np.diff(first, axis=1, prepend=0)


def decode_stream(stream: dict) -> list[np.ndarray]:
    """The arrays of :func:`encode_stream` again (to within :func:`quantisation_error`)."""
    levels = np.asarray(stream["levels"], dtype=np.int64)
    lengths = stream["lengths"]
    if isinstance(lengths, int):
        count = levels.size // lengths if lengths else 0
        tracks = np.cumsum(np.cumsum(levels.reshape(lengths, count), axis=1), axis=1)
        values = stream["low"] + tracks.T.astype(float) * stream["span"] / LEVELS
        return list(values)
    values = stream["low"] + levels.astype(float) * stream["span"] / LEVELS
    return np.split(values, np.cumsum(lengths)[:-1]) if lengths else []


def pack_spec(spec: dict) -> str:
    """A figure's spec as the page stores it: JSON, deflated (zlib) and base64-encoded."""
    text = json.dumps(spec, separators=(",", ":"), allow_nan=False)
    return base64.b64encode(zlib.compress(text.encode("utf-8"), 9)).decode("ascii")


def unpack_spec(packed: str) -> dict:
    """The spec of :func:`pack_spec` again (what the page's script reads)."""
    return json.loads(zlib.decompress(base64.b64decode(packed)).decode("utf-8"))


def spec_in_html(figure_html: str) -> dict:
    """The spec stored in one figure's HTML (of :func:`explorable_html`)."""
    found = re.search(r'<script type="text/plain" class="quatbook-spec"[^>]*>([^<]*)</script>', figure_html)
    if not found:
        raise ValueError("no figure spec in this HTML")
    return unpack_spec(found.group(1))


def readout_html(text: str) -> str:
    """Plotly's annotation markup as safe HTML: everything escaped except <b>, </b> and <br>."""
    escaped = html.escape(str(text), quote=False)
    return re.sub(r"&lt;(/?b|br ?/?)&gt;", lambda m: "<br>" if m.group(1).startswith("br") else f"<{m.group(1)}>", escaped)


def _is_readout(trace: dict) -> bool:
    return trace.get("meta") == "readout"


def _scene_names(layout: dict) -> list[str]:
    return sorted((k for k in layout if re.fullmatch(r"scene\d*", k)), key=lambda k: int(k[5:] or 1))


def narrow_layout(layout: dict) -> dict | None:
    """Relayout updates that stack two side-by-side 3D scenes on a narrow screen (a phone).

    The scenes keep their size in pixels: the band they share becomes two bands, one above the other,
    and the figure grows by one band's height; everything else keeps its height in pixels.
    Returns ``None`` when the layout has not exactly two scenes side by side.
    """
    scenes = _scene_names(layout)
    if len(scenes) != 2:
        return None
    domains = [layout[s].get("domain", {}) for s in scenes]
    xs = [d.get("x", [0, 1]) for d in domains]
    ys = [d.get("y", [0, 1]) for d in domains]
    if ys[0] != ys[1] or not xs[0][1] <= xs[1][0]:
        return None
    height = float(layout.get("height") or 450)
    margin = layout.get("margin", {})
    plot = height - margin.get("t", 100) - margin.get("b", 80)  # the plotting area, where domains live
    y0, y1 = ys[0]
    band = (y1 - y0) * plot
    new_plot = plot + band
    to_new = lambda y: (y * plot + (band if y >= y1 - 1e-9 else 0.0)) / new_plot  # noqa: E731
    bottom = y0 * plot / new_plot
    middle = (y0 * plot + band) / new_plot
    top = (y0 * plot + 2 * band) / new_plot
    update = {
        "height": height + band,
        f"{scenes[0]}.domain": {"x": [0.0, 1.0], "y": [middle, top]},
        f"{scenes[1]}.domain": {"x": [0.0, 1.0], "y": [bottom, middle]},
    }
    for key, value in layout.items():  # 2D axes and the legend keep their place in pixels
        if re.fullmatch(r"yaxis\d*", key) and "domain" in value:
            update[f"{key}.domain"] = [to_new(value["domain"][0]), to_new(value["domain"][1])]
    legend = layout.get("legend", {})
    if "y" in legend and 0 <= legend["y"] <= 1.2:
        update["legend.y"] = to_new(legend["y"])
    if layout.get("showlegend", True) and legend.get("orientation") == "h" and legend.get("y", 0) >= 1:
        # A legend across the top wraps onto more lines on a narrow screen: give it room.
        update["margin.t"] = margin.get("t", 100) + LEGEND_ROOM_PX
        update["height"] += LEGEND_ROOM_PX
    return update


def explorable_spec(figure: dict) -> dict:
    """What the page's script needs to draw a figure of :func:`slider_figure` and drive its controls.

    ``figure`` is the figure as a plotly JSON dict. Text traces marked ``meta="readout"`` and the
    annotations of each step become HTML readouts; the slider's steps become compact streams; rows
    of plotly buttons (``updatemenus``) become button rows. A figure with more than one slider is
    refused: its steps would overwrite each other.
    """
    data = figure.get("data", [])
    layout = dict(figure.get("layout", {}))
    sliders = layout.pop("sliders", []) or []
    menus = layout.pop("updatemenus", []) or []
    layout.pop("template", None)  # the page's script sets the book's light or dark template
    if len(sliders) > 1:
        raise ValueError(f"an HTML figure drives at most one slider; this one has {len(sliders)}.")
    drawn = [n for n, trace in enumerate(data) if not _is_readout(trace)]
    readout_traces = [n for n, trace in enumerate(data) if _is_readout(trace)]
    index = {n: m for m, n in enumerate(drawn)}

    spec = {"data": [data[n] for n in drawn], "readouts": [], "buttons": [], "slider": None,
            "narrow": narrow_layout(layout), "narrowPx": NARROW_PX,
            "linked": _scene_names(layout) if len(_scene_names(layout)) > 1 else []}

    # Readouts: fixed annotations and text traces (shown while their trace is visible).
    steps = sliders[0]["steps"] if sliders else []
    for n in readout_traces:
        texts = [step["args"][0]["text"][n] if "text" in step["args"][0] else data[n].get("text") for step in steps]
        texts = texts or [data[n].get("text")]
        spec["readouts"].append({"trace": n, "html": [readout_html(_first(t)) for t in texts]})
    static_notes = layout.pop("annotations", []) or []
    per_step_notes = [(step["args"][1] or {}).get("annotations") for step in steps]
    if any(notes is not None for notes in per_step_notes):
        count = max(len(notes or []) for notes in per_step_notes)
        order = sorted(range(count), key=lambda a: _note_position(per_step_notes[0] or static_notes, a))
        for a in order:
            notes_a = [(notes or [{}] * count)[a] for notes in per_step_notes]
            readout = {"trace": None, "html": [readout_html(note.get("text", "")) for note in notes_a]}
            alerts = [(note.get("font") or {}).get("color") not in (None, "black", "#000000") for note in notes_a]
            if any(alerts):  # a readout drawn in colour (e.g. red at gimbal lock) is flagged in the HTML too
                readout["alert"] = alerts
            spec["readouts"].append(readout)
    elif static_notes:
        layout["annotations"] = static_notes  # notes that never change stay in the drawing

    # Button rows: each button sets the visibility of every trace.
    for menu in menus:
        if menu.get("type") != "buttons":
            raise ValueError("an HTML figure turns plotly button rows into HTML buttons; dropdown menus are not supported.")
        row = {"labels": [], "visible": [], "readoutVisible": [], "active": int(menu.get("active", 0) or 0)}
        for button in menu["buttons"]:
            visible = button["args"][0].get("visible")
            if button.get("method") != "restyle" or visible is None or len(visible) != len(data):
                raise ValueError(f"button {button.get('label')!r}: an HTML figure's buttons restyle the visibility of every trace.")
            row["labels"].append(button["label"])
            row["visible"].append([bool(visible[n]) for n in drawn])
            row["readoutVisible"].append([bool(visible[n]) for n in readout_traces])
        spec["buttons"].append(row)

    if steps:
        streams, texts = [], []
        for key in STEP_KEYS:
            if key not in steps[0]["args"][0]:
                continue
            for n in drawn:
                values = [step["args"][0][key][n] for step in steps]
                if values[0] is None or all(v == values[0] for v in values[1:]):
                    continue  # the same at every step: stored once, in the trace itself
                if is_numeric(values[0]) and not isinstance(values[0], str):
                    streams.append({"trace": index[n], "key": key, **encode_stream(values)})
                else:
                    texts.append({"trace": index[n], "key": key, "values": values})
        slider = sliders[0]
        spec["slider"] = {
            "name": (slider.get("currentvalue") or {}).get("prefix", "").strip().rstrip("=").strip() or "value",
            "prefix": (slider.get("currentvalue") or {}).get("prefix", ""),
            "labels": [step["label"] for step in steps],
            "active": int(slider.get("active", 0) or 0),
            "streams": streams,
            "texts": texts,
        }
    layout.setdefault("margin", {})
    spec["layout"] = layout
    return spec


def _first(text):
    return text[0] if isinstance(text, (list, tuple)) and text else (text or "")


def _note_position(notes, a):
    """Readouts in reading order: top to bottom, then left to right (as they sat in the drawing)."""
    note = notes[a] if a < len(notes) else {}
    return (-round(float(note.get("y", 0)), 2), float(note.get("x", 0)))


def trace_types(figure: dict) -> set[str]:
    return {trace.get("type", "scatter") for trace in figure.get("data", []) if not _is_readout(trace)}


def bundle_for(types: set[str]) -> str:
    """The smallest plotly.js bundle that draws these trace types ("basic", "gl3d" or "full")."""
    for name in ("basic", "gl3d"):
        if types <= BUNDLES[name]:
            return name
    return "full"


def driver_js() -> str:
    """The script (``explorable.js``) that draws the figures and drives their controls."""
    return resources.files(__package__).joinpath("explorable.js").read_text(encoding="utf-8")


def _figure_label(spec: dict) -> str:
    what = "3D scenes: drag to turn them" if spec["linked"] or "scene" in spec["layout"] else "a plot"
    return f"Interactive figure, {what}; the controls above it change it"


def _controls_html(div_id: str, spec: dict) -> str:
    parts = []
    for r, row in enumerate(spec["buttons"]):
        buttons = "".join(
            f'<button type="button" class="quatbook-choice" data-row="{r}" data-choice="{b}" '
            f'aria-pressed="{"true" if b == row["active"] else "false"}">{html.escape(label)}</button>'
            for b, label in enumerate(row["labels"])
        )
        parts.append(f'<div class="quatbook-choices" role="group" aria-label="Choose what the figure shows">{buttons}</div>')
    slider = spec["slider"]
    if slider:
        active = slider["active"]
        name = html.escape(slider["name"])
        value = html.escape(slider["labels"][active])
        parts.append(
            f'<div class="quatbook-slider">'
            f'<label for="{div_id}-range">{html.escape(slider["prefix"] or name + " = ")}</label>'
            f'<input type="range" id="{div_id}-range" min="0" max="{len(slider["labels"]) - 1}" step="1" value="{active}" '
            f'aria-valuetext="{name} = {value}">'
            f'<output for="{div_id}-range" aria-hidden="true">{value}</output>'
            f'<button type="button" class="quatbook-play" aria-label="Play: move {name} through its range">Play</button>'
            f"</div>"
        )
    return f'<div class="quatbook-controls">{"".join(parts)}</div>' if parts else ""


def _readouts_html(spec: dict) -> str:
    if not spec["readouts"]:
        return ""
    active = spec["slider"]["active"] if spec["slider"] else 0
    items = []
    for r, readout in enumerate(spec["readouts"]):
        shown = True
        if readout["trace"] is not None and spec["buttons"]:
            row = spec["buttons"][0]
            position = sum(1 for other in spec["readouts"][:r] if other["trace"] is not None)
            shown = row["readoutVisible"][row["active"]][position]
        alert = " quatbook-alert" if readout.get("alert", [False] * (active + 1))[min(active, len(readout["html"]) - 1)] else ""
        items.append(f'<div class="quatbook-readout{alert}"{"" if shown else " hidden"}>{readout["html"][min(active, len(readout["html"]) - 1)]}</div>')
    return f'<div class="quatbook-readouts" aria-live="polite">{"".join(items)}</div>'


def explorable_html(figure: dict, div_id: str, config: dict, fallback_js: str, format_version: int) -> str:
    """The HTML of one figure: its controls, the reserved box where plotly draws, its readouts, its data."""
    spec = explorable_spec(figure)
    spec["config"] = dict(config, modeBarButtonsToRemove=REMOVED_TOOLS)
    spec["fallback"] = fallback_js
    height = float(spec["layout"].get("height") or 450)
    narrow_height = float((spec["narrow"] or {}).get("height", height))

    bundle = bundle_for(trace_types(figure))
    return (
        f'<figure class="quatbook-explorable" id="{div_id}-box">'
        + _controls_html(div_id, spec)
        + f'<div id="{div_id}" class="quatbook-plotly" data-quatbook-figure="{format_version}" '
        f'data-quatbook-bundle="{bundle}" data-quatbook-traces="{",".join(sorted(trace_types(figure)))}" role="group" aria-label="{_figure_label(spec)}" style="height:{height:.0f}px; width:100%;"></div>'
        + _readouts_html(spec)
        + f'<style>@media (max-width: {NARROW_PX}px) {{ #{div_id} {{ height: {narrow_height:.0f}px !important; }} }}</style>'
        + f'<script type="text/plain" class="quatbook-spec" data-encoding="zlib base64">{pack_spec(spec)}</script>'
        + f"<script>{driver_js()}\nquatbookExplorable(document.getElementById({json.dumps(div_id)}));</script>"
        + "</figure>"
    )
