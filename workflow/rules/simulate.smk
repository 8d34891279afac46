# Cell jobs: one generated rule per batch of at most compute.cells_per_batch simulated
# cells, or more under compute.job_budget (BATCH_SIZES in paths.smk;
# msgutil.experiment.cells.batches), each cell with its own JSON summary and step log, for
# the roots in CELL_RULE_ROOTS (config.smk: only the default replication's when the
# command builds just the default target).
# A cell is rerun through its batch (snakemake -f <cell json>); an interrupted
# run resumes without redoing the batches that finished.
# Stages: simulate_<root>_<k> (msgutil.experiment.cells.simulate_batch), collect
# (msgutil.stages.cells).


for _root in CELL_RULE_ROOTS:
    for _index, _cells in enumerate(BATCHES[_root]):

        rule:
            name:
                f"simulate_{ROOT_NAMES[_root]}_{_index}"
            input:
                *cell_sources(_root),
            output:
                json=[f"{_root}/cells/{c.stem}.json" for c in _cells],
                steps=[f"{_root}/cells/{c.stem}.steps.csv" for c in _cells],
            log:
                f"{_root}/logs/cells/batch{_index}.log",
            conda:
                ENV
            threads: BLAS_THREADS
            resources:
                runtime=batch_runtime(_root),
            params:
                config=batch_config(_root, _cells),
                cells=[c.stem for c in _cells],
                # what the root's outputs read of the utilities in its step logs: a frontier
                # table reads which messages had infinite U (msgutil.stats.frontier)
                evaluate="infinite" if _root in FRONTIERS else "decision",
            script:
                "../scripts/simulate.py"


rule collect:
    input:
        json=lambda w: cell_paths(w.root, ".json"),
        steps=lambda w: cell_paths(w.root, ".steps.csv"),
        published=published_tables,
    output:
        cells="{root}/collected/cells.parquet",
        steps="{root}/collected/steps.parquet",
        provenance="{root}/collected/provenance.json",
    log:
        "{root}/logs/collect.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=2000,
    params:
        experiment=lambda w: (
            {"experiment": ROOTS[w.root]["experiment"]}
            if w.root in PUBLISHED
            else None
        ),
        config_sha256=lambda w: root_config_hash(w.root),
    script:
        "../scripts/collect.py"
