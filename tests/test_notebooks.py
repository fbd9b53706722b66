"""Teacher and student notebooks: how they are made, and that every one of them runs.

The notebooks are made from the chapters in ``_toc.yml`` with
``book/_ext/notebook_editions.py`` (the code behind ``make notebooks`` and the
book's download links), then executed top to bottom with nbclient in a
fresh kernel, in an empty folder, as a downloaded notebook would be.

* A teacher notebook must run without error, and each of its ``check("id", ...)``
  calls after a solution must say "Right": the solutions satisfy their checkers.
* A student notebook must run without error although no exercise is answered:
  each ``check`` then says "Not yet", and no solution is left in it.

Running all of them takes a while (one kernel per notebook, 2 cores): set
``QUATBOOK_NOTEBOOKS=05,slerp`` to execute only the chapters whose file names
contain one of those words; ``pytest --durations=0`` shows the time of each.
"""

from __future__ import annotations

import concurrent.futures
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import jupytext
import nbformat
import pytest
from nbclient import NotebookClient

import notebook_editions as notebooks  # book tooling (book/_ext), not part of quatbook
from edition_blocks import edition_only_words

REPO = Path(__file__).resolve().parents[1]

WHEEL = "https://example.org/book/python/quatbook-9.9.9-py3-none-any.whl"
CHAPTERS = [p for p in notebooks.toc_sources(REPO) if notebooks.is_notebook_source(p)]
ONLY = [w for w in os.environ.get("QUATBOOK_NOTEBOOKS", "").split(",") if w]

SAMPLE = '''---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---

(sec-sample)=
# A sample chapter

Equation {eq}`eq-88` and {ref}`the intro <sec-intro>`.

The core's {py:func}`quatbook.slerp`, {py:meth}`q.rotate(p) <quatbook.Quaternion.rotate>` and {py:func}`~quatbook.squad`.

$$ q = [\\cos\\tfrac{\\theta}{2}, \\sin\\tfrac{\\theta}{2} \\hat v] $$ (eq-88)

```{code-cell} ipython3
import numpy as np
from quatbook import from_axis_angle
```

```{code-cell} ipython3
:tags: [remove-cell, book-only]
print("BOOK ONLY")
```

````{exercise} A turn of 45°
:label: ex-sample

Build the quaternion that turns 45° about $z$.

```{note}
Remember the half angle.
```
````

```{code-cell} ipython3
answer = ...  # your answer here
check("sample-rotation", answer)
```

```{solution} ex-sample
:class: dropdown

SOLUTION TEXT: $[\\cos 22.5°, \\sin 22.5° \\hat z]$.
```

Between.

```{solution-start} ex-sample
:class: dropdown
```

SOLUTION WORDS.

```{code-cell} ipython3
answer = from_axis_angle([0, 0, 1], np.pi / 4)  # SOLUTION CODE
check("sample-rotation", answer)
```

```{solution-end}
```

```{code-cell} ipython3
:tags: [solution]
print("SOLUTION TAGGED")
```

After.
'''


@pytest.fixture(scope="module")
def sample(tmp_path_factory):
    path = tmp_path_factory.mktemp("book") / "09-sample.md"
    path.write_text(SAMPLE, encoding="utf-8")
    return path


def _text(notebook) -> str:
    return "\n".join(cell.source for cell in notebook.cells)


# ------------------------------------------------------------------ conversion
def test_student_edition_has_no_solutions_but_keeps_the_exercise(sample):
    chapter = jupytext.read(sample)
    student = notebooks.make_edition(chapter, "student", WHEEL, "9.9.9")
    text = _text(student)
    for leftover in ("SOLUTION", "{solution", "BOOK ONLY"):
        assert leftover not in text
    assert "**✏️ Exercise: A turn of 45°**" in text and "Remember the half angle." in text
    exercise_cells = [c for c in student.cells if c.cell_type == "code" and "answer = ...  # your answer here" in c.source]
    assert len(exercise_cells) == 1 and 'check("sample-rotation", answer)' in exercise_cells[0].source
    assert text.index("Between.") < text.index("After.")


def test_teacher_edition_has_everything_but_the_html_only_cells(sample):
    teacher = notebooks.make_edition(jupytext.read(sample), "teacher", WHEEL, "9.9.9")
    text = _text(teacher)
    for kept in ("SOLUTION TEXT", "SOLUTION WORDS", "SOLUTION CODE", "SOLUTION TAGGED", "<details>"):
        assert kept in text
    assert "BOOK ONLY" not in text


def test_a_block_for_one_edition_is_left_out_of_the_others_notebook():
    chapter = jupytext.reads(textwrap.dedent("""\
        ---
        kernelspec: {name: python3, display_name: Python 3, language: python}
        ---
        # A chapter

        :::{admonition} For the teacher: a lesson plan
        :class: tip dropdown teacher-only
        Ten minutes of TEACHER NOTES.
        :::

        :::{div} student-only
        STUDENT WORDS, for this edition alone.
        :::

        :::{div} teacher-only
        TEACHER WORDS.
        :::

        Everyone reads this.
        """), fmt="md:myst")
    student = _text(notebooks.make_edition(chapter, "student", WHEEL, "9.9.9"))
    teacher = _text(notebooks.make_edition(chapter, "teacher", WHEEL, "9.9.9"))
    assert "STUDENT WORDS" in student and "TEACHER NOTES" not in student and "TEACHER WORDS" not in student
    assert "TEACHER NOTES" in teacher and "TEACHER WORDS" in teacher and "STUDENT WORDS" not in teacher
    assert "Everyone reads this." in student and "Everyone reads this." in teacher
    assert "student-only" not in student + teacher and "teacher-only" not in student + teacher  # no class shows as a title


@pytest.mark.parametrize("chapter", CHAPTERS, ids=lambda p: p.stem)
def test_no_note_for_the_teacher_in_a_student_notebook(chapter):
    """Every chapter's student notebook, as the site and the student edition offer it (both are made by
    make_edition): none of the chapter's teacher-only blocks, and the teacher's notebook keeps them."""
    notes = edition_only_words(chapter, "teacher-only")
    student = _text(notebooks.make_edition(jupytext.read(chapter), "student", WHEEL, "9.9.9"))
    teacher = _text(notebooks.make_edition(jupytext.read(chapter), "teacher", WHEEL, "9.9.9"))
    assert [note for note in notes if note in student] == []
    assert [note for note in notes if note not in teacher] == []
    assert "For the teacher" not in student


def test_myst_becomes_markdown_that_jupyter_renders(sample):
    text = _text(notebooks.make_edition(jupytext.read(sample), "teacher", WHEEL, "9.9.9"))
    assert "Equation (88) and the intro." in text
    assert "\\tag{88} $$" in text and "(eq-88)" not in text
    assert "(sec-sample)=" not in text and "{eq}" not in text and "{ref}" not in text
    assert "The core's `quatbook.slerp`, `q.rotate(p)` and `squad`." in text and "{py:" not in text
    assert "> **Note**" in text


def test_both_editions_start_with_the_setup_cell(sample):
    for edition in notebooks.EDITIONS:
        notebook = notebooks.make_edition(jupytext.read(sample), edition, WHEEL, "9.9.9")
        first = notebook.cells[0]
        assert first.cell_type == "code" and notebooks.SETUP_TAG in first.metadata["tags"]
        assert f'QUATBOOK_WHEEL = "{WHEEL}"' in first.source and 'QUATBOOK_VERSION = "9.9.9"' in first.source
        assert "%matplotlib inline" in first.source and "from quatbook.exercises import check" in first.source
        assert "ipympl" not in first.source.replace("no ipympl needed", "")
        assert notebook.metadata["kernelspec"]["name"] == "python3" and "jupytext" not in notebook.metadata
        nbformat.validate(notebook)
        assert all(c.get("outputs", []) == [] for c in notebook.cells)


def test_cli_writes_both_notebooks_for_the_chapters_asked_for(tmp_path, capsys):
    assert notebooks.main(["--book", str(REPO), "--out", str(tmp_path), CHAPTERS[0].stem]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == [notebooks.notebook_name(CHAPTERS[0], e) for e in ("student", "teacher")]
    assert notebooks.main(["--book", "/"]) == 2 and "no _toc.yml" in capsys.readouterr().err


def test_site_version_and_toc_come_from_the_book(tmp_path):
    site = notebooks.site_url(REPO)
    assert site.startswith("https://") and site.endswith("/")
    version = notebooks.book_version(REPO)
    assert notebooks.wheel_url(site, version) == f"{site}python/quatbook-{version}-py3-none-any.whl"
    assert notebooks.published_wheel(REPO) == (notebooks.wheel_url(site, version), version)
    (tmp_path / "_config.yml").write_text("title: no address\n")
    with pytest.raises(ValueError, match="html.baseurl"):
        notebooks.site_url(tmp_path)
    assert [p.name for p in notebooks.toc_sources(REPO)][0] == "intro.md"
    with pytest.raises(ValueError, match="edition"):
        notebooks.notebook_name("x.md", "parent")


# ------------------------------------------------------------------- execution
def _execute(notebook, folder: Path):
    client = NotebookClient(
        notebook, timeout=300, kernel_name="python3", allow_errors=False,
        resources={"metadata": {"path": str(folder)}},
    )
    return client.execute()


def _outputs(cell) -> str:
    parts = []
    for output in cell.get("outputs", []):
        data = output.get("data", {})
        parts.append(data.get("text/markdown", "") + data.get("text/plain", "") + output.get("text", ""))
    return "\n".join(parts)


CHECK = re.compile(r"""check\(\s*["']([^"']+)["']""")
UNANSWERED = re.compile(r"=\s*\.\.\.")
RUN = [(c, e) for c in CHAPTERS for e in notebooks.EDITIONS if not ONLY or any(w in c.stem for w in ONLY)]


@pytest.mark.book
@pytest.mark.parametrize("chapter, edition", RUN, ids=[f"{c.stem}-{e}" for c, e in RUN])
def test_notebook_runs_top_to_bottom(chapter, edition, tmp_path):
    notebook = notebooks.make_edition(jupytext.read(chapter), edition, *notebooks.published_wheel(REPO))
    executed = _execute(notebook, tmp_path)  # an empty folder, like a downloaded notebook
    checks = [c for c in executed.cells if c.cell_type == "code" and CHECK.search(c.source)]
    unanswered = [c for c in checks if UNANSWERED.search(c.source)]
    solutions = [c for c in checks if not UNANSWERED.search(c.source)]
    for cell in unanswered:  # the exercise cells: feedback, not a traceback
        assert "Not yet" in _outputs(cell) and "replace the ..." in _outputs(cell), cell.source
    if edition == "student":
        assert not [c.source for c in solutions if "✔" in _outputs(c)], "a solution is left in the student notebook"
    else:  # every solution that calls check() passes its own checker
        failing = [c.source for c in solutions if "✘" in _outputs(c) or "✔" not in _outputs(c)]
        assert not failing, f"solutions that do not pass their checker: {failing}"


@pytest.mark.book
def test_every_explorable_shows_in_a_kernel_and_follows_a_cell_that_sets_it(tmp_path):
    """In a real kernel: each of the book's explorables displays as a widget (with the page's figure beside
    it), and a cell that sets a trait changes its state and its readout, computed by the core."""
    code = """
import quatbook.explorables as ex
from IPython.display import display
changed = []
for name in ex.__all__:
    widget = getattr(ex, name)()
    before = widget.describe()
    display(widget)
    # the first trait that is a number (or else a point): halved (inside every figure's range), as a cell would set it
    trait, value = next((t, v) for t, v in sorted(widget.state.items(), key=lambda item: not isinstance(item[1], float))
                        if isinstance(v, float) or (isinstance(v, list) and all(isinstance(c, (int, float)) for c in v)))
    setattr(widget, trait, value * 0.5 if isinstance(value, float) else [c * 0.5 for c in value])
    if widget.describe() != before:
        changed.append(name)
print("changed:", ", ".join(changed))
"""
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(code)])
    notebook.metadata["kernelspec"] = {"display_name": "Python 3", "language": "python", "name": "python3"}
    executed = _execute(notebook, tmp_path)
    from quatbook import explorables
    printed = _outputs(executed.cells[0])
    assert "changed:" in printed and all(name in printed for name in explorables.__all__), printed
    shown = [o for o in executed.cells[0].outputs if "application/vnd.jupyter.widget-view+json" in o.get("data", {})]
    assert len(shown) == len(explorables.__all__) and all("text/html" in o["data"] for o in shown)


# ------------------------------------------------------- the Sphinx extension
def _extension():
    import notebook_downloads  # book/_ext is on pytest's pythonpath (pyproject.toml)

    return notebook_downloads


def _fake_page(chapter: Path, hub: str):
    """A sphinx app, page context and theme buttons just like sphinx-book-theme's, for one chapter."""
    from types import SimpleNamespace

    docname = f"book/{chapter.stem}"
    env = SimpleNamespace(all_docs={docname: 0}, found_docs={docname}, metadata={docname: {"kernelspec": {}}},
                          doc2path=lambda name: str(REPO / f"{name}.md"))
    config = SimpleNamespace(notebook_downloads_launch="student", notebook_downloads_site_branch="gh-pages",
                             html_theme_options={"launch_buttons": {"notebook_interface": "jupyterlab"},
                                                 "repository_url": "https://github.com/o/r"})
    app = SimpleNamespace(env=env, config=config, srcdir=str(REPO))
    buttons = [
        {"type": "group", "label": "launch-buttons", "buttons": [
            {"type": "link", "text": "Binder", "url": "https://mybinder.org/v2/gh/o/r/main?urlpath=lab/tree/x.md"},
            {"type": "link", "text": "JupyterHub", "url": f"{hub}/hub/user-redirect/git-pull?repo=x&urlpath=lab/tree/r/x.md"},
            {"type": "link", "text": "Colab", "url": "https://colab.research.google.com/github/o/r/blob/main/x.md"},
        ]},
        {"type": "group", "label": "download-buttons", "buttons": [
            {"type": "link", "label": "download-notebook-button", "url": "../_sources/x.ipynb"},
            {"type": "link", "label": "download-source-button", "url": "../_sources/x.md"},
        ]},
    ]
    context = {"body": "<section><h1>Title</h1><p>text</p></section>", "header_buttons": buttons,
               "pathto": lambda target, resource=0: f"../{target}"}
    return app, docname, context


def test_extension_adds_download_links_and_points_launch_buttons_at_the_notebook():
    extension = _extension()
    chapter = CHAPTERS[1]
    app, docname, context = _fake_page(chapter, "https://hub.example.edu")
    extension.add_download_links(app, docname, "page.html", context, None)
    student, teacher = (notebooks.notebook_name(chapter, e) for e in ("student", "teacher"))
    body = context["body"]
    assert body.index("</h1>") < body.index('class="notebook-downloads')
    assert f'href="../notebooks/{teacher}" download' in body and f'href="../notebooks/{student}" download' in body
    launch, download = context["header_buttons"]
    urls = {b["text"]: b["url"] for b in launch["buttons"]}
    owner_repo = "o/r"
    assert urls["Colab"] == f"https://colab.research.google.com/github/{owner_repo}/blob/gh-pages/notebooks/{student}"
    assert urls["JupyterHub"].startswith("https://hub.example.edu/hub/user-redirect/git-pull?")
    assert "branch=gh-pages" in urls["JupyterHub"] and f"notebooks/{student}" in urls["JupyterHub"]
    assert urls["Binder"].startswith("https://mybinder.org/")  # Binder keeps the theme's link to the source
    labels = [b["label"] for b in download["buttons"]]
    assert labels == ["download-teacher-notebook-button", "download-student-notebook-button", "download-source-button"]


def test_the_student_edition_offers_the_student_notebook_only():
    extension = _extension()
    chapter = CHAPTERS[1]
    app, docname, context = _fake_page(chapter, "https://hub.example.edu")
    app.config.quatbook_edition = "student"
    extension.add_download_links(app, docname, "page.html", context, None)
    student = notebooks.notebook_name(chapter, "student")
    assert f'href="../notebooks/{student}" download' in context["body"] and "teacher" not in context["body"]
    launch, download = context["header_buttons"]
    assert [b["label"] for b in download["buttons"]] == ["download-student-notebook-button"]  # no source: it has the solutions
    assert all(student in b["url"] for b in launch["buttons"] if b["text"] in ("Colab", "JupyterHub"))


def test_extension_writes_both_notebooks_and_removes_stale_ones(tmp_path):
    extension = _extension()
    app, docname, _context = _fake_page(CHAPTERS[1], "")
    stale = tmp_path / "notebooks" / "gone-student.ipynb"
    stale.parent.mkdir()
    stale.write_text("{}")
    app.outdir, app.builder = str(tmp_path), __import__("types").SimpleNamespace(format="html")
    extension.write_notebooks(app, None)
    names = sorted(p.name for p in (tmp_path / "notebooks").iterdir())
    assert names == sorted(notebooks.notebook_name(CHAPTERS[1], e) for e in notebooks.EDITIONS)


def test_pages_without_a_notebook_get_no_links_and_no_launch_buttons():
    extension = _extension()
    guide = REPO / "book" / "teachers-guide.md"
    assert not notebooks.is_notebook_source(guide)  # it opts out with notebook_downloads: false
    app, docname, context = _fake_page(guide, "https://hub.example.edu")
    body = context["body"]
    extension.add_download_links(app, docname, "page.html", context, None)
    assert context["body"] == body
    assert [g["label"] for g in context["header_buttons"]] == ["download-buttons"]


def _run_setup_cell(monkeypatch, installed: dict, pip_returncode: int = 0, pip_error: str = "",
                    works: tuple[str, ...] | None = None):
    """Run the setup cell's Python (its magics left out) with faked package versions and pip.

    pip installs an address in ``works`` (every address when it is None) and fails on the others with
    ``pip_returncode`` and ``pip_error``. Returns pip's calls (each its arguments and environment),
    what the cell printed, and the exception it raised (or None)."""
    import importlib.metadata
    import subprocess

    def version(name):
        if installed.get(name) is None:
            raise importlib.metadata.PackageNotFoundError(name)
        return installed[name]

    calls = []

    def pip(args, env=None, **kwargs):
        calls.append((args, env))
        if (works is None and pip_returncode == 0) or (works is not None and args[-1] in works):
            installed.update(quatbook="9.9.9", ipywidgets=installed.get("ipywidgets") or "8.1.5")  # and its dependencies
            return subprocess.CompletedProcess(args, 0, stdout="", stderr="")
        return subprocess.CompletedProcess(args, pip_returncode or 1, stdout="", stderr=pip_error)

    monkeypatch.setattr(importlib.metadata, "version", version)
    monkeypatch.setattr(subprocess, "run", pip)
    source = notebooks.setup_source(WHEEL, "9.9.9")
    python = "\n".join(line for line in source.splitlines() if not line.lstrip().startswith("%"))
    python = python.replace("\nimport quatbook\n", "\nquatbook = __import__('types').SimpleNamespace(__version__='9.9.9')\n")
    printed, raised = [], None
    try:
        exec(compile(python, "setup-cell", "exec"), {"print": lambda *a, **k: printed.append(" ".join(map(str, a)))})
    except Exception as error:  # noqa: BLE001 - what the cell raises is what the student sees
        raised = error
    return calls, "\n".join(printed), raised


@pytest.mark.parametrize("chapter", CHAPTERS, ids=lambda p: p.stem)
def test_a_chapter_opened_as_it_is_starts_by_checking_its_kernel(chapter):
    """The chapter's MyST source (opened in JupyterLab with Jupytext, or in VS Code) starts with the
    kernel check; the downloadable notebooks start with the setup cell instead."""
    first = next(c for c in jupytext.read(chapter).cells if c.cell_type == "code")
    assert first.source == notebooks.KERNEL_CHECK and first.metadata.get("tags") == notebooks.KERNEL_CHECK_TAGS
    for edition in notebooks.EDITIONS:
        made = notebooks.make_edition(jupytext.read(chapter), edition, WHEEL, "9.9.9")
        assert not any(notebooks.KERNEL_CHECK in c.source for c in made.cells), edition


def test_the_kernel_check_names_the_kernels_python_and_the_fix(tmp_path):
    """Run in a Python that cannot import quatbook (-S: no site-packages), it stops with one error."""
    ran = subprocess.run([sys.executable, "-S", "-c", notebooks.KERNEL_CHECK], capture_output=True, text=True, cwd=tmp_path)
    last = ran.stderr.strip().splitlines()[-1]
    assert ran.returncode == 1 and last.startswith(f"ModuleNotFoundError: This kernel's Python, {sys.executable}, has no quatbook")
    assert f"{sys.executable} -m pip install -e" in last and "make lab" in last
    assert subprocess.run([sys.executable, "-c", notebooks.KERNEL_CHECK], capture_output=True, cwd=tmp_path).returncode == 0


def _install(address):
    return [sys.executable, "-m", "pip", "install", "--quiet", address]


def test_setup_cell_installs_the_books_wheel_only_when_the_kernel_lacks_that_version(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)  # no python/ folder here
    monkeypatch.delenv("QUATBOOK_WHEEL", raising=False)
    calls, printed, raised = _run_setup_cell(monkeypatch, {"quatbook": None, "ipywidgets": "8.1.0"})
    assert [args for args, _ in calls] == [_install(WHEEL)] and "quatbook 9.9.9 is ready" in printed and "reload" not in printed
    assert raised is None
    calls, printed, _ = _run_setup_cell(monkeypatch, {"quatbook": "0.1.0", "ipywidgets": "8.1.0"})
    assert [args for args, _ in calls] == [_install(WHEEL)] and "is ready" in printed  # another version is replaced
    calls, printed, _ = _run_setup_cell(monkeypatch, {"quatbook": "9.9.9", "ipywidgets": "8.1.0"})
    assert calls == [] and "is ready" in printed  # already there: nothing to do


def test_setup_cell_runs_pip_without_colour(monkeypatch, tmp_path):
    """ipykernel sets FORCE_COLOR=1; pip's last line would then be an escape code, not its error."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("FORCE_COLOR", "1")
    calls, _, _ = _run_setup_cell(monkeypatch, {"quatbook": None})
    (_, env), = calls
    assert "FORCE_COLOR" not in env and env["NO_COLOR"] == env["PIP_NO_COLOR"] == "1"


def test_setup_cell_tries_the_variable_then_a_python_folder_then_the_site(monkeypatch, tmp_path):
    name = WHEEL.rsplit("/", 1)[-1]
    (tmp_path / "python").mkdir()
    (tmp_path / "python" / name).write_bytes(b"a wheel")
    (tmp_path / "notebooks").mkdir()
    monkeypatch.chdir(tmp_path / "notebooks")  # a copy of the site: the notebook's folder, python/ beside it
    monkeypatch.setenv("QUATBOOK_WHEEL", "http://127.0.0.1:8000/python/" + name)
    beside = str(Path("..", "python", name))
    calls, printed, raised = _run_setup_cell(monkeypatch, {"quatbook": None}, works=(beside,), pip_error="ERROR: not found")
    assert [args[-1] for args, _ in calls] == ["http://127.0.0.1:8000/python/" + name, beside]
    assert raised is None and f"Installing quatbook 9.9.9 from {beside}" in printed and "is ready" in printed
    calls, _, _ = _run_setup_cell(monkeypatch, {"quatbook": None})
    assert [args[-1] for args, _ in calls] == ["http://127.0.0.1:8000/python/" + name]  # the variable first
    monkeypatch.delenv("QUATBOOK_WHEEL")
    monkeypatch.chdir(tmp_path)
    calls, _, _ = _run_setup_cell(monkeypatch, {"quatbook": None}, works=())
    assert [args[-1] for args, _ in calls] == [str(Path("python", name)), WHEEL]


def test_setup_cell_stops_with_pips_error_when_nothing_installs(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("QUATBOOK_WHEEL", raising=False)
    escape = "\x1b[0m"
    error = f"\x1b[31mERROR: Could not install packages: Network is unreachable{escape}\nnote: a hint after it"
    calls, printed, raised = _run_setup_cell(monkeypatch, {"quatbook": None}, 1, error)
    assert type(raised).__name__ == "QuatbookNotInstalled" and "is ready" not in printed
    message = str(raised)
    assert f"{WHEEL}: pip said ERROR: Could not install packages: Network is unreachable" in message
    assert "\x1b" not in message and f"pip install {WHEEL}" in message and "run this cell again" in message
    _, _, raised = _run_setup_cell(monkeypatch, {"quatbook": None}, 1, "")
    assert "pip said nothing (exit code 1)" in str(raised)


def test_setup_cell_says_when_a_reload_is_needed(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    _, printed, raised = _run_setup_cell(monkeypatch, {"quatbook": None, "ipywidgets": None})
    assert raised is None and "is ready" in printed  # pip brought ipywidgets with quatbook, but the page must load its script:
    assert "ipywidgets, which draws the figures, was just installed: reload this page" in printed


@pytest.mark.book
def test_the_wheel_is_built_from_the_books_sources_into_the_site(tmp_path):
    """The extension's build-finished step: quatbook's wheel in <site>/python, with quatbook's modules
    only (the book tooling stays out), rebuilt when a source changes and skipped otherwise."""
    import zipfile
    from types import SimpleNamespace

    extension = _extension()
    (tmp_path / "doctrees").mkdir()
    app = SimpleNamespace(srcdir=str(REPO), outdir=str(tmp_path / "html"), doctreedir=str(tmp_path / "doctrees"),
                          builder=SimpleNamespace(format="html"))
    (tmp_path / "html" / "python").mkdir(parents=True)
    (tmp_path / "html" / "python" / "quatbook-0.0.1-py3-none-any.whl").write_text("an old version")
    extension.publish_wheel(app, None)
    wheels = list((tmp_path / "html" / "python").iterdir())
    assert [w.name for w in wheels] == [notebooks.wheel_name(notebooks.book_version(REPO))]
    names = zipfile.ZipFile(wheels[0]).namelist()
    assert "quatbook/quaternion.py" in names and "quatbook/explorables/runtime.js" in names
    assert not [n for n in names if "notebook" in n or "__pycache__" in n]
    built = wheels[0].stat().st_mtime_ns
    extension.publish_wheel(app, None)
    assert wheels[0].stat().st_mtime_ns == built  # unchanged sources: not built again


# ------------------------------------------------------------- in the browser
@pytest.fixture(scope="module")
def book_build():
    from browser_support import ensure_build

    return ensure_build(REPO)


@pytest.mark.book
def test_built_pages_link_both_notebooks_and_launch_buttons_fetch_nothing(book_build):
    """Every chapter page of the built book: two download links that serve valid notebooks, and
    launch buttons (Binder, Colab) that are plain links, so nothing goes to their hosts on page load.
    (Uses the browser tests' build: ``_build/html``, or ``$QUATBOOK_HTML``.)"""
    playwright_api = pytest.importorskip("playwright.sync_api")
    from browser_support import LocalServer, OfflineContext, launch_chromium

    # nbclient, run by the tests above, can leave an asyncio loop behind in this thread, and
    # Playwright's sync API refuses to run inside one: browse from a fresh thread instead.
    def browse():
        build = book_build
        launch_hosts = ("mybinder.org", "colab.research.google.com")
        with LocalServer(build.html) as server, playwright_api.sync_playwright() as playwright:
            browser = launch_chromium(playwright)
            offline = OfflineContext(browser)
            try:
                for chapter in CHAPTERS:
                    page = offline.context.new_page()
                    page.goto(f"{server.url}book/{chapter.stem}.html", wait_until="load")
                    links = page.eval_on_selector_all(".notebook-downloads a[download]", "els => els.map(e => e.href)")
                    assert [link.rsplit("/", 1)[-1] for link in links] == [
                        notebooks.notebook_name(chapter, e) for e in ("teacher", "student")
                    ], chapter.stem
                    for link in links:
                        response = page.request.get(link)
                        assert response.status == 200
                        nbformat.validate(nbformat.reads(response.text(), as_version=4))
                    launch = page.eval_on_selector_all(".dropdown-launch-buttons a", "els => els.map(e => [e.textContent.trim(), e.href])")
                    texts = dict(launch)
                    assert {"Binder", "Colab"} <= set(texts), chapter.stem
                    assert texts["Colab"].endswith(f"/notebooks/{notebooks.notebook_name(chapter, 'student')}")
                    page.close()
                assert not [u for u in offline.external() if any(h in u for h in launch_hosts)]
            finally:
                offline.close()
                browser.close()

    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
        pool.submit(browse).result()
