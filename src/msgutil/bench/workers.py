"""Sections ``rss`` and ``blas``: subprocess workers (``python -m msgutil.bench --worker``), peak resident memory and BLAS threads."""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from threadpoolctl import threadpool_info, threadpool_limits

from msgutil.config import DEFAULT_CONFIG
from msgutil.bench.setup import BLAS_ENV, BLAS_METHOD, load_setup, run_fast


def _worker_spec(args_ns, method: str, threads: int, repeats: int, barrier: bool) -> dict:
    return {
        "tiny": bool(args_ns.tiny), "config": list(args_ns.config or [DEFAULT_CONFIG]), "field": args_ns.field,
        "gp": args_ns.gp, "thresholds": args_ns.thresholds, "method": method, "threads": threads,
        "repeats": repeats, "barrier": barrier,
    }


def _ru_maxrss_mb() -> float:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # KiB on Linux


def _rss_mb() -> float:
    """Peak RSS of this process's own address space (VmHWM), MB.

    Not ru_maxrss: on Linux execve carries the parent's high-water mark over
    into the child's ru_maxrss (subprocess forks with vfork/posix_spawn), so a
    worker spawned by a large parent would report the parent's peak.
    """
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return _ru_maxrss_mb()


def worker(spec: dict) -> dict:
    """Run one cell `repeats` times in this process with `threads` BLAS threads (a subprocess)."""
    setup = load_setup(spec["tiny"], spec["config"], spec["field"], spec["gp"], spec["thresholds"])
    baseline = _rss_mb()
    with threadpool_limits(spec["threads"]):
        blas = [{k: d.get(k) for k in ("internal_api", "num_threads")} for d in threadpool_info()]
        if spec["barrier"]:
            print("ready", flush=True)
            sys.stdin.readline()
        t0 = time.perf_counter()
        times = [run_fast(setup, spec["method"])[0] for _ in range(spec["repeats"])]
        total = time.perf_counter() - t0
    return {"times_s": times, "median_s": statistics.median(times), "total_s": total, "blas": blas,
            "peak_rss_mb": _rss_mb(), "baseline_rss_mb": baseline, "ru_maxrss_mb": _ru_maxrss_mb(),
            "pid": os.getpid()}


def _worker_env() -> dict:
    env = {k: v for k, v in os.environ.items() if k not in BLAS_ENV}
    return env


def _spawn(spec: dict, prefix=()) -> subprocess.Popen:
    return subprocess.Popen(
        [*prefix, sys.executable, "-m", "msgutil.bench", "--worker", json.dumps(spec)],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_worker_env(),
    )


def _finish(proc: subprocess.Popen) -> dict:
    out, err = proc.communicate()
    if proc.returncode != 0:
        raise RuntimeError(f"bench worker failed ({proc.returncode}): {err.strip()[-2000:]}")
    return json.loads(out.strip().splitlines()[-1])


def run_workers(specs: list[dict]) -> tuple[float, list[dict]]:
    """Start the workers, release them together, return (wall seconds from release to last exit, results)."""
    procs = [_spawn(s) for s in specs]
    if all(s["barrier"] for s in specs):
        for p in procs:
            line = p.stdout.readline()
            if line.strip() != "ready":
                raise RuntimeError(f"bench worker did not start: {line!r} {p.stderr.read()[-2000:]}")
        t0 = time.perf_counter()
        for p in procs:
            p.stdin.write("go\n")
            p.stdin.flush()
    else:
        t0 = time.perf_counter()
    results = [_finish(p) for p in procs]
    return time.perf_counter() - t0, results


def _time_maxrss_mb(spec: dict) -> float | None:
    """Peak RSS of a worker as /usr/bin/time reports it (its own fork, so no inherited mark), MB."""
    gnu_time = Path("/usr/bin/time")
    if not gnu_time.exists():
        return None
    proc = _spawn(spec, prefix=(str(gnu_time), "-f", "MSGUTIL_MAXRSS_KB=%M"))
    out, err = proc.communicate()
    for line in err.splitlines():
        if line.startswith("MSGUTIL_MAXRSS_KB="):
            return int(line.split("=", 1)[1]) / 1024.0
    return None


def bench_rss(args_ns, log) -> dict:
    spec = _worker_spec(args_ns, BLAS_METHOD, 1, 1, False)
    wall, (res,) = run_workers([spec])
    timed = _time_maxrss_mb(spec)
    log(f"  rss: peak {res['peak_rss_mb']:.0f} MB (after setup {res['baseline_rss_mb']:.0f} MB; "
        f"/usr/bin/time {'n/a' if timed is None else f'{timed:.0f} MB'})")
    return {
        "method": BLAS_METHOD, "peak_rss_mb": res["peak_rss_mb"], "baseline_rss_mb": res["baseline_rss_mb"],
        "usr_bin_time_maxrss_mb": timed, "ru_maxrss_self_mb": res["ru_maxrss_mb"],
        "mission_s": res["median_s"],
        "how": "fresh subprocess (python -m msgutil.bench --worker): setup + one default cell; peak = VmHWM of "
               "/proc/self/status at the end, baseline = VmHWM after imports and loading the inputs; cross-checked "
               "by a second run under /usr/bin/time -f %M. ru_maxrss_self_mb is shown only as a caveat: Linux "
               "carries the parent's high-water mark into an exec'd child's ru_maxrss (and RUSAGE_CHILDREN is the "
               "max over all children), so it is not used.",
    }


def bench_blas(args_ns, repeats: int, log) -> dict:
    alone, parallel = {}, {}
    for threads in (1, 2):
        wall, (res,) = run_workers([_worker_spec(args_ns, BLAS_METHOD, threads, repeats, True)])
        alone[str(threads)] = {"median_s": res["median_s"], "times_s": res["times_s"], "blas": res["blas"]}
        log(f"  blas alone    {threads} thread(s): median {res['median_s']:.3f} s")
    for threads in (1, 2):
        wall, results = run_workers([_worker_spec(args_ns, BLAS_METHOD, threads, repeats, True) for _ in range(2)])
        parallel[str(threads)] = {
            "wall_s": wall,
            "per_process_median_s": [r["median_s"] for r in results],
            "per_process_total_s": [r["total_s"] for r in results],
            "blas": results[0]["blas"],
        }
        log(f"  blas 2 procs x {threads} thread(s): wall {wall:.2f} s, per-cell medians "
            + ", ".join(f"{r['median_s']:.3f}" for r in results))
    return {
        "method": BLAS_METHOD, "repeats_per_process": repeats, "alone": alone, "parallel_2_processes": parallel,
        "cores": os.cpu_count(),
        "how": "fresh subprocesses, threadpoolctl limit inside each, BLAS env vars removed; processes released "
               "together after setup; wall_s = release to last exit (repeats cells each)",
    }
