# Calibration on seeds disjoint from the evaluation seeds; a published root's is published
# data (paths.smk, CALIBRATED_ROOTS).
# Stages: fit_gp, calibrate (msgutil.stages.calibration; msgutil.experiment.calibration).


rule fit_gp:
    input:
        field="{root}/field/field.npz",
        choice=gp_choice,
    output:
        "{root}/calibration/gp.yaml",
    log:
        "{root}/logs/fit_gp.log",
    wildcard_constraints:
        root=CALIBRATED_ROOTS,
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        config=params_for("fit_gp"),
    script:
        "../scripts/fit_gp.py"


rule calibrate:
    input:
        field="{root}/field/field.npz",
        gp="{root}/calibration/gp.yaml",
    output:
        thresholds="{root}/calibration/thresholds.yaml",
        utilities="{root}/calibration/utilities.csv",
    log:
        "{root}/logs/calibrate.log",
    wildcard_constraints:
        root=CALIBRATED_ROOTS,
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        config=params_for("calibrate"),
    script:
        "../scripts/calibrate.py"
