"""Published per-seed data (msgutil.experiment.published): the manifest's checks of the tables
and of the calibration files name the file, published and simulated cells merge into the table
a full collect writes, publishing records what it copied."""

from __future__ import annotations

import io
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from msgutil.config import load
from msgutil.experiment import published
from msgutil.experiment.cells import CELL_KEYS, cells
from msgutil.files import write_json

CONFIG = {"experiment": {"quantile_sets": {"quartiles": [0.25, 0.5, 0.75], "extrema": [0.0, 1.0]},
                         "methods": ["always", "never", "action"], "handshake": [False, True], "seeds": [0, 1, 2],
                         "controls": ["distance"], "custom_methods": {}}}


def collected(config: dict, rng: np.random.Generator) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Cells and steps in the shape ``collect.collect`` writes, one per cell of ``config``, two steps each."""
    order = cells(config)
    cell_rows = pd.DataFrame({
        "method": [c.method for c in order], "quantile_set": [c.quantile_set for c in order],
        "seed": [c.seed for c in order], "handshake": [c.handshake for c in order],
        "threshold": rng.random(len(order)), "attempted": rng.integers(0, 9, len(order)),
        "successful": rng.integers(0, 9, len(order)), "rmse": rng.random(len(order)),
        "field_rmse": rng.random(len(order)),
    })
    steps = cell_rows[CELL_KEYS].loc[np.repeat(np.arange(len(order)), 2)].reset_index(drop=True)
    steps = steps.assign(step=np.tile([0, 1], len(order)), utility=rng.random(2 * len(order)),
                         sent=rng.integers(0, 2, 2 * len(order)).astype(bool))
    return cell_rows, steps


def parquet_bytes(frame: pd.DataFrame) -> bytes:
    buffer = io.BytesIO()
    frame.to_parquet(buffer, index=False)
    return buffer.getvalue()


def seeds_of(tables, seeds):
    return tuple(t[t["seed"].isin(seeds)].reset_index(drop=True) for t in tables)


def test_published_and_simulated_seeds_merge_into_the_full_collect_byte_for_byte():
    full = collected(CONFIG, np.random.default_rng(0))
    old, new = seeds_of(full, [0, 2]), seeds_of(full, [1])
    cells_, steps = published.merge(old, new, cells(CONFIG))
    pd.testing.assert_frame_equal(cells_, full[0])
    pd.testing.assert_frame_equal(steps, full[1])
    assert parquet_bytes(cells_) == parquet_bytes(full[0]) and parquet_bytes(steps) == parquet_bytes(full[1])


def test_merge_leaves_out_published_seeds_the_config_does_not_run_and_refuses_a_gap():
    full = collected(CONFIG, np.random.default_rng(2))
    fewer = CONFIG | {"experiment": CONFIG["experiment"] | {"seeds": [0, 1]}}
    cells_, _ = published.merge(full, tuple(t.iloc[:0] for t in full), cells(fewer))
    pd.testing.assert_frame_equal(cells_, seeds_of(full, [0, 1])[0])
    with pytest.raises(ValueError, match="do not make the root's"):
        published.merge(seeds_of(full, [0]), seeds_of(full, [2]), cells(CONFIG))  # seed 1 in neither


def test_unpublished_runs_only_the_other_seeds():
    rest = published.unpublished(CONFIG, [0, 2])
    assert rest["experiment"]["seeds"] == [1] and CONFIG["experiment"]["seeds"] == [0, 1, 2]
    assert {c.seed for c in cells(rest)} == {1}


def test_config_hash_ignores_seeds_and_non_cell_sections_but_not_a_cell_setting():
    config = load()
    base = published.config_hash(config)
    more_seeds = config | {"experiment": config["experiment"] | {"seeds": list(range(99))}}
    other_stats = config | {"statistics": config["statistics"] | {"n_resamples": 5000}}
    other_budget = config | {"mission": config["mission"] | {"budget": config["mission"]["budget"] + 1}}
    assert published.config_hash(more_seeds) == base == published.config_hash(other_stats)
    assert published.config_hash(other_budget) != base
    assert published.config_hash(config, {"mine": "abc"}) != base  # a user's method's source counts


@pytest.fixture
def a_published_root(tmp_path, monkeypatch):
    """A root results/study/x with collected tables and provenance, published into the manifest."""
    monkeypatch.chdir(tmp_path)
    root = "results/study/x"
    cells_, steps = collected(CONFIG, np.random.default_rng(3))
    (tmp_path / root / "collected").mkdir(parents=True)
    cells_.to_parquet(f"{root}/collected/cells.parquet", index=False)
    steps.to_parquet(f"{root}/collected/steps.parquet", index=False)
    write_json(published.provenance(published.config_hash(CONFIG), cells_), f"{root}/collected/provenance.json")
    (tmp_path / root / "calibration").mkdir()
    for name in ("gp.yaml", "thresholds.yaml"):
        (tmp_path / root / "calibration" / name).write_text(f"{name}: 1\n")
    manifest = tmp_path / "results/study" / published.MANIFEST
    entry = published.publish(manifest, root)
    return manifest, root, entry


def test_publish_records_its_copies_and_the_check_accepts_them(a_published_root):
    manifest, root, entry = a_published_root
    assert entry["seeds"] == [0, 1, 2] and entry["cells"]["rows"] == len(cells(CONFIG))
    assert entry["steps"]["rows"] == 2 * len(cells(CONFIG))
    assert sorted(entry["calibration"]) == ["calibration/gp.yaml", "calibration/thresholds.yaml"]
    assert (pd.read_parquet(published.table_path(root, "cells")).equals(pd.read_parquet(f"{root}/collected/cells.parquet")))
    assert published.published_seeds(manifest, {root: (CONFIG, None), "results/study/y": (CONFIG, None)}) == \
        ({root: [0, 1, 2]}, {})


@pytest.mark.parametrize("name", ["published/steps.parquet", "calibration/thresholds.yaml"])
def test_a_missing_published_file_fails_naming_it(a_published_root, name):
    manifest, root, _ = a_published_root
    Path(root, name).unlink()
    with pytest.raises(published.PublishedDataError, match=rf"results/study/x/{name}: .* is missing"):
        published.published_seeds(manifest, {root: (CONFIG, None)})


@pytest.mark.parametrize("damage", ["truncate", "edit"])
@pytest.mark.parametrize("name", ["published/cells.parquet", "calibration/gp.yaml"])
def test_a_truncated_or_edited_published_file_fails_naming_it(a_published_root, name, damage):
    manifest, root, _ = a_published_root
    path = Path(root, name)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2] if damage == "truncate" else data[:-9] + b"x" + data[-8:])
    with pytest.raises(published.PublishedDataError, match=rf"results/study/x/{name}: .*truncated or edited"):
        published.published_seeds(manifest, {root: (CONFIG, None)})


def test_an_entry_without_its_calibration_fails_naming_the_root(a_published_root):
    manifest, root, entry = a_published_root
    write_json({root: {k: v for k, v in entry.items() if k != "calibration"}}, manifest)
    with pytest.raises(published.PublishedDataError, match=r"entry of results/study/x records no calibration"):
        published.published_seeds(manifest, {root: (CONFIG, None)})


def test_data_from_another_configuration_is_set_aside_naming_the_file_and_both_hashes(a_published_root):
    manifest, root, entry = a_published_root
    other = CONFIG | {"experiment": CONFIG["experiment"] | {"methods": ["always", "never"]}}
    Path(published.table_path(root, "steps")).unlink()  # its files are not read: no error for them
    seeds, stale = published.published_seeds(manifest, {root: (other, None)})
    assert seeds == {} and list(stale) == [root]
    message = stale[root]
    assert message.startswith("results/study/x/published/cells.parquet: made with another configuration")
    assert entry["config_sha256"] in message and published.config_hash(other) in message
    assert "compute.use_published: false" in message


def test_publishing_a_root_without_a_finished_run_names_the_missing_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(published.PublishedDataError, match=r"results/study/z/collected/cells.parquet: not found"):
        published.publish(tmp_path / published.MANIFEST, "results/study/z")


def test_publishing_a_root_without_its_calibration_names_the_root(a_published_root):
    manifest, root, _ = a_published_root
    shutil.rmtree(Path(root, "calibration"))
    with pytest.raises(published.PublishedDataError, match=r"results/study/x: none of its calibration files"):
        published.publish(manifest, root)


def test_an_unreadable_manifest_fails_naming_it(tmp_path):
    path = tmp_path / published.MANIFEST
    path.write_text("{not json")
    with pytest.raises(published.PublishedDataError, match="published.json: not a readable manifest"):
        published.published_seeds(path, {})
