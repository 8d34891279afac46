# Table I, the handshake statistics and the claims from the collected cells, and the
# controls table (the controls and users' methods, never in Table I).
# Stages: table, stats, point_statistics (msgutil.stages.outputs; msgutil.stats).


rule table:
    input:
        cells="{root}/collected/cells.parquet",
    output:
        csv="{root}/tables/comms.csv",
        md="{root}/tables/comms.md",
        tex="{root}/tables/comms.tex",
    log:
        "{root}/logs/table.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    script:
        "../scripts/table.py"


rule stats:
    input:
        cells="{root}/collected/cells.parquet",
    output:
        report(
            "{root}/stats/handshake_wilcoxon.json",
            caption="../report/stats.rst",
            category="Handshake",
        ),
    log:
        "{root}/logs/stats.log",
    # Of the jobs that the collected cells release, the figures wait only for this one:
    # start it first (it changes only the order of jobs).
    priority: 1
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    script:
        "../scripts/stats.py"


rule point_statistics:
    input:
        reported=REPORTED,
        cells="{root}/collected/cells.parquet",
        steps="{root}/collected/steps.parquet",
    output:
        claims="{root}/stats/claims.csv",
        table_ci="{root}/tables/comms_ci.csv",
        table_ci_md="{root}/tables/comms_ci.md",
        handshake="{root}/stats/handshake_seeds.json",
        controls_ci="{root}/tables/controls_ci.csv",
        controls_ci_md="{root}/tables/controls_ci.md",
    log:
        "{root}/logs/point_statistics.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=2000,
    params:
        config=params_for("point_statistics"),
        point=lambda w: ROOT_NAMES[w.root],
    script:
        "../scripts/point_statistics.py"
