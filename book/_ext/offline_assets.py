"""Sphinx extension: every asset of the HTML book is served by the book itself.

A default Jupyter Book build loads MathJax, require.js and the ipywidgets
manager from CDNs. The book typesets its maths at build time instead
(``book/_ext/static_maths.py``), and ``_config.yml`` turns the widget scripts
off. This extension does the rest:

* it tells each page that draws a plotly figure which shared plotly.js to load
  (``window.quatbookPlotlyJs``): the smallest bundle that draws the trace types of the page's
  figures, from ``book/_static/vendor/plotly`` (basic 1.2 MB for 2D pages, gl3d 1.75 MB for 3D
  ones; see its SOURCE.txt), or the full plotly.js of the installed ``plotly`` package (4.8 MB,
  copied to ``_static/vendor/plotly/plotly.min.js``) for a type neither has. The figures of
  :func:`quatbook.plots.interactive.show` load it and draw when they near the screen, so pages show
  their text and maths first;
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
#: The partial bundles in book/_static/vendor/plotly, by the name quatbook.plots.explorable.bundle_for gives.
PLOTLY_BUNDLES = {"basic": "vendor/plotly/plotly-basic.min.js", "gl3d": "vendor/plotly/plotly-gl3d.min.js",
                  "full": PLOTLY_JS}
#: The trace types a figure of quatbook.plots.interactive.show draws, in its HTML.
_FIGURE_TRACES = re.compile(r'data-quatbook-traces="([a-z0-9,]*)"')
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
    _check_bundle_version(app)
    if target.is_file() and target.stat().st_size == source.stat().st_size and target.stat().st_mtime >= source.stat().st_mtime:
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(source, target)


def _check_bundle_version(app: Sphinx) -> None:
    """Warn when the vendored bundles are of another major version than the plotly package's plotly.js."""
    from plotly.offline import get_plotlyjs_version

    wanted = get_plotlyjs_version()
    for name, path in PLOTLY_BUNDLES.items():
        if name == "full":
            continue
        source = Path(app.srcdir) / "book" / "_static" / path
        header = source.read_text(encoding="utf-8", errors="replace")[:200] if source.is_file() else ""
        found = re.search(r"v(\d+)\.(\d+)\.(\d+)", header)
        if not found or found.group(1) != wanted.split(".")[0]:
            logger.warning(
                f"{source}: plotly.js {found.group(0) if found else '(missing)'}, but the plotly package makes figures "
                f"for plotly.js {wanted}: refresh the bundles (see book/_static/vendor/plotly/SOURCE.txt).",
                type="offline", subtype="plotly-version",
            )


def page_bundle(body: str) -> str:
    """The plotly.js bundle a page needs: the smallest that draws every trace type of its figures."""
    from quatbook.plots.explorable import bundle_for

    types = {t for match in _FIGURE_TRACES.finditer(body) for t in match.group(1).split(",") if t}
    return bundle_for(types) if types else "full"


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
    """Figures from an older quatbook.plots.interactive (kept by the execution cache) would not draw."""
    from quatbook.plots.interactive import FIGURE_FORMAT

    if "* plotly.js v" in body:
        logger.warning(
            "page inlines plotly.js (several MB): display plotly figures with quatbook.plots.interactive.show(fig).",
            location=pagename, type="offline", subtype="inline-plotly",
        )
    current = f'data-quatbook-figure="{FIGURE_FORMAT}"'
    drawn = body.count("Plotly.newPlot(")
    if drawn > body.count(current):
        logger.warning(
            f"{drawn - body.count(current)} plotly figure(s) not made by the current quatbook.plots.interactive.show "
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
        url = context["pathto"]("_static/" + PLOTLY_BUNDLES[page_bundle(body)], 1)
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
