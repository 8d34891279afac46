"""The paper's claims at one study point: estimate, seed-bootstrap CI, one-sided p, verdict.

Each claim of ``paper/reported.yaml`` (``claims``) becomes one or more single
estimands (``PARTS``), plus the seed-level handshake (for the ``handshake`` claim)
and the two time trends the paper states. All estimands of a point are computed
on the same seed resamples (``msgutil.stats.inference``).

Verdicts (``verdict``) separate size from direction. ``side`` is the paper's
direction: +1 (estimand > 0), -1 (< 0; "does not worsen" claims, ``strict=False``,
accept <= 0) or 0 (an exact count). With the 95% CI [lo, hi]:

- not evaluable: the estimate or the CI is NaN (a method or pair is missing);
- contradicted: the CI lies wholly outside the paper's direction (side +1: hi <= 0;
  side -1: lo >= 0, or lo > 0 when not strict);
- inconclusive: otherwise, if the CI reaches 0 (whether or not it holds the paper's value);
- reproduced: the CI is on the paper's side and holds the paper's value;
- direction holds: the CI is on the paper's side, but the paper's value is outside
  it or the paper gives none (handshake over seeds, time trends: this is their top level).

An exact claim (Always attempts (N - 1) x steps in every run) is reproduced when the
CI holds that count (a degenerate CI [120, 120] holds 120) and contradicted otherwise.

p is one-sided in the paper's direction: the percentile-bootstrap p
(``inference.bootstrap_p``) for every estimand except the handshake, which uses the
sign-flip test over seeds (``inference.sign_flip_p``); an exact claim has none.
``p_holm`` is Holm-adjusted over the claims of the point that have a p.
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
from msgutil.stats import analysis, inference
from msgutil.stats.analysis import TABLE_COLUMNS, format_number

REPRODUCED, DIRECTION_HOLDS = "reproduced", "direction holds"
INCONCLUSIVE, CONTRADICTED, NOT_EVALUABLE = "inconclusive", "contradicted", "not evaluable"
MATCHED = "matched by construction"  # an estimand the environment was chosen to match (match_team)
VERDICTS = (REPRODUCED, DIRECTION_HOLDS, INCONCLUSIVE, CONTRADICTED, NOT_EVALUABLE, MATCHED)
UNJUDGED = (NOT_EVALUABLE, MATCHED)  # verdicts left out of every count of where a claim holds
HOLDS = (REPRODUCED, DIRECTION_HOLDS)

# The paper's claims as the replication report judges them: direction-only verdicts from the
# regenerated Table I and Wilcoxon test (RULES, evaluate_claims), defined here, below both reports.
SUPPORTED, PARTLY, NOT_SUPPORTED = "supported", "partly", "not supported"
PROPOSED = ("Action", "Ego-reward", "Reward")
LOAD = "attempted_median_decrease_pct"
DELIVERED = "successful_median_decrease_pct"
ERROR = "rmse_median_increase_pct"
ACTION_LOAD_TOLERANCE_PP = 10.0

RULES = {
    "action_load": (
        "supported if Action's median attempted decrease is > 0 and within "
        f"{ACTION_LOAD_TOLERANCE_PP:g} percentage points of the paper's value; partly if it is > 0 "
        "but further away; not supported if <= 0."
    ),
    "action_successful": (
        "supported if Action's median decrease in successful transmissions is smaller than "
        "its median decrease in attempted ones; not supported otherwise."
    ),
    "action_rmse": (
        "supported if Action's median RMSE change is <= 0; partly if it is > 0 but the smallest "
        "of Action, Ego-reward and Reward; not supported otherwise."
    ),
    "reward_tradeoff": (
        "two conditions: (a) Reward's median attempted decrease is the largest of Action, "
        "Ego-reward and Reward; (b) Reward's median RMSE increase is > 0 and the largest of the "
        "three. supported if both hold, partly if one holds, not supported if neither."
    ),
    "ego_tradeoff": (
        "two conditions: (a) Ego-reward's median attempted decrease is the smallest of Action, "
        "Ego-reward and Reward; (b) 0 < Ego-reward's median RMSE increase < Reward's. "
        "supported if both hold, partly if one holds, not supported if neither."
    ),
    "never_rmse": (
        "supported if Never's median RMSE increase is > 0 and the largest of all methods; "
        "partly if it is > 0 but not the largest; not supported if <= 0."
    ),
    "always_load": (
        "supported if Always's attempted mean equals (N - 1) x steps of this run and its sd is 0; "
        "not supported otherwise."
    ),
    "handshake": (
        "uses the headline zero handling. supported if the direction is 'handshake lower' "
        "(median non-zero paired difference, handshake - no handshake, < 0) and p <= 0.05; "
        "partly if the direction is 'handshake lower' but p > 0.05; not supported otherwise."
    ),
}
GENERAL_RULE = (
    "A claim whose inputs are missing or undefined (method absent, NaN) is "
    f"'{NOT_EVALUABLE}'. Verdicts judge directions and orderings, not absolute values, "
    "except where a rule names a tolerance or an exact count."
)


def _value(table: pd.DataFrame, method: str, column: str) -> float:
    """``table.loc[method, column]`` as float; NaN when the method is absent."""
    return float(table.loc[method, column]) if method in table.index else math.nan


def _two_conditions(a: bool, b: bool) -> str:
    return {2: SUPPORTED, 1: PARTLY, 0: NOT_SUPPORTED}[int(a) + int(b)]


def _pct(x: float) -> str:
    return "n/a" if math.isnan(x) else f"{x:+.2f}%"


def evaluate_claims(reported: dict, table: pd.DataFrame, stats: dict, context: dict) -> list[dict]:
    """One dict per claim in ``reported["claims"]`` order: ``id, claim, paper, regenerated, verdict``."""
    paper = reported["table_one"]
    load = {m: _value(table, m, LOAD) for m in PROPOSED}
    error = {m: _value(table, m, ERROR) for m in PROPOSED}
    results = {}

    x = load["Action"]
    ref = paper["Action"][LOAD]
    results["action_load"] = (
        f"{ref:.2f}%",
        f"{x:.2f}%",
        NOT_EVALUABLE if math.isnan(x) else
        (SUPPORTED if x > 0 and abs(x - ref) <= ACTION_LOAD_TOLERANCE_PP
         else PARTLY if x > 0 else NOT_SUPPORTED),
    )

    delivered = _value(table, "Action", DELIVERED)
    results["action_successful"] = (
        f"{paper['Action'][DELIVERED]:.2f}% vs {ref:.2f}%",
        f"{delivered:.2f}% vs {x:.2f}%",
        NOT_EVALUABLE if math.isnan(delivered) or math.isnan(x) else
        (SUPPORTED if delivered < x else NOT_SUPPORTED),
    )

    e = error["Action"]
    any_nan = any(math.isnan(v) for v in error.values())
    results["action_rmse"] = (
        _pct(paper["Action"][ERROR]),
        _pct(e),
        NOT_EVALUABLE if any_nan else
        (SUPPORTED if e <= 0 else PARTLY if e == min(error.values()) else NOT_SUPPORTED),
    )

    three_nan = any_nan or any(math.isnan(v) for v in load.values())
    results["reward_tradeoff"] = (
        f"decrease {paper['Reward'][LOAD]:.2f}%, RMSE {_pct(paper['Reward'][ERROR])}",
        f"decrease {load['Reward']:.2f}%, RMSE {_pct(error['Reward'])}",
        NOT_EVALUABLE if three_nan else _two_conditions(
            load["Reward"] == max(load.values()),
            error["Reward"] > 0 and error["Reward"] == max(error.values()),
        ),
    )
    results["ego_tradeoff"] = (
        f"decrease {paper['Ego-reward'][LOAD]:.2f}%, RMSE {_pct(paper['Ego-reward'][ERROR])}",
        f"decrease {load['Ego-reward']:.2f}%, RMSE {_pct(error['Ego-reward'])}",
        NOT_EVALUABLE if three_nan else _two_conditions(
            load["Ego-reward"] == min(load.values()),
            0 < error["Ego-reward"] < error["Reward"],
        ),
    )

    never = _value(table, "Never", ERROR)
    others = table[ERROR].drop(index="Never", errors="ignore").dropna()
    results["never_rmse"] = (
        _pct(paper["Never"][ERROR]),
        _pct(never),
        NOT_EVALUABLE if math.isnan(never) else
        (SUPPORTED if never > 0 and (others.empty or never >= others.max())
         else PARTLY if never > 0 else NOT_SUPPORTED),
    )

    experiment = reported["experiment"]
    n_robots = context.get("n_robots", experiment["n_robots"])
    steps = context.get("steps", experiment["steps"])
    expected = (n_robots - 1) * steps
    mean, sd = _value(table, "Always", "attempted_mean"), _value(table, "Always", "attempted_sd")
    results["always_load"] = (
        f"({paper['Always']['attempted_mean']:g}, {paper['Always']['attempted_sd']:g})",
        f"({mean:g}, {sd:g}); expected {expected}",
        NOT_EVALUABLE if math.isnan(mean) else
        (SUPPORTED if mean == expected and (sd == 0 or math.isnan(sd)) else NOT_SUPPORTED),
    )

    headline = stats.get(stats.get("headline", ""), {})
    p = headline.get("p")
    p = math.nan if p is None else p
    lower = stats.get("direction") == "handshake lower"
    hs = reported["handshake_wilcoxon"]
    results["handshake"] = (
        f"T = {hs['T']}, p <= {hs['p_max']}",
        f"T = {format_number(headline.get('T'))}, p = {format_number(p, '.3g')} ({stats.get('headline')}), "
        f"{stats.get('direction')}",
        NOT_EVALUABLE if math.isnan(p) else
        (SUPPORTED if lower and p <= 0.05 else PARTLY if lower else NOT_SUPPORTED),
    )

    return [
        {"id": cid, "claim": text, "paper": results[cid][0], "regenerated": results[cid][1],
         "verdict": results[cid][2]}
        for cid, text in reported["claims"].items()
    ]


def reported_table(reported: dict) -> pd.DataFrame:
    """The paper's Table I from ``reported["table_one"]``, shaped like ``table_one`` output.

    The text's mean RMSE reading carries the table's numbers (the paper prints one number
    per method; the text calls Action's a mean); the share of changed pairs is not given.
    """
    rows = reported["table_one"]
    frame = pd.DataFrame.from_dict(rows, orient="index", dtype=float).reindex(columns=TABLE_COLUMNS)
    frame[analysis.RMSE_READINGS["mean"]] = frame[analysis.RMSE_READINGS["median"]]
    frame.index.name = "method"
    return frame


COLUMNS = ["point", "claim", "parent", "description", "reading", "unit", "paper_value", "estimate", "ci_low",
           "ci_high", "p", "p_holm", "verdict", "direction_only_verdict"]


def verdict(estimate: float, low: float, high: float, paper_value: float | None,
            side: int, strict: bool = True) -> str:
    """The four-level verdict (module docstring) of one estimand's CI [low, high]."""
    if any(not math.isfinite(x) for x in (estimate, low, high)):
        return NOT_EVALUABLE
    inside = paper_value is not None and low <= paper_value <= high
    if side == 0:
        return REPRODUCED if inside else CONTRADICTED
    lo, hi = (low, high) if side > 0 else (-high, -low)  # now the paper says "> 0" (or ">= 0")
    excludes_side = hi <= 0 if strict else hi < 0
    reaches_zero = lo <= 0 if strict else lo < 0
    if excludes_side:
        return CONTRADICTED
    if reaches_zero:
        return INCONCLUSIVE
    return REPRODUCED if inside else DIRECTION_HOLDS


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
        note = "" if self.name == "median" else MEAN_READING_NOTE
        return Part(claim + self.suffix, description.format(rmse=self.words) + note, values, side, strict,
                    reading=self.name)


MEAN_READING_NOTE = "; text's reading (paper value: Table I's number, stated as a mean only for Action)"
READINGS = (
    Reading("median", analysis.RMSE_READINGS["median"], "", "median % RMSE increase"),
    Reading("mean", analysis.RMSE_READINGS["mean"], "_mean", "% change of the mean RMSE"),
)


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
                 matched: tuple = ()) -> pd.DataFrame:
    """Every claim's estimand at one point: one row each, columns ``COLUMNS``.

    The claims in ``matched`` (the environment was chosen to match them) get the verdict
    ``MATCHED`` instead of their four-level one.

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
    rows = []
    for parent, part in _parts(reported, cells, steps, context, boot, hs):
        values = commit(part.values, part.unit)
        paper, estimate, replicates = values[0], values[1], values[2:]
        low, high = (commit(bound, part.unit) for bound in inference.percentile_ci(estimate, replicates))
        paper_value = None if math.isnan(paper) else float(paper)
        level = MATCHED if part.claim in matched else verdict(estimate, low, high, paper_value, part.side, part.strict)
        p = np.nan
        if level != NOT_EVALUABLE and part.side != 0:
            p = part.p if part.p is not None else inference.bootstrap_p(replicates, part.side, part.strict)
        rows.append({
            "point": point, "claim": part.claim, "parent": parent, "description": part.description,
            "reading": part.reading, "unit": part.unit,
            "paper_value": paper, "estimate": estimate, "ci_low": low, "ci_high": high, "p": p,
            "verdict": level, "direction_only_verdict": old.get(parent),
        })
    frame = commit_columns(pd.DataFrame(rows), ["p"], "p")
    frame["p_holm"] = inference.holm(frame["p"])
    return commit_columns(frame, ["p_holm"], "p")[COLUMNS]


def claims_wide(claims: pd.DataFrame, column: str) -> pd.DataFrame:
    """``column`` of a multi-point claims frame as claims (rows) x points (columns), first-seen order.

    Raises ValueError if a (point, claim) appears twice.
    """
    if claims.duplicated(["point", "claim"]).any():
        raise ValueError("claims: a (point, claim) pair appears more than once")
    wide = claims.pivot(index="claim", columns="point", values=column)
    return wide.reindex(index=claims["claim"].unique(), columns=claims["point"].unique())
