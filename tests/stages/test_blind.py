"""workflow-level (no Snakemake) + badinput: the blind-trial stage on both rigs, at a size that takes seconds.

The artefact holds every (calibration rig, record rig) pair, reads back equal, and its markdown gives each pair's
rows and goals; a trial whose baseline cannot resolve its PFA is refused by its config key.
"""

from __future__ import annotations

import numpy as np
import pytest

from gearfault.core.errors import ConfigError
from gearfault.io.codecs.diagnosis import BLIND_TRIAL
from gearfault.stages.blind import run_blind_trial_stage, trial_from_config

# two-revolution long averages (the CI config's), a 1024-point grid and the band to 3 kHz: records of ~1.5 s
SMALL = {
    "blind_trial": {
        "rigs": ["analytic", "dynamic"],
        "severities": [0.6],
        "seeds_per_severity": 2,
        "n_healthy": 3,
        "baseline_segments": 5,
        "baseline_records": 1,
        "n_reference": 1,
        "pfa": 0.25,
        "n_bootstrap": 10,
    },
    "detection_study": {"samples_per_rev": 1024, "bandpass_high_hz": 3000.0, "long_average_revs": 2},
    "detection": {"na": 12},
}


@pytest.fixture(scope="module")
def trial(stage_config, tmp_path_factory):
    d = tmp_path_factory.mktemp("blind")
    cfg = stage_config(**SMALL)
    out = run_blind_trial_stage(cfg, d / "blind_trial.nc", d / "blind_trial.md")
    return cfg, BLIND_TRIAL.read(out), (d / "blind_trial.md").read_text()


def test_every_pair_is_scored_and_reads_back(trial):
    cfg, art, _ = trial
    pairs = [(r.calibration_rig, r.record_rig) for r in art.results]
    assert pairs == [("analytic", "analytic"), ("analytic", "dynamic"), ("dynamic", "analytic"), ("dynamic", "dynamic")]
    t, design, _g, rigs, n_boot = trial_from_config(cfg)
    assert art.trial == t and rigs == ("analytic", "dynamic") and n_boot == 10
    assert design.na == 12 and design.n_reference == 1 and design.pfa == 0.25
    for r in art.results:
        assert r.truth == ("none",) * 3 + ("planet",) * 2 + ("sun",) * 2 + ("ring",) * 2
        assert r.auc.shape == r.accuracy.shape == (3, 1)
        assert np.all((r.auc >= 0) & (r.auc <= 1)) and np.all((r.accuracy >= 0) & (r.accuracy <= 1))
        healthy = [a for a, x in zip(r.answers, r.truth, strict=True) if x == "none"]
        assert r.false_alarm_rate == pytest.approx(np.mean([a != "none" for a in healthy]))
        assert set(r.answers) <= {"none", "undetermined", "planet", "sun", "ring"}
        assert r.pfa == 0.25 and r.baseline_records == 1
    # the records of one rig are the same against both baselines: their detector values differ, their truth not
    aa, ad = art.results[0], art.results[2]
    assert aa.truth == ad.truth and not np.allclose(aa.detector_values, ad.detector_values)


def test_the_markdown_has_a_row_per_pair_location_and_severity_and_the_goals(trial):
    md = trial[2]
    rows = [ln for ln in md.splitlines() if ln.startswith("| analytic |") or ln.startswith("| dynamic |")]
    # 4 pairs x 3 locations x 1 severity, then 4 pairs x 3 goals
    assert len(rows) == 12 + 12
    assert "false alarms <= PFA" in md and "AUC >= 0.95 from severity 0.25" in md
    assert md.count("(<= ") == 4  # each pair's false alarms with their upper bound, once


def test_a_baseline_too_short_for_the_pfa_is_refused_by_its_key(stage_config):
    cfg = stage_config(blind_trial={"baseline_segments": 4, "baseline_records": 1, "n_reference": 3, "pfa": 0.1})
    with pytest.raises(ConfigError, match=r"blind_trial\.baseline_segments' = 4.*needs 12 segments"):
        trial_from_config(cfg)


def test_a_bad_trial_value_is_refused_by_its_section(stage_config):
    cfg = stage_config(blind_trial={"baseline_records": 20, "baseline_segments": 13})
    with pytest.raises(ConfigError, match="config section 'blind_trial': baseline_records = 20"):
        trial_from_config(cfg)
