# Figures: one job draws every figure of the paper from the collected cells, apart from
# the simulations, so a style change reruns no mission (and pays the plotting imports once).
# Stages: figures (msgutil.stages.outputs.figure; msgutil.reports.plots); rulegraph_dot
# (msgutil.stages.outputs.rulegraph_dot: snakemake --rulegraph, its edges sorted).


rule figures:
    input:
        cells=COLLECTED,
        steps=COLLECTED_STEPS,
        field=FIELD,
        example=EXAMPLE_JSON,
        stats=STATS,
        utilities=UTILITIES,
        thresholds=THRESHOLDS,
        dot=f"{RESULTS}/figures/rulegraph.dot",
    output:
        figure_outputs(),
    log:
        f"{RESULTS}/logs/figures.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        example=EXAMPLE,
    script:
        "../scripts/figures.py"


rule rulegraph_dot:
    output:
        f"{RESULTS}/figures/rulegraph.dot",
    log:
        f"{RESULTS}/logs/figures/rulegraph_dot.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        snakefile=workflow.main_snakefile,
    script:
        "../scripts/rulegraph_dot.py"
