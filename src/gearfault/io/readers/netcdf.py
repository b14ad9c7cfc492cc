"""netCDF recordings: one variable per channel (dimension variables excluded) and an ``fs_hz`` global attribute;
variables are sliced, never loaded whole."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.io.readers._source import Flat, Source, stored_fs
from gearfault.signals import Recording

NAME = "netcdf"
EXTENSIONS = (".nc",)


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """Every non-dimension variable and the file's ``fs_hz``."""
    import netCDF4

    ds = netCDF4.Dataset(path, "r")
    ds.set_auto_mask(False)
    fs = stored_fs(path, ds.getncattr("fs_hz")) if "fs_hz" in ds.ncattrs() else None
    dims = set(ds.dimensions)
    vs = {k: v for k, v in ds.variables.items() if k not in dims}
    arrays = {k: Flat(v) for k, v in vs.items()}
    lengths = {k: int(np.prod(v.shape)) for k, v in vs.items()}
    return Source(path, fmt, list(vs), arrays, lengths, fs, [ds])


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """One variable per channel on a ``time`` dimension, and ``fs_hz``."""
    import xarray as xr

    ds = xr.Dataset({k: ("time", v) for k, v in channels.items()}, attrs={"fs_hz": rec.fs_hz})
    ds.to_netcdf(tmp, engine="netcdf4")
