"""One whole default Action cell (extrema, seed 0, fitted hyperparameters) under R1, to
completion, under pyinstrument, after timing the same cell today and under R2 (5 runs
each, wall and CPU time) in the same process. Uses today's T_rw (R1's own would need 9 recorded Always
missions under R1). Writes out/r1_full.json and out/profile_r1_full.txt.

python r1_cell.py
"""

from __future__ import annotations

import json
import statistics
import time

import common  # first: one BLAS thread
from pyinstrument import Profiler

import readings
from msgutil.sim.mission import run_mission
from msgutil.sim.utility import threshold_for


def main():
    cfg, fld, spec, hypers = common.setup()
    hyper = hypers["fit"]
    th = common.thresholds("today", "fit", fld, spec, hyper, cfg)
    quantiles = cfg["experiment"]["quantile_sets"]["extrema"]
    out = {}
    for reading in ("today", "r2"):
        t_r = common.thresholds(reading, "fit", fld, spec, hyper, cfg)
        wall, cpu = [], []
        for _ in range(6):  # the first is a warm-up
            kw = common.reading_kwargs(reading, fld, hyper, cfg)
            t0, c0 = time.perf_counter(), time.process_time()
            run_mission(fld, hyper, spec, "action", quantiles, 0, threshold=threshold_for("action", t_r), **kw)
            wall.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
        out[reading] = {"wall_s": wall[1:], "cpu_s": cpu[1:], "median_wall_s": statistics.median(wall[1:]),
                        "median_cpu_s": statistics.median(cpu[1:])}
        print(reading, out[reading], flush=True)
    fit_log = []
    kwargs = common.reading_kwargs("r1", fld, hyper, cfg, fit_log)
    readings.PLAN_LOG.clear()
    load0 = open("/proc/loadavg").read().split()[:3]
    prof = Profiler(interval=0.01)
    prof.start()
    t0, c0 = time.perf_counter(), time.process_time()
    res = run_mission(fld, hyper, spec, "action", quantiles, 0,
                      threshold=threshold_for("action", th), **kwargs)
    elapsed, cpu_s = time.perf_counter() - t0, time.process_time() - c0
    prof.stop()
    (common.OUT / "profile_r1_full.txt").write_text(prof.output_text(unicode=False, color=False, show_all=False))
    out["r1"] = {"cell": "extrema/action/no_handshake/seed0", "reading": "r1", "threshold": th["reward"],
           "elapsed_s": elapsed, "cpu_s": cpu_s, "refits": len(fit_log), "refit_s": sum(f[1] for f in fit_log),
           "max_n": max(f[0] for f in fit_log), "attempted": res.summary["attempted"], "rmse": res.summary["rmse"],
           "plan_steps": len(readings.PLAN_LOG), "plan_differs": sum(d["differs"] for d in readings.PLAN_LOG),
           "loadavg_start": load0, "loadavg_end": open("/proc/loadavg").read().split()[:3]}
    out["r2_over_today_wall"] = out["r2"]["median_wall_s"] / out["today"]["median_wall_s"]
    out["r2_over_today_cpu"] = out["r2"]["median_cpu_s"] / out["today"]["median_cpu_s"]
    out["r1_over_today_wall"] = elapsed / out["today"]["median_wall_s"]
    out["r1_over_today_cpu"] = cpu_s / out["today"]["median_cpu_s"]
    (common.OUT / "r1_full.json").write_text(json.dumps(out, indent=1))
    print(out)


if __name__ == "__main__":
    main()
