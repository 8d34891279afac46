"""Cells shared by construction (msgutil.experiment.sharing).

A derived cell must be byte for byte the cell a simulation writes, for every kind of
sharing the small configuration uses (handshake twins, quantile sets, a user's method that
declares it may be shared), and sharing must switch itself off where a reading makes it
invalid: a method that reads M^j or the quantile set, planning that reads values, a user's
method that does not declare, thresholds that differ between quantile sets.
"""

from __future__ import annotations

import json
from pathlib import Path

from msgutil import config
from msgutil.experiment import cells as experiment, sharing
from msgutil.sim.mission import MissionSpec
from msgutil.stages import calibration as calibration_stages, data as data_stages

ROOT = Path(__file__).resolve().parents[1]
SHAREABLE_USER_METHOD = {"closeness": "outside_utility:closeness"}  # declares both readings False


def undeclared(ctx, msg, own_before, mate) -> float:
    """A user's method that declares nothing (u^j = 1, like distance)."""
    return 1.0


def _config(**experiment_keys) -> dict:
    overrides = {"experiment": {"custom_methods": SHAREABLE_USER_METHOD} | experiment_keys}
    small = config.load(ROOT / "config" / "config.yaml", ROOT / "config" / "small.yaml")
    return config.validate(config.deep_merge(small, overrides))


def _spans(group, attribute: str) -> bool:
    return len({getattr(cell, attribute) for cell in group}) > 1


def _calibrated(cfg: dict, out: Path) -> tuple[Path, Path, Path]:
    data_stages.scene(cfg, out / "scene.tif")
    data_stages.field(cfg, out / "scene.tif", out / "field.npz", out / "field.png")
    calibration_stages.fit_gp(cfg, out / "field.npz", out / "gp.yaml")
    calibration_stages.calibrate(cfg, out / "field.npz", out / "gp.yaml", out / "thresholds.yaml", out / "utilities.csv")
    return out / "field.npz", out / "gp.yaml", out / "thresholds.yaml"


def _written(cfg: dict, inputs, batches, out: Path, share: bool) -> dict:
    """{relative path: bytes} of every cell file the batches write."""
    for batch in batches:
        experiment.simulate_batch(cfg, *inputs, batch, [out / f"{c.stem}.json" for c in batch],
                                  [out / f"{c.stem}.steps.csv" for c in batch], share=share)
    return {str(p.relative_to(out)): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}


def _runtime_groups(cfg: dict, thresholds_yaml) -> list[list]:
    every = experiment.cells(cfg)
    by_set = {q: experiment.read_thresholds(thresholds_yaml, q) for q in cfg["experiment"]["quantile_sets"]}
    return sharing.groups(every, cfg["experiment"]["custom_methods"],
                          lambda c: experiment.threshold_for(c.method, by_set[c.quantile_set]))


def test_derived_cells_equal_simulated_cells_byte_for_byte(tmp_path):
    cfg = _config()
    inputs = _calibrated(cfg, tmp_path / "calibration")
    shared = _written(cfg, inputs, experiment.batches(cfg), tmp_path / "shared", share=True)
    simulated = _written(cfg, inputs, [experiment.cells(cfg)], tmp_path / "simulated", share=False)
    assert len(simulated) == 2 * len(experiment.cells(cfg))
    assert shared.keys() == simulated.keys()
    assert [name for name in simulated if shared[name] != simulated[name]] == []
    groups = _runtime_groups(cfg, inputs[2])
    kinds = {("handshake", c.method) for g in groups if _spans(g, "handshake") for c in g}
    kinds |= {("quantile_set", c.method) for g in groups if _spans(g, "quantile_set") for c in g}
    assert {("handshake", "always"), ("handshake", "ego_reward"), ("quantile_set", "always"),
            ("quantile_set", "never"), ("quantile_set", "random_p50"), ("quantile_set", "distance"),
            ("quantile_set", "closeness")} <= kinds


def test_only_what_a_method_does_not_read_is_shared():
    cfg = _config()
    for group in sharing.groups(experiment.cells(cfg), cfg["experiment"]["custom_methods"]):
        method = group[0].method
        assert {c.method for c in group} == {method} and len({c.seed for c in group}) == 1
        if method in ("action", "reward"):  # they read M^j and the quantile set
            assert len(group) == 1
        if method == "ego_reward":  # it reads the quantile set, not M^j
            assert len(group) == 2 and not _spans(group, "quantile_set")
    sizes = {g[0].method: len(g) for g in sharing.groups(experiment.cells(cfg), cfg["experiment"]["custom_methods"])}
    assert sizes == {"action": 1, "reward": 1, "ego_reward": 2, "always": 6, "never": 3, "distance": 3,
                     "random_p25": 3, "random_p50": 3, "random_p75": 3, "closeness": 3}


def test_planning_that_reads_values_shares_no_quantile_set():
    cfg = config.validate(config.deep_merge(_config(), {"planner": {"reads_values": True}}))
    groups = experiment.shared_groups(cfg)
    assert not any(_spans(g, "quantile_set") for g in groups)
    assert any(_spans(g, "handshake") for g in groups)  # the handshake twins still are
    off = experiment.shared_groups(_config())
    assert any(_spans(g, "quantile_set") for g in off) and len(groups) > len(off)
    batch = [c for g in groups for c in g]  # the batch job reads the reading from its params
    assert sharing.groups(batch, cfg["experiment"]["custom_methods"],
                          plan_reads_values=MissionSpec.from_config(cfg).reads_values) == groups


def test_derived_cells_equal_simulated_cells_when_planning_reads_values(tmp_path):
    cfg = config.validate(config.deep_merge(_config(seeds=[0], methods=["always", "never"], controls=[]),
                                            {"planner": {"reads_values": True}}))
    inputs = _calibrated(cfg, tmp_path / "calibration")
    shared = _written(cfg, inputs, experiment.batches(cfg), tmp_path / "shared", share=True)
    simulated = _written(cfg, inputs, [experiment.cells(cfg)], tmp_path / "simulated", share=False)
    assert shared == simulated
    paths = {}
    for name, data in simulated.items():
        if name.endswith(".json") and "/always/no_handshake/" in name:
            paths[name.split("/")[0]] = json.loads(data)["paths"]
    assert len(set(map(str, paths.values()))) > 1  # planning read the quantile set: Always's paths differ


def test_a_users_method_is_shared_only_if_it_declares_it():
    cfg = _config(custom_methods={"mine": f"{__name__}:undeclared"})
    mine = [g for g in sharing.groups(experiment.cells(cfg), cfg["experiment"]["custom_methods"])
            if g[0].method == "mine"]
    assert len(mine) == len(cfg["experiment"]["seeds"]) * len(cfg["experiment"]["quantile_sets"])
    assert all(len(g) == 1 for g in mine)


def test_cells_with_different_thresholds_are_not_shared():
    cfg = _config()
    every = experiment.cells(cfg)
    sets = list(cfg["experiment"]["quantile_sets"])
    groups = sharing.groups(every, cfg["experiment"]["custom_methods"],
                            lambda c: float(sets.index(c.quantile_set)) if c.method == "distance" else 0.0)
    distance = [g for g in groups if g[0].method == "distance"]
    assert len(distance) == len(cfg["experiment"]["seeds"]) * len(sets)
    assert all(len(g) == 1 for g in distance)
