"""The numbers of README.md and docs/results.md are written from the committed results: none can
drift by hand."""

import io
import math
import re
import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest

from msgutil import cli, config
from msgutil.files import read_yaml
from msgutil.reports import findings, results_doc
from msgutil.stages import outputs

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)  # the committed configuration's paths are relative to the repository
    return config.load(config.DEFAULT_CONFIG)


def test_the_generated_blocks_are_what_the_committed_results_give(at_root):
    for doc, blocks in outputs.findings(at_root).items():
        text = (ROOT / doc).read_text()
        for name, block in blocks.items():
            assert findings.block_of(text, name), f"{doc} has no block {name}"
            assert findings.block_of(text, name) == block, f"{doc}'s {name} drifted: run `msgutil findings`"


def test_a_mutated_number_fails_the_check(at_root, tmp_path):
    for doc in ("README.md", "docs/results.md", "docs/data.md"):
        (tmp_path / doc).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(ROOT / doc, tmp_path / doc)
    check = ["findings", "--check", "--root", str(tmp_path)]
    assert cli.main(check) == 0
    readme = tmp_path / "README.md"
    text = readme.read_text()
    said = re.search(r"under these readings, (\d+) \(", text)  # the inconclusive count the claims give
    readme.write_text(text.replace(said.group(0), f"under these readings, {int(said.group(1)) + 1} ("))
    assert cli.main(check) == 1
    assert cli.main(["findings", "--root", str(tmp_path)]) == 0  # rewriting restores it
    assert readme.read_text() == text
    results = tmp_path / "docs" / "results.md"
    results.write_text(results.read_text().replace("| `gp_l40` | 105 |", "| `gp_l40` | 30 |"))
    assert cli.main(check) == 1


def test_a_changed_result_changes_the_findings(at_root):
    claims = pd.read_csv(at_root["study"]["dir"] + "/claims.csv")
    args = (pd.read_csv("results/tables/comms.csv"), {"wilcox": {"p": 0.09}}, read_yaml("paper/reported.yaml"),
            {p: pd.read_csv(f"results/study/{p}/stats/frontier_comparisons.csv")
             for p in at_root["frontier"]["points"]}, 3.0)
    before = findings.findings_markdown(claims, *args)
    paper = findings.paper_metric(claims)
    n, open_ = len(paper), int((paper["verdict"] == "inconclusive").sum())
    assert f"Of the {n} verdicts under these readings, {open_} ({100 * open_ / n:.1f}%)" in before
    assert f"{n} verdicts on the paper's error metric; {open_} are inconclusive" in results_doc.study_table(claims)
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
            {"point": point, "claim": "handshake", "unit": "rmse", "margin": 5e-4, "verdict": "negligible",
             "bearing": "contradicts"},
        ]
    text = findings._verdicts(_claims(rows)) + findings._action(_claims(rows))
    # 14 verdicts on the paper's readings (the two field-reading rows are left out), one inconclusive
    # on action_rmse_mean and two on never_rmse_largest_mean
    assert "judged at 2 study points" in text
    assert "Of the 14 verdicts under these readings, 3 (21.4%) are inconclusive" in text
    assert "0 [0, 0] at 2 of 2 points; its mean-RMSE change is negligible at 1 and inconclusive at 1" in text
    assert "The cut is real at 1 (52.5 to 52.5%; above 42.5% only at `a`), negligible at 1, inconclusive nowhere." in text
    wilcoxon = {"wilcox": {"p": 0.09}}
    assert "error: contradicted.** Its RMSE change lies within ±0.0005 (field units) at 2 points and" in \
        findings._handshake(_claims(rows), wilcoxon)
    lowered = [r | {"verdict": "direction holds", "bearing": "supports", "estimate": -3e-4, "ci_low": -8e-4,
                    "ci_high": -1e-5, "n_seeds": 87, "p_holm": 0.126}
               if r["claim"] == "handshake" and r["point"] == "b" else r for r in rows]
    assert ("error: only at `b`.** Its RMSE change lies within ±0.0005 (field units) at 1 points, lowers it at "
            "`b` by 0.0003 [1e-05, 0.0008] (87 seeds; Holm-adjusted p = 0.13) and is inconclusive at 0") in findings._handshake(
                _claims(lowered), wilcoxon)


def test_the_markers_are_required():
    with pytest.raises(ValueError, match="markers"):
        findings.replace_block("no markers here", "x", "y\n")
    text = f"a\n{findings.start('x')}\nold\n{findings.end('x')}\nb"
    assert findings.replace_block(text, "x", "new\n") == f"a\n{findings.start('x')}\nnew\n{findings.end('x')}\nb"
    assert findings.block_of(findings.replace_block(text, "x", "new\n"), "x") == "new\n"
    assert findings.block_of(text, "other") == ""


def test_a_bound_exactly_on_zero_or_the_margin_is_counted_as_deciding():
    base = {"point": "p", "claim": "c", "paper_value": math.nan, "side": 1, "strict": True, "margin": 1.84,
            "estimate": 1.0}
    rows = pd.DataFrame([
        base | {"ci_low": 0.0, "ci_high": 3.0, "verdict": "inconclusive"},       # 0 reached: nudged up, it holds
        base | {"ci_low": 0.5, "ci_high": 1.84, "verdict": "direction holds"},   # on δ: nudged in, negligible
        base | {"ci_low": 0.5, "ci_high": 3.0, "verdict": "direction holds"},    # no bound on 0 or δ
        base | {"ci_low": 0.0, "ci_high": 0.0, "estimate": 0.0, "verdict": "negligible"},  # [0, 0] stays negligible
    ])
    assert list(results_doc.hinging(rows).index) == [0, 1]


def _git(*args):
    return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True)


FIRST_STAGE = "fa5f050"  # the commit of the 18 first-stage points' claims (2026-12-14)
MARGINS = "303ba2e"      # the commit of statistics.margins (2026-12-19)


def test_the_margins_history_is_the_repository_history():
    """docs/results.md's dates and counts of what was public when δ was fixed, from git."""
    if _git("cat-file", "-e", f"{FIRST_STAGE}^{{commit}}").returncode or _git("cat-file", "-e", MARGINS).returncode:
        pytest.skip("the repository's history is not here (a shallow clone or an sdist)")
    date = {c: _git("log", "-1", "--format=%ad", "--date=short", c).stdout.strip() for c in (FIRST_STAGE, MARGINS)}
    assert "  margins:" in _git("show", f"{MARGINS}:config/config.yaml").stdout
    assert "  margins:" not in _git("show", f"{MARGINS}^:config/config.yaml").stdout
    old = pd.read_csv(io.StringIO(_git("show", f"{FIRST_STAGE}:results/study/claims.csv").stdout))
    now = pd.read_csv(ROOT / "results" / "study" / "claims.csv")
    both = now.merge(old[["point", "claim", "estimate", "ci_low", "ci_high"]], on=["point", "claim"],
                     suffixes=("", "_old"))
    same = both[(both["estimate"] == both["estimate_old"]) & (both["ci_low"] == both["ci_low_old"])
                & (both["ci_high"] == both["ci_high_old"])]
    text = " ".join((ROOT / "docs" / "results.md").read_text().split())
    assert f"**committed on {date[MARGINS]}**" in text
    assert (f"the {old['point'].nunique()} first-stage points' claims on the paper's metric with 30 seeds "
            f"(committed {date[FIRST_STAGE]}): {len(old)} rows of claims.csv, of which {len(same)} rows of "
            f"today's {len(now)} still carry the same estimate and CI, and "
            f"{int((same['verdict'] == 'negligible').sum())} of those are now *negligible*") in text


def test_the_paired_findings_count_the_committed_paired_verdicts(at_root):
    from test_paired import found_rows

    from msgutil.stats import controls, paired

    claims = pd.read_csv(at_root["study"]["dir"] + "/claims.csv")
    args = (pd.read_csv("results/tables/comms.csv"), {"wilcox": {"p": 0.09}}, read_yaml("paper/reported.yaml"),
            {p: pd.read_csv(f"results/study/{p}/stats/frontier_comparisons.csv")
             for p in at_root["frontier"]["points"]}, 3.0)
    below = pd.DataFrame({"method": ["distance"], "error": ["rmse_mean_change_pct"], "percentile": [10.0],
                          "send_at_atom": [math.nan], "load": [40.0], "change": [-9.0], "band_low": [-15.0],
                          "band_high": [-1.0], "below": [True]})
    found = found_rows([(controls.UNDECIDED, paired.BETTER, 2.0), (controls.MIXED, paired.UNDECIDED, 1.0),
                        (controls.EQUIVALENT, paired.EQUIVALENT, 1.0)])
    assert "Paired on the same seeds" not in findings.findings_markdown(claims, *args)  # no paired data
    text = findings.findings_markdown(claims, *args, {"gp_l40": (found, below)})
    n_points = len(at_root["frontier"]["points"])
    assert f"published per-seed data (`gp_l40`; {n_points - 1} not yet) the 3 comparisons" in text
    assert "are 1 better, 1 equivalent, 1 undecided (the overlap rule leaves 2 open)" in text
    assert "At `gp_l40` points decided below Always (fewer messages, lower error): Distance-only" in text


def test_the_second_stage_sentence_counts_what_is_still_pending():
    """The seeds the whole plan would still add, or that it has run, with a point whose plan
    asks for no more than the first stage's seeds never counted as pending."""
    claims = pd.DataFrame({"point": ["a", "a"], "claim": ["c", "d"], "verdict": ["negligible", "inconclusive"]})
    whole = {"first_stage_seeds": 30, "cap": 150, "points": {"a": 40, "b": 30, "c": 90, "d": 60}}
    ran = {"points": {"a": 40}, "estimands": [
        {"point": "a", "kind": "claim", "estimand": "c", "first_stage_verdict": "inconclusive"},
        {"point": "a", "kind": "claim", "estimand": "d", "first_stage_verdict": "inconclusive"}]}
    text = results_doc.second_stage(ran, whole, claims, {})
    assert text.startswith("The plan that ran gives `a` 40 seeds (first stage 30, cap 150); 1 claim verdicts")
    assert "The whole plan would add 90 seeds over the other 2 points (60 to 90 each)." in text
    ran["points"] |= {"c": 90, "d": 60}
    assert "The whole plan has run; it gives `b` no more than the first stage's seeds." in \
        results_doc.second_stage(ran, whole, claims, {})
    ran["points"]["b"] = 30
    assert results_doc.second_stage(ran, whole, claims, {}).endswith("between the stages. The whole plan has run.\n")
