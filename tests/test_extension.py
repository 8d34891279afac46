"""A user's own method from outside the package (tests/outside_utility.py, on PYTHONPATH),
named in config only, through the tiny pipeline and its frontier end to end (docs/extending.md)."""

import os
import re
import shutil
from contextlib import contextmanager
from pathlib import Path

import pandas as pd
import pytest
import yaml

from msgutil.config import ConfigError, validate
from msgutil.numerics import snap
from test_pipeline import SMALL, SMALL_OUT, planned_jobs, snakemake, workdir

pytestmark = pytest.mark.pipeline

HERE = Path(__file__).resolve().parent
STUDY_OUT = f"{SMALL_OUT}/study"
OVERRIDES = {
    "experiment": {"custom_methods": {"closeness": "outside_utility:closeness"}, "random_probabilities": [0.5]},
    "study": {"match": None, "points": {"fixed_thresholds": None}},
    "frontier": {"percentiles": [0, 50], "random_probabilities": [1.0, 0.5], "points": ["default"]},
}


CONFIGS = (*SMALL, "config/small_study.yaml", "mine.yaml")


@contextmanager
def user_path(cwd: Path):
    """PYTHONPATH with the run's copy of the user's module (cwd/user/outside_utility.py)."""
    before = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(cwd / "user"), before]))
    try:
        yield
    finally:
        if before is None:
            del os.environ["PYTHONPATH"]
        else:
            os.environ["PYTHONPATH"] = before


@pytest.fixture(scope="module")
def extended(tmp_path_factory):
    """The small replication and its frontier with closeness, the user's module a copy of
    tests/outside_utility.py in cwd/user (so a test may edit it)."""
    cwd = workdir(tmp_path_factory.mktemp("extension"))
    (cwd / "mine.yaml").write_text(yaml.safe_dump(OVERRIDES))
    (cwd / "user").mkdir()
    shutil.copy(HERE / "outside_utility.py", cwd / "user/outside_utility.py")
    with user_path(cwd):
        snakemake(cwd, "all", "frontier", "--cores", "2", "--quiet", *CONFIGS)
    return cwd


def test_the_outside_method_is_calibrated_simulated_and_tabled_like_a_control(extended):
    root = extended / SMALL_OUT
    thresholds = yaml.safe_load((root / "calibration/thresholds.yaml").read_text())
    assert thresholds["controls"] == ["distance", "closeness"] and thresholds["closeness"] > 0
    assert snap(thresholds["raw"]["closeness"]) == thresholds["closeness"]
    cell = yaml.safe_load((root / "cells/extrema/closeness/no_handshake/seed0.json").read_text())
    assert cell["method"] == "closeness" and cell["threshold"] == thresholds["closeness"]
    assert not (root / "cells/extrema/closeness/handshake").exists()
    controls = pd.read_csv(root / "tables/controls_ci.csv")
    assert set(controls["method"]) == {"Distance-only", "random_p50", "closeness"}
    assert len(pd.read_csv(root / "tables/comms.csv")) == 5  # Table I keeps the paper's five rows


def test_the_outside_method_gets_a_frontier_curve_and_a_claim(extended):
    point = extended / STUDY_OUT / "default"
    table = pd.read_csv(point / "tables/frontier.csv")
    assert sorted(table.loc[table["method"] == "closeness", "percentile"]) == [0, 50]
    assert sorted(table.loc[table["method"] == "random", "threshold"]) == [0.0, 0.5, 0.75]  # 0.75: controls root
    claims = pd.read_csv(point / "stats/frontier_claims.csv")
    assert "beats_distance_equal_load_closeness" in set(claims["claim"])
    text = (extended / SMALL_OUT / "environments.md").read_text()
    assert "- closeness against Distance-only, median of paired RMSE changes vs Always: " in text


def test_a_method_that_cannot_be_imported_fails_before_any_job_naming_the_key(tmp_path):
    cwd = workdir(tmp_path)
    (cwd / "bad.yaml").write_text(yaml.safe_dump({"experiment": {"custom_methods": {"mine": "not_a_module:u"}}}))
    result = snakemake(cwd, "-n", "--cores", "1", *SMALL, "bad.yaml", check=False)
    assert result.returncode != 0
    assert "config key experiment.custom_methods.mine: cannot import 'not_a_module:u'" in result.stdout + result.stderr
    assert not (cwd / SMALL_OUT).exists()


def test_a_class_is_instantiated_and_its_declarations_read():
    import sys

    sys.path.insert(0, str(HERE))
    try:
        from msgutil.sim.controls import load_method, reads_beliefs, weighted

        method = load_method("outside_utility:Novelty")
        assert callable(method) and not reads_beliefs(method) and not weighted(method)
        assert validate({"experiment": {"custom_methods": {"n": "outside_utility:Novelty"}}})
        assert reads_beliefs(lambda *a: 0.0)  # undeclared: it may read M^j (not shareable)
    finally:
        sys.path.remove(str(HERE))
    with pytest.raises(ConfigError, match="is its module on PYTHONPATH"):
        validate({"experiment": {"custom_methods": {"n": "outside_utility_missing:Novelty"}}})


def test_an_edit_of_the_users_module_reruns_what_calls_it_and_nothing_else(extended):
    """Through the hash of the module's source in the params of calibrate and of the cell jobs."""
    module = extended / "user/outside_utility.py"
    original = module.read_text()
    with user_path(extended):
        unchanged = snakemake(extended, "all", "frontier", "-n", "--cores", "2", *CONFIGS)
        assert "Nothing to be done" in unchanged.stdout + unchanged.stderr
        module.write_text(original.replace("return 1.0 / (1.0 + ctx.grid", "return 2.0 / (2.0 + ctx.grid"))
        try:
            edited = snakemake(extended, "all", "frontier", "-n", "--cores", "2", *CONFIGS)
        finally:
            module.write_text(original)
        assert "Nothing to be done" in snakemake(extended, "all", "frontier", "-n", "--cores", "2", *CONFIGS).stdout
    planned = planned_jobs(edited)
    # closeness runs in the replication, the study points default and team_matched, and the
    # frontier roots of percentiles 0 and 50 (p100 holds the random control alone); the
    # controls root reruns downstream of calibrate, whose utilities set its distance thresholds
    users = {"replication", "default", "team_matched", "default_frontier_p0", "default_frontier_p50",
             "default_frontier_controls"}
    assert {re.sub(r"^simulate_(.*)_\d+$", r"\1", rule) for rule in planned if rule.startswith("simulate_")} == users
    assert planned["calibrate"] == 3 and planned["collect"] == 6 and planned["frontier_thresholds"] == 2
    assert planned["frontier_control_thresholds"] == 1
    for rule in ("point_statistics", "table", "stats", "figures", "replication_report", "frontier_table",
                 "frontier_figure", "environments_report"):
        assert planned[rule] >= 1, rule  # downstream
    kept = {"scene", "field", "fit_gp", "match_team", "rulegraph_dot"}  # upstream of it, or without it
    assert not kept & set(planned)
    assert "custom_method_sources" in edited.stdout  # the reason: the hash in the params changed


CELLS = [  # (root under the run, cell stem): simulated and derived cells of a paper method, a control and closeness
    (SMALL_OUT, "extrema/action/handshake/seed1"),
    (SMALL_OUT, "quartiles/closeness/no_handshake/seed0"),
    (SMALL_OUT, "median_extrema/closeness/no_handshake/seed1"),
    (f"{STUDY_OUT}/default", "extrema/reward/no_handshake/seed0"),
    (f"{STUDY_OUT}/default/frontier/p50", "quartiles/closeness/no_handshake/seed1"),
    (f"{STUDY_OUT}/default/frontier/p50", "extrema/distance/no_handshake/seed0"),
]


@pytest.mark.parametrize(("root", "stem"), CELLS)
def test_load_run_reproduces_the_pipelines_cell_byte_for_byte(extended, tmp_path, monkeypatch, root, stem):
    import msgutil
    from msgutil.experiment.cells import cell_from_stem, hyper_from_config, write_cell

    monkeypatch.syspath_prepend(str(extended / "user"))
    run = msgutil.load_run(extended / root, *(extended / path for path in CONFIGS if path != "--configfile"))
    assert run.hyper != hyper_from_config(run.config)  # the pilot fit, not the config's gp.* values
    cell = cell_from_stem(stem)
    result = run.run_one_mission(cell.method, cell.seed, cell.quantile_set, cell.handshake)
    write_cell(result, tmp_path / "cell.json", tmp_path / "cell.steps.csv")
    assert (tmp_path / "cell.json").read_bytes() == (extended / root / f"cells/{stem}.json").read_bytes()
    assert (tmp_path / "cell.steps.csv").read_bytes() == (extended / root / f"cells/{stem}.steps.csv").read_bytes()
    same = msgutil.run_one_mission(run.config, run.field, cell.method, cell.seed, cell.quantile_set, cell.handshake,
                                   threshold=run.threshold(cell.method, cell.quantile_set), hyper=run.hyper,
                                   evaluate=run.evaluate)
    write_cell(same, tmp_path / "same.json", tmp_path / "same.steps.csv")  # the API's function, by hand
    assert (tmp_path / "same.json").read_bytes() == (tmp_path / "cell.json").read_bytes()
    assert (tmp_path / "same.steps.csv").read_bytes() == (tmp_path / "cell.steps.csv").read_bytes()  # nan != nan


def test_load_run_names_what_is_not_a_run(extended, tmp_path):
    import msgutil

    configs = [extended / path for path in CONFIGS if path != "--configfile"]
    with pytest.raises(ValueError, match="is not an output root of this configuration"):
        msgutil.load_run(tmp_path / "elsewhere", *configs[:2])
    with pytest.raises(FileNotFoundError, match="field.npz not found: .* is not a finished run"):
        msgutil.load_run(tmp_path / "results/small", *configs[:2])


def test_the_api_docs_example_reproduces_a_cell_of_a_finished_run(extended, monkeypatch):
    from test_api import examples

    block = next(b for b in examples() if "load_run" in b)
    monkeypatch.chdir(extended)
    scope: dict = {}
    exec(compile(block, "docs/api.md", "exec"), scope)
    assert scope["action"].summary["method"] == "action"
