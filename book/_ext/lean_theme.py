"""Sphinx extension: the theme's page shell, less what the book's pages never use.

pydata-sphinx-theme (under sphinx-book-theme) puts on every page:

* ``_static/scripts/fontawesome.js``, 1.5 MB of JavaScript that replaces each
  ``<i class="fa-…">`` icon with an inline SVG. The theme's CSS already draws those same
  icons from its icon font, so the script goes: ``book/_templates/layout.html`` drops its
  ``<script>`` tag with the ``without_scripts`` filter registered here;
* that icon font, ``fa-solid-900.woff2`` (156 kB, some 1,400 icons), of which the book shows
  a few dozen, and a CSS rule for each of some 1,900 icon names (86 kB of the theme's CSS). At
  the end of each build both are cut to the icons named in the pages' HTML and the theme's
  scripts, and every icon the theme's CSS draws by itself (admonition titles, external links,
  breadcrumbs, ...): a font of a few kB;
* ``searchtools.js``, ``language_data.js`` and ``searchindex.js`` (100 kB, loaded before the page
  is shown) for search-as-you-type, which this theme has turned off: its search field sends the
  reader to ``search.html``, which loads them itself. The template drops them from other pages.

* a pass over every code block, output and table that reads its size and sets its tab stop,
  block by block, so that the browser lays the whole page out again for each: seconds of a
  phone's time on a chapter, while the reader cannot scroll. ``book/_static/quatbook.js`` does
  the same job on the same blocks, reading every size before it sets any tab stop, and the
  theme's pass is turned off at the end of each build (``without_theme_tab_stops``);

and Jupyter Book adds sphinx-design's style sheet and script (62 kB) to every page: a page that
uses none of sphinx-design's components (none does today) goes without them.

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

#: The theme's CSS, and its solid icon font as that CSS names it (its @font-face: woff2, then ttf).
THEME_CSS = Path("_static/styles/pydata-sphinx-theme.css")
FONT_DIR = Path("_static/vendor/fontawesome/webfonts")
SOLID = "fa-solid-900"

#: The theme's script, its tab-stop pass as it starts (pydata-sphinx-theme 0.17, minified: the
#: blocks it looks at), and what replaces that: a selector that matches nothing.
THEME_JS = Path("_static/scripts/pydata-sphinx-theme.js")
_THEME_TAB_STOPS = 'document.querySelectorAll(["pre",".nboutput > .output_area",".cell_output > .output",".jp-RenderedHTMLCommon",".pst-scrollable-table-container"].join(", "))'
_NO_BLOCKS = 'document.querySelectorAll("quatbook-tab-stops-in-quatbook-js")'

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


#: sphinx-design's files, and the mark of its components in a page (their classes begin with sd-).
_SPHINX_DESIGN = ("sphinx-design.min.css", "design-tabs.js")
_SPHINX_DESIGN_CLASS = re.compile(r'class="(?:[^"]*\s)?sd-')


def without_unused_sphinx_design(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    """Drop sphinx-design's style sheet and script from a page that uses none of its components."""
    if _SPHINX_DESIGN_CLASS.search(context.get("body", "") or ""):
        return
    for key in ("css_files", "script_files"):
        files = context.get(key)
        if isinstance(files, list):  # the builder restores the full lists after each page
            files[:] = [f for f in files if not str(getattr(f, "filename", f) or "").endswith(_SPHINX_DESIGN)]


def register_filter(app: Sphinx) -> None:
    if hasattr(app.builder, "templates"):
        app.builder.templates.environment.filters["without_scripts"] = without_scripts


def _private_use(text: str) -> set[int]:
    """The icon code points (Unicode private use area) in a piece of CSS, written raw or as escapes."""
    text = _CSS_ESCAPE.sub(lambda m: chr(int(m.group(1), 16)) if int(m.group(1), 16) < 0x110000 else "", text)
    return {ord(c) for c in text if 0xE000 <= ord(c) <= 0xF8FF}


def _icon_class_names(selectors: str) -> set[str] | None:
    """The names of a rule that gives icon classes their glyph (``.fa-sun:before``), else None."""
    names = [_ICON_SELECTOR.fullmatch(s.strip()) for s in selectors.split(",")]
    return {name.group(1) for name in names} if all(names) else None


def names_in_use(outdir: Path) -> set[str]:
    """Every icon class (``fa-NAME``) named in an HTML page or a script of the output."""
    used = set()
    for path in list(outdir.rglob("*.html")) + list((outdir / "_static").rglob("*.js")):
        used |= set(_FA_NAME.findall(path.read_text(encoding="utf-8", errors="replace")))
    return used


def trim_icons(app: Sphinx, exception) -> None:
    """Keep only the icons the book shows, in the theme's CSS and in its solid icon font.

    A rule ``.fa-NAME:before {content: "\\f185"}`` stays in the theme's CSS when a page or a script
    names ``fa-NAME``; every other rule that draws an icon (``--pst-icon-…`` variables, admonition
    titles) stays too. The font keeps the glyphs of the rules that stay. Sphinx copies the theme's
    files afresh on every build, so this always starts from the full CSS and font.
    """
    if exception is not None or app.builder is None or app.builder.format != "html":
        return
    from fontTools import subset

    outdir = Path(app.outdir)
    used, points = names_in_use(outdir), set()

    def keep(rule: re.Match) -> str:
        names = _icon_class_names(rule.group(1))
        if names is not None and not names & used:
            return ""
        points.update(_private_use(rule.group(2)))
        return rule.group(0)

    for css in (outdir / "_static").rglob("*.css"):
        trimmed = _RULE.sub(keep, css.read_text(encoding="utf-8"))
        if css == outdir / THEME_CSS:
            css.write_text(trimmed, encoding="utf-8")

    fonts = [Path(d) / "static" / FONT_DIR.relative_to("_static") / f"{SOLID}.ttf" for d in app.builder.theme.get_theme_dirs()]
    source = next((font for font in fonts if font.is_file()), None)
    if source is None:
        logger.warning(f"the theme has no {SOLID}.ttf: the pages keep its full icon font", type="lean_theme")
        return
    options = subset.Options()
    options.layout_features = []  # no ligatures: the pages name icons by code point, not by word
    font = subset.load_font(str(source), options)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=points)
    subsetter.subset(font)
    for flavor, suffix in (("woff2", ".woff2"), (None, ".ttf")):
        options.flavor = flavor
        subset.save_font(font, str(outdir / FONT_DIR / f"{SOLID}{suffix}"), options)
    logger.info(f"icons: {len(points)} kept in {THEME_CSS} and {FONT_DIR / SOLID}.woff2")


def without_theme_tab_stops(app: Sphinx, exception) -> None:
    """Turn off the theme script's own tab-stop pass (quatbook.js makes the same tab stops).

    The pass is found by the exact list of blocks it looks at, in the theme's minified script;
    a theme whose script no longer has it is a build warning, so that a new version is looked at.
    """
    if exception is not None or app.builder is None or app.builder.format != "html":
        return
    script = Path(app.outdir) / THEME_JS
    text = script.read_text(encoding="utf-8") if script.is_file() else ""
    if _THEME_TAB_STOPS in text:
        script.write_text(text.replace(_THEME_TAB_STOPS, _NO_BLOCKS), encoding="utf-8")
    elif _NO_BLOCKS not in text:
        logger.warning(f"{THEME_JS}: the theme's tab-stop pass was not found; check lean_theme.py and "
                       "book/_static/quatbook.js against this version of pydata-sphinx-theme", type="lean_theme")


def setup(app: Sphinx) -> dict:
    app.connect("builder-inited", register_filter)
    app.connect("html-page-context", without_unused_sphinx_design)
    app.connect("build-finished", trim_icons)
    app.connect("build-finished", without_theme_tab_stops)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
