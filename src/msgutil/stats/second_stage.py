"""The second stage of seeds: how many seeds each study point and frontier gets, from the
first stage's spread alone (docs/interpretations.md, "Second stage of seeds").

For an estimand with margin δ whose first-stage 95% CI at n1 seeds has width W (high −
low), the CI at n seeds is taken to have width W √(n1 / n), and the rule asks for the
fewest n at which that width falls below δ. A CI narrower than δ decides whatever its
estimate: if it holds 0 it lies within (−δ, δ) (negligible), otherwise it excludes 0.
For a frontier comparison W is the width of its paired CI of the mean difference over the
common loads at the first stage's seeds (``msgutil.stats.paired``; "The plan on paired
widths"); a plan made before the paired rule took its widest gap over the common loads.
A point gets the largest such n among its estimands that ask for at most ``cap`` seeds,
and never fewer than n1; the estimands that ask for more are listed as beyond the cap. The rule reads
no estimate and no verdict; the plan keeps the first stage's verdicts only so that the
reports can say which changed.
"""

from __future__ import annotations

import math

import pandas as pd

from msgutil.stats import margins

RULE = ("fewest seeds at which the 95% CI would be narrower than its margin: a claim's CI, an "
        "equal-load comparison's paired CI of the mean difference over the common loads")
# how a plan's frontier estimands were measured ("frontier_widths"; a plan without it, made
# before the paired rule, took the widest gap): the verdict column of the frames they match
FRONTIER_WIDTHS = {"widest gap": "statement", "paired": "verdict"}


def seeds_for_width(width: float, margin: float, n_seeds: int) -> float:
    """The fewest seeds n at which a CI of ``width`` at ``n_seeds`` seeds, shrunk as 1/√n,
    would be narrower than ``margin``: n_seeds for a width already below it; NaN for an
    undefined width or margin. A whole number of seeds is an int (as the plan's YAML holds it)."""
    if not (math.isfinite(width) and math.isfinite(margin) and margin > 0):
        return math.nan
    if width < margin:
        return n_seeds
    return int(margins.seeds_for_scale(n_seeds, margin / width))


def claim_estimands(point: str, claims: pd.DataFrame, n_seeds: int) -> list[dict]:
    """One estimand per claim of a point's claims.csv frame that has a margin and a CI."""
    rows = claims[claims["margin"].notna() & claims["ci_low"].notna() & claims["ci_high"].notna()]
    return [{"point": point, "kind": "claim", "estimand": r.claim, "width": float(r.ci_high - r.ci_low),
             "margin": float(r.margin), "seeds": seeds_for_width(r.ci_high - r.ci_low, r.margin, n_seeds),
             "first_stage_verdict": r.verdict}
            for r in rows.itertuples()]


def paired_estimands(point: str, paired: pd.DataFrame, n_seeds: int) -> list[dict]:
    """One estimand per equal-load comparison of a point's first-stage frontier_paired frame
    (``msgutil.stats.paired.comparisons`` at ``n_seeds`` seeds) that has common loads: the
    width of its paired CI of the mean difference."""
    rows = paired[paired["n_loads"] > 0]
    return [{"point": point, "kind": "frontier", "estimand": f"{r.method}_vs_{r.control}_{r.error}",
             "width": float(r.ci_high - r.ci_low), "margin": float(r.margin),
             "seeds": seeds_for_width(r.ci_high - r.ci_low, r.margin, n_seeds), "first_stage_verdict": r.verdict}
            for r in rows.itertuples()]


def point_seeds(estimands: list[dict], n_seeds: int, cap: int) -> int:
    """The seeds a point gets: the largest ``seeds`` of its estimands at most ``cap``, at least ``n_seeds``."""
    asked = [e["seeds"] for e in estimands if math.isfinite(e["seeds"]) and e["seeds"] <= cap]
    return int(max([n_seeds, *asked]))


def plan(claims: dict, paired: dict, n_seeds: int, cap: int, recorded: dict | None = None,
         ran: dict | None = None) -> dict:
    """The second stage from the first stage at ``n_seeds`` seeds: {rule, cap, first_stage_seeds,
    frontier_widths, points: {point: seeds}, frontier: {point: seeds}, kept, estimands: [...]}.

    ``claims`` {point: its claims.csv frame, or None where the committed claims are a second
    stage's: then ``recorded[point]``, its first-stage claim estimands as an earlier plan
    recorded them}; ``paired`` {frontier point: its first-stage frontier_paired frame}. A
    frontier point's study point gets at least its frontier's seeds (the frontier pairs its
    cells with the point's Always cells seed by seed). ``ran`` {"points", "frontier": {point:
    seeds}} are the seeds an earlier plan ran: a point keeps them where this rule asks for
    fewer (``kept`` {"points", "frontier": {point: the rule's seeds}} says where), since
    dropping seeds whose results are known would choose on those results."""
    by_claims = {p: recorded[p] if frame is None else claim_estimands(p, frame, n_seeds)
                 for p, frame in claims.items()}
    by_frontier = {p: paired_estimands(p, frame, n_seeds) for p, frame in paired.items()}
    frontier = {p: point_seeds(e, n_seeds, cap) for p, e in by_frontier.items()}
    points = {p: max(point_seeds(e, n_seeds, cap), frontier.get(p, n_seeds)) for p, e in by_claims.items()}
    kept = {}
    for key, seeds in (("frontier", frontier), ("points", points)):
        earlier = (ran or {}).get(key, {})
        kept[key] = {p: n for p, n in seeds.items() if earlier.get(p, 0) > n}
        seeds |= {p: earlier[p] for p in kept[key]}
    estimands = [e | {"within_cap": bool(math.isfinite(e["seeds"]) and e["seeds"] <= cap)}
                 for rows in [*by_claims.values(), *by_frontier.values()] for e in rows]
    return {"rule": RULE, "cap": int(cap), "first_stage_seeds": int(n_seeds), "frontier_widths": "paired",
            "points": points, "frontier": frontier, "kept": kept, "estimands": estimands}


def recorded_claims(plan_: dict) -> dict:
    """{point: its claim estimands} as ``plan_`` recorded them (without ``within_cap``)."""
    out = {}
    for e in plan_["estimands"]:
        if e["kind"] == "claim":
            out.setdefault(e["point"], []).append({k: v for k, v in e.items() if k != "within_cap"})
    return out


def restrict(plan_: dict, points: list[str]) -> dict:
    """The plan run at ``points`` only: their seeds, frontiers and estimands, every other
    point left at the first stage's seeds; ``selected_points`` records the choice and
    ``pending`` {point: seeds} the other points the plan gives more seeds. Raises
    ValueError for a name that is not a point of the plan."""
    unknown = sorted(set(points) - set(plan_["points"]))
    if unknown:
        raise ValueError(f"not study points of the plan: {unknown}")
    pending = {p: n for p, n in plan_["points"].items() if p not in points and n > plan_["first_stage_seeds"]}
    kept = {key: {p: n for p, n in seeds.items() if p in points} for key, seeds in plan_.get("kept", {}).items()}
    return plan_ | {"selected_points": list(points), "pending": pending, "kept": kept,
                    "points": {p: n for p, n in plan_["points"].items() if p in points},
                    "frontier": {p: n for p, n in plan_["frontier"].items() if p in points},
                    "estimands": [e for e in plan_["estimands"] if e["point"] in points]}


def changed_verdicts(plan_: dict, claims: dict, comparisons: dict) -> list[dict]:
    """The estimands whose verdict (claims) or frontier verdict now differs from the first
    stage's in ``plan_``: {point, kind, estimand, first_stage, now}. ``comparisons`` are the
    frames the plan's frontier widths came from (``frontier_widths``: frontier_paired frames
    for a paired plan, frontier_comparisons frames before it)."""
    column = FRONTIER_WIDTHS[plan_.get("frontier_widths", "widest gap")]
    now = {}
    for point, frame in claims.items():
        now |= {(point, "claim", r.claim): r.verdict for r in frame.itertuples()}
    for point, frame in comparisons.items():
        now |= {(point, "frontier", f"{r.method}_vs_{r.control}_{r.error}"): getattr(r, column)
                for r in frame.itertuples()}
    out = []
    for e in plan_["estimands"]:
        key = (e["point"], e["kind"], e["estimand"])
        if key in now and now[key] != e["first_stage_verdict"]:
            out.append({"point": e["point"], "kind": e["kind"], "estimand": e["estimand"],
                        "first_stage": e["first_stage_verdict"], "now": now[key]})
    return out
