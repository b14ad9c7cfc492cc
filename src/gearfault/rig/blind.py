"""A blind trial of the calibrated diagnosis on the synthetic rigs: what the workflow is not told, it must find.

A user's gearbox hides three things from the workflow: where its sensor sits on the ring (which carrier angle
puts planet 0 beneath it), at which carrier angle each recording starts, and how the speed wanders. The trial
draws one gearbox per rig with all three hidden, and runs the chain of :mod:`gearfault.diagnosis.calibration` as
a user would:

1. **Baseline.** One long healthy recording (``baseline_segments`` segments of two hunting periods, plus a
   hunting period of slack), cropped at a random time so that it starts at an unknown carrier angle. The sensor
   angle is estimated from it (:func:`~gearfault.diagnosis.calibration.estimate_sensor_angle`: the mesh band's
   envelope in its one-revolution TSA), and it is calibrated (:func:`~gearfault.diagnosis.calibrate`): the
   first ``n_reference`` segments make the reference, the others the null of every statistic and witness.
2. **Later records.** ``n_healthy`` healthy records and ``seeds_per_severity`` faulty records per location and
   severity, each with its own random crop (start angle), mean speed (within ``speed_spread`` of the nominal),
   speed-fluctuation draw and noise; each is assessed (:func:`~gearfault.diagnosis.assess`: aligned to the
   reference by cross-correlation, p-values, decision at the PFA, location).
3. **Scores.** Per location and severity, the AUC of the detector statistic (faulty against the healthy later
   records, with a bootstrap interval), the localisation accuracy (the share of faulty records whose answer is
   their component; "none" and "undetermined" count as wrong), and the false-alarm rate (healthy later records
   whose answer is not "none").

A **transfer** trial calibrates on one rig's baseline and assesses the other rig's records
(:func:`run_blind_trial` with ``calibration_rig != record_rig``): the references and thresholds of one generator
meet the faults of another. The two rigs model one gear set (23/24/73) but not one gearbox (the analytic rig
writes three mesh harmonics through a window, the dynamic one computes mesh forces through a housing), so this
measures how much of the chain's decision comes from the healthy reference being the same machine.

The severity scale is each rig's own: the analytic rig's is the impact over the first mesh harmonic (mild
pitting 0.25, severe 0.6), the dynamic rig's multiplies the width of the severe pitting (7 mm of the 20 mm face,
1.5 mm long, on the faulty member's tooth).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_in_open_interval, require_int, require_non_negative
from gearfault.diagnosis.calibration import (
    Assessment,
    Calibration,
    assess,
    calibrate,
    estimate_sensor_angle,
    hunting_revs,
)
from gearfault.diagnosis.design import LOCATIONS, StudyDesign
from gearfault.diagnosis.detection import auc_interval
from gearfault.gears.planetary import PlanetaryGearSet
from gearfault.rig.dynamic import DynamicRigParameters, simulate_dynamic_recording
from gearfault.rig.synthetic import RigParameters, simulate_recording
from gearfault.signals import Recording, SpeedReference

#: The rigs a trial draws from.
BLIND_RIGS = ("analytic", "dynamic")
_ANALYTIC_CONDITION = {"planet": "severe_pitting", "sun": "sun_fault", "ring": "ring_fault"}


@dataclass(frozen=True)
class BlindTrial:
    """The size of a blind trial and what it hides (SI units; the processing is a :class:`StudyDesign`'s).

    Parameters
    ----------
    locations : tuple of str
        Fault locations, distinct, among :data:`~gearfault.diagnosis.design.LOCATIONS`.
    severities : tuple of float
        Fault severities on each rig's own scale (module docstring) [-], positive.
    seeds_per_severity : int
        Faulty records per location and severity, >= 2.
    n_healthy : int
        Healthy later records (the measured false-alarm rate's denominator, and the AUC's healthy side), >= 2.
    baseline_segments : int
        Segments of two hunting periods in the baseline, more than the design's ``n_reference``; the PFA needs
        ``baseline_segments - n_reference >= 1 / pfa - 1``. The default, 40 null segments at PFA 0.1, puts every
        threshold at the null's fourth largest value. With 10 it is the largest, and one outlying healthy
        segment hid 5 of 8 dynamic-rig sun faults of 0.6 that 20 let through; with 20 (the second largest) two
        outlying segments still hid 7 of 8 ring faults of 0.6 that 40 let through to 5.
    baseline_records : int
        Healthy recordings the baseline's segments come from, >= 1 and at most ``baseline_segments``: 1 is one
        long recording cut into segments; more are separate recordings (each with its own start, mean speed and
        fluctuation, as a manifest's ``reference_conditions``), ``baseline_segments / baseline_records`` segments
        each, rounded up. The default, one segment from each of 43 recordings, lets the null see the spread
        between recordings, which the segments of one recording understate.
    pfa : float
        False-alarm probability of the decisions [-], in (0, 1).
    snr_db : float
        Signal-to-noise ratio of every record [dB].
    speed_fluctuation : float
        Amplitude of the slow random speed fluctuation, fraction of the speed [-], in [0, 0.5).
    speed_spread : float
        Each record's mean carrier speed is drawn uniformly within this fraction of the nominal [-], in [0, 0.2):
        by default +-0.5 %, a speed-controlled drive at one set point.
    seed : int
        Root of every draw: the hidden sensor angle, the analytic gearbox's mesh phases, each record's crop, speed
        and noise.

    Raises
    ------
    InputError
        For a value out of range, naming it.
    """

    locations: tuple[str, ...] = LOCATIONS
    severities: tuple[float, ...] = (0.25, 0.6)
    seeds_per_severity: int = 8
    n_healthy: int = 20
    baseline_segments: int = 43
    baseline_records: int = 43
    pfa: float = 0.1
    snr_db: float = 10.0
    speed_fluctuation: float = 0.01
    speed_spread: float = 0.005
    seed: int = 20261224

    def __post_init__(self) -> None:
        if not self.locations or any(loc not in LOCATIONS for loc in self.locations):
            raise InputError(f"locations = {list(self.locations)}: give one or more of {list(LOCATIONS)}")
        if len(set(self.locations)) != len(self.locations):
            raise InputError(f"locations = {list(self.locations)}: give each once")
        if not self.severities or any(not s > 0 for s in self.severities):
            raise InputError(f"severities = {list(self.severities)}: give one or more positive severities")
        require_int(self.seeds_per_severity, "seeds_per_severity", minimum=2)
        require_int(self.n_healthy, "n_healthy", minimum=2)
        require_int(self.baseline_segments, "baseline_segments", minimum=2)
        require_int(self.baseline_records, "baseline_records", minimum=1)
        if self.baseline_records > self.baseline_segments:
            raise InputError(
                f"baseline_records = {self.baseline_records}: at most baseline_segments ({self.baseline_segments}), "
                "one segment or more per recording"
            )
        require_in_open_interval(self.pfa, "pfa", 0.0, 1.0)
        require_non_negative(self.speed_fluctuation, "speed_fluctuation")
        require_non_negative(self.speed_spread, "speed_spread")
        if self.speed_fluctuation >= 0.5:
            raise InputError(f"speed_fluctuation = {self.speed_fluctuation}: must be below 0.5 (a fraction)")
        if self.speed_spread >= 0.2:
            raise InputError(f"speed_spread = {self.speed_spread}: must be below 0.2 (a fraction of the speed)")


@dataclass(frozen=True)
class HiddenGearbox:
    """What one rig's gearbox hides from the workflow (drawn by :func:`hidden_gearbox`).

    Attributes
    ----------
    rig : str
        "analytic" or "dynamic".
    sensor_angle_rad : float
        The sensor's position on the ring [rad], uniform in [0, 2 pi).
    mesh_phases_rad : tuple of float
        The analytic gearbox's mesh-harmonic phases [rad] (one gearbox recorded again and again); unused by the
        dynamic rig, whose phases its kinematics fix.
    """

    rig: str
    sensor_angle_rad: float
    mesh_phases_rad: tuple[float, ...]


def hidden_gearbox(rig: str, trial: BlindTrial) -> HiddenGearbox:
    """The rig's gearbox for the trial: its sensor angle and mesh phases, drawn from ``trial.seed``.

    Parameters
    ----------
    rig : str
        One of :data:`BLIND_RIGS`.
    trial : BlindTrial
        Its ``seed``.

    Returns
    -------
    HiddenGearbox
        The same for the same rig and seed.
    """
    if rig not in BLIND_RIGS:
        raise InputError(f"rig = {rig!r}: one of {list(BLIND_RIGS)}")
    rng = np.random.default_rng(np.random.SeedSequence([int(trial.seed), BLIND_RIGS.index(rig), 0]))
    sensor = float(rng.uniform(0.0, 2 * np.pi))
    phases = tuple(float(p) for p in rng.uniform(0.0, 2 * np.pi, 3))
    return HiddenGearbox(rig, sensor, phases)


def _record_revs(k: int, segments: int) -> float:
    """Carrier revolutions a record needs: its segments, a hunting period lost to the alignment, one of slack."""
    return 2 * k * segments + k + 1


def blind_recording(
    gearbox: HiddenGearbox,
    *,
    location: str,
    severity: float,
    segments: int,
    trial: BlindTrial,
    design: StudyDesign,
    gearset: PlanetaryGearSet,
    rng: np.random.Generator,
) -> Recording:
    """One record of the hidden gearbox, cropped at a random time: it starts at an unknown carrier angle.

    Parameters
    ----------
    gearbox : HiddenGearbox
        The rig and what it hides.
    location : str
        "none" for a healthy record, else the faulty component.
    severity : float
        The fault's severity on the rig's scale [-] (ignored when healthy).
    segments : int
        Segments of two hunting periods the record must hold once aligned.
    trial : BlindTrial
        The SNR, speed fluctuation and spread.
    design : StudyDesign
        The sampling rate, nominal carrier speed and ``long_average_revs``.
    gearset : PlanetaryGearSet
        The gear set both rigs simulate.
    rng : numpy.random.Generator
        Every draw of the record: crop, mean speed, fluctuation, noise.

    Returns
    -------
    Recording
        The record from the crop on, with its input-shaft tacho pulses from there; the metadata's sensor angle
        keys are removed (the workflow must not read them).
    """
    k = hunting_revs(gearset, design)
    fc = design.carrier_speed_hz * (1.0 + float(rng.uniform(-trial.speed_spread, trial.speed_spread)))
    crop_s = float(rng.uniform(0.0, k / fc))
    duration = crop_s + _record_revs(k, segments) / (fc * (1 - 2 * trial.speed_fluctuation)) + 0.2
    faulty = location != "none"
    if gearbox.rig == "dynamic":
        rec = simulate_dynamic_recording(
            condition="severe_pitting" if faulty else "healthy",
            location=location if faulty else "planet",
            severity=float(severity) if faulty else 1.0,
            duration_s=duration,
            rng=rng,
            gearset=gearset,
            params=DynamicRigParameters(
                carrier_speed_hz=fc,
                fs_hz=design.fs_hz,
                snr_db=trial.snr_db,
                speed_fluctuation=trial.speed_fluctuation,
                sensor_angle_rad=gearbox.sensor_angle_rad,
            ),
        )
    else:
        rec = simulate_recording(
            condition=_ANALYTIC_CONDITION[location] if faulty else "healthy",
            severity=float(severity) if faulty else 0.0,
            duration_s=duration,
            rng=rng,
            gearset=gearset,
            params=RigParameters(
                carrier_speed_hz=fc,
                fs_hz=design.fs_hz,
                snr_db=trial.snr_db,
                speed_fluctuation=trial.speed_fluctuation,
                sensor_angle_rad=gearbox.sensor_angle_rad,
                mesh_phases_rad=gearbox.mesh_phases_rad,
            ),
        )
    return _cropped(rec, crop_s)


def _cropped(rec: Recording, t0: float) -> Recording:
    """The record from ``t0`` on, its tacho pulses with it, without the metadata that would give the angles."""
    i0 = int(t0 * rec.fs_hz)
    speed = rec.speed
    assert speed is not None and speed.pulse_times_s is not None  # both rigs write tacho pulses
    p = speed.pulse_times_s - i0 / rec.fs_hz
    hidden = {k: v for k, v in rec.metadata.items() if "sensor" not in k and "planet_angles" not in k}
    return Recording(
        signal=rec.signal[i0:],
        fs_hz=rec.fs_hz,
        channel=rec.channel,
        units=rec.units,
        source=rec.source,
        speed=SpeedReference.from_pulses(p[p >= 0], pulses_per_rev=speed.pulses_per_rev, shaft=speed.shaft),
        metadata=hidden,
    )


@dataclass(frozen=True)
class BlindBaseline:
    """One rig's calibrated baseline (:func:`blind_baseline`).

    Attributes
    ----------
    gearbox : HiddenGearbox
        The rig's hidden gearbox.
    calibration : Calibration
        The reference and nulls of the baseline.
    sensor_angle_rad : float
        The estimated sensor angle [rad] (a planet pass's carrier angle from the baseline's revolution 0).
    envelope_depth : float
        The planet-pass modulation the estimate read [-].
    """

    gearbox: HiddenGearbox
    calibration: Calibration
    sensor_angle_rad: float
    envelope_depth: float


def blind_baseline(
    rig: str,
    trial: BlindTrial,
    *,
    design: StudyDesign,
    gearset: PlanetaryGearSet,
    progress: Callable[[int, int], None] | None = None,
) -> BlindBaseline:
    """The rig's healthy baseline, drawn blind, its sensor angle estimated (on its first recording) and calibrated
    at ``trial.pfa``.

    Parameters
    ----------
    rig : str
        One of :data:`BLIND_RIGS`.
    trial : BlindTrial
        The trial (``baseline_segments``, ``pfa``, noise and speed).
    design : StudyDesign
        The processing (band-pass, angle grid, AR order, ``n_reference``, ``detector``).
    gearset : PlanetaryGearSet
        The gear set.
    progress : callable, optional
        ``progress(done, total)`` of the calibration.

    Returns
    -------
    BlindBaseline
        The calibration and the sensor-angle estimate.
    """
    gearbox = hidden_gearbox(rig, trial)
    n_rec = int(trial.baseline_records)
    per = -(-int(trial.baseline_segments) // n_rec)
    recs = [
        blind_recording(
            gearbox,
            location="none",
            severity=0.0,
            segments=int(trial.baseline_segments) if n_rec == 1 else per,
            trial=trial,
            design=design,
            gearset=gearset,
            rng=np.random.default_rng(np.random.SeedSequence([int(trial.seed), BLIND_RIGS.index(rig), 1, j])),
        )
        for j in range(n_rec)
    ]
    names = [f"{rig} baseline {j}" for j in range(n_rec)]
    first = recs[0]
    assert first.speed is not None  # both rigs write tacho pulses
    angle, depth = estimate_sensor_angle(
        first.signal,
        fs_hz=first.fs_hz,
        speed=first.speed,
        gearset=gearset,
        bandpass_low_hz=design.bandpass_low_hz,
        bandpass_high_hz=design.bandpass_high_hz,
        samples_per_rev=design.samples_per_rev,
        name=names[0],
    )
    cal = calibrate(
        recs, gearset=gearset, design=design, sensor_angle_rad=angle, pfa=trial.pfa, names=names, progress=progress
    )
    return BlindBaseline(gearbox, cal, angle, depth)


@dataclass(frozen=True)
class BlindRecords:
    """One rig's later records, drawn blind (:func:`blind_records`).

    Attributes
    ----------
    rig : str
        The rig that drew them.
    location : tuple of str
        "none" or the faulty component of each record.
    severity : ndarray
        Each record's severity [-] (0 when healthy).
    recordings : tuple of Recording
        The records.
    """

    rig: str
    location: tuple[str, ...]
    severity: FloatArray
    recordings: tuple[Recording, ...] = field(repr=False)


def blind_plan(trial: BlindTrial) -> list[tuple[str, float, int]]:
    """The later records of a trial, in order: (location, severity, replicate), "none" for the healthy ones.

    Parameters
    ----------
    trial : BlindTrial
        Its ``n_healthy``, locations, severities and ``seeds_per_severity``.

    Returns
    -------
    list of tuple
        ``n_healthy`` healthy entries, then per location and severity ``seeds_per_severity`` faulty ones.
    """
    plan = [("none", 0.0, i) for i in range(trial.n_healthy)]
    plan += [
        (loc, float(s), i) for loc in trial.locations for s in trial.severities for i in range(trial.seeds_per_severity)
    ]
    return plan


def blind_later_record(
    rig: str,
    entry: tuple[str, float, int],
    trial: BlindTrial,
    *,
    design: StudyDesign,
    gearset: PlanetaryGearSet,
) -> Recording:
    """One later record of the plan (:func:`blind_plan`), from its own SeedSequence: the same whatever else is drawn.

    Parameters
    ----------
    rig : str
        One of :data:`BLIND_RIGS`.
    entry : tuple
        (location, severity, replicate) of the plan.
    trial : BlindTrial
        The trial.
    design : StudyDesign
        The sampling rate, speed and hunting period.
    gearset : PlanetaryGearSet
        The gear set.

    Returns
    -------
    Recording
        The record (:func:`blind_recording`, one segment once aligned).
    """
    loc, sev, i = entry
    g = ("none", *LOCATIONS).index(loc)
    ss = np.random.SeedSequence([int(trial.seed), BLIND_RIGS.index(rig), 2, g, int(round(sev * 1e6)), int(i)])
    return blind_recording(
        hidden_gearbox(rig, trial),
        location=loc,
        severity=sev,
        segments=1,
        trial=trial,
        design=design,
        gearset=gearset,
        rng=np.random.default_rng(ss),
    )


def blind_records(
    rig: str,
    trial: BlindTrial,
    *,
    design: StudyDesign,
    gearset: PlanetaryGearSet,
    progress: Callable[[int, int], None] | None = None,
) -> BlindRecords:
    """The rig's healthy and faulty later records, all in memory (a notebook's view; the trial itself draws and
    assesses them one at a time, :func:`assess_blind_records`).

    Parameters
    ----------
    rig : str
        One of :data:`BLIND_RIGS`.
    trial : BlindTrial
        How many of each, and their noise and speed.
    design : StudyDesign
        The sampling rate, speed and hunting period.
    gearset : PlanetaryGearSet
        The gear set.
    progress : callable, optional
        ``progress(done, total)`` after each record.

    Returns
    -------
    BlindRecords
        The records of :func:`blind_plan`, in its order.
    """
    plan = blind_plan(trial)
    recs = []
    for entry in plan:
        recs.append(blind_later_record(rig, entry, trial, design=design, gearset=gearset))
        if progress is not None:
            progress(len(recs), len(plan))
    return BlindRecords(rig, tuple(p[0] for p in plan), np.array([p[1] for p in plan]), tuple(recs))


@dataclass(frozen=True)
class BlindTrialResult:
    """A trial's scores (:func:`run_blind_trial`).

    Attributes
    ----------
    calibration_rig : str
        The rig the baseline came from.
    record_rig : str
        The rig the later records came from.
    locations : tuple of str
        The fault locations, in the order of the arrays' first axis.
    severities : tuple of float
        The severities, in the order of their second axis.
    auc : ndarray, shape (locations, severities)
        AUC of the detector statistic, faulty against the healthy later records [-].
    auc_low : ndarray, shape (locations, severities)
        Lower end of its 95 % bootstrap interval [-].
    auc_high : ndarray, shape (locations, severities)
        Upper end of that interval [-].
    accuracy : ndarray, shape (locations, severities)
        Share of the faulty records whose answer is their component [-].
    false_alarm_rate : float
        Share of the healthy later records whose answer is not "none" [-].
    answers : tuple of str
        Every record's answer ("none", "undetermined" or a component), in :class:`BlindRecords` order.
    detector_values : ndarray
        Every record's detector statistic (median over its segments).
    truth : tuple of str
        Every record's true location ("none" when healthy).
    severity : ndarray
        Every record's severity [-].
    offsets_rev : ndarray
        The carrier offset each record was aligned by [rev].
    sensor_angle_rad : float
        The sensor angle estimated on the baseline [rad].
    envelope_depth : float
        The planet-pass modulation that estimate read [-].
    baseline_records : int
        Healthy recordings the baseline's segments came from.
    threshold : float
        The detector's threshold at the PFA.
    detector : str
        The detector statistic.
    pfa : float
        The PFA [-].
    """

    calibration_rig: str
    record_rig: str
    locations: tuple[str, ...]
    severities: tuple[float, ...]
    auc: FloatArray
    auc_low: FloatArray
    auc_high: FloatArray
    accuracy: FloatArray
    false_alarm_rate: float
    answers: tuple[str, ...]
    detector_values: FloatArray
    truth: tuple[str, ...]
    severity: FloatArray
    offsets_rev: FloatArray
    sensor_angle_rad: float
    envelope_depth: float
    baseline_records: int
    threshold: float
    detector: str
    pfa: float


def run_blind_trial(
    baseline: BlindBaseline,
    records: BlindRecords,
    trial: BlindTrial,
    *,
    design: StudyDesign,
    gearset: PlanetaryGearSet,
    n_bootstrap: int = 1000,
    progress: Callable[[int, int], None] | None = None,
) -> BlindTrialResult:
    """Assess every later record against the baseline's calibration and score the answers.

    Parameters
    ----------
    baseline : BlindBaseline
        The calibrated baseline (:func:`blind_baseline`), of either rig.
    records : BlindRecords
        The later records (:func:`blind_records`), of either rig.
    trial : BlindTrial
        Their locations and severities.
    design : StudyDesign
        The processing the baseline was calibrated with.
    gearset : PlanetaryGearSet
        The gear set.
    n_bootstrap : int
        Bootstrap resamples of each AUC interval, >= 10.
    progress : callable, optional
        ``progress(done, total)`` after each record.

    Returns
    -------
    BlindTrialResult
        The AUC, accuracy and false-alarm tables and every record's answer.
    """
    cal = baseline.calibration
    out: list[Assessment] = []
    for i, rec in enumerate(records.recordings):
        out.append(assess(rec, cal, gearset=gearset, design=design, name=f"{records.rig} record {i}"))
        if progress is not None:
            progress(i + 1, len(records.recordings))
    return _scored(baseline, records.rig, out, records.location, records.severity, trial, n_bootstrap)


def assess_blind_records(
    baselines: Sequence[BlindBaseline],
    record_rig: str,
    trial: BlindTrial,
    *,
    design: StudyDesign,
    gearset: PlanetaryGearSet,
    n_bootstrap: int = 1000,
    progress: Callable[[int, int], None] | None = None,
) -> tuple[BlindTrialResult, ...]:
    """Draw the record rig's later records one at a time and assess each against every baseline.

    One record is in memory at a time (a rig's 68 default records hold about 240 MB together), and each is drawn
    once for all the baselines; the values are those of :func:`run_blind_trial` on :func:`blind_records`.

    Parameters
    ----------
    baselines : sequence of BlindBaseline
        The calibrated baselines, of either rig.
    record_rig : str
        The rig that draws the later records.
    trial : BlindTrial
        Their plan (:func:`blind_plan`).
    design : StudyDesign
        The processing the baselines were calibrated with.
    gearset : PlanetaryGearSet
        The gear set.
    n_bootstrap : int
        Bootstrap resamples of each AUC interval, >= 10.
    progress : callable, optional
        ``progress(done, total)`` after each record.

    Returns
    -------
    tuple of BlindTrialResult
        One per baseline, in their order.
    """
    plan = blind_plan(trial)
    out: list[list[Assessment]] = [[] for _ in baselines]
    for i, entry in enumerate(plan):
        rec = blind_later_record(record_rig, entry, trial, design=design, gearset=gearset)
        for b, got in zip(baselines, out, strict=True):
            got.append(assess(rec, b.calibration, gearset=gearset, design=design, name=f"{record_rig} record {i}"))
        if progress is not None:
            progress(i + 1, len(plan))
    loc = tuple(p[0] for p in plan)
    sev = np.array([p[1] for p in plan])
    return tuple(
        _scored(b, record_rig, got, loc, sev, trial, n_bootstrap) for b, got in zip(baselines, out, strict=True)
    )


def _scored(
    baseline: BlindBaseline,
    record_rig: str,
    out: Sequence[Assessment],
    location: Sequence[str],
    severity: FloatArray,
    trial: BlindTrial,
    n_bootstrap: int,
) -> BlindTrialResult:
    """A baseline's assessments of the later records, scored."""
    cal = baseline.calibration
    truth = np.asarray(location)
    sev = np.asarray(severity, dtype=float)
    answers = np.array([a.component for a in out])
    det = np.array([a.statistics[cal.detector] for a in out])
    healthy = truth == "none"
    shape = (len(trial.locations), len(trial.severities))
    a, lo, hi, acc = (np.full(shape, np.nan) for _ in range(4))
    rng = np.random.default_rng(np.random.SeedSequence([int(trial.seed), 3]))
    for li, loc in enumerate(trial.locations):
        for si, s in enumerate(trial.severities):
            sel = (truth == loc) & np.isclose(sev, s)
            iv = auc_interval(det[healthy], det[sel], rng=rng, n_boot=n_bootstrap)
            a[li, si], lo[li, si], hi[li, si] = iv.auc, iv.low, iv.high
            acc[li, si] = float(np.mean(answers[sel] == loc))
    return BlindTrialResult(
        calibration_rig=baseline.gearbox.rig,
        record_rig=record_rig,
        locations=tuple(trial.locations),
        severities=tuple(float(s) for s in trial.severities),
        auc=a,
        auc_low=lo,
        auc_high=hi,
        accuracy=acc,
        false_alarm_rate=float(np.mean(answers[healthy] != "none")),
        answers=tuple(str(x) for x in answers),
        detector_values=det,
        truth=tuple(str(x) for x in truth),
        severity=sev,
        offsets_rev=np.array([x.offset.offset_rev for x in out]),
        sensor_angle_rad=baseline.sensor_angle_rad,
        envelope_depth=baseline.envelope_depth,
        baseline_records=len(cal.sources),
        threshold=cal.threshold(cal.detector),
        detector=cal.detector,
        pfa=cal.pfa,
    )
