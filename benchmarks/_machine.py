"""What the benchmarks ran on: date, CPU, load, library versions (printed at the top of each report)."""

from __future__ import annotations

import datetime
import os
import platform


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as info:
            for line in info:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def load_average() -> str:
    try:
        one, five, fifteen = os.getloadavg()
    except OSError:
        return "unknown"
    return f"{one:.2f}, {five:.2f}, {fifteen:.2f} (1, 5, 15 min)"


def blas() -> str:
    import numpy as np

    try:
        config = np.show_config(mode="dicts")
        info = config["Build Dependencies"]["blas"]
        return f"{info.get('name', '?')} {info.get('version', '')}".strip()
    except Exception:  # older numpy: no dict mode
        return "unknown BLAS"


def header(title: str, extra: dict | None = None) -> str:
    """A few lines saying when, where and with what a benchmark ran."""
    import numpy as np

    lines = [
        f"# {title}",
        f"date (UTC)   : {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M}",
        f"machine      : {os.cpu_count()} cores, {cpu_model()}, {platform.machine()}",
        f"load average : {load_average()}",
        f"python       : {platform.python_version()}",
        f"numpy        : {np.__version__} ({blas()})",
    ]
    for key, value in (extra or {}).items():
        lines.append(f"{key:<13}: {value}")
    return "\n".join(lines)
