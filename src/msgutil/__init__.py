"""msgutil: replication of message-utility estimation for decentralized multirobot teams.

``__version__`` is the installed distribution's version (pyproject.toml), so the
replication report names the code that produced it.

The public Python API for notebooks (docs/api.md), imported lazily so that
``import msgutil`` stays cheap:

- ``load_config(*paths, overrides=None)``: a validated configuration (defaults filled in);
- ``build_field(config, raster=None, workdir=None)``: the field on the lattice from
  ``field.raster`` (or the synthetic scene, written under ``workdir``);
- ``run_one_mission(config, field, method, seed, ...)``: one simulated cell
  (``MissionResult``: ``summary`` and per-step ``steps``);
- ``collect_cells(root)``: a run's cells (``<root>/cells/**/*.json``) as a DataFrame;
- ``load_run(root, *paths, overrides=None, current_code=False)``: a finished run's
  configuration, field, fitted GP hyperparameters and calibrated thresholds
  (``msgutil.experiment.runs.Run``), whose ``run_one_mission`` reproduces the run's cells
  byte for byte; it refuses a run whose users' methods' code has changed since.
"""

from __future__ import annotations

from importlib.metadata import version
from pathlib import Path

__version__ = version("msgutil")
__all__ = ["__version__", "build_field", "collect_cells", "load_config", "load_run", "run_one_mission"]


def load_config(*paths, overrides: dict | None = None) -> dict:
    """config/config.yaml (when no path is given) or the merged ``paths``, with ``overrides``
    merged on top, validated (ConfigError names a bad key); each user's method of
    experiment.custom_methods is tried on a short synthetic mission (``msgutil.sim.probe``)."""
    from msgutil import config
    from msgutil.sim.probe import check_methods

    loaded = config.load(*(paths or (config.DEFAULT_CONFIG,)))  # files merged raw, then validated
    loaded = config.validate(config.deep_merge(loaded, overrides or {})) if overrides else loaded
    check_methods(loaded)
    return loaded


def build_field(config: dict, raster=None, workdir=None):
    """The ``Field`` the pipeline's field stage builds: from ``raster`` or ``field.raster``,
    else the configured synthetic scene, written to ``workdir`` (default: a temporary directory)."""
    import tempfile

    from msgutil.data.water import masked_field
    from msgutil.stages.data import scene

    raster = raster or config["field"]["raster"]
    if raster is None:
        workdir = Path(workdir or tempfile.mkdtemp(prefix="msgutil-"))
        raster = workdir / "scene.tif"
        scene(config, raster)
    return masked_field({**config["field"], "raster": str(raster)}, config["mission"]["n_robots"])[0]


def run_one_mission(config: dict, field, method: str, seed: int, quantile_set: str | None = None,
                    handshake: bool = False, threshold: float | None = None, hyper=None, evaluate: str = "all"):
    """One cell of ``method`` (a paper method, a control, ``random_p<100 p>`` or a user's
    method of ``experiment.custom_methods``) on ``field``.

    ``hyper``: the GP hyperparameters (``msgutil.sim.gp.Hyper``: length scale, signal
    variance, mean, noise variance) of every robot's model. Default: the config's
    ``gp.length_scale_m`` etc., which a pipeline run uses only with ``gp.source: fixed``;
    otherwise the pipeline uses the pilot fit of ``<root>/calibration/gp.yaml``
    (``load_run(root).hyper``). ``threshold``: T (needed for the threshold methods; the
    baselines and random have their own); ``quantile_set``: a name of
    ``experiment.quantile_sets`` (default: the first). ``evaluate``: which of the method's
    utilities are computed (``msgutil.sim.mission.run_mission``): every one by default; a
    pipeline cell job computes only what its outputs read ("decision", or "infinite" in a
    frontier root), and leaves the rest nan in its step log.
    """
    from msgutil.experiment.cells import Cell, hyper_from_config, run_mission_for
    from msgutil.sim.utility import threshold_for

    quantile_set = quantile_set or next(iter(config["experiment"]["quantile_sets"]))
    if threshold is None:
        threshold = threshold_for(method, {}, config["experiment"]["custom_methods"])
    cell = Cell(method, quantile_set, int(seed), bool(handshake))
    return run_mission_for(config, field, hyper or hyper_from_config(config), threshold, cell, evaluate=evaluate)


def load_run(root, *paths, overrides: dict | None = None, current_code: bool = False):
    """The finished pipeline run in ``root`` (an output root of the configuration ``paths``,
    default config/config.yaml, plus ``overrides``): a ``Run`` with ``config``, ``field``,
    ``hyper`` (calibration/gp.yaml), ``thresholds(quantile_set)``, ``threshold(method,
    quantile_set)`` and ``run_one_mission(method, seed, quantile_set, handshake)``, which
    simulates a cell as the run's cell job did (the same summary and step log). A user's
    method whose source is not the one the run recorded raises ``ChangedMethodError`` (a
    ValueError naming it and both hashes), unless ``current_code`` asks for today's code."""
    from msgutil.experiment.runs import load_run as load

    return load(root, *paths, overrides=overrides, current_code=current_code)


def collect_cells(root):
    """Every cell summary under ``<root>/cells`` (a run's output.dir) as one DataFrame, a row
    per cell (the collect stage's columns: method, quantile_set, seed, handshake, threshold,
    attempted, successful, rmse, ...)."""
    from msgutil.experiment.collect import collect

    paths = sorted(Path(root, "cells").rglob("*.json"))
    if not paths:
        raise FileNotFoundError(f"no cell files under {Path(root, 'cells')}")
    return collect(paths, [p.with_suffix(".steps.csv") for p in paths])[0]
