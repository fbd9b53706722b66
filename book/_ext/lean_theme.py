"""Sphinx extension: the theme's page shell, less what the book's pages never use.

pydata-sphinx-theme (under sphinx-book-theme) puts on every page:

* ``_static/scripts/fontawesome.js``, 1.5 MB of JavaScript that replaces each
  ``<i class="fa-…">`` icon with an inline SVG. The theme's CSS already draws those same
  icons from its icon font, so the script goes: ``book/_templates/layout.html`` drops its
  ``<script>`` tag with the ``without_scripts`` filter registered here;
* that icon font, ``fa-solid-900.woff2`` (156 kB, some 1,400 icons), of which the book shows
  a few dozen. At the end of each build the font in the output is replaced by a subset that
  keeps the icons named in the pages' HTML and the theme's scripts, and every icon the theme's
  CSS draws by itself (admonition titles, external links, breadcrumbs, ...): a few kB;
* ``searchtools.js``, ``language_data.js`` and ``searchindex.js`` (100 kB, loaded before the page
  is shown) for search-as-you-type, which this theme has turned off: its search field sends the
  reader to ``search.html``, which loads them itself. The template drops them from other pages.

A browser test (``tests/test_browser.py``) checks that every visible icon is drawn from the
icon font, in light and dark mode, and that no page loads fontawesome.js.
"""

from __future__ import annotations

import re
from pathlib import Path

from markupsafe import Markup
from sphinx.application import Sphinx
from sphinx.util import logging

logger = logging.getLogger(__name__)

#: The solid icon font, as the output's theme CSS names it (its @font-face: woff2, then ttf).
FONT_DIR = Path("_static/vendor/fontawesome/webfonts")
SOLID = "fa-solid-900"

#: One CSS rule: its selectors and its declarations (the theme's CSS is minified, with no nesting
#: left but @media/@supports wrappers, whose inner rules this still finds).
_RULE = re.compile(r"([^{}]+)\{([^{}]*)\}")
_ICON_SELECTOR = re.compile(r"\.fa-([a-z0-9-]+):(?:before|after)")
_CSS_ESCAPE = re.compile(r"\\([0-9a-fA-F]{1,6})\s?")
_FA_NAME = re.compile(r"\bfa-([a-z0-9-]+)")


def without_scripts(html: str, *names: str) -> Markup:
    """``html`` without its ``<script src=…>`` tags that load one of ``names`` (a template filter).

    A name matches the end of the path, with or without the theme's ``?digest=`` query:
    ``without_scripts(super(), "scripts/fontawesome.js")``.
    """
    alternatives = "|".join(re.escape(name) for name in names)
    tag = re.compile(rf'\s*<script\b[^>]*\bsrc="(?:[^"]*/)?(?:{alternatives})(?:\?[^"]*)?"[^>]*>\s*</script>')
    return Markup(tag.sub("", str(html)))


def register_filter(app: Sphinx) -> None:
    if hasattr(app.builder, "templates"):
        app.builder.templates.environment.filters["without_scripts"] = without_scripts


def _private_use(text: str) -> set[int]:
    """The icon code points (Unicode private use area) in a piece of CSS, written raw or as escapes."""
    text = _CSS_ESCAPE.sub(lambda m: chr(int(m.group(1), 16)) if int(m.group(1), 16) < 0x110000 else "", text)
    return {ord(c) for c in text if 0xE000 <= ord(c) <= 0xF8FF}


def icons_in_use(outdir: Path) -> set[int]:
    """The code points of every icon the built book can show.

    From the theme's CSS: ``.fa-NAME:before {content: "\\f185"}`` maps class names to code points,
    and every other rule's icons (``--pst-icon-…`` variables, admonition titles) are always kept.
    A class name counts when it appears in an HTML page or a script of the output.
    """
    by_name: dict[str, set[int]] = {}
    always: set[int] = set()
    for css in (outdir / "_static").rglob("*.css"):
        for selectors, body in _RULE.findall(css.read_text(encoding="utf-8", errors="replace")):
            points = _private_use(body)
            if not points:
                continue
            names = [_ICON_SELECTOR.fullmatch(s.strip()) for s in selectors.split(",")]
            if all(names):
                for name in names:
                    by_name.setdefault(name.group(1), set()).update(points)
            else:
                always |= points
    used = set()
    for path in list(outdir.rglob("*.html")) + list((outdir / "_static").rglob("*.js")):
        used |= set(_FA_NAME.findall(path.read_text(encoding="utf-8", errors="replace")))
    return always.union(*(by_name.get(name, set()) for name in used))


def subset_icon_font(app: Sphinx, exception) -> None:
    """Replace the output's solid icon font (woff2 and ttf) by the icons the book uses."""
    if exception is not None or app.builder is None or app.builder.format != "html":
        return
    from fontTools import subset

    outdir = Path(app.outdir)
    fonts = [Path(d) / "static" / FONT_DIR.relative_to("_static") / f"{SOLID}.ttf" for d in app.builder.theme.get_theme_dirs()]
    source = next((font for font in fonts if font.is_file()), None)
    if source is None:
        logger.warning(f"the theme has no {SOLID}.ttf: the pages keep its full icon font", type="lean_theme")
        return
    points = icons_in_use(outdir)
    options = subset.Options()
    options.layout_features = []  # no ligatures: the pages name icons by code point, not by word
    font = subset.load_font(str(source), options)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=points)
    subsetter.subset(font)
    for flavor, suffix in (("woff2", ".woff2"), (None, ".ttf")):
        options.flavor = flavor
        subset.save_font(font, str(outdir / FONT_DIR / f"{SOLID}{suffix}"), options)
    logger.info(f"icon font: {len(points)} icons kept in {FONT_DIR / SOLID}.woff2")


def setup(app: Sphinx) -> dict:
    app.connect("builder-inited", register_filter)
    app.connect("build-finished", subset_icon_font)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
