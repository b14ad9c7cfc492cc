"""Codecs of the diagnosis artefacts: the AR(infinity) distance with its localisation evidence, the localisation
table, and the detection study's healthy references, record jobs and summary."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.typing import FloatArray
from gearfault.diagnosis.localization import CANDIDATES, WITNESSES, LocalizationEvidence, WitnessEnergies
from gearfault.diagnosis.study import HealthyReference, StudyRecords, StudySummary
from gearfault.io.codecs._codec import Codec, Layout, Provenance, Var, attrs, strings, var
from gearfault.io.schemas import (
    SCHEMA_DISTANCE,
    SCHEMA_LOCALIZATION,
    SCHEMA_STUDY,
    SCHEMA_STUDY_JOB,
    SCHEMA_STUDY_REFERENCE,
)

__all__ = [
    "DISTANCE",
    "LOCALIZATION",
    "SCHEMA_DISTANCE",
    "SCHEMA_LOCALIZATION",
    "SCHEMA_STUDY",
    "SCHEMA_STUDY_JOB",
    "SCHEMA_STUDY_REFERENCE",
    "STUDY",
    "STUDY_JOB",
    "STUDY_REFERENCE",
    "DistanceArtefact",
    "LocalizationArtefact",
    "StudyArtefact",
    "StudyJobArtefact",
    "StudyReferenceArtefact",
]

#: How the artefacts name each witness (:data:`gearfault.diagnosis.localization.WITNESSES`).
WITNESS_ATTRS = {
    "planet": "planet_separation_contrast",
    "sun": "sun_separation_ratio",
    "ring": "synchronous_difference_ratio",
}


# ------------------------------------------------------------------------------------------------ distance
@dataclass(frozen=True)
class DistanceArtefact:
    """The AR(infinity) distance of one condition's models from the reference's (thesis Fig 7.3), and the evidence
    the localisation reads.

    Attributes
    ----------
    condition, reference_condition : str
    synthetic : bool
    tau : ndarray
        Normalised time in the revolution.
    distance : ndarray
        d(tau) over one carrier revolution.
    long_revolutions : int
        Carrier revolutions of the long-average models (0 without them).
    tau_long, distance_long : ndarray, optional
        d over the long record, against carrier revolutions.
    tau_two, distance_two_revolutions : ndarray, optional
        Its first two revolutions (Fig 7.3-b).
    evidence : LocalizationEvidence
    detection_threshold : str
    sideband_median_change_db : float
    true_fault_location : str
        The rig's fault location, "unknown" for recordings.
    """

    condition: str
    reference_condition: str
    synthetic: bool
    tau: FloatArray
    distance: FloatArray
    long_revolutions: int
    tau_long: FloatArray | None
    distance_long: FloatArray | None
    tau_two: FloatArray | None
    distance_two_revolutions: FloatArray | None
    evidence: LocalizationEvidence
    detection_threshold: str
    sideband_median_change_db: float
    true_fault_location: str
    provenance: Provenance | None = field(default=None, compare=False)

    @property
    def distance_mean(self) -> float:
        return float(np.nanmean(self.distance))

    @property
    def distance_peak(self) -> float:
        return float(np.nanmax(self.distance))


def distance_to_dataset(d: DistanceArtefact) -> xr.Dataset:
    data: dict[str, Any] = {"distance": var(d.distance, "tau", "1", "AR(inf) distance over one carrier revolution")}
    coords: dict[str, Any] = {"tau": var(d.tau, "tau", "1", "normalised time in the revolution")}
    if d.distance_long is not None:
        data["distance_long"] = var(d.distance_long, "tau_long", "1", f"over {d.long_revolutions} revolutions")
        data["distance_two_revolutions"] = var(
            d.distance_two_revolutions,
            "tau_two",
            "1",
            "the first two revolutions of the long-record distance (Fig 7.3-b)",
        )
        coords["tau_long"] = var(d.tau_long, "tau_long", "1", "carrier revolutions")
        coords["tau_two"] = var(d.tau_two, "tau_two", "1", "carrier revolutions")
    ev = d.evidence
    ds = xr.Dataset(data, coords=coords)
    ds.attrs = {
        "condition": d.condition,
        "reference_condition": d.reference_condition,
        "synthetic": int(d.synthetic),
        "detection": ev.detection,
        "peak_rate_per_rev": ev.peak_rate_per_rev,
        "evidence_json": json.dumps(ev.as_dict(), sort_keys=True),
        **{WITNESS_ATTRS[w]: ev.witnesses[w] for w in WITNESSES},
        "sideband_sun_excess_db": ev.sideband_sun_excess_db,
        "long_revolutions": int(d.long_revolutions),
        "detection_threshold": d.detection_threshold,
        "sideband_median_change_db": d.sideband_median_change_db,
        "distance_mean": d.distance_mean,
        "distance_peak": d.distance_peak,
        "true_fault_location": d.true_fault_location,
    }
    return ds


def distance_from_dataset(ds: xr.Dataset, provenance: Provenance) -> DistanceArtefact:
    a = ds.attrs
    raw = json.loads(a["evidence_json"])
    candidates = [c for c in CANDIDATES if c != "none"]
    one_key = next(k for k in raw["planet"] if k.endswith("_revolution_share"))
    revs = 1.0 if one_key == "one_revolution_share" else float(one_key.split("_")[0])
    long_revs = int(a["long_revolutions"])
    has_long = "long_record_share" in raw["planet"]
    evidence = LocalizationEvidence(
        shares={c: float(raw[c][one_key]) for c in candidates},
        revolutions=revs,
        long_shares={c: float(raw[c]["long_record_share"]) for c in candidates} if has_long else None,
        long_revolutions=float(long_revs) if has_long else None,
        witnesses={w: float(a[WITNESS_ATTRS[w]]) for w in WITNESSES},
        sideband_sun_excess_db=float(a["sideband_sun_excess_db"]),
        detection=float(a["detection"]),
        peak_rate_per_rev=float(a["peak_rate_per_rev"]),
    )
    long = "distance_long" in ds
    return DistanceArtefact(
        condition=str(a["condition"]),
        reference_condition=str(a["reference_condition"]),
        synthetic=bool(int(a["synthetic"])),
        tau=ds["tau"].values,
        distance=ds["distance"].values,
        long_revolutions=long_revs,
        tau_long=ds["tau_long"].values if long else None,
        distance_long=ds["distance_long"].values if long else None,
        tau_two=ds["tau_two"].values if long else None,
        distance_two_revolutions=ds["distance_two_revolutions"].values if long else None,
        evidence=evidence,
        detection_threshold=str(a["detection_threshold"]),
        sideband_median_change_db=float(a["sideband_median_change_db"]),
        true_fault_location=str(a["true_fault_location"]),
        provenance=provenance,
    )


DISTANCE = Codec(
    SCHEMA_DISTANCE,
    distance_to_dataset,
    distance_from_dataset,
    lambda d: f"AR(inf) distance, {d.condition} against {d.reference_condition}",
)


# ------------------------------------------------------------------------------------------------ localisation
@dataclass(frozen=True)
class LocalizationArtefact:
    """The localisation of every condition against the reference, with the numbers behind each decision.

    Attributes
    ----------
    conditions : list of str
    reference_condition : str
    synthetic : bool
    component : ndarray of str
    confidence, detection, distance_peak, distance_mean : ndarray
    planet_separation_contrast, sun_separation_ratio, synchronous_difference_ratio : ndarray
        The witnesses.
    sideband_sun_excess_db, sideband_median_change_db : ndarray
    decided_by, true_location : ndarray of str
    """

    conditions: list[str]
    reference_condition: str
    synthetic: bool
    component: np.ndarray
    confidence: FloatArray
    detection: FloatArray
    distance_peak: FloatArray
    distance_mean: FloatArray
    planet_separation_contrast: FloatArray
    sun_separation_ratio: FloatArray
    synchronous_difference_ratio: FloatArray
    sideband_sun_excess_db: FloatArray
    sideband_median_change_db: FloatArray
    decided_by: np.ndarray
    true_location: np.ndarray
    provenance: Provenance | None = field(default=None, compare=False)

    def row(self, condition: str) -> int | None:
        """Index of ``condition``, or None."""
        return self.conditions.index(condition) if condition in self.conditions else None


_LOCALIZATION = Layout(
    variables=(
        Var("component", "condition", "1", dtype=str),
        Var("confidence", "condition", "1", dtype=float),
        Var("detection", "condition", "1", dtype=float),
        Var("distance_peak", "condition", "1", dtype=float),
        Var("distance_mean", "condition", "1", dtype=float),
        Var("planet_separation_contrast", "condition", "1", dtype=float),
        Var("sun_separation_ratio", "condition", "1", "sun residual energy over the reference's", dtype=float),
        Var(
            "synchronous_difference_ratio",
            "condition",
            "1",
            "one-revolution TSA difference energy over the reference's",
            dtype=float,
        ),
        Var(
            "sideband_sun_excess_db",
            "condition",
            "dB",
            "sun-order lines' median change less the carrier lines'",
            name="sideband_sun_excess",
            dtype=float,
        ),
        Var("sideband_median_change_db", "condition", "dB", name="sideband_median_change", dtype=float),
        Var("decided_by", "condition", "1", dtype=str),
        Var("true_location", "condition", "1", dtype=str),
    ),
    coords=(Var("conditions", "condition", "1", name="condition", dtype=str),),
    attributes=attrs(("synthetic", bool), "reference_condition"),
)


def localization_to_dataset(t: LocalizationArtefact) -> xr.Dataset:
    return _LOCALIZATION.encode(t)


def localization_from_dataset(ds: xr.Dataset, provenance: Provenance) -> LocalizationArtefact:
    fields = _LOCALIZATION.decode(ds)
    fields["conditions"] = list(fields["conditions"])
    return LocalizationArtefact(**fields, provenance=provenance)


LOCALIZATION = Codec(
    SCHEMA_LOCALIZATION,
    localization_to_dataset,
    localization_from_dataset,
    lambda t: "Fault localisation over the conditions",
)


# ------------------------------------------------------------------------------------------------ detection study
@dataclass(frozen=True)
class StudyCell:
    """Which (SNR, speed fluctuation) cell of a detection study a reference or record job belongs to.

    Attributes
    ----------
    job : str
        ``c{cell}-reference`` or ``c{cell}-{group}-{piece}``.
    snr_db, speed_fluctuation : float
    reference_model : str
        The structure of the cell's healthy reference model.
    """

    job: str
    snr_db: float
    speed_fluctuation: float
    reference_model: str

    def attrs(self) -> dict[str, Any]:
        return {"synthetic": 1, "job": self.job, "snr_db": self.snr_db, "speed_fluctuation": self.speed_fluctuation}

    @classmethod
    def of(cls, ds: xr.Dataset) -> StudyCell:
        a = ds.attrs
        return cls(str(a["job"]), float(a["snr_db"]), float(a["speed_fluctuation"]), str(a["reference_model"]))


@dataclass(frozen=True)
class StudyReferenceArtefact:
    """One cell's healthy reference (the mean model of its reference records and their witness energies).

    Attributes
    ----------
    cell : StudyCell
    reference : HealthyReference
    n_reference : int
    config_sha256 : str, optional
        The config it was written for (set when read back).
    """

    cell: StudyCell
    reference: HealthyReference
    n_reference: int
    config_sha256: str = ""
    provenance: Provenance | None = field(default=None, compare=False)


def study_reference_to_dataset(r: StudyReferenceArtefact) -> xr.Dataset:
    ref = r.reference
    na, n = ref.a.shape
    w = ref.witnesses
    ds = xr.Dataset(
        {
            "a": var(ref.a, ("lag", "tau"), "1", "mean AR coefficient trajectories a_i[tau]"),
            "residual": var(ref.residual, "tau", "1", "residual signal of the first record"),
            "planet_residual_energy": var(np.asarray(w.planet_residual_energy, dtype=float), "planet", "1"),
            "sun_residual_energy": var(float(w.sun_residual_energy), (), "1"),
            "one_rev_difference_energy": var(float(w.one_rev_difference_energy), (), "1"),
            "residual_variance": var(float(ref.residual_variance), (), "1"),
        },
        coords={
            "lag": var(np.arange(1, na + 1, dtype=np.int32), "lag", "1"),
            "tau": var(np.arange(n, dtype=np.int32), "tau", "1", "sample of the average"),
            "planet": var(np.arange(len(w.planet_residual_energy), dtype=np.int32), "planet", "1"),
        },
    )
    ds.attrs = r.cell.attrs() | {"n_reference": r.n_reference, "reference_model": ref.structure}
    return ds


def study_reference_from_dataset(ds: xr.Dataset, provenance: Provenance) -> StudyReferenceArtefact:
    reference = HealthyReference(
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
    return StudyReferenceArtefact(
        StudyCell.of(ds), reference, int(ds.attrs["n_reference"]), str(ds.attrs.get("config_sha256", "")), provenance
    )


STUDY_REFERENCE = Codec(
    SCHEMA_STUDY_REFERENCE,
    study_reference_to_dataset,
    study_reference_from_dataset,
    lambda r: f"Detection-study healthy reference, cell {r.cell.job.split('-')[0][1:]}",
)


_RECORDS = Layout(
    variables=(
        Var("group", "record", "1", "healthy or fault location", dtype=str),
        Var("severity", "record", "1", "impact / first mesh harmonic", dtype=float),
        Var("replicate", "record", "1", dtype=np.int32),
        Var("cell", "record", "1", "(SNR, fluctuation) cell", dtype=np.int32),
        Var("localized", "record", "1", "component localised if detected", dtype=str),
        Var("confidence", "record", "1", dtype=float),
        Var("decided_by", "record", "1", dtype=str),
    )
)


def _records_data(rec: StudyRecords) -> dict[str, Any]:
    data = dict(_RECORDS.encode(rec).data_vars)
    for k, v in rec.statistics.items():
        data[k] = var(np.asarray(v, dtype=float), "record", "1", k.replace("_", " "))
    for k, v in rec.witnesses.items():
        data[f"witness_{k}"] = var(np.asarray(v, dtype=float), "record", "1", f"{k} witness ratio")
    return data


def _records_of(ds: xr.Dataset, statistics: tuple[str, ...]) -> StudyRecords:
    return StudyRecords(
        **_RECORDS.decode(ds),
        statistics={k: ds[k].values for k in statistics},
        witnesses={k: ds[f"witness_{k}"].values for k in WITNESSES},
    )


def _statistics_of(ds: xr.Dataset) -> tuple[str, ...]:
    skip = {"group", "severity", "replicate", "cell", "localized", "confidence", "decided_by"}
    return tuple(
        str(k) for k in ds.data_vars if ds[k].dims == ("record",) and k not in skip and not k.startswith("witness_")
    )


@dataclass(frozen=True)
class StudyJobArtefact:
    """The records of one study job against its cell's reference.

    Attributes
    ----------
    cell : StudyCell
    records : StudyRecords
    """

    cell: StudyCell
    records: StudyRecords
    provenance: Provenance | None = field(default=None, compare=False)


def study_job_to_dataset(j: StudyJobArtefact) -> xr.Dataset:
    n = j.records.group.size
    ds = xr.Dataset(_records_data(j.records), coords={"record": var(np.arange(n, dtype=np.int32), "record", "1")})
    ds.attrs = j.cell.attrs() | {"reference_model": j.cell.reference_model}
    return ds


def study_job_from_dataset(ds: xr.Dataset, provenance: Provenance) -> StudyJobArtefact:
    return StudyJobArtefact(StudyCell.of(ds), _records_of(ds, _statistics_of(ds)), provenance)


STUDY_JOB = Codec(
    SCHEMA_STUDY_JOB, study_job_to_dataset, study_job_from_dataset, lambda j: f"Detection-study records, {j.cell.job}"
)


@dataclass(frozen=True)
class StudyArtefact:
    """The whole detection study: every record and the detection quality over them.

    Attributes
    ----------
    records : StudyRecords
    summary : StudySummary
    pfa : float
    fstar_statistics, classical_statistics : tuple of str
    averaged_signal : str
    reference_models : str
    """

    records: StudyRecords
    summary: StudySummary
    pfa: float
    fstar_statistics: tuple[str, ...]
    classical_statistics: tuple[str, ...]
    averaged_signal: str
    reference_models: str
    provenance: Provenance | None = field(default=None, compare=False)

    @property
    def goals(self) -> dict[str, object]:
        return self.summary.goals


def study_to_dataset(st: StudyArtefact) -> xr.Dataset:
    s = st.summary
    n = st.records.group.size
    data = _records_data(st.records)
    dims4c = ("statistic", "cell_index", "location", "severity_level")
    data |= {
        "auc": var(s.auc, dims4c, "1", "area under the ROC curve (Mann-Whitney)"),
        "auc_low": var(s.auc_low, dims4c, "1", "95 % percentile-bootstrap lower bound"),
        "auc_high": var(s.auc_high, dims4c, "1", "95 % percentile-bootstrap upper bound"),
        "detection_rate": var(s.detection_rate, dims4c, "1", "detection rate at the PFA"),
        "threshold": var(s.threshold, ("statistic", "cell_index"), "1", "threshold at the PFA"),
        "false_alarm_rate": var(
            s.false_alarm_rate, ("statistic", "cell_index"), "1", "healthy records above the threshold"
        ),
        "monotonicity": var(
            s.monotonicity,
            ("statistic", "cell_index", "location"),
            "1",
            "Spearman correlation with severity (healthy = 0)",
        ),
        "confusion": var(
            s.confusion.astype(np.int32),
            ("severity_level", "truth", "predicted"),
            "1",
            "localisation counts (healthy population in the none row)",
        ),
        "accuracy": var(
            s.accuracy, ("severity_level", "location"), "1", "share of faulty records localised to their component"
        ),
        "cell_snr_db": var(np.array([c[0] for c in s.cells]), "cell_index", "dB"),
        "cell_speed_fluctuation": var(np.array([c[1] for c in s.cells]), "cell_index", "1"),
    }
    coords = {
        "record": var(np.arange(n, dtype=np.int32), "record", "1", "record of the study"),
        "statistic": var(strings(s.statistics), "statistic", "1"),
        "cell_index": var(np.arange(len(s.cells), dtype=np.int32), "cell_index", "1"),
        "location": var(strings(s.locations), "location", "1"),
        "severity_level": var(np.array(s.severities), "severity_level", "1", "severity"),
        "truth": var(strings(CANDIDATES), "truth", "1"),
        "predicted": var(strings(CANDIDATES), "predicted", "1"),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs = {
        "synthetic": 1,
        "n_records": int(n),
        "pfa": st.pfa,
        "detector": s.detector,
        "fstar_statistics": " ".join(st.fstar_statistics),
        "classical_statistics": " ".join(st.classical_statistics),
        "averaged_signal": st.averaged_signal,
        "reference_models": st.reference_models,
        **{f"goal_{k}": v for k, v in s.goals.items()},
    }
    return ds


def study_from_dataset(ds: xr.Dataset, provenance: Provenance) -> StudyArtefact:
    a = ds.attrs
    stats = tuple(str(v) for v in ds["statistic"].values)
    summary = StudySummary(
        statistics=stats,
        cells=tuple(
            (float(x), float(y))
            for x, y in zip(ds["cell_snr_db"].values, ds["cell_speed_fluctuation"].values, strict=True)
        ),
        locations=tuple(str(v) for v in ds["location"].values),
        severities=tuple(float(v) for v in ds["severity_level"].values),
        auc=ds["auc"].values,
        auc_low=ds["auc_low"].values,
        auc_high=ds["auc_high"].values,
        detection_rate=ds["detection_rate"].values,
        threshold=ds["threshold"].values,
        monotonicity=ds["monotonicity"].values,
        confusion=ds["confusion"].values,
        accuracy=ds["accuracy"].values,
        false_alarm_rate=ds["false_alarm_rate"].values,
        detector=str(a["detector"]),
        goals={k[len("goal_") :]: v for k, v in a.items() if k.startswith("goal_")},
    )
    return StudyArtefact(
        records=_records_of(ds, stats),
        summary=summary,
        pfa=float(a["pfa"]),
        fstar_statistics=tuple(str(a["fstar_statistics"]).split()),
        classical_statistics=tuple(str(a["classical_statistics"]).split()),
        averaged_signal=str(a["averaged_signal"]),
        reference_models=str(a["reference_models"]),
        provenance=provenance,
    )


STUDY = Codec(SCHEMA_STUDY, study_to_dataset, study_from_dataset, lambda st: "Detection study on the synthetic rig")
