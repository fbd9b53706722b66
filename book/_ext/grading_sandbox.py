"""Where a submission runs: a bubblewrap sandbox, or (without bubblewrap) a throwaway venv that is watched.

With **bubblewrap** (Debian and Ubuntu: ``apt install bubblewrap``), each submission runs in its
own sandbox (:func:`bubblewrap_command`):

* it sees the system's programs and libraries, this Python and its packages, read-only, and the
  answer-free edition of quatbook (no checker, no exercise's data), read-only;
* it does not see the teacher's files: the book, the checkers, the other submissions, the home folder;
* it has no network, a private ``/tmp``, and one writable folder of its own, a small tmpfs that
  vanishes with it;
* it runs as nobody, with limits on memory, processes, file size, CPU time and output
  (:class:`Limits`), and is killed with everything it started when it runs past its time.

The book's checkers then mark the answers (``answer_checker.py``) in a second sandbox of the same
kind (:func:`checker_command`), which sees the checkers, read-only, and nothing of the submission
but its answers' data.

**Without bubblewrap** (macOS, or a system without it), the submission runs in a throwaway venv
that sees this Python's packages and the answer-free quatbook, with the same limits on memory,
processes, file size and time, but with the teacher's permissions: it can read and write what the
teacher can. The grader fingerprints its own files (:func:`fingerprint`) before and after each
submission, and stops with a clear message when they change. Reading cannot be detected.
"""

from __future__ import annotations

import compileall
import hashlib
import importlib.util
import json
import os
import shutil
import signal
import site
import stat
import subprocess
import sys
import tempfile
import zipfile
from dataclasses import asdict, dataclass
from pathlib import Path

import submission_runner

HERE = Path(__file__).resolve().parent
RUNNER = HERE / "submission_runner.py"
CHECKER = HERE / "answer_checker.py"
#: The checkers' process, for one submission: its memory, its CPU seconds, and the grader's clock on it.
CHECKER_LIMITS = {"memory_mb": 2048, "cpu_seconds": 60}
CHECKER_TIMEOUT = 120
ISOLATIONS = ("auto", "bubblewrap", "venv")


@dataclass
class Limits:
    """What one submission may use. Each can be changed on the grade command's line."""

    cell_timeout: int = 60      #: seconds a cell may run before it is interrupted
    timeout: int = 600          #: seconds the whole submission may take (kernel start included)
    memory_mb: int = 2048       #: address space of each process
    processes: int = 256        #: processes and threads
    file_mb: int = 64           #: the largest file it may write
    output_mb: int = 16         #: output kept from its cells (the rest is cut, with a note)
    disk_mb: int = 256          #: its writable folder (bubblewrap only)

    def for_runner(self) -> dict:
        return {**asdict(self), "cpu_seconds": self.timeout}


class GraderFilesChanged(RuntimeError):
    """A submission changed the grader's own files (only possible without bubblewrap)."""


@dataclass
class Run:
    """How one submission's run went: ``status`` (``ran``, ``kernel died``, ``timed out``, ``unreadable``,
    ``sandbox refused``, ``error``), a ``reason``, the answers' data and the executed notebook."""

    status: str
    reason: str = ""
    answers: dict | None = None
    failing_cells: list | None = None
    notebook: dict | None = None


# --------------------------------------------------------------------------- the answer-free quatbook
def answer_free_site(root: Path, scratch: Path) -> Path:
    """A folder holding the answer-free edition of quatbook (its wheel, unpacked), to put on sys.path."""
    from notebook_editions import build_wheel
    wheel = build_wheel(root, scratch / "wheel", answer_free=True)
    folder = scratch / "site"
    with zipfile.ZipFile(wheel) as unpacked:
        unpacked.extractall(folder)
    compileall.compile_dir(folder, quiet=1)  # once here: the sandboxes cannot write it, and nothing else may
    return folder


def teachers_quatbook() -> Path | None:
    """The folder of the quatbook that this Python imports (with the checkers), if any."""
    spec = importlib.util.find_spec("quatbook")
    return Path(spec.origin).resolve().parent if spec and spec.origin else None


# --------------------------------------------------------------------------------------- bubblewrap
def _python_folders() -> list[Path]:
    """What this Python needs to run: its prefixes (its standard library) and its site-packages folders.
    Not the other folders on sys.path: an editable quatbook's ``src``, the book's tooling."""
    folders = {Path(p).resolve() for p in (sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix)}
    folders |= {Path(p).resolve() for p in site.getsitepackages() if Path(p).is_dir()}
    return sorted(f for f in folders if not any(f != g and f.is_relative_to(g) for g in folders))


def _folders_leading_to(folder: Path, made: set) -> list[str]:
    """bwrap options that make the folders above ``folder`` readable by nobody (bwrap makes them 0700)."""
    options = []
    for parent in reversed(folder.parents[:-1]):
        if parent not in made:
            made.add(parent)
            options += ["--perms", "0755", "--dir", str(parent)]
    return options


#: What the sandboxes see of /etc: what Python, the dynamic linker and Jupyter read; not the machine's settings.
ETC = ("alternatives", "ld.so.cache", "ld.so.conf", "ld.so.conf.d", "localtime", "passwd", "group", "nsswitch.conf",
       "hosts", "fonts", "ssl", "mime.types")


def _sandbox(hide_checkers: bool) -> list[str]:
    """bwrap's options for what every sandbox of the grader has: no network, a private /tmp, nobody
    without capabilities, and read-only: the system's programs and libraries, a few files of /etc, and
    this Python with its packages (with quatbook's checkers hidden if ``hide_checkers``)."""
    bound = [Path(p) for p in ("/usr", "/opt") if Path(p).is_dir()]
    command = ["bwrap", "--unshare-ipc", "--unshare-pid", "--unshare-net", "--unshare-uts", "--unshare-cgroup-try",
               "--die-with-parent", "--new-session"]
    if os.geteuid() != 0:  # a user namespace, in which the submission is nobody, without capabilities
        command += ["--unshare-user", "--uid", str(submission_runner.NOBODY), "--gid", str(submission_runner.NOBODY),
                    "--cap-drop", "ALL"]
    # as root, no user namespace: the runner becomes nobody itself (then no process limit would bind root)
    for folder in bound:
        command += ["--ro-bind", str(folder), str(folder)]
    for name in ETC:
        command += ["--ro-bind-try", f"/etc/{name}", f"/etc/{name}"]
    for link in ("bin", "lib", "lib64", "sbin"):
        target = Path("/", link)
        if target.is_symlink():
            command += ["--symlink", os.readlink(target), str(target)]
        elif target.is_dir():
            command += ["--ro-bind", str(target), str(target)]
    command += ["--proc", "/proc", "--dev", "/dev", "--perms", "01777", "--tmpfs", "/tmp"]  # before a venv in /tmp
    made: set = {Path("/tmp")}
    for folder in _python_folders():
        if not any(folder.is_relative_to(b) for b in bound):
            command += _folders_leading_to(folder, made) + ["--ro-bind", str(folder), str(folder)]
    for given in {Path(p).absolute() for p in (sys.prefix, sys.exec_prefix)}:  # a venv reached through a link
        if given.resolve() != given and not any(given.is_relative_to(b) for b in bound):
            command += _folders_leading_to(given, made) + ["--ro-bind", str(given.resolve()), str(given)]
    checkers = teachers_quatbook()
    if checkers is not None and hide_checkers and any(checkers.is_relative_to(f) for f in _python_folders() + bound):
        command += ["--tmpfs", str(checkers)]  # the checkers' own quatbook, hidden even where its folder is bound
    if checkers is not None and not hide_checkers and not any(checkers.is_relative_to(f) for f in _python_folders() + bound):
        command += _folders_leading_to(checkers.parent, made) + ["--ro-bind", str(checkers.parent), str(checkers.parent)]
    return command + ["--perms", "0755", "--dir", "/grader"]


def bubblewrap_command(workdir: Path, job_file: Path, site_dir: Path, limits: Limits) -> list[str]:
    """The ``bwrap`` command line that runs the runner on ``job_file`` in a sandbox of its own: the
    answer-free quatbook, and one small writable folder, ``/submission``."""
    command = _sandbox(hide_checkers=True) + [
        "--ro-bind", str(site_dir), "/grader/site", "--ro-bind", str(RUNNER), "/grader/submission_runner.py",
        "--ro-bind", str(job_file), "/grader/job.json",
        "--perms", "0777", "--size", str(limits.disk_mb << 20), "--tmpfs", "/submission",
        "--ro-bind", str(workdir / "submission.ipynb"), "/submission/submission.ipynb",
        "--chdir", "/submission", "--remount-ro", "/", "--clearenv",
    ]
    for name, value in _environment("/grader/site", "/tmp").items():
        command += ["--setenv", name, value]
    return command + [sys.executable, "/grader/submission_runner.py", "/grader/job.json"]


def checker_command() -> list[str]:
    """The ``bwrap`` command line that runs ``answer_checker.py`` (reading its job on stdin) in a sandbox of
    its own: the book's checkers, read-only, and nothing writable but a private /tmp."""
    command = _sandbox(hide_checkers=False) + ["--ro-bind", str(HERE), "/grader/ext", "--chdir", "/tmp",
                                               "--remount-ro", "/", "--clearenv"]
    for name, value in _environment("", "/tmp").items():
        if name != "PYTHONPATH":
            command += ["--setenv", name, value]
    return command + [sys.executable, "/grader/ext/answer_checker.py"]


def _environment(site_dir: str, home: str) -> dict:
    path = os.pathsep.join([str(Path(sys.executable).parent), "/usr/local/bin", "/usr/bin", "/bin"])
    return {"PATH": path, "HOME": home, "PYTHONPATH": site_dir, "PYTHONNOUSERSITE": "1", "MPLBACKEND": "Agg",
            "MPLCONFIGDIR": f"{home}/matplotlib", "JUPYTER_DATA_DIR": f"{home}/jupyter", "IPYTHONDIR": f"{home}/ipython",
            "JUPYTER_RUNTIME_DIR": f"{home}/jupyter-runtime", "JUPYTER_CONFIG_DIR": f"{home}/jupyter-config",
            "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "LANG": "C.UTF-8",
            "PYDEVD_DISABLE_FILE_VALIDATION": "1", "PYTHONDONTWRITEBYTECODE": "1"}


def bubblewrap_works() -> str | None:
    """None if bubblewrap can make this grader's sandbox here, else why not (for the plain message)."""
    if shutil.which("bwrap") is None:
        return "bubblewrap (bwrap) is not installed"
    with tempfile.TemporaryDirectory() as scratch:
        scratch = Path(scratch)
        (scratch / "submission.ipynb").write_text("{}")
        (scratch / "job.json").write_text("{}")
        command = bubblewrap_command(scratch, scratch / "job.json", scratch, Limits())
        command = command[: command.index(sys.executable)] + [sys.executable, "-c", "import numpy"]
        try:
            done = subprocess.run(command, capture_output=True, text=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired) as error:
            return f"bubblewrap could not start ({error})"
    return None if done.returncode == 0 else f"bubblewrap refused: {done.stderr.strip()[-300:]}"


# ------------------------------------------------------------------------------ the throwaway venv
def throwaway_venv(scratch: Path, site_dir: Path) -> Path:
    """A venv without pip whose Python sees the answer-free quatbook, then this Python's packages; its python."""
    folder = scratch / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(folder)], check=True, capture_output=True)
    python = folder / "bin" / "python"
    packages = subprocess.run([str(python), "-c", "import site; print(site.getsitepackages()[0])"],
                              capture_output=True, text=True, check=True).stdout.strip()
    ours = [p for p in site.getsitepackages() + [site.getusersitepackages()] if Path(p).is_dir()]
    Path(packages, "grader.pth").write_text("\n".join([str(site_dir), *ours]) + "\n", encoding="utf-8")
    return python


def fingerprint(paths: list[Path]) -> dict[str, str]:
    """Each file under ``paths``: a hash of its content (files up to 4 MB), else its size and time."""
    prints = {}
    for top in paths:
        files = [top] if top.is_file() else sorted(p for p in top.rglob("*") if p.is_file()) if top.is_dir() else []
        for path in files:
            stat = path.stat()
            prints[str(path)] = (hashlib.sha256(path.read_bytes()).hexdigest() if stat.st_size <= 4 << 20
                                 else f"{stat.st_size} {stat.st_mtime_ns}")
    return prints


def changed_files(before: dict, after: dict) -> list[str]:
    return sorted(p for p in set(before) | set(after) if before.get(p) != after.get(p))


# ------------------------------------------------------------------------------------- one submission
def run_submission(notebook: Path, names: list[str], limits: Limits, isolation: str, site_dir: Path,
                   python: Path | None = None) -> Run:
    """Run one submission in ``isolation`` (``bubblewrap`` or ``venv``: ``python`` is the venv's) and
    return how it went, with its answers as data. Never raises for anything the submission does."""
    with tempfile.TemporaryDirectory(prefix="submission-") as scratch:
        workdir = Path(scratch)
        if Path(notebook).is_symlink():  # it could point at any file the teacher can read
            return Run("unreadable", "the file is a symbolic link, which the grader does not follow: "
                                     "hand in the notebook itself")
        try:
            if not stat.S_ISREG(os.lstat(notebook).st_mode):  # a folder, a FIFO (which would block), a device
                return Run("unreadable", "this is not a file (a folder, a pipe or a device): hand in the notebook itself")
            with open(os.open(notebook, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK), "rb") as source, \
                    open(workdir / "submission.ipynb", "wb") as copy:
                shutil.copyfileobj(source, copy)
        except OSError as error:
            return Run("unreadable", f"the file could not be read ({error.strerror or error})")
        job = {"notebook": "submission.ipynb", "names": names, "cell_timeout": limits.cell_timeout,
               "limits": limits.for_runner(), "encoder": _encoder(), "give_up_root": isolation == "bubblewrap"}
        (workdir / "job.json").write_text(json.dumps(job), encoding="utf-8")
        if isolation == "bubblewrap":
            command, env, cwd = bubblewrap_command(workdir, workdir / "job.json", site_dir, limits), None, None
        else:
            home = workdir / "home"
            home.mkdir()
            command = [str(python), str(RUNNER), str(workdir / "job.json")]
            env, cwd = _environment(str(site_dir), str(home)), workdir
            env["PATH"] = os.pathsep.join([str(Path(python).parent), env["PATH"]])
        with open(workdir / "result.txt", "wb") as result, open(workdir / "errors.txt", "wb") as errors:
            process = subprocess.Popen(command, stdout=result, stderr=errors, stdin=subprocess.DEVNULL,
                                       env=env, cwd=cwd, start_new_session=True)
            try:
                code = process.wait(timeout=limits.timeout)
            except subprocess.TimeoutExpired:
                _kill(process)
                return Run("timed out", f"the notebook ran for more than {limits.timeout} s and was stopped; "
                                        "no answer could be read")
        return _result(workdir / "result.txt", workdir / "errors.txt", code, isolation)


def _encoder() -> str:
    from answer_data import ENCODER
    return ENCODER


def _kill(process: subprocess.Popen) -> None:
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    process.wait()


def _result(path: Path, errors: Path, code: int, isolation: str) -> Run:
    """The runner's last result line (a forged one is only data), or why there is none."""
    text = path.read_bytes()[-(64 << 20):].decode("utf-8", "replace")
    lines = [line for line in text.split("\n") if line.startswith(submission_runner.RESULT_MARK)]
    if not lines:
        said = errors.read_bytes()[-2000:].decode("utf-8", "replace").strip().split("\n")[-1][:300]
        if isolation == "bubblewrap" and said.startswith("bwrap:"):
            return Run("sandbox refused", f"bubblewrap did not start the notebook ({said})")
        return Run("error", f"the grader's runner stopped without a result (exit code {code}); "
                            "the submission may have exhausted its memory or processes")
    try:
        found = json.loads(lines[-1][len(submission_runner.RESULT_MARK):])
    except (ValueError, RecursionError, MemoryError):
        return Run("error", "the runner's result could not be read")
    if not isinstance(found, dict):
        return Run("error", "the runner's result could not be read")
    answers, failing = found.get("answers") or {}, found.get("failing_cells") or []
    if (found.get("status") not in ("ran", "kernel died", "timed out", "unreadable", "error")
            or not isinstance(answers, dict) or not all(isinstance(k, str) for k in answers)
            or not isinstance(failing, list) or not all(isinstance(f, dict) for f in failing)
            or not isinstance(found.get("notebook") or {}, dict)):
        return Run("error", "the runner's result could not be read")
    return Run(found["status"], str(found.get("reason", ""))[:500], answers, failing, found.get("notebook"))


# ------------------------------------------------------------------------------------- right or wrong
def check_answers(questions: list[dict], answers: dict, isolation: str, timeout: int = CHECKER_TIMEOUT) -> dict:
    """Run ``answer_checker.py`` on one submission's answers (in bubblewrap, with ``isolation``
    ``bubblewrap``) and return its verdicts: exercise id → (points, message). A question it did not
    reach before it was stopped (time, memory) has no verdict."""
    command = checker_command() if isolation == "bubblewrap" else [sys.executable, str(CHECKER)]
    job = json.dumps({"questions": questions, "answers": answers, "limits": CHECKER_LIMITS,
                      "give_up_root": command[0] == "bwrap"}).encode()
    with tempfile.TemporaryFile() as out:
        process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=out, stderr=subprocess.DEVNULL,
                                   start_new_session=True, env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
        try:
            process.communicate(job, timeout=timeout)
        except subprocess.TimeoutExpired:
            _kill(process)
        out.seek(0)
        lines = out.read(16 << 20).decode("utf-8", "replace").splitlines()
    most = {q["name"]: q["points"] for q in questions}
    verdicts = {}
    for line in lines:
        try:
            found = json.loads(line)
            name, points, message = found["name"], float(found["points"]), str(found["message"])[:2000]
        except (ValueError, TypeError, KeyError, RecursionError):
            continue
        if name in most and 0 <= points <= most[name]:
            verdicts[name] = (points, message)
    return verdicts
