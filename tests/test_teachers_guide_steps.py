"""The teacher's guide works as written: its shell steps, run on a fresh clone of the repository.

Each step is quoted from ``book/teachers-guide.md`` (the test fails if the guide no longer says it) and
run as a teacher would, in a shell at the clone's root, with a plain PATH. The clone borrows this
checkout's environment instead of installing its own (minutes, and the network): ``.venv`` and the
Node packages are links to this checkout's, and make's install stamp is set, so ``make`` installs
nothing. What this establishes: the commands run and make what the guide says they make, on the
committed files. It does not test a first install (``make install``, which CI runs) or the build
(``make book``, which the suite's build fixture runs); the local test of the site and the hub's
install line are held by tests/test_install_from_site.py (the setup cell's rule).
"""

from __future__ import annotations

import csv
import os
import shutil
import subprocess
from pathlib import Path

import nbformat
import pytest

pytestmark = [pytest.mark.book, pytest.mark.xdist_group("teachers-guide-steps")]

REPO = Path(__file__).resolve().parents[1]
GUIDE = (REPO / "book" / "teachers-guide.md").read_text(encoding="utf-8")
BORROWED = (".venv", "book/_ext/mathjax/node_modules", "book/_ext/trim_css/node_modules", "tests/node_modules")
OLD = "200001010000"  # the sources' time in the clone: older than the borrowed installs, so make keeps them


@pytest.fixture(scope="module")
def clone(tmp_path_factory) -> Path:
    """A fresh clone of this repository's committed files, with this checkout's installed environment."""
    folder = tmp_path_factory.mktemp("guide") / "book"
    subprocess.run(["git", "clone", "--quiet", "--no-hardlinks", str(REPO), str(folder)], check=True)
    for name in BORROWED:
        if (REPO / name).exists():
            (folder / name).symlink_to(REPO / name)
    for path in folder.rglob("package*.json"):
        if "node_modules" not in path.parts:
            subprocess.run(["touch", "-h", "-t", OLD, str(path)], check=True)
    for name in ("requirements.txt", "pyproject.toml"):
        subprocess.run(["touch", "-t", OLD, str(folder / name)], check=True)
    (folder / ".make").mkdir()
    (folder / ".make" / "installed").touch()
    return folder


def step(clone: Path, command: str, quoted: str | None = None) -> subprocess.CompletedProcess:
    """Run one of the guide's commands (it must appear in the guide as ``quoted``, or as itself)."""
    assert (quoted or command) in GUIDE, f"the guide no longer says: {quoted or command}"
    env = {"PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp"), "LANG": "C.UTF-8"}
    done = subprocess.run(["bash", "-c", command], cwd=clone, env=env, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, f"{command}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


def test_the_notebooks_for_a_class_are_made_as_the_guide_says(clone):
    step(clone, "make notebooks")
    step(clone, ".venv/bin/python book/_ext/notebook_editions.py --out handout/")
    for folder in (clone / "_build" / "notebooks", clone / "handout"):
        made = sorted(p.name for p in folder.rglob("*.ipynb"))
        assert "05-rotations-student.ipynb" in made and "05-rotations-teacher.ipynb" in made, made


def test_an_assignment_is_made_and_graded_as_the_guide_says(clone):
    step(clone, ".venv/bin/python book/_ext/otter_assignments.py assign book/05-rotations.md",
         quoted=".venv/bin/python book/_ext/otter_assignments.py assign [book/05-rotations.md ...]")
    step(clone, "make sandbox")
    student = clone / "_build" / "assignments" / "05-rotations" / "dist" / "student" / "05-rotations.ipynb"
    notebook = nbformat.read(student, as_version=4)
    for cell in notebook.cells:
        cell.source = cell.source.replace("answer_rotations_2 = ...", "answer_rotations_2 = [0, 1, 0]")
    (clone / "submissions").mkdir()
    nbformat.write(notebook, clone / "submissions" / "s1234_05-rotations.ipynb")
    done = step(clone, ".venv/bin/python book/_ext/otter_assignments.py grade 05-rotations submissions/*.ipynb "
                       "--csv grades.csv --reports reports/")
    assert "0 submission(s) could not be graded" in done.stdout
    with open(clone / "grades.csv", newline="", encoding="utf-8") as handle:
        (row,) = csv.DictReader(handle)
    assert (row["student"], row["status"], row["rotations-2"], row["total"], row["isolation"]) == (
        "s1234", "graded", "1", "1", "bubblewrap")
    assert {p.name for p in (clone / "reports").iterdir()} == {"s1234.txt", "s1234.html", "s1234-as-run.ipynb"}


def test_an_edition_is_published_to_a_gh_pages_branch_as_the_guide_says(clone, tmp_path):
    """ghp-import pushes to the clone's origin: here a bare repository made for the test, not GitHub."""
    origin = tmp_path / "origin.git"
    subprocess.run(["git", "init", "--quiet", "--bare", str(origin)], check=True)
    subprocess.run(["git", "remote", "set-url", "origin", str(origin)], cwd=clone, check=True)
    site = clone / "_build" / "student" / "_build" / "html"
    site.mkdir(parents=True, exist_ok=True)
    (site / "index.html").write_text("<!DOCTYPE html><title>the student edition</title>", encoding="utf-8")
    subprocess.run(["git", "config", "user.email", "teacher@example.org"], cwd=clone, check=True)
    subprocess.run(["git", "config", "user.name", "A teacher"], cwd=clone, check=True)
    step(clone, ".venv/bin/ghp-import -n -p -f _build/student/_build/html")
    published = subprocess.run(["git", "ls-tree", "--name-only", "gh-pages"], cwd=origin, capture_output=True, text=True)
    assert sorted(published.stdout.split()) == [".nojekyll", "index.html"], published.stderr
    shutil.rmtree(site)
