"""Readers and writers of vibration recordings: CSV/TSV, NPY/NPZ, MAT v5 and v7.3, WAV, HDF5, netCDF, TDMS.

:func:`read_recording` returns a :class:`~gearfault.signals.recording.Recording` in
SI units (``raw / sensitivity``). Every problem names the file and what to fix:
an unknown format, a corrupt or truncated file, a folder or a missing file, a
missing channel (with the channels that exist), complex or non-numeric samples,
a sampling rate that is missing, not a positive number or disagrees with the one
stored in the file, a CSV time column that does not increase, NaN or Inf
samples, values beyond the float32 range the artefacts store. Nothing is ever
unpickled. A signal that sits at its extreme value for more than 0.1 % of the
samples raises a :class:`ClippingWarning`.

:func:`write_recording` writes the same formats (for tests, examples and the
synthetic rig).
"""

from __future__ import annotations

import json
import os
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import scipy.io
import scipy.io.wavfile

from gearfault.core.atomic import atomic_path
from gearfault.core.errors import InputError
from gearfault.signals.recording import Recording

FORMATS = {
    ".csv": "csv",
    ".tsv": "tsv",
    ".txt": "csv",
    ".npy": "npy",
    ".npz": "npz",
    ".mat": "mat",
    ".wav": "wav",
    ".h5": "hdf5",
    ".hdf5": "hdf5",
    ".nc": "netcdf",
    ".tdms": "tdms",
}
_MAT73_HEADER = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created by: gearfault. HDF5 schema 1.00 ."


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


class _Source:
    """One open recording file: its channels (name -> length), the sampling rate it stores, chunked reads.

    Formats that allow it read a slice of one channel without loading the others (NPY by memory map, HDF5
    and MAT v7.3 by dataset slicing, WAV by memory map, netCDF by variable slicing, TDMS by streaming
    ``TdmsFile.open``). CSV/TSV is streamed row block by row block, keeping only the wanted columns. NPZ
    and MAT v5 load the wanted variables whole (their containers cannot be sliced).
    """

    def __init__(self, path: Path, fmt: str, wanted: list[str]) -> None:
        self.path, self.fmt = path, fmt
        self.fs: float | None = None
        self._arrays: dict[str, Any] = {}  # name -> sliceable (ndarray, memmap, h5py/netCDF4 variable)
        self._close: list[Any] = []
        self._tdms: Any = None
        getattr(self, f"_open_{fmt if fmt != 'tsv' else 'csv'}")(wanted)

    # ----------------------------------------------------------------- formats
    def _open_csv(self, wanted: list[str]) -> None:
        delim = "\t" if self.fmt == "tsv" else ","
        with open(self.path, encoding="utf-8") as fh:
            first = fh.readline()
            if not first.strip():
                raise InputError(
                    f"{self.path}: the first line is empty; a {self.fmt.upper()} recording starts with a header row "
                    f"naming its columns (e.g. time{delim}accel)"
                )
            header = [h.strip() for h in first.strip().split(delim)]
            tcol = next((i for i, c in enumerate(header) if c.lower() in ("time", "time_s", "t")), None)
            cols = [header.index(w) for w in wanted if w in header]
            use = sorted(set(cols + ([tcol] if tcol is not None else [])))
            self._names = [h for i, h in enumerate(header) if i != tcol]
            blocks = []
            while True:
                with warnings.catch_warnings():  # "input contained no data": reported below, by file
                    warnings.simplefilter("ignore", UserWarning)
                    blk = np.loadtxt(fh, delimiter=delim, usecols=use or [0], ndmin=2, max_rows=_CSV_ROWS)
                if blk.size == 0:
                    break
                blocks.append(blk)
                if blk.shape[0] < _CSV_ROWS:
                    break
        data = np.vstack(blocks) if blocks else np.empty((0, len(use)))
        if data.shape[0] == 0 and use:
            raise InputError(f"{self.path}: a header row ({', '.join(header)}) but no data rows; is the file complete?")
        for j, i in enumerate(use):
            if i == tcol:
                t = data[:, j]
                if t.size > 1:
                    d = np.diff(t)
                    if not np.all(d > 0):
                        k = int(np.flatnonzero(~(d > 0))[0])
                        raise InputError(
                            f"{self.path}: column {header[i]!r} must increase from row to row (it gives the sampling "
                            f"rate); data row {k + 2} has {t[k + 1]:.9g} after {t[k]:.9g}"
                        )
                    self.fs = 1.0 / float(np.median(d[:10000]))
            else:
                self._arrays[header[i]] = data[:, j]
        self._lengths = {n: data.shape[0] for n in self._names}

    def _open_npy(self, wanted: list[str]) -> None:
        arr = np.load(self.path, mmap_mode="r", allow_pickle=False)
        if arr.ndim not in (1, 2):
            raise InputError(
                f"{self.path}: an array of shape {arr.shape}; an NPY recording is 1-D (one channel) or 2-D "
                "(channels x samples)"
            )
        arr = arr.reshape(1, -1) if arr.ndim == 1 else arr
        self._names = [str(i) for i in range(arr.shape[0])]
        self._arrays = {str(i): arr[i] for i in range(arr.shape[0])}
        self._lengths = {n: arr.shape[1] for n in self._names}

    def _open_npz(self, wanted: list[str]) -> None:
        z = np.load(self.path, allow_pickle=False)
        self._close.append(z)
        self._names = [k for k in z.files if k != "fs_hz"]
        if "fs_hz" in z.files:
            self.fs = _stored_fs(self.path, z["fs_hz"])
        self._arrays = {k: np.ravel(z[k]) for k in wanted if k in z.files}
        self._lengths = {k: (self._arrays[k].size if k in self._arrays else -1) for k in self._names}

    def _open_mat(self, wanted: list[str]) -> None:
        if h5py.is_hdf5(self.path):  # MAT v7.3
            self._open_hdf5(wanted, mat=True)
            return
        names = [n for n, _shape, _cls in scipy.io.whosmat(self.path)]
        m = scipy.io.loadmat(self.path, squeeze_me=True, variable_names=[w for w in [*wanted, "fs_hz"] if w in names])
        self._names = [n for n in names if n != "fs_hz"]
        if "fs_hz" in m:
            self.fs = _stored_fs(self.path, m["fs_hz"])
        self._arrays = {k: np.ravel(m[k]) for k in wanted if k in m}
        self._lengths = {k: (self._arrays[k].size if k in self._arrays else -1) for k in self._names}

    def _open_hdf5(self, wanted: list[str], mat: bool = False) -> None:
        f = h5py.File(self.path, "r")
        self._close.append(f)
        found: dict[str, Any] = {}

        def visit(name: str, obj: Any) -> None:
            if isinstance(obj, h5py.Dataset) and not name.startswith("#"):
                found[name] = obj

        f.visititems(visit)
        if mat and "fs_hz" in found:
            self.fs = _stored_fs(self.path, found.pop("fs_hz")[()])
        elif "fs_hz" in f.attrs:
            self.fs = _stored_fs(self.path, f.attrs["fs_hz"])
        self._names = list(found)
        self._arrays = {k: _Flat(v) for k, v in found.items()}
        self._lengths = {k: int(np.prod(v.shape)) for k, v in found.items()}

    def _open_wav(self, wanted: list[str]) -> None:
        try:
            rate, data = scipy.io.wavfile.read(self.path, mmap=True)
        except ValueError:  # compressed or odd encodings cannot be memory mapped
            rate, data = scipy.io.wavfile.read(self.path)
        self.fs = float(rate)
        data = data.reshape(-1, 1) if data.ndim == 1 else data
        scale = float(np.iinfo(data.dtype).max) if np.issubdtype(data.dtype, np.integer) else 1.0
        self._names = [str(i) for i in range(data.shape[1])]
        self._arrays = {str(i): _Scaled(data[:, i], scale) for i in range(data.shape[1])}
        self._lengths = {n: data.shape[0] for n in self._names}

    def _open_netcdf(self, wanted: list[str]) -> None:
        import netCDF4

        ds = netCDF4.Dataset(self.path, "r")
        self._close.append(ds)
        ds.set_auto_mask(False)
        if "fs_hz" in ds.ncattrs():
            self.fs = _stored_fs(self.path, ds.getncattr("fs_hz"))
        dims = set(ds.dimensions)
        vs = {k: v for k, v in ds.variables.items() if k not in dims}
        self._names = list(vs)
        self._arrays = {k: _Flat(v) for k, v in vs.items()}
        self._lengths = {k: int(np.prod(v.shape)) for k, v in vs.items()}

    def _open_tdms(self, wanted: list[str]) -> None:
        from nptdms import TdmsFile

        td = TdmsFile.open(self.path)
        self._close.append(td)
        self._names, self._lengths = [], {}
        for group in td.groups():
            for ch in group.channels():
                name = f"{group.name}/{ch.name}"
                self._names.append(name)
                self._lengths[name] = len(ch)
                self._arrays[name] = _Tdms(ch)
                inc = ch.properties.get("wf_increment")
                if inc:
                    self.fs = _stored_fs(self.path, 1.0 / float(inc), "1 / wf_increment")

    # ------------------------------------------------------------------ access
    @property
    def channels(self) -> list[str]:
        return list(self._names)

    def length(self, name: str) -> int:
        return int(self._lengths[name])

    def read(self, name: str, start: int, stop: int) -> np.ndarray:
        raw = np.asarray(self._arrays[name][start:stop])
        if raw.dtype.kind not in "biuf":
            what = "complex numbers" if raw.dtype.kind == "c" else f"of type {raw.dtype}, not numbers"
            raise InputError(
                f"{self.path}: channel {name!r} holds samples {what}; a recording channel holds real samples"
            )
        return raw.astype(float, copy=False).ravel()

    def close(self) -> None:
        for c in self._close:
            c.close()


_CSV_ROWS = 200_000
_TDMS_SEGMENT = 1 << 16
_FLOAT32_MAX = float(np.finfo(np.float32).max)


def _stored_fs(path: Path, value: Any, key: str = "fs_hz") -> float:
    """The sampling rate a file stores, as a positive finite float, or an error that names the file and key."""
    arr = np.asarray(value)
    if arr.size != 1 or arr.dtype.kind not in "biuf":
        raise InputError(
            f"{path}: the sampling rate stored in the file ({key}) is {_short(value)}, not a single number; fix "
            "the file or remove it and give fs_hz in the manifest"
        )
    fs = float(arr.ravel()[0])
    if not (np.isfinite(fs) and fs > 0):
        raise InputError(
            f"{path}: the sampling rate stored in the file ({key}) is {fs!r} Hz; it must be a positive number: fix "
            "the file"
        )
    return fs


def _short(value: Any) -> str:
    text = " ".join(repr(value).split())
    return text if len(text) <= 60 else text[:57] + "..."


class _Flat:
    """A flattened view of an h5py or netCDF4 variable, sliced without reading the rest.

    1-D variables and row or column vectors (MATLAB stores vectors as 1 x n or n x 1) slice along their
    long axis; any other shape is read whole once and flattened.
    """

    def __init__(self, var: Any) -> None:
        self.var = var
        shape = tuple(var.shape)
        self.axis = None
        if len(shape) <= 1:
            self.axis = 0
        elif len(shape) == 2 and 1 in shape:
            self.axis = 1 if shape[0] == 1 else 0
        self._whole: np.ndarray | None = None

    def __getitem__(self, sl: slice) -> np.ndarray:
        if self.var.ndim == 0:  # a scalar variable: one sample
            return np.atleast_1d(np.asarray(self.var[()]))[sl]
        if self.axis == 0 and self.var.ndim <= 1:
            return np.asarray(self.var[sl])
        if self.axis == 0:
            return np.asarray(self.var[sl, 0])
        if self.axis == 1:
            return np.asarray(self.var[0, sl])
        if self._whole is None:
            self._whole = np.asarray(self.var[()]).ravel()
        return self._whole[sl]


class _Scaled:
    def __init__(self, arr: np.ndarray, scale: float) -> None:
        self.arr, self.scale = arr, scale

    def __getitem__(self, sl: slice) -> np.ndarray:
        return np.asarray(self.arr[sl], dtype=float) / self.scale


class _Tdms:
    def __init__(self, ch: Any) -> None:
        self.ch = ch

    def __getitem__(self, sl: slice) -> np.ndarray:
        start, stop, _ = sl.indices(len(self.ch))
        return np.asarray(self.ch.read_data(offset=start, length=max(stop - start, 0)))


def _tdms_warnings() -> Any:
    """Catch npTDMS's warnings: it reads a truncated file partially and only logs, so treat those as corrupt."""
    import logging

    class _Catch(logging.Handler):
        def __init__(self) -> None:
            super().__init__(logging.WARNING)
            self.messages: list[str] = []

        def emit(self, record: logging.LogRecord) -> None:
            self.messages.append(record.getMessage())

    return _Catch()


def _read_channels_chunked(
    path: Path, fmt: str, names: list[str], chunk_samples: int
) -> tuple[dict[str, np.ndarray], float | None, list[str]]:
    """The named channels (those that exist), the file's sampling rate and every channel name."""
    import logging

    catch = _tdms_warnings()
    logger = logging.getLogger("nptdms")
    logger.addHandler(catch)
    try:
        src = _Source(path, fmt, names)
        try:
            out = {}
            for name in names:
                if name not in src.channels:
                    continue
                n = src.length(name)
                buf = np.empty(n)
                for i in range(0, n, chunk_samples):
                    buf[i : i + chunk_samples] = src.read(name, i, min(i + chunk_samples, n))
                out[name] = buf
            return out, src.fs, src.channels
        finally:
            src.close()
    finally:
        logger.removeHandler(catch)
        if any("less data than expected" in m or "not a multiple" in m for m in catch.messages):
            raise ValueError("truncated TDMS file: " + catch.messages[0])


def _extremes(x: np.ndarray, block: int = 1 << 18) -> tuple[float, int]:
    """Largest |x| and how many samples reach it, block by block (no full-size temporary)."""
    if x.size == 0:
        return 0.0, 0
    peak = max(float(np.max(np.abs(x[i : i + block]))) for i in range(0, x.size, block))
    thr = peak * (1 - 1e-9)
    return peak, sum(int(np.count_nonzero(np.abs(x[i : i + block]) >= thr)) for i in range(0, x.size, block))


def iter_chunks(
    path: str | os.PathLike[str], *, channel: str, chunk_samples: int = 1 << 20, fmt: str | None = None
) -> Iterator[np.ndarray]:
    """The raw samples of one channel, ``chunk_samples`` at a time, without loading the whole file.

    For NPY, HDF5, MAT v7.3, WAV, netCDF and TDMS only one chunk is in memory at a time (see
    :class:`_Source`); CSV/TSV, NPZ and MAT v5 load the channel first.
    """
    path = Path(path)
    kind = _format(path, fmt)
    _require_file(path)
    if isinstance(chunk_samples, bool) or not isinstance(chunk_samples, int) or chunk_samples < 1:
        raise InputError(f"chunk_samples = {chunk_samples!r}: must be a positive integer")
    try:
        src = _Source(path, kind, [channel])
    except InputError:
        raise
    except Exception as exc:
        raise _unreadable(path, kind, exc) from None
    try:
        if channel not in src.channels:
            _pick(path, dict.fromkeys(src.channels), channel)
        n = src.length(channel)
        for i in range(0, n, chunk_samples):
            try:
                chunk = src.read(channel, i, min(i + chunk_samples, n))
            except InputError:
                raise
            except Exception as exc:  # a corrupt block in the middle of the file
                raise _unreadable(path, kind, exc) from None
            yield chunk
    finally:
        src.close()


def _require_file(path: Path) -> None:
    if path.is_dir():
        raise InputError(f"{path}: is a folder, not a recording file; give the path of the file")
    if not path.is_file():
        where = "" if path.is_absolute() else f", relative to the working directory {Path.cwd()}"
        raise InputError(f"{path}: recording not found (looked for {path.resolve()}{where}); check the path")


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
) -> Recording:
    """Read one channel (and optionally a tacho channel) of a recording.

    Parameters
    ----------
    path : path-like
    channel : str
        Channel name (CSV column, NPZ/MAT/HDF5/netCDF variable, TDMS ``group/channel``, or the index
        as a string for NPY and WAV).
    fs_hz : float, optional
        Sampling rate (Hz); required when the file stores none, checked against the file's otherwise.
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
    chunk_samples : int
        Samples read at a time; peak memory is the channels read plus one chunk for the formats that
        allow slicing (see :func:`iter_chunks`).
    """
    path = Path(path)
    kind = _format(path, fmt)
    _require_file(path)
    if isinstance(chunk_samples, bool) or not isinstance(chunk_samples, int) or chunk_samples < 1:
        raise InputError(f"chunk_samples = {chunk_samples!r}: must be a positive integer")
    wanted = [channel] + ([tacho_channel] if tacho_channel is not None else [])
    try:
        chans, fs_file, names = _read_channels_chunked(path, kind, wanted, chunk_samples)
    except InputError:
        raise
    except Exception as exc:  # the readers raise many types on corrupt input
        raise _unreadable(path, kind, exc) from None
    for w, what in zip(wanted, ("channel", "tacho channel"), strict=False):
        if w not in chans:
            _pick(path, dict.fromkeys(names), w, what)
    x = chans[channel]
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
    tacho = chans[tacho_channel] if tacho_channel is not None else None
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

    ``mat_version`` is "5" (scipy.io.savemat) or "7.3" (HDF5 with the MATLAB header) for ``.mat`` files.
    """
    if mat_version not in ("5", "7.3"):
        raise InputError(f"mat_version = {mat_version!r}: must be '5' or '7.3'")
    path = Path(path)
    kind = _format(path, fmt)
    chans: dict[str, np.ndarray] = {rec.channel: rec.signal}
    if rec.tacho is not None:
        chans["tacho"] = rec.tacho
    with atomic_path(path) as tmp:
        if kind in ("csv", "tsv"):
            delim = "\t" if kind == "tsv" else ","
            t = np.arange(rec.signal.size) / rec.fs_hz
            cols = ["time", *chans]
            np.savetxt(
                tmp,
                np.column_stack([t, *chans.values()]),
                delimiter=delim,
                header=delim.join(cols),
                comments="",
                fmt="%.17g",
            )
        elif kind == "npy":
            with open(tmp, "wb") as fh:
                np.save(fh, np.vstack(list(chans.values())))
        elif kind == "npz":
            with open(tmp, "wb") as fh:
                np.savez(fh, fs_hz=rec.fs_hz, **chans)
        elif kind == "mat":
            if mat_version == "7.3":
                with h5py.File(tmp, "w", userblock_size=512) as f:
                    for k, v in chans.items():
                        f[k] = v
                    f["fs_hz"] = rec.fs_hz
                with open(tmp, "r+b") as fh:
                    fh.write(_MAT73_HEADER.ljust(116, b" ") + b"\x00" * 8 + b"\x00\x02IM")
            else:
                scipy.io.savemat(tmp, {**chans, "fs_hz": rec.fs_hz})
        elif kind == "wav":
            data = np.vstack(list(chans.values())).T.astype(np.float32)
            scipy.io.wavfile.write(tmp, int(round(rec.fs_hz)), data)
        elif kind == "hdf5":
            with h5py.File(tmp, "w") as f:
                for k, v in chans.items():
                    f[k] = v
                f.attrs["fs_hz"] = rec.fs_hz
                f.attrs["metadata_json"] = json.dumps(dict(rec.metadata), default=str)
        elif kind == "netcdf":
            import xarray as xr

            ds = xr.Dataset({k: ("time", v) for k, v in chans.items()}, attrs={"fs_hz": rec.fs_hz})
            ds.to_netcdf(tmp, engine="netcdf4")
        else:
            from nptdms import ChannelObject, TdmsWriter

            # one segment per 65536 samples, as a DAQ streams them; readers can then fetch a slice cheaply
            n = rec.signal.size
            with TdmsWriter(str(tmp)) as w:
                for i in range(0, max(n, 1), _TDMS_SEGMENT):
                    props = {"wf_increment": 1.0 / rec.fs_hz} if i == 0 else {}
                    w.write_segment(
                        [ChannelObject("data", k, v[i : i + _TDMS_SEGMENT], properties=props) for k, v in chans.items()]
                    )
    return path
