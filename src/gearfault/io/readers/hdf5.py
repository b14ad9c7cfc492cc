"""HDF5 recordings: one dataset per channel (nested groups allowed, named by their path) and an ``fs_hz`` file
attribute; datasets are sliced, never loaded whole.

Only samples stored in the file itself are read: a channel that is an external link, a virtual dataset or a
dataset in external raw storage is refused (any of them reads another file, which the manifest's
``measured.data_folders`` does not vouch for). Soft links within the file are followed.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from gearfault.core.errors import InputError
from gearfault.io.readers._source import Flat, Source, hdf5_truncation, stored_fs
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY`.
NAME = "hdf5"
#: File extensions read as HDF5.
EXTENSIONS = (".h5", ".hdf5")


def _datasets(f: h5py.File) -> tuple[dict[str, Any], dict[str, str]]:
    """The datasets whose samples the file holds (by path; soft links within the file resolved), and what the
    others are: external links, virtual datasets and datasets in external raw files, each of which reads
    samples from another file."""
    found: dict[str, Any] = {}
    indirect: dict[str, str] = {}

    def visit(name: str, link: Any) -> None:
        if name.startswith("#"):  # MATLAB's #refs# and #subsystem#
            return
        if isinstance(link, h5py.ExternalLink):
            indirect[name] = f"an external link to {link.filename}:{link.path}"
            return
        obj = f.get(name)
        if not isinstance(obj, h5py.Dataset):
            return
        if obj.is_virtual:
            sources = sorted({vs.file_name for vs in obj.virtual_sources()})
            indirect[name] = f"a virtual dataset of samples in {', '.join(sources)}"
        elif obj.external:
            indirect[name] = f"a dataset whose samples are stored in the raw file {obj.external[0][0]!s}"
        else:
            found[name] = obj

    f.visititems_links(visit)
    return found, indirect


def _refuse_indirection(path: Path, wanted: list[str], indirect: dict[str, str]) -> None:
    for name in wanted:
        if name in indirect:
            raise InputError(
                f"{path}: channel {name!r} is {indirect[name]}; gearfault reads only samples stored in the file "
                f"itself (a link may reach any file on the machine, outside measured.data_folders): copy the "
                f"samples into the file (e.g. h5copy, or save the variable again) and read that copy"
            )


def check_indirection(path: Path, wanted: list[str]) -> None:
    """Refuse a wanted channel of an HDF5-based file (netCDF-4, MAT v7.3) whose samples live in another file.

    Parameters
    ----------
    path : pathlib.Path
        The file (HDF5 underneath).
    wanted : list of str
        The channels to be read, by their path in the file.

    Raises
    ------
    InputError
        If one of them is an external link, a virtual dataset or a dataset in external raw storage.
    """
    with h5py.File(path, "r") as f:
        _refuse_indirection(path, wanted, _datasets(f)[1])


def open_source(path: Path, fmt: str, wanted: list[str], *, mat: bool = False) -> Source:
    """Every dataset of the file; the rate from ``fs_hz`` (a dataset in MAT v7.3 files, an attribute otherwise).

    Parameters
    ----------
    path : pathlib.Path
        The HDF5 (or MAT v7.3) file, opened read-only until the source is closed.
    fmt : str
        Kept on the source ("hdf5", or "mat" when :mod:`~gearfault.io.readers.mat` delegates here).
    wanted : list of str
        The channels to be read: each is refused if its samples live in another file (an external link, a
        virtual dataset, external raw storage). Every dataset is sliced on demand.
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
        If the file is shorter than its superblock declares (truncated), a wanted channel's samples live in
        another file, or ``fs_hz`` (the file attribute, or
        the MAT v7.3 dataset) is not a single positive number.
    """
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise (hdf5_truncation(path, exc) or exc) from None
    found, indirect = _datasets(f)
    _refuse_indirection(path, wanted, indirect)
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
