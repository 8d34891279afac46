"""Tests of msgutil.data.provenance: the SHA256SUMS manifest and the field stage's checksum check."""

import hashlib
from pathlib import Path

import pytest

from msgutil import config
from msgutil.stages import data as pipeline
from msgutil.data.provenance import MANIFEST, ChecksumError, inputs, read_manifest, sha256, verify

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data" / "jasper_ridge"
IMG, HDR = "jasperRidge2_R198.img", "jasperRidge2_R198.hdr"


@pytest.fixture
def scene_copy(tmp_path):
    """A writable copy of data/jasper_ridge."""
    out = tmp_path / "jasper_ridge"
    out.mkdir()
    for path in DATA.iterdir():
        (out / path.name).write_bytes(path.read_bytes())
    return out


def flip_byte(path: Path, offset: int) -> None:
    data = bytearray(path.read_bytes())
    data[offset] ^= 0xFF
    path.write_bytes(bytes(data))


def test_manifest_lists_the_committed_files():
    entries = read_manifest(DATA / MANIFEST)
    assert set(entries) == {IMG, HDR}
    for name, digest in entries.items():
        assert digest == hashlib.sha256((DATA / name).read_bytes()).hexdigest()


def test_readme_gives_the_manifest_digests():
    readme = (ROOT / "data" / "README.md").read_text()
    for name, digest in read_manifest(DATA / MANIFEST).items():
        assert f"| `{name}` | `{digest}` |" in readme


def test_verify_checks_data_file_and_header(scene_copy):
    assert sorted(p.name for p in verify(scene_copy / IMG)) == [HDR, IMG]
    assert sorted(p.name for p in verify(scene_copy / HDR)) == [HDR, IMG]  # given the header
    assert inputs(scene_copy / IMG) == [str(scene_copy / HDR), str(scene_copy / MANIFEST)]


@pytest.mark.parametrize("name", [IMG, HDR])
def test_corrupt_file_fails_naming_file_and_digests(scene_copy, name):
    expected = read_manifest(scene_copy / MANIFEST)[name]
    flip_byte(scene_copy / name, 1000)
    actual = sha256(scene_copy / name)
    with pytest.raises(ChecksumError) as err:
        verify(scene_copy / IMG)
    message = str(err.value)
    assert str(scene_copy / name) in message and expected in message and actual in message


def test_field_stage_stops_on_a_corrupt_copy(scene_copy, tmp_path):
    flip_byte(scene_copy / IMG, 123_456)
    cfg = config.load(ROOT / "config" / "config.yaml", ROOT / "config" / "jasper_ridge.yaml")
    with pytest.raises(ChecksumError, match="sha256 mismatch"):
        pipeline.field(cfg, scene_copy / IMG, tmp_path / "field.npz", tmp_path / "field.png")
    assert not (tmp_path / "field.npz").exists()


def test_listed_file_missing(scene_copy):
    (scene_copy / HDR).unlink()
    with pytest.raises(ChecksumError, match=f"{HDR}: listed in .*{MANIFEST} but missing"):
        verify(scene_copy / IMG)


def test_no_manifest_no_check(scene_copy):
    (scene_copy / MANIFEST).unlink()
    flip_byte(scene_copy / IMG, 0)
    assert verify(scene_copy / IMG) == [] and inputs(scene_copy / IMG) == []


def test_malformed_manifest(scene_copy):
    (scene_copy / MANIFEST).write_text("not a digest  jasperRidge2_R198.img\n")
    with pytest.raises(ChecksumError, match="line 1 is not"):
        verify(scene_copy / IMG)


def test_reservoir_config_uses_the_in_repo_copy():
    cfg = config.load(ROOT / "config" / "config.yaml", ROOT / "config" / "jasper_reservoir.yaml")
    assert (ROOT / cfg["field"]["raster"]).resolve() == (DATA / IMG).resolve()
