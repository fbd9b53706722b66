"""Sphinx extension: the book's maths typeset when the book is built, not in the reader's browser.

Sphinx writes each formula as TeX in the page (``<span class="math">\\(…\\)</span>``,
``<div class="math">\\[…\\]</div>``) for MathJax to typeset in the browser. On a phone that
costs seconds of script (MathJax's 0.8 MB and its typesetting, which holds up scrolling) and
moves the text as formulas arrive. This extension runs the same MathJax (3.2.2, npm
``mathjax-full``, in ``book/_ext/mathjax``) once per build, in Node, over every page written:

* each formula becomes MathJax's CommonHTML markup, with hidden MathML beside it for screen
  readers, exactly where the TeX was; the page gets the style sheet for the characters it uses,
  whose fonts (MathJax's, from the same npm package) are copied to ``_static/mathjax/fonts``;
* a TeX error (an unknown macro, an unbalanced brace) is a build warning naming the page and
  the formula, so ``-W`` fails the build instead of showing MathJax's red error box;
* no page loads a MathJax script: the extension is the book's HTML math renderer
  (``html_math_renderer: static_mathjax`` in ``_config.yml``), so ``sphinx.ext.mathjax`` adds none.

Node and ``npm ci --prefix book/_ext/mathjax`` are needed to build (``make book`` does it).
"""

from __future__ import annotations

import hashlib
import html
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

from sphinx.application import Sphinx
from sphinx.errors import ExtensionError
from sphinx.ext import mathjax
from sphinx.util import logging

logger = logging.getLogger(__name__)

RENDERER = "static_mathjax"
TYPESET_JS = Path(__file__).parent / "mathjax" / "typeset.js"
MATHJAX = TYPESET_JS.parent / "node_modules" / "mathjax-full"
#: MathJax's web fonts for its CommonHTML output (Apache-2.0, like MathJax), and where the site has them.
FONT_SOURCE = MATHJAX / "es5" / "output" / "chtml" / "fonts" / "woff-v2"
FONTS = "_static/mathjax/fonts"
#: What typeset.js writes where the fonts' URL goes.
FONT_URL_PLACEHOLDER = "MJX-FONT-URL"

#: A formula's element as Sphinx writes it (a math role or block, or a text/latex cell output).
_MATH_ELEMENT = re.compile(r"""(<(span|div) class=(["'])[^"']*\bmath\b[^"']*\3[^>]*>)(.*?)(</\2>)""", re.S)
_INLINE_TEX = re.compile(r"\\\((.*?)\\\)", re.S)
_DISPLAY_TEX = re.compile(r"\\\[(.*?)\\\]", re.S)


def formulas_of(page_html: str) -> list[dict]:
    """The TeX of every formula in a page written by Sphinx, in order, with whether it is displayed."""
    found = []
    for element in _MATH_ELEMENT.finditer(page_html):
        display = element.group(2) == "div"
        for tex in (_DISPLAY_TEX if display else _INLINE_TEX).finditer(element.group(4)):
            found.append({"tex": html.unescape(tex.group(1)).strip(), "display": display})
    return found


def with_typeset_maths(page_html: str, typeset: list[str], css: str) -> str:
    """The page with each formula's TeX replaced by its markup (in the order of formulas_of) and
    the style sheet added to its head."""
    markup = iter(typeset)

    def replace_element(element: re.Match) -> str:
        pattern = _DISPLAY_TEX if element.group(2) == "div" else _INLINE_TEX
        inner = pattern.sub(lambda _tex: next(markup), element.group(4))
        return element.group(1) + inner + element.group(5)

    page_html = _MATH_ELEMENT.sub(replace_element, page_html)
    style = f'<style id="MJX-CHTML-styles">\n{css}</style>\n'
    return page_html.replace("</head>", style + "</head>", 1)


def typeset(pages: list[list[dict]]) -> list[dict]:
    """Run MathJax over the formulas of several pages at once: per page its markup, CSS and errors."""
    node = shutil.which("node")
    if node is None:
        raise ExtensionError("static_maths: Node.js is needed to typeset the maths (apt-get install nodejs; make book checks it).")
    if not MATHJAX.is_dir():
        raise ExtensionError(f"static_maths: MathJax is not installed: run `npm ci --prefix {TYPESET_JS.parent}` (make book does it).")
    request = json.dumps([{"formulas": formulas} for formulas in pages])
    result = subprocess.run([node, str(TYPESET_JS)], input=request, capture_output=True, text=True, encoding="utf-8")
    if result.returncode != 0:
        raise ExtensionError(f"static_maths: {TYPESET_JS.name} failed:\n{result.stderr[-2000:]}")
    return json.loads(result.stdout)


def copy_fonts(target: Path) -> None:
    """MathJax's fonts and its licence into the site (a browser fetches only the fonts a page uses)."""
    target.mkdir(parents=True, exist_ok=True)
    for font in FONT_SOURCE.glob("*.woff"):
        if not (target / font.name).is_file() or (target / font.name).stat().st_size != font.stat().st_size:
            shutil.copy2(font, target / font.name)
    shutil.copy2(MATHJAX / "LICENSE", target / "LICENSE")


def remember_page(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    app.quatbook_written_pages.add(pagename)


def typeset_written_pages(app: Sphinx, exception) -> None:
    """After the build: typeset the maths of every page written in it, in one run of MathJax."""
    if exception is not None or app.builder.format != "html":
        return
    pages = []
    for pagename in sorted(app.quatbook_written_pages):
        path = Path(app.builder.get_outfilename(pagename))
        if path.is_file():
            text = path.read_text(encoding="utf-8")
            formulas = formulas_of(text)
            if formulas:
                pages.append((pagename, path, text, formulas))
    app.quatbook_written_pages.clear()
    if not pages:
        return
    results = typeset([formulas for *_, formulas in pages])
    copy_fonts(Path(app.outdir) / FONTS)
    for (pagename, path, text, formulas), result in zip(pages, results):
        for error in result["errors"]:
            logger.warning(f"{pagename}: TeX error: {error}", type="quatbook", subtype="tex", location=pagename)
        fonts = os.path.relpath(Path(app.outdir) / FONTS, path.parent).replace(os.sep, "/")
        css = result["css"].replace(FONT_URL_PLACEHOLDER, fonts)
        path.write_text(with_typeset_maths(text, result["html"], css), encoding="utf-8")
    logger.info(f"static_maths: typeset {sum(len(p[3]) for p in pages)} formulas on {len(pages)} pages")


def typesetter_version() -> str:
    """typeset.js's hash and the installed MathJax's version."""
    package = MATHJAX / "package.json"
    mathjax_version = json.loads(package.read_text(encoding="utf-8"))["version"] if package.is_file() else "missing"
    return f"{hashlib.sha256(TYPESET_JS.read_bytes()).hexdigest()[:12]}-mathjax-{mathjax_version}"


def check_renderer(app: Sphinx, config) -> None:
    if config.html_math_renderer != RENDERER:
        raise ExtensionError(f"static_maths: set html_math_renderer: {RENDERER} in _config.yml (sphinx: config:).")


def setup(app: Sphinx) -> dict:
    app.quatbook_written_pages = set()  # the pages written in this build (html-page-context)
    app.add_html_math_renderer(RENDERER, (mathjax.html_visit_math, None), (mathjax.html_visit_displaymath, None))
    app.connect("config-inited", check_renderer)
    app.connect("html-page-context", remember_page)
    app.connect("build-finished", typeset_written_pages)
    # A new typeset.js or MathJax is a new version of this extension: Sphinx then writes every page again.
    return {"env_version": typesetter_version(), "parallel_read_safe": True, "parallel_write_safe": False}
