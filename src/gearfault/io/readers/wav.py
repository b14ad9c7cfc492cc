"""WAV recordings: each channel of the file (``0``, ``1``, ...), memory mapped where the encoding allows; integer
PCM is scaled to [-1, 1] by its type's maximum, float samples are read as they are."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.io.wavfile

from gearfault.io.readers._source import Source
from gearfault.signals import Recording

NAME = "wav"
EXTENSIONS = (".wav",)


class _Scaled:
    def __init__(self, arr: np.ndarray, scale: float) -> None:
        self.arr, self.scale = arr, scale

    def __getitem__(self, sl: slice) -> np.ndarray:
        return np.asarray(self.arr[sl], dtype=float) / self.scale


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """Every channel, by index, and the file's rate."""
    try:
        rate, data = scipy.io.wavfile.read(path, mmap=True)
    except ValueError:  # compressed or odd encodings cannot be memory mapped
        rate, data = scipy.io.wavfile.read(path)
    data = data.reshape(-1, 1) if data.ndim == 1 else data
    scale = float(np.iinfo(data.dtype).max) if np.issubdtype(data.dtype, np.integer) else 1.0
    names = [str(i) for i in range(data.shape[1])]
    arrays = {str(i): _Scaled(data[:, i], scale) for i in range(data.shape[1])}
    return Source(path, fmt, names, arrays, {n: data.shape[0] for n in names}, float(rate))


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """32-bit float samples, one channel per array, at the recording's rate (rounded to whole Hz)."""
    data = np.vstack(list(channels.values())).T.astype(np.float32)
    scipy.io.wavfile.write(tmp, int(round(rec.fs_hz)), data)
