"""One mission: initialise, explore round-robin with optional broadcasts, aggregate.

At its turn robot i senses teammates within r, plans greedily on its own GP,
moves, measures (k x k points with N(0, noise_sd^2) noise), computes the
message utility for every teammate, decides, broadcasts or not, and adds the
data to its own GP. docs/interpretations.md ("Mission order", "Beliefs of
teammates", "Network") explains the order and the belief updates.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from msgutil.data.field import Field
from msgutil.sim.gp import Hyper, Lattice, LatticeGP, NumericalError, SampleMeanGP
from msgutil.sim.controls import MethodError, send_at_atom, weighted
from msgutil.sim.network import delivered, p_estimated
from msgutil.sim.objective import Objective
from msgutil.sim.planner import Grid, plan
from msgutil.sim.streams import stream
from msgutil.sim.utility import (EVALUATE, Context, Knowledge, Message, Teammate, decide_lazily, expected_utility,
                                 get_utility, threshold_for)

MAX_LAUNCH_DRAWS = 10_000


@dataclass(frozen=True)
class MissionSpec:
    """Parameters shared by every cell (config sections mission, network, sensor, planner)."""

    n_robots: int = 4
    budget: int = 10
    spread_alpha: float = 0.2
    objective_c: float = 1e-6
    tie_rtol: float = 1e-9
    eta: float = 0.4
    radius_m: float = 15.0
    noise_sd: float = 0.05
    distance_unit: str = "m"  # unit of radius_m, 1 / eta and every robot distance: "m" or "cells"
    reads_values: bool = False  # in-mission models take the sample-mean prior (SampleMeanGP)

    @classmethod
    def from_config(cls, config: dict) -> MissionSpec:
        """The spec of a configuration, or of the keys a rule passes: the workflow passes the
        planner section only where planner.reads_values is true (workflow/rules/config.smk)."""
        m, net = config["mission"], config["network"]
        return cls(
            n_robots=m["n_robots"],
            budget=m["budget"],
            spread_alpha=m["spread_alpha"],
            objective_c=m["objective_c"],
            tie_rtol=m["tie_rtol"],
            eta=net["eta"],
            radius_m=net["radius_m"],
            noise_sd=config["sensor"]["noise_sd"],
            distance_unit=net["distance_unit"],
            reads_values=config.get("planner", {}).get("reads_values", False),
        )


class Robot(Knowledge):
    """A robot's true cell, own GP (first-hand + received data), beliefs of teammates and path."""

    def __init__(self, cell: tuple[int, int], model: LatticeGP, mates: dict[int, Teammate]):
        super().__init__(model)
        self.cell = cell
        self.mates = mates
        self.path = [cell]


@dataclass
class MissionResult:
    """steps: one dict per global step (see ``run_mission``); summary: the cell's outcome.

    robots (final Robot states) and firsthand ((rows, cols, y) per global step)
    are kept only with ``run_mission(..., keep_state=True)`` (tests).
    """

    steps: list[dict]
    summary: dict
    robots: list[Robot] | None = None
    firsthand: list[tuple[np.ndarray, np.ndarray, np.ndarray]] | None = None


def grid_of(field: Field, distance_unit: str = "m") -> Grid:
    """The planner's view of a field, cell distances in distance_unit ("m" or "cells")."""
    return Grid(field.cell_valid, field.footprint, field.cell_centres(distance_unit))


def launch_cells(cell_valid: np.ndarray, n_robots: int, spread_alpha: float, seed: int) -> list[tuple[int, int]]:
    """Distinct valid start cells, uniform in a square of side ceil(alpha G) around a seeded launch cell."""
    rng = stream(seed, "launch")
    valid = np.argwhere(cell_valid)
    side = math.ceil(spread_alpha * max(cell_valid.shape))
    for _ in range(MAX_LAUNCH_DRAWS):
        r, c = valid[rng.integers(len(valid))]
        r0, c0 = r - (side - 1) // 2, c - (side - 1) // 2
        inside = valid[
            (valid[:, 0] >= r0) & (valid[:, 0] < r0 + side) & (valid[:, 1] >= c0) & (valid[:, 1] < c0 + side)
        ]
        if len(inside) >= n_robots:
            chosen = inside[rng.choice(len(inside), n_robots, replace=False)]
            return [(int(a), int(b)) for a, b in chosen]
    raise ValueError(
        f"no launch square of side {side} cells holds {n_robots} valid cells; "
        "lower mission.n_robots or raise mission.spread_alpha"
    )


def final_estimate(
    lattice: Lattice, measurements, field: Field, quantiles, gp_class=LatticeGP
) -> tuple[np.ndarray, np.ndarray, float, float]:
    """eq. 5: quantiles of the GP pooling every (rows, cols, y) measurement over X#.

    Returns (estimates (|Q|,), truth (|Q|,), quantile RMSE, field RMSE): the paper's
    error and the added field-error reading (``field_error``) of the same pooled mean.
    """
    pooled = pooled_mean(lattice, measurements, gp_class)
    return *quantile_errors(pooled, field, quantiles), field_error(pooled, field)


def pooled_mean(lattice: Lattice, measurements, gp_class=LatticeGP) -> np.ndarray:
    """(ny, nx) posterior mean over X# of the GP pooling every (rows, cols, y) measurement."""
    rows, cols, y = (np.concatenate(parts) for parts in zip(*measurements))
    return gp_class.pooled_mean_lattice(lattice, rows, cols, y)


def quantile_errors(pooled: np.ndarray, field: Field, quantiles) -> tuple[np.ndarray, np.ndarray, float]:
    """The quantiles of ``pooled`` (ny, nx) over the valid points against the field's:
    (estimates (|Q|,), truth (|Q|,), RMSE)."""
    valid = field.valid_points()
    estimates = np.quantile(pooled[valid], quantiles)
    truth = np.quantile(field.values[valid], quantiles)
    rmse = float(np.sqrt(np.mean((estimates - truth) ** 2)))
    if not np.isfinite(rmse):
        raise NumericalError(f"RMSE is {rmse} (estimates {estimates.tolist()}, truth {truth.tolist()})")
    return estimates, truth, rmse


def field_error(pooled: np.ndarray, field: Field) -> float:
    """RMSE of ``pooled`` (ny, nx) against the field over every valid point of X#: an added
    reading of eq. 5's final estimate beside the paper's quantile RMSE (docs/interpretations.md)."""
    valid = field.valid_points()
    rmse = float(np.sqrt(np.mean((pooled[valid] - field.values[valid]) ** 2)))
    if not np.isfinite(rmse):
        raise NumericalError(f"field RMSE is {rmse}")
    return rmse


def check_counts(summary: dict, method: str) -> None:
    """Raise RuntimeError unless successful <= attempted <= (N-1) N B, with Always at the bound and Never at 0."""
    n, budget = summary["n_robots"], summary["budget"]
    attempted, successful, bound = summary["attempted"], summary["successful"], (n - 1) * n * budget
    wrong = not 0 <= successful <= attempted <= bound
    wrong |= (method == "always" and attempted != bound) or (method == "never" and attempted != 0)
    if wrong:
        raise RuntimeError(
            f"method {method}, seed {summary['seed']}: impossible message counts: successful {successful}, "
            f"attempted {attempted}, (N-1) N B = {bound}"
        )


def run_mission(
    field: Field,
    hyper: Hyper,
    spec: MissionSpec,
    method: str,
    quantiles,
    seed: int,
    handshake: bool = False,
    threshold: float | None = None,
    record: tuple[str, ...] = (),
    *,
    gp_class=LatticeGP,
    objective_class=Objective,
    utilities: Mapping | None = None,
    custom_methods: Mapping | None = None,
    keep_state: bool = False,
    evaluate: str = "all",
) -> MissionResult:
    """Simulate one cell.

    method: utility deciding the broadcasts against threshold T (None: the
    baselines' own, 0 for Always and inf for Never; required otherwise); record: further utilities whose
    expected value U_<name> is logged at every step without affecting decisions
    (calibration). Each step dict holds step, robot, row, col, u_<j> per
    teammate (NaN for the robot itself), utility (U), sent, attempted,
    successful, reached ("0,2": receivers reached), plus U_<name> and the
    per-teammate u_<name>_<j> for record.

    gp_class, objective_class and utilities (a name -> utility mapping replacing
    the registry) let tests run the same mission on the slow reference
    implementation (msgutil.sim.reference). With spec.reads_values every in-mission
    model (a robot's own and its beliefs of teammates) is a SampleMeanGP, so planning
    scores moves by the general eq. 4 (``msgutil.sim.planner.planning_scores``); the
    final estimate (eq. 5) stays gp_class's, which must then be LatticeGP.
    custom_methods ({name: 'module:attr'}, config experiment.custom_methods) names
    users' own methods; keep_state keeps the final robots and the first-hand
    measurements in the result.

    evaluate (``msgutil.sim.utility.EVALUATE``) says what the caller reads of the deciding
    method's utilities, and so which of them are computed (``decide_lazily``): "all"
    (every u_<j> and U), "infinite" (U exactly where it is finite, and whether it is
    infinite) or "decision" (only what the decision needs: U is NaN where the utilities
    computed already prove U >= T). A u_<j> that was not computed is NaN in the step log,
    as is U where it is not known; a distance_a<..> setting, whose rule reads U = T,
    computes at least "infinite". The paths, counts, decisions and RMSE do not depend on
    it: a call that is skipped leaves behind what the built-in utilities' calls would
    have (``skip_effects``), so every later model is built as it would have been. The
    recorded utilities (``record``) are always computed for every teammate.
    """
    if evaluate not in EVALUATE:
        raise ValueError(f"evaluate must be one of {', '.join(EVALUATE)}, not {evaluate!r}")
    if utilities is None:
        def lookup(name):
            return get_utility(name, custom_methods)
    else:
        lookup = utilities.__getitem__
    utility = lookup(method)
    if threshold is None:
        threshold = threshold_for(method, {}, custom_methods or ())
    recorded = {name: lookup(name) for name in record}
    atom = send_at_atom(method)
    if atom is not None and evaluate == "decision":  # the atom's rule reads U == T
        evaluate = "infinite"
    skip_effects = getattr(utility, "skip_effects", None)
    lattice = Lattice(field.x_m, field.y_m, hyper)
    grid = grid_of(field, spec.distance_unit)
    ctx = Context(grid, objective_class(quantiles, field.valid_points(), spec.objective_c), spec.tie_rtol, int(seed), spec.n_robots)
    if spec.reads_values and gp_class is not LatticeGP:
        raise ValueError(f"spec.reads_values needs gp_class LatticeGP, not {gp_class.__name__}")
    prior = (SampleMeanGP if spec.reads_values else gp_class)(lattice)
    starts = launch_cells(field.cell_valid, spec.n_robots, spec.spread_alpha, seed)
    n = spec.n_robots
    robots = [
        Robot(starts[i], prior, {j: Teammate(starts[j], prior) for j in range(n) if j != i})
        for i in range(n)
    ]
    firsthand = []
    steps = []
    attempted = successful = 0
    where = f"method {method}, quantiles {[float(q) for q in quantiles]}, seed {seed}, handshake {handshake}"
    try:
        for t in range(n * spec.budget):
            i, k = t % n, t // n
            me = robots[i]
            for j, mate in me.mates.items():
                if grid.distance(me.cell, robots[j].cell) <= spec.radius_m:
                    mate.cell = robots[j].cell
            me.cell = plan(me.model, me.cell, grid, ctx.objective, spec.tie_rtol, lambda: stream(seed, "ties", i, k))
            me.path.append(me.cell)
            rows, cols = grid.points(me.cell)
            noise = stream(seed, "noise", i, k).normal(0.0, spec.noise_sd, len(rows))
            msg = Message(i, me.cell, rows, cols, field.values[rows, cols] + noise, t)
            firsthand.append((rows, cols, msg.y))

            mates = sorted(me.mates)
            p_est = np.array([p_estimated(grid.distance(me.cell, me.mates[j].cell), spec.eta, spec.radius_m) for j in mates])
            if mates:
                u, expected, send = decide_lazily(lambda k: utility(ctx, msg, me.model, me.mates[mates[k]]),
                                                  p_est if weighted(utility) else np.ones_like(p_est), threshold, evaluate)
                if skip_effects is not None:
                    for k in np.flatnonzero(np.isnan(u)).tolist():
                        skip_effects(ctx, msg, me.model, me.mates[mates[k]])
            else:
                u, expected, send = np.zeros(0), 0.0, False
            if send and atom is not None and expected == threshold:  # distance at its atom: send with probability s
                send = bool(stream(seed, "atom_control", t, i).random() < atom)
            row = {"step": t, "robot": i, "row": me.cell[0], "col": me.cell[1]}
            row.update({f"u_{j}": (u[mates.index(j)] if j in me.mates else math.nan) for j in range(n)})
            row.update({"utility": expected, "sent": send})
            for name, fn in recorded.items():
                values = np.array([fn(ctx, msg, me.model, me.mates[j]) for j in mates])
                weights = p_est if weighted(fn) else np.ones_like(p_est)
                row[f"U_{name}"] = expected_utility(values, weights) if mates else math.nan
                row.update({f"u_{name}_{j}": (values[mates.index(j)] if j in me.mates else math.nan) for j in range(n)})

            me.receive(msg)
            reached = []
            if send:
                for j in mates:
                    other = robots[j]
                    distance = grid.distance(me.cell, other.cell)
                    got_it = delivered(stream(seed, "comms", t, i, j).random(), distance, spec.eta, spec.radius_m)
                    if got_it:
                        reached.append(j)
                        other.receive(msg)
                        other.mates[i].cell = me.cell
                        other.mates[i].receive(msg)
                    if (got_it if handshake else distance <= spec.radius_m):
                        me.mates[j].receive(msg)
                attempted += len(mates)
                successful += len(reached)
            row.update(
                {
                    "attempted": len(mates) if send else 0,
                    "successful": len(reached),
                    "reached": ",".join(map(str, reached)),
                }
            )
            steps.append(row)

        estimates, truth, rmse, field_rmse = final_estimate(lattice, firsthand, field, quantiles, gp_class)
    except NumericalError as err:
        step = f"step {t} (robot {i})" if len(steps) < n * spec.budget else "final estimate"
        raise NumericalError(f"{where}, {step}: {err}") from None
    except MethodError as err:  # a user's method (controls.UserMethod): keep what it raised as the cause
        raise MethodError(f"{where}, step {t} (robot {i}): {err}") from err.__cause__
    summary = {
        "method": method,
        "quantiles": [float(q) for q in quantiles],
        "seed": int(seed),
        "handshake": bool(handshake),
        "threshold": float(threshold),
        "attempted": int(attempted),
        "successful": int(successful),
        "rmse": rmse,
        "field_rmse": field_rmse,
        "estimates": estimates.tolist(),
        "truth": truth.tolist(),
        "paths": [[list(c) for c in r.path] for r in robots],
        "n_robots": n,
        "budget": spec.budget,
    }
    check_counts(summary, method)
    if keep_state:
        return MissionResult(steps, summary, robots, firsthand)
    return MissionResult(steps, summary)
