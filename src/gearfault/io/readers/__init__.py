"""Readers and writers of vibration recordings: CSV/TSV, NPY/NPZ, MAT v5 and v7.3, WAV, HDF5, netCDF, TDMS.

One module per format (:mod:`~gearfault.io.readers.csv`, ``npy``, ``npz``, ``mat``, ``wav``, ``hdf5``, ``netcdf``,
``tdms``) holds its reader (``open_source``: the file's channels as a :class:`~gearfault.io.readers._source.Source`)
and its writer (``write``); :data:`REGISTRY` maps each format name to its module and :data:`FORMATS` each file
extension to its format.

:func:`read_recording` returns a :class:`~gearfault.signals.recording.Recording` in
SI units (``raw / sensitivity``). Every problem names the file and what to fix:
an unknown format, a corrupt or truncated file, a folder or a missing file, a
missing channel (with the channels that exist), complex or non-numeric samples,
a sampling rate that is missing, not a positive number or disagrees with the one
stored in the file, a CSV time column that does not increase, has a gap or
jitters off the uniform grid, a file shorter than its header declares (every
format: WAV data chunk, NPY shape, MAT v5 data elements, HDF5 superblock, netCDF-3
variables, TDMS segments, a CSV whose last line is cut), NaN or Inf
samples, values beyond the float32 range the artefacts store. Nothing is ever
unpickled. A signal that sits at its extreme value for more than 0.1 % of the
samples raises a :class:`ClippingWarning`.

:func:`write_recording` writes the same formats (for tests, examples and the
synthetic rig).

Reading and writing
-------------------
read_recording
    One channel (and optionally a tacho channel) of a recording file, in SI units.
probe_recording
    What a file's header says (channels, the channel's sampling rate and length) without reading its samples.
RecordingHeader
    What :func:`probe_recording` returns.
iter_chunks
    The raw samples of one channel, a chunk at a time, without loading the whole file.
write_recording
    A recording in any of the formats, atomically (signal under its channel name, tacho as ``tacho``).
ClippingWarning
    Warned when the signal looks clipped.
REGISTRY, FORMATS
    Format name -> the module that reads and writes it; file extension -> format name.

Format modules
--------------
csv
    CSV and TSV: a header row, an optional time column that gives the rate, one column per channel.
npy
    A 1-D array or a channels x samples array, memory mapped; no stored rate.
npz
    One array per channel and, optionally, ``fs_hz``.
mat
    MAT v5 (wanted variables loaded) and MAT v7.3 (HDF5, sliced), with an optional ``fs_hz``.
wav
    Each channel of a WAV file, integer PCM scaled by its type's maximum.
hdf5
    One dataset per channel and an ``fs_hz`` attribute, sliced; samples stored in another file (external
    links, virtual datasets, external raw storage) refused, also for netCDF-4 and MAT v7.3 by
    ``hdf5.check_indirection``.
netcdf
    One variable per channel and an ``fs_hz`` global attribute, sliced.
tdms
    NI / LabVIEW TDMS channels ``group/channel``, streamed; the rate from ``wf_increment``.

What every format module defines
--------------------------------
NAME, EXTENSIONS
    The format's name in :data:`REGISTRY` and the file extensions read as it.
open_source
    The file's channels as a ``Source`` (wanted channels loaded, or sliced on demand) and the rate it stores.
write
    A recording's channels written to a (temporary) file in the format.
ROWS, JITTER, SEGMENT
    Rows per block when reading CSV/TSV and the largest distance of a written time from the uniform grid, in
    steps (``csv``); samples per segment when writing TDMS (``tdms``).
"""

from __future__ import annotations

import contextlib
import os
import stat
import warnings
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from gearfault.core.atomic import atomic_path, file_kind
from gearfault.core.errors import InputError
from gearfault.io.readers import csv, hdf5, mat, netcdf, npy, npz, tdms, wav
from gearfault.signals.recording import Recording

_FLOAT32_MAX = float(np.finfo(np.float32).max)
#: Format name -> the module that reads and writes it.
REGISTRY: dict[str, ModuleType] = {
    "csv": csv,
    "tsv": csv,
    "npy": npy,
    "npz": npz,
    "mat": mat,
    "wav": wav,
    "hdf5": hdf5,
    "netcdf": netcdf,
    "tdms": tdms,
}
#: File extension -> format name.
FORMATS = {ext: ("tsv" if ext == ".tsv" else m.NAME) for m in dict.fromkeys(REGISTRY.values()) for ext in m.EXTENSIONS}


class ClippingWarning(UserWarning):
    """The signal looks clipped (it sits at its extreme value for many samples)."""


def _format(path: Path, fmt: str | None) -> str:
    if fmt is not None:
        if fmt not in set(FORMATS.values()):
            raise InputError(f"{path}: format {fmt!r} is not supported; use one of {sorted(set(FORMATS.values()))}")
        return fmt
    ext = path.suffix.lower()
    if ext not in FORMATS:
        raise InputError(
            f"{path}: unknown recording format {ext or '(no extension)'!r}; supported extensions: "
            f"{', '.join(sorted(FORMATS))} (or pass format=)"
        )
    return FORMATS[ext]


def _pick(path: Path, channels: dict[str, Any], channel: str, what: str = "channel") -> np.ndarray:
    if channel not in channels:
        raise InputError(
            f"{path}: {what} {channel!r} not found; the file has {', '.join(map(repr, sorted(channels))) or 'none'}"
        )
    return np.asarray(channels[channel], dtype=float).ravel()


@contextlib.contextmanager
def _tdms_truncation(path: Path) -> Iterator[None]:
    """Refuse a truncated TDMS file: npTDMS reads it partially and only logs a warning, so catch that."""
    import logging

    class _Catch(logging.Handler):
        def __init__(self) -> None:
            super().__init__(logging.WARNING)
            self.messages: list[str] = []

        def emit(self, record: logging.LogRecord) -> None:
            self.messages.append(record.getMessage())

    catch = _Catch()
    loggers = [logging.getLogger(n) for n in ("nptdms", "nptdms.reader", "nptdms.tdms_segment")]
    saved = [(lg.handlers, lg.propagate) for lg in loggers]
    for lg in loggers:  # only this handler hears them: the error below says it once, by file
        lg.handlers, lg.propagate = [catch], False
    try:
        yield
    finally:
        for lg, (handlers, propagate) in zip(loggers, saved, strict=True):
            lg.handlers, lg.propagate = handlers, propagate
        if any("less data than expected" in m or "not a multiple" in m for m in catch.messages):
            raise InputError(
                f"{path}: the TDMS file's last segment declares more data than the file holds ({catch.messages[0]}): "
                "the file is truncated; copy it again from the source"
            )


@dataclass(frozen=True)
class _Layout:
    """Where a channel sits in a 2-D variable: the manifest's channel_axis, channel_index and tacho_index."""

    axis: int | None = None
    index: int | None = None
    tacho_index: int | None = None

    def check(self, path: Path, fmt: str, tacho_channel: str | None) -> None:
        for key, v in (("channel_axis", self.axis), ("channel_index", self.index), ("tacho_index", self.tacho_index)):
            if v is not None and (isinstance(v, bool) or not isinstance(v, int) or v < 0):
                raise InputError(f"{path}: {key} = {v!r}: must be a whole number >= 0")
        if self.axis is not None and self.axis not in (0, 1):
            raise InputError(
                f"{path}: channel_axis = {self.axis}: must be 0 (one channel per row) or 1 (one per column)"
            )
        picks = self.index is not None or self.tacho_index is not None
        if picks and self.axis is None:
            raise InputError(
                f"{path}: channel_index or tacho_index is given without channel_axis; give channel_axis (0: one "
                f"channel per row, 1: one per column) too"
            )
        if fmt == "npy" and picks:
            raise InputError(
                f"{path}: an NPY file's channels are named by their index; give channel: '<index>' with "
                f"channel_axis, not channel_index or tacho_index"
            )
        if self.axis is not None and not picks and fmt != "npy":
            raise InputError(
                f"{path}: channel_axis = {self.axis} is given without channel_index; give the row or column of the "
                f"signal as channel_index (and the tacho's as tacho_index)"
            )
        if self.tacho_index is not None and tacho_channel is None:
            raise InputError(f"{path}: tacho_index is given without tacho_channel; name the tacho's variable too")

    def view(self, src: Any, fmt: str, name: str, role: str) -> tuple[Any, int] | None:
        """The picked row or column of ``name`` for ``role`` ("signal" or "tacho"), or None to read it whole."""
        index = self.index if role == "signal" else self.tacho_index
        if self.axis is None or fmt == "npy" or index is None:
            return None
        return src.pick(name, self.axis, index, "channel_index" if role == "signal" else "tacho_index")


def _read_channels_chunked(
    path: Path, fmt: str, wanted: list[tuple[str, str]], chunk_samples: int, layout: _Layout
) -> tuple[dict[str, np.ndarray], dict[str, float | None], list[str]]:
    """The wanted (role, channel) pairs that exist, read (picked from a 2-D variable where the layout says so):
    role -> samples, role -> the channel's rate (None where the file stores none), and every channel name."""
    with _tdms_truncation(path):
        src = REGISTRY[fmt].open_source(path, fmt, list(dict.fromkeys(n for _r, n in wanted)))
        try:
            if fmt == "npy" and layout.axis is not None:
                src.channels_along(layout.axis)
            out, rates = {}, {}
            for role, name in wanted:
                if name not in src.channels:
                    continue
                picked = layout.view(src, fmt, name, role)
                n = src.length(name) if picked is None else picked[1]
                buf = np.empty(n)
                for i in range(0, n, chunk_samples):
                    j = min(i + chunk_samples, n)
                    buf[i:j] = src.read(name, i, j) if picked is None else src.read_view(name, picked[0], i, j)
                out[role], rates[role] = buf, src.rate(name)
            return out, rates, src.channels
        finally:
            src.close()


def _extremes(x: np.ndarray, block: int = 1 << 18) -> tuple[float, int]:
    """Largest |x| and how many samples reach it, block by block (no full-size temporary)."""
    if x.size == 0:
        return 0.0, 0
    peak = max(float(np.max(np.abs(x[i : i + block]))) for i in range(0, x.size, block))
    thr = peak * (1 - 1e-9)
    return peak, sum(int(np.count_nonzero(np.abs(x[i : i + block]) >= thr)) for i in range(0, x.size, block))


def iter_chunks(
    path: str | os.PathLike[str],
    *,
    channel: str,
    chunk_samples: int = 1 << 20,
    fmt: str | None = None,
    channel_axis: int | None = None,
    channel_index: int | None = None,
) -> Iterator[np.ndarray]:
    """The raw samples of one channel, ``chunk_samples`` at a time, without loading the whole file.

    For NPY, HDF5, MAT v7.3, WAV, netCDF and TDMS only one chunk is in memory at a time (see
    :class:`~gearfault.io.readers._source.Source`); CSV/TSV, NPZ and MAT v5 load the channel first.

    Parameters
    ----------
    path : str or path-like
        The recording file.
    channel : str
        The channel to read (named as for :func:`read_recording`).
    chunk_samples : int
        Samples per chunk (default 2**20).
    fmt : str, optional
        Force a format (a name of :data:`FORMATS`) instead of guessing it from the extension.
    channel_axis, channel_index : int, optional
        A row or column of a 2-D variable, as for :func:`read_recording`.

    Yields
    ------
    ndarray
        The next ``chunk_samples`` raw samples (the last chunk may be shorter), as float, not divided by any
        sensitivity.

    Raises
    ------
    InputError
        Naming the file: an unknown format, a folder or missing file, ``chunk_samples`` not a positive integer,
        a missing channel (listing those that exist), non-numeric samples, or a file that cannot be read in its
        format.
    """
    path = Path(path)
    kind = _format(path, fmt)
    _require_file(path)
    if isinstance(chunk_samples, bool) or not isinstance(chunk_samples, int) or chunk_samples < 1:
        raise InputError(f"chunk_samples = {chunk_samples!r}: must be a positive integer")
    layout = _Layout(channel_axis, channel_index)
    layout.check(path, kind, None)
    try:
        with _tdms_truncation(path):
            src = REGISTRY[kind].open_source(path, kind, [channel])
            if kind == "npy" and layout.axis is not None:
                src.channels_along(layout.axis)
    except InputError:
        raise
    except Exception as exc:
        raise _unreadable(path, kind, exc) from None
    try:
        if channel not in src.channels:
            _pick(path, dict.fromkeys(src.channels), channel)
        picked = layout.view(src, kind, channel, "signal")
        n = src.length(channel) if picked is None else picked[1]
        for i in range(0, n, chunk_samples):
            j = min(i + chunk_samples, n)
            try:
                chunk = src.read(channel, i, j) if picked is None else src.read_view(channel, picked[0], i, j)
            except InputError:
                raise
            except Exception as exc:  # a corrupt block in the middle of the file
                raise _unreadable(path, kind, exc) from None
            yield chunk
    finally:
        src.close()


def _require_file(path: Path) -> None:
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        where = "" if path.is_absolute() else f", relative to the working directory {Path.cwd()}"
        raise InputError(f"{path}: recording not found (looked for {path.resolve()}{where}); check the path") from None
    except OSError as exc:  # a symlink loop, a name too long, no permission on a folder of the path
        raise InputError(f"{path}: cannot open the recording ({os.strerror(exc.errno or 0)}); check the path") from None
    if stat.S_ISDIR(mode):
        raise InputError(f"{path}: is a folder, not a recording file; give the path of the file")
    if not stat.S_ISREG(mode):  # a FIFO would block the reader forever, a device would stream without end
        raise InputError(f"{path}: is {file_kind(mode)}, not a regular file; give the path of a recording file")


def _unreadable(path: Path, kind: str, exc: Exception) -> InputError:
    msg = str(exc).splitlines()[0][:160] if str(exc) else ""
    if "pickled" in msg or "allow_pickle" in msg:  # numpy suggests unsafe loading: we never load pickles
        msg = (
            "not a plain numpy array or archive: numpy could only unpickle it, and gearfault never unpickles files "
            "(that can run code)"
        )
    return InputError(
        f"{path}: cannot read as {kind} ({type(exc).__name__}: {msg}); is the file complete and in this format?"
    )


@dataclass(frozen=True)
class RecordingHeader:
    """What a recording file's header says about one channel, read without its samples.

    Parameters
    ----------
    path : str
        The file.
    format : str
        Its format's name in :data:`REGISTRY`.
    channels : tuple of str
        Every channel of the file.
    fs_hz : float or None
        The channel's sampling rate the file stores [Hz]; None when it stores none.
    n_samples : int
        The channel's samples; -1 where the container does not say without loading (NPZ, MAT v5).
    """

    path: str
    format: str
    channels: tuple[str, ...]
    fs_hz: float | None
    n_samples: int


def probe_recording(
    path: str | os.PathLike[str], *, channel: str, fmt: str | None = None, channel_axis: int | None = None
) -> RecordingHeader:
    """Read what a recording's header says about ``channel``: the file's channels, the rate and the length.

    The samples are not read (a CSV/TSV file's time column is, as it is the rate), so a manifest of long recordings
    is checked in seconds before any job runs (``gearfault validate-config``).

    Parameters
    ----------
    path : path-like
        The recording file.
    channel : str
        The channel the manifest names.
    fmt : str, optional
        Force a format instead of guessing it from the extension.
    channel_axis : int, optional
        As for :func:`read_recording` (NPY: 1 names the file's columns as channels).

    Returns
    -------
    RecordingHeader
        The channels, the channel's rate (or the file's; None when it stores none) and its length.

    Raises
    ------
    InputError
        Naming the file: an unknown format, a missing, special or unreadable file, a channel the file does not hold
        (listing those it does).
    """
    path = Path(path)
    kind = _format(path, fmt)
    _require_file(path)
    try:
        with _tdms_truncation(path):
            src = REGISTRY[kind].open_source(path, kind, [])
            try:
                if kind == "npy" and channel_axis is not None:
                    src.channels_along(channel_axis)
                names = tuple(src.channels)
                if channel not in names:
                    _pick(path, dict.fromkeys(names), channel)
                try:
                    n = int(src.length(channel))
                except Exception:  # containers that load a variable to know its length
                    n = -1
                return RecordingHeader(str(path), kind, names, src.rate(channel), n)
            finally:
                src.close()
    except InputError:
        raise
    except Exception as exc:  # the readers raise many types on corrupt input
        raise _unreadable(path, kind, exc) from None


def read_recording(
    path: str | os.PathLike[str],
    *,
    channel: str,
    fs_hz: float | None = None,
    units: str = "m s-2",
    sensitivity: float = 1.0,
    tacho_channel: str | None = None,
    fmt: str | None = None,
    metadata: dict[str, Any] | None = None,
    chunk_samples: int = 1 << 20,
    channel_axis: int | None = None,
    channel_index: int | None = None,
    tacho_index: int | None = None,
) -> Recording:
    """Read one channel (and optionally a tacho channel) of a recording.

    Parameters
    ----------
    path : path-like
        The recording file; its format is guessed from the extension (:data:`FORMATS`) unless ``fmt`` is given.
    channel : str
        Channel name (CSV column, NPZ/MAT/HDF5/netCDF variable, TDMS ``group/channel``, or the index
        as a string for NPY and WAV).
    fs_hz : float, optional
        Sampling rate [Hz]; required when the file stores none, checked against the file's otherwise (to a
        relative 1e-6).
    units : str
        Units after dividing by ``sensitivity``.
    sensitivity : float
        Raw units per SI unit (e.g. V per m/s**2).
    tacho_channel : str, optional
        The tacho waveform's channel; the record's speed reference is made from it by the caller, who knows the
        shaft and the pulses per revolution.
    fmt : str, optional
        Force a format instead of guessing it from the extension.
    metadata : dict, optional
        Labels copied into the recording's ``metadata`` (condition, "synthetic": 0, ...).
    chunk_samples : int
        Samples read at a time; peak memory is the channels read plus one chunk for the formats that
        allow slicing (see :func:`iter_chunks`).
    channel_axis : int, optional
        For a channel stored in a 2-D variable (NPZ, MAT, HDF5, netCDF), the axis that counts channels: 0,
        one channel per row; 1, one per column (MATLAB's samples x channels). For NPY, 1 names the columns
        of the file's array ``"0"``, ``"1"``, ... instead of its rows. None (default): channels are 1-D.
    channel_index : int, optional
        The signal's row or column of ``channel``'s 2-D variable (with ``channel_axis``).
    tacho_index : int, optional
        The tacho's row or column of ``tacho_channel``'s 2-D variable (with ``channel_axis``); the two may
        name the same variable.

    Returns
    -------
    Recording
        ``signal`` = raw / ``sensitivity`` in ``units``, the rate, the channel name, ``source`` = the path, the
        raw tacho waveform (or None) and the metadata.

    Raises
    ------
    InputError
        Naming the file: every problem listed in the module docstring (format, file, channel, samples, rate,
        sensitivity, fewer than 2 samples, values beyond float32 after scaling), and a 2-D channel without
        ``channel_axis`` and ``channel_index``, or with an index out of range or a 1-D channel.

    Warns
    -----
    ClippingWarning
        If more than 0.1 % of the samples sit at the largest magnitude.
    """
    path = Path(path)
    kind = _format(path, fmt)
    _require_file(path)
    if isinstance(chunk_samples, bool) or not isinstance(chunk_samples, int) or chunk_samples < 1:
        raise InputError(f"chunk_samples = {chunk_samples!r}: must be a positive integer")
    layout = _Layout(channel_axis, channel_index, tacho_index)
    layout.check(path, kind, tacho_channel)
    wanted = [("signal", channel)] + ([("tacho", tacho_channel)] if tacho_channel is not None else [])
    try:
        chans, rates, names = _read_channels_chunked(path, kind, wanted, chunk_samples, layout)
    except InputError:
        raise
    except Exception as exc:  # the readers raise many types on corrupt input
        raise _unreadable(path, kind, exc) from None
    for (role, w), what in zip(wanted, ("channel", "tacho channel"), strict=False):
        if role not in chans:
            _pick(path, dict.fromkeys(names), w, what)
    x = chans["signal"]
    fs_file = rates["signal"]
    if tacho_channel is not None and rates["tacho"] is not None and fs_file is not None:
        if abs(rates["tacho"] / fs_file - 1) > 1e-6:
            raise InputError(
                f"{path}: channel {channel!r} is sampled at {fs_file:.10g} Hz and the tacho channel "
                f"{tacho_channel!r} at {rates['tacho']:.10g} Hz; the tacho must share the signal's rate "
                f"(resample it, or give a nominal speed instead of the tacho)"
            )
    if fs_hz is None and fs_file is None:
        raise InputError(f"{path}: the file stores no sampling rate; give fs_hz in the manifest")
    if fs_hz is not None and (not np.isfinite(fs_hz) or fs_hz <= 0):
        raise InputError(f"{path}: fs_hz = {fs_hz!r}: must be > 0 Hz")
    if fs_hz is not None and fs_file is not None and abs(fs_hz / fs_file - 1) > 1e-6:
        raise InputError(
            f"{path}: fs_hz = {fs_hz:g} Hz in the manifest, but the file says {fs_file:.10g} Hz; fix the manifest"
        )
    fs = float(fs_hz if fs_hz is not None else fs_file)
    if isinstance(sensitivity, bool) or not (
        isinstance(sensitivity, int | float) and np.isfinite(sensitivity) and sensitivity != 0
    ):
        raise InputError(f"{path}: sensitivity = {sensitivity!r}: must be a finite non-zero number")
    if x.size < 2:
        raise InputError(f"{path}: channel {channel!r} has {x.size} sample(s); a recording needs at least 2")
    tacho = chans["tacho"] if tacho_channel is not None else None
    peak, at_peak = _extremes(x)
    if np.isfinite(peak) and peak / abs(sensitivity) > _FLOAT32_MAX:
        raise InputError(
            f"{path}: channel {channel!r} reaches {peak / abs(sensitivity):.3g} {units} (raw {peak:.3g}, "
            f"sensitivity = {sensitivity!r}), beyond the float32 range (3.4e38) the artefacts store; check the "
            "channel, its units and the sensitivity"
        )
    if np.isfinite(peak) and peak > 0 and at_peak > 1e-3 * x.size:
        warnings.warn(f"{path}: channel {channel!r} looks clipped at +-{peak:g}", ClippingWarning, stacklevel=2)
    return Recording(
        signal=x if sensitivity == 1 else np.divide(x, sensitivity, out=x),
        fs_hz=fs,
        channel=channel,
        units=units,
        source=str(path),
        tacho=tacho,
        metadata=dict(metadata or {}),
    )


def write_recording(
    rec: Recording, path: str | os.PathLike[str], *, fmt: str | None = None, mat_version: str = "5"
) -> Path:
    """Write a recording (signal under its channel name, the tacho as ``tacho``) atomically.

    Parameters
    ----------
    rec : Recording
        The recording; its samples are written as they are (no sensitivity applied).
    path : str or path-like
        The file to write; its format comes from the extension unless ``fmt`` is given.
    fmt : str, optional
        Force a format (a name of :data:`FORMATS`).
    mat_version : str
        "5" (scipy.io.savemat) or "7.3" (HDF5 with the MATLAB header) for ``.mat`` files; default "5".

    Returns
    -------
    pathlib.Path
        The path written, as a :class:`~pathlib.Path`.

    Raises
    ------
    InputError
        If ``mat_version`` is neither "5" nor "7.3", or the format is unknown.
    """
    if mat_version not in ("5", "7.3"):
        raise InputError(f"mat_version = {mat_version!r}: must be '5' or '7.3'")
    path = Path(path)
    kind = _format(path, fmt)
    chans: dict[str, np.ndarray] = {rec.channel: rec.signal}
    if rec.tacho is not None:
        chans["tacho"] = rec.tacho
    with atomic_path(path) as tmp:
        if kind == "mat":
            mat.write(tmp, rec, chans, kind, version=mat_version)
        else:
            REGISTRY[kind].write(tmp, rec, chans, kind)
    return path
