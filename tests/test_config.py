"""Tests of msgutil.config: defaults, validation messages, merging, loading, documentation."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from msgutil.config import ConfigError, deep_merge, load, output_path, raster_path, schema, validate

ROOT = Path(__file__).resolve().parents[1]
CONFIG_YAML = ROOT / "config" / "config.yaml"
CONFIG_README = ROOT / "config" / "README.md"


# --- defaults ---------------------------------------------------------------------------------


def test_defaults_equal_shipped_config_yaml():
    """The schema's defaults and config/config.yaml describe the same configuration."""
    filled = validate({})
    with open(CONFIG_YAML) as fh:
        shipped = yaml.safe_load(fh)
    assert filled == shipped
    assert validate(shipped) == shipped


def test_defaults_are_complete_and_paper_values():
    cfg = validate({})
    assert set(cfg) == {
        "field", "scene", "sensor", "gp", "mission", "planner", "network", "thresholds", "experiment", "output", "compute",
        "statistics", "frontier", "study",
    }
    assert cfg["statistics"] == {"n_resamples": 2000, "seed": 0,
                                 "margins": {"rmse_pct": 1.84, "load_pct": 10.0, "count": 0.01, "rmse": 5e-4}}
    assert cfg["mission"]["n_robots"] == 4
    assert cfg["mission"]["budget"] == 10
    assert cfg["mission"]["spread_alpha"] == 0.2
    assert cfg["network"]["eta"] == 0.4
    assert cfg["network"]["radius_m"] == 15.0
    assert cfg["field"]["grid_cells"] == 25 and cfg["field"]["footprint"] == 5
    assert cfg["field"]["band_nm"] == 400
    assert cfg["sensor"]["noise_sd"] == 0.05
    assert cfg["thresholds"]["reward"] == 2.8e-4 and cfg["thresholds"]["ego_reward"] == 8.3e-5
    assert cfg["experiment"]["seeds"] == [0, 1, 2, 3, 4]
    assert cfg["experiment"]["quantile_sets"]["extrema"] == [0.9, 0.95, 0.99]


def test_validate_does_not_mutate_input_and_keeps_overrides():
    given = {"mission": {"budget": 3}}
    cfg = validate(given)
    assert given == {"mission": {"budget": 3}}
    assert cfg["mission"]["budget"] == 3
    assert cfg["mission"]["n_robots"] == 4


def test_validate_none_is_defaults():
    assert validate(None) == validate({})


# --- invalid values name the dotted key ---------------------------------------------------------


def _error(config: dict) -> str:
    with pytest.raises(ConfigError) as info:
        validate(config)
    return str(info.value)


@pytest.mark.parametrize("bad", [1.5, 1.0, 0.0, -0.1])
def test_quantile_outside_open_unit_interval(bad):
    msg = _error({"experiment": {"quantile_sets": {"bad": [bad]}}})
    assert "experiment.quantile_sets.bad[0]" in msg


def test_quantile_error_message_exact():
    msg = _error({"experiment": {"quantile_sets": {"bad": [1.5]}}})
    assert msg == "config key experiment.quantile_sets.bad[0]: 1.5 is greater than or equal to the maximum of 1"


def test_second_quantile_index_named():
    msg = _error({"experiment": {"quantile_sets": {"ok": [0.5, 2.0]}}})
    assert "experiment.quantile_sets.ok[1]" in msg


@pytest.mark.parametrize("budget", [0, -3])
def test_non_positive_budget(budget):
    assert "mission.budget" in _error({"mission": {"budget": budget}})


def test_unknown_method_name():
    msg = _error({"experiment": {"methods": ["action", "telepathy"]}})
    assert "experiment.methods[1]" in msg
    assert "telepathy" in msg


def test_unknown_example_method_name():
    msg = _error({"experiment": {"example_paths": {"methods": ["shout"]}}})
    assert "experiment.example_paths.methods[0]" in msg


def test_unknown_top_level_key_lists_valid_keys():
    msg = _error({"missions": {"budget": 3}})
    assert "missions" in msg
    for key in ("field", "mission", "experiment", "compute"):
        assert key in msg
    assert "valid keys" in msg


def test_unknown_nested_key_names_dotted_path_and_lists_valid_keys():
    msg = _error({"mission": {"robots": 3}})
    assert "mission.robots" in msg
    assert "valid keys here: budget, n_robots, objective_c, spread_alpha, tie_rtol" in msg


def test_unknown_deeply_nested_key():
    msg = _error({"experiment": {"example_paths": {"colour": "red"}}})
    assert "experiment.example_paths.colour" in msg
    assert "quantile_set" in msg


def test_string_for_int_is_a_type_error():
    msg = _error({"mission": {"n_robots": "four"}})
    assert "mission.n_robots" in msg
    assert "integer" in msg


def test_float_for_int_is_a_type_error():
    assert "field.grid_cells" in _error({"field": {"grid_cells": 2.5}})


def test_group_of_wrong_type():
    assert "mission" in _error({"mission": [1, 2]})


def test_bad_enum_source():
    assert "gp.source" in _error({"gp": {"source": "guess"}})


def test_bad_quantile_set_name():
    assert "experiment.quantile_sets" in _error({"experiment": {"quantile_sets": {"Bad-Name": [0.5]}}})


def test_planner_reads_values_is_a_boolean_named_on_error():
    assert validate({})["planner"] == {"reads_values": False}
    assert validate({"planner": {"reads_values": True}})["planner"]["reads_values"] is True
    assert validate({"planner": {"reads_values": "true"}})["planner"]["reads_values"] is True  # --config string
    msg = _error({"planner": {"reads_values": "sometimes"}})
    assert "planner.reads_values" in msg and "boolean" in msg
    msg = _error({"planner": {"reads_value": True}})
    assert "planner.reads_value" in msg and "reads_values" in msg


@pytest.mark.parametrize("key, value", [("runs", "own"), ("statistic", "per_teammate"), ("per_quantile_set", True)])
def test_calibration_readings_need_calibrated_thresholds(key, value):
    msg = _error({"thresholds": {"source": "fixed", key: value}})
    assert f"thresholds.{key}" in msg and "source: calibrate" in msg
    assert validate({"thresholds": {key: value}})["thresholds"][key] == value


def test_calibration_readings_combine_with_per_set_thresholds():
    th = validate({"thresholds": {"runs": "own", "statistic": "per_teammate", "per_quantile_set": True}})["thresholds"]
    assert (th["runs"], th["statistic"], th["per_quantile_set"]) == ("own", "per_teammate", True)
    assert "thresholds.runs" in _error({"thresholds": {"runs": "sometimes"}})


def test_calibration_seeds_overlap_evaluation_seeds():
    msg = _error({"experiment": {"seeds": [0, 1, 2], "calibration_seeds": [2, 1000]}})
    assert "experiment.calibration_seeds" in msg
    assert "[2]" in msg


def test_example_quantile_set_not_among_sets():
    msg = _error({"experiment": {"quantile_sets": {"quartiles": [0.25, 0.5, 0.75]}}})
    # the default example_paths.quantile_set (extrema) is gone
    assert "experiment.example_paths.quantile_set" in msg
    assert "extrema" in msg


def test_example_quantile_set_ok_when_changed_with_the_sets():
    cfg = validate(
        {"experiment": {"quantile_sets": {"q": [0.5]}, "example_paths": {"quantile_set": "q"}}}
    )
    assert cfg["experiment"]["quantile_sets"] == {"q": [0.5]}


def test_clip_percentiles_reversed():
    assert "field.clip_percentiles" in _error({"field": {"clip_percentiles": [99.5, 0.5]}})


def test_clip_percentiles_out_of_range():
    assert "field.clip_percentiles[1]" in _error({"field": {"clip_percentiles": [0.5, 101]}})


def test_length_scale_bounds_reversed():
    assert "gp.length_scale_bounds_m" in _error({"gp": {"length_scale_bounds_m": [100.0, 1.0]}})


@pytest.mark.parametrize("window", [[0, 0, 0, 10], [0, 0, 10, 0]])
def test_window_with_zero_size(window):
    assert "field.window" in _error({"field": {"window": window}})


def test_window_wrong_length():
    assert "field.window" in _error({"field": {"window": [0, 0, 10]}})


def test_valid_window_accepted():
    assert validate({"field": {"window": [0, 0, 10, 10]}})["field"]["window"] == [0, 0, 10, 10]


def test_spread_alpha_above_one():
    assert "mission.spread_alpha" in _error({"mission": {"spread_alpha": 1.5}})


def test_config_error_is_value_error():
    assert issubclass(ConfigError, ValueError)


# --- deep_merge ---------------------------------------------------------------------------------


def test_deep_merge_recursive_and_replacing():
    base = {"a": {"x": 1, "y": {"p": 1, "q": 2}}, "l": [1, 2], "s": 1}
    over = {"a": {"y": {"q": 3}, "z": 4}, "l": [9], "s": {"now": "dict"}}
    out = deep_merge(base, over)
    assert out == {"a": {"x": 1, "y": {"p": 1, "q": 3}, "z": 4}, "l": [9], "s": {"now": "dict"}}


def test_deep_merge_does_not_mutate_or_alias():
    base = {"a": {"x": [1]}}
    over = {"a": {"y": [2]}}
    out = deep_merge(base, over)
    assert base == {"a": {"x": [1]}} and over == {"a": {"y": [2]}}
    out["a"]["x"].append(5)
    out["a"]["y"].append(5)
    assert base["a"]["x"] == [1] and over["a"]["y"] == [2]


def test_deep_merge_dict_replaces_scalar_and_scalar_replaces_dict():
    assert deep_merge({"a": {"x": 1}}, {"a": 3}) == {"a": 3}
    assert deep_merge({"a": 3}, {"a": {"x": 1}}) == {"a": {"x": 1}}


# --- load ---------------------------------------------------------------------------------------


def test_load_merges_later_files_over_earlier(tmp_path):
    first = tmp_path / "a.yaml"
    second = tmp_path / "b.yaml"
    first.write_text("mission:\n  budget: 7\n  n_robots: 3\nnetwork:\n  eta: 0.5\n")
    second.write_text("mission:\n  budget: 12\n")
    cfg = load(first, second)
    assert cfg["mission"]["budget"] == 12
    assert cfg["mission"]["n_robots"] == 3
    assert cfg["network"]["eta"] == 0.5
    assert cfg["network"]["radius_m"] == 15.0


def test_load_shipped_config_and_jasper_override():
    cfg = load(CONFIG_YAML, ROOT / "config" / "jasper_ridge.yaml")
    assert cfg["field"]["raster"].endswith("jasperRidge2_R198.img")
    assert cfg["field"]["band_nm"] == 400


def test_load_empty_file_is_defaults(tmp_path):
    empty = tmp_path / "empty.yaml"
    empty.write_text("")
    assert load(empty) == validate({})


def test_load_non_mapping_file_fails_clearly(tmp_path):
    bad = tmp_path / "list.yaml"
    bad.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="mapping"):
        load(bad)
    with pytest.raises(ConfigError, match=re.escape(str(bad))):
        load(bad)


def test_load_invalid_value_names_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("experiment:\n  quantile_sets: {bad: [1.5]}\n")
    with pytest.raises(ConfigError, match=re.escape("experiment.quantile_sets.bad[0]")):
        load(CONFIG_YAML, bad)


# --- documentation ------------------------------------------------------------------------------


def _key_paths(node: dict, prefix: str = ""):
    for key, sub in node.get("properties", {}).items():
        path = f"{prefix}.{key}" if prefix else key
        yield path
        yield from _key_paths(sub, path)


def test_schema_has_many_keys():
    paths = list(_key_paths(schema()))
    assert len(paths) > 50
    assert "experiment.example_paths.quantile_set" in paths


def test_every_schema_key_documented_in_readme():
    text = CONFIG_README.read_text()
    missing = [p for p in _key_paths(schema()) if f"`{p}`" not in text]
    assert not missing, f"config/README.md does not document: {missing}"


def test_workflow_schema_is_the_package_schema():
    linked = ROOT / "workflow" / "schemas" / "config.schema.yaml"
    assert yaml.safe_load(linked.read_text()) == schema()


def test_command_line_strings_are_parsed_to_the_schema_types():
    """snakemake --config mission='{budget: 20}' delivers '20'; it must count as 20."""
    cfg = validate({"mission": {"budget": "20", "spread_alpha": "0.3"}, "experiment": {"seeds": ["7", "8"]}})
    assert cfg["mission"]["budget"] == 20 and cfg["mission"]["spread_alpha"] == 0.3
    assert cfg["experiment"]["seeds"] == [7, 8]
    assert validate({"field": {"raster": "123"}})["field"]["raster"] == "123"
    with pytest.raises(ConfigError, match="mission.budget"):
        validate({"mission": {"budget": "twenty"}})


def test_outputs_and_the_synthetic_scene_go_to_output_dir():
    assert validate(None)["output"]["dir"] == "results"
    config = validate({"output": {"dir": "results/mine"}})
    assert output_path(config, "scene") == "results/mine/scene/synthetic_lake.tif"
    assert output_path(config, "thresholds") == "results/mine/calibration/thresholds.yaml"
    assert raster_path(config) == output_path(config, "scene")
    assert raster_path(validate({"field": {"raster": "x.tif"}, "output": {"dir": "elsewhere"}})) == "x.tif"
    with pytest.raises(ConfigError, match="output.dir"):
        validate({"output": {"dir": ""}})


def test_shipped_override_configs_write_beside_the_committed_results():
    for name in ("small.yaml", "jasper_ridge.yaml"):
        out = load(ROOT / "config" / "config.yaml", ROOT / "config" / name)["output"]["dir"]
        assert out.startswith("results/") and out != "results", name


def test_a_null_quantile_set_is_removed_after_merging(tmp_path):
    override = tmp_path / "only_extrema.yaml"
    override.write_text(yaml.safe_dump({"experiment": {"quantile_sets": {"quartiles": None, "median_extrema": None}}}))
    config = load(CONFIG_YAML, override)
    assert config["experiment"]["quantile_sets"] == {"extrema": [0.9, 0.95, 0.99]}
    with pytest.raises(ConfigError, match="example_paths.quantile_set"):
        validate({"experiment": {"quantile_sets": {"extrema": None, "mine": [0.5]}}})
    with pytest.raises(ConfigError, match="experiment.quantile_sets: every set is null"):
        validate({"experiment": {"quantile_sets": {"extrema": None}}})
