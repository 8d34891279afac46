# The replication report: the paper's reported numbers next to the regenerated ones.
# Stages: replication_report (msgutil.stages.outputs; msgutil.reports.replication).


rule replication_report:
    input:
        reported=REPORTED,
        table="{root}/tables/comms.csv",
        table_ci="{root}/tables/comms_ci.csv",
        stats="{root}/stats/handshake_wilcoxon.json",
        cells="{root}/collected/cells.parquet",
        gp="{root}/calibration/gp.yaml",
        thresholds="{root}/calibration/thresholds.yaml",
    output:
        report(
            "{root}/replication.md",
            caption="../report/replication.rst",
            category="Replication",
        ),
    log:
        "{root}/logs/replication_report.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        config=params_for("replication_report"),
        raster=raster_of,
    script:
        "../scripts/replication_report.py"
