"""Claims per study point: four-level verdicts, point_claims on paper-like data, claims map, study report."""

import itertools
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from msgutil.stats import analysis, claims, inference
from msgutil.reports import claims_map, replication as report, study as study_report
from msgutil.stages import outputs as reporting
from markdown_text import rough_edges

REPORTED = Path(__file__).resolve().parents[1] / "paper" / "reported.yaml"
SETS = ("quartiles", "median_extrema", "extrema")
# per method: (attempted, successful factor vs Always, RMSE factor vs Always), the paper's Table I
PAPER_LIKE = {
    "action": (69.0, 1 - 0.2432, 1 - 0.0184),
    "always": (120.0, 1.0, 1.0),
    "ego_reward": (87.0, 1 - 0.322, 1.0596),
    "never": (0.0, 0.0, 1.7398),
    "reward": (57.0, 1 - 0.3596, 1.1603),
}
CONTEXT = {"n_robots": 4, "steps": 40}


@pytest.fixture(scope="module")
def reported():
    return yaml.safe_load(REPORTED.read_text())


def paper_like(profile=PAPER_LIKE, seeds=range(8)):
    """(cells, steps) whose per-pair changes are the paper's Table I; the handshake lowers
    Action's and Reward's RMSE, and the utility methods transmit less as time goes on."""
    cells, steps = [], []
    for seed, (k, qset), (method, (attempted, s_factor, r_factor)) in itertools.product(
            seeds, enumerate(SETS), profile.items()):
        always_successful, always_rmse = 40.0 + 3 * seed + k, 0.1 + 0.01 * seed + 0.003 * k
        for handshake in (False, True):
            gain = 1 - 0.01 * (1 + seed % 3) if handshake and method in ("action", "reward") else 1.0
            cells.append({"method": method, "quantile_set": qset, "seed": seed, "handshake": handshake,
                          "threshold": 0.0, "attempted": attempted, "successful": s_factor * always_successful,
                          "rmse": r_factor * always_rmse * gain,
                          "field_rmse": (1 + (r_factor - 1) / 2) * (0.05 + 0.002 * seed) * gain})
            for step in range(12):
                sent = 3.0 if method == "always" else 0.0 if method == "never" else 3.0 * (step < 4 + seed % 3)
                steps.append({"method": method, "quantile_set": qset, "seed": seed, "handshake": handshake,
                              "step": step, "attempted": sent, "successful": sent * (1 - step / 24)})
    return pd.DataFrame(cells), pd.DataFrame(steps)


@pytest.mark.parametrize("ci, paper, side, strict, expected", [
    ((40, 35, 45), 42.5, +1, True, claims.REPRODUCED),
    ((30, 25, 35), 42.5, +1, True, claims.DIRECTION_HOLDS),
    ((0.2, -0.1, 0.5), None, -1, True, claims.INCONCLUSIVE),  # reaches 0: no paper value needed
    ((5, -1, 50), 42.5, +1, True, claims.INCONCLUSIVE),  # spans both zero and the paper's value
    ((-3, -5, -1), 42.5, +1, True, claims.CONTRADICTED),
    ((0, 0, 0), 42.5, +1, True, claims.CONTRADICTED),  # a degenerate CI at 0 excludes "> 0"
    ((-0.2, -0.3, -0.1), None, -1, True, claims.DIRECTION_HOLDS),  # no paper value: top level
    ((0.1, 0.05, 0.2), None, -1, True, claims.CONTRADICTED),
    ((0, 0, 0), -1.84, -1, False, claims.DIRECTION_HOLDS),  # "does not worsen": 0 is on the paper's side
    ((-1, -2, 0), -1.84, -1, False, claims.REPRODUCED),
    ((0, -2, 1), -1.84, -1, False, claims.INCONCLUSIVE),
    ((1, 0.5, 2), -1.84, -1, False, claims.CONTRADICTED),
    ((0, 0, 0), -1.84, -1, True, claims.CONTRADICTED),  # a strict "< 0" claim is not met by exactly 0
    ((120, 120, 120), 120, 0, True, claims.REPRODUCED),  # exact count, degenerate CI
    ((119, 118, 119.5), 120, 0, True, claims.CONTRADICTED),
    ((np.nan, np.nan, np.nan), 42.5, +1, True, claims.NOT_EVALUABLE),
    ((1.0, np.nan, np.nan), 42.5, +1, True, claims.NOT_EVALUABLE),
])
def test_verdict_levels(ci, paper, side, strict, expected):
    assert claims.verdict(*ci, paper, side, strict) == expected


@pytest.fixture(scope="module")
def paper_claims(reported):
    cells, steps = paper_like()
    return claims.point_claims("paper_like", cells, steps, reported, 2000, 0, CONTEXT)


def test_paper_like_data_support_every_claim(paper_claims, reported):
    frame = paper_claims.set_index("claim")
    assert list(paper_claims.columns) == claims.COLUMNS
    assert set(frame["parent"]) == set(reported["claims"]) | {claims.TREND_PARENT}
    assert frame["verdict"].isin(claims.HOLDS).all(), frame["verdict"].to_dict()
    sized = frame[frame["paper_value"].notna()]
    np.testing.assert_allclose(sized["estimate"], sized["paper_value"], rtol=1e-9, atol=1e-9)
    assert frame.loc["always_load", ["paper_value", "estimate", "ci_low", "ci_high"]].tolist() == [120.0] * 4
    assert frame.loc["always_load", "verdict"] == claims.REPRODUCED and np.isnan(frame.loc["always_load", "p"])
    assert frame.loc["handshake", "estimate"] < 0 and frame.loc["handshake", "p"] == pytest.approx(1 / 256)
    assert frame.loc[["handshake", "successful_trend", "attempted_trend"], "paper_value"].isna().all()
    assert frame.loc["successful_trend", "estimate"] < 0 and frame.loc["attempted_trend", "estimate"] < 0


def test_point_claims_invariants(paper_claims, reported):
    defined = paper_claims.dropna(subset=["estimate"])
    assert (defined["ci_low"] <= defined["estimate"]).all() and (defined["estimate"] <= defined["ci_high"]).all()
    field = paper_claims["reading"].fillna("").str.startswith("field")
    assert field.any() and (~field).any()
    for family in (~field, field):  # the paper's metric and the added field reading: Holm within each
        np.testing.assert_allclose(paper_claims.loc[family, "p_holm"], inference.holm(paper_claims.loc[family, "p"]),
                                   equal_nan=True)
    assert (paper_claims["p_holm"].dropna() >= paper_claims["p"].dropna()).all()
    cells, _ = paper_like()
    old = {c["id"]: c["verdict"] for c in report.evaluate_claims(
        reported, analysis.table_one(cells), analysis.handshake_wilcoxon(cells), CONTEXT)}
    parts = paper_claims[paper_claims["parent"] != claims.TREND_PARENT]
    assert parts["direction_only_verdict"].tolist() == [old[p] for p in parts["parent"]]
    assert paper_claims.loc[paper_claims["parent"] == claims.TREND_PARENT, "direction_only_verdict"].isna().all()


def test_swapped_reward_and_ego_contradict_the_tradeoffs(reported):
    swapped = {**PAPER_LIKE, "reward": PAPER_LIKE["ego_reward"], "ego_reward": PAPER_LIKE["reward"]}
    out = claims.point_claims("swapped", *paper_like(swapped), reported, 500, 0, CONTEXT).set_index("claim")
    for claim in ("reward_tradeoff_load", "reward_tradeoff_rmse", "ego_tradeoff_load", "ego_tradeoff_below_reward"):
        assert out.loc[claim, "verdict"] == claims.CONTRADICTED, claim
    assert out.loc["ego_tradeoff_rmse", "verdict"] in claims.HOLDS  # still a positive increase
    assert out.loc["action_load", "verdict"] == claims.REPRODUCED


def test_missing_method_is_not_evaluable(reported):
    cells, steps = paper_like()
    out = claims.point_claims("no_never", cells[cells["method"] != "never"], steps, reported, 200, 0,
                              CONTEXT).set_index("claim")
    for claim in ("never_rmse", "never_rmse_largest"):
        assert out.loc[claim, "verdict"] == claims.NOT_EVALUABLE
        assert np.isnan(out.loc[claim, ["estimate", "ci_low", "ci_high", "p", "p_holm"]].astype(float)).all()
    assert out["p_holm"].notna().sum() == out["p"].notna().sum() > 0


def test_unknown_claim_is_named(reported):
    cells, steps = paper_like(seeds=range(2))
    bad = {**reported, "claims": {**reported["claims"], "new_claim": "text"}}
    with pytest.raises(KeyError, match="new_claim"):
        claims.point_claims("x", cells, steps, bad, 10, 0, CONTEXT)


@pytest.fixture(scope="module")
def two_points(paper_claims, reported):
    swapped = {**PAPER_LIKE, "reward": PAPER_LIKE["ego_reward"], "ego_reward": PAPER_LIKE["reward"]}
    other = claims.point_claims("swapped", *paper_like(swapped), reported, 500, 0, CONTEXT)
    return pd.concat([paper_claims, other], ignore_index=True)


def test_claims_map_has_one_cell_per_point_and_claim(two_points, tmp_path):
    verdicts = claims.claims_wide(two_points, "verdict")
    assert verdicts.shape == (two_points["claim"].nunique(), 2)
    assert list(verdicts.columns) == ["paper_like", "swapped"] and verdicts.notna().all().all()
    assert verdicts.loc["reward_tradeoff_load", "swapped"] == claims.CONTRADICTED
    pdf, png = claims_map.draw(two_points, tmp_path / "claims_map")
    assert pdf.stat().st_size > 0 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ValueError, match="more than once"):
        claims.claims_wide(pd.concat([two_points, two_points.iloc[:1]]), "verdict")


def test_study_markdown_states_where_each_claim_holds(two_points, reported):
    cells, _ = paper_like()
    tables = {"paper_like": inference.table_one_ci(cells, 200, 0)}
    matched = [{"point": "paper_like", "kind": "paper-matched", "always_successful": 44.9}]
    readings = {"paper_like": "pilot fit", "swapped": "ℓ = 20 m held"}
    text = study_report.study_markdown(two_points, tables, matched, reported, readings)
    for claim in two_points["claim"].unique():
        assert f"### {claim}\n" in text
    section = text.split("### reward_tradeoff_load\n")[1].split("###")[0]
    assert "- holds (reproduced) at: `paper_like`" in section
    assert "- fails (contradicted) at: `swapped`" in section
    assert not rough_edges(text)
    conclusion = text.split("## Conclusion\n")[1]
    assert "`reward_tradeoff_load` is supported at `paper_like` and contradicted at `swapped`." in conclusion
    assert "Table I at `paper_like` beside the paper's" in text and "always_successful: 44.9" in text
    assert "| Action | Median decrease attempted (%) | 42.50 | 42.50 [42.50, 42.50] | yes |" in text
    by_reading = text.split("## Where each claim holds, by model reading and RMSE reading\n")[1]
    assert "| Claim | RMSE reading | pilot fit | ℓ = 20 m held |" in by_reading
    assert "| reward_tradeoff_load | – | 1/1 | 0/1 |" in by_reading  # holds at paper_like, not at swapped
    assert "| never_rmse_mean | mean |" in by_reading


def test_a_matched_claim_is_reported_as_such_and_left_out_of_the_counts(two_points, reported):
    cells, steps = paper_like()
    marked = claims.point_claims("team", cells, steps, reported, 200, 0, matched=("never_rmse",))
    assert marked.set_index("claim").loc["never_rmse", "verdict"] == claims.MATCHED
    assert (marked["verdict"] == claims.MATCHED).sum() == 1  # never_rmse_mean and _largest are judged
    text = study_report.study_markdown(marked, {}, [], reported, {"team": "team-matched ℓ"})
    assert "- matched by construction at: `team`" in text.split("### never_rmse\n")[1].split("###")[0]
    assert "| never_rmse | median | – |" in text  # no judged point: not counted


def test_point_and_study_stages_write_claims_csv_report_and_map(tmp_path):
    """The files a study writes: columns present, CI low <= estimate <= CI high, one verdict per (point, claim)."""
    margins = {"rmse_pct": 1.84, "load_pct": 10.0, "count": 0.01, "rmse": 5e-4}
    config = {"mission": {"n_robots": 4, "budget": 10},
              "statistics": {"n_resamples": 300, "seed": 1, "margins": margins}}
    swapped = {**PAPER_LIKE, "reward": PAPER_LIKE["ego_reward"], "ego_reward": PAPER_LIKE["reward"]}
    points = {"matched": PAPER_LIKE, "swapped": swapped}
    for point, profile in points.items():
        cells, steps = paper_like(profile, seeds=range(3))
        cells.to_parquet(tmp_path / f"{point}_cells.parquet")
        steps.to_parquet(tmp_path / f"{point}_steps.parquet")
        reporting.point_statistics(config, point, tmp_path / f"{point}_cells.parquet",
                                  tmp_path / f"{point}_steps.parquet", REPORTED, tmp_path / point / "claims.csv",
                                  tmp_path / point / "table_ci.csv", tmp_path / point / "table_ci.md",
                                  tmp_path / point / "handshake.json")
        summary = json.loads((tmp_path / point / "handshake.json").read_text())
        assert summary["n_seeds"] == 3 and summary["sign_flip_exact"] and summary["paper_pairs"]["n_pairs"] == 36
    again = tmp_path / "again"
    reporting.point_statistics(config, "swapped", tmp_path / "swapped_cells.parquet", tmp_path / "swapped_steps.parquet",
                              REPORTED, again / "claims.csv", again / "table_ci.csv", again / "table_ci.md",
                              again / "handshake.json")
    for name in ("claims.csv", "table_ci.csv", "table_ci.md", "handshake.json"):  # a point regenerates byte for byte
        assert (again / name).read_bytes() == (tmp_path / "swapped" / name).read_bytes()
    scene = {"water_fraction": 1.0, "patch_scales_m": [10, 20, 30]}
    choice = {"target_successful": 44.93, "chosen": "water100_patch10m", "scene": scene,
              "candidates": {"water100_patch10m": {"scene": scene, "always_successful_mean": 45.0, "distance": 0.07}}}
    (tmp_path / "choice.yaml").write_text(yaml.safe_dump(choice))
    reporting.study(list(points), [tmp_path / p / "claims.csv" for p in points],
                   [tmp_path / p / "table_ci.csv" for p in points], REPORTED, tmp_path / "choice.yaml", None,
                   dict.fromkeys(points, "pilot fit"), tmp_path / "claims.csv", tmp_path / "study.md",
                   tmp_path / "figures" / "claims_map")
    out = pd.read_csv(tmp_path / "claims.csv")
    assert list(out.columns) == claims.COLUMNS
    defined = out.dropna(subset=["estimate"])
    assert (defined["ci_low"] <= defined["estimate"]).all() and (defined["estimate"] <= defined["ci_high"]).all()
    assert not out.duplicated(["point", "claim"]).any() and out["verdict"].isin(claims.VERDICTS).all()
    assert out.groupby("point").size().tolist() == [out["claim"].nunique()] * 2
    assert "## Conclusion" in (tmp_path / "study.md").read_text()
    assert (tmp_path / "figures" / "claims_map.png").exists()
    first = (tmp_path / "claims.csv").read_bytes()
    reporting.study(list(points), [tmp_path / p / "claims.csv" for p in points],
                   [tmp_path / p / "table_ci.csv" for p in points], REPORTED, None, None,
                   dict.fromkeys(points, "pilot fit"), tmp_path / "claims.csv", tmp_path / "study2.md",
                   tmp_path / "figures" / "claims_map")
    assert (tmp_path / "claims.csv").read_bytes() == first
