"""The workflow's scheduler hooks (msgutil.scheduler_hooks) against Snakemake's own code.

The SIGTERM tests run in a subprocess, so that a deadlock ends in a timeout and no signal
handler leaks into pytest. The first ones drive Snakemake's real
``JobScheduler.exit_gracefully`` on a stand-in holding only what it touches (the lock,
the open-jobs semaphore, the kill flag); the Snakemake ones run a real scheduler whose
first round holds its lock for seconds.
"""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

from msgutil.scheduler_hooks import cancel_scheduler_timers, handle_sigterm_off_main_thread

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
        print("signalling", flush=True)
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(0.2)  # the handler runs here, in the main thread
        print("locked", scheduler._user_kill, flush=True)
    assert scheduler._open_jobs.acquire(timeout=10), "the scheduler was never woken"
    print("woken", scheduler._user_kill, flush=True)
    """
)

# Six jobs; the scheduler's first round (before any job starts) holds its lock for 3 s, and
# a file says when, so that the test's SIGTERM lands while the lock is held.
HOLDING_SNAKEFILE = textwrap.dedent(
    """
    import time
    from pathlib import Path

    from msgutil.scheduler_hooks import handle_sigterm_off_main_thread


    onstart:
        if config["hook"]:
            handle_sigterm_off_main_thread(workflow.scheduler)
        finish_jobs = workflow.scheduler._finish_jobs

        def finish_jobs_holding_the_lock():
            if not Path("holding").exists():
                Path("holding").touch()
                time.sleep(3)
            finish_jobs()

        workflow.scheduler._finish_jobs = finish_jobs_holding_the_lock


    rule all:
        input:
            expand("out/{i}.txt", i=range(6)),


    rule one:
        output:
            "out/{i}.txt",
        shell:
            "touch {output}"
    """
)


def sigterm_while_locked(handler: str, timeout_s: float = 30) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", SIGTERM_WHILE_LOCKED, handler], capture_output=True, text=True, timeout=timeout_s
    )


def test_sigterm_while_the_main_thread_holds_the_scheduler_lock_stops_gracefully():
    result = sigterm_while_locked("workflow")
    assert result.returncode == 0, result.stderr
    # the graceful stop waits for the lock, then wakes the scheduler's loop
    assert result.stdout.splitlines() == ["signalling", "locked None", "woken graceful"]


def test_snakemakes_own_handler_deadlocks_there():
    """The control: the situation above is the defect, so the test above can fail. If this
    starts failing, Snakemake's handler no longer deadlocks and the hook may go."""
    with pytest.raises(subprocess.TimeoutExpired) as timeout:
        sigterm_while_locked("snakemake", timeout_s=5)
    # signalled, then stuck in the handler (a timeout's output is bytes, whatever text=)
    assert timeout.value.stdout == b"signalling\n"


def test_installing_off_the_main_thread_does_nothing():
    before = signal.getsignal(signal.SIGTERM)
    errors = []

    def install():
        try:
            handle_sigterm_off_main_thread(object())
        except AttributeError as err:  # object() has no exit_gracefully: looked up at once
            errors.append(err)
        handle_sigterm_off_main_thread(type("Scheduler", (), {"exit_gracefully": lambda self: None})())

    thread = threading.Thread(target=install)
    thread.start()
    thread.join()
    assert len(errors) == 1 and signal.getsignal(signal.SIGTERM) is before


def run_holding(tmp_path, hook: bool, wait_s: float) -> tuple[int | None, str]:
    """Run HOLDING_SNAKEFILE, SIGTERM it while its scheduler holds the lock, and wait up to
    ``wait_s``: (exit code or None if it still runs, its output)."""
    (tmp_path / "Snakefile").write_text(HOLDING_SNAKEFILE)
    log = open(tmp_path / "log.txt", "w")
    proc = subprocess.Popen(
        ["snakemake", "--cores", "1", "--config", f"hook={hook}"],
        cwd=tmp_path, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
    )
    try:
        deadline = time.monotonic() + 60
        while not (tmp_path / "holding").exists() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert (tmp_path / "holding").exists(), (tmp_path / "log.txt").read_text()
        proc.send_signal(signal.SIGTERM)
        try:
            code = proc.wait(timeout=wait_s)
        except subprocess.TimeoutExpired:
            code = None
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        log.close()
    return code, (tmp_path / "log.txt").read_text()


@pytest.mark.pipeline
def test_a_workflows_onstart_hook_makes_sigterm_stop_a_locked_scheduler(tmp_path):
    code, log = run_holding(tmp_path, hook=True, wait_s=30)
    assert code not in (None, 0), log
    assert "Will exit after finishing currently running jobs" in log
    # the round that held the lock may still start a job; no later round does
    assert len(list((tmp_path / "out").glob("*.txt"))) <= 1, log


@pytest.mark.pipeline
@pytest.mark.slow
def test_without_the_hook_the_same_run_hangs(tmp_path):
    """The control of the test above, in a real Snakemake run."""
    code, log = run_holding(tmp_path, hook=False, wait_s=10)
    assert code is None, log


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
