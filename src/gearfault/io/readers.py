"""Readers and writers of vibration recordings: CSV/TSV, NPY/NPZ, MAT v5 and v7.3, WAV, HDF5, netCDF, TDMS.

:func:`read_recording` returns a :class:`~gearfault.core.recording.Recording` in
SI units (``raw / sensitivity``). Every problem names the file and what to fix:
an unknown format, a corrupt file, a missing channel (with the channels that
exist), a sampling rate that disagrees with the one stored in the file, NaN or
Inf samples. A signal that sits at its extreme value for more than 0.1 % of the
samples raises a :class:`ClippingWarning`.

:func:`write_recording` writes the same formats (for tests, examples and the
synthetic rig).
"""

from __future__ import annotations

import json
import os
import warnings
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import scipy.io
import scipy.io.wavfile

from gearfault.core.atomic import atomic_path
from gearfault.core.errors import InputError
from gearfault.core.recording import Recording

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


def _read_channels(path: Path, fmt: str) -> tuple[dict[str, np.ndarray], float | None]:
    """All channels of a file and the sampling rate it stores (or None)."""
    if fmt in ("csv", "tsv"):
        delim = "\t" if fmt == "tsv" else ","
        with open(path, encoding="utf-8") as fh:
            header = fh.readline().strip().split(delim)
        data = np.loadtxt(path, delimiter=delim, skiprows=1, ndmin=2)
        if data.shape[1] != len(header):
            raise InputError(f"{path}: {len(header)} column names but {data.shape[1]} data columns")
        chans = {h.strip(): data[:, i] for i, h in enumerate(header)}
        fs = None
        tcol = next((c for c in chans if c.lower() in ("time", "time_s", "t")), None)
        if tcol is not None and chans[tcol].size > 1:
            fs = 1.0 / float(np.median(np.diff(chans.pop(tcol))))
        return chans, fs
    if fmt == "npy":
        arr = np.load(path, allow_pickle=False)
        arr = np.atleast_2d(arr)
        return {str(i): arr[i] for i in range(arr.shape[0])}, None
    if fmt == "npz":
        with np.load(path, allow_pickle=False) as z:
            chans = {k: z[k] for k in z.files}
        fs = float(chans.pop("fs_hz")) if "fs_hz" in chans else None
        return chans, fs
    if fmt == "mat":
        if h5py.is_hdf5(path):  # MAT v7.3
            chans = {}
            with h5py.File(path, "r") as f:
                for k, v in f.items():
                    if isinstance(v, h5py.Dataset) and not k.startswith("#"):
                        chans[k] = np.asarray(v[()])
        else:
            m = scipy.io.loadmat(path, squeeze_me=True)
            chans = {k: v for k, v in m.items() if not k.startswith("__")}
        fs = float(np.asarray(chans.pop("fs_hz")).ravel()[0]) if "fs_hz" in chans else None
        return chans, fs
    if fmt == "wav":
        rate, data = scipy.io.wavfile.read(path)
        data = np.atleast_2d(data.T)
        if np.issubdtype(data.dtype, np.integer):
            data = data / float(np.iinfo(data.dtype).max)
        return {str(i): data[i] for i in range(data.shape[0])}, float(rate)
    if fmt == "hdf5":
        chans, fs = {}, None
        with h5py.File(path, "r") as f:

            def visit(name: str, obj: Any) -> None:
                if isinstance(obj, h5py.Dataset):
                    chans[name] = obj[()]

            f.visititems(visit)
            fs = float(f.attrs["fs_hz"]) if "fs_hz" in f.attrs else None
        return chans, fs
    if fmt == "netcdf":
        import xarray as xr

        with xr.open_dataset(path) as ds:
            chans = {str(k): ds[k].values for k in ds.data_vars}
            fs = float(ds.attrs["fs_hz"]) if "fs_hz" in ds.attrs else None
        return chans, fs
    # TDMS: npTDMS reads a truncated file partially and only logs a warning; treat that as corrupt.
    import logging

    from nptdms import TdmsFile

    class _Catch(logging.Handler):
        def __init__(self) -> None:
            super().__init__(logging.WARNING)
            self.messages: list[str] = []

        def emit(self, record: logging.LogRecord) -> None:
            self.messages.append(record.getMessage())

    catch = _Catch()
    logger = logging.getLogger("nptdms")
    logger.addHandler(catch)
    try:
        chans, fs = {}, None
        with TdmsFile.open(path) as td:
            for group in td.groups():
                for ch in group.channels():
                    chans[f"{group.name}/{ch.name}"] = ch[:]
                    inc = ch.properties.get("wf_increment")
                    if inc:
                        fs = 1.0 / float(inc)
    finally:
        logger.removeHandler(catch)
    if any("less data than expected" in m or "not a multiple" in m for m in catch.messages):
        raise ValueError("truncated TDMS file: " + catch.messages[0])
    return chans, fs


def read_recording(
    path: str | os.PathLike[str],
    *,
    channel: str,
    fs_hz: float | None = None,
    units: str = "m s-2",
    sensitivity: float = 1.0,
    tacho_channel: str | None = None,
    pulses_per_rev: int = 1,
    fmt: str | None = None,
    metadata: dict[str, Any] | None = None,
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
    pulses_per_rev : int
    fmt : str, optional
        Force a format instead of guessing it from the extension.
    metadata : dict, optional
    """
    path = Path(path)
    kind = _format(path, fmt)
    if not path.is_file():
        raise InputError(f"{path}: recording not found")
    try:
        chans, fs_file = _read_channels(path, kind)
    except InputError:
        raise
    except Exception as exc:  # the readers raise many types on corrupt input
        raise InputError(
            f"{path}: cannot read as {kind} ({type(exc).__name__}: {str(exc).splitlines()[0][:160] if str(exc) else ''}); "
            "is the file complete and in this format?"
        ) from None
    x = _pick(path, chans, channel)
    if fs_hz is None and fs_file is None:
        raise InputError(f"{path}: the file stores no sampling rate; give fs_hz in the manifest")
    if fs_hz is not None and (not np.isfinite(fs_hz) or fs_hz <= 0):
        raise InputError(f"{path}: fs_hz = {fs_hz!r}: must be > 0 Hz")
    if fs_hz is not None and fs_file is not None and abs(fs_hz / fs_file - 1) > 1e-6:
        raise InputError(
            f"{path}: fs_hz = {fs_hz:g} Hz in the manifest, but the file says {fs_file:.10g} Hz; fix the manifest"
        )
    fs = float(fs_hz if fs_hz is not None else fs_file)
    if not (isinstance(sensitivity, int | float) and np.isfinite(sensitivity) and sensitivity != 0):
        raise InputError(f"{path}: sensitivity = {sensitivity!r}: must be a finite non-zero number")
    tacho = _pick(path, chans, tacho_channel, "tacho channel") if tacho_channel is not None else None
    peak = np.max(np.abs(x)) if x.size else 0.0
    if peak > 0 and np.mean(np.abs(x) >= peak * (1 - 1e-9)) > 1e-3:
        warnings.warn(f"{path}: channel {channel!r} looks clipped at +-{peak:g}", ClippingWarning, stacklevel=2)
    return Recording(
        signal=x / sensitivity,
        fs_hz=fs,
        channel=channel,
        units=units,
        source=str(path),
        tacho=tacho,
        pulses_per_rev=pulses_per_rev,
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

            with TdmsWriter(str(tmp)) as w:
                w.write_segment(
                    [
                        ChannelObject("data", k, v, properties={"wf_increment": 1.0 / rec.fs_hz})
                        for k, v in chans.items()
                    ]
                )
    return path
