# Paths and cells: each root's cell sources, batches and cell paths, the raster a field
# stage reads, and the output paths of the default replication and the study. Needs
# config.smk.
# Stages: none (paths, read by the rule files).
import os
import sys

from msgutil.config import ConfigError, output_path, raster_path
from msgutil.experiment.published import (
    MANIFEST,
    PublishedDataError,
    TABLES as PUBLISHED_TABLES,
    config_hash,
    published_seeds,
    table_path,
    unpublished,
)
from msgutil.experiment.cells import (
    batches,
    budget_batch_sizes,
    cells,
    control_methods,
    stage_groups,
)


def cell_sources(root):
    """(field, gp, thresholds) a root's cells read: its own, or for a frontier root its
    point's field and GP and the thresholds at its percentile."""
    if root in FRONTIERS:
        point = FRONTIERS[root][0]
        return (
            f"{point}/field/field.npz",
            f"{point}/calibration/gp.yaml",
            f"{root}/thresholds.yaml",
        )
    return tuple(
        f"{root}/{path}"
        for path in (
            "field/field.npz",
            "calibration/gp.yaml",
            "calibration/thresholds.yaml",
        )
    )


def frontier_of(point):
    """The frontier roots of a point, in percentile order, then its controls root."""
    return [root for root, (p, _, _) in FRONTIERS.items() if p == point]


def frontier_settings(root):
    """The dense control settings (method names) of a frontier controls root."""
    cfg = ROOTS[root]
    return cfg["experiment"]["methods"] + control_methods(cfg)


def raster_of(wildcards):
    """The raster a root's field stage reads: field.raster (a shipped file from the
    workflow's own location, see shipped), or that root's synthetic scene."""
    cfg = ROOTS[wildcards.root]
    return (
        shipped(cfg["field"]["raster"]) if cfg["field"]["raster"] else raster_path(cfg)
    )


def scene_choice(wildcards):
    """The matched points' scene settings come from match_environment or match_team; other
    scenes from config."""
    return {MATCHED_ROOT: [MATCH_CHOICE], TEAM_MATCHED_ROOT: [TEAM_CHOICE]}.get(
        wildcards.root, []
    )


def gp_choice(wildcards):
    """The team-matched point's GP length scale comes from match_team; other roots' from config."""
    return [TEAM_CHOICE] if wildcards.root == TEAM_MATCHED_ROOT else []


PUBLISHED_MANIFEST = f"{STUDY_DIR}/{MANIFEST}"


def method_sources(root):
    """{user's method: its source hash} of a root's configuration."""
    methods = ROOTS[root]["experiment"]["custom_methods"]
    return {name: _source_hash(spec) for name, spec in methods.items()}


def root_config_hash(root):
    """The hash of a root's configuration that its published data records (config_hash)."""
    return config_hash(ROOTS[root], method_sources(root))


def published():
    """({root: its published seeds}, {root: why its data is for another configuration})
    (msgutil.experiment.published) of the output roots but the default replication's; both
    {} with compute.use_published false. A listed file that is missing, truncated or edited
    fails here, before any job; a root made with another configuration is simulated (a
    warning names it) and the target reanalysis refuses it."""
    if not config["compute"]["use_published"]:
        return {}, {}
    roots = {
        root: (ROOTS[root], method_sources(root)) for root in ROOTS if root != RESULTS
    }
    try:
        return published_seeds(PUBLISHED_MANIFEST, roots)
    except PublishedDataError as err:
        raise WorkflowError(f"published data: {err}")


PUBLISHED, STALE_PUBLISHED = published()
if STALE_PUBLISHED:
    print(
        f"published data of {len(STALE_PUBLISHED)} roots was made with another configuration, "
        f"so their cells are simulated (target reanalysis refuses them), for example "
        f"{next(iter(STALE_PUBLISHED.values()))}",
        file=sys.stderr,
    )
# The roots whose calibration a job makes: a published root's calibration files are published
# data (msgutil.experiment.published.CALIBRATION), read as committed, so no job refits its GP,
# reruns its calibration runs or recomputes its frontier thresholds.
CALIBRATED = [root for root in ROOTS if root not in PUBLISHED]
CALIBRATED_ROOTS = alternation(CALIBRATED)
CALIBRATED_CONTROL_ROOTS = alternation(set(FRONTIER_CONTROLS) & set(CALIBRATED))
# each root's configuration with the seeds it simulates: all but its published ones
SIMULATED = {
    root: unpublished(cfg, PUBLISHED[root]) if root in PUBLISHED else cfg
    for root, cfg in ROOTS.items()
}


def published_tables(wildcards):
    """A root's published cells and steps tables, [] if it has none."""
    if wildcards.root not in PUBLISHED:
        return []
    return [table_path(wildcards.root, table) for table in PUBLISHED_TABLES]


def cell_paths(root, suffix):
    """Every cell output a root simulates, in cells() order, whatever the batches (so the
    collected tables do not depend on them), e.g. suffix '.json' -> [root/cells/<stem>.json,
    ...]; a root's published seeds have none."""
    return [f"{root}/cells/{c.stem}{suffix}" for c in cells(SIMULATED[root])]


def batch_config(root, batch):
    """The config keys a batch of cells reads: the mission, its cells' quantile sets and
    users' methods (with their sources' hashes, ``with_sources``), and the planner section
    where planning reads values (``with_planner``)."""
    cfg = ROOTS[root]
    sets = sorted({cell.quantile_set for cell in batch})
    custom = sorted(
        {c.method for c in batch} & set(cfg["experiment"]["custom_methods"])
    )
    return with_sources(
        with_planner(
            subset(
                cfg,
                RULE_KEYS["simulate"]
                + [f"experiment.quantile_sets.{q}" for q in sets]
                + [f"experiment.custom_methods.{m}" for m in custom],
            ),
            cfg,
        )
    )


def budget_other_jobs():
    """The jobs of the targets study and frontier, together, that run as cluster jobs
    besides the cell batches (the local rules, workflow/Snakefile, run where Snakemake
    runs): for each study point and match candidate not published its fit_gp and
    calibrate; for each study point its point_statistics; for each frontier point its
    frontier_table; study_summary, and match_team where it has candidates.
    """
    calibrated = [
        root for root in CALIBRATED if root != RESULTS and root not in FRONTIERS
    ]
    return (
        2 * len(calibrated)
        + len(STUDY_ROOTS)
        + len(FRONTIER_POINTS)
        + 1
        + bool(TEAM_CANDIDATE_ROOTS)
    )


def batch_sizes():
    """{root: simulated cells per batch} for the output roots of study and frontier under
    compute.job_budget (msgutil.experiment.cells.budget_batch_sizes), {} without one: the
    default replication's batches, and every root's without a budget, follow
    compute.cells_per_batch."""
    budget = config["compute"]["job_budget"]
    if budget is None:
        return {}
    roots = {
        root: (
            [len(stage) for stage in stage_groups(cfg)],
            cfg["compute"]["cells_per_batch"],
        )
        for root, cfg in SIMULATED.items()
        if root != RESULTS
    }
    try:
        return budget_batch_sizes(roots, budget, budget_other_jobs())
    except ConfigError as err:
        raise WorkflowError(f"invalid configuration: {err}")


BATCH_SIZES = batch_sizes()
BATCHES = {root: batches(cfg, BATCH_SIZES.get(root)) for root, cfg in SIMULATED.items()}


def batch_runtime(root):
    """The wall-time limit in minutes of a root's cell jobs: 30 for each 500 simulated cells
    its batches may hold (100 default cells take 20 to 60 s on one core), so that the larger
    batches of a job budget are not stopped by the cluster."""
    size = BATCH_SIZES.get(root, ROOTS[root]["compute"]["cells_per_batch"])
    return 30 * -(-size // 500)


FIELD = output_path(config, "field")
FIELD_PNG = f"{RESULTS}/field/field.png"
GP = output_path(config, "gp")
THRESHOLDS = output_path(config, "thresholds")
TABLE_EXT = ["csv", "md", "tex"]
TABLES = expand(f"{RESULTS}/tables/comms.{{ext}}", ext=TABLE_EXT)
TABLES_CI = expand(f"{RESULTS}/tables/comms_ci.{{ext}}", ext=["csv", "md"])
CONTROLS_CI = expand(f"{RESULTS}/tables/controls_ci.{{ext}}", ext=["csv", "md"])
STATS = f"{RESULTS}/stats/handshake_wilcoxon.json"
UTILITIES = f"{RESULTS}/calibration/utilities.csv"
# the second stage's plan (study.second_stage.plan), an input of the reports that list its changes
SECOND_STAGE_PLAN = [p for p in [config["study"]["second_stage"]["plan"]] if p]
COLLECTED = f"{RESULTS}/collected/cells.parquet"
COLLECTED_STEPS = f"{RESULTS}/collected/steps.parquet"
CLAIMS = f"{RESULTS}/stats/claims.csv"
HANDSHAKE_SEEDS = f"{RESULTS}/stats/handshake_seeds.json"
# The paper's figures ({name: report category}), all drawn by rule `figures`.
FIGURE_CATEGORIES = {
    "tradeoff": "Network load",
    "cumulative_load": "Network load",
    "transmissions": "Network load",
    "rmse": "Estimation error",
    "example_paths": "Paths",
    "handshake": "Handshake",
    "thresholds": "Calibration",
    "rulegraph": "Rule graph",
}
FIGURES = expand(
    f"{RESULTS}/figures/{{name}}.{{ext}}", name=FIGURE_CATEGORIES, ext=["pdf", "png"]
)
REPORT = f"{RESULTS}/replication.md"
EXAMPLE = config["experiment"]["example_paths"]
EXAMPLE_JSON = [
    f"{RESULTS}/cells/{EXAMPLE['quantile_set']}/{m}/no_handshake/seed{EXAMPLE['seed']}.json"
    for m in EXAMPLE["methods"]
]
_STUDY_TOP = os.path.dirname(STUDY_DIR) or "."
STUDY_CLAIMS = f"{STUDY_DIR}/claims.csv"
STUDY_MAP = expand(f"{_STUDY_TOP}/figures/claims_map.{{ext}}", ext=["pdf", "png"])
STUDY_REPORT = f"{_STUDY_TOP}/study.md"
ENVIRONMENTS_REPORT = f"{_STUDY_TOP}/environments.md"
PAIRED_REPORT = f"{_STUDY_TOP}/paired.md"
# The Markdown reports as pages of the HTML report, written by report_page (git-ignored):
# page stem -> (its Markdown report, its category in the report).
PAGE_SOURCES = {
    f"{RESULTS}/pages/comms": (f"{RESULTS}/tables/comms.md", "Table I"),
    f"{RESULTS}/pages/replication": (REPORT, "Replication"),
    f"{_STUDY_TOP}/pages/study": (STUDY_REPORT, "Study"),
    f"{_STUDY_TOP}/pages/environments": (ENVIRONMENTS_REPORT, "Frontier"),
    f"{_STUDY_TOP}/pages/paired": (PAIRED_REPORT, "Frontier"),
}
DEFAULT_PAGES = [f"{RESULTS}/pages/{name}.html" for name in ("comms", "replication")]
STUDY_PAGES = [f"{_STUDY_TOP}/pages/study.html"]
FRONTIER_PAGES = [f"{_STUDY_TOP}/pages/environments.html"]


def point_outputs(root):
    """What the study keeps of a point: Table I (with CIs), the controls table, handshake
    tests, claims."""
    return [
        *expand(f"{root}/tables/comms.{{ext}}", ext=TABLE_EXT),
        *expand(f"{root}/tables/comms_ci.{{ext}}", ext=["csv", "md"]),
        *expand(f"{root}/tables/controls_ci.{{ext}}", ext=["csv", "md"]),
        f"{root}/stats/handshake_wilcoxon.json",
        f"{root}/stats/handshake_seeds.json",
        f"{root}/stats/claims.csv",
        f"{root}/replication.md",
    ]


FRONTIER_FILES = [
    "tables/frontier.csv",
    "stats/frontier_comparisons.csv",
    "stats/frontier_claims.csv",
    "stats/frontier_paired.csv",
    "stats/frontier_paired_loads.csv",
    "stats/frontier_below_always.csv",
    "stats/frontier_paired_first_stage.csv",
]


# The frontier points whose point and frontier roots are all published: their frontier
# statistics rest on published data alone, and the paired report covers them.
PUBLISHED_FRONTIERS = [
    root
    for root in FRONTIER_POINTS
    if root in PUBLISHED and all(r in PUBLISHED for r in frontier_of(root))
]
# The paired report and its page, where a frontier is published.
PAIRED_OUTPUTS = (
    [PAIRED_REPORT, f"{_STUDY_TOP}/pages/paired.html"] if PUBLISHED_FRONTIERS else []
)


def reanalysis_inputs(wildcards):
    """reanalysis_outputs, or a WorkflowError naming the first root whose published data was
    made with another configuration."""
    if STALE_PUBLISHED:
        raise WorkflowError(f"published data: {next(iter(STALE_PUBLISHED.values()))}")
    return reanalysis_outputs()


def reanalysis_outputs():
    """The statistics that rest on published data alone: every published study point's
    (point_outputs), every published frontier's (FRONTIER_FILES), the paired report and
    each environment match's choice whose candidates are all published."""
    points = [root for root in STUDY_ROOTS if root in PUBLISHED]
    outputs = [out for root in points for out in point_outputs(root)] + [
        f"{root}/{name}" for root in PUBLISHED_FRONTIERS for name in FRONTIER_FILES
    ]
    choices = [
        choice
        for choice, candidates in (
            (MATCH_CHOICE, CANDIDATE_ROOTS),
            (TEAM_CHOICE, TEAM_CANDIDATE_ROOTS),
        )
        if candidates and all(root in PUBLISHED for root in candidates.values())
    ]
    return outputs + ([PAIRED_REPORT] if PUBLISHED_FRONTIERS else []) + choices


annotated = report  # the name `report` cannot start a line inside a function here


def figure_outputs():
    """Every figure's (pdf, png), the PNGs annotated for the report with their captions."""
    out = []
    for name, category in FIGURE_CATEGORIES.items():
        png = f"{RESULTS}/figures/{name}.png"
        caption = f"../report/{name}.rst"
        out += [
            f"{RESULTS}/figures/{name}.pdf",
            annotated(png, caption=caption, category=category),
        ]
    return out
