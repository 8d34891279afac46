"""The claims map: every estimand (rows, by display name with its unit) at every study point
(columns), coloured by what its verdict says of the paper's claim.

Colours are the colour-blind palette's blue (the claim holds) and vermillion (it fails),
light and hatched where the verdict is *negligible*, so a row shows what negligible means
for it: blue where it supports a "does not worsen" claim, vermillion where it contradicts a
claimed effect. Points whose estimands ran with more seeds (the second stage) carry their
seeds under their name. ``claims`` is a multi-point claims frame (``claims.point_claims``
output concatenated, as results/study/claims.csv).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import pandas as pd
from matplotlib.patches import Patch, Rectangle

from msgutil.reports.plots import STYLE, _figure, _save
from msgutil.stats import claims as cl

LEVELS = {  # (verdict, bearing) -> colour, hatch, legend label
    (cl.REPRODUCED, cl.SUPPORTS): ("#0173b2", "", "reproduced (the CI holds the paper's value)"),
    (cl.DIRECTION_HOLDS, cl.SUPPORTS): ("#56b4e9", "", "direction holds"),
    (cl.NEGLIGIBLE, cl.SUPPORTS): ("#cde6f7", "///", "negligible: supports (no worsening beyond ±δ)"),
    (cl.NEGLIGIBLE, cl.CONTRADICTS): ("#f6d0b8", "///", "negligible: contradicts (no effect beyond ±δ)"),
    (cl.CONTRADICTED, cl.CONTRADICTS): ("#d55e00", "", "contradicted"),
    (cl.INCONCLUSIVE, cl.UNDECIDED): ("#ffffff", "..", "inconclusive (undecided)"),
    (cl.NOT_EVALUABLE, cl.NOT_JUDGED): ("#bdbdbd", "", "not evaluable"),
    (cl.MATCHED, cl.NOT_JUDGED): ("#949494", "xx", "matched by construction (not counted)"),
}
# A claim's parent -> its display name and unit; readings add their name.
NAMES = {
    "action_load": "Action: load cut (%)",
    "action_successful": "Action: attempted minus successful cut (pp)",
    "action_rmse": "Action: RMSE change (%)",
    "reward_tradeoff_load": "Reward's load cut minus the larger other's (pp)",
    "reward_tradeoff_rmse": "Reward's RMSE change minus the larger other's (pp)",
    "ego_tradeoff_load": "Smaller other's load cut minus Ego-reward's (pp)",
    "ego_tradeoff_rmse": "Ego-reward: RMSE change (%)",
    "ego_tradeoff_below_reward": "Reward's RMSE change minus Ego-reward's (pp)",
    "never_rmse": "Never: RMSE change (%)",
    "never_rmse_largest": "Never's RMSE change minus the largest other's (pp)",
    "always_load": "Always: attempted transmissions (count)",
    "handshake": "Handshake: RMSE difference (field units)",
    "successful_trend": "Successful per step: slope (per step²)",
    "attempted_trend": "Attempted per step: slope (per step²)",
}
READING_NAMES = {"median": "Table I's", "mean": "mean", "field_median": "field, median", "field_mean": "field, mean"}


def label(row) -> str:
    """An estimand's row label: its display name and unit, with its RMSE reading where it has one."""
    reading = row["reading"] if isinstance(row["reading"], str) else None
    stem = row["claim"].removesuffix(cl.READING_SUFFIX[reading]) if reading else row["claim"]
    name = NAMES.get(stem, stem)
    return f"{name} · {READING_NAMES.get(reading, reading)}" if reading else name


def column_labels(claims: pd.DataFrame) -> list[str]:
    """Each point's name, with its seeds under it where they exceed the fewest of any point."""
    seeds = claims.groupby("point", sort=False)["n_seeds"].max()
    fewest = seeds.min()
    return [f"{p}\n★ {n:.0f} seeds" if n > fewest else p for p, n in seeds.items()]


def draw(claims: pd.DataFrame, stem) -> tuple[Path, Path]:
    """The claims map of ``claims`` (module docstring), as PDF and PNG at ``stem``."""
    verdicts = cl.claims_wide(claims, "verdict")
    bearings = cl.claims_wide(claims, "bearing")
    rows = claims.drop_duplicates("claim").set_index("claim").reindex(verdicts.index).reset_index()
    n_claims, n_points = verdicts.shape
    with matplotlib.rc_context(STYLE | {"hatch.linewidth": 0.6, "hatch.color": "0.45"}):
        fig = _figure(figsize=(6.0 + 0.42 * n_points, 2.6 + 0.34 * n_claims))
        ax = fig.subplots()
        for i in range(n_claims):
            for j in range(n_points):
                level = (verdicts.iloc[i, j], bearings.iloc[i, j])
                if not isinstance(level[0], str):
                    continue  # the point lacks this estimand
                colour, hatch, _ = LEVELS.get(level, ("#ffffff", "", ""))
                ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, facecolor=colour, hatch=hatch,
                                       edgecolor="white", linewidth=1.0))
        ax.set_xlim(-0.5, n_points - 0.5)
        ax.set_ylim(n_claims - 0.5, -0.5)
        ax.set_xticks(range(n_points), column_labels(claims), rotation=60, ha="right", fontsize=11)
        ax.set_yticks(range(n_claims), [label(r) for r in rows.to_dict("records")], fontsize=11)
        ax.grid(False)
        used = set(zip(claims["verdict"], claims["bearing"]))
        handles = [Patch(facecolor=c, hatch=h, edgecolor="0.5", label=name)
                   for key, (c, h, name) in LEVELS.items() if key in used]
        fig.legend(handles=handles, loc="outside upper center", ncols=2, frameon=False, fontsize=11)
        return _save(fig, stem)
