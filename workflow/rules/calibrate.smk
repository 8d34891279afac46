# Calibration on seeds disjoint from the evaluation seeds.


rule fit_gp:
    input:
        field=FIELD,
    output:
        GP,
    log:
        f"{RESULTS}/logs/fit_gp.log",
    conda:
        ENV
    params:
        gp=config["gp"],
        sensor=config["sensor"],
        seeds=config["experiment"]["calibration_seeds"],
    script:
        "../scripts/fit_gp.py"


rule calibrate:
    input:
        field=FIELD,
        gp=GP,
    output:
        thresholds=THRESHOLDS,
        utilities=UTILITIES,
    log:
        f"{RESULTS}/logs/calibrate.log",
    conda:
        ENV
    params:
        mission=MISSION_CONFIG,
        seeds=config["experiment"]["calibration_seeds"],
        quantile_sets=config["experiment"]["quantile_sets"],
    script:
        "../scripts/calibrate.py"
