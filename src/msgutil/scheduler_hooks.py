"""What the workflow's onstart, onsuccess and onerror hooks do to Snakemake's scheduler."""

from __future__ import annotations

import threading


def cancel_scheduler_timers() -> None:
    """Cancel Snakemake's pending scheduler timers (for the onsuccess and onerror hooks).

    The scheduler starts a 1 s ``threading.Timer`` (its job-rate re-evaluation) in each
    round that starts a job, and Python waits for every live Timer at exit, so a run
    ended about a second after its last job (the round of the ``all`` job). When the
    hooks run, the scheduler has returned and the timers have nothing left to wake."""
    for thread in threading.enumerate():
        if isinstance(thread, threading.Timer):
            thread.cancel()
