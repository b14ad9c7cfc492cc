"""HDF5 recordings: one dataset per channel (nested groups allowed, named by their path) and an ``fs_hz`` file
attribute; datasets are sliced, never loaded whole."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from gearfault.io.readers._source import Flat, Source, stored_fs
from gearfault.signals import Recording

NAME = "hdf5"
EXTENSIONS = (".h5", ".hdf5")


def open_source(path: Path, fmt: str, wanted: list[str], *, mat: bool = False) -> Source:
    """Every dataset of the file; the rate from ``fs_hz`` (a dataset in MAT v7.3 files, an attribute otherwise)."""
    f = h5py.File(path, "r")
    found: dict[str, Any] = {}

    def visit(name: str, obj: Any) -> None:
        if isinstance(obj, h5py.Dataset) and not name.startswith("#"):
            found[name] = obj

    f.visititems(visit)
    fs = None
    if mat and "fs_hz" in found:
        fs = stored_fs(path, found.pop("fs_hz")[()])
    elif "fs_hz" in f.attrs:
        fs = stored_fs(path, f.attrs["fs_hz"])
    arrays = {k: Flat(v) for k, v in found.items()}
    lengths = {k: int(np.prod(v.shape)) for k, v in found.items()}
    return Source(path, fmt, list(found), arrays, lengths, fs, [f])


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """One dataset per channel, ``fs_hz`` and the metadata as JSON attributes."""
    with h5py.File(tmp, "w") as f:
        for k, v in channels.items():
            f[k] = v
        f.attrs["fs_hz"] = rec.fs_hz
        f.attrs["metadata_json"] = json.dumps(dict(rec.metadata), default=str)
