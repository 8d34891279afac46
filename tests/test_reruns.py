"""Reruns follow the config: on a finished small run, changing any config value plans
exactly the rules that read it and everything downstream of them, and nothing else.

The expectations are tables written here by hand (which rule reads which key, which
rule reads which rule's outputs), not derived from the workflow under test.
"""

from concurrent.futures import ThreadPoolExecutor

import pytest
import yaml

from msgutil.config import deep_merge, schema, validate
from test_pipeline import SMALL, planned_jobs, snakemake, workdir

pytestmark = pytest.mark.pipeline

# Which rules read the outputs of which (the small config's default target `all`).
DOWNSTREAM = {
    "scene": {"field"},
    "field": {"fit_gp", "calibrate", "simulate", "figures"},
    "fit_gp": {"calibrate", "simulate", "replication_report"},
    "calibrate": {"simulate", "figures", "replication_report"},
    "simulate": {"collect", "figures"},
    "collect": {
        "table",
        "point_statistics",
        "stats",
        "figures",
        "replication_report",
    },
    "table": {"replication_report", "report_page"},
    "point_statistics": {"replication_report"},
    "replication_report": {"report_page"},
    "stats": {"figures", "replication_report"},
    "rulegraph_dot": {"figures"},
}
EVERY_RULE = set(DOWNSTREAM) | set().union(*DOWNSTREAM.values())
MISSION = {"calibrate", "simulate"}

# config key -> (a new valid value on top of config/small.yaml, the rules that read the key)
CHANGES = {
    "field.raster": ("results/small/scene/synthetic_lake.tif", {"field"}),
    "field.band_nm": (405, {"field"}),
    "field.band_index": (2, {"field"}),
    "field.band_tolerance_nm": (20, {"field"}),
    "field.clip_percentiles": ([1, 99], {"field"}),
    "field.grid_cells": (8, {"field"}),
    "field.footprint": (2, {"field"}),
    "field.window": ([0, 0, 50, 70], {"field"}),
    "field.extent_m": ([40, 30], {"field"}),
    "field.water_mask.enabled": (True, {"field"}),
    "field.water_mask.green_nm": (550, {"field"}),
    "field.water_mask.nir_nm": (800, {"field"}),
    "field.water_mask.tolerance_nm": (20, {"field"}),
    "field.water_mask.threshold": (0.1, {"field"}),
    "scene.seed": (7, {"scene"}),
    "scene.width_px": (90, {"scene"}),
    "scene.height_px": (70, {"scene"}),
    "scene.extent_m": ([40, 30], {"scene"}),
    "scene.wavelengths_nm": ([400, 550, 800], {"scene"}),
    "scene.patch_scales_m": ([12, 24], {"scene"}),
    "scene.water_fraction": (0.5, {"scene"}),
    "sensor.noise_sd": (0.06, {"fit_gp"} | MISSION),
    "gp.source": ("fixed", {"fit_gp"}),
    "gp.length_scale_m": (12.0, {"fit_gp"}),
    "gp.signal_var": (0.04, {"fit_gp"}),
    "gp.mean": (0.25, {"fit_gp"}),
    "gp.pilot_cells": (6, {"fit_gp"}),
    "gp.length_scale_bounds_m": ([1.0, 100.0], {"fit_gp"}),
    "gp.fixed.length_scale_m": (5.0, {"fit_gp"}),
    "gp.fixed.signal_var": (0.04, {"fit_gp"}),
    "gp.fixed.mean": (0.0, {"fit_gp"}),
    "mission.n_robots": (2, {"field", "point_statistics", "replication_report"} | MISSION),
    "mission.budget": (3, {"point_statistics", "replication_report"} | MISSION),
    "mission.spread_alpha": (0.3, MISSION),
    "mission.objective_c": (2.0e-6, MISSION),
    "mission.tie_rtol": (1.0e-8, MISSION),
    "planner.reads_values": (True, MISSION),
    "network.eta": (0.5, MISSION),
    "network.radius_m": (12.0, MISSION),
    "network.distance_unit": ("cells", MISSION),
    "thresholds.source": ("fixed", {"calibrate"}),
    "thresholds.percentile": (30, {"calibrate"}),
    "thresholds.per_quantile_set": (True, {"calibrate"}),
    "thresholds.reward": (3.0e-4, {"calibrate"}),
    "thresholds.ego_reward": (9.0e-5, {"calibrate"}),
    "thresholds.statistic": ("per_teammate", {"calibrate"}),
    "thresholds.runs": ("own", {"calibrate"}),
    "experiment.methods": (["action", "always", "never", "reward"], {"simulate", "collect"}),
    "experiment.quantile_sets": ({"extrema": [0.9, 0.95, 0.98]}, MISSION),
    "experiment.seeds": ([0, 1, 2], {"simulate", "collect"}),
    "experiment.calibration_seeds": ([101], {"fit_gp", "calibrate"}),
    "experiment.handshake": ([False], {"simulate", "collect"}),
    "experiment.controls": (["distance"], {"calibrate", "simulate", "collect"}),
    "experiment.random_probabilities": ([0.5], {"simulate", "collect"}),
    "experiment.custom_methods": ({"mine": "msgutil.sim.controls:distance"}, {"calibrate", "simulate", "collect"}),
    "experiment.example_paths.quantile_set": ("quartiles", {"figures"}),
    "experiment.example_paths.seed": (1, {"figures"}),
    "experiment.example_paths.methods": (["action"], {"figures"}),
    "output.dir": ("results/other", EVERY_RULE),
    "compute.blas_threads": (2, set()),
    "compute.cells_per_batch": (10, {"simulate"}),
    # sizes the batches of the study's and the frontier's roots only, never the default's
    "compute.job_budget": (50, set()),
    # published data is read for the study's and the frontier's roots only, never the default's
    "compute.use_published": (False, set()),
    "statistics.n_resamples": (2500, {"point_statistics"}),
    "statistics.seed": (1, {"point_statistics"}),
    "statistics.margins.rmse_pct": (2.0, {"point_statistics"}),
    "statistics.margins.load_pct": (5.0, {"point_statistics"}),
    "statistics.margins.count": (0.02, {"point_statistics"}),
    "statistics.margins.rmse": (1e-3, {"point_statistics"}),
    "frontier.percentiles": ([0, 60], set()),
    "frontier.methods": (["action"], set()),
    "frontier.points": (["default"], set()),
    "frontier.random_probabilities": ([0.5], set()),
    "frontier.dense_controls.distance_percentiles": ([42.5], set()),
    "frontier.dense_controls.send_at_atom": ([0.5], set()),
    "frontier.dense_controls.random_probabilities": ([0.25], set()),
    "study.dir": ("results/small/other_study", set()),
    "study.seeds": (3, set()),
    "study.second_stage.plan": ("small_plan.yaml", set()),  # written by dry_runs: one more seed at default
    "study.second_stage.cap": (151, set()),
    "study.points": ({"extra": {"mission": {"budget": 3}}}, set()),
    "study.match.target_successful": (40.0, set()),
    "study.match.water_fraction": ([0.5], set()),
    "study.match.smallest_patch_m": ([15], set()),
    "study.match_team.target_successful": (40.0, set()),
    "study.match_team.target_never_rmse_pct": (50.0, set()),
    "study.match_team.length_scales_m": ([15], set()),
    "study.match_team.smallest_patch_m": ([15], set()),
    "study.match_team.seeds": (12, set()),
    "study.match_team.distance": ("relative_l2", set()),
}


# A change of a base key is made with the study switched off: every study point inherits
# the base, and some combinations are invalid by design (e.g. thresholds.source: fixed
# under the point per_set_thresholds). The study does not feed the default target.
NO_STUDY = {
    "study": {"points": dict.fromkeys(validate({})["study"]["points"]), "match": None, "match_team": None},
    "frontier": {"points": []},
}


def schema_leaves(node: dict, path: str = ""):
    """Dotted paths of every leaf key of the config schema (objects with properties recurse)."""
    properties = node.get("properties")
    if not properties:
        yield path
        return
    for key, child in properties.items():
        yield from schema_leaves(child, f"{path}.{key}" if path else key)


def nested(key: str, value) -> dict:
    """'a.b.c', v -> {'a': {'b': {'c': v}}}."""
    for part in reversed(key.split(".")):
        value = {part: value}
    return value


def closure(rules: set[str]) -> set[str]:
    """The rules and every rule downstream of them, plus `all` when any rule runs."""
    out, todo = set(), list(rules)
    while todo:
        rule = todo.pop()
        if rule not in out:
            out.add(rule)
            todo.extend(DOWNSTREAM.get(rule, ()))
    return out | {"all"} if out else out


def planned_rules(result) -> set[str]:
    """Rule names a dry run plans, every simulate_<root>_<batch> counted as `simulate`."""
    if "Nothing to be done" in result.stdout + result.stderr:
        return set()
    return {"simulate" if rule.startswith("simulate_") else rule for rule in planned_jobs(result)}


@pytest.fixture(scope="module")
def dry_runs(tmp_path_factory):
    """{key: rules planned after changing it} on one finished small run (two dry runs at a time)."""
    cwd = workdir(tmp_path_factory.mktemp("reruns"))
    snakemake(cwd, "--cores", "2", "--quiet", "all", *SMALL)
    (cwd / "small_plan.yaml").write_text(yaml.safe_dump({"first_stage_seeds": 30, "points": {"default": 31}}))

    def plan(key):
        value, _ = CHANGES[key]
        change = nested(key, value)
        if not key.startswith(("study.", "frontier.")):
            change = deep_merge(NO_STUDY, change)
        override = cwd / f"{key}.yaml"
        override.write_text(yaml.safe_dump(change))
        return key, planned_rules(snakemake(cwd, "-n", "--cores", "2", *SMALL, str(override)))

    with ThreadPoolExecutor(2) as pool:
        return dict(pool.map(plan, CHANGES))


def test_every_schema_leaf_has_a_change():
    assert sorted(schema_leaves(schema())) == sorted(CHANGES)


@pytest.mark.slow
@pytest.mark.parametrize("key", sorted(CHANGES))
def test_changing_a_key_reruns_exactly_its_readers_and_downstream(dry_runs, key):
    _, readers = CHANGES[key]
    assert dry_runs[key] == closure(readers)
