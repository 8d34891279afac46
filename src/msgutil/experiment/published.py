"""Published per-seed data: a root's collected cells and steps, committed so that its statistics
regenerate without simulating a cell (docs/data.md).

A root is published when the study's manifest (``<study.dir>/published.json``) lists it with:
the SHA-256 of its configuration as far as its cells depend on it (``config_hash``: every
section a cell reads, without ``experiment.seeds``), the seeds its tables hold, and for each
of ``<root>/published/cells.parquet`` and ``steps.parquet`` the row count and SHA-256, and the
SHA-256 of each of its calibration files (``CALIBRATION``). The pipeline then simulates only the
cells of seeds the manifest does not hold and collects them beside the published rows
(``merge``); it reads a published root's calibration files as they are committed and never
makes them anew. ``check`` refuses, before any job, a listed file that is missing, altered or
truncated, or a root whose configuration is not the one its data was made with. ``publish``
writes a root's tables and its manifest entry from a finished run.
"""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import pandas as pd

from msgutil.config import subset
from msgutil.experiment.cells import CELL_KEYS, Cell
from msgutil.files import atomic_path, read_json, write_json

MANIFEST = "published.json"
TABLES = ("cells", "steps")
# What a root's cells and statistics read of its calibration (paths under the root): a study
# point's GP fit, thresholds and calibration utilities, a frontier root's thresholds.
CALIBRATION = ("calibration/gp.yaml", "calibration/thresholds.yaml", "calibration/utilities.csv", "thresholds.yaml")
# The configuration sections a root's cells depend on (with its users' methods' source hashes).
CELL_SECTIONS = ("scene", "field", "sensor", "gp", "mission", "planner", "network", "thresholds", "experiment")


class PublishedDataError(ValueError):
    """Published data that cannot be used; the message names the file and what is wrong."""


def config_hash(config: dict, sources: dict | None = None) -> str:
    """SHA-256 of the sections of a root's ``config`` its cells depend on (``CELL_SECTIONS``),
    without ``experiment.seeds`` and ``experiment.example_paths`` (which cells are simulated,
    which are drawn), with ``sources`` {user's method: source hash} if any."""
    keyed = subset(config, [s for s in CELL_SECTIONS if s in config])
    keyed["experiment"] = {k: v for k, v in keyed.get("experiment", {}).items() if k not in ("seeds", "example_paths")}
    if sources:
        keyed["experiment"]["custom_method_sources"] = dict(sorted(sources.items()))
    text = json.dumps(keyed, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def table_path(root: str, table: str) -> str:
    """``<root>/published/<table>.parquet`` (``table`` one of ``TABLES``)."""
    return f"{root}/published/{table}.parquet"


def _sha256(path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def read_manifest(path) -> dict:
    """{root: entry} of the manifest at ``path``; {} if there is none."""
    if not Path(path).exists():
        return {}
    try:
        manifest = read_json(path)
    except ValueError as err:
        raise PublishedDataError(f"{path}: not a readable manifest of published data ({err})") from None
    if not isinstance(manifest, dict):
        raise PublishedDataError(f"{path}: a manifest of published data must be a JSON object")
    return manifest


def published_seeds(manifest_path, roots: dict) -> tuple[dict, dict]:
    """({root: its published seeds}, {root: why its data is not for this configuration}) for the
    roots of ``roots`` ({root: (config, sources)}) that the manifest lists. A root made with
    another configuration (``configuration_mismatch``) is left out of the first and its files
    are not read; the others' files are checked by ``check``."""
    manifest = read_manifest(manifest_path)
    listed = {root: spec for root, spec in roots.items() if root in manifest}
    stale = {root: message for root, (config, sources) in listed.items()
             if (message := configuration_mismatch(manifest_path, manifest[root], root, config, sources))}
    seeds = {root: check(manifest_path, manifest[root], root) for root in listed if root not in stale}
    return seeds, stale


def configuration_mismatch(manifest_path, entry: dict, root: str, config: dict, sources: dict | None = None) -> str:
    """Why ``root``'s published data was made with another configuration than ``config``, naming
    the file and both hashes; "" when it was made with this one."""
    if entry.get("config_sha256") == config_hash(config, sources):
        return ""
    return (f"{table_path(root, 'cells')}: made with another configuration of {root} (its cells' sections hash "
            f"to {entry.get('config_sha256')}, this configuration's to {config_hash(config, sources)}); "
            f"remove {root} from {manifest_path} to simulate it, or set compute.use_published: false")


def check(manifest_path, entry: dict, root: str) -> list[int]:
    """The seeds published for ``root`` (sorted), after checking its manifest ``entry`` against
    its files: its tables and its calibration files. Raises PublishedDataError naming the file:
    missing, or another content (SHA-256: truncated or edited)."""
    if "calibration" not in entry:
        raise PublishedDataError(f"{manifest_path}: the entry of {root} records no calibration files; "
                                 f"run `msgutil publish {root}` again")
    recorded = {table_path(root, table): entry[table]["sha256"] for table in TABLES}
    recorded |= {f"{root}/{name}": sha256 for name, sha256 in entry["calibration"].items()}
    for path, sha256 in recorded.items():
        if not Path(path).exists():
            raise PublishedDataError(f"{path}: published data listed in {manifest_path} is missing")
        if _sha256(path) != sha256:
            raise PublishedDataError(
                f"{path}: its content is not the one {manifest_path} records (SHA-256 {sha256}): "
                "truncated or edited")
    return sorted(int(s) for s in entry["seeds"])


def unpublished(config: dict, seeds: list[int]) -> dict:
    """A copy of a root's ``config`` whose experiment.seeds leaves out the published ``seeds``."""
    published = set(seeds)
    return config | {"experiment": config["experiment"] | {
        "seeds": [s for s in config["experiment"]["seeds"] if s not in published]}}


def merge(published: tuple[pd.DataFrame, pd.DataFrame], simulated: tuple[pd.DataFrame, pd.DataFrame],
          order: list[Cell]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(cells, steps) of ``order`` (the root's cells in ``cells()`` order) from the published
    tables and the newly simulated ones, each (cells, steps) as ``collect.collect`` writes them:
    one row per cell in ``order``, its steps in their logged order. The published rows of cells
    not in ``order`` are left out; a cell of ``order`` in neither raises ValueError."""
    rank = {(c.method, c.quantile_set, c.seed, c.handshake): i for i, c in enumerate(order)}
    frames = []
    for table in (0, 1):
        both = pd.concat([published[table], simulated[table]], ignore_index=True)
        keys = zip(*(both[k].tolist() for k in CELL_KEYS))
        both["_rank"] = [rank.get((m, q, int(s), bool(h)), -1) for m, q, s, h in keys]
        frames.append(both[both["_rank"] >= 0].sort_values("_rank", kind="stable"))
    cells, steps = frames
    if len(cells) != len(order) or cells["_rank"].duplicated().any():
        missing = sorted(set(range(len(order))) - set(cells["_rank"]))
        raise ValueError(f"published and simulated cells do not make the root's {len(order)} cells "
                         f"(missing e.g. {order[missing[0]].stem if missing else 'none'}; or a cell twice)")
    return tuple(f.drop(columns="_rank").reset_index(drop=True) for f in (cells, steps))


def provenance(config_sha256: str, cells: pd.DataFrame) -> dict:
    """What a root's collected tables were made from: {config_sha256, seeds} (sorted)."""
    return {"config_sha256": config_sha256, "seeds": sorted(int(s) for s in cells["seed"].unique())}


def publish(manifest_path, root: str) -> dict:
    """Publish ``root``'s collected tables (``<root>/collected/``, from a finished run): copy them to
    its published tables and record them, with the provenance its collect wrote and the SHA-256
    of its calibration files, in the manifest; returns the manifest entry. Raises
    PublishedDataError naming a missing collected file, or the root's calibration if it has none."""
    collected = Path(root) / "collected"
    sources = {name: collected / f"{name}.parquet" for name in TABLES} | {"provenance": collected / "provenance.json"}
    for path in sources.values():
        if not path.exists():
            raise PublishedDataError(f"{path}: not found; run the pipeline for {root} before publishing it")
    calibration = {name: _sha256(Path(root) / name) for name in CALIBRATION if (Path(root) / name).exists()}
    if not calibration:
        raise PublishedDataError(f"{root}: none of its calibration files ({', '.join(CALIBRATION)}) is there; "
                                 "run the pipeline for it before publishing it")
    made = read_json(sources["provenance"])
    entry = {"config_sha256": made["config_sha256"], "seeds": made["seeds"]}
    for table in TABLES:
        target = Path(table_path(root, table))
        with atomic_path(target) as tmp:
            shutil.copyfile(sources[table], tmp)
        entry[table] = {"rows": pd.read_parquet(target, columns=["seed"]).shape[0], "sha256": _sha256(target)}
    entry["calibration"] = calibration
    manifest = read_manifest(manifest_path) | {root: entry}
    write_json(dict(sorted(manifest.items())), manifest_path)
    return entry
