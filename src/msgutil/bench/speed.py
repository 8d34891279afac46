"""Sections 1 and 2 of the report: ``fast`` (median wall time per method) and ``reference`` (the slow oracle on the same cells, speed-up, exact reproduction)."""

from __future__ import annotations

import math
import statistics

from msgutil.bench.setup import Setup, _outcome, run_fast, run_ref


def bench_fast(setup: Setup, methods, repeats: int, log) -> tuple[dict, dict]:
    """({'methods': {m: {...}}, ...}, {method: summary of the first run})."""
    out, summaries = {}, {}
    for method in methods:
        times = []
        for rep in range(repeats):
            seconds, result = run_fast(setup, method)
            times.append(seconds)
            if rep == 0:
                summaries[method] = result.summary
        out[method] = {
            "median_s": statistics.median(times),
            "min_s": min(times),
            "times_s": times,
            "attempted": summaries[method]["attempted"],
            "successful": summaries[method]["successful"],
        }
        log(f"  fast {method:<11} median {out[method]['median_s']:.3f} s over {repeats}")
    medians = [v["median_s"] for v in out.values()]
    return {
        "repeats": repeats,
        "methods": out,
        "median_over_methods_s": statistics.median(medians),
        "max_median_s": max(medians),
    }, summaries


def bench_reference(setup: Setup, methods, fast: dict, fast_summaries: dict, log) -> dict:
    out = {}
    for method in methods:
        log(f"  reference {method} (slow) ...")
        seconds, result = run_ref(setup, method)
        fast_median = fast["methods"][method]["median_s"]
        identical = _outcome(result.summary) == _outcome(fast_summaries[method])
        out[method] = {
            "seconds": seconds,
            "fast_median_s": fast_median,
            "speedup": seconds / fast_median if fast_median > 0 else math.inf,
            "identical": identical,
            "attempted": result.summary["attempted"],
            "successful": result.summary["successful"],
            "attempted_fast": fast_summaries[method]["attempted"],
            "successful_fast": fast_summaries[method]["successful"],
        }
        log(f"  reference {method:<11} {seconds:.1f} s, speed-up {out[method]['speedup']:.0f}x, identical {identical}")
    return {
        "methods": out,
        "identical": all(v["identical"] for v in out.values()),
        "speedup_min": min(v["speedup"] for v in out.values()),
        "compared": ["attempted", "successful", "paths"],
    }
