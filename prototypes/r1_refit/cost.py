"""Cost of one default Action cell (extrema, seed 0, no handshake, fitted hyperparameters)
under today's planning, R2 and R1, in one process on one machine.

python cost.py [--repeats 3] [--r1-cap 240]

today and R2: wall time of the whole cell (median of --repeats runs) and a pyinstrument
profile of one run. R1 (refit at every evaluation) is too slow for a whole cell, so:
(a) the cell is run under exact planning with today's hyperparameters while counting
every distinct model the objective evaluates (each one is a refit under R1) and its n;
(b) the refit (``RefitObjective.refitted``: fit_hyper + rebuilding the model) is timed on
a sample of those models' actual data; (c) the extrapolated R1 cost is the cell's own
cost plus the sum over all counted models of the refit time interpolated at their n;
(d) R1 is then run for real under pyinstrument until --r1-cap seconds to show where the
time goes and how far it gets. Writes out/cost.json and out/profile_*.txt.
"""

from __future__ import annotations

import argparse
import json
import platform
import signal
import statistics
import subprocess
import time

import common  # first: pins BLAS to one thread before numpy loads (compute.blas_threads: 1)
import numpy as np
from pyinstrument import Profiler

import readings
from msgutil.sim.mission import run_mission
from msgutil.sim.objective import Objective
from msgutil.sim.utility import threshold_for

SET, SEED, METHOD = "extrema", 0, "action"


class CountingObjective(Objective):
    """Objective that records every distinct model it evaluates (se or variance term)."""

    seen: dict = {}

    def _note(self, gp):
        if gp.n and id(gp) not in self.seen:
            self.seen[id(gp)] = (gp.n, gp.rows.copy(), gp.cols.copy(), gp.y.copy(), gp)

    def se(self, gp):
        self._note(gp)
        return super().se(gp)

    def variance_terms(self, gp, point_sets):
        self._note(gp)
        return super().variance_terms(gp, point_sets)


class Cap(Exception):
    pass


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--r1-cap", type=float, default=240.0)
    ap.add_argument("--r1-samples", type=int, default=24)
    ap.add_argument("--skip-r1", action="store_true", help="today and R2 only, to out/cost_fast.json")
    args = ap.parse_args()
    cfg, fld, spec, hypers = common.setup()
    hyper = hypers["fit"]
    quantiles = cfg["experiment"]["quantile_sets"][SET]
    out = {"cell": f"{SET}/{METHOD}/no_handshake/seed{SEED}", "hyper": "fit",
           "cpu": subprocess.run(["sh", "-c", "lscpu | sed -n 's/^Model name: *//p'"], capture_output=True,
                                 text=True).stdout.strip(),
           "python": platform.python_version(), "loadavg_start": list(map(float, open("/proc/loadavg").read().split()[:3]))}
    common.OUT.mkdir(exist_ok=True)

    def run(reading, **extra):
        # R1's own thresholds would need 9 recorded Always missions under R1 (far longer than
        # the cap): R1's Action cell uses today's T_rw (it sends every message either way here)
        th = common.thresholds("today" if reading == "r1" else reading, "fit", fld, spec, hyper, cfg)
        kwargs = common.reading_kwargs(reading, fld, hyper, cfg, extra.pop("fit_log", None))
        kwargs.update(extra)
        return run_mission(fld, hyper, spec, METHOD, quantiles, SEED, threshold=threshold_for(METHOD, th), **kwargs)

    for reading in ("today", "r2"):
        run(reading)  # warm-up (thresholds cached, imports)
        times, cpu = [], []
        for _ in range(args.repeats):
            t0, c0 = time.perf_counter(), time.process_time()
            res = run(reading)
            times.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
        prof = Profiler(interval=0.001)
        prof.start()
        run(reading)
        prof.stop()
        (common.OUT / f"profile_{reading}.txt").write_text(prof.output_text(unicode=False, color=False, show_all=False))
        out[reading] = {"seconds": times, "median_s": statistics.median(times), "cpu_seconds": cpu,
                        "median_cpu_s": statistics.median(cpu), "attempted": res.summary["attempted"],
                        "rmse": res.summary["rmse"]}
        print(reading, out[reading], flush=True)
    out["r2_over_today"] = out["r2"]["median_s"] / out["today"]["median_s"]
    out["r2_over_today_cpu"] = out["r2"]["median_cpu_s"] / out["today"]["median_cpu_s"]
    if args.skip_r1:
        out["loadavg_end"] = list(map(float, open("/proc/loadavg").read().split()[:3]))
        (common.OUT / "cost_fast.json").write_text(json.dumps(out, indent=1))
        return

    # R1 (a): count the models an R1 cell would refit (exact planning, today's hyperparameters)
    CountingObjective.seen = {}
    readings.install()
    th = common.thresholds("today", "fit", fld, spec, hyper, cfg)
    t0 = time.perf_counter()
    res = run_mission(fld, hyper, spec, METHOD, quantiles, SEED, threshold=threshold_for(METHOD, th),
                      objective_class=CountingObjective)
    exact_s = time.perf_counter() - t0
    ns = np.array(sorted(v[0] for v in CountingObjective.seen.values()))
    out["r1_count"] = {"models_refit": int(len(ns)), "n_quartiles": np.percentile(ns, [0, 25, 50, 75, 100]).tolist(),
                       "exact_planning_today_s": exact_s}
    print("r1 models", out["r1_count"], flush=True)
    # R1 (b): time the refit on a sample of those models' own data, spread over n
    models = sorted(CountingObjective.seen.values(), key=lambda v: v[0])
    picks = np.unique(np.linspace(0, len(models) - 1, args.r1_samples).round().astype(int))
    obj = readings.RefitObjective.factory(fld, hyper, cfg["gp"]["length_scale_bounds_m"])(quantiles, fld.valid_points(),
                                                                                         spec.objective_c)
    sample = []
    for p in picks:
        n, rows, cols, y, gp = models[p]
        t0 = time.perf_counter()
        obj.refitted(gp)
        sample.append((int(n), time.perf_counter() - t0))
    CountingObjective.seen = {}
    sn, st = np.array(sample).T
    est = float(np.interp(ns, sn, st).sum())
    out["r1_refit_sample"] = sample
    out["r1_extrapolated_s"] = exact_s + est
    out["r1_over_today_extrapolated"] = out["r1_extrapolated_s"] / out["today"]["median_s"]
    print("r1 extrapolated", out["r1_extrapolated_s"], out["r1_over_today_extrapolated"], flush=True)

    # R1 (d): run it for real, capped, under the profiler
    fit_log = []
    readings.PLAN_LOG.clear()

    def alarm(*_):
        raise Cap()

    signal.signal(signal.SIGALRM, alarm)
    prof = Profiler(interval=0.01)
    prof.start()
    t0 = time.perf_counter()
    signal.setitimer(signal.ITIMER_REAL, args.r1_cap)
    finished = False
    try:
        run("r1", fit_log=fit_log)
        finished = True
    except Cap:
        pass
    signal.setitimer(signal.ITIMER_REAL, 0)
    elapsed = time.perf_counter() - t0
    prof.stop()
    (common.OUT / "profile_r1_capped.txt").write_text(prof.output_text(unicode=False, color=False, show_all=False))
    out["r1_capped"] = {"threshold": "today's T_rw (R1 thresholds not calibrated)","cap_s": args.r1_cap, "elapsed_s": elapsed, "finished": finished,
                        "planning_steps_done": len(readings.PLAN_LOG), "refits": len(fit_log),
                        "refit_s": sum(f[1] for f in fit_log), "max_n": max((f[0] for f in fit_log), default=0)}
    print("r1 capped", out["r1_capped"], flush=True)
    out["loadavg_end"] = list(map(float, open("/proc/loadavg").read().split()[:3]))
    (common.OUT / "cost.json").write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
