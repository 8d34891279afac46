"""Checksums of input rasters: a ``SHA256SUMS`` manifest beside the data files.

The manifest has ``sha256sum``'s format (``<64 hex digits>  <file name>`` per line, names
relative to the manifest's directory), so ``sha256sum -c SHA256SUMS`` checks it too.
:func:`verify` checks the files of one raster (the data file and its ENVI header) that
the manifest lists; a raster without a manifest, or not listed in it, is not checked.
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

from msgutil.data.field import RasterError

MANIFEST = "SHA256SUMS"
_LINE = re.compile(r"^([0-9a-fA-F]{64}) [ *](.+)$")


class ChecksumError(RasterError):
    """A data file's sha256 differs from its manifest entry (or a listed file is missing)."""


def sha256(path: str | Path) -> str:
    """Hex sha256 digest of the file at ``path``."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def read_manifest(path: str | Path) -> dict[str, str]:
    """{file name: lower-case hex digest} from a ``SHA256SUMS`` file."""
    entries = {}
    for number, line in enumerate(Path(path).read_text().splitlines(), start=1):
        if not line.strip():
            continue
        match = _LINE.match(line)
        if match is None:
            raise ChecksumError(f"{path}: line {number} is not '<sha256>  <file name>': {line!r}")
        entries[match.group(2)] = match.group(1).lower()
    return entries


def _entries(raster: Path) -> tuple[Path | None, dict[str, str]]:
    """(the manifest beside ``raster`` or None, its entries for the raster's files).

    The raster's files: those with its stem (``x.img`` and ``x.hdr``, whichever is given)
    and ``<name>.hdr`` (ENVI's other header name).
    """
    manifest = raster.parent / MANIFEST
    if not manifest.is_file():
        return None, {}
    listed = read_manifest(manifest)
    return manifest, {
        name: digest
        for name, digest in listed.items()
        if Path(name).stem == raster.stem or name == f"{raster.name}.hdr"
    }


def inputs(raster: str | Path) -> list[str]:
    """The files :func:`verify` reads for ``raster`` besides itself (its listed companions
    and the manifest): the field rule's extra inputs. Empty without a manifest."""
    raster = Path(raster)
    manifest, entries = _entries(raster)
    if manifest is None or not entries:
        return []
    return sorted(str(raster.parent / name) for name in entries if name != raster.name) + [str(manifest)]


def verify(raster: str | Path) -> list[Path]:
    """Check the sha256 of every file of ``raster`` listed in the manifest beside it.

    Returns the files checked (empty when there is no manifest or no entry). Raises
    ChecksumError naming the file, the manifest and both digests on a mismatch.
    """
    raster = Path(raster)
    manifest, entries = _entries(raster)
    checked = []
    for name, expected in sorted(entries.items()):
        path = raster.parent / name
        if not path.is_file():
            raise ChecksumError(f"{path}: listed in {manifest} but missing")
        actual = sha256(path)
        if actual != expected:
            raise ChecksumError(
                f"{path}: sha256 mismatch: the file has {actual}, {manifest} expects {expected} "
                "(the data file is corrupt or was changed; restore it from the repository)"
            )
        checked.append(path)
    return checked
