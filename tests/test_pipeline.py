"""The Snakemake pipeline end to end on config/small.yaml, in a scratch working directory."""

import os
import re
import shlex
import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest
import yaml

import browser
from markdown_text import rough_edges
from msgutil.data.field import Field

ROOT = Path(__file__).resolve().parents[1]
JASPER = ROOT / "data" / "jasper_ridge" / "jasperRidge2_R198.img"
SMALL = ["--configfile", "config/config.yaml", "config/small.yaml"]
SMALL_OUT = "results/small"  # output.dir of config/small.yaml
COMMITTED = ["tables/comms.csv", "tables/comms.md", "tables/comms.tex", "stats/handshake_wilcoxon.json"]

pytestmark = pytest.mark.pipeline


def workdir(path: Path) -> Path:
    """A directory that runs the repository's workflow but writes its own results/."""
    path.mkdir(parents=True, exist_ok=True)
    for name in ("workflow", "config", "paper", "data"):
        (path / name).symlink_to(ROOT / name)
    return path


def snakemake(cwd: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    result = subprocess.run(["snakemake", *args], cwd=cwd, capture_output=True, text=True, env=env)
    if check and result.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{result.stdout}\n{result.stderr}")
    return result


def planned_jobs(result: subprocess.CompletedProcess) -> dict[str, int]:
    """{rule: count} from the first 'Job stats' table of a dry run."""
    lines = result.stdout.splitlines()
    start = next(i for i, line in enumerate(lines) if line.split() == ["job", "count"]) + 2
    counts = {}
    for line in lines[start:]:
        parts = line.split()
        if len(parts) != 2 or parts[0] == "total":
            break
        counts[parts[0]] = int(parts[1])
    return counts


@pytest.fixture(scope="module")
def small_runs(tmp_path_factory):
    """The small replication run once with --cores 2 and once with --cores 1."""
    runs = {}
    for cores in ("2", "1"):
        cwd = workdir(tmp_path_factory.mktemp(f"cores{cores}"))
        snakemake(cwd, "--cores", cores, "--quiet", *SMALL)
        runs[cores] = cwd
    return runs


def simulate_jobs(counts: dict[str, int]) -> int:
    """How many cell jobs (rules simulate_<root>_<batch>) a dry run plans."""
    return sum(n for rule, n in counts.items() if rule.startswith("simulate_"))


def test_default_dry_run_plans_every_cell_in_batches(tmp_path):
    result = snakemake(workdir(tmp_path), "-n", "--cores", "2")
    counts = planned_jobs(result)
    # 3 sets x 5 seeds x (4 methods x 2 handshake arms + Never once + 4 controls without
    # handshake: distance, random_p25, random_p50, random_p75) = 195 cells, 100 per job
    assert simulate_jobs(counts) == 2
    planned_cells = {word.rstrip(",") for word in result.stdout.split() if word.endswith((".json", ".json,"))}
    assert len({c for c in planned_cells if c.startswith("results/cells/")}) == 3 * 5 * 13
    assert len({c for c in planned_cells if "/random_p" in c or "/distance/" in c}) == 3 * 5 * 4
    for rule in ("scene", "field", "fit_gp", "calibrate", "collect", "table", "stats", "replication_report"):
        assert counts[rule] == 1


def test_invalid_config_fails_before_any_job_naming_the_key(tmp_path):
    cwd = workdir(tmp_path)
    (cwd / "bad.yaml").write_text(yaml.safe_dump({"experiment": {"quantile_sets": {"bad": [1.5]}}}))
    result = snakemake(cwd, "--cores", "2", "--configfile", "config/config.yaml", "bad.yaml", check=False)
    assert result.returncode != 0
    assert "experiment.quantile_sets.bad[0]" in result.stdout + result.stderr
    assert not (cwd / "results").exists()


def test_unknown_key_fails_naming_it(tmp_path):
    cwd = workdir(tmp_path)
    (cwd / "bad.yaml").write_text(yaml.safe_dump({"mission": {"budgt": 3}}))
    result = snakemake(cwd, "-n", "--configfile", "config/config.yaml", "bad.yaml", check=False)
    assert result.returncode != 0
    assert "mission.budgt" in result.stdout + result.stderr


def test_field_stage_alone(tmp_path):
    cwd = workdir(tmp_path)
    snakemake(cwd, f"{SMALL_OUT}/field/field.npz", "--cores", "2", "--quiet", *SMALL)
    field = Field.load(cwd / SMALL_OUT / "field/field.npz")
    assert field.values.shape == (30, 30)
    assert (cwd / SMALL_OUT / "field/field.png").stat().st_size > 0
    assert not (cwd / SMALL_OUT / "cells").exists()
    assert [p.name for p in (cwd / "results").iterdir()] == ["small"]  # output.dir holds everything


@pytest.mark.slow
def test_small_replication_is_identical_with_one_and_two_cores(small_runs):
    for name in COMMITTED:
        two = (small_runs["2"] / SMALL_OUT / name).read_bytes()
        one = (small_runs["1"] / SMALL_OUT / name).read_bytes()
        assert two == one, name


@pytest.mark.slow
def test_small_replication_table_counts(small_runs):
    table = pd.read_csv(small_runs["2"] / SMALL_OUT / "tables/comms.csv", index_col="method")
    steps, receivers = 3 * 4, 3 - 1
    assert table.loc["Always", "attempted_mean"] == steps * receivers
    assert table.loc["Always", "attempted_sd"] == 0
    assert table.loc["Never", "attempted_mean"] == 0
    assert (table["successful_mean"] <= table["attempted_mean"]).all()


@pytest.mark.slow
def test_small_replication_outputs_exist(small_runs):
    results = small_runs["2"] / SMALL_OUT
    figures = ["tradeoff", "cumulative_load", "transmissions", "rmse", "example_paths", "handshake",
               "thresholds", "rulegraph"]
    for name in figures:
        for ext in ("pdf", "png"):
            assert (results / "figures" / f"{name}.{ext}").stat().st_size > 0
    assert "Replication report" in (results / "replication.md").read_text()


@pytest.mark.slow
def test_rerun_has_nothing_to_do(small_runs):
    result = snakemake(small_runs["2"], "-n", "--cores", "2", *SMALL)
    assert "Nothing to be done" in result.stdout + result.stderr


@pytest.mark.slow
def test_forcerun_table_reruns_only_the_table_stage(small_runs):
    counts = planned_jobs(snakemake(small_runs["2"], "-n", "--cores", "2", *SMALL, "--forcerun", "table"))
    assert set(counts) <= {"table", "replication_report", "report_page", "all"}  # pages render the table, report
    assert counts["table"] == 1


@pytest.mark.slow
def test_an_interrupted_run_recomputes_only_the_unfinished_cell(small_runs):
    """As if stopped after all cells but one: one cell and everything after the cells missing."""
    cwd = small_runs["1"]
    for stage in ("collected", "tables", "stats", "figures"):
        shutil.rmtree(cwd / SMALL_OUT / stage)
    (cwd / SMALL_OUT / "replication.md").unlink()
    for suffix in (".json", ".steps.csv"):
        (cwd / SMALL_OUT / f"cells/extrema/action/handshake/seed1{suffix}").unlink()
    counts = planned_jobs(snakemake(cwd, "-n", "--cores", "2", *SMALL))
    assert simulate_jobs(counts) == 1  # the cell's batch, not every batch
    assert counts["collect"] == 1


@pytest.mark.slow
def test_jasper_ridge_field_stage(tmp_path):
    cwd = workdir(tmp_path)
    (cwd / "jasper.yaml").write_text(yaml.safe_dump({"field": {"raster": str(JASPER)}}))
    snakemake(cwd, "results/field/field.npz", "--cores", "2", "--quiet",
              "--configfile", "config/config.yaml", "jasper.yaml")
    field = Field.load(cwd / "results/field/field.npz")
    assert field.values.shape == (125, 125)
    assert field.band_index == 1


STUDY = [*SMALL, "config/small_study.yaml"]
STUDY_OUT = f"{SMALL_OUT}/study"  # study.dir of config/small_study.yaml


@pytest.fixture(scope="module")
def tiny_study(tmp_path_factory):
    """The tiny study (3 points + matched + team-matched, 2 seeds) and its frontier, run once."""
    cwd = workdir(tmp_path_factory.mktemp("study"))
    snakemake(cwd, "study", "frontier", "--cores", "2", "--quiet", *STUDY)
    return cwd


@pytest.mark.slow
def test_tiny_study_claims_table(tiny_study):
    claims = pd.read_csv(tiny_study / STUDY_OUT / "claims.csv")
    expected = ["point", "claim", "paper_value", "estimate", "ci_low", "ci_high", "p", "verdict"]
    assert set(expected) <= set(claims.columns)
    assert sorted(claims["point"].unique()) == ["default", "fixed_thresholds", "gp_l20", "matched", "team_matched"]
    assert not claims.duplicated(["point", "claim"]).any()
    per_point = claims.groupby("point")["claim"].apply(frozenset)
    assert per_point.nunique() == 1  # every point has every claim, once
    defined = claims.dropna(subset=["estimate", "ci_low", "ci_high"])
    assert (defined["ci_low"] <= defined["estimate"]).all() and (defined["estimate"] <= defined["ci_high"]).all()
    verdicts = {"reproduced", "direction holds", "negligible", "inconclusive", "contradicted", "not evaluable"}
    judged = claims[claims["verdict"] != "matched by construction"]
    assert set(judged["verdict"]) <= verdicts and claims["verdict"].notna().all()
    assert set(judged["bearing"]) <= {"supports", "contradicts", "undecided", "not judged"}
    assert judged.loc[judged["verdict"] == "inconclusive", "seeds_needed"].notna().all()
    assert judged.loc[judged["verdict"] != "inconclusive", "seeds_needed"].isna().all()
    # only the team-matched point's target (Table I's reading) is matched by construction
    matched = claims[claims["verdict"] == "matched by construction"]
    assert matched[["point", "claim"]].values.tolist() == [["team_matched", "never_rmse"]]
    # every RMSE reading, side by side, for every RMSE claim: the paper's two and the field error's two
    rmse = claims[claims["point"] == "default"].dropna(subset=["reading"])
    assert set(rmse["reading"]) == {"median", "mean", "field_median", "field_mean"}
    median = rmse.loc[rmse["reading"] == "median", "claim"]
    for reading, suffix in (("mean", "_mean"), ("field_median", "_field"), ("field_mean", "_field_mean")):
        assert sorted(rmse.loc[rmse["reading"] == reading, "claim"]) == sorted(f"{c}{suffix}" for c in median)
    assert (tiny_study / f"{SMALL_OUT}/figures/claims_map.png").stat().st_size > 0
    assert "## " in (tiny_study / f"{SMALL_OUT}/study.md").read_text()


@pytest.mark.slow
def test_tiny_study_matched_point_uses_the_chosen_scene(tiny_study):
    choice = yaml.safe_load((tiny_study / STUDY_OUT / "match/choice.yaml").read_text())
    distances = {name: row["distance"] for name, row in choice["candidates"].items()}
    assert choice["chosen"] == min(distances, key=distances.get)
    assert set(distances) == {"water50_patch10m", "water100_patch10m"}
    chosen_scene = tiny_study / STUDY_OUT / f"match/{choice['chosen']}/scene/synthetic_lake.tif"
    matched_scene = tiny_study / STUDY_OUT / "matched/scene/synthetic_lake.tif"
    assert matched_scene.read_bytes() == chosen_scene.read_bytes()
    # only Always ran in the candidates
    cells = pd.read_parquet(tiny_study / STUDY_OUT / f"match/{choice['chosen']}/collected/cells.parquet")
    assert set(cells["method"]) == {"always"}


@pytest.mark.slow
def test_tiny_study_gp_reading_point_holds_its_length_scale(tiny_study):
    gp = yaml.safe_load((tiny_study / STUDY_OUT / "gp_l20/calibration/gp.yaml").read_text())
    default = yaml.safe_load((tiny_study / STUDY_OUT / "default/calibration/gp.yaml").read_text())
    assert gp["length_scale_m"] == 20.0 and gp["fixed"] == {"length_scale_m": 20}
    assert (gp["signal_var"], gp["mean"]) == (default["signal_var"], default["mean"])  # the free fit's
    assert "gp_l20" in (tiny_study / f"{SMALL_OUT}/study.md").read_text()


@pytest.mark.slow
def test_tiny_study_team_matched_point_uses_the_chosen_scene_and_length_scale(tiny_study):
    choice = yaml.safe_load((tiny_study / STUDY_OUT / "match_team/choice.yaml").read_text())
    assert set(choice["candidates"]) == {"l5m_patch10m", "l20m_patch10m"}
    targets = choice["targets"]
    for row in choice["candidates"].values():
        gaps = [row["always_successful_mean"] / targets["always_successful_mean"] - 1,
                row["never_rmse_median_increase_pct"] / targets["never_rmse_median_increase_pct"] - 1]
        assert row["distance"] == pytest.approx(abs(gaps[0]) + abs(gaps[1]), abs=1e-6)
    distances = {name: row["distance"] for name, row in choice["candidates"].items()}
    assert choice["chosen"] == min(distances, key=distances.get)
    chosen = tiny_study / STUDY_OUT / f"match_team/{choice['chosen']}"
    team = tiny_study / STUDY_OUT / "team_matched"
    assert (team / "scene/synthetic_lake.tif").read_bytes() == (chosen / "scene/synthetic_lake.tif").read_bytes()
    chosen_gp, team_gp = (yaml.safe_load((d / "calibration/gp.yaml").read_text()) for d in (chosen, team))
    assert team_gp["length_scale_m"] == chosen_gp["length_scale_m"] == choice["gp_fixed"]["length_scale_m"]
    assert (team_gp["signal_var"], team_gp["mean"]) == (chosen_gp["signal_var"], chosen_gp["mean"])
    for name in choice["candidates"]:  # the candidates ran Always and Never only, 10 seeds each
        cells = pd.read_parquet(tiny_study / STUDY_OUT / f"match_team/{name}/collected/cells.parquet")
        assert set(cells["method"]) == {"always", "never"} and cells["seed"].nunique() == 10


@pytest.mark.slow
def test_match_team_reads_only_always_and_never_cells(tmp_path_factory):
    """The rule's inputs, from Snakemake's own DAG: every cell upstream of match_team's choice
    is an Always or Never cell of a candidate, and no utility method's cell is planned."""
    cwd = workdir(tmp_path_factory.mktemp("team_inputs"))
    result = snakemake(cwd, f"{STUDY_OUT}/match_team/choice.yaml", "-n", "--forceall", "--cores", "2", *STUDY)
    cells = re.findall(r"cells/[a-z_]+/([a-z_0-9]+)/(?:no_)?handshake/seed\d+\.json", result.stdout)
    assert cells and set(cells) == {"always", "never"}
    assert "rule match_team:" in result.stdout
    roots = set(re.findall(rf"{STUDY_OUT}/([a-z_]+)/[a-z0-9_]+/cells/", result.stdout))
    assert roots == {"match_team"}


@pytest.mark.slow
def test_tiny_study_frontier_end_points(tiny_study):
    table = pd.read_csv(tiny_study / STUDY_OUT / "default/tables/frontier.csv")
    always = table.loc[table["method"] == "always", "attempted_mean"].item()
    swept = table[table["percentile"].notna()]
    assert set(swept["method"]) == {"action", "ego_reward", "reward", "distance", "random"}
    random = swept[swept["method"] == "random"].sort_values("percentile")
    # p = 1, 0.5, 0.05 in roots p0, p50, p95, and 0.25 in the controls root
    assert random["threshold"].tolist() == [0.0, 0.5, 0.75, 0.95]
    distance = swept[swept["method"] == "distance"]
    atom = distance[distance["send_at_atom"].notna()]
    assert atom["send_at_atom"].tolist() == [0.5] and atom["threshold"].tolist() == [0.5]  # U = p_success(r)
    assert 75 in distance["percentile"].tolist()  # distance_q75
    # Ego-reward's utility is always finite; a load's part of infinite utility is part of it
    assert (swept.loc[swept["method"] == "ego_reward", "attempted_infinite_mean"] == 0).all()
    assert (swept["attempted_infinite_mean"] <= swept["attempted_mean"]).all()
    assert (swept.loc[swept["percentile"] == 0, "attempted_infinite_mean"].notna()).all()
    for method, rows in swept.groupby("method"):
        rows = rows.sort_values("percentile")
        assert rows["attempted_mean"].iloc[0] == always, method  # percentile 0: T = 0 sends all
        assert rows["attempted_mean"].iloc[-1] == rows["attempted_mean"].min(), method  # highest sends least
    assert (tiny_study / STUDY_OUT / "default/figures/frontier.png").stat().st_size > 0
    environments = (tiny_study / f"{SMALL_OUT}/environments.md").read_text()
    assert "## Synthetic scene, full frame (`default`)" in environments
    assert "load-accuracy frontier" in environments and "jasper" not in environments  # not points here
    assert "the utilities against the controls (equal load)" in environments
    assert "## In one screen" in environments and "](study/default/figures/frontier.png)" in environments
    reports = [environments] + [p.read_text() for p in (tiny_study / SMALL_OUT).rglob("*.md")]
    assert len(reports) > 3 and not [rough_edges(r) for r in reports if rough_edges(r)]
    claims = pd.read_csv(tiny_study / STUDY_OUT / "default/stats/frontier_claims.csv")
    expected = [f"beats_distance_equal_load_{m}{s}" for m in ("action", "ego_reward", "reward")
                for s in ("", "_mean", "_field", "_field_mean")]
    assert sorted(claims["claim"]) == sorted(expected)  # one per utility method and RMSE reading
    assert claims["paper_value"].isna().all()
    assert set(claims["verdict"]) <= {"direction holds", "negligible", "inconclusive", "contradicted", "not evaluable"}
    found = pd.read_csv(tiny_study / STUDY_OUT / "default/stats/frontier_comparisons.csv")
    assert set(found["control"]) == {"distance", "random"} and (found["margin"] == 1.84).all()


def documented_report_command(name: str) -> list[str]:
    """The arguments after ``snakemake`` of the report command of docs/usage.md that writes ``name``."""
    text = (ROOT / "docs" / "usage.md").read_text()
    line = next(line for line in text.splitlines() if line.startswith(f"snakemake --report {name}"))
    return shlex.split(line)[1:]


def documented_pages_command() -> list[str]:
    """The arguments after ``snakemake`` of docs/usage.md's command that writes the study report's pages."""
    text = (ROOT / "docs" / "usage.md").read_text()
    line = next(line for line in text.splitlines() if line.startswith("snakemake --cores 2 study frontier --allowed"))
    return shlex.split(line)[1:]


@pytest.mark.slow
@pytest.mark.parametrize("run, name, config, views, pages", [
    ("small", "report.html", SMALL, [
        (None, None, "This workflow replicates"),
        ("Table I", "pages/comms.html", "Table I of the paper"),
        ("Replication", "pages/replication.html", "The replication report puts the paper's reported numbers"),
        ("Network load", "cumulative_load.png", "Cumulative attempted transmissions"),
    ], [("Table I", "pages/comms.html", "Median Decrease (attempted)"),
        ("Replication", "pages/replication.html", "Run context")]),
    ("study", "study.html", STUDY, [
        (None, None, "This report holds the study and the load-accuracy frontier"),
        ("Study", "claims_map.png", "The claims map: one row per estimand"),
        ("Study", "pages/study.html", "The study report. It opens with a one-screen summary"),
        ("Frontier", "pages/environments.html", "The replication in each environment"),
        ("Frontier", "default/figures/frontier.png", "The load-accuracy frontier at the study point and seeds"),
    ], [("Study", "pages/study.html", "When do the paper's claims hold?"),
        ("Frontier", "pages/environments.html", "In one screen")]),
])
def test_the_html_report_shows_its_results_with_captions(run, name, config, views, pages, request, tmp_path):
    """The documented report command, opened in headless Chromium as a reader would: the
    front page and each result's details are drawn (not blank) and show their caption, and
    each Markdown report opens as a rendered page with HTML tables, not as a download."""
    cwd = request.getfixturevalue("small_runs")["2"] if run == "small" else request.getfixturevalue("tiny_study")
    if run == "study":
        snakemake(cwd, *config, *documented_pages_command())
    snakemake(cwd, *config, *documented_report_command(name))
    report = cwd / name
    for k, (category, file, text) in enumerate(pages):
        page, download, pixels = browser.opened(report, tmp_path / f"page{k}", category, file)
        assert not download and not browser.blank(pixels), (category, file)
        assert text in page and "<table>" in page and "<h1>" in page, (category, file)
    for k, (category, file, caption) in enumerate(views):
        shown, pixels = browser.view(report, tmp_path / f"view{k}", category, file)
        assert not browser.blank(pixels), (category, file)
        assert caption in shown, (category, file)
        if file is not None:
            assert file in shown


# the rules that make a root's scene, field and calibration: none runs for a published root's
# statistics, and only scene and field before its added seeds' cells
CALIBRATION_RULES = {"scene", "field", "fit_gp", "calibrate", "frontier_thresholds", "frontier_control_thresholds"}


@pytest.fixture
def published_tiny_study(tiny_study, tmp_path):
    """A copy of the tiny study whose default point is published and whose cell files,
    collected tables, scene and field for that point are gone (a fresh clone has none of
    them); (directory, the original collected tables' bytes)."""
    cwd = tmp_path / "published"
    shutil.copytree(tiny_study, cwd, symlinks=True)
    root = cwd / STUDY_OUT / "default"
    result = subprocess.run(["msgutil", "publish", *[a for c in STUDY[1:] for a in ("--config", c)],
                             f"{STUDY_OUT}/default"], cwd=cwd, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    original = {name: (root / "collected" / f"{name}.parquet").read_bytes() for name in ("cells", "steps")}
    for made in ("cells", "collected", "scene", "field"):
        shutil.rmtree(root / made)
    return cwd, original


@pytest.mark.slow
def test_a_published_point_regenerates_without_simulating_and_adding_a_seed_simulates_only_it(published_tiny_study):
    cwd, original = published_tiny_study
    root = cwd / STUDY_OUT / "default"
    before = {p: p.read_bytes() for p in (root / "stats").iterdir()}
    counts = planned_jobs(snakemake(cwd, "-n", "reanalysis", "--cores", "2", *STUDY, "--forcerun", "collect"))
    assert simulate_jobs(counts) == 0 and counts["collect"] == 1 and counts["point_statistics"] == 1
    calibration = {p: p.read_bytes() for p in (root / "calibration").iterdir()}
    assert not CALIBRATION_RULES & set(counts)  # the published calibration is read, not made anew
    snakemake(cwd, "reanalysis", "--cores", "2", "--quiet", *STUDY, "--forcerun", "collect")
    assert {name: (root / "collected" / f"{name}.parquet").read_bytes() for name in original} == original
    assert {p: p.read_bytes() for p in (root / "stats").iterdir()} == before
    assert not (root / "cells").exists()
    # one more seed at the published point: only that seed's cells are simulated
    plan = {"rule": "one more seed", "cap": 3, "first_stage_seeds": 2, "points": {"default": 3}, "frontier": {},
            "estimands": []}  # the keys of msgutil plan-seeds' plans
    (cwd / "plan.yaml").write_text(yaml.safe_dump(plan))
    (cwd / "stage.yaml").write_text(yaml.safe_dump({"study": {"second_stage": {"plan": "plan.yaml"}}}))
    counts = planned_jobs(snakemake(cwd, "-n", "study", "frontier", "--cores", "2", *STUDY, "stage.yaml"))
    assert counts["field"] == 1 and not (CALIBRATION_RULES - {"scene", "field"}) & set(counts)
    snakemake(cwd, "study", "frontier", "--cores", "2", "--quiet", *STUDY, "stage.yaml")
    assert {p: p.read_bytes() for p in (root / "calibration").iterdir()} == calibration
    simulated = {int(p.stem.split(".")[0].removeprefix("seed")) for p in (root / "cells").rglob("*.json")}
    assert simulated == {2}
    cells = pd.read_parquet(root / "collected" / "cells.parquet")
    published = pd.read_parquet(root / "published" / "cells.parquet")
    assert sorted(cells["seed"].unique()) == [0, 1, 2]
    pd.testing.assert_frame_equal(cells[cells["seed"] < 2].reset_index(drop=True), published)


@pytest.mark.slow
def test_published_data_from_another_configuration_is_simulated_and_refused_by_the_reanalysis(published_tiny_study):
    cwd, _ = published_tiny_study
    (cwd / "budget.yaml").write_text(yaml.safe_dump({"mission": {"budget": 6}}))
    said = f"{STUDY_OUT}/default/published/cells.parquet: made with another configuration"
    result = snakemake(cwd, "-n", "reanalysis", "--cores", "2", *STUDY, "budget.yaml", check=False)
    assert result.returncode != 0 and said in result.stderr + result.stdout  # before any job
    result = snakemake(cwd, "-n", "study", "--cores", "2", *STUDY, "budget.yaml")
    assert said in result.stderr and simulate_jobs(planned_jobs(result)) > 0  # simulated, with a warning