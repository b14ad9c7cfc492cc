"""NPZ recordings: one array per channel and, optionally, ``fs_hz``. Nothing is ever unpickled."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.io.readers._source import Source, stored_fs
from gearfault.signals import Recording

NAME = "npz"
EXTENSIONS = (".npz",)


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """The archive's arrays (those in ``wanted`` loaded) and its ``fs_hz``."""
    z = np.load(path, allow_pickle=False)
    names = [k for k in z.files if k != "fs_hz"]
    fs = stored_fs(path, z["fs_hz"]) if "fs_hz" in z.files else None
    arrays = {k: np.ravel(z[k]) for k in wanted if k in z.files}
    lengths = {k: (arrays[k].size if k in arrays else -1) for k in names}
    return Source(path, fmt, names, arrays, lengths, fs, [z])


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """One array per channel and ``fs_hz``."""
    with open(tmp, "wb") as fh:
        np.savez(fh, fs_hz=rec.fs_hz, **channels)
