"""MATLAB recordings: MAT v5 (``scipy.io.loadmat``, the wanted variables only) and MAT v7.3 (HDF5 with MATLAB's
header, sliced); one variable per channel and, optionally, ``fs_hz``."""

from __future__ import annotations

import struct
from pathlib import Path

import h5py
import numpy as np
import scipy.io

from gearfault.core.errors import InputError
from gearfault.io.readers import hdf5
from gearfault.io.readers._source import Source, stored_fs
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY`.
NAME = "mat"
#: File extensions read as MATLAB files (v5 or v7.3, told apart by content).
EXTENSIONS = (".mat",)
_MAT73_HEADER = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created by: gearfault. HDF5 schema 1.00 ."


def _check_complete_v5(path: Path) -> None:
    """Walk the top-level data elements of a MAT v5 file: one that declares more bytes than the file holds is a
    truncated file. scipy would read the variables before the cut and drop the rest without a word."""
    size = path.stat().st_size
    with open(path, "rb") as fh:
        head = fh.read(128)
        if len(head) < 128 or head[126:128] not in (b"IM", b"MI"):
            return  # MAT v4 or not MATLAB at all: scipy says what it is
        end = "<" if head[126:128] == b"IM" else ">"
        at, count = 128, 0
        while at < size:
            fh.seek(at)
            tag = fh.read(8)
            if len(tag) < 8:
                at += 8
                break
            mdtype, nbytes = struct.unpack(end + "II", tag)
            # a "small data element" packs its size in the upper half of the first word and takes 8 bytes
            at += 8 if mdtype >> 16 else 8 + nbytes + (-nbytes % 8 if mdtype != 15 else 0)
            count += 1
    declared = at
    if declared > size:
        raise InputError(
            f"{path}: MAT data elements 1-{count} need {declared - 128} bytes after the header, but the file holds "
            f"{size - 128}: the file is truncated; copy it again from the source, or save it again"
        )


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """The file's variables (those in ``wanted`` loaded for v5) and its ``fs_hz``.

    Parameters
    ----------
    path : pathlib.Path
        A MAT v5 file, or a MAT v7.3 (HDF5) file, which :func:`gearfault.io.readers.hdf5.open_source` opens.
    fmt : str
        The registry name ("mat"), kept on the source.
    wanted : list of str
        The variables :func:`scipy.io.loadmat` loads from a v5 file (squeezed); the others are
        listed with an unknown length.

    Returns
    -------
    Source
        Every variable but ``fs_hz`` as a channel; the rate from ``fs_hz`` [Hz] when the file has it.

    Raises
    ------
    InputError
        If a v5 file holds fewer bytes than its data elements declare (truncated), or the file's ``fs_hz``
        variable holds anything but one positive number.
    """
    if h5py.is_hdf5(path):  # MAT v7.3
        return hdf5.open_source(path, fmt, wanted, mat=True)
    _check_complete_v5(path)
    names = [n for n, _shape, _cls in scipy.io.whosmat(path)]
    m = scipy.io.loadmat(path, squeeze_me=True, variable_names=[w for w in [*wanted, "fs_hz"] if w in names])
    fs = stored_fs(path, m["fs_hz"]) if "fs_hz" in m else None
    channels = [n for n in names if n != "fs_hz"]
    arrays = {}
    for k in (k for k in wanted if k in m):
        arrays[k] = np.atleast_1d(np.asarray(m[k]))  # a matrix is refused when read, unless picked
    lengths = {k: (arrays[k].size if k in arrays else -1) for k in channels}
    return Source(path, fmt, channels, arrays, lengths, fs)


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str, *, version: str = "5") -> None:
    """Write MAT v5 by ``scipy.io.savemat``, or v7.3 as HDF5 behind MATLAB's 512-byte header.

    Parameters
    ----------
    tmp : pathlib.Path
        Target of the MAT file.
    rec : Recording
        Its ``fs_hz`` [Hz] is stored as the variable ``fs_hz``.
    channels : dict of str to ndarray
        One MATLAB variable per entry.
    fmt : str
        Ignored here; ``version`` picks the variant.
    version : str
        "5" or "7.3" (default "5"); any other value writes v5.
    """
    if version == "7.3":
        with h5py.File(tmp, "w", userblock_size=512) as f:
            for k, v in channels.items():
                f[k] = v
            f["fs_hz"] = rec.fs_hz
        with open(tmp, "r+b") as fh:
            fh.write(_MAT73_HEADER.ljust(116, b" ") + b"\x00" * 8 + b"\x00\x02IM")
    else:
        scipy.io.savemat(tmp, {**channels, "fs_hz": rec.fs_hz})
