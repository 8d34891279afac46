"""The data stages: the synthetic scene and the field (raster -> field.npz and its quick-look).

On the critical path: no plotting, statistics or simulation is imported at module level
(the quick-look imports matplotlib inside ``field``, the one stage that draws, and the
synthetic scene scipy.ndimage inside ``scene``).
"""

from __future__ import annotations

from pathlib import Path

from msgutil.data import provenance
from msgutil.data.water import masked_field
from msgutil.files import read_yaml


def scene(config: dict, out_tif, choice_yaml=None) -> None:
    """Write the synthetic scene; with ``choice_yaml`` (match_environment's output)
    its chosen scene settings replace the configured ones."""
    from msgutil.data.scene import make_scene  # noqa: PLC0415 - scipy.ndimage: the field job never needs it

    s = config["scene"] | (read_yaml(choice_yaml)["scene"] if choice_yaml else {})
    Path(out_tif).parent.mkdir(parents=True, exist_ok=True)
    make_scene(
        out_tif,
        s["seed"],
        s["width_px"],
        s["height_px"],
        s["extent_m"],
        s["wavelengths_nm"],
        s["patch_scales_m"],
        s["water_fraction"],
    )


def field(config: dict, raster, out_npz, out_png) -> None:
    """Check the raster's checksums, preprocess its band into the field, write its quick-look.

    Reads ``field`` and ``mission.n_robots`` (the field needs a valid cell per robot).
    Raises RasterError (or ChecksumError) naming the raster and the problem; writes nothing then.
    """
    provenance.verify(raster)
    built, mask = masked_field({**config["field"], "raster": str(raster)}, config["mission"]["n_robots"])
    built.save(out_npz)
    from msgutil.data.quicklook import quicklook  # noqa: PLC0415 - matplotlib: only this stage draws

    quicklook(built, out_png, water=None if mask is None else mask.water)
