"""Tests of msgutil.data.scene: the deterministic synthetic scene (full frame or lake)."""

import numpy as np
import pytest
import rasterio
from scipy.stats import skew

from msgutil.config import validate
from msgutil.data.raster import build_field, read_band
from msgutil.data.scene import LAKE_FRACTION, NODATA, lake_mask, make_scene, noise_sd, shoreline_radius

# The schema's scene defaults (config/config.yaml).
SCENE = {
    "seed": 2024,
    "width_px": 200,
    "height_px": 150,
    "extent_m": (80, 60),
    "wavelengths_nm": [380, 400, 450, 500, 550, 600, 650, 700, 800],
    "patch_scales_m": [10, 20, 30],
    "water_fraction": 1.0,
}
FIELD_CFG = validate({})["field"]  # the default 25 x 25 grid of 5 x 5 footprints


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    return make_scene(tmp_path_factory.mktemp("scene") / "scene.tif", **SCENE)


@pytest.fixture(scope="module")
def lake(tmp_path_factory):
    return make_scene(tmp_path_factory.mktemp("lake") / "lake.tif", **(SCENE | {"water_fraction": LAKE_FRACTION}))


def test_deterministic(tmp_path, scene):
    again = make_scene(tmp_path / "again.tif", **SCENE)
    assert again.read_bytes() == scene.read_bytes()
    assert not list(tmp_path.glob("*.aux.xml"))  # everything lives in the GeoTIFF
    other = make_scene(tmp_path / "other.tif", **(SCENE | {"seed": 7}))
    assert other.read_bytes() != scene.read_bytes()
    half = make_scene(tmp_path / "half.tif", **(SCENE | {"water_fraction": 0.5}))
    assert make_scene(tmp_path / "half2.tif", **(SCENE | {"water_fraction": 0.5})).read_bytes() == half.read_bytes()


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


def test_full_frame_is_water_and_every_cell_valid(scene):
    assert np.isfinite(read_band(scene, band_nm=400).values).all()
    assert build_field(FIELD_CFG | {"raster": str(scene)}).cell_valid.sum() == 625


def test_lake_fraction_gives_back_the_former_lake_with_a_land_margin(lake):
    """LAKE_FRACTION selects exactly the unscaled shoreline (radius < 1): the former default lake."""
    inside = shoreline_radius(np.random.default_rng(SCENE["seed"]), SCENE["height_px"], SCENE["width_px"]) < 1
    assert (np.isfinite(read_band(lake, band_nm=400).values) == inside).all()
    valid = build_field(FIELD_CFG | {"raster": str(lake)}).cell_valid
    assert valid.sum() == 209
    margin = 2  # cells of land on every side
    assert not valid[:margin].any() and not valid[-margin:].any()
    assert not valid[:, :margin].any() and not valid[:, -margin:].any()


@pytest.mark.parametrize("fraction", [0.1, 0.25, 0.5, 0.75, 0.9, 1.0])
def test_water_share_is_the_fraction_to_half_a_pixel(fraction):
    """The mask holds round(f H W) pixels, so its share is within 0.5 / (H W) of f."""
    h, w = SCENE["height_px"], SCENE["width_px"]
    mask = lake_mask(np.random.default_rng(3), h, w, fraction)
    assert abs(mask.mean() - fraction) <= 0.5 / (h * w)
    smaller = lake_mask(np.random.default_rng(3), h, w, fraction / 2)
    assert not (smaller & ~mask).any()  # the shoreline is scaled, not redrawn


def test_bloom_does_not_depend_on_the_mask(scene, lake):
    """The shoreline always draws the same numbers, so the water pixels of both scenes agree."""
    full, part = read_band(scene, band_nm=400).values, read_band(lake, band_nm=400).values
    water = np.isfinite(part)
    assert water.sum() < water.size
    assert (full[water] == part[water]).all()


def test_bloom_band_right_skewed_and_plausible(scene):
    values = read_band(scene, band_nm=400).values
    water = values[np.isfinite(values)]
    assert skew(water) > 0.5
    assert 0.0 < np.percentile(water, 1) and np.percentile(water, 99) < 0.2


def test_bands_share_the_lake_and_blue_is_noisier(lake):
    with rasterio.open(lake) as src:
        masks = src.read_masks()
    assert (masks == masks[0]).all() and (masks[0] == 0).any()
    assert noise_sd(400) > noise_sd(550) > noise_sd(800)
