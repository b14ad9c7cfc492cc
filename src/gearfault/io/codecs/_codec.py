"""What every codec shares: the :class:`Codec` bundle, the provenance a read record carries, and two helpers."""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Generic, TypeVar

import numpy as np
import xarray as xr

from gearfault.io.artefacts import read_artefact, write_artefact

T = TypeVar("T")


@dataclass(frozen=True)
class Provenance:
    """Where a record read from an artefact came from (its provenance attributes).

    Attributes
    ----------
    path : str
        The file it was read from.
    schema : str
        ``gearfault_schema`` (name/version).
    title : str
    config_sha256 : str
    git_commit : str
        Commit of the source tree that wrote it (``-dirty`` if modified).
    source : str
        The gearfault version that wrote it.
    """

    path: str
    schema: str
    title: str
    config_sha256: str
    git_commit: str
    source: str

    def as_dict(self) -> dict[str, str]:
        """The provenance as recording properties: schema, config hash, commit, gearfault version, title."""
        return {
            "gearfault_schema": self.schema,
            "config_sha256": self.config_sha256,
            "git_commit": self.git_commit,
            "source": self.source,
            "title": self.title,
        }


def provenance_of(ds: xr.Dataset, path: str | os.PathLike[str] = "") -> Provenance:
    """The :class:`Provenance` of an artefact's dataset."""
    a = ds.attrs
    return Provenance(
        path=str(path),
        schema=str(a.get("gearfault_schema", "")),
        title=str(a.get("title", "")),
        config_sha256=str(a.get("config_sha256", "")),
        git_commit=str(a.get("git_commit", "")),
        source=str(a.get("source", "")),
    )


@dataclass(frozen=True)
class Codec(Generic[T]):
    """One artefact kind: its schema, the record <-> dataset pair and the artefact's title.

    ``write`` and ``read`` add what :mod:`gearfault.io.artefacts` adds to every artefact (CF and provenance
    attributes, an atomic write; on reading, the checks that the file is a gearfault artefact of this schema,
    unaltered).
    """

    schema: str
    to_dataset: Callable[[T], xr.Dataset]
    from_dataset: Callable[[xr.Dataset, Provenance], T]
    title: Callable[[T], str]

    def write(self, record: T, path: str | os.PathLike[str], *, config: Mapping[str, Any]) -> Path:
        """Write ``record`` to ``path`` (netCDF, atomically) with the stage's config as provenance."""
        return write_artefact(
            self.to_dataset(record), path, schema=self.schema, config=config, title=self.title(record)
        )

    def read(self, path: str | os.PathLike[str]) -> T:
        """The record stored at ``path``; an :class:`~gearfault.core.errors.ArtefactError` naming the file if
        it is missing, foreign, of another schema or altered."""
        ds = read_artefact(path, schema=self.schema)
        return self.from_dataset(ds, provenance_of(ds, path))

    def decode(self, ds: xr.Dataset) -> T:
        """The record of a dataset already read (for instance by :func:`gearfault.io.codecs.read_any`)."""
        return self.from_dataset(ds, provenance_of(ds))


def var(values: Any, dims: str | tuple[str, ...], units: str, long_name: str | None = None, **attrs: Any) -> tuple:
    """An xarray variable tuple ``(dims, values, attrs)`` with ``units`` and, if given, ``long_name``."""
    a: dict[str, Any] = {"units": units}
    if long_name is not None:
        a["long_name"] = long_name
    a.update(attrs)
    return ((dims,) if isinstance(dims, str) else tuple(dims), values, a)


def strings(values: Any) -> np.ndarray:
    """A string array as xarray writes it (``str``)."""
    return np.array([str(v) for v in values], dtype=str)
