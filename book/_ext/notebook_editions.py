"""Teacher and student notebooks (.ipynb) from the book's MyST Markdown chapters.

This is book tooling, not part of the ``quatbook`` package that students install.
Run ``python book/_ext/notebook_editions.py`` at the root of the book (where
``_toc.yml`` is), or ``make notebooks``. For every chapter listed in ``_toc.yml``
it writes two notebooks into ``_build/notebooks`` (or ``--out DIR``):

* ``<chapter>-teacher.ipynb``: every cell, the solutions included;
* ``<chapter>-student.ipynb``: the same without the solutions. Each exercise stays
  in place, with its cell ``answer = ...  # your answer here`` and ``check(...)``.

Both start with a setup cell that installs the book's own ``quatbook`` when the
kernel lacks it (on Colab, Binder or a fresh JupyterHub account): the wheel the
build puts into the site, at ``<html.baseurl>/python/quatbook-<version>-py3-none-any.whl``,
where ``html.baseurl`` is the site's address in ``_config.yml``. It then selects the
inline matplotlib backend (for the static figures) and imports the checker.
Jupyter does not understand MyST's directives and roles, so they become plain
Markdown: an ``{exercise}`` becomes a bold heading, a ``{solution}`` a
``<details>`` block, ``{eq}`eq-38``` the text (38).

Cells tagged ``book-only`` are left out (e.g. a check that reads the book's own source files, which a
downloaded notebook does not have). Cells tagged ``solution`` are teacher-only,
like the ``{solution-start}`` … ``{solution-end}`` blocks. A page whose front
matter says ``notebook_downloads: false`` gets no notebooks at all.

The conversion uses jupytext (MyST → notebook) and nbformat (writing .ipynb).
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

import jupytext
import nbformat
import yaml

SETUP_TAG = "quatbook-setup"
EDITIONS = ("teacher", "student")
WHEEL_FOLDER = "python"   # <site>/python/quatbook-<version>-py3-none-any.whl

# An opening fence of a MyST directive: ```{name} argument  or  :::{name} argument
_OPEN = re.compile(r"^(?P<indent> {0,3})(?P<fence>`{3,}|:{3,})\{(?P<name>[a-zA-Z0-9_:-]+)\}\s*(?P<arg>.*)$")
_OPTION = re.compile(r"^\s*:(?P<key>[a-zA-Z0-9_-]+):\s*(?P<value>.*)$")
_ROLE = re.compile(r"\{(?P<name>[a-zA-Z0-9_:-]+)\}`(?P<text>[^`]*)`")
#: Roles of Sphinx's Python domain (links to the API reference), also without their "py:".
_PYTHON_ROLES = ("func", "class", "meth", "mod", "data", "attr", "obj", "exc")
_EQUATION_LABEL = re.compile(r"\$\$\s*\((?P<label>[^)\s]+)\)\s*$")
_TARGET = re.compile(r"^\s*\((?P<label>[^)\s]+)\)=\s*$")

_ADMONITIONS = {
    "note": "Note", "tip": "Tip", "hint": "Hint", "important": "Important", "warning": "Warning",
    "caution": "Caution", "attention": "Attention", "danger": "Danger", "error": "Error",
    "seealso": "See also", "admonition": "",
}


# ================================================================== the book
def find_book_root(start: Path | str = ".") -> Path:
    """The nearest folder at or above ``start`` that holds ``_toc.yml``.

    Raises
    ------
    ValueError
        If there is none.
    """
    start = Path(start).resolve()
    for folder in (start, *start.parents):
        if (folder / "_toc.yml").is_file():
            return folder
    raise ValueError(f"no _toc.yml in {start} or above it: run this at the root of the book, or pass --book.")


def toc_sources(root: Path | str) -> list[Path]:
    """The source files listed in ``_toc.yml``, in the book's order (root, parts, chapters, sections)."""
    root = Path(root)
    toc = yaml.safe_load((root / "_toc.yml").read_text(encoding="utf-8"))
    names: list[str] = []

    def walk(entry):
        if isinstance(entry, dict):
            for key in ("root", "file"):
                if key in entry:
                    names.append(entry[key])
            for key in ("parts", "chapters", "sections"):
                for child in entry.get(key, []) or []:
                    walk(child)
        elif isinstance(entry, list):
            for child in entry:
                walk(child)

    walk(toc)
    sources = []
    for name in names:
        matches = [root / f"{name}{suffix}" for suffix in ("", ".md", ".ipynb") if (root / f"{name}{suffix}").is_file()]
        if not matches:
            raise ValueError(f"_toc.yml lists {name!r}, but there is no {name}.md in {root}.")
        sources.append(matches[0])
    return sources


def site_url(root: Path | str) -> str:
    """The published site's address, ``html.baseurl`` in ``_config.yml``, ending in ``/``.

    The notebooks' setup cell installs quatbook from there, so it is set in this one place.

    Raises
    ------
    ValueError
        If ``_config.yml`` has no ``html.baseurl``, or it is not an http(s) address.
    """
    config_file = Path(root) / "_config.yml"
    config = yaml.safe_load(config_file.read_text(encoding="utf-8")) if config_file.is_file() else {}
    url = str(((config or {}).get("html") or {}).get("baseurl") or "")
    if not re.match(r"https?://[^/\s]+", url):
        raise ValueError(
            f"{config_file}: html.baseurl is {url!r}; set it to the address where the built site is published "
            "(e.g. https://<user>.github.io/<repository>/): the notebooks install quatbook from there."
        )
    return url.rstrip("/") + "/"


def book_version(root: Path | str) -> str:
    """The version of quatbook in the book's ``pyproject.toml`` (the wheel the site serves)."""
    pyproject = tomllib.loads((Path(root) / "pyproject.toml").read_text(encoding="utf-8"))
    return pyproject["project"]["version"]


def wheel_name(version: str) -> str:
    """``0.2.0`` → ``quatbook-0.2.0-py3-none-any.whl`` (quatbook is pure Python)."""
    return f"quatbook-{version}-py3-none-any.whl"


def wheel_url(site: str, version: str) -> str:
    """Where the site serves the wheel of quatbook ``version``."""
    return f"{site.rstrip('/')}/{WHEEL_FOLDER}/{wheel_name(version)}"


def published_wheel(root: Path | str) -> tuple[str, str]:
    """The address of the book's wheel on its published site (``html.baseurl``), and its version."""
    version = book_version(root)
    return wheel_url(site_url(root), version), version


def notebook_name(source: Path | str, edition: str) -> str:
    """``book/05-rotations.md`` → ``05-rotations-student.ipynb``."""
    if edition not in EDITIONS:
        raise ValueError(f"the edition is 'teacher' or 'student', not {edition!r}.")
    return f"{Path(source).stem}-{edition}.ipynb"


def is_notebook_source(source: Path | str) -> bool:
    """True for a notebook worth downloading: a MyST Markdown notebook (it has a kernelspec in its
    front matter) or an .ipynb, with at least one code cell, and no ``notebook_downloads: false``
    in its front matter (the teacher's guide opts out that way)."""
    source = Path(source)
    if source.suffix != ".ipynb":
        text = source.read_text(encoding="utf-8")
        if not (text.startswith("---") and "kernelspec:" in text.split("\n---", 1)[0]):
            return False
    notebook = jupytext.read(source)
    if notebook.metadata.get("notebook_downloads", True) is False:
        return False
    return any(cell.cell_type == "code" for cell in notebook.cells)


_CHECK_CALL = re.compile(r"""\bcheck\(\s*["']([^"']+)["']""")


def checked_exercises(source: Path | str) -> list[str]:
    """The exercise ids a chapter calls ``check("id", ...)`` with, in order of first use."""
    found = _CHECK_CALL.findall(Path(source).read_text(encoding="utf-8"))
    return list(dict.fromkeys(found))


# ============================================================== the wheel
WHEEL_SOURCES = ("pyproject.toml", "README.md", "src/quatbook")


def wheel_digest(root: Path | str) -> str:
    """A hash of everything the wheel is built from (the package's files and pyproject.toml)."""
    root, digest = Path(root), hashlib.sha256()
    for name in WHEEL_SOURCES:
        paths = [root / name] if (root / name).is_file() else sorted((root / name).rglob("*"))
        for path in paths:
            if path.is_file() and "__pycache__" not in path.parts:
                digest.update(str(path.relative_to(root)).encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()[:16]


def build_wheel(root: Path | str, out_dir: Path | str, answer_free: bool = False) -> Path:
    """Build quatbook's wheel from the book at ``root`` into ``out_dir``; return its path.

    With ``answer_free``, the wheel is the answer-free edition (for exams and for the grader's
    sandbox): ``quatbook.exercises`` is ``answer_free_exercises.py``, with no checker and no
    exercise's data.

    pip builds it (no network: ``--no-build-isolation`` uses the installed setuptools and
    wheel) from a copy of the sources in a temporary folder, so nothing is written into the
    repository. Other versions' wheels in ``out_dir`` are removed.

    Raises
    ------
    RuntimeError
        With pip's message, if the build fails.
    """
    root, out_dir = Path(root), Path(out_dir)
    name = wheel_name(book_version(root))
    with tempfile.TemporaryDirectory() as scratch:
        copy_of_book = Path(scratch) / "book"
        for source in WHEEL_SOURCES:
            if (root / source).is_dir():
                shutil.copytree(root / source, copy_of_book / source, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
            else:
                (copy_of_book / source).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(root / source, copy_of_book / source)
        if answer_free:
            exercises = copy_of_book / "src" / "quatbook" / "exercises"
            shutil.rmtree(exercises)
            exercises.mkdir()
            shutil.copy2(Path(__file__).with_name("answer_free_exercises.py"), exercises / "__init__.py")
        built = Path(scratch) / "wheel"
        pip = subprocess.run(
            [sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation",
             "--wheel-dir", str(built), str(copy_of_book)],
            capture_output=True, text=True,
        )
        if pip.returncode != 0 or not (built / name).is_file():
            raise RuntimeError(f"pip could not build {name}: {(pip.stderr or pip.stdout).strip()}")
        out_dir.mkdir(parents=True, exist_ok=True)
        for stale in out_dir.glob("quatbook-*.whl"):
            stale.unlink()
        shutil.copy2(built / name, out_dir / name)
    return out_dir / name


# ============================================================ the setup cell
#: The first code cell of every chapter's MyST source (tagged ``remove-cell`` and ``book-only``: not in the
#: HTML, and the downloadable notebooks have the setup cell instead). A chapter opened in JupyterLab
#: or VS Code with a kernel that lacks quatbook stops here, saying which Python that kernel runs and
#: how to give it the package; tests/test_notebooks.py holds every chapter to this text.
KERNEL_CHECK = """import sys
try:
    import quatbook
except ModuleNotFoundError:
    raise ModuleNotFoundError(
        f"This kernel's Python, {sys.executable}, has no quatbook, the book's package. Choose the kernel "
        "of the book's environment (Kernel → Change Kernel; `make lab` starts JupyterLab with it), or install "
        f"the package into this Python: {sys.executable} -m pip install -e <the book's folder>") from None"""
KERNEL_CHECK_TAGS = ["remove-cell", "book-only"]


def setup_source(wheel: str, version: str) -> str:
    """The first cell of every notebook: install the book's quatbook if this kernel lacks it,
    inline plots, import the checker.

    It installs from, in this order: the address in the environment variable ``QUATBOOK_WHEEL``
    (a teacher's local server or file), the wheel in a ``python/`` folder beside the notebook or one
    level up (a copy of the site, or its branch pulled onto a hub), then ``wheel``, the book's site.
    pip runs without colour (ipykernel sets ``FORCE_COLOR``, which would leave an escape code as
    pip's last line), and its ``ERROR:`` line is reported. When nothing installs, the cell raises one
    short exception, so that Run All stops at this cell with the reason in view.
    """
    return f'''# Run this cell first. If this kernel lacks quatbook {version}, the book's Python package, the cell
# installs it, then imports it. It tries, in order: the address in the environment variable
# QUATBOOK_WHEEL (a teacher's own copy), a python/ folder beside this notebook or one level up
# (a copy of the book's site), then the book's site.
QUATBOOK_VERSION = "{version}"
QUATBOOK_WHEEL = "{wheel}"

import importlib, importlib.metadata, os, re, subprocess, sys
from pathlib import Path

class QuatbookNotInstalled(Exception):
    """quatbook could not be installed, and the cells below need it."""

def installed_version(package):
    try:
        return importlib.metadata.version(package)
    except importlib.metadata.PackageNotFoundError:
        return None

def wheel_addresses():
    """Where quatbook may come from, in the order tried."""
    name = QUATBOOK_WHEEL.rsplit("/", 1)[-1]
    chosen = [os.environ["QUATBOOK_WHEEL"]] if os.environ.get("QUATBOOK_WHEEL") else []
    beside = [str(folder / name) for folder in (Path("python"), Path("..", "python")) if (folder / name).is_file()]
    return chosen + beside + [QUATBOOK_WHEEL]

def pip_install(address):
    """Install one address with pip: None if it worked, else pip's error line."""
    plain = {{key: value for key, value in os.environ.items() if key != "FORCE_COLOR"}}
    plain.update(NO_COLOR="1", PIP_NO_COLOR="1", PIP_NO_INPUT="1")
    pip = subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", address],
                         capture_output=True, text=True, env=plain)
    if pip.returncode == 0:
        return None
    said = [re.sub(r"\\x1b\\[[0-9;]*[A-Za-z]", "", line).strip() for line in (pip.stderr + pip.stdout).splitlines()]
    errors = [line for line in said if line.startswith("ERROR:")] or [line for line in said if line]
    return errors[-1] if errors else f"nothing (exit code {{pip.returncode}})"

had_widgets = installed_version("ipywidgets") is not None
if installed_version("quatbook") != QUATBOOK_VERSION:
    failures = []
    for address in wheel_addresses():
        print(f"Installing quatbook {{QUATBOOK_VERSION}} from {{address}} ...")
        failure = pip_install(address)
        if failure is None:
            break
        failures.append(f"  {{address}}: pip said {{failure}}")
    import site  # on a read-only hub pip installs for the user only: make that folder importable now
    if site.ENABLE_USER_SITE and site.getusersitepackages() not in sys.path:
        site.addsitedir(site.getusersitepackages())
    importlib.invalidate_caches()
    if installed_version("quatbook") != QUATBOOK_VERSION:
        raise QuatbookNotInstalled(
            f"quatbook {{QUATBOOK_VERSION}} could not be installed, and the cells below need it.\\n"
            + "\\n".join(failures or ["  pip said it was installed, but this kernel cannot see it: restart the kernel"])
            + f"\\nCheck that this computer can open the address in a browser, or install it in a terminal with: "
            f"pip install {{QUATBOOK_WHEEL}}\\n(on a class hub, ask whoever runs it to add quatbook for everyone). "
            "Then run this cell again.") from None

if "google.colab" in sys.modules:  # Colab shows the figures (ipywidgets 8, anywidget) with its custom widget manager
    from google.colab import output
    output.enable_custom_widget_manager()
%matplotlib inline
import quatbook
from quatbook.exercises import check
print(f"quatbook {{quatbook.__version__}} is ready. Its figures are widgets you grab; the static ones are inline matplotlib.")
if not had_widgets and installed_version("ipywidgets"):
    print("ipywidgets, which draws the figures, was just installed: reload this page in the browser once "
          "(the kernel keeps running). If the figures still show as text, the Jupyter server needs ipywidgets too.")'''


# ======================================================= MyST → Markdown
def _parse_directive(lines: list[str], start: int):
    """The directive opening at ``lines[start]``: (name, argument, options, body lines, index after its end).

    The end is the first line that is only the same fence character, at least as
    long as the opening fence; a directive that is never closed runs to the end.
    """
    opening = _OPEN.match(lines[start])
    fence = opening["fence"]
    close = re.compile(rf"^ {{0,3}}{re.escape(fence[0])}{{{len(fence)},}}\s*$")
    end = start + 1
    while end < len(lines) and not close.match(lines[end]):
        end += 1
    body = lines[start + 1:end]
    options = {}
    while body and _OPTION.match(body[0]):
        option = _OPTION.match(body[0])
        options[option["key"]] = option["value"].strip()
        body = body[1:]
    if body and body[0].strip() == "---":  # YAML-style options block
        try:
            stop = body.index("---", 1)
        except ValueError:
            stop = 0
        if stop:
            options.update(yaml.safe_load("\n".join(body[1:stop])) or {})
            body = body[stop + 1:]
    return opening["name"], opening["arg"].strip(), options, body, min(end + 1, len(lines))


def _roles(text: str) -> str:
    """Replace MyST roles by plain text: {eq}`eq-38` → (38), {math}`x` → $x$, {ref}`text <label>` → text,
    {py:func}`quatbook.slerp` → `quatbook.slerp`, {py:meth}`q.rotate(p) <quatbook.Quaternion.rotate>` → `q.rotate(p)`."""

    def replace(match):
        name, text = match["name"], match["text"]
        shown = re.sub(r"\s*<[^>]*>\s*$", "", text).strip() or text
        if name == "eq":
            number = re.fullmatch(r"eq-(\d+)", text.strip())
            return f"({number[1]})" if number else f"({text})"
        if name == "math":
            return f"${text}$"
        if name in ("code", "kbd", "file", "command", "samp"):
            return f"`{text}`"
        if name.startswith("py:") or name in _PYTHON_ROLES:  # a link to the API reference: the name, as code
            return f"`{shown.rsplit('.', 1)[-1] if shown.startswith('~') else shown}`"
        if name in ("sub", "sup", "abbr"):
            return shown
        return shown.lstrip("~")

    text = re.sub(r"\(\{eq\}`eq-(\d+)`\)", r"(\1)", text)  # "({eq}`eq-21`)" is "(21)", not "((21))"
    return _ROLE.sub(replace, text)


def _equation(lines: list[str]) -> list[str]:
    """``$$ … $$ (eq-38)`` → ``$$ … \\tag{38} $$`` (Jupyter's MathJax knows \\tag, not MyST labels)."""
    out = []
    for line in lines:
        label = _EQUATION_LABEL.search(line)
        if label:
            number = re.fullmatch(r"eq-(\d+)", label["label"])
            tag = f" \\tag{{{number[1]}}}" if number else ""
            line = line[: label.start()] + f"{tag} $$"
        out.append(line)
    return out


def myst_to_markdown(text: str, edition: str = "teacher", state: dict | None = None) -> str:
    """Turn one Markdown cell's MyST into Markdown that Jupyter and Colab render.

    ``state["in_solution"]`` carries a gated ``{solution-start}`` across cells:
    for students everything from ``{solution-start}`` to ``{solution-end}`` is dropped.
    """
    state = state if state is not None else {"in_solution": False}
    lines = text.split("\n")
    out: list[str] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        opening = _OPEN.match(line)
        if state["in_solution"] and edition == "student":
            if opening and opening["name"] == "solution-end":
                _, _, _, _, i = _parse_directive(lines, i)
                state["in_solution"] = False
            else:
                i += 1
            continue
        if not opening:
            if _TARGET.match(line) or re.match(r"^%(?!%)", line):  # (label)= targets and % comments
                i += 1
                continue
            out.append(line)
            i += 1
            continue
        name, argument, options, body, i = _parse_directive(lines, i)
        out.extend(_directive(name, argument, options, body, edition, state))
    result = "\n".join(out)
    result = "\n".join(_equation(result.split("\n")))
    return re.sub(r"\n{3,}", "\n\n", _roles(result)).strip("\n")


#: The class that keeps a block in one edition only, by the edition it is left out of: a note for the
#: teacher (``:class: tip dropdown teacher-only``) is not in the student's notebook or pages, and a
#: sentence for students alone (``:::{div} student-only``) is not in the teacher's.
ONLY_IN = {"student": "teacher-only", "teacher": "student-only"}


def _classes(name: str, argument: str, options: dict) -> set[str]:
    """A directive's classes: its ``:class:`` option, and a ``{div}``'s argument."""
    return set(str(options.get("class", "")).split()) | (set(argument.split()) if name == "div" else set())


def _directive(name, argument, options, body, edition, state) -> list[str]:
    if ONLY_IN[edition] in _classes(name, argument, options):
        return []
    inner = myst_to_markdown("\n".join(body), edition, {"in_solution": False}).split("\n") if body else []
    if name == "div":
        return ["", *inner, ""]
    title = _roles(argument)
    if name in ("exercise", "exercise-start"):
        heading = "**✏️ Exercise" + (f": {title}**" if title else "**")
        return ["", heading, "", *inner, ""]
    if name == "exercise-end":
        return []
    if name == "solution":
        if edition == "student":
            return []
        return ["", "<details><summary><b>Solution</b> (click to show)</summary>", "", *inner, "", "</details>", ""]
    if name == "solution-start":
        if edition == "student":
            state["in_solution"] = True
            return []
        return ["", "**Solution** (the code cells below, up to *end of solution*):", "", *inner, ""]
    if name == "solution-end":
        return [] if edition == "student" else ["", "*(end of solution)*", ""]
    if name in ("math",):
        label = options.get("label", "")
        number = re.fullmatch(r"eq-(\d+)", str(label))
        tag = f"\\tag{{{number[1]}}}" if number else ""
        return ["", "$$", *body, tag, "$$", ""] if tag else ["", "$$", *body, "$$", ""]
    if name in ("code-block", "code", "sourcecode"):
        return ["", f"```{argument}", *body, "```", ""]
    if name in ("figure", "image"):
        alt = options.get("alt", "")
        caption = " ".join(inner).strip()
        return ["", f"![{alt or caption}]({argument})", "", f"*{caption}*" if caption else "", ""]
    if name in _ADMONITIONS or name in ("dropdown", "margin", "sidebar", "epigraph", "topic", "proof:proof"):
        label = _ADMONITIONS.get(name) or title or name.capitalize()
        if name == "admonition" or (title and name not in _ADMONITIONS):
            label = title or label
        quoted = [f"> {line}" if line else ">" for line in inner]
        return ["", f"> **{label}**", ">", *quoted, ""]
    if name.startswith("glue"):
        return [f"*(see the HTML book for the figure {argument})*"] if name != "glue:math" else []
    return ["", *( [f"**{title}**", ""] if title else []), *inner, ""]


# ======================================================= notebook editions
def _tags(cell) -> list[str]:
    return list(cell.get("metadata", {}).get("tags", []))


def _clean_metadata(notebook) -> None:
    notebook.metadata.pop("jupytext", None)
    notebook.metadata.pop("notebook_downloads", None)
    notebook.metadata["kernelspec"] = {"display_name": "Python 3", "language": "python", "name": "python3"}
    notebook.metadata["language_info"] = {"name": "python", "pygments_lexer": "ipython3"}


def make_edition(notebook, edition: str, wheel: str, version: str, title: str = ""):
    """The teacher or student notebook made from a chapter read by jupytext.

    Parameters
    ----------
    notebook : nbformat.NotebookNode
        The chapter, as ``jupytext.read("book/05-rotations.md")`` returns it.
    edition : {"teacher", "student"}
        Teachers get everything; students get no solutions.
    wheel, version : str
        The address of quatbook's wheel (:func:`wheel_url`) and its version: the setup cell
        installs it when the kernel does not have that version.

    Returns
    -------
    nbformat.NotebookNode
        A new notebook with no outputs; the input is not changed.
    """
    if edition not in EDITIONS:
        raise ValueError(f"the edition is 'teacher' or 'student', not {edition!r}.")
    source = copy.deepcopy(notebook)
    cells = []
    state = {"in_solution": False}
    for cell in source.cells:
        tags = _tags(cell)
        if "book-only" in tags:
            continue
        if cell.cell_type == "markdown":
            cell.source = myst_to_markdown(cell.source, edition, state)
            if cell.source.strip():
                cells.append(cell)
            continue
        if state["in_solution"] and edition == "student":
            continue
        if "solution" in tags and edition == "student":
            continue
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
        cells.append(cell)
    setup = nbformat.v4.new_code_cell(setup_source(wheel, version), metadata={"tags": [SETUP_TAG]})
    if edition == "student":
        note = (
            f"*Student notebook{': ' + title if title else ''}.* The solutions are not in this notebook. In each "
            "exercise, replace the `...` in `answer = ...  # your answer here` with your answer and run the cell: "
            "`check(...)` tells you whether it is right, and if not, why."
        )
    else:
        note = (
            f"*Teacher notebook{': ' + title if title else ''}.* Everything is here, the solutions included; "
            "hand out the student notebook of the same chapter, which has no solutions."
        )
    source.cells = [setup, nbformat.v4.new_markdown_cell(note), *cells]
    _clean_metadata(source)
    source.nbformat, source.nbformat_minor = 4, 5
    for n, cell in enumerate(source.cells):  # cell ids that stay the same from one build to the next
        cell["id"] = f"{edition}-{n:03d}"
    return source


def _title(notebook) -> str:
    for cell in notebook.cells:
        if cell.cell_type == "markdown":
            heading = re.search(r"^#\s+(.+)$", cell.source, re.M)
            if heading:
                return heading[1].strip()
    return ""


def chapter_title(source: Path | str) -> str:
    """The first level-1 heading of a chapter (its title), or its file name if it has none."""
    return _title(jupytext.read(Path(source))) or Path(source).stem


_INCLUDE = re.compile(r"^```\{include\}\s*(?P<path>\S+)\s*\n```\s*$", re.MULTILINE)


def expand_includes(text: str, folder: Path) -> str:
    """Replace each MyST ``{include}`` directive by the file it names, as the HTML book does."""
    return _INCLUDE.sub(lambda m: (folder / m["path"]).read_text(encoding="utf-8").strip("\n"), text)


def write_notebooks(source: Path | str, out_dir: Path | str, wheel: str, version: str,
                    editions: tuple[str, ...] = EDITIONS) -> list[Path]:
    """Write ``<chapter>-teacher.ipynb`` and ``<chapter>-student.ipynb`` (or only the ``editions``
    given) for one chapter; return their paths."""
    source, out_dir = Path(source), Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    chapter = jupytext.reads(expand_includes(source.read_text(encoding="utf-8"), source.parent), fmt="md:myst")
    title = _title(chapter)
    written = []
    for edition in editions:
        path = out_dir / notebook_name(source, edition)
        nbformat.write(make_edition(chapter, edition, wheel, version, title), path)
        written.append(path)
    return written


def build_all(root: Path | str = ".", out_dir: Path | str | None = None, only: list[str] | None = None) -> list[Path]:
    """Write both notebooks for every notebook chapter in ``_toc.yml`` (or those whose name contains one of ``only``)."""
    root = find_book_root(root)
    out_dir = Path(out_dir) if out_dir else root / "_build" / "notebooks"
    wheel, version = published_wheel(root)
    written = []
    for source in toc_sources(root):
        if not is_notebook_source(source):
            continue
        if only and not any(o in source.stem for o in only):
            continue
        written += write_notebooks(source, out_dir, wheel, version)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python book/_ext/notebook_editions.py",
        description="Write teacher (.ipynb with solutions) and student (.ipynb without) notebooks for every chapter in _toc.yml.",
    )
    parser.add_argument("chapters", nargs="*", help="only chapters whose file name contains one of these, e.g. 05 slerp")
    parser.add_argument("--book", default=".", help="the book's root folder, where _toc.yml is (default: here or above)")
    parser.add_argument("--out", default=None, help="where to write the notebooks (default: <book>/_build/notebooks)")
    args = parser.parse_args(argv)
    try:
        written = build_all(args.book, args.out, args.chapters or None)
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    for path in written:
        print(path)
    print(f"{len(written)} notebooks written.", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
