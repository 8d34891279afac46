"""Study points, the matched-environment grid, frontier roots, rule key subsets and batches."""

from __future__ import annotations

import pytest

from msgutil.config import (
    MATCHED,
    ConfigError,
    frontier_roots,
    match_candidates,
    match_grid,
    match_team_candidates,
    model_reading,
    study_points,
    subset,
    validate,
)
from msgutil.experiment.cells import batches, budget_batch_sizes, cell_from_stem, cells
from msgutil.experiment import sharing


def base(**study) -> dict:
    return validate({"study": {"points": {}, "match": None, "match_team": None} | study, "frontier": {"points": []}})


def test_subset_keeps_exactly_the_dotted_keys():
    cfg = validate({})
    out = subset(cfg, ["gp", "experiment.seeds", "experiment.quantile_sets.extrema"])
    assert out == {
        "gp": cfg["gp"],
        "experiment": {"seeds": cfg["experiment"]["seeds"], "quantile_sets": {"extrema": [0.9, 0.95, 0.99]}},
    }
    out["gp"]["mean"] = -1.0
    assert cfg["gp"]["mean"] != -1.0  # a copy, not a view


def test_a_point_merges_its_overrides_and_writes_under_the_study_dir():
    cfg = base(dir="out/study", seeds=7, points={"budget3": {"mission": {"budget": 3}}, "plain": {}})
    points = study_points(cfg)
    assert list(points) == ["budget3", "plain"]
    assert points["budget3"]["mission"]["budget"] == 3
    assert points["budget3"]["mission"]["n_robots"] == cfg["mission"]["n_robots"]
    assert points["plain"]["output"]["dir"] == "out/study/plain"
    assert points["plain"]["experiment"]["seeds"] == list(range(7))
    assert points["plain"] == validate(points["plain"])  # complete and valid on its own


def test_a_point_keeps_its_own_seeds_and_a_null_point_is_removed():
    cfg = base(points={"few": {"experiment": {"seeds": [3, 4]}}, "gone": None})
    points = study_points(cfg)
    assert list(points) == ["few"]
    assert points["few"]["experiment"]["seeds"] == [3, 4]


def test_the_model_reading_label_says_where_planning_reads_values():
    reads = {"planner": {"reads_values": True}}
    l40 = {"gp": {"fixed": {"length_scale_m": 40}}}
    points = study_points(base(points={"fit": {}, "l40": l40, "reads": reads, "reads_l40": reads | l40}))
    labels = {name: model_reading(name, cfg) for name, cfg in points.items()}
    assert labels["reads"] == labels["fit"] + ", planning reads values"
    assert labels["reads_l40"] == labels["l40"] + ", planning reads values"
    assert len(set(labels.values())) == 4  # four columns of the readings table
    committed = study_points(validate({}))
    assert [p for p, cfg in committed.items() if cfg["planner"]["reads_values"]] == ["reads_values", "reads_values_l40"]
    assert committed["reads_values_l40"]["gp"]["fixed"] == committed["gp_l40"]["gp"]["fixed"]


def test_a_bad_point_value_names_the_point_and_the_key():
    cfg = base(points={"bad": {"mission": {"budget": 0}}})
    with pytest.raises(ConfigError, match=r"study point 'bad': config key mission.budget"):
        study_points(cfg)


@pytest.mark.parametrize("key", ["output", "study"])
def test_a_point_may_not_set_output_or_study(key):
    cfg = base(points={"p": {key: {"dir": "elsewhere"}}})
    with pytest.raises(ConfigError, match=r"study.points.p: output and study are set by the study"):
        study_points(cfg)


def test_evaluation_seeds_of_a_point_must_stay_disjoint_from_calibration_seeds():
    cfg = base(seeds=5, points={"p": {"experiment": {"calibration_seeds": [2]}}})
    with pytest.raises(ConfigError, match="calibration_seeds"):
        study_points(cfg)


def test_match_grid_is_the_product_of_fractions_and_patch_scales():
    cfg = base(match={"water_fraction": [0.5, 1.0], "smallest_patch_m": [5, 10]})
    grid = match_grid(cfg)
    assert grid == {
        "water50_patch5m": {"water_fraction": 0.5, "patch_scales_m": [5, 10, 15]},
        "water50_patch10m": {"water_fraction": 0.5, "patch_scales_m": [10, 20, 30]},
        "water100_patch5m": {"water_fraction": 1.0, "patch_scales_m": [5, 10, 15]},
        "water100_patch10m": {"water_fraction": 1.0, "patch_scales_m": [10, 20, 30]},
    }
    candidates = match_candidates(cfg)
    assert list(candidates) == list(grid)
    for name, cand in candidates.items():
        assert cand["experiment"]["methods"] == ["always"] and cand["experiment"]["handshake"] == [False]
        assert cand["scene"]["water_fraction"] == grid[name]["water_fraction"]
        assert cand["output"]["dir"] == f"results/study/match/{name}"
    assert MATCHED in study_points(cfg)


def test_no_match_no_candidates_and_the_matched_name_is_reserved():
    assert match_grid(base()) == {} and match_candidates(base()) == {}
    cfg = base(match={}, points={MATCHED: {}})
    with pytest.raises(ConfigError, match=f"study.points.{MATCHED}"):
        study_points(cfg)


def test_frontier_roots_sweep_the_percentile_at_each_named_point():
    cfg = validate({"study": {"points": {"a": {}}, "match": None},
                    "frontier": {"points": ["a"], "percentiles": [0, 50], "methods": ["action"],
                                 "random_probabilities": [1.0, 0.5]}})
    roots = frontier_roots(cfg, study_points(cfg))
    assert list(roots) == ["results/study/a/frontier/p0", "results/study/a/frontier/p50",
                           "results/study/a/frontier/controls"]
    point, pct, sweep = roots["results/study/a/frontier/p50"]
    assert (point, pct) == ("results/study/a", 50)
    assert sweep["thresholds"]["percentile"] == 50
    assert sweep["experiment"]["methods"] == ["action"] and sweep["experiment"]["handshake"] == [False]


def test_frontier_of_an_unknown_point_fails_naming_the_key():
    cfg = validate({"study": {"points": {"a": {}}, "match": None}, "frontier": {"points": ["b"]}})
    with pytest.raises(ConfigError, match=r"frontier.points: \['b'\]"):
        frontier_roots(cfg, study_points(cfg))


@pytest.mark.parametrize("per_batch", [1, 7, 100, 1000])
def test_batches_partition_the_cells_evenly(per_batch):
    cfg = validate({"compute": {"cells_per_batch": per_batch}})
    every = cells(cfg)
    parts = batches(cfg)
    flat = [c for part in parts for c in part]
    assert sorted(flat, key=lambda c: c.stem) == sorted(every, key=lambda c: c.stem)
    assert len(flat) == len(set(flat))
    # a batch holds whole groups of cells that share a trajectory (one simulated per group)
    shared = sharing.groups(every)
    where = {c: i for i, part in enumerate(parts) for c in part}
    assert all(len({where[c] for c in group}) == 1 for group in shared)
    simulated = [len(sharing.groups(part)) for part in parts]
    assert max(simulated) <= per_batch and max(simulated) - min(simulated) <= 1
    assert len(parts) == -(-len(shared) // per_batch)


def test_a_given_batch_size_replaces_cells_per_batch():
    assert batches(validate({}), 7) == batches(validate({"compute": {"cells_per_batch": 7}}))
    assert batches(validate({}), None) == batches(validate({}))


# {root: (simulated cells per stage of seeds, compute.cells_per_batch)}: 7 + 1 + 7 batches
# at their own sizes
BUDGETED = {"a": ([630], 100), "b": ([20], 100), "c": ([330], 50)}


def test_a_budget_that_holds_every_root_at_its_own_size_keeps_them():
    assert budget_batch_sizes(BUDGETED, 20, 5) == {"a": 100, "b": 100, "c": 50}
    assert budget_batch_sizes(BUDGETED | {"empty": ([], 100)}, 20, 5)["empty"] == 100


def test_a_tight_budget_gives_every_root_the_smallest_common_size_that_fits():
    # 7 batches left: 165 cells make 4 + 1 + 2; 164 would make 4 + 1 + 3
    assert budget_batch_sizes(BUDGETED, 12, 5) == {"a": 165, "b": 165, "c": 165}
    # one batch per root
    assert budget_batch_sizes(BUDGETED, 8, 5) == {"a": 630, "b": 630, "c": 630}


def test_a_budget_counts_each_stage_of_seeds_apart():
    # a's 630 cells in stages of 600 and 30 need 2 batches even at size 630: one per stage
    staged = BUDGETED | {"a": ([600, 30], 100)}
    assert budget_batch_sizes(staged, 9, 5) == {"a": 600, "b": 600, "c": 600}
    with pytest.raises(ConfigError, match=r"which need at least 9"):
        budget_batch_sizes(staged, 8, 5)


def test_a_second_stage_of_seeds_leaves_the_first_stages_batches_as_they_were():
    # study.seeds (30) first-stage seeds, then 10 of a second stage
    first = validate({"compute": {"cells_per_batch": 7}, "experiment": {"seeds": list(range(30))}})
    second = validate({"compute": {"cells_per_batch": 7}, "experiment": {"seeds": list(range(40))}})
    before, after = batches(first), batches(second)
    assert after[:len(before)] == before
    assert all(c.seed >= 30 for part in after[len(before):] for c in part)
    assert sorted(c.stem for part in after for c in part) == sorted(c.stem for c in cells(second))


def test_a_budget_below_one_batch_per_root_names_the_key_and_the_least_budget():
    with pytest.raises(ConfigError, match=r"compute.job_budget: 7 jobs cannot hold .* which need at least 8"):
        budget_batch_sizes(BUDGETED, 7, 5)


@pytest.mark.parametrize("value", [0, 2.5, "many"])
def test_a_budget_is_a_positive_integer_or_null(value):
    assert validate({})["compute"]["job_budget"] is None
    with pytest.raises(ConfigError, match="compute.job_budget"):
        validate({"compute": {"job_budget": value}})


def test_a_point_may_not_set_the_budget():
    with pytest.raises(ConfigError, match=r"study.points.p.compute.job_budget: the budget is the whole workflow's"):
        study_points(base(points={"p": {"compute": {"job_budget": 10}}}))


def test_cell_stems_round_trip():
    for cell in cells(validate({})):
        assert cell_from_stem(cell.stem) == cell
    with pytest.raises(ValueError, match="not a cell stem"):
        cell_from_stem("extrema/action/maybe/seed0")


def test_no_team_match_no_team_candidates_and_no_point():
    cfg = base(match_team=None)
    assert match_team_candidates(cfg) == {} and "team_matched" not in study_points(cfg)
    candidates = match_team_candidates(base(match_team={"length_scales_m": [20], "smallest_patch_m": [10]}))
    assert list(candidates) == ["l20m_patch10m"]
    only = candidates["l20m_patch10m"]
    assert only["experiment"]["methods"] == ["always", "never"] and only["gp"]["fixed"] == {"length_scale_m": 20}


def test_match_candidates_run_no_control_nor_users_method():
    custom = {"closeness": "outside_utility:closeness"}
    for study in ({"match_team": {"length_scales_m": [20], "smallest_patch_m": [10]}},
                  {"match": {"water_fraction": [1.0], "smallest_patch_m": [10]}}):
        cfg = validate(base(**study) | {"experiment": validate({})["experiment"] | {"custom_methods": custom}})
        assert cfg["experiment"]["custom_methods"] == custom
        candidates = {**match_team_candidates(cfg), **match_candidates(cfg)}
        assert candidates
        for candidate in candidates.values():
            assert candidate["experiment"]["custom_methods"] == {} and candidate["experiment"]["controls"] == []
            assert {c.method for c in cells(candidate)} <= {"always", "never"}
