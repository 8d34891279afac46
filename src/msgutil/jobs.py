"""What every pipeline job does around its work: log capture and pinned BLAS threads.

A failing job's traceback lands in its log as well as on the console.
"""

from __future__ import annotations

import traceback
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from pathlib import Path

from threadpoolctl import threadpool_limits


@contextmanager
def job(log_path, blas_threads: int = 1):
    """stdout and stderr go to the job's log; BLAS uses blas_threads threads."""
    Path(log_path).parent.mkdir(parents=True, exist_ok=True)
    with open(log_path, "w") as log, redirect_stdout(log), redirect_stderr(log):
        try:
            with threadpool_limits(blas_threads):
                yield
        except BaseException:
            traceback.print_exc()
            raise
