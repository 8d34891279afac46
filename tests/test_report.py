"""The replication report: paper numbers as data, every claim with a rule-based verdict."""

import tomllib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

import msgutil
from msgutil.stats import analysis, claims
from msgutil.reports import replication as report

REPORTED = Path(__file__).resolve().parents[1] / "paper" / "reported.yaml"


@pytest.fixture(scope="module")
def reported():
    return yaml.safe_load(REPORTED.read_text())


def _stats(p=0.01, direction="handshake lower"):
    run = {"T": 100.0, "r_plus": 100.0, "r_minus": 935.0, "p": p}
    return {
        "n_pairs": 60, "n_zero_differences": 15, "headline": "wilcox", "note": "zeros are Always ties",
        "median_difference": -0.001, "median_nonzero_difference": -0.002, "direction": direction,
        "median_difference_by_method": {"action": -0.002, "always": 0.0}, "significant_at_0.05": p <= 0.05,
        "wilcox": run, "zsplit": {**run, "T": 200.0, "r_plus": 200.0, "r_minus": 1630.0},
    }


def _verdicts(reported, table, stats=None, context=None):
    claims = report.evaluate_claims(reported, table, stats or _stats(), context or {})
    return {c["id"]: c["verdict"] for c in claims}


def test_reported_yaml_holds_the_paper_numbers(reported):
    table = report.reported_table(reported)
    assert list(table.index) == ["Action", "Always", "Ego-reward", "Never", "Reward"]
    assert table.loc["Action"].tolist()[:8] == [66.6, 27.95, 42.5, 38.2, 23.85, 24.32, -1.84, -1.84]  # mean: the same number
    assert table.loc["Action", ["rmse_changed_share_pct", *analysis.FIELD_COLUMNS]].isna().all()  # not in the paper
    assert table.loc["Reward", "rmse_median_increase_pct"] == 16.03
    assert table.loc["Always", ["attempted_median_decrease_pct", "rmse_median_increase_pct"]].isna().all()
    assert reported["handshake_wilcoxon"]["T"] == 1143
    assert reported["experiment"]["n_experiments"] == 60
    assert reported["experiment"]["thresholds"] == {"reward": 2.8e-4, "ego_reward": 8.3e-5}


def test_paper_table_supports_every_claim_of_the_paper(reported):
    verdicts = _verdicts(reported, report.reported_table(reported))
    assert set(verdicts) == set(reported["claims"])
    assert all(v == "supported" for v in verdicts.values()), verdicts


def test_verdicts_follow_the_rules(reported):
    table = report.reported_table(reported)
    worse = table.copy()
    worse.loc["Action", "rmse_median_increase_pct"] = 30.0  # above Ego-reward and Reward
    worse.loc["Action", "attempted_median_decrease_pct"] = 60.0  # > 0 but far from 42.5; now the largest
    v = _verdicts(reported, worse)
    assert v["action_rmse"] == "not supported"
    assert v["action_load"] == "partly"
    assert v["reward_tradeoff"] == "not supported"  # Reward neither largest decrease nor largest RMSE
    worse.loc["Action", "rmse_median_increase_pct"] = 1.0  # > 0 but the smallest of the three
    assert _verdicts(reported, worse)["action_rmse"] == "partly"
    assert _verdicts(reported, table, _stats(p=0.2))["handshake"] == "partly"
    higher = _stats(p=0.01, direction="handshake higher")
    assert _verdicts(reported, table, higher)["handshake"] == "not supported"
    assert _verdicts(reported, table, context={"n_robots": 3, "steps": 40})["always_load"] == "not supported"
    assert _verdicts(reported, table.drop(index="Never"))["never_rmse"] == "not evaluable"


def test_report_contains_claims_rules_and_data_statement(reported):
    table = report.reported_table(reported)
    context = {"field_source": "synthetic lake scene", "n_cells": 135, "gp_length_scale_m": 12.3456}
    text = report.build_report(reported, table, _stats(), context)
    for claim in reported["claims"].values():
        assert claim in text
    for rule in report.RULES.values():
        assert rule in text
    assert "not public" in text and "synthetic" in text and "not expected to match" in text
    assert "- gp_length_scale_m: 12.35" in text and "- n_cells: 135" in text
    assert analysis.table_markdown(table) in text
    assert "| wilcox | 100 | 100 | 935 | 0.01 |" in text
    assert text.count("**supported**") == len(reported["claims"])


def test_undefined_wilcoxon_is_not_evaluable_and_printed_as_na(reported):
    """All paired differences zero: scipy's p is NaN, stored as JSON null."""
    stats = _stats(direction="no difference")
    stats["wilcox"] = {"T": 0.0, "r_plus": 0.0, "r_minus": 0.0, "p": None}
    stats["median_difference"], stats["median_nonzero_difference"] = 0.0, None
    table = report.reported_table(reported)
    assert _verdicts(reported, table, stats)["handshake"] == claims.NOT_EVALUABLE
    text = report.build_report(reported, table, stats, {})
    assert "| wilcox | 0 | 0 | 0 | n/a |" in text
    assert "0 over all pairs, n/a over non-zero pairs (no difference)" in text


def test_report_adds_table_one_cis_beside_the_paper(reported):
    table = report.reported_table(reported)
    table_ci = pd.DataFrame({
        "method": ["Action", "Action", "Always"],
        "entry": ["attempted_mean", "rmse_median_increase_pct", "rmse_median_increase_pct"],
        "estimate": [60.0, -1.0, float("nan")], "ci_low": [50.0, -3.0, float("nan")],
        "ci_high": [65.0, 1.0, float("nan")],
    })
    assert "Table I with 95% CIs" not in report.build_report(reported, table, _stats(), {})
    text = report.build_report(reported, table, _stats(), {}, table_ci)
    section = text.split("## Table I with 95% CIs\n")[1].split("## Claims")[0]
    assert "| Action | Attempted μ | 66.60 | 60.00 [50.00, 65.00] | no |" in section
    assert "| Action | Median RMSE increase (%) | -1.84 | -1.00 [-3.00, 1.00] | yes |" in section
    assert "| Always |" not in section  # undefined in the paper and here


def test_report_names_the_installed_msgutil_version(reported, monkeypatch):
    """The printed version is the installed distribution's, which is pyproject's."""
    pyproject = tomllib.loads((REPORTED.parents[1] / "pyproject.toml").read_text())
    assert msgutil.__version__ == pyproject["project"]["version"], "reinstall: pip install -e ."
    table = report.reported_table(reported)
    assert f"Produced by msgutil {msgutil.__version__}." in report.build_report(reported, table, _stats(), {})
    monkeypatch.setattr(report, "__version__", "9.8.7")
    assert "Produced by msgutil 9.8.7." in report.build_report(reported, table, _stats(), {})
