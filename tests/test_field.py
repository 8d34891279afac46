"""Tests of msgutil.data.field: reading bands, normalising, discretising onto the X# lattice."""

from pathlib import Path

import numpy as np
import pytest
import rasterio
from numpy.testing import assert_allclose, assert_array_equal
from rasterio.crs import CRS
from rasterio.transform import Affine

from msgutil import config
from msgutil.data.field import Field, RasterError, discretise
from msgutil.data.quicklook import quicklook
from msgutil.data.raster import build_field, normalise, read_band

ROOT = Path(__file__).resolve().parents[1]
JASPER = ROOT / "data" / "jasper_ridge"  # the in-repo copy (data/README.md)
UTM = CRS.from_epsg(32611)


def write_tif(path, data, wavelengths=None, units="Nanometers", **profile):
    """Write (B, H, W) ``data`` as a GeoTIFF with optional per-band wavelength tags."""
    data = np.asarray(data)
    scales = profile.pop("scales", None)
    offsets = profile.pop("offsets", None)
    count, height, width = data.shape
    with rasterio.open(
        path,
        "w",
        driver="GTiff",
        width=width,
        height=height,
        count=count,
        dtype=data.dtype,
        **profile,
    ) as dst:
        dst.write(data)
        if scales is not None:
            dst.scales, dst.offsets = scales, offsets
        for b, wl in enumerate(wavelengths or [], start=1):
            dst.update_tags(b, wavelength=str(wl), wavelength_units=units)
    return path


def write_envi(path, data, wavelengths, units="Nanometers", scale_factor=None):
    """Write (B, H, W) int16 ``data`` as raw BIL plus a hand-written ENVI header.

    GDAL's ENVI writer keeps band wavelengths in a .aux.xml side file, not in the header,
    so the header is written as real ENVI files (e.g. Jasper Ridge) have it.
    """
    data = np.asarray(data, dtype="<i2")
    count, height, width = data.shape
    path.write_bytes(data.transpose(1, 0, 2).tobytes())  # BIL: line, band, sample
    lines = [
        "ENVI",
        f"samples = {width}",
        f"lines = {height}",
        f"bands = {count}",
        "header offset = 0",
        "file type = ENVI Standard",
        "data type = 2",
        "interleave = bil",
        "byte order = 0",
        f"wavelength units = {units}",
        "wavelength = {" + ", ".join(str(w) for w in wavelengths) + "}",
    ]
    if scale_factor is not None:
        lines.append(f"reflectance scale factor = {scale_factor}")
    path.with_suffix(".hdr").write_text("\n".join(lines) + "\n")
    return path


def field_cfg(raster, **overrides):
    """A validated-looking ``config["field"]`` dict."""
    cfg = {
        "raster": str(raster),
        "band_nm": 400,
        "band_index": None,
        "band_tolerance_nm": 15,
        "clip_percentiles": [0.5, 99.5],
        "grid_cells": 4,
        "footprint": 2,
        "window": None,
        "extent_m": [80, 60],
        "water_mask": {"enabled": False},
    }
    return cfg | overrides


@pytest.fixture
def cube():
    """(3, 8, 10) float32 cube; band b holds values b*100 + pixel number."""
    pixels = np.arange(80, dtype=np.float32).reshape(8, 10)
    return np.stack([pixels + 100 * b for b in range(3)])


@pytest.fixture
def tif(tmp_path, cube):
    return write_tif(tmp_path / "cube.tif", cube, wavelengths=[380, 410, 450])


# --- reading -----------------------------------------------------------------------------


def test_geotiff_nearest_band(tif, cube):
    band = read_band(tif, band_nm=400)
    assert (band.band_index, band.band_nm) == (2, 410.0)
    assert_array_equal(band.values, cube[1])
    assert band.values.dtype == np.float64
    assert read_band(tif, band_nm=440).band_index == 3


def test_band_index_overrides_wavelength(tif, cube):
    band = read_band(tif, band_nm=400, band_index=3)
    assert (band.band_index, band.band_nm) == (3, 450.0)
    assert_array_equal(band.values, cube[2])


def test_band_index_without_metadata(tmp_path, cube):
    band = read_band(write_tif(tmp_path / "plain.tif", cube), band_index=1)
    assert (band.band_index, band.band_nm) == (1, None)


def test_micrometre_units(tmp_path, cube):
    path = write_tif(tmp_path / "um.tif", cube, wavelengths=[0.38, 0.41, 0.45], units="Micrometers")
    band = read_band(path, band_nm=400)
    assert band.band_index == 2
    assert band.band_nm == pytest.approx(410.0)


@pytest.mark.parametrize("open_as", [".img", ".hdr"])
def test_envi_loads_with_scale_factor(tmp_path, cube, open_as):
    img = write_envi(tmp_path / "scene.img", cube, [399.4, 409.2, 419.1], scale_factor=10000)
    band = read_band(img.with_suffix(open_as), band_nm=400)
    assert (band.band_index, band.band_nm) == (1, pytest.approx(399.4))
    assert_allclose(band.values, cube[0] / 10000)
    assert band.extent_m is None


def test_envi_micrometres(tmp_path, cube):
    img = write_envi(tmp_path / "um.img", cube, [0.3994, 0.4092, 0.4191], units="Micrometers")
    band = read_band(img, band_nm=410)
    assert (band.band_index, band.band_nm) == (2, pytest.approx(409.2))


def test_envi_unknown_units_need_band_index(tmp_path, cube):
    img = write_envi(tmp_path / "numbers.img", cube, [1, 2, 3], units="Unknown")
    with pytest.raises(RasterError, match="numbers.img.*band_index"):
        read_band(img)
    assert read_band(img, band_index=2).band_nm is None


def test_scale_and_offset_applied(tmp_path, cube):
    path = write_tif(
        tmp_path / "scaled.tif",
        cube.astype(np.int16),
        wavelengths=[380, 410, 450],
        scales=[0.5] * 3,
        offsets=[1.0] * 3,
    )
    assert_allclose(read_band(path).values, cube[1] * 0.5 + 1.0)


def test_nodata_and_nan_masked(tmp_path, cube):
    cube = cube.copy()
    cube[1, 0, 0] = -9999
    cube[1, 2, 3] = np.nan
    cube[1, 4, 5] = np.inf
    path = write_tif(tmp_path / "holes.tif", cube, wavelengths=[380, 410, 450], nodata=-9999)
    values = read_band(path).values
    invalid = np.zeros(values.shape, bool)
    invalid[0, 0] = invalid[2, 3] = invalid[4, 5] = True
    assert_array_equal(np.isnan(values), invalid)
    assert_array_equal(values[~invalid], cube[1][~invalid])


def test_window(tif, cube):
    band = read_band(tif, window=[2, 3, 4, 5])  # row_off, col_off, height, width
    assert_array_equal(band.values, cube[1, 2:6, 3:8])


def test_georeferenced_extent(tmp_path, cube):
    path = write_tif(
        tmp_path / "utm.tif",
        cube,
        wavelengths=[380, 410, 450],
        crs=UTM,
        transform=Affine(0.5, 0, 500000, 0, -2.0, 3800000),
    )
    assert read_band(path).extent_m == (5.0, 16.0)  # 10 columns x 0.5 m, 8 rows x 2 m
    assert read_band(path, window=[0, 0, 4, 6]).extent_m == (3.0, 8.0)
    field = build_field(field_cfg(path))
    assert field.extent_m == (5.0, 16.0)  # georeferencing wins over extent_m


def test_not_projected_uses_config_extent(tmp_path, tif, cube):
    geographic = write_tif(
        tmp_path / "wgs84.tif",
        cube,
        wavelengths=[380, 410, 450],
        crs=CRS.from_epsg(4326),
        transform=Affine(1e-4, 0, -122.2, 0, -1e-4, 37.4),
    )
    for path in (tif, geographic):
        assert read_band(path).extent_m is None
        assert build_field(field_cfg(path, extent_m=[40, 30])).extent_m == (40.0, 30.0)


# --- errors ------------------------------------------------------------------------------


def test_error_missing_file(tmp_path):
    with pytest.raises(RasterError, match="nowhere.tif.*not found"):
        read_band(tmp_path / "nowhere.tif")


def test_error_unreadable_file(tmp_path):
    path = tmp_path / "junk.tif"
    path.write_text("not a raster")
    with pytest.raises(RasterError, match="junk.tif.*cannot be read"):
        read_band(path)


def test_error_no_wavelength_no_band_index(tmp_path, cube):
    with pytest.raises(RasterError, match="plain.tif.*band_index"):
        read_band(write_tif(tmp_path / "plain.tif", cube))


def test_error_band_index_out_of_range(tif):
    with pytest.raises(RasterError, match="cube.tif.*band_index 4 is out of range.*3 bands"):
        read_band(tif, band_index=4)


def test_error_tolerance_exceeded(tif):
    with pytest.raises(RasterError, match=r"cube.tif.*nearest is band 3 at 450.00 nm"):
        read_band(tif, band_nm=500, band_tolerance_nm=15)
    assert read_band(tif, band_nm=500, band_tolerance_nm=60).band_index == 3


def test_error_no_valid_pixels(tmp_path, cube):
    cube = np.full_like(cube, -9999)
    path = write_tif(tmp_path / "empty.tif", cube, wavelengths=[380, 410, 450], nodata=-9999)
    with pytest.raises(RasterError, match="empty.tif.*no valid pixels"):
        read_band(path)


def test_error_window_outside(tif):
    with pytest.raises(RasterError, match="cube.tif.*window.*outside"):
        read_band(tif, window=[5, 0, 4, 10])


def test_error_constant_band_names_file(tmp_path):
    path = write_tif(tmp_path / "flat.tif", np.ones((1, 8, 10), np.float32), wavelengths=[400])
    with pytest.raises(RasterError, match="flat.tif.*constant"):
        build_field(field_cfg(path))


def test_error_no_raster_configured():
    with pytest.raises(ValueError, match="scene"):
        build_field(field_cfg("unused") | {"raster": None})


# --- normalisation -----------------------------------------------------------------------


def test_normalise_closed_form():
    band = np.append(np.arange(201.0), np.nan)  # valid percentiles 0.5, 99.5: exactly 1, 199
    out = normalise(band, (0.5, 99.5))
    expected = np.append((np.clip(np.arange(201.0), 1, 199) - 1) / 198, np.nan)
    assert_allclose(out, expected)
    assert np.nanmin(out) == 0 and np.nanmax(out) == 1
    assert np.all(np.diff(out[np.isfinite(out)]) >= 0)  # monotone


def test_normalise_constant_band():
    with pytest.raises(RasterError, match="constant"):
        normalise(np.full((4, 4), 0.3))


# --- discretisation ----------------------------------------------------------------------


def test_nearest_pixel_geometry():
    height, width, g, k = 7, 11, 3, 2
    rows, cols = np.mgrid[0:height, 0:width]
    image = (1000 * rows + cols).astype(float)  # each pixel encodes its own (row, col)
    field = discretise(image, g, k, (33.0, 21.0))
    n = g * k
    assert field.lattice_shape == (n, n) and field.grid_cells == g
    expect_rows = np.floor((np.arange(n) + 0.5) * height / n).astype(int)
    expect_cols = np.floor((np.arange(n) + 0.5) * width / n).astype(int)
    assert_array_equal(field.values, 1000 * expect_rows[:, None] + expect_cols[None, :])
    assert_allclose(field.x_m, (np.arange(n) + 0.5) * 33.0 / n)
    assert_allclose(field.y_m, (np.arange(n) + 0.5) * 21.0 / n)
    centres = field.cell_centres_m
    assert centres.shape == (g, g, 2)
    assert_allclose(centres[1, 2], [(2 + 0.5) * 33.0 / g, (1 + 0.5) * 21.0 / g])  # (x, y)
    # a cell's centre is the mean of its footprint's lattice coordinates
    rs, cs = field.footprint_slices((1, 2))
    assert (rs, cs) == (slice(2, 4), slice(4, 6))
    assert_allclose(centres[1, 2], [field.x_m[cs].mean(), field.y_m[rs].mean()])


def test_default_lattice_shape():
    field = discretise(np.random.default_rng(0).random((150, 200)), 25, 5, (80, 60))
    assert field.values.shape == (125, 125)
    assert field.footprint_slices((24, 0)) == (slice(120, 125), slice(0, 5))
    with pytest.raises(IndexError):
        field.footprint_slices((25, 0))


def test_cell_validity():
    image = np.arange(144.0).reshape(12, 12)  # G*k = 6: lattice samples odd rows / cols
    image[0, 0] = np.nan  # not a sample pixel: cell (0, 0) stays valid
    image[5, 7] = np.nan  # sample pixel of lattice point (2, 3) -> cell (1, 1)
    field = discretise(image, 3, 2, (12, 12))
    expected = np.ones((3, 3), bool)
    expected[1, 1] = False
    assert_array_equal(field.cell_valid, expected)
    assert_array_equal(field.valid_points(), np.isfinite(field.values))
    rs, cs = field.footprint_slices((1, 1))
    assert np.isnan(field.values[rs, cs]).all()  # the whole invalid cell is NaN
    assert np.isfinite(field.values[field.valid_points()]).all()


def test_no_valid_cell():
    image = np.full((12, 12), np.nan)
    image[::2, ::2] = 1.0  # only non-sampled pixels are valid
    with pytest.raises(RasterError, match="no cell"):
        discretise(image, 3, 2, (12, 12))


def test_build_field_values_in_unit_interval(tif):
    field = build_field(field_cfg(tif))
    assert field.values.shape == (8, 8)
    assert (field.band_index, field.band_nm, field.source) == (2, 410.0, str(tif))
    assert np.nanmin(field.values) >= 0 and np.nanmax(field.values) <= 1
    assert field.image.shape == (8, 10)


@pytest.mark.parametrize("band_index", [None, 1])
def test_save_load_round_trip(tmp_path, cube, band_index):
    wavelengths = None if band_index else [380, 410, 450]
    path = write_tif(tmp_path / "rt.tif", cube, wavelengths=wavelengths)
    field = build_field(field_cfg(path, band_index=band_index))
    field.save(tmp_path / "field.npz")
    loaded = Field.load(tmp_path / "field.npz")
    for name in ("values", "cell_valid", "x_m", "y_m", "image"):
        assert_array_equal(getattr(loaded, name), getattr(field, name))
    for name in ("footprint", "extent_m", "band_nm", "band_index", "source"):
        assert getattr(loaded, name) == getattr(field, name)


def test_quicklook_writes_png(tmp_path, tif):
    quicklook(build_field(field_cfg(tif)), tmp_path / "ql.png")
    assert (tmp_path / "ql.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- the real Jasper Ridge scene (data/jasper_ridge) --------------------------------------


@pytest.fixture
def jasper():
    return JASPER / "jasperRidge2_R198.img"


def test_jasper_ridge_field(jasper, tmp_path):
    field = build_field(field_cfg(jasper, grid_cells=25, footprint=5))
    assert field.band_index == 1
    assert field.band_nm == pytest.approx(399.37, abs=0.01)
    assert field.extent_m == (80.0, 60.0)  # no georeferencing: the configured extent
    assert field.values.shape == (125, 125)
    assert field.cell_valid.all()
    assert np.nanmin(field.values) >= 0 and np.nanmax(field.values) <= 1
    quicklook(field, tmp_path / "jasper.png")
    assert (tmp_path / "jasper.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_jasper_ridge_reflectance_scale(jasper):
    band = read_band(jasper.with_suffix(".hdr"), band_nm=800)
    assert band.band_nm == pytest.approx(798.32, abs=0.01)
    assert 0 < np.nanmedian(band.values) < 1  # reflectance, not reflectance x 10000


def test_jasper_ridge_config(jasper):
    cfg = config.load(ROOT / "config" / "config.yaml", ROOT / "config" / "jasper_ridge.yaml")
    raster = ROOT / cfg["field"]["raster"]  # relative to the repo root, where snakemake runs
    assert raster.resolve() == jasper.resolve()
    field = build_field(cfg["field"] | {"raster": raster})
    assert (field.band_index, field.values.shape) == (1, (125, 125))
