"""Section ``scaling``: seconds per mission vs team size N and vs budget, and the fitted exponent of t ~ a * steps^b."""

from __future__ import annotations

import math
import statistics

import numpy as np

from msgutil.sim.mission import launch_cells
from msgutil.bench.setup import Mode, SCALING_MAX_REPEATS, SCALING_METHODS, SCALING_ROW_BUDGET_S, SEED, Setup, _with_mission, run_fast


def fit_power_law(x, t) -> tuple[float, float]:
    """(a, b) of t = a * x^b by least squares on (log x, log t)."""
    x, t = np.asarray(x, dtype=float), np.asarray(t, dtype=float)
    if len(x) < 2 or np.any(x <= 0) or np.any(t <= 0):
        raise ValueError("a power-law fit needs at least two positive points")
    b, log_a = np.polyfit(np.log(x), np.log(t), 1)
    return float(math.exp(log_a)), float(b)


def launch_alpha(setup: Setup, n_robots: int, alpha: float) -> float:
    """The smallest spread_alpha >= alpha (steps of 0.1, at most 1) that can launch n_robots."""
    candidates = [alpha] + [round(a, 2) for a in np.arange(math.floor(alpha * 10) / 10 + 0.1, 1.0001, 0.1)
                            if a > alpha]
    for a in candidates:
        try:
            launch_cells(setup.field.cell_valid, n_robots, a, SEED)
            return float(a)
        except ValueError:
            continue
    raise ValueError(f"cannot launch {n_robots} robots even with spread_alpha 1")


def bench_scaling(setup: Setup, mode: Mode, log) -> dict:
    mission = setup.config["mission"]
    team_budget = mode.team_budget or mission["budget"]
    budget_team = mode.budget_team or mission["n_robots"]
    points = sorted({(n, team_budget) for n in mode.team_sizes} | {(budget_team, b) for b in mode.budgets})
    alpha0 = mission["spread_alpha"]
    rows = []
    for method in SCALING_METHODS:
        for n, b in points:
            alpha = launch_alpha(setup, n, alpha0)
            config = _with_mission(setup.config, n_robots=n, budget=b, spread_alpha=alpha)
            times = []
            while len(times) < SCALING_MAX_REPEATS and sum(times) < SCALING_ROW_BUDGET_S:
                seconds, result = run_fast(setup, method, config)
                times.append(seconds)
            seconds = statistics.median(times)
            rows.append({
                "method": method, "n_robots": n, "budget": b, "steps": n * b, "seconds": seconds,
                "times_s": times, "repeats": len(times),
                "spread_alpha": alpha, "spread_alpha_raised": alpha != alpha0,
                "attempted": result.summary["attempted"],
                "in_team_series": b == team_budget and n in mode.team_sizes,
                "in_budget_series": n == budget_team and b in mode.budgets,
            })
            log(f"  scaling {method:<7} N={n:<2} B={b:<2} {seconds:7.2f} s"
                + (f" (spread_alpha raised to {alpha})" if alpha != alpha0 else ""))
    exponents = {}
    for method in SCALING_METHODS:
        mine = [r for r in rows if r["method"] == method]
        by_budget = [r for r in mine if r["in_budget_series"]]
        by_team = [r for r in mine if r["in_team_series"]]
        a_b, b_b = fit_power_law([r["steps"] for r in by_budget], [r["seconds"] for r in by_budget])
        a_n, b_n = fit_power_law([r["steps"] for r in by_team], [r["seconds"] for r in by_team])
        exponents[method] = {
            "steps_at_fixed_n": {"b": b_b, "a": a_b, "n_robots": budget_team},
            "steps_at_fixed_budget": {"b": b_n, "a": a_n, "budget": team_budget,
                                      "note": "steps = N * budget grow with N here"},
        }
    return {
        "rows": rows,
        "exponents": exponents,
        "repeats": f"median of up to {SCALING_MAX_REPEATS} runs per row, fewer once a row has used "
                   f"{SCALING_ROW_BUDGET_S:.0f} s",
        "model": "seconds = a * steps^b, least squares on log-log; steps = n_robots * budget",
        "methods": list(SCALING_METHODS),
    }
