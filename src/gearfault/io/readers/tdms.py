"""TDMS recordings (NI / LabVIEW): channels ``group/channel``, streamed with ``TdmsFile.open``; each channel's
rate from its own ``wf_increment`` property."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from gearfault.io.readers._source import Source, stored_fs
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY`.
NAME = "tdms"
#: File extensions read as TDMS.
EXTENSIONS = (".tdms",)
#: Samples per segment when writing, as a DAQ streams them; readers can then fetch a slice cheaply.
SEGMENT = 1 << 16


class _Channel:
    def __init__(self, ch: Any) -> None:
        self.ch = ch

    def __getitem__(self, sl: slice) -> np.ndarray:
        start, stop, _ = sl.indices(len(self.ch))
        return np.asarray(self.ch.read_data(offset=start, length=max(stop - start, 0)))


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """Every channel of every group, streamed with ``TdmsFile.open``.

    Parameters
    ----------
    path : pathlib.Path
        The TDMS file, open until the source is closed.
    fmt : str
        Stored on the source as its format (always "tdms").
    wanted : list of str
        Not needed: channels are read by offset and length.

    Returns
    -------
    Source
        Channels named ``group/channel``; each channel's rate is its own 1 / ``wf_increment`` [Hz] (channels
        of one file may have different rates); no file-wide rate.

    Raises
    ------
    InputError
        If that rate is not a positive number.
    """
    from nptdms import TdmsFile

    td = TdmsFile.open(path)
    names: list[str] = []
    lengths: dict[str, int] = {}
    arrays: dict[str, Any] = {}
    rates: dict[str, float] = {}
    for group in td.groups():
        for ch in group.channels():
            name = f"{group.name}/{ch.name}"
            names.append(name)
            lengths[name] = len(ch)
            arrays[name] = _Channel(ch)
            inc = ch.properties.get("wf_increment")
            if inc:
                rates[name] = stored_fs(path, 1.0 / float(inc), f"1 / wf_increment of {name!r}")
    return Source(path, fmt, names, arrays, lengths, None, [td], channel_fs=rates)


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """Write group ``data``, one channel per array, in segments of :data:`SEGMENT` samples.

    Parameters
    ----------
    tmp : pathlib.Path
        The TDMS file to write.
    rec : Recording
        Gives the length (its signal's) and ``wf_increment`` = 1 / ``fs_hz`` [s], set in the first segment.
    channels : dict of str to ndarray
        One TDMS channel per entry, each as long as the signal.
    fmt : str
        Unused by this writer ("tdms").
    """
    from nptdms import ChannelObject, TdmsWriter

    n = rec.signal.size
    with TdmsWriter(str(tmp)) as w:
        for i in range(0, max(n, 1), SEGMENT):
            props = {"wf_increment": 1.0 / rec.fs_hz} if i == 0 else {}
            w.write_segment(
                [ChannelObject("data", k, v[i : i + SEGMENT], properties=props) for k, v in channels.items()]
            )
