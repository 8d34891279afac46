"""The paper's claims at one study point: estimate, seed-bootstrap CI, one-sided p, verdict.

Each claim of ``paper/reported.yaml`` (``claims``) becomes one or more single
estimands (``PARTS``), plus the seed-level handshake (for the ``handshake`` claim)
and the two time trends the paper states. All estimands of a point are computed
on the same seed resamples (``msgutil.stats.inference``).

Verdicts (``verdict``) separate size from direction. ``side`` is the paper's
direction: +1 (estimand > 0), -1 (< 0; "does not worsen" claims, ``strict=False``,
accept <= 0) or 0 (an exact count). With the 95% CI [lo, hi] and the estimand's
equivalence margin δ (``msgutil.stats.margins``, config ``statistics.margins``):

- not evaluable: the estimate or the CI is NaN (a method or pair is missing);
- negligible: the CI lies strictly within (-δ, δ): no effect beyond the margin (two
  one-sided tests at 2.5%), whether or not it also excludes 0;
- contradicted: the CI lies wholly outside the paper's direction (side +1: hi <= 0;
  side -1: lo >= 0, or lo > 0 when not strict);
- inconclusive: otherwise, if the CI reaches 0 (whether or not it holds the paper's value);
- reproduced: the CI is on the paper's side and holds the paper's value;
- direction holds: the CI is on the paper's side, but the paper's value is outside
  it or the paper gives none (handshake over seeds, time trends: this is their top level).

An exact claim (Always attempts (N - 1) x steps in every run) is reproduced when the
CI holds that count (a degenerate CI [120, 120] holds 120) and contradicted otherwise.

``bearing`` says what a verdict means for the paper's claim: reproduced and direction
holds support it, contradicted contradicts it, inconclusive leaves it undecided; a
negligible effect supports a "does not worsen" claim (side -1, not strict) and
contradicts, in practice, every claim of an effect. ``seeds_needed`` (undecided
estimands only) is the number of seeds at which the CI would decide
(``margins.seeds_needed``).

p is one-sided in the paper's direction: the percentile-bootstrap p
(``inference.bootstrap_p``) for every estimand except the handshake, which uses the
sign-flip test over seeds (``inference.sign_flip_p``); an exact claim has none.
``p_holm`` is Holm-adjusted over the claims of the point that have a p, in two families:
the paper's metric, and the added field-error reading.
``direction_only_verdict`` is ``evaluate_claims``' verdict of the parent claim.

Every estimand's values (paper value, estimate, replicates) and CI are taken at the
committed resolution of its unit (``msgutil.numerics``) before the verdict and p are
read from them, so a verdict is the one its printed CI gives.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd

from msgutil.numerics import commit, commit_columns
from msgutil.stats import analysis, inference, margins as mg
from msgutil.stats.direction_rules import DELIVERED, LOAD, NOT_EVALUABLE, PROPOSED, evaluate_claims, reported_table

REPRODUCED, DIRECTION_HOLDS, NEGLIGIBLE = "reproduced", "direction holds", "negligible"
INCONCLUSIVE, CONTRADICTED = "inconclusive", "contradicted"
MATCHED = "matched by construction"  # an estimand the environment was chosen to match (match_team)
VERDICTS = (REPRODUCED, DIRECTION_HOLDS, NEGLIGIBLE, INCONCLUSIVE, CONTRADICTED, NOT_EVALUABLE, MATCHED)
UNJUDGED = (NOT_EVALUABLE, MATCHED)  # verdicts left out of every count of where a claim holds
HOLDS = (REPRODUCED, DIRECTION_HOLDS)
SUPPORTS, CONTRADICTS, UNDECIDED, NOT_JUDGED = "supports", "contradicts", "undecided", "not judged"
BEARING_OF = {REPRODUCED: SUPPORTS, DIRECTION_HOLDS: SUPPORTS, INCONCLUSIVE: UNDECIDED, CONTRADICTED: CONTRADICTS,
              NOT_EVALUABLE: NOT_JUDGED, MATCHED: NOT_JUDGED}

COLUMNS = ["point", "claim", "parent", "description", "reading", "unit", "paper_value", "estimate", "ci_low",
           "ci_high", "p", "p_holm", "verdict", "direction_only_verdict", "side", "strict", "margin", "bearing",
           "n_seeds", "seeds_needed"]


def verdict(estimate: float, low: float, high: float, paper_value: float | None,
            side: int, strict: bool = True, margin: float | None = None) -> str:
    """The verdict (module docstring) of one estimand's CI [low, high]; without a ``margin``
    there is no negligible level."""
    if any(not math.isfinite(x) for x in (estimate, low, high)):
        return NOT_EVALUABLE
    inside = paper_value is not None and low <= paper_value <= high
    if side == 0:
        return REPRODUCED if inside else CONTRADICTED
    if margin is not None and mg.within(low, high, margin):
        return NEGLIGIBLE
    lo, hi = (low, high) if side > 0 else (-high, -low)  # now the paper says "> 0" (or ">= 0")
    excludes_side = hi <= 0 if strict else hi < 0
    reaches_zero = lo <= 0 if strict else lo < 0
    if excludes_side:
        return CONTRADICTED
    if reaches_zero:
        return INCONCLUSIVE
    return REPRODUCED if inside else DIRECTION_HOLDS


def bearing(level: str, side: int, strict: bool) -> str:
    """What verdict ``level`` says of the paper's claim (module docstring)."""
    if level == NEGLIGIBLE:
        return SUPPORTS if side < 0 and not strict else CONTRADICTS
    return BEARING_OF[level]


@dataclass(frozen=True)
class Part:
    """One estimand of a claim: ``values`` (B + 2,) = [paper value, estimate, B replicates]."""

    claim: str
    description: str
    values: np.ndarray
    side: int
    strict: bool = True
    p: float | None = None  # None: the bootstrap p (or none for an exact claim)
    unit: str = "pct"  # committed resolution (numerics.UNITS) of its values
    reading: str = ""  # the RMSE reading of an error estimand (Reading.name), else ""

    @property
    def margin_unit(self) -> str:
        """Its ``statistics.margins`` key (``margins.margin_unit``)."""
        return mg.margin_unit(self.unit, self.reading)


Entry = Callable[[str, str], np.ndarray]  # (display method, Table I column) -> (B + 2,)


def _action_load(e: Entry) -> list[Part]:
    return [Part("action_load", "Action: median % decrease in attempted transmissions vs Always",
                 e("Action", LOAD), +1)]


def _action_successful(e: Entry) -> list[Part]:
    return [Part("action_successful", "Action: median % decrease in attempted minus in successful "
                 "transmissions (pp)", e("Action", LOAD) - e("Action", DELIVERED), +1)]


@dataclass(frozen=True)
class Reading:
    """One reading of the paper's RMSE comparison (``analysis.RMSE_READINGS``)."""

    name: str  # "median" (Table I's) or "mean" (the text's)
    column: str  # its Table I column
    suffix: str  # of its claim ids: "" for the table's reading, "_mean" for the text's
    words: str  # how a description names it

    def part(self, claim: str, description: str, values: np.ndarray, side: int, strict: bool = True) -> Part:
        """A Part of this reading: claim id with the suffix, description with the reading's words."""
        note = {"median": "", "mean": MEAN_READING_NOTE}.get(self.name, FIELD_READING_NOTE)
        return Part(claim + self.suffix, description.format(rmse=self.words) + note, values, side, strict,
                    reading=self.name)


MEAN_READING_NOTE = "; text's reading (paper value: Table I's number, stated as a mean only for Action)"
FIELD_READING_NOTE = "; added reading, not the paper's metric (RMSE of the pooled mean over every valid point)"
READINGS = (
    Reading("median", analysis.RMSE_READINGS["median"], "", "median % RMSE increase"),
    Reading("mean", analysis.RMSE_READINGS["mean"], "_mean", "% change of the mean RMSE"),
    Reading("field_median", analysis.RMSE_READINGS["field_median"], "_field", "median % field-RMSE increase"),
    Reading("field_mean", analysis.RMSE_READINGS["field_mean"], "_field_mean", "% change of the mean field RMSE"),
)
READING_SUFFIX = {r.name: r.suffix for r in READINGS}


def _action_rmse(e: Entry) -> list[Part]:
    return [r.part("action_rmse", "Action: {rmse} vs Always (claim: <= 0)", e("Action", r.column), -1, strict=False)
            for r in READINGS]


def _reward_tradeoff(e: Entry) -> list[Part]:
    return [
        Part("reward_tradeoff_load", "Reward's median attempted decrease minus the larger of Action's "
             "and Ego-reward's (pp)", e("Reward", LOAD) - np.maximum(e("Action", LOAD), e("Ego-reward", LOAD)),
             +1),
    ] + [
        r.part("reward_tradeoff_rmse", "Reward's {rmse} minus the larger of Action's and Ego-reward's (pp)",
               e("Reward", r.column) - np.maximum(e("Action", r.column), e("Ego-reward", r.column)), +1)
        for r in READINGS
    ]


def _ego_tradeoff(e: Entry) -> list[Part]:
    load = Part("ego_tradeoff_load", "The smaller of Action's and Reward's median attempted decrease minus "
                "Ego-reward's (pp)", np.minimum(e("Action", LOAD), e("Reward", LOAD)) - e("Ego-reward", LOAD), +1)
    error = [r.part("ego_tradeoff_rmse", "Ego-reward: {rmse} vs Always", e("Ego-reward", r.column), +1)
             for r in READINGS]
    below = [r.part("ego_tradeoff_below_reward", "Reward's {rmse} minus Ego-reward's (pp)",
                    e("Reward", r.column) - e("Ego-reward", r.column), +1) for r in READINGS]
    return [load, *error, *below]


def _never_rmse(e: Entry) -> list[Part]:
    def largest_other(column):
        return np.maximum.reduce([e(m, column) for m in PROPOSED])

    return [r.part("never_rmse", "Never: {rmse} vs Always", e("Never", r.column), +1) for r in READINGS] + [
        r.part("never_rmse_largest", "Never's {rmse} minus the largest of Action's, Ego-reward's and Reward's (pp)",
               e("Never", r.column) - largest_other(r.column), +1)
        for r in READINGS
    ]


def _always_load(e: Entry) -> list[Part]:
    return [Part("always_load", "Always: mean attempted transmissions (claim: (N - 1) x steps in every run)",
                 e("Always", "attempted_mean"), 0, unit="count")]


PARTS = {
    "action_load": _action_load,
    "action_successful": _action_successful,
    "action_rmse": _action_rmse,
    "reward_tradeoff": _reward_tradeoff,
    "ego_tradeoff": _ego_tradeoff,
    "never_rmse": _never_rmse,
    "always_load": _always_load,
}
TREND_PARENT = "time_trends"  # not a claim of reported.yaml: the paper states them in its discussion


def _values(paper: float, estimate: float, replicates: np.ndarray) -> np.ndarray:
    return np.concatenate([[paper, estimate], replicates])


def _parts(reported: dict, cells: pd.DataFrame, steps: pd.DataFrame, context: dict,
           boot: inference.SeedBootstrap, hs: tuple[dict, np.ndarray]) -> list[tuple[str, Part]]:
    """(parent, part) for every estimand, in ``reported["claims"]`` order, then the time trends."""
    table = inference.table_one_replicates(cells, boot)
    paper_table = reported_table(reported)
    experiment = reported["experiment"]
    expected_always = (context.get("n_robots", experiment["n_robots"]) - 1) * context.get("steps", experiment["steps"])

    def entry(method: str, column: str) -> np.ndarray:
        paper = paper_table.loc[method, column] if method in paper_table.index else np.nan
        if (method, column) == ("Always", "attempted_mean"):
            paper = expected_always  # the claim is the structural count of this run, 120 in the paper's
        return _values(paper, *table.entry(method, column))

    out = []
    for parent in reported["claims"]:
        if parent == "handshake":
            summary, replicates = hs
            values = _values(np.nan, summary["mean_difference"], replicates)
            out.append((parent, Part("handshake", "Handshake minus no handshake: mean over seeds of the per-seed "
                                     "mean paired RMSE difference (Reward, Action)", values, -1,
                                     p=summary["sign_flip_p"], unit="rmse")))
        elif parent in PARTS:
            out += [(parent, part) for part in PARTS[parent](entry)]
        else:
            raise KeyError(f"reported.yaml claims: no estimand defined for claim {parent!r}")
    trends = [
        ("successful_trend", "successful", inference.TRANSMITTING_METHODS,
         "Slope of mean successful transmissions per step against step (all transmitting methods)"),
        ("attempted_trend", "attempted", inference.UTILITY_METHODS,
         "Slope of mean attempted transmissions per step against step (Action, Ego-reward, Reward)"),
    ]
    for claim, column, methods, text in trends:
        values = _values(np.nan, *inference.step_trend(steps, column, methods, boot))
        out.append((TREND_PARENT, Part(claim, text, values, -1, unit="count")))
    return out


def point_claims(point: str, cells: pd.DataFrame, steps: pd.DataFrame, reported: dict,
                 n_resamples: int = inference.N_RESAMPLES, seed: int = 0, context: dict | None = None,
                 matched: tuple = (), margins: dict | None = None) -> pd.DataFrame:
    """Every claim's estimand at one point: one row each, columns ``COLUMNS``.

    The claims in ``matched`` (the environment was chosen to match them) get the verdict
    ``MATCHED`` instead of their own. ``margins`` is config ``statistics.margins`` ({unit: δ},
    ``margins.MARGIN_UNITS``); without it no estimand is negligible and ``margin`` is NaN.

    ``cells`` and ``steps`` are the collected frames of the point (``analysis``),
    ``reported`` is paper/reported.yaml, ``context`` may give ``n_robots`` and
    ``steps`` (default: the paper's). ``paper_value`` is NaN where the paper gives
    none; ``ci_low <= estimate <= ci_high`` wherever the estimate is defined.
    """
    context = context or {}
    boot = inference.seed_bootstrap(cells["seed"], n_resamples, seed)
    hs = inference.handshake_over_seeds(cells, boot, seed)
    old = {c["id"]: c["verdict"] for c in evaluate_claims(
        reported, analysis.table_one(cells), hs[0]["paper_pairs"], context)}
    n_seeds = len(boot.seeds)
    rows = []
    for parent, part in _parts(reported, cells, steps, context, boot, hs):
        values = commit(part.values, part.unit)
        paper, estimate, replicates = values[0], values[1], values[2:]
        low, high = (commit(bound, part.unit) for bound in inference.percentile_ci(estimate, replicates))
        paper_value = None if math.isnan(paper) else float(paper)
        margin = None if margins is None or part.side == 0 else float(margins[part.margin_unit])
        level = MATCHED if part.claim in matched else verdict(
            estimate, low, high, paper_value, part.side, part.strict, margin)
        p = np.nan
        if level != NOT_EVALUABLE and part.side != 0:
            p = part.p if part.p is not None else inference.bootstrap_p(replicates, part.side, part.strict)
        rows.append({
            "point": point, "claim": part.claim, "parent": parent, "description": part.description,
            "reading": part.reading, "unit": part.unit,
            "paper_value": paper, "estimate": estimate, "ci_low": low, "ci_high": high, "p": p,
            "verdict": level, "direction_only_verdict": old.get(parent), "side": part.side,
            "strict": part.strict, "margin": math.nan if margin is None else margin,
            "bearing": bearing(level, part.side, part.strict), "n_seeds": n_seeds,
            "seeds_needed": mg.seeds_needed(estimate, low, high, margin or 0.0, n_seeds)
            if level == INCONCLUSIVE else math.nan,
        })
    frame = commit_columns(pd.DataFrame(rows), ["p"], "p")
    field = frame["reading"].str.startswith("field")
    frame["p_holm"] = np.nan
    for family in (~field, field):  # the paper's metric; the added field-error reading
        frame.loc[family, "p_holm"] = inference.holm(frame.loc[family, "p"])
    return commit_columns(frame, ["p_holm"], "p")[COLUMNS]


def claims_wide(claims: pd.DataFrame, column: str) -> pd.DataFrame:
    """``column`` of a multi-point claims frame as claims (rows) x points (columns), first-seen order.

    Raises ValueError if a (point, claim) appears twice.
    """
    if claims.duplicated(["point", "claim"]).any():
        raise ValueError("claims: a (point, claim) pair appears more than once")
    wide = claims.pivot(index="claim", columns="point", values=column)
    return wide.reindex(index=claims["claim"].unique(), columns=claims["point"].unique())
