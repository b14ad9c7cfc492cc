"""NPY recordings: a 1-D array (one channel, named ``0``) or a 2-D array of channels x samples (``0``, ``1``, ...;
with the manifest's ``channel_axis: 1``, samples x channels), memory mapped. The file stores no sampling rate."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.core.errors import InputError
from gearfault.io.readers._source import Source
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY`.
NAME = "npy"
#: File extensions read as NPY.
EXTENSIONS = (".npy",)


def _check_complete(path: Path) -> None:
    """Refuse an NPY file that holds fewer data bytes than its header's shape and dtype declare."""
    with open(path, "rb") as fh:
        try:
            version = np.lib.format.read_magic(fh)
            read = np.lib.format.read_array_header_1_0 if version == (1, 0) else np.lib.format.read_array_header_2_0
            shape, _fortran, dtype = read(fh)
        except Exception:  # not an NPY header at all: np.load says what is wrong
            return
        start = fh.tell()
    if dtype.hasobject:
        return  # object arrays are pickles, refused by np.load
    declared = int(np.prod(shape, dtype=np.int64)) * dtype.itemsize
    present = path.stat().st_size - start
    if present < declared:
        raise InputError(
            f"{path}: the NPY header declares an array of shape {tuple(shape)} ({dtype}, {declared} bytes) but the "
            f"file holds {present} bytes of data: the file is truncated; copy it again from the source"
        )


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """Every row of the array as a channel, by index.

    Parameters
    ----------
    path : pathlib.Path
        The NPY file, memory mapped (never unpickled).
    fmt : str
        "npy", the name the source keeps.
    wanted : list of str
        Ignored: a channel is a row of the memory map, read by slicing.

    Returns
    -------
    Source
        Channels ``"0"``, ``"1"``, ... (the rows; :meth:`~gearfault.io.readers._source.Source.channels_along`
        names the columns instead); no sampling rate (the caller gives ``fs_hz``).

    Raises
    ------
    InputError
        If the file holds fewer bytes than its header declares (truncated), or the array is neither 1-D nor
        2-D.
    """
    _check_complete(path)
    arr = np.load(path, mmap_mode="r", allow_pickle=False)
    if arr.ndim not in (1, 2):
        raise InputError(
            f"{path}: an array of shape {arr.shape}; an NPY recording is 1-D (one channel) or 2-D (channels x samples)"
        )
    matrix = arr if arr.ndim == 2 else None
    arr = arr.reshape(1, -1) if arr.ndim == 1 else arr
    names = [str(i) for i in range(arr.shape[0])]
    arrays = {str(i): arr[i] for i in range(arr.shape[0])}
    return Source(path, fmt, names, arrays, {n: arr.shape[1] for n in names}, matrix=matrix)


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """Write the channels stacked as rows of one 2-D array (the signal first); the rate is not stored.

    Parameters
    ----------
    tmp : pathlib.Path
        Where the NPY array goes.
    rec : Recording
        Unused: an NPY file holds samples only.
    channels : dict of str to ndarray
        The rows, in order (all of one length).
    fmt : str
        Unused.
    """
    with open(tmp, "wb") as fh:
        np.save(fh, np.vstack(list(channels.values())))
