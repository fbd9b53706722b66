"""Sphinx extension: every asset of the HTML book is served by the book itself.

A default Jupyter Book build loads MathJax, require.js and the ipywidgets
manager from CDNs. ``_config.yml`` points MathJax at the vendored copy in
``book/_static/vendor/mathjax`` and turns the widget scripts off. This
extension does the rest:

* it copies plotly.js from the installed ``plotly`` package to
  ``_static/vendor/plotly/plotly.min.js`` (one shared copy for the whole book)
  and tells the pages that draw a plotly figure where it is (``window.quatbookPlotlyJs``);
  the figures of :func:`quatbook.interactive.show` load it and draw when they near the
  screen, so pages show their text and maths first;
* it drops duplicated inline scripts (sphinx-thebe adds its one twice, a page error)
  and the unused ipywidgets state that MyST-NB embeds;
* it warns (so ``-W`` fails the build) about any page that would still load a
  script or style sheet from another machine, or that embeds a live-widget
  output, which is a dead control without a kernel.
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

from sphinx.application import Sphinx
from sphinx.util import logging

logger = logging.getLogger(__name__)

PLOTLY_JS = "vendor/plotly/plotly.min.js"
#: A reference to another machine inside an HTML attribute that makes the browser fetch it.
_REMOTE_FETCH = re.compile(r"""<(?:script|img|link|iframe|source|audio|video)\b[^>]*?\b(?:src|href)\s*=\s*["']?(?:https?:)?//""", re.I)
_WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
_WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


def plotly_js_source() -> Path:
    """The minified plotly.js bundled in the installed plotly package."""
    import plotly

    path = Path(plotly.__file__).parent / "package_data" / "plotly.min.js"
    if not path.is_file():
        raise FileNotFoundError(f"plotly.min.js not found at {path}: reinstall the plotly package.")
    return path


def copy_plotly_js(app: Sphinx) -> None:
    """Put the one shared plotly.js into the output's _static folder (HTML builders only)."""
    if app.builder is None or app.builder.format != "html":
        return
    target = Path(app.outdir) / "_static" / PLOTLY_JS
    source = plotly_js_source()
    if target.is_file() and target.stat().st_size == source.stat().st_size and target.stat().st_mtime >= source.stat().st_mtime:
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(source, target)


def _is_remote(url: str) -> bool:
    return "://" in url or url.startswith("//")


def _tidy_scripts(context: dict) -> None:
    """Keep the first of identical scripts, and drop the saved ipywidgets state.

    sphinx-thebe registers its inline ``const THEBE_JS_URL = ...`` script twice, and
    declaring a ``const`` twice is a page error in the browser. MyST-NB embeds the
    notebook's widget state (tens of kB, images included) even when every widget cell
    is removed; with no widget manager on the page (``nb_ipywidgets_js: {}``) it is dead weight.
    """
    scripts = context.get("script_files")
    if not isinstance(scripts, list):
        return
    seen, unique = set(), []
    for script in scripts:
        attributes = getattr(script, "attributes", {}) or {}
        if attributes.get("type") == _WIDGET_STATE:
            continue
        key = (str(getattr(script, "filename", script) or ""), tuple(sorted(attributes.items())))
        if key not in seen:
            seen.add(key)
            unique.append(script)
    scripts[:] = unique


def _warn_stale_figures(body: str, pagename: str) -> None:
    """Figures from an older quatbook.interactive (kept by the execution cache) would not draw."""
    from quatbook.interactive import FIGURE_FORMAT

    if "* plotly.js v" in body:
        logger.warning(
            "page inlines plotly.js (several MB): display plotly figures with quatbook.interactive.show(fig).",
            location=pagename, type="offline", subtype="inline-plotly",
        )
    current = f'data-quatbook-figure="{FIGURE_FORMAT}"'
    drawn = body.count("Plotly.newPlot(")
    if drawn > body.count(current):
        logger.warning(
            f"{drawn - body.count(current)} plotly figure(s) not made by the current quatbook.interactive.show "
            "(stale outputs in the execution cache? delete _build/.jupyter_cache, or `jupyter-book clean --all .`; "
            "a bare plotly figure? end the cell with show(fig)).",
            location=pagename, type="offline", subtype="stale-figure",
        )


def page_assets(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    """Add plotly.js to pages with figures; warn about anything fetched from elsewhere."""
    if app.builder is None or app.builder.format != "html":
        return
    body = context.get("body", "") or ""
    _warn_stale_figures(body, pagename)
    if "Plotly.newPlot" in body:
        # The figures load it themselves, when one nears the screen or the page is idle.
        url = context["pathto"]("_static/" + PLOTLY_JS, 1)
        app.add_js_file(None, priority=100, body=f"window.quatbookPlotlyJs = {json.dumps(url)};")
    _tidy_scripts(context)
    for kind in ("script_files", "css_files"):
        for asset in context.get(kind, []):
            url = str(getattr(asset, "filename", asset))
            if _is_remote(url):
                logger.warning(
                    f"page loads a remote asset {url!r}: the book must work offline (serve it from _static).",
                    location=pagename,
                    type="offline",
                    subtype="remote-asset",
                )
    match = _REMOTE_FETCH.search(body)
    if match:
        logger.warning(
            f"page body fetches from another machine: {body[match.start():match.end() + 40]!r}",
            location=pagename,
            type="offline",
            subtype="remote-asset",
        )
    if _WIDGET_VIEW in body:
        logger.warning(
            "page shows an ipywidgets output, which is dead without a kernel: tag its cell "
            "`remove-cell, live-widget` and give it an `html-slider` plotly counterpart.",
            location=pagename,
            type="offline",
            subtype="dead-widget",
        )


def setup(app: Sphinx) -> dict:
    app.connect("builder-inited", copy_plotly_js)
    # Late priority: after the other extensions have added their per-page scripts.
    app.connect("html-page-context", page_assets, priority=900)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
