"""The detection study: FS-TAR statistics against classical condition indicators on the same averages.

Every record (healthy or with a fault of one location and severity) goes through one chain:

1. band-pass, then the carrier TSA over the planet-fault hunting period (K = 24 revolutions for
   23/24/73: a one-revolution TSA keeps 9 % of a planet fault's energy, erratum E-SG-1), the
   one-revolution TSA, and McFadden's planet and sun separation;
2. an FS-TAR(na) model of the K-revolution TSA on the periodic Fourier basis at the kinematic cycles
   (K, 2K, N K, K Z_r / Z_p; :func:`gearfault.gears.kinematics.long_average_cycles`), fitted by OLS;
3. against the healthy reference of its (SNR, speed fluctuation) cell, fitted once on its own healthy
   record: the AR(infinity) distance d(tau) (peak and mean), the variance ratio of the reference
   model's prediction errors on this record over its own, and the classical indicators of the same
   K-revolution TSA (:func:`gearfault.signals.gear_indicators`; NA4 normalised by the reference);
4. the localisation (:func:`gearfault.diagnosis.localize`) from d(tau) and the three separated-average
   witnesses, as if detected; the calibrated detection decision is made later, on the healthy
   population (:func:`summarize_study`).

Pure functions over arrays and :class:`~gearfault.signals.recording.Recording`; the stage draws the
records from the synthetic rig and writes the artefacts.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.diagnosis.design import (  # noqa: F401 (part of this API; kept apart to stay light)
    CLASSICAL_STATISTICS,
    FSTAR_STATISTICS,
    LOCATIONS,
    STATISTICS,
    StudyDesign,
)
from gearfault.diagnosis.detection import auc_interval, confusion_matrix, monotonicity, threshold_at_pfa
from gearfault.diagnosis.localization import CANDIDATES, WITNESSES, WitnessEnergies, localize, witness_energies
from gearfault.gears.kinematics import long_average_cycles, speed_ratio
from gearfault.gears.planetary import PlanetaryGearSet
from gearfault.signals import (
    Recording,
    SynchronousAverage,
    bandpass,
    gear_indicators,
    planet_separation,
    synchronous_average,
)
from gearfault.tsmodels import Basis, ar_distance, fit_fstar, prediction_errors


@dataclass(frozen=True)
class AveragedRecord:
    """The averages of one record that every statistic reads (:func:`average_record`).

    Attributes
    ----------
    long : SynchronousAverage
        The K-revolution carrier TSA of the band-passed record.
    witnesses : WitnessEnergies
        The residual energies of the planet and sun separation and of the one-revolution TSA.
    mesh_order : float
        The mesh order of the carrier TSA, Z_r per carrier revolution [1/rev].
    """

    long: SynchronousAverage
    witnesses: WitnessEnergies
    mesh_order: float


def average_record(
    recording: Recording,
    *,
    gearset: PlanetaryGearSet,
    design: StudyDesign,
    sensor_angle_rad: float,
    name: str = "record",
) -> AveragedRecord:
    """Band-pass, the K-revolution and one-revolution carrier TSAs, and planet/sun separation.

    K is ``design.long_average_revs``, or the hunting period Z_p / gcd(Z_p, Z_r). The one-revolution TSA is
    the mean of the long average's K revolutions. The tacho pulses are converted to carrier revolutions from
    whichever shaft they count (the thesis's rig has the tacho on the sun, input, shaft).

    Parameters
    ----------
    recording : Recording
        The record, with tacho pulses as its speed reference.
    gearset : PlanetaryGearSet
        Its gear set (tooth counts, planets and their angles).
    design : StudyDesign
        Gives the band-pass edges, ``samples_per_rev`` and ``long_average_revs``.
    sensor_angle_rad : float
        The carrier angle (from the first tacho pulse) at which planet 0 passes the sensor [rad].
    name : str
        Name of the record in error messages.

    Returns
    -------
    AveragedRecord
        The long TSA and the witness energies.

    Raises
    ------
    InputError
        If the recording's speed reference is not tacho pulses, or the band-pass, the averaging or the
        separation refuses the record.
    """
    if recording.speed is None or recording.speed.kind != "pulses":
        raise InputError(f"{name}: the study needs tacho pulses (a sun-shaft tacho)")
    zs, zp, zr = gearset.n_teeth_sun, gearset.n_teeth_planet, gearset.n_teeth_ring
    k = design.long_average_revs or zp // int(np.gcd(zp, zr))
    x = bandpass(
        recording.signal,
        fs_hz=recording.fs_hz,
        low_hz=design.bandpass_low_hz,
        high_hz=design.bandpass_high_hz,
        name=name,
    )
    carrier = recording.speed.on_shaft("carrier", ratio=speed_ratio(gearset, recording.speed.shaft, "carrier"))
    kw = dict(fs_hz=recording.fs_hz, speed=carrier, name=name)
    long = synchronous_average(x, samples_per_rev=design.samples_per_rev, revs_per_average=k, **kw)
    spr = design.samples_per_rev
    # the one-revolution TSA of the same 2K... revolutions: the mean of the long average's K revolutions
    one = SynchronousAverage(
        average=long.average.reshape(k, spr).mean(axis=0),
        angle_rev=np.arange(spr) / spr,
        n_averages=long.n_averages * k,
        samples_per_rev=spr,
        revs_per_average=1,
    )
    n_pl = gearset.n_planets
    sep = planet_separation(
        x,
        n_teeth_sun=zs,
        n_teeth_planet=zp,
        n_teeth_ring=zr,
        planet_angles_rad=gearset.planet_angles,
        sensor_angle_rad=sensor_angle_rad,
        samples_per_tooth=16,
        **kw,
    )
    return AveragedRecord(
        long=long,
        witnesses=witness_energies(sep.planet_residuals(), sep.sun_residual(), one, n_teeth_ring=zr, n_planets=n_pl),
        mesh_order=float(zr),
    )


def _model_basis(gearset: PlanetaryGearSet, revs: int) -> Basis:
    return Basis.fourier_at(long_average_cycles(revs, gearset.n_planets, gearset.n_teeth_ring, gearset.n_teeth_planet))


@dataclass(frozen=True)
class HealthyReference:
    """What a cell's healthy reference records give every other record of the cell (:func:`healthy_reference`).

    Attributes
    ----------
    a : ndarray, shape (na, N)
        The mean AR trajectories of the reference models [-], N the samples of the long TSA.
    residual_variance : float
        Mean square of the prediction errors of ``a`` on each reference record, averaged over the records
        [(signal unit)^2].
    witnesses : WitnessEnergies
        The records' witness energies, averaged.
    residual : ndarray, shape (N,)
        Residual signal of the first reference record's long TSA [signal unit]: the history that
        normalises NA4.
    structure : str
        The models' structure and their number, e.g. ``"FS-TAR(24)[9,1], mean of 4 healthy record(s)"``.
    """

    a: FloatArray
    residual_variance: float
    witnesses: WitnessEnergies
    residual: FloatArray
    structure: str


def healthy_reference(
    averaged: AveragedRecord | Sequence[AveragedRecord], *, gearset: PlanetaryGearSet, design: StudyDesign
) -> HealthyReference:
    """The FS-TAR model of one or more healthy records and their residual energies.

    With several records the AR trajectories are the mean of their models' (each fitted alone, by OLS on
    the periodic Fourier basis at the kinematic cycles), which divides the reference's estimation noise in
    d(tau) by the square root of their number; the energies are means, and the residual variance is the mean
    square of the mean model's prediction errors on each record, averaged over the records.

    Parameters
    ----------
    averaged : AveragedRecord or sequence of AveragedRecord
        The healthy records, averaged alike.
    gearset : PlanetaryGearSet
        The gear set (the model basis and the sidebands of the residual).
    design : StudyDesign
        Gives the AR order ``na``.

    Returns
    -------
    HealthyReference
        The reference every record of the cell is compared with.

    Raises
    ------
    InputError
        If no record is given, the records' averages differ in length, or a model cannot be fitted.
    """
    recs = [averaged] if isinstance(averaged, AveragedRecord) else list(averaged)
    if not recs:
        raise InputError("healthy_reference: give one or more healthy averaged records")
    sizes = {r.long.average.size for r in recs}
    if len(sizes) != 1:
        raise InputError(f"healthy reference records have different lengths {sorted(sizes)}: average them alike")
    basis = _model_basis(gearset, recs[0].long.revs_per_average)
    models = [
        fit_fstar(r.long.average, na=design.na, basis=basis, variance="ols", solver="normal", name="reference")
        for r in recs
    ]
    a = np.mean([m.a for m in models], axis=0)
    var = float(np.mean([np.nanmean(prediction_errors(a, r.long.average) ** 2) for r in recs]))
    return HealthyReference(
        a=a,
        residual_variance=var,
        witnesses=WitnessEnergies(
            planet_residual_energy=np.mean([r.witnesses.planet_residual_energy for r in recs], axis=0),
            sun_residual_energy=float(np.mean([r.witnesses.sun_residual_energy for r in recs])),
            one_rev_difference_energy=float(np.mean([r.witnesses.one_rev_difference_energy for r in recs])),
        ),
        residual=recs[0].long.residual(mesh_order=recs[0].mesh_order, n_sidebands=gearset.n_planets),
        structure=f"{models[0].structure}, mean of {len(models)} healthy record(s)",
    )


@dataclass(frozen=True)
class RecordResult:
    """The statistics of one record and where it would be localised if detected (:func:`record_statistics`).

    Attributes
    ----------
    statistics : dict of str to float
        Every statistic of :data:`STATISTICS`.
    localized : str
        The component :func:`~gearfault.diagnosis.localize` names, as if detected.
    confidence : float
        Its confidence, in [0, 1].
    decided_by : str
        What decided, in words.
    witnesses : dict of str to float
        The witness ratios against the reference (:meth:`WitnessEnergies.ratios`).
    """

    statistics: dict[str, float]
    localized: str
    confidence: float
    decided_by: str
    witnesses: dict[str, float] = field(default_factory=dict)


def record_statistics(
    averaged: AveragedRecord, reference: HealthyReference, *, gearset: PlanetaryGearSet, design: StudyDesign
) -> RecordResult:
    """Every statistic of :data:`STATISTICS` for one record against its cell's healthy reference.

    The record's FS-TAR model (fitted as the reference's) gives d(tau) from the reference; its peak and mean
    are two statistics, and the mean square of the reference model's prediction errors on the record, over
    the reference's own, is the third. The classical indicators are those of the long TSA.

    Parameters
    ----------
    averaged : AveragedRecord
        The record (:func:`average_record`).
    reference : HealthyReference
        Its cell's reference (:func:`healthy_reference`).
    gearset : PlanetaryGearSet
        The gear set.
    design : StudyDesign
        Gives the AR order ``na``.

    Returns
    -------
    RecordResult
        The statistics and the localisation.

    Raises
    ------
    InputError
        If the model cannot be fitted or the record's average does not match the reference's length.
    """
    x = averaged.long.average
    revs = averaged.long.revs_per_average
    model = fit_fstar(
        x, na=design.na, basis=_model_basis(gearset, revs), variance="ols", solver="normal", name="record"
    )
    d = ar_distance((reference.a, None), model)
    e = prediction_errors(reference.a, x, name="record")
    ind = gear_indicators(
        averaged.long, mesh_order=averaged.mesh_order, n_sidebands=gearset.n_planets, history=(reference.residual,)
    )
    stats = {
        "fstar_distance_peak": float(np.nanmax(d.distance)),
        "fstar_distance_mean": float(np.nanmean(d.distance)),
        "fstar_variance_ratio": float(np.nanmean(e**2) / reference.residual_variance),
        **{k: float(getattr(ind, k)) for k in CLASSICAL_STATISTICS},
    }
    witnesses = averaged.witnesses.ratios(reference.witnesses)
    loc = localize(
        d.distance,
        n_teeth_sun=gearset.n_teeth_sun,
        n_teeth_planet=gearset.n_teeth_planet,
        n_teeth_ring=gearset.n_teeth_ring,
        n_planets=gearset.n_planets,
        revolutions=revs,
        witnesses=witnesses,
        detected=True,
    )
    return RecordResult(stats, loc.component, loc.confidence, loc.decided_by, witnesses)


@dataclass(frozen=True)
class StudyRecords:
    """The per-record table of a detection study (or of one of its jobs): one entry per record.

    Attributes
    ----------
    group : ndarray of str
        "healthy" or the fault location.
    severity : ndarray
        0 for healthy records.
    replicate : ndarray of int
        Number of each record within its cell, group and severity.
    cell : ndarray of int
        Index of each record's cell in :attr:`StudyDesign.cells`.
    statistics : dict of str to ndarray
        Every statistic of :data:`STATISTICS`.
    localized : ndarray of str
        The component each record would be localised to if detected.
    confidence : ndarray
        The localisation's confidence, in [0, 1].
    decided_by : ndarray of str
        What decided each localisation, in words.
    witnesses : dict of str to ndarray
        The witness ratios (:data:`gearfault.diagnosis.localization.WITNESSES`).
    """

    group: np.ndarray
    severity: FloatArray
    replicate: np.ndarray
    cell: np.ndarray
    statistics: dict[str, FloatArray]
    localized: np.ndarray
    confidence: FloatArray
    decided_by: np.ndarray
    witnesses: dict[str, FloatArray]

    @classmethod
    def of(
        cls,
        results: Sequence[RecordResult],
        *,
        group: Sequence[str],
        severity: Sequence[float],
        replicate: Sequence[int],
        cell: Sequence[int],
    ) -> StudyRecords:
        """The table of ``results`` and each record's group, severity, replicate and cell.

        Parameters
        ----------
        results : sequence of RecordResult
            One per record.
        group : sequence of str
            "healthy" or the fault location of each record.
        severity : sequence of float
            Severity of each record [-], 0 for healthy ones.
        replicate, cell : sequence of int
            Replicate number and cell index of each record.

        Returns
        -------
        StudyRecords
            The table; the lengths of the sequences are not checked against each other.
        """
        return cls(
            group=np.array(list(group), dtype=str),
            severity=np.array(list(severity), dtype=float),
            replicate=np.array(list(replicate), dtype=np.int32),
            cell=np.array(list(cell), dtype=np.int32),
            statistics={k: np.array([r.statistics[k] for r in results], dtype=float) for k in STATISTICS},
            localized=np.array([r.localized for r in results], dtype=str),
            confidence=np.array([r.confidence for r in results], dtype=float),
            decided_by=np.array([r.decided_by for r in results], dtype=str),
            witnesses={k: np.array([r.witnesses[k] for r in results], dtype=float) for k in WITNESSES},
        )

    @classmethod
    def concatenate(cls, parts: Sequence[StudyRecords]) -> StudyRecords:
        """The records of several jobs, in order.

        Parameters
        ----------
        parts : sequence of StudyRecords
            The jobs' tables.

        Returns
        -------
        StudyRecords
            One table of all their records.

        Raises
        ------
        InputError
            If ``parts`` is empty.
        """
        if not parts:
            raise InputError("StudyRecords.concatenate: no parts")

        def cat(get: Callable[[StudyRecords], np.ndarray]) -> np.ndarray:
            return np.concatenate([get(p) for p in parts])

        return cls(
            group=cat(lambda p: p.group),
            severity=cat(lambda p: p.severity),
            replicate=cat(lambda p: p.replicate),
            cell=cat(lambda p: p.cell),
            statistics={k: cat(lambda p, k=k: p.statistics[k]) for k in parts[0].statistics},
            localized=cat(lambda p: p.localized),
            confidence=cat(lambda p: p.confidence),
            decided_by=cat(lambda p: p.decided_by),
            witnesses={k: cat(lambda p, k=k: p.witnesses[k]) for k in parts[0].witnesses},
        )


@dataclass(frozen=True)
class StudySummary:
    """Detection quality over the study (:func:`summarize_study`).

    Arrays are indexed (statistic, cell, location, severity) for ``auc*`` and ``detection_rate``,
    (statistic, cell) for ``threshold`` and ``false_alarm_rate``, (statistic, cell, location) for
    ``monotonicity``, and (severity, truth, predicted) over :data:`~gearfault.diagnosis.localization.CANDIDATES`
    for ``confusion`` (the healthy population is in every severity's "none" row). ``accuracy`` is (severity,
    location). ``auc*`` and ``detection_rate`` are NaN where a combination has fewer than 2 finite faulty
    values, ``accuracy`` where it has no record.

    Attributes
    ----------
    statistics : tuple of str
        The statistics, in the order of the first axis.
    cells : tuple of tuple of float
        (SNR [dB], speed fluctuation [-]) of each cell.
    locations : tuple of str
        The fault locations.
    severities : tuple of float
        The fault severities [-].
    auc : ndarray
        AUC of the faulty records against the cell's healthy population [-].
    auc_low : ndarray
        Lower end of its bootstrap interval [-].
    auc_high : ndarray
        Upper end of its bootstrap interval [-].
    detection_rate : ndarray
        Share of faulty records above the cell's threshold [-].
    threshold : ndarray
        The cell's threshold at ``pfa``, in the statistic's unit.
    monotonicity : ndarray
        Spearman correlation of the statistic with severity, the healthy records at severity 0 included.
    confusion : ndarray of int
        Localisation counts, all cells pooled, with the detection decision of ``detector``.
    accuracy : ndarray
        The share of faulty records localised to their true component, cells pooled (not detected counts as
        wrong).
    false_alarm_rate : ndarray
        Share of the healthy records above the threshold [-].
    detector : str
        The statistic that decided detection for the localisation.
    goals : dict
        The study's three goals, measured: ``*_met`` flags (0 or 1) with the numbers behind them.
    """

    statistics: tuple[str, ...]
    cells: tuple[tuple[float, float], ...]
    locations: tuple[str, ...]
    severities: tuple[float, ...]
    auc: FloatArray
    auc_low: FloatArray
    auc_high: FloatArray
    detection_rate: FloatArray
    threshold: FloatArray
    monotonicity: FloatArray
    confusion: np.ndarray
    accuracy: FloatArray
    false_alarm_rate: FloatArray
    detector: str
    goals: dict[str, object] = field(default_factory=dict)


def summarize_study(
    statistics: Mapping[str, FloatArray],
    *,
    group: Sequence[str],
    severity: FloatArray,
    cell: Sequence[int],
    localized: Sequence[str],
    design: StudyDesign,
    detector: str | None = None,
    rng: np.random.Generator,
) -> StudySummary:
    """AUC with bootstrap intervals, detection rate at ``design.pfa``, monotonicity, and the localisation
    confusion matrix with the detection decision of ``detector`` at its calibrated threshold.

    A record counts as detected when its ``detector`` value is above its cell's threshold; a record not
    detected is localised to "none".

    Parameters
    ----------
    statistics : mapping of str to ndarray, shape (n,)
        Each statistic's value for every record.
    group : sequence of str
        "healthy" or the fault location of each record.
    severity : ndarray, shape (n,)
        Severity of each record [-], 0 for healthy records; matched to ``design.severities``.
    cell : sequence of int
        Index of each record's cell in ``design.cells``.
    localized : sequence of str
        Where each record would be localised if detected (:attr:`RecordResult.localized`).
    design : StudyDesign
        The cells, locations, severities, ``pfa``, ``n_bootstrap`` and the goals' severities.
    detector : str, optional
        The statistic that decides detection; default ``design.detector``.
    rng : numpy.random.Generator
        Source of the bootstrap resamples.

    Returns
    -------
    StudySummary
        The detection quality and the goals.

    Raises
    ------
    InputError
        If ``rng`` is not a Generator, an array's length differs from ``group``'s, ``detector`` is not among
        the statistics, a cell has fewer than 2 finite healthy values or too few for ``design.pfa``, or a
        monotonicity has fewer than 3 values.
    """
    if not isinstance(rng, np.random.Generator):
        raise InputError(f"rng = {rng!r}: pass a numpy.random.Generator")
    grp = np.asarray(group, dtype=str)
    sev = np.asarray(severity, dtype=float)
    cel = np.asarray(cell, dtype=int)
    loc_pred = np.asarray(localized, dtype=str)
    n = grp.size
    for name, arr in (("severity", sev), ("cell", cel), ("localized", loc_pred)):
        if arr.shape != (n,):
            raise InputError(f"{name} has shape {arr.shape}; expected ({n},) like group")
    names = tuple(statistics)
    detector = design.detector if detector is None else detector
    if detector not in names:
        raise InputError(f"detector = {detector!r}: not among the statistics {list(names)}")
    cells = tuple(design.cells)
    locs, sevs = tuple(design.locations), tuple(design.severities)
    shape = (len(names), len(cells), len(locs), len(sevs))
    a, lo, hi, dr = (np.full(shape, np.nan) for _ in range(4))
    thr = np.full((len(names), len(cells)), np.nan)
    far = np.full((len(names), len(cells)), np.nan)
    mono = np.full((len(names), len(cells), len(locs)), np.nan)
    for si, name in enumerate(names):
        v = np.asarray(statistics[name], dtype=float)
        if v.shape != (n,):
            raise InputError(f"statistic {name!r} has shape {v.shape}; expected ({n},)")
        for ci in range(len(cells)):
            healthy = v[(grp == "healthy") & (cel == ci)]
            healthy = healthy[np.isfinite(healthy)]
            if healthy.size < 2:
                raise InputError(
                    f"cell {ci} {cells[ci]}: {healthy.size} healthy records; the study needs its population"
                )
            thr[si, ci] = threshold_at_pfa(healthy, design.pfa)
            far[si, ci] = float(np.mean(healthy > thr[si, ci]))
            for li, loc in enumerate(locs):
                sel_loc = (grp == loc) & (cel == ci)
                for ki, s in enumerate(sevs):
                    f = v[sel_loc & np.isclose(sev, s)]
                    f = f[np.isfinite(f)]
                    if f.size < 2:
                        continue
                    iv = auc_interval(healthy, f, rng=rng, n_boot=design.n_bootstrap)
                    a[si, ci, li, ki], lo[si, ci, li, ki], hi[si, ci, li, ki] = iv.auc, iv.low, iv.high
                    dr[si, ci, li, ki] = float(np.mean(f > thr[si, ci]))
                both = ((grp == "healthy") | (grp == loc)) & (cel == ci) & np.isfinite(v)
                mono[si, ci, li] = monotonicity(sev[both], v[both])
    # localisation: detected records take their localisation, the rest "none"
    di = names.index(detector)
    det = np.zeros(n, dtype=bool)
    v = np.asarray(statistics[detector], dtype=float)
    for ci in range(len(cells)):
        sel = cel == ci
        det[sel] = v[sel] > thr[di, ci]
    predicted = np.where(det, loc_pred, "none")
    truth = np.where(grp == "healthy", "none", grp)
    conf = np.zeros((len(sevs), len(CANDIDATES), len(CANDIDATES)), dtype=int)
    acc = np.full((len(sevs), len(locs)), np.nan)
    for ki, s in enumerate(sevs):
        sel = (grp == "healthy") | np.isclose(sev, s)
        conf[ki] = confusion_matrix(list(truth[sel]), list(predicted[sel]), CANDIDATES)
        for li, loc in enumerate(locs):
            f = (grp == loc) & np.isclose(sev, s)
            if np.any(f):
                acc[ki, li] = float(np.mean(predicted[f] == loc))
    return StudySummary(
        statistics=names,
        cells=cells,
        locations=locs,
        severities=sevs,
        auc=a,
        auc_low=lo,
        auc_high=hi,
        detection_rate=dr,
        threshold=thr,
        monotonicity=mono,
        confusion=conf,
        accuracy=acc,
        false_alarm_rate=far,
        detector=detector,
        goals=_goals(names, a, acc, sevs, design),
    )


def _goals(
    names: tuple[str, ...], a: FloatArray, acc: FloatArray, sevs: tuple[float, ...], design: StudyDesign
) -> dict[str, object]:
    """The study's three goals, measured: met or not, with the numbers behind the answer.

    AUCs are the worst (SNR, fluctuation) cell's. The distance goal is given for the peak and the mean of
    d(tau); "FS-TAR beats every classical indicator at the lowest severity" compares, per location, the
    best FS-TAR statistic with the best classical one.
    """
    sv = np.asarray(sevs)
    moderate = sv >= design.moderate_severity - 1e-12
    severe = sv >= design.severe_severity - 1e-12
    worst = np.nanmin(a, axis=1)  # (statistic, location, severity)
    out: dict[str, object] = {}
    for stat in ("fstar_distance_peak", "fstar_distance_mean"):
        if stat in names and np.any(moderate):
            v = float(np.nanmin(worst[names.index(stat)][:, moderate]))
            out[f"auc_{stat}_from_moderate_min"] = v
            out[f"auc_{stat}_from_moderate_met"] = int(v >= 0.95)
    min_acc = float(np.nanmin(acc[severe])) if np.any(severe) else float("nan")
    out["accuracy_from_severe_min"] = min_acc
    out["accuracy_from_severe_met"] = int(min_acc >= 0.95)
    fstar = [i for i, n in enumerate(names) if n in FSTAR_STATISTICS]
    classical = [i for i, n in enumerate(names) if n in CLASSICAL_STATISTICS]
    beats = []
    for li, loc in enumerate(design.locations):
        if not fstar or not classical:
            continue
        bf = int(fstar[int(np.nanargmax(worst[fstar, li, 0]))])
        bc = int(classical[int(np.nanargmax(worst[classical, li, 0]))])
        out[f"lowest_severity_{loc}_best_fstar"] = f"{names[bf]} {worst[bf, li, 0]:.3f}"
        out[f"lowest_severity_{loc}_best_classical"] = f"{names[bc]} {worst[bc, li, 0]:.3f}"
        beats.append(bool(worst[bf, li, 0] > worst[bc, li, 0]))
    out["fstar_beats_classical_at_lowest_met"] = int(bool(beats) and all(beats))
    return out
