"""Artefact codecs: one record type per artefact kind, one ``to_dataset``/``from_dataset`` pair, one schema.

A stage builds a record from what it computed and writes it with its codec; every reader (a later stage, a figure,
a Rerun recording, the reproduction table) reads the record back through the same codec. Variable and attribute
names therefore stand in one module per family, next to the layout tables that give their units and meaning.

Families
--------
:mod:`gearfault.io.codecs.measured`
    ``RECORDING`` (a condition's record), ``TSA`` (synchronous averages and planet separation), ``SPECTRA`` (order
    spectra and sideband lines), ``CWT`` (scalogram), ``SIDEBANDS`` (the sideband table over conditions).
:mod:`gearfault.io.codecs.fstar`
    ``ORDER_GRID`` (BIC table), ``FSTAR_MODEL`` (the APD-refined model and the long-average model), ``PSD``.
:mod:`gearfault.io.codecs.diagnosis`
    ``DISTANCE`` (AR(infinity) distance and localisation evidence), ``LOCALIZATION`` (the decisions),
    ``STUDY_REFERENCE``, ``STUDY_JOB``, ``STUDY`` (the detection study).
:mod:`gearfault.io.codecs.dynamics`
    ``SPUR_STIFFNESS``, ``SPUR_CASE``, ``SPUR_CONVERGENCE``, ``SPUR_COMPARISON``, ``PLANETARY_CASE``,
    ``PLANETARY_SIDEBANDS``, ``PLANETARY_VALIDATION``.
:mod:`gearfault.io.codecs.verification`
    ``KINEMATICS``, ``MODAL_TABLE``, ``MESH_PHASING``.

Functions
---------
codec_for
    The codec of a schema name (``gearfault.fstar.model`` or ``gearfault.fstar.model/2``).
read_any
    The record of any gearfault artefact, by its ``gearfault_schema`` attribute.
"""

from __future__ import annotations

import os
from typing import Any

from gearfault.core.errors import ArtefactError
from gearfault.io.codecs._codec import Codec, Provenance


def _all() -> dict[str, Codec]:
    from gearfault.io.codecs import diagnosis, dynamics, fstar, measured, verification

    out: dict[str, Codec] = {}
    for module in (measured, fstar, diagnosis, dynamics, verification):
        for name in module.__all__:
            obj = getattr(module, name)
            if isinstance(obj, Codec):
                out[obj.schema] = obj
    return out


def codec_for(schema: str) -> Codec:
    """The codec of ``schema`` (with or without its version)."""
    codecs = _all()
    if schema in codecs:
        return codecs[schema]
    by_name = {s.split("/")[0]: c for s, c in codecs.items()}
    name = schema.split("/")[0]
    if name not in by_name:
        raise ArtefactError(f"schema {schema!r} is not one gearfault writes; known: {', '.join(sorted(by_name))}")
    found = by_name[name].schema
    if "/" in schema and schema != found:
        raise ArtefactError(f"schema {schema!r}: this gearfault reads {found}; rerun the stage that writes it")
    return by_name[name]


def read_any(path: str | os.PathLike[str]) -> Any:
    """The record of the artefact at ``path``, whatever its kind."""
    from gearfault.io.artefacts import read_artefact
    from gearfault.io.codecs._codec import provenance_of

    ds = read_artefact(path)
    codec = codec_for(str(ds.attrs["gearfault_schema"]))
    if codec.schema != ds.attrs["gearfault_schema"]:
        raise ArtefactError(
            f"{path}: artefact schema {ds.attrs['gearfault_schema']!r}, this gearfault reads {codec.schema}; rerun "
            "the stage that writes it"
        )
    return codec.from_dataset(ds, provenance_of(ds, path))


__all__ = ["Codec", "Provenance", "codec_for", "read_any"]
