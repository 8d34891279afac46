"""``msgutil bench``: time the fast simulator against the reference, in one run on one machine.

Sections of the JSON report (results/bench/bench.json, sorted keys):

- ``machine``: CPU model, cores, library versions, BLAS (threadpoolctl), date, load average;
- ``fast``: per-method median wall time of the default cell (``--repeats`` runs);
- ``reference``: the reference implementation (msgutil.sim.reference: scikit-learn
  refit + dense prediction) on the same cells (every method unless
  ``--reference-methods``), the speed-up over the fast median and whether it
  reproduced attempted/successful/paths exactly; the speed-up target is judged
  on the ``action`` cell;
- ``stages``: one instrumented run per method, time in GP updates, objective,
  planning and utilities (inclusive times nest; ``self`` times partition);
- ``scaling``: seconds per mission vs team size N and vs budget, and the
  fitted exponent b of t ~ a * steps^b (log-log least squares);
- ``rss``: peak resident memory of one default cell run in a fresh process;
- ``blas``: the default ``action`` cell with 1 and 2 BLAS threads, alone and
  as two concurrent processes;
- ``dag``: wall time of the full default pipeline (``snakemake --cores 2``) from
  an empty results/ in a temporary directory linking to the workflow, against its
  ideal: the larger of the critical path and the summed job run times over the
  cores, each job's run time measured inside the job (``msgutil.jobs``), so
  ``ratio_to_ideal`` is the overhead of start-up, imports, scheduling and idle cores;
- ``targets``: PASS/FAIL of each performance target (never fails the command).

BLAS is pinned to one thread (threadpoolctl) for every timing except ``blas``.
``--tiny`` replaces the field by a small synthetic one built in memory (CI, tests).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

from threadpoolctl import threadpool_limits

from msgutil.config import DEFAULT_CONFIG, OUTPUT_FILES
from msgutil.files import write_json
from msgutil.bench.setup import DEFAULT_OUT, FULL, QUANTILE_SET, SEED, TARGETS, TINY, load_setup
from msgutil.bench.speed import bench_fast, bench_reference
from msgutil.bench.stages import bench_stages
from msgutil.bench.scaling import bench_scaling
from msgutil.bench.workers import bench_blas, bench_rss
from msgutil.bench.dag import bench_dag, bench_pipeline
from msgutil.bench.machine import machine_info
from msgutil.bench.summary import evaluate_targets, summary_text


SECTIONS = ("fast", "reference", "stages", "scaling", "rss", "blas", "pipeline", "dag")


def run_bench(args_ns, log=print) -> dict:
    """Run the selected sections, write the JSON to args_ns.out and return the report."""
    mode = TINY if args_ns.tiny else FULL
    repeats = args_ns.repeats or mode.repeats
    sections = set(args_ns.sections or SECTIONS)
    dag = (not args_ns.tiny) if args_ns.dag is None else args_ns.dag
    if not dag:
        sections.discard("dag")
    setup = load_setup(args_ns.tiny, args_ns.config, args_ns.field, args_ns.gp, args_ns.thresholds)
    methods = list(setup.config["experiment"]["methods"])
    ref_methods = list(args_ns.reference_methods or methods)
    unknown = sorted(set(ref_methods) - set(methods))
    if unknown:
        raise SystemExit(f"error: unknown reference method(s) {unknown}; valid: {', '.join(methods)}")
    t_start = time.perf_counter()
    report = {"tiny": bool(args_ns.tiny), "sources": setup.sources, "targets_spec": TARGETS,
              "cell": {"quantile_set": QUANTILE_SET, "seed": SEED, "handshake": False,
                       "n_robots": setup.config["mission"]["n_robots"], "budget": setup.config["mission"]["budget"],
                       "lattice": list(setup.field.values.shape), "thresholds": setup.thresholds,
                       # what each computes of the deciding method's utilities (run_mission's evaluate)
                       "evaluate": {"fast": "decision", "reference": "all"}},
              "blas_threads_for_timings": 1}
    with threadpool_limits(1):
        report["machine"] = machine_info()
        log("machine: " + f"{report['machine']['cpu_model']}, {report['machine']['cores']} cores")
        if {"fast", "reference"} & sections:
            report["fast"], summaries = bench_fast(setup, methods, repeats, log)
        if "stages" in sections:
            report["stages"] = bench_stages(setup, methods, log)
        if "reference" in sections:
            report["reference"] = bench_reference(setup, ref_methods, report["fast"], summaries, log)
        if "scaling" in sections:
            report["scaling"] = bench_scaling(setup, mode, log)
    if "rss" in sections:
        report["rss"] = bench_rss(args_ns, log)
    if "blas" in sections:
        report["blas"] = bench_blas(args_ns, min(repeats, 3), log)
    if "pipeline" in sections and not args_ns.tiny:
        with threadpool_limits(1):
            report["pipeline"] = bench_pipeline(setup.config, 2, log)
    if "dag" in sections:
        report["dag"] = bench_dag(Path.cwd(), 2, log)
    else:
        report["dag"] = {"ran": False, "error": "not requested (--tiny, --no-dag or --sections)"}
    report["loadavg_end"] = list(os.getloadavg())
    report["total_s"] = time.perf_counter() - t_start
    report["targets"] = evaluate_targets(report)
    write_json(report, args_ns.out)
    return report


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``msgutil bench``."""
    parser.add_argument("--tiny", action="store_true",
                        help="tiny in-memory setting for CI/tests (no DAG; fixed config thresholds)")
    parser.add_argument("--out", default=DEFAULT_OUT, help=f"JSON report (default {DEFAULT_OUT})")
    parser.add_argument("--config", action="append", help=f"config YAML, repeatable (default {DEFAULT_CONFIG})")
    for name in ("field", "gp", "thresholds"):
        parser.add_argument(f"--{name}", help=f"default: <output.dir>/{OUTPUT_FILES[name]}")
    parser.add_argument("--repeats", type=int, help="fast runs per method (default 5; tiny 2)")
    parser.add_argument("--reference-methods", nargs="+", metavar="METHOD",
                        help="methods to run on the slow reference (default: every method)")
    parser.add_argument("--dag", action=argparse.BooleanOptionalAction, default=None,
                        help="time the full default DAG (default: on, off with --tiny)")
    parser.add_argument("--sections", nargs="+", choices=SECTIONS, help="run only these sections (default all)")


def command(args_ns) -> int:
    """Entry point of ``msgutil bench``: run, write JSON, print the summary; always 0 unless it crashes."""
    report = run_bench(args_ns, log=lambda msg: print(msg, flush=True))
    print()
    print(summary_text(report))
    print(f"\nwrote {args_ns.out}")
    return 0
