"""Opening a chapter in JupyterLab (or Notebook 7) and saving it leaves the file as it was.

The chapters are MyST Markdown notebooks that Jupytext opens in JupyterLab. When JupyterLab saves
one (autosave does, every two minutes), Jupytext writes the text again: with the repository's
``jupytext.toml`` it writes no version stamps, and the chapters are kept in the form Jupytext writes
(a blank line after a code cell's options, its YAML as Jupytext dumps it), under the kernel's name
as ipykernel gives it. So a class that opens the chapters leaves no diff behind, and the book's
execution cache does not run them again.

Each test saves a copy through Jupytext's own contents manager, the one JupyterLab uses, with the
kernel JupyterLab records on saving, ipykernel's ``python3``.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from jupytext import TextFileContentsManager

REPO = Path(__file__).resolve().parents[1]
#: Every MyST Markdown notebook of the book (a kernelspec in its front matter), the teacher's guide too.
CHAPTERS = [p for p in sorted((REPO / "book").glob("*.md")) if "kernelspec:" in p.read_text(encoding="utf-8").split("\n---", 1)[0]]
#: What JupyterLab writes into a notebook's metadata when it saves it with ipykernel's default kernel.
IPYKERNEL = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}


def save_as_jupyterlab_does(root: Path, relative: str) -> None:
    manager = TextFileContentsManager(root_dir=str(root))
    model = manager.get(relative, content=True, type="notebook")
    model["content"]["metadata"]["kernelspec"] = dict(IPYKERNEL)
    manager.save(model, relative)


@pytest.fixture
def copy_of_the_book(tmp_path):
    shutil.copy(REPO / "jupytext.toml", tmp_path / "jupytext.toml")
    (tmp_path / "book").mkdir()
    for chapter in CHAPTERS:
        shutil.copy(chapter, tmp_path / "book" / chapter.name)
    return tmp_path


@pytest.mark.parametrize("chapter", CHAPTERS, ids=lambda p: p.stem)
def test_saving_a_chapter_in_jupyterlab_leaves_it_byte_identical(chapter, copy_of_the_book):
    save_as_jupyterlab_does(copy_of_the_book, f"book/{chapter.name}")
    saved = (copy_of_the_book / "book" / chapter.name).read_bytes()
    assert saved == chapter.read_bytes(), (
        f"saving {chapter.name} in JupyterLab would rewrite it: save it once through Jupytext "
        "(tests/test_jupytext_round_trip.py: save_as_jupyterlab_does) and commit the result")


def test_without_the_config_a_save_would_stamp_jupytexts_version(copy_of_the_book):
    """The check can fail: the same save without jupytext.toml adds the version lines to the header."""
    (copy_of_the_book / "jupytext.toml").unlink()
    save_as_jupyterlab_does(copy_of_the_book, f"book/{CHAPTERS[0].name}")
    assert "jupytext_version:" in (copy_of_the_book / "book" / CHAPTERS[0].name).read_text(encoding="utf-8")
