# Configuration validation, the output roots, the cells and the paths shared by all rules.
#
# All rules write under an output root: the default replication's output.dir
# (`results`) or a study point's directory (`results/study/<point>`). The wildcard
# {root} names it, ROOTS maps it to that root's validated configuration, and each
# rule receives the config values it uses through params (so changing a value
# reruns exactly the rules that read it).
import os
import re

from snakemake.exceptions import WorkflowError

from msgutil.config import (
    ConfigError,
    MATCHED,
    frontier_roots,
    match_candidates,
    match_grid,
    output_path,
    raster_path,
    study_points,
    subset,
    validate,
)
from msgutil.data import provenance
from msgutil.experiment.cells import batches

try:
    _validated = validate(config)
    POINTS = study_points(_validated)
    CANDIDATES = match_candidates(_validated)
    FRONTIERS = frontier_roots(_validated, POINTS)
except ConfigError as err:
    raise WorkflowError(f"invalid configuration: {err}")
config.clear()
config.update(_validated)

# One BLAS thread per job: two jobs with two threads each on two cores are
# many times slower than one thread per job (README, "Performance").
BLAS_THREADS = config["compute"]["blas_threads"]
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = str(BLAS_THREADS)

ENV = "../envs/msgutil.yaml"
RESULTS = config["output"]["dir"]
STUDY_DIR = config["study"]["dir"]
ROOTS = {RESULTS: config}
ROOTS |= {cfg["output"]["dir"]: cfg for cfg in POINTS.values()}
ROOTS |= {cfg["output"]["dir"]: cfg for cfg in CANDIDATES.values()}
ROOTS |= {root: cfg for root, (_, _, cfg) in FRONTIERS.items()}
STUDY_ROOTS = [cfg["output"]["dir"] for cfg in POINTS.values()]
CANDIDATE_ROOTS = {name: cfg["output"]["dir"] for name, cfg in CANDIDATES.items()}
MATCHED_ROOT = f"{STUDY_DIR}/{MATCHED}"
MATCH_CHOICE = f"{STUDY_DIR}/match/choice.yaml"
# A name per root for rule names and the claims table.
ROOT_NAMES = {RESULTS: "replication"}
ROOT_NAMES |= {cfg["output"]["dir"]: name for name, cfg in POINTS.items()}
ROOT_NAMES |= {root: f"match_{name}" for name, root in CANDIDATE_ROOTS.items()}
ROOT_NAMES |= {
    root: f"{ROOT_NAMES[point]}_frontier_p{pct:g}".replace(".", "_")
    for root, (point, pct, _) in FRONTIERS.items()
}
FRONTIER_POINTS = [
    POINTS[name]["output"]["dir"] for name in config["frontier"]["points"]
]
# The environments report: the synthetic default beside the real scenes (those that are points).
ENVIRONMENT_TITLES = {
    "default": "Synthetic scene, full frame",
    "jasper_ridge": "Jasper Ridge, the whole AVIRIS scene",
    "jasper_reservoir": "Jasper Ridge reservoir (NDWI water mask)",
}
ENVIRONMENTS = {p: title for p, title in ENVIRONMENT_TITLES.items() if p in POINTS}
ENVIRONMENT_FRONTIERS = {
    p: POINTS[p]["output"]["dir"]
    for p in ENVIRONMENTS
    if p in config["frontier"]["points"]
}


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
    """The frontier roots of a point, in percentile order."""
    return [root for root, (p, _, _) in FRONTIERS.items() if p == point]


# {root} matches exactly the known roots (longest first, so "results/study/x" is
# never read as root "results" plus a path).
ROOT_PATTERN = "|".join(re.escape(r) for r in sorted(ROOTS, key=len, reverse=True))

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
    ],
    "simulate": ["mission", "network", "sensor"],
    "point_statistics": ["statistics", "mission.n_robots", "mission.budget"],
    "frontier_table": ["statistics"],
    "replication_report": ["mission.n_robots", "mission.budget"],
}


def params_for(rule_name):
    """A params function: the keys RULE_KEYS[rule_name] of the job's root configuration."""
    return lambda wildcards: subset(ROOTS[wildcards.root], RULE_KEYS[rule_name])


def raster_of(wildcards):
    """The raster a root's field stage reads: field.raster, or that root's synthetic scene."""
    return raster_path(ROOTS[wildcards.root])


def scene_choice(wildcards):
    """The matched point's scene settings come from match_environment; other scenes from config."""
    return [MATCH_CHOICE] if wildcards.root == MATCHED_ROOT else []


def cell_paths(root, suffix):
    """Every cell output of a root, e.g. suffix '.json' -> [root/cells/<stem>.json, ...]."""
    return [f"{root}/cells/{c.stem}{suffix}" for batch in BATCHES[root] for c in batch]


def batch_config(root, batch):
    """The config keys a batch of cells reads: the mission and its cells' quantile sets."""
    cfg = ROOTS[root]
    sets = sorted({cell.quantile_set for cell in batch})
    return subset(
        cfg, RULE_KEYS["simulate"] + [f"experiment.quantile_sets.{q}" for q in sets]
    )


BATCHES = {root: batches(cfg) for root, cfg in ROOTS.items()}

FIELD = output_path(config, "field")
FIELD_PNG = f"{RESULTS}/field/field.png"
GP = output_path(config, "gp")
THRESHOLDS = output_path(config, "thresholds")
TABLE_EXT = ["csv", "md", "tex"]
TABLES = expand(f"{RESULTS}/tables/comms.{{ext}}", ext=TABLE_EXT)
TABLES_CI = expand(f"{RESULTS}/tables/comms_ci.{{ext}}", ext=["csv", "md"])
STATS = f"{RESULTS}/stats/handshake_wilcoxon.json"
UTILITIES = f"{RESULTS}/calibration/utilities.csv"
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


def point_outputs(root):
    """What the study keeps of a point: Table I (with CIs), handshake tests, claims."""
    return [
        *expand(f"{root}/tables/comms.{{ext}}", ext=TABLE_EXT),
        *expand(f"{root}/tables/comms_ci.{{ext}}", ext=["csv", "md"]),
        f"{root}/stats/handshake_wilcoxon.json",
        f"{root}/stats/handshake_seeds.json",
        f"{root}/stats/claims.csv",
        f"{root}/replication.md",
    ]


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
