"""The detection-study stages: records of the synthetic rig in jobs, then the summary.

Each (SNR, speed fluctuation) cell has one reference job, ``c{cell}-reference``: the FS-TAR models of
``n_reference`` healthy records and their witness energies. A record job is one cell and one group
(healthy, or a fault location), split into pieces of at most ``chunk_records`` records, each reading its
cell's reference, so that ``snakemake -c2`` (or a cluster) runs them side by side; a sweep
(``config/sweep.yaml``) is the same DAG with a larger grid and smaller pieces. Each record's seed is its own
SeedSequence (:meth:`StudyDesign.record_seed`): the values do not depend on the split. The summary gathers every
job into ``results/diagnosis/detection_study.nc``.

A notebook needs no Snakemake: :func:`run_study_in_memory` returns the same per-record table and summary.

The stages are :func:`run_study_reference`, :func:`run_study_job` and :func:`run_study_summary`;
:func:`cell_reference` and :func:`read_study_reference` make and read a cell's reference, and
:func:`summary_markdown` writes the summary's tables. Their ``stage_config`` is read through
:func:`~gearfault.stages.plan.design_from_config`: the ``detection_study`` section, ``measured.gearset`` and
``measured.carrier_speed_hz``, and that gear set under ``gearsets``. The planning names of
:mod:`gearfault.stages.plan` (``GROUPS``, ``design_from_config``, ``study_jobs``, ``study_references``,
``reference_of``) are re-exported here; ``log`` is the module's logger.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errors import ConfigError, InputError
from gearfault.diagnosis import CANDIDATES
from gearfault.diagnosis.study import (
    CLASSICAL_STATISTICS,
    FSTAR_STATISTICS,
    HealthyReference,
    StudyDesign,
    average_record,
    healthy_reference,
    record_statistics,
)
from gearfault.diagnosis.summary import StudyRecords, StudySummary, summarize_study
from gearfault.io.artefacts import config_sha256
from gearfault.io.codecs.diagnosis import (
    STUDY,
    STUDY_JOB,
    STUDY_REFERENCE,
    StudyArtefact,
    StudyCell,
    StudyJobArtefact,
    StudyReferenceArtefact,
)
from gearfault.rig import DynamicRigParameters, RigParameters, simulate_dynamic_recording, simulate_recording
from gearfault.stages._progress import progress_iter
from gearfault.stages.plan import (  # noqa: F401 (the planning functions are part of this stage's API)
    GROUPS,
    design_from_config,
    reference_of,
    study_jobs,
    study_references,
)

log = logging.getLogger(__name__)
_RIG_CONDITION = {"healthy": "healthy", "planet": "severe_pitting", "sun": "sun_fault", "ring": "ring_fault"}
_JOB = re.compile(r"^c(\d+)-(healthy|planet|sun|ring)-(\d+)$")
_REFERENCE = re.compile(r"^c(\d+)-reference$")


def _rig_params(design: StudyDesign, cell: int) -> RigParameters:
    snr, fluct = design.cells[cell]
    # one gearbox: its mesh phases are drawn once for the whole study
    phases = np.random.default_rng(np.random.SeedSequence([int(design.seed), 1_000_003])).uniform(0, 2 * np.pi, 3)
    return RigParameters(
        carrier_speed_hz=design.carrier_speed_hz,
        fs_hz=design.fs_hz,
        snr_db=float(snr),
        speed_fluctuation=float(fluct),
        mesh_phases_rad=tuple(float(p) for p in phases),
    )


def _averaged(design: StudyDesign, g: Any, cell: int, group: str, severity_index: int, replicate: int) -> Any:
    sev = design.severities[severity_index] if group not in ("healthy", "reference") else 0.0
    rng = np.random.default_rng(design.record_seed(cell, group, severity_index, replicate))
    if design.rig == "dynamic":
        snr, fluct = design.cells[cell]
        faulty = group not in ("healthy", "reference")
        rec = simulate_dynamic_recording(
            condition="severe_pitting" if faulty else "healthy",
            location=group if faulty else "planet",
            severity=sev if faulty else 1.0,
            duration_s=design.duration_s,
            rng=rng,
            gearset=g,
            params=DynamicRigParameters(
                carrier_speed_hz=design.carrier_speed_hz,
                fs_hz=design.fs_hz,
                snr_db=float(snr),
                speed_fluctuation=float(fluct),
            ),
        )
    else:
        rec = simulate_recording(
            condition=_RIG_CONDITION["healthy" if group == "reference" else group],
            severity=sev,
            duration_s=design.duration_s,
            rng=rng,
            gearset=g,
            params=_rig_params(design, cell),
        )
    sensor = rec.metadata["planet0_sensor_carrier_angle_rad"]
    return average_record(rec, gearset=g, design=design, sensor_angle_rad=sensor, name=f"{group} record")


def _run_records(
    design: StudyDesign,
    g: Any,
    cell: int,
    group: str,
    indices: Iterable[int],
    desc: str,
    ref: HealthyReference,
    progress: bool | None = None,
) -> StudyRecords:
    """The records ``indices`` of one cell and group, against the cell's reference."""
    idx = list(indices)
    results, severity, replicate = [], [], []
    # progress=None: a bar on a terminal, log lines in a job's log; False: silent
    for i in progress_iter(idx, desc, "record", enabled=False if progress is False else None):
        si, rep = (0, i) if group == "healthy" else divmod(i, design.seeds_per_cell)
        results.append(record_statistics(_averaged(design, g, cell, group, si, rep), ref, gearset=g, design=design))
        severity.append(0.0 if group == "healthy" else float(design.severities[si]))
        replicate.append(rep)
    return StudyRecords.of(
        results, group=[group] * len(idx), severity=severity, replicate=replicate, cell=[cell] * len(idx)
    )


def cell_reference(design: StudyDesign, g: Any, cell: int) -> HealthyReference:
    """The healthy reference of one cell: the mean model of ``n_reference`` healthy records.

    Parameters
    ----------
    design : StudyDesign
        The study (its ``n_reference``, seeds and processing).
    g : PlanetaryGearSet
        The gear set the rig simulates.
    cell : int
        Index of the cell in ``design.cells``.

    Returns
    -------
    HealthyReference
        The cell's mean FS-TAR model, residual variance and witness energies.
    """
    refs = [_averaged(design, g, cell, "reference", 0, r) for r in range(design.n_reference)]
    return healthy_reference(refs, gearset=g, design=design)


def _cell(design: StudyDesign, cell: int, job: str, ref: HealthyReference) -> StudyCell:
    snr, fluct = design.cells[cell]
    return StudyCell(job, float(snr), float(fluct), ref.structure)


def run_study_reference(stage_config: Mapping[str, Any], job: str, out: str | Path) -> Path:
    """The healthy reference of one cell (``c{cell}-reference``).

    Parameters
    ----------
    stage_config : mapping
        The config, as for every study stage (module docstring); the artefact records its sha256, which the record
        jobs check.
    job : str
        The reference job's name, ``c{cell}-reference``.
    out : str or Path
        The reference artefact to write (``results/diagnosis/study/{job}.nc``).

    Returns
    -------
    Path
        The reference artefact's path.

    Raises
    ------
    ConfigError
        If the config is invalid or ``job`` is not one of its reference jobs.
    """
    design, g, _chunk = design_from_config(stage_config)
    mt = _REFERENCE.match(job)
    names = study_references(design)
    if not mt or job not in names:
        raise ConfigError(f"study reference {job!r} is not one of this config's {len(names)} ({', '.join(names)})")
    cell = int(mt.group(1))
    ref = cell_reference(design, g, cell)
    record = StudyReferenceArtefact(_cell(design, cell, job, ref), ref, design.n_reference)
    return STUDY_REFERENCE.write(record, out, config=stage_config)


def read_study_reference(path: str | Path, stage_config: Mapping[str, Any], job: str) -> HealthyReference:
    """A cell's reference artefact, checked to belong to this config and to the record job's cell.

    Parameters
    ----------
    path : str or Path
        The reference artefact (``c{cell}-reference.nc``).
    stage_config : mapping
        The record job's config; its canonical sha256 must equal the one the reference was written with.
    job : str
        The record job that reads it, ``c{cell}-{group}-{piece}``.

    Returns
    -------
    HealthyReference
        The reference stored in the artefact.

    Raises
    ------
    InputError
        If the artefact is another cell's reference, or was written for another config.
    """
    r = STUDY_REFERENCE.read(path)
    want = reference_of(job)
    if r.cell.job != want:
        raise InputError(f"{path}: the reference of {r.cell.job!r}, but job {job!r} needs {want!r}")
    if r.config_sha256 != config_sha256(stage_config):
        raise InputError(
            f"{path}: written for another detection_study config (config_sha256 differs); rerun its reference job"
        )
    return r.reference


def run_study_job(stage_config: Mapping[str, Any], job: str, reference: str | Path, out: str | Path) -> Path:
    """The records of one job (``c{cell}-{group}-{piece}``) against the cell's reference artefact.

    Piece p of a group holds its records p x ``chunk_records`` up to (p + 1) x ``chunk_records``.

    Parameters
    ----------
    stage_config : mapping
        The study config (read as the module docstring says); it must be the reference's.
    job : str
        The job's name, one of :func:`~gearfault.stages.plan.study_jobs`.
    reference : str or Path
        The artefact of the job's cell reference (:func:`run_study_reference`).
    out : str or Path
        The job artefact to write (``results/diagnosis/study/{job}.nc``).

    Returns
    -------
    Path
        The job artefact written.

    Raises
    ------
    ConfigError
        If the config is invalid or ``job`` is not one of its jobs.
    InputError
        If ``reference`` is not this job's cell reference for this config (:func:`read_study_reference`).
    """
    design, g, chunk = design_from_config(stage_config)
    mt = _JOB.match(job)
    if not mt or job not in study_jobs(design, chunk):
        raise ConfigError(
            f"study job {job!r} is not one of this config's {len(study_jobs(design, chunk))} jobs "
            f"(c<cell>-<group>-<piece>, e.g. {study_jobs(design, chunk)[0]})"
        )
    cell, group, piece = int(mt.group(1)), mt.group(2), int(mt.group(3))
    n = design.group_size(group)
    ref = read_study_reference(reference, stage_config, job)
    rows = _run_records(design, g, cell, group, range(piece * chunk, min(n, (piece + 1) * chunk)), f"study {job}", ref)
    return STUDY_JOB.write(StudyJobArtefact(_cell(design, cell, job, ref), rows), out, config=stage_config)


def run_study_in_memory(
    design: StudyDesign, gearset: Any, *, progress: bool = True
) -> tuple[StudyRecords, StudySummary]:
    """The whole study in one process (a notebook's entry point): the per-record table and its summary.

    Parameters
    ----------
    design : StudyDesign
        The study to run.
    gearset : PlanetaryGearSet
        The gear set the rig simulates.
    progress : bool
        True: a progress bar per cell and group, on a terminal only; False: none.

    Returns
    -------
    records : StudyRecords
        One entry per record, every cell and group.
    summary : StudySummary
        The detection quality over the study, as :func:`run_study_summary` computes it.
    """
    parts = []
    for ci in range(len(design.cells)):
        ref = cell_reference(design, gearset, ci)
        for group in ("healthy", *design.locations):
            n = design.group_size(group)
            parts.append(_run_records(design, gearset, ci, group, range(n), f"cell {ci} {group}", ref, progress))
    records = StudyRecords.concatenate(parts)
    return records, _summary(records, design)


def _summary(records: StudyRecords, design: StudyDesign) -> StudySummary:
    return summarize_study(
        records.statistics,
        group=list(records.group),
        severity=records.severity,
        cell=records.cell,
        localized=list(records.localized),
        design=design,
        witnesses=records.witnesses,
        rng=np.random.default_rng(np.random.SeedSequence([int(design.seed), 2_000_003])),
    )


def run_study_summary(
    stage_config: Mapping[str, Any],
    jobs: list[str | Path],
    out: str | Path,
    markdown: str | Path,
    compare: str | Path | None = None,
) -> Path:
    """Gather the jobs, compute the detection quality, write the artefact and the markdown summary.

    Parameters
    ----------
    stage_config : mapping
        The study config (module docstring), with the summary's keys (``n_bootstrap``, ``detector``, the goal
        severities).
    jobs : list of str or Path
        Every job artefact of this config, each exactly once.
    out : str or Path
        The study artefact to write (``results/diagnosis/detection_study.nc``).
    markdown : str or Path
        The summary as markdown (:func:`summary_markdown`).
    compare : str or Path, optional
        Another study's artefact (the same study on the other synthetic rig), whose headline results the markdown
        sets beside this study's (:func:`side_by_side_markdown`).

    Returns
    -------
    Path
        ``out``, the study artefact.

    Raises
    ------
    ConfigError
        If the config is invalid.
    InputError
        If the jobs given are not exactly the config's jobs (some missing, or extra ones).
    """
    design, _g, chunk = design_from_config(stage_config)
    expected = set(study_jobs(design, chunk))
    parts = [STUDY_JOB.read(p) for p in jobs]
    got = [p.cell.job for p in parts]
    if sorted(got) != sorted(expected):
        missing = sorted(expected - set(got))[:5]
        raise InputError(
            f"the study's job artefacts do not match the config: missing {missing}, extra "
            f"{sorted(set(got) - expected)[:5]}; rerun the study jobs for this config"
        )
    records = StudyRecords.concatenate([p.records for p in parts])
    summary = _summary(records, design)
    study = StudyArtefact(
        records=records,
        summary=summary,
        pfa=design.pfa,
        fstar_statistics=FSTAR_STATISTICS,
        classical_statistics=CLASSICAL_STATISTICS,
        averaged_signal="carrier TSA over the planet-fault hunting period (see gearfault.diagnosis.study)",
        reference_models="; ".join(sorted({p.cell.reference_model for p in parts})),
    )
    path = STUDY.write(study, out, config=stage_config)
    lines = summary_markdown(summary, design, int(records.group.size))
    if compare is not None:
        other = STUDY.read(compare)
        lines += side_by_side_markdown(study, design.rig, other, _rig_of(compare))
    write_text_atomic(markdown, lines)
    return path


def _rig_of(path: str | Path) -> str:
    parts = Path(path).as_posix().split("/comparison/", 1)
    return parts[1].split("/", 1)[0] if len(parts) == 2 else "other"


def side_by_side_markdown(main: StudyArtefact, main_rig: str, other: StudyArtefact, other_rig: str) -> list[str]:
    """The two studies' headline results in one table: per location, the detection statistic's AUC and the
    localisation accuracy at each study's severities, and the detection rate at its PFA.

    Parameters
    ----------
    main : StudyArtefact
        This study.
    main_rig : str
        Its rig ("analytic" or "dynamic").
    other : StudyArtefact
        The comparison study.
    other_rig : str
        Its rig.

    Returns
    -------
    list of str
        Markdown lines: a heading, a note on what the severities mean on each rig, and the table.
    """
    lines = [
        "",
        f"## Side by side: the {main_rig} rig (above) and the {other_rig} rig",
        "",
        "The same chain on both rigs' records. Severities differ in meaning: on the analytic rig an impact amplitude "
        "relative to the first mesh harmonic; on the dynamic rig a multiple of the severe pitting (7 mm of the face "
        "width out of contact over 1.5 mm of the profile) on the faulty member's tooth. The comparison study's "
        "grid is smaller (its records cost about 10 times more).",
        "",
        "| rig | records | location | severity | AUC (fstar_distance_peak, worst cell) | detection rate at PFA | "
        "localisation accuracy |",
        "|---|---|---|---|---|---|---|",
    ]
    for rig, st in ((main_rig, main), (other_rig, other)):
        s = st.summary
        n = int(st.records.group.size)
        stat = list(s.statistics).index("fstar_distance_peak") if "fstar_distance_peak" in s.statistics else 0
        for li, loc in enumerate(s.locations):
            for si, sev in enumerate(s.severities):
                auc = float(np.nanmin(s.auc[stat, :, li, si]))
                rate = float(np.nanmean(s.detection_rate[stat, :, li, si]))
                acc = float(s.accuracy[si, li])
                lines.append(f"| {rig} | {n} | {loc} | {sev:g} | {auc:.3f} | {rate:.2f} | {acc:.2f} |")
    return lines


def _cell_label(c: tuple[float, float]) -> str:
    return f"{c[0]:g} dB, ±{100 * c[1]:g} %"


def summary_markdown(s: StudySummary, design: StudyDesign, n_records: int) -> list[str]:
    """The study's tables: AUC, detection rate at the PFA, accuracy, confusion, goals.

    Per fault location, each statistic's AUC at each severity in its worst cell with that cell's 95 % bootstrap
    interval, and its lowest monotonicity over cells; the detection rate at the PFA as the mean over cells; the
    localisation accuracy and confusion matrices per severity; and whether the study's goals are met.

    Parameters
    ----------
    s : StudySummary
        The summary to tabulate.
    design : StudyDesign
        The study's design (cells, record counts, PFA, goal severities).
    n_records : int
        Number of records the summary covers, for the heading.

    Returns
    -------
    list of str
        The markdown lines.
    """
    sev = [f"{v:g}" for v in s.severities]
    lines = [
        f"# Detection study ({design.rig} synthetic rig, not measurements)",
        "",
        f"{n_records} records of the {design.rig} rig: {len(s.cells)} cells (SNR, speed fluctuation) = "
        f"{', '.join(_cell_label(c) for c in s.cells)}; {design.n_healthy} healthy records per cell; "
        f"{design.seeds_per_cell} seeds per location, severity and cell. Thresholds at PFA = {design.pfa:g} "
        "from each cell's healthy population.",
        "",
    ]
    for li, loc in enumerate(s.locations):
        lines += [
            f"## {loc.capitalize()} faults: AUC [95 % bootstrap interval], worst cell",
            "",
            "| statistic | " + " | ".join(f"severity {v}" for v in sev) + " | monotonicity |",
            "|---|" + "---|" * (len(sev) + 1),
        ]
        for si, name in enumerate(s.statistics):
            cells = []
            for ki in range(len(sev)):
                col = s.auc[si, :, li, ki]
                if np.all(np.isnan(col)):
                    cells.append("–")
                    continue
                w = int(np.nanargmin(col))
                cells.append(f"{col[w]:.3f} [{s.auc_low[si, w, li, ki]:.2f}, {s.auc_high[si, w, li, ki]:.2f}]")
            mono = float(np.nanmin(s.monotonicity[si, :, li]))
            lines.append(f"| {name} | " + " | ".join(cells) + f" | {mono:+.2f} |")
        lines.append("")
    lines += [
        f"## Detection rate at PFA = {design.pfa:g} (mean over cells)",
        "",
        "| statistic | " + " | ".join(f"{loc} {v}" for loc in s.locations for v in sev) + " |",
        "|---|" + "---|" * (len(s.locations) * len(sev)),
    ]
    for si, name in enumerate(s.statistics):
        vals = [np.nanmean(s.detection_rate[si, :, li, ki]) for li in range(len(s.locations)) for ki in range(len(sev))]
        lines.append(f"| {name} | " + " | ".join(f"{v:.2f}" for v in vals) + " |")
    lines += [
        "",
        f"## Localisation accuracy (detection by `{s.detector}` at its threshold; not detected counts as wrong; "
        "placed, where a witness lies further beyond the cell's healthy null than healthy records reach at the PFA, by "
        "the one of those that rose most over its healthy median, else by the chain)",
        "",
        "| severity | " + " | ".join(s.locations) + " |",
        "|---|" + "---|" * len(s.locations),
    ]
    for ki, v in enumerate(sev):
        lines.append(f"| {v} | " + " | ".join(f"{100 * a:.1f} %" for a in s.accuracy[ki]) + " |")
    lines += ["", "## Confusion matrices (rows: truth, columns: localised)", ""]
    for ki, v in enumerate(sev):
        lines += [f"Severity {v}:", "", "| truth \\ localised | " + " | ".join(CANDIDATES) + " |"]
        lines.append("|---|" + "---|" * len(CANDIDATES))
        for ti, t in enumerate(CANDIDATES):
            lines.append(f"| {t} | " + " | ".join(str(int(c)) for c in s.confusion[ki, ti]) + " |")
        lines.append("")
    gl = s.goals
    lines += ["## Goals", ""]
    for stat in ("fstar_distance_peak", "fstar_distance_mean"):
        key = f"auc_{stat}_from_moderate"
        if f"{key}_min" in gl:
            lines.append(
                f"- `{stat}` AUC >= 0.95 from severity {design.moderate_severity:g} (worst cell and location): "
                f"{float(gl[f'{key}_min']):.3f} — {'met' if gl[f'{key}_met'] else 'missed'}"
            )
    lines.append(
        f"- Localisation >= 95 % from severity {design.severe_severity:g}: worst "
        f"{100 * float(gl['accuracy_from_severe_min']):.1f} % — {'met' if gl['accuracy_from_severe_met'] else 'missed'}"
    )
    per_loc = "; ".join(
        f"{loc}: {gl[f'lowest_severity_{loc}_best_fstar']} against {gl[f'lowest_severity_{loc}_best_classical']}"
        for loc in s.locations
        if f"lowest_severity_{loc}_best_fstar" in gl
    )
    lines += [
        f"- An FS-TAR statistic beats every classical indicator at severity {sev[0]} (worst-cell AUC, per location; "
        f"{per_loc}) — {'met' if gl['fstar_beats_classical_at_lowest_met'] else 'missed'}",
        "",
    ]
    return lines
