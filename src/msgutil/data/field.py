"""The field: Y# on the X# lattice, its valid cells and geometry (pure numpy).

:func:`discretise` lays a ``G x G`` grid of cells over a normalised image and reads each
cell's ``k x k`` sub-cell centres by nearest pixel: the ``(G*k, G*k)`` lattice X# and its
noise-free values Y#, whatever the raster resolution. ``msgutil.data.raster`` makes the image
from a hyperspectral raster.

Conventions: cell ``(i, j)`` = (row, col), lattice point ``(r, c)``; row 0 is the top of the
raster and the y coordinate (metres) grows with the row index; cell ``(i, j)`` owns lattice
rows ``i*k .. (i+1)*k - 1`` and columns ``j*k .. (j+1)*k - 1``. Distances are metres.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from msgutil.files import atomic_path


class RasterError(ValueError):
    """The raster cannot provide a field; the message names the file and the problem."""


@dataclass(frozen=True)
class Field:
    """The sensable field: Y# on the (G*k, G*k) lattice X# plus what it came from."""

    values: np.ndarray  # (G*k, G*k) float64 noise-free normalised values; NaN on invalid cells
    cell_valid: np.ndarray  # (G, G) bool
    x_m: np.ndarray  # (G*k,) x (column) coordinate in metres of each lattice column
    y_m: np.ndarray  # (G*k,) y (row) coordinate in metres of each lattice row
    footprint: int  # k
    extent_m: tuple[float, float]  # (width, height) in metres
    image: np.ndarray  # (H, W) normalised band over the raster window, NaN invalid
    band_nm: float | None  # wavelength of the band (None: band_index without metadata)
    band_index: int  # 1-based band used
    source: str  # path of the raster

    @property
    def grid_cells(self) -> int:
        """G, cells along each side."""
        return self.cell_valid.shape[0]

    @property
    def lattice_shape(self) -> tuple[int, int]:
        """(G*k, G*k)."""
        return self.values.shape

    @property
    def cell_centres_m(self) -> np.ndarray:
        """(G, G, 2) array of cell-centre (x, y) in metres."""
        g = self.grid_cells
        width, height = self.extent_m
        x = (np.arange(g) + 0.5) * width / g
        y = (np.arange(g) + 0.5) * height / g
        xx, yy = np.meshgrid(x, y)  # xx[i, j] = x of column j, yy[i, j] = y of row i
        return np.stack([xx, yy], axis=-1)

    def cell_centres(self, distance_unit: str = "m") -> np.ndarray:
        """(G, G, 2) cell-centre (x, y) in metres (``"m"``) or in cell indices (``"cells"``:
        (column, row), so adjacent cells are 1 apart whatever the cell's size in metres)."""
        if distance_unit == "m":
            return self.cell_centres_m
        if distance_unit == "cells":
            rows, cols = np.indices(self.cell_valid.shape, dtype=float)
            return np.stack([cols, rows], axis=-1)
        raise ValueError(f"unknown network.distance_unit {distance_unit!r}; valid units: m, cells")

    def valid_points(self) -> np.ndarray:
        """(G*k, G*k) bool, True on the lattice points of valid cells."""
        k = self.footprint
        return np.repeat(np.repeat(self.cell_valid, k, axis=0), k, axis=1)

    def footprint_slices(self, cell: tuple[int, int]) -> tuple[slice, slice]:
        """(rows, cols) slices of the lattice covered by ``cell = (row, col)``."""
        i, j = cell
        g, k = self.grid_cells, self.footprint
        if not (0 <= i < g and 0 <= j < g):
            raise IndexError(f"cell {cell} is outside the {g} x {g} grid")
        return slice(i * k, (i + 1) * k), slice(j * k, (j + 1) * k)

    def save(self, path: str | Path) -> None:
        """Write the field to an ``.npz`` file (read back with :meth:`load`)."""
        with atomic_path(path) as tmp, open(tmp, "wb") as fh:  # a file object: no .npz appended
            np.savez_compressed(
                fh,
                values=self.values,
                cell_valid=self.cell_valid,
                x_m=self.x_m,
                y_m=self.y_m,
                footprint=self.footprint,
                extent_m=np.asarray(self.extent_m, dtype=float),
                image=self.image,
                band_nm=np.nan if self.band_nm is None else self.band_nm,
                band_index=self.band_index,
                source=self.source,
            )

    @classmethod
    def load(cls, path: str | Path) -> Field:
        """Read a field written by :meth:`save`."""
        with np.load(path, allow_pickle=False) as data:
            band_nm = float(data["band_nm"])
            return cls(
                values=data["values"],
                cell_valid=data["cell_valid"],
                x_m=data["x_m"],
                y_m=data["y_m"],
                footprint=int(data["footprint"]),
                extent_m=tuple(float(v) for v in data["extent_m"]),
                image=data["image"],
                band_nm=None if np.isnan(band_nm) else band_nm,
                band_index=int(data["band_index"]),
                source=str(data["source"]),
            )


def discretise(
    image: np.ndarray,
    grid_cells: int,
    footprint: int,
    extent_m: tuple[float, float],
    *,
    band_nm: float | None = None,
    band_index: int = 1,
    source: str = "",
) -> Field:
    """Sample the (H, W) ``image`` on the (G*k, G*k) lattice by nearest pixel.

    Lattice point (r, c) reads pixel ``(floor((r+0.5) H/(G k)), floor((c+0.5) W/(G k)))``.
    A cell is valid iff all its k x k sample pixels are valid (a robot measuring it then
    always gets a full footprint); invalid cells get NaN values.
    """
    height, width = image.shape
    n = grid_cells * footprint
    points = np.arange(n)
    rows = ((2 * points + 1) * height) // (2 * n)  # floor((r + 0.5) * H / n), exact
    cols = ((2 * points + 1) * width) // (2 * n)
    values = image[np.ix_(rows, cols)].astype(np.float64)
    blocks = values.reshape(grid_cells, footprint, grid_cells, footprint)
    cell_valid = np.isfinite(blocks).all(axis=(1, 3))
    if not cell_valid.any():
        raise RasterError(
            f"{source or 'image'}: no cell of the {grid_cells} x {grid_cells} grid is valid"
        )
    values[~np.repeat(np.repeat(cell_valid, footprint, 0), footprint, 1)] = np.nan
    ext_w, ext_h = (float(v) for v in extent_m)
    return Field(
        values=values,
        cell_valid=cell_valid,
        x_m=(points + 0.5) * ext_w / n,
        y_m=(points + 0.5) * ext_h / n,
        footprint=footprint,
        extent_m=(ext_w, ext_h),
        image=image,
        band_nm=band_nm,
        band_index=band_index,
        source=source,
    )


def synthetic(grid_cells: int, footprint: int, extent_m=(40.0, 40.0), seed: int = 0, invalid=None) -> Field:
    """A small smooth random field for tests and benchmarks: six Gaussian bumps, one
    pixel per lattice point (so ``discretise`` reads it exactly), normalised to [0, 1].

    invalid: None or a (G, G) bool mask of cells to make invalid.
    """
    rng = np.random.default_rng(seed)
    n = grid_cells * footprint
    r, c = np.meshgrid(np.arange(n) + 0.5, np.arange(n) + 0.5, indexing="ij")
    image = np.zeros((n, n))
    for _ in range(6):
        r0, c0 = rng.uniform(0, n, 2)
        width = rng.uniform(0.1, 0.3) * n
        image += rng.uniform(0.3, 1.0) * np.exp(-0.5 * ((r - r0) ** 2 + (c - c0) ** 2) / width**2)
    image = (image - image.min()) / (image.max() - image.min())
    if invalid is not None:
        image[np.repeat(np.repeat(np.asarray(invalid, bool), footprint, 0), footprint, 1)] = np.nan
    extent = tuple(float(v) for v in extent_m)
    return discretise(image, grid_cells, footprint, extent, source=f"synthetic seed {seed}")
