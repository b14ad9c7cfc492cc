"""workflow-level (no Snakemake) + badinput: the measured-data stages on the synthetic rig and on a manifest."""

import hashlib

import numpy as np
import pytest

from gearfault.core.errors import ConfigError
from gearfault.io.artefacts import read_artefact
from gearfault.io.readers import write_recording
from gearfault.rig import simulate_recording
from gearfault.signals import Recording, bandpass
from gearfault.stages.measured import run_cwt, run_recording, run_sidebands, run_spectra, run_tsa


def test_manifest_recordings_run_through_the_same_stages(tmp_path, stage_config):
    """A recording file named in the manifest replaces the synthetic rig with nothing else changed."""
    rec = simulate_recording(condition="severe_pitting", duration_s=1.2, rng=np.random.default_rng(2))
    path = write_recording(rec, tmp_path / "run7.h5")
    cfg = stage_config(
        measured={
            "source": "recordings",
            "conditions": ["run7"],
            "long_average_revs": 2,
            "samples_per_rev": 2048,
            "recordings": {"run7": {"path": str(path), "channel": "ring_top", "tacho_channel": "tacho"}},
        },
    )
    r = run_recording(cfg, "run7", tmp_path / "rig.nc")
    t = run_tsa(cfg, r, tmp_path / "tsa.nc")
    s = run_spectra(cfg, r, t, tmp_path / "spectra.nc")
    run_cwt(cfg, t, tmp_path / "cwt.nc")
    rig = read_artefact(r)
    assert int(rig.attrs["synthetic"]) == 0 and rig.attrs["source_file"] == str(path)
    assert rig.attrs["source_sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
    spec = read_artefact(s)
    assert float(spec["order_spectrum"].sel(order=72)) > 100 * float(spec["order_spectrum"].sel(order=73))
    tsa = read_artefact(t)
    assert tsa.sizes["planet"] == 3 and tsa["planet_average"].shape == (3, 24 * 64)


@pytest.mark.badinput
def test_missing_manifest_entry_and_unknown_condition(tmp_path, stage_config):
    cfg = stage_config(measured={"source": "recordings", "conditions": ["run1"]})
    with pytest.raises(ConfigError, match="'measured.recordings' has no entry for condition 'run1'"):
        run_recording(cfg, "run1", tmp_path / "r.nc")
    cfg = stage_config(measured={"conditions": ["broken_shaft"]})
    with pytest.raises(ConfigError, match="the dynamic rig knows healthy, mild_pitting"):
        run_recording(cfg, "broken_shaft", tmp_path / "r.nc")


def test_sideband_comparison_against_the_reference(tmp_path, stage_config):
    """healthy vs a missing tooth on the analytic rig: the sideband lines rise by several dB, many by 6 dB or more."""
    cfg = stage_config(
        measured={
            "rig": "analytic",
            "conditions": ["healthy", "missing_tooth"],
            "duration_s": 4.2,
            "long_average_revs": 2,
        },
    )
    spectra = []
    for c in ("healthy", "missing_tooth"):
        r = run_recording(cfg, c, tmp_path / f"rig_{c}.nc")
        t = run_tsa(cfg, r, tmp_path / f"tsa_{c}.nc")
        spectra.append(run_spectra(cfg, r, t, tmp_path / f"spectra_{c}.nc"))
    out = run_sidebands(cfg, spectra, tmp_path / "sidebands.nc", tmp_path / "sidebands.md")
    sb = read_artefact(out)
    assert sb.attrs["reference_condition"] == "healthy"
    assert float(sb["median_change"].sel(condition="healthy")) == 0.0
    assert int(sb["lines_risen"].sel(condition="healthy")) == 0
    assert float(sb["median_change"].sel(condition="missing_tooth")) > 3.0
    assert int(sb["lines_risen"].sel(condition="missing_tooth")) > 0.2 * int(sb["resolved"].sum())
    md = (tmp_path / "sidebands.md").read_text()
    assert "synthetic rig" in md and "## missing_tooth: the lines that rose most" in md
    bad = {**cfg, "measured": {**cfg["measured"], "reference_condition": "baseline"}}
    with pytest.raises(ConfigError, match="'measured.reference_condition' = 'baseline': must be one of"):
        run_sidebands(bad, spectra, tmp_path / "x.nc", tmp_path / "x.md")


@pytest.mark.badinput
def test_a_missed_tacho_pulse_names_the_recording_and_the_limit(tmp_path, stage_config):
    from gearfault.core.errors import InputError

    rec = simulate_recording(condition="healthy", duration_s=1.2, rng=np.random.default_rng(2))
    tacho = rec.tacho.copy()
    i = int(rec.speed.pulse_times_s[10] * rec.fs_hz)
    tacho[i - 50 : i + 3000] = 0.0  # one pulse lost
    import dataclasses

    path = write_recording(dataclasses.replace(rec, tacho=tacho), tmp_path / "run9.h5")
    cfg = stage_config(
        measured={
            "source": "recordings",
            "conditions": ["run9"],
            "long_average_revs": 2,
            "samples_per_rev": 2048,
            "recordings": {"run9": {"path": str(path), "channel": "ring_top", "tacho_channel": "tacho"}},
        },
    )
    r = run_recording(cfg, "run9", tmp_path / "rig.nc")
    with pytest.raises(
        InputError, match=r"rig\.nc: the speed changes by .* missed or extra pulse\? Raise max_speed_jump"
    ):
        run_tsa(cfg, r, tmp_path / "tsa.nc")


def test_a_coarse_carrier_tacho_is_refined_through_the_manifest(tmp_path, stage_config):
    """crosscheck: a record from the independent generator of tests/signals/test_refinement.py (+-3 % at 2 Hz,
    one tacho pulse per carrier revolution) goes through the manifest as a user would give it; the TSA stage
    refines the angle and keeps carrier order 1000, which the tacho alone smears to under a tenth."""
    from tests.signals.test_refinement import FS, TONE, _record

    t, _theta, x, pulses = _record(0.03, 11)
    tacho = np.zeros_like(t)
    tacho[np.searchsorted(t, pulses)] = 1.0  # one sample high at each pulse
    path = write_recording(Recording(x, FS, "accel", tacho=tacho), tmp_path / "coarse.h5")
    entry = {"path": str(path), "channel": "accel", "tacho_channel": "tacho", "tacho_shaft": "carrier"}
    kept = {}
    for refine in ("auto", "never"):
        cfg = stage_config(
            measured={
                "source": "recordings",
                "conditions": ["run"],
                "samples_per_rev": 8192,
                "bandpass_high_hz": 12000.0,
                "angle_refinement": refine,
                "recordings": {"run": entry},
            },
        )
        r = run_recording(cfg, "run", tmp_path / f"rig_{refine}.nc")
        tsa = read_artefact(run_tsa(cfg, r, tmp_path / f"tsa_{refine}.nc"))
        avg = tsa["tsa_one_rev"].values
        kept[refine] = (2 * abs(np.fft.rfft(avg)[1000]) / avg.size / TONE, tsa.attrs["speed_reference"])
    # the band-pass (first order each pass, 12 kHz) takes its own share of order 1000 (6 kHz): measured on a tone
    tone = np.cos(2 * np.pi * 6000.0 * t)
    gain = np.std(bandpass(tone, fs_hz=FS, low_hz=10.0, high_hz=12000.0, order=1)[5000:-5000]) / np.std(tone)
    assert 0.75 < gain < 0.85
    assert kept["never"][0] / gain < 0.15 and kept["never"][1] == "tacho"
    assert kept["auto"][0] / gain >= 0.95
    assert kept["auto"][1].startswith("refined tacho: tacho refined by the phase of carrier order 7")
