"""Open the built HTML book in a real browser with the network cut off, and say what works.

Shared by ``tests/test_browser.py`` (which asserts) and ``benchmarks/page_weight.py``
(which measures). The browser is Debian's Chromium driven by Playwright's Python
package; the book is served from a thread on 127.0.0.1, and every request for any
other address is blocked (and counted) before it leaves the machine.

Environment variables
---------------------
QUATBOOK_HTML
    A built ``_build/html`` folder to use as it is (for example
    ``/tmp/build-html/_build/html``). Without it the repository's own
    ``_build/html`` is used, and (re)built first if any source is newer.
"""

from __future__ import annotations

import functools
import http.server
import io
import os
import re
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlsplit

import yaml

REPO = Path(__file__).resolve().parents[1]
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    # Belt and braces: no host name but 127.0.0.1 resolves, even for a request the routes missed.
    "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1",
]
LOCAL_HOSTS = {"127.0.0.1"}
VIEWPORT = {"width": 1280, "height": 900}

#: TeX that MathJax should have replaced; found in a page's text it means the maths did not render.
RAW_TEX = re.compile(r"\$\$|\\\(|\\\)|\\\[|\\\]|\\begin\{|\$[^$\n]*\\[A-Za-z]+[^$\n]*\$")


# ----------------------------------------------------------------------------- the pages
def toc_pages(book_root: Path = REPO) -> list[str]:
    """Every document listed in the book's ``_toc.yml``, in order (e.g. ``"book/intro"``)."""
    toc = yaml.safe_load((Path(book_root) / "_toc.yml").read_text(encoding="utf-8"))
    pages: list[str] = []

    def walk(entry):
        if isinstance(entry, list):
            for item in entry:
                walk(item)
        elif isinstance(entry, dict):
            if "file" in entry:
                pages.append(str(entry["file"]).removesuffix(".md").removesuffix(".ipynb"))
            for key in ("parts", "chapters", "sections"):
                walk(entry.get(key, []))

    pages.append(str(toc["root"]).removesuffix(".md").removesuffix(".ipynb"))
    walk(toc)
    return pages


def page_url_path(page: str) -> str:
    """The URL path of a document's HTML page, e.g. ``book/intro`` → ``book/intro.html``."""
    return f"{page}.html"


# ----------------------------------------------------------------------------- the build
SOURCE_GLOBS = ("_config.yml", "_toc.yml", "requirements.txt", "book/**/*", "src/quatbook/**/*.py")


def newest_source_mtime(book_root: Path = REPO) -> float:
    newest = 0.0
    for pattern in SOURCE_GLOBS:
        for path in Path(book_root).glob(pattern):
            if path.is_file() and "__pycache__" not in path.parts and ".ipynb_checkpoints" not in path.parts:
                newest = max(newest, path.stat().st_mtime)
    return newest


def build_time(html: Path) -> float:
    """When the HTML was last built: Sphinx rewrites searchindex.js on every build."""
    marker = Path(html) / "searchindex.js"
    return marker.stat().st_mtime if marker.is_file() else 0.0


def is_fresh(html: Path, book_root: Path = REPO) -> bool:
    return (Path(html) / "index.html").is_file() and build_time(html) >= newest_source_mtime(book_root)


@dataclass
class Build:
    html: Path
    built_now: bool
    returncode: int = 0
    log_tail: str = ""


def ensure_build(book_root: Path = REPO) -> Build:
    """The HTML to test: $QUATBOOK_HTML as it is, else the repository's _build/html, rebuilt if stale."""
    if os.environ.get("QUATBOOK_HTML"):
        html = Path(os.environ["QUATBOOK_HTML"]).resolve()
        if not (html / "index.html").is_file():
            raise FileNotFoundError(f"QUATBOOK_HTML={html} holds no built book (no index.html).")
        return Build(html, built_now=False)
    html = Path(book_root) / "_build" / "html"
    if is_fresh(html, book_root):
        return Build(html, built_now=False)
    # --all: re-read every chapter, since a change in src/quatbook does not mark chapters outdated.
    command = ["jupyter-book", "build", str(book_root), "--all", "-W", "-n", "--keep-going"]
    result = subprocess.run(command, cwd=book_root, capture_output=True, text=True)
    log = result.stdout + result.stderr
    tail = "\n".join(line for line in log.splitlines()[-60:])
    if not (html / "index.html").is_file():
        raise RuntimeError(f"`{' '.join(command)}` produced no HTML:\n{tail}")
    return Build(html, built_now=True, returncode=result.returncode, log_tail=tail)


# ----------------------------------------------------------------------------- the server
class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's name
        pass


class LocalServer:
    """Serve a folder on 127.0.0.1 (a free port) from a daemon thread; use as a context manager."""

    def __init__(self, directory: Path):
        handler = functools.partial(_QuietHandler, directory=str(directory))
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/"
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    def __enter__(self) -> "LocalServer":
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join(timeout=5)


def launch_chromium(playwright):
    if not Path(CHROMIUM).exists():
        raise FileNotFoundError(f"{CHROMIUM} is missing: `apt-get install chromium` (make browser does it).")
    return playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)


# ----------------------------------------------------------------------------- offline guard
def is_local(url: str) -> bool:
    parts = urlsplit(url)
    if parts.scheme in ("data", "blob", "about", "javascript", "file"):
        return True
    return parts.hostname in LOCAL_HOSTS


class OfflineContext:
    """A browser context in which only 127.0.0.1 answers; everything else is aborted and counted.

    ``viewport`` and ``color_scheme`` ("light" or "dark": what the reader's system prefers, which
    the theme's default "auto" mode follows) set the screen the pages are seen on.
    """

    def __init__(self, browser, viewport: dict = VIEWPORT, color_scheme: str = "light"):
        self.context = browser.new_context(viewport=viewport, color_scheme=color_scheme, service_workers="block")
        self.blocked: list[str] = []
        self.requested_elsewhere: list[str] = []
        self.context.route("**/*", self._route)
        self.context.route_web_socket(re.compile(".*"), self._route_websocket)
        self.context.on("request", self._on_request)

    def _route(self, route):
        url = route.request.url
        if is_local(url):
            route.continue_()
        else:
            self.blocked.append(url)
            route.abort("blockedbyclient")

    def _route_websocket(self, ws):
        if is_local(ws.url):
            ws.connect_to_server()
        else:  # never connected to its server: the socket does not leave the browser
            self.blocked.append(ws.url)
            ws.close()

    def _on_request(self, request):
        if not is_local(request.url):
            self.requested_elsewhere.append(request.url)

    def external(self) -> list[str]:
        """Every distinct non-local address the pages asked for (all were blocked)."""
        return sorted(set(self.blocked) | set(self.requested_elsewhere))

    def close(self):
        self.context.close()


# ----------------------------------------------------------------------------- page checks
@dataclass
class SliderResult:
    figure: int
    slider: int
    steps: int
    labels: list[str]
    prefix: str
    moved: bool = False
    changed: bool = False
    note: str = ""
    kind: str = "slider"  # or "buttons": a row of plotly buttons (e.g. the choice of axis)


@dataclass
class PageReport:
    url: str
    status: int | None = None
    load_ms: float = 0.0
    interactive_ms: float = 0.0
    errors: list[str] = field(default_factory=list)
    external: list[str] = field(default_factory=list)
    failed_local: list[str] = field(default_factory=list)
    math_elements: int = 0
    math_rendered: int = 0
    math_errors: int = 0
    math_without_mathml: int = 0  # typeset formulas a screen reader cannot read (no hidden MathML)
    mathjax_components: list[str] = field(default_factory=list)  # what MathJax's loader loaded
    raw_tex: list[str] = field(default_factory=list)
    figures: int = 0
    figures_drawn: int = 0
    broken_images: list[str] = field(default_factory=list)
    dead_widgets: int = 0
    hidden_left: int = 0  # collapsed solutions/dropdowns that did not open when clicked
    wide_on_phone: list[str] = field(default_factory=list)  # inline formulas clipped at 390 px
    wide_displays_on_phone: list[str] = field(default_factory=list)  # display equations wider than the column
    sliders: list[SliderResult] = field(default_factory=list)
    buttons: list[SliderResult] = field(default_factory=list)
    local_paths: set[str] = field(default_factory=set)  # URL paths the page loaded from the book

    @property
    def sliders_moved(self) -> int:
        return sum(s.moved and s.changed for s in self.sliders)

    def problems(self) -> list[str]:
        """Everything that is wrong on this page, in words (empty when the page works)."""
        out = []
        if self.status != 200:
            out.append(f"HTTP status {self.status}")
        out += [f"page error: {e}" for e in self.errors]
        out += [f"request left the machine: {u}" for u in self.external]
        out += [f"local request failed: {u}" for u in self.failed_local]
        if self.math_rendered < self.math_elements:
            out.append(f"MathJax rendered {self.math_rendered} of {self.math_elements} maths elements")
        if self.math_errors:
            out.append(f"{self.math_errors} MathJax TeX error(s) (mjx-merror)")
        if "ui/menu" in self.mathjax_components:
            out.append("MathJax loads its context menu (ui/menu, 426 kB): load its components without it (_config.yml)")
        if self.math_elements and "ui/lazy" not in self.mathjax_components:
            out.append("MathJax typesets every formula at once: load ui/lazy")
        if self.math_without_mathml:
            out.append(f"{self.math_without_mathml} formula(s) without MathML for screen readers: load a11y/assistive-mml")
        out += [f"raw TeX left in the text: {t!r}" for t in self.raw_tex]
        out += [f"inline formula wider than a 390 px phone (make it display maths or split it): {w}"
                for w in self.wide_on_phone]
        out += [f"display equation wider than the column on a 390 px phone (break it with aligned): {w}"
                for w in self.wide_displays_on_phone]
        if self.figures_drawn < self.figures:
            out.append(f"only {self.figures_drawn} of {self.figures} plotly figures drawn")
        out += [f"image not shown: {src}" for src in self.broken_images]
        if self.hidden_left:
            out.append(f"{self.hidden_left} collapsed block(s) did not open when clicked")
        if self.dead_widgets:
            out.append(f"{self.dead_widgets} ipywidgets output(s) shown (dead without a kernel)")
        for s in self.sliders + self.buttons:
            if not (s.moved and s.changed):
                out.append(
                    f"figure {s.figure} {s.kind} {s.slider} ({s.prefix}{s.labels[:1]}…): "
                    f"{'moved' if s.moved else 'did not move'}, figure {'changed' if s.changed else 'unchanged'}"
                    + (f" ({s.note})" if s.note else "")
                )
        return out


#: The part of a page that holds the chapter (the theme's article).
_ARTICLE = "(document.querySelector('article.bd-article') || document.querySelector('main') || document.body)"


_READY_JS = """
async () => {
  await document.fonts.ready;
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
  const deadline = performance.now() + 10000;
  // Figures are drawn when they come near the screen: wait for those on the first screen
  // (a figure whose plotly.js failed to load is settled too: it is reported undrawn).
  const onScreen = d => { const r = d.getBoundingClientRect(); return r.bottom > 0 && r.top < innerHeight; };
  const drawn = () => Array.from(document.querySelectorAll('.quatbook-plotly, .plotly-graph-div'))
      .filter(onScreen).every(d => (d._fullLayout && d.querySelector('.main-svg')) || d.hasAttribute('data-quatbook-error'));
  while (!drawn() && performance.now() < deadline) { await new Promise(r => setTimeout(r, 20)); }
  await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  return performance.now();
}
"""

_INSPECT_JS = r"""
() => {
  const article = ARTICLE;
  const maths = Array.from(article.querySelectorAll('.math'));
  const clone = article.cloneNode(true);
  clone.querySelectorAll('pre, code, script, style, mjx-container, .highlight, textarea').forEach(e => e.remove());
  const figures = Array.from(document.querySelectorAll('.quatbook-plotly, .plotly-graph-div'));
  return {
    math_elements: maths.length,
    math_rendered: maths.filter(m => m.querySelector('mjx-container')).length,
    math_errors: article.querySelectorAll('mjx-merror').length,
    math_without_mathml: Array.from(article.querySelectorAll('mjx-container'))
        .filter(c => c.getBoundingClientRect().width > 0 && !c.querySelector('mjx-assistive-mml math')).length,
    mathjax_components: window.MathJax && MathJax._ && MathJax._.components
        ? Array.from(MathJax._.components.package.Package.packages.keys()) : [],
    text: clone.textContent,
    figures: figures.length,
    figures_drawn: figures.filter(d => d._fullLayout && d.querySelector('.main-svg')).length,
    broken_images: Array.from(article.querySelectorAll('img'))
        .filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src')),
    dead_widgets: document.querySelectorAll(
        'script[type="application/vnd.jupyter.widget-view+json"], script[type="application/vnd.jupyter.widget-state+json"], .jupyter-widgets').length,
  };
}
"""

_INSPECT_JS = _INSPECT_JS.replace("ARTICLE", _ARTICLE)

_SLIDERS_JS = """
() => Array.from(document.querySelectorAll('.js-plotly-plot')).map((div, f) => {
  div.setAttribute('data-quatbook-index', f);
  const sliders = (div._fullLayout && div._fullLayout.sliders) || [];
  return sliders.filter(s => s.visible !== false).map(s => ({
    steps: s.steps.filter(t => t.visible !== false).length,
    active: s.active,
    labels: s.steps.map(t => t.label),
    prefix: (s.currentvalue && s.currentvalue.prefix) || '',
  }));
})
"""


def _reveal_hidden_content(page) -> int:
    """Open every collapsed solution and dropdown, as a reader clicking each; return how many stay shut."""
    page.evaluate(
        """() => {
          document.querySelectorAll('.admonition.toggle-hidden > .admonition-title').forEach(t => t.click());
          document.querySelectorAll('details:not([open]) > summary').forEach(s => s.click());
        }"""
    )
    return page.evaluate("document.querySelectorAll('.toggle-hidden, details:not([open])').length")


def _typeset_all_maths(page, timeout_ms: int = 20_000) -> None:
    """Scroll through the page until MathJax (which typesets maths as it nears the screen) has done it all."""
    deadline = time.monotonic() + timeout_ms / 1000
    height, step = page.evaluate("[document.body.scrollHeight, window.innerHeight]")
    for y in range(0, height, step):  # a reader's scroll through the page: MathJax fills what it passes
        page.evaluate(f"window.scrollTo(0, {y})")
        page.wait_for_timeout(30)
    while time.monotonic() < deadline:  # then whatever is still empty, one by one
        left = page.evaluate(
            f"""() => {{
              // MathJax's lazy typesetting puts an empty mjx-container in place at once and fills it
              // when it nears the screen: a formula is done when its container has a size.
              const done = m => {{ const c = m.querySelector('mjx-container');
                                   return c && c.getBoundingClientRect().width > 0; }};
              const todo = Array.from({_ARTICLE}.querySelectorAll('.math'))
                  .filter(m => m.offsetParent !== null && !done(m));
              if (todo.length) todo[0].scrollIntoView({{block: 'start'}});
              return todo.length;
            }}"""
        )
        if not left:
            break
        page.wait_for_timeout(80)
    page.evaluate("window.scrollTo(0, 0)")


def _scroll_through_figures(page, timeout_ms: int = 10_000) -> None:
    """Bring every plotly figure on screen in turn, so that it draws (figures draw when near)."""
    figures = page.locator(".quatbook-plotly, .plotly-graph-div")
    for i in range(figures.count()):
        figures.nth(i).scroll_into_view_if_needed()
        try:
            page.wait_for_function(
                """(i) => { const d = document.querySelectorAll('.quatbook-plotly, .plotly-graph-div')[i];
                           return (d._fullLayout && d.querySelector('.main-svg')) || d.hasAttribute('data-quatbook-error'); }""",
                arg=i,
                timeout=timeout_ms,
            )
        except Exception:  # noqa: BLE001 - an undrawn figure is reported by the inspection
            pass
    page.evaluate("window.scrollTo(0, 0)")


def _screenshot_without_sliders(page, figure_index: int) -> bytes:
    """The figure's pixels, with its slider and button areas painted over (they move by design)."""
    from PIL import Image, ImageDraw

    div = page.locator(f'[data-quatbook-index="{figure_index}"]')
    png = div.screenshot(animations="disabled")
    boxes = page.evaluate(
        """(f) => {
          const div = document.querySelector(`[data-quatbook-index="${f}"]`);
          const origin = div.getBoundingClientRect();
          return Array.from(div.querySelectorAll('.slider-container, .updatemenu-container, .modebar-container'))
            .map(e => e.getBoundingClientRect())
            .map(r => [r.left - origin.left, r.top - origin.top, r.right - origin.left, r.bottom - origin.top]);
        }""",
        figure_index,
    )
    image = Image.open(io.BytesIO(png)).convert("RGB")
    scale = image.width / max(1.0, div.bounding_box()["width"])
    draw = ImageDraw.Draw(image)
    margin = 8  # the grip at an end of the rail, and its anti-aliasing, reach a little outside the box
    for left, top, right, bottom in boxes:
        box = [(left - margin) * scale, (top - margin) * scale, (right + margin) * scale, (bottom + margin) * scale]
        draw.rectangle(box, fill=(255, 0, 255))
    return image.tobytes()


def move_slider(page, figure_index: int, slider_index: int, info: dict) -> SliderResult:
    """Click another step of one plotly slider, then compare the figure with what it was."""
    result = SliderResult(figure_index, slider_index, info["steps"], info["labels"], info["prefix"])
    if info["steps"] < 2:
        result.note = "fewer than two steps"
        return result
    div = page.locator(f'[data-quatbook-index="{figure_index}"]')
    div.scroll_into_view_if_needed()
    group = div.locator(".slider-group").nth(slider_index)
    ticks = group.locator(".slider-tick-rect")
    target = (info["active"] + max(1, info["steps"] // 2)) % info["steps"]
    page.mouse.move(0, 0)  # a hover label would change the picture by itself
    before = _screenshot_without_sliders(page, figure_index)
    rail = group.locator(".slider-rail-touch-rect").bounding_box()
    if ticks.count() == info["steps"]:
        tick = ticks.nth(target).bounding_box()
        x = tick["x"] + tick["width"] / 2
    else:  # plotly draws a tick per step; fall back on the rail's geometry
        x = rail["x"] + rail["width"] * (0.1 + 0.8 * target / (info["steps"] - 1))
    page.mouse.click(x, rail["y"] + rail["height"] / 2)
    page.mouse.move(0, 0)
    active = page.evaluate(
        "([f, s]) => document.querySelector(`[data-quatbook-index=\"${f}\"]`)._fullLayout.sliders"
        ".filter(t => t.visible !== false)[s].active",
        [figure_index, slider_index],
    )
    result.moved = active != info["active"]
    if not result.moved:
        result.note = f"a click on step {target} left the slider at step {active}"
        return result
    result.changed = _redrawn(page, figure_index, before)
    if not result.changed:
        result.note = f"step {info['labels'][info['active']]!r} → {info['labels'][active]!r} drew the same picture"
    return result


def _redrawn(page, figure_index: int, before: bytes) -> bool:
    """Whether the figure's picture differs from ``before``.

    Plotly redraws (WebGL scenes too) on the next frames: look a few times before giving up.
    """
    for _ in range(8):
        page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        if _screenshot_without_sliders(page, figure_index) != before:
            return True
        page.wait_for_timeout(100)
    return False


def press_other_button(page, figure_index: int) -> SliderResult | None:
    """Click a not-yet-active button of the figure's first row of plotly buttons, and compare."""
    div = page.locator(f'[data-quatbook-index="{figure_index}"]')
    menu = page.evaluate(
        """(f) => { const d = document.querySelector(`[data-quatbook-index="${f}"]`);
                    const m = ((d._fullLayout || {}).updatemenus || []).find(u => u.visible !== false && u.type === 'buttons');
                    return m ? {active: m.active, labels: m.buttons.map(b => b.label)} : null; }""",
        figure_index,
    )
    buttons = div.locator(".updatemenu-container .updatemenu-button")
    if not menu or buttons.count() != len(menu["labels"]) or len(menu["labels"]) < 2:
        return None
    result = SliderResult(figure_index, 0, len(menu["labels"]), menu["labels"], "buttons: ", kind="buttons")
    target = (menu["active"] + 1) % len(menu["labels"]) if menu["active"] is not None and menu["active"] >= 0 else 1
    div.scroll_into_view_if_needed()
    page.mouse.move(0, 0)
    before = _screenshot_without_sliders(page, figure_index)
    buttons.nth(target).click()
    page.mouse.move(0, 0)
    result.moved = True
    result.changed = _redrawn(page, figure_index, before)
    if not result.changed:
        result.note = f"button {menu['labels'][target]!r} drew the same picture"
    return result


def check_page(offline: OfflineContext, url: str, move_sliders: bool = True) -> PageReport:
    """Open one page offline and report what renders and what moves."""
    report = PageReport(url)
    page = offline.context.new_page()
    page.on("pageerror", lambda error: report.errors.append(str(error)))
    page.on("console", lambda msg: report.errors.append(f"console {msg.type}: {msg.text}") if msg.type == "error" else None)

    def finished(response):
        if is_local(response.url):
            report.local_paths.add(urlsplit(response.url).path)
            if response.status >= 400:
                report.failed_local.append(f"{response.url} (HTTP {response.status})")

    page.on("response", finished)
    page.on("requestfailed", lambda r: report.failed_local.append(f"{r.url} ({r.failure})") if is_local(r.url) else None)
    external_before = set(offline.external())
    try:
        response = page.goto(url, wait_until="load", timeout=30_000)
        report.status = response.status if response else None
        report.load_ms = page.evaluate("performance.getEntriesByType('navigation')[0].loadEventEnd")
        report.interactive_ms = page.evaluate(_READY_JS)
        report.hidden_left = _reveal_hidden_content(page)
        _typeset_all_maths(page)
        _scroll_through_figures(page)
        seen = page.evaluate(_INSPECT_JS)
        for key in ("math_elements", "math_rendered", "math_errors", "math_without_mathml", "mathjax_components",
                    "figures", "figures_drawn", "broken_images", "dead_widgets"):
            setattr(report, key, seen[key])
        report.raw_tex = sorted(set(m.group(0)[:60] for m in RAW_TEX.finditer(seen["text"])))
        if move_sliders:
            for f, sliders in enumerate(page.evaluate(_SLIDERS_JS)):
                for s, info in enumerate(sliders):
                    report.sliders.append(move_slider(page, f, s, info))
                pressed = press_other_button(page, f)
                if pressed is not None:
                    report.buttons.append(pressed)
            page.wait_for_timeout(50)  # let errors from the redraws arrive
    finally:
        page.close()
    report.wide_on_phone, report.wide_displays_on_phone = _formulas_too_wide_on_a_phone(offline, url)
    report.external = sorted(set(offline.external()) - external_before)
    return report


PHONE = {"width": 390, "height": 844}

# Inline formulas that run past the right edge of the screen. MathJax 3 does not break inline maths
# across lines, so a long $…$ is clipped on a phone; display maths and tables scroll sideways.
_WIDE_INLINE_JS = f"""() => {{
  const limit = document.documentElement.clientWidth, wide = [];
  for (const m of {_ARTICLE}.querySelectorAll('mjx-container:not([display="true"])')) {{
    if (m.closest('table, pre, .cell_output, .pst-scrollable-table-container')) continue;
    const box = m.getBoundingClientRect();
    if (box.width > 0 && box.right > limit + 1)
      wide.push(`${{Math.round(box.width)}} px: ${{(m.getAttribute('aria-label') || m.textContent).slice(0, 70)}}`);
  }}
  return wide;
}}"""

# Display equations wider than the column: MathJax 3 cannot break them either, so they would scroll
# sideways (or be cut); a long one is broken into lines with aligned in the source instead.
_WIDE_DISPLAY_JS = f"""() => {{
  const wide = [];
  for (const m of {_ARTICLE}.querySelectorAll('mjx-container[display="true"]')) {{
    if (m.closest('table, .cell_output')) continue;
    if (m.scrollWidth > m.clientWidth + 1) {{
      const id = (m.closest('.math') || {{}}).id;
      wide.push(`${{id ? '(' + id + ') ' : ''}}${{m.scrollWidth}} px in ${{m.clientWidth}}: ${{(m.getAttribute('aria-label') || m.textContent).slice(0, 60)}}`);
    }}
  }}
  return wide;
}}"""


def _formulas_too_wide_on_a_phone(offline: OfflineContext, url: str) -> tuple[list[str], list[str]]:
    """The page loaded afresh at 390 px (MathJax lays out numbered equations for the width it typesets
    at, so resizing a desktop page would not show what a phone shows): too-wide inline and display maths."""
    page = offline.context.new_page()
    try:
        page.set_viewport_size(PHONE)
        page.goto(url, wait_until="load", timeout=30_000)
        _reveal_hidden_content(page)
        _typeset_all_maths(page)
        return page.evaluate(_WIDE_INLINE_JS), page.evaluate(_WIDE_DISPLAY_JS)
    finally:
        page.close()


def _collect_errors(page) -> list[str]:
    """Page errors and console errors of ``page`` from now on (kept across its navigations)."""
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.on("console", lambda msg: errors.append(f"console {msg.type}: {msg.text}") if msg.type == "error" else None)
    return errors


def _search_results(page) -> int:
    """The number of results on a search page, once Sphinx has listed them all."""
    try:  # Sphinx lists the results one by one, then writes its summary line
        page.wait_for_function(
            "/finished|did not match/.test((document.querySelector('#search-results .search-summary') || {}).innerText)",
            timeout=20_000,
        )
    except Exception:  # noqa: BLE001 - zero results is reported, not raised
        pass
    return page.evaluate("document.querySelectorAll('#search-results li').length")


def check_search(offline: OfflineContext, base_url: str, query: str = "quaternion") -> tuple[int, list[str]]:
    """Search the book for ``query``; return the number of results and the page errors.

    ``base_url`` is the book's root, served (http://…/) or on disk (file:///…/).
    """
    page = offline.context.new_page()
    errors = _collect_errors(page)
    try:
        page.goto(f"{base_url}search.html?q={query}", wait_until="load")
        count = _search_results(page)
        page.wait_for_timeout(200)  # errors of the results' excerpts (fetched after the list) arrive
    finally:
        page.close()
    return count, errors


def search_from_page(offline: OfflineContext, url: str, query: str) -> tuple[str, int, list[str]]:
    """A reader's search from ``url``: click the search button on screen, type ``query``, press Enter.

    Returns where the browser landed, the number of results there, and the errors on both pages.
    """
    page = offline.context.new_page()
    errors = _collect_errors(page)
    try:
        page.goto(url, wait_until="load")
        page.locator(".search-button__button:visible").first.click()
        page.keyboard.type(query)
        with page.expect_navigation(wait_until="load"):
            page.keyboard.press("Enter")
        count = _search_results(page)
        page.wait_for_timeout(200)
        return page.url, count, errors
    finally:
        page.close()


# ----------------------------------------------------------------------------- the page shell
# Icons. The theme's icons are glyphs of an icon font (Font Awesome), put in by its CSS: an
# <i class="fa-solid fa-sun"> gets a ::before whose content is the sun's code point, and some rules
# draw icons by themselves (an admonition title's ::after). Each visible icon must be drawn from the
# icon font (not a fallback font: the CSS did not apply or the font did not load), with a glyph the
# served font really has (a missing one is drawn as the font's empty .notdef), and, for the icon
# elements, with pixels that stand out from the background (light and dark mode alike).
_ICONS_JS = r"""() => {
  const icons = [];
  const visible = e => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
  const codePoint = content => Array.from(content).map(c => c.codePointAt(0))
      .find(c => c >= 0xE000 && c <= 0xF8FF);
  for (const e of document.querySelectorAll('body *')) {
    if (e.tagName.startsWith('MJX-') || !visible(e)) continue;  // MathJax draws its glyphs with ::before too
    const element = /(^|\s)fa-/.test(e.getAttribute('class') || '');
    for (const pseudo of ['before', 'after']) {
      const point = codePoint(getComputedStyle(e, '::' + pseudo).content);
      if (point === undefined && !(element && pseudo === 'before')) continue;
      const r = e.getBoundingClientRect();
      e.setAttribute('data-quatbook-icon', icons.length);
      icons.push({index: icons.length, pseudo, point: point === undefined ? null : point, element,
                  name: e.tagName.toLowerCase() + '.' + Array.from(e.classList).join('.'),
                  // on the first screen: its pixels are looked at
                  box: r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth
                      ? [r.left, r.top, r.right, r.bottom] : null});
      break;
    }
  }
  return icons;
}"""


def _fonts_of_pseudo_elements(page) -> dict[tuple[int, str], list[str]]:
    """For each element marked data-quatbook-icon: the fonts Chromium drew its ::before/::after with."""
    cdp = page.context.new_cdp_session(page)
    try:
        cdp.send("DOM.enable")
        cdp.send("CSS.enable")
        fonts = {}
        root = cdp.send("DOM.getDocument", {"depth": 0})["root"]["nodeId"]
        for node_id in cdp.send("DOM.querySelectorAll", {"nodeId": root, "selector": "[data-quatbook-icon]"})["nodeIds"]:
            node = cdp.send("DOM.describeNode", {"nodeId": node_id, "depth": 1})["node"]
            attributes = dict(zip(node["attributes"][::2], node["attributes"][1::2]))
            for pseudo in node.get("pseudoElements", []):
                used = cdp.send("CSS.getPlatformFontsForNode", {"nodeId": pseudo["nodeId"]})["fonts"]
                fonts[(int(attributes["data-quatbook-icon"]), pseudo.get("pseudoType"))] = [
                    f["postScriptName"] for f in used if f["glyphCount"]]
        return fonts
    finally:
        cdp.detach()


def _icon_fonts_loaded(page) -> dict[str, set[int]]:
    """PostScript name → code points, for every icon font file (woff2/ttf) the page loaded."""
    from fontTools.ttLib import TTFont

    urls = page.evaluate(
        "performance.getEntriesByType('resource').map(r => r.name).filter(u => /fontawesome.*\\.(woff2|ttf)/.test(u))")
    fonts = {}
    for url in urls:
        font = TTFont(io.BytesIO(page.request.get(url).body()))
        fonts[font["name"].getDebugName(6)] = set(font.getBestCmap())
    return fonts


def _has_ink(image) -> bool:
    """Whether a small picture shows something besides its background (its commonest colour)."""
    colours = image.getcolors(image.width * image.height)
    background = max(colours)[1]
    ink = sum(count for count, colour in colours if max(abs(a - b) for a, b in zip(colour, background)) > 60)
    return ink >= 6


def icon_problems(page) -> list[str]:
    """Every visible icon on the page that a reader would not see (empty when all show).

    Icon elements on the first screen are also looked at: the screen is taken as it is, unscrolled.
    """
    from PIL import Image

    problems = [f"page loads {u} (1.5 MB; the theme's CSS draws the icons)" for u in
                page.evaluate("performance.getEntriesByType('resource').map(r => r.name)") if "/fontawesome.js" in u]
    icons = page.evaluate(_ICONS_JS)
    fonts = _fonts_of_pseudo_elements(page)
    glyphs = _icon_fonts_loaded(page)
    screen = Image.open(io.BytesIO(page.screenshot(animations="disabled"))).convert("RGB")
    for icon in icons:
        where = f"{icon['name']}::{icon['pseudo']}"
        drawn_with = fonts.get((icon["index"], icon["pseudo"]), [])
        if icon["point"] is None:
            problems.append(f"{where}: no icon (the icon font's CSS did not apply)")
        elif not drawn_with or not all(name in glyphs for name in drawn_with):
            problems.append(f"{where}: U+{icon['point']:04X} drawn with {drawn_with or 'nothing'}, not the icon font")
        elif not all(icon["point"] in glyphs[name] for name in drawn_with):
            problems.append(f"{where}: the icon font has no glyph for U+{icon['point']:04X} (blank)")
        elif icon["element"] and icon["box"]:
            if not _has_ink(screen.crop([round(x) for x in icon["box"]])):
                problems.append(f"{where}: U+{icon['point']:04X} does not stand out from its background")
    return problems


def header_icon_problems(page) -> list[str]:
    """icon_problems on the page as it loads, then with each header menu (launch, download) open."""
    problems = icon_problems(page)
    toggles = page.locator(".bd-header-article .dropdown-toggle")
    for i in range(toggles.count()):
        if toggles.nth(i).is_visible():
            toggles.nth(i).click()
            problems += [f"menu {i + 1} open: {p}" for p in icon_problems(page)]
            page.keyboard.press("Escape")
    return sorted(set(problems))


# Accessibility: axe-core (tests/package.json; `make axe` installs it) run inside the page.
AXE_JS = Path(__file__).resolve().parent / "node_modules" / "axe-core" / "axe.min.js"
#: The impacts that count: axe's "serious" and "critical" (its "minor" and "moderate" are advice).
AXE_IMPACTS = ("serious", "critical")

_AXE_RUN_JS = """async (exclude) => {
  const result = await axe.run(exclude.length ? {exclude: exclude.map(s => [s])} : document,
                               {resultTypes: ['violations']});
  return result.violations.flatMap(v => v.nodes.map(n => ({
      rule: v.id, impact: n.impact || v.impact, help: v.help, target: n.target.join(' '),
      why: (n.failureSummary || '').split('\\n').slice(1).join(' ').trim()})));
}"""


def draw_figures(page) -> None:
    """Every figure drawn, as a reader scrolling past each would see it (figures draw when near)."""
    page.evaluate(_READY_JS)
    _scroll_through_figures(page)


def open_everything(page) -> None:
    """What a reader can bring on screen: collapsed blocks opened, every figure drawn."""
    _reveal_hidden_content(page)
    draw_figures(page)


def axe_violations(page, exclude: tuple[str, ...] = (), impacts: tuple[str, ...] = AXE_IMPACTS) -> list[str]:
    """axe-core's violations of the given impacts on the page as it is now, one line per element.

    ``exclude``: CSS selectors of parts axe should not look into.
    """
    if not AXE_JS.is_file():
        raise FileNotFoundError(f"{AXE_JS} is missing: `make axe` (npm ci --prefix tests) installs it.")
    page.add_script_tag(path=str(AXE_JS))
    return [
        f"{v['impact']} {v['rule']} ({v['help']}): {v['target']}" + (f" - {v['why']}" if v["why"] else "")
        for v in page.evaluate(_AXE_RUN_JS, list(exclude))
        if v["impact"] in impacts
    ]


def description_problems(page) -> list[str]:
    """What is wrong with the page's <meta name="description"> (what search engines show under its title)."""
    found = page.evaluate("Array.from(document.querySelectorAll('meta[name=\"description\"]')).map(m => m.content)")
    if len(found) != 1:
        return [f"{len(found)} meta descriptions (one is wanted)"]
    text, problems = found[0], []
    if len(text) < 40:
        problems.append(f"description too short to say what the page is about: {text!r}")
    if len(text) > 170:
        problems.append(f"description longer than a search result shows ({len(text)} characters)")
    if re.search(r"\\[A-Za-z]|\$", text):
        problems.append(f"TeX in the description: {text!r}")
    return problems


# Print. A4 paper is about 718 CSS pixels wide inside the default margins: the page is laid out at
# that width in print media, as Chrome does when a reader presses Ctrl+P.
PRINT_WIDTH = 718
#: What the screen shows and paper must not: each selector, and what it is.
NOT_PRINTED = {
    "#pst-primary-sidebar": "the book's sidebar",
    "#pst-secondary-sidebar": "the page's contents sidebar",
    ".bd-header-article": "the header buttons (launch, download, fullscreen, mode, search)",
    ".prev-next-footer": "the previous/next links",
    "#pst-back-to-top": "the back-to-top button",
    ".quatbook-controls": "the slider controls under a figure",
    ".modebar-container": "plotly's toolbar",
    "button.copybtn": "the copy buttons of code blocks",
    "button.toggle-button": "the show/hide buttons of solutions",
    ".notebook-downloads": "the notebook download links",
    "details.hide > summary": "the show/hide rows of code cells",
}

_PRINTED_JS = """(notPrinted) => {
  const shown = e => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
  const problems = [];
  for (const [selector, what] of Object.entries(notPrinted)) {
    const n = Array.from(document.querySelectorAll(selector)).filter(shown).length;
    if (n) problems.push(`prints ${what} (${n} × ${selector})`);
  }
  const figures = Array.from(document.querySelectorAll('.quatbook-plotly, .js-plotly-plot'));
  const gone = figures.filter(f => !shown(f) || f.getBoundingClientRect().height < 50).length;
  if (gone) problems.push(`${gone} of ${figures.length} figures not printed`);
  for (const pre of document.querySelectorAll('article pre'))
    if (shown(pre) && pre.scrollWidth > pre.clientWidth + 1)
      problems.push(`a code line runs off the paper: ${pre.textContent.trim().split('\\n')[0].slice(0, 60)}`);
  return problems;
}"""


def printed_page_problems(page) -> list[str]:
    """What the page would print that it should not, or lose that it should keep (its figures)."""
    size = page.viewport_size
    page.set_viewport_size({"width": PRINT_WIDTH, "height": size["height"]})
    page.emulate_media(media="print")
    try:
        page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        return page.evaluate(_PRINTED_JS, NOT_PRINTED)
    finally:
        page.emulate_media(media="screen")
        page.set_viewport_size(size)


def visible_search_controls(page) -> list[str]:
    """The search fields and buttons a reader sees on the screen as the page loads (one is enough)."""
    return page.evaluate(
        """() => Array.from(document.querySelectorAll('.search-button__button, form.bd-search'))
             .filter(e => !e.closest('dialog') && e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden')
             .map(e => e.tagName.toLowerCase() + '.' + Array.from(e.classList).join('.'))"""
    )


def print_problems(reports: list[PageReport], file=sys.stdout) -> None:
    for r in reports:
        for p in r.problems():
            print(f"{r.url}: {p}", file=file)


__all__ = [
    "AXE_JS", "PHONE", "REPO", "VIEWPORT", "Build", "LocalServer", "OfflineContext", "PageReport", "SliderResult",
    "axe_violations", "check_page", "check_search", "description_problems", "draw_figures", "ensure_build", "header_icon_problems", "icon_problems", "is_fresh",
    "launch_chromium", "open_everything", "page_url_path", "printed_page_problems", "search_from_page", "toc_pages", "visible_search_controls",
]
