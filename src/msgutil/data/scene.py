"""Deterministic synthetic multi-band lake scene, the default input of the pipeline.

The paper's drone data is not public, so rule ``scene`` writes a small hyperspectral
GeoTIFF instead: water over the whole frame by default (the paper's 80 x 60 m
environment), or over a given share of it inside an irregular shoreline (nodata outside),
covered by patchy, right-skewed algal blooms. At 400 nm the reflectance is ``0.02 + 0.13 b`` with ``b`` in
[0, 1] a log-normal random field: the exponential of a sum of Gaussian-smoothed white-noise
fields, one per patch length scale. Other bands add an illustrative clear-water spectrum
(green peak, dark NIR) to the bloom signal weighted by a band-dependent mix (strongest in
the blue, with a red-edge bump near 705 nm). Every band carries Gaussian sensor noise that
grows towards the blue end. The spectra are plausible shapes, not a radiative-transfer model.

All randomness comes from ``np.random.default_rng(seed)``: the same arguments give the
same bytes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import rasterio
from rasterio.crs import CRS
from rasterio.transform import Affine
from scipy.ndimage import gaussian_filter

from msgutil.files import atomic_path

NODATA = -9999.0
CRS_EPSG = 32611  # WGS 84 / UTM zone 11N (metres)
ORIGIN_XY = (500_000.0, 3_800_000.0)  # top-left corner, UTM easting / northing
LOGNORMAL_SIGMA = 0.7  # spread of log(bloom): sets the right skew of the 400 nm band
BLOOM_AMPLITUDE = 0.13  # reflectance added by the densest bloom at 400 nm (water: ~0.02)
# scene.water_fraction that gives back the unscaled shoreline (the default lake before
# scene.water_fraction existed) on the default 200 x 150 px frame and seed 2024: 11,566 of
# 30,000 pixels, 209 of the 625 cells valid.
LAKE_FRACTION = 0.38553


def shoreline_radius(rng: np.random.Generator, height_px: int, width_px: int) -> np.ndarray:
    """(H, W) each pixel's distance from the frame centre relative to the lake's shoreline.

    The shoreline is an ellipse of semi-axes 35 % of the width / height whose radius is
    perturbed smoothly by at most +-12 %; a value below 1 lies inside it. Always draws the
    same numbers from rng, so the bloom drawn after it does not depend on the mask.
    """
    y, x = np.mgrid[0:height_px, 0:width_px]
    dx = (x + 0.5) / width_px - 0.5
    dy = (y + 0.5) / height_px - 0.5
    theta = np.arctan2(dy, dx)
    orders = np.arange(2, 6)
    amplitude = rng.uniform(0.3, 1.0, orders.size) / orders
    amplitude *= 0.12 / amplitude.sum()
    phase = rng.uniform(0, 2 * np.pi, orders.size)
    radius = 1 + (amplitude * np.cos(orders * theta[..., None] + phase)).sum(axis=-1)
    return np.hypot(dx / 0.35, dy / 0.35) / radius


def lake_mask(rng: np.random.Generator, height_px: int, width_px: int, water_fraction: float) -> np.ndarray:
    """(H, W) bool, True on water: the round(water_fraction H W) pixels nearest the centre
    in ``shoreline_radius``, i.e. the irregular shoreline scaled to cover that share.

    water_fraction 1 is water over the whole frame; LAKE_FRACTION gives back the unscaled
    shoreline (radius < 1) of the default frame.
    """
    relative = shoreline_radius(rng, height_px, width_px)
    n_water = round(water_fraction * relative.size)
    mask = np.zeros(relative.size, dtype=bool)
    mask[np.argsort(relative, axis=None, kind="stable")[:n_water]] = True
    return mask.reshape(relative.shape)


def bloom_field(
    rng: np.random.Generator,
    height_px: int,
    width_px: int,
    pixel_m: tuple[float, float],
    patch_scales_m,
) -> np.ndarray:
    """(H, W) bloom intensity in [0, 1], log-normal (right-skewed) before rescaling.

    A patch scale L is the typical patch diameter: white noise smoothed by a Gaussian of
    sigma = L / 4 (a blob's +-2 sigma width), converted to pixels per axis.
    """
    px_x, px_y = pixel_m
    z = np.zeros((height_px, width_px))
    for scale in patch_scales_m:
        sigma = (scale / 4 / px_y, scale / 4 / px_x)
        smooth = gaussian_filter(rng.standard_normal((height_px, width_px)), sigma, mode="reflect")
        z += (smooth - smooth.mean()) / smooth.std()
    bloom = np.exp(LOGNORMAL_SIGMA * z / np.sqrt(len(patch_scales_m)))
    return (bloom - bloom.min()) / (bloom.max() - bloom.min())


def water_reflectance(wavelength_nm: float) -> float:
    """Clear-water reflectance: ~0.02 in the blue, a green peak at 560 nm, dark NIR."""
    green = 0.04 * np.exp(-(((wavelength_nm - 560) / 70) ** 2))
    return 0.02 * np.exp(-max(wavelength_nm - 700, 0) / 60) + green


def bloom_mix(wavelength_nm: float) -> float:
    """Weight of the bloom signal in a band: 1 at 400 nm, fading to the red, red-edge bump."""
    blue = np.exp(-(((wavelength_nm - 400) / 150) ** 2))
    return blue + 0.5 * np.exp(-(((wavelength_nm - 705) / 30) ** 2))


def noise_sd(wavelength_nm: float) -> float:
    """Sensor noise sd (reflectance units): ~0.004 at 400 nm, ~0.001 in the red and NIR."""
    return 0.001 + 0.004 * np.exp(-(wavelength_nm - 380) / 60)


def make_scene(
    path: str | Path,
    seed: int,
    width_px: int,
    height_px: int,
    extent_m: tuple[float, float],
    wavelengths_nm,
    patch_scales_m,
    water_fraction: float = 1.0,
) -> Path:
    """Write the scene as a float32 GeoTIFF of ``len(wavelengths_nm)`` bands; return its path.

    Georeferenced in EPSG:32611 so that the raster spans exactly ``extent_m`` metres;
    per-band tags ``wavelength`` (nm) and ``wavelength_units``; nodata -9999 off the water
    (``lake_mask``: water_fraction 1 leaves no nodata).
    """
    path = Path(path)
    rng = np.random.default_rng(seed)
    width_m, height_m = (float(v) for v in extent_m)
    pixel_m = (width_m / width_px, height_m / height_px)
    lake = lake_mask(rng, height_px, width_px, water_fraction)
    bloom = bloom_field(rng, height_px, width_px, pixel_m, patch_scales_m)
    bands = np.empty((len(wavelengths_nm), height_px, width_px), dtype=np.float32)
    for b, wl in enumerate(wavelengths_nm):
        signal = water_reflectance(wl) + BLOOM_AMPLITUDE * bloom_mix(wl) * bloom
        noisy = signal + noise_sd(wl) * rng.standard_normal((height_px, width_px))
        bands[b] = np.where(lake, noisy, NODATA)
    profile = {
        "driver": "GTiff",
        "width": width_px,
        "height": height_px,
        "count": len(wavelengths_nm),
        "dtype": "float32",
        "nodata": NODATA,
        "crs": CRS.from_epsg(CRS_EPSG),
        "transform": Affine(pixel_m[0], 0, ORIGIN_XY[0], 0, -pixel_m[1], ORIGIN_XY[1]),
        "compress": "deflate",
        "interleave": "band",
    }
    with atomic_path(path) as tmp, rasterio.open(tmp, "w", **profile) as dst:
        dst.write(bands)
        dst.update_tags(
            description="msgutil synthetic lake scene",
            seed=str(seed),
            patch_scales_m=",".join(f"{s:g}" for s in patch_scales_m),
            water_fraction=f"{water_fraction:g}",
        )
        for b, wl in enumerate(wavelengths_nm, start=1):
            dst.update_tags(b, wavelength=f"{wl:g}", wavelength_units="Nanometers")
            dst.set_band_description(b, f"{wl:g} nm")
    return path
