"""The GitHub Actions workflow (``.github/workflows/book.yml``) that builds both editions, runs
the tests and publishes the teacher edition to GitHub Pages.

It is checked with GitHub's own workflow parser (npm ``@actions/workflow-parser``, from
github.com/actions/languageservices, pinned in ``tests/package.json``): the workflow schema,
every ``${{ expression }}`` and the jobs' ``needs``. actionlint would check more (shell scripts,
action inputs), but its Python package downloads its binary from GitHub at install time, which
this project's machines cannot reach. The parser proves the file is a valid workflow, not that
a run on GitHub succeeds; the steps it runs are the README's commands, which CI runs here.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
WORKFLOW = REPO / ".github" / "workflows" / "book.yml"
CHECKER = REPO / "tests" / "check_workflows.mjs"


def _check(*files: Path) -> tuple[int, list[dict]]:
    if shutil.which("node") is None or not (REPO / "tests" / "node_modules" / "@actions" / "workflow-parser").is_dir():
        pytest.fail("the workflow parser is missing: `npm ci --prefix tests` (make test does it).")
    done = subprocess.run(["node", str(CHECKER), *map(str, files)], capture_output=True, text=True, cwd=REPO)
    results = [json.loads(line) for line in done.stdout.splitlines() if line.startswith("{")]
    assert len(results) == len(files), done.stderr
    return done.returncode, results


@pytest.mark.book
def test_the_workflow_is_valid_for_githubs_own_parser():
    code, [result] = _check(WORKFLOW)
    assert (code, result["errors"]) == (0, [])
    assert result["jobs"] == ["build", "test", "deploy"]


@pytest.mark.book
@pytest.mark.parametrize("change, expected", [
    (("runs-on: ubuntu-latest", "runs-onn: ubuntu-latest"), "Required property is missing: runs-on"),
    (("steps.deployment.outputs.page_url }}", "steps.deployment.outputs.page_url( }}"), "Unexpected symbol"),
    (("needs: [build, test]", "needs: [build, tests]"), "unknown job 'tests'"),
    (("timeout-minutes: 60", "timeout-minutes: sixty"), "Unexpected value 'sixty'"),
], ids=["misspelt key", "broken expression", "unknown job", "wrong type"])
def test_the_parser_catches_a_broken_workflow(tmp_path, change, expected):
    old, new = change
    text = WORKFLOW.read_text(encoding="utf-8")
    assert old in text
    broken = tmp_path / "book.yml"
    broken.write_text(text.replace(old, new), encoding="utf-8")
    code, [result] = _check(broken)
    assert code == 1 and any(expected in error for error in result["errors"]), result["errors"]


def test_the_workflow_runs_the_readmes_commands_and_publishes_the_teacher_edition():
    workflow = yaml.safe_load(WORKFLOW.read_text(encoding="utf-8"))
    jobs = workflow["jobs"]
    runs = {name: [step.get("run") for step in job.get("steps", [])] for name, job in jobs.items()}
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    assert "make book" in runs["build"] and "make test" in runs["test"]
    assert "make book" in readme and "make test" in readme
    uploads = {step["uses"].split("@")[0]: step["with"]["path"] for step in jobs["build"]["steps"] if "path" in step.get("with", {})}
    assert uploads["actions/upload-pages-artifact"] == "_build/html"  # the teacher edition goes to Pages
    student = [s for s in jobs["build"]["steps"] if s.get("with", {}).get("name") == "student-edition"]
    assert student and student[0]["with"]["path"] == "_build/student/_build/html"
    assert jobs["deploy"]["needs"] == ["build", "test"]
    assert jobs["deploy"]["permissions"] == {"pages": "write", "id-token": "write"}
    assert jobs["deploy"]["steps"][0]["uses"].startswith("actions/deploy-pages@")


def test_the_test_job_tests_the_build_jobs_editions_without_building_them_again():
    """CI builds each edition once: the test job downloads the build job's _build and points the tests at it."""
    jobs = yaml.safe_load(WORKFLOW.read_text(encoding="utf-8"))["jobs"]
    test = jobs["test"]
    assert "build" in test["needs"]
    uploads = {step["with"]["name"]: step["with"]["path"].split() for step in jobs["build"]["steps"]
               if step.get("uses", "").startswith("actions/upload-artifact@")}
    [download] = [step for step in test["steps"] if step.get("uses", "").startswith("actions/download-artifact@")]
    assert sorted(uploads[download["with"]["name"]]) == ["_build/html", "_build/student/_build/html"]
    assert download["with"]["path"] == "_build"  # the artifact keeps the paths below _build, their common folder
    steps = [step.get("run") for step in test["steps"]]
    [make_test] = [step for step in test["steps"] if step.get("run") == "make test"]
    assert make_test["env"]["QUATBOOK_HTML"] == "_build/html"  # used as it is (tests/browser_support.py)
    assert steps.index("make test") > test["steps"].index(download) and "make book" not in steps

