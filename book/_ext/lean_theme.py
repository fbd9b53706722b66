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

The theme shows a page in "auto" mode (its default) until its deferred script has read the reader's
system setting and written ``data-theme="light"`` or ``"dark"``; until then no colour rule of its CSS
applies, so the first paint has black text, unbordered code blocks with a shorter line height, and a
code block near the top grows by some 6 px a moment later (a layout shift of 0.14 on an API page).
``THEME_BEFORE_FIRST_PAINT``, a line in the page's head, settles the theme the same way before the
page is drawn; the theme's script, when it runs, writes the same value again.

and Jupyter Book adds sphinx-design's style sheet and script (62 kB) to every page: a page that
uses none of sphinx-design's components (none does today) goes without them.

The theme's style sheets also carry all of Bootstrap 5 (forms, cards, carousels, ...) and MyST-NB's
carries ipywidgets' and jupyter-sphinx's rules: 386 kB of CSS on every page, most of it for things
the book never shows. At the end of each build PurgeCSS (``book/_ext/trim_css``, pinned in its
``package-lock.json``) drops every rule whose selector names a class, id or tag that is not a word
of some page or script of the build (``trim_unused_css``). The scripts count, so a class the
theme's JavaScript adds later (a menu's ``show``, a ``scrolled`` page) keeps its rules. A browser
test checks, in light and dark mode, that no element of the pages matches a rule the trim dropped.

A browser test (``tests/test_browser.py``) checks that every visible icon is drawn from the
icon font, in light and dark mode, and that no page loads fontawesome.js.
"""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import subprocess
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
#: The style sheets trimmed to what the book can use (glob patterns under the output folder).
TRIMMED_CSS = ("_static/styles/pydata-sphinx-theme.css", "_static/styles/sphinx-book-theme.css",
               "_static/mystnb.*.css", "_static/basic.css")
TRIM_JS = Path(__file__).resolve().parent / "trim_css" / "trim.mjs"
PURGECSS = TRIM_JS.parent / "node_modules" / "purgecss" / "package.json"
_THEME_TAB_STOPS = 'document.querySelectorAll(["pre",".nboutput > .output_area",".cell_output > .output",".jp-RenderedHTMLCommon",".pst-scrollable-table-container"].join(", "))'
_NO_BLOCKS = 'document.querySelectorAll("quatbook-tab-stops-in-quatbook-js")'

#: Settles the theme before the first paint, as the theme's script (pydata-sphinx-theme.js, setTheme)
#: does once it runs: the mode the reader chose ("light" or "dark"), or else what the system prefers.
THEME_BEFORE_FIRST_PAINT = """(function (root) {
  var mode = root.dataset.mode;
  root.dataset.theme = mode === "light" || mode === "dark" ? mode
    : window.matchMedia("(prefers-color-scheme: dark)").matches ? "dark" : "light";
})(document.documentElement);"""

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
    files on every build that writes a page, and ``start_from_whole_css`` puts the whole CSS back
    on a build that writes none, so this starts from the full CSS (the font trimmed last time keeps
    the same glyphs).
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


def untrimmed_css_folder(outdir: Path) -> Path:
    """Where a build keeps its style sheets as they were before trimming (beside its HTML folder)."""
    return outdir.parent / "untrimmed-css"


def trimmed_sheets(outdir: Path) -> list[Path]:
    """The build's style sheets that are trimmed (``TRIMMED_CSS``), in a fixed order."""
    return sorted(path for pattern in TRIMMED_CSS for path in outdir.glob(pattern))


def whole_copy(outdir: Path, sheet: Path) -> Path:
    """Where the whole (untrimmed) version of one of the build's sheets is kept."""
    return untrimmed_css_folder(outdir) / sheet.relative_to(outdir)


def trimmed_hash_file(whole_sheet: Path) -> Path:
    return whole_sheet.with_name(whole_sheet.name + ".trimmed-sha256")


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def start_from_whole_css(app: Sphinx, exception) -> None:
    """Keep the theme's whole style sheets beside the output, and put them back before trimming.

    A build with nothing out of date copies no theme file, so the output still holds the sheets
    trimmed last time (known by their hash); they are put back to whole, so that the trims start
    from the theme's CSS. The whole sheets are what the browser test compares the trimmed ones with.
    """
    if exception is not None or app.builder is None or app.builder.format != "html":
        return
    outdir = Path(app.outdir)
    for sheet in trimmed_sheets(outdir):
        whole_sheet = whole_copy(outdir, sheet)
        hash_file = trimmed_hash_file(whole_sheet)
        left_from_last_trim = (whole_sheet.is_file() and hash_file.is_file()
                               and hash_file.read_text().strip() == _sha256(sheet))
        if left_from_last_trim:
            shutil.copyfile(whole_sheet, sheet)
        else:  # Sphinx has just copied it from the theme
            whole_sheet.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(sheet, whole_sheet)
            hash_file.unlink(missing_ok=True)


def trim_unused_css(app: Sphinx, exception) -> None:
    """Drop the theme's CSS rules that nothing in the build can match (PurgeCSS; see the module's text)."""
    if exception is not None or app.builder is None or app.builder.format != "html":
        return
    outdir = Path(app.outdir)
    node = shutil.which("node")
    if node is None or not PURGECSS.is_file():
        logger.warning("lean_theme: the theme's CSS is left whole: it needs Node.js and PurgeCSS "
                       "(npm ci --prefix book/_ext/trim_css; make book does it)", type="lean_theme")
        return
    sheets = trimmed_sheets(outdir)
    content = [str(path) for path in outdir.rglob("*.html")] + [str(path) for path in (outdir / "_static").rglob("*.js")]
    result = subprocess.run([node, str(TRIM_JS)], input=json.dumps({"css": [str(sheet) for sheet in sheets], "content": content}),
                            capture_output=True, text=True, encoding="utf-8")
    if result.returncode != 0:
        logger.warning(f"lean_theme: PurgeCSS failed, the theme's CSS is left whole: {result.stderr.strip()[-500:]}", type="lean_theme")
        return
    report = json.loads(result.stdout)
    for sheet in sheets:  # what this build wrote, so that the next build knows the sheet if Sphinx leaves it
        trimmed_hash_file(whole_copy(outdir, sheet)).write_text(_sha256(sheet))
    before, after = sum(r["before"] for r in report), sum(r["after"] for r in report)
    logger.info(f"trimmed CSS: {len(report)} style sheets, {before / 1000:.0f} kB -> {after / 1000:.0f} kB")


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
    app.add_js_file(None, body=THEME_BEFORE_FIRST_PAINT, priority=1)  # first of the head's scripts
    app.connect("html-page-context", without_unused_sphinx_design)
    # The CSS is trimmed last, once every page is written as it will be served (static_maths adds
    # MathJax's elements, figure_posters the posters) and MyST-NB has copied its sheet (these run at
    # the default priority, 500): first the whole sheets are kept or put back, then the two trims.
    app.connect("build-finished", start_from_whole_css, priority=900)
    app.connect("build-finished", trim_icons, priority=910)
    app.connect("build-finished", trim_unused_css, priority=920)  # after trim_icons, which reads the full CSS
    app.connect("build-finished", without_theme_tab_stops)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
