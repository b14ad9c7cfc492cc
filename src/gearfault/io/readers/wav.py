"""WAV recordings: each channel of the file (``0``, ``1``, ...), memory mapped where the encoding allows.

Integer PCM is scaled to [-1, 1) by its full scale, as the WAV convention has it: signed 16-, 24- and 32-bit
samples are divided by 2^(bits-1) (scipy reads 24-bit samples left-aligned in 32 bits, so 2^31 there), and
unsigned 8-bit samples, whose zero is 128, become (x - 128) / 128. Every integer sample so maps to an exact
binary fraction. Float samples are read as they are.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.io.wavfile

from gearfault.io.readers._source import Source
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY`.
NAME = "wav"
#: File extensions read as WAV.
EXTENSIONS = (".wav",)


class _Scaled:
    def __init__(self, arr: np.ndarray, offset: float, scale: float) -> None:
        self.arr, self.offset, self.scale = arr, offset, scale

    def __getitem__(self, sl: slice) -> np.ndarray:
        return (np.asarray(self.arr[sl], dtype=float) - self.offset) / self.scale


def _offset_and_scale(dtype: np.dtype) -> tuple[float, float]:
    """Zero and full scale of a sample type: (0, 2^(bits-1)) signed, (2^(bits-1), 2^(bits-1)) unsigned, (0, 1)
    float."""
    if np.issubdtype(dtype, np.signedinteger):
        return 0.0, -float(np.iinfo(dtype).min)
    if np.issubdtype(dtype, np.unsignedinteger):
        half = float(np.iinfo(dtype).max // 2 + 1)
        return half, half
    return 0.0, 1.0


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """Every channel, by index, and the file's rate.

    Parameters
    ----------
    path : pathlib.Path
        The WAV file, memory mapped unless its encoding prevents it.
    fmt : str
        "wav" (kept on the returned source).
    wanted : list of str
        Not used; each channel is a column of the sample array, sliced on demand.

    Returns
    -------
    Source
        Channels ``"0"``, ``"1"``, ...; integer samples scaled by their full scale (module docstring); the file's
        rate [Hz].
    """
    try:
        rate, data = scipy.io.wavfile.read(path, mmap=True)
    except ValueError:  # compressed or odd encodings cannot be memory mapped
        rate, data = scipy.io.wavfile.read(path)
    data = data.reshape(-1, 1) if data.ndim == 1 else data
    offset, scale = _offset_and_scale(data.dtype)
    names = [str(i) for i in range(data.shape[1])]
    arrays = {str(i): _Scaled(data[:, i], offset, scale) for i in range(data.shape[1])}
    return Source(path, fmt, names, arrays, {n: data.shape[0] for n in names}, float(rate))


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """Write 32-bit float samples, one channel per array, at the recording's rate (rounded to whole Hz).

    Parameters
    ----------
    tmp : pathlib.Path
        Path of the WAV file.
    rec : Recording
        Its ``fs_hz`` [Hz], rounded, is the file's rate.
    channels : dict of str to ndarray
        Interleaved as the file's channels, in order.
    fmt : str
        "wav"; not used.
    """
    data = np.vstack(list(channels.values())).T.astype(np.float32)
    scipy.io.wavfile.write(tmp, int(round(rec.fs_hz)), data)
