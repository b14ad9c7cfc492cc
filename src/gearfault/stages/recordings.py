"""Recording stages: one Rerun ``.rrd`` per case from its artefacts (a side channel; see
:mod:`gearfault.io.recordings`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from gearfault.core.errors import InputError
from gearfault.io.codecs.diagnosis import DISTANCE, LOCALIZATION
from gearfault.io.codecs.dynamics import PLANETARY_CASE, SPUR_CASE
from gearfault.io.codecs.fstar import FSTAR_MODEL, ORDER_GRID, PSD
from gearfault.io.codecs.measured import CWT, RECORDING, TSA
from gearfault.io.config import validate_config


def _recorders() -> Any:
    """The recording writers of :mod:`gearfault.io.recordings`, or a clear error when Rerun is not installed."""
    try:
        from gearfault.io import recordings
    except ModuleNotFoundError as exc:
        if exc.name != "rerun" and not str(exc.name).startswith("rerun."):
            raise
        raise InputError(
            "the Rerun recordings (gearfault record) need the rerun-sdk package, which the library alone does not "
            "install: pip install 'gearfault[workflow]' (the Snakemake workflow and Rerun)"
        ) from None
    return recordings


def _max_raw(stage_config: Mapping[str, Any]) -> int:
    return int(validate_config(stage_config, source="stage parameters")["recordings"]["max_raw_samples"])


def run_record(
    stage_config: Mapping[str, Any], what: str, case: str, inputs: Sequence[str | Path], out: str | Path
) -> dict[str, int]:
    """Write one case's Rerun recording (``.rrd``) from its artefacts.

    ``spur`` (one case artefact), ``planetary`` (one case artefact) or ``measured`` (rig, TSA, CWT, order
    grid, model, PSD and optionally the distance and the localisation table, in that order).

    Parameters
    ----------
    stage_config : mapping
        The config; it reads ``recordings.max_raw_samples`` (the longest raw record a ``measured`` recording
        keeps undecimated; the spur and planetary recordings do not use it).
    what : str
        ``"spur"``, ``"planetary"`` or ``"measured"``.
    case : str
        The recording's name (``spur_pitted``, ``measured_healthy`` ...).
    inputs : sequence of str or Path
        The artefacts: one case artefact for ``spur`` and ``planetary`` (further ones are ignored); for
        ``measured`` 6 or 8 of them in the order above.
    out : str or Path
        The ``.rrd`` file to write.

    Returns
    -------
    dict of str to int
        For each logged entity path, how many values it was given (time samples, or rows of a table).

    Raises
    ------
    ConfigError
        If the config is invalid.
    InputError
        If ``what`` is none of the three, ``measured`` is given other than 6 or 8 inputs, or rerun-sdk is not
        installed (``pip install 'gearfault[workflow]'``).
    """
    max_raw = _max_raw(stage_config)
    rec = _recorders()
    if what == "spur":
        return rec.record_spur(SPUR_CASE.read(inputs[0]), out, case)
    if what == "planetary":
        return rec.record_planetary(PLANETARY_CASE.read(inputs[0]), out, case)
    if what != "measured":
        raise InputError(f"gearfault record {what!r}: choose spur, planetary or measured")
    if len(inputs) not in (6, 8):
        raise InputError(
            f"gearfault record measured: {len(inputs)} inputs; give RIG TSA CWT ORDER_GRID MODEL PSD "
            "[DISTANCE LOCALIZATION]"
        )
    codecs = (RECORDING, TSA, CWT, ORDER_GRID, FSTAR_MODEL, PSD, DISTANCE, LOCALIZATION)
    names = ("rig", "tsa", "cwt", "grid", "model", "psd", "distance", "localization")
    arts = {n: c.read(p) for n, c, p in zip(names, codecs, inputs, strict=False)}
    return rec.record_measured(case, out, max_raw_samples=max_raw, **arts)
