"""A finished pipeline run, read back: what its cells were simulated with.

``load_run(root, *config_paths)`` finds ``root`` among the output roots of the
configuration (the replication's output.dir, a study point, a match candidate or a
frontier root) and reads what the root's cell jobs read: the field
(``field/field.npz``), the fitted GP hyperparameters (``calibration/gp.yaml``) and the
calibrated thresholds (``calibration/thresholds.yaml``; a frontier root reads its
point's field and GP and its own ``thresholds.yaml``, as ``workflow/rules/paths.smk``
``cell_sources``). ``Run.run_one_mission`` then simulates a cell as the pipeline did,
so its summary and step log are the bytes of the pipeline's cell files.

A run made with users' methods records the SHA-256 of each one's source
(``method_sources`` in the calibration/thresholds.yaml of the root its field is read from,
``msgutil.sim.controls.source_hash``). ``load_run`` refuses a run whose recorded hash is
not the importable code's, naming the method and both hashes: it would simulate other
cells than the run's. ``current_code=True`` accepts today's code instead.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from msgutil import config as config_mod
from msgutil.data.field import Field
from msgutil.experiment.cells import Cell, read_hyper, read_thresholds, run_mission_for
from msgutil.files import read_yaml
from msgutil.sim.controls import source_hash
from msgutil.sim.gp import Hyper
from msgutil.sim.mission import MissionResult
from msgutil.sim.probe import check_methods
from msgutil.sim.utility import threshold_for


@dataclass
class Run:
    """A finished run's output root and what its cells read.

    config: the root's validated configuration; field: its ``Field``; hyper: the GP
    hyperparameters its missions used (calibration/gp.yaml, the pilot fit or the config's
    fixed values); thresholds_path: the thresholds file its cells read; evaluate: which of
    a method's utilities its cell jobs computed (``msgutil.sim.mission.run_mission``):
    "infinite" in a frontier root, "decision" elsewhere (workflow/rules/simulate.smk).
    """

    root: Path
    config: dict
    field: Field
    hyper: Hyper
    thresholds_path: Path
    evaluate: str = "decision"

    def thresholds(self, quantile_set: str | None = None) -> dict:
        """{name: T} the cells of ``quantile_set`` (default: the first set) read:
        'reward', 'ego_reward', and each calibrated control's and user's method's own."""
        return read_thresholds(self.thresholds_path, quantile_set or self.quantile_sets[0])

    @property
    def quantile_sets(self) -> list[str]:
        return list(self.config["experiment"]["quantile_sets"])

    def threshold(self, method: str, quantile_set: str | None = None) -> float:
        """T of ``method``'s cells of ``quantile_set`` (``msgutil.sim.utility.threshold_for``)."""
        return threshold_for(method, self.thresholds(quantile_set), self.config["experiment"]["custom_methods"])

    def run_one_mission(self, method: str, seed: int, quantile_set: str | None = None,
                        handshake: bool = False, evaluate: str | None = None) -> MissionResult:
        """The cell (method, quantile set, seed, handshake) as the pipeline simulated it;
        ``evaluate="all"`` computes every utility its step log would leave out (nan)."""
        cell = Cell(method, quantile_set or self.quantile_sets[0], int(seed), bool(handshake))
        return run_mission_for(self.config, self.field, self.hyper, self.threshold(method, cell.quantile_set), cell,
                               evaluate=evaluate or self.evaluate)


def output_roots(config: dict) -> dict:
    """{output root: (validated configuration, root its field and GP are read from)} of every
    root a configuration writes (the workflow's ROOTS)."""
    points = config_mod.study_points(config)
    roots = {config["output"]["dir"]: config}
    for group in (points, config_mod.match_candidates(config), config_mod.match_team_candidates(config)):
        roots |= {cfg["output"]["dir"]: cfg for cfg in group.values()}
    out = {root: (cfg, root) for root, cfg in roots.items()}
    return out | {root: (cfg, point) for root, (point, _, cfg) in config_mod.frontier_roots(config, points).items()}


def _matches(root: Path, configured: str) -> bool:
    """Whether directory ``root`` is the configured output root (an absolute one, or a
    relative one that ``root`` ends with: the run may have been made elsewhere)."""
    configured = Path(configured)
    if configured.is_absolute():
        return root == configured.resolve()
    return root.parts[-len(configured.parts):] == configured.parts


class ChangedMethodError(ValueError):
    """A user's method's source is not the one a run recorded (``check_sources``)."""


def check_sources(config: dict, thresholds_yaml: Path) -> None:
    """ChangedMethodError naming the first user's method of ``config`` whose source hash
    today is not the one ``thresholds_yaml`` recorded under method_sources (or that it
    recorded none for), with both hashes."""
    recorded = read_yaml(thresholds_yaml).get("method_sources", {})
    for name, spec in config["experiment"]["custom_methods"].items():
        today, then = source_hash(spec), recorded.get(name, "none recorded")
        if today != then:
            raise ChangedMethodError(
                f"experiment.custom_methods.{name} ({spec}): the run's cells were made with source SHA-256 {then} "
                f"({thresholds_yaml}, method_sources) but the importable code's is {today}, so the cells simulated "
                "now would differ from the run's; rerun the pipeline (it reruns what calls the method), restore that "
                "code, or pass current_code=True to simulate with today's code")


def load_run(root, *config_paths, overrides: dict | None = None, current_code: bool = False) -> Run:
    """The finished run in ``root``, made with the configuration ``config_paths`` (default
    config/config.yaml) plus ``overrides``: raises ValueError if ``root`` is none of its
    output roots, FileNotFoundError if a file the cells read is missing, and
    ChangedMethodError (a ValueError) if a user's method's source is not the run's, unless
    ``current_code``."""
    config = config_mod.load(*(config_paths or (config_mod.DEFAULT_CONFIG,)))
    if overrides:
        config = config_mod.validate(config_mod.deep_merge(config, overrides))
    check_methods(config)
    root = Path(root).resolve()
    roots = output_roots(config)
    matching = sorted((name for name in roots if _matches(root, name)), key=lambda name: len(Path(name).parts))
    if not matching:
        raise ValueError(f"{root} is not an output root of this configuration; its roots: {', '.join(roots)}")
    name = matching[-1]
    base = Path.cwd() if Path(name).is_absolute() else root.parents[len(Path(name).parts) - 1]
    cfg, source = roots[name]
    frontier = source != name
    source = base / source  # an absolute source stays itself
    thresholds = root / ("thresholds.yaml" if frontier else "calibration/thresholds.yaml")
    for path in (source / "field/field.npz", source / "calibration/gp.yaml", thresholds):
        if not path.exists():
            raise FileNotFoundError(f"{path} not found: {root} is not a finished run (run the pipeline first)")
    if not current_code:
        check_sources(cfg, source / "calibration/thresholds.yaml")
    return Run(root, cfg, Field.load(source / "field/field.npz"), read_hyper(source / "calibration/gp.yaml"), thresholds,
               "infinite" if frontier else "decision")
