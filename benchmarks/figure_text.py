"""The static figures of every page on a 390 px phone: their bytes and their smallest text.

For each page in ``_toc.yml`` that has static figures (images in code-cell outputs) it prints,
per figure, its type, its bytes, the width it is shown at on a 390 px phone and its smallest
text there in CSS px (an SVG's texts measured in the browser; a PNG's estimated, see
``tests/browser_support.py``), then the page's total. The same measurement is what
``tests/test_browser.py::test_static_figures_are_readable_on_a_phone`` asserts.

Usage::

    python3 benchmarks/figure_text.py                          # the repository's _build/html (built if stale)
    QUATBOOK_HTML=/tmp/pb/_build/html python3 benchmarks/figure_text.py
    python3 benchmarks/figure_text.py --png-text-pt 8          # what a PNG's smallest text is taken to be
    QUATBOOK_HTML=/tmp/pb-figs/_build/_page/06-slerp/html python3 benchmarks/figure_text.py --page 06-slerp
                                                               # a single-page build (jupyter-book build book/06-slerp.md)
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import browser_support  # noqa: E402
from browser_support import (  # noqa: E402
    REPO,
    LocalServer,
    OfflineContext,
    ensure_build,
    figures_on_a_phone,
    launch_chromium,
    page_url_path,
    toc_pages,
)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--book", type=Path, default=Path(os.environ.get("QUATBOOK_BOOK", REPO)))
    parser.add_argument("--png-text-pt", type=float, default=browser_support.PNG_TEXT_PT,
                        help="the size a PNG's smallest text is taken to be, in points")
    parser.add_argument("--page", action="append", help="a page's URL path without .html (default: every page of _toc.yml)")
    args = parser.parse_args(argv)
    browser_support.PNG_TEXT_PT = args.png_text_pt

    from playwright.sync_api import sync_playwright

    html = Path(ensure_build(args.book.resolve()).html)
    print(f"Built HTML: {html}; phone 390 px wide; text must be at least {browser_support.MIN_FIGURE_TEXT_PX:g} px")
    header = f"{'page':<44} {'figure':<12} {'kind':>4} {'kB':>6} {'shown px':>9} {'natural':>8} {'smallest text':>14}  text"
    print(header)
    print("-" * len(header))
    with sync_playwright() as playwright, LocalServer(html) as server:
        browser = launch_chromium(playwright)
        for page in args.page or toc_pages(args.book.resolve()):
            offline = OfflineContext(browser)
            try:
                figures = figures_on_a_phone(offline, server.url + page_url_path(page))
            finally:
                offline.close()
            for figure in figures:
                text, px = figure.smallest_text() or ("", float("nan"))
                name = figure.src.rsplit("/", 1)[-1][:8] + "…"
                flag = "   PROBLEM: " + "; ".join(p.split(": ", 1)[1][:40] for p in figure.problems()) if figure.problems() else ""
                print(f"{page:<44} {name:<12} {figure.kind:>4} {figure.bytes / 1000:>6.1f} {figure.width:>9.0f} "
                      f"{figure.natural_width:>8} {px:>11.1f} px  {text[:40]}{flag}")
            if figures:
                print(f"{page:<44} {'all':<12} {'':>4} {sum(f.bytes for f in figures) / 1000:>6.1f}")
        browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
