"""The committed published data is the pipeline's: one study point's and one frontier root's
per-seed tables, simulated anew, equal the published ones byte for byte."""

import json

import pytest

from test_pipeline import ROOT, snakemake, workdir

pytestmark = pytest.mark.pipeline
MANIFEST = ROOT / "results/study/published.json"
ROOTS = ["results/study/default", "results/study/default/frontier/p50"]


@pytest.mark.slow
def test_published_tables_are_what_the_pipeline_simulates(tmp_path):
    manifest = json.loads(MANIFEST.read_text())
    roots = [r for r in ROOTS if r in manifest]
    assert roots == ROOTS, f"expected {ROOTS} to be published"
    cwd = workdir(tmp_path)  # a results/ of its own: nothing is published there, every cell is simulated
    snakemake(cwd, *[f"{r}/collected/cells.parquet" for r in roots], "--cores", "2", "--quiet")
    for root in roots:
        for table in ("cells", "steps"):
            simulated = (cwd / root / "collected" / f"{table}.parquet").read_bytes()
            assert simulated == (ROOT / root / "published" / f"{table}.parquet").read_bytes(), (root, table)
        made = json.loads((cwd / root / "collected" / "provenance.json").read_text())
        assert made["config_sha256"] == manifest[root]["config_sha256"]
        assert made["seeds"] == manifest[root]["seeds"]
