"""The claims map's labels, marks and palette (msgutil.reports.claims_map)."""

from pathlib import Path

import pandas as pd

from msgutil.reports import claims_map
from msgutil.stats import claims as cl

CLAIMS = pd.read_csv(Path(__file__).resolve().parents[1] / "results" / "study" / "claims.csv")


def test_every_row_has_a_display_name_with_its_unit_and_reading():
    rows = CLAIMS.drop_duplicates("claim").to_dict("records")
    labels = [claims_map.label(r) for r in rows]
    assert len(set(labels)) == len(labels)  # one label per estimand
    for row, text in zip(rows, labels):
        assert row["claim"] not in text and "(" in text and ")" in text, text  # a name, not the id; a unit
        if isinstance(row["reading"], str):
            assert text.endswith(claims_map.READING_NAMES[row["reading"]])


def test_negligible_is_marked_by_what_it_says_of_the_claim_in_distinct_colours():
    used = set(zip(CLAIMS["verdict"], CLAIMS["bearing"]))
    assert used <= set(claims_map.LEVELS), used - set(claims_map.LEVELS)  # every cell has its colour
    supports = claims_map.LEVELS[(cl.NEGLIGIBLE, cl.SUPPORTS)]
    contradicts = claims_map.LEVELS[(cl.NEGLIGIBLE, cl.CONTRADICTS)]
    assert supports[0] != contradicts[0] and supports[1] and contradicts[1]  # colours differ, both hatched
    assert len({c for c, _, _ in claims_map.LEVELS.values()}) == len(claims_map.LEVELS)


def test_the_points_with_a_second_stage_carry_their_seeds():
    labels = dict(zip(CLAIMS["point"].unique(), claims_map.column_labels(CLAIMS)))
    seeds = CLAIMS.groupby("point")["n_seeds"].max()
    for point, text in labels.items():
        assert (f"★ {seeds[point]:.0f} seeds" in text) == (seeds[point] > seeds.min())
    assert sum("★" in t for t in labels.values()) == int((seeds > seeds.min()).sum()) > 0
