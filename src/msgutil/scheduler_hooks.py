"""What the workflow's onstart, onsuccess and onerror hooks do to Snakemake's scheduler."""

from __future__ import annotations

import _thread
import contextlib
import signal
import threading


def handle_sigterm_off_main_thread(scheduler) -> None:
    """Let SIGTERM stop the run whatever the main thread is doing (for the onstart hook).

    Snakemake's SIGTERM handler, ``JobScheduler.exit_gracefully`` (finish the running jobs,
    start no new one), takes the scheduler's lock. Python runs signal handlers in the main
    thread, and the main thread holds that lock while it selects jobs (the ILP solve, a
    CBC subprocess) and while it records finished ones, so a SIGTERM arriving then waited
    forever for a lock its own thread held: a run ignored SIGTERM (py-spy:
    ``exit_gracefully`` above ``run_selector`` and the CBC solve). This handler calls
    ``scheduler.exit_gracefully`` in a new thread, which waits for the lock until the main
    thread releases it. ``_thread.start_new_thread`` takes no lock the interrupted main
    thread could hold (``threading.Thread.start`` does). Off the main thread, where no
    handler can be installed (Snakemake's is not either), it does nothing."""
    stop = scheduler.exit_gracefully

    def handler(signum, frame):
        _thread.start_new_thread(stop, ())

    with contextlib.suppress(ValueError):  # not the main thread, as in JobScheduler.__init__
        signal.signal(signal.SIGTERM, handler)


def cancel_scheduler_timers() -> None:
    """Cancel Snakemake's pending scheduler timers (for the onsuccess and onerror hooks).

    The scheduler starts a 1 s ``threading.Timer`` (its job-rate re-evaluation) in each
    round that starts a job, and Python waits for every live Timer at exit, so a run
    ended about a second after its last job (the round of the ``all`` job). When the
    hooks run, the scheduler has returned and the timers have nothing left to wake."""
    for thread in threading.enumerate():
        if isinstance(thread, threading.Timer):
            thread.cancel()
