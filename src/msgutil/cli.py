"""Command line: ``msgutil simulate`` runs one cell; ``msgutil plan-seeds`` writes the second
stage's seeds per point; ``msgutil publish`` publishes output roots' per-seed data;
``msgutil bench`` times the simulator."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from threadpoolctl import threadpool_limits

from msgutil import config as config_mod
from msgutil.experiment import cells as experiment
from msgutil.data.field import Field
from msgutil.config import DEFAULT_CONFIG, OUTPUT_FILES, output_path
from msgutil.sim.controls import random_probability
from msgutil.sim.probe import check_methods
from msgutil.sim.utility import get_utility, threshold_for


def _hyper(args, config):
    path = args.gp or output_path(config, "gp")
    if Path(path).exists():
        return experiment.read_hyper(path)
    if config["gp"]["source"] == "fixed":
        return experiment.hyper_from_config(config)
    raise SystemExit(f"error: {path} not found; run `snakemake --cores 2 {path}` or set gp.source: fixed")


def _threshold(args, config):
    custom = config["experiment"]["custom_methods"]
    if args.threshold is not None:
        return args.threshold
    if args.method in ("always", "never") or random_probability(args.method) is not None:
        return threshold_for(args.method, {})
    path = args.thresholds or output_path(config, "thresholds")
    if Path(path).exists():
        return threshold_for(args.method, experiment.read_thresholds(path, args.quantiles), custom)
    if config["thresholds"]["source"] == "fixed":
        return threshold_for(args.method, config["thresholds"], custom)
    raise SystemExit(
        f"error: {path} not found; run `snakemake --cores 2 {path}`, "
        "pass --threshold, or set thresholds.source: fixed"
    )


def simulate(args) -> int:
    """Run one cell and write <out>/<stem>.json and .steps.csv."""
    config = config_mod.load(*(args.config or [DEFAULT_CONFIG]))
    check_methods(config)  # a ConfigError is main's "error: ..."
    sets = config["experiment"]["quantile_sets"]
    if args.quantiles not in sets:
        raise SystemExit(f"error: unknown quantile set {args.quantiles!r}; valid: {', '.join(sets)}")
    try:
        get_utility(args.method, config["experiment"]["custom_methods"])
    except ValueError as err:
        raise SystemExit(f"error: {err}") from None
    cell = experiment.Cell(args.method, args.quantiles, args.seed, args.handshake)
    with threadpool_limits(config["compute"]["blas_threads"]):
        result = experiment.run_mission_for(
            config, Field.load(args.field or output_path(config, "field")), _hyper(args, config),
            _threshold(args, config), cell
        )
    out = Path(args.out)
    name = cell.stem.replace("/", "_")
    experiment.write_cell(result, out / f"{name}.json", out / f"{name}.steps.csv")
    if args.json:
        print(json.dumps(result.summary, sort_keys=True))
    return 0


def plan_seeds(args) -> int:
    """Write the second stage's plan (``msgutil.stats.second_stage``) from the first stage of
    every study point: its claims (where the committed claims are a second stage's, the claim
    estimands the running plan recorded) and the paired comparisons of the first stage's seeds
    at every frontier point (frontier_paired_first_stage.csv); a point keeps the seeds the
    running plan gave it where the rule asks for fewer."""
    import pandas as pd  # noqa: PLC0415 - `simulate` needs no pandas
    import yaml  # noqa: PLC0415

    from msgutil.stats import second_stage  # noqa: PLC0415

    config = config_mod.load(*(args.config or [DEFAULT_CONFIG]))
    study, first = config["study"], config["study"]["seeds"]
    running = study["second_stage"]["plan"]
    earlier = yaml.safe_load(Path(running).read_text()) if running else {"estimands": []}
    recorded = second_stage.recorded_claims(earlier)

    def frame(name, file):
        path = Path(study["dir"]) / name / "stats" / file
        if not path.exists():
            raise SystemExit(f"error: {path} not found; run `snakemake --cores 2 study frontier` first")
        return pd.read_csv(path)

    def first_stage(name, claims):
        if set(claims["n_seeds"].dropna().astype(int)) == {first}:
            return claims
        if name not in recorded:
            raise SystemExit(f"error: the claims of {name} are not from study.seeds = {first} first-stage seeds, "
                             f"and the running plan (study.second_stage.plan) records none of its first stage")
        return None

    claims = {name: first_stage(name, frame(name, "claims.csv")) for name in config_mod.study_points(config)}
    paired = {name: frame(name, "frontier_paired_first_stage.csv") for name in config["frontier"]["points"]}
    wrong = {n: sorted(set(f["n_seeds"].astype(int))) for n, f in paired.items() if set(f["n_seeds"]) - {first}}
    if wrong:
        raise SystemExit(f"error: first-stage paired comparisons not from study.seeds = {first} seeds: {wrong}")
    plan = second_stage.plan(claims, paired, first, study["second_stage"]["cap"], recorded,
                             {key: earlier.get(key, {}) for key in ("points", "frontier")})
    if args.points:
        try:
            plan = second_stage.restrict(plan, args.points)
        except ValueError as err:
            raise SystemExit(f"error: --points: {err}") from None
    only = f"# Only at {', '.join(args.points)}; every other point keeps study.seeds.\n" if args.points else ""
    header = (f"# The second stage of seeds, written by `msgutil plan-seeds` from the first stage's CI widths\n"
              f"# under {study['dir']} (docs/interpretations.md, \"Second stage of seeds\" and \"The plan on paired\n"
              f"# widths\"); it runs where study.second_stage.plan names this file.\n{only}")
    Path(args.out).write_text(header + yaml.safe_dump(plan, sort_keys=False, allow_unicode=True))
    print(f"wrote {args.out}: seeds per point {plan['points']}")
    return 0


def findings(args) -> int:
    """Write the generated blocks of README.md, docs/results.md and docs/data.md from the committed results
    (``msgutil.stages.outputs.findings``), or with --check report whether they are current."""
    from msgutil.reports.findings import block_of, replace_block  # noqa: PLC0415
    from msgutil.stages import outputs  # noqa: PLC0415

    stale = []
    for doc, blocks in outputs.findings(config_mod.load(*(args.config or [DEFAULT_CONFIG]))).items():
        path = Path(args.root) / doc
        text = path.read_text()
        stale += [f"{doc}: {name}" for name, block in blocks.items() if block_of(text, name) != block]
        try:
            for name, block in blocks.items():
                text = replace_block(text, name, block)
        except ValueError as err:
            raise SystemExit(f"error: {path}: {err}") from None
        if not args.check:
            path.write_text(text)
    if args.check and stale:
        print("not what the committed results give (run `msgutil findings`): " + "; ".join(stale))
        return 1
    print("the generated blocks are current" if args.check else "wrote the generated blocks")
    return 0


def publish(args) -> int:
    """Publish the collected tables of finished output roots (``msgutil.experiment.published``)."""
    from msgutil.experiment import published  # noqa: PLC0415 - `simulate` needs no pandas

    config = config_mod.load(*(args.config or [DEFAULT_CONFIG]))
    manifest = Path(config["study"]["dir"]) / published.MANIFEST
    for root in args.roots:
        try:
            entry = published.publish(manifest, root.rstrip("/"))
        except published.PublishedDataError as err:
            raise SystemExit(f"error: {err}") from None
        print(f"published {root}: {len(entry['seeds'])} seeds, {entry['cells']['rows']} cells, "
              f"{entry['steps']['rows']} steps")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="msgutil", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sim = sub.add_parser("simulate", help="run one method x quantile set x seed cell")
    sim.add_argument("--config", action="append", help=f"config YAML, repeatable (default {DEFAULT_CONFIG})")
    sim.add_argument("--method", required=True,
                     help="a paper method, distance, random_p<100 p> or a name of experiment.custom_methods")
    sim.add_argument("--quantiles", required=True, help="name of a quantile set in experiment.quantile_sets")
    sim.add_argument("--seed", type=int, required=True)
    sim.add_argument("--handshake", action="store_true", help="oracle handshake")
    sim.add_argument("--threshold", type=float, help="message threshold T (default: calibrated)")
    for name in ("field", "gp", "thresholds"):
        sim.add_argument(f"--{name}", help=f"default: <output.dir>/{OUTPUT_FILES[name]}")
    sim.add_argument("--out", default="results/cli")
    sim.add_argument("--json", action="store_true", help="print the summary as JSON")
    sim.set_defaults(func=simulate)
    from msgutil import bench as bench_mod  # noqa: PLC0415 - keeps the bench code out of `simulate`

    plan = sub.add_parser("plan-seeds", help="the second stage's seeds per point, from the first stage's spread")
    plan.add_argument("--config", action="append", help=f"config YAML, repeatable (default {DEFAULT_CONFIG})")
    plan.add_argument("--points", nargs="+", metavar="POINT",
                      help="run the plan at these study points only (the others keep study.seeds)")
    plan.add_argument("--out", default="config/second_stage.yaml")
    plan.set_defaults(func=plan_seeds)

    found = sub.add_parser("findings", help="write the numbers of README.md, docs/results.md and docs/data.md from the committed results")
    found.add_argument("--config", action="append", help=f"config YAML, repeatable (default {DEFAULT_CONFIG})")
    found.add_argument("--root", default=".", help="the directory of README.md and docs/ (default: .)")
    found.add_argument("--check", action="store_true", help="exit 1 if a generated block is not current")
    found.set_defaults(func=findings)

    pub = sub.add_parser("publish", help="publish output roots' collected per-seed data (docs/data.md)")
    pub.add_argument("--config", action="append", help=f"config YAML, repeatable (default {DEFAULT_CONFIG})")
    pub.add_argument("roots", nargs="+", metavar="ROOT", help="output roots of a finished run, e.g. results/study/default")
    pub.set_defaults(func=publish)

    bench = sub.add_parser("bench", help="time the simulator; writes results/bench/bench.json and a summary")
    bench_mod.add_arguments(bench)
    bench.set_defaults(func=bench_mod.command)
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except config_mod.ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
