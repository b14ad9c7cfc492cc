"""netCDF recordings: one variable per channel (dimension variables excluded) and an ``fs_hz`` global attribute;
variables are sliced, never loaded whole."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gearfault.core.errors import InputError
from gearfault.io.readers._source import Flat, Source, hdf5_truncation, stored_fs
from gearfault.signals import Recording

#: Format name in :data:`~gearfault.io.readers.REGISTRY`.
NAME = "netcdf"
#: File extensions read as netCDF.
EXTENSIONS = (".nc",)


def _check_complete(path: Path, data_model: str) -> None:
    """Refuse a netCDF file shorter than it declares. netCDF-4 files are HDF5 (HDF5 states its end of file);
    netCDF-3 files state every variable's offset and size, which scipy's reader checks against the file (the
    netCDF library would read the missing samples as zeros)."""
    if data_model.startswith("NETCDF4"):
        import h5py

        try:
            h5py.File(path, "r").close()
        except OSError as exc:
            err = hdf5_truncation(path, exc)
            if err is not None:
                raise err from None
        return
    if data_model not in ("NETCDF3_CLASSIC", "NETCDF3_64BIT_OFFSET"):
        return  # CDF-5: scipy does not read it
    import scipy.io

    try:
        scipy.io.netcdf_file(path, "r", mmap=True).close()
    except (ValueError, TypeError, OSError):
        raise InputError(
            f"{path}: the netCDF-3 file holds {path.stat().st_size} bytes, fewer than its header declares for its "
            f"variables: the file is truncated; copy it again from the source"
        ) from None


def open_source(path: Path, fmt: str, wanted: list[str]) -> Source:
    """Every non-dimension variable and the file's ``fs_hz``.

    Parameters
    ----------
    path : pathlib.Path
        The netCDF file, opened (unmasked) until the source is closed.
    fmt : str
        Format name kept on the source ("netcdf").
    wanted : list of str
        The variables to be read: in a netCDF-4 file, each is refused if its samples live in another file
        (:func:`gearfault.io.readers.hdf5.check_indirection`). Variables are sliced on demand.

    Returns
    -------
    Source
        Every variable that is not a dimension's coordinate variable, flattened; the rate from the global
        attribute ``fs_hz`` [Hz], if present.

    Raises
    ------
    InputError
        When the file is shorter than it declares (truncated), a wanted variable's samples live in another
        file, or the global attribute ``fs_hz`` is not a
        positive number.
    """
    import netCDF4

    try:
        ds = netCDF4.Dataset(path, "r")
    except OSError as exc:
        _check_complete(path, "NETCDF4")  # an HDF5 file cut short: say so, rather than "HDF error"
        raise exc from None
    try:
        _check_complete(path, ds.data_model)
        if ds.data_model.startswith("NETCDF4"):  # HDF5 underneath: its links and virtual datasets read other files
            from gearfault.io.readers.hdf5 import check_indirection

            check_indirection(path, [w for w in wanted if w in ds.variables])
    except InputError:
        ds.close()
        raise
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
