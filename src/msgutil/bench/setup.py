"""Settings of the bench (modes, targets, defaults) and its setup: the field, GP and thresholds a run uses, one fast or reference cell."""

from __future__ import annotations

import copy
import time
from dataclasses import dataclass
from pathlib import Path

from msgutil import config as config_mod
from msgutil.config import DEFAULT_CONFIG, output_path
from msgutil.experiment import cells as experiment
from msgutil.data.field import Field
from msgutil.data.field import synthetic
from msgutil.sim.mission import MissionSpec
from msgutil.sim.reference import run_reference_mission
from msgutil.sim.utility import THRESHOLD_NAMES, threshold_for


DEFAULT_OUT = "results/bench/bench.json"
QUANTILE_SET = "extrema"
SEED = 0
SCALING_METHODS = ("always", "action")
SCALING_MAX_REPEATS = 3
SCALING_ROW_BUDGET_S = 5.0
BLAS_METHOD = "action"
# The cell of the speed-up target: the paper's method, whose utility makes the reference
# evaluate the objective (a refit plus a dense X# prediction) most often.
SPEEDUP_METHOD = "action"
BLAS_ENV = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS")
# Symlinked into the temporary directory of the DAG run (paths the workflow reads).
DAG_LINKS = ("workflow", "config", "paper", "data")

TARGETS = {
    "cell_median_s_max": 1.0,  # every method's default cell median
    "speedup_min": 500.0,  # reference / fast on the same cell
    "dag_s_max": 40.0,  # full default replication DAG, --cores 2
    "dag_efficiency_max": 1.4,  # DAG wall / its ideal: max(critical path, summed job run times / cores)
    "critical_path_s_max": 8.0,  # fit_gp + calibrate, in-process
    "rss_mb_max": 500.0,  # peak RSS of one default cell
    "steps_exponent_max": 1.0,  # b in t ~ a steps^b at fixed N (vs budget)
}


@dataclass(frozen=True)
class Mode:
    """Sizes of one benchmark setting (full default or --tiny)."""

    tiny: bool
    repeats: int
    n_robots: int | None  # None: the config's
    budget: int | None
    team_sizes: tuple[int, ...]
    team_budget: int | None  # budget of the team-size series (None: the config's)
    budgets: tuple[int, ...]
    budget_team: int | None  # team size of the budget series (None: the config's)


FULL = Mode(False, 5, None, None, (2, 4, 8, 16), None, (10, 20, 40), None)
TINY = Mode(True, 2, 3, 3, (2, 4), 2, (2, 4), 2)
TINY_GRID = 8  # cells per side
TINY_FOOTPRINT = 3


# --- setup ------------------------------------------------------------------------------------


@dataclass
class Setup:
    """Everything a cell needs: validated config, field, GP hyperparameters, thresholds."""

    config: dict
    field: object
    hyper: object
    thresholds: dict
    sources: dict

    def quantiles(self):
        return self.config["experiment"]["quantile_sets"][QUANTILE_SET]

    def threshold(self, method: str) -> float:
        return threshold_for(method, self.thresholds)


def tiny_field(grid: int = TINY_GRID, footprint: int = TINY_FOOTPRINT, seed: int = 0, extent=(40.0, 40.0)):
    """A small all-valid synthetic Field."""
    return synthetic(grid, footprint, extent, seed)


def _with_mission(config: dict, **mission) -> dict:
    """A copy of config with mission keys overridden (None values are ignored)."""
    out = copy.deepcopy(config)
    out["mission"].update({k: v for k, v in mission.items() if v is not None})
    return out


def load_setup(tiny: bool, config_paths, field_path, gp_path, thresholds_path) -> Setup:
    """The default pipeline's inputs, or for tiny the in-memory synthetic field with fixed values."""
    paths = list(config_paths or [DEFAULT_CONFIG])
    if tiny:
        config = config_mod.load(*[p for p in paths if Path(p).exists()])
        mode = TINY
        config = _with_mission(config, n_robots=mode.n_robots, budget=mode.budget)
        thresholds = {name: float(config["thresholds"][name]) for name in THRESHOLD_NAMES}
        return Setup(
            config,
            tiny_field(),
            experiment.hyper_from_config(config),
            thresholds,
            {"config": paths, "field": "in-memory tiny field", "gp": "config gp (fixed)",
             "thresholds": "config thresholds (fixed)"},
        )
    config = config_mod.load(*paths)
    given = {"field": field_path, "gp": gp_path, "thresholds": thresholds_path}
    files = {label: str(path or output_path(config, label)) for label, path in given.items()}
    for label, path in files.items():
        if not Path(path).exists():
            raise SystemExit(f"error: {label} file {path} not found; run `snakemake --cores 2 {path}` first")
    return Setup(
        config,
        Field.load(files["field"]),
        experiment.read_hyper(files["gp"]),
        experiment.read_thresholds(files["thresholds"]),
        {"config": paths} | files,
    )


def run_fast(setup: Setup, method: str, config: dict | None = None):
    """(seconds, MissionResult) of one fast cell, as the workflow simulates a cell of the default
    replication: computing only the utilities its decisions need (``evaluate="decision"``)."""
    cell = experiment.Cell(method, QUANTILE_SET, SEED, False)
    t0 = time.perf_counter()
    result = experiment.run_mission_for(config or setup.config, setup.field, setup.hyper,
                                        setup.threshold(method), cell, evaluate="decision")
    return time.perf_counter() - t0, result


def run_ref(setup: Setup, method: str):
    """(seconds, MissionResult) of the reference implementation on the same cell."""
    spec = MissionSpec.from_config(setup.config)
    t0 = time.perf_counter()
    result = run_reference_mission(setup.field, setup.hyper, spec, method, setup.quantiles(), SEED, False,
                                   setup.threshold(method))
    return time.perf_counter() - t0, result


def _outcome(summary: dict) -> dict:
    return {"attempted": summary["attempted"], "successful": summary["successful"], "paths": summary["paths"]}
