"""CSV and TSV recordings: a header row naming the columns, an optional time column (``time``, ``time_s`` or ``t``)
that gives the sampling rate, one column per channel. Read block by block, keeping only the wanted columns.

A byte-order mark is skipped, quoted column names are unquoted, a ``.csv`` whose header has semicolons and no
commas is read with semicolons between columns, and numbers with a decimal comma are refused (not guessed).
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.errors import InputError
from gearfault.io.readers._source import Source
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY` (".tsv" files get the format "tsv", tab-delimited).
NAME = "csv"
#: File extensions read as CSV/TSV.
EXTENSIONS = (".csv", ".txt", ".tsv")
#: Rows read at a time.
ROWS = 200_000
#: Largest distance of a written time from the uniform grid, in steps, on top of half the last written digit,
#: before the column counts as jittered and is refused.
JITTER = 0.05


def _delimiter(fmt: str) -> str:
    return "\t" if fmt == "tsv" else ","


def _refuse_decimal_commas(path: Path, fh: Any, delim: str) -> None:
    """Peek at the first data row: numbers written with a decimal comma are refused, not misread."""
    at = fh.tell()
    row = fh.readline()
    fh.seek(at)
    fields = [f.strip() for f in row.strip().split(delim)]
    if delim != "," and any(re.fullmatch(r"[-+]?\d+,\d+([eE][-+]?\d+)?", f) for f in fields):
        raise InputError(
            f"{path}: line 2 writes numbers with a decimal comma ({row.strip()[:60]!r}); export the file with a "
            f"decimal point (e.g. LabVIEW/Excel: a '.' decimal separator), as the reader does not guess locales"
        )


def _check_last_row(path: Path, delim: str, n_columns: int) -> None:
    """Refuse a file cut while being written: its last line has no line end, or fewer fields than the header."""
    with open(path, "rb") as fh:
        fh.seek(0, 2)
        size = fh.tell()
        fh.seek(max(size - 65536, 0))
        tail = fh.read()
    if not tail.strip():
        return
    body = tail.rstrip(b"\r\n")
    last = body.rsplit(b"\n", 1)[-1].decode("utf-8", errors="replace").strip()
    fields = len(last.split(delim))
    if fields < n_columns:
        raise InputError(
            f"{path}: the last line ({last[:60]!r}) has {fields} of the header's {n_columns} columns: the file is "
            f"truncated; copy it again from the source, or delete that line"
        )
    if not tail.endswith(b"\n"):
        raise InputError(
            f"{path}: the last line ({last[:60]!r}) has no line end, as in a file cut while it was written: is the "
            f"file complete? If it is, end it with a newline"
        )


def _decimals(t: np.ndarray) -> int:
    """Decimal places the time column was written with (at most 15), from its first 1000 values."""
    head = t[:1000]
    for k in range(16):
        scaled = head * 10.0**k
        if np.all(np.abs(scaled - np.round(scaled)) <= 1e-6 * np.maximum(np.abs(scaled), 1.0) + 1e-9):
            return k
    return 15


def _rate_from_times(path: Path, name: str, t: np.ndarray) -> float:
    """The rate of a time column: the least-squares step over all rows, which rounding of the written times does
    not bias; refuse gaps, steps that go back, and times that wander off the uniform grid."""
    d = np.diff(t)
    if not np.all(d > 0):
        k = int(np.flatnonzero(~(d > 0))[0])
        raise InputError(
            f"{path}: column {name!r} must increase from row to row (it gives the sampling rate); data row "
            f"{k + 2} has {t[k + 1]:.9g} after {t[k]:.9g}"
        )
    med = float(np.median(d[:10000]))
    # a step 1.5 times the usual one, or half of it, is a lost or doubled sample, not rounding of the written
    # times: refuse it, as the record would be resampled on a broken time base
    off = np.flatnonzero((d > 1.5 * med) | (d < 0.5 * med))
    if off.size:
        k = int(off[0])
        raise InputError(
            f"{path}: column {name!r} steps from {t[k]:.9g} to {t[k + 1]:.9g} at data row {k + 2}, "
            f"{d[k] / med:.3g} times its usual step of {med:.6g} ({off.size} such steps): samples are missing or "
            f"repeated there; cut the record before it, or drop the time column and give fs_hz"
        )
    i = np.arange(t.size, dtype=float) - (t.size - 1) / 2
    step = float(np.dot(i, t - t.mean()) / np.dot(i, i))
    resid = t - (t.mean() + step * i)
    quantum = 10.0 ** -_decimals(t)
    tol = JITTER * step + 0.51 * quantum
    bad = np.flatnonzero(np.abs(resid) > tol)
    if bad.size:
        k = int(bad[0])
        raise InputError(
            f"{path}: column {name!r} is off the uniform time grid at data row {k + 2} (time {t[k]:.9g}, "
            f"{resid[k] / step:+.3g} steps from it; {bad.size} rows are more than {tol / step:.3g} steps off): the "
            f"samples were not taken at one rate; resample the record to a uniform rate, or, if the times are only "
            f"approximate, drop the time column and give fs_hz"
        )
    return 1.0 / step


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """The channels of a CSV/TSV file (those in ``wanted`` loaded), its time column's rate.

    The file is read :data:`ROWS` rows at a time, keeping only the wanted columns and the time column.

    Parameters
    ----------
    path : pathlib.Path
        The text file: a header row, then one row per sample.
    fmt : str
        "tsv" for tab-delimited columns, "csv" for commas.
    wanted : list of str
        The columns to load; the other columns are listed as channels but not read.

    Returns
    -------
    Source
        Every column but the time column as a channel; the rate is 1 / the least-squares step of the time
        column [Hz] (unbiased by the rounding of the written times), or None without a time column.

    Raises
    ------
    InputError
        If the first line is empty, the last line has no line end or too few columns (a truncated file), there is
        a header but no data row, or the time column does not increase, has a gap (a step over 1.5 or under 0.5
        times its median step) or wanders off the uniform grid by more than :data:`JITTER` steps beyond the
        rounding of its digits.
    """
    delim = _delimiter(fmt)
    fs = None
    arrays = {}
    with open(path, encoding="utf-8-sig") as fh:  # -sig: a byte-order mark is not part of the first column's name
        first = fh.readline()
        if not first.strip():
            raise InputError(
                f"{path}: the first line is empty; a {fmt.upper()} recording starts with a header row "
                f"naming its columns (e.g. time{delim}accel)"
            )
        if delim == "," and ";" in first and "," not in first:
            delim = ";"  # the European export: semicolons between columns
        header = [h.strip().strip('"').strip("'").strip() for h in first.strip().split(delim)]
        _refuse_decimal_commas(path, fh, delim)
        _check_last_row(path, delim, len(header))
        tcol = next((i for i, c in enumerate(header) if c.lower() in ("time", "time_s", "t")), None)
        cols = [header.index(w) for w in wanted if w in header]
        use = sorted(set(cols + ([tcol] if tcol is not None else [])))
        names = [h for i, h in enumerate(header) if i != tcol]
        blocks = []
        while True:
            with warnings.catch_warnings():  # "input contained no data": reported below, by file
                warnings.simplefilter("ignore", UserWarning)
                blk = np.loadtxt(fh, delimiter=delim, usecols=use or [0], ndmin=2, max_rows=ROWS)
            if blk.size == 0:
                break
            blocks.append(blk)
            if blk.shape[0] < ROWS:
                break
    data = np.vstack(blocks) if blocks else np.empty((0, len(use)))
    if data.shape[0] == 0 and use:
        raise InputError(f"{path}: a header row ({', '.join(header)}) but no data rows; is the file complete?")
    for j, i in enumerate(use):
        if i == tcol:
            if data.shape[0] > 1:
                fs = _rate_from_times(path, header[i], data[:, j])
        else:
            arrays[header[i]] = data[:, j]
    return Source(path, fmt, names, arrays, {n: data.shape[0] for n in names}, fs)


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """Write a header row, a time column and one column per channel, full precision (``%.17g``).

    Parameters
    ----------
    tmp : pathlib.Path
        The file to write (the temporary file of an atomic write).
    rec : Recording
        The recording: its ``fs_hz`` [Hz] gives the time column t = i / fs_hz [s].
    channels : dict of str to ndarray
        Column name -> samples, in column order.
    fmt : str
        "tsv" for tabs, "csv" for commas.
    """
    delim = _delimiter(fmt)
    t = np.arange(rec.signal.size) / rec.fs_hz
    np.savetxt(
        tmp,
        np.column_stack([t, *channels.values()]),
        delimiter=delim,
        header=delim.join(["time", *channels]),
        comments="",
        fmt="%.17g",
    )
