"""Run cells under a reading and log their summaries (resumable: done cells are skipped).

python effect.py --reading r2 --hyper l20 --methods always never reward action \
    --sets quartiles extrema --seeds 0 1 2 3 4

Writes out/cells_<reading>_<hyper>.jsonl, one line per cell: method, set, seed, rmse,
attempted, successful, seconds, and the planning-choice log (steps, differs,
differs_today) of the robots' own planning steps.
"""

from __future__ import annotations

import argparse
import json
import time

import common
import readings
from msgutil.sim.utility import threshold_for
from msgutil.sim.mission import run_mission


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reading", choices=["today", "r2", "r1"], required=True)
    ap.add_argument("--hyper", choices=["fit", "l20"], required=True)
    ap.add_argument("--methods", nargs="+", default=["always", "never", "reward", "action"])
    ap.add_argument("--sets", nargs="+", default=["quartiles", "extrema"])
    ap.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    args = ap.parse_args()
    cfg, fld, spec, hypers = common.setup()
    hyper = hypers[args.hyper]
    common.OUT.mkdir(exist_ok=True)
    path = common.OUT / f"cells_{args.reading}_{args.hyper}.jsonl"
    done = set()
    if path.exists():
        for line in path.read_text().splitlines():
            r = json.loads(line)
            done.add((r["method"], r["quantile_set"], r["seed"]))
    needs_t = any(m not in ("always", "never") for m in args.methods)
    th = common.thresholds(args.reading, args.hyper, fld, spec, hyper, cfg) if needs_t else {}
    for set_name in args.sets:
        quantiles = cfg["experiment"]["quantile_sets"][set_name]
        for seed in args.seeds:
            for method in args.methods:
                if (method, set_name, seed) in done:
                    continue
                fit_log = []
                kwargs = common.reading_kwargs(args.reading, fld, hyper, cfg, fit_log)
                readings.PLAN_LOG.clear()
                t0 = time.perf_counter()
                res = run_mission(fld, hyper, spec, method, quantiles, seed,
                                  threshold=threshold_for(method, th), **kwargs)
                seconds = time.perf_counter() - t0
                log = list(readings.PLAN_LOG) if args.reading != "today" else []
                row = {
                    "reading": args.reading, "hyper": args.hyper, "method": method, "quantile_set": set_name,
                    "seed": seed, "rmse": res.summary["rmse"], "attempted": res.summary["attempted"],
                    "successful": res.summary["successful"], "seconds": seconds,
                    "threshold": res.summary["threshold"], "plan_steps": len(log),
                    "plan_differs": sum(d["differs"] for d in log),
                    "plan_differs_today": sum(d["differs_today"] for d in log),
                    "refits": len(fit_log), "refit_seconds": sum(f[1] for f in fit_log),
                    "paths": res.summary["paths"],
                }
                with open(path, "a") as fh:
                    fh.write(json.dumps(row) + "\n")
                print(f"{args.reading} {args.hyper} {method} {set_name} seed{seed}: rmse {row['rmse']:.5f} "
                      f"sent {row['attempted']} {seconds:.1f}s differs {row['plan_differs']}/{row['plan_steps']}",
                      flush=True)


if __name__ == "__main__":
    main()
