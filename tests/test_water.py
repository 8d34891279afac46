"""Tests of msgutil.data.water: NDWI, the water mask and the masked field, on synthetic rasters
with known water pixels and on the Jasper Ridge scene."""

from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure
from numpy.testing import assert_allclose, assert_array_equal
from test_field import write_tif

from msgutil import config
from msgutil.stages import data as pipeline
from msgutil.data.field import Field, RasterError
from msgutil.data.quicklook import outline
from msgutil.data.scene import make_scene
from msgutil.data.water import masked_field, ndwi, water_mask

ROOT = Path(__file__).resolve().parents[1]
WAVELENGTHS = [400, 560, 860]
WATER = (0.08, 0.01)  # (green, NIR) reflectance: NDWI 0.778
LAND = (0.10, 0.40)  # NDWI -0.6


def field_config(raster, **field) -> dict:
    """A validated config (defaults filled) with ``field`` overrides and ``raster``."""
    return config.validate({"field": field})["field"] | {"raster": str(raster)}


def scene(water: np.ndarray, blue: np.ndarray | None = None) -> np.ndarray:
    """(3, H, W) float32 cube (400, 560, 860 nm) with WATER spectra on ``water`` and LAND elsewhere."""
    green = np.where(water, WATER[0], LAND[0])
    nir = np.where(water, WATER[1], LAND[1])
    if blue is None:  # varies over the water, so it normalises
        blue = np.where(water, 0.02 + 0.001 * np.arange(water.size).reshape(water.shape), 0.3)
    return np.stack([blue, green, nir]).astype(np.float32)


@pytest.fixture
def lake():
    """(8, 8) water pixels: rows 0-3 x cols 0-5, plus the lone pixel (5, 5)."""
    water = np.zeros((8, 8), bool)
    water[:4, :6] = True
    water[5, 5] = True
    return water


def mask_cfg(raster, **water_mask):
    return field_config(raster, grid_cells=4, footprint=2, water_mask={"enabled": True} | water_mask)


def test_ndwi_closed_form():
    green = np.array([0.08, 0.1, 0.2, 0.0, np.nan])
    nir = np.array([0.01, 0.4, 0.2, 0.0, 0.1])
    assert_allclose(ndwi(green, nir), [0.07 / 0.09, -0.3 / 0.5, 0.0, np.nan, np.nan])


def test_mask_marks_the_known_water_pixels(tmp_path, lake):
    raster = write_tif(tmp_path / "lake.tif", scene(lake), wavelengths=WAVELENGTHS)
    mask = water_mask(raster, mask_cfg(raster)["water_mask"])
    assert_array_equal(mask.water, lake)
    assert (mask.bands, mask.bands_nm) == ((2, 3), (560.0, 860.0))
    assert_allclose(mask.ndwi[lake], 0.07 / 0.09, rtol=1e-6)


def test_cell_valid_only_if_whole_footprint_is_water(tmp_path, lake):
    # 8 x 8 px under a 4 x 4 grid of 2 x 2 footprints: one pixel per lattice point.
    raster = write_tif(tmp_path / "lake.tif", scene(lake), wavelengths=WAVELENGTHS)
    field, mask = masked_field(mask_cfg(raster), n_robots=4)
    expected = np.zeros((4, 4), bool)
    expected[:2, :3] = True  # the lone water pixel (5, 5) leaves cell (2, 2) invalid
    assert_array_equal(field.cell_valid, expected)
    assert np.isfinite(field.values[field.valid_points()]).all()
    assert np.isnan(field.values[~field.valid_points()]).all()
    unmasked, none = masked_field(field_config(raster, grid_cells=4, footprint=2), n_robots=4)
    assert none is None and unmasked.cell_valid.all()


def test_threshold_is_strict_and_invalid_bands_are_not_water(tmp_path, lake):
    cube = scene(lake)
    cube[1, 0, 0] = cube[2, 0, 0] = 0.2  # NDWI exactly 0: not water at threshold 0
    cube[1, 2, 4] = cube[2, 2, 4] = 0.0  # G + NIR = 0: no NDWI
    raster = write_tif(tmp_path / "lake.tif", cube, wavelengths=WAVELENGTHS)
    field, mask = masked_field(mask_cfg(raster), n_robots=1)
    assert not mask.water[0, 0] and not mask.water[2, 4]
    assert mask.water.sum() == lake.sum() - 2
    expected = np.zeros((4, 4), bool)
    expected[:2, :3] = True
    expected[0, 0] = expected[1, 2] = False  # the cells of pixels (0, 0) and (2, 4)
    assert_array_equal(field.cell_valid, expected)
    # a threshold above the water's NDWI (0.778) leaves no water
    with pytest.raises(RasterError, match=r"finds no water .*threshold = 0.8"):
        water_mask(raster, mask_cfg(raster, threshold=0.8)["water_mask"])


def test_normalisation_uses_water_pixels_only(tmp_path, lake):
    blue = np.where(lake, np.arange(64).reshape(8, 8) / 100, 5.0)  # land far brighter
    raster = write_tif(tmp_path / "lake.tif", scene(lake, blue), wavelengths=WAVELENGTHS)
    cfg = mask_cfg(raster) | {"clip_percentiles": [0, 100]}
    field, _ = masked_field(cfg, n_robots=1)
    water_blue = blue[lake]
    expected = (blue - water_blue.min()) / (water_blue.max() - water_blue.min())
    assert_allclose(field.image[lake], expected[lake], rtol=1e-6)
    assert np.isnan(field.image[~lake]).all()


def test_mask_follows_the_window(tmp_path, lake):
    raster = write_tif(tmp_path / "lake.tif", scene(lake), wavelengths=WAVELENGTHS)
    cfg = mask_cfg(raster) | {"window": [0, 2, 4, 4], "grid_cells": 2}
    field, mask = masked_field(cfg, n_robots=1)
    assert_array_equal(mask.water, lake[0:4, 2:6])
    assert field.cell_valid.all()


def test_missing_band_names_wavelength_and_file(tmp_path, lake):
    raster = write_tif(tmp_path / "no_nir.tif", scene(lake)[:2], wavelengths=WAVELENGTHS[:2])
    with pytest.raises(RasterError) as err:
        masked_field(mask_cfg(raster), n_robots=1)
    message = str(err.value)
    assert str(raster) in message and "860 nm" in message and "field.water_mask.nir_nm" in message


def test_no_valid_cell(tmp_path):
    checker = (np.add.outer(np.arange(8), np.arange(8)) % 2).astype(bool)  # water, but no full footprint
    raster = write_tif(tmp_path / "checker.tif", scene(checker), wavelengths=WAVELENGTHS)
    with pytest.raises(RasterError, match=r"no cell .* is valid.*with the water mask: 32 of 64 pixels"):
        masked_field(mask_cfg(raster), n_robots=1)


def test_no_water(tmp_path):
    raster = write_tif(tmp_path / "dry.tif", scene(np.zeros((8, 8), bool)), wavelengths=WAVELENGTHS)
    with pytest.raises(RasterError, match=r"dry.tif: the water mask finds no water"):
        masked_field(mask_cfg(raster), n_robots=1)


def test_fewer_valid_cells_than_robots(tmp_path, lake):
    raster = write_tif(tmp_path / "lake.tif", scene(lake), wavelengths=WAVELENGTHS)
    masked_field(mask_cfg(raster), n_robots=6)  # 6 valid cells: enough
    with pytest.raises(RasterError, match=r"only 6 of the 16 cells are valid, fewer than the 7 robots \(mission.n_robots\)"):
        masked_field(mask_cfg(raster), n_robots=7)


def test_outline_follows_image_orientation():
    # one water pixel at row 0, col 3 of a 4 x 4 image shown with row 0 at the top (y = 0)
    mask = np.zeros((4, 4), bool)
    mask[0, 3] = True
    ax = Figure().subplots()
    ax.imshow(mask, extent=(0, 8, 4, 0))
    outline(ax, mask, (0, 8, 4, 0))
    (contour,) = ax.collections
    points = np.concatenate(contour.allsegs[0])
    assert points[:, 0].min() >= 6 - 1e-9 and points[:, 0].max() <= 8 + 1e-9  # column 3: x in [6, 8]
    assert points[:, 1].min() >= 0 - 1e-9 and points[:, 1].max() <= 1 + 1e-9  # row 0: y in [0, 1]


def test_synthetic_scene_mask_needs_its_800_nm_band(tmp_path):
    s = config.validate({"scene": {"width_px": 40, "height_px": 30}})["scene"]
    raster = make_scene(tmp_path / "scene.tif", s["seed"], s["width_px"], s["height_px"], s["extent_m"],
                        s["wavelengths_nm"], s["patch_scales_m"])
    with pytest.raises(RasterError, match="860 nm"):
        masked_field(field_config(raster, water_mask={"enabled": True}), n_robots=1)
    unmasked, _ = masked_field(field_config(raster, grid_cells=10, footprint=3), n_robots=1)
    masked, mask = masked_field(
        field_config(raster, grid_cells=10, footprint=3, water_mask={"enabled": True, "nir_nm": 800}), n_robots=1
    )
    assert_array_equal(mask.water, np.isfinite(unmasked.image))  # exactly the lake (land is nodata)
    assert_array_equal(masked.cell_valid, unmasked.cell_valid)


# --- Jasper Ridge: the reservoir ----------------------------------------------------------


@pytest.fixture(scope="module")
def reservoir():
    return config.load(ROOT / "config" / "config.yaml", ROOT / "config" / "jasper_reservoir.yaml")


def test_reservoir_window_frames_the_water(reservoir):
    cfg = reservoir["field"]
    whole = water_mask(ROOT / cfg["raster"], cfg["water_mask"], window=None)
    rows, cols = np.nonzero(whole.water)
    bbox = [rows.min(), cols.min(), rows.max() - rows.min() + 1, cols.max() - cols.min() + 1]
    assert cfg["window"] == bbox  # the documented window is the water's bounding box
    row_off, col_off, height, width = 0, 26, 100, 20  # data/README.md: water only, for no mask
    assert whole.water[row_off:row_off + height, col_off:col_off + width].all()
    assert whole.bands == (17, 50)


def test_reservoir_field_stage(reservoir, tmp_path):
    raster = ROOT / reservoir["field"]["raster"]
    pipeline.field(reservoir, raster, tmp_path / "field.npz", tmp_path / "field.png")
    field = Field.load(tmp_path / "field.npz")
    assert field.extent_m == (48.8, 80.0)
    assert field.image.shape == (100, 61)
    assert 0 < field.cell_valid.sum() < field.cell_valid.size  # land cells dropped, water kept
    assert (tmp_path / "field.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
