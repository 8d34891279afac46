# The replication report: the paper's reported numbers next to the regenerated ones.


rule replication_report:
    input:
        reported="paper/reported.yaml",
        table=TABLES[0],
        stats=STATS,
        cells=COLLECTED,
        gp=GP,
        thresholds=THRESHOLDS,
    output:
        report(REPORT, caption="../report/replication.rst", category="Replication"),
    log:
        f"{RESULTS}/logs/replication_report.log",
    conda:
        ENV
    params:
        raster=RASTER,
    script:
        "../scripts/replication_report.py"
