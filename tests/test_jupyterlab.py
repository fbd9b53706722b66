"""The README's way to open a chapter in class: ``make lab``, then right-click a chapter →
Open With → Jupytext Notebook, then run it.

This starts JupyterLab 4 (as ``make lab`` does, on a copy of ``book/``, with a token) and drives it in
headless Chromium, as a teacher would: open chapter 5 from the file browser's context menu, run
all cells, and look at the page. It checks that the chapter opened as a notebook, that no cell
showed an error, and that the live sliders drew as sliders (ipywidgets' JupyterLab extension is
there) and redraw the figure when a value is typed into one.
"""

from __future__ import annotations

import json
import os
import re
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
SAVED = "saved-sliders.ipynb"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _save_a_run_notebook(path: Path) -> None:
    """A notebook with a live slider as JupyterLab saves it after a run: its outputs, no widget state.

    The outputs are the ones the cell displays in a kernel: :class:`RerunNote`, then the sliders'
    box (a reference to a widget model, which is gone once the kernel stops). Running a kernel
    here, just before JupyterLab starts, would leave JupyterLab's own kernel unable to run cells.
    """
    from quatbook.plots.interactive import RerunNote, live_widget
    from quatbook.plots.rotation import SLIDERS

    box = live_widget(SLIDERS["axis-angle"], figsize=(6, 5))
    note = RerunNote(re.search(r"\.(quatbook-rerun-\w+)", box.children[-1].value)[1])
    cell = nbformat.v4.new_code_cell('live_widget(SLIDERS["axis-angle"], figsize=(6, 5))', execution_count=2, outputs=[
        nbformat.v4.new_output("display_data", data={"text/html": note._repr_html_(), "text/plain": repr(note)}),
        nbformat.v4.new_output("execute_result", data=box._repr_mimebundle_(), execution_count=2),
    ])
    notebook = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_code_cell("from quatbook.plots.interactive import live_widget\nfrom quatbook.plots.rotation import SLIDERS",
                                  execution_count=1),
        cell,
    ])
    notebook.metadata["kernelspec"] = {"display_name": "Python 3", "language": "python", "name": "python3"}
    nbformat.write(notebook, path)


@pytest.fixture(scope="module")
def jupyterlab(tmp_path_factory):
    """A JupyterLab server on book/, like ``make lab``; yields its address with the token."""
    port, token = _free_port(), secrets.token_hex(16)
    home = tmp_path_factory.mktemp("lab-home")  # no settings or workspace from an earlier session
    # A copy of the book: JupyterLab saves an open notebook, and jupytext would write it into the chapter.
    shutil.copytree(REPO / "book", home / "book", ignore=shutil.ignore_patterns("_static", "_templates", "_build"))
    for name in ("_toc.yml", "_config.yml"):
        shutil.copy2(REPO / name, home / name)
    _save_a_run_notebook(home / "book" / SAVED)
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


def test_a_chapter_opens_as_a_notebook_runs_and_draws_its_sliders(jupyterlab):
    _in_lab(jupyterlab, _open_run_and_move_a_slider, "jupyterlab-failure.png")


def test_a_saved_notebook_opened_again_says_how_to_bring_its_sliders_back(jupyterlab):
    _in_lab(jupyterlab, _open_saved_notebook, "jupyterlab-saved-failure.png")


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


def _open_saved_notebook(page) -> None:
    from quatbook.plots.interactive import RERUN_NOTE

    saved = page.locator(".jp-DirListing-item", has_text=SAVED).first
    saved.wait_for(timeout=60_000)
    saved.dblclick()
    note = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .quatbook-rerun-note")
    note.wait_for(state="visible", timeout=60_000)
    assert note.inner_text().strip() == RERUN_NOTE
    assert page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .widget-slider").count() == 0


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
    sliders = notebook.locator(".widget-slider")
    assert sliders.count() >= 2, "the live sliders did not draw (ipywidgets' JupyterLab extension?)"
    assert "Error displaying widget" not in notebook.inner_text()
    notes = notebook.locator(".quatbook-rerun-note")
    assert notes.count() >= 2 and not any(n.is_visible() for n in notes.all()), \
        "the live sliders did not hide the note for a reopened notebook"
    box = sliders.first.locator("xpath=ancestor::div[contains(@class,'jp-OutputArea-output')][1]")
    before = box.screenshot()
    readout = sliders.first.locator(".widget-readout")  # type a value, as the teacher's guide says
    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type("120")
    page.keyboard.press("Enter")
    page.wait_for_timeout(2000)
    assert readout.inner_text().strip().startswith("120"), readout.inner_text()
    assert box.screenshot() != before, "typing a value into the first slider did not change its figure"
