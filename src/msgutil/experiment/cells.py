"""The experiment: every method x quantile set x seed cell, with and without handshake.

Also the file formats that connect the pipeline's stages: calibrated GP
hyperparameters and thresholds (YAML) and one JSON summary plus one CSV step
log per cell (``msgutil.experiment.collect.collect`` gathers them into tables).
"""

from __future__ import annotations

import csv
from dataclasses import dataclass

import numpy as np

from msgutil.config import ConfigError
from msgutil.data.field import Field
from msgutil.experiment import sharing
from msgutil.files import atomic_path, read_yaml, write_json
from msgutil.sim.gp import Hyper, NumericalError
from msgutil.sim.mission import MissionResult, MissionSpec, run_mission
from msgutil.sim.controls import MethodError, random_name
from msgutil.sim.utility import THRESHOLD_METHODS, THRESHOLD_NAMES, threshold_for

CELL_KEYS = ["method", "quantile_set", "seed", "handshake"]
HANDSHAKE_DIR = {False: "no_handshake", True: "handshake"}


@dataclass(frozen=True)
class Cell:
    """One simulated configuration."""

    method: str
    quantile_set: str
    seed: int
    handshake: bool

    @property
    def stem(self) -> str:
        """Relative path stem, e.g. extrema/action/no_handshake/seed0."""
        return f"{self.quantile_set}/{self.method}/{HANDSHAKE_DIR[self.handshake]}/seed{self.seed}"


def control_methods(config: dict) -> list[str]:
    """The cell method names of the controls and users' methods, in this order: distance,
    random_p<100 p> per experiment.random_probabilities, then experiment.custom_methods."""
    exp = config["experiment"]
    out = ["distance"] if "distance" in exp["controls"] else []
    if "random" in exp["controls"]:
        out += [random_name(p) for p in exp["random_probabilities"]]
    return out + list(exp["custom_methods"])


def calibrated_controls(config: dict) -> list[str]:
    """The controls and users' methods whose threshold the calibration sets (not random):
    reads experiment.controls and experiment.custom_methods only."""
    exp = config["experiment"]
    return (["distance"] if "distance" in exp["controls"] else []) + list(exp["custom_methods"])


def cells(config: dict) -> list[Cell]:
    """Every cell of the experiment in a fixed order; Never has no handshake twin; the
    controls and users' methods (``control_methods``) run without handshake only."""
    exp = config["experiment"]
    out = []
    for quantile_set in exp["quantile_sets"]:
        for method in exp["methods"]:
            for handshake in exp["handshake"]:
                if method == "never" and handshake:
                    continue
                out.extend(Cell(method, quantile_set, seed, handshake) for seed in exp["seeds"])
        for method in control_methods(config):
            out.extend(Cell(method, quantile_set, seed, False) for seed in exp["seeds"])
    return out


def shared_groups(config: dict) -> list[list[Cell]]:
    """The cells of ``cells(config)`` in groups that share a trajectory (``sharing.groups``):
    one cell of each group is simulated and the others derived."""
    plan_reads_values = MissionSpec.from_config(config).reads_values
    return sharing.groups(cells(config), config["experiment"]["custom_methods"], plan_reads_values=plan_reads_values)


def stage_groups(config: dict) -> list[list[list[Cell]]]:
    """``shared_groups(config)`` split by stage of seeds: the groups of the first stage's
    seeds (below study.seeds), then those of a second stage's (docs/interpretations.md,
    "Second stage of seeds"); a stage without cells is left out."""
    first, groups = config["study"]["seeds"], shared_groups(config)
    stages = [[g for g in groups if g[0].seed < first], [g for g in groups if g[0].seed >= first]]
    return [stage for stage in stages if stage]


def batches(config: dict, per_batch: int | None = None) -> list[list[Cell]]:
    """The cells of ``cells(config)`` in jobs of at most ``per_batch`` (default
    compute.cells_per_batch) simulated cells.

    The cells that share a trajectory (``shared_groups``) stay in one batch, where one of
    them is simulated and the others derived. Each stage of seeds (``stage_groups``) has
    batches of its own, so a second stage leaves the first stage's batches, and so its
    cells, as they were. Within a stage, group i goes to batch i mod n (n the stage's
    number of batches), so every batch mixes methods and the batches cost about the same.
    """
    size = per_batch or config["compute"]["cells_per_batch"]
    out = []
    for stage in stage_groups(config):
        n = -(-len(stage) // size)
        out += [[cell for group in stage[b::n] for cell in group] for b in range(n)]
    return out


def budget_batch_sizes(roots: dict[str, tuple[list[int], int]], budget: int, other_jobs: int) -> dict[str, int]:
    """{root: simulated cells per batch} under which the batches of ``roots`` ({root:
    (simulated cells of each stage of seeds, compute.cells_per_batch)}) and ``other_jobs``
    jobs number at most ``budget`` (compute.job_budget): each root's own cells_per_batch
    where that fits, else for every root the larger of its own and the smallest common
    size that fits.

    Raises ConfigError naming compute.job_budget when one batch per stage of every root
    does not fit.
    """
    def jobs(size: int) -> int:
        return sum(-(-simulated // max(per_batch, size)) for stages, per_batch in roots.values() for simulated in stages)

    slots = budget - other_jobs
    low, high = 1, max((simulated for stages, _ in roots.values() for simulated in stages), default=1)
    if jobs(high) > slots:
        raise ConfigError(
            f"config key compute.job_budget: {budget} jobs cannot hold the study and the frontier, which need "
            f"at least {other_jobs + jobs(high)}: {other_jobs} besides their cells and one batch for each stage "
            f"of seeds of their output roots with cells ({jobs(high)})")
    while low < high:  # the smallest size that fits (jobs(size) never grows with size)
        mid = (low + high) // 2
        low, high = (low, mid) if jobs(mid) <= slots else (mid + 1, high)
    return {root: max(per_batch, low) for root, (_, per_batch) in roots.items()}


def cell_from_stem(stem: str) -> Cell:
    """The inverse of ``Cell.stem``: 'extrema/action/no_handshake/seed0' -> Cell."""
    quantile_set, method, handshake, seed = stem.split("/")
    if handshake not in HANDSHAKE_DIR.values() or not seed.startswith("seed"):
        raise ValueError(f"not a cell stem: {stem!r}")
    return Cell(method, quantile_set, int(seed.removeprefix("seed")), handshake == HANDSHAKE_DIR[True])


def hyper_from_config(config: dict) -> Hyper:
    """The fixed GP hyperparameters of config (gp.source: fixed, or the fit's initial guess)."""
    gp = config["gp"]
    return Hyper(gp["length_scale_m"], gp["signal_var"], gp["mean"], config["sensor"]["noise_sd"] ** 2)


def read_hyper(path) -> Hyper:
    """Hyper from a gp.yaml written by ``write_yaml`` (keys of Hyper plus provenance)."""
    data = read_yaml(path)
    return Hyper(data["length_scale_m"], data["signal_var"], data["mean"], data["noise_var"])


def read_thresholds(path, quantile_set: str | None = None) -> dict:
    """{'reward': T_rw, 'ego_reward': T_ego} from a thresholds.yaml, plus 'action' when
    every method was calibrated on its own runs: the quantile set's own thresholds when
    they were calibrated per set, else the pooled ones."""
    data = read_yaml(path)
    source = data.get("by_quantile_set", {}).get(quantile_set, data)
    out = {name: source[name] for name in THRESHOLD_NAMES if name in source}  # the frontier's controls root has none
    extra = [*THRESHOLD_METHODS, *data.get("controls", ())]
    return out | {name: source[name] for name in extra if name in source}


def run_mission_for(config: dict, field: Field, hyper: Hyper, threshold: float, cell: Cell,
                    keep_state: bool = False, evaluate: str = "all") -> MissionResult:
    """Simulate one cell with the given hyperparameters and message threshold T; ``evaluate``:
    which of the method's utilities the caller reads (``msgutil.sim.mission.run_mission``)."""
    quantiles = config["experiment"]["quantile_sets"][cell.quantile_set]
    spec = MissionSpec.from_config(config)
    try:
        result = run_mission(field, hyper, spec, cell.method, quantiles, cell.seed, cell.handshake, threshold,
                             custom_methods=config["experiment"].get("custom_methods"), keep_state=keep_state,
                             evaluate=evaluate)
    except NumericalError as err:
        raise NumericalError(f"cell {cell.stem}: {err}") from None
    except MethodError as err:
        raise MethodError(f"cell {cell.stem}: {err}") from err.__cause__
    result.summary["quantile_set"] = cell.quantile_set
    return result


def run_cell(config: dict, field: Field, hyper: Hyper, thresholds: dict, cell: Cell) -> MissionResult:
    """Simulate one cell with the calibrated thresholds {'reward', 'ego_reward'}."""
    return run_mission_for(config, field, hyper, threshold_for(cell.method, thresholds), cell)


def simulate_batch(config: dict, field_npz, gp_yaml, thresholds_yaml, batch: list[Cell], out_jsons, out_steps,
                   share: bool = True, evaluate: str = "all") -> None:
    """The pipeline's simulate stage: run a batch of cells from the calibration files and write
    each; of the cells that share a trajectory (``sharing``) one is simulated and the others
    derived (share=False simulates every cell, which tests compare against). ``evaluate``:
    what the root's outputs read of each method's own utilities in the step logs
    (``msgutil.sim.mission.run_mission``; the workflow passes "infinite" for a frontier root,
    whose table reads which messages had infinite U, and "decision" for every other root)."""
    fld, hyper = Field.load(field_npz), read_hyper(gp_yaml)
    thresholds = {q: read_thresholds(thresholds_yaml, q) for q in {cell.quantile_set for cell in batch}}
    outputs = dict(zip(batch, zip(out_jsons, out_steps, strict=True)))

    def threshold_of(cell: Cell) -> float:
        return threshold_for(cell.method, thresholds[cell.quantile_set])

    custom = config["experiment"].get("custom_methods")  # a batch's config holds only its cells' methods
    plan_reads_values = MissionSpec.from_config(config).reads_values
    for group in sharing.groups(batch, custom, threshold_of, plan_reads_values) if share else [[cell] for cell in batch]:
        source = run_mission_for(config, fld, hyper, threshold_of(group[0]), group[0], keep_state=len(group) > 1,
                                 evaluate=evaluate)
        for cell, result in sharing.derive(source, group, config["experiment"]["quantile_sets"], fld, hyper):
            write_cell(result, *outputs[cell])


def write_cell(result: MissionResult, json_path, steps_path) -> None:
    """The summary as JSON and the step log as CSV (both byte-stable)."""
    with atomic_path(steps_path) as tmp, open(tmp, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(result.steps[0]), lineterminator="\n")
        writer.writeheader()
        writer.writerows({k: _csv_value(v) for k, v in step.items()} for step in result.steps)
    write_json(result.summary, json_path)


def _csv_value(value):
    """Floats in shortest round-trip form (repr), everything else as str() would."""
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    return value.item() if isinstance(value, np.generic) else value
