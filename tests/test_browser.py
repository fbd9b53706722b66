"""The built HTML book in a real browser with the network cut off.

For every page that ``_toc.yml`` lists: no page or console error, no request
leaves the machine, MathJax rendered the maths, every figure's slider moves and
changes its figure, images and figures appear, no dead ipywidget is shown, and on a
390 px phone no formula runs off the screen or needs sideways scrolling. The search page finds "quaternion".
On a 390 px phone every static figure's text is at least 9 CSS px tall, no PNG figure is blurry on
a 2× screen, and in dark mode the figures keep their colours on a white card.

The book is built first when ``_build/html`` is missing or older than a source
(see ``tests/browser_support.py``); set ``QUATBOOK_HTML`` to test another build,
and ``QUATBOOK_BOOK`` to another book root (whose ``_toc.yml`` lists the pages).

The last tests feed the same checks small hand-made pages that are broken on
purpose, so that a check which cannot fail would show up here.
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import pytest

from browser_support import (
    LAYOUT_SHIFT_LIMIT,
    MIN_FIGURE_TEXT_PX,
    AXE_JS,
    PHONE,
    REPO,
    VIEWPORT,
    LocalServer,
    AXE_COLOUR_RULES,
    OfflineContext,
    axe_violations,
    check_page,
    check_search,
    description_problems,
    draw_figures,
    ensure_build,
    figures_on_a_phone,
    header_icon_problems,
    icon_problems,
    launch_chromium,
    layout_shift_while_scrolling,
    open_everything,
    page_url_path,
    printed_page_problems,
    render_every_section,
    scroll_to,
    search_from_page,
    source_pages,
    toc_pages,
    visible_search_controls,
)
from browser_support import _search_results  # noqa: E402 - a private helper, shared with check_search

#: Every test here opens the built book (or hand-made pages) in Chromium.
pytestmark = pytest.mark.book

BOOK = Path(os.environ.get("QUATBOOK_BOOK", REPO)).resolve()
PAGES = toc_pages(BOOK)
#: The API reference's pages of module source (viewcode's "[source]" links), which no _toc.yml lists.
SOURCE_PAGES = source_pages(BOOK)


@pytest.fixture(scope="session")
def book_build():
    return ensure_build(BOOK)


@pytest.fixture(scope="session")
def site(book_build):
    with LocalServer(book_build.html) as server:
        yield server


@pytest.fixture(scope="session")
def browser():
    playwright_api = pytest.importorskip("playwright.sync_api")
    with playwright_api.sync_playwright() as playwright:
        browser = launch_chromium(playwright)
        yield browser
        browser.close()


@pytest.fixture
def offline(browser):
    context = OfflineContext(browser)
    yield context
    context.close()


# ------------------------------------------------------------------------------ the book
def test_book_build_is_clean(book_build):
    if not book_build.built_now:
        pytest.skip(f"reused the fresh build in {book_build.html}")
    assert book_build.returncode == 0, f"jupyter-book build -W failed:\n{book_build.log_tail}"


@pytest.mark.parametrize("page", PAGES + SOURCE_PAGES)
def test_page_works_offline(page, site, offline):
    report = check_page(offline, site.url + page_url_path(page))
    problems = report.problems()
    assert not problems, f"{page}:\n  " + "\n  ".join(problems)


@pytest.mark.parametrize("page", PAGES)
def test_static_figures_are_readable_on_a_phone(page, site, offline, book_build):
    """At 390 px no static figure shows text under 9 CSS px, and none is a PNG too coarse for a 2× screen."""
    figures = figures_on_a_phone(offline, site.url + page_url_path(page))
    # The only images in a chapter's _images/ are its code cells' figures and, in _images/posters/, the
    # posters of its live figures (book/_ext/figure_posters.py): the browser must find every figure.
    html = (Path(book_build.html) / page_url_path(page)).read_text(encoding="utf-8")
    static = html.count('src="../_images/') - html.count('src="../_images/posters/')
    assert len(figures) == static, f"{page}: found {len(figures)} figures in the page"
    problems = [problem for figure in figures for problem in figure.problems()]
    assert not problems, f"{page}:\n  " + "\n  ".join(problems)


def test_static_figures_keep_their_colours_and_size_in_dark_mode(site, offline):
    """Dark mode puts no dimming filter on a figure, keeps it on white, and keeps its text as big as in light mode."""
    url = site.url + page_url_path("book/01-complex-numbers")
    light, dark = (figures_on_a_phone(offline, url, theme) for theme in ("light", "dark"))
    assert dark and len(dark) == len(light)
    for lit, dim in zip(light, dark):
        assert dim.filter == "none", f"dark mode filters the figure: {dim.filter}"
        assert dim.background == "rgb(255, 255, 255)", f"dark mode puts the figure on {dim.background}"
        assert dim.smallest_text()[1] == pytest.approx(lit.smallest_text()[1], rel=0.01)


def test_search_page_finds_quaternion(site, offline):
    results, errors = check_search(offline, site.url, "quaternion")
    assert not errors, errors
    assert results > 0, "search.html?q=quaternion found nothing"
    assert not offline.external(), offline.external()


def test_a_served_search_fetches_the_pages_of_its_first_results_only(site, offline):
    """Excerpts for the first results only (each is a fetch of that result's whole page), titles for the rest."""
    from search_from_disk import EXCERPTS

    page = offline.context.new_page()
    fetched = []
    page.on("request", lambda request: fetched.append(request.url) if request.resource_type == "fetch" else None)
    try:
        page.goto(site.url + "search.html?q=quaternion", wait_until="load")
        results = _search_results(page)
        page.wait_for_timeout(1000)  # the excerpts' fetches follow the list
        excerpts = page.locator("#search-results p.context").count()
    finally:
        page.close()
    # (a result that is an API entry shows its own description: no fetch, no excerpt)
    assert 0 < len(fetched) == excerpts <= EXCERPTS < results, (results, len(fetched), excerpts)


def test_on_a_phone_the_query_clears_the_search_icon_and_no_pill_floats_over_the_page(site, browser):
    """The search field's text starts after its magnifier; scrolling back up, no "Back to top" pill covers the text."""
    context, tab = _open(browser, site.url + page_url_path("book/05-rotations"), PHONE, "light")
    try:
        tab.locator("button.search-button").first.click()
        tab.keyboard.type("slerp")
        icon, field = (tab.evaluate(f"document.querySelector('#pst-search-dialog {what}').getBoundingClientRect().{side}")
                       for what, side in (("form i", "right"), ("form input", "left")))
        text_starts = field + float(tab.evaluate("parseFloat(getComputedStyle(document.querySelector('#pst-search-dialog form input')).paddingLeft)"))
        assert text_starts >= icon, (icon, text_starts)
        tab.keyboard.press("Escape")
        tab.mouse.wheel(0, 4000)
        tab.wait_for_timeout(300)
        tab.mouse.wheel(0, -600)  # the theme shows its pill when the reader scrolls up
        tab.wait_for_timeout(500)
        assert not tab.locator("#pst-back-to-top").is_visible()
    finally:
        context.close()


#: How far the ink of chapter 8's R(q) may come to the edge of the column, in CSS px.
ROTATION_MATRIX_ROOM = 8

_INK_OF_R_JS = """() => {
  const para = [...document.querySelectorAll('article p')].find((p) => p.textContent.includes('Putting the three columns side by side'));
  let block = para.nextElementSibling;
  while (block && !block.matches('div.math')) block = block.nextElementSibling;
  const column = block.getBoundingClientRect();
  const ink = Math.max(...[...block.querySelectorAll('mjx-container > mjx-math *')].map((e) => e.getBoundingClientRect().right));
  const container = block.querySelector('mjx-container');
  return { column_right: column.right, ink_right: ink, scrolls: container.scrollWidth > container.clientWidth + 1 };
}"""


@pytest.mark.parametrize("viewport", [VIEWPORT, PHONE], ids=["1280px", "390px"])
def test_chapter_8s_rotation_matrix_fits_the_column_with_room_to_spare(site, browser, viewport):
    """R(q) in terms of q's components, the widest matrix of the book: every glyph of it, the closing bracket
    too, ends inside the column, with room to spare, and it needs no sideways scrolling. (Written out entry by
    entry it reached 366 px of the column's 374 at 390 px, in small type; the general check only sees scrolling.)"""
    context, page = _open(browser, site.url + page_url_path("book/08-quaternions-matrices-euler-angles"), viewport)
    try:
        render_every_section(page)
        found = page.evaluate(_INK_OF_R_JS)
    finally:
        context.close()
    assert not found["scrolls"], found
    assert found["ink_right"] <= found["column_right"] - ROTATION_MATRIX_ROOM, found


@pytest.mark.parametrize("page", [p for p in PAGES if p.split("/")[-1][:2] in {"04", "05", "06", "08", "09"}])
def test_a_fast_fling_on_a_phone_shifts_no_layout(page, site, browser):
    """Flung through at 3000 px a frame (about 190 000 px/s) on a phone, a chapter with figures keeps its
    layout: its figures are drawn as the page is read, at their own height (CLS was 0.7–0.8 in ch. 4 and 6
    when plotly drew each figure as it neared the screen)."""
    context = OfflineContext(browser, viewport=PHONE)
    try:
        tab = context.context.new_page()
        tab.goto(site.url + page_url_path(page), wait_until="load")
        shift, cause = layout_shift_while_scrolling(tab, pixels_per_step=3000, pause_ms=16)
    finally:
        context.close()
    assert shift <= LAYOUT_SHIFT_LIMIT, (shift, cause)


def test_search_page_finds_nothing_for_a_word_not_in_the_book(site, offline):
    results, errors = check_search(offline, site.url, "zyzzyvaquux")
    assert (results, errors) == (0, [])


def test_search_page_works_from_disk(book_build, offline):
    """search.html opened as a file (no server): results, and no "Failed to fetch" for their excerpts."""
    results, errors = check_search(offline, Path(book_build.html).as_uri() + "/", "slerp")
    assert errors == []
    assert results > 0, "search.html?q=slerp from disk found nothing"


def test_the_launch_menu_shows_only_where_it_can_work(book_build, site, browser):
    """Binder and Colab need the network: the launch menu is hidden offline and from disk, and shows again online."""
    context = OfflineContext(browser)  # other hosts are blocked, but the browser believes it is online
    shown = "() => { const m = document.querySelector('.dropdown-launch-buttons'); return !!m && m.checkVisibility(); }"
    try:
        tab = context.context.new_page()
        tab.goto(site.url + "book/05-rotations.html", wait_until="load")
        assert tab.evaluate(shown), "the launch menu is hidden on a served page with the network up"
        context.context.set_offline(True)
        tab.wait_for_function(f"() => !({shown})()")
        context.context.set_offline(False)
        tab.wait_for_function(shown)
        tab.goto((Path(book_build.html) / "book" / "05-rotations.html").as_uri(), wait_until="load")
        assert tab.locator(".dropdown-launch-buttons").count() == 1 and not tab.evaluate(shown), \
            "the launch menu shows in the copy opened from disk"
    finally:
        context.close()


@pytest.mark.parametrize("where", ["served", "disk"])
def test_search_field_of_a_chapter_page(where, book_build, site, offline):
    """A reader on a chapter clicks the search button, types slerp, presses Enter: the results page."""
    page = page_url_path(PAGES[len(PAGES) // 2])
    base = site.url if where == "served" else Path(book_build.html).as_uri() + "/"
    landed, results, errors = search_from_page(offline, base + page, "slerp")
    assert errors == []
    assert landed.startswith(base + "search.html?q=slerp") and results > 0, (landed, results)


def test_no_page_loads_plotly_and_each_figure_is_drawn_by_its_own_script(book_build):
    """The figures are explorables: each page holds its figures' scripts and no plotly.js is built or fetched."""
    html = Path(book_build.html)
    assert not (html / "_static" / "vendor" / "plotly").exists()
    figures = 0
    for page in PAGES:
        text = (html / page_url_path(page)).read_text(encoding="utf-8")
        assert "plotly" not in text.lower(), f"{page} still speaks of plotly"
        hosts = text.count('class="qb-explorable-page"')
        assert text.count("render({ model: pageModel(") == hosts, page
        figures += hosts
    assert figures >= 14, figures  # chapters 1–9: every figure a reader grabs


# ------------------------------------------------------------- the trimmed theme CSS
#: The rules PurgeCSS dropped (lean_theme.trim_unused_css) that some element of the page matches.
#: Both sheets are parsed by the browser itself; a rule is one selector of a selector list (PurgeCSS
#: drops a list's selectors one by one), with its declarations and the @media/@supports around it.
#: A selector is tried with its states (:hover, :focus, ...) and pseudo-elements (::before, ...)
#: taken off, so a dropped ".menu a:hover" is caught by the ".menu a" that the page has; @media
#: conditions are ignored, so one screen width stands for all.
_DROPPED_BUT_MATCHING_JS = r"""([whole, trimmed]) => {
  const topLevel = (list) => {  // "a, b:is(c, d)" -> ["a", "b:is(c, d)"]
    const parts = []; let depth = 0, start = 0;
    for (let i = 0; i < list.length; i++) {
      const c = list[i];
      if (c === '(' || c === '[') depth++; else if (c === ')' || c === ']') depth--;
      else if (c === ',' && depth === 0) { parts.push(list.slice(start, i).trim()); start = i + 1; }
    }
    parts.push(list.slice(start).trim());
    return parts;
  };
  const rules = (text) => {
    const sheet = new CSSStyleSheet(); sheet.replaceSync(text);
    const out = [];
    const walk = (list, context) => { for (const r of list) {
      if (r instanceof CSSStyleRule) topLevel(r.selectorText).forEach(selector =>
        out.push({selector, key: context + '|' + selector + '{' + r.style.cssText + '}'}));
      else if (r.cssRules) walk(r.cssRules, context + '@' + (r.conditionText || r.cssText.slice(0, 40)));
    } };
    walk(sheet.cssRules, '');
    return out;
  };
  const stateless = s => s.replace(/::?(before|after|placeholder|marker|selection|first-line|first-letter|backdrop|file-selector-button|-webkit-[a-z-]+|-moz-[a-z-]+)\b(\([^)]*\))?/g, '')
    .replace(/:(hover|focus|focus-visible|focus-within|active|visited|target|checked|disabled|indeterminate|invalid|placeholder-shown)\b/g, '');
  const kept = new Set(rules(trimmed).map(r => r.key));
  const dropped = rules(whole).filter(r => !kept.has(r.key));
  const matching = [], untestable = [];
  for (const r of dropped) {
    const selector = stateless(r.selector).replace(/(^|[\s>+~(,])(?=$|[\s>+~),])/g, '$1*');
    try { if (document.querySelector(selector)) matching.push(r.selector); }
    catch (e) { untestable.push(r.selector); }
  }
  return {whole: rules(whole).length, kept: kept.size, dropped: dropped.length, matching: [...new Set(matching)], untestable};
}"""


@pytest.mark.parametrize("scheme", ["light", "dark"])
@pytest.mark.parametrize("page", ["book/intro", "book/04-quaternion-algebra", "book/06-slerp", "book/teachers-guide",
                                  "book/api/quaternion", "_modules/quatbook/quaternion", "search"])
def test_the_css_rules_trimmed_away_match_no_element(page, scheme, site, browser, book_build):
    """lean_theme.trim_unused_css drops the theme's rules that nothing can match: no element of the
    page, every section rendered and every collapsed block opened, may match a rule it dropped.
    This checks the page as loaded (and opened); elements that the theme's scripts add later keep
    their rules through PurgeCSS reading the scripts too, which this test does not see."""
    from lean_theme import TRIMMED_CSS, trimmed_sheets, whole_copy  # book/_ext is on the path (see static_maths below)

    html = Path(book_build.html)
    sheets = trimmed_sheets(html)
    pairs = [(whole_copy(html, sheet).read_text(encoding="utf-8"), sheet.read_text(encoding="utf-8")) for sheet in sheets]
    assert pairs, f"none of {TRIMMED_CSS} in {html}"
    url = site.url + (page_url_path(page) if page != "search" else "search.html?q=slerp")
    context, tab = _open(browser, url, VIEWPORT, scheme)
    try:
        if page == "search":
            assert _search_results(tab) > 0, "the search for slerp found nothing"
        render_every_section(tab)
        open_everything(tab)
        results = [tab.evaluate(_DROPPED_BUT_MATCHING_JS, pair) for pair in pairs]
    finally:
        context.close()
    assert sum(result["dropped"] for result in results) > 1000, results  # the trim happened
    for sheet, result in zip(sheets, results):
        assert result["kept"] > 0, (sheet.name, result)
        assert not result["untestable"], f"{sheet.name}: selectors the test cannot try: {result['untestable'][:10]}"
        assert not result["matching"], f"{sheet.name}: {len(result['matching'])} dropped rules match the page: {result['matching'][:10]}"


# ------------------------------------------------------------- the page shell
#: The screens a reader may have: a desktop and a phone, each in light and in dark mode.
SCREENS = [(VIEWPORT, "light"), (VIEWPORT, "dark"), (PHONE, "light"), (PHONE, "dark")]
SCREEN_IDS = [f"{v['width']}px-{scheme}" for v, scheme in SCREENS]


def _open(browser, url: str, viewport: dict = VIEWPORT, color_scheme: str = "light"):
    """A page loaded offline on the given screen, fonts ready (close its .context when done)."""
    context = OfflineContext(browser, viewport=viewport, color_scheme=color_scheme)
    page = context.context.new_page()
    page.goto(url, wait_until="load")
    page.evaluate("document.fonts.ready.then(() => true)")
    return context, page


def _problems_on(browser, url, check, viewport: dict = VIEWPORT, color_scheme: str = "light"):
    """``check(page)`` on the page at ``url``, opened with ``_open``."""
    context, page = _open(browser, url, viewport, color_scheme)
    try:
        return check(page)
    finally:
        context.close()


@pytest.mark.parametrize("screen", SCREENS, ids=SCREEN_IDS)
@pytest.mark.parametrize("page", [PAGES[0], PAGES[len(PAGES) // 2], "search"])
def test_theme_icons_show(page, screen, site, browser):
    """Search, mode, sidebar, launch, download and fullscreen icons, without fontawesome.js."""
    viewport, scheme = screen
    context, tab = _open(browser, site.url + page_url_path(page), viewport, scheme)
    try:
        assert tab.evaluate("document.documentElement.dataset.theme") == scheme
        problems = header_icon_problems(tab)
    finally:
        context.close()
    assert not problems, "\n".join(problems)


#: The figures' ink, to see when a change of theme has reached every figure (their CSS follows the page's theme).
_FIGURE_INKS = "Array.from(document.querySelectorAll('figure.qb-explorable')).map(f => getComputedStyle(f).color)"


def switch_theme(tab, scheme: str) -> None:
    """The reader's system turns light or dark while the page is open: wait until the theme and every
    figure have followed (the explorables' colours are CSS variables of the page's theme: runtime.js)."""
    before = tab.evaluate(_FIGURE_INKS)
    tab.emulate_media(color_scheme=scheme)
    tab.wait_for_function("(scheme) => document.documentElement.dataset.theme === scheme", arg=scheme)
    tab.wait_for_function(f"(before) => {{ const now = {_FIGURE_INKS}; "
                          "return now.length === before.length && now.every((c, n) => c !== before[n]); }", arg=before)


@pytest.mark.parametrize("viewport", [VIEWPORT, PHONE], ids=["1280px", "390px"])
@pytest.mark.parametrize("page", PAGES + SOURCE_PAGES + ["search"])
def test_no_serious_accessibility_violations(page, viewport, site, browser):
    """axe-core finds nothing serious or critical, in light and in dark mode: every collapsed block
    opened, every figure drawn. The page is opened once per screen width, in one mode, and then the
    system's mode changes under it (at 1280 px it opens light, at 390 px dark), so both first
    draws and both live switches are looked at. After the switch axe runs its colour rules again
    (contrast, links told apart from text): a change of mode changes colours, not elements or names."""
    assert AXE_JS.is_file(), f"{AXE_JS} is missing: `make axe` (npm ci --prefix tests) installs it"
    first, then = ("light", "dark") if viewport is VIEWPORT else ("dark", "light")
    context, tab = _open(browser, site.url + page_url_path(page), viewport, first)
    try:
        assert tab.evaluate("document.documentElement.dataset.theme") == first
        open_everything(tab)
        violations = [f"{first}: {v}" for v in axe_violations(tab)]
        switch_theme(tab, then)
        violations += [f"{then}: {v}" for v in axe_violations(tab, rules=AXE_COLOUR_RULES)]
    finally:
        context.close()
    assert not violations, "\n".join(violations)


@pytest.mark.parametrize("page", PAGES + SOURCE_PAGES + ["search"])
def test_page_has_a_description(page, site, browser):
    """Each page's <meta name="description"> says what it is about, in words (Lighthouse SEO)."""
    assert _problems_on(browser, site.url + page_url_path(page), description_problems) == []


@pytest.mark.parametrize("page", [PAGES[0], PAGES[len(PAGES) // 2]])
def test_printed_page_is_the_chapter_alone(page, site, browser):
    """Ctrl+P: no sidebars, buttons, toolbars or slider controls; the figures stay; code fits the paper."""
    def printed(tab):
        draw_figures(tab)
        return printed_page_problems(tab)

    assert _problems_on(browser, site.url + page_url_path(page), printed) == []


@pytest.mark.parametrize("viewport", [VIEWPORT, PHONE], ids=["1280px", "390px"])
def test_one_search_field_on_screen(viewport, site, browser):
    """The theme's top bar repeated the sidebar's search field at 1280 px; one is enough."""
    context, tab = _open(browser, site.url + page_url_path(PAGES[len(PAGES) // 2]), viewport)
    try:
        controls = visible_search_controls(tab)
    finally:
        context.close()
    assert len(controls) == 1, controls


# ------------------------------------------------------------- the API reference
def test_a_reader_goes_from_a_chapter_to_the_entry_its_equation_and_its_source(site, browser):
    """Chapter 6's first `quatbook.slerp` links to slerp's entry in the API reference; the entry's
    "eq. 98" links back to the chapter's equation; its [source] opens the module's source at
    slerp's def, a page of the book; that page's [docs] leads back to the entry. All offline."""
    context, tab = _open(browser, site.url + page_url_path("book/06-slerp"))
    entry_url = "book/api/interpolation.html#quatbook.interpolation.slerp"
    try:
        def follow(locator, ends_with):
            scroll_to(locator)
            with tab.expect_navigation(wait_until="load"):
                locator.click()
            assert tab.url.endswith(ends_with), (tab.url, ends_with)

        follow(tab.locator(f'article a[href$="{entry_url.removeprefix("book/")}"]').first, entry_url)
        entry = tab.locator('[id="quatbook.interpolation.slerp"]')
        assert "slerp(q1, q2, t" in entry.inner_text()
        description = tab.locator('[id="quatbook.interpolation.slerp"] + dd').first
        assert description.locator('a[href$="06-slerp.html#equation-eq-98"]').count() >= 1, "slerp's eq. 98 is not a link"
        follow(entry.locator("a:has(.viewcode-link)"), "_modules/quatbook/interpolation.html#slerp")
        block = tab.locator('div.viewcode-block[id="slerp"]')
        assert block.is_visible() and "def slerp(q1, q2, t" in block.inner_text()
        follow(block.locator("a.viewcode-back"), entry_url)
    finally:
        context.close()
    assert not context.external(), context.external()


# ------------------------------------------------------------- the checks can fail
import static_maths  # noqa: E402 - the book's build-time MathJax (book/_ext/static_maths.py)


def _typeset(body: str, head: str = "") -> str:
    """A page with its maths typeset as the book's build typesets it (fonts in ./fonts)."""
    page = _page(head, body)
    [result] = static_maths.typeset([static_maths.formulas_of(page)])
    css = result["css"].replace(static_maths.FONT_URL_PLACEHOLDER, "fonts")
    return static_maths.with_typeset_maths(page, result["html"], css)


def _page(head: str, body: str) -> str:
    return f"<!DOCTYPE html><html><head><meta charset='utf-8'>{head}</head><body><main>{body}</main></body></html>"


def _figure_file(path: Path, width_inches: float, tick_pt: float, fonttype: str = "path") -> str:
    """A small matplotlib plot saved as the book saves its figures (SVG, or PNG at 100 dpi); returns its name."""
    import matplotlib
    from matplotlib.figure import Figure

    with matplotlib.rc_context({"svg.fonttype": fonttype}):
        figure = Figure(figsize=(width_inches, 0.6 * width_inches), layout="constrained")
        ax = figure.subplots()
        ax.plot([0, 1, 2], [0, 1, 0])
        ax.tick_params(labelsize=tick_pt)
        ax.set_title("a title", fontsize=12)
        figure.savefig(path, bbox_inches="tight", dpi=100)
    return path.name


#: What the theme does to images in cell outputs: never wider than the column.
_FIGURE_CSS = "<style>img { max-width: 100%; height: auto; }</style>"


@pytest.fixture(scope="module")
def broken_site(tmp_path_factory):
    """Small pages, each broken in one way (and two that work), served like the book."""
    from quatbook.explorables import RotorExplorable

    root = tmp_path_factory.mktemp("broken-site")
    shutil.copytree(static_maths.FONT_SOURCE, root / "fonts")
    # a figure whose slider moves but draws nothing new: its input never reaches the figure
    deaf = "<script>addEventListener('input', (event) => event.stopImmediatePropagation(), true);</script>"
    formula = "<p>Rendered: <span class='math'>\\(q = [\\cos\\tfrac{\\theta}{2}, \\boldsymbol{v}]\\)</span></p>"
    pages = {
        "good-slider.html": _page("", RotorExplorable().page_html()),
        "frozen-slider.html": _page(deaf, RotorExplorable().page_html()),
        "cdn.html": _page("<script src='https://cdn.invalid/lib.js'></script>", "<p>hello</p>"),
        "font.html": _page("<link rel='stylesheet' href='https://fonts.invalid/css?family=Lato'>", "<p>hi</p>"),
        "raw-tex.html": _page("", "<p>The maths $$q p q^{-1}$$ stayed as text, and so did $\\theta$.</p>"),
        "maths.html": _typeset(formula),
        "maths-in-browser.html": _typeset(formula, head="<script>window.MathJax = {startup: {typeset: false}};</script>"),
        "maths-untypeset.html": _page("", formula),
        "maths-no-mathml.html": re.sub(r"<mjx-assistive-mml.*?</mjx-assistive-mml>", "", _typeset(formula), flags=re.S),
        "maths-tex-error.html": _typeset("<p><span class='math'>\\(\\undefinedmacro x\\)</span></p>"),
        "error.html": _page("", "<script>undefinedFunction();</script>"),
        "wide-formula.html": _typeset(
            "<p>Short: <span class='math'>\\(q\\)</span>. Too long for a phone: <span class='math'>\\("
            + " + ".join(f"x_{{{n}}} y_{{{n}}}" for n in range(30)) + "\\)</span></p>",
        ),
        "wide-display.html": _typeset(
            "<div class='math'>\\[" + " + ".join(f"x_{{{n}}} y_{{{n}}}" for n in range(30)) + "\\]</div>"
            "<div class='math'>\\[q p q^{-1}\\]</div>",
        ),
        "widget.html": _page("", "<script type='application/vnd.jupyter.widget-view+json'>{}</script>"),
        "shifting.html": _page(  # a block that appears late above the text pushes it all down
            "<style>* { overflow-anchor: none; }</style>",  # (else Chrome's scroll anchoring may hide the jump)
            "<div id='late'></div>" + "<p>Some text a reader is reading.</p>" * 80
            + "<script>setTimeout(() => { document.getElementById('late').style.height = '500px'; }, 800);</script>"),
        "lazy-box.html": _page(  # as the book's CSS was: every nested section lazy, the one in an exercise box too
            "<style>section section { content-visibility: auto; contain-intrinsic-size: auto 800px; }</style>",
            "<section><h1>A chapter</h1><section id='part'><h2>A part</h2>"
            "<div class='exercise'><section id='exercise-content'><p>A short exercise.</p></section></div>"
            "</section></section>"),
    }
    figures = {  # page: (file, width in inches, tick labels in pt, svg.fonttype)
        "readable-figure.html": ("narrow.svg", 4.5, 10, "path"),
        "small-figure-text.html": ("wide.svg", 10, 8, "path"),
        "small-figure-text-as-text.html": ("wide-text.svg", 10, 8, "none"),
        "wide-png.html": ("wide.png", 10, 8, "path"),
        "narrow-png.html": ("narrow.png", 4.5, 10, "path"),
    }
    for name, (file, width, tick_pt, fonttype) in figures.items():
        _figure_file(root / file, width, tick_pt, fonttype)
        pages[name] = _page(_FIGURE_CSS, f"<p>A figure:</p><div class='cell_output'><img src='{file}' alt=''></div>")
    for name, text in pages.items():
        (root / name).write_text(text, encoding="utf-8")
    with LocalServer(root) as server:
        yield server


def test_checks_pass_a_working_slider_page(broken_site, offline):
    """A figure's slider, from the keyboard: it moves, says where (aria-valuetext) and redraws; its Play plays."""
    report = check_page(offline, broken_site.url + "good-slider.html")
    assert report.problems() == []
    assert report.figures == report.figures_drawn == 1
    assert [(s.moved, s.changed, s.note) for s in report.sliders] == [(True, True, "")]
    assert report.sliders[0].labels == ["θ = 30°", "θ = 40°"]  # before and after ten presses of →
    assert [(b.moved, b.changed) for b in report.buttons] == [(True, True)]  # Play


def test_checks_catch_a_slider_that_changes_nothing(broken_site, offline):
    report = check_page(offline, broken_site.url + "frozen-slider.html")
    assert [(s.moved, s.changed) for s in report.sliders] == [(False, False)]
    assert any("did not move" in p for p in report.problems())


@pytest.mark.parametrize("name", ["cdn.html", "font.html"])
def test_checks_catch_remote_assets(broken_site, offline, name):
    report = check_page(offline, broken_site.url + name)
    assert len(report.external) == 1
    assert any("left the machine" in p for p in report.problems())


def test_checks_catch_raw_tex(broken_site, offline):
    report = check_page(offline, broken_site.url + "raw-tex.html")
    assert "$$" in report.raw_tex and "$\\theta$" in report.raw_tex


def test_build_time_maths_renders_offline(broken_site, offline):
    report = check_page(offline, broken_site.url + "maths.html")
    assert report.problems() == []
    assert report.math_elements == report.math_rendered == 1


@pytest.mark.parametrize(
    "name, expected",
    [("maths-in-browser.html", "MathJax in the browser"), ("maths-untypeset.html", "typeset 0 of 1"),
     ("maths-no-mathml.html", "screen readers"), ("maths-tex-error.html", "TeX error")],
)
def test_checks_catch_maths_typeset_otherwise(broken_site, offline, name, expected):
    report = check_page(offline, broken_site.url + name)
    assert [p for p in report.problems() if expected in p], report.problems()


def test_checks_catch_an_inline_formula_wider_than_a_phone(broken_site, offline):
    report = check_page(offline, broken_site.url + "wide-formula.html")
    assert len(report.wide_on_phone) == 1 and "x" in report.wide_on_phone[0], report.wide_on_phone
    assert any("wider than a 390 px phone" in p for p in report.problems())


def test_checks_catch_a_display_equation_wider_than_a_phone(broken_site, offline):
    report = check_page(offline, broken_site.url + "wide-display.html")
    assert len(report.wide_displays_on_phone) == 1 and "x" in report.wide_displays_on_phone[0], report.wide_displays_on_phone
    assert any("display equation wider than the column" in p for p in report.problems())


def test_checks_catch_a_layout_shift(broken_site, offline):
    report = check_page(offline, broken_site.url + "shifting.html")
    assert report.layout_shift > 0.1 and report.layout_shift_on_phone > 0.1, report
    assert any("layout shift" in p for p in report.problems())
    calm = check_page(offline, broken_site.url + "maths.html")
    assert calm.layout_shift < 0.1


def test_checks_catch_a_box_laid_out_only_near_the_screen(broken_site, offline):
    """A lazy section inside an exercise counts as 800 px until drawn; a chapter's own section may be lazy."""
    report = check_page(offline, broken_site.url + "lazy-box.html")
    assert report.lazy_boxes == ["section#exercise-content in div.exercise"], report.lazy_boxes
    assert any("content-visibility" in p for p in report.problems())


def test_checks_catch_page_errors_and_dead_widgets(broken_site, offline):
    errors = check_page(offline, broken_site.url + "error.html")
    assert any("undefinedFunction" in e for e in errors.errors)
    widget = check_page(offline, broken_site.url + "widget.html")
    assert widget.dead_widgets == 1 and widget.problems()


def test_figure_check_passes_a_narrow_figure_and_measures_its_text(broken_site, offline):
    """4.5 in (432 px) shrunk to the phone's column: 10 pt ticks show at 10 × 4/3 × shown / natural px."""
    [figure] = figures_on_a_phone(offline, broken_site.url + "readable-figure.html")
    assert figure.kind == "svg" and figure.problems() == []
    sizes = dict(figure.texts)
    assert sizes["a title"] == pytest.approx(12 * 4 / 3 * figure.width / figure.natural_width, rel=0.01)
    assert min(sizes.values()) == pytest.approx(10 * 4 / 3 * figure.width / figure.natural_width, rel=0.01)
    assert min(sizes.values()) >= MIN_FIGURE_TEXT_PX


@pytest.mark.parametrize("name", ["small-figure-text.html", "small-figure-text-as-text.html"])
def test_figure_check_catches_text_too_small_on_a_phone(broken_site, offline, name):
    """10 in wide with 8 pt ticks (as the chapters' PNGs were): on the phone the ticks are about 4 px."""
    [figure] = figures_on_a_phone(offline, broken_site.url + name)
    text, px = figure.smallest_text()
    assert figure.kind == "svg" and 3 < px < 5, (text, px)
    assert any(f"under {MIN_FIGURE_TEXT_PX:g} px" in p for p in figure.problems()), figure.problems()


def test_figure_check_estimates_a_png_and_catches_one_too_coarse_for_a_2x_screen(broken_site, offline):
    """A PNG's text is estimated from its dpi and its scale: a 10 in PNG (1000 px) shrunk to the 374 px column
    has too small a text; a 4.5 in one (450 px) is readable but has fewer pixels than a 2× screen shows there."""
    [wide] = figures_on_a_phone(offline, broken_site.url + "wide-png.html")
    [narrow] = figures_on_a_phone(offline, broken_site.url + "narrow-png.html")
    assert wide.kind == narrow.kind == "png"
    assert [p.split(":")[1][:10] for p in wide.problems()] == [" 1 text(s)"], wide.problems()
    assert narrow.smallest_text()[1] >= MIN_FIGURE_TEXT_PX
    assert len(narrow.problems()) == 1 and "blurry on a 2× screen" in narrow.problems()[0], narrow.problems()


# ------------------------------------------------------- the shell checks can fail
THEME_STATIC = Path(__import__("pydata_sphinx_theme").__file__).parent / "theme" / "pydata_sphinx_theme" / "static"


@pytest.fixture(scope="module")
def broken_shell(tmp_path_factory):
    """Small pages of the page shell (icons, search, axe, description, print), each broken in one way,
    and some that work."""
    from fontTools import subset

    root = tmp_path_factory.mktemp("broken-shell")
    for name in ("styles", "vendor", "scripts"):
        shutil.copytree(THEME_STATIC / name, root / "theme" / name)
    # A copy of the theme whose icon font has the sun and nothing else.
    shutil.copytree(root / "theme", root / "sun-only")
    font = root / "sun-only" / "vendor" / "fontawesome" / "webfonts" / "fa-solid-900.woff2"
    options = subset.Options(flavor="woff2")
    sun = subset.load_font(str(font), options)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=[0xF185])
    subsetter.subset(sun)
    subset.save_font(sun, str(font), options)
    for name in ("quatbook.css", "quatbook.js"):
        shutil.copy(REPO / "book" / "_static" / name, root)
    css = "<link rel='stylesheet' href='{}/styles/pydata-sphinx-theme.css'>"
    icons = "<p><i class='fa-solid fa-sun'></i> sun, <i class='fa-solid fa-moon'></i> moon</p>"
    # A page with a language and a title, which axe asks of every page.
    titled = "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>A page</title>{}</head><body><main>{}</main></body></html>"
    # A collapsed code cell whose code scrolls sideways once opened.
    closed_cell = "<details><summary>Show code</summary><pre style='overflow-x: auto'>" + "code_" * 80 + "</pre></details>"
    # An explorable figure (its drawing and its controls, without the runtime's own style) and a long
    # code line, to print.
    explorable = (
        "<figure class='qb-explorable'><div class='qb-drawing' style='height: 300px'>a figure</div>"
        "<div class='qb-controls'><input type='range' aria-label='angle'></div></figure>"
        "<article><pre>" + "long_code_line_" * 20 + "</pre></article>"
    )
    pages = {
        # icons
        "icons.html": _page(css.format("theme"), icons),
        "icons-without-css.html": _page("", icons),
        "icons-missing-glyph.html": _page(css.format("sun-only"), icons),
        "icons-invisible.html": _page(css.format("theme"), "<p><i class='fa-solid fa-sun' style='color: #fff'></i></p>"),
        "fontawesome-js.html": _page(css.format("theme") + "<script src='theme/scripts/fontawesome.js'></script>", icons),
        # search
        "two-search-fields.html": _page(css.format("theme"), 2 * "<button class='btn search-button__button'>Search</button>"),
        # axe
        "axe-accessible.html": titled.format("", "<h1>Rotations</h1><p>Readable text.</p>"),
        "axe-faint-text.html": titled.format("", "<p style='color: #aaa'>Faint text</p>"),
        "axe-unnamed-button.html": titled.format(css.format("theme"), "<button><i class='fa-solid fa-sun'></i></button>"),
        "axe-label-not-in-name.html": titled.format(
            "", "<details><summary aria-label='Toggle hidden content'>Show code cell content</summary>Code</details>"),
        "axe-scroller-in-a-closed-cell.html": titled.format("", closed_cell),
        "axe-scroller-with-book-js.html": titled.format("<script src='quatbook.js'></script>", closed_cell),
        # meta description
        "no-description.html": titled.format("", "<p>Text</p>"),
        "tex-description.html": titled.format(
            "<meta name='description' content='The rotor \\cos\\theta + i\\sin\\theta turns the plane by an angle.'>", ""),
        # print
        "print-without-book-css.html": _page("", explorable),
        "print-with-book-css.html": _page("<link rel='stylesheet' href='quatbook.css'>", explorable),
    }
    for name, text in pages.items():
        (root / name).write_text(text, encoding="utf-8")
    with LocalServer(root) as server:
        yield server


def test_search_check_catches_a_search_page_that_fetches_from_disk(book_build, tmp_path, offline):
    """The built search page without search_from_disk.py's line: from disk, every excerpt fails."""
    html = Path(book_build.html)
    shutil.copytree(html / "_static", tmp_path / "_static")
    shutil.copy(html / "searchindex.js", tmp_path)
    search = (html / "search.html").read_text(encoding="utf-8")
    assert "location.protocol !== 'file:' && " in search
    (tmp_path / "search.html").write_text(search.replace("location.protocol !== 'file:' && ", ""), encoding="utf-8")
    results, errors = check_search(offline, tmp_path.as_uri() + "/", "slerp")
    assert results > 0 and any("Failed to fetch" in e for e in errors), errors


def test_search_check_catches_two_search_fields(broken_shell, browser):
    controls = _problems_on(browser, broken_shell.url + "two-search-fields.html", visible_search_controls)
    assert len(controls) == 2, controls


@pytest.mark.parametrize(
    "name, rule",
    [
        ("axe-faint-text.html", "color-contrast"),
        ("axe-unnamed-button.html", "button-name"),
        ("axe-label-not-in-name.html", "label-content-name-mismatch"),
    ],
)
def test_axe_check_catches_what_it_should(broken_shell, browser, name, rule):
    violations = _problems_on(browser, broken_shell.url + name, axe_violations)
    assert [v for v in violations if f" {rule} " in v], violations


def test_axe_check_of_the_colours_alone_runs_those_rules_alone(broken_shell, browser):
    """The run after a change of mode: faint text is still caught, an unnamed button is left to the first run."""
    colours = lambda page: axe_violations(page, rules=AXE_COLOUR_RULES)  # noqa: E731
    assert [v for v in _problems_on(browser, broken_shell.url + "axe-faint-text.html", colours) if " color-contrast " in v]
    assert _problems_on(browser, broken_shell.url + "axe-unnamed-button.html", colours) == []


def test_code_opened_in_a_collapsed_cell_can_be_scrolled_with_the_keyboard(broken_shell, browser):
    """book/_static/quatbook.js makes a code block a tab stop when it turns out to scroll, once opened."""
    def opened(page):
        page.click("summary")
        page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        return axe_violations(page)

    without = _problems_on(browser, broken_shell.url + "axe-scroller-in-a-closed-cell.html", opened)
    assert [v for v in without if " scrollable-region-focusable " in v], without
    assert _problems_on(browser, broken_shell.url + "axe-scroller-with-book-js.html", opened) == []


def test_axe_check_passes_an_accessible_page(broken_shell, browser):
    assert _problems_on(browser, broken_shell.url + "axe-accessible.html", axe_violations) == []


@pytest.mark.parametrize(
    "name, expected",
    [("no-description.html", "0 meta descriptions"), ("tex-description.html", "TeX in the description")],
)
def test_description_check_catches_a_missing_or_raw_description(broken_shell, browser, name, expected):
    problems = _problems_on(browser, broken_shell.url + name, description_problems)
    assert any(expected in p for p in problems), problems


def test_print_check_catches_controls_on_paper(broken_shell, browser):
    """The page without the book's style sheet prints its controls and cuts its code; with it, neither."""
    problems = _problems_on(browser, broken_shell.url + "print-without-book-css.html", printed_page_problems)
    assert any("the controls of a figure" in p for p in problems), problems
    assert any("runs off the paper" in p for p in problems), problems
    assert _problems_on(browser, broken_shell.url + "print-with-book-css.html", printed_page_problems) == []


def test_icon_check_passes_the_theme_icons(broken_shell, browser):
    assert _problems_on(browser, broken_shell.url + "icons.html", icon_problems) == []


@pytest.mark.parametrize(
    "name, expected",
    [
        ("icons-without-css.html", "no icon"),
        ("icons-missing-glyph.html", "no glyph for U+F186"),
        ("icons-invisible.html", "does not stand out"),
        ("fontawesome-js.html", "fontawesome.js"),
    ],
)
def test_icon_check_catches_icons_a_reader_would_not_see(broken_shell, browser, name, expected):
    problems = _problems_on(browser, broken_shell.url + name, icon_problems)
    assert any(expected in p for p in problems), problems


# ------------------------------------------------------- the theme before its script
@pytest.mark.parametrize("scheme, chosen", [("light", None), ("dark", None), ("light", "dark"), ("dark", "light")])
def test_a_page_is_in_the_readers_theme_before_the_themes_script_runs(scheme, chosen, site, browser):
    """The head settles light or dark before the first paint (book/_ext/lean_theme.py): with the theme's
    own script blocked, a page still takes the mode the reader chose, or else the system's, and its
    code blocks have their border from the start (their growing by it later was a layout shift)."""
    context = OfflineContext(browser, color_scheme=scheme)
    if chosen:
        context.context.add_init_script(f"localStorage.setItem('mode', '{chosen}');")
    tab = context.context.new_page()
    tab.route("**/pydata-sphinx-theme.js*", lambda route: route.abort())
    try:
        tab.goto(site.url + page_url_path("book/api/boundary"), wait_until="load")
        assert tab.evaluate("document.documentElement.dataset.theme") == (chosen or scheme)
        assert tab.evaluate("getComputedStyle(document.querySelector('div.highlight pre')).borderTopStyle") == "solid"
    finally:
        context.close()
