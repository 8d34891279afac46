# msgutil: replication of "Reducing Network Load via Message Utility
# Estimation for Decentralized Multirobot Teams" as a Snakemake pipeline.
# The science lives in the msgutil package; rules only wire files together.


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/data.smk"
include: "workflow/rules/calibrate.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyze.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/paper.smk"


rule all:
    default_target: True
    input:
        FIELD,
        FIELD_PNG,
        THRESHOLDS,
        TABLES,
        STATS,
        FIGURES,
        REPORT,
