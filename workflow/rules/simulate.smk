# One job per cell: any cell can be rerun by its path, and an interrupted run
# resumes without redoing finished cells.


wildcard_constraints:
    quantile_set="[a-z][a-z0-9_]*",
    method="action|always|ego_reward|never|reward",
    handshake="no_handshake|handshake",
    seed=r"\d+",


rule simulate:
    input:
        field=FIELD,
        gp=GP,
        thresholds=THRESHOLDS,
    output:
        json=f"{RESULTS}/cells/{{quantile_set}}/{{method}}/{{handshake}}/seed{{seed}}.json",
        steps=f"{RESULTS}/cells/{{quantile_set}}/{{method}}/{{handshake}}/seed{{seed}}.steps.csv",
    log:
        f"{RESULTS}/logs/cells/{{quantile_set}}/{{method}}/{{handshake}}/seed{{seed}}.log",
    conda:
        ENV
    params:
        mission=mission_params,
    script:
        "../scripts/simulate.py"


rule collect:
    input:
        json=CELL_JSON,
        steps=CELL_STEPS,
    output:
        cells=COLLECTED,
        steps=COLLECTED_STEPS,
    log:
        f"{RESULTS}/logs/collect.log",
    conda:
        ENV
    script:
        "../scripts/collect.py"
