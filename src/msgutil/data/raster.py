"""Raster reading (data stage): hyperspectral raster -> one normalised band -> the field.

The pipeline calls :func:`build_field` with the validated ``config["field"]``:

1. :func:`read_band` opens the raster (GeoTIFF, ENVI, anything rasterio opens), picks the
   band nearest ``band_nm`` (or ``band_index``), applies scale factors and masks invalid
   pixels (nodata, masked, non-finite) as NaN;
2. :func:`normalise` clips to percentiles of the valid pixels and rescales to [0, 1];
3. :func:`msgutil.data.field.discretise` samples it onto the X# lattice.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import numpy as np
import rasterio
from rasterio.errors import RasterioError
from rasterio.windows import Window

from msgutil.data.field import Field, RasterError, discretise

# Units GDAL / ENVI headers use for wavelengths, as factors to nanometres.
_UNITS_TO_NM = {
    "nanometers": 1.0,
    "nanometres": 1.0,
    "nm": 1.0,
    "micrometers": 1000.0,
    "micrometres": 1000.0,
    "microns": 1000.0,
    "um": 1000.0,
    "µm": 1000.0,
}
# Data files an ENVI header (.hdr) may describe, tried in this order.
_ENVI_DATA_SUFFIXES = ("", ".img", ".dat", ".bil", ".bsq", ".bip", ".raw")


class Band(NamedTuple):
    """One band read by :func:`read_band`."""

    values: np.ndarray  # (H, W) float64, NaN on invalid pixels
    band_nm: float | None  # wavelength (nm) of the band, None without metadata
    band_index: int  # 1-based
    extent_m: tuple[float, float] | None  # (width, height) from georeferencing, else None


def _open_args(path: Path) -> tuple[Path, dict]:
    """The data file to open and the rasterio options for ``path``.

    An ENVI header (``.hdr``) or a file with one beside it (``x.hdr`` or ``x.img.hdr``) is
    opened with ``driver="ENVI"``: GDAL would otherwise open an ENVI ``.img`` as HFA.
    Anything else is left to GDAL's driver detection.
    """
    if path.suffix.lower() == ".hdr":
        for suffix in _ENVI_DATA_SUFFIXES:
            data = path.with_suffix(suffix)
            if data.is_file():
                return data, {"driver": "ENVI"}
        raise RasterError(f"{path}: no ENVI data file (.img, .dat, ...) next to the header")
    if path.with_suffix(".hdr").is_file() or Path(f"{path}.hdr").is_file():
        return path, {"driver": "ENVI"}
    return path, {}


def _gdal_message(err: Exception) -> str:
    """GDAL's message on one line, with the error it points to ("See previous exception")."""
    cause = err.__cause__ or err.__context__
    text = str(cause) if cause is not None and "previous exception" in str(err) else str(err)
    return " ".join(text.split())


def _check_envi_size(path: Path, src) -> None:
    """Raise RasterError when the ENVI data file is shorter than its header says."""
    if src.driver != "ENVI":
        return
    offset = int(src.tags(ns="ENVI").get("header_offset", 0))
    expected = offset + src.width * src.height * src.count * np.dtype(src.dtypes[0]).itemsize
    actual = Path(src.name).stat().st_size
    if actual < expected:
        raise RasterError(
            f"{path}: the ENVI header describes {src.count} bands x {src.height} lines x "
            f"{src.width} samples of {src.dtypes[0]} ({expected} bytes) but {src.name} holds "
            f"{actual} bytes"
        )


def _wavelengths_nm(src) -> np.ndarray | None:
    """(count,) band wavelengths in nm from the per-band ``wavelength`` tags, or None.

    Units come from the band's, the dataset's or the ENVI header's ``wavelength_units``; without
    any the values are taken as nanometres. Unknown units (e.g. ENVI's "Unknown", used for
    band numbers) count as no metadata.
    """
    envi_units = src.tags(ns="ENVI").get("wavelength_units", "nanometers")
    default_units = src.tags().get("wavelength_units", envi_units)
    out = []
    for b in range(1, src.count + 1):
        tags = src.tags(b)
        units = tags.get("wavelength_units", default_units).strip().lower()
        if "wavelength" not in tags or units not in _UNITS_TO_NM:
            return None
        out.append(float(tags["wavelength"]) * _UNITS_TO_NM[units])
    return np.array(out)


def _choose_band(src, band_nm, band_index, tolerance_nm) -> tuple[int, float | None]:
    """(1-based band index, its wavelength in nm or None)."""
    wavelengths = _wavelengths_nm(src)
    if band_index is not None:
        if not 1 <= band_index <= src.count:
            raise RasterError(
                f"{src.name}: band_index {band_index} is out of range (the raster has "
                f"{src.count} bands, numbered from 1)"
            )
        return band_index, None if wavelengths is None else float(wavelengths[band_index - 1])
    if wavelengths is None:
        raise RasterError(
            f"{src.name}: no per-band wavelength metadata (in nm or micrometres); "
            "set field.band_index to choose a band"
        )
    nearest = int(np.argmin(np.abs(wavelengths - band_nm)))
    if abs(wavelengths[nearest] - band_nm) > tolerance_nm:
        raise RasterError(
            f"{src.name}: no band within {tolerance_nm} nm of {band_nm} nm; the nearest is "
            f"band {nearest + 1} at {wavelengths[nearest]:.2f} nm"
        )
    return nearest + 1, float(wavelengths[nearest])


def _window(src, window) -> Window:
    """The rasterio Window for ``window = [row_off, col_off, height, width]`` (None = all)."""
    if window is None:
        return Window(0, 0, src.width, src.height)
    row_off, col_off, height, width = window
    if row_off + height > src.height or col_off + width > src.width:
        raise RasterError(
            f"{src.name}: window [row_off, col_off, height, width] = {list(window)} is outside "
            f"the raster ({src.height} rows x {src.width} columns)"
        )
    return Window(col_off, row_off, width, height)


def _extent_m(src, win: Window) -> tuple[float, float] | None:
    """(width, height) in metres of ``win`` from a projected CRS, else None.

    Geographic CRSs (degrees), missing CRSs and identity transforms count as not
    georeferenced; the caller then uses the configured extent.
    """
    t = src.transform
    if src.crs is None or not src.crs.is_projected or t.is_identity:
        return None
    if t.b != 0 or t.d != 0:
        raise RasterError(f"{src.name}: rotated geotransforms are not supported")
    metres = src.crs.linear_units_factor[1]
    return float(win.width * abs(t.a) * metres), float(win.height * abs(t.e) * metres)


def read_band(
    path: str | Path,
    band_nm: float = 400,
    band_index: int | None = None,
    band_tolerance_nm: float = 15,
    window: list[int] | None = None,
) -> Band:
    """Read one band of a raster as physical values with invalid pixels set to NaN.

    ``band_index`` (1-based) overrides ``band_nm``. The value is
    ``(stored * scale + offset) / reflectance_scale_factor``, the last from an ENVI header.
    Invalid: nodata / masked pixels (``read_masks``) and non-finite values.
    Returns a :class:`Band` with ``values`` of shape (H, W) (the window's shape).
    """
    path = Path(path)
    if not path.exists():
        raise RasterError(f"{path}: raster file not found")
    data_path, options = _open_args(path)
    if path.is_file() and path.stat().st_size == 0:
        raise RasterError(f"{path}: raster file is empty (0 bytes)")
    try:
        src = rasterio.open(data_path, **options)
    except RasterioError as err:
        hint = ""
        if not options and path.suffix.lower() in _ENVI_DATA_SUFFIXES:
            hint = f"; if it is ENVI data, its header {path.with_suffix('.hdr').name} is missing"
        raise RasterError(f"{path}: cannot be read as a raster ({_gdal_message(err)}){hint}") from None
    with src:
        _check_envi_size(path, src)
        index, wavelength = _choose_band(src, band_nm, band_index, band_tolerance_nm)
        win = _window(src, window)
        try:
            values = src.read(index, window=win).astype(np.float64)
            valid = src.read_masks(index, window=win) > 0
        except RasterioError as err:
            raise RasterError(f"{path}: band {index} cannot be read, truncated or corrupt? ({_gdal_message(err)})") from None
        values = values * src.scales[index - 1] + src.offsets[index - 1]
        values /= float(src.tags(ns="ENVI").get("reflectance_scale_factor", 1.0))
        valid &= np.isfinite(values)
        if not valid.any():
            raise RasterError(f"{path}: band {index} has no valid pixels in the window")
        values[~valid] = np.nan
        return Band(values, wavelength, index, _extent_m(src, win))


def normalise(band: np.ndarray, clip_percentiles=(0.5, 99.5)) -> np.ndarray:
    """(H, W) -> (H, W): clip to percentiles of the valid pixels, then min-max to [0, 1].

    NaN (invalid) pixels stay NaN. Raises RasterError when nothing varies.
    """
    valid = np.isfinite(band)
    if not valid.any():
        raise RasterError("band has no valid pixels")
    lo, hi = np.percentile(band[valid], clip_percentiles)
    if not hi > lo:
        raise RasterError(
            f"band is constant ({lo:g}) between the {clip_percentiles[0]}th and "
            f"{clip_percentiles[1]}th percentiles of its valid pixels; cannot normalise"
        )
    return (np.clip(band, lo, hi) - lo) / (hi - lo)


def build_field(cfg_field: dict, valid: np.ndarray | None = None) -> Field:
    """The field described by the validated ``config["field"]`` (``raster`` already resolved).

    valid: None or an (H, W) bool mask over the window; pixels outside it are invalid
    (before normalisation, so the percentiles are those of the valid pixels).
    """
    raster = cfg_field["raster"]
    if raster is None:
        raise ValueError(
            "field.raster is None: generate the synthetic scene first (rule `scene`, "
            "msgutil.data.scene.make_scene) and pass its path as field.raster"
        )
    band = read_band(
        raster,
        band_nm=cfg_field["band_nm"],
        band_index=cfg_field["band_index"],
        band_tolerance_nm=cfg_field["band_tolerance_nm"],
        window=cfg_field["window"],
    )
    if valid is not None:
        band.values[~valid] = np.nan
    try:
        image = normalise(band.values, cfg_field["clip_percentiles"])
    except RasterError as err:
        raise RasterError(f"{raster}: band {band.band_index}: {err}") from None
    return discretise(
        image,
        cfg_field["grid_cells"],
        cfg_field["footprint"],
        band.extent_m or tuple(cfg_field["extent_m"]),
        band_nm=band.band_nm,
        band_index=band.band_index,
        source=str(raster),
    )
