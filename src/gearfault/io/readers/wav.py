"""WAV recordings: each channel of the file (``0``, ``1``, ...), memory mapped where the encoding allows.

Integer PCM is scaled to [-1, 1) by its full scale, as the WAV convention has it: signed 16-, 24- and 32-bit
samples are divided by 2^(bits-1) (scipy reads 24-bit samples left-aligned in 32 bits, so 2^31 there), and
unsigned 8-bit samples, whose zero is 128, become (x - 128) / 128. Every integer sample so maps to an exact
binary fraction. Float samples are read as they are.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import scipy.io.wavfile

from gearfault.core.errors import InputError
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


def _declared_data(path: Path) -> tuple[int, int] | None:
    """(bytes the ``data`` chunk declares, bytes present after its header), walking the RIFF/RIFX/RF64 chunks;
    None when the file is not RIFF-shaped enough to tell (scipy then says what is wrong)."""
    size = path.stat().st_size
    with open(path, "rb") as fh:
        head = fh.read(12)
        if len(head) < 12 or head[8:12] != b"WAVE" or head[:4] not in (b"RIFF", b"RIFX", b"RF64"):
            return None
        end = ">" if head[:4] == b"RIFX" else "<"
        rf64_data = None
        at = 12
        while at + 8 <= size:
            fh.seek(at)
            cid, n = struct.unpack(end + "4sI", fh.read(8))
            if cid == b"ds64" and n >= 24:  # RF64: the 64-bit sizes, the data chunk's second
                rf64_data = struct.unpack("<QQ", fh.read(16))[1]
            if cid == b"data":
                declared = rf64_data if (head[:4] == b"RF64" and n == 0xFFFFFFFF and rf64_data) else n
                return int(declared), size - (at + 8)
            at += 8 + n + (n & 1)  # chunks are padded to an even size
    return None


def _check_complete(path: Path) -> None:
    """Refuse a WAV file whose ``data`` chunk declares more bytes than the file holds (a cut copy or an
    unfinished recording); scipy would read the samples that are there without a word."""
    found = _declared_data(path)
    if found is None:
        return
    declared, present = found
    if declared == 0xFFFFFFFF:
        raise InputError(
            f"{path}: the WAV data chunk declares 0xFFFFFFFF bytes, what a recorder writes before it knows the length "
            f"(the recording was never finalised); finalise the file (e.g. sox in.wav out.wav) so that its header "
            f"states its length"
        )
    if declared > present:
        raise InputError(
            f"{path}: the WAV header declares {declared} bytes of samples but the file holds {present}: the file "
            f"is truncated; copy it again from the source, or cut the recording properly"
        )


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

    Raises
    ------
    InputError
        If the ``data`` chunk declares more bytes than the file holds (a truncated file), or 0xFFFFFFFF, the
        size an unfinished recording carries.
    """
    _check_complete(path)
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
