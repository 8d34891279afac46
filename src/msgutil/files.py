"""Atomic file writes, and the JSON and YAML the stages exchange.

Every stage writes to a temporary name and renames it into place: a job killed mid-write
(SIGTERM, SIGKILL, a full disk) therefore leaves either the old file or no file under
the final name, never a truncated one. The temporary name is
``.<name>.tmp-<pid><suffix>`` in the same directory (``os.replace`` is atomic only
within one file system) and keeps the final suffix, so writers that pick a format by
suffix (matplotlib, numpy, rasterio) write the right one. A temporary file a killed job
left behind is removed by the next write of the same file (one job writes a given output
at a time).
"""

from __future__ import annotations

import glob
import json
import os
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import yaml


@contextmanager
def atomic_path(path):
    """Yield a temporary Path beside ``path``; on success move it to ``path``, else delete it.

    Creates the parent directory. The caller writes the temporary file by any means.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    for stale in path.parent.glob(f".{glob.escape(path.name)}.tmp-*"):
        stale.unlink(missing_ok=True)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}{path.suffix}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_text(path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (UTF-8, newlines as given)."""
    with atomic_path(path) as tmp:
        with open(tmp, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)


def _plain(obj):
    """JSON/YAML-ready copy: numpy scalars and arrays become Python numbers and lists."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def write_json(obj, path) -> None:
    """Sorted-key, indented JSON (floats in shortest round-trip form)."""
    write_text(path, json.dumps(_plain(obj), indent=1, sort_keys=True, allow_nan=True) + "\n")


def read_json(path) -> dict:
    return json.loads(Path(path).read_text())


def write_yaml(obj, path) -> None:
    """Sorted-key YAML."""
    write_text(path, yaml.safe_dump(_plain(obj), sort_keys=True))


def read_yaml(path) -> dict:
    return yaml.safe_load(Path(path).read_text())
