"""What every pipeline job does around its work: log capture, pinned BLAS threads and
the job's own run time.

A failing job's traceback lands in its log as well as on the console. A job that
finishes writes its run time, measured inside the job (after the script's imports, so
without Python's start-up), to ``<log stem>.runtime.json`` beside its log; ``msgutil
bench`` (section ``dag``) reads these to compute a run's ideal. Logs are not outputs, so
no output changes. A stage that imports a heavy dependency inside a function (so that the
other jobs of its module skip it) has its script import that dependency first, so that
its import counts as start-up, not run time.
"""

from __future__ import annotations

import importlib.util
import json
import sys
import time
import traceback
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from pathlib import Path

from threadpoolctl import threadpool_limits


def lazy_import(*names: str) -> None:
    """Make each module (dotted name) load on its first attribute use rather than when it is
    imported (the standard library's ``importlib.util.LazyLoader``): a job that uses one
    stage of a module holding several does not pay for the others' imports at start-up.
    It stays lazy through ``from package import module``; ``from module import name`` loads
    it at once. Modules already imported are left alone."""
    for name in names:
        if name in sys.modules:
            continue
        spec = importlib.util.find_spec(name)
        loader = importlib.util.LazyLoader(spec.loader)
        spec.loader = loader
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        loader.exec_module(module)
        parent, _, child = name.rpartition(".")
        if parent:
            setattr(sys.modules[parent], child, module)


def runtime_path(log_path) -> Path:
    """Where a job with log ``log_path`` records its run time: ``<log stem>.runtime.json``."""
    log_path = Path(log_path)
    return log_path.with_name(f"{log_path.stem}.runtime.json")


@contextmanager
def job(log_path, blas_threads: int = 1):
    """stdout and stderr go to the job's log; BLAS uses blas_threads threads; on success the
    job's run time (wall clock inside this block) goes to ``runtime_path(log_path)``."""
    Path(log_path).parent.mkdir(parents=True, exist_ok=True)
    start_epoch, start = time.time(), time.perf_counter()
    with open(log_path, "w") as log, redirect_stdout(log), redirect_stderr(log):
        try:
            with threadpool_limits(blas_threads):
                yield
        except BaseException:
            traceback.print_exc()
            raise
    run_s = time.perf_counter() - start
    runtime_path(log_path).write_text(json.dumps({"start_epoch_s": start_epoch, "run_s": run_s}) + "\n")
