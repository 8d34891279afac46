"""Sections ``dag`` (the full default pipeline under Snakemake, against the ideal of its own
jobs) and ``pipeline`` (its stages in-process)."""

from __future__ import annotations

import copy
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from msgutil import config as config_mod
from msgutil.config import OUTPUT_FILES, output_path
from msgutil.files import read_json
from msgutil.experiment import cells as experiment
from msgutil.bench.setup import DAG_LINKS


def plan(dry_run_stdout: str) -> list[dict]:
    """The jobs of a `snakemake -n` listing: [{rule, inputs, outputs, log}, ...]."""
    jobs, current = [], None
    for line in dry_run_stdout.splitlines():
        head = line.strip()
        if line.startswith(("rule ", "localrule ")) and head.endswith(":"):
            current = {"rule": head.split()[1][:-1], "inputs": [], "outputs": [], "log": None}
            jobs.append(current)
        elif current is not None and line.startswith("    ") and ": " in head:
            key, value = head.split(": ", 1)
            files = [f.strip() for f in value.split(",")]
            if key == "input":
                current["inputs"] = files
            elif key == "output":
                current["outputs"] = files
            elif key == "log":
                current["log"] = files[0]
        elif not line.strip():
            current = None
    return jobs


def ideal(jobs: list[dict], run_s: list[float], cores: int) -> dict:
    """A run's ideal from its own jobs (imports count as start-up, not run time): the larger of the critical path
    through the DAG (job A precedes B when one of A's outputs is B's input) weighted by the
    jobs' run times, and the total run time over ``cores``."""
    producer = {out: i for i, j in enumerate(jobs) for out in j["outputs"]}
    parents = [sorted({producer[f] for f in j["inputs"] if f in producer}) for j in jobs]
    finish: dict[int, float] = {}

    def path_to(i: int) -> float:  # the longest path ending with job i (the DAG is small)
        if i not in finish:
            finish[i] = run_s[i] + max((path_to(p) for p in parents[i]), default=0.0)
        return finish[i]

    critical = max((path_to(i) for i in range(len(jobs))), default=0.0)
    end = max(range(len(jobs)), key=path_to) if jobs else None
    chain = []
    while end is not None:
        chain.append(jobs[end]["rule"])
        end = max(parents[end], key=path_to) if parents[end] else None
    total = sum(run_s)
    return {"critical_path_s": critical, "critical_path": chain[::-1], "total_run_s": total,
            "total_over_cores_s": total / cores, "ideal_s": max(critical, total / cores), "cores": cores}


def _job_times(tmp: Path, jobs: list[dict], exe: str, timeout: float) -> tuple[list[float], dict]:
    """Each job's run time: from its ``<log stem>.runtime.json`` (written inside the job by
    msgutil.jobs.job). The shell job rulegraph_dot runs Snakemake itself, so its run time is
    that command's wall time, measured here once more after the run; `all` does nothing."""
    from msgutil.jobs import runtime_path  # noqa: PLC0415

    run_s, start, missing = [], {}, []
    for j in jobs:
        record = runtime_path(tmp / j["log"]) if j["log"] else None
        if record is not None and record.exists():
            data = read_json(record)
            run_s.append(data["run_s"])
            start[j["log"]] = data["start_epoch_s"]
        elif j["rule"] == "rulegraph_dot":
            t0 = time.perf_counter()
            subprocess.run([exe, "--rulegraph", "--nolock", "--quiet", "all"], cwd=tmp, capture_output=True,
                           timeout=timeout)
            run_s.append(time.perf_counter() - t0)
        else:
            run_s.append(0.0)
            if j["rule"] != "all":
                missing.append(j["rule"])
    return run_s, {"start_epoch_s": start, "no_run_time": missing}


def bench_dag(repo: Path, cores: int, log, timeout: float = 1800.0) -> dict:
    """Time `snakemake --cores N --forceall --quiet` in a temporary directory linking to the
    workflow, and compare the wall time with the run's ideal (``ideal``) from its own jobs."""
    if not (repo / "workflow" / "Snakefile").exists():
        return {"ran": False, "error": f"no workflow/Snakefile in {repo}"}
    exe = shutil.which("snakemake") or str(Path(sys.executable).with_name("snakemake"))
    tmp = Path(tempfile.mkdtemp(prefix="msgutil-bench-dag-"))
    try:
        for name in DAG_LINKS:
            if (repo / name).exists():
                (tmp / name).symlink_to((repo / name).resolve())
        cmd = [exe, "--cores", str(cores), "--forceall", "--quiet"]
        log(f"  dag: {' '.join(cmd)} in {tmp} (links to {repo}) ...")
        run_epoch, t0 = time.time(), time.perf_counter()
        proc = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True, timeout=timeout)
        wall = time.perf_counter() - t0
        outputs = sorted(str(p.relative_to(tmp)) for p in (tmp / "results").rglob("*") if p.is_file()) \
            if (tmp / "results").exists() else []
        result = {
            "ran": True, "wall_s": wall, "returncode": proc.returncode, "ok": proc.returncode == 0,
            "command": " ".join(cmd), "cwd": "temporary directory with symlinks " + ", ".join(DAG_LINKS),
            "n_result_files": len(outputs), "n_cells": sum(p.startswith("results/cells/") and p.endswith(".json")
                                                          for p in outputs),
            "report_written": "results/replication.md" in outputs,
        }
        if proc.returncode != 0:
            result["stderr_tail"] = proc.stderr[-3000:]
            return result
        dry = subprocess.run([exe, "--forceall", "-n", "--cores", str(cores)], cwd=tmp, capture_output=True,
                             text=True, timeout=timeout)
        jobs = plan(dry.stdout)
        run_s, extra = _job_times(tmp, jobs, exe, timeout)
        result["ideal"] = ideal(jobs, run_s, cores)
        result["ratio_to_ideal"] = wall / result["ideal"]["ideal_s"] if result["ideal"]["ideal_s"] else None
        result["jobs"] = [
            {"rule": j["rule"], "run_s": round(r, 3),
             "start_s": round(extra["start_epoch_s"][j["log"]] - run_epoch, 3)
             if j["log"] in extra["start_epoch_s"] else None}
            for j, r in zip(jobs, run_s)
        ]
        result["jobs_without_run_time"] = extra["no_run_time"]
        log(f"  dag: {wall:.1f} s, returncode {proc.returncode}, {len(outputs)} files; ideal "
            f"{result['ideal']['ideal_s']:.1f} s (critical path {result['ideal']['critical_path_s']:.1f} s, "
            f"{result['ideal']['total_run_s']:.1f} s of jobs / {cores}); ratio {result['ratio_to_ideal']:.2f}")
        return result
    except subprocess.TimeoutExpired:
        return {"ran": True, "ok": False, "error": f"timed out after {timeout} s", "wall_s": timeout}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


# --- 6b. the pipeline's stages in-process: the ideal the DAG is judged against --------------


def bench_pipeline(config: dict, cores: int, log) -> dict:
    """Time the default pipeline's stages in this process (one BLAS thread), in a temporary
    output.dir: scene + field, fit_gp, calibrate, and every cell of the experiment.

    ``ideal_s`` = fit_gp + calibrate + (summed cell compute) / cores: what a DAG with no
    per-job overhead and perfect packing would take after the field stage.
    """
    from msgutil.stages import calibration as pipeline, data as data_stages  # noqa: PLC0415 - the plotting stack stays out of the cell benchmarks

    tmp = Path(tempfile.mkdtemp(prefix="msgutil-bench-pipeline-"))
    try:
        cfg = copy.deepcopy(config) | {"output": {"dir": str(tmp)}}
        paths = {name: output_path(cfg, name) for name in OUTPUT_FILES}
        times = {}
        t0 = time.perf_counter()
        data_stages.scene(cfg, paths["scene"])
        data_stages.field(cfg, config_mod.raster_path(cfg), paths["field"], tmp / "field.png")
        times["scene_field_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        pipeline.fit_gp(cfg, paths["field"], paths["gp"])
        times["fit_gp_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        pipeline.calibrate(cfg, paths["field"], paths["gp"], paths["thresholds"], tmp / "utilities.csv")
        times["calibrate_s"] = time.perf_counter() - t0
        every = experiment.cells(cfg)
        cells_dir = tmp / "cells"
        t0 = time.perf_counter()
        experiment.simulate_batch(
            cfg, paths["field"], paths["gp"], paths["thresholds"], every,
            [cells_dir / f"{c.stem}.json" for c in every], [cells_dir / f"{c.stem}.steps.csv" for c in every],
        )
        times["cells_s"] = time.perf_counter() - t0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    times["n_cells"] = len(every)
    times["critical_path_s"] = times["fit_gp_s"] + times["calibrate_s"]
    times["ideal_s"] = times["critical_path_s"] + times["cells_s"] / cores
    log(f"  pipeline in-process: fit_gp {times['fit_gp_s']:.1f} s, calibrate {times['calibrate_s']:.1f} s, "
        f"{len(every)} cells {times['cells_s']:.1f} s; ideal with {cores} cores {times['ideal_s']:.1f} s")
    return times
