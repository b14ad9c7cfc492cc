"""What every format module hands back: an open recording file as a :class:`Source` of named channels."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.errors import InputError


@dataclass
class Source:
    """One open recording file: its channels (name -> length), the sampling rate it stores, chunked reads.

    Formats that allow it read a slice of one channel without loading the others (NPY by memory map, HDF5 and
    MAT v7.3 by dataset slicing, WAV by memory map, netCDF by variable slicing, TDMS by streaming
    ``TdmsFile.open``). CSV/TSV is streamed row block by row block, keeping only the wanted columns. NPZ and MAT v5
    load the wanted variables whole (their containers cannot be sliced).

    Attributes
    ----------
    path : Path
        The file.
    fmt : str
        The format's name in the registry.
    names : list of str
        Every channel of the file, in its order.
    arrays : dict
        Channel name -> a sliceable object (ndarray, memory map, dataset view) for the channels that can be read.
    lengths : dict
        Channel name -> samples (-1 where the container does not say without loading).
    fs : float, optional
        The sampling rate the file stores [Hz]; None when it stores none.
    closers : list
        Handles to close.
    channel_fs : dict
        Channel name -> its own sampling rate [Hz], where the format stores one per channel (TDMS
        ``wf_increment``, an HDF5 dataset's ``fs_hz``); it overrides :attr:`fs` for that channel.
    matrix : object, optional
        The file's one 2-D array when its channels are its rows (NPY), for :meth:`channels_along`.
    """

    path: Path
    fmt: str
    names: list[str]
    arrays: dict[str, Any]
    lengths: dict[str, int]
    fs: float | None = None
    closers: list[Any] = field(default_factory=list)
    channel_fs: dict[str, float] = field(default_factory=dict)
    matrix: Any = None

    def rate(self, name: str) -> float | None:
        """The sampling rate of one channel: its own where the file stores one, else the file's.

        Parameters
        ----------
        name : str
            A channel of :attr:`channels`.

        Returns
        -------
        float or None
            The rate [Hz], or None when the file stores none.
        """
        return self.channel_fs.get(name, self.fs)

    @property
    def channels(self) -> list[str]:
        """Every channel name."""
        return list(self.names)

    def length(self, name: str) -> int:
        """Samples of one channel.

        Parameters
        ----------
        name : str
            A channel of :attr:`channels`.

        Returns
        -------
        int
            Its length (-1 where the container does not say without loading it).
        """
        return int(self.lengths[name])

    def read(self, name: str, start: int, stop: int) -> np.ndarray:
        """Samples ``start:stop`` of one channel as float; non-numeric samples are refused by file and channel.

        Parameters
        ----------
        name : str
            A channel with an entry in :attr:`arrays`.
        start, stop : int
            The slice of samples.

        Returns
        -------
        ndarray
            The samples, flattened, as float.

        Raises
        ------
        InputError
            If the channel holds complex or non-numeric samples.
        """
        arr = self.arrays[name]
        if isinstance(arr, np.ndarray) and arr.ndim > 1:  # a matrix loaded whole (NPZ, MAT v5), or a vector
            check_one_dimensional(self.path, name, arr.shape)
            arr = arr.reshape(-1)
        raw = np.asarray(arr[start:stop])
        if raw.dtype.kind not in "biuf":
            what = "complex numbers" if raw.dtype.kind == "c" else f"of type {raw.dtype}, not numbers"
            raise InputError(
                f"{self.path}: channel {name!r} holds samples {what}; a recording channel holds real samples"
            )
        return raw.astype(float, copy=False).ravel()

    def pick(self, name: str, axis: int, index: int, key: str) -> tuple[Any, int]:
        """Row (``axis`` 0) or column (``axis`` 1) ``index`` of channel ``name``'s 2-D variable.

        Parameters
        ----------
        name : str
            A channel of :attr:`channels` whose variable is 2-D.
        axis : int
            The axis that counts channels: 0, one channel per row; 1, one per column (MATLAB's samples x
            channels).
        index : int
            The row or column, from 0.
        key : str
            The manifest key that gave ``index`` ("channel_index" or "tacho_index"), for messages.

        Returns
        -------
        view : object
            The row or column, sliceable over its samples (read without loading the rest where the format
            allows).
        length : int
            Its samples.

        Raises
        ------
        InputError
            If the variable is not 2-D, the format stores only 1-D channels, or ``index`` is out of range; each
            message names the shape and the valid indices.
        """
        arr = self.arrays.get(name)
        shape = tuple(getattr(arr, "shape", ()))
        if not hasattr(arr, "shape"):
            raise InputError(
                f"{self.path}: {key} is given for channel {name!r}, but {self.fmt.upper()} channels are 1-D; remove "
                f"channel_axis, channel_index and tacho_index from the manifest entry"
            )
        if len(shape) != 2:
            raise InputError(
                f"{self.path}: channel {name!r} has shape {shape}; channel_axis and {key} pick a row or column of a "
                f"2-D variable" + ("; remove them from the manifest entry" if len(shape) < 2 else "")
            )
        if not 0 <= index < shape[axis]:
            what = "rows" if axis == 0 else "columns"
            raise InputError(
                f"{self.path}: {key} = {index}, but channel {name!r} (shape {shape}) has {shape[axis]} {what} "
                f"along channel_axis = {axis}; give an index from 0 to {shape[axis] - 1}"
            )
        view = arr.picked(axis, index) if isinstance(arr, Flat) else (arr[index] if axis == 0 else arr[:, index])
        return view, int(shape[1 - axis])

    def read_view(self, name: str, view: Any, start: int, stop: int) -> np.ndarray:
        """Samples ``start:stop`` of a view from :meth:`pick`, as float (checked as :meth:`read` does).

        Parameters
        ----------
        name : str
            The channel the view was picked from, for messages.
        view : object
            What :meth:`pick` returned.
        start, stop : int
            The slice of samples.

        Returns
        -------
        ndarray
            The samples as float.
        """
        saved = self.arrays[name]
        try:
            self.arrays[name] = view
            return self.read(name, start, stop)
        finally:
            self.arrays[name] = saved

    def channels_along(self, axis: int) -> None:
        """Name the channels of a file's one 2-D array (NPY) along ``axis``: rows (0) or columns (1), ``"0"``,
        ``"1"``, ...

        Parameters
        ----------
        axis : int
            The axis that counts channels.
        """
        if self.matrix is None or axis == 0:
            return
        arr = self.matrix
        self.names = [str(i) for i in range(arr.shape[1])]
        self.arrays = {n: arr[:, i] for i, n in enumerate(self.names)}
        self.lengths = dict.fromkeys(self.names, int(arr.shape[0]))

    def close(self) -> None:
        """Close every handle the format opened."""
        for c in self.closers:
            c.close()


def stored_fs(path: Path, value: Any, key: str = "fs_hz") -> float:
    """The sampling rate a file stores, as a positive finite float, or an error that names the file and key.

    Parameters
    ----------
    path : pathlib.Path
        The file, for messages.
    value : object
        What the file stores (an attribute, a variable, a computed 1 / increment).
    key : str
        Where the file stores it, for messages.

    Returns
    -------
    float
        The rate [Hz].

    Raises
    ------
    InputError
        If ``value`` is not a single real number, or not finite and positive.
    """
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


def hdf5_truncation(path: Path, exc: Exception) -> InputError | None:
    """The error for an HDF5 file shorter than its superblock declares (HDF5 says "truncated file: eof = ...,
    stored_eof = ..."), or None when ``exc`` is about something else.

    Parameters
    ----------
    path : pathlib.Path
        The file, for the message.
    exc : Exception
        What h5py raised on opening it.

    Returns
    -------
    InputError or None
        The error naming both sizes and the fix.
    """
    import re

    m = re.search(r"truncated file: eof = (\d+).*stored_eof = (\d+)", str(exc))
    if m is None:
        return None
    present, declared = int(m.group(1)), int(m.group(2))
    return InputError(
        f"{path}: the HDF5 superblock declares {declared} bytes but the file holds {present}: the file is truncated; "
        f"copy it again from the source"
    )


def _short(value: Any) -> str:
    text = " ".join(repr(value).split())
    return text if len(text) <= 60 else text[:57] + "..."


def check_one_dimensional(path: Path, name: str, shape: tuple[int, ...]) -> None:
    """Refuse a channel stored as a matrix: a channel is one row or one column of samples.

    Parameters
    ----------
    path : pathlib.Path
        The file, for the message.
    name : str
        The channel.
    shape : tuple of int
        Its stored shape.

    Raises
    ------
    InputError
        If more than one axis has more than one element, naming the shape.
    """
    if sum(n > 1 for n in shape) > 1:
        raise InputError(
            f"{path}: channel {name!r} has shape {tuple(shape)}: a recording channel is one row or column of "
            f"samples; give channel_axis (0: one channel per row, 1: one per column) and channel_index in the "
            f"manifest entry, or store each channel as its own 1-D variable"
        )


def _missing_markers(var: Any) -> list[float]:
    """The values a netCDF or HDF5 variable declares as missing (``_FillValue``, ``missing_value``)."""
    attrs = var.ncattrs() if hasattr(var, "ncattrs") else list(var.attrs)
    get = var.getncattr if hasattr(var, "ncattrs") else var.attrs.get
    out: list[float] = []
    for key in ("_FillValue", "missing_value"):
        if key in attrs:
            out += [float(v) for v in np.atleast_1d(np.asarray(get(key), dtype=float))]
    return out


class Flat:
    """A flattened view of an h5py or netCDF4 variable, sliced without reading the rest.

    1-D variables and row or column vectors (MATLAB stores vectors as 1 x n or n x 1) slice along their
    long axis; a matrix is refused when read (:func:`check_one_dimensional`). Samples equal to the variable's
    ``_FillValue`` or ``missing_value`` are refused with the index of the first.

    Parameters
    ----------
    var : h5py.Dataset or netCDF4.Variable
        The variable to view.
    path : pathlib.Path
        Its file, for messages.
    name : str
        Its channel name, for messages.
    """

    def __init__(self, var: Any, path: Path, name: str) -> None:
        self.var, self.path, self.name = var, path, name
        shape = tuple(var.shape)
        self.axis = None
        if len(shape) <= 1:
            self.axis = 0
        elif len(shape) == 2 and 1 in shape:
            self.axis = 1 if shape[0] == 1 else 0
        self.missing = _missing_markers(var)
        self.selection: tuple[int, int] | None = None

    @property
    def shape(self) -> tuple[int, ...]:
        """The variable's stored shape."""
        return tuple(self.var.shape)

    def picked(self, axis: int, index: int) -> Flat:
        """A view of row (``axis`` 0) or column (``axis`` 1) ``index`` of a 2-D variable.

        Parameters
        ----------
        axis : int
            The axis that counts channels.
        index : int
            The row or column.

        Returns
        -------
        Flat
            The view; it slices the samples of that row or column only.
        """
        view = Flat(self.var, self.path, self.name)
        view.selection = (axis, index)
        return view

    def __getitem__(self, sl: slice) -> np.ndarray:
        if self.selection is not None:
            axis, index = self.selection
            raw = np.asarray(self.var[index, sl] if axis == 0 else self.var[sl, index])
        elif self.var.ndim == 0:  # a scalar variable: one sample
            raw = np.atleast_1d(np.asarray(self.var[()]))[sl]
        elif self.axis == 0 and self.var.ndim <= 1:
            raw = np.asarray(self.var[sl])
        elif self.axis == 0:
            raw = np.asarray(self.var[sl, 0])
        elif self.axis == 1:
            raw = np.asarray(self.var[0, sl])
        else:
            check_one_dimensional(self.path, self.name, tuple(self.var.shape))
            raw = np.asarray(self.var[()]).ravel()[sl]
        if self.missing and raw.dtype.kind in "iuf":
            bad = np.flatnonzero(np.isin(raw, self.missing))
            if bad.size:
                first = (sl.start or 0) + int(bad[0])
                raise InputError(
                    f"{self.path}: channel {self.name!r} has {bad.size} missing samples in this block, the first at "
                    f"sample {first} (its value {float(raw[bad[0]])!r} is the variable's _FillValue or missing_value); "
                    f"fill the gap or cut the record before it"
                )
        return raw
