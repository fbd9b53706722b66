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
import gzip
import http.server
import io
import json
import os
import re
import subprocess
import sys
import threading
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlsplit

import yaml
from filelock import FileLock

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

#: TeX that the build (book/_ext/static_maths.py) should have typeset; found in a page's text it means the maths did not render.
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


def source_pages(book_root: Path = REPO) -> list[str]:
    """The pages of highlighted source that Sphinx's viewcode writes for the API reference
    (``_modules/quatbook/rotation``, one per module that an API page documents with ``automodule``,
    packages aside: their names are their modules'), and their index (``_modules/index``)."""
    import importlib.util

    toc = set(toc_pages(book_root))
    modules = []
    for page in sorted((Path(book_root) / "book" / "api").glob("*.md")):
        if f"book/api/{page.stem}" not in toc:
            continue
        for name in re.findall(r"^\.\. automodule:: (\S+)", page.read_text(encoding="utf-8"), re.MULTILINE):
            spec = importlib.util.find_spec(name)
            if spec is not None and spec.origin and not spec.origin.endswith("__init__.py"):
                modules.append("_modules/" + name.replace(".", "/"))
    return ["_modules/index", *modules] if modules else []


def page_url_path(page: str) -> str:
    """The URL path of a document's HTML page, e.g. ``book/intro`` → ``book/intro.html``."""
    return f"{page}.html"


# ----------------------------------------------------------------------------- the build
SOURCE_GLOBS = ("_config.yml", "_toc.yml", "requirements.txt", "book/**/*", "src/quatbook/**/*.py",
                "src/quatbook/**/*.js")
#: Folders under the sources that are not sources: caches, and the Node packages that npm installs from
#: their package-lock.json (which is a source), with new times whenever npm reinstalls them.
NOT_SOURCES = {"__pycache__", ".ipynb_checkpoints", "node_modules"}


def newest_source_mtime(book_root: Path = REPO) -> float:
    newest = 0.0
    for pattern in SOURCE_GLOBS:
        for path in Path(book_root).glob(pattern):
            if path.is_file() and not NOT_SOURCES & set(path.parts):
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


#: One test run, shared by its pytest-xdist workers (``PYTEST_XDIST_TESTRUNUID``), or this process alone.
RUN_ID = os.environ.get("PYTEST_XDIST_TESTRUNUID") or uuid.uuid4().hex


def _build_lock(book_root: Path) -> FileLock:
    """One build of a book root at a time, across the processes of a test run (pytest-xdist's workers)."""
    folder = Path(book_root) / "_build"
    folder.mkdir(exist_ok=True)
    return FileLock(folder / ".tests-build.lock")


def _record_path(book_root: Path) -> Path:
    return Path(book_root) / "_build" / ".tests-builds.json"


def _made_this_session(book_root: Path, edition: str, html: Path) -> Build | None:
    """The build of this edition that this test run made, with its result, if it is still fresh.

    The first test that needs the book builds it and writes down how the build went (in
    ``_build/.tests-builds.json``, for the run's other workers too); every later test, the build's own
    -W check among them, is handed that build.
    """
    try:
        made = json.loads(_record_path(book_root).read_text(encoding="utf-8")).get(edition)
    except (OSError, ValueError):
        return None
    if made is None or made["run"] != RUN_ID or not is_fresh(html, book_root):
        return None
    return Build(html, built_now=True, returncode=made["returncode"], log_tail=made["log_tail"])


def _write_down(book_root: Path, edition: str, build: Build) -> Build:
    path = _record_path(book_root)
    try:
        records = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        records = {}
    records[edition] = {"run": RUN_ID, "returncode": build.returncode, "log_tail": build.log_tail}
    path.write_text(json.dumps(records), encoding="utf-8")
    return build


def ensure_build(book_root: Path = REPO) -> Build:
    """The HTML to test: $QUATBOOK_HTML as it is, else the repository's _build/html, rebuilt if stale.

    While another process or thread of the test run is building it (:func:`start_building`), this
    waits for that build and returns it.
    """
    if os.environ.get("QUATBOOK_HTML"):
        html = Path(os.environ["QUATBOOK_HTML"]).resolve()
        if not (html / "index.html").is_file():
            raise FileNotFoundError(f"QUATBOOK_HTML={html} holds no built book (no index.html).")
        return Build(html, built_now=False)
    html = Path(book_root) / "_build" / "html"
    with _build_lock(book_root):
        made = _made_this_session(book_root, "teacher", html)
        if made is not None:
            return made
        if is_fresh(html, book_root):
            return Build(html, built_now=False)
        # --all: re-read every chapter, since a change in src/quatbook does not mark chapters outdated.
        command = ["jupyter-book", "build", str(book_root), "--all", "-W", "-n", "--keep-going"]
        result = subprocess.run(command, cwd=book_root, capture_output=True, text=True)
        log = result.stdout + result.stderr
        tail = "\n".join(line for line in log.splitlines()[-60:])
        if not (html / "index.html").is_file():
            raise RuntimeError(f"`{' '.join(command)}` produced no HTML:\n{tail}")
        return _write_down(book_root, "teacher", Build(html, built_now=True, returncode=result.returncode, log_tail=tail))


def student_html(teacher_html: Path) -> Path:
    """Where the student edition of a build lives: ``<root>/_build/student/_build/html`` beside ``<root>/_build/html``."""
    return Path(teacher_html).parent / "student" / "_build" / "html"


def ensure_student_build(book_root: Path = REPO) -> Build:
    """The student edition to test, beside the teacher edition of :func:`ensure_build`.

    With $QUATBOOK_HTML, the student edition beside that build, as it is (CI's test job gets both
    editions from its build job). Else ``_build/student/_build/html``, reused when it is fresh and was
    built after the teacher edition (``make book`` builds both), and otherwise built now by
    ``book/_ext/student_edition.py``, which reuses the teacher build's execution cache: ``make test``
    builds neither edition twice.

    Raises
    ------
    FileNotFoundError
        When $QUATBOOK_HTML names a build without a student edition beside it.
    """
    teacher = ensure_build(book_root)
    html = student_html(teacher.html)
    if os.environ.get("QUATBOOK_HTML"):
        if not (html / "index.html").is_file():
            raise FileNotFoundError(f"no student edition beside QUATBOOK_HTML={teacher.html} (looked in {html}).")
        return Build(html, built_now=False)
    with _build_lock(book_root):
        made = _made_this_session(book_root, "student", html)
        if made is not None:
            return made
        if is_fresh(html, book_root) and build_time(html) >= build_time(teacher.html):
            return Build(html, built_now=False)
        import student_edition  # book/_ext: on the tests' pythonpath

        return _write_down(book_root, "student", Build(html, built_now=True, returncode=student_edition.build(book_root)))


_BACKGROUND: list[threading.Thread] = []


def start_building(book_root: Path = REPO, student: bool = False) -> None:
    """Build the book (and the student edition) in a background thread if it is stale, so that the
    tests that need no book run meanwhile.

    Every build goes through :func:`ensure_build` and :func:`ensure_student_build`, which hold a lock
    file while they check and build: a test that needs the book waits for this build, and a second
    process of the run (a pytest-xdist worker) that starts building too finds the book fresh and built
    by this run once it has waited, and builds nothing. :func:`finish_building` waits for the thread
    at the end of the session, so that no process leaves a build half written.
    """
    if os.environ.get("QUATBOOK_HTML"):
        return

    def build():
        try:
            ensure_build(book_root)
            if student:
                ensure_student_build(book_root)
        except Exception:  # noqa: BLE001 - the first test that needs the build builds it again, and reports why
            pass

    thread = threading.Thread(target=build, name="book build", daemon=True)
    thread.start()
    _BACKGROUND.append(thread)


def finish_building() -> None:
    """Wait for the background builds of :func:`start_building`."""
    while _BACKGROUND:
        _BACKGROUND.pop().join()


# ----------------------------------------------------------------------------- the server
class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's name
        pass


class _CompressingHandler(_QuietHandler):
    """Sends text files gzip-compressed to a browser that accepts it, as static hosts such as
    GitHub Pages do; what Lighthouse times then matches what a reader of the published book waits for."""

    COMPRESSED_TYPES = (".html", ".js", ".css", ".svg", ".json", ".txt", ".map")

    def do_GET(self):  # noqa: N802 - the base class's name
        path = Path(self.translate_path(self.path))
        if path.is_dir():
            path = path / "index.html"
        if "gzip" not in self.headers.get("Accept-Encoding", "") or path.suffix not in self.COMPRESSED_TYPES or not path.is_file():
            return super().do_GET()
        body = _gzipped(path, path.stat().st_mtime)
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(str(path)))
        self.send_header("Content-Encoding", "gzip")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)


@functools.lru_cache(maxsize=512)
def _gzipped(path: Path, mtime: float) -> bytes:
    return gzip.compress(path.read_bytes(), compresslevel=6)


class _Server(http.server.ThreadingHTTPServer):
    def handle_error(self, request, client_address):
        """A page closed while it still loads (a font, say) breaks its connection: not a server error."""
        if not isinstance(sys.exc_info()[1], (BrokenPipeError, ConnectionResetError)):
            super().handle_error(request, client_address)


class LocalServer:
    """Serve a folder on 127.0.0.1 (a free port) from a daemon thread; use as a context manager.

    With ``compress=True`` text files go out gzip-compressed, as a static host sends them.
    """

    def __init__(self, directory: Path, compress: bool = False):
        handler = functools.partial(_CompressingHandler if compress else _QuietHandler, directory=str(directory))
        self.httpd = _Server(("127.0.0.1", 0), handler)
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


def in_chromium(work, *args):
    """``work(browser, *args)`` with a Chromium of its own, in a fresh thread; returns what it returns.

    nbclient, run by earlier tests, can leave an asyncio loop behind in the main thread, and
    Playwright's sync API refuses to start inside one.
    """
    from concurrent.futures import ThreadPoolExecutor

    from playwright.sync_api import sync_playwright

    def run():
        with sync_playwright() as playwright:
            browser = launch_chromium(playwright)
            try:
                return work(browser, *args)
            finally:
                browser.close()

    with ThreadPoolExecutor(max_workers=1) as pool:
        return pool.submit(run).result()


# ----------------------------------------------------------------------------- offline guard
def is_local(url: str) -> bool:
    parts = urlsplit(url)
    if parts.scheme in ("data", "blob", "about", "javascript", "file"):
        return True
    return parts.hostname in LOCAL_HOSTS


#: Records every layout shift that no click or key press caused (what CLS counts), from the page's start.
_LAYOUT_SHIFT_OBSERVER = """
window.__quatbookShifts = [];
if (window.PerformanceObserver && PerformanceObserver.supportedEntryTypes.includes('layout-shift'))
  new PerformanceObserver(list => { for (const e of list.getEntries()) if (!e.hadRecentInput)
    window.__quatbookShifts.push({t: e.startTime, v: e.value,
      what: (e.sources || []).map(s => s.node ? (s.node.nodeName + '.' + (s.node.className || '')).slice(0, 50) : '').join(' ')});
  }).observe({type: 'layout-shift', buffered: true});
"""

#: The most layout shift a page may have while a reader scrolls through it: issue 12's goal, under
#: Lighthouse's "good" line of 0.1. The pages measure 0–0.036 (they were 0.35–0.9);
#: benchmarks/page_weight.py prints each page's value.
LAYOUT_SHIFT_LIMIT = 0.1


def layout_shift_while_scrolling(page, pixels_per_step: int = 600, pause_ms: int = 100) -> tuple[float, str]:
    """Scroll through the page as a reader flicks through it (6000 px/s), then return its cumulative
    layout shift, the largest session window (shifts under 1 s apart, at most 5 s long) as Chrome
    and Lighthouse define it, with the elements that moved most in that window."""
    height = page.evaluate("document.body.scrollHeight")
    for _ in range(0, height, pixels_per_step):
        page.mouse.wheel(0, pixels_per_step)
        page.wait_for_timeout(pause_ms)
    page.wait_for_timeout(300)
    shifts = page.evaluate("window.__quatbookShifts || []")
    best, best_what, current, what, start, last = 0.0, "", 0.0, [], -1e9, -1e9
    for shift in shifts:
        if shift["t"] - last > 1000 or shift["t"] - start > 5000:
            current, what, start = 0.0, [], shift["t"]
        current += shift["v"]
        what.append((shift["v"], shift["what"]))
        last = shift["t"]
        if current > best:
            best, best_what = current, max(what)[1]
    page.evaluate("window.scrollTo(0, 0)")
    return best, best_what


class OfflineContext:
    """A browser context in which only 127.0.0.1 answers; everything else is aborted and counted.

    ``viewport`` and ``color_scheme`` ("light" or "dark": what the reader's system prefers, which
    the theme's default "auto" mode follows) set the screen the pages are seen on.
    """

    def __init__(self, browser, viewport: dict = VIEWPORT, color_scheme: str = "light"):
        self.context = browser.new_context(viewport=viewport, color_scheme=color_scheme, service_workers="block")
        self.context.add_init_script(_LAYOUT_SHIFT_OBSERVER)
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
    kind: str = "slider"  # or "buttons": an HTML button of the figure (a choice such as the way round, or play)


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
    mathjax_in_browser: bool = False  # a MathJax script runs in the page (the book's maths is typeset at build time)
    raw_tex: list[str] = field(default_factory=list)
    figures: int = 0
    figures_drawn: int = 0
    broken_images: list[str] = field(default_factory=list)
    dead_widgets: int = 0
    # elements other than the chapter's sections that are laid out only near the screen (content-visibility):
    # each counts as 800 px tall until drawn, so the page jumps as the reader reaches it
    lazy_boxes: list[str] = field(default_factory=list)
    hidden_left: int = 0  # collapsed solutions/dropdowns that did not open when clicked
    wide_on_phone: list[str] = field(default_factory=list)  # inline formulas or code clipped at 390 px
    wide_displays_on_phone: list[str] = field(default_factory=list)  # display equations wider than the column
    layout_shift: float = 0.0  # CLS while scrolling through the page at 1280 px
    layout_shift_on_phone: float = 0.0  # the same at 390 px
    layout_shift_cause: str = ""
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
            out.append(f"typeset {self.math_rendered} of {self.math_elements} maths elements (book/_ext/static_maths.py)")
        if self.math_errors:
            out.append(f"{self.math_errors} TeX error(s) (mjx-merror)")
        if self.mathjax_in_browser:
            out.append("the page runs MathJax in the browser: its maths is typeset at build time (book/_ext/static_maths.py)")
        if self.math_without_mathml:
            out.append(f"{self.math_without_mathml} formula(s) without MathML for screen readers (typeset.js: AssistiveMmlHandler)")
        out += [f"raw TeX left in the text: {t!r}" for t in self.raw_tex]
        out += [f"inline formula or code wider than a 390 px phone (split it; code wraps with book/_static/quatbook.css): {w}"
                for w in self.wide_on_phone]
        out += [f"display equation wider than the column on a 390 px phone (break it with aligned): {w}"
                for w in self.wide_displays_on_phone]
        for width, shift in (("1280", self.layout_shift), ("390", self.layout_shift_on_phone)):
            if shift > LAYOUT_SHIFT_LIMIT:
                out.append(f"layout shift {shift:.3f} at {width} px while scrolling (limit {LAYOUT_SHIFT_LIMIT}; "
                           f"moved most: {self.layout_shift_cause})")
        if self.figures_drawn < self.figures:
            out.append(f"only {self.figures_drawn} of {self.figures} figures drawn")
        out += [f"image not shown: {src}" for src in self.broken_images]
        if self.hidden_left:
            out.append(f"{self.hidden_left} collapsed block(s) did not open when clicked")
        out += [f"laid out only near the screen, and 800 px tall until then (content-visibility; "
                f"book/_static/quatbook.css): {b}" for b in self.lazy_boxes]
        if self.dead_widgets:
            out.append(f"{self.dead_widgets} ipywidgets output(s) shown (dead without a kernel)")
        for s in self.sliders + self.buttons:
            if not (s.moved and s.changed) or s.note:
                out.append(
                    f"figure {s.figure} {s.kind} {s.slider} ({s.prefix}{s.labels[:1]}…) from the keyboard: "
                    f"{'moved' if s.moved else 'did not move'}, figure {'changed' if s.changed else 'unchanged'}"
                    + (f" ({s.note})" if s.note else "")
                )
        return out


#: The part of a page that holds the chapter (the theme's article).
_ARTICLE = "(document.querySelector('article.bd-article') || document.querySelector('main') || document.body)"


_READY_JS = """
async () => {
  await document.fonts.ready;
  const deadline = performance.now() + 10000;
  // The figures (the explorables) draw as the page is read: wait until each has its readout
  const drawn = () => Array.from(document.querySelectorAll('.qb-explorable-page')).every(d => d.querySelector('.qb-state .qb-line'));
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
  const figures = Array.from(document.querySelectorAll('.qb-explorable-page'));
  return {
    math_elements: maths.length,
    math_rendered: maths.filter(m => m.querySelector('mjx-container')).length,
    math_errors: article.querySelectorAll('mjx-merror').length,
    math_without_mathml: Array.from(article.querySelectorAll('mjx-container'))
        .filter(c => c.getBoundingClientRect().width > 0 && !c.querySelector('mjx-assistive-mml math')).length,
    mathjax_in_browser: !!window.MathJax || !!document.querySelector('script[src*="mathjax" i]'),
    text: clone.textContent,
    figures: figures.length,
    // drawn: the drawing is there, with something in it, and the readout has its lines
    figures_drawn: figures.filter(d => d.querySelector('.qb-drawing svg path, .qb-drawing svg line') && d.querySelector('.qb-state .qb-line')).length,
    broken_images: Array.from(article.querySelectorAll('img'))
        .filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src')),
    dead_widgets: document.querySelectorAll(
        'script[type="application/vnd.jupyter.widget-view+json"], script[type="application/vnd.jupyter.widget-state+json"], .jupyter-widgets').length,
    lazy_boxes: Array.from(article.querySelectorAll('*'))
        .filter(e => getComputedStyle(e).contentVisibility === 'auto' && !(e.localName === 'section' && e.parentElement.localName === 'section'))
        .map(e => e.localName + (e.id ? '#' + e.id : '') + ' in ' + e.parentElement.localName + '.' + e.parentElement.classList[0]),
  };
}
"""

_INSPECT_JS = _INSPECT_JS.replace("ARTICLE", _ARTICLE)

_CONTROLS_JS = """
() => Array.from(document.querySelectorAll('figure.qb-explorable')).map((box, f) => {
  box.setAttribute('data-quatbook-index', f);
  const name = e => ((e.labels && e.labels.length ? Array.from(e.labels).map(l => l.querySelector('.qb-range-label')?.textContent || l.textContent).join(' ') : '')
                     || e.getAttribute('aria-label') || '').trim();
  return {
    sliders: Array.from(box.querySelectorAll('.qb-controls input[type=range]')).map((r, s) => {
      r.id = r.id || `quatbook-check-${f}-${s}`;
      const step = Number(r.step) || 1;
      return {id: r.id, name: name(r), steps: Math.round((Number(r.max) - Number(r.min)) / step) + 1,
              active: Math.round((Number(r.value) - Number(r.min)) / step), valuetext: r.getAttribute('aria-valuetext') || ''};
      // (steps count from 0 at the slider's min: "step" below is (value - min) / step)
    }),
    // the figure's choices and Play ("Reset view" changes nothing until the view has been turned)
    buttons: Array.from(box.querySelectorAll('.qb-controls button')).filter(b => !b.classList.contains('qb-reset') && !b.hidden).map(b => ({
      label: (b.getAttribute('aria-label') || b.textContent).trim(), pressed: b.getAttribute('aria-pressed'),
      play: b.classList.contains('qb-play')})),
  };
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


def _scroll_through_page(page) -> None:
    """Scroll through the page a screen at a time, as a reader would, and back to the top: the
    browser draws each section it passes (content-visibility) and fetches the lazy pictures there."""
    height, step = page.evaluate("[document.body.scrollHeight, window.innerHeight]")
    for y in range(0, height, step):
        page.evaluate(f"window.scrollTo(0, {y})")
        page.wait_for_timeout(30)
    page.evaluate("window.scrollTo(0, 0)")


def scroll_to(locator) -> None:
    """Scroll an element to the middle of the screen, as a link to it or a page's script would.

    That also makes the browser draw the section it is in (the book's sections far from the screen
    are skipped: content-visibility in quatbook.css); Playwright's own scrolling does not always.
    """
    locator.evaluate("e => e.scrollIntoView({block: 'center'})")


def _figure_pixels(page, figure_index: int) -> bytes:
    """The pixels of a figure's drawing (its scenes and plots)."""
    return page.locator(f'[data-quatbook-index="{figure_index}"] .qb-drawing').screenshot(animations="disabled")


def _redrawn(page, figure_index: int, before: bytes) -> bool:
    """Whether the drawing differs from ``before`` (a figure redraws on the frame after its input)."""
    for _ in range(10):
        page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        if _figure_pixels(page, figure_index) != before:
            return True
        page.wait_for_timeout(100)
    return False


def _focused(page) -> str:
    return page.evaluate("document.activeElement ? (document.activeElement.id || document.activeElement.textContent.trim()) : ''")


def tab_reachable(page, wanted: set[str], limit: int = 800) -> set[str]:
    """The figure controls (ids of sliders, 'f<figure>:<label>' of buttons) that Tab reaches from the top
    (it stops once it has reached every one of ``wanted``, or gone round the page)."""
    page.evaluate("() => { document.activeElement && document.activeElement.blur(); window.scrollTo(0, 0); }")
    seen, first = set(), None
    for _ in range(limit):
        page.keyboard.press("Tab")
        here = page.evaluate(
            """() => { const e = document.activeElement; const box = e && e.closest('figure.qb-explorable');
                       if (!e || e === document.body) return null;
                       const key = e.id || e.outerHTML.slice(0, 120);
                       if (!box || !box.querySelector('.qb-controls').contains(e)) return ['other', key];
                       return ['control', e.matches('input') ? e.id
                               : `f${box.dataset.quatbookIndex}:${(e.getAttribute('aria-label') || e.textContent).trim()}`]; }"""
        )
        if here is None:
            continue
        if here == first:
            break  # round the page once
        first = first or here
        if here[0] == "control":
            seen.add(here[1])
            if wanted <= seen:
                break
    return seen


def move_slider(page, figure_index: int, slider_index: int, info: dict, reachable: set[str]) -> SliderResult:
    """Move one slider from the keyboard (arrow keys, then End), and compare the drawing with what it was."""
    result = SliderResult(figure_index, slider_index, info["steps"], [info["valuetext"]], info["name"])
    problems = []
    if not info["name"]:
        problems.append("no accessible name")
    if not info["valuetext"]:
        problems.append("no aria-valuetext")
    if info["id"] not in reachable:
        problems.append("Tab does not reach it")
    if info["steps"] < 2:
        problems.append("fewer than two steps")
    slider = page.locator(f"#{info['id']}")
    scroll_to(slider)
    page.mouse.move(0, 0)  # a hover label would change the picture by itself
    before = _figure_pixels(page, figure_index)
    slider.focus()
    key = "ArrowLeft" if info["active"] == info["steps"] - 1 else "ArrowRight"
    for _ in range(min(10, info["steps"] - 1)):
        page.keyboard.press(key)
    step_of = f"(() => {{ const r = document.getElementById('{info['id']}'); return Math.round((Number(r.value) - Number(r.min)) / (Number(r.step) || 1)); }})()"
    moved_to = page.evaluate(f"[{step_of}, document.getElementById('{info['id']}').getAttribute('aria-valuetext')]")
    result.labels.append(moved_to[1])
    result.moved = moved_to[0] != info["active"] and moved_to[1] != info["valuetext"]
    if not result.moved:
        problems.append(f"{key} left it at step {moved_to[0]} ({moved_to[1]!r})")
    else:
        result.changed = _redrawn(page, figure_index, before)
        if not result.changed:
            problems.append(f"{info['valuetext']!r} → {moved_to[1]!r} drew the same picture")
    page.keyboard.press("End")
    end = page.evaluate(step_of)
    if end != info["steps"] - 1:
        problems.append(f"End took it to step {end}, not the last ({info['steps'] - 1})")
    page.keyboard.press("Home")
    home = page.evaluate(step_of)
    if home != 0:
        problems.append(f"Home took it to step {home}, not the first (0)")
    # Back where it started, so that the buttons are tried there: set as the slider's own input event
    # does, since the keys are tried above (one key press per step was a redraw per step, 40 s a page).
    page.evaluate("([id, step]) => { const range = document.getElementById(id); "
                  "range.value = Number(range.min) + step * (Number(range.step) || 1); range.dispatchEvent(new Event('input')); }",
                  [info["id"], info["active"]])
    result.note = "; ".join(problems)  # any problem is reported (PageReport.problems)
    return result


def press_buttons(page, figure_index: int, buttons: list[dict], reachable: set[str]) -> list[SliderResult]:
    """Press each figure button from the keyboard (Enter); a choice must change the drawing, play must move it."""
    results = []
    box = page.locator(f'[data-quatbook-index="{figure_index}"]')
    for b, info in enumerate(buttons):
        result = SliderResult(figure_index, b, 1, [info["label"]], "button ", kind="buttons")
        problems = []
        if not info["label"]:
            problems.append("no accessible name")
        if f"f{figure_index}:{info['label']}" not in reachable:
            problems.append("Tab does not reach it")
        if info["pressed"] == "true" and not info["play"]:
            continue  # the choice already shown: pressing it again changes nothing, by design
        button = box.locator(".qb-controls button:not(.qb-reset)").nth(b)
        scroll_to(button)
        page.mouse.move(0, 0)
        before = _figure_pixels(page, figure_index)
        button.focus()
        page.keyboard.press("Enter")
        if info["play"]:  # playing, its name says "Pause …"; pressed again, it pauses
            result.moved = (button.get_attribute("aria-label") or "").startswith("Pause")
            page.wait_for_timeout(700)
            page.keyboard.press("Enter")
            if not result.moved:
                problems.append(f"its name is {button.get_attribute('aria-label')!r} while it plays")
        else:
            result.moved = button.get_attribute("aria-pressed") == "true"
            if not result.moved:
                problems.append(f"aria-pressed is {button.get_attribute('aria-pressed')!r} after Enter")
        result.changed = _redrawn(page, figure_index, before)
        if not result.changed:
            problems.append("drew the same picture")
        result.note = "; ".join(problems)
        results.append(result)
    return results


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
        report.layout_shift, cause = layout_shift_while_scrolling(page)  # before any click opens a block
        report.layout_shift_cause = f"{cause} at 1280 px" if report.layout_shift > LAYOUT_SHIFT_LIMIT else ""
        report.hidden_left = _reveal_hidden_content(page)
        _scroll_through_page(page)
        seen = page.evaluate(_INSPECT_JS)
        for key in ("math_elements", "math_rendered", "math_errors", "math_without_mathml", "mathjax_in_browser",
                    "figures", "figures_drawn", "broken_images", "dead_widgets", "lazy_boxes"):
            setattr(report, key, seen[key])
        report.raw_tex = sorted(set(m.group(0)[:60] for m in RAW_TEX.finditer(seen["text"])))
        if move_sliders:
            controls = page.evaluate(_CONTROLS_JS)
            wanted = {s["id"] for f in controls for s in f["sliders"]} | {
                f"f{n}:{b['label']}" for n, f in enumerate(controls) for b in f["buttons"]}
            reachable = tab_reachable(page, wanted) if controls else set()
            for f, figure in enumerate(controls):
                for s, info in enumerate(figure["sliders"]):
                    report.sliders.append(move_slider(page, f, s, info, reachable))
                report.buttons += press_buttons(page, f, figure["buttons"], reachable)
            page.wait_for_timeout(50)  # let errors from the redraws arrive
    finally:
        page.close()
    report.wide_on_phone, report.wide_displays_on_phone, report.layout_shift_on_phone, cause = _on_a_phone(offline, url)
    if report.layout_shift_on_phone > LAYOUT_SHIFT_LIMIT:
        report.layout_shift_cause += f" {cause} at 390 px"
    report.external = sorted(set(offline.external()) - external_before)
    return report


PHONE = {"width": 390, "height": 844}

# Inline formulas and inline code that run past the right edge of the screen. MathJax 3 does not
# break inline maths across lines, so a long $…$ is clipped on a phone, and Sphinx keeps inline code
# on one line (span.pre is nowrap) unless the book's style sheet lets it wrap; display maths, code
# blocks and tables scroll sideways.
_WIDE_INLINE_JS = f"""() => {{
  const limit = document.documentElement.clientWidth, wide = [];
  for (const m of {_ARTICLE}.querySelectorAll('mjx-container:not([display="true"]), code, dt.sig')) {{
    if (m.closest('table, pre, .cell_output, .pst-scrollable-table-container, .highlight')) continue;
    const box = m.getBoundingClientRect();  // dt.sig: an API entry's signature (book/api/)
    if (box.width > 0 && (box.right > limit + 1 || (m.matches('dt.sig') && m.scrollWidth > m.clientWidth + 1)))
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


def _on_a_phone(offline: OfflineContext, url: str) -> tuple[list[str], list[str], float, str]:
    """The page loaded afresh at 390 px, as a phone loads it: its layout shift while scrolling, then
    (every block opened, every section laid out) its too-wide inline and display maths."""
    page = offline.context.new_page()
    try:
        page.set_viewport_size(PHONE)
        page.goto(url, wait_until="load", timeout=30_000)
        page.evaluate(_READY_JS)
        shift, cause = layout_shift_while_scrolling(page)
        _reveal_hidden_content(page)
        render_every_section(page)  # widths need layout only: no second scroll through the page
        return page.evaluate(_WIDE_INLINE_JS), page.evaluate(_WIDE_DISPLAY_JS), shift, cause
    finally:
        page.close()


# ----------------------------------------------------------------------------- static figures on a phone
#: The smallest font size, in CSS px, that a static figure may show on a 390 px phone. (Sub- and
#: superscripts inside a formula are drawn smaller, as in any typeset maths: a text counts at the
#: size of its largest glyphs.)
MIN_FIGURE_TEXT_PX = 9.0
#: matplotlib's SVGs draw text as glyph outlines (svg.fonttype "path") defined at 100 units to the em
#: (matplotlib.textpath.TextToPath.FONT_SCALE): a glyph's font size is 100 × the scale it is drawn at.
GLYPH_UNITS_PER_EM = 100
#: A PNG's (or JPEG's) text cannot be found among its pixels: it is taken to be this many points at
#: the dpi the file declares (matplotlib writes its dpi into the file).
PNG_TEXT_PT = 9.0


@dataclass
class StaticFigure:
    """One image in a chapter's code-cell outputs, as a 390 px phone shows it."""

    src: str
    kind: str  # "svg", or a raster image: "png", "jpeg", …
    bytes: int
    width: float  # CSS px on the page
    natural_width: int  # for a raster image its pixels; for an SVG its own width in CSS px
    texts: list[tuple[str, float]] = field(default_factory=list)  # (what a text says, its font size in CSS px)
    filter: str = "none"  # the CSS filter the page puts on it (the dark theme dims images)
    background: str = ""  # the CSS background colour behind it

    def smallest_text(self) -> tuple[str, float] | None:
        return min(self.texts, key=lambda t: t[1]) if self.texts else None

    def problems(self, min_px: float = MIN_FIGURE_TEXT_PX) -> list[str]:
        """What makes the figure hard to read on a phone, in words (empty when it is readable)."""
        name = self.src.rsplit("/", 1)[-1]
        out = []
        small = [(text, px) for text, px in self.texts if px < min_px]
        if small:
            text, px = min(small, key=lambda t: t[1])
            out.append(f"{name}: {len(small)} text(s) under {min_px:g} px at {self.width:.0f} px wide, the smallest "
                       f"{px:.1f} px ({text!r}): draw the figure narrower (panels in a column) or its text larger")
        if self.kind != "svg" and self.natural_width < 2 * self.width:
            out.append(f"{name}: a {self.kind.upper()} of {self.natural_width} px shown {self.width:.0f} px wide is "
                       "blurry on a 2× screen (use SVG)")
        return out


_FIGURE_TEXT_JS = f"""async ([glyphUnits]) => {{
  // The font size on screen of an SVG element's text: its size in the SVG's units times the scale
  // from those units to CSS px (getScreenCTM includes the viewBox and the element's own transforms).
  const scale = e => {{ const m = e.getScreenCTM(); return Math.sqrt(Math.abs(m.a * m.d - m.b * m.c)); }};
  const figures = [];
  for (const img of {_ARTICLE}.querySelectorAll('.cell_output img')) {{
    // The picture's own box: the img's box less any padding and border (the dark theme's card has some).
    const style = getComputedStyle(img), px = name => parseFloat(style[name]) || 0;
    const outer = img.getBoundingClientRect();
    const box = {{width: outer.width - px('paddingLeft') - px('paddingRight') - px('borderLeftWidth') - px('borderRightWidth'),
                 height: outer.height - px('paddingTop') - px('paddingBottom') - px('borderTopWidth') - px('borderBottomWidth')}};
    const blob = await (await fetch(img.src)).blob();
    const kind = blob.type === 'image/svg+xml' ? 'svg' : blob.type.replace('image/', '');
    const figure = {{src: img.src, kind, bytes: blob.size, width: box.width, natural_width: img.naturalWidth, texts: [],
                    filter: style.filter, background: style.backgroundColor}};
    if (kind === 'svg') {{
      // An <img> hides its SVG's elements: draw the same SVG inline, off screen, at the size the img has.
      const svg = new DOMParser().parseFromString(await blob.text(), 'image/svg+xml').documentElement;
      svg.setAttribute('width', box.width);
      svg.setAttribute('height', box.height);
      const holder = document.createElement('div');
      holder.style.cssText = 'position: absolute; left: -10000px; top: 0';
      holder.append(document.importNode(svg, true));
      document.body.append(holder);
      for (const text of holder.querySelectorAll('text')) {{  // real text (svg.fonttype "none", hand-made SVGs)
        const parts = [text, ...text.querySelectorAll('tspan')];
        figure.texts.push([text.textContent.trim(),
                           Math.max(...parts.map(t => parseFloat(getComputedStyle(t).fontSize) * scale(t)))]);
      }}
      for (const group of holder.querySelectorAll('g[id^="text_"]')) {{  // matplotlib's glyph outlines
        const glyphs = Array.from(group.querySelectorAll('use'));
        if (!glyphs.length) continue;
        const comment = Array.from(group.childNodes).find(n => n.nodeType === Node.COMMENT_NODE);
        figure.texts.push([comment ? comment.data.trim() : '', Math.max(...glyphs.map(g => glyphUnits * scale(g)))]);
      }}
      holder.remove();
    }}
    figures.push(figure);
  }}
  return figures;
}}"""


def _raster_dpi(url: str) -> float:
    """The dots per inch a PNG or JPEG declares (matplotlib writes its dpi into the file); 72 if it says none."""
    import urllib.request

    from PIL import Image

    with urllib.request.urlopen(url) as response:
        image = Image.open(io.BytesIO(response.read()))
    return float(image.info.get("dpi", (72, 72))[0])


def figures_on_a_phone(offline: OfflineContext, url: str, theme: str | None = None) -> list[StaticFigure]:
    """Every image in the page's code-cell outputs (the static figures), loaded afresh at 390 px.

    An SVG's texts are measured in the browser, each at its font size on screen; a PNG's (or other
    raster image's) text is estimated as :data:`PNG_TEXT_PT` points at its dpi, scaled as the image is. ``theme``
    ("light" or "dark") switches the book's theme first, as its light/dark button does.
    """
    page = offline.context.new_page()
    try:
        page.set_viewport_size(PHONE)
        page.goto(url, wait_until="load", timeout=30_000)
        if theme:
            page.evaluate("theme => { document.documentElement.dataset.theme = theme; }", theme)
        page.evaluate("document.fonts.ready")
        found = page.evaluate(_FIGURE_TEXT_JS, [GLYPH_UNITS_PER_EM])
    finally:
        page.close()
    figures = []
    for seen in found:
        figure = StaticFigure(**{**seen, "texts": [tuple(t) for t in seen["texts"]]})
        if figure.kind != "svg":
            px = PNG_TEXT_PT * _raster_dpi(figure.src) / 72 * figure.width / max(1, figure.natural_width)
            figure.texts = [(f"(taken to be {PNG_TEXT_PT:g} pt)", px)]
        figures.append(figure)
    return figures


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


def render_every_section(page) -> None:
    """Lay out and paint the whole page at once, as a reader scrolling to each part gets it.

    The book's CSS lets the browser skip the sections far from the screen (content-visibility),
    and a skipped section has no fonts or paint to check. Scroll positions do not change.
    """
    page.add_style_tag(content=".bd-article section { content-visibility: visible !important; }")
    page.evaluate("document.fonts.ready.then(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))))")


def icon_problems(page) -> list[str]:
    """Every visible icon on the page that a reader would not see (empty when all show).

    Icon elements on the first screen are also looked at: the screen is taken as it is, unscrolled.
    """
    from PIL import Image

    render_every_section(page)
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

_AXE_RUN_JS = """async ([exclude, rules]) => {
  // The page at rest, as a reader sees it: axe blends a colour with its element's opacity, so a
  // fade still under way reads as too faint (CI once measured links at about 4.4:1 in colours
  // like the links' own, blended). Finite transitions and animations are waited for, not skipped.
  await Promise.all(document.getAnimations()
    .filter(a => a.effect && a.effect.getComputedTiming().endTime !== Infinity)
    .map(a => a.finished.catch(() => null)));
  const options = {resultTypes: ['violations']};
  if (rules.length) options.runOnly = {type: 'rule', values: rules};
  const result = await axe.run(exclude.length ? {exclude: exclude.map(s => [s])} : document, options);
  return result.violations.flatMap(v => v.nodes.map(n => ({
      rule: v.id, impact: n.impact || v.impact, help: v.help, target: n.target.join(' '),
      why: (n.failureSummary || '').split('\\n').slice(1).join(' ').trim()})));
}"""


def draw_figures(page) -> None:
    """Every figure drawn, as a reader would see it (the figures draw as the page is read)."""
    page.evaluate(_READY_JS)


def open_everything(page) -> None:
    """What a reader can bring on screen: every section drawn, collapsed blocks opened, every figure drawn."""
    render_every_section(page)
    _reveal_hidden_content(page)
    draw_figures(page)


#: axe-core's rules whose verdict depends on the page's colours: after a change between light and dark,
#: these are the rules to run again (the page's elements, names and roles are the same in both modes).
AXE_COLOUR_RULES = ("color-contrast", "link-in-text-block")


def axe_violations(page, exclude: tuple[str, ...] = (), impacts: tuple[str, ...] = AXE_IMPACTS,
                   rules: tuple[str, ...] = ()) -> list[str]:
    """axe-core's violations of the given impacts on the page as it is now, one line per element.

    ``exclude``: CSS selectors of parts axe should not look into. ``rules``: only these of axe's rules
    (all of them when empty).
    """
    if not AXE_JS.is_file():
        raise FileNotFoundError(f"{AXE_JS} is missing: `make axe` (npm ci --prefix tests) installs it.")
    if page.evaluate("typeof axe === 'undefined'"):
        page.add_script_tag(path=str(AXE_JS))
    return [
        f"{v['impact']} {v['rule']} ({v['help']}): {v['target']}" + (f" - {v['why']}" if v["why"] else "")
        for v in page.evaluate(_AXE_RUN_JS, [list(exclude), list(rules)])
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
    ".qb-controls": "the controls of a figure (sliders, handles' fields, Play)",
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
  // a figure prints its drawing (SVG, in the state its readout prints)
  const figures = Array.from(document.querySelectorAll('.qb-explorable .qb-drawing'));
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
    "AXE_JS", "MIN_FIGURE_TEXT_PX", "PHONE", "REPO", "VIEWPORT", "Build", "LocalServer", "OfflineContext", "PageReport",
    "SliderResult", "StaticFigure", "axe_violations", "check_page", "check_search", "description_problems", "draw_figures",
    "ensure_build", "figures_on_a_phone", "header_icon_problems", "icon_problems", "in_chromium", "is_fresh", "launch_chromium",
    "open_everything", "page_url_path", "printed_page_problems", "search_from_page", "source_pages", "toc_pages",
    "visible_search_controls",
]
