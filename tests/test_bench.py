"""msgutil bench: the --tiny run writes every section; the log-log fit; the stage wrappers restore.

Never asserts on speed: timings depend on the machine and its load.
"""

import argparse
import json
import math
from pathlib import Path

import numpy as np
import pytest

from msgutil import bench

REPO = Path(__file__).resolve().parents[1]
SECTIONS = ("machine", "fast", "reference", "stages", "scaling", "rss", "blas", "dag", "targets")


def _args(*argv):
    parser = argparse.ArgumentParser()
    bench.add_arguments(parser)
    return parser.parse_args(list(argv))


def _numbers(obj, path=""):
    """(path, value) of every int/float in a JSON tree (bools excluded)."""
    if isinstance(obj, dict):
        for key, value in obj.items():
            yield from _numbers(value, f"{path}.{key}")
    elif isinstance(obj, list):
        for i, value in enumerate(obj):
            yield from _numbers(value, f"{path}[{i}]")
    elif isinstance(obj, (int, float)) and not isinstance(obj, bool):
        yield path, obj


@pytest.fixture(scope="module")
def tiny_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench") / "bench.json"
    args = _args("--tiny", "--out", str(out), "--config", str(REPO / "config" / "config.yaml"))
    returned = bench.run_bench(args, log=lambda msg: None)
    return returned, json.loads(out.read_text()), out


def test_tiny_json_has_every_section(tiny_report):
    _, report, out = tiny_report
    for section in SECTIONS:
        assert section in report, section
    assert report["tiny"] is True
    assert report["dag"]["ran"] is False
    methods = set(report["fast"]["methods"])
    assert methods == {"action", "always", "ego_reward", "never", "reward"}
    assert set(report["stages"]["methods"]) == methods
    assert set(report["reference"]["methods"]) == methods
    assert report["targets"]["speedup"]["value"] == report["reference"]["methods"]["action"]["speedup"]
    assert set(report["blas"]["alone"]) == {"1", "2"}
    assert set(report["blas"]["parallel_2_processes"]) == {"1", "2"}
    assert set(report["scaling"]["exponents"]) == {"always", "action"}
    assert {(r["n_robots"], r["budget"]) for r in report["scaling"]["rows"]} == {(2, 2), (4, 2), (2, 4)}
    assert {"cpu_model", "cores", "versions", "blas", "date"} <= set(report["machine"])
    assert set(report["targets"]) >= {"cell_median", "speedup", "identical", "rss", "steps_exponent"}
    assert all(isinstance(t["pass"], bool) for t in report["targets"].values())
    # sorted keys, as written
    text = out.read_text()
    assert text == json.dumps(json.loads(text), indent=1, sort_keys=True) + "\n"


def test_tiny_numbers_are_non_negative(tiny_report):
    _, report, _ = tiny_report
    for path, value in _numbers(report):
        if path.endswith(".b"):  # fitted exponents may be of either sign on tiny timings
            continue
        assert math.isfinite(value) and value >= 0, (path, value)
    for method, fast in report["fast"]["methods"].items():
        assert len(fast["times_s"]) == report["fast"]["repeats"] == 2
        assert fast["min_s"] <= fast["median_s"]


def test_tiny_reference_reproduces_fast(tiny_report):
    _, report, _ = tiny_report
    assert report["reference"]["identical"] is True
    assert report["targets"]["identical"]["pass"] is True
    for value in report["reference"]["methods"].values():
        assert value["identical"] is True
        assert value["attempted"] == value["attempted_fast"]


def test_tiny_stage_self_times_partition_the_mission(tiny_report):
    _, report, _ = tiny_report
    for method, entry in report["stages"]["methods"].items():
        selfs = sum(s["self_s"] for s in entry["stages"].values()) + entry["untimed_self_s"]
        assert selfs == pytest.approx(entry["mission_s"], rel=1e-9, abs=1e-12)
        assert entry["stages"]["gp_extend"]["calls"] > 0
        assert entry["stages"]["planning"]["calls"] > 0
        for stage in entry["stages"].values():
            assert stage["self_s"] <= stage["inclusive_s"] + 1e-12
    assert report["stages"]["methods"]["always"]["stages"]["objective"]["calls"] == 0
    assert report["stages"]["methods"]["action"]["stages"]["utilities"]["calls"] > 0


@pytest.mark.parametrize("a, b", [(3.0, 1.5), (0.02, 1.0), (5.0, 0.5)])
def test_power_law_fit_is_exact_on_power_laws(a, b):
    s = np.array([10.0, 20.0, 40.0, 80.0])
    fit_a, fit_b = bench.fit_power_law(s, a * s**b)
    assert fit_b == pytest.approx(b, rel=1e-10)
    assert fit_a == pytest.approx(a, rel=1e-10)


def test_power_law_fit_needs_two_positive_points():
    with pytest.raises(ValueError):
        bench.fit_power_law([10.0], [1.0])
    with pytest.raises(ValueError):
        bench.fit_power_law([10.0, 20.0], [1.0, 0.0])


def test_instrumented_restores_the_originals():
    from msgutil.sim import gp, mission, objective, planner, utility

    before = (
        gp.LatticeGP.__dict__["extend_parts"], gp.LatticeGP.__dict__["mean_lattice"], objective.Objective.__dict__["value"],
        objective.quantile_se, mission.plan, planner.best_moves, utility.best_moves, dict(utility.UTILITIES),
    )
    timer = bench.StageTimer()
    with bench.instrumented(timer):
        assert gp.LatticeGP.__dict__["extend_parts"] is not before[0]
        assert utility.UTILITIES["action"] is not before[7]["action"]
        assert utility.UTILITIES["action"].__name__ == "action"
    after = (
        gp.LatticeGP.__dict__["extend_parts"], gp.LatticeGP.__dict__["mean_lattice"], objective.Objective.__dict__["value"],
        objective.quantile_se, mission.plan, planner.best_moves, utility.best_moves, dict(utility.UTILITIES),
    )
    assert after == before


def test_stage_timer_counts_nested_calls_once():
    timer = bench.StageTimer()

    def inner():
        return 1

    outer_calls = []

    def outer(depth):
        outer_calls.append(depth)
        return timed_outer(depth - 1) if depth else timed_inner()

    timed_inner = timer.wrap("inner", inner)
    timed_outer = timer.wrap("outer", outer)
    assert timed_outer(2) == 1
    assert timer.calls["outer"] == 1  # recursive calls of the same label are not re-timed
    assert timer.calls["inner"] == 1
    assert timer.self_time["outer"] + timer.self_time["inner"] == pytest.approx(timer.inclusive["outer"])


DRY_RUN = """
rule scene:
    output: r/scene.tif
    log: r/logs/scene.log
    jobid: 3

rule fit:
    input: r/scene.tif
    output: r/gp.yaml
    log: r/logs/fit.log

rule cells_0:
    input: r/scene.tif, r/gp.yaml
    output: r/c0.json
    log: r/logs/cells/batch0.log

rule cells_1:
    input: r/scene.tif, r/gp.yaml
    output: r/c1.json
    log: r/logs/cells/batch1.log

localrule all:
    input: r/c0.json, r/c1.json
"""


def test_dag_ideal_is_the_longer_of_critical_path_and_work_over_cores():
    from msgutil.bench.dag import ideal, plan

    jobs = plan(DRY_RUN)
    assert [j["rule"] for j in jobs] == ["scene", "fit", "cells_0", "cells_1", "all"]
    assert jobs[2]["inputs"] == ["r/scene.tif", "r/gp.yaml"] and jobs[2]["log"] == "r/logs/cells/batch0.log"
    # critical path scene -> fit -> cells_1: 1 + 2 + 4 = 7 > (1 + 2 + 3 + 4) / 2 = 5
    out = ideal(jobs, [1.0, 2.0, 3.0, 4.0, 0.0], cores=2)
    assert out["critical_path_s"] == 7.0 and out["critical_path"][:3] == ["scene", "fit", "cells_1"]
    assert out["total_over_cores_s"] == 5.0 and out["ideal_s"] == 7.0
    # with one core the summed work decides
    assert ideal(jobs, [1.0, 2.0, 3.0, 4.0, 0.0], cores=1)["ideal_s"] == 10.0


def test_a_job_records_its_run_time_beside_its_log(tmp_path):
    from msgutil.jobs import job, runtime_path

    log = tmp_path / "logs" / "stage.log"
    with job(log):
        print("inside")
    assert log.read_text() == "inside\n"
    record = json.loads(runtime_path(log).read_text())
    assert runtime_path(log) == tmp_path / "logs" / "stage.runtime.json" and record["run_s"] >= 0
    failing = tmp_path / "logs" / "failing.log"
    with pytest.raises(RuntimeError):
        with job(failing):
            raise RuntimeError("boom")
    assert not runtime_path(failing).exists(), "only a finished job records a run time"


def test_lazy_import_defers_a_module_until_its_first_use(tmp_path, monkeypatch):
    import os
    import sys

    from msgutil.jobs import lazy_import

    package = tmp_path / "msgutil_lazy_probe"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "mod.py").write_text("import os\nos.environ['MSGUTIL_LAZY_PROBE'] = 'loaded'\nVALUE = 42\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delenv("MSGUTIL_LAZY_PROBE", raising=False)
    lazy_import("msgutil_lazy_probe.mod")
    from msgutil_lazy_probe import mod  # as stages.outputs imports its lazy modules

    assert "MSGUTIL_LAZY_PROBE" not in os.environ, "imported, but not executed yet"
    assert mod.VALUE == 42
    assert os.environ["MSGUTIL_LAZY_PROBE"] == "loaded"
    for name in ("msgutil_lazy_probe.mod", "msgutil_lazy_probe"):
        sys.modules.pop(name)
