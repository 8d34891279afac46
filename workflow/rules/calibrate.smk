# Calibration on seeds disjoint from the evaluation seeds.


rule fit_gp:
    input:
        field=FIELD,
    output:
        GP,
    params:
        gp=config["gp"],
        sensor=config["sensor"],
        seeds=config["experiment"]["calibration_seeds"],
    log:
        f"{RESULTS}/logs/fit_gp.log",
    script:
        "../scripts/fit_gp.py"


rule calibrate:
    input:
        field=FIELD,
        gp=GP,
    output:
        thresholds=THRESHOLDS,
        utilities=UTILITIES,
    params:
        mission=mission_params,
        seeds=config["experiment"]["calibration_seeds"],
        quantile_sets=config["experiment"]["quantile_sets"],
    log:
        f"{RESULTS}/logs/calibrate.log",
    script:
        "../scripts/calibrate.py"
