"""Cells that are identical by construction: which cell is simulated, which are derived.

A cell's trajectory (paths, step log, message counts) depends only on what its decisions
read. Two cells of one output root have the same trajectory when they differ only in what
neither reads:

- the **handshake**, if the method does not read the sender's beliefs M^j
  (``reads_beliefs`` False: Always, Never, Ego-reward, the controls): the handshake changes
  only what a sender believes a teammate holds (``msgutil.sim.mission``);
- the **quantile set**, if the method does not read it (``reads_quantiles`` False: Always,
  Never, distance, random), planning does not (it reads the quantile set when it reads
  values, planner.reads_values: its score is then the general eq. 4, whose d depends on
  Q; ``msgutil.sim.planner.planning_scores``) and the cells' thresholds are equal; no
  random stream has a quantile-set key (``msgutil.sim.streams``).

A method that does not declare an attribute is taken to read it, so a user's method is
never shared unless it says it may be (``msgutil.sim.controls``). The first cell of a group
in ``cells()`` order is simulated; every other member is derived from it: the same step
log, and the same summary with the member's handshake, quantile set and, for another
quantile set, eq. 5's final estimate over the same measurements (``pooled_mean`` and
``quantile_errors``, the computation the simulation itself ends with, so the bytes are those
of a simulation).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from msgutil.data.field import Field
from msgutil.sim.controls import reads_beliefs, reads_quantiles
from msgutil.sim.gp import Hyper, Lattice, NumericalError
from msgutil.sim.mission import MissionResult, pooled_mean, quantile_errors
from msgutil.sim.utility import get_utility


def share_key(cell, method, threshold: float | None = None, plan_reads_values: bool = False) -> tuple:
    """The key of the trajectory ``cell`` (an ``experiment.cells.Cell``) shares with every cell
    of equal key: its method and seed, plus what the method and planning read (handshake,
    quantile set) and the threshold T it is run with (None: not yet known, as when batches
    are made). ``method``: the cell's utility, ``get_utility(cell.method, custom_methods)``;
    ``plan_reads_values``: planner.reads_values (``MissionSpec.reads_values``)."""
    handshake = cell.handshake if reads_beliefs(method) else None
    quantile_set = cell.quantile_set if reads_quantiles(method) or plan_reads_values else None
    return cell.method, cell.seed, handshake, quantile_set, threshold


def groups(cells: Iterable, custom_methods: dict | None = None, threshold_of: Callable | None = None,
           plan_reads_values: bool = False) -> list[list]:
    """``cells`` grouped by ``share_key`` (groups in the order of their first cell, members in
    the given order); ``threshold_of(cell)`` gives each cell's T when it is known;
    ``plan_reads_values`` (planner.reads_values) keeps every quantile set apart. Each method
    is looked up (a user's: imported and instantiated) once."""
    out: dict[tuple, list] = {}
    methods: dict = {}
    for cell in cells:
        if cell.method not in methods:
            methods[cell.method] = get_utility(cell.method, custom_methods)
        key = share_key(cell, methods[cell.method], threshold_of(cell) if threshold_of else None, plan_reads_values)
        out.setdefault(key, []).append(cell)
    return list(out.values())


def derive(source: MissionResult, group: list, quantile_sets: dict, field: Field, hyper: Hyper):
    """(cell, result) of every cell of ``group`` from its simulated ``source`` (run with
    keep_state, so that it holds the first-hand measurements); quantile_sets: {name:
    (|Q|,)}. The pooled GP of eq. 5 is solved once for the group, only when another
    quantile set needs its quantiles."""
    pooled = None
    for cell in group:
        summary = dict(source.summary, handshake=bool(cell.handshake), quantile_set=cell.quantile_set)
        if cell.quantile_set != source.summary["quantile_set"]:
            if pooled is None:
                pooled = pooled_mean(Lattice(field.x_m, field.y_m, hyper), source.firsthand)
            quantiles = quantile_sets[cell.quantile_set]
            try:
                estimates, truth, rmse = quantile_errors(pooled, field, quantiles)
            except NumericalError as err:
                raise NumericalError(f"cell {cell.stem} (derived from {group[0].stem}): {err}") from None
            summary |= {"quantiles": [float(q) for q in quantiles], "estimates": estimates.tolist(),
                        "truth": truth.tolist(), "rmse": rmse}
        yield cell, MissionResult(source.steps, summary)
