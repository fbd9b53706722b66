"""Time the book's build: cold, warm, and after editing one chapter; and find the slow cells.

Run:   python3 benchmarks/build_time.py                  (about 5 minutes on 2 cores)
       python3 benchmarks/build_time.py --chapter book/06-slerp.md --no-profile

It never touches the repository's own ``_build`` or its chapters. It copies the
book's sources (the working tree without ``_build``, ``.git`` and caches) to a
temporary folder and builds that copy with the project's command,
``jupyter-book build <copy> --path-output <tmp> -W -n --keep-going``, with the
execution cache of ``_config.yml`` on:

1. **cold**: a fresh output folder, so the cache is empty and every notebook executes;
2. **warm**: the same command again, nothing changed;
3. **prose edit**: a comment appended to the text of one chapter (no code changed,
   so the cache still matches and nothing executes);
4. **code edit**: a comment line appended to the last code cell of that chapter,
   which changes the notebook's code, so that one chapter executes again.

Then it reads jupyter-cache's record of how long each notebook took to execute,
and executes the slowest chapter once more with per-cell timing (nbclient's
records) and cProfile, to show which cells are slow and how much of that is sympy.
Goals on the 2-core machine: cold < 90 s, warm < 10 s, one chapter edited < 25 s.
"""

from __future__ import annotations

import argparse
import datetime
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _machine import header  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
GOALS = {"cold": 90.0, "warm": 10.0, "prose edit": 25.0, "code edit": 25.0}
SKIP = shutil.ignore_patterns(
    "_build", ".git", ".jupyter_cache", "__pycache__", ".pytest_cache", ".hypothesis", "*.egg-info",
    ".ipynb_checkpoints", "node_modules",
)


def copy_sources(destination: Path) -> Path:
    """The book's working tree, copied without builds, caches and git."""
    source = destination / "book-source"
    shutil.copytree(ROOT, source, ignore=SKIP, symlinks=True)
    return source


def build(source: Path, output: Path, log: Path) -> tuple[float, int]:
    """Run the project's build command; return (seconds, exit code). The full log goes to ``log``."""
    command = ["jupyter-book", "build", str(source), "--path-output", str(output), "-W", "-n", "--keep-going"]
    start = time.perf_counter()
    with open(log, "w") as out:
        code = subprocess.run(command, stdout=out, stderr=subprocess.STDOUT, cwd=source).returncode
    return time.perf_counter() - start, code


def execution_times(output: Path) -> dict[str, float]:
    """{notebook: seconds} as recorded by jupyter-cache in the build's cache."""
    from jupyter_cache import get_cache

    cache_dir = output / "_build" / ".jupyter_cache"
    if not cache_dir.exists():
        return {}
    times = {}
    for record in get_cache(str(cache_dir)).list_cache_records():
        seconds = (record.data or {}).get("execution_seconds")
        if seconds is not None:
            times[Path(record.uri).name] = float(seconds)
    return times


def edit_prose(chapter: Path) -> None:
    with open(chapter, "a", encoding="utf-8") as f:
        f.write("\n<!-- a prose edit by benchmarks/build_time.py -->\n")


def edit_code(chapter: Path) -> None:
    """Append a comment line to the last ``{code-cell}`` of a MyST notebook."""
    text = chapter.read_text(encoding="utf-8")
    cells = list(re.finditer(r"^```\{code-cell\}[^\n]*\n(.*?)^```[ \t]*$", text, flags=re.M | re.S))
    if not cells:
        raise SystemExit(f"{chapter} has no code cell to edit.")
    end = cells[-1].end(1)
    chapter.write_text(text[:end] + "# a code edit by benchmarks/build_time.py\n" + text[end:], encoding="utf-8")


def warnings_in(log: Path, limit: int = 6) -> list[str]:
    lines = log.read_text(encoding="utf-8", errors="replace").splitlines()
    return [line for line in lines if "WARNING" in line or "ERROR" in line][:limit]


# ------------------------------------------------------------ slow cells, sympy
# Run first in the profiled kernel: time every quatbook.symbolic.verify call (with its label),
# then start cProfile. Chapters import verify after this cell, so they get the timed one.
PROFILE_START = """
import time as _bt_time, quatbook.symbolic as _bt_symbolic
_bt_verify_times, _bt_verify = [], _bt_symbolic.verify
def _bt_timed_verify(lhs, rhs, label="identity"):
    start = _bt_time.perf_counter()
    try:
        return _bt_verify(lhs, rhs, label)
    finally:
        _bt_verify_times.append((_bt_time.perf_counter() - start, label))
_bt_symbolic.verify = _bt_timed_verify
import cProfile as _bt_cprofile
_bt_profile = _bt_cprofile.Profile()
_bt_profile.enable()
"""
PROFILE_END = """
_bt_profile.disable()
_bt_profile.dump_stats(__STATS__)
import json as _bt_json
with open(__VERIFY__, "w") as _bt_file:
    _bt_json.dump(_bt_verify_times, _bt_file)
"""


def profile_chapter(chapter: Path, workdir: Path, top: int = 8):
    """Execute one chapter with per-cell timing and cProfile.

    Returns (cell rows, verify rows, profile text, total seconds).
    """
    import io
    import json
    import pstats

    import jupytext
    import nbformat
    from nbclient import NotebookClient

    notebook = jupytext.read(chapter)
    stats_file, verify_file = workdir / "chapter.prof", workdir / "verify.json"
    notebook.cells.insert(0, nbformat.v4.new_code_cell(PROFILE_START))
    end = PROFILE_END.replace("__STATS__", repr(str(stats_file))).replace("__VERIFY__", repr(str(verify_file)))
    notebook.cells.append(nbformat.v4.new_code_cell(end))
    client = NotebookClient(notebook, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(chapter.parent)}})
    start = time.perf_counter()
    client.execute(stderr=subprocess.DEVNULL)  # (the kernel's start-up chatter)
    total = time.perf_counter() - start
    verify_rows = sorted((tuple(row) for row in json.loads(verify_file.read_text())), reverse=True)

    rows = []
    for index, cell in enumerate(notebook.cells[1:-1], start=1):
        if cell.cell_type != "code":
            continue
        stamps = cell.metadata.get("execution", {})
        begin, end = stamps.get("iopub.execute_input"), stamps.get("shell.execute_reply")
        if not (begin and end):
            continue
        seconds = (_stamp(end) - _stamp(begin)).total_seconds()
        first_line = next((line for line in cell.source.splitlines() if line.strip() and not line.startswith("#")), "")
        rows.append((seconds, index, first_line[:90]))
    rows.sort(reverse=True)

    out = io.StringIO()
    stats = pstats.Stats(str(stats_file), stream=out)
    stats.sort_stats("cumulative")
    # The hot spots that matter to a chapter author: sympy's simplification family and quatbook's verify.
    stats.print_stats(r"sympy/simplify|sympy/core/(expr|basic)\.py.*(expand|simplify|equals)|quatbook/symbolic", top)
    stats.sort_stats("tottime").print_stats(top)
    return rows, verify_rows, _trim(out.getvalue()), total


def _stamp(text: str) -> datetime.datetime:
    return datetime.datetime.fromisoformat(text.replace("Z", "+00:00"))


def _trim(report: str) -> str:
    keep, blank = [], False
    for line in report.splitlines():
        if not line.strip():
            if blank:
                continue
            blank = True
        else:
            blank = False
        keep.append(line.replace(str(Path(sys.prefix)), "…"))
    return "\n".join(keep)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--chapter", help="chapter to edit, e.g. book/06-slerp.md (default: the slowest to execute)")
    parser.add_argument("--no-profile", action="store_true", help="skip the per-cell timing and profile")
    parser.add_argument("--keep", action="store_true", help="keep the temporary folder (its path is printed)")
    args = parser.parse_args(argv)

    import jupyter_book
    import sympy

    print(header("Book build time", {"jupyter-book": jupyter_book.__version__, "sympy": sympy.__version__}))
    workdir = Path(tempfile.mkdtemp(prefix="quatbook-build-time-"))
    try:
        source = copy_sources(workdir)
        output = workdir / "out"
        print(f"sources copied to {source}; building into {output}\n")
        results = {}

        results["cold"] = build(source, output, workdir / "cold.log")
        times = execution_times(output)
        results["warm"] = build(source, output, workdir / "warm.log")

        if args.chapter:
            chapter = source / args.chapter
        else:
            slowest = max(times, key=times.get) if times else "01-complex-numbers.ipynb"
            chapter = source / "book" / (Path(slowest).stem + ".md")
        original = chapter.read_bytes()
        edit_prose(chapter)
        results["prose edit"] = build(source, output, workdir / "prose.log")
        chapter.write_bytes(original)
        edit_code(chapter)
        results["code edit"] = build(source, output, workdir / "code.log")
        chapter.write_bytes(original)

        print(f"## Builds (edited chapter: {chapter.relative_to(source)})")
        for name, (seconds, code) in results.items():
            status = "ok" if code == 0 else f"exit {code}"
            verdict = "met" if seconds < GOALS[name] else "MISS"
            print(f"{name:<11} {seconds:7.1f} s   goal < {GOALS[name]:>4g} s: {verdict:<4}  build {status}")
        if results["cold"][1] != 0:
            print("\nThe cold build reported problems (first lines):")
            for line in warnings_in(workdir / "cold.log"):
                print("   ", line[:200])

        print("\n## Notebook execution times (jupyter-cache, cold build)")
        total = sum(times.values())
        for name, seconds in sorted(times.items(), key=lambda kv: -kv[1]):
            print(f"{seconds:7.1f} s  {name}")
        print(f"{total:7.1f} s  in all ({len(times)} notebooks); the rest of the cold build "
              f"({results['cold'][0] - total:.1f} s) is Sphinx reading, writing HTML and extensions.")

        if not args.no_profile:
            print(f"\n## Slowest cells of {chapter.relative_to(source)} (executed once more, nbclient timing)")
            rows, verify_rows, report, seconds = profile_chapter(chapter, workdir)
            print(f"(whole notebook with kernel start, under cProfile: {seconds:.1f} s)")
            for cell_seconds, index, first_line in rows[:8]:
                print(f"{cell_seconds:7.2f} s  cell {index:>3}: {first_line}")
            print(f"\n## The slowest sympy proofs: verify() calls of that chapter ({len(verify_rows)} in all, "
                  f"{sum(r[0] for r in verify_rows):.1f} s)")
            for verify_seconds, label in verify_rows[:8]:
                print(f"{verify_seconds:7.2f} s  {label}")
            print("\n## Where that time goes: sympy and quatbook.symbolic (cProfile, cumulative), then by own time")
            print(report)
    finally:
        if args.keep:
            print(f"\nkept {workdir}")
        else:
            shutil.rmtree(workdir, ignore_errors=True)


if __name__ == "__main__":
    main()
