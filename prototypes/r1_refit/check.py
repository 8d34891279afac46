"""Sanity checks of the prototypes (about 10 s).

1. SampleMeanGP's posterior mean equals a dense solve with prior mean = mean(y).
2. The general eq. 4 score through this prototype's planner with today's model changes
   no planning choice and gives today's paths and RMSE (d = 0).
3. (information) Under R2, the size of d / |Q| against the variance term in planning
   (one Always mission, extrema, seed 0).

python check.py
"""

from __future__ import annotations

import common  # first: one BLAS thread
import numpy as np

import readings
from msgutil.sim.gp import Lattice
from msgutil.sim.mission import run_mission


def main():
    cfg, fld, spec, hypers = common.setup()
    h = hypers["fit"]
    lat = Lattice(fld.x_m, fld.y_m, h)
    rng = np.random.default_rng(0)
    r, c, y = rng.integers(0, 125, 60), rng.integers(0, 125, 60), rng.random(60)
    g = readings.SampleMeanGP(lat).extend(r[:30], c[:30], y[:30]).extend(r[30:], c[30:], y[30:])
    k = lat.kernel(r, c, r, c) + h.noise_var * np.eye(60)
    pr, pc = np.array([3, 50, 100]), np.array([7, 60, 120])
    dense = y.mean() + lat.kernel(pr, pc, r, c) @ np.linalg.solve(k, y - y.mean())
    err = max(np.abs(g.mean_lattice[pr, pc] - dense).max(), np.abs(g.predict(pr, pc) - dense).max())
    print(f"R2 mean vs dense solve: max error {err:.1e}")
    assert err < 1e-12

    quantiles = cfg["experiment"]["quantile_sets"]["extrema"]
    readings.uninstall()
    base = run_mission(fld, h, spec, "always", quantiles, 0).summary
    readings.install()
    readings.PLAN_LOG.clear()
    exact = run_mission(fld, h, spec, "always", quantiles, 0).summary
    readings.uninstall()
    differ = sum(d["differs"] for d in readings.PLAN_LOG)
    print(f"today's model, general score: {differ} of {len(readings.PLAN_LOG)} choices differ; "
          f"paths equal {exact['paths'] == base['paths']}; RMSE {exact['rmse']!r} vs {base['rmse']!r}")
    assert differ == 0 and exact["paths"] == base["paths"] and exact["rmse"] == base["rmse"]

    terms = []
    original = readings.Objective.value

    def logged(self, before, after, rows, cols):
        d = np.abs(self.se(before) - self.se(after)).sum() / len(self.quantiles)
        terms.append((d, self.variance_term(before, rows, cols)))
        return original(self, before, after, rows, cols)

    readings.install()
    readings.Objective.value = logged
    try:
        run_mission(fld, h, spec, "always", quantiles, 0, gp_class=readings.SampleMeanGP)
    finally:
        readings.Objective.value = original
        readings.uninstall()
    d, v = np.array(terms).T
    nz = d > 0
    print(f"R2 planning evaluations: {len(d)}, d > 0 in {nz.sum()}; median d/|Q| {np.median(d):.2e}, "
          f"median variance term {np.median(v):.2e}, median ratio (d > 0) {np.median(d[nz] / v[nz]):.2e}")


if __name__ == "__main__":
    main()
