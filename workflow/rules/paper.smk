# The replication report: the paper's reported numbers next to the regenerated ones, and
# each Markdown report as a page of the HTML report (PAGE_SOURCES in paths.smk).
# Stages: replication_report, report_page (msgutil.stages.outputs; msgutil.reports.replication,
# msgutil.reports.pages).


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
        "{root}/replication.md",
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


rule report_page:
    input:
        md=lambda w: PAGE_SOURCES[w.page][0],
    output:
        report(
            "{page}.html",
            caption="../report/page.rst",
            category=lambda w: PAGE_SOURCES[w.page][1],
        ),
    log:
        "{page}.log",
    wildcard_constraints:
        page="|".join(re.escape(stem) for stem in PAGE_SOURCES),
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=500,
    params:
        title=lambda w: PAGE_SOURCES[w.page][1],
    script:
        "../scripts/report_page.py"
