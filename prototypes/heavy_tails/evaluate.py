"""A robust third statistic for the RMSE change, evaluated: the geometric mean of the paired ratios.

Usage: python prototypes/heavy_tails/evaluate.py STUDY_DIR [POINT ...] > out.md

For each point and each method against Always (no handshake), and for each error metric
(the paper's quantile RMSE and the added field RMSE), three statistics of the paired
changes, each with the study's 95% seed-bootstrap CI (same draws: statistics.seed 0,
2,000 resamples, msgutil.stats.inference):

- median: Table I's, the median over (set, seed) pairs of 100 (v / a - 1);
- mean: the text's, the change of the mean, 100 (mean v / mean a - 1), a ratio of means;
- geo: the geometric mean of the paired ratios, 100 (exp(mean log(v / a)) - 1).

It also gives each statistic's largest leave-one-seed-out shift (how far one seed moves
it), the measure of "a few pairs dominate". Nothing under src/ or workflow/ calls this.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd

from msgutil.stats import inference
from msgutil.stats.analysis import mean_change_pct, no_handshake, rmse_pairs

METHODS = ("action", "ego_reward", "reward", "never")


def _geo(values: np.ndarray, axis: int = 1) -> np.ndarray:
    """100 (exp(mean log ratio) - 1) over the finite ratios of each row."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return 100 * (np.exp(np.nanmean(np.log(values), axis=axis)) - 1)


def _mean(m: int):
    def reduce(values: np.ndarray, axis: int = 1) -> np.ndarray:
        halves = values.reshape(len(values), -1, 2 * m)
        return mean_change_pct(halves[..., :m], halves[..., m:], axis=(1, 2))
    return reduce


def statistics(pairs: pd.DataFrame, boot) -> dict:
    """{name: (estimate, low, high, largest leave-one-seed-out shift)} for one method's pairs."""
    seeds = boot.seeds
    value, always = (inference.seed_matrix(pairs, c, ["quantile_set"], seeds) for c in ("value", "always"))
    change = inference.seed_matrix(pairs, "pct_change", ["quantile_set"], seeds)
    m = value.shape[1]
    inputs = {"median": (change, np.nanmedian), "mean": (np.hstack([value, always]), _mean(m)),
              "geo": (value / always, _geo)}
    out = {}
    for name, (matrix, reduce) in inputs.items():
        estimate, replicates = inference.reduce_resampled(matrix, boot, reduce)
        low, high = inference.percentile_ci(estimate, replicates)
        loo = [float(reduce(np.delete(matrix, i, axis=0).reshape(1, -1), axis=1)[0]) for i in range(len(seeds))]
        out[name] = (estimate, low, high, float(np.max(np.abs(np.array(loo) - estimate))))
    return out


def main(study: Path, points: list[str]) -> None:
    rows = []
    for point in points:
        cells = pd.read_parquet(study / point / "collected/cells.parquet")
        base = no_handshake(cells)
        boot = inference.seed_bootstrap(base["seed"], 2000, 0)
        for metric in ("rmse", "field_rmse"):
            pairs = rmse_pairs(base, metric)
            for method in METHODS:
                own = pairs[pairs["method"] == method]
                for name, (est, lo, hi, shift) in statistics(own, boot).items():
                    rows.append({"point": point, "metric": metric, "method": method, "statistic": name,
                                 "estimate": est, "ci_low": lo, "ci_high": hi, "width": hi - lo,
                                 "loo_shift": shift})
    frame = pd.DataFrame(rows)
    print(frame.to_markdown(index=False, floatfmt=".2f"))
    wide = frame.pivot_table(index=["point", "metric", "method"], columns="statistic", values=["width", "loo_shift"])
    print()
    print("Medians over (point, metric, method) of the CI width and the leave-one-seed-out shift:")
    print(wide.median().to_frame("median").to_markdown(floatfmt=".2f"))
    ratio = (wide[("width", "geo")] / wide[("width", "mean")]).median()
    shift = (wide[("loo_shift", "geo")] / wide[("loo_shift", "mean")]).median()
    print(f"\nmedian width ratio geo / mean: {ratio:.2f}; median shift ratio geo / mean: {shift:.2f}")


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2:] or ["default", "team_matched", "gp_l20", "gp_l40"])
