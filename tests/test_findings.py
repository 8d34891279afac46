"""The README's findings are written from the committed results: none can drift by hand."""

import math
import shutil
from pathlib import Path

import pandas as pd
import pytest

from msgutil import cli, config
from msgutil.files import read_yaml
from msgutil.reports import findings
from msgutil.stages import outputs

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)  # the committed configuration's paths are relative to the repository
    return config.load(config.DEFAULT_CONFIG)


def test_the_readme_findings_are_what_the_committed_results_give(at_root):
    written = findings.block_of((ROOT / "README.md").read_text())
    assert written, "README.md has no findings markers"
    assert written == outputs.findings(at_root), "README.md's findings drifted: run `msgutil findings`"


def test_a_mutated_number_in_the_readme_fails_the_check(at_root, tmp_path):
    readme = tmp_path / "README.md"
    shutil.copy(ROOT / "README.md", readme)
    assert cli.main(["findings", "--check", "--readme", str(readme)]) == 0
    text = readme.read_text()
    assert "62 (15.5%)" in text  # the inconclusive count, as the committed claims give it
    readme.write_text(text.replace("62 (15.5%)", "60 (15%)"))
    assert cli.main(["findings", "--check", "--readme", str(readme)]) == 1
    assert cli.main(["findings", "--readme", str(readme)]) == 0  # rewriting restores it
    assert readme.read_text() == text


def test_a_changed_result_changes_the_findings(at_root):
    claims = pd.read_csv(at_root["study"]["dir"] + "/claims.csv")
    args = (pd.read_csv("results/tables/comms.csv"), {"wilcox": {"p": 0.09}}, read_yaml("paper/reported.yaml"),
            {p: pd.read_csv(f"results/study/{p}/stats/frontier_comparisons.csv")
             for p in at_root["frontier"]["points"]}, 3.0)
    before = findings.findings_markdown(claims, *args)
    paper = claims[claims["reading"].isna() | claims["reading"].isin(findings.PAPER_READINGS)]
    paper = paper[paper["verdict"] != "matched by construction"]
    n, open_ = len(paper), int((paper["verdict"] == "inconclusive").sum())
    assert f"Of the {n} verdicts under these readings, {open_} ({100 * open_ / n:.1f}%)" in before
    flipped = claims.copy()
    flipped.loc[flipped.index[(flipped["claim"] == "action_rmse_mean") & (flipped["verdict"] == "negligible")][0],
                ["verdict", "seeds_needed"]] = ["inconclusive", 5000.0]
    after = findings.findings_markdown(flipped, *args)
    assert f"{open_ + 1} ({100 * (open_ + 1) / n:.1f}%)" in after
    mean = claims[claims["claim"] == "action_rmse_mean"]
    low = mean.loc[mean["verdict"] == "inconclusive", "seeds_needed"].min()
    assert f"negligible at {int((mean['verdict'] == 'negligible').sum()) - 1} and inconclusive at" in after
    assert f"({low:,.0f} to 5,000 seeds would decide)" in after


def _claims(rows):
    base = {"reading": math.nan, "paper_value": math.nan, "unit": "pct", "margin": 1.84, "seeds_needed": math.nan,
            "bearing": "supports", "n_seeds": 30, "estimate": 0.0, "ci_low": 0.0, "ci_high": 0.0}
    return pd.DataFrame([base | r for r in rows])


def test_the_findings_count_as_a_hand_count_of_a_small_study():
    """Two points: each claim's verdicts, as the sentences must count them."""
    rows = []
    for point, load, mean_verdict in (("a", 52.5, "inconclusive"), ("b", 0.0, "negligible")):
        rows += [
            {"point": point, "claim": "action_rmse", "reading": "median", "verdict": "negligible"},
            {"point": point, "claim": "action_rmse_mean", "reading": "mean", "verdict": mean_verdict,
             "seeds_needed": 40.0 if mean_verdict == "inconclusive" else math.nan},
            {"point": point, "claim": "action_load", "unit": "pct", "margin": 10.0, "paper_value": 42.5,
             "estimate": load, "verdict": "direction holds" if load else "negligible"},
            {"point": point, "claim": "action_rmse_field", "reading": "field_median", "verdict": "inconclusive"},
            {"point": point, "claim": "reward_tradeoff_load", "verdict": "contradicted"},
            {"point": point, "claim": "never_rmse_largest", "reading": "median", "verdict": "direction holds"},
            {"point": point, "claim": "never_rmse_largest_mean", "reading": "mean", "verdict": "inconclusive",
             "bearing": "undecided"},
            {"point": point, "claim": "handshake", "unit": "rmse", "margin": 5e-4, "verdict": "negligible"},
        ]
    text = findings._verdicts(_claims(rows)) + findings._action(_claims(rows))
    # 14 verdicts on the paper's readings (the two field-reading rows are left out), one inconclusive
    # on action_rmse_mean and two on never_rmse_largest_mean
    assert "judged at 2 study points" in text
    assert "Of the 14 verdicts under these readings, 3 (21.4%) are inconclusive" in text
    assert "0 [0, 0] at 2 of 2 points; its mean-RMSE change is negligible at 1 and inconclusive at 1" in text
    assert "The cut is real at 1 (52.5 to 52.5%; above 42.5% only at `a`), negligible at 1, inconclusive nowhere." in text


def test_the_markers_are_required():
    with pytest.raises(ValueError, match="markers"):
        findings.replace_block("no markers here", "x\n")
    text = f"a\n{findings.START}\nold\n{findings.END}\nb"
    assert findings.replace_block(text, "new\n") == f"a\n{findings.START}\nnew\n{findings.END}\nb"
    assert findings.block_of(findings.replace_block(text, "new\n")) == "new\n"
