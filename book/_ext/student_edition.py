"""The student edition of the HTML book: the same chapters without the solutions.

As a Sphinx extension (listed in ``_config.yml``) it adds the config value
``quatbook_edition``: ``"teacher"`` (the default, the book as it is) or ``"student"``.
In the student edition

* every solution is left out: the ``{solution}`` blocks and everything between
  ``{solution-start}`` and ``{solution-end}`` (text and code cells alike), and code
  cells tagged ``solution``; so are the notes for the teacher (anything with the class
  ``teacher-only``, e.g. ``:class: tip dropdown teacher-only``). The search index is
  built without them. What is written for students alone (the class ``student-only``, e.g. a
  ``:::{div} student-only``) is in this edition and left out of the teacher's;
* the pages' MyST sources (``_sources/``, which hold the solutions) are not copied;
* :mod:`notebook_downloads` offers and writes the student notebook only.

Run as a script at the book's root, it builds that edition next to the teacher's::

    python book/_ext/student_edition.py      # or: make book (builds both)

It writes a copy of ``_config.yml`` with ``quatbook_edition: student`` and of
``_toc.yml`` without the teacher's guide into ``_build/student/``, and runs
``jupyter-book build`` with them into ``_build/student/_build/html``. The chapters are
not executed again (the teacher build's execution cache is shared), and the figures'
posters are copied from the teacher build when it has them.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import yaml
from docutils import nodes
from sphinx.application import Sphinx

EDITIONS = ("teacher", "student")
STUDENT_FOLDER = Path("_build") / "student"
TEACHER_ONLY_PAGES = ("book/teachers-guide",)   # pages the student edition leaves out of the book


def _is_solution(node: nodes.Node) -> bool:
    name = type(node).__name__
    classes = node.get("classes", []) if isinstance(node, nodes.Element) else []
    return (name in ("solution_node", "solution_start_node", "solution_end_node") or "teacher-only" in classes
            or (isinstance(node, nodes.container) and "tag_solution" in classes))


def _is_for_students_only(node: nodes.Node) -> bool:
    return isinstance(node, nodes.Element) and "student-only" in node.get("classes", [])


def remove_solutions(app: Sphinx, doctree: nodes.document) -> None:
    """doctree-read: in the student edition, take every solution and note for the teacher out of the page;
    in the teacher edition, what is written for the student edition alone (the class ``student-only``)."""
    unwanted = _is_solution if app.config.quatbook_edition == "student" else _is_for_students_only
    for node in list(doctree.findall(unwanted)):
        node.parent.remove(node)


def check_edition(app: Sphinx, config) -> None:
    """config-inited: a known edition; the student edition copies no sources (they hold the solutions)."""
    if config.quatbook_edition not in EDITIONS:
        raise ValueError(f"quatbook_edition is 'teacher' or 'student', not {config.quatbook_edition!r}.")
    if config.quatbook_edition == "student":
        config.html_copy_source = False
        config.html_show_sourcelink = False


def setup(app: Sphinx) -> dict:
    app.add_config_value("quatbook_edition", "teacher", "env", types=[str])
    app.connect("config-inited", check_edition)
    app.connect("doctree-read", remove_solutions)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}


# ============================================================= building it
def _without_pages(entry, pages: tuple[str, ...]):
    """A _toc.yml entry (dict or list) with the given pages (and their subtrees) taken out."""
    if isinstance(entry, list):
        return [_without_pages(e, pages) for e in entry if not (isinstance(e, dict) and e.get("file") in pages)]
    if isinstance(entry, dict):
        return {k: _without_pages(v, pages) if k in ("parts", "chapters", "sections") else v for k, v in entry.items()}
    return entry


def student_config(root: Path) -> tuple[dict, dict]:
    """The student edition's ``_config.yml`` and ``_toc.yml``, made from the teacher's."""
    config = yaml.safe_load((root / "_config.yml").read_text(encoding="utf-8"))
    # Jupyter Book reads the paths in a config file relative to that file: make them absolute.
    sphinx = config.setdefault("sphinx", {})
    sphinx["local_extensions"] = {name: str(root / path) for name, path in (sphinx.get("local_extensions") or {}).items()}
    settings = sphinx.setdefault("config", {})
    for key in ("html_static_path", "templates_path"):
        if key in settings:
            settings[key] = [str(root / path) for path in settings[key]]
    if (config.get("html") or {}).get("favicon"):
        config["html"]["favicon"] = str(root / config["html"]["favicon"])
    settings["quatbook_edition"] = "student"
    config["title"] = f"{config.get('title', 'The book')} (student edition)"
    config.setdefault("execute", {})["cache"] = str(root / "_build" / ".jupyter_cache")  # the teacher build's
    toc = _without_pages(yaml.safe_load((root / "_toc.yml").read_text(encoding="utf-8")), TEACHER_ONLY_PAGES)
    return config, toc


def build(root: Path | str = ".") -> int:
    """Build the student edition into ``<root>/_build/student/_build/html``; return jupyter-book's exit code."""
    root = Path(root).resolve()
    folder = root / STUDENT_FOLDER
    folder.mkdir(parents=True, exist_ok=True)
    config, toc = student_config(root)
    (folder / "_config.yml").write_text(yaml.safe_dump(config, sort_keys=False, allow_unicode=True), encoding="utf-8")
    (folder / "_toc.yml").write_text(yaml.safe_dump(toc, sort_keys=False, allow_unicode=True), encoding="utf-8")
    posters = root / "_build" / "html" / "_images" / "posters"
    if posters.is_dir():  # the same figures: the teacher build's pictures of them
        shutil.copytree(posters, folder / "_build" / "html" / "_images" / "posters", dirs_exist_ok=True)
    command = ["jupyter-book", "build", str(root), "--config", str(folder / "_config.yml"),
               "--toc", str(folder / "_toc.yml"), "--path-output", str(folder), "-W", "-n", "--keep-going"]
    return subprocess.run(command, cwd=root).returncode


if __name__ == "__main__":
    sys.exit(build(Path(__file__).resolve().parents[2]))
