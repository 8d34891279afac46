"""Section ``machine``: CPU model, cores, library versions, BLAS, date, load average."""

from __future__ import annotations

import datetime as _dt
import os
import platform
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_info


def machine_info() -> dict:
    import scipy

    cpu = None
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    versions = {"numpy": np.__version__, "scipy": scipy.__version__, "python": platform.python_version()}
    for mod in ("sklearn", "threadpoolctl", "snakemake"):
        try:
            versions[mod] = __import__(mod).__version__
        except Exception:  # noqa: BLE001 - optional
            versions[mod] = None
    try:
        affinity = len(os.sched_getaffinity(0))
    except AttributeError:
        affinity = None
    mem = None
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                mem = int(line.split()[1]) / 1024 / 1024
    except OSError:
        pass
    return {
        "cpu_model": cpu, "cores": os.cpu_count(), "cores_available": affinity, "memory_gb": mem,
        "platform": platform.platform(), "versions": versions,
        "blas": [{k: d.get(k) for k in ("internal_api", "version", "num_threads", "threading_layer",
                                        "architecture", "filepath")} for d in threadpool_info()],
        "date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "loadavg_start": list(os.getloadavg()),
    }
