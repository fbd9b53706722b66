"""Sphinx extension: what the book's pages need for screen readers and keyboards (axe-core).

* A hidden code cell's "Show code cell content" toggle: MyST-NB names the ``<summary>``
  "Toggle hidden content" (aria-label), so a reader who says the words on screen to a voice
  control program cannot click it, and a screen reader announces other words than those shown
  (WCAG 2.5.3, label in name). The toggle here is the same without the aria-label: its name is
  its visible text.

The rest is in templates and CSS: ``book/_templates/search-button-field.html`` (the sidebar's
search button, named by its visible text), ``book/_templates/navbar-logo.html`` (the book's title
in a landmark) and ``book/_static/quatbook.css`` (link contrast in exercises).
"""

from __future__ import annotations

from html import escape

from myst_nb.sphinx_ import HideCodeCellNode, depart_HideCellInput
from sphinx.application import Sphinx


def visit_hidden_cell(self, node: HideCodeCellNode) -> None:
    """MyST-NB's ``visit_HideCellInput``, less the summary's aria-label."""
    classes = " ".join(node["classes"])
    self.body.append(f'<details class="admonition hide {classes}">\n<summary>\n')
    self.body.append(f'<p class="collapsed admonition-title">{escape(node["prompt_show"])}</p>\n')
    self.body.append(f'<p class="expanded admonition-title">{escape(node["prompt_hide"])}</p>\n')
    self.body.append("</summary>\n")


def setup(app: Sphinx) -> dict:
    app.setup_extension("myst_nb")
    app.add_node(HideCodeCellNode, override=True, html=(visit_hidden_cell, depart_HideCellInput))
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
