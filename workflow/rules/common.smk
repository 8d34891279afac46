# Configuration validation, the list of cells and the paths shared by all rules.
import os

from snakemake.exceptions import WorkflowError

from msgutil.config import ConfigError, output_path, raster_path, validate
from msgutil.experiment import cells

try:
    _validated = validate(config)
except ConfigError as err:
    raise WorkflowError(f"invalid configuration: {err}")
config.clear()
config.update(_validated)

# One BLAS thread per job: two jobs with two threads each on two cores are
# many times slower than one thread per job (README, "Performance").
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = str(config["compute"]["blas_threads"])

ENV = "../envs/msgutil.yaml"
RESULTS = config["output"]["dir"]
SCENE = output_path(config, "scene")
RASTER = raster_path(config)
FIELD = output_path(config, "field")
FIELD_PNG = f"{RESULTS}/field/field.png"
GP = output_path(config, "gp")
THRESHOLDS = output_path(config, "thresholds")
UTILITIES = f"{RESULTS}/calibration/utilities.csv"
CELLS = cells(config)
CELL_JSON = [f"{RESULTS}/cells/{c.stem}.json" for c in CELLS]
CELL_STEPS = [f"{RESULTS}/cells/{c.stem}.steps.csv" for c in CELLS]
COLLECTED = f"{RESULTS}/collected/cells.parquet"
COLLECTED_STEPS = f"{RESULTS}/collected/steps.parquet"
TABLES = expand(f"{RESULTS}/tables/comms.{{ext}}", ext=["csv", "md", "tex"])
STATS = f"{RESULTS}/stats/handshake_wilcoxon.json"
FIGURE_NAMES = [
    "tradeoff",
    "cumulative_load",
    "transmissions",
    "rmse",
    "example_paths",
    "handshake",
    "thresholds",
    "rulegraph",
]
FIGURES = expand(
    f"{RESULTS}/figures/{{name}}.{{ext}}", name=FIGURE_NAMES, ext=["pdf", "png"]
)
REPORT = f"{RESULTS}/replication.md"
EXAMPLE = config["experiment"]["example_paths"]
EXAMPLE_JSON = [
    f"{RESULTS}/cells/{EXAMPLE['quantile_set']}/{m}/no_handshake/seed{EXAMPLE['seed']}.json"
    for m in EXAMPLE["methods"]
]


MISSION_CONFIG = {key: config[key] for key in ("mission", "network", "sensor")}


def mission_params(wildcards):
    """The configuration a cell depends on (changing anything else reruns no cell)."""
    quantiles = config["experiment"]["quantile_sets"][wildcards.quantile_set]
    return MISSION_CONFIG | {"quantiles": quantiles}


annotated = report  # the name `report` cannot start a line inside a function here


def figure(name, category):
    """The (pdf, png) outputs of a figure, the PNG annotated for the report."""
    png = f"{RESULTS}/figures/{name}.png"
    caption = f"../report/{name}.rst"
    return [
        f"{RESULTS}/figures/{name}.pdf",
        annotated(png, caption=caption, category=category),
    ]
