"""Section ``stages``: one instrumented run per method, time in GP updates, objective, planning and utilities."""

from __future__ import annotations

import functools
import time
from collections import defaultdict
from contextlib import contextmanager
from functools import cached_property

from msgutil.sim import gp, mission, objective, planner, utility
from msgutil.bench.setup import Setup, run_fast


class StageTimer:
    """Timing wrappers with a call stack: inclusive and self (exclusive) seconds per label.

    A call of a label already on the stack (e.g. action -> reward, both
    'utilities') is not timed again, so inclusive times never double count
    within one label. self = inclusive minus the time of wrapped callees, so
    the self times of all labels partition the instrumented time.
    """

    def __init__(self):
        self.inclusive = defaultdict(float)
        self.self_time = defaultdict(float)
        self.calls = defaultdict(int)
        self._stack: list[list] = []

    def wrap(self, label: str, fn):
        @functools.wraps(fn)
        def timed(*args, **kwargs):
            if any(frame[0] == label for frame in self._stack):
                return fn(*args, **kwargs)
            frame = [label, 0.0]
            self._stack.append(frame)
            t0 = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                dt = time.perf_counter() - t0
                self._stack.pop()
                self.inclusive[label] += dt
                self.self_time[label] += dt - frame[1]
                self.calls[label] += 1
                if self._stack:
                    self._stack[-1][1] += dt

        return timed


# (label, what it wraps) for the report; the patch list is in ``instrumented``.
STAGE_LABELS = {
    "gp_extend": "LatticeGP.extend_parts (GP update: block Cholesky growth)",
    "gp_whitened": "LatticeGP.whitened_sets (chol^-1 K(X, P), inside extend and variances)",
    "gp_variance": "LatticeGP.variances",
    "gp_mean_lattice": "LatticeGP.mean_lattice (whole-lattice posterior mean)",
    "objective": "Objective.value + Objective.se",
    "objective_quantile_se": "objective.quantile_se (KDE at |Q| points)",
    "planning": "mission.plan (planner.plan)",
    "best_moves": "planner.best_moves (from plan and from the action utility)",
    "utilities": "the method's utility function (outermost call)",
    "final_estimate": "mission.final_estimate (pooled GP, eq. 5)",
}
PRIMARY_STAGES = ("gp_extend", "objective", "planning", "utilities")


@contextmanager
def instrumented(timer: StageTimer):
    """Wrap the simulator's stage functions with timer for the duration; restores the originals."""
    patches = [
        (gp.LatticeGP, "extend_parts", "gp_extend"),
        (gp.LatticeGP, "whitened_sets", "gp_whitened"),
        (gp.LatticeGP, "variances", "gp_variance"),
        (objective.Objective, "value", "objective"),
        (objective.Objective, "se", "objective"),
        (objective, "quantile_se", "objective_quantile_se"),
        (mission, "plan", "planning"),
        (planner, "best_moves", "best_moves"),
        (utility, "best_moves", "best_moves"),
        (mission, "final_estimate", "final_estimate"),
    ]
    saved = []
    saved_utilities = dict(utility.UTILITIES)
    original_mean = gp.LatticeGP.__dict__["mean_lattice"]
    try:
        for owner, name, label in patches:
            original = owner.__dict__[name] if isinstance(owner, type) else getattr(owner, name)
            saved.append((owner, name, original))
            setattr(owner, name, timer.wrap(label, original))
        for name, fn in saved_utilities.items():
            utility.UTILITIES[name] = timer.wrap("utilities", fn)
        if isinstance(original_mean, cached_property):
            timed_mean = cached_property(timer.wrap("gp_mean_lattice", original_mean.func))
            timed_mean.__set_name__(gp.LatticeGP, "mean_lattice")
            gp.LatticeGP.mean_lattice = timed_mean
        yield timer
    finally:
        gp.LatticeGP.mean_lattice = original_mean
        utility.UTILITIES.clear()
        utility.UTILITIES.update(saved_utilities)
        for owner, name, original in reversed(saved):
            setattr(owner, name, original)


def bench_stages(setup: Setup, methods, log) -> dict:
    out = {}
    for method in methods:
        timer = StageTimer()
        with instrumented(timer):
            seconds, _ = run_fast(setup, method)
        stages = {}
        for label in STAGE_LABELS:
            inc, own = timer.inclusive.get(label, 0.0), timer.self_time.get(label, 0.0)
            stages[label] = {
                "inclusive_s": inc,
                "inclusive_pct": 100.0 * inc / seconds,
                "self_s": own,
                "self_pct": 100.0 * own / seconds,
                "calls": timer.calls.get(label, 0),
            }
        untimed = seconds - sum(v["self_s"] for v in stages.values())
        out[method] = {
            "mission_s": seconds,
            "stages": stages,
            "primary": {k: {"s": stages[k]["inclusive_s"], "pct": stages[k]["inclusive_pct"]} for k in PRIMARY_STAGES},
            "untimed_self_s": untimed,
            "untimed_self_pct": 100.0 * untimed / seconds,
        }
        log(f"  stages {method:<11} mission {seconds:.3f} s: "
            + ", ".join(f"{k} {stages[k]['inclusive_pct']:.0f}%" for k in PRIMARY_STAGES))
    return {
        "methods": out,
        "labels": STAGE_LABELS,
        "note": (
            "inclusive times nest: utilities include the objective, GP updates (message.added_to -> extend) "
            "and best_moves they call; planning includes gp_variance/gp_whitened; objective includes "
            "gp_mean_lattice, objective_quantile_se and gp_variance; gp_extend includes gp_whitened. "
            "self times exclude wrapped callees and, with untimed_self, sum to mission_s. "
            "mission_s is the instrumented run (wrapper overhead included)."
        ),
    }
