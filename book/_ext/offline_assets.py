"""Sphinx extension: every asset of the HTML book is served by the book itself.

A default Jupyter Book build loads MathJax, require.js and the ipywidgets
manager from CDNs. The book typesets its maths at build time instead
(``book/_ext/static_maths.py``), and ``_config.yml`` turns the widget scripts
off: the explorables (:mod:`quatbook.explorables`) reach the page as their own
``text/html``, which runs with no kernel. This extension does the rest:

* it drops duplicated inline scripts (sphinx-thebe adds its one twice, a page error)
  and the unused ipywidgets state that MyST-NB embeds;
* it warns (so ``-W`` fails the build) about any page that would still load a
  script or style sheet from another machine, or that embeds a widget view,
  which is a dead control without a kernel.
"""

from __future__ import annotations

import re

from sphinx.application import Sphinx
from sphinx.util import logging

logger = logging.getLogger(__name__)

#: A reference to another machine inside an HTML attribute that makes the browser fetch it.
_REMOTE_FETCH = re.compile(r"""<(?:script|img|link|iframe|source|audio|video)\b[^>]*?\b(?:src|href)\s*=\s*["']?(?:https?:)?//""", re.I)
_WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
_WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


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


def page_assets(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    """Tidy the page's scripts; warn about anything fetched from elsewhere."""
    if app.builder is None or app.builder.format != "html":
        return
    body = context.get("body", "") or ""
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
            "page shows an ipywidgets output, which is dead without a kernel: show an explorable "
            "(quatbook.explorables), whose text/html runs in the page, or remove the cell.",
            location=pagename,
            type="offline",
            subtype="dead-widget",
        )


def setup(app: Sphinx) -> dict:
    # Late priority: after the other extensions have added their per-page scripts.
    app.connect("html-page-context", page_assets, priority=900)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
