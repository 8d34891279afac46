"""The workflow's scheduler hooks (msgutil.scheduler_hooks) against Snakemake's own code.

The SIGTERM tests run in a subprocess, so that a deadlock ends in a timeout and no signal
handler leaks into pytest. They drive Snakemake's real ``JobScheduler.exit_gracefully``
on a stand-in holding only what it touches (the lock, the open-jobs semaphore, the kill
flag).
"""

import subprocess
import sys
import textwrap
import threading

import pytest

from msgutil.scheduler_hooks import cancel_scheduler_timers

SIGTERM_WHILE_LOCKED = textwrap.dedent(
    """
    import os, signal, sys, threading, time, types
    from snakemake.scheduling.job_scheduler import JobScheduler
    from msgutil.scheduler_hooks import handle_sigterm_off_main_thread

    scheduler = types.SimpleNamespace(
        _lock=threading.Lock(), _open_jobs=threading.Semaphore(0), _user_kill=None
    )
    scheduler.exit_gracefully = JobScheduler.exit_gracefully.__get__(scheduler)
    if sys.argv[1] == "workflow":
        handle_sigterm_off_main_thread(scheduler)
    else:  # Snakemake's own installation (JobScheduler.__init__)
        signal.signal(signal.SIGTERM, scheduler.exit_gracefully)
    with scheduler._lock:  # as while the scheduler selects jobs
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(0.2)  # the handler runs here, in the main thread
        print("locked", scheduler._user_kill, flush=True)
    assert scheduler._open_jobs.acquire(timeout=10), "the scheduler was never woken"
    print("woken", scheduler._user_kill, flush=True)
    """
)


def sigterm_while_locked(handler: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", SIGTERM_WHILE_LOCKED, handler], capture_output=True, text=True, timeout=30
    )


def test_sigterm_while_the_main_thread_holds_the_scheduler_lock_stops_gracefully():
    result = sigterm_while_locked("workflow")
    assert result.returncode == 0, result.stderr
    # the graceful stop waits for the lock, then wakes the scheduler's loop
    assert result.stdout.splitlines() == ["locked None", "woken graceful"]


def test_snakemakes_own_handler_deadlocks_there():
    """The control: the situation above is the defect, so the test above can fail. If this
    starts failing, Snakemake's handler no longer deadlocks and the hook may go."""
    with pytest.raises(subprocess.TimeoutExpired):
        subprocess.run(
            [sys.executable, "-c", SIGTERM_WHILE_LOCKED, "snakemake"], capture_output=True, timeout=5
        )


def test_cancel_scheduler_timers_cancels_timers_and_nothing_else():
    fired, release = threading.Event(), threading.Event()
    timer = threading.Timer(30, fired.set)
    other = threading.Thread(target=release.wait)
    timer.start()
    other.start()
    cancel_scheduler_timers()
    timer.join(timeout=5)
    assert not timer.is_alive() and not fired.is_set()
    assert other.is_alive()
    release.set()
    other.join()
