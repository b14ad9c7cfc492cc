"""Detection calibrated on the user's own healthy data: null distributions, p-values and decisions at a
false-alarm probability, and a localisation that says how sure it is.

A fixed threshold suits the rig it was tuned on and no other: the FS-TAR distance, the variance ratio and the
classical indicators all scale with the gearbox, the sensor, the noise and the speed. Here the healthy data
set the scale:

1. Every healthy recording is cut into disjoint segments of 2 K carrier revolutions (K the planet-fault
   hunting period; the K-revolution TSA needs two periods), each with its own carrier angle from the
   recording's speed reference, so every segment starts at a whole carrier revolution.
2. The first ``n_reference`` segments make the reference (:func:`~gearfault.diagnosis.study.healthy_reference`:
   the mean FS-TAR model and the witness energies); every other healthy segment is measured against it
   (:func:`~gearfault.diagnosis.study.record_statistics`) and gives one draw of the null distribution of
   every statistic and every witness.
3. A record to assess is cut the same way; each statistic is the median over its segments, and its p-value is
   (1 + #{null >= value}) / (1 + n_null). The median of m null draws exceeds a high quantile of one draw no
   more often than one draw does, so the decision at PFA p (p-value <= p) raises false alarms at most at p.
4. A statistic of :data:`~gearfault.diagnosis.design.CALIBRATED_STATISTICS` needs the null segments themselves,
   not only the reference: ``low_order_deviation`` standardises each low-order line by the null segments' spread
   at that line (:func:`~gearfault.diagnosis.study.low_order_deviation`). Each null segment's own value takes the
   spread of the other null segments (leave one out), so that it is measured as a later record is, by segments it
   is not among.
   ``combined`` is one detector from several: the largest of the low-order deviation's and each localisation
   witness's scores beyond their own nulls (:func:`combined_parts`,
   :func:`~gearfault.diagnosis.detection.combined_score`), so that every component's evidence counts in its own
   healthy spread. Its p-value is conformal (:func:`~gearfault.diagnosis.detection.combined_p_value`): every null
   segment is scored against the others and the record, as the record is against them, so that it allows for
   taking the largest of several and an outlying healthy segment does not set it. With few null segments the
   largest of several heavy-tailed healthy scores still sets the bar (:meth:`Calibration.null_size_advice`).
   The calibration's null of ``combined`` (each null segment against the others alone) and its threshold are
   what a record would be compared with were it not scored in; they are shown, but the assessment decides by
   the conformal p-value.
5. A p below 1 / (1 + n_null) cannot be resolved: asking for one is an error that says how much more healthy
   data it needs, and the smallest PFA the data support.

Localisation reads the three witnesses the same way: each has its own null, so "stands out" means "beyond
what healthy segments reach at the PFA", not a ratio set for one rig. The planet witness compares each
planet's residual energy with that planet's in the reference and takes the largest rise, so a static
load-share difference between planets (which every carrier has) is not a fault. The answer is "none" when
the detector does not exceed its threshold, "undetermined" when it does but no witness stands out, and
otherwise the component whose witness stands out; when several do, the one that rose most over its healthy level
(:meth:`Calibration.witness_rise`: the log of the ratio over the null's median). Each witness crosses its threshold
by chance at the PFA, so a rule that let one witness win whenever it crossed (say the planet's, which a strong sun or
ring fault also raises) would hand it every such chance crossing: on the analytic rig, one ring and one sun fault in
eight were called "planet". Nor does the distance beyond the null in its own spread choose
(:meth:`Calibration.witness_score`): a witness whose null is tight scores high for a small leak of another
component's fault, and the detection study placed 16 of 64 strong planet faults on the ring that way.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_in_open_interval, require_int
from gearfault.diagnosis.design import (
    ASSESSED_STATISTICS,
    COMBINED_STATISTICS,
    COMBINED_WITNESSES,
    CONFORMAL_STATISTICS,
    StudyDesign,
)
from gearfault.diagnosis.detection import (
    combined_p_value,
    combined_score,
    log_null_rise,
    log_null_score,
    pfa_rank,
    pfa_rank_size,
)
from gearfault.diagnosis.localization import WITNESSES
from gearfault.diagnosis.study import (
    HealthyReference,
    RecordResult,
    average_record,
    carrier_reference,
    healthy_reference,
    low_order_deviation,
    low_order_power,
    low_order_spread,
    record_statistics,
)
from gearfault.gears.planetary import PlanetaryGearSet
from gearfault.signals import Recording, SpeedReference, bandpass, synchronous_average
from gearfault.signals.planet_separation import planet_pass_angle

#: Angle samples per revolution of a segment's carrier reference (linear between them).
SEGMENT_ANGLE_SAMPLES_PER_REV = 256


def hunting_revs(gearset: PlanetaryGearSet, design: StudyDesign) -> int:
    """K, the carrier revolutions of the long TSA: ``design.long_average_revs`` or Z_p / gcd(Z_p, Z_r).

    Parameters
    ----------
    gearset : PlanetaryGearSet
        The gear set.
    design : StudyDesign
        The processing.

    Returns
    -------
    int
        K [rev].
    """
    zp, zr = gearset.n_teeth_planet, gearset.n_teeth_ring
    return int(design.long_average_revs or zp // int(np.gcd(zp, zr)))


def split_record(
    recording: Recording, *, gearset: PlanetaryGearSet, revs: int, name: str = "record"
) -> list[Recording]:
    """Disjoint segments of ``revs`` carrier revolutions, each starting at a whole carrier revolution.

    Parameters
    ----------
    recording : Recording
        A record with a speed reference on any shaft of ``gearset``.
    gearset : PlanetaryGearSet
        Gives the speed ratio to the carrier.
    revs : int
        Carrier revolutions per segment, >= 1.
    name : str
        The record's name in messages and in the segments' sources (``name[j]``).

    Returns
    -------
    list of Recording
        The segments in order (a trailing partial one dropped); each has a sampled carrier angle as its
        speed reference, revolution 0 at its start.

    Raises
    ------
    InputError
        If the record has no speed reference, or the reference refuses the record.
    """
    k = require_int(revs, "revs", minimum=1)
    if recording.speed is None:
        raise InputError(f"{name}: a record to segment needs a speed reference (tacho, nominal speed or angle)")
    fs = recording.fs_hz
    carrier = carrier_reference(recording.speed, gearset)
    t_of_rev, total = carrier.revolutions(duration_s=(recording.signal.size - 1) / fs, name=name)
    out = []
    for j in range(int(np.floor(total / k + 1e-9))):
        r = j * k + np.linspace(0.0, k, k * SEGMENT_ANGLE_SAMPLES_PER_REV + 1)
        t = np.asarray(t_of_rev(r), dtype=float)
        i0 = int(np.floor(t[0] * fs))
        i1 = min(int(np.ceil(t[-1] * fs)) + 2, recording.signal.size)
        seg_speed = SpeedReference.from_angle(t - i0 / fs, r - j * k, shaft="carrier", origin=carrier.origin)
        out.append(
            Recording(
                signal=recording.signal[i0:i1],
                fs_hz=fs,
                channel=recording.channel,
                units=recording.units,
                source=f"{name}[{j}]",
                speed=seg_speed,
                metadata=dict(recording.metadata),
            )
        )
    return out


def estimate_sensor_angle(
    signal: FloatArray,
    *,
    fs_hz: float,
    speed: SpeedReference,
    gearset: PlanetaryGearSet,
    bandpass_low_hz: float,
    bandpass_high_hz: float,
    samples_per_rev: int,
    name: str = "record",
) -> tuple[float, float]:
    """Where planet 0 passes the sensor, from the mesh band's envelope in the record's one-revolution carrier TSA.

    The record is band-passed and averaged over carrier revolutions (its speed reference carried to the carrier),
    and :func:`~gearfault.signals.planet_separation.planet_pass_angle` reads the planet passes off the envelope.

    Parameters
    ----------
    signal : ndarray
        The record [signal unit].
    fs_hz : float
        Its sampling rate [Hz].
    speed : SpeedReference
        Its speed reference, on any shaft of ``gearset``.
    gearset : PlanetaryGearSet
        The planets and the ring's tooth count.
    bandpass_low_hz, bandpass_high_hz : float
        The band-pass before averaging [Hz].
    samples_per_rev : int
        Angle-grid points per carrier revolution [1/rev].
    name : str
        The record's name in messages.

    Returns
    -------
    angle_rad : float
        Carrier angle of a planet pass from the reference's revolution 0, in [0, 2 pi / N) [rad].
    depth : float
        The envelope's planet-pass modulation [-]: near 0, the angle means little.

    Raises
    ------
    InputError
        If the band-pass or the average refuses the record.
    """
    x = bandpass(signal, fs_hz=fs_hz, low_hz=bandpass_low_hz, high_hz=bandpass_high_hz, name=name)
    carrier = carrier_reference(speed, gearset)
    one = synchronous_average(x, fs_hz=fs_hz, speed=carrier, samples_per_rev=samples_per_rev, name=name)
    return planet_pass_angle(one.average, n_planets=gearset.n_planets, mesh_order=float(gearset.n_teeth_ring))


@dataclass(frozen=True)
class CarrierOffset:
    """Where a record's carrier revolution 0 lies on the reference's (:func:`carrier_offset`).

    Attributes
    ----------
    offset_rev : float
        The record's revolution ``offset_rev`` is the reference's revolution 0 [rev], in [0, K).
    uncertainty_rev : float
        Half the spread of the cross-correlation peak's parabola at 90 % of its height, at least half a grid
        step [rev].
    ambiguity : float
        The best cross-correlation away from the peak (more than half a tooth of the ring from it) over the
        peak's [-]: near 1, the offset is one of several that fit almost as well.
    """

    offset_rev: float
    uncertainty_rev: float
    ambiguity: float


def carrier_offset(
    average: FloatArray, reference: FloatArray, *, samples_per_rev: int, n_teeth_ring: int
) -> CarrierOffset:
    """The carrier-angle offset of a K-revolution TSA against the reference's, by circular cross-correlation.

    Records taken with an input-shaft tacho (or none) start at any carrier angle; the gear's pattern repeats
    every K carrier revolutions (the hunting period), so the offset is the lag that best aligns the two
    K-revolution averages, refined between grid points by a parabola through the peak.

    Parameters
    ----------
    average, reference : ndarray, shape (K * samples_per_rev,)
        The record's and the reference's long TSA on the same grid.
    samples_per_rev : int
        Grid points per carrier revolution [1/rev].
    n_teeth_ring : int
        Z_r: the ambiguity is read more than half a ring tooth (1 / (2 Z_r) rev) from the peak.

    Returns
    -------
    CarrierOffset
        The offset, its uncertainty and how ambiguous it is.

    Raises
    ------
    InputError
        If the two averages differ in length or are constant.
    """
    x = np.asarray(average, dtype=float) - np.mean(average)
    y = np.asarray(reference, dtype=float) - np.mean(reference)
    if x.shape != y.shape or x.ndim != 1:
        raise InputError(f"averages of shapes {x.shape} and {y.shape}: align averages on one grid")
    if not (np.any(x) and np.any(y)):
        raise InputError("a constant average: there is nothing to align")
    n = x.size
    xc = np.fft.irfft(np.fft.rfft(x) * np.conj(np.fft.rfft(y)), n=n)  # xc[l] = sum x[i + l] y[i]
    i = int(np.argmax(xc))
    a, b, c = xc[(i - 1) % n], xc[i], xc[(i + 1) % n]
    den = a - 2 * b + c
    frac = 0.5 * (a - c) / den if den < 0 else 0.0
    lag = (i + frac) % n
    # 90 % of the peak on the parabola: |u| = sqrt(0.1 b / (-den / 2)) grid steps
    half = np.sqrt(0.1 * b / (-0.5 * den)) if den < 0 and b > 0 else 0.5
    away = np.abs(((np.arange(n) - i + n / 2) % n) - n / 2) > samples_per_rev / (2 * n_teeth_ring)
    ambiguity = float(np.max(xc[away]) / b) if b > 0 and np.any(away) else 1.0
    return CarrierOffset(float(lag / samples_per_rev), float(max(half, 0.5) / samples_per_rev), ambiguity)


def shift_origin(
    recording: Recording, offset_rev: float, *, gearset: PlanetaryGearSet, name: str = "record"
) -> Recording:
    """The record with its carrier revolution ``offset_rev`` as revolution 0 (a sampled carrier angle).

    Parameters
    ----------
    recording : Recording
        A record with a speed reference.
    offset_rev : float
        Carrier revolutions from the record's revolution 0 to the new one [rev], >= 0.
    gearset : PlanetaryGearSet
        Gives the speed ratio to the carrier.
    name : str
        The record's name in messages.

    Returns
    -------
    Recording
        The same samples, with the shifted carrier reference.

    Raises
    ------
    InputError
        If the record has no speed reference or is shorter than the offset.
    """
    if recording.speed is None:
        raise InputError(f"{name}: a record to align needs a speed reference")
    carrier = carrier_reference(recording.speed, gearset)
    t_of_rev, total = carrier.revolutions(duration_s=(recording.signal.size - 1) / recording.fs_hz, name=name)
    if not 0 <= offset_rev < total - 1:
        raise InputError(f"{name}: a carrier offset of {offset_rev:.4g} revolutions does not fit its {total:.4g}")
    r = np.arange(offset_rev, total, 1.0 / SEGMENT_ANGLE_SAMPLES_PER_REV)
    speed = SpeedReference.from_angle(t_of_rev(r), r - offset_rev, shaft="carrier", origin=carrier.origin)
    return Recording(
        signal=recording.signal,
        fs_hz=recording.fs_hz,
        channel=recording.channel,
        units=recording.units,
        source=recording.source,
        speed=speed,
        metadata=dict(recording.metadata),
    )


@dataclass(frozen=True)
class Calibration:
    """The healthy data's reference and the null distribution of every statistic and witness (:func:`calibrate`).

    Attributes
    ----------
    reference : HealthyReference
        The mean model and energies of the first ``n_reference`` healthy segments.
    null : dict of str to ndarray
        Per statistic of :data:`~gearfault.diagnosis.design.ASSESSED_STATISTICS`, its value on every other healthy
        segment.
    null_witnesses : dict of str to ndarray
        Per witness of :data:`~gearfault.diagnosis.localization.WITNESSES`, its ratio on those segments [-].
    pfa : float
        The false-alarm probability the thresholds are set at [-].
    detector : str
        The statistic whose decision is the detection.
    segment_revs : int
        Carrier revolutions per segment (2 K).
    n_segments : int
        Healthy segments in all (reference and null).
    reference_average : ndarray, shape (K * samples_per_rev,)
        The mean long TSA of the reference segments: what other records are aligned to.
    sensor_angle_rad : float
        Carrier angle, from the reference's revolution 0, at which planet 0 passes the sensor [rad]; every
        aligned record shares it.
    sources : tuple of str
        The healthy records the segments came from.
    offsets : tuple of CarrierOffset
        The carrier offset of each healthy record after the first against the first.
    low_order_spread : ndarray, shape (J,)
        The null segments' spread at each low-order line (:func:`~gearfault.diagnosis.study.low_order_spread`),
        against which a record's ``low_order_deviation`` is measured [-]; empty: that statistic is NaN.
    """

    reference: HealthyReference
    null: dict[str, FloatArray]
    null_witnesses: dict[str, FloatArray]
    pfa: float
    detector: str
    segment_revs: int
    n_segments: int
    reference_average: FloatArray = field(repr=False, default_factory=lambda: np.zeros(0))
    sensor_angle_rad: float = 0.0
    sources: tuple[str, ...] = field(default=())
    offsets: tuple[CarrierOffset, ...] = field(default=())
    low_order_spread: FloatArray = field(repr=False, default_factory=lambda: np.zeros(0))

    @property
    def n_null(self) -> int:
        """Healthy segments in the null distributions."""
        return int(next(iter(self.null.values())).size)

    @property
    def smallest_pfa(self) -> float:
        """The smallest false-alarm probability the null resolves, 1 / (1 + n_null) [-]."""
        return 1.0 / (1 + self.n_null)

    @property
    def threshold_rank(self) -> int:
        """k: every threshold at :attr:`pfa` is the k-th largest null value (:func:`pfa_rank`); 0 when the null
        cannot resolve the PFA."""
        return pfa_rank(self.n_null, self.pfa)

    def null_size_advice(self) -> str:
        """What the null's size means for the thresholds, and how many segments would make them robust.

        With k = 1 every threshold is the largest null value, so one outlying healthy segment sets the bar for
        every record: on the dynamic rig's blind trial at PFA 0.1, 10 null segments let one segment's witness peak
        (1.48 among 1.0 to 1.19) hide 5 of 8 sun faults at severity 0.6 that 20 segments located.

        Returns
        -------
        str
            One sentence; empty when k >= 2 (no single healthy segment sets a threshold).
        """
        if self.threshold_rank >= 2:
            return ""
        need = pfa_rank_size(self.pfa, 2)
        return (
            f"at PFA {self.pfa:g} the {self.n_null} null segments put every threshold at their largest value, so one "
            f"outlying healthy segment sets it for every record; {need} null segments ({need - self.n_null} more "
            f"of {self.segment_revs} carrier revolutions each) would put it at the second largest"
        )

    def threshold(self, statistic: str) -> float:
        """The statistic's threshold at :attr:`pfa`: a value whose p-value is at most the PFA is an alarm.

        Parameters
        ----------
        statistic : str
            A statistic of :attr:`null` or a witness of :attr:`null_witnesses`.

        Returns
        -------
        float
            The smallest null value v with (1 + #{null >= v}) / (1 + n) <= pfa, just above it; +inf when the
            null cannot resolve the PFA.
        """
        null = self.null.get(statistic, self.null_witnesses.get(statistic))
        if null is None:
            raise InputError(f"statistic {statistic!r}: one of {', '.join((*self.null, *self.null_witnesses))}")
        v = np.sort(null[np.isfinite(null)])[::-1]
        # just above the k-th largest null value (threshold_at_pfa's rule), k - 1 values are >= it: p = k / (1 + n)
        k = pfa_rank(v.size, self.pfa)
        return float(np.nextafter(v[k - 1], np.inf)) if k >= 1 else float("inf")

    def witness_score(self, witness: str, value: float) -> float:
        """How far a witness ratio lies beyond its healthy null, in the null's own spread.

        Parameters
        ----------
        witness : str
            One of :attr:`null_witnesses`.
        value : float
            The observed ratio [-], > 0.

        Returns
        -------
        float
            (ln value - mean(ln null)) / sd(ln null) [-], the standard deviation (ddof 1) at least 1e-3; -inf for a
            ratio that is not positive and finite.
        """
        return log_null_score(self._witness_null(witness), value)

    def witness_rise(self, witness: str, value: float) -> float:
        """How much a witness ratio rose over its healthy level: ln value - median(ln null) [-].

        Parameters
        ----------
        witness, value
            As for :meth:`witness_score`.

        Returns
        -------
        float
            The log rise (:func:`~gearfault.diagnosis.detection.log_null_rise`); -inf for a ratio that is not
            positive and finite.
        """
        return log_null_rise(self._witness_null(witness), value)

    def _witness_null(self, witness: str) -> FloatArray:
        null = self.null_witnesses.get(witness)
        if null is None:
            raise InputError(f"witness {witness!r}: one of {', '.join(self.null_witnesses)}")
        return null

    def p_value(self, statistic: str, value: float) -> float:
        """(1 + #{null >= value}) / (1 + n_null) of a statistic or witness.

        Parameters
        ----------
        statistic : str
            As for :meth:`threshold`.
        value : float
            The observed value.

        Returns
        -------
        float
            The p-value in (0, 1] [-]; 1 for a NaN value.
        """
        null = self.null.get(statistic, self.null_witnesses.get(statistic))
        if null is None:
            raise InputError(f"statistic {statistic!r}: one of {', '.join((*self.null, *self.null_witnesses))}")
        if not np.isfinite(value):
            return 1.0
        finite = null[np.isfinite(null)]
        return float((1 + np.sum(finite >= value)) / (1 + finite.size))


def calibrate(
    healthy: Sequence[Recording],
    *,
    gearset: PlanetaryGearSet,
    design: StudyDesign,
    sensor_angle_rad: float = 0.0,
    pfa: float | None = None,
    names: Sequence[str] | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> Calibration:
    """The reference and null distributions of the healthy records, cut into 2 K-revolution segments.

    Parameters
    ----------
    healthy : sequence of Recording
        Healthy records of the gearbox (one long one, or several), each with a speed reference.
    gearset : PlanetaryGearSet
        The gear set.
    design : StudyDesign
        The processing: band-pass, angle grid, ``long_average_revs``, AR order ``na``, ``n_reference``,
        ``detector`` and (unless ``pfa`` is given) ``pfa``.
    sensor_angle_rad : float
        Carrier angle at which planet 0 passes the sensor, from the first record's revolution 0 [rad]. The
        other records are aligned to the first by their carrier offset (:func:`carrier_offset`), so they
        share it.
    pfa : float, optional
        The false-alarm probability, in (0, 1); ``design.pfa`` when None.
    names : sequence of str, optional
        The records' names for messages (their sources by default).
    progress : callable, optional
        ``progress(done, total)`` after each segment is averaged and each null segment measured.

    Returns
    -------
    Calibration
        The reference, the nulls and the PFA.

    Raises
    ------
    InputError
        If no record is given, the records hold fewer than ``n_reference + 1`` segments, or too few for the
        PFA: the message gives the segments and seconds the data hold, the smallest PFA they support, and how
        many more revolutions the PFA asked needs.
    """
    recs = list(healthy)
    if not recs:
        raise InputError("calibrate: give one or more healthy records")
    p = require_in_open_interval(design.pfa if pfa is None else pfa, "pfa", 0.0, 1.0)
    labels = list(names) if names is not None else [r.source for r in recs]
    sensor = float(sensor_angle_rad)
    k = hunting_revs(gearset, design)
    seg_revs = 2 * k
    segments: list[Recording] = []
    offsets: list[CarrierOffset] = []
    first: FloatArray | None = None
    for rec, name in zip(recs, labels, strict=True):
        if first is not None:  # the first record's origin is everyone's
            rec, off = _aligned(rec, first, gearset=gearset, design=design, sensor=sensor, seg_revs=seg_revs, name=name)
            offsets.append(off)
        pieces = split_record(rec, gearset=gearset, revs=seg_revs, name=name)
        if first is None and pieces:
            first = average_record(pieces[0], gearset=gearset, design=design, sensor_angle_rad=sensor).long.average
        segments += pieces
    n_ref = int(design.n_reference)
    need_null = pfa_rank_size(p, 1)  # 1 / (1 + n) <= p
    if len(segments) < n_ref + need_null:
        have = max(len(segments) - n_ref, 0)
        supported = f"the smallest PFA they support is {1 / (1 + have):.3g}" if have else "they support no PFA"
        speed = recs[0].speed
        fc = carrier_reference(speed, gearset).mean_speed_hz() if speed is not None else float("nan")
        more = (n_ref + need_null - len(segments)) * seg_revs
        raise InputError(
            f"healthy data ({', '.join(labels)}): {len(segments)} segment(s) of {seg_revs} carrier revolutions "
            f"({seg_revs / fc:.3g} s each at {fc:.4g} Hz); {n_ref} make the reference and a PFA of {p:g} needs "
            f"{need_null} more for the null distribution; {supported}: record {more} carrier revolutions "
            f"(about {more / fc:.3g} s) more of the healthy gearbox, list more healthy recordings, or raise the PFA"
        )
    steps = 2 * len(segments) - n_ref
    averaged = []
    for i, s in enumerate(segments):
        averaged.append(average_record(s, gearset=gearset, design=design, sensor_angle_rad=sensor, name=s.source))
        if progress is not None:
            progress(i + 1, steps)
    ref = healthy_reference(averaged[:n_ref], gearset=gearset, design=design)
    results = []
    for i, a in enumerate(averaged[n_ref:]):
        results.append(record_statistics(a, ref, gearset=gearset, design=design))
        if progress is not None:
            progress(len(segments) + i + 1, steps)
    revs = averaged[0].long.revs_per_average
    powers = np.array([low_order_power(a.long, gearset) for a in averaged[n_ref:]])
    results = [
        _with_deviation(r, pw, ref, _leave_one_out_spread(powers, i, ref, revs), revs)
        for i, (r, pw) in enumerate(zip(results, powers, strict=True))
    ]
    null = {s: np.array([r.statistics[s] for r in results]) for s in ASSESSED_STATISTICS if s != "combined"}
    null_w = {w: np.array([r.witnesses.get(w, np.nan) for r in results]) for w in WITNESSES}
    null["combined"] = _combined_null(combined_parts(null, null_w))
    mean_long = np.mean([a.long.average for a in averaged[:n_ref]], axis=0)
    return Calibration(
        ref,
        null,
        null_w,
        p,
        design.detector,
        seg_revs,
        len(segments),
        mean_long,
        sensor,
        tuple(labels),
        tuple(offsets),
        low_order_spread(powers, ref.low_order_power, revs=revs),
    )


def _leave_one_out_spread(powers: FloatArray, i: int, ref: HealthyReference, revs: int) -> FloatArray:
    """The low-order spread of the null segments other than segment i; empty when i is the only one."""
    others = np.delete(powers, i, axis=0)
    return low_order_spread(others, ref.low_order_power, revs=revs) if others.shape[0] else np.zeros(0)


#: The names of ``combined``'s parts (:func:`combined_parts`): its statistics, then its witnesses as "<w>_witness".
COMBINED_PARTS = (*COMBINED_STATISTICS, *(f"{w}_witness" for w in COMBINED_WITNESSES))


def combined_parts(statistics: Mapping[str, Any], witnesses: Mapping[str, Any]) -> dict[str, Any]:
    """What ``combined`` reads, by the names of :data:`COMBINED_PARTS`: the statistics of
    :data:`~gearfault.diagnosis.design.COMBINED_STATISTICS` and the witnesses of
    :data:`~gearfault.diagnosis.design.COMBINED_WITNESSES`, each witness as "<witness>_witness".

    Parameters
    ----------
    statistics : mapping of str
        A record's statistics, or a calibration's nulls of them.
    witnesses : mapping of str
        The same record's witness ratios, or the calibration's nulls of them.

    Returns
    -------
    dict
        The parts, values or nulls as given.

    Examples
    --------
    >>> combined_parts({"low_order_deviation": 1.1, "rms": 3.0}, {"planet": 1.0, "sun": 2.0, "ring": 1.2})
    {'low_order_deviation': 1.1, 'planet_witness': 1.0, 'sun_witness': 2.0, 'ring_witness': 1.2}
    """
    return {
        **{s: statistics[s] for s in COMBINED_STATISTICS},
        **{f"{w}_witness": witnesses[w] for w in COMBINED_WITNESSES},
    }


def _combined_null(parts: dict[str, FloatArray]) -> FloatArray:
    """``combined`` of each null segment, its parts scored against the other null segments' (leave one out)."""
    n = next(iter(parts.values())).size
    return np.array(
        [
            combined_score(
                {s: parts[s][i] for s in COMBINED_PARTS},
                {s: np.delete(parts[s], i) for s in COMBINED_PARTS},
                COMBINED_PARTS,
            )
            for i in range(n)
        ]
    )


def _with_deviation(
    result: RecordResult, power: FloatArray, ref: HealthyReference, spread: FloatArray, revs: int
) -> RecordResult:
    """``result`` with the calibrated statistics added: NaN where no spread is known."""
    dev = low_order_deviation(power, ref.low_order_power, spread, revs=revs) if spread.size else float("nan")
    return replace(result, statistics={**result.statistics, "low_order_deviation": dev})


def _aligned(
    rec: Recording,
    reference_average: FloatArray,
    *,
    gearset: PlanetaryGearSet,
    design: StudyDesign,
    sensor: float,
    seg_revs: int,
    name: str,
) -> tuple[Recording, CarrierOffset]:
    """The record shifted so that its revolution 0 is the reference's, and the offset found."""
    pieces = split_record(rec, gearset=gearset, revs=seg_revs, name=name)
    if not pieces:
        raise InputError(
            f"{name}: shorter than one segment of {seg_revs} carrier revolutions (two hunting periods), the "
            "length the healthy data are calibrated on: record longer"
        )
    own = average_record(pieces[0], gearset=gearset, design=design, sensor_angle_rad=sensor, name=name).long.average
    off = carrier_offset(
        own, reference_average, samples_per_rev=design.samples_per_rev, n_teeth_ring=gearset.n_teeth_ring
    )
    return shift_origin(rec, off.offset_rev, gearset=gearset, name=name), off


@dataclass(frozen=True)
class Assessment:
    """One record against the calibration (:func:`assess`).

    Attributes
    ----------
    statistics : dict of str to float
        Each statistic, the median over the record's segments.
    p_values : dict of str to float
        Each statistic's p-value under the healthy null [-].
    alarms : dict of str to bool
        Each statistic's decision at the PFA (p-value <= PFA).
    detected : bool
        The detector statistic's decision.
    witnesses : dict of str to float
        Each witness ratio, the median over the segments [-].
    witness_p_values : dict of str to float
        Each witness's p-value under its healthy null [-].
    component : str
        "none", "undetermined", "planet", "sun" or "ring".
    reasoning : str
        The decision in one sentence.
    n_segments : int
        Segments of the record.
    offset : CarrierOffset
        The record's carrier offset against the reference, by which it was aligned.
    segment_results : tuple of RecordResult
        Every segment's statistics.
    """

    statistics: dict[str, float]
    p_values: dict[str, float]
    alarms: dict[str, bool]
    detected: bool
    witnesses: dict[str, float]
    witness_p_values: dict[str, float]
    component: str
    reasoning: str
    n_segments: int
    offset: CarrierOffset
    segment_results: tuple[RecordResult, ...] = field(default=(), repr=False)


#: The answers of a calibrated localisation.
CALIBRATED_ANSWERS = ("none", "undetermined", "planet", "sun", "ring")


def assess(
    recording: Recording,
    calibration: Calibration,
    *,
    gearset: PlanetaryGearSet,
    design: StudyDesign,
    name: str = "record",
    progress: Callable[[int, int], None] | None = None,
) -> Assessment:
    """Every statistic of one record against the healthy null: p-values, decisions at the PFA, and where.

    The record may start at any carrier angle: it is first aligned to the reference (:func:`carrier_offset`,
    :func:`shift_origin`), which also gives it the reference's sensor angle and planet labels.

    Parameters
    ----------
    recording : Recording
        The record, with a speed reference.
    calibration : Calibration
        From :func:`calibrate`, with the same ``gearset`` and ``design``.
    gearset : PlanetaryGearSet
        The gear set.
    design : StudyDesign
        The processing the calibration used.
    name : str
        The record's name in messages.
    progress : callable, optional
        ``progress(done, total)`` after each segment (the stages report it in the job's log).

    Returns
    -------
    Assessment
        The statistics, p-values, alarms, detection, witnesses and the located component, with the reasoning.

    Raises
    ------
    InputError
        If the record is shorter than one segment (2 K carrier revolutions) once aligned, or the averaging
        refuses it.
    """
    sensor = calibration.sensor_angle_rad
    seg = calibration.segment_revs
    aligned, offset = _aligned(
        recording, calibration.reference_average, gearset=gearset, design=design, sensor=sensor, seg_revs=seg, name=name
    )
    segments = split_record(aligned, gearset=gearset, revs=seg, name=name)
    if not segments:
        raise InputError(
            f"{name}: shorter than one segment of {seg} carrier revolutions (two hunting periods) once aligned to "
            f"the reference (its first {offset.offset_rev:.3g} revolutions precede the reference's origin): "
            "record longer"
        )
    measured = []
    spread = np.asarray(calibration.low_order_spread, dtype=float)
    for i, s in enumerate(segments):
        a = average_record(s, gearset=gearset, design=design, sensor_angle_rad=sensor, name=s.source)
        r = record_statistics(a, calibration.reference, gearset=gearset, design=design)
        pw = low_order_power(a.long, gearset)
        measured.append(_with_deviation(r, pw, calibration.reference, spread, a.long.revs_per_average))
        if progress is not None:
            progress(i + 1, len(segments))
    results = tuple(measured)
    stats = {s: float(np.nanmedian([r.statistics[s] for r in results])) for s in ASSESSED_STATISTICS if s != "combined"}
    wit = {w: float(np.nanmedian([r.witnesses.get(w, np.nan) for r in results])) for w in WITNESSES}
    parts, null_parts = combined_parts(stats, wit), combined_parts(calibration.null, calibration.null_witnesses)
    stats["combined"] = combined_score(parts, null_parts, COMBINED_PARTS)
    p = {s: calibration.p_value(s, v) for s, v in stats.items()}
    # the conformal p-value: each null segment scored against the others and this record, as the record against them
    p["combined"] = combined_p_value(parts, null_parts, COMBINED_PARTS)
    alarms = {s: bool(v <= calibration.pfa) for s, v in p.items()}
    wp = {w: calibration.p_value(w, v) for w, v in wit.items()}
    component, reasoning = _decide(calibration, stats, p, wit, wp)
    return Assessment(
        stats, p, alarms, alarms[calibration.detector], wit, wp, component, reasoning, len(segments), offset, results
    )


def _decide(
    cal: Calibration,
    stats: dict[str, float],
    p: dict[str, float],
    wit: dict[str, float],
    wp: dict[str, float],
) -> tuple[str, str]:
    det = cal.detector
    if det in CONFORMAL_STATISTICS:  # no fixed threshold decides: say what does
        head = (
            f"{det} = {stats[det]:.3g} (conformal p = {p[det]:.3g} at PFA {cal.pfa:g}; the null scored without this "
            f"record reaches {cal.threshold(det):.3g})"
        )
    else:
        head = f"{det} = {stats[det]:.3g} (p = {p[det]:.3g}, threshold {cal.threshold(det):.3g} at PFA {cal.pfa:g})"
    witnesses = "; ".join(
        f"{w} witness {wit[w]:.2f}x (p = {wp[w]:.3g}, threshold {cal.threshold(w):.2f}x)" for w in WITNESSES
    )
    if p[det] > cal.pfa:
        return "none", f"not detected: {head}; {witnesses}"
    standing = [w for w in WITNESSES if wp[w] <= cal.pfa]
    if not standing:
        return "undetermined", f"detected, {head}, but no witness stands out beyond healthy segments: {witnesses}"
    rise = {w: cal.witness_rise(w, wit[w]) for w in standing}
    top = max(standing, key=lambda w: rise[w])
    beyond = "stands out" if len(standing) == 1 else "stands out and rose most over its healthy level"
    return top, (
        f"detected, {head}; the {top} witness {beyond} ({np.exp(rise[top]):.2f}x its healthy median, "
        f"{cal.witness_score(top, wit[top]):.1f} null standard deviations): {witnesses}"
    )
