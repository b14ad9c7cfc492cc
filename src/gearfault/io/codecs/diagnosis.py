"""Codecs of the diagnosis artefacts: the AR(infinity) distance with its localisation evidence, the localisation
table, the detection study's healthy references, record jobs and summary, the detection calibrated on the
healthy recordings (its calibration and each condition's assessment), and the blind trial of that calibrated
chain on the synthetic rigs."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import xarray as xr

from gearfault.core.typing import FloatArray
from gearfault.diagnosis.calibration import Assessment, Calibration, CarrierOffset
from gearfault.diagnosis.localization import CANDIDATES, WITNESSES, LocalizationEvidence, WitnessEnergies
from gearfault.diagnosis.study import HealthyReference
from gearfault.diagnosis.summary import StudyRecords, StudySummary
from gearfault.io.codecs._codec import (
    Codec,
    Layout,
    Provenance,
    Var,
    attrs,
    decibel_attrs,
    flag_attrs,
    strings,
    var,
)
from gearfault.io.schemas import (
    SCHEMA_ASSESSMENT,
    SCHEMA_BLIND_TRIAL,
    SCHEMA_CALIBRATION,
    SCHEMA_DETECTION,
    SCHEMA_DISTANCE,
    SCHEMA_LOCALIZATION,
    SCHEMA_STUDY,
    SCHEMA_STUDY_JOB,
    SCHEMA_STUDY_REFERENCE,
    SCHEMA_TREND,
)
from gearfault.rig.blind import BlindTrial, BlindTrialResult

__all__ = [
    "ASSESSMENT",
    "BLIND_TRIAL",
    "CALIBRATION",
    "DETECTION",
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
    "TREND",
    "AssessmentArtefact",
    "BlindTrialArtefact",
    "CalibrationArtefact",
    "DetectionArtefact",
    "DistanceArtefact",
    "LocalizationArtefact",
    "StudyArtefact",
    "StudyJobArtefact",
    "StudyReferenceArtefact",
    "TrendArtefact",
]

#: How the artefacts name each witness (:data:`gearfault.diagnosis.localization.WITNESSES`).
WITNESS_ATTRS = {
    "planet": "planet_separation_ratio",
    "sun": "sun_separation_ratio",
    "ring": "synchronous_difference_ratio",
}


#: Long names of the detection statistics (:data:`gearfault.diagnosis.design.ASSESSED_STATISTICS`;
#: docs/indicators.md).
STATISTIC_LONG_NAMES = {
    "fstar_distance_peak": "FS-TAR distance peak: largest AR(inf) distance from the healthy reference over tau",
    "fstar_distance_mean": "FS-TAR distance mean: mean AR(inf) distance from the healthy reference over tau",
    "fstar_variance_ratio": "FS-TAR variance ratio: mean square prediction error of the reference model over its "
    "residual variance",
    "rms": "root mean square of the average",
    "kurtosis": "kurtosis of the average",
    "crest_factor": "crest factor of the average (peak over RMS)",
    "fm0": "FM0: peak-to-peak of the average over the sum of its mesh-harmonic amplitudes",
    "fm4": "FM4: kurtosis of the difference signal",
    "na4": "NA4: kurtosis of the residual signal over the run-averaged variance",
    "m6a": "M6A: sixth normalised moment of the difference signal",
    "m8a": "M8A: eighth normalised moment of the difference signal",
    "er": "energy ratio: RMS of the difference signal over RMS of the regular signal",
    "witness_peak": "witness peak: largest of the planet, sun and ring witness ratios over the healthy reference",
    "low_order_rise": "low-order rise: mean power rise of the average's spectrum below the first mesh harmonic's "
    "sidebands, relative to the healthy reference's local level",
    "low_order_deviation": "low-order deviation: mean square of the low-order lines' relative deviation from the "
    "healthy reference, each over the healthy segments' spread at that line",
    "combined": "combined: the largest of the low-order deviation's and each localisation witness's log-scores "
    "beyond their own healthy nulls",
}
#: Long names of the localisation witnesses (:data:`gearfault.diagnosis.localization.WITNESSES`).
WITNESS_LONG_NAMES = {
    "planet": "planet witness: largest planet residual energy over the same planet's in the reference",
    "sun": "sun witness: sun residual energy over the reference's",
    "ring": "ring witness: one-revolution TSA difference energy over the reference's",
}


def _statistic(name: str) -> str:
    return STATISTIC_LONG_NAMES.get(name, f"detection statistic {name}")


def _witness(name: str) -> str:
    return WITNESS_LONG_NAMES.get(name, f"localisation witness {name}")


#: A level in dB of a ratio of like quantities: 0 dB is a ratio of 1.
_SIDEBAND_DB = decibel_attrs(
    "an amplitude ratio of 1: the same sideband line's amplitude in the reference condition (reference_condition)",
    "1",
)
_EXCESS_DB = decibel_attrs("equal median changes of the sun-order and carrier-only lines", "1")
_DETECTED = flag_attrs("not_detected detected")


# ------------------------------------------------------------------------------------------------ distance
@dataclass(frozen=True)
class DistanceArtefact:
    """The AR(infinity) distance of one condition's models from the reference's (thesis Fig 7.3), and the evidence
    the localisation reads.

    Attributes
    ----------
    condition : str
        The condition compared.
    reference_condition : str
        The condition whose models the distance is measured from (the healthy reference).
    synthetic : bool
        True for the synthetic rig's data (the current model's).
    tau : ndarray, shape (M,)
        Normalised time (t - 1)/(N - 1) in [0, 1] over the averaged carrier revolution [-].
    distance : ndarray, shape (M,)
        d(tau) over one carrier revolution [-]; NaN where either model is frozen-time non-invertible.
    long_revolutions : int
        Carrier revolutions of the long-average models (0 without them).
    tau_long : ndarray, optional
        Carrier angle of the long-record distance [rev] (coordinate ``tau_long``); None without long models.
    distance_long : ndarray, optional
        d over the long record [-], against ``tau_long``.
    tau_two : ndarray, optional
        Carrier angle of the first two revolutions of the long record [rev].
    distance_two_revolutions : ndarray, optional
        The long-record distance over those two revolutions (Fig 7.3-b).
    evidence : LocalizationEvidence
        The shares of d near each candidate's contact rates, the witness ratios, the sideband sun excess [dB],
        the detection and the peak rate: stored as attributes and as ``evidence_json``.
    detection_threshold : str
        How detection is judged here: the uncalibrated peak-to-median rule; the detection study calibrates it.
    sideband_median_change_db : float
        Median change of the condition's resolved sideband lines against the reference [dB]; NaN when the
        sideband table lacks the condition.
    true_fault_location : str
        The rig's fault location, "unknown" for recordings.
    provenance : Provenance or None
        Where the record was read from; None for one built in memory.
    caveats : tuple of str
        Why the two records are not compared on equal terms (mean speeds apart, a nominal-speed record against
        a tacho-referenced one), one sentence each; empty when they are.
    confidence_factor : float
        What the caveats leave of a localisation's confidence, in (0, 1] [-] (1 without caveats).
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
    caveats: tuple[str, ...] = ()
    confidence_factor: float = 1.0

    @property
    def distance_mean(self) -> float:
        """Mean of d(tau) over the revolution [-], NaN ignored."""
        return float(np.nanmean(self.distance))

    @property
    def distance_peak(self) -> float:
        """Largest d(tau) over the revolution [-], NaN ignored."""
        return float(np.nanmax(self.distance))


def distance_to_dataset(d: DistanceArtefact) -> xr.Dataset:
    """The dataset of a :class:`DistanceArtefact`, evidence as attributes (writer of :data:`DISTANCE`).

    Parameters
    ----------
    d : DistanceArtefact
        One condition's d(tau), its long-record parts (if any) and the localisation evidence.

    Returns
    -------
    xarray.Dataset
        ``distance`` on ``tau`` and, with long models, the long-record and two-revolution distances on carrier
        revolutions; the evidence as attributes (the witnesses under the names of :data:`WITNESS_ATTRS`, every
        share in ``evidence_json``), with ``distance_mean`` and ``distance_peak``.
    """
    data: dict[str, Any] = {"distance": var(d.distance, "tau", "1", "AR(inf) distance over one carrier revolution")}
    coords: dict[str, Any] = {"tau": var(d.tau, "tau", "1", "normalised time (t - 1)/(N - 1) in the revolution")}
    if d.distance_long is not None:
        data["distance_long"] = var(
            d.distance_long, "tau_long", "1", f"AR(inf) distance over the {d.long_revolutions}-revolution record"
        )
        data["distance_two_revolutions"] = var(
            d.distance_two_revolutions,
            "tau_two",
            "1",
            "the first two revolutions of the long-record distance (Fig 7.3-b)",
        )
        coords["tau_long"] = var(d.tau_long, "tau_long", "1", "carrier angle of the long record, in revolutions")
        coords["tau_two"] = var(d.tau_two, "tau_two", "1", "carrier angle of its first two revolutions, in revolutions")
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
        "comparison_caveats": " ".join(d.caveats),
        "comparison_caveats_json": json.dumps(list(d.caveats)),
        "confidence_factor": float(d.confidence_factor),
    }
    return ds


def distance_from_dataset(ds: xr.Dataset, provenance: Provenance) -> DistanceArtefact:
    """The :class:`DistanceArtefact` of a distance dataset (the reader half of :data:`DISTANCE`).

    Parameters
    ----------
    ds, provenance
        The distance dataset (its ``evidence_json`` holds the shares) and provenance.

    Returns
    -------
    DistanceArtefact
        With the :class:`~gearfault.diagnosis.localization.LocalizationEvidence` rebuilt from ``evidence_json``
        and the attributes (its revolutions from the name of the share key), and None for the long parts when
        ``distance_long`` is absent.
    """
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
        caveats=tuple(json.loads(a.get("comparison_caveats_json", "[]"))),
        confidence_factor=float(a.get("confidence_factor", 1.0)),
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
        The localised conditions, one row each (coordinate ``condition``).
    reference_condition : str
        The reference their distances are measured from.
    synthetic : bool
        True when every condition is the synthetic rig's.
    component : ndarray of str
        The component each condition is localised to, one of "planet", "sun", "ring", "none".
    confidence : ndarray
        Confidence of each decision, in [0, 1].
    detection : ndarray
        Peak-to-median ratio of d less 1 [-] (the larger of the one-revolution and long records').
    distance_peak : ndarray
        Largest d(tau) over one revolution [-].
    distance_mean : ndarray
        Mean d(tau) over one revolution [-].
    planet_separation_ratio : ndarray
        Planet witness: the largest planet residual energy over the same planet's in the reference [-].
    sun_separation_ratio : ndarray
        Sun witness: the sun residual energy over the reference's [-].
    synchronous_difference_ratio : ndarray
        Ring witness: the one-revolution TSA difference energy over the reference's [-].
    sideband_sun_excess_db : ndarray
        Median change of the sun-order sideband lines less that of the carrier-only lines [dB]
        (``sideband_sun_excess``).
    sideband_median_change_db : ndarray
        Median change of the resolved sideband lines against the reference [dB] (``sideband_median_change``).
    decided_by : ndarray of str
        What decided, in one sentence (:func:`~gearfault.diagnosis.localization.explain_location`).
    true_location : ndarray of str
        The rig's fault location, "unknown" for recordings.
    provenance : Provenance or None
        Where the table was read from; None for one built in memory.
    """

    conditions: list[str]
    reference_condition: str
    synthetic: bool
    component: np.ndarray
    confidence: FloatArray
    detection: FloatArray
    distance_peak: FloatArray
    distance_mean: FloatArray
    planet_separation_ratio: FloatArray
    sun_separation_ratio: FloatArray
    synchronous_difference_ratio: FloatArray
    sideband_sun_excess_db: FloatArray
    sideband_median_change_db: FloatArray
    decided_by: np.ndarray
    true_location: np.ndarray
    provenance: Provenance | None = field(default=None, compare=False)

    def row(self, condition: str) -> int | None:
        """Index of ``condition``, or None.

        Parameters
        ----------
        condition : str
            One of :attr:`conditions`.

        Returns
        -------
        int or None
            Its row in every per-condition array, None if the table does not hold it.
        """
        return self.conditions.index(condition) if condition in self.conditions else None


_LOCALIZATION = Layout(
    variables=(
        Var("component", "condition", "1", "component the condition is localised to", dtype=str),
        Var("confidence", "condition", "1", "confidence of the localisation, in [0, 1]", dtype=float),
        Var(
            "detection",
            "condition",
            "1",
            "peak-to-median ratio of the AR(inf) distance less 1 (the larger of the one-revolution and long records')",
            dtype=float,
        ),
        Var("distance_peak", "condition", "1", "largest AR(inf) distance over one revolution", dtype=float),
        Var("distance_mean", "condition", "1", "mean AR(inf) distance over one revolution", dtype=float),
        Var("planet_separation_ratio", "condition", "1", WITNESS_LONG_NAMES["planet"], dtype=float),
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
            "1",
            "sun-order lines' median change less the carrier-only lines', level in dB",
            name="sideband_sun_excess",
            dtype=float,
            extra=_EXCESS_DB,
        ),
        Var(
            "sideband_median_change_db",
            "condition",
            "1",
            "median change of the resolved sideband lines against the reference, level in dB",
            name="sideband_median_change",
            dtype=float,
            extra=_SIDEBAND_DB,
        ),
        Var("decided_by", "condition", "1", "what decided the localisation, in one sentence", dtype=str),
        Var("true_location", "condition", "1", "fault location of the rig (unknown for recordings)", dtype=str),
    ),
    coords=(Var("conditions", "condition", "1", "operating condition", name="condition", dtype=str),),
    attributes=attrs(("synthetic", bool), "reference_condition"),
)


def localization_to_dataset(t: LocalizationArtefact) -> xr.Dataset:
    """The dataset of a :class:`LocalizationArtefact` (the writer half of :data:`LOCALIZATION`): its layout alone.

    Parameters
    ----------
    t : LocalizationArtefact
        The decisions and the numbers behind them, one row per condition.

    Returns
    -------
    xarray.Dataset
        One variable per column on the ``condition`` coordinate.
    """
    return _LOCALIZATION.encode(t)


def localization_from_dataset(ds: xr.Dataset, provenance: Provenance) -> LocalizationArtefact:
    """The :class:`LocalizationArtefact` of a localisation dataset (the reader half of :data:`LOCALIZATION`).

    Parameters
    ----------
    ds, provenance
        What :func:`localization_to_dataset` wrote; the record keeps the provenance.

    Returns
    -------
    LocalizationArtefact
        With the conditions as a list.
    """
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
    snr_db : float
        The cell's signal-to-noise ratio [dB].
    speed_fluctuation : float
        The cell's speed fluctuation, as a fraction of the carrier speed [-].
    reference_model : str
        The structure of the cell's healthy reference model.
    """

    job: str
    snr_db: float
    speed_fluctuation: float
    reference_model: str

    def attrs(self) -> dict[str, Any]:
        """The cell as global attributes, without ``reference_model`` (its writers add it).

        Returns
        -------
        dict of str to object
            ``synthetic`` (always 1), ``job``, ``snr_db`` and ``speed_fluctuation``.
        """
        return {"synthetic": 1, "job": self.job, "snr_db": self.snr_db, "speed_fluctuation": self.speed_fluctuation}

    @classmethod
    def of(cls, ds: xr.Dataset) -> StudyCell:
        """The cell stored in a study reference's or study job's attributes.

        Parameters
        ----------
        ds : xarray.Dataset
            A dataset with the attributes ``job``, ``snr_db``, ``speed_fluctuation`` and ``reference_model``.

        Returns
        -------
        StudyCell
        """
        a = ds.attrs
        return cls(str(a["job"]), float(a["snr_db"]), float(a["speed_fluctuation"]), str(a["reference_model"]))


@dataclass(frozen=True)
class StudyReferenceArtefact:
    """One cell's healthy reference (the mean model of its reference records and their witness energies).

    Attributes
    ----------
    cell : StudyCell
        The (SNR, speed fluctuation) cell it belongs to.
    reference : HealthyReference
        The mean AR trajectories a_i[tau], the residual variance, the witness energies, the first record's
        residual and the model's structure.
    n_reference : int
        How many healthy records the reference averages.
    config_sha256 : str, optional
        The config it was written for (set when read back).
    provenance : Provenance or None
        Where the reference was read from; None for one built in memory.
    """

    cell: StudyCell
    reference: HealthyReference
    n_reference: int
    config_sha256: str = ""
    provenance: Provenance | None = field(default=None, compare=False)


def study_reference_to_dataset(r: StudyReferenceArtefact) -> xr.Dataset:
    """A :class:`StudyReferenceArtefact` as the dataset :data:`STUDY_REFERENCE` writes.

    Parameters
    ----------
    r : StudyReferenceArtefact
        A cell's healthy reference.

    Returns
    -------
    xarray.Dataset
        ``a`` on (``lag``, ``tau``), the residual, the witness energies and the residual variance, with the cell,
        ``n_reference`` and ``reference_model`` as attributes.
    """
    ref = r.reference
    data, coords = _reference_vars(ref)
    ds = xr.Dataset(data, coords=coords)
    ds.attrs = r.cell.attrs() | {"n_reference": r.n_reference, "reference_model": ref.structure}
    return ds


def study_reference_from_dataset(ds: xr.Dataset, provenance: Provenance) -> StudyReferenceArtefact:
    """The :class:`StudyReferenceArtefact` of a study-reference dataset (the reader half of :data:`STUDY_REFERENCE`).

    Parameters
    ----------
    ds, provenance
        A reference dataset with its provenance attributes (``config_sha256`` is read from them), and the
        provenance.

    Returns
    -------
    StudyReferenceArtefact
        With ``config_sha256`` from the artefact's attribute ("" if absent).
    """
    reference = _reference_of(ds)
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
        Var("replicate", "record", "1", "number of the record within its cell, group and severity", dtype=np.int32),
        Var("cell", "record", "1", "(SNR, fluctuation) cell", dtype=np.int32),
        Var("localized", "record", "1", "component localised if detected", dtype=str),
        Var("confidence", "record", "1", "confidence of the localisation, in [0, 1]", dtype=float),
        Var("decided_by", "record", "1", "what decided the localisation, in words", dtype=str),
    )
)


def _records_data(rec: StudyRecords) -> dict[str, Any]:
    data = dict(_RECORDS.encode(rec).data_vars)
    for k, v in rec.statistics.items():
        data[k] = var(np.asarray(v, dtype=float), "record", "1", _statistic(k))
    for k, v in rec.witnesses.items():
        data[f"witness_{k}"] = var(np.asarray(v, dtype=float), "record", "1", _witness(k))
    return data


def _records_of(ds: xr.Dataset, statistics: tuple[str, ...]) -> StudyRecords:
    return StudyRecords(
        **_RECORDS.decode(ds),
        statistics={k: ds[k].values for k in statistics},
        witnesses={k: ds[f"witness_{k}"].values for k in WITNESSES},
    )


def _statistics_of(ds: xr.Dataset) -> tuple[str, ...]:
    skip = {"group", "severity", "replicate", "cell", "localized", "located", "confidence", "decided_by"}
    return tuple(
        str(k) for k in ds.data_vars if ds[k].dims == ("record",) and k not in skip and not k.startswith("witness_")
    )


@dataclass(frozen=True)
class StudyJobArtefact:
    """The records of one study job against its cell's reference.

    Attributes
    ----------
    cell : StudyCell
        The job's cell (and its name, ``cell.job``).
    records : StudyRecords
        One entry per record: group, severity, replicate, cell, statistics, localisation and witnesses.
    provenance : Provenance or None
        Where the job was read from; None for one built in memory.
    """

    cell: StudyCell
    records: StudyRecords
    provenance: Provenance | None = field(default=None, compare=False)


def study_job_to_dataset(j: StudyJobArtefact) -> xr.Dataset:
    """The dataset of a :class:`StudyJobArtefact` (the writer half of :data:`STUDY_JOB`).

    Parameters
    ----------
    j : StudyJobArtefact
        One job's cell and records.

    Returns
    -------
    xarray.Dataset
        One variable per record column on a ``record`` index (each statistic by name, each witness as
        ``witness_<name>``), with the cell as attributes.
    """
    n = j.records.group.size
    ds = xr.Dataset(_records_data(j.records), coords={"record": var(np.arange(n, dtype=np.int32), "record", "1")})
    ds.attrs = j.cell.attrs() | {"reference_model": j.cell.reference_model}
    return ds


def study_job_from_dataset(ds: xr.Dataset, provenance: Provenance) -> StudyJobArtefact:
    """The :class:`StudyJobArtefact` of a study-job dataset (the reader half of :data:`STUDY_JOB`).

    Parameters
    ----------
    ds, provenance
        One variable per record column, the cell as attributes; then provenance.

    Returns
    -------
    StudyJobArtefact
        Its statistics are every other per-record variable than the fixed columns and the witnesses.
    """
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
        Every record of every job.
    summary : StudySummary
        AUC with bootstrap bounds, detection and false-alarm rates at the PFA, thresholds, monotonicity, the
        localisation confusion matrix and accuracy, and the goals.
    pfa : float
        The false-alarm probability the thresholds are set at [-].
    fstar_statistics : tuple of str
        The FS-TAR statistics of the study (written as space-separated text).
    classical_statistics : tuple of str
        The classical (waveform and spectral) statistics.
    averaged_signal : str
        Which average the statistics are computed on.
    reference_models : str
        The structures of the cells' reference models, "; "-separated.
    provenance : Provenance or None
        Where the study was read from; None for one built in memory.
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
        """The study's three goals, measured: ``*_met`` flags (0 or 1) and the numbers behind them."""
        return self.summary.goals


def study_to_dataset(st: StudyArtefact) -> xr.Dataset:
    """The study's records and summary as one dataset (the writer half of :data:`STUDY`).

    Parameters
    ----------
    st : StudyArtefact
        Every record of the study and its summary.

    Returns
    -------
    xarray.Dataset
        The per-record columns, the summary's arrays on (``statistic``, ``cell_index``, ``location``,
        ``severity_level``) and (``truth``, ``predicted``), the cells' SNR [dB] and fluctuation, and the goals as
        ``goal_<name>`` attributes.
    """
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
        **(
            {
                "located": var(
                    strings(s.located),
                    "record",
                    "1",
                    "component the record is localised to if detected: of the witnesses further beyond the cell's "
                    "healthy null than healthy records reach at the PFA, the one that rose most; else localized",
                )
            }
            if s.located.size == n
            else {}
        ),
        "cell_snr_db": var(
            np.array([c[0] for c in s.cells]),
            "cell_index",
            "1",
            "signal-to-noise ratio of the cell, level in dB",
            **decibel_attrs("a signal-to-noise power ratio of 1: equal signal and noise powers", "1"),
        ),
        "cell_speed_fluctuation": var(
            np.array([c[1] for c in s.cells]), "cell_index", "1", "speed fluctuation of the cell, fraction of the speed"
        ),
    }
    coords = {
        "record": var(np.arange(n, dtype=np.int32), "record", "1", "record of the study"),
        "statistic": var(strings(s.statistics), "statistic", "1"),
        "cell_index": var(np.arange(len(s.cells), dtype=np.int32), "cell_index", "1"),
        "location": var(strings(s.locations), "location", "1"),
        "severity_level": var(
            np.array(s.severities), "severity_level", "1", "fault severity (impact over the first mesh harmonic)"
        ),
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
    """The :class:`StudyArtefact` of a detection-study dataset (the reader half of :data:`STUDY`).

    The summary's statistics, cells, locations and severities come back from the coordinates.

    Parameters
    ----------
    ds, provenance
        The study's dataset and provenance, as :meth:`Codec.read` passes them.

    Returns
    -------
    StudyArtefact
        With the :class:`~gearfault.diagnosis.summary.StudySummary` rebuilt from the arrays and ``goal_*``
        attributes, and the records' statistics named by the ``statistic`` coordinate.
    """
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
        located=ds["located"].values.astype(str) if "located" in ds else np.zeros(0, dtype=str),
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


# ------------------------------------------------------------------------------- calibrated detection
def _reference_vars(ref: HealthyReference, prefix: str = "") -> tuple[dict[str, Any], dict[str, Any]]:
    """A healthy reference's variables and coordinates (the layout of :data:`STUDY_REFERENCE`)."""
    na, n = ref.a.shape
    w = ref.witnesses
    data = {
        "a": var(ref.a, ("lag", "tau"), "1", "mean AR coefficient trajectories a_i[tau]"),
        "residual": var(ref.residual, "tau", "1", "residual signal of the first reference record"),
        "planet_residual_energy": var(
            np.asarray(w.planet_residual_energy, dtype=float),
            "planet",
            "1",
            "sum of squares of each planet's separated residual (signal units squared)",
        ),
        "sun_residual_energy": var(
            float(w.sun_residual_energy), (), "1", "mean square of the sun's separated residual (signal units squared)"
        ),
        "one_rev_difference_energy": var(
            float(w.one_rev_difference_energy),
            (),
            "1",
            "mean square of the one-revolution TSA's difference signal (signal units squared)",
        ),
        "residual_variance": var(
            float(ref.residual_variance),
            (),
            "1",
            "mean square prediction error of the reference model on its records (signal units squared)",
        ),
        "low_order_power": var(
            np.asarray(ref.low_order_power, dtype=float),
            "low_order_line",
            "1",
            "mean power of the reference records' average at carrier orders j / K below the first mesh harmonic's "
            "sidebands (signal units squared)",
        ),
    }
    coords = {
        "low_order_line": var(
            np.arange(1, len(ref.low_order_power) + 1, dtype=np.int32), "low_order_line", "1", "line j of order j / K"
        ),
        "lag": var(np.arange(1, na + 1, dtype=np.int32), "lag", "1"),
        "tau": var(np.arange(n, dtype=np.int32), "tau", "1", "sample of the average"),
        "planet": var(np.arange(len(w.planet_residual_energy), dtype=np.int32), "planet", "1", "planet number"),
    }
    return data, coords


def _reference_of(ds: xr.Dataset) -> HealthyReference:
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
        low_order_power=np.asarray(ds["low_order_power"].values, dtype=float),
    )


@dataclass(frozen=True)
class CalibrationArtefact:
    """The healthy recordings' calibration (:func:`gearfault.diagnosis.calibration.calibrate`).

    Attributes
    ----------
    calibration : Calibration
        The reference, the null distributions, the PFA and the alignment of the healthy records.
    reference_conditions : tuple of str
        The healthy conditions it was made from.
    synthetic : bool
        True when they are the synthetic rig's.
    provenance : Provenance or None
        Where it was read from; None in memory.
    """

    calibration: Calibration
    reference_conditions: tuple[str, ...]
    synthetic: bool
    provenance: Provenance | None = field(default=None, compare=False)


def calibration_to_dataset(c: CalibrationArtefact) -> xr.Dataset:
    """A :class:`CalibrationArtefact` as the dataset :data:`CALIBRATION` writes.

    Parameters
    ----------
    c : CalibrationArtefact
        The calibration.

    Returns
    -------
    xarray.Dataset
        The reference (as :data:`STUDY_REFERENCE`), ``null_<statistic>`` and ``null_witness_<witness>`` on
        ``null_segment``, ``threshold`` on ``statistic`` and ``witness_threshold`` on ``witness``,
        ``reference_average`` on ``angle``, ``low_order_spread`` on ``low_order_line``; the PFA, detector, segment length, sensor angle, sources and offsets
        as attributes.
    """
    cal = c.calibration
    data, coords = _reference_vars(cal.reference)
    stats, wits = list(cal.null), list(cal.null_witnesses)
    for s in stats:
        data[f"null_{s}"] = var(
            cal.null[s], "null_segment", "1", f"{_statistic(s)}, of each healthy segment against the reference"
        )
    for w in wits:
        data[f"null_witness_{w}"] = var(
            cal.null_witnesses[w], "null_segment", "1", f"{_witness(w)}, of each healthy segment"
        )
    data["threshold"] = var(np.array([cal.threshold(s) for s in stats]), "statistic", "1", "threshold at the PFA")
    data["witness_threshold"] = var(np.array([cal.threshold(w) for w in wits]), "witness", "1", "threshold at the PFA")
    data["reference_average"] = var(cal.reference_average, "angle", "1", "mean long TSA of the reference segments")
    if cal.low_order_spread.size:
        data["low_order_spread"] = var(
            np.asarray(cal.low_order_spread, dtype=float),
            "low_order_line",
            "1",
            "spread of the null segments' relative deviation from the reference power at each low-order line",
        )
    coords |= {
        "null_segment": var(np.arange(cal.n_null, dtype=np.int32), "null_segment", "1"),
        "statistic": var(strings(stats), "statistic", "1"),
        "witness": var(strings(wits), "witness", "1"),
        "angle": var(np.arange(cal.reference_average.size, dtype=np.int32), "angle", "1", "sample of the long TSA"),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs = {
        "reference_model": cal.reference.structure,
        "reference_conditions": json.dumps(list(c.reference_conditions)),
        "synthetic": int(c.synthetic),
        "pfa": float(cal.pfa),
        "smallest_pfa": float(cal.smallest_pfa),
        "detector": cal.detector,
        "segment_revs": int(cal.segment_revs),
        "n_segments": int(cal.n_segments),
        "sensor_angle_rad": float(cal.sensor_angle_rad),
        "sources": json.dumps(list(cal.sources)),
        "offsets_json": json.dumps([[o.offset_rev, o.uncertainty_rev, o.ambiguity] for o in cal.offsets]),
    }
    return ds


def calibration_from_dataset(ds: xr.Dataset, provenance: Provenance) -> CalibrationArtefact:
    """The :class:`CalibrationArtefact` of a calibration dataset (the reader half of :data:`CALIBRATION`).

    Parameters
    ----------
    ds, provenance
        What :func:`calibration_to_dataset` wrote, and where it was read from.

    Returns
    -------
    CalibrationArtefact
        The calibration, its healthy conditions and whether they are synthetic.
    """
    a = ds.attrs
    stats = [str(s) for s in ds["statistic"].values]
    wits = [str(w) for w in ds["witness"].values]
    cal = Calibration(
        reference=_reference_of(ds),
        null={s: np.asarray(ds[f"null_{s}"].values, dtype=float) for s in stats},
        null_witnesses={w: np.asarray(ds[f"null_witness_{w}"].values, dtype=float) for w in wits},
        pfa=float(a["pfa"]),
        detector=str(a["detector"]),
        segment_revs=int(a["segment_revs"]),
        n_segments=int(a["n_segments"]),
        reference_average=np.asarray(ds["reference_average"].values, dtype=float),
        sensor_angle_rad=float(a["sensor_angle_rad"]),
        sources=tuple(json.loads(a["sources"])),
        offsets=tuple(CarrierOffset(*o) for o in json.loads(a["offsets_json"])),
        low_order_spread=(
            np.asarray(ds["low_order_spread"].values, dtype=float) if "low_order_spread" in ds else np.zeros(0)
        ),
    )
    return CalibrationArtefact(cal, tuple(json.loads(a["reference_conditions"])), bool(int(a["synthetic"])), provenance)


CALIBRATION = Codec(
    SCHEMA_CALIBRATION,
    calibration_to_dataset,
    calibration_from_dataset,
    lambda c: f"Detection calibrated on {', '.join(c.reference_conditions)}",
)


@dataclass(frozen=True)
class AssessmentArtefact:
    """One condition against the calibration (:func:`gearfault.diagnosis.calibration.assess`).

    Attributes
    ----------
    condition : str
        The condition.
    assessment : Assessment
        Its statistics, p-values, alarms, witnesses, decision and reasoning (without the per-segment results).
    thresholds : dict of str to float
        Each statistic's and witness's threshold at the PFA.
    pfa : float
        The false-alarm probability [-].
    detector : str
        The statistic whose decision is the detection.
    synthetic : bool
        True for the synthetic rig's record.
    true_location : str
        The rig's fault location, or "unknown" for recordings.
    provenance : Provenance or None
        Where it was read from; None in memory.
    """

    condition: str
    assessment: Assessment
    thresholds: dict[str, float]
    pfa: float
    detector: str
    synthetic: bool
    true_location: str = "unknown"
    provenance: Provenance | None = field(default=None, compare=False)


def assessment_to_dataset(r: AssessmentArtefact) -> xr.Dataset:
    """An :class:`AssessmentArtefact` as the dataset :data:`ASSESSMENT` writes.

    Parameters
    ----------
    r : AssessmentArtefact
        One condition's assessment.

    Returns
    -------
    xarray.Dataset
        ``value``, ``p_value``, ``alarm`` (0/1) and ``threshold`` on ``statistic``; ``witness_ratio``,
        ``witness_p_value`` and ``witness_threshold`` on ``witness``; the decision, its reasoning, the carrier
        offset and the PFA as attributes.
    """
    a = r.assessment
    stats, wits = list(a.statistics), list(a.witnesses)
    ds = xr.Dataset(
        {
            "value": var(
                np.array([a.statistics[s] for s in stats]), "statistic", "1", "statistic's median over the segments"
            ),
            "p_value": var(
                np.array([a.p_values[s] for s in stats]), "statistic", "1", "p-value under the healthy null"
            ),
            "alarm": var(
                np.array([a.alarms[s] for s in stats], dtype=np.int8),
                "statistic",
                "1",
                "1 where the p-value is at most the PFA",
                **flag_attrs("no_alarm alarm"),
            ),
            "threshold": var(np.array([r.thresholds[s] for s in stats]), "statistic", "1", "threshold at the PFA"),
            "witness_ratio": var(
                np.array([a.witnesses[w] for w in wits]), "witness", "1", "witness ratio's median over the segments"
            ),
            "witness_p_value": var(
                np.array([a.witness_p_values[w] for w in wits]),
                "witness",
                "1",
                "witness p-value under the healthy null",
            ),
            "witness_threshold": var(
                np.array([r.thresholds[w] for w in wits]), "witness", "1", "witness threshold at the PFA"
            ),
        },
        coords={"statistic": var(strings(stats), "statistic", "1"), "witness": var(strings(wits), "witness", "1")},
    )
    ds.attrs = {
        "condition": r.condition,
        "component": a.component,
        "detected": int(a.detected),
        "reasoning": a.reasoning,
        "n_segments": int(a.n_segments),
        "carrier_offset_rev": float(a.offset.offset_rev),
        "carrier_offset_uncertainty_rev": float(a.offset.uncertainty_rev),
        "carrier_offset_ambiguity": float(a.offset.ambiguity),
        "pfa": float(r.pfa),
        "detector": r.detector,
        "synthetic": int(r.synthetic),
        "true_location": r.true_location,
    }
    return ds


def assessment_from_dataset(ds: xr.Dataset, provenance: Provenance) -> AssessmentArtefact:
    """The :class:`AssessmentArtefact` of an assessment dataset (the reader half of :data:`ASSESSMENT`).

    Parameters
    ----------
    ds, provenance
        What :func:`assessment_to_dataset` wrote, and where it was read from.

    Returns
    -------
    AssessmentArtefact
        The condition's assessment and the thresholds it was decided at.
    """
    at = ds.attrs
    stats = [str(s) for s in ds["statistic"].values]
    wits = [str(w) for w in ds["witness"].values]
    a = Assessment(
        statistics=dict(zip(stats, ds["value"].values.astype(float).tolist(), strict=True)),
        p_values=dict(zip(stats, ds["p_value"].values.astype(float).tolist(), strict=True)),
        alarms=dict(zip(stats, ds["alarm"].values.astype(bool).tolist(), strict=True)),
        detected=bool(int(at["detected"])),
        witnesses=dict(zip(wits, ds["witness_ratio"].values.astype(float).tolist(), strict=True)),
        witness_p_values=dict(zip(wits, ds["witness_p_value"].values.astype(float).tolist(), strict=True)),
        component=str(at["component"]),
        reasoning=str(at["reasoning"]),
        n_segments=int(at["n_segments"]),
        offset=CarrierOffset(
            float(at["carrier_offset_rev"]),
            float(at["carrier_offset_uncertainty_rev"]),
            float(at["carrier_offset_ambiguity"]),
        ),
    )
    thresholds = dict(zip(stats, ds["threshold"].values.astype(float).tolist(), strict=True))
    thresholds |= dict(zip(wits, ds["witness_threshold"].values.astype(float).tolist(), strict=True))
    return AssessmentArtefact(
        str(at["condition"]),
        a,
        thresholds,
        float(at["pfa"]),
        str(at["detector"]),
        bool(int(at["synthetic"])),
        str(at["true_location"]),
        provenance,
    )


ASSESSMENT = Codec(
    SCHEMA_ASSESSMENT,
    assessment_to_dataset,
    assessment_from_dataset,
    lambda r: f"Calibrated detection of {r.condition}",
)


@dataclass(frozen=True)
class DetectionArtefact:
    """The calibrated detection of every condition in one table (the stage's summary of its assessments).

    Attributes
    ----------
    rows : tuple of AssessmentArtefact
        One per condition, in the order of the conditions.
    reference_conditions : tuple of str
        The healthy conditions the calibration was made from.
    smallest_pfa : float
        The smallest PFA the healthy data support [-].
    provenance : Provenance or None
        Where it was read from; None in memory.
    """

    rows: tuple[AssessmentArtefact, ...]
    reference_conditions: tuple[str, ...]
    smallest_pfa: float
    provenance: Provenance | None = field(default=None, compare=False)


def detection_to_dataset(t: DetectionArtefact) -> xr.Dataset:
    """A :class:`DetectionArtefact` as the dataset :data:`DETECTION` writes.

    Parameters
    ----------
    t : DetectionArtefact
        The table.

    Returns
    -------
    xarray.Dataset
        Per ``condition``: ``component``, ``detected``, ``reasoning``, ``carrier_offset_rev``, and ``p_value``,
        ``value`` on (``condition``, ``statistic``) and ``witness_p_value`` on (``condition``, ``witness``).
    """
    rows = t.rows
    stats = list(rows[0].assessment.statistics)
    wits = list(rows[0].assessment.witnesses)
    ds = xr.Dataset(
        {
            "component": var(
                strings([r.assessment.component for r in rows]), "condition", "1", "component the fault is located in"
            ),
            "detected": var(
                np.array([r.assessment.detected for r in rows], dtype=np.int8),
                "condition",
                "1",
                "1 where the detector raised an alarm",
                **_DETECTED,
            ),
            "reasoning": var(
                strings([r.assessment.reasoning for r in rows]), "condition", "1", "reasoning of the decision, in words"
            ),
            "true_location": var(
                strings([r.true_location for r in rows]), "condition", "1", "fault location of the rig (or unknown)"
            ),
            "carrier_offset_rev": var(
                np.array([r.assessment.offset.offset_rev for r in rows]),
                "condition",
                "1",
                "carrier revolution of the record at the reference's revolution 0, in revolutions",
            ),
            "value": var(
                np.array([[r.assessment.statistics[s] for s in stats] for r in rows]),
                ("condition", "statistic"),
                "1",
                "statistic's median over the segments",
            ),
            "p_value": var(
                np.array([[r.assessment.p_values[s] for s in stats] for r in rows]),
                ("condition", "statistic"),
                "1",
                "p-value under the healthy null",
            ),
            "witness_p_value": var(
                np.array([[r.assessment.witness_p_values[w] for w in wits] for r in rows]),
                ("condition", "witness"),
                "1",
                "witness p-value under the healthy null",
            ),
        },
        coords={
            "condition": var(strings([r.condition for r in rows]), "condition", "1"),
            "statistic": var(strings(stats), "statistic", "1"),
            "witness": var(strings(wits), "witness", "1"),
        },
    )
    ds.attrs = {
        "reference_conditions": json.dumps(list(t.reference_conditions)),
        "pfa": float(rows[0].pfa),
        "smallest_pfa": float(t.smallest_pfa),
        "detector": rows[0].detector,
        "synthetic": int(all(r.synthetic for r in rows)),
    }
    return ds


def detection_from_dataset(ds: xr.Dataset, provenance: Provenance) -> DetectionArtefact:
    """The :class:`DetectionArtefact` of a detection table (the reader half of :data:`DETECTION`); each row's
    thresholds are not stored in the table and read back empty.

    Parameters
    ----------
    ds, provenance
        What :func:`detection_to_dataset` wrote, and where it was read from.

    Returns
    -------
    DetectionArtefact
        One row per condition.
    """
    at = ds.attrs
    stats = [str(s) for s in ds["statistic"].values]
    wits = [str(w) for w in ds["witness"].values]
    rows = []
    for i, c in enumerate(ds["condition"].values):
        pv = ds["p_value"].values[i]
        a = Assessment(
            statistics=dict(zip(stats, ds["value"].values[i].astype(float).tolist(), strict=True)),
            p_values=dict(zip(stats, pv.astype(float).tolist(), strict=True)),
            alarms={s: bool(v <= float(at["pfa"])) for s, v in zip(stats, pv, strict=True)},
            detected=bool(int(ds["detected"].values[i])),
            witnesses=dict.fromkeys(wits, float("nan")),
            witness_p_values=dict(zip(wits, ds["witness_p_value"].values[i].astype(float).tolist(), strict=True)),
            component=str(ds["component"].values[i]),
            reasoning=str(ds["reasoning"].values[i]),
            n_segments=0,
            offset=CarrierOffset(float(ds["carrier_offset_rev"].values[i]), float("nan"), float("nan")),
        )
        rows.append(
            AssessmentArtefact(
                str(c),
                a,
                {},
                float(at["pfa"]),
                str(at["detector"]),
                bool(int(at["synthetic"])),
                str(ds["true_location"].values[i]),
            )
        )
    return DetectionArtefact(
        tuple(rows), tuple(json.loads(at["reference_conditions"])), float(at["smallest_pfa"]), provenance
    )


DETECTION = Codec(SCHEMA_DETECTION, detection_to_dataset, detection_from_dataset, lambda t: "Calibrated detection")


@dataclass(frozen=True)
class TrendArtefact:
    """The calibrated detection over a dated series of recordings, in date order.

    Attributes
    ----------
    detection : DetectionArtefact
        One row per recording, in date order.
    dates : tuple of str
        Each recording's date (ISO 8601), in the same order.
    thresholds : dict of str to float
        Each statistic's and witness's threshold at the PFA.
    provenance : Provenance or None
        Where it was read from; None in memory.
    """

    detection: DetectionArtefact
    dates: tuple[str, ...]
    thresholds: dict[str, float]
    provenance: Provenance | None = field(default=None, compare=False)

    @property
    def first_alarm(self) -> int | None:
        """Index of the first recording whose detection raised an alarm, or None."""
        hits = [i for i, r in enumerate(self.detection.rows) if r.assessment.detected]
        return hits[0] if hits else None


def trend_to_dataset(t: TrendArtefact) -> xr.Dataset:
    """A :class:`TrendArtefact` as the dataset :data:`TREND` writes.

    Parameters
    ----------
    t : TrendArtefact
        The trend.

    Returns
    -------
    xarray.Dataset
        The detection table (:func:`detection_to_dataset`) on ``condition`` in date order, ``date`` per
        condition, ``threshold`` per statistic and ``witness_threshold`` per witness, and the first alarm's
        condition and date as attributes ("none" without one).
    """
    ds = detection_to_dataset(t.detection)
    stats = [str(s) for s in ds["statistic"].values]
    wits = [str(w) for w in ds["witness"].values]
    ds["date"] = var(strings(list(t.dates)), "condition", "1", "date of the recording (ISO 8601)")
    ds["threshold"] = var(np.array([t.thresholds[s] for s in stats]), "statistic", "1", "threshold at the PFA")
    ds["witness_threshold"] = var(np.array([t.thresholds[w] for w in wits]), "witness", "1", "threshold at the PFA")
    ds["witness_ratio"] = var(
        np.array([[r.assessment.witnesses[w] for w in wits] for r in t.detection.rows]),
        ("condition", "witness"),
        "1",
        "witness ratio's median over the segments",
    )
    i = t.first_alarm
    ds.attrs["first_alarm_condition"] = "none" if i is None else t.detection.rows[i].condition
    ds.attrs["first_alarm_date"] = "none" if i is None else t.dates[i]
    return ds


def trend_from_dataset(ds: xr.Dataset, provenance: Provenance) -> TrendArtefact:
    """The :class:`TrendArtefact` of a trend dataset (the reader half of :data:`TREND`).

    Parameters
    ----------
    ds, provenance
        What :func:`trend_to_dataset` wrote, and where it was read from.

    Returns
    -------
    TrendArtefact
        The rows in date order, their dates and the thresholds.
    """
    det = detection_from_dataset(ds, provenance)
    wits = [str(w) for w in ds["witness"].values]
    rows = []
    for i, r in enumerate(det.rows):
        ratios = dict(zip(wits, ds["witness_ratio"].values[i].astype(float).tolist(), strict=True))
        a = r.assessment
        rows.append(
            AssessmentArtefact(
                r.condition,
                Assessment(
                    a.statistics,
                    a.p_values,
                    a.alarms,
                    a.detected,
                    ratios,
                    a.witness_p_values,
                    a.component,
                    a.reasoning,
                    a.n_segments,
                    a.offset,
                ),
                r.thresholds,
                r.pfa,
                r.detector,
                r.synthetic,
                r.true_location,
            )
        )
    stats = [str(s) for s in ds["statistic"].values]
    thresholds = dict(zip(stats, ds["threshold"].values.astype(float).tolist(), strict=True))
    thresholds |= dict(zip(wits, ds["witness_threshold"].values.astype(float).tolist(), strict=True))
    detection = DetectionArtefact(tuple(rows), det.reference_conditions, det.smallest_pfa, provenance)
    return TrendArtefact(detection, tuple(str(d) for d in ds["date"].values), thresholds, provenance)


TREND = Codec(SCHEMA_TREND, trend_to_dataset, trend_from_dataset, lambda t: "Calibrated detection over time")


@dataclass(frozen=True)
class BlindTrialArtefact:
    """A blind trial of the calibrated diagnosis: one result per (calibration rig, record rig) pair.

    Attributes
    ----------
    results : tuple of BlindTrialResult
        Each pair's scores and per-record answers; every pair scores the same plan of records (locations,
        severities, seeds), drawn on its record rig.
    trial : BlindTrial
        The trial's size and what it hid.
    provenance : Provenance or None
        Where it was read from; None in memory.
    """

    results: tuple[BlindTrialResult, ...]
    trial: BlindTrial
    provenance: Provenance | None = field(default=None, compare=False)


_BLIND_PAIR_FLOATS = {
    "false_alarm_rate": ("1", "healthy later records whose answer is not none"),
    "threshold": ("1", "detector threshold at the PFA, from the baseline"),
    "sensor_angle_estimate": ("rad", "carrier angle of a planet pass estimated on the baseline"),
    "envelope_depth": ("1", "planet-pass modulation of the mesh band's envelope on the baseline"),
}


def blind_trial_to_dataset(b: BlindTrialArtefact) -> xr.Dataset:
    """A :class:`BlindTrialArtefact` as the dataset :data:`BLIND_TRIAL` writes.

    Parameters
    ----------
    b : BlindTrialArtefact
        The trial's results.

    Returns
    -------
    xarray.Dataset
        Per pair (``pair``): the rigs, the baseline's recordings, the false-alarm rate, threshold and sensor-angle
        estimate; per pair, location and severity: AUC with its bootstrap bounds and the localisation accuracy; per
        pair and record: the answer, the detector statistic and the carrier offset; per record: its truth and
        severity. The trial's fields are attributes (``trial_<name>``).
    """
    rs = b.results
    r0 = rs[0]
    dims3 = ("pair", "location", "severity_level")
    data: dict[str, Any] = {
        "calibration_rig": var(strings([r.calibration_rig for r in rs]), "pair", "1", "rig of the healthy baseline"),
        "record_rig": var(strings([r.record_rig for r in rs]), "pair", "1", "rig of the later records"),
        "baseline_records": var(
            np.array([r.baseline_records for r in rs], dtype=np.int32),
            "pair",
            "1",
            "healthy recordings of the baseline",
        ),
        **{
            k: var(
                np.array([getattr(r, "sensor_angle_rad" if k == "sensor_angle_estimate" else k) for r in rs]),
                "pair",
                u,
                n,
            )
            for k, (u, n) in _BLIND_PAIR_FLOATS.items()
        },
        "auc": var(
            np.array([r.auc for r in rs]), dims3, "1", "area under the ROC curve of the detector (Mann-Whitney)"
        ),
        "auc_low": var(np.array([r.auc_low for r in rs]), dims3, "1", "95 % percentile-bootstrap lower bound"),
        "auc_high": var(np.array([r.auc_high for r in rs]), dims3, "1", "95 % percentile-bootstrap upper bound"),
        "accuracy": var(
            np.array([r.accuracy for r in rs]), dims3, "1", "share of faulty records localised to their component"
        ),
        "answer": var(
            np.array([strings(r.answers) for r in rs]), ("pair", "record"), "1", "none, undetermined or the component"
        ),
        "detector_value": var(
            np.array([r.detector_values for r in rs]),
            ("pair", "record"),
            "1",
            "detector statistic, median over segments",
        ),
        "offset_rev": var(
            np.array([r.offsets_rev for r in rs]), ("pair", "record"), "1", "carrier offset found against the baseline"
        ),
        "truth": var(strings(r0.truth), "record", "1", "true fault location (none when healthy)"),
        "record_severity": var(np.asarray(r0.severity), "record", "1", "fault severity on the record rig's scale"),
    }
    coords = {
        "pair": var(np.arange(len(rs), dtype=np.int32), "pair", "1", "(calibration rig, record rig) pair"),
        "record": var(np.arange(len(r0.truth), dtype=np.int32), "record", "1", "later record"),
        "location": var(strings(r0.locations), "location", "1"),
        "severity_level": var(np.array(r0.severities), "severity_level", "1", "fault severity on each rig's scale"),
    }
    ds = xr.Dataset(data, coords=coords)
    t = b.trial
    ds.attrs = {
        "synthetic": 1,
        "detector": r0.detector,
        "pfa": r0.pfa,
        **{f"trial_{k}": (" ".join(map(str, v)) if isinstance(v, tuple) else v) for k, v in t.__dict__.items()},
    }
    return ds


def blind_trial_from_dataset(ds: xr.Dataset, provenance: Provenance) -> BlindTrialArtefact:
    """The :class:`BlindTrialArtefact` of a blind-trial dataset (the reader half of :data:`BLIND_TRIAL`).

    Parameters
    ----------
    ds, provenance
        What :func:`blind_trial_to_dataset` wrote, and where it was read from.

    Returns
    -------
    BlindTrialArtefact
        The pairs' results and the trial.
    """
    a = ds.attrs
    tr = {k[len("trial_") :]: v for k, v in a.items() if k.startswith("trial_")}
    trial = BlindTrial(
        locations=tuple(str(tr["locations"]).split()),
        severities=tuple(float(v) for v in str(tr["severities"]).split()),
        seeds_per_severity=int(tr["seeds_per_severity"]),
        n_healthy=int(tr["n_healthy"]),
        baseline_segments=int(tr["baseline_segments"]),
        baseline_records=int(tr["baseline_records"]),
        pfa=float(tr["pfa"]),
        snr_db=float(tr["snr_db"]),
        speed_fluctuation=float(tr["speed_fluctuation"]),
        speed_spread=float(tr["speed_spread"]),
        seed=int(tr["seed"]),
    )
    truth = tuple(str(v) for v in ds["truth"].values)
    results = tuple(
        BlindTrialResult(
            calibration_rig=str(ds["calibration_rig"].values[i]),
            record_rig=str(ds["record_rig"].values[i]),
            locations=tuple(str(v) for v in ds["location"].values),
            severities=tuple(float(v) for v in ds["severity_level"].values),
            auc=ds["auc"].values[i],
            auc_low=ds["auc_low"].values[i],
            auc_high=ds["auc_high"].values[i],
            accuracy=ds["accuracy"].values[i],
            false_alarm_rate=float(ds["false_alarm_rate"].values[i]),
            answers=tuple(str(v) for v in ds["answer"].values[i]),
            detector_values=ds["detector_value"].values[i],
            truth=truth,
            severity=ds["record_severity"].values,
            offsets_rev=ds["offset_rev"].values[i],
            sensor_angle_rad=float(ds["sensor_angle_estimate"].values[i]),
            envelope_depth=float(ds["envelope_depth"].values[i]),
            baseline_records=int(ds["baseline_records"].values[i]),
            threshold=float(ds["threshold"].values[i]),
            detector=str(a["detector"]),
            pfa=float(a["pfa"]),
        )
        for i in range(ds.sizes["pair"])
    )
    return BlindTrialArtefact(results, trial, provenance)


BLIND_TRIAL = Codec(
    SCHEMA_BLIND_TRIAL,
    blind_trial_to_dataset,
    blind_trial_from_dataset,
    lambda b: "Blind trial of the calibrated diagnosis on the synthetic rigs",
)
