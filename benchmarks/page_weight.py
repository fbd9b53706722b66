"""Page weight and speed of the built HTML book, served from 127.0.0.1 with the network cut off.

For every page in ``_toc.yml`` (and the search page) it prints:

* ``html kB``    the page's HTML file;
* ``own kB``     the HTML plus what only this page loads (images, ...), i.e. everything
  apart from the shared assets under ``_static/`` and the search index;
* ``shared kB``  the shared assets that this page loads (MathJax's fonts, the theme);
* ``total kB``   everything the page loaded, own and shared: what a first visit downloads
  (files as they are on disk, uncompressed);
* ``gzip kB``    the same files gzip-compressed, about what a static host that compresses
  (GitHub Pages) sends over the network;
* ``load ms``    the browser's load event, with an empty cache;
* ``ready ms``   interactive: maths typeset, fonts loaded and every figure drawn;
* ``sliders``    the figures' sliders found / moved and seen to change their figure;
* ``ext``        requests that tried to leave the machine (all blocked).

and then the size of the whole ``_build/html``. Goals: ``own kB`` under 1.5 MB for every
chapter, ``total kB`` at most 3 MB and ``ready ms`` under 2000 ms for every page.

With ``--lighthouse`` it then runs Lighthouse (mobile preset, the default) on each page and
prints its four scores, 0-100: performance, accessibility, best practices and SEO (with
``--runs N``, the median of N runs and their range). Lighthouse
is not part of the test suite; install it first with ``npm ci --prefix benchmarks``
(``make lighthouse`` does both).

Usage::

    python3 benchmarks/page_weight.py                     # the repository's _build/html (built if stale)
    QUATBOOK_HTML=/tmp/build-html/_build/html python3 benchmarks/page_weight.py --runs 3
    python3 benchmarks/page_weight.py --check             # exit 1 if a goal is missed
    python3 benchmarks/page_weight.py --lighthouse --pages book/intro book/05-rotations
    python3 benchmarks/page_weight.py --lighthouse --runs 3    # median Lighthouse scores of 3 runs
"""

from __future__ import annotations

import argparse
import functools
import gzip
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from browser_support import (  # noqa: E402
    CHROMIUM,
    REPO,
    LocalServer,
    OfflineContext,
    check_page,
    check_search,
    ensure_build,
    launch_chromium,
    page_url_path,
    toc_pages,
)

OWN_LIMIT_BYTES = 1.5e6
TOTAL_LIMIT_BYTES = 3e6
READY_LIMIT_MS = 2000.0
LIGHTHOUSE = REPO / "benchmarks" / "node_modules" / ".bin" / "lighthouse"
LIGHTHOUSE_CATEGORIES = ("performance", "accessibility", "best-practices", "seo")


def is_shared(path: str) -> bool:
    """Assets every page may share (and the browser caches once): _static/ and the search index."""
    return path.startswith("/_static/") or path == "/searchindex.js"


def folder_size(folder: Path) -> int:
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())


def local_file(html: Path, url_path: str) -> Path:
    """The file of the built book that a URL path of the local server serves."""
    path = html / url_path.lstrip("/")
    return path / "index.html" if path.is_dir() else path


def file_size(html: Path, url_path: str) -> int:
    path = local_file(html, url_path)
    return path.stat().st_size if path.is_file() else 0


@functools.lru_cache(maxsize=None)
def gzip_size(path: Path) -> int:
    """The file's size gzip-compressed (level 6, what web servers commonly use)."""
    return len(gzip.compress(path.read_bytes(), compresslevel=6)) if path.is_file() else 0


def lighthouse_scores(url: str) -> dict[str, float]:
    """Lighthouse's category scores (0-100) for one page, mobile preset, in Debian's Chromium."""
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "report.json"
        # The same Chromium as the tests, and like them with no address but 127.0.0.1.
        flags = "--headless --no-sandbox --host-resolver-rules='MAP * ~NOTFOUND , EXCLUDE 127.0.0.1'"
        subprocess.run(
            [str(LIGHTHOUSE), url, "--quiet", "--output=json", f"--output-path={report}",
             f"--only-categories={','.join(LIGHTHOUSE_CATEGORIES)}", f"--chrome-flags={flags}"],
            env=dict(os.environ, CHROME_PATH=CHROMIUM), check=True, timeout=300,
        )
        categories = json.loads(report.read_text(encoding="utf-8"))["categories"]
    return {name: (categories[name]["score"] or 0) * 100 for name in LIGHTHOUSE_CATEGORIES}


def measure(html: Path, book: Path, pages: list[str], runs: int) -> tuple[list[dict], int, list[str], int]:
    from playwright.sync_api import sync_playwright

    rows = []
    with sync_playwright() as playwright, LocalServer(html) as server:
        browser = launch_chromium(playwright)
        for page in pages:
            reports = []
            for run in range(runs):
                offline = OfflineContext(browser)  # a fresh context: an empty cache every time
                try:
                    reports.append(check_page(offline, server.url + page_url_path(page), move_sliders=(run == 0)))
                finally:
                    offline.close()
            first = reports[0]
            own = sum(file_size(html, p) for p in first.local_paths if not is_shared(p))
            shared = sum(file_size(html, p) for p in first.local_paths if is_shared(p))
            compressed = sum(gzip_size(local_file(html, p)) for p in first.local_paths)
            rows.append(
                {
                    "page": page,
                    "html": file_size(html, "/" + page_url_path(page)),
                    "own": own,
                    "shared": shared,
                    "total": own + shared,
                    "gzip": compressed,
                    "load": statistics.median(r.load_ms for r in reports),
                    "ready": statistics.median(r.interactive_ms for r in reports),
                    "sliders": len(first.sliders),
                    "moved": first.sliders_moved,
                    "external": len(set().union(*(r.external for r in reports))),
                    "problems": first.problems(),
                }
            )
        offline = OfflineContext(browser)
        try:
            results, errors = check_search(offline, server.url, "quaternion")
            search_external = len(offline.external())
        finally:
            offline.close()
        browser.close()
    return rows, results, errors, search_external


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--book", type=Path, default=Path(os.environ.get("QUATBOOK_BOOK", REPO)), help="book root (its _toc.yml lists the pages)")
    parser.add_argument("--runs", type=int, default=1, help="page loads (and Lighthouse runs) per page; the median is shown")
    parser.add_argument("--check", action="store_true", help="exit 1 if a page misses a goal or has a problem")
    parser.add_argument("--pages", nargs="+", metavar="PAGE", help="only these pages of _toc.yml (e.g. book/intro)")
    parser.add_argument("--lighthouse", action="store_true", help="also print Lighthouse's scores for each page")
    args = parser.parse_args(argv)
    if args.lighthouse and not LIGHTHOUSE.is_file():
        parser.error(f"{LIGHTHOUSE} is missing: `npm ci --prefix benchmarks` (or `make lighthouse`) installs it")

    build = ensure_build(args.book.resolve())
    html = Path(build.html)
    pages = toc_pages(args.book.resolve())
    if args.pages:
        unknown = sorted(set(args.pages) - set(pages))
        if unknown:
            parser.error(f"not in _toc.yml: {', '.join(unknown)}")
        pages = [p for p in pages if p in args.pages]
    rows, results, search_errors, search_external = measure(html, args.book.resolve(), pages, max(1, args.runs))

    kb = lambda n: f"{n / 1000:,.0f}"  # noqa: E731
    header = (f"{'page':<44} {'html kB':>8} {'own kB':>8} {'shared kB':>10} {'total kB':>9} {'gzip kB':>8} "
              f"{'load ms':>8} {'ready ms':>9} {'sliders':>8} {'ext':>4}")
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    print(f"Built HTML: {html}   (runs per page: {args.runs}, empty cache, served from 127.0.0.1; "
          f"load average {load} on {os.cpu_count()} cores)")
    print(f"total kB: everything a first visit to the page loads (own + shared), uncompressed; goal at most "
          f"{TOTAL_LIMIT_BYTES / 1e6:.0f} MB. gzip kB: the same files gzip-compressed, about what GitHub Pages sends.")
    print(header)
    print("-" * len(header))
    missed = []
    for r in rows:
        flags = []
        if r["own"] > OWN_LIMIT_BYTES:
            flags.append("OVER 1.5 MB")
        if r["total"] > TOTAL_LIMIT_BYTES:
            flags.append(f"TOTAL OVER {TOTAL_LIMIT_BYTES / 1e6:.0f} MB")
        if r["ready"] > READY_LIMIT_MS:
            flags.append("SLOW")
        if r["moved"] < r["sliders"] or r["external"] or r["problems"]:
            flags.append("PROBLEM")
        if flags:
            missed.append((r["page"], flags, r["problems"]))
        print(
            f"{r['page']:<44} {kb(r['html']):>8} {kb(r['own']):>8} {kb(r['shared']):>10} {kb(r['total']):>9} {kb(r['gzip']):>8} "
            f"{r['load']:>8.0f} {r['ready']:>9.0f} {str(r['moved']) + '/' + str(r['sliders']):>8} {r['external']:>4}"
            + ("   " + ", ".join(flags) if flags else "")
        )
    print("-" * len(header))
    print(f"search.html?q=quaternion: {results} results, {len(search_errors)} page errors, {search_external} external requests")

    total = folder_size(html)
    parts = {name: folder_size(html / name) for name in ("_static", "_images", "_sources", "_downloads") if (html / name).is_dir()}
    page_bytes = sum(p.stat().st_size for p in html.rglob("*.html"))
    print(
        f"whole {html}: {total / 1e6:.2f} MB  ("
        + ", ".join(f"{name} {size / 1e6:.2f} MB" for name, size in parts.items())
        + f", HTML pages {page_bytes / 1e6:.2f} MB)"
    )
    mathjax = html / "_static" / "mathjax"
    if mathjax.is_dir():
        print(f"shared MathJax's fonts {folder_size(mathjax) / 1e6:.2f} MB (a page loads those it uses; cached)")
    if missed:
        print("\nGoals missed:")
        for page, flags, problems in missed:
            print(f"  {page}: {', '.join(flags)}")
            for p in problems:
                print(f"      {p}")
    else:
        print(f"\nAll goals met: every page under {OWN_LIMIT_BYTES / 1e6} MB of its own, {TOTAL_LIMIT_BYTES / 1e6:.0f} MB "
              f"in all, and ready in under {READY_LIMIT_MS:.0f} ms.")
    if args.lighthouse:
        print_lighthouse(html, pages, max(1, args.runs))
    return 1 if (args.check and (missed or search_errors or not results)) else 0


def print_lighthouse(html: Path, pages: list[str], runs: int) -> None:
    """Lighthouse's scores per page (mobile preset: a mid-range phone on a slow 4G line, simulated):
    the median of ``runs`` runs, with the lowest and highest after it when they differ.

    The pages are served gzip-compressed, as a static host (GitHub Pages) serves them: Lighthouse
    simulates the line from the bytes that actually arrive. Its performance score moves by several
    points from run to run on a busy machine, hence the runs.
    """
    header = f"{'Lighthouse, mobile (median, lowest-highest)':<44}" + "".join(f"{name:>16}" for name in LIGHTHOUSE_CATEGORIES)
    print(f"\n{header}\n{'-' * len(header)}")
    with LocalServer(html, compress=True) as server:
        for page in pages:
            runs_scores = [lighthouse_scores(server.url + page_url_path(page)) for _ in range(runs)]
            cells = []
            for name in LIGHTHOUSE_CATEGORIES:
                scores = sorted(s[name] for s in runs_scores)
                spread = f" ({scores[0]:.0f}-{scores[-1]:.0f})" if scores[0] != scores[-1] else ""
                cells.append(f"{statistics.median(scores):.0f}{spread}")
            print(f"{page:<44}" + "".join(f"{cell:>16}" for cell in cells))


if __name__ == "__main__":
    sys.exit(main())
