"""The second stage of seeds: the width-only rule, the plan per point, and its config."""

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from msgutil.config import ConfigError, study_points, validate
from msgutil.stats import second_stage

CONFIG = Path(__file__).resolve().parent.parent / "config"


def claims(widths, margin=1.0, estimates=None, verdicts=None):
    n = len(widths)
    estimates = np.zeros(n) if estimates is None else np.asarray(estimates, dtype=float)
    return pd.DataFrame({
        "claim": [f"c{i}" for i in range(n)], "estimate": estimates,
        "ci_low": estimates - np.asarray(widths) / 2, "ci_high": estimates + np.asarray(widths) / 2,
        "margin": margin, "verdict": verdicts or ["inconclusive"] * n,
    })


@pytest.mark.parametrize("width", [1.0, 1.5, 2.0, 3.7])
def test_the_seeds_are_the_fewest_at_which_the_width_falls_below_the_margin(width):
    n = second_stage.seeds_for_width(width, 1.0, 30)
    assert width * math.sqrt(30 / n) < 1.0
    assert width * math.sqrt(30 / (n - 1)) >= 1.0
    assert second_stage.seeds_for_width(2.0, 1.0, 30) == 121  # 30 (2 / 1)^2 = 120 is not below: 121


def test_a_width_already_below_the_margin_needs_no_more_seeds():
    assert second_stage.seeds_for_width(0.5, 1.0, 30) == 30
    assert math.isnan(second_stage.seeds_for_width(math.nan, 1.0, 30))


def test_a_ci_narrower_than_its_margin_decides_whatever_its_estimate():
    # the reason for the rule: inside (-d, d) if it holds 0, else it excludes 0
    for estimate in np.linspace(-2, 2, 81):
        low, high = estimate - 0.45, estimate + 0.5  # width 0.95 < 1
        assert (-1 < low and high < 1) or low > 0 or high < 0


def test_a_point_gets_the_largest_seeds_within_the_cap_and_the_rest_is_beyond_it():
    frame = claims([0.5, 1.5, 2.0, 5.0])  # 30, 68, 121, 751 seeds
    plan = second_stage.plan({"a": frame}, {}, 30, 150)
    assert plan["points"] == {"a": 121}
    beyond = [e["estimand"] for e in plan["estimands"] if not e["within_cap"]]
    assert beyond == ["c3"]
    assert second_stage.plan({"a": frame}, {}, 30, 100)["points"] == {"a": 68}
    assert second_stage.plan({"a": claims([0.5])}, {}, 30, 150)["points"] == {"a": 30}


def test_the_plan_reads_no_estimate_and_no_verdict():
    widths = [0.5, 1.5, 2.0, 5.0]
    one = second_stage.plan({"a": claims(widths)}, {}, 30, 150)
    other = second_stage.plan({"a": claims(widths, estimates=[3, -1, 0.2, 9], verdicts=["negligible"] * 4)}, {},
                              30, 150)
    assert one["points"] == other["points"]
    assert [e["seeds"] for e in one["estimands"]] == [e["seeds"] for e in other["estimands"]]


def paired(widths, margin=1.0, verdict="undecided"):
    n = len(widths)
    return pd.DataFrame({"method": ["action"] * n, "control": [f"c{i}" for i in range(n)],
                         "error": "rmse_change_pct", "n_loads": [3] * (n - 1) + [0],
                         "difference": 0.0, "ci_low": -np.asarray(widths) / 2, "ci_high": np.asarray(widths) / 2,
                         "margin": margin, "verdict": verdict, "statement": "cannot be told"})


def test_a_frontier_points_study_point_gets_at_least_its_frontiers_seeds():
    plan = second_stage.plan({"a": claims([0.5]), "b": claims([0.5])}, {"a": paired([2.0, 9.0])}, 30, 150)
    assert plan["frontier"] == {"a": 121}  # the comparison without a common load is no estimand
    assert plan["points"] == {"a": 121, "b": 30}
    assert plan["frontier_widths"] == "paired"


def test_a_comparisons_width_is_its_paired_ci_of_the_first_stage():
    (estimand,) = second_stage.plan({}, {"a": paired([2.0, 9.0])}, 30, 150)["estimands"]
    assert estimand["estimand"] == "action_vs_c0_rmse_change_pct" and estimand["width"] == 2.0
    # its first-stage verdict is the paired one, and a change is judged against the paired verdict
    plan = second_stage.plan({}, {"a": paired([2.0, 9.0])}, 30, 150)
    assert second_stage.changed_verdicts(plan, {}, {"a": paired([1.0, 1.0], verdict="better")}) == [
        {"point": "a", "kind": "frontier", "estimand": "action_vs_c0_rmse_change_pct",
         "first_stage": "undecided", "now": "better"}]
    assert second_stage.changed_verdicts(plan, {}, {"a": paired([1.0, 1.0])}) == []


def test_a_plan_made_before_the_paired_rule_is_judged_by_the_overlap_statement():
    old = {"estimands": [{"point": "a", "kind": "frontier", "estimand": "action_vs_c0_rmse_change_pct",
                          "first_stage_verdict": "cannot be told"}]}
    assert second_stage.changed_verdicts(old, {}, {"a": paired([1.0, 1.0], verdict="better")}) == []


def test_recorded_claims_stand_for_a_second_stage_points_first_stage():
    first = second_stage.plan({"a": claims([0.5, 2.0])}, {}, 30, 150)
    again = second_stage.plan({"a": None, "b": claims([1.5])}, {}, 30, 150, second_stage.recorded_claims(first))
    assert again["points"] == {"a": 121, "b": 68}
    assert [e for e in again["estimands"] if e["point"] == "a"] == first["estimands"]


def test_changed_verdicts_compare_the_first_stage_with_now():
    plan = second_stage.plan({"a": claims([2.0, 2.0])}, {}, 30, 150)
    now = claims([1.0, 1.0], verdicts=["negligible", "inconclusive"])
    assert second_stage.changed_verdicts(plan, {"a": now}, {}) == [
        {"point": "a", "kind": "claim", "estimand": "c0", "first_stage": "inconclusive", "now": "negligible"}]


def write_plan(path, points, first=30):
    path.write_text(yaml.safe_dump({"first_stage_seeds": first, "points": points}))
    return str(path)


def study(plan, cap=150):
    return validate({"study": {"points": {"a": {}, "b": {}}, "match": None, "match_team": None,
                               "second_stage": {"plan": plan, "cap": cap}}})


def test_a_plan_sets_each_points_seeds(tmp_path):
    points = study_points(study(write_plan(tmp_path / "plan.yaml", {"a": 45})))
    assert points["a"]["experiment"]["seeds"] == list(range(45))
    assert points["b"]["experiment"]["seeds"] == list(range(30))
    assert study_points(study(None))["a"]["experiment"]["seeds"] == list(range(30))


def test_a_plan_leaves_out_the_points_the_configuration_does_not_have(tmp_path):
    # a configuration without the plan's points (here 20 first-stage seeds) runs one stage
    plan = write_plan(tmp_path / "plan.yaml", {"z": 45, "a": 40})
    assert {n: len(p["experiment"]["seeds"]) for n, p in study_points(study(plan)).items()} == {"a": 40, "b": 30}
    other = write_plan(tmp_path / "other.yaml", {"z": 45}, first=20)
    assert {n: len(p["experiment"]["seeds"]) for n, p in study_points(study(other)).items()} == {"a": 30, "b": 30}


@pytest.mark.parametrize("points, first, message", [
    ({"a": 45}, 20, "made from 20 first-stage seeds"),
    ({"a": 151}, 30, r"outside \[study.seeds, study.second_stage.cap\]"),
])
def test_a_bad_plan_fails_naming_the_key(tmp_path, points, first, message):
    with pytest.raises(ConfigError, match=rf"study\.second_stage\.plan: .*{message}"):
        study_points(study(write_plan(tmp_path / "plan.yaml", points, first)))
    with pytest.raises(ConfigError, match=r"study\.second_stage\.plan: .* is not a readable plan"):
        study_points(study(str(tmp_path / "missing.yaml")))


def test_the_reports_say_the_rule_the_seeds_and_what_changed():
    from markdown_text import rough_edges  # noqa: PLC0415

    from msgutil.reports.study import second_stage_lines  # noqa: PLC0415

    plan = second_stage.plan({"a": claims([2.0, 9.0]), "b": claims([0.5])}, {}, 30, 150)
    now = {"a": claims([1.0, 4.0], verdicts=["negligible", "inconclusive"]), "b": claims([0.4])}
    text = "\n".join(second_stage_lines(plan, second_stage.changed_verdicts(plan, now, {}), "claim"))
    assert "| `a` | 121 |" in text and "| `b` | 30 |" in text
    assert "1 of the claims' estimands would need more than 150 seeds" in text
    assert "- `a` `c0`: inconclusive → **negligible**" in text and "`c1`" not in text
    assert rough_edges(text) == []
    unchanged = "\n".join(second_stage_lines(plan, [], "claim"))
    assert "No verdict of the claims' estimands changed between the stages." in unchanged and "points only" not in unchanged
    only_a = "\n".join(second_stage_lines(second_stage.restrict(plan, ["a"]), [], "claim"))
    assert "| `a` | 121 |" in only_a and "`b`" not in only_a
    assert "every other point keeps its 30 first-stage seeds" in only_a


def test_the_committed_configurations_plan_is_the_whole_plan_at_its_points():
    whole = yaml.safe_load((CONFIG / "second_stage.yaml").read_text())
    path = yaml.safe_load((CONFIG / "config.yaml").read_text())["study"]["second_stage"]["plan"]
    run = yaml.safe_load((CONFIG.parent / path).read_text())
    assert run == second_stage.restrict(whole, run["selected_points"])


def test_the_committed_plan_follows_from_its_own_widths_by_the_rule():
    plan = yaml.safe_load((CONFIG / "second_stage.yaml").read_text())
    n1, cap = plan["first_stage_seeds"], plan["cap"]
    for e in plan["estimands"]:
        assert e["seeds"] == second_stage.seeds_for_width(e["width"], e["margin"], n1)
        assert e["within_cap"] == (e["seeds"] <= cap)
    assert plan["frontier_widths"] == "paired"
    for kind, key in (("claim", "points"), ("frontier", "frontier")):
        kept = plan["kept"][key]
        for point, n in plan[key].items():
            asked = [e["seeds"] for e in plan["estimands"] if e["point"] == point and e["kind"] == kind
                     and e["within_cap"]]
            assert n >= max([n1, *asked])
            if kind == "frontier":  # the rule's seeds, or more that an earlier plan ran
                assert (kept[point] == max([n1, *asked]) < n) if point in kept else n == max([n1, *asked])


def test_plan_seeds_reads_the_first_stage_and_refuses_a_second(tmp_path):
    from msgutil import cli  # noqa: PLC0415

    committed = yaml.safe_load((CONFIG / "config.yaml").read_text())["study"]["points"]  # removed key by key: null
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(yaml.safe_dump({"study": {"dir": str(tmp_path / "study"),
                                             "points": dict.fromkeys(committed) | {"a": {}, "b": {}},
                                             "match": None, "match_team": None, "second_stage": {"plan": None}},
                                   "frontier": {"points": []}}))
    for name, widths in (("a", [0.5, 2.0]), ("b", [1.5])):
        (tmp_path / "study" / name / "stats").mkdir(parents=True)
        claims(widths).assign(n_seeds=30).to_csv(tmp_path / "study" / name / "stats" / "claims.csv", index=False)
    out = tmp_path / "plan.yaml"
    committed_only = ["plan-seeds", "--config", str(CONFIG / "config.yaml"), "--out", str(out)]
    args = [*committed_only, "--config", str(cfg)]
    assert cli.main(args) == 0
    assert yaml.safe_load(out.read_text())["points"] == {"a": 121, "b": 68}
    assert cli.main([*args, "--points", "b"]) == 0
    only_b = yaml.safe_load(out.read_text())
    assert only_b["points"] == {"b": 68} and only_b["selected_points"] == ["b"]
    assert {e["point"] for e in only_b["estimands"]} == {"b"}
    with pytest.raises(SystemExit, match=r"--points: not study points of the plan: \['c'\]"):
        cli.main([*args, "--points", "c"])
    claims([0.5, 2.0]).assign(n_seeds=121).to_csv(tmp_path / "study" / "a" / "stats" / "claims.csv", index=False)
    with pytest.raises(SystemExit, match="claims of a are not from study.seeds = 30 first-stage seeds"):
        cli.main(args)
    # a second stage's claims: the running plan's record of the first stage stands for them
    running = tmp_path / "running.yaml"
    running.write_text(yaml.safe_dump(second_stage.restrict(second_stage.plan(
        {"a": claims([0.5, 2.0]), "b": claims([1.5])}, {}, 30, 150), ["a"])))
    cfg.write_text(cfg.read_text().replace("plan: null", f"plan: {running}"))
    assert cli.main(args) == 0
    assert yaml.safe_load(out.read_text())["points"] == {"a": 121, "b": 68}


def test_plan_seeds_needs_every_frontier_points_first_stage_paired_comparisons(tmp_path):
    from msgutil import cli  # noqa: PLC0415

    committed = yaml.safe_load((CONFIG / "config.yaml").read_text())["study"]["points"]
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(yaml.safe_dump({"study": {"dir": str(tmp_path / "study"), "points": dict.fromkeys(committed)
                                             | {"a": {}}, "match": None, "match_team": None,
                                             "second_stage": {"plan": None}}, "frontier": {"points": ["a"]}}))
    stats = tmp_path / "study" / "a" / "stats"
    stats.mkdir(parents=True)
    claims([0.5]).assign(n_seeds=30).to_csv(stats / "claims.csv", index=False)
    args = ["plan-seeds", "--config", str(CONFIG / "config.yaml"), "--config", str(cfg),
            "--out", str(tmp_path / "plan.yaml")]
    with pytest.raises(SystemExit, match="frontier_paired_first_stage.csv not found"):
        cli.main(args)
    paired([2.0, 9.0]).assign(n_seeds=31).to_csv(stats / "frontier_paired_first_stage.csv", index=False)
    with pytest.raises(SystemExit, match=r"not from study.seeds = 30 seeds: \{'a': \[31\]\}"):
        cli.main(args)
    paired([2.0, 9.0]).assign(n_seeds=30).to_csv(stats / "frontier_paired_first_stage.csv", index=False)
    assert cli.main(args) == 0
    assert yaml.safe_load((tmp_path / "plan.yaml").read_text())["frontier"] == {"a": 121}


def test_a_restricted_plan_names_the_points_still_pending():
    from msgutil.reports.study import second_stage_lines  # noqa: PLC0415

    plan = second_stage.plan({"a": claims([2.0]), "b": claims([1.5]), "c": claims([0.5])}, {}, 30, 150)
    only_a = second_stage.restrict(plan, ["a"])
    assert only_a["pending"] == {"b": 68}  # c keeps the first stage's seeds: nothing pending
    assert "Still pending (the whole plan gives them more seeds, not yet run): `b` (68)." in "\n".join(
        second_stage_lines(only_a, [], "claim"))


def test_a_point_keeps_the_seeds_an_earlier_plan_ran_where_the_rule_asks_for_fewer():
    from msgutil.reports.study import second_stage_lines  # noqa: PLC0415

    ran = {"points": {"a": 105, "b": 40}, "frontier": {"a": 105}}
    plan = second_stage.plan({"a": claims([1.5]), "b": claims([2.0])}, {"a": paired([1.5, 9.0])}, 30, 150,
                             ran=ran)
    assert plan["points"] == {"a": 105, "b": 121} and plan["frontier"] == {"a": 105}
    assert plan["kept"] == {"points": {"a": 68}, "frontier": {"a": 68}}
    text = "\n".join(second_stage_lines(second_stage.restrict(plan, ["a"]), [], "frontier"))
    assert "where this rule asks for fewer, since seeds whose results are known are not dropped: `a` 105 (the " \
           "rule: 68 for the point, 68 for its frontier)." in text
