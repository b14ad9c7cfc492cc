"""NPZ recordings: one array per channel and, optionally, ``fs_hz``. Nothing is ever unpickled."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.io.readers._source import Source, stored_fs
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY`.
NAME = "npz"
#: File extensions read as NPZ.
EXTENSIONS = (".npz",)


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """The archive's arrays (those in ``wanted`` loaded) and its ``fs_hz``.

    Parameters
    ----------
    path : pathlib.Path
        The NPZ archive (pickles refused).
    fmt : str
        Kept on the source ("npz").
    wanted : list of str
        The arrays to load whole; the others are listed with an unknown length.

    Returns
    -------
    Source
        The archive's arrays, ``fs_hz`` excepted, as channels, and the rate [Hz] it stores, if any.

    Raises
    ------
    InputError
        When the archive's ``fs_hz`` is not a single, finite, positive number.
    """
    z = np.load(path, allow_pickle=False)
    names = [k for k in z.files if k != "fs_hz"]
    fs = stored_fs(path, z["fs_hz"]) if "fs_hz" in z.files else None
    arrays = {}
    for k in (k for k in wanted if k in z.files):
        arrays[k] = z[k]  # a matrix is refused when read, unless the manifest picks a row or column
    lengths = {k: (arrays[k].size if k in arrays else -1) for k in names}
    return Source(path, fmt, names, arrays, lengths, fs, [z])


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """Write one array per channel and ``fs_hz`` into an uncompressed archive.

    Parameters
    ----------
    tmp : pathlib.Path
        The archive to create.
    rec : Recording
        Its rate ``fs_hz`` [Hz] is stored beside the channels.
    channels : dict of str to ndarray
        The arrays, saved under their names.
    fmt : str
        Not read: always "npz".
    """
    with open(tmp, "wb") as fh:
        np.savez(fh, fs_hz=rec.fs_hz, **channels)
