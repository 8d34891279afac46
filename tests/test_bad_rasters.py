"""The bad-raster matrix: every malformed or awkward raster through the field stage.

Each input either works (and the field is checked) or makes ``msgutil.stages.calibration.field``
raise RasterError with one line naming the file and the problem, leaving no field.npz
(and no temporary file) behind. tests/README.md lists the messages.
"""

import re

import numpy as np
import pytest
import rasterio
import rasterio.shutil
from rasterio.crs import CRS
from rasterio.transform import Affine
from test_field import field_cfg, write_envi, write_tif

from msgutil.stages import data as pipeline
from msgutil.data.field import Field, RasterError

UTM = CRS.from_epsg(32611)
WAVELENGTHS = [380, 410, 450]


def cube(dtype=np.float32, height=8, width=10):
    """(3, H, W) cube; band b holds b*100 + pixel number (every band varies)."""
    pixels = np.arange(height * width).reshape(height, width)
    return np.stack([pixels + 100 * b for b in range(3)]).astype(dtype)


def good_tif(tmp_path, name="cube.tif", data=None, **profile):
    return write_tif(tmp_path / name, cube() if data is None else data, wavelengths=WAVELENGTHS, **profile)


# --- the inputs: each returns (raster path, field-config overrides, n_robots) -------------


def missing(tmp_path):
    return tmp_path / "nowhere.tif", {}, None


def truncated(tmp_path):
    """Cut in half: GDAL writes the TIFF directory at the end, so it is lost."""
    path = good_tif(tmp_path, "cut.tif", data=cube(height=64, width=64))
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    return path, {}, None


def truncated_data(tmp_path):
    """Directory first (copy_src_overviews), pixel data cut short: opens, then fails to read."""
    source = good_tif(tmp_path, "source.tif", data=cube(height=64, width=64))
    path = tmp_path / "cutdata.tif"
    rasterio.shutil.copy(source, path, driver="GTiff", copy_src_overviews=True)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    return path, {}, None


def zero_byte(tmp_path):
    path = tmp_path / "empty.tif"
    path.write_bytes(b"")
    return path, {}, None


def envi_without_header(tmp_path):
    path = write_envi(tmp_path / "scene.img", cube(np.int16), WAVELENGTHS)
    path.with_suffix(".hdr").unlink()
    return path, {}, None


def envi_header_too_big(tmp_path):
    path = write_envi(tmp_path / "scene.img", cube(np.int16), WAVELENGTHS)
    hdr = path.with_suffix(".hdr")
    hdr.write_text(hdr.read_text().replace("lines = 8", "lines = 80"))
    return path, {}, None


def no_wavelengths(tmp_path):
    return write_tif(tmp_path / "plain.tif", cube()), {}, None


def band_outside_tolerance(tmp_path):
    return good_tif(tmp_path), {"band_nm": 600}, None


def band_index_out_of_range(tmp_path):
    return good_tif(tmp_path), {"band_index": 4}, None


def all_nodata(tmp_path):
    return good_tif(tmp_path, "nodata.tif", data=np.full((3, 8, 10), -9999, np.float32), nodata=-9999), {}, None


def nan_and_inf(tmp_path):
    data = cube()
    data[:, 0, 0], data[:, 7, 9] = np.nan, np.inf
    return good_tif(tmp_path, "nonfinite.tif", data=data), {}, None


def constant_band(tmp_path):
    return good_tif(tmp_path, "flat.tif", data=np.ones((3, 8, 10), np.float32)), {}, None


def one_pixel(tmp_path):
    return good_tif(tmp_path, "pixel.tif", data=np.ones((3, 1, 1), np.float32)), {}, None


def smaller_than_lattice(tmp_path):
    return good_tif(tmp_path, "tiny.tif", data=cube(height=3, width=5)), {}, None


def window_partly_outside(tmp_path):
    return good_tif(tmp_path), {"window": [4, 6, 8, 8]}, None


def window_wholly_outside(tmp_path):
    return good_tif(tmp_path), {"window": [100, 100, 4, 4]}, None


def geographic_crs(tmp_path):
    transform = Affine(0.001, 0, -120.0, 0, -0.001, 37.0)
    return good_tif(tmp_path, "wgs84.tif", crs=CRS.from_epsg(4326), transform=transform), {}, None


def fewer_valid_cells_than_robots(tmp_path):
    data = np.full((3, 8, 10), -9999, np.float32)
    data[:, :2, :3] = cube()[:, :2, :3]  # valid pixels only under cell (0, 0) of the 4 x 4 grid
    return good_tif(tmp_path, "speck.tif", data=data, nodata=-9999), {}, 4


def int16(tmp_path):
    return good_tif(tmp_path, "int16.tif", data=cube(np.int16)), {}, None


def uint16_with_nodata(tmp_path):
    data = cube(np.uint16)
    data[:, 0, 0] = 65535
    return good_tif(tmp_path, "uint16.tif", data=data, nodata=65535), {}, None


def float64(tmp_path):
    return good_tif(tmp_path, "float64.tif", data=cube(np.float64)), {}, None


# (case, error regex after the file name, or None when the raster must work)
CASES = [
    (missing, "raster file not found"),
    (truncated, r"cannot be read as a raster \(.*Failed to read directory"),
    (truncated_data, "band 2 cannot be read, truncated or corrupt"),
    (zero_byte, r"raster file is empty \(0 bytes\)"),
    (envi_without_header, "cannot be read as a raster .*its header scene.hdr is missing"),
    (envi_header_too_big, r"ENVI header describes 3 bands x 80 lines x 10 samples .* holds 480 bytes"),
    (no_wavelengths, "no per-band wavelength metadata.*set field.band_index"),
    (band_outside_tolerance, "no band within 15 nm of 600 nm; the nearest is band 3 at 450.00 nm"),
    (band_index_out_of_range, "band_index 4 is out of range"),
    (all_nodata, "band 2 has no valid pixels in the window"),
    (nan_and_inf, None),
    (constant_band, "band 2: band is constant"),
    (one_pixel, "band 2: band is constant"),
    (smaller_than_lattice, None),
    (window_partly_outside, r"window .* = \[4, 6, 8, 8\] is outside the raster \(8 rows x 10 columns\)"),
    (window_wholly_outside, r"window .* = \[100, 100, 4, 4\] is outside the raster"),
    (geographic_crs, None),
    (fewer_valid_cells_than_robots, "only 1 of the 16 cells are valid, fewer than the 4 robots \\(mission.n_robots\\)"),
    (int16, None),
    (uint16_with_nodata, None),
    (float64, None),
]


def run_field(tmp_path, raster, overrides, n_robots):
    """The field stage on ``raster``; returns the paths of field.npz and field.png."""
    out = tmp_path / "out" / "field"
    npz, png = out / "field.npz", out / "field.png"
    config = {"field": field_cfg(raster, **overrides), "mission": {"n_robots": n_robots or 1}}
    pipeline.field(config, raster, npz, png)
    return npz, png


@pytest.mark.parametrize(("case", "error"), CASES, ids=[c.__name__ for c, _ in CASES])
def test_bad_raster(tmp_path, case, error):
    raster, overrides, n_robots = case(tmp_path)
    if error is None:
        npz, png = run_field(tmp_path, raster, overrides, n_robots)
        check_field(case, Field.load(npz))
        assert png.is_file()
        return
    with pytest.raises(RasterError) as info:
        run_field(tmp_path, raster, overrides, n_robots)
    message = str(info.value)
    assert "\n" not in message, "the error must be one line"
    assert message.startswith(f"{raster}: "), f"the message must start with the file: {message}"
    assert re.search(error, message), message
    out = tmp_path / "out"
    assert not out.exists() or not any(p.is_file() for p in out.rglob("*")), "no partial output may be left"


def check_field(case, fld: Field) -> None:
    """What a raster that must work must give."""
    assert np.nanmin(fld.values) >= 0 and np.nanmax(fld.values) <= 1
    assert fld.band_index == 2 and fld.band_nm == 410.0
    if case is nan_and_inf:
        # the non-finite pixels sit under cells (0, 0) and (3, 3) of the 4 x 4 grid
        assert np.isnan(fld.image[0, 0]) and np.isnan(fld.image[7, 9])
        assert not fld.cell_valid[0, 0] and not fld.cell_valid[3, 3] and fld.cell_valid.sum() == 14
    elif case is uint16_with_nodata:
        assert np.isnan(fld.image[0, 0]) and not fld.cell_valid[0, 0] and fld.cell_valid.sum() == 15
    else:
        assert fld.cell_valid.all()
    if case is smaller_than_lattice:
        # a 3 x 5 raster oversampled by nearest pixel onto the 8 x 8 lattice
        rows = (2 * np.arange(8) + 1) * 3 // 16
        cols = (2 * np.arange(8) + 1) * 5 // 16
        np.testing.assert_array_equal(fld.values, fld.image[np.ix_(rows, cols)])
    if case is geographic_crs:
        assert fld.extent_m == (80.0, 60.0), "degrees are not metres: the configured extent is used"
    if case in (int16, uint16_with_nodata, float64):
        reference = cube(np.float64)[1]
        valid = np.isfinite(fld.image)
        assert valid.sum() == (79 if case is uint16_with_nodata else 80)
        lo, hi = np.percentile(reference[valid], [0.5, 99.5])
        np.testing.assert_allclose(fld.image[valid], (np.clip(reference[valid], lo, hi) - lo) / (hi - lo))


def test_large_raster_reads_only_the_window(tmp_path, monkeypatch):
    """A 4 GB (sparse, tiled) GeoTIFF named by path: only the window's pixels are read."""
    path = tmp_path / "huge.tif"
    profile = dict(driver="GTiff", width=32768, height=32768, count=1, dtype="float32", tiled=True,
                   blockxsize=256, blockysize=256, sparse_ok=True, crs=UTM,
                   transform=Affine(1.0, 0, 500_000, 0, -1.0, 3_800_000))
    with rasterio.open(path, "w", **profile) as dst:
        dst.write(cube()[1], 1, window=rasterio.windows.Window(1000, 2000, 10, 8))
        dst.update_tags(1, wavelength="410", wavelength_units="Nanometers")
    assert path.stat().st_size < 10_000_000 and 32768**2 * 4 > 4e9
    shapes = []
    for name in ("read", "read_masks"):
        original = getattr(rasterio.io.DatasetReader, name)

        def spy(self, *args, _original=original, **kwargs):
            window = kwargs.get("window")
            assert window is not None and window.width * window.height <= 80, "read outside the window"
            out = _original(self, *args, **kwargs)
            shapes.append(out.shape)
            return out

        monkeypatch.setattr(rasterio.io.DatasetReader, name, spy)
    cfg = field_cfg(path, window=[2000, 1000, 8, 10], band_tolerance_nm=15)
    npz = tmp_path / "field.npz"
    pipeline.field({"field": cfg, "mission": {"n_robots": 1}}, path, npz, tmp_path / "field.png")
    assert shapes == [(8, 10), (8, 10)]
    fld = Field.load(npz)
    assert fld.extent_m == (10.0, 8.0) and fld.cell_valid.all()
