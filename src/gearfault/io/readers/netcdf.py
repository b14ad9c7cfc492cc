"""netCDF recordings: one variable per channel (dimension variables excluded) and an ``fs_hz`` global attribute;
variables are sliced, never loaded whole."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.io.readers._source import Flat, Source, stored_fs
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY`.
NAME = "netcdf"
#: File extensions read as netCDF.
EXTENSIONS = (".nc",)


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """Every non-dimension variable and the file's ``fs_hz``.

    Parameters
    ----------
    path : pathlib.Path
        The netCDF file, opened (unmasked) until the source is closed.
    fmt : str
        Format name kept on the source ("netcdf").
    wanted : list of str
        Unused, since variables are sliced on demand.

    Returns
    -------
    Source
        Every variable that is not a dimension's coordinate variable, flattened; the rate from the global
        attribute ``fs_hz`` [Hz], if present.

    Raises
    ------
    InputError
        When the global attribute ``fs_hz`` is not a positive number.
    """
    import netCDF4

    ds = netCDF4.Dataset(path, "r")
    ds.set_auto_mask(False)
    fs = stored_fs(path, ds.getncattr("fs_hz")) if "fs_hz" in ds.ncattrs() else None
    dims = set(ds.dimensions)
    vs = {k: v for k, v in ds.variables.items() if k not in dims}
    arrays = {k: Flat(v, path, k) for k, v in vs.items()}
    lengths = {k: int(np.prod(v.shape)) for k, v in vs.items()}
    return Source(path, fmt, list(vs), arrays, lengths, fs, [ds])


def write(tmp: Path, rec: Recording, channels: dict[str, np.ndarray], fmt: str) -> None:
    """Write one variable per channel on a ``time`` dimension, and the global attribute ``fs_hz``.

    Parameters
    ----------
    tmp : pathlib.Path
        The netCDF file to write (xarray, netCDF4 engine).
    rec : Recording
        Its ``fs_hz`` [Hz] becomes the global attribute.
    channels : dict of str to ndarray
        Variable name -> samples (all of one length).
    fmt : str
        Not used (the format is "netcdf").
    """
    import xarray as xr

    ds = xr.Dataset({k: ("time", v) for k, v in channels.items()}, attrs={"fs_hz": rec.fs_hz})
    ds.to_netcdf(tmp, engine="netcdf4")
