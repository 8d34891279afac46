"""Sections ``dag`` (the full default pipeline under Snakemake) and ``pipeline`` (its stages in-process, the ideal the DAG is judged against)."""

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
from msgutil.experiment import cells as experiment
from msgutil.bench.setup import DAG_LINKS


def bench_dag(repo: Path, cores: int, log, timeout: float = 1800.0) -> dict:
    """Time `snakemake --cores N --forceall --quiet` in a temporary directory linking to the workflow."""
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
        t0 = time.perf_counter()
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
        log(f"  dag: {wall:.1f} s, returncode {proc.returncode}, {len(outputs)} files")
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
