"""The controls: random sending and distance-only, their names, thresholds,
determinism, the cell grid, the frontier roots, and the comparison at equal load."""

import math

import numpy as np
import pandas as pd
import pytest

from conftest import SIM_HYPER, corner_invalid, make_field
from msgutil.config import BUILTIN_METHODS, ConfigError, frontier_roots, study_points, validate
from msgutil.experiment.cells import calibrated_controls, cells, control_methods
from msgutil.sim.controls import CONTROL_NAMES, CONTROLS, family, random_name, random_probability
from msgutil.sim.mission import MissionSpec, run_mission
from msgutil.sim.streams import stream
from msgutil.sim.utility import UTILITIES, get_utility, threshold_for
from msgutil.stats import controls

Q = (0.5, 0.9, 0.99)
FIELD = make_field(10, 3, extent=(50.0, 50.0), seed=21, invalid=corner_invalid(10))
SPEC = MissionSpec()
SEEDS = (1, 2)


def run(method, seed, threshold=None):
    return run_mission(FIELD, SIM_HYPER, SPEC, method, Q, seed, threshold=threshold)


def counts(result):
    return result.summary["attempted"], result.summary["successful"]


@pytest.mark.parametrize("seed", SEEDS)
def test_random_at_probability_0_is_never_and_at_1_is_always(seed):
    never, always = run("never", seed), run("always", seed)
    p0 = run(random_name(0), seed, threshold_for(random_name(0), {}))
    p1 = run(random_name(1), seed, threshold_for(random_name(1), {}))
    assert counts(p0) == counts(never) and counts(p1) == counts(always)
    assert p0.summary["paths"] == never.summary["paths"] and p0.summary["rmse"] == never.summary["rmse"]
    assert p1.summary["paths"] == always.summary["paths"] and p1.summary["rmse"] == always.summary["rmse"]


def test_random_sends_about_p_and_is_deterministic_and_independent_of_other_draws():
    name = random_name(0.5)
    first, again = run(name, 1, 0.5), run(name, 1, 0.5)
    assert first.steps == again.steps and first.summary == again.summary
    sent = np.array([s["sent"] for s in first.steps] + [s["sent"] for s in run(name, 2, 0.5).steps])
    assert 0.2 < sent.mean() < 0.8  # 80 Bernoulli(0.5) decisions
    # the draw of step t of robot i is the same whatever p is: a smaller p sends a subset
    low = run(random_name(0.25), 1, 0.75)
    assert all(a["utility"] == b["utility"] for a, b in zip(first.steps, low.steps))
    assert all(b["sent"] <= a["sent"] for a, b in zip(first.steps, low.steps))


@pytest.mark.parametrize("seed", SEEDS)
def test_distance_at_threshold_0_is_always(seed):
    always, distance = run("always", seed), run("distance", seed, 0.0)
    assert counts(distance) == counts(always)
    for key in ("paths", "rmse", "estimates"):
        assert distance.summary[key] == always.summary[key]
    assert [s["reached"] for s in distance.steps] == [s["reached"] for s in always.steps]


def test_distance_score_is_the_mean_estimated_delivery_probability():
    result = run("distance", 1, 0.8)
    for step in result.steps:
        assert 0.0 <= step["utility"] <= 1.0
        assert step["sent"] == (step["utility"] >= 0.8)
    assert any(s["sent"] for s in result.steps) and not all(s["sent"] for s in result.steps)


def test_names_and_thresholds():
    assert [random_name(p) for p in (0.25, 0.5, 0.05, 1, 0)] == [
        "random_p25", "random_p50", "random_p5", "random_p100", "random_p0"]
    assert random_probability("random_p12.5") == 0.125 and random_probability("reward") is None
    assert family("random_p25") == "random" and family("distance") == "distance"
    assert threshold_for("random_p25", {}) == 0.75
    assert threshold_for("distance", {"reward": 1, "ego_reward": 2, "distance": 0.3}) == 0.3
    with pytest.raises(ValueError, match="distance"):
        threshold_for("distance", {"reward": 1, "ego_reward": 2})
    with pytest.raises(ValueError, match="unknown utility 'nope'"):
        get_utility("nope")


def test_controls_are_in_the_cell_grid_without_handshake():
    cfg = validate({})
    assert control_methods(cfg) == ["distance", "random_p25", "random_p50", "random_p75"]
    assert calibrated_controls(cfg) == ["distance"]
    grid = cells(cfg)
    extra = [c for c in grid if c.method in control_methods(cfg)]
    assert len(extra) == 4 * 3 * 5 and not any(c.handshake for c in extra)
    assert len(cells(validate({"experiment": {"controls": []}}))) == len(grid) - len(extra)


def test_frontier_roots_map_each_probability_to_the_percentile_100_times_1_minus_p():
    cfg = validate({"frontier": {"percentiles": [0, 50], "random_probabilities": [0.5, 0.25], "points": ["default"]}})
    roots = frontier_roots(cfg, study_points(cfg))
    by_pct = {pct: c["experiment"] for _, pct, c in roots.values() if pct is not None}
    assert sorted(by_pct) == [0, 50, 75]
    assert control_methods({"experiment": by_pct[50]}) == ["distance", "random_p50"]
    assert control_methods({"experiment": by_pct[0]}) == ["distance"]
    assert by_pct[75]["methods"] == [] and control_methods({"experiment": by_pct[75]}) == ["random_p25"]


def test_validation_names_the_control_keys():
    with pytest.raises(ConfigError, match=r"experiment\.controls\[0\]"):
        validate({"experiment": {"controls": ["nearest"]}})
    with pytest.raises(ConfigError, match=r"experiment\.random_probabilities\[0\]"):
        validate({"experiment": {"random_probabilities": [1.5]}})
    with pytest.raises(ConfigError, match=r"experiment\.custom_methods\.mine: cannot import 'no_such_module:f'"):
        validate({"experiment": {"custom_methods": {"mine": "no_such_module:f"}}})
    with pytest.raises(ConfigError, match=r"experiment\.custom_methods\.mine: cannot import 'math:no_such'"):
        validate({"experiment": {"custom_methods": {"mine": "math:no_such"}}})
    with pytest.raises(ConfigError, match=r"experiment\.custom_methods\.distance: the name is taken"):
        validate({"experiment": {"custom_methods": {"distance": "math:sqrt"}}})
    with pytest.raises(ConfigError, match=r"experiment\.custom_methods\.mine: 'math:pi' is not callable"):
        validate({"experiment": {"custom_methods": {"mine": "math:pi"}}})
    with pytest.raises(ConfigError, match=r"frontier\.random_probabilities\[0\]"):
        validate({"frontier": {"random_probabilities": [-0.1]}})


def test_the_names_config_reserves_are_the_simulators_methods():
    """msgutil.config (the base layer, which may not import the simulator) keeps its own
    list of built-in names: it must be exactly the paper's utilities and the controls, and
    a random control's name is refused too."""
    assert set(CONTROLS) <= set(CONTROL_NAMES)
    assert sorted(BUILTIN_METHODS) == sorted(set(UTILITIES) | set(CONTROL_NAMES))
    for name in [*BUILTIN_METHODS, random_name(0.3)]:
        with pytest.raises(ConfigError, match=rf"experiment\.custom_methods\.{name}: the name is taken"):
            validate({"experiment": {"custom_methods": {name: "math:sqrt"}}})


def curve(method, loads, errors, half_width):
    return pd.DataFrame({
        "method": method, "percentile": np.arange(len(loads), dtype=float), "attempted_mean": loads,
        "rmse_change_pct": errors, "rmse_change_ci_low": np.asarray(errors) - half_width,
        "rmse_change_ci_high": np.asarray(errors) + half_width,
    })


def test_equal_load_comparison_interpolates_the_utility_at_the_controls_loads():
    utility = curve("reward", [10.0, 30.0], [20.0, 0.0], 1.0)  # error 10 at load 20
    cases = {  # control error at loads 20 and 40 (40 is outside reward's range and ignored)
        controls.BETTER: [15.0, -50.0],
        controls.WORSE: [5.0, 50.0],
        controls.UNDECIDED: [11.0, -50.0],
    }
    for statement, errors in cases.items():
        table = pd.concat([utility, curve("distance", [20.0, 40.0], errors, 1.0)])
        row = controls.compare(table, "reward", "distance")
        assert row["statement"] == statement and row["n_loads"] == 1 and row["load_from"] == 20.0
        assert row["difference"] == pytest.approx(errors[0] - 10.0)
    mixed = pd.concat([curve("reward", [10.0, 30.0], [20.0, 0.0], 0.5), curve("distance", [12.0, 28.0], [0.0, 10.0], 0.5)])
    assert controls.compare(mixed, "reward", "distance")["statement"] == controls.MIXED
    apart = pd.concat([utility, curve("distance", [50.0, 60.0], [0.0, 0.0], 1.0)])
    assert controls.compare(apart, "reward", "distance")["n_loads"] == 0


def test_equal_load_equivalence_needs_every_gap_strictly_within_the_margin():
    """A gap is every difference both CIs allow at a common load; the curves are equivalent
    when every gap lies strictly inside (-δ, δ), which takes precedence over CIs apart."""
    utility = curve("reward", [10.0, 30.0], [0.5, 0.5], 0.25)
    close = pd.concat([utility, curve("distance", [15.0, 25.0], [0.75, 0.25], 0.25)])  # gaps [-.25, .75], [-.75, .25]
    assert controls.compare(close, "reward", "distance")["statement"] == controls.UNDECIDED  # no margin
    assert controls.compare(close, "reward", "distance", margin=0.875)["statement"] == controls.EQUIVALENT
    at_margin = controls.compare(close, "reward", "distance", margin=0.75, n_seeds=30)
    assert at_margin["statement"] == controls.UNDECIDED and at_margin["largest_gap"] == 0.75  # a bound at δ is not within
    # seeds: every half-width of the gaps is 0.5 around centres +-0.25: the gaps exclude 0 once they shrink
    # below half (apart), and fit in +-0.75 once they shrink below 1 -> 30 / 1 + 1; the nearer route wins
    assert at_margin["seeds_needed"] == 31
    assert controls.compare(close, "reward", "distance", margin=0.5, n_seeds=30)["seeds_needed"] == 121
    apart = pd.concat([curve("reward", [10.0, 30.0], [0.0, 0.0], 0.125), curve("distance", [20.0], [0.5], 0.125)])
    assert controls.compare(apart, "reward", "distance", margin=0.5)["statement"] == controls.BETTER  # gap [.25, .75]
    assert controls.compare(apart, "reward", "distance", margin=1.0)["statement"] == controls.EQUIVALENT
    claim = controls.frontier_claims("p", controls.comparisons(apart, 1.0, 30)).iloc[0]
    assert (claim["verdict"], claim["bearing"], claim["margin"]) == ("negligible", "contradicts", 1.0)


def test_control_points_at_always_or_never_load_are_left_out():
    """At Always's load (every message sent) every method is Always, cell for cell: such a
    control point says nothing, so it is not a common load (nor is Never's)."""
    endpoints = pd.DataFrame({"method": ["always", "never"], "percentile": np.nan, "attempted_mean": [40.0, 0.0]})
    utility = curve("reward", [0.0, 20.0, 40.0], [30.0, 10.0, 0.0], 1.0)
    only_at_ends = pd.concat([endpoints, utility, curve("distance", [0.0, 40.0, 40.0], [50.0, 5.0, 5.0], 1.0)])
    row = controls.compare(only_at_ends, "reward", "distance")
    assert row["n_loads"] == 0 and math.isnan(row["difference"]) and row["statement"] == controls.NO_COMMON_LOAD
    assert set(controls.frontier_claims("p", controls.comparisons(only_at_ends))["verdict"]) == {"not evaluable"}
    inside = pd.concat([endpoints, utility, curve("distance", [20.0, 40.0], [15.0, 0.0], 1.0)])
    row = controls.compare(inside, "reward", "distance")
    assert row["n_loads"] == 1 and row["load_from"] == row["load_to"] == 20.0 and row["statement"] == controls.BETTER


def test_frontier_claims_one_per_utility_method_and_reading_with_no_paper_value():
    table = pd.concat([curve("reward", [10.0, 30.0], [20.0, 0.0], 1.0), curve("action", [10.0, 30.0], [20.0, 0.0], 1.0),
                       curve("distance", [20.0], [15.0], 1.0), curve("random", [20.0], [5.0], 1.0)])
    table["rmse_mean_change_pct"] = table["rmse_change_pct"] + 10  # a second reading
    table["rmse_mean_change_ci_low"], table["rmse_mean_change_ci_high"] = table["rmse_change_ci_low"] + 10, table["rmse_change_ci_high"] + 10
    found = controls.comparisons(table)
    claims = controls.frontier_claims("default", found)
    assert sorted(claims["claim"]) == sorted([
        "beats_distance_equal_load_action", "beats_distance_equal_load_reward",
        "beats_distance_equal_load_action_mean", "beats_distance_equal_load_reward_mean"])
    assert sorted(set(claims["reading"])) == ["mean", "median"]
    assert set(claims["verdict"]) == {"direction holds"} and claims["paper_value"].isna().all()
    text = controls.control_text(found, 120)
    assert text.count("\n") == 2 * 2 * 2 and "Random" in text and "Distance-only" in text
    assert math.isnan(controls.compare(table, "reward", "nothing")["difference"])


@pytest.mark.parametrize("per_set", [False, True])
def test_calibrate_records_the_controls_thresholds_snapped_and_serves_them(tmp_path, per_set):
    from msgutil import files
    from msgutil.experiment import cells as experiment
    from msgutil.numerics import snap
    from msgutil.stages import calibration as stages

    config = validate({
        "mission": {"n_robots": 3, "budget": 3},
        "thresholds": {"per_quantile_set": per_set},
        "experiment": {"calibration_seeds": [7], "seeds": [0], "custom_methods": {"mine": "msgutil.sim.controls:distance"},
                       "quantile_sets": {"extrema": [0.9, 0.99]}},
    })
    field = make_field(8, 3, extent=(40.0, 40.0), seed=5, invalid=corner_invalid(8))
    field.save(tmp_path / "field.npz")
    files.write_yaml(vars(SIM_HYPER), tmp_path / "gp.yaml")
    out, csv = tmp_path / "thresholds.yaml", tmp_path / "utilities.csv"
    stages.calibrate(config, tmp_path / "field.npz", tmp_path / "gp.yaml", out, csv)
    data = files.read_yaml(out)
    assert data["controls"] == ["distance", "mine"]
    entry = data["by_quantile_set"]["extrema"] if per_set else data
    served = experiment.read_thresholds(out, "extrema")
    assert served["distance"] == entry["distance"] == snap(entry["raw"]["distance"]) == served["mine"]
    observed = stages.read_utilities(csv)["distance"]
    assert served["distance"] == snap(float(np.percentile(observed, 25))) and 0 < served["distance"] <= 1
    assert threshold_for("distance", served) == served["distance"]


def test_the_environments_summary_counts_each_statement_and_names_the_told_ones():
    from msgutil.reports.environments import control_summary  # noqa: PLC0415

    endpoints = pd.DataFrame({"method": ["always", "never"], "percentile": np.nan, "attempted_mean": [40.0, 0.0]})
    table = pd.concat([endpoints, curve("reward", [10.0, 30.0], [20.0, 0.0], 1.0),
                       curve("action", [35.0, 40.0], [0.0, 0.0], 1.0),
                       curve("distance", [20.0, 40.0], [15.0, 0.0], 1.0)])
    lines = control_summary({"Here": {"frontier": table, "comparisons": controls.comparisons(table)},
                             "No frontier": {"frontier": None}})
    assert lines == ["- Here: of 2 comparisons, 1 better, 1 with no common load; "
                     "Reward against Distance-only better (median of paired RMSE changes vs Always)."]


def test_the_frontier_controls_root_holds_the_dense_control_settings():
    cfg = validate({"frontier": {"points": ["default"], "dense_controls": {
        "distance_percentiles": [42.5], "send_at_atom": [0.25, 0.5], "random_probabilities": [0.85]}}})
    roots = frontier_roots(cfg, study_points(cfg))
    point, pct, root = roots["results/study/default/frontier/controls"]
    assert (point, pct) == ("results/study/default", None)
    assert root["experiment"]["methods"] == ["distance_q42.5", "distance_a25", "distance_a50"]
    assert control_methods(root) == ["random_p85"] and root["experiment"]["handshake"] == [False]
    assert {family(m) for m in root["experiment"]["methods"]} == {"distance"}
    none = validate({"frontier": {"points": ["default"]}, "experiment": {"controls": []}})
    assert not any(pct is None for _, pct, _ in frontier_roots(none, study_points(none)).values())


ATOM = 0.5  # p_success(r): distance's U when every teammate is believed at or beyond r (eq. 13)


@pytest.mark.parametrize("seed", SEEDS)
def test_distance_at_its_atom_sends_there_with_its_probability_and_above_it_always(seed):
    plain = run("distance", seed, ATOM)  # the paper's rule at T = 1/2: U >= 1/2 always, every message sent
    assert plain.summary["attempted"] == run("always", seed).summary["attempted"]
    nothing_at_atom = run("distance", seed, math.nextafter(ATOM, 1.0))
    assert run("distance_a0", seed, ATOM).steps == nothing_at_atom.steps
    assert run("distance_a100", seed, ATOM).steps == plain.steps
    half = run("distance_a50", seed, ATOM)
    at_atom = [s for s in half.steps if s["utility"] == ATOM]
    assert at_atom and any(s["utility"] > ATOM for s in half.steps)
    for s in half.steps:  # above the atom: sent; at it: sent iff its own draw is below s
        draw = stream(seed, "atom_control", s["step"], s["robot"]).random()
        assert s["sent"] == (s["utility"] > ATOM or draw < 0.5)
    assert get_utility("distance_a50") is get_utility("distance_q42.5") is CONTROLS["distance"]


def test_the_frontiers_distance_settings_are_reserved_names():
    for name in ("distance_q42", "distance_a50"):
        with pytest.raises(ConfigError, match=rf"experiment\.custom_methods\.{name}: the name is taken"):
            validate({"experiment": {"custom_methods": {name: "math:sqrt"}}})


def test_the_verdict_tables_say_better_equivalent_or_undecided_with_the_seeds():
    from msgutil.reports.environments import frontier_verdicts  # noqa: PLC0415

    endpoints = pd.DataFrame({"method": ["always", "never"], "percentile": np.nan, "attempted_mean": [40.0, 0.0]})
    table = pd.concat([endpoints, curve("reward", [10.0, 30.0], [20.0, 0.0], 1.0),
                       curve("action", [10.0, 30.0], [15.0, 15.0], 0.2),     # gap [-1.2, 1.2] at load 20
                       curve("ego_reward", [10.0, 30.0], [15.0, 15.0], 5.0),  # gap [-6, 6]
                       curve("distance", [20.0, 40.0], [15.0, 0.0], 1.0)])
    found = controls.comparisons(table, margin=1.84, n_seeds=30)
    lines = frontier_verdicts({"Here": {"point": "here", "frontier": table, "comparisons": found}}, "distance")
    assert lines[0] == "| Point | Utility | Median RMSE change |"
    rows = {line.split(" | ")[1]: line.split(" | ")[2].rstrip(" |") for line in lines[2:]}
    assert rows["Reward"] == "better"  # 10 +- 1 against 15 +- 1 at load 20
    assert rows["Action"] == "equivalent within ±1.84 pp"
    # gap 0 +- 6 shrinks within +-1.84 at more than 30 (6 / 1.84)^2 = 318.98 seeds
    assert rows["Ego-reward"] == f"undecided ({math.floor(30 * (6 / 1.84) ** 2) + 1} seeds)"



def test_the_environments_report_gives_each_environments_seeds():
    from msgutil.reports.environments import _seeds_text  # noqa: PLC0415

    def env(point, n):
        return {"point": point, "claims": pd.DataFrame({"n_seeds": [n, n, np.nan]})}

    same = {"A": env("a", 30), "B": env("b", 30)}
    assert _seeds_text(same) == "30"
    assert _seeds_text(same | {"C": env("c", 126), "D": env("d", 105)}) == "30 (`c` 126, `d` 105)"
