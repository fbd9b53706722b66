"""A student notebook on a kernel without quatbook, as on Colab or a new JupyterHub account.

The built site serves quatbook's wheel (``<site>/python/quatbook-<version>-py3-none-any.whl``)
and the notebooks' first cell installs it from there. This test makes that kernel for real:
a fresh virtual environment with what Colab has (numpy, sympy, matplotlib, ipywidgets, plotly,
scipy and ipykernel, from the package index) but not quatbook. It serves the built site on
127.0.0.1 and, in that kernel,

1. runs the setup cell with the site down: one plain message, no traceback, nothing installed;
2. runs the site's student notebook of chapter 5 top to bottom, its setup cell pointing at the
   local site (made by the same function as the site's, with the local address in place of
   ``html.baseurl``): quatbook is installed from the site's wheel and every cell runs.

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


def _run(notebook, folder: Path):
    notebook.metadata["kernelspec"] = {"name": "colab-like", "display_name": "Colab-like", "language": "python"}
    client = NotebookClient(notebook, timeout=600, kernel_name="colab-like", allow_errors=True,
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


def test_a_student_notebook_installs_quatbook_from_the_site_and_runs(kernel_without_quatbook, book_build, tmp_path):
    build = book_build
    published, version = notebooks.published_wheel(REPO)
    assert (build.html / notebooks.WHEEL_FOLDER / notebooks.wheel_name(version)).is_file()
    offered = nbformat.read(build.html / "notebooks" / f"{CHAPTER}-student.ipynb", as_version=4)
    assert offered.cells[0].source == notebooks.setup_source(published, version)  # the site's notebook

    with LocalServer(build.html) as server:
        site_down = notebooks.wheel_url("http://127.0.0.1:9/", version)  # nothing listens on port 9
        alone = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(notebooks.setup_source(site_down, version))])
        failed = _run(alone, tmp_path)
        printed = _printed(failed.cells[0])
        assert _errors(failed) == [], "the setup cell showed a traceback when the site was down"
        assert "quatbook could not be installed (pip said:" in printed and f"pip install {site_down}" in printed
        assert "is ready" not in printed

        local = notebooks.wheel_url(server.url, version)
        offered.cells[0].source = notebooks.setup_source(local, version)
        executed = _run(offered, tmp_path)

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
