"""Sphinx extension: a teacher and a student notebook for every chapter, and links to both.

At build time, for every page whose source is a MyST Markdown notebook, it
writes ``notebooks/<chapter>-teacher.ipynb`` and ``notebooks/<chapter>-student.ipynb``
into the built site (with :mod:`notebook_editions`, the same code as
``make notebooks``), and quatbook's wheel into ``python/``, where the notebooks'
setup cell installs it from (``html.baseurl`` in ``_config.yml`` is the site's
address). Each chapter page gets

* a box under its title with two plain download links (``<a download>``);
* the same two entries in the theme's download menu (in place of the theme's
  executed ``.ipynb``, which would be a third, different notebook);
* launch buttons that open the notebook itself: Colab and JupyterHub (through
  nbgitpuller's ``git-pull`` link) open the built notebook from the branch the site
  is published on (``notebook_downloads_site_branch``, default ``gh-pages``, where
  ``ghp-import`` puts it), because neither opens a MyST ``.md`` as a notebook.
  Binder builds its environment from the source branch, so it keeps the theme's
  link to the ``.md`` (JupyterLab with jupytext: right-click → Open With → Notebook).

Nothing here fetches anything: the links are relative links to files of the site.

Config values (in ``_config.yml`` under ``sphinx: config:``):

``notebook_downloads_launch``
    ``"student"`` (default) or ``"teacher"``: which notebook Colab and JupyterHub open.
``notebook_downloads_site_branch``
    The branch that holds the built site, default ``"gh-pages"``.
"""

from __future__ import annotations

import html
from pathlib import Path
from urllib.parse import urlencode

from sphinx.application import Sphinx
from sphinx.util import logging

import notebook_editions as notebooks

LOGGER = logging.getLogger(__name__)
FOLDER = "notebooks"


def _chapter_source(app: Sphinx, pagename: str) -> Path | None:
    """The MyST notebook behind a page, or None for pages that are not notebooks."""
    if pagename not in app.env.all_docs:
        return None
    source = Path(app.env.doc2path(pagename))
    if source.suffix != ".md" or "kernelspec" not in app.env.metadata.get(pagename, {}):
        return None
    return source if notebooks.is_notebook_source(source) else None


def _is_student_edition(app: Sphinx) -> bool:
    return getattr(app.config, "quatbook_edition", "teacher") == "student"   # student_edition.py


def _editions(app: Sphinx) -> tuple[str, ...]:
    """The notebooks this edition of the book offers: both, or only the student's."""
    return ("student",) if _is_student_edition(app) else notebooks.EDITIONS


def _links(pathto, source: Path, editions: tuple[str, ...]) -> dict[str, str]:
    return {edition: pathto(f"{FOLDER}/{notebooks.notebook_name(source, edition)}", 1) for edition in editions}


_WHAT = {"teacher": "with the solutions", "student": "exercises with feedback, no solutions"}


def _box(links: dict[str, str]) -> str:
    offered = " · ".join(
        f'<a class="reference download notebook-download-{edition}" href="{html.escape(url, quote=True)}" download>'
        f"{edition} notebook</a> ({_WHAT[edition]})"
        for edition, url in links.items()
    )
    runs = "They run" if len(links) > 1 else "It runs"
    return (
        '<div class="notebook-downloads admonition tip"><p>'
        f"<strong>Run this chapter as a notebook:</strong> {offered}. {runs} in JupyterLab, Jupyter Notebook "
        "and Colab; the first cell installs <code>quatbook</code> when it is missing.</p></div>"
    )


def add_download_links(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    """html-page-context: the box under the title, the download menu entries, and the Colab link."""
    source = _chapter_source(app, pagename)
    if source is None:  # no notebook for this page: nothing to launch either (Colab cannot open .md)
        buttons = context.get("header_buttons")
        if isinstance(buttons, list):
            buttons[:] = [g for g in buttons if g.get("label") != "launch-buttons"]
        return
    if "body" not in context:
        return
    links = _links(context["pathto"], source, _editions(app))
    body = context["body"]
    at = body.find("</h1>")
    context["body"] = body[: at + 5] + _box(links) + body[at + 5:] if at >= 0 else _box(links) + body

    for group in context.get("header_buttons", []):
        if group.get("label") == "download-buttons":
            replaced = {"download-notebook-button"}
            if _is_student_edition(app):  # it copies no sources (they hold the solutions)
                replaced.add("download-source-button")
            kept = [b for b in group["buttons"] if b.get("label") not in replaced]
            ours = [
                {
                    "type": "link",
                    "url": links[edition],
                    "text": f"{edition.capitalize()} .ipynb",
                    "tooltip": f"Download the {edition} notebook" + (" (with solutions)" if edition == "teacher" else " (no solutions)"),
                    "icon": "fas fa-code",
                    "label": f"download-{edition}-notebook-button",
                }
                for edition in links
            ]
            group["buttons"] = ours + kept
        if group.get("label") == "launch-buttons":
            repo_url = app.config.html_theme_options.get("repository_url", "")  # repository.url in _config.yml
            owner_repo = repo_url.rstrip("/").split("github.com/")[-1]
            edition = "student" if _is_student_edition(app) else app.config.notebook_downloads_launch
            name = notebooks.notebook_name(source, edition)
            site_branch = app.config.notebook_downloads_site_branch
            launch = app.config.html_theme_options.get("launch_buttons", {})
            ui = {"classic": "tree", "jupyterlab": "lab/tree"}.get(launch.get("notebook_interface", "classic"), "tree")
            for button in group["buttons"]:
                if button.get("text") == "Colab" and "github.com" in repo_url:
                    colab = button["url"].split("/github/")[0]
                    button["url"] = f"{colab}/github/{owner_repo}/blob/{site_branch}/{FOLDER}/{name}"
                    button["tooltip"] = f"Open the {edition} notebook in Colab"
                if button.get("text") == "JupyterHub":
                    hub = button["url"].split("/hub/user-redirect/")[0]
                    query = urlencode(
                        {"repo": repo_url, "branch": site_branch, "urlpath": f"{ui}/{owner_repo.split('/')[-1]}/{FOLDER}/{name}"},
                        safe="/",
                    )
                    button["url"] = f"{hub}/hub/user-redirect/git-pull?{query}"
                    button["tooltip"] = f"Open the {edition} notebook on your JupyterHub"


def write_notebooks(app: Sphinx, exception) -> None:
    """build-finished: write both notebooks of every chapter page into <outdir>/notebooks."""
    if exception is not None or app.builder.format != "html":
        return
    wheel, version = notebooks.published_wheel(app.srcdir)
    out = Path(app.outdir) / FOLDER
    written = set()
    for pagename in sorted(app.env.found_docs):
        source = _chapter_source(app, pagename)
        if source is not None:
            written.update(notebooks.write_notebooks(source, out, wheel, version, _editions(app)))
    for stale in set(out.glob("*.ipynb")) - written:  # a page that is no longer a notebook
        stale.unlink()
    LOGGER.info(f"notebook_downloads: wrote {len(written)} notebooks to {out}")


def publish_wheel(app: Sphinx, exception) -> None:
    """build-finished: quatbook's wheel into <outdir>/python, rebuilt only when its sources changed."""
    if exception is not None or app.builder.format != "html":
        return
    root, out = Path(app.srcdir), Path(app.outdir) / notebooks.WHEEL_FOLDER
    wheel = out / notebooks.wheel_name(notebooks.book_version(root))
    stamp = Path(app.doctreedir) / "quatbook-wheel.digest"
    digest = notebooks.wheel_digest(root)
    if wheel.is_file() and stamp.is_file() and stamp.read_text() == digest:
        return
    notebooks.build_wheel(root, out)
    stamp.write_text(digest)
    LOGGER.info(f"notebook_downloads: built {wheel.relative_to(app.outdir)}")


def setup(app: Sphinx) -> dict:
    app.add_config_value("notebook_downloads_launch", "student", "html", types=[str])
    app.add_config_value("notebook_downloads_site_branch", "gh-pages", "html", types=[str])
    app.connect("html-page-context", add_download_links, priority=600)  # after the theme's buttons (501)
    app.connect("build-finished", write_notebooks)
    app.connect("build-finished", publish_wheel)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
