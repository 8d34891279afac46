# The study: every point of study.points run as a whole replication under
# study.dir/<point>/ (the rules above, with {root} the point's directory), the
# paper-matched and team-matched environments, and the claims of all points side by side.
# Stages: match_environment, match_team (msgutil.stages.cells), study_summary (msgutil.stages.outputs;
# msgutil.reports.study, msgutil.reports.plots).


rule match_environment:
    input:
        cells=[f"{root}/collected/cells.parquet" for root in CANDIDATE_ROOTS.values()],
    output:
        MATCH_CHOICE,
    log:
        f"{STUDY_DIR}/logs/match_environment.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        grid=match_grid(config),
        target=(config["study"]["match"] or {}).get("target_successful"),
    script:
        "../scripts/match_environment.py"


rule match_team:
    input:
        cells=[
            f"{root}/collected/cells.parquet" for root in TEAM_CANDIDATE_ROOTS.values()
        ],
        gp=[f"{root}/calibration/gp.yaml" for root in TEAM_CANDIDATE_ROOTS.values()],
    output:
        TEAM_CHOICE,
    log:
        f"{STUDY_DIR}/logs/match_team.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        grid=match_team_grid(config),
        team=config["study"]["match_team"],
    script:
        "../scripts/match_team.py"


rule study_summary:
    input:
        reported=REPORTED,
        claims=[f"{root}/stats/claims.csv" for root in STUDY_ROOTS],
        tables_ci=[f"{root}/tables/comms_ci.csv" for root in STUDY_ROOTS],
        match=[MATCH_CHOICE] if CANDIDATE_ROOTS else [],
        match_team=[TEAM_CHOICE] if TEAM_CANDIDATE_ROOTS else [],
        plan=SECOND_STAGE_PLAN,
    output:
        claims=STUDY_CLAIMS,
        md=STUDY_REPORT,
        pdf=STUDY_MAP[0],
        png=report(STUDY_MAP[1], caption="../report/claims_map.rst", category="Study"),
    log:
        f"{STUDY_DIR}/logs/study_summary.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        points=[ROOT_NAMES[root] for root in STUDY_ROOTS],
        readings={name: model_reading(name, cfg) for name, cfg in POINTS.items()},
    script:
        "../scripts/study_summary.py"
