"""workflow-level (no Snakemake) + badinput: the calibrated detection through the manifest, as a user runs it.

A healthy baseline and later records of one gearbox (the analytic rig with its mesh phases fixed), written to
files in two formats and cropped so that each starts at a carrier angle nobody wrote down; the manifest gives
paths, channels and the input-shaft tacho, and no sensor angle.
"""

from __future__ import annotations

import numpy as np
import pytest

from gearfault.core.errors import ConfigError, InputError
from gearfault.io.artefacts import read_artefact
from gearfault.io.codecs.diagnosis import CALIBRATION
from gearfault.io.readers import write_recording
from gearfault.rig import RigParameters, simulate_recording
from gearfault.signals import Recording
from gearfault.stages.detection import run_assessment, run_calibration, run_detection_table, run_trend
from gearfault.stages.measured import run_recording

FS = 12800.0
PARAMS = RigParameters(
    fs_hz=FS,
    snr_db=10.0,
    speed_fluctuation=0.01,
    mesh_phases_rad=(0.3, 1.1, 2.0),
    resonances_hz=(1800.0, 3200.0),
    resonance_damping=(0.04, 0.03),
    resonance_gains=(1.0, 0.8),
)


def _file(tmp_path, name: str, condition: str, duration_s: float, seed: int, crop_s: float, ext: str):
    rec = simulate_recording(condition=condition, duration_s=duration_s, rng=np.random.default_rng(seed), params=PARAMS)
    i0 = int(crop_s * FS)
    tacho = rec.tacho[i0:] if rec.tacho is not None else None
    cut = Recording(rec.signal[i0:], FS, "accel", tacho=tacho)
    return write_recording(cut, tmp_path / f"{name}{ext}")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("detection")
    files = {
        "baseline": _file(d, "baseline", "healthy", 8.0 * 12 + 1, 1, 0.37, ".h5"),
        "week1": _file(d, "week1", "healthy", 21.0, 21, 2.9, ".wav"),
        "week2": _file(d, "week2", "severe_pitting", 21.0, 22, 1.3, ".h5"),
        "week3": _file(d, "week3", "sun_fault", 21.0, 23, 0.8, ".wav"),
    }
    channel = {".h5": ("accel", "tacho"), ".wav": ("0", "1")}
    dates = {"baseline": "2026-01-05", "week1": "2026-01-12", "week2": "2026-01-26", "week3": "2026-01-19T08:30"}
    manifest = {
        c: {"path": str(p), "channel": channel[p.suffix][0], "tacho_channel": channel[p.suffix][1], "date": dates[c]}
        for c, p in files.items()
    }
    cfg = {
        "measured": {
            "source": "recordings",
            "conditions": list(files),
            "reference_conditions": ["baseline"],
            "recordings": manifest,
            "samples_per_rev": 1024,
            "bandpass_high_hz": 3000.0,
            "angle_refinement": "never",
        },
        "detection": {"pfa": 0.1, "na": 16, "n_reference": 3},
    }
    from gearfault.io.config import load_yaml

    cfg["gearsets"] = {"thesis_rig": load_yaml("config/config.yaml")["gearsets"]["thesis_rig"]}
    rig = {c: run_recording(cfg, c, d / f"rig_{c}.nc") for c in files}
    cal = run_calibration(cfg, [rig["baseline"]], d / "calibration.nc")
    rows = [run_assessment(cfg, cal, rig[c], d / f"{c}_detection.nc") for c in ("week1", "week2", "week3")]
    table = run_detection_table(cfg, cal, rows, d / "detection.nc", d / "detection.md")
    run_trend(cfg, cal, rows, d / "trend.nc", d / "trend.md", d / "trend.png")
    return cfg, d, rig, cal, table


def test_every_later_record_is_called_what_it_is(run):
    _cfg, d, _rig, _cal, table = run
    ds = read_artefact(table)
    assert dict(zip(ds["condition"].values, ds["component"].values, strict=True)) == {
        "week1": "none",
        "week2": "planet",
        "week3": "sun",
    }
    md = (d / "detection.md").read_text()
    assert "# Calibrated detection against `baseline`" in md and "Data: recordings." in md
    assert "12 segments of 48 carrier revolutions: 3 make the reference and 9 the null" in md
    # 9 null segments at PFA 0.1: every threshold is the largest null value, and the table says what would mend it
    assert (
        "**Caution:** At PFA 0.1 the 9 null segments put every threshold at their largest value, so one outlying "
        "healthy segment sets it for every record; 19 null segments (10 more of 48 carrier revolutions each)" in md
    )
    assert "- **week3**: sun: detected, combined = " in md and "the sun witness stands out" in md


def test_the_calibration_artefact_holds_the_null_and_thresholds(run):
    _cfg, d, _rig, cal, _table = run
    ds = read_artefact(cal)
    assert ds.sizes["null_segment"] == 9 and float(ds.attrs["smallest_pfa"]) == pytest.approx(0.1)
    t = ds["threshold"].sel(statistic="fstar_distance_peak").item()
    assert t > ds["null_fstar_distance_peak"].max().item()
    # the null segments' low-order spread travels with the calibration, so an assessment read back from the artefact
    # measures low_order_deviation as the one in memory did
    spread = ds["low_order_spread"]
    assert spread.dims == ("low_order_line",) and spread.size == ds["low_order_power"].size
    assert np.all(np.isfinite(spread.values)) and spread.min().item() > 0
    back = CALIBRATION.read(cal).calibration
    assert np.array_equal(back.low_order_spread, spread.values)
    assert np.isfinite(back.null["low_order_deviation"]).all()
    week2 = read_artefact(d / "week2_detection.nc")
    assert np.isfinite(week2["p_value"].sel(statistic="low_order_deviation").item())
    assert np.isfinite(week2["value"].sel(statistic="combined").item())


@pytest.mark.badinput
def test_too_little_healthy_data_names_the_keys_and_the_smallest_pfa(run, tmp_path):
    cfg, _d, rig, _cal, _table = run
    strict = {**cfg, "detection": {**cfg["detection"], "pfa": 0.01}}
    with pytest.raises(InputError) as err:
        run_calibration(strict, [rig["baseline"]], tmp_path / "cal.nc")
    msg = str(err.value)
    assert "a PFA of 0.01 needs 99 more for the null distribution" in msg
    assert "the smallest PFA they support is 0.1" in msg and "(config keys detection.pfa = 0.01" in msg
    assert not (tmp_path / "cal.nc").exists()


def test_the_trend_is_in_date_order_with_the_first_alarm(run):
    _cfg, d, _rig, _cal, _table = run
    ds = read_artefact(d / "trend.nc")
    assert list(ds["condition"].values) == ["week1", "week3", "week2"]  # by date, not by name
    assert ds.attrs["first_alarm_condition"] == "week3" and ds.attrs["first_alarm_date"] == "2026-01-19T08:30"
    md = (d / "trend.md").read_text()
    assert "First alarm: 2026-01-19T08:30 (week3: sun)." in md
    assert (d / "trend.png").stat().st_size > 20_000


@pytest.mark.badinput
def test_an_undated_record_in_a_trend_names_its_key(run, tmp_path):
    cfg, d, _rig, cal, _table = run
    m = {**cfg["measured"], "recordings": {**cfg["measured"]["recordings"]}}
    m["recordings"]["week2"] = {k: v for k, v in m["recordings"]["week2"].items() if k != "date"}
    rows = [d / f"{c}_detection.nc" for c in ("week1", "week2", "week3")]
    with pytest.raises(ConfigError, match=r"config key 'measured.recordings.week2.date' is not set: a trend needs"):
        run_trend({**cfg, "measured": m}, cal, rows, tmp_path / "t.nc", tmp_path / "t.md", tmp_path / "t.png")
    m["recordings"]["week2"] = {**m["recordings"]["week2"], "date": "26/01/2026"}
    with pytest.raises(ConfigError, match=r"'measured.recordings.week2.date' = '26/01/2026' is not an ISO 8601 date"):
        run_trend({**cfg, "measured": m}, cal, rows, tmp_path / "t.nc", tmp_path / "t.md", tmp_path / "t.png")
    assert not (tmp_path / "t.nc").exists()
