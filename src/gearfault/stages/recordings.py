"""Recording stages: one Rerun ``.rrd`` per case from its artefacts (a side channel; see
:mod:`gearfault.io.recordings`)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from gearfault.core.errors import InputError
from gearfault.io.artefacts import read_artefact
from gearfault.io.config import validate_config
from gearfault.io.recordings import record_measured, record_planetary, record_spur


def _max_raw(stage_config: Mapping[str, Any]) -> int:
    return int(validate_config(stage_config, source="stage parameters")["recordings"]["max_raw_samples"])


def run_record(
    stage_config: Mapping[str, Any], what: str, case: str, inputs: Sequence[str | Path], out: str | Path
) -> dict[str, int]:
    """``spur`` (one case artefact), ``planetary`` (one case artefact) or ``measured`` (rig, TSA, CWT, order
    grid, model, PSD and optionally the distance, in that order)."""
    max_raw = _max_raw(stage_config)
    if what == "spur":
        return record_spur(read_artefact(inputs[0], schema="gearfault.spur.case/1"), out, case)
    if what == "planetary":
        return record_planetary(read_artefact(inputs[0], schema="gearfault.planetary.case/1"), out, case)
    if what != "measured":
        raise InputError(f"gearfault record {what!r}: choose spur, planetary or measured")
    if len(inputs) not in (6, 7):
        raise InputError(
            f"gearfault record measured: {len(inputs)} inputs; give RIG TSA CWT ORDER_GRID MODEL PSD [DISTANCE]"
        )
    names = ("rig", "tsa", "cwt", "grid", "model", "psd", "distance")
    arts = {n: read_artefact(p) for n, p in zip(names, inputs, strict=False)}
    return record_measured(case, out, max_raw_samples=max_raw, **arts)
