"""What the workflow needs to plan the DAG without importing a stage's science.

Snakemake parses the Snakefile for every run and, on a cluster, twice more for every job; this module gives it a
detection study's job names with numpy and the config schema only (measured: ~1.5 s less per parse than importing the
stages). The artefact schema versions come from :mod:`gearfault.io.schemas`, which holds strings only.
:data:`GROUPS` names every record group a job can have: ``healthy`` and the three fault locations.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from gearfault.core.errors import ConfigError, InputError
from gearfault.diagnosis.design import StudyDesign
from gearfault.io.config import validate_config
from gearfault.io.models import named_gearset

#: The study's record groups (a job is ``c{cell}-{group}-{piece}``).
GROUPS = ("healthy", "planet", "sun", "ring")


def design_from_config(stage_config: Mapping[str, Any]) -> tuple[StudyDesign, Any, int]:
    """The study design, the gear set and the records per job, from a validated config.

    Parameters
    ----------
    stage_config : mapping
        The config (validated here, defaults filled in). It reads ``detection_study`` (every key but
        ``enabled``, ``compare`` and ``chunk_records`` goes to the design; ``chunk_records`` sets the job size),
        ``measured.carrier_speed_hz`` and ``measured.gearset``, and that gear set under ``gearsets``.

    Returns
    -------
    design : StudyDesign
        The study's grid and processing.
    gearset : PlanetaryGearSet
        The measured gear set the rig simulates.
    chunk_records : int
        Records per job at the most (``detection_study.chunk_records``).

    Raises
    ------
    ConfigError
        If the config is invalid, names an undefined gear set, or the design refuses a ``detection_study`` value
        (the message names the section).
    """
    cfg = validate_config(stage_config, source="stage parameters")
    s, m = cfg["detection_study"], cfg["measured"]
    g = named_gearset(cfg, "measured.gearset", m["gearset"], source="stage parameters")
    keys = {k: v for k, v in s.items() if k not in ("enabled", "chunk_records", "compare")}
    for key in ("locations", "severities", "snr_db", "speed_fluctuation"):
        keys[key] = tuple(keys[key])
    try:
        design = StudyDesign(carrier_speed_hz=float(m["carrier_speed_hz"]), **keys)
    except InputError as exc:
        raise ConfigError(f"config section 'detection_study': {exc}") from None
    return design, g, int(s["chunk_records"])


def study_jobs(design: StudyDesign, chunk_records: int) -> list[str]:
    """Job names ``c{cell}-{group}-{piece}`` covering every record once.

    For every cell and group (``healthy``, then each fault location), ceil(group size / ``chunk_records``)
    pieces.

    Parameters
    ----------
    design : StudyDesign
        The study.
    chunk_records : int
        Largest number of records in one job.

    Returns
    -------
    list of str
        The job names, cell by cell (``c0-healthy-0``, ``c0-healthy-1``, ..., ``c0-planet-0``, ...).
    """
    jobs = []
    for ci in range(len(design.cells)):
        for group in ("healthy", *design.locations):
            n = design.group_size(group)
            jobs += [f"c{ci}-{group}-{p}" for p in range(-(-n // chunk_records))]
    return jobs


def study_references(design: StudyDesign) -> list[str]:
    """Reference job names ``c{cell}-reference``, one per (SNR, fluctuation) cell.

    Parameters
    ----------
    design : StudyDesign
        The study whose cells are named.

    Returns
    -------
    list of str
        ``["c0-reference", "c1-reference", ...]``.
    """
    return [f"c{ci}-reference" for ci in range(len(design.cells))]


def reference_of(job: str) -> str:
    """The reference job a record job reads (``c3-sun-1`` -> ``c3-reference``).

    Parameters
    ----------
    job : str
        A record job's name; only its cell prefix (up to the first ``-``) is used, unchecked.

    Returns
    -------
    str
        The name of its cell's reference job.
    """
    return f"{job.split('-', 1)[0]}-reference"
