"""Water mask (field stage): a spectral water index on the raster; non-water pixels are invalid.

The index is McFeeters' NDWI, ``(G - NIR) / (G + NIR)``, from the bands nearest
``field.water_mask.green_nm`` (560 nm) and ``nir_nm`` (860 nm) within ``tolerance_nm``.
Open water reflects green and absorbs the near infrared (NDWI > 0); soil, roads and
vegetation reflect the near infrared more (NDWI < 0). A pixel is water iff its NDWI
exceeds ``threshold``. :func:`masked_field` builds the field with non-water pixels
invalid, so a cell is valid only if its whole footprint is water.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from msgutil.data.field import Field, RasterError
from msgutil.data.raster import build_field, read_band


class WaterMask(NamedTuple):
    """The water mask of a raster window and the index it came from."""

    water: np.ndarray  # (H, W) bool, True on water pixels
    ndwi: np.ndarray  # (H, W) float64, NaN where a band is invalid or G + NIR = 0
    bands: tuple[int, int]  # 1-based (green, NIR) band indices
    bands_nm: tuple[float, float]  # their wavelengths (nm)
    threshold: float


def ndwi(green: np.ndarray, nir: np.ndarray) -> np.ndarray:
    """(H, W), (H, W) -> (H, W): (G - NIR) / (G + NIR); NaN where G + NIR = 0 or a band is NaN."""
    total = green + nir
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(total != 0, (green - nir) / total, np.nan)


def water_mask(raster, cfg_mask: dict, window=None) -> WaterMask:
    """The water mask of ``raster`` (over ``window``) from the validated ``field.water_mask``.

    Raises RasterError naming the file and the wavelength when a band is missing, and
    when no pixel is water.
    """
    bands = []
    for key in ("green_nm", "nir_nm"):
        nm = cfg_mask[key]
        try:
            bands.append(read_band(raster, band_nm=nm, band_tolerance_nm=cfg_mask["tolerance_nm"], window=window))
        except RasterError as err:
            raise RasterError(
                f"{raster}: the water mask needs a band within {cfg_mask['tolerance_nm']} nm of {nm} nm "
                f"(field.water_mask.{key}, field.water_mask.tolerance_nm): {err}"
            ) from None
    green, nir = bands
    index = ndwi(green.values, nir.values)
    threshold = cfg_mask["threshold"]
    water = index > threshold  # NaN compares False: invalid pixels are not water
    if not water.any():
        finite = index[np.isfinite(index)]
        span = f"NDWI spans [{finite.min():.3f}, {finite.max():.3f}]" if finite.size else "no pixel has an NDWI"
        raise RasterError(
            f"{raster}: the water mask finds no water (no NDWI above field.water_mask.threshold = "
            f"{threshold} in field.window {window}; {span})"
        )
    return WaterMask(water, index, (green.band_index, nir.band_index), (green.band_nm, nir.band_nm), threshold)


def masked_field(cfg_field: dict, n_robots: int = 1) -> tuple[Field, WaterMask | None]:
    """The field of the validated ``config["field"]`` (``raster`` resolved) and its water mask.

    With ``field.water_mask.enabled`` non-water pixels are invalid (None otherwise).
    Raises RasterError when fewer than ``n_robots`` cells are valid (each robot starts on
    its own valid cell).
    """
    raster, cfg_mask = cfg_field["raster"], cfg_field["water_mask"]
    mask = water_mask(raster, cfg_mask, cfg_field["window"]) if cfg_mask["enabled"] else None
    try:
        field = build_field(cfg_field, valid=None if mask is None else mask.water)
    except RasterError as err:
        if mask is None:
            raise
        raise RasterError(f"{err} (with the water mask: {_summary(mask)})") from None
    n_valid = int(field.cell_valid.sum())
    if n_valid < n_robots:
        hint = f"; with the water mask: {_summary(mask)}" if mask is not None else ""
        raise RasterError(
            f"{raster}: only {n_valid} of the {field.cell_valid.size} cells are valid, fewer than the "
            f"{n_robots} robots (mission.n_robots) that each need a start cell{hint}"
        )
    return field, mask


def _summary(mask: WaterMask) -> str:
    """One line for error messages: water pixel count and the rule."""
    return (
        f"{int(mask.water.sum())} of {mask.water.size} pixels have NDWI > {mask.threshold} "
        f"(bands {mask.bands[0]} and {mask.bands[1]}); a cell is valid only if its whole footprint is water"
    )
