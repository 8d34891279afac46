"""The field stage's quick-look PNG (matplotlib only, so the field job stays light).

Kept apart from ``msgutil.reports.plots`` (the paper's figures, with seaborn's style), whose
import costs the field stage, on the critical path, more than drawing does.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.figure import Figure

from msgutil.data.field import Field
from msgutil.files import atomic_path

matplotlib.use("Agg")


def outline(ax, mask: np.ndarray, extent) -> None:
    """Draw the boundary of the (H, W) bool ``mask`` over an image shown with imshow's
    ``extent = (left, right, bottom, top)`` (row 0 at ``top``)."""
    left, right, bottom, top = extent
    height, width = mask.shape
    dx, dy = (right - left) / width, (bottom - top) / height
    x = left + (np.arange(-1, width + 1) + 0.5) * dx  # pixel centres, one pixel of padding
    y = top + (np.arange(-1, height + 1) + 0.5) * dy
    padded = np.pad(mask.astype(float), 1)  # closes the outline along the image border
    ax.contour(x, y, padded, levels=[0.5], colors="red", linewidths=0.8)
    ax.set(xlim=(left, right), ylim=(bottom, top))


def quicklook(field: Field, path: str | Path, water: np.ndarray | None = None) -> None:
    """Write a PNG: the normalised band (left) and the G x G cell means (right), in metres.

    water: None or the (H, W) bool water mask of the image, drawn as an outline on both panels.
    """
    g, k = field.grid_cells, field.footprint
    cell_mean = field.values.reshape(g, k, g, k).mean(axis=(1, 3))
    width, height = field.extent_m
    extent = (0, width, height, 0)  # row 0 at the top, y grows downwards
    fig = Figure(figsize=(11, 4.5), layout="constrained")
    axes = fig.subplots(1, 2)
    panels = [
        (field.image, f"normalised band ({field.image.shape[0]} x {field.image.shape[1]} px)"),
        (np.ma.masked_invalid(cell_mean), f"cell means ({g} x {g}, {int(field.cell_valid.sum())} valid, invalid blank)"),
    ]
    for ax, (data, title) in zip(axes, panels):
        im = ax.imshow(data, extent=extent, vmin=0, vmax=1, cmap="viridis", interpolation="nearest")
        if water is not None:
            outline(ax, water, extent)
        ax.set(title=title, xlabel="x (m)", ylabel="y (m)")
        fig.colorbar(im, ax=ax, shrink=0.85)
    band = (
        f"{field.band_nm:.2f} nm (band {field.band_index})"
        if field.band_nm is not None
        else f"band {field.band_index}"
    )
    masked = "" if water is None else f", water mask outlined in red ({int(water.sum())} water px)"
    fig.suptitle(f"{band} — {Path(field.source).name}{masked}")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110)
