"""A student notebook on a kernel without quatbook, as on Colab or a new JupyterHub account.

The built site serves quatbook's wheel (``<site>/python/quatbook-<version>-py3-none-any.whl``)
and the notebooks' first cell installs it from there. This test makes that kernel for real:
a fresh virtual environment with what Colab has (numpy, sympy, matplotlib, ipywidgets, plotly,
scipy and ipykernel, from the package index) but not quatbook. It serves the built site on
127.0.0.1 and, in that kernel,

1. runs the site's student notebook of chapter 5 with its site down: Run All stops at the setup
   cell, with one short exception that gives pip's own error line, and nothing is installed;
2. runs the site's student notebook of chapter 5 top to bottom, unchanged (its setup cell names
   the public address), with the environment variable QUATBOOK_WHEEL pointing at the local site,
   as the teacher's guide says to test a local copy: quatbook is installed from the local
   site's wheel and every cell runs.

It needs the package index (about a minute for the environment) and the built book (the browser
tests' build: ``_build/html``, rebuilt when stale, or ``$QUATBOOK_HTML``).
"""

from __future__ import annotations

import json
import subprocess
import venv
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

import notebook_editions as notebooks
from browser_support import LocalServer, ensure_build

REPO = Path(__file__).resolve().parents[1]

#: The test here installs packages with pip into a new environment and reads the built book.
#: Under pytest-xdist the module's tests run in one worker: one environment without quatbook.
pytestmark = [pytest.mark.book, pytest.mark.xdist_group("install-from-site")]

COLAB_LIKE = ["numpy", "sympy", "matplotlib", "ipywidgets", "plotly", "scipy", "ipykernel"]
CHAPTER = "05-rotations"


@pytest.fixture(scope="module")
def kernel_without_quatbook(tmp_path_factory, monkeypatch_module):
    """A kernel in a fresh virtual environment with Colab's usual packages but not quatbook."""
    folder = tmp_path_factory.mktemp("colab-like")
    venv.create(folder / "venv", with_pip=True)
    python = folder / "venv" / "bin" / "python"
    pip = subprocess.run([python, "-m", "pip", "install", "--quiet", *COLAB_LIKE], capture_output=True, text=True)
    assert pip.returncode == 0, f"could not make the Colab-like environment:\n{pip.stderr[-2000:]}"
    assert subprocess.run([python, "-c", "import quatbook"], capture_output=True).returncode != 0
    spec = folder / "jupyter" / "kernels" / "colab-like"
    spec.mkdir(parents=True)
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [str(python), "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Colab-like", "language": "python",
    }))
    monkeypatch_module.setenv("JUPYTER_PATH", str(folder / "jupyter"))
    return python


@pytest.fixture(scope="module")
def monkeypatch_module():
    with pytest.MonkeyPatch.context() as patch:
        yield patch


def _run(notebook, folder: Path, allow_errors: bool = True):
    notebook.metadata["kernelspec"] = {"name": "colab-like", "display_name": "Colab-like", "language": "python"}
    client = NotebookClient(notebook, timeout=600, kernel_name="colab-like", allow_errors=allow_errors,
                            resources={"metadata": {"path": str(folder)}})
    return client.execute()


def _printed(cell) -> str:
    data = [o.get("data", {}) for o in cell.outputs]
    return "\n".join([o.get("text", "") for o in cell.outputs] + [d.get("text/markdown", d.get("text/plain", "")) for d in data])


def _errors(notebook) -> list[str]:
    return [f"{o.ename}: {o.evalue}" for c in notebook.cells for o in c.get("outputs", []) if o.output_type == "error"]


@pytest.fixture(scope="module")
def book_build():
    return ensure_build(REPO)


def test_a_student_notebook_installs_quatbook_from_the_site_and_runs(kernel_without_quatbook, book_build, monkeypatch_module, tmp_path):
    build = book_build
    published, version = notebooks.published_wheel(REPO)
    assert (build.html / notebooks.WHEEL_FOLDER / notebooks.wheel_name(version)).is_file()
    offered = nbformat.read(build.html / "notebooks" / f"{CHAPTER}-student.ipynb", as_version=4)
    assert offered.cells[0].source == notebooks.setup_source(published, version)  # the site's notebook

    with LocalServer(build.html) as server:
        site_down = notebooks.wheel_url("http://127.0.0.1:9/", version)  # nothing listens on port 9
        down = nbformat.from_dict(json.loads(json.dumps(offered)))
        down.cells[0].source = notebooks.setup_source(site_down, version)
        with pytest.raises(CellExecutionError) as stopped:
            _run(down, tmp_path, allow_errors=False)  # as Run All runs it
        code = [cell for cell in down.cells if cell.cell_type == "code"]
        assert [c.get("execution_count") is not None for c in code[:2]] == [True, False], "Run All did not stop at cell 1"
        (error,) = [o for o in code[0].outputs if o.output_type == "error"]
        assert error.ename == "QuatbookNotInstalled" and "pip said ERROR:" in error.evalue, error.evalue
        assert f"pip install {site_down}" in error.evalue and "\x1b" not in error.evalue and "is ready" not in _printed(code[0])
        assert "QuatbookNotInstalled" in str(stopped.value)
        print(error.evalue)  # what a student sees, for the test's log
        assert subprocess.run([kernel_without_quatbook, "-c", "import quatbook"], capture_output=True).returncode != 0

        local = notebooks.wheel_url(server.url, version)
        monkeypatch_module.setenv("QUATBOOK_WHEEL", local)  # the kernel starts with it: the guide's local test
        try:
            executed = _run(offered, tmp_path)
        finally:
            monkeypatch_module.delenv("QUATBOOK_WHEEL")

    assert _errors(executed) == []
    printed = _printed(executed.cells[0])
    assert f"Installing quatbook {version} from {local}" in printed and f"quatbook {version} is ready" in printed
    origin = subprocess.run(
        [kernel_without_quatbook, "-c", "import importlib.metadata as m; print(m.distribution('quatbook').read_text('direct_url.json'))"],
        capture_output=True, text=True,
    )
    assert json.loads(origin.stdout)["url"] == local, origin.stdout + origin.stderr
    exercises = [c for c in executed.cells if c.cell_type == "code" and "answer = ..." in c.source]
    assert exercises and all("Not yet" in _printed(c) for c in exercises)
