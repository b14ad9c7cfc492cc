"""property + badinput: the blind trial of the calibrated diagnosis, on a small analytic-rig gearbox.

The workflow is told neither the sensor angle, nor where each record starts, nor its mean speed: the trial
estimates the first, aligns each record by cross-correlation, and calibrates on the baseline alone. At severity 0.6
every fault is found where it is; the records are those of their seeds, and start at different carrier angles.
"""

from __future__ import annotations

import numpy as np
import pytest

from gearfault.core.errors import InputError
from gearfault.diagnosis.calibration import hunting_revs
from gearfault.diagnosis.design import StudyDesign
from gearfault.gears.examples import thesis_rig_gearset
from gearfault.rig.blind import (
    BlindTrial,
    assess_blind_records,
    blind_baseline,
    blind_recording,
    blind_records,
    hidden_gearbox,
    run_blind_trial,
)

G = thesis_rig_gearset()
# the light processing of tests/diagnosis/test_calibration.py: a 1024-point grid, the band to 3 kHz, AR(16)
DESIGN = StudyDesign(
    n_healthy=10, pfa=0.1, fs_hz=25600.0, samples_per_rev=1024, bandpass_high_hz=3000.0, na=16, n_reference=3
)
TRIAL = BlindTrial(
    severities=(0.6,), seeds_per_severity=2, n_healthy=4, baseline_segments=13, baseline_records=13, pfa=0.1
)


@pytest.fixture(scope="module")
def trial_result():
    base = blind_baseline("analytic", TRIAL, design=DESIGN, gearset=G)
    recs = blind_records("analytic", TRIAL, design=DESIGN, gearset=G)
    return base, recs, run_blind_trial(base, recs, TRIAL, design=DESIGN, gearset=G, n_bootstrap=50)


def test_every_fault_at_severity_0_6_is_found_where_it_is(trial_result):
    _, _, r = trial_result
    assert r.locations == ("planet", "sun", "ring") and r.severities == (0.6,)
    np.testing.assert_array_equal(r.accuracy, 1.0)
    np.testing.assert_array_equal(r.auc, 1.0)
    faulty = np.array(r.truth) != "none"
    assert list(np.array(r.answers)[faulty]) == list(np.array(r.truth)[faulty])
    # every faulty record's detector statistic is above the threshold the baseline set
    assert np.all(r.detector_values[faulty] > r.threshold)


def test_the_workflow_is_told_neither_the_sensor_angle_nor_the_start(trial_result):
    base, recs, r = trial_result
    for rec in recs.recordings:
        assert not any("sensor" in k or "planet_angles" in k for k in rec.metadata)
    # the records start at carrier angles spread over the hunting period: the offsets found differ by revolutions
    k = hunting_revs(G, DESIGN)
    assert np.all((r.offsets_rev >= 0) & (r.offsets_rev < k))
    assert np.ptp(r.offsets_rev) > 2.0
    # the estimate is a planet pass's carrier angle, in [0, 2 pi / N)
    assert 0 <= base.sensor_angle_rad < 2 * np.pi / G.n_planets and base.envelope_depth > 0.2


def test_drawing_the_records_one_at_a_time_gives_the_same_answers(trial_result):
    base, _, r = trial_result
    (streamed,) = assess_blind_records([base], "analytic", TRIAL, design=DESIGN, gearset=G, n_bootstrap=50)
    assert streamed.answers == r.answers and streamed.truth == r.truth
    np.testing.assert_array_equal(streamed.detector_values, r.detector_values)
    np.testing.assert_array_equal(streamed.auc, r.auc)


def test_the_same_seed_gives_the_same_samples_and_another_seed_others():
    gb = hidden_gearbox("analytic", TRIAL)
    assert gb == hidden_gearbox("analytic", TRIAL)

    def draw(seed: int) -> np.ndarray:
        return blind_recording(
            gb,
            location="planet",
            severity=0.6,
            segments=1,
            trial=TRIAL,
            design=DESIGN,
            gearset=G,
            rng=np.random.default_rng(seed),
        ).signal

    a, b, c = draw(3), draw(3), draw(4)
    np.testing.assert_array_equal(a, b)
    assert a.size != c.size or not np.array_equal(a, c)


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("locations", ("planet", "gear"), "give one or more of"),
        ("severities", (0.0,), "positive severities"),
        ("seeds_per_severity", 1, "seeds_per_severity"),
        ("pfa", 1.5, "pfa"),
        ("speed_spread", 0.3, "below 0.2"),
        ("baseline_records", 50, "at most baseline_segments"),
    ],
)
def test_a_bad_trial_is_refused_by_its_field(field, value, message):
    with pytest.raises(InputError, match=message):
        BlindTrial(**{field: value})


def test_an_unknown_rig_is_refused_by_name():
    with pytest.raises(InputError, match="rig = 'bench'"):
        hidden_gearbox("bench", TRIAL)
