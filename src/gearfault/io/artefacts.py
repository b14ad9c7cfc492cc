"""netCDF artefacts: the only place where results become files.

Every artefact gearfault writes goes through :func:`write_artefact`:

- CF conventions (``Conventions = "CF-1.11"``, ``history``, ``references``,
  ``comment``), named dimensions and a ``units`` attribute on every variable
  and coordinate (``"1"`` when dimensionless; ``units_variable`` naming a
  string variable of per-row units where rows differ);
- provenance attributes: the stage's config as sorted JSON and its sha256,
  the versions of the packages that computed it, the git commit of the source
  tree, the artefact's schema name and version;
- no wall-clock timestamps, so equal inputs give byte-identical files;
- an atomic write: a temporary file in the same folder, flushed and fsynced,
  then renamed over the target. A failed or killed job leaves no partial file.

:func:`read_artefact` refuses a missing, foreign, corrupt or wrong-schema file
with an :class:`~gearfault.core.errors.ArtefactError` that names the file.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import subprocess
from collections.abc import Mapping
from functools import cache
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.atomic import atomic_path, library_write_error
from gearfault.core.canonical import canonical_json
from gearfault.core.errors import ArtefactError

#: The CF version every artefact declares in its ``Conventions`` attribute.
CONVENTIONS = "CF-1.11"
#: Version of the artefact layout; bump when the attribute scheme changes.
ARTEFACT_FORMAT_VERSION = 1
#: Distributions whose installed versions every artefact records (``software_versions``).
PROVENANCE_PACKAGES = (
    "gearfault",
    "numpy",
    "scipy",
    "xarray",
    "netCDF4",
    "PyWavelets",
    "numba",
    "matplotlib",
    "rerun-sdk",
)
_INSTITUTION = "gearfault (open planetary-gearbox fault detection)"
_REFERENCES = (
    "The thesis 'Fault detection of a planetary gear system based on non-linear dynamic modeling and vibration "
    "signals via non-stationary time series models', with the corrections of gearfault's docs/ERRATA.md"
)
_COMMENT = (
    "Artefact of a gearfault stage: its configuration is config_json, the software that computed it "
    "software_versions and git_commit. Time coordinates hold elapsed seconds from the origin their long_name "
    "names (the date in their units is nominal); a level in dB has units 1 and a decibel_reference; a variable "
    "whose rows have units of their own names the string variable holding them in units_variable."
)


def config_sha256(config: Mapping[str, Any]) -> str:
    """The sha256 of the canonical JSON of ``config``, as artefacts store it in ``config_sha256``.

    Parameters
    ----------
    config : mapping
        A stage's configuration (JSON-serialisable values).

    Returns
    -------
    str
        The hexadecimal digest (64 characters) of :func:`~gearfault.core.canonical.canonical_json` of ``config``.
    """
    return hashlib.sha256(canonical_json(config).encode()).hexdigest()


@cache
def package_versions() -> dict[str, str]:
    """Installed versions of the packages that shape results (from package metadata, cached once a process).

    Returns
    -------
    dict of str to str
        Each name of :data:`PROVENANCE_PACKAGES` -> its version, or ``"not installed"``.
    """
    out = {}
    for name in PROVENANCE_PACKAGES:
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = "not installed"
    return out


@cache
def git_commit() -> str:
    """Commit of the source tree gearfault runs from, with ``-dirty`` if modified, or ``"unknown"`` (once a process).

    Returns
    -------
    str
        :func:`source_commit` of the folder of this module, cached.
    """
    return source_commit(Path(__file__).resolve().parent)


def source_commit(here: str | Path) -> str:
    """Commit of the repository holding folder ``here``, with ``-dirty`` if a tracked file under its top-level
    ``src/`` is modified, or ``"unknown"`` outside a repository.

    Parameters
    ----------
    here : str or pathlib.Path
        A folder inside the repository (git runs there).

    Returns
    -------
    str
        The full commit hash of ``HEAD``, ``"<hash>-dirty"``, or ``"unknown"`` when git is missing, fails or
        takes more than 10 s.
    """
    try:
        sha = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=10, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            # ":/src" is the top-level src/, wherever `here` is (a bare "src" would be relative to `here`)
            ["git", "status", "--porcelain", "--untracked-files=no", "--", ":/src"],
            cwd=here,
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return sha + ("-dirty" if dirty else "")


def _has_units(ds: xr.Dataset, name: Any) -> bool:
    """``units``, or a ``units_variable`` naming a string variable of ``ds`` that holds each row's units."""
    a = ds[name].attrs
    if "units" in a:
        return True
    row_units = a.get("units_variable")
    return isinstance(row_units, str) and row_units in ds.variables and ds[row_units].dtype.kind in "OUS"


def _check_units(ds: xr.Dataset) -> None:
    missing = [str(n) for n in list(ds.data_vars) + list(ds.coords) if not _has_units(ds, n)]
    if missing:
        raise ArtefactError(
            f"artefact variables without a 'units' attribute: {', '.join(missing)} "
            "(use '1' for dimensionless quantities, or 'units_variable' naming the string variable that holds "
            "each row's units)"
        )


def _encoding(ds: xr.Dataset) -> dict[str, dict[str, Any]]:
    enc: dict[str, dict[str, Any]] = {}
    for name in list(ds.data_vars) + list(ds.coords):
        var = ds[name]
        e: dict[str, Any] = {}
        if var.dtype.kind == "f":
            e["_FillValue"] = None if name in ds.coords else np.nan
            if var.size >= 4096:
                e.update(zlib=True, complevel=1, shuffle=True)
        elif var.dtype.kind in "iub":
            e["_FillValue"] = None
        if var.dtype.kind in "fiub" and var.ndim and var.size:
            e["fletcher32"] = True  # HDF5 checks each chunk on read: a flipped bit is an error, not a wrong value
        enc[str(name)] = e
    return enc


def write_artefact(
    ds: xr.Dataset,
    path: str | os.PathLike[str],
    *,
    schema: str,
    config: Mapping[str, Any],
    title: str,
    extra_attrs: Mapping[str, str | int | float] | None = None,
) -> Path:
    """Write ``ds`` to ``path`` atomically with CF and provenance attributes.

    Parameters
    ----------
    ds : xarray.Dataset
        The data. Every variable and coordinate must carry ``units`` (or ``units_variable``, the name of a
        string variable of ``ds`` holding each row's units).
    path : path-like
        Target ``.nc`` file; its folder is created if needed.
    schema : str
        Schema name and version of this kind of artefact, e.g.
        ``"gearfault.verification.kinematics/1"``.
    config : mapping
        The configuration that produced the data (stored as JSON and hashed).
    title : str
        CF ``title``.
    extra_attrs : mapping, optional
        More global attributes (str or number). They and the dataset's own attributes override the provenance
        attributes of the same name; bools are stored as 0/1.

    Returns
    -------
    pathlib.Path
        The written file.

    Raises
    ------
    ArtefactError
        If a variable or coordinate of ``ds`` has neither a ``units`` attribute nor a ``units_variable`` naming
        a string variable of ``ds``.
    """
    path = Path(path)
    _check_units(ds)
    ds = ds.copy()
    cfg_json = canonical_json(config)
    attrs: dict[str, Any] = {
        "Conventions": CONVENTIONS,
        "title": title,
        "institution": _INSTITUTION,
        "source": f"gearfault {package_versions()['gearfault']}",
        # CF 2.6.2: no date in the history (equal inputs give byte-identical files); git_commit dates the source
        "history": f"written by gearfault {package_versions()['gearfault']} as {schema}",
        "references": _REFERENCES,
        "comment": _COMMENT,
        "gearfault_schema": schema,
        "gearfault_artefact_format": ARTEFACT_FORMAT_VERSION,
        "config_json": cfg_json,
        "config_sha256": hashlib.sha256(cfg_json.encode()).hexdigest(),
        "software_versions": canonical_json(package_versions()),
        "python_version": platform.python_version(),
        "git_commit": git_commit(),
    }
    attrs.update(dict(ds.attrs))
    if extra_attrs:
        attrs.update(extra_attrs)
    for key, value in attrs.items():
        if isinstance(value, bool):
            attrs[key] = int(value)
    # what the writer stored, so that a reader can tell an altered or cut file from a stage bug
    attrs["gearfault_contents"] = canonical_json(
        {"variables": sorted(map(str, ds.variables)), "attributes": sorted(attrs)}
    )
    ds.attrs = attrs
    with atomic_path(path) as tmp:
        try:
            ds.to_netcdf(tmp, engine="netcdf4", format="NETCDF4", encoding=_encoding(ds))
        except RuntimeError as exc:  # netCDF says "HDF error" for a full disk: find the cause
            raise (library_write_error(path, tmp, exc) or exc) from None
    return path


def read_artefact(path: str | os.PathLike[str], *, schema: str | None = None) -> xr.Dataset:
    """Load a gearfault artefact fully into memory and check that it is one.

    Parameters
    ----------
    path : path-like
        The ``.nc`` file.
    schema : str, optional
        Expected ``gearfault_schema`` (name/version). Checked when given.

    Returns
    -------
    xarray.Dataset
        The artefact's data and attributes, loaded (the file is closed).

    Raises
    ------
    ArtefactError
        If the path is a folder or is missing, the file is not readable netCDF, was not written by gearfault
        (no ``gearfault_schema``/``config_sha256``), has another artefact format version or, with ``schema``,
        another schema, or lacks a variable or attribute its writer listed in ``gearfault_contents`` (altered
        after writing).
    """
    path = Path(path)
    if path.is_dir():
        raise ArtefactError(f"{path}: a folder, not an artefact file; give the .nc file the stage wrote")
    if not path.is_file():
        raise ArtefactError(f"{path}: artefact not found (run the stage that writes it, e.g. via snakemake)")
    try:
        # decode_times=False: time coordinates are elapsed seconds with a nominal date in their units
        # (gearfault.io.codecs._codec.TIME_UNITS); they are read back as the seconds they hold, not as dates
        with xr.open_dataset(path, engine="netcdf4", decode_times=False) as handle:
            ds = handle.load()
    except (OSError, ValueError, RuntimeError, KeyError) as exc:
        damaged = _failed_checksum(path)
        if damaged is not None:
            raise ArtefactError(
                f"{path}: variable {damaged} fails its Fletcher-32 checksum: the file was damaged or altered on "
                "disk after it was written; delete it and rerun the stage that writes it"
            ) from None
        raise ArtefactError(
            f"{path}: not a readable netCDF file ({type(exc).__name__}: {str(exc).splitlines()[0][:200]}); "
            "delete it and rerun the stage that writes it"
        ) from exc
    found = ds.attrs.get("gearfault_schema")
    if found is None or "config_sha256" not in ds.attrs:
        raise ArtefactError(
            f"{path}: a netCDF file, but not a gearfault artefact (no gearfault_schema/config_sha256 attributes); "
            "give the artefact the stage before this one wrote (under results/)"
        )
    if int(ds.attrs.get("gearfault_artefact_format", -1)) != ARTEFACT_FORMAT_VERSION:
        raise ArtefactError(
            f"{path}: artefact format {ds.attrs.get('gearfault_artefact_format')!r}, this gearfault reads "
            f"{ARTEFACT_FORMAT_VERSION}; rerun the stage with this version"
        )
    if schema is not None and found != schema:
        raise ArtefactError(f"{path}: artefact schema {found!r}, expected {schema!r}")
    _check_contents(ds, path)
    return ds


def _failed_checksum(path: Path) -> str | None:
    """The first variable whose stored Fletcher-32 checksums do not match its bytes, or None."""
    import h5py

    try:
        f = h5py.File(path, "r")
    except OSError:
        return None
    with f:
        found: list[str] = []

        def visit(name: str, obj: object) -> None:
            if found or not isinstance(obj, h5py.Dataset) or not obj.fletcher32:
                return
            try:
                obj[()]
            except OSError:
                found.append(name)

        f.visititems(visit)
    return found[0] if found else None


def _check_contents(ds: xr.Dataset, path: Path) -> None:
    """Every variable and attribute the writer listed in ``gearfault_contents`` is still there."""
    listed = ds.attrs.get("gearfault_contents")
    if listed is None:
        return
    try:
        want = json.loads(listed)
        variables, attributes = list(want["variables"]), list(want["attributes"])
    except (ValueError, KeyError, TypeError):
        raise ArtefactError(
            f"{path}: its gearfault_contents attribute is not the JSON gearfault writes; the file was altered: "
            "delete it and rerun the stage that writes it"
        ) from None
    lost = [v for v in variables if v not in ds.variables] + [f"attribute {a}" for a in attributes if a not in ds.attrs]
    if lost:
        raise ArtefactError(
            f"{path}: lacks {', '.join(lost[:6])}{' ...' if len(lost) > 6 else ''}, which its writer stored: the "
            "file was altered after it was written; delete it and rerun the stage that writes it"
        )
