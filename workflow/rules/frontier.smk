# The load-accuracy frontier: at each point of frontier.points, the thresholds of the
# utility methods swept over percentiles of the point's calibration utilities. Each
# percentile is a root <point>/frontier/p<pct> whose cells (generated rules in
# simulate.smk) reuse the point's field and GP; Always and Never are the point's own.
# The controls ride along: distance at every percentile, random with probability p in
# the root of percentile 100 (1 - p), and the dense control settings in the root
# <point>/frontier/controls (msgutil.config.frontier_roots); frontier_table also writes the
# frontier claims (msgutil.stats.controls).
# Stages: frontier_thresholds (msgutil.stages.calibration), frontier_table, frontier_figure,
# environments_report (msgutil.stages.outputs; msgutil.stats.frontier, msgutil.reports.environments).
# paired_report (msgutil.stages.outputs; msgutil.reports.paired): the paired comparisons of the
# frontier points whose per-seed data is published (PUBLISHED_FRONTIERS).


rule frontier_thresholds:
    input:
        lambda w: f"{FRONTIERS[w.root][0]}/calibration/utilities.csv",
    output:
        "{root}/thresholds.yaml",
    log:
        "{root}/logs/frontier_thresholds.log",
    wildcard_constraints:
        root=CALIBRATED_ROOTS,
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=500,
    params:
        percentile=lambda w: FRONTIERS[w.root][1],
    script:
        "../scripts/frontier_thresholds.py"


# a controls root's thresholds are its own rule's (only it matches those roots)
ruleorder: frontier_control_thresholds > frontier_thresholds


rule frontier_control_thresholds:
    input:
        lambda w: f"{FRONTIERS[w.root][0]}/calibration/utilities.csv",
    output:
        "{root}/thresholds.yaml",
    log:
        "{root}/logs/frontier_control_thresholds.log",
    wildcard_constraints:
        root=CALIBRATED_CONTROL_ROOTS,
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=500,
    params:
        methods=lambda w: frontier_settings(w.root),
    script:
        "../scripts/frontier_control_thresholds.py"


rule frontier_table:
    input:
        point="{root}/collected/cells.parquet",
        sweep=lambda w: [f"{r}/collected/cells.parquet" for r in frontier_of(w.root)],
        steps=lambda w: [f"{r}/collected/steps.parquet" for r in frontier_of(w.root)],
        thresholds=lambda w: [f"{r}/thresholds.yaml" for r in frontier_of(w.root)],
    output:
        table="{root}/tables/frontier.csv",
        comparisons="{root}/stats/frontier_comparisons.csv",
        claims="{root}/stats/frontier_claims.csv",
        paired="{root}/stats/frontier_paired.csv",
        paired_loads="{root}/stats/frontier_paired_loads.csv",
        below_always="{root}/stats/frontier_below_always.csv",
        first_stage="{root}/stats/frontier_paired_first_stage.csv",
    log:
        "{root}/logs/frontier_table.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=2000,
    params:
        config=params_for("frontier_table"),
        percentiles=lambda w: [FRONTIERS[r][1] for r in frontier_of(w.root)],
        point=lambda w: ROOT_NAMES[w.root],
    script:
        "../scripts/frontier_table.py"


rule frontier_figure:
    input:
        table="{root}/tables/frontier.csv",
        comparisons="{root}/stats/frontier_comparisons.csv",
    output:
        "{root}/figures/frontier.pdf",
        report(
            "{root}/figures/frontier.png",
            caption="../report/frontier.rst",
            category="Frontier",
        ),
    log:
        "{root}/logs/frontier_figure.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        point=lambda w: ROOT_NAMES[w.root],
    script:
        "../scripts/frontier_figure.py"


rule paired_report:
    input:
        paired=[f"{root}/stats/frontier_paired.csv" for root in PUBLISHED_FRONTIERS],
        below_always=[
            f"{root}/stats/frontier_below_always.csv" for root in PUBLISHED_FRONTIERS
        ],
    output:
        PAIRED_REPORT,
    log:
        f"{STUDY_DIR}/logs/paired_report.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        points=[ROOT_NAMES[root] for root in PUBLISHED_FRONTIERS],
        max_load=config["mission"]["n_robots"]
        * (config["mission"]["n_robots"] - 1)
        * config["mission"]["budget"],
    script:
        "../scripts/paired_report.py"


rule environments_report:
    input:
        reported=REPORTED,
        tables_ci=[
            f"{POINTS[p]['output']['dir']}/tables/comms_ci.csv" for p in ENVIRONMENTS
        ],
        claims=[f"{POINTS[p]['output']['dir']}/stats/claims.csv" for p in ENVIRONMENTS],
        frontier=[
            f"{root}/tables/frontier.csv" for root in ENVIRONMENT_FRONTIERS.values()
        ],
        comparisons=[
            f"{root}/stats/frontier_comparisons.csv"
            for root in ENVIRONMENT_FRONTIERS.values()
        ],
        frontier_claims=[
            f"{root}/stats/frontier_claims.csv"
            for root in ENVIRONMENT_FRONTIERS.values()
        ],
        frontier_figures=[
            f"{root}/figures/frontier.png" for root in ENVIRONMENT_FRONTIERS.values()
        ],
        plan=SECOND_STAGE_PLAN,
        paired=[f"{root}/stats/frontier_paired.csv" for root in PUBLISHED_FRONTIERS],
        below_always=[
            f"{root}/stats/frontier_below_always.csv" for root in PUBLISHED_FRONTIERS
        ],
    output:
        ENVIRONMENTS_REPORT,
    log:
        f"{STUDY_DIR}/logs/environments_report.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        names=ENVIRONMENTS,
        frontier_points=list(ENVIRONMENT_FRONTIERS),
        paired_points=[ROOT_NAMES[root] for root in PUBLISHED_FRONTIERS],
        max_load=config["mission"]["n_robots"]
        * (config["mission"]["n_robots"] - 1)
        * config["mission"]["budget"],
    script:
        "../scripts/environments_report.py"
