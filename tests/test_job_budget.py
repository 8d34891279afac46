"""compute.job_budget: under the Slurm profile's budget the targets study and frontier plan
at most that many cluster jobs, on the committed configuration and on one with twice the
study points; without a budget every root keeps compute.cells_per_batch.

A cluster job is a planned job whose rule is not a local rule (workflow/Snakefile's
localrules run where Snakemake runs). The dry runs build study and frontier together:
each alone plans a subset of those jobs. They pass the profile's own --config, so that
they need no Slurm executor plugin.
"""

import re

import pytest
import yaml

from test_pipeline import ROOT, planned_jobs, simulate_jobs, snakemake, workdir

pytestmark = pytest.mark.pipeline

PROFILE = ROOT / "workflow" / "profiles" / "slurm" / "config.yaml"
COMMITTED = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def local_rules() -> set[str]:
    """The rule names of workflow/Snakefile's localrules directive."""
    text = (ROOT / "workflow" / "Snakefile").read_text()
    block = re.search(r"^localrules:\n((?:[ \t]+.*\n)+)", text, re.M).group(1)
    return {name.strip() for name in block.split(",") if name.strip()}


def profile_config() -> list[str]:
    """The profile's --config entries."""
    return yaml.safe_load(PROFILE.read_text())["config"]


def cluster_jobs(result) -> int:
    local = local_rules()
    return sum(n for rule, n in planned_jobs(result).items() if rule not in local)


def twice_the_points(cwd) -> list[str]:
    """--configfile arguments for the committed configuration with every study point twice,
    the copy under the name <point>_twin."""
    points = COMMITTED["study"]["points"]
    twins = points | {f"{name}_twin": overrides for name, overrides in points.items()}
    (cwd / "twice.yaml").write_text(yaml.safe_dump({"study": {"points": twins}}))
    return ["--configfile", "config/config.yaml", "twice.yaml"]


def simulate_rules(result) -> int:
    """How many cell rules (simulate_<root>_<batch>) snakemake --list-rules lists."""
    return sum(line.startswith("simulate_") for line in result.stdout.splitlines())


def test_the_slurm_profile_sets_a_budget_of_400():
    entries = dict(entry.split("=", 1) for entry in profile_config())
    assert yaml.safe_load(entries["compute"]) == {"job_budget": 400}


@pytest.mark.slow
@pytest.mark.parametrize("points", ["committed", "twice"])
def test_study_and_frontier_plan_at_most_the_budget_of_cluster_jobs(tmp_path, points):
    cwd = workdir(tmp_path)
    configfiles = twice_the_points(cwd) if points == "twice" else []
    result = snakemake(cwd, "-n", "--quiet", "rules", *configfiles, "--config", *profile_config(),
                       "--", "study", "frontier")
    jobs = cluster_jobs(result)
    assert jobs <= 400, f"{jobs} cluster jobs, {simulate_jobs(planned_jobs(result))} of them cell batches"


def test_without_a_budget_every_root_keeps_cells_per_batch(tmp_path):
    # Batches of at most 100 simulated cells: the default replication's 105 in 2, each of
    # the 18 study points' 630 (30 seeds) in 7 and each of the 2 whose planning reads values
    # (no quantile set shared) 990 in 10, each of the 24 match candidates' 20 or 30 in 1;
    # at each of the 4 frontier points, each of the 11 percentile roots up to 95 with 330
    # in 4, those of 99 and 100 with 300 in 3, and the controls root's 1,410 in 15. The
    # second stage's seeds (config/second_stage_run.yaml) have batches of their own, 21
    # simulated cells per seed at a study point (33 where planning reads values), 11 at a
    # frontier percentile root (10 at 99 and 100) and 47 at a controls root. At the four
    # frontier points: 96 more seeds at team_matched (2,016 cells in 21; per percentile root
    # 1,056 in 11 or 960 in 10; 4,512 in 46 at the controls root), 75 at gp_l40 (1,575 in 16;
    # 825 in 9 or 750 in 8; 3,525 in 36), 57 at default (1,197 in 12; 627 in 7 or 570 in 6;
    # 2,679 in 27) and 74 at jasper_reservoir (1,554 in 16; 814 in 9 or 740 in 8; 3,478 in
    # 35). At the other points: 1 at reads_values_l40 (33 cells in 1), 4 at per_teammate_u
    # and at own_run_calibration (84 in 1 each), 12 at radius_cells (252 in 3), 26 at gp_l20
    # (546 in 6), 50 at gp_zero_mean (1,050 in 11), 81 at per_set_thresholds (1,701 in 18),
    # 88 at gp_l10 (1,848 in 19), 89 at patch_5m (1,869 in 19), 95 at reads_values (3,135 in
    # 32), 109 at patch_40m (2,289 in 23), 110 at lake_mask (2,310 in 24), 114 at patch_20m
    # and at matched (2,394 in 24 each) and 118 at fixed_thresholds (2,478 in 25).
    first = 2 + 18 * 7 + 2 * 10 + 24 + 4 * (11 * 4 + 2 * 3 + 15)
    frontiers = (
        21 + (11 * 11 + 2 * 10 + 46) + 16 + (11 * 9 + 2 * 8 + 36)
        + 12 + (11 * 7 + 2 * 6 + 27) + 16 + (11 * 9 + 2 * 8 + 35)
    )
    others = 1 + 1 + 1 + 3 + 6 + 11 + 18 + 19 + 19 + 32 + 23 + 24 + 24 + 24 + 25
    expected = first + frontiers + others
    assert simulate_rules(snakemake(workdir(tmp_path), "--list-rules")) == expected


@pytest.mark.slow
def test_under_the_budget_every_root_but_the_default_has_larger_batches(tmp_path):
    # The default replication keeps its 2; every other root's batches hold up to the
    # smallest common size that fits, 630 simulated cells: at 30 seeds 1 per study point
    # (2 for the 990 of a point whose planning reads values), 1 per match candidate, 1 per
    # frontier percentile root and 3 per controls root (1,410). A second stage's seeds add
    # their own (the cells of test_without_a_budget_every_root_keeps_cells_per_batch): at
    # team_matched 4, 2 per percentile root and 8 at the controls root; at gp_l40 3, 2 and
    # 6; at default 2, 1 and 5; at jasper_reservoir 3, 2 and 6; 1 each at reads_values_l40,
    # per_teammate_u, own_run_calibration, radius_cells and gp_l20, 2 at gp_zero_mean, 3 at
    # per_set_thresholds, gp_l10 and patch_5m, 5 at reads_values and 4 at patch_40m,
    # lake_mask, patch_20m, matched and fixed_thresholds.
    result = snakemake(workdir(tmp_path), "--list-rules", "--config", *profile_config())
    first = 2 + 18 * 1 + 2 * 2 + 24 + 4 * (13 * 1 + 3)
    frontiers = (4 + 13 * 2 + 8) + (3 + 13 * 2 + 6) + (2 + 13 * 1 + 5) + (3 + 13 * 2 + 6)
    others = 1 + 1 + 1 + 1 + 1 + 2 + 3 + 3 + 3 + 5 + 4 + 4 + 4 + 4 + 4
    assert simulate_rules(result) == first + frontiers + others


@pytest.mark.parametrize("budget, message", [
    ("200", "200 jobs cannot hold the study and the frontier, which need at least 289"),
    ("0", "0 is less than the minimum of 1"),
    ("many", "'many' is not of type 'integer', 'null'"),
])
def test_a_budget_that_cannot_hold_the_study_fails_before_any_job_naming_the_key(tmp_path, budget, message):
    cwd = workdir(tmp_path)
    result = snakemake(cwd, "--cores", "1", "--config", f"compute={{job_budget: {budget}}}", "--", "study",
                       check=False)
    assert result.returncode != 0
    assert f"config key compute.job_budget: {message}" in result.stderr
    assert not (cwd / "results").exists()
