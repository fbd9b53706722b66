"""The README's way to open a chapter in class: ``make lab``, then right-click a chapter →
Open With → Jupytext Notebook, then run it.

This starts JupyterLab 4 (as ``make lab`` does, on a copy of ``book/``, with a token) and drives it in
headless Chromium, as a teacher would: open chapter 5 from the file browser's context menu, run
all cells, and look at the page. It checks that the chapter opened as a notebook, that no cell
showed an error, and that its explorables drew (anywidget's JupyterLab extension is there) and
redraw when a slider is moved from the keyboard. An explorable also runs in a notebook of its own,
in JupyterLab and in Notebook 7, synced with the kernel both ways.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import nbformat
import pytest

from browser_support import in_chromium

REPO = Path(__file__).resolve().parents[1]

#: Every test here runs JupyterLab and a kernel, and drives them in Chromium.
#: Under pytest-xdist the module's tests run in one worker: one JupyterLab server.
pytestmark = [pytest.mark.book, pytest.mark.xdist_group("jupyterlab")]

playwright_api = pytest.importorskip("playwright.sync_api")
CHAPTER = "05-rotations.md"
EXPLORABLE = "explorable.ipynb"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def jupyterlab(tmp_path_factory):
    """A JupyterLab server on book/, like ``make lab``; yields its address with the token."""
    port, token = _free_port(), secrets.token_hex(16)
    home = tmp_path_factory.mktemp("lab-home")  # no settings or workspace from an earlier session
    # A copy of the book: JupyterLab saves an open notebook, and jupytext would write it into the chapter.
    shutil.copytree(REPO / "book", home / "book", ignore=shutil.ignore_patterns("_static", "_templates", "_build"))
    for name in ("_toc.yml", "_config.yml"):
        shutil.copy2(REPO / name, home / name)
    _write_an_explorable_notebook(home / "book" / EXPLORABLE)
    env = {**os.environ, "JUPYTER_CONFIG_DIR": str(home / "config"), "JUPYTERLAB_WORKSPACES_DIR": str(home / "ws")}
    settings = home / "config" / "lab" / "user-settings" / "@jupyterlab"
    for extension, name, values in [
        ("notebook-extension", "tracker", {"windowingMode": "none"}),  # every cell in the page, to be read
        ("apputils-extension", "notification", {"fetchNews": "false"}),  # no news pop-up over the notebook
        ("docmanager-extension", "plugin", {"autosave": False}),
    ]:
        (settings / extension).mkdir(parents=True, exist_ok=True)
        (settings / extension / f"{name}.jupyterlab-settings").write_text(json.dumps(values))
    command = [sys.executable, "-m", "jupyterlab", "--no-browser", f"--port={port}", "--ip=127.0.0.1",
               f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={home / 'book'}", "--allow-root"]
    log = open(REPO / "_build" / "jupyterlab-server.log", "w")  # what the server said, for a failure's diagnosis
    server = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT, text=True)
    url = f"http://127.0.0.1:{port}/"
    try:
        for _ in range(120):
            try:
                urllib.request.urlopen(f"{url}api/status?token={token}", timeout=1)
                break
            except OSError:
                if server.poll() is not None:
                    pytest.fail(f"JupyterLab did not start:\n{(REPO / '_build' / 'jupyterlab-server.log').read_text()[-3000:]}")
                time.sleep(0.5)
        else:
            pytest.fail("JupyterLab did not answer within a minute")
        yield f"{url}lab?token={token}"
    finally:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
        log.close()


def _write_an_explorable_notebook(path: Path) -> None:
    """A notebook that shows an explorable, reads its state back in the kernel and sets it; then shows every one."""
    cells = [nbformat.v4.new_code_cell("from quatbook.explorables import RotorExplorable\nw = RotorExplorable()\nw"),
             nbformat.v4.new_code_cell('print(f"theta from the page: {w.theta}")'),
             nbformat.v4.new_code_cell("w.theta = 90.0"),
             nbformat.v4.new_code_cell("import quatbook.explorables as ex\nfrom IPython.display import display\n"
                                       "for name in ex.__all__:\n    display(getattr(ex, name)())")]
    notebook = nbformat.v4.new_notebook(cells=cells)
    notebook.metadata["kernelspec"] = {"display_name": "Python 3", "language": "python", "name": "python3"}
    nbformat.write(notebook, path)


def _run_the_explorable_in(page, output) -> None:
    """Run the explorable's cell, turn the rotor with the keyboard, and read θ back in the kernel; then
    set θ from the kernel and see the page follow."""
    shown = ".jp-NotebookPanel:not(.lm-mod-hidden)"  # JupyterLab may have other notebooks open, hidden
    page.wait_for_function(
        f"() => document.querySelector('{shown} .jp-Notebook-ExecutionIndicator')?.getAttribute('data-status') === 'idle'",
        timeout=60_000)
    # the explorable's notebook, once its tab is the one shown
    page.locator(".jp-CodeCell:visible", has_text="w = RotorExplorable()").first.wait_for(timeout=60_000)
    panel = page.locator(shown, has_text="w = RotorExplorable()")
    dialog = page.locator(".jp-Dialog")  # JupyterLab may ask which kernel: the one it offers
    try:
        dialog.wait_for(timeout=3000)
        dialog.locator(".jp-Dialog-button.jp-mod-accept").first.click()
    except playwright_api.TimeoutError:
        pass
    cells = panel.locator(".jp-CodeCell")
    cells.nth(0).click()
    page.keyboard.press("Shift+Enter")  # run it; the focus moves to the next cell
    rotor = panel.locator('.qb-handle[aria-label^="the rotor q:"]')
    rotor.wait_for(timeout=60_000)
    assert "q = cos θ + i sin θ = 0.866 + 0.500i" in panel.locator(".qb-state").inner_text()
    rotor.focus()
    page.keyboard.press("ArrowRight")
    page.keyboard.press("ArrowRight")
    assert "θ = 32.0°" in panel.locator(".qb-state").inner_text()
    slider = panel.locator('.qb-explorable input[type="range"]')
    slider.focus()
    page.keyboard.press("ArrowLeft")  # a slider's own keys work too, in the notebook's page
    assert "θ = 31.0°" in panel.locator(".qb-state").inner_text()
    cells.nth(1).click()
    page.keyboard.press("Shift+Enter")
    printed = output(cells.nth(1))
    printed.wait_for(timeout=60_000)
    assert "theta from the page: 31.0" in printed.inner_text(), printed.inner_text()
    page.keyboard.press("Shift+Enter")  # the third cell: w.theta = 90 in the kernel
    page.wait_for_function(f"() => document.querySelector('{shown} .qb-state')?.textContent.includes('θ = 90.0°')",
                           timeout=30_000)
    assert "p q = −1.000 + 2.000i" in panel.locator(".qb-state").inner_text()
    page.keyboard.press("Shift+Enter")  # the fourth cell: every explorable of the book, as widgets
    from quatbook.explorables import __all__ as every
    page.wait_for_function(f"() => document.querySelectorAll('{shown} .qb-explorable .qb-state .qb-line').length > 0 && "
                           f"document.querySelectorAll('{shown} figure.qb-explorable').length === {1 + len(every)}", timeout=60_000)
    drawn = panel.locator("figure.qb-explorable").evaluate_all(
        "figures => figures.filter(f => f.querySelector('.qb-state .qb-line') && f.querySelector('.qb-drawing svg')).length")
    assert drawn == 1 + len(every) and "Error displaying widget" not in panel.inner_text()


def test_a_chapter_opens_as_a_notebook_runs_and_draws_its_explorables(jupyterlab):
    _in_lab(jupyterlab, _open_run_and_move_a_slider, "jupyterlab-failure.png")


def _in_lab(jupyterlab: str, work, failure_picture: str) -> None:
    """``work(page)`` on JupyterLab in Chromium (a fresh thread: browser_support.in_chromium); on a
    failure, a screenshot into _build, the notebook's first cells and the server's log."""
    def browse(browser):
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        try:
            page.goto(jupyterlab)
            work(page)
        except Exception:
            page.screenshot(path=str(REPO / "_build" / failure_picture))
            cells = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-CodeCell")
            print("first cells:", [cells.nth(i).inner_text()[:300] for i in range(min(cells.count(), 3))])
            print("server log:", (REPO / "_build" / "jupyterlab-server.log").read_text()[-4000:])
            raise

    in_chromium(browse)


def _open_run_and_move_a_slider(page) -> None:
    chapter = page.locator(".jp-DirListing-item", has_text=CHAPTER).first
    chapter.wait_for(timeout=60_000)
    chapter.click(button="right")
    page.locator(".lm-Menu-item", has_text="Open With").first.hover()
    page.locator(".lm-Menu-item", has_text="Jupytext Notebook").first.click()
    notebook = page.locator(".jp-NotebookPanel:visible")
    page.wait_for_function(  # the chapter's text, as notebook cells
        "() => document.querySelectorAll('.jp-NotebookPanel:not(.lm-mod-hidden) .jp-MarkdownCell').length > 10",
        timeout=60_000)
    page.wait_for_function(
        "() => document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook-ExecutionIndicator')"
        "?.getAttribute('data-status') === 'idle'", timeout=60_000)
    errors = notebook.locator('.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"], .jp-RenderedText[data-mime-type="application/vnd.jupyter.error"]')

    def tracebacks():
        return [t[:300] for t in errors.all_inner_texts() if "Traceback" in t or "Error" in t]

    for attempt in (1, 2):
        page.locator(".lm-MenuBar-itemLabel", has_text="Run").click()
        page.locator(".lm-Menu-item", has_text="Run All Cells").first.click()
        try:
            page.wait_for_function(
                "() => { const prompts = [...document.querySelectorAll('.jp-NotebookPanel:not(.lm-mod-hidden) .jp-CodeCell .jp-InputPrompt')];"
                " return prompts.length && prompts.every(p => /\\[\\d+\\]/.test(p.textContent)); }", timeout=180_000)
            break
        except playwright_api.TimeoutError:
            print("prompts not yet numbered:", page.evaluate(
                "() => [...document.querySelectorAll('.jp-NotebookPanel:not(.lm-mod-hidden) .jp-CodeCell')]"
                ".filter(c => !/\\[\\d+\\]/.test(c.querySelector('.jp-InputPrompt').textContent))"
                ".map(c => c.querySelector('.jp-InputPrompt').textContent + ' ' + c.innerText.slice(0, 80))"))
            assert tracebacks() == [], tracebacks()
            # Now and then (in CI, and locally while other kernels ran) Run All stops after the first
            # cell with no error: once, a dialog (text not captured) covered the page. Close any dialog and run
            # all again, once; a second stop is a failure.
            if attempt == 2:
                raise
            dialog = page.locator(".jp-Dialog")  # seen once in CI, over the page
            if dialog.count():
                print("JupyterLab said:", dialog.first.inner_text()[:300])
                dialog.first.locator(".jp-Dialog-button.jp-mod-accept").first.click()
            page.wait_for_function(
                "() => document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook-ExecutionIndicator')"
                "?.getAttribute('data-status') === 'idle'", timeout=60_000)
    assert tracebacks() == [], tracebacks()
    figures = notebook.locator(".qb-explorable")
    assert figures.count() == 2, "the chapter's two explorables did not draw (anywidget's JupyterLab extension?)"
    assert "Error displaying widget" not in notebook.inner_text()
    figure = figures.first
    figure.scroll_into_view_if_needed()
    before, readout = figure.screenshot(), figure.locator(".qb-state").inner_text()
    slider = figure.locator("input[type=range]")  # the keyboard moves its angle, as in the book
    slider.focus()
    page.keyboard.press("PageUp")
    page.wait_for_timeout(500)
    assert figure.locator(".qb-state").inner_text() != readout, "the slider's keys did not change the readout"
    assert figure.screenshot() != before, "moving the slider did not change its figure"


# After the chapter's tests: JupyterLab reopens the tabs of the tests before it, and Run All in a
# chapter beside a second notebook's kernel was slower than the chapter's test allows.
def test_an_explorable_runs_in_jupyterlab_and_syncs_with_the_kernel(jupyterlab):
    def work(page):
        item = page.locator(".jp-DirListing-item", has_text=EXPLORABLE).first
        item.wait_for(timeout=60_000)
        item.dblclick()
        _run_the_explorable_in(page, lambda cell: cell.locator(".jp-OutputArea-output").first)
    _in_lab(jupyterlab, work, "jupyterlab-explorable-failure.png")


def test_an_explorable_runs_in_notebook_7_and_syncs_with_the_kernel(jupyterlab):
    notebook_7 = jupyterlab.replace("/lab?", f"/notebooks/{EXPLORABLE}?")
    def work(page):
        page.goto(notebook_7)
        _run_the_explorable_in(page, lambda cell: cell.locator(".jp-OutputArea-output").first)
    _in_lab(jupyterlab, work, "notebook7-explorable-failure.png")
