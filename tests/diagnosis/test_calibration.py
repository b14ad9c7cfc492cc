"""property + badinput: detection calibrated on the healthy data itself, with records that start anywhere.

One long healthy record of the analytic rig is the user's baseline; later records of the same gearbox (its mesh
phases fixed, new noise and speed fluctuation) are cropped by a random time, so each starts at a carrier angle
the workflow is not told; the sensor angle is the baseline's alone. The checks: healthy records are called
"none", every fault at severity 0.6 and above is found where it is, the p-values obey their definition, and
too little healthy data is refused with the smallest PFA it supports.
"""

from __future__ import annotations

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.diagnosis.calibration import (
    assess,
    calibrate,
    carrier_offset,
    shift_origin,
    split_record,
)
from gearfault.diagnosis.detection import log_null_score
from gearfault.diagnosis.study import (
    StudyDesign,
    average_record,
    low_order_deviation,
    low_order_power,
    low_order_spread,
)
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.rig import RigParameters, simulate_recording
from gearfault.signals import Recording, SpeedReference

G = thesis_rig_gearset()
# a light processing (a 1024-point grid, the band to 3 kHz) keeps the file to seconds
DESIGN = StudyDesign(
    severities=(0.6,),
    seeds_per_cell=2,
    n_healthy=10,
    pfa=0.1,
    snr_db=(10.0,),
    speed_fluctuation=(0.01,),
    fs_hz=12800.0,
    samples_per_rev=1024,
    bandpass_high_hz=3000.0,
    na=16,
    n_reference=3,
)
PARAMS = RigParameters(
    fs_hz=12800.0,
    snr_db=10.0,
    speed_fluctuation=0.01,
    mesh_phases_rad=(0.3, 1.1, 2.0),
    resonances_hz=(1800.0, 3200.0),
    resonance_damping=(0.04, 0.03),
    resonance_gains=(1.0, 0.8),
)
SEGMENT_S = 48 / 6.0  # two hunting periods of 24 carrier revolutions at 6 Hz


def _cropped(rec: Recording, t0: float) -> Recording:
    """The record from ``t0`` on: it starts at another carrier angle, and its first tacho pulse with it."""
    i0 = int(t0 * rec.fs_hz)
    p = rec.speed.pulse_times_s - i0 / rec.fs_hz
    speed = SpeedReference.from_pulses(p[p >= 0], pulses_per_rev=rec.speed.pulses_per_rev, shaft=rec.speed.shaft)
    return Recording(rec.signal[i0:], rec.fs_hz, rec.channel, speed=speed)


@pytest.fixture(scope="module")
def baseline():
    return simulate_recording(
        condition="healthy", duration_s=SEGMENT_S * 13 + 1, rng=np.random.default_rng(1), gearset=G, params=PARAMS
    )


@pytest.fixture(scope="module")
def calibration(baseline):
    return calibrate(
        [baseline], gearset=G, design=DESIGN, sensor_angle_rad=baseline.metadata["planet0_sensor_carrier_angle_rad"]
    )


def test_the_null_has_every_segment_but_the_references(calibration):
    assert calibration.n_segments == 13 and calibration.n_null == 10
    assert calibration.smallest_pfa == pytest.approx(1 / 11)
    null = calibration.null["fstar_distance_peak"]
    # the threshold at PFA 0.1: exactly one null value (the largest) lies at or above it, p = 2/11 > 0.1 ...
    t = calibration.threshold("fstar_distance_peak")
    assert t > null.max() and calibration.p_value("fstar_distance_peak", t) == pytest.approx(1 / 11)
    # ... and the p-value counts the null values at or above a value, plus one, over n + 1
    for v in null:
        assert calibration.p_value("fstar_distance_peak", v) == pytest.approx((1 + np.sum(null >= v)) / 11)


def test_a_null_whose_threshold_is_its_largest_value_says_how_many_segments_would_make_it_the_second(calibration):
    import dataclasses

    assert calibration.threshold_rank == 1  # 10 null segments at PFA 0.1: k = floor(0.1 * 11)
    advice = calibration.null_size_advice()
    assert "the 10 null segments put every threshold at their largest value" in advice
    assert "19 null segments (9 more of 48 carrier revolutions each)" in advice
    # with 19 or more the threshold is the second largest, and there is nothing to say
    more = {s: np.concatenate([v, 0.5 * v[:9]]) for s, v in calibration.null.items()}
    cal = dataclasses.replace(calibration, null=more)
    assert cal.threshold_rank == 2 and cal.null_size_advice() == ""
    t = cal.threshold("fstar_distance_peak")
    assert np.sum(more["fstar_distance_peak"] >= t) == 1  # one null value at or above it: k - 1


def test_each_null_segment_deviates_from_the_spread_of_the_others(baseline, calibration):
    """The low-order deviation of a null segment is measured as a later record's is, against the spread of healthy
    segments it is not among (leave one out), and the calibration keeps the spread of all of them for later
    records; every other statistic of a null segment is the reference's alone."""
    sensor = calibration.sensor_angle_rad
    segs = split_record(baseline, gearset=G, revs=48)
    p = np.array(
        [low_order_power(average_record(s, gearset=G, design=DESIGN, sensor_angle_rad=sensor).long, G) for s in segs]
    )
    ref = calibration.reference.low_order_power
    assert np.allclose(ref, p[:3].mean(axis=0), rtol=1e-12)
    null = p[3:]
    assert np.allclose(calibration.low_order_spread, low_order_spread(null, ref, revs=24), rtol=1e-12)
    for i, got in enumerate(calibration.null["low_order_deviation"]):
        others = low_order_spread(np.delete(null, i, axis=0), ref, revs=24)
        assert got == pytest.approx(low_order_deviation(null[i], ref, others, revs=24), rel=1e-12)
    assert np.all(np.isfinite(calibration.null["low_order_deviation"]))
    # combined: each null segment's low-order deviation and each of its witnesses scored against the other null
    # segments' (each witness on its own, not their peak)
    nulls = [
        calibration.null["low_order_deviation"],
        *(calibration.null_witnesses[w] for w in ("planet", "sun", "ring")),
    ]
    for i, got in enumerate(calibration.null["combined"]):
        want = max(log_null_score(np.delete(v, i), v[i]) for v in nulls)
        assert got == pytest.approx(want, rel=1e-12)


@pytest.mark.parametrize(
    ("condition", "where"),
    [
        ("healthy", "none"),
        ("severe_pitting", "planet"),
        ("chipped_tooth", "planet"),
        ("sun_fault", "sun"),
        ("ring_fault", "ring"),
    ],
)
def test_records_that_start_anywhere_are_aligned_and_located(calibration, condition, where):
    rec = simulate_recording(
        condition=condition, duration_s=SEGMENT_S * 2 + 5, rng=np.random.default_rng(9), gearset=G, params=PARAMS
    )
    start = float(np.random.default_rng(len(condition)).uniform(0.2, 4.0))
    a = assess(_cropped(rec, start), calibration, gearset=G, design=DESIGN, name=condition)
    assert a.component == where, a.reasoning
    assert a.detected == (where != "none")
    assert a.n_segments == 2 and 0 <= a.offset.offset_rev < 24
    assert a.reasoning.startswith("not detected" if where == "none" else "detected")


def test_the_carrier_offset_is_the_revolutions_cropped():
    """A record cropped by whole carrier revolutions of its own tacho is found that far along, to a grid step."""
    rec = simulate_recording(
        condition="healthy", duration_s=SEGMENT_S * 2 + 6, rng=np.random.default_rng(3), gearset=G, params=PARAMS
    )
    whole = average_record(split_record(rec, gearset=G, revs=48)[0], gearset=G, design=DESIGN, sensor_angle_rad=0.0)
    shifted = shift_origin(rec, 5.25, gearset=G)
    moved = average_record(split_record(shifted, gearset=G, revs=48)[0], gearset=G, design=DESIGN, sensor_angle_rad=0.0)
    off = carrier_offset(moved.long.average, whole.long.average, samples_per_rev=1024, n_teeth_ring=73)
    # the moved record's revolution 0 is the whole one's 5.25: the reference's 0 is the moved one's 24 - 5.25
    assert off.offset_rev == pytest.approx(24 - 5.25, abs=2 / 1024)
    assert off.uncertainty_rev <= 1 / 1024


@pytest.mark.badinput
def test_too_little_healthy_data_names_the_smallest_pfa_it_supports():
    short = simulate_recording(
        condition="healthy", duration_s=SEGMENT_S * 5 + 1, rng=np.random.default_rng(2), gearset=G, params=PARAMS
    )
    with pytest.raises(InputError) as err:
        calibrate([short], gearset=G, design=DESIGN, pfa=0.05, names=["baseline.h5"])
    msg = str(err.value)
    assert "baseline.h5" in msg and "5 segment(s) of 48 carrier revolutions" in msg
    assert "a PFA of 0.05 needs 19 more" in msg and "the smallest PFA they support is 0.333" in msg
    assert "record 816 carrier revolutions" in msg


@pytest.mark.badinput
def test_a_record_shorter_than_a_segment_is_refused(calibration):
    rec = simulate_recording(
        condition="healthy", duration_s=5.0, rng=np.random.default_rng(4), gearset=G, params=PARAMS
    )
    with pytest.raises(InputError, match="shorter than one segment of 48 carrier revolutions"):
        assess(rec, calibration, gearset=G, design=DESIGN, name="short")


def test_healthy_records_raise_false_alarms_at_most_at_the_pfa(calibration):
    """12 further healthy records, each starting anywhere: the share called faulty, measured. With the PFA at
    0.1 the count is binomial(12, <= 0.1); 4 or more would happen by chance 2.6 % of the time (1.2 expected)."""
    rng = np.random.default_rng(77)
    alarms = 0
    for i in range(12):
        rec = simulate_recording(
            condition="healthy",
            duration_s=SEGMENT_S * 2 + 4.5,
            rng=np.random.default_rng(100 + i),
            gearset=G,
            params=PARAMS,
        )
        a = assess(_cropped(rec, float(rng.uniform(0.0, 4.0))), calibration, gearset=G, design=DESIGN)
        alarms += a.detected
    assert alarms <= 3


def test_among_standing_witnesses_the_one_that_rose_most_wins(calibration):
    """Each witness crosses its threshold by chance at the PFA: a ring fault whose planet witness crosses by a hair
    is the ring's, a planet fault that lifts the sun residual a little is the planet's. A planet fault whose small
    leak into a witness with a tight null lies further beyond that null, in its spread, than the planet's own rise
    lies beyond the planet's is still the planet's: the rise over the healthy level chooses."""
    import dataclasses

    from gearfault.diagnosis.calibration import _decide

    rng = np.random.default_rng(0)
    nulls = {
        "planet": np.exp(rng.normal(0.1, 0.08, 10)),
        "sun": np.exp(rng.normal(0.0, 0.02, 10)),
        "ring": np.exp(rng.normal(0.0, 0.02, 10)),
    }
    cal = dataclasses.replace(calibration, null_witnesses=nulls)
    logs = np.log(nulls["ring"])
    assert cal.witness_score("ring", 1.2) == pytest.approx((np.log(1.2) - logs.mean()) / logs.std(ddof=1))
    assert cal.witness_score("ring", 0.0) == -np.inf
    det = cal.detector
    stats, p = {det: 10 * cal.threshold(det)}, {det: cal.smallest_pfa}
    for wit, want in (
        ({"planet": nulls["planet"].max() * 1.01, "sun": 1.0, "ring": 1.5}, "ring"),
        ({"planet": 3.0, "sun": nulls["sun"].max() * 1.02, "ring": 1.0}, "planet"),
        ({"planet": nulls["planet"].max() * 1.01, "sun": 2.0, "ring": nulls["ring"].max() * 1.01}, "sun"),
        ({"planet": 3.0, "sun": 1.0, "ring": 1.3}, "planet"),
    ):
        wp = {w: cal.p_value(w, v) for w, v in wit.items()}
        assert sum(wp[w] <= cal.pfa for w in wit) >= 2  # several stand out
        component, why = _decide(cal, stats, p, wit, wp)
        assert component == want and "rose most over its healthy level" in why, why
    # the last case is the one a rule by null standard deviations gets wrong
    assert cal.witness_score("ring", 1.3) > cal.witness_score("planet", 3.0)
    assert cal.witness_rise("planet", 3.0) == pytest.approx(np.log(3.0) - np.median(np.log(nulls["planet"])))
