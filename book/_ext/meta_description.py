"""Sphinx extension: a ``<meta name="description">`` on every HTML page.

Search engines show it under the page's title (and Lighthouse's SEO audit asks for it). It is
the page's ``description`` in its front matter when there is one, else its first paragraph of
running text (not a box, a list or a table), with its maths written as plain text, cut to about
160 characters at a word. A page with no text of its own (the search page, the index) gets the
book's: its root page's.
"""

from __future__ import annotations

import re
from html import escape

from docutils import nodes
from sphinx.application import Sphinx

MAX_CHARS = 160

#: TeX commands written as the characters they stand for, or (functions) as their names; any
#: other command (\mathbf, \hat, \left, ...) only styles what follows it, and is dropped.
_TEX_FUNCTIONS = {"cos", "sin", "tan", "exp", "log", "ln", "arccos", "arcsin", "det", "min", "max"}
_TEX_SYMBOLS = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "theta": "θ", "lambda": "λ", "mu": "μ",
    "phi": "φ", "varphi": "φ", "psi": "ψ", "omega": "ω", "pi": "π", "Omega": "Ω", "Delta": "Δ",
    "times": "×", "cdot": "·", "dots": "…", "ldots": "…", "cdots": "…", "le": "≤", "ge": "≥",
    "ne": "≠", "neq": "≠", "pm": "±", "to": "→", "in": "∈", "perp": "⊥", "parallel": "∥",
}


def _tidy(text: str) -> str:
    """One space between words, none inside brackets or before punctuation (``[ θ /2 , v ]`` → ``[θ/2, v]``)."""
    text = re.sub(r"\s+([,.;:)\]/])", r"\1", re.sub(r"\s+", " ", text))
    return re.sub(r"([(\[/])\s+", r"\1", text).strip()


def tex_as_text(tex: str) -> str:
    r"""Inline TeX as plain text for a description: ``\cos\theta + i\sin\theta`` → ``cos θ + i sin θ``."""
    text = re.sub(r"\\[td]?frac\{([^{}]*)\}\{([^{}]*)\}", r"\1/\2", tex)
    text = re.sub(r"\\([A-Za-z]+)", lambda m: f" {_TEX_SYMBOLS.get(m.group(1), m.group(1) if m.group(1) in _TEX_FUNCTIONS else '')} ", text)
    return _tidy(re.sub(r"\\.|[{}_^]", "", text))


def _text(node: nodes.Node) -> str:
    if isinstance(node, nodes.math):
        return tex_as_text(node.astext())
    if isinstance(node, nodes.Text):
        return node.astext()
    return "".join(_text(child) for child in node.children)


def first_paragraph(doctree: nodes.document) -> str:
    """The text of the first paragraph that sits directly in a section (running text)."""
    for paragraph in doctree.findall(nodes.paragraph):
        if isinstance(paragraph.parent, nodes.section):
            return _tidy(_text(paragraph))
    return ""


def shorten(text: str, limit: int = MAX_CHARS) -> str:
    """``text`` cut at the last word that fits in ``limit`` characters (with an ellipsis)."""
    if len(text) <= limit:
        return text
    return text[: limit - 1].rsplit(" ", 1)[0].rstrip(",;:") + "…"


def add_description(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    if app.builder is None or app.builder.format != "html":
        return
    given = app.env.metadata.get(pagename, {}).get("description")
    text = str(given) if given else first_paragraph(doctree or app.env.get_doctree(app.config.root_doc))
    context["metatags"] = context.get("metatags", "") + f'\n    <meta name="description" content="{escape(shorten(text))}" />'


def setup(app: Sphinx) -> dict:
    app.connect("html-page-context", add_description)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
