"""Figure stages: read an artefact, draw, write image files."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from gearfault.core.errors import InputError
from gearfault.figures.modes import mode_shape_gallery
from gearfault.io.artefacts import read_artefact
from gearfault.stages.verification import SCHEMA_MODAL


def run_figure_modes(modal_artefact: str | Path, n_planets: int, out: str | Path, params: Mapping[str, Any]) -> Path:
    """Mode-shape gallery of the ``n_planets`` model from a modal-table artefact."""
    ds = read_artefact(modal_artefact, schema=SCHEMA_MODAL)
    available = [int(n) for n in ds["n_planets"].values]
    if n_planets not in available:
        raise InputError(f"n_planets = {n_planets}: {modal_artefact} holds models for N = {available}")
    return mode_shape_gallery(ds, n_planets, out, dpi=int(params.get("dpi", 120)))
