# Names: a name per output root (rule names, the claims table), the frontier's points
# and the environments report's titles. Needs config.smk.
# A name per root for rule names and the claims table.
# Stages: none (names, read by the rule files).
ROOT_NAMES = {RESULTS: "replication"}
ROOT_NAMES |= {cfg["output"]["dir"]: name for name, cfg in POINTS.items()}
ROOT_NAMES |= {root: f"match_{name}" for name, root in CANDIDATE_ROOTS.items()}
ROOT_NAMES |= {
    root: f"match_team_{name}" for name, root in TEAM_CANDIDATE_ROOTS.items()
}
ROOT_NAMES |= {
    root: f"{ROOT_NAMES[point]}_frontier_"
    + ("controls" if pct is None else f"p{pct:g}".replace(".", "_"))
    for root, (point, pct, _) in FRONTIERS.items()
}
FRONTIER_POINTS = [
    POINTS[name]["output"]["dir"] for name in config["frontier"]["points"]
]
# The environments report: the synthetic default and its team-matched variant beside the
# real scenes (those that are points).
ENVIRONMENT_TITLES = {
    "default": "Synthetic scene, full frame",
    "team_matched": "Synthetic scene matched to the paper's Always and Never rows",
    "jasper_ridge": "Jasper Ridge, the whole AVIRIS scene",
    "jasper_reservoir": "Jasper Ridge reservoir (NDWI water mask)",
    "gp_l40": "Synthetic scene, full frame, GP length scale held at 40 m",
}
ENVIRONMENTS = {p: title for p, title in ENVIRONMENT_TITLES.items() if p in POINTS}
ENVIRONMENT_FRONTIERS = {
    p: POINTS[p]["output"]["dir"]
    for p in ENVIRONMENTS
    if p in config["frontier"]["points"]
}
