"""HDF5 recordings: one dataset per channel (nested groups allowed, named by their path) and an ``fs_hz`` file
attribute; datasets are sliced, never loaded whole."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from gearfault.io.readers._source import Flat, Source, hdf5_truncation, stored_fs
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY`.
NAME = "hdf5"
#: File extensions read as HDF5.
EXTENSIONS = (".h5", ".hdf5")


def open_source(path: Path, fmt: str, wanted: list[str], *, mat: bool = False) -> Source:
    """Every dataset of the file; the rate from ``fs_hz`` (a dataset in MAT v7.3 files, an attribute otherwise).

    Parameters
    ----------
    path : pathlib.Path
        The HDF5 (or MAT v7.3) file, opened read-only until the source is closed.
    fmt : str
        Kept on the source ("hdf5", or "mat" when :mod:`~gearfault.io.readers.mat` delegates here).
    wanted : list of str
        Not needed: every dataset is sliced on demand.
    mat : bool
        The file is MAT v7.3: ``fs_hz`` is a dataset there, and is not listed as a channel.

    Returns
    -------
    Source
        Every dataset (by its path in the file, MATLAB's ``#refs#`` groups left out) as a flattened
        :class:`~gearfault.io.readers._source.Flat` view.

    Raises
    ------
    InputError
        If the file is shorter than its superblock declares (truncated), or ``fs_hz`` (the file attribute, or
        the MAT v7.3 dataset) is not a single positive number.
    """
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise (hdf5_truncation(path, exc) or exc) from None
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
    arrays = {k: Flat(v, path, k) for k, v in found.items()}
    lengths = {k: int(np.prod(v.shape)) for k, v in found.items()}
    own = {k: stored_fs(path, v.attrs["fs_hz"], f"{k}'s fs_hz") for k, v in found.items() if "fs_hz" in v.attrs}
    return Source(path, fmt, list(found), arrays, lengths, fs, [f], channel_fs=own)


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """Write one dataset per channel, and ``fs_hz`` and the metadata (as JSON) as file attributes.

    Parameters
    ----------
    tmp : pathlib.Path
        The HDF5 file to create.
    rec : Recording
        Gives ``fs_hz`` [Hz] and ``metadata`` (values that JSON cannot hold are written as str).
    channels : dict of str to ndarray
        Written at the root of the file, one dataset per name.
    fmt : str
        Unused ("hdf5").
    """
    with h5py.File(tmp, "w") as f:
        for k, v in channels.items():
            f[k] = v
        f.attrs["fs_hz"] = rec.fs_hz
        f.attrs["metadata_json"] = json.dumps(dict(rec.metadata), default=str)
