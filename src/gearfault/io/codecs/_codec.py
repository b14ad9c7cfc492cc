"""What every codec shares: the :class:`Codec` bundle, the provenance a read record carries, and the declarative
:class:`Layout` that maps a record's fields to an artefact's variables and attributes.

Each artefact's layout is a table: one :class:`Var` per variable or coordinate (the record field, the variable name,
dimensions, units, long name, stored dtype) and one :class:`Attr` per global attribute. :meth:`Layout.encode` writes a
record's fields into a dataset and :meth:`Layout.decode` reads them back, so that a variable's name and metadata
stand in one place. What a table cannot say (a field made of several variables, a variable only some records have)
the codec's own ``to_dataset``/``from_dataset`` adds around it.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Generic, TypeVar

import numpy as np
import xarray as xr

from gearfault.core.errors import ArtefactError
from gearfault.io.artefacts import read_artefact, write_artefact

T = TypeVar("T")


@dataclass(frozen=True)
class Provenance:
    """Where a record read from an artefact came from (its provenance attributes).

    Attributes
    ----------
    path : str
        The file it was read from ("" for a dataset decoded without one).
    schema : str
        ``gearfault_schema`` (name/version).
    title : str
        The artefact's CF ``title``.
    config_sha256 : str
        sha256 of the config that produced it (:func:`~gearfault.io.artefacts.config_sha256`).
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
        """The provenance as recording properties: schema, config hash, commit, gearfault version, title.

        Returns
        -------
        dict of str to str
            Keyed by the artefact attribute names (``gearfault_schema``, ``config_sha256``, ``git_commit``,
            ``source``, ``title``); ``path`` is left out.
        """
        return {
            "gearfault_schema": self.schema,
            "config_sha256": self.config_sha256,
            "git_commit": self.git_commit,
            "source": self.source,
            "title": self.title,
        }


def provenance_of(ds: xr.Dataset, path: str | os.PathLike[str] = "") -> Provenance:
    """The :class:`Provenance` of an artefact's dataset.

    Parameters
    ----------
    ds : xarray.Dataset
        The artefact's dataset; a missing provenance attribute becomes "".
    path : str or path-like
        The file it was read from, if any.

    Returns
    -------
    Provenance
    """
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

    Parameters
    ----------
    schema : str
        ``<name>/<version>`` (one of :mod:`gearfault.io.schemas`).
    to_dataset : callable
        Record -> dataset (variables, coordinates and the record's own attributes).
    from_dataset : callable
        (dataset, :class:`Provenance`) -> record.
    title : callable
        Record -> the artefact's CF ``title``.
    """

    schema: str
    to_dataset: Callable[[T], xr.Dataset]
    from_dataset: Callable[[xr.Dataset, Provenance], T]
    title: Callable[[T], str]

    def write(self, record: T, path: str | os.PathLike[str], *, config: Mapping[str, Any]) -> Path:
        """Write ``record`` to ``path`` (netCDF, atomically) with the stage's config as provenance.

        Parameters
        ----------
        record : T
            The record to store.
        path : str or path-like
            Target ``.nc`` file.
        config : mapping
            The stage's configuration (stored as JSON and hashed).

        Returns
        -------
        pathlib.Path
            The written file (:func:`~gearfault.io.artefacts.write_artefact`).
        """
        return write_artefact(
            with_coordinate_names(self.to_dataset(record)),
            path,
            schema=self.schema,
            config=config,
            title=self.title(record),
        )

    def read(self, path: str | os.PathLike[str]) -> T:
        """The record stored at ``path``.

        Parameters
        ----------
        path : str or path-like
            An artefact of this codec's schema.

        Returns
        -------
        T
            The record, with its :class:`Provenance`.

        Raises
        ------
        ArtefactError
            Naming the file, if it is missing, foreign, of another schema or altered
            (:func:`~gearfault.io.artefacts.read_artefact`), or if a variable or attribute holds a value of
            another type than its writer stores (an attribute edited to a word where a number belongs).
        """
        ds = read_artefact(path, schema=self.schema)
        try:
            return self.from_dataset(ds, provenance_of(ds, path))
        except (ValueError, TypeError, KeyError) as exc:
            text = str(exc).splitlines()[0][:120] if str(exc) else ""
            # name the attribute whose value the conversion quoted, when one did
            named = [f"{k} = {v!r}" for k, v in ds.attrs.items() if isinstance(v, str) and v and repr(v) in text]
            what = f"attribute {named[0]}" if named else f"a variable or attribute ({type(exc).__name__}: {text})"
            raise ArtefactError(
                f"{path}: {what} is not what {self.schema} stores there; the file was altered after it was "
                f"written: delete it and rerun the stage that writes it"
            ) from None

    def decode(self, ds: xr.Dataset) -> T:
        """The record of a dataset already read (for instance by :func:`gearfault.io.codecs.read_any`).

        Parameters
        ----------
        ds : xarray.Dataset
            The artefact's dataset; its schema is not checked here.

        Returns
        -------
        T
            The record, with a :class:`Provenance` without a path.
        """
        return self.from_dataset(ds, provenance_of(ds))


def var(
    values: Any, dims: str | tuple[str, ...], units: str | None, long_name: str | None = None, **attrs: Any
) -> tuple:
    """An xarray variable tuple ``(dims, values, attrs)`` with ``units`` and, if given, ``long_name``.

    Parameters
    ----------
    values : array_like or scalar
        The data.
    dims : str or tuple of str
        Its dimensions (a single name for 1-D data, ``()`` for a scalar).
    units : str or None
        udunits string (``"1"`` when dimensionless); None only for a variable whose rows have units of their own,
        named by a ``units_variable`` attribute (:func:`units_per_row`).
    long_name : str, optional
        CF ``long_name``.
    **attrs
        Further attributes (``standard_name``, ``flag_values``, ...).

    Returns
    -------
    tuple
        ``(dims, values, attributes)``, as :class:`xarray.Dataset` accepts it.
    """
    a: dict[str, Any] = {} if units is None else {"units": units}
    if long_name is not None:
        a["long_name"] = long_name
    a.update(attrs)
    return ((dims,) if isinstance(dims, str) else tuple(dims), values, a)


def strings(values: Any) -> np.ndarray:
    """A string array as xarray writes it (``str``).

    Parameters
    ----------
    values : iterable
        Anything ``str`` accepts, element by element.

    Returns
    -------
    ndarray of str
    """
    return np.array([str(v) for v in values], dtype=str)


#: Units of every time coordinate. CF (section 4.4) reads a variable named ``time``, or with ``standard_name =
#: "time"`` or ``axis = "T"``, as a time coordinate, and a time coordinate needs units ``<unit> since <date>``:
#: compliance-checker fails ``"s"`` there. The artefacts' times are elapsed seconds from an origin that is no date
#: (the first sample of a record, the start of a simulation or of an averaged revolution, which ``long_name``
#: names) and gearfault writes no wall-clock dates, so the date below is a nominal origin: only differences of
#: times are meaningful, and the values are the seconds from the origin unchanged (``read_artefact`` does not
#: decode them to dates). ``comment`` says so in every such coordinate (:data:`TIME_ATTRS`).
TIME_UNITS = "s since 1970-01-01 00:00:00"
#: CF attributes of a time coordinate besides its units and long name.
TIME_ATTRS: Mapping[str, str] = {
    "standard_name": "time",
    "axis": "T",
    "calendar": "standard",
    "units_metadata": "leap_seconds: none",  # elapsed seconds: no leap second is counted
    "comment": (
        "elapsed time in seconds from the origin the long_name names; the date in units is a nominal origin, "
        "not when the data were recorded"
    ),
}


def time_coord(values: Any, dim: str, long_name: str) -> tuple:
    """A time coordinate: elapsed seconds in :data:`TIME_UNITS`, with :data:`TIME_ATTRS`.

    Parameters
    ----------
    values : array_like
        Elapsed times [s] from the origin ``long_name`` names.
    dim : str
        The coordinate's dimension (and name).
    long_name : str
        What the time is and where it counts from.

    Returns
    -------
    tuple
        ``(dims, values, attributes)`` (see :func:`var`).
    """
    return var(values, dim, TIME_UNITS, long_name, **TIME_ATTRS)


#: The values of every 0/1 flag variable (int8, as the flags are stored).
FLAG_VALUES = np.array([0, 1], dtype=np.int8)


def flag_attrs(meanings: str) -> dict[str, Any]:
    """CF flag attributes of a 0/1 variable: ``flag_values`` 0, 1 (int8) and their ``flag_meanings``.

    Parameters
    ----------
    meanings : str
        Two space-separated words, the meaning of 0 then of 1 (``"unstable stable"``).

    Returns
    -------
    dict
        ``flag_values`` and ``flag_meanings``.

    Raises
    ------
    ValueError
        If ``meanings`` is not two words.
    """
    if len(meanings.split()) != 2:
        raise ValueError(f"flag_meanings {meanings!r}: need two words, for 0 and for 1")
    return {"flag_values": FLAG_VALUES, "flag_meanings": meanings}


def decibel_attrs(reference: str, reference_units: str) -> dict[str, str]:
    """The attributes that say what a level in dB is relative to (dB is no udunits unit: its variable's units are
    ``"1"`` and its long name says "level in dB").

    Parameters
    ----------
    reference : str
        What 0 dB is, in words, with its value (``"1 (m s-2)2 Hz-1"``, ``"an amplitude ratio of 1: ..."``).
    reference_units : str
        udunits string of the quantity whose level is given (``"(m s-2)2 Hz-1"`` for a PSD, ``"1"`` for a ratio).

    Returns
    -------
    dict of str to str
        ``decibel_reference`` and ``decibel_reference_units``.
    """
    return {"decibel_reference": reference, "decibel_reference_units": reference_units}


def units_per_row(variable: str) -> dict[str, str]:
    """The attribute of a variable whose rows have units of their own, held by the string variable ``variable``.

    No udunits string covers rows in rad s-2 beside rows in m s-2, so such a variable has no ``units`` attribute;
    ``units_variable`` names the string variable (on the variable's first dimension) that holds each row's
    udunits string. :func:`~gearfault.io.artefacts.write_artefact` accepts it in place of ``units``.

    Parameters
    ----------
    variable : str
        Name of the string variable with each row's units.

    Returns
    -------
    dict of str to str
        ``units_variable``.
    """
    return {"units_variable": variable}


#: Long names of the coordinates that recur across artefacts with one meaning; :meth:`Codec.write` gives them to a
#: coordinate its codec wrote without one (:func:`with_coordinate_names`).
COORDINATE_LONG_NAMES: Mapping[str, str] = {
    "lag": "lag i of the AR coefficient a_i, in samples",
    "pole": "frozen-time AR pole, by ascending natural frequency",
    "ar_function": "position of the AR basis function among those kept",
    "var_function": "position of the variance basis function among those kept",
    "record": "record number",
    "line": "sideband line number",
    "pulse": "tacho pulse number",
    "rank": "rank by power, 1 the strongest",
    "mode": "vibration mode number",
    "statistic": "detection statistic",
    "witness": "localisation witness",
    "condition": "operating condition",
    "location": "fault location",
    "truth": "true fault location",
    "predicted": "fault location predicted by the localisation",
    "cell_index": "(SNR, speed fluctuation) cell of the detection study",
    "null_segment": "healthy segment of the null distributions",
    "refinement": "step refinement, from one step to the next finer one",
    "row": "row of the comparison table",
    "configuration": "gear-set arrangement of thesis Table 3.4",
    "gearset": "gear set",
    "mesh": "gear mesh (sun-planet or ring-planet, by planet)",
}


def with_coordinate_names(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` with a long name from :data:`COORDINATE_LONG_NAMES` on each coordinate its codec left without one.

    Parameters
    ----------
    ds : xarray.Dataset
        A codec's dataset.

    Returns
    -------
    xarray.Dataset
        The same dataset (changed in place): a coordinate's own long name is kept.
    """
    for name in ds.coords:
        if "long_name" not in ds[name].attrs and name in COORDINATE_LONG_NAMES:
            ds[name].attrs["long_name"] = COORDINATE_LONG_NAMES[str(name)]
    return ds


Text = str | Callable[[Any], str]


@dataclass(frozen=True)
class Var:
    """One variable (or coordinate) of an artefact, filled from a record field.

    Attributes
    ----------
    field : str
        The record's field (also the variable's name unless ``name`` is given).
    dims : str or tuple of str
        The variable's dimensions.
    units : str, callable or None
        A udunits string, or a function of the record giving one; None for rows with units of their own
        (:func:`units_per_row` in ``extra``).
    long_name : str or callable, optional
        CF ``long_name``, or a function of the record giving one.
    name : str, optional
        The variable's name in the file.
    dtype : numpy dtype, optional
        The dtype stored (float32, int8, int32, str); the field's own otherwise.
    flag : bool
        A 0/1 flag stored as int8 and read back as bool, with CF ``flag_values`` and ``flag_meanings`` (``"false
        true"`` unless ``extra`` gives them: :func:`flag_attrs`).
    extra : dict
        Further attributes (standard_name, flag_values, ...).
    """

    field: str
    dims: str | tuple[str, ...]
    units: Text | None
    long_name: Text | None = None
    name: str | None = None
    dtype: Any = None
    flag: bool = False
    extra: Mapping[str, Any] = field(default_factory=dict)

    @property
    def var_name(self) -> str:
        """The variable's name in the file."""
        return self.name or self.field

    def encode(self, record: Any) -> tuple:
        """The variable tuple of ``record``'s field, converted to the stored dtype.

        Parameters
        ----------
        record : object
            A record with the attribute :attr:`field` (and whatever ``units``/``long_name`` callables read).

        Returns
        -------
        tuple
            ``(dims, values, attributes)`` (see :func:`var`).
        """
        values = getattr(record, self.field)
        if self.flag:
            values = np.asarray(values).astype(np.int8)
        elif self.dtype is str:
            values = strings(values)
        elif self.dtype is not None:
            values = np.asarray(values).astype(self.dtype)
        units = self.units(record) if callable(self.units) else self.units
        long_name = self.long_name(record) if callable(self.long_name) else self.long_name
        extra = dict(self.extra)
        if self.flag and "flag_values" not in extra:
            extra |= flag_attrs("false true")
        return var(values, self.dims, units, long_name, **extra)

    def decode(self, ds: xr.Dataset) -> Any:
        """The field's value read back from ``ds``: bool for a flag, str for a str dtype, the stored array else.

        Parameters
        ----------
        ds : xarray.Dataset
            A dataset holding :attr:`var_name`.

        Returns
        -------
        ndarray
        """
        values = ds[self.var_name].values
        if self.flag:
            return values == 1
        if self.dtype is str:
            return values.astype(str)
        return values


@dataclass(frozen=True)
class Attr:
    """One global attribute of an artefact, filled from a record field.

    Attributes
    ----------
    field : str
        Name of the record field it is filled from.
    kind : callable
        The Python type it is written and read as (str, int, float, bool: bools are written as 0/1).
    name : str, optional
        The attribute's name in the file, if not ``field``.
    """

    field: str
    kind: Callable[[Any], Any] = str
    name: str | None = None

    @property
    def attr_name(self) -> str:
        """The attribute's name in the file."""
        return self.name or self.field

    def encode(self, record: Any) -> Any:
        """The attribute value of ``record``'s field, converted by :attr:`kind` (bools as 0/1).

        Parameters
        ----------
        record : object
            A record with the attribute :attr:`field`.

        Returns
        -------
        str, int or float
        """
        v = getattr(record, self.field)
        return int(bool(v)) if self.kind is bool else self.kind(v)

    def decode(self, ds: xr.Dataset) -> Any:
        """The field's value read back from the global attribute :attr:`attr_name` of ``ds``.

        Parameters
        ----------
        ds : xarray.Dataset
            A dataset with that attribute.

        Returns
        -------
        object
            The value as :attr:`kind` (a 0/1 read back as bool for ``kind = bool``).
        """
        v = ds.attrs[self.attr_name]
        return bool(int(v)) if self.kind is bool else self.kind(v)


def attrs(*specs: str | tuple[Any, ...]) -> tuple[Attr, ...]:
    """Attribute specs from field names (str attributes), (field, kind) or (field, kind, attribute name).

    Parameters
    ----------
    *specs : str or tuple
        One per attribute: ``"field"``, ``("field", kind)`` or ``("field", kind, "attribute_name")``.

    Returns
    -------
    tuple of Attr
    """
    return tuple(Attr(s) if isinstance(s, str) else Attr(*s) for s in specs)


@dataclass(frozen=True)
class Layout:
    """The variables, coordinates and attributes of one artefact kind, as tables (see the module docstring).

    Parameters
    ----------
    variables : tuple of Var
        The data variables.
    coords : tuple of Var
        The coordinates.
    attributes : tuple of Attr
        The global attributes.
    """

    variables: tuple[Var, ...] = ()
    coords: tuple[Var, ...] = ()
    attributes: tuple[Attr, ...] = ()

    def encode(self, record: Any, **extra_attrs: Any) -> xr.Dataset:
        """The dataset of ``record``: every table entry, and ``extra_attrs`` after the table's attributes.

        Parameters
        ----------
        record : object
            A record with every field the tables name.
        **extra_attrs
            More global attributes, overriding the table's of the same name.

        Returns
        -------
        xarray.Dataset
        """
        ds = xr.Dataset(
            {v.var_name: v.encode(record) for v in self.variables},
            coords={c.var_name: c.encode(record) for c in self.coords},
        )
        ds.attrs = {a.attr_name: a.encode(record) for a in self.attributes} | extra_attrs
        return ds

    def decode(self, ds: xr.Dataset) -> dict[str, Any]:
        """The record fields the tables hold, by field name.

        Parameters
        ----------
        ds : xarray.Dataset
            A dataset this layout wrote.

        Returns
        -------
        dict of str to object
            Field name -> value (:meth:`Var.decode`, :meth:`Attr.decode`), ready for the record's constructor.
        """
        out = {v.field: v.decode(ds) for v in (*self.variables, *self.coords)}
        out.update({a.field: a.decode(ds) for a in self.attributes})
        return out
