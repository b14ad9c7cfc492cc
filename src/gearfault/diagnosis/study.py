"""The detection study: FS-TAR statistics against classical condition indicators on the same averages.

Every record (healthy or with a fault of one location and severity) goes through one chain:

1. band-pass, then the carrier TSA over the planet-fault hunting period (K = 24 revolutions for
   23/24/73: a one-revolution TSA keeps 9 % of a planet fault's energy, erratum E-SG-1), the
   one-revolution TSA, and McFadden's planet and sun separation;
2. an FS-TAR(na) model of the K-revolution TSA on the periodic Fourier basis at the kinematic cycles
   (K, 2K, N K, K Z_r / Z_p; :func:`gearfault.gears.kinematics.long_average_cycles`), fitted by OLS;
3. against the healthy reference of its (SNR, speed fluctuation) cell, fitted once on its own healthy
   record: the AR(infinity) distance d(tau) (peak and mean), the variance ratio of the reference
   model's prediction errors on this record over its own, the classical indicators of the same
   K-revolution TSA (:func:`gearfault.signals.gear_indicators`; NA4 normalised by the reference), and the rise of
   its low-order spectrum over the reference's (:func:`low_order_rise`);
4. the localisation (:func:`gearfault.diagnosis.localize`) from d(tau) and the three separated-average
   witnesses, as if detected; the calibrated detection decision, and the location by the witnesses against
   the healthy population, are made later (:func:`gearfault.diagnosis.summary.summarize_study`).

Pure functions over arrays and :class:`~gearfault.signals.recording.Recording`; the stage draws the
records from the synthetic rig and writes the artefacts.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.diagnosis.design import (  # noqa: F401 (part of this API; kept apart to stay light)
    CLASSICAL_STATISTICS,
    FSTAR_STATISTICS,
    LOCATIONS,
    SPECTRUM_STATISTICS,
    STATISTICS,
    WITNESS_STATISTICS,
    StudyDesign,
)
from gearfault.diagnosis.localization import WitnessEnergies, localize, witness_energies
from gearfault.gears.kinematics import long_average_cycles, speed_ratio
from gearfault.gears.planetary import PlanetaryGearSet
from gearfault.signals import (
    Recording,
    SpeedReference,
    SynchronousAverage,
    bandpass,
    gear_indicators,
    planet_separation,
    synchronous_average,
)
from gearfault.tsmodels import Basis, ar_distance, fit_fstar, prediction_errors


def carrier_reference(speed: SpeedReference, gearset: PlanetaryGearSet) -> SpeedReference:
    """A speed reference carried to the carrier (unchanged when it counts the carrier already).

    Parameters
    ----------
    speed : SpeedReference
        A reference on any shaft of ``gearset``.
    gearset : PlanetaryGearSet
        Gives the speed ratio (:func:`gearfault.gears.kinematics.speed_ratio`).

    Returns
    -------
    SpeedReference
        The reference counting carrier revolutions.
    """
    if speed.shaft == "carrier":
        return speed
    return speed.on_shaft("carrier", ratio=speed_ratio(gearset, speed.shaft, "carrier"))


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
        The record, with a speed reference (tacho pulses on any shaft, a nominal speed or a sampled angle).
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
        If the recording has no speed reference, or the band-pass, the averaging or the
        separation refuses the record.
    """
    if recording.speed is None:
        raise InputError(f"{name}: the record needs a speed reference (tacho pulses, a nominal speed or an angle)")
    zs, zp, zr = gearset.n_teeth_sun, gearset.n_teeth_planet, gearset.n_teeth_ring
    k = design.long_average_revs or zp // int(np.gcd(zp, zr))
    x = bandpass(
        recording.signal,
        fs_hz=recording.fs_hz,
        low_hz=design.bandpass_low_hz,
        high_hz=design.bandpass_high_hz,
        name=name,
    )
    carrier = carrier_reference(recording.speed, gearset)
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
    low_order_power : ndarray, shape (J,)
        Mean power of the records' long TSA at the low orders (:func:`low_order_power`) [(signal unit)^2].
    """

    a: FloatArray
    residual_variance: float
    witnesses: WitnessEnergies
    residual: FloatArray
    structure: str
    low_order_power: FloatArray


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
        low_order_power=np.mean([low_order_power(r.long, gearset) for r in recs], axis=0),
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


def witness_peak(witnesses: Mapping[str, float]) -> float:
    """The largest witness ratio: the detection statistic :data:`WITNESS_STATISTICS` names.

    Parameters
    ----------
    witnesses : mapping of str to float
        The witness ratios of a record [-] (:meth:`WitnessEnergies.ratios`).

    Returns
    -------
    float
        The largest finite ratio [-]; NaN when none is finite (a reference without the witnesses' energies).

    Examples
    --------
    >>> witness_peak({"planet": 1.2, "sun": 43.0, "ring": float("nan")})
    43.0
    """
    v = np.array([float(x) for x in witnesses.values()], dtype=float)
    v = v[np.isfinite(v)]
    return float(v.max()) if v.size else float("nan")


def low_order_power(average: SynchronousAverage, gearset: PlanetaryGearSet) -> FloatArray:
    """Power of a K-revolution carrier TSA at its low orders: j / K, j = 1 .. K (Z_r - N_p) - 1.

    The band ends below Z_r - N_p, the lowest of the first mesh harmonic's sidebands that the regular signal keeps
    (:meth:`~gearfault.signals.SynchronousAverage.regular` with N_p sidebands), so it holds the carrier orders and
    the planet-pass rate N_p and its multiples, not the meshing. A gearbox whose housing carries a fault as a
    change of the planet-pass modulation puts it here: on the dynamic rig, a ring fault's lines are at orders 9,
    12, 15 ... and a sun fault's at 3 +- 1/K and 6 +- 1/K, while the analytic rig puts its faults beside the mesh
    harmonics.

    Parameters
    ----------
    average : SynchronousAverage
        A carrier TSA over K revolutions (``revs_per_average``).
    gearset : PlanetaryGearSet
        Gives Z_r and N_p.

    Returns
    -------
    ndarray, shape (K (Z_r - N_p) - 1,)
        |DFT|^2 / n^2 of the mean-free average at orders j / K [(signal unit)^2]; fewer lines when the average's
        Nyquist order is lower.
    """
    x = np.asarray(average.average, dtype=float)
    k = int(average.revs_per_average)
    n_lines = k * (gearset.n_teeth_ring - gearset.n_planets) - 1
    spec = np.fft.rfft(x - np.mean(x))[1 : n_lines + 1]
    return (np.abs(spec) / x.size) ** 2


def low_order_rise(power: FloatArray, reference_power: FloatArray, *, revs: int) -> float:
    """Mean relative power rise of the low-order lines over the healthy reference: the statistic ``low_order_rise``.

    mean_j (P_j - R_j) / L_j, with R the reference's mean power per line and L its local level, R averaged over
    one carrier order (``revs`` lines, reflected at the ends; :func:`scipy.ndimage.uniform_filter1d`). A healthy
    record gives about 0 whatever its spectrum's shape; lines a fault adds raise it, wherever they fall in the
    band; no line's phase enters, so the record's start angle does not matter.

    Parameters
    ----------
    power : ndarray, shape (J,)
        The record's :func:`low_order_power` [(signal unit)^2].
    reference_power : ndarray, shape (J,)
        The reference's (:attr:`HealthyReference.low_order_power`).
    revs : int
        Carrier revolutions of the average, K: lines per carrier order.

    Returns
    -------
    float
        The rise [-]; NaN when the reference has no low-order power (a zero reference).

    Raises
    ------
    InputError
        If the two have different lengths (averages of different lengths or gear sets).

    Examples
    --------
    >>> import numpy as np
    >>> low_order_rise(np.full(48, 2.0), np.ones(48), revs=24)
    1.0
    """
    d = _relative_deviation(power, reference_power, revs=revs)
    return float(np.nanmean(d)) if np.any(np.isfinite(d)) else float("nan")


def _relative_deviation(power: FloatArray, reference_power: FloatArray, *, revs: int) -> FloatArray:
    """(P - R) / L per low-order line (last axis), NaN where the reference's local level L is not positive."""
    p = np.asarray(power, dtype=float)
    r = np.asarray(reference_power, dtype=float)
    if p.shape[-1:] != r.shape:
        raise InputError(
            f"low-order power of {p.shape[-1] if p.ndim else 0} lines against a reference of {r.size}: average the "
            "record and the reference over the same revolutions, with the same gear set"
        )
    import scipy.ndimage  # imported where used (docs/CONVENTIONS.md, Imports)

    size = max(1, int(revs)) | 1  # odd, about one carrier order
    level = scipy.ndimage.uniform_filter1d(r, size=min(size, max(1, r.size)), mode="reflect")
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(level > 0, (p - r) / np.where(level > 0, level, 1.0), np.nan)


def low_order_spread(powers: FloatArray, reference_power: FloatArray, *, revs: int) -> FloatArray:
    """How much healthy segments' low-order lines scatter about the reference, line by line.

    s_j^2 = (sum_i D_ij^2 + V_j) / (n + 1), with D_ij = (P_ij - R_j) / L_j the relative deviation of segment i at
    line j (:func:`low_order_rise`'s terms) and V_j the median over two carrier orders (2 K + 1 lines, reflected at
    the ends) of the segments' mean D^2: the n segments' own scatter at the line, with one more segment's worth at
    the neighbouring lines' typical level, so that a line where few segments happened to agree is not taken as
    exact. Lines a healthy gearbox holds steadily (planet-pass harmonics) get a small spread, lines where it wanders
    (sidebands of the planet-pass rate, the lowest orders under speed fluctuation) a large one.

    Parameters
    ----------
    powers : ndarray, shape (n, J)
        The healthy segments' :func:`low_order_power`, n >= 1, none of them in the reference [(signal unit)^2].
    reference_power : ndarray, shape (J,)
        The reference's (:attr:`HealthyReference.low_order_power`).
    revs : int
        Carrier revolutions of the average, K.

    Returns
    -------
    ndarray, shape (J,)
        s_j [-]; NaN where the reference has no local level.

    Raises
    ------
    InputError
        If no segment is given or the lengths differ.

    Examples
    --------
    >>> import numpy as np
    >>> s = low_order_spread(np.array([[2.0] * 48, [0.0] * 48]), np.ones(48), revs=24)
    >>> float(s[0])
    1.0
    """
    d = _relative_deviation(np.atleast_2d(np.asarray(powers, dtype=float)), reference_power, revs=revs)
    if d.ndim != 2 or d.shape[0] < 1:
        raise InputError("low_order_spread: give the low-order power of one or more healthy segments")
    import scipy.ndimage  # imported where used (docs/CONVENTIONS.md, Imports)

    ss = np.sum(d**2, axis=0)
    v = ss / d.shape[0]
    ok = np.isfinite(v)
    if not np.any(ok):
        return np.full(v.shape, np.nan)
    size = (2 * max(1, int(revs))) | 1
    # the median, not the mean, of the neighbours: a strong line's scatter would lift every line beside it
    local = scipy.ndimage.median_filter(np.where(ok, v, np.median(v[ok])), size=min(size, v.size), mode="reflect")
    return np.where(ok, np.sqrt((ss + local) / (d.shape[0] + 1)), np.nan)


def low_order_deviation(power: FloatArray, reference_power: FloatArray, spread: FloatArray, *, revs: int) -> float:
    """Mean squared deviation of the low-order lines from the reference, each in the healthy segments' own spread
    there: the statistic ``low_order_deviation`` of a calibrated assessment.

    mean_j (D_j / s_j)^2, with D_j = (P_j - R_j) / L_j (:func:`low_order_rise`'s terms) and s the healthy
    segments' spread (:func:`low_order_spread`). A healthy record gives about 1. A fault that adds or removes power
    at a few lines where the healthy gearbox is steady raises it far more than the mean rise, which lines that
    wander in every healthy record (and lines of the record's overall level) swamp; no phase enters. In the blind
    trial on the dynamic rig (10 dB, 3 reference segments, 10 for the spread), it separated planet and sun faults
    of severity 0.6 from healthy records with an AUC of 0.96 and 1.00, against the mean rise's 0.74 and 0.77.

    Parameters
    ----------
    power : ndarray, shape (J,)
        The record's :func:`low_order_power` [(signal unit)^2].
    reference_power : ndarray, shape (J,)
        The reference's.
    spread : ndarray, shape (J,)
        :func:`low_order_spread` of healthy segments other than the record [-].
    revs : int
        Carrier revolutions of the average, K.

    Returns
    -------
    float
        The deviation [-]; NaN when no line has a positive spread.

    Raises
    ------
    InputError
        If the lengths differ.

    Examples
    --------
    >>> import numpy as np
    >>> low_order_deviation(np.full(48, 3.0), np.ones(48), np.full(48, 2.0), revs=24)
    1.0
    """
    d = _relative_deviation(power, reference_power, revs=revs)
    s = np.asarray(spread, dtype=float)
    if s.shape != d.shape:
        raise InputError(
            f"low-order spread of {s.size} lines against a record of {d.size}: calibrate and assess with the same "
            "averaging and gear set"
        )
    ok = np.isfinite(d) & np.isfinite(s) & (s > 0)
    return float(np.mean((d[ok] / s[ok]) ** 2)) if np.any(ok) else float("nan")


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
    witnesses = averaged.witnesses.ratios(reference.witnesses)
    stats = {
        "fstar_distance_peak": float(np.nanmax(d.distance)),
        "fstar_distance_mean": float(np.nanmean(d.distance)),
        "fstar_variance_ratio": float(np.nanmean(e**2) / reference.residual_variance),
        **{k: float(getattr(ind, k)) for k in CLASSICAL_STATISTICS},
        "witness_peak": witness_peak(witnesses),
        "low_order_rise": low_order_rise(low_order_power(averaged.long, gearset), reference.low_order_power, revs=revs),
    }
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
