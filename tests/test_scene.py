"""Tests of msgutil.scene: the deterministic synthetic lake scene."""

import numpy as np
import pytest
import rasterio
from scipy.stats import skew

from msgutil.raster import build_field, read_band
from msgutil.scene import NODATA, make_scene, noise_sd

# The schema's scene defaults (config/config.yaml).
SCENE = {
    "seed": 2024,
    "width_px": 200,
    "height_px": 150,
    "extent_m": (80, 60),
    "wavelengths_nm": [380, 400, 450, 500, 550, 600, 650, 700, 800],
    "patch_scales_m": [10, 20, 30],
}


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    return make_scene(tmp_path_factory.mktemp("scene") / "scene.tif", **SCENE)


def test_deterministic(tmp_path, scene):
    again = make_scene(tmp_path / "again.tif", **SCENE)
    assert again.read_bytes() == scene.read_bytes()
    assert not list(tmp_path.glob("*.aux.xml"))  # everything lives in the GeoTIFF
    other = make_scene(tmp_path / "other.tif", **(SCENE | {"seed": 7}))
    assert other.read_bytes() != scene.read_bytes()


def test_metadata(scene):
    with rasterio.open(scene) as src:
        assert src.count == len(SCENE["wavelengths_nm"])
        assert src.dtypes[0] == "float32" and src.nodata == NODATA
        assert src.crs.to_epsg() == 32611
        assert (src.bounds.right - src.bounds.left, src.bounds.top - src.bounds.bottom) == (80, 60)
        wavelengths = [float(src.tags(b)["wavelength"]) for b in range(1, src.count + 1)]
        assert wavelengths == SCENE["wavelengths_nm"]
        assert {src.tags(b)["wavelength_units"] for b in range(1, src.count + 1)} == {"Nanometers"}
        assert src.descriptions[1] == "400 nm"
    band = read_band(scene, band_nm=400)
    assert (band.band_index, band.band_nm, band.extent_m) == (2, 400.0, (80.0, 60.0))


def test_invalid_margin(scene):
    cfg = {
        "raster": str(scene),
        "band_nm": 400,
        "band_index": None,
        "band_tolerance_nm": 15,
        "clip_percentiles": [0.5, 99.5],
        "grid_cells": 25,
        "footprint": 5,
        "window": None,
        "extent_m": [1, 1],
    }
    valid = build_field(cfg).cell_valid
    margin = 2  # cells of land on every side
    assert not valid[:margin].any() and not valid[-margin:].any()
    assert not valid[:, :margin].any() and not valid[:, -margin:].any()
    assert valid.sum() > 150  # most of the interior is lake


def test_bloom_band_right_skewed_and_plausible(scene):
    values = read_band(scene, band_nm=400).values
    water = values[np.isfinite(values)]
    assert skew(water) > 0.5
    assert 0.0 < np.percentile(water, 1) and np.percentile(water, 99) < 0.2


def test_bands_share_the_lake_and_blue_is_noisier(scene):
    with rasterio.open(scene) as src:
        masks = src.read_masks()
    assert (masks == masks[0]).all()
    assert noise_sd(400) > noise_sd(550) > noise_sd(800)
