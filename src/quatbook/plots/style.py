"""How big the book's static figures are drawn, and in which format they reach the page.

A figure is drawn once and shown at every screen width: at its own size on a desktop, and shrunk
to the column on a phone. On a 390 px phone that column is about 342 CSS px wide inside a captioned
figure (358 px without a caption), and the figure's text shrinks with it. So the static figures
are drawn at most :data:`WIDTH` inches wide (432 CSS px; panels that sat side by side are stacked
in a column instead), with no text under :data:`SMALLEST_PT` points. A 9 pt label then shows

* 12 CSS px tall on a desktop (the figure at its own size: 1 pt = 4/3 CSS px), and
* 9 × 4/3 × 342 / 432 ≈ 9.5 CSS px tall on the phone, just above the 9 px the browser test asks for
  (``tests/test_browser.py::test_static_figures_are_readable_on_a_phone``).

matplotlib's own sizes (10 pt for ticks, labels and legends, 12 pt for titles) all pass; only
explicit smaller sizes would not.

The figures go to the page as SVG (:func:`svg_figures`): vectors stay sharp on a HiDPI screen and at
any zoom, and they weigh about what a PNG does (a few tens of kB, far less when the server
compresses them). Their text is drawn as glyph outlines (matplotlib's ``svg.fonttype = "path"``),
so a phone without matplotlib's DejaVu fonts shows the very picture the book was checked with.
"""

from __future__ import annotations

import matplotlib

#: The widest a static figure is drawn, in inches (432 CSS px at its own size).
WIDTH = 4.5
#: The smallest text of a static figure, in points (ticks, legends, notes beside arrows).
SMALLEST_PT = 9


def svg_figures() -> None:
    """Show this notebook's matplotlib figures as SVG instead of PNG (call it once, in the setup cell).

    It sets IPython's ``InlineBackend.figure_formats``, as the magic
    ``%config InlineBackend.figure_formats = ['svg']`` does: on matplotlib's inline backend if it is
    loaded, and in the shell's configuration for when it loads (this call loads nothing itself, so
    when pyplot draws first is left as it was). The SVGs carry no date and have fixed internal ids
    (``svg.hashsalt``), so the same figure gives the same file on every build. Outside IPython it
    does nothing.
    """
    from IPython import get_ipython
    from traitlets.config import Config

    shell = get_ipython()
    if shell is None:
        return
    matplotlib.rcParams["svg.fonttype"] = "path"  # matplotlib's default, said out loud: glyph outlines
    matplotlib.rcParams["svg.hashsalt"] = "quatbook"
    config = Config()
    config.InlineBackend.figure_formats = {"svg"}
    config.InlineBackend.print_figure_kwargs = {"bbox_inches": "tight", "metadata": {"Date": None}}
    shell.config.merge(config)  # for the inline backend when it loads
    for configurable in shell.configurables:  # and for the one already loaded
        configurable.update_config(config)


def phone_problems(fig) -> list[str]:
    """What would make ``fig`` hard to read on a phone, in words (empty when nothing would).

    The figure is saved as the book saves it (a tight box with a 0.1 in margin all round), so it may
    be at most :data:`WIDTH` + 0.2 inches wide, and every text it shows, tick labels included, must
    be at least :data:`SMALLEST_PT` points. The browser test checks the same on the built pages.
    """
    import io
    import re

    from matplotlib.text import Text

    svg = io.BytesIO()
    fig.savefig(svg, format="svg", bbox_inches="tight")  # draws the figure, so its tick labels exist
    width_pt = float(re.search(rb'<svg[^>]*\swidth="([\d.]+)pt"', svg.getvalue()).group(1))
    problems = []
    if width_pt / 72 > WIDTH + 0.2 + 1e-6:
        problems.append(f"{width_pt / 72:.2f} in wide as saved; at most {WIDTH + 0.2:g} in fits a phone")
    for text in fig.findobj(Text):
        if text.get_visible() and text.get_text().strip() and text.get_fontsize() < SMALLEST_PT:
            problems.append(f"{text.get_text()!r} is {text.get_fontsize():g} pt; at least {SMALLEST_PT} pt is readable on a phone")
    return problems
