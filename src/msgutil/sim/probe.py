"""Users' methods tried on a short synthetic mission, before any job runs.

``check_methods`` gives each method of ``experiment.custom_methods`` (``controls.UserMethod``)
the calls of a short mission on a 4 x 4 grid of 2 x 2 footprints (``probe_mission``:
PROBE_ROBOTS robots taking PROBE_ROUNDS turns each, every call for one teammate, believed
to hold nothing or the teammate's own data), as a fresh copy each time, the way missions
get it: mission A, another mission B, then A again. A ``ConfigError`` naming
``experiment.custom_methods.<name>`` refuses a method that

- cannot be made for a mission (a class that needs arguments, an instance that cannot be
  deep-copied), raises, or returns something that is no utility (not a number, NaN, < 0);
- returns other utilities on the second run of A: it keeps state from one mission to the
  next outside its fresh copy, so its cells would depend on how the cells were batched;
- returns inf for every probed message: it always sends, so no threshold can be calibrated.

A method costing more than SLOW_MULTIPLE times the paper's Action per call on the same
mission (timed beside each of its runs, so under the same load) is warned about, with the time its calls alone project for a cell of the
configuration. It takes tens of milliseconds; the workflow calls it when it reads the
configuration (every output root's), the Python API in ``msgutil.load_config`` and
``msgutil.load_run`` and ``msgutil simulate`` after loading theirs.

A probe cannot prove a method right: one that fails only on some fields or steps still
fails at run time, where the error names the cell, step and robot (``msgutil.sim.mission``),
and state that changes its utilities only after more calls than the probe makes is not seen.
"""

from __future__ import annotations

import functools
import math
import time
import warnings

import numpy as np
from threadpoolctl import threadpool_limits

from msgutil.config import ConfigError
from msgutil.data.field import synthetic
from msgutil.sim.controls import MethodError, UserMethod
from msgutil.sim.gp import Hyper, Lattice, LatticeGP
from msgutil.sim.objective import Objective
from msgutil.sim.planner import Grid
from msgutil.sim.utility import Context, Message, Teammate, action

PROBE_GRID, PROBE_FOOTPRINT = 4, 2
PROBE_ROBOTS, PROBE_ROUNDS = 3, 3  # steps 0 to 8
PROBE_HYPER = Hyper(length_scale_m=8.0, signal_var=0.05, mean=0.5, noise_var=0.05**2)
SLOW_MULTIPLE = 10  # a method costing more per call than this many Action calls is warned about
STATE_ADVICE = ("write it as a class that sets up its state in __init__: every mission gets a fresh instance "
                "(docs/extending.md, \"A method's state\")")


@functools.cache
def _scene(seed: int = 0):
    """(field, grid, objective) of the probe: a synthetic field, cached per process and seed."""
    field = synthetic(PROBE_GRID, PROBE_FOOTPRINT, (16.0, 16.0), seed=seed)
    grid = Grid(field.cell_valid, field.footprint, field.cell_centres("m"))
    return field, grid, Objective([0.1, 0.5, 0.9], field.valid_points(), 1e-6)


def probe_step():
    """(ctx, msg, own_before, mates): robot 0 measured cell (1, 1) at step 0, its own model
    holds one earlier measurement, and it believes teammate 1 holds nothing and teammate
    2 that measurement (fresh objects at each call, so one probe cannot change another)."""
    field, grid, objective = _scene()
    prior = LatticeGP(Lattice(field.x_m, field.y_m, PROBE_HYPER))
    earlier = grid.points((0, 0))
    own_before = prior.extend(*earlier, field.values[earlier])
    rows, cols = grid.points((1, 1))
    msg = Message(0, (1, 1), rows, cols, field.values[rows, cols], step=0)
    mates = [Teammate((2, 2), prior), Teammate((0, 1), own_before)]
    return Context(grid, objective, 1e-9, seed=0, n_robots=PROBE_ROBOTS), msg, own_before, mates


@functools.cache
def _plan(seed: int):
    """(ctx, turns) of ``probe_mission(seed)``: each turn (msg fields, own model before,
    [(teammate's cell, believed model)]); models are immutable, so they are built once."""
    field, grid, objective = _scene(seed)
    prior = LatticeGP(Lattice(field.x_m, field.y_m, PROBE_HYPER))
    cells = [tuple(c) for c in np.argwhere(field.cell_valid).tolist()]  # (row, col) of ints, as a mission's
    rng = np.random.default_rng(seed)
    where = [cells[k] for k in rng.integers(len(cells), size=PROBE_ROBOTS)]
    models = [prior] * PROBE_ROBOTS
    turns = []
    for t in range(PROBE_ROBOTS * PROBE_ROUNDS):
        i = t % PROBE_ROBOTS
        where[i] = cells[rng.integers(len(cells))]
        rows, cols = grid.points(where[i])
        fields = (i, where[i], rows, cols, field.values[rows, cols], t)
        beliefs = [(where[j], models[j] if (t + j) % 2 else prior) for j in range(PROBE_ROBOTS) if j != i]
        turns.append((fields, models[i], beliefs))
        models[i] = models[i].extend(rows, cols, field.values[rows, cols])
    return Context(grid, objective, 1e-9, seed=seed, n_robots=PROBE_ROBOTS), turns


def probe_mission(seed: int = 0) -> list[tuple]:
    """The calls (ctx, msg, own_before, mate) of a short mission on the probe's field of
    ``seed``: at step t robot i = t mod PROBE_ROBOTS measures a cell drawn from ``seed``, and
    is asked about each teammate j in turn, believed to hold nothing or j's own data
    (alternately); PROBE_ROBOTS * PROBE_ROUNDS * (PROBE_ROBOTS - 1) calls, with a fresh
    message and teammates at each call of this function."""
    ctx, turns = _plan(seed)
    calls = []
    for fields, own_before, beliefs in turns:
        msg = Message(*fields)
        calls += [(ctx, msg, own_before, Teammate(cell, model)) for cell, model in beliefs]
    return calls


def _replay(method, seed: int) -> tuple[list[float], float]:
    """(utilities, seconds) of ``method`` (a fresh copy) over ``probe_mission(seed)``, with
    one BLAS thread, as in a job (``msgutil.jobs``)."""
    calls = probe_mission(seed)
    with threadpool_limits(1):
        start = time.perf_counter()
        values = [method(*call) for call in calls]
        return values, time.perf_counter() - start


def check_method(name: str, spec: str, calls_per_cell: int = 0) -> None:
    """ConfigError naming experiment.custom_methods.<name> if the method fails the probe;
    a warning if its calls alone project a cell of ``calls_per_cell`` calls past
    SLOW_MULTIPLE times Action's cost."""
    where = f"config key experiment.custom_methods.{name}"
    runs, paper = [], []  # (utilities, seconds) of A, B, A; the paper's Action's seconds beside each
    try:
        for seed in (0, 1, 0):
            runs.append(_replay(UserMethod(name, spec), seed))
            paper.append(_replay(action, seed)[1])  # under the same load as the method's run
    except MethodError as err:
        raise ConfigError(f"{where}: tried on a short synthetic mission before any job, {err}") from err.__cause__
    (first, seconds), _, (again, seconds_again) = runs
    label = f"{where} ({spec})"
    if again != first:
        k = next(k for k, pair in enumerate(zip(first, again)) if pair[0] != pair[1])
        raise ConfigError(
            f"{label}: replayed on the same short synthetic mission after another one, it returned other "
            f"utilities (call {k}: {first[k]!r}, then {again[k]!r}): it keeps state from one mission to the next "
            "outside a fresh copy of itself (in a closure, a generator, a default argument, a class attribute or "
            f"a module global), so its cells would depend on compute.cells_per_batch, --cores and the order of "
            f"the jobs; {STATE_ADVICE}")
    if all(math.isinf(value) for value in first):
        raise ConfigError(
            f"{label}: returned inf for every probed message ({len(first)} calls of a short synthetic mission): "
            "it always sends, so it has no threshold to calibrate (the built-in method always does just that)")
    per_call, paper = min(seconds, seconds_again) / len(first), min(paper) / len(first)
    if per_call > SLOW_MULTIPLE * paper:
        warnings.warn(
            f"{label}: {1e3 * per_call:.3g} ms per call on the probe's mission, {per_call / paper:.0f}x the "
            f"paper's Action there ({1e3 * paper:.3g} ms; the warning is at {SLOW_MULTIPLE}x); a cell of this "
            f"configuration calls it up to {calls_per_cell} times, so its calls alone project "
            f"{calls_per_cell * per_call:.1f} s per cell")  # not attributed to the caller: a Snakefile has no __name__


def calls_per_cell(config: dict) -> int:
    """The most calls of a method in one cell: N robots x B steps x (N - 1) teammates."""
    n = config["mission"]["n_robots"]
    return n * config["mission"]["budget"] * (n - 1)


def check_methods(*configs: dict) -> None:
    """``check_method`` for every (name, spec) of the configurations' experiment.custom_methods,
    once each, with the most calls per cell of the configurations that hold it."""
    calls: dict[tuple[str, str], int] = {}
    for cfg in configs:
        for pair in cfg["experiment"]["custom_methods"].items():
            calls[pair] = max(calls.get(pair, 0), calls_per_cell(cfg))
    for (name, spec), most in calls.items():
        check_method(name, spec, most)
