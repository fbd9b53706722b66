"""How long the grader takes for a class: chapter 5's assignment, N honest submissions, each isolation.

Prints the seconds for the whole grade command and per submission, for bubblewrap (a sandbox per
submission) and for the throwaway venv (no sandbox), as a teacher would run it. Everything is made
in a temporary folder: the assignment (``otter assign``, about 20 s, not counted) and the
submissions, which are copies of the student notebook with right answers.

    python3 benchmarks/grading_time.py            # 10 submissions, both isolations: about 3 minutes
    python3 benchmarks/grading_time.py -n 3 --isolation bubblewrap
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "book" / "_ext"), str(Path(__file__).parent)]
from _machine import header  # noqa: E402

RIGHT = {"answer_rotations_1": "[sp.sqrt(2)/2, 0, sp.sqrt(2)/2, 0]", "answer_rotations_2": "[0, 1, 0]",
         "answer_rotations_4": "from_axis_angle([0, 1, 0], np.pi / 2) * from_axis_angle([1, 0, 0], np.pi / 2)"}


def submissions(student: Path, folder: Path, count: int) -> list[Path]:
    notebook = nbformat.read(student, as_version=4)
    for cell in notebook.cells:
        for name, answer in RIGHT.items():
            cell.source = cell.source.replace(f"{name} = ...", f"{name} = {answer}")
    folder.mkdir()
    paths = [folder / f"s{number:03d}_05-rotations.ipynb" for number in range(count)]
    for path in paths:
        nbformat.write(notebook, path)
    return paths


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("-n", type=int, default=10, help="submissions (default 10)")
    parser.add_argument("--isolation", action="append", choices=("bubblewrap", "venv"),
                        help="one isolation (default: both)")
    args = parser.parse_args(argv)
    print(header("Grading a class: chapter 5, honest submissions"))
    tool = [sys.executable, str(ROOT / "book" / "_ext" / "otter_assignments.py")]
    with tempfile.TemporaryDirectory() as scratch:
        scratch = Path(scratch)
        subprocess.run(tool + ["assign", "book/05-rotations.md", "--out", str(scratch / "assignments")],
                       cwd=ROOT, check=True, capture_output=True)
        student = scratch / "assignments" / "05-rotations" / "dist" / "student" / "05-rotations.ipynb"
        paths = submissions(student, scratch / "submissions", args.n)
        print(f"{'isolation':<12} {'submissions':>11} {'seconds':>9} {'per submission':>15}")
        for isolation in args.isolation or ("bubblewrap", "venv"):
            start = time.perf_counter()
            done = subprocess.run(tool + ["grade", "05-rotations", *map(str, paths), "--out", str(scratch / "assignments"),
                                          "--csv", str(scratch / f"{isolation}.csv"), "--isolation", isolation],
                                  cwd=ROOT, capture_output=True, text=True)
            seconds = time.perf_counter() - start
            if done.returncode != 0 or f"{args.n} rows; 0 submission(s) could not be graded" not in done.stdout:
                raise SystemExit(f"grading failed:\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}")
            print(f"{isolation:<12} {args.n:>11} {seconds:>9.1f} {seconds / args.n:>15.2f}")


if __name__ == "__main__":
    main()
