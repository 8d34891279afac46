"""The pipeline's output stages: Table I, the statistics and claims, the figures, the
replication and study reports and the frontier, each a function of (config or inputs,
output paths) that a Snakemake script calls (see ``msgutil.stages.calibration`` for the others).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from msgutil.jobs import lazy_import

# Each job that calls this module runs one of its stages: the figures' plotting stack and
# the statistics and report modules load when a stage first uses them, so that, e.g., the
# table job does not import matplotlib (a post-cell job's start-up is mostly its imports).
lazy_import(
    "msgutil.reports.plots",
    "msgutil.reports.environments",
    "msgutil.reports.replication",
    "msgutil.reports.study",
    "msgutil.reports.findings",
    "msgutil.reports.claims_map",
    "msgutil.reports.pages",
    "msgutil.reports.results_doc",
    "msgutil.stats.claims",
    "msgutil.stats.inference",
    "msgutil.stats.frontier",
)

import numpy as np  # noqa: E402 - after the lazy modules are registered
import pandas as pd

from msgutil.stats import analysis, claims, controls as control_stats, frontier, inference, paired, second_stage
from msgutil.experiment import cells as experiment
from msgutil.reports import claims_map, environments as environments_report, findings as findings_report, plots
from msgutil.reports import pages, paired as paired_report_md, replication as report, results_doc
from msgutil.reports import study as study_report
from msgutil.config import MATCHED, TEAM_MATCHED
from msgutil.data.field import Field
from msgutil.files import atomic_path, read_json, read_yaml, write_text
from msgutil.stages.calibration import read_utilities
from msgutil.sim.utility import THRESHOLD_NAMES


def example_paths(json_paths) -> dict:
    """{method: list over robots of (B+1, 2) int arrays of cells} from cell summaries."""
    out = {}
    for path in json_paths:
        summary = read_json(path)
        out[summary["method"]] = [np.asarray(p, dtype=int) for p in summary["paths"]]
    return out


def _paper(parquet) -> pd.DataFrame:
    """The paper's methods' rows of a collected Parquet file (``analysis.paper_cells``)."""
    return analysis.paper_cells(pd.read_parquet(parquet))


def table(cells_parquet, out_csv, out_md, out_tex) -> None:
    """Table I from the collected cells (the paper's five methods)."""
    analysis.write_table(analysis.table_one(_paper(cells_parquet)), out_csv, out_md, out_tex)


def stats(cells_parquet, out_json) -> None:
    """The handshake Wilcoxon test from the collected cells."""
    analysis.write_rounded_json(analysis.handshake_wilcoxon(_paper(cells_parquet)), out_json)


CSV_FLOAT_FORMAT = "%.10g"


def _write_csv(frame: pd.DataFrame, path) -> None:
    """``frame`` as a byte-stable CSV (no index, ``CSV_FLOAT_FORMAT``), written atomically."""
    with atomic_path(path) as tmp:
        frame.to_csv(tmp, index=False, float_format=CSV_FLOAT_FORMAT, na_rep="", lineterminator="\n")


TEAM_MATCHED_CLAIMS = ("never_rmse",)  # match_team's target, in Table I's (median) reading


def point_statistics(config: dict, point: str, cells_parquet, steps_parquet, reported_yaml,
                     out_claims_csv, out_table_ci_csv, out_table_ci_md, out_handshake_json,
                     out_controls_csv=None, out_controls_md=None) -> None:
    """One point's claims (``claims.point_claims``), Table I with CIs (CSV, Markdown), the
    handshake over seeds, and the controls table (``inference.controls_table_ci``: the
    controls and users' methods with the same columns and CIs, against Always).

    Config keys: ``mission`` (n_robots, budget) and ``statistics`` (n_resamples, seed, margins).
    """
    every = pd.read_parquet(cells_parquet)
    cells, steps = analysis.paper_cells(every), _paper(steps_parquet)
    mission, statistics = config["mission"], config["statistics"]
    n_resamples, seed = statistics["n_resamples"], statistics["seed"]
    context = {"n_robots": mission["n_robots"], "steps": mission["n_robots"] * mission["budget"]}
    reported = read_yaml(reported_yaml)
    matched = TEAM_MATCHED_CLAIMS if point == TEAM_MATCHED else ()
    _write_csv(claims.point_claims(point, cells, steps, reported, n_resamples, seed, context, matched,
                                   statistics["margins"]), out_claims_csv)
    table_ci = inference.table_one_ci(cells, n_resamples, seed)
    _write_csv(table_ci, out_table_ci_csv)
    write_text(out_table_ci_md, inference.table_ci_markdown(table_ci))
    boot = inference.seed_bootstrap(cells["seed"], n_resamples, seed)
    analysis.write_rounded_json(inference.handshake_over_seeds(cells, boot, seed)[0], out_handshake_json)
    if out_controls_csv is not None:
        controls = inference.controls_table_ci(every, n_resamples, seed)
        _write_csv(controls, out_controls_csv)
        write_text(out_controls_md, inference.table_ci_markdown(controls))


def study(points: list[str], claims_csvs, table_ci_csvs, reported_yaml, match_yaml, team_yaml, readings: dict,
          out_claims_csv, out_md, claims_map_stem, plan_yaml=None) -> None:
    """results/study/claims.csv, results/study.md and the claims map from every point's outputs.

    ``points``, ``claims_csvs`` and ``table_ci_csvs`` are aligned; ``match_yaml``
    (match_environment's choice) and ``team_yaml`` (match_team's) may be None when the study
    has no such point; ``readings`` is {point: its GP model reading's label}; ``plan_yaml``
    the second stage's plan (study.second_stage.plan), or None.
    """
    frame = pd.concat([pd.read_csv(p, keep_default_na=False, na_values=[""]) for p in claims_csvs], ignore_index=True)
    stage = []
    if plan_yaml:
        plan = read_yaml(plan_yaml)
        changed = second_stage.changed_verdicts(plan, dict(tuple(frame.groupby("point", sort=False))), {})
        stage = study_report.second_stage_lines(plan, changed, "claim")
    tables = {point: pd.read_csv(p) for point, p in zip(points, table_ci_csvs)}
    matched = [matched_summary(read_yaml(match_yaml))] if match_yaml else []
    matched += [team_matched_summary(read_yaml(team_yaml))] if team_yaml else []
    reported = read_yaml(reported_yaml)
    _write_csv(frame, out_claims_csv)
    write_text(out_md, study_report.study_markdown(frame, tables, matched, reported, readings, stage))
    claims_map.draw(frame, claims_map_stem)


def figure(name: str, inputs, stem, example: dict | None = None) -> None:
    """Draw figure ``name`` from the rule's inputs (see workflow/rules/figures.smk)."""
    if name in ("tradeoff", "rmse"):
        cells = _paper(inputs.cells)
        (plots.tradeoff if name == "tradeoff" else plots.rmse_boxes)(cells, stem)
    elif name in ("cumulative_load", "transmissions"):
        series = analysis.step_series(_paper(inputs.steps))
        (plots.cumulative_load if name == "cumulative_load" else plots.transmissions_over_time)(series, stem)
    elif name == "example_paths":
        title = f"Example paths, {example['quantile_set']} quantiles, seed {example['seed']}"
        plots.example_paths(Field.load(inputs.field), example_paths(inputs.example), stem, title)
    elif name == "handshake":
        plots.handshake(_paper(inputs.cells), read_json(inputs.stats), stem)
    elif name == "thresholds":
        thresholds = experiment.read_thresholds(inputs.thresholds)
        paper = {name: v for name, v in read_utilities(inputs.utilities).items() if name in THRESHOLD_NAMES}
        plots.threshold_histogram(paper, thresholds, stem)  # the paper's two utilities, not the controls
    elif name == "rulegraph":
        plots.rulegraph(Path(inputs.dot).read_text(), stem)
    else:
        raise ValueError(f"unknown figure {name!r}")


def rulegraph_dot(snakefile, out_dot) -> None:
    """The rule graph of target all (``snakemake --rulegraph``) as DOT, with its edges in
    ``sorted_edges`` order; Snakemake's own messages go to stderr (the job's log)."""
    command = ["snakemake", "--snakefile", str(snakefile), "--rulegraph", "--nolock", "--quiet", "all"]
    done = subprocess.run(command, capture_output=True, text=True)
    sys.stderr.write(done.stderr)
    if done.returncode:
        raise RuntimeError(f"{' '.join(command)} exited with status {done.returncode}")
    write_text(out_dot, sorted_edges(done.stdout))


def sorted_edges(dot_text: str) -> str:
    """DOT text with its edge lines ("a -> b") in numeric (a, b) order, every other line in
    place: Snakemake writes the edges in the order of a set, which changes between runs, and
    its nodes in a stable order."""
    edge = re.compile(r"^\s*(\d+)\s*->\s*(\d+)")
    lines = dot_text.splitlines(keepends=True)
    edges = iter(sorted((line for line in lines if edge.match(line)),
                        key=lambda line: tuple(map(int, edge.match(line).groups()))))
    return "".join(next(edges) if edge.match(line) else line for line in lines)


def replication_report(config: dict, inputs, raster, out_md) -> None:
    """results/replication.md: the paper's numbers beside the regenerated ones."""
    cells = _paper(inputs.cells)
    hyper = read_yaml(inputs.gp)
    thresholds = read_yaml(inputs.thresholds)
    mission = config["mission"]
    context = {
        "field_source": str(raster),
        "n_cells": int(len(cells)),
        "n_robots": mission["n_robots"],
        "steps": mission["n_robots"] * mission["budget"],
        "gp_hyperparameters": {k: hyper[k] for k in ("length_scale_m", "signal_var", "mean", "noise_var")},
        "gp_source": hyper["source"],
        "thresholds": {name: thresholds[name] for name in THRESHOLD_NAMES},
        "thresholds_source": thresholds["source"],
    }
    reported = read_yaml(inputs.reported)
    stats_ = read_json(inputs.stats)
    table_ci = pd.read_csv(inputs.table_ci)
    write_text(out_md, report.build_report(reported, analysis.table_one(cells), stats_, context, table_ci))


def matched_summary(choice: dict) -> dict:
    """What the study report says of the matched point: the choice, its grid and distances."""
    grid = "; ".join(
        f"{name}: Always successful {row['always_successful_mean']:.2f} (distance {row['distance']:.2f})"
        for name, row in choice["candidates"].items()
    )
    return {
        "point": MATCHED,
        "kind": "paper-matched",
        "chosen scene": f"{choice['chosen']} ({choice['scene']})",
        "target (paper's Always successful mean)": choice["target_successful"],
        "candidates": grid,
    }


def team_matched_summary(choice: dict) -> dict:
    """What the study report says of the team-matched point: the choice, its grid and distances."""
    grid = "; ".join(
        f"{name}: Always successful {row['always_successful_mean']:.2f}, Never median RMSE increase "
        f"{row['never_rmse_median_increase_pct']:.2f}% (distance {row['distance']:.3f})"
        for name, row in choice["candidates"].items()
    )
    return {
        "point": TEAM_MATCHED,
        "kind": "team-matched",
        "chosen": f"{choice['chosen']} (scene {choice['scene']}, GP held {choice['gp_fixed']})",
        "targets (paper's Table I)": choice["targets"],
        "distance": choice["distance"],
        "candidates": grid,
    }


def _frontier(config: dict, cells: pd.DataFrame, sweep: dict, thresholds: dict, sweep_steps: dict | None):
    """(table, draws) of ``frontier.frontier_rows`` from loaded frames and thresholds.yaml paths."""
    stats_ = config["statistics"]
    return frontier.frontier_rows(
        cells, sweep, {pct: experiment.read_thresholds(path) for pct, path in thresholds.items()},
        stats_["n_resamples"], stats_["seed"],
        {pct: read_yaml(path).get("percentile_of", {}) for pct, path in thresholds.items()}, sweep_steps)


def _first_seeds(frame: pd.DataFrame, n_seeds: int) -> pd.DataFrame:
    """The rows of ``frame`` (cells or steps) of seeds below ``n_seeds``."""
    return frame[frame["seed"] < n_seeds]


def frontier_table(config: dict, point_cells, sweep_cells: dict, thresholds: dict, out_csv,
                   point: str | None = None, out_comparisons_csv=None, out_claims_csv=None,
                   sweep_steps: dict | None = None, out_paired: dict | None = None) -> None:
    """The frontier table from the point's cells and {percentile: collected cells / thresholds.yaml}
    (percentile None: the dense control settings), with {percentile: collected steps} the
    load of infinite-utility messages of each row, every utility x control x reading
    comparison at equal load (``controls.comparisons``) and the point's frontier claims
    ("beats distance-only at equal load", ``controls.frontier_claims``) beside it; with
    ``out_paired`` {"comparisons", "loads", "below_always", "first_stage": CSV path} the same
    comparisons by the paired rule, per comparison and per load, every curve's points against
    Always (``msgutil.stats.paired``), and the paired comparisons of the first stage's seeds
    alone (those below ``study.seeds``), which the plan of the second stage reads."""
    cells = pd.read_parquet(point_cells)
    sweep = {pct: pd.read_parquet(path) for pct, path in sweep_cells.items()}
    steps = None if sweep_steps is None else {pct: pd.read_parquet(path) for pct, path in sweep_steps.items()}
    table, draws = _frontier(config, cells, sweep, thresholds, steps)
    _write_csv(table, out_csv)
    if out_comparisons_csv is None:
        return
    margin = config["statistics"]["margins"]["rmse_pct"]
    found = control_stats.comparisons(table, margin, int(cells["seed"].nunique()))
    _write_csv(found, out_comparisons_csv)
    _write_csv(control_stats.frontier_claims(point, found), out_claims_csv)
    if out_paired is None:
        return
    summaries, per_load = paired.comparisons(table, draws, found, margin)
    _write_csv(summaries, out_paired["comparisons"])
    _write_csv(per_load, out_paired["loads"])
    below = [paired.below_always(table, draws, e) for e in control_stats.readings(table)]
    _write_csv(pd.concat(below, ignore_index=True), out_paired["below_always"])
    first = config["study"]["seeds"]
    if cells["seed"].max() >= first:
        first_cells = _first_seeds(cells, first)
        table, draws = _frontier(config, first_cells, {p: _first_seeds(f, first) for p, f in sweep.items()},
                                 thresholds, None if steps is None else
                                 {p: _first_seeds(f, first) for p, f in steps.items()})
        found = control_stats.comparisons(table, margin, int(first_cells["seed"].nunique()))
        summaries = paired.comparisons(table, draws, found, margin)[0]
    _write_csv(summaries, out_paired["first_stage"])


def frontier_title(point: str, comparisons_csv) -> str:
    """A frontier figure's title: its point and its seeds (frontier_comparisons.csv's n_seeds)."""
    seeds = pd.read_csv(comparisons_csv)["n_seeds"].dropna().astype(int).unique()
    return f"Load-accuracy frontier at {point}, {', '.join(map(str, seeds))} seeds"


def frontier_figure(table_csv, stem, point: str, comparisons_csv) -> None:
    """Attempted load against RMSE change, one line per method with its 95% bands, titled
    with the point and its seeds."""
    plots.frontier(pd.read_csv(table_csv), stem, frontier_title(point, comparisons_csv))


def _paired_frames(points: dict) -> dict:
    """{point: (frontier_paired, frontier_below_always frames)} from {point: (their CSVs)}."""
    return {point: tuple(pd.read_csv(p, keep_default_na=False, na_values=[""]) for p in csvs)
            for point, csvs in points.items()}


def environments(names: dict, tables_ci: list, claims_csvs: list, frontier_csvs: dict, reported_yaml,
                 max_load: float, out_md, plan_yaml=None, paired_csvs: dict | None = None) -> None:
    """results/environments.md from each environment's point files.

    ``names`` {point: title}, aligned with ``tables_ci`` and ``claims_csvs``;
    ``frontier_csvs`` {point: (frontier.csv, frontier_comparisons.csv, frontier_claims.csv,
    frontier.png)} for the points that have a frontier; ``plan_yaml`` the second stage's
    plan (study.second_stage.plan), or None; ``paired_csvs`` {point: (frontier_paired.csv,
    frontier_below_always.csv)} of the frontier points whose per-seed data is published.
    """
    def frontier_files(point):
        if point not in frontier_csvs:
            return {"frontier": None, "comparisons": None, "frontier_claims": None, "figure": None}
        *csvs, figure = frontier_csvs[point]
        table, found, claims_csv = (pd.read_csv(p, keep_default_na=False, na_values=[""]) for p in csvs)
        return {"frontier": table, "comparisons": found, "frontier_claims": claims_csv,
                "figure": Path(os.path.relpath(figure, Path(out_md).parent)).as_posix()}

    envs = {
        title: {
            "point": point,
            "table_ci": pd.read_csv(table_ci),
            "claims": pd.read_csv(claims_csv),
            **frontier_files(point),
        }
        for (point, title), table_ci, claims_csv in zip(names.items(), tables_ci, claims_csvs, strict=True)
    }
    paired_found = _paired_frames(paired_csvs or {})
    stage = []
    if plan_yaml:
        plan = read_yaml(plan_yaml)
        found = _plan_frontier_frames(plan, paired_found, {
            env["point"]: env["comparisons"] for env in envs.values() if env["comparisons"] is not None})
        stage = study_report.second_stage_lines(plan, second_stage.changed_verdicts(plan, {}, found), "frontier")
    write_text(out_md, environments_report.environments_markdown(envs, read_yaml(reported_yaml), max_load, stage,
                                                                 paired_found))


def _plan_frontier_frames(plan: dict, paired_found: dict, comparisons: dict) -> dict:
    """{point: the frame a plan's frontier verdicts are judged against}: the frontier_paired
    frames of ``paired_found`` for a plan on paired widths, else the overlap rule's
    ``comparisons`` (``second_stage.FRONTIER_WIDTHS``)."""
    if plan.get("frontier_widths") == "paired":
        return {point: frames[0] for point, frames in paired_found.items()}
    return comparisons


def paired_report(points: dict, max_load: float, out_md) -> None:
    """results/paired.md (``msgutil.reports.paired``): ``points`` {point: (frontier_paired.csv,
    frontier_below_always.csv)} in report order."""
    write_text(out_md, paired_report_md.paired_markdown(_paired_frames(points), max_load))


def report_page(md_path, out_html, title: str) -> None:
    """A Markdown report as an HTML page of the Snakemake report (``msgutil.reports.pages``);
    ``title`` heads a report that has no heading of its own."""
    write_text(out_html, pages.html_page(Path(md_path).read_text(), title))


def findings(config: dict, reported_yaml="paper/reported.yaml") -> dict[str, dict[str, str]]:
    """The generated blocks of the user docs, {document: {block name: Markdown}}, from the
    committed results of ``config``: the README's findings (``msgutil.reports.findings``) and
    docs/results.md's numbers (``msgutil.reports.results_doc``) and what docs/data.md says is published."""
    out, study_dir = Path(config["output"]["dir"]), Path(config["study"]["dir"])
    fitted = re.search(r'"length_scale_m": ([0-9.eE+-]+)', (out / "replication.md").read_text())
    if fitted is None:
        raise ValueError(f"{out / 'replication.md'}: no fitted GP length scale (length_scale_m)")
    comparisons = {p: pd.read_csv(study_dir / p / "stats" / "frontier_comparisons.csv")
                   for p in config["frontier"]["points"]}
    study_claims = pd.read_csv(study_dir / "claims.csv")
    table = pd.read_csv(out / "tables" / "comms.csv")
    wilcoxon, reported = read_json(out / "stats" / "handshake_wilcoxon.json"), read_yaml(reported_yaml)
    plan = config["study"]["second_stage"]["plan"]
    paired_found = _paired_frames({
        p: [study_dir / p / "stats" / name for name in ("frontier_paired.csv", "frontier_below_always.csv")]
        for p in published_frontier_points(config)})
    readme = findings_report.findings_markdown(study_claims, table, wilcoxon, reported, comparisons,
                                               float(fitted.group(1)), paired_found)
    results = {
        "table-one": results_doc.table_one((out / "tables" / "comms.md").read_text(), table, wilcoxon, reported),
        "study-verdicts": results_doc.study_table(study_claims),
        "margins": results_doc.margins(study_claims),
        "frontier": results_doc.frontier(comparisons),
    }
    if plan:
        ran = read_yaml(plan)
        results["second-stage"] = results_doc.second_stage(
            ran, read_yaml(Path(plan).parent / "second_stage.yaml"), study_claims,
            _plan_frontier_frames(ran, paired_found, comparisons))
    return {"README.md": {"findings": readme}, "docs/results.md": results,
            "docs/data.md": {"published": published_text(study_dir)}}


def published_frontier_points(config: dict) -> list[str]:
    """The frontier points of ``config`` whose point root and every frontier root are in the
    published data's manifest (the points the paired report covers, as the workflow's
    PUBLISHED_FRONTIERS), in frontier.points order."""
    from msgutil.config import frontier_roots, study_points  # noqa: PLC0415
    from msgutil.experiment import published  # noqa: PLC0415

    manifest = published.read_manifest(Path(config["study"]["dir"]) / published.MANIFEST)
    points = study_points(config)
    roots = frontier_roots(config, points)
    return [name for name in config["frontier"]["points"]
            if points[name]["output"]["dir"] in manifest
            and all(r in manifest for r, (p, _, _) in roots.items() if p == points[name]["output"]["dir"])]


def published_text(study_dir: Path) -> str:
    """What is published today (docs/data.md): the roots of the manifest, their cells, steps and
    size on disk."""
    from msgutil.experiment import published  # noqa: PLC0415

    manifest = published.read_manifest(study_dir / published.MANIFEST)
    if not manifest:
        return "No root is published yet.\n"
    size = sum(Path(published.table_path(root, table)).stat().st_size for root in manifest for table in published.TABLES)
    inside = [Path(root).relative_to(study_dir).parts for root in manifest]
    points = [parts[0] for parts in inside if len(parts) == 1]
    frontiers = sum("frontier" in parts for parts in inside)
    candidates = {}
    for parts in inside:
        if len(parts) == 2 and "frontier" not in parts:
            candidates[parts[0]] = candidates.get(parts[0], 0) + 1
    also = "".join(f", the {n} `{rule}` candidates" for rule, n in candidates.items())
    return (f"Published today: {len(manifest)} roots, the study points "
            f"{', '.join(f'`{name}`' for name in points)}, {frontiers} of their frontier roots{also}; "
            f"{sum(e['cells']['rows'] for e in manifest.values()):,} cells and "
            f"{sum(e['steps']['rows'] for e in manifest.values()):,} steps in {size / 1e6:.1f} MB.\n")
