"""The detection-study stages: records of the synthetic rig in jobs, then the summary.

Each (SNR, speed fluctuation) cell has one reference job, ``c{cell}-reference``: the FS-TAR models of
``n_reference`` healthy records and their witness energies. A record job is one cell and one group
(healthy, or a fault location), split into pieces of at most ``chunk_records`` records, each reading its
cell's reference, so that ``snakemake -c2`` (or a cluster) runs them side by side; a sweep
(``config/sweep.yaml``) is the same DAG with a larger grid and smaller pieces. Each record's seed is its own SeedSequence (:meth:`StudyDesign.record_seed`): the values do not
depend on the split. The summary gathers every job into ``results/diagnosis/detection_study.nc``.

A notebook needs no Snakemake: :func:`run_study_in_memory` returns the same per-record table and summary.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from tqdm import tqdm

from gearfault.core.atomic import write_text_atomic
from gearfault.core.errors import ConfigError, InputError
from gearfault.diagnosis import CANDIDATES, WitnessEnergies
from gearfault.diagnosis.study import (
    CLASSICAL_STATISTICS,
    FSTAR_STATISTICS,
    STATISTICS,
    HealthyReference,
    StudyDesign,
    StudySummary,
    average_record,
    healthy_reference,
    record_statistics,
    summarize_study,
)
from gearfault.io.artefacts import config_sha256, read_artefact, write_artefact
from gearfault.io.schemas import SCHEMA_STUDY, SCHEMA_STUDY_JOB, SCHEMA_STUDY_REFERENCE
from gearfault.rig import RigParameters, simulate_recording
from gearfault.stages.plan import (  # noqa: F401 (the planning functions are part of this stage's API)
    GROUPS,
    _group_size,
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
    rec = simulate_recording(
        condition=_RIG_CONDITION["healthy" if group == "reference" else group],
        severity=sev,
        duration_s=design.duration_s,
        rng=np.random.default_rng(design.record_seed(cell, group, severity_index, replicate)),
        gearset=g,
        params=_rig_params(design, cell),
    )
    sensor = rec.metadata["planet0_sensor_carrier_angle_rad"]
    return average_record(rec, gearset=g, design=design, sensor_angle_rad=sensor, name=f"{group} record")


@dataclass(frozen=True)
class _Rows:
    group: list[str]
    severity: list[float]
    replicate: list[int]
    cell: list[int]
    stats: dict[str, list[float]]
    localized: list[str]
    confidence: list[float]
    decided_by: list[str]
    witnesses: dict[str, list[float]]


def _empty_rows() -> _Rows:
    return _Rows([], [], [], [], {k: [] for k in STATISTICS}, [], [], [], {k: [] for k in ("planet", "sun", "ring")})


def _run_records(
    design: StudyDesign,
    g: Any,
    cell: int,
    group: str,
    indices: Iterable[int],
    desc: str,
    rows: _Rows,
    ref: HealthyReference,
    progress: bool | None = None,
) -> None:
    """Append the records ``indices`` of one cell and group, against the cell's reference."""
    idx = list(indices)
    # progress=None: a bar on a terminal, quiet in CI logs (tqdm's disable=None)
    for i in tqdm(idx, desc=desc, unit="record", leave=False, disable=True if progress is False else None):
        if group == "healthy":
            si, rep = 0, i
        else:
            si, rep = divmod(i, design.seeds_per_cell)
        res = record_statistics(_averaged(design, g, cell, group, si, rep), ref, gearset=g, design=design)
        rows.group.append(group)
        rows.severity.append(0.0 if group == "healthy" else float(design.severities[si]))
        rows.replicate.append(rep)
        rows.cell.append(cell)
        for k in STATISTICS:
            rows.stats[k].append(res.statistics[k])
        rows.localized.append(res.localized)
        rows.confidence.append(res.confidence)
        rows.decided_by.append(res.decided_by)
        for k in rows.witnesses:
            rows.witnesses[k].append(res.witnesses[k])


def cell_reference(design: StudyDesign, g: Any, cell: int) -> HealthyReference:
    """The healthy reference of one cell: the mean model of ``n_reference`` healthy records."""
    refs = [_averaged(design, g, cell, "reference", 0, r) for r in range(design.n_reference)]
    return healthy_reference(refs, gearset=g, design=design)


def _reference_dataset(ref: HealthyReference) -> xr.Dataset:
    na, n = ref.a.shape
    w = ref.witnesses
    return xr.Dataset(
        {
            "a": (("lag", "tau"), ref.a, {"units": "1", "long_name": "mean AR coefficient trajectories a_i[tau]"}),
            "residual": ("tau", ref.residual, {"units": "1", "long_name": "residual signal of the first record"}),
            "planet_residual_energy": ("planet", np.asarray(w.planet_residual_energy, dtype=float), {"units": "1"}),
            "sun_residual_energy": ((), float(w.sun_residual_energy), {"units": "1"}),
            "one_rev_difference_energy": ((), float(w.one_rev_difference_energy), {"units": "1"}),
            "residual_variance": ((), float(ref.residual_variance), {"units": "1"}),
        },
        coords={
            "lag": ("lag", np.arange(1, na + 1, dtype=np.int32), {"units": "1"}),
            "tau": ("tau", np.arange(n, dtype=np.int32), {"units": "1", "long_name": "sample of the average"}),
            "planet": ("planet", np.arange(len(w.planet_residual_energy), dtype=np.int32), {"units": "1"}),
        },
    )


def _reference_from_dataset(ds: xr.Dataset) -> HealthyReference:
    return HealthyReference(
        a=np.asarray(ds["a"].values, dtype=float),
        residual_variance=float(ds["residual_variance"].values),
        witnesses=WitnessEnergies(
            planet_residual_energy=np.asarray(ds["planet_residual_energy"].values, dtype=float),
            sun_residual_energy=float(ds["sun_residual_energy"].values),
            one_rev_difference_energy=float(ds["one_rev_difference_energy"].values),
        ),
        residual=np.asarray(ds["residual"].values, dtype=float),
        structure=str(ds.attrs["reference_model"]),
    )


def run_study_reference(stage_config: Mapping[str, Any], job: str, out: str | Path) -> Path:
    """The healthy reference of one cell (``c{cell}-reference``)."""
    design, g, _chunk = design_from_config(stage_config)
    mt = _REFERENCE.match(job)
    names = study_references(design)
    if not mt or job not in names:
        raise ConfigError(f"study reference {job!r} is not one of this config's {len(names)} ({', '.join(names)})")
    cell = int(mt.group(1))
    ref = cell_reference(design, g, cell)
    return write_artefact(
        _reference_dataset(ref),
        out,
        schema=SCHEMA_STUDY_REFERENCE,
        config=stage_config,
        title=f"Detection-study healthy reference, cell {cell}",
        extra_attrs=_job_attrs(design, cell, job, ref, n_reference=design.n_reference),
    )


def _job_attrs(design: StudyDesign, cell: int, job: str, ref: HealthyReference, **more: Any) -> dict[str, Any]:
    """The attributes a reference or record-job artefact shares: synthetic, its job and cell, the reference model."""
    snr, fluct = design.cells[cell]
    attrs = {"synthetic": 1, "job": job, "snr_db": float(snr), "speed_fluctuation": float(fluct), **more}
    return {**attrs, "reference_model": ref.structure}


def read_study_reference(path: str | Path, stage_config: Mapping[str, Any], job: str) -> HealthyReference:
    """A cell's reference artefact, checked to belong to this config and to the record job's cell."""
    ds = read_artefact(path, schema=SCHEMA_STUDY_REFERENCE)
    want = reference_of(job)
    if ds.attrs.get("job") != want:
        raise InputError(f"{path}: the reference of {ds.attrs.get('job')!r}, but job {job!r} needs {want!r}")
    if ds.attrs.get("config_sha256") != config_sha256(stage_config):
        raise InputError(
            f"{path}: written for another detection_study config (config_sha256 differs); rerun its reference job"
        )
    return _reference_from_dataset(ds)


def _rows_dataset(rows: _Rows) -> xr.Dataset:
    n = len(rows.group)
    data: dict[str, Any] = {
        "group": ("record", np.array(rows.group, dtype=str), {"units": "1", "long_name": "healthy or fault location"}),
        "severity": ("record", np.array(rows.severity), {"units": "1", "long_name": "impact / first mesh harmonic"}),
        "replicate": ("record", np.array(rows.replicate, dtype=np.int32), {"units": "1"}),
        "cell": ("record", np.array(rows.cell, dtype=np.int32), {"units": "1", "long_name": "(SNR, fluctuation) cell"}),
        "localized": (
            "record",
            np.array(rows.localized, dtype=str),
            {"units": "1", "long_name": "component localised if detected"},
        ),
        "confidence": ("record", np.array(rows.confidence), {"units": "1"}),
        "decided_by": ("record", np.array(rows.decided_by, dtype=str), {"units": "1"}),
    }
    for k in STATISTICS:
        data[k] = ("record", np.array(rows.stats[k]), {"units": "1", "long_name": k.replace("_", " ")})
    for k, v in rows.witnesses.items():
        data[f"witness_{k}"] = ("record", np.array(v), {"units": "1", "long_name": f"{k} witness ratio"})
    return xr.Dataset(data, coords={"record": ("record", np.arange(n, dtype=np.int32), {"units": "1"})})


def run_study_job(stage_config: Mapping[str, Any], job: str, reference: str | Path, out: str | Path) -> Path:
    """The records of one job (``c{cell}-{group}-{piece}``) against the cell's reference artefact."""
    design, g, chunk = design_from_config(stage_config)
    mt = _JOB.match(job)
    if not mt or job not in study_jobs(design, chunk):
        raise ConfigError(
            f"study job {job!r} is not one of this config's {len(study_jobs(design, chunk))} jobs "
            f"(c<cell>-<group>-<piece>, e.g. {study_jobs(design, chunk)[0]})"
        )
    cell, group, piece = int(mt.group(1)), mt.group(2), int(mt.group(3))
    n = _group_size(design, group)
    ref = read_study_reference(reference, stage_config, job)
    rows = _empty_rows()
    _run_records(design, g, cell, group, range(piece * chunk, min(n, (piece + 1) * chunk)), f"study {job}", rows, ref)
    return write_artefact(
        _rows_dataset(rows),
        out,
        schema=SCHEMA_STUDY_JOB,
        config=stage_config,
        title=f"Detection-study records, {job}",
        extra_attrs=_job_attrs(design, cell, job, ref),
    )


def run_study_in_memory(design: StudyDesign, gearset: Any, *, progress: bool = True) -> tuple[xr.Dataset, StudySummary]:
    """The whole study in one process (a notebook's entry point): the per-record table and its summary."""
    rows = _empty_rows()
    for ci in range(len(design.cells)):
        ref = cell_reference(design, gearset, ci)
        for group in ("healthy", *design.locations):
            n = _group_size(design, group)
            _run_records(design, gearset, ci, group, range(n), f"cell {ci} {group}", rows, ref, progress)
    ds = _rows_dataset(rows)
    return ds, _summary(ds, design)


def _summary(ds: xr.Dataset, design: StudyDesign) -> StudySummary:
    return summarize_study(
        {k: ds[k].values for k in STATISTICS},
        group=list(ds["group"].values),
        severity=ds["severity"].values,
        cell=ds["cell"].values,
        localized=list(ds["localized"].values),
        design=design,
        rng=np.random.default_rng(np.random.SeedSequence([int(design.seed), 2_000_003])),
    )


def _summary_dataset(records: xr.Dataset, s: StudySummary) -> xr.Dataset:
    cells = np.arange(len(s.cells), dtype=np.int32)
    out = records.copy()
    out = out.assign_coords(
        statistic=("statistic", np.array(s.statistics, dtype=str), {"units": "1"}),
        cell_index=("cell_index", cells, {"units": "1"}),
        location=("location", np.array(s.locations, dtype=str), {"units": "1"}),
        severity_level=("severity_level", np.array(s.severities), {"units": "1", "long_name": "severity"}),
        truth=("truth", np.array(CANDIDATES, dtype=str), {"units": "1"}),
        predicted=("predicted", np.array(CANDIDATES, dtype=str), {"units": "1"}),
    )
    dims4c = ("statistic", "cell_index", "location", "severity_level")
    out["auc"] = (dims4c, s.auc, {"units": "1", "long_name": "area under the ROC curve (Mann-Whitney)"})
    out["auc_low"] = (dims4c, s.auc_low, {"units": "1", "long_name": "95 % percentile-bootstrap lower bound"})
    out["auc_high"] = (dims4c, s.auc_high, {"units": "1", "long_name": "95 % percentile-bootstrap upper bound"})
    out["detection_rate"] = (dims4c, s.detection_rate, {"units": "1", "long_name": "detection rate at the PFA"})
    out["threshold"] = (("statistic", "cell_index"), s.threshold, {"units": "1", "long_name": "threshold at the PFA"})
    out["false_alarm_rate"] = (
        ("statistic", "cell_index"),
        s.false_alarm_rate,
        {"units": "1", "long_name": "healthy records above the threshold"},
    )
    out["monotonicity"] = (
        ("statistic", "cell_index", "location"),
        s.monotonicity,
        {"units": "1", "long_name": "Spearman correlation with severity (healthy = 0)"},
    )
    out["confusion"] = (
        ("severity_level", "truth", "predicted"),
        s.confusion.astype(np.int32),
        {"units": "1", "long_name": "localisation counts (healthy population in the none row)"},
    )
    out["accuracy"] = (
        ("severity_level", "location"),
        s.accuracy,
        {"units": "1", "long_name": "share of faulty records localised to their component"},
    )
    out["record"].attrs.update(units="1", long_name="record of the study")
    out["cell_snr_db"] = ("cell_index", np.array([c[0] for c in s.cells]), {"units": "dB"})
    out["cell_speed_fluctuation"] = ("cell_index", np.array([c[1] for c in s.cells]), {"units": "1"})
    return out


def run_study_summary(
    stage_config: Mapping[str, Any], jobs: list[str | Path], out: str | Path, markdown: str | Path
) -> Path:
    """Gather the jobs, compute the detection quality, write the artefact and the markdown summary."""
    design, _g, chunk = design_from_config(stage_config)
    expected = set(study_jobs(design, chunk))
    parts = [read_artefact(p, schema=SCHEMA_STUDY_JOB) for p in jobs]
    got = [str(p.attrs["job"]) for p in parts]
    if sorted(got) != sorted(expected):
        missing = sorted(expected - set(got))[:5]
        raise InputError(
            f"the study's job artefacts do not match the config: missing {missing}, extra "
            f"{sorted(set(got) - expected)[:5]}; rerun the study jobs for this config"
        )
    records = xr.concat(parts, dim="record", data_vars="all", coords="minimal", compat="override", join="override")
    records = records.assign_coords(record=("record", np.arange(records.sizes["record"], dtype=np.int32)))
    records.attrs = {}
    summary = _summary(records, design)
    ds = _summary_dataset(records, summary)
    attrs: dict[str, Any] = {
        "synthetic": 1,
        "n_records": int(records.sizes["record"]),
        "pfa": design.pfa,
        "detector": summary.detector,
        "fstar_statistics": " ".join(FSTAR_STATISTICS),
        "classical_statistics": " ".join(CLASSICAL_STATISTICS),
        "averaged_signal": "carrier TSA over the planet-fault hunting period (see gearfault.diagnosis.study)",
        "reference_models": "; ".join(sorted({str(p.attrs["reference_model"]) for p in parts})),
        **{f"goal_{k}": v for k, v in summary.goals.items()},
    }
    path = write_artefact(
        ds,
        out,
        schema=SCHEMA_STUDY,
        config=stage_config,
        title="Detection study on the synthetic rig",
        extra_attrs=attrs,
    )
    write_text_atomic(markdown, summary_markdown(summary, design, int(records.sizes["record"])))
    return path


def _cell_label(c: tuple[float, float]) -> str:
    return f"{c[0]:g} dB, ±{100 * c[1]:g} %"


def summary_markdown(s: StudySummary, design: StudyDesign, n_records: int) -> list[str]:
    """The study's tables: AUC (pooled over cells), detection rate at the PFA, accuracy, confusion, goals."""
    sev = [f"{v:g}" for v in s.severities]
    lines = [
        "# Detection study (synthetic rig, not measurements)",
        "",
        f"{n_records} records: {len(s.cells)} cells (SNR, speed fluctuation) = "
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
        f"## Localisation accuracy (detection by `{s.detector}` at its threshold; not detected counts as wrong)",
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
