"""Equivalence margins: the negligible verdict at its boundaries, what it says of each claim,
the seeds an undecided CI needs (against a brute-force oracle), and the margins' validation."""

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from msgutil.config import ConfigError, validate
from msgutil.stats import claims, margins
from test_claims import CONTEXT, REPORTED, paper_like

MARGINS = {"rmse_pct": 1.84, "load_pct": 10.0, "count": 0.01, "rmse": 5e-4}


@pytest.mark.parametrize("unit, reading, key", [
    ("pct", "median", "rmse_pct"), ("pct", "field_mean", "rmse_pct"), ("pct", "", "load_pct"),
    ("count", "", "count"), ("rmse", "", "rmse"),
])
def test_each_estimand_unit_has_its_margin(unit, reading, key):
    assert margins.margin_unit(unit, reading) == key


def test_a_unit_without_a_margin_is_an_error():
    with pytest.raises(ValueError, match="'p'"):
        margins.margin_unit("p", "")


@pytest.mark.parametrize("key", sorted(MARGINS))
def test_negligible_needs_the_ci_strictly_inside_the_margin_in_every_unit(key):
    """Two one-sided tests reject only when both bounds are strictly inside: a CI that touches
    ±δ is not negligible, one a hair inside is."""
    delta = MARGINS[key]
    inside = (0.25 * delta, -(1 - 1e-9) * delta, (1 - 1e-9) * delta)
    for ci in [(0.0, -delta, 0.5 * delta), (0.0, -0.5 * delta, delta), (0.0, -delta, delta)]:
        assert claims.verdict(*ci, None, +1, True, delta) == claims.INCONCLUSIVE
        assert not margins.within(ci[1], ci[2], delta)
    assert claims.verdict(*inside, None, +1, True, delta) == claims.NEGLIGIBLE
    assert claims.verdict(*inside, None, -1, False, delta) == claims.NEGLIGIBLE
    assert claims.verdict(*inside, None, +1, True) == claims.INCONCLUSIVE  # no margin: the old scale


@pytest.mark.parametrize("ci, paper, side, strict, expected", [
    ((0.5, 0.2, 0.8), None, +1, True, claims.NEGLIGIBLE),  # excludes 0, but no effect beyond δ = 1
    ((-0.5, -0.8, -0.2), None, +1, True, claims.NEGLIGIBLE),  # the other side of 0, also within δ
    ((0.5, 0.2, 1.2), None, +1, True, claims.DIRECTION_HOLDS),  # reaches past δ: the direction decides
    ((-0.5, -1.2, -0.2), None, +1, True, claims.CONTRADICTED),
    ((0.0, -1.5, 1.5), None, +1, True, claims.INCONCLUSIVE),
    ((0, 0, 0), -1.84, -1, False, claims.NEGLIGIBLE),  # a degenerate CI at 0
    ((120, 120, 120), 120, 0, True, claims.REPRODUCED),  # an exact count has no margin
])
def test_negligible_takes_precedence_over_the_direction(ci, paper, side, strict, expected):
    assert claims.verdict(*ci, paper, side, strict, 1.0) == expected


def test_what_negligible_means_for_each_claim_follows_its_direction():
    """A negligible effect supports "does not worsen" (side -1, not strict) and contradicts a
    claimed effect, whichever its sign; the other levels have one bearing each."""
    assert claims.bearing(claims.NEGLIGIBLE, -1, False) == claims.SUPPORTS
    assert claims.bearing(claims.NEGLIGIBLE, -1, True) == claims.CONTRADICTS
    assert claims.bearing(claims.NEGLIGIBLE, +1, True) == claims.CONTRADICTS
    for side in (-1, +1):
        assert claims.bearing(claims.REPRODUCED, side, True) == claims.SUPPORTS
        assert claims.bearing(claims.DIRECTION_HOLDS, side, True) == claims.SUPPORTS
        assert claims.bearing(claims.INCONCLUSIVE, side, True) == claims.UNDECIDED
        assert claims.bearing(claims.CONTRADICTED, side, True) == claims.CONTRADICTS
        assert claims.bearing(claims.NOT_EVALUABLE, side, True) == claims.NOT_JUDGED
    assert claims.bearing(claims.REPRODUCED, 0, True) == claims.SUPPORTS
    assert claims.bearing(claims.CONTRADICTED, 0, True) == claims.CONTRADICTS
    assert claims.bearing(claims.MATCHED, +1, True) == claims.NOT_JUDGED


def test_only_the_does_not_worsen_claims_read_negligible_as_support():
    """On paper-like data: every estimand's direction, and so its reading of negligible, as the
    study report lists it; only Action's RMSE estimands say "does not worsen"."""
    reported = yaml.safe_load(REPORTED.read_text())
    frame = claims.point_claims("p", *paper_like(seeds=range(4)), reported, 200, 0, CONTEXT, margins=MARGINS)
    supports = {r.claim for r in frame.itertuples() if r.side != 0
                and claims.bearing(claims.NEGLIGIBLE, r.side, r.strict) == claims.SUPPORTS}
    assert supports == {"action_rmse", "action_rmse_mean", "action_rmse_field", "action_rmse_field_mean"}
    by_claim = frame.set_index("claim")
    assert by_claim.loc["handshake", "margin"] == MARGINS["rmse"]
    assert by_claim.loc["action_load", "margin"] == MARGINS["load_pct"]
    assert by_claim.loc["never_rmse_field", "margin"] == MARGINS["rmse_pct"]
    assert by_claim.loc["successful_trend", "margin"] == MARGINS["count"]
    assert math.isnan(by_claim.loc["always_load", "margin"])  # exact
    assert (frame["n_seeds"] == 4).all()
    assert frame.loc[frame["verdict"] != claims.INCONCLUSIVE, "seeds_needed"].isna().all()


def _decided(estimate, low, high, margin, n, n_new):
    s = math.sqrt(n / n_new)
    lo, hi = estimate - (estimate - low) * s, estimate + (high - estimate) * s
    return lo > 0 or hi < 0 or (-margin < lo and hi < margin)


def _brute_force_seeds(estimate, low, high, margin, n, limit=200_000):
    """The oracle: the first n' at which the shrunk CI decides, by counting up."""
    for n_new in range(n, limit):
        if _decided(estimate, low, high, margin, n, n_new):
            return n_new
    return math.inf


@pytest.mark.parametrize("estimate, low, high, margin, n, expected", [
    (1.0, -1.0, 3.0, 1.5, 30, 121),  # excludes 0 once the lower half-width 2 shrinks below 1: n' > 120
    (0.1, -1.0, 1.2, 1.1, 30, 37),  # fits in ±1.1 once the upper half-width shrinks below 1.0 / 1.1 of itself
    (0.0, -1.0, 1.0, 0.5, 30, 121),  # centred on 0: only the margin can decide
    (0.0, -1.0, 1.0, 0.0, 30, math.inf),  # on 0 with no margin: never
    (-2.0, -5.0, 1.0, 1.0, 10, 23),  # excludes 0 from below: upper half-width 3 -> under 2, n' > 22.5
])
def test_seeds_needed_closed_form(estimate, low, high, margin, n, expected):
    assert margins.seeds_needed(estimate, low, high, margin, n) == expected
    assert _brute_force_seeds(estimate, low, high, margin, n) == expected


def test_seeds_needed_matches_the_brute_force_oracle():
    rng = np.random.default_rng(7)
    for _ in range(300):
        n = int(rng.integers(3, 60))
        estimate = float(rng.normal(0, 2))
        low, high = estimate - float(rng.exponential(3)), estimate + float(rng.exponential(3))
        margin = float(rng.exponential(1.5))
        if low > 0 or high < 0 or (-margin < low and high < margin):
            continue  # decided already: not asked
        expected = _brute_force_seeds(estimate, low, high, margin, n, limit=20_000)
        got = margins.seeds_needed(estimate, low, high, margin, n)
        if math.isinf(expected):
            assert got > 20_000
        else:
            assert got == expected, (estimate, low, high, margin, n)


def test_seeds_needed_is_undefined_for_an_undefined_estimate():
    assert math.isnan(margins.seeds_needed(math.nan, -1.0, 1.0, 0.5, 10))


def test_reach_text_says_what_is_out_of_reach():
    assert margins.reach_text(121.0) == "121"
    assert margins.reach_text(5000.0) == "5,000 (out of reach)"
    assert margins.reach_text(math.inf).startswith("never")


@pytest.mark.parametrize("bad, match", [
    ({**MARGINS, "rmse_pct": 0}, r"statistics\.margins\.rmse_pct: 0 is less than or equal to the minimum"),
    ({**MARGINS, "load_pct": -1.0}, r"statistics\.margins\.load_pct: -1\.0 is less than or equal"),
    ({k: v for k, v in MARGINS.items() if k != "count"}, r"statistics\.margins: 'count' is a required property"),
    ({**MARGINS, "watts": 2.0}, r"unknown config key statistics\.margins\.watts"),
    ({**MARGINS, "rmse": "small"}, r"statistics\.margins\.rmse: 'small' is not of type 'number'"),
])
def test_a_bad_margin_fails_validation_naming_the_key(bad, match):
    with pytest.raises(ConfigError, match=match):
        validate({"statistics": {"margins": bad}})


def test_the_default_margins_are_the_documented_ones():
    config = yaml.safe_load((Path(__file__).parents[1] / "config/config.yaml").read_text())
    assert validate({})["statistics"]["margins"] == MARGINS == config["statistics"]["margins"]
