# Configuration and roots: validation, the output roots and the config keys each rule
# reads (RULE_KEYS, params_for). Names are in names.smk, paths and cells in paths.smk.
# Stages: none (configuration, read by every rule file).
#
# All rules write under an output root: the default replication's output.dir
# (`results`) or a study point's directory (`results/study/<point>`). The wildcard
# {root} names it, ROOTS maps it to that root's validated configuration, and each
# rule receives the config values it uses through params (so changing a value
# reruns exactly the rules that read it).
import functools
import os
import re
import sys

from snakemake.exceptions import WorkflowError

from msgutil.config import (
    ConfigError,
    deep_merge,
    MATCHED,
    TEAM_MATCHED,
    frontier_roots,
    match_candidates,
    match_grid,
    match_team_candidates,
    match_team_grid,
    model_reading,
    study_points,
    subset,
    validate,
)
from msgutil.sim.controls import source_hash
from msgutil.sim.probe import check_methods

# Files the workflow ships (paper/reported.yaml, the Jasper Ridge scene in data/, the
# second stage's plan in config/) are read from the workflow's own repository, so that it
# also runs as a Snakemake module from another directory. A relative path that exists
# from the working directory is used as given, so a run from the repository root reads
# the same paths as before, and a user's own raster stays relative to the user's
# directory (config/README.md, "Paths").
WORKFLOW_ROOT = os.path.dirname(os.path.dirname(workflow.current_basedir))
SHIPPED_DIRS = ("config", "data", "paper")


def shipped(path):
    """``path``, or for a relative path under SHIPPED_DIRS that does not exist from the
    working directory, the workflow's own copy (relative to the working directory)."""
    if (
        os.path.isabs(path)
        or os.path.exists(path)
        or path.split("/")[0] not in SHIPPED_DIRS
    ):
        return path
    own = os.path.join(WORKFLOW_ROOT, path)
    return os.path.relpath(own) if os.path.exists(own) else path


try:
    _validated = validate(config)
    _stage = _validated["study"]["second_stage"]
    _stage["plan"] = _stage["plan"] and shipped(_stage["plan"])
    POINTS = study_points(_validated)
    CANDIDATES = match_candidates(_validated)
    TEAM_CANDIDATES = match_team_candidates(_validated)
    FRONTIERS = frontier_roots(_validated, POINTS)
except ConfigError as err:
    raise WorkflowError(f"invalid configuration: {err}")
config.clear()
config.update(_validated)

# One BLAS thread per job: two jobs with two threads each on two cores are
# many times slower than one thread per job (docs/performance.md).
BLAS_THREADS = config["compute"]["blas_threads"]
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = str(BLAS_THREADS)

ENV = "../envs/msgutil.yaml"

REPORTED = shipped("paper/reported.yaml")
RESULTS = config["output"]["dir"]
STUDY_DIR = config["study"]["dir"]
ROOTS = {RESULTS: config}
ROOTS |= {cfg["output"]["dir"]: cfg for cfg in POINTS.values()}
ROOTS |= {cfg["output"]["dir"]: cfg for cfg in CANDIDATES.values()}
ROOTS |= {cfg["output"]["dir"]: cfg for cfg in TEAM_CANDIDATES.values()}
ROOTS |= {root: cfg for root, (_, _, cfg) in FRONTIERS.items()}
STUDY_ROOTS = [cfg["output"]["dir"] for cfg in POINTS.values()]
CANDIDATE_ROOTS = {name: cfg["output"]["dir"] for name, cfg in CANDIDATES.items()}
MATCHED_ROOT = f"{STUDY_DIR}/{MATCHED}"
MATCH_CHOICE = f"{STUDY_DIR}/match/choice.yaml"
TEAM_CANDIDATE_ROOTS = {
    name: cfg["output"]["dir"] for name, cfg in TEAM_CANDIDATES.items()
}
TEAM_MATCHED_ROOT = f"{STUDY_DIR}/{TEAM_MATCHED}"
TEAM_CHOICE = f"{STUDY_DIR}/match_team/choice.yaml"

# Users' methods are tried on a short synthetic mission now, before any job (msgutil.sim.probe).
try:
    check_methods(*ROOTS.values())
except ConfigError as err:
    raise WorkflowError(f"invalid configuration: {err}")


def _command_line():
    """The parsed command line of the `snakemake` process that is parsing this workflow,
    or None (the Python API, a job of a cluster run, or a Snakemake other than 9's CLI).
    """
    frame = sys._getframe()
    while frame is not None:
        code = frame.f_code
        if code.co_name == "args_to_api" and code.co_filename.endswith(
            os.path.join("snakemake", "cli.py")
        ):
            return frame.f_locals.get("args")
        frame = frame.f_back
    return None


# Options under which Snakemake reads rules other than the targets' (every rule, or rules
# by name): with any of them set, every root's rules are generated.
_ALL_RULES_OPTIONS = (
    "target_jobs",
    "lint",
    "list_rules",
    "list_target_rules",
    "print_compilation",
    "forcerun",
    "until",
    "omit_from",
    "allowed_rules",
    "batch",
    "cleanup_metadata",
    "delete_all_output",
    "delete_temp_output",
)


def _default_target_only():
    """True when this `snakemake` command builds only the default target `all` (no targets
    or just `all`, none of _ALL_RULES_OPTIONS, this workflow not used as a module): its DAG
    reads the default replication's cells and no other root's."""
    args = _command_line()
    if args is None or not workflow.is_main_process:
        return False
    # Used as a module, the including workflow's targets may need any root.
    if not workflow.modifier.is_main_snakefile():
        return False
    if not set(args.targets or ()) <= {"all"}:
        return False
    return not any(getattr(args, name, True) for name in _ALL_RULES_OPTIONS)


# The roots whose per-batch cell rules (simulate.smk) are generated: every root, except
# for the default target alone, which needs only the default replication's. Generating
# the ~270 batch rules of the study, candidate and frontier roots was most of a no-op dry
# run's time; their rules, when generated, are the same as before.
CELL_RULE_ROOTS = [RESULTS] if _default_target_only() else list(ROOTS)


def alternation(roots):
    """A wildcard constraint matching exactly the given roots (longest first); none if empty."""
    return (
        "|".join(re.escape(r) for r in sorted(roots, key=len, reverse=True)) or "(?!)"
    )


# {root} matches exactly the known roots (longest first, so "results/study/x" is
# never read as root "results" plus a path).
ROOT_PATTERN = alternation(ROOTS)
# the frontier's controls roots, whose thresholds have a rule of their own
FRONTIER_CONTROLS = [r for r, (_, pct, _) in FRONTIERS.items() if pct is None]

# The config keys each rule reads (dotted paths); see msgutil.config.subset.
RULE_KEYS = {
    "scene": ["scene"],
    "field": ["field", "mission.n_robots"],
    "fit_gp": ["gp", "sensor", "experiment.calibration_seeds"],
    "calibrate": [
        "mission",
        "network",
        "sensor",
        "thresholds",
        "experiment.quantile_sets",
        "experiment.calibration_seeds",
        "experiment.controls",
        "experiment.custom_methods",
    ],
    "simulate": ["mission", "network", "sensor"],
    "point_statistics": ["statistics", "mission.n_robots", "mission.budget"],
    "frontier_table": ["statistics", "study.seeds"],
    "replication_report": ["mission.n_robots", "mission.budget"],
}


# The rules that read planner.reads_values (besides their RULE_KEYS; ``with_planner``).
PLANNER_RULES = ("calibrate", "simulate")


def params_for(rule_name):
    """A params function: the keys RULE_KEYS[rule_name] of the job's root configuration
    (plus its planner section for PLANNER_RULES, ``with_planner``)."""

    def params(wildcards):
        cfg = ROOTS[wildcards.root]
        keys = subset(cfg, RULE_KEYS[rule_name])
        return with_sources(
            with_planner(keys, cfg) if rule_name in PLANNER_RULES else keys
        )

    return params


def with_planner(params, cfg):
    """A rule's config params plus cfg's planner section where planning reads values
    (planner.reads_values true); with the default the params are returned unchanged, so
    the runs made before the key existed plan the same jobs (msgutil.sim.mission.MissionSpec
    reads the missing section as the default)."""
    if not cfg["planner"]["reads_values"]:
        return params
    return params | {"planner": dict(cfg["planner"])}


_source_hash = functools.cache(source_hash)


def with_sources(params):
    """A rule's config params plus, when they name users' methods, the hash of each one's
    source (experiment.custom_method_sources; msgutil.sim.controls.source_hash), so that
    an edit of a method's module reruns the rules that call it. Params that name no
    user's method are returned unchanged (the paper's runs plan the same jobs)."""
    custom = params.get("experiment", {}).get("custom_methods")
    if not custom:
        return params
    sources = {name: _source_hash(spec) for name, spec in custom.items()}
    return deep_merge(params, {"experiment": {"custom_method_sources": sources}})
