"""``msgutil bench``: time the fast simulator against the reference, in one run on one machine.

Sections of the JSON report (results/bench/bench.json, sorted keys):

- ``machine``: CPU model, cores, library versions, BLAS (threadpoolctl), date, load average;
- ``fast``: per-method median wall time of the default cell (``--repeats`` runs);
- ``reference``: the reference implementation (msgutil.sim.reference: scikit-learn
  refit + dense prediction) on the same cells (every method unless
  ``--reference-methods``), the speed-up over the fast median and whether it
  reproduced attempted/successful/paths exactly; the speed-up target is judged
  on the ``action`` cell;
- ``stages``: one instrumented run per method, time in GP updates, objective,
  planning and utilities (inclusive times nest; ``self`` times partition);
- ``scaling``: seconds per mission vs team size N and vs budget, and the
  fitted exponent b of t ~ a * steps^b (log-log least squares);
- ``rss``: peak resident memory of one default cell run in a fresh process;
- ``blas``: the default ``action`` cell with 1 and 2 BLAS threads, alone and
  as two concurrent processes;
- ``dag``: wall time of the full default pipeline (``snakemake --cores 2``) from
  an empty results/ in a temporary directory linking to the workflow;
- ``targets``: PASS/FAIL of each performance target (never fails the command).

BLAS is pinned to one thread (threadpoolctl) for every timing except ``blas``.
``--tiny`` replaces the field by a small synthetic one built in memory (CI, tests).
"""

from __future__ import annotations

import argparse
import copy
import datetime as _dt
import functools
import json
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_info, threadpool_limits

from msgutil import config as config_mod
from msgutil.config import DEFAULT_CONFIG, OUTPUT_FILES, output_path
from msgutil.experiment import cells as experiment
from msgutil.sim import gp, mission, objective, planner, utility
from msgutil.experiment.cells import write_json
from msgutil.data.field import Field
from msgutil.data.field import synthetic
from msgutil.sim.mission import MissionSpec
from msgutil.sim.mission import launch_cells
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
    "speedup_min": 100.0,  # reference / fast on the same cell
    "dag_s_max": 40.0,  # full default replication DAG, --cores 2
    "dag_efficiency_max": 1.3,  # DAG wall / (fit_gp + calibrate + summed cell compute / cores)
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
    """(seconds, MissionResult) of one fast cell."""
    cell = experiment.Cell(method, QUANTILE_SET, SEED, False)
    t0 = time.perf_counter()
    result = experiment.run_mission_for(config or setup.config, setup.field, setup.hyper,
                                        setup.threshold(method), cell)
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


# --- 1. fast vs reference ---------------------------------------------------------------------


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


# --- 2. stage breakdown -----------------------------------------------------------------------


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
    "final_estimate": "mission.final_estimate (pooled GP, eq. 11)",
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


# --- 3. scaling -------------------------------------------------------------------------------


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


# --- 4./5. subprocess workers (peak RSS, BLAS threads) ----------------------------------------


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


# --- 6. full DAG ------------------------------------------------------------------------------


def bench_dag(repo: Path, cores: int, log, timeout: float = 1800.0) -> dict:
    """Time `snakemake --cores N --forceall --quiet` in a temporary directory linking to the workflow."""
    if not (repo / "workflow" / "Snakefile").exists():
        return {"ran": False, "error": f"no workflow/Snakefile in {repo}"}
    exe = shutil.which("snakemake") or str(Path(sys.executable).with_name("snakemake"))
    tmp = Path(tempfile.mkdtemp(prefix="msgutil-bench-dag-"))
    try:
        for name in DAG_LINKS:
            if (repo / name).exists():
                (tmp / name).symlink_to((repo / name).resolve())
        cmd = [exe, "--cores", str(cores), "--forceall", "--quiet"]
        log(f"  dag: {' '.join(cmd)} in {tmp} (links to {repo}) ...")
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True, timeout=timeout)
        wall = time.perf_counter() - t0
        outputs = sorted(str(p.relative_to(tmp)) for p in (tmp / "results").rglob("*") if p.is_file()) \
            if (tmp / "results").exists() else []
        result = {
            "ran": True, "wall_s": wall, "returncode": proc.returncode, "ok": proc.returncode == 0,
            "command": " ".join(cmd), "cwd": "temporary directory with symlinks " + ", ".join(DAG_LINKS),
            "n_result_files": len(outputs), "n_cells": sum(p.startswith("results/cells/") and p.endswith(".json")
                                                          for p in outputs),
            "report_written": "results/replication.md" in outputs,
        }
        if proc.returncode != 0:
            result["stderr_tail"] = proc.stderr[-3000:]
        log(f"  dag: {wall:.1f} s, returncode {proc.returncode}, {len(outputs)} files")
        return result
    except subprocess.TimeoutExpired:
        return {"ran": True, "ok": False, "error": f"timed out after {timeout} s", "wall_s": timeout}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


# --- 6b. the pipeline's stages in-process: the ideal the DAG is judged against --------------


def bench_pipeline(config: dict, cores: int, log) -> dict:
    """Time the default pipeline's stages in this process (one BLAS thread), in a temporary
    output.dir: scene + field, fit_gp, calibrate, and every cell of the experiment.

    ``ideal_s`` = fit_gp + calibrate + (summed cell compute) / cores: what a DAG with no
    per-job overhead and perfect packing would take after the field stage.
    """
    from msgutil.stages import calibration as pipeline, data as data_stages  # noqa: PLC0415 - the plotting stack stays out of the cell benchmarks

    tmp = Path(tempfile.mkdtemp(prefix="msgutil-bench-pipeline-"))
    try:
        cfg = copy.deepcopy(config) | {"output": {"dir": str(tmp)}}
        paths = {name: output_path(cfg, name) for name in OUTPUT_FILES}
        times = {}
        t0 = time.perf_counter()
        data_stages.scene(cfg, paths["scene"])
        data_stages.field(cfg, config_mod.raster_path(cfg), paths["field"], tmp / "field.png")
        times["scene_field_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        pipeline.fit_gp(cfg, paths["field"], paths["gp"])
        times["fit_gp_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        pipeline.calibrate(cfg, paths["field"], paths["gp"], paths["thresholds"], tmp / "utilities.csv")
        times["calibrate_s"] = time.perf_counter() - t0
        every = experiment.cells(cfg)
        cells_dir = tmp / "cells"
        t0 = time.perf_counter()
        experiment.simulate_batch(
            cfg, paths["field"], paths["gp"], paths["thresholds"], every,
            [cells_dir / f"{c.stem}.json" for c in every], [cells_dir / f"{c.stem}.steps.csv" for c in every],
        )
        times["cells_s"] = time.perf_counter() - t0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    times["n_cells"] = len(every)
    times["critical_path_s"] = times["fit_gp_s"] + times["calibrate_s"]
    times["ideal_s"] = times["critical_path_s"] + times["cells_s"] / cores
    log(f"  pipeline in-process: fit_gp {times['fit_gp_s']:.1f} s, calibrate {times['calibrate_s']:.1f} s, "
        f"{len(every)} cells {times['cells_s']:.1f} s; ideal with {cores} cores {times['ideal_s']:.1f} s")
    return times


# --- 7. machine -------------------------------------------------------------------------------


def machine_info() -> dict:
    import scipy

    cpu = None
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    versions = {"numpy": np.__version__, "scipy": scipy.__version__, "python": platform.python_version()}
    for mod in ("sklearn", "threadpoolctl", "snakemake"):
        try:
            versions[mod] = __import__(mod).__version__
        except Exception:  # noqa: BLE001 - optional
            versions[mod] = None
    try:
        affinity = len(os.sched_getaffinity(0))
    except AttributeError:
        affinity = None
    mem = None
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                mem = int(line.split()[1]) / 1024 / 1024
    except OSError:
        pass
    return {
        "cpu_model": cpu, "cores": os.cpu_count(), "cores_available": affinity, "memory_gb": mem,
        "platform": platform.platform(), "versions": versions,
        "blas": [{k: d.get(k) for k in ("internal_api", "version", "num_threads", "threading_layer",
                                        "architecture", "filepath")} for d in threadpool_info()],
        "date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "loadavg_start": list(os.getloadavg()),
    }


# --- targets, summary, command -----------------------------------------------------------------


def evaluate_targets(report: dict) -> dict:
    out = {}
    fast = report.get("fast")
    if fast:
        worst = fast["max_median_s"]
        out["cell_median"] = {"target": f"every method's default cell median <= {TARGETS['cell_median_s_max']} s",
                              "value": worst, "pass": worst <= TARGETS["cell_median_s_max"]}
    ref = report.get("reference")
    if ref:
        runs = ref["methods"]
        cell = SPEEDUP_METHOD if SPEEDUP_METHOD in runs else min(runs, key=lambda m: runs[m]["speedup"])
        speedup = runs[cell]["speedup"]
        out["speedup"] = {"target": f"reference / fast >= {TARGETS['speedup_min']:.0f}x on the {cell} cell",
                          "value": speedup, "pass": speedup >= TARGETS["speedup_min"]}
        out["identical"] = {"target": "reference reproduces attempted/successful/paths",
                            "value": ref["identical"], "pass": bool(ref["identical"])}
    dag = report.get("dag")
    if dag and dag.get("ran"):
        ok = bool(dag.get("ok")) and dag["wall_s"] <= TARGETS["dag_s_max"]
        out["dag"] = {"target": f"full default DAG <= {TARGETS['dag_s_max']:.0f} s (and succeeds)",
                      "value": dag["wall_s"], "pass": ok}
    stages = report.get("pipeline")
    if stages:
        out["critical_path"] = {"target": f"fit_gp + calibrate <= {TARGETS['critical_path_s_max']:.0f} s",
                                "value": stages["critical_path_s"],
                                "pass": stages["critical_path_s"] <= TARGETS["critical_path_s_max"]}
        if dag and dag.get("ran") and dag.get("ok"):
            ratio = dag["wall_s"] / stages["ideal_s"]
            out["dag_efficiency"] = {
                "target": f"DAG wall <= {TARGETS['dag_efficiency_max']} x (fit_gp + calibrate + cells / cores)",
                "value": ratio, "pass": ratio <= TARGETS["dag_efficiency_max"]}
    rss = report.get("rss")
    if rss:
        out["rss"] = {"target": f"peak RSS of one cell <= {TARGETS['rss_mb_max']:.0f} MB",
                      "value": rss["peak_rss_mb"], "pass": rss["peak_rss_mb"] <= TARGETS["rss_mb_max"]}
    scaling = report.get("scaling")
    if scaling:
        worst = max(e["steps_at_fixed_n"]["b"] for e in scaling["exponents"].values())
        out["steps_exponent"] = {"target": f"growth exponent in steps at fixed N <= {TARGETS['steps_exponent_max']}",
                                 "value": worst, "pass": worst <= TARGETS["steps_exponent_max"]}
    return out


def summary_text(report: dict) -> str:
    lines = []
    m = report["machine"]
    lines.append(f"msgutil bench ({'tiny' if report['tiny'] else 'full'}) on {m['cpu_model']}, {m['cores']} cores, "
                 f"numpy {m['versions']['numpy']}, scipy {m['versions']['scipy']}, {m['date']}, "
                 f"load avg {m['loadavg_start'][0]:.2f} -> {report['loadavg_end'][0]:.2f}")
    if "fast" in report:
        f = report["fast"]
        lines.append(f"\nfast default cell (median of {f['repeats']}):")
        for name, v in f["methods"].items():
            lines.append(f"  {name:<11} {v['median_s']:8.3f} s   (min {v['min_s']:.3f}, attempted {v['attempted']})")
        lines.append(f"  median over methods {f['median_over_methods_s']:.3f} s, worst {f['max_median_s']:.3f} s")
    if "reference" in report:
        r = report["reference"]
        lines.append("\nreference (scikit-learn refit + dense prediction) on the same cells:")
        for name, v in r["methods"].items():
            lines.append(f"  {name:<11} {v['seconds']:8.1f} s   speed-up {v['speedup']:.0f}x   identical {v['identical']}")
    if "stages" in report:
        lines.append("\nstage breakdown (inclusive s / % of mission; nested, see JSON note):")
        for name, v in report["stages"]["methods"].items():
            parts = ", ".join(f"{k} {v['stages'][k]['inclusive_s']:.3f} ({v['stages'][k]['inclusive_pct']:.0f}%)"
                              for k in PRIMARY_STAGES)
            lines.append(f"  {name:<11} mission {v['mission_s']:.3f} s: {parts}")
    if "scaling" in report:
        s = report["scaling"]
        lines.append("\nscaling (seconds per mission):")
        lines.append("  method   N   B  steps  seconds  spread_alpha")
        for r in s["rows"]:
            lines.append(f"  {r['method']:<7} {r['n_robots']:>2} {r['budget']:>3} {r['steps']:>6} {r['seconds']:>8.2f}"
                         f"  {r['spread_alpha']}{' (raised)' if r['spread_alpha_raised'] else ''}")
        for name, e in s["exponents"].items():
            lines.append(f"  {name:<7} b(steps, N={e['steps_at_fixed_n']['n_robots']} fixed) = "
                         f"{e['steps_at_fixed_n']['b']:.2f};  b(steps, B={e['steps_at_fixed_budget']['budget']} "
                         f"fixed, vs N) = {e['steps_at_fixed_budget']['b']:.2f}")
    if "rss" in report:
        r = report["rss"]
        lines.append(f"\npeak RSS of one cell: {r['peak_rss_mb']:.0f} MB (after setup {r['baseline_rss_mb']:.0f} MB)")
    if "blas" in report:
        b = report["blas"]
        lines.append(f"\nBLAS threads ({b['method']} cell, {b['repeats_per_process']} cells per process):")
        for t, v in b["alone"].items():
            lines.append(f"  alone, {t} thread(s): median {v['median_s']:.3f} s per cell")
        for t, v in b["parallel_2_processes"].items():
            lines.append(f"  2 processes x {t} thread(s): wall {v['wall_s']:.2f} s, per-cell medians "
                         + ", ".join(f"{x:.3f}" for x in v["per_process_median_s"]))
    if "dag" in report:
        d = report["dag"]
        if d.get("ran"):
            lines.append(f"\nfull DAG: {d.get('wall_s', float('nan')):.1f} s, ok {d.get('ok')} "
                         f"({d.get('n_cells', '?')} cells, {d.get('n_result_files', '?')} files)")
        else:
            lines.append(f"\nfull DAG: not run ({d.get('error', '')})")
    lines.append("\ntargets:")
    for name, t in report["targets"].items():
        value = t["value"]
        shown = f"{value:.3g}" if isinstance(value, float) else str(value)
        lines.append(f"  {'PASS' if t['pass'] else 'FAIL'}  {t['target']}  (measured {shown})")
    return "\n".join(lines)


SECTIONS = ("fast", "reference", "stages", "scaling", "rss", "blas", "pipeline", "dag")


def run_bench(args_ns, log=print) -> dict:
    """Run the selected sections, write the JSON to args_ns.out and return the report."""
    mode = TINY if args_ns.tiny else FULL
    repeats = args_ns.repeats or mode.repeats
    sections = set(args_ns.sections or SECTIONS)
    dag = (not args_ns.tiny) if args_ns.dag is None else args_ns.dag
    if not dag:
        sections.discard("dag")
    setup = load_setup(args_ns.tiny, args_ns.config, args_ns.field, args_ns.gp, args_ns.thresholds)
    methods = list(setup.config["experiment"]["methods"])
    ref_methods = list(args_ns.reference_methods or methods)
    unknown = sorted(set(ref_methods) - set(methods))
    if unknown:
        raise SystemExit(f"error: unknown reference method(s) {unknown}; valid: {', '.join(methods)}")
    t_start = time.perf_counter()
    report = {"tiny": bool(args_ns.tiny), "sources": setup.sources, "targets_spec": TARGETS,
              "cell": {"quantile_set": QUANTILE_SET, "seed": SEED, "handshake": False,
                       "n_robots": setup.config["mission"]["n_robots"], "budget": setup.config["mission"]["budget"],
                       "lattice": list(setup.field.values.shape), "thresholds": setup.thresholds},
              "blas_threads_for_timings": 1}
    with threadpool_limits(1):
        report["machine"] = machine_info()
        log("machine: " + f"{report['machine']['cpu_model']}, {report['machine']['cores']} cores")
        if {"fast", "reference"} & sections:
            report["fast"], summaries = bench_fast(setup, methods, repeats, log)
        if "stages" in sections:
            report["stages"] = bench_stages(setup, methods, log)
        if "reference" in sections:
            report["reference"] = bench_reference(setup, ref_methods, report["fast"], summaries, log)
        if "scaling" in sections:
            report["scaling"] = bench_scaling(setup, mode, log)
    if "rss" in sections:
        report["rss"] = bench_rss(args_ns, log)
    if "blas" in sections:
        report["blas"] = bench_blas(args_ns, min(repeats, 3), log)
    if "pipeline" in sections and not args_ns.tiny:
        with threadpool_limits(1):
            report["pipeline"] = bench_pipeline(setup.config, 2, log)
    if "dag" in sections:
        report["dag"] = bench_dag(Path.cwd(), 2, log)
    else:
        report["dag"] = {"ran": False, "error": "not requested (--tiny, --no-dag or --sections)"}
    report["loadavg_end"] = list(os.getloadavg())
    report["total_s"] = time.perf_counter() - t_start
    report["targets"] = evaluate_targets(report)
    write_json(report, args_ns.out)
    return report


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``msgutil bench``."""
    parser.add_argument("--tiny", action="store_true",
                        help="tiny in-memory setting for CI/tests (no DAG; fixed config thresholds)")
    parser.add_argument("--out", default=DEFAULT_OUT, help=f"JSON report (default {DEFAULT_OUT})")
    parser.add_argument("--config", action="append", help=f"config YAML, repeatable (default {DEFAULT_CONFIG})")
    for name in ("field", "gp", "thresholds"):
        parser.add_argument(f"--{name}", help=f"default: <output.dir>/{OUTPUT_FILES[name]}")
    parser.add_argument("--repeats", type=int, help="fast runs per method (default 5; tiny 2)")
    parser.add_argument("--reference-methods", nargs="+", metavar="METHOD",
                        help="methods to run on the slow reference (default: every method)")
    parser.add_argument("--dag", action=argparse.BooleanOptionalAction, default=None,
                        help="time the full default DAG (default: on, off with --tiny)")
    parser.add_argument("--sections", nargs="+", choices=SECTIONS, help="run only these sections (default all)")


def command(args_ns) -> int:
    """Entry point of ``msgutil bench``: run, write JSON, print the summary; always 0 unless it crashes."""
    report = run_bench(args_ns, log=lambda msg: print(msg, flush=True))
    print()
    print(summary_text(report))
    print(f"\nwrote {args_ns.out}")
    return 0

