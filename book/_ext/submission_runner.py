"""Run one student's notebook and report its answers as data: the only code that meets a submission's.

The grader (``grading_sandbox.py``) starts this script inside the sandbox, with one argument, a
job file (JSON): the notebook, the names of its answers, the time a cell may take and the limits.
The script

1. gives up root, if it has it (the sandbox's files are then read-only to it), and sets the limits
   on memory, processes, file size and CPU time, so that they bind the kernel it starts;
2. runs every cell from the top with nbclient in a python3 kernel, going on after a cell that
   raises, interrupting a cell that runs past its time, and keeping at most a set amount of output;
3. runs one more cell, :func:`answer_data.answers_as_data`, which writes the answers as JSON;
4. prints one line, ``RESULT_MARK`` and the result as JSON: how the run went, the answers' data,
   each failing cell's error, and the executed notebook.

Nothing here decides right or wrong: the grader does that, in a process the student's code never
ran in, from the data alone.
"""

from __future__ import annotations

import json
import os
import resource
import sys

RESULT_MARK = "\x1eQUATBOOK-RESULT "
ANSWERS_MARK = "\x1eQUATBOOK-ANSWERS "
NOBODY = 65534


def give_up_root() -> None:
    """As root (a sandbox that bubblewrap made without a user namespace), become nobody."""
    if os.geteuid() == 0:
        os.setgroups([])
        os.setresgid(NOBODY, NOBODY, NOBODY)
        os.setresuid(NOBODY, NOBODY, NOBODY)


def set_limits(limits: dict) -> None:
    """Memory (address space), processes and threads, the size of a file written, CPU seconds."""
    for name, value in (("RLIMIT_AS", limits["memory_mb"] << 20), ("RLIMIT_NPROC", limits["processes"]),
                        ("RLIMIT_FSIZE", limits["file_mb"] << 20), ("RLIMIT_CPU", limits["cpu_seconds"])):
        resource.setrlimit(getattr(resource, name), (value, value))


def run(job: dict) -> dict:
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import DeadKernelError

    try:
        notebook = nbformat.read(job["notebook"], as_version=4)
    except Exception as error:  # noqa: BLE001 - any unreadable file is a row, not a crash
        return {"status": "unreadable", "reason": f"the file is not a notebook that Jupyter reads ({type(error).__name__}: "
                                                  f"{str(error)[:200]})"}
    notebook.cells = [cell for cell in notebook.cells if cell.get("cell_type") in ("code", "markdown", "raw")]
    names = job["names"]
    collect = nbformat.v4.new_code_cell(
        f"{job['encoder']}\nimport json as _json\n"
        f"print({ANSWERS_MARK!r} + _json.dumps(answers_as_data(globals(), {names!r})))")
    notebook.cells.append(collect)
    budget = {"left": job["limits"]["output_mb"] << 20, "cut": set()}
    current = {"cell": None}

    class Client(NotebookClient):
        def output(self, outs, msg, display_id, cell_index):
            if cell_index == len(notebook.cells) - 1 or msg["msg_type"] == "error":  # the answers, and errors: kept
                return super().output(outs, msg, display_id, cell_index)
            size = len(json.dumps(msg.get("content", {})))
            if size <= budget["left"]:
                budget["left"] -= size
                return super().output(outs, msg, display_id, cell_index)
            if budget["left"] > 0 and msg["msg_type"] == "stream":  # the start of a message too large to keep whole
                msg["content"]["text"] = msg["content"]["text"][: budget["left"]]
                super().output(outs, msg, display_id, cell_index)
            budget["left"] = 0
            if cell_index not in budget["cut"]:
                budget["cut"].add(cell_index)
                outs.append(nbformat.v4.new_output("stream", name="stderr",
                                                   text="[the grader kept no more output of this notebook]\n"))
            return None

    seconds = job["cell_timeout"]
    stuck = []

    def after_cell(cell, cell_index, execute_reply):
        """Note a cell's error in its outputs when the output itself was not kept (a cell stopped by the
        time limit gets a reply that nbclient makes up; a flood of output can outrun its error)."""
        content = (execute_reply or {}).get("content", {})
        if content.get("status") != "error":
            return
        if content.get("ename") == "CellTimeout":
            stuck.append(cell_index)
        elif any(out.get("output_type") == "error" for out in cell.get("outputs", [])):
            return
        cell.setdefault("outputs", []).append(nbformat.v4.new_output(
            "error", ename=str(content.get("ename")), evalue=str(content.get("evalue"))[:500], traceback=[]))

    client = Client(
        notebook, timeout=seconds, interrupt_on_timeout=True, allow_errors=True, kernel_name="python3",
        error_on_timeout={"ename": "CellTimeout", "evalue": f"the cell ran for more than {seconds} s and was interrupted",
                          "traceback": []},
        resources={"metadata": {"path": os.getcwd()}}, record_timing=False,
        on_cell_start=lambda cell, cell_index: current.update(cell=cell_index), on_cell_executed=after_cell)
    status, reason = "ran", ""
    try:
        client.execute()
    except DeadKernelError:
        number = current["cell"]
        status = "kernel died"
        reason = ("the kernel died while grading read the answers" if number == len(notebook.cells) - 1 else
                  f"the kernel died in code cell {_code_cell_number(notebook, number)} (os._exit, exit(), "
                  "a crash, or the memory or process limit); no answer could be read")
    except Exception as error:  # noqa: BLE001 - the run must end in a result
        status, reason = "error", f"{type(error).__name__}: {str(error)[:300]}"
    answers_cell = notebook.cells.pop()
    answers = {}
    if status == "ran":
        text = "".join(out.get("text", "") for out in answers_cell.get("outputs", []) if out.get("name") == "stdout")
        lines = [line for line in text.split("\n") if line.startswith(ANSWERS_MARK)]
        if lines:
            answers = json.loads(lines[-1][len(ANSWERS_MARK):])
        else:
            errors = [out for out in answers_cell.get("outputs", []) if out.get("output_type") == "error"]
            if stuck and stuck[-1] == len(notebook.cells):  # the answers' own cell waited behind a stuck one
                status = "timed out"
                reason = (f"code cell {_code_cell_number(notebook, stuck[0])} ran past {seconds} s and did not stop "
                          "when interrupted; no answer could be read")
            else:
                status = "error"
                reason = "the answers could not be read" + (
                    f" ({errors[0].get('ename')}: {str(errors[0].get('evalue'))[:200]})" if errors else "")
    failing = []  # one entry per failing cell: its time limit if it ran past it, else its first error
    for i, cell in enumerate(notebook.cells):
        errors = [out for out in cell.get("outputs", []) if out.get("output_type") == "error"]
        if cell.cell_type == "code" and errors:
            first = next((out for out in errors if out.get("ename") == "CellTimeout"), errors[0])
            said = str(first.get("evalue") or "")[:200]
            failing.append({"cell": _code_cell_number(notebook, i), "error": f"{first.get('ename')}: {said}" if said
                            else str(first.get("ename"))})
    return {"status": status, "reason": reason, "answers": answers, "failing_cells": failing,
            "notebook": notebook}


def _code_cell_number(notebook, index) -> int | None:
    """The 1-based number of cell ``index`` among the notebook's code cells."""
    if index is None:
        return None
    return sum(1 for cell in notebook.cells[: index + 1] if cell.cell_type == "code")


def main() -> None:
    with open(sys.argv[1], encoding="utf-8") as handle:
        job = json.load(handle)
    report = os.dup(1)  # the result goes here; the kernel's own stdout and stderr go nowhere
    quiet = os.open(os.devnull, os.O_WRONLY)
    os.dup2(quiet, 1)
    os.dup2(quiet, 2)
    if job.get("give_up_root"):
        give_up_root()
    set_limits(job["limits"])
    try:
        result = run(job)
    except MemoryError:
        result = {"status": "error", "reason": "the grader ran out of memory reading this notebook's output"}
    except Exception as error:  # noqa: BLE001 - a notebook that breaks nbclient or nbformat is a row with a reason
        result = {"status": "error", "reason": f"the notebook could not be run ({type(error).__name__}: {str(error)[:300]})"}
    os.write(report, (RESULT_MARK + json.dumps(result, default=str) + "\n").encode())


if __name__ == "__main__":
    main()
