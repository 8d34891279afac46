"""The numerical contract (docs/reproducibility.md) emulating another machine on this one.

Another CPU or BLAS kernel moves the optimiser's end point and the calibrated thresholds
in their last bits (4e-11 relative was seen between a SkylakeX and an AMD EPYC machine),
and every cell's RMSE and utilities at about 1e-15. Here the stages run in-process with
those values perturbed 100 to 1000 times more than that, before their consumers see them:

- the hyperparameter fit's result and every calibrated threshold by 1e-9 relative;
- every cell's RMSE and recorded utilities by 1e-12 relative.

The committed tables and statistics of the small and the default configuration must
then be byte-identical to the unperturbed run's. The old code (before the contract)
fails this: its CSVs print 10 significant digits of values that carry the noise.
"""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import pandas as pd
import pytest

from msgutil import config, files, numerics
from msgutil.experiment import calibration, cells as experiment
from msgutil.numerics import commit
from msgutil.sim import mission
from msgutil.sim.gp import Hyper
from msgutil.stages import calibration as calibration_stages, cells as cell_stages, data as data_stages
from msgutil.stages import outputs
from msgutil.stats import analysis, claims, inference

ROOT = Path(__file__).resolve().parents[1]
FIT_AND_THRESHOLD_RTOL = 1e-9
CELL_RTOL = 1e-12
COMMITTED = ["comms.csv", "comms.md", "comms.tex", "comms_ci.csv", "comms_ci.md", "claims.csv",
             "handshake_seeds.json", "handshake_wilcoxon.json"]


def _perturb(monkeypatch, sign: float) -> None:
    """Perturb the fit, the thresholds and every cell's RMSE and utilities by ``sign`` x the rtol."""
    fit, thresholds, run = calibration.fit_hyper, calibration.thresholds_from, mission.run_mission
    big, small = 1 + sign * FIT_AND_THRESHOLD_RTOL, 1 + sign * CELL_RTOL

    def fit_hyper(*args, **kwargs):
        hyper, lml = fit(*args, **kwargs)
        return Hyper(hyper.length_scale_m * big, hyper.signal_var * big, hyper.mean * big, hyper.noise_var), lml

    def thresholds_from(*args, **kwargs):
        return {name: value * big for name, value in thresholds(*args, **kwargs).items()}

    def run_mission(*args, **kwargs):
        result = run(*args, **kwargs)
        result.summary["rmse"] *= small
        for step in result.steps:
            for key, value in step.items():
                if (key == "utility" or key.startswith(("u_", "U_"))) and isinstance(value, float):
                    step[key] = value * small
        return result

    monkeypatch.setattr(calibration, "fit_hyper", fit_hyper)
    monkeypatch.setattr(calibration, "thresholds_from", thresholds_from)
    monkeypatch.setattr(calibration, "run_mission", run_mission)
    monkeypatch.setattr(experiment, "run_mission", run_mission)


def run_replication(cfg: dict, out: Path) -> dict:
    """The default target's tables and statistics, stage by stage in-process: {file name: bytes}."""
    raster = out / "scene.tif"
    data_stages.scene(cfg, raster)
    data_stages.field(cfg, raster, out / "field.npz", out / "field.png")
    calibration_stages.fit_gp(cfg, out / "field.npz", out / "gp.yaml")
    calibration_stages.calibrate(cfg, out / "field.npz", out / "gp.yaml", out / "thresholds.yaml", out / "utilities.csv")
    jsons, steps = [], []
    for batch in experiment.batches(cfg):
        batch_json = [out / "cells" / f"{cell.stem}.json" for cell in batch]
        batch_steps = [out / "cells" / f"{cell.stem}.steps.csv" for cell in batch]
        experiment.simulate_batch(cfg, out / "field.npz", out / "gp.yaml", out / "thresholds.yaml", batch,
                                  batch_json, batch_steps)
        jsons += batch_json
        steps += batch_steps
    cell_stages.collect(jsons, steps, out / "cells.parquet", out / "steps.parquet")
    outputs.table(out / "cells.parquet", out / "comms.csv", out / "comms.md", out / "comms.tex")
    outputs.stats(out / "cells.parquet", out / "handshake_wilcoxon.json")
    outputs.point_statistics(cfg, "default", out / "cells.parquet", out / "steps.parquet",
                               ROOT / "paper" / "reported.yaml", out / "claims.csv", out / "comms_ci.csv",
                               out / "comms_ci.md", out / "handshake_seeds.json")
    inputs = SimpleNamespace(cells=out / "cells.parquet", gp=out / "gp.yaml", thresholds=out / "thresholds.yaml",
                             reported=ROOT / "paper" / "reported.yaml", stats=out / "handshake_wilcoxon.json",
                             table_ci=out / "comms_ci.csv")
    outputs.replication_report(cfg, inputs, "scene.tif", out / "replication.md")
    return {name: (out / name).read_bytes() for name in [*COMMITTED, "replication.md"]}


def _config(*extra: str) -> dict:
    return config.load(ROOT / "config" / "config.yaml", *(ROOT / "config" / name for name in extra))


def _differing(reference: dict, other: dict) -> list[str]:
    return [name for name in reference if reference[name] != other[name]]


@pytest.fixture(scope="module")
def small_runs(tmp_path_factory) -> dict:
    """{sign: (outputs, directory)} of the small configuration unperturbed (0) and perturbed
    up (+1) and down (-1)."""
    cfg = _config("small.yaml")
    runs = {}
    for sign in (0.0, 1.0, -1.0):
        with pytest.MonkeyPatch.context() as mp:
            if sign:
                _perturb(mp, sign)
            out = tmp_path_factory.mktemp("small")
            runs[sign] = run_replication(cfg, out), out
    return runs


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_small_tables_survive_another_machines_noise(small_runs, sign):
    assert _differing(small_runs[0.0][0], small_runs[sign][0]) == []


@pytest.fixture(scope="module")
def default_runs(tmp_path_factory) -> dict:
    """{sign: (outputs, directory)} of the default replication (135 cells), unperturbed and up."""
    runs = {}
    for sign in (0.0, 1.0):
        with pytest.MonkeyPatch.context() as mp:
            if sign:
                _perturb(mp, sign)
            out = tmp_path_factory.mktemp("default")
            runs[sign] = run_replication(_config(), out), out
    return runs


@pytest.mark.pipeline
@pytest.mark.slow
def test_default_tables_survive_another_machines_noise(default_runs):
    """The default replication's committed files (about a minute per run)."""
    assert _differing(default_runs[0.0][0], default_runs[1.0][0]) == []


def test_the_perturbation_reaches_the_cells(small_runs):
    """The emulation is not vacuous: the perturbed run's calibration files and cells differ."""
    reference, out = small_runs[0.0][1], small_runs[1.0][1]
    for name in ("gp.yaml", "thresholds.yaml", "cells.parquet"):
        assert (out / name).read_bytes() != (reference / name).read_bytes(), name
    raw = files.read_yaml(out / "gp.yaml")["raw"]
    assert raw["length_scale_m"] != files.read_yaml(reference / "gp.yaml")["raw"]["length_scale_m"]


def _raw_values(cells: pd.DataFrame, steps: pd.DataFrame, cfg: dict) -> list[tuple[str, float, str]]:
    """(label, unrounded value, unit) of every committed number of one point's statistics."""
    stats, mission_ = cfg["statistics"], cfg["mission"]
    n, seed = stats["n_resamples"], stats["seed"]
    context = {"n_robots": mission_["n_robots"], "steps": mission_["n_robots"] * mission_["budget"]}
    reported = files.read_yaml(ROOT / "paper" / "reported.yaml")
    out = [(f"comms.csv {method} {column}", x, "table_one")
           for method, row in analysis.table_one(cells).iterrows() for column, x in row.items()]
    for r in inference.table_one_ci(cells, n, seed).itertuples():
        out += [(f"comms_ci.csv {r.method} {r.entry} {c}", getattr(r, c), inference.entry_unit(r.entry))
                for c in ("estimate", "ci_low", "ci_high")]
    for r in claims.point_claims("default", cells, steps, reported, n, seed, context).itertuples():
        out += [(f"claims.csv {r.claim} {c}", getattr(r, c), r.unit) for c in ("estimate", "ci_low", "ci_high")]
        out += [(f"claims.csv {r.claim} {c}", getattr(r, c), "p") for c in ("p", "p_holm")]
    summary = inference.handshake_over_seeds(cells, inference.seed_bootstrap(cells["seed"], n, seed), seed)[0]

    def walk(label, obj, unit):
        if isinstance(obj, dict):
            for key, value in obj.items():
                walk(f"{label} {key}", value, analysis.HANDSHAKE_UNITS.get(str(key), unit))
        elif isinstance(obj, float):
            out.append((label, obj, unit))

    walk("handshake_seeds.json", summary, "rmse")
    return out


def fragile(reference: list, perturbed: list, factor: float = 10.0) -> list[str]:
    """Labels of the values whose committed form changes somewhere within ``factor`` times the
    perturbation's effect on them (|perturbed - reference|) around the reference value."""
    out = []
    for (label, x, unit), (other_label, y, _) in zip(reference, perturbed, strict=True):
        assert label == other_label
        delta = factor * abs(y - x)
        if math.isfinite(delta) and delta > 0 and commit(x - delta, unit) != commit(x + delta, unit):
            out.append(f"{label}: {x!r} (moved {abs(y - x):.2g})")
    return out


def _list_fragile(runs: dict, cfg: dict, monkeypatch, name: str) -> int:
    """Print the fragile values of ``runs`` ({sign: (outputs, directory)}); return how many values."""
    for unit in ("pct", "count", "rmse", "p"):
        monkeypatch.setitem(numerics.UNITS, unit, ("significant", 17))  # the unrounded statistics
    values = {sign: _raw_values(pd.read_parquet(out / "cells.parquet"), pd.read_parquet(out / "steps.parquet"), cfg)
              for sign, (_, out) in runs.items()}
    monkeypatch.undo()
    found = sorted({label for sign in values if sign for label in fragile(values[0.0], values[sign])})
    print(f"\n{len(found)} of {len(values[0.0])} committed values of the {name} configuration are fragile",
          *found, sep="\n  ")
    return len(values[0.0])


def test_the_fragility_detector_flags_a_value_on_a_boundary():
    assert fragile([("x", 0.12345, "table_one")], [("x", 0.12345 + 1e-9, "table_one")]) == ["x: 0.12345 (moved 1e-09)"]
    assert fragile([("x", 0.1234, "table_one")], [("x", 0.1234 + 1e-9, "table_one")]) == []
    assert fragile([("x", 0.5, "p")], [("x", 0.5, "p")]) == []  # unmoved: never fragile


def test_fragile_values_of_the_small_configuration_are_listed(small_runs, monkeypatch, capsys):
    """Lists (pytest -s) the committed values within 10x the perturbation of a rounding boundary."""
    with capsys.disabled():
        assert _list_fragile(small_runs, _config("small.yaml"), monkeypatch, "small") > 100


@pytest.mark.pipeline
@pytest.mark.slow
def test_fragile_values_of_the_default_configuration_are_listed(default_runs, monkeypatch, capsys):
    with capsys.disabled():
        assert _list_fragile(default_runs, _config(), monkeypatch, "default") > 100
