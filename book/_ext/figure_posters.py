"""Sphinx extension: a poster picture of every explorable figure, as it first appears.

An explorable figure (:mod:`quatbook.plots.explorable`) is drawn by plotly.js, which the page fetches
and runs when the figure nears the screen. Until then its reserved box shows the poster: a
picture of the very figure at its first step, in the reader's light or dark mode, laid out for a
desktop or for a phone. A printed
page shows the poster of a 3D figure too, as WebGL drawings do not print.

Posters are made at the end of each build, from the built pages: each page with a figure is
opened in headless Chromium (the browser the tests use, through Playwright) at the book's desktop
width and at a phone's, in light and in dark mode; every figure is drawn and its box photographed, and
the picture saved as WebP in ``_images/posters``, named by a hash of the figure's data, screen and
mode (an unchanged figure is not photographed again). The four posters go into the figure's box
as ``<img>``: the desktop light one is fetched with the page (it is also the printed one), the
others only when the reader's screen and mode show them.
Without Chromium the build warns, and ``-W`` makes that an error (``make book`` installs it).
"""

from __future__ import annotations

import hashlib
import io
import os
import re
from pathlib import Path

from sphinx.application import Sphinx
from sphinx.util import logging

logger = logging.getLogger(__name__)

CHROMIUM = "/usr/bin/chromium"
POSTERS = "_images/posters"
MODES = ("light", "dark")
#: The screens a figure is photographed on: the book's desktop width, where it has its wide
#: layout, and a phone's, where paired scenes stack (quatbook.plots.explorable.NARROW_PX).
SCREENS = {"wide": {"width": 1280, "height": 900}, "narrow": {"width": 390, "height": 844}}
POSTERS_OF_A_FIGURE = [(screen, mode) for screen in SCREENS for mode in MODES]
WEBP_QUALITY = 80
DRAW_TIMEOUT_MS = 60_000

#: A figure of quatbook.plots.explorable, from its box to its end: its id, and its whole HTML (data included).
_FIGURE = re.compile(r'<figure class="quatbook-explorable" id="(?P<id>[^"]+)-box">.*?</figure>', re.S)
_PLOT_DIV = '<div id="{id}" class="quatbook-plotly"'


def poster_name(figure_html: str, screen: str, mode: str) -> str:
    """The poster's file name: a hash of the figure's HTML (its data and script, not its random id), the screen and the mode."""
    figure_id = _FIGURE.match(figure_html).group("id")
    digest = hashlib.sha256(figure_html.replace(figure_id, "").encode("utf-8")).hexdigest()[:16]
    return f"{digest}-{screen}-{mode}.webp"


def _has_posters(figure_html: str) -> bool:
    return 'class="quatbook-poster' in figure_html


def figures_of(page_html: str) -> list[tuple[str, str]]:
    """(id, HTML) of each explorable figure on a page that has no poster yet."""
    return [(m.group("id"), m.group(0)) for m in _FIGURE.finditer(page_html) if not _has_posters(m.group(0))]


def with_posters(page_html: str, posters_url: str) -> str:
    """The page with each figure's posters inside its plotly box (before plotly draws there)."""

    def add(figure: re.Match) -> str:
        html = figure.group(0)
        if _has_posters(html):
            return html
        start = html.index(_PLOT_DIV.format(id=figure.group("id")))
        box_end = html.index("></div>", start) + 1
        # The wide light poster is fetched with the page (a few kB): a printed page shows it, and a
        # printer does not wait for a picture to load. The others only when the screen shows them.
        images = ""
        for screen, mode in POSTERS_OF_A_FIGURE:
            lazy = "" if (screen, mode) == ("wide", "light") else ' loading="lazy"'
            images += (f'<img class="quatbook-poster quatbook-poster-{mode} quatbook-poster-{screen}" '
                       f'src="{posters_url}/{poster_name(html, screen, mode)}" alt=""{lazy} decoding="async">')
        return html[:box_end] + images + html[box_end:]

    return _FIGURE.sub(add, page_html)


def photograph(pages: dict[Path, list[tuple[str, str]]], target: Path) -> int:
    """Draw every figure of these pages in headless Chromium on each screen, light and dark; save the missing posters."""
    from PIL import Image
    from playwright.sync_api import sync_playwright

    made = 0
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=["--no-sandbox"])
        try:
            for screen, mode in POSTERS_OF_A_FIGURE:
                context = browser.new_context(viewport=SCREENS[screen], color_scheme=mode)
                # Nothing leaves the machine while posters are made (the book is offline anyway).
                context.route("**/*", lambda route: route.continue_() if route.request.url.startswith("file:") else route.abort())
                for path, figures in pages.items():
                    wanted = [(div_id, html) for div_id, html in figures if not (target / poster_name(html, screen, mode)).is_file()]
                    if not wanted:
                        continue
                    page = context.new_page()
                    page.goto(path.as_uri())
                    for div_id, html in wanted:
                        box = page.locator(f"#{div_id}")
                        box.evaluate("e => e.scrollIntoView({block: 'center'})")  # draws its section too
                        page.wait_for_selector(f"#{div_id}[data-quatbook-drawn]", timeout=DRAW_TIMEOUT_MS)
                        page.mouse.move(0, 0)  # no hover label or toolbar in the picture
                        page.wait_for_timeout(300)
                        picture = Image.open(io.BytesIO(box.screenshot(type="png")))
                        picture.save(target / poster_name(html, screen, mode), "WEBP", quality=WEBP_QUALITY, method=6)
                        made += 1
                    page.close()
                context.close()
        finally:
            browser.close()
    return made


def remember_page(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    app.quatbook_poster_pages.add(pagename)


def add_posters(app: Sphinx, exception) -> None:
    """After the build: photograph the figures of every page written in it, and give them their posters."""
    if exception is not None or app.builder.format != "html":
        return
    pages, texts = {}, {}
    for pagename in sorted(app.quatbook_poster_pages):
        path = Path(app.builder.get_outfilename(pagename))
        text = path.read_text(encoding="utf-8") if path.is_file() else ""
        figures = figures_of(text)
        if figures:
            pages[path], texts[path] = figures, text
    app.quatbook_poster_pages.clear()
    if not pages:
        return
    if not Path(CHROMIUM).exists():
        logger.warning(f"figure_posters: no {CHROMIUM}, so the figures have no poster (apt-get install chromium; make book does it)",
                       type="quatbook", subtype="posters")
        return
    target = Path(app.outdir) / POSTERS
    target.mkdir(parents=True, exist_ok=True)
    made = photograph(pages, target)
    for path in pages:
        posters_url = os.path.relpath(target, path.parent).replace(os.sep, "/")
        path.write_text(with_posters(texts[path], posters_url), encoding="utf-8")
    logger.info(f"figure_posters: {sum(map(len, pages.values()))} figures on {len(pages)} pages, {made} posters made")


def setup(app: Sphinx) -> dict:
    app.quatbook_poster_pages = set()  # the pages written in this build (html-page-context)
    app.connect("html-page-context", remember_page)
    app.connect("build-finished", add_posters)
    return {"parallel_read_safe": True, "parallel_write_safe": False}
