"""Time a drag frame of every explorable: the page's work for one pointer move of a handle.

Run:   python3 benchmarks/drag_frame_time.py            (200 frames per handle)
       python3 benchmarks/drag_frame_time.py --frames 50

Each explorable of :mod:`quatbook.explorables` runs on a page of its own in headless Chromium, as the
HTML book runs it (the widget's ``text/html``, no kernel). For each of its handles, the script sends
the pointer events of a drag (one ``pointerdown``, then ``--frames`` moves along a circle, then
``pointerup``) and times each move's work: column ``compute ms`` from just before the event is
dispatched to the end of its handlers and the layout they ask for (the figure's compiled formulas,
its readout, its drawing); column ``frame ms`` adds the frame that shows it, from the start of the
next animation frame to a task after its paint. The wait for the screen's next frame (up to 16.7 ms
at 60 Hz, whatever the work) is left out. Goal (issue 24): a drag frame in at most 16 ms, as the
median of 200.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from _machine import header  # noqa: E402
from browser_support import CHROMIUM, CHROMIUM_ARGS  # noqa: E402

import quatbook.explorables  # noqa: E402

#: Every explorable of the book; each of its handles is dragged (found on its page by their names).
EXPLORABLES = [getattr(quatbook.explorables, name) for name in quatbook.explorables.__all__]
#: Runs in the page: the names of the figure's handles (their aria-label up to its colon).
HANDLE_NAMES_JS = "() => [...document.querySelectorAll('.qb-handle')].map(h => h.getAttribute('aria-label').split(':')[0])"

#: Runs in the page: a drag of the handle, frame by frame; returns [[compute ms, frame ms], ...].
DRAG_JS = """async ([label, frames]) => {
  const handle = [...document.querySelectorAll('.qb-handle')].find(h => h.getAttribute('aria-label').startsWith(label + ':'));
  const ring = handle.querySelector('.qb-ring').getBoundingClientRect();
  const cx = ring.x + ring.width / 2, cy = ring.y + ring.height / 2;
  const event = (type, x, y) => new PointerEvent(type, {bubbles: true, clientX: x, clientY: y, pointerId: 7,
                                                        pointerType: 'mouse', isPrimary: true, buttons: 1});
  const frameStart = () => new Promise(resolve => requestAnimationFrame(resolve));
  const afterPaint = () => new Promise(resolve => setTimeout(resolve, 0));
  handle.dispatchEvent(event('pointerdown', cx, cy));
  const times = [];
  for (let n = 1; n <= frames; n++) {
    const angle = 2 * Math.PI * n / frames, x = cx + 25 * Math.sin(angle), y = cy + 25 * (1 - Math.cos(angle));
    const start = performance.now();
    handle.dispatchEvent(event('pointermove', x, y));
    document.body.getBoundingClientRect();  // the layout the move asked for
    const computed = performance.now();
    await frameStart();                 // the frame begins: style, layout and paint of the new drawing follow
    const painting = performance.now();
    await afterPaint();                 // a task after the frame: its paint is done
    times.push([computed - start, computed - start + performance.now() - painting]);
  }
  handle.dispatchEvent(event('pointerup', cx, cy));
  return times;
}"""


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=200, help="moves per handle (default 200)")
    args = parser.parse_args(argv)

    from playwright.sync_api import sync_playwright

    print(header("Drag frame time of the explorables", {"frames": f"{args.frames} per handle"}))
    print(f"\n{'figure':22} {'handle':26} {'compute ms':>11} {'frame ms':>9} {'frame p95':>9}")
    with tempfile.TemporaryDirectory() as folder, sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        worst = 0.0
        for cls in EXPLORABLES:
            page_file = Path(folder) / f"{cls.figure}.html"
            page_file.write_text(f"<!doctype html><html lang='en'><head><meta charset='utf-8'><title>{cls.__name__}</title>"
                                 f"</head><body>{cls().page_html()}</body></html>", encoding="utf-8")
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.goto(page_file.as_uri())
            page.wait_for_selector(".qb-explorable figcaption")
            for label in page.evaluate(HANDLE_NAMES_JS):
                times = page.evaluate(DRAG_JS, [label, args.frames])
                compute = statistics.median(t[0] for t in times)
                frame = statistics.median(t[1] for t in times)
                p95 = sorted(t[1] for t in times)[int(0.95 * len(times)) - 1]
                worst = max(worst, frame)
                print(f"{cls.__name__:22} {label:26} {compute:11.2f} {frame:9.2f} {p95:9.2f}")
            page.close()
        browser.close()
    print(f"\nworst median frame: {worst:.2f} ms (goal: at most 16 ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
