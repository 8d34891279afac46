"""Reliability: atomic writes, untrusted inputs, validated cell files, no silent numerical failure."""

import json
import math
import os

import numpy as np
import pandas as pd
import pytest
from conftest import SIM_HYPER, make_field

from msgutil import config, files
from msgutil.stats import analysis
from msgutil.experiment import cells as experiment, collect
from msgutil.sim import objective
from msgutil.stages import data as pipeline
from msgutil.experiment.collect import CellFileError
from msgutil.sim.gp import Hyper, Lattice, LatticeGP, NumericalError
from msgutil.sim.mission import MissionSpec, check_counts, run_mission
from msgutil.sim.utility import decide, expected_utility

SPEC = MissionSpec(n_robots=3, budget=3)


# --- atomic writes --------------------------------------------------------------------------


class Boom(Exception):
    pass


def test_atomic_path_moves_into_place_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "sub" / "out.csv"
    with files.atomic_path(target) as tmp:
        assert tmp.parent == target.parent and tmp.suffix == ".csv" and tmp.name.startswith(".")
        tmp.write_text("new")
        assert not target.exists(), "nothing under the final name before the move"
    assert target.read_text() == "new"
    assert sorted(p.name for p in target.parent.iterdir()) == ["out.csv"]


def test_a_killed_writer_s_temporary_is_removed_by_the_next_write(tmp_path):
    target = tmp_path / "out.csv"
    (tmp_path / ".out.csv.tmp-99999.csv").write_text("half, from a killed job")
    (tmp_path / ".other.csv.tmp-99999.csv").write_text("another file's")
    files.write_text(target, "whole")
    assert sorted(p.name for p in tmp_path.iterdir()) == [".other.csv.tmp-99999.csv", "out.csv"]


def test_failure_mid_write_keeps_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "out.json"
    target.write_text("old")
    with pytest.raises(Boom), files.atomic_path(target) as tmp:
        tmp.write_text("half")
        raise Boom
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.json"]


def _fail_on_dump(*args, **kwargs):
    raise Boom


@pytest.mark.parametrize(
    ("writer", "patch", "name"),
    [
        (lambda p: files.write_json({"a": 1}, p), "json.dumps", "x.json"),
        (lambda p: files.write_yaml({"a": 1}, p), "yaml.safe_dump", "x.yaml"),
        (lambda p: analysis.write_rounded_json({"a": 1.0}, p), "json.dumps", "x.json"),
    ],
)
def test_writers_leave_nothing_when_serialising_fails(tmp_path, monkeypatch, writer, patch, name):
    monkeypatch.setattr(patch, _fail_on_dump)
    with pytest.raises(Boom):
        writer(tmp_path / name)
    assert not any(tmp_path.iterdir())


def test_killed_cell_write_leaves_no_final_file(tmp_path, monkeypatch):
    """A cell whose step log fails half-way leaves neither its .steps.csv nor its .json."""
    result = run_mission(make_field(6, 2), SIM_HYPER, SPEC, "always", [0.5], seed=0)

    def dies_after_two_rows(value):
        if dies_after_two_rows.calls == 2:
            raise Boom
        dies_after_two_rows.calls += 1
        return value

    dies_after_two_rows.calls = 0
    monkeypatch.setattr(experiment, "_csv_value", dies_after_two_rows)
    with pytest.raises(Boom):
        experiment.write_cell(result, tmp_path / "c.json", tmp_path / "c.steps.csv")
    assert not any(tmp_path.iterdir())


def test_field_stage_failure_leaves_no_npz(tmp_path, monkeypatch):
    fld = make_field(4, 2)
    monkeypatch.setattr(pipeline, "masked_field", lambda cfg, n_robots: (fld, None))
    monkeypatch.setattr(np, "savez_compressed", lambda fh, **arrays: (fh.write(b"PK half"), _fail_on_dump()))
    with pytest.raises(Boom):
        pipeline.field({"field": {}, "mission": {"n_robots": 1}}, tmp_path / "r.tif", tmp_path / "f" / "field.npz",
                       tmp_path / "f" / "field.png")
    assert not any((tmp_path / "f").iterdir())


# --- untrusted inputs -------------------------------------------------------------------------


@pytest.mark.parametrize(
    "tag",
    ["!!python/object/apply:os.system ['touch {sentinel}']", "!!python/object:argparse.Namespace {{x: 1}}",
     "!!python/name:os.system"],
)
def test_yaml_python_tags_are_refused(tmp_path, tag):
    sentinel = tmp_path / "pwned"
    path = tmp_path / "evil.yaml"
    path.write_text(f"output:\n  dir: {tag.format(sentinel=sentinel)}\n")
    with pytest.raises(config.ConfigError, match=r"evil.yaml: not a plain YAML config .*python/"):
        config.load(path)
    assert not sentinel.exists()


def test_pipeline_yaml_files_are_read_safely(tmp_path):
    path = tmp_path / "gp.yaml"
    path.write_text("length_scale_m: !!python/object/apply:os.getcwd []\n")
    with pytest.raises(Exception, match="could not determine a constructor"):
        files.read_yaml(path)


@pytest.mark.parametrize("where", [".", "..", "{cwd}", "{cwd}/..", "/"])
def test_output_dir_that_holds_the_working_directory_is_refused(tmp_path, monkeypatch, where):
    monkeypatch.chdir(tmp_path)
    cfg = {"output": {"dir": where.format(cwd=tmp_path)}}
    with pytest.raises(config.ConfigError, match="config key output.dir: .* contains the working directory"):
        config.validate(cfg)


@pytest.mark.parametrize("where", ["results", "../elsewhere", "{cwd}/out", "{cwd}/../abs", "link"])
def test_output_dir_elsewhere_is_allowed(tmp_path, monkeypatch, where):
    (tmp_path / "work").mkdir()
    (tmp_path / "target").mkdir()
    (tmp_path / "work" / "link").symlink_to(tmp_path / "target")
    monkeypatch.chdir(tmp_path / "work")
    assert config.validate({"output": {"dir": where.format(cwd=tmp_path / "work")}})["output"]["dir"]


# --- cell files read back by collect ----------------------------------------------------------


@pytest.fixture
def cell_files(tmp_path):
    """Two valid cells written by the simulator: [(json, steps)]."""
    fld = make_field(6, 2)
    out = []
    for method in ("always", "never"):
        result = run_mission(fld, SIM_HYPER, SPEC, method, [0.5], seed=0)
        result.summary["quantile_set"] = "median"
        paths = (tmp_path / f"{method}.json", tmp_path / f"{method}.steps.csv")
        experiment.write_cell(result, *paths)
        out.append(paths)
    return out


def _edit_json(path, **changes):
    data = json.loads(path.read_text())
    path.write_text(json.dumps(data | changes))


def _truncate(path):
    text = path.read_text()
    path.write_text(text[: len(text) // 2])


BAD_CELLS = {
    "truncated json": (lambda j, s: _truncate(j), "json", "not a readable cell summary"),
    "empty json": (lambda j, s: j.write_text(""), "json", "not a readable cell summary"),
    "a list": (lambda j, s: j.write_text("[1, 2]"), "json", "must be a JSON object"),
    "attempted as text": (lambda j, s: _edit_json(j, attempted="18"), "json", "key 'attempted' is '18'"),
    "missing rmse": (lambda j, s: _edit_json(j, rmse=None), "json", "key 'rmse' is None"),
    "negative rmse": (lambda j, s: _edit_json(j, rmse=-1.0), "json", "rmse -1.0 is not a finite"),
    "more successful than attempted": (lambda j, s: _edit_json(j, successful=19), "json", "impossible message counts"),
    "always below the bound": (lambda j, s: _edit_json(j, attempted=17), "json", "impossible message counts"),
    "edited successful": (lambda j, s: _edit_json(j, successful=0), "steps", "its successful steps sum to [1-9]"),
    "truncated steps": (lambda j, s: _truncate(s), "steps", "expected 9 steps"),
    "missing steps": (lambda j, s: s.unlink(), "steps", "not a readable step log"),
    "edited step": (lambda j, s: s.write_text(s.read_text().replace(",True,2,", ",True,1,", 1)), "steps",
                    "its attempted steps sum to 17, but"),
}


@pytest.mark.parametrize("bad", list(BAD_CELLS))
def test_collect_refuses_a_bad_cell_file_naming_it(cell_files, bad):
    edit, which, message = BAD_CELLS[bad]
    json_path, steps_path = cell_files[0]
    edit(json_path, steps_path)
    named = json_path if which == "json" else steps_path
    with pytest.raises(CellFileError, match=message) as info:
        collect.collect([j for j, _ in cell_files], [s for _, s in cell_files])
    assert str(info.value).startswith(f"{named}: ")


def test_collect_reads_valid_cells(cell_files):
    cells, steps = collect.collect([j for j, _ in cell_files], [s for _, s in cell_files])
    assert list(cells["method"]) == ["always", "never"] and list(cells["attempted"]) == [18, 0]
    assert len(steps) == 18 and steps.groupby("method")["attempted"].sum().to_dict() == {"always": 18, "never": 0}


# --- no silent numerical failure --------------------------------------------------------------


def test_zero_kde_density_raises_instead_of_infinite_se():
    values = np.zeros(1000)
    values[-1] = 1.0  # the 0.9995 quantile sits half-way, ~60 bandwidths from every value
    with pytest.raises(NumericalError, match=r"KDE density at quantiles \[0.9995\] is \[0.0\]"):
        objective.quantile_se(values, np.array([0.5, 0.9995]))
    assert np.isfinite(objective.quantile_se(values, np.array([0.5]))).all()


def test_nan_utility_raises_and_does_not_silently_not_send():
    with pytest.raises(NumericalError, match=r"NaN utility for teammate\(s\) at positions \[1\]"):
        expected_utility(np.array([1.0, math.nan, 2.0]), np.ones(3))
    with pytest.raises(NumericalError, match="NaN"):
        decide(math.nan, 0.1)


def test_nan_utility_in_a_mission_names_the_cell_and_step():
    def nan_after_three(ctx, msg, own_before, mate):
        nan_after_three.calls += 1
        return math.nan if nan_after_three.calls > 3 else 1.0

    nan_after_three.calls = 0
    with pytest.raises(NumericalError) as info:
        run_mission(make_field(6, 2), SIM_HYPER, SPEC, "odd", [0.5], seed=4, threshold=0.5,
                    utilities={"odd": nan_after_three})
    assert str(info.value).startswith("method odd, quantiles [0.5], seed 4, handshake False, step 1 (robot 1): ")


def test_nan_rmse_raises_naming_the_cell(monkeypatch):
    monkeypatch.setattr(LatticeGP, "pooled_mean_lattice", staticmethod(lambda lat, r, c, y: np.full(lat.shape, np.nan)))
    cfg = {"mission": {"n_robots": 3, "budget": 3, "spread_alpha": 0.2, "objective_c": 1e-6, "tie_rtol": 1e-9},
           "network": {"eta": 0.4, "radius_m": 15.0, "distance_unit": "m"}, "sensor": {"noise_sd": 0.05},
           "experiment": {"quantile_sets": {"median": [0.5]}}}
    cell = experiment.Cell("always", "median", 2, False)
    with pytest.raises(NumericalError, match=r"^cell median/always/no_handshake/seed2: method always, .*"
                                             r"final estimate: RMSE is nan"):
        experiment.run_cell(cfg, make_field(6, 2), SIM_HYPER, {}, cell)


def test_non_positive_definite_factor_raises():
    """Tiny noise and a very long length scale: revisiting a footprint is numerically singular."""
    lattice = Lattice(np.arange(4.0), np.arange(4.0), Hyper(1e6, 1.0, 0.0, 1e-30))
    rows, cols = np.array([0, 0, 1, 1]), np.array([0, 1, 0, 1])
    gp = LatticeGP(lattice).extend(rows[:1], cols[:1], np.zeros(1))
    with pytest.raises(NumericalError, match="covariance of 4 new observations given 1 is not positive definite"):
        gp.extend(rows, cols, np.zeros(4))


def test_non_converging_cg_raises_naming_the_cell(monkeypatch):
    monkeypatch.setattr("msgutil.sim.gp.cg", lambda *args, **kwargs: (np.zeros(len(args[1])), 30))
    with pytest.raises(NumericalError, match=r"seed 1, handshake True, final estimate: pooled GP: conjugate gradients"):
        run_mission(make_field(6, 2), SIM_HYPER, SPEC, "always", [0.5], seed=1, handshake=True)


@pytest.mark.parametrize(
    ("method", "attempted", "successful", "ok"),
    [("always", 18, 5, True), ("always", 17, 5, False), ("never", 0, 0, True), ("never", 2, 0, False),
     ("reward", 7, 8, False), ("reward", 20, 3, False), ("reward", 7, 7, True), ("reward", -1, -1, False)],
)
def test_check_counts(method, attempted, successful, ok):
    summary = {"n_robots": 3, "budget": 3, "attempted": attempted, "successful": successful, "seed": 0}
    if ok:
        check_counts(summary, method)
    else:
        with pytest.raises(RuntimeError, match="impossible message counts"):
            check_counts(summary, method)


def test_every_mission_runs_the_count_check(monkeypatch):
    seen = []
    monkeypatch.setattr("msgutil.sim.mission.check_counts", lambda summary, method: seen.append(method))
    run_mission(make_field(6, 2), SIM_HYPER, SPEC, "never", [0.5], seed=0)
    assert seen == ["never"]


def test_stats_and_tables_are_written_atomically(tmp_path, monkeypatch):
    cells = pd.DataFrame({"method": ["always", "never"], "quantile_set": "q", "seed": 0, "handshake": False,
                          "threshold": 0.0, "attempted": [18, 0], "successful": [9, 0], "rmse": [0.1, 0.2]})
    table = analysis.table_one(cells)
    monkeypatch.setattr(analysis, "table_latex", _fail_on_dump)
    with pytest.raises(Boom):
        analysis.write_table(table, tmp_path / "t.csv", tmp_path / "t.md", tmp_path / "t.tex")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.csv", "t.md"], "complete files or none"
    assert os.path.getsize(tmp_path / "t.md") > 0
